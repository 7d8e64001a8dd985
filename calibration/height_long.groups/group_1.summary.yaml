target: height_long
quality: paper
seed: 2007103206
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+4561b7d48474.src-097cd55617e596d3
replicas: 8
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
  value: 0.9156408902017982
  stderr: 0.0016363796151867283
  headline: true
- name: bulk_gamma.main.lz_16.ratio_1
  value: 0.9157886925885005
  stderr: 0.001461459591756584
- name: heavy_share_of_central_half.main.lz_16.ratio_1
  value: 0.5088950059826216
  stderr: 0.0001384477482948496
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_1
  value: 0.008895005982621607
  stderr: 0.0001384477482948496
- name: peak_area_fraction.main.lz_16.ratio_1
  value: 0.1074986443629675
  stderr: 0.00009995400783037896
- name: transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: 0.8336669889653407
  stderr: 0.0037770137716927206
- name: recollision_fraction.main.lz_16.ratio_1
  value: 0.08053604166666667
  stderr: 0.00012938765178533774
- name: sampled_collisions.main.lz_16.ratio_1
  value: 4800000.0
  stderr: 0.0
- name: regime.main.lz_16.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_16.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_16.ratio_1
  value: -0.774912463351956
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_1
  value: -1.7297857172322249
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_1
  value: -0.25289795868145326
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_1
  value: -0.3917825531581792
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: -1.0935750843625178
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_1
  value: -0.1275898441649173
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_16.ratio_1
  value: 63.420081487706355
  stderr: 0.0
- name: centre_gamma.main.lz_16.ratio_5
  value: 0.7190033165889921
  stderr: 0.0017587391792191157
  headline: true
- name: bulk_gamma.main.lz_16.ratio_5
  value: 0.7025979168766017
  stderr: 0.0014373456805378457
- name: heavy_share_of_central_half.main.lz_16.ratio_5
  value: 0.5375005315078507
  stderr: 0.0004497769622253561
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_5
  value: 0.03750053150785071
  stderr: 0.0004497769622253561
- name: peak_area_fraction.main.lz_16.ratio_5
  value: 0.11104490643733499
  stderr: 0.00013188115922247768
- name: transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: 0.9722127878287803
  stderr: 0.007050133032051088
- name: recollision_fraction.main.lz_16.ratio_5
  value: 0.08418375
  stderr: 0.00010223676516201817
- name: sampled_collisions.main.lz_16.ratio_5
  value: 4800000.0
  stderr: 0.0
- name: regime.main.lz_16.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_16.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_16.ratio_5
  value: -0.5007192376794766
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_5
  value: -0.5477226328176925
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_5
  value: 1.0834632147567735
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_5
  value: 0.35293286096795934
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: 1.0155976442080934
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_5
  value: 0.34191285962476026
  stderr: 1.0
- name: centre_gamma.main.lz_16.ratio_25
  value: 0.6057661241335507
  stderr: 0.0007762038466557749
  headline: true
- name: bulk_gamma.main.lz_16.ratio_25
  value: 0.5798097471984388
  stderr: 0.0007254593582058841
- name: heavy_share_of_central_half.main.lz_16.ratio_25
  value: 0.5723271608177865
  stderr: 0.0002799420905766901
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_25
  value: 0.07232716081778645
  stderr: 0.0002799420905766901
- name: peak_area_fraction.main.lz_16.ratio_25
  value: 0.12525959476205417
  stderr: 0.00014860508674699005
- name: transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: 1.1552840977351904
  stderr: 0.003662613115492931
- name: recollision_fraction.main.lz_16.ratio_25
  value: 0.08690625
  stderr: 0.00007289149225291758
- name: sampled_collisions.main.lz_16.ratio_25
  value: 4800000.0
  stderr: 0.0
- name: regime.main.lz_16.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_16.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_16.ratio_25
  value: 2.0137796950985694
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_25
  value: 1.861742151115579
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_25
  value: -0.5270219529953114
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_25
  value: -0.1520459417788535
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: 0.08162168861931897
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_25
  value: -0.018479110562699158
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_1
  value: 0.8969486620520822
  stderr: 0.0014057603702092906
  headline: true
- name: bulk_gamma.main.lz_32.ratio_1
  value: 0.9056780791021681
  stderr: 0.001336949783665094
- name: heavy_share_of_central_half.main.lz_32.ratio_1
  value: 0.5254603495415745
  stderr: 0.0003589105005754983
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_1
  value: 0.0254603495415745
  stderr: 0.0003589105005754983
- name: peak_area_fraction.main.lz_32.ratio_1
  value: 0.12001648477576107
  stderr: 0.00011391333067612677
- name: transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 0.9121207901632803
  stderr: 0.005645673105756485
- name: recollision_fraction.main.lz_32.ratio_1
  value: 0.08683625
  stderr: 0.0001117927504251463
- name: sampled_collisions.main.lz_32.ratio_1
  value: 9600000.0
  stderr: 0.0
- name: regime.main.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_32.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_32.ratio_1
  value: 0.8629252410681247
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_1
  value: 1.505177073229612
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_1
  value: 2.102804631429127
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_1
  value: 2.9294575998290036
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 1.5354971309673482
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_1
  value: -1.172028834791228
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_32.ratio_1
  value: 74.07386281076977
  stderr: 0.0
- name: centre_gamma.main.lz_32.ratio_5
  value: 0.8345172791897817
  stderr: 0.0014651516361491052
  headline: true
- name: bulk_gamma.main.lz_32.ratio_5
  value: 0.820374816244415
  stderr: 0.001079257851293079
- name: heavy_share_of_central_half.main.lz_32.ratio_5
  value: 0.5429067571512237
  stderr: 0.00047782360007919754
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_5
  value: 0.04290675715122372
  stderr: 0.00047782360007919754
- name: peak_area_fraction.main.lz_32.ratio_5
  value: 0.11361733384223568
  stderr: 0.0001442049686885961
