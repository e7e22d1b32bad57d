#pragma once
/// Test helper: a whole text file as a string ("" if it cannot be read).
#include <fstream>
#include <sstream>
#include <string>

namespace oneshot_calib::test {

inline std::string slurp(const std::string& path) {
  std::ifstream file(path);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

}  // namespace oneshot_calib::test
