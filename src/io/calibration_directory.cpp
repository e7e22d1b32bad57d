#include "oneshot_calib/io/calibration_directory.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/io/number_text.h"
#include "oneshot_calib/io/text_file.h"

namespace oneshot_calib::core {
namespace {

namespace fs = std::filesystem;

constexpr const char* kFolders = "calibrations";
constexpr const char* kLatest = "latest";
constexpr const char* kPrevious = "previous";
/// Suffix of a calibration folder being written.
constexpr const char* kPartial = ".partial";
/// Suffix of a link being made before it is renamed over its final name.
constexpr const char* kTemporaryLink = ".link.tmp";

bool endsWith(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

[[noreturn]] void fail(const fs::path& path, const std::string& what, int error) {
  throw IoError(path.string() + ": " + what + " (" + std::strerror(error) + ")");
}

void syncFolder(const fs::path& folder) {
  const int descriptor = open(folder.c_str(), O_RDONLY | O_DIRECTORY);
  if (descriptor < 0) fail(folder, "cannot open folder", errno);
  const int synced = fsync(descriptor);
  const int error = errno;
  close(descriptor);
  if (synced != 0) fail(folder, "cannot sync folder", error);
}

/// The target of the symlink `link`; "" if it is none.
std::string linkTarget(const fs::path& link) {
  std::error_code error;
  const fs::path target = fs::read_symlink(link, error);
  return error ? std::string() : target.string();
}

/// Points `link` at `target` in one step: a symlink made under a temporary name is
/// renamed over `link`.
void replaceLink(const fs::path& link, const std::string& target) {
  const std::string temporary = link.string() + kTemporaryLink;
  unlink(temporary.c_str());
  if (symlink(target.c_str(), temporary.c_str()) != 0) fail(link, "cannot create link", errno);
  if (std::rename(temporary.c_str(), link.c_str()) != 0) {
    const int error = errno;
    unlink(temporary.c_str());
    fail(link, "cannot replace", error);
  }
}

/// "20261215T093000Z", now.
std::string utcStamp() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof(text), "%Y%m%dT%H%M%SZ", &utc);
  return text;
}

/// Makes the empty folder FOLDERS/<id>.partial of a new calibration; returns the id, which
/// sorts after every id already there of the same second (so names sort by age).
std::string makePartialFolder(const fs::path& folders) {
  const std::string stamp = utcStamp() + "-";
  constexpr int kIdsPerSecond = 1000;
  int next = 0;
  std::error_code ignored;
  for (const fs::directory_entry& entry : fs::directory_iterator(folders, ignored)) {
    const std::string name = entry.path().filename().string();
    long long n = 0;
    if (name.rfind(stamp, 0) == 0 && parseInteger(name.substr(stamp.size(), 3), &n)) {
      next = std::max(next, static_cast<int>(n) + 1);
    }
  }
  for (int n = next; n < kIdsPerSecond; ++n) {
    char id[48];
    std::snprintf(id, sizeof(id), "%s%03d", stamp.c_str(), n);
    if (mkdir((folders / (id + std::string(kPartial))).c_str(), 0755) == 0) return id;
    if (errno != EEXIST) fail(folders / id, "cannot create folder", errno);
  }
  throw IoError(folders.string() + ": more than 1000 calibrations in one second");
}

/// Writes the files that have a writer into a new calibration folder; returns its id.
std::string writeFolder(const fs::path& folders, const std::vector<CalibrationFile>& files,
                        const std::function<void()>& made) {
  const std::string id = makePartialFolder(folders);
  const fs::path partial = folders / (id + std::string(kPartial));
  try {
    for (const CalibrationFile& file : files) {
      if (!file.write) continue;
      file.write((partial / file.name).string());
      made();
    }
    syncFolder(partial);
    if (std::rename(partial.c_str(), (folders / id).c_str()) != 0) fail(folders / id, "cannot rename", errno);
    syncFolder(folders);
  } catch (...) {
    std::error_code ignored;
    fs::remove_all(partial, ignored);
    throw;
  }
  made();
  return id;
}

/// Removes what a killed writer left: *.partial folders and temporary links.
void removeLeftovers(const fs::path& root, const fs::path& folders) {
  std::error_code ignored;
  for (const fs::path& folder : {root, folders}) {
    for (const fs::directory_entry& entry : fs::directory_iterator(folder, ignored)) {
      const std::string name = entry.path().filename().string();
      if (endsWith(name, kPartial) || endsWith(name, kTemporaryLink)) fs::remove_all(entry.path(), ignored);
    }
  }
}

/// The content of the file at `path`; throws IoError if it cannot be read.
std::string fileContent(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw IoError(path.string() + ": cannot read");
  return text.str();
}

/// Regular files at the fixed paths (the former flat layout, or files put there by
/// hand) become a calibration folder of their own and the latest one, each replaced by
/// its link; their content is never lost nor mixed with another calibration's.
void adoptRegularFiles(const fs::path& root, const fs::path& folders, const std::vector<CalibrationFile>& files,
                       const std::function<void()>& made) {
  std::vector<CalibrationFile> copies;
  for (const CalibrationFile& file : files) {
    const fs::path path = root / file.name;
    std::error_code error;
    if (!fs::is_regular_file(fs::symlink_status(path, error))) continue;
    const std::string content = fileContent(path);
    copies.push_back({file.name, [content](const std::string& copy) {
                        writeTextFile(copy, [&](std::FILE* out) { std::fwrite(content.data(), 1, content.size(), out); });
                      }});
  }
  if (copies.empty()) return;
  const std::string id = writeFolder(folders, copies, made);
  replaceLink(root / kLatest, std::string(kFolders) + "/" + id);
  made();
  for (const CalibrationFile& copy : copies) {
    replaceLink(root / copy.name, std::string(kLatest) + "/" + copy.name);
    made();
  }
  syncFolder(root);
}

/// Removes all but the kKeptCalibrations newest folders and those in `keep`. A folder
/// that cannot be removed stays (it holds an old calibration, nothing is lost).
void prune(const fs::path& folders, const std::set<std::string>& keep) {
  std::vector<std::string> names;
  std::error_code ignored;
  for (const fs::directory_entry& entry : fs::directory_iterator(folders, ignored)) {
    const std::string name = entry.path().filename().string();
    if (!endsWith(name, kPartial) && entry.is_directory(ignored)) names.push_back(name);
  }
  std::sort(names.rbegin(), names.rend());
  for (size_t i = kKeptCalibrations; i < names.size(); ++i) {
    if (keep.count(names[i]) == 0) fs::remove_all(folders / names[i], ignored);
  }
}

}  // namespace

