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
  value: 0.9133666481963061
  stderr: 0.0014305413436773743
  headline: true
- name: bulk_gamma.main.lz_16.ratio_1
  value: 0.9130986608271592
  stderr: 0.0011085898816732376
- name: heavy_share_of_central_half.main.lz_16.ratio_1
  value: 0.5091062919218696
  stderr: 0.00018987523720641875
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_1
  value: 0.009106291921869625
  stderr: 0.00018987523720641875
- name: peak_area_fraction.main.lz_16.ratio_1
  value: 0.10750267704743476
  stderr: 0.00008423664124981393
- name: transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: 0.829484279709076
  stderr: 0.002821677694387829
- name: recollision_fraction.main.lz_16.ratio_1
  value: 0.0806499074074074
  stderr: 0.00007155365160843133
- name: sampled_collisions.main.lz_16.ratio_1
  value: 10800000.0
  stderr: 0.0
- name: regime.main.lz_16.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_16.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_16.ratio_1
  value: -0.3520680380053196
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_1
  value: -1.0288565310567122
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_1
  value: 1.0711381257840982
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_1
  value: -0.8237554088886655
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: -0.6173838138621208
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_1
  value: 3.8050628460111864
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_16.ratio_1
  value: 76.35694605979624
  stderr: 0.0
- name: centre_gamma.main.lz_16.ratio_5
  value: 0.7224632990298316
  stderr: 0.0010979492328003948
  headline: true
- name: bulk_gamma.main.lz_16.ratio_5
  value: 0.7047842545572615
  stderr: 0.0008085944871181465
- name: heavy_share_of_central_half.main.lz_16.ratio_5
  value: 0.5381721823697913
  stderr: 0.00028391209319230813
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_5
  value: 0.03817218236979125
  stderr: 0.00028391209319230813
- name: peak_area_fraction.main.lz_16.ratio_5
  value: 0.11102136620627955
  stderr: 0.00009131301986711479
- name: transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: 0.9729290411539837
  stderr: 0.005169832097038926
- name: recollision_fraction.main.lz_16.ratio_5
  value: 0.08425657407407408
  stderr: 0.00009744926544574585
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
  value: 0.4721187601606257
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_5
  value: 0.7204618718220969
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_5
  value: 0.40343489422739465
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_5
  value: -0.6737165570558523
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: 0.5537314127742282
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_5
  value: 0.3317148886613081
  stderr: 1.0
- name: centre_gamma.main.lz_16.ratio_25
  value: 0.6053787594480886
  stderr: 0.0010761300690189566
  headline: true
- name: bulk_gamma.main.lz_16.ratio_25
  value: 0.580090824598211
  stderr: 0.0008834126536595706
- name: heavy_share_of_central_half.main.lz_16.ratio_25
  value: 0.5721781612266349
  stderr: 0.0002962358293007339
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_25
  value: 0.0721781612266349
  stderr: 0.0002962358293007339
- name: peak_area_fraction.main.lz_16.ratio_25
  value: 0.12533547702282516
  stderr: 0.00011135177534718329
- name: transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: 1.1344922835168862
  stderr: 0.005400265856536245
- name: recollision_fraction.main.lz_16.ratio_25
  value: 0.08678462962962963
  stderr: 0.00008703077898977936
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
  value: -1.2056231821340149
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_25
  value: -1.140088282805564
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_25
  value: -0.6110784781747854
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_25
  value: -0.833258451823092
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: 0.07029412831999282
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_25
  value: 0.4553366922227551
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_1
  value: 0.8998994929625781
  stderr: 0.0011974267980653988
  headline: true
- name: bulk_gamma.main.lz_32.ratio_1
  value: 0.9072708902818793
  stderr: 0.0009320389034147269
- name: heavy_share_of_central_half.main.lz_32.ratio_1
  value: 0.5251254833103167
  stderr: 0.0002782806019651433
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_1
  value: 0.02512548331031672
  stderr: 0.0002782806019651433
- name: peak_area_fraction.main.lz_32.ratio_1
  value: 0.12006227777584712
  stderr: 0.00011678224447154276
- name: transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 0.9257177417483661
  stderr: 0.005036578821869262
- name: recollision_fraction.main.lz_32.ratio_1
  value: 0.08701416666666667
  stderr: 0.00006995605659810105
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
  value: 1.8598519695160587
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_1
  value: 0.5096522066005784
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_1
  value: -0.9269543281330553
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_1
  value: -1.0253972871141355
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 1.292878652033587
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_1
  value: -1.0440483299076735
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_32.ratio_1
  value: 86.99114289180233
  stderr: 0.0
- name: centre_gamma.main.lz_32.ratio_5
  value: 0.8346275222649755
  stderr: 0.0008882639557095827
  headline: true
- name: bulk_gamma.main.lz_32.ratio_5
  value: 0.8197551691930597
  stderr: 0.0007208297108675263
- name: heavy_share_of_central_half.main.lz_32.ratio_5
  value: 0.5427390113479558
  stderr: 0.0001995907228727854
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_5
  value: 0.04273901134795577
  stderr: 0.0001995907228727854
