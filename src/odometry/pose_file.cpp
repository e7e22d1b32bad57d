#include "oneshot_calib/odometry/pose_file.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/io/text_file.h"

namespace oneshot_calib::core {
namespace {

/// The 12 numbers of one line, or an error naming where and what.
Eigen::Matrix4d parsePoseLine(const std::string& line, const std::string& where) {
  Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
  const char* cursor = line.c_str();
  for (int i = 0; i < 12; ++i) {
    char* end = nullptr;
    const double value = std::strtod(cursor, &end);
    if (end == cursor) throw IoError(where + ": expected 12 numbers, found " + std::to_string(i));
    // Overflow gives inf; an underflow (a subnormal, which "%e" may write) is a number.
    if (!std::isfinite(value)) throw IoError(where + ": number " + std::to_string(i + 1) + " is not finite");
    pose(i / 4, i % 4) = value;
    cursor = end;
  }
  while (*cursor == ' ' || *cursor == '\t' || *cursor == '\r') ++cursor;
  if (*cursor != '\0') throw IoError(where + ": more than 12 numbers or trailing text");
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
