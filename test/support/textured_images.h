#pragma once
/// Test images for the odometry: a random texture (blobs of random grey levels, blurred,
/// corners everywhere) and moved copies of it.
#include <random>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace oneshot_calib::test {

inline cv::Mat texture(const cv::Size& size, unsigned seed) {
  std::mt19937 rng(seed);
  cv::Mat image(size, CV_8UC1, cv::Scalar(128));
  for (int i = 0; i < size.area() / 150; ++i) {
    const cv::Point centre(static_cast<int>(rng() % size.width), static_cast<int>(rng() % size.height));
    cv::rectangle(image, centre, centre + cv::Point(3 + static_cast<int>(rng() % 8), 3 + static_cast<int>(rng() % 8)),
                  cv::Scalar(static_cast<double>(rng() % 256)), cv::FILLED);
  }
  cv::GaussianBlur(image, image, cv::Size(0, 0), 1.0);
  return image;
}

/// The image moved by (du, dv) px: content at u ends up at u + du.
inline cv::Mat shifted(const cv::Mat& image, double du, double dv) {
  cv::Mat out;
  const cv::Matx23d A(1, 0, du, 0, 1, dv);
  cv::warpAffine(image, out, A, image.size(), cv::INTER_CUBIC, cv::BORDER_REFLECT);
  return out;
}

}  // namespace oneshot_calib::test
