# The ROS-free libraries (OpenCV, Eigen and Ceres only), one folder per subsystem:
#   oneshot_calib_core  src/{detection,calibration,geometry,io,odometry,refinement}
#   oneshot_calib_sim   src/{simulation,evaluation}: renderer, ground truth, evaluation
#                       (tools, tests and benchmarks link it; nodes do not)
# Included by the package's CMakeLists.txt and by cmake/core_only/CMakeLists.txt, which
# builds these libraries with no ROS include path at all (the CI check of the rule).
# Expects ONESHOT_SOURCE_DIR (the package root), OpenCV, Eigen3 and Ceres found.
set(ONESHOT_CORE_SUBSYSTEMS detection calibration geometry io odometry refinement)
set(ONESHOT_SIM_SUBSYSTEMS simulation evaluation)

function(oneshot_add_core_library target)
  set(sources)
  foreach(subsystem ${ARGN})
    file(GLOB subsystem_sources CONFIGURE_DEPENDS ${ONESHOT_SOURCE_DIR}/src/${subsystem}/*.cpp)
    list(APPEND sources ${subsystem_sources})
  endforeach()
  add_library(${target} ${sources})
  target_include_directories(${target} PUBLIC ${ONESHOT_SOURCE_DIR}/include ${OpenCV_INCLUDE_DIRS}
                                               ${EIGEN3_INCLUDE_DIR})
endfunction()

oneshot_add_core_library(oneshot_calib_core ${ONESHOT_CORE_SUBSYSTEMS})
target_link_libraries(oneshot_calib_core PUBLIC ${OpenCV_LIBS} Ceres::ceres)

oneshot_add_core_library(oneshot_calib_sim ${ONESHOT_SIM_SUBSYSTEMS})
target_link_libraries(oneshot_calib_sim PUBLIC oneshot_calib_core)
