target: height_long
quality: paper
seed: 2007103206
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 18
geometry:
  energy_ratios:
  - 1.0
  - 5.0
  - 25.0
  heights:
  - 16.0
  - 32.0
  - 64.0
  - 128.0
  - 256.0
  lx: 48.0
statistics:
- name: cooling_gamma_garzo_dufty
  value: 0.8778930438040193
  stderr: 0.0
  headline: true
- name: centre_gamma.main.lz_16.ratio_1
  value: 0.9126007720673743
  stderr: 0.0013682576823695496
  headline: true
- name: bulk_gamma.main.lz_16.ratio_1
  value: 0.9136842360866466
  stderr: 0.0011250721941419074
- name: heavy_share_of_central_half.main.lz_16.ratio_1
  value: 0.508543654913336
  stderr: 0.00024962500984357556
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_1
  value: 0.008543654913335974
  stderr: 0.00024962500984357556
- name: peak_area_fraction.main.lz_16.ratio_1
  value: 0.10742294336685415
  stderr: 0.00008088873099128819
- name: transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: 0.8356757619619223
  stderr: 0.0033554327915657142
- name: recollision_fraction.main.lz_16.ratio_1
  value: 0.08066898148148148
  stderr: 0.0000980473055546303
- name: sampled_collisions.main.lz_16.ratio_1
  value: 10800000.0
  stderr: 0.0
- name: regime.main.lz_16.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_16.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_16.ratio_1
  value: 0.3095242658616435
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_1
  value: -0.23870722765762611
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_1
  value: -0.16764510972687158
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_1
  value: -0.38925505583086284
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: -0.29960794069985913
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_1
  value: 0.28350753914786786
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_16.ratio_1
  value: 66.27290323704112
  stderr: 0.0
- name: centre_gamma.main.lz_16.ratio_5
  value: 0.7205092096522732
  stderr: 0.0009436844402973053
  headline: true
- name: bulk_gamma.main.lz_16.ratio_5
  value: 0.7036758145362708
  stderr: 0.0007963119540832019
- name: heavy_share_of_central_half.main.lz_16.ratio_5
  value: 0.5377219126997907
  stderr: 0.000252678251379349
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_5
  value: 0.03772191269979075
  stderr: 0.000252678251379349
- name: peak_area_fraction.main.lz_16.ratio_5
  value: 0.1109089129262598
  stderr: 0.00008275441456077357
- name: transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: 0.9667686430481933
  stderr: 0.0040043985260845676
- name: recollision_fraction.main.lz_16.ratio_5
  value: 0.08404546296296296
  stderr: 0.00009542881905046259
- name: sampled_collisions.main.lz_16.ratio_5
  value: 10800000.0
  stderr: 0.0
- name: regime.main.lz_16.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_16.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_16.ratio_5
  value: -0.43831435909928534
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_5
  value: -0.49225218074216276
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_5
  value: 0.35658986460951514
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_5
  value: 1.6674000297905085
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: -0.1429706851643072
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_5
  value: 1.2118905579469639
  stderr: 1.0
- name: centre_gamma.main.lz_16.ratio_25
  value: 0.604941797182545
  stderr: 0.0007170562809911194
  headline: true
- name: bulk_gamma.main.lz_16.ratio_25
  value: 0.5792871572721987
  stderr: 0.0005988401244872328
- name: heavy_share_of_central_half.main.lz_16.ratio_25
  value: 0.572012742293635
  stderr: 0.0002166331700022849
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_25
  value: 0.07201274229363497
  stderr: 0.0002166331700022849
- name: peak_area_fraction.main.lz_16.ratio_25
  value: 0.12523328202501285
  stderr: 0.00010002800392342662
- name: transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: 1.1498068825718675
  stderr: 0.006006887656832673
- name: recollision_fraction.main.lz_16.ratio_25
  value: 0.08690953703703704
  stderr: 0.000059301000583607835
- name: sampled_collisions.main.lz_16.ratio_25
  value: 10800000.0
  stderr: 0.0
- name: regime.main.lz_16.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_16.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_16.ratio_25
  value: 0.10446208163622857
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_25
  value: 0.7074686531702105
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_25
  value: -0.3144663244913947
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_25
  value: 0.28007138925948705
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: -0.4515359173310655
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_25
  value: -0.8777097245117341
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_1
  value: 0.8969797941872859
  stderr: 0.0009246962549679448
  headline: true
- name: bulk_gamma.main.lz_32.ratio_1
  value: 0.9064001152880791
  stderr: 0.0007954697692236088
- name: heavy_share_of_central_half.main.lz_32.ratio_1
  value: 0.5252862699456186
  stderr: 0.0002014365521552204
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_1
  value: 0.025286269945618556
  stderr: 0.0002014365521552204
- name: peak_area_fraction.main.lz_32.ratio_1
  value: 0.11992540292466386
  stderr: 0.00006541139378657754
- name: transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 0.9196898207243628
  stderr: 0.004984328511545595
- name: recollision_fraction.main.lz_32.ratio_1
  value: 0.08692379629629629
  stderr: 0.0000830491675200457
- name: sampled_collisions.main.lz_32.ratio_1
  value: 21600000.0
  stderr: 0.0
- name: regime.main.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_32.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_32.ratio_1
  value: -0.528193316921925
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_1
  value: 0.829964988636399
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_1
  value: 2.629786597423177
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_1
  value: 1.0885687874431287
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 0.38059959070303756
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_1
  value: -0.7507897924126407
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_32.ratio_1
  value: 84.53129365382253
  stderr: 0.0
- name: centre_gamma.main.lz_32.ratio_5
  value: 0.8349000487304674
  stderr: 0.0014073272890242545
  headline: true
- name: bulk_gamma.main.lz_32.ratio_5
  value: 0.8199300028925124
  stderr: 0.0008775966205929563
- name: heavy_share_of_central_half.main.lz_32.ratio_5
  value: 0.5428663122590948
  stderr: 0.0002694234458435122
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_5
  value: 0.04286631225909476
  stderr: 0.0002694234458435122
- name: peak_area_fraction.main.lz_32.ratio_5
  value: 0.11366770363973211
  stderr: 0.00009659466951856405
- name: transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 1.06573384094203
  stderr: 0.004847031978873461
- name: recollision_fraction.main.lz_32.ratio_5
  value: 0.0881388425925926
  stderr: 0.00007820918344266238
