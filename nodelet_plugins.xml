<!-- The package's nodelets (src/ros/node_nodelet.cpp), the same classes as the
     standalone nodes; load them into a manager:
       rosrun nodelet nodelet load oneshot_calib/BoardDetector manager -->
<library path="lib/liboneshot_calib_nodelets">
  <class name="oneshot_calib/BoardDetector" type="oneshot_calib::BoardDetectorNodelet"
         base_class_type="nodelet::Nodelet">
    <description>Checkerboards in each image of `image`, on `boards` (board_detector_node).</description>
  </class>
  <class name="oneshot_calib/StereoCalibrator" type="oneshot_calib::StereoCalibratorNodelet"
         base_class_type="nodelet::Nodelet">
    <description>Stereo calibration from left/boards and right/boards (stereo_calibrator_node).</description>
  </class>
  <class name="oneshot_calib/StereoRectifier" type="oneshot_calib::StereoRectifierNodelet"
         base_class_type="nodelet::Nodelet">
    <description>Rectified cameras left/rect and right/rect from raw images (stereo_rectifier_node).</description>
  </class>
  <class name="oneshot_calib/StereoOdometry" type="oneshot_calib::StereoOdometryNodelet"
         base_class_type="nodelet::Nodelet">
    <description>Stereo visual odometry from left/rect and right/rect: odometry, path, tf (stereo_odometry_node).</description>
  </class>
</library>
