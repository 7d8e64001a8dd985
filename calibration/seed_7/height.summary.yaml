target: height
quality: paper
seed: 17783921313242284076
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 16
scene: paper/scenes/height.yaml
overrides:
- seed=17783921313242284076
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
  lx: 48.0
statistics:
- name: cooling_gamma_garzo_dufty
  value: 0.8778930438040193
  stderr: 0.0
  headline: true
- name: centre_gamma.main.lz_16.ratio_1
  value: 0.9101086713052451
  stderr: 0.002683012505997835
  headline: true
- name: bulk_gamma.main.lz_16.ratio_1
  value: 0.9124163494634294
  stderr: 0.002377542083836594
- name: heavy_share_of_central_half.main.lz_16.ratio_1
  value: 0.5074882741197031
  stderr: 0.00046563864450847495
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_1
  value: 0.007488274119703098
  stderr: 0.00046563864450847495
- name: peak_area_fraction.main.lz_16.ratio_1
  value: 0.10759359641931936
  stderr: 0.00019689397338579494
- name: transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: 0.8271736312997393
  stderr: 0.007671419237629182
- name: recollision_fraction.main.lz_16.ratio_1
  value: 0.08067
  stderr: 0.00022017753779200126
- name: sampled_collisions.main.lz_16.ratio_1
  value: 2400000.0
  stderr: 0.0
- name: regime.main.lz_16.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_16.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_16.ratio_1
  value: 0.7971293017879304
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_1
  value: 0.9181333261346303
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_1
  value: 2.469353388828112
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_1
  value: 1.634865039951463
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: 0.6323590538852621
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_1
  value: 0.2449032632684775
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_16.ratio_1
  value: 28.530809544204956
  stderr: 0.0
- name: centre_gamma.main.lz_16.ratio_5
  value: 0.7172735005453164
  stderr: 0.0026721810834324134
  headline: true
- name: bulk_gamma.main.lz_16.ratio_5
  value: 0.6995216192460476
  stderr: 0.0019653213744596585
- name: heavy_share_of_central_half.main.lz_16.ratio_5
  value: 0.5375554092311551
  stderr: 0.0004927286977964978
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_5
  value: 0.03755540923115508
  stderr: 0.0004927286977964978
- name: peak_area_fraction.main.lz_16.ratio_5
  value: 0.11098693294855959
  stderr: 0.00017096947652428922
- name: transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: 0.973154824439344
  stderr: 0.009339675011336528
- name: recollision_fraction.main.lz_16.ratio_5
  value: 0.08401708333333334
  stderr: 0.0001745713997512511
- name: sampled_collisions.main.lz_16.ratio_5
  value: 2400000.0
  stderr: 0.0
- name: regime.main.lz_16.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_16.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_16.ratio_5
  value: -2.478767287313367
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_5
  value: -2.8359448213004868
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_5
  value: -1.6590512923672467
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_5
  value: 0.8628831037026463
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: -0.6361416450009996
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_5
  value: -2.175275127137328
  stderr: 1.0
- name: centre_gamma.main.lz_16.ratio_25
  value: 0.605232723207369
  stderr: 0.002422305964158761
  headline: true
- name: bulk_gamma.main.lz_16.ratio_25
  value: 0.5804010480500704
  stderr: 0.0019169425459693737
- name: heavy_share_of_central_half.main.lz_16.ratio_25
  value: 0.5723168591324606
  stderr: 0.0003015808031321364
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_25
  value: 0.07231685913246055
  stderr: 0.0003015808031321364
- name: peak_area_fraction.main.lz_16.ratio_25
  value: 0.125502303336519
  stderr: 0.00028880042834794427
- name: transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: 1.1507770524207388
  stderr: 0.011052129324204315
- name: recollision_fraction.main.lz_16.ratio_25
  value: 0.0866875
  stderr: 0.0001732893907974835
- name: sampled_collisions.main.lz_16.ratio_25
  value: 2400000.0
  stderr: 0.0
- name: regime.main.lz_16.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_16.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_16.ratio_25
  value: 0.9150417098877383
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_25
  value: 0.9856466321945014
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_25
  value: 1.1791147733225955
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_25
  value: 0.5576841300932295
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: -0.34390755022250247
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_25
  value: 0.37461334656999074
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_1
  value: 0.8985705192634095
  stderr: 0.003290243062935182
  headline: true
