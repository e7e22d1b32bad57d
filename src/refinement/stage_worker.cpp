#include "oneshot_calib/refinement/stage_worker.h"

#include <memory>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/refinement/calibration_inputs.h"
#include "oneshot_calib/refinement/sensitivity_analysis.h"

namespace oneshot_calib::core {

CandidateEvaluator stageEvaluator(const CandidateStage& stage) {
  if (stage.worker != kSensitivityWorker)
    throw InvalidInputError("stage " + stage.name + ": unknown worker kind '" + stage.worker + "'");
  const std::string hash = calibrationInputsHash(stage.inputs_dir);
  if (hash != stage.inputs_hash)
    throw IoError(stage.inputs_dir + ": the inputs have hash " + hash + ", stage " + stage.name + " expects " +
                  stage.inputs_hash);
  const auto analysis = std::make_shared<const SensitivityAnalysis>(readCalibrationInputs(stage.inputs_dir));
  return [analysis](const Candidate& candidate) { return analysis->evaluate(candidate); };
}

int runStageTask(const CandidateStage& stage, int task, const CandidateCache& cache) {
  const std::vector<Candidate> candidates = stage.taskCandidates(task);
  int evaluated = 0;
  CandidateEvaluator evaluate;
  for (const Candidate& candidate : candidates) {
    if (cache.find(candidate)) continue;
    if (!evaluate) evaluate = stageEvaluator(stage);
    evaluateAndStore(evaluate, candidate, cache);
    ++evaluated;
  }
  return evaluated;
}

}  // namespace oneshot_calib::core