- name: sampled_collisions.main.lz_32.ratio_5
  value: 21600000.0
  stderr: 0.0
- name: regime.main.lz_32.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_32.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_32.ratio_5
  value: 0.7312072307042015
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_5
  value: 0.8848434401073654
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_5
  value: 1.0015607585584085
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_5
  value: 0.133128651313259
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 1.5668216658288194
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_5
  value: 0.3112100661262334
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_25
  value: 0.789520741059105
  stderr: 0.0010245741767982808
  headline: true
- name: bulk_gamma.main.lz_32.ratio_25
  value: 0.7599586480984336
  stderr: 0.0005742022219844007
- name: heavy_share_of_central_half.main.lz_32.ratio_25
  value: 0.5643541315874767
  stderr: 0.00028062079509880535
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_25
  value: 0.06435413158747672
  stderr: 0.00028062079509880535
- name: peak_area_fraction.main.lz_32.ratio_25
  value: 0.12389849466956637
  stderr: 0.00014136624737121222
- name: transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: 1.2161328438249626
  stderr: 0.005825004429214905
- name: recollision_fraction.main.lz_32.ratio_25
  value: 0.08936726851851852
  stderr: 0.00008363447238280168
- name: sampled_collisions.main.lz_32.ratio_25
  value: 21600000.0
  stderr: 0.0
- name: regime.main.lz_32.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_32.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_32.ratio_25
  value: -1.5400621322668917
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_25
  value: -1.2068005622015792
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_25
  value: 0.16378054885804266
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_25
  value: 0.9764970955588476
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: 0.9413546458147116
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_25
  value: 0.36964924799555887
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_1
  value: 0.8733474106787813
  stderr: 0.0010996730053004671
  headline: true
- name: bulk_gamma.main.lz_64.ratio_1
  value: 0.9186103868867701
  stderr: 0.0007562209055826755
- name: heavy_share_of_central_half.main.lz_64.ratio_1
  value: 0.556375656493058
  stderr: 0.00024359068315866748
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_1
  value: 0.05637565649305798
  stderr: 0.00024359068315866748
- name: peak_area_fraction.main.lz_64.ratio_1
  value: 0.1742202986779248
  stderr: 0.00018192036162038389
- name: transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: 1.6578664798076086
  stderr: 0.017991712680795184
- name: recollision_fraction.main.lz_64.ratio_1
  value: 0.10044731481481481
  stderr: 0.00008598825849455736
- name: sampled_collisions.main.lz_64.ratio_1
  value: 43200000.0
  stderr: 0.0
- name: regime.main.lz_64.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_64.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_64.ratio_1
  value: -0.13237569701058902
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_1
  value: 1.1706201327199892
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_1
  value: 0.05793925380964252
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_1
  value: -0.2492243333950337
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: 0.5671430100468308
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_1
  value: 0.10738874797773629
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_64.ratio_1
  value: 102.7266093698596
  stderr: 0.0
- name: centre_gamma.main.lz_64.ratio_5
  value: 0.8522447628271479
  stderr: 0.0009795447096241597
  headline: true
- name: bulk_gamma.main.lz_64.ratio_5
  value: 0.8685956376057332
  stderr: 0.000772221366593079
- name: heavy_share_of_central_half.main.lz_64.ratio_5
  value: 0.563779077384872
  stderr: 0.00022526436051933723
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_5
  value: 0.06377907738487198
  stderr: 0.00022526436051933723
- name: peak_area_fraction.main.lz_64.ratio_5
  value: 0.16098871909674492
  stderr: 0.00017428066925930877
- name: transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: 1.7772972708625034
  stderr: 0.014106201080941728
- name: recollision_fraction.main.lz_64.ratio_5
  value: 0.09912108796296297
  stderr: 0.00004725232290950516
- name: sampled_collisions.main.lz_64.ratio_5
  value: 43200000.0
  stderr: 0.0
- name: regime.main.lz_64.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_64.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_64.ratio_5
  value: 0.25507669962779916
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_5
  value: -0.09993164215144335
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_5
  value: 0.6081751287810961
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_5
  value: -2.1186833674444543
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: 0.3274722047188904
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_5
  value: -2.0100614306486952
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_25
  value: 0.8252688138250885
  stderr: 0.0012163292206433297
  headline: true
- name: bulk_gamma.main.lz_64.ratio_25
  value: 0.8192062557764821
  stderr: 0.0009970546943286092
- name: heavy_share_of_central_half.main.lz_64.ratio_25
  value: 0.5740233735141281
  stderr: 0.0002513599491739052
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_25
  value: 0.07402337351412813
  stderr: 0.0002513599491739052
- name: peak_area_fraction.main.lz_64.ratio_25
  value: 0.13578011991158012
  stderr: 0.00012880170043709968
- name: transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 1.684599530494028
  stderr: 0.015074828334891089
- name: recollision_fraction.main.lz_64.ratio_25
  value: 0.09568465277777778
  stderr: 0.00005252948615634531
- name: sampled_collisions.main.lz_64.ratio_25
  value: 43200000.0
  stderr: 0.0
- name: regime.main.lz_64.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_64.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_64.ratio_25
  value: 2.950032954495608
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_25
  value: 1.6254335926348835
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_25
  value: 1.146800003168282
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_25
  value: 1.5667536656045347
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 0.6980755432694715
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_25
  value: -0.1264536624733832
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_1
  value: 0.9556235337264696
  stderr: 0.005787882385256091
  headline: true
- name: bulk_gamma.main.lz_128.ratio_1
  value: 1.0896974534560069
  stderr: 0.004623629372217205
- name: heavy_share_of_central_half.main.lz_128.ratio_1
  value: 0.5630848557423553
  stderr: 0.0002545415720000067
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_1
  value: 0.06308485574235534
  stderr: 0.0002545415720000067
- name: peak_area_fraction.main.lz_128.ratio_1
  value: 0.3499568636953354
  stderr: 0.0017109845361113923
- name: transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 5.567888495507178
  stderr: 0.10298403852211917
- name: recollision_fraction.main.lz_128.ratio_1
  value: 0.14999866898148148
  stderr: 0.00014560138547317853
- name: sampled_collisions.main.lz_128.ratio_1
  value: 86400000.0
  stderr: 0.0
