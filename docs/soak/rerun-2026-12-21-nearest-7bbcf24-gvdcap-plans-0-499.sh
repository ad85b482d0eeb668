# nearest: stuck, coverage 0.967 (bound 0.970)
gvdx explore --map plans/plan-6.yaml --method nearest --start 26.650000000000002,3.85,-2.0106369850295263 --seed 1006057 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=378.6666666666667 --max-time 5021.450289047634
# nearest: stuck, coverage 0.435 (bound 0.481)
gvdx explore --map plans/plan-6.yaml --method nearest --start 26.650000000000002,3.85,-2.0106369850295263 --seed 1006057 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=378.6666666666667 --max-time 5021.450289047634
# nearest: timeout, coverage 0.915 (bound 1.000)
gvdx explore --map plans/plan-18.yaml --method nearest --start 8.65,15.55,-1.5181704450814903 --seed 1018165 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 2138.379210582524
# nearest: stuck, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-20.yaml --method nearest --start 11.75,3.95,0.5475562346990879 --seed 1020183 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=410.66666666666663 --max-time 4787.769358041116
# nearest: stuck, coverage 0.946 (bound 1.000)
gvdx explore --map plans/plan-24.yaml --method nearest --start 1.35,20.650000000000002,2.431432528709661 --seed 1024219 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=392.0 --max-time 5237.206539343987
# nearest: stuck, coverage 0.932 (bound 0.997)
gvdx explore --map plans/plan-27.yaml --method nearest --start 16.650000000000002,27.85,2.7532640634191914 --seed 1027246 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=460.66666666666663 --max-time 6491.371704122301
# nearest: stuck, coverage 0.280 (bound 0.308)
gvdx explore --map plans/plan-29.yaml --method nearest --start 0.55,13.55,-1.1872325528091419 --seed 1029264 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=667.3333333333334 --max-time 11694.042831393508
# nearest: stuck, coverage 0.946 (bound 1.000)
gvdx explore --map plans/plan-52.yaml --method nearest --start 12.950000000000001,45.25,1.4284632349681026 --seed 1052471 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=560.6666666666666 --max-time 7845.0719239482005
# nearest: stuck, coverage 0.900 (bound 0.957)
gvdx explore --map plans/plan-65.yaml --method nearest --start 10.450000000000001,55.650000000000006,-2.9787322734334305 --seed 1065588 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=626.0000000000001 --max-time 10372.524215627207
# nearest: stuck, coverage 0.948 (bound 1.000)
gvdx explore --map plans/plan-73.yaml --method nearest --start 34.85,25.55,-2.136473073026707 --seed 1073660 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=486.6666666666667 --max-time 6024.640136025159
# nearest: stuck, coverage 0.956 (bound 1.000)
gvdx explore --map plans/plan-79.yaml --method nearest --start 19.35,4.3500000000000005,-2.7881510771985627 --seed 1079714 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=459.33333333333337 --max-time 4730.795048226518
# nearest: stuck, coverage 0.933 (bound 0.999)
gvdx explore --map plans/plan-82.yaml --method nearest --start 2.15,28.85,-2.407326820846318 --seed 1082741 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=499.33333333333337 --max-time 6612.882743856288
# nearest: stuck, coverage 0.534 (bound 0.642)
gvdx explore --map plans/plan-88.yaml --method nearest --start 12.75,4.75,-1.677559277538807 --seed 1088795 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=358.6666666666667 --max-time 4170.992071995472
# nearest: stuck, coverage 0.950 (bound 0.999)
gvdx explore --map plans/plan-93.yaml --method nearest --start 36.25,14.65,-2.665105115587941 --seed 1093840 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=700.0 --max-time 10913.41389882451
# nearest: stuck, coverage 0.940 (bound 0.994)
gvdx explore --map plans/plan-98.yaml --method nearest --start 11.350000000000001,53.25,-3.0514511305587355 --seed 1098885 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=699.3333333333334 --max-time 10587.634884565055
# nearest: stuck, coverage 0.935 (bound 0.999)
gvdx explore --map plans/plan-111.yaml --method nearest --start 42.150000000000006,25.05,-1.772912020087141 --seed 1112002 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=637.3333333333334 --max-time 12417.650082923828
# nearest: stuck, coverage 0.933 (bound 0.998)
gvdx explore --map plans/plan-112.yaml --method nearest --start 4.95,24.75,0.2134611187159705 --seed 1113011 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=414.0 --max-time 5468.376895441351
# nearest: stuck, coverage 0.984 (bound 1.000)
gvdx explore --map plans/plan-114.yaml --method nearest --start 3.45,52.35,0.5076338545197334 --seed 1115029 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=641.3333333333334 --max-time 9394.226984314948
# nearest: stuck, coverage 0.848 (bound 0.917)
gvdx explore --map plans/plan-116.yaml --method nearest --start 28.450000000000003,39.650000000000006,-2.36753222450948 --seed 1117047 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=676.0000000000001 --max-time 13151.669320464145
# nearest: stuck, coverage 0.215 (bound 0.980)
gvdx explore --map plans/plan-117.yaml --method nearest --start 31.85,11.55,2.8927242313733226 --seed 1118056 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=404.66666666666663 --max-time 3818.138612377524
# nearest: stuck, coverage 0.882 (bound 1.000)
gvdx explore --map plans/plan-118.yaml --method nearest --start 3.75,4.55,0.37141782289116687 --seed 1119065 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 2320.922028804865
# nearest: finished, coverage 0.989 (bound 0.995)
gvdx explore --map plans/plan-122.yaml --method nearest --start 4.8500000000000005,12.75,1.294706077189117 --seed 1123101 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=381.33333333333337 --max-time 4080.080117851353
# nearest: stuck, coverage 0.777 (bound 0.836)
gvdx explore --map plans/plan-122.yaml --method nearest --start 4.8500000000000005,12.75,1.294706077189117 --seed 1123101 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=381.33333333333337 --max-time 4080.080117851353
# nearest: stuck, coverage 0.591 (bound 0.649)
gvdx explore --map plans/plan-127.yaml --method nearest --start 10.15,0.9500000000000001,-1.5209132151420635 --seed 1128146 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 2102.078806803444
# nearest: stuck, coverage 0.975 (bound 1.000)
gvdx explore --map plans/plan-130.yaml --method nearest --start 2.75,10.15,0.46266926967328015 --seed 1131173 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1548.3554587051608
# nearest: stuck, coverage 0.728 (bound 0.886)
gvdx explore --map plans/plan-132.yaml --method nearest --start 1.35,8.15,-2.27293825147972 --seed 1133191 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1180.954810193739
# nearest: stuck, coverage 0.964 (bound 1.000)
gvdx explore --map plans/plan-133.yaml --method nearest --start 17.45,12.65,-0.6445627647264422 --seed 1134200 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=336.6666666666667 --max-time 3326.2338901221046
# nearest: stuck, coverage 0.323 (bound 0.701)
gvdx explore --map plans/plan-136.yaml --method nearest --start 14.25,17.45,0.09826693300933975 --seed 1137227 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=641.3333333333334 --max-time 10469.2183533957
# nearest: stuck, coverage 0.600 (bound 0.654)
gvdx explore --map plans/plan-140.yaml --method nearest --start 15.950000000000001,3.25,0.4996676243859661 --seed 1141263 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=483.33333333333337 --max-time 6078.919067788157
# nearest: stuck, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-142.yaml --method nearest --start 58.150000000000006,1.1500000000000001,-2.3205110534265883 --seed 1143281 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=708.6666666666666 --max-time 13146.345328444844
# nearest: stuck, coverage 0.947 (bound 1.000)
gvdx explore --map plans/plan-142.yaml --method nearest --start 58.150000000000006,1.1500000000000001,-2.3205110534265883 --seed 1143281 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=708.6666666666666 --max-time 13146.345328444844
# nearest: stuck, coverage 0.795 (bound 0.921)
gvdx explore --map plans/plan-166.yaml --method nearest --start 11.05,14.15,-1.5289527497200646 --seed 1167497 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 2218.5619905689846
# nearest: stuck, coverage 0.936 (bound 0.998)
gvdx explore --map plans/plan-168.yaml --method nearest --start 7.75,26.85,0.04224098448310576 --seed 1169515 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=494.0 --max-time 6870.61866400908
# nearest: stuck, coverage 0.937 (bound 0.995)
gvdx explore --map plans/plan-181.yaml --method nearest --start 23.25,1.05,0.4491392346937104 --seed 1182632 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=338.00000000000006 --max-time 3235.7747700364125
# nearest: stuck, coverage 0.840 (bound 0.893)
gvdx explore --map plans/plan-183.yaml --method nearest --start 31.05,3.5500000000000003,1.5067616114746336 --seed 1184650 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=630.6666666666666 --max-time 10082.221374595276
# nearest: stuck, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-192.yaml --method nearest --start 10.15,20.25,-1.916548215980675 --seed 1193731 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=351.33333333333337 --max-time 4541.026871683387
# nearest: stuck, coverage 0.878 (bound 1.000)
gvdx explore --map plans/plan-192.yaml --method nearest --start 10.15,20.25,-1.916548215980675 --seed 1193731 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=351.33333333333337 --max-time 4541.026871683387
# nearest: stuck, coverage 0.306 (bound 0.592)
gvdx explore --map plans/plan-215.yaml --method nearest --start 10.65,9.35,-1.6802761207125265 --seed 1216938 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=546.6666666666667 --max-time 7201.362674610795
# nearest: stuck, coverage 0.736 (bound 0.788)
gvdx explore --map plans/plan-222.yaml --method nearest --start 34.45,15.350000000000001,2.291109679264655 --seed 1224001 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=709.3333333333334 --max-time 12570.771093776919
# nearest: stuck, coverage 0.949 (bound 1.000)
gvdx explore --map plans/plan-235.yaml --method nearest --start 29.950000000000003,19.05,2.8905664137961287 --seed 1237118 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=380.0 --max-time 4049.4245671696112
# nearest: stuck, coverage 0.939 (bound 1.000)
gvdx explore --map plans/plan-236.yaml --method nearest --start 22.25,2.45,1.0539480138199329 --seed 1238127 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=396.00000000000006 --max-time 4134.049570419937
# nearest: finished, coverage 0.989 (bound 0.997)
gvdx explore --map plans/plan-239.yaml --method nearest --start 10.25,11.05,-1.306486152208584 --seed 1241154 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=380.0 --max-time 4100.399325135486
# nearest: finished, coverage 0.933 (bound 0.996)
gvdx explore --map plans/plan-239.yaml --method nearest --start 10.25,11.05,-1.306486152208584 --seed 1241154 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=380.0 --max-time 4100.399325135486
# nearest: stuck, coverage 0.976 (bound 0.981)
gvdx explore --map plans/plan-241.yaml --method nearest --start 17.55,34.050000000000004,-2.7606537270757476 --seed 1243172 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=703.3333333333334 --max-time 13500.111536929182
# nearest: stuck, coverage 0.495 (bound 0.535)
gvdx explore --map plans/plan-241.yaml --method nearest --start 17.55,34.050000000000004,-2.7606537270757476 --seed 1243172 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=703.3333333333334 --max-time 13500.111536929182
# nearest: stuck, coverage 0.654 (bound 0.709)
gvdx explore --map plans/plan-242.yaml --method nearest --start 46.25,31.35,-1.1753114502627333 --seed 1244181 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=780.6666666666666 --max-time 15294.489903911775
# nearest: stuck, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-244.yaml --method nearest --start 42.75,6.45,0.26609951819715505 --seed 1246199 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=680.0 --max-time 11970.532046422903
# nearest: stuck, coverage 0.911 (bound 0.966)
gvdx explore --map plans/plan-244.yaml --method nearest --start 42.75,6.45,0.26609951819715505 --seed 1246199 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=680.0 --max-time 11970.532046422903
# nearest: stuck, coverage 0.933 (bound 0.996)
gvdx explore --map plans/plan-250.yaml --method nearest --start 15.75,20.150000000000002,-1.4158184987168847 --seed 1252253 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=362.0 --max-time 3338.444929005812
# nearest: stuck, coverage 0.425 (bound 0.470)
gvdx explore --map plans/plan-252.yaml --method nearest --start 10.05,4.05,1.856309134363304 --seed 1254271 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=496.00000000000006 --max-time 6541.137414215125
# nearest: stuck, coverage 0.907 (bound 0.968)
gvdx explore --map plans/plan-255.yaml --method nearest --start 22.150000000000002,14.55,1.4129729762640553 --seed 1257298 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=444.6666666666667 --max-time 5024.578540308415
# nearest: stuck, coverage 0.900 (bound 0.970)
gvdx explore --map plans/plan-256.yaml --method nearest --start 19.650000000000002,42.150000000000006,-2.165644419585613 --seed 1258307 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=577.3333333333334 --max-time 8553.13777872026
# nearest: stuck, coverage 0.925 (bound 0.989)
gvdx explore --map plans/plan-276.yaml --method nearest --start 21.450000000000003,12.15,0.3204328869871915 --seed 1278487 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 2091.047017179819
# nearest: stuck, coverage 0.730 (bound 0.793)
gvdx explore --map plans/plan-278.yaml --method nearest --start 23.85,7.050000000000001,2.221562399044543 --seed 1280505 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=663.3333333333334 --max-time 10218.32279334545
# nearest: stuck, coverage 0.968 (bound 1.000)
gvdx explore --map plans/plan-286.yaml --method nearest --start 4.55,10.950000000000001,2.90847426291685 --seed 1288577 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1308.6464641311336
# nearest: stuck, coverage 0.589 (bound 0.985)
gvdx explore --map plans/plan-294.yaml --method nearest --start 8.55,2.15,-2.6035786031342854 --seed 1296649 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=402.6666666666667 --max-time 3819.4029129009523
# nearest: stuck, coverage 0.833 (bound 0.889)
gvdx explore --map plans/plan-295.yaml --method nearest --start 16.45,0.9500000000000001,-2.7645328098602775 --seed 1297658 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=647.3333333333334 --max-time 10280.328965294528
# nearest: stuck, coverage 0.791 (bound 0.834)
gvdx explore --map plans/plan-301.yaml --method nearest --start 36.050000000000004,13.05,-2.0908672506068546 --seed 1303712 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=417.3333333333333 --max-time 4897.323326335583
# nearest: stuck, coverage 0.914 (bound 0.961)
gvdx explore --map plans/plan-311.yaml --method nearest --start 5.3500000000000005,30.450000000000003,0.06680032007064485 --seed 1313802 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=537.3333333333334 --max-time 5741.372116277274
# nearest: stuck, coverage 0.940 (bound 1.000)
gvdx explore --map plans/plan-314.yaml --method nearest --start 7.15,8.85,-1.5975721523399253 --seed 1316829 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=679.3333333333334 --max-time 12523.358949303745
# nearest: stuck, coverage 0.944 (bound 1.000)
gvdx explore --map plans/plan-317.yaml --method nearest --start 4.75,21.25,-0.5356583444622149 --seed 1319856 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=350.66666666666663 --max-time 3317.721672033819
# nearest: stuck, coverage 0.916 (bound 0.971)
gvdx explore --map plans/plan-322.yaml --method nearest --start 15.350000000000001,38.25,0.9820152601790237 --seed 1324901 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=700.6666666666666 --max-time 12739.944072481516
# nearest: stuck, coverage 0.699 (bound 0.761)
gvdx explore --map plans/plan-324.yaml --method nearest --start 47.650000000000006,0.65,1.539208897900843 --seed 1326919 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=592.0 --max-time 8314.28901309383
# nearest: stuck, coverage 0.931 (bound 0.983)
gvdx explore --map plans/plan-326.yaml --method nearest --start 31.55,26.75,-3.1059477864308764 --seed 1328937 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=524.6666666666666 --max-time 6651.792714469939
# nearest: stuck, coverage 0.387 (bound 0.856)
gvdx explore --map plans/plan-331.yaml --method nearest --start 10.55,14.450000000000001,2.3848637949323024 --seed 1333982 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=354.0 --max-time 2987.7693053384646
# nearest: stuck, coverage 0.802 (bound 0.855)
gvdx explore --map plans/plan-335.yaml --method nearest --start 33.85,31.650000000000002,1.4407253002300324 --seed 1338018 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=623.3333333333334 --max-time 10836.577281451704
# nearest: stuck, coverage 0.361 (bound 0.989)
gvdx explore --map plans/plan-339.yaml --method nearest --start 25.05,21.150000000000002,-1.9275495036540342 --seed 1342054 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=516.0000000000001 --max-time 6499.973651611112
# nearest: stuck, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-343.yaml --method nearest --start 27.55,2.6500000000000004,0.4577212039976075 --seed 1346090 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=580.0 --max-time 9591.313064574395
# nearest: stuck, coverage 0.856 (bound 0.975)
gvdx explore --map plans/plan-343.yaml --method nearest --start 27.55,2.6500000000000004,0.4577212039976075 --seed 1346090 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=580.0 --max-time 9591.313064574395
# nearest: stuck, coverage 0.929 (bound 0.995)
gvdx explore --map plans/plan-344.yaml --method nearest --start 37.25,28.150000000000002,1.8662554129634747 --seed 1347099 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=712.0 --max-time 12810.662968689874
# nearest: stuck, coverage 0.944 (bound 0.999)
gvdx explore --map plans/plan-346.yaml --method nearest --start 27.450000000000003,24.150000000000002,2.670990548592126 --seed 1349117 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=619.3333333333334 --max-time 9149.392260027616
# nearest: stuck, coverage 0.942 (bound 1.000)
gvdx explore --map plans/plan-354.yaml --method nearest --start 3.35,19.150000000000002,-2.726500380720512 --seed 1357189 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=338.00000000000006 --max-time 4520.186065891986
# nearest: stuck, coverage 0.715 (bound 1.000)
gvdx explore --map plans/plan-360.yaml --method nearest --start 6.75,12.75,-2.7318108065126094 --seed 1363243 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=320.6666666666667 --max-time 3263.1248136025447
# nearest: stuck, coverage 0.902 (bound 0.969)
gvdx explore --map plans/plan-376.yaml --method nearest --start 16.75,2.25,0.5312508902748072 --seed 1379387 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=421.33333333333337 --max-time 5356.4618060194725
# nearest: stuck, coverage 0.943 (bound 0.998)
gvdx explore --map plans/plan-386.yaml --method nearest --start 1.85,3.45,-2.1214343175888177 --seed 1389477 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=544.6666666666667 --max-time 6983.698931771882
# nearest: stuck, coverage 0.891 (bound 0.980)
gvdx explore --map plans/plan-390.yaml --method nearest --start 2.85,24.150000000000002,0.5281953299746229 --seed 1393513 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 2568.3308743632115
# nearest: stuck, coverage 0.573 (bound 0.803)
gvdx explore --map plans/plan-406.yaml --method nearest --start 24.25,1.25,1.2039781301834598 --seed 1409657 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=380.6666666666667 --max-time 4924.417741864826
# nearest: stuck, coverage 0.191 (bound 0.301)
gvdx explore --map plans/plan-412.yaml --method nearest --start 40.85,4.95,-0.37067030238349297 --seed 1415711 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=443.33333333333337 --max-time 4948.358471913188
# nearest: stuck, coverage 0.498 (bound 0.531)
gvdx explore --map plans/plan-416.yaml --method nearest --start 20.450000000000003,58.550000000000004,-2.8680511980644594 --seed 1419747 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=749.3333333333334 --max-time 13372.355027465146
# nearest: stuck, coverage 0.927 (bound 0.933)
gvdx explore --map plans/plan-419.yaml --method nearest --start 22.55,14.75,2.3808896862344815 --seed 1422774 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=382.0 --max-time 4920.762148423011
# nearest: stuck, coverage 0.530 (bound 0.583)
gvdx explore --map plans/plan-419.yaml --method nearest --start 22.55,14.75,2.3808896862344815 --seed 1422774 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=382.0 --max-time 4920.762148423011
# nearest: stuck, coverage 0.896 (bound 0.985)
gvdx explore --map plans/plan-425.yaml --method nearest --start 10.450000000000001,17.95,2.895853170190696 --seed 1428828 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=336.0 --max-time 3426.1003626614947
# nearest: stuck, coverage 0.645 (bound 0.693)
gvdx explore --map plans/plan-457.yaml --method nearest --start 21.55,40.85,1.2683098708100955 --seed 1461116 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=653.3333333333334 --max-time 10577.741105431343
# nearest: stuck, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-467.yaml --method nearest --start 29.05,12.65,0.5166853717478208 --seed 1471206 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=611.3333333333334 --max-time 10336.06882590131
# nearest: stuck, coverage 0.945 (bound 1.000)
gvdx explore --map plans/plan-467.yaml --method nearest --start 29.05,12.65,0.5166853717478208 --seed 1471206 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=611.3333333333334 --max-time 10336.06882590131
# nearest: stuck, coverage 0.761 (bound 0.823)
gvdx explore --map plans/plan-473.yaml --method nearest --start 34.95,2.35,-1.269054998141341 --seed 1477260 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=482.0 --max-time 5919.202449531952
# nearest: stuck, coverage 0.869 (bound 1.000)
gvdx explore --map plans/plan-477.yaml --method nearest --start 3.95,15.25,-0.837336975384003 --seed 1481296 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 2618.443481609139
# nearest: stuck, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-489.yaml --method nearest --start 36.85,34.550000000000004,3.077903019966813 --seed 1493404 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=668.0 --max-time 10759.900768280637
# nearest: stuck, coverage 0.337 (bound 0.788)
gvdx explore --map plans/plan-489.yaml --method nearest --start 36.85,34.550000000000004,3.077903019966813 --seed 1493404 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=668.0 --max-time 10759.900768280637
# nearest: stuck, coverage 0.979 (bound 1.000)
gvdx explore --map plans/plan-494.yaml --method nearest --start 11.950000000000001,1.6500000000000001,0.3371470130388414 --seed 1498449 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=315.3333333333333 --max-time 2244.874015523338
