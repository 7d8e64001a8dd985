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
  value: 0.9120939483648647
  stderr: 0.001803211070005151
  headline: true
- name: bulk_gamma.main.lz_16.ratio_1
  value: 0.9128418885362692
  stderr: 0.0010756220142473577
- name: heavy_share_of_central_half.main.lz_16.ratio_1
  value: 0.5085673710775602
  stderr: 0.0002555507808693827
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_1
  value: 0.008567371077560226
  stderr: 0.0002555507808693827
- name: peak_area_fraction.main.lz_16.ratio_1
  value: 0.10743905308746518
  stderr: 0.00010807544196706341
- name: transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: 0.8335262359919862
  stderr: 0.0073116916600330425
- name: recollision_fraction.main.lz_16.ratio_1
  value: 0.08079979166666666
  stderr: 0.0002073587771240871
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
  value: 2.094619697055249
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_1
  value: 2.760425181191123
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_1
  value: -0.06730378392366872
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_1
  value: -0.13261900548360261
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: -1.271438865287119
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_1
  value: 0.9973328006351629
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_16.ratio_1
  value: 49.77101001569291
  stderr: 0.0
- name: centre_gamma.main.lz_16.ratio_5
  value: 0.7216424437932358
  stderr: 0.0020185623806903415
  headline: true
- name: bulk_gamma.main.lz_16.ratio_5
  value: 0.7042642058403423
  stderr: 0.0014444292738160485
- name: heavy_share_of_central_half.main.lz_16.ratio_5
  value: 0.5383650350944337
  stderr: 0.00040591849540515284
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_5
  value: 0.038365035094433675
  stderr: 0.00040591849540515284
- name: peak_area_fraction.main.lz_16.ratio_5
  value: 0.1111455615274923
  stderr: 0.00016949545284857865
- name: transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: 0.9755005785088633
  stderr: 0.005486161004282359
- name: recollision_fraction.main.lz_16.ratio_5
  value: 0.084118125
  stderr: 0.00010565012146080354
- name: sampled_collisions.main.lz_16.ratio_5
  value: 4800000.0
  stderr: 0.0
- name: regime.main.lz_16.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_16.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_16.ratio_5
  value: 0.2986694890481707
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_5
  value: 0.8673244596833395
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_5
  value: 0.633984627320972
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_5
  value: -1.5945930261904724
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: 3.188148381885631
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_5
  value: 0.42558153035090746
  stderr: 1.0
- name: centre_gamma.main.lz_16.ratio_25
  value: 0.6020467129556228
  stderr: 0.0009517242062649926
  headline: true
- name: bulk_gamma.main.lz_16.ratio_25
  value: 0.5778306770413723
  stderr: 0.0009331416641782845
- name: heavy_share_of_central_half.main.lz_16.ratio_25
  value: 0.5713801530659507
  stderr: 0.0003924711296765717
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_25
  value: 0.07138015306595069
  stderr: 0.0003924711296765717
- name: peak_area_fraction.main.lz_16.ratio_25
  value: 0.12528288573706034
  stderr: 0.00028264511827011965
- name: transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: 1.1428656800007355
  stderr: 0.006565345298080692
- name: recollision_fraction.main.lz_16.ratio_25
  value: 0.08697166666666667
  stderr: 0.0001180370200201534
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
  value: -0.7601855973908577
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_25
  value: -0.5091269704024369
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_25
  value: -0.4196181536338228
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_25
  value: -0.42605039177548276
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: -0.9019532802726441
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_25
  value: 0.40820659767840994
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_1
  value: 0.8997549132901991
  stderr: 0.001559302668923817
  headline: true
- name: bulk_gamma.main.lz_32.ratio_1
  value: 0.9064831804701807
  stderr: 0.0010870477614244641
- name: heavy_share_of_central_half.main.lz_32.ratio_1
  value: 0.5256397410623653
  stderr: 0.00022756022391217317
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_1
  value: 0.02563974106236533
  stderr: 0.00022756022391217317
- name: peak_area_fraction.main.lz_32.ratio_1
  value: 0.12009569606300437
  stderr: 0.00016348805181543204
- name: transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 0.9315509704155792
  stderr: 0.005468224449241749
- name: recollision_fraction.main.lz_32.ratio_1
  value: 0.0869190625
  stderr: 0.00008532914178635591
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
  value: -0.7968470415878699
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_1
  value: 0.6894173518166691
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_1
  value: -0.298589863523487
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_1
  value: -0.6045714637327844
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 0.7811707208319869
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_1
  value: 0.805953829735055
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_32.ratio_1
  value: 84.09142645146339
  stderr: 0.0
- name: centre_gamma.main.lz_32.ratio_5
  value: 0.8374608383343916
  stderr: 0.0021191569215855107
  headline: true
- name: bulk_gamma.main.lz_32.ratio_5
  value: 0.8207350882310871
  stderr: 0.00113675758045097
- name: heavy_share_of_central_half.main.lz_32.ratio_5
  value: 0.5428077191430098
  stderr: 0.0002680262300123614
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_5
  value: 0.04280771914300985
  stderr: 0.0002680262300123614
