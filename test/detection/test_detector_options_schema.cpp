// The DetectorOptions schema (forEachOption) and config/detector.yaml must list every
// DetectorOptions field (and those of its JunctionModelOptions and GridConsistencyOptions) with the struct's
// default: this test reads the structs' declarations and compares. The documentation's table is checked
// for every schema by test_option_schema. (Working directory: the package's source
// folder.)
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "oneshot_calib/detection/detector_options_schema.h"
#include "support/text_file.h"

namespace core = oneshot_calib::core;
using oneshot_calib::test::slurp;

namespace {

struct Field {
  std::string name;
  std::string default_text;  ///< as written, e.g. "0.8", "40", "true"
};

/// The number, bool and int fields of `struct NAME` as declared in `path`.
std::vector<Field> declaredFields(const std::string& path, const std::string& name) {
  const std::string header = slurp(path);
  const size_t begin = header.find("struct " + name + " {");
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

/// DetectorOptions' own fields, then those of its junction_model (JunctionModelOptions) and
/// grid_consistency (GridConsistencyOptions).
std::vector<Field> declaredFields() {
  std::vector<Field> fields = declaredFields("include/oneshot_calib/detection/board_detector.h", "DetectorOptions");
  for (const Field& f : declaredFields("include/oneshot_calib/detection/junction_model_refiner.h", "JunctionModelOptions"))
    fields.push_back(f);
  for (const Field& f : declaredFields("include/oneshot_calib/detection/grid_consistency.h", "GridConsistencyOptions"))
    fields.push_back(f);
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

TEST(DetectorOptionsSchema, VisitsEveryDeclaredFieldInOrder) {
  const std::vector<Field> declared = declaredFields();
  ASSERT_GE(declared.size(), 10u) << "cannot read struct DetectorOptions from board_detector.h";
  std::vector<std::string> visited;
  core::DetectorOptions defaults;
  core::forEachOption(defaults, [&](const core::OptionSpec& spec, auto& value) {
    const char* name = spec.name;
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

TEST(DetectorOptionsSchema, YamlListsEveryFieldWithItsDefault) {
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
  core::forEachOption(defaults, [&](const core::OptionSpec& spec, auto& value) {
    const char* name = spec.name;
    ++fields;
    const auto it = yaml.find(name);
    ASSERT_NE(it, yaml.end()) << "config/detector.yaml lacks " << name;
    EXPECT_TRUE(means(it->second, value)) << name << ": " << it->second;
  });
  EXPECT_EQ(yaml.size(), fields) << "config/detector.yaml has entries that are no detector option";
}

TEST(DetectorOptionsSchema, YamlFileLoadsAsTheDefaults) {
  core::DetectorOptions options;
  options.min_rows = 7;
  options.fit_curvature = false;
  EXPECT_EQ(core::setOptions(options, core::readOptionFile("config/detector.yaml")), 32);
  EXPECT_EQ(options.min_rows, core::DetectorOptions().min_rows);
  EXPECT_TRUE(options.fit_curvature);
  EXPECT_EQ(options.gaussian_sigma_px, core::DetectorOptions().gaussian_sigma_px);
}
