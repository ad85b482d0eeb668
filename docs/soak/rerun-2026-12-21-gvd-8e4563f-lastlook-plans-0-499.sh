# gvd: stuck, coverage 0.279 (bound 0.308)
gvdx explore --map plans/plan-29.yaml --method gvd --start 0.55,13.55,-1.1872325528091419 --seed 1029264 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=667.3333333333334 --max-time 11694.042831393508
# gvd: stuck, coverage 0.939 (bound 0.994)
gvdx explore --map plans/plan-98.yaml --method gvd --start 11.350000000000001,53.25,-3.0514511305587355 --seed 1098885 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=805.4620006000436 --max-time 10587.634884565055
# gvd: stuck, coverage 0.764 (bound 0.999)
gvdx explore --map plans/plan-111.yaml --method gvd --start 42.150000000000006,25.05,-1.772912020087141 --seed 1112002 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=637.3333333333334 --max-time 12417.650082923828
# gvd: stuck, coverage 0.631 (bound 0.886)
gvdx explore --map plans/plan-132.yaml --method gvd --start 1.35,8.15,-2.27293825147972 --seed 1133191 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1180.954810193739
# gvd: stuck, coverage 0.621 (bound 0.701)
gvdx explore --map plans/plan-136.yaml --method gvd --start 14.25,17.45,0.09826693300933975 --seed 1137227 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=962.3459351385803 --max-time 10469.2183533957
# gvd: finished, coverage 0.847 (bound 0.999)
gvdx explore --map plans/plan-177.yaml --method gvd --start 19.05,3.6500000000000004,1.6859221682798413 --seed 1178596 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 2842.184991673353
# gvd: finished, coverage 0.936 (bound 0.995)
gvdx explore --map plans/plan-181.yaml --method gvd --start 23.25,1.05,0.4491392346937104 --seed 1182632 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=338.00000000000006 --max-time 3235.7747700364125
# gvd: stuck, coverage 0.633 (bound 0.709)
gvdx explore --map plans/plan-242.yaml --method gvd --start 46.25,31.35,-1.1753114502627333 --seed 1244181 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=891.4911490009754 --max-time 15294.489903911775
# gvd: stuck, coverage 0.745 (bound 0.793)
gvdx explore --map plans/plan-278.yaml --method gvd --start 23.85,7.050000000000001,2.221562399044543 --seed 1280505 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=1066.7297252518217 --max-time 10218.32279334545
# gvd: stuck, coverage 0.829 (bound 0.889)
gvdx explore --map plans/plan-295.yaml --method gvd --start 16.45,0.9500000000000001,-2.7645328098602775 --seed 1297658 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=669.2088501487318 --max-time 10280.328965294528
# gvd: stuck, coverage 0.457 (bound 0.761)
gvdx explore --map plans/plan-324.yaml --method gvd --start 47.650000000000006,0.65,1.539208897900843 --seed 1326919 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=699.7936503887495 --max-time 8314.28901309383
# gvd: stuck, coverage 0.351 (bound 0.856)
gvdx explore --map plans/plan-331.yaml --method gvd --start 10.55,14.450000000000001,2.3848637949323024 --seed 1333982 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=376.84607956387583 --max-time 2987.7693053384646
# gvd: stuck, coverage 0.803 (bound 0.855)
gvdx explore --map plans/plan-335.yaml --method gvd --start 33.85,31.650000000000002,1.4407253002300324 --seed 1338018 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=1012.8163534617624 --max-time 10836.577281451704
# gvd: stuck, coverage 0.422 (bound 0.975)
gvdx explore --map plans/plan-343.yaml --method gvd --start 27.55,2.6500000000000004,0.4577212039976075 --seed 1346090 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=580.0 --max-time 9591.313064574395
# gvd: stuck, coverage 0.898 (bound 0.969)
gvdx explore --map plans/plan-376.yaml --method gvd --start 16.75,2.25,0.5312508902748072 --seed 1379387 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=421.33333333333337 --max-time 5356.4618060194725
# gvd: stuck, coverage 0.526 (bound 0.583)
gvdx explore --map plans/plan-419.yaml --method gvd --start 22.55,14.75,2.3808896862344815 --seed 1422774 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=382.0 --max-time 4920.762148423011
# gvd: stuck, coverage 0.897 (bound 0.985)
gvdx explore --map plans/plan-425.yaml --method gvd --start 10.450000000000001,17.95,2.895853170190696 --seed 1428828 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=445.0112071112106 --max-time 3426.1003626614947
# gvd: stuck, coverage 0.486 (bound 0.788)
gvdx explore --map plans/plan-489.yaml --method gvd --start 36.85,34.550000000000004,3.077903019966813 --seed 1493404 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=856.842712474621 --max-time 10759.900768280637