- name: peak_area_fraction.main.lz_32.ratio_5
  value: 0.1138117566609271
  stderr: 0.0001221611393502996
- name: transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 1.0664951607017652
  stderr: 0.00622246509277935
- name: recollision_fraction.main.lz_32.ratio_5
  value: 0.08813677083333334
  stderr: 0.00011970785758735623
- name: sampled_collisions.main.lz_32.ratio_5
  value: 9600000.0
  stderr: 0.0
- name: regime.main.lz_32.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_32.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_32.ratio_5
  value: -0.4191205846005145
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_5
  value: -1.704478629881581
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_5
  value: 0.5593067760031685
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_5
  value: -0.6361865188632914
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 3.008517435708704
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_5
  value: -0.030133341429438944
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_25
  value: 0.790144500522784
  stderr: 0.0008870856259655855
  headline: true
- name: bulk_gamma.main.lz_32.ratio_25
  value: 0.7615261245506731
  stderr: 0.000621262323242502
- name: heavy_share_of_central_half.main.lz_32.ratio_25
  value: 0.5651280619572914
  stderr: 0.0004388936585494406
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_25
  value: 0.06512806195729137
  stderr: 0.0004388936585494406
- name: peak_area_fraction.main.lz_32.ratio_25
  value: 0.12436765330219633
  stderr: 0.0003174049608001282
- name: transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: 1.2126393000581985
  stderr: 0.009051845175556865
- name: recollision_fraction.main.lz_32.ratio_25
  value: 0.0892646875
  stderr: 0.00008189880417017069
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
  value: -1.5280430744656985
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_25
  value: -0.03381652191506014
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_25
  value: -0.6111999024716371
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_25
  value: 0.0589026035556318
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: 0.6655066176174718
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_25
  value: 0.4904042516144607
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_1
  value: 0.8755097381191532
  stderr: 0.002604157581973677
  headline: true
- name: bulk_gamma.main.lz_64.ratio_1
  value: 0.9172657180951053
  stderr: 0.0014438225508612284
- name: heavy_share_of_central_half.main.lz_64.ratio_1
  value: 0.5560266354064215
  stderr: 0.0002490169761607394
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_1
  value: 0.0560266354064215
  stderr: 0.0002490169761607394
- name: peak_area_fraction.main.lz_64.ratio_1
  value: 0.17374288562630297
  stderr: 0.0002032257430647157
- name: transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: 1.6246061507065277
  stderr: 0.018846845469500443
- name: recollision_fraction.main.lz_64.ratio_1
  value: 0.10034609375
  stderr: 0.00012309692033115563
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
  value: -0.41200312861297467
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_1
  value: 0.43456184244105533
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_1
  value: -0.4580323706120746
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_1
  value: -0.8662805991254164
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: 0.15634902600815484
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_1
  value: -0.8829313286794265
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_64.ratio_1
  value: 87.07752251127091
  stderr: 0.0
- name: centre_gamma.main.lz_64.ratio_5
  value: 0.851641696424914
  stderr: 0.001253935646931384
  headline: true
- name: bulk_gamma.main.lz_64.ratio_5
  value: 0.871163204630135
  stderr: 0.0006598776341854279
- name: heavy_share_of_central_half.main.lz_64.ratio_5
  value: 0.5634918597200602
  stderr: 0.0002657989815099895
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_5
  value: 0.06349185972006022
  stderr: 0.0002657989815099895
- name: peak_area_fraction.main.lz_64.ratio_5
  value: 0.16123205837160431
  stderr: 0.00017909066175549848
- name: transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: 1.7250175528592468
  stderr: 0.023137283321589666
- name: recollision_fraction.main.lz_64.ratio_5
  value: 0.09921963541666666
  stderr: 0.00008129594387453405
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
  value: -0.7660868687280198
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_5
  value: 1.2540498888504632
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_5
  value: -1.0733194507395643
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_5
  value: 0.03778679665811433
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: 0.3898502700620386
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_5
  value: 0.09610930046056856
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_25
  value: 0.8243028183810542
  stderr: 0.0015429995459251545
  headline: true
- name: bulk_gamma.main.lz_64.ratio_25
  value: 0.8192044179961627
  stderr: 0.0015001213150228968
- name: heavy_share_of_central_half.main.lz_64.ratio_25
  value: 0.5739514407543046
  stderr: 0.000192630724552781
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_25
  value: 0.0739514407543046
  stderr: 0.000192630724552781
- name: peak_area_fraction.main.lz_64.ratio_25
  value: 0.13552506519378826
  stderr: 0.000151958089281598
- name: transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 1.6594223234558323
  stderr: 0.027574127799012294
- name: recollision_fraction.main.lz_64.ratio_25
  value: 0.09569927083333334
  stderr: 0.0001156757918792213
- name: sampled_collisions.main.lz_64.ratio_25
  value: 19200000.0
  stderr: 0.0
- name: regime.main.lz_64.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_64.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_64.ratio_25
  value: 1.1994915971676745
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_25
  value: 2.2180340634029285
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_25
  value: 2.8614710340594005
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_25
  value: 0.2065144146834426
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 0.13253047527681103
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_25
  value: -3.0048477562970075
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_1
  value: 0.9542298701321408
  stderr: 0.005088710854125169
  headline: true
