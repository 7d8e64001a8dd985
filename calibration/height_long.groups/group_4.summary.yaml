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
  value: 0.9098476492460028
  stderr: 0.0014437487589604072
  headline: true
- name: bulk_gamma.main.lz_16.ratio_1
  value: 0.9102917691533471
  stderr: 0.0011996761080844966
- name: heavy_share_of_central_half.main.lz_16.ratio_1
  value: 0.508727905138452
  stderr: 0.00023909991737110792
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_1
  value: 0.008727905138452008
  stderr: 0.00023909991737110792
- name: peak_area_fraction.main.lz_16.ratio_1
  value: 0.10749752307599005
  stderr: 0.00007816423262604238
- name: transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: 0.8327092017462623
  stderr: 0.0032041849198691315
- name: recollision_fraction.main.lz_16.ratio_1
  value: 0.08075364583333333
  stderr: 0.00008156572826022195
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
  value: 0.6681785672328289
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_1
  value: 0.03076242785212776
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_1
  value: 0.8409396279891406
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_1
  value: -1.0083719377741507
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: 0.7166663034523146
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_1
  value: 1.1194167073038757
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_16.ratio_1
  value: 72.24326714510961
  stderr: 0.0
- name: centre_gamma.main.lz_16.ratio_5
  value: 0.7185477333353739
  stderr: 0.0009654776375339028
  headline: true
- name: bulk_gamma.main.lz_16.ratio_5
  value: 0.7014461657553018
  stderr: 0.0006094589136827488
- name: heavy_share_of_central_half.main.lz_16.ratio_5
  value: 0.537761020720659
  stderr: 0.00018329807913672366
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_5
  value: 0.03776102072065901
  stderr: 0.00018329807913672366
- name: peak_area_fraction.main.lz_16.ratio_5
  value: 0.11098854896351817
  stderr: 0.00009096592668467391
- name: transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: 0.9790056648034323
  stderr: 0.005219862835202418
- name: recollision_fraction.main.lz_16.ratio_5
  value: 0.084120625
  stderr: 0.00011206147814596798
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
  value: -1.2773947284584657
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_5
  value: -0.9542203707945165
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_5
  value: -2.1501092554952783
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_5
  value: 0.037004367675287725
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: -0.007134612578737249
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_5
  value: 0.35065626497130326
  stderr: 1.0
- name: centre_gamma.main.lz_16.ratio_25
  value: 0.6050730817441743
  stderr: 0.0010100100719919727
  headline: true
- name: bulk_gamma.main.lz_16.ratio_25
  value: 0.579966938524544
  stderr: 0.0007450656528908061
- name: heavy_share_of_central_half.main.lz_16.ratio_25
  value: 0.5721219357499869
  stderr: 0.00022701588973018477
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_25
  value: 0.07212193574998693
  stderr: 0.00022701588973018477
- name: peak_area_fraction.main.lz_16.ratio_25
  value: 0.12537719303231637
  stderr: 0.00012703692695999403
- name: transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: 1.144073163233277
  stderr: 0.006779092234856218
- name: recollision_fraction.main.lz_16.ratio_25
  value: 0.08669895833333334
  stderr: 0.00010690369443690548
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
  value: -0.8840594987445662
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_25
  value: -1.490640002439038
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_25
  value: -0.42832653267485443
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_25
  value: 0.300933181614843
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: 1.2503409205207439
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_25
  value: -0.0061498216623419606
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_1
  value: 0.8989792211373435
  stderr: 0.001279725583520876
  headline: true
- name: bulk_gamma.main.lz_32.ratio_1
  value: 0.9065885313030884
  stderr: 0.0008287420954887079
- name: heavy_share_of_central_half.main.lz_32.ratio_1
  value: 0.525022115313976
  stderr: 0.00030284451036294155
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_1
  value: 0.025022115313976023
  stderr: 0.00030284451036294155
- name: peak_area_fraction.main.lz_32.ratio_1
  value: 0.12007680376471191
  stderr: 0.00011951959697186818
- name: transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 0.9141492904636104
  stderr: 0.0050518313487566855
- name: recollision_fraction.main.lz_32.ratio_1
  value: 0.08686322916666667
  stderr: 0.00008860067886387152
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
  value: -0.7411389988011265
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_1
  value: -0.07979125055636102
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_1
  value: -1.5511286395204853
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_1
  value: 0.2805443205860754
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: -0.2891293738908219
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_1
  value: 0.48678448417727843
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_32.ratio_1
  value: 83.18384681927077
  stderr: 0.0
- name: centre_gamma.main.lz_32.ratio_5
  value: 0.8355270450279743
  stderr: 0.0012728133954013285
  headline: true
- name: bulk_gamma.main.lz_32.ratio_5
  value: 0.8206559848982835
  stderr: 0.0008251883905817068
- name: heavy_share_of_central_half.main.lz_32.ratio_5
  value: 0.5428509850020814
  stderr: 0.00021892621005920303
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_5
  value: 0.0428509850020814
  stderr: 0.00021892621005920303
- name: peak_area_fraction.main.lz_32.ratio_5
  value: 0.11378919064607423
  stderr: 0.00015937683210844674
