// fromMsg(oneshot_calib::Board): a board message is checked where it enters, so that
// nothing invalid reaches the calibrator: wrong counts, a non-finite corner and a
// covariance that is not positive definite are errors naming the board.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/ros/board_conversions.h"

namespace oneshot_calib {
namespace {

oneshot_calib::Board validBoard() {
  oneshot_calib::Board msg;
  msg.id = 4;
  msg.rows = 2;
  msg.cols = 2;
  for (int i = 0; i < 4; ++i) {
    geometry_msgs::Point corner;
    corner.x = 10.0 * (i % 2);
    corner.y = 10.0 * (i / 2);
    msg.corners.push_back(corner);
    msg.covariances.insert(msg.covariances.end(), {0.01, 0.0, 0.01});
  }
  return msg;
}

std::string errorOf(const oneshot_calib::Board& msg) {
  try {
    fromMsg(msg);
  } catch (const core::InvalidInputError& e) {
    return e.what();
  }
  return "";
}

TEST(BoardConversions, AcceptsAValidBoard) {
  const core::Board board = fromMsg(validBoard());
  EXPECT_EQ(board.id, 4);
  ASSERT_EQ(board.corners_px.size(), 4u);
  EXPECT_DOUBLE_EQ(board.corners_px[3].x, 10.0);
}

TEST(BoardConversions, RejectsBadCountsNonFiniteCornersAndIndefiniteCovariances) {
  oneshot_calib::Board short_of_corners = validBoard();
  short_of_corners.corners.pop_back();
  EXPECT_NE(errorOf(short_of_corners).find("board 4"), std::string::npos);

  oneshot_calib::Board nan_corner = validBoard();
  nan_corner.corners[2].x = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(errorOf(nan_corner).find("board 4"), std::string::npos) << errorOf(nan_corner);

  oneshot_calib::Board indefinite = validBoard();
  indefinite.covariances[1] = 0.5;  // sxy^2 > sxx syy
  EXPECT_NE(errorOf(indefinite).find("board 4"), std::string::npos) << errorOf(indefinite);

  oneshot_calib::Board empty = validBoard();
  empty.rows = 0;
  empty.corners.clear();
  empty.covariances.clear();
  EXPECT_NE(errorOf(empty).find("board 4"), std::string::npos) << errorOf(empty);
}

// The calibrator takes a frame's image size from BoardDetections: 0 or a side of 2^31
// or more (negative as int) is rejected, so the calibrator drops such a frame.
TEST(BoardConversions, RejectsDetectionsOfAnImageSizeThatIsNone) {
  oneshot_calib::BoardDetections msg;
  msg.image_width = 1242;
  msg.image_height = 375;
  EXPECT_EQ(imageSizeFromMsg(msg), cv::Size(1242, 375));
  for (const auto& [width, height] : std::vector<std::pair<uint32_t, uint32_t>>{
           {0, 375}, {1242, 0}, {0, 0}, {2147483648u, 1}, {1, 4294967295u}, {65535, 65535}}) {
    msg.image_width = width;
    msg.image_height = height;
    try {
      imageSizeFromMsg(msg);
      ADD_FAILURE() << width << "x" << height << " accepted";
    } catch (const core::InvalidInputError& e) {
      EXPECT_NE(std::string(e.what()).find("image_width x image_height"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace oneshot_calib
