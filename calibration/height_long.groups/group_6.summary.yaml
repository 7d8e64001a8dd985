target: height_long
quality: paper
seed: 2007103206
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+31537f6d2aa0.src-bb39925e383b3276
replicas: 16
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
  value: 0.9100552480945902
  stderr: 0.0010267011012733672
  headline: true
- name: bulk_gamma.main.lz_16.ratio_1
  value: 0.9124730175134675
  stderr: 0.0007740727239801471
- name: heavy_share_of_central_half.main.lz_16.ratio_1
  value: 0.5086268132809411
  stderr: 0.00014883247984842862
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_1
  value: 0.00862681328094106
  stderr: 0.00014883247984842862
- name: peak_area_fraction.main.lz_16.ratio_1
  value: 0.10753578257226505
  stderr: 0.00009607765446092704
- name: transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: 0.822441782651404
  stderr: 0.004413067334564675
- name: recollision_fraction.main.lz_16.ratio_1
  value: 0.08043770833333333
  stderr: 0.0000630306867870869
- name: sampled_collisions.main.lz_16.ratio_1
  value: 9600000.0
  stderr: 0.0
- name: regime.main.lz_16.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_16.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_16.ratio_1
  value: 1.2609740392509794
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_1
  value: 1.7954886984290592
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_1
  value: 0.07431087816394095
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_1
  value: -0.9032066132079882
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: 0.01281719776127486
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_1
  value: -1.3241333062315428
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_16.ratio_1
  value: 71.44938477771994
  stderr: 0.0
- name: centre_gamma.main.lz_16.ratio_5
  value: 0.7190344301775231
  stderr: 0.000994362969749554
  headline: true
- name: bulk_gamma.main.lz_16.ratio_5
  value: 0.7015205957849158
  stderr: 0.000777194072255956
- name: heavy_share_of_central_half.main.lz_16.ratio_5
  value: 0.5376414963748858
  stderr: 0.0002208995751015826
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_5
  value: 0.037641496374885786
  stderr: 0.0002208995751015826
- name: peak_area_fraction.main.lz_16.ratio_5
  value: 0.11104000566689393
  stderr: 0.00008484306972307169
- name: transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: 0.979684842366481
  stderr: 0.003276205682346955
- name: recollision_fraction.main.lz_16.ratio_5
  value: 0.084078125
  stderr: 0.00009992484154770191
- name: sampled_collisions.main.lz_16.ratio_5
  value: 9600000.0
  stderr: 0.0
- name: regime.main.lz_16.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_16.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_16.ratio_5
  value: 1.0361770202056846
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_5
  value: 0.4586599580994383
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_5
  value: -1.700407986752409
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_5
  value: 0.49544703643654575
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: 0.6335687885012441
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_5
  value: -2.329533858775221
  stderr: 1.0
- name: centre_gamma.main.lz_16.ratio_25
  value: 0.6025073428838409
  stderr: 0.0011634140654209991
  headline: true
- name: bulk_gamma.main.lz_16.ratio_25
  value: 0.5781895603766476
  stderr: 0.0008968517838643561
- name: heavy_share_of_central_half.main.lz_16.ratio_25
  value: 0.5716118685937214
  stderr: 0.0002659093929761386
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_25
  value: 0.07161186859372137
  stderr: 0.0002659093929761386
- name: peak_area_fraction.main.lz_16.ratio_25
  value: 0.12523392320569693
  stderr: 0.00014443293414337762
- name: transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: 1.149234849903267
  stderr: 0.005385115783182221
- name: recollision_fraction.main.lz_16.ratio_25
  value: 0.08717895833333333
  stderr: 0.00010001977524377275
- name: sampled_collisions.main.lz_16.ratio_25
  value: 9600000.0
  stderr: 0.0
- name: regime.main.lz_16.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_16.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_16.ratio_25
  value: 0.07544164673992217
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_25
  value: 0.1675869752912044
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_25
  value: -0.3701621141815749
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_25
  value: 0.5635602664290672
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: 1.127604203284787
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_25
  value: 0.8141013334960615
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_1
  value: 0.8978604152839073
  stderr: 0.0016588294769264743
  headline: true
- name: bulk_gamma.main.lz_32.ratio_1
  value: 0.9059354950709657
  stderr: 0.0008289161364399764
- name: heavy_share_of_central_half.main.lz_32.ratio_1
  value: 0.52538068891528
  stderr: 0.00016177024980357192
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_1
  value: 0.025380688915280003
  stderr: 0.00016177024980357192
- name: peak_area_fraction.main.lz_32.ratio_1
  value: 0.12003110453046313
  stderr: 0.00010277941363055461
- name: transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 0.9319017335044278
  stderr: 0.005088511038441367
- name: recollision_fraction.main.lz_32.ratio_1
  value: 0.08703796875
  stderr: 0.00008244094999344536
- name: sampled_collisions.main.lz_32.ratio_1
  value: 19200000.0
  stderr: 0.0
- name: regime.main.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_32.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_32.ratio_1
  value: 0.24743885593835604
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_1
  value: -0.19153058059070224
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_1
  value: -0.35065028539582194
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_1
  value: -1.5423998770091234
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: -1.1447559515602268
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_1
  value: 0.8495532443047793
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_32.ratio_1
  value: 80.54992444153493
  stderr: 0.0
- name: centre_gamma.main.lz_32.ratio_5
  value: 0.8366217068411014
  stderr: 0.0011480124701090807
  headline: true
- name: bulk_gamma.main.lz_32.ratio_5
  value: 0.82041510033403
  stderr: 0.0007197077192026437
- name: heavy_share_of_central_half.main.lz_32.ratio_5
  value: 0.5428567837219157
  stderr: 0.00023471678348066172
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_5
  value: 0.0428567837219157
  stderr: 0.00023471678348066172
- name: peak_area_fraction.main.lz_32.ratio_5
  value: 0.11361505934487884
  stderr: 0.00012067235609488799