- name: transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 1.0706345660264738
  stderr: 0.0049052482507334905
- name: recollision_fraction.main.lz_32.ratio_5
  value: 0.08819046875
  stderr: 0.00005947158171864992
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
  value: 1.8907816928073884
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_5
  value: 0.9282326157076835
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_5
  value: 0.24790383971809618
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_5
  value: 0.9858683462942277
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 0.5730372161633198
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_5
  value: 1.926659146658657
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_25
  value: 0.7878843772298822
  stderr: 0.0008662235757947414
  headline: true
- name: bulk_gamma.main.lz_32.ratio_25
  value: 0.7597651039662457
  stderr: 0.0004821223225869971
- name: heavy_share_of_central_half.main.lz_32.ratio_25
  value: 0.5645423366870704
  stderr: 0.00015521989935025438
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_25
  value: 0.06454233668707043
  stderr: 0.00015521989935025438
- name: peak_area_fraction.main.lz_32.ratio_25
  value: 0.12427021952539849
  stderr: 0.000177979566120992
- name: transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: 1.218236821251692
  stderr: 0.006722286852756371
- name: recollision_fraction.main.lz_32.ratio_25
  value: 0.08941067708333333
  stderr: 0.00007571905380092216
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
  value: 1.598522453105255
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_25
  value: 0.8397043616278993
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_25
  value: -0.7348178540139405
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_25
  value: -0.6888237069715193
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: 0.4009527405946483
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_25
  value: 0.5193448108919436
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_1
  value: 0.8746657901208197
  stderr: 0.0012799950556266315
  headline: true
- name: bulk_gamma.main.lz_64.ratio_1
  value: 0.9174347616502699
  stderr: 0.0008639782170997792
- name: heavy_share_of_central_half.main.lz_64.ratio_1
  value: 0.5559282095111224
  stderr: 0.0003284507791780399
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_1
  value: 0.05592820951112243
  stderr: 0.0003284507791780399
- name: peak_area_fraction.main.lz_64.ratio_1
  value: 0.17414688794973882
  stderr: 0.00019857468085662967
- name: transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: 1.6850750327571082
  stderr: 0.011109993772812974
- name: recollision_fraction.main.lz_64.ratio_1
  value: 0.10042307291666666
  stderr: 0.00006691147407684704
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
  value: -0.35966509858845924
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_1
  value: -0.7595088704934089
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_1
  value: -0.9001304803888935
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_1
  value: 1.8727605295287393
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: 0.7632372073687366
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_1
  value: 0.06967647541107717
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_64.ratio_1
  value: 110.11486329189287
  stderr: 0.0
- name: centre_gamma.main.lz_64.ratio_5
  value: 0.852643575877921
  stderr: 0.0012286519163874755
  headline: true
- name: bulk_gamma.main.lz_64.ratio_5
  value: 0.8698858459405737
  stderr: 0.0006402601585615001
- name: heavy_share_of_central_half.main.lz_64.ratio_5
  value: 0.5636923229055212
  stderr: 0.00032755351321198605
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_5
  value: 0.06369232290552118
  stderr: 0.00032755351321198605
- name: peak_area_fraction.main.lz_64.ratio_5
  value: 0.16124671856866893
  stderr: 0.00016675968492998168
- name: transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: 1.743136938959522
  stderr: 0.018941732013959604
- name: recollision_fraction.main.lz_64.ratio_5
  value: 0.09910419270833333
  stderr: 0.00006843123141371951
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
  value: 0.47804260479376576
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_5
  value: 0.5111439530739093
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_5
  value: 0.21855982724412984
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_5
  value: -1.9827671906821804
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: -0.2294123338227487
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_5
  value: -0.39338857031795604
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_25
  value: 0.8248031972779264
  stderr: 0.0017706152772993399
  headline: true
- name: bulk_gamma.main.lz_64.ratio_25
  value: 0.8197854254299309
  stderr: 0.0008844241468689609
- name: heavy_share_of_central_half.main.lz_64.ratio_25
  value: 0.5739975447495265
  stderr: 0.0002231259656268067
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_25
  value: 0.07399754474952647
  stderr: 0.0002231259656268067
- name: peak_area_fraction.main.lz_64.ratio_25
  value: 0.13564832306412425
  stderr: 0.00014348661496765098
- name: transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 1.6737097121237785
  stderr: 0.014099649848770312
- name: recollision_fraction.main.lz_64.ratio_25
  value: 0.09563057291666667
  stderr: 0.00006261703018842442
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
  value: 0.569323070769442
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_25
  value: 1.2600305899373687
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_25
  value: 0.297724967218394
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_25
  value: 0.39636101511463007
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 1.9954561358918335
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_25
  value: -0.6524954105681586
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_1
  value: 0.9573653250043566
  stderr: 0.005275776150317609
  headline: true
- name: bulk_gamma.main.lz_128.ratio_1
  value: 1.0901174878549542
  stderr: 0.004673399665832764
- name: heavy_share_of_central_half.main.lz_128.ratio_1
  value: 0.5635914133036355
  stderr: 0.000292303327115176
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_1
  value: 0.06359141330363549
  stderr: 0.000292303327115176