- name: transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 1.061384158455306
  stderr: 0.008822697097730654
- name: recollision_fraction.main.lz_32.ratio_5
  value: 0.08817
  stderr: 0.00012607287590787536
- name: sampled_collisions.main.lz_32.ratio_5
  value: 9600000.0
  stderr: 0.0
- name: regime.main.lz_32.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_32.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_32.ratio_5
  value: 0.5235653744649402
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_5
  value: 1.001267099451408
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_5
  value: 0.10373158040502482
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_5
  value: -0.6985682890718846
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 1.4118605541834879
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_5
  value: 0.6802876607757443
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_25
  value: 0.7894621289419247
  stderr: 0.0016817476669711308
  headline: true
- name: bulk_gamma.main.lz_32.ratio_25
  value: 0.7594365599038171
  stderr: 0.0010212162450320965
- name: heavy_share_of_central_half.main.lz_32.ratio_25
  value: 0.564093490104749
  stderr: 0.0004130236304037073
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_25
  value: 0.06409349010474896
  stderr: 0.0004130236304037073
- name: peak_area_fraction.main.lz_32.ratio_25
  value: 0.12404294253113222
  stderr: 0.00020965786454053956
- name: transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: 1.219976012813945
  stderr: 0.007446726818587259
- name: recollision_fraction.main.lz_32.ratio_25
  value: 0.0894534375
  stderr: 0.00015101405227863757
- name: sampled_collisions.main.lz_32.ratio_25
  value: 9600000.0
  stderr: 0.0
- name: regime.main.lz_32.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_32.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_32.ratio_25
  value: 0.22753731026412308
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_25
  value: 0.7840029722528271
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_25
  value: 0.6244319891009882
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_25
  value: 1.7903219789843583
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: -0.08826267279452715
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_25
  value: 0.3963223665201609
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_1
  value: 0.8736037190066751
  stderr: 0.0013788536517054975
  headline: true
- name: bulk_gamma.main.lz_64.ratio_1
  value: 0.9188564227684999
  stderr: 0.0012270343749474376
- name: heavy_share_of_central_half.main.lz_64.ratio_1
  value: 0.5558118923561499
  stderr: 0.0003652311377582507
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_1
  value: 0.05581189235614992
  stderr: 0.0003652311377582507
- name: peak_area_fraction.main.lz_64.ratio_1
  value: 0.17429077455805003
  stderr: 0.0002905750864475927
- name: transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: 1.6626341450969966
  stderr: 0.03432362419564924
- name: recollision_fraction.main.lz_64.ratio_1
  value: 0.10059885416666667
  stderr: 0.00016655860987446278
- name: sampled_collisions.main.lz_64.ratio_1
  value: 19200000.0
  stderr: 0.0
- name: regime.main.lz_64.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_64.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_64.ratio_1
  value: 1.9387751085778853
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_1
  value: 1.1711708762977229
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_1
  value: -0.19061603960251533
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_1
  value: 0.2229725814772911
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: -0.8613519120752626
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_1
  value: -0.43018870640715684
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_64.ratio_1
  value: 99.62897727918386
  stderr: 0.0
- name: centre_gamma.main.lz_64.ratio_5
  value: 0.8500051405478413
  stderr: 0.0010036960501216654
  headline: true
- name: bulk_gamma.main.lz_64.ratio_5
  value: 0.867138236163368
  stderr: 0.001099969868202473
- name: heavy_share_of_central_half.main.lz_64.ratio_5
  value: 0.5639018890485313
  stderr: 0.00032514754405667425
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_5
  value: 0.06390188904853134
  stderr: 0.00032514754405667425
- name: peak_area_fraction.main.lz_64.ratio_5
  value: 0.16104373059367075
  stderr: 0.0002361447139006755
- name: transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: 1.7877831897305654
  stderr: 0.02275921235828195
- name: recollision_fraction.main.lz_64.ratio_5
  value: 0.09906505208333333
  stderr: 0.0000594017503180522
- name: sampled_collisions.main.lz_64.ratio_5
  value: 19200000.0
  stderr: 0.0
- name: regime.main.lz_64.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_64.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_64.ratio_5
  value: -0.6411344896375311
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_5
  value: -0.7861393321355495
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_5
  value: 0.43823185034679096
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_5
  value: -1.8573691221025854
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: 0.7557753298283529
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_5
  value: -2.72616797123702
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_25
  value: 0.8248563193246141
  stderr: 0.0016797998567412466
  headline: true
- name: bulk_gamma.main.lz_64.ratio_25
  value: 0.8182708547793671
  stderr: 0.0015882839973668141
- name: heavy_share_of_central_half.main.lz_64.ratio_25
  value: 0.5744747250355343
  stderr: 0.00020643058752974796
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_25
  value: 0.07447472503553432
  stderr: 0.00020643058752974796
- name: peak_area_fraction.main.lz_64.ratio_25
  value: 0.1356158115734077
  stderr: 0.0001945702849813199
- name: transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 1.662689528982654
  stderr: 0.022313384573179385
- name: recollision_fraction.main.lz_64.ratio_25
  value: 0.09570244791666667
  stderr: 0.00008202724385531315
- name: sampled_collisions.main.lz_64.ratio_25
  value: 19200000.0
  stderr: 0.0
- name: regime.main.lz_64.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_64.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_64.ratio_25
  value: 1.8051931950146363
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_25
  value: 0.584853997896053
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_25
  value: 2.763797306197716
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_25
  value: -0.3906732344145665
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: -0.6298572284150579
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_25
  value: -0.7407126995633307
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_1
  value: 0.9518973420268154
  stderr: 0.009298726804639505
  headline: true
- name: bulk_gamma.main.lz_128.ratio_1
  value: 1.0853480044288062
  stderr: 0.007325093932944726
