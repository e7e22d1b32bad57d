// Image decode + detector: any bytes, as detect_boards reads an image file (grey,
// 8 or 16 bit), then every stage of the board detector. Decoding is bounded to
// 512 x 512 pixels (OPENCV_IO_MAX_IMAGE_PIXELS) so that each input stays fast.
#include <cstdint>
#include <cstdlib>
#include <opencv2/imgcodecs.hpp>
#include <vector>

#include "oneshot_calib/detection/board_detector.h"
#include "oneshot_calib/errors.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  setenv("OPENCV_IO_MAX_IMAGE_PIXELS", "262144", 1);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  cv::Mat grey;
  try {
    grey = cv::imdecode(std::vector<uint8_t>(data, data + size), cv::IMREAD_GRAYSCALE | cv::IMREAD_ANYDEPTH);
  } catch (const cv::Exception&) {
    return 0;
  }
  if (grey.empty()) return 0;
  static const oneshot_calib::core::BoardDetector detector;
  try {
    for (const oneshot_calib::core::Board& board : detector.detect(grey)) {
      if (board.corners_px.size() != static_cast<size_t>(board.rows) * static_cast<size_t>(board.cols)) std::abort();
    }
  } catch (const oneshot_calib::core::InvalidInputError&) {
  }
  return 0;
}
