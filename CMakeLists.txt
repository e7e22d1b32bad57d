cmake_minimum_required(VERSION 3.10)
project(oneshot_calib)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

set(ROS_COMPONENTS
  roscpp rosbag sensor_msgs std_msgs std_srvs geometry_msgs visualization_msgs nav_msgs
  image_transport cv_bridge tf2_ros message_generation
  message_filters nodelet pluginlib dynamic_reconfigure)
find_package(catkin REQUIRED COMPONENTS ${ROS_COMPONENTS})
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d features2d video)
find_package(Eigen3 REQUIRED)
find_package(Ceres REQUIRED)

file(GLOB MSG_FILES RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/msg ${CMAKE_CURRENT_SOURCE_DIR}/msg/*.msg)
add_message_files(FILES ${MSG_FILES})
generate_messages(DEPENDENCIES std_msgs sensor_msgs geometry_msgs)
# dynamic_reconfigure of the detector and the rectifier (oneshot_calib/<Name>Config.h).
generate_dynamic_reconfigure_options(cfg/BoardDetector.cfg cfg/StereoRectifier.cfg)

# catkin exports a dependency through <NAME>_INCLUDE_DIRS and <NAME>_LIBRARIES; Ceres
# names an imported target there, which a dependent package could not resolve, so the
# export spells out the library file and its include folders.
get_target_property(CERES_EXPORT_LIBRARIES Ceres::ceres LOCATION)
get_filename_component(CERES_LIBRARY_DIR ${CERES_EXPORT_LIBRARIES} DIRECTORY)
if(EXISTS ${CERES_LIBRARY_DIR}/libceres.so)
  # Debian's Ceres target names the static archive; the shared library brings its own
  # dependencies (glog, SuiteSparse, BLAS), which a dependent package would otherwise need.
  set(CERES_EXPORT_LIBRARIES ${CERES_LIBRARY_DIR}/libceres.so)
endif()
get_target_property(CERES_EXPORT_INCLUDE_DIRS Ceres::ceres INTERFACE_INCLUDE_DIRECTORIES)
# What a package that depends on oneshot_calib gets: the headers, the core, simulation
# and ROS libraries and everything their headers include (Ceres, std_srvs, ...).
catkin_package(
  INCLUDE_DIRS include
  LIBRARIES oneshot_calib_core oneshot_calib_sim oneshot_calib_ros
  CATKIN_DEPENDS roscpp rosbag sensor_msgs std_msgs std_srvs geometry_msgs visualization_msgs nav_msgs
                 image_transport cv_bridge tf2_ros message_runtime message_filters nodelet
                 dynamic_reconfigure
  DEPENDS OpenCV EIGEN3 CERES_EXPORT)

# build_ws/src/oneshot_calib holds links into the checkout (scripts/build.sh): the real
# checkout is the folder of the file package.xml links to; folders are installed from
# there (install(DIRECTORY) will not copy a link), and ../shared sits beside it.
get_filename_component(REAL_PACKAGE_XML ${CMAKE_CURRENT_SOURCE_DIR}/package.xml REALPATH)
get_filename_component(REAL_SOURCE_DIR ${REAL_PACKAGE_XML} DIRECTORY)

# --- ROS-free libraries: oneshot_calib_core, oneshot_calib_sim (cmake/core_libraries.cmake)
set(ONESHOT_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
include(cmake/core_libraries.cmake)

# --- ROS layer: node classes and message conversions ---------------------------
# The nodelets (src/ros/node_nodelet.cpp) are a library of their own, which only the
# nodelet manager loads (nodelet_plugins.xml); the standalone nodes link the classes.
file(GLOB ROS_SOURCES CONFIGURE_DEPENDS src/ros/*.cpp)
list(REMOVE_ITEM ROS_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/ros/node_nodelet.cpp)
add_library(oneshot_calib_ros ${ROS_SOURCES})
target_include_directories(oneshot_calib_ros PUBLIC include ${catkin_INCLUDE_DIRS})
target_link_libraries(oneshot_calib_ros PUBLIC oneshot_calib_core ${catkin_LIBRARIES})
add_dependencies(oneshot_calib_ros ${PROJECT_NAME}_generate_messages_cpp ${PROJECT_NAME}_gencfg)
add_library(oneshot_calib_nodelets src/ros/node_nodelet.cpp)
target_link_libraries(oneshot_calib_nodelets PUBLIC oneshot_calib_ros)

# --- shared code of the tools (src/tools/support), each library only what it needs --
# oneshot_calib_tool_support: the command line, image files, plots and progress bars (core only).
add_library(oneshot_calib_tool_support src/tools/support/command_line.cpp src/tools/support/fault_injection.cpp
  src/tools/support/image_sources.cpp src/tools/support/line_plot.cpp src/tools/support/progress_bar.cpp
  src/tools/support/sequence_tracker.cpp src/tools/support/stereo_frame_source.cpp
  src/tools/support/stage_execution.cpp src/tools/support/heat_map.cpp src/tools/support/kitti_odometry_sequences.cpp
  src/tools/support/refinement_drives.cpp src/tools/support/drive_track_cache.cpp)
target_link_libraries(oneshot_calib_tool_support PUBLIC oneshot_calib_core)
# oneshot_calib_tool_bag: stereo pairs in rosbags (rosbag API, no master) and the
# calibration's input from images, drives, bags or detections.
add_library(oneshot_calib_tool_bag src/tools/support/stereo_bag.cpp src/tools/support/calibration_input.cpp)
target_link_libraries(oneshot_calib_tool_bag PUBLIC oneshot_calib_ros oneshot_calib_tool_support)
# oneshot_calib_tool_synthetic: the files of synthetic board scenes (synth_scene, synth_drive).
add_library(oneshot_calib_tool_synthetic src/tools/support/synthetic_scene_files.cpp)
target_link_libraries(oneshot_calib_tool_synthetic PUBLIC oneshot_calib_tool_support oneshot_calib_sim)
# oneshot_calib_benchmark_support: OpenCV baselines and synthetic frames of the benchmarks.
add_library(oneshot_calib_benchmark_support
  src/tools/support/one_shot_mono_calibration.cpp src/tools/support/opencv_corner_baselines.cpp
  src/tools/support/opencv_odometry_baseline.cpp
  src/tools/support/region_error_grid.cpp src/tools/support/synthetic_frames.cpp)
target_link_libraries(oneshot_calib_benchmark_support PUBLIC oneshot_calib_sim)

# --- nodes (src/nodes/<name>.cpp): the ROS layer only ---------------------------
file(GLOB NODE_SOURCES CONFIGURE_DEPENDS src/nodes/*.cpp)
set(NODE_NAMES)
foreach(src ${NODE_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  list(APPEND NODE_NAMES ${name})
  add_executable(${name} ${src})
  target_link_libraries(${name} oneshot_calib_ros)
  install(TARGETS ${name} RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endforeach()

# --- command-line tools (src/tools/<name>.cpp): what each uses, no more ----------
# Every tool links oneshot_calib_tool_support; TOOL_LIBS_<name> adds the rest.
# Benchmarks (benchmark_*) are built for developers and not installed.
set(TOOL_LIBS_calibrate oneshot_calib_tool_bag)
set(TOOL_LIBS_sensitivity oneshot_calib_tool_bag)
set(TOOL_LIBS_refine_calibration oneshot_calib_tool_bag)
set(TOOL_LIBS_synth_scene oneshot_calib_tool_synthetic oneshot_calib_tool_bag)
set(TOOL_LIBS_synth_drive oneshot_calib_tool_synthetic oneshot_calib_tool_bag)
set(TOOL_LIBS_evaluate_detections oneshot_calib_sim)
set(TOOL_LIBS_compare_calibration oneshot_calib_sim)
set(TOOL_LIBS_rectification_error oneshot_calib_sim)
set(TOOL_LIBS_stereo_odometry oneshot_calib_tool_bag)
file(GLOB TOOL_SOURCES CONFIGURE_DEPENDS src/tools/*.cpp)
foreach(src ${TOOL_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} oneshot_calib_tool_support ${TOOL_LIBS_${name}})
  if(name MATCHES "^benchmark_")
    target_link_libraries(${name} oneshot_calib_benchmark_support)
  else()
    install(TARGETS ${name} RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
  endif()
endforeach()

install(TARGETS oneshot_calib_core oneshot_calib_sim oneshot_calib_ros oneshot_calib_nodelets
                oneshot_calib_tool_support oneshot_calib_tool_bag oneshot_calib_tool_synthetic
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY ${REAL_SOURCE_DIR}/include/ DESTINATION ${CATKIN_GLOBAL_INCLUDE_DESTINATION})
install(DIRECTORY ${REAL_SOURCE_DIR}/launch ${REAL_SOURCE_DIR}/config ${REAL_SOURCE_DIR}/rviz
        DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(FILES ${REAL_SOURCE_DIR}/nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

# --- tests ----------------------------------------------------------------------
if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  # Only tests read camera_info files with camera_calibration_parsers (the core has its own
  # reader and writer; the tests check that camera_calibration_parsers reads what it writes).
  find_package(camera_calibration_parsers REQUIRED)
  # Core tests: one gtest binary per test/<subsystem>/test_<name>.cpp, no ROS master,
  # linked with the simulation library (rendered scenes, ground truth).
  foreach(subsystem ${ONESHOT_CORE_SUBSYSTEMS} ${ONESHOT_SIM_SUBSYSTEMS})
    file(GLOB SUBSYSTEM_TESTS CONFIGURE_DEPENDS test/${subsystem}/test_*.cpp)
    foreach(src ${SUBSYSTEM_TESTS})
      get_filename_component(name ${src} NAME_WE)
      catkin_add_gtest(${subsystem}_${name} ${src} WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
      # gtest_main supplies main() (a test file may still define its own).
      target_link_libraries(${subsystem}_${name} oneshot_calib_sim GTest::gtest_main)
      target_include_directories(${subsystem}_${name} PRIVATE test)
      target_compile_definitions(${subsystem}_${name} PRIVATE
        ONESHOT_SHARED_DATA_DIR="${REAL_SOURCE_DIR}/../shared/data")
    endforeach()
  endforeach()
  # fake_odometry: the external odometry program of the --odometry-command tests (writes
  # drifted ground truth from the candidate's calib.txt), built for tests only.
  add_executable(fake_odometry test/refinement/fake_odometry.cpp)
  target_link_libraries(fake_odometry oneshot_calib_core)
  foreach(test_target refinement_test_command_odometry refinement_test_grid_slurm)
    add_dependencies(${test_target} fake_odometry)
    target_compile_definitions(${test_target} PRIVATE ONESHOT_FAKE_ODOMETRY="$<TARGET_FILE:fake_odometry>")
  endforeach()
  # Tool tests: one gtest per test/tools/test_<name>.cpp running the tools' binaries
  # (from the devel space, ONESHOT_TOOL_DIR) without a master, or a script of scripts/
  # (ONESHOT_SOURCE_DIR; test_soak runs scripts/soak.sh, which starts a master and the nodes).
  file(GLOB TOOL_TESTS CONFIGURE_DEPENDS test/tools/test_*.cpp)
  set(TOOL_NAMES)
  foreach(src ${TOOL_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    list(APPEND TOOL_NAMES ${name})
  endforeach()
  foreach(src ${TOOL_TESTS})
    get_filename_component(name ${src} NAME_WE)
    catkin_add_gtest(tools_${name} ${src} WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(tools_${name} oneshot_calib_core GTest::gtest_main)
    target_include_directories(tools_${name} PRIVATE test)
    target_compile_definitions(tools_${name} PRIVATE
      ONESHOT_TOOL_DIR="${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION}"
      ONESHOT_DEVEL_DIR="${CATKIN_DEVEL_PREFIX}" ONESHOT_SOURCE_DIR="${REAL_SOURCE_DIR}")
    add_dependencies(tools_${name} ${TOOL_NAMES} ${NODE_NAMES})
  endforeach()
  add_dependencies(tools_test_refine_kill_cli fake_odometry)
  target_compile_definitions(tools_test_refine_kill_cli PRIVATE ONESHOT_FAKE_ODOMETRY="$<TARGET_FILE:fake_odometry>")
  # ROS-library tests without a master: one gtest per test/ros_gtest/test_<name>.cpp.
  file(GLOB ROS_GTESTS CONFIGURE_DEPENDS test/ros_gtest/test_*.cpp)
  foreach(src ${ROS_GTESTS})
    get_filename_component(name ${src} NAME_WE)
    catkin_add_gtest(ros_${name} ${src} WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(ros_${name} oneshot_calib_ros ${camera_calibration_parsers_LIBRARIES} GTest::gtest_main)
    target_include_directories(ros_${name} PRIVATE test)
  endforeach()
  # Installation: `cmake --install` of this build into a temporary DESTDIR, then
  # detect_boards and calibrate run from there and a dependent package builds against it
  # (test/install/test_install.cpp).
  catkin_add_gtest(install_test_install test/install/test_install.cpp WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(install_test_install GTest::gtest_main)
  target_include_directories(install_test_install PRIVATE test)
  target_compile_definitions(install_test_install PRIVATE
    ONESHOT_WORKSPACE_BUILD_DIR="${CMAKE_BINARY_DIR}" ONESHOT_CMAKE_COMMAND="${CMAKE_COMMAND}"
    ONESHOT_INSTALL_PREFIX="${CMAKE_INSTALL_PREFIX}" ONESHOT_SOURCE_DIR="${REAL_SOURCE_DIR}")
  # Node tests: test/ros/<name>.test with a gtest node test/ros/<name>.cpp.
  file(GLOB ROS_TESTS CONFIGURE_DEPENDS test/ros/*.test)
  foreach(launch ${ROS_TESTS})
    get_filename_component(name ${launch} NAME_WE)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test/ros/${name}.cpp)
      add_rostest_gtest(rostest_${name} ${launch} test/ros/${name}.cpp)
      target_link_libraries(rostest_${name} oneshot_calib_ros oneshot_calib_sim ${GTEST_LIBRARIES})
      target_include_directories(rostest_${name} PRIVATE test)
      target_compile_definitions(rostest_${name} PRIVATE
        ONESHOT_TOOL_DIR="${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION}")
      add_dependencies(rostest_${name} ${PROJECT_NAME}_generate_messages_cpp)
    else()
      add_rostest(${launch})
    endif()
  endforeach()
endif()