- name: peak_area_fraction.main.lz_128.ratio_1
  value: 0.35038900580423
  stderr: 0.00127923030850146
- name: transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 5.521073167175524
  stderr: 0.07320138050685496
- name: recollision_fraction.main.lz_128.ratio_1
  value: 0.14971779947916666
  stderr: 0.00010331385444617724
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
  value: -1.0487688852719228
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_1
  value: -1.046407677494346
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_1
  value: -1.2658203267815686
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_1
  value: 0.262727734588917
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 1.5399477303284799
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_1
  value: -0.7080640331444479
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_128.ratio_1
  value: 44.35455305250149
  stderr: 0.0
- name: centre_gamma.main.lz_128.ratio_5
  value: 0.9765993021277275
  stderr: 0.00418697093475738
  headline: true
- name: bulk_gamma.main.lz_128.ratio_5
  value: 1.0930357191634397
  stderr: 0.004541172732528686
- name: heavy_share_of_central_half.main.lz_128.ratio_5
  value: 0.5677082287503417
  stderr: 0.0002266256109348235
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_5
  value: 0.06770822875034166
  stderr: 0.0002266256109348235
- name: peak_area_fraction.main.lz_128.ratio_5
  value: 0.3135943056924495
  stderr: 0.002437061653190746
- name: transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: 6.0805485587600385
  stderr: 0.11580394229607195
- name: recollision_fraction.main.lz_128.ratio_5
  value: 0.14865403645833333
  stderr: 0.00009824788998203998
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
  value: 1.8981528055586354
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_5
  value: 1.448183857704502
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_5
  value: 0.24359518684507322
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_5
  value: -0.6496906026732185
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: -1.8816622414827755
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_5
  value: -0.3641869327186586
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_25
  value: 0.9404512527633073
  stderr: 0.00659715852224811
  headline: true
- name: bulk_gamma.main.lz_128.ratio_25
  value: 1.0569343824324098
  stderr: 0.005698935816199478
- name: heavy_share_of_central_half.main.lz_128.ratio_25
  value: 0.5770561879569812
  stderr: 0.0003071074174577149
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_25
  value: 0.07705618795698121
  stderr: 0.0003071074174577149
- name: peak_area_fraction.main.lz_128.ratio_25
  value: 0.20399262253546813
  stderr: 0.0018126593064426294
- name: transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 6.846702310371235
  stderr: 0.09406408644326156
- name: recollision_fraction.main.lz_128.ratio_25
  value: 0.14243208333333332
  stderr: 0.0001675926155728831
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
  value: -1.2148072018700318
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_25
  value: -1.149449378986389
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_25
  value: -1.5370588546543087
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_25
  value: -0.758926011641814
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 1.2557563790913704
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_25
  value: 0.07587404610298962
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_1
  value: 3.3951454314749308
  stderr: 0.10611420931220393
  headline: true
- name: bulk_gamma.main.lz_256.ratio_1
  value: 2.6956132013334217
  stderr: 0.09069002998655602
- name: heavy_share_of_central_half.main.lz_256.ratio_1
  value: 0.5461463267309326
  stderr: 0.00021121835256397278
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_1
  value: 0.04614632673093255
  stderr: 0.00021121835256397278
- name: peak_area_fraction.main.lz_256.ratio_1
  value: 0.5084897076222674
  stderr: 0.014964920543794403
- name: transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: 2.3673832019850454
  stderr: 0.06434223563981728
- name: recollision_fraction.main.lz_256.ratio_1
  value: 0.19591240885416666
  stderr: 0.0009098527593610935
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
  value: 0.5411611038082946
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_1
  value: 0.40286485145488615
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_1
  value: 0.990310453165051
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_1
  value: -1.300627663817063
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: -0.32870044078649047
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_1
  value: 0.10071449594240008
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_256.ratio_1
  value: 29.800728688530416
  stderr: 0.0
- name: centre_gamma.main.lz_256.ratio_5
  value: 3.334893337143587
  stderr: 0.12168852309526587
  headline: true
- name: bulk_gamma.main.lz_256.ratio_5
  value: 2.725833705135884
  stderr: 0.12284809428822027
- name: heavy_share_of_central_half.main.lz_256.ratio_5
  value: 0.546409648653586
  stderr: 0.000226491466093321
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_5
  value: 0.04640964865358599
  stderr: 0.000226491466093321
- name: peak_area_fraction.main.lz_256.ratio_5
  value: 0.5079869268538444
  stderr: 0.015653557280441776
- name: transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: 2.3061308985209967
  stderr: 0.07153691365782228
- name: recollision_fraction.main.lz_256.ratio_5
  value: 0.1951809765625
  stderr: 0.0006076869916382986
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
  value: -0.9445249084948001
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_5
  value: -0.7729413515453102
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_5
  value: -0.05883711935562288
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_5
  value: 0.6374482514135652
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: 0.48871655669871394
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_5
  value: 1.0487368734560514
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_25
  value: 2.957529001357782
  stderr: 0.1599465282273835
  headline: true
