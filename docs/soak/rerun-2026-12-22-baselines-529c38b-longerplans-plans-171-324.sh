# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-4.yaml --method nearest --start 15.950000000000001,20.650000000000002,-0.22241751497065865 --seed 172004552 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=508.9130829394685 --max-time 1783.1999999999998
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-4.yaml --method greedy --start 15.950000000000001,20.650000000000002,-0.22241751497065865 --seed 172004552 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=508.9130829394685 --max-time 1783.1999999999998
# mexplore: finished, coverage 0.917 (bound 0.999)
gvdx explore --map plans/plan-6.yaml --method mexplore --start 19.05,3.6500000000000004,1.6859221682798413 --seed 172006570 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1198.41
# mexplore: finished, coverage 0.786 (bound 0.999)
gvdx explore --map plans/plan-6.yaml --method mexplore --start 19.05,3.6500000000000004,1.6859221682798413 --seed 172006570 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1198.41
# rrt: finished, coverage 0.781 (bound 0.999)
gvdx explore --map plans/plan-6.yaml --method rrt --start 19.05,3.6500000000000004,1.6859221682798413 --seed 172006570 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1198.41
# greedy: timeout, coverage 0.996 (bound 1.000)
gvdx explore --map plans/plan-7.yaml --method greedy --start 17.650000000000002,10.55,-0.7214599806822255 --seed 172007579 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=383.9540161527936 --max-time 1758.8400000000001
# rrt: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-7.yaml --method rrt --start 17.650000000000002,10.55,-0.7214599806822255 --seed 172007579 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=383.9540161527936 --max-time 1758.8400000000001
# greedy: timeout, coverage 0.935 (bound 1.000)
gvdx explore --map plans/plan-7.yaml --method greedy --start 17.650000000000002,10.55,-0.7214599806822255 --seed 172007579 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=389.6778737778783 --max-time 1758.8400000000001
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-8.yaml --method greedy --start 13.350000000000001,1.25,0.8164698935209365 --seed 172008588 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=728.0 --max-time 5038.605
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-10.yaml --method greedy --start 23.25,1.05,0.4491392346937104 --seed 172010606 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=338.00000000000006 --max-time 1521.0
# greedy: timeout, coverage 0.936 (bound 0.995)
gvdx explore --map plans/plan-10.yaml --method greedy --start 23.25,1.05,0.4491392346937104 --seed 172010606 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=338.00000000000006 --max-time 1521.0
# mexplore: finished, coverage 0.937 (bound 0.995)
gvdx explore --map plans/plan-10.yaml --method mexplore --start 23.25,1.05,0.4491392346937104 --seed 172010606 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=338.00000000000006 --max-time 1521.0
# rrt: finished, coverage 0.932 (bound 0.995)
gvdx explore --map plans/plan-10.yaml --method rrt --start 23.25,1.05,0.4491392346937104 --seed 172010606 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=338.00000000000006 --max-time 1521.0
# nearest: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-12.yaml --method nearest --start 31.05,3.5500000000000003,1.5067616114746336 --seed 172012624 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=1193.3652711223276 --max-time 3714.0
# greedy: timeout, coverage 0.923 (bound 1.000)
gvdx explore --map plans/plan-12.yaml --method greedy --start 31.05,3.5500000000000003,1.5067616114746336 --seed 172012624 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=1193.3652711223276 --max-time 3714.0
# rrt: timeout, coverage 0.887 (bound 1.000)
gvdx explore --map plans/plan-12.yaml --method rrt --start 31.05,3.5500000000000003,1.5067616114746336 --seed 172012624 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=1193.3652711223276 --max-time 3714.0
# nearest: timeout, coverage 0.840 (bound 0.893)
gvdx explore --map plans/plan-12.yaml --method nearest --start 31.05,3.5500000000000003,1.5067616114746336 --seed 172012624 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=974.4258291700021 --max-time 3714.0
# greedy: timeout, coverage 0.822 (bound 0.893)
gvdx explore --map plans/plan-12.yaml --method greedy --start 31.05,3.5500000000000003,1.5067616114746336 --seed 172012624 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=974.4258291700021 --max-time 3714.0
# mexplore: timeout, coverage 0.841 (bound 0.893)
gvdx explore --map plans/plan-12.yaml --method mexplore --start 31.05,3.5500000000000003,1.5067616114746336 --seed 172012624 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=974.4258291700021 --max-time 3714.0
# rrt: timeout, coverage 0.795 (bound 0.893)
gvdx explore --map plans/plan-12.yaml --method rrt --start 31.05,3.5500000000000003,1.5067616114746336 --seed 172012624 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=974.4258291700021 --max-time 3714.0
# greedy: timeout, coverage 0.575 (bound 1.000)
gvdx explore --map plans/plan-13.yaml --method greedy --start 19.25,4.95,-2.5489921009582788 --seed 172013633 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=862.0501679293073 --max-time 1215.42
# mexplore: timeout, coverage 0.987 (bound 1.000)
gvdx explore --map plans/plan-13.yaml --method mexplore --start 19.25,4.95,-2.5489921009582788 --seed 172013633 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=862.0501679293073 --max-time 1215.42
# rrt: timeout, coverage 0.434 (bound 1.000)
gvdx explore --map plans/plan-13.yaml --method rrt --start 19.25,4.95,-2.5489921009582788 --seed 172013633 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=862.0501679293073 --max-time 1215.42
# greedy: timeout, coverage 0.484 (bound 1.000)
gvdx explore --map plans/plan-13.yaml --method greedy --start 19.25,4.95,-2.5489921009582788 --seed 172013633 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=919.4782583451267 --max-time 1215.42
# rrt: timeout, coverage 0.465 (bound 1.000)
gvdx explore --map plans/plan-13.yaml --method rrt --start 19.25,4.95,-2.5489921009582788 --seed 172013633 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=919.4782583451267 --max-time 1215.42
# greedy: stuck, coverage 0.736 (bound 0.966)
gvdx explore --map plans/plan-14.yaml --method greedy --start 4.65,12.950000000000001,3.07020454467089 --seed 172014642 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=328.84131778058526 --max-time 1068.1200000000001
# greedy: timeout, coverage 0.967 (bound 1.000)
gvdx explore --map plans/plan-20.yaml --method greedy --start 21.85,22.35,1.529618443880036 --seed 172020696 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=437.5046173579957 --max-time 2038.5
# greedy: timeout, coverage 0.912 (bound 0.986)
gvdx explore --map plans/plan-20.yaml --method greedy --start 21.85,22.35,1.529618443880036 --seed 172020696 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=444.79057215008504 --max-time 2038.5
# nearest: timeout, coverage 0.869 (bound 1.000)
gvdx explore --map plans/plan-21.yaml --method nearest --start 10.15,20.25,-1.916548215980675 --seed 172021705 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=1212.9388642511299 --max-time 1637.8799999999999
# greedy: timeout, coverage 0.611 (bound 1.000)
gvdx explore --map plans/plan-21.yaml --method greedy --start 10.15,20.25,-1.916548215980675 --seed 172021705 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=1212.9388642511299 --max-time 1637.8799999999999
# mexplore: timeout, coverage 0.463 (bound 1.000)
gvdx explore --map plans/plan-21.yaml --method mexplore --start 10.15,20.25,-1.916548215980675 --seed 172021705 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=1212.9388642511299 --max-time 1637.8799999999999
# rrt: timeout, coverage 0.648 (bound 1.000)
gvdx explore --map plans/plan-21.yaml --method rrt --start 10.15,20.25,-1.916548215980675 --seed 172021705 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=1212.9388642511299 --max-time 1637.8799999999999
# nearest: timeout, coverage 0.722 (bound 1.000)
gvdx explore --map plans/plan-21.yaml --method nearest --start 10.15,20.25,-1.916548215980675 --seed 172021705 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=1264.6823467105603 --max-time 1637.8799999999999
# greedy: timeout, coverage 0.515 (bound 1.000)
gvdx explore --map plans/plan-21.yaml --method greedy --start 10.15,20.25,-1.916548215980675 --seed 172021705 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=1264.6823467105603 --max-time 1637.8799999999999
# mexplore: finished, coverage 0.555 (bound 1.000)
gvdx explore --map plans/plan-21.yaml --method mexplore --start 10.15,20.25,-1.916548215980675 --seed 172021705 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=1264.6823467105603 --max-time 1637.8799999999999
# rrt: timeout, coverage 0.508 (bound 1.000)
gvdx explore --map plans/plan-21.yaml --method rrt --start 10.15,20.25,-1.916548215980675 --seed 172021705 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=1264.6823467105603 --max-time 1637.8799999999999
# rrt: finished, coverage 0.765 (bound 1.000)
gvdx explore --map plans/plan-24.yaml --method rrt --start 0.75,19.450000000000003,1.1088859808808884 --seed 172024732 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=330.0 --max-time 1505.79
# greedy: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-28.yaml --method greedy --start 18.650000000000002,16.35,-0.30731940671777913 --seed 172028768 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1255.1999999999998
# greedy: stuck, coverage 0.928 (bound 0.999)
gvdx explore --map plans/plan-28.yaml --method greedy --start 18.650000000000002,16.35,-0.30731940671777913 --seed 172028768 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=301.9181335733514 --max-time 1255.1999999999998
# greedy: timeout, coverage 0.877 (bound 0.976)
gvdx explore --map plans/plan-31.yaml --method greedy --start 2.6500000000000004,0.65,-1.952293441759166 --seed 172031795 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=354.419672692683 --max-time 1007.16
# rrt: timeout, coverage 0.861 (bound 0.976)
gvdx explore --map plans/plan-31.yaml --method rrt --start 2.6500000000000004,0.65,-1.952293441759166 --seed 172031795 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=354.419672692683 --max-time 1007.16
# greedy: timeout, coverage 0.771 (bound 0.974)
gvdx explore --map plans/plan-31.yaml --method greedy --start 2.6500000000000004,0.65,-1.952293441759166 --seed 172031795 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=370.09615177652415 --max-time 1007.16
# rrt: timeout, coverage 0.862 (bound 0.974)
gvdx explore --map plans/plan-31.yaml --method rrt --start 2.6500000000000004,0.65,-1.952293441759166 --seed 172031795 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=370.09615177652415 --max-time 1007.16
# greedy: timeout, coverage 0.993 (bound 1.000)
gvdx explore --map plans/plan-35.yaml --method greedy --start 31.05,19.75,-1.3332281750990425 --seed 172035831 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=698.8982198884127 --max-time 3849.0
# mexplore: stuck, coverage 0.860 (bound 1.000)
gvdx explore --map plans/plan-35.yaml --method mexplore --start 31.05,19.75,-1.3332281750990425 --seed 172035831 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=698.8982198884127 --max-time 3849.0
# rrt: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-35.yaml --method rrt --start 31.05,19.75,-1.3332281750990425 --seed 172035831 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=698.8982198884127 --max-time 3849.0
# nearest: timeout, coverage 0.892 (bound 1.000)
gvdx explore --map plans/plan-35.yaml --method nearest --start 31.05,19.75,-1.3332281750990425 --seed 172035831 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=903.7347758856938 --max-time 3849.0
# greedy: timeout, coverage 0.952 (bound 1.000)
gvdx explore --map plans/plan-35.yaml --method greedy --start 31.05,19.75,-1.3332281750990425 --seed 172035831 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=903.7347758856938 --max-time 3849.0
# mexplore: timeout, coverage 0.816 (bound 1.000)
gvdx explore --map plans/plan-35.yaml --method mexplore --start 31.05,19.75,-1.3332281750990425 --seed 172035831 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=903.7347758856938 --max-time 3849.0
# rrt: timeout, coverage 0.936 (bound 1.000)
gvdx explore --map plans/plan-35.yaml --method rrt --start 31.05,19.75,-1.3332281750990425 --seed 172035831 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=903.7347758856938 --max-time 3849.0
# greedy: timeout, coverage 0.980 (bound 1.000)
gvdx explore --map plans/plan-38.yaml --method greedy --start 35.25,0.9500000000000001,2.3931738961479594 --seed 172038858 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=506.3689270621856 --max-time 2286.96
# mexplore: stuck, coverage 0.956 (bound 1.000)
gvdx explore --map plans/plan-38.yaml --method mexplore --start 35.25,0.9500000000000001,2.3931738961479594 --seed 172038858 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=506.3689270621856 --max-time 2286.96
# greedy: timeout, coverage 0.926 (bound 1.000)
gvdx explore --map plans/plan-38.yaml --method greedy --start 35.25,0.9500000000000001,2.3931738961479594 --seed 172038858 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=515.8362671467034 --max-time 2286.96
# rrt: timeout, coverage 0.919 (bound 1.000)
gvdx explore --map plans/plan-38.yaml --method rrt --start 35.25,0.9500000000000001,2.3931738961479594 --seed 172038858 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=515.8362671467034 --max-time 2286.96
# nearest: timeout, coverage 0.924 (bound 0.983)
gvdx explore --map plans/plan-40.yaml --method nearest --start 33.550000000000004,27.05,-2.2816794744256423 --seed 172040876 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=1631.974457979983 --max-time 4830.0
# greedy: timeout, coverage 0.816 (bound 0.983)
gvdx explore --map plans/plan-40.yaml --method greedy --start 33.550000000000004,27.05,-2.2816794744256423 --seed 172040876 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=1631.974457979983 --max-time 4830.0
# mexplore: stuck, coverage 0.443 (bound 0.983)
gvdx explore --map plans/plan-40.yaml --method mexplore --start 33.550000000000004,27.05,-2.2816794744256423 --seed 172040876 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=1631.974457979983 --max-time 4830.0
# rrt: timeout, coverage 0.625 (bound 0.983)
gvdx explore --map plans/plan-40.yaml --method rrt --start 33.550000000000004,27.05,-2.2816794744256423 --seed 172040876 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=1631.974457979983 --max-time 4830.0
# greedy: timeout, coverage 0.696 (bound 0.743)
gvdx explore --map plans/plan-41.yaml --method greedy --start 25.650000000000002,14.950000000000001,0.05519046491237711 --seed 172041885 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=606.0420390567699 --max-time 2082.5699999999997
# rrt: timeout, coverage 0.697 (bound 0.743)
gvdx explore --map plans/plan-41.yaml --method rrt --start 25.650000000000002,14.950000000000001,0.05519046491237711 --seed 172041885 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=606.0420390567699 --max-time 2082.5699999999997
# nearest: timeout, coverage 0.800 (bound 0.800)
gvdx explore --map plans/plan-42.yaml --method nearest --start 54.95,27.05,-2.8324153870653337 --seed 172042894 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=812.58282784479 --max-time 3732.81
# greedy: timeout, coverage 0.714 (bound 0.800)
gvdx explore --map plans/plan-42.yaml --method greedy --start 54.95,27.05,-2.8324153870653337 --seed 172042894 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=812.58282784479 --max-time 3732.81
# rrt: timeout, coverage 0.705 (bound 0.800)
gvdx explore --map plans/plan-42.yaml --method rrt --start 54.95,27.05,-2.8324153870653337 --seed 172042894 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=812.58282784479 --max-time 3732.81
# greedy: timeout, coverage 0.748 (bound 0.751)
gvdx explore --map plans/plan-44.yaml --method greedy --start 10.65,9.35,-1.6802761207125265 --seed 172044912 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=731.1906200084154 --max-time 3116.64
# greedy: timeout, coverage 0.559 (bound 0.592)
gvdx explore --map plans/plan-44.yaml --method greedy --start 10.65,9.35,-1.6802761207125265 --seed 172044912 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=752.8474742579094 --max-time 3116.64
# mexplore: stuck, coverage 0.323 (bound 0.592)
gvdx explore --map plans/plan-44.yaml --method mexplore --start 10.65,9.35,-1.6802761207125265 --seed 172044912 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=752.8474742579094 --max-time 3116.64
# greedy: timeout, coverage 0.907 (bound 0.992)
gvdx explore --map plans/plan-49.yaml --method greedy --start 19.35,17.650000000000002,-2.1092608191828934 --seed 172049957 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=542.6254446027511 --max-time 2932.53
# rrt: timeout, coverage 0.986 (bound 0.992)
gvdx explore --map plans/plan-49.yaml --method rrt --start 19.35,17.650000000000002,-2.1092608191828934 --seed 172049957 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=542.6254446027511 --max-time 2932.53
# greedy: timeout, coverage 0.926 (bound 0.992)
gvdx explore --map plans/plan-49.yaml --method greedy --start 19.35,17.650000000000002,-2.1092608191828934 --seed 172049957 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=549.9587779360847 --max-time 2932.53
# rrt: timeout, coverage 0.923 (bound 0.992)
gvdx explore --map plans/plan-49.yaml --method rrt --start 19.35,17.650000000000002,-2.1092608191828934 --seed 172049957 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=549.9587779360847 --max-time 2932.53
# nearest: timeout, coverage 0.832 (bound 0.839)
gvdx explore --map plans/plan-51.yaml --method nearest --start 34.45,15.350000000000001,2.291109679264655 --seed 172051975 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=788.4928325455983 --max-time 4776.0
# greedy: timeout, coverage 0.804 (bound 0.839)
gvdx explore --map plans/plan-51.yaml --method greedy --start 34.45,15.350000000000001,2.291109679264655 --seed 172051975 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=788.4928325455983 --max-time 4776.0
# rrt: timeout, coverage 0.780 (bound 0.839)
gvdx explore --map plans/plan-51.yaml --method rrt --start 34.45,15.350000000000001,2.291109679264655 --seed 172051975 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=788.4928325455983 --max-time 4776.0
# nearest: timeout, coverage 0.735 (bound 0.788)
gvdx explore --map plans/plan-51.yaml --method nearest --start 34.45,15.350000000000001,2.291109679264655 --seed 172051975 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=815.5777772109118 --max-time 4776.0
# greedy: timeout, coverage 0.727 (bound 0.788)
gvdx explore --map plans/plan-51.yaml --method greedy --start 34.45,15.350000000000001,2.291109679264655 --seed 172051975 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=815.5777772109118 --max-time 4776.0
# mexplore: stuck, coverage 0.510 (bound 0.788)
gvdx explore --map plans/plan-51.yaml --method mexplore --start 34.45,15.350000000000001,2.291109679264655 --seed 172051975 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=815.5777772109118 --max-time 4776.0
# rrt: timeout, coverage 0.640 (bound 0.788)
gvdx explore --map plans/plan-51.yaml --method rrt --start 34.45,15.350000000000001,2.291109679264655 --seed 172051975 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=815.5777772109118 --max-time 4776.0
# greedy: timeout, coverage 0.953 (bound 1.000)
gvdx explore --map plans/plan-52.yaml --method greedy --start 2.15,38.650000000000006,-2.979556759878181 --seed 172052984 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=1065.3815288674348 --max-time 4101.0
# rrt: timeout, coverage 0.951 (bound 1.000)
gvdx explore --map plans/plan-52.yaml --method rrt --start 2.15,38.650000000000006,-2.979556759878181 --seed 172052984 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=1065.3815288674348 --max-time 4101.0
# greedy: timeout, coverage 0.955 (bound 1.000)
gvdx explore --map plans/plan-52.yaml --method greedy --start 2.15,38.650000000000006,-2.979556759878181 --seed 172052984 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=1074.4860983670958 --max-time 4101.0
# rrt: timeout, coverage 0.957 (bound 1.000)
gvdx explore --map plans/plan-52.yaml --method rrt --start 2.15,38.650000000000006,-2.979556759878181 --seed 172052984 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=1074.4860983670958 --max-time 4101.0
# greedy: timeout, coverage 0.997 (bound 1.000)
gvdx explore --map plans/plan-56.yaml --method greedy --start 16.45,32.050000000000004,-3.0145560403152154 --seed 172057020 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=460.66666666666663 --max-time 2368.3199999999997
# greedy: timeout, coverage 0.941 (bound 1.000)
gvdx explore --map plans/plan-56.yaml --method greedy --start 16.45,32.050000000000004,-3.0145560403152154 --seed 172057020 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=460.66666666666663 --max-time 2368.3199999999997
# nearest: timeout, coverage 0.858 (bound 1.000)
gvdx explore --map plans/plan-57.yaml --method nearest --start 26.150000000000002,16.75,2.8947969179966258 --seed 172058029 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=1203.9371807065065 --max-time 1554.0
# greedy: timeout, coverage 0.716 (bound 1.000)
gvdx explore --map plans/plan-57.yaml --method greedy --start 26.150000000000002,16.75,2.8947969179966258 --seed 172058029 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=1203.9371807065065 --max-time 1554.0
# mexplore: timeout, coverage 0.651 (bound 1.000)
gvdx explore --map plans/plan-57.yaml --method mexplore --start 26.150000000000002,16.75,2.8947969179966258 --seed 172058029 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=1203.9371807065065 --max-time 1554.0
# rrt: finished, coverage 0.023 (bound 1.000)
gvdx explore --map plans/plan-57.yaml --method rrt --start 26.150000000000002,16.75,2.8947969179966258 --seed 172058029 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=1203.9371807065065 --max-time 1554.0
# greedy: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-58.yaml --method greedy --start 18.05,30.05,-1.4310593347988203 --seed 172059038 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=566.6666666666667 --max-time 3153.315
# nearest: timeout, coverage 0.955 (bound 1.000)
gvdx explore --map plans/plan-58.yaml --method nearest --start 18.05,30.05,-1.4310593347988203 --seed 172059038 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=643.5567576825289 --max-time 3153.315
# greedy: timeout, coverage 0.923 (bound 1.000)
gvdx explore --map plans/plan-58.yaml --method greedy --start 18.05,30.05,-1.4310593347988203 --seed 172059038 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=643.5567576825289 --max-time 3153.315
# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-62.yaml --method nearest --start 22.950000000000003,50.35,-0.21130133097100634 --seed 172063074 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=893.0843669641234 --max-time 3824.55
# greedy: timeout, coverage 0.908 (bound 1.000)
gvdx explore --map plans/plan-62.yaml --method greedy --start 22.950000000000003,50.35,-0.21130133097100634 --seed 172063074 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=893.0843669641234 --max-time 3824.55
# rrt: timeout, coverage 0.920 (bound 1.000)
gvdx explore --map plans/plan-62.yaml --method rrt --start 22.950000000000003,50.35,-0.21130133097100634 --seed 172063074 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=893.0843669641234 --max-time 3824.55
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-64.yaml --method greedy --start 29.950000000000003,19.05,2.8905664137961287 --seed 172065092 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=380.0 --max-time 1791.9150000000002
# nearest: timeout, coverage 0.948 (bound 1.000)
gvdx explore --map plans/plan-64.yaml --method nearest --start 29.950000000000003,19.05,2.8905664137961287 --seed 172065092 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=380.0 --max-time 1791.9150000000002
# greedy: timeout, coverage 0.949 (bound 1.000)
gvdx explore --map plans/plan-64.yaml --method greedy --start 29.950000000000003,19.05,2.8905664137961287 --seed 172065092 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=380.0 --max-time 1791.9150000000002
# greedy: timeout, coverage 0.997 (bound 1.000)
gvdx explore --map plans/plan-65.yaml --method greedy --start 22.25,2.45,1.0539480138199329 --seed 172066101 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=585.5486288099846 --max-time 1849.635
# rrt: timeout, coverage 0.998 (bound 1.000)
gvdx explore --map plans/plan-65.yaml --method rrt --start 22.25,2.45,1.0539480138199329 --seed 172066101 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=585.5486288099846 --max-time 1849.635
# nearest: timeout, coverage 0.941 (bound 1.000)
gvdx explore --map plans/plan-65.yaml --method nearest --start 22.25,2.45,1.0539480138199329 --seed 172066101 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=596.4440593103227 --max-time 1849.635
# greedy: timeout, coverage 0.939 (bound 1.000)
gvdx explore --map plans/plan-65.yaml --method greedy --start 22.25,2.45,1.0539480138199329 --seed 172066101 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=596.4440593103227 --max-time 1849.635
# rrt: timeout, coverage 0.877 (bound 1.000)
gvdx explore --map plans/plan-65.yaml --method rrt --start 22.25,2.45,1.0539480138199329 --seed 172066101 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=596.4440593103227 --max-time 1849.635
# greedy: timeout, coverage 0.985 (bound 1.000)
gvdx explore --map plans/plan-67.yaml --method greedy --start 15.65,41.150000000000006,0.8424361328161649 --seed 172068119 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=618.0 --max-time 3762.0
# nearest: timeout, coverage 0.948 (bound 1.000)
gvdx explore --map plans/plan-67.yaml --method nearest --start 15.65,41.150000000000006,0.8424361328161649 --seed 172068119 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=618.0 --max-time 3762.0
# greedy: timeout, coverage 0.936 (bound 1.000)
gvdx explore --map plans/plan-67.yaml --method greedy --start 15.65,41.150000000000006,0.8424361328161649 --seed 172068119 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=618.0 --max-time 3762.0
# mexplore: stuck, coverage 0.323 (bound 1.000)
gvdx explore --map plans/plan-67.yaml --method mexplore --start 15.65,41.150000000000006,0.8424361328161649 --seed 172068119 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=618.0 --max-time 3762.0
# rrt: timeout, coverage 0.945 (bound 1.000)
gvdx explore --map plans/plan-67.yaml --method rrt --start 15.65,41.150000000000006,0.8424361328161649 --seed 172068119 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=618.0 --max-time 3762.0
# nearest: finished, coverage 0.989 (bound 0.997)
gvdx explore --map plans/plan-68.yaml --method nearest --start 10.25,11.05,-1.306486152208584 --seed 172069128 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=380.0 --max-time 1764.375
# greedy: timeout, coverage 0.963 (bound 0.997)
gvdx explore --map plans/plan-68.yaml --method greedy --start 10.25,11.05,-1.306486152208584 --seed 172069128 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=380.0 --max-time 1764.375
# mexplore: finished, coverage 0.989 (bound 0.997)
gvdx explore --map plans/plan-68.yaml --method mexplore --start 10.25,11.05,-1.306486152208584 --seed 172069128 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=380.0 --max-time 1764.375
# rrt: finished, coverage 0.989 (bound 0.997)
gvdx explore --map plans/plan-68.yaml --method rrt --start 10.25,11.05,-1.306486152208584 --seed 172069128 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=380.0 --max-time 1764.375
# nearest: finished, coverage 0.935 (bound 0.996)
gvdx explore --map plans/plan-68.yaml --method nearest --start 10.25,11.05,-1.306486152208584 --seed 172069128 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=380.0 --max-time 1764.375
# greedy: timeout, coverage 0.935 (bound 0.996)
gvdx explore --map plans/plan-68.yaml --method greedy --start 10.25,11.05,-1.306486152208584 --seed 172069128 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=380.0 --max-time 1764.375
# mexplore: finished, coverage 0.932 (bound 0.996)
gvdx explore --map plans/plan-68.yaml --method mexplore --start 10.25,11.05,-1.306486152208584 --seed 172069128 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=380.0 --max-time 1764.375
# rrt: finished, coverage 0.937 (bound 0.996)
gvdx explore --map plans/plan-68.yaml --method rrt --start 10.25,11.05,-1.306486152208584 --seed 172069128 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=380.0 --max-time 1764.375
# rrt: timeout, coverage 0.992 (bound 1.000)
gvdx explore --map plans/plan-69.yaml --method rrt --start 10.65,8.35,0.234380132998961 --seed 172070137 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=373.25959577923203 --max-time 910.47
# mexplore: finished, coverage 0.818 (bound 1.000)
gvdx explore --map plans/plan-69.yaml --method mexplore --start 10.65,8.35,0.234380132998961 --seed 172070137 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=394.431168654486 --max-time 910.47
# nearest: timeout, coverage 0.948 (bound 0.981)
gvdx explore --map plans/plan-70.yaml --method nearest --start 17.55,34.050000000000004,-2.7606537270757476 --seed 172071146 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=891.1236166328208 --max-time 4760.79
# greedy: timeout, coverage 0.861 (bound 0.981)
gvdx explore --map plans/plan-70.yaml --method greedy --start 17.55,34.050000000000004,-2.7606537270757476 --seed 172071146 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=891.1236166328208 --max-time 4760.79
# mexplore: stuck, coverage 0.898 (bound 0.981)
gvdx explore --map plans/plan-70.yaml --method mexplore --start 17.55,34.050000000000004,-2.7606537270757476 --seed 172071146 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=891.1236166328208 --max-time 4760.79
# rrt: timeout, coverage 0.846 (bound 0.981)
gvdx explore --map plans/plan-70.yaml --method rrt --start 17.55,34.050000000000004,-2.7606537270757476 --seed 172071146 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=891.1236166328208 --max-time 4760.79
# nearest: timeout, coverage 0.495 (bound 0.535)
gvdx explore --map plans/plan-70.yaml --method nearest --start 17.55,34.050000000000004,-2.7606537270757476 --seed 172071146 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=703.3333333333334 --max-time 4760.79
# greedy: timeout, coverage 0.474 (bound 0.535)
gvdx explore --map plans/plan-70.yaml --method greedy --start 17.55,34.050000000000004,-2.7606537270757476 --seed 172071146 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=703.3333333333334 --max-time 4760.79
# mexplore: stuck, coverage 0.484 (bound 0.535)
gvdx explore --map plans/plan-70.yaml --method mexplore --start 17.55,34.050000000000004,-2.7606537270757476 --seed 172071146 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=703.3333333333334 --max-time 4760.79
# rrt: timeout, coverage 0.486 (bound 0.535)
gvdx explore --map plans/plan-70.yaml --method rrt --start 17.55,34.050000000000004,-2.7606537270757476 --seed 172071146 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=703.3333333333334 --max-time 4760.79
# greedy: timeout, coverage 0.808 (bound 0.898)
gvdx explore --map plans/plan-71.yaml --method greedy --start 46.25,31.35,-1.1753114502627333 --seed 172072155 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=1073.4748912558614 --max-time 5739.0
# mexplore: stuck, coverage 0.728 (bound 0.898)
gvdx explore --map plans/plan-71.yaml --method mexplore --start 46.25,31.35,-1.1753114502627333 --seed 172072155 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=1073.4748912558614 --max-time 5739.0
# rrt: timeout, coverage 0.783 (bound 0.898)
gvdx explore --map plans/plan-71.yaml --method rrt --start 46.25,31.35,-1.1753114502627333 --seed 172072155 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=1073.4748912558614 --max-time 5739.0
# nearest: timeout, coverage 0.645 (bound 0.709)
gvdx explore --map plans/plan-71.yaml --method nearest --start 46.25,31.35,-1.1753114502627333 --seed 172072155 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=891.4911490009712 --max-time 5739.0
# greedy: timeout, coverage 0.511 (bound 0.709)
gvdx explore --map plans/plan-71.yaml --method greedy --start 46.25,31.35,-1.1753114502627333 --seed 172072155 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=891.4911490009712 --max-time 5739.0
# mexplore: stuck, coverage 0.499 (bound 0.709)
gvdx explore --map plans/plan-71.yaml --method mexplore --start 46.25,31.35,-1.1753114502627333 --seed 172072155 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=891.4911490009712 --max-time 5739.0
# rrt: timeout, coverage 0.567 (bound 0.709)
gvdx explore --map plans/plan-71.yaml --method rrt --start 46.25,31.35,-1.1753114502627333 --seed 172072155 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=891.4911490009712 --max-time 5739.0
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-72.yaml --method greedy --start 8.950000000000001,5.15,-0.5202925611449056 --seed 172073164 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1246.065
# greedy: timeout, coverage 0.941 (bound 1.000)
gvdx explore --map plans/plan-72.yaml --method greedy --start 8.950000000000001,5.15,-0.5202925611449056 --seed 172073164 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1246.065
# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-73.yaml --method nearest --start 42.75,6.45,0.26609951819715505 --seed 172074173 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=916.626839296785 --max-time 4380.0
# greedy: timeout, coverage 0.954 (bound 1.000)
gvdx explore --map plans/plan-73.yaml --method greedy --start 42.75,6.45,0.26609951819715505 --seed 172074173 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=916.626839296785 --max-time 4380.0
# rrt: finished, coverage 0.040 (bound 1.000)
gvdx explore --map plans/plan-73.yaml --method rrt --start 42.75,6.45,0.26609951819715505 --seed 172074173 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=916.626839296785 --max-time 4380.0
# nearest: timeout, coverage 0.887 (bound 0.966)
gvdx explore --map plans/plan-73.yaml --method nearest --start 42.75,6.45,0.26609951819715505 --seed 172074173 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=1086.1578156676328 --max-time 4380.0
# greedy: timeout, coverage 0.851 (bound 0.966)
gvdx explore --map plans/plan-73.yaml --method greedy --start 42.75,6.45,0.26609951819715505 --seed 172074173 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=1086.1578156676328 --max-time 4380.0
# mexplore: timeout, coverage 0.585 (bound 0.966)
gvdx explore --map plans/plan-73.yaml --method mexplore --start 42.75,6.45,0.26609951819715505 --seed 172074173 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=1086.1578156676328 --max-time 4380.0
# greedy: timeout, coverage 0.991 (bound 1.000)
gvdx explore --map plans/plan-75.yaml --method greedy --start 16.150000000000002,4.55,-0.2854812842351033 --seed 172076191 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=634.121933088199 --max-time 2848.5600000000004
# greedy: timeout, coverage 0.953 (bound 1.000)
gvdx explore --map plans/plan-75.yaml --method greedy --start 16.150000000000002,4.55,-0.2854812842351033 --seed 172076191 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=646.8752279648061 --max-time 2848.5600000000004
# rrt: timeout, coverage 0.953 (bound 1.000)
gvdx explore --map plans/plan-75.yaml --method rrt --start 16.150000000000002,4.55,-0.2854812842351033 --seed 172076191 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=646.8752279648061 --max-time 2848.5600000000004
# greedy: timeout, coverage 0.914 (bound 1.000)
gvdx explore --map plans/plan-76.yaml --method greedy --start 24.150000000000002,39.95,1.1842021498069952 --seed 172077200 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=710.0501679293124 --max-time 3370.965
# rrt: timeout, coverage 0.978 (bound 1.000)
gvdx explore --map plans/plan-76.yaml --method rrt --start 24.150000000000002,39.95,1.1842021498069952 --seed 172077200 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=710.0501679293124 --max-time 3370.965
# greedy: timeout, coverage 0.877 (bound 1.000)
gvdx explore --map plans/plan-76.yaml --method greedy --start 24.150000000000002,39.95,1.1842021498069952 --seed 172077200 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=722.9178447227549 --max-time 3370.965
# rrt: timeout, coverage 0.794 (bound 1.000)
gvdx explore --map plans/plan-76.yaml --method rrt --start 24.150000000000002,39.95,1.1842021498069952 --seed 172077200 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=722.9178447227549 --max-time 3370.965
# greedy: timeout, coverage 0.872 (bound 1.000)
gvdx explore --map plans/plan-77.yaml --method greedy --start 5.45,11.65,-2.02865632336208 --seed 172078209 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=350.3837901132419 --max-time 977.7149999999999
# rrt: timeout, coverage 0.990 (bound 1.000)
gvdx explore --map plans/plan-77.yaml --method rrt --start 5.45,11.65,-2.02865632336208 --seed 172078209 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=350.3837901132419 --max-time 977.7149999999999
# greedy: timeout, coverage 0.998 (bound 1.000)
gvdx explore --map plans/plan-79.yaml --method greedy --start 15.75,20.150000000000002,-1.4158184987168847 --seed 172080227 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=486.17604580795484 --max-time 1585.53
# greedy: timeout, coverage 0.933 (bound 0.996)
gvdx explore --map plans/plan-79.yaml --method greedy --start 15.75,20.150000000000002,-1.4158184987168847 --seed 172080227 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=497.07147630829337 --max-time 1585.53
# mexplore: finished, coverage 0.932 (bound 0.996)
gvdx explore --map plans/plan-79.yaml --method mexplore --start 15.75,20.150000000000002,-1.4158184987168847 --seed 172080227 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=497.07147630829337 --max-time 1585.53
# rrt: finished, coverage 0.928 (bound 0.996)
gvdx explore --map plans/plan-79.yaml --method rrt --start 15.75,20.150000000000002,-1.4158184987168847 --seed 172080227 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=497.07147630829337 --max-time 1585.53
# greedy: timeout, coverage 0.542 (bound 0.544)
gvdx explore --map plans/plan-81.yaml --method greedy --start 10.05,4.05,1.856309134363304 --seed 172082245 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=583.627128147374 --max-time 2579.76
# nearest: stuck, coverage 0.426 (bound 0.470)
gvdx explore --map plans/plan-81.yaml --method nearest --start 10.05,4.05,1.856309134363304 --seed 172082245 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=496.00000000000006 --max-time 2579.76
# greedy: timeout, coverage 0.425 (bound 0.470)
gvdx explore --map plans/plan-81.yaml --method greedy --start 10.05,4.05,1.856309134363304 --seed 172082245 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=496.00000000000006 --max-time 2579.76
# mexplore: stuck, coverage 0.424 (bound 0.470)
gvdx explore --map plans/plan-81.yaml --method mexplore --start 10.05,4.05,1.856309134363304 --seed 172082245 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=496.00000000000006 --max-time 2579.76
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-82.yaml --method greedy --start 12.850000000000001,2.5500000000000003,1.870467124516578 --seed 172083254 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 850.5
# rrt: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-82.yaml --method rrt --start 12.850000000000001,2.5500000000000003,1.870467124516578 --seed 172083254 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 850.5
# rrt: timeout, coverage 0.881 (bound 1.000)
gvdx explore --map plans/plan-82.yaml --method rrt --start 12.850000000000001,2.5500000000000003,1.870467124516578 --seed 172083254 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 850.5
# greedy: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-84.yaml --method greedy --start 22.150000000000002,14.55,1.4129729762640553 --seed 172085272 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=585.2332367663743 --max-time 2267.7000000000003
# nearest: timeout, coverage 0.901 (bound 0.968)
gvdx explore --map plans/plan-84.yaml --method nearest --start 22.150000000000002,14.55,1.4129729762640553 --seed 172085272 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=792.3818177180202 --max-time 2267.7000000000003
# greedy: timeout, coverage 0.860 (bound 0.968)
gvdx explore --map plans/plan-84.yaml --method greedy --start 22.150000000000002,14.55,1.4129729762640553 --seed 172085272 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=792.3818177180202 --max-time 2267.7000000000003
# rrt: timeout, coverage 0.899 (bound 0.968)
gvdx explore --map plans/plan-84.yaml --method rrt --start 22.150000000000002,14.55,1.4129729762640553 --seed 172085272 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=792.3818177180202 --max-time 2267.7000000000003
# nearest: timeout, coverage 0.983 (bound 0.986)
gvdx explore --map plans/plan-85.yaml --method nearest --start 19.650000000000002,42.150000000000006,-2.165644419585613 --seed 172086281 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=986.2803264570185 --max-time 3166.575
# greedy: timeout, coverage 0.858 (bound 0.986)
gvdx explore --map plans/plan-85.yaml --method greedy --start 19.650000000000002,42.150000000000006,-2.165644419585613 --seed 172086281 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=986.2803264570185 --max-time 3166.575
# rrt: timeout, coverage 0.733 (bound 0.986)
gvdx explore --map plans/plan-85.yaml --method rrt --start 19.650000000000002,42.150000000000006,-2.165644419585613 --seed 172086281 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=986.2803264570185 --max-time 3166.575
# nearest: timeout, coverage 0.900 (bound 0.970)
gvdx explore --map plans/plan-85.yaml --method nearest --start 19.650000000000002,42.150000000000006,-2.165644419585613 --seed 172086281 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=939.41601675283 --max-time 3166.575
# greedy: timeout, coverage 0.822 (bound 0.970)
gvdx explore --map plans/plan-85.yaml --method greedy --start 19.650000000000002,42.150000000000006,-2.165644419585613 --seed 172086281 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=939.41601675283 --max-time 3166.575
# rrt: timeout, coverage 0.752 (bound 0.970)
gvdx explore --map plans/plan-85.yaml --method rrt --start 19.650000000000002,42.150000000000006,-2.165644419585613 --seed 172086281 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=939.41601675283 --max-time 3166.575
# nearest: stuck, coverage 0.574 (bound 0.992)
gvdx explore --map plans/plan-87.yaml --method nearest --start 8.05,12.450000000000001,1.0471618990026208 --seed 172088299 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1188.0
# greedy: stuck, coverage 0.881 (bound 0.992)
gvdx explore --map plans/plan-87.yaml --method greedy --start 8.05,12.450000000000001,1.0471618990026208 --seed 172088299 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1188.0
# mexplore: stuck, coverage 0.873 (bound 0.992)
gvdx explore --map plans/plan-87.yaml --method mexplore --start 8.05,12.450000000000001,1.0471618990026208 --seed 172088299 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1188.0
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-89.yaml --method greedy --start 11.850000000000001,0.55,2.077735814247344 --seed 172090317 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=301.1255890280465 --max-time 1243.455
# greedy: timeout, coverage 0.930 (bound 1.000)
gvdx explore --map plans/plan-89.yaml --method greedy --start 11.850000000000001,0.55,2.077735814247344 --seed 172090317 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=307.4687347785543 --max-time 1243.455
# greedy: timeout, coverage 0.725 (bound 1.000)
gvdx explore --map plans/plan-90.yaml --method greedy --start 3.45,12.75,0.6660959346288018 --seed 172091326 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=536.640307653806 --max-time 1148.76
# rrt: timeout, coverage 0.691 (bound 1.000)
gvdx explore --map plans/plan-90.yaml --method rrt --start 3.45,12.75,0.6660959346288018 --seed 172091326 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=536.640307653806 --max-time 1148.76
# nearest: timeout, coverage 0.603 (bound 0.660)
gvdx explore --map plans/plan-90.yaml --method nearest --start 3.45,12.75,0.6660959346288018 --seed 172091326 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=356.0243866176418 --max-time 1148.76
# greedy: timeout, coverage 0.601 (bound 0.660)
gvdx explore --map plans/plan-90.yaml --method greedy --start 3.45,12.75,0.6660959346288018 --seed 172091326 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=356.0243866176418 --max-time 1148.76
# rrt: timeout, coverage 0.580 (bound 0.660)
gvdx explore --map plans/plan-90.yaml --method rrt --start 3.45,12.75,0.6660959346288018 --seed 172091326 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=356.0243866176418 --max-time 1148.76
# rrt: finished, coverage 0.104 (bound 1.000)
gvdx explore --map plans/plan-91.yaml --method rrt --start 20.25,12.950000000000001,-3.086429958747318 --seed 172092335 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=626.3493022278349 --max-time 1253.625
# greedy: timeout, coverage 0.930 (bound 1.000)
gvdx explore --map plans/plan-92.yaml --method greedy --start 3.25,3.5500000000000003,-1.0666025336825786 --seed 172093344 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=449.08633935934967 --max-time 865.2
# rrt: finished, coverage 0.626 (bound 1.000)
gvdx explore --map plans/plan-92.yaml --method rrt --start 3.25,3.5500000000000003,-1.0666025336825786 --seed 172093344 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=449.08633935934967 --max-time 865.2
# greedy: timeout, coverage 0.797 (bound 1.000)
gvdx explore --map plans/plan-92.yaml --method greedy --start 3.25,3.5500000000000003,-1.0666025336825786 --seed 172093344 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=482.84944665313117 --max-time 865.2
# rrt: finished, coverage 0.356 (bound 1.000)
gvdx explore --map plans/plan-92.yaml --method rrt --start 3.25,3.5500000000000003,-1.0666025336825786 --seed 172093344 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=482.84944665313117 --max-time 865.2
# greedy: timeout, coverage 0.998 (bound 1.000)
gvdx explore --map plans/plan-97.yaml --method greedy --start 5.95,16.55,-0.17224720403543747 --seed 172098389 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 992.04
# greedy: timeout, coverage 0.933 (bound 1.000)
gvdx explore --map plans/plan-97.yaml --method greedy --start 5.95,16.55,-0.17224720403543747 --seed 172098389 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 992.04
# greedy: timeout, coverage 0.939 (bound 1.000)
gvdx explore --map plans/plan-98.yaml --method greedy --start 18.85,20.75,1.6846901250654422 --seed 172099398 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=336.628811692006 --max-time 1353.75
# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-102.yaml --method nearest --start 4.65,11.350000000000001,2.38009595216202 --seed 172103434 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=399.6223663640889 --max-time 897.6
# greedy: timeout, coverage 0.723 (bound 1.000)
gvdx explore --map plans/plan-102.yaml --method greedy --start 4.65,11.350000000000001,2.38009595216202 --seed 172103434 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=399.6223663640889 --max-time 897.6
# rrt: timeout, coverage 0.855 (bound 1.000)
gvdx explore --map plans/plan-102.yaml --method rrt --start 4.65,11.350000000000001,2.38009595216202 --seed 172103434 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=399.6223663640889 --max-time 897.6
# nearest: timeout, coverage 0.886 (bound 1.000)
gvdx explore --map plans/plan-102.yaml --method nearest --start 4.65,11.350000000000001,2.38009595216202 --seed 172103434 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=419.0227030730147 --max-time 897.6
# greedy: timeout, coverage 0.801 (bound 1.000)
gvdx explore --map plans/plan-102.yaml --method greedy --start 4.65,11.350000000000001,2.38009595216202 --seed 172103434 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=419.0227030730147 --max-time 897.6
# rrt: timeout, coverage 0.833 (bound 1.000)
gvdx explore --map plans/plan-102.yaml --method rrt --start 4.65,11.350000000000001,2.38009595216202 --seed 172103434 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=419.0227030730147 --max-time 897.6
# greedy: timeout, coverage 0.930 (bound 0.989)
gvdx explore --map plans/plan-105.yaml --method greedy --start 21.450000000000003,12.15,0.3204328869871915 --seed 172106461 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1136.4
# mexplore: stuck, coverage 0.932 (bound 0.989)
gvdx explore --map plans/plan-105.yaml --method mexplore --start 21.450000000000003,12.15,0.3204328869871915 --seed 172106461 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1136.4
# rrt: stuck, coverage 0.917 (bound 0.989)
gvdx explore --map plans/plan-105.yaml --method rrt --start 21.450000000000003,12.15,0.3204328869871915 --seed 172106461 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1136.4
# nearest: timeout, coverage 0.818 (bound 0.818)
gvdx explore --map plans/plan-107.yaml --method nearest --start 23.85,7.050000000000001,2.221562399044543 --seed 172108479 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=1044.2525727501218 --max-time 4155.0
# greedy: timeout, coverage 0.749 (bound 0.818)
gvdx explore --map plans/plan-107.yaml --method greedy --start 23.85,7.050000000000001,2.221562399044543 --seed 172108479 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=1044.2525727501218 --max-time 4155.0
# rrt: timeout, coverage 0.813 (bound 0.818)
gvdx explore --map plans/plan-107.yaml --method rrt --start 23.85,7.050000000000001,2.221562399044543 --seed 172108479 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=1044.2525727501218 --max-time 4155.0
# nearest: timeout, coverage 0.730 (bound 0.793)
gvdx explore --map plans/plan-107.yaml --method nearest --start 23.85,7.050000000000001,2.221562399044543 --seed 172108479 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=1066.7297252518108 --max-time 4155.0
# greedy: timeout, coverage 0.722 (bound 0.793)
gvdx explore --map plans/plan-107.yaml --method greedy --start 23.85,7.050000000000001,2.221562399044543 --seed 172108479 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=1066.7297252518108 --max-time 4155.0
# mexplore: stuck, coverage 0.730 (bound 0.793)
gvdx explore --map plans/plan-107.yaml --method mexplore --start 23.85,7.050000000000001,2.221562399044543 --seed 172108479 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=1066.7297252518108 --max-time 4155.0
# rrt: timeout, coverage 0.707 (bound 0.793)
gvdx explore --map plans/plan-107.yaml --method rrt --start 23.85,7.050000000000001,2.221562399044543 --seed 172108479 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=1066.7297252518108 --max-time 4155.0
# nearest: timeout, coverage 0.920 (bound 0.992)
gvdx explore --map plans/plan-108.yaml --method nearest --start 8.950000000000001,4.65,2.402203617847234 --seed 172109488 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=880.90634876095 --max-time 1369.5
# greedy: timeout, coverage 0.781 (bound 0.992)
gvdx explore --map plans/plan-108.yaml --method greedy --start 8.950000000000001,4.65,2.402203617847234 --seed 172109488 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=880.90634876095 --max-time 1369.5
# mexplore: stuck, coverage 0.131 (bound 0.992)
gvdx explore --map plans/plan-108.yaml --method mexplore --start 8.950000000000001,4.65,2.402203617847234 --seed 172109488 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=880.90634876095 --max-time 1369.5
# rrt: timeout, coverage 0.835 (bound 0.992)
gvdx explore --map plans/plan-108.yaml --method rrt --start 8.950000000000001,4.65,2.402203617847234 --seed 172109488 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=880.90634876095 --max-time 1369.5
# nearest: stuck, coverage 0.268 (bound 0.304)
gvdx explore --map plans/plan-108.yaml --method nearest --start 8.950000000000001,4.65,2.402203617847234 --seed 172109488 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=314.0 --max-time 1369.5
# greedy: timeout, coverage 0.266 (bound 0.304)
gvdx explore --map plans/plan-108.yaml --method greedy --start 8.950000000000001,4.65,2.402203617847234 --seed 172109488 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=314.0 --max-time 1369.5
# rrt: timeout, coverage 0.268 (bound 0.304)
gvdx explore --map plans/plan-108.yaml --method rrt --start 8.950000000000001,4.65,2.402203617847234 --seed 172109488 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=314.0 --max-time 1369.5
# greedy: timeout, coverage 0.709 (bound 0.808)
gvdx explore --map plans/plan-109.yaml --method greedy --start 14.950000000000001,12.75,0.48206603581212315 --seed 172110497 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=950.8522360411956 --max-time 4493.4
# rrt: timeout, coverage 0.729 (bound 0.808)
gvdx explore --map plans/plan-109.yaml --method rrt --start 14.950000000000001,12.75,0.48206603581212315 --seed 172110497 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=950.8522360411956 --max-time 4493.4
# greedy: timeout, coverage 0.981 (bound 1.000)
gvdx explore --map plans/plan-118.yaml --method greedy --start 10.25,13.05,-0.03598300307232005 --seed 172119578 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=422.06839806962984 --max-time 882.2850000000001
# rrt: timeout, coverage 0.939 (bound 1.000)
gvdx explore --map plans/plan-118.yaml --method rrt --start 10.25,13.05,-0.03598300307232005 --seed 172119578 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=422.06839806962984 --max-time 882.2850000000001
# greedy: timeout, coverage 0.827 (bound 1.000)
gvdx explore --map plans/plan-118.yaml --method greedy --start 10.25,13.05,-0.03598300307232005 --seed 172119578 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=459.48023074035757 --max-time 882.2850000000001
# rrt: finished, coverage 0.723 (bound 1.000)
gvdx explore --map plans/plan-118.yaml --method rrt --start 10.25,13.05,-0.03598300307232005 --seed 172119578 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=459.48023074035757 --max-time 882.2850000000001
# greedy: timeout, coverage 0.997 (bound 1.000)
gvdx explore --map plans/plan-119.yaml --method greedy --start 8.25,8.950000000000001,-0.2325053020630259 --seed 172120587 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=314.6666666666667 --max-time 1422.8249999999998
# greedy: timeout, coverage 0.933 (bound 1.000)
gvdx explore --map plans/plan-119.yaml --method greedy --start 8.25,8.950000000000001,-0.2325053020630259 --seed 172120587 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=314.6666666666667 --max-time 1422.8249999999998
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-120.yaml --method greedy --start 5.75,5.8500000000000005,-3.053964009476505 --seed 172121596 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=316.9800863150595 --max-time 1246.38
# greedy: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-122.yaml --method greedy --start 8.65,0.8500000000000001,-1.8341581159849956 --seed 172123614 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=430.0 --max-time 2052.9900000000002
# greedy: timeout, coverage 0.952 (bound 1.000)
gvdx explore --map plans/plan-122.yaml --method greedy --start 8.65,0.8500000000000001,-1.8341581159849956 --seed 172123614 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=430.0 --max-time 2052.9900000000002
# nearest: stuck, coverage 0.596 (bound 0.985)
gvdx explore --map plans/plan-123.yaml --method nearest --start 8.55,2.15,-2.6035786031342854 --seed 172124623 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=402.6666666666667 --max-time 1824.0
# greedy: timeout, coverage 0.912 (bound 0.985)
gvdx explore --map plans/plan-123.yaml --method greedy --start 8.55,2.15,-2.6035786031342854 --seed 172124623 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=402.6666666666667 --max-time 1824.0
# mexplore: stuck, coverage 0.832 (bound 0.985)
gvdx explore --map plans/plan-123.yaml --method mexplore --start 8.55,2.15,-2.6035786031342854 --seed 172124623 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=402.6666666666667 --max-time 1824.0
# greedy: timeout, coverage 0.974 (bound 0.990)
gvdx explore --map plans/plan-124.yaml --method greedy --start 16.45,0.9500000000000001,-2.7645328098602775 --seed 172125632 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=647.3333333333334 --max-time 3939.0
# mexplore: stuck, coverage 0.324 (bound 0.990)
gvdx explore --map plans/plan-124.yaml --method mexplore --start 16.45,0.9500000000000001,-2.7645328098602775 --seed 172125632 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=647.3333333333334 --max-time 3939.0
# rrt: timeout, coverage 0.916 (bound 0.990)
gvdx explore --map plans/plan-124.yaml --method rrt --start 16.45,0.9500000000000001,-2.7645328098602775 --seed 172125632 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=647.3333333333334 --max-time 3939.0
# nearest: timeout, coverage 0.787 (bound 0.889)
gvdx explore --map plans/plan-124.yaml --method nearest --start 16.45,0.9500000000000001,-2.7645328098602775 --seed 172125632 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=669.2088501487297 --max-time 3939.0
# greedy: timeout, coverage 0.801 (bound 0.889)
gvdx explore --map plans/plan-124.yaml --method greedy --start 16.45,0.9500000000000001,-2.7645328098602775 --seed 172125632 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=669.2088501487297 --max-time 3939.0
# mexplore: timeout, coverage 0.835 (bound 0.889)
gvdx explore --map plans/plan-124.yaml --method mexplore --start 16.45,0.9500000000000001,-2.7645328098602775 --seed 172125632 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=669.2088501487297 --max-time 3939.0
# rrt: timeout, coverage 0.823 (bound 0.889)
gvdx explore --map plans/plan-124.yaml --method rrt --start 16.45,0.9500000000000001,-2.7645328098602775 --seed 172125632 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=669.2088501487297 --max-time 3939.0
# greedy: timeout, coverage 0.985 (bound 1.000)
gvdx explore --map plans/plan-125.yaml --method greedy --start 2.15,56.45,-1.976622062291759 --seed 172126641 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=684.6666666666667 --max-time 4443.0
# mexplore: stuck, coverage 0.467 (bound 1.000)
gvdx explore --map plans/plan-125.yaml --method mexplore --start 2.15,56.45,-1.976622062291759 --seed 172126641 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=684.6666666666667 --max-time 4443.0
# nearest: timeout, coverage 0.949 (bound 1.000)
gvdx explore --map plans/plan-125.yaml --method nearest --start 2.15,56.45,-1.976622062291759 --seed 172126641 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=684.6666666666667 --max-time 4443.0
# greedy: timeout, coverage 0.895 (bound 1.000)
gvdx explore --map plans/plan-125.yaml --method greedy --start 2.15,56.45,-1.976622062291759 --seed 172126641 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=684.6666666666667 --max-time 4443.0
# rrt: timeout, coverage 0.948 (bound 1.000)
gvdx explore --map plans/plan-125.yaml --method rrt --start 2.15,56.45,-1.976622062291759 --seed 172126641 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=684.6666666666667 --max-time 4443.0
# greedy: stuck, coverage 0.938 (bound 1.000)
gvdx explore --map plans/plan-128.yaml --method greedy --start 11.450000000000001,9.850000000000001,-0.7622039910268823 --seed 172129668 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 806.91
# greedy: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-130.yaml --method greedy --start 36.050000000000004,13.05,-2.0908672506068546 --seed 172131686 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=466.34117335529095 --max-time 1993.92
# greedy: timeout, coverage 0.791 (bound 0.834)
gvdx explore --map plans/plan-130.yaml --method greedy --start 36.050000000000004,13.05,-2.0908672506068546 --seed 172131686 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=417.3333333333333 --max-time 1993.92
# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-134.yaml --method nearest --start 28.650000000000002,31.150000000000002,-1.7071696093941238 --seed 172135722 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=562.6666666666667 --max-time 3213.6
# greedy: timeout, coverage 0.932 (bound 1.000)
gvdx explore --map plans/plan-134.yaml --method greedy --start 28.650000000000002,31.150000000000002,-1.7071696093941238 --seed 172135722 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=562.6666666666667 --max-time 3213.6
# nearest: timeout, coverage 0.939 (bound 1.000)
gvdx explore --map plans/plan-134.yaml --method nearest --start 28.650000000000002,31.150000000000002,-1.7071696093941238 --seed 172135722 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=562.6666666666667 --max-time 3213.6
# greedy: timeout, coverage 0.856 (bound 1.000)
gvdx explore --map plans/plan-134.yaml --method greedy --start 28.650000000000002,31.150000000000002,-1.7071696093941238 --seed 172135722 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=562.6666666666667 --max-time 3213.6
# rrt: timeout, coverage 0.930 (bound 1.000)
gvdx explore --map plans/plan-134.yaml --method rrt --start 28.650000000000002,31.150000000000002,-1.7071696093941238 --seed 172135722 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=562.6666666666667 --max-time 3213.6
# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-135.yaml --method nearest --start 2.25,20.05,-1.7559984257121388 --seed 172136731 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=424.6666666666667 --max-time 1967.1
# greedy: timeout, coverage 0.998 (bound 1.000)
gvdx explore --map plans/plan-135.yaml --method greedy --start 2.25,20.05,-1.7559984257121388 --seed 172136731 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=424.6666666666667 --max-time 1967.1
# nearest: timeout, coverage 0.935 (bound 1.000)
gvdx explore --map plans/plan-135.yaml --method nearest --start 2.25,20.05,-1.7559984257121388 --seed 172136731 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=446.9834534043167 --max-time 1967.1
# greedy: timeout, coverage 0.833 (bound 1.000)
gvdx explore --map plans/plan-135.yaml --method greedy --start 2.25,20.05,-1.7559984257121388 --seed 172136731 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=446.9834534043167 --max-time 1967.1
# mexplore: timeout, coverage 0.874 (bound 1.000)
gvdx explore --map plans/plan-135.yaml --method mexplore --start 2.25,20.05,-1.7559984257121388 --seed 172136731 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=446.9834534043167 --max-time 1967.1
# rrt: timeout, coverage 0.933 (bound 1.000)
gvdx explore --map plans/plan-135.yaml --method rrt --start 2.25,20.05,-1.7559984257121388 --seed 172136731 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=446.9834534043167 --max-time 1967.1
# nearest: timeout, coverage 0.982 (bound 1.000)
gvdx explore --map plans/plan-138.yaml --method nearest --start 6.15,21.150000000000002,0.18491886714043293 --seed 172139758 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=669.9080323055783 --max-time 3529.815
# greedy: timeout, coverage 0.929 (bound 1.000)
gvdx explore --map plans/plan-138.yaml --method greedy --start 6.15,21.150000000000002,0.18491886714043293 --seed 172139758 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=669.9080323055783 --max-time 3529.815
# mexplore: stuck, coverage 0.397 (bound 1.000)
gvdx explore --map plans/plan-138.yaml --method mexplore --start 6.15,21.150000000000002,0.18491886714043293 --seed 172139758 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=669.9080323055783 --max-time 3529.815
# rrt: timeout, coverage 0.941 (bound 1.000)
gvdx explore --map plans/plan-138.yaml --method rrt --start 6.15,21.150000000000002,0.18491886714043293 --seed 172139758 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=669.9080323055783 --max-time 3529.815
# nearest: timeout, coverage 0.935 (bound 1.000)
gvdx explore --map plans/plan-138.yaml --method nearest --start 6.15,21.150000000000002,0.18491886714043293 --seed 172139758 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=730.7087057234293 --max-time 3529.815
# greedy: timeout, coverage 0.827 (bound 1.000)
gvdx explore --map plans/plan-138.yaml --method greedy --start 6.15,21.150000000000002,0.18491886714043293 --seed 172139758 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=730.7087057234293 --max-time 3529.815
# mexplore: stuck, coverage 0.365 (bound 1.000)
gvdx explore --map plans/plan-138.yaml --method mexplore --start 6.15,21.150000000000002,0.18491886714043293 --seed 172139758 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=730.7087057234293 --max-time 3529.815
# rrt: timeout, coverage 0.912 (bound 1.000)
gvdx explore --map plans/plan-138.yaml --method rrt --start 6.15,21.150000000000002,0.18491886714043293 --seed 172139758 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=730.7087057234293 --max-time 3529.815
# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-140.yaml --method nearest --start 5.3500000000000005,30.450000000000003,0.06680032007064485 --seed 172141776 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=537.3333333333334 --max-time 2801.7599999999998
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-140.yaml --method greedy --start 5.3500000000000005,30.450000000000003,0.06680032007064485 --seed 172141776 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=537.3333333333334 --max-time 2801.7599999999998
# nearest: stuck, coverage 0.914 (bound 0.961)
gvdx explore --map plans/plan-140.yaml --method nearest --start 5.3500000000000005,30.450000000000003,0.06680032007064485 --seed 172141776 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=537.3333333333334 --max-time 2801.7599999999998
# greedy: timeout, coverage 0.532 (bound 0.961)
gvdx explore --map plans/plan-140.yaml --method greedy --start 5.3500000000000005,30.450000000000003,0.06680032007064485 --seed 172141776 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=537.3333333333334 --max-time 2801.7599999999998
# mexplore: stuck, coverage 0.467 (bound 0.961)
gvdx explore --map plans/plan-140.yaml --method mexplore --start 5.3500000000000005,30.450000000000003,0.06680032007064485 --seed 172141776 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=537.3333333333334 --max-time 2801.7599999999998
# rrt: timeout, coverage 0.790 (bound 0.961)
gvdx explore --map plans/plan-140.yaml --method rrt --start 5.3500000000000005,30.450000000000003,0.06680032007064485 --seed 172141776 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=537.3333333333334 --max-time 2801.7599999999998
# greedy: timeout, coverage 0.564 (bound 0.569)
gvdx explore --map plans/plan-142.yaml --method greedy --start 3.5500000000000003,12.850000000000001,0.8998770684358126 --seed 172143794 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=324.50966799187984 --max-time 1131.99
# greedy: timeout, coverage 0.475 (bound 0.568)
gvdx explore --map plans/plan-142.yaml --method greedy --start 3.5500000000000003,12.850000000000001,0.8998770684358126 --seed 172143794 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=336.80543520114406 --max-time 1131.99
# mexplore: stuck, coverage 0.413 (bound 0.568)
gvdx explore --map plans/plan-142.yaml --method mexplore --start 3.5500000000000003,12.850000000000001,0.8998770684358126 --seed 172143794 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=336.80543520114406 --max-time 1131.99
# rrt: timeout, coverage 0.404 (bound 0.568)
gvdx explore --map plans/plan-142.yaml --method rrt --start 3.5500000000000003,12.850000000000001,0.8998770684358126 --seed 172143794 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=336.80543520114406 --max-time 1131.99
# nearest: timeout, coverage 0.911 (bound 1.000)
gvdx explore --map plans/plan-143.yaml --method nearest --start 7.15,8.85,-1.5975721523399253 --seed 172144803 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=800.6972097616324 --max-time 4371.0
# greedy: timeout, coverage 0.919 (bound 1.000)
gvdx explore --map plans/plan-143.yaml --method greedy --start 7.15,8.85,-1.5975721523399253 --seed 172144803 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=800.6972097616324 --max-time 4371.0
# rrt: timeout, coverage 0.952 (bound 1.000)
gvdx explore --map plans/plan-143.yaml --method rrt --start 7.15,8.85,-1.5975721523399253 --seed 172144803 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=800.6972097616324 --max-time 4371.0
# nearest: timeout, coverage 0.854 (bound 1.000)
gvdx explore --map plans/plan-143.yaml --method nearest --start 7.15,8.85,-1.5975721523399253 --seed 172144803 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=816.7168345959801 --max-time 4371.0
# greedy: timeout, coverage 0.855 (bound 1.000)
gvdx explore --map plans/plan-143.yaml --method greedy --start 7.15,8.85,-1.5975721523399253 --seed 172144803 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=816.7168345959801 --max-time 4371.0
# rrt: timeout, coverage 0.877 (bound 1.000)
gvdx explore --map plans/plan-143.yaml --method rrt --start 7.15,8.85,-1.5975721523399253 --seed 172144803 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=816.7168345959801 --max-time 4371.0
# greedy: timeout, coverage 0.941 (bound 1.000)
gvdx explore --map plans/plan-144.yaml --method greedy --start 55.550000000000004,40.75,-1.4570809039758852 --seed 172145812 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=791.7314087964448 --max-time 4442.5199999999995
# rrt: finished, coverage 0.068 (bound 1.000)
gvdx explore --map plans/plan-144.yaml --method rrt --start 55.550000000000004,40.75,-1.4570809039758852 --seed 172145812 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=791.7314087964448 --max-time 4442.5199999999995
# rrt: finished, coverage 0.953 (bound 1.000)
gvdx explore --map plans/plan-145.yaml --method rrt --start 0.9500000000000001,5.3500000000000005,0.14972181495568027 --seed 172146821 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 985.53
# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-146.yaml --method nearest --start 4.75,21.25,-0.5356583444622149 --seed 172147830 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=554.2464162727993 --max-time 1608.495
# greedy: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-146.yaml --method greedy --start 4.75,21.25,-0.5356583444622149 --seed 172147830 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=554.2464162727993 --max-time 1608.495
# rrt: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-146.yaml --method rrt --start 4.75,21.25,-0.5356583444622149 --seed 172147830 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=554.2464162727993 --max-time 1608.495
# nearest: timeout, coverage 0.944 (bound 1.000)
gvdx explore --map plans/plan-146.yaml --method nearest --start 4.75,21.25,-0.5356583444622149 --seed 172147830 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=560.3607981896351 --max-time 1608.495
# greedy: timeout, coverage 0.944 (bound 1.000)
gvdx explore --map plans/plan-146.yaml --method greedy --start 4.75,21.25,-0.5356583444622149 --seed 172147830 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=560.3607981896351 --max-time 1608.495
# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-151.yaml --method nearest --start 15.350000000000001,38.25,0.9820152601790237 --seed 172152875 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=700.6666666666666 --max-time 4706.97
# greedy: timeout, coverage 0.939 (bound 1.000)
gvdx explore --map plans/plan-151.yaml --method greedy --start 15.350000000000001,38.25,0.9820152601790237 --seed 172152875 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=700.6666666666666 --max-time 4706.97
# mexplore: stuck, coverage 0.569 (bound 1.000)
gvdx explore --map plans/plan-151.yaml --method mexplore --start 15.350000000000001,38.25,0.9820152601790237 --seed 172152875 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=700.6666666666666 --max-time 4706.97
# rrt: timeout, coverage 0.987 (bound 1.000)
gvdx explore --map plans/plan-151.yaml --method rrt --start 15.350000000000001,38.25,0.9820152601790237 --seed 172152875 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=700.6666666666666 --max-time 4706.97
# nearest: timeout, coverage 0.916 (bound 0.971)
gvdx explore --map plans/plan-151.yaml --method nearest --start 15.350000000000001,38.25,0.9820152601790237 --seed 172152875 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=700.6666666666666 --max-time 4706.97
# greedy: timeout, coverage 0.845 (bound 0.971)
gvdx explore --map plans/plan-151.yaml --method greedy --start 15.350000000000001,38.25,0.9820152601790237 --seed 172152875 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=700.6666666666666 --max-time 4706.97
# rrt: timeout, coverage 0.906 (bound 0.971)
gvdx explore --map plans/plan-151.yaml --method rrt --start 15.350000000000001,38.25,0.9820152601790237 --seed 172152875 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=700.6666666666666 --max-time 4706.97
# greedy: timeout, coverage 0.960 (bound 0.998)
gvdx explore --map plans/plan-153.yaml --method greedy --start 47.650000000000006,0.65,1.539208897900843 --seed 172154893 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=851.028859550334 --max-time 3315.105
