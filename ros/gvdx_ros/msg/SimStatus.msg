# Published on the sim node's ~status at every simulated second: ground-truth metrics (a
# team's: of its shared map, summed over its robots).
Header header
float64 sim_time          # simulated seconds since start
float64 coverage          # known-free reachable ground-truth-free cells / all such cells
float64 path_length       # metres driven
uint32 collisions         # footprint overlapped ground-truth obstacles (a bug if > 0)
uint32 robot_collisions   # moves refused: they would overlap another robot (a bug if > 0)
float64 real_time_factor  # measured simulated seconds per wall second
