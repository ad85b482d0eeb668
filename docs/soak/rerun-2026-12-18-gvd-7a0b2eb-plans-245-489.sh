# gvd: stuck, coverage 0.298 (bound 0.372)
gvdx explore --map plans/plan-3.yaml --method gvd --start 5.450,11.650,-2.0287 --seed 246003765 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 978
# gvd: finished, coverage 0.930 (bound 0.996)
gvdx explore --map plans/plan-5.yaml --method gvd --start 15.750,20.150,-1.4158 --seed 246005783 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=362 --max-time 1586
# gvd: stuck, coverage 0.413 (bound 0.470)
gvdx explore --map plans/plan-7.yaml --method gvd --start 10.050,4.050,1.8563 --seed 246007801 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=496 --max-time 2580
# gvd: stuck, coverage 0.746 (bound 0.793)
gvdx explore --map plans/plan-33.yaml --method gvd --start 23.850,7.050,2.2216 --seed 246034035 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=663 --max-time 4155
# gvd: timeout, coverage 0.942 (bound 0.992)
gvdx explore --map plans/plan-34.yaml --method gvd --start 8.950,4.650,2.4022 --seed 246035044 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=314 --max-time 1370
# gvd: stuck, coverage 0.922 (bound 0.985)
gvdx explore --map plans/plan-49.yaml --method gvd --start 8.550,2.150,-2.6036 --seed 246050179 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=403 --max-time 1824
# gvd: timeout, coverage 0.829 (bound 0.889)
gvdx explore --map plans/plan-50.yaml --method gvd --start 16.450,0.950,-2.7645 --seed 246051188 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=647 --max-time 3939
# gvd: timeout, coverage 0.943 (bound 1.000)
gvdx explore --map plans/plan-61.yaml --method gvd --start 2.250,20.050,-1.7560 --seed 246062287 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=425 --max-time 1967
# gvd: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-69.yaml --method gvd --start 7.150,8.850,-1.5976 --seed 246070359 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=679 --max-time 4371
# gvd: timeout, coverage 0.914 (bound 0.971)
gvdx explore --map plans/plan-77.yaml --method gvd --start 15.350,38.250,0.9820 --seed 246078431 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=701 --max-time 4707
# gvd: stuck, coverage 0.684 (bound 0.761)
gvdx explore --map plans/plan-79.yaml --method gvd --start 47.650,0.650,1.5392 --seed 246080449 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=592 --max-time 3315
# gvd: timeout, coverage 0.380 (bound 0.856)
gvdx explore --map plans/plan-86.yaml --method gvd --start 10.550,14.450,2.3849 --seed 246087512 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=354 --max-time 1655
# gvd: timeout, coverage 0.799 (bound 0.855)
gvdx explore --map plans/plan-90.yaml --method gvd --start 33.850,31.650,1.4407 --seed 246091548 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=623 --max-time 3850
# gvd: timeout, coverage 0.924 (bound 0.989)
gvdx explore --map plans/plan-94.yaml --method gvd --start 25.050,21.150,-1.9275 --seed 246095584 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=516 --max-time 2771
# gvd: timeout, coverage 0.703 (bound 0.975)
gvdx explore --map plans/plan-98.yaml --method gvd --start 27.550,2.650,0.4577 --seed 246099620 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=580 --max-time 3317
# gvd: timeout, coverage 0.900 (bound 0.995)
gvdx explore --map plans/plan-99.yaml --method gvd --start 37.250,28.150,1.8663 --seed 246100629 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=712 --max-time 4812
# gvd: timeout, coverage 0.809 (bound 1.000)
gvdx explore --map plans/plan-109.yaml --method gvd --start 3.350,19.150,-2.7265 --seed 246110719 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=338 --max-time 1545
# gvd: finished, coverage 0.716 (bound 0.997)
gvdx explore --map plans/plan-117.yaml --method gvd --start 10.750,3.550,-1.7757 --seed 246118791 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 795
# gvd: finished, coverage 0.615 (bound 0.995)
gvdx explore --map plans/plan-117.yaml --method gvd --start 10.750,3.550,-1.7757 --seed 246118791 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 795
# gvd: timeout, coverage 0.897 (bound 0.969)
gvdx explore --map plans/plan-131.yaml --method gvd --start 16.750,2.250,0.5313 --seed 246132917 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=421 --max-time 2018
# gvd: stuck, coverage 0.940 (bound 0.998)
gvdx explore --map plans/plan-141.yaml --method gvd --start 1.850,3.450,-2.1214 --seed 246143007 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=545 --max-time 3063
# gvd: timeout, coverage 0.949 (bound 0.957)
gvdx explore --map plans/plan-155.yaml --method gvd --start 4.850,10.450,0.5996 --seed 246157133 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1073
# gvd: timeout, coverage 0.803 (bound 1.000)
gvdx explore --map plans/plan-161.yaml --method gvd --start 24.250,1.250,1.2040 --seed 246163187 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=381 --max-time 1820
# gvd: timeout, coverage 0.654 (bound 0.803)
gvdx explore --map plans/plan-161.yaml --method gvd --start 24.250,1.250,1.2040 --seed 246163187 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=381 --max-time 1820
# gvd: timeout, coverage 0.493 (bound 0.531)
gvdx explore --map plans/plan-171.yaml --method gvd --start 20.450,58.550,-2.8681 --seed 246173277 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=749 --max-time 5316
# gvd: stuck, coverage 0.525 (bound 0.583)
gvdx explore --map plans/plan-174.yaml --method gvd --start 22.550,14.750,2.3809 --seed 246176304 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=382 --max-time 1799
# gvd: timeout, coverage 0.908 (bound 1.000)
gvdx explore --map plans/plan-177.yaml --method gvd --start 2.950,12.650,2.1079 --seed 246179331 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=329 --max-time 1468
# gvd: timeout, coverage 0.896 (bound 0.985)
gvdx explore --map plans/plan-180.yaml --method gvd --start 10.450,17.950,2.8959 --seed 246182358 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=336 --max-time 1519
# gvd: timeout, coverage 0.641 (bound 0.693)
gvdx explore --map plans/plan-212.yaml --method gvd --start 21.550,40.850,1.2683 --seed 246214646 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=653 --max-time 4020
# gvd: finished, coverage 0.922 (bound 0.998)
gvdx explore --map plans/plan-217.yaml --method gvd --start 3.350,16.750,-0.2163 --seed 246219691 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1300
# gvd: timeout, coverage 0.976 (bound 1.000)
gvdx explore --map plans/plan-232.yaml --method gvd --start 3.950,15.250,-0.8373 --seed 246234826 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1112
# gvd: timeout, coverage 0.869 (bound 0.939)
gvdx explore --map plans/plan-237.yaml --method gvd --start 5.950,28.650,-1.8032 --seed 246239871 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=327 --max-time 1456
# gvd: timeout, coverage 0.629 (bound 0.788)
gvdx explore --map plans/plan-244.yaml --method gvd --start 36.850,34.550,3.0779 --seed 246246934 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=668 --max-time 4362
