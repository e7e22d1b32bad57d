// Track files: round trip, and every kind of bad file named in the error.
#include "oneshot_calib/odometry/track_file.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "oneshot_calib/errors.h"
#include "support/temp_dir.h"

namespace oneshot_calib::core {
namespace {

class TrackFileTest : public test::TempDirTest {
 protected:
  TrackSet sample() const {
    TrackSet tracks;
    tracks.size_rect_px = {1242, 375};
    tracks.P_rect_00 << 721.5, 0, 609.5, 0, 0, 721.5, 172.8, 0, 0, 0, 1, 0;
    tracks.P_rect_01 = tracks.P_rect_00;
    tracks.P_rect_01(0, 3) = -387.57;
    tracks.frames = {{{3, 10.25f, 20.5f, 5.125f, 20.5f}, {7, 1000.0f, 300.0f, 990.0f, 300.5f}},
                     {},
                     {{7, 999.0f, 301.0f, 989.0f, 301.0f}}};
    return tracks;
  }
  std::vector<char> bytes(const std::string& path) const {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  void write(const std::string& path, const std::vector<char>& data) const {
    std::ofstream(path, std::ios::binary).write(data.data(), static_cast<std::streamsize>(data.size()));
  }
  /// The IoError message of reading path ("" if it reads).
  std::string readError(const std::string& path) const {
    try {
      readTrackFile(path);
    } catch (const IoError& e) {
      return e.what();
    }
    return "";
  }
};

TEST_F(TrackFileTest, RoundTripsExactly) {
  const std::string path = (dir_ / "tracks.bin").string();
  const TrackSet tracks = sample();
  writeTrackFile(path, tracks);
  const TrackSet back = readTrackFile(path);
  EXPECT_EQ(back.size_rect_px, tracks.size_rect_px);
  EXPECT_EQ(back.P_rect_00, tracks.P_rect_00);
  EXPECT_EQ(back.P_rect_01, tracks.P_rect_01);
  ASSERT_EQ(back.frames.size(), 3u);
  ASSERT_EQ(back.frames[0].size(), 2u);
  EXPECT_TRUE(back.frames[1].empty());
  EXPECT_EQ(back.frames[0][1].track_id, 7u);
  EXPECT_EQ(back.frames[0][0].u_right_px, 5.125f);
  EXPECT_EQ(back.frames[2][0].v_left_px, 301.0f);
  // 8 magic + 4 version + 8 size + 192 matrices + 4 frames + 3 counts + 3 observations + 8 checksum
  EXPECT_EQ(bytes(path).size(), 8u + 4 + 8 + 192 + 4 + 3 * 4 + 3 * 20 + 8);
}

TEST_F(TrackFileTest, NamesTheFileAndTheProblem) {
  const std::string path = (dir_ / "tracks.bin").string();
  writeTrackFile(path, sample());
  const std::vector<char> good = bytes(path);

  EXPECT_EQ(readError((dir_ / "missing.bin").string()), (dir_ / "missing.bin").string() + ": cannot open track file");

  std::vector<char> data = good;
  data[8] = 2;  // version 2
  write(path, data);
  EXPECT_EQ(readError(path), path + ": track file version 2, this build reads version 1 (run the front end again)");

  data = good;
  data[100] ^= 0x10;  // a bit of a matrix
  write(path, data);
  EXPECT_EQ(readError(path), path + ": checksum mismatch, the track file is corrupt or truncated");

  data.assign(good.begin(), good.end() - 30);
  write(path, data);
  EXPECT_NE(readError(path).find(path + ": "), std::string::npos);

  write(path, {'P', '0', ':', ' ', '1'});
  EXPECT_EQ(readError(path), path + ": not a track file (no OSCTRACK header)");
}

TEST_F(TrackFileTest, WritesOnlySortedFrames) {
  TrackSet tracks = sample();
  std::swap(tracks.frames[0][0], tracks.frames[0][1]);
  EXPECT_THROW(writeTrackFile((dir_ / "unsorted.bin").string(), tracks), InvalidInputError);
  EXPECT_THROW(writeTrackFile((dir_ / "no_such_dir" / "t.bin").string(), sample()), IoError);
}

}  // namespace
}  // namespace oneshot_calib::core
