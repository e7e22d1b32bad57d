#pragma once
/// The board catalogue file (docs/calibration.md, "Board catalogue"):
///
///   boards:                      # inner corners; a grid matches in either orientation
///     - {rows: 7, cols: 11, square_m: 0.0995}
///     - {rows: 5, cols: 13, square_m: 0.05}
///
/// Read through the structured-text guard (structured_text.h) before cv::FileStorage.
#include <string>

#include "oneshot_calib/calibration/board_catalogue.h"

namespace oneshot_calib::core {

/// Reads and checks a catalogue. Throws IoError naming the file for a missing,
/// unreadable or malformed file, and naming the file and the entry (index and
/// content) for an unknown key, a missing or non-integer rows / cols, a non-number
/// square_m, or an entry BoardCatalogue rejects (rows or cols < 2, a square that is
/// not finite and positive, a grid given twice).
BoardCatalogue readBoardCatalogue(const std::string& path);

}  // namespace oneshot_calib::core
