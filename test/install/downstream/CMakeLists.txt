# A package that depends on the installed oneshot_calib (test/install/test_install.cpp
# configures and builds it against the installation): what catkin_package exports must
# be enough to compile against the core's headers (Ceres included) and link its libraries.
cmake_minimum_required(VERSION 3.10)
project(oneshot_calib_downstream CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(catkin REQUIRED COMPONENTS oneshot_calib)
add_executable(downstream main.cpp)
target_include_directories(downstream PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(downstream ${catkin_LIBRARIES})
