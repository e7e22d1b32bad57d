<!-- Rectifies a stereo pair with the stereo rectifier (nodelet oneshot_calib/StereoRectifier
     in a manager by default; use_nodelets:=false starts stereo_rectifier_node).
     roslaunch oneshot_calib rectify.launch                       (calibration from the calibrator's
                                                                   latched left/camera_info, right/camera_info)
     roslaunch oneshot_calib rectify.launch calibration_file:=calib_cam_to_cam.txt
     Publishes in the launch namespace two rectified cameras: left/rect/image with
     left/rect/camera_info, right/rect/image with right/rect/camera_info and, with
     row_lines_px > 0, left/rect/image_lines, right/rect/image_lines. -->
<launch>
  <!-- Raw image topics (kitti2bag's grey cameras). -->
  <arg name="left_image" default="/kitti/camera_gray_left/image_raw"/>
  <arg name="right_image" default="/kitti/camera_gray_right/image_raw"/>
  <!-- Calibration topics, used when calibration_file is empty (stereo_calibrator_node's outputs). -->
  <arg name="left_camera_info" default="left/camera_info"/>
  <arg name="right_camera_info" default="right/camera_info"/>
  <!-- calib_cam_to_cam.txt or "left.yaml,right.yaml"; empty: take the camera_info topics. -->
  <arg name="calibration_file" default=""/>
  <!-- Rectified image size [px]; 0: the calibration's (a file's S_rect, a camera_info's
       raw size). Give the calibrator's rect_width and rect_height (KITTI: 1242, 375). -->
  <arg name="rect_width" default="0"/>
  <arg name="rect_height" default="0"/>
  <!-- If set, the input images were rectified with this calibration (e.g. KITTI odometry
       images) and are re-rectified to the new one through one composed map. -->
  <arg name="input_calibration" default=""/>
  <!-- nearest | linear | cubic | lanczos (also dynamic_reconfigure). -->
  <arg name="interpolation" default="linear"/>
  <!-- > 0: also publish rect/image_lines, bgr8 with a horizontal line every row_lines_px rows. -->
  <arg name="row_lines_px" default="0"/>
  <!-- image_transport transport of the raw images (raw, compressed, ...). -->
  <arg name="image_transport" default="raw"/>
  <!-- Pair the raw images by the closest stamps instead of equal ones. -->
  <arg name="approximate_sync" default="false"/>
  <!-- Images per camera waiting for a partner. -->
  <arg name="queue_size" default="10"/>
  <!-- Node (or nodelet) name. -->
  <arg name="name" default="stereo_rectifier"/>
  <!-- A nodelet in a manager (true) or a node (false). -->
  <arg name="use_nodelets" default="true"/>
  <!-- The nodelet manager; start_manager:=false if it runs already (demo.launch). -->
  <arg name="manager" default="oneshot_calib_rectify_manager"/>
  <arg name="start_manager" default="true"/>

  <arg if="$(arg use_nodelets)" name="loader_manager" value="$(arg manager)"/>
  <arg unless="$(arg use_nodelets)" name="loader_manager" value=""/>
  <group if="$(arg use_nodelets)">
    <node if="$(arg start_manager)" pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager"
          output="screen"/>
  </group>

  <node pkg="$(eval 'oneshot_calib' if loader_manager == '' else 'nodelet')"
        type="$(eval 'stereo_rectifier_node' if loader_manager == '' else 'nodelet')"
        args="$(eval '' if loader_manager == '' else 'load oneshot_calib/StereoRectifier ' + loader_manager)"
        name="$(arg name)" output="screen" required="true">
    <param name="calibration_file" value="$(arg calibration_file)"/>
    <param name="size_rect_px" type="str" value="$(arg rect_width)x$(arg rect_height)"/>
    <param name="input_calibration" value="$(arg input_calibration)"/>
    <param name="interpolation" value="$(arg interpolation)"/>
    <param name="row_lines_px" value="$(arg row_lines_px)"/>
    <param name="image_transport" value="$(arg image_transport)"/>
    <param name="approximate_sync" value="$(arg approximate_sync)"/>
    <param name="queue_size" value="$(arg queue_size)"/>
    <remap from="left/image_raw" to="$(arg left_image)"/>
    <remap from="right/image_raw" to="$(arg right_image)"/>
    <remap from="left/camera_info" to="$(arg left_camera_info)"/>
    <remap from="right/camera_info" to="$(arg right_camera_info)"/>
  </node>
</launch>