- name: bulk_gamma.main.lz_256.ratio_25
  value: 3.093029749355656
  stderr: 0.1410190719360107
- name: heavy_share_of_central_half.main.lz_256.ratio_25
  value: 0.5507978351555157
  stderr: 0.0004985669034399071
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_25
  value: 0.050797835155515725
  stderr: 0.0004985669034399071
- name: peak_area_fraction.main.lz_256.ratio_25
  value: 0.3694502759132985
  stderr: 0.01127789971530477
- name: transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: 2.573785680907079
  stderr: 0.05750096552532574
- name: recollision_fraction.main.lz_256.ratio_25
  value: 0.20149267578125
  stderr: 0.0011488553459559649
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
  value: -0.08584241365308576
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_25
  value: -0.7600697300791355
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_25
  value: 0.2105228048887472
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_25
  value: 0.017145292558143396
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: -0.35475708943044704
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_25
  value: 0.28680003104713064
  stderr: 1.0
- name: centre_gamma_spread.main.lz_16.ratio_25_minus_ratio_1
  value: -0.3047745675018285
  stderr: 0.0017619678840787496
- name: centre_gamma_spread.main.lz_32.ratio_25_minus_ratio_1
  value: -0.11109484390746127
  stderr: 0.0015453287198458697
- name: centre_gamma_spread.main.lz_64.ratio_25_minus_ratio_1
  value: -0.049862592842893294
  stderr: 0.002184826263718569
- name: centre_gamma_spread.main.lz_128.ratio_25_minus_ratio_1
  value: -0.01691407224104924
  stderr: 0.008447266691417465
- name: centre_gamma_spread.main.lz_256.ratio_25_minus_ratio_1
  value: -0.4376164301171488
  stderr: 0.19194561029090354
- name: spread_fit.main.points
  value: 5.0
  stderr: 0.0
- name: spread_fit.main.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.main.limit
  value: -0.018674235163154224
  stderr: 0.0048186593251817456
  headline: true
- name: spread_fit.main.amplitude
  value: -25.96000488260534
  stderr: 4.326922061174624
- name: spread_fit.main.exponent
  value: 1.6259649285412374
  stderr: 0.06525929026924993
- name: spread_fit.main.chi2
  value: 6.853217419706036
  stderr: 0.0
- name: spread_fit.main.dof
  value: 2.0
  stderr: 0.0
- name: spread_fit.main.p_value
  value: 0.03249696073540494
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.limit
  value: 0.8768115092668809
  stderr: 0.005576728881569695
- name: centre_gamma_fit.main.ratio_1.amplitude
  value: 0.7132320682095513
  stderr: 0.6096247096269359
- name: centre_gamma_fit.main.ratio_1.exponent
  value: 1.0923954746193367
  stderr: 0.3591179728771417
- name: centre_gamma_fit.main.ratio_1.chi2
  value: 856.2133833643857
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.p_value
  value: 1.1902169657923783e-186
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.limit
  value: 0.8903905651520904
  stderr: 0.00337056489295277
- name: centre_gamma_fit.main.ratio_5.amplitude
  value: -9.41372314341397
  stderr: 1.6731048845494827
- name: centre_gamma_fit.main.ratio_5.exponent
  value: 1.4454043649695636
  stderr: 0.07033757208957743
- name: centre_gamma_fit.main.ratio_5.chi2
  value: 1098.3479466677277
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.p_value
  value: 3.1388732304453774e-239
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.limit
  value: 0.8531496640252832
  stderr: 0.0031471234850437737
- name: centre_gamma_fit.main.ratio_25.amplitude
  value: -48.524664962949366
  stderr: 7.28495972151835
- name: centre_gamma_fit.main.ratio_25.exponent
  value: 1.903184876122
  stderr: 0.05822473152058916
- name: centre_gamma_fit.main.ratio_25.chi2
  value: 405.3650910767524
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.p_value
  value: 9.464308639490521e-89
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_1
  value: 0.9755644523771134
  stderr: 0.0013947267120580785
- name: bulk_gamma.elastic.lz_16.ratio_1
  value: 0.9740186857744563
  stderr: 0.0011554127633690155
- name: heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 0.5018382071922597
  stderr: 0.00013769608265517101
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_1
  value: 0.0018382071922596888
  stderr: 0.00013769608265517101
- name: peak_area_fraction.elastic.lz_16.ratio_1
  value: 0.11313880312808308
  stderr: 0.00007473519944624555
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: 0.7140599397241466
  stderr: 0.002285219096652008
- name: recollision_fraction.elastic.lz_16.ratio_1
  value: 0.077775
  stderr: 0.00008135541594573593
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
  value: -0.015782368920011825
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_1
  value: -1.3778300954325804
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: -1.5961511245429902
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_1
  value: 0.7300818046810605
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: -1.1417049367047616
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_1
  value: 1.2157976323059878
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_16.ratio_1
  value: 35.093273382997644
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_25
  value: 0.6965918998518215
  stderr: 0.0011247650556259934
- name: bulk_gamma.elastic.lz_16.ratio_25
  value: 0.6681791803636008
  stderr: 0.0008233884079261159
