target: height
quality: paper
seed: 4779314235227307824
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 16
scene: paper/scenes/height.yaml
overrides:
- seed=4779314235227307824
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
  value: 0.9119461881455411
  stderr: 0.002414495684167909
  headline: true
- name: bulk_gamma.main.lz_16.ratio_1
  value: 0.9118012884263712
  stderr: 0.0023478068889337387
- name: heavy_share_of_central_half.main.lz_16.ratio_1
  value: 0.5085752422235618
  stderr: 0.0003715093002075065
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_1
  value: 0.008575242223561763
  stderr: 0.0003715093002075065
- name: peak_area_fraction.main.lz_16.ratio_1
  value: 0.10729637827333105
  stderr: 0.00017728297567445544
- name: transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: 0.8390437933936515
  stderr: 0.005983408748152808
- name: recollision_fraction.main.lz_16.ratio_1
  value: 0.0805875
  stderr: 0.0001370332144111487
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
  value: -1.4179516599349746
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_1
  value: -1.3362936253347186
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_1
  value: 0.3661621898567432
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_1
  value: 0.008674957079920024
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: -0.829322366304064
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_1
  value: -1.3344832075657453
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_16.ratio_1
  value: 50.80754222120842
  stderr: 0.0
- name: centre_gamma.main.lz_16.ratio_5
  value: 0.7197929924915871
  stderr: 0.001238040479521126
  headline: true
- name: bulk_gamma.main.lz_16.ratio_5
  value: 0.7030464117895081
  stderr: 0.0012062623660840314
- name: heavy_share_of_central_half.main.lz_16.ratio_5
  value: 0.5378926027927289
  stderr: 0.00044244732866973954
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_5
  value: 0.03789260279272888
  stderr: 0.00044244732866973954
- name: peak_area_fraction.main.lz_16.ratio_5
  value: 0.11110398258823262
  stderr: 0.00023329270311507047
- name: transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: 0.9751646809876917
  stderr: 0.009611659929449033
- name: recollision_fraction.main.lz_16.ratio_5
  value: 0.08400916666666666
  stderr: 0.00019210999453438127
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
  value: -1.5596313434202531
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_5
  value: -1.1845110221750395
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_5
  value: -1.9486131899296
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_5
  value: 1.202289212723988
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: 1.0003132153911731
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_5
  value: 0.2928243977510242
  stderr: 1.0
- name: centre_gamma.main.lz_16.ratio_25
  value: 0.6044950233064948
  stderr: 0.0020125085113813952
  headline: true
- name: bulk_gamma.main.lz_16.ratio_25
  value: 0.5787514407353078
  stderr: 0.0016424372202922843
- name: heavy_share_of_central_half.main.lz_16.ratio_25
  value: 0.5727175107592215
  stderr: 0.0005796857165019074
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_25
  value: 0.0727175107592215
  stderr: 0.0005796857165019074
- name: peak_area_fraction.main.lz_16.ratio_25
  value: 0.12530211479938863
  stderr: 0.0002728335387778679
- name: transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: 1.1483731634013885
  stderr: 0.010613721343573393
- name: recollision_fraction.main.lz_16.ratio_25
  value: 0.08691875
  stderr: 0.00018001565646930288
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
  value: 0.34636382130746035
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_25
  value: -0.017227159897315148
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_25
  value: 0.5358477594320749
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_25
  value: 0.33050076931813405
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: -0.0007151960213642751
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_25
  value: -0.6205458254135421
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_1
  value: 0.8972994586050907
  stderr: 0.002521562226817134
  headline: true
- name: bulk_gamma.main.lz_32.ratio_1
  value: 0.9047946099981642
  stderr: 0.0012430107658886757
- name: heavy_share_of_central_half.main.lz_32.ratio_1
  value: 0.5246639766516117
  stderr: 0.0004640624921723069
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_1
  value: 0.024663976651611685
  stderr: 0.0004640624921723069
- name: peak_area_fraction.main.lz_32.ratio_1
  value: 0.12004394562763498
  stderr: 0.00020904296029675238
- name: transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 0.9356485958357923
  stderr: 0.010513252835567281
