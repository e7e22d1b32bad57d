#include "oneshot_calib/refinement/stage_worker.h"

#include <memory>

#include "oneshot_calib/errors.h"
#include "oneshot_calib/refinement/calibration_inputs.h"
#include "oneshot_calib/refinement/grid_inputs.h"
#include "oneshot_calib/refinement/sensitivity_analysis.h"

namespace oneshot_calib::core {

CandidateEvaluator stageEvaluator(const CandidateStage& stage) {
  const bool grid = stage.worker == kGridWorker;
  if (stage.worker != kSensitivityWorker && !grid)
    throw InvalidInputError("stage " + stage.name + ": unknown worker kind '" + stage.worker + "'");
  const std::string hash = grid ? gridInputsHash(stage.inputs_dir) : calibrationInputsHash(stage.inputs_dir);
  if (hash != stage.inputs_hash)
    throw IoError(stage.inputs_dir + ": the inputs have hash " + hash + ", stage " + stage.name + " expects " +
                  stage.inputs_hash);
  if (grid) {
    const auto evaluator = loadGridEvaluator(stage.inputs_dir);
    return [evaluator](const Candidate& candidate) { return evaluator->evaluate(candidate); };
  }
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
