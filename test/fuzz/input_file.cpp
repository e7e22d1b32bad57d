#include "input_file.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>

namespace oneshot_calib::fuzz {

std::string inputFile(const std::string& name, const uint8_t* data, size_t size) {
  const char* tmp = std::getenv("TMPDIR");
  const std::string path = std::string(tmp != nullptr ? tmp : "/tmp") + "/oneshot_fuzz_" + std::to_string(getpid()) +
                           "_" + name;
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr || std::fwrite(data, 1, size, file) != size || std::fclose(file) != 0) std::abort();
  return path;
}

}  // namespace oneshot_calib::fuzz
