// refine_calibration: bad inputs are clear errors before any candidate is evaluated
// (a sequence without ground truth, a ground truth of another length than the drive,
// both drive forms, bad grids). The search itself: test/refinement (synthetic tracks)
// and docs/benchmarks.md (a rendered drive).
#include <filesystem>
#include <fstream>

#include "tool_run.h"

namespace fs = std::filesystem;

namespace {

using oneshot_calib::testing_support::ToolRun;

class RefineCalibrationCli : public oneshot_calib::testing_support::ToolTest {
 protected:
  /// A drive folder of `frames` image pairs (never decoded: the errors come first) and
  /// a ground truth of `poses` identity poses.
  std::string fakeDrive(const std::string& name, int frames, int poses) const {
    const fs::path dir = path(name);
    for (const char* camera : {"image_00", "image_01"}) {
      fs::create_directories(dir / camera / "data");
      for (int i = 0; i < frames; ++i) {
        char file[32];
        std::snprintf(file, sizeof(file), "%010d.png", i);
        std::ofstream(dir / camera / "data" / file) << "not decoded";
      }
    }
    std::ofstream truth(dir / "poses.txt");
    for (int i = 0; i < poses; ++i) truth << "1 0 0 0 0 1 0 0 0 0 1 0\n";
    return dir.string();
  }
  std::string inputs() const { return "--detections " + path("l.json") + "," + path("r.json") + " --square 0.06"; }
};

}  // namespace

TEST_F(RefineCalibrationCli, AGroundTruthOfAnotherLengthThanTheDriveIsAnError) {
  const std::string drive = fakeDrive("drive", 3, 2);
  const ToolRun r = run("refine_calibration", inputs() + " --drive " + drive + " --out " + path("out"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("2 poses for the 3 frames of drive drive"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("out/summary.yaml")));
}

TEST_F(RefineCalibrationCli, ASequenceWithoutGroundTruthIsAnError) {
  const ToolRun r = run("refine_calibration", inputs() + " --kitti-raw-root " + path("raw") +
                                                  " --sequences 05,11 --gt-poses " + path("gt") + " --out " +
                                                  path("out"));
  // 05 is checked first: its raw drive is missing (unreadable input).
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("2011_09_30_drive_0018_sync"), std::string::npos) << r.err;
  const ToolRun eleven = run("refine_calibration", inputs() + " --kitti-raw-root " + path("raw") +
                                                       " --sequences 11 --gt-poses " + path("gt") + " --out " +
                                                       path("out"));
  EXPECT_EQ(eleven.exit_code, 1) << eleven.err;
  EXPECT_NE(eleven.err.find("sequence '11' has no ground truth"), std::string::npos) << eleven.err;
}

TEST_F(RefineCalibrationCli, AMissingGroundTruthFileIsAnError) {
  const std::string drive = fakeDrive("drive", 3, 3);
  fs::remove(drive + "/poses.txt");
  const ToolRun r = run("refine_calibration", inputs() + " --drive " + drive + " --out " + path("out"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("poses.txt: drive drive has no ground truth"), std::string::npos) << r.err;
}

TEST_F(RefineCalibrationCli, BadArgumentsExitWith1) {
  const std::string drive = fakeDrive("drive", 3, 3);
  const std::vector<std::string> bad = {
      "--drive " + drive + " --kitti-raw-root " + path("raw"),  // both forms
      "",                                                       // no drive
      "--drive " + drive + " --search random",
      "--drive " + drive + " --step-px 0",
      "--drive " + drive + " --baseline-step-mm -1",
      "--drive " + drive + " --odometry viso2",
      "--drive " + drive + " --executor cloud",
  };
  for (const std::string& args : bad) {
    const ToolRun r = run("refine_calibration", inputs() + " " + args + " --out " + path("out"));
    EXPECT_EQ(r.exit_code, 1) << args << ": " << r.err;
  }
}