- name: bulk_gamma.main.lz_128.ratio_1
  value: 1.0845900717795307
  stderr: 0.004752696072580506
- name: heavy_share_of_central_half.main.lz_128.ratio_1
  value: 0.5633908897447998
  stderr: 0.0002632038408553992
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_1
  value: 0.06339088974479978
  stderr: 0.0002632038408553992
- name: peak_area_fraction.main.lz_128.ratio_1
  value: 0.3530647418607756
  stderr: 0.0021191274770304045
- name: transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 5.617354512619487
  stderr: 0.1701329268493532
- name: recollision_fraction.main.lz_128.ratio_1
  value: 0.14975901041666667
  stderr: 0.00016445179507577846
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
  value: 1.2756607034923286
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_1
  value: 0.5566824469324761
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_1
  value: 0.6625569391210052
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_1
  value: -0.12998953438047922
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 1.8714025188560968
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_1
  value: -0.3523268370702559
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_128.ratio_1
  value: 43.5517608452478
  stderr: 0.0
- name: centre_gamma.main.lz_128.ratio_5
  value: 0.9806056533918246
  stderr: 0.004421074879107791
  headline: true
- name: bulk_gamma.main.lz_128.ratio_5
  value: 1.1018791187325514
  stderr: 0.005882092266052149
- name: heavy_share_of_central_half.main.lz_128.ratio_5
  value: 0.5675739411492804
  stderr: 0.0002831962964820884
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_5
  value: 0.06757394114928039
  stderr: 0.0002831962964820884
- name: peak_area_fraction.main.lz_128.ratio_5
  value: 0.31076384060227513
  stderr: 0.0017810067990082345
- name: transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: 6.051447476663166
  stderr: 0.15740052830834864
- name: recollision_fraction.main.lz_128.ratio_5
  value: 0.14867658854166665
  stderr: 0.00015198386820739068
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
  value: -1.763186445764066
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_5
  value: -0.6326971702225819
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_5
  value: -0.4490051562312965
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_5
  value: -0.24297394257671695
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: 0.7864788166013285
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_5
  value: 0.31512072749225506
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_25
  value: 0.9285093479365027
  stderr: 0.010659581647552829
  headline: true
- name: bulk_gamma.main.lz_128.ratio_25
  value: 1.049757403996269
  stderr: 0.007827751704859104
- name: heavy_share_of_central_half.main.lz_128.ratio_25
  value: 0.5769684026258222
  stderr: 0.0003662304475999699
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_25
  value: 0.07696840262582216
  stderr: 0.0003662304475999699
- name: peak_area_fraction.main.lz_128.ratio_25
  value: 0.2035591003650849
  stderr: 0.003481036487387534
- name: transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 6.889181279824342
  stderr: 0.14431575195560575
- name: recollision_fraction.main.lz_128.ratio_25
  value: 0.14234252604166667
  stderr: 0.00023503782411766415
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
  value: -0.6667245266485042
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_25
  value: 0.27931986765289235
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_25
  value: -0.26401912524338167
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_25
  value: -0.35307219914912336
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: -1.319127126640717
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_25
  value: 2.211888354778305
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_1
  value: 3.4895185802893427
  stderr: 0.2235236505943708
  headline: true
- name: bulk_gamma.main.lz_256.ratio_1
  value: 2.70885825358517
  stderr: 0.21972560938665814
- name: heavy_share_of_central_half.main.lz_256.ratio_1
  value: 0.5461955765469337
  stderr: 0.00027208844140416916
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_1
  value: 0.046195576546933736
  stderr: 0.00027208844140416916
- name: peak_area_fraction.main.lz_256.ratio_1
  value: 0.5086333948017241
  stderr: 0.026214392888406234
- name: transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: 2.32515825891606
  stderr: 0.11978770652824311
- name: recollision_fraction.main.lz_256.ratio_1
  value: 0.19672526041666666
  stderr: 0.0011316327213819997
- name: sampled_collisions.main.lz_256.ratio_1
  value: 76800000.0
  stderr: 0.0
- name: regime.main.lz_256.ratio_1
  value: 2.0
  stderr: 0.0
- name: stationary.main.lz_256.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_256.ratio_1
  value: 0.824951766961211
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_1
  value: 0.6188952555497697
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_1
  value: 0.6885693514222518
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_1
  value: -0.23892650910751775
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: -0.42360939561487865
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_1
  value: -1.2663135878621414
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_256.ratio_1
  value: 16.671135275620713
  stderr: 0.0
- name: centre_gamma.main.lz_256.ratio_5
  value: 3.392083014082777
  stderr: 0.12857123965556141
  headline: true
- name: bulk_gamma.main.lz_256.ratio_5
  value: 2.848659532231211
  stderr: 0.0963287233080205
- name: heavy_share_of_central_half.main.lz_256.ratio_5
  value: 0.5462858871120266
  stderr: 0.00018350841157654108
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_5
  value: 0.046285887112026636
  stderr: 0.00018350841157654108
- name: peak_area_fraction.main.lz_256.ratio_5
  value: 0.5086022502613922
  stderr: 0.013212651881392434
