#include "oneshot_calib/io/encoded_image.h"

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <opencv2/imgcodecs.hpp>

#include "oneshot_calib/errors.h"

namespace oneshot_calib::core {
namespace {

using Bytes = std::vector<unsigned char>;

std::uint32_t bigEndian(const Bytes& b, size_t at, int count) {
  std::uint32_t value = 0;
  for (int i = 0; i < count; ++i) value = (value << 8) | b[at + i];
  return value;
}

std::int32_t littleEndian32(const Bytes& b, size_t at) {
  return static_cast<std::int32_t>(b[at] | (b[at + 1] << 8) | (b[at + 2] << 16) | (std::uint32_t(b[at + 3]) << 24));
}

std::optional<cv::Size> size(std::uint64_t width, std::uint64_t height) {
  // Sides above int are reported as int's maximum: far more than any bound.
  const auto side = [](std::uint64_t v) { return static_cast<int>(std::min<std::uint64_t>(v, INT32_MAX)); };
  return cv::Size(side(width), side(height));
}

/// PNG: the signature, then the IHDR chunk with width and height (big-endian).
std::optional<cv::Size> pngSize(const Bytes& b) {
  static const unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (b.size() < 24 || !std::equal(kSignature, kSignature + 8, b.begin())) return std::nullopt;
  return size(bigEndian(b, 16, 4), bigEndian(b, 20, 4));
}

/// JPEG: the segments after SOI up to a start-of-frame marker (SOF0..SOF15 but DHT,
/// JPG and DAC), which holds the height and the width.
std::optional<cv::Size> jpegSize(const Bytes& b) {
  if (b.size() < 4 || b[0] != 0xff || b[1] != 0xd8) return std::nullopt;
  size_t at = 2;
  while (at + 4 <= b.size()) {
    if (b[at] != 0xff) return std::nullopt;
    const unsigned char marker = b[at + 1];
    if (marker == 0xff) {  // fill byte
      ++at;
      continue;
    }
    if (marker == 0x01 || (marker >= 0xd0 && marker <= 0xd7)) {  // no length
      at += 2;
      continue;
    }
    const size_t length = bigEndian(b, at + 2, 2);
    const bool frame = marker >= 0xc0 && marker <= 0xcf && marker != 0xc4 && marker != 0xc8 && marker != 0xcc;
    if (frame) {
      if (at + 9 > b.size()) return std::nullopt;
      return size(bigEndian(b, at + 7, 2), bigEndian(b, at + 5, 2));
    }
    if (length < 2) return std::nullopt;
    at += 2 + length;
  }
  return std::nullopt;
}

/// BMP: "BM", width and height (negative: top-down) as little-endian int32 at 18 and 22.
std::optional<cv::Size> bmpSize(const Bytes& b) {
  if (b.size() < 26 || b[0] != 'B' || b[1] != 'M') return std::nullopt;
  return size(std::llabs(littleEndian32(b, 18)), std::llabs(littleEndian32(b, 22)));
}

void checkPixels(const cv::Size& declared, double max_image_pixels, const std::string& where) {
  const double pixels = static_cast<double>(declared.width) * declared.height;
  if (pixels > max_image_pixels) {
    throw IoError(where + ": image of " + std::to_string(declared.width) + "x" + std::to_string(declared.height) +
                  " pixels, more than " + std::to_string(static_cast<long long>(max_image_pixels)) +
                  " (max_image_pixels)");
  }
}

}  // namespace

std::optional<cv::Size> encodedImageSize(const Bytes& bytes) {
  if (auto png = pngSize(bytes)) return png;
  if (auto jpeg = jpegSize(bytes)) return jpeg;
  return bmpSize(bytes);
}

cv::Mat decodeImage(const Bytes& bytes, double max_image_pixels, const std::string& where) {
  if (const std::optional<cv::Size> declared = encodedImageSize(bytes)) checkPixels(*declared, max_image_pixels, where);
  cv::Mat image;
  try {
    image = cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception&) {
    image.release();
  }
  if (image.empty()) throw IoError(where + ": cannot read image");
  checkPixels(image.size(), max_image_pixels, where);
  return image;
}

cv::Mat readImageFile(const std::string& path, double max_image_pixels) {
  if (!std::filesystem::is_regular_file(path)) throw IoError(path + ": no such file");
  std::ifstream in(path, std::ios::binary);
  const Bytes bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw IoError(path + ": cannot read");
  return decodeImage(bytes, max_image_pixels, path);
}

}  // namespace oneshot_calib::core