- name: transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 1.0699800390306802
  stderr: 0.005935111624857354
- name: recollision_fraction.main.lz_32.ratio_5
  value: 0.08823229166666667
  stderr: 0.00006640632761433372
- name: sampled_collisions.main.lz_32.ratio_5
  value: 19200000.0
  stderr: 0.0
- name: regime.main.lz_32.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_32.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_32.ratio_5
  value: 1.8691349094110503
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_5
  value: 2.121800768230739
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_5
  value: 1.5718666178900695
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_5
  value: -0.07676607032463263
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 0.8269180259938996
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_5
  value: -1.2532245028707665
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_25
  value: 0.7870418704779367
  stderr: 0.0014022089551843976
  headline: true
- name: bulk_gamma.main.lz_32.ratio_25
  value: 0.7594152466885147
  stderr: 0.0008339323490427004
- name: heavy_share_of_central_half.main.lz_32.ratio_25
  value: 0.5637139827176691
  stderr: 0.0003227368429594188
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_25
  value: 0.06371398271766915
  stderr: 0.0003227368429594188
- name: peak_area_fraction.main.lz_32.ratio_25
  value: 0.1240748236678419
  stderr: 0.00019656672453190866
- name: transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: 1.2113840558825248
  stderr: 0.006404536337899626
- name: recollision_fraction.main.lz_32.ratio_25
  value: 0.08943333333333334
  stderr: 0.00008403379225490625
- name: sampled_collisions.main.lz_32.ratio_25
  value: 19200000.0
  stderr: 0.0
- name: regime.main.lz_32.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_32.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_32.ratio_25
  value: -0.24203004215431076
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_25
  value: -0.5780406350400392
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_25
  value: 0.6096881636885852
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_25
  value: 0.7480442142801608
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: 0.6905405117956619
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_25
  value: -0.505341990370279
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_1
  value: 0.8738623381843723
  stderr: 0.001599251840424393
  headline: true
- name: bulk_gamma.main.lz_64.ratio_1
  value: 0.9173990341618914
  stderr: 0.0010017066262452369
- name: heavy_share_of_central_half.main.lz_64.ratio_1
  value: 0.5566340308178325
  stderr: 0.00018969858828545803
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_1
  value: 0.05663403081783247
  stderr: 0.00018969858828545803
- name: peak_area_fraction.main.lz_64.ratio_1
  value: 0.1740470997153304
  stderr: 0.00017849035424918026
- name: transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: 1.6473123359185964
  stderr: 0.014996671762275825
- name: recollision_fraction.main.lz_64.ratio_1
  value: 0.10045625
  stderr: 0.00005333062059073186
- name: sampled_collisions.main.lz_64.ratio_1
  value: 38400000.0
  stderr: 0.0
- name: regime.main.lz_64.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_64.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_64.ratio_1
  value: -0.13462125306011696
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_1
  value: -0.14964697370733657
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_1
  value: -0.6426378056600719
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_1
  value: -0.6029621805819478
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: 1.817654973099215
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_1
  value: 0.07070268126850582
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_64.ratio_1
  value: 93.2202616807165
  stderr: 0.0
- name: centre_gamma.main.lz_64.ratio_5
  value: 0.8511856893846798
  stderr: 0.0016003601269761443
  headline: true
- name: bulk_gamma.main.lz_64.ratio_5
  value: 0.8685977644277026
  stderr: 0.0007633727294582389
- name: heavy_share_of_central_half.main.lz_64.ratio_5
  value: 0.5637806825394323
  stderr: 0.0003191967630708146
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_5
  value: 0.06378068253943225
  stderr: 0.0003191967630708146
- name: peak_area_fraction.main.lz_64.ratio_5
  value: 0.1612446143485926
  stderr: 0.00017263208189845125
- name: transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: 1.767732763249511
  stderr: 0.014491244316076235
- name: recollision_fraction.main.lz_64.ratio_5
  value: 0.099161796875
  stderr: 0.00004282581603454725
- name: sampled_collisions.main.lz_64.ratio_5
  value: 38400000.0
  stderr: 0.0
- name: regime.main.lz_64.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_64.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_64.ratio_5
  value: -0.7311294832352865
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_5
  value: -0.3338475833109086
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_5
  value: -0.48041172416188804
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_5
  value: -0.20933457598066163
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: -0.7353744192288657
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_5
  value: 0.7547361704629182
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_25
  value: 0.8273276003247527
  stderr: 0.0014996678835324764
  headline: true
- name: bulk_gamma.main.lz_64.ratio_25
  value: 0.819596918519534
  stderr: 0.0006702152867880567
- name: heavy_share_of_central_half.main.lz_64.ratio_25
  value: 0.5738298106835403
  stderr: 0.00030354343292180813
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_25
  value: 0.07382981068354033
  stderr: 0.00030354343292180813
- name: peak_area_fraction.main.lz_64.ratio_25
  value: 0.1356766832430756
  stderr: 0.0001748578840875088
- name: transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 1.6577454054982186
  stderr: 0.011857116123001105
- name: recollision_fraction.main.lz_64.ratio_25
  value: 0.09552515625
  stderr: 0.0000619624320895443
- name: sampled_collisions.main.lz_64.ratio_25
  value: 38400000.0
  stderr: 0.0
- name: regime.main.lz_64.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_64.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_64.ratio_25
  value: -1.64037027538971
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_25
  value: -0.7479803287402786
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_25
  value: -1.6544029289942899
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_25
  value: 1.638893180685204
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 0.3552961530183576
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_25
  value: 0.5966029181635679
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_1
  value: 0.9471522002606318
  stderr: 0.005222845892702784
  headline: true
- name: bulk_gamma.main.lz_128.ratio_1
  value: 1.0862093160676773
  stderr: 0.0034240824095794673
