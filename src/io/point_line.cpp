#include "oneshot_calib/io/point_line.h"

#include <cmath>
#include <sstream>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/io/number_text.h"

namespace oneshot_calib::core {
namespace {

/// A decimal number or nan, the whole of `text`.
bool parseNumber(const std::string& text, double* value) {
  return parseDecimal(text, value) && !std::isinf(*value);
}

}  // namespace

std::optional<Eigen::Vector2d> parsePointLine(const std::string& line, int number) {
  if (line.find_first_not_of(" \t\r") == std::string::npos) return std::nullopt;
  std::istringstream in(line);
  std::string u_text, v_text, rest;
  Eigen::Vector2d uv;
  if (!(in >> u_text >> v_text) || (in >> rest) || !parseNumber(u_text, &uv.x()) || !parseNumber(v_text, &uv.y())) {
    throw InvalidInputError("stdin line " + std::to_string(number) + ": expected 'u v', got '" + line + "'");
  }
  return uv;
}

}  // namespace oneshot_calib::core