- name: peak_area_fraction.main.lz_32.ratio_5
  value: 0.11381018684191634
  stderr: 0.00012391024798191847
- name: transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 1.0770662989105606
  stderr: 0.006274393209505817
- name: recollision_fraction.main.lz_32.ratio_5
  value: 0.0881861574074074
  stderr: 0.00007432576809229408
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
  value: 1.1812886837396717
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_5
  value: 1.120551618011385
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_5
  value: 1.453943780945259
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_5
  value: 0.5077713369021123
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: -0.1231915057039182
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_5
  value: 0.86544593328569
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_25
  value: 0.7883603452383116
  stderr: 0.0008591131796677855
  headline: true
- name: bulk_gamma.main.lz_32.ratio_25
  value: 0.7599426979618656
  stderr: 0.0004788156022540605
- name: heavy_share_of_central_half.main.lz_32.ratio_25
  value: 0.5645597237958223
  stderr: 0.00021039779694550774
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_25
  value: 0.06455972379582231
  stderr: 0.00021039779694550774
- name: peak_area_fraction.main.lz_32.ratio_25
  value: 0.1240877733294274
  stderr: 0.00016152477246289434
- name: transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: 1.219301819298639
  stderr: 0.0056613186798369465
- name: recollision_fraction.main.lz_32.ratio_25
  value: 0.08929546296296297
  stderr: 0.00005176501735444315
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
  value: -1.4440984279737257
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_25
  value: 0.15328694134401877
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_25
  value: -0.6994451925132181
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_25
  value: 0.6548223426900228
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: -0.22526203156089972
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_25
  value: -1.313826266179198
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_1
  value: 0.87527891601181
  stderr: 0.0010980533097601603
  headline: true
- name: bulk_gamma.main.lz_64.ratio_1
  value: 0.9186899144130981
  stderr: 0.00069660252063864
- name: heavy_share_of_central_half.main.lz_64.ratio_1
  value: 0.5560245500084513
  stderr: 0.00024491259887004857
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_1
  value: 0.0560245500084513
  stderr: 0.00024491259887004857
- name: peak_area_fraction.main.lz_64.ratio_1
  value: 0.17412289256122895
  stderr: 0.00014535654280646026
- name: transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: 1.6592466260481382
  stderr: 0.014734550306178337
- name: recollision_fraction.main.lz_64.ratio_1
  value: 0.10042266203703704
  stderr: 0.00006557737135349286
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
  value: 0.0534076804535282
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_1
  value: -0.697647126065691
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_1
  value: 0.4300285340147291
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_1
  value: -0.20113552443831462
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: 0.3565071532705968
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_1
  value: -0.7708951335243761
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_64.ratio_1
  value: 92.57320210316368
  stderr: 0.0
- name: centre_gamma.main.lz_64.ratio_5
  value: 0.8523427578986883
  stderr: 0.0010933563908647982
  headline: true
- name: bulk_gamma.main.lz_64.ratio_5
  value: 0.8701172255537971
  stderr: 0.0006660613182949231
- name: heavy_share_of_central_half.main.lz_64.ratio_5
  value: 0.5636283208953141
  stderr: 0.000281658908159751
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_5
  value: 0.06362832089531412
  stderr: 0.000281658908159751
- name: peak_area_fraction.main.lz_64.ratio_5
  value: 0.16142484431030535
  stderr: 0.000153215262664735
- name: transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: 1.7579819944748973
  stderr: 0.01697571953661891
- name: recollision_fraction.main.lz_64.ratio_5
  value: 0.0990500462962963
  stderr: 0.00006939262681857529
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
  value: 0.8897777052446095
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_5
  value: -0.3797948190499294
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_5
  value: 1.5627196129421446
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_5
  value: -0.05640156402132304
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: -0.6116383055921367
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_5
  value: 0.10029908685602172
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_25
  value: 0.8241759237607247
  stderr: 0.00149331732613453
  headline: true
- name: bulk_gamma.main.lz_64.ratio_25
  value: 0.8184798077004919
  stderr: 0.0006437312055553072
- name: heavy_share_of_central_half.main.lz_64.ratio_25
  value: 0.5736806679478493
  stderr: 0.00024286575378867282
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_25
  value: 0.07368066794784933
  stderr: 0.00024286575378867282
- name: peak_area_fraction.main.lz_64.ratio_25
  value: 0.1356876405677859
  stderr: 0.00016044328552747343
- name: transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 1.6667310383877392
  stderr: 0.011481851725789862
- name: recollision_fraction.main.lz_64.ratio_25
  value: 0.0956555324074074
  stderr: 0.000051440706580708563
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
  value: 0.6688219304518127
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_25
  value: 1.0401238864212006
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_25
  value: 1.248507192977314
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_25
  value: -0.3400529798814993
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 1.107714306059118
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_25
  value: -0.49639672502991106
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_1
  value: 0.9534139558985816
  stderr: 0.004944705654930236
  headline: true
- name: bulk_gamma.main.lz_128.ratio_1
  value: 1.0888989618907257
  stderr: 0.004805448362901768