- name: heavy_share_of_central_half.main.lz_128.ratio_1
  value: 0.5635817350046242
  stderr: 0.00023918740704017774
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_1
  value: 0.06358173500462416
  stderr: 0.00023918740704017774
- name: peak_area_fraction.main.lz_128.ratio_1
  value: 0.35066078959726515
  stderr: 0.0014260192127887163
- name: transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 5.548646113785225
  stderr: 0.14540349895639612
- name: recollision_fraction.main.lz_128.ratio_1
  value: 0.14992295572916667
  stderr: 0.0001023381142757565
- name: sampled_collisions.main.lz_128.ratio_1
  value: 76800000.0
  stderr: 0.0
- name: regime.main.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_128.ratio_1
  value: -0.39025970368443846
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_1
  value: 0.12391741188854151
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_1
  value: 0.20040327474472655
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_1
  value: -1.0587873513999215
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 0.6971051885878069
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_1
  value: 0.7859767017304672
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_128.ratio_1
  value: 64.28990807216967
  stderr: 0.0
- name: centre_gamma.main.lz_128.ratio_5
  value: 0.9820385291063041
  stderr: 0.0055678505921569555
  headline: true
- name: bulk_gamma.main.lz_128.ratio_5
  value: 1.1008600106524822
  stderr: 0.005384508854856789
- name: heavy_share_of_central_half.main.lz_128.ratio_5
  value: 0.5677951083207295
  stderr: 0.00019680237653520906
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_5
  value: 0.06779510832072955
  stderr: 0.00019680237653520906
- name: peak_area_fraction.main.lz_128.ratio_5
  value: 0.30829915545067016
  stderr: 0.0029413753888609495
- name: transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: 6.277567988989943
  stderr: 0.11125910771228846
- name: recollision_fraction.main.lz_128.ratio_5
  value: 0.1488088671875
  stderr: 0.00013082118547741306
- name: sampled_collisions.main.lz_128.ratio_5
  value: 76800000.0
  stderr: 0.0
- name: regime.main.lz_128.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_128.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_128.ratio_5
  value: 0.22127538288230938
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_5
  value: -1.242900389189998
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_5
  value: -0.6678285417762622
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_5
  value: 1.7999604713360566
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: -0.044402578817214405
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_5
  value: 0.3713721963265085
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_25
  value: 0.9277272846548785
  stderr: 0.006827245879561351
  headline: true
- name: bulk_gamma.main.lz_128.ratio_25
  value: 1.0518396932620138
  stderr: 0.006350621510526951
- name: heavy_share_of_central_half.main.lz_128.ratio_25
  value: 0.5767605700991357
  stderr: 0.00031685332604413285
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_25
  value: 0.07676057009913573
  stderr: 0.00031685332604413285
- name: peak_area_fraction.main.lz_128.ratio_25
  value: 0.20083819379365825
  stderr: 0.001738096130728255
- name: transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 6.803017941932191
  stderr: 0.12738372788646524
- name: recollision_fraction.main.lz_128.ratio_25
  value: 0.1424433203125
  stderr: 0.00014543685249296555
- name: sampled_collisions.main.lz_128.ratio_25
  value: 76800000.0
  stderr: 0.0
- name: regime.main.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_128.ratio_25
  value: 0.7929954211273917
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_25
  value: 0.7611213287551186
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_25
  value: -0.289307505275788
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_25
  value: 1.5813496396489348
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: -0.9886488861112909
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_25
  value: -0.08471396591370811
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_1
  value: 3.1304801043140618
  stderr: 0.10566510425763627
  headline: true
- name: bulk_gamma.main.lz_256.ratio_1
  value: 2.3477141999072186
  stderr: 0.0942853414491255
- name: heavy_share_of_central_half.main.lz_256.ratio_1
  value: 0.5456326546645154
  stderr: 0.00014762267967944579
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_1
  value: 0.04563265466451538
  stderr: 0.00014762267967944579
- name: peak_area_fraction.main.lz_256.ratio_1
  value: 0.5484725237162078
  stderr: 0.01371041947767394
- name: transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: 2.26147356275466
  stderr: 0.059560139865070784
- name: recollision_fraction.main.lz_256.ratio_1
  value: 0.19472186848958334
  stderr: 0.0008726088902081218
- name: sampled_collisions.main.lz_256.ratio_1
  value: 153600000.0
  stderr: 0.0
- name: regime.main.lz_256.ratio_1
  value: 2.0
  stderr: 0.0
- name: stationary.main.lz_256.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_256.ratio_1
  value: -1.2027012655132925
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_1
  value: -1.3795401526590871
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_1
  value: -0.6985523056219585
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_1
  value: 1.2699968423790506
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: 0.3371399301598863
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_1
  value: -0.6680986197493457
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_256.ratio_1
  value: 24.62360663880931
  stderr: 0.0
- name: centre_gamma.main.lz_256.ratio_5
  value: 3.29386770757899
  stderr: 0.11106462150887383
  headline: true
- name: bulk_gamma.main.lz_256.ratio_5
  value: 2.6194622246850816
  stderr: 0.0892790793196067
- name: heavy_share_of_central_half.main.lz_256.ratio_5
  value: 0.5461087903501315
  stderr: 0.00015613437589577197
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_5
  value: 0.04610879035013149
  stderr: 0.00015613437589577197
- name: peak_area_fraction.main.lz_256.ratio_5
  value: 0.5226069578271584
  stderr: 0.010897864296470515
- name: transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: 2.347294214623386
  stderr: 0.0624314893535326
- name: recollision_fraction.main.lz_256.ratio_5
  value: 0.19502232421875
  stderr: 0.00070760700836527
- name: sampled_collisions.main.lz_256.ratio_5
  value: 153600000.0
  stderr: 0.0
- name: regime.main.lz_256.ratio_5
  value: 2.0
  stderr: 0.0