- name: heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: 0.5751090901596436
  stderr: 0.0002768774906748049
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_25
  value: 0.07510909015964362
  stderr: 0.0002768774906748049
- name: peak_area_fraction.elastic.lz_16.ratio_25
  value: 0.13046622604396457
  stderr: 0.00011943488522099995
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: 0.9444687456412253
  stderr: 0.004816599367174888
- name: recollision_fraction.elastic.lz_16.ratio_25
  value: 0.08335791666666667
  stderr: 0.00010342082989202685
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
  value: 1.7483164804150115
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_25
  value: 1.9132415302924561
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: 0.24581171441027683
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_25
  value: 0.03980004758310064
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: 0.9154519843752962
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_25
  value: -1.449150139069376
  stderr: 1.0
- name: centre_gamma.elastic.lz_32.ratio_1
  value: 0.9932854034376117
  stderr: 0.0013077852557349882
- name: bulk_gamma.elastic.lz_32.ratio_1
  value: 0.9908475623157752
  stderr: 0.0010943110014726906
- name: heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: 0.5013548863020081
  stderr: 0.00031452733137574075
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_1
  value: 0.0013548863020080848
  stderr: 0.00031452733137574075
- name: peak_area_fraction.elastic.lz_32.ratio_1
  value: 0.11449231027873115
  stderr: 0.00010192714936108959
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: 0.6864061702495846
  stderr: 0.0024213399431776924
- name: recollision_fraction.elastic.lz_32.ratio_1
  value: 0.08163822916666667
  stderr: 0.00007353581873979157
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
  value: 0.689894299989987
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_1
  value: -0.5659849057094748
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: -0.020342573244110866
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_1
  value: -0.07980849672946513
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: 1.2987161832512246
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_1
  value: 1.3306225194073136
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_32.ratio_1
  value: 37.9978909044781
  stderr: 0.0
- name: centre_gamma.elastic.lz_32.ratio_25
  value: 0.9244487499424333
  stderr: 0.0013101436849764687
- name: bulk_gamma.elastic.lz_32.ratio_25
  value: 0.9006638402975065
  stderr: 0.0007812577412086423
- name: heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 0.5558896572346562
  stderr: 0.00038633434441398844
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_25
  value: 0.05588965723465622
  stderr: 0.00038633434441398844
- name: peak_area_fraction.elastic.lz_32.ratio_25
  value: 0.148448591097569
  stderr: 0.00019458866164595703
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 0.837402018511389
  stderr: 0.003956978663515613
- name: recollision_fraction.elastic.lz_32.ratio_25
  value: 0.08520380208333334
  stderr: 0.00006570002187755075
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
  value: -0.7154290529339908
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_25
  value: -0.2391929402772887
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 0.7449480911557089
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_25
  value: -1.3707800457610764
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 0.36239689824870647
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_25
  value: 1.3235491810731879
  stderr: 1.0
- name: centre_gamma.elastic.lz_64.ratio_1
  value: 0.9950977214132429
  stderr: 0.0012703763274430938
- name: bulk_gamma.elastic.lz_64.ratio_1
  value: 0.9974896845061045
  stderr: 0.0005655578868869405
- name: heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: 0.500953515904579
  stderr: 0.00042231498731958126
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_1
  value: 0.0009535159045790387
  stderr: 0.00042231498731958126
- name: peak_area_fraction.elastic.lz_64.ratio_1
  value: 0.1153119764299564
  stderr: 0.00011902752663840374
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: 0.6625693140100951
  stderr: 0.0036107459465037775
- name: recollision_fraction.elastic.lz_64.ratio_1
  value: 0.08376338541666667
  stderr: 0.00003921471039399274
- name: sampled_collisions.elastic.lz_64.ratio_1
  value: 38400000.0
  stderr: 0.0
- name: regime.elastic.lz_64.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_64.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_64.ratio_1
  value: 0.1005811682533155
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_1
  value: -0.8183326315527945
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: 0.17812132961320995
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_1
  value: -0.61114128572077
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: 0.2557653891262641
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_1
  value: -0.45811556509166707
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_64.ratio_1
  value: 33.01311533870261
  stderr: 0.0
- name: centre_gamma.elastic.lz_64.ratio_25
  value: 0.9928634197826988
  stderr: 0.0012697529224454623
- name: bulk_gamma.elastic.lz_64.ratio_25
  value: 0.9846762628234675
  stderr: 0.0006476308707178919
- name: heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: 0.5305489543054227
  stderr: 0.00036806778081457004
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_25
  value: 0.030548954305422704
  stderr: 0.00036806778081457004
- name: peak_area_fraction.elastic.lz_64.ratio_25
  value: 0.1608550666106769
  stderr: 0.00029131975061596067
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: 0.7107788492973306
  stderr: 0.003362622331438978
- name: recollision_fraction.elastic.lz_64.ratio_25
  value: 0.08602658854166667
  stderr: 0.00006568216446277958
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
  value: -0.34499822932708035
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_25
  value: 0.23747582260538028
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: -0.21108385607966318
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_25
  value: 1.5897342502501564
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: 0.04308174865922344
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_25
  value: -0.7979788366310794
  stderr: 1.0