- name: recollision_fraction.main.lz_32.ratio_1
  value: 0.08719833333333334
  stderr: 0.00015224310481254304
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
  value: -0.40205557817184895
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_1
  value: 1.0822772958879843
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_1
  value: -1.293175531736707
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_1
  value: -2.024108703507113
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: -1.5133837531043597
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_1
  value: -1.8064063847309615
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_32.ratio_1
  value: 46.858260802855604
  stderr: 0.0
- name: centre_gamma.main.lz_32.ratio_5
  value: 0.8377178541324622
  stderr: 0.0024780141033600165
  headline: true
- name: bulk_gamma.main.lz_32.ratio_5
  value: 0.8221240194232924
  stderr: 0.0016410179694975441
- name: heavy_share_of_central_half.main.lz_32.ratio_5
  value: 0.5432101230854397
  stderr: 0.0005458700895809543
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_5
  value: 0.0432101230854397
  stderr: 0.0005458700895809543
- name: peak_area_fraction.main.lz_32.ratio_5
  value: 0.11391390781073617
  stderr: 0.00018238393060821908
- name: transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 1.0726095479491142
  stderr: 0.016680258595718794
- name: recollision_fraction.main.lz_32.ratio_5
  value: 0.08800875
  stderr: 0.00011410475815378311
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
  value: 0.880351229812198
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_5
  value: 0.10554302912161367
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_5
  value: -0.24197762200614223
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_5
  value: 0.43217786382514173
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 0.07639400867496049
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_5
  value: 1.9759582325607314
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_25
  value: 0.785416409918074
  stderr: 0.002097831436843133
  headline: true
- name: bulk_gamma.main.lz_32.ratio_25
  value: 0.7573066734197597
  stderr: 0.0013649781974684571
- name: heavy_share_of_central_half.main.lz_32.ratio_25
  value: 0.5650828860259604
  stderr: 0.000595307108586038
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_25
  value: 0.06508288602596035
  stderr: 0.000595307108586038
- name: peak_area_fraction.main.lz_32.ratio_25
  value: 0.1242134550392437
  stderr: 0.0004018762063945365
- name: transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: 1.2257109454214383
  stderr: 0.012405300268666753
- name: recollision_fraction.main.lz_32.ratio_25
  value: 0.08902729166666666
  stderr: 0.00016277802960257352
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
  value: -0.1457865258550547
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_25
  value: -0.1021470150312332
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_25
  value: -0.7266704321707107
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_25
  value: -2.7983408253539688
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: 1.0928744911652728
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_25
  value: 0.6931007440232735
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_1
  value: 0.8757975359096184
  stderr: 0.002242142202615398
  headline: true
- name: bulk_gamma.main.lz_64.ratio_1
  value: 0.9179625555887863
  stderr: 0.001408778239177527
- name: heavy_share_of_central_half.main.lz_64.ratio_1
  value: 0.5566416679617411
  stderr: 0.00036581761435896924
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_1
  value: 0.05664166796174108
  stderr: 0.00036581761435896924
- name: peak_area_fraction.main.lz_64.ratio_1
  value: 0.1737689098208635
  stderr: 0.00031099905715797866
- name: transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: 1.6371995655500413
  stderr: 0.03389870972519855
- name: recollision_fraction.main.lz_64.ratio_1
  value: 0.100523125
  stderr: 0.00011313993660343649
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
  value: -0.30970838744768703
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_1
  value: 0.9414174897644667
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_1
  value: -0.3466794162513857
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_1
  value: 1.5115563249362642
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: -1.5222183675194432
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_1
  value: 0.6679503679546737
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_64.ratio_1
  value: 45.809104626830226
  stderr: 0.0
- name: centre_gamma.main.lz_64.ratio_5
  value: 0.8462085829596883
  stderr: 0.002595985927897899
  headline: true
- name: bulk_gamma.main.lz_64.ratio_5
  value: 0.8692062598326584
  stderr: 0.0018261980124511068
- name: heavy_share_of_central_half.main.lz_64.ratio_5
  value: 0.5644726074666976
  stderr: 0.0005534849352656306
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_5
  value: 0.06447260746669758
  stderr: 0.0005534849352656306
- name: peak_area_fraction.main.lz_64.ratio_5
  value: 0.16090156893269347
  stderr: 0.00046235868371029607
- name: transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: 1.7466498471404495
  stderr: 0.029221533259286746
