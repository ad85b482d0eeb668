# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-1.yaml --method greedy --start 5.15,2.0500000000000003,2.2052797309079946 --seed 373002128 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1000.05
# greedy: timeout, coverage 0.915 (bound 1.000)
gvdx explore --map plans/plan-1.yaml --method greedy --start 5.15,2.0500000000000003,2.2052797309079946 --seed 373002128 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1000.05
# rrt: timeout, coverage 0.715 (bound 1.000)
gvdx explore --map plans/plan-1.yaml --method rrt --start 5.15,2.0500000000000003,2.2052797309079946 --seed 373002128 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1000.05
# greedy: timeout, coverage 0.983 (bound 1.000)
gvdx explore --map plans/plan-3.yaml --method greedy --start 48.35,33.65,2.31917626160428 --seed 373004146 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=616.0000000000001 --max-time 3599.8199999999997
# rrt: finished, coverage 0.042 (bound 1.000)
gvdx explore --map plans/plan-3.yaml --method rrt --start 48.35,33.65,2.31917626160428 --seed 373004146 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=616.0000000000001 --max-time 3599.8199999999997
# greedy: timeout, coverage 0.907 (bound 0.992)
gvdx explore --map plans/plan-3.yaml --method greedy --start 48.35,33.65,2.31917626160428 --seed 373004146 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=616.0000000000001 --max-time 3599.8199999999997
# greedy: timeout, coverage 0.997 (bound 1.000)
gvdx explore --map plans/plan-4.yaml --method greedy --start 16.75,2.25,0.5312508902748072 --seed 373005155 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=421.33333333333337 --max-time 2017.905
# nearest: timeout, coverage 0.902 (bound 0.969)
gvdx explore --map plans/plan-4.yaml --method nearest --start 16.75,2.25,0.5312508902748072 --seed 373005155 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=421.33333333333337 --max-time 2017.905
# greedy: timeout, coverage 0.867 (bound 0.969)
gvdx explore --map plans/plan-4.yaml --method greedy --start 16.75,2.25,0.5312508902748072 --seed 373005155 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=421.33333333333337 --max-time 2017.905
# mexplore: stuck, coverage 0.357 (bound 0.969)
gvdx explore --map plans/plan-4.yaml --method mexplore --start 16.75,2.25,0.5312508902748072 --seed 373005155 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=421.33333333333337 --max-time 2017.905
# rrt: timeout, coverage 0.889 (bound 0.969)
gvdx explore --map plans/plan-4.yaml --method rrt --start 16.75,2.25,0.5312508902748072 --seed 373005155 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=421.33333333333337 --max-time 2017.905
# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-7.yaml --method nearest --start 22.25,16.650000000000002,-0.7186429867667345 --seed 373008182 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=598.6666666666666 --max-time 3304.275
# greedy: timeout, coverage 0.885 (bound 1.000)
gvdx explore --map plans/plan-7.yaml --method greedy --start 22.25,16.650000000000002,-0.7186429867667345 --seed 373008182 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=598.6666666666666 --max-time 3304.275
# mexplore: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-7.yaml --method mexplore --start 22.25,16.650000000000002,-0.7186429867667345 --seed 373008182 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=598.6666666666666 --max-time 3304.275
# rrt: timeout, coverage 0.998 (bound 1.000)
gvdx explore --map plans/plan-7.yaml --method rrt --start 22.25,16.650000000000002,-0.7186429867667345 --seed 373008182 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=598.6666666666666 --max-time 3304.275
# nearest: timeout, coverage 0.937 (bound 1.000)
gvdx explore --map plans/plan-7.yaml --method nearest --start 22.25,16.650000000000002,-0.7186429867667345 --seed 373008182 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=598.6666666666666 --max-time 3304.275
# greedy: timeout, coverage 0.871 (bound 1.000)
gvdx explore --map plans/plan-7.yaml --method greedy --start 22.25,16.650000000000002,-0.7186429867667345 --seed 373008182 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=598.6666666666666 --max-time 3304.275
# mexplore: stuck, coverage 0.874 (bound 1.000)
gvdx explore --map plans/plan-7.yaml --method mexplore --start 22.25,16.650000000000002,-0.7186429867667345 --seed 373008182 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=598.6666666666666 --max-time 3304.275
# rrt: timeout, coverage 0.907 (bound 1.000)
gvdx explore --map plans/plan-7.yaml --method rrt --start 22.25,16.650000000000002,-0.7186429867667345 --seed 373008182 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=598.6666666666666 --max-time 3304.275
# mexplore: stuck, coverage 0.864 (bound 1.000)
gvdx explore --map plans/plan-11.yaml --method mexplore --start 3.35,8.65,-1.3243151522952943 --seed 373012218 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 784.5
# mexplore: stuck, coverage 0.771 (bound 1.000)
gvdx explore --map plans/plan-11.yaml --method mexplore --start 3.35,8.65,-1.3243151522952943 --seed 373012218 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 784.5
# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-12.yaml --method nearest --start 2.25,25.85,-2.5803082167942453 --seed 373013227 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=390.66666666666663 --max-time 1862.5199999999998
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-12.yaml --method greedy --start 2.25,25.85,-2.5803082167942453 --seed 373013227 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=390.66666666666663 --max-time 1862.5199999999998
# greedy: timeout, coverage 0.946 (bound 1.000)
gvdx explore --map plans/plan-12.yaml --method greedy --start 2.25,25.85,-2.5803082167942453 --seed 373013227 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=390.66666666666663 --max-time 1862.5199999999998
# greedy: timeout, coverage 0.988 (bound 1.000)
gvdx explore --map plans/plan-14.yaml --method greedy --start 1.85,3.45,-2.1214343175888177 --seed 373015245 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=544.6666666666667 --max-time 3063.3
# nearest: timeout, coverage 0.943 (bound 0.998)
gvdx explore --map plans/plan-14.yaml --method nearest --start 1.85,3.45,-2.1214343175888177 --seed 373015245 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=544.6666666666667 --max-time 3063.3
# greedy: timeout, coverage 0.830 (bound 0.998)
gvdx explore --map plans/plan-14.yaml --method greedy --start 1.85,3.45,-2.1214343175888177 --seed 373015245 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=544.6666666666667 --max-time 3063.3
# rrt: timeout, coverage 0.939 (bound 0.998)
gvdx explore --map plans/plan-14.yaml --method rrt --start 1.85,3.45,-2.1214343175888177 --seed 373015245 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=544.6666666666667 --max-time 3063.3
# greedy: timeout, coverage 0.904 (bound 1.000)
gvdx explore --map plans/plan-18.yaml --method greedy --start 2.85,24.150000000000002,0.5281953299746229 --seed 373019281 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1212.0
# rrt: timeout, coverage 0.943 (bound 1.000)
gvdx explore --map plans/plan-18.yaml --method rrt --start 2.85,24.150000000000002,0.5281953299746229 --seed 373019281 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1212.0
# nearest: stuck, coverage 0.890 (bound 0.980)
gvdx explore --map plans/plan-18.yaml --method nearest --start 2.85,24.150000000000002,0.5281953299746229 --seed 373019281 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1212.0
# greedy: timeout, coverage 0.825 (bound 0.980)
gvdx explore --map plans/plan-18.yaml --method greedy --start 2.85,24.150000000000002,0.5281953299746229 --seed 373019281 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1212.0
# rrt: timeout, coverage 0.711 (bound 0.980)
gvdx explore --map plans/plan-18.yaml --method rrt --start 2.85,24.150000000000002,0.5281953299746229 --seed 373019281 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1212.0
# greedy: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-19.yaml --method greedy --start 11.75,13.15,0.3947553585964849 --seed 373020290 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1244.49
# greedy: timeout, coverage 0.940 (bound 1.000)
gvdx explore --map plans/plan-19.yaml --method greedy --start 11.75,13.15,0.3947553585964849 --seed 373020290 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1244.49
# greedy: timeout, coverage 0.982 (bound 1.000)
gvdx explore --map plans/plan-21.yaml --method greedy --start 4.45,10.950000000000001,-1.7938009738841802 --seed 373022308 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=628.0 --max-time 3678.0000000000005
# nearest: stuck, coverage 0.987 (bound 1.000)
gvdx explore --map plans/plan-22.yaml --method nearest --start 16.650000000000002,58.150000000000006,2.526356739260791 --seed 373023317 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=673.3333333333334 --max-time 4290.0
# greedy: stuck, coverage 0.986 (bound 1.000)
gvdx explore --map plans/plan-22.yaml --method greedy --start 16.650000000000002,58.150000000000006,2.526356739260791 --seed 373023317 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=673.3333333333334 --max-time 4290.0
# greedy: timeout, coverage 0.895 (bound 1.000)
gvdx explore --map plans/plan-24.yaml --method greedy --start 24.85,21.450000000000003,-1.933968880297961 --seed 373025335 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=409.33333333333337 --max-time 2007.7350000000001
# rrt: timeout, coverage 0.893 (bound 1.000)
gvdx explore --map plans/plan-24.yaml --method rrt --start 24.85,21.450000000000003,-1.933968880297961 --seed 373025335 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=409.33333333333337 --max-time 2007.7350000000001
# greedy: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-25.yaml --method greedy --start 45.550000000000004,6.65,-1.7314215025041482 --seed 373026344 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=561.3333333333334 --max-time 3056.7750000000005
# rrt: finished, coverage 0.299 (bound 1.000)
gvdx explore --map plans/plan-25.yaml --method rrt --start 45.550000000000004,6.65,-1.7314215025041482 --seed 373026344 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=561.3333333333334 --max-time 3056.7750000000005
# nearest: timeout, coverage 0.942 (bound 0.990)
gvdx explore --map plans/plan-25.yaml --method nearest --start 45.550000000000004,6.65,-1.7314215025041482 --seed 373026344 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=561.3333333333334 --max-time 3056.7750000000005
# greedy: timeout, coverage 0.734 (bound 0.990)
gvdx explore --map plans/plan-25.yaml --method greedy --start 45.550000000000004,6.65,-1.7314215025041482 --seed 373026344 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=561.3333333333334 --max-time 3056.7750000000005
# mexplore: stuck, coverage 0.725 (bound 0.990)
gvdx explore --map plans/plan-25.yaml --method mexplore --start 45.550000000000004,6.65,-1.7314215025041482 --seed 373026344 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=561.3333333333334 --max-time 3056.7750000000005
# rrt: timeout, coverage 0.917 (bound 0.990)
gvdx explore --map plans/plan-25.yaml --method rrt --start 45.550000000000004,6.65,-1.7314215025041482 --seed 373026344 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=561.3333333333334 --max-time 3056.7750000000005
# greedy: timeout, coverage 0.930 (bound 0.957)
gvdx explore --map plans/plan-28.yaml --method greedy --start 4.8500000000000005,10.450000000000001,0.5995628844545964 --seed 373029371 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1073.295
# mexplore: stuck, coverage 0.366 (bound 0.957)
gvdx explore --map plans/plan-28.yaml --method mexplore --start 4.8500000000000005,10.450000000000001,0.5995628844545964 --seed 373029371 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1073.295
# rrt: timeout, coverage 0.891 (bound 0.957)
gvdx explore --map plans/plan-28.yaml --method rrt --start 4.8500000000000005,10.450000000000001,0.5995628844545964 --seed 373029371 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1073.295
# greedy: timeout, coverage 0.848 (bound 0.954)
gvdx explore --map plans/plan-28.yaml --method greedy --start 4.8500000000000005,10.450000000000001,0.5995628844545964 --seed 373029371 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1073.295
# rrt: timeout, coverage 0.839 (bound 0.954)
gvdx explore --map plans/plan-28.yaml --method rrt --start 4.8500000000000005,10.450000000000001,0.5995628844545964 --seed 373029371 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1073.295
# greedy: timeout, coverage 0.515 (bound 0.575)
gvdx explore --map plans/plan-29.yaml --method greedy --start 1.4500000000000002,14.850000000000001,0.32023722887164574 --seed 373030380 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1054.08
# mexplore: stuck, coverage 0.465 (bound 0.575)
gvdx explore --map plans/plan-29.yaml --method mexplore --start 1.4500000000000002,14.850000000000001,0.32023722887164574 --seed 373030380 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1054.08
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-32.yaml --method greedy --start 19.650000000000002,14.15,1.7688095609305474 --seed 373033407 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1342.98
# greedy: timeout, coverage 0.942 (bound 1.000)
gvdx explore --map plans/plan-32.yaml --method greedy --start 19.650000000000002,14.15,1.7688095609305474 --seed 373033407 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1342.98
# greedy: timeout, coverage 0.972 (bound 1.000)
gvdx explore --map plans/plan-33.yaml --method greedy --start 19.85,21.950000000000003,2.1959156268936386 --seed 373034416 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=599.3333333333334 --max-time 3383.07
# greedy: timeout, coverage 0.942 (bound 1.000)
gvdx explore --map plans/plan-33.yaml --method greedy --start 19.85,21.950000000000003,2.1959156268936386 --seed 373034416 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=599.3333333333334 --max-time 3383.07
# mexplore: stuck, coverage 0.633 (bound 1.000)
gvdx explore --map plans/plan-33.yaml --method mexplore --start 19.85,21.950000000000003,2.1959156268936386 --seed 373034416 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=599.3333333333334 --max-time 3383.07
# nearest: timeout, coverage 0.714 (bound 1.000)
gvdx explore --map plans/plan-34.yaml --method nearest --start 24.25,1.25,1.2039781301834598 --seed 373035425 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=380.6666666666667 --max-time 1819.5
# greedy: timeout, coverage 0.527 (bound 1.000)
gvdx explore --map plans/plan-34.yaml --method greedy --start 24.25,1.25,1.2039781301834598 --seed 373035425 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=380.6666666666667 --max-time 1819.5
# mexplore: stuck, coverage 0.509 (bound 1.000)
gvdx explore --map plans/plan-34.yaml --method mexplore --start 24.25,1.25,1.2039781301834598 --seed 373035425 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=380.6666666666667 --max-time 1819.5
# rrt: finished, coverage 0.052 (bound 1.000)
gvdx explore --map plans/plan-34.yaml --method rrt --start 24.25,1.25,1.2039781301834598 --seed 373035425 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=380.6666666666667 --max-time 1819.5
# nearest: timeout, coverage 0.523 (bound 0.803)
gvdx explore --map plans/plan-34.yaml --method nearest --start 24.25,1.25,1.2039781301834598 --seed 373035425 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=380.6666666666667 --max-time 1819.5
# greedy: timeout, coverage 0.561 (bound 0.803)
gvdx explore --map plans/plan-34.yaml --method greedy --start 24.25,1.25,1.2039781301834598 --seed 373035425 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=380.6666666666667 --max-time 1819.5
# mexplore: timeout, coverage 0.604 (bound 0.803)
gvdx explore --map plans/plan-34.yaml --method mexplore --start 24.25,1.25,1.2039781301834598 --seed 373035425 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=380.6666666666667 --max-time 1819.5
# mexplore: timeout, coverage 0.798 (bound 1.000)
gvdx explore --map plans/plan-35.yaml --method mexplore --start 2.45,7.8500000000000005,-2.9304427928505024 --seed 373036434 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 867.0
# nearest: timeout, coverage 0.888 (bound 0.924)
gvdx explore --map plans/plan-40.yaml --method nearest --start 40.85,4.95,-0.37067030238349297 --seed 373041479 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=443.33333333333337 --max-time 2143.5
# greedy: timeout, coverage 0.891 (bound 0.924)
gvdx explore --map plans/plan-40.yaml --method greedy --start 40.85,4.95,-0.37067030238349297 --seed 373041479 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=443.33333333333337 --max-time 2143.5
# rrt: timeout, coverage 0.882 (bound 0.924)
gvdx explore --map plans/plan-40.yaml --method rrt --start 40.85,4.95,-0.37067030238349297 --seed 373041479 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=443.33333333333337 --max-time 2143.5
# greedy: stuck, coverage 0.264 (bound 0.301)
gvdx explore --map plans/plan-40.yaml --method greedy --start 40.85,4.95,-0.37067030238349297 --seed 373041479 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=443.33333333333337 --max-time 2143.5
# mexplore: stuck, coverage 0.223 (bound 0.301)
gvdx explore --map plans/plan-40.yaml --method mexplore --start 40.85,4.95,-0.37067030238349297 --seed 373041479 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=443.33333333333337 --max-time 2143.5
# rrt: stuck, coverage 0.185 (bound 0.301)
gvdx explore --map plans/plan-40.yaml --method rrt --start 40.85,4.95,-0.37067030238349297 --seed 373041479 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=443.33333333333337 --max-time 2143.5
# greedy: timeout, coverage 0.591 (bound 0.602)
gvdx explore --map plans/plan-44.yaml --method greedy --start 20.450000000000003,58.550000000000004,-2.8680511980644594 --seed 373045515 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=749.3333333333334 --max-time 5316.0
# nearest: stuck, coverage 0.265 (bound 0.531)
gvdx explore --map plans/plan-44.yaml --method nearest --start 20.450000000000003,58.550000000000004,-2.8680511980644594 --seed 373045515 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=749.3333333333334 --max-time 5316.0
# greedy: timeout, coverage 0.488 (bound 0.531)
gvdx explore --map plans/plan-44.yaml --method greedy --start 20.450000000000003,58.550000000000004,-2.8680511980644594 --seed 373045515 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=749.3333333333334 --max-time 5316.0
# mexplore: stuck, coverage 0.470 (bound 0.531)
gvdx explore --map plans/plan-44.yaml --method mexplore --start 20.450000000000003,58.550000000000004,-2.8680511980644594 --seed 373045515 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=749.3333333333334 --max-time 5316.0
# greedy: timeout, coverage 0.551 (bound 0.603)
gvdx explore --map plans/plan-46.yaml --method greedy --start 8.450000000000001,22.85,-0.4675686256262348 --seed 373047533 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=374.0 --max-time 1779.5699999999997
# mexplore: stuck, coverage 0.478 (bound 0.603)
gvdx explore --map plans/plan-46.yaml --method mexplore --start 8.450000000000001,22.85,-0.4675686256262348 --seed 373047533 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=374.0 --max-time 1779.5699999999997
# nearest: timeout, coverage 0.891 (bound 0.933)
gvdx explore --map plans/plan-47.yaml --method nearest --start 22.55,14.75,2.3808896862344815 --seed 373048542 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=382.0 --max-time 1798.8
# greedy: timeout, coverage 0.848 (bound 0.933)
gvdx explore --map plans/plan-47.yaml --method greedy --start 22.55,14.75,2.3808896862344815 --seed 373048542 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=382.0 --max-time 1798.8
# rrt: timeout, coverage 0.923 (bound 0.933)
gvdx explore --map plans/plan-47.yaml --method rrt --start 22.55,14.75,2.3808896862344815 --seed 373048542 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=382.0 --max-time 1798.8
# nearest: stuck, coverage 0.471 (bound 0.583)
gvdx explore --map plans/plan-47.yaml --method nearest --start 22.55,14.75,2.3808896862344815 --seed 373048542 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=382.0 --max-time 1798.8
# greedy: stuck, coverage 0.370 (bound 0.583)
gvdx explore --map plans/plan-47.yaml --method greedy --start 22.55,14.75,2.3808896862344815 --seed 373048542 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=382.0 --max-time 1798.8
# mexplore: stuck, coverage 0.530 (bound 0.583)
gvdx explore --map plans/plan-47.yaml --method mexplore --start 22.55,14.75,2.3808896862344815 --seed 373048542 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=382.0 --max-time 1798.8
# rrt: timeout, coverage 0.527 (bound 0.583)
gvdx explore --map plans/plan-47.yaml --method rrt --start 22.55,14.75,2.3808896862344815 --seed 373048542 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=382.0 --max-time 1798.8
# nearest: timeout, coverage 0.993 (bound 1.000)
gvdx explore --map plans/plan-50.yaml --method nearest --start 2.95,12.65,2.1078921729597555 --seed 373051569 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=328.6666666666667 --max-time 1468.5
# greedy: stuck, coverage 0.583 (bound 1.000)
gvdx explore --map plans/plan-50.yaml --method greedy --start 2.95,12.65,2.1078921729597555 --seed 373051569 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=328.6666666666667 --max-time 1468.5
# rrt: timeout, coverage 0.727 (bound 1.000)
gvdx explore --map plans/plan-50.yaml --method rrt --start 2.95,12.65,2.1078921729597555 --seed 373051569 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=328.6666666666667 --max-time 1468.5
# nearest: timeout, coverage 0.911 (bound 1.000)
gvdx explore --map plans/plan-50.yaml --method nearest --start 2.95,12.65,2.1078921729597555 --seed 373051569 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=328.6666666666667 --max-time 1468.5
# greedy: stuck, coverage 0.348 (bound 1.000)
gvdx explore --map plans/plan-50.yaml --method greedy --start 2.95,12.65,2.1078921729597555 --seed 373051569 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=328.6666666666667 --max-time 1468.5
# mexplore: finished, coverage 0.449 (bound 1.000)
gvdx explore --map plans/plan-50.yaml --method mexplore --start 2.95,12.65,2.1078921729597555 --seed 373051569 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=328.6666666666667 --max-time 1468.5
# rrt: timeout, coverage 0.693 (bound 1.000)
gvdx explore --map plans/plan-50.yaml --method rrt --start 2.95,12.65,2.1078921729597555 --seed 373051569 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=328.6666666666667 --max-time 1468.5
# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-53.yaml --method nearest --start 10.450000000000001,17.95,2.895853170190696 --seed 373054596 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=336.0 --max-time 1519.425
# greedy: timeout, coverage 0.942 (bound 1.000)
gvdx explore --map plans/plan-53.yaml --method greedy --start 10.450000000000001,17.95,2.895853170190696 --seed 373054596 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=336.0 --max-time 1519.425
# mexplore: stuck, coverage 0.217 (bound 1.000)
gvdx explore --map plans/plan-53.yaml --method mexplore --start 10.450000000000001,17.95,2.895853170190696 --seed 373054596 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=336.0 --max-time 1519.425
# rrt: timeout, coverage 0.992 (bound 1.000)
gvdx explore --map plans/plan-53.yaml --method rrt --start 10.450000000000001,17.95,2.895853170190696 --seed 373054596 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=336.0 --max-time 1519.425
# nearest: timeout, coverage 0.885 (bound 0.985)
gvdx explore --map plans/plan-53.yaml --method nearest --start 10.450000000000001,17.95,2.895853170190696 --seed 373054596 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=336.0 --max-time 1519.425
# greedy: timeout, coverage 0.655 (bound 0.985)
gvdx explore --map plans/plan-53.yaml --method greedy --start 10.450000000000001,17.95,2.895853170190696 --seed 373054596 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=336.0 --max-time 1519.425
# mexplore: timeout, coverage 0.884 (bound 0.985)
gvdx explore --map plans/plan-53.yaml --method mexplore --start 10.450000000000001,17.95,2.895853170190696 --seed 373054596 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=336.0 --max-time 1519.425
# rrt: timeout, coverage 0.823 (bound 0.985)
gvdx explore --map plans/plan-53.yaml --method rrt --start 10.450000000000001,17.95,2.895853170190696 --seed 373054596 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=336.0 --max-time 1519.425
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-56.yaml --method greedy --start 2.6500000000000004,48.050000000000004,-0.20579176856601888 --seed 373057623 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=633.3333333333334 --max-time 3771.96
# mexplore: stuck, coverage 0.689 (bound 0.780)
gvdx explore --map plans/plan-60.yaml --method mexplore --start 7.75,10.450000000000001,-1.01351583281799 --seed 373061659 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 908.6999999999999
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-61.yaml --method greedy --start 5.8500000000000005,13.25,-3.060849539560473 --seed 373062668 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1175.1
# greedy: timeout, coverage 0.942 (bound 1.000)
gvdx explore --map plans/plan-61.yaml --method greedy --start 5.8500000000000005,13.25,-3.060849539560473 --seed 373062668 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1175.1
# greedy: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-63.yaml --method greedy --start 0.9500000000000001,6.15,1.060421617763927 --seed 373064686 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 908.88
# rrt: timeout, coverage 0.983 (bound 1.000)
gvdx explore --map plans/plan-63.yaml --method rrt --start 0.9500000000000001,6.15,1.060421617763927 --seed 373064686 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 908.88
# greedy: timeout, coverage 0.887 (bound 1.000)
gvdx explore --map plans/plan-63.yaml --method greedy --start 0.9500000000000001,6.15,1.060421617763927 --seed 373064686 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 908.88
# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-65.yaml --method nearest --start 8.05,3.25,-0.05495343118596896 --seed 373066704 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=322.0 --max-time 1410.48
# greedy: timeout, coverage 0.992 (bound 1.000)
gvdx explore --map plans/plan-65.yaml --method greedy --start 8.05,3.25,-0.05495343118596896 --seed 373066704 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=322.0 --max-time 1410.48
# greedy: timeout, coverage 0.927 (bound 1.000)
gvdx explore --map plans/plan-65.yaml --method greedy --start 8.05,3.25,-0.05495343118596896 --seed 373066704 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=322.0 --max-time 1410.48
# greedy: timeout, coverage 0.928 (bound 1.000)
gvdx explore --map plans/plan-69.yaml --method greedy --start 11.55,5.3500000000000005,2.8530335794849346 --seed 373070740 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1032.285
# mexplore: stuck, coverage 0.929 (bound 1.000)
gvdx explore --map plans/plan-69.yaml --method mexplore --start 11.55,5.3500000000000005,2.8530335794849346 --seed 373070740 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1032.285
# greedy: timeout, coverage 0.897 (bound 1.000)
gvdx explore --map plans/plan-72.yaml --method greedy --start 12.450000000000001,13.05,-2.4048847086193965 --seed 373073767 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1140.9299999999998
# rrt: timeout, coverage 0.513 (bound 1.000)
gvdx explore --map plans/plan-72.yaml --method rrt --start 12.450000000000001,13.05,-2.4048847086193965 --seed 373073767 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1140.9299999999998
# greedy: timeout, coverage 0.795 (bound 1.000)
gvdx explore --map plans/plan-72.yaml --method greedy --start 12.450000000000001,13.05,-2.4048847086193965 --seed 373073767 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1140.9299999999998
# rrt: timeout, coverage 0.591 (bound 1.000)
gvdx explore --map plans/plan-72.yaml --method rrt --start 12.450000000000001,13.05,-2.4048847086193965 --seed 373073767 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1140.9299999999998
# rrt: finished, coverage 0.920 (bound 1.000)
gvdx explore --map plans/plan-75.yaml --method rrt --start 4.55,2.5500000000000003,0.5721522288511385 --seed 373076794 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 805.485
# greedy: timeout, coverage 0.971 (bound 1.000)
gvdx explore --map plans/plan-77.yaml --method greedy --start 1.6500000000000001,2.85,-0.4648374914530127 --seed 373078812 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1068.42
# rrt: finished, coverage 0.918 (bound 1.000)
gvdx explore --map plans/plan-77.yaml --method rrt --start 1.6500000000000001,2.85,-0.4648374914530127 --seed 373078812 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1068.42
# greedy: timeout, coverage 0.878 (bound 0.999)
gvdx explore --map plans/plan-77.yaml --method greedy --start 1.6500000000000001,2.85,-0.4648374914530127 --seed 373078812 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1068.42
# greedy: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-81.yaml --method greedy --start 32.050000000000004,11.15,1.69023406057077 --seed 373082848 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=407.3333333333333 --max-time 1988.61
# nearest: stuck, coverage 0.940 (bound 0.999)
gvdx explore --map plans/plan-81.yaml --method nearest --start 32.050000000000004,11.15,1.69023406057077 --seed 373082848 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=407.3333333333333 --max-time 1988.61
# greedy: stuck, coverage 0.844 (bound 0.999)
gvdx explore --map plans/plan-81.yaml --method greedy --start 32.050000000000004,11.15,1.69023406057077 --seed 373082848 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=407.3333333333333 --max-time 1988.61
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-82.yaml --method greedy --start 8.25,15.05,-2.173438811794085 --seed 373083857 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1212.54
# greedy: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-83.yaml --method greedy --start 7.15,22.55,1.414251997697777 --seed 373084866 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=370.0 --max-time 1739.25
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-84.yaml --method greedy --start 15.25,3.95,1.526858213094835 --seed 373085875 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1181.4
# greedy: timeout, coverage 0.946 (bound 1.000)
gvdx explore --map plans/plan-84.yaml --method greedy --start 15.25,3.95,1.526858213094835 --seed 373085875 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1181.4
# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-85.yaml --method nearest --start 21.55,40.85,1.2683098708100955 --seed 373086884 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=653.3333333333334 --max-time 4020.0
# greedy: timeout, coverage 0.908 (bound 1.000)
gvdx explore --map plans/plan-85.yaml --method greedy --start 21.55,40.85,1.2683098708100955 --seed 373086884 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=653.3333333333334 --max-time 4020.0
# rrt: timeout, coverage 0.919 (bound 1.000)
gvdx explore --map plans/plan-85.yaml --method rrt --start 21.55,40.85,1.2683098708100955 --seed 373086884 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=653.3333333333334 --max-time 4020.0
# nearest: timeout, coverage 0.645 (bound 0.693)
gvdx explore --map plans/plan-85.yaml --method nearest --start 21.55,40.85,1.2683098708100955 --seed 373086884 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=653.3333333333334 --max-time 4020.0
# greedy: timeout, coverage 0.615 (bound 0.693)
gvdx explore --map plans/plan-85.yaml --method greedy --start 21.55,40.85,1.2683098708100955 --seed 373086884 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=653.3333333333334 --max-time 4020.0
# mexplore: stuck, coverage 0.519 (bound 0.693)
gvdx explore --map plans/plan-85.yaml --method mexplore --start 21.55,40.85,1.2683098708100955 --seed 373086884 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=653.3333333333334 --max-time 4020.0
# rrt: timeout, coverage 0.633 (bound 0.693)
gvdx explore --map plans/plan-85.yaml --method rrt --start 21.55,40.85,1.2683098708100955 --seed 373086884 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=653.3333333333334 --max-time 4020.0
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-86.yaml --method greedy --start 5.8500000000000005,10.65,-1.3710145261138715 --seed 373087893 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=308.00000000000006 --max-time 1376.4150000000002
# greedy: timeout, coverage 0.865 (bound 0.929)
gvdx explore --map plans/plan-86.yaml --method greedy --start 5.8500000000000005,10.65,-1.3710145261138715 --seed 373087893 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=308.00000000000006 --max-time 1376.4150000000002
# nearest: timeout, coverage 0.993 (bound 1.000)
gvdx explore --map plans/plan-87.yaml --method nearest --start 8.25,4.05,0.0925917253770514 --seed 373088902 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1239.4499999999998
# nearest: timeout, coverage 0.898 (bound 0.993)
gvdx explore --map plans/plan-87.yaml --method nearest --start 8.25,4.05,0.0925917253770514 --seed 373088902 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1239.4499999999998
# greedy: timeout, coverage 0.838 (bound 0.993)
gvdx explore --map plans/plan-87.yaml --method greedy --start 8.25,4.05,0.0925917253770514 --seed 373088902 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1239.4499999999998
# rrt: timeout, coverage 0.828 (bound 0.993)
gvdx explore --map plans/plan-87.yaml --method rrt --start 8.25,4.05,0.0925917253770514 --seed 373088902 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1239.4499999999998
# greedy: timeout, coverage 0.993 (bound 0.998)
gvdx explore --map plans/plan-90.yaml --method greedy --start 3.35,16.75,-0.2163333909705809 --seed 373091929 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1299.84
# mexplore: stuck, coverage 0.625 (bound 0.998)
gvdx explore --map plans/plan-90.yaml --method mexplore --start 3.35,16.75,-0.2163333909705809 --seed 373091929 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1299.84
# rrt: finished, coverage 0.983 (bound 0.998)
gvdx explore --map plans/plan-90.yaml --method rrt --start 3.35,16.75,-0.2163333909705809 --seed 373091929 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1299.84
# greedy: timeout, coverage 0.933 (bound 0.998)
gvdx explore --map plans/plan-90.yaml --method greedy --start 3.35,16.75,-0.2163333909705809 --seed 373091929 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1299.84
# rrt: finished, coverage 0.930 (bound 0.998)
gvdx explore --map plans/plan-90.yaml --method rrt --start 3.35,16.75,-0.2163333909705809 --seed 373091929 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1299.84
# greedy: timeout, coverage 0.995 (bound 1.000)
gvdx explore --map plans/plan-93.yaml --method greedy --start 33.050000000000004,31.450000000000003,1.78922940828709 --seed 373094956 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=521.3333333333334 --max-time 2864.175
# nearest: timeout, coverage 0.938 (bound 0.998)
gvdx explore --map plans/plan-93.yaml --method nearest --start 33.050000000000004,31.450000000000003,1.78922940828709 --seed 373094956 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=521.3333333333334 --max-time 2864.175
# greedy: timeout, coverage 0.933 (bound 0.998)
gvdx explore --map plans/plan-93.yaml --method greedy --start 33.050000000000004,31.450000000000003,1.78922940828709 --seed 373094956 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=521.3333333333334 --max-time 2864.175
# mexplore: stuck, coverage 0.583 (bound 0.998)
gvdx explore --map plans/plan-93.yaml --method mexplore --start 33.050000000000004,31.450000000000003,1.78922940828709 --seed 373094956 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=521.3333333333334 --max-time 2864.175
# rrt: timeout, coverage 0.937 (bound 0.998)
gvdx explore --map plans/plan-93.yaml --method rrt --start 33.050000000000004,31.450000000000003,1.78922940828709 --seed 373094956 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=521.3333333333334 --max-time 2864.175
# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-95.yaml --method nearest --start 29.05,12.65,0.5166853717478208 --seed 373096974 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=611.3333333333334 --max-time 3682.9500000000003
# greedy: timeout, coverage 0.926 (bound 1.000)
gvdx explore --map plans/plan-95.yaml --method greedy --start 29.05,12.65,0.5166853717478208 --seed 373096974 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=611.3333333333334 --max-time 3682.9500000000003
# rrt: timeout, coverage 0.986 (bound 1.000)
gvdx explore --map plans/plan-95.yaml --method rrt --start 29.05,12.65,0.5166853717478208 --seed 373096974 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=611.3333333333334 --max-time 3682.9500000000003
# nearest: timeout, coverage 0.945 (bound 1.000)
gvdx explore --map plans/plan-95.yaml --method nearest --start 29.05,12.65,0.5166853717478208 --seed 373096974 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=611.3333333333334 --max-time 3682.9500000000003
# greedy: timeout, coverage 0.860 (bound 1.000)
gvdx explore --map plans/plan-95.yaml --method greedy --start 29.05,12.65,0.5166853717478208 --seed 373096974 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=611.3333333333334 --max-time 3682.9500000000003
# mexplore: stuck, coverage 0.934 (bound 1.000)
gvdx explore --map plans/plan-95.yaml --method mexplore --start 29.05,12.65,0.5166853717478208 --seed 373096974 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=611.3333333333334 --max-time 3682.9500000000003
# rrt: timeout, coverage 0.891 (bound 1.000)
gvdx explore --map plans/plan-95.yaml --method rrt --start 29.05,12.65,0.5166853717478208 --seed 373096974 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=611.3333333333334 --max-time 3682.9500000000003
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-99.yaml --method greedy --start 24.55,15.05,0.20124253981079665 --seed 373101010 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=320.66666666666663 --max-time 1459.3199999999997
# greedy: timeout, coverage 0.934 (bound 1.000)
gvdx explore --map plans/plan-99.yaml --method greedy --start 24.55,15.05,0.20124253981079665 --seed 373101010 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=320.66666666666663 --max-time 1459.3199999999997
# greedy: timeout, coverage 0.991 (bound 1.000)
gvdx explore --map plans/plan-101.yaml --method greedy --start 34.95,2.35,-1.269054998141341 --seed 373103028 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=482.0 --max-time 2460.5999999999995
# rrt: timeout, coverage 0.982 (bound 1.000)
gvdx explore --map plans/plan-101.yaml --method rrt --start 34.95,2.35,-1.269054998141341 --seed 373103028 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=482.0 --max-time 2460.5999999999995
# nearest: stuck, coverage 0.762 (bound 0.823)
gvdx explore --map plans/plan-101.yaml --method nearest --start 34.95,2.35,-1.269054998141341 --seed 373103028 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=482.0 --max-time 2460.5999999999995
# greedy: timeout, coverage 0.760 (bound 0.823)
gvdx explore --map plans/plan-101.yaml --method greedy --start 34.95,2.35,-1.269054998141341 --seed 373103028 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=482.0 --max-time 2460.5999999999995
# rrt: timeout, coverage 0.754 (bound 0.823)
gvdx explore --map plans/plan-101.yaml --method rrt --start 34.95,2.35,-1.269054998141341 --seed 373103028 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=482.0 --max-time 2460.5999999999995
# nearest: timeout, coverage 0.995 (bound 1.000)
gvdx explore --map plans/plan-103.yaml --method nearest --start 24.35,14.25,1.5149403390458245 --seed 373105046 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=326.00000000000006 --max-time 1488.42
# greedy: timeout, coverage 0.965 (bound 1.000)
gvdx explore --map plans/plan-103.yaml --method greedy --start 24.35,14.25,1.5149403390458245 --seed 373105046 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=326.00000000000006 --max-time 1488.42
# mexplore: finished, coverage 0.652 (bound 1.000)
gvdx explore --map plans/plan-103.yaml --method mexplore --start 24.35,14.25,1.5149403390458245 --seed 373105046 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=326.00000000000006 --max-time 1488.42
# rrt: timeout, coverage 0.670 (bound 1.000)
gvdx explore --map plans/plan-103.yaml --method rrt --start 24.35,14.25,1.5149403390458245 --seed 373105046 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=326.00000000000006 --max-time 1488.42
# rrt: timeout, coverage 0.594 (bound 0.653)
gvdx explore --map plans/plan-103.yaml --method rrt --start 24.35,14.25,1.5149403390458245 --seed 373105046 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=326.00000000000006 --max-time 1488.42
# mexplore: stuck, coverage 0.538 (bound 0.990)
gvdx explore --map plans/plan-104.yaml --method mexplore --start 11.05,19.450000000000003,-0.5454685289175512 --seed 373106055 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1338.225
# nearest: timeout, coverage 0.869 (bound 1.000)
gvdx explore --map plans/plan-105.yaml --method nearest --start 3.95,15.25,-0.837336975384003 --seed 373107064 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1111.6799999999998
# greedy: timeout, coverage 0.662 (bound 1.000)
gvdx explore --map plans/plan-105.yaml --method greedy --start 3.95,15.25,-0.837336975384003 --seed 373107064 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1111.6799999999998
# mexplore: stuck, coverage 0.558 (bound 1.000)
gvdx explore --map plans/plan-105.yaml --method mexplore --start 3.95,15.25,-0.837336975384003 --seed 373107064 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1111.6799999999998
# rrt: timeout, coverage 0.832 (bound 1.000)
gvdx explore --map plans/plan-105.yaml --method rrt --start 3.95,15.25,-0.837336975384003 --seed 373107064 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1111.6799999999998
# nearest: timeout, coverage 0.759 (bound 1.000)
gvdx explore --map plans/plan-105.yaml --method nearest --start 3.95,15.25,-0.837336975384003 --seed 373107064 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1111.6799999999998
# greedy: timeout, coverage 0.487 (bound 1.000)
gvdx explore --map plans/plan-105.yaml --method greedy --start 3.95,15.25,-0.837336975384003 --seed 373107064 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1111.6799999999998
# mexplore: stuck, coverage 0.485 (bound 1.000)
gvdx explore --map plans/plan-105.yaml --method mexplore --start 3.95,15.25,-0.837336975384003 --seed 373107064 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1111.6799999999998
# rrt: timeout, coverage 0.776 (bound 1.000)
gvdx explore --map plans/plan-105.yaml --method rrt --start 3.95,15.25,-0.837336975384003 --seed 373107064 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1111.6799999999998
# greedy: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-106.yaml --method greedy --start 9.65,12.55,2.5484490187588618 --seed 373108073 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1148.5500000000002
# greedy: timeout, coverage 0.936 (bound 1.000)
gvdx explore --map plans/plan-106.yaml --method greedy --start 9.65,12.55,2.5484490187588618 --seed 373108073 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1148.5500000000002
# greedy: timeout, coverage 0.902 (bound 0.908)
gvdx explore --map plans/plan-107.yaml --method greedy --start 5.65,9.950000000000001,-1.6439090493598811 --seed 373109082 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=322.6666666666667 --max-time 1475.085
# greedy: timeout, coverage 0.847 (bound 0.908)
gvdx explore --map plans/plan-107.yaml --method greedy --start 5.65,9.950000000000001,-1.6439090493598811 --seed 373109082 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=322.6666666666667 --max-time 1475.085
# mexplore: stuck, coverage 0.580 (bound 1.000)
gvdx explore --map plans/plan-108.yaml --method mexplore --start 13.55,2.35,0.1832108497189373 --seed 373110091 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 835.5
# mexplore: stuck, coverage 0.516 (bound 1.000)
gvdx explore --map plans/plan-108.yaml --method mexplore --start 13.55,2.35,0.1832108497189373 --seed 373110091 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 835.5
# greedy: timeout, coverage 0.840 (bound 0.939)
gvdx explore --map plans/plan-110.yaml --method greedy --start 5.95,28.650000000000002,-1.8032066317707829 --seed 373112109 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=327.3333333333333 --max-time 1456.17
# mexplore: stuck, coverage 0.848 (bound 0.939)
gvdx explore --map plans/plan-110.yaml --method mexplore --start 5.95,28.650000000000002,-1.8032066317707829 --seed 373112109 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=327.3333333333333 --max-time 1456.17
# mexplore: stuck, coverage 0.423 (bound 1.000)
gvdx explore --map plans/plan-111.yaml --method mexplore --start 8.950000000000001,6.75,2.005764526179221 --seed 373113118 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 883.5
# rrt: finished, coverage 0.933 (bound 1.000)
gvdx explore --map plans/plan-111.yaml --method rrt --start 8.950000000000001,6.75,2.005764526179221 --seed 373113118 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 883.5
# mexplore: finished, coverage 0.795 (bound 1.000)
gvdx explore --map plans/plan-111.yaml --method mexplore --start 8.950000000000001,6.75,2.005764526179221 --seed 373113118 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 883.5
# rrt: finished, coverage 0.830 (bound 1.000)
gvdx explore --map plans/plan-111.yaml --method rrt --start 8.950000000000001,6.75,2.005764526179221 --seed 373113118 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 883.5
# greedy: timeout, coverage 0.998 (bound 1.000)
gvdx explore --map plans/plan-113.yaml --method greedy --start 8.15,11.75,1.0067117387375246 --seed 373115136 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1036.5900000000001
# rrt: finished, coverage 0.319 (bound 1.000)
gvdx explore --map plans/plan-113.yaml --method rrt --start 8.15,11.75,1.0067117387375246 --seed 373115136 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1036.5900000000001
# greedy: timeout, coverage 0.991 (bound 1.000)
gvdx explore --map plans/plan-115.yaml --method greedy --start 9.55,3.1500000000000004,-0.39399164295927314 --seed 373117154 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 955.2
# greedy: timeout, coverage 0.892 (bound 0.999)
gvdx explore --map plans/plan-115.yaml --method greedy --start 9.55,3.1500000000000004,-0.39399164295927314 --seed 373117154 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 955.2
# mexplore: timeout, coverage 0.805 (bound 0.999)
gvdx explore --map plans/plan-115.yaml --method mexplore --start 9.55,3.1500000000000004,-0.39399164295927314 --seed 373117154 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 955.2
# nearest: timeout, coverage 0.949 (bound 1.000)
gvdx explore --map plans/plan-116.yaml --method nearest --start 5.050000000000001,7.45,-1.8659893206565137 --seed 373118163 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1120.56
# greedy: timeout, coverage 0.944 (bound 1.000)
gvdx explore --map plans/plan-116.yaml --method greedy --start 5.050000000000001,7.45,-1.8659893206565137 --seed 373118163 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1120.56
# mexplore: stuck, coverage 0.795 (bound 1.000)
gvdx explore --map plans/plan-116.yaml --method mexplore --start 5.050000000000001,7.45,-1.8659893206565137 --seed 373118163 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1120.56
# rrt: timeout, coverage 0.878 (bound 1.000)
gvdx explore --map plans/plan-116.yaml --method rrt --start 5.050000000000001,7.45,-1.8659893206565137 --seed 373118163 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1120.56
# nearest: timeout, coverage 0.659 (bound 0.731)
gvdx explore --map plans/plan-116.yaml --method nearest --start 5.050000000000001,7.45,-1.8659893206565137 --seed 373118163 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1120.56
# greedy: stuck, coverage 0.586 (bound 0.731)
gvdx explore --map plans/plan-116.yaml --method greedy --start 5.050000000000001,7.45,-1.8659893206565137 --seed 373118163 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1120.56
# nearest: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-117.yaml --method nearest --start 36.85,34.550000000000004,3.077903019966813 --seed 373119172 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=668.0 --max-time 4362.48
# greedy: timeout, coverage 0.918 (bound 1.000)
gvdx explore --map plans/plan-117.yaml --method greedy --start 36.85,34.550000000000004,3.077903019966813 --seed 373119172 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=668.0 --max-time 4362.48
# mexplore: stuck, coverage 0.652 (bound 1.000)
gvdx explore --map plans/plan-117.yaml --method mexplore --start 36.85,34.550000000000004,3.077903019966813 --seed 373119172 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=668.0 --max-time 4362.48
# rrt: timeout, coverage 0.999 (bound 1.000)
gvdx explore --map plans/plan-117.yaml --method rrt --start 36.85,34.550000000000004,3.077903019966813 --seed 373119172 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=668.0 --max-time 4362.48
# nearest: timeout, coverage 0.631 (bound 0.788)
gvdx explore --map plans/plan-117.yaml --method nearest --start 36.85,34.550000000000004,3.077903019966813 --seed 373119172 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=668.0 --max-time 4362.48
# greedy: timeout, coverage 0.133 (bound 0.788)
gvdx explore --map plans/plan-117.yaml --method greedy --start 36.85,34.550000000000004,3.077903019966813 --seed 373119172 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=668.0 --max-time 4362.48
