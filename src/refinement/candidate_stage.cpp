#include "oneshot_calib/refinement/candidate_stage.h"

#include <sstream>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/io/option_schema.h"
#include "oneshot_calib/io/text_file.h"

namespace oneshot_calib::core {

int CandidateStage::taskCount() const {
  if (candidates_per_task < 1) throw InvalidInputError("candidates_per_task must be at least 1");
  return static_cast<int>((candidates.size() + candidates_per_task - 1) / candidates_per_task);
}

std::vector<Candidate> CandidateStage::taskCandidates(int task) const {
  if (task < 0 || task >= taskCount())
    throw InvalidInputError("stage " + name + " has tasks 0 to " + std::to_string(taskCount() - 1) + ", not " +
                            std::to_string(task));
  const size_t begin = static_cast<size_t>(task) * candidates_per_task;
  const size_t end = std::min(candidates.size(), begin + candidates_per_task);
  return {candidates.begin() + begin, candidates.begin() + end};
}

int CandidateStage::taskOf(size_t index) const { return static_cast<int>(index / candidates_per_task); }

void writeCandidateStage(const std::string& path, const CandidateStage& stage) {
  std::string text = "name: " + stage.name + "\nworker: " + stage.worker + "\ninputs_dir: " + stage.inputs_dir +
                     "\ninputs_hash: " + stage.inputs_hash +
                     "\ncandidates_per_task: " + std::to_string(stage.candidates_per_task) + "\n";
  for (const Candidate& candidate : stage.candidates) text += "candidate: " + candidate.text() + "\n";
  writeTextFile(path, text);
}

CandidateStage readCandidateStage(const std::string& path) {
  CandidateStage stage;
  std::istringstream lines(readTextFile(path));
  try {
    for (std::string line; std::getline(lines, line);) {
      const size_t colon = line.find(": ");
      if (colon == std::string::npos) throw InvalidInputError("line '" + line + "' is not KEY: VALUE");
      const std::string key = line.substr(0, colon), value = line.substr(colon + 2);
      if (key == "name") {
        stage.name = value;
      } else if (key == "worker") {
        stage.worker = value;
      } else if (key == "inputs_dir") {
        stage.inputs_dir = value;
      } else if (key == "inputs_hash") {
        stage.inputs_hash = value;
      } else if (key == "candidates_per_task") {
        if (!parseOptionText(value, &stage.candidates_per_task) || stage.candidates_per_task < 1)
          throw InvalidInputError("candidates_per_task '" + value + "' is not a positive integer");
      } else if (key == "candidate") {
        stage.candidates.push_back(parseCandidate(value));
      } else {
        throw InvalidInputError("unknown key " + key);
      }
    }
  } catch (const InvalidInputError& e) {
    throw IoError(path + ": " + e.what());
  }
  if (stage.name.empty() || stage.worker.empty() || stage.inputs_hash.empty())
    throw IoError(path + ": a stage needs name, worker and inputs_hash");
  return stage;
}

}  // namespace oneshot_calib::core
