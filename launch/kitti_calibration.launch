<!-- One-shot stereo calibration from a KITTI calibration recording:
       roslaunch oneshot_calib kitti_calibration.launch output_dir:=/tmp/calib
       rosbag play kitti_2011_09_26_calib.bag      (kitti2bag's grey image topics)
     A board detector per camera (left_board_detector, right_board_detector) publishes
     left/boards and right/boards; the calibrator pairs them by stamp, solves after
     min_frames frames (or on rosservice call /stereo_calibrator/calibrate) and
     publishes the latched left/camera_info and right/camera_info, board_markers and
     the static tf between the camera frames; with output_dir set it writes
     calib_cam_to_cam.txt, left.yaml, right.yaml and report.yaml there.
     By default the three run as nodelets in one manager (boards passed without
     copies); use_nodelets:=false starts three nodes instead. -->
<launch>
  <!-- Grey image topics (kitti2bag's names). -->
  <arg name="left_image" default="/kitti/camera_gray_left/image_raw"/>
  <arg name="right_image" default="/kitti/camera_gray_right/image_raw"/>
  <!-- Checkerboard square [m] (KITTI's corner_dist): the calibrator's ~square_m;
       square_size is a shorthand for it. -->
  <arg name="square_size" default="0.0995"/>
  <arg name="square_m" default="$(arg square_size)"/>
  <!-- Board catalogue (the file of calibrate's boards option): the calibrator's ~boards, for
       boards of several square sizes; when set, square_m is not passed. -->
  <arg name="boards" default=""/>
  <!-- Solve once this many stereo frames came in; 0 only on ~calibrate. -->
  <arg name="min_frames" default="1"/>
  <!-- Frames kept; beyond, the oldest is dropped. -->
  <arg name="max_frames" default="100"/>
  <!-- Rectified image size [px]: the calibrator's ~size_rect_px (WIDTHxHEIGHT). -->
  <arg name="rect_width" default="1242"/>
  <arg name="rect_height" default="375"/>
  <arg name="size_rect_px" default="$(arg rect_width)x$(arg rect_height)"/>
  <!-- Folder for the output files; empty writes none. -->
  <arg name="output_dir" default=""/>
  <arg name="left_frame_id" default="camera_gray_left"/>
  <arg name="right_frame_id" default="camera_gray_right"/>
  <!-- Pair the cameras' boards by the closest stamps instead of equal ones. -->
  <arg name="approximate_sync" default="false"/>
  <!-- Boards messages per camera waiting for a partner. -->
  <arg name="queue_size" default="10"/>
  <!-- Send each new calibration to left/set_camera_info and right/set_camera_info. -->
  <arg name="commit_to_driver" default="false"/>
  <!-- Calibrate the left camera alone (the right detector's boards are not used). -->
  <arg name="mono" default="false"/>
  <!-- Calibration options (any field of core::CalibrationOptions or
       core::CalibrationOutputOptions, e.g. fixed, robust_loss, initial_focal_px), the
       YAML that calibrate reads with config; empty: none. square_m and size_rect_px
       come from the arguments above. -->
  <arg name="calibrator_config" default=""/>
  <!-- Detector parameters of both detectors. -->
  <arg name="detector_config" default="$(find oneshot_calib)/config/detector.yaml"/>
  <!-- Nodelets in one manager (true) or a node each (false). -->
  <arg name="use_nodelets" default="true"/>
  <!-- The nodelet manager; start_manager:=false if it runs already (demo.launch). -->
  <arg name="manager" default="oneshot_calib_manager"/>
  <arg name="start_manager" default="true"/>

  <arg if="$(arg use_nodelets)" name="loader_manager" value="$(arg manager)"/>
  <arg unless="$(arg use_nodelets)" name="loader_manager" value=""/>
  <group if="$(arg use_nodelets)">
    <node if="$(arg start_manager)" pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager"
          output="screen"/>
  </group>

  <include file="$(find oneshot_calib)/launch/board_detector.launch">
    <arg name="image" value="$(arg left_image)"/>
    <arg name="name" value="left_board_detector"/>
    <arg name="config" value="$(arg detector_config)"/>
    <arg name="boards" value="left/boards"/>
    <arg name="image_annotated" value="left/image_annotated"/>
    <arg name="manager" value="$(arg loader_manager)"/>
  </include>
  <include file="$(find oneshot_calib)/launch/board_detector.launch">
    <arg name="image" value="$(arg right_image)"/>
    <arg name="name" value="right_board_detector"/>
    <arg name="config" value="$(arg detector_config)"/>
    <arg name="boards" value="right/boards"/>
    <arg name="image_annotated" value="right/image_annotated"/>
    <arg name="manager" value="$(arg loader_manager)"/>
  </include>

  <node pkg="$(eval 'oneshot_calib' if loader_manager == '' else 'nodelet')"
        type="$(eval 'stereo_calibrator_node' if loader_manager == '' else 'nodelet')"
        args="$(eval '' if loader_manager == '' else 'load oneshot_calib/StereoCalibrator ' + loader_manager)"
        name="stereo_calibrator" output="screen">
    <rosparam if="$(eval calibrator_config != '')" command="load" file="$(arg calibrator_config)"/>
    <param if="$(eval boards == '')" name="square_m" type="double" value="$(arg square_m)"/>
    <param if="$(eval boards != '')" name="boards" type="str" value="$(arg boards)"/>
    <param name="size_rect_px" type="str" value="$(arg size_rect_px)"/>
    <param name="min_frames" value="$(arg min_frames)"/>
    <param name="max_frames" value="$(arg max_frames)"/>
    <param name="output_dir" value="$(arg output_dir)"/>
    <param name="left_frame_id" value="$(arg left_frame_id)"/>
    <param name="right_frame_id" value="$(arg right_frame_id)"/>
    <param name="approximate_sync" value="$(arg approximate_sync)"/>
    <param name="queue_size" value="$(arg queue_size)"/>
    <param name="commit_to_driver" value="$(arg commit_to_driver)"/>
    <param name="mono" value="$(arg mono)"/>
  </node>
</launch>
