# The real buildings of the results' third table (scripts/make_results.sh, docs/results.md): a
# list of maps for `gvdx bench --maps maps/lists/buildings.yaml` (docs/bench.md). Each map runs
# with the robot it was made for: the TurtleBot3 worlds with the Burger and its LDS-01
# (config/turtlebot3_burger.yaml, radius 0.105 m); the others with the paper's TurtleBot2
# (gvdx's defaults, config/turtlebot2.yaml: radius 0.18 m, 0.3 m/s, 10 m / 270 deg laser), the
# class of the TurtleBot4 that Nav2's depot and warehouse worlds were made for (its Create 3 base
# is 0.34 m across). Starts: the free cell of largest clearance (gvdx explore --map's default).
# config/bench/willow.yaml raises the time cap: at 0.3 m/s the 54 x 59 m building takes more than the
# default hour.
- {name: turtlebot3_house, map: ../real/turtlebot3_house.yaml, start: [-4.1, 4.02, 0.0], config: ../../config/turtlebot3_burger.yaml}
- {name: turtlebot3_house_native, map: ../real/turtlebot3_house_native.yaml, start: [-4.175, 3.995, 0.0], config: ../../config/turtlebot3_burger.yaml}
- {name: turtlebot3_world, map: ../real/turtlebot3_world.yaml, start: [-0.55, -1.75, 0.0], config: ../../config/turtlebot3_burger.yaml}
- {name: nav2_depot, map: ../real/nav2_depot.yaml, start: [4.65, 7.75, 0.0]}
- {name: nav2_warehouse, map: ../real/nav2_warehouse.yaml, start: [-3.15, 3.05, 0.0]}
- {name: waples_9401, map: ../real/p2_15min_9401_Waples_st_corrected.yaml, start: [14.95, 15.95, 0.0]}
- {name: waples_9444, map: ../real/p2_25min_9444_Waples_st_corrected.yaml, start: [11.85, 6.75, 0.0]}
- {name: willow, map: ../real/willow-full_closed.yaml, start: [30.65, 41.15, 0.0], config: ../../config/bench/willow.yaml}