- name: recollision_fraction.main.lz_64.ratio_5
  value: 0.099130625
  stderr: 0.00016286723994475447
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
  value: 2.43979277717505
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_5
  value: 2.591278910635042
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_5
  value: 0.7290670804726634
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_5
  value: 0.8449217590473616
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: 0.1087226160365758
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_5
  value: -1.1484701088366098
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_25
  value: 0.8217447053059205
  stderr: 0.0025669420541770843
  headline: true
- name: bulk_gamma.main.lz_64.ratio_25
  value: 0.8206659470979554
  stderr: 0.002126407229269353
- name: heavy_share_of_central_half.main.lz_64.ratio_25
  value: 0.5749090798113471
  stderr: 0.0005382616503760643
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_25
  value: 0.07490907981134709
  stderr: 0.0005382616503760643
- name: peak_area_fraction.main.lz_64.ratio_25
  value: 0.1357022344844623
  stderr: 0.00036941603706203466
- name: transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 1.6662230538528762
  stderr: 0.031977098491113555
- name: recollision_fraction.main.lz_64.ratio_25
  value: 0.09568458333333334
  stderr: 0.00012560294398236468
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
  value: 0.3092101451411872
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_25
  value: 1.3138063526649055
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_25
  value: 0.6310698123805069
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_25
  value: 0.1680075244018392
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 1.280194718496387
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_25
  value: 1.7241427892811065
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_1
  value: 0.9605154572744679
  stderr: 0.011237203016088153
  headline: true
- name: bulk_gamma.main.lz_128.ratio_1
  value: 1.0968190538869358
  stderr: 0.010405354511796958
- name: heavy_share_of_central_half.main.lz_128.ratio_1
  value: 0.56334290971919
  stderr: 0.0004312003785535842
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_1
  value: 0.06334290971918999
  stderr: 0.0004312003785535842
- name: peak_area_fraction.main.lz_128.ratio_1
  value: 0.34434262913833485
  stderr: 0.0037963499813770756
- name: transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 5.752238175151333
  stderr: 0.14496054528266838
- name: recollision_fraction.main.lz_128.ratio_1
  value: 0.149605
  stderr: 0.0001655666301758231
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
  value: -0.06299681756944889
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_1
  value: -1.4160319469046816
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_1
  value: -0.7904436459875145
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_1
  value: 0.8967597109828321
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 1.6114771037011515
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_1
  value: -0.2510842508444381
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_128.ratio_1
  value: 17.153977458201698
  stderr: 0.0
- name: centre_gamma.main.lz_128.ratio_5
  value: 0.9584438924817591
  stderr: 0.010769731373148177
  headline: true
- name: bulk_gamma.main.lz_128.ratio_5
  value: 1.0882422813206103
  stderr: 0.009396969550377115
- name: heavy_share_of_central_half.main.lz_128.ratio_5
  value: 0.5680901512087462
  stderr: 0.0003953155928966873
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_5
  value: 0.06809015120874617
  stderr: 0.0003953155928966873
- name: peak_area_fraction.main.lz_128.ratio_5
  value: 0.3117427778986079
  stderr: 0.004745792521630382
- name: transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: 5.9256693462188395
  stderr: 0.2080952120620538
- name: recollision_fraction.main.lz_128.ratio_5
  value: 0.14882380208333335
  stderr: 0.00019473377732719626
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
  value: 0.8347486512672022
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_5
  value: 0.27166704821652743
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_5
  value: 2.5244281420968737
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_5
  value: -0.32638262751848096
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: -0.822212420986855
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_5
  value: -1.989294389492066
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_25
  value: 0.9252602688212521
  stderr: 0.014332647615639824
  headline: true
- name: bulk_gamma.main.lz_128.ratio_25
  value: 1.0429287063814499
  stderr: 0.012937791187811038
- name: heavy_share_of_central_half.main.lz_128.ratio_25
  value: 0.5779023619725777
  stderr: 0.0007297554377736152
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_25
  value: 0.07790236197257772
  stderr: 0.0007297554377736152
- name: peak_area_fraction.main.lz_128.ratio_25
  value: 0.20109313617923275
  stderr: 0.00407670475889799
- name: transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 6.769305391216838
  stderr: 0.2325032547700842
