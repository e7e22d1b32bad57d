// Image files decoded with a bound on their size, checked in the header before decoding
// (io/encoded_image.h).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/io/encoded_image.h"
#include "support/huge_png.h"
#include "support/temp_dir.h"

using namespace oneshot_calib;
using namespace oneshot_calib::core;

namespace {

std::vector<unsigned char> encoded(const std::string& extension, const cv::Mat& image) {
  std::vector<unsigned char> bytes;
  EXPECT_TRUE(cv::imencode(extension, image, bytes)) << extension;
  return bytes;
}

class EncodedImage : public test::TempDirTest {};

}  // namespace

TEST_F(EncodedImage, HeadersOfPngJpegAndBmpGiveTheSize) {
  const cv::Mat image(48, 64, CV_8UC3, cv::Scalar(10, 20, 30));
  for (const std::string extension : {".png", ".jpg", ".bmp"}) {
    const std::optional<cv::Size> size = encodedImageSize(encoded(extension, image));
    ASSERT_TRUE(size.has_value()) << extension;
    EXPECT_EQ(*size, cv::Size(64, 48)) << extension;
  }
  EXPECT_EQ(*encodedImageSize(encoded(".png", cv::Mat(7, 3, CV_16UC1, cv::Scalar(1)))), cv::Size(3, 7));
  EXPECT_FALSE(encodedImageSize(encoded(".pgm", cv::Mat(4, 4, CV_8UC1, cv::Scalar(1)))).has_value());
  EXPECT_FALSE(encodedImageSize({0x89, 'P', 'N', 'G'}).has_value());
  EXPECT_FALSE(encodedImageSize({0xff, 0xd8, 0xff}).has_value());
  EXPECT_FALSE(encodedImageSize({}).has_value());
}

TEST_F(EncodedImage, AHeaderAboveTheBoundIsRejectedBeforeDecoding) {
  const std::vector<unsigned char> huge = test::hugePng(16000, 16000);  // 2 GB as 16-bit RGBA
  EXPECT_LT(huge.size(), 1000u);
  try {
    decodeImage(huge, kDefaultMaxImagePixels, "huge.png");
    FAIL() << "decoded";
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()), "huge.png: image of 16000x16000 pixels, more than 67108864 (max_image_pixels)");
  }
  EXPECT_THROW(decodeImage(test::hugePng(0xffffffffu, 0xffffffffu), kDefaultMaxImagePixels, "x"), IoError);
  // Below the bound: decoded as it is (pgm has no header reader: checked after decoding).
  const cv::Mat image(48, 64, CV_8UC1, cv::Scalar(7));
  EXPECT_EQ(decodeImage(encoded(".png", image), kDefaultMaxImagePixels, "small.png").size(), image.size());
  EXPECT_THROW(decodeImage(encoded(".png", image), 64.0 * 48.0 - 1.0, "small.png"), IoError);
  EXPECT_THROW(decodeImage(encoded(".pgm", image), 64.0 * 48.0 - 1.0, "small.pgm"), IoError);
}

TEST_F(EncodedImage, FilesNameThePathWhenMissingOrNotImages) {
  const std::string missing = (dir_ / "missing.png").string();
  EXPECT_THROW(readImageFile(missing), IoError);
  const std::string text = (dir_ / "text.png").string();
  test::writeBytes(text, {'n', 'o'});
  try {
    readImageFile(text);
    FAIL() << "read";
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()), text + ": cannot read image");
  }
  const std::string good = (dir_ / "good.png").string();
  test::writeBytes(good, encoded(".png", cv::Mat(5, 6, CV_8UC1, cv::Scalar(3))));
  EXPECT_EQ(readImageFile(good).size(), cv::Size(6, 5));
}