- name: heavy_share_of_central_half.main.lz_128.ratio_1
  value: 0.5634006696062939
  stderr: 0.00020989846990743116
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_1
  value: 0.06340066960629387
  stderr: 0.00020989846990743116
- name: peak_area_fraction.main.lz_128.ratio_1
  value: 0.3499039001219617
  stderr: 0.0013503844230143768
- name: transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 5.715665977546729
  stderr: 0.11881934475941354
- name: recollision_fraction.main.lz_128.ratio_1
  value: 0.14988266203703704
  stderr: 0.0000821308212616772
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
  value: -0.12051579041931149
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_1
  value: -0.35420109739164035
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_1
  value: -1.4173905233322146
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_1
  value: -0.12702182312451898
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: -0.6896953007580789
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_1
  value: -0.7569229014043407
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_128.ratio_1
  value: 39.61169807337954
  stderr: 0.0
- name: centre_gamma.main.lz_128.ratio_5
  value: 0.9715412844323636
  stderr: 0.004874955159671816
  headline: true
- name: bulk_gamma.main.lz_128.ratio_5
  value: 1.090910954689035
  stderr: 0.003992895591683958
- name: heavy_share_of_central_half.main.lz_128.ratio_5
  value: 0.5675524257913123
  stderr: 0.0002303241977996906
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_5
  value: 0.06755242579131226
  stderr: 0.0002303241977996906
- name: peak_area_fraction.main.lz_128.ratio_5
  value: 0.3133388264860158
  stderr: 0.001633382364521844
- name: transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: 6.194902508691648
  stderr: 0.11229712655586109
- name: recollision_fraction.main.lz_128.ratio_5
  value: 0.14882711805555557
  stderr: 0.00009627386912073587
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
  value: -0.9037557222358663
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_5
  value: 0.36467770676815325
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_5
  value: -0.800388303856916
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_5
  value: -0.9758046460771101
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: 0.3477078298542688
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_5
  value: 0.8618502431137949
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_25
  value: 0.9321476406123562
  stderr: 0.006478649485089569
  headline: true
- name: bulk_gamma.main.lz_128.ratio_25
  value: 1.0562742239470622
  stderr: 0.0047965018506446215
- name: heavy_share_of_central_half.main.lz_128.ratio_25
  value: 0.5770889885189913
  stderr: 0.0002668274184361788
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_25
  value: 0.07708898851899126
  stderr: 0.0002668274184361788
- name: peak_area_fraction.main.lz_128.ratio_25
  value: 0.20225670680633456
  stderr: 0.0014876518202016377
- name: transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 6.80593997149504
  stderr: 0.0813479844812157
- name: recollision_fraction.main.lz_128.ratio_25
  value: 0.14234540509259258
  stderr: 0.00016714717674079816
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
  value: 1.2855844189284937
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_25
  value: 1.524320868924508
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_25
  value: -0.1802445515239441
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_25
  value: -0.20051129343665294
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 0.8802313149214708
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_25
  value: 0.097323690802042
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_1
  value: 3.3417674134213304
  stderr: 0.09678324799634962
  headline: true
- name: bulk_gamma.main.lz_256.ratio_1
  value: 2.4981609311081847
  stderr: 0.1284344240165232
- name: heavy_share_of_central_half.main.lz_256.ratio_1
  value: 0.5460476201954693
  stderr: 0.00014466013179727797
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_1
  value: 0.04604762019546926
  stderr: 0.00014466013179727797
- name: peak_area_fraction.main.lz_256.ratio_1
  value: 0.532569924913824
  stderr: 0.0167010900223714
- name: transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: 2.33426932690178
  stderr: 0.06441322925918486
- name: recollision_fraction.main.lz_256.ratio_1
  value: 0.19496300347222223
  stderr: 0.0005560334929253555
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
  value: -0.7931171348752023
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_1
  value: -1.1216479673481972
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_1
  value: -0.1387642705963696
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_1
  value: 0.4764932422428848
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: 0.9891256575420473
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_1
  value: -0.9927864227776655
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_256.ratio_1
  value: 27.799848117814467
  stderr: 0.0
- name: centre_gamma.main.lz_256.ratio_5
  value: 3.114277931703302
  stderr: 0.12136087554809911
  headline: true
- name: bulk_gamma.main.lz_256.ratio_5
  value: 2.482296624378662
  stderr: 0.11667859122569975
- name: heavy_share_of_central_half.main.lz_256.ratio_5
  value: 0.5461511547623048
  stderr: 0.00018076802777782706
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_5
  value: 0.0461511547623048
  stderr: 0.00018076802777782706
- name: peak_area_fraction.main.lz_256.ratio_5
  value: 0.5225374623194919
  stderr: 0.014662221477990423
- name: transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: 2.42185666558602
  stderr: 0.0613495724301255
