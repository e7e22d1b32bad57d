#pragma once
/// Stage 2 of the detector: edge pixels by absolute threshold and non-maximum
/// suppression, localised to sub-pixel and classed by gradient direction and sign.
#include <vector>

#include <opencv2/core.hpp>

#include "oneshot_calib/detection/image_gradients.h"

namespace oneshot_calib::core {

/// Edge class. H edges run roughly along u (|gy| >= |gx|), V edges along v.
/// Pos: intensity grows along +v (H) or +u (V), i.e. dark-to-bright.
enum class EdgeClass : unsigned char { HPos = 0, HNeg = 1, VPos = 2, VNeg = 3 };

inline bool isHorizontal(EdgeClass c) { return c == EdgeClass::HPos || c == EdgeClass::HNeg; }
inline bool isPositive(EdgeClass c) { return c == EdgeClass::HPos || c == EdgeClass::VPos; }

/// One edge pixel. For an H edge the sub-pixel point lies on the pixel's column
/// (u = x exactly, v = y + offset), where the edge crosses that column; for a V
/// edge on its row. This is exact for straight edges of any slope up to 45 deg.
struct EdgePixel {
  cv::Point2f point_px;  ///< sub-pixel edge position
  cv::Point2f gradient;  ///< (gx, gy) at the pixel [grey levels / px]
  int x = 0, y = 0;      ///< integer pixel
  EdgeClass edge_class = EdgeClass::HPos;
};

/// Edge pixels and an index image (CV_32SC1, -1 where there is no edge pixel).
struct EdgePixels {
  std::vector<EdgePixel> pixels;
  cv::Mat index;
};

/// Pixels whose magnitude is at least min_gradient and a maximum along the axis
/// closest to the gradient; sub-pixel offset from a parabola through the log of
/// the three magnitudes (exact for a Gaussian-blurred step edge).
EdgePixels extractEdgePixels(const ImageGradients& gradients, double min_gradient);
/// The same into *out, reusing its pixel list and index image.
void extractEdgePixels(const ImageGradients& gradients, double min_gradient, EdgePixels* out);

/// The same for the rows `rows` only, so that bands of rows can run on several
/// threads: sets those rows of *index (already of the image's size, CV_32SC1) and
/// puts the band's edge pixels, in row order, into *pixels, with index entries
/// counted from the band's first pixel. Reads the magnitude one row around the band.
void extractEdgePixelRows(const ImageGradients& gradients, double min_gradient, const cv::Range& rows,
                          std::vector<EdgePixel>* pixels, cv::Mat* index);
/// Copies one band's pixels to edges->pixels[offset, ...) (sized beforehand) and adds
/// `offset` to their index entries: bands placed one after the other in row order
/// give exactly what extractEdgePixels gives for the whole image.
void placeEdgePixelRows(const std::vector<EdgePixel>& band, size_t offset, EdgePixels* edges);

}  // namespace oneshot_calib::core
