#include "oneshot_calib/io/text_file.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include "oneshot_calib/errors.h"

namespace oneshot_calib::core {

void writeTextFile(const std::string& path, const std::function<void(std::FILE*)>& write) {
  const std::string pattern = path + ".tmp.XXXXXX";
  std::vector<char> temporary(pattern.begin(), pattern.end());
  temporary.push_back('\0');
  const int descriptor = mkstemp(temporary.data());
  if (descriptor < 0) throw IoError(path + ": cannot write (" + std::strerror(errno) + ")");
  fchmod(descriptor, 0644);  // mkstemp's 0600 would hide the file from other users
  std::FILE* file = fdopen(descriptor, "w");
  if (file == nullptr) {
    close(descriptor);
    unlink(temporary.data());
    throw IoError(path + ": cannot write (" + std::strerror(errno) + ")");
  }
  try {
    write(file);
  } catch (...) {
    std::fclose(file);
    unlink(temporary.data());
    throw;
  }
  std::string failure;
  if (std::fflush(file) != 0 || std::ferror(file) != 0 || fsync(fileno(file)) != 0) failure = std::strerror(errno);
  if (std::fclose(file) != 0 && failure.empty()) failure = std::strerror(errno);
  if (failure.empty() && std::rename(temporary.data(), path.c_str()) != 0) failure = std::strerror(errno);
  if (!failure.empty()) {
    unlink(temporary.data());
    throw IoError(path + ": write error (" + failure + ")");
  }
}

void writeTextFile(const std::string& path, const std::string& text) {
  writeTextFile(path, [&](std::FILE* file) { std::fwrite(text.data(), 1, text.size(), file); });
}

std::string readTextFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path + ": cannot read (" + std::strerror(errno) + ")");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw IoError(path + ": read error");
  return text.str();
}

}  // namespace oneshot_calib::core
