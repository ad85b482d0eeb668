<launch>
  <!-- The gvdx explorer alone, for a robot that already runs SLAM (gmapping, slam_toolbox,
       cartographer) and move_base. Example:
         roslaunch gvdx_ros explore.launch method:=gvd map_topic:=map base_frame:=base_footprint
       Every configuration key is a private parameter too (docs/ros.md), for example the
       no-progress timeout: <param name="loop/stall_timeout_s" value="60"/> in the node. -->
  <arg name="method" default="gvd"/>
  <arg name="map_topic" default="map" doc="nav_msgs/OccupancyGrid (its _updates topic is used too)"/>
  <arg name="map_frame" default="map"/>
  <arg name="base_frame" default="base_link"/>
  <arg name="move_base" default="move_base" doc="the move_base_msgs/MoveBaseAction server"/>
  <arg name="robots" default="1"
       doc="a team of k: robot_i/base_link and robot_i/move_base for i = 1..k, one shared map"/>
  <arg name="return_to_start" default="false"/>
  <arg name="autostart" default="true"/>
  <arg name="config" default="" doc="a gvdx config YAML (robot radius, explorer options, ...)"/>

  <node pkg="gvdx_ros" type="explorer" name="explorer" output="screen">
    <remap from="map" to="$(arg map_topic)"/>
    <remap from="map_updates" to="$(arg map_topic)_updates"/>
    <param name="method" value="$(arg method)"/>
    <param name="map_frame" value="$(arg map_frame)"/>
    <param name="base_frame" value="$(arg base_frame)"/>
    <param name="move_base_action" value="$(arg move_base)"/>
    <param name="robots" value="$(arg robots)"/>
    <param name="return_to_start" value="$(arg return_to_start)"/>
    <param name="autostart" value="$(arg autostart)"/>
    <param name="config" value="$(arg config)"/>
  </node>
</launch>
