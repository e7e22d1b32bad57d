#include "oneshot_calib/calibration/calibration_summary.h"

#include <cstdio>

namespace oneshot_calib::core {
namespace {

std::string format(const char* pattern, double a, double b = 0.0) {
  char text[96];
  std::snprintf(text, sizeof(text), pattern, a, b);
  return text;
}

std::string parameterLine(const ParameterEstimate& p, bool board_sigmas) {
  std::string line = "  " + p.fullName();
  line.resize(16, ' ');
  line += format("%14.7g", p.value);
  if (p.fixed) return line + "   (fixed)\n";
  line += format(" +- %-11.3g", p.sigma);
  if (board_sigmas) line += format(" board +- %-11.3g", p.board_sigma);
  if (p.weakly_constrained) line += " weak: " + p.weak_reason;
  return line + "\n";
}

}  // namespace

std::string calibrationSummary(const CalibrationResult& result) {
  std::string out = result.stereo ? "stereo calibration" : "mono calibration (left camera)";
  out += format(": %.0f residuals, %.0f free parameters, ", result.num_residuals, result.num_free_parameters);
  out += format("%.0f iterations, %.3f s\n", result.iterations, result.solve_time_s);
  if (result.board_sigmas) out += "parameters: value +- formal sigma, board +- board-level (jackknife) sigma\n";
  for (const ParameterEstimate& p : result.parameters) out += parameterLine(p, result.board_sigmas);
  out += format("rms [px]: left %.4f", result.rms_left_px);
  if (result.stereo) out += format(", right %.4f", result.rms_right_px);
  out += format(", total %.4f\n", result.rms_total_px);
  for (const BoardResidual& b : result.boards) {
    if (!b.outlier) continue;
    out += "outlier board: " + std::string(cameraName(b.camera)) + " board " + std::to_string(b.board_id) + " (frame " +
           std::to_string(b.frame) + ", " + std::to_string(b.rows) + "x" + std::to_string(b.cols) +
           format("), rms %.3f px\n", b.rms_px);
  }
  out += "weakly constrained:";
  for (const std::string& name : result.weakly_constrained) out += " " + name;
  out += result.weakly_constrained.empty() ? " none\n" : "\n";
  for (const std::string& warning : result.warnings) out += "warning: " + warning + "\n";
  return out;
}

}  // namespace oneshot_calib::core