- name: regime.main.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_128.ratio_1
  value: -0.7789574408646692
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_1
  value: 0.2606048818936822
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_1
  value: -1.1271544417249904
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_1
  value: -1.0860713287795891
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 0.9379805763467589
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_1
  value: 1.2682655940430585
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_128.ratio_1
  value: 45.16634941930393
  stderr: 0.0
- name: centre_gamma.main.lz_128.ratio_5
  value: 0.9697180062810067
  stderr: 0.006511243268802432
  headline: true
- name: bulk_gamma.main.lz_128.ratio_5
  value: 1.0969253844013114
  stderr: 0.004784020090103493
- name: heavy_share_of_central_half.main.lz_128.ratio_5
  value: 0.5677663390591249
  stderr: 0.00020888169986616335
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_5
  value: 0.06776633905912488
  stderr: 0.00020888169986616335
- name: peak_area_fraction.main.lz_128.ratio_5
  value: 0.30930069597139026
  stderr: 0.0020104016870468155
- name: transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: 6.0336749148190005
  stderr: 0.07990763667193526
- name: recollision_fraction.main.lz_128.ratio_5
  value: 0.14876703703703703
  stderr: 0.00011899216311207515
- name: sampled_collisions.main.lz_128.ratio_5
  value: 86400000.0
  stderr: 0.0
- name: regime.main.lz_128.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_128.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_128.ratio_5
  value: 0.7606746721849751
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_5
  value: -0.21131309574167578
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_5
  value: -0.5316217299348176
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_5
  value: 0.9268249275901194
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: 0.5087722971242551
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_5
  value: 0.9107621320322938
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_25
  value: 0.9280739538872173
  stderr: 0.00907313170231316
  headline: true
- name: bulk_gamma.main.lz_128.ratio_25
  value: 1.052391440844103
  stderr: 0.006924747604721571
- name: heavy_share_of_central_half.main.lz_128.ratio_25
  value: 0.5771847857941977
  stderr: 0.00036309762583049967
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_25
  value: 0.07718478579419774
  stderr: 0.00036309762583049967
- name: peak_area_fraction.main.lz_128.ratio_25
  value: 0.20284207310546734
  stderr: 0.0017215814449997827
- name: transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 6.7393908473991555
  stderr: 0.07000240991439556
- name: recollision_fraction.main.lz_128.ratio_25
  value: 0.14221783564814816
  stderr: 0.00016173187361576835
- name: sampled_collisions.main.lz_128.ratio_25
  value: 86400000.0
  stderr: 0.0
- name: regime.main.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_128.ratio_25
  value: -1.3279210370364425
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_25
  value: -0.5168231282592565
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_25
  value: 0.22611523553543852
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_25
  value: 0.4601383709547148
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 1.2368684725726737
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_25
  value: -0.9422894001934146
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_1
  value: 3.1177799463893856
  stderr: 0.15140985026276424
  headline: true
- name: bulk_gamma.main.lz_256.ratio_1
  value: 2.548555943950586
  stderr: 0.12000681114544105
- name: heavy_share_of_central_half.main.lz_256.ratio_1
  value: 0.5463700001945669
  stderr: 0.0001851638655147463
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_1
  value: 0.04637000019456694
  stderr: 0.0001851638655147463
- name: peak_area_fraction.main.lz_256.ratio_1
  value: 0.5169632992758603
  stderr: 0.013559129096480738
- name: transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: 2.4089923083628717
  stderr: 0.04130015515795576
- name: recollision_fraction.main.lz_256.ratio_1
  value: 0.1954893923611111
  stderr: 0.0006912934709325896
- name: sampled_collisions.main.lz_256.ratio_1
  value: 172800000.0
  stderr: 0.0
- name: regime.main.lz_256.ratio_1
  value: 2.0
  stderr: 0.0
- name: stationary.main.lz_256.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_256.ratio_1
  value: 1.1658424277025579
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_1
  value: 2.259442287234448
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_1
  value: 1.3691459369167194
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_1
  value: -1.5112272015759791
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: -1.5785905202028054
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_1
  value: -0.280445555385062
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_256.ratio_1
  value: 21.041698339933003
  stderr: 0.0
- name: centre_gamma.main.lz_256.ratio_5
  value: 3.1272244859005744
  stderr: 0.1818287882311178
  headline: true
- name: bulk_gamma.main.lz_256.ratio_5
  value: 2.4905326824457994
  stderr: 0.11512503457196584
- name: heavy_share_of_central_half.main.lz_256.ratio_5
  value: 0.5462248008244138
  stderr: 0.0001325981836755799
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_5
  value: 0.046224800824413825
  stderr: 0.0001325981836755799
- name: peak_area_fraction.main.lz_256.ratio_5
  value: 0.5188723983895078
  stderr: 0.01391638268630855
- name: transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: 2.429807856770228
  stderr: 0.06424215211368761
- name: recollision_fraction.main.lz_256.ratio_5
  value: 0.19560854166666666
  stderr: 0.0005244541869225791
- name: sampled_collisions.main.lz_256.ratio_5
  value: 172800000.0
  stderr: 0.0
- name: regime.main.lz_256.ratio_5
  value: 2.0
  stderr: 0.0
- name: stationary.main.lz_256.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_256.ratio_5
  value: 0.6054311934456013
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_5
  value: 0.7008657771264527
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_5
  value: 2.055677275976333
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_5
  value: -1.551449020483393
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: -0.3066638333017803
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_5
  value: 0.8239801749276194
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_25
  value: 2.9401598734199883
  stderr: 0.08996975162046604
  headline: true
- name: bulk_gamma.main.lz_256.ratio_25
  value: 2.43979065111563
  stderr: 0.27077482306759554
- name: heavy_share_of_central_half.main.lz_256.ratio_25
  value: 0.5541693327128752
  stderr: 0.0014630418220014608
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_25
  value: 0.05416933271287516
  stderr: 0.0014630418220014608
- name: peak_area_fraction.main.lz_256.ratio_25
  value: 0.33561106034257243
  stderr: 0.0157527442289004
- name: transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: 2.3375208847530056
  stderr: 0.07635483512446259
- name: recollision_fraction.main.lz_256.ratio_25
  value: 0.20122475694444444
  stderr: 0.0011008395450971913
- name: sampled_collisions.main.lz_256.ratio_25
  value: 172800000.0
  stderr: 0.0
- name: regime.main.lz_256.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_256.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_256.ratio_25
  value: -1.0472388581807452
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_25
  value: 0.10808973614499635
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_25
  value: 1.1331557543324295
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_25
  value: -1.0554224645443244
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: 1.7874062246408648
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_25
  value: 0.45326646495971173
  stderr: 1.0
