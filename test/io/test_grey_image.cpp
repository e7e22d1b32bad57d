// core::toGrey: the one conversion of images to grey (files, bags, messages).
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/io/grey_image.h"

namespace core = oneshot_calib::core;

namespace {

/// A small 8-bit grey test pattern with distinct values.
cv::Mat pattern() {
  cv::Mat grey(4, 6, CV_8UC1);
  for (int v = 0; v < grey.rows; ++v)
    for (int u = 0; u < grey.cols; ++u) grey.at<uchar>(v, u) = static_cast<uchar>(20 * v + 7 * u);
  return grey;
}

}  // namespace

TEST(GreyImage, GreyImagesAreReturnedAsTheyAreSharingData) {
  const cv::Mat grey = pattern();
  const cv::Mat out = core::toGrey(grey);
  EXPECT_EQ(out.data, grey.data);
  cv::Mat grey16;
  grey.convertTo(grey16, CV_16UC1, 256.0);
  EXPECT_EQ(core::toGrey(grey16).type(), CV_16UC1);
}

TEST(GreyImage, ColourImagesOfEitherOrderAndWithAlphaGiveTheSameGrey) {
  const cv::Mat grey = pattern();
  cv::Mat bgr, rgba;
  cv::cvtColor(grey, bgr, cv::COLOR_GRAY2BGR);
  cv::cvtColor(grey, rgba, cv::COLOR_GRAY2RGBA);
  EXPECT_EQ(cv::norm(core::toGrey(bgr), grey, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(core::toGrey(rgba, core::PixelOrder::rgb), grey, cv::NORM_INF), 0.0);
  // The order matters for a coloured image: pure red is darker than pure blue in BGR.
  const cv::Mat red(2, 2, CV_8UC3, cv::Scalar(0, 0, 255));  // BGR
  EXPECT_GT(core::toGrey(red).at<uchar>(0, 0), core::toGrey(red, core::PixelOrder::rgb).at<uchar>(0, 0));
  cv::Mat bgr16;
  bgr.convertTo(bgr16, CV_16UC3, 256.0);
  EXPECT_EQ(core::toGrey(bgr16).type(), CV_16UC1);
}

TEST(GreyImage, BayerMosaicsAreDemosaiced) {
  const cv::Mat flat(8, 8, CV_8UC1, cv::Scalar(100));
  const cv::Mat grey = core::toGrey(flat, core::PixelOrder::bayer_rggb);
  EXPECT_EQ(grey.type(), CV_8UC1);
  EXPECT_NE(grey.data, flat.data);
  EXPECT_NEAR(cv::mean(grey)[0], 100.0, 1.0);
}

TEST(GreyImage, RejectsEmptyImagesOtherDepthsAndChannelCounts) {
  EXPECT_THROW(core::toGrey(cv::Mat()), core::InvalidInputError);
  EXPECT_THROW(core::toGrey(cv::Mat(4, 4, CV_32FC1, cv::Scalar(0))), core::InvalidInputError);
  EXPECT_THROW(core::toGrey(cv::Mat(4, 4, CV_8UC2, cv::Scalar(0))), core::InvalidInputError);
}