- name: recollision_fraction.main.lz_128.ratio_25
  value: 0.14248208333333334
  stderr: 0.0003782120155464442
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
  value: 1.5706496785439559
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_25
  value: -0.11459192383587298
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_25
  value: -0.3884255178790635
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_25
  value: 1.0487175615745519
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: -2.6129326091491207
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_25
  value: -1.3931764553187729
  stderr: 1.0
- name: centre_gamma_spread.main.lz_16.ratio_25_minus_ratio_1
  value: -0.3074511648390462
  stderr: 0.0031432435345114477
- name: centre_gamma_spread.main.lz_32.ratio_25_minus_ratio_1
  value: -0.1118830486870167
  stderr: 0.003280117802933045
- name: centre_gamma_spread.main.lz_64.ratio_25_minus_ratio_1
  value: -0.05405283060369792
  stderr: 0.0034082830232027234
- name: centre_gamma_spread.main.lz_128.ratio_25_minus_ratio_1
  value: -0.035255188453215736
  stderr: 0.01821261978131885
- name: spread_fit.main.points
  value: 4.0
  stderr: 0.0
- name: spread_fit.main.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.main.limit
  value: -0.029558143187070562
  stderr: 0.0075679270076122575
  headline: true
- name: spread_fit.main.amplitude
  value: -36.01769614354872
  stderr: 12.42788374777788
- name: spread_fit.main.exponent
  value: 1.7545133410793294
  stderr: 0.13264096833527733
- name: spread_fit.main.chi2
  value: 0.007864534609843214
  stderr: 0.0
- name: spread_fit.main.dof
  value: 1.0
  stderr: 0.0
- name: spread_fit.main.p_value
  value: 0.9293344701131759
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.limit
  value: 0.8729486628255654
  stderr: 0.011472804667588155
- name: centre_gamma_fit.main.ratio_1.amplitude
  value: 0.725411140945575
  stderr: 1.023114282359616
- name: centre_gamma_fit.main.ratio_1.exponent
  value: 1.0461156477704558
  stderr: 0.6023887748810033
- name: centre_gamma_fit.main.ratio_1.chi2
  value: 67.14450407310261
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.p_value
  value: 2.5231772418633587e-16
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.limit
  value: 0.857271414981457
  stderr: 0.003610304710877333
- name: centre_gamma_fit.main.ratio_5.amplitude
  value: -235.7960570775643
  stderr: 190.52253456854967
- name: centre_gamma_fit.main.ratio_5.exponent
  value: 2.686114794450631
  stderr: 0.2991786786503887
- name: centre_gamma_fit.main.ratio_5.chi2
  value: 98.5816152859883
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.p_value
  value: 3.119014537523905e-23
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.limit
  value: 0.838418745546904
  stderr: 0.004479733945545899
- name: centre_gamma_fit.main.ratio_25.amplitude
  value: -82.25510546523178
  stderr: 27.00324686692942
- name: centre_gamma_fit.main.ratio_25.exponent
  value: 2.1146262596011534
  stderr: 0.12414392928307016
- name: centre_gamma_fit.main.ratio_25.chi2
  value: 42.09661065378134
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.p_value
  value: 8.687363098058092e-11
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_1
  value: 0.9769154533525217
  stderr: 0.0032650611541622096
- name: bulk_gamma.elastic.lz_16.ratio_1
  value: 0.9734666445601393
  stderr: 0.0025595786371447075
- name: heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 0.5026356677616034
  stderr: 0.0005679795974437754
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_1
  value: 0.0026356677616033997
  stderr: 0.0005679795974437754
- name: peak_area_fraction.elastic.lz_16.ratio_1
  value: 0.1132389615202038
  stderr: 0.00016875425843315526
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: 0.7116798030685704
  stderr: 0.005837889034172085
- name: recollision_fraction.elastic.lz_16.ratio_1
  value: 0.07747958333333334
  stderr: 0.000147989575145859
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
  value: -1.150414988916352
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_1
  value: -1.7152342166892758
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: -2.4933275973461386
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_1
  value: 0.7399943755815496
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: 1.1475640065896777
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_1
  value: -1.0869928790306176
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_16.ratio_1
  value: 20.194236470963265
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_5
  value: 0.8077930413200696
  stderr: 0.0020430244732120412
- name: bulk_gamma.elastic.lz_16.ratio_5
  value: 0.7863974973630345
  stderr: 0.0014895569673339924
