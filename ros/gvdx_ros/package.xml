<?xml version="1.0"?>
<package format="2">
  <name>gvdx_ros</name>
  <version>0.1.0</version>
  <description>
    ROS 1 front end of gvdx (GVD-Exploration): an explorer node that drives any move_base robot
    to explore a 2D occupancy grid, and a simulator node that stands in for robot, laser, SLAM and
    move_base on machines without Gazebo.
  </description>
  <maintainer email="gvdx@example.org">gvdx developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>

  <depend>roscpp</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>map_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>actionlib</depend>
  <depend>actionlib_msgs</depend>
  <depend>move_base_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_geometry_msgs</depend>
  <!-- the ROS-free core links yaml-cpp, libpng, nlohmann-json (system packages) -->
  <build_depend>yaml-cpp</build_depend>

  <test_depend>rostest</test_depend>
  <test_depend>rospy</test_depend>
  <test_depend>rostopic</test_depend>
</package>
