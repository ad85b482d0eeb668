# rplidar-a1: Slamtec RPLIDAR A1 class, after its data sheet: 0.15 to 12 m, 360 degrees,
# 5.5 Hz, 720 points a scan (rplidar_ros in its standard mode); accuracy 1 % of range up to 3 m,
# 2 % to 5 m and 2.5 % beyond, read here as about 1 % of range for one standard deviation plus
# 5 mm. rplidar_ros reports a beam with no return as +infinity.
laser:
  range_min_m: 0.15
  range_max_m: 12.0
  fov_deg: 360.0
  beams: 720
  rate_hz: 5.5
  noise_stddev_m: 0.005
  noise_range_fraction: 0.01
  dropout_rate: 0.02
  glancing_dropout_rate: 0.3
  no_return: infinity
localization:
  jitter_m: 0.02
  jitter_deg: 0.5
mapper:  # lost returns come as +infinity: they must not clear through walls
  no_return_neighbours: 2         # between returns a beam lost its own: clear only to them
  no_return_stops_at_walls: true  # and never past a wall the map holds
