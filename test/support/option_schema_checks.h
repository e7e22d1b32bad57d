#pragma once
/// Test helpers for option schemas (io/option_schema.h): a schema against its struct's
/// declaration, and the documentation's tables against the schema. Paths are relative
/// to the package's source folder (the tests' working directory).
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "oneshot_calib/io/option_schema.h"
#include "support/text_file.h"

namespace oneshot_calib::test {

/// README.md and every docs/*.md, concatenated.
std::string documentation() {
  std::string text = slurp("README.md");
  for (const auto& entry : std::filesystem::directory_iterator("docs")) {
    if (entry.path().extension() == ".md") text += slurp(entry.path().string());
  }
  return text;
}

/// The field names of `struct NAME {` in `header`, in declaration order.
std::vector<std::string> declaredFieldNames(const std::string& header, const std::string& name) {
  const std::string text = slurp(header);
  const size_t begin = text.find("struct " + name + " {");
  const size_t end = text.find("\n};", begin);
  if (begin == std::string::npos || end == std::string::npos) return {};
  const std::regex field(R"(\n\s*[\w:<>]+\s+(\w+)\s*(?:=[^;]*|\{[^}]*\})?;)");
  const std::string body = text.substr(begin, end - begin);
  std::vector<std::string> names;
  for (auto it = std::sregex_iterator(body.begin(), body.end(), field); it != std::sregex_iterator(); ++it) {
    names.push_back((*it)[1]);
  }
  return names;
}

template <typename Options>
std::vector<std::string> schemaNames() {
  std::vector<std::string> names;
  for (const core::OptionDoc& doc : core::optionDocs<Options>()) names.push_back(doc.name);
  return names;
}

/// Expects the schema of Options to list the struct's fields in order, but `omitted`;
/// a field named in `nested` stands for the fields of that struct (of the same header).
template <typename Options>
void expectSchemaMatchesDeclaration(const std::string& header, const std::string& name,
                                    const std::set<std::string>& omitted = {},
                                    const std::map<std::string, std::pair<std::string, std::string>>& nested = {}) {
  std::vector<std::string> declared;
  for (const std::string& field : declaredFieldNames(header, name)) {
    if (omitted.count(field) != 0) continue;
    const auto inner = nested.find(field);
    if (inner == nested.end()) {
      declared.push_back(field);
      continue;
    }
    for (const std::string& f : declaredFieldNames(inner->second.first, inner->second.second)) declared.push_back(f);
  }
  ASSERT_FALSE(declared.empty()) << "cannot read struct " << name << " from " << header;
  EXPECT_EQ(schemaNames<Options>(), declared) << name;
}

/// Expects the documentation to hold the table of Options exactly as the schema makes it.
template <typename Options>
void expectDocumented(const std::string& docs, const char* name) {
  const std::string table = core::markdownOptionTable(core::optionDocs<Options>());
  EXPECT_NE(docs.find(table), std::string::npos)
      << "README.md or docs/*.md lacks (or has a stale copy of) the table of " << name << ":\n"
      << table;
}

}  // namespace oneshot_calib::test
