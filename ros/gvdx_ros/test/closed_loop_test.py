#!/usr/bin/python3
# rostest: the explorer finishes exploring the sim's world, and the sim's ground-truth coverage
# reaches ~min_coverage, with no collision and sim time faster than real time. With ~robots > 1
# (a team: each robot under /robot_<i>/), every robot's scan and odom carry its own frames,
# every robot is sent goals and finishes, and no robot ever overlaps another.
import time
import unittest

import rospy
import rostest
from gvdx_ros.msg import ExplorerStatus, SimStatus

PKG = "gvdx_ros"


class ClosedLoop(unittest.TestCase):
    def check_team_frames(self, prefixes):
        """Each robot's scan and odom come on its own topics, in its own frames."""
        from nav_msgs.msg import Odometry
        from sensor_msgs.msg import LaserScan
        for prefix in prefixes:
            scan = rospy.wait_for_message("/%sscan" % prefix, LaserScan, timeout=60)
            self.assertEqual(scan.header.frame_id, prefix + "laser")
            odom = rospy.wait_for_message("/%sodom" % prefix, Odometry, timeout=60)
            self.assertEqual(odom.header.frame_id, prefix + "odom")
            self.assertEqual(odom.child_frame_id, prefix + "base_link")

    def test_explores_to_completion(self):
        min_coverage = rospy.get_param("~min_coverage", 0.95)
        max_sim_time = rospy.get_param("~max_sim_time", 1800.0)
        expect_states = rospy.get_param("~expect_states", [])  # states that must occur
        min_aborted = rospy.get_param("~min_aborted", 0)
        expect_map_size = rospy.get_param("~expect_map_size", [])  # [width, height] at the end
        expect_end_near = rospy.get_param("~expect_end_near", [])  # [x, y]: return_to_start
        expect_markers = rospy.get_param("~expect_markers", [])  # namespaces that must fill
        marker_points = {}

        def on_markers(array):
            for m in array.markers:
                marker_points[m.ns] = max(marker_points.get(m.ns, 0), len(m.points))

        robots = rospy.get_param("~robots", 1)
        prefixes = [""] if robots == 1 else ["robot_%d/" % (i + 1) for i in range(robots)]
        from visualization_msgs.msg import MarkerArray
        for prefix in prefixes:
            rospy.Subscriber("/explorer/%smarkers" % prefix, MarkerArray, on_markers)
        from nav_msgs.msg import OccupancyGrid, Odometry
        rospy.Subscriber("/%sodom" % prefixes[0], Odometry,
                         lambda m: last.update(odom=m.pose.pose.position))
        expect_probabilities = rospy.get_param("~expect_probabilities", False)

        def on_map(m):
            last["map"] = m.info
            last["values"] = set(m.data)

        rospy.Subscriber("/map", OccupancyGrid, on_map)
        last = {}
        states = []
        rospy.Subscriber("/explorer/status", ExplorerStatus, lambda m: last.update(explorer=m))
        rospy.Subscriber("/sim/status", SimStatus, lambda m: last.update(sim=m))
        members = {}  # a team's robots' own statuses
        for prefix in prefixes if robots > 1 else []:
            rospy.Subscriber("/explorer/%sstatus" % prefix, ExplorerStatus,
                             lambda m, p=prefix: members.update({p: m}))
        if robots > 1:
            self.check_team_frames(prefixes)
        wall0 = time.time()
        while not rospy.is_shutdown():
            e, s = last.get("explorer"), last.get("sim")
            if e is not None and (not states or states[-1] != e.state):
                states.append(e.state)
                rospy.loginfo("explorer: %s (%s)", e.state, e.message)
            if e is not None and e.state in (ExplorerStatus.FINISHED, ExplorerStatus.FAILED):
                break
            if s is not None and s.sim_time > max_sim_time:
                break
            time.sleep(0.2)
        time.sleep(1.5)  # one more sim status after the last scan
        e, s = last["explorer"], last["sim"]
        wall = time.time() - wall0
        rospy.loginfo("closed loop: state %s, coverage %.3f, sim %.1f s, wall %.1f s (x%.1f), "
                      "path %.1f m, goals %d sent / %d reached / %d aborted / %d no progress, "
                      "collisions %d, robot collisions %d", e.state, s.coverage, s.sim_time, wall,
                      s.real_time_factor, s.path_length, e.goals_sent, e.goals_succeeded,
                      e.goals_aborted, e.goals_no_progress, s.collisions, s.robot_collisions)
        print("closed loop: state %s, coverage %.3f, sim %.1f s, wall %.1f s, path %.1f m, "
              "goals %d/%d, finished at %.1f s" % (e.state, s.coverage, s.sim_time, wall,
                                                   s.path_length, e.goals_succeeded,
                                                   e.goals_sent, e.elapsed))
        self.assertEqual(e.state, ExplorerStatus.FINISHED, "states %s: %s" % (states, e.message))
        for state in expect_states:
            self.assertIn(state, states)
        self.assertGreaterEqual(e.goals_aborted, min_aborted)
        if expect_probabilities:  # the map really was not trinary
            self.assertTrue(last["values"] - {-1, 0, 100}, sorted(last["values"]))
        for ns in expect_markers:
            self.assertGreater(marker_points.get(ns, 0), 0, "no points in markers %s" % ns)
        if expect_end_near:
            p = last["odom"]
            self.assertLess(((p.x - expect_end_near[0]) ** 2 + (p.y - expect_end_near[1]) ** 2)
                            ** 0.5, 0.5, "the robot ended at (%.2f, %.2f)" % (p.x, p.y))
        if expect_map_size:
            info = last["map"]
            self.assertEqual([info.width, info.height], expect_map_size)
        self.assertGreaterEqual(s.coverage, min_coverage)
        self.assertEqual(s.collisions, 0)
        self.assertEqual(s.robot_collisions, 0)
        for prefix in prefixes if robots > 1 else []:
            m = members[prefix]
            print("%s: %s, goals %d sent / %d reached / %d aborted / %d no progress"
                  % (prefix, m.state, m.goals_sent, m.goals_succeeded, m.goals_aborted,
                     m.goals_no_progress))
            self.assertEqual(m.state, ExplorerStatus.FINISHED, prefix + m.message)
            self.assertGreater(m.goals_sent, 0, prefix)
        self.assertGreater(s.real_time_factor, 1.0)
        self.assertGreater(e.goals_sent, 0)


if __name__ == "__main__":
    rospy.init_node("closed_loop_test")
    rostest.rosrun(PKG, "closed_loop", ClosedLoop)
