#pragma once
/// The one parser of numbers written as text: options (flags, --config, ROS parameters),
/// the calibration and pose files, convert_points' stdin. The number is the whole text:
/// nothing before or after it ("12abc", "1.5x", " 3", "640x480junk" are no numbers), decimal
/// only (no hex floats), integers without overflow.
#include <string>

namespace oneshot_calib::core {

/// A decimal number ("-1.5e3"); also "inf", "-inf" and "nan", which callers reject
/// where they mean no number. False if `text` is anything else.
bool parseDecimal(const std::string& text, double* value);
/// A decimal integer with an optional sign; false if it is none or overflows long long.
bool parseInteger(const std::string& text, long long* value);

}  // namespace oneshot_calib::core