- name: heavy_share_of_central_half.elastic.lz_16.ratio_5
  value: 0.5359267546802883
  stderr: 0.0005756717006542217
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_5
  value: 0.035926754680288275
  stderr: 0.0005756717006542217
- name: peak_area_fraction.elastic.lz_16.ratio_5
  value: 0.1176527815325206
  stderr: 0.00017054042984946953
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_5
  value: 0.8082814845736231
  stderr: 0.007908147524005146
- name: recollision_fraction.elastic.lz_16.ratio_5
  value: 0.08098541666666667
  stderr: 0.00028462595255944315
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
  value: 1.0340721530785417
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_5
  value: 0.6161642574447943
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_5
  value: -0.5841624161669631
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_5
  value: 1.4218593594670632
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_5
  value: -0.5265859317929622
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_5
  value: -0.9670235943337256
  stderr: 1.0
- name: centre_gamma.elastic.lz_16.ratio_25
  value: 0.696664520030142
  stderr: 0.0018840160548701816
- name: bulk_gamma.elastic.lz_16.ratio_25
  value: 0.6682666048222352
  stderr: 0.0016169147466390387
- name: heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: 0.5746802293437521
  stderr: 0.0005171490504565021
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_25
  value: 0.07468022934375207
  stderr: 0.0005171490504565021
- name: peak_area_fraction.elastic.lz_16.ratio_25
  value: 0.13074606989208679
  stderr: 0.00022529081192659858
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: 0.9238655563466561
  stderr: 0.006947403125864131
- name: recollision_fraction.elastic.lz_16.ratio_25
  value: 0.08354041666666667
  stderr: 0.00016395964809581565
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
  value: 1.1288271091467141
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_25
  value: 0.40496805384230594
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: 0.3226153058999312
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_25
  value: -0.10071472495055388
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: 1.6526364225283567
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_25
  value: 1.1891755596710925
  stderr: 1.0
- name: centre_gamma.elastic.lz_32.ratio_1
  value: 0.9878057919542875
  stderr: 0.0021943536701871376
- name: bulk_gamma.elastic.lz_32.ratio_1
  value: 0.9895560960904667
  stderr: 0.0018924874214930065
- name: heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: 0.5018724766657815
  stderr: 0.0007190134500829576
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_1
  value: 0.0018724766657814973
  stderr: 0.0007190134500829576
- name: peak_area_fraction.elastic.lz_32.ratio_1
  value: 0.1145765467208244
  stderr: 0.00022120766098932804
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: 0.6763669552124135
  stderr: 0.009053186289081909
- name: recollision_fraction.elastic.lz_32.ratio_1
  value: 0.08138145833333334
  stderr: 0.00008595001171546686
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
  value: -0.628654638463785
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_1
  value: -0.7281895392117602
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: -0.06828466865393544
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_1
  value: 0.4484660954156104
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: 0.2185395044120086
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_1
  value: -0.8572373156952099
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_32.ratio_1
  value: 27.216958803680114
  stderr: 0.0
- name: centre_gamma.elastic.lz_32.ratio_5
  value: 0.958411866832949
  stderr: 0.002362532318200868
- name: bulk_gamma.elastic.lz_32.ratio_5
  value: 0.9427268269706843
  stderr: 0.001665903802061778
- name: heavy_share_of_central_half.elastic.lz_32.ratio_5
  value: 0.52713121620552
  stderr: 0.0006631137323408167
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_5
  value: 0.027131216205519948
  stderr: 0.0006631137323408167
- name: peak_area_fraction.elastic.lz_32.ratio_5
  value: 0.1232871743890298
  stderr: 0.0002920498310556966
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_5
  value: 0.7522344173354121
  stderr: 0.00963614647725608
- name: recollision_fraction.elastic.lz_32.ratio_5
  value: 0.08363229166666666
  stderr: 0.00010625951754757992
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
  value: -0.01219832357194053
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_5
  value: -0.5797316432358779
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_5
  value: 2.051095126937698
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_5
  value: 0.8781623539998759
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_5
  value: 0.19886976152301777
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_5
  value: -0.20461590710846572
  stderr: 1.0
- name: centre_gamma.elastic.lz_32.ratio_25
  value: 0.9246138952004913
  stderr: 0.002662147031291052
- name: bulk_gamma.elastic.lz_32.ratio_25
  value: 0.9013294616965087
  stderr: 0.0012301259909776078
