# turtlebot3-lds: ROBOTIS LDS-01 (HLS-LFCD-LDS) on a TurtleBot3, after its data sheet: 0.12 to
# 3.5 m, 360 degrees at 1 degree, 5 Hz; accuracy +-15 mm up to 0.5 m and +-5 % of range beyond,
# read here as two standard deviations (0.01 m plus 2.5 % of range). Its ROS driver reports a
# beam with no return as 0, which slam_gmapping (the TurtleBot3's default SLAM) reads as
# range_max: a beam with no return. Dark and glancing surfaces lose returns; SLAM (cartographer
# or gmapping on the robot) jitters by a couple of centimetres.
laser:
  range_min_m: 0.12
  range_max_m: 3.5
  fov_deg: 360.0
  beams: 360
  rate_hz: 5.0
  noise_stddev_m: 0.01
  noise_range_fraction: 0.025
  dropout_rate: 0.03
  glancing_dropout_rate: 0.2
  no_return: zero
localization:
  jitter_m: 0.02
  jitter_deg: 0.5
mapper:  # as slam_gmapping reads the driver's 0; lost returns must then not clear through walls
  short_reading_is_no_return: true
  no_return_neighbours: 2
  no_return_stops_at_walls: true
