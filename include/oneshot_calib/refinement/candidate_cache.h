#pragma once
/// The refinement's cache of evaluated candidates on disk (docs/refinement.md): one
/// file per candidate, keyed by the candidate's values and the hash of the inputs it was
/// evaluated on, written atomically (temporary + rename), so that a finished candidate
/// is never recomputed, an interrupted run resumes and workers on several machines can
/// share one folder. Every evaluation also leaves a marker file, so that a run can count
/// how often candidates were evaluated (a candidate evaluated twice has two markers).
#include <optional>
#include <string>

#include "oneshot_calib/refinement/candidate.h"

namespace oneshot_calib::core {

/// 16 hex digits of the 64-bit FNV-1a hash of `bytes`.
std::string contentHash(const std::string& bytes);

class CandidateCache {
 public:
  /// The cache in `dir` for inputs of hash `inputs_hash`: results in
  /// dir/results/HASH/, markers in dir/results/HASH/evaluations/ (created). Throws
  /// IoError naming the folder when it cannot be created.
  CandidateCache(std::string dir, std::string inputs_hash);

  const std::string& dir() const { return dir_; }
  const std::string& inputsHash() const { return inputs_hash_; }
  /// The file of the candidate's result.
  std::string resultPath(const Candidate& candidate) const;

  /// The stored result, if the candidate was evaluated on these inputs. Throws IoError
  /// for a file that cannot be read or parsed or belongs to another candidate.
  std::optional<CandidateResult> find(const Candidate& candidate) const;
  /// Stores the result atomically and leaves one evaluation marker. Throws IoError.
  void store(const CandidateResult& result) const;
  /// Evaluations recorded so far (markers), over all processes that used the folder.
  int evaluationCount() const;

 private:
  std::string dir_;
  std::string inputs_hash_;
  std::string results_dir_;
};

}  // namespace oneshot_calib::core
