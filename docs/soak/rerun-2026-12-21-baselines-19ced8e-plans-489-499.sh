# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-0.yaml --method nearest --start 36.85,34.550000000000004,3.077903019966813 --seed 490001470 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=668.0 --max-time 4362.48
# greedy: timeout, coverage 0.918 (bound 1.000)
gvdx explore --map plans/plan-0.yaml --method greedy --start 36.85,34.550000000000004,3.077903019966813 --seed 490001470 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=668.0 --max-time 4362.48
# mexplore: stuck, coverage 0.652 (bound 1.000)
gvdx explore --map plans/plan-0.yaml --method mexplore --start 36.85,34.550000000000004,3.077903019966813 --seed 490001470 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=668.0 --max-time 4362.48
# rrt: timeout, coverage 0.974 (bound 1.000)
gvdx explore --map plans/plan-0.yaml --method rrt --start 36.85,34.550000000000004,3.077903019966813 --seed 490001470 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=668.0 --max-time 4362.48
# nearest: stuck, coverage 0.327 (bound 0.788)
gvdx explore --map plans/plan-0.yaml --method nearest --start 36.85,34.550000000000004,3.077903019966813 --seed 490001470 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=668.0 --max-time 4362.48
# greedy: stuck, coverage 0.186 (bound 0.788)
gvdx explore --map plans/plan-0.yaml --method greedy --start 36.85,34.550000000000004,3.077903019966813 --seed 490001470 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=668.0 --max-time 4362.48
# mexplore: timeout, coverage 0.731 (bound 0.788)
gvdx explore --map plans/plan-0.yaml --method mexplore --start 36.85,34.550000000000004,3.077903019966813 --seed 490001470 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=668.0 --max-time 4362.48
# rrt: stuck, coverage 0.211 (bound 0.788)
gvdx explore --map plans/plan-0.yaml --method rrt --start 36.85,34.550000000000004,3.077903019966813 --seed 490001470 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=668.0 --max-time 4362.48
# greedy: stuck, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-5.yaml --method greedy --start 11.950000000000001,1.6500000000000001,0.3371470130388414 --seed 490006515 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=315.3333333333333 --max-time 1368.6000000000001
# nearest: stuck, coverage 0.979 (bound 1.000)
gvdx explore --map plans/plan-5.yaml --method nearest --start 11.950000000000001,1.6500000000000001,0.3371470130388414 --seed 490006515 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=315.3333333333333 --max-time 1368.6000000000001
# greedy: stuck, coverage 0.978 (bound 1.000)
gvdx explore --map plans/plan-5.yaml --method greedy --start 11.950000000000001,1.6500000000000001,0.3371470130388414 --seed 490006515 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=315.3333333333333 --max-time 1368.6000000000001
# nearest: timeout, coverage 0.988 (bound 1.000)
gvdx explore --map plans/plan-6.yaml --method nearest --start 3.35,5.65,-0.056545560453004295 --seed 490007524 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1095.0
# greedy: timeout, coverage 0.934 (bound 1.000)
gvdx explore --map plans/plan-7.yaml --method greedy --start 3.25,10.15,-2.090458452752097 --seed 490008533 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1261.56
# greedy: timeout, coverage 0.998 (bound 1.000)
gvdx explore --map plans/plan-8.yaml --method greedy --start 27.55,32.75,2.8524982088381883 --seed 490009542 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=579.3333333333334 --max-time 3248.7
# greedy: timeout, coverage 0.955 (bound 1.000)
gvdx explore --map plans/plan-8.yaml --method greedy --start 27.55,32.75,2.8524982088381883 --seed 490009542 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=579.3333333333334 --max-time 3248.7
# greedy: timeout, coverage 0.979 (bound 1.000)
gvdx explore --map plans/plan-9.yaml --method greedy --start 4.05,35.95,-0.36749165905982384 --seed 490010551 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=707.3333333333334 --max-time 4749.0
# rrt: finished, coverage 0.005 (bound 1.000)
gvdx explore --map plans/plan-9.yaml --method rrt --start 4.05,35.95,-0.36749165905982384 --seed 490010551 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=707.3333333333334 --max-time 4749.0
# greedy: timeout, coverage 0.916 (bound 1.000)
gvdx explore --map plans/plan-9.yaml --method greedy --start 4.05,35.95,-0.36749165905982384 --seed 490010551 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=707.3333333333334 --max-time 4749.0
# mexplore: stuck, coverage 0.620 (bound 1.000)
gvdx explore --map plans/plan-9.yaml --method mexplore --start 4.05,35.95,-0.36749165905982384 --seed 490010551 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=707.3333333333334 --max-time 4749.0
# rrt: finished, coverage 0.005 (bound 1.000)
gvdx explore --map plans/plan-9.yaml --method rrt --start 4.05,35.95,-0.36749165905982384 --seed 490010551 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=707.3333333333334 --max-time 4749.0
