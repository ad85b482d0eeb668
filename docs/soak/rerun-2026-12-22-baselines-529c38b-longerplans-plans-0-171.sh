# greedy: timeout, coverage 0.847 (bound 1.000)
gvdx explore --map plans/plan-3.yaml --method greedy --start 4.65,1.25,-2.963736966751955 --seed 1003030 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=470.9442037356194 --max-time 1005.6
# greedy: timeout, coverage 0.577 (bound 0.650)
gvdx explore --map plans/plan-3.yaml --method greedy --start 4.65,1.25,-2.963736966751955 --seed 1003030 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=334.21390078261595 --max-time 1005.6
# nearest: timeout, coverage 0.916 (bound 0.970)
gvdx explore --map plans/plan-6.yaml --method nearest --start 26.650000000000002,3.85,-2.0106369850295263 --seed 1006057 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=822.0664256744075 --max-time 1806.0
# greedy: timeout, coverage 0.839 (bound 0.970)
gvdx explore --map plans/plan-6.yaml --method greedy --start 26.650000000000002,3.85,-2.0106369850295263 --seed 1006057 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=822.0664256744075 --max-time 1806.0
# rrt: timeout, coverage 0.696 (bound 0.970)
gvdx explore --map plans/plan-6.yaml --method rrt --start 26.650000000000002,3.85,-2.0106369850295263 --seed 1006057 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=822.0664256744075 --max-time 1806.0
# nearest: timeout, coverage 0.436 (bound 0.481)
gvdx explore --map plans/plan-6.yaml --method nearest --start 26.650000000000002,3.85,-2.0106369850295263 --seed 1006057 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=652.4278015652276 --max-time 1806.0
# greedy: timeout, coverage 0.434 (bound 0.481)
gvdx explore --map plans/plan-6.yaml --method greedy --start 26.650000000000002,3.85,-2.0106369850295263 --seed 1006057 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=652.4278015652276 --max-time 1806.0
# rrt: timeout, coverage 0.411 (bound 0.481)
gvdx explore --map plans/plan-6.yaml --method rrt --start 26.650000000000002,3.85,-2.0106369850295263 --seed 1006057 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=652.4278015652276 --max-time 1806.0
# greedy: timeout, coverage 0.998 (bound 1.000)
gvdx explore --map plans/plan-7.yaml --method greedy --start 40.95,4.8500000000000005,-0.050961289180446734 --seed 1007066 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=652.6666666666667 --max-time 4011.0
# nearest: timeout, coverage 0.943 (bound 0.999)
gvdx explore --map plans/plan-7.yaml --method nearest --start 40.95,4.8500000000000005,-0.050961289180446734 --seed 1007066 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=652.6666666666667 --max-time 4011.0
# greedy: timeout, coverage 0.938 (bound 0.999)
gvdx explore --map plans/plan-7.yaml --method greedy --start 40.95,4.8500000000000005,-0.050961289180446734 --seed 1007066 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=652.6666666666667 --max-time 4011.0
# rrt: timeout, coverage 0.939 (bound 0.999)
gvdx explore --map plans/plan-7.yaml --method rrt --start 40.95,4.8500000000000005,-0.050961289180446734 --seed 1007066 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=652.6666666666667 --max-time 4011.0
# greedy: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-8.yaml --method greedy --start 31.950000000000003,1.6500000000000001,0.4333575653015016 --seed 1008075 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=342.6666666666667 --max-time 1499.475
# nearest: timeout, coverage 0.924 (bound 0.997)
gvdx explore --map plans/plan-8.yaml --method nearest --start 31.950000000000003,1.6500000000000001,0.4333575653015016 --seed 1008075 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=342.6666666666667 --max-time 1499.475
# greedy: timeout, coverage 0.920 (bound 0.997)
gvdx explore --map plans/plan-8.yaml --method greedy --start 31.950000000000003,1.6500000000000001,0.4333575653015016 --seed 1008075 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=342.6666666666667 --max-time 1499.475
# mexplore: stuck, coverage 0.594 (bound 0.997)
gvdx explore --map plans/plan-8.yaml --method mexplore --start 31.950000000000003,1.6500000000000001,0.4333575653015016 --seed 1008075 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=342.6666666666667 --max-time 1499.475
# rrt: timeout, coverage 0.923 (bound 0.997)
gvdx explore --map plans/plan-8.yaml --method rrt --start 31.950000000000003,1.6500000000000001,0.4333575653015016 --seed 1008075 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=342.6666666666667 --max-time 1499.475
# rrt: finished, coverage 0.945 (bound 1.000)
gvdx explore --map plans/plan-9.yaml --method rrt --start 12.950000000000001,22.75,2.4942920877160333 --seed 1009084 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=361.33333333333337 --max-time 1689.0
# mexplore: stuck, coverage 0.460 (bound 0.568)
gvdx explore --map plans/plan-9.yaml --method mexplore --start 12.950000000000001,22.75,2.4942920877160333 --seed 1009084 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=361.33333333333337 --max-time 1689.0
# greedy: timeout, coverage 0.991 (bound 1.000)
gvdx explore --map plans/plan-10.yaml --method greedy --start 8.75,32.95,3.014957172329007 --seed 1010093 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=560.2071666041035 --max-time 2998.935
# mexplore: stuck, coverage 0.939 (bound 1.000)
gvdx explore --map plans/plan-10.yaml --method mexplore --start 8.75,32.95,3.014957172329007 --seed 1010093 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=560.2071666041035 --max-time 2998.935
# rrt: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-10.yaml --method rrt --start 8.75,32.95,3.014957172329007 --seed 1010093 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=560.2071666041035 --max-time 2998.935
# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-11.yaml --method nearest --start 9.850000000000001,2.0500000000000003,1.323541305264361 --seed 1011102 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=400.8460795638757 --max-time 1713.75
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-11.yaml --method greedy --start 9.850000000000001,2.0500000000000003,1.323541305264361 --seed 1011102 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=400.8460795638757 --max-time 1713.75
# greedy: timeout, coverage 0.944 (bound 1.000)
gvdx explore --map plans/plan-11.yaml --method greedy --start 9.850000000000001,2.0500000000000003,1.323541305264361 --seed 1011102 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=405.0748433975477 --max-time 1713.75
# greedy: timeout, coverage 0.950 (bound 1.000)
gvdx explore --map plans/plan-15.yaml --method greedy --start 27.950000000000003,1.6500000000000001,-0.0051411137735284385 --seed 1015138 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=855.7950450827817 --max-time 3504.9
# rrt: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-15.yaml --method rrt --start 27.950000000000003,1.6500000000000001,-0.0051411137735284385 --seed 1015138 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=855.7950450827817 --max-time 3504.9
# greedy: timeout, coverage 0.942 (bound 1.000)
gvdx explore --map plans/plan-15.yaml --method greedy --start 27.950000000000003,1.6500000000000001,-0.0051411137735284385 --seed 1015138 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=870.528715125041 --max-time 3504.9
# rrt: timeout, coverage 0.916 (bound 1.000)
gvdx explore --map plans/plan-15.yaml --method rrt --start 27.950000000000003,1.6500000000000001,-0.0051411137735284385 --seed 1015138 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=870.528715125041 --max-time 3504.9
# greedy: timeout, coverage 0.981 (bound 1.000)
gvdx explore --map plans/plan-16.yaml --method greedy --start 8.35,8.75,-0.8960941038926893 --seed 1016147 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 801.0
# greedy: timeout, coverage 0.884 (bound 1.000)
gvdx explore --map plans/plan-16.yaml --method greedy --start 8.35,8.75,-0.8960941038926893 --seed 1016147 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 801.0
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-17.yaml --method greedy --start 6.75,7.25,1.0326173063930097 --seed 1017156 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=534.0 --max-time 2986.02
# greedy: timeout, coverage 0.950 (bound 1.000)
gvdx explore --map plans/plan-17.yaml --method greedy --start 6.75,7.25,1.0326173063930097 --seed 1017156 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=534.0 --max-time 2986.02
# nearest: timeout, coverage 0.923 (bound 1.000)
gvdx explore --map plans/plan-18.yaml --method nearest --start 8.65,15.55,-1.5181704450814903 --seed 1018165 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=565.1533427349384 --max-time 1108.26
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-18.yaml --method greedy --start 8.65,15.55,-1.5181704450814903 --seed 1018165 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=565.1533427349384 --max-time 1108.26
# rrt: finished, coverage 0.612 (bound 1.000)
gvdx explore --map plans/plan-18.yaml --method rrt --start 8.65,15.55,-1.5181704450814903 --seed 1018165 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=565.1533427349384 --max-time 1108.26
# nearest: timeout, coverage 0.848 (bound 1.000)
gvdx explore --map plans/plan-18.yaml --method nearest --start 8.65,15.55,-1.5181704450814903 --seed 1018165 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=587.6582489435241 --max-time 1108.26
# greedy: timeout, coverage 0.914 (bound 1.000)
gvdx explore --map plans/plan-18.yaml --method greedy --start 8.65,15.55,-1.5181704450814903 --seed 1018165 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=587.6582489435241 --max-time 1108.26
# rrt: finished, coverage 0.504 (bound 1.000)
gvdx explore --map plans/plan-18.yaml --method rrt --start 8.65,15.55,-1.5181704450814903 --seed 1018165 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=587.6582489435241 --max-time 1108.26
# nearest: timeout, coverage 0.828 (bound 1.000)
gvdx explore --map plans/plan-19.yaml --method nearest --start 10.75,23.75,-0.9670091077002017 --seed 1019174 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=509.6386241091787 --max-time 1509.0
# greedy: timeout, coverage 0.961 (bound 1.000)
gvdx explore --map plans/plan-19.yaml --method greedy --start 10.75,23.75,-0.9670091077002017 --seed 1019174 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=509.6386241091787 --max-time 1509.0
# rrt: timeout, coverage 0.810 (bound 1.000)
gvdx explore --map plans/plan-19.yaml --method rrt --start 10.75,23.75,-0.9670091077002017 --seed 1019174 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=509.6386241091787 --max-time 1509.0
# nearest: timeout, coverage 0.855 (bound 1.000)
gvdx explore --map plans/plan-19.yaml --method nearest --start 10.75,23.75,-0.9670091077002017 --seed 1019174 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=528.0487732352783 --max-time 1509.0
# greedy: timeout, coverage 0.840 (bound 1.000)
gvdx explore --map plans/plan-19.yaml --method greedy --start 10.75,23.75,-0.9670091077002017 --seed 1019174 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=528.0487732352783 --max-time 1509.0
# rrt: timeout, coverage 0.817 (bound 1.000)
gvdx explore --map plans/plan-19.yaml --method rrt --start 10.75,23.75,-0.9670091077002017 --seed 1019174 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=528.0487732352783 --max-time 1509.0
# nearest: timeout, coverage 0.842 (bound 1.000)
gvdx explore --map plans/plan-20.yaml --method nearest --start 11.75,3.95,0.5475562346990879 --seed 1020183 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=499.7888886054592 --max-time 1977.585
# greedy: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-20.yaml --method greedy --start 11.75,3.95,0.5475562346990879 --seed 1020183 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=499.7888886054592 --max-time 1977.585
# rrt: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-20.yaml --method rrt --start 11.75,3.95,0.5475562346990879 --seed 1020183 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=499.7888886054592 --max-time 1977.585
# nearest: timeout, coverage 0.657 (bound 1.000)
gvdx explore --map plans/plan-20.yaml --method nearest --start 11.75,3.95,0.5475562346990879 --seed 1020183 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=509.92289535664236 --max-time 1977.585
# greedy: timeout, coverage 0.936 (bound 1.000)
gvdx explore --map plans/plan-20.yaml --method greedy --start 11.75,3.95,0.5475562346990879 --seed 1020183 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=509.92289535664236 --max-time 1977.585
# mexplore: stuck, coverage 0.763 (bound 1.000)
gvdx explore --map plans/plan-20.yaml --method mexplore --start 11.75,3.95,0.5475562346990879 --seed 1020183 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=509.92289535664236 --max-time 1977.585
# rrt: timeout, coverage 0.941 (bound 1.000)
gvdx explore --map plans/plan-20.yaml --method rrt --start 11.75,3.95,0.5475562346990879 --seed 1020183 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=509.92289535664236 --max-time 1977.585
# greedy: timeout, coverage 0.997 (bound 1.000)
gvdx explore --map plans/plan-22.yaml --method greedy --start 7.25,6.050000000000001,1.2807634675504138 --seed 1022201 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=309.89514164974696 --max-time 1179.81
# greedy: timeout, coverage 0.924 (bound 1.000)
gvdx explore --map plans/plan-22.yaml --method greedy --start 7.25,6.050000000000001,1.2807634675504138 --seed 1022201 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=315.61899927483165 --max-time 1179.81
# rrt: timeout, coverage 0.925 (bound 1.000)
gvdx explore --map plans/plan-22.yaml --method rrt --start 7.25,6.050000000000001,1.2807634675504138 --seed 1022201 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=315.61899927483165 --max-time 1179.81
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-23.yaml --method greedy --start 14.950000000000001,27.950000000000003,2.019406330292102 --seed 1023210 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=496.00000000000006 --max-time 2661.3450000000003
# greedy: timeout, coverage 0.945 (bound 1.000)
gvdx explore --map plans/plan-23.yaml --method greedy --start 14.950000000000001,27.950000000000003,2.019406330292102 --seed 1023210 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=496.00000000000006 --max-time 2661.3450000000003
# mexplore: stuck, coverage 0.504 (bound 1.000)
gvdx explore --map plans/plan-23.yaml --method mexplore --start 14.950000000000001,27.950000000000003,2.019406330292102 --seed 1023210 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=496.00000000000006 --max-time 2661.3450000000003
# nearest: timeout, coverage 0.934 (bound 1.000)
gvdx explore --map plans/plan-24.yaml --method nearest --start 1.35,20.650000000000002,2.431432528709661 --seed 1024219 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=1066.4894654563384 --max-time 1896.0
# greedy: timeout, coverage 0.579 (bound 1.000)
gvdx explore --map plans/plan-24.yaml --method greedy --start 1.35,20.650000000000002,2.431432528709661 --seed 1024219 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=1066.4894654563384 --max-time 1896.0
# mexplore: stuck, coverage 0.404 (bound 1.000)
gvdx explore --map plans/plan-24.yaml --method mexplore --start 1.35,20.650000000000002,2.431432528709661 --seed 1024219 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=1066.4894654563384 --max-time 1896.0
# rrt: timeout, coverage 0.505 (bound 1.000)
gvdx explore --map plans/plan-24.yaml --method rrt --start 1.35,20.650000000000002,2.431432528709661 --seed 1024219 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=1066.4894654563384 --max-time 1896.0
# nearest: timeout, coverage 0.398 (bound 1.000)
gvdx explore --map plans/plan-24.yaml --method nearest --start 1.35,20.650000000000002,2.431432528709661 --seed 1024219 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=1190.631601080067 --max-time 1896.0
# greedy: timeout, coverage 0.739 (bound 1.000)
gvdx explore --map plans/plan-24.yaml --method greedy --start 1.35,20.650000000000002,2.431432528709661 --seed 1024219 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=1190.631601080067 --max-time 1896.0
# mexplore: timeout, coverage 0.771 (bound 1.000)
gvdx explore --map plans/plan-24.yaml --method mexplore --start 1.35,20.650000000000002,2.431432528709661 --seed 1024219 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=1190.631601080067 --max-time 1896.0
# rrt: timeout, coverage 0.614 (bound 1.000)
gvdx explore --map plans/plan-24.yaml --method rrt --start 1.35,20.650000000000002,2.431432528709661 --seed 1024219 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=1190.631601080067 --max-time 1896.0
# rrt: finished, coverage 0.866 (bound 1.000)
gvdx explore --map plans/plan-25.yaml --method rrt --start 2.25,10.25,-0.2469520932019318 --seed 1025228 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1040.82
# rrt: finished, coverage 0.767 (bound 0.998)
gvdx explore --map plans/plan-25.yaml --method rrt --start 2.25,10.25,-0.2469520932019318 --seed 1025228 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1040.82
# greedy: stuck, coverage 0.984 (bound 1.000)
gvdx explore --map plans/plan-26.yaml --method greedy --start 14.65,15.450000000000001,0.15202809294192487 --seed 1026237 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=637.3333333333334 --max-time 3804.0
# greedy: timeout, coverage 0.987 (bound 1.000)
gvdx explore --map plans/plan-27.yaml --method greedy --start 16.650000000000002,27.85,2.7532640634191914 --seed 1027246 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=460.66666666666663 --max-time 2356.71
# mexplore: stuck, coverage 0.553 (bound 1.000)
gvdx explore --map plans/plan-27.yaml --method mexplore --start 16.650000000000002,27.85,2.7532640634191914 --seed 1027246 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=460.66666666666663 --max-time 2356.71
# nearest: timeout, coverage 0.933 (bound 0.997)
gvdx explore --map plans/plan-27.yaml --method nearest --start 16.650000000000002,27.85,2.7532640634191914 --seed 1027246 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=460.66666666666663 --max-time 2356.71
# greedy: timeout, coverage 0.833 (bound 0.997)
gvdx explore --map plans/plan-27.yaml --method greedy --start 16.650000000000002,27.85,2.7532640634191914 --seed 1027246 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=460.66666666666663 --max-time 2356.71
# rrt: timeout, coverage 0.930 (bound 0.997)
gvdx explore --map plans/plan-27.yaml --method rrt --start 16.650000000000002,27.85,2.7532640634191914 --seed 1027246 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=460.66666666666663 --max-time 2356.71
# nearest: timeout, coverage 0.883 (bound 0.911)
gvdx explore --map plans/plan-29.yaml --method nearest --start 0.55,13.55,-1.1872325528091419 --seed 1029264 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=968.9618561747394 --max-time 4226.37
# greedy: timeout, coverage 0.747 (bound 0.911)
gvdx explore --map plans/plan-29.yaml --method greedy --start 0.55,13.55,-1.1872325528091419 --seed 1029264 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=968.9618561747394 --max-time 4226.37
# mexplore: stuck, coverage 0.367 (bound 0.911)
gvdx explore --map plans/plan-29.yaml --method mexplore --start 0.55,13.55,-1.1872325528091419 --seed 1029264 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=968.9618561747394 --max-time 4226.37
# rrt: timeout, coverage 0.594 (bound 0.911)
gvdx explore --map plans/plan-29.yaml --method rrt --start 0.55,13.55,-1.1872325528091419 --seed 1029264 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=968.9618561747394 --max-time 4226.37
# nearest: timeout, coverage 0.284 (bound 0.308)
gvdx explore --map plans/plan-29.yaml --method nearest --start 0.55,13.55,-1.1872325528091419 --seed 1029264 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=667.3333333333334 --max-time 4226.37
# greedy: timeout, coverage 0.267 (bound 0.308)
gvdx explore --map plans/plan-29.yaml --method greedy --start 0.55,13.55,-1.1872325528091419 --seed 1029264 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=667.3333333333334 --max-time 4226.37
# mexplore: stuck, coverage 0.199 (bound 0.308)
gvdx explore --map plans/plan-29.yaml --method mexplore --start 0.55,13.55,-1.1872325528091419 --seed 1029264 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=667.3333333333334 --max-time 4226.37
# rrt: timeout, coverage 0.281 (bound 0.308)
gvdx explore --map plans/plan-29.yaml --method rrt --start 0.55,13.55,-1.1872325528091419 --seed 1029264 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=667.3333333333334 --max-time 4226.37
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-31.yaml --method greedy --start 53.25,34.550000000000004,-2.851185552995943 --seed 1031282 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=758.0 --max-time 5444.73
# greedy: stuck, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-33.yaml --method greedy --start 16.05,8.85,2.4804549519478236 --seed 1033300 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=434.6666666666667 --max-time 2174.7000000000003
# greedy: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-34.yaml --method greedy --start 46.650000000000006,18.650000000000002,-0.10374479467039643 --seed 1034309 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=698.0 --max-time 4623.0
# greedy: timeout, coverage 0.955 (bound 1.000)
gvdx explore --map plans/plan-34.yaml --method greedy --start 46.650000000000006,18.650000000000002,-0.10374479467039643 --seed 1034309 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=727.8329000574497 --max-time 4623.0
# rrt: finished, coverage 0.114 (bound 1.000)
gvdx explore --map plans/plan-35.yaml --method rrt --start 5.050000000000001,8.55,-2.412111538672597 --seed 1035318 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=451.23997094488413 --max-time 1316.385
# greedy: timeout, coverage 0.660 (bound 1.000)
gvdx explore --map plans/plan-37.yaml --method greedy --start 11.15,12.65,1.3264041862877063 --seed 1037336 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=600.6369405645495 --max-time 1138.395
# rrt: timeout, coverage 0.843 (bound 1.000)
gvdx explore --map plans/plan-37.yaml --method rrt --start 11.15,12.65,1.3264041862877063 --seed 1037336 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=600.6369405645495 --max-time 1138.395
# greedy: timeout, coverage 0.723 (bound 0.955)
gvdx explore --map plans/plan-37.yaml --method greedy --start 11.15,12.65,1.3264041862877063 --seed 1037336 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=627.8558919810462 --max-time 1138.395
# rrt: timeout, coverage 0.676 (bound 0.955)
gvdx explore --map plans/plan-37.yaml --method rrt --start 11.15,12.65,1.3264041862877063 --seed 1037336 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=627.8558919810462 --max-time 1138.395
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-38.yaml --method greedy --start 8.450000000000001,1.25,-1.4759384209699546 --seed 1038345 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=418.26604110715016 --max-time 1514.9399999999998
# greedy: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-39.yaml --method greedy --start 15.950000000000001,44.45,-1.429976308822351 --seed 1039354 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=528.3066854698824 --max-time 2702.76
# greedy: timeout, coverage 0.921 (bound 1.000)
gvdx explore --map plans/plan-39.yaml --method greedy --start 15.950000000000001,44.45,-1.429976308822351 --seed 1039354 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=642.4210673867187 --max-time 2702.76
# mexplore: finished, coverage 0.984 (bound 0.999)
gvdx explore --map plans/plan-41.yaml --method mexplore --start 14.05,14.350000000000001,2.2259303905887347 --seed 1041372 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1208.76
# mexplore: finished, coverage 0.819 (bound 0.999)
gvdx explore --map plans/plan-41.yaml --method mexplore --start 14.05,14.350000000000001,2.2259303905887347 --seed 1041372 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1208.76
# rrt: finished, coverage 0.681 (bound 0.999)
gvdx explore --map plans/plan-41.yaml --method rrt --start 14.05,14.350000000000001,2.2259303905887347 --seed 1041372 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1208.76
# greedy: timeout, coverage 0.803 (bound 0.837)
gvdx explore --map plans/plan-43.yaml --method greedy --start 10.05,3.85,1.04992200775221 --seed 1043390 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 843.75
# rrt: stuck, coverage 0.788 (bound 0.837)
gvdx explore --map plans/plan-43.yaml --method rrt --start 10.05,3.85,1.04992200775221 --seed 1043390 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 843.75
# greedy: timeout, coverage 0.964 (bound 1.000)
gvdx explore --map plans/plan-45.yaml --method greedy --start 2.35,1.35,0.35641541191679194 --seed 1045408 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=319.06195274171057 --max-time 860.475
# rrt: timeout, coverage 0.937 (bound 1.000)
gvdx explore --map plans/plan-45.yaml --method rrt --start 2.35,1.35,0.35641541191679194 --seed 1045408 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=319.06195274171057 --max-time 860.475
# rrt: timeout, coverage 0.837 (bound 1.000)
gvdx explore --map plans/plan-45.yaml --method rrt --start 2.35,1.35,0.35641541191679194 --seed 1045408 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=330.18614707572095 --max-time 860.475
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-47.yaml --method greedy --start 19.150000000000002,27.75,-0.6430102572753071 --seed 1047426 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=482.99971114940996 --max-time 2348.85
# greedy: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-48.yaml --method greedy --start 6.3500000000000005,4.75,-2.8525481726790947 --seed 1048435 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=379.3333333333333 --max-time 1800.1499999999999
# greedy: timeout, coverage 0.950 (bound 1.000)
gvdx explore --map plans/plan-48.yaml --method greedy --start 6.3500000000000005,4.75,-2.8525481726790947 --seed 1048435 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=379.3333333333333 --max-time 1800.1499999999999
# greedy: timeout, coverage 0.947 (bound 1.000)
gvdx explore --map plans/plan-49.yaml --method greedy --start 0.9500000000000001,13.850000000000001,-1.6824157141339864 --seed 1049444 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=344.1794128972088 --max-time 1440.96
# greedy: timeout, coverage 0.962 (bound 1.000)
gvdx explore --map plans/plan-51.yaml --method greedy --start 27.55,31.75,-1.0535938891491554 --seed 1051462 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=806.791966844114 --max-time 2945.88
# mexplore: stuck, coverage 0.617 (bound 1.000)
gvdx explore --map plans/plan-51.yaml --method mexplore --start 27.55,31.75,-1.0535938891491554 --seed 1051462 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=806.791966844114 --max-time 2945.88
# rrt: timeout, coverage 0.858 (bound 1.000)
gvdx explore --map plans/plan-51.yaml --method rrt --start 27.55,31.75,-1.0535938891491554 --seed 1051462 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=806.791966844114 --max-time 2945.88
# nearest: timeout, coverage 0.871 (bound 0.941)
gvdx explore --map plans/plan-51.yaml --method nearest --start 27.55,31.75,-1.0535938891491554 --seed 1051462 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=823.4782583451289 --max-time 2945.88
# greedy: timeout, coverage 0.853 (bound 0.941)
gvdx explore --map plans/plan-51.yaml --method greedy --start 27.55,31.75,-1.0535938891491554 --seed 1051462 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=823.4782583451289 --max-time 2945.88
# mexplore: stuck, coverage 0.835 (bound 0.941)
gvdx explore --map plans/plan-51.yaml --method mexplore --start 27.55,31.75,-1.0535938891491554 --seed 1051462 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=823.4782583451289 --max-time 2945.88
# rrt: timeout, coverage 0.799 (bound 0.941)
gvdx explore --map plans/plan-51.yaml --method rrt --start 27.55,31.75,-1.0535938891491554 --seed 1051462 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=823.4782583451289 --max-time 2945.88
# greedy: timeout, coverage 0.967 (bound 1.000)
gvdx explore --map plans/plan-52.yaml --method greedy --start 12.950000000000001,45.25,1.4284632349681026 --seed 1052471 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=560.6666666666666 --max-time 3183.96
# mexplore: stuck, coverage 0.937 (bound 1.000)
gvdx explore --map plans/plan-52.yaml --method mexplore --start 12.950000000000001,45.25,1.4284632349681026 --seed 1052471 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=560.6666666666666 --max-time 3183.96
# nearest: timeout, coverage 0.946 (bound 1.000)
gvdx explore --map plans/plan-52.yaml --method nearest --start 12.950000000000001,45.25,1.4284632349681026 --seed 1052471 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=560.6666666666666 --max-time 3183.96
# greedy: timeout, coverage 0.850 (bound 1.000)
gvdx explore --map plans/plan-52.yaml --method greedy --start 12.950000000000001,45.25,1.4284632349681026 --seed 1052471 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=560.6666666666666 --max-time 3183.96
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-55.yaml --method greedy --start 16.85,12.450000000000001,-0.39769381938007253 --seed 1055498 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1191.8700000000001
# nearest: timeout, coverage 0.836 (bound 0.888)
gvdx explore --map plans/plan-56.yaml --method nearest --start 5.050000000000001,18.650000000000002,0.41470240901234323 --seed 1056507 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=466.7235687744936 --max-time 1072.35
# greedy: timeout, coverage 0.484 (bound 0.888)
gvdx explore --map plans/plan-56.yaml --method greedy --start 5.050000000000001,18.650000000000002,0.41470240901234323 --seed 1056507 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=466.7235687744936 --max-time 1072.35
# mexplore: timeout, coverage 0.876 (bound 0.888)
gvdx explore --map plans/plan-56.yaml --method mexplore --start 5.050000000000001,18.650000000000002,0.41470240901234323 --seed 1056507 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=466.7235687744936 --max-time 1072.35
# rrt: timeout, coverage 0.675 (bound 0.888)
gvdx explore --map plans/plan-56.yaml --method rrt --start 5.050000000000001,18.650000000000002,0.41470240901234323 --seed 1056507 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=466.7235687744936 --max-time 1072.35
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-57.yaml --method greedy --start 10.05,1.75,1.4517533141802286 --seed 1057516 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 843.0
# greedy: timeout, coverage 0.960 (bound 1.000)
gvdx explore --map plans/plan-58.yaml --method greedy --start 8.75,20.950000000000003,0.9919522755812444 --seed 1058525 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=580.6058197684042 --max-time 2445.9900000000002
# greedy: timeout, coverage 0.945 (bound 1.000)
gvdx explore --map plans/plan-58.yaml --method greedy --start 8.75,20.950000000000003,0.9919522755812444 --seed 1058525 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=588.511062685916 --max-time 2445.9900000000002
# rrt: timeout, coverage 0.944 (bound 1.000)
gvdx explore --map plans/plan-58.yaml --method rrt --start 8.75,20.950000000000003,0.9919522755812444 --seed 1058525 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=588.511062685916 --max-time 2445.9900000000002
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-59.yaml --method greedy --start 4.95,22.35,3.0874589211544645 --seed 1059534 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=846.0860505087586 --max-time 2099.985
# mexplore: stuck, coverage 0.741 (bound 1.000)
gvdx explore --map plans/plan-59.yaml --method mexplore --start 4.95,22.35,3.0874589211544645 --seed 1059534 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=846.0860505087586 --max-time 2099.985
# rrt: timeout, coverage 0.971 (bound 1.000)
gvdx explore --map plans/plan-59.yaml --method rrt --start 4.95,22.35,3.0874589211544645 --seed 1059534 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=846.0860505087586 --max-time 2099.985
# nearest: timeout, coverage 0.945 (bound 1.000)
gvdx explore --map plans/plan-59.yaml --method nearest --start 4.95,22.35,3.0874589211544645 --seed 1059534 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=861.8572866750854 --max-time 2099.985
# greedy: timeout, coverage 0.944 (bound 1.000)
gvdx explore --map plans/plan-59.yaml --method greedy --start 4.95,22.35,3.0874589211544645 --seed 1059534 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=861.8572866750854 --max-time 2099.985
# mexplore: stuck, coverage 0.705 (bound 1.000)
gvdx explore --map plans/plan-59.yaml --method mexplore --start 4.95,22.35,3.0874589211544645 --seed 1059534 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=861.8572866750854 --max-time 2099.985
# rrt: finished, coverage 0.914 (bound 1.000)
gvdx explore --map plans/plan-59.yaml --method rrt --start 4.95,22.35,3.0874589211544645 --seed 1059534 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=861.8572866750854 --max-time 2099.985
# greedy: timeout, coverage 0.893 (bound 1.000)
gvdx explore --map plans/plan-60.yaml --method greedy --start 9.65,8.35,2.0052517411253916 --seed 1060543 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=322.75468957064413 --max-time 900.105
# greedy: timeout, coverage 0.867 (bound 1.000)
gvdx explore --map plans/plan-62.yaml --method greedy --start 29.75,6.95,0.887606191893064 --seed 1062561 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=788.5076955966467 --max-time 2768.6400000000003
# mexplore: stuck, coverage 0.500 (bound 1.000)
gvdx explore --map plans/plan-62.yaml --method mexplore --start 29.75,6.95,0.887606191893064 --seed 1062561 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=788.5076955966467 --max-time 2768.6400000000003
# rrt: timeout, coverage 0.933 (bound 1.000)
gvdx explore --map plans/plan-62.yaml --method rrt --start 29.75,6.95,0.887606191893064 --seed 1062561 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=788.5076955966467 --max-time 2768.6400000000003
# greedy: timeout, coverage 0.622 (bound 0.665)
gvdx explore --map plans/plan-62.yaml --method greedy --start 29.75,6.95,0.887606191893064 --seed 1062561 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=568.7364594303315 --max-time 2768.6400000000003
# mexplore: stuck, coverage 0.343 (bound 0.665)
gvdx explore --map plans/plan-62.yaml --method mexplore --start 29.75,6.95,0.887606191893064 --seed 1062561 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=568.7364594303315 --max-time 2768.6400000000003
# greedy: timeout, coverage 0.935 (bound 0.955)
gvdx explore --map plans/plan-63.yaml --method greedy --start 57.75,3.5500000000000003,2.445278213066943 --seed 1063570 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=743.5533905932714 --max-time 3867.0
# rrt: timeout, coverage 0.931 (bound 0.955)
gvdx explore --map plans/plan-63.yaml --method rrt --start 57.75,3.5500000000000003,2.445278213066943 --seed 1063570 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=743.5533905932714 --max-time 3867.0
# rrt: finished, coverage 0.743 (bound 1.000)
gvdx explore --map plans/plan-64.yaml --method rrt --start 7.25,10.75,1.57486110398722 --seed 1064579 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1230.0
# nearest: timeout, coverage 0.972 (bound 0.999)
gvdx explore --map plans/plan-65.yaml --method nearest --start 10.450000000000001,55.650000000000006,-2.9787322734334305 --seed 1065588 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=1090.6593547869707 --max-time 3763.8600000000006
# greedy: timeout, coverage 0.724 (bound 0.999)
gvdx explore --map plans/plan-65.yaml --method greedy --start 10.450000000000001,55.650000000000006,-2.9787322734334305 --seed 1065588 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=1090.6593547869707 --max-time 3763.8600000000006
# mexplore: stuck, coverage 0.576 (bound 0.999)
gvdx explore --map plans/plan-65.yaml --method mexplore --start 10.450000000000001,55.650000000000006,-2.9787322734334305 --seed 1065588 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=1090.6593547869707 --max-time 3763.8600000000006
# rrt: timeout, coverage 0.615 (bound 0.999)
gvdx explore --map plans/plan-65.yaml --method rrt --start 10.450000000000001,55.650000000000006,-2.9787322734334305 --seed 1065588 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=1090.6593547869707 --max-time 3763.8600000000006
# nearest: timeout, coverage 0.851 (bound 0.957)
gvdx explore --map plans/plan-65.yaml --method nearest --start 10.450000000000001,55.650000000000006,-2.9787322734334305 --seed 1065588 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=1144.3162090364615 --max-time 3763.8600000000006
# greedy: timeout, coverage 0.788 (bound 0.957)
gvdx explore --map plans/plan-65.yaml --method greedy --start 10.450000000000001,55.650000000000006,-2.9787322734334305 --seed 1065588 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=1144.3162090364615 --max-time 3763.8600000000006
# mexplore: stuck, coverage 0.492 (bound 0.957)
gvdx explore --map plans/plan-65.yaml --method mexplore --start 10.450000000000001,55.650000000000006,-2.9787322734334305 --seed 1065588 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=1144.3162090364615 --max-time 3763.8600000000006
# rrt: timeout, coverage 0.707 (bound 0.957)
gvdx explore --map plans/plan-65.yaml --method rrt --start 10.450000000000001,55.650000000000006,-2.9787322734334305 --seed 1065588 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=1144.3162090364615 --max-time 3763.8600000000006
# greedy: timeout, coverage 0.996 (bound 1.000)
gvdx explore --map plans/plan-69.yaml --method greedy --start 3.6500000000000004,27.35,-2.549238874826027 --seed 1069624 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=553.3333333333334 --max-time 3160.56
# greedy: timeout, coverage 0.926 (bound 1.000)
gvdx explore --map plans/plan-69.yaml --method greedy --start 3.6500000000000004,27.35,-2.549238874826027 --seed 1069624 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=553.3333333333334 --max-time 3160.56
# mexplore: stuck, coverage 0.923 (bound 1.000)
gvdx explore --map plans/plan-69.yaml --method mexplore --start 3.6500000000000004,27.35,-2.549238874826027 --seed 1069624 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=553.3333333333334 --max-time 3160.56
# greedy: timeout, coverage 0.997 (bound 1.000)
gvdx explore --map plans/plan-73.yaml --method greedy --start 34.85,25.55,-2.136473073026707 --seed 1073660 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=486.6666666666667 --max-time 2566.6349999999998
# nearest: stuck, coverage 0.948 (bound 1.000)
gvdx explore --map plans/plan-73.yaml --method nearest --start 34.85,25.55,-2.136473073026707 --seed 1073660 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=486.6666666666667 --max-time 2566.6349999999998
# greedy: timeout, coverage 0.922 (bound 1.000)
gvdx explore --map plans/plan-73.yaml --method greedy --start 34.85,25.55,-2.136473073026707 --seed 1073660 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=486.6666666666667 --max-time 2566.6349999999998
# greedy: timeout, coverage 0.996 (bound 1.000)
gvdx explore --map plans/plan-75.yaml --method greedy --start 23.75,32.65,0.1944166720361764 --seed 1075678 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=494.0 --max-time 2507.55
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-76.yaml --method greedy --start 9.15,6.65,-1.8552930875740408 --seed 1076687 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=324.6666666666667 --max-time 1482.4499999999998
# mexplore: finished, coverage 0.612 (bound 1.000)
gvdx explore --map plans/plan-77.yaml --method mexplore --start 8.85,7.550000000000001,-1.8789867628031196 --seed 1077696 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 787.5
# greedy: timeout, coverage 0.990 (bound 1.000)
gvdx explore --map plans/plan-79.yaml --method greedy --start 19.35,4.3500000000000005,-2.7881510771985627 --seed 1079714 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=550.100913559812 --max-time 2359.11
# rrt: finished, coverage 0.969 (bound 1.000)
gvdx explore --map plans/plan-79.yaml --method rrt --start 19.35,4.3500000000000005,-2.7881510771985627 --seed 1079714 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=550.100913559812 --max-time 2359.11
# greedy: timeout, coverage 0.956 (bound 1.000)
gvdx explore --map plans/plan-79.yaml --method greedy --start 19.35,4.3500000000000005,-2.7881510771985627 --seed 1079714 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=581.3279938488558 --max-time 2359.11
# mexplore: stuck, coverage 0.853 (bound 1.000)
gvdx explore --map plans/plan-79.yaml --method mexplore --start 19.35,4.3500000000000005,-2.7881510771985627 --seed 1079714 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=581.3279938488558 --max-time 2359.11
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-81.yaml --method greedy --start 17.85,2.85,-0.4774025026228381 --seed 1081732 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=340.0 --max-time 1512.0
# greedy: timeout, coverage 0.993 (bound 1.000)
gvdx explore --map plans/plan-82.yaml --method greedy --start 2.15,28.85,-2.407326820846318 --seed 1082741 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=499.33333333333337 --max-time 2474.9700000000003
# nearest: timeout, coverage 0.910 (bound 0.999)
gvdx explore --map plans/plan-82.yaml --method nearest --start 2.15,28.85,-2.407326820846318 --seed 1082741 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=517.8477631085063 --max-time 2474.9700000000003
# greedy: timeout, coverage 0.847 (bound 0.999)
gvdx explore --map plans/plan-82.yaml --method greedy --start 2.15,28.85,-2.407326820846318 --seed 1082741 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=517.8477631085063 --max-time 2474.9700000000003
# mexplore: stuck, coverage 0.716 (bound 0.999)
gvdx explore --map plans/plan-82.yaml --method mexplore --start 2.15,28.85,-2.407326820846318 --seed 1082741 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=517.8477631085063 --max-time 2474.9700000000003
# rrt: timeout, coverage 0.927 (bound 0.999)
gvdx explore --map plans/plan-82.yaml --method rrt --start 2.15,28.85,-2.407326820846318 --seed 1082741 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=517.8477631085063 --max-time 2474.9700000000003
# nearest: timeout, coverage 0.943 (bound 1.000)
gvdx explore --map plans/plan-83.yaml --method nearest --start 7.3500000000000005,8.75,1.4726183384907703 --seed 1083750 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=513.7888886054576 --max-time 1131.99
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-83.yaml --method greedy --start 7.3500000000000005,8.75,1.4726183384907703 --seed 1083750 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=513.7888886054576 --max-time 1131.99
# rrt: timeout, coverage 0.915 (bound 1.000)
gvdx explore --map plans/plan-83.yaml --method rrt --start 7.3500000000000005,8.75,1.4726183384907703 --seed 1083750 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=513.7888886054576 --max-time 1131.99
# nearest: timeout, coverage 0.913 (bound 1.000)
gvdx explore --map plans/plan-83.yaml --method nearest --start 7.3500000000000005,8.75,1.4726183384907703 --seed 1083750 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=532.6173157302036 --max-time 1131.99
# greedy: timeout, coverage 0.892 (bound 1.000)
gvdx explore --map plans/plan-83.yaml --method greedy --start 7.3500000000000005,8.75,1.4726183384907703 --seed 1083750 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=532.6173157302036 --max-time 1131.99
# rrt: timeout, coverage 0.811 (bound 1.000)
gvdx explore --map plans/plan-83.yaml --method rrt --start 7.3500000000000005,8.75,1.4726183384907703 --seed 1083750 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=532.6173157302036 --max-time 1131.99
# mexplore: stuck, coverage 0.579 (bound 1.000)
gvdx explore --map plans/plan-86.yaml --method mexplore --start 12.450000000000001,1.25,-1.0478641016081003 --seed 1086777 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 813.0
# greedy: timeout, coverage 0.894 (bound 1.000)
gvdx explore --map plans/plan-86.yaml --method greedy --start 12.450000000000001,1.25,-1.0478641016081003 --seed 1086777 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 813.0
# mexplore: stuck, coverage 0.526 (bound 1.000)
gvdx explore --map plans/plan-86.yaml --method mexplore --start 12.450000000000001,1.25,-1.0478641016081003 --seed 1086777 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 813.0
# greedy: timeout, coverage 0.998 (bound 1.000)
gvdx explore --map plans/plan-87.yaml --method greedy --start 1.25,9.450000000000001,0.2561808590923813 --seed 1087786 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=356.99158227686263 --max-time 1529.955
# greedy: timeout, coverage 0.944 (bound 1.000)
gvdx explore --map plans/plan-87.yaml --method greedy --start 1.25,9.450000000000001,0.2561808590923813 --seed 1087786 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=360.62068281946006 --max-time 1529.955
# nearest: timeout, coverage 0.911 (bound 1.000)
gvdx explore --map plans/plan-88.yaml --method nearest --start 12.75,4.75,-1.677559277538807 --seed 1088795 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=899.3801341733893 --max-time 1671.0
# greedy: timeout, coverage 0.838 (bound 1.000)
gvdx explore --map plans/plan-88.yaml --method greedy --start 12.75,4.75,-1.677559277538807 --seed 1088795 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=899.3801341733893 --max-time 1671.0
# mexplore: timeout, coverage 0.594 (bound 1.000)
gvdx explore --map plans/plan-88.yaml --method mexplore --start 12.75,4.75,-1.677559277538807 --seed 1088795 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=899.3801341733893 --max-time 1671.0
# rrt: timeout, coverage 0.681 (bound 1.000)
gvdx explore --map plans/plan-88.yaml --method rrt --start 12.75,4.75,-1.677559277538807 --seed 1088795 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=899.3801341733893 --max-time 1671.0
# nearest: timeout, coverage 0.548 (bound 0.642)
gvdx explore --map plans/plan-88.yaml --method nearest --start 12.75,4.75,-1.677559277538807 --seed 1088795 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=558.4474263995766 --max-time 1671.0
# greedy: timeout, coverage 0.543 (bound 0.642)
gvdx explore --map plans/plan-88.yaml --method greedy --start 12.75,4.75,-1.677559277538807 --seed 1088795 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=558.4474263995766 --max-time 1671.0
# mexplore: stuck, coverage 0.433 (bound 0.642)
gvdx explore --map plans/plan-88.yaml --method mexplore --start 12.75,4.75,-1.677559277538807 --seed 1088795 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=558.4474263995766 --max-time 1671.0
# rrt: timeout, coverage 0.495 (bound 0.642)
gvdx explore --map plans/plan-88.yaml --method rrt --start 12.75,4.75,-1.677559277538807 --seed 1088795 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=558.4474263995766 --max-time 1671.0
# nearest: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-89.yaml --method nearest --start 9.05,15.850000000000001,2.455812166229851 --seed 1089804 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=1033.455266421526 --max-time 1518.0
# greedy: timeout, coverage 0.635 (bound 1.000)
gvdx explore --map plans/plan-89.yaml --method greedy --start 9.05,15.850000000000001,2.455812166229851 --seed 1089804 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=1033.455266421526 --max-time 1518.0
# mexplore: timeout, coverage 0.841 (bound 1.000)
gvdx explore --map plans/plan-89.yaml --method mexplore --start 9.05,15.850000000000001,2.455812166229851 --seed 1089804 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=1033.455266421526 --max-time 1518.0
# rrt: timeout, coverage 0.665 (bound 1.000)
gvdx explore --map plans/plan-89.yaml --method rrt --start 9.05,15.850000000000001,2.455812166229851 --seed 1089804 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=1033.455266421526 --max-time 1518.0
# greedy: timeout, coverage 0.530 (bound 1.000)
gvdx explore --map plans/plan-89.yaml --method greedy --start 9.05,15.850000000000001,2.455812166229851 --seed 1089804 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=1080.5124573799421 --max-time 1518.0
# mexplore: timeout, coverage 0.841 (bound 1.000)
gvdx explore --map plans/plan-89.yaml --method mexplore --start 9.05,15.850000000000001,2.455812166229851 --seed 1089804 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=1080.5124573799421 --max-time 1518.0
# rrt: timeout, coverage 0.522 (bound 1.000)
gvdx explore --map plans/plan-89.yaml --method rrt --start 9.05,15.850000000000001,2.455812166229851 --seed 1089804 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=1080.5124573799421 --max-time 1518.0
# greedy: timeout, coverage 0.997 (bound 0.999)
gvdx explore --map plans/plan-90.yaml --method greedy --start 22.650000000000002,3.6500000000000004,-2.276844289810342 --seed 1090813 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=304.7188069912027 --max-time 1225.4850000000001
# greedy: timeout, coverage 0.934 (bound 0.999)
gvdx explore --map plans/plan-90.yaml --method greedy --start 22.650000000000002,3.6500000000000004,-2.276844289810342 --seed 1090813 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=313.6778737778779 --max-time 1225.4850000000001
# greedy: timeout, coverage 0.818 (bound 0.819)
gvdx explore --map plans/plan-92.yaml --method greedy --start 12.05,3.35,1.2896476909402708 --seed 1092831 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=464.38855189653424 --max-time 2134.575
# greedy: timeout, coverage 0.752 (bound 0.812)
gvdx explore --map plans/plan-92.yaml --method greedy --start 12.05,3.35,1.2896476909402708 --seed 1092831 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=469.56012477178786 --max-time 2134.575
# mexplore: stuck, coverage 0.395 (bound 0.812)
gvdx explore --map plans/plan-92.yaml --method mexplore --start 12.05,3.35,1.2896476909402708 --seed 1092831 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=469.56012477178786 --max-time 2134.575
# rrt: timeout, coverage 0.754 (bound 0.812)
gvdx explore --map plans/plan-92.yaml --method rrt --start 12.05,3.35,1.2896476909402708 --seed 1092831 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=469.56012477178786 --max-time 2134.575
# greedy: timeout, coverage 0.998 (bound 1.000)
gvdx explore --map plans/plan-93.yaml --method greedy --start 36.25,14.65,-2.665105115587941 --seed 1093840 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=700.0 --max-time 4650.0
# nearest: timeout, coverage 0.950 (bound 0.999)
gvdx explore --map plans/plan-93.yaml --method nearest --start 36.25,14.65,-2.665105115587941 --seed 1093840 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=700.0 --max-time 4650.0
# greedy: timeout, coverage 0.938 (bound 0.999)
gvdx explore --map plans/plan-93.yaml --method greedy --start 36.25,14.65,-2.665105115587941 --seed 1093840 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=700.0 --max-time 4650.0
# mexplore: stuck, coverage 0.937 (bound 0.999)
gvdx explore --map plans/plan-93.yaml --method mexplore --start 36.25,14.65,-2.665105115587941 --seed 1093840 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=700.0 --max-time 4650.0
# rrt: timeout, coverage 0.949 (bound 0.999)
gvdx explore --map plans/plan-93.yaml --method rrt --start 36.25,14.65,-2.665105115587941 --seed 1093840 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=700.0 --max-time 4650.0
# mexplore: finished, coverage 0.389 (bound 1.000)
gvdx explore --map plans/plan-94.yaml --method mexplore --start 8.15,5.65,-2.920910872256183 --seed 1094849 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 765.36
# rrt: finished, coverage 0.390 (bound 1.000)
gvdx explore --map plans/plan-94.yaml --method rrt --start 8.15,5.65,-2.920910872256183 --seed 1094849 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 765.36
# nearest: timeout, coverage 0.712 (bound 0.928)
gvdx explore --map plans/plan-96.yaml --method nearest --start 4.65,8.05,1.3365834474334726 --seed 1096867 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=1266.4210673866944 --max-time 1770.0
# greedy: timeout, coverage 0.674 (bound 0.928)
gvdx explore --map plans/plan-96.yaml --method greedy --start 4.65,8.05,1.3365834474334726 --seed 1096867 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=1266.4210673866944 --max-time 1770.0
# mexplore: stuck, coverage 0.048 (bound 0.928)
gvdx explore --map plans/plan-96.yaml --method mexplore --start 4.65,8.05,1.3365834474334726 --seed 1096867 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=1266.4210673866944 --max-time 1770.0
# greedy: timeout, coverage 0.266 (bound 0.301)
gvdx explore --map plans/plan-96.yaml --method greedy --start 4.65,8.05,1.3365834474334726 --seed 1096867 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=580.9083211561733 --max-time 1770.0
# rrt: timeout, coverage 0.255 (bound 0.301)
gvdx explore --map plans/plan-96.yaml --method rrt --start 4.65,8.05,1.3365834474334726 --seed 1096867 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=580.9083211561733 --max-time 1770.0
# greedy: timeout, coverage 0.978 (bound 1.000)
gvdx explore --map plans/plan-98.yaml --method greedy --start 11.350000000000001,53.25,-3.0514511305587355 --seed 1098885 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=780.0501679293105 --max-time 4641.0
# mexplore: finished, coverage 0.955 (bound 1.000)
gvdx explore --map plans/plan-98.yaml --method mexplore --start 11.350000000000001,53.25,-3.0514511305587355 --seed 1098885 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=780.0501679293105 --max-time 4641.0
# rrt: timeout, coverage 0.958 (bound 1.000)
gvdx explore --map plans/plan-98.yaml --method rrt --start 11.350000000000001,53.25,-3.0514511305587355 --seed 1098885 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=780.0501679293105 --max-time 4641.0
# nearest: timeout, coverage 0.849 (bound 0.994)
gvdx explore --map plans/plan-98.yaml --method nearest --start 11.350000000000001,53.25,-3.0514511305587355 --seed 1098885 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=805.4620006000381 --max-time 4641.0
# greedy: timeout, coverage 0.676 (bound 0.994)
gvdx explore --map plans/plan-98.yaml --method greedy --start 11.350000000000001,53.25,-3.0514511305587355 --seed 1098885 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=805.4620006000381 --max-time 4641.0
# mexplore: stuck, coverage 0.439 (bound 0.994)
gvdx explore --map plans/plan-98.yaml --method mexplore --start 11.350000000000001,53.25,-3.0514511305587355 --seed 1098885 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=805.4620006000381 --max-time 4641.0
# rrt: timeout, coverage 0.759 (bound 0.994)
gvdx explore --map plans/plan-98.yaml --method rrt --start 11.350000000000001,53.25,-3.0514511305587355 --seed 1098885 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=805.4620006000381 --max-time 4641.0
# greedy: timeout, coverage 0.476 (bound 1.000)
gvdx explore --map plans/plan-101.yaml --method greedy --start 20.450000000000003,15.350000000000001,2.5193281631054703 --seed 1101912 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=788.5550741378983 --max-time 1585.5
# mexplore: stuck, coverage 0.218 (bound 1.000)
gvdx explore --map plans/plan-101.yaml --method mexplore --start 20.450000000000003,15.350000000000001,2.5193281631054703 --seed 1101912 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=788.5550741378983 --max-time 1585.5
# rrt: timeout, coverage 0.786 (bound 1.000)
gvdx explore --map plans/plan-101.yaml --method rrt --start 20.450000000000003,15.350000000000001,2.5193281631054703 --seed 1101912 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=788.5550741378983 --max-time 1585.5
# greedy: timeout, coverage 0.650 (bound 1.000)
gvdx explore --map plans/plan-101.yaml --method greedy --start 20.450000000000003,15.350000000000001,2.5193281631054703 --seed 1101912 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=812.5550741378978 --max-time 1585.5
# mexplore: stuck, coverage 0.201 (bound 1.000)
gvdx explore --map plans/plan-101.yaml --method mexplore --start 20.450000000000003,15.350000000000001,2.5193281631054703 --seed 1101912 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=812.5550741378978 --max-time 1585.5
# rrt: timeout, coverage 0.486 (bound 1.000)
gvdx explore --map plans/plan-101.yaml --method rrt --start 20.450000000000003,15.350000000000001,2.5193281631054703 --seed 1101912 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=812.5550741378978 --max-time 1585.5
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-102.yaml --method greedy --start 7.95,13.05,1.9612724160747526 --seed 1102921 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1261.5
# greedy: timeout, coverage 0.937 (bound 1.000)
gvdx explore --map plans/plan-102.yaml --method greedy --start 7.95,13.05,1.9612724160747526 --seed 1102921 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1261.5
# rrt: finished, coverage 0.943 (bound 1.000)
gvdx explore --map plans/plan-105.yaml --method rrt --start 10.850000000000001,15.950000000000001,0.07736455668406306 --seed 1105948 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=343.33333333333337 --max-time 1567.5
# greedy: timeout, coverage 0.979 (bound 1.000)
gvdx explore --map plans/plan-108.yaml --method greedy --start 16.95,1.9500000000000002,-0.6031256124169122 --seed 1108975 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=674.0 --max-time 4333.32
# mexplore: stuck, coverage 0.559 (bound 1.000)
gvdx explore --map plans/plan-108.yaml --method mexplore --start 16.95,1.9500000000000002,-0.6031256124169122 --seed 1108975 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=674.0 --max-time 4333.32
# nearest: timeout, coverage 0.939 (bound 0.998)
gvdx explore --map plans/plan-108.yaml --method nearest --start 16.95,1.9500000000000002,-0.6031256124169122 --seed 1108975 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=674.0 --max-time 4333.32
# greedy: timeout, coverage 0.862 (bound 0.998)
gvdx explore --map plans/plan-108.yaml --method greedy --start 16.95,1.9500000000000002,-0.6031256124169122 --seed 1108975 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=674.0 --max-time 4333.32
# mexplore: stuck, coverage 0.884 (bound 0.998)
gvdx explore --map plans/plan-108.yaml --method mexplore --start 16.95,1.9500000000000002,-0.6031256124169122 --seed 1108975 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=674.0 --max-time 4333.32
# rrt: timeout, coverage 0.916 (bound 0.998)
gvdx explore --map plans/plan-108.yaml --method rrt --start 16.95,1.9500000000000002,-0.6031256124169122 --seed 1108975 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=674.0 --max-time 4333.32
# greedy: timeout, coverage 0.991 (bound 1.000)
gvdx explore --map plans/plan-109.yaml --method greedy --start 25.950000000000003,22.35,1.4586317745419919 --seed 1109984 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=594.1205383941619 --max-time 2075.76
# greedy: stuck, coverage 0.314 (bound 0.336)
gvdx explore --map plans/plan-109.yaml --method greedy --start 25.950000000000003,22.35,1.4586317745419919 --seed 1109984 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=420.0 --max-time 2075.76
# greedy: timeout, coverage 0.961 (bound 1.000)
gvdx explore --map plans/plan-110.yaml --method greedy --start 35.45,33.550000000000004,-0.5865614747186707 --seed 1110993 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=793.1547374289792 --max-time 4218.0
# mexplore: stuck, coverage 0.567 (bound 1.000)
gvdx explore --map plans/plan-110.yaml --method mexplore --start 35.45,33.550000000000004,-0.5865614747186707 --seed 1110993 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=793.1547374289792 --max-time 4218.0
# rrt: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-110.yaml --method rrt --start 35.45,33.550000000000004,-0.5865614747186707 --seed 1110993 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=793.1547374289792 --max-time 4218.0
# greedy: timeout, coverage 0.871 (bound 0.987)
gvdx explore --map plans/plan-110.yaml --method greedy --start 35.45,33.550000000000004,-0.5865614747186707 --seed 1110993 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=803.2691193458144 --max-time 4218.0
# rrt: timeout, coverage 0.930 (bound 0.987)
gvdx explore --map plans/plan-110.yaml --method rrt --start 35.45,33.550000000000004,-0.5865614747186707 --seed 1110993 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=803.2691193458144 --max-time 4218.0
# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-111.yaml --method nearest --start 42.150000000000006,25.05,-1.772912020087141 --seed 1112002 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=637.3333333333334 --max-time 4027.125
# greedy: timeout, coverage 0.942 (bound 1.000)
gvdx explore --map plans/plan-111.yaml --method greedy --start 42.150000000000006,25.05,-1.772912020087141 --seed 1112002 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=637.3333333333334 --max-time 4027.125
# mexplore: stuck, coverage 0.847 (bound 1.000)
gvdx explore --map plans/plan-111.yaml --method mexplore --start 42.150000000000006,25.05,-1.772912020087141 --seed 1112002 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=637.3333333333334 --max-time 4027.125
# rrt: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-111.yaml --method rrt --start 42.150000000000006,25.05,-1.772912020087141 --seed 1112002 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=637.3333333333334 --max-time 4027.125
# nearest: timeout, coverage 0.901 (bound 0.999)
gvdx explore --map plans/plan-111.yaml --method nearest --start 42.150000000000006,25.05,-1.772912020087141 --seed 1112002 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=637.3333333333334 --max-time 4027.125
# greedy: timeout, coverage 0.808 (bound 0.999)
gvdx explore --map plans/plan-111.yaml --method greedy --start 42.150000000000006,25.05,-1.772912020087141 --seed 1112002 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=637.3333333333334 --max-time 4027.125
# mexplore: timeout, coverage 0.867 (bound 0.999)
gvdx explore --map plans/plan-111.yaml --method mexplore --start 42.150000000000006,25.05,-1.772912020087141 --seed 1112002 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=637.3333333333334 --max-time 4027.125
# rrt: timeout, coverage 0.826 (bound 0.999)
gvdx explore --map plans/plan-111.yaml --method rrt --start 42.150000000000006,25.05,-1.772912020087141 --seed 1112002 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=637.3333333333334 --max-time 4027.125
# greedy: timeout, coverage 0.996 (bound 1.000)
gvdx explore --map plans/plan-112.yaml --method greedy --start 4.95,24.75,0.2134611187159705 --seed 1113011 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=414.0 --max-time 2010.87
# nearest: stuck, coverage 0.933 (bound 0.998)
gvdx explore --map plans/plan-112.yaml --method nearest --start 4.95,24.75,0.2134611187159705 --seed 1113011 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=414.0 --max-time 2010.87
# greedy: timeout, coverage 0.931 (bound 0.998)
gvdx explore --map plans/plan-112.yaml --method greedy --start 4.95,24.75,0.2134611187159705 --seed 1113011 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=414.0 --max-time 2010.87
# rrt: timeout, coverage 0.930 (bound 0.998)
gvdx explore --map plans/plan-112.yaml --method rrt --start 4.95,24.75,0.2134611187159705 --seed 1113011 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=414.0 --max-time 2010.87
# greedy: timeout, coverage 0.665 (bound 0.962)
gvdx explore --map plans/plan-113.yaml --method greedy --start 11.55,7.65,-1.168408611463649 --seed 1114020 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=519.2954783586714 --max-time 1195.815
# rrt: timeout, coverage 0.720 (bound 0.962)
gvdx explore --map plans/plan-113.yaml --method rrt --start 11.55,7.65,-1.168408611463649 --seed 1114020 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=519.2954783586714 --max-time 1195.815
# greedy: timeout, coverage 0.735 (bound 0.847)
gvdx explore --map plans/plan-113.yaml --method greedy --start 11.55,7.65,-1.168408611463649 --seed 1114020 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=545.6386241091789 --max-time 1195.815
# rrt: timeout, coverage 0.665 (bound 0.847)
gvdx explore --map plans/plan-113.yaml --method rrt --start 11.55,7.65,-1.168408611463649 --seed 1114020 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=545.6386241091789 --max-time 1195.815
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-114.yaml --method greedy --start 3.45,52.35,0.5076338545197334 --seed 1115029 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=641.3333333333334 --max-time 3858.0
# nearest: stuck, coverage 0.984 (bound 1.000)
gvdx explore --map plans/plan-114.yaml --method nearest --start 3.45,52.35,0.5076338545197334 --seed 1115029 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=641.3333333333334 --max-time 3858.0
# greedy: timeout, coverage 0.983 (bound 1.000)
gvdx explore --map plans/plan-114.yaml --method greedy --start 3.45,52.35,0.5076338545197334 --seed 1115029 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=641.3333333333334 --max-time 3858.0
# nearest: timeout, coverage 0.975 (bound 1.000)
gvdx explore --map plans/plan-116.yaml --method nearest --start 28.450000000000003,39.650000000000006,-2.36753222450948 --seed 1117047 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=930.5158244691997 --max-time 4326.0
# greedy: timeout, coverage 0.758 (bound 1.000)
gvdx explore --map plans/plan-116.yaml --method greedy --start 28.450000000000003,39.650000000000006,-2.36753222450948 --seed 1117047 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=930.5158244691997 --max-time 4326.0
# rrt: timeout, coverage 0.856 (bound 1.000)
gvdx explore --map plans/plan-116.yaml --method rrt --start 28.450000000000003,39.650000000000006,-2.36753222450948 --seed 1117047 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=930.5158244691997 --max-time 4326.0
# nearest: timeout, coverage 0.766 (bound 0.917)
gvdx explore --map plans/plan-116.yaml --method nearest --start 28.450000000000003,39.650000000000006,-2.36753222450948 --seed 1117047 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=1029.2102448427538 --max-time 4326.0
# greedy: timeout, coverage 0.829 (bound 0.917)
gvdx explore --map plans/plan-116.yaml --method greedy --start 28.450000000000003,39.650000000000006,-2.36753222450948 --seed 1117047 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=1029.2102448427538 --max-time 4326.0
# mexplore: timeout, coverage 0.846 (bound 0.917)
gvdx explore --map plans/plan-116.yaml --method mexplore --start 28.450000000000003,39.650000000000006,-2.36753222450948 --seed 1117047 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=1029.2102448427538 --max-time 4326.0
# rrt: timeout, coverage 0.684 (bound 0.917)
gvdx explore --map plans/plan-116.yaml --method rrt --start 28.450000000000003,39.650000000000006,-2.36753222450948 --seed 1117047 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=1029.2102448427538 --max-time 4326.0
# greedy: timeout, coverage 0.904 (bound 0.980)
gvdx explore --map plans/plan-117.yaml --method greedy --start 31.85,11.55,2.8927242313733226 --seed 1118056 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=444.30529077584833 --max-time 1919.2799999999997
# mexplore: stuck, coverage 0.201 (bound 0.980)
gvdx explore --map plans/plan-117.yaml --method mexplore --start 31.85,11.55,2.8927242313733226 --seed 1118056 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=444.30529077584833 --max-time 1919.2799999999997
# rrt: stuck, coverage 0.751 (bound 0.980)
gvdx explore --map plans/plan-117.yaml --method rrt --start 31.85,11.55,2.8927242313733226 --seed 1118056 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=444.30529077584833 --max-time 1919.2799999999997
# greedy: timeout, coverage 0.813 (bound 1.000)
gvdx explore --map plans/plan-118.yaml --method greedy --start 3.75,4.55,0.37141782289116687 --seed 1119065 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=595.0552185631948 --max-time 1071.24
# rrt: timeout, coverage 0.969 (bound 1.000)
gvdx explore --map plans/plan-118.yaml --method rrt --start 3.75,4.55,0.37141782289116687 --seed 1119065 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=595.0552185631948 --max-time 1071.24
# nearest: timeout, coverage 0.737 (bound 1.000)
gvdx explore --map plans/plan-118.yaml --method nearest --start 3.75,4.55,0.37141782289116687 --seed 1119065 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=621.9784027704276 --max-time 1071.24
# greedy: timeout, coverage 0.889 (bound 1.000)
gvdx explore --map plans/plan-118.yaml --method greedy --start 3.75,4.55,0.37141782289116687 --seed 1119065 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=621.9784027704276 --max-time 1071.24
# rrt: finished, coverage 0.465 (bound 1.000)
gvdx explore --map plans/plan-118.yaml --method rrt --start 3.75,4.55,0.37141782289116687 --seed 1119065 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=621.9784027704276 --max-time 1071.24
# greedy: timeout, coverage 0.885 (bound 1.000)
gvdx explore --map plans/plan-119.yaml --method greedy --start 4.3500000000000005,7.3500000000000005,0.6655056706347868 --seed 1120074 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=429.2088501487325 --max-time 1204.7549999999999
# mexplore: stuck, coverage 0.406 (bound 1.000)
gvdx explore --map plans/plan-119.yaml --method mexplore --start 4.3500000000000005,7.3500000000000005,0.6655056706347868 --seed 1120074 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=429.2088501487325 --max-time 1204.7549999999999
# nearest: timeout, coverage 0.910 (bound 1.000)
gvdx explore --map plans/plan-119.yaml --method nearest --start 4.3500000000000005,7.3500000000000005,0.6655056706347868 --seed 1120074 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=584.2937948140444 --max-time 1204.7549999999999
# greedy: timeout, coverage 0.898 (bound 1.000)
gvdx explore --map plans/plan-119.yaml --method greedy --start 4.3500000000000005,7.3500000000000005,0.6655056706347868 --seed 1120074 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=584.2937948140444 --max-time 1204.7549999999999
# rrt: timeout, coverage 0.779 (bound 1.000)
gvdx explore --map plans/plan-119.yaml --method rrt --start 4.3500000000000005,7.3500000000000005,0.6655056706347868 --seed 1120074 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=584.2937948140444 --max-time 1204.7549999999999
# nearest: timeout, coverage 0.989 (bound 0.995)
gvdx explore --map plans/plan-122.yaml --method nearest --start 4.8500000000000005,12.75,1.294706077189117 --seed 1123101 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=517.1810964418345 --max-time 1702.7250000000001
# greedy: timeout, coverage 0.958 (bound 0.995)
gvdx explore --map plans/plan-122.yaml --method greedy --start 4.8500000000000005,12.75,1.294706077189117 --seed 1123101 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=517.1810964418345 --max-time 1702.7250000000001
# mexplore: finished, coverage 0.988 (bound 0.995)
gvdx explore --map plans/plan-122.yaml --method mexplore --start 4.8500000000000005,12.75,1.294706077189117 --seed 1123101 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=517.1810964418345 --max-time 1702.7250000000001
# rrt: timeout, coverage 0.931 (bound 0.995)
gvdx explore --map plans/plan-122.yaml --method rrt --start 4.8500000000000005,12.75,1.294706077189117 --seed 1123101 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=517.1810964418345 --max-time 1702.7250000000001
# nearest: timeout, coverage 0.776 (bound 0.836)
gvdx explore --map plans/plan-122.yaml --method nearest --start 4.8500000000000005,12.75,1.294706077189117 --seed 1123101 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=454.63217878126244 --max-time 1702.7250000000001
# greedy: timeout, coverage 0.769 (bound 0.836)
gvdx explore --map plans/plan-122.yaml --method greedy --start 4.8500000000000005,12.75,1.294706077189117 --seed 1123101 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=454.63217878126244 --max-time 1702.7250000000001
# mexplore: stuck, coverage 0.456 (bound 0.836)
gvdx explore --map plans/plan-122.yaml --method mexplore --start 4.8500000000000005,12.75,1.294706077189117 --seed 1123101 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=454.63217878126244 --max-time 1702.7250000000001
# rrt: timeout, coverage 0.761 (bound 0.836)
gvdx explore --map plans/plan-122.yaml --method rrt --start 4.8500000000000005,12.75,1.294706077189117 --seed 1123101 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=454.63217878126244 --max-time 1702.7250000000001
# greedy: timeout, coverage 0.978 (bound 1.000)
gvdx explore --map plans/plan-124.yaml --method greedy --start 5.45,38.95,2.0464544217394733 --seed 1125119 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=678.6666666666666 --max-time 4362.0
# greedy: timeout, coverage 0.924 (bound 1.000)
gvdx explore --map plans/plan-124.yaml --method greedy --start 5.45,38.95,2.0464544217394733 --seed 1125119 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=678.6666666666666 --max-time 4362.0
# mexplore: stuck, coverage 0.564 (bound 1.000)
gvdx explore --map plans/plan-124.yaml --method mexplore --start 5.45,38.95,2.0464544217394733 --seed 1125119 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=678.6666666666666 --max-time 4362.0
# greedy: timeout, coverage 0.983 (bound 1.000)
gvdx explore --map plans/plan-127.yaml --method greedy --start 10.15,0.9500000000000001,-1.5209132151420635 --seed 1128146 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=410.486676068276 --max-time 1067.6100000000001
# mexplore: stuck, coverage 0.858 (bound 1.000)
gvdx explore --map plans/plan-127.yaml --method mexplore --start 10.15,0.9500000000000001,-1.5209132151420635 --seed 1128146 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=410.486676068276 --max-time 1067.6100000000001
# nearest: timeout, coverage 0.591 (bound 0.649)
gvdx explore --map plans/plan-127.yaml --method nearest --start 10.15,0.9500000000000001,-1.5209132151420635 --seed 1128146 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=337.3184702822777 --max-time 1067.6100000000001
# greedy: timeout, coverage 0.555 (bound 0.649)
gvdx explore --map plans/plan-127.yaml --method greedy --start 10.15,0.9500000000000001,-1.5209132151420635 --seed 1128146 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=337.3184702822777 --max-time 1067.6100000000001
# greedy: timeout, coverage 0.886 (bound 0.913)
gvdx explore --map plans/plan-128.yaml --method greedy --start 7.8500000000000005,5.550000000000001,0.3342066255171847 --seed 1129155 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=525.0518514739446 --max-time 2114.7
# rrt: timeout, coverage 0.789 (bound 0.913)
gvdx explore --map plans/plan-128.yaml --method rrt --start 7.8500000000000005,5.550000000000001,0.3342066255171847 --seed 1129155 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=525.0518514739446 --max-time 2114.7
# greedy: timeout, coverage 0.835 (bound 0.901)
gvdx explore --map plans/plan-128.yaml --method greedy --start 7.8500000000000005,5.550000000000001,0.3342066255171847 --seed 1129155 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=493.3868683519045 --max-time 2114.7
# rrt: timeout, coverage 0.755 (bound 0.901)
gvdx explore --map plans/plan-128.yaml --method rrt --start 7.8500000000000005,5.550000000000001,0.3342066255171847 --seed 1129155 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=493.3868683519045 --max-time 2114.7
# nearest: stuck, coverage 0.975 (bound 1.000)
gvdx explore --map plans/plan-130.yaml --method nearest --start 2.75,10.15,0.46266926967328015 --seed 1131173 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1069.8600000000001
# greedy: stuck, coverage 0.977 (bound 1.000)
gvdx explore --map plans/plan-130.yaml --method greedy --start 2.75,10.15,0.46266926967328015 --seed 1131173 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1069.8600000000001
# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-131.yaml --method nearest --start 34.75,6.45,2.7801647115046384 --seed 1132182 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=528.6666666666666 --max-time 2932.35
# greedy: timeout, coverage 0.982 (bound 1.000)
gvdx explore --map plans/plan-131.yaml --method greedy --start 34.75,6.45,2.7801647115046384 --seed 1132182 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=528.6666666666666 --max-time 2932.35
# rrt: timeout, coverage 0.974 (bound 1.000)
gvdx explore --map plans/plan-131.yaml --method rrt --start 34.75,6.45,2.7801647115046384 --seed 1132182 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=528.6666666666666 --max-time 2932.35
# nearest: timeout, coverage 0.942 (bound 1.000)
gvdx explore --map plans/plan-131.yaml --method nearest --start 34.75,6.45,2.7801647115046384 --seed 1132182 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=532.9245789012724 --max-time 2932.35
# greedy: timeout, coverage 0.828 (bound 1.000)
gvdx explore --map plans/plan-131.yaml --method greedy --start 34.75,6.45,2.7801647115046384 --seed 1132182 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=532.9245789012724 --max-time 2932.35
# mexplore: stuck, coverage 0.676 (bound 1.000)
gvdx explore --map plans/plan-131.yaml --method mexplore --start 34.75,6.45,2.7801647115046384 --seed 1132182 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=532.9245789012724 --max-time 2932.35
# rrt: timeout, coverage 0.938 (bound 1.000)
gvdx explore --map plans/plan-131.yaml --method rrt --start 34.75,6.45,2.7801647115046384 --seed 1132182 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=532.9245789012724 --max-time 2932.35
# mexplore: finished, coverage 0.773 (bound 1.000)
gvdx explore --map plans/plan-132.yaml --method mexplore --start 1.35,8.15,-2.27293825147972 --seed 1133191 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 816.84
# nearest: timeout, coverage 0.918 (bound 1.000)
gvdx explore --map plans/plan-133.yaml --method nearest --start 17.45,12.65,-0.6445627647264422 --seed 1134200 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=758.826454729517 --max-time 1522.5
# greedy: timeout, coverage 0.998 (bound 1.000)
gvdx explore --map plans/plan-133.yaml --method greedy --start 17.45,12.65,-0.6445627647264422 --seed 1134200 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=758.826454729517 --max-time 1522.5
# rrt: timeout, coverage 0.676 (bound 1.000)
gvdx explore --map plans/plan-133.yaml --method rrt --start 17.45,12.65,-0.6445627647264422 --seed 1134200 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=758.826454729517 --max-time 1522.5
# greedy: stuck, coverage 0.906 (bound 0.976)
gvdx explore --map plans/plan-134.yaml --method greedy --start 7.45,2.15,0.44202819933053483 --seed 1135209 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 927.6
# greedy: timeout, coverage 0.672 (bound 0.704)
gvdx explore --map plans/plan-136.yaml --method greedy --start 14.25,17.45,0.09826693300933975 --seed 1137227 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=715.4931213961958 --max-time 3858.0
# mexplore: stuck, coverage 0.690 (bound 0.704)
gvdx explore --map plans/plan-136.yaml --method mexplore --start 14.25,17.45,0.09826693300933975 --seed 1137227 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=715.4931213961958 --max-time 3858.0
# rrt: timeout, coverage 0.694 (bound 0.704)
gvdx explore --map plans/plan-136.yaml --method rrt --start 14.25,17.45,0.09826693300933975 --seed 1137227 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=715.4931213961958 --max-time 3858.0
# nearest: stuck, coverage 0.323 (bound 0.701)
gvdx explore --map plans/plan-136.yaml --method nearest --start 14.25,17.45,0.09826693300933975 --seed 1137227 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=962.3459351385638 --max-time 3858.0
# greedy: timeout, coverage 0.558 (bound 0.701)
gvdx explore --map plans/plan-136.yaml --method greedy --start 14.25,17.45,0.09826693300933975 --seed 1137227 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=962.3459351385638 --max-time 3858.0
# mexplore: timeout, coverage 0.630 (bound 0.701)
gvdx explore --map plans/plan-136.yaml --method mexplore --start 14.25,17.45,0.09826693300933975 --seed 1137227 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=962.3459351385638 --max-time 3858.0
# rrt: stuck, coverage 0.446 (bound 0.701)
gvdx explore --map plans/plan-136.yaml --method rrt --start 14.25,17.45,0.09826693300933975 --seed 1137227 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=962.3459351385638 --max-time 3858.0
# greedy: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-138.yaml --method greedy --start 20.35,12.15,2.5640112734691503 --seed 1139245 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=316.336411571998 --max-time 1211.01
# greedy: timeout, coverage 0.935 (bound 1.000)
gvdx explore --map plans/plan-138.yaml --method greedy --start 20.35,12.15,2.5640112734691503 --seed 1139245 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=318.7269358637493 --max-time 1211.01
# nearest: timeout, coverage 0.903 (bound 1.000)
gvdx explore --map plans/plan-140.yaml --method nearest --start 15.950000000000001,3.25,0.4996676243859661 --seed 1141263 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=496.0616638911179 --max-time 2478.66
# greedy: timeout, coverage 0.940 (bound 1.000)
gvdx explore --map plans/plan-140.yaml --method greedy --start 15.950000000000001,3.25,0.4996676243859661 --seed 1141263 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=496.0616638911179 --max-time 2478.66
# nearest: timeout, coverage 0.594 (bound 0.654)
gvdx explore --map plans/plan-140.yaml --method nearest --start 15.950000000000001,3.25,0.4996676243859661 --seed 1141263 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=483.33333333333337 --max-time 2478.66
# greedy: timeout, coverage 0.580 (bound 0.654)
gvdx explore --map plans/plan-140.yaml --method greedy --start 15.950000000000001,3.25,0.4996676243859661 --seed 1141263 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=483.33333333333337 --max-time 2478.66
# mexplore: timeout, coverage 0.604 (bound 0.654)
gvdx explore --map plans/plan-140.yaml --method mexplore --start 15.950000000000001,3.25,0.4996676243859661 --seed 1141263 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=483.33333333333337 --max-time 2478.66
# mexplore: stuck, coverage 0.452 (bound 1.000)
gvdx explore --map plans/plan-141.yaml --method mexplore --start 4.45,1.9500000000000002,2.145311079344565 --seed 1142272 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=312.6666666666667 --max-time 1403.7599999999998
# mexplore: stuck, coverage 0.427 (bound 1.000)
gvdx explore --map plans/plan-141.yaml --method mexplore --start 4.45,1.9500000000000002,2.145311079344565 --seed 1142272 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=312.6666666666667 --max-time 1403.7599999999998
# nearest: timeout, coverage 0.989 (bound 1.000)
gvdx explore --map plans/plan-142.yaml --method nearest --start 58.150000000000006,1.1500000000000001,-2.3205110534265883 --seed 1143281 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=708.6666666666666 --max-time 4767.0
# greedy: timeout, coverage 0.985 (bound 1.000)
gvdx explore --map plans/plan-142.yaml --method greedy --start 58.150000000000006,1.1500000000000001,-2.3205110534265883 --seed 1143281 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=708.6666666666666 --max-time 4767.0
# mexplore: stuck, coverage 0.684 (bound 1.000)
gvdx explore --map plans/plan-142.yaml --method mexplore --start 58.150000000000006,1.1500000000000001,-2.3205110534265883 --seed 1143281 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=708.6666666666666 --max-time 4767.0
# rrt: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-142.yaml --method rrt --start 58.150000000000006,1.1500000000000001,-2.3205110534265883 --seed 1143281 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=708.6666666666666 --max-time 4767.0
# nearest: timeout, coverage 0.947 (bound 1.000)
gvdx explore --map plans/plan-142.yaml --method nearest --start 58.150000000000006,1.1500000000000001,-2.3205110534265883 --seed 1143281 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=708.6666666666666 --max-time 4767.0
# greedy: timeout, coverage 0.879 (bound 1.000)
gvdx explore --map plans/plan-142.yaml --method greedy --start 58.150000000000006,1.1500000000000001,-2.3205110534265883 --seed 1143281 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=708.6666666666666 --max-time 4767.0
# mexplore: stuck, coverage 0.068 (bound 1.000)
gvdx explore --map plans/plan-142.yaml --method mexplore --start 58.150000000000006,1.1500000000000001,-2.3205110534265883 --seed 1143281 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=708.6666666666666 --max-time 4767.0
# rrt: timeout, coverage 0.945 (bound 1.000)
gvdx explore --map plans/plan-142.yaml --method rrt --start 58.150000000000006,1.1500000000000001,-2.3205110534265883 --seed 1143281 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=708.6666666666666 --max-time 4767.0
# greedy: timeout, coverage 0.821 (bound 0.842)
gvdx explore --map plans/plan-143.yaml --method greedy --start 8.950000000000001,19.75,1.1757391482997575 --seed 1144290 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=588.5861949340517 --max-time 2175.6
# rrt: timeout, coverage 0.826 (bound 0.842)
gvdx explore --map plans/plan-143.yaml --method rrt --start 8.950000000000001,19.75,1.1757391482997575 --seed 1144290 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=588.5861949340517 --max-time 2175.6
# greedy: timeout, coverage 0.776 (bound 0.842)
gvdx explore --map plans/plan-143.yaml --method greedy --start 8.950000000000001,19.75,1.1757391482997575 --seed 1144290 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=597.043722601395 --max-time 2175.6
# greedy: timeout, coverage 0.996 (bound 1.000)
gvdx explore --map plans/plan-147.yaml --method greedy --start 30.950000000000003,42.050000000000004,1.3358383082482463 --seed 1148326 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=621.3333333333333 --max-time 3611.58
# greedy: timeout, coverage 0.945 (bound 1.000)
gvdx explore --map plans/plan-147.yaml --method greedy --start 30.950000000000003,42.050000000000004,1.3358383082482463 --seed 1148326 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=621.3333333333333 --max-time 3611.58
# greedy: timeout, coverage 0.993 (bound 1.000)
gvdx explore --map plans/plan-148.yaml --method greedy --start 12.05,7.550000000000001,-2.3143652495565528 --seed 1149335 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=800.543578176096 --max-time 3316.8
# rrt: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-148.yaml --method rrt --start 12.05,7.550000000000001,-2.3143652495565528 --seed 1149335 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=800.543578176096 --max-time 3316.8
# greedy: timeout, coverage 0.944 (bound 1.000)
gvdx explore --map plans/plan-148.yaml --method greedy --start 12.05,7.550000000000001,-2.3143652495565528 --seed 1149335 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=810.657960092932 --max-time 3316.8
# rrt: timeout, coverage 0.872 (bound 1.000)
gvdx explore --map plans/plan-148.yaml --method rrt --start 12.05,7.550000000000001,-2.3143652495565528 --seed 1149335 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=810.657960092932 --max-time 3316.8
# greedy: stuck, coverage 0.895 (bound 0.976)
gvdx explore --map plans/plan-149.yaml --method greedy --start 14.75,2.75,-0.8859617446624153 --seed 1150344 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=344.6666666666667 --max-time 1567.05
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-150.yaml --method greedy --start 10.15,38.550000000000004,-1.6581501843938093 --seed 1151353 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=439.33333333333337 --max-time 2105.7
# nearest: timeout, coverage 0.996 (bound 0.998)
gvdx explore --map plans/plan-152.yaml --method nearest --start 4.15,27.950000000000003,-1.7424375721874779 --seed 1153371 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=783.2935059634575 --max-time 3336.525
# greedy: timeout, coverage 0.984 (bound 0.998)
gvdx explore --map plans/plan-152.yaml --method greedy --start 4.15,27.950000000000003,-1.7424375721874779 --seed 1153371 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=783.2935059634575 --max-time 3336.525
# rrt: timeout, coverage 0.982 (bound 0.998)
gvdx explore --map plans/plan-152.yaml --method rrt --start 4.15,27.950000000000003,-1.7424375721874779 --seed 1153371 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=783.2935059634575 --max-time 3336.525
# greedy: timeout, coverage 0.929 (bound 0.997)
gvdx explore --map plans/plan-152.yaml --method greedy --start 4.15,27.950000000000003,-1.7424375721874779 --seed 1153371 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=796.9896098816453 --max-time 3336.525
# mexplore: finished, coverage 0.932 (bound 0.997)
gvdx explore --map plans/plan-152.yaml --method mexplore --start 4.15,27.950000000000003,-1.7424375721874779 --seed 1153371 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=796.9896098816453 --max-time 3336.525
# rrt: timeout, coverage 0.930 (bound 0.997)
gvdx explore --map plans/plan-152.yaml --method rrt --start 4.15,27.950000000000003,-1.7424375721874779 --seed 1153371 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=796.9896098816453 --max-time 3336.525
# greedy: timeout, coverage 0.971 (bound 1.000)
gvdx explore --map plans/plan-157.yaml --method greedy --start 3.45,27.05,2.3717758467826977 --seed 1158416 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=480.0 --max-time 2543.46
# greedy: timeout, coverage 0.894 (bound 0.999)
gvdx explore --map plans/plan-157.yaml --method greedy --start 3.45,27.05,2.3717758467826977 --seed 1158416 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=480.0 --max-time 2543.46
# rrt: timeout, coverage 0.872 (bound 1.000)
gvdx explore --map plans/plan-158.yaml --method rrt --start 3.75,0.65,2.934696836945921 --seed 1159425 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 779.82
# greedy: timeout, coverage 0.996 (bound 1.000)
gvdx explore --map plans/plan-159.yaml --method greedy --start 14.950000000000001,4.05,0.9362970423148527 --seed 1160434 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=429.33333333333337 --max-time 2005.26
# greedy: timeout, coverage 0.940 (bound 1.000)
gvdx explore --map plans/plan-159.yaml --method greedy --start 14.950000000000001,4.05,0.9362970423148527 --seed 1160434 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=429.33333333333337 --max-time 2005.26
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-160.yaml --method greedy --start 1.05,5.3500000000000005,-3.132215918225806 --seed 1161443 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=422.6450694370992 --max-time 1375.71
# rrt: finished, coverage 0.988 (bound 1.000)
gvdx explore --map plans/plan-161.yaml --method rrt --start 33.25,29.75,-3.039250902756034 --seed 1162452 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=471.22510789382585 --max-time 2304.7799999999997
# greedy: timeout, coverage 0.899 (bound 0.956)
gvdx explore --map plans/plan-161.yaml --method greedy --start 33.25,29.75,-3.039250902756034 --seed 1162452 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=451.33333333333337 --max-time 2304.7799999999997
# greedy: timeout, coverage 0.998 (bound 1.000)
gvdx explore --map plans/plan-164.yaml --method greedy --start 20.35,20.35,1.1043438224206534 --seed 1165479 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=382.6666666666667 --max-time 1748.895
# greedy: timeout, coverage 0.925 (bound 1.000)
gvdx explore --map plans/plan-164.yaml --method greedy --start 20.35,20.35,1.1043438224206534 --seed 1165479 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=382.6666666666667 --max-time 1748.895
# greedy: timeout, coverage 0.831 (bound 1.000)
gvdx explore --map plans/plan-166.yaml --method greedy --start 11.05,14.15,-1.5289527497200646 --seed 1167497 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=564.8934581051188 --max-time 1057.5
# rrt: timeout, coverage 0.840 (bound 1.000)
gvdx explore --map plans/plan-166.yaml --method rrt --start 11.05,14.15,-1.5289527497200646 --seed 1167497 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=564.8934581051188 --max-time 1057.5
# nearest: timeout, coverage 0.793 (bound 0.921)
gvdx explore --map plans/plan-166.yaml --method nearest --start 11.05,14.15,-1.5289527497200646 --seed 1167497 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=589.1222219387894 --max-time 1057.5
# greedy: timeout, coverage 0.621 (bound 0.921)
gvdx explore --map plans/plan-166.yaml --method greedy --start 11.05,14.15,-1.5289527497200646 --seed 1167497 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=589.1222219387894 --max-time 1057.5
# rrt: timeout, coverage 0.678 (bound 0.921)
gvdx explore --map plans/plan-166.yaml --method rrt --start 11.05,14.15,-1.5289527497200646 --seed 1167497 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=589.1222219387894 --max-time 1057.5
# greedy: timeout, coverage 0.996 (bound 1.000)
gvdx explore --map plans/plan-168.yaml --method greedy --start 7.75,26.85,0.04224098448310576 --seed 1169515 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=494.0 --max-time 2658.6000000000004
# nearest: timeout, coverage 0.936 (bound 0.998)
gvdx explore --map plans/plan-168.yaml --method nearest --start 7.75,26.85,0.04224098448310576 --seed 1169515 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=494.0 --max-time 2658.6000000000004
# greedy: timeout, coverage 0.934 (bound 0.998)
gvdx explore --map plans/plan-168.yaml --method greedy --start 7.75,26.85,0.04224098448310576 --seed 1169515 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=494.0 --max-time 2658.6000000000004
# greedy: timeout, coverage 0.993 (bound 1.000)
gvdx explore --map plans/plan-169.yaml --method greedy --start 2.45,1.4500000000000002,1.506373685792946 --seed 1170524 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=320.47041832318246 --max-time 908.46
