# gvd: stuck, coverage 0.879 (bound 0.994)
gvdx explore --map plans/plan-98.yaml --method gvd --start 11.350000000000001,53.25,-3.0514511305587355 --seed 1098885 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=805.4620006000381 --max-time 10587.634884565055
# gvd: stuck, coverage 0.628 (bound 0.886)
gvdx explore --map plans/plan-132.yaml --method gvd --start 1.35,8.15,-2.27293825147972 --seed 1133191 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1180.954810193739
# gvd: stuck, coverage 0.647 (bound 0.701)
gvdx explore --map plans/plan-136.yaml --method gvd --start 14.25,17.45,0.09826693300933975 --seed 1137227 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=962.3459351385638 --max-time 10469.2183533957
# gvd: stuck, coverage 0.643 (bound 0.709)
gvdx explore --map plans/plan-242.yaml --method gvd --start 46.25,31.35,-1.1753114502627333 --seed 1244181 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=891.4911490009712 --max-time 15294.489903911775
# gvd: stuck, coverage 0.381 (bound 0.793)
gvdx explore --map plans/plan-278.yaml --method gvd --start 23.85,7.050000000000001,2.221562399044543 --seed 1280505 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=1066.7297252518108 --max-time 10218.32279334545
# gvd: stuck, coverage 0.880 (bound 0.985)
gvdx explore --map plans/plan-294.yaml --method gvd --start 8.55,2.15,-2.6035786031342854 --seed 1296649 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=402.6666666666667 --max-time 3819.4029129009523
# gvd: stuck, coverage 0.415 (bound 0.856)
gvdx explore --map plans/plan-331.yaml --method gvd --start 10.55,14.450000000000001,2.3848637949323024 --seed 1333982 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=376.84607956387566 --max-time 2987.7693053384646
# gvd: stuck, coverage 0.526 (bound 0.583)
gvdx explore --map plans/plan-419.yaml --method gvd --start 22.55,14.75,2.3808896862344815 --seed 1422774 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=382.0 --max-time 4920.762148423011
# gvd: stuck, coverage 0.567 (bound 0.788)
gvdx explore --map plans/plan-489.yaml --method gvd --start 36.85,34.550000000000004,3.077903019966813 --seed 1493404 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=856.8427124746103 --max-time 10759.900768280637
