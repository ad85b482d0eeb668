<launch>
  <!-- The gvdx simulator as the ROS world (robot, laser, mapper standing in for SLAM, move_base)
       and the gvdx explorer driving it, under simulated time running real_time_factor times
       faster than the wall clock. Example:
         roslaunch gvdx_ros explore_sim.launch env:=env-2 method:=nearest rviz:=true
       A team of k robots (each under /robot_<i>/, one central explorer, docs/ros.md):
         roslaunch gvdx_ros explore_sim.launch env:=env-2 robots:=2 -->
  <arg name="env" default="env-1" doc="built-in environment (gvdx envs); ignored when map is set"/>
  <arg name="map" default="" doc="a map_server YAML as ground truth instead of env"/>
  <arg name="method" default="gvd" doc="gvd | nearest | greedy | rrt | mexplore (those built)"/>
  <arg name="real_time_factor" default="10" doc="simulated seconds per wall second; 0: flat out"/>
  <arg name="seed" default="1"/>
  <arg name="robots" default="1" doc="team size, 1 to 8: robot_1 ... robot_k share the map"/>
  <arg name="team_starts" default="" doc="where robots 2..k start: close or far (empty: the
       configuration's sim.team_starts, close by default)"/>
  <arg name="return_to_start" default="false"/>
  <arg name="config" default="" doc="a gvdx config YAML applied to both nodes"/>
  <arg name="rviz" default="false"/>
  <arg name="wait_for_map_subscribers" default="1"
       doc="simulated time stands still until the map has this many subscribers"/>

  <param name="/use_sim_time" value="true"/>

  <node pkg="gvdx_ros" type="sim" name="sim" output="screen" required="true">
    <param name="env" value="$(arg env)" unless="$(eval arg('map') != '')"/>
    <param name="map" value="$(arg map)" if="$(eval arg('map') != '')"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="robots" value="$(arg robots)"/>
    <param name="sim/team_starts" value="$(arg team_starts)"
           if="$(eval arg('team_starts') != '')"/>
    <param name="config" value="$(arg config)"/>
    <param name="wait_for_map_subscribers" value="$(arg wait_for_map_subscribers)"/>
  </node>

  <node pkg="gvdx_ros" type="explorer" name="explorer" output="screen" required="true">
    <param name="method" value="$(arg method)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="robots" value="$(arg robots)"/>
    <param name="return_to_start" value="$(arg return_to_start)"/>
    <param name="config" value="$(arg config)"/>
  </node>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz"
        args="-d $(find gvdx_ros)/rviz/explore.rviz"/>
</launch>
