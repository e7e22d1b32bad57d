#include "oneshot_calib/refinement/grid_search_report.h"

#include "oneshot_calib/errors.h"
#include "oneshot_calib/io/option_schema.h"
#include "oneshot_calib/refinement/grid_search.h"

namespace oneshot_calib::core {
namespace {

/// summary key -> the result's value name.
const std::vector<std::pair<std::string, std::string>>& summaryKeys() {
  static const std::vector<std::pair<std::string, std::string>> keys = {
      {"fx", "fx0"},           {"cx", "cx0"},           {"cy", "cy0"},
      {"baseline_m", "baseline_m"}, {"rms_px", "rms_total_px"}, {"t_err_pct", "t_err_pct"},
      {"r_err_deg_per_100m", "r_err_deg_per_100m"}};
  return keys;
}

std::string summaryBlock(const std::string& name, const CandidateResult& result) {
  if (result.failed()) throw InvalidInputError(name + " candidate " + result.candidate.text() + " failed: " + result.error);
  std::string text = name + ":\n";
  for (const auto& [key, value] : summaryKeys()) text += "  " + key + ": " + optionText(result.value(value)) + "\n";
  return text;
}

}  // namespace

std::string gridSummaryYaml(const CandidateResult& start, const CandidateResult& refined, int candidates_evaluated,
                            double wall_s) {
  return summaryBlock("start", start) + summaryBlock("refined", refined) +
         "candidates_evaluated: " + std::to_string(candidates_evaluated) + "\nwall_s: " + optionText(wall_s) + "\n";
}

std::string gridCandidatesCsv(const std::vector<CandidateResult>& results, const std::vector<std::string>& drives) {
  std::vector<std::string> columns = {"rms_total_px", "t_err_pct", "r_err_deg_per_100m"};
  for (const std::string& drive : drives) {
    columns.push_back("t_err_pct." + drive);
    columns.push_back("r_err_deg_per_100m." + drive);
  }
  std::string text;
  for (const char* name : gridParameterNames()) text += std::string(name) + ",";
  text += "error,evaluation_s";
  for (const std::string& column : columns) text += "," + column;
  text += "\n";
  for (const CandidateResult& result : results) {
    for (const auto& [name, value] : result.candidate.values) text += optionText(value) + ",";
    std::string error = result.error;
    for (char& c : error)
      if (c == ',' || c == '"' || c == '\n') c = ';';
    text += error + "," + optionText(result.evaluation_s);
    for (const std::string& column : columns) text += "," + (result.failed() ? "" : optionText(result.value(column)));
    text += "\n";
  }
  return text;
}

}  // namespace oneshot_calib::core
