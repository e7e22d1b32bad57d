cmake_minimum_required(VERSION 3.10)
project(oneshot_calib)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

set(ROS_COMPONENTS
  roscpp rosbag sensor_msgs std_msgs std_srvs geometry_msgs visualization_msgs
  image_transport cv_bridge tf2_ros camera_calibration_parsers message_generation)
find_package(catkin REQUIRED COMPONENTS ${ROS_COMPONENTS})
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d features2d)
find_package(Eigen3 REQUIRED)
find_package(Ceres REQUIRED)

file(GLOB MSG_FILES RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/msg ${CMAKE_CURRENT_SOURCE_DIR}/msg/*.msg)
add_message_files(FILES ${MSG_FILES})
generate_messages(DEPENDENCIES std_msgs sensor_msgs geometry_msgs)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES oneshot_calib_core oneshot_calib_ros
  CATKIN_DEPENDS roscpp sensor_msgs std_msgs geometry_msgs visualization_msgs
                 image_transport cv_bridge tf2_ros message_runtime
  DEPENDS OpenCV EIGEN3)

# --- ROS-free core: OpenCV, Eigen and Ceres only -------------------------------
file(GLOB CORE_SOURCES CONFIGURE_DEPENDS src/core/*.cpp)
add_library(oneshot_calib_core ${CORE_SOURCES})
target_include_directories(oneshot_calib_core PUBLIC include ${OpenCV_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIR})
target_link_libraries(oneshot_calib_core PUBLIC ${OpenCV_LIBS} Ceres::ceres)

# --- ROS layer: node classes and message conversions ---------------------------
file(GLOB ROS_SOURCES CONFIGURE_DEPENDS src/ros/*.cpp)
add_library(oneshot_calib_ros ${ROS_SOURCES})
target_include_directories(oneshot_calib_ros PUBLIC include ${catkin_INCLUDE_DIRS})
target_link_libraries(oneshot_calib_ros PUBLIC oneshot_calib_core ${catkin_LIBRARIES})
add_dependencies(oneshot_calib_ros ${PROJECT_NAME}_generate_messages_cpp)

# --- nodes (src/nodes/<name>.cpp) and command-line tools (src/tools/<name>.cpp) --
file(GLOB NODE_SOURCES CONFIGURE_DEPENDS src/nodes/*.cpp)
file(GLOB TOOL_SOURCES CONFIGURE_DEPENDS src/tools/*.cpp)
file(GLOB TOOL_SUPPORT_SOURCES CONFIGURE_DEPENDS src/tools/support/*.cpp)
if(TOOL_SUPPORT_SOURCES)
  add_library(oneshot_calib_tool_support ${TOOL_SUPPORT_SOURCES})
  target_link_libraries(oneshot_calib_tool_support PUBLIC oneshot_calib_ros)
  set(TOOL_SUPPORT_LIB oneshot_calib_tool_support)
endif()
foreach(src ${NODE_SOURCES} ${TOOL_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} oneshot_calib_ros ${TOOL_SUPPORT_LIB})
  install(TARGETS ${name} RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endforeach()

install(TARGETS oneshot_calib_core oneshot_calib_ros
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/ DESTINATION ${CATKIN_GLOBAL_INCLUDE_DESTINATION})
install(DIRECTORY launch config rviz DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

# --- tests ----------------------------------------------------------------------
if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  # build_ws/src/oneshot_calib holds links into the checkout: ../shared sits beside the
  # real checkout, the folder of the file package.xml links to.
  get_filename_component(REAL_PACKAGE_XML ${CMAKE_CURRENT_SOURCE_DIR}/package.xml REALPATH)
  get_filename_component(REAL_SOURCE_DIR ${REAL_PACKAGE_XML} DIRECTORY)
  # Core tests: one gtest binary per test/core/test_<name>.cpp, no ROS master.
  file(GLOB CORE_TESTS CONFIGURE_DEPENDS test/core/test_*.cpp)
  foreach(src ${CORE_TESTS})
    get_filename_component(name ${src} NAME_WE)
    catkin_add_gtest(core_${name} ${src} WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
    # gtest_main supplies main() (a test file may still define its own).
    target_link_libraries(core_${name} oneshot_calib_core GTest::gtest_main)
    target_compile_definitions(core_${name} PRIVATE
      ONESHOT_SHARED_DATA_DIR="${REAL_SOURCE_DIR}/../shared/data")
  endforeach()
  # ROS-library tests without a master: one gtest per test/ros_gtest/test_<name>.cpp.
  file(GLOB ROS_GTESTS CONFIGURE_DEPENDS test/ros_gtest/test_*.cpp)
  foreach(src ${ROS_GTESTS})
    get_filename_component(name ${src} NAME_WE)
    catkin_add_gtest(ros_${name} ${src} WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(ros_${name} oneshot_calib_ros GTest::gtest_main)
  endforeach()
  # Node tests: test/ros/<name>.test with a gtest node test/ros/<name>.cpp.
  file(GLOB ROS_TESTS CONFIGURE_DEPENDS test/ros/*.test)
  foreach(launch ${ROS_TESTS})
    get_filename_component(name ${launch} NAME_WE)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test/ros/${name}.cpp)
      add_rostest_gtest(rostest_${name} ${launch} test/ros/${name}.cpp)
      target_link_libraries(rostest_${name} oneshot_calib_ros ${GTEST_LIBRARIES})
      add_dependencies(rostest_${name} ${PROJECT_NAME}_generate_messages_cpp)
    else()
      add_rostest(${launch})
    endif()
  endforeach()
endif()
