#pragma once
/// The "u v" lines that convert_points reads on stdin and writes on stdout [px].
#include <optional>
#include <string>

#include <Eigen/Core>

namespace oneshot_calib::core {

/// The point of one line: two numbers separated by blanks, "nan" allowed (the tool's
/// own output for a point without an image), infinities and hex floats not; no other
/// text. std::nullopt for a blank line. Throws InvalidInputError "stdin line `number`:
/// ..." for anything else.
std::optional<Eigen::Vector2d> parsePointLine(const std::string& line, int number);

}  // namespace oneshot_calib::core