- name: heavy_share_of_central_half.main.lz_128.ratio_1
  value: 0.5632692296414443
  stderr: 0.0003683435740257998
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_1
  value: 0.06326922964144432
  stderr: 0.0003683435740257998
- name: peak_area_fraction.main.lz_128.ratio_1
  value: 0.3515394051559644
  stderr: 0.0028754457488976526
- name: transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 5.437227320873104
  stderr: 0.12725541592759237
- name: recollision_fraction.main.lz_128.ratio_1
  value: 0.14984075520833334
  stderr: 0.00021004409177226638
- name: sampled_collisions.main.lz_128.ratio_1
  value: 38400000.0
  stderr: 0.0
- name: regime.main.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_128.ratio_1
  value: 0.02622842920704081
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_1
  value: 0.6076873353389998
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_1
  value: -0.8053737909861821
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_1
  value: -2.5147100992211238
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 0.726233415523568
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_1
  value: 0.4127635271876499
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_128.ratio_1
  value: 32.66306791512433
  stderr: 0.0
- name: centre_gamma.main.lz_128.ratio_5
  value: 0.9660756936050959
  stderr: 0.013931214342213621
  headline: true
- name: bulk_gamma.main.lz_128.ratio_5
  value: 1.09768660414083
  stderr: 0.009433899177387435
- name: heavy_share_of_central_half.main.lz_128.ratio_5
  value: 0.5679448370260288
  stderr: 0.00029193769828260983
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_5
  value: 0.06794483702602883
  stderr: 0.00029193769828260983
- name: peak_area_fraction.main.lz_128.ratio_5
  value: 0.31020445732701435
  stderr: 0.003611149648184863
- name: transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: 5.911778821632583
  stderr: 0.13177398820543518
- name: recollision_fraction.main.lz_128.ratio_5
  value: 0.14852453125
  stderr: 0.00015492212920668096
- name: sampled_collisions.main.lz_128.ratio_5
  value: 38400000.0
  stderr: 0.0
- name: regime.main.lz_128.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_128.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_128.ratio_5
  value: 0.025084495500775024
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_5
  value: 0.7088182896888918
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_5
  value: 0.22927979131875814
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_5
  value: -0.6907888535916622
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: -0.22380816083126204
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_5
  value: 0.997935717623024
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_25
  value: 0.9452719606385651
  stderr: 0.012794341883786456
  headline: true
- name: bulk_gamma.main.lz_128.ratio_25
  value: 1.0660659967828454
  stderr: 0.011090944211098724
- name: heavy_share_of_central_half.main.lz_128.ratio_25
  value: 0.5779595541408308
  stderr: 0.0005716402346294948
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_25
  value: 0.07795955414083078
  stderr: 0.0005716402346294948
- name: peak_area_fraction.main.lz_128.ratio_25
  value: 0.20440691716447043
  stderr: 0.003231954019522061
- name: transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 6.734926867596041
  stderr: 0.06950328608939665
- name: recollision_fraction.main.lz_128.ratio_25
  value: 0.14219197916666668
  stderr: 0.00031659981035710486
- name: sampled_collisions.main.lz_128.ratio_25
  value: 38400000.0
  stderr: 0.0
- name: regime.main.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_128.ratio_25
  value: -0.5586183604909012
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_25
  value: 0.34546247268261254
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_25
  value: 0.624642239135642
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_25
  value: -0.19762596422734702
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 0.49249043167595574
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_25
  value: 0.06034647011952097
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_1
  value: 3.251549618458256
  stderr: 0.17143730306599897
  headline: true
- name: bulk_gamma.main.lz_256.ratio_1
  value: 2.70930116700084
  stderr: 0.2695686610932453
- name: heavy_share_of_central_half.main.lz_256.ratio_1
  value: 0.5467042058660526
  stderr: 0.00029319837321043103
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_1
  value: 0.04670420586605262
  stderr: 0.00029319837321043103
- name: peak_area_fraction.main.lz_256.ratio_1
  value: 0.4958579877904427
  stderr: 0.024124305967549237
- name: transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: 2.334405489123805
  stderr: 0.07297217591471554
- name: recollision_fraction.main.lz_256.ratio_1
  value: 0.19548134114583332
  stderr: 0.0012502064923437788
- name: sampled_collisions.main.lz_256.ratio_1
  value: 76800000.0
  stderr: 0.0
- name: regime.main.lz_256.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_256.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_256.ratio_1
  value: -0.49625379119998103
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_1
  value: 0.8069283109020812
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_1
  value: 0.02941631721691109
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_1
  value: -0.7700735266515968
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: 0.1784461261845767
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_1
  value: -0.08022611863054749
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_256.ratio_1
  value: 15.108618463843584
  stderr: 0.0
- name: centre_gamma.main.lz_256.ratio_5
  value: 3.3732637321145917
  stderr: 0.12726514517561344
  headline: true
- name: bulk_gamma.main.lz_256.ratio_5
  value: 2.8416856530034114
  stderr: 0.16849608485529127
- name: heavy_share_of_central_half.main.lz_256.ratio_5
  value: 0.5463981655124783
  stderr: 0.000200315734736141
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_5
  value: 0.04639816551247833
  stderr: 0.000200315734736141
- name: peak_area_fraction.main.lz_256.ratio_5
  value: 0.48565164794609794
  stderr: 0.019774536224139355
- name: transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: 2.417572460876432
  stderr: 0.10718811722762402
- name: recollision_fraction.main.lz_256.ratio_5
  value: 0.19543838541666667
  stderr: 0.0010742022446423175
- name: sampled_collisions.main.lz_256.ratio_5
  value: 76800000.0
  stderr: 0.0
- name: regime.main.lz_256.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_256.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_256.ratio_5
  value: 1.5809366358578305
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_5
  value: 1.3020744844705598
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_5
  value: 1.697782160415654
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_5
  value: -1.3694819037926653
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: -0.23747013336982317
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_5
  value: 0.08933472945222194
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_25
  value: 3.112732857288604
  stderr: 0.20244868463764887
  headline: true
