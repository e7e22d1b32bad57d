// convert_points' stdin parser: every line of the input through parsePointLine.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/io/point_line.h"

namespace core = oneshot_calib::core;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    try {
      const auto point = core::parsePointLine(line, number);
      if (point && (std::isinf(point->x()) || std::isinf(point->y()))) std::abort();
    } catch (const core::InvalidInputError&) {
    }
  }
  return 0;
}