- name: centre_gamma.elastic.lz_128.ratio_1
  value: 1.0013131247421234
  stderr: 0.0012232055101129605
- name: bulk_gamma.elastic.lz_128.ratio_1
  value: 1.000392207506002
  stderr: 0.00042037556778761316
- name: heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: 0.4999092359829437
  stderr: 0.00046202705909214394
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_1
  value: -0.00009076401705632176
  stderr: 0.00046202705909214394
- name: peak_area_fraction.elastic.lz_128.ratio_1
  value: 0.11575865584264428
  stderr: 0.00012929096842354904
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: 0.6585383762928806
  stderr: 0.003832734277071054
- name: recollision_fraction.elastic.lz_128.ratio_1
  value: 0.08473029947916667
  stderr: 0.00002816287296185728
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
  value: 1.251922457214431
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_1
  value: -0.5702483520302863
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: 0.37929519845114174
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_1
  value: 0.02394261168467822
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: 1.1320350656153675
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_1
  value: 0.5011498438531116
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_128.ratio_1
  value: 33.60863477297374
  stderr: 0.0
- name: centre_gamma.elastic.lz_128.ratio_25
  value: 0.9971630094022785
  stderr: 0.0011470147376708094
- name: bulk_gamma.elastic.lz_128.ratio_25
  value: 0.9981279625835925
  stderr: 0.00035382157556211293
- name: heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: 0.5148970400606777
  stderr: 0.0005394379618495189
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_25
  value: 0.014897040060677713
  stderr: 0.0005394379618495189
- name: peak_area_fraction.elastic.lz_128.ratio_25
  value: 0.16790785410816503
  stderr: 0.0003563967521980812
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: 0.6679990809652333
  stderr: 0.0025341484436098645
- name: recollision_fraction.elastic.lz_128.ratio_25
  value: 0.0861284375
  stderr: 0.00003126714228901158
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
  value: -0.148203989272255
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_25
  value: -1.405378358892221
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: 1.33493643261993
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_25
  value: -1.1885329165806282
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: -0.5129288873104032
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_25
  value: -0.44984183459376453
  stderr: 1.0
- name: centre_gamma_spread.elastic.lz_16.ratio_25_minus_ratio_1
  value: -0.27897255252529196
  stderr: 0.0017917474798881906
- name: centre_gamma_spread.elastic.lz_32.ratio_25_minus_ratio_1
  value: -0.06883665349517842
  stderr: 0.0018511560578194236
- name: centre_gamma_spread.elastic.lz_64.ratio_25_minus_ratio_1
  value: -0.0022343016305441665
  stderr: 0.0017961426717793313
- name: centre_gamma_spread.elastic.lz_128.ratio_25_minus_ratio_1
  value: -0.004150115339844884
  stderr: 0.0016768644931552292
- name: spread_fit.elastic.points
  value: 4.0
  stderr: 0.0
- name: spread_fit.elastic.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.elastic.limit
  value: 0.005793319643090308
  stderr: 0.0018291390684461006
- name: spread_fit.elastic.amplitude
  value: -74.88363719949893
  stderr: 11.002697090562132
- name: spread_fit.elastic.exponent
  value: 2.0091857254929604
  stderr: 0.054301862078563405
- name: spread_fit.elastic.chi2
  value: 43.672103361459236
  stderr: 0.0
- name: spread_fit.elastic.dof
  value: 1.0
  stderr: 0.0
- name: spread_fit.elastic.p_value
  value: 3.8826704408934165e-11
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.limit
  value: 1.0011233356953528
  stderr: 0.0018618588495580716
- name: centre_gamma_fit.elastic.ratio_1.amplitude
  value: -1.4252373413028494
  stderr: 1.2784716453083393
- name: centre_gamma_fit.elastic.ratio_1.exponent
  value: 1.4538002128741792
  stderr: 0.340066862741991
- name: centre_gamma_fit.elastic.ratio_1.chi2
  value: 6.8903721328151555
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.p_value
  value: 0.008666122539705848
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.limit
  value: 1.005989920342448
  stderr: 0.0012811880853544216
- name: centre_gamma_fit.elastic.ratio_25.amplitude
  value: -74.00187999430985
  stderr: 6.848313053133515
- name: centre_gamma_fit.elastic.ratio_25.exponent
  value: 1.9752179610195209
  stderr: 0.03427912664600218
- name: centre_gamma_fit.elastic.ratio_25.chi2
  value: 44.72300350361771
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.p_value
  value: 2.2697495374237804e-11
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_32.ratio_1
  value: 0.9991050919464451
  stderr: 0.0015752968416201745
- name: bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: 0.9996956583966738
  stderr: 0.0008320633759572491
- name: heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: 0.5001751028724948
  stderr: 0.00036751769218903557
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_32.ratio_1
  value: 0.00017510287249478118
  stderr: 0.00036751769218903557
- name: peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.10572451794098393
  stderr: 0.0000808265799364996
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: 0.6565263457627875
  stderr: 0.0022876085136213807