- name: transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: 2.38887829506626
  stderr: 0.10865804349904244
- name: recollision_fraction.main.lz_256.ratio_5
  value: 0.19463549479166667
  stderr: 0.0012787601901191445
- name: sampled_collisions.main.lz_256.ratio_5
  value: 76800000.0
  stderr: 0.0
- name: regime.main.lz_256.ratio_5
  value: 2.0
  stderr: 0.0
- name: stationary.main.lz_256.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_256.ratio_5
  value: 1.0105672734363822
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_5
  value: 0.903556358517587
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_5
  value: 0.3281106670498816
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_5
  value: -0.5059821697628197
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: 0.5340028849179413
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_5
  value: -0.31704301605895263
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_25
  value: 2.953935435565965
  stderr: 0.11719879351580725
  headline: true
- name: bulk_gamma.main.lz_256.ratio_25
  value: 2.682913793003167
  stderr: 0.2647922686703352
- name: heavy_share_of_central_half.main.lz_256.ratio_25
  value: 0.5523098635026156
  stderr: 0.001952426464384011
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_25
  value: 0.05230986350261557
  stderr: 0.001952426464384011
- name: peak_area_fraction.main.lz_256.ratio_25
  value: 0.3601965610786997
  stderr: 0.036273254238378294
- name: transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: 2.622064252974486
  stderr: 0.13953769485578474
- name: recollision_fraction.main.lz_256.ratio_25
  value: 0.203284609375
  stderr: 0.0023956306435798224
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
  value: 1.7463905324196052
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_25
  value: -1.1280176676933327
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_25
  value: 0.9536388193801558
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_25
  value: -0.7407105630433745
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: 0.3641071237481397
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_25
  value: -0.13052019341750107
  stderr: 1.0
- name: centre_gamma_spread.main.lz_16.ratio_25_minus_ratio_1
  value: -0.31004723540924184
  stderr: 0.0020389578533603512
- name: centre_gamma_spread.main.lz_32.ratio_25_minus_ratio_1
  value: -0.10961041276741512
  stderr: 0.0017939748384823277
- name: centre_gamma_spread.main.lz_64.ratio_25_minus_ratio_1
  value: -0.05120691973809899
  stderr: 0.0030269595819033034
- name: centre_gamma_spread.main.lz_128.ratio_25_minus_ratio_1
  value: -0.02572052219563803
  stderr: 0.011811928676458234
- name: centre_gamma_spread.main.lz_256.ratio_25_minus_ratio_1
  value: -0.5355831447233776
  stderr: 0.2523853790864185
- name: spread_fit.main.points
  value: 4.0
  stderr: 0.0
- name: spread_fit.main.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.main.limit
  value: -0.018051991295647468
  stderr: 0.015398482885321208
  headline: true
- name: spread_fit.main.amplitude
  value: -30.21396462335347
  stderr: 12.743467182282268
- name: spread_fit.main.exponent
  value: 1.6732798871275811
  stderr: 0.170596502845787
- name: spread_fit.main.chi2
  value: 4.1717856753642275
  stderr: 0.0
- name: spread_fit.main.dof
  value: 1.0
  stderr: 0.0
- name: spread_fit.main.p_value
  value: 0.04110245852393682
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.limit
  value: 0.8955069136660122
  stderr: 0.0030203739156845887
- name: centre_gamma_fit.main.ratio_1.amplitude
  value: 35.93307348274212
  stderr: 182.95601737995366
- name: centre_gamma_fit.main.ratio_1.exponent
  value: 2.7667164083905713
  stderr: 1.888964406632418
- name: centre_gamma_fit.main.ratio_1.chi2
  value: 330.04393268247134
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.p_value
  value: 2.14719073815951e-72
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.fitted
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.limit
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.main.ratio_5.amplitude
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.main.ratio_5.exponent
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.main.ratio_5.chi2
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.dof
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.limit
  value: 1.0235996169809471
  stderr: 0.025293106039431423
- name: centre_gamma_fit.main.ratio_25.amplitude
  value: -4.474754352585496
  stderr: 0.6087221976811767
- name: centre_gamma_fit.main.ratio_25.exponent
  value: 0.8520286198882291
  stderr: 0.0704938999974467
- name: centre_gamma_fit.main.ratio_25.chi2
  value: 287.389494898947
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.p_value
  value: 1.842342947701127e-64
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_1
  value: 0.9783156846827677
  stderr: 0.0017394204114806703
- name: bulk_gamma.elastic.lz_16.ratio_1
  value: 0.9744510006070238
  stderr: 0.0017313474144092708
- name: heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 0.5021890188524027
  stderr: 0.00036973311398588764
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_1
  value: 0.0021890188524027465
  stderr: 0.00036973311398588764
- name: peak_area_fraction.elastic.lz_16.ratio_1
  value: 0.11308497649381248
  stderr: 0.000057572747644606026
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: 0.7101718752191604
  stderr: 0.004914132976279193
