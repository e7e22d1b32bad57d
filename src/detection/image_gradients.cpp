#include "oneshot_calib/detection/image_gradients.h"

#include <opencv2/imgproc.hpp>

#include "oneshot_calib/errors.h"

namespace oneshot_calib::core {

ImageGradients computeImageGradients(const cv::Mat& grey, double gaussian_sigma_px) {
  ImageGradients g;
  computeImageGradients(grey, gaussian_sigma_px, &g);
  return g;
}

void checkGreyImage(const cv::Mat& grey) {
  if (grey.empty()) throw InvalidInputError("empty image");
  if (grey.channels() != 1) throw InvalidInputError("image has " + std::to_string(grey.channels()) + " channels, expected 1");
  const int depth = grey.depth();
  if (depth != CV_8U && depth != CV_16U && depth != CV_32F)
    throw InvalidInputError("unsupported image depth " + std::to_string(depth) + " (expected 8U, 16U or 32F)");
}

void computeImageGradients(const cv::Mat& grey, double gaussian_sigma_px, ImageGradients* g) {
  checkGreyImage(grey);
  for (cv::Mat* image : {&g->smoothed, &g->gx, &g->gy, &g->magnitude}) image->create(grey.size(), CV_32F);
  for (const GradientStep step : {GradientStep::Convert, GradientStep::Smooth, GradientStep::Differentiate})
    computeImageGradientRows(grey, gaussian_sigma_px, step, cv::Range(0, grey.rows), g);
}

void computeImageGradientRows(const cv::Mat& grey, double gaussian_sigma_px, GradientStep step, const cv::Range& rows,
                              ImageGradients* g) {
  // The float image lives in `magnitude` until the magnitude overwrites it. The
  // filters read the rows around `rows` from the full images (no BORDER_ISOLATED),
  // so a band gives the same pixels as the whole image.
  const bool is_float = grey.depth() == CV_32F;
  switch (step) {
    case GradientStep::Convert:
      if (!is_float) {
        cv::Mat band = g->magnitude.rowRange(rows);
        grey.rowRange(rows).convertTo(band, CV_32F, grey.depth() == CV_16U ? 1.0 / 256.0 : 1.0);
      }
      break;
    case GradientStep::Smooth: {
      const cv::Mat image = is_float ? grey : g->magnitude;
      cv::Mat smoothed = g->smoothed.rowRange(rows);
      cv::GaussianBlur(image.rowRange(rows), smoothed, cv::Size(5, 5), gaussian_sigma_px, gaussian_sigma_px,
                       cv::BORDER_REPLICATE);
      break;
    }
    case GradientStep::Differentiate: {
      cv::Mat gx = g->gx.rowRange(rows), gy = g->gy.rowRange(rows), magnitude = g->magnitude.rowRange(rows);
      const cv::Mat smoothed = g->smoothed.rowRange(rows);
      cv::Sobel(smoothed, gx, CV_32F, 1, 0, 3, 1.0 / 8.0, 0.0, cv::BORDER_REPLICATE);
      cv::Sobel(smoothed, gy, CV_32F, 0, 1, 3, 1.0 / 8.0, 0.0, cv::BORDER_REPLICATE);
      cv::magnitude(gx, gy, magnitude);
      break;
    }
  }
}

}  // namespace oneshot_calib::core
