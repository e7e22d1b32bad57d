#pragma once
/// A folder of the refinement's cache that is either absent or complete: filled in a
/// temporary folder beside it and renamed when done, so that a run killed while filling
/// leaves nothing that a later run trusts (RectifiedDriveCache, CommandOdometry).
#include <functional>
#include <string>

namespace oneshot_calib::core {

/// final_dir if it exists; else fill(TEMPORARY) on a fresh temporary folder, renamed to
/// final_dir (when another process got there first, its folder is kept and ours
/// removed). Returns final_dir. Throws IoError naming a folder that cannot be made, and
/// what fill throws (the temporary folder then removed).
std::string completeFolder(const std::string& final_dir, const std::function<void(const std::string&)>& fill);

}  // namespace oneshot_calib::core