- name: bulk_gamma.main.lz_32.ratio_1
  value: 0.9067060893387989
  stderr: 0.0018817821835284579
- name: heavy_share_of_central_half.main.lz_32.ratio_1
  value: 0.5255927193210149
  stderr: 0.0005331443605464452
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_1
  value: 0.025592719321014923
  stderr: 0.0005331443605464452
- name: peak_area_fraction.main.lz_32.ratio_1
  value: 0.12015878210292741
  stderr: 0.00019867942125991692
- name: transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 0.9205123755674208
  stderr: 0.011121911625506794
- name: recollision_fraction.main.lz_32.ratio_1
  value: 0.08678
  stderr: 0.0001077638879938709
- name: sampled_collisions.main.lz_32.ratio_1
  value: 4800000.0
  stderr: 0.0
- name: regime.main.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_32.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_32.ratio_1
  value: 0.6442825291517708
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_1
  value: 2.047825995660841
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_1
  value: -1.0140394081319053
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_1
  value: 0.5337950587082549
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 0.06004278291333145
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_1
  value: 1.1928003268207241
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_32.ratio_1
  value: 37.36776161497038
  stderr: 0.0
- name: centre_gamma.main.lz_32.ratio_5
  value: 0.8313621664662676
  stderr: 0.0020532398473568215
  headline: true
- name: bulk_gamma.main.lz_32.ratio_5
  value: 0.8171073451224632
  stderr: 0.0014455304078135913
- name: heavy_share_of_central_half.main.lz_32.ratio_5
  value: 0.5421308846491016
  stderr: 0.00047248703149974086
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_5
  value: 0.04213088464910164
  stderr: 0.00047248703149974086
- name: peak_area_fraction.main.lz_32.ratio_5
  value: 0.113713722499977
  stderr: 0.00012223765827170996
- name: transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 1.0565894813135963
  stderr: 0.008090074729870604
- name: recollision_fraction.main.lz_32.ratio_5
  value: 0.08800291666666667
  stderr: 0.00011377482431605046
- name: sampled_collisions.main.lz_32.ratio_5
  value: 4800000.0
  stderr: 0.0
- name: regime.main.lz_32.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_32.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_32.ratio_5
  value: -0.3189035301667253
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_5
  value: -0.7131798072586457
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_5
  value: 1.3715346587085215
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_5
  value: 0.7098079332728925
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: -1.4318924820818533
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_5
  value: 0.06775412084152949
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_25
  value: 0.7851272713912052
  stderr: 0.00188283725817387
  headline: true
- name: bulk_gamma.main.lz_32.ratio_25
  value: 0.7577048507536487
  stderr: 0.0015532921873141132
- name: heavy_share_of_central_half.main.lz_32.ratio_25
  value: 0.5648098065981616
  stderr: 0.0005054349917519786
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_25
  value: 0.0648098065981616
  stderr: 0.0005054349917519786
- name: peak_area_fraction.main.lz_32.ratio_25
  value: 0.12440312491097968
  stderr: 0.0003715225439543365
- name: transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: 1.2189714020605054
  stderr: 0.013591284892404439
- name: recollision_fraction.main.lz_32.ratio_25
  value: 0.08941625
  stderr: 0.0001805928700758206
- name: sampled_collisions.main.lz_32.ratio_25
  value: 4800000.0
  stderr: 0.0
- name: regime.main.lz_32.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_32.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_32.ratio_25
  value: -0.8826358231819882
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_25
  value: -0.6514164001896919
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_25
  value: 1.1688471224961454
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_25
  value: -0.8676197567044812
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: -1.9571215150421182
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_25
  value: -1.1468005814574636
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_1
  value: 0.8746646517821577
  stderr: 0.0023572335948227724
  headline: true
- name: bulk_gamma.main.lz_64.ratio_1
  value: 0.9184190829833662
  stderr: 0.0023362904234202966
- name: heavy_share_of_central_half.main.lz_64.ratio_1
  value: 0.556563885133294
  stderr: 0.0004796905972028591
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_1
  value: 0.05656388513329402
  stderr: 0.0004796905972028591
- name: peak_area_fraction.main.lz_64.ratio_1
  value: 0.17421082143066138
  stderr: 0.0004371765267270344
- name: transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: 1.5909163199860497
  stderr: 0.02324847668579813
- name: recollision_fraction.main.lz_64.ratio_1
  value: 0.10023864583333333
  stderr: 0.00009493982240594419
