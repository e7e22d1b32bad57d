#include "oneshot_calib/refinement/candidate.h"

#include <sstream>

#include "oneshot_calib/calibration/calibration_options_schema.h"
#include "oneshot_calib/errors.h"
#include "oneshot_calib/io/option_schema.h"

namespace oneshot_calib::core {
namespace {

double parseNumber(const std::string& text, const std::string& context) {
  double value = 0.0;
  if (!parseOptionText(text, &value)) throw InvalidInputError(context + ": '" + text + "' is not a number");
  return value;
}

}  // namespace

std::string Candidate::text() const {
  std::string text;
  for (const auto& [name, value] : values) text += (text.empty() ? "" : ",") + name + "=" + optionText(value);
  return text;
}

Candidate parseCandidate(const std::string& text) {
  Candidate candidate;
  std::istringstream list(text);
  for (std::string item; std::getline(list, item, ',');) {
    const size_t equals = item.find('=');
    if (equals == 0 || equals == std::string::npos)
      throw InvalidInputError("candidate '" + text + "': '" + item + "' is not NAME=VALUE");
    candidate.values.emplace_back(item.substr(0, equals), parseNumber(item.substr(equals + 1), "candidate " + text));
  }
  if (candidate.values.empty()) throw InvalidInputError("candidate '" + text + "' has no values");
  return candidate;
}

double CandidateResult::value(const std::string& name) const {
  for (const auto& [key, value] : values)
    if (key == name) return value;
  throw InvalidInputError("the result of candidate " + candidate.text() + " has no value " + name);
}

std::string resultText(const CandidateResult& result, const std::string& inputs_hash) {
  std::string text = "candidate: " + result.candidate.text() + "\ninputs: " + inputs_hash +
                     "\nevaluation_s: " + optionText(result.evaluation_s) + "\n";
  if (result.failed()) {
    std::string error = result.error;
    for (char& c : error)
      if (c == '\n') c = ' ';
    text += "error: " + error + "\n";
  }
  for (const auto& [name, value] : result.values) text += "value " + name + ": " + optionText(value) + "\n";
  return text;
}

CandidateResult parseResultText(const std::string& text, std::string* inputs_hash) {
  CandidateResult result;
  bool has_candidate = false, has_inputs = false;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    const size_t colon = line.find(": ");
    if (colon == std::string::npos) throw InvalidInputError("result line '" + line + "' is not KEY: VALUE");
    const std::string key = line.substr(0, colon), value = line.substr(colon + 2);
    if (key == "candidate") {
      result.candidate = parseCandidate(value);
      has_candidate = true;
    } else if (key == "inputs") {
      *inputs_hash = value;
      has_inputs = true;
    } else if (key == "evaluation_s") {
      result.evaluation_s = parseNumber(value, "evaluation_s");
    } else if (key == "error") {
      result.error = value.empty() ? "unknown error" : value;
    } else if (key.rfind("value ", 0) == 0) {
      result.values.emplace_back(key.substr(6), parseNumber(value, key));
    } else {
      throw InvalidInputError("result line '" + line + "': unknown key " + key);
    }
  }
  if (!has_candidate || !has_inputs) throw InvalidInputError("a result needs the lines candidate: and inputs:");
  return result;
}

FixedParameters fixedWithCandidate(FixedParameters fixed, const Candidate& candidate) {
  FixedParameters added;
  if (!parseOptionText(candidate.text(), &added))
    throw InvalidInputError("candidate " + candidate.text() + " names a parameter that cannot be fixed");
  for (int i = 0; i < kNumIntrinsics; ++i) {
    if (added.left.values[i]) fixed.left.values[i] = added.left.values[i];
    if (added.right.values[i]) fixed.right.values[i] = added.right.values[i];
  }
  if (added.baseline_m) fixed.baseline_m = added.baseline_m;
  return fixed;
}

}  // namespace oneshot_calib::core
