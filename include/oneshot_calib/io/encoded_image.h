#pragma once
/// Decoding image files with a bound on their size, checked before decoding: a 263 KB PNG
/// can declare 16000 x 16000 pixels and make cv::imread allocate gigabytes (OpenCV 4.6's
/// own limit, OPENCV_IO_MAX_IMAGE_PIXELS, is 2^30 pixels and read once per process).
/// The header's width and height are read here for PNG, JPEG and BMP; other formats are
/// decoded by OpenCV under its own limit and checked after decoding.
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "oneshot_calib/io/image_limits.h"

namespace oneshot_calib::core {

/// The size a PNG, JPEG or BMP header declares; nullopt for another format or a header
/// cut short.
std::optional<cv::Size> encodedImageSize(const std::vector<unsigned char>& bytes);

/// The image as stored (cv::IMREAD_UNCHANGED). Throws IoError "WHERE: image of WxH
/// pixels, more than MAX (max_image_pixels)" before decoding when the header declares more
/// than max_image_pixels, and "WHERE: cannot read image" when it cannot be decoded.
cv::Mat decodeImage(const std::vector<unsigned char>& bytes, double max_image_pixels, const std::string& where);

/// decodeImage of the file at `path` (IoError naming it when missing or unreadable).
cv::Mat readImageFile(const std::string& path, double max_image_pixels = kDefaultMaxImagePixels);

}  // namespace oneshot_calib::core