- name: recollision_fraction.elastic.lz_16.ratio_1
  value: 0.07765041666666667
  stderr: 0.00013518863584600875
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
  value: 0.860276754401279
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_1
  value: 0.6915105935140524
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 1.3238910186650676
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_1
  value: -1.0621256060268198
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: 0.29494880854613353
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_1
  value: -0.9310275165026493
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_16.ratio_1
  value: 32.70316548099617
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_25
  value: 0.6958564437895974
  stderr: 0.0007677986959411654
- name: bulk_gamma.elastic.lz_16.ratio_25
  value: 0.6673489193635239
  stderr: 0.0005579367001046527
- name: heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: 0.5746637843949983
  stderr: 0.00031733458638484493
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_25
  value: 0.07466378439499832
  stderr: 0.00031733458638484493
- name: peak_area_fraction.elastic.lz_16.ratio_25
  value: 0.13063497000025123
  stderr: 0.00013848714986103094
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: 0.9315763897768462
  stderr: 0.00364107052089701
- name: recollision_fraction.elastic.lz_16.ratio_25
  value: 0.08330208333333333
  stderr: 0.00011331484005279484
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
  value: -0.8255639839581249
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_25
  value: -1.0802788725220407
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: -1.0769630023906642
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_25
  value: -0.6541131396683538
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: -0.6530250415088837
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_25
  value: -0.7455475246376533
  stderr: 1.0
- name: centre_gamma.elastic.lz_32.ratio_1
  value: 0.9927529499957517
  stderr: 0.0006848574402218866
- name: bulk_gamma.elastic.lz_32.ratio_1
  value: 0.9920221271786808
  stderr: 0.0008992697728971064
- name: heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: 0.5013774950304827
  stderr: 0.0006550619627793392
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_1
  value: 0.0013774950304826783
  stderr: 0.0006550619627793392
- name: peak_area_fraction.elastic.lz_32.ratio_1
  value: 0.11439125789491444
  stderr: 0.0000862904780368296
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: 0.6836894153926094
  stderr: 0.004224750215647442
- name: recollision_fraction.elastic.lz_32.ratio_1
  value: 0.08171489583333333
  stderr: 0.0000838489165762558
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
  value: 0.7053826810930898
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_1
  value: -0.6683956855688136
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: -0.7214102123642774
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_1
  value: -0.3885136102319441
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: 1.272708468875999
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_1
  value: -0.46851135088250445
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_32.ratio_1
  value: 31.400985649485495
  stderr: 0.0
- name: centre_gamma.elastic.lz_32.ratio_25
  value: 0.9254124311317249
  stderr: 0.001024709333675203
- name: bulk_gamma.elastic.lz_32.ratio_25
  value: 0.901588619277477
  stderr: 0.0009963119804778766
- name: heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 0.5545647841767526
  stderr: 0.0007443315184107752
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_25
  value: 0.05456478417675259
  stderr: 0.0007443315184107752
- name: peak_area_fraction.elastic.lz_32.ratio_25
  value: 0.14823723716136808
  stderr: 0.00025616338775853205
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 0.8303636768599444
  stderr: 0.006134054959364931
- name: recollision_fraction.elastic.lz_32.ratio_25
  value: 0.085326875
  stderr: 0.00010253142060998467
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
  value: -2.167289481634309
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_25
  value: -1.1404313519715434
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 0.5843423070594796
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_25
  value: 0.4702299445361201
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 0.2881140853300376
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_25
  value: 0.78698264461601
  stderr: 1.0
- name: centre_gamma.elastic.lz_64.ratio_1
  value: 0.9976299263604815
  stderr: 0.0014437453439188495
- name: bulk_gamma.elastic.lz_64.ratio_1
  value: 0.9984194507696161
  stderr: 0.0011627926865772477
- name: heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: 0.5021722136250881
  stderr: 0.00027030870651291905
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_1
  value: 0.0021722136250881263
  stderr: 0.00027030870651291905
- name: peak_area_fraction.elastic.lz_64.ratio_1
  value: 0.11528406104145214
  stderr: 0.0001551927972379816
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: 0.6553641234369517
  stderr: 0.003874210268180993
- name: recollision_fraction.elastic.lz_64.ratio_1
  value: 0.08364557291666666
  stderr: 0.000032814218350697645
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
  value: -0.06701503260144602
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_1
  value: 0.008091120396363206
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: 0.8214653123687111
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_1
  value: 0.12960543494675353
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: 1.648603976440738
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_1
  value: 0.3732078193338185
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_64.ratio_1
  value: 30.755758620434822
  stderr: 0.0
- name: centre_gamma.elastic.lz_64.ratio_25
  value: 0.991302921960707
  stderr: 0.002122487892532798
- name: bulk_gamma.elastic.lz_64.ratio_25
  value: 0.985345573225613
  stderr: 0.001051811785390576
- name: heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: 0.5302518401926338
  stderr: 0.0005440469886256981
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_25
  value: 0.030251840192633828
  stderr: 0.0005440469886256981
- name: peak_area_fraction.elastic.lz_64.ratio_25
  value: 0.16086563119970498
  stderr: 0.0002687955840267888
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: 0.7158654006989443
  stderr: 0.00822046107100682
- name: recollision_fraction.elastic.lz_64.ratio_25
  value: 0.08587213541666666
  stderr: 0.00007281742555637172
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
  value: 0.9526075312116087
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_25
  value: 0.23065591773022162
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: 0.2402402243135213
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_25
  value: 0.2180605778981204
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: 0.4035650519826062
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_25
  value: -0.06447776560416743
  stderr: 1.0