- name: bulk_gamma.main.lz_256.ratio_25
  value: 3.1497828557092133
  stderr: 0.22137924669160702
- name: heavy_share_of_central_half.main.lz_256.ratio_25
  value: 0.5519007703162965
  stderr: 0.0009135494638030912
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_25
  value: 0.051900770316296474
  stderr: 0.0009135494638030912
- name: peak_area_fraction.main.lz_256.ratio_25
  value: 0.36527374964514514
  stderr: 0.01652889145701296
- name: transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: 2.2038329611666216
  stderr: 0.06823982256673211
- name: recollision_fraction.main.lz_256.ratio_25
  value: 0.20149830729166668
  stderr: 0.001891171422040812
- name: sampled_collisions.main.lz_256.ratio_25
  value: 76800000.0
  stderr: 0.0
- name: regime.main.lz_256.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_256.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_256.ratio_25
  value: -0.6169814945529523
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_25
  value: 0.6939652846899378
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_25
  value: 0.18249211617280153
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_25
  value: -0.3284554059475482
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: 2.312806953075998
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_25
  value: 0.021373406361760293
  stderr: 1.0
- name: centre_gamma_spread.main.lz_16.ratio_25_minus_ratio_1
  value: -0.3098747660682475
  stderr: 0.001811140705898326
- name: centre_gamma_spread.main.lz_32.ratio_25_minus_ratio_1
  value: -0.10748653311015754
  stderr: 0.002191902697159206
- name: centre_gamma_spread.main.lz_64.ratio_25_minus_ratio_1
  value: -0.04874739968206099
  stderr: 0.0021732383558941476
- name: centre_gamma_spread.main.lz_128.ratio_25_minus_ratio_1
  value: -0.0066253813882503065
  stderr: 0.015816494694670294
- name: centre_gamma_spread.main.lz_256.ratio_25_minus_ratio_1
  value: -0.13881676116965203
  stderr: 0.2652851650470817
- name: spread_fit.main.points
  value: 5.0
  stderr: 0.0
- name: spread_fit.main.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.main.limit
  value: -0.02297047704723343
  stderr: 0.004973220804171661
  headline: true
- name: spread_fit.main.amplitude
  value: -37.543193299471646
  stderr: 8.346010932511463
- name: spread_fit.main.exponent
  value: 1.7579928160462075
  stderr: 0.08552775794439617
- name: spread_fit.main.chi2
  value: 2.562979005132698
  stderr: 0.0
- name: spread_fit.main.dof
  value: 2.0
  stderr: 0.0
- name: spread_fit.main.p_value
  value: 0.27762347145681526
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.limit
  value: 0.8524629130602989
  stderr: 0.016134831616842288
- name: centre_gamma_fit.main.ratio_1.amplitude
  value: 0.40085152332376245
  stderr: 0.19290766806042606
- name: centre_gamma_fit.main.ratio_1.exponent
  value: 0.6594440369060771
  stderr: 0.25846903888567246
- name: centre_gamma_fit.main.ratio_1.chi2
  value: 293.01335416548557
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.p_value
  value: 2.3602531231926294e-64
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.limit
  value: 0.8539202536622861
  stderr: 0.0014985392723795726
- name: centre_gamma_fit.main.ratio_5.amplitude
  value: -282.8848955406731
  stderr: 129.26177515466864
- name: centre_gamma_fit.main.ratio_5.exponent
  value: 2.7586231442212603
  stderr: 0.16732833872275948
- name: centre_gamma_fit.main.ratio_5.chi2
  value: 458.283622266548
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.p_value
  value: 3.0547512521914473e-100
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.limit
  value: 0.8385790286009501
  stderr: 0.002914637001877204
- name: centre_gamma_fit.main.ratio_25.amplitude
  value: -108.38549504923148
  stderr: 27.65586371525506
- name: centre_gamma_fit.main.ratio_25.exponent
  value: 2.215728482425838
  stderr: 0.0959159807523489
- name: centre_gamma_fit.main.ratio_25.chi2
  value: 202.2455387720707
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.p_value
  value: 1.210428834747231e-44
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_1
  value: 0.9759965401893724
  stderr: 0.0014415747728560636
- name: bulk_gamma.elastic.lz_16.ratio_1
  value: 0.9741524721647529
  stderr: 0.0013123175951171753
- name: heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 0.5023203935694397
  stderr: 0.0003676102009033408
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_1
  value: 0.0023203935694396938
  stderr: 0.0003676102009033408
- name: peak_area_fraction.elastic.lz_16.ratio_1
  value: 0.11316409177681888
  stderr: 0.00011742449316332092
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: 0.7211371938414021
  stderr: 0.005888221786023624
- name: recollision_fraction.elastic.lz_16.ratio_1
  value: 0.07760979166666666
  stderr: 0.00010047972111405729
- name: sampled_collisions.elastic.lz_16.ratio_1
  value: 4800000.0
  stderr: 0.0
- name: regime.elastic.lz_16.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_16.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_16.ratio_1
  value: 0.13859869498230615
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_1
  value: -0.8988950600953528
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 0.49948679204174257
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_1
  value: 0.36969581842413296
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: -0.8803090859065948
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_1
  value: 1.718796244891596
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_16.ratio_1
  value: 37.88225494224419
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_25
  value: 0.6964784629416054
  stderr: 0.00222553895215196
- name: bulk_gamma.elastic.lz_16.ratio_25
  value: 0.6682328640008028
  stderr: 0.0015141447935055072
- name: heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: 0.5748773239610754
  stderr: 0.00029615622026958784
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_25
  value: 0.07487732396107538
  stderr: 0.00029615622026958784