- name: centre_gamma_spread.main.lz_16.ratio_25_minus_ratio_1
  value: -0.3076589748848293
  stderr: 0.0015447649644758604
- name: centre_gamma_spread.main.lz_32.ratio_25_minus_ratio_1
  value: -0.10745905312818094
  stderr: 0.0013801505018343533
- name: centre_gamma_spread.main.lz_64.ratio_25_minus_ratio_1
  value: -0.04807859685369276
  stderr: 0.001639737019029994
- name: centre_gamma_spread.main.lz_128.ratio_25_minus_ratio_1
  value: -0.027549579839252325
  stderr: 0.010762030542285125
- name: centre_gamma_spread.main.lz_256.ratio_25_minus_ratio_1
  value: -0.1776200729693973
  stderr: 0.17612353324652852
- name: spread_fit.main.points
  value: 5.0
  stderr: 0.0
- name: spread_fit.main.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.main.limit
  value: -0.02285423770515574
  stderr: 0.0036042660909395446
  headline: true
- name: spread_fit.main.amplitude
  value: -36.532733354274974
  stderr: 5.538064405699317
- name: spread_fit.main.exponent
  value: 1.7507724912675646
  stderr: 0.05845376307752245
- name: spread_fit.main.chi2
  value: 0.8192727677778627
  stderr: 0.0
- name: spread_fit.main.dof
  value: 2.0
  stderr: 0.0
- name: spread_fit.main.p_value
  value: 0.6638916079375168
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.limit
  value: 0.8601280620309109
  stderr: 0.009873419244554829
- name: centre_gamma_fit.main.ratio_1.amplitude
  value: 0.39049247617296
  stderr: 0.16011131658414848
- name: centre_gamma_fit.main.ratio_1.exponent
  value: 0.711183474688934
  stderr: 0.20740858820821267
- name: centre_gamma_fit.main.ratio_1.chi2
  value: 485.72900368358387
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.p_value
  value: 3.3518687146431913e-106
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.limit
  value: 0.8620213442195859
  stderr: 0.001779156702754915
- name: centre_gamma_fit.main.ratio_5.amplitude
  value: -74.10688044279853
  stderr: 23.826579393945337
- name: centre_gamma_fit.main.ratio_5.exponent
  value: 2.2583990879869216
  stderr: 0.11960620744120073
- name: centre_gamma_fit.main.ratio_5.chi2
  value: 451.9150223982431
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.p_value
  value: 7.377339020678341e-99
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.limit
  value: 0.8389813746293222
  stderr: 0.0020559958460176927
- name: centre_gamma_fit.main.ratio_25.amplitude
  value: -110.6037178694742
  stderr: 18.487714011882254
- name: centre_gamma_fit.main.ratio_25.exponent
  value: 2.221161904616707
  stderr: 0.06299840649522112
- name: centre_gamma_fit.main.ratio_25.chi2
  value: 653.5440853713394
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.p_value
  value: 1.2153602312624302e-142
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_1
  value: 0.9740481488076792
  stderr: 0.0010343428332050067
- name: bulk_gamma.elastic.lz_16.ratio_1
  value: 0.9726715318107522
  stderr: 0.0008688750800851933
- name: heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 0.5017705670090813
  stderr: 0.0002480982200513091
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_1
  value: 0.001770567009081292
  stderr: 0.0002480982200513091
- name: peak_area_fraction.elastic.lz_16.ratio_1
  value: 0.11322676174389876
  stderr: 0.00010976317259360022
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: 0.7207851262138582
  stderr: 0.0034450661590041576
- name: recollision_fraction.elastic.lz_16.ratio_1
  value: 0.07756425925925926
  stderr: 0.0001033442455252934
- name: sampled_collisions.elastic.lz_16.ratio_1
  value: 10800000.0
  stderr: 0.0
- name: regime.elastic.lz_16.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_16.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_16.ratio_1
  value: 1.899092127914379
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_1
  value: 1.2113906583609886
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 1.5710576624481312
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_1
  value: 0.268388486705451
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: -0.7300435031189874
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_1
  value: 0.21708976726957366
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_16.ratio_1
  value: 30.937076927983
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_25
  value: 0.6959772285421986
  stderr: 0.0012075522534964172
- name: bulk_gamma.elastic.lz_16.ratio_25
  value: 0.6677135870591681
  stderr: 0.0008726325885254706
- name: heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: 0.5752417570738341
  stderr: 0.00021545955715288165
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_25
  value: 0.07524175707383407
  stderr: 0.00021545955715288165
- name: peak_area_fraction.elastic.lz_16.ratio_25
  value: 0.13038966466400403
  stderr: 0.00011777697630949938
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: 0.9479469758591077
  stderr: 0.0036224788394591642
- name: recollision_fraction.elastic.lz_16.ratio_25
  value: 0.08351981481481481
  stderr: 0.00009563350758039479
- name: sampled_collisions.elastic.lz_16.ratio_25
  value: 10800000.0
  stderr: 0.0
- name: regime.elastic.lz_16.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_16.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_16.ratio_25
  value: -0.31151091007944076
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_25
  value: -0.37661685184563937
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: 0.6433912529498561
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_25
  value: -0.11728243613097314
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: -0.7865607633957757
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_25
  value: -1.6449499976337114
  stderr: 1.0
- name: centre_gamma.elastic.lz_32.ratio_1
  value: 0.9925923281133282
  stderr: 0.0013648055540154559
- name: bulk_gamma.elastic.lz_32.ratio_1
  value: 0.991060755720279
  stderr: 0.0009133351363837003
- name: heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: 0.5010364155867543
  stderr: 0.00035816266145341096
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_1
  value: 0.001036415586754269
  stderr: 0.00035816266145341096
- name: peak_area_fraction.elastic.lz_32.ratio_1
  value: 0.11431513341674598
  stderr: 0.00009160039580529158
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: 0.6824183117941214
  stderr: 0.002027176362617368
- name: recollision_fraction.elastic.lz_32.ratio_1
  value: 0.08164101851851852
  stderr: 0.00004292339803564967
- name: sampled_collisions.elastic.lz_32.ratio_1
  value: 21600000.0
  stderr: 0.0
