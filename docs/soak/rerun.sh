# gvd: finished, coverage 0.897 (bound 1.000)
gvdx explore --map plans/plan-0.yaml --method gvd --start 5.650,13.450,-0.8130 --seed 1000003 --deterministic --set laser.noise_stddev_m=0.02 --max-time 845
# nearest: finished, coverage 0.900 (bound 1.000)
gvdx explore --map plans/plan-0.yaml --method nearest --start 5.650,13.450,-0.8130 --seed 1000003 --deterministic --set laser.noise_stddev_m=0.02 --max-time 845
# greedy: finished, coverage 0.903 (bound 1.000)
gvdx explore --map plans/plan-0.yaml --method greedy --start 5.650,13.450,-0.8130 --seed 1000003 --deterministic --set laser.noise_stddev_m=0.02 --max-time 845
# rrt: finished, coverage 0.896 (bound 1.000)
gvdx explore --map plans/plan-0.yaml --method rrt --start 5.650,13.450,-0.8130 --seed 1000003 --deterministic --set laser.noise_stddev_m=0.02 --max-time 845
# mexplore: finished, coverage 0.901 (bound 1.000)
gvdx explore --map plans/plan-0.yaml --method mexplore --start 5.650,13.450,-0.8130 --seed 1000003 --deterministic --set laser.noise_stddev_m=0.02 --max-time 845
# greedy: stuck, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-1.yaml --method greedy --start 53.950,32.450,-2.4101 --seed 1001012 --deterministic --set laser.noise_stddev_m=0 --max-time 3696
# greedy: timeout, coverage 0.916 (bound 1.000)
gvdx explore --map plans/plan-3.yaml --method greedy --start 4.650,1.250,-2.9637 --seed 1003030 --deterministic --set laser.noise_stddev_m=0 --max-time 1006
# rrt: timeout, coverage 0.942 (bound 1.000)
gvdx explore --map plans/plan-3.yaml --method rrt --start 4.650,1.250,-2.9637 --seed 1003030 --deterministic --set laser.noise_stddev_m=0 --max-time 1006
# mexplore: finished, coverage 0.981 (bound 1.000)
gvdx explore --map plans/plan-3.yaml --method mexplore --start 4.650,1.250,-2.9637 --seed 1003030 --deterministic --set laser.noise_stddev_m=0 --max-time 1006
# gvd: finished, coverage 0.558 (bound 1.000)
gvdx explore --map plans/plan-3.yaml --method gvd --start 4.650,1.250,-2.9637 --seed 1003030 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1006
# nearest: finished, coverage 0.572 (bound 1.000)
gvdx explore --map plans/plan-3.yaml --method nearest --start 4.650,1.250,-2.9637 --seed 1003030 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1006
# greedy: finished, coverage 0.576 (bound 1.000)
gvdx explore --map plans/plan-3.yaml --method greedy --start 4.650,1.250,-2.9637 --seed 1003030 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1006
# rrt: finished, coverage 0.555 (bound 1.000)
gvdx explore --map plans/plan-3.yaml --method rrt --start 4.650,1.250,-2.9637 --seed 1003030 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1006
# mexplore: finished, coverage 0.556 (bound 1.000)
gvdx explore --map plans/plan-3.yaml --method mexplore --start 4.650,1.250,-2.9637 --seed 1003030 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1006
# mexplore: finished, coverage 0.978 (bound 1.000)
gvdx explore --map plans/plan-4.yaml --method mexplore --start 7.050,6.850,-2.5590 --seed 1004039 --deterministic --set laser.noise_stddev_m=0 --max-time 772
# gvd: stuck, coverage 0.864 (bound 0.970)
gvdx explore --map plans/plan-6.yaml --method gvd --start 26.650,3.850,-2.0106 --seed 1006057 --deterministic --set laser.noise_stddev_m=0 --max-time 1806
# nearest: timeout, coverage 0.951 (bound 0.970)
gvdx explore --map plans/plan-6.yaml --method nearest --start 26.650,3.850,-2.0106 --seed 1006057 --deterministic --set laser.noise_stddev_m=0 --max-time 1806
# greedy: timeout, coverage 0.742 (bound 0.970)
gvdx explore --map plans/plan-6.yaml --method greedy --start 26.650,3.850,-2.0106 --seed 1006057 --deterministic --set laser.noise_stddev_m=0 --max-time 1806
# rrt: timeout, coverage 0.652 (bound 0.970)
gvdx explore --map plans/plan-6.yaml --method rrt --start 26.650,3.850,-2.0106 --seed 1006057 --deterministic --set laser.noise_stddev_m=0 --max-time 1806
# greedy: timeout, coverage 0.435 (bound 0.970)
gvdx explore --map plans/plan-6.yaml --method greedy --start 26.650,3.850,-2.0106 --seed 1006057 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1806
# rrt: timeout, coverage 0.392 (bound 0.970)
gvdx explore --map plans/plan-6.yaml --method rrt --start 26.650,3.850,-2.0106 --seed 1006057 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1806
# nearest: stuck, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-7.yaml --method nearest --start 40.950,4.850,-0.0510 --seed 1007066 --deterministic --set laser.noise_stddev_m=0 --max-time 4011
# greedy: timeout, coverage 0.956 (bound 1.000)
gvdx explore --map plans/plan-7.yaml --method greedy --start 40.950,4.850,-0.0510 --seed 1007066 --deterministic --set laser.noise_stddev_m=0 --max-time 4011
# greedy: timeout, coverage 0.938 (bound 1.000)
gvdx explore --map plans/plan-7.yaml --method greedy --start 40.950,4.850,-0.0510 --seed 1007066 --deterministic --set laser.noise_stddev_m=0.02 --max-time 4011
# rrt: timeout, coverage 0.941 (bound 1.000)
gvdx explore --map plans/plan-7.yaml --method rrt --start 40.950,4.850,-0.0510 --seed 1007066 --deterministic --set laser.noise_stddev_m=0.02 --max-time 4011
# greedy: timeout, coverage 0.997 (bound 1.000)
gvdx explore --map plans/plan-8.yaml --method greedy --start 31.950,1.650,0.4334 --seed 1008075 --deterministic --set laser.noise_stddev_m=0 --max-time 1499
# greedy: timeout, coverage 0.918 (bound 1.000)
gvdx explore --map plans/plan-8.yaml --method greedy --start 31.950,1.650,0.4334 --seed 1008075 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1499
# rrt: timeout, coverage 0.920 (bound 1.000)
gvdx explore --map plans/plan-8.yaml --method rrt --start 31.950,1.650,0.4334 --seed 1008075 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1499
# mexplore: stuck, coverage 0.594 (bound 1.000)
gvdx explore --map plans/plan-8.yaml --method mexplore --start 31.950,1.650,0.4334 --seed 1008075 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1499
# rrt: finished, coverage 0.984 (bound 1.000)
gvdx explore --map plans/plan-9.yaml --method rrt --start 12.950,22.750,2.4943 --seed 1009084 --deterministic --set laser.noise_stddev_m=0 --max-time 1689
# gvd: finished, coverage 0.480 (bound 1.000)
gvdx explore --map plans/plan-9.yaml --method gvd --start 12.950,22.750,2.4943 --seed 1009084 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1689
# nearest: finished, coverage 0.480 (bound 1.000)
gvdx explore --map plans/plan-9.yaml --method nearest --start 12.950,22.750,2.4943 --seed 1009084 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1689
# greedy: finished, coverage 0.478 (bound 1.000)
gvdx explore --map plans/plan-9.yaml --method greedy --start 12.950,22.750,2.4943 --seed 1009084 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1689
# rrt: finished, coverage 0.478 (bound 1.000)
gvdx explore --map plans/plan-9.yaml --method rrt --start 12.950,22.750,2.4943 --seed 1009084 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1689
# mexplore: finished, coverage 0.477 (bound 1.000)
gvdx explore --map plans/plan-9.yaml --method mexplore --start 12.950,22.750,2.4943 --seed 1009084 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1689
# greedy: timeout, coverage 0.987 (bound 1.000)
gvdx explore --map plans/plan-10.yaml --method greedy --start 8.750,32.950,3.0150 --seed 1010093 --deterministic --set laser.noise_stddev_m=0 --max-time 2999
# rrt: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-10.yaml --method rrt --start 8.750,32.950,3.0150 --seed 1010093 --deterministic --set laser.noise_stddev_m=0 --max-time 2999
# mexplore: stuck, coverage 0.940 (bound 1.000)
gvdx explore --map plans/plan-10.yaml --method mexplore --start 8.750,32.950,3.0150 --seed 1010093 --deterministic --set laser.noise_stddev_m=0 --max-time 2999
# gvd: finished, coverage 0.087 (bound 1.000)
gvdx explore --map plans/plan-10.yaml --method gvd --start 8.750,32.950,3.0150 --seed 1010093 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2999
# nearest: finished, coverage 0.086 (bound 1.000)
gvdx explore --map plans/plan-10.yaml --method nearest --start 8.750,32.950,3.0150 --seed 1010093 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2999
# greedy: finished, coverage 0.088 (bound 1.000)
gvdx explore --map plans/plan-10.yaml --method greedy --start 8.750,32.950,3.0150 --seed 1010093 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2999
# rrt: finished, coverage 0.087 (bound 1.000)
gvdx explore --map plans/plan-10.yaml --method rrt --start 8.750,32.950,3.0150 --seed 1010093 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2999
# mexplore: finished, coverage 0.087 (bound 1.000)
gvdx explore --map plans/plan-10.yaml --method mexplore --start 8.750,32.950,3.0150 --seed 1010093 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2999
# greedy: timeout, coverage 0.998 (bound 1.000)
gvdx explore --map plans/plan-11.yaml --method greedy --start 9.850,2.050,1.3235 --seed 1011102 --deterministic --set laser.noise_stddev_m=0 --max-time 1714
# greedy: stuck, coverage 0.931 (bound 1.000)
gvdx explore --map plans/plan-11.yaml --method greedy --start 9.850,2.050,1.3235 --seed 1011102 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1714
# greedy: stuck, coverage 0.918 (bound 1.000)
gvdx explore --map plans/plan-15.yaml --method greedy --start 27.950,1.650,-0.0051 --seed 1015138 --deterministic --set laser.noise_stddev_m=0 --max-time 3505
# rrt: stuck, coverage 0.921 (bound 1.000)
gvdx explore --map plans/plan-15.yaml --method rrt --start 27.950,1.650,-0.0051 --seed 1015138 --deterministic --set laser.noise_stddev_m=0 --max-time 3505
# greedy: timeout, coverage 0.942 (bound 1.000)
gvdx explore --map plans/plan-15.yaml --method greedy --start 27.950,1.650,-0.0051 --seed 1015138 --deterministic --set laser.noise_stddev_m=0.02 --max-time 3505
# rrt: stuck, coverage 0.914 (bound 1.000)
gvdx explore --map plans/plan-15.yaml --method rrt --start 27.950,1.650,-0.0051 --seed 1015138 --deterministic --set laser.noise_stddev_m=0.02 --max-time 3505
# greedy: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-16.yaml --method greedy --start 8.350,8.750,-0.8961 --seed 1016147 --deterministic --set laser.noise_stddev_m=0 --max-time 801
# greedy: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-17.yaml --method greedy --start 6.750,7.250,1.0326 --seed 1017156 --deterministic --set laser.noise_stddev_m=0 --max-time 2986
# greedy: timeout, coverage 0.950 (bound 1.000)
gvdx explore --map plans/plan-17.yaml --method greedy --start 6.750,7.250,1.0326 --seed 1017156 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2986
# gvd: timeout, coverage 0.937 (bound 1.000)
gvdx explore --map plans/plan-18.yaml --method gvd --start 8.650,15.550,-1.5182 --seed 1018165 --deterministic --set laser.noise_stddev_m=0 --max-time 1108
# nearest: timeout, coverage 0.935 (bound 1.000)
gvdx explore --map plans/plan-18.yaml --method nearest --start 8.650,15.550,-1.5182 --seed 1018165 --deterministic --set laser.noise_stddev_m=0 --max-time 1108
# greedy: timeout, coverage 0.998 (bound 1.000)
gvdx explore --map plans/plan-18.yaml --method greedy --start 8.650,15.550,-1.5182 --seed 1018165 --deterministic --set laser.noise_stddev_m=0 --max-time 1108
# rrt: finished, coverage 0.612 (bound 1.000)
gvdx explore --map plans/plan-18.yaml --method rrt --start 8.650,15.550,-1.5182 --seed 1018165 --deterministic --set laser.noise_stddev_m=0 --max-time 1108
# mexplore: stuck, coverage 0.726 (bound 1.000)
gvdx explore --map plans/plan-18.yaml --method mexplore --start 8.650,15.550,-1.5182 --seed 1018165 --deterministic --set laser.noise_stddev_m=0 --max-time 1108
# gvd: stuck, coverage 0.906 (bound 1.000)
gvdx explore --map plans/plan-18.yaml --method gvd --start 8.650,15.550,-1.5182 --seed 1018165 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1108
# nearest: timeout, coverage 0.849 (bound 1.000)
gvdx explore --map plans/plan-18.yaml --method nearest --start 8.650,15.550,-1.5182 --seed 1018165 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1108
# greedy: timeout, coverage 0.796 (bound 1.000)
gvdx explore --map plans/plan-18.yaml --method greedy --start 8.650,15.550,-1.5182 --seed 1018165 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1108
# rrt: finished, coverage 0.504 (bound 1.000)
gvdx explore --map plans/plan-18.yaml --method rrt --start 8.650,15.550,-1.5182 --seed 1018165 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1108
# mexplore: finished, coverage 0.856 (bound 1.000)
gvdx explore --map plans/plan-18.yaml --method mexplore --start 8.650,15.550,-1.5182 --seed 1018165 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1108
# gvd: timeout, coverage 0.994 (bound 1.000)
gvdx explore --map plans/plan-19.yaml --method gvd --start 10.750,23.750,-0.9670 --seed 1019174 --deterministic --set laser.noise_stddev_m=0 --max-time 1509
# nearest: timeout, coverage 0.828 (bound 1.000)
gvdx explore --map plans/plan-19.yaml --method nearest --start 10.750,23.750,-0.9670 --seed 1019174 --deterministic --set laser.noise_stddev_m=0 --max-time 1509
# greedy: timeout, coverage 0.898 (bound 1.000)
gvdx explore --map plans/plan-19.yaml --method greedy --start 10.750,23.750,-0.9670 --seed 1019174 --deterministic --set laser.noise_stddev_m=0 --max-time 1509
# rrt: timeout, coverage 0.917 (bound 1.000)
gvdx explore --map plans/plan-19.yaml --method rrt --start 10.750,23.750,-0.9670 --seed 1019174 --deterministic --set laser.noise_stddev_m=0 --max-time 1509
# nearest: timeout, coverage 0.855 (bound 1.000)
gvdx explore --map plans/plan-19.yaml --method nearest --start 10.750,23.750,-0.9670 --seed 1019174 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1509
# greedy: timeout, coverage 0.840 (bound 1.000)
gvdx explore --map plans/plan-19.yaml --method greedy --start 10.750,23.750,-0.9670 --seed 1019174 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1509
# rrt: timeout, coverage 0.817 (bound 1.000)
gvdx explore --map plans/plan-19.yaml --method rrt --start 10.750,23.750,-0.9670 --seed 1019174 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1509
# gvd: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-20.yaml --method gvd --start 11.750,3.950,0.5476 --seed 1020183 --deterministic --set laser.noise_stddev_m=0 --max-time 1978
# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-20.yaml --method nearest --start 11.750,3.950,0.5476 --seed 1020183 --deterministic --set laser.noise_stddev_m=0 --max-time 1978
# greedy: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-20.yaml --method greedy --start 11.750,3.950,0.5476 --seed 1020183 --deterministic --set laser.noise_stddev_m=0 --max-time 1978
# rrt: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-20.yaml --method rrt --start 11.750,3.950,0.5476 --seed 1020183 --deterministic --set laser.noise_stddev_m=0 --max-time 1978
# nearest: stuck, coverage 0.898 (bound 1.000)
gvdx explore --map plans/plan-20.yaml --method nearest --start 11.750,3.950,0.5476 --seed 1020183 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1978
# greedy: stuck, coverage 0.578 (bound 1.000)
gvdx explore --map plans/plan-20.yaml --method greedy --start 11.750,3.950,0.5476 --seed 1020183 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1978
# rrt: timeout, coverage 0.940 (bound 1.000)
gvdx explore --map plans/plan-20.yaml --method rrt --start 11.750,3.950,0.5476 --seed 1020183 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1978
# mexplore: stuck, coverage 0.679 (bound 1.000)
gvdx explore --map plans/plan-20.yaml --method mexplore --start 11.750,3.950,0.5476 --seed 1020183 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1978
# greedy: timeout, coverage 0.997 (bound 1.000)
gvdx explore --map plans/plan-22.yaml --method greedy --start 7.250,6.050,1.2808 --seed 1022201 --deterministic --set laser.noise_stddev_m=0 --max-time 1180
# greedy: timeout, coverage 0.918 (bound 1.000)
gvdx explore --map plans/plan-22.yaml --method greedy --start 7.250,6.050,1.2808 --seed 1022201 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1180
# rrt: timeout, coverage 0.925 (bound 1.000)
gvdx explore --map plans/plan-22.yaml --method rrt --start 7.250,6.050,1.2808 --seed 1022201 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1180
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-23.yaml --method greedy --start 14.950,27.950,2.0194 --seed 1023210 --deterministic --set laser.noise_stddev_m=0 --max-time 2661
# mexplore: stuck, coverage 0.320 (bound 1.000)
gvdx explore --map plans/plan-23.yaml --method mexplore --start 14.950,27.950,2.0194 --seed 1023210 --deterministic --set laser.noise_stddev_m=0 --max-time 2661
# greedy: timeout, coverage 0.945 (bound 1.000)
gvdx explore --map plans/plan-23.yaml --method greedy --start 14.950,27.950,2.0194 --seed 1023210 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2661
# mexplore: stuck, coverage 0.494 (bound 1.000)
gvdx explore --map plans/plan-23.yaml --method mexplore --start 14.950,27.950,2.0194 --seed 1023210 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2661
# gvd: timeout, coverage 0.880 (bound 1.000)
gvdx explore --map plans/plan-24.yaml --method gvd --start 1.350,20.650,2.4314 --seed 1024219 --deterministic --set laser.noise_stddev_m=0 --max-time 1896
# nearest: timeout, coverage 0.940 (bound 1.000)
gvdx explore --map plans/plan-24.yaml --method nearest --start 1.350,20.650,2.4314 --seed 1024219 --deterministic --set laser.noise_stddev_m=0 --max-time 1896
# greedy: timeout, coverage 0.864 (bound 1.000)
gvdx explore --map plans/plan-24.yaml --method greedy --start 1.350,20.650,2.4314 --seed 1024219 --deterministic --set laser.noise_stddev_m=0 --max-time 1896
# rrt: finished, coverage 0.505 (bound 1.000)
gvdx explore --map plans/plan-24.yaml --method rrt --start 1.350,20.650,2.4314 --seed 1024219 --deterministic --set laser.noise_stddev_m=0 --max-time 1896
# mexplore: stuck, coverage 0.278 (bound 1.000)
gvdx explore --map plans/plan-24.yaml --method mexplore --start 1.350,20.650,2.4314 --seed 1024219 --deterministic --set laser.noise_stddev_m=0 --max-time 1896
# gvd: finished, coverage 0.216 (bound 1.000)
gvdx explore --map plans/plan-24.yaml --method gvd --start 1.350,20.650,2.4314 --seed 1024219 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1896
# nearest: stuck, coverage 0.261 (bound 1.000)
gvdx explore --map plans/plan-24.yaml --method nearest --start 1.350,20.650,2.4314 --seed 1024219 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1896
# greedy: stuck, coverage 0.682 (bound 1.000)
gvdx explore --map plans/plan-24.yaml --method greedy --start 1.350,20.650,2.4314 --seed 1024219 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1896
# rrt: timeout, coverage 0.614 (bound 1.000)
gvdx explore --map plans/plan-24.yaml --method rrt --start 1.350,20.650,2.4314 --seed 1024219 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1896
# mexplore: timeout, coverage 0.834 (bound 1.000)
gvdx explore --map plans/plan-24.yaml --method mexplore --start 1.350,20.650,2.4314 --seed 1024219 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1896
# rrt: finished, coverage 0.866 (bound 1.000)
gvdx explore --map plans/plan-25.yaml --method rrt --start 2.250,10.250,-0.2470 --seed 1025228 --deterministic --set laser.noise_stddev_m=0 --max-time 1041
# gvd: finished, coverage 0.834 (bound 1.000)
gvdx explore --map plans/plan-25.yaml --method gvd --start 2.250,10.250,-0.2470 --seed 1025228 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1041
# nearest: stuck, coverage 0.231 (bound 1.000)
gvdx explore --map plans/plan-26.yaml --method nearest --start 14.650,15.450,0.1520 --seed 1026237 --deterministic --set laser.noise_stddev_m=0.02 --max-time 3804
# greedy: stuck, coverage 0.984 (bound 1.000)
gvdx explore --map plans/plan-26.yaml --method greedy --start 14.650,15.450,0.1520 --seed 1026237 --deterministic --set laser.noise_stddev_m=0.02 --max-time 3804
# greedy: timeout, coverage 0.982 (bound 1.000)
gvdx explore --map plans/plan-27.yaml --method greedy --start 16.650,27.850,2.7533 --seed 1027246 --deterministic --set laser.noise_stddev_m=0 --max-time 2357
# rrt: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-27.yaml --method rrt --start 16.650,27.850,2.7533 --seed 1027246 --deterministic --set laser.noise_stddev_m=0 --max-time 2357
# mexplore: stuck, coverage 0.553 (bound 1.000)
gvdx explore --map plans/plan-27.yaml --method mexplore --start 16.650,27.850,2.7533 --seed 1027246 --deterministic --set laser.noise_stddev_m=0 --max-time 2357
# gvd: finished, coverage 0.927 (bound 1.000)
gvdx explore --map plans/plan-27.yaml --method gvd --start 16.650,27.850,2.7533 --seed 1027246 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2357
# nearest: timeout, coverage 0.932 (bound 1.000)
gvdx explore --map plans/plan-27.yaml --method nearest --start 16.650,27.850,2.7533 --seed 1027246 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2357
# greedy: timeout, coverage 0.833 (bound 1.000)
gvdx explore --map plans/plan-27.yaml --method greedy --start 16.650,27.850,2.7533 --seed 1027246 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2357
# rrt: timeout, coverage 0.930 (bound 1.000)
gvdx explore --map plans/plan-27.yaml --method rrt --start 16.650,27.850,2.7533 --seed 1027246 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2357
# gvd: timeout, coverage 0.900 (bound 0.911)
gvdx explore --map plans/plan-29.yaml --method gvd --start 0.550,13.550,-1.1872 --seed 1029264 --deterministic --set laser.noise_stddev_m=0 --max-time 4226
# nearest: stuck, coverage 0.883 (bound 0.911)
gvdx explore --map plans/plan-29.yaml --method nearest --start 0.550,13.550,-1.1872 --seed 1029264 --deterministic --set laser.noise_stddev_m=0 --max-time 4226
# greedy: timeout, coverage 0.587 (bound 0.911)
gvdx explore --map plans/plan-29.yaml --method greedy --start 0.550,13.550,-1.1872 --seed 1029264 --deterministic --set laser.noise_stddev_m=0 --max-time 4226
# rrt: timeout, coverage 0.570 (bound 0.911)
gvdx explore --map plans/plan-29.yaml --method rrt --start 0.550,13.550,-1.1872 --seed 1029264 --deterministic --set laser.noise_stddev_m=0 --max-time 4226
# gvd: stuck, coverage 0.259 (bound 0.911)
gvdx explore --map plans/plan-29.yaml --method gvd --start 0.550,13.550,-1.1872 --seed 1029264 --deterministic --set laser.noise_stddev_m=0.02 --max-time 4226
# nearest: stuck, coverage 0.216 (bound 0.911)
gvdx explore --map plans/plan-29.yaml --method nearest --start 0.550,13.550,-1.1872 --seed 1029264 --deterministic --set laser.noise_stddev_m=0.02 --max-time 4226
# greedy: stuck, coverage 0.254 (bound 0.911)
gvdx explore --map plans/plan-29.yaml --method greedy --start 0.550,13.550,-1.1872 --seed 1029264 --deterministic --set laser.noise_stddev_m=0.02 --max-time 4226
# rrt: stuck, coverage 0.264 (bound 0.911)
gvdx explore --map plans/plan-29.yaml --method rrt --start 0.550,13.550,-1.1872 --seed 1029264 --deterministic --set laser.noise_stddev_m=0.02 --max-time 4226
# mexplore: stuck, coverage 0.204 (bound 0.911)
gvdx explore --map plans/plan-29.yaml --method mexplore --start 0.550,13.550,-1.1872 --seed 1029264 --deterministic --set laser.noise_stddev_m=0.02 --max-time 4226
# nearest: stuck, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-31.yaml --method nearest --start 53.250,34.550,-2.8512 --seed 1031282 --deterministic --set laser.noise_stddev_m=0 --max-time 5445
# greedy: stuck, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-31.yaml --method greedy --start 53.250,34.550,-2.8512 --seed 1031282 --deterministic --set laser.noise_stddev_m=0 --max-time 5445
# nearest: stuck, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-34.yaml --method nearest --start 46.650,18.650,-0.1037 --seed 1034309 --deterministic --set laser.noise_stddev_m=0 --max-time 4623
# greedy: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-34.yaml --method greedy --start 46.650,18.650,-0.1037 --seed 1034309 --deterministic --set laser.noise_stddev_m=0 --max-time 4623
# nearest: stuck, coverage 0.955 (bound 1.000)
gvdx explore --map plans/plan-34.yaml --method nearest --start 46.650,18.650,-0.1037 --seed 1034309 --deterministic --set laser.noise_stddev_m=0.02 --max-time 4623
# greedy: timeout, coverage 0.887 (bound 1.000)
gvdx explore --map plans/plan-34.yaml --method greedy --start 46.650,18.650,-0.1037 --seed 1034309 --deterministic --set laser.noise_stddev_m=0.02 --max-time 4623
# greedy: timeout, coverage 0.861 (bound 1.000)
gvdx explore --map plans/plan-35.yaml --method greedy --start 5.050,8.550,-2.4121 --seed 1035318 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1316
# rrt: finished, coverage 0.114 (bound 1.000)
gvdx explore --map plans/plan-35.yaml --method rrt --start 5.050,8.550,-2.4121 --seed 1035318 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1316
# greedy: timeout, coverage 0.747 (bound 1.000)
gvdx explore --map plans/plan-37.yaml --method greedy --start 11.150,12.650,1.3264 --seed 1037336 --deterministic --set laser.noise_stddev_m=0 --max-time 1138
# rrt: timeout, coverage 0.618 (bound 1.000)
gvdx explore --map plans/plan-37.yaml --method rrt --start 11.150,12.650,1.3264 --seed 1037336 --deterministic --set laser.noise_stddev_m=0 --max-time 1138
# gvd: finished, coverage 0.859 (bound 1.000)
gvdx explore --map plans/plan-37.yaml --method gvd --start 11.150,12.650,1.3264 --seed 1037336 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1138
# nearest: finished, coverage 0.861 (bound 1.000)
gvdx explore --map plans/plan-37.yaml --method nearest --start 11.150,12.650,1.3264 --seed 1037336 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1138
# greedy: timeout, coverage 0.562 (bound 1.000)
gvdx explore --map plans/plan-37.yaml --method greedy --start 11.150,12.650,1.3264 --seed 1037336 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1138
# rrt: timeout, coverage 0.562 (bound 1.000)
gvdx explore --map plans/plan-37.yaml --method rrt --start 11.150,12.650,1.3264 --seed 1037336 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1138
# mexplore: finished, coverage 0.861 (bound 1.000)
gvdx explore --map plans/plan-37.yaml --method mexplore --start 11.150,12.650,1.3264 --seed 1037336 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1138
# gvd: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-39.yaml --method gvd --start 15.950,44.450,-1.4300 --seed 1039354 --deterministic --set laser.noise_stddev_m=0 --max-time 2703
# greedy: timeout, coverage 0.994 (bound 1.000)
gvdx explore --map plans/plan-39.yaml --method greedy --start 15.950,44.450,-1.4300 --seed 1039354 --deterministic --set laser.noise_stddev_m=0 --max-time 2703
# greedy: timeout, coverage 0.947 (bound 1.000)
gvdx explore --map plans/plan-39.yaml --method greedy --start 15.950,44.450,-1.4300 --seed 1039354 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2703
# mexplore: finished, coverage 0.929 (bound 1.000)
gvdx explore --map plans/plan-39.yaml --method mexplore --start 15.950,44.450,-1.4300 --seed 1039354 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2703
# gvd: finished, coverage 0.984 (bound 0.999)
gvdx explore --map plans/plan-41.yaml --method gvd --start 14.050,14.350,2.2259 --seed 1041372 --deterministic --set laser.noise_stddev_m=0 --max-time 1209
# mexplore: finished, coverage 0.984 (bound 0.999)
gvdx explore --map plans/plan-41.yaml --method mexplore --start 14.050,14.350,2.2259 --seed 1041372 --deterministic --set laser.noise_stddev_m=0 --max-time 1209
# gvd: finished, coverage 0.825 (bound 0.999)
gvdx explore --map plans/plan-41.yaml --method gvd --start 14.050,14.350,2.2259 --seed 1041372 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1209
# rrt: finished, coverage 0.681 (bound 0.999)
gvdx explore --map plans/plan-41.yaml --method rrt --start 14.050,14.350,2.2259 --seed 1041372 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1209
# mexplore: finished, coverage 0.822 (bound 0.999)
gvdx explore --map plans/plan-41.yaml --method mexplore --start 14.050,14.350,2.2259 --seed 1041372 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1209
# rrt: stuck, coverage 0.788 (bound 0.837)
gvdx explore --map plans/plan-43.yaml --method rrt --start 10.050,3.850,1.0499 --seed 1043390 --deterministic --set laser.noise_stddev_m=0 --max-time 844
# rrt: timeout, coverage 0.937 (bound 1.000)
gvdx explore --map plans/plan-45.yaml --method rrt --start 2.350,1.350,0.3564 --seed 1045408 --deterministic --set laser.noise_stddev_m=0 --max-time 860
# rrt: timeout, coverage 0.837 (bound 1.000)
gvdx explore --map plans/plan-45.yaml --method rrt --start 2.350,1.350,0.3564 --seed 1045408 --deterministic --set laser.noise_stddev_m=0.02 --max-time 860
# greedy: timeout, coverage 0.994 (bound 1.000)
gvdx explore --map plans/plan-47.yaml --method greedy --start 19.150,27.750,-0.6430 --seed 1047426 --deterministic --set laser.noise_stddev_m=0 --max-time 2349
# greedy: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-48.yaml --method greedy --start 6.350,4.750,-2.8525 --seed 1048435 --deterministic --set laser.noise_stddev_m=0 --max-time 1800
# nearest: finished, coverage 0.393 (bound 1.000)
gvdx explore --map plans/plan-48.yaml --method nearest --start 6.350,4.750,-2.8525 --seed 1048435 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1800
# greedy: timeout, coverage 0.950 (bound 1.000)
gvdx explore --map plans/plan-48.yaml --method greedy --start 6.350,4.750,-2.8525 --seed 1048435 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1800
# greedy: timeout, coverage 0.947 (bound 1.000)
gvdx explore --map plans/plan-49.yaml --method greedy --start 0.950,13.850,-1.6824 --seed 1049444 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1441
