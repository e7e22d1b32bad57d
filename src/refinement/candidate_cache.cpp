#include "oneshot_calib/refinement/candidate_cache.h"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/io/text_file.h"

namespace fs = std::filesystem;

namespace oneshot_calib::core {
namespace {

void createDirectories(const fs::path& dir) {
  std::error_code error;
  fs::create_directories(dir, error);
  if (error || !fs::is_directory(dir)) throw IoError(dir.string() + ": cannot create directory");
}

/// A name no other evaluation (thread, process or machine) uses: host, pid, time, counter.
std::string uniqueSuffix() {
  static std::atomic<long> counter{0};
  char host[256] = "host";
  gethostname(host, sizeof(host) - 1);
  const long long now_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                               std::chrono::system_clock::now().time_since_epoch()).count();
  return std::string(host) + "." + std::to_string(getpid()) + "." + std::to_string(now_ns) + "." +
         std::to_string(counter++);
}

}  // namespace

std::string contentHash(const std::string& bytes) {
  unsigned long long hash = 14695981039346656037ull;
  for (const unsigned char byte : bytes) {
    hash ^= byte;
    hash *= 1099511628211ull;
  }
  char text[17];
  std::snprintf(text, sizeof(text), "%016llx", hash);
  return text;
}

CandidateCache::CandidateCache(std::string dir, std::string inputs_hash)
    : dir_(std::move(dir)), inputs_hash_(std::move(inputs_hash)) {
  if (inputs_hash_.empty()) throw InvalidInputError("a candidate cache needs the hash of its inputs");
  results_dir_ = (fs::path(dir_) / "results" / inputs_hash_).string();
  createDirectories(fs::path(results_dir_) / "evaluations");
}

std::string CandidateCache::resultPath(const Candidate& candidate) const {
  return (fs::path(results_dir_) / (contentHash(candidate.text()) + ".txt")).string();
}

std::optional<CandidateResult> CandidateCache::find(const Candidate& candidate) const {
  const std::string path = resultPath(candidate);
  if (!fs::exists(path)) return std::nullopt;
  std::string inputs_hash;
  CandidateResult result;
  try {
    result = parseResultText(readTextFile(path), &inputs_hash);
  } catch (const InvalidInputError& e) {
    throw IoError(path + ": " + e.what());
  }
  if (result.candidate.text() != candidate.text() || inputs_hash != inputs_hash_)
    throw IoError(path + ": holds candidate " + result.candidate.text() + " of inputs " + inputs_hash +
                  ", not " + candidate.text() + " of " + inputs_hash_);
  return result;
}

void CandidateCache::store(const CandidateResult& result) const {
  const std::string path = resultPath(result.candidate);
  writeTextFile((fs::path(results_dir_) / "evaluations" / (fs::path(path).stem().string() + "." + uniqueSuffix()))
                    .string(),
                result.candidate.text() + "\n");
  writeTextFile(path, resultText(result, inputs_hash_));
}

int CandidateCache::evaluationCount() const {
  int count = 0;
  for (const fs::directory_entry& entry : fs::directory_iterator(fs::path(results_dir_) / "evaluations"))
    if (entry.path().string().find(".tmp.") == std::string::npos) ++count;
  return count;
}

}  // namespace oneshot_calib::core