- name: sampled_collisions.main.lz_64.ratio_1
  value: 9600000.0
  stderr: 0.0
- name: regime.main.lz_64.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_64.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_64.ratio_1
  value: 0.14345944643246922
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_1
  value: -0.48505164135336126
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_1
  value: -0.15052691036786506
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_1
  value: -1.3747154017449017
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: 0.8385991871364119
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_1
  value: -0.18961618056250587
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_64.ratio_1
  value: 68.9082637239452
  stderr: 0.0
- name: centre_gamma.main.lz_64.ratio_5
  value: 0.8508846935430605
  stderr: 0.002572301940343748
  headline: true
- name: bulk_gamma.main.lz_64.ratio_5
  value: 0.870215140598622
  stderr: 0.0014096480566496688
- name: heavy_share_of_central_half.main.lz_64.ratio_5
  value: 0.5637553639346063
  stderr: 0.0005661243183553281
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_5
  value: 0.06375536393460635
  stderr: 0.0005661243183553281
- name: peak_area_fraction.main.lz_64.ratio_5
  value: 0.1617852119924475
  stderr: 0.00039822737705427286
- name: transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: 1.7538322540833864
  stderr: 0.03828775334717761
- name: recollision_fraction.main.lz_64.ratio_5
  value: 0.09933729166666666
  stderr: 0.0000863751607974062
- name: sampled_collisions.main.lz_64.ratio_5
  value: 9600000.0
  stderr: 0.0
- name: regime.main.lz_64.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_64.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_64.ratio_5
  value: 0.47917463503839014
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_5
  value: -0.2827713125156501
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_5
  value: -0.24644742111701295
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_5
  value: -0.9012743871746611
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: -0.5542485171206984
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_5
  value: 1.1877244195148604
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_25
  value: 0.8247329394780037
  stderr: 0.003603105228218954
  headline: true
- name: bulk_gamma.main.lz_64.ratio_25
  value: 0.8207698255824171
  stderr: 0.0019983542049124936
- name: heavy_share_of_central_half.main.lz_64.ratio_25
  value: 0.574129910103971
  stderr: 0.0004463633037122453
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_25
  value: 0.07412991010397096
  stderr: 0.0004463633037122453
- name: peak_area_fraction.main.lz_64.ratio_25
  value: 0.13494161652691253
  stderr: 0.00037201191153995875
- name: transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 1.6460156835470194
  stderr: 0.026801589837609673
- name: recollision_fraction.main.lz_64.ratio_25
  value: 0.09558635416666666
  stderr: 0.0001147098007887327
- name: sampled_collisions.main.lz_64.ratio_25
  value: 9600000.0
  stderr: 0.0
- name: regime.main.lz_64.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_64.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_64.ratio_25
  value: 2.0180616093131283
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_25
  value: 0.6725526689036893
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_25
  value: -1.1743330368761709
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_25
  value: 0.10900909128671622
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 0.5896970578540954
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_25
  value: -0.8710310605312291
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_1
  value: 0.9560766754795842
  stderr: 0.008520845668288111
  headline: true
- name: bulk_gamma.main.lz_128.ratio_1
  value: 1.0859818058813349
  stderr: 0.007369099159697384
- name: heavy_share_of_central_half.main.lz_128.ratio_1
  value: 0.5631122396030973
  stderr: 0.0005217271160320491
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_1
  value: 0.06311223960309731
  stderr: 0.0005217271160320491
- name: peak_area_fraction.main.lz_128.ratio_1
  value: 0.34940747060784216
  stderr: 0.0033436904522659507
- name: transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 5.486718933625736
  stderr: 0.1992215702362868
- name: recollision_fraction.main.lz_128.ratio_1
  value: 0.14985958333333332
  stderr: 0.00028303926733202914
- name: sampled_collisions.main.lz_128.ratio_1
  value: 19200000.0
  stderr: 0.0
- name: regime.main.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_128.ratio_1
  value: 0.1536574013419057
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_1
  value: 0.7672771736470814
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_1
  value: 0.48614493670394754
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_1
  value: -0.11873017146994337
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: -0.46666945607352545
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_1
  value: -0.5994549865544574
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_128.ratio_1
  value: 20.756001495504634
  stderr: 0.0
- name: centre_gamma.main.lz_128.ratio_5
  value: 0.970132130791514
  stderr: 0.012967504506435794
  headline: true
