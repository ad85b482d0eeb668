#!/usr/bin/python3
# rostest: the sim and explorer nodes publish their documented topics with the documented types,
# offer their services, and the sim's move_base action reaches a goal. Run by test/topics.test.
# (/usr/bin/python3 on purpose: ROS's python modules live in the system python only.)
import math
import time
import unittest

import actionlib
import rospy
import rostest
import rosgraph
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal

PKG = "gvdx_ros"

TOPICS = {
    "/clock": "rosgraph_msgs/Clock",
    "/tf": "tf2_msgs/TFMessage",
    "/tf_static": "tf2_msgs/TFMessage",
    "/scan": "sensor_msgs/LaserScan",
    "/odom": "nav_msgs/Odometry",
    "/map": "nav_msgs/OccupancyGrid",
    "/map_updates": "map_msgs/OccupancyGridUpdate",
    "/sim/status": "gvdx_ros/SimStatus",
    "/explorer/status": "gvdx_ros/ExplorerStatus",
    "/explorer/markers": "visualization_msgs/MarkerArray",
    "/move_base/goal": "move_base_msgs/MoveBaseActionGoal",
    "/move_base/result": "move_base_msgs/MoveBaseActionResult",
    "/move_base/feedback": "move_base_msgs/MoveBaseActionFeedback",
    "/sim/plan": "nav_msgs/Path",
}
SERVICES = ["/explorer/start", "/explorer/stop", "/explorer/resume"]


def published_types():
    master = rosgraph.Master("/topics_test")
    return dict(master.getTopicTypes())