- name: recollision_fraction.main.lz_256.ratio_5
  value: 0.19553946759259258
  stderr: 0.0006424016179094247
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
  value: -0.49626641970397334
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_5
  value: -0.8297279790398211
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_5
  value: -0.6731560486064001
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_5
  value: 1.1260865865877134
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: -0.0002799658970691249
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_5
  value: -0.0788959031884134
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_25
  value: 2.9367792829073984
  stderr: 0.12009850832552228
  headline: true
- name: bulk_gamma.main.lz_256.ratio_25
  value: 2.918467519207164
  stderr: 0.14758696436817992
- name: heavy_share_of_central_half.main.lz_256.ratio_25
  value: 0.550553223993511
  stderr: 0.0006207010307896663
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_25
  value: 0.05055322399351103
  stderr: 0.0006207010307896663
- name: peak_area_fraction.main.lz_256.ratio_25
  value: 0.3905101079510401
  stderr: 0.02070177399328002
- name: transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: 2.5139993826243456
  stderr: 0.07891773920263045
- name: recollision_fraction.main.lz_256.ratio_25
  value: 0.20013271412037037
  stderr: 0.0012481786445410772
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
  value: -0.18447960510638511
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_25
  value: 1.137836795298643
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_25
  value: -0.6453127045564561
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_25
  value: -0.4371007213200288
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: 0.5217822653813414
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_25
  value: 0.9902066918196236
  stderr: 1.0
- name: centre_gamma_spread.main.lz_16.ratio_25_minus_ratio_1
  value: -0.3079878887482175
  stderr: 0.0017901129744842955
- name: centre_gamma_spread.main.lz_32.ratio_25_minus_ratio_1
  value: -0.11153914772426654
  stderr: 0.001473738915888444
- name: centre_gamma_spread.main.lz_64.ratio_25_minus_ratio_1
  value: -0.05110299225108528
  stderr: 0.001853568910941491
- name: centre_gamma_spread.main.lz_128.ratio_25_minus_ratio_1
  value: -0.021266315286225357
  stderr: 0.008150031482426948
- name: centre_gamma_spread.main.lz_256.ratio_25_minus_ratio_1
  value: -0.404988130513932
  stderr: 0.15424217579747265
- name: spread_fit.main.points
  value: 4.0
  stderr: 0.0
- name: spread_fit.main.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.main.limit
  value: -0.00006926959035100729
  stderr: 0.028129762703605017
  headline: true
- name: spread_fit.main.amplitude
  value: -5.579025687658533
  stderr: 7.25228026349081
- name: spread_fit.main.exponent
  value: 1.1290379992213464
  stderr: 0.4468851370552873
- name: spread_fit.main.chi2
  value: 6.6018954599598985
  stderr: 0.0
- name: spread_fit.main.dof
  value: 1.0
  stderr: 0.0
- name: spread_fit.main.p_value
  value: 0.01018702642071208
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.fitted
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.limit
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.main.ratio_1.amplitude
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.main.ratio_1.exponent
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.main.ratio_1.chi2
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.dof
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.limit
  value: 0.8701342774659214
  stderr: 0.0020151196459661084
- name: centre_gamma_fit.main.ratio_5.amplitude
  value: -34.752531290902986
  stderr: 7.158468446864885
- name: centre_gamma_fit.main.ratio_5.exponent
  value: 1.9705298897555308
  stderr: 0.07818564937134029
- name: centre_gamma_fit.main.ratio_5.chi2
  value: 857.822643844941
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.p_value
  value: 5.323284326192154e-187
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.limit
  value: 0.8461132117819824
  stderr: 0.0025631272312474445
- name: centre_gamma_fit.main.ratio_25.amplitude
  value: -67.8902843531401
  stderr: 10.204704939679413
- name: centre_gamma_fit.main.ratio_25.exponent
  value: 2.03514734062347
  stderr: 0.05749634248567209
- name: centre_gamma_fit.main.ratio_25.chi2
  value: 521.4889726914522
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.p_value
  value: 5.755835763919982e-114
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_1
  value: 0.9750103644087413
  stderr: 0.0011771315434679365
- name: bulk_gamma.elastic.lz_16.ratio_1
  value: 0.9731171378577648
  stderr: 0.0010142368353562533
- name: heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 0.5014751896060612
  stderr: 0.00018573421280040472
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_1
  value: 0.001475189606061189
  stderr: 0.00018573421280040472
- name: peak_area_fraction.elastic.lz_16.ratio_1
  value: 0.11308471134124827
  stderr: 0.0000854771629905973
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: 0.71653269149401
  stderr: 0.002294818020152341
- name: recollision_fraction.elastic.lz_16.ratio_1
  value: 0.07760833333333333
  stderr: 0.00006582819676053451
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
  value: 0.22031784327194265
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_1
  value: -0.4955993001164753
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 0.15773685498186923
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_1
  value: 0.7333061867845821
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: -1.5865190150979458
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_1
  value: 0.7907788310065166
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_16.ratio_1
  value: 35.7300342400119
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_25
  value: 0.6962696482359669
  stderr: 0.0011055761066837708
- name: bulk_gamma.elastic.lz_16.ratio_25
  value: 0.6679729423547294
  stderr: 0.0008557204471472153
