# Builds the ROS-free libraries alone, without catkin and without any ROS include path:
# a core source that includes a ROS header fails here (scripts/check_core_ros_free.sh,
# run by .ci/run).
cmake_minimum_required(VERSION 3.10)
project(oneshot_calib_core_only CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d features2d video)
find_package(Eigen3 REQUIRED)
find_package(Ceres REQUIRED)
get_filename_component(ONESHOT_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)

# ROS 1 from Debian installs its headers in /usr/include beside everything else, so
# leaving ROS off the include path is not enough: every header of an installed catkin
# package (a folder /usr/share/<pkg>/package.xml with headers in /usr/include/<pkg>, and
# roscpp's /usr/include/ros) is shadowed by one that stops the build with #error.
set(POISON_DIR ${CMAKE_BINARY_DIR}/ros_headers_forbidden)
file(GLOB CATKIN_MANIFESTS /usr/share/*/package.xml)
set(ROS_HEADER_DIRS ros)
foreach(manifest ${CATKIN_MANIFESTS})
  get_filename_component(package_dir ${manifest} DIRECTORY)
  get_filename_component(package ${package_dir} NAME)
  list(APPEND ROS_HEADER_DIRS ${package})
endforeach()
list(REMOVE_DUPLICATES ROS_HEADER_DIRS)
set(POISONED 0)
foreach(dir ${ROS_HEADER_DIRS})
  if(IS_DIRECTORY /usr/include/${dir})
    file(GLOB_RECURSE headers RELATIVE /usr/include /usr/include/${dir}/*)
    foreach(header ${headers})
      file(WRITE ${POISON_DIR}/${header} "#error \"ROS header <${header}> included in the ROS-free core\"\n")
      math(EXPR POISONED "${POISONED} + 1")
    endforeach()
  endif()
endforeach()
message(STATUS "core_only: ${POISONED} ROS headers shadowed by #error")
if(POISONED EQUAL 0)
  message(FATAL_ERROR "core_only: no ROS header found to shadow; the check would prove nothing")
endif()
include_directories(BEFORE ${POISON_DIR})
include(${ONESHOT_SOURCE_DIR}/cmake/core_libraries.cmake)
