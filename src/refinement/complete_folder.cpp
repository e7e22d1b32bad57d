#include "oneshot_calib/refinement/complete_folder.h"

#include <unistd.h>

#include <atomic>
#include <filesystem>

#include "oneshot_calib/errors.h"

namespace fs = std::filesystem;

namespace oneshot_calib::core {

std::string completeFolder(const std::string& final_dir, const std::function<void(const std::string&)>& fill) {
  if (fs::is_directory(final_dir)) return final_dir;
  static std::atomic<long> counter{0};
  const fs::path path(final_dir);
  const fs::path temporary =
      path.parent_path() / ("tmp." + path.filename().string() + "." + std::to_string(getpid()) + "." +
                            std::to_string(counter++));
  std::error_code error;
  fs::remove_all(temporary, error);
  fs::create_directories(temporary, error);
  if (error) throw IoError(temporary.string() + ": cannot create directory");
  try {
    fill(temporary.string());
  } catch (...) {
    fs::remove_all(temporary, error);
    throw;
  }
  fs::rename(temporary, path, error);
  if (error) {
    fs::remove_all(temporary, error);
    if (!fs::is_directory(path)) throw IoError(final_dir + ": cannot create");
  }
  return final_dir;
}

}  // namespace oneshot_calib::core