- name: stationary.main.lz_256.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_256.ratio_5
  value: 0.8724930860366924
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_5
  value: 1.2248277982098932
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_5
  value: 0.6213777793328872
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_5
  value: -0.3698157705883231
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: -1.4944870026307848
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_5
  value: -0.9281380768335157
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_25
  value: 2.996442359251269
  stderr: 0.10705333966487293
  headline: true
- name: bulk_gamma.main.lz_256.ratio_25
  value: 2.9882524260162215
  stderr: 0.20643863797625311
- name: heavy_share_of_central_half.main.lz_256.ratio_25
  value: 0.5524105352421316
  stderr: 0.0007227902603713162
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_25
  value: 0.05241053524213157
  stderr: 0.0007227902603713162
- name: peak_area_fraction.main.lz_256.ratio_25
  value: 0.3395547311051597
  stderr: 0.014081257108059837
- name: transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: 2.470666069807178
  stderr: 0.05330225776970545
- name: recollision_fraction.main.lz_256.ratio_25
  value: 0.20273459635416666
  stderr: 0.0011961030253965705
- name: sampled_collisions.main.lz_256.ratio_25
  value: 153600000.0
  stderr: 0.0
- name: regime.main.lz_256.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_256.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_256.ratio_25
  value: -1.3369892242793233
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_25
  value: -0.8828679449367643
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_25
  value: 0.6935286257672535
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_25
  value: -0.9081753953186318
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: -1.1559453039667018
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_25
  value: 0.5410834732231473
  stderr: 1.0
- name: centre_gamma_spread.main.lz_16.ratio_25_minus_ratio_1
  value: -0.30754790521074926
  stderr: 0.001551659575736689
- name: centre_gamma_spread.main.lz_32.ratio_25_minus_ratio_1
  value: -0.11081854480597053
  stderr: 0.0021720739369366503
- name: centre_gamma_spread.main.lz_64.ratio_25_minus_ratio_1
  value: -0.04653473785961959
  stderr: 0.002192398278141904
- name: centre_gamma_spread.main.lz_128.ratio_25_minus_ratio_1
  value: -0.019424915605753323
  stderr: 0.008595894689845252
- name: centre_gamma_spread.main.lz_256.ratio_25_minus_ratio_1
  value: -0.13403774506279298
  stderr: 0.1504178572882216
- name: spread_fit.main.points
  value: 5.0
  stderr: 0.0
- name: spread_fit.main.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.main.limit
  value: -0.013890871556084344
  stderr: 0.005326635380960991
  headline: true
- name: spread_fit.main.amplitude
  value: -24.507996605581468
  stderr: 4.738389804693887
- name: spread_fit.main.exponent
  value: 1.5957637075556652
  stderr: 0.07546631150844495
- name: spread_fit.main.chi2
  value: 1.016237052329214
  stderr: 0.0
- name: spread_fit.main.dof
  value: 2.0
  stderr: 0.0
- name: spread_fit.main.p_value
  value: 0.6016264590592637
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.limit
  value: 0.8816302365443747
  stderr: 0.004102290597045988
- name: centre_gamma_fit.main.ratio_1.amplitude
  value: 1.8658663959028075
  stderr: 2.589219591597971
- name: centre_gamma_fit.main.ratio_1.exponent
  value: 1.5046793504164042
  stderr: 0.5462322490743118
- name: centre_gamma_fit.main.ratio_1.chi2
  value: 668.0565497611719
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.p_value
  value: 8.577553187477507e-146
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.limit
  value: 0.8789308322718393
  stderr: 0.0030669098617375446
- name: centre_gamma_fit.main.ratio_5.amplitude
  value: -24.133240301706003
  stderr: 5.618249985860293
- name: centre_gamma_fit.main.ratio_5.exponent
  value: 1.8101163962366347
  stderr: 0.0899730025742685
- name: centre_gamma_fit.main.ratio_5.chi2
  value: 934.1990884911103
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.p_value
  value: 1.384348500526267e-203
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.limit
  value: 0.8524768679442651
  stderr: 0.0029866128075702572
- name: centre_gamma_fit.main.ratio_25.amplitude
  value: -45.87298893166644
  stderr: 7.876587049748414
- name: centre_gamma_fit.main.ratio_25.exponent
  value: 1.8802270974848105
  stderr: 0.06556505079924783
- name: centre_gamma_fit.main.ratio_25.chi2
  value: 562.8453137474775
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.p_value
  value: 6.021338426117215e-123
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_1
  value: 0.9782781658658024
  stderr: 0.0011966948551223628
- name: bulk_gamma.elastic.lz_16.ratio_1
  value: 0.9750658607852332
  stderr: 0.001263540603880837
- name: heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 0.5015784135244894
  stderr: 0.0002993276222518474
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_1
  value: 0.001578413524489397
  stderr: 0.0002993276222518474
- name: peak_area_fraction.elastic.lz_16.ratio_1
  value: 0.11313280061364976
  stderr: 0.00010061593138304074
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: 0.718279878508778
  stderr: 0.0029316379088128817
- name: recollision_fraction.elastic.lz_16.ratio_1
  value: 0.07767447916666667
  stderr: 0.00008816634094011454
- name: sampled_collisions.elastic.lz_16.ratio_1
  value: 9600000.0
  stderr: 0.0
- name: regime.elastic.lz_16.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_16.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_16.ratio_1
  value: -0.07062255442140727
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_1
  value: -0.45269563763968934
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: -0.6953989721218107
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_1
  value: -0.16758476812778655
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: 0.2620565690471023
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_1
  value: 1.5010833508898394
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_16.ratio_1
  value: 46.86263913967209
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_25
  value: 0.6969948924946975
  stderr: 0.0012839549275305894
- name: bulk_gamma.elastic.lz_16.ratio_25
  value: 0.6683548691628394
  stderr: 0.0010016631324497726
- name: heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: 0.5751360214643287
  stderr: 0.00028600440473452993
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_25
  value: 0.07513602146432874
  stderr: 0.00028600440473452993