- name: recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.08279572916666667
  stderr: 0.000060220412811711636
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
  value: -0.7085553816706264
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: -1.2143415061727478
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: 0.10913805474488004
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: -0.2434696993183047
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: 1.4802079071941696
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: 1.2781094720139172
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_32.ratio_1
  value: 1.955636959340662
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_128.ratio_1
  value: 1.000119914174721
  stderr: 0.0013693339591845208
- name: bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: 1.0005430814869647
  stderr: 0.0003663302398135778
- name: heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: 0.5004282583793127
  stderr: 0.0005102398685274561
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_128.ratio_1
  value: 0.00042825837931270705
  stderr: 0.0005102398685274561
- name: peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.10358129655846958
  stderr: 0.00013736016204409678
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: 0.6573922623637015
  stderr: 0.0037176060796026834
- name: recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.08507291666666666
  stderr: 0.00004293845101782533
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
  value: -0.14634554547895365
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: 0.486794108722551
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: -0.22383570171666606
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.1783441480224744
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: -0.14606178815366577
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.6772597612623055
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_128.ratio_1
  value: 2.8215025649980934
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
  value: 1.0733602613512017
  stderr: 0.007609720671680092
- name: bulk_gamma.lx_24.lz_128.ratio_1
  value: 1.2385287305614905
  stderr: 0.008601245521533572
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: 0.5724468830996521
  stderr: 0.00023492198256805721
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_1
  value: 0.07244688309965208
  stderr: 0.00023492198256805721
- name: peak_area_fraction.lx_24.lz_128.ratio_1
  value: 0.31295428012917387
  stderr: 0.002224393393988703
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: 1.0110092213092308
  stderr: 0.007052808933448794
- name: recollision_fraction.lx_24.lz_128.ratio_1
  value: 0.14696705729166668
  stderr: 0.0001777513033757545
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
  value: 0.8972399395587259
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_1
  value: 1.5515243496979545
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: -0.3747412747351567
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_1
  value: -2.4176145894452943
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: 0.1321833311439901
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_1
  value: 0.628719029260257
  stderr: 1.0
- name: equipartition_max_abs_z.lx_24.lz_128.ratio_1
  value: 38.58012266746969
  stderr: 0.0
- name: centre_gamma.lx_24.lz_128.ratio_25
  value: 0.9709760845216813
  stderr: 0.016350338058093293
- name: bulk_gamma.lx_24.lz_128.ratio_25
  value: 1.130945490570285
  stderr: 0.01202364272824811
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: 0.5844288466924408
  stderr: 0.00046743106202322686
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_25
  value: 0.08442884669244077
  stderr: 0.00046743106202322686
- name: peak_area_fraction.lx_24.lz_128.ratio_25
  value: 0.17482099644412252
  stderr: 0.0019029750971461755
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: 0.9560366923008558
  stderr: 0.008585493813550813
- name: recollision_fraction.lx_24.lz_128.ratio_25
  value: 0.144778203125
  stderr: 0.00037884785268535264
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
  value: 0.9014112068467695
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_25
  value: 0.9763892191971898
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: 1.1603878288653602
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_25
  value: 0.9856436120375864
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: 0.7823719381538934
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_25
  value: -1.4522376319955428
  stderr: 1.0
- name: centre_gamma_spread.lx_24.lz_128.ratio_25_minus_ratio_1
  value: -0.10238417682952039
  stderr: 0.0180344504578024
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
  value: 1.0087951606262822
  stderr: 0.0030343110505611217
- name: bulk_gamma.lx_96.lz_128.ratio_1
  value: 1.0892028930556112
  stderr: 0.0022044275054558084
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: 0.558045992966147
  stderr: 0.00023833113135107104
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_1
  value: 0.058045992966146986
  stderr: 0.00023833113135107104
- name: peak_area_fraction.lx_96.lz_128.ratio_1
  value: 0.3550902141816811
  stderr: 0.0010980349403053563
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: 29.041770173003933
  stderr: 0.9355538323840802
- name: recollision_fraction.lx_96.lz_128.ratio_1
  value: 0.15643616536458332
  stderr: 0.0002366410284527633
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
  value: 0.7604233088131575
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_1
  value: 1.720135145440021
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: -0.5172180690506406
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_1
  value: -1.0357620987079494
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: 0.5679106310126453
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_1
  value: 1.1656953991918215
  stderr: 1.0
- name: equipartition_max_abs_z.lx_96.lz_128.ratio_1
  value: 47.21260014131586
  stderr: 0.0
- name: centre_gamma.lx_96.lz_128.ratio_25
  value: 0.9893332528207106
  stderr: 0.004453066942448638
- name: bulk_gamma.lx_96.lz_128.ratio_25
  value: 1.0335758063823148
  stderr: 0.0038162708886741122
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: 0.570840732830399
  stderr: 0.00024707386798543824
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_25
  value: 0.07084073283039904
  stderr: 0.00024707386798543824
- name: peak_area_fraction.lx_96.lz_128.ratio_25
  value: 0.23145769692907878
  stderr: 0.001388876824854751
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: 45.530880396934684
  stderr: 0.8066774550387772