- name: bulk_gamma.main.lz_128.ratio_5
  value: 1.0815621057137277
  stderr: 0.008639134550458553
- name: heavy_share_of_central_half.main.lz_128.ratio_5
  value: 0.568762210522218
  stderr: 0.0004747656864606667
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_5
  value: 0.06876221052221798
  stderr: 0.0004747656864606667
- name: peak_area_fraction.main.lz_128.ratio_5
  value: 0.31820762961980087
  stderr: 0.0031152794520822296
- name: transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: 5.657888928344767
  stderr: 0.16512470328199114
- name: recollision_fraction.main.lz_128.ratio_5
  value: 0.14834578125
  stderr: 0.00021530351730644223
- name: sampled_collisions.main.lz_128.ratio_5
  value: 19200000.0
  stderr: 0.0
- name: regime.main.lz_128.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_128.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_128.ratio_5
  value: -0.2702855415978059
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_5
  value: -0.7385628721029374
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_5
  value: 0.35066617609716266
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_5
  value: 0.09923668353619533
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: -0.591953383614856
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_5
  value: 0.06194094881440894
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_25
  value: 0.9050145732045369
  stderr: 0.009171678342956647
  headline: true
- name: bulk_gamma.main.lz_128.ratio_25
  value: 1.0236022838002121
  stderr: 0.009447919138178088
- name: heavy_share_of_central_half.main.lz_128.ratio_25
  value: 0.5762097660839903
  stderr: 0.000617381787048849
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_25
  value: 0.07620976608399033
  stderr: 0.000617381787048849
- name: peak_area_fraction.main.lz_128.ratio_25
  value: 0.198045804898313
  stderr: 0.004903445736345831
- name: transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 7.009725406957055
  stderr: 0.32525321557786624
- name: recollision_fraction.main.lz_128.ratio_25
  value: 0.14243114583333333
  stderr: 0.00037162054300095423
- name: sampled_collisions.main.lz_128.ratio_25
  value: 19200000.0
  stderr: 0.0
- name: regime.main.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_128.ratio_25
  value: -0.6156453629799932
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_25
  value: -0.6645565705802573
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_25
  value: -0.886640988520098
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_25
  value: 0.16170465549686705
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 1.0458489142832237
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_25
  value: -0.11099175094056239
  stderr: 1.0
- name: centre_gamma_spread.main.lz_16.ratio_25_minus_ratio_1
  value: -0.3048759480978761
  stderr: 0.0036147091572268837
- name: centre_gamma_spread.main.lz_32.ratio_25_minus_ratio_1
  value: -0.11344324787220428
  stderr: 0.0037908805776443
- name: centre_gamma_spread.main.lz_64.ratio_25_minus_ratio_1
  value: -0.04993171230415394
  stderr: 0.004305684324956934
- name: centre_gamma_spread.main.lz_128.ratio_25_minus_ratio_1
  value: -0.05106210227504726
  stderr: 0.012518965393731395
- name: spread_fit.main.points
  value: 4.0
  stderr: 0.0
- name: spread_fit.main.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.main.limit
  value: -0.02663294746659786
  stderr: 0.0088325774286298
  headline: true
- name: spread_fit.main.amplitude
  value: -30.919162665391113
  stderr: 11.587064804064292
- name: spread_fit.main.exponent
  value: 1.6988359797683383
  stderr: 0.14462142818270043
- name: spread_fit.main.chi2
  value: 2.2968422970549844
  stderr: 0.0
- name: spread_fit.main.dof
  value: 1.0
  stderr: 0.0
- name: spread_fit.main.p_value
  value: 0.12963731094583522
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.limit
  value: 0.8809315934449338
  stderr: 0.006007801453022577
- name: centre_gamma_fit.main.ratio_1.amplitude
  value: 2.9438652467098776
  stderr: 7.805887618824205
- name: centre_gamma_fit.main.ratio_1.exponent
  value: 1.655131333816572
  stderr: 1.0166197806264383
- name: centre_gamma_fit.main.ratio_1.chi2
  value: 97.50963185752033
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.p_value
  value: 5.359493117157998e-23
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.limit
  value: 0.8657755796228157
  stderr: 0.0045960442400281
- name: centre_gamma_fit.main.ratio_5.amplitude
  value: -43.281854180310205
  stderr: 21.60500304699907
