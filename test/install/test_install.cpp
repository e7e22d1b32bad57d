/// The package as installed: `cmake --install` of this catkin build into a temporary
/// folder (DESTDIR: catkin bakes the configured prefix into the setup files, so the
/// installation lands at DESTDIR + CMAKE_INSTALL_PREFIX, as a Debian package build does), then synth_scene, detect_boards and calibrate run from there through rosrun
/// in a clean environment that knows only the prefix's setup.bash, as a user of the
/// installed package runs them.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>

#include "support/text_file.h"

namespace fs = std::filesystem;

namespace {

std::string readFile(const fs::path& path) { return oneshot_calib::test::slurp(path.string()); }

int exitCode(int status) { return WIFEXITED(status) ? WEXITSTATUS(status) : -1; }

class InstallTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    char pattern[] = "/tmp/oneshot_install_XXXXXX";
    ASSERT_NE(mkdtemp(pattern), nullptr);
    destdir_ = pattern;
    prefix_ = destdir_ / fs::path(ONESHOT_INSTALL_PREFIX).relative_path();
    const std::string command = "DESTDIR=" + destdir_.string() + " " + ONESHOT_CMAKE_COMMAND + " --install " +
                                ONESHOT_WORKSPACE_BUILD_DIR + " > " + (destdir_ / "install.log").string() + " 2>&1";
    install_status_ = std::system(command.c_str());
  }
  static void TearDownTestSuite() { fs::remove_all(destdir_); }

  /// Runs `command` with nothing of the build's environment: only the prefix's setup.bash.
  static int runInstalled(const std::string& command) {
    const std::string line = "env -i PATH=/usr/bin:/bin HOME=" + destdir_.string() + " bash -c 'source " +
                             (prefix_ / "setup.bash").string() + " && " + command + "' >> " +
                             (destdir_ / "run.log").string() + " 2>&1";
    return exitCode(std::system(line.c_str()));
  }

  static fs::path destdir_;
  static fs::path prefix_;
  static int install_status_;
};

fs::path InstallTest::destdir_;
fs::path InstallTest::prefix_;
int InstallTest::install_status_ = -1;

TEST_F(InstallTest, InstallsToolsLibrariesHeadersAndShareFilesButNoBenchmarks) {
  ASSERT_EQ(exitCode(install_status_), 0) << readFile(destdir_ / "install.log");
  for (const char* tool : {"detect_boards", "calibrate", "rectify", "convert_points", "synth_scene", "synth_drive",
                           "board_detector_node", "stereo_calibrator_node", "stereo_rectifier_node",
                           "stereo_odometry_node", "stereo_odometry", "evaluate_odometry", "sensitivity",
                           "refine_worker"}) {
    EXPECT_TRUE(fs::exists(prefix_ / "lib/oneshot_calib" / tool)) << tool;
  }
  for (const char* library : {"liboneshot_calib_core.so", "liboneshot_calib_sim.so", "liboneshot_calib_ros.so",
                              "liboneshot_calib_tool_support.so", "liboneshot_calib_tool_bag.so",
                              "liboneshot_calib_tool_synthetic.so",
                              "liboneshot_calib_nodelets.so"}) {
    EXPECT_TRUE(fs::exists(prefix_ / "lib" / library)) << library;
  }
  EXPECT_FALSE(fs::exists(prefix_ / "lib/oneshot_calib/benchmark_detector"));
  EXPECT_FALSE(fs::exists(prefix_ / "lib/liboneshot_calib_benchmark_support.so"));
  EXPECT_TRUE(fs::exists(prefix_ / "include/oneshot_calib/detection/board_detector.h"));
  EXPECT_TRUE(fs::exists(prefix_ / "share/oneshot_calib/package.xml"));
  EXPECT_TRUE(fs::exists(prefix_ / "share/oneshot_calib/nodelet_plugins.xml"));
  EXPECT_TRUE(fs::exists(prefix_ / "share/oneshot_calib/launch/demo.launch"));
  EXPECT_TRUE(fs::exists(prefix_ / "share/oneshot_calib/config/detector.yaml"));
}

TEST_F(InstallTest, RosrunFindsThePackageInThePrefixAndItsToolsRunFromThere) {
  ASSERT_EQ(exitCode(install_status_), 0) << readFile(destdir_ / "install.log");
  const fs::path out = prefix_ / "work";
  const fs::path found = out / "package_dir.txt";
  fs::create_directories(out);
  ASSERT_EQ(runInstalled("rospack find oneshot_calib > " + found.string()), 0) << readFile(destdir_ / "run.log");
  EXPECT_EQ(fs::path(readFile(found).substr(0, readFile(found).find('\n'))), prefix_ / "share/oneshot_calib");
  // The installed tool links the installed core, not the build's.
  const fs::path libraries = out / "ldd.txt";
  ASSERT_EQ(runInstalled("ldd $(catkin_find --first-only oneshot_calib detect_boards) > " + libraries.string()), 0)
      << readFile(destdir_ / "run.log");
  EXPECT_NE(readFile(libraries).find((prefix_ / "lib/liboneshot_calib_core.so").string()), std::string::npos)
      << readFile(libraries);

  ASSERT_EQ(runInstalled("rosrun oneshot_calib synth_scene --out " + out.string() + " --seed 2"), 0)
      << readFile(destdir_ / "run.log");
  const fs::path json = out / "left_boards.json";
  ASSERT_EQ(runInstalled("rosrun oneshot_calib detect_boards " + (out / "left.png").string() + " --json " +
                         json.string()),
            0)
      << readFile(destdir_ / "run.log");
  const std::string detections = readFile(json);
  size_t boards = 0;
  for (size_t at = detections.find("\"rows\""); at != std::string::npos; at = detections.find("\"rows\"", at + 1))
    ++boards;
  EXPECT_GE(boards, 8u) << detections.substr(0, 300);

  const fs::path calibration = out / "calibration";
  ASSERT_EQ(runInstalled("rosrun oneshot_calib calibrate --left " + (out / "left.png").string() + " --right " +
                         (out / "right.png").string() + " --square 0.06 --out " + calibration.string()),
            0)
      << readFile(destdir_ / "run.log");
  EXPECT_NE(readFile(calibration / "calib_cam_to_cam.txt").find("P_rect_01:"), std::string::npos);
  EXPECT_TRUE(fs::exists(calibration / "report.yaml"));
}

TEST_F(InstallTest, ADependentPackageBuildsAgainstTheExports) {
  ASSERT_EQ(exitCode(install_status_), 0) << readFile(destdir_ / "install.log");
  const fs::path build = destdir_ / "downstream_build";
  const fs::path source = fs::path(ONESHOT_SOURCE_DIR) / "test/install/downstream";
  ASSERT_EQ(runInstalled("cmake -S " + source.string() + " -B " + build.string() + " && cmake --build " +
                         build.string() + " && " + (build / "downstream").string() + " > " +
                         (build / "pixel.txt").string()),
            0)
      << readFile(destdir_ / "run.log");
  double u_px = 0.0, v_px = 0.0;
  std::istringstream(readFile(build / "pixel.txt")) >> u_px >> v_px;
  EXPECT_GT(u_px, 690.0);  // right of the principal point of KITTI's left grey camera
  EXPECT_GT(v_px, 245.0);  // below it
}

}  // namespace
