#pragma once
/// The output folder of calibrations, written so that a reader never sees a half-written
/// calibration nor a mix of two, and a failed or killed write never loses the last good one
/// (docs/robustness.md, "Calibration outputs"):
///
///   DIR/calibrations/<UTC time>-<n>/   one folder per calibration, e.g. 20261215T093000Z-000/
///   DIR/latest   -> calibrations/<id>  the newest complete calibration (symlink)
///   DIR/previous -> calibrations/<id>  the one before it
///   DIR/<name>   -> latest/<name>      each file's fixed path (calib_cam_to_cam.txt, left.yaml, ...)
///
/// A calibration's files are written (each temporary, fsynced, renamed) into
/// calibrations/<id>.partial/, which is then renamed to calibrations/<id>; only then is
/// `previous` set to the old target of `latest` and `latest` swapped to the new folder (a
/// symlink made under a temporary name and renamed over, fsynced). The fixed links always
/// point into `latest`, so all of them show one calibration at any moment. The
/// kKeptCalibrations newest folders are kept (never the targets of latest or previous
/// pruned). Regular files of the former flat layout (DIR/left.yaml ...) are first adopted
/// as a calibration of their own, so switching layouts loses nothing either.
/// One writer per DIR at a time; left-overs of a killed writer (*.partial, temporary links)
/// are removed by the next one.
#include <functional>
#include <string>
#include <vector>

namespace oneshot_calib::core {

/// Calibration folders kept under DIR/calibrations/ (the newest ones).
constexpr int kKeptCalibrations = 3;

/// One file of a calibration: its name in the folder and what writes it to a path.
struct CalibrationFile {
  std::string name;
  std::function<void(const std::string& path)> write;
};

/// Called after each entry the writer makes visible (a file, the folder's rename, a link),
/// with the number made so far: the fault-injection point of the kill test
/// (the tools' ONESHOT_CALIB_FAULT_AFTER_FILES).
using CalibrationWriteHook = std::function<void(int entries)>;

/// What publishCalibration wrote.
struct PublishedCalibration {
  std::string folder;              ///< DIR/calibrations/<id>
  std::vector<std::string> paths;  ///< the fixed paths DIR/<name>, in the order of the files
};

/// Writes `files` as the new latest calibration of `dir` (created if missing). Throws
/// IoError naming the path that cannot be written; the previous calibration is then
/// still the latest, untouched.
PublishedCalibration publishCalibration(const std::string& dir, const std::vector<CalibrationFile>& files,
                                        const CalibrationWriteHook& hook = {});

}  // namespace oneshot_calib::core
