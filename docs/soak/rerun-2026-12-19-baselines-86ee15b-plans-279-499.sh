# nearest: timeout, coverage 0.920 (bound 0.992)
gvdx explore --map plans/plan-0.yaml --method nearest --start 8.950,4.650,2.4022 --seed 280000840 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=314 --max-time 1370
# greedy: timeout, coverage 0.791 (bound 0.992)
gvdx explore --map plans/plan-0.yaml --method greedy --start 8.950,4.650,2.4022 --seed 280000840 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=314 --max-time 1370
# mexplore: stuck, coverage 0.131 (bound 0.992)
gvdx explore --map plans/plan-0.yaml --method mexplore --start 8.950,4.650,2.4022 --seed 280000840 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=314 --max-time 1370
# rrt: timeout, coverage 0.905 (bound 0.992)
gvdx explore --map plans/plan-0.yaml --method rrt --start 8.950,4.650,2.4022 --seed 280000840 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=314 --max-time 1370
# nearest: timeout, coverage 0.268 (bound 0.304)
gvdx explore --map plans/plan-0.yaml --method nearest --start 8.950,4.650,2.4022 --seed 280000840 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=314 --max-time 1370
# greedy: timeout, coverage 0.267 (bound 0.304)
gvdx explore --map plans/plan-0.yaml --method greedy --start 8.950,4.650,2.4022 --seed 280000840 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=314 --max-time 1370
# mexplore: stuck, coverage 0.260 (bound 0.304)
gvdx explore --map plans/plan-0.yaml --method mexplore --start 8.950,4.650,2.4022 --seed 280000840 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=314 --max-time 1370
# rrt: timeout, coverage 0.267 (bound 0.304)
gvdx explore --map plans/plan-0.yaml --method rrt --start 8.950,4.650,2.4022 --seed 280000840 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=314 --max-time 1370
# greedy: timeout, coverage 0.705 (bound 0.808)
gvdx explore --map plans/plan-1.yaml --method greedy --start 14.950,12.750,0.4821 --seed 280001849 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=679 --max-time 4493
# rrt: timeout, coverage 0.720 (bound 0.808)
gvdx explore --map plans/plan-1.yaml --method rrt --start 14.950,12.750,0.4821 --seed 280001849 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=679 --max-time 4493
# mexplore: stuck, coverage 0.194 (bound 0.212)
gvdx explore --map plans/plan-1.yaml --method mexplore --start 14.950,12.750,0.4821 --seed 280001849 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=679 --max-time 4493
# greedy: stuck, coverage 0.963 (bound 1.000)
gvdx explore --map plans/plan-7.yaml --method greedy --start 4.550,10.950,2.9085 --seed 280007903 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 872
# greedy: timeout, coverage 0.981 (bound 1.000)
gvdx explore --map plans/plan-10.yaml --method greedy --start 10.250,13.050,-0.0360 --seed 280010930 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 882
# rrt: timeout, coverage 0.795 (bound 1.000)
gvdx explore --map plans/plan-10.yaml --method rrt --start 10.250,13.050,-0.0360 --seed 280010930 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 882
# rrt: timeout, coverage 0.758 (bound 1.000)
gvdx explore --map plans/plan-10.yaml --method rrt --start 10.250,13.050,-0.0360 --seed 280010930 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 882
# greedy: timeout, coverage 0.997 (bound 1.000)
gvdx explore --map plans/plan-11.yaml --method greedy --start 8.250,8.950,-0.2325 --seed 280011939 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=315 --max-time 1423
# greedy: timeout, coverage 0.932 (bound 1.000)
gvdx explore --map plans/plan-11.yaml --method greedy --start 8.250,8.950,-0.2325 --seed 280011939 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=315 --max-time 1423
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-12.yaml --method greedy --start 5.750,5.850,-3.0540 --seed 280012948 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1246
# greedy: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-14.yaml --method greedy --start 8.650,0.850,-1.8342 --seed 280014966 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=430 --max-time 2053
# greedy: timeout, coverage 0.953 (bound 1.000)
gvdx explore --map plans/plan-14.yaml --method greedy --start 8.650,0.850,-1.8342 --seed 280014966 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=430 --max-time 2053
# nearest: timeout, coverage 0.600 (bound 0.985)
gvdx explore --map plans/plan-15.yaml --method nearest --start 8.550,2.150,-2.6036 --seed 280015975 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=403 --max-time 1824
# greedy: timeout, coverage 0.913 (bound 0.985)
gvdx explore --map plans/plan-15.yaml --method greedy --start 8.550,2.150,-2.6036 --seed 280015975 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=403 --max-time 1824
# mexplore: stuck, coverage 0.822 (bound 0.985)
gvdx explore --map plans/plan-15.yaml --method mexplore --start 8.550,2.150,-2.6036 --seed 280015975 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=403 --max-time 1824
# rrt: timeout, coverage 0.912 (bound 0.985)
gvdx explore --map plans/plan-15.yaml --method rrt --start 8.550,2.150,-2.6036 --seed 280015975 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=403 --max-time 1824
# greedy: timeout, coverage 0.974 (bound 0.990)
gvdx explore --map plans/plan-16.yaml --method greedy --start 16.450,0.950,-2.7645 --seed 280016984 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=647 --max-time 3939
# mexplore: stuck, coverage 0.324 (bound 0.990)
gvdx explore --map plans/plan-16.yaml --method mexplore --start 16.450,0.950,-2.7645 --seed 280016984 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=647 --max-time 3939
# rrt: timeout, coverage 0.983 (bound 0.990)
gvdx explore --map plans/plan-16.yaml --method rrt --start 16.450,0.950,-2.7645 --seed 280016984 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=647 --max-time 3939
# nearest: timeout, coverage 0.817 (bound 0.889)
gvdx explore --map plans/plan-16.yaml --method nearest --start 16.450,0.950,-2.7645 --seed 280016984 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=647 --max-time 3939
# greedy: timeout, coverage 0.810 (bound 0.889)
gvdx explore --map plans/plan-16.yaml --method greedy --start 16.450,0.950,-2.7645 --seed 280016984 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=647 --max-time 3939
# mexplore: stuck, coverage 0.691 (bound 0.889)
gvdx explore --map plans/plan-16.yaml --method mexplore --start 16.450,0.950,-2.7645 --seed 280016984 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=647 --max-time 3939
# rrt: timeout, coverage 0.823 (bound 0.889)
gvdx explore --map plans/plan-16.yaml --method rrt --start 16.450,0.950,-2.7645 --seed 280016984 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=647 --max-time 3939
# greedy: timeout, coverage 0.985 (bound 1.000)
gvdx explore --map plans/plan-17.yaml --method greedy --start 2.150,56.450,-1.9766 --seed 280017993 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=685 --max-time 4443
# mexplore: stuck, coverage 0.467 (bound 1.000)
gvdx explore --map plans/plan-17.yaml --method mexplore --start 2.150,56.450,-1.9766 --seed 280017993 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=685 --max-time 4443
# greedy: timeout, coverage 0.933 (bound 1.000)
gvdx explore --map plans/plan-17.yaml --method greedy --start 2.150,56.450,-1.9766 --seed 280017993 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=685 --max-time 4443
# mexplore: stuck, coverage 0.768 (bound 1.000)
gvdx explore --map plans/plan-17.yaml --method mexplore --start 2.150,56.450,-1.9766 --seed 280017993 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=685 --max-time 4443
# rrt: timeout, coverage 0.948 (bound 1.000)
gvdx explore --map plans/plan-17.yaml --method rrt --start 2.150,56.450,-1.9766 --seed 280017993 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=685 --max-time 4443
# greedy: stuck, coverage 0.940 (bound 1.000)
gvdx explore --map plans/plan-20.yaml --method greedy --start 11.450,9.850,-0.7622 --seed 280021020 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 807
# greedy: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-22.yaml --method greedy --start 36.050,13.050,-2.0909 --seed 280023038 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=417 --max-time 1994
# nearest: stuck, coverage 0.792 (bound 0.834)
gvdx explore --map plans/plan-22.yaml --method nearest --start 36.050,13.050,-2.0909 --seed 280023038 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=417 --max-time 1994
# greedy: timeout, coverage 0.793 (bound 0.834)
gvdx explore --map plans/plan-22.yaml --method greedy --start 36.050,13.050,-2.0909 --seed 280023038 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=417 --max-time 1994
# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-26.yaml --method nearest --start 28.650,31.150,-1.7072 --seed 280027074 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=563 --max-time 3214
# greedy: timeout, coverage 0.932 (bound 1.000)
gvdx explore --map plans/plan-26.yaml --method greedy --start 28.650,31.150,-1.7072 --seed 280027074 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=563 --max-time 3214
# rrt: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-26.yaml --method rrt --start 28.650,31.150,-1.7072 --seed 280027074 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=563 --max-time 3214
# greedy: timeout, coverage 0.715 (bound 1.000)
gvdx explore --map plans/plan-26.yaml --method greedy --start 28.650,31.150,-1.7072 --seed 280027074 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=563 --max-time 3214
# rrt: timeout, coverage 0.898 (bound 1.000)
gvdx explore --map plans/plan-26.yaml --method rrt --start 28.650,31.150,-1.7072 --seed 280027074 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=563 --max-time 3214
# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-27.yaml --method nearest --start 2.250,20.050,-1.7560 --seed 280028083 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=425 --max-time 1967
# greedy: timeout, coverage 0.998 (bound 1.000)
gvdx explore --map plans/plan-27.yaml --method greedy --start 2.250,20.050,-1.7560 --seed 280028083 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=425 --max-time 1967
# nearest: timeout, coverage 0.865 (bound 1.000)
gvdx explore --map plans/plan-27.yaml --method nearest --start 2.250,20.050,-1.7560 --seed 280028083 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=425 --max-time 1967
# greedy: timeout, coverage 0.862 (bound 1.000)
gvdx explore --map plans/plan-27.yaml --method greedy --start 2.250,20.050,-1.7560 --seed 280028083 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=425 --max-time 1967
# mexplore: timeout, coverage 0.873 (bound 1.000)
gvdx explore --map plans/plan-27.yaml --method mexplore --start 2.250,20.050,-1.7560 --seed 280028083 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=425 --max-time 1967
# rrt: timeout, coverage 0.941 (bound 1.000)
gvdx explore --map plans/plan-27.yaml --method rrt --start 2.250,20.050,-1.7560 --seed 280028083 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=425 --max-time 1967
# nearest: timeout, coverage 0.982 (bound 1.000)
gvdx explore --map plans/plan-30.yaml --method nearest --start 6.150,21.150,0.1849 --seed 280031110 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=593 --max-time 3530
# greedy: timeout, coverage 0.935 (bound 1.000)
gvdx explore --map plans/plan-30.yaml --method greedy --start 6.150,21.150,0.1849 --seed 280031110 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=593 --max-time 3530
# mexplore: stuck, coverage 0.397 (bound 1.000)
gvdx explore --map plans/plan-30.yaml --method mexplore --start 6.150,21.150,0.1849 --seed 280031110 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=593 --max-time 3530
# rrt: finished, coverage 0.230 (bound 1.000)
gvdx explore --map plans/plan-30.yaml --method rrt --start 6.150,21.150,0.1849 --seed 280031110 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=593 --max-time 3530
# nearest: timeout, coverage 0.884 (bound 1.000)
gvdx explore --map plans/plan-30.yaml --method nearest --start 6.150,21.150,0.1849 --seed 280031110 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=593 --max-time 3530
# greedy: timeout, coverage 0.700 (bound 1.000)
gvdx explore --map plans/plan-30.yaml --method greedy --start 6.150,21.150,0.1849 --seed 280031110 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=593 --max-time 3530
# mexplore: stuck, coverage 0.365 (bound 1.000)
gvdx explore --map plans/plan-30.yaml --method mexplore --start 6.150,21.150,0.1849 --seed 280031110 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=593 --max-time 3530
# rrt: timeout, coverage 0.737 (bound 1.000)
gvdx explore --map plans/plan-30.yaml --method rrt --start 6.150,21.150,0.1849 --seed 280031110 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=593 --max-time 3530
# nearest: timeout, coverage 0.985 (bound 1.000)
gvdx explore --map plans/plan-32.yaml --method nearest --start 5.350,30.450,0.0668 --seed 280033128 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=537 --max-time 2802
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-32.yaml --method greedy --start 5.350,30.450,0.0668 --seed 280033128 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=537 --max-time 2802
# nearest: timeout, coverage 0.914 (bound 0.961)
gvdx explore --map plans/plan-32.yaml --method nearest --start 5.350,30.450,0.0668 --seed 280033128 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=537 --max-time 2802
# greedy: timeout, coverage 0.605 (bound 0.961)
gvdx explore --map plans/plan-32.yaml --method greedy --start 5.350,30.450,0.0668 --seed 280033128 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=537 --max-time 2802
# mexplore: stuck, coverage 0.469 (bound 0.961)
gvdx explore --map plans/plan-32.yaml --method mexplore --start 5.350,30.450,0.0668 --seed 280033128 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=537 --max-time 2802
# rrt: timeout, coverage 0.908 (bound 0.961)
gvdx explore --map plans/plan-32.yaml --method rrt --start 5.350,30.450,0.0668 --seed 280033128 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=537 --max-time 2802
# greedy: timeout, coverage 0.564 (bound 0.569)
gvdx explore --map plans/plan-34.yaml --method greedy --start 3.550,12.850,0.8999 --seed 280035146 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1132
# rrt: timeout, coverage 0.552 (bound 0.569)
gvdx explore --map plans/plan-34.yaml --method rrt --start 3.550,12.850,0.8999 --seed 280035146 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1132
# greedy: timeout, coverage 0.449 (bound 0.568)
gvdx explore --map plans/plan-34.yaml --method greedy --start 3.550,12.850,0.8999 --seed 280035146 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1132
# mexplore: stuck, coverage 0.420 (bound 0.568)
gvdx explore --map plans/plan-34.yaml --method mexplore --start 3.550,12.850,0.8999 --seed 280035146 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1132
# nearest: timeout, coverage 0.911 (bound 1.000)
gvdx explore --map plans/plan-35.yaml --method nearest --start 7.150,8.850,-1.5976 --seed 280036155 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=679 --max-time 4371
# greedy: timeout, coverage 0.919 (bound 1.000)
gvdx explore --map plans/plan-35.yaml --method greedy --start 7.150,8.850,-1.5976 --seed 280036155 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=679 --max-time 4371
# rrt: timeout, coverage 0.961 (bound 1.000)
gvdx explore --map plans/plan-35.yaml --method rrt --start 7.150,8.850,-1.5976 --seed 280036155 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=679 --max-time 4371
# nearest: timeout, coverage 0.888 (bound 1.000)
gvdx explore --map plans/plan-35.yaml --method nearest --start 7.150,8.850,-1.5976 --seed 280036155 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=679 --max-time 4371
# greedy: timeout, coverage 0.875 (bound 1.000)
gvdx explore --map plans/plan-35.yaml --method greedy --start 7.150,8.850,-1.5976 --seed 280036155 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=679 --max-time 4371
# rrt: timeout, coverage 0.877 (bound 1.000)
gvdx explore --map plans/plan-35.yaml --method rrt --start 7.150,8.850,-1.5976 --seed 280036155 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=679 --max-time 4371
# greedy: timeout, coverage 0.941 (bound 1.000)
gvdx explore --map plans/plan-36.yaml --method greedy --start 55.550,40.750,-1.4571 --seed 280037164 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=679 --max-time 4443
# rrt: finished, coverage 0.067 (bound 1.000)
gvdx explore --map plans/plan-36.yaml --method rrt --start 55.550,40.750,-1.4571 --seed 280037164 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=679 --max-time 4443
# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-38.yaml --method nearest --start 4.750,21.250,-0.5357 --seed 280039182 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=351 --max-time 1608
# greedy: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-38.yaml --method greedy --start 4.750,21.250,-0.5357 --seed 280039182 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=351 --max-time 1608
# rrt: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-38.yaml --method rrt --start 4.750,21.250,-0.5357 --seed 280039182 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=351 --max-time 1608
# nearest: timeout, coverage 0.886 (bound 1.000)
gvdx explore --map plans/plan-38.yaml --method nearest --start 4.750,21.250,-0.5357 --seed 280039182 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=351 --max-time 1608
# greedy: timeout, coverage 0.944 (bound 1.000)
gvdx explore --map plans/plan-38.yaml --method greedy --start 4.750,21.250,-0.5357 --seed 280039182 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=351 --max-time 1608
# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-43.yaml --method nearest --start 15.350,38.250,0.9820 --seed 280044227 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=701 --max-time 4707
# greedy: timeout, coverage 0.939 (bound 1.000)
gvdx explore --map plans/plan-43.yaml --method greedy --start 15.350,38.250,0.9820 --seed 280044227 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=701 --max-time 4707
# mexplore: stuck, coverage 0.569 (bound 1.000)
gvdx explore --map plans/plan-43.yaml --method mexplore --start 15.350,38.250,0.9820 --seed 280044227 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=701 --max-time 4707
# rrt: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-43.yaml --method rrt --start 15.350,38.250,0.9820 --seed 280044227 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=701 --max-time 4707
# nearest: timeout, coverage 0.916 (bound 0.971)
gvdx explore --map plans/plan-43.yaml --method nearest --start 15.350,38.250,0.9820 --seed 280044227 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=701 --max-time 4707
# greedy: timeout, coverage 0.748 (bound 0.971)
gvdx explore --map plans/plan-43.yaml --method greedy --start 15.350,38.250,0.9820 --seed 280044227 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=701 --max-time 4707
# rrt: timeout, coverage 0.905 (bound 0.971)
gvdx explore --map plans/plan-43.yaml --method rrt --start 15.350,38.250,0.9820 --seed 280044227 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=701 --max-time 4707
# greedy: timeout, coverage 0.960 (bound 0.998)
gvdx explore --map plans/plan-45.yaml --method greedy --start 47.650,0.650,1.5392 --seed 280046245 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=592 --max-time 3315
# mexplore: stuck, coverage 0.638 (bound 0.998)
gvdx explore --map plans/plan-45.yaml --method mexplore --start 47.650,0.650,1.5392 --seed 280046245 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=592 --max-time 3315
# rrt: timeout, coverage 0.871 (bound 0.998)
gvdx explore --map plans/plan-45.yaml --method rrt --start 47.650,0.650,1.5392 --seed 280046245 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=592 --max-time 3315
# nearest: timeout, coverage 0.702 (bound 0.761)
gvdx explore --map plans/plan-45.yaml --method nearest --start 47.650,0.650,1.5392 --seed 280046245 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=592 --max-time 3315
# greedy: timeout, coverage 0.472 (bound 0.761)
gvdx explore --map plans/plan-45.yaml --method greedy --start 47.650,0.650,1.5392 --seed 280046245 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=592 --max-time 3315
# mexplore: stuck, coverage 0.615 (bound 0.761)
gvdx explore --map plans/plan-45.yaml --method mexplore --start 47.650,0.650,1.5392 --seed 280046245 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=592 --max-time 3315
# rrt: timeout, coverage 0.454 (bound 0.761)
gvdx explore --map plans/plan-45.yaml --method rrt --start 47.650,0.650,1.5392 --seed 280046245 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=592 --max-time 3315
# greedy: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-47.yaml --method greedy --start 31.550,26.750,-3.1059 --seed 280048263 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=525 --max-time 2914
# nearest: timeout, coverage 0.930 (bound 0.983)
gvdx explore --map plans/plan-47.yaml --method nearest --start 31.550,26.750,-3.1059 --seed 280048263 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=525 --max-time 2914
# greedy: timeout, coverage 0.913 (bound 0.983)
gvdx explore --map plans/plan-47.yaml --method greedy --start 31.550,26.750,-3.1059 --seed 280048263 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=525 --max-time 2914
# mexplore: stuck, coverage 0.705 (bound 0.983)
gvdx explore --map plans/plan-47.yaml --method mexplore --start 31.550,26.750,-3.1059 --seed 280048263 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=525 --max-time 2914
# rrt: timeout, coverage 0.930 (bound 0.983)
gvdx explore --map plans/plan-47.yaml --method rrt --start 31.550,26.750,-3.1059 --seed 280048263 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=525 --max-time 2914
# greedy: timeout, coverage 0.998 (bound 1.000)
gvdx explore --map plans/plan-51.yaml --method greedy --start 16.850,18.750,-2.8342 --seed 280052299 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1348
# nearest: stuck, coverage 0.954 (bound 1.000)
gvdx explore --map plans/plan-51.yaml --method nearest --start 16.850,18.750,-2.8342 --seed 280052299 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1348
# greedy: timeout, coverage 0.952 (bound 1.000)
gvdx explore --map plans/plan-51.yaml --method greedy --start 16.850,18.750,-2.8342 --seed 280052299 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1348
# greedy: stuck, coverage 0.916 (bound 0.935)
gvdx explore --map plans/plan-52.yaml --method greedy --start 10.550,14.450,2.3849 --seed 280053308 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=354 --max-time 1655
# nearest: timeout, coverage 0.360 (bound 0.856)
gvdx explore --map plans/plan-52.yaml --method nearest --start 10.550,14.450,2.3849 --seed 280053308 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=354 --max-time 1655
# greedy: timeout, coverage 0.331 (bound 0.856)
gvdx explore --map plans/plan-52.yaml --method greedy --start 10.550,14.450,2.3849 --seed 280053308 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=354 --max-time 1655
# mexplore: stuck, coverage 0.717 (bound 0.856)
gvdx explore --map plans/plan-52.yaml --method mexplore --start 10.550,14.450,2.3849 --seed 280053308 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=354 --max-time 1655
# rrt: timeout, coverage 0.362 (bound 0.856)
gvdx explore --map plans/plan-52.yaml --method rrt --start 10.550,14.450,2.3849 --seed 280053308 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=354 --max-time 1655
# greedy: stuck, coverage 0.783 (bound 0.838)
gvdx explore --map plans/plan-54.yaml --method greedy --start 8.950,17.150,1.5147 --seed 280055326 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=356 --max-time 1594
# mexplore: stuck, coverage 0.766 (bound 0.838)
gvdx explore --map plans/plan-54.yaml --method mexplore --start 8.950,17.150,1.5147 --seed 280055326 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=356 --max-time 1594
# nearest: timeout, coverage 0.873 (bound 0.876)
gvdx explore --map plans/plan-56.yaml --method nearest --start 33.850,31.650,1.4407 --seed 280057344 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=623 --max-time 3850
# greedy: timeout, coverage 0.765 (bound 0.876)
gvdx explore --map plans/plan-56.yaml --method greedy --start 33.850,31.650,1.4407 --seed 280057344 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=623 --max-time 3850
# rrt: timeout, coverage 0.820 (bound 0.876)
gvdx explore --map plans/plan-56.yaml --method rrt --start 33.850,31.650,1.4407 --seed 280057344 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=623 --max-time 3850
# nearest: timeout, coverage 0.667 (bound 0.855)
gvdx explore --map plans/plan-56.yaml --method nearest --start 33.850,31.650,1.4407 --seed 280057344 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=623 --max-time 3850
# greedy: timeout, coverage 0.683 (bound 0.855)
gvdx explore --map plans/plan-56.yaml --method greedy --start 33.850,31.650,1.4407 --seed 280057344 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=623 --max-time 3850
# mexplore: stuck, coverage 0.348 (bound 0.855)
gvdx explore --map plans/plan-56.yaml --method mexplore --start 33.850,31.650,1.4407 --seed 280057344 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=623 --max-time 3850
# rrt: timeout, coverage 0.741 (bound 0.855)
gvdx explore --map plans/plan-56.yaml --method rrt --start 33.850,31.650,1.4407 --seed 280057344 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=623 --max-time 3850
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-57.yaml --method greedy --start 2.850,36.750,-0.8182 --seed 280058353 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=624 --max-time 3624
# rrt: timeout, coverage 0.815 (bound 1.000)
gvdx explore --map plans/plan-57.yaml --method rrt --start 2.850,36.750,-0.8182 --seed 280058353 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=624 --max-time 3624
# greedy: timeout, coverage 0.355 (bound 0.600)
gvdx explore --map plans/plan-57.yaml --method greedy --start 2.850,36.750,-0.8182 --seed 280058353 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=624 --max-time 3624
# rrt: timeout, coverage 0.554 (bound 0.600)
gvdx explore --map plans/plan-57.yaml --method rrt --start 2.850,36.750,-0.8182 --seed 280058353 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=624 --max-time 3624
# greedy: timeout, coverage 0.998 (bound 1.000)
gvdx explore --map plans/plan-58.yaml --method greedy --start 27.750,15.250,0.3293 --seed 280059362 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=445 --max-time 2143
# greedy: timeout, coverage 0.953 (bound 1.000)
gvdx explore --map plans/plan-58.yaml --method greedy --start 27.750,15.250,0.3293 --seed 280059362 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=445 --max-time 2143
# greedy: timeout, coverage 0.996 (bound 1.000)
gvdx explore --map plans/plan-59.yaml --method greedy --start 14.550,17.850,-1.2255 --seed 280060371 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=365 --max-time 1630
# greedy: timeout, coverage 0.932 (bound 1.000)
gvdx explore --map plans/plan-59.yaml --method greedy --start 14.550,17.850,-1.2255 --seed 280060371 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=365 --max-time 1630
# greedy: timeout, coverage 0.986 (bound 1.000)
gvdx explore --map plans/plan-60.yaml --method greedy --start 25.050,21.150,-1.9275 --seed 280061380 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=516 --max-time 2771
# mexplore: stuck, coverage 0.283 (bound 1.000)
gvdx explore --map plans/plan-60.yaml --method mexplore --start 25.050,21.150,-1.9275 --seed 280061380 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=516 --max-time 2771
# nearest: stuck, coverage 0.513 (bound 0.989)
gvdx explore --map plans/plan-60.yaml --method nearest --start 25.050,21.150,-1.9275 --seed 280061380 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=516 --max-time 2771
# greedy: timeout, coverage 0.920 (bound 0.989)
gvdx explore --map plans/plan-60.yaml --method greedy --start 25.050,21.150,-1.9275 --seed 280061380 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=516 --max-time 2771
# mexplore: stuck, coverage 0.106 (bound 0.989)
gvdx explore --map plans/plan-60.yaml --method mexplore --start 25.050,21.150,-1.9275 --seed 280061380 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=516 --max-time 2771
# rrt: timeout, coverage 0.793 (bound 0.989)
gvdx explore --map plans/plan-60.yaml --method rrt --start 25.050,21.150,-1.9275 --seed 280061380 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=516 --max-time 2771
# greedy: timeout, coverage 0.988 (bound 1.000)
gvdx explore --map plans/plan-61.yaml --method greedy --start 5.250,11.150,2.3465 --seed 280062389 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1240
# mexplore: stuck, coverage 0.647 (bound 1.000)
gvdx explore --map plans/plan-61.yaml --method mexplore --start 5.250,11.150,2.3465 --seed 280062389 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1240
# rrt: timeout, coverage 0.976 (bound 1.000)
gvdx explore --map plans/plan-61.yaml --method rrt --start 5.250,11.150,2.3465 --seed 280062389 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1240
# greedy: timeout, coverage 0.920 (bound 1.000)
gvdx explore --map plans/plan-61.yaml --method greedy --start 5.250,11.150,2.3465 --seed 280062389 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1240
# rrt: timeout, coverage 0.860 (bound 1.000)
gvdx explore --map plans/plan-61.yaml --method rrt --start 5.250,11.150,2.3465 --seed 280062389 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1240
# nearest: timeout, coverage 0.997 (bound 1.000)
gvdx explore --map plans/plan-64.yaml --method nearest --start 27.550,2.650,0.4577 --seed 280065416 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=580 --max-time 3317
# greedy: timeout, coverage 0.921 (bound 1.000)
gvdx explore --map plans/plan-64.yaml --method greedy --start 27.550,2.650,0.4577 --seed 280065416 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=580 --max-time 3317
# rrt: timeout, coverage 0.993 (bound 1.000)
gvdx explore --map plans/plan-64.yaml --method rrt --start 27.550,2.650,0.4577 --seed 280065416 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=580 --max-time 3317
# nearest: timeout, coverage 0.722 (bound 0.975)
gvdx explore --map plans/plan-64.yaml --method nearest --start 27.550,2.650,0.4577 --seed 280065416 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=580 --max-time 3317
# greedy: timeout, coverage 0.852 (bound 0.975)
gvdx explore --map plans/plan-64.yaml --method greedy --start 27.550,2.650,0.4577 --seed 280065416 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=580 --max-time 3317
# mexplore: stuck, coverage 0.636 (bound 0.975)
gvdx explore --map plans/plan-64.yaml --method mexplore --start 27.550,2.650,0.4577 --seed 280065416 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=580 --max-time 3317
# rrt: stuck, coverage 0.480 (bound 0.975)
gvdx explore --map plans/plan-64.yaml --method rrt --start 27.550,2.650,0.4577 --seed 280065416 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=580 --max-time 3317
# greedy: timeout, coverage 0.898 (bound 1.000)
gvdx explore --map plans/plan-65.yaml --method greedy --start 37.250,28.150,1.8663 --seed 280066425 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=712 --max-time 4812
# mexplore: stuck, coverage 0.090 (bound 1.000)
gvdx explore --map plans/plan-65.yaml --method mexplore --start 37.250,28.150,1.8663 --seed 280066425 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=712 --max-time 4812
# rrt: timeout, coverage 0.987 (bound 1.000)
gvdx explore --map plans/plan-65.yaml --method rrt --start 37.250,28.150,1.8663 --seed 280066425 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=712 --max-time 4812
# nearest: timeout, coverage 0.930 (bound 0.995)
gvdx explore --map plans/plan-65.yaml --method nearest --start 37.250,28.150,1.8663 --seed 280066425 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=712 --max-time 4812
# greedy: timeout, coverage 0.783 (bound 0.995)
gvdx explore --map plans/plan-65.yaml --method greedy --start 37.250,28.150,1.8663 --seed 280066425 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=712 --max-time 4812
# mexplore: stuck, coverage 0.419 (bound 0.995)
gvdx explore --map plans/plan-65.yaml --method mexplore --start 37.250,28.150,1.8663 --seed 280066425 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=712 --max-time 4812
# rrt: timeout, coverage 0.861 (bound 0.995)
gvdx explore --map plans/plan-65.yaml --method rrt --start 37.250,28.150,1.8663 --seed 280066425 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=712 --max-time 4812
# greedy: timeout, coverage 0.998 (bound 1.000)
gvdx explore --map plans/plan-66.yaml --method greedy --start 19.950,48.950,-3.0381 --seed 280067434 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=576 --max-time 3097
# greedy: timeout, coverage 0.951 (bound 1.000)
gvdx explore --map plans/plan-66.yaml --method greedy --start 19.950,48.950,-3.0381 --seed 280067434 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=576 --max-time 3097
# nearest: timeout, coverage 0.997 (bound 0.999)
gvdx explore --map plans/plan-67.yaml --method nearest --start 27.450,24.150,2.6710 --seed 280068443 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=619 --max-time 3561
# greedy: timeout, coverage 0.987 (bound 0.999)
gvdx explore --map plans/plan-67.yaml --method greedy --start 27.450,24.150,2.6710 --seed 280068443 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=619 --max-time 3561
# nearest: timeout, coverage 0.945 (bound 0.999)
gvdx explore --map plans/plan-67.yaml --method nearest --start 27.450,24.150,2.6710 --seed 280068443 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=619 --max-time 3561
# greedy: timeout, coverage 0.937 (bound 0.999)
gvdx explore --map plans/plan-67.yaml --method greedy --start 27.450,24.150,2.6710 --seed 280068443 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=619 --max-time 3561
# mexplore: timeout, coverage 0.870 (bound 0.999)
gvdx explore --map plans/plan-67.yaml --method mexplore --start 27.450,24.150,2.6710 --seed 280068443 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=619 --max-time 3561
# rrt: timeout, coverage 0.941 (bound 0.999)
gvdx explore --map plans/plan-67.yaml --method rrt --start 27.450,24.150,2.6710 --seed 280068443 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=619 --max-time 3561
# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-71.yaml --method nearest --start 31.850,1.750,-0.3432 --seed 280072479 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=404 --max-time 1910
# greedy: timeout, coverage 0.998 (bound 1.000)
gvdx explore --map plans/plan-71.yaml --method greedy --start 31.850,1.750,-0.3432 --seed 280072479 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=404 --max-time 1910
# greedy: timeout, coverage 0.931 (bound 1.000)
gvdx explore --map plans/plan-74.yaml --method greedy --start 7.650,11.950,-1.7932 --seed 280075506 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 868
# nearest: timeout, coverage 0.685 (bound 1.000)
gvdx explore --map plans/plan-75.yaml --method nearest --start 3.350,19.150,-2.7265 --seed 280076515 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=338 --max-time 1545
# greedy: timeout, coverage 0.599 (bound 1.000)
gvdx explore --map plans/plan-75.yaml --method greedy --start 3.350,19.150,-2.7265 --seed 280076515 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=338 --max-time 1545
# mexplore: finished, coverage 0.353 (bound 1.000)
gvdx explore --map plans/plan-75.yaml --method mexplore --start 3.350,19.150,-2.7265 --seed 280076515 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=338 --max-time 1545
# rrt: timeout, coverage 0.363 (bound 1.000)
gvdx explore --map plans/plan-75.yaml --method rrt --start 3.350,19.150,-2.7265 --seed 280076515 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=338 --max-time 1545
# greedy: timeout, coverage 0.142 (bound 0.165)
gvdx explore --map plans/plan-75.yaml --method greedy --start 3.350,19.150,-2.7265 --seed 280076515 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=338 --max-time 1545
# greedy: timeout, coverage 0.936 (bound 1.000)
gvdx explore --map plans/plan-78.yaml --method greedy --start 5.850,5.250,-0.6289 --seed 280079542 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1200
# greedy: timeout, coverage 0.920 (bound 0.987)
gvdx explore --map plans/plan-79.yaml --method greedy --start 12.150,2.450,0.6126 --seed 280080551 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 814
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-80.yaml --method greedy --start 4.050,18.750,-0.9062 --seed 280081560 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1307
# greedy: timeout, coverage 0.923 (bound 0.993)
gvdx explore --map plans/plan-80.yaml --method greedy --start 4.050,18.750,-0.9062 --seed 280081560 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1307
# greedy: timeout, coverage 0.728 (bound 1.000)
gvdx explore --map plans/plan-81.yaml --method greedy --start 6.750,12.750,-2.7318 --seed 280082569 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=321 --max-time 1414
# rrt: timeout, coverage 0.802 (bound 1.000)
gvdx explore --map plans/plan-81.yaml --method rrt --start 6.750,12.750,-2.7318 --seed 280082569 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=321 --max-time 1414
# nearest: stuck, coverage 0.714 (bound 1.000)
gvdx explore --map plans/plan-81.yaml --method nearest --start 6.750,12.750,-2.7318 --seed 280082569 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=321 --max-time 1414
# greedy: timeout, coverage 0.665 (bound 1.000)
gvdx explore --map plans/plan-81.yaml --method greedy --start 6.750,12.750,-2.7318 --seed 280082569 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=321 --max-time 1414
# mexplore: stuck, coverage 0.441 (bound 1.000)
gvdx explore --map plans/plan-81.yaml --method mexplore --start 6.750,12.750,-2.7318 --seed 280082569 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=321 --max-time 1414
# rrt: timeout, coverage 0.792 (bound 1.000)
gvdx explore --map plans/plan-81.yaml --method rrt --start 6.750,12.750,-2.7318 --seed 280082569 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=321 --max-time 1414
# mexplore: finished, coverage 0.718 (bound 0.997)
gvdx explore --map plans/plan-83.yaml --method mexplore --start 10.750,3.550,-1.7757 --seed 280084587 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 795
# mexplore: finished, coverage 0.611 (bound 0.995)
gvdx explore --map plans/plan-83.yaml --method mexplore --start 10.750,3.550,-1.7757 --seed 280084587 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 795
# rrt: finished, coverage 0.621 (bound 0.995)
gvdx explore --map plans/plan-83.yaml --method rrt --start 10.750,3.550,-1.7757 --seed 280084587 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 795
# greedy: stuck, coverage 0.985 (bound 1.000)
gvdx explore --map plans/plan-84.yaml --method greedy --start 45.850,7.850,0.5512 --seed 280085596 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=609 --max-time 3417
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-85.yaml --method greedy --start 7.650,25.150,-1.2234 --seed 280086605 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=301 --max-time 1292
# greedy: timeout, coverage 0.856 (bound 0.946)
gvdx explore --map plans/plan-85.yaml --method greedy --start 7.650,25.150,-1.2234 --seed 280086605 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=301 --max-time 1292
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-88.yaml --method greedy --start 37.150,10.750,-2.3824 --seed 280089632 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=550 --max-time 3152
# greedy: timeout, coverage 0.950 (bound 1.000)
gvdx explore --map plans/plan-88.yaml --method greedy --start 37.150,10.750,-2.3824 --seed 280089632 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=550 --max-time 3152
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-91.yaml --method greedy --start 15.650,11.350,2.7759 --seed 280092659 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=335 --max-time 1537
# greedy: timeout, coverage 0.547 (bound 0.588)
gvdx explore --map plans/plan-91.yaml --method greedy --start 15.650,11.350,2.7759 --seed 280092659 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=335 --max-time 1537
# mexplore: stuck, coverage 0.545 (bound 0.588)
gvdx explore --map plans/plan-91.yaml --method mexplore --start 15.650,11.350,2.7759 --seed 280092659 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=335 --max-time 1537
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-92.yaml --method greedy --start 12.550,6.550,1.2692 --seed 280093668 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 907
# mexplore: stuck, coverage 0.918 (bound 1.000)
gvdx explore --map plans/plan-92.yaml --method mexplore --start 12.550,6.550,1.2692 --seed 280093668 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 907
# rrt: finished, coverage 0.434 (bound 1.000)
gvdx explore --map plans/plan-92.yaml --method rrt --start 12.550,6.550,1.2692 --seed 280093668 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 907
# mexplore: stuck, coverage 0.795 (bound 1.000)
gvdx explore --map plans/plan-92.yaml --method mexplore --start 12.550,6.550,1.2692 --seed 280093668 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 907
# rrt: finished, coverage 0.353 (bound 1.000)
gvdx explore --map plans/plan-92.yaml --method rrt --start 12.550,6.550,1.2692 --seed 280093668 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 907
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-94.yaml --method greedy --start 5.150,2.050,2.2053 --seed 280095686 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1000
# rrt: timeout, coverage 0.950 (bound 1.000)
gvdx explore --map plans/plan-94.yaml --method rrt --start 5.150,2.050,2.2053 --seed 280095686 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1000
# greedy: timeout, coverage 0.913 (bound 1.000)
gvdx explore --map plans/plan-94.yaml --method greedy --start 5.150,2.050,2.2053 --seed 280095686 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1000
# rrt: timeout, coverage 0.886 (bound 1.000)
gvdx explore --map plans/plan-94.yaml --method rrt --start 5.150,2.050,2.2053 --seed 280095686 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1000
# greedy: timeout, coverage 0.983 (bound 1.000)
gvdx explore --map plans/plan-96.yaml --method greedy --start 48.350,33.650,2.3192 --seed 280097704 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=616 --max-time 3600
# rrt: timeout, coverage 0.577 (bound 1.000)
gvdx explore --map plans/plan-96.yaml --method rrt --start 48.350,33.650,2.3192 --seed 280097704 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=616 --max-time 3600
# nearest: stuck, coverage 0.929 (bound 0.992)
gvdx explore --map plans/plan-96.yaml --method nearest --start 48.350,33.650,2.3192 --seed 280097704 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=616 --max-time 3600
# greedy: timeout, coverage 0.916 (bound 0.992)
gvdx explore --map plans/plan-96.yaml --method greedy --start 48.350,33.650,2.3192 --seed 280097704 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=616 --max-time 3600
# mexplore: stuck, coverage 0.315 (bound 0.992)
gvdx explore --map plans/plan-96.yaml --method mexplore --start 48.350,33.650,2.3192 --seed 280097704 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=616 --max-time 3600
# rrt: timeout, coverage 0.892 (bound 0.992)
gvdx explore --map plans/plan-96.yaml --method rrt --start 48.350,33.650,2.3192 --seed 280097704 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=616 --max-time 3600
# greedy: timeout, coverage 0.997 (bound 1.000)
gvdx explore --map plans/plan-97.yaml --method greedy --start 16.750,2.250,0.5313 --seed 280098713 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=421 --max-time 2018
# nearest: timeout, coverage 0.902 (bound 0.969)
gvdx explore --map plans/plan-97.yaml --method nearest --start 16.750,2.250,0.5313 --seed 280098713 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=421 --max-time 2018
# greedy: timeout, coverage 0.880 (bound 0.969)
gvdx explore --map plans/plan-97.yaml --method greedy --start 16.750,2.250,0.5313 --seed 280098713 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=421 --max-time 2018
# mexplore: timeout, coverage 0.778 (bound 0.969)
gvdx explore --map plans/plan-97.yaml --method mexplore --start 16.750,2.250,0.5313 --seed 280098713 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=421 --max-time 2018
# rrt: timeout, coverage 0.891 (bound 0.969)
gvdx explore --map plans/plan-97.yaml --method rrt --start 16.750,2.250,0.5313 --seed 280098713 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=421 --max-time 2018
# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-100.yaml --method nearest --start 22.250,16.650,-0.7186 --seed 280101740 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=599 --max-time 3304
# greedy: timeout, coverage 0.885 (bound 1.000)
gvdx explore --map plans/plan-100.yaml --method greedy --start 22.250,16.650,-0.7186 --seed 280101740 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=599 --max-time 3304
# mexplore: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-100.yaml --method mexplore --start 22.250,16.650,-0.7186 --seed 280101740 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=599 --max-time 3304
# rrt: timeout, coverage 0.974 (bound 1.000)
gvdx explore --map plans/plan-100.yaml --method rrt --start 22.250,16.650,-0.7186 --seed 280101740 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=599 --max-time 3304
# nearest: timeout, coverage 0.905 (bound 1.000)
gvdx explore --map plans/plan-100.yaml --method nearest --start 22.250,16.650,-0.7186 --seed 280101740 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=599 --max-time 3304
# greedy: timeout, coverage 0.856 (bound 1.000)
gvdx explore --map plans/plan-100.yaml --method greedy --start 22.250,16.650,-0.7186 --seed 280101740 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=599 --max-time 3304
# mexplore: stuck, coverage 0.883 (bound 1.000)
gvdx explore --map plans/plan-100.yaml --method mexplore --start 22.250,16.650,-0.7186 --seed 280101740 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=599 --max-time 3304
# rrt: timeout, coverage 0.871 (bound 1.000)
gvdx explore --map plans/plan-100.yaml --method rrt --start 22.250,16.650,-0.7186 --seed 280101740 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=599 --max-time 3304
# mexplore: stuck, coverage 0.864 (bound 1.000)
gvdx explore --map plans/plan-104.yaml --method mexplore --start 3.350,8.650,-1.3243 --seed 280105776 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 784
# mexplore: stuck, coverage 0.771 (bound 1.000)
gvdx explore --map plans/plan-104.yaml --method mexplore --start 3.350,8.650,-1.3243 --seed 280105776 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 784
# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-105.yaml --method nearest --start 2.250,25.850,-2.5803 --seed 280106785 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=391 --max-time 1863
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-105.yaml --method greedy --start 2.250,25.850,-2.5803 --seed 280106785 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=391 --max-time 1863
# nearest: stuck, coverage 0.948 (bound 1.000)
gvdx explore --map plans/plan-105.yaml --method nearest --start 2.250,25.850,-2.5803 --seed 280106785 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=391 --max-time 1863
# greedy: timeout, coverage 0.947 (bound 1.000)
gvdx explore --map plans/plan-105.yaml --method greedy --start 2.250,25.850,-2.5803 --seed 280106785 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=391 --max-time 1863
# greedy: timeout, coverage 0.988 (bound 1.000)
gvdx explore --map plans/plan-107.yaml --method greedy --start 1.850,3.450,-2.1214 --seed 280108803 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=545 --max-time 3063
# nearest: timeout, coverage 0.895 (bound 0.998)
gvdx explore --map plans/plan-107.yaml --method nearest --start 1.850,3.450,-2.1214 --seed 280108803 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=545 --max-time 3063
# greedy: timeout, coverage 0.832 (bound 0.998)
gvdx explore --map plans/plan-107.yaml --method greedy --start 1.850,3.450,-2.1214 --seed 280108803 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=545 --max-time 3063
# greedy: stuck, coverage 0.985 (bound 1.000)
gvdx explore --map plans/plan-110.yaml --method greedy --start 15.250,21.750,-2.4308 --seed 280111830 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=632 --max-time 3732
# greedy: timeout, coverage 0.904 (bound 1.000)
gvdx explore --map plans/plan-111.yaml --method greedy --start 2.850,24.150,0.5282 --seed 280112839 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1212
# rrt: finished, coverage 0.100 (bound 1.000)
gvdx explore --map plans/plan-111.yaml --method rrt --start 2.850,24.150,0.5282 --seed 280112839 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1212
# nearest: stuck, coverage 0.891 (bound 0.980)
gvdx explore --map plans/plan-111.yaml --method nearest --start 2.850,24.150,0.5282 --seed 280112839 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1212
# greedy: stuck, coverage 0.771 (bound 0.980)
gvdx explore --map plans/plan-111.yaml --method greedy --start 2.850,24.150,0.5282 --seed 280112839 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1212
# greedy: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-112.yaml --method greedy --start 11.750,13.150,0.3948 --seed 280113848 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1244
# greedy: timeout, coverage 0.942 (bound 1.000)
gvdx explore --map plans/plan-112.yaml --method greedy --start 11.750,13.150,0.3948 --seed 280113848 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1244
# greedy: stuck, coverage 0.987 (bound 1.000)
gvdx explore --map plans/plan-115.yaml --method greedy --start 16.650,58.150,2.5264 --seed 280116875 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=673 --max-time 4290
# greedy: timeout, coverage 0.895 (bound 1.000)
gvdx explore --map plans/plan-117.yaml --method greedy --start 24.850,21.450,-1.9340 --seed 280118893 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=409 --max-time 2008
# rrt: timeout, coverage 0.902 (bound 1.000)
gvdx explore --map plans/plan-117.yaml --method rrt --start 24.850,21.450,-1.9340 --seed 280118893 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=409 --max-time 2008
# greedy: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-118.yaml --method greedy --start 45.550,6.650,-1.7314 --seed 280119902 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=561 --max-time 3057
# nearest: timeout, coverage 0.942 (bound 0.990)
gvdx explore --map plans/plan-118.yaml --method nearest --start 45.550,6.650,-1.7314 --seed 280119902 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=561 --max-time 3057
# greedy: timeout, coverage 0.670 (bound 0.990)
gvdx explore --map plans/plan-118.yaml --method greedy --start 45.550,6.650,-1.7314 --seed 280119902 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=561 --max-time 3057
# mexplore: stuck, coverage 0.725 (bound 0.990)
gvdx explore --map plans/plan-118.yaml --method mexplore --start 45.550,6.650,-1.7314 --seed 280119902 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=561 --max-time 3057
# rrt: timeout, coverage 0.936 (bound 0.990)
gvdx explore --map plans/plan-118.yaml --method rrt --start 45.550,6.650,-1.7314 --seed 280119902 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=561 --max-time 3057
# greedy: stuck, coverage 0.914 (bound 1.000)
gvdx explore --map plans/plan-119.yaml --method greedy --start 1.350,3.350,2.3081 --seed 280120911 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1116
# greedy: timeout, coverage 0.930 (bound 0.957)
gvdx explore --map plans/plan-121.yaml --method greedy --start 4.850,10.450,0.5996 --seed 280122929 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1073
# mexplore: stuck, coverage 0.366 (bound 0.957)
gvdx explore --map plans/plan-121.yaml --method mexplore --start 4.850,10.450,0.5996 --seed 280122929 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1073
# rrt: timeout, coverage 0.929 (bound 0.957)
gvdx explore --map plans/plan-121.yaml --method rrt --start 4.850,10.450,0.5996 --seed 280122929 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1073
# greedy: timeout, coverage 0.859 (bound 0.954)
gvdx explore --map plans/plan-121.yaml --method greedy --start 4.850,10.450,0.5996 --seed 280122929 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1073
# rrt: timeout, coverage 0.626 (bound 0.954)
gvdx explore --map plans/plan-121.yaml --method rrt --start 4.850,10.450,0.5996 --seed 280122929 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1073
# nearest: timeout, coverage 0.463 (bound 0.575)
gvdx explore --map plans/plan-122.yaml --method nearest --start 1.450,14.850,0.3202 --seed 280123938 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1054
# greedy: timeout, coverage 0.515 (bound 0.575)
gvdx explore --map plans/plan-122.yaml --method greedy --start 1.450,14.850,0.3202 --seed 280123938 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1054
# mexplore: stuck, coverage 0.465 (bound 0.575)
gvdx explore --map plans/plan-122.yaml --method mexplore --start 1.450,14.850,0.3202 --seed 280123938 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1054
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-125.yaml --method greedy --start 19.650,14.150,1.7688 --seed 280126965 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1343
# greedy: timeout, coverage 0.941 (bound 1.000)
gvdx explore --map plans/plan-125.yaml --method greedy --start 19.650,14.150,1.7688 --seed 280126965 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1343
# mexplore: stuck, coverage 0.488 (bound 1.000)
gvdx explore --map plans/plan-125.yaml --method mexplore --start 19.650,14.150,1.7688 --seed 280126965 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1343
# greedy: timeout, coverage 0.972 (bound 1.000)
gvdx explore --map plans/plan-126.yaml --method greedy --start 19.850,21.950,2.1959 --seed 280127974 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=599 --max-time 3383
# rrt: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-126.yaml --method rrt --start 19.850,21.950,2.1959 --seed 280127974 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=599 --max-time 3383
# greedy: timeout, coverage 0.942 (bound 1.000)
gvdx explore --map plans/plan-126.yaml --method greedy --start 19.850,21.950,2.1959 --seed 280127974 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=599 --max-time 3383
# mexplore: stuck, coverage 0.801 (bound 1.000)
gvdx explore --map plans/plan-126.yaml --method mexplore --start 19.850,21.950,2.1959 --seed 280127974 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=599 --max-time 3383
# rrt: timeout, coverage 0.945 (bound 1.000)
gvdx explore --map plans/plan-126.yaml --method rrt --start 19.850,21.950,2.1959 --seed 280127974 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=599 --max-time 3383
# nearest: timeout, coverage 0.714 (bound 1.000)
gvdx explore --map plans/plan-127.yaml --method nearest --start 24.250,1.250,1.2040 --seed 280128983 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=381 --max-time 1820
# greedy: timeout, coverage 0.527 (bound 1.000)
gvdx explore --map plans/plan-127.yaml --method greedy --start 24.250,1.250,1.2040 --seed 280128983 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=381 --max-time 1820
# mexplore: stuck, coverage 0.509 (bound 1.000)
gvdx explore --map plans/plan-127.yaml --method mexplore --start 24.250,1.250,1.2040 --seed 280128983 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=381 --max-time 1820
# rrt: finished, coverage 0.057 (bound 1.000)
gvdx explore --map plans/plan-127.yaml --method rrt --start 24.250,1.250,1.2040 --seed 280128983 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=381 --max-time 1820
# nearest: timeout, coverage 0.569 (bound 0.803)
gvdx explore --map plans/plan-127.yaml --method nearest --start 24.250,1.250,1.2040 --seed 280128983 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=381 --max-time 1820
# greedy: timeout, coverage 0.687 (bound 0.803)
gvdx explore --map plans/plan-127.yaml --method greedy --start 24.250,1.250,1.2040 --seed 280128983 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=381 --max-time 1820
# mexplore: stuck, coverage 0.459 (bound 0.803)
gvdx explore --map plans/plan-127.yaml --method mexplore --start 24.250,1.250,1.2040 --seed 280128983 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=381 --max-time 1820
# rrt: timeout, coverage 0.367 (bound 0.803)
gvdx explore --map plans/plan-127.yaml --method rrt --start 24.250,1.250,1.2040 --seed 280128983 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=381 --max-time 1820
# greedy: stuck, coverage 0.349 (bound 1.000)
gvdx explore --map plans/plan-128.yaml --method greedy --start 2.450,7.850,-2.9304 --seed 280129992 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 867
# mexplore: stuck, coverage 0.797 (bound 1.000)
gvdx explore --map plans/plan-128.yaml --method mexplore --start 2.450,7.850,-2.9304 --seed 280129992 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 867
# greedy: stuck, coverage 0.935 (bound 1.000)
gvdx explore --map plans/plan-130.yaml --method greedy --start 0.950,7.950,-0.5565 --seed 280132010 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 917
# nearest: timeout, coverage 0.888 (bound 0.924)
gvdx explore --map plans/plan-133.yaml --method nearest --start 40.850,4.950,-0.3707 --seed 280135037 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=443 --max-time 2144
# greedy: timeout, coverage 0.891 (bound 0.924)
gvdx explore --map plans/plan-133.yaml --method greedy --start 40.850,4.950,-0.3707 --seed 280135037 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=443 --max-time 2144
# nearest: stuck, coverage 0.273 (bound 0.301)
gvdx explore --map plans/plan-133.yaml --method nearest --start 40.850,4.950,-0.3707 --seed 280135037 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=443 --max-time 2144
# greedy: stuck, coverage 0.264 (bound 0.301)
gvdx explore --map plans/plan-133.yaml --method greedy --start 40.850,4.950,-0.3707 --seed 280135037 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=443 --max-time 2144
# mexplore: stuck, coverage 0.224 (bound 0.301)
gvdx explore --map plans/plan-133.yaml --method mexplore --start 40.850,4.950,-0.3707 --seed 280135037 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=443 --max-time 2144
# rrt: stuck, coverage 0.264 (bound 0.301)
gvdx explore --map plans/plan-133.yaml --method rrt --start 40.850,4.950,-0.3707 --seed 280135037 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=443 --max-time 2144
# greedy: timeout, coverage 0.591 (bound 0.602)
gvdx explore --map plans/plan-137.yaml --method greedy --start 20.450,58.550,-2.8681 --seed 280139073 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=749 --max-time 5316
# rrt: timeout, coverage 0.598 (bound 0.602)
gvdx explore --map plans/plan-137.yaml --method rrt --start 20.450,58.550,-2.8681 --seed 280139073 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=749 --max-time 5316
# nearest: stuck, coverage 0.498 (bound 0.531)
gvdx explore --map plans/plan-137.yaml --method nearest --start 20.450,58.550,-2.8681 --seed 280139073 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=749 --max-time 5316
# greedy: timeout, coverage 0.487 (bound 0.531)
gvdx explore --map plans/plan-137.yaml --method greedy --start 20.450,58.550,-2.8681 --seed 280139073 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=749 --max-time 5316
# rrt: timeout, coverage 0.493 (bound 0.531)
gvdx explore --map plans/plan-137.yaml --method rrt --start 20.450,58.550,-2.8681 --seed 280139073 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=749 --max-time 5316
# rrt: finished, coverage 0.631 (bound 1.000)
gvdx explore --map plans/plan-139.yaml --method rrt --start 8.450,22.850,-0.4676 --seed 280141091 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=374 --max-time 1780
# greedy: timeout, coverage 0.551 (bound 0.603)
gvdx explore --map plans/plan-139.yaml --method greedy --start 8.450,22.850,-0.4676 --seed 280141091 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=374 --max-time 1780
# nearest: timeout, coverage 0.891 (bound 0.933)
gvdx explore --map plans/plan-140.yaml --method nearest --start 22.550,14.750,2.3809 --seed 280142100 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=382 --max-time 1799
# greedy: timeout, coverage 0.848 (bound 0.933)
gvdx explore --map plans/plan-140.yaml --method greedy --start 22.550,14.750,2.3809 --seed 280142100 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=382 --max-time 1799
# rrt: timeout, coverage 0.920 (bound 0.933)
gvdx explore --map plans/plan-140.yaml --method rrt --start 22.550,14.750,2.3809 --seed 280142100 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=382 --max-time 1799
# nearest: stuck, coverage 0.531 (bound 0.583)
gvdx explore --map plans/plan-140.yaml --method nearest --start 22.550,14.750,2.3809 --seed 280142100 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=382 --max-time 1799
# greedy: stuck, coverage 0.384 (bound 0.583)
gvdx explore --map plans/plan-140.yaml --method greedy --start 22.550,14.750,2.3809 --seed 280142100 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=382 --max-time 1799
# mexplore: stuck, coverage 0.533 (bound 0.583)
gvdx explore --map plans/plan-140.yaml --method mexplore --start 22.550,14.750,2.3809 --seed 280142100 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=382 --max-time 1799
# rrt: stuck, coverage 0.527 (bound 0.583)
gvdx explore --map plans/plan-140.yaml --method rrt --start 22.550,14.750,2.3809 --seed 280142100 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=382 --max-time 1799
# nearest: timeout, coverage 0.993 (bound 1.000)
gvdx explore --map plans/plan-143.yaml --method nearest --start 2.950,12.650,2.1079 --seed 280145127 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=329 --max-time 1468
# greedy: stuck, coverage 0.583 (bound 1.000)
gvdx explore --map plans/plan-143.yaml --method greedy --start 2.950,12.650,2.1079 --seed 280145127 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=329 --max-time 1468
# rrt: timeout, coverage 0.642 (bound 1.000)
gvdx explore --map plans/plan-143.yaml --method rrt --start 2.950,12.650,2.1079 --seed 280145127 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=329 --max-time 1468
# greedy: timeout, coverage 0.905 (bound 1.000)
gvdx explore --map plans/plan-143.yaml --method greedy --start 2.950,12.650,2.1079 --seed 280145127 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=329 --max-time 1468
# rrt: finished, coverage 0.550 (bound 1.000)
gvdx explore --map plans/plan-143.yaml --method rrt --start 2.950,12.650,2.1079 --seed 280145127 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=329 --max-time 1468
# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-146.yaml --method nearest --start 10.450,17.950,2.8959 --seed 280148154 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=336 --max-time 1519
# greedy: timeout, coverage 0.942 (bound 1.000)
gvdx explore --map plans/plan-146.yaml --method greedy --start 10.450,17.950,2.8959 --seed 280148154 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=336 --max-time 1519
# mexplore: stuck, coverage 0.217 (bound 1.000)
gvdx explore --map plans/plan-146.yaml --method mexplore --start 10.450,17.950,2.8959 --seed 280148154 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=336 --max-time 1519
# rrt: timeout, coverage 0.913 (bound 1.000)
gvdx explore --map plans/plan-146.yaml --method rrt --start 10.450,17.950,2.8959 --seed 280148154 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=336 --max-time 1519
# nearest: timeout, coverage 0.821 (bound 0.985)
gvdx explore --map plans/plan-146.yaml --method nearest --start 10.450,17.950,2.8959 --seed 280148154 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=336 --max-time 1519
# greedy: timeout, coverage 0.638 (bound 0.985)
gvdx explore --map plans/plan-146.yaml --method greedy --start 10.450,17.950,2.8959 --seed 280148154 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=336 --max-time 1519
# mexplore: stuck, coverage 0.615 (bound 0.985)
gvdx explore --map plans/plan-146.yaml --method mexplore --start 10.450,17.950,2.8959 --seed 280148154 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=336 --max-time 1519
# rrt: timeout, coverage 0.776 (bound 0.985)
gvdx explore --map plans/plan-146.yaml --method rrt --start 10.450,17.950,2.8959 --seed 280148154 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=336 --max-time 1519
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-149.yaml --method greedy --start 2.650,48.050,-0.2058 --seed 280151181 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=633 --max-time 3772
# mexplore: stuck, coverage 0.690 (bound 0.780)
gvdx explore --map plans/plan-153.yaml --method mexplore --start 7.750,10.450,-1.0135 --seed 280155217 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 909
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-154.yaml --method greedy --start 5.850,13.250,-3.0608 --seed 280156226 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1175
# greedy: timeout, coverage 0.942 (bound 1.000)
gvdx explore --map plans/plan-154.yaml --method greedy --start 5.850,13.250,-3.0608 --seed 280156226 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1175
# greedy: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-156.yaml --method greedy --start 0.950,6.150,1.0604 --seed 280158244 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 909
# greedy: stuck, coverage 0.795 (bound 1.000)
gvdx explore --map plans/plan-156.yaml --method greedy --start 0.950,6.150,1.0604 --seed 280158244 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 909
# rrt: timeout, coverage 0.854 (bound 1.000)
gvdx explore --map plans/plan-156.yaml --method rrt --start 0.950,6.150,1.0604 --seed 280158244 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 909
# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-158.yaml --method nearest --start 8.050,3.250,-0.0550 --seed 280160262 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=322 --max-time 1410
# greedy: timeout, coverage 0.992 (bound 1.000)
gvdx explore --map plans/plan-158.yaml --method greedy --start 8.050,3.250,-0.0550 --seed 280160262 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=322 --max-time 1410
# greedy: timeout, coverage 0.926 (bound 1.000)
gvdx explore --map plans/plan-158.yaml --method greedy --start 8.050,3.250,-0.0550 --seed 280160262 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=322 --max-time 1410
# greedy: timeout, coverage 0.927 (bound 1.000)
gvdx explore --map plans/plan-162.yaml --method greedy --start 11.550,5.350,2.8530 --seed 280164298 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1032
# greedy: timeout, coverage 0.897 (bound 1.000)
gvdx explore --map plans/plan-165.yaml --method greedy --start 12.450,13.050,-2.4049 --seed 280167325 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1141
# rrt: timeout, coverage 0.681 (bound 1.000)
gvdx explore --map plans/plan-165.yaml --method rrt --start 12.450,13.050,-2.4049 --seed 280167325 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1141
# greedy: timeout, coverage 0.856 (bound 1.000)
gvdx explore --map plans/plan-165.yaml --method greedy --start 12.450,13.050,-2.4049 --seed 280167325 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1141
# rrt: timeout, coverage 0.435 (bound 1.000)
gvdx explore --map plans/plan-165.yaml --method rrt --start 12.450,13.050,-2.4049 --seed 280167325 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1141
# greedy: timeout, coverage 0.971 (bound 1.000)
gvdx explore --map plans/plan-170.yaml --method greedy --start 1.650,2.850,-0.4648 --seed 280172370 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1068
# greedy: timeout, coverage 0.884 (bound 0.999)
gvdx explore --map plans/plan-170.yaml --method greedy --start 1.650,2.850,-0.4648 --seed 280172370 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1068
# greedy: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-174.yaml --method greedy --start 32.050,11.150,1.6902 --seed 280176406 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=407 --max-time 1989
# greedy: timeout, coverage 0.929 (bound 0.999)
gvdx explore --map plans/plan-174.yaml --method greedy --start 32.050,11.150,1.6902 --seed 280176406 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=407 --max-time 1989
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-175.yaml --method greedy --start 8.250,15.050,-2.1734 --seed 280177415 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1213
# greedy: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-176.yaml --method greedy --start 7.150,22.550,1.4143 --seed 280178424 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=370 --max-time 1739
# greedy: timeout, coverage 0.801 (bound 0.850)
gvdx explore --map plans/plan-176.yaml --method greedy --start 7.150,22.550,1.4143 --seed 280178424 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=370 --max-time 1739
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-177.yaml --method greedy --start 15.250,3.950,1.5269 --seed 280179433 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1181
# greedy: timeout, coverage 0.945 (bound 1.000)
gvdx explore --map plans/plan-177.yaml --method greedy --start 15.250,3.950,1.5269 --seed 280179433 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1181
# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-178.yaml --method nearest --start 21.550,40.850,1.2683 --seed 280180442 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=653 --max-time 4020
# greedy: timeout, coverage 0.908 (bound 1.000)
gvdx explore --map plans/plan-178.yaml --method greedy --start 21.550,40.850,1.2683 --seed 280180442 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=653 --max-time 4020
# rrt: timeout, coverage 0.841 (bound 1.000)
gvdx explore --map plans/plan-178.yaml --method rrt --start 21.550,40.850,1.2683 --seed 280180442 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=653 --max-time 4020
# nearest: timeout, coverage 0.566 (bound 0.693)
gvdx explore --map plans/plan-178.yaml --method nearest --start 21.550,40.850,1.2683 --seed 280180442 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=653 --max-time 4020
# greedy: timeout, coverage 0.621 (bound 0.693)
gvdx explore --map plans/plan-178.yaml --method greedy --start 21.550,40.850,1.2683 --seed 280180442 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=653 --max-time 4020
# mexplore: stuck, coverage 0.519 (bound 0.693)
gvdx explore --map plans/plan-178.yaml --method mexplore --start 21.550,40.850,1.2683 --seed 280180442 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=653 --max-time 4020
# rrt: timeout, coverage 0.625 (bound 0.693)
gvdx explore --map plans/plan-178.yaml --method rrt --start 21.550,40.850,1.2683 --seed 280180442 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=653 --max-time 4020
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-179.yaml --method greedy --start 5.850,10.650,-1.3710 --seed 280181451 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=308 --max-time 1376
# greedy: timeout, coverage 0.861 (bound 0.929)
gvdx explore --map plans/plan-179.yaml --method greedy --start 5.850,10.650,-1.3710 --seed 280181451 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=308 --max-time 1376
# rrt: timeout, coverage 0.855 (bound 0.929)
gvdx explore --map plans/plan-179.yaml --method rrt --start 5.850,10.650,-1.3710 --seed 280181451 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=308 --max-time 1376
# nearest: timeout, coverage 0.993 (bound 1.000)
gvdx explore --map plans/plan-180.yaml --method nearest --start 8.250,4.050,0.0926 --seed 280182460 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1239
# rrt: timeout, coverage 0.899 (bound 1.000)
gvdx explore --map plans/plan-180.yaml --method rrt --start 8.250,4.050,0.0926 --seed 280182460 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1239
# nearest: timeout, coverage 0.861 (bound 0.993)
gvdx explore --map plans/plan-180.yaml --method nearest --start 8.250,4.050,0.0926 --seed 280182460 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1239
# greedy: timeout, coverage 0.848 (bound 0.993)
gvdx explore --map plans/plan-180.yaml --method greedy --start 8.250,4.050,0.0926 --seed 280182460 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1239
# rrt: timeout, coverage 0.887 (bound 0.993)
gvdx explore --map plans/plan-180.yaml --method rrt --start 8.250,4.050,0.0926 --seed 280182460 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1239
# greedy: timeout, coverage 0.993 (bound 0.998)
gvdx explore --map plans/plan-183.yaml --method greedy --start 3.350,16.750,-0.2163 --seed 280185487 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1300
# mexplore: stuck, coverage 0.625 (bound 0.998)
gvdx explore --map plans/plan-183.yaml --method mexplore --start 3.350,16.750,-0.2163 --seed 280185487 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1300
# rrt: finished, coverage 0.983 (bound 0.998)
gvdx explore --map plans/plan-183.yaml --method rrt --start 3.350,16.750,-0.2163 --seed 280185487 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1300
# greedy: timeout, coverage 0.933 (bound 0.998)
gvdx explore --map plans/plan-183.yaml --method greedy --start 3.350,16.750,-0.2163 --seed 280185487 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1300
# rrt: finished, coverage 0.925 (bound 0.998)
gvdx explore --map plans/plan-183.yaml --method rrt --start 3.350,16.750,-0.2163 --seed 280185487 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1300
# greedy: timeout, coverage 0.995 (bound 1.000)
gvdx explore --map plans/plan-186.yaml --method greedy --start 33.050,31.450,1.7892 --seed 280188514 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=521 --max-time 2864
# nearest: timeout, coverage 0.939 (bound 0.998)
gvdx explore --map plans/plan-186.yaml --method nearest --start 33.050,31.450,1.7892 --seed 280188514 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=521 --max-time 2864
# greedy: timeout, coverage 0.934 (bound 0.998)
gvdx explore --map plans/plan-186.yaml --method greedy --start 33.050,31.450,1.7892 --seed 280188514 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=521 --max-time 2864
# mexplore: stuck, coverage 0.575 (bound 0.998)
gvdx explore --map plans/plan-186.yaml --method mexplore --start 33.050,31.450,1.7892 --seed 280188514 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=521 --max-time 2864
# rrt: timeout, coverage 0.927 (bound 0.998)
gvdx explore --map plans/plan-186.yaml --method rrt --start 33.050,31.450,1.7892 --seed 280188514 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=521 --max-time 2864
# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-188.yaml --method nearest --start 29.050,12.650,0.5167 --seed 280190532 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=611 --max-time 3683
# greedy: timeout, coverage 0.926 (bound 1.000)
gvdx explore --map plans/plan-188.yaml --method greedy --start 29.050,12.650,0.5167 --seed 280190532 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=611 --max-time 3683
# rrt: timeout, coverage 0.987 (bound 1.000)
gvdx explore --map plans/plan-188.yaml --method rrt --start 29.050,12.650,0.5167 --seed 280190532 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=611 --max-time 3683
# nearest: timeout, coverage 0.933 (bound 1.000)
gvdx explore --map plans/plan-188.yaml --method nearest --start 29.050,12.650,0.5167 --seed 280190532 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=611 --max-time 3683
# greedy: timeout, coverage 0.866 (bound 1.000)
gvdx explore --map plans/plan-188.yaml --method greedy --start 29.050,12.650,0.5167 --seed 280190532 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=611 --max-time 3683
# mexplore: stuck, coverage 0.640 (bound 1.000)
gvdx explore --map plans/plan-188.yaml --method mexplore --start 29.050,12.650,0.5167 --seed 280190532 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=611 --max-time 3683
# rrt: timeout, coverage 0.932 (bound 1.000)
gvdx explore --map plans/plan-188.yaml --method rrt --start 29.050,12.650,0.5167 --seed 280190532 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=611 --max-time 3683
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-192.yaml --method greedy --start 24.550,15.050,0.2012 --seed 280194568 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=321 --max-time 1459
# rrt: finished, coverage 0.986 (bound 1.000)
gvdx explore --map plans/plan-192.yaml --method rrt --start 24.550,15.050,0.2012 --seed 280194568 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=321 --max-time 1459
# greedy: timeout, coverage 0.991 (bound 1.000)
gvdx explore --map plans/plan-194.yaml --method greedy --start 34.950,2.350,-1.2691 --seed 280196586 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=482 --max-time 2461
# rrt: timeout, coverage 0.965 (bound 1.000)
gvdx explore --map plans/plan-194.yaml --method rrt --start 34.950,2.350,-1.2691 --seed 280196586 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=482 --max-time 2461
# nearest: stuck, coverage 0.761 (bound 0.823)
gvdx explore --map plans/plan-194.yaml --method nearest --start 34.950,2.350,-1.2691 --seed 280196586 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=482 --max-time 2461
# greedy: timeout, coverage 0.760 (bound 0.823)
gvdx explore --map plans/plan-194.yaml --method greedy --start 34.950,2.350,-1.2691 --seed 280196586 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=482 --max-time 2461
# rrt: timeout, coverage 0.738 (bound 0.823)
gvdx explore --map plans/plan-194.yaml --method rrt --start 34.950,2.350,-1.2691 --seed 280196586 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=482 --max-time 2461
# nearest: timeout, coverage 0.995 (bound 1.000)
gvdx explore --map plans/plan-196.yaml --method nearest --start 24.350,14.250,1.5149 --seed 280198604 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=326 --max-time 1488
# greedy: timeout, coverage 0.965 (bound 1.000)
gvdx explore --map plans/plan-196.yaml --method greedy --start 24.350,14.250,1.5149 --seed 280198604 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=326 --max-time 1488
# mexplore: finished, coverage 0.652 (bound 1.000)
gvdx explore --map plans/plan-196.yaml --method mexplore --start 24.350,14.250,1.5149 --seed 280198604 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=326 --max-time 1488
# rrt: timeout, coverage 0.688 (bound 1.000)
gvdx explore --map plans/plan-196.yaml --method rrt --start 24.350,14.250,1.5149 --seed 280198604 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=326 --max-time 1488
# mexplore: stuck, coverage 0.539 (bound 0.990)
gvdx explore --map plans/plan-197.yaml --method mexplore --start 11.050,19.450,-0.5455 --seed 280199613 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1338
# nearest: timeout, coverage 0.869 (bound 1.000)
gvdx explore --map plans/plan-198.yaml --method nearest --start 3.950,15.250,-0.8373 --seed 280200622 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1112
# greedy: timeout, coverage 0.662 (bound 1.000)
gvdx explore --map plans/plan-198.yaml --method greedy --start 3.950,15.250,-0.8373 --seed 280200622 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1112
# mexplore: stuck, coverage 0.558 (bound 1.000)
gvdx explore --map plans/plan-198.yaml --method mexplore --start 3.950,15.250,-0.8373 --seed 280200622 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1112
# rrt: timeout, coverage 0.665 (bound 1.000)
gvdx explore --map plans/plan-198.yaml --method rrt --start 3.950,15.250,-0.8373 --seed 280200622 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1112
# nearest: timeout, coverage 0.769 (bound 1.000)
gvdx explore --map plans/plan-198.yaml --method nearest --start 3.950,15.250,-0.8373 --seed 280200622 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1112
# greedy: timeout, coverage 0.589 (bound 1.000)
gvdx explore --map plans/plan-198.yaml --method greedy --start 3.950,15.250,-0.8373 --seed 280200622 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1112
# mexplore: stuck, coverage 0.485 (bound 1.000)
gvdx explore --map plans/plan-198.yaml --method mexplore --start 3.950,15.250,-0.8373 --seed 280200622 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1112
# rrt: timeout, coverage 0.518 (bound 1.000)
gvdx explore --map plans/plan-198.yaml --method rrt --start 3.950,15.250,-0.8373 --seed 280200622 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1112
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-199.yaml --method greedy --start 9.650,12.550,2.5484 --seed 280201631 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1149
# greedy: timeout, coverage 0.941 (bound 1.000)
gvdx explore --map plans/plan-199.yaml --method greedy --start 9.650,12.550,2.5484 --seed 280201631 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1149
# greedy: timeout, coverage 0.902 (bound 0.908)
gvdx explore --map plans/plan-200.yaml --method greedy --start 5.650,9.950,-1.6439 --seed 280202640 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=323 --max-time 1475
# greedy: timeout, coverage 0.849 (bound 0.908)
gvdx explore --map plans/plan-200.yaml --method greedy --start 5.650,9.950,-1.6439 --seed 280202640 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=323 --max-time 1475
# mexplore: stuck, coverage 0.580 (bound 1.000)
gvdx explore --map plans/plan-201.yaml --method mexplore --start 13.550,2.350,0.1832 --seed 280203649 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 836
# mexplore: stuck, coverage 0.514 (bound 1.000)
gvdx explore --map plans/plan-201.yaml --method mexplore --start 13.550,2.350,0.1832 --seed 280203649 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 836
# greedy: timeout, coverage 0.839 (bound 0.939)
gvdx explore --map plans/plan-203.yaml --method greedy --start 5.950,28.650,-1.8032 --seed 280205667 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=327 --max-time 1456
# mexplore: stuck, coverage 0.848 (bound 0.939)
gvdx explore --map plans/plan-203.yaml --method mexplore --start 5.950,28.650,-1.8032 --seed 280205667 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=327 --max-time 1456
# mexplore: stuck, coverage 0.423 (bound 1.000)
gvdx explore --map plans/plan-204.yaml --method mexplore --start 8.950,6.750,2.0058 --seed 280206676 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 884
# rrt: finished, coverage 0.830 (bound 1.000)
gvdx explore --map plans/plan-204.yaml --method rrt --start 8.950,6.750,2.0058 --seed 280206676 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 884
# greedy: timeout, coverage 0.998 (bound 1.000)
gvdx explore --map plans/plan-206.yaml --method greedy --start 8.150,11.750,1.0067 --seed 280208694 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1037
# rrt: timeout, coverage 0.884 (bound 1.000)
gvdx explore --map plans/plan-206.yaml --method rrt --start 8.150,11.750,1.0067 --seed 280208694 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1037
# greedy: timeout, coverage 0.991 (bound 1.000)
gvdx explore --map plans/plan-208.yaml --method greedy --start 9.550,3.150,-0.3940 --seed 280210712 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 955
# greedy: timeout, coverage 0.893 (bound 0.999)
gvdx explore --map plans/plan-208.yaml --method greedy --start 9.550,3.150,-0.3940 --seed 280210712 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 955
# mexplore: stuck, coverage 0.794 (bound 0.999)
gvdx explore --map plans/plan-208.yaml --method mexplore --start 9.550,3.150,-0.3940 --seed 280210712 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 955
# nearest: timeout, coverage 0.949 (bound 1.000)
gvdx explore --map plans/plan-209.yaml --method nearest --start 5.050,7.450,-1.8660 --seed 280211721 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1121
# greedy: timeout, coverage 0.944 (bound 1.000)
gvdx explore --map plans/plan-209.yaml --method greedy --start 5.050,7.450,-1.8660 --seed 280211721 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1121
# mexplore: stuck, coverage 0.795 (bound 1.000)
gvdx explore --map plans/plan-209.yaml --method mexplore --start 5.050,7.450,-1.8660 --seed 280211721 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1121
# rrt: timeout, coverage 0.755 (bound 1.000)
gvdx explore --map plans/plan-209.yaml --method rrt --start 5.050,7.450,-1.8660 --seed 280211721 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1121
# nearest: timeout, coverage 0.656 (bound 0.731)
gvdx explore --map plans/plan-209.yaml --method nearest --start 5.050,7.450,-1.8660 --seed 280211721 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1121
# greedy: timeout, coverage 0.652 (bound 0.731)
gvdx explore --map plans/plan-209.yaml --method greedy --start 5.050,7.450,-1.8660 --seed 280211721 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1121
# rrt: timeout, coverage 0.618 (bound 0.731)
gvdx explore --map plans/plan-209.yaml --method rrt --start 5.050,7.450,-1.8660 --seed 280211721 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1121
# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-210.yaml --method nearest --start 36.850,34.550,3.0779 --seed 280212730 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=668 --max-time 4362
# greedy: timeout, coverage 0.918 (bound 1.000)
gvdx explore --map plans/plan-210.yaml --method greedy --start 36.850,34.550,3.0779 --seed 280212730 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=668 --max-time 4362
# mexplore: stuck, coverage 0.652 (bound 1.000)
gvdx explore --map plans/plan-210.yaml --method mexplore --start 36.850,34.550,3.0779 --seed 280212730 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=668 --max-time 4362
# rrt: timeout, coverage 0.970 (bound 1.000)
gvdx explore --map plans/plan-210.yaml --method rrt --start 36.850,34.550,3.0779 --seed 280212730 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=668 --max-time 4362
# nearest: timeout, coverage 0.722 (bound 0.788)
gvdx explore --map plans/plan-210.yaml --method nearest --start 36.850,34.550,3.0779 --seed 280212730 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=668 --max-time 4362
# greedy: stuck, coverage 0.185 (bound 0.788)
gvdx explore --map plans/plan-210.yaml --method greedy --start 36.850,34.550,3.0779 --seed 280212730 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=668 --max-time 4362
# mexplore: stuck, coverage 0.673 (bound 0.788)
gvdx explore --map plans/plan-210.yaml --method mexplore --start 36.850,34.550,3.0779 --seed 280212730 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=668 --max-time 4362
# rrt: stuck, coverage 0.685 (bound 0.788)
gvdx explore --map plans/plan-210.yaml --method rrt --start 36.850,34.550,3.0779 --seed 280212730 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=668 --max-time 4362
# rrt: finished, coverage 0.926 (bound 1.000)
gvdx explore --map plans/plan-211.yaml --method rrt --start 10.450,1.650,-2.5519 --seed 280213739 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=363 --max-time 1663
# greedy: stuck, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-215.yaml --method greedy --start 11.950,1.650,0.3371 --seed 280217775 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=315 --max-time 1369
# nearest: stuck, coverage 0.978 (bound 1.000)
gvdx explore --map plans/plan-215.yaml --method nearest --start 11.950,1.650,0.3371 --seed 280217775 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=315 --max-time 1369
# greedy: stuck, coverage 0.979 (bound 1.000)
gvdx explore --map plans/plan-215.yaml --method greedy --start 11.950,1.650,0.3371 --seed 280217775 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=315 --max-time 1369
# nearest: timeout, coverage 0.988 (bound 1.000)
gvdx explore --map plans/plan-216.yaml --method nearest --start 3.350,5.650,-0.0565 --seed 280218784 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1095
# greedy: timeout, coverage 0.934 (bound 1.000)
gvdx explore --map plans/plan-217.yaml --method greedy --start 3.250,10.150,-2.0905 --seed 280219793 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1262
# greedy: timeout, coverage 0.998 (bound 1.000)
gvdx explore --map plans/plan-218.yaml --method greedy --start 27.550,32.750,2.8525 --seed 280220802 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=579 --max-time 3249
# greedy: timeout, coverage 0.952 (bound 1.000)
gvdx explore --map plans/plan-218.yaml --method greedy --start 27.550,32.750,2.8525 --seed 280220802 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=579 --max-time 3249
# greedy: timeout, coverage 0.979 (bound 1.000)
gvdx explore --map plans/plan-219.yaml --method greedy --start 4.050,35.950,-0.3675 --seed 280221811 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=707 --max-time 4749
# rrt: finished, coverage 0.005 (bound 1.000)
gvdx explore --map plans/plan-219.yaml --method rrt --start 4.050,35.950,-0.3675 --seed 280221811 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=707 --max-time 4749
# nearest: timeout, coverage 0.943 (bound 1.000)
gvdx explore --map plans/plan-219.yaml --method nearest --start 4.050,35.950,-0.3675 --seed 280221811 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=707 --max-time 4749
# greedy: timeout, coverage 0.923 (bound 1.000)
gvdx explore --map plans/plan-219.yaml --method greedy --start 4.050,35.950,-0.3675 --seed 280221811 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=707 --max-time 4749
# rrt: finished, coverage 0.005 (bound 1.000)
gvdx explore --map plans/plan-219.yaml --method rrt --start 4.050,35.950,-0.3675 --seed 280221811 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=707 --max-time 4749
