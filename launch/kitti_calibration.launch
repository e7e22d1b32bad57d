<!-- One-shot stereo calibration from a KITTI calibration recording:
       roslaunch oneshot_calib kitti_calibration.launch output_dir:=/tmp/calib
       rosbag play kitti_2011_09_26_calib.bag      (kitti2bag's grey image topics)
     A board detector per camera publishes left/boards and right/boards; the calibrator
     pairs them by stamp, solves after min_frames frames (or on
     rosservice call /stereo_calibrator/calibrate) and publishes the latched
     left/camera_info and right/camera_info, board_markers and the static tf between
     the camera frames; with output_dir set it writes calib_cam_to_cam.txt, left.yaml,
     right.yaml and report.yaml there. -->
<launch>
  <!-- Grey image topics (kitti2bag's names). -->
  <arg name="left_image" default="/kitti/camera_gray_left/image_raw"/>
  <arg name="right_image" default="/kitti/camera_gray_right/image_raw"/>
  <!-- Checkerboard square [m] (KITTI's corner_dist). -->
  <arg name="square_size" default="0.0995"/>
  <!-- Solve once this many stereo frames are in; 0 only on ~calibrate. -->
  <arg name="min_frames" default="1"/>
  <!-- Rectified image size [px]. -->
  <arg name="rect_width" default="1242"/>
  <arg name="rect_height" default="375"/>
  <!-- Folder for the output files; empty writes none. -->
  <arg name="output_dir" default=""/>
  <arg name="left_frame_id" default="camera_gray_left"/>
  <arg name="right_frame_id" default="camera_gray_right"/>
  <!-- Detector parameters of both detectors. -->
  <arg name="detector_config" default="$(find oneshot_calib)/config/detector.yaml"/>

  <group ns="left">
    <include file="$(find oneshot_calib)/launch/board_detector.launch">
      <arg name="image" value="$(arg left_image)"/>
      <arg name="name" value="board_detector"/>
      <arg name="config" value="$(arg detector_config)"/>
    </include>
  </group>
  <group ns="right">
    <include file="$(find oneshot_calib)/launch/board_detector.launch">
      <arg name="image" value="$(arg right_image)"/>
      <arg name="name" value="board_detector"/>
      <arg name="config" value="$(arg detector_config)"/>
    </include>
  </group>

  <node pkg="oneshot_calib" type="stereo_calibrator_node" name="stereo_calibrator" output="screen">
    <param name="square_size" type="double" value="$(arg square_size)"/>
    <param name="min_frames" value="$(arg min_frames)"/>
    <param name="rect_width" value="$(arg rect_width)"/>
    <param name="rect_height" value="$(arg rect_height)"/>
    <param name="output_dir" value="$(arg output_dir)"/>
    <param name="left_frame_id" value="$(arg left_frame_id)"/>
    <param name="right_frame_id" value="$(arg right_frame_id)"/>
  </node>
</launch>
