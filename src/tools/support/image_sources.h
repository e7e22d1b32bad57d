#pragma once
/// Where the tools read images from: single files, KITTI raw drive folders
/// (image_00/data/*.png, image_01/data/*.png); rosbags: stereo_bag.h. Image files are
/// read by core::readImageFile (io/encoded_image.h, bounded by kDefaultMaxImagePixels).
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace oneshot_calib::tools {

/// Creates the folder and its parents if missing; throws core::IoError naming it when
/// that fails.
void makeDirectories(const std::string& dir);

/// Writes `image` to path (format from the extension); throws core::IoError naming
/// the file when it cannot be written.
void writeImageFile(const std::string& path, const cv::Mat& image);

/// The *.png file names (not paths) of a folder, sorted; throws core::IoError when the
/// folder is missing or holds none.
std::vector<std::string> pngNames(const std::string& dir);

/// Paths of the left and right image of each frame of a KITTI raw drive, paired by
/// index of the sorted names; throws core::IoError when a folder is missing or empty
/// or the two hold different numbers of images.
struct ImagePairPaths {
  std::string left;
  std::string right;
};
std::vector<ImagePairPaths> kittiRawPairs(const std::string& drive_dir);

/// Paths of each frame's images of a KITTI raw drive, frames[i][k] camera k's:
/// image_00/data, image_01/data and, up to max_cameras, every further image_0k/data
/// present in order (KITTI's colour image_02, image_03), paired by index of the sorted
/// names. Throws core::IoError as kittiRawPairs.
std::vector<std::vector<std::string>> kittiRawFrames(const std::string& drive_dir, int max_cameras);

/// Paths of the frames of a sequence, left and right folder: the same *.png names in
/// both, numbered consecutively (KITTI's 0000000000.png or 000000.png). Throws
/// core::IoError naming the folder and the problem: missing or empty, different counts
/// or names, a name that is no number, a gap in the frame numbers.
std::vector<ImagePairPaths> numberedFramePairs(const std::string& left_dir, const std::string& right_dir);

}  // namespace oneshot_calib::tools