- name: centre_gamma.elastic.lz_128.ratio_1
  value: 0.9989614841316701
  stderr: 0.0012006524868271985
- name: bulk_gamma.elastic.lz_128.ratio_1
  value: 1.000612204608903
  stderr: 0.0003777565759444139
- name: heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: 0.5010154132576767
  stderr: 0.0006756333485552957
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_1
  value: 0.0010154132576767338
  stderr: 0.0006756333485552957
- name: peak_area_fraction.elastic.lz_128.ratio_1
  value: 0.11598573647461544
  stderr: 0.0001272457967566789
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: 0.6576689861396907
  stderr: 0.0032622636103779787
- name: recollision_fraction.elastic.lz_128.ratio_1
  value: 0.08475721354166667
  stderr: 0.00004441021367003323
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
  value: 2.3205172872148476
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_1
  value: 1.6041052065776973
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: 0.11164011121263505
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_1
  value: 0.434837892015918
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: -2.808037261963889
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_1
  value: -1.0225292858789374
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_128.ratio_1
  value: 29.303484601763525
  stderr: 0.0
- name: centre_gamma.elastic.lz_128.ratio_25
  value: 0.9959590360746099
  stderr: 0.0021940621024337786
- name: bulk_gamma.elastic.lz_128.ratio_25
  value: 0.9968159297775293
  stderr: 0.0009052876104529658
- name: heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: 0.5144555248202795
  stderr: 0.000594530725070759
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_25
  value: 0.014455524820279453
  stderr: 0.000594530725070759
- name: peak_area_fraction.elastic.lz_128.ratio_25
  value: 0.16784449290167575
  stderr: 0.0003287684646702053
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: 0.6682031924336782
  stderr: 0.0043787566286689035
- name: recollision_fraction.elastic.lz_128.ratio_25
  value: 0.08617192708333334
  stderr: 0.00007075804329787707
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
  value: 1.3580688723186787
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_25
  value: 0.32882197343295566
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: -0.43048217337454664
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_25
  value: 0.1203338791328606
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: 0.34342676263709376
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_25
  value: 0.2829354823232983
  stderr: 1.0
- name: centre_gamma_spread.elastic.lz_16.ratio_25_minus_ratio_1
  value: -0.2824592408931703
  stderr: 0.0019013411596461426
- name: centre_gamma_spread.elastic.lz_32.ratio_25_minus_ratio_1
  value: -0.06734051886402681
  stderr: 0.0012325010880110223
- name: centre_gamma_spread.elastic.lz_64.ratio_25_minus_ratio_1
  value: -0.006327004399774516
  stderr: 0.002566973991304874
- name: centre_gamma_spread.elastic.lz_128.ratio_25_minus_ratio_1
  value: -0.003002448057060181
  stderr: 0.002501094741000522
- name: spread_fit.elastic.points
  value: 4.0
  stderr: 0.0
- name: spread_fit.elastic.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.elastic.limit
  value: 0.005533711593394913
  stderr: 0.002545477505053288
- name: spread_fit.elastic.amplitude
  value: -72.57190670726848
  stderr: 9.69790059623178
- name: spread_fit.elastic.exponent
  value: 1.9941270635549313
  stderr: 0.05031316656368794
- name: spread_fit.elastic.chi2
  value: 8.746601675644571
  stderr: 0.0
- name: spread_fit.elastic.dof
  value: 1.0
  stderr: 0.0
- name: spread_fit.elastic.p_value
  value: 0.003101795439950349
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.limit
  value: 0.9997663245061984
  stderr: 0.0015044203639660299
- name: centre_gamma_fit.elastic.ratio_1.amplitude
  value: -1.8992913613767004
  stderr: 1.6248223753250226
- name: centre_gamma_fit.elastic.ratio_1.exponent
  value: 1.6168459162772193
  stderr: 0.31446690249474957
- name: centre_gamma_fit.elastic.ratio_1.chi2
  value: 0.013254121073503232
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.p_value
  value: 0.9083448209218051
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.limit
  value: 1.0055835426181392
  stderr: 0.0022176854519733533
- name: centre_gamma_fit.elastic.ratio_25.amplitude
  value: -70.97090480494568
  stderr: 7.136070740292203
- name: centre_gamma_fit.elastic.ratio_25.exponent
  value: 1.9599804527762317
  stderr: 0.03840204314703479
- name: centre_gamma_fit.elastic.ratio_25.chi2
  value: 12.738299415139611
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.p_value
  value: 0.0003582432805846611
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_32.ratio_1
  value: 1.00158076412756
  stderr: 0.0016258696401668478
- name: bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: 0.998860246604081
  stderr: 0.0006611789478589035
- name: heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: 0.4997838662847238
  stderr: 0.00042172995908928306
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_32.ratio_1
  value: -0.00021613371527617886
  stderr: 0.00042172995908928306
- name: peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.10569541559157598
  stderr: 0.00007609458576032293
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: 0.6494739121644652
  stderr: 0.0037188046678064816