- name: peak_area_fraction.elastic.lz_16.ratio_25
  value: 0.13033949066675946
  stderr: 0.0001700165748391237
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: 0.9526092355824364
  stderr: 0.004947852810205921
- name: recollision_fraction.elastic.lz_16.ratio_25
  value: 0.0835775
  stderr: 0.00016660028439923134
- name: sampled_collisions.elastic.lz_16.ratio_25
  value: 4800000.0
  stderr: 0.0
- name: regime.elastic.lz_16.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_16.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_16.ratio_25
  value: -0.9262509819211784
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_25
  value: -0.8943218720260909
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: 0.7903459684949354
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_25
  value: 0.7529635991072916
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: -0.9008716466953416
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_25
  value: -0.2525909399992539
  stderr: 1.0
- name: centre_gamma.elastic.lz_32.ratio_1
  value: 0.9928289864629154
  stderr: 0.002545160406596593
- name: bulk_gamma.elastic.lz_32.ratio_1
  value: 0.9900649629271611
  stderr: 0.0015373659572203982
- name: heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: 0.5007285692555745
  stderr: 0.0004973157236452945
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_1
  value: 0.0007285692555745182
  stderr: 0.0004973157236452945
- name: peak_area_fraction.elastic.lz_32.ratio_1
  value: 0.11431289042457322
  stderr: 0.00015154417035878343
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: 0.6847774046328327
  stderr: 0.0036424069231352604
- name: recollision_fraction.elastic.lz_32.ratio_1
  value: 0.08171520833333333
  stderr: 0.000050922479891825115
- name: sampled_collisions.elastic.lz_32.ratio_1
  value: 9600000.0
  stderr: 0.0
- name: regime.elastic.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_32.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_32.ratio_1
  value: -2.53655278869382
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_1
  value: -2.4727300470983615
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: -2.8683206067469285
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_1
  value: 0.5986273050869034
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: -0.7916822053472511
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_1
  value: -1.4168540562586494
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_32.ratio_1
  value: 32.203415473933134
  stderr: 0.0
- name: centre_gamma.elastic.lz_32.ratio_25
  value: 0.9279686422442437
  stderr: 0.001493837433701904
- name: bulk_gamma.elastic.lz_32.ratio_25
  value: 0.9032086263668992
  stderr: 0.0009931889673604334
- name: heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 0.556148719441132
  stderr: 0.0005817787321215665
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_25
  value: 0.05614871944113198
  stderr: 0.0005817787321215665
- name: peak_area_fraction.elastic.lz_32.ratio_25
  value: 0.14852885808893262
  stderr: 0.00014944232693582868
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 0.8252444687413398
  stderr: 0.005002978621010695
- name: recollision_fraction.elastic.lz_32.ratio_25
  value: 0.08516010416666667
  stderr: 0.00013480350535888765
- name: sampled_collisions.elastic.lz_32.ratio_25
  value: 9600000.0
  stderr: 0.0
- name: regime.elastic.lz_32.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_32.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_32.ratio_25
  value: 0.851553199148506
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_25
  value: 1.6212367045837688
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: -1.0269525600995433
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_25
  value: 0.9011765807734771
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 0.20478727573554367
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_25
  value: 0.012473376357253523
  stderr: 1.0
- name: centre_gamma.elastic.lz_64.ratio_1
  value: 1.0007153363545118
  stderr: 0.0015877565429109047
- name: bulk_gamma.elastic.lz_64.ratio_1
  value: 0.9985847328813559
  stderr: 0.0009370412009513223
- name: heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: 0.5008487516563831
  stderr: 0.0004535357064835191
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_1
  value: 0.0008487516563830955
  stderr: 0.0004535357064835191
- name: peak_area_fraction.elastic.lz_64.ratio_1
  value: 0.11524078032924719
  stderr: 0.00020870769677202458
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: 0.6717989445441589
  stderr: 0.004869662953101442
- name: recollision_fraction.elastic.lz_64.ratio_1
  value: 0.08376723958333333
  stderr: 0.00004078873730148804
- name: sampled_collisions.elastic.lz_64.ratio_1
  value: 19200000.0
  stderr: 0.0
- name: regime.elastic.lz_64.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_64.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_64.ratio_1
  value: 0.37012945752436777
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_1
  value: -0.2126451470345674
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: 1.526975952310555
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_1
  value: 0.6031858507023413
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: -2.7628543135737673
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_1
  value: -0.6560011212641764
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_64.ratio_1
  value: 62.14047915765824
  stderr: 0.0
- name: centre_gamma.elastic.lz_64.ratio_25
  value: 0.995543090632108
  stderr: 0.0019363499231720386
- name: bulk_gamma.elastic.lz_64.ratio_25
  value: 0.9853403147163902
  stderr: 0.0011619383841636993
- name: heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: 0.5331534509390926
  stderr: 0.0002452627454666411
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_25
  value: 0.03315345093909261
  stderr: 0.0002452627454666411
- name: peak_area_fraction.elastic.lz_64.ratio_25
  value: 0.16126509874836653
  stderr: 0.0004669929085800444
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: 0.720389041220006
  stderr: 0.0054851656251997324
- name: recollision_fraction.elastic.lz_64.ratio_25
  value: 0.08596609375
  stderr: 0.00006695820450231331
- name: sampled_collisions.elastic.lz_64.ratio_25
  value: 19200000.0
  stderr: 0.0
- name: regime.elastic.lz_64.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_64.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_64.ratio_25
  value: 0.8262574807612953
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_25
  value: 1.3234115756619513
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: -0.6478726866174128
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_25
  value: 0.8512690997309993
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: -0.8307961585391491
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_25
  value: 1.6674826506438634
  stderr: 1.0
- name: centre_gamma.elastic.lz_128.ratio_1
  value: 0.9972476110741624
  stderr: 0.0013543092701951828
- name: bulk_gamma.elastic.lz_128.ratio_1
  value: 1.0001115992925118
  stderr: 0.0007942558125464735
