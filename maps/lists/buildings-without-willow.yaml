# The shipped real buildings but willow: the list scripts/make_results.sh runs by default for
# docs/results-buildings.md. Willow (54 x 59 m) is left out there: at 0.3 m/s a run takes more
# than an hour of simulated time (gvd: 6082 s, 42 s of CPU), and its first gvd-paper runs had not
# ended after 5 minutes of CPU each (the paper's method retries a goal at every tick until the
# stuck rule). maps/lists/buildings.yaml has all eight, with the same robots and starts.
- {name: turtlebot3_house, map: ../real/turtlebot3_house.yaml, start: [-4.1, 4.02, 0.0], config: ../../config/turtlebot3_burger.yaml}
- {name: turtlebot3_house_native, map: ../real/turtlebot3_house_native.yaml, start: [-4.175, 3.995, 0.0], config: ../../config/turtlebot3_burger.yaml}
- {name: turtlebot3_world, map: ../real/turtlebot3_world.yaml, start: [-0.55, -1.75, 0.0], config: ../../config/turtlebot3_burger.yaml}
- {name: nav2_depot, map: ../real/nav2_depot.yaml, start: [4.65, 7.75, 0.0]}
- {name: nav2_warehouse, map: ../real/nav2_warehouse.yaml, start: [-3.15, 3.05, 0.0]}
- {name: waples_9401, map: ../real/p2_15min_9401_Waples_st_corrected.yaml, start: [14.95, 15.95, 0.0]}
- {name: waples_9444, map: ../real/p2_25min_9444_Waples_st_corrected.yaml, start: [11.85, 6.75, 0.0]}