- name: recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.08281239583333333
  stderr: 0.00013300997224183534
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
  value: -1.4306214434918307
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: -1.5654160604317258
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: -1.382274813555485
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: -1.0617178383134658
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: -0.05932894020188425
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.7268975815854415
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_32.ratio_1
  value: 2.7406405802650484
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_128.ratio_1
  value: 1.0004924198515392
  stderr: 0.0020517277659682152
- name: bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: 0.9998122694685551
  stderr: 0.0005128708864563968
- name: heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: 0.5006296247180074
  stderr: 0.0008242392160414064
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_128.ratio_1
  value: 0.0006296247180074266
  stderr: 0.0008242392160414064
- name: peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.10362378811281565
  stderr: 0.00017778664332741118
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: 0.6503361341034499
  stderr: 0.006299884788933021
- name: recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.08512890625
  stderr: 0.000037322823634640775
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
  value: -0.16022056838510337
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: 1.1060226487546514
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: -0.7908437259400246
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.8396847916769421
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: -0.09926538719049162
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: -0.973154615651654
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_128.ratio_1
  value: 3.889186246647602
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
  value: 1.074582621658232
  stderr: 0.010502255398746337
- name: bulk_gamma.lx_24.lz_128.ratio_1
  value: 1.240371466488714
  stderr: 0.011281578769702365
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: 0.571946320060077
  stderr: 0.00027982981728685125
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_1
  value: 0.07194632006007695
  stderr: 0.00027982981728685125
- name: peak_area_fraction.lx_24.lz_128.ratio_1
  value: 0.315067445007545
  stderr: 0.004202808649900323
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: 1.0214490846178879
  stderr: 0.02582970930642614
- name: recollision_fraction.lx_24.lz_128.ratio_1
  value: 0.1471684375
  stderr: 0.0002127091750309824
- name: sampled_collisions.lx_24.lz_128.ratio_1
  value: 19200000.0
  stderr: 0.0
- name: regime.lx_24.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationary.lx_24.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.lx_24.lz_128.ratio_1
  value: 0.32491363147903757
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_1
  value: -0.14659578654762642
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: 0.11038393980542902
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_1
  value: 0.12464785037688947
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: 0.06552632866088537
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_1
  value: -0.6348383110302118
  stderr: 1.0
- name: equipartition_max_abs_z.lx_24.lz_128.ratio_1
  value: 35.90941574912474
  stderr: 0.0
- name: centre_gamma.lx_24.lz_128.ratio_25
  value: 0.9757558172720189
  stderr: 0.017607486747427317
- name: bulk_gamma.lx_24.lz_128.ratio_25
  value: 1.1210122902045945
  stderr: 0.01736773868783308
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: 0.5842081600932804
  stderr: 0.0004407372132383375
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_25
  value: 0.08420816009328036
  stderr: 0.0004407372132383375
- name: peak_area_fraction.lx_24.lz_128.ratio_25
  value: 0.1776616598375101
  stderr: 0.0018111698405788685
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: 0.9336996975792162
  stderr: 0.00481580983030667
- name: recollision_fraction.lx_24.lz_128.ratio_25
  value: 0.14480411458333334
  stderr: 0.00034942799273600687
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
  value: 2.0448293690351433
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_25
  value: 1.040242120464432
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: 1.226920181944799
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_25
  value: -0.46573173720211325
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: -0.19426999849364157
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_25
  value: 0.37096461960850985
  stderr: 1.0
- name: centre_gamma_spread.lx_24.lz_128.ratio_25_minus_ratio_1
  value: -0.09882680438621305
  stderr: 0.020501730610397874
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
  value: 1.0042026463526508
  stderr: 0.006675709033844274
- name: bulk_gamma.lx_96.lz_128.ratio_1
  value: 1.0858741085399741
  stderr: 0.004290971957762263
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: 0.5578372189598907
  stderr: 0.0002217253095206931
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_1
  value: 0.05783721895989069
  stderr: 0.0002217253095206931
- name: peak_area_fraction.lx_96.lz_128.ratio_1
  value: 0.3548861980715499
  stderr: 0.0011912903553186584
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: 30.507780783114946
  stderr: 1.0006132364047744
- name: recollision_fraction.lx_96.lz_128.ratio_1
  value: 0.15679641927083332
  stderr: 0.00019098175204368748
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
  value: 1.9009456956544224
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_1
  value: -0.7310634423985521
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: -0.18251166136173136
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_1
  value: 0.9482829852439313
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: 0.3028474154523575
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_1
  value: -0.6970843499773164
  stderr: 1.0
- name: equipartition_max_abs_z.lx_96.lz_128.ratio_1
  value: 43.86483509791251
  stderr: 0.0
- name: centre_gamma.lx_96.lz_128.ratio_25
  value: 0.9895381144672009
  stderr: 0.006731591485906361
- name: bulk_gamma.lx_96.lz_128.ratio_25
  value: 1.0237729993226592
  stderr: 0.006052682936701549
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: 0.5708966384719377
  stderr: 0.00037541931026204576
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_25
  value: 0.07089663847193772
  stderr: 0.00037541931026204576
