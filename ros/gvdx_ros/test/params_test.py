#!/usr/bin/python3
# rostest: a bad private parameter stops a node at start with exit status 2 and a message naming
# the parameter (docs/ros.md): a misspelt one, one of the node's own out of range or of the wrong
# type, and a configuration key the core rejects. Run by test/params.test, which gives the master.
# (/usr/bin/python3 on purpose: ROS's python modules live in the system python only.)
import itertools
import subprocess
import unittest

import rostest

PKG = "gvdx_ros"
RUNS = itertools.count()


def run_node(node, name, *params):
    """Runs the node as `name` with private parameters (_key:=value), which stay on the master
    afterwards (so every run has a name of its own); returns (exit status, output)."""
    done = subprocess.run(["rosrun", PKG, node, "__name:=" + name, *params],
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                          timeout=60)
    return done.returncode, done.stdout


class BadParameters(unittest.TestCase):
    def assert_refused(self, node, *params_and_words):
        """params, then the words the message must hold (a list); words may name the node as
        {node}: the name of this run."""
        *params, words = params_and_words
        name = "bad_%s_%d" % (node, next(RUNS))
        status, output = run_node(node, name, *params)
        self.assertEqual(status, 2, output)
        for word in words:
            self.assertIn(word.replace("{node}", name), output)

    def test_a_misspelt_parameter_is_refused_by_name(self):
        self.assert_refused("explorer", "_progres_timeout:=30",
                            ["/{node}/progres_timeout", "neither a parameter of this node"])
        self.assert_refused("sim", "_real_time_factr:=5",
                            ["/{node}/real_time_factr", "neither a parameter of this node"])

    def test_a_misspelt_configuration_key_is_refused_by_name(self):
        self.assert_refused("explorer", "_nav/progress_timeout:=30",
                            ["/{node}/nav/progress_timeout"])

    def test_an_own_parameter_out_of_range_or_of_the_wrong_type_is_refused(self):
        self.assert_refused("explorer", "_rate:=0", ["/{node}/rate", "outside"])
        self.assert_refused("explorer", "_autostart:=maybe", ["/{node}/autostart", "true or false"])
        self.assert_refused("sim", "_map_rate:=-1", ["/{node}/map_rate", "outside"])

    def test_a_team_size_out_of_range_of_the_wrong_type_or_set_twice_is_refused(self):
        for node in ("sim", "explorer"):
            self.assert_refused(node, "_robots:=0", ["/{node}/robots", "outside [1, 8]"])
            self.assert_refused(node, "_robots:=9", ["/{node}/robots", "outside [1, 8]"])
            self.assert_refused(node, "_robots:=two", ["/{node}/robots", "an integer"])
            self.assert_refused(node, "_robots:=2", "_sim/robots:=2",
                                ["/{node}/robots", "/{node}/sim/robots", "both set the team size"])

    def test_a_configuration_value_the_core_rejects_is_refused_by_key(self):
        self.assert_refused("explorer", "_loop/warmup_s:=-1", ["loop.warmup_s"])


if __name__ == "__main__":
    rostest.rosrun(PKG, "params", BadParameters)
