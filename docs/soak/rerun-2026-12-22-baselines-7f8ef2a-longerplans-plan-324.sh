# greedy: timeout, coverage 0.960 (bound 0.998)
gvdx explore --map plans/plan-0.yaml --method greedy --start 47.650000000000006,0.65,1.539208897900843 --seed 325000975 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=851.028859550334 --max-time 3315.105
# mexplore: stuck, coverage 0.638 (bound 0.998)
gvdx explore --map plans/plan-0.yaml --method mexplore --start 47.650000000000006,0.65,1.539208897900843 --seed 325000975 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=851.028859550334 --max-time 3315.105
# rrt: timeout, coverage 0.929 (bound 0.998)
gvdx explore --map plans/plan-0.yaml --method rrt --start 47.650000000000006,0.65,1.539208897900843 --seed 325000975 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=851.028859550334 --max-time 3315.105
# nearest: stuck, coverage 0.595 (bound 0.761)
gvdx explore --map plans/plan-0.yaml --method nearest --start 47.650000000000006,0.65,1.539208897900843 --seed 325000975 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=699.7936503887461 --max-time 3315.105
# greedy: timeout, coverage 0.686 (bound 0.761)
gvdx explore --map plans/plan-0.yaml --method greedy --start 47.650000000000006,0.65,1.539208897900843 --seed 325000975 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=699.7936503887461 --max-time 3315.105
# rrt: timeout, coverage 0.451 (bound 0.761)
gvdx explore --map plans/plan-0.yaml --method rrt --start 47.650000000000006,0.65,1.539208897900843 --seed 325000975 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=699.7936503887461 --max-time 3315.105
