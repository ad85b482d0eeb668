# Bench settings for willow-full_closed (maps/lists/buildings.yaml): the paper's TurtleBot2 (gvdx's
# defaults) with a three-hour cap on simulated time, as the 54 x 59 m building needs more than
# the default hour at 0.3 m/s.
sim:
  max_time_s: 10800
