// sensitivity: the one-shot calibration's sensitivity to fx, cx, cy of the left camera or
// to the baseline (issue 11, the paper's figures): the parameter held at each value of a
// grid around the free solution, everything else re-solved; CSV, PNG plot and a table.
// The points run one after another, each warm-started from its neighbour, or as
// candidates of a refinement stage (--executor local|slurm, cached in --cache), each
// from the free solution. docs/refinement.md. No ROS master needed.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "oneshot_calib/calibration/calibration_options_schema.h"
#include "oneshot_calib/errors.h"
#include "oneshot_calib/io/text_file.h"
#include "oneshot_calib/refinement/calibration_inputs.h"
#include "oneshot_calib/refinement/sensitivity_options_schema.h"
#include "oneshot_calib/refinement/slurm_options_schema.h"
#include "oneshot_calib/refinement/stage_worker.h"
#include "support/calibration_input.h"
#include "support/command_line.h"
#include "support/image_sources.h"
#include "support/line_plot.h"
#include "support/progress_bar.h"
#include "support/stage_execution.h"

using namespace oneshot_calib;
namespace fs = std::filesystem;

namespace {

tools::ToolUsage usage() {
  tools::ToolUsage usage(
      "sensitivity (--left L.png --right R.png | --kitti-raw DRIVE_DIR | --bag FILE --left-topic T --right-topic T | "
      "--detections LEFT.json,RIGHT.json) --parameter fx|cx|cy|baseline --out DIR [options]",
      "Sensitivity of the one-shot stereo calibration to one parameter: held at each grid value (default\n"
      "the free value +-10 px in steps of 1 px, baseline +-10 mm in steps of 1 mm), everything else re-solved.\n"
      "Writes DIR/sensitivity_NAME.csv and DIR/sensitivity_NAME.png, prints the table.");
  tools::addCalibrationInputOptions(usage)
      .option("out", "DIR", "output folder, created if missing (required)")
      .option("executor", "none|local|slurm",
              "none: one point after another, each from its neighbour; local, slurm: candidates of a stage, each "
              "from the free solution, cached in --cache",
              "none")
      .option("jobs", "N", "threads of --executor local", "1")
      .option("cache", "DIR", "the cache of --executor local|slurm (shared by every node for slurm)")
      .alias("square", "square_m", "M")
      .options("sensitivity options", core::SensitivityOptions())
      .options("calibration options", core::CalibrationOptions())
      .options("Slurm options (--executor slurm)", core::SlurmOptions());
  return usage;
}

std::vector<core::CandidateResult> runStage(const tools::CommandLine& args, const std::string& executor,
                                            const core::CandidateStage& stage) {
  const core::CandidateCache cache(fs::absolute(args.value("cache")).string(), stage.inputs_hash);
  const std::unique_ptr<core::CandidateExecutor> run =
      tools::makeExecutor(args, executor, executor == "local" ? core::stageEvaluator(stage) : core::CandidateEvaluator());
  std::vector<core::CandidateResult> results = run->run(stage, cache, tools::printProgress);
  std::printf("cache %s: %d evaluations recorded for inputs %s\n", cache.dir().c_str(), cache.evaluationCount(),
              stage.inputs_hash.c_str());
  return results;
}

void writeCsv(const std::string& path, const std::string& name, const std::vector<core::CandidateResult>& points) {
  std::string text = name + ",error,evaluation_s";
  const core::CandidateResult* columns = nullptr;
  for (const core::CandidateResult& p : points)
    if (!p.failed() && !columns) columns = &p;
  if (columns)
    for (const auto& [key, value] : columns->values) text += "," + key;
  text += "\n";
  for (const core::CandidateResult& p : points) {
    std::string error = p.error;
    for (char& c : error)
      if (c == ',' || c == '"') c = ';';
    text += core::optionText(p.candidate.values.front().second) + "," + error + "," + core::optionText(p.evaluation_s);
    if (columns)
      for (const auto& [key, unused] : columns->values) text += "," + (p.failed() ? "" : core::optionText(p.value(key)));
    text += "\n";
  }
  core::writeTextFile(path, text);
}

/// RMS change against the probed value, +-1 and +-3 sigma of the free solution, and for
/// the baseline the relative pitch on the second axis.
cv::Mat plot(const core::SensitivityAnalysis& analysis, const std::string& name, const std::string& parameter,
             const std::vector<core::CandidateResult>& points) {
  const bool baseline = parameter == "baseline";
  const double scale = baseline ? 1e3 : 1.0;  // the baseline in mm
  tools::PlotSeries rms{{}, {200, 80, 0}, "RMS - free RMS", true};
  tools::PlotSeries pitch{{}, {0, 140, 0}, "pitch ry (right axis)", true, true};
  for (const core::CandidateResult& p : points) {
    if (p.failed()) continue;
    rms.points.emplace_back(p.candidate.values.front().second * scale, p.value("delta_rms_px"));
    pitch.points.emplace_back(p.candidate.values.front().second * scale, p.value("pitch_deg"));
  }
  const double value = analysis.freeValue(name) * scale, sigma = analysis.freeSigma(name) * scale;
  std::vector<tools::PlotVerticalLine> lines = {{value, {0, 0, 0}, "free solution"},
                                                {value - sigma, {0, 120, 255}, "+-1 sigma"},
                                                {value + sigma, {0, 120, 255}, ""},
                                                {value - 3 * sigma, {0, 0, 220}, "+-3 sigma"},
                                                {value + 3 * sigma, {0, 0, 220}, ""}};
  char title[160];
  std::snprintf(title, sizeof(title), "Sensitivity to %s (free RMS %.4f px)", parameter.c_str(),
                analysis.freeSolution().rms_total_px);
  const std::string x_label = baseline ? "baseline [mm]" : "left " + parameter + " [px]";
  std::vector<tools::PlotSeries> series = {rms};
  if (baseline) series.push_back(pitch);
  return tools::drawLinePlot(series, {title, x_label, "RMS change [px]"}, {900, 600}, false, {NAN, NAN}, lines,
                             "pitch ry [deg]");
}

int run(const tools::CommandLine& args) {
  const std::string out = args.value("out");
  const std::string executor = args.choice("executor", {"none", "local", "slurm"}, "none");
  if (executor != "none" && !args.has("cache")) throw tools::UsageError("--executor " + executor + " needs --cache");
  core::CalibrationProblem problem;
  core::SensitivityOptions options;
  args.apply(&problem.options);
  args.apply(&options);
  problem.boards = tools::readBoardCatalogueOption(args);
  problem.frames = tools::readCalibrationFrames(args, &problem.stereo);
  if (!problem.stereo) throw tools::UsageError("the sensitivity analysis needs both cameras");
  std::printf("%s", tools::boardCountLine(problem.frames, problem.stereo).c_str());
  const std::string name = core::probedName(options.parameter);
  const std::string parameter = core::optionDocs(options).front().default_text;  // "fx" ... "baseline"

  core::CandidateStage stage;
  stage.name = "sensitivity_" + name;
  stage.worker = core::kSensitivityWorker;
  if (executor != "none") {
    tools::stageInputs(
        args.value("cache"), [&](const std::string& dir) { return core::writeCalibrationInputs(dir, problem); },
        &stage);
    problem = core::readCalibrationInputs(stage.inputs_dir);  // what every worker reads
  }
  const core::SensitivityAnalysis analysis(problem);
  std::vector<double> values;
  try {
    values = core::sensitivityGrid(options, analysis.freeValue(name));
  } catch (const core::InvalidInputError& e) {
    throw tools::UsageError(e.what());
  }
  std::printf("free solution: %s = %.6f +- %.6f, RMS %.5f px; %zu grid values\n", name.c_str(),
              analysis.freeValue(name), analysis.freeSigma(name), analysis.freeSolution().rms_total_px,
              values.size());
  std::vector<core::CandidateResult> points;
  if (executor == "none") {
    points = analysis.curve(name, values);
  } else {
    for (const double value : values) stage.candidates.push_back({{{name, value}}});
    points = runStage(args, executor, stage);
  }

  tools::makeDirectories(out);
  const std::string base = (fs::path(out) / ("sensitivity_" + parameter)).string();
  writeCsv(base + ".csv", name, points);
  tools::writeImageFile(base + ".png", plot(analysis, name, parameter, points));
  std::printf("| %12s | %12s | %14s | %10s | %8s |\n", name.c_str(), "RMS [px]", "RMS change [px]", "pitch [deg]",
              "solve [s]");
  double total_s = 0.0;
  for (const core::CandidateResult& p : points) {
    total_s += p.evaluation_s;
    if (p.failed()) {
      std::printf("| %12.6f | failed: %s\n", p.candidate.values.front().second, p.error.c_str());
      continue;
    }
    std::printf("| %12.6f | %12.6f | %+15.6f | %11.6f | %9.3f |\n", p.candidate.values.front().second,
                p.value("rms_total_px"), p.value("delta_rms_px"), p.value("pitch_deg"), p.evaluation_s);
  }
  std::printf("mean solve time per point: %.3f s\nwrote %s.csv\nwrote %s.png\n", total_s / points.size(),
              base.c_str(), base.c_str());
  return tools::kExitSuccess;
}

}  // namespace

int main(int argc, char** argv) { return tools::runTool(argc, argv, usage(), run); }
