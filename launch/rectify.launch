<!-- Rectifies a stereo pair with stereo_rectifier_node.
     roslaunch oneshot_calib rectify.launch                       (calibration from the calibrator's
                                                                   latched left/camera_info, right/camera_info)
     roslaunch oneshot_calib rectify.launch calibration_file:=calib_cam_to_cam.txt
     Publishes in the launch namespace: left/image_rect, right/image_rect, left/camera_info_rect,
     right/camera_info_rect and, with row_lines_px > 0, left/image_rect_lines, right/image_rect_lines. -->
<launch>
  <!-- Raw image topics (kitti2bag's grey cameras). -->
  <arg name="left_image" default="/kitti/camera_gray_left/image_raw"/>
  <arg name="right_image" default="/kitti/camera_gray_right/image_raw"/>
  <!-- Calibration topics, used when calibration_file is empty (stereo_calibrator_node's outputs). -->
  <arg name="left_camera_info" default="left/camera_info"/>
  <arg name="right_camera_info" default="right/camera_info"/>
  <!-- calib_cam_to_cam.txt or "left.yaml,right.yaml"; empty: take the camera_info topics. -->
  <arg name="calibration_file" default=""/>
  <!-- If set, the input images were rectified with this calibration (e.g. KITTI odometry
       images) and are re-rectified to the new one through one composed map. -->
  <arg name="input_calibration" default=""/>
  <!-- nearest | linear | cubic | lanczos -->
  <arg name="interpolation" default="linear"/>
  <!-- > 0: also publish image_rect_lines, bgr8 with a horizontal line every row_lines_px rows. -->
  <arg name="row_lines_px" default="0"/>
  <!-- image_transport transport of the raw images (raw, compressed, ...). -->
  <arg name="image_transport" default="raw"/>
  <!-- Node name. -->
  <arg name="name" default="stereo_rectifier"/>

  <node pkg="oneshot_calib" type="stereo_rectifier_node" name="$(arg name)" output="screen" required="true">
    <param name="calibration_file" value="$(arg calibration_file)"/>
    <param name="input_calibration" value="$(arg input_calibration)"/>
    <param name="interpolation" value="$(arg interpolation)"/>
    <param name="row_lines_px" value="$(arg row_lines_px)"/>
    <param name="image_transport" value="$(arg image_transport)"/>
    <remap from="left/image_raw" to="$(arg left_image)"/>
    <remap from="right/image_raw" to="$(arg right_image)"/>
    <remap from="left/camera_info" to="$(arg left_camera_info)"/>
    <remap from="right/camera_info" to="$(arg right_camera_info)"/>
  </node>
</launch>