- name: regime.elastic.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_32.ratio_1
  value: -3.666890171498753
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_1
  value: -3.1651071365914207
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: -1.6397057945239648
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_1
  value: 0.1749398913357698
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: 0.3978180845395805
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_1
  value: -0.9725654374860709
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_32.ratio_1
  value: 43.17647636930275
  stderr: 0.0
- name: centre_gamma.elastic.lz_32.ratio_25
  value: 0.9263515447020371
  stderr: 0.001427774873803911
- name: bulk_gamma.elastic.lz_32.ratio_25
  value: 0.9022855254030182
  stderr: 0.0008965389913942808
- name: heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 0.5559535535846413
  stderr: 0.00034161930428814485
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_25
  value: 0.05595355358464127
  stderr: 0.00034161930428814485
- name: peak_area_fraction.elastic.lz_32.ratio_25
  value: 0.14852623767961648
  stderr: 0.00013829077153155916
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 0.8295577830908473
  stderr: 0.0029483748031803713
- name: recollision_fraction.elastic.lz_32.ratio_25
  value: 0.08517259259259259
  stderr: 0.00008396511299410587
- name: sampled_collisions.elastic.lz_32.ratio_25
  value: 21600000.0
  stderr: 0.0
- name: regime.elastic.lz_32.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_32.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_32.ratio_25
  value: 0.3760411891562818
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_25
  value: 0.10113515335686482
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: -0.8387223145895071
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_25
  value: 0.43743636828428895
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 0.771742856679974
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_25
  value: 0.5968147865558288
  stderr: 1.0
- name: centre_gamma.elastic.lz_64.ratio_1
  value: 1.0005435711340032
  stderr: 0.0011517268175673973
- name: bulk_gamma.elastic.lz_64.ratio_1
  value: 0.9987677127715697
  stderr: 0.0004945736437963405
- name: heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: 0.5006017747294376
  stderr: 0.00032107060899970685
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_1
  value: 0.0006017747294375653
  stderr: 0.00032107060899970685
- name: peak_area_fraction.elastic.lz_64.ratio_1
  value: 0.11515420071946453
  stderr: 0.00011387669894079725
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: 0.6680701648025997
  stderr: 0.0026777261830380366
- name: recollision_fraction.elastic.lz_64.ratio_1
  value: 0.08373247685185185
  stderr: 0.00003527355540937185
- name: sampled_collisions.elastic.lz_64.ratio_1
  value: 43200000.0
  stderr: 0.0
- name: regime.elastic.lz_64.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_64.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_64.ratio_1
  value: -0.02795807854169001
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_1
  value: -0.6759599173782795
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: 0.9941035952350191
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_1
  value: 0.4788542856888396
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: -1.0655861841430705
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_1
  value: 0.726702182181908
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_64.ratio_1
  value: 40.98170168495796
  stderr: 0.0
- name: centre_gamma.elastic.lz_64.ratio_25
  value: 0.9944981986434895
  stderr: 0.00116432924810985
- name: bulk_gamma.elastic.lz_64.ratio_25
  value: 0.9861571434699425
  stderr: 0.0006466433066273913
- name: heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: 0.5324544990514868
  stderr: 0.00039246932837591164
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_25
  value: 0.032454499051486785
  stderr: 0.00039246932837591164
- name: peak_area_fraction.elastic.lz_64.ratio_25
  value: 0.1610741163959315
  stderr: 0.00027430278510318806
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: 0.7155718559181649
  stderr: 0.0037069980178580696
- name: recollision_fraction.elastic.lz_64.ratio_25
  value: 0.08601104166666666
  stderr: 0.00004631471617497177
- name: sampled_collisions.elastic.lz_64.ratio_25
  value: 43200000.0
  stderr: 0.0
- name: regime.elastic.lz_64.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_64.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_64.ratio_25
  value: 0.04799481809553701
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_25
  value: -0.4095782483073814
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: 0.43322464553471074
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_25
  value: 0.8134979908822083
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: 0.12104120417535763
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_25
  value: -0.6399523106495416
  stderr: 1.0
- name: centre_gamma.elastic.lz_128.ratio_1
  value: 0.9989121256620885
  stderr: 0.0008391132669045611
- name: bulk_gamma.elastic.lz_128.ratio_1
  value: 0.9995468893241847
  stderr: 0.00039898449161470035
- name: heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: 0.500325294478178
  stderr: 0.0004605478252301721
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_1
  value: 0.0003252944781779732
  stderr: 0.0004605478252301721
- name: peak_area_fraction.elastic.lz_128.ratio_1
  value: 0.1158396821270072
  stderr: 0.00014725028615634756
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: 0.6588067011579253
  stderr: 0.0035724084320721884
- name: recollision_fraction.elastic.lz_128.ratio_1
  value: 0.08475546296296296
  stderr: 0.000030213857185756895
- name: sampled_collisions.elastic.lz_128.ratio_1
  value: 86400000.0
  stderr: 0.0
- name: regime.elastic.lz_128.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_128.ratio_1
  value: 0.23892702056978088
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_1
  value: -1.23959316205093
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: -0.46922089406273515
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_1
  value: -0.30269426284224055
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: -0.31012921093276213
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_1
  value: -2.7733120297882943
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_128.ratio_1
  value: 40.641340506328135
  stderr: 0.0
- name: centre_gamma.elastic.lz_128.ratio_25
  value: 1.0012702797421449
  stderr: 0.0014280180225352535
- name: bulk_gamma.elastic.lz_128.ratio_25
  value: 0.9968101336718446
  stderr: 0.00030708851895235994
- name: heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: 0.5143242748139621
  stderr: 0.0006653703981571583
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_25
  value: 0.014324274813962146
  stderr: 0.0006653703981571583
- name: peak_area_fraction.elastic.lz_128.ratio_25
  value: 0.1678099796941004
  stderr: 0.0003389134399022161
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: 0.6723888549443202
  stderr: 0.0028671106015322402
- name: recollision_fraction.elastic.lz_128.ratio_25
  value: 0.08615412037037037
  stderr: 0.00003596817470492673
- name: sampled_collisions.elastic.lz_128.ratio_25
  value: 86400000.0
  stderr: 0.0
- name: regime.elastic.lz_128.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_128.ratio_25
  value: -1.0665859439416654
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_25
  value: -0.299771085285341
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: -1.9956944376903654
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_25
  value: -0.5016493845839938
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: -0.6763797370556752
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_25
  value: 0.35592149129215866
  stderr: 1.0