- name: peak_area_fraction.elastic.lz_16.ratio_25
  value: 0.13067267485799458
  stderr: 0.00014446190437139808
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: 0.9445518219016299
  stderr: 0.004712235377646921
- name: recollision_fraction.elastic.lz_16.ratio_25
  value: 0.0834296875
  stderr: 0.00007873452504478438
- name: sampled_collisions.elastic.lz_16.ratio_25
  value: 9600000.0
  stderr: 0.0
- name: regime.elastic.lz_16.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_16.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_16.ratio_25
  value: -0.5148637168871876
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_25
  value: -0.14401059525389703
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: -1.308806817096002
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_25
  value: -0.18627642543399056
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: -0.14250863484670084
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_25
  value: 0.7797738525282439
  stderr: 1.0
- name: centre_gamma.elastic.lz_32.ratio_1
  value: 0.9936748991796918
  stderr: 0.0014842363847300422
- name: bulk_gamma.elastic.lz_32.ratio_1
  value: 0.9918613778621627
  stderr: 0.0007637226869245384
- name: heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: 0.5011896518695322
  stderr: 0.00030989759923042375
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_1
  value: 0.0011896518695322378
  stderr: 0.00030989759923042375
- name: peak_area_fraction.elastic.lz_32.ratio_1
  value: 0.11459800877227222
  stderr: 0.00011128381436072158
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: 0.6844614873112916
  stderr: 0.002632246475858254
- name: recollision_fraction.elastic.lz_32.ratio_1
  value: 0.08169145833333333
  stderr: 0.00005484598068429648
- name: sampled_collisions.elastic.lz_32.ratio_1
  value: 19200000.0
  stderr: 0.0
- name: regime.elastic.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_32.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_32.ratio_1
  value: 0.16442460204127393
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_1
  value: -0.5181679993720644
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: 0.12471961237583319
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_1
  value: 0.2046625466097808
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: -0.977353108394194
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_1
  value: 0.061151038048168425
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_32.ratio_1
  value: 47.272588863462424
  stderr: 0.0
- name: centre_gamma.elastic.lz_32.ratio_25
  value: 0.9268306054900949
  stderr: 0.0011946492543341786
- name: bulk_gamma.elastic.lz_32.ratio_25
  value: 0.901921884131354
  stderr: 0.0006612100861871833
- name: heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 0.5558174234283803
  stderr: 0.0003854036335231534
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_25
  value: 0.05581742342838025
  stderr: 0.0003854036335231534
- name: peak_area_fraction.elastic.lz_32.ratio_25
  value: 0.14805307257294434
  stderr: 0.00024880364107968816
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 0.8314648415299511
  stderr: 0.004986184364496642
- name: recollision_fraction.elastic.lz_32.ratio_25
  value: 0.08520796875
  stderr: 0.00010119660139535275
- name: sampled_collisions.elastic.lz_32.ratio_25
  value: 19200000.0
  stderr: 0.0
- name: regime.elastic.lz_32.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_32.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_32.ratio_25
  value: 0.3973535247244556
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_25
  value: 0.7367318007140651
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 1.2797439989228734
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_25
  value: -0.18631876509985099
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: -0.48341437480806215
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_25
  value: -0.26651640582072395
  stderr: 1.0
- name: centre_gamma.elastic.lz_64.ratio_1
  value: 1.0002363632773892
  stderr: 0.0009941309687715228
- name: bulk_gamma.elastic.lz_64.ratio_1
  value: 0.9998712604847372
  stderr: 0.00047817485929532445
- name: heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: 0.5021213692370317
  stderr: 0.0003931989197921836
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_1
  value: 0.002121369237031656
  stderr: 0.0003931989197921836
- name: peak_area_fraction.elastic.lz_64.ratio_1
  value: 0.11515638040235723
  stderr: 0.00013138346255090846
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: 0.6676282015172499
  stderr: 0.003174038893191584
- name: recollision_fraction.elastic.lz_64.ratio_1
  value: 0.08373932291666666
  stderr: 0.00003942693655484201
- name: sampled_collisions.elastic.lz_64.ratio_1
  value: 38400000.0
  stderr: 0.0
- name: regime.elastic.lz_64.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_64.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_64.ratio_1
  value: -2.008434272340509
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_1
  value: -0.3605318187928728
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: -0.899586913804345
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_1
  value: 1.0398098017408721
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: 0.1386993977242787
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_1
  value: 3.5886630268662976
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_64.ratio_1
  value: 40.71161747007655
  stderr: 0.0
- name: centre_gamma.elastic.lz_64.ratio_25
  value: 0.9964404486124286
  stderr: 0.0015956466093479547
- name: bulk_gamma.elastic.lz_64.ratio_25
  value: 0.9864252058836512
  stderr: 0.0008266890145275128
- name: heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: 0.5312702251377708
  stderr: 0.00035715808837067856
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_25
  value: 0.03127022513777078
  stderr: 0.00035715808837067856
- name: peak_area_fraction.elastic.lz_64.ratio_25
  value: 0.16138252069724687
  stderr: 0.00031020345134922763
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: 0.7137148278753448
  stderr: 0.00421509496696995
- name: recollision_fraction.elastic.lz_64.ratio_25
  value: 0.08609541666666666
  stderr: 0.00005860335569411628
- name: sampled_collisions.elastic.lz_64.ratio_25
  value: 38400000.0
  stderr: 0.0
- name: regime.elastic.lz_64.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_64.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_64.ratio_25
  value: 0.07173863626844047
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_25
  value: 1.0954267567773976
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: -0.42468679267999493
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_25
  value: 0.009030806264035124
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: -0.8947117459216223
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_25
  value: -0.1903316817971262
  stderr: 1.0
- name: centre_gamma.elastic.lz_128.ratio_1
  value: 1.0009653326395573
  stderr: 0.0009042811523911555