- name: centre_gamma_fit.main.ratio_5.exponent
  value: 2.0474269455556726
  stderr: 0.18876300292626094
- name: centre_gamma_fit.main.ratio_5.chi2
  value: 73.73956128723768
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.p_value
  value: 8.913441178505312e-18
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.limit
  value: 0.8607482489354945
  stderr: 0.006537764350785171
- name: centre_gamma_fit.main.ratio_25.amplitude
  value: -30.585265797211836
  stderr: 8.02366637489336
- name: centre_gamma_fit.main.ratio_25.exponent
  value: 1.7262822783082554
  stderr: 0.1025023522159196
- name: centre_gamma_fit.main.ratio_25.chi2
  value: 44.3903819939374
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.p_value
  value: 2.690054612797683e-11
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_1
  value: 0.974118924105465
  stderr: 0.002558625553314456
- name: bulk_gamma.elastic.lz_16.ratio_1
  value: 0.9731745373463566
  stderr: 0.0017883534526446192
- name: heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 0.5018119962053833
  stderr: 0.0005630601571730033
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_1
  value: 0.0018119962053833039
  stderr: 0.0005630601571730033
- name: peak_area_fraction.elastic.lz_16.ratio_1
  value: 0.11338458935527339
  stderr: 0.0002042116378815958
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: 0.7166181662803457
  stderr: 0.00550376454637897
- name: recollision_fraction.elastic.lz_16.ratio_1
  value: 0.0778025
  stderr: 0.00024064410097347772
- name: sampled_collisions.elastic.lz_16.ratio_1
  value: 2400000.0
  stderr: 0.0
- name: regime.elastic.lz_16.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_16.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_16.ratio_1
  value: 0.6506551593991089
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_1
  value: 0.8610893797834457
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 0.05483515423930817
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_1
  value: 0.275914287305526
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: 1.7132683503631383
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_1
  value: -0.17728148377802125
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_16.ratio_1
  value: 24.845048205480495
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_5
  value: 0.8053296902234697
  stderr: 0.0019224584002436058
- name: bulk_gamma.elastic.lz_16.ratio_5
  value: 0.7849107897675529
  stderr: 0.0014899212006211464
- name: heavy_share_of_central_half.elastic.lz_16.ratio_5
  value: 0.5362972546989616
  stderr: 0.00040816513145907794
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_5
  value: 0.03629725469896161
  stderr: 0.00040816513145907794
- name: peak_area_fraction.elastic.lz_16.ratio_5
  value: 0.11731400656308182
  stderr: 0.00019318156090365033
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_5
  value: 0.7972957270196184
  stderr: 0.00553645637633773
- name: recollision_fraction.elastic.lz_16.ratio_5
  value: 0.08112125
  stderr: 0.00017729784393207652
- name: sampled_collisions.elastic.lz_16.ratio_5
  value: 2400000.0
  stderr: 0.0
- name: regime.elastic.lz_16.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_16.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_16.ratio_5
  value: -0.3513855801054782
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_5
  value: -0.6835185364501225
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_5
  value: -0.25242967169178554
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_5
  value: -0.19387358210280514
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_5
  value: -0.5366696030207873
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_5
  value: -0.7812293116504048
  stderr: 1.0
- name: centre_gamma.elastic.lz_16.ratio_25
  value: 0.7018536299875275
  stderr: 0.002376868807141958
- name: bulk_gamma.elastic.lz_16.ratio_25
  value: 0.6733375065356344
  stderr: 0.0016687393771416426
- name: heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: 0.5762615327293119
  stderr: 0.0006407033460745959
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_25
  value: 0.07626153272931191
  stderr: 0.0006407033460745959
- name: peak_area_fraction.elastic.lz_16.ratio_25
  value: 0.1305177742483788
  stderr: 0.0002561163511206504
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: 0.9411615543733602
  stderr: 0.008862992514328384
- name: recollision_fraction.elastic.lz_16.ratio_25
  value: 0.08323458333333333
  stderr: 0.00016985638677903645
- name: sampled_collisions.elastic.lz_16.ratio_25
  value: 2400000.0
  stderr: 0.0
- name: regime.elastic.lz_16.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_16.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_16.ratio_25
  value: 0.059346596151533725
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_25
  value: 0.020692091620383476
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: 0.6764029151831026
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_25
  value: -0.2885809819925839
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: -1.8939684026538368
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_25
  value: 1.2438867588616227
  stderr: 1.0
