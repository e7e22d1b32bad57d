<?xml version="1.0"?>
<package format="3">
  <name>oneshot_calib</name>
  <version>0.1.0</version>
  <description>
    One-shot calibration of stereo camera rigs from a single image pair showing
    many checkerboards at once (the KITTI calibration setup): a line-intersection
    multi-board detector, a Ceres stereo calibrator and a rectifier, as ROS nodes
    and as offline command-line tools.
  </description>
  <maintainer email="dev@oneshot-calib.invalid">oneshot_calib developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>

  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>

  <depend>roscpp</depend>
  <depend>rosbag</depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>geometry_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>image_transport</depend>
  <depend>cv_bridge</depend>
  <depend>tf2_ros</depend>
  <depend>message_filters</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>dynamic_reconfigure</depend>
  <depend>libopencv-dev</depend>
  <depend>eigen</depend>
  <depend>libceres-dev</depend>

  <!-- the rviz demo (launch/demo.launch, rviz/oneshot_calib.rviz) -->
  <exec_depend>rviz</exec_depend>

  <test_depend>rostest</test_depend>
  <test_depend>rosgraph_msgs</test_depend>
  <test_depend>camera_calibration_parsers</test_depend>
  <test_depend>gtest</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
