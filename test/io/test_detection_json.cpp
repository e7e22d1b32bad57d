#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>

#include "oneshot_calib/io/detection_json.h"
#include "oneshot_calib/errors.h"

namespace core = oneshot_calib::core;

namespace {

core::Board makeBoard(int id, int rows, int cols, double u0) {
  core::Board b;
  b.id = id;
  b.rows = rows;
  b.cols = cols;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      b.corners_px.emplace_back(u0 + 10.123456 * c, 20.5 + 9.75 * r);
      b.covariances_px2.emplace_back(1.5e-4 * (r + 1), 2.25e-5 * (c - 1), 3e-4);
    }
  }
  return b;
}

core::ImageDetections makeDetections() {
  core::ImageDetections d;
  d.image = "dir/left \"q\"\\.png";
  d.width_px = 1392;
  d.height_px = 512;
  d.detect_ms = 12.3456;
  d.boards = {makeBoard(0, 3, 4, 100.0), makeBoard(1, 5, 7, 400.0)};
  return d;
}

/// The detections text of a file of test/data/ is rejected with `fragment` in the message.
void expectFileRejected(const std::string& path, const std::string& fragment) {
  std::ifstream file(path);
  ASSERT_TRUE(file.good()) << path;
  const std::string json((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  try {
    core::detectionsFromJson(json);
    ADD_FAILURE() << "accepted " << path;
  } catch (const core::InvalidInputError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(DetectionJson, HasTheDocumentedLayout) {
  core::ImageDetections d;
  d.image = "a.png";
  d.width_px = 1392;
  d.height_px = 512;
  d.detect_ms = 12.3;
  d.boards = {makeBoard(0, 1, 2, 1.0)};
  d.boards[0].covariances_px2 = {{1e-4, 0.0, 2e-4}, {0.5, -0.25, 1.0}};
  EXPECT_EQ(core::toJson(d),
            "{\"image\": \"a.png\", \"width\": 1392, \"height\": 512, \"detect_ms\": 12.300,\n"
            " \"boards\": [\n"
            "  {\"id\": 0, \"rows\": 1, \"cols\": 2,\n"
            "   \"corners\": [[1.000000, 20.500000], [11.123456, 20.500000]],\n"
            "   \"covariances\": [[0.0001, 0, 0.0002], [0.5, -0.25, 1]]}]}\n");
}

TEST(DetectionJson, EmptyListIsValidJson) {
  core::ImageDetections d;
  d.image = "none.png";
  d.width_px = 10;
  d.height_px = 20;
  const std::string json = core::toJson(d);
  EXPECT_NE(json.find("\"boards\": []}"), std::string::npos) << json;
  const core::ImageDetections back = core::detectionsFromJson(json);
  EXPECT_EQ(back.image, "none.png");
  EXPECT_EQ(back.width_px, 10);
  EXPECT_EQ(back.height_px, 20);
  EXPECT_TRUE(back.boards.empty());
}

TEST(DetectionJson, RoundTripKeepsEverything) {
  const core::ImageDetections d = makeDetections();
  const core::ImageDetections back = core::detectionsFromJson(core::toJson(d));
  EXPECT_EQ(back.image, d.image);
  EXPECT_EQ(back.width_px, d.width_px);
  EXPECT_EQ(back.height_px, d.height_px);
  EXPECT_NEAR(back.detect_ms, d.detect_ms, 1e-3);
  ASSERT_EQ(back.boards.size(), d.boards.size());
  for (size_t b = 0; b < d.boards.size(); ++b) {
    EXPECT_EQ(back.boards[b].id, d.boards[b].id);
    EXPECT_EQ(back.boards[b].rows, d.boards[b].rows);
    EXPECT_EQ(back.boards[b].cols, d.boards[b].cols);
    ASSERT_EQ(back.boards[b].corners_px.size(), d.boards[b].corners_px.size());
    for (size_t i = 0; i < d.boards[b].corners_px.size(); ++i) {
      EXPECT_NEAR(cv::norm(back.boards[b].corners_px[i] - d.boards[b].corners_px[i]), 0.0, 1e-6);
      for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(back.boards[b].covariances_px2[i][k], d.boards[b].covariances_px2[i][k],
                    1e-5 * std::abs(d.boards[b].covariances_px2[i][k]) + 1e-12);
      }
    }
  }
}

TEST(DetectionJson, NonFiniteNumbersBecomeNull) {
  core::ImageDetections d = makeDetections();
  d.boards[0].covariances_px2[0][0] = std::numeric_limits<double>::infinity();
  d.boards[0].corners_px[1].x = std::nan("");
  const std::string json = core::toJson(d);
  EXPECT_NE(json.find("[[null, -2.25e-05, 0.0003]"), std::string::npos) << json;
  EXPECT_NE(json.find("[null, 20.500000]"), std::string::npos) << json;
  EXPECT_THROW(core::detectionsFromJson(json), core::InvalidInputError);
}

TEST(DetectionJson, RejectsInconsistentBoardsAndMalformedText) {
  core::ImageDetections d = makeDetections();
  d.boards[1].covariances_px2.pop_back();
  EXPECT_THROW(core::toJson(d), core::InvalidInputError);

  const std::string good = core::toJson(makeDetections());
  EXPECT_THROW(core::detectionsFromJson("{\"image\": \"x\""), core::InvalidInputError);
  EXPECT_THROW(core::detectionsFromJson("{\"image\": \"x\", \"width\": 1, \"height\": 1, \"detect_ms\": 1}"),
               core::InvalidInputError);
  std::string wrong_size = good;
  wrong_size.replace(wrong_size.find("\"rows\": 3"), 9, "\"rows\": 4");
  EXPECT_THROW(core::detectionsFromJson(wrong_size), core::InvalidInputError);
  std::string short_corner = good;
  short_corner.replace(short_corner.find("[100.000000, 20.500000]"), 23, "[100.0]");
  EXPECT_THROW(core::detectionsFromJson(short_corner), core::InvalidInputError);
}

TEST(DetectionJson, FilesRoundTripAndErrorsNameTheFile) {
  const std::string path = testing::TempDir() + "oneshot_detection_json_test.json";
  core::writeDetectionsJson(path, makeDetections());
  EXPECT_EQ(core::readDetectionsJson(path).boards.size(), 2u);
  std::ofstream(path) << "not json";
  try {
    core::readDetectionsJson(path);
    FAIL() << "no IoError";
  } catch (const core::IoError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
  EXPECT_THROW(core::readDetectionsJson(path), core::IoError);
  EXPECT_THROW(core::writeDetectionsJson("/nonexistent-dir/x.json", makeDetections()), core::IoError);
}

TEST(DetectionJson, RejectsNonFiniteCornersNonPositiveCovariancesAndAbsurdSizes) {
  const std::string good = core::toJson(makeDetections());
  EXPECT_NO_THROW(core::detectionsFromJson(good));
  const auto expectRejected = [&](const std::string& from, const std::string& to, const std::string& fragment) {
    std::string json = good;
    const size_t at = json.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    json.replace(at, from.size(), to);
    try {
      core::detectionsFromJson(json);
      ADD_FAILURE() << "accepted " << to;
    } catch (const core::InvalidInputError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  expectRejected("[100.000000, 20.500000]", "[1e999, 20.5]", "corner");
  expectRejected("[100.000000, 20.500000]", "[100.0, -1e999]", "corner");
  expectRejected("[0.00015, -2.25e-05, 0.0003]", "[0.0001, 0.0002, 0.0001]", "not positive definite");
  expectRejected("[0.00015, -2.25e-05, 0.0003]", "[0, 0, 0]", "not positive definite");
  expectRejected("[0.00015, -2.25e-05, 0.0003]", "[-1, 0, -1]", "not positive definite");
  expectRejected("\"width\": 1392", "\"width\": 0", "image size");
  expectRejected("\"width\": 1392", "\"width\": 1e10", "integer");
  expectRejected("\"height\": 512", "\"height\": 2000000", "pixels");
  expectRejected("\"rows\": 3", "\"rows\": 3.5", "integer");
  expectRejected("\"id\": 0", "\"id\": 1e300", "integer");
  std::string empty_board = good;
  const size_t board = empty_board.find("{\"id\": 0");
  const size_t board_end = empty_board.find("]}", board) + 2;
  empty_board.replace(board, board_end - board,
                      "{\"id\": 0, \"rows\": 0, \"cols\": 0, \"corners\": [], \"covariances\": []}");
  EXPECT_THROW(core::detectionsFromJson(empty_board), core::InvalidInputError);
}

TEST(DetectionJson, DeeplyNestedJsonIsRejectedBeforeTheParser) {
  // Without the guard, cv::FileStorage recurses once per level and overflows the stack.
  const std::string deep = "{\"image\": " + std::string(200000, '[') + std::string(200000, ']') + "}";
  try {
    core::detectionsFromJson(deep);
    FAIL() << "accepted";
  } catch (const core::InvalidInputError& e) {
    EXPECT_NE(std::string(e.what()).find("nested deeper than"), std::string::npos) << e.what();
  }
}

TEST(DetectionJson, NodesOfTheWrongKindAreInvalidInputNotACvException) {
  // Found by fuzz_detection_json: a board that is a list, not an object, made
  // cv::FileNode::operator[] throw cv::Exception out of the parser.
  expectFileRejected("test/data/fuzz_detections_not_a_map.json", "detections JSON: unexpected structure");
  EXPECT_THROW(core::detectionsFromJson("[1, 2, 3]"), core::InvalidInputError);
}

TEST(DetectionJson, RawControlCharactersAreRejected) {
  // Found by fuzz_detection_json: a raw \x01 in "image" was accepted, and toJson's
  // "\u0001" for it was then rejected: the reader accepted what it cannot write back.
  expectFileRejected("test/data/fuzz_detections_control_character.json", "detections JSON:1: control character 1");
}

TEST(DetectionJson, EscapedControlCharactersInTheImageNameAreRejected) {
  // Found by fuzz_detection_json: "\f" in "image" was read as a form feed that toJson
  // writes as "\u000c", which the reader does not read back.
  expectFileRejected("test/data/fuzz_detections_escaped_control_character.json", "\"image\" holds a control character");
  EXPECT_THROW(core::detectionsFromJson("{\"image\": \"a\\tb\", \"width\": 1, \"height\": 1, \"detect_ms\": 1, "
                                        "\"boards\": []}"),
               core::InvalidInputError);
}
