#pragma once
/// Writing a text file so that a reader never sees half of it: the content goes to a
/// temporary file in the same folder, is flushed to disk (fsync) and renamed over the
/// final name; and reading a whole file. A failure (unwritable folder, full disk) leaves any previous file intact.
#include <cstdio>
#include <functional>
#include <string>

namespace oneshot_calib::core {

/// Calls write(file) on the temporary, then publishes it as `path`. Throws IoError
/// naming `path` on any failure (the temporary is removed).
void writeTextFile(const std::string& path, const std::function<void(std::FILE*)>& write);
/// writeTextFile of `text`.
void writeTextFile(const std::string& path, const std::string& text);

/// The whole content of the file; throws IoError naming `path` when it cannot be read.
std::string readTextFile(const std::string& path);

}  // namespace oneshot_calib::core