- name: heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 0.5553195952649811
  stderr: 0.0005092758569930248
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_25
  value: 0.05531959526498109
  stderr: 0.0005092758569930248
- name: peak_area_fraction.elastic.lz_32.ratio_25
  value: 0.14850616092605073
  stderr: 0.00023395506053022045
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 0.8315159103417874
  stderr: 0.008913931289174202
- name: recollision_fraction.elastic.lz_32.ratio_25
  value: 0.08541270833333334
  stderr: 0.00014725300058251973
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
  value: -1.2859206508050194
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_25
  value: -0.5243790095454716
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 1.8661169760329526
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_25
  value: 0.11955306379814559
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 1.5008867323341284
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_25
  value: 0.9298253513322857
  stderr: 1.0
- name: centre_gamma.elastic.lz_64.ratio_1
  value: 1.000737053149409
  stderr: 0.0035720309390756644
- name: bulk_gamma.elastic.lz_64.ratio_1
  value: 1.0011080376665038
  stderr: 0.0012631363620733162
- name: heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: 0.5015297713113969
  stderr: 0.0007142045278002119
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_1
  value: 0.0015297713113968658
  stderr: 0.0007142045278002119
- name: peak_area_fraction.elastic.lz_64.ratio_1
  value: 0.11561880647844702
  stderr: 0.00021323010628023964
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: 0.6668243030942896
  stderr: 0.0058853536702824305
- name: recollision_fraction.elastic.lz_64.ratio_1
  value: 0.08367041666666666
  stderr: 0.00009418577731349967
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
  value: -0.1227945717983593
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_1
  value: -0.21688681709679672
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: -0.2661570596054897
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_1
  value: 0.8006298374235682
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: 1.4542262365246772
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_1
  value: 0.26437277588482233
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_64.ratio_1
  value: 19.63395566719134
  stderr: 0.0
- name: centre_gamma.elastic.lz_64.ratio_5
  value: 0.996893651101956
  stderr: 0.002837681561326532
- name: bulk_gamma.elastic.lz_64.ratio_5
  value: 0.9922602017094311
  stderr: 0.0013611663842852814
- name: heavy_share_of_central_half.elastic.lz_64.ratio_5
  value: 0.5155632573154283
  stderr: 0.0008255836402376638
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_5
  value: 0.015563257315428292
  stderr: 0.0008255836402376638
- name: peak_area_fraction.elastic.lz_64.ratio_5
  value: 0.12766047304087358
  stderr: 0.00040297972127292987
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_5
  value: 0.6732839498001926
  stderr: 0.0073062500784764365
- name: recollision_fraction.elastic.lz_64.ratio_5
  value: 0.084583125
  stderr: 0.00010188954111174985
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
  value: 0.4713635551215793
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_5
  value: -0.5849021163025221
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_5
  value: 0.770166513770002
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_5
  value: -0.7503759198712151
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_5
  value: -0.03712226257456476
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_5
  value: 0.6548566501243674
  stderr: 1.0
- name: centre_gamma.elastic.lz_64.ratio_25
  value: 0.9965915355253028
  stderr: 0.0029236400434005127
- name: bulk_gamma.elastic.lz_64.ratio_25
  value: 0.9878700233232863
  stderr: 0.0012235299013285588
- name: heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: 0.5324796675925778
  stderr: 0.0010666449787514666
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_25
  value: 0.03247966759257781
  stderr: 0.0010666449787514666
- name: peak_area_fraction.elastic.lz_64.ratio_25
  value: 0.1614086625657231
  stderr: 0.0003539459166484295
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: 0.706597923219751
  stderr: 0.007241207062247993
- name: recollision_fraction.elastic.lz_64.ratio_25
  value: 0.08589739583333333
  stderr: 0.00009890031559488836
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
  value: -1.72008873860061
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_25
  value: -0.9225282325212232
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: 0.7433731237481941
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_25
  value: -0.7236306277818004
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: 0.5971383527440444
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_25
  value: 1.0740105352992397
  stderr: 1.0
- name: centre_gamma_spread.elastic.lz_16.ratio_25_minus_ratio_1
  value: -0.2802509333223797
  stderr: 0.0037696340452924157
- name: centre_gamma_spread.elastic.lz_32.ratio_25_minus_ratio_1
  value: -0.06319189675379622
  stderr: 0.003449958673096755