- name: heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: 0.5753709816353254
  stderr: 0.00020337963893554535
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_25
  value: 0.07537098163532541
  stderr: 0.00020337963893554535
- name: peak_area_fraction.elastic.lz_16.ratio_25
  value: 0.1305949516114029
  stderr: 0.0001614328152401788
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: 0.9458296010620482
  stderr: 0.004051900116307913
- name: recollision_fraction.elastic.lz_16.ratio_25
  value: 0.08338157407407408
  stderr: 0.00009574180740905066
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
  value: 1.3125774957498275
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_25
  value: 0.875883109118834
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: 0.5682920196351663
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_25
  value: 0.9804061448869089
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: 0.9729624659501525
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_25
  value: 1.4062756678318304
  stderr: 1.0
- name: centre_gamma.elastic.lz_32.ratio_1
  value: 0.9932418726356864
  stderr: 0.0012887290427152057
- name: bulk_gamma.elastic.lz_32.ratio_1
  value: 0.9913855514107077
  stderr: 0.0007410283300869796
- name: heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: 0.5011464492382208
  stderr: 0.0003239274019786352
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_1
  value: 0.0011464492382208258
  stderr: 0.0003239274019786352
- name: peak_area_fraction.elastic.lz_32.ratio_1
  value: 0.11444674100175055
  stderr: 0.00010060853535419053
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: 0.6890789171854081
  stderr: 0.0024916740853005077
- name: recollision_fraction.elastic.lz_32.ratio_1
  value: 0.08166009259259259
  stderr: 0.00007223356148065647
- name: sampled_collisions.elastic.lz_32.ratio_1
  value: 21600000.0
  stderr: 0.0
- name: regime.elastic.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_32.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_32.ratio_1
  value: 0.9047260506532485
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_1
  value: -0.1734145528447276
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: 0.2541122177964565
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_1
  value: -1.4794360969624758
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: 1.6332953976620703
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_1
  value: 0.5733035442401634
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_32.ratio_1
  value: 36.14853306864121
  stderr: 0.0
- name: centre_gamma.elastic.lz_32.ratio_25
  value: 0.9260398581140583
  stderr: 0.001397531639824933
- name: bulk_gamma.elastic.lz_32.ratio_25
  value: 0.9015683534458221
  stderr: 0.0006090271407687156
- name: heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 0.556103249701503
  stderr: 0.0003163746883093632
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_25
  value: 0.056103249701503044
  stderr: 0.0003163746883093632
- name: peak_area_fraction.elastic.lz_32.ratio_25
  value: 0.14830056130968466
  stderr: 0.00016667534427876077
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 0.837648331387296
  stderr: 0.003412629640614538
- name: recollision_fraction.elastic.lz_32.ratio_25
  value: 0.08522976851851852
  stderr: 0.00006863590769254908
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
  value: -1.2836586900484714
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_25
  value: -1.1154240385249883
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 0.40657392510062307
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_25
  value: 0.16799347884773955
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 0.06649529754458972
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_25
  value: -0.21005382237963915
  stderr: 1.0
- name: centre_gamma.elastic.lz_64.ratio_1
  value: 0.997349856683464
  stderr: 0.0012897347315247222
- name: bulk_gamma.elastic.lz_64.ratio_1
  value: 0.9983557688795149
  stderr: 0.0006774067884945638
- name: heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: 0.5006197655388444
  stderr: 0.000296637414090657
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_1
  value: 0.0006197655388443524
  stderr: 0.000296637414090657
- name: peak_area_fraction.elastic.lz_64.ratio_1
  value: 0.11542480607507558
  stderr: 0.00010665655578471315
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: 0.6619227048128014
  stderr: 0.002949822762318851
- name: recollision_fraction.elastic.lz_64.ratio_1
  value: 0.08368905092592592
  stderr: 0.00004375142395176677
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
  value: -0.6454891800552329
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_1
  value: -0.14087255855425626
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: -1.50775171811665
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_1
  value: -1.2325143299504988
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: -0.001198843374626959
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_1
  value: -0.4210607273724327
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_64.ratio_1
  value: 36.57288467736827
  stderr: 0.0
- name: centre_gamma.elastic.lz_64.ratio_25
  value: 0.9925622505289468
  stderr: 0.0012449666124370133
- name: bulk_gamma.elastic.lz_64.ratio_25
  value: 0.9848043210434294
  stderr: 0.0006927566237101974
- name: heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: 0.5303616329855012
  stderr: 0.000337343575529551
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_25
  value: 0.030361632985501208
  stderr: 0.000337343575529551
- name: peak_area_fraction.elastic.lz_64.ratio_25
  value: 0.16084099609256053
  stderr: 0.00023189917809412095
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: 0.7101175230599732
  stderr: 0.0029441704700478803
- name: recollision_fraction.elastic.lz_64.ratio_25
  value: 0.08596673611111111
  stderr: 0.0000557110696137262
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
  value: -0.12959810050690618
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_25
  value: 0.5447576858073386
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: 0.9260420505907122
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_25
  value: 1.481761756006099
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: -0.3154041218246068
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_25
  value: -0.7344147927187362
  stderr: 1.0