PublishedCalibration publishCalibration(const std::string& dir, const std::vector<CalibrationFile>& files,
                                        const CalibrationWriteHook& hook) {
  const fs::path root(dir);
  const fs::path folders = root / kFolders;
  std::error_code error;
  fs::create_directories(folders, error);
  if (error || !fs::is_directory(folders)) {
    throw IoError(folders.string() + ": cannot create directory (" +
                  (error ? error.message() : std::string("not a directory")) + ")");
  }
  removeLeftovers(root, folders);
  int entries = 0;
  const std::function<void()> made = [&] {
    if (hook) hook(++entries);
  };
  adoptRegularFiles(root, folders, files, made);

  const std::string id = writeFolder(folders, files, made);
  const std::string old = linkTarget(root / kLatest);
  if (!old.empty()) {
    replaceLink(root / kPrevious, old);
    made();
  }
  PublishedCalibration published{(folders / id).string(), {}};
  for (const CalibrationFile& file : files) {
    const std::string target = std::string(kLatest) + "/" + file.name;
    if (linkTarget(root / file.name) != target) {
      replaceLink(root / file.name, target);
      made();
    }
    if (file.write) published.paths.push_back((root / file.name).string());
  }
  replaceLink(root / kLatest, std::string(kFolders) + "/" + id);
  syncFolder(root);
  made();
  prune(folders, {id, fs::path(old).filename().string()});
  return published;
}

}  // namespace oneshot_calib::core
