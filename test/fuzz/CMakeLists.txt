# libFuzzer targets, one per test/fuzz/fuzz_<name>.cpp, on the ROS-free core built with
# clang and AddressSanitizer + UndefinedBehaviorSanitizer (no catkin). scripts/fuzz.sh
# configures, builds and runs them:
#   CC=clang-14 CXX=clang++-14 cmake -S test/fuzz -B build_fuzz && cmake --build build_fuzz
cmake_minimum_required(VERSION 3.10)
project(oneshot_calib_fuzz CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "fuzz: libFuzzer needs clang (CXX=clang++-14)")
endif()
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
# Every library gets the sanitizers and the coverage instrumentation; only the fuzz
# targets link libFuzzer's main.
set(SANITIZERS address,undefined)
add_compile_options(-fsanitize=fuzzer-no-link,${SANITIZERS} -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
add_link_options(-fsanitize=${SANITIZERS})
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d features2d video)
find_package(Eigen3 REQUIRED)
find_package(Ceres REQUIRED)
get_filename_component(ONESHOT_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
include(${ONESHOT_SOURCE_DIR}/cmake/core_libraries.cmake)
# The subsystems the targets reach (the solver's calibration/ is not fuzzed and is the
# slowest to build with sanitizers); a static library, so only what is used is linked.
oneshot_add_core_library(oneshot_calib_fuzzed detection geometry io odometry)
target_link_libraries(oneshot_calib_fuzzed PUBLIC ${OpenCV_LIBS} Ceres::ceres)

# The Board message conversion needs the generated message headers (a catkin build
# writes them to build_ws/devel/include) and ROS's headers; skipped without them.
set(ONESHOT_MSG_INCLUDE_DIR ${ONESHOT_SOURCE_DIR}/build_ws/devel/include CACHE PATH "generated message headers")
file(GLOB FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
if(NOT EXISTS ${ONESHOT_MSG_INCLUDE_DIR}/oneshot_calib/Board.h)
  message(STATUS "fuzz: no ${ONESHOT_MSG_INCLUDE_DIR}/oneshot_calib/Board.h (run scripts/build.sh): "
                 "fuzz_board_conversion skipped")
  list(FILTER FUZZ_SOURCES EXCLUDE REGEX "fuzz_board_conversion")
endif()
add_custom_target(fuzz_all)
foreach(source ${FUZZ_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source} ${CMAKE_CURRENT_SOURCE_DIR}/input_file.cpp)
  target_link_libraries(${name} oneshot_calib_fuzzed)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(fuzz_all ${name})
endforeach()
if(TARGET fuzz_board_conversion)
  target_sources(fuzz_board_conversion PRIVATE ${ONESHOT_SOURCE_DIR}/src/ros/board_conversions.cpp)
  target_include_directories(fuzz_board_conversion PRIVATE ${ONESHOT_MSG_INCLUDE_DIR})
  target_link_libraries(fuzz_board_conversion roscpp_serialization rostime)
endif()