- name: bulk_gamma.elastic.lz_128.ratio_1
  value: 0.999347914675714
  stderr: 0.0005111670565014863
- name: heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: 0.5006839457542628
  stderr: 0.0006464399684083206
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_1
  value: 0.0006839457542627825
  stderr: 0.0006464399684083206
- name: peak_area_fraction.elastic.lz_128.ratio_1
  value: 0.11564516496355906
  stderr: 0.000144307649494314
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: 0.6612573314883312
  stderr: 0.003460743232870154
- name: recollision_fraction.elastic.lz_128.ratio_1
  value: 0.0847062109375
  stderr: 0.00003396585858779015
- name: sampled_collisions.elastic.lz_128.ratio_1
  value: 76800000.0
  stderr: 0.0
- name: regime.elastic.lz_128.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_128.ratio_1
  value: 0.5662782488550463
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_1
  value: -0.6410214631821656
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: -0.6613651087114572
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_1
  value: 0.5421363381095128
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: -0.02653793106826535
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_1
  value: -1.0551303958664615
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_128.ratio_1
  value: 44.23151773731084
  stderr: 0.0
- name: centre_gamma.elastic.lz_128.ratio_25
  value: 0.9989220207491303
  stderr: 0.0017564097656846628
- name: bulk_gamma.elastic.lz_128.ratio_25
  value: 0.9961651990356017
  stderr: 0.00041031903728585564
- name: heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: 0.5143688298362065
  stderr: 0.0005420392820970807
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_25
  value: 0.014368829836206465
  stderr: 0.0005420392820970807
- name: peak_area_fraction.elastic.lz_128.ratio_25
  value: 0.16834417996525067
  stderr: 0.00026706422416211174
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: 0.6720583664055116
  stderr: 0.00517911229491962
- name: recollision_fraction.elastic.lz_128.ratio_25
  value: 0.08610403645833334
  stderr: 0.000031835810575468416
- name: sampled_collisions.elastic.lz_128.ratio_25
  value: 76800000.0
  stderr: 0.0
- name: regime.elastic.lz_128.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_128.ratio_25
  value: -0.16436206519960486
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_25
  value: -1.9861020999521832
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: -0.7260033316934804
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_25
  value: -0.8462138251867671
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: 0.14194796963062212
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_25
  value: -0.8485159177754876
  stderr: 1.0
- name: centre_gamma_spread.elastic.lz_16.ratio_25_minus_ratio_1
  value: -0.2812832733711049
  stderr: 0.001755169174810911
- name: centre_gamma_spread.elastic.lz_32.ratio_25_minus_ratio_1
  value: -0.06684429368959688
  stderr: 0.0019052938058571741
- name: centre_gamma_spread.elastic.lz_64.ratio_25_minus_ratio_1
  value: -0.0037959146649605424
  stderr: 0.0018799958736641501
- name: centre_gamma_spread.elastic.lz_128.ratio_25_minus_ratio_1
  value: -0.0020433118904270575
  stderr: 0.0019755251624725837
- name: spread_fit.elastic.points
  value: 3.0
  stderr: 0.0
- name: spread_fit.elastic.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.elastic.limit
  value: 0.0020265860047384843
  stderr: 0.00235461248334058
- name: spread_fit.elastic.amplitude
  value: -81.12709432324998
  stderr: 13.072813288454892
- name: spread_fit.elastic.exponent
  value: 2.0404147994167086
  stderr: 0.05987916773877518
- name: spread_fit.elastic.chi2
  value: 5.999346475564059e-29
  stderr: 0.0
- name: spread_fit.elastic.dof
  value: 0.0
  stderr: 0.0
- name: spread_fit.elastic.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.limit
  value: 1.0019870081682025
  stderr: 0.0014802939767464653
- name: centre_gamma_fit.elastic.ratio_1.amplitude
  value: -1.5693030676627577
  stderr: 1.606674819298431
- name: centre_gamma_fit.elastic.ratio_1.exponent
  value: 1.5121387419354768
  stderr: 0.3823182586509514
- name: centre_gamma_fit.elastic.ratio_1.chi2
  value: 1.7311825461319332e-27
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.dof
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.limit
  value: 1.0104393265079048
  stderr: 0.0018082344216989673
- name: centre_gamma_fit.elastic.ratio_25.amplitude
  value: -67.17843993209766
  stderr: 6.510334831778106
- name: centre_gamma_fit.elastic.ratio_25.exponent
  value: 1.9356627607567976
  stderr: 0.03634419824076479
- name: centre_gamma_fit.elastic.ratio_25.chi2
  value: 34.90588439882815
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.p_value
  value: 3.460334895313006e-9
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_32.ratio_1
  value: 0.9998060366378416
  stderr: 0.001699019688741845
- name: bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: 0.999950384559607
  stderr: 0.001035380015585782
- name: heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: 0.5001172234829618
  stderr: 0.000320233092738874
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_32.ratio_1
  value: 0.00011722348296183682
  stderr: 0.000320233092738874
- name: peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.1056615417471252
  stderr: 0.00011704027899366105
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: 0.6578801535149104
  stderr: 0.002793985364582825
- name: recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.08288421875
  stderr: 0.00006628530107497088
- name: sampled_collisions.elastic_maxwell.lz_32.ratio_1
  value: 19200000.0
  stderr: 0.0
- name: regime.elastic_maxwell.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic_maxwell.lz_32.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic_maxwell.lz_32.ratio_1
  value: -0.23563052603038076
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: 0.10746828117592969
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: -0.016405812669650334
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: 2.9127407452518193
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: -1.1662857322343045
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.25693276842267326
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_32.ratio_1
  value: 1.5853380391486287
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_128.ratio_1
  value: 1.0029351203209418
  stderr: 0.0017123943786023577
- name: bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: 1.0006780223706173
  stderr: 0.0005090460646110182
