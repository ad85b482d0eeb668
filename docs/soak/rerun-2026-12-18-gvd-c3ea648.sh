# gvd: timeout, coverage 0.911 (bound 0.970)
gvdx explore --map plans/plan-6.yaml --method gvd --start 26.650,3.850,-2.0106 --seed 1006057 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=379 --max-time 1806
# gvd: timeout, coverage 0.952 (bound 1.000)
gvdx explore --map plans/plan-24.yaml --method gvd --start 1.350,20.650,2.4314 --seed 1024219 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=392 --max-time 1896
# gvd: timeout, coverage 0.719 (bound 1.000)
gvdx explore --map plans/plan-24.yaml --method gvd --start 1.350,20.650,2.4314 --seed 1024219 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=392 --max-time 1896
# gvd: stuck, coverage 0.241 (bound 0.308)
gvdx explore --map plans/plan-29.yaml --method gvd --start 0.550,13.550,-1.1872 --seed 1029264 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=667 --max-time 4226
# gvd: finished, coverage 0.984 (bound 0.999)
gvdx explore --map plans/plan-41.yaml --method gvd --start 14.050,14.350,2.2259 --seed 1041372 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1209
# gvd: finished, coverage 0.823 (bound 0.999)
gvdx explore --map plans/plan-41.yaml --method gvd --start 14.050,14.350,2.2259 --seed 1041372 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1209
# gvd: timeout, coverage 0.877 (bound 0.888)
gvdx explore --map plans/plan-56.yaml --method gvd --start 5.050,18.650,0.4147 --seed 1056507 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1072
# gvd: timeout, coverage 0.997 (bound 0.999)
gvdx explore --map plans/plan-65.yaml --method gvd --start 10.450,55.650,-2.9787 --seed 1065588 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=626 --max-time 3764
# gvd: timeout, coverage 0.793 (bound 0.957)
gvdx explore --map plans/plan-65.yaml --method gvd --start 10.450,55.650,-2.9787 --seed 1065588 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=626 --max-time 3764
# gvd: stuck, coverage 0.648 (bound 0.999)
gvdx explore --map plans/plan-82.yaml --method gvd --start 2.150,28.850,-2.4073 --seed 1082741 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=499 --max-time 2475
# gvd: timeout, coverage 0.964 (bound 1.000)
gvdx explore --map plans/plan-88.yaml --method gvd --start 12.750,4.750,-1.6776 --seed 1088795 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=359 --max-time 1671
# gvd: timeout, coverage 0.545 (bound 0.642)
gvdx explore --map plans/plan-88.yaml --method gvd --start 12.750,4.750,-1.6776 --seed 1088795 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=359 --max-time 1671
# gvd: timeout, coverage 0.890 (bound 1.000)
gvdx explore --map plans/plan-89.yaml --method gvd --start 9.050,15.850,2.4558 --seed 1089804 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=336 --max-time 1518
# gvd: stuck, coverage 0.963 (bound 1.000)
gvdx explore --map plans/plan-91.yaml --method gvd --start 14.250,24.750,-2.2994 --seed 1091822 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=355 --max-time 1639
# gvd: stuck, coverage 0.920 (bound 0.999)
gvdx explore --map plans/plan-93.yaml --method gvd --start 36.250,14.650,-2.6651 --seed 1093840 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=700 --max-time 4650
# gvd: timeout, coverage 0.918 (bound 0.928)
gvdx explore --map plans/plan-96.yaml --method gvd --start 4.650,8.050,1.3366 --seed 1096867 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=373 --max-time 1770
# gvd: timeout, coverage 0.939 (bound 0.994)
gvdx explore --map plans/plan-98.yaml --method gvd --start 11.350,53.250,-3.0515 --seed 1098885 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=699 --max-time 4641
