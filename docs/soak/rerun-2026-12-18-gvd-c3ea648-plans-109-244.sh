# gvd: timeout, coverage 0.933 (bound 0.999)
gvdx explore --map plans/plan-2.yaml --method gvd --start 42.150,25.050,-1.7729 --seed 110002348 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=637 --max-time 4027
# gvd: timeout, coverage 0.949 (bound 0.962)
gvdx explore --map plans/plan-4.yaml --method gvd --start 11.550,7.650,-1.1684 --seed 110004366 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1196
# gvd: timeout, coverage 0.845 (bound 0.917)
gvdx explore --map plans/plan-7.yaml --method gvd --start 28.450,39.650,-2.3675 --seed 110007393 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=676 --max-time 4326
# gvd: finished, coverage 0.988 (bound 0.995)
gvdx explore --map plans/plan-13.yaml --method gvd --start 4.850,12.750,1.2947 --seed 110013447 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=381 --max-time 1703
# gvd: timeout, coverage 0.588 (bound 0.649)
gvdx explore --map plans/plan-18.yaml --method gvd --start 10.150,0.950,-1.5209 --seed 110018492 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1068
# gvd: timeout, coverage 0.622 (bound 0.886)
gvdx explore --map plans/plan-23.yaml --method gvd --start 1.350,8.150,-2.2729 --seed 110023537 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 817
# gvd: timeout, coverage 0.648 (bound 0.701)
gvdx explore --map plans/plan-27.yaml --method gvd --start 14.250,17.450,0.0983 --seed 110027573 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=641 --max-time 3858
# gvd: finished, coverage 0.933 (bound 0.997)
gvdx explore --map plans/plan-43.yaml --method gvd --start 4.150,27.950,-1.7424 --seed 110043717 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=584 --max-time 3337
# gvd: timeout, coverage 0.935 (bound 0.999)
gvdx explore --map plans/plan-48.yaml --method gvd --start 3.450,27.050,2.3718 --seed 110048762 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=480 --max-time 2543
# gvd: timeout, coverage 0.821 (bound 0.921)
gvdx explore --map plans/plan-57.yaml --method gvd --start 11.050,14.150,-1.5290 --seed 110057843 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1058
# gvd: finished, coverage 0.917 (bound 0.999)
gvdx explore --map plans/plan-68.yaml --method gvd --start 19.050,3.650,1.6859 --seed 110068942 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1198
# gvd: finished, coverage 0.785 (bound 0.999)
gvdx explore --map plans/plan-68.yaml --method gvd --start 19.050,3.650,1.6859 --seed 110068942 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1198
# gvd: timeout, coverage 0.932 (bound 0.995)
gvdx explore --map plans/plan-72.yaml --method gvd --start 23.250,1.050,0.4491 --seed 110072978 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=338 --max-time 1521
# gvd: timeout, coverage 0.835 (bound 0.893)
gvdx explore --map plans/plan-74.yaml --method gvd --start 31.050,3.550,1.5068 --seed 110074996 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=631 --max-time 3714
# gvd: timeout, coverage 0.873 (bound 1.000)
gvdx explore --map plans/plan-83.yaml --method gvd --start 10.150,20.250,-1.9165 --seed 110084077 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=351 --max-time 1638
# gvd: stuck, coverage 0.554 (bound 1.000)
gvdx explore --map plans/plan-83.yaml --method gvd --start 10.150,20.250,-1.9165 --seed 110084077 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=351 --max-time 1638
# gvd: timeout, coverage 0.952 (bound 1.000)
gvdx explore --map plans/plan-97.yaml --method gvd --start 31.050,19.750,-1.3332 --seed 110098203 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=641 --max-time 3849
# gvd: timeout, coverage 0.983 (bound 0.983)
gvdx explore --map plans/plan-102.yaml --method gvd --start 33.550,27.050,-2.2817 --seed 110103248 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=713 --max-time 4830
# gvd: timeout, coverage 0.330 (bound 0.592)
gvdx explore --map plans/plan-106.yaml --method gvd --start 10.650,9.350,-1.6803 --seed 110107284 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=547 --max-time 3117
# gvd: timeout, coverage 0.901 (bound 1.000)
gvdx explore --map plans/plan-119.yaml --method gvd --start 26.150,16.750,2.8948 --seed 110120401 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=341 --max-time 1554
# gvd: timeout, coverage 0.946 (bound 1.000)
gvdx explore --map plans/plan-129.yaml --method gvd --start 15.650,41.150,0.8424 --seed 110130491 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=618 --max-time 3762
# gvd: finished, coverage 0.989 (bound 0.997)
gvdx explore --map plans/plan-130.yaml --method gvd --start 10.250,11.050,-1.3065 --seed 110131500 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=380 --max-time 1764
# gvd: finished, coverage 0.937 (bound 0.996)
gvdx explore --map plans/plan-130.yaml --method gvd --start 10.250,11.050,-1.3065 --seed 110131500 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=380 --max-time 1764
# gvd: timeout, coverage 0.478 (bound 0.535)
gvdx explore --map plans/plan-132.yaml --method gvd --start 17.550,34.050,-2.7607 --seed 110133518 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=703 --max-time 4761
# gvd: timeout, coverage 0.585 (bound 0.709)
gvdx explore --map plans/plan-133.yaml --method gvd --start 46.250,31.350,-1.1753 --seed 110134527 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=781 --max-time 5739
# gvd: timeout, coverage 0.911 (bound 0.966)
gvdx explore --map plans/plan-135.yaml --method gvd --start 42.750,6.450,0.2661 --seed 110136545 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=680 --max-time 4380
