#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/io/text_file.h"
#include "support/temp_dir.h"
#include "support/text_file.h"

using namespace oneshot_calib::core;
namespace fs = std::filesystem;

namespace {

std::string contents(const fs::path& path) { return oneshot_calib::test::slurp(path.string()); }

class TextFile : public oneshot_calib::test::TempDirTest {
 protected:
  size_t entries() const { return std::distance(fs::directory_iterator(dir_), fs::directory_iterator()); }
};

TEST_F(TextFile, WritesAndReplacesWithoutLeavingTemporaries) {
  const fs::path path = dir_ / "a.txt";
  writeTextFile(path.string(), [](std::FILE* file) { std::fputs("first\n", file); });
  writeTextFile(path.string(), [](std::FILE* file) { std::fputs("second\n", file); });
  EXPECT_EQ(contents(path), "second\n");
  EXPECT_EQ(entries(), 1u);
  EXPECT_EQ(fs::status(path).permissions() & fs::perms::others_read, fs::perms::others_read);
}

TEST_F(TextFile, AFailingWriterLeavesThePreviousFileIntact) {
  const fs::path path = dir_ / "a.txt";
  writeTextFile(path.string(), [](std::FILE* file) { std::fputs("old\n", file); });
  EXPECT_THROW(writeTextFile(path.string(),
                             [](std::FILE* file) {
                               std::fputs("half", file);
                               throw std::runtime_error("interrupted");
                             }),
               std::runtime_error);
  EXPECT_EQ(contents(path), "old\n");
  EXPECT_EQ(entries(), 1u);
}

TEST_F(TextFile, UnwritableFolderIsAnIoErrorNamingTheFile) {
  const fs::path path = dir_ / "missing" / "a.txt";
  try {
    writeTextFile(path.string(), [](std::FILE*) {});
    FAIL() << "no error";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
}

}  // namespace