- name: centre_gamma.elastic.lz_128.ratio_1
  value: 1.0004565586697527
  stderr: 0.0013735188336548995
- name: bulk_gamma.elastic.lz_128.ratio_1
  value: 0.9997383092440191
  stderr: 0.00033774202432322153
- name: heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: 0.4998463393680061
  stderr: 0.0004448664730259068
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_1
  value: -0.00015366063199390156
  stderr: 0.0004448664730259068
- name: peak_area_fraction.elastic.lz_128.ratio_1
  value: 0.11579896845728915
  stderr: 0.00011159820106807371
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: 0.6587811994404266
  stderr: 0.003909571666240533
- name: recollision_fraction.elastic.lz_128.ratio_1
  value: 0.08476450231481482
  stderr: 0.000022537339778242158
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
  value: 0.04833543414680579
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_1
  value: -1.0535340802422117
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: 0.387939980369694
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_1
  value: 0.9788365730144503
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: -0.7813217549591777
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_1
  value: 0.7457645441024513
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_128.ratio_1
  value: 42.40907625028672
  stderr: 0.0
- name: centre_gamma.elastic.lz_128.ratio_25
  value: 0.9973538833273469
  stderr: 0.0012953121717390252
- name: bulk_gamma.elastic.lz_128.ratio_25
  value: 0.9975445050044894
  stderr: 0.0002971809956885423
- name: heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: 0.5150859871503005
  stderr: 0.00041624357747467074
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_25
  value: 0.015085987150300517
  stderr: 0.00041624357747467074
- name: peak_area_fraction.elastic.lz_128.ratio_25
  value: 0.1675797264793613
  stderr: 0.00032012333293273613
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: 0.674162769636057
  stderr: 0.0023522674556383082
- name: recollision_fraction.elastic.lz_128.ratio_25
  value: 0.0861391550925926
  stderr: 0.000025124782045059986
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
  value: 0.03329050149507379
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_25
  value: 0.37260733348138303
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: 0.3369351449222025
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_25
  value: -0.455463497217125
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: -1.1238700403420576
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_25
  value: 0.64933191019166
  stderr: 1.0
- name: centre_gamma_spread.elastic.lz_16.ratio_25_minus_ratio_1
  value: -0.2787407161727744
  stderr: 0.0016149108948475303
- name: centre_gamma_spread.elastic.lz_32.ratio_25_minus_ratio_1
  value: -0.0672020145216281
  stderr: 0.0019010305704668237
- name: centre_gamma_spread.elastic.lz_64.ratio_25_minus_ratio_1
  value: -0.004787606154517232
  stderr: 0.0017925840409264051
- name: centre_gamma_spread.elastic.lz_128.ratio_25_minus_ratio_1
  value: -0.003102675342405825
  stderr: 0.001887958582347607
- name: spread_fit.elastic.points
  value: 4.0
  stderr: 0.0
- name: spread_fit.elastic.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.elastic.limit
  value: 0.0060969260135567555
  stderr: 0.0019877484301745922
- name: spread_fit.elastic.amplitude
  value: -75.98409336287887
  stderr: 11.733262941919508
- name: spread_fit.elastic.exponent
  value: 2.0145767196237543
  stderr: 0.0573022765839565
- name: spread_fit.elastic.chi2
  value: 22.243937644282486
  stderr: 0.0
- name: spread_fit.elastic.dof
  value: 1.0
  stderr: 0.0
- name: spread_fit.elastic.p_value
  value: 2.4011570203059364e-6
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.limit
  value: 1.0005315296083213
  stderr: 0.0016459535184101893
- name: centre_gamma_fit.elastic.ratio_1.amplitude
  value: -3.107935640029205
  stderr: 3.2017968266975134
- name: centre_gamma_fit.elastic.ratio_1.exponent
  value: 1.7326121219691066
  stderr: 0.3870749577408063
- name: centre_gamma_fit.elastic.ratio_1.chi2
  value: 0.750107087230278
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.p_value
  value: 0.38644232844012016
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.limit
  value: 1.0062948968628147
  stderr: 0.0013898327759173453
- name: centre_gamma_fit.elastic.ratio_25.amplitude
  value: -79.31806165758539
  stderr: 8.0231900550977
- name: centre_gamma_fit.elastic.ratio_25.exponent
  value: 1.9995632866612918
  stderr: 0.03753120757249698
- name: centre_gamma_fit.elastic.ratio_25.chi2
  value: 34.39246260388331
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.p_value
  value: 4.504644071821948e-9
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_32.ratio_1
  value: 0.9998013504838359
  stderr: 0.0010852965567460235
- name: bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: 0.9999502056320195
  stderr: 0.0006890673840942813
- name: heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: 0.499834962003126
  stderr: 0.00029858900409275796
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_32.ratio_1
  value: -0.00016503799687400678
  stderr: 0.00029858900409275796
- name: peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.10562393315521666
  stderr: 0.00011089819526021339
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: 0.6527427419955404
  stderr: 0.0026705177138377665
