#pragma once
/// The schema of CommandOdometryOptions (option_schema.h).
#include "oneshot_calib/io/option_schema.h"
#include "oneshot_calib/refinement/command_odometry.h"

namespace oneshot_calib::core {

template <typename Options, typename Visitor>
IfOptionsOf<Options, CommandOdometryOptions> forEachOption(Options& options, Visitor&& visit) {
  visit(OptionSpec{"odometry_timeout_s", "s",
                   "time one run of --odometry-command may take before it is killed (then retried once)", 0.01, 1e7},
        options.odometry_timeout_s);
}

}  // namespace oneshot_calib::core
