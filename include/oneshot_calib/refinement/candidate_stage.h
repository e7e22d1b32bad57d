#pragma once
/// A stage of the refinement: candidates evaluated by one kind of worker on one set of
/// inputs, split into chunks for the tasks of a job array (docs/refinement.md). The
/// stage file is what a worker process gets (`refine_worker --stage FILE --task N`).
#include <string>
#include <vector>

#include "oneshot_calib/refinement/candidate.h"

namespace oneshot_calib::core {

struct CandidateStage {
  std::string name;         ///< e.g. "sensitivity_fx0"; names the job and its logs
  std::string worker;       ///< the kind of evaluation, e.g. "sensitivity"
  std::string inputs_dir;   ///< where the worker reads its inputs
  std::string inputs_hash;  ///< their hash (the cache's key)
  std::vector<Candidate> candidates;
  int candidates_per_task = 1;

  /// ceil(candidates / candidates_per_task).
  int taskCount() const;
  /// The candidates of task `task` (0-based), consecutive ones of the list; throws
  /// InvalidInputError for a task out of range.
  std::vector<Candidate> taskCandidates(int task) const;
  /// The task that evaluates candidate `index` of the list.
  int taskOf(size_t index) const;
};

/// Writes the stage atomically as text (one "KEY: VALUE" line per field, then one
/// "candidate: TEXT" line per candidate); throws IoError naming the file.
void writeCandidateStage(const std::string& path, const CandidateStage& stage);
/// Reads writeCandidateStage's file; throws IoError naming the file when it cannot be
/// read or is malformed.
CandidateStage readCandidateStage(const std::string& path);

}  // namespace oneshot_calib::core