- name: centre_gamma_spread.elastic.lz_16.ratio_25_minus_ratio_1
  value: -0.27807092026548064
  stderr: 0.0015899835035392146
- name: centre_gamma_spread.elastic.lz_32.ratio_25_minus_ratio_1
  value: -0.06624078341129114
  stderr: 0.0019751544978905346
- name: centre_gamma_spread.elastic.lz_64.ratio_25_minus_ratio_1
  value: -0.006045372490513623
  stderr: 0.0016377231940434786
- name: centre_gamma_spread.elastic.lz_128.ratio_25_minus_ratio_1
  value: 0.0023581540800563516
  stderr: 0.0016563050888591573
- name: spread_fit.elastic.points
  value: 3.0
  stderr: 0.0
- name: spread_fit.elastic.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.elastic.limit
  value: 0.004353564575553027
  stderr: 0.0024061443961719046
- name: spread_fit.elastic.amplitude
  value: -208.3191217638808
  stderr: 126.04385261490538
- name: spread_fit.elastic.exponent
  value: 2.3816785968530985
  stderr: 0.22083872243079855
- name: spread_fit.elastic.chi2
  value: 1.951563377269148e-28
  stderr: 0.0
- name: spread_fit.elastic.dof
  value: 0.0
  stderr: 0.0
- name: spread_fit.elastic.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.fitted
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.limit
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.elastic.ratio_1.amplitude
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.elastic.ratio_1.exponent
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.elastic.ratio_1.chi2
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.dof
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.limit
  value: 1.011416312142793
  stderr: 0.0015136831173828648
- name: centre_gamma_fit.elastic.ratio_25.amplitude
  value: -68.01246400555586
  stderr: 6.835732092756958
- name: centre_gamma_fit.elastic.ratio_25.exponent
  value: 1.937821075777562
  stderr: 0.037397176668892314
- name: centre_gamma_fit.elastic.ratio_25.chi2
  value: 29.136541677427562
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.p_value
  value: 6.745267389090565e-8
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_32.ratio_1
  value: 0.9978955905899346
  stderr: 0.0008550856120534909
- name: bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: 0.9987222303390577
  stderr: 0.0004882491536464452
- name: heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: 0.4995283456883362
  stderr: 0.00023530164217671742
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_32.ratio_1
  value: -0.0004716543116637939
  stderr: 0.00023530164217671742
- name: peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.10554811692251284
  stderr: 0.00007518242481338952
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: 0.6515602082754177
  stderr: 0.0035061587789060756
- name: recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.08279921296296296
  stderr: 0.00007751198961484269
- name: sampled_collisions.elastic_maxwell.lz_32.ratio_1
  value: 21600000.0
  stderr: 0.0
- name: regime.elastic_maxwell.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic_maxwell.lz_32.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic_maxwell.lz_32.ratio_1
  value: 0.6171165816092472
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: 1.0365601831110476
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: -0.2649645870626886
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: -0.9543772439811942
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: -1.3696353144924789
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: -0.14011610509841624
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_32.ratio_1
  value: 2.8215641398016023
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_128.ratio_1
  value: 1.0019302124178138
  stderr: 0.001493327753878077
- name: bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: 0.9996924959527569
  stderr: 0.00043376179346910515
- name: heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: 0.4995758015982906
  stderr: 0.0004793001720048084
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_128.ratio_1
  value: -0.00042419840170937473
  stderr: 0.0004793001720048084
- name: peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.10376734864025239
  stderr: 0.0001179940404701386
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: 0.6531155150373626
  stderr: 0.004094926497919447
- name: recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.08505153935185185
  stderr: 0.000026793425637830058
- name: sampled_collisions.elastic_maxwell.lz_128.ratio_1
  value: 86400000.0
  stderr: 0.0
- name: regime.elastic_maxwell.lz_128.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic_maxwell.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic_maxwell.lz_128.ratio_1
  value: 1.2224323862041757
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: 0.7838279786694319
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: 0.25218062430994825
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: 1.2378963757147945
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: 0.8421536116337852
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.9169902760595906
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_128.ratio_1
  value: 3.794596042308526
  stderr: 0.0
- name: centre_gamma_fit.elastic_maxwell.ratio_1.fitted
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.elastic_maxwell.ratio_1.limit
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.elastic_maxwell.ratio_1.amplitude
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.elastic_maxwell.ratio_1.exponent
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.elastic_maxwell.ratio_1.chi2
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.elastic_maxwell.ratio_1.dof
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.elastic_maxwell.ratio_1.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma.lx_24.lz_128.ratio_1
  value: 1.057731813095557
  stderr: 0.007913354217908284
- name: bulk_gamma.lx_24.lz_128.ratio_1
  value: 1.222643227692785
  stderr: 0.008284404381714803
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: 0.572101120114034
  stderr: 0.000310225864739537
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_1
  value: 0.07210112011403402
  stderr: 0.000310225864739537
- name: peak_area_fraction.lx_24.lz_128.ratio_1
  value: 0.31672566223979887
  stderr: 0.002933539799921839
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: 1.0002460197610372
  stderr: 0.00822387918804368
- name: recollision_fraction.lx_24.lz_128.ratio_1
  value: 0.14704282407407407
  stderr: 0.00012213723257324267
- name: sampled_collisions.lx_24.lz_128.ratio_1
  value: 43200000.0
  stderr: 0.0
- name: regime.lx_24.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationary.lx_24.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.lx_24.lz_128.ratio_1
  value: 1.9277935694121362
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_1
  value: 1.2985677866811425
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: -0.9160295605024543
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_1
  value: -0.7377216271433885
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: -2.490611403763206
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_1
  value: 0.5691992478813394
  stderr: 1.0
- name: equipartition_max_abs_z.lx_24.lz_128.ratio_1
  value: 36.6799738765113
  stderr: 0.0
- name: centre_gamma.lx_24.lz_128.ratio_25
  value: 0.9667213941718782
  stderr: 0.013215559814932205
- name: bulk_gamma.lx_24.lz_128.ratio_25
  value: 1.1181975784936855
  stderr: 0.012268717791576105
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: 0.5837508442518818
  stderr: 0.0003772264115456041
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_25
  value: 0.08375084425188184
  stderr: 0.0003772264115456041
- name: peak_area_fraction.lx_24.lz_128.ratio_25
  value: 0.17571785810561033
  stderr: 0.0024040710392422343
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: 0.9506903842633518
  stderr: 0.008083306219586332
