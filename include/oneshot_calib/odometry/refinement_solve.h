#pragma once
/// How the odometry's refinements (motion_estimator.h, sliding_window_refiner.h) run
/// Ceres: one thread, silent, at most max_iterations.
#include <ceres/problem.h>
#include <ceres/solver.h>

namespace oneshot_calib::core {

inline ceres::Solver::Summary solveRefinement(ceres::Problem* problem, ceres::LinearSolverType linear_solver,
                                              int max_iterations) {
  ceres::Solver::Options solver;
  solver.linear_solver_type = linear_solver;
  solver.max_num_iterations = max_iterations;
  solver.num_threads = 1;
  solver.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(solver, problem, &summary);
  return summary;
}

}  // namespace oneshot_calib::core
