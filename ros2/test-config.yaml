# The configuration of ros2/test.sh's runs: simulated time from gvdx-ros2 sim, a fast loop.
ros2:
  use_sim_time: true
  rate_hz: 20
