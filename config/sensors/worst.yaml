# worst: the default 10 m, 270 degree laser at its worst: 0.1 m plus 1 % of range of noise, a
# tenth of the returns lost (a third at grazing incidence), and 0.05 m of SLAM pose jitter.
# What exploration must survive (docs/simulator.md, "Sensor models"). SLAM drift is left off
# (docs/simulator.md, "Map corrections": the navigation reads obstacles from the map alone).
laser:
  noise_stddev_m: 0.1
  noise_range_fraction: 0.01
  dropout_rate: 0.1
  glancing_dropout_rate: 0.25
localization:
  jitter_m: 0.05
  jitter_deg: 0.5
mapper:  # lost returns come as +infinity: they must not clear through walls
  no_return_neighbours: 2         # between returns a beam lost its own: clear only to them
  no_return_stops_at_walls: true  # and never past a wall the map holds
