#pragma once
/// The schema of SensitivityOptions (option_schema.h).
#include "oneshot_calib/io/option_schema.h"
#include "oneshot_calib/refinement/sensitivity_analysis.h"

namespace oneshot_calib::core {

template <typename Options, typename Visitor>
IfOptionsOf<Options, SensitivityOptions> forEachOption(Options& options, Visitor&& visit) {
  visit(OptionSpec{"parameter", "the probed parameter: the left camera's fx, cx, cy or the baseline",
                   {{"fx", static_cast<int>(SensitivityParameter::fx)},
                    {"cx", static_cast<int>(SensitivityParameter::cx)},
                    {"cy", static_cast<int>(SensitivityParameter::cy)},
                    {"baseline", static_cast<int>(SensitivityParameter::baseline)}}},
        options.parameter);
  visit(OptionSpec{"offset_min_px", "px", "fx, cx, cy: first grid value, relative to the free value", -1e4, 1e4},
        options.offset_min_px);
  visit(OptionSpec{"offset_max_px", "px", "fx, cx, cy: last grid value, relative to the free value", -1e4, 1e4},
        options.offset_max_px);
  visit(OptionSpec{"step_px", "px", "fx, cx, cy: grid step", 1e-6, 1e4}, options.step_px);
  visit(OptionSpec{"offset_min_mm", "mm", "baseline: first grid value, relative to the free value", -1e4, 1e4},
        options.offset_min_mm);
  visit(OptionSpec{"offset_max_mm", "mm", "baseline: last grid value, relative to the free value", -1e4, 1e4},
        options.offset_max_mm);
  visit(OptionSpec{"step_mm", "mm", "baseline: grid step", 1e-6, 1e4}, options.step_mm);
}

}  // namespace oneshot_calib::core
