# greedy: timeout, coverage 0.847 (bound 1.000)
gvdx explore --map plans/plan-3.yaml --method greedy --start 4.65,1.25,-2.963736966751955 --seed 1003030 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1005.6
# rrt: timeout, coverage 0.942 (bound 1.000)
gvdx explore --map plans/plan-3.yaml --method rrt --start 4.65,1.25,-2.963736966751955 --seed 1003030 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1005.6
# greedy: timeout, coverage 0.577 (bound 0.650)
gvdx explore --map plans/plan-3.yaml --method greedy --start 4.65,1.25,-2.963736966751955 --seed 1003030 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1005.6
# nearest: timeout, coverage 0.916 (bound 0.970)
gvdx explore --map plans/plan-6.yaml --method nearest --start 26.650000000000002,3.85,-2.0106369850295263 --seed 1006057 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=378.6666666666667 --max-time 1806.0
# greedy: timeout, coverage 0.862 (bound 0.970)
gvdx explore --map plans/plan-6.yaml --method greedy --start 26.650000000000002,3.85,-2.0106369850295263 --seed 1006057 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=378.6666666666667 --max-time 1806.0
# rrt: timeout, coverage 0.652 (bound 0.970)
gvdx explore --map plans/plan-6.yaml --method rrt --start 26.650000000000002,3.85,-2.0106369850295263 --seed 1006057 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=378.6666666666667 --max-time 1806.0
# nearest: timeout, coverage 0.436 (bound 0.481)
gvdx explore --map plans/plan-6.yaml --method nearest --start 26.650000000000002,3.85,-2.0106369850295263 --seed 1006057 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=378.6666666666667 --max-time 1806.0
# greedy: timeout, coverage 0.434 (bound 0.481)
gvdx explore --map plans/plan-6.yaml --method greedy --start 26.650000000000002,3.85,-2.0106369850295263 --seed 1006057 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=378.6666666666667 --max-time 1806.0
# rrt: timeout, coverage 0.435 (bound 0.481)
gvdx explore --map plans/plan-6.yaml --method rrt --start 26.650000000000002,3.85,-2.0106369850295263 --seed 1006057 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=378.6666666666667 --max-time 1806.0
# greedy: timeout, coverage 0.958 (bound 1.000)
gvdx explore --map plans/plan-7.yaml --method greedy --start 40.95,4.8500000000000005,-0.050961289180446734 --seed 1007066 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=652.6666666666667 --max-time 4011.0
# nearest: timeout, coverage 0.943 (bound 0.999)
gvdx explore --map plans/plan-7.yaml --method nearest --start 40.95,4.8500000000000005,-0.050961289180446734 --seed 1007066 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=652.6666666666667 --max-time 4011.0
# greedy: timeout, coverage 0.938 (bound 0.999)
gvdx explore --map plans/plan-7.yaml --method greedy --start 40.95,4.8500000000000005,-0.050961289180446734 --seed 1007066 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=652.6666666666667 --max-time 4011.0
# rrt: timeout, coverage 0.941 (bound 0.999)
gvdx explore --map plans/plan-7.yaml --method rrt --start 40.95,4.8500000000000005,-0.050961289180446734 --seed 1007066 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=652.6666666666667 --max-time 4011.0
# greedy: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-8.yaml --method greedy --start 31.950000000000003,1.6500000000000001,0.4333575653015016 --seed 1008075 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=342.6666666666667 --max-time 1499.475
# nearest: timeout, coverage 0.925 (bound 0.997)
gvdx explore --map plans/plan-8.yaml --method nearest --start 31.950000000000003,1.6500000000000001,0.4333575653015016 --seed 1008075 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=342.6666666666667 --max-time 1499.475
# greedy: timeout, coverage 0.918 (bound 0.997)
gvdx explore --map plans/plan-8.yaml --method greedy --start 31.950000000000003,1.6500000000000001,0.4333575653015016 --seed 1008075 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=342.6666666666667 --max-time 1499.475
# mexplore: stuck, coverage 0.594 (bound 0.997)
gvdx explore --map plans/plan-8.yaml --method mexplore --start 31.950000000000003,1.6500000000000001,0.4333575653015016 --seed 1008075 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=342.6666666666667 --max-time 1499.475
# rrt: timeout, coverage 0.920 (bound 0.997)
gvdx explore --map plans/plan-8.yaml --method rrt --start 31.950000000000003,1.6500000000000001,0.4333575653015016 --seed 1008075 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=342.6666666666667 --max-time 1499.475
# rrt: finished, coverage 0.984 (bound 1.000)
gvdx explore --map plans/plan-9.yaml --method rrt --start 12.950000000000001,22.75,2.4942920877160333 --seed 1009084 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=361.33333333333337 --max-time 1689.0
# mexplore: stuck, coverage 0.460 (bound 0.568)
gvdx explore --map plans/plan-9.yaml --method mexplore --start 12.950000000000001,22.75,2.4942920877160333 --seed 1009084 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=361.33333333333337 --max-time 1689.0
# greedy: timeout, coverage 0.991 (bound 1.000)
gvdx explore --map plans/plan-10.yaml --method greedy --start 8.75,32.95,3.014957172329007 --seed 1010093 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=540.0 --max-time 2998.935
# mexplore: stuck, coverage 0.939 (bound 1.000)
gvdx explore --map plans/plan-10.yaml --method mexplore --start 8.75,32.95,3.014957172329007 --seed 1010093 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=540.0 --max-time 2998.935
# rrt: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-10.yaml --method rrt --start 8.75,32.95,3.014957172329007 --seed 1010093 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=540.0 --max-time 2998.935
# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-11.yaml --method nearest --start 9.850000000000001,2.0500000000000003,1.323541305264361 --seed 1011102 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=364.6666666666667 --max-time 1713.75
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-11.yaml --method greedy --start 9.850000000000001,2.0500000000000003,1.323541305264361 --seed 1011102 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=364.6666666666667 --max-time 1713.75
# greedy: timeout, coverage 0.944 (bound 1.000)
gvdx explore --map plans/plan-11.yaml --method greedy --start 9.850000000000001,2.0500000000000003,1.323541305264361 --seed 1011102 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=364.6666666666667 --max-time 1713.75
# greedy: timeout, coverage 0.950 (bound 1.000)
gvdx explore --map plans/plan-15.yaml --method greedy --start 27.950000000000003,1.6500000000000001,-0.0051411137735284385 --seed 1015138 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=587.3333333333334 --max-time 3504.9
# rrt: timeout, coverage 0.991 (bound 1.000)
gvdx explore --map plans/plan-15.yaml --method rrt --start 27.950000000000003,1.6500000000000001,-0.0051411137735284385 --seed 1015138 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=587.3333333333334 --max-time 3504.9
# greedy: timeout, coverage 0.942 (bound 1.000)
gvdx explore --map plans/plan-15.yaml --method greedy --start 27.950000000000003,1.6500000000000001,-0.0051411137735284385 --seed 1015138 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=587.3333333333334 --max-time 3504.9
# rrt: timeout, coverage 0.916 (bound 1.000)
gvdx explore --map plans/plan-15.yaml --method rrt --start 27.950000000000003,1.6500000000000001,-0.0051411137735284385 --seed 1015138 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=587.3333333333334 --max-time 3504.9
# greedy: timeout, coverage 0.981 (bound 1.000)
gvdx explore --map plans/plan-16.yaml --method greedy --start 8.35,8.75,-0.8960941038926893 --seed 1016147 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 801.0
# greedy: timeout, coverage 0.884 (bound 1.000)
gvdx explore --map plans/plan-16.yaml --method greedy --start 8.35,8.75,-0.8960941038926893 --seed 1016147 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 801.0
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-17.yaml --method greedy --start 6.75,7.25,1.0326173063930097 --seed 1017156 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=534.0 --max-time 2986.02
# greedy: timeout, coverage 0.950 (bound 1.000)
gvdx explore --map plans/plan-17.yaml --method greedy --start 6.75,7.25,1.0326173063930097 --seed 1017156 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=534.0 --max-time 2986.02
# nearest: timeout, coverage 0.923 (bound 1.000)
gvdx explore --map plans/plan-18.yaml --method nearest --start 8.65,15.55,-1.5181704450814903 --seed 1018165 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1108.26
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-18.yaml --method greedy --start 8.65,15.55,-1.5181704450814903 --seed 1018165 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1108.26
# rrt: finished, coverage 0.612 (bound 1.000)
gvdx explore --map plans/plan-18.yaml --method rrt --start 8.65,15.55,-1.5181704450814903 --seed 1018165 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1108.26
# nearest: timeout, coverage 0.848 (bound 1.000)
gvdx explore --map plans/plan-18.yaml --method nearest --start 8.65,15.55,-1.5181704450814903 --seed 1018165 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1108.26
# greedy: stuck, coverage 0.916 (bound 1.000)
gvdx explore --map plans/plan-18.yaml --method greedy --start 8.65,15.55,-1.5181704450814903 --seed 1018165 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1108.26
# rrt: finished, coverage 0.504 (bound 1.000)
gvdx explore --map plans/plan-18.yaml --method rrt --start 8.65,15.55,-1.5181704450814903 --seed 1018165 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1108.26
# nearest: timeout, coverage 0.828 (bound 1.000)
gvdx explore --map plans/plan-19.yaml --method nearest --start 10.75,23.75,-0.9670091077002017 --seed 1019174 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=334.6666666666667 --max-time 1509.0
# greedy: timeout, coverage 0.961 (bound 1.000)
gvdx explore --map plans/plan-19.yaml --method greedy --start 10.75,23.75,-0.9670091077002017 --seed 1019174 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=334.6666666666667 --max-time 1509.0
# rrt: timeout, coverage 0.922 (bound 1.000)
gvdx explore --map plans/plan-19.yaml --method rrt --start 10.75,23.75,-0.9670091077002017 --seed 1019174 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=334.6666666666667 --max-time 1509.0
# nearest: timeout, coverage 0.855 (bound 1.000)
gvdx explore --map plans/plan-19.yaml --method nearest --start 10.75,23.75,-0.9670091077002017 --seed 1019174 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=334.6666666666667 --max-time 1509.0
# greedy: timeout, coverage 0.840 (bound 1.000)
gvdx explore --map plans/plan-19.yaml --method greedy --start 10.75,23.75,-0.9670091077002017 --seed 1019174 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=334.6666666666667 --max-time 1509.0
# rrt: timeout, coverage 0.817 (bound 1.000)
gvdx explore --map plans/plan-19.yaml --method rrt --start 10.75,23.75,-0.9670091077002017 --seed 1019174 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=334.6666666666667 --max-time 1509.0
# nearest: timeout, coverage 0.842 (bound 1.000)
gvdx explore --map plans/plan-20.yaml --method nearest --start 11.75,3.95,0.5475562346990879 --seed 1020183 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=410.66666666666663 --max-time 1977.585
# greedy: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-20.yaml --method greedy --start 11.75,3.95,0.5475562346990879 --seed 1020183 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=410.66666666666663 --max-time 1977.585
# rrt: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-20.yaml --method rrt --start 11.75,3.95,0.5475562346990879 --seed 1020183 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=410.66666666666663 --max-time 1977.585
# nearest: timeout, coverage 0.787 (bound 1.000)
gvdx explore --map plans/plan-20.yaml --method nearest --start 11.75,3.95,0.5475562346990879 --seed 1020183 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=410.66666666666663 --max-time 1977.585
# greedy: timeout, coverage 0.940 (bound 1.000)
gvdx explore --map plans/plan-20.yaml --method greedy --start 11.75,3.95,0.5475562346990879 --seed 1020183 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=410.66666666666663 --max-time 1977.585
# mexplore: stuck, coverage 0.763 (bound 1.000)
gvdx explore --map plans/plan-20.yaml --method mexplore --start 11.75,3.95,0.5475562346990879 --seed 1020183 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=410.66666666666663 --max-time 1977.585
# rrt: timeout, coverage 0.941 (bound 1.000)
gvdx explore --map plans/plan-20.yaml --method rrt --start 11.75,3.95,0.5475562346990879 --seed 1020183 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=410.66666666666663 --max-time 1977.585
# greedy: timeout, coverage 0.997 (bound 1.000)
gvdx explore --map plans/plan-22.yaml --method greedy --start 7.25,6.050000000000001,1.2807634675504138 --seed 1022201 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1179.81
# greedy: timeout, coverage 0.924 (bound 1.000)
gvdx explore --map plans/plan-22.yaml --method greedy --start 7.25,6.050000000000001,1.2807634675504138 --seed 1022201 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1179.81
# rrt: timeout, coverage 0.925 (bound 1.000)
gvdx explore --map plans/plan-22.yaml --method rrt --start 7.25,6.050000000000001,1.2807634675504138 --seed 1022201 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1179.81
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-23.yaml --method greedy --start 14.950000000000001,27.950000000000003,2.019406330292102 --seed 1023210 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=496.00000000000006 --max-time 2661.3450000000003
# greedy: timeout, coverage 0.945 (bound 1.000)
gvdx explore --map plans/plan-23.yaml --method greedy --start 14.950000000000001,27.950000000000003,2.019406330292102 --seed 1023210 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=496.00000000000006 --max-time 2661.3450000000003
# mexplore: stuck, coverage 0.504 (bound 1.000)
gvdx explore --map plans/plan-23.yaml --method mexplore --start 14.950000000000001,27.950000000000003,2.019406330292102 --seed 1023210 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=496.00000000000006 --max-time 2661.3450000000003
# nearest: timeout, coverage 0.846 (bound 1.000)
gvdx explore --map plans/plan-24.yaml --method nearest --start 1.35,20.650000000000002,2.431432528709661 --seed 1024219 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=392.0 --max-time 1896.0
# greedy: timeout, coverage 0.579 (bound 1.000)
gvdx explore --map plans/plan-24.yaml --method greedy --start 1.35,20.650000000000002,2.431432528709661 --seed 1024219 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=392.0 --max-time 1896.0
# mexplore: stuck, coverage 0.404 (bound 1.000)
gvdx explore --map plans/plan-24.yaml --method mexplore --start 1.35,20.650000000000002,2.431432528709661 --seed 1024219 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=392.0 --max-time 1896.0
# rrt: finished, coverage 0.505 (bound 1.000)
gvdx explore --map plans/plan-24.yaml --method rrt --start 1.35,20.650000000000002,2.431432528709661 --seed 1024219 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=392.0 --max-time 1896.0
# nearest: timeout, coverage 0.553 (bound 1.000)
gvdx explore --map plans/plan-24.yaml --method nearest --start 1.35,20.650000000000002,2.431432528709661 --seed 1024219 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=392.0 --max-time 1896.0
# greedy: timeout, coverage 0.718 (bound 1.000)
gvdx explore --map plans/plan-24.yaml --method greedy --start 1.35,20.650000000000002,2.431432528709661 --seed 1024219 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=392.0 --max-time 1896.0
# mexplore: timeout, coverage 0.771 (bound 1.000)
gvdx explore --map plans/plan-24.yaml --method mexplore --start 1.35,20.650000000000002,2.431432528709661 --seed 1024219 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=392.0 --max-time 1896.0
# rrt: timeout, coverage 0.614 (bound 1.000)
gvdx explore --map plans/plan-24.yaml --method rrt --start 1.35,20.650000000000002,2.431432528709661 --seed 1024219 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=392.0 --max-time 1896.0
# rrt: finished, coverage 0.866 (bound 1.000)
gvdx explore --map plans/plan-25.yaml --method rrt --start 2.25,10.25,-0.2469520932019318 --seed 1025228 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1040.82
# rrt: finished, coverage 0.767 (bound 0.998)
gvdx explore --map plans/plan-25.yaml --method rrt --start 2.25,10.25,-0.2469520932019318 --seed 1025228 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1040.82
# greedy: stuck, coverage 0.984 (bound 1.000)
gvdx explore --map plans/plan-26.yaml --method greedy --start 14.65,15.450000000000001,0.15202809294192487 --seed 1026237 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=637.3333333333334 --max-time 3804.0000000000005
# greedy: timeout, coverage 0.981 (bound 1.000)
gvdx explore --map plans/plan-27.yaml --method greedy --start 16.650000000000002,27.85,2.7532640634191914 --seed 1027246 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=460.66666666666663 --max-time 2356.71
# mexplore: stuck, coverage 0.553 (bound 1.000)
gvdx explore --map plans/plan-27.yaml --method mexplore --start 16.650000000000002,27.85,2.7532640634191914 --seed 1027246 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=460.66666666666663 --max-time 2356.71
# rrt: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-27.yaml --method rrt --start 16.650000000000002,27.85,2.7532640634191914 --seed 1027246 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=460.66666666666663 --max-time 2356.71
# nearest: timeout, coverage 0.933 (bound 0.997)
gvdx explore --map plans/plan-27.yaml --method nearest --start 16.650000000000002,27.85,2.7532640634191914 --seed 1027246 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=460.66666666666663 --max-time 2356.71
# greedy: timeout, coverage 0.833 (bound 0.997)
gvdx explore --map plans/plan-27.yaml --method greedy --start 16.650000000000002,27.85,2.7532640634191914 --seed 1027246 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=460.66666666666663 --max-time 2356.71
# rrt: timeout, coverage 0.930 (bound 0.997)
gvdx explore --map plans/plan-27.yaml --method rrt --start 16.650000000000002,27.85,2.7532640634191914 --seed 1027246 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=460.66666666666663 --max-time 2356.71
# nearest: timeout, coverage 0.883 (bound 0.911)
gvdx explore --map plans/plan-29.yaml --method nearest --start 0.55,13.55,-1.1872325528091419 --seed 1029264 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=667.3333333333334 --max-time 4226.37
# greedy: timeout, coverage 0.744 (bound 0.911)
gvdx explore --map plans/plan-29.yaml --method greedy --start 0.55,13.55,-1.1872325528091419 --seed 1029264 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=667.3333333333334 --max-time 4226.37
# mexplore: stuck, coverage 0.367 (bound 0.911)
gvdx explore --map plans/plan-29.yaml --method mexplore --start 0.55,13.55,-1.1872325528091419 --seed 1029264 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=667.3333333333334 --max-time 4226.37
# rrt: timeout, coverage 0.570 (bound 0.911)
gvdx explore --map plans/plan-29.yaml --method rrt --start 0.55,13.55,-1.1872325528091419 --seed 1029264 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=667.3333333333334 --max-time 4226.37
# nearest: stuck, coverage 0.280 (bound 0.308)
gvdx explore --map plans/plan-29.yaml --method nearest --start 0.55,13.55,-1.1872325528091419 --seed 1029264 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=667.3333333333334 --max-time 4226.37
# greedy: stuck, coverage 0.277 (bound 0.308)
gvdx explore --map plans/plan-29.yaml --method greedy --start 0.55,13.55,-1.1872325528091419 --seed 1029264 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=667.3333333333334 --max-time 4226.37
# mexplore: stuck, coverage 0.199 (bound 0.308)
gvdx explore --map plans/plan-29.yaml --method mexplore --start 0.55,13.55,-1.1872325528091419 --seed 1029264 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=667.3333333333334 --max-time 4226.37
# rrt: timeout, coverage 0.280 (bound 0.308)
gvdx explore --map plans/plan-29.yaml --method rrt --start 0.55,13.55,-1.1872325528091419 --seed 1029264 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=667.3333333333334 --max-time 4226.37
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-31.yaml --method greedy --start 53.25,34.550000000000004,-2.851185552995943 --seed 1031282 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=758.0 --max-time 5444.73
# greedy: stuck, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-33.yaml --method greedy --start 16.05,8.85,2.4804549519478236 --seed 1033300 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=434.6666666666667 --max-time 2174.7
# greedy: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-34.yaml --method greedy --start 46.650000000000006,18.650000000000002,-0.10374479467039643 --seed 1034309 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=698.0 --max-time 4623.0
# greedy: timeout, coverage 0.955 (bound 1.000)
gvdx explore --map plans/plan-34.yaml --method greedy --start 46.650000000000006,18.650000000000002,-0.10374479467039643 --seed 1034309 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=698.0 --max-time 4623.0
# rrt: finished, coverage 0.114 (bound 1.000)
gvdx explore --map plans/plan-35.yaml --method rrt --start 5.050000000000001,8.55,-2.412111538672597 --seed 1035318 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=304.0 --max-time 1316.3850000000002
# greedy: timeout, coverage 0.660 (bound 1.000)
gvdx explore --map plans/plan-37.yaml --method greedy --start 11.15,12.65,1.3264041862877063 --seed 1037336 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1138.395
# rrt: timeout, coverage 0.618 (bound 1.000)
gvdx explore --map plans/plan-37.yaml --method rrt --start 11.15,12.65,1.3264041862877063 --seed 1037336 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1138.395
# greedy: timeout, coverage 0.562 (bound 0.955)
gvdx explore --map plans/plan-37.yaml --method greedy --start 11.15,12.65,1.3264041862877063 --seed 1037336 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1138.395
# rrt: timeout, coverage 0.562 (bound 0.955)
gvdx explore --map plans/plan-37.yaml --method rrt --start 11.15,12.65,1.3264041862877063 --seed 1037336 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1138.395
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-38.yaml --method greedy --start 8.450000000000001,1.25,-1.4759384209699546 --seed 1038345 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=335.3333333333333 --max-time 1514.9399999999998
# greedy: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-39.yaml --method greedy --start 15.950000000000001,44.45,-1.429976308822351 --seed 1039354 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=512.6666666666667 --max-time 2702.76
# greedy: timeout, coverage 0.921 (bound 1.000)
gvdx explore --map plans/plan-39.yaml --method greedy --start 15.950000000000001,44.45,-1.429976308822351 --seed 1039354 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=512.6666666666667 --max-time 2702.76
# mexplore: finished, coverage 0.984 (bound 0.999)
gvdx explore --map plans/plan-41.yaml --method mexplore --start 14.05,14.350000000000001,2.2259303905887347 --seed 1041372 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1208.7599999999998
# mexplore: finished, coverage 0.819 (bound 0.999)
gvdx explore --map plans/plan-41.yaml --method mexplore --start 14.05,14.350000000000001,2.2259303905887347 --seed 1041372 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1208.7599999999998
# rrt: finished, coverage 0.681 (bound 0.999)
gvdx explore --map plans/plan-41.yaml --method rrt --start 14.05,14.350000000000001,2.2259303905887347 --seed 1041372 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1208.7599999999998
# greedy: timeout, coverage 0.803 (bound 0.837)
gvdx explore --map plans/plan-43.yaml --method greedy --start 10.05,3.85,1.04992200775221 --seed 1043390 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 843.75
# rrt: stuck, coverage 0.788 (bound 0.837)
gvdx explore --map plans/plan-43.yaml --method rrt --start 10.05,3.85,1.04992200775221 --seed 1043390 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 843.75
# greedy: timeout, coverage 0.964 (bound 1.000)
gvdx explore --map plans/plan-45.yaml --method greedy --start 2.35,1.35,0.35641541191679194 --seed 1045408 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 860.4749999999999
# rrt: timeout, coverage 0.937 (bound 1.000)
gvdx explore --map plans/plan-45.yaml --method rrt --start 2.35,1.35,0.35641541191679194 --seed 1045408 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 860.4749999999999
# rrt: timeout, coverage 0.837 (bound 1.000)
gvdx explore --map plans/plan-45.yaml --method rrt --start 2.35,1.35,0.35641541191679194 --seed 1045408 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 860.4749999999999
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-47.yaml --method greedy --start 19.150000000000002,27.75,-0.6430102572753071 --seed 1047426 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=471.33333333333337 --max-time 2348.85
# greedy: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-48.yaml --method greedy --start 6.3500000000000005,4.75,-2.8525481726790947 --seed 1048435 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=379.3333333333333 --max-time 1800.1499999999999
# greedy: timeout, coverage 0.950 (bound 1.000)
gvdx explore --map plans/plan-48.yaml --method greedy --start 6.3500000000000005,4.75,-2.8525481726790947 --seed 1048435 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=379.3333333333333 --max-time 1800.1499999999999
# greedy: timeout, coverage 0.947 (bound 1.000)
gvdx explore --map plans/plan-49.yaml --method greedy --start 0.9500000000000001,13.850000000000001,-1.6824157141339864 --seed 1049444 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=322.6666666666667 --max-time 1440.96
# greedy: timeout, coverage 0.962 (bound 1.000)
gvdx explore --map plans/plan-51.yaml --method greedy --start 27.55,31.75,-1.0535938891491554 --seed 1051462 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=532.0000000000001 --max-time 2945.8800000000006
# mexplore: stuck, coverage 0.617 (bound 1.000)
gvdx explore --map plans/plan-51.yaml --method mexplore --start 27.55,31.75,-1.0535938891491554 --seed 1051462 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=532.0000000000001 --max-time 2945.8800000000006
# rrt: timeout, coverage 0.858 (bound 1.000)
gvdx explore --map plans/plan-51.yaml --method rrt --start 27.55,31.75,-1.0535938891491554 --seed 1051462 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=532.0000000000001 --max-time 2945.8800000000006
# nearest: timeout, coverage 0.871 (bound 0.941)
gvdx explore --map plans/plan-51.yaml --method nearest --start 27.55,31.75,-1.0535938891491554 --seed 1051462 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=532.0000000000001 --max-time 2945.8800000000006
# greedy: timeout, coverage 0.853 (bound 0.941)
gvdx explore --map plans/plan-51.yaml --method greedy --start 27.55,31.75,-1.0535938891491554 --seed 1051462 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=532.0000000000001 --max-time 2945.8800000000006
# mexplore: stuck, coverage 0.835 (bound 0.941)
gvdx explore --map plans/plan-51.yaml --method mexplore --start 27.55,31.75,-1.0535938891491554 --seed 1051462 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=532.0000000000001 --max-time 2945.8800000000006
# rrt: timeout, coverage 0.799 (bound 0.941)
gvdx explore --map plans/plan-51.yaml --method rrt --start 27.55,31.75,-1.0535938891491554 --seed 1051462 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=532.0000000000001 --max-time 2945.8800000000006
# greedy: timeout, coverage 0.967 (bound 1.000)
gvdx explore --map plans/plan-52.yaml --method greedy --start 12.950000000000001,45.25,1.4284632349681026 --seed 1052471 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=560.6666666666666 --max-time 3183.9599999999996
# mexplore: stuck, coverage 0.937 (bound 1.000)
gvdx explore --map plans/plan-52.yaml --method mexplore --start 12.950000000000001,45.25,1.4284632349681026 --seed 1052471 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=560.6666666666666 --max-time 3183.9599999999996
# nearest: timeout, coverage 0.946 (bound 1.000)
gvdx explore --map plans/plan-52.yaml --method nearest --start 12.950000000000001,45.25,1.4284632349681026 --seed 1052471 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=560.6666666666666 --max-time 3183.9599999999996
# greedy: timeout, coverage 0.850 (bound 1.000)
gvdx explore --map plans/plan-52.yaml --method greedy --start 12.950000000000001,45.25,1.4284632349681026 --seed 1052471 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=560.6666666666666 --max-time 3183.9599999999996
# rrt: timeout, coverage 0.946 (bound 1.000)
gvdx explore --map plans/plan-52.yaml --method rrt --start 12.950000000000001,45.25,1.4284632349681026 --seed 1052471 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=560.6666666666666 --max-time 3183.9599999999996
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-55.yaml --method greedy --start 16.85,12.450000000000001,-0.39769381938007253 --seed 1055498 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1191.8700000000001
# nearest: timeout, coverage 0.836 (bound 0.888)
gvdx explore --map plans/plan-56.yaml --method nearest --start 5.050000000000001,18.650000000000002,0.41470240901234323 --seed 1056507 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1072.35
# greedy: timeout, coverage 0.484 (bound 0.888)
gvdx explore --map plans/plan-56.yaml --method greedy --start 5.050000000000001,18.650000000000002,0.41470240901234323 --seed 1056507 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1072.35
# mexplore: timeout, coverage 0.876 (bound 0.888)
gvdx explore --map plans/plan-56.yaml --method mexplore --start 5.050000000000001,18.650000000000002,0.41470240901234323 --seed 1056507 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1072.35
# rrt: timeout, coverage 0.602 (bound 0.888)
gvdx explore --map plans/plan-56.yaml --method rrt --start 5.050000000000001,18.650000000000002,0.41470240901234323 --seed 1056507 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1072.35
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-57.yaml --method greedy --start 10.05,1.75,1.4517533141802286 --seed 1057516 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 843.0
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-58.yaml --method greedy --start 8.75,20.950000000000003,0.9919522755812444 --seed 1058525 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=470.0 --max-time 2445.9900000000002
# greedy: timeout, coverage 0.945 (bound 1.000)
gvdx explore --map plans/plan-58.yaml --method greedy --start 8.75,20.950000000000003,0.9919522755812444 --seed 1058525 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=470.0 --max-time 2445.9900000000002
# rrt: timeout, coverage 0.944 (bound 1.000)
gvdx explore --map plans/plan-58.yaml --method rrt --start 8.75,20.950000000000003,0.9919522755812444 --seed 1058525 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=470.0 --max-time 2445.9900000000002
# greedy: timeout, coverage 0.998 (bound 1.000)
gvdx explore --map plans/plan-59.yaml --method greedy --start 4.95,22.35,3.0874589211544645 --seed 1059534 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=426.6666666666667 --max-time 2099.9849999999997
# mexplore: stuck, coverage 0.741 (bound 1.000)
gvdx explore --map plans/plan-59.yaml --method mexplore --start 4.95,22.35,3.0874589211544645 --seed 1059534 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=426.6666666666667 --max-time 2099.9849999999997
# rrt: timeout, coverage 0.971 (bound 1.000)
gvdx explore --map plans/plan-59.yaml --method rrt --start 4.95,22.35,3.0874589211544645 --seed 1059534 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=426.6666666666667 --max-time 2099.9849999999997
# nearest: timeout, coverage 0.945 (bound 1.000)
gvdx explore --map plans/plan-59.yaml --method nearest --start 4.95,22.35,3.0874589211544645 --seed 1059534 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=426.6666666666667 --max-time 2099.9849999999997
# greedy: timeout, coverage 0.943 (bound 1.000)
gvdx explore --map plans/plan-59.yaml --method greedy --start 4.95,22.35,3.0874589211544645 --seed 1059534 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=426.6666666666667 --max-time 2099.9849999999997
# mexplore: stuck, coverage 0.705 (bound 1.000)
gvdx explore --map plans/plan-59.yaml --method mexplore --start 4.95,22.35,3.0874589211544645 --seed 1059534 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=426.6666666666667 --max-time 2099.9849999999997
# rrt: timeout, coverage 0.844 (bound 1.000)
gvdx explore --map plans/plan-59.yaml --method rrt --start 4.95,22.35,3.0874589211544645 --seed 1059534 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=426.6666666666667 --max-time 2099.9849999999997
# greedy: timeout, coverage 0.893 (bound 1.000)
gvdx explore --map plans/plan-60.yaml --method greedy --start 9.65,8.35,2.0052517411253916 --seed 1060543 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 900.105
# greedy: timeout, coverage 0.867 (bound 1.000)
gvdx explore --map plans/plan-62.yaml --method greedy --start 29.75,6.95,0.887606191893064 --seed 1062561 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=526.6666666666667 --max-time 2768.6400000000003
# mexplore: stuck, coverage 0.500 (bound 1.000)
gvdx explore --map plans/plan-62.yaml --method mexplore --start 29.75,6.95,0.887606191893064 --seed 1062561 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=526.6666666666667 --max-time 2768.6400000000003
# rrt: timeout, coverage 0.898 (bound 1.000)
gvdx explore --map plans/plan-62.yaml --method rrt --start 29.75,6.95,0.887606191893064 --seed 1062561 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=526.6666666666667 --max-time 2768.6400000000003
# greedy: timeout, coverage 0.623 (bound 0.665)
gvdx explore --map plans/plan-62.yaml --method greedy --start 29.75,6.95,0.887606191893064 --seed 1062561 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=526.6666666666667 --max-time 2768.6400000000003
# mexplore: stuck, coverage 0.343 (bound 0.665)
gvdx explore --map plans/plan-62.yaml --method mexplore --start 29.75,6.95,0.887606191893064 --seed 1062561 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=526.6666666666667 --max-time 2768.6400000000003
# rrt: timeout, coverage 0.624 (bound 0.665)
gvdx explore --map plans/plan-62.yaml --method rrt --start 29.75,6.95,0.887606191893064 --seed 1062561 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=526.6666666666667 --max-time 2768.6400000000003
# greedy: timeout, coverage 0.935 (bound 0.955)
gvdx explore --map plans/plan-63.yaml --method greedy --start 57.75,3.5500000000000003,2.445278213066943 --seed 1063570 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=642.0 --max-time 3866.9999999999995
# rrt: timeout, coverage 0.922 (bound 0.955)
gvdx explore --map plans/plan-63.yaml --method rrt --start 57.75,3.5500000000000003,2.445278213066943 --seed 1063570 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=642.0 --max-time 3866.9999999999995
# rrt: finished, coverage 0.743 (bound 1.000)
gvdx explore --map plans/plan-64.yaml --method rrt --start 7.25,10.75,1.57486110398722 --seed 1064579 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1230.0
# nearest: timeout, coverage 0.600 (bound 0.999)
gvdx explore --map plans/plan-65.yaml --method nearest --start 10.450000000000001,55.650000000000006,-2.9787322734334305 --seed 1065588 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=626.0000000000001 --max-time 3763.8600000000006
# greedy: timeout, coverage 0.692 (bound 0.999)
gvdx explore --map plans/plan-65.yaml --method greedy --start 10.450000000000001,55.650000000000006,-2.9787322734334305 --seed 1065588 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=626.0000000000001 --max-time 3763.8600000000006
# mexplore: stuck, coverage 0.576 (bound 0.999)
gvdx explore --map plans/plan-65.yaml --method mexplore --start 10.450000000000001,55.650000000000006,-2.9787322734334305 --seed 1065588 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=626.0000000000001 --max-time 3763.8600000000006
# rrt: timeout, coverage 0.614 (bound 0.999)
gvdx explore --map plans/plan-65.yaml --method rrt --start 10.450000000000001,55.650000000000006,-2.9787322734334305 --seed 1065588 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=626.0000000000001 --max-time 3763.8600000000006
# nearest: timeout, coverage 0.765 (bound 0.957)
gvdx explore --map plans/plan-65.yaml --method nearest --start 10.450000000000001,55.650000000000006,-2.9787322734334305 --seed 1065588 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=626.0000000000001 --max-time 3763.8600000000006
# greedy: timeout, coverage 0.768 (bound 0.957)
gvdx explore --map plans/plan-65.yaml --method greedy --start 10.450000000000001,55.650000000000006,-2.9787322734334305 --seed 1065588 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=626.0000000000001 --max-time 3763.8600000000006
# mexplore: stuck, coverage 0.492 (bound 0.957)
gvdx explore --map plans/plan-65.yaml --method mexplore --start 10.450000000000001,55.650000000000006,-2.9787322734334305 --seed 1065588 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=626.0000000000001 --max-time 3763.8600000000006
# rrt: timeout, coverage 0.525 (bound 0.957)
gvdx explore --map plans/plan-65.yaml --method rrt --start 10.450000000000001,55.650000000000006,-2.9787322734334305 --seed 1065588 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=626.0000000000001 --max-time 3763.8600000000006
# greedy: timeout, coverage 0.996 (bound 1.000)
gvdx explore --map plans/plan-69.yaml --method greedy --start 3.6500000000000004,27.35,-2.549238874826027 --seed 1069624 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=553.3333333333334 --max-time 3160.56
# greedy: timeout, coverage 0.928 (bound 1.000)
gvdx explore --map plans/plan-69.yaml --method greedy --start 3.6500000000000004,27.35,-2.549238874826027 --seed 1069624 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=553.3333333333334 --max-time 3160.56
# mexplore: stuck, coverage 0.923 (bound 1.000)
gvdx explore --map plans/plan-69.yaml --method mexplore --start 3.6500000000000004,27.35,-2.549238874826027 --seed 1069624 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=553.3333333333334 --max-time 3160.56
# rrt: timeout, coverage 0.937 (bound 1.000)
gvdx explore --map plans/plan-69.yaml --method rrt --start 3.6500000000000004,27.35,-2.549238874826027 --seed 1069624 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=553.3333333333334 --max-time 3160.56
# greedy: timeout, coverage 0.997 (bound 1.000)
gvdx explore --map plans/plan-73.yaml --method greedy --start 34.85,25.55,-2.136473073026707 --seed 1073660 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=486.6666666666667 --max-time 2566.635
# nearest: stuck, coverage 0.948 (bound 1.000)
gvdx explore --map plans/plan-73.yaml --method nearest --start 34.85,25.55,-2.136473073026707 --seed 1073660 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=486.6666666666667 --max-time 2566.635
# greedy: timeout, coverage 0.921 (bound 1.000)
gvdx explore --map plans/plan-73.yaml --method greedy --start 34.85,25.55,-2.136473073026707 --seed 1073660 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=486.6666666666667 --max-time 2566.635
# greedy: timeout, coverage 0.996 (bound 1.000)
gvdx explore --map plans/plan-75.yaml --method greedy --start 23.75,32.65,0.1944166720361764 --seed 1075678 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=494.0 --max-time 2507.55
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-76.yaml --method greedy --start 9.15,6.65,-1.8552930875740408 --seed 1076687 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=324.6666666666667 --max-time 1482.4499999999998
# mexplore: finished, coverage 0.612 (bound 1.000)
gvdx explore --map plans/plan-77.yaml --method mexplore --start 8.85,7.550000000000001,-1.8789867628031196 --seed 1077696 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 787.5
# greedy: timeout, coverage 0.990 (bound 1.000)
gvdx explore --map plans/plan-79.yaml --method greedy --start 19.35,4.3500000000000005,-2.7881510771985627 --seed 1079714 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=459.33333333333337 --max-time 2359.11
# rrt: finished, coverage 0.969 (bound 1.000)
gvdx explore --map plans/plan-79.yaml --method rrt --start 19.35,4.3500000000000005,-2.7881510771985627 --seed 1079714 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=459.33333333333337 --max-time 2359.11
# nearest: stuck, coverage 0.956 (bound 1.000)
gvdx explore --map plans/plan-79.yaml --method nearest --start 19.35,4.3500000000000005,-2.7881510771985627 --seed 1079714 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=459.33333333333337 --max-time 2359.11
# greedy: timeout, coverage 0.957 (bound 1.000)
gvdx explore --map plans/plan-79.yaml --method greedy --start 19.35,4.3500000000000005,-2.7881510771985627 --seed 1079714 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=459.33333333333337 --max-time 2359.11
# mexplore: stuck, coverage 0.853 (bound 1.000)
gvdx explore --map plans/plan-79.yaml --method mexplore --start 19.35,4.3500000000000005,-2.7881510771985627 --seed 1079714 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=459.33333333333337 --max-time 2359.11
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-81.yaml --method greedy --start 17.85,2.85,-0.4774025026228381 --seed 1081732 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=340.0 --max-time 1512.0
# greedy: timeout, coverage 0.993 (bound 1.000)
gvdx explore --map plans/plan-82.yaml --method greedy --start 2.15,28.85,-2.407326820846318 --seed 1082741 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=499.33333333333337 --max-time 2474.9700000000003
# nearest: timeout, coverage 0.903 (bound 0.999)
gvdx explore --map plans/plan-82.yaml --method nearest --start 2.15,28.85,-2.407326820846318 --seed 1082741 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=499.33333333333337 --max-time 2474.9700000000003
# greedy: timeout, coverage 0.814 (bound 0.999)
gvdx explore --map plans/plan-82.yaml --method greedy --start 2.15,28.85,-2.407326820846318 --seed 1082741 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=499.33333333333337 --max-time 2474.9700000000003
# mexplore: stuck, coverage 0.716 (bound 0.999)
gvdx explore --map plans/plan-82.yaml --method mexplore --start 2.15,28.85,-2.407326820846318 --seed 1082741 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=499.33333333333337 --max-time 2474.9700000000003
# rrt: timeout, coverage 0.724 (bound 0.999)
gvdx explore --map plans/plan-82.yaml --method rrt --start 2.15,28.85,-2.407326820846318 --seed 1082741 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=499.33333333333337 --max-time 2474.9700000000003
# nearest: timeout, coverage 0.943 (bound 1.000)
gvdx explore --map plans/plan-83.yaml --method nearest --start 7.3500000000000005,8.75,1.4726183384907703 --seed 1083750 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1131.99
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-83.yaml --method greedy --start 7.3500000000000005,8.75,1.4726183384907703 --seed 1083750 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1131.99
# rrt: timeout, coverage 0.982 (bound 1.000)
gvdx explore --map plans/plan-83.yaml --method rrt --start 7.3500000000000005,8.75,1.4726183384907703 --seed 1083750 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1131.99
# nearest: timeout, coverage 0.913 (bound 1.000)
gvdx explore --map plans/plan-83.yaml --method nearest --start 7.3500000000000005,8.75,1.4726183384907703 --seed 1083750 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1131.99
# greedy: timeout, coverage 0.892 (bound 1.000)
gvdx explore --map plans/plan-83.yaml --method greedy --start 7.3500000000000005,8.75,1.4726183384907703 --seed 1083750 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1131.99
# rrt: timeout, coverage 0.762 (bound 1.000)
gvdx explore --map plans/plan-83.yaml --method rrt --start 7.3500000000000005,8.75,1.4726183384907703 --seed 1083750 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1131.99
# mexplore: stuck, coverage 0.579 (bound 1.000)
gvdx explore --map plans/plan-86.yaml --method mexplore --start 12.450000000000001,1.25,-1.0478641016081003 --seed 1086777 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 813.0
# greedy: timeout, coverage 0.894 (bound 1.000)
gvdx explore --map plans/plan-86.yaml --method greedy --start 12.450000000000001,1.25,-1.0478641016081003 --seed 1086777 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 813.0
# mexplore: stuck, coverage 0.526 (bound 1.000)
gvdx explore --map plans/plan-86.yaml --method mexplore --start 12.450000000000001,1.25,-1.0478641016081003 --seed 1086777 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 813.0
# greedy: timeout, coverage 0.998 (bound 1.000)
gvdx explore --map plans/plan-87.yaml --method greedy --start 1.25,9.450000000000001,0.2561808590923813 --seed 1087786 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=332.0 --max-time 1529.9550000000002
# greedy: timeout, coverage 0.944 (bound 1.000)
gvdx explore --map plans/plan-87.yaml --method greedy --start 1.25,9.450000000000001,0.2561808590923813 --seed 1087786 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=332.0 --max-time 1529.9550000000002
# nearest: timeout, coverage 0.911 (bound 1.000)
gvdx explore --map plans/plan-88.yaml --method nearest --start 12.75,4.75,-1.677559277538807 --seed 1088795 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=358.6666666666667 --max-time 1671.0
# greedy: timeout, coverage 0.723 (bound 1.000)
gvdx explore --map plans/plan-88.yaml --method greedy --start 12.75,4.75,-1.677559277538807 --seed 1088795 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=358.6666666666667 --max-time 1671.0
# mexplore: stuck, coverage 0.594 (bound 1.000)
gvdx explore --map plans/plan-88.yaml --method mexplore --start 12.75,4.75,-1.677559277538807 --seed 1088795 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=358.6666666666667 --max-time 1671.0
# rrt: timeout, coverage 0.651 (bound 1.000)
gvdx explore --map plans/plan-88.yaml --method rrt --start 12.75,4.75,-1.677559277538807 --seed 1088795 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=358.6666666666667 --max-time 1671.0
# nearest: stuck, coverage 0.534 (bound 0.642)
gvdx explore --map plans/plan-88.yaml --method nearest --start 12.75,4.75,-1.677559277538807 --seed 1088795 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=358.6666666666667 --max-time 1671.0
# greedy: timeout, coverage 0.567 (bound 0.642)
gvdx explore --map plans/plan-88.yaml --method greedy --start 12.75,4.75,-1.677559277538807 --seed 1088795 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=358.6666666666667 --max-time 1671.0
# mexplore: stuck, coverage 0.434 (bound 0.642)
gvdx explore --map plans/plan-88.yaml --method mexplore --start 12.75,4.75,-1.677559277538807 --seed 1088795 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=358.6666666666667 --max-time 1671.0
# rrt: timeout, coverage 0.484 (bound 0.642)
gvdx explore --map plans/plan-88.yaml --method rrt --start 12.75,4.75,-1.677559277538807 --seed 1088795 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=358.6666666666667 --max-time 1671.0
# nearest: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-89.yaml --method nearest --start 9.05,15.850000000000001,2.455812166229851 --seed 1089804 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=336.0 --max-time 1518.0
# greedy: timeout, coverage 0.635 (bound 1.000)
gvdx explore --map plans/plan-89.yaml --method greedy --start 9.05,15.850000000000001,2.455812166229851 --seed 1089804 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=336.0 --max-time 1518.0
# mexplore: timeout, coverage 0.841 (bound 1.000)
gvdx explore --map plans/plan-89.yaml --method mexplore --start 9.05,15.850000000000001,2.455812166229851 --seed 1089804 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=336.0 --max-time 1518.0
# rrt: timeout, coverage 0.665 (bound 1.000)
gvdx explore --map plans/plan-89.yaml --method rrt --start 9.05,15.850000000000001,2.455812166229851 --seed 1089804 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=336.0 --max-time 1518.0
# greedy: stuck, coverage 0.558 (bound 1.000)
gvdx explore --map plans/plan-89.yaml --method greedy --start 9.05,15.850000000000001,2.455812166229851 --seed 1089804 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=336.0 --max-time 1518.0
# mexplore: timeout, coverage 0.841 (bound 1.000)
gvdx explore --map plans/plan-89.yaml --method mexplore --start 9.05,15.850000000000001,2.455812166229851 --seed 1089804 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=336.0 --max-time 1518.0
# rrt: timeout, coverage 0.501 (bound 1.000)
gvdx explore --map plans/plan-89.yaml --method rrt --start 9.05,15.850000000000001,2.455812166229851 --seed 1089804 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=336.0 --max-time 1518.0
# greedy: timeout, coverage 0.997 (bound 0.999)
gvdx explore --map plans/plan-90.yaml --method greedy --start 22.650000000000002,3.6500000000000004,-2.276844289810342 --seed 1090813 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1225.4850000000001
# greedy: timeout, coverage 0.934 (bound 0.999)
gvdx explore --map plans/plan-90.yaml --method greedy --start 22.650000000000002,3.6500000000000004,-2.276844289810342 --seed 1090813 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1225.4850000000001
# greedy: timeout, coverage 0.756 (bound 0.812)
gvdx explore --map plans/plan-92.yaml --method greedy --start 12.05,3.35,1.2896476909402708 --seed 1092831 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=436.00000000000006 --max-time 2134.575
# mexplore: stuck, coverage 0.395 (bound 0.812)
gvdx explore --map plans/plan-92.yaml --method mexplore --start 12.05,3.35,1.2896476909402708 --seed 1092831 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=436.00000000000006 --max-time 2134.575
# rrt: timeout, coverage 0.740 (bound 0.812)
gvdx explore --map plans/plan-92.yaml --method rrt --start 12.05,3.35,1.2896476909402708 --seed 1092831 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=436.00000000000006 --max-time 2134.575
# greedy: timeout, coverage 0.998 (bound 1.000)
gvdx explore --map plans/plan-93.yaml --method greedy --start 36.25,14.65,-2.665105115587941 --seed 1093840 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=700.0 --max-time 4650.0
# nearest: stuck, coverage 0.950 (bound 0.999)
gvdx explore --map plans/plan-93.yaml --method nearest --start 36.25,14.65,-2.665105115587941 --seed 1093840 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=700.0 --max-time 4650.0
# greedy: timeout, coverage 0.942 (bound 0.999)
gvdx explore --map plans/plan-93.yaml --method greedy --start 36.25,14.65,-2.665105115587941 --seed 1093840 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=700.0 --max-time 4650.0
# mexplore: stuck, coverage 0.937 (bound 0.999)
gvdx explore --map plans/plan-93.yaml --method mexplore --start 36.25,14.65,-2.665105115587941 --seed 1093840 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=700.0 --max-time 4650.0
# rrt: timeout, coverage 0.948 (bound 0.999)
gvdx explore --map plans/plan-93.yaml --method rrt --start 36.25,14.65,-2.665105115587941 --seed 1093840 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=700.0 --max-time 4650.0
# mexplore: finished, coverage 0.389 (bound 1.000)
gvdx explore --map plans/plan-94.yaml --method mexplore --start 8.15,5.65,-2.920910872256183 --seed 1094849 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 765.36
# rrt: finished, coverage 0.390 (bound 1.000)
gvdx explore --map plans/plan-94.yaml --method rrt --start 8.15,5.65,-2.920910872256183 --seed 1094849 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 765.36
# nearest: timeout, coverage 0.712 (bound 0.928)
gvdx explore --map plans/plan-96.yaml --method nearest --start 4.65,8.05,1.3365834474334726 --seed 1096867 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=373.33333333333337 --max-time 1770.0
# greedy: timeout, coverage 0.674 (bound 0.928)
gvdx explore --map plans/plan-96.yaml --method greedy --start 4.65,8.05,1.3365834474334726 --seed 1096867 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=373.33333333333337 --max-time 1770.0
# mexplore: stuck, coverage 0.048 (bound 0.928)
gvdx explore --map plans/plan-96.yaml --method mexplore --start 4.65,8.05,1.3365834474334726 --seed 1096867 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=373.33333333333337 --max-time 1770.0
# greedy: stuck, coverage 0.259 (bound 0.301)
gvdx explore --map plans/plan-96.yaml --method greedy --start 4.65,8.05,1.3365834474334726 --seed 1096867 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=373.33333333333337 --max-time 1770.0
# rrt: stuck, coverage 0.256 (bound 0.301)
gvdx explore --map plans/plan-96.yaml --method rrt --start 4.65,8.05,1.3365834474334726 --seed 1096867 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=373.33333333333337 --max-time 1770.0
# greedy: timeout, coverage 0.939 (bound 1.000)
gvdx explore --map plans/plan-98.yaml --method greedy --start 11.350000000000001,53.25,-3.0514511305587355 --seed 1098885 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=699.3333333333334 --max-time 4641.0
# mexplore: finished, coverage 0.955 (bound 1.000)
gvdx explore --map plans/plan-98.yaml --method mexplore --start 11.350000000000001,53.25,-3.0514511305587355 --seed 1098885 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=699.3333333333334 --max-time 4641.0
# rrt: timeout, coverage 0.958 (bound 1.000)
gvdx explore --map plans/plan-98.yaml --method rrt --start 11.350000000000001,53.25,-3.0514511305587355 --seed 1098885 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=699.3333333333334 --max-time 4641.0
# nearest: timeout, coverage 0.866 (bound 0.994)
gvdx explore --map plans/plan-98.yaml --method nearest --start 11.350000000000001,53.25,-3.0514511305587355 --seed 1098885 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=699.3333333333334 --max-time 4641.0
# greedy: timeout, coverage 0.679 (bound 0.994)
gvdx explore --map plans/plan-98.yaml --method greedy --start 11.350000000000001,53.25,-3.0514511305587355 --seed 1098885 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=699.3333333333334 --max-time 4641.0
# mexplore: stuck, coverage 0.439 (bound 0.994)
gvdx explore --map plans/plan-98.yaml --method mexplore --start 11.350000000000001,53.25,-3.0514511305587355 --seed 1098885 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=699.3333333333334 --max-time 4641.0
# rrt: timeout, coverage 0.786 (bound 0.994)
gvdx explore --map plans/plan-98.yaml --method rrt --start 11.350000000000001,53.25,-3.0514511305587355 --seed 1098885 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=699.3333333333334 --max-time 4641.0
# greedy: timeout, coverage 0.476 (bound 1.000)
gvdx explore --map plans/plan-101.yaml --method greedy --start 20.450000000000003,15.350000000000001,2.5193281631054703 --seed 1101912 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=346.0 --max-time 1585.5
# mexplore: stuck, coverage 0.218 (bound 1.000)
gvdx explore --map plans/plan-101.yaml --method mexplore --start 20.450000000000003,15.350000000000001,2.5193281631054703 --seed 1101912 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=346.0 --max-time 1585.5
# rrt: timeout, coverage 0.717 (bound 1.000)
gvdx explore --map plans/plan-101.yaml --method rrt --start 20.450000000000003,15.350000000000001,2.5193281631054703 --seed 1101912 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=346.0 --max-time 1585.5
# greedy: timeout, coverage 0.699 (bound 1.000)
gvdx explore --map plans/plan-101.yaml --method greedy --start 20.450000000000003,15.350000000000001,2.5193281631054703 --seed 1101912 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=346.0 --max-time 1585.5
# mexplore: stuck, coverage 0.201 (bound 1.000)
gvdx explore --map plans/plan-101.yaml --method mexplore --start 20.450000000000003,15.350000000000001,2.5193281631054703 --seed 1101912 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=346.0 --max-time 1585.5
# rrt: timeout, coverage 0.486 (bound 1.000)
gvdx explore --map plans/plan-101.yaml --method rrt --start 20.450000000000003,15.350000000000001,2.5193281631054703 --seed 1101912 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=346.0 --max-time 1585.5
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-102.yaml --method greedy --start 7.95,13.05,1.9612724160747526 --seed 1102921 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1261.5
# greedy: timeout, coverage 0.937 (bound 1.000)
gvdx explore --map plans/plan-102.yaml --method greedy --start 7.95,13.05,1.9612724160747526 --seed 1102921 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1261.5
# rrt: finished, coverage 0.943 (bound 1.000)
gvdx explore --map plans/plan-105.yaml --method rrt --start 10.850000000000001,15.950000000000001,0.07736455668406306 --seed 1105948 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=343.33333333333337 --max-time 1567.5
# greedy: timeout, coverage 0.982 (bound 1.000)
gvdx explore --map plans/plan-108.yaml --method greedy --start 16.95,1.9500000000000002,-0.6031256124169122 --seed 1108975 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=674.0 --max-time 4333.32
# mexplore: stuck, coverage 0.559 (bound 1.000)
gvdx explore --map plans/plan-108.yaml --method mexplore --start 16.95,1.9500000000000002,-0.6031256124169122 --seed 1108975 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=674.0 --max-time 4333.32
# nearest: timeout, coverage 0.939 (bound 0.998)
gvdx explore --map plans/plan-108.yaml --method nearest --start 16.95,1.9500000000000002,-0.6031256124169122 --seed 1108975 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=674.0 --max-time 4333.32
# greedy: timeout, coverage 0.862 (bound 0.998)
gvdx explore --map plans/plan-108.yaml --method greedy --start 16.95,1.9500000000000002,-0.6031256124169122 --seed 1108975 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=674.0 --max-time 4333.32
# mexplore: stuck, coverage 0.884 (bound 0.998)
gvdx explore --map plans/plan-108.yaml --method mexplore --start 16.95,1.9500000000000002,-0.6031256124169122 --seed 1108975 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=674.0 --max-time 4333.32
# rrt: timeout, coverage 0.933 (bound 0.998)
gvdx explore --map plans/plan-108.yaml --method rrt --start 16.95,1.9500000000000002,-0.6031256124169122 --seed 1108975 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=674.0 --max-time 4333.32
# greedy: timeout, coverage 0.991 (bound 1.000)
gvdx explore --map plans/plan-109.yaml --method greedy --start 25.950000000000003,22.35,1.4586317745419919 --seed 1109984 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=420.0 --max-time 2075.76
# greedy: stuck, coverage 0.314 (bound 0.336)
gvdx explore --map plans/plan-109.yaml --method greedy --start 25.950000000000003,22.35,1.4586317745419919 --seed 1109984 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=420.0 --max-time 2075.76
# greedy: timeout, coverage 0.961 (bound 1.000)
gvdx explore --map plans/plan-110.yaml --method greedy --start 35.45,33.550000000000004,-0.5865614747186707 --seed 1110993 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=668.0 --max-time 4218.0
# mexplore: stuck, coverage 0.567 (bound 1.000)
gvdx explore --map plans/plan-110.yaml --method mexplore --start 35.45,33.550000000000004,-0.5865614747186707 --seed 1110993 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=668.0 --max-time 4218.0
# rrt: timeout, coverage 0.992 (bound 1.000)
gvdx explore --map plans/plan-110.yaml --method rrt --start 35.45,33.550000000000004,-0.5865614747186707 --seed 1110993 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=668.0 --max-time 4218.0
# greedy: timeout, coverage 0.871 (bound 0.987)
gvdx explore --map plans/plan-110.yaml --method greedy --start 35.45,33.550000000000004,-0.5865614747186707 --seed 1110993 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=668.0 --max-time 4218.0
# rrt: timeout, coverage 0.930 (bound 0.987)
gvdx explore --map plans/plan-110.yaml --method rrt --start 35.45,33.550000000000004,-0.5865614747186707 --seed 1110993 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=668.0 --max-time 4218.0
# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-111.yaml --method nearest --start 42.150000000000006,25.05,-1.772912020087141 --seed 1112002 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=637.3333333333334 --max-time 4027.1250000000005
# greedy: timeout, coverage 0.917 (bound 1.000)
gvdx explore --map plans/plan-111.yaml --method greedy --start 42.150000000000006,25.05,-1.772912020087141 --seed 1112002 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=637.3333333333334 --max-time 4027.1250000000005
# mexplore: stuck, coverage 0.847 (bound 1.000)
gvdx explore --map plans/plan-111.yaml --method mexplore --start 42.150000000000006,25.05,-1.772912020087141 --seed 1112002 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=637.3333333333334 --max-time 4027.1250000000005
# rrt: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-111.yaml --method rrt --start 42.150000000000006,25.05,-1.772912020087141 --seed 1112002 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=637.3333333333334 --max-time 4027.1250000000005
# nearest: timeout, coverage 0.901 (bound 0.999)
gvdx explore --map plans/plan-111.yaml --method nearest --start 42.150000000000006,25.05,-1.772912020087141 --seed 1112002 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=637.3333333333334 --max-time 4027.1250000000005
# greedy: timeout, coverage 0.808 (bound 0.999)
gvdx explore --map plans/plan-111.yaml --method greedy --start 42.150000000000006,25.05,-1.772912020087141 --seed 1112002 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=637.3333333333334 --max-time 4027.1250000000005
# mexplore: stuck, coverage 0.844 (bound 0.999)
gvdx explore --map plans/plan-111.yaml --method mexplore --start 42.150000000000006,25.05,-1.772912020087141 --seed 1112002 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=637.3333333333334 --max-time 4027.1250000000005
# rrt: timeout, coverage 0.823 (bound 0.999)
gvdx explore --map plans/plan-111.yaml --method rrt --start 42.150000000000006,25.05,-1.772912020087141 --seed 1112002 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=637.3333333333334 --max-time 4027.1250000000005
# greedy: timeout, coverage 0.996 (bound 1.000)
gvdx explore --map plans/plan-112.yaml --method greedy --start 4.95,24.75,0.2134611187159705 --seed 1113011 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=414.0 --max-time 2010.87
# nearest: stuck, coverage 0.933 (bound 0.998)
gvdx explore --map plans/plan-112.yaml --method nearest --start 4.95,24.75,0.2134611187159705 --seed 1113011 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=414.0 --max-time 2010.87
# greedy: timeout, coverage 0.918 (bound 0.998)
gvdx explore --map plans/plan-112.yaml --method greedy --start 4.95,24.75,0.2134611187159705 --seed 1113011 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=414.0 --max-time 2010.87
# rrt: timeout, coverage 0.930 (bound 0.998)
gvdx explore --map plans/plan-112.yaml --method rrt --start 4.95,24.75,0.2134611187159705 --seed 1113011 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=414.0 --max-time 2010.87
# greedy: timeout, coverage 0.665 (bound 0.962)
gvdx explore --map plans/plan-113.yaml --method greedy --start 11.55,7.65,-1.168408611463649 --seed 1114020 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1195.815
# rrt: timeout, coverage 0.720 (bound 0.962)
gvdx explore --map plans/plan-113.yaml --method rrt --start 11.55,7.65,-1.168408611463649 --seed 1114020 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1195.815
# greedy: timeout, coverage 0.735 (bound 0.847)
gvdx explore --map plans/plan-113.yaml --method greedy --start 11.55,7.65,-1.168408611463649 --seed 1114020 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1195.815
# rrt: timeout, coverage 0.655 (bound 0.847)
gvdx explore --map plans/plan-113.yaml --method rrt --start 11.55,7.65,-1.168408611463649 --seed 1114020 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1195.815
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-114.yaml --method greedy --start 3.45,52.35,0.5076338545197334 --seed 1115029 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=641.3333333333334 --max-time 3858.0000000000005
# nearest: stuck, coverage 0.984 (bound 1.000)
gvdx explore --map plans/plan-114.yaml --method nearest --start 3.45,52.35,0.5076338545197334 --seed 1115029 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=641.3333333333334 --max-time 3858.0000000000005
# greedy: timeout, coverage 0.983 (bound 1.000)
gvdx explore --map plans/plan-114.yaml --method greedy --start 3.45,52.35,0.5076338545197334 --seed 1115029 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=641.3333333333334 --max-time 3858.0000000000005
# nearest: timeout, coverage 0.847 (bound 1.000)
gvdx explore --map plans/plan-116.yaml --method nearest --start 28.450000000000003,39.650000000000006,-2.36753222450948 --seed 1117047 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=676.0000000000001 --max-time 4326.0
# greedy: timeout, coverage 0.912 (bound 1.000)
gvdx explore --map plans/plan-116.yaml --method greedy --start 28.450000000000003,39.650000000000006,-2.36753222450948 --seed 1117047 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=676.0000000000001 --max-time 4326.0
# rrt: timeout, coverage 0.886 (bound 1.000)
gvdx explore --map plans/plan-116.yaml --method rrt --start 28.450000000000003,39.650000000000006,-2.36753222450948 --seed 1117047 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=676.0000000000001 --max-time 4326.0
# nearest: timeout, coverage 0.764 (bound 0.917)
gvdx explore --map plans/plan-116.yaml --method nearest --start 28.450000000000003,39.650000000000006,-2.36753222450948 --seed 1117047 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=676.0000000000001 --max-time 4326.0
# greedy: timeout, coverage 0.617 (bound 0.917)
gvdx explore --map plans/plan-116.yaml --method greedy --start 28.450000000000003,39.650000000000006,-2.36753222450948 --seed 1117047 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=676.0000000000001 --max-time 4326.0
# mexplore: timeout, coverage 0.846 (bound 0.917)
gvdx explore --map plans/plan-116.yaml --method mexplore --start 28.450000000000003,39.650000000000006,-2.36753222450948 --seed 1117047 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=676.0000000000001 --max-time 4326.0
# rrt: timeout, coverage 0.737 (bound 0.917)
gvdx explore --map plans/plan-116.yaml --method rrt --start 28.450000000000003,39.650000000000006,-2.36753222450948 --seed 1117047 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=676.0000000000001 --max-time 4326.0
# nearest: stuck, coverage 0.215 (bound 0.980)
gvdx explore --map plans/plan-117.yaml --method nearest --start 31.85,11.55,2.8927242313733226 --seed 1118056 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=404.66666666666663 --max-time 1919.2799999999997
# greedy: timeout, coverage 0.904 (bound 0.980)
gvdx explore --map plans/plan-117.yaml --method greedy --start 31.85,11.55,2.8927242313733226 --seed 1118056 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=404.66666666666663 --max-time 1919.2799999999997
# rrt: stuck, coverage 0.751 (bound 0.980)
gvdx explore --map plans/plan-117.yaml --method rrt --start 31.85,11.55,2.8927242313733226 --seed 1118056 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=404.66666666666663 --max-time 1919.2799999999997
# greedy: timeout, coverage 0.815 (bound 1.000)
gvdx explore --map plans/plan-118.yaml --method greedy --start 3.75,4.55,0.37141782289116687 --seed 1119065 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1071.24
# rrt: timeout, coverage 0.969 (bound 1.000)
gvdx explore --map plans/plan-118.yaml --method rrt --start 3.75,4.55,0.37141782289116687 --seed 1119065 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1071.24
# nearest: timeout, coverage 0.826 (bound 1.000)
gvdx explore --map plans/plan-118.yaml --method nearest --start 3.75,4.55,0.37141782289116687 --seed 1119065 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1071.24
# greedy: stuck, coverage 0.888 (bound 1.000)
gvdx explore --map plans/plan-118.yaml --method greedy --start 3.75,4.55,0.37141782289116687 --seed 1119065 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1071.24
# rrt: finished, coverage 0.465 (bound 1.000)
gvdx explore --map plans/plan-118.yaml --method rrt --start 3.75,4.55,0.37141782289116687 --seed 1119065 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1071.24
# greedy: timeout, coverage 0.885 (bound 1.000)
gvdx explore --map plans/plan-119.yaml --method greedy --start 4.3500000000000005,7.3500000000000005,0.6655056706347868 --seed 1120074 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1204.755
# mexplore: stuck, coverage 0.406 (bound 1.000)
gvdx explore --map plans/plan-119.yaml --method mexplore --start 4.3500000000000005,7.3500000000000005,0.6655056706347868 --seed 1120074 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1204.755
# greedy: timeout, coverage 0.803 (bound 1.000)
gvdx explore --map plans/plan-119.yaml --method greedy --start 4.3500000000000005,7.3500000000000005,0.6655056706347868 --seed 1120074 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1204.755
# rrt: timeout, coverage 0.764 (bound 1.000)
gvdx explore --map plans/plan-119.yaml --method rrt --start 4.3500000000000005,7.3500000000000005,0.6655056706347868 --seed 1120074 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1204.755
# nearest: timeout, coverage 0.989 (bound 0.995)
gvdx explore --map plans/plan-122.yaml --method nearest --start 4.8500000000000005,12.75,1.294706077189117 --seed 1123101 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=381.33333333333337 --max-time 1702.7250000000001
# greedy: timeout, coverage 0.958 (bound 0.995)
gvdx explore --map plans/plan-122.yaml --method greedy --start 4.8500000000000005,12.75,1.294706077189117 --seed 1123101 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=381.33333333333337 --max-time 1702.7250000000001
# mexplore: finished, coverage 0.988 (bound 0.995)
gvdx explore --map plans/plan-122.yaml --method mexplore --start 4.8500000000000005,12.75,1.294706077189117 --seed 1123101 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=381.33333333333337 --max-time 1702.7250000000001
# rrt: timeout, coverage 0.931 (bound 0.995)
gvdx explore --map plans/plan-122.yaml --method rrt --start 4.8500000000000005,12.75,1.294706077189117 --seed 1123101 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=381.33333333333337 --max-time 1702.7250000000001
# nearest: timeout, coverage 0.776 (bound 0.836)
gvdx explore --map plans/plan-122.yaml --method nearest --start 4.8500000000000005,12.75,1.294706077189117 --seed 1123101 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=381.33333333333337 --max-time 1702.7250000000001
# greedy: timeout, coverage 0.769 (bound 0.836)
gvdx explore --map plans/plan-122.yaml --method greedy --start 4.8500000000000005,12.75,1.294706077189117 --seed 1123101 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=381.33333333333337 --max-time 1702.7250000000001
# mexplore: stuck, coverage 0.456 (bound 0.836)
gvdx explore --map plans/plan-122.yaml --method mexplore --start 4.8500000000000005,12.75,1.294706077189117 --seed 1123101 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=381.33333333333337 --max-time 1702.7250000000001
# rrt: timeout, coverage 0.761 (bound 0.836)
gvdx explore --map plans/plan-122.yaml --method rrt --start 4.8500000000000005,12.75,1.294706077189117 --seed 1123101 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=381.33333333333337 --max-time 1702.7250000000001
# greedy: timeout, coverage 0.984 (bound 1.000)
gvdx explore --map plans/plan-124.yaml --method greedy --start 5.45,38.95,2.0464544217394733 --seed 1125119 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=678.6666666666666 --max-time 4362.0
# greedy: timeout, coverage 0.919 (bound 1.000)
gvdx explore --map plans/plan-124.yaml --method greedy --start 5.45,38.95,2.0464544217394733 --seed 1125119 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=678.6666666666666 --max-time 4362.0
# mexplore: stuck, coverage 0.564 (bound 1.000)
gvdx explore --map plans/plan-124.yaml --method mexplore --start 5.45,38.95,2.0464544217394733 --seed 1125119 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=678.6666666666666 --max-time 4362.0
# greedy: timeout, coverage 0.983 (bound 1.000)
gvdx explore --map plans/plan-127.yaml --method greedy --start 10.15,0.9500000000000001,-1.5209132151420635 --seed 1128146 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1067.6100000000001
# mexplore: stuck, coverage 0.858 (bound 1.000)
gvdx explore --map plans/plan-127.yaml --method mexplore --start 10.15,0.9500000000000001,-1.5209132151420635 --seed 1128146 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1067.6100000000001
# nearest: stuck, coverage 0.591 (bound 0.649)
gvdx explore --map plans/plan-127.yaml --method nearest --start 10.15,0.9500000000000001,-1.5209132151420635 --seed 1128146 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1067.6100000000001
# greedy: timeout, coverage 0.555 (bound 0.649)
gvdx explore --map plans/plan-127.yaml --method greedy --start 10.15,0.9500000000000001,-1.5209132151420635 --seed 1128146 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1067.6100000000001
# greedy: timeout, coverage 0.886 (bound 0.913)
gvdx explore --map plans/plan-128.yaml --method greedy --start 7.8500000000000005,5.550000000000001,0.3342066255171847 --seed 1129155 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=434.0 --max-time 2114.7
# rrt: timeout, coverage 0.905 (bound 0.913)
gvdx explore --map plans/plan-128.yaml --method rrt --start 7.8500000000000005,5.550000000000001,0.3342066255171847 --seed 1129155 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=434.0 --max-time 2114.7
# greedy: timeout, coverage 0.835 (bound 0.901)
gvdx explore --map plans/plan-128.yaml --method greedy --start 7.8500000000000005,5.550000000000001,0.3342066255171847 --seed 1129155 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=434.0 --max-time 2114.7
# rrt: timeout, coverage 0.831 (bound 0.901)
gvdx explore --map plans/plan-128.yaml --method rrt --start 7.8500000000000005,5.550000000000001,0.3342066255171847 --seed 1129155 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=434.0 --max-time 2114.7
# nearest: stuck, coverage 0.975 (bound 1.000)
gvdx explore --map plans/plan-130.yaml --method nearest --start 2.75,10.15,0.46266926967328015 --seed 1131173 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1069.8600000000001
# greedy: stuck, coverage 0.977 (bound 1.000)
gvdx explore --map plans/plan-130.yaml --method greedy --start 2.75,10.15,0.46266926967328015 --seed 1131173 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1069.8600000000001
# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-131.yaml --method nearest --start 34.75,6.45,2.7801647115046384 --seed 1132182 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=528.6666666666666 --max-time 2932.3499999999995
# greedy: timeout, coverage 0.982 (bound 1.000)
gvdx explore --map plans/plan-131.yaml --method greedy --start 34.75,6.45,2.7801647115046384 --seed 1132182 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=528.6666666666666 --max-time 2932.3499999999995
# rrt: timeout, coverage 0.974 (bound 1.000)
gvdx explore --map plans/plan-131.yaml --method rrt --start 34.75,6.45,2.7801647115046384 --seed 1132182 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=528.6666666666666 --max-time 2932.3499999999995
# nearest: timeout, coverage 0.942 (bound 1.000)
gvdx explore --map plans/plan-131.yaml --method nearest --start 34.75,6.45,2.7801647115046384 --seed 1132182 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=528.6666666666666 --max-time 2932.3499999999995
# greedy: timeout, coverage 0.876 (bound 1.000)
gvdx explore --map plans/plan-131.yaml --method greedy --start 34.75,6.45,2.7801647115046384 --seed 1132182 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=528.6666666666666 --max-time 2932.3499999999995
# mexplore: stuck, coverage 0.676 (bound 1.000)
gvdx explore --map plans/plan-131.yaml --method mexplore --start 34.75,6.45,2.7801647115046384 --seed 1132182 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=528.6666666666666 --max-time 2932.3499999999995
# rrt: timeout, coverage 0.928 (bound 1.000)
gvdx explore --map plans/plan-131.yaml --method rrt --start 34.75,6.45,2.7801647115046384 --seed 1132182 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=528.6666666666666 --max-time 2932.3499999999995
# mexplore: finished, coverage 0.773 (bound 1.000)
gvdx explore --map plans/plan-132.yaml --method mexplore --start 1.35,8.15,-2.27293825147972 --seed 1133191 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 816.84
# nearest: timeout, coverage 0.732 (bound 0.886)
gvdx explore --map plans/plan-132.yaml --method nearest --start 1.35,8.15,-2.27293825147972 --seed 1133191 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 816.84
# nearest: timeout, coverage 0.923 (bound 1.000)
gvdx explore --map plans/plan-133.yaml --method nearest --start 17.45,12.65,-0.6445627647264422 --seed 1134200 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=336.6666666666667 --max-time 1522.5
# greedy: timeout, coverage 0.998 (bound 1.000)
gvdx explore --map plans/plan-133.yaml --method greedy --start 17.45,12.65,-0.6445627647264422 --seed 1134200 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=336.6666666666667 --max-time 1522.5
# mexplore: stuck, coverage 0.932 (bound 1.000)
gvdx explore --map plans/plan-133.yaml --method mexplore --start 17.45,12.65,-0.6445627647264422 --seed 1134200 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=336.6666666666667 --max-time 1522.5
# rrt: stuck, coverage 0.593 (bound 1.000)
gvdx explore --map plans/plan-133.yaml --method rrt --start 17.45,12.65,-0.6445627647264422 --seed 1134200 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=336.6666666666667 --max-time 1522.5
# greedy: stuck, coverage 0.906 (bound 0.976)
gvdx explore --map plans/plan-134.yaml --method greedy --start 7.45,2.15,0.44202819933053483 --seed 1135209 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 927.6
# greedy: timeout, coverage 0.672 (bound 0.704)
gvdx explore --map plans/plan-136.yaml --method greedy --start 14.25,17.45,0.09826693300933975 --seed 1137227 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=641.3333333333334 --max-time 3858.0000000000005
# mexplore: stuck, coverage 0.690 (bound 0.704)
gvdx explore --map plans/plan-136.yaml --method mexplore --start 14.25,17.45,0.09826693300933975 --seed 1137227 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=641.3333333333334 --max-time 3858.0000000000005
# rrt: timeout, coverage 0.689 (bound 0.704)
gvdx explore --map plans/plan-136.yaml --method rrt --start 14.25,17.45,0.09826693300933975 --seed 1137227 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=641.3333333333334 --max-time 3858.0000000000005
# nearest: stuck, coverage 0.323 (bound 0.701)
gvdx explore --map plans/plan-136.yaml --method nearest --start 14.25,17.45,0.09826693300933975 --seed 1137227 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=641.3333333333334 --max-time 3858.0000000000005
# greedy: timeout, coverage 0.620 (bound 0.701)
gvdx explore --map plans/plan-136.yaml --method greedy --start 14.25,17.45,0.09826693300933975 --seed 1137227 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=641.3333333333334 --max-time 3858.0000000000005
# mexplore: timeout, coverage 0.630 (bound 0.701)
gvdx explore --map plans/plan-136.yaml --method mexplore --start 14.25,17.45,0.09826693300933975 --seed 1137227 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=641.3333333333334 --max-time 3858.0000000000005
# rrt: timeout, coverage 0.521 (bound 0.701)
gvdx explore --map plans/plan-136.yaml --method rrt --start 14.25,17.45,0.09826693300933975 --seed 1137227 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=641.3333333333334 --max-time 3858.0000000000005
# greedy: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-138.yaml --method greedy --start 20.35,12.15,2.5640112734691503 --seed 1139245 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1211.01
# greedy: timeout, coverage 0.935 (bound 1.000)
gvdx explore --map plans/plan-138.yaml --method greedy --start 20.35,12.15,2.5640112734691503 --seed 1139245 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1211.01
# nearest: timeout, coverage 0.903 (bound 1.000)
gvdx explore --map plans/plan-140.yaml --method nearest --start 15.950000000000001,3.25,0.4996676243859661 --seed 1141263 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=483.33333333333337 --max-time 2478.66
# greedy: timeout, coverage 0.940 (bound 1.000)
gvdx explore --map plans/plan-140.yaml --method greedy --start 15.950000000000001,3.25,0.4996676243859661 --seed 1141263 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=483.33333333333337 --max-time 2478.66
# nearest: timeout, coverage 0.594 (bound 0.654)
gvdx explore --map plans/plan-140.yaml --method nearest --start 15.950000000000001,3.25,0.4996676243859661 --seed 1141263 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=483.33333333333337 --max-time 2478.66
# greedy: timeout, coverage 0.581 (bound 0.654)
gvdx explore --map plans/plan-140.yaml --method greedy --start 15.950000000000001,3.25,0.4996676243859661 --seed 1141263 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=483.33333333333337 --max-time 2478.66
# mexplore: timeout, coverage 0.604 (bound 0.654)
gvdx explore --map plans/plan-140.yaml --method mexplore --start 15.950000000000001,3.25,0.4996676243859661 --seed 1141263 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=483.33333333333337 --max-time 2478.66
# mexplore: stuck, coverage 0.452 (bound 1.000)
gvdx explore --map plans/plan-141.yaml --method mexplore --start 4.45,1.9500000000000002,2.145311079344565 --seed 1142272 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=312.6666666666667 --max-time 1403.7599999999998
# mexplore: stuck, coverage 0.427 (bound 1.000)
gvdx explore --map plans/plan-141.yaml --method mexplore --start 4.45,1.9500000000000002,2.145311079344565 --seed 1142272 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=312.6666666666667 --max-time 1403.7599999999998
# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-142.yaml --method nearest --start 58.150000000000006,1.1500000000000001,-2.3205110534265883 --seed 1143281 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=708.6666666666666 --max-time 4767.0
# greedy: timeout, coverage 0.985 (bound 1.000)
gvdx explore --map plans/plan-142.yaml --method greedy --start 58.150000000000006,1.1500000000000001,-2.3205110534265883 --seed 1143281 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=708.6666666666666 --max-time 4767.0
# mexplore: stuck, coverage 0.684 (bound 1.000)
gvdx explore --map plans/plan-142.yaml --method mexplore --start 58.150000000000006,1.1500000000000001,-2.3205110534265883 --seed 1143281 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=708.6666666666666 --max-time 4767.0
# rrt: timeout, coverage 0.993 (bound 1.000)
gvdx explore --map plans/plan-142.yaml --method rrt --start 58.150000000000006,1.1500000000000001,-2.3205110534265883 --seed 1143281 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=708.6666666666666 --max-time 4767.0
# nearest: timeout, coverage 0.947 (bound 1.000)
gvdx explore --map plans/plan-142.yaml --method nearest --start 58.150000000000006,1.1500000000000001,-2.3205110534265883 --seed 1143281 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=708.6666666666666 --max-time 4767.0
# greedy: timeout, coverage 0.879 (bound 1.000)
gvdx explore --map plans/plan-142.yaml --method greedy --start 58.150000000000006,1.1500000000000001,-2.3205110534265883 --seed 1143281 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=708.6666666666666 --max-time 4767.0
# mexplore: stuck, coverage 0.068 (bound 1.000)
gvdx explore --map plans/plan-142.yaml --method mexplore --start 58.150000000000006,1.1500000000000001,-2.3205110534265883 --seed 1143281 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=708.6666666666666 --max-time 4767.0
# rrt: timeout, coverage 0.934 (bound 1.000)
gvdx explore --map plans/plan-142.yaml --method rrt --start 58.150000000000006,1.1500000000000001,-2.3205110534265883 --seed 1143281 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=708.6666666666666 --max-time 4767.0
# greedy: timeout, coverage 0.821 (bound 0.842)
gvdx explore --map plans/plan-143.yaml --method greedy --start 8.950000000000001,19.75,1.1757391482997575 --seed 1144290 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=442.66666666666674 --max-time 2175.6
# rrt: timeout, coverage 0.826 (bound 0.842)
gvdx explore --map plans/plan-143.yaml --method rrt --start 8.950000000000001,19.75,1.1757391482997575 --seed 1144290 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=442.66666666666674 --max-time 2175.6
# greedy: timeout, coverage 0.776 (bound 0.842)
gvdx explore --map plans/plan-143.yaml --method greedy --start 8.950000000000001,19.75,1.1757391482997575 --seed 1144290 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=442.66666666666674 --max-time 2175.6
# greedy: timeout, coverage 0.996 (bound 1.000)
gvdx explore --map plans/plan-147.yaml --method greedy --start 30.950000000000003,42.050000000000004,1.3358383082482463 --seed 1148326 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=621.3333333333333 --max-time 3611.5799999999995
# greedy: timeout, coverage 0.945 (bound 1.000)
gvdx explore --map plans/plan-147.yaml --method greedy --start 30.950000000000003,42.050000000000004,1.3358383082482463 --seed 1148326 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=621.3333333333333 --max-time 3611.5799999999995
# greedy: timeout, coverage 0.993 (bound 1.000)
gvdx explore --map plans/plan-148.yaml --method greedy --start 12.05,7.550000000000001,-2.3143652495565528 --seed 1149335 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=590.6666666666666 --max-time 3316.8
# rrt: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-148.yaml --method rrt --start 12.05,7.550000000000001,-2.3143652495565528 --seed 1149335 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=590.6666666666666 --max-time 3316.8
# greedy: timeout, coverage 0.943 (bound 1.000)
gvdx explore --map plans/plan-148.yaml --method greedy --start 12.05,7.550000000000001,-2.3143652495565528 --seed 1149335 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=590.6666666666666 --max-time 3316.8
# rrt: timeout, coverage 0.957 (bound 1.000)
gvdx explore --map plans/plan-148.yaml --method rrt --start 12.05,7.550000000000001,-2.3143652495565528 --seed 1149335 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=590.6666666666666 --max-time 3316.8
# greedy: stuck, coverage 0.895 (bound 0.976)
gvdx explore --map plans/plan-149.yaml --method greedy --start 14.75,2.75,-0.8859617446624153 --seed 1150344 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=344.6666666666667 --max-time 1567.05
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-150.yaml --method greedy --start 10.15,38.550000000000004,-1.6581501843938093 --seed 1151353 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=439.33333333333337 --max-time 2105.7
# nearest: timeout, coverage 0.996 (bound 0.998)
gvdx explore --map plans/plan-152.yaml --method nearest --start 4.15,27.950000000000003,-1.7424375721874779 --seed 1153371 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=584.0 --max-time 3336.525
# greedy: timeout, coverage 0.984 (bound 0.998)
gvdx explore --map plans/plan-152.yaml --method greedy --start 4.15,27.950000000000003,-1.7424375721874779 --seed 1153371 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=584.0 --max-time 3336.525
# rrt: timeout, coverage 0.982 (bound 0.998)
gvdx explore --map plans/plan-152.yaml --method rrt --start 4.15,27.950000000000003,-1.7424375721874779 --seed 1153371 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=584.0 --max-time 3336.525
# greedy: timeout, coverage 0.929 (bound 0.997)
gvdx explore --map plans/plan-152.yaml --method greedy --start 4.15,27.950000000000003,-1.7424375721874779 --seed 1153371 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=584.0 --max-time 3336.525
# mexplore: finished, coverage 0.932 (bound 0.997)
gvdx explore --map plans/plan-152.yaml --method mexplore --start 4.15,27.950000000000003,-1.7424375721874779 --seed 1153371 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=584.0 --max-time 3336.525
# rrt: timeout, coverage 0.930 (bound 0.997)
gvdx explore --map plans/plan-152.yaml --method rrt --start 4.15,27.950000000000003,-1.7424375721874779 --seed 1153371 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=584.0 --max-time 3336.525
# greedy: timeout, coverage 0.971 (bound 1.000)
gvdx explore --map plans/plan-157.yaml --method greedy --start 3.45,27.05,2.3717758467826977 --seed 1158416 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=480.0 --max-time 2543.46
# greedy: timeout, coverage 0.894 (bound 0.999)
gvdx explore --map plans/plan-157.yaml --method greedy --start 3.45,27.05,2.3717758467826977 --seed 1158416 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=480.0 --max-time 2543.46
# rrt: timeout, coverage 0.872 (bound 1.000)
gvdx explore --map plans/plan-158.yaml --method rrt --start 3.75,0.65,2.934696836945921 --seed 1159425 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 779.8199999999999
# greedy: timeout, coverage 0.996 (bound 1.000)
gvdx explore --map plans/plan-159.yaml --method greedy --start 14.950000000000001,4.05,0.9362970423148527 --seed 1160434 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=429.33333333333337 --max-time 2005.26
# greedy: timeout, coverage 0.940 (bound 1.000)
gvdx explore --map plans/plan-159.yaml --method greedy --start 14.950000000000001,4.05,0.9362970423148527 --seed 1160434 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=429.33333333333337 --max-time 2005.26
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-160.yaml --method greedy --start 1.05,5.3500000000000005,-3.132215918225806 --seed 1161443 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=303.33333333333337 --max-time 1375.71
# rrt: finished, coverage 0.988 (bound 1.000)
gvdx explore --map plans/plan-161.yaml --method rrt --start 33.25,29.75,-3.039250902756034 --seed 1162452 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=451.33333333333337 --max-time 2304.7799999999997
# greedy: timeout, coverage 0.899 (bound 0.956)
gvdx explore --map plans/plan-161.yaml --method greedy --start 33.25,29.75,-3.039250902756034 --seed 1162452 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=451.33333333333337 --max-time 2304.7799999999997
# greedy: timeout, coverage 0.998 (bound 1.000)
gvdx explore --map plans/plan-164.yaml --method greedy --start 20.35,20.35,1.1043438224206534 --seed 1165479 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=382.6666666666667 --max-time 1748.895
# greedy: timeout, coverage 0.925 (bound 1.000)
gvdx explore --map plans/plan-164.yaml --method greedy --start 20.35,20.35,1.1043438224206534 --seed 1165479 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=382.6666666666667 --max-time 1748.895
# greedy: timeout, coverage 0.831 (bound 1.000)
gvdx explore --map plans/plan-166.yaml --method greedy --start 11.05,14.15,-1.5289527497200646 --seed 1167497 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1057.5
# rrt: timeout, coverage 0.840 (bound 1.000)
gvdx explore --map plans/plan-166.yaml --method rrt --start 11.05,14.15,-1.5289527497200646 --seed 1167497 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1057.5
# nearest: stuck, coverage 0.795 (bound 0.921)
gvdx explore --map plans/plan-166.yaml --method nearest --start 11.05,14.15,-1.5289527497200646 --seed 1167497 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1057.5
# greedy: timeout, coverage 0.622 (bound 0.921)
gvdx explore --map plans/plan-166.yaml --method greedy --start 11.05,14.15,-1.5289527497200646 --seed 1167497 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1057.5
# rrt: timeout, coverage 0.678 (bound 0.921)
gvdx explore --map plans/plan-166.yaml --method rrt --start 11.05,14.15,-1.5289527497200646 --seed 1167497 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1057.5
# greedy: timeout, coverage 0.996 (bound 1.000)
gvdx explore --map plans/plan-168.yaml --method greedy --start 7.75,26.85,0.04224098448310576 --seed 1169515 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=494.0 --max-time 2658.6
# nearest: timeout, coverage 0.936 (bound 0.998)
gvdx explore --map plans/plan-168.yaml --method nearest --start 7.75,26.85,0.04224098448310576 --seed 1169515 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=494.0 --max-time 2658.6
# greedy: timeout, coverage 0.934 (bound 0.998)
gvdx explore --map plans/plan-168.yaml --method greedy --start 7.75,26.85,0.04224098448310576 --seed 1169515 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=494.0 --max-time 2658.6
# greedy: timeout, coverage 0.993 (bound 1.000)
gvdx explore --map plans/plan-169.yaml --method greedy --start 2.45,1.4500000000000002,1.506373685792946 --seed 1170524 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 908.46
# rrt: timeout, coverage 0.915 (bound 1.000)
gvdx explore --map plans/plan-169.yaml --method rrt --start 2.45,1.4500000000000002,1.506373685792946 --seed 1170524 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 908.46
# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-175.yaml --method nearest --start 15.950000000000001,20.650000000000002,-0.22241751497065865 --seed 1176578 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=374.6666666666667 --max-time 1783.2
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-175.yaml --method greedy --start 15.950000000000001,20.650000000000002,-0.22241751497065865 --seed 1176578 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=374.6666666666667 --max-time 1783.2
# mexplore: finished, coverage 0.917 (bound 0.999)
gvdx explore --map plans/plan-177.yaml --method mexplore --start 19.05,3.6500000000000004,1.6859221682798413 --seed 1178596 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1198.41
# rrt: finished, coverage 0.917 (bound 0.999)
gvdx explore --map plans/plan-177.yaml --method rrt --start 19.05,3.6500000000000004,1.6859221682798413 --seed 1178596 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1198.41
# mexplore: finished, coverage 0.792 (bound 0.999)
gvdx explore --map plans/plan-177.yaml --method mexplore --start 19.05,3.6500000000000004,1.6859221682798413 --seed 1178596 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1198.41
# rrt: finished, coverage 0.745 (bound 0.999)
gvdx explore --map plans/plan-177.yaml --method rrt --start 19.05,3.6500000000000004,1.6859221682798413 --seed 1178596 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1198.41
# greedy: timeout, coverage 0.996 (bound 1.000)
gvdx explore --map plans/plan-178.yaml --method greedy --start 17.650000000000002,10.55,-0.7214599806822255 --seed 1179605 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=371.33333333333337 --max-time 1758.8400000000001
# rrt: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-178.yaml --method rrt --start 17.650000000000002,10.55,-0.7214599806822255 --seed 1179605 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=371.33333333333337 --max-time 1758.8400000000001
# greedy: timeout, coverage 0.934 (bound 1.000)
gvdx explore --map plans/plan-178.yaml --method greedy --start 17.650000000000002,10.55,-0.7214599806822255 --seed 1179605 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=371.33333333333337 --max-time 1758.8400000000001
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-179.yaml --method greedy --start 13.350000000000001,1.25,0.8164698935209365 --seed 1180614 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=728.0 --max-time 5038.605
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-181.yaml --method greedy --start 23.25,1.05,0.4491392346937104 --seed 1182632 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=338.00000000000006 --max-time 1521.0
# nearest: timeout, coverage 0.937 (bound 0.995)
gvdx explore --map plans/plan-181.yaml --method nearest --start 23.25,1.05,0.4491392346937104 --seed 1182632 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=338.00000000000006 --max-time 1521.0
# greedy: timeout, coverage 0.931 (bound 0.995)
gvdx explore --map plans/plan-181.yaml --method greedy --start 23.25,1.05,0.4491392346937104 --seed 1182632 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=338.00000000000006 --max-time 1521.0
# mexplore: timeout, coverage 0.934 (bound 0.995)
gvdx explore --map plans/plan-181.yaml --method mexplore --start 23.25,1.05,0.4491392346937104 --seed 1182632 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=338.00000000000006 --max-time 1521.0
# rrt: finished, coverage 0.929 (bound 0.995)
gvdx explore --map plans/plan-181.yaml --method rrt --start 23.25,1.05,0.4491392346937104 --seed 1182632 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=338.00000000000006 --max-time 1521.0
# nearest: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-183.yaml --method nearest --start 31.05,3.5500000000000003,1.5067616114746336 --seed 1184650 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=630.6666666666666 --max-time 3714.0
# greedy: timeout, coverage 0.923 (bound 1.000)
gvdx explore --map plans/plan-183.yaml --method greedy --start 31.05,3.5500000000000003,1.5067616114746336 --seed 1184650 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=630.6666666666666 --max-time 3714.0
# rrt: timeout, coverage 0.731 (bound 1.000)
gvdx explore --map plans/plan-183.yaml --method rrt --start 31.05,3.5500000000000003,1.5067616114746336 --seed 1184650 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=630.6666666666666 --max-time 3714.0
# nearest: timeout, coverage 0.788 (bound 0.893)
gvdx explore --map plans/plan-183.yaml --method nearest --start 31.05,3.5500000000000003,1.5067616114746336 --seed 1184650 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=630.6666666666666 --max-time 3714.0
# greedy: timeout, coverage 0.759 (bound 0.893)
gvdx explore --map plans/plan-183.yaml --method greedy --start 31.05,3.5500000000000003,1.5067616114746336 --seed 1184650 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=630.6666666666666 --max-time 3714.0
# rrt: timeout, coverage 0.822 (bound 0.893)
gvdx explore --map plans/plan-183.yaml --method rrt --start 31.05,3.5500000000000003,1.5067616114746336 --seed 1184650 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=630.6666666666666 --max-time 3714.0
# greedy: timeout, coverage 0.574 (bound 1.000)
gvdx explore --map plans/plan-184.yaml --method greedy --start 19.25,4.95,-2.5489921009582788 --seed 1185659 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1215.42
# mexplore: timeout, coverage 0.987 (bound 1.000)
gvdx explore --map plans/plan-184.yaml --method mexplore --start 19.25,4.95,-2.5489921009582788 --seed 1185659 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1215.42
# rrt: timeout, coverage 0.481 (bound 1.000)
gvdx explore --map plans/plan-184.yaml --method rrt --start 19.25,4.95,-2.5489921009582788 --seed 1185659 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1215.42
# greedy: timeout, coverage 0.474 (bound 1.000)
gvdx explore --map plans/plan-184.yaml --method greedy --start 19.25,4.95,-2.5489921009582788 --seed 1185659 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1215.42
# rrt: timeout, coverage 0.481 (bound 1.000)
gvdx explore --map plans/plan-184.yaml --method rrt --start 19.25,4.95,-2.5489921009582788 --seed 1185659 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1215.42
# greedy: timeout, coverage 0.848 (bound 0.966)
gvdx explore --map plans/plan-185.yaml --method greedy --start 4.65,12.950000000000001,3.07020454467089 --seed 1186668 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1068.1200000000001
# greedy: timeout, coverage 0.967 (bound 1.000)
gvdx explore --map plans/plan-191.yaml --method greedy --start 21.85,22.35,1.529618443880036 --seed 1192722 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=416.0 --max-time 2038.5
# greedy: timeout, coverage 0.918 (bound 0.986)
gvdx explore --map plans/plan-191.yaml --method greedy --start 21.85,22.35,1.529618443880036 --seed 1192722 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=416.0 --max-time 2038.5
# nearest: timeout, coverage 0.869 (bound 1.000)
gvdx explore --map plans/plan-192.yaml --method nearest --start 10.15,20.25,-1.916548215980675 --seed 1193731 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=351.33333333333337 --max-time 1637.8799999999999
# greedy: timeout, coverage 0.611 (bound 1.000)
gvdx explore --map plans/plan-192.yaml --method greedy --start 10.15,20.25,-1.916548215980675 --seed 1193731 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=351.33333333333337 --max-time 1637.8799999999999
# mexplore: stuck, coverage 0.463 (bound 1.000)
gvdx explore --map plans/plan-192.yaml --method mexplore --start 10.15,20.25,-1.916548215980675 --seed 1193731 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=351.33333333333337 --max-time 1637.8799999999999
# rrt: finished, coverage 0.497 (bound 1.000)
gvdx explore --map plans/plan-192.yaml --method rrt --start 10.15,20.25,-1.916548215980675 --seed 1193731 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=351.33333333333337 --max-time 1637.8799999999999
# nearest: timeout, coverage 0.537 (bound 1.000)
gvdx explore --map plans/plan-192.yaml --method nearest --start 10.15,20.25,-1.916548215980675 --seed 1193731 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=351.33333333333337 --max-time 1637.8799999999999
# greedy: timeout, coverage 0.514 (bound 1.000)
gvdx explore --map plans/plan-192.yaml --method greedy --start 10.15,20.25,-1.916548215980675 --seed 1193731 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=351.33333333333337 --max-time 1637.8799999999999
# mexplore: stuck, coverage 0.417 (bound 1.000)
gvdx explore --map plans/plan-192.yaml --method mexplore --start 10.15,20.25,-1.916548215980675 --seed 1193731 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=351.33333333333337 --max-time 1637.8799999999999
# rrt: timeout, coverage 0.525 (bound 1.000)
gvdx explore --map plans/plan-192.yaml --method rrt --start 10.15,20.25,-1.916548215980675 --seed 1193731 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=351.33333333333337 --max-time 1637.8799999999999
# greedy: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-199.yaml --method greedy --start 18.650000000000002,16.35,-0.30731940671777913 --seed 1200794 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1255.1999999999998
# greedy: timeout, coverage 0.929 (bound 0.999)
gvdx explore --map plans/plan-199.yaml --method greedy --start 18.650000000000002,16.35,-0.30731940671777913 --seed 1200794 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1255.1999999999998
# rrt: finished, coverage 0.560 (bound 1.000)
gvdx explore --map plans/plan-200.yaml --method rrt --start 21.75,2.75,-2.2194769816482274 --seed 1201803 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=338.00000000000006 --max-time 1546.08
# greedy: timeout, coverage 0.877 (bound 0.976)
gvdx explore --map plans/plan-202.yaml --method greedy --start 2.6500000000000004,0.65,-1.952293441759166 --seed 1203821 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1007.1599999999999
# greedy: timeout, coverage 0.846 (bound 0.974)
gvdx explore --map plans/plan-202.yaml --method greedy --start 2.6500000000000004,0.65,-1.952293441759166 --seed 1203821 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1007.1599999999999
# mexplore: stuck, coverage 0.567 (bound 0.974)
gvdx explore --map plans/plan-202.yaml --method mexplore --start 2.6500000000000004,0.65,-1.952293441759166 --seed 1203821 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1007.1599999999999
# rrt: timeout, coverage 0.770 (bound 0.974)
gvdx explore --map plans/plan-202.yaml --method rrt --start 2.6500000000000004,0.65,-1.952293441759166 --seed 1203821 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1007.1599999999999
# greedy: timeout, coverage 0.993 (bound 1.000)
gvdx explore --map plans/plan-206.yaml --method greedy --start 31.05,19.75,-1.3332281750990425 --seed 1207857 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=640.6666666666666 --max-time 3849.0
# mexplore: stuck, coverage 0.860 (bound 1.000)
gvdx explore --map plans/plan-206.yaml --method mexplore --start 31.05,19.75,-1.3332281750990425 --seed 1207857 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=640.6666666666666 --max-time 3849.0
# rrt: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-206.yaml --method rrt --start 31.05,19.75,-1.3332281750990425 --seed 1207857 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=640.6666666666666 --max-time 3849.0
# nearest: timeout, coverage 0.914 (bound 1.000)
gvdx explore --map plans/plan-206.yaml --method nearest --start 31.05,19.75,-1.3332281750990425 --seed 1207857 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=640.6666666666666 --max-time 3849.0
# greedy: timeout, coverage 0.908 (bound 1.000)
gvdx explore --map plans/plan-206.yaml --method greedy --start 31.05,19.75,-1.3332281750990425 --seed 1207857 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=640.6666666666666 --max-time 3849.0
# mexplore: stuck, coverage 0.876 (bound 1.000)
gvdx explore --map plans/plan-206.yaml --method mexplore --start 31.05,19.75,-1.3332281750990425 --seed 1207857 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=640.6666666666666 --max-time 3849.0
# rrt: timeout, coverage 0.891 (bound 1.000)
gvdx explore --map plans/plan-206.yaml --method rrt --start 31.05,19.75,-1.3332281750990425 --seed 1207857 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=640.6666666666666 --max-time 3849.0
# greedy: timeout, coverage 0.980 (bound 1.000)
gvdx explore --map plans/plan-209.yaml --method greedy --start 35.25,0.9500000000000001,2.3931738961479594 --seed 1210884 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=453.33333333333337 --max-time 2286.96
# mexplore: stuck, coverage 0.956 (bound 1.000)
gvdx explore --map plans/plan-209.yaml --method mexplore --start 35.25,0.9500000000000001,2.3931738961479594 --seed 1210884 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=453.33333333333337 --max-time 2286.96
# rrt: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-209.yaml --method rrt --start 35.25,0.9500000000000001,2.3931738961479594 --seed 1210884 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=453.33333333333337 --max-time 2286.96
# greedy: timeout, coverage 0.935 (bound 1.000)
gvdx explore --map plans/plan-209.yaml --method greedy --start 35.25,0.9500000000000001,2.3931738961479594 --seed 1210884 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=453.33333333333337 --max-time 2286.96
# nearest: timeout, coverage 0.671 (bound 0.983)
gvdx explore --map plans/plan-211.yaml --method nearest --start 33.550000000000004,27.05,-2.2816794744256423 --seed 1212902 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=713.3333333333334 --max-time 4830.0
# greedy: timeout, coverage 0.816 (bound 0.983)
gvdx explore --map plans/plan-211.yaml --method greedy --start 33.550000000000004,27.05,-2.2816794744256423 --seed 1212902 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=713.3333333333334 --max-time 4830.0
# mexplore: stuck, coverage 0.443 (bound 0.983)
gvdx explore --map plans/plan-211.yaml --method mexplore --start 33.550000000000004,27.05,-2.2816794744256423 --seed 1212902 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=713.3333333333334 --max-time 4830.0
# rrt: timeout, coverage 0.752 (bound 0.983)
gvdx explore --map plans/plan-211.yaml --method rrt --start 33.550000000000004,27.05,-2.2816794744256423 --seed 1212902 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=713.3333333333334 --max-time 4830.0
# greedy: timeout, coverage 0.696 (bound 0.743)
gvdx explore --map plans/plan-212.yaml --method greedy --start 25.650000000000002,14.950000000000001,0.05519046491237711 --seed 1213911 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=419.3333333333333 --max-time 2082.57
# rrt: timeout, coverage 0.704 (bound 0.743)
gvdx explore --map plans/plan-212.yaml --method rrt --start 25.650000000000002,14.950000000000001,0.05519046491237711 --seed 1213911 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=419.3333333333333 --max-time 2082.57
# nearest: timeout, coverage 0.800 (bound 0.800)
gvdx explore --map plans/plan-213.yaml --method nearest --start 54.95,27.05,-2.8324153870653337 --seed 1214920 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=623.3333333333334 --max-time 3732.81
# greedy: timeout, coverage 0.714 (bound 0.800)
gvdx explore --map plans/plan-213.yaml --method greedy --start 54.95,27.05,-2.8324153870653337 --seed 1214920 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=623.3333333333334 --max-time 3732.81
# greedy: timeout, coverage 0.748 (bound 0.751)
gvdx explore --map plans/plan-215.yaml --method greedy --start 10.65,9.35,-1.6802761207125265 --seed 1216938 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=546.6666666666667 --max-time 3116.64
# nearest: stuck, coverage 0.306 (bound 0.592)
gvdx explore --map plans/plan-215.yaml --method nearest --start 10.65,9.35,-1.6802761207125265 --seed 1216938 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=546.6666666666667 --max-time 3116.64
# greedy: stuck, coverage 0.320 (bound 0.592)
gvdx explore --map plans/plan-215.yaml --method greedy --start 10.65,9.35,-1.6802761207125265 --seed 1216938 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=546.6666666666667 --max-time 3116.64
# mexplore: stuck, coverage 0.559 (bound 0.592)
gvdx explore --map plans/plan-215.yaml --method mexplore --start 10.65,9.35,-1.6802761207125265 --seed 1216938 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=546.6666666666667 --max-time 3116.64
# rrt: stuck, coverage 0.327 (bound 0.592)
gvdx explore --map plans/plan-215.yaml --method rrt --start 10.65,9.35,-1.6802761207125265 --seed 1216938 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=546.6666666666667 --max-time 3116.64
# greedy: timeout, coverage 0.907 (bound 0.992)
gvdx explore --map plans/plan-220.yaml --method greedy --start 19.35,17.650000000000002,-2.1092608191828934 --seed 1221983 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=535.3333333333335 --max-time 2932.5300000000007
# rrt: timeout, coverage 0.987 (bound 0.992)
gvdx explore --map plans/plan-220.yaml --method rrt --start 19.35,17.650000000000002,-2.1092608191828934 --seed 1221983 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=535.3333333333335 --max-time 2932.5300000000007
# greedy: timeout, coverage 0.898 (bound 0.992)
gvdx explore --map plans/plan-220.yaml --method greedy --start 19.35,17.650000000000002,-2.1092608191828934 --seed 1221983 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=535.3333333333335 --max-time 2932.5300000000007
# rrt: timeout, coverage 0.906 (bound 0.992)
gvdx explore --map plans/plan-220.yaml --method rrt --start 19.35,17.650000000000002,-2.1092608191828934 --seed 1221983 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=535.3333333333335 --max-time 2932.5300000000007
# nearest: timeout, coverage 0.832 (bound 0.839)
gvdx explore --map plans/plan-222.yaml --method nearest --start 34.45,15.350000000000001,2.291109679264655 --seed 1224001 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=709.3333333333334 --max-time 4776.0
# greedy: timeout, coverage 0.804 (bound 0.839)
gvdx explore --map plans/plan-222.yaml --method greedy --start 34.45,15.350000000000001,2.291109679264655 --seed 1224001 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=709.3333333333334 --max-time 4776.0
# rrt: timeout, coverage 0.825 (bound 0.839)
gvdx explore --map plans/plan-222.yaml --method rrt --start 34.45,15.350000000000001,2.291109679264655 --seed 1224001 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=709.3333333333334 --max-time 4776.0
# nearest: timeout, coverage 0.736 (bound 0.788)
gvdx explore --map plans/plan-222.yaml --method nearest --start 34.45,15.350000000000001,2.291109679264655 --seed 1224001 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=709.3333333333334 --max-time 4776.0
# greedy: timeout, coverage 0.707 (bound 0.788)
gvdx explore --map plans/plan-222.yaml --method greedy --start 34.45,15.350000000000001,2.291109679264655 --seed 1224001 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=709.3333333333334 --max-time 4776.0
# mexplore: stuck, coverage 0.528 (bound 0.788)
gvdx explore --map plans/plan-222.yaml --method mexplore --start 34.45,15.350000000000001,2.291109679264655 --seed 1224001 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=709.3333333333334 --max-time 4776.0
# rrt: timeout, coverage 0.644 (bound 0.788)
gvdx explore --map plans/plan-222.yaml --method rrt --start 34.45,15.350000000000001,2.291109679264655 --seed 1224001 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=709.3333333333334 --max-time 4776.0
# greedy: timeout, coverage 0.958 (bound 1.000)
gvdx explore --map plans/plan-223.yaml --method greedy --start 2.15,38.650000000000006,-2.979556759878181 --seed 1225010 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=659.3333333333334 --max-time 4101.0
# rrt: timeout, coverage 0.974 (bound 1.000)
gvdx explore --map plans/plan-223.yaml --method rrt --start 2.15,38.650000000000006,-2.979556759878181 --seed 1225010 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=659.3333333333334 --max-time 4101.0
# greedy: timeout, coverage 0.955 (bound 1.000)
gvdx explore --map plans/plan-223.yaml --method greedy --start 2.15,38.650000000000006,-2.979556759878181 --seed 1225010 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=659.3333333333334 --max-time 4101.0
# rrt: timeout, coverage 0.905 (bound 1.000)
gvdx explore --map plans/plan-223.yaml --method rrt --start 2.15,38.650000000000006,-2.979556759878181 --seed 1225010 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=659.3333333333334 --max-time 4101.0
# greedy: timeout, coverage 0.997 (bound 1.000)
gvdx explore --map plans/plan-227.yaml --method greedy --start 16.45,32.050000000000004,-3.0145560403152154 --seed 1229046 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=460.66666666666663 --max-time 2368.3199999999997
# greedy: timeout, coverage 0.937 (bound 1.000)
gvdx explore --map plans/plan-227.yaml --method greedy --start 16.45,32.050000000000004,-3.0145560403152154 --seed 1229046 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=460.66666666666663 --max-time 2368.3199999999997
# nearest: timeout, coverage 0.858 (bound 1.000)
gvdx explore --map plans/plan-228.yaml --method nearest --start 26.150000000000002,16.75,2.8947969179966258 --seed 1230055 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=341.33333333333337 --max-time 1554.0
# greedy: timeout, coverage 0.762 (bound 1.000)
gvdx explore --map plans/plan-228.yaml --method greedy --start 26.150000000000002,16.75,2.8947969179966258 --seed 1230055 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=341.33333333333337 --max-time 1554.0
# mexplore: stuck, coverage 0.651 (bound 1.000)
gvdx explore --map plans/plan-228.yaml --method mexplore --start 26.150000000000002,16.75,2.8947969179966258 --seed 1230055 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=341.33333333333337 --max-time 1554.0
# rrt: finished, coverage 0.206 (bound 1.000)
gvdx explore --map plans/plan-228.yaml --method rrt --start 26.150000000000002,16.75,2.8947969179966258 --seed 1230055 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=341.33333333333337 --max-time 1554.0
# greedy: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-229.yaml --method greedy --start 18.05,30.05,-1.4310593347988203 --seed 1231064 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=566.6666666666667 --max-time 3153.315
# nearest: timeout, coverage 0.954 (bound 1.000)
gvdx explore --map plans/plan-229.yaml --method nearest --start 18.05,30.05,-1.4310593347988203 --seed 1231064 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=566.6666666666667 --max-time 3153.315
# greedy: timeout, coverage 0.956 (bound 1.000)
gvdx explore --map plans/plan-229.yaml --method greedy --start 18.05,30.05,-1.4310593347988203 --seed 1231064 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=566.6666666666667 --max-time 3153.315
# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-233.yaml --method nearest --start 22.950000000000003,50.35,-0.21130133097100634 --seed 1235100 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=634.0 --max-time 3824.55
# greedy: timeout, coverage 0.891 (bound 1.000)
gvdx explore --map plans/plan-233.yaml --method greedy --start 22.950000000000003,50.35,-0.21130133097100634 --seed 1235100 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=634.0 --max-time 3824.55
# rrt: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-233.yaml --method rrt --start 22.950000000000003,50.35,-0.21130133097100634 --seed 1235100 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=634.0 --max-time 3824.55
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-235.yaml --method greedy --start 29.950000000000003,19.05,2.8905664137961287 --seed 1237118 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=380.0 --max-time 1791.9150000000002
# nearest: stuck, coverage 0.949 (bound 1.000)
gvdx explore --map plans/plan-235.yaml --method nearest --start 29.950000000000003,19.05,2.8905664137961287 --seed 1237118 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=380.0 --max-time 1791.9150000000002
# greedy: timeout, coverage 0.948 (bound 1.000)
gvdx explore --map plans/plan-235.yaml --method greedy --start 29.950000000000003,19.05,2.8905664137961287 --seed 1237118 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=380.0 --max-time 1791.9150000000002
# greedy: timeout, coverage 0.997 (bound 1.000)
gvdx explore --map plans/plan-236.yaml --method greedy --start 22.25,2.45,1.0539480138199329 --seed 1238127 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=396.00000000000006 --max-time 1849.635
# rrt: timeout, coverage 0.872 (bound 1.000)
gvdx explore --map plans/plan-236.yaml --method rrt --start 22.25,2.45,1.0539480138199329 --seed 1238127 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=396.00000000000006 --max-time 1849.635
# nearest: stuck, coverage 0.939 (bound 1.000)
gvdx explore --map plans/plan-236.yaml --method nearest --start 22.25,2.45,1.0539480138199329 --seed 1238127 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=396.00000000000006 --max-time 1849.635
# greedy: timeout, coverage 0.939 (bound 1.000)
gvdx explore --map plans/plan-236.yaml --method greedy --start 22.25,2.45,1.0539480138199329 --seed 1238127 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=396.00000000000006 --max-time 1849.635
# rrt: timeout, coverage 0.620 (bound 1.000)
gvdx explore --map plans/plan-236.yaml --method rrt --start 22.25,2.45,1.0539480138199329 --seed 1238127 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=396.00000000000006 --max-time 1849.635
# greedy: timeout, coverage 0.985 (bound 1.000)
gvdx explore --map plans/plan-238.yaml --method greedy --start 15.65,41.150000000000006,0.8424361328161649 --seed 1240145 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=618.0 --max-time 3762.0
# nearest: timeout, coverage 0.948 (bound 1.000)
gvdx explore --map plans/plan-238.yaml --method nearest --start 15.65,41.150000000000006,0.8424361328161649 --seed 1240145 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=618.0 --max-time 3762.0
# greedy: timeout, coverage 0.827 (bound 1.000)
gvdx explore --map plans/plan-238.yaml --method greedy --start 15.65,41.150000000000006,0.8424361328161649 --seed 1240145 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=618.0 --max-time 3762.0
# mexplore: stuck, coverage 0.324 (bound 1.000)
gvdx explore --map plans/plan-238.yaml --method mexplore --start 15.65,41.150000000000006,0.8424361328161649 --seed 1240145 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=618.0 --max-time 3762.0
# nearest: finished, coverage 0.989 (bound 0.997)
gvdx explore --map plans/plan-239.yaml --method nearest --start 10.25,11.05,-1.306486152208584 --seed 1241154 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=380.0 --max-time 1764.375
# greedy: timeout, coverage 0.963 (bound 0.997)
gvdx explore --map plans/plan-239.yaml --method greedy --start 10.25,11.05,-1.306486152208584 --seed 1241154 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=380.0 --max-time 1764.375
# mexplore: finished, coverage 0.989 (bound 0.997)
gvdx explore --map plans/plan-239.yaml --method mexplore --start 10.25,11.05,-1.306486152208584 --seed 1241154 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=380.0 --max-time 1764.375
# nearest: finished, coverage 0.933 (bound 0.996)
gvdx explore --map plans/plan-239.yaml --method nearest --start 10.25,11.05,-1.306486152208584 --seed 1241154 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=380.0 --max-time 1764.375
# greedy: timeout, coverage 0.933 (bound 0.996)
gvdx explore --map plans/plan-239.yaml --method greedy --start 10.25,11.05,-1.306486152208584 --seed 1241154 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=380.0 --max-time 1764.375
# mexplore: finished, coverage 0.933 (bound 0.996)
gvdx explore --map plans/plan-239.yaml --method mexplore --start 10.25,11.05,-1.306486152208584 --seed 1241154 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=380.0 --max-time 1764.375
# rrt: finished, coverage 0.935 (bound 0.996)
gvdx explore --map plans/plan-239.yaml --method rrt --start 10.25,11.05,-1.306486152208584 --seed 1241154 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=380.0 --max-time 1764.375
# mexplore: finished, coverage 0.817 (bound 1.000)
gvdx explore --map plans/plan-240.yaml --method mexplore --start 10.65,8.35,0.234380132998961 --seed 1242163 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 910.47
# nearest: timeout, coverage 0.789 (bound 0.981)
gvdx explore --map plans/plan-241.yaml --method nearest --start 17.55,34.050000000000004,-2.7606537270757476 --seed 1243172 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=703.3333333333334 --max-time 4760.79
# greedy: timeout, coverage 0.861 (bound 0.981)
gvdx explore --map plans/plan-241.yaml --method greedy --start 17.55,34.050000000000004,-2.7606537270757476 --seed 1243172 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=703.3333333333334 --max-time 4760.79
# mexplore: stuck, coverage 0.898 (bound 0.981)
gvdx explore --map plans/plan-241.yaml --method mexplore --start 17.55,34.050000000000004,-2.7606537270757476 --seed 1243172 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=703.3333333333334 --max-time 4760.79
# rrt: timeout, coverage 0.821 (bound 0.981)
gvdx explore --map plans/plan-241.yaml --method rrt --start 17.55,34.050000000000004,-2.7606537270757476 --seed 1243172 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=703.3333333333334 --max-time 4760.79
# nearest: stuck, coverage 0.495 (bound 0.535)
gvdx explore --map plans/plan-241.yaml --method nearest --start 17.55,34.050000000000004,-2.7606537270757476 --seed 1243172 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=703.3333333333334 --max-time 4760.79
# greedy: timeout, coverage 0.479 (bound 0.535)
gvdx explore --map plans/plan-241.yaml --method greedy --start 17.55,34.050000000000004,-2.7606537270757476 --seed 1243172 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=703.3333333333334 --max-time 4760.79
# mexplore: stuck, coverage 0.485 (bound 0.535)
gvdx explore --map plans/plan-241.yaml --method mexplore --start 17.55,34.050000000000004,-2.7606537270757476 --seed 1243172 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=703.3333333333334 --max-time 4760.79
# rrt: timeout, coverage 0.484 (bound 0.535)
gvdx explore --map plans/plan-241.yaml --method rrt --start 17.55,34.050000000000004,-2.7606537270757476 --seed 1243172 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=703.3333333333334 --max-time 4760.79
# greedy: timeout, coverage 0.734 (bound 0.898)
gvdx explore --map plans/plan-242.yaml --method greedy --start 46.25,31.35,-1.1753114502627333 --seed 1244181 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=780.6666666666666 --max-time 5739.0
# mexplore: stuck, coverage 0.728 (bound 0.898)
gvdx explore --map plans/plan-242.yaml --method mexplore --start 46.25,31.35,-1.1753114502627333 --seed 1244181 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=780.6666666666666 --max-time 5739.0
# rrt: timeout, coverage 0.819 (bound 0.898)
gvdx explore --map plans/plan-242.yaml --method rrt --start 46.25,31.35,-1.1753114502627333 --seed 1244181 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=780.6666666666666 --max-time 5739.0
# nearest: timeout, coverage 0.641 (bound 0.709)
gvdx explore --map plans/plan-242.yaml --method nearest --start 46.25,31.35,-1.1753114502627333 --seed 1244181 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=780.6666666666666 --max-time 5739.0
# greedy: timeout, coverage 0.584 (bound 0.709)
gvdx explore --map plans/plan-242.yaml --method greedy --start 46.25,31.35,-1.1753114502627333 --seed 1244181 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=780.6666666666666 --max-time 5739.0
# mexplore: stuck, coverage 0.499 (bound 0.709)
gvdx explore --map plans/plan-242.yaml --method mexplore --start 46.25,31.35,-1.1753114502627333 --seed 1244181 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=780.6666666666666 --max-time 5739.0
# rrt: timeout, coverage 0.625 (bound 0.709)
gvdx explore --map plans/plan-242.yaml --method rrt --start 46.25,31.35,-1.1753114502627333 --seed 1244181 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=780.6666666666666 --max-time 5739.0
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-243.yaml --method greedy --start 8.950000000000001,5.15,-0.5202925611449056 --seed 1245190 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1246.065
# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-244.yaml --method nearest --start 42.75,6.45,0.26609951819715505 --seed 1246199 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=680.0 --max-time 4380.0
# greedy: timeout, coverage 0.949 (bound 1.000)
gvdx explore --map plans/plan-244.yaml --method greedy --start 42.75,6.45,0.26609951819715505 --seed 1246199 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=680.0 --max-time 4380.0
# rrt: finished, coverage 0.034 (bound 1.000)
gvdx explore --map plans/plan-244.yaml --method rrt --start 42.75,6.45,0.26609951819715505 --seed 1246199 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=680.0 --max-time 4380.0
# nearest: timeout, coverage 0.720 (bound 0.966)
gvdx explore --map plans/plan-244.yaml --method nearest --start 42.75,6.45,0.26609951819715505 --seed 1246199 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=680.0 --max-time 4380.0
# greedy: timeout, coverage 0.830 (bound 0.966)
gvdx explore --map plans/plan-244.yaml --method greedy --start 42.75,6.45,0.26609951819715505 --seed 1246199 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=680.0 --max-time 4380.0
# mexplore: stuck, coverage 0.557 (bound 0.966)
gvdx explore --map plans/plan-244.yaml --method mexplore --start 42.75,6.45,0.26609951819715505 --seed 1246199 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=680.0 --max-time 4380.0
# greedy: timeout, coverage 0.991 (bound 1.000)
gvdx explore --map plans/plan-246.yaml --method greedy --start 16.150000000000002,4.55,-0.2854812842351033 --seed 1248217 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=519.3333333333334 --max-time 2848.5600000000004
# greedy: timeout, coverage 0.863 (bound 1.000)
gvdx explore --map plans/plan-246.yaml --method greedy --start 16.150000000000002,4.55,-0.2854812842351033 --seed 1248217 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=519.3333333333334 --max-time 2848.5600000000004
# greedy: timeout, coverage 0.914 (bound 1.000)
gvdx explore --map plans/plan-247.yaml --method greedy --start 24.150000000000002,39.95,1.1842021498069952 --seed 1249226 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=573.3333333333334 --max-time 3370.9649999999997
# rrt: finished, coverage 0.880 (bound 1.000)
gvdx explore --map plans/plan-247.yaml --method rrt --start 24.150000000000002,39.95,1.1842021498069952 --seed 1249226 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=573.3333333333334 --max-time 3370.9649999999997
# nearest: timeout, coverage 0.929 (bound 1.000)
gvdx explore --map plans/plan-247.yaml --method nearest --start 24.150000000000002,39.95,1.1842021498069952 --seed 1249226 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=573.3333333333334 --max-time 3370.9649999999997
# greedy: timeout, coverage 0.833 (bound 1.000)
gvdx explore --map plans/plan-247.yaml --method greedy --start 24.150000000000002,39.95,1.1842021498069952 --seed 1249226 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=573.3333333333334 --max-time 3370.9649999999997
# mexplore: stuck, coverage 0.931 (bound 1.000)
gvdx explore --map plans/plan-247.yaml --method mexplore --start 24.150000000000002,39.95,1.1842021498069952 --seed 1249226 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=573.3333333333334 --max-time 3370.9649999999997
# rrt: finished, coverage 0.431 (bound 1.000)
gvdx explore --map plans/plan-247.yaml --method rrt --start 24.150000000000002,39.95,1.1842021498069952 --seed 1249226 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=573.3333333333334 --max-time 3370.9649999999997
# greedy: timeout, coverage 0.873 (bound 1.000)
gvdx explore --map plans/plan-248.yaml --method greedy --start 5.45,11.65,-2.02865632336208 --seed 1250235 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 977.7149999999999
# rrt: timeout, coverage 0.988 (bound 1.000)
gvdx explore --map plans/plan-248.yaml --method rrt --start 5.45,11.65,-2.02865632336208 --seed 1250235 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 977.7149999999999
# greedy: timeout, coverage 0.998 (bound 1.000)
gvdx explore --map plans/plan-250.yaml --method greedy --start 15.75,20.150000000000002,-1.4158184987168847 --seed 1252253 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=362.0 --max-time 1585.53
# nearest: stuck, coverage 0.933 (bound 0.996)
gvdx explore --map plans/plan-250.yaml --method nearest --start 15.75,20.150000000000002,-1.4158184987168847 --seed 1252253 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=362.0 --max-time 1585.53
# greedy: timeout, coverage 0.932 (bound 0.996)
gvdx explore --map plans/plan-250.yaml --method greedy --start 15.75,20.150000000000002,-1.4158184987168847 --seed 1252253 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=362.0 --max-time 1585.53
# mexplore: finished, coverage 0.931 (bound 0.996)
gvdx explore --map plans/plan-250.yaml --method mexplore --start 15.75,20.150000000000002,-1.4158184987168847 --seed 1252253 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=362.0 --max-time 1585.53
# rrt: finished, coverage 0.931 (bound 0.996)
gvdx explore --map plans/plan-250.yaml --method rrt --start 15.75,20.150000000000002,-1.4158184987168847 --seed 1252253 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=362.0 --max-time 1585.53
# greedy: timeout, coverage 0.540 (bound 0.544)
gvdx explore --map plans/plan-252.yaml --method greedy --start 10.05,4.05,1.856309134363304 --seed 1254271 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=496.00000000000006 --max-time 2579.76
# nearest: timeout, coverage 0.424 (bound 0.470)
gvdx explore --map plans/plan-252.yaml --method nearest --start 10.05,4.05,1.856309134363304 --seed 1254271 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=496.00000000000006 --max-time 2579.76
# greedy: timeout, coverage 0.421 (bound 0.470)
gvdx explore --map plans/plan-252.yaml --method greedy --start 10.05,4.05,1.856309134363304 --seed 1254271 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=496.00000000000006 --max-time 2579.76
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-253.yaml --method greedy --start 12.850000000000001,2.5500000000000003,1.870467124516578 --seed 1255280 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 850.5
# rrt: timeout, coverage 0.836 (bound 1.000)
gvdx explore --map plans/plan-253.yaml --method rrt --start 12.850000000000001,2.5500000000000003,1.870467124516578 --seed 1255280 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 850.5
# greedy: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-255.yaml --method greedy --start 22.150000000000002,14.55,1.4129729762640553 --seed 1257298 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=444.6666666666667 --max-time 2267.7
# nearest: timeout, coverage 0.889 (bound 0.968)
gvdx explore --map plans/plan-255.yaml --method nearest --start 22.150000000000002,14.55,1.4129729762640553 --seed 1257298 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=444.6666666666667 --max-time 2267.7
# greedy: timeout, coverage 0.741 (bound 0.968)
gvdx explore --map plans/plan-255.yaml --method greedy --start 22.150000000000002,14.55,1.4129729762640553 --seed 1257298 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=444.6666666666667 --max-time 2267.7
# rrt: timeout, coverage 0.894 (bound 0.968)
gvdx explore --map plans/plan-255.yaml --method rrt --start 22.150000000000002,14.55,1.4129729762640553 --seed 1257298 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=444.6666666666667 --max-time 2267.7
# nearest: timeout, coverage 0.983 (bound 0.986)
gvdx explore --map plans/plan-256.yaml --method nearest --start 19.650000000000002,42.150000000000006,-2.165644419585613 --seed 1258307 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=577.3333333333334 --max-time 3166.5750000000003
# greedy: timeout, coverage 0.858 (bound 0.986)
gvdx explore --map plans/plan-256.yaml --method greedy --start 19.650000000000002,42.150000000000006,-2.165644419585613 --seed 1258307 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=577.3333333333334 --max-time 3166.5750000000003
# rrt: timeout, coverage 0.906 (bound 0.986)
gvdx explore --map plans/plan-256.yaml --method rrt --start 19.650000000000002,42.150000000000006,-2.165644419585613 --seed 1258307 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=577.3333333333334 --max-time 3166.5750000000003
# nearest: timeout, coverage 0.900 (bound 0.970)
gvdx explore --map plans/plan-256.yaml --method nearest --start 19.650000000000002,42.150000000000006,-2.165644419585613 --seed 1258307 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=577.3333333333334 --max-time 3166.5750000000003
# greedy: timeout, coverage 0.806 (bound 0.970)
gvdx explore --map plans/plan-256.yaml --method greedy --start 19.650000000000002,42.150000000000006,-2.165644419585613 --seed 1258307 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=577.3333333333334 --max-time 3166.5750000000003
# mexplore: stuck, coverage 0.503 (bound 0.970)
gvdx explore --map plans/plan-256.yaml --method mexplore --start 19.650000000000002,42.150000000000006,-2.165644419585613 --seed 1258307 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=577.3333333333334 --max-time 3166.5750000000003
# rrt: timeout, coverage 0.881 (bound 0.970)
gvdx explore --map plans/plan-256.yaml --method rrt --start 19.650000000000002,42.150000000000006,-2.165644419585613 --seed 1258307 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=577.3333333333334 --max-time 3166.5750000000003
# rrt: finished, coverage 0.921 (bound 1.000)
gvdx explore --map plans/plan-258.yaml --method rrt --start 8.05,12.450000000000001,1.0471618990026208 --seed 1260325 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1188.0
# greedy: timeout, coverage 0.919 (bound 0.992)
gvdx explore --map plans/plan-258.yaml --method greedy --start 8.05,12.450000000000001,1.0471618990026208 --seed 1260325 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1188.0
# mexplore: stuck, coverage 0.749 (bound 0.992)
gvdx explore --map plans/plan-258.yaml --method mexplore --start 8.05,12.450000000000001,1.0471618990026208 --seed 1260325 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1188.0
# rrt: stuck, coverage 0.774 (bound 0.992)
gvdx explore --map plans/plan-258.yaml --method rrt --start 8.05,12.450000000000001,1.0471618990026208 --seed 1260325 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1188.0
# greedy: timeout, coverage 0.949 (bound 1.000)
gvdx explore --map plans/plan-259.yaml --method greedy --start 3.85,15.75,2.8198716839269 --seed 1261334 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1278.18
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-260.yaml --method greedy --start 11.850000000000001,0.55,2.077735814247344 --seed 1262343 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1243.455
# greedy: timeout, coverage 0.931 (bound 1.000)
gvdx explore --map plans/plan-260.yaml --method greedy --start 11.850000000000001,0.55,2.077735814247344 --seed 1262343 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1243.455
# greedy: timeout, coverage 0.725 (bound 1.000)
gvdx explore --map plans/plan-261.yaml --method greedy --start 3.45,12.75,0.6660959346288018 --seed 1263352 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1148.7599999999998
# rrt: timeout, coverage 0.697 (bound 1.000)
gvdx explore --map plans/plan-261.yaml --method rrt --start 3.45,12.75,0.6660959346288018 --seed 1263352 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1148.7599999999998
# nearest: timeout, coverage 0.603 (bound 0.660)
gvdx explore --map plans/plan-261.yaml --method nearest --start 3.45,12.75,0.6660959346288018 --seed 1263352 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1148.7599999999998
# greedy: timeout, coverage 0.589 (bound 0.660)
gvdx explore --map plans/plan-261.yaml --method greedy --start 3.45,12.75,0.6660959346288018 --seed 1263352 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1148.7599999999998
# rrt: stuck, coverage 0.518 (bound 0.660)
gvdx explore --map plans/plan-261.yaml --method rrt --start 3.45,12.75,0.6660959346288018 --seed 1263352 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1148.7599999999998
# greedy: timeout, coverage 0.918 (bound 1.000)
gvdx explore --map plans/plan-262.yaml --method greedy --start 20.25,12.950000000000001,-3.086429958747318 --seed 1264361 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1253.625
# rrt: finished, coverage 0.714 (bound 1.000)
gvdx explore --map plans/plan-262.yaml --method rrt --start 20.25,12.950000000000001,-3.086429958747318 --seed 1264361 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1253.625
# greedy: timeout, coverage 0.930 (bound 1.000)
gvdx explore --map plans/plan-263.yaml --method greedy --start 3.25,3.5500000000000003,-1.0666025336825786 --seed 1265370 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 865.2
# rrt: finished, coverage 0.418 (bound 1.000)
gvdx explore --map plans/plan-263.yaml --method rrt --start 3.25,3.5500000000000003,-1.0666025336825786 --seed 1265370 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 865.2
# greedy: timeout, coverage 0.836 (bound 1.000)
gvdx explore --map plans/plan-263.yaml --method greedy --start 3.25,3.5500000000000003,-1.0666025336825786 --seed 1265370 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 865.2
# rrt: finished, coverage 0.393 (bound 1.000)
gvdx explore --map plans/plan-263.yaml --method rrt --start 3.25,3.5500000000000003,-1.0666025336825786 --seed 1265370 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 865.2
# greedy: timeout, coverage 0.900 (bound 1.000)
gvdx explore --map plans/plan-267.yaml --method greedy --start 8.65,6.75,1.2651066109668658 --seed 1269406 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 812.1
# greedy: timeout, coverage 0.998 (bound 1.000)
gvdx explore --map plans/plan-268.yaml --method greedy --start 5.95,16.55,-0.17224720403543747 --seed 1270415 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 992.04
# greedy: timeout, coverage 0.935 (bound 1.000)
gvdx explore --map plans/plan-268.yaml --method greedy --start 5.95,16.55,-0.17224720403543747 --seed 1270415 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 992.04
# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-273.yaml --method nearest --start 4.65,11.350000000000001,2.38009595216202 --seed 1275460 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 897.6
# greedy: timeout, coverage 0.723 (bound 1.000)
gvdx explore --map plans/plan-273.yaml --method greedy --start 4.65,11.350000000000001,2.38009595216202 --seed 1275460 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 897.6
# rrt: timeout, coverage 0.900 (bound 1.000)
gvdx explore --map plans/plan-273.yaml --method rrt --start 4.65,11.350000000000001,2.38009595216202 --seed 1275460 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 897.6
# nearest: timeout, coverage 0.883 (bound 1.000)
gvdx explore --map plans/plan-273.yaml --method nearest --start 4.65,11.350000000000001,2.38009595216202 --seed 1275460 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 897.6
# greedy: timeout, coverage 0.887 (bound 1.000)
gvdx explore --map plans/plan-273.yaml --method greedy --start 4.65,11.350000000000001,2.38009595216202 --seed 1275460 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 897.6
# mexplore: timeout, coverage 0.878 (bound 1.000)
gvdx explore --map plans/plan-273.yaml --method mexplore --start 4.65,11.350000000000001,2.38009595216202 --seed 1275460 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 897.6
# nearest: stuck, coverage 0.925 (bound 0.989)
gvdx explore --map plans/plan-276.yaml --method nearest --start 21.450000000000003,12.15,0.3204328869871915 --seed 1278487 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1136.4
# greedy: timeout, coverage 0.928 (bound 0.989)
gvdx explore --map plans/plan-276.yaml --method greedy --start 21.450000000000003,12.15,0.3204328869871915 --seed 1278487 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1136.4
# mexplore: stuck, coverage 0.934 (bound 0.989)
gvdx explore --map plans/plan-276.yaml --method mexplore --start 21.450000000000003,12.15,0.3204328869871915 --seed 1278487 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1136.4
# nearest: timeout, coverage 0.818 (bound 0.818)
gvdx explore --map plans/plan-278.yaml --method nearest --start 23.85,7.050000000000001,2.221562399044543 --seed 1280505 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=663.3333333333334 --max-time 4155.0
# greedy: timeout, coverage 0.792 (bound 0.818)
gvdx explore --map plans/plan-278.yaml --method greedy --start 23.85,7.050000000000001,2.221562399044543 --seed 1280505 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=663.3333333333334 --max-time 4155.0
# rrt: timeout, coverage 0.769 (bound 0.818)
gvdx explore --map plans/plan-278.yaml --method rrt --start 23.85,7.050000000000001,2.221562399044543 --seed 1280505 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=663.3333333333334 --max-time 4155.0
# nearest: timeout, coverage 0.730 (bound 0.793)
gvdx explore --map plans/plan-278.yaml --method nearest --start 23.85,7.050000000000001,2.221562399044543 --seed 1280505 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=663.3333333333334 --max-time 4155.0
# greedy: timeout, coverage 0.661 (bound 0.793)
gvdx explore --map plans/plan-278.yaml --method greedy --start 23.85,7.050000000000001,2.221562399044543 --seed 1280505 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=663.3333333333334 --max-time 4155.0
# mexplore: stuck, coverage 0.733 (bound 0.793)
gvdx explore --map plans/plan-278.yaml --method mexplore --start 23.85,7.050000000000001,2.221562399044543 --seed 1280505 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=663.3333333333334 --max-time 4155.0
# rrt: timeout, coverage 0.692 (bound 0.793)
gvdx explore --map plans/plan-278.yaml --method rrt --start 23.85,7.050000000000001,2.221562399044543 --seed 1280505 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=663.3333333333334 --max-time 4155.0
# nearest: timeout, coverage 0.920 (bound 0.992)
gvdx explore --map plans/plan-279.yaml --method nearest --start 8.950000000000001,4.65,2.402203617847234 --seed 1281514 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=314.0 --max-time 1369.5
# greedy: timeout, coverage 0.791 (bound 0.992)
gvdx explore --map plans/plan-279.yaml --method greedy --start 8.950000000000001,4.65,2.402203617847234 --seed 1281514 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=314.0 --max-time 1369.5
# mexplore: stuck, coverage 0.131 (bound 0.992)
gvdx explore --map plans/plan-279.yaml --method mexplore --start 8.950000000000001,4.65,2.402203617847234 --seed 1281514 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=314.0 --max-time 1369.5
# rrt: timeout, coverage 0.892 (bound 0.992)
gvdx explore --map plans/plan-279.yaml --method rrt --start 8.950000000000001,4.65,2.402203617847234 --seed 1281514 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=314.0 --max-time 1369.5
# nearest: timeout, coverage 0.269 (bound 0.304)
gvdx explore --map plans/plan-279.yaml --method nearest --start 8.950000000000001,4.65,2.402203617847234 --seed 1281514 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=314.0 --max-time 1369.5
# greedy: timeout, coverage 0.267 (bound 0.304)
gvdx explore --map plans/plan-279.yaml --method greedy --start 8.950000000000001,4.65,2.402203617847234 --seed 1281514 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=314.0 --max-time 1369.5
# mexplore: stuck, coverage 0.259 (bound 0.304)
gvdx explore --map plans/plan-279.yaml --method mexplore --start 8.950000000000001,4.65,2.402203617847234 --seed 1281514 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=314.0 --max-time 1369.5
# rrt: timeout, coverage 0.268 (bound 0.304)
gvdx explore --map plans/plan-279.yaml --method rrt --start 8.950000000000001,4.65,2.402203617847234 --seed 1281514 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=314.0 --max-time 1369.5
# greedy: timeout, coverage 0.705 (bound 0.808)
gvdx explore --map plans/plan-280.yaml --method greedy --start 14.950000000000001,12.75,0.48206603581212315 --seed 1282523 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=679.3333333333334 --max-time 4493.4
# rrt: timeout, coverage 0.716 (bound 0.808)
gvdx explore --map plans/plan-280.yaml --method rrt --start 14.950000000000001,12.75,0.48206603581212315 --seed 1282523 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=679.3333333333334 --max-time 4493.4
# nearest: stuck, coverage 0.968 (bound 1.000)
gvdx explore --map plans/plan-286.yaml --method nearest --start 4.55,10.950000000000001,2.90847426291685 --seed 1288577 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 872.25
# greedy: stuck, coverage 0.964 (bound 1.000)
gvdx explore --map plans/plan-286.yaml --method greedy --start 4.55,10.950000000000001,2.90847426291685 --seed 1288577 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 872.25
# greedy: timeout, coverage 0.981 (bound 1.000)
gvdx explore --map plans/plan-289.yaml --method greedy --start 10.25,13.05,-0.03598300307232005 --seed 1291604 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 882.2850000000001
# rrt: timeout, coverage 0.889 (bound 1.000)
gvdx explore --map plans/plan-289.yaml --method rrt --start 10.25,13.05,-0.03598300307232005 --seed 1291604 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 882.2850000000001
# rrt: timeout, coverage 0.713 (bound 1.000)
gvdx explore --map plans/plan-289.yaml --method rrt --start 10.25,13.05,-0.03598300307232005 --seed 1291604 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 882.2850000000001
# greedy: timeout, coverage 0.997 (bound 1.000)
gvdx explore --map plans/plan-290.yaml --method greedy --start 8.25,8.950000000000001,-0.2325053020630259 --seed 1292613 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=314.6666666666667 --max-time 1422.8249999999998
# greedy: timeout, coverage 0.933 (bound 1.000)
gvdx explore --map plans/plan-290.yaml --method greedy --start 8.25,8.950000000000001,-0.2325053020630259 --seed 1292613 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=314.6666666666667 --max-time 1422.8249999999998
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-291.yaml --method greedy --start 5.75,5.8500000000000005,-3.053964009476505 --seed 1293622 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1246.38
# greedy: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-293.yaml --method greedy --start 8.65,0.8500000000000001,-1.8341581159849956 --seed 1295640 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=430.0 --max-time 2052.9900000000002
# greedy: timeout, coverage 0.952 (bound 1.000)
gvdx explore --map plans/plan-293.yaml --method greedy --start 8.65,0.8500000000000001,-1.8341581159849956 --seed 1295640 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=430.0 --max-time 2052.9900000000002
# nearest: timeout, coverage 0.589 (bound 0.985)
gvdx explore --map plans/plan-294.yaml --method nearest --start 8.55,2.15,-2.6035786031342854 --seed 1296649 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=402.6666666666667 --max-time 1824.0
# greedy: timeout, coverage 0.913 (bound 0.985)
gvdx explore --map plans/plan-294.yaml --method greedy --start 8.55,2.15,-2.6035786031342854 --seed 1296649 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=402.6666666666667 --max-time 1824.0
# mexplore: stuck, coverage 0.881 (bound 0.985)
gvdx explore --map plans/plan-294.yaml --method mexplore --start 8.55,2.15,-2.6035786031342854 --seed 1296649 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=402.6666666666667 --max-time 1824.0
# greedy: timeout, coverage 0.974 (bound 0.990)
gvdx explore --map plans/plan-295.yaml --method greedy --start 16.45,0.9500000000000001,-2.7645328098602775 --seed 1297658 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=647.3333333333334 --max-time 3939.0
# mexplore: stuck, coverage 0.324 (bound 0.990)
gvdx explore --map plans/plan-295.yaml --method mexplore --start 16.45,0.9500000000000001,-2.7645328098602775 --seed 1297658 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=647.3333333333334 --max-time 3939.0
# rrt: timeout, coverage 0.983 (bound 0.990)
gvdx explore --map plans/plan-295.yaml --method rrt --start 16.45,0.9500000000000001,-2.7645328098602775 --seed 1297658 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=647.3333333333334 --max-time 3939.0
# nearest: timeout, coverage 0.833 (bound 0.889)
gvdx explore --map plans/plan-295.yaml --method nearest --start 16.45,0.9500000000000001,-2.7645328098602775 --seed 1297658 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=647.3333333333334 --max-time 3939.0
# greedy: timeout, coverage 0.787 (bound 0.889)
gvdx explore --map plans/plan-295.yaml --method greedy --start 16.45,0.9500000000000001,-2.7645328098602775 --seed 1297658 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=647.3333333333334 --max-time 3939.0
# mexplore: timeout, coverage 0.660 (bound 0.889)
gvdx explore --map plans/plan-295.yaml --method mexplore --start 16.45,0.9500000000000001,-2.7645328098602775 --seed 1297658 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=647.3333333333334 --max-time 3939.0
# rrt: timeout, coverage 0.804 (bound 0.889)
gvdx explore --map plans/plan-295.yaml --method rrt --start 16.45,0.9500000000000001,-2.7645328098602775 --seed 1297658 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=647.3333333333334 --max-time 3939.0
# greedy: timeout, coverage 0.985 (bound 1.000)
gvdx explore --map plans/plan-296.yaml --method greedy --start 2.15,56.45,-1.976622062291759 --seed 1298667 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=684.6666666666667 --max-time 4443.000000000001
# mexplore: stuck, coverage 0.467 (bound 1.000)
gvdx explore --map plans/plan-296.yaml --method mexplore --start 2.15,56.45,-1.976622062291759 --seed 1298667 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=684.6666666666667 --max-time 4443.000000000001
# nearest: timeout, coverage 0.926 (bound 1.000)
gvdx explore --map plans/plan-296.yaml --method nearest --start 2.15,56.45,-1.976622062291759 --seed 1298667 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=684.6666666666667 --max-time 4443.000000000001
# greedy: timeout, coverage 0.921 (bound 1.000)
gvdx explore --map plans/plan-296.yaml --method greedy --start 2.15,56.45,-1.976622062291759 --seed 1298667 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=684.6666666666667 --max-time 4443.000000000001
# greedy: stuck, coverage 0.940 (bound 1.000)
gvdx explore --map plans/plan-299.yaml --method greedy --start 11.450000000000001,9.850000000000001,-0.7622039910268823 --seed 1301694 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 806.91
# greedy: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-301.yaml --method greedy --start 36.050000000000004,13.05,-2.0908672506068546 --seed 1303712 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=417.3333333333333 --max-time 1993.9199999999998
# nearest: stuck, coverage 0.791 (bound 0.834)
gvdx explore --map plans/plan-301.yaml --method nearest --start 36.050000000000004,13.05,-2.0908672506068546 --seed 1303712 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=417.3333333333333 --max-time 1993.9199999999998
# greedy: timeout, coverage 0.792 (bound 0.834)
gvdx explore --map plans/plan-301.yaml --method greedy --start 36.050000000000004,13.05,-2.0908672506068546 --seed 1303712 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=417.3333333333333 --max-time 1993.9199999999998
# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-305.yaml --method nearest --start 28.650000000000002,31.150000000000002,-1.7071696093941238 --seed 1307748 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=562.6666666666667 --max-time 3213.6
# greedy: timeout, coverage 0.932 (bound 1.000)
gvdx explore --map plans/plan-305.yaml --method greedy --start 28.650000000000002,31.150000000000002,-1.7071696093941238 --seed 1307748 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=562.6666666666667 --max-time 3213.6
# nearest: timeout, coverage 0.939 (bound 1.000)
gvdx explore --map plans/plan-305.yaml --method nearest --start 28.650000000000002,31.150000000000002,-1.7071696093941238 --seed 1307748 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=562.6666666666667 --max-time 3213.6
# greedy: timeout, coverage 0.859 (bound 1.000)
gvdx explore --map plans/plan-305.yaml --method greedy --start 28.650000000000002,31.150000000000002,-1.7071696093941238 --seed 1307748 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=562.6666666666667 --max-time 3213.6
# rrt: timeout, coverage 0.938 (bound 1.000)
gvdx explore --map plans/plan-305.yaml --method rrt --start 28.650000000000002,31.150000000000002,-1.7071696093941238 --seed 1307748 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=562.6666666666667 --max-time 3213.6
# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-306.yaml --method nearest --start 2.25,20.05,-1.7559984257121388 --seed 1308757 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=424.6666666666667 --max-time 1967.1
# greedy: timeout, coverage 0.998 (bound 1.000)
gvdx explore --map plans/plan-306.yaml --method greedy --start 2.25,20.05,-1.7559984257121388 --seed 1308757 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=424.6666666666667 --max-time 1967.1
# rrt: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-306.yaml --method rrt --start 2.25,20.05,-1.7559984257121388 --seed 1308757 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=424.6666666666667 --max-time 1967.1
# nearest: timeout, coverage 0.943 (bound 1.000)
gvdx explore --map plans/plan-306.yaml --method nearest --start 2.25,20.05,-1.7559984257121388 --seed 1308757 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=424.6666666666667 --max-time 1967.1
# greedy: timeout, coverage 0.862 (bound 1.000)
gvdx explore --map plans/plan-306.yaml --method greedy --start 2.25,20.05,-1.7559984257121388 --seed 1308757 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=424.6666666666667 --max-time 1967.1
# mexplore: timeout, coverage 0.873 (bound 1.000)
gvdx explore --map plans/plan-306.yaml --method mexplore --start 2.25,20.05,-1.7559984257121388 --seed 1308757 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=424.6666666666667 --max-time 1967.1
# rrt: timeout, coverage 0.812 (bound 1.000)
gvdx explore --map plans/plan-306.yaml --method rrt --start 2.25,20.05,-1.7559984257121388 --seed 1308757 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=424.6666666666667 --max-time 1967.1
# nearest: timeout, coverage 0.982 (bound 1.000)
gvdx explore --map plans/plan-309.yaml --method nearest --start 6.15,21.150000000000002,0.18491886714043293 --seed 1311784 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=593.3333333333334 --max-time 3529.815
# greedy: timeout, coverage 0.935 (bound 1.000)
gvdx explore --map plans/plan-309.yaml --method greedy --start 6.15,21.150000000000002,0.18491886714043293 --seed 1311784 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=593.3333333333334 --max-time 3529.815
# mexplore: stuck, coverage 0.397 (bound 1.000)
gvdx explore --map plans/plan-309.yaml --method mexplore --start 6.15,21.150000000000002,0.18491886714043293 --seed 1311784 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=593.3333333333334 --max-time 3529.815
# rrt: timeout, coverage 0.948 (bound 1.000)
gvdx explore --map plans/plan-309.yaml --method rrt --start 6.15,21.150000000000002,0.18491886714043293 --seed 1311784 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=593.3333333333334 --max-time 3529.815
# nearest: timeout, coverage 0.874 (bound 1.000)
gvdx explore --map plans/plan-309.yaml --method nearest --start 6.15,21.150000000000002,0.18491886714043293 --seed 1311784 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=593.3333333333334 --max-time 3529.815
# greedy: timeout, coverage 0.842 (bound 1.000)
gvdx explore --map plans/plan-309.yaml --method greedy --start 6.15,21.150000000000002,0.18491886714043293 --seed 1311784 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=593.3333333333334 --max-time 3529.815
# mexplore: stuck, coverage 0.373 (bound 1.000)
gvdx explore --map plans/plan-309.yaml --method mexplore --start 6.15,21.150000000000002,0.18491886714043293 --seed 1311784 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=593.3333333333334 --max-time 3529.815
# rrt: timeout, coverage 0.873 (bound 1.000)
gvdx explore --map plans/plan-309.yaml --method rrt --start 6.15,21.150000000000002,0.18491886714043293 --seed 1311784 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=593.3333333333334 --max-time 3529.815
# nearest: timeout, coverage 0.985 (bound 1.000)
gvdx explore --map plans/plan-311.yaml --method nearest --start 5.3500000000000005,30.450000000000003,0.06680032007064485 --seed 1313802 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=537.3333333333334 --max-time 2801.76
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-311.yaml --method greedy --start 5.3500000000000005,30.450000000000003,0.06680032007064485 --seed 1313802 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=537.3333333333334 --max-time 2801.76
# nearest: timeout, coverage 0.915 (bound 0.961)
gvdx explore --map plans/plan-311.yaml --method nearest --start 5.3500000000000005,30.450000000000003,0.06680032007064485 --seed 1313802 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=537.3333333333334 --max-time 2801.76
# greedy: timeout, coverage 0.584 (bound 0.961)
gvdx explore --map plans/plan-311.yaml --method greedy --start 5.3500000000000005,30.450000000000003,0.06680032007064485 --seed 1313802 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=537.3333333333334 --max-time 2801.76
# mexplore: stuck, coverage 0.873 (bound 0.961)
gvdx explore --map plans/plan-311.yaml --method mexplore --start 5.3500000000000005,30.450000000000003,0.06680032007064485 --seed 1313802 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=537.3333333333334 --max-time 2801.76
# greedy: timeout, coverage 0.564 (bound 0.569)
gvdx explore --map plans/plan-313.yaml --method greedy --start 3.5500000000000003,12.850000000000001,0.8998770684358126 --seed 1315820 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1131.99
# rrt: timeout, coverage 0.546 (bound 0.569)
gvdx explore --map plans/plan-313.yaml --method rrt --start 3.5500000000000003,12.850000000000001,0.8998770684358126 --seed 1315820 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1131.99
# greedy: timeout, coverage 0.461 (bound 0.568)
gvdx explore --map plans/plan-313.yaml --method greedy --start 3.5500000000000003,12.850000000000001,0.8998770684358126 --seed 1315820 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1131.99
# mexplore: stuck, coverage 0.413 (bound 0.568)
gvdx explore --map plans/plan-313.yaml --method mexplore --start 3.5500000000000003,12.850000000000001,0.8998770684358126 --seed 1315820 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1131.99
# nearest: timeout, coverage 0.911 (bound 1.000)
gvdx explore --map plans/plan-314.yaml --method nearest --start 7.15,8.85,-1.5975721523399253 --seed 1316829 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=679.3333333333334 --max-time 4371.0
# greedy: timeout, coverage 0.919 (bound 1.000)
gvdx explore --map plans/plan-314.yaml --method greedy --start 7.15,8.85,-1.5975721523399253 --seed 1316829 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=679.3333333333334 --max-time 4371.0
# rrt: timeout, coverage 0.951 (bound 1.000)
gvdx explore --map plans/plan-314.yaml --method rrt --start 7.15,8.85,-1.5975721523399253 --seed 1316829 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=679.3333333333334 --max-time 4371.0
# nearest: timeout, coverage 0.789 (bound 1.000)
gvdx explore --map plans/plan-314.yaml --method nearest --start 7.15,8.85,-1.5975721523399253 --seed 1316829 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=679.3333333333334 --max-time 4371.0
# greedy: timeout, coverage 0.861 (bound 1.000)
gvdx explore --map plans/plan-314.yaml --method greedy --start 7.15,8.85,-1.5975721523399253 --seed 1316829 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=679.3333333333334 --max-time 4371.0
# rrt: timeout, coverage 0.869 (bound 1.000)
gvdx explore --map plans/plan-314.yaml --method rrt --start 7.15,8.85,-1.5975721523399253 --seed 1316829 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=679.3333333333334 --max-time 4371.0
# greedy: timeout, coverage 0.941 (bound 1.000)
gvdx explore --map plans/plan-315.yaml --method greedy --start 55.550000000000004,40.75,-1.4570809039758852 --seed 1317838 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=679.3333333333334 --max-time 4442.5199999999995
# rrt: finished, coverage 0.052 (bound 1.000)
gvdx explore --map plans/plan-315.yaml --method rrt --start 55.550000000000004,40.75,-1.4570809039758852 --seed 1317838 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=679.3333333333334 --max-time 4442.5199999999995
# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-317.yaml --method nearest --start 4.75,21.25,-0.5356583444622149 --seed 1319856 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=350.66666666666663 --max-time 1608.495
# greedy: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-317.yaml --method greedy --start 4.75,21.25,-0.5356583444622149 --seed 1319856 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=350.66666666666663 --max-time 1608.495
# nearest: timeout, coverage 0.944 (bound 1.000)
gvdx explore --map plans/plan-317.yaml --method nearest --start 4.75,21.25,-0.5356583444622149 --seed 1319856 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=350.66666666666663 --max-time 1608.495
# greedy: timeout, coverage 0.939 (bound 1.000)
gvdx explore --map plans/plan-317.yaml --method greedy --start 4.75,21.25,-0.5356583444622149 --seed 1319856 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=350.66666666666663 --max-time 1608.495
# rrt: finished, coverage 0.521 (bound 1.000)
gvdx explore --map plans/plan-319.yaml --method rrt --start 13.25,4.55,-1.2663984343414205 --seed 1321874 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 829.5
# rrt: timeout, coverage 0.882 (bound 1.000)
gvdx explore --map plans/plan-319.yaml --method rrt --start 13.25,4.55,-1.2663984343414205 --seed 1321874 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 829.5
# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-322.yaml --method nearest --start 15.350000000000001,38.25,0.9820152601790237 --seed 1324901 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=700.6666666666666 --max-time 4706.97
# greedy: timeout, coverage 0.939 (bound 1.000)
gvdx explore --map plans/plan-322.yaml --method greedy --start 15.350000000000001,38.25,0.9820152601790237 --seed 1324901 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=700.6666666666666 --max-time 4706.97
# mexplore: stuck, coverage 0.569 (bound 1.000)
gvdx explore --map plans/plan-322.yaml --method mexplore --start 15.350000000000001,38.25,0.9820152601790237 --seed 1324901 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=700.6666666666666 --max-time 4706.97
# rrt: timeout, coverage 0.996 (bound 1.000)
gvdx explore --map plans/plan-322.yaml --method rrt --start 15.350000000000001,38.25,0.9820152601790237 --seed 1324901 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=700.6666666666666 --max-time 4706.97
# nearest: timeout, coverage 0.916 (bound 0.971)
gvdx explore --map plans/plan-322.yaml --method nearest --start 15.350000000000001,38.25,0.9820152601790237 --seed 1324901 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=700.6666666666666 --max-time 4706.97
# greedy: timeout, coverage 0.853 (bound 0.971)
gvdx explore --map plans/plan-322.yaml --method greedy --start 15.350000000000001,38.25,0.9820152601790237 --seed 1324901 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=700.6666666666666 --max-time 4706.97
# mexplore: stuck, coverage 0.779 (bound 0.971)
gvdx explore --map plans/plan-322.yaml --method mexplore --start 15.350000000000001,38.25,0.9820152601790237 --seed 1324901 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=700.6666666666666 --max-time 4706.97
# rrt: timeout, coverage 0.899 (bound 0.971)
gvdx explore --map plans/plan-322.yaml --method rrt --start 15.350000000000001,38.25,0.9820152601790237 --seed 1324901 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=700.6666666666666 --max-time 4706.97
# greedy: timeout, coverage 0.960 (bound 0.998)
gvdx explore --map plans/plan-324.yaml --method greedy --start 47.650000000000006,0.65,1.539208897900843 --seed 1326919 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=592.0 --max-time 3315.105
# mexplore: stuck, coverage 0.638 (bound 0.998)
gvdx explore --map plans/plan-324.yaml --method mexplore --start 47.650000000000006,0.65,1.539208897900843 --seed 1326919 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=592.0 --max-time 3315.105
# rrt: finished, coverage 0.501 (bound 0.998)
gvdx explore --map plans/plan-324.yaml --method rrt --start 47.650000000000006,0.65,1.539208897900843 --seed 1326919 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=592.0 --max-time 3315.105
# nearest: timeout, coverage 0.698 (bound 0.761)
gvdx explore --map plans/plan-324.yaml --method nearest --start 47.650000000000006,0.65,1.539208897900843 --seed 1326919 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=592.0 --max-time 3315.105
# greedy: timeout, coverage 0.560 (bound 0.761)
gvdx explore --map plans/plan-324.yaml --method greedy --start 47.650000000000006,0.65,1.539208897900843 --seed 1326919 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=592.0 --max-time 3315.105
# mexplore: stuck, coverage 0.658 (bound 0.761)
gvdx explore --map plans/plan-324.yaml --method mexplore --start 47.650000000000006,0.65,1.539208897900843 --seed 1326919 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=592.0 --max-time 3315.105
# greedy: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-326.yaml --method greedy --start 31.55,26.75,-3.1059477864308764 --seed 1328937 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=524.6666666666666 --max-time 2913.6299999999997
# nearest: stuck, coverage 0.931 (bound 0.983)
gvdx explore --map plans/plan-326.yaml --method nearest --start 31.55,26.75,-3.1059477864308764 --seed 1328937 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=524.6666666666666 --max-time 2913.6299999999997
# greedy: timeout, coverage 0.910 (bound 0.983)
gvdx explore --map plans/plan-326.yaml --method greedy --start 31.55,26.75,-3.1059477864308764 --seed 1328937 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=524.6666666666666 --max-time 2913.6299999999997
# mexplore: stuck, coverage 0.769 (bound 0.983)
gvdx explore --map plans/plan-326.yaml --method mexplore --start 31.55,26.75,-3.1059477864308764 --seed 1328937 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=524.6666666666666 --max-time 2913.6299999999997
# greedy: timeout, coverage 0.998 (bound 1.000)
gvdx explore --map plans/plan-330.yaml --method greedy --start 16.85,18.75,-2.83423848008456 --seed 1332973 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1347.6149999999998
# nearest: timeout, coverage 0.954 (bound 1.000)
gvdx explore --map plans/plan-330.yaml --method nearest --start 16.85,18.75,-2.83423848008456 --seed 1332973 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1347.6149999999998
# greedy: timeout, coverage 0.951 (bound 1.000)
gvdx explore --map plans/plan-330.yaml --method greedy --start 16.85,18.75,-2.83423848008456 --seed 1332973 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1347.6149999999998
# greedy: stuck, coverage 0.916 (bound 0.935)
gvdx explore --map plans/plan-331.yaml --method greedy --start 10.55,14.450000000000001,2.3848637949323024 --seed 1333982 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=354.0 --max-time 1655.01
# nearest: stuck, coverage 0.387 (bound 0.856)
gvdx explore --map plans/plan-331.yaml --method nearest --start 10.55,14.450000000000001,2.3848637949323024 --seed 1333982 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=354.0 --max-time 1655.01
# greedy: timeout, coverage 0.344 (bound 0.856)
gvdx explore --map plans/plan-331.yaml --method greedy --start 10.55,14.450000000000001,2.3848637949323024 --seed 1333982 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=354.0 --max-time 1655.01
# mexplore: stuck, coverage 0.699 (bound 0.856)
gvdx explore --map plans/plan-331.yaml --method mexplore --start 10.55,14.450000000000001,2.3848637949323024 --seed 1333982 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=354.0 --max-time 1655.01
# rrt: timeout, coverage 0.707 (bound 0.856)
gvdx explore --map plans/plan-331.yaml --method rrt --start 10.55,14.450000000000001,2.3848637949323024 --seed 1333982 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=354.0 --max-time 1655.01
# greedy: stuck, coverage 0.784 (bound 0.838)
gvdx explore --map plans/plan-333.yaml --method greedy --start 8.950000000000001,17.150000000000002,1.5146972159186465 --seed 1336000 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=356.0 --max-time 1593.72
# nearest: timeout, coverage 0.873 (bound 0.876)
gvdx explore --map plans/plan-335.yaml --method nearest --start 33.85,31.650000000000002,1.4407253002300324 --seed 1338018 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=623.3333333333334 --max-time 3849.9599999999996
# greedy: timeout, coverage 0.765 (bound 0.876)
gvdx explore --map plans/plan-335.yaml --method greedy --start 33.85,31.650000000000002,1.4407253002300324 --seed 1338018 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=623.3333333333334 --max-time 3849.9599999999996
# rrt: timeout, coverage 0.816 (bound 0.876)
gvdx explore --map plans/plan-335.yaml --method rrt --start 33.85,31.650000000000002,1.4407253002300324 --seed 1338018 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=623.3333333333334 --max-time 3849.9599999999996
# nearest: timeout, coverage 0.737 (bound 0.855)
gvdx explore --map plans/plan-335.yaml --method nearest --start 33.85,31.650000000000002,1.4407253002300324 --seed 1338018 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=623.3333333333334 --max-time 3849.9599999999996
# greedy: timeout, coverage 0.737 (bound 0.855)
gvdx explore --map plans/plan-335.yaml --method greedy --start 33.85,31.650000000000002,1.4407253002300324 --seed 1338018 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=623.3333333333334 --max-time 3849.9599999999996
# mexplore: stuck, coverage 0.499 (bound 0.855)
gvdx explore --map plans/plan-335.yaml --method mexplore --start 33.85,31.650000000000002,1.4407253002300324 --seed 1338018 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=623.3333333333334 --max-time 3849.9599999999996
# rrt: timeout, coverage 0.727 (bound 0.855)
gvdx explore --map plans/plan-335.yaml --method rrt --start 33.85,31.650000000000002,1.4407253002300324 --seed 1338018 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=623.3333333333334 --max-time 3849.9599999999996
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-336.yaml --method greedy --start 2.85,36.75,-0.8181636912338925 --seed 1339027 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=624.0 --max-time 3624.0000000000005
# rrt: timeout, coverage 0.951 (bound 1.000)
gvdx explore --map plans/plan-336.yaml --method rrt --start 2.85,36.75,-0.8181636912338925 --seed 1339027 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=624.0 --max-time 3624.0000000000005
# greedy: timeout, coverage 0.477 (bound 0.600)
gvdx explore --map plans/plan-336.yaml --method greedy --start 2.85,36.75,-0.8181636912338925 --seed 1339027 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=624.0 --max-time 3624.0000000000005
# mexplore: stuck, coverage 0.316 (bound 0.600)
gvdx explore --map plans/plan-336.yaml --method mexplore --start 2.85,36.75,-0.8181636912338925 --seed 1339027 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=624.0 --max-time 3624.0000000000005
# greedy: timeout, coverage 0.998 (bound 1.000)
gvdx explore --map plans/plan-337.yaml --method greedy --start 27.75,15.25,0.32929838839968184 --seed 1340036 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=444.6666666666667 --max-time 2142.75
# greedy: timeout, coverage 0.955 (bound 1.000)
gvdx explore --map plans/plan-337.yaml --method greedy --start 27.75,15.25,0.32929838839968184 --seed 1340036 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=444.6666666666667 --max-time 2142.75
# greedy: timeout, coverage 0.996 (bound 1.000)
gvdx explore --map plans/plan-338.yaml --method greedy --start 14.55,17.85,-1.2255009422472247 --seed 1341045 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=364.6666666666667 --max-time 1629.6000000000001
# greedy: timeout, coverage 0.934 (bound 1.000)
gvdx explore --map plans/plan-338.yaml --method greedy --start 14.55,17.85,-1.2255009422472247 --seed 1341045 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=364.6666666666667 --max-time 1629.6000000000001
# greedy: timeout, coverage 0.986 (bound 1.000)
gvdx explore --map plans/plan-339.yaml --method greedy --start 25.05,21.150000000000002,-1.9275495036540342 --seed 1342054 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=516.0000000000001 --max-time 2770.92
# mexplore: stuck, coverage 0.283 (bound 1.000)
gvdx explore --map plans/plan-339.yaml --method mexplore --start 25.05,21.150000000000002,-1.9275495036540342 --seed 1342054 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=516.0000000000001 --max-time 2770.92
# nearest: stuck, coverage 0.361 (bound 0.989)
gvdx explore --map plans/plan-339.yaml --method nearest --start 25.05,21.150000000000002,-1.9275495036540342 --seed 1342054 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=516.0000000000001 --max-time 2770.92
# greedy: timeout, coverage 0.898 (bound 0.989)
gvdx explore --map plans/plan-339.yaml --method greedy --start 25.05,21.150000000000002,-1.9275495036540342 --seed 1342054 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=516.0000000000001 --max-time 2770.92
# mexplore: stuck, coverage 0.492 (bound 0.989)
gvdx explore --map plans/plan-339.yaml --method mexplore --start 25.05,21.150000000000002,-1.9275495036540342 --seed 1342054 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=516.0000000000001 --max-time 2770.92
# rrt: timeout, coverage 0.793 (bound 0.989)
gvdx explore --map plans/plan-339.yaml --method rrt --start 25.05,21.150000000000002,-1.9275495036540342 --seed 1342054 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=516.0000000000001 --max-time 2770.92
# greedy: timeout, coverage 0.988 (bound 1.000)
gvdx explore --map plans/plan-340.yaml --method greedy --start 5.25,11.15,2.3464850015277774 --seed 1343063 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1239.975
# mexplore: stuck, coverage 0.647 (bound 1.000)
gvdx explore --map plans/plan-340.yaml --method mexplore --start 5.25,11.15,2.3464850015277774 --seed 1343063 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1239.975
# greedy: timeout, coverage 0.809 (bound 1.000)
gvdx explore --map plans/plan-340.yaml --method greedy --start 5.25,11.15,2.3464850015277774 --seed 1343063 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1239.975
# rrt: finished, coverage 0.819 (bound 1.000)
gvdx explore --map plans/plan-340.yaml --method rrt --start 5.25,11.15,2.3464850015277774 --seed 1343063 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1239.975
# nearest: timeout, coverage 0.997 (bound 1.000)
gvdx explore --map plans/plan-343.yaml --method nearest --start 27.55,2.6500000000000004,0.4577212039976075 --seed 1346090 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=580.0 --max-time 3316.875
# greedy: timeout, coverage 0.921 (bound 1.000)
gvdx explore --map plans/plan-343.yaml --method greedy --start 27.55,2.6500000000000004,0.4577212039976075 --seed 1346090 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=580.0 --max-time 3316.875
# rrt: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-343.yaml --method rrt --start 27.55,2.6500000000000004,0.4577212039976075 --seed 1346090 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=580.0 --max-time 3316.875
# nearest: timeout, coverage 0.734 (bound 0.975)
gvdx explore --map plans/plan-343.yaml --method nearest --start 27.55,2.6500000000000004,0.4577212039976075 --seed 1346090 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=580.0 --max-time 3316.875
# greedy: timeout, coverage 0.702 (bound 0.975)
gvdx explore --map plans/plan-343.yaml --method greedy --start 27.55,2.6500000000000004,0.4577212039976075 --seed 1346090 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=580.0 --max-time 3316.875
# mexplore: stuck, coverage 0.581 (bound 0.975)
gvdx explore --map plans/plan-343.yaml --method mexplore --start 27.55,2.6500000000000004,0.4577212039976075 --seed 1346090 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=580.0 --max-time 3316.875
# rrt: stuck, coverage 0.724 (bound 0.975)
gvdx explore --map plans/plan-343.yaml --method rrt --start 27.55,2.6500000000000004,0.4577212039976075 --seed 1346090 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=580.0 --max-time 3316.875
# greedy: timeout, coverage 0.898 (bound 1.000)
gvdx explore --map plans/plan-344.yaml --method greedy --start 37.25,28.150000000000002,1.8662554129634747 --seed 1347099 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=712.0 --max-time 4812.0
# mexplore: stuck, coverage 0.090 (bound 1.000)
gvdx explore --map plans/plan-344.yaml --method mexplore --start 37.25,28.150000000000002,1.8662554129634747 --seed 1347099 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=712.0 --max-time 4812.0
# rrt: timeout, coverage 0.987 (bound 1.000)
gvdx explore --map plans/plan-344.yaml --method rrt --start 37.25,28.150000000000002,1.8662554129634747 --seed 1347099 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=712.0 --max-time 4812.0
# nearest: timeout, coverage 0.929 (bound 0.995)
gvdx explore --map plans/plan-344.yaml --method nearest --start 37.25,28.150000000000002,1.8662554129634747 --seed 1347099 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=712.0 --max-time 4812.0
# greedy: timeout, coverage 0.617 (bound 0.995)
gvdx explore --map plans/plan-344.yaml --method greedy --start 37.25,28.150000000000002,1.8662554129634747 --seed 1347099 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=712.0 --max-time 4812.0
# mexplore: stuck, coverage 0.094 (bound 0.995)
gvdx explore --map plans/plan-344.yaml --method mexplore --start 37.25,28.150000000000002,1.8662554129634747 --seed 1347099 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=712.0 --max-time 4812.0
# rrt: timeout, coverage 0.796 (bound 0.995)
gvdx explore --map plans/plan-344.yaml --method rrt --start 37.25,28.150000000000002,1.8662554129634747 --seed 1347099 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=712.0 --max-time 4812.0
# greedy: timeout, coverage 0.998 (bound 1.000)
gvdx explore --map plans/plan-345.yaml --method greedy --start 19.950000000000003,48.95,-3.0381154105659114 --seed 1348108 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=576.0000000000001 --max-time 3096.9
# greedy: timeout, coverage 0.948 (bound 1.000)
gvdx explore --map plans/plan-345.yaml --method greedy --start 19.950000000000003,48.95,-3.0381154105659114 --seed 1348108 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=576.0000000000001 --max-time 3096.9
# nearest: timeout, coverage 0.997 (bound 0.999)
gvdx explore --map plans/plan-346.yaml --method nearest --start 27.450000000000003,24.150000000000002,2.670990548592126 --seed 1349117 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=619.3333333333334 --max-time 3561.0
# greedy: timeout, coverage 0.987 (bound 0.999)
gvdx explore --map plans/plan-346.yaml --method greedy --start 27.450000000000003,24.150000000000002,2.670990548592126 --seed 1349117 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=619.3333333333334 --max-time 3561.0
# rrt: timeout, coverage 0.993 (bound 0.999)
gvdx explore --map plans/plan-346.yaml --method rrt --start 27.450000000000003,24.150000000000002,2.670990548592126 --seed 1349117 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=619.3333333333334 --max-time 3561.0
# nearest: timeout, coverage 0.931 (bound 0.999)
gvdx explore --map plans/plan-346.yaml --method nearest --start 27.450000000000003,24.150000000000002,2.670990548592126 --seed 1349117 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=619.3333333333334 --max-time 3561.0
# greedy: timeout, coverage 0.934 (bound 0.999)
gvdx explore --map plans/plan-346.yaml --method greedy --start 27.450000000000003,24.150000000000002,2.670990548592126 --seed 1349117 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=619.3333333333334 --max-time 3561.0
# mexplore: stuck, coverage 0.653 (bound 0.999)
gvdx explore --map plans/plan-346.yaml --method mexplore --start 27.450000000000003,24.150000000000002,2.670990548592126 --seed 1349117 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=619.3333333333334 --max-time 3561.0
# rrt: timeout, coverage 0.941 (bound 0.999)
gvdx explore --map plans/plan-346.yaml --method rrt --start 27.450000000000003,24.150000000000002,2.670990548592126 --seed 1349117 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=619.3333333333334 --max-time 3561.0
# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-350.yaml --method nearest --start 31.85,1.75,-0.34320427285460475 --seed 1353153 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=404.0 --max-time 1909.8000000000002
# greedy: timeout, coverage 0.998 (bound 1.000)
gvdx explore --map plans/plan-350.yaml --method greedy --start 31.85,1.75,-0.34320427285460475 --seed 1353153 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=404.0 --max-time 1909.8000000000002
# greedy: stuck, coverage 0.682 (bound 0.722)
gvdx explore --map plans/plan-352.yaml --method greedy --start 12.55,4.55,-3.018382567176615 --seed 1355171 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1094.76
# greedy: timeout, coverage 0.931 (bound 1.000)
gvdx explore --map plans/plan-353.yaml --method greedy --start 7.65,11.950000000000001,-1.7931666325259294 --seed 1356180 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 868.5
# nearest: timeout, coverage 0.685 (bound 1.000)
gvdx explore --map plans/plan-354.yaml --method nearest --start 3.35,19.150000000000002,-2.726500380720512 --seed 1357189 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=338.00000000000006 --max-time 1545.0300000000002
# greedy: timeout, coverage 0.599 (bound 1.000)
gvdx explore --map plans/plan-354.yaml --method greedy --start 3.35,19.150000000000002,-2.726500380720512 --seed 1357189 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=338.00000000000006 --max-time 1545.0300000000002
# mexplore: finished, coverage 0.353 (bound 1.000)
gvdx explore --map plans/plan-354.yaml --method mexplore --start 3.35,19.150000000000002,-2.726500380720512 --seed 1357189 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=338.00000000000006 --max-time 1545.0300000000002
# rrt: timeout, coverage 0.340 (bound 1.000)
gvdx explore --map plans/plan-354.yaml --method rrt --start 3.35,19.150000000000002,-2.726500380720512 --seed 1357189 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=338.00000000000006 --max-time 1545.0300000000002
# greedy: stuck, coverage 0.142 (bound 0.165)
gvdx explore --map plans/plan-354.yaml --method greedy --start 3.35,19.150000000000002,-2.726500380720512 --seed 1357189 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=338.00000000000006 --max-time 1545.0300000000002
# greedy: timeout, coverage 0.983 (bound 1.000)
gvdx explore --map plans/plan-356.yaml --method greedy --start 11.950000000000001,13.450000000000001,-0.9542536593274713 --seed 1359207 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=561.3333333333334 --max-time 3027.975
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-359.yaml --method greedy --start 4.05,18.75,-0.9061907851473516 --seed 1362234 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1307.445
# greedy: timeout, coverage 0.922 (bound 0.993)
gvdx explore --map plans/plan-359.yaml --method greedy --start 4.05,18.75,-0.9061907851473516 --seed 1362234 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1307.445
# greedy: timeout, coverage 0.728 (bound 1.000)
gvdx explore --map plans/plan-360.yaml --method greedy --start 6.75,12.75,-2.7318108065126094 --seed 1363243 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=320.6666666666667 --max-time 1414.5
# rrt: timeout, coverage 0.696 (bound 1.000)
gvdx explore --map plans/plan-360.yaml --method rrt --start 6.75,12.75,-2.7318108065126094 --seed 1363243 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=320.6666666666667 --max-time 1414.5
# nearest: stuck, coverage 0.715 (bound 1.000)
gvdx explore --map plans/plan-360.yaml --method nearest --start 6.75,12.75,-2.7318108065126094 --seed 1363243 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=320.6666666666667 --max-time 1414.5
# greedy: timeout, coverage 0.629 (bound 1.000)
gvdx explore --map plans/plan-360.yaml --method greedy --start 6.75,12.75,-2.7318108065126094 --seed 1363243 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=320.6666666666667 --max-time 1414.5
# mexplore: stuck, coverage 0.698 (bound 1.000)
gvdx explore --map plans/plan-360.yaml --method mexplore --start 6.75,12.75,-2.7318108065126094 --seed 1363243 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=320.6666666666667 --max-time 1414.5
# rrt: timeout, coverage 0.758 (bound 1.000)
gvdx explore --map plans/plan-360.yaml --method rrt --start 6.75,12.75,-2.7318108065126094 --seed 1363243 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=320.6666666666667 --max-time 1414.5
# mexplore: finished, coverage 0.718 (bound 0.997)
gvdx explore --map plans/plan-362.yaml --method mexplore --start 10.75,3.5500000000000003,-1.7757212427053686 --seed 1365261 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 795.3
# mexplore: finished, coverage 0.610 (bound 0.995)
gvdx explore --map plans/plan-362.yaml --method mexplore --start 10.75,3.5500000000000003,-1.7757212427053686 --seed 1365261 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 795.3
# rrt: finished, coverage 0.850 (bound 0.995)
gvdx explore --map plans/plan-362.yaml --method rrt --start 10.75,3.5500000000000003,-1.7757212427053686 --seed 1365261 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 795.3
# greedy: stuck, coverage 0.985 (bound 1.000)
gvdx explore --map plans/plan-363.yaml --method greedy --start 45.85,7.8500000000000005,0.5511730051280348 --seed 1366270 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=608.6666666666666 --max-time 3417.0
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-364.yaml --method greedy --start 7.65,25.150000000000002,-1.2234169925077447 --seed 1367279 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.66666666666663 --max-time 1292.37
# greedy: timeout, coverage 0.859 (bound 0.946)
gvdx explore --map plans/plan-364.yaml --method greedy --start 7.65,25.150000000000002,-1.2234169925077447 --seed 1367279 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.66666666666663 --max-time 1292.37
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-367.yaml --method greedy --start 37.15,10.75,-2.3823504950072625 --seed 1370306 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=550.0 --max-time 3152.31
# greedy: timeout, coverage 0.952 (bound 1.000)
gvdx explore --map plans/plan-367.yaml --method greedy --start 37.15,10.75,-2.3823504950072625 --seed 1370306 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=550.0 --max-time 3152.31
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-370.yaml --method greedy --start 15.65,11.350000000000001,2.7758816754692344 --seed 1373333 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=334.6666666666667 --max-time 1537.08
# greedy: timeout, coverage 0.549 (bound 0.588)
gvdx explore --map plans/plan-370.yaml --method greedy --start 15.65,11.350000000000001,2.7758816754692344 --seed 1373333 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=334.6666666666667 --max-time 1537.08
# mexplore: stuck, coverage 0.542 (bound 0.588)
gvdx explore --map plans/plan-370.yaml --method mexplore --start 15.65,11.350000000000001,2.7758816754692344 --seed 1373333 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=334.6666666666667 --max-time 1537.08
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-371.yaml --method greedy --start 12.55,6.550000000000001,1.2692186637332634 --seed 1374342 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 907.4549999999999
# mexplore: stuck, coverage 0.918 (bound 1.000)
gvdx explore --map plans/plan-371.yaml --method mexplore --start 12.55,6.550000000000001,1.2692186637332634 --seed 1374342 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 907.4549999999999
# rrt: timeout, coverage 0.975 (bound 1.000)
gvdx explore --map plans/plan-371.yaml --method rrt --start 12.55,6.550000000000001,1.2692186637332634 --seed 1374342 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 907.4549999999999
