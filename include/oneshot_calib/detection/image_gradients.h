#pragma once
/// Stage 1 of the detector: smoothed float image and its Sobel gradients.
#include <opencv2/core.hpp>

namespace oneshot_calib::core {

/// Gradients of the smoothed image, all CV_32FC1 of the image's size.
/// gx = d I / d u and gy = d I / d v in grey levels per pixel (Sobel / 8).
struct ImageGradients {
  cv::Mat smoothed;  ///< the Gaussian-smoothed image [grey levels]
  cv::Mat gx;
  cv::Mat gy;
  cv::Mat magnitude;  ///< sqrt(gx^2 + gy^2)
};

/// Converts a grey image (CV_8UC1; CV_16UC1 scaled by 1/256 to 8-bit grey levels;
/// CV_32FC1 taken as grey levels) to float, applies a 5x5 Gaussian of the given
/// sigma and the 3x3 Sobel operator. Throws InvalidInputError on other types.
ImageGradients computeImageGradients(const cv::Mat& grey, double gaussian_sigma_px);
/// The same into *out, reusing its images when they already have the size: no image
/// is allocated on a call with an image of the previous call's size. The float
/// conversion borrows `magnitude`, so no fifth full-size image exists.
void computeImageGradients(const cv::Mat& grey, double gaussian_sigma_px, ImageGradients* out);

/// Throws InvalidInputError unless `grey` is a non-empty CV_8UC1, CV_16UC1 or CV_32FC1 image.
void checkGreyImage(const cv::Mat& grey);

/// The steps of computeImageGradients, in order; each must be done for every row
/// before the next starts (a step reads the previous step's rows around its own).
enum class GradientStep { Convert, Smooth, Differentiate };
/// One step for the rows `rows` of a checked image (checkGreyImage): bands of rows
/// on several threads give the same images, to the last bit, as the whole image.
/// out's four images must already have the image's size and CV_32FC1.
void computeImageGradientRows(const cv::Mat& grey, double gaussian_sigma_px, GradientStep step, const cv::Range& rows,
                              ImageGradients* out);

}  // namespace oneshot_calib::core
