#pragma once
/// Test helper: a small, well-formed PNG header that declares a huge image (its IHDR
/// rewritten, CRC recomputed), the kind of file that makes cv::imread allocate
/// width x height x channels x 2 bytes before it finds the pixel data too short.
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

namespace oneshot_calib::test {

inline std::uint32_t crc32(const unsigned char* data, size_t size) {
  std::uint32_t crc = 0xffffffffu;
  for (size_t i = 0; i < size; ++i) {
    crc ^= data[i];
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

/// A PNG of a 1 x 1 image whose IHDR says width x height, 16-bit RGBA.
inline std::vector<unsigned char> hugePng(std::uint32_t width, std::uint32_t height) {
  std::vector<unsigned char> png;
  cv::imencode(".png", cv::Mat(1, 1, CV_16UC4, cv::Scalar::all(0)), png);
  const auto put = [&](size_t at, std::uint32_t value) {
    for (int i = 0; i < 4; ++i) png[at + i] = static_cast<unsigned char>(value >> (24 - 8 * i));
  };
  put(16, width);
  put(20, height);
  put(29, crc32(png.data() + 12, 17));  // over "IHDR" and its 13 bytes
  return png;
}

inline void writeBytes(const std::string& path, const std::vector<unsigned char>& bytes) {
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), bytes.size());
}

}  // namespace oneshot_calib::test
