#include "oneshot_calib/io/point_line.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "oneshot_calib/errors.h"

namespace oneshot_calib::core {
namespace {

/// A decimal number or nan, the whole of `text`.
bool parseNumber(const std::string& text, double* value) {
  if (text.find_first_of("xX") != std::string::npos) return false;
  char* end = nullptr;
  *value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && !std::isinf(*value);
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
