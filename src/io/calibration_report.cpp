#include "oneshot_calib/io/calibration_report.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/io/text_file.h"

namespace oneshot_calib::core {
namespace {

/// A YAML float that every reader resolves as a number: a mantissa with a point
/// ("1.0e-05", not "1e-05", for YAML 1.1 readers), ".nan" and ".inf" spelt as YAML does.
std::string number(double value) {
  if (std::isnan(value)) return ".nan";
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  char text[32];
  std::snprintf(text, sizeof(text), "%.12g", value);
  std::string out = text;
  const size_t exponent = out.find('e');
  if (exponent != std::string::npos && out.find('.') == std::string::npos) out.insert(exponent, ".0");
  return out;
}

std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

/// "{fx: {value: v, sigma: s, board_sigma: b}, ...}" for the parameters of one group
/// (board_sigma when computed).
std::string parameterGroup(const CalibrationResult& result, const std::string& group) {
  std::string out = "{";
  for (const ParameterEstimate& p : result.parameters) {
    if (p.group != group) continue;
    if (out.size() > 1) out += ", ";
    out += p.name + ": {value: " + number(p.value) + ", sigma: " + number(p.sigma);
    if (result.board_sigmas) out += ", board_sigma: " + number(p.board_sigma);
    out += "}";
  }
  return out + "}";
}

/// "{fx: shift, ...}" of one group's parameters.
std::string shiftGroup(const CalibrationResult& result, const BoardInfluence& influence, const std::string& group) {
  std::string out = "{";
  for (size_t i = 0; i < result.parameters.size(); ++i) {
    if (result.parameters[i].group != group) continue;
    if (out.size() > 1) out += ", ";
    out += result.parameters[i].name + ": " + number(influence.shift[i]);
  }
  return out + "}";
}

std::string stringList(const std::vector<std::string>& items) {
  std::string out = "[";
  for (size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + quoted(items[i]);
  return out + "]";
}

std::vector<std::string> groups(const CalibrationResult& result) {
  if (result.stereo) return {"left", "right", "extrinsics"};
  return {"left"};
}

}  // namespace

std::string calibrationReportYaml(const CalibrationResult& result) {
  std::ostringstream out;
  // The version directive is what cv::FileStorage recognises YAML by.
  out << "%YAML 1.2\n---\n";
  out << "parameters:\n";
  for (const std::string& group : groups(result)) out << "  " << group << ": " << parameterGroup(result, group) << "\n";
  out << "rms_px: {left: " << number(result.rms_left_px);
  if (result.stereo) out << ", right: " << number(result.rms_right_px);
  out << ", total: " << number(result.rms_total_px) << "}\n";
  out << "boards:" << (result.boards.empty() ? " []" : "") << "\n";
  for (const BoardResidual& b : result.boards) {
    out << "  - {id: " << b.board_id << ", frame: " << b.frame << ", camera: " << cameraName(b.camera) << ", rows: " << b.rows
        << ", cols: " << b.cols << ", square_m: " << number(b.square_m);
    if (b.row_offset != 0 || b.col_offset != 0) out << ", row_offset: " << b.row_offset << ", col_offset: " << b.col_offset;
    out << ", rms_px: " << number(b.rms_px) << ", outlier: " << (b.outlier ? "true" : "false") << "}\n";
  }
  out << "left_out_boards:" << (result.left_out_boards.empty() ? " []" : "") << "\n";
  for (const LeftOutBoard& b : result.left_out_boards)
    out << "  - {id: " << b.board_id << ", frame: " << b.frame << ", camera: " << cameraName(b.camera) << ", rows: " << b.rows
        << ", cols: " << b.cols << ", reason: " << quoted(b.reason) << "}\n";
  out << "weakly_constrained: " << stringList(result.weakly_constrained) << "\n";
  out << "warnings: " << stringList(result.warnings) << "\n";
  if (!result.leave_one_out.empty()) {
    out << "leave_one_board_out:\n";
    for (const BoardInfluence& influence : result.leave_one_out) {
      const BoardPoseEstimate& pose = result.board_poses.at(influence.target);
      out << "  - {target: " << influence.target << ", frame: " << pose.frame << ", left_id: " << pose.left_id
          << ", right_id: " << pose.right_id << ", solved: " << (influence.solved ? "true" : "false");
      if (influence.solved) {
        out << ", shift: {";
        bool first = true;
        for (const std::string& group : groups(result)) {
          out << (first ? "" : ", ") << group << ": " << shiftGroup(result, influence, group);
          first = false;
        }
        out << "}";
      } else {
        out << ", reason: " << quoted(influence.reason);
      }
      out << "}\n";
    }
  }
  return out.str();
}

void writeCalibrationReport(const std::string& path, const CalibrationResult& result) {
  const std::string yaml = calibrationReportYaml(result);
  writeTextFile(path, [&](std::FILE* file) { std::fputs(yaml.c_str(), file); });
}

}  // namespace oneshot_calib::core
