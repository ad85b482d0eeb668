# greedy: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-1.yaml --method greedy --start 31.55,26.75,-3.1059477864308764 --seed 326001987 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=524.6666666666666 --max-time 2913.6299999999997
# nearest: timeout, coverage 0.930 (bound 0.983)
gvdx explore --map plans/plan-1.yaml --method nearest --start 31.55,26.75,-3.1059477864308764 --seed 326001987 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=524.6666666666666 --max-time 2913.6299999999997
# greedy: timeout, coverage 0.927 (bound 0.983)
gvdx explore --map plans/plan-1.yaml --method greedy --start 31.55,26.75,-3.1059477864308764 --seed 326001987 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=524.6666666666666 --max-time 2913.6299999999997
# mexplore: stuck, coverage 0.501 (bound 0.983)
gvdx explore --map plans/plan-1.yaml --method mexplore --start 31.55,26.75,-3.1059477864308764 --seed 326001987 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=524.6666666666666 --max-time 2913.6299999999997
# greedy: timeout, coverage 0.998 (bound 1.000)
gvdx explore --map plans/plan-5.yaml --method greedy --start 16.85,18.75,-2.83423848008456 --seed 326006023 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1347.615
# nearest: stuck, coverage 0.954 (bound 1.000)
gvdx explore --map plans/plan-5.yaml --method nearest --start 16.85,18.75,-2.83423848008456 --seed 326006023 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1347.615
# greedy: timeout, coverage 0.950 (bound 1.000)
gvdx explore --map plans/plan-5.yaml --method greedy --start 16.85,18.75,-2.83423848008456 --seed 326006023 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1347.615
# greedy: stuck, coverage 0.916 (bound 0.935)
gvdx explore --map plans/plan-6.yaml --method greedy --start 10.55,14.450000000000001,2.3848637949323024 --seed 326007032 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=431.65488185427404 --max-time 1655.01
# nearest: stuck, coverage 0.414 (bound 0.856)
gvdx explore --map plans/plan-6.yaml --method nearest --start 10.55,14.450000000000001,2.3848637949323024 --seed 326007032 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=376.84607956387566 --max-time 1655.01
# greedy: timeout, coverage 0.331 (bound 0.856)
gvdx explore --map plans/plan-6.yaml --method greedy --start 10.55,14.450000000000001,2.3848637949323024 --seed 326007032 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=376.84607956387566 --max-time 1655.01
# mexplore: timeout, coverage 0.697 (bound 0.856)
gvdx explore --map plans/plan-6.yaml --method mexplore --start 10.55,14.450000000000001,2.3848637949323024 --seed 326007032 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=376.84607956387566 --max-time 1655.01
# rrt: stuck, coverage 0.379 (bound 0.856)
gvdx explore --map plans/plan-6.yaml --method rrt --start 10.55,14.450000000000001,2.3848637949323024 --seed 326007032 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=376.84607956387566 --max-time 1655.01
# greedy: timeout, coverage 0.784 (bound 0.838)
gvdx explore --map plans/plan-8.yaml --method greedy --start 8.950000000000001,17.150000000000002,1.5146972159186465 --seed 326009050 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=356.0 --max-time 1593.72
# mexplore: stuck, coverage 0.705 (bound 0.838)
gvdx explore --map plans/plan-8.yaml --method mexplore --start 8.950000000000001,17.150000000000002,1.5146972159186465 --seed 326009050 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=356.0 --max-time 1593.72
# nearest: timeout, coverage 0.873 (bound 0.876)
gvdx explore --map plans/plan-10.yaml --method nearest --start 33.85,31.650000000000002,1.4407253002300324 --seed 326011068 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=927.8457907132687 --max-time 3849.96
# greedy: timeout, coverage 0.540 (bound 0.876)
gvdx explore --map plans/plan-10.yaml --method greedy --start 33.85,31.650000000000002,1.4407253002300324 --seed 326011068 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=927.8457907132687 --max-time 3849.96
# rrt: timeout, coverage 0.833 (bound 0.876)
gvdx explore --map plans/plan-10.yaml --method rrt --start 33.85,31.650000000000002,1.4407253002300324 --seed 326011068 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=927.8457907132687 --max-time 3849.96
# nearest: timeout, coverage 0.757 (bound 0.855)
gvdx explore --map plans/plan-10.yaml --method nearest --start 33.85,31.650000000000002,1.4407253002300324 --seed 326011068 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=1012.8163534617453 --max-time 3849.96
# greedy: timeout, coverage 0.739 (bound 0.855)
gvdx explore --map plans/plan-10.yaml --method greedy --start 33.85,31.650000000000002,1.4407253002300324 --seed 326011068 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=1012.8163534617453 --max-time 3849.96
# mexplore: timeout, coverage 0.776 (bound 0.855)
gvdx explore --map plans/plan-10.yaml --method mexplore --start 33.85,31.650000000000002,1.4407253002300324 --seed 326011068 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=1012.8163534617453 --max-time 3849.96
# rrt: timeout, coverage 0.717 (bound 0.855)
gvdx explore --map plans/plan-10.yaml --method rrt --start 33.85,31.650000000000002,1.4407253002300324 --seed 326011068 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=1012.8163534617453 --max-time 3849.96
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-11.yaml --method greedy --start 2.85,36.75,-0.8181636912338925 --seed 326012077 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=1103.2522838995392 --max-time 3624.0
# rrt: finished, coverage 0.891 (bound 1.000)
gvdx explore --map plans/plan-11.yaml --method rrt --start 2.85,36.75,-0.8181636912338925 --seed 326012077 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=1103.2522838995392 --max-time 3624.0
# nearest: timeout, coverage 0.561 (bound 0.600)
gvdx explore --map plans/plan-11.yaml --method nearest --start 2.85,36.75,-0.8181636912338925 --seed 326012077 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=894.8752279647962 --max-time 3624.0
# greedy: timeout, coverage 0.487 (bound 0.600)
gvdx explore --map plans/plan-11.yaml --method greedy --start 2.85,36.75,-0.8181636912338925 --seed 326012077 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=894.8752279647962 --max-time 3624.0
# mexplore: stuck, coverage 0.397 (bound 0.600)
gvdx explore --map plans/plan-11.yaml --method mexplore --start 2.85,36.75,-0.8181636912338925 --seed 326012077 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=894.8752279647962 --max-time 3624.0
# greedy: timeout, coverage 0.998 (bound 1.000)
gvdx explore --map plans/plan-12.yaml --method greedy --start 27.75,15.25,0.32929838839968184 --seed 326013086 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=474.64506943710046 --max-time 2142.75
# greedy: timeout, coverage 0.955 (bound 1.000)
gvdx explore --map plans/plan-12.yaml --method greedy --start 27.75,15.25,0.32929838839968184 --seed 326013086 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=482.2545451453499 --max-time 2142.75
# greedy: timeout, coverage 0.996 (bound 1.000)
gvdx explore --map plans/plan-13.yaml --method greedy --start 14.55,17.85,-1.2255009422472247 --seed 326014095 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=411.5438670266942 --max-time 1629.6000000000001
# greedy: timeout, coverage 0.934 (bound 1.000)
gvdx explore --map plans/plan-13.yaml --method greedy --start 14.55,17.85,-1.2255009422472247 --seed 326014095 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=418.0013946940379 --max-time 1629.6000000000001
# greedy: timeout, coverage 0.986 (bound 1.000)
gvdx explore --map plans/plan-14.yaml --method greedy --start 25.05,21.150000000000002,-1.9275495036540342 --seed 326015104 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=516.0000000000001 --max-time 2770.92
# mexplore: stuck, coverage 0.283 (bound 1.000)
gvdx explore --map plans/plan-14.yaml --method mexplore --start 25.05,21.150000000000002,-1.9275495036540342 --seed 326015104 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=516.0000000000001 --max-time 2770.92
# rrt: finished, coverage 0.914 (bound 1.000)
gvdx explore --map plans/plan-14.yaml --method rrt --start 25.05,21.150000000000002,-1.9275495036540342 --seed 326015104 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=516.0000000000001 --max-time 2770.92
# nearest: stuck, coverage 0.534 (bound 0.989)
gvdx explore --map plans/plan-14.yaml --method nearest --start 25.05,21.150000000000002,-1.9275495036540342 --seed 326015104 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=569.5960073512304 --max-time 2770.92
# greedy: stuck, coverage 0.587 (bound 0.989)
gvdx explore --map plans/plan-14.yaml --method greedy --start 25.05,21.150000000000002,-1.9275495036540342 --seed 326015104 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=569.5960073512304 --max-time 2770.92
# mexplore: stuck, coverage 0.486 (bound 0.989)
gvdx explore --map plans/plan-14.yaml --method mexplore --start 25.05,21.150000000000002,-1.9275495036540342 --seed 326015104 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=569.5960073512304 --max-time 2770.92
# rrt: stuck, coverage 0.571 (bound 0.989)
gvdx explore --map plans/plan-14.yaml --method rrt --start 25.05,21.150000000000002,-1.9275495036540342 --seed 326015104 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=569.5960073512304 --max-time 2770.92
# greedy: timeout, coverage 0.988 (bound 1.000)
gvdx explore --map plans/plan-15.yaml --method greedy --start 5.25,11.15,2.3464850015277774 --seed 326016113 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=465.25959577923044 --max-time 1239.975
# mexplore: stuck, coverage 0.647 (bound 1.000)
gvdx explore --map plans/plan-15.yaml --method mexplore --start 5.25,11.15,2.3464850015277774 --seed 326016113 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=465.25959577923044 --max-time 1239.975
# greedy: timeout, coverage 0.806 (bound 1.000)
gvdx explore --map plans/plan-15.yaml --method greedy --start 5.25,11.15,2.3464850015277774 --seed 326016113 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=496.06026919708125 --max-time 1239.975
# nearest: timeout, coverage 0.997 (bound 1.000)
gvdx explore --map plans/plan-18.yaml --method nearest --start 27.55,2.6500000000000004,0.4577212039976075 --seed 326019140 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=580.0 --max-time 3316.875
# greedy: timeout, coverage 0.867 (bound 1.000)
gvdx explore --map plans/plan-18.yaml --method greedy --start 27.55,2.6500000000000004,0.4577212039976075 --seed 326019140 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=580.0 --max-time 3316.875
# rrt: timeout, coverage 0.991 (bound 1.000)
gvdx explore --map plans/plan-18.yaml --method rrt --start 27.55,2.6500000000000004,0.4577212039976075 --seed 326019140 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=580.0 --max-time 3316.875
# nearest: timeout, coverage 0.747 (bound 0.975)
gvdx explore --map plans/plan-18.yaml --method nearest --start 27.55,2.6500000000000004,0.4577212039976075 --seed 326019140 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=580.0 --max-time 3316.875
# greedy: timeout, coverage 0.841 (bound 0.975)
gvdx explore --map plans/plan-18.yaml --method greedy --start 27.55,2.6500000000000004,0.4577212039976075 --seed 326019140 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=580.0 --max-time 3316.875
# mexplore: stuck, coverage 0.638 (bound 0.975)
gvdx explore --map plans/plan-18.yaml --method mexplore --start 27.55,2.6500000000000004,0.4577212039976075 --seed 326019140 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=580.0 --max-time 3316.875
# rrt: timeout, coverage 0.842 (bound 0.975)
gvdx explore --map plans/plan-18.yaml --method rrt --start 27.55,2.6500000000000004,0.4577212039976075 --seed 326019140 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=580.0 --max-time 3316.875
# greedy: timeout, coverage 0.898 (bound 1.000)
gvdx explore --map plans/plan-19.yaml --method greedy --start 37.25,28.150000000000002,1.8662554129634747 --seed 326020149 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=760.7709473157324 --max-time 4812.0
# mexplore: stuck, coverage 0.090 (bound 1.000)
gvdx explore --map plans/plan-19.yaml --method mexplore --start 37.25,28.150000000000002,1.8662554129634747 --seed 326020149 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=760.7709473157324 --max-time 4812.0
# rrt: timeout, coverage 0.979 (bound 1.000)
gvdx explore --map plans/plan-19.yaml --method rrt --start 37.25,28.150000000000002,1.8662554129634747 --seed 326020149 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=760.7709473157324 --max-time 4812.0
# nearest: timeout, coverage 0.906 (bound 0.995)
gvdx explore --map plans/plan-19.yaml --method nearest --start 37.25,28.150000000000002,1.8662554129634747 --seed 326020149 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=816.6173157301967 --max-time 4812.0
# greedy: timeout, coverage 0.784 (bound 0.995)
gvdx explore --map plans/plan-19.yaml --method greedy --start 37.25,28.150000000000002,1.8662554129634747 --seed 326020149 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=816.6173157301967 --max-time 4812.0
# mexplore: stuck, coverage 0.094 (bound 0.995)
gvdx explore --map plans/plan-19.yaml --method mexplore --start 37.25,28.150000000000002,1.8662554129634747 --seed 326020149 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=816.6173157301967 --max-time 4812.0
# rrt: timeout, coverage 0.805 (bound 0.995)
gvdx explore --map plans/plan-19.yaml --method rrt --start 37.25,28.150000000000002,1.8662554129634747 --seed 326020149 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=816.6173157301967 --max-time 4812.0
# greedy: timeout, coverage 0.998 (bound 1.000)
gvdx explore --map plans/plan-20.yaml --method greedy --start 19.950000000000003,48.95,-3.0381154105659114 --seed 326021158 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=576.0000000000001 --max-time 3096.8999999999996
# greedy: timeout, coverage 0.950 (bound 1.000)
gvdx explore --map plans/plan-20.yaml --method greedy --start 19.950000000000003,48.95,-3.0381154105659114 --seed 326021158 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=576.0000000000001 --max-time 3096.8999999999996
# nearest: timeout, coverage 0.997 (bound 0.999)
gvdx explore --map plans/plan-21.yaml --method nearest --start 27.450000000000003,24.150000000000002,2.670990548592126 --seed 326022167 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=619.3333333333334 --max-time 3561.0
# greedy: timeout, coverage 0.987 (bound 0.999)
gvdx explore --map plans/plan-21.yaml --method greedy --start 27.450000000000003,24.150000000000002,2.670990548592126 --seed 326022167 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=619.3333333333334 --max-time 3561.0
# rrt: timeout, coverage 0.994 (bound 0.999)
gvdx explore --map plans/plan-21.yaml --method rrt --start 27.450000000000003,24.150000000000002,2.670990548592126 --seed 326022167 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=619.3333333333334 --max-time 3561.0
# nearest: timeout, coverage 0.945 (bound 0.999)
gvdx explore --map plans/plan-21.yaml --method nearest --start 27.450000000000003,24.150000000000002,2.670990548592126 --seed 326022167 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=619.3333333333334 --max-time 3561.0
# greedy: timeout, coverage 0.909 (bound 0.999)
gvdx explore --map plans/plan-21.yaml --method greedy --start 27.450000000000003,24.150000000000002,2.670990548592126 --seed 326022167 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=619.3333333333334 --max-time 3561.0
# mexplore: stuck, coverage 0.809 (bound 0.999)
gvdx explore --map plans/plan-21.yaml --method mexplore --start 27.450000000000003,24.150000000000002,2.670990548592126 --seed 326022167 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=619.3333333333334 --max-time 3561.0
# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-25.yaml --method nearest --start 31.85,1.75,-0.34320427285460475 --seed 326026203 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=404.0 --max-time 1909.8000000000002
# greedy: timeout, coverage 0.998 (bound 1.000)
gvdx explore --map plans/plan-25.yaml --method greedy --start 31.85,1.75,-0.34320427285460475 --seed 326026203 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=404.0 --max-time 1909.8000000000002
# greedy: timeout, coverage 0.931 (bound 1.000)
gvdx explore --map plans/plan-28.yaml --method greedy --start 7.65,11.950000000000001,-1.7931666325259294 --seed 326029230 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 868.5
# nearest: timeout, coverage 0.685 (bound 1.000)
gvdx explore --map plans/plan-29.yaml --method nearest --start 3.35,19.150000000000002,-2.726500380720512 --seed 326030239 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=796.3100525591345 --max-time 1545.03
# greedy: timeout, coverage 0.601 (bound 1.000)
gvdx explore --map plans/plan-29.yaml --method greedy --start 3.35,19.150000000000002,-2.726500380720512 --seed 326030239 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=796.3100525591345 --max-time 1545.03
# mexplore: finished, coverage 0.353 (bound 1.000)
gvdx explore --map plans/plan-29.yaml --method mexplore --start 3.35,19.150000000000002,-2.726500380720512 --seed 326030239 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=796.3100525591345 --max-time 1545.03
# rrt: timeout, coverage 0.531 (bound 1.000)
gvdx explore --map plans/plan-29.yaml --method rrt --start 3.35,19.150000000000002,-2.726500380720512 --seed 326030239 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=796.3100525591345 --max-time 1545.03
# greedy: timeout, coverage 0.918 (bound 0.987)
gvdx explore --map plans/plan-33.yaml --method greedy --start 12.15,2.45,0.612643043021285 --seed 326034275 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 814.5
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-34.yaml --method greedy --start 4.05,18.75,-0.9061907851473516 --seed 326035284 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=346.82982181878265 --max-time 1307.445
# greedy: timeout, coverage 0.924 (bound 0.993)
gvdx explore --map plans/plan-34.yaml --method greedy --start 4.05,18.75,-0.9061907851473516 --seed 326035284 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=352.1631551521161 --max-time 1307.445
# greedy: timeout, coverage 0.728 (bound 1.000)
gvdx explore --map plans/plan-35.yaml --method greedy --start 6.75,12.75,-2.7318108065126094 --seed 326036293 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=806.2708028904347 --max-time 1414.5
# rrt: timeout, coverage 0.922 (bound 1.000)
gvdx explore --map plans/plan-35.yaml --method rrt --start 6.75,12.75,-2.7318108065126094 --seed 326036293 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=806.2708028904347 --max-time 1414.5
# greedy: timeout, coverage 0.811 (bound 1.000)
gvdx explore --map plans/plan-35.yaml --method greedy --start 6.75,12.75,-2.7318108065126094 --seed 326036293 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=880.8034628059141 --max-time 1414.5
# rrt: finished, coverage 0.478 (bound 1.000)
gvdx explore --map plans/plan-35.yaml --method rrt --start 6.75,12.75,-2.7318108065126094 --seed 326036293 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=880.8034628059141 --max-time 1414.5
# mexplore: finished, coverage 0.718 (bound 0.997)
gvdx explore --map plans/plan-37.yaml --method mexplore --start 10.75,3.5500000000000003,-1.7757212427053686 --seed 326038311 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 795.3
# rrt: finished, coverage 0.895 (bound 0.997)
gvdx explore --map plans/plan-37.yaml --method rrt --start 10.75,3.5500000000000003,-1.7757212427053686 --seed 326038311 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 795.3
# mexplore: finished, coverage 0.613 (bound 0.995)
gvdx explore --map plans/plan-37.yaml --method mexplore --start 10.75,3.5500000000000003,-1.7757212427053686 --seed 326038311 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 795.3
# rrt: finished, coverage 0.851 (bound 0.995)
gvdx explore --map plans/plan-37.yaml --method rrt --start 10.75,3.5500000000000003,-1.7757212427053686 --seed 326038311 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 795.3
# greedy: stuck, coverage 0.984 (bound 1.000)
gvdx explore --map plans/plan-38.yaml --method greedy --start 45.85,7.8500000000000005,0.5511730051280348 --seed 326039320 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=608.6666666666666 --max-time 3417.0
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-39.yaml --method greedy --start 7.65,25.150000000000002,-1.2234169925077447 --seed 326040329 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=303.63049523663386 --max-time 1292.37
# greedy: timeout, coverage 0.860 (bound 0.946)
gvdx explore --map plans/plan-39.yaml --method greedy --start 7.65,25.150000000000002,-1.2234169925077447 --seed 326040329 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.66666666666663 --max-time 1292.37
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-42.yaml --method greedy --start 37.15,10.75,-2.3823504950072625 --seed 326043356 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=550.0 --max-time 3152.31
# greedy: timeout, coverage 0.953 (bound 1.000)
gvdx explore --map plans/plan-42.yaml --method greedy --start 37.15,10.75,-2.3823504950072625 --seed 326043356 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=550.0 --max-time 3152.31
# mexplore: stuck, coverage 0.567 (bound 1.000)
gvdx explore --map plans/plan-42.yaml --method mexplore --start 37.15,10.75,-2.3823504950072625 --seed 326043356 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=550.0 --max-time 3152.31
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-45.yaml --method greedy --start 15.65,11.350000000000001,2.7758816754692344 --seed 326046383 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=340.7039439401442 --max-time 1537.08
# greedy: timeout, coverage 0.545 (bound 0.588)
gvdx explore --map plans/plan-45.yaml --method greedy --start 15.65,11.350000000000001,2.7758816754692344 --seed 326046383 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=334.6666666666667 --max-time 1537.08
# mexplore: stuck, coverage 0.545 (bound 0.588)
gvdx explore --map plans/plan-45.yaml --method mexplore --start 15.65,11.350000000000001,2.7758816754692344 --seed 326046383 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=334.6666666666667 --max-time 1537.08
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-46.yaml --method greedy --start 12.55,6.550000000000001,1.2692186637332634 --seed 326047392 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=414.2301585277093 --max-time 907.4549999999999
# mexplore: timeout, coverage 0.918 (bound 1.000)
gvdx explore --map plans/plan-46.yaml --method mexplore --start 12.55,6.550000000000001,1.2692186637332634 --seed 326047392 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=414.2301585277093 --max-time 907.4549999999999
# rrt: timeout, coverage 0.901 (bound 1.000)
gvdx explore --map plans/plan-46.yaml --method rrt --start 12.55,6.550000000000001,1.2692186637332634 --seed 326047392 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=414.2301585277093 --max-time 907.4549999999999
# rrt: timeout, coverage 0.804 (bound 1.000)
gvdx explore --map plans/plan-46.yaml --method rrt --start 12.55,6.550000000000001,1.2692186637332634 --seed 326047392 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=442.2971619033016 --max-time 907.4549999999999
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-48.yaml --method greedy --start 5.15,2.0500000000000003,2.2052797309079946 --seed 326049410 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=416.4392975270329 --max-time 1000.05
# greedy: timeout, coverage 0.920 (bound 1.000)
gvdx explore --map plans/plan-48.yaml --method greedy --start 5.15,2.0500000000000003,2.2052797309079946 --seed 326049410 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=432.4392975270329 --max-time 1000.05
# rrt: timeout, coverage 0.913 (bound 1.000)
gvdx explore --map plans/plan-48.yaml --method rrt --start 5.15,2.0500000000000003,2.2052797309079946 --seed 326049410 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=432.4392975270329 --max-time 1000.05
# greedy: timeout, coverage 0.987 (bound 1.000)
gvdx explore --map plans/plan-50.yaml --method greedy --start 48.35,33.65,2.31917626160428 --seed 326051428 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=914.7771037930595 --max-time 3599.8199999999997
# rrt: timeout, coverage 0.838 (bound 1.000)
gvdx explore --map plans/plan-50.yaml --method rrt --start 48.35,33.65,2.31917626160428 --seed 326051428 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=914.7771037930595 --max-time 3599.8199999999997
# greedy: timeout, coverage 0.911 (bound 0.992)
gvdx explore --map plans/plan-50.yaml --method greedy --start 48.35,33.65,2.31917626160428 --seed 326051428 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=948.7493500861643 --max-time 3599.8199999999997
# rrt: timeout, coverage 0.782 (bound 0.992)
gvdx explore --map plans/plan-50.yaml --method rrt --start 48.35,33.65,2.31917626160428 --seed 326051428 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=948.7493500861643 --max-time 3599.8199999999997
# greedy: timeout, coverage 0.997 (bound 1.000)
gvdx explore --map plans/plan-51.yaml --method greedy --start 16.75,2.25,0.5312508902748072 --seed 326052437 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=421.33333333333337 --max-time 2017.905
# nearest: timeout, coverage 0.859 (bound 0.969)
gvdx explore --map plans/plan-51.yaml --method nearest --start 16.75,2.25,0.5312508902748072 --seed 326052437 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=421.33333333333337 --max-time 2017.905
# greedy: timeout, coverage 0.878 (bound 0.969)
gvdx explore --map plans/plan-51.yaml --method greedy --start 16.75,2.25,0.5312508902748072 --seed 326052437 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=421.33333333333337 --max-time 2017.905
# mexplore: stuck, coverage 0.418 (bound 0.969)
gvdx explore --map plans/plan-51.yaml --method mexplore --start 16.75,2.25,0.5312508902748072 --seed 326052437 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=421.33333333333337 --max-time 2017.905
# rrt: timeout, coverage 0.887 (bound 0.969)
gvdx explore --map plans/plan-51.yaml --method rrt --start 16.75,2.25,0.5312508902748072 --seed 326052437 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=421.33333333333337 --max-time 2017.905
# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-54.yaml --method nearest --start 22.25,16.650000000000002,-0.7186429867667345 --seed 326055464 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=605.5993744404783 --max-time 3304.275
# greedy: timeout, coverage 0.885 (bound 1.000)
gvdx explore --map plans/plan-54.yaml --method greedy --start 22.25,16.650000000000002,-0.7186429867667345 --seed 326055464 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=605.5993744404783 --max-time 3304.275
# mexplore: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-54.yaml --method mexplore --start 22.25,16.650000000000002,-0.7186429867667345 --seed 326055464 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=605.5993744404783 --max-time 3304.275
# rrt: timeout, coverage 0.968 (bound 1.000)
gvdx explore --map plans/plan-54.yaml --method rrt --start 22.25,16.650000000000002,-0.7186429867667345 --seed 326055464 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=605.5993744404783 --max-time 3304.275
# nearest: timeout, coverage 0.904 (bound 1.000)
gvdx explore --map plans/plan-54.yaml --method nearest --start 22.25,16.650000000000002,-0.7186429867667345 --seed 326055464 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=613.2758535243191 --max-time 3304.275
# greedy: timeout, coverage 0.834 (bound 1.000)
gvdx explore --map plans/plan-54.yaml --method greedy --start 22.25,16.650000000000002,-0.7186429867667345 --seed 326055464 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=613.2758535243191 --max-time 3304.275
# mexplore: stuck, coverage 0.901 (bound 1.000)
gvdx explore --map plans/plan-54.yaml --method mexplore --start 22.25,16.650000000000002,-0.7186429867667345 --seed 326055464 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=613.2758535243191 --max-time 3304.275
# rrt: timeout, coverage 0.934 (bound 1.000)
gvdx explore --map plans/plan-54.yaml --method rrt --start 22.25,16.650000000000002,-0.7186429867667345 --seed 326055464 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=613.2758535243191 --max-time 3304.275
# mexplore: stuck, coverage 0.864 (bound 1.000)
gvdx explore --map plans/plan-58.yaml --method mexplore --start 3.35,8.65,-1.3243151522952943 --seed 326059500 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 784.5
# mexplore: stuck, coverage 0.772 (bound 1.000)
gvdx explore --map plans/plan-58.yaml --method mexplore --start 3.35,8.65,-1.3243151522952943 --seed 326059500 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 784.5
# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-59.yaml --method nearest --start 2.25,25.85,-2.5803082167942453 --seed 326060509 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=390.66666666666663 --max-time 1862.52
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-59.yaml --method greedy --start 2.25,25.85,-2.5803082167942453 --seed 326060509 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=390.66666666666663 --max-time 1862.52
# greedy: timeout, coverage 0.947 (bound 1.000)
gvdx explore --map plans/plan-59.yaml --method greedy --start 2.25,25.85,-2.5803082167942453 --seed 326060509 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=390.66666666666663 --max-time 1862.52
# greedy: timeout, coverage 0.988 (bound 1.000)
gvdx explore --map plans/plan-61.yaml --method greedy --start 1.85,3.45,-2.1214343175888177 --seed 326062527 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=544.6666666666667 --max-time 3063.3
# nearest: timeout, coverage 0.941 (bound 0.998)
gvdx explore --map plans/plan-61.yaml --method nearest --start 1.85,3.45,-2.1214343175888177 --seed 326062527 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=544.6666666666667 --max-time 3063.3
# greedy: timeout, coverage 0.813 (bound 0.998)
gvdx explore --map plans/plan-61.yaml --method greedy --start 1.85,3.45,-2.1214343175888177 --seed 326062527 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=544.6666666666667 --max-time 3063.3
# mexplore: stuck, coverage 0.816 (bound 0.998)
gvdx explore --map plans/plan-61.yaml --method mexplore --start 1.85,3.45,-2.1214343175888177 --seed 326062527 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=544.6666666666667 --max-time 3063.3
# rrt: timeout, coverage 0.939 (bound 0.998)
gvdx explore --map plans/plan-61.yaml --method rrt --start 1.85,3.45,-2.1214343175888177 --seed 326062527 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=544.6666666666667 --max-time 3063.3
# greedy: timeout, coverage 0.904 (bound 1.000)
gvdx explore --map plans/plan-65.yaml --method greedy --start 2.85,24.150000000000002,0.5281953299746229 --seed 326066563 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=682.06979276366 --max-time 1212.0
# rrt: timeout, coverage 0.971 (bound 1.000)
gvdx explore --map plans/plan-65.yaml --method rrt --start 2.85,24.150000000000002,0.5281953299746229 --seed 326066563 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=682.06979276366 --max-time 1212.0
# greedy: timeout, coverage 0.823 (bound 0.980)
gvdx explore --map plans/plan-65.yaml --method greedy --start 2.85,24.150000000000002,0.5281953299746229 --seed 326066563 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=633.2806153076114 --max-time 1212.0
# rrt: timeout, coverage 0.782 (bound 0.980)
gvdx explore --map plans/plan-65.yaml --method rrt --start 2.85,24.150000000000002,0.5281953299746229 --seed 326066563 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=633.2806153076114 --max-time 1212.0
# greedy: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-66.yaml --method greedy --start 11.75,13.15,0.3947553585964849 --seed 326067572 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1244.49
# greedy: timeout, coverage 0.941 (bound 1.000)
gvdx explore --map plans/plan-66.yaml --method greedy --start 11.75,13.15,0.3947553585964849 --seed 326067572 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1244.49
# greedy: timeout, coverage 0.982 (bound 1.000)
gvdx explore --map plans/plan-68.yaml --method greedy --start 4.45,10.950000000000001,-1.7938009738841802 --seed 326069590 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=628.0 --max-time 3678.0
# rrt: finished, coverage 0.874 (bound 1.000)
gvdx explore --map plans/plan-70.yaml --method rrt --start 5.95,7.050000000000001,0.5873432207663445 --seed 326071608 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 807.0
# greedy: timeout, coverage 0.895 (bound 1.000)
gvdx explore --map plans/plan-71.yaml --method greedy --start 24.85,21.450000000000003,-1.933968880297961 --seed 326072617 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=544.4244344759724 --max-time 2007.7350000000001
# rrt: timeout, coverage 0.903 (bound 1.000)
gvdx explore --map plans/plan-71.yaml --method rrt --start 24.85,21.450000000000003,-1.933968880297961 --seed 326072617 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=544.4244344759724 --max-time 2007.7350000000001
# greedy: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-72.yaml --method greedy --start 45.550000000000004,6.65,-1.7314215025041482 --seed 326073626 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=917.6366517139501 --max-time 3056.775
# rrt: timeout, coverage 0.996 (bound 1.000)
gvdx explore --map plans/plan-72.yaml --method rrt --start 45.550000000000004,6.65,-1.7314215025041482 --seed 326073626 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=917.6366517139501 --max-time 3056.775
# nearest: timeout, coverage 0.942 (bound 0.990)
gvdx explore --map plans/plan-72.yaml --method nearest --start 45.550000000000004,6.65,-1.7314215025041482 --seed 326073626 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=941.932418923213 --max-time 3056.775
# greedy: timeout, coverage 0.715 (bound 0.990)
gvdx explore --map plans/plan-72.yaml --method greedy --start 45.550000000000004,6.65,-1.7314215025041482 --seed 326073626 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=941.932418923213 --max-time 3056.775
# mexplore: stuck, coverage 0.709 (bound 0.990)
gvdx explore --map plans/plan-72.yaml --method mexplore --start 45.550000000000004,6.65,-1.7314215025041482 --seed 326073626 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=941.932418923213 --max-time 3056.775
# greedy: timeout, coverage 0.930 (bound 0.957)
gvdx explore --map plans/plan-75.yaml --method greedy --start 4.8500000000000005,10.450000000000001,0.5995628844545964 --seed 326076653 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=483.1810964418361 --max-time 1073.295
# mexplore: stuck, coverage 0.366 (bound 0.957)
gvdx explore --map plans/plan-75.yaml --method mexplore --start 4.8500000000000005,10.450000000000001,0.5995628844545964 --seed 326076653 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=483.1810964418361 --max-time 1073.295
# rrt: timeout, coverage 0.934 (bound 0.957)
gvdx explore --map plans/plan-75.yaml --method rrt --start 4.8500000000000005,10.450000000000001,0.5995628844545964 --seed 326076653 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=483.1810964418361 --max-time 1073.295
# greedy: timeout, coverage 0.857 (bound 0.954)
gvdx explore --map plans/plan-75.yaml --method greedy --start 4.8500000000000005,10.450000000000001,0.5995628844545964 --seed 326076653 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=506.69581506759624 --max-time 1073.295
# rrt: timeout, coverage 0.824 (bound 0.954)
gvdx explore --map plans/plan-75.yaml --method rrt --start 4.8500000000000005,10.450000000000001,0.5995628844545964 --seed 326076653 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=506.69581506759624 --max-time 1073.295
# greedy: stuck, coverage 0.516 (bound 0.575)
gvdx explore --map plans/plan-76.yaml --method greedy --start 1.4500000000000002,14.850000000000001,0.32023722887164574 --seed 326077662 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1054.08
# mexplore: stuck, coverage 0.455 (bound 0.575)
gvdx explore --map plans/plan-76.yaml --method mexplore --start 1.4500000000000002,14.850000000000001,0.32023722887164574 --seed 326077662 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1054.08
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-79.yaml --method greedy --start 19.650000000000002,14.15,1.7688095609305474 --seed 326080689 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1342.98
# greedy: timeout, coverage 0.940 (bound 1.000)
gvdx explore --map plans/plan-79.yaml --method greedy --start 19.650000000000002,14.15,1.7688095609305474 --seed 326080689 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=321.2203461105341 --max-time 1342.98
# greedy: timeout, coverage 0.972 (bound 1.000)
gvdx explore --map plans/plan-80.yaml --method greedy --start 19.85,21.950000000000003,2.1959156268936386 --seed 326081698 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=599.3333333333334 --max-time 3383.0699999999997
# greedy: timeout, coverage 0.938 (bound 1.000)
gvdx explore --map plans/plan-80.yaml --method greedy --start 19.85,21.950000000000003,2.1959156268936386 --seed 326081698 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=599.3333333333334 --max-time 3383.0699999999997
# mexplore: stuck, coverage 0.910 (bound 1.000)
gvdx explore --map plans/plan-80.yaml --method mexplore --start 19.85,21.950000000000003,2.1959156268936386 --seed 326081698 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=599.3333333333334 --max-time 3383.0699999999997
# nearest: timeout, coverage 0.714 (bound 1.000)
gvdx explore --map plans/plan-81.yaml --method nearest --start 24.25,1.25,1.2039781301834598 --seed 326082707 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=1230.4894654563361 --max-time 1819.5
# greedy: timeout, coverage 0.527 (bound 1.000)
gvdx explore --map plans/plan-81.yaml --method greedy --start 24.25,1.25,1.2039781301834598 --seed 326082707 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=1230.4894654563361 --max-time 1819.5
# mexplore: timeout, coverage 0.509 (bound 1.000)
gvdx explore --map plans/plan-81.yaml --method mexplore --start 24.25,1.25,1.2039781301834598 --seed 326082707 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=1230.4894654563361 --max-time 1819.5
# rrt: finished, coverage 0.060 (bound 1.000)
gvdx explore --map plans/plan-81.yaml --method rrt --start 24.25,1.25,1.2039781301834598 --seed 326082707 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=1230.4894654563361 --max-time 1819.5
# nearest: timeout, coverage 0.584 (bound 0.803)
gvdx explore --map plans/plan-81.yaml --method nearest --start 24.25,1.25,1.2039781301834598 --seed 326082707 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=891.1154877602788 --max-time 1819.5
# greedy: timeout, coverage 0.621 (bound 0.803)
gvdx explore --map plans/plan-81.yaml --method greedy --start 24.25,1.25,1.2039781301834598 --seed 326082707 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=891.1154877602788 --max-time 1819.5
# mexplore: timeout, coverage 0.604 (bound 0.803)
gvdx explore --map plans/plan-81.yaml --method mexplore --start 24.25,1.25,1.2039781301834598 --seed 326082707 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=891.1154877602788 --max-time 1819.5
# rrt: timeout, coverage 0.449 (bound 0.803)
gvdx explore --map plans/plan-81.yaml --method rrt --start 24.25,1.25,1.2039781301834598 --seed 326082707 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=891.1154877602788 --max-time 1819.5
# mexplore: stuck, coverage 0.797 (bound 1.000)
gvdx explore --map plans/plan-82.yaml --method mexplore --start 2.45,7.8500000000000005,-2.9304427928505024 --seed 326083716 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 867.0
# greedy: stuck, coverage 0.935 (bound 1.000)
gvdx explore --map plans/plan-84.yaml --method greedy --start 0.9500000000000001,7.95,-0.556458833004077 --seed 326085734 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 916.6800000000001
# greedy: timeout, coverage 0.891 (bound 0.924)
gvdx explore --map plans/plan-87.yaml --method greedy --start 40.85,4.95,-0.37067030238349297 --seed 326088761 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=670.669456054736 --max-time 2143.5
# rrt: timeout, coverage 0.887 (bound 0.924)
gvdx explore --map plans/plan-87.yaml --method rrt --start 40.85,4.95,-0.37067030238349297 --seed 326088761 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=670.669456054736 --max-time 2143.5
# mexplore: stuck, coverage 0.223 (bound 0.301)
gvdx explore --map plans/plan-87.yaml --method mexplore --start 40.85,4.95,-0.37067030238349297 --seed 326088761 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=443.33333333333337 --max-time 2143.5
# greedy: timeout, coverage 0.591 (bound 0.602)
gvdx explore --map plans/plan-91.yaml --method greedy --start 20.450000000000003,58.550000000000004,-2.8680511980644594 --seed 326092797 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=985.912794088862 --max-time 5316.0
# rrt: timeout, coverage 0.565 (bound 0.602)
gvdx explore --map plans/plan-91.yaml --method rrt --start 20.450000000000003,58.550000000000004,-2.8680511980644594 --seed 326092797 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=985.912794088862 --max-time 5316.0
# nearest: timeout, coverage 0.497 (bound 0.531)
gvdx explore --map plans/plan-91.yaml --method nearest --start 20.450000000000003,58.550000000000004,-2.8680511980644594 --seed 326092797 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=785.790283299492 --max-time 5316.0
# greedy: timeout, coverage 0.486 (bound 0.531)
gvdx explore --map plans/plan-91.yaml --method greedy --start 20.450000000000003,58.550000000000004,-2.8680511980644594 --seed 326092797 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=785.790283299492 --max-time 5316.0
# mexplore: stuck, coverage 0.347 (bound 0.531)
gvdx explore --map plans/plan-91.yaml --method mexplore --start 20.450000000000003,58.550000000000004,-2.8680511980644594 --seed 326092797 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=785.790283299492 --max-time 5316.0
# greedy: stuck, coverage 0.551 (bound 0.603)
gvdx explore --map plans/plan-93.yaml --method greedy --start 8.450000000000001,22.85,-0.4675686256262348 --seed 326094815 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=374.0 --max-time 1779.57
# mexplore: stuck, coverage 0.480 (bound 0.603)
gvdx explore --map plans/plan-93.yaml --method mexplore --start 8.450000000000001,22.85,-0.4675686256262348 --seed 326094815 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=374.0 --max-time 1779.57
# nearest: timeout, coverage 0.891 (bound 0.933)
gvdx explore --map plans/plan-94.yaml --method nearest --start 22.55,14.75,2.3808896862344815 --seed 326095824 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=477.22847498308323 --max-time 1798.8
# greedy: timeout, coverage 0.848 (bound 0.933)
gvdx explore --map plans/plan-94.yaml --method greedy --start 22.55,14.75,2.3808896862344815 --seed 326095824 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=477.22847498308323 --max-time 1798.8
# rrt: timeout, coverage 0.923 (bound 0.933)
gvdx explore --map plans/plan-94.yaml --method rrt --start 22.55,14.75,2.3808896862344815 --seed 326095824 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=477.22847498308323 --max-time 1798.8
# nearest: stuck, coverage 0.478 (bound 0.583)
gvdx explore --map plans/plan-94.yaml --method nearest --start 22.55,14.75,2.3808896862344815 --seed 326095824 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=382.0 --max-time 1798.8
# greedy: timeout, coverage 0.514 (bound 0.583)
gvdx explore --map plans/plan-94.yaml --method greedy --start 22.55,14.75,2.3808896862344815 --seed 326095824 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=382.0 --max-time 1798.8
# mexplore: stuck, coverage 0.530 (bound 0.583)
gvdx explore --map plans/plan-94.yaml --method mexplore --start 22.55,14.75,2.3808896862344815 --seed 326095824 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=382.0 --max-time 1798.8
# rrt: timeout, coverage 0.524 (bound 0.583)
gvdx explore --map plans/plan-94.yaml --method rrt --start 22.55,14.75,2.3808896862344815 --seed 326095824 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=382.0 --max-time 1798.8
# nearest: timeout, coverage 0.993 (bound 1.000)
gvdx explore --map plans/plan-97.yaml --method nearest --start 2.95,12.65,2.1078921729597555 --seed 326098851 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=749.7151510513543 --max-time 1468.5
# greedy: timeout, coverage 0.642 (bound 1.000)
gvdx explore --map plans/plan-97.yaml --method greedy --start 2.95,12.65,2.1078921729597555 --seed 326098851 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=749.7151510513543 --max-time 1468.5
# rrt: timeout, coverage 0.746 (bound 1.000)
gvdx explore --map plans/plan-97.yaml --method rrt --start 2.95,12.65,2.1078921729597555 --seed 326098851 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=749.7151510513543 --max-time 1468.5
# greedy: timeout, coverage 0.861 (bound 1.000)
gvdx explore --map plans/plan-97.yaml --method greedy --start 2.95,12.65,2.1078921729597555 --seed 326098851 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=787.0877340533829 --max-time 1468.5
# rrt: timeout, coverage 0.683 (bound 1.000)
gvdx explore --map plans/plan-97.yaml --method rrt --start 2.95,12.65,2.1078921729597555 --seed 326098851 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=787.0877340533829 --max-time 1468.5
# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-100.yaml --method nearest --start 10.450000000000001,17.95,2.895853170190696 --seed 326101878 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=459.6386241091811 --max-time 1519.425
# greedy: timeout, coverage 0.942 (bound 1.000)
gvdx explore --map plans/plan-100.yaml --method greedy --start 10.450000000000001,17.95,2.895853170190696 --seed 326101878 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=459.6386241091811 --max-time 1519.425
# mexplore: stuck, coverage 0.217 (bound 1.000)
gvdx explore --map plans/plan-100.yaml --method mexplore --start 10.450000000000001,17.95,2.895853170190696 --seed 326101878 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=459.6386241091811 --max-time 1519.425
# rrt: timeout, coverage 0.987 (bound 1.000)
gvdx explore --map plans/plan-100.yaml --method rrt --start 10.450000000000001,17.95,2.895853170190696 --seed 326101878 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=459.6386241091811 --max-time 1519.425
# nearest: timeout, coverage 0.885 (bound 0.985)
gvdx explore --map plans/plan-100.yaml --method nearest --start 10.450000000000001,17.95,2.895853170190696 --seed 326101878 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=445.01120711121115 --max-time 1519.425
# greedy: timeout, coverage 0.652 (bound 0.985)
gvdx explore --map plans/plan-100.yaml --method greedy --start 10.450000000000001,17.95,2.895853170190696 --seed 326101878 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=445.01120711121115 --max-time 1519.425
# mexplore: timeout, coverage 0.880 (bound 0.985)
gvdx explore --map plans/plan-100.yaml --method mexplore --start 10.450000000000001,17.95,2.895853170190696 --seed 326101878 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=445.01120711121115 --max-time 1519.425
# rrt: timeout, coverage 0.820 (bound 0.985)
gvdx explore --map plans/plan-100.yaml --method rrt --start 10.450000000000001,17.95,2.895853170190696 --seed 326101878 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=445.01120711121115 --max-time 1519.425
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-103.yaml --method greedy --start 2.6500000000000004,48.050000000000004,-0.20579176856601888 --seed 326104905 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=633.3333333333334 --max-time 3771.96
# mexplore: stuck, coverage 0.686 (bound 0.780)
gvdx explore --map plans/plan-107.yaml --method mexplore --start 7.75,10.450000000000001,-1.01351583281799 --seed 326108941 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 908.7
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-108.yaml --method greedy --start 5.8500000000000005,13.25,-3.060849539560473 --seed 326109950 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1175.1
# greedy: timeout, coverage 0.941 (bound 1.000)
gvdx explore --map plans/plan-108.yaml --method greedy --start 5.8500000000000005,13.25,-3.060849539560473 --seed 326109950 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1175.1
# greedy: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-110.yaml --method greedy --start 0.9500000000000001,6.15,1.060421617763927 --seed 326111968 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=332.3167867376494 --max-time 908.88
# rrt: timeout, coverage 0.893 (bound 1.000)
gvdx explore --map plans/plan-110.yaml --method rrt --start 0.9500000000000001,6.15,1.060421617763927 --seed 326111968 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=332.3167867376494 --max-time 908.88
# greedy: timeout, coverage 0.819 (bound 1.000)
gvdx explore --map plans/plan-110.yaml --method greedy --start 0.9500000000000001,6.15,1.060421617763927 --seed 326111968 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=350.0128906558394 --max-time 908.88
# rrt: timeout, coverage 0.826 (bound 1.000)
gvdx explore --map plans/plan-110.yaml --method rrt --start 0.9500000000000001,6.15,1.060421617763927 --seed 326111968 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=350.0128906558394 --max-time 908.88
# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-112.yaml --method nearest --start 8.05,3.25,-0.05495343118596896 --seed 326113986 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=428.2267914384533 --max-time 1410.48
# greedy: timeout, coverage 0.992 (bound 1.000)
gvdx explore --map plans/plan-112.yaml --method greedy --start 8.05,3.25,-0.05495343118596896 --seed 326113986 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=428.2267914384533 --max-time 1410.48
# greedy: timeout, coverage 0.927 (bound 1.000)
gvdx explore --map plans/plan-112.yaml --method greedy --start 8.05,3.25,-0.05495343118596896 --seed 326113986 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=435.12222193879137 --max-time 1410.48
# greedy: stuck, coverage 0.927 (bound 1.000)
gvdx explore --map plans/plan-116.yaml --method greedy --start 11.55,5.3500000000000005,2.8530335794849346 --seed 326118022 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1032.2849999999999
# mexplore: stuck, coverage 0.932 (bound 1.000)
gvdx explore --map plans/plan-116.yaml --method mexplore --start 11.55,5.3500000000000005,2.8530335794849346 --seed 326118022 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1032.2849999999999
# greedy: timeout, coverage 0.897 (bound 1.000)
gvdx explore --map plans/plan-119.yaml --method greedy --start 12.450000000000001,13.05,-2.4048847086193965 --seed 326121049 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=768.1760458079463 --max-time 1140.93
# rrt: timeout, coverage 0.632 (bound 1.000)
gvdx explore --map plans/plan-119.yaml --method rrt --start 12.450000000000001,13.05,-2.4048847086193965 --seed 326121049 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=768.1760458079463 --max-time 1140.93
# greedy: timeout, coverage 0.795 (bound 1.000)
gvdx explore --map plans/plan-119.yaml --method greedy --start 12.450000000000001,13.05,-2.4048847086193965 --seed 326121049 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=801.927657139925 --max-time 1140.93
# rrt: timeout, coverage 0.570 (bound 1.000)
gvdx explore --map plans/plan-119.yaml --method rrt --start 12.450000000000001,13.05,-2.4048847086193965 --seed 326121049 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=801.927657139925 --max-time 1140.93
# greedy: timeout, coverage 0.971 (bound 1.000)
gvdx explore --map plans/plan-124.yaml --method greedy --start 1.6500000000000001,2.85,-0.4648374914530127 --seed 326126094 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=513.4768636511005 --max-time 1068.42
# rrt: finished, coverage 0.515 (bound 1.000)
gvdx explore --map plans/plan-124.yaml --method rrt --start 1.6500000000000001,2.85,-0.4648374914530127 --seed 326126094 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=513.4768636511005 --max-time 1068.42
# greedy: timeout, coverage 0.886 (bound 0.999)
gvdx explore --map plans/plan-124.yaml --method greedy --start 1.6500000000000001,2.85,-0.4648374914530127 --seed 326126094 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=531.4294851098568 --max-time 1068.42
# rrt: finished, coverage 0.467 (bound 0.999)
gvdx explore --map plans/plan-124.yaml --method rrt --start 1.6500000000000001,2.85,-0.4648374914530127 --seed 326126094 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=531.4294851098568 --max-time 1068.42
# greedy: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-128.yaml --method greedy --start 32.050000000000004,11.15,1.69023406057077 --seed 326130130 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=430.92457890127116 --max-time 1988.61
# greedy: timeout, coverage 0.930 (bound 0.999)
gvdx explore --map plans/plan-128.yaml --method greedy --start 32.050000000000004,11.15,1.69023406057077 --seed 326130130 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=436.7154399019476 --max-time 1988.61
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-129.yaml --method greedy --start 8.25,15.05,-2.173438811794085 --seed 326131139 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=320.3722941514394 --max-time 1212.54
# greedy: timeout, coverage 0.943 (bound 1.000)
gvdx explore --map plans/plan-129.yaml --method greedy --start 8.25,15.05,-2.173438811794085 --seed 326131139 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=324.9245789012702 --max-time 1212.54
# greedy: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-130.yaml --method greedy --start 7.15,22.55,1.414251997697777 --seed 326132148 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=416.723568774494 --max-time 1739.25
# greedy: timeout, coverage 0.801 (bound 0.850)
gvdx explore --map plans/plan-130.yaml --method greedy --start 7.15,22.55,1.414251997697777 --seed 326132148 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=370.0 --max-time 1739.25
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-131.yaml --method greedy --start 15.25,3.95,1.526858213094835 --seed 326133157 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1181.4
# greedy: timeout, coverage 0.945 (bound 1.000)
gvdx explore --map plans/plan-131.yaml --method greedy --start 15.25,3.95,1.526858213094835 --seed 326133157 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1181.4
# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-132.yaml --method nearest --start 21.55,40.85,1.2683098708100955 --seed 326134166 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=1369.871572024955 --max-time 4020.0
# greedy: timeout, coverage 0.908 (bound 1.000)
gvdx explore --map plans/plan-132.yaml --method greedy --start 21.55,40.85,1.2683098708100955 --seed 326134166 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=1369.871572024955 --max-time 4020.0
# rrt: timeout, coverage 0.869 (bound 1.000)
gvdx explore --map plans/plan-132.yaml --method rrt --start 21.55,40.85,1.2683098708100955 --seed 326134166 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=1369.871572024955 --max-time 4020.0
# nearest: timeout, coverage 0.645 (bound 0.693)
gvdx explore --map plans/plan-132.yaml --method nearest --start 21.55,40.85,1.2683098708100955 --seed 326134166 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=994.0630585851482 --max-time 4020.0
# greedy: stuck, coverage 0.454 (bound 0.693)
gvdx explore --map plans/plan-132.yaml --method greedy --start 21.55,40.85,1.2683098708100955 --seed 326134166 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=994.0630585851482 --max-time 4020.0
# mexplore: timeout, coverage 0.627 (bound 0.693)
gvdx explore --map plans/plan-132.yaml --method mexplore --start 21.55,40.85,1.2683098708100955 --seed 326134166 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=994.0630585851482 --max-time 4020.0
# rrt: timeout, coverage 0.546 (bound 0.693)
gvdx explore --map plans/plan-132.yaml --method rrt --start 21.55,40.85,1.2683098708100955 --seed 326134166 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=994.0630585851482 --max-time 4020.0
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-133.yaml --method greedy --start 5.8500000000000005,10.65,-1.3710145261138715 --seed 326135175 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=443.97840277043383 --max-time 1376.415
# greedy: timeout, coverage 0.866 (bound 0.929)
gvdx explore --map plans/plan-133.yaml --method greedy --start 5.8500000000000005,10.65,-1.3710145261138715 --seed 326135175 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=416.4278015652301 --max-time 1376.415
# nearest: timeout, coverage 0.993 (bound 1.000)
gvdx explore --map plans/plan-134.yaml --method nearest --start 8.25,4.05,0.0925917253770514 --seed 326136184 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=310.50966799187984 --max-time 1239.4499999999998
# rrt: timeout, coverage 0.935 (bound 1.000)
gvdx explore --map plans/plan-134.yaml --method rrt --start 8.25,4.05,0.0925917253770514 --seed 326136184 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=310.50966799187984 --max-time 1239.4499999999998
# nearest: timeout, coverage 0.898 (bound 0.993)
gvdx explore --map plans/plan-134.yaml --method nearest --start 8.25,4.05,0.0925917253770514 --seed 326136184 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=321.2433380341389 --max-time 1239.4499999999998
# greedy: timeout, coverage 0.861 (bound 0.993)
gvdx explore --map plans/plan-134.yaml --method greedy --start 8.25,4.05,0.0925917253770514 --seed 326136184 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=321.2433380341389 --max-time 1239.4499999999998
# mexplore: stuck, coverage 0.819 (bound 0.993)
gvdx explore --map plans/plan-134.yaml --method mexplore --start 8.25,4.05,0.0925917253770514 --seed 326136184 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=321.2433380341389 --max-time 1239.4499999999998
# rrt: timeout, coverage 0.845 (bound 0.993)
gvdx explore --map plans/plan-134.yaml --method rrt --start 8.25,4.05,0.0925917253770514 --seed 326136184 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=321.2433380341389 --max-time 1239.4499999999998
# greedy: timeout, coverage 0.993 (bound 0.998)
gvdx explore --map plans/plan-137.yaml --method greedy --start 3.35,16.75,-0.2163333909705809 --seed 326139211 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1299.8400000000001
# mexplore: stuck, coverage 0.625 (bound 0.998)
gvdx explore --map plans/plan-137.yaml --method mexplore --start 3.35,16.75,-0.2163333909705809 --seed 326139211 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1299.8400000000001
# rrt: finished, coverage 0.983 (bound 0.998)
gvdx explore --map plans/plan-137.yaml --method rrt --start 3.35,16.75,-0.2163333909705809 --seed 326139211 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1299.8400000000001
# greedy: timeout, coverage 0.933 (bound 0.998)
gvdx explore --map plans/plan-137.yaml --method greedy --start 3.35,16.75,-0.2163333909705809 --seed 326139211 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1299.8400000000001
# rrt: finished, coverage 0.929 (bound 0.998)
gvdx explore --map plans/plan-137.yaml --method rrt --start 3.35,16.75,-0.2163333909705809 --seed 326139211 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1299.8400000000001
# greedy: timeout, coverage 0.995 (bound 1.000)
gvdx explore --map plans/plan-140.yaml --method greedy --start 33.050000000000004,31.450000000000003,1.78922940828709 --seed 326142238 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=521.3333333333334 --max-time 2864.175
# nearest: timeout, coverage 0.938 (bound 0.998)
gvdx explore --map plans/plan-140.yaml --method nearest --start 33.050000000000004,31.450000000000003,1.78922940828709 --seed 326142238 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=521.3333333333334 --max-time 2864.175
# greedy: timeout, coverage 0.936 (bound 0.998)
gvdx explore --map plans/plan-140.yaml --method greedy --start 33.050000000000004,31.450000000000003,1.78922940828709 --seed 326142238 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=521.3333333333334 --max-time 2864.175
# rrt: timeout, coverage 0.936 (bound 0.998)
gvdx explore --map plans/plan-140.yaml --method rrt --start 33.050000000000004,31.450000000000003,1.78922940828709 --seed 326142238 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=521.3333333333334 --max-time 2864.175
# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-142.yaml --method nearest --start 29.05,12.65,0.5166853717478208 --seed 326144256 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=706.733092341077 --max-time 3682.9500000000003
# greedy: timeout, coverage 0.926 (bound 1.000)
gvdx explore --map plans/plan-142.yaml --method greedy --start 29.05,12.65,0.5166853717478208 --seed 326144256 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=706.733092341077 --max-time 3682.9500000000003
# rrt: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-142.yaml --method rrt --start 29.05,12.65,0.5166853717478208 --seed 326144256 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=706.733092341077 --max-time 3682.9500000000003
# nearest: timeout, coverage 0.945 (bound 1.000)
gvdx explore --map plans/plan-142.yaml --method nearest --start 29.05,12.65,0.5166853717478208 --seed 326144256 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=720.8197205510169 --max-time 3682.9500000000003
# greedy: timeout, coverage 0.871 (bound 1.000)
gvdx explore --map plans/plan-142.yaml --method greedy --start 29.05,12.65,0.5166853717478208 --seed 326144256 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=720.8197205510169 --max-time 3682.9500000000003
# rrt: timeout, coverage 0.943 (bound 1.000)
gvdx explore --map plans/plan-142.yaml --method rrt --start 29.05,12.65,0.5166853717478208 --seed 326144256 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=720.8197205510169 --max-time 3682.9500000000003
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-146.yaml --method greedy --start 24.55,15.05,0.20124253981079665 --seed 326148292 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=513.7577678093052 --max-time 1459.32
# greedy: timeout, coverage 0.933 (bound 1.000)
gvdx explore --map plans/plan-146.yaml --method greedy --start 24.55,15.05,0.20124253981079665 --seed 326148292 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=522.2152954766487 --max-time 1459.32
# greedy: timeout, coverage 0.991 (bound 1.000)
gvdx explore --map plans/plan-148.yaml --method greedy --start 34.95,2.35,-1.269054998141341 --seed 326150310 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=735.7070221788052 --max-time 2460.6
# rrt: timeout, coverage 0.918 (bound 1.000)
gvdx explore --map plans/plan-148.yaml --method rrt --start 34.95,2.35,-1.269054998141341 --seed 326150310 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=735.7070221788052 --max-time 2460.6
# greedy: timeout, coverage 0.760 (bound 0.823)
gvdx explore --map plans/plan-148.yaml --method greedy --start 34.95,2.35,-1.269054998141341 --seed 326150310 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=530.4833089790216 --max-time 2460.6
# rrt: timeout, coverage 0.758 (bound 0.823)
gvdx explore --map plans/plan-148.yaml --method rrt --start 34.95,2.35,-1.269054998141341 --seed 326150310 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=530.4833089790216 --max-time 2460.6
# nearest: timeout, coverage 0.978 (bound 1.000)
gvdx explore --map plans/plan-150.yaml --method nearest --start 24.35,14.25,1.5149403390458245 --seed 326152328 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=820.2870606355323 --max-time 1488.42
# greedy: timeout, coverage 0.965 (bound 1.000)
gvdx explore --map plans/plan-150.yaml --method greedy --start 24.35,14.25,1.5149403390458245 --seed 326152328 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=820.2870606355323 --max-time 1488.42
# mexplore: finished, coverage 0.652 (bound 1.000)
gvdx explore --map plans/plan-150.yaml --method mexplore --start 24.35,14.25,1.5149403390458245 --seed 326152328 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=820.2870606355323 --max-time 1488.42
# rrt: finished, coverage 0.694 (bound 1.000)
gvdx explore --map plans/plan-150.yaml --method rrt --start 24.35,14.25,1.5149403390458245 --seed 326152328 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=820.2870606355323 --max-time 1488.42
# mexplore: stuck, coverage 0.538 (bound 0.990)
gvdx explore --map plans/plan-151.yaml --method mexplore --start 11.05,19.450000000000003,-0.5454685289175512 --seed 326153337 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1338.225
# nearest: timeout, coverage 0.902 (bound 1.000)
gvdx explore --map plans/plan-152.yaml --method nearest --start 3.95,15.25,-0.837336975384003 --seed 326154346 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=719.5567576825279 --max-time 1111.68
# greedy: timeout, coverage 0.662 (bound 1.000)
gvdx explore --map plans/plan-152.yaml --method greedy --start 3.95,15.25,-0.837336975384003 --seed 326154346 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=719.5567576825279 --max-time 1111.68
# mexplore: timeout, coverage 0.558 (bound 1.000)
gvdx explore --map plans/plan-152.yaml --method mexplore --start 3.95,15.25,-0.837336975384003 --seed 326154346 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=719.5567576825279 --max-time 1111.68
# rrt: timeout, coverage 0.557 (bound 1.000)
gvdx explore --map plans/plan-152.yaml --method rrt --start 3.95,15.25,-0.837336975384003 --seed 326154346 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=719.5567576825279 --max-time 1111.68
# nearest: timeout, coverage 0.787 (bound 1.000)
gvdx explore --map plans/plan-152.yaml --method nearest --start 3.95,15.25,-0.837336975384003 --seed 326154346 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=763.7103892680586 --max-time 1111.68
# greedy: timeout, coverage 0.681 (bound 1.000)
gvdx explore --map plans/plan-152.yaml --method greedy --start 3.95,15.25,-0.837336975384003 --seed 326154346 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=763.7103892680586 --max-time 1111.68
# mexplore: stuck, coverage 0.421 (bound 1.000)
gvdx explore --map plans/plan-152.yaml --method mexplore --start 3.95,15.25,-0.837336975384003 --seed 326154346 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=763.7103892680586 --max-time 1111.68
# rrt: timeout, coverage 0.503 (bound 1.000)
gvdx explore --map plans/plan-152.yaml --method rrt --start 3.95,15.25,-0.837336975384003 --seed 326154346 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=763.7103892680586 --max-time 1111.68
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-153.yaml --method greedy --start 9.65,12.55,2.5484490187588618 --seed 326155355 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=301.1337179005926 --max-time 1148.5500000000002
# greedy: timeout, coverage 0.942 (bound 1.000)
gvdx explore --map plans/plan-153.yaml --method greedy --start 9.65,12.55,2.5484490187588618 --seed 326155355 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=308.58143315076194 --max-time 1148.5500000000002
# greedy: timeout, coverage 0.902 (bound 0.908)
gvdx explore --map plans/plan-154.yaml --method greedy --start 5.65,9.950000000000001,-1.6439090493598811 --seed 326156364 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=339.7333811916678 --max-time 1475.085
# greedy: timeout, coverage 0.849 (bound 0.908)
gvdx explore --map plans/plan-154.yaml --method greedy --start 5.65,9.950000000000001,-1.6439090493598811 --seed 326156364 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=342.07652694217546 --max-time 1475.085
# mexplore: stuck, coverage 0.580 (bound 1.000)
gvdx explore --map plans/plan-155.yaml --method mexplore --start 13.55,2.35,0.1832108497189373 --seed 326157373 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 835.5
# mexplore: stuck, coverage 0.516 (bound 1.000)
gvdx explore --map plans/plan-155.yaml --method mexplore --start 13.55,2.35,0.1832108497189373 --seed 326157373 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 835.5
# greedy: timeout, coverage 0.858 (bound 0.939)
gvdx explore --map plans/plan-157.yaml --method greedy --start 5.95,28.650000000000002,-1.8032066317707829 --seed 326159391 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=356.6206828194602 --max-time 1456.17
# mexplore: stuck, coverage 0.847 (bound 0.939)
gvdx explore --map plans/plan-157.yaml --method mexplore --start 5.95,28.650000000000002,-1.8032066317707829 --seed 326159391 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=356.6206828194602 --max-time 1456.17
# mexplore: stuck, coverage 0.423 (bound 1.000)
gvdx explore --map plans/plan-158.yaml --method mexplore --start 8.950000000000001,6.75,2.005764526179221 --seed 326160400 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=362.9164500287241 --max-time 883.5
# rrt: timeout, coverage 0.887 (bound 1.000)
gvdx explore --map plans/plan-158.yaml --method rrt --start 8.950000000000001,6.75,2.005764526179221 --seed 326160400 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=373.2595957792319 --max-time 883.5
# greedy: timeout, coverage 0.998 (bound 1.000)
gvdx explore --map plans/plan-160.yaml --method greedy --start 8.15,11.75,1.0067117387375246 --seed 326162418 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=407.5161133197991 --max-time 1036.5900000000001
# rrt: timeout, coverage 0.840 (bound 1.000)
gvdx explore --map plans/plan-160.yaml --method rrt --start 8.15,11.75,1.0067117387375246 --seed 326162418 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=407.5161133197991 --max-time 1036.5900000000001
# greedy: timeout, coverage 0.991 (bound 1.000)
gvdx explore --map plans/plan-162.yaml --method greedy --start 9.55,3.1500000000000004,-0.39399164295927314 --seed 326164436 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=427.4687347785556 --max-time 955.2
# greedy: timeout, coverage 0.892 (bound 0.999)
gvdx explore --map plans/plan-162.yaml --method greedy --start 9.55,3.1500000000000004,-0.39399164295927314 --seed 326164436 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=448.47854719573064 --max-time 955.2
# mexplore: stuck, coverage 0.805 (bound 0.999)
gvdx explore --map plans/plan-162.yaml --method mexplore --start 9.55,3.1500000000000004,-0.39399164295927314 --seed 326164436 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=448.47854719573064 --max-time 955.2
# nearest: timeout, coverage 0.949 (bound 1.000)
gvdx explore --map plans/plan-163.yaml --method nearest --start 5.050000000000001,7.45,-1.8659893206565137 --seed 326165445 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=543.9702738978843 --max-time 1120.56
# greedy: timeout, coverage 0.937 (bound 1.000)
gvdx explore --map plans/plan-163.yaml --method greedy --start 5.050000000000001,7.45,-1.8659893206565137 --seed 326165445 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=543.9702738978843 --max-time 1120.56
# mexplore: stuck, coverage 0.795 (bound 1.000)
gvdx explore --map plans/plan-163.yaml --method mexplore --start 5.050000000000001,7.45,-1.8659893206565137 --seed 326165445 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=543.9702738978843 --max-time 1120.56
# rrt: timeout, coverage 0.837 (bound 1.000)
gvdx explore --map plans/plan-163.yaml --method rrt --start 5.050000000000001,7.45,-1.8659893206565137 --seed 326165445 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=543.9702738978843 --max-time 1120.56
# nearest: timeout, coverage 0.658 (bound 0.731)
gvdx explore --map plans/plan-163.yaml --method nearest --start 5.050000000000001,7.45,-1.8659893206565137 --seed 326165445 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=489.15334273494307 --max-time 1120.56
# greedy: timeout, coverage 0.640 (bound 0.731)
gvdx explore --map plans/plan-163.yaml --method greedy --start 5.050000000000001,7.45,-1.8659893206565137 --seed 326165445 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=489.15334273494307 --max-time 1120.56
# rrt: timeout, coverage 0.372 (bound 0.731)
gvdx explore --map plans/plan-163.yaml --method rrt --start 5.050000000000001,7.45,-1.8659893206565137 --seed 326165445 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=489.15334273494307 --max-time 1120.56
# greedy: timeout, coverage 0.918 (bound 1.000)
gvdx explore --map plans/plan-164.yaml --method greedy --start 36.85,34.550000000000004,3.077903019966813 --seed 326166454 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=1080.0123129546505 --max-time 4362.48
# mexplore: stuck, coverage 0.652 (bound 1.000)
gvdx explore --map plans/plan-164.yaml --method mexplore --start 36.85,34.550000000000004,3.077903019966813 --seed 326166454 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=1080.0123129546505 --max-time 4362.48
# rrt: timeout, coverage 0.943 (bound 1.000)
gvdx explore --map plans/plan-164.yaml --method rrt --start 36.85,34.550000000000004,3.077903019966813 --seed 326166454 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=1080.0123129546505 --max-time 4362.48
# nearest: stuck, coverage 0.566 (bound 0.788)
gvdx explore --map plans/plan-164.yaml --method nearest --start 36.85,34.550000000000004,3.077903019966813 --seed 326166454 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=856.8427124746103 --max-time 4362.48
# greedy: timeout, coverage 0.590 (bound 0.788)
gvdx explore --map plans/plan-164.yaml --method greedy --start 36.85,34.550000000000004,3.077903019966813 --seed 326166454 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=856.8427124746103 --max-time 4362.48
# mexplore: stuck, coverage 0.483 (bound 0.788)
gvdx explore --map plans/plan-164.yaml --method mexplore --start 36.85,34.550000000000004,3.077903019966813 --seed 326166454 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=856.8427124746103 --max-time 4362.48
# rrt: timeout, coverage 0.679 (bound 0.788)
gvdx explore --map plans/plan-164.yaml --method rrt --start 36.85,34.550000000000004,3.077903019966813 --seed 326166454 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=856.8427124746103 --max-time 4362.48
# greedy: stuck, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-169.yaml --method greedy --start 11.950000000000001,1.6500000000000001,0.3371470130388414 --seed 326171499 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=315.3333333333333 --max-time 1368.6
# nearest: stuck, coverage 0.979 (bound 1.000)
gvdx explore --map plans/plan-169.yaml --method nearest --start 11.950000000000001,1.6500000000000001,0.3371470130388414 --seed 326171499 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=315.3333333333333 --max-time 1368.6
# greedy: stuck, coverage 0.978 (bound 1.000)
gvdx explore --map plans/plan-169.yaml --method greedy --start 11.950000000000001,1.6500000000000001,0.3371470130388414 --seed 326171499 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=315.3333333333333 --max-time 1368.6
# nearest: timeout, coverage 0.988 (bound 1.000)
gvdx explore --map plans/plan-170.yaml --method nearest --start 3.35,5.65,-0.056545560453004295 --seed 326172508 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=319.5357381541471 --max-time 1095.0
# greedy: timeout, coverage 0.937 (bound 1.000)
gvdx explore --map plans/plan-171.yaml --method greedy --start 3.25,10.15,-2.090458452752097 --seed 326173517 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=304.6240499087161 --max-time 1261.56
# greedy: timeout, coverage 0.998 (bound 1.000)
gvdx explore --map plans/plan-172.yaml --method greedy --start 27.55,32.75,2.8524982088381883 --seed 326174526 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=579.3333333333334 --max-time 3248.7
# greedy: timeout, coverage 0.953 (bound 1.000)
gvdx explore --map plans/plan-172.yaml --method greedy --start 27.55,32.75,2.8524982088381883 --seed 326174526 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=579.3333333333334 --max-time 3248.7
# mexplore: stuck, coverage 0.881 (bound 1.000)
gvdx explore --map plans/plan-172.yaml --method mexplore --start 27.55,32.75,2.8524982088381883 --seed 326174526 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=579.3333333333334 --max-time 3248.7
# greedy: timeout, coverage 0.967 (bound 1.000)
gvdx explore --map plans/plan-173.yaml --method greedy --start 4.05,35.95,-0.36749165905982384 --seed 326175535 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=707.3333333333334 --max-time 4749.0
# rrt: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-173.yaml --method rrt --start 4.05,35.95,-0.36749165905982384 --seed 326175535 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=707.3333333333334 --max-time 4749.0
# nearest: timeout, coverage 0.944 (bound 1.000)
gvdx explore --map plans/plan-173.yaml --method nearest --start 4.05,35.95,-0.36749165905982384 --seed 326175535 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=707.3333333333334 --max-time 4749.0
# greedy: timeout, coverage 0.912 (bound 1.000)
gvdx explore --map plans/plan-173.yaml --method greedy --start 4.05,35.95,-0.36749165905982384 --seed 326175535 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=707.3333333333334 --max-time 4749.0
# rrt: timeout, coverage 0.942 (bound 1.000)
gvdx explore --map plans/plan-173.yaml --method rrt --start 4.05,35.95,-0.36749165905982384 --seed 326175535 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=707.3333333333334 --max-time 4749.0