- name: centre_gamma_spread.elastic.lz_64.ratio_25_minus_ratio_1
  value: -0.00414551762410631
  stderr: 0.004615958853054122
- name: spread_fit.elastic.points
  value: 3.0
  stderr: 0.0
- name: spread_fit.elastic.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.elastic.limit
  value: 0.017919011539801827
  stderr: 0.009417613907173437
- name: spread_fit.elastic.amplitude
  value: -54.45054940449058
  stderr: 22.336627505312176
- name: spread_fit.elastic.exponent
  value: 1.878166988088138
  stderr: 0.15762212261739522
- name: spread_fit.elastic.chi2
  value: 2.6793929879563078e-28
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
- name: centre_gamma_fit.elastic.ratio_5.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_5.limit
  value: 1.010099347490056
  stderr: 0.005568672872999324
- name: centre_gamma_fit.elastic.ratio_5.amplitude
  value: -47.4794462596346
  stderr: 19.300371201599887
- name: centre_gamma_fit.elastic.ratio_5.exponent
  value: 1.9686545019155286
  stderr: 0.15513423366078946
- name: centre_gamma_fit.elastic.ratio_5.chi2
  value: 8.601373733606155e-28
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
  value: 1.0298076865917671
  stderr: 0.007214673699946069
- name: centre_gamma_fit.elastic.ratio_25.amplitude
  value: -33.51151903608391
  stderr: 7.921549876697617
- name: centre_gamma_fit.elastic.ratio_25.exponent
  value: 1.6630927430183104
  stderr: 0.09222442702951845
- name: centre_gamma_fit.elastic.ratio_25.chi2
  value: 4.57338498561082e-28
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.dof
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_16.ratio_1
  value: 0.9957998095752969
  stderr: 0.0032287720416499127
- name: bulk_gamma.elastic_maxwell.lz_16.ratio_1
  value: 0.997256834218719
  stderr: 0.0029364701505134624
- name: heavy_share_of_central_half.elastic_maxwell.lz_16.ratio_1
  value: 0.5000283636907014
  stderr: 0.0005115358179014289
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_16.ratio_1
  value: 0.00002836369070136069
  stderr: 0.0005115358179014289
- name: peak_area_fraction.elastic_maxwell.lz_16.ratio_1
  value: 0.10888156085514454
  stderr: 0.00017975413241474726
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_16.ratio_1
  value: 0.655119598133742
  stderr: 0.0050887550345267785
- name: recollision_fraction.elastic_maxwell.lz_16.ratio_1
  value: 0.07933625
  stderr: 0.0002312357853489073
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
  value: -0.08316527232184026
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_16.ratio_1
  value: 0.49802977470720655
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_16.ratio_1
  value: -0.6253530576271613
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_16.ratio_1
  value: 0.32457121059351846
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_16.ratio_1
  value: 0.8144404918375471
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_16.ratio_1
  value: 0.07091479159186265
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_16.ratio_1
  value: 2.534595678741642
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_64.ratio_1
  value: 0.9986893081243604
  stderr: 0.0022526189735032755
- name: bulk_gamma.elastic_maxwell.lz_64.ratio_1
  value: 0.9993069014307913
  stderr: 0.0013989531717822684
- name: heavy_share_of_central_half.elastic_maxwell.lz_64.ratio_1
  value: 0.49973609346134473
  stderr: 0.0010872165298273268
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_64.ratio_1
  value: -0.0002639065386552675
  stderr: 0.0010872165298273268
- name: peak_area_fraction.elastic_maxwell.lz_64.ratio_1
  value: 0.10426169194591205
  stderr: 0.0003007488320146856
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_64.ratio_1
  value: 0.6609811332321752
  stderr: 0.005815362502073789
- name: recollision_fraction.elastic_maxwell.lz_64.ratio_1
  value: 0.08433
  stderr: 0.00008495941296790987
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
  value: -1.8966620740412832
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_64.ratio_1
  value: -1.933593755463521
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_64.ratio_1
  value: -1.1373692903893986
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_64.ratio_1
  value: 0.3488055448617414
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_64.ratio_1
  value: 1.0857346097815588
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_64.ratio_1
  value: -0.3470295356647676
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_64.ratio_1
  value: 2.565447925778525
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
