#include "oneshot_calib/io/number_text.h"

#include <cctype>
#include <cerrno>
#include <cstdlib>

namespace oneshot_calib::core {
namespace {

/// strtod and strtol skip leading blanks and strtod reads hex: neither is a number here.
bool plainNumberStart(const std::string& text) {
  if (text.empty() || std::isspace(static_cast<unsigned char>(text.front()))) return false;
  return text.find_first_of("xXpP") == std::string::npos;
}

}  // namespace

bool parseDecimal(const std::string& text, double* value) {
  if (!plainNumberStart(text)) return false;
  char* end = nullptr;
  // strtod, not stod: a subnormal number (which "%e" may write) is a number.
  const double parsed = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size()) return false;
  *value = parsed;
  return true;
}

bool parseInteger(const std::string& text, long long* value) {
  if (!plainNumberStart(text)) return false;
  char* end = nullptr;
  errno = 0;
  const long long parsed = std::strtoll(text.c_str(), &end, 10);
  if (end != text.c_str() + text.size() || errno == ERANGE) return false;
  *value = parsed;
  return true;
}

}  // namespace oneshot_calib::core
