// forEachDetectorOption, config/detector.yaml and the README's parameter table must
// list every DetectorOptions field with the struct's default: this test reads the
// struct's declaration in board_detector.h and compares. (Working directory: the
// package's source folder.)
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "oneshot_calib/detection/detector_option_fields.h"

namespace core = oneshot_calib::core;

namespace {

std::string slurp(const std::string& path) {
  std::ifstream file(path);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

struct Field {
  std::string name;
  std::string default_text;  ///< as written, e.g. "0.8", "40", "true"
};

/// The fields of `struct DetectorOptions` as declared in the header.
std::vector<Field> declaredFields() {
  const std::string header = slurp("include/oneshot_calib/detection/board_detector.h");
  const size_t begin = header.find("struct DetectorOptions {");
  const size_t end = header.find("\n};", begin);
  if (begin == std::string::npos || end == std::string::npos) return {};
  const std::string body = header.substr(begin, end - begin);
  const std::regex field(R"(\n\s*(?:double|int|bool)\s+(\w+)\s*=\s*([^;]+);)");
  std::vector<Field> fields;
  for (auto it = std::sregex_iterator(body.begin(), body.end(), field); it != std::sregex_iterator(); ++it) {
    fields.push_back({(*it)[1], (*it)[2]});
  }
  return fields;
}

/// Whether `text` (a default as written in C++ or YAML or the README) means `value`.
template <typename T>
bool means(const std::string& text, T value) {
  if constexpr (std::is_same_v<T, bool>) {
    return text == (value ? "true" : "false");
  } else {
    size_t used = 0;
    const double parsed = std::stod(text, &used);
    return used == text.size() && parsed == static_cast<double>(value);
  }
}

}  // namespace

TEST(DetectorOptionFields, VisitsEveryDeclaredFieldInOrder) {
  const std::vector<Field> declared = declaredFields();
  ASSERT_GE(declared.size(), 10u) << "cannot read struct DetectorOptions from board_detector.h";
  std::vector<std::string> visited;
  core::DetectorOptions defaults;
  core::forEachDetectorOption(defaults, [&](const char* name, auto& value) {
    const size_t i = visited.size();
    visited.push_back(name);
    if (i < declared.size()) {
      EXPECT_TRUE(means(declared[i].default_text, value)) << name;
    }
  });
  std::vector<std::string> names;
  for (const Field& f : declared) names.push_back(f.name);
  EXPECT_EQ(visited, names);
}

TEST(DetectorOptionFields, YamlListsEveryFieldWithItsDefault) {
  std::map<std::string, std::string> yaml;
  std::istringstream lines(slurp("config/detector.yaml"));
  const std::regex entry(R"(^(\w+):\s*(\S+)\s*$)");
  for (std::string line; std::getline(lines, line);) {
    std::smatch m;
    if (std::regex_match(line, m, entry)) {
      EXPECT_TRUE(yaml.emplace(m[1], m[2]).second) << "twice: " << m[1];
    }
  }
  core::DetectorOptions defaults;
  size_t fields = 0;
  core::forEachDetectorOption(defaults, [&](const char* name, auto& value) {
    ++fields;
    const auto it = yaml.find(name);
    ASSERT_NE(it, yaml.end()) << "config/detector.yaml lacks " << name;
    EXPECT_TRUE(means(it->second, value)) << name << ": " << it->second;
  });
  EXPECT_EQ(yaml.size(), fields) << "config/detector.yaml has entries that are no detector option";
}

TEST(DetectorOptionFields, ReadmeTableListsEveryFieldWithItsDefault) {
  std::istringstream lines(slurp("README.md"));
  std::map<std::string, std::string> rows;
  const std::regex row(R"(^\| `~(\w+)` \| ([^|]+?) \|)");
  for (std::string line; std::getline(lines, line);) {
    std::smatch m;
    if (std::regex_search(line, m, row)) rows[m[1]] = m[2];
  }
  core::DetectorOptions defaults;
  core::forEachDetectorOption(defaults, [&](const char* name, auto& value) {
    const auto it = rows.find(name);
    ASSERT_NE(it, rows.end()) << "README.md's parameter table lacks ~" << name;
    EXPECT_TRUE(means(it->second, value)) << name << ": " << it->second;
  });
}
