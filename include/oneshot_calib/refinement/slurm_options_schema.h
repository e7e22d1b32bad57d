#pragma once
/// The schema of SlurmOptions (option_schema.h).
#include "oneshot_calib/io/option_schema.h"
#include "oneshot_calib/refinement/slurm_executor.h"

namespace oneshot_calib::core {

template <typename Options, typename Visitor>
IfOptionsOf<Options, SlurmOptions> forEachOption(Options& options, Visitor&& visit) {
  visit(OptionSpec{"partition", "", "Slurm partition of the job array; empty: the cluster's default"},
        options.partition);
  visit(OptionSpec{"time_limit", "", "time limit of each array task, sbatch --time format"}, options.time_limit);
  visit(OptionSpec{"memory_mb", "MB", "memory of each array task (sbatch --mem)", 1.0, 1e7}, options.memory_mb);
  visit(OptionSpec{"candidates_per_task", "", "candidates one array task evaluates", 1.0, 1e6},
        options.candidates_per_task);
  visit(OptionSpec{"sbatch_args", "", "further sbatch arguments, separated by spaces"}, options.sbatch_args);
  visit(OptionSpec{"poll_interval_s", "s", "time between two looks at squeue", 0.05, 3600.0},
        options.poll_interval_s);
}

}  // namespace oneshot_calib::core
