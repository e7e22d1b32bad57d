#pragma once
/// The worker side of a stage (docs/refinement.md): the evaluator of a stage's worker
/// kind, built from its inputs folder, and one array task's work. `refine_worker` runs
/// runStageTask for Slurm; LocalExecutor calls the same evaluator in threads.
///
/// Worker kinds: "sensitivity" (inputs: calibration_inputs.h; a candidate is the value
/// of the probed parameter, evaluated by SensitivityAnalysis from the free solution).
/// "grid" (inputs: grid_inputs.h; a candidate holds fx0, cx0, cy0 and baseline_m,
/// evaluated by OdometryCandidateEvaluator: re-solve, rectify, cached-track odometry or
/// the inputs' odometry command).
#include <string>

#include "oneshot_calib/refinement/candidate_executor.h"

namespace oneshot_calib::core {

constexpr const char* kSensitivityWorker = "sensitivity";
constexpr const char* kGridWorker = "grid";

/// The evaluator of stage.worker on stage.inputs_dir. Throws InvalidInputError for an
/// unknown kind, IoError when the inputs cannot be read or their hash is not
/// stage.inputs_hash, and what preparing the evaluation throws (the free calibration).
CandidateEvaluator stageEvaluator(const CandidateStage& stage);

/// Evaluates the candidates of `task` the cache does not hold and stores them; returns
/// how many it evaluated.
int runStageTask(const CandidateStage& stage, int task, const CandidateCache& cache);

}  // namespace oneshot_calib::core