class Topics(unittest.TestCase):
    client = None

    @classmethod
    def move_base(cls):
        # One client for all tests: a fresh SimpleActionClient can send its goal before its
        # result subscription is connected and then never hear the result.
        if cls.client is None:
            cls.client = actionlib.SimpleActionClient("move_base", MoveBaseAction)
            assert cls.client.wait_for_server(rospy.Duration(20.0))
            time.sleep(1.0)
        return cls.client
    def test_01_topics_have_documented_types(self):
        deadline = rospy.get_time() + 20.0
        types = {}
        while not rospy.is_shutdown():
            types = published_types()
            if all(t in types for t in TOPICS) or rospy.get_time() > deadline:
                break
            rospy.sleep(0.5)
        for topic, expected in TOPICS.items():
            self.assertIn(topic, types, "topic %s is not advertised" % topic)
            self.assertEqual(types[topic], expected, "type of %s" % topic)

    def test_02_messages_flow(self):
        import rostopic
        for topic in ["/clock", "/scan", "/odom", "/map", "/sim/status", "/explorer/status",
                      "/explorer/markers"]:
            cls, _, _ = rostopic.get_topic_class(topic)
            msg = rospy.wait_for_message(topic, cls, timeout=20.0)
            self.assertIsNotNone(msg, topic)
        scan = rospy.wait_for_message("/scan", rostopic.get_topic_class("/scan")[0], 10.0)
        self.assertEqual(scan.header.frame_id, "laser")
        self.assertEqual(len(scan.ranges),
                         int(round((scan.angle_max - scan.angle_min) / scan.angle_increment)) + 1)
        self.assertGreater(len(scan.ranges), 100)
        grid = rospy.wait_for_message("/map", rostopic.get_topic_class("/map")[0], 10.0)
        self.assertEqual(len(grid.data), grid.info.width * grid.info.height)
        self.assertEqual(grid.header.frame_id, "map")

    def test_03_sim_time_runs_faster_than_real_time(self):
        from rosgraph_msgs.msg import Clock
        rospy.wait_for_message("/clock", Clock, timeout=10.0)
        wall0, sim0 = time.time(), rospy.get_time()
        time.sleep(2.0)
        factor = (rospy.get_time() - sim0) / (time.time() - wall0)
        self.assertGreater(factor, 3.0, "simulated time ran only %.2fx real time" % factor)

    def test_04_explorer_leaves_waiting_states(self):
        from gvdx_ros.msg import ExplorerStatus
        deadline = rospy.get_time() + 30.0
        status = None
        while rospy.get_time() < deadline and not rospy.is_shutdown():
            status = rospy.wait_for_message("/explorer/status", ExplorerStatus, timeout=10.0)
            if not status.state.startswith("waiting"):
                break
        self.assertIsNotNone(status)
        self.assertFalse(status.state.startswith("waiting"), status.message)
        self.assertEqual(status.method, "nearest")
        self.assertGreater(status.known_fraction, 0.0)

    def test_05_services(self):
        from std_srvs.srv import Trigger
        for name in SERVICES:
            rospy.wait_for_service(name, timeout=10.0)
        # resume, then stop again: the explorer must leave move_base to the next tests.
        self.assertTrue(rospy.ServiceProxy("/explorer/resume", Trigger)().success)
        rospy.sleep(1.0)
        self.assertTrue(rospy.ServiceProxy("/explorer/stop", Trigger)().success)
        from gvdx_ros.msg import ExplorerStatus
        status = rospy.wait_for_message("/explorer/status", ExplorerStatus, timeout=10.0)
        self.assertEqual(status.state, ExplorerStatus.STOPPED)
        self.assertFalse(status.has_goal)

    def test_06_move_base_reaches_goal(self):
        from nav_msgs.msg import Odometry
        client = self.move_base()
        goal = MoveBaseGoal()
        goal.target_pose.header.frame_id = "map"
        goal.target_pose.header.stamp = rospy.Time.now()
        goal.target_pose.pose.position.x = 3.5
        goal.target_pose.pose.position.y = 3.0
        goal.target_pose.pose.orientation.w = 1.0
        client.send_goal(goal)
        self.assertTrue(client.wait_for_result(rospy.Duration(120.0)), "no result in 120 s sim")
        self.assertEqual(client.get_state(), actionlib.GoalStatus.SUCCEEDED,
                         client.get_goal_status_text())
        odom = rospy.wait_for_message("/odom", Odometry, timeout=10.0)
        p = odom.pose.pose.position
        self.assertLess(math.hypot(p.x - 3.5, p.y - 3.0), 0.5)

    def test_07_move_base_rejects_foreign_frames(self):
        client = self.move_base()
        goal = MoveBaseGoal()
        goal.target_pose.header.frame_id = "elsewhere"
        goal.target_pose.pose.orientation.w = 1.0
        client.send_goal(goal)
        self.assertTrue(client.wait_for_result(rospy.Duration(120.0)))
        self.assertEqual(client.get_state(), actionlib.GoalStatus.ABORTED)

    runs = 0

    def _run_explorer(self, *args):
        # a fresh node name each time: private parameters set on the command line stay on the
        # parameter server after the node exits
        import subprocess
        import roslib.packages
        exe = roslib.packages.find_node(PKG, "explorer")[0]
        Topics.runs += 1
        return subprocess.run([exe, "__name:=explorer_bad_input_%d" % Topics.runs] + list(args),
                              capture_output=True, text=True, timeout=30)

    def test_08_config_keys_are_private_parameters(self):
        # a misspelt key is an error naming it (exit code 2), like in a config file
        r = self._run_explorer("_method:=nearest", "_explorer/nearest/blacklist_strike:=2")
        self.assertEqual(r.returncode, 2, r.stdout + r.stderr)
        self.assertIn("explorer/nearest/blacklist_strike", r.stdout + r.stderr)
        # a value out of bounds is an error too
        r = self._run_explorer("_method:=nearest", "_robot/radius_m:=-1.0")
        self.assertEqual(r.returncode, 2, r.stdout + r.stderr)
        self.assertIn("radius_m", r.stdout + r.stderr)
        # an unknown method names the known ones
        r = self._run_explorer("_method:=no_such_method")
        self.assertEqual(r.returncode, 2, r.stdout + r.stderr)
        self.assertIn("nearest", r.stdout + r.stderr)


if __name__ == "__main__":
    rospy.init_node("topics_test")
    rostest.rosrun(PKG, "topics", Topics)
