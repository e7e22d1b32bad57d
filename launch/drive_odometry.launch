<!-- Stereo visual odometry on a drive bag: play it, rectify the raw pairs (rectify.launch),
     run the odometry on the rectified cameras (stereo_odometry_node) and show the path, the
     camera's tf and the rectified left image in rviz (rviz/drive_odometry.rviz).
     First a bag: synth_drive with the options out /tmp/drive, length-m 300, bag (README), then
       roslaunch oneshot_calib drive_odometry.launch bag:=/tmp/drive/drive.bag
     The calibration comes from the bag's camera_info (synth_drive and kitti2bag write it:
     raw K, D, R = R_rect, P = P_rect) or, with calibration_file, from a file (e.g. a
     calibration of your own, to see how the odometry fares under it). Rectifier and
     odometry run as nodelets in one manager (the rectified images reach the odometry
     without copies); use_nodelets:=false starts a node each. With bag empty nothing is
     played: publish the raw topics yourself (test/ros/drive_odometry.test does). -->
<launch>
  <!-- Bag with raw stereo pairs (and their camera_info unless calibration_file is set). -->
  <arg name="bag" default=""/>
  <!-- rosbag play's rate: below 1 if the machine cannot keep up with 10 Hz (frames are
       dropped otherwise; the odometry then bridges the gap). -->
  <arg name="rate" default="1.0"/>
  <!-- Raw image and calibration topics (kitti2bag's grey cameras, synth_drive's). -->
  <arg name="left_image" default="/kitti/camera_gray_left/image_raw"/>
  <arg name="right_image" default="/kitti/camera_gray_right/image_raw"/>
  <arg name="left_camera_info" default="/kitti/camera_gray_left/camera_info"/>
  <arg name="right_camera_info" default="/kitti/camera_gray_right/camera_info"/>
  <!-- calib_cam_to_cam.txt or "left.yaml,right.yaml"; empty: the camera_info topics. -->
  <arg name="calibration_file" default=""/>
  <!-- Rectified image size [px]: the size P_rect was made for (KITTI's, synth_drive's
       1242x375); 0x0: the calibration's (a file's S_rect, a camera_info's raw size). -->
  <arg name="rect_width" default="1242"/>
  <arg name="rect_height" default="375"/>
  <!-- Frame of the odometry's poses (the left camera's frame at the first pair). -->
  <arg name="odom_frame" default="odom"/>
  <!-- Start rviz with rviz/drive_odometry.rviz. -->
  <arg name="rviz" default="true"/>
  <!-- Nodelets in one manager (true) or a node each (false). -->
  <arg name="use_nodelets" default="true"/>
  <arg name="manager" default="oneshot_calib_odometry_manager"/>

  <arg if="$(arg use_nodelets)" name="loader_manager" value="$(arg manager)"/>
  <arg unless="$(arg use_nodelets)" name="loader_manager" value=""/>
  <node if="$(arg use_nodelets)" pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen"/>

  <node if="$(eval bag != '')" pkg="rosbag" type="play" name="bag_player" args="--rate $(arg rate) $(arg bag)"/>

  <include file="$(find oneshot_calib)/launch/rectify.launch">
    <arg name="left_image" value="$(arg left_image)"/>
    <arg name="right_image" value="$(arg right_image)"/>
    <arg name="left_camera_info" value="$(arg left_camera_info)"/>
    <arg name="right_camera_info" value="$(arg right_camera_info)"/>
    <arg name="calibration_file" value="$(arg calibration_file)"/>
    <arg name="rect_width" value="$(arg rect_width)"/>
    <arg name="rect_height" value="$(arg rect_height)"/>
    <arg name="use_nodelets" value="$(arg use_nodelets)"/>
    <arg name="manager" value="$(arg manager)"/>
    <arg name="start_manager" value="false"/>
  </include>

  <!-- Subscribes to the rectifier's left/rect and right/rect in this namespace; publishes
       odometry, path and tf odom_frame -> the left image's frame. -->
  <node pkg="$(eval 'oneshot_calib' if loader_manager == '' else 'nodelet')"
        type="$(eval 'stereo_odometry_node' if loader_manager == '' else 'nodelet')"
        args="$(eval '' if loader_manager == '' else 'load oneshot_calib/StereoOdometry ' + loader_manager)"
        name="stereo_odometry" output="screen" required="true">
    <param name="odom_frame" value="$(arg odom_frame)"/>
  </node>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find oneshot_calib)/rviz/drive_odometry.rviz"/>
</launch>