- name: peak_area_fraction.lx_96.lz_128.ratio_25
  value: 0.23802115684732036
  stderr: 0.002148745172030592
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: 44.90525199168207
  stderr: 2.8161812399592034
- name: recollision_fraction.lx_96.lz_128.ratio_25
  value: 0.1486178125
  stderr: 0.0005402472803688442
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
  value: 0.7156390310151655
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_25
  value: 0.7356621114702199
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: 1.249178587715972
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_25
  value: 0.6470719660843427
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: -0.6539124549360243
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_25
  value: -0.5373145342141054
  stderr: 1.0
- name: centre_gamma_spread.lx_96.lz_128.ratio_25_minus_ratio_1
  value: -0.014664531885449916
  stderr: 0.00948047546474738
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
  value: 0.9041172168365113
  stderr: 0.001332828701414902
- name: bulk_gamma.maxwell.lz_32.ratio_1
  value: 0.9192110799547824
  stderr: 0.0008647224786406124
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: 0.5236976109199692
  stderr: 0.00019027027589198155
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_1
  value: 0.023697610919969248
  stderr: 0.00019027027589198155
- name: peak_area_fraction.maxwell.lz_32.ratio_1
  value: 0.12566650596950987
  stderr: 0.00015282089680437684
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: 0.8787570274751547
  stderr: 0.00662999776752863
- name: recollision_fraction.maxwell.lz_32.ratio_1
  value: 0.08864322916666667
  stderr: 0.00008388706467945886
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
  value: 0.819805854952819
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_1
  value: -0.3216531004985502
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: 0.055632664381479874
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_1
  value: -0.4990837767471452
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: -0.04201437114108007
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_1
  value: -2.113998353601451
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_32.ratio_1
  value: 93.13383812486695
  stderr: 0.0
- name: centre_gamma.maxwell.lz_32.ratio_25
  value: 0.7888260304287198
  stderr: 0.001460210253187087
- name: bulk_gamma.maxwell.lz_32.ratio_25
  value: 0.7555269087609853
  stderr: 0.0007140756218598174
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: 0.5670129513357567
  stderr: 0.0003658844363598157
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_25
  value: 0.06701295133575669
  stderr: 0.0003658844363598157
- name: peak_area_fraction.maxwell.lz_32.ratio_25
  value: 0.11791998434945254
  stderr: 0.0002107825216039995
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: 1.1685626938813418
  stderr: 0.012356002611631695
- name: recollision_fraction.maxwell.lz_32.ratio_25
  value: 0.0905278125
  stderr: 0.00008238537273313137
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
  value: -0.5535583310303158
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_25
  value: -0.857937203758177
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: -0.8294194304104728
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_25
  value: 1.0734428485362877
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: -0.06744157533286703
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_25
  value: -0.7884681905828959
  stderr: 1.0
- name: centre_gamma.maxwell.lz_128.ratio_1
  value: 0.9331554749583898
  stderr: 0.006776453366802985
- name: bulk_gamma.maxwell.lz_128.ratio_1
  value: 1.0713762364054378
  stderr: 0.0052014505634013
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: 0.5606084759621601
  stderr: 0.00030537783883350685
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_1
  value: 0.060608475962160124
  stderr: 0.00030537783883350685
- name: peak_area_fraction.maxwell.lz_128.ratio_1
  value: 0.37024632409214303
  stderr: 0.0018629672992709803
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: 5.503128966341821
  stderr: 0.11491705430205928
- name: recollision_fraction.maxwell.lz_128.ratio_1
  value: 0.15179953125
  stderr: 0.00003897253031841329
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
  value: 1.0132755927722545
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_1
  value: 0.7719081001955891
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: 0.01800384034097909
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_1
  value: -0.7249052061992993
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: -1.2246132983695253
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_1
  value: 1.7882399253546581
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_128.ratio_1
  value: 25.735912567906162
  stderr: 0.0
- name: centre_gamma.maxwell.lz_128.ratio_25
  value: 0.933282117820281
  stderr: 0.010954892541717496
- name: bulk_gamma.maxwell.lz_128.ratio_25
  value: 1.0506515709498008
  stderr: 0.00879121437479522
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: 0.5761224999317348
  stderr: 0.0003237873287042136
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_25
  value: 0.07612249993173481
  stderr: 0.0003237873287042136
- name: peak_area_fraction.maxwell.lz_128.ratio_25
  value: 0.20713282582072592
  stderr: 0.0027745547598526828
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: 6.902607584866585
  stderr: 0.18039819447644442
- name: recollision_fraction.maxwell.lz_128.ratio_25
  value: 0.142730078125
  stderr: 0.00016529395139238605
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
  value: -1.079417905225245
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_25
  value: -0.8725084803048325
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: -0.4576750957191694
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_25
  value: -1.0858554025481135
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: 0.6996329633002698
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_25
  value: 0.9845950483684575
  stderr: 1.0
- name: centre_gamma_spread.maxwell.lz_32.ratio_25_minus_ratio_1
  value: -0.11529118640779146
  stderr: 0.0019770296737348252
- name: centre_gamma_spread.maxwell.lz_128.ratio_25_minus_ratio_1
  value: 0.0001266428618912352
  stderr: 0.012881381557621571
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
