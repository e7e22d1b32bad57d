#include "oneshot_calib/odometry/pose_file.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/io/number_text.h"
#include "oneshot_calib/io/text_file.h"

namespace oneshot_calib::core {
namespace {

/// The 12 numbers of one line, or an error naming where and what.
Eigen::Matrix4d parsePoseLine(const std::string& line, const std::string& where) {
  Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
  std::istringstream in(line);
  std::string token;
  int count = 0;
  while (in >> token) {
    double value = 0.0;
    if (count == 12) throw IoError(where + ": more than 12 numbers or trailing text");
    if (!parseDecimal(token, &value)) throw IoError(where + ": '" + token + "' is not a number");
    // Overflow gives inf; an underflow (a subnormal, which "%e" may write) is a number.
    if (!std::isfinite(value)) throw IoError(where + ": number " + std::to_string(count + 1) + " is not finite");
    pose(count / 4, count % 4) = value;
    ++count;
  }
  if (count < 12) throw IoError(where + ": expected 12 numbers, found " + std::to_string(count));
  return pose;
}

}  // namespace

PoseSequence readPoseFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw IoError(path + ": cannot read pose file");
  PoseSequence poses;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    poses.push_back(parsePoseLine(line, path + ":" + std::to_string(number)));
  }
  if (in.bad()) throw IoError(path + ": read error");
  if (poses.empty()) throw IoError(path + ": no poses");
  return poses;
}

void writePoseFile(const std::string& path, const PoseSequence& poses) {
  writeTextFile(path, [&](std::FILE* file) {
    for (const Eigen::Matrix4d& pose : poses) {
      for (int i = 0; i < 12; ++i) std::fprintf(file, i == 0 ? "%e" : " %e", pose(i / 4, i % 4));
      std::fprintf(file, "\n");
    }
  });
}

}  // namespace oneshot_calib::core
