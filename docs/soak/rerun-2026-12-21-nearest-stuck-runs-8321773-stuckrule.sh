# Nearest's 38 stuck runs on plans that allow 0.99 from docs/soak/rerun-2026-12-21-nearest-7bbcf24-gvdcap-plans-0-499.sh,
# each with the stuck time the soak's rule gives since 8321773 (two drives of max(width + height, longest transit)).
# Plans: gvdx floorplan --seed (plan + 1) --out plans/plan-N.yaml. 'known' is the known coverage by the ground truth's count.
# nearest: finished after 3269.7 s, coverage 1.000, known 0.9999
gvdx explore --map plans/plan-20.yaml --method nearest --start 11.75,3.95,0.5475562346990879 --seed 1020183 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=499.8 --max-time 4787.769358041116
# nearest: finished after 4357.2 s, coverage 1.000, known 1.0000
gvdx explore --map plans/plan-24.yaml --method nearest --start 1.35,20.650000000000002,2.431432528709661 --seed 1024219 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=1066.5 --max-time 5237.206539343987
# nearest: stuck after 3155.7 s, coverage 0.932, known 0.9960
gvdx explore --map plans/plan-27.yaml --method nearest --start 16.650000000000002,27.85,2.7532640634191914 --seed 1027246 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=460.7 --max-time 6491.371704122301
# nearest: stuck after 3595.1 s, coverage 0.946, known 1.0000
gvdx explore --map plans/plan-52.yaml --method nearest --start 12.950000000000001,45.25,1.4284632349681026 --seed 1052471 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=560.7 --max-time 7845.0719239482005
# nearest: stuck after 2394.4 s, coverage 0.947, known 1.0000
gvdx explore --map plans/plan-73.yaml --method nearest --start 34.85,25.55,-2.136473073026707 --seed 1073660 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=486.7 --max-time 6024.640136025159
# nearest: finished after 2229.6 s, coverage 0.957, known 1.0000
gvdx explore --map plans/plan-79.yaml --method nearest --start 19.35,4.3500000000000005,-2.7881510771985627 --seed 1079714 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=581.3 --max-time 4730.795048226518
# nearest: stuck after 3851.2 s, coverage 0.933, known 0.9977
gvdx explore --map plans/plan-82.yaml --method nearest --start 2.15,28.85,-2.407326820846318 --seed 1082741 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=517.8 --max-time 6612.882743856288
# nearest: stuck after 4466.7 s, coverage 0.950, known 0.9979
gvdx explore --map plans/plan-93.yaml --method nearest --start 36.25,14.65,-2.665105115587941 --seed 1093840 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=700.0 --max-time 10913.41389882451
# nearest: stuck after 6102.2 s, coverage 0.935, known 0.9965
gvdx explore --map plans/plan-111.yaml --method nearest --start 42.150000000000006,25.05,-1.772912020087141 --seed 1112002 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=637.3 --max-time 12417.650082923828
# nearest: stuck after 1924.8 s, coverage 0.933, known 0.9960
gvdx explore --map plans/plan-112.yaml --method nearest --start 4.95,24.75,0.2134611187159705 --seed 1113011 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=414.0 --max-time 5468.376895441351
# nearest: stuck after 2366.3 s, coverage 0.984, known 0.9999
gvdx explore --map plans/plan-114.yaml --method nearest --start 3.45,52.35,0.5076338545197334 --seed 1115029 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=641.3 --max-time 9394.226984314948
# nearest: finished after 2244.0 s, coverage 0.893, known 0.9999
gvdx explore --map plans/plan-118.yaml --method nearest --start 3.75,4.55,0.37141782289116687 --seed 1119065 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=622.0 --max-time 2320.922028804865
# nearest: stuck after 554.1 s, coverage 0.975, known 1.0000
gvdx explore --map plans/plan-130.yaml --method nearest --start 2.75,10.15,0.46266926967328015 --seed 1131173 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1548.3554587051608
# nearest: timeout after 3326.3 s, coverage 1.000, known 1.0000
gvdx explore --map plans/plan-133.yaml --method nearest --start 17.45,12.65,-0.6445627647264422 --seed 1134200 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=758.8 --max-time 3326.2338901221046
# nearest: stuck after 5490.4 s, coverage 1.000, known 0.9999
gvdx explore --map plans/plan-142.yaml --method nearest --start 58.150000000000006,1.1500000000000001,-2.3205110534265883 --seed 1143281 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=708.7 --max-time 13146.345328444844
# nearest: stuck after 5953.7 s, coverage 0.947, known 0.9999
gvdx explore --map plans/plan-142.yaml --method nearest --start 58.150000000000006,1.1500000000000001,-2.3205110534265883 --seed 1143281 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=708.7 --max-time 13146.345328444844
# nearest: stuck after 2764.0 s, coverage 0.936, known 0.9928
gvdx explore --map plans/plan-168.yaml --method nearest --start 7.75,26.85,0.04224098448310576 --seed 1169515 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=494.0 --max-time 6870.61866400908
# nearest: stuck after 1551.2 s, coverage 0.937, known 0.9877
gvdx explore --map plans/plan-181.yaml --method nearest --start 23.25,1.05,0.4491392346937104 --seed 1182632 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=338.0 --max-time 3235.7747700364125
# nearest: finished after 2580.4 s, coverage 1.000, known 1.0000
gvdx explore --map plans/plan-192.yaml --method nearest --start 10.15,20.25,-1.916548215980675 --seed 1193731 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=1212.9 --max-time 4541.026871683387
# nearest: finished after 3035.1 s, coverage 0.899, known 1.0000
gvdx explore --map plans/plan-192.yaml --method nearest --start 10.15,20.25,-1.916548215980675 --seed 1193731 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=1264.7 --max-time 4541.026871683387
# nearest: stuck after 1771.8 s, coverage 0.949, known 0.9999
gvdx explore --map plans/plan-235.yaml --method nearest --start 29.950000000000003,19.05,2.8905664137961287 --seed 1237118 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=380.0 --max-time 4049.4245671696112
# nearest: stuck after 1824.8 s, coverage 0.939, known 0.9998
gvdx explore --map plans/plan-236.yaml --method nearest --start 22.25,2.45,1.0539480138199329 --seed 1238127 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=596.4 --max-time 4134.049570419937
# nearest: stuck after 5233.8 s, coverage 1.000, known 1.0000
gvdx explore --map plans/plan-244.yaml --method nearest --start 42.75,6.45,0.26609951819715505 --seed 1246199 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=916.6 --max-time 11970.532046422903
# nearest: finished after 1154.5 s, coverage 0.933, known 0.9900
gvdx explore --map plans/plan-250.yaml --method nearest --start 15.75,20.150000000000002,-1.4158184987168847 --seed 1252253 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=497.1 --max-time 3338.444929005812
# nearest: stuck after 653.2 s, coverage 0.968, known 0.9990
gvdx explore --map plans/plan-286.yaml --method nearest --start 4.55,10.950000000000001,2.90847426291685 --seed 1288577 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=300.0 --max-time 1308.6464641311336
# nearest: stuck after 6756.0 s, coverage 0.940, known 0.9996
gvdx explore --map plans/plan-314.yaml --method nearest --start 7.15,8.85,-1.5975721523399253 --seed 1316829 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=816.7 --max-time 12523.358949303745
# nearest: stuck after 1926.8 s, coverage 0.945, known 1.0000
gvdx explore --map plans/plan-317.yaml --method nearest --start 4.75,21.25,-0.5356583444622149 --seed 1319856 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=560.4 --max-time 3317.721672033819
# nearest: stuck after 4261.7 s, coverage 1.000, known 0.9999
gvdx explore --map plans/plan-343.yaml --method nearest --start 27.55,2.6500000000000004,0.4577212039976075 --seed 1346090 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=580.0 --max-time 9591.313064574395
# nearest: finished after 4846.2 s, coverage 0.929, known 0.9912
gvdx explore --map plans/plan-344.yaml --method nearest --start 37.25,28.150000000000002,1.8662554129634747 --seed 1347099 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=816.6 --max-time 12810.662968689874
# nearest: stuck after 4634.6 s, coverage 0.944, known 0.9962
gvdx explore --map plans/plan-346.yaml --method nearest --start 27.450000000000003,24.150000000000002,2.670990548592126 --seed 1349117 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=619.3 --max-time 9149.392260027616
# nearest: finished after 2714.2 s, coverage 1.000, known 0.9996
gvdx explore --map plans/plan-354.yaml --method nearest --start 3.35,19.150000000000002,-2.726500380720512 --seed 1357189 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=796.3 --max-time 4520.186065891986
# nearest: finished after 1299.3 s, coverage 0.908, known 1.0000
gvdx explore --map plans/plan-360.yaml --method nearest --start 6.75,12.75,-2.7318108065126094 --seed 1363243 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=880.8 --max-time 3263.1248136025447
# nearest: stuck after 3648.5 s, coverage 0.943, known 0.9946
gvdx explore --map plans/plan-386.yaml --method nearest --start 1.85,3.45,-2.1214343175888177 --seed 1389477 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=544.7 --max-time 6983.698931771882
# nearest: stuck after 4162.1 s, coverage 1.000, known 0.9999
gvdx explore --map plans/plan-467.yaml --method nearest --start 29.05,12.65,0.5166853717478208 --seed 1471206 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=706.7 --max-time 10336.06882590131
# nearest: stuck after 4343.3 s, coverage 0.945, known 0.9999
gvdx explore --map plans/plan-467.yaml --method nearest --start 29.05,12.65,0.5166853717478208 --seed 1471206 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=720.8 --max-time 10336.06882590131
# nearest: finished after 1501.4 s, coverage 1.000, known 1.0000
gvdx explore --map plans/plan-477.yaml --method nearest --start 3.95,15.25,-0.837336975384003 --seed 1481296 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=719.6 --max-time 2618.443481609139
# nearest: finished after 4421.2 s, coverage 1.000, known 0.9999
gvdx explore --map plans/plan-489.yaml --method nearest --start 36.85,34.550000000000004,3.077903019966813 --seed 1493404 --deterministic --set laser.noise_stddev_m=0.0 --set sim.stuck_time_s=1080.0 --max-time 10759.900768280637
# nearest: stuck after 809.9 s, coverage 0.979, known 1.0000
gvdx explore --map plans/plan-494.yaml --method nearest --start 11.950000000000001,1.6500000000000001,0.3371470130388414 --seed 1498449 --deterministic --set laser.noise_stddev_m=0.02 --set sim.stuck_time_s=315.3 --max-time 2244.874015523338