- name: recollision_fraction.lx_96.lz_128.ratio_25
  value: 0.14883126302083333
  stderr: 0.00022641778781079612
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
  value: 0.6532286145265618
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_25
  value: 1.4558906636906341
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: 0.1456250553358775
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_25
  value: -1.5915037534631549
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: 0.4395135172183181
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_25
  value: 1.4230267241354202
  stderr: 1.0
- name: centre_gamma_spread.lx_96.lz_128.ratio_25_minus_ratio_1
  value: -0.019461907805571554
  stderr: 0.005388585041129647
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
  value: 0.9081867522890963
  stderr: 0.0012009839802400565
- name: bulk_gamma.maxwell.lz_32.ratio_1
  value: 0.9207107204116645
  stderr: 0.0007246683540128232
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: 0.5244348434876119
  stderr: 0.0003258304502101663
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_1
  value: 0.024434843487611935
  stderr: 0.0003258304502101663
- name: peak_area_fraction.maxwell.lz_32.ratio_1
  value: 0.12589256715930602
  stderr: 0.00009645269125216334
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: 0.8705026830640394
  stderr: 0.004656655437848601
- name: recollision_fraction.maxwell.lz_32.ratio_1
  value: 0.08876958333333333
  stderr: 0.0000858337041523813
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
  value: -0.21656909692959908
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_1
  value: -0.5086763391982739
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: -0.318581202870845
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_1
  value: 0.39280310872984475
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: 0.9480372213751727
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_1
  value: 0.1312798581239753
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_32.ratio_1
  value: 73.87497747741368
  stderr: 0.0
- name: centre_gamma.maxwell.lz_32.ratio_25
  value: 0.7890102369726129
  stderr: 0.0008420749308652845
- name: bulk_gamma.maxwell.lz_32.ratio_25
  value: 0.7552795200522163
  stderr: 0.000652342945757986
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: 0.5666557675387988
  stderr: 0.00031242469616099035
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_25
  value: 0.06665576753879876
  stderr: 0.00031242469616099035
- name: peak_area_fraction.maxwell.lz_32.ratio_25
  value: 0.118010788069893
  stderr: 0.00016841753242750584
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: 1.1567718934883093
  stderr: 0.007220495914380231
- name: recollision_fraction.maxwell.lz_32.ratio_25
  value: 0.09031765625
  stderr: 0.00006764076623350073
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
  value: -1.8529827215187673
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_25
  value: -1.6393561830640886
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: -1.1416523777571028
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_25
  value: -1.2357271819352067
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: -0.6618386492907716
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_25
  value: 2.0420747319736052
  stderr: 1.0
- name: centre_gamma.maxwell.lz_128.ratio_1
  value: 0.9463869743148339
  stderr: 0.005458908320812106
- name: bulk_gamma.maxwell.lz_128.ratio_1
  value: 1.0878888083837994
  stderr: 0.0033606289974045358
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: 0.560434674472217
  stderr: 0.00021107268577112188
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_1
  value: 0.060434674472216954
  stderr: 0.00021107268577112188
- name: peak_area_fraction.maxwell.lz_128.ratio_1
  value: 0.3622546334770944
  stderr: 0.0010500563588289736
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: 5.687208458072024
  stderr: 0.11100257794735427
- name: recollision_fraction.maxwell.lz_128.ratio_1
  value: 0.1517762109375
  stderr: 0.00012206312673294647
- name: sampled_collisions.maxwell.lz_128.ratio_1
  value: 76800000.0
  stderr: 0.0
- name: regime.maxwell.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationary.maxwell.lz_128.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.maxwell.lz_128.ratio_1
  value: 2.1218961791904163
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_1
  value: 2.590991249453548
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: -1.6831288821291082
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_1
  value: -3.82291983117651
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: 1.3778668128827232
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_1
  value: 2.6157369565584663
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_128.ratio_1
  value: 59.650798672550586
  stderr: 0.0
- name: centre_gamma.maxwell.lz_128.ratio_25
  value: 0.9375696513318481
  stderr: 0.00590352952286313
- name: bulk_gamma.maxwell.lz_128.ratio_25
  value: 1.0525232493387582
  stderr: 0.005113652448822498
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: 0.5759404270936006
  stderr: 0.0002864288805882917
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_25
  value: 0.0759404270936006
  stderr: 0.0002864288805882917
- name: peak_area_fraction.maxwell.lz_128.ratio_25
  value: 0.2097985498023962
  stderr: 0.001116063382383639
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: 6.7957985770734695
  stderr: 0.12841287178270053
- name: recollision_fraction.maxwell.lz_128.ratio_25
  value: 0.14297505208333333
  stderr: 0.0001436961346089814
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
  value: -0.20891737504243074
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_25
  value: 0.2041302509464872
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: 1.369467430656082
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_25
  value: 0.2904924928273779
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: -0.5222263040161007
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_25
  value: -0.20876329679493952
  stderr: 1.0
- name: centre_gamma_spread.maxwell.lz_32.ratio_25_minus_ratio_1
  value: -0.11917651531648343
  stderr: 0.0014667831162053313
- name: centre_gamma_spread.maxwell.lz_128.ratio_25_minus_ratio_1
  value: -0.008817322982985765
  stderr: 0.008040605753445956
- name: spread_fit.maxwell.points
  value: 1.0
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
