<!-- Detects every checkerboard in each image of a topic.
     roslaunch oneshot_calib board_detector.launch image:=/my_camera/image_raw
     Publishes in the launch namespace: boards (oneshot_calib/BoardDetections) and
     image_annotated (bgr8, only while someone subscribes), or the topics given.
     With manager set, the detector is the nodelet oneshot_calib/BoardDetector loaded
     into that (running) nodelet manager instead of a node of its own. -->
<launch>
  <!-- Image topic to detect boards in. -->
  <arg name="image" default="/kitti/camera_gray_left/image_raw"/>
  <!-- Node (or nodelet) name. -->
  <arg name="name" default="board_detector"/>
  <!-- image_transport transport for the subscription (raw, compressed, ...). -->
  <arg name="image_transport" default="raw"/>
  <!-- Detector parameters; see the comments in the file. -->
  <arg name="config" default="$(find oneshot_calib)/config/detector.yaml"/>
  <!-- Output topics. -->
  <arg name="boards" default="boards"/>
  <arg name="image_annotated" default="image_annotated"/>
  <!-- Empty: a standalone node; else the nodelet manager to load the detector into. -->
  <arg name="manager" default=""/>

  <node pkg="$(eval 'oneshot_calib' if manager == '' else 'nodelet')"
        type="$(eval 'board_detector_node' if manager == '' else 'nodelet')"
        args="$(eval '' if manager == '' else 'load oneshot_calib/BoardDetector ' + manager)"
        name="$(arg name)" output="screen">
    <rosparam command="load" file="$(arg config)"/>
    <param name="image_transport" value="$(arg image_transport)"/>
    <remap from="image" to="$(arg image)"/>
    <remap from="boards" to="$(arg boards)"/>
    <remap from="image_annotated" to="$(arg image_annotated)"/>
  </node>
</launch>
