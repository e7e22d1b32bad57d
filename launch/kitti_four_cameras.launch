<!-- One-shot calibration of KITTI's four cameras (00, 01 grey, 02, 03 colour) in one solve
     from a KITTI calibration recording:
       roslaunch oneshot_calib kitti_four_cameras.launch output_dir:=/tmp/calib
       rosbag play kitti_2011_09_26_calib.bag      (kitti2bag's image topics)
     A board detector per camera (cam_00_board_detector ... cam_03_board_detector; the colour
     images are detected on their grey conversion) publishes cam_00/boards ... cam_03/boards;
     the calibrator (stereo_calibrator_node with ~num_cameras 4) groups them by stamp,
     solves after min_frames frames (or on rosservice call /stereo_calibrator/calibrate) and
     publishes the latched cam_00/camera_info ... cam_03/camera_info (every camera
     rectified to camera 00's plane, as KITTI's P_rect_0k), board_markers and the static tf
     from camera 00's frame to each camera's; with output_dir set it writes
     calib_cam_to_cam.txt (00-03), camera_00.yaml ... camera_03.yaml and report_01.yaml ...
     report_03.yaml there, as calibrate with camera 00=... 03=... does.
     The detectors and the calibrator run as nodelets in one manager.
     bag:=FILE plays a bag in a loop (synth_scene's with cameras 4 and bag holds all four
     cameras on these topics); rviz:=true shows rviz/kitti_four_cameras.rviz (board poses,
     each camera's frustum and lines of sight, the four annotated images). -->
<launch>
  <!-- Image topics (kitti2bag's names). -->
  <arg name="image_00" default="/kitti/camera_gray_left/image_raw"/>
  <arg name="image_01" default="/kitti/camera_gray_right/image_raw"/>
  <arg name="image_02" default="/kitti/camera_color_left/image_raw"/>
  <arg name="image_03" default="/kitti/camera_color_right/image_raw"/>
  <!-- Checkerboard square [m] (KITTI's corner_dist): the calibrator's ~square_m. -->
  <arg name="square_m" default="0.0995"/>
  <!-- Solve once this many frames came in; 0 only on ~calibrate. -->
  <arg name="min_frames" default="1"/>
  <!-- Rectified image size [px]: the calibrator's ~size_rect_px (WIDTHxHEIGHT). -->
  <arg name="size_rect_px" default="1242x375"/>
  <!-- Folder for the output files; empty writes none. -->
  <arg name="output_dir" default=""/>
  <arg name="frame_id_00" default="camera_gray_left"/>
  <arg name="frame_id_01" default="camera_gray_right"/>
  <arg name="frame_id_02" default="camera_color_left"/>
  <arg name="frame_id_03" default="camera_color_right"/>
  <!-- Send each new calibration to cam_NN/set_camera_info. -->
  <arg name="commit_to_driver" default="false"/>
  <!-- Detector parameters of the four detectors. -->
  <arg name="detector_config" default="$(find oneshot_calib)/config/detector.yaml"/>
  <arg name="manager" default="oneshot_calib_four_cameras_manager"/>
  <!-- A bag to play in a loop; empty plays none. -->
  <arg name="bag" default=""/>
  <!-- Start rviz with rviz/kitti_four_cameras.rviz. -->
  <arg name="rviz" default="false"/>

  <node unless="$(eval bag == '')" pkg="rosbag" type="play" name="bag_player" args="--loop $(arg bag)"/>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find oneshot_calib)/rviz/kitti_four_cameras.rviz"/>

  <node pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen"/>
  <include file="$(find oneshot_calib)/launch/board_detector.launch">
    <arg name="image" value="$(arg image_00)"/>
    <arg name="name" value="cam_00_board_detector"/>
    <arg name="config" value="$(arg detector_config)"/>
    <arg name="boards" value="cam_00/boards"/>
    <arg name="image_annotated" value="cam_00/image_annotated"/>
    <arg name="manager" value="$(arg manager)"/>
  </include>
  <include file="$(find oneshot_calib)/launch/board_detector.launch">
    <arg name="image" value="$(arg image_01)"/>
    <arg name="name" value="cam_01_board_detector"/>
    <arg name="config" value="$(arg detector_config)"/>
    <arg name="boards" value="cam_01/boards"/>
    <arg name="image_annotated" value="cam_01/image_annotated"/>
    <arg name="manager" value="$(arg manager)"/>
  </include>
  <include file="$(find oneshot_calib)/launch/board_detector.launch">
    <arg name="image" value="$(arg image_02)"/>
    <arg name="name" value="cam_02_board_detector"/>
    <arg name="config" value="$(arg detector_config)"/>
    <arg name="boards" value="cam_02/boards"/>
    <arg name="image_annotated" value="cam_02/image_annotated"/>
    <arg name="manager" value="$(arg manager)"/>
  </include>
  <include file="$(find oneshot_calib)/launch/board_detector.launch">
    <arg name="image" value="$(arg image_03)"/>
    <arg name="name" value="cam_03_board_detector"/>
    <arg name="config" value="$(arg detector_config)"/>
    <arg name="boards" value="cam_03/boards"/>
    <arg name="image_annotated" value="cam_03/image_annotated"/>
    <arg name="manager" value="$(arg manager)"/>
  </include>

  <node pkg="nodelet" type="nodelet" args="load oneshot_calib/StereoCalibrator $(arg manager)"
        name="stereo_calibrator" output="screen">
    <param name="num_cameras" value="4"/>
    <param name="square_m" type="double" value="$(arg square_m)"/>
    <param name="size_rect_px" type="str" value="$(arg size_rect_px)"/>
    <param name="min_frames" value="$(arg min_frames)"/>
    <param name="output_dir" value="$(arg output_dir)"/>
    <param name="left_frame_id" value="$(arg frame_id_00)"/>
    <param name="right_frame_id" value="$(arg frame_id_01)"/>
    <param name="color_left_frame_id" value="$(arg frame_id_02)"/>
    <param name="color_right_frame_id" value="$(arg frame_id_03)"/>
    <param name="commit_to_driver" value="$(arg commit_to_driver)"/>
  </node>
</launch>
