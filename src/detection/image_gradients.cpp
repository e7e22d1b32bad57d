#include "oneshot_calib/detection/image_gradients.h"

#include <opencv2/imgproc.hpp>

#include "oneshot_calib/errors.h"

namespace oneshot_calib::core {

ImageGradients computeImageGradients(const cv::Mat& grey, double gaussian_sigma_px) {
  ImageGradients g;
  computeImageGradients(grey, gaussian_sigma_px, &g);
  return g;
}

void computeImageGradients(const cv::Mat& grey, double gaussian_sigma_px, ImageGradients* g) {
  if (grey.empty()) throw InvalidInputError("empty image");
  if (grey.channels() != 1) throw InvalidInputError("image has " + std::to_string(grey.channels()) + " channels, expected 1");
  // The float image lives in `magnitude` until the magnitude overwrites it.
  cv::Mat image;
  switch (grey.depth()) {
    case CV_8U: grey.convertTo(g->magnitude, CV_32F); image = g->magnitude; break;
    case CV_16U: grey.convertTo(g->magnitude, CV_32F, 1.0 / 256.0); image = g->magnitude; break;
    case CV_32F: image = grey; break;
    default: throw InvalidInputError("unsupported image depth " + std::to_string(grey.depth()) + " (expected 8U, 16U or 32F)");
  }
  cv::GaussianBlur(image, g->smoothed, cv::Size(5, 5), gaussian_sigma_px, gaussian_sigma_px, cv::BORDER_REPLICATE);
  cv::Sobel(g->smoothed, g->gx, CV_32F, 1, 0, 3, 1.0 / 8.0, 0.0, cv::BORDER_REPLICATE);
  cv::Sobel(g->smoothed, g->gy, CV_32F, 0, 1, 3, 1.0 / 8.0, 0.0, cv::BORDER_REPLICATE);
  cv::magnitude(g->gx, g->gy, g->magnitude);
}

}  // namespace oneshot_calib::core
