#pragma once
/// The schema of GridSearchOptions (option_schema.h).
#include "oneshot_calib/io/option_schema.h"
#include "oneshot_calib/refinement/grid_search.h"

namespace oneshot_calib::core {

template <typename Options, typename Visitor>
IfOptionsOf<Options, GridSearchOptions> forEachOption(Options& options, Visitor&& visit) {
  visit(OptionSpec{"search", "which grids each stage evaluates",
                   {{"coarse-to-fine", static_cast<int>(SearchStrategy::coarse_to_fine)},
                    {"full", static_cast<int>(SearchStrategy::full)},
                    {"coordinate", static_cast<int>(SearchStrategy::coordinate)}}},
        options.search);
  visit(OptionSpec{"range_px", "px", "half width of the fx, cx, cy grids around the centre", 0.0, 1e4},
        options.range_px);
  visit(OptionSpec{"step_px", "px", "finest step of the fx, cx, cy grids", 1e-6, 1e4}, options.step_px);
  visit(OptionSpec{"baseline_range_mm", "mm", "half width of the baseline grid around the centre", 0.0, 1e4},
        options.baseline_range_mm);
  visit(OptionSpec{"baseline_step_mm", "mm", "finest step of the baseline grid", 1e-6, 1e4},
        options.baseline_step_mm);
  visit(OptionSpec{"intrinsics_objective", "what the fx, cx, cy stage minimises (pooled mean)",
                   {{"r_err", static_cast<int>(SearchObjective::r_err)},
                    {"t_err", static_cast<int>(SearchObjective::t_err)}}},
        options.intrinsics_objective);
  visit(OptionSpec{"baseline_objective", "what the baseline stage minimises (pooled mean)",
                   {{"r_err", static_cast<int>(SearchObjective::r_err)},
                    {"t_err", static_cast<int>(SearchObjective::t_err)}}},
        options.baseline_objective);
  visit(OptionSpec{"baseline_first", "", "search the baseline before fx, cx, cy"}, options.baseline_first);
  visit(OptionSpec{"tie_tolerance", "",
                   "fraction of a batch's least objective within which candidates are tied, the other objective "
                   "choosing among them",
                   0.0, 1.0},
        options.tie_tolerance);
  visit(OptionSpec{"max_coordinate_rounds", "", "most rounds of the coordinate search", 1.0, 1000.0},
        options.max_coordinate_rounds);
  visit(OptionSpec{"stage_passes", "", "passes over both stages at most; after the first, +-1 step around the best until a pass changes nothing", 1.0,
                   100.0},
        options.stage_passes);
}

}  // namespace oneshot_calib::core
