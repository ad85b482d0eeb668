# greedy: stuck, coverage 0.314 (bound 0.336)
gvdx explore --map plans/plan-0.yaml --method greedy --start 25.950000000000003,22.35,1.4586317745419919 --seed 110000330 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=420.0 --max-time 2075.76
# greedy: timeout, coverage 0.906 (bound 0.987)
gvdx explore --map plans/plan-1.yaml --method greedy --start 35.45,33.550000000000004,-0.5865614747186707 --seed 110001339 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=668.0 --max-time 4218.0
# nearest: timeout, coverage 0.894 (bound 0.999)
gvdx explore --map plans/plan-2.yaml --method nearest --start 42.150000000000006,25.05,-1.772912020087141 --seed 110002348 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=637.3333333333334 --max-time 4027.1250000000005
# greedy: timeout, coverage 0.837 (bound 0.999)
gvdx explore --map plans/plan-2.yaml --method greedy --start 42.150000000000006,25.05,-1.772912020087141 --seed 110002348 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=637.3333333333334 --max-time 4027.1250000000005
# mexplore: stuck, coverage 0.838 (bound 0.999)
gvdx explore --map plans/plan-2.yaml --method mexplore --start 42.150000000000006,25.05,-1.772912020087141 --seed 110002348 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=637.3333333333334 --max-time 4027.1250000000005
# rrt: timeout, coverage 0.911 (bound 0.999)
gvdx explore --map plans/plan-2.yaml --method rrt --start 42.150000000000006,25.05,-1.772912020087141 --seed 110002348 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=637.3333333333334 --max-time 4027.1250000000005
# nearest: stuck, coverage 0.933 (bound 0.998)
gvdx explore --map plans/plan-3.yaml --method nearest --start 4.95,24.75,0.2134611187159705 --seed 110003357 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=414.0 --max-time 2010.87
# greedy: timeout, coverage 0.932 (bound 0.998)
gvdx explore --map plans/plan-3.yaml --method greedy --start 4.95,24.75,0.2134611187159705 --seed 110003357 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=414.0 --max-time 2010.87
# rrt: timeout, coverage 0.933 (bound 0.998)
gvdx explore --map plans/plan-3.yaml --method rrt --start 4.95,24.75,0.2134611187159705 --seed 110003357 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=414.0 --max-time 2010.87
# greedy: timeout, coverage 0.456 (bound 0.847)
gvdx explore --map plans/plan-4.yaml --method greedy --start 11.55,7.65,-1.168408611463649 --seed 110004366 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1195.815
# rrt: timeout, coverage 0.663 (bound 0.847)
gvdx explore --map plans/plan-4.yaml --method rrt --start 11.55,7.65,-1.168408611463649 --seed 110004366 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1195.815
# greedy: timeout, coverage 0.982 (bound 1.000)
gvdx explore --map plans/plan-5.yaml --method greedy --start 3.45,52.35,0.5076338545197334 --seed 110005375 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=641.3333333333334 --max-time 3858.0000000000005
# nearest: timeout, coverage 0.762 (bound 0.917)
gvdx explore --map plans/plan-7.yaml --method nearest --start 28.450000000000003,39.650000000000006,-2.36753222450948 --seed 110007393 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=676.0000000000001 --max-time 4326.0
# greedy: timeout, coverage 0.694 (bound 0.917)
gvdx explore --map plans/plan-7.yaml --method greedy --start 28.450000000000003,39.650000000000006,-2.36753222450948 --seed 110007393 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=676.0000000000001 --max-time 4326.0
# rrt: timeout, coverage 0.689 (bound 0.917)
gvdx explore --map plans/plan-7.yaml --method rrt --start 28.450000000000003,39.650000000000006,-2.36753222450948 --seed 110007393 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=676.0000000000001 --max-time 4326.0
# nearest: timeout, coverage 0.903 (bound 0.980)
gvdx explore --map plans/plan-8.yaml --method nearest --start 31.85,11.55,2.8927242313733226 --seed 110008402 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=404.66666666666663 --max-time 1919.2799999999997
# greedy: timeout, coverage 0.890 (bound 0.980)
gvdx explore --map plans/plan-8.yaml --method greedy --start 31.85,11.55,2.8927242313733226 --seed 110008402 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=404.66666666666663 --max-time 1919.2799999999997
# mexplore: stuck, coverage 0.201 (bound 0.980)
gvdx explore --map plans/plan-8.yaml --method mexplore --start 31.85,11.55,2.8927242313733226 --seed 110008402 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=404.66666666666663 --max-time 1919.2799999999997
# rrt: timeout, coverage 0.891 (bound 0.980)
gvdx explore --map plans/plan-8.yaml --method rrt --start 31.85,11.55,2.8927242313733226 --seed 110008402 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=404.66666666666663 --max-time 1919.2799999999997
# nearest: timeout, coverage 0.829 (bound 1.000)
gvdx explore --map plans/plan-9.yaml --method nearest --start 3.75,4.55,0.37141782289116687 --seed 110009411 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1071.24
# greedy: stuck, coverage 0.888 (bound 1.000)
gvdx explore --map plans/plan-9.yaml --method greedy --start 3.75,4.55,0.37141782289116687 --seed 110009411 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1071.24
# rrt: timeout, coverage 0.638 (bound 1.000)
gvdx explore --map plans/plan-9.yaml --method rrt --start 3.75,4.55,0.37141782289116687 --seed 110009411 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1071.24
# nearest: timeout, coverage 0.703 (bound 1.000)
gvdx explore --map plans/plan-10.yaml --method nearest --start 4.3500000000000005,7.3500000000000005,0.6655056706347868 --seed 110010420 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1204.755
# greedy: timeout, coverage 0.701 (bound 1.000)
gvdx explore --map plans/plan-10.yaml --method greedy --start 4.3500000000000005,7.3500000000000005,0.6655056706347868 --seed 110010420 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1204.755
# rrt: timeout, coverage 0.811 (bound 1.000)
gvdx explore --map plans/plan-10.yaml --method rrt --start 4.3500000000000005,7.3500000000000005,0.6655056706347868 --seed 110010420 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1204.755
# nearest: timeout, coverage 0.776 (bound 0.836)
gvdx explore --map plans/plan-13.yaml --method nearest --start 4.8500000000000005,12.75,1.294706077189117 --seed 110013447 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=381.33333333333337 --max-time 1702.7250000000001
# greedy: timeout, coverage 0.776 (bound 0.836)
gvdx explore --map plans/plan-13.yaml --method greedy --start 4.8500000000000005,12.75,1.294706077189117 --seed 110013447 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=381.33333333333337 --max-time 1702.7250000000001
# mexplore: stuck, coverage 0.457 (bound 0.836)
gvdx explore --map plans/plan-13.yaml --method mexplore --start 4.8500000000000005,12.75,1.294706077189117 --seed 110013447 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=381.33333333333337 --max-time 1702.7250000000001
# rrt: timeout, coverage 0.773 (bound 0.836)
gvdx explore --map plans/plan-13.yaml --method rrt --start 4.8500000000000005,12.75,1.294706077189117 --seed 110013447 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=381.33333333333337 --max-time 1702.7250000000001
# greedy: timeout, coverage 0.919 (bound 1.000)
gvdx explore --map plans/plan-15.yaml --method greedy --start 5.45,38.95,2.0464544217394733 --seed 110015465 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=678.6666666666666 --max-time 4362.0
# mexplore: stuck, coverage 0.708 (bound 1.000)
gvdx explore --map plans/plan-15.yaml --method mexplore --start 5.45,38.95,2.0464544217394733 --seed 110015465 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=678.6666666666666 --max-time 4362.0
# greedy: timeout, coverage 0.556 (bound 0.649)
gvdx explore --map plans/plan-18.yaml --method greedy --start 10.15,0.9500000000000001,-1.5209132151420635 --seed 110018492 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1067.6100000000001
# mexplore: stuck, coverage 0.592 (bound 0.649)
gvdx explore --map plans/plan-18.yaml --method mexplore --start 10.15,0.9500000000000001,-1.5209132151420635 --seed 110018492 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1067.6100000000001
# rrt: stuck, coverage 0.590 (bound 0.649)
gvdx explore --map plans/plan-18.yaml --method rrt --start 10.15,0.9500000000000001,-1.5209132151420635 --seed 110018492 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1067.6100000000001
# greedy: timeout, coverage 0.816 (bound 0.901)
gvdx explore --map plans/plan-19.yaml --method greedy --start 7.8500000000000005,5.550000000000001,0.3342066255171847 --seed 110019501 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=434.0 --max-time 2114.7
# rrt: timeout, coverage 0.831 (bound 0.901)
gvdx explore --map plans/plan-19.yaml --method rrt --start 7.8500000000000005,5.550000000000001,0.3342066255171847 --seed 110019501 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=434.0 --max-time 2114.7
# nearest: stuck, coverage 0.976 (bound 1.000)
gvdx explore --map plans/plan-21.yaml --method nearest --start 2.75,10.15,0.46266926967328015 --seed 110021519 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1069.8600000000001
# greedy: stuck, coverage 0.975 (bound 1.000)
gvdx explore --map plans/plan-21.yaml --method greedy --start 2.75,10.15,0.46266926967328015 --seed 110021519 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1069.8600000000001
# greedy: timeout, coverage 0.918 (bound 1.000)
gvdx explore --map plans/plan-22.yaml --method greedy --start 34.75,6.45,2.7801647115046384 --seed 110022528 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=528.6666666666666 --max-time 2932.3499999999995
# rrt: timeout, coverage 0.911 (bound 1.000)
gvdx explore --map plans/plan-22.yaml --method rrt --start 34.75,6.45,2.7801647115046384 --seed 110022528 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=528.6666666666666 --max-time 2932.3499999999995
# nearest: timeout, coverage 0.723 (bound 0.886)
gvdx explore --map plans/plan-23.yaml --method nearest --start 1.35,8.15,-2.27293825147972 --seed 110023537 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 816.84
# rrt: stuck, coverage 0.622 (bound 0.886)
gvdx explore --map plans/plan-23.yaml --method rrt --start 1.35,8.15,-2.27293825147972 --seed 110023537 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 816.84
# nearest: stuck, coverage 0.317 (bound 0.701)
gvdx explore --map plans/plan-27.yaml --method nearest --start 14.25,17.45,0.09826693300933975 --seed 110027573 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=641.3333333333334 --max-time 3858.0000000000005
# greedy: timeout, coverage 0.538 (bound 0.701)
gvdx explore --map plans/plan-27.yaml --method greedy --start 14.25,17.45,0.09826693300933975 --seed 110027573 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=641.3333333333334 --max-time 3858.0000000000005
# mexplore: stuck, coverage 0.351 (bound 0.701)
gvdx explore --map plans/plan-27.yaml --method mexplore --start 14.25,17.45,0.09826693300933975 --seed 110027573 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=641.3333333333334 --max-time 3858.0000000000005
# rrt: timeout, coverage 0.535 (bound 0.701)
gvdx explore --map plans/plan-27.yaml --method rrt --start 14.25,17.45,0.09826693300933975 --seed 110027573 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=641.3333333333334 --max-time 3858.0000000000005
# greedy: timeout, coverage 0.934 (bound 1.000)
gvdx explore --map plans/plan-29.yaml --method greedy --start 20.35,12.15,2.5640112734691503 --seed 110029591 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1211.01
# nearest: timeout, coverage 0.600 (bound 0.654)
gvdx explore --map plans/plan-31.yaml --method nearest --start 15.950000000000001,3.25,0.4996676243859661 --seed 110031609 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=483.33333333333337 --max-time 2478.66
# greedy: timeout, coverage 0.490 (bound 0.654)
gvdx explore --map plans/plan-31.yaml --method greedy --start 15.950000000000001,3.25,0.4996676243859661 --seed 110031609 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=483.33333333333337 --max-time 2478.66
# mexplore: stuck, coverage 0.607 (bound 0.654)
gvdx explore --map plans/plan-31.yaml --method mexplore --start 15.950000000000001,3.25,0.4996676243859661 --seed 110031609 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=483.33333333333337 --max-time 2478.66
# rrt: timeout, coverage 0.592 (bound 0.654)
gvdx explore --map plans/plan-31.yaml --method rrt --start 15.950000000000001,3.25,0.4996676243859661 --seed 110031609 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=483.33333333333337 --max-time 2478.66
# mexplore: stuck, coverage 0.425 (bound 1.000)
gvdx explore --map plans/plan-32.yaml --method mexplore --start 4.45,1.9500000000000002,2.145311079344565 --seed 110032618 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=312.6666666666667 --max-time 1403.7599999999998
# nearest: timeout, coverage 0.947 (bound 1.000)
gvdx explore --map plans/plan-33.yaml --method nearest --start 58.150000000000006,1.1500000000000001,-2.3205110534265883 --seed 110033627 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=708.6666666666666 --max-time 4767.0
# greedy: timeout, coverage 0.916 (bound 1.000)
gvdx explore --map plans/plan-33.yaml --method greedy --start 58.150000000000006,1.1500000000000001,-2.3205110534265883 --seed 110033627 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=708.6666666666666 --max-time 4767.0
# mexplore: stuck, coverage 0.069 (bound 1.000)
gvdx explore --map plans/plan-33.yaml --method mexplore --start 58.150000000000006,1.1500000000000001,-2.3205110534265883 --seed 110033627 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=708.6666666666666 --max-time 4767.0
# rrt: timeout, coverage 0.946 (bound 1.000)
gvdx explore --map plans/plan-33.yaml --method rrt --start 58.150000000000006,1.1500000000000001,-2.3205110534265883 --seed 110033627 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=708.6666666666666 --max-time 4767.0
# greedy: timeout, coverage 0.776 (bound 0.842)
gvdx explore --map plans/plan-34.yaml --method greedy --start 8.950000000000001,19.75,1.1757391482997575 --seed 110034636 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=442.66666666666674 --max-time 2175.6
# rrt: timeout, coverage 0.772 (bound 0.842)
gvdx explore --map plans/plan-34.yaml --method rrt --start 8.950000000000001,19.75,1.1757391482997575 --seed 110034636 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=442.66666666666674 --max-time 2175.6
# greedy: timeout, coverage 0.945 (bound 1.000)
gvdx explore --map plans/plan-36.yaml --method greedy --start 10.450000000000001,3.1500000000000004,0.49276935221816753 --seed 110036654 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=358.0 --max-time 1628.2799999999997
# greedy: timeout, coverage 0.940 (bound 1.000)
gvdx explore --map plans/plan-38.yaml --method greedy --start 30.950000000000003,42.050000000000004,1.3358383082482463 --seed 110038672 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=621.3333333333333 --max-time 3611.5799999999995
# greedy: timeout, coverage 0.950 (bound 1.000)
gvdx explore --map plans/plan-39.yaml --method greedy --start 12.05,7.550000000000001,-2.3143652495565528 --seed 110039681 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=590.6666666666666 --max-time 3316.8
# nearest: timeout, coverage 0.938 (bound 0.997)
gvdx explore --map plans/plan-43.yaml --method nearest --start 4.15,27.950000000000003,-1.7424375721874779 --seed 110043717 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=584.0 --max-time 3336.525
# greedy: timeout, coverage 0.926 (bound 0.997)
gvdx explore --map plans/plan-43.yaml --method greedy --start 4.15,27.950000000000003,-1.7424375721874779 --seed 110043717 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=584.0 --max-time 3336.525
# mexplore: finished, coverage 0.935 (bound 0.997)
gvdx explore --map plans/plan-43.yaml --method mexplore --start 4.15,27.950000000000003,-1.7424375721874779 --seed 110043717 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=584.0 --max-time 3336.525
# rrt: timeout, coverage 0.917 (bound 0.997)
gvdx explore --map plans/plan-43.yaml --method rrt --start 4.15,27.950000000000003,-1.7424375721874779 --seed 110043717 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=584.0 --max-time 3336.525
# greedy: timeout, coverage 0.909 (bound 0.999)
gvdx explore --map plans/plan-48.yaml --method greedy --start 3.45,27.05,2.3717758467826977 --seed 110048762 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=480.0 --max-time 2543.46
# rrt: timeout, coverage 0.871 (bound 1.000)
gvdx explore --map plans/plan-49.yaml --method rrt --start 3.75,0.65,2.934696836945921 --seed 110049771 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 779.8199999999999
# greedy: timeout, coverage 0.939 (bound 1.000)
gvdx explore --map plans/plan-50.yaml --method greedy --start 14.950000000000001,4.05,0.9362970423148527 --seed 110050780 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=429.33333333333337 --max-time 2005.26
# greedy: timeout, coverage 0.899 (bound 0.956)
gvdx explore --map plans/plan-52.yaml --method greedy --start 33.25,29.75,-3.039250902756034 --seed 110052798 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=451.33333333333337 --max-time 2304.7799999999997
# greedy: timeout, coverage 0.984 (bound 1.000)
gvdx explore --map plans/plan-53.yaml --method greedy --start 19.75,48.050000000000004,2.480272885225027 --seed 110053807 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=696.0000000000001 --max-time 4596.0
# greedy: timeout, coverage 0.925 (bound 1.000)
gvdx explore --map plans/plan-55.yaml --method greedy --start 20.35,20.35,1.1043438224206534 --seed 110055825 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=382.6666666666667 --max-time 1748.895
# nearest: stuck, coverage 0.794 (bound 0.921)
gvdx explore --map plans/plan-57.yaml --method nearest --start 11.05,14.15,-1.5289527497200646 --seed 110057843 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1057.5
# greedy: timeout, coverage 0.622 (bound 0.921)
gvdx explore --map plans/plan-57.yaml --method greedy --start 11.05,14.15,-1.5289527497200646 --seed 110057843 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1057.5
# rrt: timeout, coverage 0.676 (bound 0.921)
gvdx explore --map plans/plan-57.yaml --method rrt --start 11.05,14.15,-1.5289527497200646 --seed 110057843 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1057.5
# nearest: timeout, coverage 0.936 (bound 0.998)
gvdx explore --map plans/plan-59.yaml --method nearest --start 7.75,26.85,0.04224098448310576 --seed 110059861 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=494.0 --max-time 2658.6
# greedy: timeout, coverage 0.931 (bound 0.998)
gvdx explore --map plans/plan-59.yaml --method greedy --start 7.75,26.85,0.04224098448310576 --seed 110059861 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=494.0 --max-time 2658.6
# rrt: timeout, coverage 0.935 (bound 0.998)
gvdx explore --map plans/plan-59.yaml --method rrt --start 7.75,26.85,0.04224098448310576 --seed 110059861 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=494.0 --max-time 2658.6
# rrt: timeout, coverage 0.744 (bound 1.000)
gvdx explore --map plans/plan-60.yaml --method rrt --start 2.45,1.4500000000000002,1.506373685792946 --seed 110060870 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 908.46
# mexplore: finished, coverage 0.945 (bound 1.000)
gvdx explore --map plans/plan-67.yaml --method mexplore --start 2.6500000000000004,12.75,0.3073944526950707 --seed 110067933 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 853.98
# mexplore: finished, coverage 0.787 (bound 0.999)
gvdx explore --map plans/plan-68.yaml --method mexplore --start 19.05,3.6500000000000004,1.6859221682798413 --seed 110068942 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1198.41
# rrt: finished, coverage 0.789 (bound 0.999)
gvdx explore --map plans/plan-68.yaml --method rrt --start 19.05,3.6500000000000004,1.6859221682798413 --seed 110068942 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1198.41
# greedy: timeout, coverage 0.935 (bound 1.000)
gvdx explore --map plans/plan-69.yaml --method greedy --start 17.650000000000002,10.55,-0.7214599806822255 --seed 110069951 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=371.33333333333337 --max-time 1758.8400000000001
# nearest: timeout, coverage 0.938 (bound 0.995)
gvdx explore --map plans/plan-72.yaml --method nearest --start 23.25,1.05,0.4491392346937104 --seed 110072978 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=338.00000000000006 --max-time 1521.0
# greedy: timeout, coverage 0.936 (bound 0.995)
gvdx explore --map plans/plan-72.yaml --method greedy --start 23.25,1.05,0.4491392346937104 --seed 110072978 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=338.00000000000006 --max-time 1521.0
# mexplore: finished, coverage 0.936 (bound 0.995)
gvdx explore --map plans/plan-72.yaml --method mexplore --start 23.25,1.05,0.4491392346937104 --seed 110072978 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=338.00000000000006 --max-time 1521.0
# rrt: finished, coverage 0.930 (bound 0.995)
gvdx explore --map plans/plan-72.yaml --method rrt --start 23.25,1.05,0.4491392346937104 --seed 110072978 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=338.00000000000006 --max-time 1521.0
# nearest: timeout, coverage 0.819 (bound 0.893)
gvdx explore --map plans/plan-74.yaml --method nearest --start 31.05,3.5500000000000003,1.5067616114746336 --seed 110074996 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=630.6666666666666 --max-time 3714.0
# greedy: timeout, coverage 0.788 (bound 0.893)
gvdx explore --map plans/plan-74.yaml --method greedy --start 31.05,3.5500000000000003,1.5067616114746336 --seed 110074996 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=630.6666666666666 --max-time 3714.0
# rrt: timeout, coverage 0.829 (bound 0.893)
gvdx explore --map plans/plan-74.yaml --method rrt --start 31.05,3.5500000000000003,1.5067616114746336 --seed 110074996 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=630.6666666666666 --max-time 3714.0
# greedy: timeout, coverage 0.482 (bound 1.000)
gvdx explore --map plans/plan-75.yaml --method greedy --start 19.25,4.95,-2.5489921009582788 --seed 110076005 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1215.42
# rrt: timeout, coverage 0.373 (bound 1.000)
gvdx explore --map plans/plan-75.yaml --method rrt --start 19.25,4.95,-2.5489921009582788 --seed 110076005 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1215.42
# greedy: stuck, coverage 0.837 (bound 0.966)
gvdx explore --map plans/plan-76.yaml --method greedy --start 4.65,12.950000000000001,3.07020454467089 --seed 110077014 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1068.1200000000001
# greedy: timeout, coverage 0.905 (bound 0.986)
gvdx explore --map plans/plan-82.yaml --method greedy --start 21.85,22.35,1.529618443880036 --seed 110083068 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=416.0 --max-time 2038.5
# nearest: timeout, coverage 0.550 (bound 1.000)
gvdx explore --map plans/plan-83.yaml --method nearest --start 10.15,20.25,-1.916548215980675 --seed 110084077 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=351.33333333333337 --max-time 1637.8799999999999
# greedy: timeout, coverage 0.513 (bound 1.000)
gvdx explore --map plans/plan-83.yaml --method greedy --start 10.15,20.25,-1.916548215980675 --seed 110084077 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=351.33333333333337 --max-time 1637.8799999999999
# mexplore: stuck, coverage 0.417 (bound 1.000)
gvdx explore --map plans/plan-83.yaml --method mexplore --start 10.15,20.25,-1.916548215980675 --seed 110084077 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=351.33333333333337 --max-time 1637.8799999999999
# rrt: timeout, coverage 0.497 (bound 1.000)
gvdx explore --map plans/plan-83.yaml --method rrt --start 10.15,20.25,-1.916548215980675 --seed 110084077 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=351.33333333333337 --max-time 1637.8799999999999
# rrt: finished, coverage 0.786 (bound 1.000)
gvdx explore --map plans/plan-86.yaml --method rrt --start 0.75,19.450000000000003,1.1088859808808884 --seed 110087104 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=330.0 --max-time 1505.79
# greedy: stuck, coverage 0.930 (bound 0.999)
gvdx explore --map plans/plan-90.yaml --method greedy --start 18.650000000000002,16.35,-0.30731940671777913 --seed 110091140 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1255.1999999999998
# rrt: finished, coverage 0.924 (bound 0.999)
gvdx explore --map plans/plan-90.yaml --method rrt --start 18.650000000000002,16.35,-0.30731940671777913 --seed 110091140 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1255.1999999999998
# rrt: finished, coverage 0.792 (bound 1.000)
gvdx explore --map plans/plan-91.yaml --method rrt --start 21.75,2.75,-2.2194769816482274 --seed 110092149 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=338.00000000000006 --max-time 1546.08
# greedy: timeout, coverage 0.863 (bound 0.974)
gvdx explore --map plans/plan-93.yaml --method greedy --start 2.6500000000000004,0.65,-1.952293441759166 --seed 110094167 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1007.1599999999999
# rrt: timeout, coverage 0.864 (bound 0.974)
gvdx explore --map plans/plan-93.yaml --method rrt --start 2.6500000000000004,0.65,-1.952293441759166 --seed 110094167 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1007.1599999999999
# nearest: timeout, coverage 0.952 (bound 1.000)
gvdx explore --map plans/plan-97.yaml --method nearest --start 31.05,19.75,-1.3332281750990425 --seed 110098203 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=640.6666666666666 --max-time 3849.0
# greedy: timeout, coverage 0.949 (bound 1.000)
gvdx explore --map plans/plan-97.yaml --method greedy --start 31.05,19.75,-1.3332281750990425 --seed 110098203 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=640.6666666666666 --max-time 3849.0
# mexplore: stuck, coverage 0.876 (bound 1.000)
gvdx explore --map plans/plan-97.yaml --method mexplore --start 31.05,19.75,-1.3332281750990425 --seed 110098203 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=640.6666666666666 --max-time 3849.0
# rrt: timeout, coverage 0.856 (bound 1.000)
gvdx explore --map plans/plan-97.yaml --method rrt --start 31.05,19.75,-1.3332281750990425 --seed 110098203 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=640.6666666666666 --max-time 3849.0