- name: centre_gamma.elastic.lz_32.ratio_1
  value: 0.992584252236779
  stderr: 0.0024571021379428274
- name: bulk_gamma.elastic.lz_32.ratio_1
  value: 0.9896802831955079
  stderr: 0.0013885468536507309
- name: heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: 0.500805560227865
  stderr: 0.0006157415136805616
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_1
  value: 0.0008055602278650431
  stderr: 0.0006157415136805616
- name: peak_area_fraction.elastic.lz_32.ratio_1
  value: 0.11452945261706617
  stderr: 0.00018442212493172762
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: 0.6930584454547561
  stderr: 0.007064290004351677
- name: recollision_fraction.elastic.lz_32.ratio_1
  value: 0.08173333333333334
  stderr: 0.00010125280060141363
- name: sampled_collisions.elastic.lz_32.ratio_1
  value: 4800000.0
  stderr: 0.0
- name: regime.elastic.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_32.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_32.ratio_1
  value: -0.5534319242475378
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_1
  value: 0.7588105974945626
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: 0.1122477371058114
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_1
  value: -0.9639115756003248
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: -0.3907553674843723
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_1
  value: -0.7150060598900748
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_32.ratio_1
  value: 23.673818709778327
  stderr: 0.0
- name: centre_gamma.elastic.lz_32.ratio_5
  value: 0.9595088463444366
  stderr: 0.0016716476944983224
- name: bulk_gamma.elastic.lz_32.ratio_5
  value: 0.9397765150709244
  stderr: 0.001457524583468261
- name: heavy_share_of_central_half.elastic.lz_32.ratio_5
  value: 0.5281056517844063
  stderr: 0.000707576240419263
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_5
  value: 0.02810565178440627
  stderr: 0.000707576240419263
- name: peak_area_fraction.elastic.lz_32.ratio_5
  value: 0.12316006192841211
  stderr: 0.0002467286319699827
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_5
  value: 0.7472578241643825
  stderr: 0.00327908440757004
- name: recollision_fraction.elastic.lz_32.ratio_5
  value: 0.08345625
  stderr: 0.00014518375170541385
- name: sampled_collisions.elastic.lz_32.ratio_5
  value: 4800000.0
  stderr: 0.0
- name: regime.elastic.lz_32.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_32.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_32.ratio_5
  value: 2.535171140563943
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_5
  value: 1.9361793291744733
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_5
  value: 0.4788621667170675
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_5
  value: -0.5886933762327977
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_5
  value: 1.8108817965885522
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_5
  value: -0.7629486943077153
  stderr: 1.0
- name: centre_gamma.elastic.lz_32.ratio_25
  value: 0.925848469184344
  stderr: 0.0018245519255946278
- name: bulk_gamma.elastic.lz_32.ratio_25
  value: 0.9002685051565642
  stderr: 0.001672342608127058
- name: heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 0.555675617936015
  stderr: 0.00039107296693377715
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_25
  value: 0.055675617936015054
  stderr: 0.00039107296693377715
- name: peak_area_fraction.elastic.lz_32.ratio_25
  value: 0.14842345195356427
  stderr: 0.0003844919652151208
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 0.8468103129072257
  stderr: 0.008115178388752316
- name: recollision_fraction.elastic.lz_32.ratio_25
  value: 0.08545479166666667
  stderr: 0.00012679159363929689
- name: sampled_collisions.elastic.lz_32.ratio_25
  value: 4800000.0
  stderr: 0.0
- name: regime.elastic.lz_32.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_32.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_32.ratio_25
  value: -0.22392686807037537
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_25
  value: 1.2178240195606187
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 0.4193866863531606
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_25
  value: -0.08871938104375075
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: -1.0337032002030393
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_25
  value: 1.0804331993889444
  stderr: 1.0
- name: centre_gamma.elastic.lz_64.ratio_1
  value: 0.9979316616324709
  stderr: 0.0026519528263479184
- name: bulk_gamma.elastic.lz_64.ratio_1
  value: 0.9979754116974846
  stderr: 0.0012295503023850704
- name: heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: 0.49925705922532043
  stderr: 0.0006619558465804592
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_1
  value: -0.000742940774679568
  stderr: 0.0006619558465804592
- name: peak_area_fraction.elastic.lz_64.ratio_1
  value: 0.11557570318262804
  stderr: 0.0002930216459618679
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: 0.659013693826837
  stderr: 0.007251888211696398
