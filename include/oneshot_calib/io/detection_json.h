#pragma once
/// The JSON form of one image's detections, as `detect_boards --json` writes it:
///
///   {"image": "left.png", "width": 1392, "height": 512, "detect_ms": 12.3,
///    "boards": [{"id": 0, "rows": 5, "cols": 7,
///                "corners": [[u, v], ...],
///                "covariances": [[sxx, sxy, syy], ...]}]}
///
/// corners: rows*cols, row-major from the corner that is top-left in the image, rows
/// going down [px, OpenCV pixel convention]; covariances: one per corner [px^2].
#include <string>
#include <vector>

#include "oneshot_calib/detection/board.h"

namespace oneshot_calib::core {

/// Everything detected in one image.
struct ImageDetections {
  std::string image;       ///< the image's file name, as given to the detector's caller
  int width_px = 0;        ///< image width [px]
  int height_px = 0;       ///< image height [px]
  double detect_ms = 0.0;  ///< time of the detection alone, without file I/O [ms]
  std::vector<Board> boards;
};

/// The JSON text (ends with a newline). Non-finite numbers are written as null.
/// Throws InvalidInputError if a board's corner or covariance count is not rows * cols.
std::string toJson(const ImageDetections& detections);

/// Parses toJson's output. Throws InvalidInputError on malformed JSON, a missing
/// field, null values or counts that do not match rows * cols.
ImageDetections detectionsFromJson(const std::string& json);

/// File versions of the above; throw IoError naming the file when it cannot be
/// written, read or parsed.
void writeDetectionsJson(const std::string& path, const ImageDetections& detections);
ImageDetections readDetectionsJson(const std::string& path);

}  // namespace oneshot_calib::core
