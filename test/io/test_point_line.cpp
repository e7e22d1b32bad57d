#include "oneshot_calib/io/point_line.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "oneshot_calib/errors.h"

namespace oneshot_calib::core {
namespace {

TEST(PointLine, ReadsTwoNumbersNanIncludedAndSkipsBlankLines) {
  const std::optional<Eigen::Vector2d> p = parsePointLine("  640.5\t-3e2\r", 1);
  ASSERT_TRUE(p.has_value());
  EXPECT_DOUBLE_EQ(p->x(), 640.5);
  EXPECT_DOUBLE_EQ(p->y(), -300.0);
  const std::optional<Eigen::Vector2d> missing = parsePointLine("nan nan", 2);
  ASSERT_TRUE(missing.has_value());
  EXPECT_TRUE(std::isnan(missing->x()) && std::isnan(missing->y()));
  EXPECT_FALSE(parsePointLine(" \t\r", 3).has_value());
  EXPECT_FALSE(parsePointLine("", 4).has_value());
}

TEST(PointLine, RejectsEverythingElseNamingTheLine) {
  for (const std::string bad : {"1", "1 2 3", "1,2", "1 2x", "inf 2", "1 -inf", "1e999 2", "0x10 2", "u v"}) {
    try {
      parsePointLine(bad, 7);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const InvalidInputError& e) {
      EXPECT_EQ(std::string(e.what()), "stdin line 7: expected 'u v', got '" + bad + "'");
    }
  }
}

}  // namespace
}  // namespace oneshot_calib::core