- name: recollision_fraction.elastic.lz_64.ratio_1
  value: 0.0834965625
  stderr: 0.00009119734258814173
- name: sampled_collisions.elastic.lz_64.ratio_1
  value: 9600000.0
  stderr: 0.0
- name: regime.elastic.lz_64.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_64.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_64.ratio_1
  value: -2.507376146576722
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_1
  value: -1.245332197365343
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: -0.7374623324960274
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_1
  value: 0.6638992613752944
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: 1.1090014876478034
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_1
  value: -2.4676078659538065
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_64.ratio_1
  value: 18.785578503926295
  stderr: 0.0
- name: centre_gamma.elastic.lz_64.ratio_5
  value: 0.9942672909428382
  stderr: 0.003240836739151425
- name: bulk_gamma.elastic.lz_64.ratio_5
  value: 0.9900701712404922
  stderr: 0.001769856444647704
- name: heavy_share_of_central_half.elastic.lz_64.ratio_5
  value: 0.5168837992843539
  stderr: 0.000994774700170855
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_5
  value: 0.016883799284353906
  stderr: 0.000994774700170855
- name: peak_area_fraction.elastic.lz_64.ratio_5
  value: 0.12728916749869498
  stderr: 0.00048471899040639847
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_5
  value: 0.6929451664597498
  stderr: 0.006486535787792582
- name: recollision_fraction.elastic.lz_64.ratio_5
  value: 0.08470010416666666
  stderr: 0.00010854738135414687
- name: sampled_collisions.elastic.lz_64.ratio_5
  value: 9600000.0
  stderr: 0.0
- name: regime.elastic.lz_64.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_64.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_64.ratio_5
  value: -0.7632457335774163
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_5
  value: -0.48210516165033185
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_5
  value: 0.26281065107985846
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_5
  value: 0.8380091803442437
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_5
  value: 0.7489218564527018
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_5
  value: -0.06819531401519344
  stderr: 1.0
- name: centre_gamma.elastic.lz_64.ratio_25
  value: 0.9929135807708664
  stderr: 0.0014563158566362744
- name: bulk_gamma.elastic.lz_64.ratio_25
  value: 0.9854611117245524
  stderr: 0.0010396994889138571
- name: heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: 0.5314133498773986
  stderr: 0.0006472852523670519
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_25
  value: 0.03141334987739863
  stderr: 0.0006472852523670519
- name: peak_area_fraction.elastic.lz_64.ratio_25
  value: 0.16129678179449183
  stderr: 0.00048739823432326744
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: 0.7006704520025465
  stderr: 0.006909458495846072
- name: recollision_fraction.elastic.lz_64.ratio_25
  value: 0.0860290625
  stderr: 0.00008533905264443706
- name: sampled_collisions.elastic.lz_64.ratio_25
  value: 9600000.0
  stderr: 0.0
- name: regime.elastic.lz_64.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_64.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_64.ratio_25
  value: 1.6017032335127421
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_25
  value: 0.3376462376037927
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: -0.36411278752208354
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_25
  value: 0.6046290733577884
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: 0.6537110403588434
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_25
  value: -1.2836076533575709
  stderr: 1.0
- name: centre_gamma_spread.elastic.lz_16.ratio_25_minus_ratio_1
  value: -0.27226529411793743
  stderr: 0.0034922872230728876
- name: centre_gamma_spread.elastic.lz_32.ratio_25_minus_ratio_1
  value: -0.066735783052435
  stderr: 0.003060447785124634
- name: centre_gamma_spread.elastic.lz_64.ratio_25_minus_ratio_1
  value: -0.00501808086160449
  stderr: 0.0030255098194296045
- name: spread_fit.elastic.points
  value: 3.0
  stderr: 0.0
- name: spread_fit.elastic.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.elastic.limit
  value: 0.021468442001309693
  stderr: 0.007259079386315602
- name: spread_fit.elastic.amplitude
  value: -36.125310760290304
  stderr: 11.237486957952507
- name: spread_fit.elastic.exponent
  value: 1.7355893038215708
  stderr: 0.11939826436027379
- name: spread_fit.elastic.chi2
  value: 2.1877238139072558e-29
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
  value: 1.000111488159943
  stderr: 0.005978660129419689
- name: centre_gamma_fit.elastic.ratio_1.amplitude
  value: -3.6957577969028823
  stderr: 10.897425599158714
