# greedy: timeout, coverage 0.991 (bound 1.000)
gvdx explore --map plans/plan-0.yaml --method greedy --start 25.950,22.350,1.4586 --seed 110000330 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=420 --max-time 2076
# greedy: stuck, coverage 0.314 (bound 0.336)
gvdx explore --map plans/plan-0.yaml --method greedy --start 25.950,22.350,1.4586 --seed 110000330 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=420 --max-time 2076
# greedy: timeout, coverage 0.961 (bound 1.000)
gvdx explore --map plans/plan-1.yaml --method greedy --start 35.450,33.550,-0.5866 --seed 110001339 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=668 --max-time 4218
# mexplore: stuck, coverage 0.567 (bound 1.000)
gvdx explore --map plans/plan-1.yaml --method mexplore --start 35.450,33.550,-0.5866 --seed 110001339 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=668 --max-time 4218
# rrt: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-1.yaml --method rrt --start 35.450,33.550,-0.5866 --seed 110001339 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=668 --max-time 4218
# greedy: timeout, coverage 0.906 (bound 0.987)
gvdx explore --map plans/plan-1.yaml --method greedy --start 35.450,33.550,-0.5866 --seed 110001339 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=668 --max-time 4218
# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-2.yaml --method nearest --start 42.150,25.050,-1.7729 --seed 110002348 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=637 --max-time 4027
# greedy: timeout, coverage 0.917 (bound 1.000)
gvdx explore --map plans/plan-2.yaml --method greedy --start 42.150,25.050,-1.7729 --seed 110002348 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=637 --max-time 4027
# mexplore: stuck, coverage 0.847 (bound 1.000)
gvdx explore --map plans/plan-2.yaml --method mexplore --start 42.150,25.050,-1.7729 --seed 110002348 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=637 --max-time 4027
# rrt: timeout, coverage 0.991 (bound 1.000)
gvdx explore --map plans/plan-2.yaml --method rrt --start 42.150,25.050,-1.7729 --seed 110002348 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=637 --max-time 4027
# nearest: timeout, coverage 0.894 (bound 0.999)
gvdx explore --map plans/plan-2.yaml --method nearest --start 42.150,25.050,-1.7729 --seed 110002348 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=637 --max-time 4027
# greedy: timeout, coverage 0.837 (bound 0.999)
gvdx explore --map plans/plan-2.yaml --method greedy --start 42.150,25.050,-1.7729 --seed 110002348 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=637 --max-time 4027
# mexplore: stuck, coverage 0.838 (bound 0.999)
gvdx explore --map plans/plan-2.yaml --method mexplore --start 42.150,25.050,-1.7729 --seed 110002348 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=637 --max-time 4027
# rrt: timeout, coverage 0.911 (bound 0.999)
gvdx explore --map plans/plan-2.yaml --method rrt --start 42.150,25.050,-1.7729 --seed 110002348 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=637 --max-time 4027
# greedy: timeout, coverage 0.996 (bound 1.000)
gvdx explore --map plans/plan-3.yaml --method greedy --start 4.950,24.750,0.2135 --seed 110003357 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=414 --max-time 2011
# nearest: stuck, coverage 0.933 (bound 0.998)
gvdx explore --map plans/plan-3.yaml --method nearest --start 4.950,24.750,0.2135 --seed 110003357 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=414 --max-time 2011
# greedy: timeout, coverage 0.932 (bound 0.998)
gvdx explore --map plans/plan-3.yaml --method greedy --start 4.950,24.750,0.2135 --seed 110003357 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=414 --max-time 2011
# rrt: timeout, coverage 0.933 (bound 0.998)
gvdx explore --map plans/plan-3.yaml --method rrt --start 4.950,24.750,0.2135 --seed 110003357 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=414 --max-time 2011
# greedy: timeout, coverage 0.665 (bound 0.962)
gvdx explore --map plans/plan-4.yaml --method greedy --start 11.550,7.650,-1.1684 --seed 110004366 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1196
# rrt: timeout, coverage 0.610 (bound 0.962)
gvdx explore --map plans/plan-4.yaml --method rrt --start 11.550,7.650,-1.1684 --seed 110004366 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1196
# greedy: timeout, coverage 0.456 (bound 0.847)
gvdx explore --map plans/plan-4.yaml --method greedy --start 11.550,7.650,-1.1684 --seed 110004366 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1196
# rrt: timeout, coverage 0.663 (bound 0.847)
gvdx explore --map plans/plan-4.yaml --method rrt --start 11.550,7.650,-1.1684 --seed 110004366 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1196
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-5.yaml --method greedy --start 3.450,52.350,0.5076 --seed 110005375 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=641 --max-time 3858
# greedy: timeout, coverage 0.982 (bound 1.000)
gvdx explore --map plans/plan-5.yaml --method greedy --start 3.450,52.350,0.5076 --seed 110005375 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=641 --max-time 3858
# nearest: timeout, coverage 0.847 (bound 1.000)
gvdx explore --map plans/plan-7.yaml --method nearest --start 28.450,39.650,-2.3675 --seed 110007393 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=676 --max-time 4326
# greedy: timeout, coverage 0.912 (bound 1.000)
gvdx explore --map plans/plan-7.yaml --method greedy --start 28.450,39.650,-2.3675 --seed 110007393 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=676 --max-time 4326
# rrt: timeout, coverage 0.790 (bound 1.000)
gvdx explore --map plans/plan-7.yaml --method rrt --start 28.450,39.650,-2.3675 --seed 110007393 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=676 --max-time 4326
# nearest: timeout, coverage 0.762 (bound 0.917)
gvdx explore --map plans/plan-7.yaml --method nearest --start 28.450,39.650,-2.3675 --seed 110007393 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=676 --max-time 4326
# greedy: timeout, coverage 0.694 (bound 0.917)
gvdx explore --map plans/plan-7.yaml --method greedy --start 28.450,39.650,-2.3675 --seed 110007393 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=676 --max-time 4326
# rrt: timeout, coverage 0.689 (bound 0.917)
gvdx explore --map plans/plan-7.yaml --method rrt --start 28.450,39.650,-2.3675 --seed 110007393 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=676 --max-time 4326
# nearest: timeout, coverage 0.903 (bound 0.980)
gvdx explore --map plans/plan-8.yaml --method nearest --start 31.850,11.550,2.8927 --seed 110008402 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=405 --max-time 1919
# greedy: timeout, coverage 0.890 (bound 0.980)
gvdx explore --map plans/plan-8.yaml --method greedy --start 31.850,11.550,2.8927 --seed 110008402 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=405 --max-time 1919
# mexplore: stuck, coverage 0.201 (bound 0.980)
gvdx explore --map plans/plan-8.yaml --method mexplore --start 31.850,11.550,2.8927 --seed 110008402 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=405 --max-time 1919
# rrt: timeout, coverage 0.891 (bound 0.980)
gvdx explore --map plans/plan-8.yaml --method rrt --start 31.850,11.550,2.8927 --seed 110008402 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=405 --max-time 1919
# greedy: timeout, coverage 0.815 (bound 1.000)
gvdx explore --map plans/plan-9.yaml --method greedy --start 3.750,4.550,0.3714 --seed 110009411 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1071
# rrt: timeout, coverage 0.784 (bound 1.000)
gvdx explore --map plans/plan-9.yaml --method rrt --start 3.750,4.550,0.3714 --seed 110009411 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1071
# nearest: timeout, coverage 0.829 (bound 1.000)
gvdx explore --map plans/plan-9.yaml --method nearest --start 3.750,4.550,0.3714 --seed 110009411 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1071
# greedy: stuck, coverage 0.888 (bound 1.000)
gvdx explore --map plans/plan-9.yaml --method greedy --start 3.750,4.550,0.3714 --seed 110009411 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1071
# rrt: timeout, coverage 0.638 (bound 1.000)
gvdx explore --map plans/plan-9.yaml --method rrt --start 3.750,4.550,0.3714 --seed 110009411 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1071
# greedy: timeout, coverage 0.885 (bound 1.000)
gvdx explore --map plans/plan-10.yaml --method greedy --start 4.350,7.350,0.6655 --seed 110010420 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1205
# mexplore: stuck, coverage 0.406 (bound 1.000)
gvdx explore --map plans/plan-10.yaml --method mexplore --start 4.350,7.350,0.6655 --seed 110010420 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1205
# rrt: timeout, coverage 0.990 (bound 1.000)
gvdx explore --map plans/plan-10.yaml --method rrt --start 4.350,7.350,0.6655 --seed 110010420 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1205
# nearest: timeout, coverage 0.703 (bound 1.000)
gvdx explore --map plans/plan-10.yaml --method nearest --start 4.350,7.350,0.6655 --seed 110010420 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1205
# greedy: timeout, coverage 0.701 (bound 1.000)
gvdx explore --map plans/plan-10.yaml --method greedy --start 4.350,7.350,0.6655 --seed 110010420 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1205
# rrt: timeout, coverage 0.811 (bound 1.000)
gvdx explore --map plans/plan-10.yaml --method rrt --start 4.350,7.350,0.6655 --seed 110010420 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1205
# nearest: timeout, coverage 0.989 (bound 0.995)
gvdx explore --map plans/plan-13.yaml --method nearest --start 4.850,12.750,1.2947 --seed 110013447 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=381 --max-time 1703
# greedy: timeout, coverage 0.958 (bound 0.995)
gvdx explore --map plans/plan-13.yaml --method greedy --start 4.850,12.750,1.2947 --seed 110013447 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=381 --max-time 1703
# mexplore: finished, coverage 0.988 (bound 0.995)
gvdx explore --map plans/plan-13.yaml --method mexplore --start 4.850,12.750,1.2947 --seed 110013447 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=381 --max-time 1703
# rrt: timeout, coverage 0.976 (bound 0.995)
gvdx explore --map plans/plan-13.yaml --method rrt --start 4.850,12.750,1.2947 --seed 110013447 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=381 --max-time 1703
# nearest: timeout, coverage 0.776 (bound 0.836)
gvdx explore --map plans/plan-13.yaml --method nearest --start 4.850,12.750,1.2947 --seed 110013447 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=381 --max-time 1703
# greedy: timeout, coverage 0.776 (bound 0.836)
gvdx explore --map plans/plan-13.yaml --method greedy --start 4.850,12.750,1.2947 --seed 110013447 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=381 --max-time 1703
# mexplore: stuck, coverage 0.457 (bound 0.836)
gvdx explore --map plans/plan-13.yaml --method mexplore --start 4.850,12.750,1.2947 --seed 110013447 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=381 --max-time 1703
# rrt: timeout, coverage 0.773 (bound 0.836)
gvdx explore --map plans/plan-13.yaml --method rrt --start 4.850,12.750,1.2947 --seed 110013447 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=381 --max-time 1703
# greedy: timeout, coverage 0.984 (bound 1.000)
gvdx explore --map plans/plan-15.yaml --method greedy --start 5.450,38.950,2.0465 --seed 110015465 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=679 --max-time 4362
# greedy: timeout, coverage 0.919 (bound 1.000)
gvdx explore --map plans/plan-15.yaml --method greedy --start 5.450,38.950,2.0465 --seed 110015465 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=679 --max-time 4362
# mexplore: stuck, coverage 0.708 (bound 1.000)
gvdx explore --map plans/plan-15.yaml --method mexplore --start 5.450,38.950,2.0465 --seed 110015465 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=679 --max-time 4362
# greedy: timeout, coverage 0.983 (bound 1.000)
gvdx explore --map plans/plan-18.yaml --method greedy --start 10.150,0.950,-1.5209 --seed 110018492 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1068
# mexplore: stuck, coverage 0.858 (bound 1.000)
gvdx explore --map plans/plan-18.yaml --method mexplore --start 10.150,0.950,-1.5209 --seed 110018492 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1068
# rrt: timeout, coverage 0.862 (bound 1.000)
gvdx explore --map plans/plan-18.yaml --method rrt --start 10.150,0.950,-1.5209 --seed 110018492 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1068
# greedy: timeout, coverage 0.556 (bound 0.649)
gvdx explore --map plans/plan-18.yaml --method greedy --start 10.150,0.950,-1.5209 --seed 110018492 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1068
# mexplore: stuck, coverage 0.592 (bound 0.649)
gvdx explore --map plans/plan-18.yaml --method mexplore --start 10.150,0.950,-1.5209 --seed 110018492 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1068
# rrt: stuck, coverage 0.590 (bound 0.649)
gvdx explore --map plans/plan-18.yaml --method rrt --start 10.150,0.950,-1.5209 --seed 110018492 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1068
# greedy: timeout, coverage 0.886 (bound 0.913)
gvdx explore --map plans/plan-19.yaml --method greedy --start 7.850,5.550,0.3342 --seed 110019501 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=434 --max-time 2115
# rrt: timeout, coverage 0.819 (bound 0.913)
gvdx explore --map plans/plan-19.yaml --method rrt --start 7.850,5.550,0.3342 --seed 110019501 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=434 --max-time 2115
# greedy: timeout, coverage 0.816 (bound 0.901)
gvdx explore --map plans/plan-19.yaml --method greedy --start 7.850,5.550,0.3342 --seed 110019501 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=434 --max-time 2115
# rrt: timeout, coverage 0.831 (bound 0.901)
gvdx explore --map plans/plan-19.yaml --method rrt --start 7.850,5.550,0.3342 --seed 110019501 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=434 --max-time 2115
# nearest: stuck, coverage 0.976 (bound 1.000)
gvdx explore --map plans/plan-21.yaml --method nearest --start 2.750,10.150,0.4627 --seed 110021519 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1070
# greedy: stuck, coverage 0.975 (bound 1.000)
gvdx explore --map plans/plan-21.yaml --method greedy --start 2.750,10.150,0.4627 --seed 110021519 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1070
# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-22.yaml --method nearest --start 34.750,6.450,2.7802 --seed 110022528 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=529 --max-time 2932
# greedy: timeout, coverage 0.982 (bound 1.000)
gvdx explore --map plans/plan-22.yaml --method greedy --start 34.750,6.450,2.7802 --seed 110022528 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=529 --max-time 2932
# rrt: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-22.yaml --method rrt --start 34.750,6.450,2.7802 --seed 110022528 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=529 --max-time 2932
# greedy: timeout, coverage 0.918 (bound 1.000)
gvdx explore --map plans/plan-22.yaml --method greedy --start 34.750,6.450,2.7802 --seed 110022528 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=529 --max-time 2932
# rrt: timeout, coverage 0.911 (bound 1.000)
gvdx explore --map plans/plan-22.yaml --method rrt --start 34.750,6.450,2.7802 --seed 110022528 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=529 --max-time 2932
# mexplore: finished, coverage 0.773 (bound 1.000)
gvdx explore --map plans/plan-23.yaml --method mexplore --start 1.350,8.150,-2.2729 --seed 110023537 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 817
# nearest: timeout, coverage 0.723 (bound 0.886)
gvdx explore --map plans/plan-23.yaml --method nearest --start 1.350,8.150,-2.2729 --seed 110023537 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 817
# rrt: stuck, coverage 0.622 (bound 0.886)
gvdx explore --map plans/plan-23.yaml --method rrt --start 1.350,8.150,-2.2729 --seed 110023537 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 817
# nearest: timeout, coverage 0.923 (bound 1.000)
gvdx explore --map plans/plan-24.yaml --method nearest --start 17.450,12.650,-0.6446 --seed 110024546 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=337 --max-time 1522
# greedy: timeout, coverage 0.998 (bound 1.000)
gvdx explore --map plans/plan-24.yaml --method greedy --start 17.450,12.650,-0.6446 --seed 110024546 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=337 --max-time 1522
# mexplore: stuck, coverage 0.932 (bound 1.000)
gvdx explore --map plans/plan-24.yaml --method mexplore --start 17.450,12.650,-0.6446 --seed 110024546 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=337 --max-time 1522
# rrt: timeout, coverage 0.976 (bound 1.000)
gvdx explore --map plans/plan-24.yaml --method rrt --start 17.450,12.650,-0.6446 --seed 110024546 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=337 --max-time 1522
# greedy: timeout, coverage 0.672 (bound 0.704)
gvdx explore --map plans/plan-27.yaml --method greedy --start 14.250,17.450,0.0983 --seed 110027573 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=641 --max-time 3858
# mexplore: stuck, coverage 0.690 (bound 0.704)
gvdx explore --map plans/plan-27.yaml --method mexplore --start 14.250,17.450,0.0983 --seed 110027573 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=641 --max-time 3858
# rrt: timeout, coverage 0.689 (bound 0.704)
gvdx explore --map plans/plan-27.yaml --method rrt --start 14.250,17.450,0.0983 --seed 110027573 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=641 --max-time 3858
# nearest: stuck, coverage 0.317 (bound 0.701)
gvdx explore --map plans/plan-27.yaml --method nearest --start 14.250,17.450,0.0983 --seed 110027573 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=641 --max-time 3858
# greedy: timeout, coverage 0.538 (bound 0.701)
gvdx explore --map plans/plan-27.yaml --method greedy --start 14.250,17.450,0.0983 --seed 110027573 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=641 --max-time 3858
# mexplore: stuck, coverage 0.300 (bound 0.701)
gvdx explore --map plans/plan-27.yaml --method mexplore --start 14.250,17.450,0.0983 --seed 110027573 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=641 --max-time 3858
# rrt: timeout, coverage 0.535 (bound 0.701)
gvdx explore --map plans/plan-27.yaml --method rrt --start 14.250,17.450,0.0983 --seed 110027573 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=641 --max-time 3858
# greedy: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-29.yaml --method greedy --start 20.350,12.150,2.5640 --seed 110029591 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1211
# greedy: timeout, coverage 0.934 (bound 1.000)
gvdx explore --map plans/plan-29.yaml --method greedy --start 20.350,12.150,2.5640 --seed 110029591 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1211
# nearest: timeout, coverage 0.903 (bound 1.000)
gvdx explore --map plans/plan-31.yaml --method nearest --start 15.950,3.250,0.4997 --seed 110031609 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=483 --max-time 2479
# greedy: timeout, coverage 0.940 (bound 1.000)
gvdx explore --map plans/plan-31.yaml --method greedy --start 15.950,3.250,0.4997 --seed 110031609 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=483 --max-time 2479
# rrt: timeout, coverage 0.990 (bound 1.000)
gvdx explore --map plans/plan-31.yaml --method rrt --start 15.950,3.250,0.4997 --seed 110031609 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=483 --max-time 2479
# nearest: timeout, coverage 0.600 (bound 0.654)
gvdx explore --map plans/plan-31.yaml --method nearest --start 15.950,3.250,0.4997 --seed 110031609 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=483 --max-time 2479
# greedy: timeout, coverage 0.490 (bound 0.654)
gvdx explore --map plans/plan-31.yaml --method greedy --start 15.950,3.250,0.4997 --seed 110031609 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=483 --max-time 2479
# mexplore: stuck, coverage 0.607 (bound 0.654)
gvdx explore --map plans/plan-31.yaml --method mexplore --start 15.950,3.250,0.4997 --seed 110031609 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=483 --max-time 2479
# rrt: timeout, coverage 0.592 (bound 0.654)
gvdx explore --map plans/plan-31.yaml --method rrt --start 15.950,3.250,0.4997 --seed 110031609 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=483 --max-time 2479
# mexplore: stuck, coverage 0.452 (bound 1.000)
gvdx explore --map plans/plan-32.yaml --method mexplore --start 4.450,1.950,2.1453 --seed 110032618 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=313 --max-time 1404
# mexplore: stuck, coverage 0.425 (bound 1.000)
gvdx explore --map plans/plan-32.yaml --method mexplore --start 4.450,1.950,2.1453 --seed 110032618 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=313 --max-time 1404
# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-33.yaml --method nearest --start 58.150,1.150,-2.3205 --seed 110033627 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=709 --max-time 4767
# greedy: timeout, coverage 0.985 (bound 1.000)
gvdx explore --map plans/plan-33.yaml --method greedy --start 58.150,1.150,-2.3205 --seed 110033627 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=709 --max-time 4767
# mexplore: stuck, coverage 0.684 (bound 1.000)
gvdx explore --map plans/plan-33.yaml --method mexplore --start 58.150,1.150,-2.3205 --seed 110033627 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=709 --max-time 4767
# nearest: timeout, coverage 0.947 (bound 1.000)
gvdx explore --map plans/plan-33.yaml --method nearest --start 58.150,1.150,-2.3205 --seed 110033627 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=709 --max-time 4767
# greedy: timeout, coverage 0.916 (bound 1.000)
gvdx explore --map plans/plan-33.yaml --method greedy --start 58.150,1.150,-2.3205 --seed 110033627 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=709 --max-time 4767
# mexplore: stuck, coverage 0.069 (bound 1.000)
gvdx explore --map plans/plan-33.yaml --method mexplore --start 58.150,1.150,-2.3205 --seed 110033627 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=709 --max-time 4767
# rrt: timeout, coverage 0.946 (bound 1.000)
gvdx explore --map plans/plan-33.yaml --method rrt --start 58.150,1.150,-2.3205 --seed 110033627 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=709 --max-time 4767
# greedy: timeout, coverage 0.821 (bound 0.842)
gvdx explore --map plans/plan-34.yaml --method greedy --start 8.950,19.750,1.1757 --seed 110034636 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=443 --max-time 2176
# rrt: timeout, coverage 0.826 (bound 0.842)
gvdx explore --map plans/plan-34.yaml --method rrt --start 8.950,19.750,1.1757 --seed 110034636 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=443 --max-time 2176
# greedy: timeout, coverage 0.776 (bound 0.842)
gvdx explore --map plans/plan-34.yaml --method greedy --start 8.950,19.750,1.1757 --seed 110034636 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=443 --max-time 2176
# rrt: timeout, coverage 0.772 (bound 0.842)
gvdx explore --map plans/plan-34.yaml --method rrt --start 8.950,19.750,1.1757 --seed 110034636 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=443 --max-time 2176
# greedy: timeout, coverage 0.945 (bound 1.000)
gvdx explore --map plans/plan-36.yaml --method greedy --start 10.450,3.150,0.4928 --seed 110036654 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=358 --max-time 1628
# greedy: timeout, coverage 0.996 (bound 1.000)
gvdx explore --map plans/plan-38.yaml --method greedy --start 30.950,42.050,1.3358 --seed 110038672 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=621 --max-time 3612
# greedy: timeout, coverage 0.940 (bound 1.000)
gvdx explore --map plans/plan-38.yaml --method greedy --start 30.950,42.050,1.3358 --seed 110038672 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=621 --max-time 3612
# greedy: timeout, coverage 0.993 (bound 1.000)
gvdx explore --map plans/plan-39.yaml --method greedy --start 12.050,7.550,-2.3144 --seed 110039681 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=591 --max-time 3317
# rrt: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-39.yaml --method rrt --start 12.050,7.550,-2.3144 --seed 110039681 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=591 --max-time 3317
# greedy: timeout, coverage 0.950 (bound 1.000)
gvdx explore --map plans/plan-39.yaml --method greedy --start 12.050,7.550,-2.3144 --seed 110039681 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=591 --max-time 3317
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-41.yaml --method greedy --start 10.150,38.550,-1.6582 --seed 110041699 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=439 --max-time 2106
# nearest: timeout, coverage 0.996 (bound 0.998)
gvdx explore --map plans/plan-43.yaml --method nearest --start 4.150,27.950,-1.7424 --seed 110043717 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=584 --max-time 3337
# greedy: timeout, coverage 0.984 (bound 0.998)
gvdx explore --map plans/plan-43.yaml --method greedy --start 4.150,27.950,-1.7424 --seed 110043717 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=584 --max-time 3337
# rrt: timeout, coverage 0.980 (bound 0.998)
gvdx explore --map plans/plan-43.yaml --method rrt --start 4.150,27.950,-1.7424 --seed 110043717 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=584 --max-time 3337
# nearest: timeout, coverage 0.938 (bound 0.997)
gvdx explore --map plans/plan-43.yaml --method nearest --start 4.150,27.950,-1.7424 --seed 110043717 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=584 --max-time 3337
# greedy: timeout, coverage 0.926 (bound 0.997)
gvdx explore --map plans/plan-43.yaml --method greedy --start 4.150,27.950,-1.7424 --seed 110043717 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=584 --max-time 3337
# mexplore: finished, coverage 0.935 (bound 0.997)
gvdx explore --map plans/plan-43.yaml --method mexplore --start 4.150,27.950,-1.7424 --seed 110043717 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=584 --max-time 3337
# rrt: timeout, coverage 0.917 (bound 0.997)
gvdx explore --map plans/plan-43.yaml --method rrt --start 4.150,27.950,-1.7424 --seed 110043717 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=584 --max-time 3337
# greedy: timeout, coverage 0.971 (bound 1.000)
gvdx explore --map plans/plan-48.yaml --method greedy --start 3.450,27.050,2.3718 --seed 110048762 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=480 --max-time 2543
# greedy: timeout, coverage 0.909 (bound 0.999)
gvdx explore --map plans/plan-48.yaml --method greedy --start 3.450,27.050,2.3718 --seed 110048762 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=480 --max-time 2543
# rrt: timeout, coverage 0.871 (bound 1.000)
gvdx explore --map plans/plan-49.yaml --method rrt --start 3.750,0.650,2.9347 --seed 110049771 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 780
# greedy: timeout, coverage 0.996 (bound 1.000)
gvdx explore --map plans/plan-50.yaml --method greedy --start 14.950,4.050,0.9363 --seed 110050780 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=429 --max-time 2005
# greedy: timeout, coverage 0.939 (bound 1.000)
gvdx explore --map plans/plan-50.yaml --method greedy --start 14.950,4.050,0.9363 --seed 110050780 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=429 --max-time 2005
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-51.yaml --method greedy --start 1.050,5.350,-3.1322 --seed 110051789 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=303 --max-time 1376
# greedy: timeout, coverage 0.899 (bound 0.956)
gvdx explore --map plans/plan-52.yaml --method greedy --start 33.250,29.750,-3.0393 --seed 110052798 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=451 --max-time 2305
# greedy: timeout, coverage 0.984 (bound 1.000)
gvdx explore --map plans/plan-53.yaml --method greedy --start 19.750,48.050,2.4803 --seed 110053807 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=696 --max-time 4596
# greedy: timeout, coverage 0.998 (bound 1.000)
gvdx explore --map plans/plan-55.yaml --method greedy --start 20.350,20.350,1.1043 --seed 110055825 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=383 --max-time 1749
# greedy: timeout, coverage 0.925 (bound 1.000)
gvdx explore --map plans/plan-55.yaml --method greedy --start 20.350,20.350,1.1043 --seed 110055825 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=383 --max-time 1749
# greedy: timeout, coverage 0.831 (bound 1.000)
gvdx explore --map plans/plan-57.yaml --method greedy --start 11.050,14.150,-1.5290 --seed 110057843 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1058
# rrt: timeout, coverage 0.725 (bound 1.000)
gvdx explore --map plans/plan-57.yaml --method rrt --start 11.050,14.150,-1.5290 --seed 110057843 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1058
# nearest: stuck, coverage 0.794 (bound 0.921)
gvdx explore --map plans/plan-57.yaml --method nearest --start 11.050,14.150,-1.5290 --seed 110057843 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1058
# greedy: timeout, coverage 0.622 (bound 0.921)
gvdx explore --map plans/plan-57.yaml --method greedy --start 11.050,14.150,-1.5290 --seed 110057843 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1058
# rrt: timeout, coverage 0.676 (bound 0.921)
gvdx explore --map plans/plan-57.yaml --method rrt --start 11.050,14.150,-1.5290 --seed 110057843 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1058
# greedy: timeout, coverage 0.996 (bound 1.000)
gvdx explore --map plans/plan-59.yaml --method greedy --start 7.750,26.850,0.0422 --seed 110059861 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=494 --max-time 2659
# nearest: timeout, coverage 0.936 (bound 0.998)
gvdx explore --map plans/plan-59.yaml --method nearest --start 7.750,26.850,0.0422 --seed 110059861 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=494 --max-time 2659
# greedy: timeout, coverage 0.931 (bound 0.998)
gvdx explore --map plans/plan-59.yaml --method greedy --start 7.750,26.850,0.0422 --seed 110059861 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=494 --max-time 2659
# rrt: timeout, coverage 0.935 (bound 0.998)
gvdx explore --map plans/plan-59.yaml --method rrt --start 7.750,26.850,0.0422 --seed 110059861 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=494 --max-time 2659
# greedy: timeout, coverage 0.993 (bound 1.000)
gvdx explore --map plans/plan-60.yaml --method greedy --start 2.450,1.450,1.5064 --seed 110060870 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 908
# rrt: timeout, coverage 0.744 (bound 1.000)
gvdx explore --map plans/plan-60.yaml --method rrt --start 2.450,1.450,1.5064 --seed 110060870 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 908
# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-66.yaml --method nearest --start 15.950,20.650,-0.2224 --seed 110066924 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=375 --max-time 1783
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-66.yaml --method greedy --start 15.950,20.650,-0.2224 --seed 110066924 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=375 --max-time 1783
# rrt: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-66.yaml --method rrt --start 15.950,20.650,-0.2224 --seed 110066924 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=375 --max-time 1783
# mexplore: finished, coverage 0.945 (bound 1.000)
gvdx explore --map plans/plan-67.yaml --method mexplore --start 2.650,12.750,0.3074 --seed 110067933 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 854
# mexplore: finished, coverage 0.917 (bound 0.999)
gvdx explore --map plans/plan-68.yaml --method mexplore --start 19.050,3.650,1.6859 --seed 110068942 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1198
# rrt: finished, coverage 0.918 (bound 0.999)
gvdx explore --map plans/plan-68.yaml --method rrt --start 19.050,3.650,1.6859 --seed 110068942 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1198
# mexplore: finished, coverage 0.787 (bound 0.999)
gvdx explore --map plans/plan-68.yaml --method mexplore --start 19.050,3.650,1.6859 --seed 110068942 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1198
# rrt: finished, coverage 0.789 (bound 0.999)
gvdx explore --map plans/plan-68.yaml --method rrt --start 19.050,3.650,1.6859 --seed 110068942 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1198
# greedy: timeout, coverage 0.996 (bound 1.000)
gvdx explore --map plans/plan-69.yaml --method greedy --start 17.650,10.550,-0.7215 --seed 110069951 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=371 --max-time 1759
# greedy: timeout, coverage 0.935 (bound 1.000)
gvdx explore --map plans/plan-69.yaml --method greedy --start 17.650,10.550,-0.7215 --seed 110069951 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=371 --max-time 1759
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-70.yaml --method greedy --start 13.350,1.250,0.8165 --seed 110070960 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=728 --max-time 5039
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-72.yaml --method greedy --start 23.250,1.050,0.4491 --seed 110072978 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=338 --max-time 1521
# nearest: timeout, coverage 0.938 (bound 0.995)
gvdx explore --map plans/plan-72.yaml --method nearest --start 23.250,1.050,0.4491 --seed 110072978 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=338 --max-time 1521
# greedy: timeout, coverage 0.936 (bound 0.995)
gvdx explore --map plans/plan-72.yaml --method greedy --start 23.250,1.050,0.4491 --seed 110072978 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=338 --max-time 1521
# mexplore: finished, coverage 0.936 (bound 0.995)
gvdx explore --map plans/plan-72.yaml --method mexplore --start 23.250,1.050,0.4491 --seed 110072978 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=338 --max-time 1521
# rrt: finished, coverage 0.930 (bound 0.995)
gvdx explore --map plans/plan-72.yaml --method rrt --start 23.250,1.050,0.4491 --seed 110072978 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=338 --max-time 1521
# nearest: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-74.yaml --method nearest --start 31.050,3.550,1.5068 --seed 110074996 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=631 --max-time 3714
# greedy: timeout, coverage 0.923 (bound 1.000)
gvdx explore --map plans/plan-74.yaml --method greedy --start 31.050,3.550,1.5068 --seed 110074996 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=631 --max-time 3714
# rrt: timeout, coverage 0.725 (bound 1.000)
gvdx explore --map plans/plan-74.yaml --method rrt --start 31.050,3.550,1.5068 --seed 110074996 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=631 --max-time 3714
# nearest: timeout, coverage 0.819 (bound 0.893)
gvdx explore --map plans/plan-74.yaml --method nearest --start 31.050,3.550,1.5068 --seed 110074996 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=631 --max-time 3714
# greedy: timeout, coverage 0.788 (bound 0.893)
gvdx explore --map plans/plan-74.yaml --method greedy --start 31.050,3.550,1.5068 --seed 110074996 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=631 --max-time 3714
# rrt: timeout, coverage 0.829 (bound 0.893)
gvdx explore --map plans/plan-74.yaml --method rrt --start 31.050,3.550,1.5068 --seed 110074996 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=631 --max-time 3714
# greedy: timeout, coverage 0.574 (bound 1.000)
gvdx explore --map plans/plan-75.yaml --method greedy --start 19.250,4.950,-2.5490 --seed 110076005 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1215
# mexplore: timeout, coverage 0.987 (bound 1.000)
gvdx explore --map plans/plan-75.yaml --method mexplore --start 19.250,4.950,-2.5490 --seed 110076005 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1215
# rrt: timeout, coverage 0.600 (bound 1.000)
gvdx explore --map plans/plan-75.yaml --method rrt --start 19.250,4.950,-2.5490 --seed 110076005 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1215
# greedy: timeout, coverage 0.482 (bound 1.000)
gvdx explore --map plans/plan-75.yaml --method greedy --start 19.250,4.950,-2.5490 --seed 110076005 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1215
# rrt: timeout, coverage 0.373 (bound 1.000)
gvdx explore --map plans/plan-75.yaml --method rrt --start 19.250,4.950,-2.5490 --seed 110076005 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1215
# greedy: stuck, coverage 0.837 (bound 0.966)
gvdx explore --map plans/plan-76.yaml --method greedy --start 4.650,12.950,3.0702 --seed 110077014 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1068
# greedy: timeout, coverage 0.967 (bound 1.000)
gvdx explore --map plans/plan-82.yaml --method greedy --start 21.850,22.350,1.5296 --seed 110083068 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=416 --max-time 2038
# greedy: timeout, coverage 0.905 (bound 0.986)
gvdx explore --map plans/plan-82.yaml --method greedy --start 21.850,22.350,1.5296 --seed 110083068 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=416 --max-time 2038
# nearest: timeout, coverage 0.869 (bound 1.000)
gvdx explore --map plans/plan-83.yaml --method nearest --start 10.150,20.250,-1.9165 --seed 110084077 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=351 --max-time 1638
# greedy: timeout, coverage 0.611 (bound 1.000)
gvdx explore --map plans/plan-83.yaml --method greedy --start 10.150,20.250,-1.9165 --seed 110084077 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=351 --max-time 1638
# mexplore: stuck, coverage 0.463 (bound 1.000)
gvdx explore --map plans/plan-83.yaml --method mexplore --start 10.150,20.250,-1.9165 --seed 110084077 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=351 --max-time 1638
# rrt: timeout, coverage 0.893 (bound 1.000)
gvdx explore --map plans/plan-83.yaml --method rrt --start 10.150,20.250,-1.9165 --seed 110084077 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=351 --max-time 1638
# nearest: stuck, coverage 0.506 (bound 1.000)
gvdx explore --map plans/plan-83.yaml --method nearest --start 10.150,20.250,-1.9165 --seed 110084077 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=351 --max-time 1638
# greedy: timeout, coverage 0.513 (bound 1.000)
gvdx explore --map plans/plan-83.yaml --method greedy --start 10.150,20.250,-1.9165 --seed 110084077 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=351 --max-time 1638
# mexplore: stuck, coverage 0.417 (bound 1.000)
gvdx explore --map plans/plan-83.yaml --method mexplore --start 10.150,20.250,-1.9165 --seed 110084077 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=351 --max-time 1638
# rrt: timeout, coverage 0.497 (bound 1.000)
gvdx explore --map plans/plan-83.yaml --method rrt --start 10.150,20.250,-1.9165 --seed 110084077 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=351 --max-time 1638
# rrt: finished, coverage 0.786 (bound 1.000)
gvdx explore --map plans/plan-86.yaml --method rrt --start 0.750,19.450,1.1089 --seed 110087104 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=330 --max-time 1506
# greedy: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-90.yaml --method greedy --start 18.650,16.350,-0.3073 --seed 110091140 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1255
# greedy: timeout, coverage 0.929 (bound 0.999)
gvdx explore --map plans/plan-90.yaml --method greedy --start 18.650,16.350,-0.3073 --seed 110091140 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1255
# rrt: finished, coverage 0.924 (bound 0.999)
gvdx explore --map plans/plan-90.yaml --method rrt --start 18.650,16.350,-0.3073 --seed 110091140 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1255
# rrt: finished, coverage 0.792 (bound 1.000)
gvdx explore --map plans/plan-91.yaml --method rrt --start 21.750,2.750,-2.2195 --seed 110092149 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=338 --max-time 1546
# greedy: timeout, coverage 0.877 (bound 0.976)
gvdx explore --map plans/plan-93.yaml --method greedy --start 2.650,0.650,-1.9523 --seed 110094167 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1007
# greedy: timeout, coverage 0.863 (bound 0.974)
gvdx explore --map plans/plan-93.yaml --method greedy --start 2.650,0.650,-1.9523 --seed 110094167 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1007
# rrt: timeout, coverage 0.864 (bound 0.974)
gvdx explore --map plans/plan-93.yaml --method rrt --start 2.650,0.650,-1.9523 --seed 110094167 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1007
# greedy: timeout, coverage 0.993 (bound 1.000)
gvdx explore --map plans/plan-97.yaml --method greedy --start 31.050,19.750,-1.3332 --seed 110098203 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=641 --max-time 3849
# mexplore: stuck, coverage 0.860 (bound 1.000)
gvdx explore --map plans/plan-97.yaml --method mexplore --start 31.050,19.750,-1.3332 --seed 110098203 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=641 --max-time 3849
# rrt: timeout, coverage 0.990 (bound 1.000)
gvdx explore --map plans/plan-97.yaml --method rrt --start 31.050,19.750,-1.3332 --seed 110098203 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=641 --max-time 3849
# nearest: timeout, coverage 0.952 (bound 1.000)
gvdx explore --map plans/plan-97.yaml --method nearest --start 31.050,19.750,-1.3332 --seed 110098203 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=641 --max-time 3849
# greedy: timeout, coverage 0.949 (bound 1.000)
gvdx explore --map plans/plan-97.yaml --method greedy --start 31.050,19.750,-1.3332 --seed 110098203 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=641 --max-time 3849
# mexplore: stuck, coverage 0.876 (bound 1.000)
gvdx explore --map plans/plan-97.yaml --method mexplore --start 31.050,19.750,-1.3332 --seed 110098203 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=641 --max-time 3849
# rrt: timeout, coverage 0.856 (bound 1.000)
gvdx explore --map plans/plan-97.yaml --method rrt --start 31.050,19.750,-1.3332 --seed 110098203 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=641 --max-time 3849
# greedy: timeout, coverage 0.980 (bound 1.000)
gvdx explore --map plans/plan-100.yaml --method greedy --start 35.250,0.950,2.3932 --seed 110101230 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=453 --max-time 2287
# mexplore: stuck, coverage 0.956 (bound 1.000)
gvdx explore --map plans/plan-100.yaml --method mexplore --start 35.250,0.950,2.3932 --seed 110101230 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=453 --max-time 2287
# rrt: timeout, coverage 0.983 (bound 1.000)
gvdx explore --map plans/plan-100.yaml --method rrt --start 35.250,0.950,2.3932 --seed 110101230 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=453 --max-time 2287
# greedy: timeout, coverage 0.936 (bound 1.000)
gvdx explore --map plans/plan-100.yaml --method greedy --start 35.250,0.950,2.3932 --seed 110101230 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=453 --max-time 2287
# mexplore: stuck, coverage 0.599 (bound 1.000)
gvdx explore --map plans/plan-100.yaml --method mexplore --start 35.250,0.950,2.3932 --seed 110101230 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=453 --max-time 2287
# rrt: timeout, coverage 0.910 (bound 1.000)
gvdx explore --map plans/plan-100.yaml --method rrt --start 35.250,0.950,2.3932 --seed 110101230 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=453 --max-time 2287
# nearest: timeout, coverage 0.671 (bound 0.983)
gvdx explore --map plans/plan-102.yaml --method nearest --start 33.550,27.050,-2.2817 --seed 110103248 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=713 --max-time 4830
# greedy: timeout, coverage 0.816 (bound 0.983)
gvdx explore --map plans/plan-102.yaml --method greedy --start 33.550,27.050,-2.2817 --seed 110103248 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=713 --max-time 4830
# mexplore: stuck, coverage 0.443 (bound 0.983)
gvdx explore --map plans/plan-102.yaml --method mexplore --start 33.550,27.050,-2.2817 --seed 110103248 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=713 --max-time 4830
# rrt: timeout, coverage 0.488 (bound 0.983)
gvdx explore --map plans/plan-102.yaml --method rrt --start 33.550,27.050,-2.2817 --seed 110103248 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=713 --max-time 4830
# greedy: timeout, coverage 0.696 (bound 0.743)
gvdx explore --map plans/plan-103.yaml --method greedy --start 25.650,14.950,0.0552 --seed 110104257 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=419 --max-time 2083
# nearest: timeout, coverage 0.800 (bound 0.800)
gvdx explore --map plans/plan-104.yaml --method nearest --start 54.950,27.050,-2.8324 --seed 110105266 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=623 --max-time 3733
# greedy: timeout, coverage 0.714 (bound 0.800)
gvdx explore --map plans/plan-104.yaml --method greedy --start 54.950,27.050,-2.8324 --seed 110105266 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=623 --max-time 3733
# rrt: timeout, coverage 0.509 (bound 0.800)
gvdx explore --map plans/plan-104.yaml --method rrt --start 54.950,27.050,-2.8324 --seed 110105266 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=623 --max-time 3733
# greedy: timeout, coverage 0.748 (bound 0.751)
gvdx explore --map plans/plan-106.yaml --method greedy --start 10.650,9.350,-1.6803 --seed 110107284 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=547 --max-time 3117
# nearest: stuck, coverage 0.280 (bound 0.592)
gvdx explore --map plans/plan-106.yaml --method nearest --start 10.650,9.350,-1.6803 --seed 110107284 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=547 --max-time 3117
# greedy: timeout, coverage 0.329 (bound 0.592)
gvdx explore --map plans/plan-106.yaml --method greedy --start 10.650,9.350,-1.6803 --seed 110107284 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=547 --max-time 3117
# mexplore: stuck, coverage 0.324 (bound 0.592)
gvdx explore --map plans/plan-106.yaml --method mexplore --start 10.650,9.350,-1.6803 --seed 110107284 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=547 --max-time 3117
# rrt: stuck, coverage 0.328 (bound 0.592)
gvdx explore --map plans/plan-106.yaml --method rrt --start 10.650,9.350,-1.6803 --seed 110107284 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=547 --max-time 3117
# greedy: timeout, coverage 0.907 (bound 0.992)
gvdx explore --map plans/plan-111.yaml --method greedy --start 19.350,17.650,-2.1093 --seed 110112329 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=535 --max-time 2933
# rrt: timeout, coverage 0.986 (bound 0.992)
gvdx explore --map plans/plan-111.yaml --method rrt --start 19.350,17.650,-2.1093 --seed 110112329 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=535 --max-time 2933
# greedy: timeout, coverage 0.899 (bound 0.992)
gvdx explore --map plans/plan-111.yaml --method greedy --start 19.350,17.650,-2.1093 --seed 110112329 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=535 --max-time 2933
# rrt: timeout, coverage 0.934 (bound 0.992)
gvdx explore --map plans/plan-111.yaml --method rrt --start 19.350,17.650,-2.1093 --seed 110112329 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=535 --max-time 2933
# nearest: timeout, coverage 0.832 (bound 0.839)
gvdx explore --map plans/plan-113.yaml --method nearest --start 34.450,15.350,2.2911 --seed 110114347 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=709 --max-time 4776
# greedy: timeout, coverage 0.804 (bound 0.839)
gvdx explore --map plans/plan-113.yaml --method greedy --start 34.450,15.350,2.2911 --seed 110114347 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=709 --max-time 4776
# rrt: timeout, coverage 0.722 (bound 0.839)
gvdx explore --map plans/plan-113.yaml --method rrt --start 34.450,15.350,2.2911 --seed 110114347 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=709 --max-time 4776
# nearest: timeout, coverage 0.735 (bound 0.788)
gvdx explore --map plans/plan-113.yaml --method nearest --start 34.450,15.350,2.2911 --seed 110114347 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=709 --max-time 4776
# greedy: timeout, coverage 0.732 (bound 0.788)
gvdx explore --map plans/plan-113.yaml --method greedy --start 34.450,15.350,2.2911 --seed 110114347 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=709 --max-time 4776
# mexplore: stuck, coverage 0.517 (bound 0.788)
gvdx explore --map plans/plan-113.yaml --method mexplore --start 34.450,15.350,2.2911 --seed 110114347 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=709 --max-time 4776
# rrt: timeout, coverage 0.656 (bound 0.788)
gvdx explore --map plans/plan-113.yaml --method rrt --start 34.450,15.350,2.2911 --seed 110114347 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=709 --max-time 4776
# greedy: timeout, coverage 0.958 (bound 1.000)
gvdx explore --map plans/plan-114.yaml --method greedy --start 2.150,38.650,-2.9796 --seed 110115356 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=659 --max-time 4101
# rrt: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-114.yaml --method rrt --start 2.150,38.650,-2.9796 --seed 110115356 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=659 --max-time 4101
# greedy: timeout, coverage 0.895 (bound 1.000)
gvdx explore --map plans/plan-114.yaml --method greedy --start 2.150,38.650,-2.9796 --seed 110115356 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=659 --max-time 4101
# rrt: timeout, coverage 0.950 (bound 1.000)
gvdx explore --map plans/plan-114.yaml --method rrt --start 2.150,38.650,-2.9796 --seed 110115356 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=659 --max-time 4101
# greedy: timeout, coverage 0.997 (bound 1.000)
gvdx explore --map plans/plan-118.yaml --method greedy --start 16.450,32.050,-3.0146 --seed 110119392 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=461 --max-time 2368
# nearest: timeout, coverage 0.942 (bound 1.000)
gvdx explore --map plans/plan-118.yaml --method nearest --start 16.450,32.050,-3.0146 --seed 110119392 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=461 --max-time 2368
# greedy: timeout, coverage 0.941 (bound 1.000)
gvdx explore --map plans/plan-118.yaml --method greedy --start 16.450,32.050,-3.0146 --seed 110119392 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=461 --max-time 2368
# nearest: timeout, coverage 0.858 (bound 1.000)
gvdx explore --map plans/plan-119.yaml --method nearest --start 26.150,16.750,2.8948 --seed 110120401 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=341 --max-time 1554
# greedy: timeout, coverage 0.762 (bound 1.000)
gvdx explore --map plans/plan-119.yaml --method greedy --start 26.150,16.750,2.8948 --seed 110120401 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=341 --max-time 1554
# mexplore: stuck, coverage 0.651 (bound 1.000)
gvdx explore --map plans/plan-119.yaml --method mexplore --start 26.150,16.750,2.8948 --seed 110120401 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=341 --max-time 1554
# rrt: timeout, coverage 0.644 (bound 1.000)
gvdx explore --map plans/plan-119.yaml --method rrt --start 26.150,16.750,2.8948 --seed 110120401 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=341 --max-time 1554
# greedy: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-120.yaml --method greedy --start 18.050,30.050,-1.4311 --seed 110121410 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=567 --max-time 3153
# nearest: timeout, coverage 0.955 (bound 1.000)
gvdx explore --map plans/plan-120.yaml --method nearest --start 18.050,30.050,-1.4311 --seed 110121410 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=567 --max-time 3153
# greedy: timeout, coverage 0.955 (bound 1.000)
gvdx explore --map plans/plan-120.yaml --method greedy --start 18.050,30.050,-1.4311 --seed 110121410 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=567 --max-time 3153
# rrt: timeout, coverage 0.953 (bound 1.000)
gvdx explore --map plans/plan-120.yaml --method rrt --start 18.050,30.050,-1.4311 --seed 110121410 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=567 --max-time 3153
# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-124.yaml --method nearest --start 22.950,50.350,-0.2113 --seed 110125446 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=634 --max-time 3825
# greedy: timeout, coverage 0.891 (bound 1.000)
gvdx explore --map plans/plan-124.yaml --method greedy --start 22.950,50.350,-0.2113 --seed 110125446 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=634 --max-time 3825
# rrt: timeout, coverage 0.997 (bound 1.000)
gvdx explore --map plans/plan-124.yaml --method rrt --start 22.950,50.350,-0.2113 --seed 110125446 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=634 --max-time 3825
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-126.yaml --method greedy --start 29.950,19.050,2.8906 --seed 110127464 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=380 --max-time 1792
# nearest: timeout, coverage 0.948 (bound 1.000)
gvdx explore --map plans/plan-126.yaml --method nearest --start 29.950,19.050,2.8906 --seed 110127464 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=380 --max-time 1792
# greedy: timeout, coverage 0.949 (bound 1.000)
gvdx explore --map plans/plan-126.yaml --method greedy --start 29.950,19.050,2.8906 --seed 110127464 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=380 --max-time 1792
# mexplore: stuck, coverage 0.727 (bound 1.000)
gvdx explore --map plans/plan-126.yaml --method mexplore --start 29.950,19.050,2.8906 --seed 110127464 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=380 --max-time 1792
# greedy: timeout, coverage 0.997 (bound 1.000)
gvdx explore --map plans/plan-127.yaml --method greedy --start 22.250,2.450,1.0539 --seed 110128473 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=396 --max-time 1850
# rrt: timeout, coverage 0.832 (bound 1.000)
gvdx explore --map plans/plan-127.yaml --method rrt --start 22.250,2.450,1.0539 --seed 110128473 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=396 --max-time 1850
# nearest: timeout, coverage 0.941 (bound 1.000)
gvdx explore --map plans/plan-127.yaml --method nearest --start 22.250,2.450,1.0539 --seed 110128473 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=396 --max-time 1850
# greedy: timeout, coverage 0.931 (bound 1.000)
gvdx explore --map plans/plan-127.yaml --method greedy --start 22.250,2.450,1.0539 --seed 110128473 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=396 --max-time 1850
# rrt: stuck, coverage 0.606 (bound 1.000)
gvdx explore --map plans/plan-127.yaml --method rrt --start 22.250,2.450,1.0539 --seed 110128473 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=396 --max-time 1850
# greedy: timeout, coverage 0.985 (bound 1.000)
gvdx explore --map plans/plan-129.yaml --method greedy --start 15.650,41.150,0.8424 --seed 110130491 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=618 --max-time 3762
# nearest: timeout, coverage 0.948 (bound 1.000)
gvdx explore --map plans/plan-129.yaml --method nearest --start 15.650,41.150,0.8424 --seed 110130491 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=618 --max-time 3762
# greedy: timeout, coverage 0.924 (bound 1.000)
gvdx explore --map plans/plan-129.yaml --method greedy --start 15.650,41.150,0.8424 --seed 110130491 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=618 --max-time 3762
# mexplore: stuck, coverage 0.239 (bound 1.000)
gvdx explore --map plans/plan-129.yaml --method mexplore --start 15.650,41.150,0.8424 --seed 110130491 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=618 --max-time 3762
# rrt: timeout, coverage 0.946 (bound 1.000)
gvdx explore --map plans/plan-129.yaml --method rrt --start 15.650,41.150,0.8424 --seed 110130491 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=618 --max-time 3762
# nearest: finished, coverage 0.989 (bound 0.997)
gvdx explore --map plans/plan-130.yaml --method nearest --start 10.250,11.050,-1.3065 --seed 110131500 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=380 --max-time 1764
# greedy: timeout, coverage 0.963 (bound 0.997)
gvdx explore --map plans/plan-130.yaml --method greedy --start 10.250,11.050,-1.3065 --seed 110131500 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=380 --max-time 1764
# mexplore: finished, coverage 0.989 (bound 0.997)
gvdx explore --map plans/plan-130.yaml --method mexplore --start 10.250,11.050,-1.3065 --seed 110131500 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=380 --max-time 1764
# rrt: finished, coverage 0.989 (bound 0.997)
gvdx explore --map plans/plan-130.yaml --method rrt --start 10.250,11.050,-1.3065 --seed 110131500 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=380 --max-time 1764
# nearest: finished, coverage 0.935 (bound 0.996)
gvdx explore --map plans/plan-130.yaml --method nearest --start 10.250,11.050,-1.3065 --seed 110131500 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=380 --max-time 1764
# greedy: timeout, coverage 0.934 (bound 0.996)
gvdx explore --map plans/plan-130.yaml --method greedy --start 10.250,11.050,-1.3065 --seed 110131500 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=380 --max-time 1764
# mexplore: finished, coverage 0.934 (bound 0.996)
gvdx explore --map plans/plan-130.yaml --method mexplore --start 10.250,11.050,-1.3065 --seed 110131500 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=380 --max-time 1764
# rrt: finished, coverage 0.934 (bound 0.996)
gvdx explore --map plans/plan-130.yaml --method rrt --start 10.250,11.050,-1.3065 --seed 110131500 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=380 --max-time 1764
# rrt: timeout, coverage 0.928 (bound 1.000)
gvdx explore --map plans/plan-131.yaml --method rrt --start 10.650,8.350,0.2344 --seed 110132509 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 910
# mexplore: finished, coverage 0.817 (bound 1.000)
gvdx explore --map plans/plan-131.yaml --method mexplore --start 10.650,8.350,0.2344 --seed 110132509 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 910
# rrt: timeout, coverage 0.880 (bound 1.000)
gvdx explore --map plans/plan-131.yaml --method rrt --start 10.650,8.350,0.2344 --seed 110132509 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 910
# nearest: timeout, coverage 0.789 (bound 0.981)
gvdx explore --map plans/plan-132.yaml --method nearest --start 17.550,34.050,-2.7607 --seed 110133518 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=703 --max-time 4761
# greedy: timeout, coverage 0.861 (bound 0.981)
gvdx explore --map plans/plan-132.yaml --method greedy --start 17.550,34.050,-2.7607 --seed 110133518 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=703 --max-time 4761
# mexplore: stuck, coverage 0.898 (bound 0.981)
gvdx explore --map plans/plan-132.yaml --method mexplore --start 17.550,34.050,-2.7607 --seed 110133518 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=703 --max-time 4761
# rrt: timeout, coverage 0.869 (bound 0.981)
gvdx explore --map plans/plan-132.yaml --method rrt --start 17.550,34.050,-2.7607 --seed 110133518 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=703 --max-time 4761
# nearest: timeout, coverage 0.496 (bound 0.535)
gvdx explore --map plans/plan-132.yaml --method nearest --start 17.550,34.050,-2.7607 --seed 110133518 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=703 --max-time 4761
# greedy: timeout, coverage 0.450 (bound 0.535)
gvdx explore --map plans/plan-132.yaml --method greedy --start 17.550,34.050,-2.7607 --seed 110133518 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=703 --max-time 4761
# mexplore: stuck, coverage 0.475 (bound 0.535)
gvdx explore --map plans/plan-132.yaml --method mexplore --start 17.550,34.050,-2.7607 --seed 110133518 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=703 --max-time 4761
# rrt: timeout, coverage 0.490 (bound 0.535)
gvdx explore --map plans/plan-132.yaml --method rrt --start 17.550,34.050,-2.7607 --seed 110133518 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=703 --max-time 4761
# greedy: timeout, coverage 0.734 (bound 0.898)
gvdx explore --map plans/plan-133.yaml --method greedy --start 46.250,31.350,-1.1753 --seed 110134527 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=781 --max-time 5739
# mexplore: stuck, coverage 0.728 (bound 0.898)
gvdx explore --map plans/plan-133.yaml --method mexplore --start 46.250,31.350,-1.1753 --seed 110134527 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=781 --max-time 5739
# rrt: timeout, coverage 0.735 (bound 0.898)
gvdx explore --map plans/plan-133.yaml --method rrt --start 46.250,31.350,-1.1753 --seed 110134527 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=781 --max-time 5739
# nearest: timeout, coverage 0.639 (bound 0.709)
gvdx explore --map plans/plan-133.yaml --method nearest --start 46.250,31.350,-1.1753 --seed 110134527 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=781 --max-time 5739
# greedy: timeout, coverage 0.612 (bound 0.709)
gvdx explore --map plans/plan-133.yaml --method greedy --start 46.250,31.350,-1.1753 --seed 110134527 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=781 --max-time 5739
# mexplore: stuck, coverage 0.496 (bound 0.709)
gvdx explore --map plans/plan-133.yaml --method mexplore --start 46.250,31.350,-1.1753 --seed 110134527 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=781 --max-time 5739
# rrt: timeout, coverage 0.634 (bound 0.709)
gvdx explore --map plans/plan-133.yaml --method rrt --start 46.250,31.350,-1.1753 --seed 110134527 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=781 --max-time 5739
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-134.yaml --method greedy --start 8.950,5.150,-0.5203 --seed 110135536 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1246
# greedy: timeout, coverage 0.941 (bound 1.000)
gvdx explore --map plans/plan-134.yaml --method greedy --start 8.950,5.150,-0.5203 --seed 110135536 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1246
# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-135.yaml --method nearest --start 42.750,6.450,0.2661 --seed 110136545 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=680 --max-time 4380
# greedy: timeout, coverage 0.949 (bound 1.000)
gvdx explore --map plans/plan-135.yaml --method greedy --start 42.750,6.450,0.2661 --seed 110136545 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=680 --max-time 4380
# rrt: finished, coverage 0.039 (bound 1.000)
gvdx explore --map plans/plan-135.yaml --method rrt --start 42.750,6.450,0.2661 --seed 110136545 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=680 --max-time 4380
# nearest: timeout, coverage 0.720 (bound 0.966)
gvdx explore --map plans/plan-135.yaml --method nearest --start 42.750,6.450,0.2661 --seed 110136545 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=680 --max-time 4380
# greedy: timeout, coverage 0.817 (bound 0.966)
gvdx explore --map plans/plan-135.yaml --method greedy --start 42.750,6.450,0.2661 --seed 110136545 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=680 --max-time 4380
# mexplore: stuck, coverage 0.557 (bound 0.966)
gvdx explore --map plans/plan-135.yaml --method mexplore --start 42.750,6.450,0.2661 --seed 110136545 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=680 --max-time 4380
# rrt: timeout, coverage 0.676 (bound 0.966)
gvdx explore --map plans/plan-135.yaml --method rrt --start 42.750,6.450,0.2661 --seed 110136545 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=680 --max-time 4380
# greedy: timeout, coverage 0.991 (bound 1.000)
gvdx explore --map plans/plan-137.yaml --method greedy --start 16.150,4.550,-0.2855 --seed 110138563 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=519 --max-time 2849
# greedy: timeout, coverage 0.894 (bound 1.000)
gvdx explore --map plans/plan-137.yaml --method greedy --start 16.150,4.550,-0.2855 --seed 110138563 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=519 --max-time 2849
# rrt: finished, coverage 0.916 (bound 1.000)
gvdx explore --map plans/plan-137.yaml --method rrt --start 16.150,4.550,-0.2855 --seed 110138563 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=519 --max-time 2849
# greedy: timeout, coverage 0.914 (bound 1.000)
gvdx explore --map plans/plan-138.yaml --method greedy --start 24.150,39.950,1.1842 --seed 110139572 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=573 --max-time 3371
# rrt: finished, coverage 0.849 (bound 1.000)
gvdx explore --map plans/plan-138.yaml --method rrt --start 24.150,39.950,1.1842 --seed 110139572 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=573 --max-time 3371
# nearest: timeout, coverage 0.929 (bound 1.000)
gvdx explore --map plans/plan-138.yaml --method nearest --start 24.150,39.950,1.1842 --seed 110139572 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=573 --max-time 3371
# greedy: timeout, coverage 0.840 (bound 1.000)
gvdx explore --map plans/plan-138.yaml --method greedy --start 24.150,39.950,1.1842 --seed 110139572 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=573 --max-time 3371
# mexplore: stuck, coverage 0.932 (bound 1.000)
gvdx explore --map plans/plan-138.yaml --method mexplore --start 24.150,39.950,1.1842 --seed 110139572 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=573 --max-time 3371
# rrt: timeout, coverage 0.777 (bound 1.000)
gvdx explore --map plans/plan-138.yaml --method rrt --start 24.150,39.950,1.1842 --seed 110139572 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=573 --max-time 3371
# greedy: timeout, coverage 0.873 (bound 1.000)
gvdx explore --map plans/plan-139.yaml --method greedy --start 5.450,11.650,-2.0287 --seed 110140581 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 978
# rrt: timeout, coverage 0.904 (bound 1.000)
gvdx explore --map plans/plan-139.yaml --method rrt --start 5.450,11.650,-2.0287 --seed 110140581 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 978
# greedy: timeout, coverage 0.998 (bound 1.000)
gvdx explore --map plans/plan-141.yaml --method greedy --start 15.750,20.150,-1.4158 --seed 110142599 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=362 --max-time 1586
# greedy: timeout, coverage 0.935 (bound 0.996)
gvdx explore --map plans/plan-141.yaml --method greedy --start 15.750,20.150,-1.4158 --seed 110142599 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=362 --max-time 1586
# mexplore: finished, coverage 0.932 (bound 0.996)
gvdx explore --map plans/plan-141.yaml --method mexplore --start 15.750,20.150,-1.4158 --seed 110142599 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=362 --max-time 1586
# rrt: finished, coverage 0.929 (bound 0.996)
gvdx explore --map plans/plan-141.yaml --method rrt --start 15.750,20.150,-1.4158 --seed 110142599 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=362 --max-time 1586
# greedy: timeout, coverage 0.540 (bound 0.544)
gvdx explore --map plans/plan-143.yaml --method greedy --start 10.050,4.050,1.8563 --seed 110144617 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=496 --max-time 2580
# nearest: timeout, coverage 0.424 (bound 0.470)
gvdx explore --map plans/plan-143.yaml --method nearest --start 10.050,4.050,1.8563 --seed 110144617 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=496 --max-time 2580
# greedy: timeout, coverage 0.422 (bound 0.470)
gvdx explore --map plans/plan-143.yaml --method greedy --start 10.050,4.050,1.8563 --seed 110144617 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=496 --max-time 2580
# rrt: stuck, coverage 0.417 (bound 0.470)
gvdx explore --map plans/plan-143.yaml --method rrt --start 10.050,4.050,1.8563 --seed 110144617 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=496 --max-time 2580
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-144.yaml --method greedy --start 12.850,2.550,1.8705 --seed 110145626 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 850
# rrt: timeout, coverage 0.984 (bound 1.000)
gvdx explore --map plans/plan-144.yaml --method rrt --start 12.850,2.550,1.8705 --seed 110145626 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 850
# rrt: timeout, coverage 0.867 (bound 1.000)
gvdx explore --map plans/plan-144.yaml --method rrt --start 12.850,2.550,1.8705 --seed 110145626 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 850
# greedy: stuck, coverage 0.942 (bound 1.000)
gvdx explore --map plans/plan-145.yaml --method greedy --start 7.450,11.350,2.4681 --seed 110146635 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 884
# greedy: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-146.yaml --method greedy --start 22.150,14.550,1.4130 --seed 110147644 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=445 --max-time 2268
# rrt: timeout, coverage 0.994 (bound 1.000)
gvdx explore --map plans/plan-146.yaml --method rrt --start 22.150,14.550,1.4130 --seed 110147644 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=445 --max-time 2268
# nearest: timeout, coverage 0.890 (bound 0.968)
gvdx explore --map plans/plan-146.yaml --method nearest --start 22.150,14.550,1.4130 --seed 110147644 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=445 --max-time 2268
# greedy: timeout, coverage 0.860 (bound 0.968)
gvdx explore --map plans/plan-146.yaml --method greedy --start 22.150,14.550,1.4130 --seed 110147644 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=445 --max-time 2268
# mexplore: stuck, coverage 0.674 (bound 0.968)
gvdx explore --map plans/plan-146.yaml --method mexplore --start 22.150,14.550,1.4130 --seed 110147644 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=445 --max-time 2268
# rrt: timeout, coverage 0.899 (bound 0.968)
gvdx explore --map plans/plan-146.yaml --method rrt --start 22.150,14.550,1.4130 --seed 110147644 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=445 --max-time 2268
# nearest: timeout, coverage 0.983 (bound 0.986)
gvdx explore --map plans/plan-147.yaml --method nearest --start 19.650,42.150,-2.1656 --seed 110148653 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=577 --max-time 3167
# greedy: timeout, coverage 0.858 (bound 0.986)
gvdx explore --map plans/plan-147.yaml --method greedy --start 19.650,42.150,-2.1656 --seed 110148653 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=577 --max-time 3167
# rrt: timeout, coverage 0.758 (bound 0.986)
gvdx explore --map plans/plan-147.yaml --method rrt --start 19.650,42.150,-2.1656 --seed 110148653 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=577 --max-time 3167
# nearest: timeout, coverage 0.901 (bound 0.970)
gvdx explore --map plans/plan-147.yaml --method nearest --start 19.650,42.150,-2.1656 --seed 110148653 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=577 --max-time 3167
# greedy: timeout, coverage 0.819 (bound 0.970)
gvdx explore --map plans/plan-147.yaml --method greedy --start 19.650,42.150,-2.1656 --seed 110148653 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=577 --max-time 3167
# mexplore: stuck, coverage 0.503 (bound 0.970)
gvdx explore --map plans/plan-147.yaml --method mexplore --start 19.650,42.150,-2.1656 --seed 110148653 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=577 --max-time 3167
# rrt: timeout, coverage 0.789 (bound 0.970)
gvdx explore --map plans/plan-147.yaml --method rrt --start 19.650,42.150,-2.1656 --seed 110148653 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=577 --max-time 3167
# nearest: stuck, coverage 0.572 (bound 0.992)
gvdx explore --map plans/plan-149.yaml --method nearest --start 8.050,12.450,1.0472 --seed 110150671 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1188
# greedy: timeout, coverage 0.917 (bound 0.992)
gvdx explore --map plans/plan-149.yaml --method greedy --start 8.050,12.450,1.0472 --seed 110150671 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1188
# mexplore: stuck, coverage 0.729 (bound 0.992)
gvdx explore --map plans/plan-149.yaml --method mexplore --start 8.050,12.450,1.0472 --seed 110150671 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1188
# rrt: timeout, coverage 0.754 (bound 0.992)
gvdx explore --map plans/plan-149.yaml --method rrt --start 8.050,12.450,1.0472 --seed 110150671 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1188
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-151.yaml --method greedy --start 11.850,0.550,2.0777 --seed 110152689 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1243
# greedy: timeout, coverage 0.933 (bound 1.000)
gvdx explore --map plans/plan-151.yaml --method greedy --start 11.850,0.550,2.0777 --seed 110152689 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1243
# greedy: timeout, coverage 0.725 (bound 1.000)
gvdx explore --map plans/plan-152.yaml --method greedy --start 3.450,12.750,0.6661 --seed 110153698 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1149
# rrt: timeout, coverage 0.684 (bound 1.000)
gvdx explore --map plans/plan-152.yaml --method rrt --start 3.450,12.750,0.6661 --seed 110153698 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1149
# greedy: timeout, coverage 0.601 (bound 0.660)
gvdx explore --map plans/plan-152.yaml --method greedy --start 3.450,12.750,0.6661 --seed 110153698 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1149
# rrt: timeout, coverage 0.548 (bound 0.660)
gvdx explore --map plans/plan-152.yaml --method rrt --start 3.450,12.750,0.6661 --seed 110153698 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1149
# rrt: finished, coverage 0.846 (bound 1.000)
gvdx explore --map plans/plan-153.yaml --method rrt --start 20.250,12.950,-3.0864 --seed 110154707 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 1254
# greedy: timeout, coverage 0.930 (bound 1.000)
gvdx explore --map plans/plan-154.yaml --method greedy --start 3.250,3.550,-1.0666 --seed 110155716 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 865
# rrt: timeout, coverage 0.960 (bound 1.000)
gvdx explore --map plans/plan-154.yaml --method rrt --start 3.250,3.550,-1.0666 --seed 110155716 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 865
# greedy: timeout, coverage 0.796 (bound 1.000)
gvdx explore --map plans/plan-154.yaml --method greedy --start 3.250,3.550,-1.0666 --seed 110155716 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 865
# rrt: finished, coverage 0.361 (bound 1.000)
gvdx explore --map plans/plan-154.yaml --method rrt --start 3.250,3.550,-1.0666 --seed 110155716 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 865
# greedy: timeout, coverage 0.998 (bound 1.000)
gvdx explore --map plans/plan-159.yaml --method greedy --start 5.950,16.550,-0.1722 --seed 110160761 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 992
# greedy: timeout, coverage 0.935 (bound 1.000)
gvdx explore --map plans/plan-159.yaml --method greedy --start 5.950,16.550,-0.1722 --seed 110160761 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 992
# mexplore: stuck, coverage 0.222 (bound 0.384)
gvdx explore --map plans/plan-161.yaml --method mexplore --start 10.050,1.050,-2.4784 --seed 110162779 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 849
# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-164.yaml --method nearest --start 4.650,11.350,2.3801 --seed 110165806 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 898
# greedy: timeout, coverage 0.723 (bound 1.000)
gvdx explore --map plans/plan-164.yaml --method greedy --start 4.650,11.350,2.3801 --seed 110165806 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 898
# rrt: timeout, coverage 0.967 (bound 1.000)
gvdx explore --map plans/plan-164.yaml --method rrt --start 4.650,11.350,2.3801 --seed 110165806 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=300 --max-time 898
# nearest: timeout, coverage 0.884 (bound 1.000)
gvdx explore --map plans/plan-164.yaml --method nearest --start 4.650,11.350,2.3801 --seed 110165806 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 898
# greedy: timeout, coverage 0.854 (bound 1.000)
gvdx explore --map plans/plan-164.yaml --method greedy --start 4.650,11.350,2.3801 --seed 110165806 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 898
# rrt: timeout, coverage 0.768 (bound 1.000)
gvdx explore --map plans/plan-164.yaml --method rrt --start 4.650,11.350,2.3801 --seed 110165806 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 898
# greedy: stuck, coverage 0.725 (bound 0.781)
gvdx explore --map plans/plan-165.yaml --method greedy --start 2.950,1.250,-1.5804 --seed 110166815 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 807
# nearest: stuck, coverage 0.930 (bound 0.989)
gvdx explore --map plans/plan-167.yaml --method nearest --start 21.450,12.150,0.3204 --seed 110168833 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1136
# greedy: timeout, coverage 0.931 (bound 0.989)
gvdx explore --map plans/plan-167.yaml --method greedy --start 21.450,12.150,0.3204 --seed 110168833 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1136
# mexplore: stuck, coverage 0.929 (bound 0.989)
gvdx explore --map plans/plan-167.yaml --method mexplore --start 21.450,12.150,0.3204 --seed 110168833 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1136
# rrt: timeout, coverage 0.920 (bound 0.989)
gvdx explore --map plans/plan-167.yaml --method rrt --start 21.450,12.150,0.3204 --seed 110168833 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300 --max-time 1136
# nearest: timeout, coverage 0.818 (bound 0.818)
gvdx explore --map plans/plan-169.yaml --method nearest --start 23.850,7.050,2.2216 --seed 110170851 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=663 --max-time 4155
# greedy: timeout, coverage 0.792 (bound 0.818)
gvdx explore --map plans/plan-169.yaml --method greedy --start 23.850,7.050,2.2216 --seed 110170851 --deterministic --set laser.noise_stddev_m=0 --set sim.stuck_time_s=663 --max-time 4155