- name: recollision_fraction.lx_24.lz_128.ratio_25
  value: 0.14470391203703703
  stderr: 0.00018366768981742919
- name: sampled_collisions.lx_24.lz_128.ratio_25
  value: 43200000.0
  stderr: 0.0
- name: regime.lx_24.lz_128.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.lx_24.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.lx_24.lz_128.ratio_25
  value: -0.14583164820718877
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_25
  value: 0.26888503515565265
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: -0.00005404955931886693
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_25
  value: -1.9048361961776015
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: -0.2160656468297351
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_25
  value: 1.0464869091000344
  stderr: 1.0
- name: centre_gamma_spread.lx_24.lz_128.ratio_25_minus_ratio_1
  value: -0.09101041892367889
  stderr: 0.01540364230304436
- name: spread_fit.lx_24.points
  value: 1.0
  stderr: 0.0
- name: spread_fit.lx_24.fitted
  value: 0.0
  stderr: 0.0
- name: spread_fit.lx_24.limit
  value: .nan
  stderr: .nan
- name: spread_fit.lx_24.amplitude
  value: .nan
  stderr: .nan
- name: spread_fit.lx_24.exponent
  value: .nan
  stderr: .nan
- name: spread_fit.lx_24.chi2
  value: .nan
  stderr: 0.0
- name: spread_fit.lx_24.dof
  value: .nan
  stderr: 0.0
- name: spread_fit.lx_24.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.lx_24.ratio_1.fitted
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.lx_24.ratio_1.limit
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.lx_24.ratio_1.amplitude
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.lx_24.ratio_1.exponent
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.lx_24.ratio_1.chi2
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.lx_24.ratio_1.dof
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.lx_24.ratio_1.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.lx_24.ratio_25.fitted
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.lx_24.ratio_25.limit
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.lx_24.ratio_25.amplitude
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.lx_24.ratio_25.exponent
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.lx_24.ratio_25.chi2
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.lx_24.ratio_25.dof
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.lx_24.ratio_25.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma.lx_96.lz_128.ratio_1
  value: 1.0154087730870565
  stderr: 0.005069104074960747
- name: bulk_gamma.lx_96.lz_128.ratio_1
  value: 1.0896469861439995
  stderr: 0.002342787946493689
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: 0.557778779672084
  stderr: 0.000263179069350636
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_1
  value: 0.057778779672084
  stderr: 0.000263179069350636
- name: peak_area_fraction.lx_96.lz_128.ratio_1
  value: 0.3552711112861121
  stderr: 0.0011457168814687129
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: 29.838626908488248
  stderr: 0.7421175530758668
- name: recollision_fraction.lx_96.lz_128.ratio_1
  value: 0.15654302662037037
  stderr: 0.00014636190887349262
- name: sampled_collisions.lx_96.lz_128.ratio_1
  value: 172800000.0
  stderr: 0.0
- name: regime.lx_96.lz_128.ratio_1
  value: 2.0
  stderr: 0.0
- name: stationary.lx_96.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.lx_96.lz_128.ratio_1
  value: 1.1623240199014884
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_1
  value: -1.013532805659197
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: 1.6351944326014567
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_1
  value: 1.0784444460559486
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: 2.0617456832268695
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_1
  value: 1.3463476020760763
  stderr: 1.0
- name: equipartition_max_abs_z.lx_96.lz_128.ratio_1
  value: 47.18897264605212
  stderr: 0.0
- name: centre_gamma.lx_96.lz_128.ratio_25
  value: 0.985886834378569
  stderr: 0.006114908536828455
- name: bulk_gamma.lx_96.lz_128.ratio_25
  value: 1.0236903637529569
  stderr: 0.0028299383050254183
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: 0.5702866508321346
  stderr: 0.00020106314886222254
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_25
  value: 0.07028665083213459
  stderr: 0.00020106314886222254
- name: peak_area_fraction.lx_96.lz_128.ratio_25
  value: 0.23714145026328934
  stderr: 0.001323001808424448
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: 45.176720638805
  stderr: 1.0756163967574726
- name: recollision_fraction.lx_96.lz_128.ratio_25
  value: 0.14875280671296295
  stderr: 0.00021385499995331227
- name: sampled_collisions.lx_96.lz_128.ratio_25
  value: 172800000.0
  stderr: 0.0
- name: regime.lx_96.lz_128.ratio_25
  value: 2.0
  stderr: 0.0
- name: stationary.lx_96.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.lx_96.lz_128.ratio_25
  value: 0.08969102784436264
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_25
  value: 0.8900442373087021
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: -0.3120045464723765
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_25
  value: -1.0766055796714618
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: -0.3006753564117469
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_25
  value: -0.6029142753068506
  stderr: 1.0
- name: centre_gamma_spread.lx_96.lz_128.ratio_25_minus_ratio_1
  value: -0.029521938708487405
  stderr: 0.007942790601329054
- name: spread_fit.lx_96.points
  value: 1.0
  stderr: 0.0
- name: spread_fit.lx_96.fitted
  value: 0.0
  stderr: 0.0
- name: spread_fit.lx_96.limit
  value: .nan
  stderr: .nan
- name: spread_fit.lx_96.amplitude
  value: .nan
  stderr: .nan
- name: spread_fit.lx_96.exponent
  value: .nan
  stderr: .nan
- name: spread_fit.lx_96.chi2
  value: .nan
  stderr: 0.0
- name: spread_fit.lx_96.dof
  value: .nan
  stderr: 0.0
- name: spread_fit.lx_96.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.lx_96.ratio_1.fitted
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.lx_96.ratio_1.limit
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.lx_96.ratio_1.amplitude
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.lx_96.ratio_1.exponent
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.lx_96.ratio_1.chi2
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.lx_96.ratio_1.dof
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.lx_96.ratio_1.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.lx_96.ratio_25.fitted
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.lx_96.ratio_25.limit
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.lx_96.ratio_25.amplitude
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.lx_96.ratio_25.exponent
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.lx_96.ratio_25.chi2
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.lx_96.ratio_25.dof
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.lx_96.ratio_25.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma.maxwell.lz_32.ratio_1
  value: 0.9100309522866953
  stderr: 0.0010470513830210613