- name: recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.08277259259259259
  stderr: 0.00005327947345475775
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
  value: -2.010386561204666
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: -1.4130639191681322
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: 1.3323368346228226
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.8498876597143472
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: 0.585832195145498
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.38220078666324414
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_32.ratio_1
  value: 2.1135168585567814
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_128.ratio_1
  value: 1.0011749518438915
  stderr: 0.0011120069073590187
- name: bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: 1.0002373228373338
  stderr: 0.00044321567587147256
- name: heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: 0.5004413899197029
  stderr: 0.0005060364341620511
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_128.ratio_1
  value: 0.00044138991970288366
  stderr: 0.0005060364341620511
- name: peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.10373950266732225
  stderr: 0.0001384793598353013
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: 0.6532899789734306
  stderr: 0.0027033907283599834
- name: recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.08508619212962963
  stderr: 0.00004044801402355409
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
  value: -2.252191102599362
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: -0.7646051376767041
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: -0.4969884578427706
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.5307918629680153
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: -0.3313927786478363
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.4186074596775597
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_128.ratio_1
  value: 3.0214901078285723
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
  value: 1.0568588809844046
  stderr: 0.010471661395727966
- name: bulk_gamma.lx_24.lz_128.ratio_1
  value: 1.2287236676558684
  stderr: 0.00793052818439348
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: 0.5723329147005256
  stderr: 0.000226797585985689
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_1
  value: 0.07233291470052561
  stderr: 0.000226797585985689
- name: peak_area_fraction.lx_24.lz_128.ratio_1
  value: 0.3133769889390885
  stderr: 0.0021108318591647308
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: 1.0033140239193383
  stderr: 0.0075889103990220245
- name: recollision_fraction.lx_24.lz_128.ratio_1
  value: 0.14705956018518518
  stderr: 0.00010859619876680441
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
  value: -0.3709656040489222
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_1
  value: -0.6046049450125552
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: -1.5503589661548591
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_1
  value: 0.8123593949035046
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: 0.3771769808138021
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_1
  value: 1.1820738230358323
  stderr: 1.0
- name: equipartition_max_abs_z.lx_24.lz_128.ratio_1
  value: 43.223041657132725
  stderr: 0.0
- name: centre_gamma.lx_24.lz_128.ratio_25
  value: 0.9610044453268443
  stderr: 0.012471249368466995
- name: bulk_gamma.lx_24.lz_128.ratio_25
  value: 1.123222104991095
  stderr: 0.00851429977766365
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: 0.5839226186067769
  stderr: 0.00040286266629954606
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_25
  value: 0.08392261860677686
  stderr: 0.00040286266629954606
- name: peak_area_fraction.lx_24.lz_128.ratio_25
  value: 0.17505005253443184
  stderr: 0.0019022651781622775
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: 0.9554879225482369
  stderr: 0.008930095447497543
- name: recollision_fraction.lx_24.lz_128.ratio_25
  value: 0.1449387962962963
  stderr: 0.00026345017472657564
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
  value: -1.834233311850526
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_25
  value: -2.2529729749010032
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: -0.034851434322128096
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_25
  value: 1.5671605412335967
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: 0.7360001399587128
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_25
  value: -1.5251360811215675
  stderr: 1.0
- name: centre_gamma_spread.lx_24.lz_128.ratio_25_minus_ratio_1
  value: -0.09585443565756036
  stderr: 0.016284586368626862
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
  value: 1.0042667288622025
  stderr: 0.0040416673108133
- name: bulk_gamma.lx_96.lz_128.ratio_1
  value: 1.088301574210066
  stderr: 0.00210861695573178
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: 0.5579396198280789
  stderr: 0.0001830422116976807
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_1
  value: 0.057939619828078937
  stderr: 0.0001830422116976807
- name: peak_area_fraction.lx_96.lz_128.ratio_1
  value: 0.35518480243617023
  stderr: 0.0010135582331368066
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: 28.170133029240453
  stderr: 0.9462650862048624
- name: recollision_fraction.lx_96.lz_128.ratio_1
  value: 0.15635330439814815
  stderr: 0.0002258229116537389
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
  value: 0.6063984915529245
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_1
  value: -0.08606535245027351
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: -0.6648444415991435
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_1
  value: -0.5635020982776302
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: 0.6059086328487411
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_1
  value: 1.1563039408794378
  stderr: 1.0
- name: equipartition_max_abs_z.lx_96.lz_128.ratio_1
  value: 53.785837481699495
  stderr: 0.0
- name: centre_gamma.lx_96.lz_128.ratio_25
  value: 0.9859378532041779
  stderr: 0.004855232374632138
- name: bulk_gamma.lx_96.lz_128.ratio_25
  value: 1.032857407626352
  stderr: 0.003912800758440081
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: 0.5705894848300399
  stderr: 0.00030157939747206216
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_25
  value: 0.0705894848300399
  stderr: 0.00030157939747206216
- name: peak_area_fraction.lx_96.lz_128.ratio_25
  value: 0.23111138051211585
  stderr: 0.001418105415130136
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: 44.68643194639472
  stderr: 0.8418367877178285