- name: heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: 0.500931949921061
  stderr: 0.0004886833266191171
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_1
  value: 0.0009319499210610482
  stderr: 0.0004886833266191171
- name: peak_area_fraction.elastic.lz_128.ratio_1
  value: 0.11600997265288664
  stderr: 0.0001443073292561054
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: 0.65543053857344
  stderr: 0.003178364178288626
- name: recollision_fraction.elastic.lz_128.ratio_1
  value: 0.08474505208333333
  stderr: 0.000051864267721091366
- name: sampled_collisions.elastic.lz_128.ratio_1
  value: 38400000.0
  stderr: 0.0
- name: regime.elastic.lz_128.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_128.ratio_1
  value: -0.1083981461793886
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_1
  value: 0.32972460179713065
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: -1.514597063564516
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_1
  value: 0.781103876425495
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: -0.6665472661510619
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_1
  value: -1.618672606248862
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_128.ratio_1
  value: 41.38616030493707
  stderr: 0.0
- name: centre_gamma.elastic.lz_128.ratio_25
  value: 1.0015011456179705
  stderr: 0.0017534431471076298
- name: bulk_gamma.elastic.lz_128.ratio_25
  value: 0.9970044762092828
  stderr: 0.0005779591304309367
- name: heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: 0.5151888119919313
  stderr: 0.0007227648822029832
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_25
  value: 0.015188811991931339
  stderr: 0.0007227648822029832
- name: peak_area_fraction.elastic.lz_128.ratio_25
  value: 0.16781234105627682
  stderr: 0.0005279161477864178
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: 0.6707198894108963
  stderr: 0.00448964645860897
- name: recollision_fraction.elastic.lz_128.ratio_25
  value: 0.08623447916666667
  stderr: 0.00005424206348299129
- name: sampled_collisions.elastic.lz_128.ratio_25
  value: 38400000.0
  stderr: 0.0
- name: regime.elastic.lz_128.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_128.ratio_25
  value: 1.0388058455986215
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_25
  value: -0.042993476572785835
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: -1.939894641183996
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_25
  value: -0.434076706615695
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: 0.13999823378358417
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_25
  value: -0.3579505766690724
  stderr: 1.0
- name: centre_gamma_spread.elastic.lz_16.ratio_25_minus_ratio_1
  value: -0.279518077247767
  stderr: 0.002651633732867467
- name: centre_gamma_spread.elastic.lz_32.ratio_25_minus_ratio_1
  value: -0.0648603442186717
  stderr: 0.002951167866055068
- name: centre_gamma_spread.elastic.lz_64.ratio_25_minus_ratio_1
  value: -0.005172245722403823
  stderr: 0.0025040810419243117
- name: centre_gamma_spread.elastic.lz_128.ratio_25_minus_ratio_1
  value: 0.004253534543808168
  stderr: 0.0022155623370772753
- name: spread_fit.elastic.points
  value: 4.0
  stderr: 0.0
- name: spread_fit.elastic.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.elastic.limit
  value: 0.010605176023958718
  stderr: 0.0025429124215768074
- name: spread_fit.elastic.amplitude
  value: -69.20424076253684
  stderr: 14.794844310517488
- name: spread_fit.elastic.exponent
  value: 1.9743319450419128
  stderr: 0.0788570342659758
- name: spread_fit.elastic.chi2
  value: 2.251935068014547
  stderr: 0.0
- name: spread_fit.elastic.dof
  value: 1.0
  stderr: 0.0
- name: spread_fit.elastic.p_value
  value: 0.13344743565568173
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.limit
  value: 0.9987913608915558
  stderr: 0.0013552960008792864
- name: centre_gamma_fit.elastic.ratio_1.amplitude
  value: -23.436591339311047
  stderr: 68.91428443680039
- name: centre_gamma_fit.elastic.ratio_1.exponent
  value: 2.5006675991790637
  stderr: 1.0727337951765246
- name: centre_gamma_fit.elastic.ratio_1.chi2
  value: 4.4283932070819
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.p_value
  value: 0.035345767745987036
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.limit
  value: 1.0101826504783622
  stderr: 0.001906126395038653
- name: centre_gamma_fit.elastic.ratio_25.amplitude
  value: -71.64854928022521
  stderr: 8.376906872150517
- name: centre_gamma_fit.elastic.ratio_25.exponent
  value: 1.958438942581191
  stderr: 0.043102798558899896
- name: centre_gamma_fit.elastic.ratio_25.chi2
  value: 14.617228348432665
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.p_value
  value: 0.0001317049754002468
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_32.ratio_1
  value: 0.9974203542461911
  stderr: 0.001406920454131376
- name: bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: 0.9983231597604028
  stderr: 0.0004651643700100444
- name: heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: 0.4993410357012946
  stderr: 0.00025117119574775477
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_32.ratio_1
  value: -0.0006589642987053779
  stderr: 0.00025117119574775477
- name: peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.10551345384580159
  stderr: 0.00003591423310402794
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: 0.6559887205196158
  stderr: 0.006479949038307006
- name: recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.08276552083333333
  stderr: 0.00014558856478423207
- name: sampled_collisions.elastic_maxwell.lz_32.ratio_1
  value: 9600000.0
  stderr: 0.0
- name: regime.elastic_maxwell.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic_maxwell.lz_32.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic_maxwell.lz_32.ratio_1
  value: 0.7951136367283692
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: 0.4814969062747236
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: -0.09800673021683397
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: -1.0021689139480012
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: -0.7002961056629864
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.08092990658235695
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_32.ratio_1
  value: 3.4768194919815847
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_128.ratio_1
  value: 1.0032766653902119
  stderr: 0.0021363114280096994
- name: bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: 0.9999176439644356
  stderr: 0.0006751862441479922
- name: heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: 0.5002579896007195
  stderr: 0.0005920400578076473
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_128.ratio_1
  value: 0.0002579896007195437
  stderr: 0.0005920400578076473