- name: bulk_gamma.maxwell.lz_32.ratio_1
  value: 0.9210195845756609
  stderr: 0.000650224797057954
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: 0.5243451062002684
  stderr: 0.0001981847100850657
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_1
  value: 0.024345106200268418
  stderr: 0.0001981847100850657
- name: peak_area_fraction.maxwell.lz_32.ratio_1
  value: 0.1257011722269788
  stderr: 0.00010853729505392839
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: 0.8765094160726613
  stderr: 0.004590019415487471
- name: recollision_fraction.maxwell.lz_32.ratio_1
  value: 0.08863601851851852
  stderr: 0.00005755517211762037
- name: sampled_collisions.maxwell.lz_32.ratio_1
  value: 21600000.0
  stderr: 0.0
- name: regime.maxwell.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.maxwell.lz_32.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.maxwell.lz_32.ratio_1
  value: -0.957110471968743
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_1
  value: -1.8468961621118054
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: 0.357939402404739
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_1
  value: 0.745980264532759
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: -0.06257919464677517
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_1
  value: 0.7416903899772712
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_32.ratio_1
  value: 79.6007843631339
  stderr: 0.0
- name: centre_gamma.maxwell.lz_32.ratio_25
  value: 0.7875234819955254
  stderr: 0.0012398382678299202
- name: bulk_gamma.maxwell.lz_32.ratio_25
  value: 0.7555807259657931
  stderr: 0.000568790201686184
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: 0.5669163470331079
  stderr: 0.0002717684708750728
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_25
  value: 0.06691634703310789
  stderr: 0.0002717684708750728
- name: peak_area_fraction.maxwell.lz_32.ratio_25
  value: 0.11803298730522833
  stderr: 0.00017254938093475616
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: 1.1694645482996353
  stderr: 0.00826862544531444
- name: recollision_fraction.maxwell.lz_32.ratio_25
  value: 0.0902962037037037
  stderr: 0.00008182763420951379
- name: sampled_collisions.maxwell.lz_32.ratio_25
  value: 21600000.0
  stderr: 0.0
- name: regime.maxwell.lz_32.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.maxwell.lz_32.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.maxwell.lz_32.ratio_25
  value: 0.9121338757533083
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_25
  value: 0.4214527211188525
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: -1.9389710369834736
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_25
  value: 0.17154016772167544
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: -0.9830777678340306
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_25
  value: 0.2960928026856017
  stderr: 1.0
- name: centre_gamma.maxwell.lz_128.ratio_1
  value: 0.9480740721381044
  stderr: 0.0039726638621873055
- name: bulk_gamma.maxwell.lz_128.ratio_1
  value: 1.084120088063027
  stderr: 0.0036884018674946156
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: 0.5604967441908285
  stderr: 0.00021269150100279864
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_1
  value: 0.06049674419082851
  stderr: 0.00021269150100279864
- name: peak_area_fraction.maxwell.lz_128.ratio_1
  value: 0.3640525672929693
  stderr: 0.0017391525461909277
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: 5.36816245869555
  stderr: 0.12915250226072214
- name: recollision_fraction.maxwell.lz_128.ratio_1
  value: 0.15181671296296295
  stderr: 0.00008741871930871862
- name: sampled_collisions.maxwell.lz_128.ratio_1
  value: 86400000.0
  stderr: 0.0
- name: regime.maxwell.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationary.maxwell.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.maxwell.lz_128.ratio_1
  value: 1.5434032841972831
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_1
  value: -0.05798943037228724
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: 0.583855460194582
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_1
  value: 1.3720656596547023
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: 0.0033777252613261155
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_1
  value: -1.0499446715474088
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_128.ratio_1
  value: 36.790303493511956
  stderr: 0.0
- name: centre_gamma.maxwell.lz_128.ratio_25
  value: 0.9466247896059927
  stderr: 0.0076130376917258975
- name: bulk_gamma.maxwell.lz_128.ratio_25
  value: 1.061806934404553
  stderr: 0.0053708853976455195
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: 0.5764741574503695
  stderr: 0.0003696687192594073
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_25
  value: 0.07647415745036945
  stderr: 0.0003696687192594073
- name: peak_area_fraction.maxwell.lz_128.ratio_25
  value: 0.20937148469547145
  stderr: 0.001338021371906799
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: 6.97783785869355
  stderr: 0.07264560994131801
- name: recollision_fraction.maxwell.lz_128.ratio_25
  value: 0.1427862847222222
  stderr: 0.00017914662644578943
- name: sampled_collisions.maxwell.lz_128.ratio_25
  value: 86400000.0
  stderr: 0.0
- name: regime.maxwell.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationary.maxwell.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.maxwell.lz_128.ratio_25
  value: -1.6759502313915289
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_25
  value: -1.1390835654334366
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: 0.3687097310317963
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_25
  value: -0.9186376324551991
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: 0.48086537484733877
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_25
  value: 0.1595868911597955
  stderr: 1.0
- name: centre_gamma_spread.maxwell.lz_32.ratio_25_minus_ratio_1
  value: -0.12250747029116993
  stderr: 0.0016228109960996118
- name: centre_gamma_spread.maxwell.lz_128.ratio_25_minus_ratio_1
  value: -0.0014492825321116287
  stderr: 0.00858722312843728
- name: spread_fit.maxwell.points
  value: 2.0
  stderr: 0.0
- name: spread_fit.maxwell.fitted
  value: 0.0
  stderr: 0.0
- name: spread_fit.maxwell.limit
  value: .nan
  stderr: .nan
- name: spread_fit.maxwell.amplitude
  value: .nan
  stderr: .nan
- name: spread_fit.maxwell.exponent
  value: .nan
  stderr: .nan
- name: spread_fit.maxwell.chi2
  value: .nan
  stderr: 0.0
- name: spread_fit.maxwell.dof
  value: .nan
  stderr: 0.0
- name: spread_fit.maxwell.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.maxwell.ratio_1.fitted
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.maxwell.ratio_1.limit
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.maxwell.ratio_1.amplitude
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.maxwell.ratio_1.exponent
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.maxwell.ratio_1.chi2
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.maxwell.ratio_1.dof
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.maxwell.ratio_1.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.maxwell.ratio_25.fitted
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.maxwell.ratio_25.limit
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.maxwell.ratio_25.amplitude
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.maxwell.ratio_25.exponent
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.maxwell.ratio_25.chi2
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.maxwell.ratio_25.dof
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.maxwell.ratio_25.p_value
  value: .nan
  stderr: 0.0
