# gvd: finished, coverage 0.908 (bound 1.000)
gvdx explore --map plans/plan-0.yaml --method gvd --start 5.650,13.450,-0.8130 --seed 1000003 --deterministic --set laser.noise_stddev_m=0.02 --max-time 845
# nearest: finished, coverage 0.908 (bound 1.000)
gvdx explore --map plans/plan-0.yaml --method nearest --start 5.650,13.450,-0.8130 --seed 1000003 --deterministic --set laser.noise_stddev_m=0.02 --max-time 845
# greedy: finished, coverage 0.908 (bound 1.000)
gvdx explore --map plans/plan-0.yaml --method greedy --start 5.650,13.450,-0.8130 --seed 1000003 --deterministic --set laser.noise_stddev_m=0.02 --max-time 845
# rrt: finished, coverage 0.896 (bound 1.000)
gvdx explore --map plans/plan-0.yaml --method rrt --start 5.650,13.450,-0.8130 --seed 1000003 --deterministic --set laser.noise_stddev_m=0.02 --max-time 845
# mexplore: finished, coverage 0.899 (bound 1.000)
gvdx explore --map plans/plan-0.yaml --method mexplore --start 5.650,13.450,-0.8130 --seed 1000003 --deterministic --set laser.noise_stddev_m=0.02 --max-time 845
# greedy: timeout, coverage 0.847 (bound 1.000)
gvdx explore --map plans/plan-3.yaml --method greedy --start 4.650,1.250,-2.9637 --seed 1003030 --deterministic --set laser.noise_stddev_m=0 --max-time 1006
# rrt: timeout, coverage 0.942 (bound 1.000)
gvdx explore --map plans/plan-3.yaml --method rrt --start 4.650,1.250,-2.9637 --seed 1003030 --deterministic --set laser.noise_stddev_m=0 --max-time 1006
# gvd: finished, coverage 0.558 (bound 1.000)
gvdx explore --map plans/plan-3.yaml --method gvd --start 4.650,1.250,-2.9637 --seed 1003030 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1006
# nearest: finished, coverage 0.578 (bound 1.000)
gvdx explore --map plans/plan-3.yaml --method nearest --start 4.650,1.250,-2.9637 --seed 1003030 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1006
# greedy: timeout, coverage 0.577 (bound 1.000)
gvdx explore --map plans/plan-3.yaml --method greedy --start 4.650,1.250,-2.9637 --seed 1003030 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1006
# rrt: finished, coverage 0.559 (bound 1.000)
gvdx explore --map plans/plan-3.yaml --method rrt --start 4.650,1.250,-2.9637 --seed 1003030 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1006
# mexplore: finished, coverage 0.555 (bound 1.000)
gvdx explore --map plans/plan-3.yaml --method mexplore --start 4.650,1.250,-2.9637 --seed 1003030 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1006
# gvd: timeout, coverage 0.859 (bound 0.970)
gvdx explore --map plans/plan-6.yaml --method gvd --start 26.650,3.850,-2.0106 --seed 1006057 --deterministic --set laser.noise_stddev_m=0 --max-time 1806
# nearest: timeout, coverage 0.916 (bound 0.970)
gvdx explore --map plans/plan-6.yaml --method nearest --start 26.650,3.850,-2.0106 --seed 1006057 --deterministic --set laser.noise_stddev_m=0 --max-time 1806
# greedy: timeout, coverage 0.862 (bound 0.970)
gvdx explore --map plans/plan-6.yaml --method greedy --start 26.650,3.850,-2.0106 --seed 1006057 --deterministic --set laser.noise_stddev_m=0 --max-time 1806
# rrt: timeout, coverage 0.652 (bound 0.970)
gvdx explore --map plans/plan-6.yaml --method rrt --start 26.650,3.850,-2.0106 --seed 1006057 --deterministic --set laser.noise_stddev_m=0 --max-time 1806
# nearest: timeout, coverage 0.436 (bound 0.970)
gvdx explore --map plans/plan-6.yaml --method nearest --start 26.650,3.850,-2.0106 --seed 1006057 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1806
# greedy: timeout, coverage 0.434 (bound 0.970)
gvdx explore --map plans/plan-6.yaml --method greedy --start 26.650,3.850,-2.0106 --seed 1006057 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1806
# rrt: timeout, coverage 0.392 (bound 0.970)
gvdx explore --map plans/plan-6.yaml --method rrt --start 26.650,3.850,-2.0106 --seed 1006057 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1806
# mexplore: stuck, coverage 0.035 (bound 0.970)
gvdx explore --map plans/plan-6.yaml --method mexplore --start 26.650,3.850,-2.0106 --seed 1006057 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1806
# greedy: timeout, coverage 0.958 (bound 1.000)
gvdx explore --map plans/plan-7.yaml --method greedy --start 40.950,4.850,-0.0510 --seed 1007066 --deterministic --set laser.noise_stddev_m=0 --max-time 4011
# nearest: timeout, coverage 0.944 (bound 1.000)
gvdx explore --map plans/plan-7.yaml --method nearest --start 40.950,4.850,-0.0510 --seed 1007066 --deterministic --set laser.noise_stddev_m=0.02 --max-time 4011
# greedy: timeout, coverage 0.938 (bound 1.000)
gvdx explore --map plans/plan-7.yaml --method greedy --start 40.950,4.850,-0.0510 --seed 1007066 --deterministic --set laser.noise_stddev_m=0.02 --max-time 4011
# rrt: timeout, coverage 0.941 (bound 1.000)
gvdx explore --map plans/plan-7.yaml --method rrt --start 40.950,4.850,-0.0510 --seed 1007066 --deterministic --set laser.noise_stddev_m=0.02 --max-time 4011
# greedy: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-8.yaml --method greedy --start 31.950,1.650,0.4334 --seed 1008075 --deterministic --set laser.noise_stddev_m=0 --max-time 1499
# nearest: stuck, coverage 0.925 (bound 1.000)
gvdx explore --map plans/plan-8.yaml --method nearest --start 31.950,1.650,0.4334 --seed 1008075 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1499
# greedy: timeout, coverage 0.918 (bound 1.000)
gvdx explore --map plans/plan-8.yaml --method greedy --start 31.950,1.650,0.4334 --seed 1008075 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1499
# rrt: timeout, coverage 0.920 (bound 1.000)
gvdx explore --map plans/plan-8.yaml --method rrt --start 31.950,1.650,0.4334 --seed 1008075 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1499
# mexplore: stuck, coverage 0.594 (bound 1.000)
gvdx explore --map plans/plan-8.yaml --method mexplore --start 31.950,1.650,0.4334 --seed 1008075 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1499
# rrt: finished, coverage 0.984 (bound 1.000)
gvdx explore --map plans/plan-9.yaml --method rrt --start 12.950,22.750,2.4943 --seed 1009084 --deterministic --set laser.noise_stddev_m=0 --max-time 1689
# gvd: finished, coverage 0.481 (bound 1.000)
gvdx explore --map plans/plan-9.yaml --method gvd --start 12.950,22.750,2.4943 --seed 1009084 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1689
# nearest: finished, coverage 0.482 (bound 1.000)
gvdx explore --map plans/plan-9.yaml --method nearest --start 12.950,22.750,2.4943 --seed 1009084 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1689
# greedy: finished, coverage 0.482 (bound 1.000)
gvdx explore --map plans/plan-9.yaml --method greedy --start 12.950,22.750,2.4943 --seed 1009084 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1689
# rrt: finished, coverage 0.478 (bound 1.000)
gvdx explore --map plans/plan-9.yaml --method rrt --start 12.950,22.750,2.4943 --seed 1009084 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1689
# mexplore: stuck, coverage 0.458 (bound 1.000)
gvdx explore --map plans/plan-9.yaml --method mexplore --start 12.950,22.750,2.4943 --seed 1009084 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1689
# greedy: timeout, coverage 0.991 (bound 1.000)
gvdx explore --map plans/plan-10.yaml --method greedy --start 8.750,32.950,3.0150 --seed 1010093 --deterministic --set laser.noise_stddev_m=0 --max-time 2999
# rrt: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-10.yaml --method rrt --start 8.750,32.950,3.0150 --seed 1010093 --deterministic --set laser.noise_stddev_m=0 --max-time 2999
# mexplore: stuck, coverage 0.939 (bound 1.000)
gvdx explore --map plans/plan-10.yaml --method mexplore --start 8.750,32.950,3.0150 --seed 1010093 --deterministic --set laser.noise_stddev_m=0 --max-time 2999
# gvd: finished, coverage 0.088 (bound 1.000)
gvdx explore --map plans/plan-10.yaml --method gvd --start 8.750,32.950,3.0150 --seed 1010093 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2999
# nearest: finished, coverage 0.089 (bound 1.000)
gvdx explore --map plans/plan-10.yaml --method nearest --start 8.750,32.950,3.0150 --seed 1010093 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2999
# greedy: finished, coverage 0.088 (bound 1.000)
gvdx explore --map plans/plan-10.yaml --method greedy --start 8.750,32.950,3.0150 --seed 1010093 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2999
# rrt: finished, coverage 0.087 (bound 1.000)
gvdx explore --map plans/plan-10.yaml --method rrt --start 8.750,32.950,3.0150 --seed 1010093 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2999
# mexplore: finished, coverage 0.089 (bound 1.000)
gvdx explore --map plans/plan-10.yaml --method mexplore --start 8.750,32.950,3.0150 --seed 1010093 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2999
# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-11.yaml --method nearest --start 9.850,2.050,1.3235 --seed 1011102 --deterministic --set laser.noise_stddev_m=0 --max-time 1714
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-11.yaml --method greedy --start 9.850,2.050,1.3235 --seed 1011102 --deterministic --set laser.noise_stddev_m=0 --max-time 1714
# greedy: timeout, coverage 0.944 (bound 1.000)
gvdx explore --map plans/plan-11.yaml --method greedy --start 9.850,2.050,1.3235 --seed 1011102 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1714
# greedy: stuck, coverage 0.242 (bound 1.000)
gvdx explore --map plans/plan-14.yaml --method greedy --start 0.850,4.550,2.1492 --seed 1014129 --deterministic --set laser.noise_stddev_m=0.02 --max-time 804
# greedy: timeout, coverage 0.950 (bound 1.000)
gvdx explore --map plans/plan-15.yaml --method greedy --start 27.950,1.650,-0.0051 --seed 1015138 --deterministic --set laser.noise_stddev_m=0 --max-time 3505
# rrt: stuck, coverage 0.921 (bound 1.000)
gvdx explore --map plans/plan-15.yaml --method rrt --start 27.950,1.650,-0.0051 --seed 1015138 --deterministic --set laser.noise_stddev_m=0 --max-time 3505
# nearest: stuck, coverage 0.895 (bound 1.000)
gvdx explore --map plans/plan-15.yaml --method nearest --start 27.950,1.650,-0.0051 --seed 1015138 --deterministic --set laser.noise_stddev_m=0.02 --max-time 3505
# greedy: timeout, coverage 0.942 (bound 1.000)
gvdx explore --map plans/plan-15.yaml --method greedy --start 27.950,1.650,-0.0051 --seed 1015138 --deterministic --set laser.noise_stddev_m=0.02 --max-time 3505
# rrt: stuck, coverage 0.914 (bound 1.000)
gvdx explore --map plans/plan-15.yaml --method rrt --start 27.950,1.650,-0.0051 --seed 1015138 --deterministic --set laser.noise_stddev_m=0.02 --max-time 3505
# greedy: timeout, coverage 0.981 (bound 1.000)
gvdx explore --map plans/plan-16.yaml --method greedy --start 8.350,8.750,-0.8961 --seed 1016147 --deterministic --set laser.noise_stddev_m=0 --max-time 801
# greedy: timeout, coverage 0.884 (bound 1.000)
gvdx explore --map plans/plan-16.yaml --method greedy --start 8.350,8.750,-0.8961 --seed 1016147 --deterministic --set laser.noise_stddev_m=0.02 --max-time 801
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-17.yaml --method greedy --start 6.750,7.250,1.0326 --seed 1017156 --deterministic --set laser.noise_stddev_m=0 --max-time 2986
# gvd: stuck, coverage 0.861 (bound 1.000)
gvdx explore --map plans/plan-17.yaml --method gvd --start 6.750,7.250,1.0326 --seed 1017156 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2986
# greedy: timeout, coverage 0.950 (bound 1.000)
gvdx explore --map plans/plan-17.yaml --method greedy --start 6.750,7.250,1.0326 --seed 1017156 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2986
# gvd: timeout, coverage 0.937 (bound 1.000)
gvdx explore --map plans/plan-18.yaml --method gvd --start 8.650,15.550,-1.5182 --seed 1018165 --deterministic --set laser.noise_stddev_m=0 --max-time 1108
# nearest: timeout, coverage 0.923 (bound 1.000)
gvdx explore --map plans/plan-18.yaml --method nearest --start 8.650,15.550,-1.5182 --seed 1018165 --deterministic --set laser.noise_stddev_m=0 --max-time 1108
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-18.yaml --method greedy --start 8.650,15.550,-1.5182 --seed 1018165 --deterministic --set laser.noise_stddev_m=0 --max-time 1108
# rrt: finished, coverage 0.612 (bound 1.000)
gvdx explore --map plans/plan-18.yaml --method rrt --start 8.650,15.550,-1.5182 --seed 1018165 --deterministic --set laser.noise_stddev_m=0 --max-time 1108
# gvd: timeout, coverage 0.914 (bound 1.000)
gvdx explore --map plans/plan-18.yaml --method gvd --start 8.650,15.550,-1.5182 --seed 1018165 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1108
# nearest: timeout, coverage 0.848 (bound 1.000)
gvdx explore --map plans/plan-18.yaml --method nearest --start 8.650,15.550,-1.5182 --seed 1018165 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1108
# greedy: stuck, coverage 0.797 (bound 1.000)
gvdx explore --map plans/plan-18.yaml --method greedy --start 8.650,15.550,-1.5182 --seed 1018165 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1108
# rrt: finished, coverage 0.504 (bound 1.000)
gvdx explore --map plans/plan-18.yaml --method rrt --start 8.650,15.550,-1.5182 --seed 1018165 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1108
# gvd: timeout, coverage 0.980 (bound 1.000)
gvdx explore --map plans/plan-19.yaml --method gvd --start 10.750,23.750,-0.9670 --seed 1019174 --deterministic --set laser.noise_stddev_m=0 --max-time 1509
# nearest: timeout, coverage 0.828 (bound 1.000)
gvdx explore --map plans/plan-19.yaml --method nearest --start 10.750,23.750,-0.9670 --seed 1019174 --deterministic --set laser.noise_stddev_m=0 --max-time 1509
# greedy: timeout, coverage 0.961 (bound 1.000)
gvdx explore --map plans/plan-19.yaml --method greedy --start 10.750,23.750,-0.9670 --seed 1019174 --deterministic --set laser.noise_stddev_m=0 --max-time 1509
# rrt: timeout, coverage 0.917 (bound 1.000)
gvdx explore --map plans/plan-19.yaml --method rrt --start 10.750,23.750,-0.9670 --seed 1019174 --deterministic --set laser.noise_stddev_m=0 --max-time 1509
# gvd: timeout, coverage 0.916 (bound 1.000)
gvdx explore --map plans/plan-19.yaml --method gvd --start 10.750,23.750,-0.9670 --seed 1019174 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1509
# nearest: timeout, coverage 0.855 (bound 1.000)
gvdx explore --map plans/plan-19.yaml --method nearest --start 10.750,23.750,-0.9670 --seed 1019174 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1509
# greedy: timeout, coverage 0.840 (bound 1.000)
gvdx explore --map plans/plan-19.yaml --method greedy --start 10.750,23.750,-0.9670 --seed 1019174 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1509
# rrt: timeout, coverage 0.817 (bound 1.000)
gvdx explore --map plans/plan-19.yaml --method rrt --start 10.750,23.750,-0.9670 --seed 1019174 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1509
# nearest: timeout, coverage 0.842 (bound 1.000)
gvdx explore --map plans/plan-20.yaml --method nearest --start 11.750,3.950,0.5476 --seed 1020183 --deterministic --set laser.noise_stddev_m=0 --max-time 1978
# greedy: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-20.yaml --method greedy --start 11.750,3.950,0.5476 --seed 1020183 --deterministic --set laser.noise_stddev_m=0 --max-time 1978
# rrt: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-20.yaml --method rrt --start 11.750,3.950,0.5476 --seed 1020183 --deterministic --set laser.noise_stddev_m=0 --max-time 1978
# nearest: stuck, coverage 0.551 (bound 1.000)
gvdx explore --map plans/plan-20.yaml --method nearest --start 11.750,3.950,0.5476 --seed 1020183 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1978
# greedy: stuck, coverage 0.578 (bound 1.000)
gvdx explore --map plans/plan-20.yaml --method greedy --start 11.750,3.950,0.5476 --seed 1020183 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1978
# rrt: timeout, coverage 0.940 (bound 1.000)
gvdx explore --map plans/plan-20.yaml --method rrt --start 11.750,3.950,0.5476 --seed 1020183 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1978
# mexplore: stuck, coverage 0.763 (bound 1.000)
gvdx explore --map plans/plan-20.yaml --method mexplore --start 11.750,3.950,0.5476 --seed 1020183 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1978
# greedy: timeout, coverage 0.997 (bound 1.000)
gvdx explore --map plans/plan-22.yaml --method greedy --start 7.250,6.050,1.2808 --seed 1022201 --deterministic --set laser.noise_stddev_m=0 --max-time 1180
# greedy: timeout, coverage 0.924 (bound 1.000)
gvdx explore --map plans/plan-22.yaml --method greedy --start 7.250,6.050,1.2808 --seed 1022201 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1180
# rrt: timeout, coverage 0.925 (bound 1.000)
gvdx explore --map plans/plan-22.yaml --method rrt --start 7.250,6.050,1.2808 --seed 1022201 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1180
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-23.yaml --method greedy --start 14.950,27.950,2.0194 --seed 1023210 --deterministic --set laser.noise_stddev_m=0 --max-time 2661
# greedy: timeout, coverage 0.945 (bound 1.000)
gvdx explore --map plans/plan-23.yaml --method greedy --start 14.950,27.950,2.0194 --seed 1023210 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2661
# mexplore: stuck, coverage 0.504 (bound 1.000)
gvdx explore --map plans/plan-23.yaml --method mexplore --start 14.950,27.950,2.0194 --seed 1023210 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2661
# gvd: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-24.yaml --method gvd --start 1.350,20.650,2.4314 --seed 1024219 --deterministic --set laser.noise_stddev_m=0 --max-time 1896
# nearest: timeout, coverage 0.940 (bound 1.000)
gvdx explore --map plans/plan-24.yaml --method nearest --start 1.350,20.650,2.4314 --seed 1024219 --deterministic --set laser.noise_stddev_m=0 --max-time 1896
# greedy: timeout, coverage 0.579 (bound 1.000)
gvdx explore --map plans/plan-24.yaml --method greedy --start 1.350,20.650,2.4314 --seed 1024219 --deterministic --set laser.noise_stddev_m=0 --max-time 1896
# rrt: finished, coverage 0.505 (bound 1.000)
gvdx explore --map plans/plan-24.yaml --method rrt --start 1.350,20.650,2.4314 --seed 1024219 --deterministic --set laser.noise_stddev_m=0 --max-time 1896
# mexplore: stuck, coverage 0.404 (bound 1.000)
gvdx explore --map plans/plan-24.yaml --method mexplore --start 1.350,20.650,2.4314 --seed 1024219 --deterministic --set laser.noise_stddev_m=0 --max-time 1896
# gvd: timeout, coverage 0.713 (bound 1.000)
gvdx explore --map plans/plan-24.yaml --method gvd --start 1.350,20.650,2.4314 --seed 1024219 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1896
# nearest: timeout, coverage 0.398 (bound 1.000)
gvdx explore --map plans/plan-24.yaml --method nearest --start 1.350,20.650,2.4314 --seed 1024219 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1896
# greedy: stuck, coverage 0.682 (bound 1.000)
gvdx explore --map plans/plan-24.yaml --method greedy --start 1.350,20.650,2.4314 --seed 1024219 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1896
# rrt: timeout, coverage 0.614 (bound 1.000)
gvdx explore --map plans/plan-24.yaml --method rrt --start 1.350,20.650,2.4314 --seed 1024219 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1896
# mexplore: timeout, coverage 0.771 (bound 1.000)
gvdx explore --map plans/plan-24.yaml --method mexplore --start 1.350,20.650,2.4314 --seed 1024219 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1896
# rrt: finished, coverage 0.866 (bound 1.000)
gvdx explore --map plans/plan-25.yaml --method rrt --start 2.250,10.250,-0.2470 --seed 1025228 --deterministic --set laser.noise_stddev_m=0 --max-time 1041
# rrt: finished, coverage 0.767 (bound 1.000)
gvdx explore --map plans/plan-25.yaml --method rrt --start 2.250,10.250,-0.2470 --seed 1025228 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1041
# greedy: stuck, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-26.yaml --method greedy --start 14.650,15.450,0.1520 --seed 1026237 --deterministic --set laser.noise_stddev_m=0 --max-time 3804
# nearest: stuck, coverage 0.985 (bound 1.000)
gvdx explore --map plans/plan-26.yaml --method nearest --start 14.650,15.450,0.1520 --seed 1026237 --deterministic --set laser.noise_stddev_m=0.02 --max-time 3804
# greedy: stuck, coverage 0.984 (bound 1.000)
gvdx explore --map plans/plan-26.yaml --method greedy --start 14.650,15.450,0.1520 --seed 1026237 --deterministic --set laser.noise_stddev_m=0.02 --max-time 3804
# greedy: timeout, coverage 0.982 (bound 1.000)
gvdx explore --map plans/plan-27.yaml --method greedy --start 16.650,27.850,2.7533 --seed 1027246 --deterministic --set laser.noise_stddev_m=0 --max-time 2357
# rrt: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-27.yaml --method rrt --start 16.650,27.850,2.7533 --seed 1027246 --deterministic --set laser.noise_stddev_m=0 --max-time 2357
# mexplore: stuck, coverage 0.553 (bound 1.000)
gvdx explore --map plans/plan-27.yaml --method mexplore --start 16.650,27.850,2.7533 --seed 1027246 --deterministic --set laser.noise_stddev_m=0 --max-time 2357
# nearest: timeout, coverage 0.933 (bound 1.000)
gvdx explore --map plans/plan-27.yaml --method nearest --start 16.650,27.850,2.7533 --seed 1027246 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2357
# greedy: timeout, coverage 0.833 (bound 1.000)
gvdx explore --map plans/plan-27.yaml --method greedy --start 16.650,27.850,2.7533 --seed 1027246 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2357
# rrt: timeout, coverage 0.930 (bound 1.000)
gvdx explore --map plans/plan-27.yaml --method rrt --start 16.650,27.850,2.7533 --seed 1027246 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2357
# gvd: stuck, coverage 0.889 (bound 0.911)
gvdx explore --map plans/plan-29.yaml --method gvd --start 0.550,13.550,-1.1872 --seed 1029264 --deterministic --set laser.noise_stddev_m=0 --max-time 4226
# nearest: timeout, coverage 0.883 (bound 0.911)
gvdx explore --map plans/plan-29.yaml --method nearest --start 0.550,13.550,-1.1872 --seed 1029264 --deterministic --set laser.noise_stddev_m=0 --max-time 4226
# greedy: timeout, coverage 0.744 (bound 0.911)
gvdx explore --map plans/plan-29.yaml --method greedy --start 0.550,13.550,-1.1872 --seed 1029264 --deterministic --set laser.noise_stddev_m=0 --max-time 4226
# rrt: timeout, coverage 0.570 (bound 0.911)
gvdx explore --map plans/plan-29.yaml --method rrt --start 0.550,13.550,-1.1872 --seed 1029264 --deterministic --set laser.noise_stddev_m=0 --max-time 4226
# mexplore: stuck, coverage 0.367 (bound 0.911)
gvdx explore --map plans/plan-29.yaml --method mexplore --start 0.550,13.550,-1.1872 --seed 1029264 --deterministic --set laser.noise_stddev_m=0 --max-time 4226
# gvd: stuck, coverage 0.249 (bound 0.911)
gvdx explore --map plans/plan-29.yaml --method gvd --start 0.550,13.550,-1.1872 --seed 1029264 --deterministic --set laser.noise_stddev_m=0.02 --max-time 4226
# nearest: stuck, coverage 0.264 (bound 0.911)
gvdx explore --map plans/plan-29.yaml --method nearest --start 0.550,13.550,-1.1872 --seed 1029264 --deterministic --set laser.noise_stddev_m=0.02 --max-time 4226
# greedy: stuck, coverage 0.254 (bound 0.911)
gvdx explore --map plans/plan-29.yaml --method greedy --start 0.550,13.550,-1.1872 --seed 1029264 --deterministic --set laser.noise_stddev_m=0.02 --max-time 4226
# rrt: stuck, coverage 0.264 (bound 0.911)
gvdx explore --map plans/plan-29.yaml --method rrt --start 0.550,13.550,-1.1872 --seed 1029264 --deterministic --set laser.noise_stddev_m=0.02 --max-time 4226
# mexplore: stuck, coverage 0.199 (bound 0.911)
gvdx explore --map plans/plan-29.yaml --method mexplore --start 0.550,13.550,-1.1872 --seed 1029264 --deterministic --set laser.noise_stddev_m=0.02 --max-time 4226
# greedy: stuck, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-31.yaml --method greedy --start 53.250,34.550,-2.8512 --seed 1031282 --deterministic --set laser.noise_stddev_m=0 --max-time 5445
# greedy: stuck, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-33.yaml --method greedy --start 16.050,8.850,2.4805 --seed 1033300 --deterministic --set laser.noise_stddev_m=0 --max-time 2175
# greedy: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-34.yaml --method greedy --start 46.650,18.650,-0.1037 --seed 1034309 --deterministic --set laser.noise_stddev_m=0 --max-time 4623
# nearest: stuck, coverage 0.556 (bound 1.000)
gvdx explore --map plans/plan-34.yaml --method nearest --start 46.650,18.650,-0.1037 --seed 1034309 --deterministic --set laser.noise_stddev_m=0.02 --max-time 4623
# greedy: timeout, coverage 0.955 (bound 1.000)
gvdx explore --map plans/plan-34.yaml --method greedy --start 46.650,18.650,-0.1037 --seed 1034309 --deterministic --set laser.noise_stddev_m=0.02 --max-time 4623
# nearest: finished, coverage 0.838 (bound 1.000)
gvdx explore --map plans/plan-35.yaml --method nearest --start 5.050,8.550,-2.4121 --seed 1035318 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1316
# rrt: finished, coverage 0.114 (bound 1.000)
gvdx explore --map plans/plan-35.yaml --method rrt --start 5.050,8.550,-2.4121 --seed 1035318 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1316
# greedy: timeout, coverage 0.660 (bound 1.000)
gvdx explore --map plans/plan-37.yaml --method greedy --start 11.150,12.650,1.3264 --seed 1037336 --deterministic --set laser.noise_stddev_m=0 --max-time 1138
# rrt: timeout, coverage 0.618 (bound 1.000)
gvdx explore --map plans/plan-37.yaml --method rrt --start 11.150,12.650,1.3264 --seed 1037336 --deterministic --set laser.noise_stddev_m=0 --max-time 1138
# gvd: finished, coverage 0.858 (bound 1.000)
gvdx explore --map plans/plan-37.yaml --method gvd --start 11.150,12.650,1.3264 --seed 1037336 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1138
# nearest: finished, coverage 0.861 (bound 1.000)
gvdx explore --map plans/plan-37.yaml --method nearest --start 11.150,12.650,1.3264 --seed 1037336 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1138
# greedy: timeout, coverage 0.562 (bound 1.000)
gvdx explore --map plans/plan-37.yaml --method greedy --start 11.150,12.650,1.3264 --seed 1037336 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1138
# rrt: timeout, coverage 0.562 (bound 1.000)
gvdx explore --map plans/plan-37.yaml --method rrt --start 11.150,12.650,1.3264 --seed 1037336 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1138
# mexplore: finished, coverage 0.864 (bound 1.000)
gvdx explore --map plans/plan-37.yaml --method mexplore --start 11.150,12.650,1.3264 --seed 1037336 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1138
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-38.yaml --method greedy --start 8.450,1.250,-1.4759 --seed 1038345 --deterministic --set laser.noise_stddev_m=0 --max-time 1515
# greedy: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-39.yaml --method greedy --start 15.950,44.450,-1.4300 --seed 1039354 --deterministic --set laser.noise_stddev_m=0 --max-time 2703
# greedy: timeout, coverage 0.921 (bound 1.000)
gvdx explore --map plans/plan-39.yaml --method greedy --start 15.950,44.450,-1.4300 --seed 1039354 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2703
# gvd: finished, coverage 0.984 (bound 0.999)
gvdx explore --map plans/plan-41.yaml --method gvd --start 14.050,14.350,2.2259 --seed 1041372 --deterministic --set laser.noise_stddev_m=0 --max-time 1209
# mexplore: finished, coverage 0.984 (bound 0.999)
gvdx explore --map plans/plan-41.yaml --method mexplore --start 14.050,14.350,2.2259 --seed 1041372 --deterministic --set laser.noise_stddev_m=0 --max-time 1209
# gvd: finished, coverage 0.825 (bound 0.999)
gvdx explore --map plans/plan-41.yaml --method gvd --start 14.050,14.350,2.2259 --seed 1041372 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1209
# rrt: finished, coverage 0.681 (bound 0.999)
gvdx explore --map plans/plan-41.yaml --method rrt --start 14.050,14.350,2.2259 --seed 1041372 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1209
# mexplore: finished, coverage 0.819 (bound 0.999)
gvdx explore --map plans/plan-41.yaml --method mexplore --start 14.050,14.350,2.2259 --seed 1041372 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1209
# greedy: timeout, coverage 0.803 (bound 0.837)
gvdx explore --map plans/plan-43.yaml --method greedy --start 10.050,3.850,1.0499 --seed 1043390 --deterministic --set laser.noise_stddev_m=0 --max-time 844
# rrt: stuck, coverage 0.788 (bound 0.837)
gvdx explore --map plans/plan-43.yaml --method rrt --start 10.050,3.850,1.0499 --seed 1043390 --deterministic --set laser.noise_stddev_m=0 --max-time 844
# greedy: timeout, coverage 0.964 (bound 1.000)
gvdx explore --map plans/plan-45.yaml --method greedy --start 2.350,1.350,0.3564 --seed 1045408 --deterministic --set laser.noise_stddev_m=0 --max-time 860
# rrt: timeout, coverage 0.937 (bound 1.000)
gvdx explore --map plans/plan-45.yaml --method rrt --start 2.350,1.350,0.3564 --seed 1045408 --deterministic --set laser.noise_stddev_m=0 --max-time 860
# rrt: timeout, coverage 0.837 (bound 1.000)
gvdx explore --map plans/plan-45.yaml --method rrt --start 2.350,1.350,0.3564 --seed 1045408 --deterministic --set laser.noise_stddev_m=0.02 --max-time 860
# gvd: stuck, coverage 0.104 (bound 1.000)
gvdx explore --map plans/plan-47.yaml --method gvd --start 19.150,27.750,-0.6430 --seed 1047426 --deterministic --set laser.noise_stddev_m=0 --max-time 2349
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-47.yaml --method greedy --start 19.150,27.750,-0.6430 --seed 1047426 --deterministic --set laser.noise_stddev_m=0 --max-time 2349
# greedy: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-48.yaml --method greedy --start 6.350,4.750,-2.8525 --seed 1048435 --deterministic --set laser.noise_stddev_m=0 --max-time 1800
# greedy: timeout, coverage 0.950 (bound 1.000)
gvdx explore --map plans/plan-48.yaml --method greedy --start 6.350,4.750,-2.8525 --seed 1048435 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1800
# greedy: timeout, coverage 0.947 (bound 1.000)
gvdx explore --map plans/plan-49.yaml --method greedy --start 0.950,13.850,-1.6824 --seed 1049444 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1441
# greedy: timeout, coverage 0.962 (bound 1.000)
gvdx explore --map plans/plan-51.yaml --method greedy --start 27.550,31.750,-1.0536 --seed 1051462 --deterministic --set laser.noise_stddev_m=0 --max-time 2946
# rrt: timeout, coverage 0.858 (bound 1.000)
gvdx explore --map plans/plan-51.yaml --method rrt --start 27.550,31.750,-1.0536 --seed 1051462 --deterministic --set laser.noise_stddev_m=0 --max-time 2946
# mexplore: stuck, coverage 0.617 (bound 1.000)
gvdx explore --map plans/plan-51.yaml --method mexplore --start 27.550,31.750,-1.0536 --seed 1051462 --deterministic --set laser.noise_stddev_m=0 --max-time 2946
# gvd: finished, coverage 0.862 (bound 1.000)
gvdx explore --map plans/plan-51.yaml --method gvd --start 27.550,31.750,-1.0536 --seed 1051462 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2946
# nearest: timeout, coverage 0.871 (bound 1.000)
gvdx explore --map plans/plan-51.yaml --method nearest --start 27.550,31.750,-1.0536 --seed 1051462 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2946
# greedy: stuck, coverage 0.839 (bound 1.000)
gvdx explore --map plans/plan-51.yaml --method greedy --start 27.550,31.750,-1.0536 --seed 1051462 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2946
# rrt: timeout, coverage 0.799 (bound 1.000)
gvdx explore --map plans/plan-51.yaml --method rrt --start 27.550,31.750,-1.0536 --seed 1051462 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2946
# mexplore: stuck, coverage 0.835 (bound 1.000)
gvdx explore --map plans/plan-51.yaml --method mexplore --start 27.550,31.750,-1.0536 --seed 1051462 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2946
# greedy: timeout, coverage 0.967 (bound 1.000)
gvdx explore --map plans/plan-52.yaml --method greedy --start 12.950,45.250,1.4285 --seed 1052471 --deterministic --set laser.noise_stddev_m=0 --max-time 3184
# mexplore: stuck, coverage 0.937 (bound 1.000)
gvdx explore --map plans/plan-52.yaml --method mexplore --start 12.950,45.250,1.4285 --seed 1052471 --deterministic --set laser.noise_stddev_m=0 --max-time 3184
# nearest: timeout, coverage 0.947 (bound 1.000)
gvdx explore --map plans/plan-52.yaml --method nearest --start 12.950,45.250,1.4285 --seed 1052471 --deterministic --set laser.noise_stddev_m=0.02 --max-time 3184
# greedy: timeout, coverage 0.850 (bound 1.000)
gvdx explore --map plans/plan-52.yaml --method greedy --start 12.950,45.250,1.4285 --seed 1052471 --deterministic --set laser.noise_stddev_m=0.02 --max-time 3184
# rrt: timeout, coverage 0.946 (bound 1.000)
gvdx explore --map plans/plan-52.yaml --method rrt --start 12.950,45.250,1.4285 --seed 1052471 --deterministic --set laser.noise_stddev_m=0.02 --max-time 3184
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-55.yaml --method greedy --start 16.850,12.450,-0.3977 --seed 1055498 --deterministic --set laser.noise_stddev_m=0 --max-time 1192
# gvd: timeout, coverage 0.862 (bound 0.888)
gvdx explore --map plans/plan-56.yaml --method gvd --start 5.050,18.650,0.4147 --seed 1056507 --deterministic --set laser.noise_stddev_m=0 --max-time 1072
# nearest: timeout, coverage 0.836 (bound 0.888)
gvdx explore --map plans/plan-56.yaml --method nearest --start 5.050,18.650,0.4147 --seed 1056507 --deterministic --set laser.noise_stddev_m=0 --max-time 1072
# greedy: timeout, coverage 0.484 (bound 0.888)
gvdx explore --map plans/plan-56.yaml --method greedy --start 5.050,18.650,0.4147 --seed 1056507 --deterministic --set laser.noise_stddev_m=0 --max-time 1072
# rrt: timeout, coverage 0.602 (bound 0.888)
gvdx explore --map plans/plan-56.yaml --method rrt --start 5.050,18.650,0.4147 --seed 1056507 --deterministic --set laser.noise_stddev_m=0 --max-time 1072
# mexplore: timeout, coverage 0.876 (bound 0.888)
gvdx explore --map plans/plan-56.yaml --method mexplore --start 5.050,18.650,0.4147 --seed 1056507 --deterministic --set laser.noise_stddev_m=0 --max-time 1072
# rrt: stuck, coverage 0.079 (bound 0.888)
gvdx explore --map plans/plan-56.yaml --method rrt --start 5.050,18.650,0.4147 --seed 1056507 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1072
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-57.yaml --method greedy --start 10.050,1.750,1.4518 --seed 1057516 --deterministic --set laser.noise_stddev_m=0 --max-time 843
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-58.yaml --method greedy --start 8.750,20.950,0.9920 --seed 1058525 --deterministic --set laser.noise_stddev_m=0 --max-time 2446
# greedy: timeout, coverage 0.945 (bound 1.000)
gvdx explore --map plans/plan-58.yaml --method greedy --start 8.750,20.950,0.9920 --seed 1058525 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2446
# rrt: timeout, coverage 0.944 (bound 1.000)
gvdx explore --map plans/plan-58.yaml --method rrt --start 8.750,20.950,0.9920 --seed 1058525 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2446
# greedy: timeout, coverage 0.998 (bound 1.000)
gvdx explore --map plans/plan-59.yaml --method greedy --start 4.950,22.350,3.0875 --seed 1059534 --deterministic --set laser.noise_stddev_m=0 --max-time 2100
# rrt: timeout, coverage 0.971 (bound 1.000)
gvdx explore --map plans/plan-59.yaml --method rrt --start 4.950,22.350,3.0875 --seed 1059534 --deterministic --set laser.noise_stddev_m=0 --max-time 2100
# mexplore: stuck, coverage 0.741 (bound 1.000)
gvdx explore --map plans/plan-59.yaml --method mexplore --start 4.950,22.350,3.0875 --seed 1059534 --deterministic --set laser.noise_stddev_m=0 --max-time 2100
# nearest: timeout, coverage 0.945 (bound 1.000)
gvdx explore --map plans/plan-59.yaml --method nearest --start 4.950,22.350,3.0875 --seed 1059534 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2100
# greedy: timeout, coverage 0.943 (bound 1.000)
gvdx explore --map plans/plan-59.yaml --method greedy --start 4.950,22.350,3.0875 --seed 1059534 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2100
# rrt: timeout, coverage 0.844 (bound 1.000)
gvdx explore --map plans/plan-59.yaml --method rrt --start 4.950,22.350,3.0875 --seed 1059534 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2100
# mexplore: stuck, coverage 0.705 (bound 1.000)
gvdx explore --map plans/plan-59.yaml --method mexplore --start 4.950,22.350,3.0875 --seed 1059534 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2100
# greedy: timeout, coverage 0.893 (bound 1.000)
gvdx explore --map plans/plan-60.yaml --method greedy --start 9.650,8.350,2.0053 --seed 1060543 --deterministic --set laser.noise_stddev_m=0.02 --max-time 900
# gvd: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-62.yaml --method gvd --start 29.750,6.950,0.8876 --seed 1062561 --deterministic --set laser.noise_stddev_m=0 --max-time 2769
# greedy: timeout, coverage 0.867 (bound 1.000)
gvdx explore --map plans/plan-62.yaml --method greedy --start 29.750,6.950,0.8876 --seed 1062561 --deterministic --set laser.noise_stddev_m=0 --max-time 2769
# rrt: timeout, coverage 0.898 (bound 1.000)
gvdx explore --map plans/plan-62.yaml --method rrt --start 29.750,6.950,0.8876 --seed 1062561 --deterministic --set laser.noise_stddev_m=0 --max-time 2769
# mexplore: stuck, coverage 0.500 (bound 1.000)
gvdx explore --map plans/plan-62.yaml --method mexplore --start 29.750,6.950,0.8876 --seed 1062561 --deterministic --set laser.noise_stddev_m=0 --max-time 2769
# gvd: finished, coverage 0.626 (bound 1.000)
gvdx explore --map plans/plan-62.yaml --method gvd --start 29.750,6.950,0.8876 --seed 1062561 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2769
# nearest: finished, coverage 0.628 (bound 1.000)
gvdx explore --map plans/plan-62.yaml --method nearest --start 29.750,6.950,0.8876 --seed 1062561 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2769
# greedy: timeout, coverage 0.623 (bound 1.000)
gvdx explore --map plans/plan-62.yaml --method greedy --start 29.750,6.950,0.8876 --seed 1062561 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2769
# rrt: stuck, coverage 0.531 (bound 1.000)
gvdx explore --map plans/plan-62.yaml --method rrt --start 29.750,6.950,0.8876 --seed 1062561 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2769
# mexplore: stuck, coverage 0.343 (bound 1.000)
gvdx explore --map plans/plan-62.yaml --method mexplore --start 29.750,6.950,0.8876 --seed 1062561 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2769
# greedy: timeout, coverage 0.935 (bound 0.955)
gvdx explore --map plans/plan-63.yaml --method greedy --start 57.750,3.550,2.4453 --seed 1063570 --deterministic --set laser.noise_stddev_m=0 --max-time 3867
# rrt: timeout, coverage 0.922 (bound 0.955)
gvdx explore --map plans/plan-63.yaml --method rrt --start 57.750,3.550,2.4453 --seed 1063570 --deterministic --set laser.noise_stddev_m=0 --max-time 3867
# rrt: finished, coverage 0.743 (bound 1.000)
gvdx explore --map plans/plan-64.yaml --method rrt --start 7.250,10.750,1.5749 --seed 1064579 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1230
# gvd: stuck, coverage 0.777 (bound 0.999)
gvdx explore --map plans/plan-65.yaml --method gvd --start 10.450,55.650,-2.9787 --seed 1065588 --deterministic --set laser.noise_stddev_m=0 --max-time 3764
# nearest: stuck, coverage 0.497 (bound 0.999)
gvdx explore --map plans/plan-65.yaml --method nearest --start 10.450,55.650,-2.9787 --seed 1065588 --deterministic --set laser.noise_stddev_m=0 --max-time 3764
# greedy: timeout, coverage 0.692 (bound 0.999)
gvdx explore --map plans/plan-65.yaml --method greedy --start 10.450,55.650,-2.9787 --seed 1065588 --deterministic --set laser.noise_stddev_m=0 --max-time 3764
# rrt: timeout, coverage 0.614 (bound 0.999)
gvdx explore --map plans/plan-65.yaml --method rrt --start 10.450,55.650,-2.9787 --seed 1065588 --deterministic --set laser.noise_stddev_m=0 --max-time 3764
# mexplore: stuck, coverage 0.576 (bound 0.999)
gvdx explore --map plans/plan-65.yaml --method mexplore --start 10.450,55.650,-2.9787 --seed 1065588 --deterministic --set laser.noise_stddev_m=0 --max-time 3764
# gvd: timeout, coverage 0.899 (bound 0.999)
gvdx explore --map plans/plan-65.yaml --method gvd --start 10.450,55.650,-2.9787 --seed 1065588 --deterministic --set laser.noise_stddev_m=0.02 --max-time 3764
# nearest: stuck, coverage 0.536 (bound 0.999)
gvdx explore --map plans/plan-65.yaml --method nearest --start 10.450,55.650,-2.9787 --seed 1065588 --deterministic --set laser.noise_stddev_m=0.02 --max-time 3764
# greedy: stuck, coverage 0.653 (bound 0.999)
gvdx explore --map plans/plan-65.yaml --method greedy --start 10.450,55.650,-2.9787 --seed 1065588 --deterministic --set laser.noise_stddev_m=0.02 --max-time 3764
# rrt: timeout, coverage 0.577 (bound 0.999)
gvdx explore --map plans/plan-65.yaml --method rrt --start 10.450,55.650,-2.9787 --seed 1065588 --deterministic --set laser.noise_stddev_m=0.02 --max-time 3764
# mexplore: stuck, coverage 0.493 (bound 0.999)
gvdx explore --map plans/plan-65.yaml --method mexplore --start 10.450,55.650,-2.9787 --seed 1065588 --deterministic --set laser.noise_stddev_m=0.02 --max-time 3764
# greedy: timeout, coverage 0.996 (bound 1.000)
gvdx explore --map plans/plan-69.yaml --method greedy --start 3.650,27.350,-2.5492 --seed 1069624 --deterministic --set laser.noise_stddev_m=0 --max-time 3161
# gvd: timeout, coverage 0.938 (bound 1.000)
gvdx explore --map plans/plan-69.yaml --method gvd --start 3.650,27.350,-2.5492 --seed 1069624 --deterministic --set laser.noise_stddev_m=0.02 --max-time 3161
# greedy: timeout, coverage 0.928 (bound 1.000)
gvdx explore --map plans/plan-69.yaml --method greedy --start 3.650,27.350,-2.5492 --seed 1069624 --deterministic --set laser.noise_stddev_m=0.02 --max-time 3161
# rrt: timeout, coverage 0.937 (bound 1.000)
gvdx explore --map plans/plan-69.yaml --method rrt --start 3.650,27.350,-2.5492 --seed 1069624 --deterministic --set laser.noise_stddev_m=0.02 --max-time 3161
# mexplore: stuck, coverage 0.923 (bound 1.000)
gvdx explore --map plans/plan-69.yaml --method mexplore --start 3.650,27.350,-2.5492 --seed 1069624 --deterministic --set laser.noise_stddev_m=0.02 --max-time 3161
# greedy: timeout, coverage 0.997 (bound 1.000)
gvdx explore --map plans/plan-73.yaml --method greedy --start 34.850,25.550,-2.1365 --seed 1073660 --deterministic --set laser.noise_stddev_m=0 --max-time 2567
# nearest: stuck, coverage 0.947 (bound 1.000)
gvdx explore --map plans/plan-73.yaml --method nearest --start 34.850,25.550,-2.1365 --seed 1073660 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2567
# greedy: timeout, coverage 0.921 (bound 1.000)
gvdx explore --map plans/plan-73.yaml --method greedy --start 34.850,25.550,-2.1365 --seed 1073660 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2567
# greedy: timeout, coverage 0.996 (bound 1.000)
gvdx explore --map plans/plan-75.yaml --method greedy --start 23.750,32.650,0.1944 --seed 1075678 --deterministic --set laser.noise_stddev_m=0 --max-time 2508
# gvd: finished, coverage 0.910 (bound 1.000)
gvdx explore --map plans/plan-75.yaml --method gvd --start 23.750,32.650,0.1944 --seed 1075678 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2508
# nearest: finished, coverage 0.913 (bound 1.000)
gvdx explore --map plans/plan-75.yaml --method nearest --start 23.750,32.650,0.1944 --seed 1075678 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2508
# greedy: finished, coverage 0.914 (bound 1.000)
gvdx explore --map plans/plan-75.yaml --method greedy --start 23.750,32.650,0.1944 --seed 1075678 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2508
# rrt: finished, coverage 0.912 (bound 1.000)
gvdx explore --map plans/plan-75.yaml --method rrt --start 23.750,32.650,0.1944 --seed 1075678 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2508
# mexplore: finished, coverage 0.913 (bound 1.000)
gvdx explore --map plans/plan-75.yaml --method mexplore --start 23.750,32.650,0.1944 --seed 1075678 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2508
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-76.yaml --method greedy --start 9.150,6.650,-1.8553 --seed 1076687 --deterministic --set laser.noise_stddev_m=0 --max-time 1482
# mexplore: finished, coverage 0.612 (bound 1.000)
gvdx explore --map plans/plan-77.yaml --method mexplore --start 8.850,7.550,-1.8790 --seed 1077696 --deterministic --set laser.noise_stddev_m=0.02 --max-time 788
# nearest: stuck, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-79.yaml --method nearest --start 19.350,4.350,-2.7882 --seed 1079714 --deterministic --set laser.noise_stddev_m=0 --max-time 2359
# greedy: timeout, coverage 0.990 (bound 1.000)
gvdx explore --map plans/plan-79.yaml --method greedy --start 19.350,4.350,-2.7882 --seed 1079714 --deterministic --set laser.noise_stddev_m=0 --max-time 2359
# rrt: finished, coverage 0.969 (bound 1.000)
gvdx explore --map plans/plan-79.yaml --method rrt --start 19.350,4.350,-2.7882 --seed 1079714 --deterministic --set laser.noise_stddev_m=0 --max-time 2359
# nearest: stuck, coverage 0.884 (bound 1.000)
gvdx explore --map plans/plan-79.yaml --method nearest --start 19.350,4.350,-2.7882 --seed 1079714 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2359
# greedy: timeout, coverage 0.957 (bound 1.000)
gvdx explore --map plans/plan-79.yaml --method greedy --start 19.350,4.350,-2.7882 --seed 1079714 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2359
# mexplore: stuck, coverage 0.853 (bound 1.000)
gvdx explore --map plans/plan-79.yaml --method mexplore --start 19.350,4.350,-2.7882 --seed 1079714 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2359
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-81.yaml --method greedy --start 17.850,2.850,-0.4774 --seed 1081732 --deterministic --set laser.noise_stddev_m=0 --max-time 1512
# greedy: timeout, coverage 0.993 (bound 1.000)
gvdx explore --map plans/plan-82.yaml --method greedy --start 2.150,28.850,-2.4073 --seed 1082741 --deterministic --set laser.noise_stddev_m=0 --max-time 2475
# gvd: stuck, coverage 0.688 (bound 1.000)
gvdx explore --map plans/plan-82.yaml --method gvd --start 2.150,28.850,-2.4073 --seed 1082741 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2475
# nearest: timeout, coverage 0.695 (bound 1.000)
gvdx explore --map plans/plan-82.yaml --method nearest --start 2.150,28.850,-2.4073 --seed 1082741 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2475
# greedy: timeout, coverage 0.844 (bound 1.000)
gvdx explore --map plans/plan-82.yaml --method greedy --start 2.150,28.850,-2.4073 --seed 1082741 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2475
# rrt: timeout, coverage 0.729 (bound 1.000)
gvdx explore --map plans/plan-82.yaml --method rrt --start 2.150,28.850,-2.4073 --seed 1082741 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2475
# mexplore: stuck, coverage 0.716 (bound 1.000)
gvdx explore --map plans/plan-82.yaml --method mexplore --start 2.150,28.850,-2.4073 --seed 1082741 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2475
# nearest: timeout, coverage 0.943 (bound 1.000)
gvdx explore --map plans/plan-83.yaml --method nearest --start 7.350,8.750,1.4726 --seed 1083750 --deterministic --set laser.noise_stddev_m=0 --max-time 1132
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-83.yaml --method greedy --start 7.350,8.750,1.4726 --seed 1083750 --deterministic --set laser.noise_stddev_m=0 --max-time 1132
# rrt: timeout, coverage 0.982 (bound 1.000)
gvdx explore --map plans/plan-83.yaml --method rrt --start 7.350,8.750,1.4726 --seed 1083750 --deterministic --set laser.noise_stddev_m=0 --max-time 1132
# nearest: timeout, coverage 0.913 (bound 1.000)
gvdx explore --map plans/plan-83.yaml --method nearest --start 7.350,8.750,1.4726 --seed 1083750 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1132
# greedy: timeout, coverage 0.891 (bound 1.000)
gvdx explore --map plans/plan-83.yaml --method greedy --start 7.350,8.750,1.4726 --seed 1083750 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1132
# rrt: timeout, coverage 0.762 (bound 1.000)
gvdx explore --map plans/plan-83.yaml --method rrt --start 7.350,8.750,1.4726 --seed 1083750 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1132
# mexplore: stuck, coverage 0.579 (bound 1.000)
gvdx explore --map plans/plan-86.yaml --method mexplore --start 12.450,1.250,-1.0479 --seed 1086777 --deterministic --set laser.noise_stddev_m=0 --max-time 813
# greedy: timeout, coverage 0.894 (bound 1.000)
gvdx explore --map plans/plan-86.yaml --method greedy --start 12.450,1.250,-1.0479 --seed 1086777 --deterministic --set laser.noise_stddev_m=0.02 --max-time 813
# mexplore: stuck, coverage 0.526 (bound 1.000)
gvdx explore --map plans/plan-86.yaml --method mexplore --start 12.450,1.250,-1.0479 --seed 1086777 --deterministic --set laser.noise_stddev_m=0.02 --max-time 813
# greedy: timeout, coverage 0.998 (bound 1.000)
gvdx explore --map plans/plan-87.yaml --method greedy --start 1.250,9.450,0.2562 --seed 1087786 --deterministic --set laser.noise_stddev_m=0 --max-time 1530
# greedy: timeout, coverage 0.944 (bound 1.000)
gvdx explore --map plans/plan-87.yaml --method greedy --start 1.250,9.450,0.2562 --seed 1087786 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1530
# gvd: timeout, coverage 0.988 (bound 1.000)
gvdx explore --map plans/plan-88.yaml --method gvd --start 12.750,4.750,-1.6776 --seed 1088795 --deterministic --set laser.noise_stddev_m=0 --max-time 1671
# nearest: timeout, coverage 0.911 (bound 1.000)
gvdx explore --map plans/plan-88.yaml --method nearest --start 12.750,4.750,-1.6776 --seed 1088795 --deterministic --set laser.noise_stddev_m=0 --max-time 1671
# greedy: timeout, coverage 0.723 (bound 1.000)
gvdx explore --map plans/plan-88.yaml --method greedy --start 12.750,4.750,-1.6776 --seed 1088795 --deterministic --set laser.noise_stddev_m=0 --max-time 1671
# rrt: timeout, coverage 0.581 (bound 1.000)
gvdx explore --map plans/plan-88.yaml --method rrt --start 12.750,4.750,-1.6776 --seed 1088795 --deterministic --set laser.noise_stddev_m=0 --max-time 1671
# mexplore: stuck, coverage 0.594 (bound 1.000)
gvdx explore --map plans/plan-88.yaml --method mexplore --start 12.750,4.750,-1.6776 --seed 1088795 --deterministic --set laser.noise_stddev_m=0 --max-time 1671
# gvd: timeout, coverage 0.541 (bound 1.000)
gvdx explore --map plans/plan-88.yaml --method gvd --start 12.750,4.750,-1.6776 --seed 1088795 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1671
# nearest: stuck, coverage 0.534 (bound 1.000)
gvdx explore --map plans/plan-88.yaml --method nearest --start 12.750,4.750,-1.6776 --seed 1088795 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1671
# greedy: timeout, coverage 0.567 (bound 1.000)
gvdx explore --map plans/plan-88.yaml --method greedy --start 12.750,4.750,-1.6776 --seed 1088795 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1671
# rrt: timeout, coverage 0.525 (bound 1.000)
gvdx explore --map plans/plan-88.yaml --method rrt --start 12.750,4.750,-1.6776 --seed 1088795 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1671
# mexplore: stuck, coverage 0.434 (bound 1.000)
gvdx explore --map plans/plan-88.yaml --method mexplore --start 12.750,4.750,-1.6776 --seed 1088795 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1671
# gvd: timeout, coverage 0.961 (bound 1.000)
gvdx explore --map plans/plan-89.yaml --method gvd --start 9.050,15.850,2.4558 --seed 1089804 --deterministic --set laser.noise_stddev_m=0 --max-time 1518
# nearest: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-89.yaml --method nearest --start 9.050,15.850,2.4558 --seed 1089804 --deterministic --set laser.noise_stddev_m=0 --max-time 1518
# greedy: timeout, coverage 0.635 (bound 1.000)
gvdx explore --map plans/plan-89.yaml --method greedy --start 9.050,15.850,2.4558 --seed 1089804 --deterministic --set laser.noise_stddev_m=0 --max-time 1518
# rrt: timeout, coverage 0.665 (bound 1.000)
gvdx explore --map plans/plan-89.yaml --method rrt --start 9.050,15.850,2.4558 --seed 1089804 --deterministic --set laser.noise_stddev_m=0 --max-time 1518
# mexplore: timeout, coverage 0.841 (bound 1.000)
gvdx explore --map plans/plan-89.yaml --method mexplore --start 9.050,15.850,2.4558 --seed 1089804 --deterministic --set laser.noise_stddev_m=0 --max-time 1518
# gvd: timeout, coverage 0.812 (bound 1.000)
gvdx explore --map plans/plan-89.yaml --method gvd --start 9.050,15.850,2.4558 --seed 1089804 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1518
