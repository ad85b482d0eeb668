# nearest: finished, coverage 0.901 (bound 1.000)
gvdx explore --map soak-out/plans/plan-0.yaml --method nearest --start 5.650,13.450,-0.8130 --seed 1000003 --deterministic --set laser.noise_stddev_m=0.02 --max-time 845
# nearest: timeout, coverage 0.987 (bound 1.000)
gvdx explore --map soak-out/plans/plan-1.yaml --method nearest --start 53.950,32.450,-2.4101 --seed 1001012 --deterministic --set laser.noise_stddev_m=0.02 --max-time 3696
# nearest: timeout, coverage 0.558 (bound 1.000)
gvdx explore --map soak-out/plans/plan-3.yaml --method nearest --start 4.650,1.250,-2.9637 --seed 1003030 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1006
# nearest: finished, coverage 0.958 (bound 1.000)
gvdx explore --map soak-out/plans/plan-4.yaml --method nearest --start 7.050,6.850,-2.5590 --seed 1004039 --deterministic --set laser.noise_stddev_m=0 --max-time 772
# nearest: timeout, coverage 0.757 (bound 1.000)
gvdx explore --map soak-out/plans/plan-4.yaml --method nearest --start 7.050,6.850,-2.5590 --seed 1004039 --deterministic --set laser.noise_stddev_m=0.02 --max-time 772
# nearest: finished, coverage 0.877 (bound 1.000)
gvdx explore --map soak-out/plans/plan-5.yaml --method nearest --start 12.450,6.550,0.6816 --seed 1005048 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1113
# nearest: timeout, coverage 0.926 (bound 0.970)
gvdx explore --map soak-out/plans/plan-6.yaml --method nearest --start 26.650,3.850,-2.0106 --seed 1006057 --deterministic --set laser.noise_stddev_m=0 --max-time 1806
# nearest: timeout, coverage 0.184 (bound 0.970)
gvdx explore --map soak-out/plans/plan-6.yaml --method nearest --start 26.650,3.850,-2.0106 --seed 1006057 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1806
# nearest: timeout, coverage 0.722 (bound 1.000)
gvdx explore --map soak-out/plans/plan-7.yaml --method nearest --start 40.950,4.850,-0.0510 --seed 1007066 --deterministic --set laser.noise_stddev_m=0.02 --max-time 4011
# nearest: timeout, coverage 0.628 (bound 1.000)
gvdx explore --map soak-out/plans/plan-8.yaml --method nearest --start 31.950,1.650,0.4334 --seed 1008075 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1499
# nearest: timeout, coverage 0.485 (bound 1.000)
gvdx explore --map soak-out/plans/plan-9.yaml --method nearest --start 12.950,22.750,2.4943 --seed 1009084 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1689
# nearest: finished, coverage 0.087 (bound 1.000)
gvdx explore --map soak-out/plans/plan-10.yaml --method nearest --start 8.750,32.950,3.0150 --seed 1010093 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2999
# nearest: timeout, coverage 0.708 (bound 1.000)
gvdx explore --map soak-out/plans/plan-11.yaml --method nearest --start 9.850,2.050,1.3235 --seed 1011102 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1714
# nearest: timeout, coverage 0.862 (bound 0.986)
gvdx explore --map soak-out/plans/plan-13.yaml --method nearest --start 1.250,4.650,2.8447 --seed 1013120 --deterministic --set laser.noise_stddev_m=0.02 --max-time 778
# nearest: timeout, coverage 0.564 (bound 1.000)
gvdx explore --map soak-out/plans/plan-14.yaml --method nearest --start 0.850,4.550,2.1492 --seed 1014129 --deterministic --set laser.noise_stddev_m=0.02 --max-time 804
# nearest: timeout, coverage 0.530 (bound 1.000)
gvdx explore --map soak-out/plans/plan-15.yaml --method nearest --start 27.950,1.650,-0.0051 --seed 1015138 --deterministic --set laser.noise_stddev_m=0.02 --max-time 3505
# nearest: timeout, coverage 0.907 (bound 1.000)
gvdx explore --map soak-out/plans/plan-16.yaml --method nearest --start 8.350,8.750,-0.8961 --seed 1016147 --deterministic --set laser.noise_stddev_m=0.02 --max-time 801
# nearest: timeout, coverage 0.674 (bound 1.000)
gvdx explore --map soak-out/plans/plan-17.yaml --method nearest --start 6.750,7.250,1.0326 --seed 1017156 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2986
# nearest: finished, coverage 0.934 (bound 1.000)
gvdx explore --map soak-out/plans/plan-18.yaml --method nearest --start 8.650,15.550,-1.5182 --seed 1018165 --deterministic --set laser.noise_stddev_m=0 --max-time 1108
# nearest: timeout, coverage 0.511 (bound 1.000)
gvdx explore --map soak-out/plans/plan-18.yaml --method nearest --start 8.650,15.550,-1.5182 --seed 1018165 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1108
# nearest: timeout, coverage 0.357 (bound 1.000)
gvdx explore --map soak-out/plans/plan-19.yaml --method nearest --start 10.750,23.750,-0.9670 --seed 1019174 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1509
# nearest: timeout, coverage 0.885 (bound 1.000)
gvdx explore --map soak-out/plans/plan-20.yaml --method nearest --start 11.750,3.950,0.5476 --seed 1020183 --deterministic --set laser.noise_stddev_m=0 --max-time 1978
# nearest: timeout, coverage 0.751 (bound 1.000)
gvdx explore --map soak-out/plans/plan-20.yaml --method nearest --start 11.750,3.950,0.5476 --seed 1020183 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1978
# nearest: timeout, coverage 0.978 (bound 1.000)
gvdx explore --map soak-out/plans/plan-21.yaml --method nearest --start 0.750,19.750,-2.2067 --seed 1021192 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1400
# nearest: timeout, coverage 0.790 (bound 1.000)
gvdx explore --map soak-out/plans/plan-22.yaml --method nearest --start 7.250,6.050,1.2808 --seed 1022201 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1180
# nearest: timeout, coverage 0.501 (bound 1.000)
gvdx explore --map soak-out/plans/plan-23.yaml --method nearest --start 14.950,27.950,2.0194 --seed 1023210 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2661
# nearest: timeout, coverage 0.901 (bound 1.000)
gvdx explore --map soak-out/plans/plan-24.yaml --method nearest --start 1.350,20.650,2.4314 --seed 1024219 --deterministic --set laser.noise_stddev_m=0 --max-time 1896
# nearest: timeout, coverage 0.222 (bound 1.000)
gvdx explore --map soak-out/plans/plan-24.yaml --method nearest --start 1.350,20.650,2.4314 --seed 1024219 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1896
# nearest: finished, coverage 0.852 (bound 1.000)
gvdx explore --map soak-out/plans/plan-25.yaml --method nearest --start 2.250,10.250,-0.2470 --seed 1025228 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1041
# nearest: timeout, coverage 0.754 (bound 1.000)
gvdx explore --map soak-out/plans/plan-26.yaml --method nearest --start 14.650,15.450,0.1520 --seed 1026237 --deterministic --set laser.noise_stddev_m=0.02 --max-time 3804
# nearest: timeout, coverage 0.588 (bound 1.000)
gvdx explore --map soak-out/plans/plan-27.yaml --method nearest --start 16.650,27.850,2.7533 --seed 1027246 --deterministic --set laser.noise_stddev_m=0.02 --max-time 2357
# nearest: timeout, coverage 0.694 (bound 1.000)
gvdx explore --map soak-out/plans/plan-28.yaml --method nearest --start 1.650,10.750,-2.7198 --seed 1028255 --deterministic --set laser.noise_stddev_m=0.02 --max-time 1472
# nearest: timeout, coverage 0.215 (bound 0.911)
gvdx explore --map soak-out/plans/plan-29.yaml --method nearest --start 0.550,13.550,-1.1872 --seed 1029264 --deterministic --set laser.noise_stddev_m=0.02 --max-time 4226
