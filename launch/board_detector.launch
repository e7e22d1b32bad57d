<!-- Detects every checkerboard in each image of a topic.
     roslaunch oneshot_calib board_detector.launch image:=/my_camera/image_raw
     Publishes <name>'s topics in the launch namespace: boards (oneshot_calib/BoardDetections)
     and image_annotated (bgr8, only while someone subscribes). -->
<launch>
  <!-- Image topic to detect boards in. -->
  <arg name="image" default="/kitti/camera_gray_left/image_raw"/>
  <!-- Node name. -->
  <arg name="name" default="board_detector"/>
  <!-- image_transport transport for the subscription (raw, compressed, ...). -->
  <arg name="image_transport" default="raw"/>
  <!-- Detector parameters; see the comments in the file. -->
  <arg name="config" default="$(find oneshot_calib)/config/detector.yaml"/>

  <node pkg="oneshot_calib" type="board_detector_node" name="$(arg name)" output="screen">
    <rosparam command="load" file="$(arg config)"/>
    <param name="image_transport" value="$(arg image_transport)"/>
    <remap from="image" to="$(arg image)"/>
  </node>
</launch>