- name: recollision_fraction.lx_96.lz_128.ratio_25
  value: 0.14874278935185184
  stderr: 0.00019587149337833157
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
  value: 0.8127625912148501
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_25
  value: 1.6224935464354155
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: -0.4272305013030869
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_25
  value: -2.4603576664904976
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: 0.46972744308717546
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_25
  value: 1.8258779067780735
  stderr: 1.0
- name: centre_gamma_spread.lx_96.lz_128.ratio_25_minus_ratio_1
  value: -0.018328875658024546
  stderr: 0.006317306076404154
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
  value: 0.9073887959727002
  stderr: 0.0011836500856752701
- name: bulk_gamma.maxwell.lz_32.ratio_1
  value: 0.9204981458531452
  stderr: 0.0008295573650855873
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: 0.5243291035062168
  stderr: 0.00021132318052724178
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_1
  value: 0.024329103506216754
  stderr: 0.00021132318052724178
- name: peak_area_fraction.maxwell.lz_32.ratio_1
  value: 0.12572400043199905
  stderr: 0.00008970625744786531
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: 0.874459638159533
  stderr: 0.004143110859510862
- name: recollision_fraction.maxwell.lz_32.ratio_1
  value: 0.08870199074074074
  stderr: 0.00006437976170207486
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
  value: 1.085753794290668
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_1
  value: 0.7000403104507746
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: 0.39794702248279884
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_1
  value: -1.2712035786046367
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: -0.7668805092619966
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_1
  value: -0.35893887176207434
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_32.ratio_1
  value: 71.1016626481514
  stderr: 0.0
- name: centre_gamma.maxwell.lz_32.ratio_25
  value: 0.7897742065463628
  stderr: 0.0011962328248268607
- name: bulk_gamma.maxwell.lz_32.ratio_25
  value: 0.7563812755719547
  stderr: 0.0007235953288987729
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: 0.5669991367044956
  stderr: 0.00025789495375267384
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_25
  value: 0.06699913670449564
  stderr: 0.00025789495375267384
- name: peak_area_fraction.maxwell.lz_32.ratio_25
  value: 0.1179531667796808
  stderr: 0.0002240236128532999
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: 1.1835707985975263
  stderr: 0.00702555298658491
- name: recollision_fraction.maxwell.lz_32.ratio_25
  value: 0.09033597222222223
  stderr: 0.000060122358065539395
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
  value: 0.0014721443545045692
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_25
  value: -0.18360968799868196
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: 1.6125303894939902
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_25
  value: -0.740989914561064
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: 1.639603554643439
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_25
  value: -1.2863588386191538
  stderr: 1.0
- name: centre_gamma.maxwell.lz_128.ratio_1
  value: 0.9482034741254747
  stderr: 0.004502059309880678
- name: bulk_gamma.maxwell.lz_128.ratio_1
  value: 1.0817755403923268
  stderr: 0.0032055177072004893
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: 0.560523936839395
  stderr: 0.00021022890727655322
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_1
  value: 0.060523936839395054
  stderr: 0.00021022890727655322
- name: peak_area_fraction.maxwell.lz_128.ratio_1
  value: 0.3662603984921366
  stderr: 0.0013059238498962242
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: 5.731953933977348
  stderr: 0.10663394198477842
- name: recollision_fraction.maxwell.lz_128.ratio_1
  value: 0.15179424768518518
  stderr: 0.00011022645697297194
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
  value: 0.5165772283371148
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_1
  value: 0.8780828938320479
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: 0.2179956699004752
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_1
  value: -0.9710594352176863
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: 1.9431639952906579
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_1
  value: 0.7860752275250242
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_128.ratio_1
  value: 49.80909375770086
  stderr: 0.0
- name: centre_gamma.maxwell.lz_128.ratio_25
  value: 0.9390449810206755
  stderr: 0.004986828767510655
- name: bulk_gamma.maxwell.lz_128.ratio_25
  value: 1.0505122360923398
  stderr: 0.004166381285472885
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: 0.5760963086969128
  stderr: 0.0002730490802090978
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_25
  value: 0.07609630869691275
  stderr: 0.0002730490802090978
- name: peak_area_fraction.maxwell.lz_128.ratio_25
  value: 0.2085064601773229
  stderr: 0.001460523664115241
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: 6.924317559415782
  stderr: 0.12000687541952312
- name: recollision_fraction.maxwell.lz_128.ratio_25
  value: 0.1429705787037037
  stderr: 0.00015257261510061748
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
  value: -0.12727595596870156
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_25
  value: -0.26948501308278594
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: -0.41044789883938915
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_25
  value: -0.49455098667418096
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: -0.5272306715457885
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_25
  value: 0.7714788334887972
  stderr: 1.0
- name: centre_gamma_spread.maxwell.lz_32.ratio_25_minus_ratio_1
  value: -0.1176145894263374
  stderr: 0.0016828548649578563
- name: centre_gamma_spread.maxwell.lz_128.ratio_25_minus_ratio_1
  value: -0.009158493104799215
  stderr: 0.006718407488843999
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