- name: peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.10368811749788372
  stderr: 0.00015226307387427492
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: 0.6621139029120751
  stderr: 0.006859094426462661
- name: recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.08506825520833333
  stderr: 0.000043193831253741965
- name: sampled_collisions.elastic_maxwell.lz_128.ratio_1
  value: 38400000.0
  stderr: 0.0
- name: regime.elastic_maxwell.lz_128.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic_maxwell.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic_maxwell.lz_128.ratio_1
  value: -0.14155070735070704
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: 0.5744137322049169
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: -1.2280179054459204
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: -0.5500025354232593
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: 0.6296515496774399
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: 1.777181293272977
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_128.ratio_1
  value: 4.7883802031692255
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
  value: 1.0642657987602369
  stderr: 0.01568806940296263
- name: bulk_gamma.lx_24.lz_128.ratio_1
  value: 1.2400635318135684
  stderr: 0.016017132076355252
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: 0.5728822528526666
  stderr: 0.0004821428692800398
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_1
  value: 0.07288225285266658
  stderr: 0.0004821428692800398
- name: peak_area_fraction.lx_24.lz_128.ratio_1
  value: 0.3089201855666826
  stderr: 0.004088016415999738
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: 1.014415757091936
  stderr: 0.01365695415704905
- name: recollision_fraction.lx_24.lz_128.ratio_1
  value: 0.14682166666666666
  stderr: 0.0001314478384234236
- name: sampled_collisions.lx_24.lz_128.ratio_1
  value: 19200000.0
  stderr: 0.0
- name: regime.lx_24.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationary.lx_24.lz_128.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.lx_24.lz_128.ratio_1
  value: 0.6642794986591933
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_1
  value: 0.354084307883083
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: -1.2810705938380966
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_1
  value: -0.4951215121632915
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: -0.6286535074443745
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_1
  value: 3.312209624613906
  stderr: 1.0
- name: equipartition_max_abs_z.lx_24.lz_128.ratio_1
  value: 28.288836350041425
  stderr: 0.0
- name: centre_gamma.lx_24.lz_128.ratio_25
  value: 0.9637777713071866
  stderr: 0.02340876092382524
- name: bulk_gamma.lx_24.lz_128.ratio_25
  value: 1.1090975827529492
  stderr: 0.017171004805084652
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: 0.5828688253476154
  stderr: 0.0005066608637326767
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_25
  value: 0.08286882534761542
  stderr: 0.0005066608637326767
- name: peak_area_fraction.lx_24.lz_128.ratio_25
  value: 0.17705719940506318
  stderr: 0.0036512931771489144
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: 0.9581939406229176
  stderr: 0.012728124158003179
- name: recollision_fraction.lx_24.lz_128.ratio_25
  value: 0.1448440625
  stderr: 0.0002177548188865484
- name: sampled_collisions.lx_24.lz_128.ratio_25
  value: 19200000.0
  stderr: 0.0
- name: regime.lx_24.lz_128.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.lx_24.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.lx_24.lz_128.ratio_25
  value: 0.29426492504658064
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_25
  value: 0.6770092296035711
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: -0.1895669458004927
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_25
  value: -0.6250789840022354
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: -1.0226832920955669
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_25
  value: 0.7162867920715729
  stderr: 1.0
- name: centre_gamma_spread.lx_24.lz_128.ratio_25_minus_ratio_1
  value: -0.1004880274530503
  stderr: 0.028179524651437606
- name: spread_fit.lx_24.points
  value: 0.0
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
  value: 1.0076627123701523
  stderr: 0.0055859669238666415
- name: bulk_gamma.lx_96.lz_128.ratio_1
  value: 1.0841660144813545
  stderr: 0.003637992038801412
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: 0.5578379286491816
  stderr: 0.0003825188494670545
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_1
  value: 0.05783792864918158
  stderr: 0.0003825188494670545
- name: peak_area_fraction.lx_96.lz_128.ratio_1
  value: 0.35753083816473424
  stderr: 0.002128565489274223
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: 28.26590073983055
  stderr: 0.8024632926320729
- name: recollision_fraction.lx_96.lz_128.ratio_1
  value: 0.15636100260416666
  stderr: 0.0002262321251406302
- name: sampled_collisions.lx_96.lz_128.ratio_1
  value: 76800000.0
  stderr: 0.0
- name: regime.lx_96.lz_128.ratio_1
  value: 2.0
  stderr: 0.0
- name: stationary.lx_96.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.lx_96.lz_128.ratio_1
  value: 0.11973554231222448
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_1
  value: -0.6290091074019803
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: 0.7711316330245431
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_1
  value: 0.33609015041504375
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: 1.9651650979581345
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_1
  value: 1.5926462464237792
  stderr: 1.0
- name: equipartition_max_abs_z.lx_96.lz_128.ratio_1
  value: 34.94381499650806
  stderr: 0.0
- name: centre_gamma.lx_96.lz_128.ratio_25
  value: 0.97802509169539
  stderr: 0.007496991032956261
- name: bulk_gamma.lx_96.lz_128.ratio_25
  value: 1.020131775670659
  stderr: 0.0033954110154931407
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: 0.5702611848035233
  stderr: 0.00022820235165381362
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_25
  value: 0.07026118480352328
  stderr: 0.00022820235165381362
- name: peak_area_fraction.lx_96.lz_128.ratio_25
  value: 0.2358019240460712
  stderr: 0.0013182562568626204
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: 45.125792881073025
  stderr: 1.5285912966656883
- name: recollision_fraction.lx_96.lz_128.ratio_25
  value: 0.14864263020833332
  stderr: 0.00044430103721629095
- name: sampled_collisions.lx_96.lz_128.ratio_25
  value: 76800000.0
  stderr: 0.0
- name: regime.lx_96.lz_128.ratio_25
  value: 2.0
  stderr: 0.0