- name: heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: 0.49999326539407024
  stderr: 0.000858382854613725
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_128.ratio_1
  value: -6.734605929759052e-6
  stderr: 0.000858382854613725
- name: peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.10348602690910158
  stderr: 0.00011783987692872459
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: 0.6525045507463092
  stderr: 0.0036958687216905673
- name: recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.08503252604166667
  stderr: 0.000035041233539361446
- name: sampled_collisions.elastic_maxwell.lz_128.ratio_1
  value: 76800000.0
  stderr: 0.0
- name: regime.elastic_maxwell.lz_128.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic_maxwell.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic_maxwell.lz_128.ratio_1
  value: -1.1546513584071671
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: -0.21556181338519775
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: -0.22310605857373203
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: -0.06238859099221464
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: 1.1853829465480017
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: -1.4251799505221572
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_128.ratio_1
  value: 3.8737352178106073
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
  value: 1.05661193959821
  stderr: 0.009974157808080418
- name: bulk_gamma.lx_24.lz_128.ratio_1
  value: 1.2291450241955264
  stderr: 0.009941211028176944
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: 0.5720602191040568
  stderr: 0.00034123786036941757
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_1
  value: 0.0720602191040568
  stderr: 0.00034123786036941757
- name: peak_area_fraction.lx_24.lz_128.ratio_1
  value: 0.3120486687007649
  stderr: 0.003100469996228501
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: 0.9923367762127506
  stderr: 0.006626020240442287
- name: recollision_fraction.lx_24.lz_128.ratio_1
  value: 0.14706296875
  stderr: 0.00014418238050099212
- name: sampled_collisions.lx_24.lz_128.ratio_1
  value: 38400000.0
  stderr: 0.0
- name: regime.lx_24.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationary.lx_24.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.lx_24.lz_128.ratio_1
  value: 0.9534002285980042
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_1
  value: 0.9775072347409746
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: 0.41704535340963833
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_1
  value: -0.7192979745123915
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: 0.7131252209112334
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_1
  value: 0.5502453765282941
  stderr: 1.0
- name: equipartition_max_abs_z.lx_24.lz_128.ratio_1
  value: 47.1234085754941
  stderr: 0.0
- name: centre_gamma.lx_24.lz_128.ratio_25
  value: 0.9717765643130536
  stderr: 0.015896124717452397
- name: bulk_gamma.lx_24.lz_128.ratio_25
  value: 1.122632145010501
  stderr: 0.014456987673148123
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: 0.583943698032484
  stderr: 0.0004936877989053632
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_25
  value: 0.08394369803248403
  stderr: 0.0004936877989053632
- name: peak_area_fraction.lx_24.lz_128.ratio_25
  value: 0.17598933162005886
  stderr: 0.0020670879009312628
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: 0.9634471901637555
  stderr: 0.009299297813913148
- name: recollision_fraction.lx_24.lz_128.ratio_25
  value: 0.14498309895833333
  stderr: 0.0003558335975489155
- name: sampled_collisions.lx_24.lz_128.ratio_25
  value: 38400000.0
  stderr: 0.0
- name: regime.lx_24.lz_128.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.lx_24.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.lx_24.lz_128.ratio_25
  value: -0.6088763075036855
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_25
  value: -0.5548351142522165
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: -1.5331026283168425
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_25
  value: 0.796011477352289
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: -0.03921326290729838
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_25
  value: 0.09860080609224406
  stderr: 1.0
- name: centre_gamma_spread.lx_24.lz_128.ratio_25_minus_ratio_1
  value: -0.0848353752851565
  stderr: 0.01876620912739951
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
  value: 1.0017768902333097
  stderr: 0.0042274281004138475
- name: bulk_gamma.lx_96.lz_128.ratio_1
  value: 1.0852863222014268
  stderr: 0.0025074534917460412
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: 0.5582185232707321
  stderr: 0.00028143366070154023
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_1
  value: 0.05821852327073207
  stderr: 0.00028143366070154023
- name: peak_area_fraction.lx_96.lz_128.ratio_1
  value: 0.35535512080596426
  stderr: 0.0014093588949338142
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: 28.36413291183776
  stderr: 0.7509457253134515
- name: recollision_fraction.lx_96.lz_128.ratio_1
  value: 0.1563568359375
  stderr: 0.00019787350449378818
- name: sampled_collisions.lx_96.lz_128.ratio_1
  value: 153600000.0
  stderr: 0.0
- name: regime.lx_96.lz_128.ratio_1
  value: 2.0
  stderr: 0.0
- name: stationary.lx_96.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.lx_96.lz_128.ratio_1
  value: 0.04732929691923958
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_1
  value: -0.29566698694337634
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: 0.2501249224996468
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_1
  value: -0.7112931779615059
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: -1.3895866355123845
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_1
  value: -1.3473053401030486
  stderr: 1.0
- name: equipartition_max_abs_z.lx_96.lz_128.ratio_1
  value: 45.8464772464825
  stderr: 0.0
- name: centre_gamma.lx_96.lz_128.ratio_25
  value: 0.9822059097366631
  stderr: 0.003831045085593293
- name: bulk_gamma.lx_96.lz_128.ratio_25
  value: 1.0273523428421496
  stderr: 0.002444902734232449
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: 0.5704633458686172
  stderr: 0.0002492272841235521
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_25
  value: 0.07046334586861724
  stderr: 0.0002492272841235521
- name: peak_area_fraction.lx_96.lz_128.ratio_25
  value: 0.2353241694462448
  stderr: 0.0015460717417872813
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: 44.043597853258305
  stderr: 0.937376110388064
- name: recollision_fraction.lx_96.lz_128.ratio_25
  value: 0.14850083333333333
  stderr: 0.00021799115982304275
- name: sampled_collisions.lx_96.lz_128.ratio_25
  value: 153600000.0
  stderr: 0.0
