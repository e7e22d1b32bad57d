#pragma once
/// The readers that take a path get the fuzz input through a file of this process's own.
#include <cstddef>
#include <cstdint>
#include <string>

namespace oneshot_calib::fuzz {

/// Writes data to a file named after `name` and the process id in the temporary
/// folder (rewritten on each call) and returns its path.
std::string inputFile(const std::string& name, const uint8_t* data, size_t size);

}  // namespace oneshot_calib::fuzz
