# gvd: timeout, coverage 0.911 (bound 0.970)
gvdx explore --map plans/plan-6.yaml --method gvd --start 26.650000000000002,3.85,-2.0106369850295263 --seed 1006057 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=378.6666666666667 --max-time 1806.0
# gvd: timeout, coverage 0.952 (bound 1.000)
gvdx explore --map plans/plan-24.yaml --method gvd --start 1.35,20.650000000000002,2.431432528709661 --seed 1024219 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=392.0 --max-time 1896.0
# gvd: timeout, coverage 0.719 (bound 1.000)
gvdx explore --map plans/plan-24.yaml --method gvd --start 1.35,20.650000000000002,2.431432528709661 --seed 1024219 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=392.0 --max-time 1896.0
# gvd: timeout, coverage 0.271 (bound 0.308)
gvdx explore --map plans/plan-29.yaml --method gvd --start 0.55,13.55,-1.1872325528091419 --seed 1029264 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=667.3333333333334 --max-time 4226.37
# gvd: finished, coverage 0.984 (bound 0.999)
gvdx explore --map plans/plan-41.yaml --method gvd --start 14.05,14.350000000000001,2.2259303905887347 --seed 1041372 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1208.7599999999998
# gvd: finished, coverage 0.823 (bound 0.999)
gvdx explore --map plans/plan-41.yaml --method gvd --start 14.05,14.350000000000001,2.2259303905887347 --seed 1041372 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1208.7599999999998
# gvd: timeout, coverage 0.877 (bound 0.888)
gvdx explore --map plans/plan-56.yaml --method gvd --start 5.050000000000001,18.650000000000002,0.41470240901234323 --seed 1056507 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1072.35
# gvd: timeout, coverage 0.997 (bound 0.999)
gvdx explore --map plans/plan-65.yaml --method gvd --start 10.450000000000001,55.650000000000006,-2.9787322734334305 --seed 1065588 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=626.0000000000001 --max-time 3763.8600000000006
# gvd: timeout, coverage 0.793 (bound 0.957)
gvdx explore --map plans/plan-65.yaml --method gvd --start 10.450000000000001,55.650000000000006,-2.9787322734334305 --seed 1065588 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=626.0000000000001 --max-time 3763.8600000000006
# gvd: timeout, coverage 0.756 (bound 0.999)
gvdx explore --map plans/plan-82.yaml --method gvd --start 2.15,28.85,-2.407326820846318 --seed 1082741 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=499.33333333333337 --max-time 2474.9700000000003
# gvd: timeout, coverage 0.964 (bound 1.000)
gvdx explore --map plans/plan-88.yaml --method gvd --start 12.75,4.75,-1.677559277538807 --seed 1088795 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=358.6666666666667 --max-time 1671.0
# gvd: timeout, coverage 0.545 (bound 0.642)
gvdx explore --map plans/plan-88.yaml --method gvd --start 12.75,4.75,-1.677559277538807 --seed 1088795 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=358.6666666666667 --max-time 1671.0
# gvd: timeout, coverage 0.890 (bound 1.000)
gvdx explore --map plans/plan-89.yaml --method gvd --start 9.05,15.850000000000001,2.455812166229851 --seed 1089804 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=336.0 --max-time 1518.0
# gvd: timeout, coverage 0.950 (bound 0.999)
gvdx explore --map plans/plan-93.yaml --method gvd --start 36.25,14.65,-2.665105115587941 --seed 1093840 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=700.0 --max-time 4650.0
# gvd: timeout, coverage 0.918 (bound 0.928)
gvdx explore --map plans/plan-96.yaml --method gvd --start 4.65,8.05,1.3365834474334726 --seed 1096867 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=373.33333333333337 --max-time 1770.0
# gvd: timeout, coverage 0.929 (bound 0.994)
gvdx explore --map plans/plan-98.yaml --method gvd --start 11.350000000000001,53.25,-3.0514511305587355 --seed 1098885 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=699.3333333333334 --max-time 4641.0
# gvd: stuck, coverage 0.764 (bound 0.999)
gvdx explore --map plans/plan-111.yaml --method gvd --start 42.150000000000006,25.05,-1.772912020087141 --seed 1112002 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=637.3333333333334 --max-time 4027.1250000000005
# gvd: timeout, coverage 0.949 (bound 0.962)
gvdx explore --map plans/plan-113.yaml --method gvd --start 11.55,7.65,-1.168408611463649 --seed 1114020 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1195.815
# gvd: timeout, coverage 0.844 (bound 0.917)
gvdx explore --map plans/plan-116.yaml --method gvd --start 28.450000000000003,39.650000000000006,-2.36753222450948 --seed 1117047 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=676.0000000000001 --max-time 4326.0
# gvd: finished, coverage 0.988 (bound 0.995)
gvdx explore --map plans/plan-122.yaml --method gvd --start 4.8500000000000005,12.75,1.294706077189117 --seed 1123101 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=381.33333333333337 --max-time 1702.7250000000001
# gvd: timeout, coverage 0.588 (bound 0.649)
gvdx explore --map plans/plan-127.yaml --method gvd --start 10.15,0.9500000000000001,-1.5209132151420635 --seed 1128146 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1067.6100000000001
# gvd: timeout, coverage 0.625 (bound 0.886)
gvdx explore --map plans/plan-132.yaml --method gvd --start 1.35,8.15,-2.27293825147972 --seed 1133191 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 816.84
# gvd: timeout, coverage 0.601 (bound 0.701)
gvdx explore --map plans/plan-136.yaml --method gvd --start 14.25,17.45,0.09826693300933975 --seed 1137227 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=641.3333333333334 --max-time 3858.0000000000005
# gvd: timeout, coverage 0.605 (bound 0.654)
gvdx explore --map plans/plan-140.yaml --method gvd --start 15.950000000000001,3.25,0.4996676243859661 --seed 1141263 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=483.33333333333337 --max-time 2478.66
# gvd: finished, coverage 0.936 (bound 0.997)
gvdx explore --map plans/plan-152.yaml --method gvd --start 4.15,27.950000000000003,-1.7424375721874779 --seed 1153371 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=584.0 --max-time 3336.525
# gvd: timeout, coverage 0.937 (bound 0.998)
gvdx explore --map plans/plan-168.yaml --method gvd --start 7.75,26.85,0.04224098448310576 --seed 1169515 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=494.0 --max-time 2658.6
# gvd: finished, coverage 0.917 (bound 0.999)
gvdx explore --map plans/plan-177.yaml --method gvd --start 19.05,3.6500000000000004,1.6859221682798413 --seed 1178596 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1198.41
# gvd: finished, coverage 0.825 (bound 0.999)
gvdx explore --map plans/plan-177.yaml --method gvd --start 19.05,3.6500000000000004,1.6859221682798413 --seed 1178596 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1198.41
# gvd: finished, coverage 0.931 (bound 0.995)
gvdx explore --map plans/plan-181.yaml --method gvd --start 23.25,1.05,0.4491392346937104 --seed 1182632 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=338.00000000000006 --max-time 1521.0
# gvd: timeout, coverage 0.695 (bound 0.893)
gvdx explore --map plans/plan-183.yaml --method gvd --start 31.05,3.5500000000000003,1.5067616114746336 --seed 1184650 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=630.6666666666666 --max-time 3714.0
# gvd: timeout, coverage 0.873 (bound 1.000)
gvdx explore --map plans/plan-192.yaml --method gvd --start 10.15,20.25,-1.916548215980675 --seed 1193731 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=351.33333333333337 --max-time 1637.8799999999999
# gvd: stuck, coverage 0.555 (bound 1.000)
gvdx explore --map plans/plan-192.yaml --method gvd --start 10.15,20.25,-1.916548215980675 --seed 1193731 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=351.33333333333337 --max-time 1637.8799999999999
# gvd: finished, coverage 0.926 (bound 0.999)
gvdx explore --map plans/plan-199.yaml --method gvd --start 18.650000000000002,16.35,-0.30731940671777913 --seed 1200794 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1255.1999999999998
# gvd: timeout, coverage 0.983 (bound 0.983)
gvdx explore --map plans/plan-211.yaml --method gvd --start 33.550000000000004,27.05,-2.2816794744256423 --seed 1212902 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=713.3333333333334 --max-time 4830.0
# gvd: timeout, coverage 0.901 (bound 1.000)
gvdx explore --map plans/plan-228.yaml --method gvd --start 26.150000000000002,16.75,2.8947969179966258 --seed 1230055 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=341.33333333333337 --max-time 1554.0
# gvd: stuck, coverage 0.948 (bound 1.000)
gvdx explore --map plans/plan-238.yaml --method gvd --start 15.65,41.150000000000006,0.8424361328161649 --seed 1240145 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=618.0 --max-time 3762.0
# gvd: finished, coverage 0.989 (bound 0.997)
gvdx explore --map plans/plan-239.yaml --method gvd --start 10.25,11.05,-1.306486152208584 --seed 1241154 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=380.0 --max-time 1764.375
# gvd: finished, coverage 0.935 (bound 0.996)
gvdx explore --map plans/plan-239.yaml --method gvd --start 10.25,11.05,-1.306486152208584 --seed 1241154 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=380.0 --max-time 1764.375
# gvd: timeout, coverage 0.632 (bound 0.709)
gvdx explore --map plans/plan-242.yaml --method gvd --start 46.25,31.35,-1.1753114502627333 --seed 1244181 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=780.6666666666666 --max-time 5739.0
# gvd: timeout, coverage 0.912 (bound 0.966)
gvdx explore --map plans/plan-244.yaml --method gvd --start 42.75,6.45,0.26609951819715505 --seed 1246199 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=680.0 --max-time 4380.0
# gvd: finished, coverage 0.929 (bound 0.996)
gvdx explore --map plans/plan-250.yaml --method gvd --start 15.75,20.150000000000002,-1.4158184987168847 --seed 1252253 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=362.0 --max-time 1585.53
# gvd: timeout, coverage 0.422 (bound 0.470)
gvdx explore --map plans/plan-252.yaml --method gvd --start 10.05,4.05,1.856309134363304 --seed 1254271 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=496.00000000000006 --max-time 2579.76
# gvd: timeout, coverage 0.745 (bound 0.793)
gvdx explore --map plans/plan-278.yaml --method gvd --start 23.85,7.050000000000001,2.221562399044543 --seed 1280505 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=663.3333333333334 --max-time 4155.0
# gvd: timeout, coverage 0.942 (bound 0.992)
gvdx explore --map plans/plan-279.yaml --method gvd --start 8.950000000000001,4.65,2.402203617847234 --seed 1281514 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=314.0 --max-time 1369.5
# gvd: stuck, coverage 0.259 (bound 0.304)
gvdx explore --map plans/plan-279.yaml --method gvd --start 8.950000000000001,4.65,2.402203617847234 --seed 1281514 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=314.0 --max-time 1369.5
# gvd: timeout, coverage 0.880 (bound 0.985)
gvdx explore --map plans/plan-294.yaml --method gvd --start 8.55,2.15,-2.6035786031342854 --seed 1296649 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=402.6666666666667 --max-time 1824.0
# gvd: stuck, coverage 0.829 (bound 0.889)
gvdx explore --map plans/plan-295.yaml --method gvd --start 16.45,0.9500000000000001,-2.7645328098602775 --seed 1297658 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=647.3333333333334 --max-time 3939.0
# gvd: timeout, coverage 0.943 (bound 1.000)
gvdx explore --map plans/plan-306.yaml --method gvd --start 2.25,20.05,-1.7559984257121388 --seed 1308757 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=424.6666666666667 --max-time 1967.1
# gvd: timeout, coverage 0.933 (bound 1.000)
gvdx explore --map plans/plan-309.yaml --method gvd --start 6.15,21.150000000000002,0.18491886714043293 --seed 1311784 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=593.3333333333334 --max-time 3529.815
# gvd: timeout, coverage 1.000 (bound 1.000)
gvdx explore --map plans/plan-314.yaml --method gvd --start 7.15,8.85,-1.5975721523399253 --seed 1316829 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=679.3333333333334 --max-time 4371.0
# gvd: timeout, coverage 0.457 (bound 0.761)
gvdx explore --map plans/plan-324.yaml --method gvd --start 47.650000000000006,0.65,1.539208897900843 --seed 1326919 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=592.0 --max-time 3315.105
# gvd: stuck, coverage 0.351 (bound 0.856)
gvdx explore --map plans/plan-331.yaml --method gvd --start 10.55,14.450000000000001,2.3848637949323024 --seed 1333982 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=354.0 --max-time 1655.01
# gvd: timeout, coverage 0.756 (bound 0.855)
gvdx explore --map plans/plan-335.yaml --method gvd --start 33.85,31.650000000000002,1.4407253002300324 --seed 1338018 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=623.3333333333334 --max-time 3849.9599999999996
# gvd: timeout, coverage 0.422 (bound 0.975)
gvdx explore --map plans/plan-343.yaml --method gvd --start 27.55,2.6500000000000004,0.4577212039976075 --seed 1346090 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=580.0 --max-time 3316.875
# gvd: finished, coverage 0.927 (bound 0.995)
gvdx explore --map plans/plan-344.yaml --method gvd --start 37.25,28.150000000000002,1.8662554129634747 --seed 1347099 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=712.0 --max-time 4812.0
# gvd: timeout, coverage 0.809 (bound 1.000)
gvdx explore --map plans/plan-354.yaml --method gvd --start 3.35,19.150000000000002,-2.726500380720512 --seed 1357189 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=338.00000000000006 --max-time 1545.0300000000002
# gvd: finished, coverage 0.716 (bound 0.997)
gvdx explore --map plans/plan-362.yaml --method gvd --start 10.75,3.5500000000000003,-1.7757212427053686 --seed 1365261 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 795.3
# gvd: finished, coverage 0.612 (bound 0.995)
gvdx explore --map plans/plan-362.yaml --method gvd --start 10.75,3.5500000000000003,-1.7757212427053686 --seed 1365261 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 795.3
# gvd: timeout, coverage 0.897 (bound 0.969)
gvdx explore --map plans/plan-376.yaml --method gvd --start 16.75,2.25,0.5312508902748072 --seed 1379387 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=421.33333333333337 --max-time 2017.905
# gvd: timeout, coverage 0.940 (bound 0.998)
gvdx explore --map plans/plan-386.yaml --method gvd --start 1.85,3.45,-2.1214343175888177 --seed 1389477 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=544.6666666666667 --max-time 3063.3
# gvd: timeout, coverage 0.949 (bound 0.957)
gvdx explore --map plans/plan-400.yaml --method gvd --start 4.8500000000000005,10.450000000000001,0.5995628844545964 --seed 1403603 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1073.295
# gvd: timeout, coverage 0.803 (bound 1.000)
gvdx explore --map plans/plan-406.yaml --method gvd --start 24.25,1.25,1.2039781301834598 --seed 1409657 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=380.6666666666667 --max-time 1819.5
# gvd: timeout, coverage 0.584 (bound 0.803)
gvdx explore --map plans/plan-406.yaml --method gvd --start 24.25,1.25,1.2039781301834598 --seed 1409657 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=380.6666666666667 --max-time 1819.5
# gvd: timeout, coverage 0.526 (bound 0.583)
gvdx explore --map plans/plan-419.yaml --method gvd --start 22.55,14.75,2.3808896862344815 --seed 1422774 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=382.0 --max-time 1798.8
# gvd: timeout, coverage 0.908 (bound 1.000)
gvdx explore --map plans/plan-422.yaml --method gvd --start 2.95,12.65,2.1078921729597555 --seed 1425801 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=328.6666666666667 --max-time 1468.5
# gvd: timeout, coverage 0.883 (bound 1.000)
gvdx explore --map plans/plan-422.yaml --method gvd --start 2.95,12.65,2.1078921729597555 --seed 1425801 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=328.6666666666667 --max-time 1468.5
# gvd: timeout, coverage 0.896 (bound 0.985)
gvdx explore --map plans/plan-425.yaml --method gvd --start 10.450000000000001,17.95,2.895853170190696 --seed 1428828 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=336.0 --max-time 1519.425
# gvd: stuck, coverage 0.640 (bound 0.693)
gvdx explore --map plans/plan-457.yaml --method gvd --start 21.55,40.85,1.2683098708100955 --seed 1461116 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=653.3333333333334 --max-time 4020.0
# gvd: finished, coverage 0.923 (bound 0.998)
gvdx explore --map plans/plan-462.yaml --method gvd --start 3.35,16.75,-0.2163333909705809 --seed 1466161 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1299.84
# gvd: timeout, coverage 0.976 (bound 1.000)
gvdx explore --map plans/plan-477.yaml --method gvd --start 3.95,15.25,-0.837336975384003 --seed 1481296 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=300.0 --max-time 1111.6799999999998
# gvd: timeout, coverage 0.486 (bound 0.788)
gvdx explore --map plans/plan-489.yaml --method gvd --start 36.85,34.550000000000004,3.077903019966813 --seed 1493404 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=668.0 --max-time 4362.48
