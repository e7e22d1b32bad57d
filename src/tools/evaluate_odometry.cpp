// evaluate_odometry: the KITTI odometry metric of estimated trajectories against their
// ground truth, as the devkit computes it (core odometry/odometry_metric.h), with its
// output files and plots. No ROS master needed.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/odometry/devkit_files.h"
#include "oneshot_calib/odometry/odometry_metric.h"
#include "support/command_line.h"
#include "support/image_sources.h"
#include "support/line_plot.h"

using namespace oneshot_calib;
namespace fs = std::filesystem;

namespace {

tools::ToolUsage usage() {
  tools::ToolUsage usage(
      "evaluate_odometry --gt GT_DIR_OR_FILE --result RESULT_DIR_OR_FILE [--sequences 00,05] [--out DIR]",
      "The KITTI odometry metric as the devkit computes it: t_err [%] and r_err [deg/100 m] per sequence and\n"
      "pooled; with --out the devkit's errors/, plot_error/, stats.txt and PNG plots.");
  usage.option("gt", "GT_DIR_OR_FILE", "ground-truth poses: a file, or a folder of NN.txt (required)")
      .option("result", "RESULT_DIR_OR_FILE", "estimated poses: a file, or a folder of NN.txt (required)")
      .option("sequences", "00,05", "the sequences of the folders to evaluate", "every NN.txt of --result")
      .option("out", "DIR", "write the devkit's files and plots there");
  return usage;
}

struct Sequence {
  std::string name;  ///< e.g. "00"
  fs::path truth, result;
};

/// The sequences to evaluate: one pair of files, or NN.txt of the result folder (all, or
/// those of --sequences) with the same names in the ground-truth folder.
std::vector<Sequence> sequences(const tools::CommandLine& args) {
  const fs::path truth = args.value("gt"), result = args.value("result");
  if (!fs::exists(truth)) throw core::IoError(truth.string() + ": no such file or folder");
  if (!fs::exists(result)) throw core::IoError(result.string() + ": no such file or folder");
  if (fs::is_regular_file(truth) != fs::is_regular_file(result))
    throw tools::UsageError("--gt and --result must both be files or both be folders");
  if (fs::is_regular_file(truth)) return {{result.stem().string(), truth, result}};
  std::vector<std::string> names;
  if (args.has("sequences")) {
    std::stringstream list(args.value("sequences"));
    for (std::string name; std::getline(list, name, ',');) {
      if (name.empty()) throw tools::UsageError("--sequences: empty name in '" + args.value("sequences") + "'");
      names.push_back(name);
    }
  } else {
    for (const fs::directory_entry& entry : fs::directory_iterator(result)) {
      if (entry.path().extension() == ".txt") names.push_back(entry.path().stem().string());
    }
    std::sort(names.begin(), names.end());
    if (names.empty()) throw core::IoError(result.string() + ": no result files (NN.txt)");
  }
  std::vector<Sequence> found;
  for (const std::string& name : names) {
    const Sequence sequence{name, truth / (name + ".txt"), result / (name + ".txt")};
    if (!fs::is_regular_file(sequence.result)) throw core::IoError(sequence.result.string() + ": no such file");
    if (!fs::is_regular_file(sequence.truth))
      throw core::IoError(sequence.truth.string() + ": no ground truth for sequence " + name);
    found.push_back(sequence);
  }
  return found;
}

void printRow(const std::string& name, const std::string& frames, const core::MeanError& mean) {
  std::printf("| %-22s | %7s | %8d | %9.4f | %16.4f |\n", name.c_str(), frames.c_str(), mean.segments,
              mean.t_err_percent(), mean.r_err_deg_per_100m());
}

std::vector<cv::Point2d> binPoints(const std::vector<core::BinnedError>& bins, bool rotation) {
  std::vector<cv::Point2d> points;
  for (const core::BinnedError& bin : bins) {
    points.emplace_back(bin.bin, rotation ? bin.r_err_rad_per_m * 180.0 / M_PI * 100.0 : 100.0 * bin.t_err);
  }
  return points;
}

/// The devkit's figures as PNG: the path from above (x right, z forward) and the
/// errors against segment length and speed.
void writePlots(const fs::path& out, const std::string& name, const core::PoseSequence& truth,
                const core::PoseSequence& estimate, const std::vector<core::SegmentError>& errors) {
  const cv::Size size(800, 600);
  tools::PlotSeries truth_path{{}, {0, 0, 230}, "Ground truth"}, estimate_path{{}, {200, 80, 0}, "Estimate"};
  for (size_t i = 0; i < truth.size(); ++i) {
    truth_path.points.emplace_back(truth[i](0, 3), truth[i](2, 3));
    estimate_path.points.emplace_back(estimate[i](0, 3), estimate[i](2, 3));
  }
  tools::writeImageFile((out / "plot_path" / (name + ".png")).string(),
                  tools::drawLinePlot({truth_path, estimate_path}, {"Sequence " + name, "x [m]", "z [m]"}, size, true,
                                      {0.0, 0.0}));
  const std::vector<core::BinnedError> by_length = core::errorsByLength(errors);
  const std::vector<core::BinnedError> by_speed = core::errorsBySpeed(errors);
  const struct {
    const char* suffix;
    const std::vector<core::BinnedError>& bins;
    bool rotation;
    const char* x_label;
  } figures[] = {{"tl", by_length, false, "Path length [m]"},
                 {"rl", by_length, true, "Path length [m]"},
                 {"ts", by_speed, false, "Speed [km/h]"},
                 {"rs", by_speed, true, "Speed [km/h]"}};
  for (const auto& figure : figures) {
    tools::PlotSeries series{binPoints(figure.bins, figure.rotation), {0, 0, 230}, "", true};
    if (figure.suffix[1] == 's') {
      for (cv::Point2d& point : series.points) point.x *= 3.6;  // the devkit plots km/h
    }
    const std::string y_label = figure.rotation ? "Rotation error [deg/100 m]" : "Translation error [%]";
    tools::writeImageFile((out / "plot_error" / (name + "_" + figure.suffix + ".png")).string(),
                    tools::drawLinePlot({series}, {"Sequence " + name, figure.x_label, y_label}, size));
  }
}

int run(const tools::CommandLine& args) {
  const std::vector<Sequence> list = sequences(args);
  const fs::path out = args.valueOr("out", "");
  // Every file is read and checked before anything is printed or written.
  struct Evaluated {
    core::PoseSequence truth, estimate;
    std::vector<core::SegmentError> errors;
  };
  std::vector<Evaluated> evaluated;
  for (const Sequence& sequence : list) {
    Evaluated e{core::readPoseFile(sequence.truth.string()), core::readPoseFile(sequence.result.string()), {}};
    if (e.estimate.size() != e.truth.size()) {
      throw core::InvalidInputError(sequence.result.string() + ": " + std::to_string(e.estimate.size()) +
                                    " poses, but its ground truth " + sequence.truth.string() + " has " +
                                    std::to_string(e.truth.size()));
    }
    e.errors = core::sequenceErrors(e.truth, e.estimate);
    evaluated.push_back(std::move(e));
  }
  std::printf("| %-22s | %7s | %8s | %9s | %16s |\n", "sequence", "frames", "segments", "t_err [%]",
              "r_err [deg/100m]");
  std::printf("|%s|%s|%s|%s|%s|\n", std::string(24, '-').c_str(), std::string(9, '-').c_str(),
              std::string(10, '-').c_str(), std::string(11, '-').c_str(), std::string(18, '-').c_str());
  if (!out.empty()) {
    for (const char* folder : {"errors", "plot_error", "plot_path"}) fs::create_directories(out / folder);
  }
  std::vector<core::SegmentError> pooled;
  double sum_t = 0.0, sum_r = 0.0;
  int with_segments = 0;
  for (size_t i = 0; i < list.size(); ++i) {
    const Evaluated& e = evaluated[i];
    const core::MeanError mean = core::meanError(e.errors);
    printRow(list[i].name, std::to_string(e.truth.size()), mean);
    if (mean.segments > 0) {
      sum_t += mean.t_err_percent();
      sum_r += mean.r_err_deg_per_100m();
      ++with_segments;
    }
    pooled.insert(pooled.end(), e.errors.begin(), e.errors.end());
    if (!out.empty()) {
      core::writeSegmentErrors((out / "errors" / (list[i].name + ".txt")).string(), e.errors);
      core::writeBinnedErrors((out / "plot_error").string(), list[i].name, e.errors);
      writePlots(out, list[i].name, e.truth, e.estimate, e.errors);
    }
  }
  const core::MeanError all = core::meanError(pooled);
  printRow("all (segments pooled)", "", all);
  if (list.size() > 1 && with_segments > 0) {
    std::printf("| %-22s | %7s | %8s | %9.4f | %16.4f |\n", "mean of sequence means", "", "", sum_t / with_segments,
                sum_r / with_segments);
  }
  if (all.segments == 0) std::fprintf(stderr, "warning: no segment of 100 m or more: every trajectory is too short\n");
  if (!out.empty()) {
    core::writeStats((out / "stats.txt").string(), all);
    std::printf("\nwrote %s: errors/, plot_error/, plot_path/, stats.txt\n", out.string().c_str());
  }
  return tools::kExitSuccess;
}

}  // namespace

int main(int argc, char** argv) { return tools::runTool(argc, argv, usage(), run); }
