<!-- The soak (scripts/soak.sh, docs/benchmarks.md "Soak"): the whole chain as a node each
     (use_nodelets false, so that each has its own memory, CPU time and page faults) on
     a bag played in a loop:
       roslaunch oneshot_calib soak.launch bag:=/tmp/soak/soak.bag
     Two board detectors and the calibrator (kitti_calibration.launch), the rectifier
     (rectify.launch) at the calibrator's rectified size; the calibrator keeps
     max_frames frames, so that its memory is bounded while frames keep coming. -->
<launch>
  <!-- Bag with kitti2bag's grey image topics (synth_scene's), played with rosbag play loop. -->
  <arg name="bag"/>
  <!-- Checkerboard square [m]: synth_scene's boards. -->
  <arg name="square_size" default="0.06"/>
  <!-- Frames the calibrator keeps (each ~calibrate solves with these). -->
  <arg name="max_frames" default="5"/>

  <!-- The player with malloc keeping its freed memory, as the nodes do (node_main.h):
       with glibc's defaults it maps and faults in every image it publishes. -->
  <node pkg="rosbag" type="play" name="bag_player" args="--loop --quiet $(arg bag)" required="true">
    <env name="MALLOC_MMAP_THRESHOLD_" value="33554432"/>
    <env name="MALLOC_TRIM_THRESHOLD_" value="268435456"/>
  </node>
  <include file="$(find oneshot_calib)/launch/kitti_calibration.launch">
    <arg name="square_size" value="$(arg square_size)"/>
    <arg name="max_frames" value="$(arg max_frames)"/>
    <arg name="use_nodelets" value="false"/>
  </include>
  <include file="$(find oneshot_calib)/launch/rectify.launch">
    <arg name="rect_width" value="1242"/>
    <arg name="rect_height" value="375"/>
    <arg name="use_nodelets" value="false"/>
  </include>
</launch>
