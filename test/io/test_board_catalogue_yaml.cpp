#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/io/board_catalogue_yaml.h"
#include "support/temp_dir.h"

using namespace oneshot_calib::core;

namespace {

class BoardCatalogueYaml : public oneshot_calib::test::TempDirTest {
 protected:
  std::string write(const std::string& text) const {
    const std::string path = (dir_ / "boards.yaml").string();
    std::ofstream(path) << text;
    return path;
  }
  /// The IoError message of reading `text`, empty when it reads.
  std::string error(const std::string& text) const {
    try {
      readBoardCatalogue(write(text));
    } catch (const IoError& e) {
      return e.what();
    }
    return "";
  }
};

}  // namespace

TEST_F(BoardCatalogueYaml, ReadsTheSchema) {
  const BoardCatalogue catalogue = readBoardCatalogue(write(
      "boards:                      # inner corners\n"
      "  - {rows: 7, cols: 11, square_m: 0.0995}\n"
      "  - {rows: 5, cols: 13, square_m: 0.05}\n"
      "  - rows: 6\n"
      "    cols: 6\n"
      "    square_m: 1\n"));
  ASSERT_EQ(catalogue.entries().size(), 3u);
  EXPECT_EQ(catalogue.entries()[0].rows, 7);
  EXPECT_EQ(catalogue.entries()[0].cols, 11);
  EXPECT_DOUBLE_EQ(catalogue.entries()[0].square_m, 0.0995);
  EXPECT_DOUBLE_EQ(catalogue.entries()[1].square_m, 0.05);
  EXPECT_DOUBLE_EQ(catalogue.entries()[2].square_m, 1.0);
}

TEST_F(BoardCatalogueYaml, ErrorsNameTheFileAndTheEntry) {
  const std::string path = (dir_ / "boards.yaml").string();
  const struct {
    const char* text;
    const char* expected;
  } cases[] = {
      {"boards:\n  - {rows: 7, cols: 11, square_m: 0.1}\n  - {rows: 5, cols: 13, square: 0.05}\n",
       ": entry 1 {rows: 5, cols: 13, square: 0.05}: unknown key 'square'"},
      {"boards:\n  - {rows: 7, cols: 11, square_m: 0.1}\n  - {rows: 11, cols: 7, square_m: 0.05}\n",
       ": entry 1 {rows: 11, cols: 7, square_m: 0.05} has the grid of entry 0"},
      {"boards:\n  - {rows: 7, cols: 11, square_m: -0.1}\n", ": entry 0 {rows: 7, cols: 11, square_m: -0.1}: square_m"},
      {"boards:\n  - {rows: 7, cols: 11, square_m: .nan}\n", "square_m must be finite and positive"},
      {"boards:\n  - {rows: 1, cols: 11, square_m: 0.1}\n", ": entry 0 {rows: 1, cols: 11, square_m: 0.1}: rows and cols"},
      {"boards:\n  - {rows: 7.5, cols: 11, square_m: 0.1}\n", "rows must be an integer"},
      {"boards:\n  - {cols: 11, square_m: 0.1}\n", ": entry 0 {cols: 11, square_m: 0.1}: rows must be an integer"},
      {"boards:\n  - {rows: 7, cols: 11, square_m: big}\n", "square_m must be a number"},
      {"boards:\n  - [7, 11, 0.1]\n", ": entry 0 [...]: an entry must be a map"},
      {"boards: []\n", "boards must be a non-empty list"},
      {"board:\n  - {rows: 7, cols: 11, square_m: 0.1}\n", "unknown key 'board' (expected boards)"},
      {"boards: {rows: 7}\n", "boards must be a non-empty list"},
  };
  for (const auto& c : cases) {
    const std::string message = error(c.text);
    EXPECT_EQ(message.rfind(path, 0), 0u) << c.text << " -> " << message;
    EXPECT_NE(message.find(c.expected), std::string::npos) << c.text << " -> " << message;
  }
  EXPECT_THROW(readBoardCatalogue((dir_ / "missing.yaml").string()), IoError);
}