- name: stationary.lx_96.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.lx_96.lz_128.ratio_25
  value: -0.9351391145781894
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_25
  value: -1.298668867449077
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: -0.2716664232067449
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_25
  value: 1.3270214286415776
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: 0.06537778081519063
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_25
  value: -0.13876317764388846
  stderr: 1.0
- name: centre_gamma_spread.lx_96.lz_128.ratio_25_minus_ratio_1
  value: -0.029637620674762277
  stderr: 0.009349219273434479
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
  value: 0.9099663105990985
  stderr: 0.002303077692965328
- name: bulk_gamma.maxwell.lz_32.ratio_1
  value: 0.9213169940509303
  stderr: 0.0012670654848868103
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: 0.5252704284637645
  stderr: 0.0003579849949695909
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_1
  value: 0.025270428463764483
  stderr: 0.0003579849949695909
- name: peak_area_fraction.maxwell.lz_32.ratio_1
  value: 0.12574079692628734
  stderr: 0.00027420333564577717
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: 0.8685990064827709
  stderr: 0.0051816855766717755
- name: recollision_fraction.maxwell.lz_32.ratio_1
  value: 0.08877770833333333
  stderr: 0.00007124612736621226
- name: sampled_collisions.maxwell.lz_32.ratio_1
  value: 9600000.0
  stderr: 0.0
- name: regime.maxwell.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.maxwell.lz_32.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.maxwell.lz_32.ratio_1
  value: 0.09597058179827989
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_1
  value: -0.11593258321299203
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: 0.27046915460757015
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_1
  value: -0.20230925786624773
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: -1.9955975293820174
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_1
  value: -1.4295955874866384
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_32.ratio_1
  value: 59.09076293743719
  stderr: 0.0
- name: centre_gamma.maxwell.lz_32.ratio_25
  value: 0.7890663981007189
  stderr: 0.0012135955079733021
- name: bulk_gamma.maxwell.lz_32.ratio_25
  value: 0.75485923652261
  stderr: 0.0006441416683391209
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: 0.5669024125447094
  stderr: 0.00033648560193490375
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_25
  value: 0.06690241254470941
  stderr: 0.00033648560193490375
- name: peak_area_fraction.maxwell.lz_32.ratio_25
  value: 0.11845413104056145
  stderr: 0.00025296523070823346
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: 1.1752464432702214
  stderr: 0.008722565702697666
- name: recollision_fraction.maxwell.lz_32.ratio_25
  value: 0.09044197916666667
  stderr: 0.000059882270721192514
- name: sampled_collisions.maxwell.lz_32.ratio_25
  value: 9600000.0
  stderr: 0.0
- name: regime.maxwell.lz_32.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.maxwell.lz_32.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.maxwell.lz_32.ratio_25
  value: 1.972697200767218
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_25
  value: 0.7981682439061456
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: 0.77400996086802
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_25
  value: -0.6200185361351738
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: -0.6269954409498976
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_25
  value: 0.21683600869302447
  stderr: 1.0
- name: centre_gamma.maxwell.lz_128.ratio_1
  value: 0.9502569299635966
  stderr: 0.006500432034553097
- name: bulk_gamma.maxwell.lz_128.ratio_1
  value: 1.0833924771569878
  stderr: 0.005328400201613561
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: 0.5603305561577624
  stderr: 0.0002820461390910257
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_1
  value: 0.060330556157762394
  stderr: 0.0002820461390910257
- name: peak_area_fraction.maxwell.lz_128.ratio_1
  value: 0.3644382264603717
  stderr: 0.0019647360003228337
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: 5.190632181513914
  stderr: 0.17664174378942837
- name: recollision_fraction.maxwell.lz_128.ratio_1
  value: 0.151793828125
  stderr: 0.00013058004049827638
- name: sampled_collisions.maxwell.lz_128.ratio_1
  value: 38400000.0
  stderr: 0.0
- name: regime.maxwell.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationary.maxwell.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.maxwell.lz_128.ratio_1
  value: 0.3996995537443869
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_1
  value: -0.7859964685459536
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: 2.4033352044365532
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_1
  value: 2.20093715447151
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: -0.9118953392234386
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_1
  value: -1.5529986040026298
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_128.ratio_1
  value: 28.91179357188798
  stderr: 0.0
- name: centre_gamma.maxwell.lz_128.ratio_25
  value: 0.9404202624635004
  stderr: 0.01143102971779006
- name: bulk_gamma.maxwell.lz_128.ratio_25
  value: 1.058240714949931
  stderr: 0.0049087782094609555
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: 0.5761733108744598
  stderr: 0.0005155344900337469
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_25
  value: 0.07617331087445978
  stderr: 0.0005155344900337469
- name: peak_area_fraction.maxwell.lz_128.ratio_25
  value: 0.20976564214478927
  stderr: 0.0020365340006014334
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: 6.993136002017468
  stderr: 0.12175372000866189
- name: recollision_fraction.maxwell.lz_128.ratio_25
  value: 0.14299361979166667
  stderr: 0.0002744382817699401
- name: sampled_collisions.maxwell.lz_128.ratio_25
  value: 38400000.0
  stderr: 0.0
- name: regime.maxwell.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationary.maxwell.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.maxwell.lz_128.ratio_25
  value: -1.3469723521846881
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_25
  value: -0.7798999839529072
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: 0.1325627370687812
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_25
  value: 0.4758740517357751
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: 0.43020498992628625
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_25
  value: -0.5011488607028678
  stderr: 1.0
- name: centre_gamma_spread.maxwell.lz_32.ratio_25_minus_ratio_1
  value: -0.12089991249837961
  stderr: 0.0026032635127484645
- name: centre_gamma_spread.maxwell.lz_128.ratio_25_minus_ratio_1
  value: -0.009836667500096152
  stderr: 0.013150059203092724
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
