<!-- The whole workflow on a bag: play it, detect the boards in both cameras, calibrate,
     rectify with the new calibration, show it all in rviz (rviz/oneshot_calib.rviz).
     First a bag: synth_scene with the options out /tmp/demo, seed 1, bag (README), then
     roslaunch oneshot_calib demo.launch                      (plays /tmp/demo/scene.bag in a loop)
     roslaunch oneshot_calib demo.launch bag:=kitti_2011_09_26_drive_0119_sync.bag square_size:=0.0995
     With calibration_file set, the calibrator is left out: the detectors only annotate
     the images and the rectifier uses the file (e.g. synth_scene's true_calib_cam_to_cam.txt).
     Detectors, calibrator and rectifier run as nodelets in one manager (the raw images
     reach the detector and the rectifier without copies); use_nodelets:=false starts
     a node each. -->
<launch>
  <!-- Bag with both cameras; played in a loop. -->
  <arg name="bag" default="/tmp/demo/scene.bag"/>
  <!-- Raw image topics in the bag (kitti2bag's grey cameras). -->
  <arg name="left_image" default="/kitti/camera_gray_left/image_raw"/>
  <arg name="right_image" default="/kitti/camera_gray_right/image_raw"/>
  <!-- Empty: calibrate (kitti_calibration.launch); else rectify with this calibration. -->
  <arg name="calibration_file" default=""/>
  <!-- Checkerboard square [m]: synth_scene's boards; KITTI's are 0.0995. -->
  <arg name="square_size" default="0.06"/>
  <!-- Folder for the calibrator's files (calib_cam_to_cam.txt, left.yaml, right.yaml,
       report.yaml); empty writes none. -->
  <arg name="output_dir" default=""/>
  <!-- Rectified image size [px], the calibrator's and the rectifier's. -->
  <arg name="rect_width" default="1242"/>
  <arg name="rect_height" default="375"/>
  <!-- Start rviz with rviz/oneshot_calib.rviz. -->
  <arg name="rviz" default="true"/>
  <!-- Nodelets in one manager (true) or a node each (false). -->
  <arg name="use_nodelets" default="true"/>
  <arg name="manager" default="oneshot_calib_manager"/>

  <arg if="$(arg use_nodelets)" name="loader_manager" value="$(arg manager)"/>
  <arg unless="$(arg use_nodelets)" name="loader_manager" value=""/>
  <node if="$(arg use_nodelets)" pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen"/>

  <node pkg="rosbag" type="play" name="bag_player" args="--loop $(arg bag)"/>

  <group if="$(eval calibration_file == '')">
    <include file="$(find oneshot_calib)/launch/kitti_calibration.launch">
      <arg name="left_image" value="$(arg left_image)"/>
      <arg name="right_image" value="$(arg right_image)"/>
      <arg name="square_size" value="$(arg square_size)"/>
      <arg name="output_dir" value="$(arg output_dir)"/>
      <arg name="rect_width" value="$(arg rect_width)"/>
      <arg name="rect_height" value="$(arg rect_height)"/>
      <arg name="use_nodelets" value="$(arg use_nodelets)"/>
      <arg name="manager" value="$(arg manager)"/>
      <arg name="start_manager" value="false"/>
    </include>
  </group>
  <group unless="$(eval calibration_file == '')">
    <include file="$(find oneshot_calib)/launch/board_detector.launch">
      <arg name="image" value="$(arg left_image)"/>
      <arg name="name" value="left_board_detector"/>
      <arg name="boards" value="left/boards"/>
      <arg name="image_annotated" value="left/image_annotated"/>
      <arg name="manager" value="$(arg loader_manager)"/>
    </include>
    <include file="$(find oneshot_calib)/launch/board_detector.launch">
      <arg name="image" value="$(arg right_image)"/>
      <arg name="name" value="right_board_detector"/>
      <arg name="boards" value="right/boards"/>
      <arg name="image_annotated" value="right/image_annotated"/>
      <arg name="manager" value="$(arg loader_manager)"/>
    </include>
  </group>

  <include file="$(find oneshot_calib)/launch/rectify.launch">
    <arg name="left_image" value="$(arg left_image)"/>
    <arg name="right_image" value="$(arg right_image)"/>
    <arg name="calibration_file" value="$(arg calibration_file)"/>
    <arg name="row_lines_px" value="16"/>
    <arg name="rect_width" value="$(eval rect_width if calibration_file == '' else 0)"/>
    <arg name="rect_height" value="$(eval rect_height if calibration_file == '' else 0)"/>
    <arg name="use_nodelets" value="$(arg use_nodelets)"/>
    <arg name="manager" value="$(arg manager)"/>
    <arg name="start_manager" value="false"/>
  </include>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find oneshot_calib)/rviz/oneshot_calib.rviz"/>
</launch>