- name: centre_gamma_fit.elastic.ratio_1.exponent
  value: 1.7879068613743785
  stderr: 1.1325621557989105
- name: centre_gamma_fit.elastic.ratio_1.chi2
  value: 3.7478195324640865e-29
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.dof
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_5.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_5.limit
  value: 1.0043840408390394
  stderr: 0.005548490758511615
- name: centre_gamma_fit.elastic.ratio_5.amplitude
  value: -77.0607080756351
  stderr: 32.29897262060042
- name: centre_gamma_fit.elastic.ratio_5.exponent
  value: 2.149172307043857
  stderr: 0.1601479311217847
- name: centre_gamma_fit.elastic.ratio_5.chi2
  value: 3.693873153244149e-27
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_5.dof
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_5.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.limit
  value: 1.021574365827997
  stderr: 0.0037344902069431974
- name: centre_gamma_fit.elastic.ratio_25.amplitude
  value: -39.786546822402784
  stderr: 6.470396975638754
- name: centre_gamma_fit.elastic.ratio_25.exponent
  value: 1.7398311410666512
  stderr: 0.06178112598449499
- name: centre_gamma_fit.elastic.ratio_25.chi2
  value: 8.751351063587552e-28
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.dof
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_16.ratio_1
  value: 1.0014252165334083
  stderr: 0.0026846422861907483
- name: bulk_gamma.elastic_maxwell.lz_16.ratio_1
  value: 1.00118234446635
  stderr: 0.002017394776042803
- name: heavy_share_of_central_half.elastic_maxwell.lz_16.ratio_1
  value: 0.49971593939548414
  stderr: 0.0006137366935637143
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_16.ratio_1
  value: -0.0002840606045158567
  stderr: 0.0006137366935637143
- name: peak_area_fraction.elastic_maxwell.lz_16.ratio_1
  value: 0.10848671909096548
  stderr: 0.00012583628841963206
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_16.ratio_1
  value: 0.6640888658053083
  stderr: 0.003811368588602903
- name: recollision_fraction.elastic_maxwell.lz_16.ratio_1
  value: 0.07919666666666667
  stderr: 0.00015485357480416663
- name: sampled_collisions.elastic_maxwell.lz_16.ratio_1
  value: 2400000.0
  stderr: 0.0
- name: regime.elastic_maxwell.lz_16.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic_maxwell.lz_16.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic_maxwell.lz_16.ratio_1
  value: 0.9148037989659926
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_16.ratio_1
  value: 0.6402680733883546
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_16.ratio_1
  value: -0.47893579788404006
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_16.ratio_1
  value: 0.0598676379567995
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_16.ratio_1
  value: -0.5640212367848846
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_16.ratio_1
  value: -0.554506863432726
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_16.ratio_1
  value: 2.332285508773323
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_64.ratio_1
  value: 0.9987037106267371
  stderr: 0.0030915748035740508
- name: bulk_gamma.elastic_maxwell.lz_64.ratio_1
  value: 1.0002953781804296
  stderr: 0.001240577122636335
- name: heavy_share_of_central_half.elastic_maxwell.lz_64.ratio_1
  value: 0.4994068673951684
  stderr: 0.0008255596102342736
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_64.ratio_1
  value: -0.0005931326048316254
  stderr: 0.0008255596102342736
- name: peak_area_fraction.elastic_maxwell.lz_64.ratio_1
  value: 0.10449399040778376
  stderr: 0.00023829259676912826
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_64.ratio_1
  value: 0.6598476583255668
  stderr: 0.006949614348120161
- name: recollision_fraction.elastic_maxwell.lz_64.ratio_1
  value: 0.084225625
  stderr: 0.00011003470359559465
- name: sampled_collisions.elastic_maxwell.lz_64.ratio_1
  value: 9600000.0
  stderr: 0.0
- name: regime.elastic_maxwell.lz_64.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic_maxwell.lz_64.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic_maxwell.lz_64.ratio_1
  value: 0.5748006778960809
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_64.ratio_1
  value: 1.3818940498804955
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_64.ratio_1
  value: -0.6813114060778889
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_64.ratio_1
  value: -0.4823677188563029
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_64.ratio_1
  value: -1.030525363861837
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_64.ratio_1
  value: 1.3362519066431469
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_64.ratio_1
  value: 2.6135599209531746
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