- name: regime.lx_96.lz_128.ratio_25
  value: 2.0
  stderr: 0.0
- name: stationary.lx_96.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.lx_96.lz_128.ratio_25
  value: 0.13496517723824444
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_25
  value: 0.7312976245232168
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: -0.27353583035306794
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_25
  value: 0.8226215384360778
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: -2.204979389505629
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_25
  value: -1.7440220936211963
  stderr: 1.0
- name: centre_gamma_spread.lx_96.lz_128.ratio_25_minus_ratio_1
  value: -0.01957098049664663
  stderr: 0.005705090252749482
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
  value: 0.9107147274735332
  stderr: 0.0014879985647657129
- name: bulk_gamma.maxwell.lz_32.ratio_1
  value: 0.9212235066662728
  stderr: 0.0008230022129076921
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: 0.5243968736655088
  stderr: 0.0002809635233900099
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_1
  value: 0.0243968736655088
  stderr: 0.0002809635233900099
- name: peak_area_fraction.maxwell.lz_32.ratio_1
  value: 0.12577080442615
  stderr: 0.00014024558666334325
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: 0.8826979681545865
  stderr: 0.0058458131105964635
- name: recollision_fraction.maxwell.lz_32.ratio_1
  value: 0.0886734375
  stderr: 0.00006193344485361028
- name: sampled_collisions.maxwell.lz_32.ratio_1
  value: 19200000.0
  stderr: 0.0
- name: regime.maxwell.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.maxwell.lz_32.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.maxwell.lz_32.ratio_1
  value: -0.20811860622348757
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_1
  value: 0.2499142197550464
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: 0.557495205847801
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_1
  value: -1.1717939017823364
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: -0.014044263600729875
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_1
  value: 1.5942380385991706
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_32.ratio_1
  value: 69.98555914904388
  stderr: 0.0
- name: centre_gamma.maxwell.lz_32.ratio_25
  value: 0.7894816837413574
  stderr: 0.0014383698527627728
- name: bulk_gamma.maxwell.lz_32.ratio_25
  value: 0.7558864948268882
  stderr: 0.0007469989103644494
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: 0.5668482417283757
  stderr: 0.0002807150503083768
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_25
  value: 0.06684824172837567
  stderr: 0.0002807150503083768
- name: peak_area_fraction.maxwell.lz_32.ratio_25
  value: 0.11807563818173779
  stderr: 0.0002417639487110209
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: 1.172752098933026
  stderr: 0.006449295941274734
- name: recollision_fraction.maxwell.lz_32.ratio_25
  value: 0.09036130208333333
  stderr: 0.00006238985520193211
- name: sampled_collisions.maxwell.lz_32.ratio_25
  value: 19200000.0
  stderr: 0.0
- name: regime.maxwell.lz_32.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.maxwell.lz_32.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.maxwell.lz_32.ratio_25
  value: 0.023361694463178626
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_25
  value: -1.2373044079310205
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: 0.7460806340148783
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_25
  value: 0.3788550627650067
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: 0.20114706369753518
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_25
  value: -0.6121052976636749
  stderr: 1.0
- name: centre_gamma.maxwell.lz_128.ratio_1
  value: 0.9355100538613077
  stderr: 0.0036020266915890585
- name: bulk_gamma.maxwell.lz_128.ratio_1
  value: 1.0735477507202438
  stderr: 0.0028406643538598604
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: 0.5602888285457757
  stderr: 0.0001821559094640518
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_1
  value: 0.06028882854577566
  stderr: 0.0001821559094640518
- name: peak_area_fraction.maxwell.lz_128.ratio_1
  value: 0.3688803970508558
  stderr: 0.0015887239716466934
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: 5.449408547814066
  stderr: 0.0908101519474152
- name: recollision_fraction.maxwell.lz_128.ratio_1
  value: 0.15191606770833332
  stderr: 0.0001269988845593764
- name: sampled_collisions.maxwell.lz_128.ratio_1
  value: 76800000.0
  stderr: 0.0
- name: regime.maxwell.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationary.maxwell.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.maxwell.lz_128.ratio_1
  value: -0.30087088923062005
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_1
  value: -0.307516301689534
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: 0.4225868237917882
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_1
  value: 0.4829583687187998
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: -0.7615543478353782
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_1
  value: -0.08506283504451224
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_128.ratio_1
  value: 46.75782963790143
  stderr: 0.0
- name: centre_gamma.maxwell.lz_128.ratio_25
  value: 0.9355377150358057
  stderr: 0.004848168691538886
- name: bulk_gamma.maxwell.lz_128.ratio_25
  value: 1.0508457207677273
  stderr: 0.00655153184671135
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: 0.5757176685536154
  stderr: 0.00039196118300878285
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_25
  value: 0.07571766855361539
  stderr: 0.00039196118300878285
- name: peak_area_fraction.maxwell.lz_128.ratio_25
  value: 0.20790091214099718
  stderr: 0.0016818028532173204
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: 7.097500832870059
  stderr: 0.08892152428474696
- name: recollision_fraction.maxwell.lz_128.ratio_25
  value: 0.14304938802083333
  stderr: 0.00013217370132639805
- name: sampled_collisions.maxwell.lz_128.ratio_25
  value: 76800000.0
  stderr: 0.0
- name: regime.maxwell.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationary.maxwell.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.maxwell.lz_128.ratio_25
  value: 1.9311088073415024
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_25
  value: 1.0570404087035106
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: 0.9463141665110121
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_25
  value: 1.504655176110598
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: 0.5214326320060847
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_25
  value: -0.19288904600634818
  stderr: 1.0
- name: centre_gamma_spread.maxwell.lz_32.ratio_25_minus_ratio_1
  value: -0.1212330437321758
  stderr: 0.0020695525028569875
- name: centre_gamma_spread.maxwell.lz_128.ratio_25_minus_ratio_1
  value: 0.000027661174498039287
  stderr: 0.00603981257561341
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
