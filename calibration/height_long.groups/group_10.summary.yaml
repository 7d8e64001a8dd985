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
  value: 0.9121722084142048
  stderr: 0.0011638914599957683
  headline: true
- name: bulk_gamma.main.lz_16.ratio_1
  value: 0.9125662132693535
  stderr: 0.0007501981178219414
- name: heavy_share_of_central_half.main.lz_16.ratio_1
  value: 0.5090184979517289
  stderr: 0.00015143616665471622
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_1
  value: 0.009018497951728932
  stderr: 0.00015143616665471622
- name: peak_area_fraction.main.lz_16.ratio_1
  value: 0.1075870840818878
  stderr: 0.000060856534755040645
- name: transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: 0.8372129304472119
  stderr: 0.003340626895715019
- name: recollision_fraction.main.lz_16.ratio_1
  value: 0.08061759259259259
  stderr: 0.00008137003420122284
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
  value: -0.8560068211582041
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_1
  value: -1.368462478226696
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_1
  value: 0.45924195255019473
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_1
  value: 0.5840172590584678
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: 0.16215104568291752
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_1
  value: 0.6983377932021176
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_16.ratio_1
  value: 85.1287758775917
  stderr: 0.0
- name: centre_gamma.main.lz_16.ratio_5
  value: 0.7224406141984134
  stderr: 0.0011564178679901783
  headline: true
- name: bulk_gamma.main.lz_16.ratio_5
  value: 0.7042766762854803
  stderr: 0.0008856032021909868
- name: heavy_share_of_central_half.main.lz_16.ratio_5
  value: 0.5381116464108875
  stderr: 0.0002620889063309995
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_5
  value: 0.03811164641088749
  stderr: 0.0002620889063309995
- name: peak_area_fraction.main.lz_16.ratio_5
  value: 0.11106237039215104
  stderr: 0.00008893076255821664
- name: transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: 0.9732124346567931
  stderr: 0.005124933289181962
- name: recollision_fraction.main.lz_16.ratio_5
  value: 0.08401416666666667
  stderr: 0.00010441421565750781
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
  value: 0.8347574817664162
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_5
  value: 0.5838122835714572
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_5
  value: 1.7674800654780907
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_5
  value: -0.1299366802366023
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: -1.126379821304894
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_5
  value: 1.0793473941787766
  stderr: 1.0
- name: centre_gamma.main.lz_16.ratio_25
  value: 0.605861302921172
  stderr: 0.0009166418627511676
  headline: true
- name: bulk_gamma.main.lz_16.ratio_25
  value: 0.5808225995865409
  stderr: 0.0007056802974240205
- name: heavy_share_of_central_half.main.lz_16.ratio_25
  value: 0.5720964470151616
  stderr: 0.00018697594163229856
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_25
  value: 0.0720964470151616
  stderr: 0.00018697594163229856
- name: peak_area_fraction.main.lz_16.ratio_25
  value: 0.12541312519861414
  stderr: 0.00011199700665953527
- name: transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: 1.1362519471398573
  stderr: 0.005111313292036564
- name: recollision_fraction.main.lz_16.ratio_25
  value: 0.08689370370370371
  stderr: 0.00008185979959245288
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
  value: 0.11187396820224238
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_25
  value: -0.5235713845278109
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_25
  value: 0.6214015982900597
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_25
  value: 0.5616341331611048
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: 1.2267199557379136
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_25
  value: 2.0487695709601925
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_1
  value: 0.8983595801298874
  stderr: 0.0011396401059170236
  headline: true
- name: bulk_gamma.main.lz_32.ratio_1
  value: 0.9067696754652795
  stderr: 0.0006400676738640981
- name: heavy_share_of_central_half.main.lz_32.ratio_1
  value: 0.5250773244263346
  stderr: 0.0003309557244715515
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_1
  value: 0.02507732442633459
  stderr: 0.0003309557244715515
- name: peak_area_fraction.main.lz_32.ratio_1
  value: 0.12016693981091602
  stderr: 0.00014418179329405721
- name: transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 0.9212296717447933
  stderr: 0.005290470872585719
- name: recollision_fraction.main.lz_32.ratio_1
  value: 0.08701828703703704
  stderr: 0.00006311744652789022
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
  value: 0.041502919393522304
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_1
  value: -0.28411824616837683
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_1
  value: -1.1863778446229407
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_1
  value: -0.9849979319406567
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: -0.9392425592051863
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_1
  value: 1.6752619919765657
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_32.ratio_1
  value: 80.42942465133783
  stderr: 0.0
- name: centre_gamma.main.lz_32.ratio_5
  value: 0.8364468745142224
  stderr: 0.001356947436951546
  headline: true
- name: bulk_gamma.main.lz_32.ratio_5
  value: 0.8196317274317454
  stderr: 0.0009930288055453906
- name: heavy_share_of_central_half.main.lz_32.ratio_5
  value: 0.5426470644891803
  stderr: 0.0002891150070311043
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_5
  value: 0.04264706448918032
  stderr: 0.0002891150070311043
- name: peak_area_fraction.main.lz_32.ratio_5
  value: 0.11352522869077354
  stderr: 0.00009910120684602732
- name: transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 1.0643754362584514
  stderr: 0.005800178225817984
- name: recollision_fraction.main.lz_32.ratio_5
  value: 0.0880863888888889
  stderr: 0.00006905633376537932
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
  value: 0.8636314390416705
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_5
  value: 1.1422956837824378
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_5
  value: -0.08593423771930261
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_5
  value: -0.43950464451909727
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: -2.2951681929435197
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_5
  value: -0.6369919764195813
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_25
  value: 0.7880009259471148
  stderr: 0.0012439038944113262
  headline: true
- name: bulk_gamma.main.lz_32.ratio_25
  value: 0.7596519010109528
  stderr: 0.0006230882692503508
- name: heavy_share_of_central_half.main.lz_32.ratio_25
  value: 0.5645186301120415
  stderr: 0.0002247575629435012
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_25
  value: 0.06451863011204151
  stderr: 0.0002247575629435012
- name: peak_area_fraction.main.lz_32.ratio_25
  value: 0.1242115366173237
  stderr: 0.00016506705145266756
- name: transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: 1.2161358578787647
  stderr: 0.0064028856916329546
- name: recollision_fraction.main.lz_32.ratio_25
  value: 0.08932629629629629
  stderr: 0.000075917147720407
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
  value: -0.9948456342963583
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_25
  value: -1.8623455296912197
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_25
  value: 0.4291948782714414
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_25
  value: -0.4005315245515069
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: -1.2769270907726094
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_25
  value: -0.2617473087822371
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_1
  value: 0.8733674096433232
  stderr: 0.0015070566078436366
  headline: true
- name: bulk_gamma.main.lz_64.ratio_1
  value: 0.9161619504677191
  stderr: 0.0007520778235259342
- name: heavy_share_of_central_half.main.lz_64.ratio_1
  value: 0.5560939500827853
  stderr: 0.00025059408356878463
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_1
  value: 0.05609395008278528
  stderr: 0.00025059408356878463
- name: peak_area_fraction.main.lz_64.ratio_1
  value: 0.17414139018641545
  stderr: 0.0002241955831151175
- name: transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: 1.6078066945905305
  stderr: 0.019690257513746146
- name: recollision_fraction.main.lz_64.ratio_1
  value: 0.10050418981481482
  stderr: 0.000055449239287000686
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
  value: 0.4279756082532843
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_1
  value: 0.5205870870052665
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_1
  value: -0.25196500923014636
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_1
  value: -0.2981686509727738
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: 0.09088003283207093
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_1
  value: -1.1955590328504606
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_64.ratio_1
  value: 85.40093657492578
  stderr: 0.0
- name: centre_gamma.main.lz_64.ratio_5
  value: 0.8506516069938508
  stderr: 0.001040196178689284
  headline: true
- name: bulk_gamma.main.lz_64.ratio_5
  value: 0.8675952798440351
  stderr: 0.000731530025615522
- name: heavy_share_of_central_half.main.lz_64.ratio_5
  value: 0.5635799663853481
  stderr: 0.00017335067506505885
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_5
  value: 0.06357996638534813
  stderr: 0.00017335067506505885
- name: peak_area_fraction.main.lz_64.ratio_5
  value: 0.16095818962493963
  stderr: 0.00017980570300669168
- name: transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: 1.7307881219961418
  stderr: 0.01291006877026661
- name: recollision_fraction.main.lz_64.ratio_5
  value: 0.0991974537037037
  stderr: 0.00005891987339323273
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
  value: 1.304945581481712
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_5
  value: -0.5261605046618582
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_5
  value: 0.22393823496635681
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_5
  value: 0.19240377431449104
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: -0.627710237721876
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_5
  value: -0.7560770228379017
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_25
  value: 0.8229312323831072
  stderr: 0.0015881997399262292
  headline: true
- name: bulk_gamma.main.lz_64.ratio_25
  value: 0.8184103905634039
  stderr: 0.0006949122704975093
- name: heavy_share_of_central_half.main.lz_64.ratio_25
  value: 0.5736183278310207
  stderr: 0.0003228967049585064
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_25
  value: 0.07361832783102074
  stderr: 0.0003228967049585064
- name: peak_area_fraction.main.lz_64.ratio_25
  value: 0.1356008478440336
  stderr: 0.0001601057035966524
- name: transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 1.6897568684881152
  stderr: 0.011584973741404011
- name: recollision_fraction.main.lz_64.ratio_25
  value: 0.09579518518518519
  stderr: 0.00008849555041648421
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
  value: 0.31215185213659175
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_25
  value: 1.3628355975144355
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_25
  value: 1.252944995204214
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_25
  value: -1.3893190299397793
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: -0.4708096877070957
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_25
  value: -0.5618035356181719
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_1
  value: 0.9471770327346065
  stderr: 0.0035393790186320456
  headline: true
- name: bulk_gamma.main.lz_128.ratio_1
  value: 1.0838608378026247
  stderr: 0.004096603547980866
- name: heavy_share_of_central_half.main.lz_128.ratio_1
  value: 0.5636878104630993
  stderr: 0.0002228701603929361
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_1
  value: 0.06368781046309935
  stderr: 0.0002228701603929361
- name: peak_area_fraction.main.lz_128.ratio_1
  value: 0.3534132944329551
  stderr: 0.0017474377020440708
- name: transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 5.483822538268955
  stderr: 0.10399449543703629
- name: recollision_fraction.main.lz_128.ratio_1
  value: 0.14979484953703703
  stderr: 0.00010074731371461867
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
  value: 1.1276189833819212
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_1
  value: 0.1867667774356732
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_1
  value: -0.12060411297549871
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_1
  value: 1.2412697577609626
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: -0.7044235881277925
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_1
  value: -0.02238705915931834
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_128.ratio_1
  value: 45.94260370730971
  stderr: 0.0
- name: centre_gamma.main.lz_128.ratio_5
  value: 0.9716477460556003
  stderr: 0.005780162334418086
  headline: true
- name: bulk_gamma.main.lz_128.ratio_5
  value: 1.0945961658570718
  stderr: 0.003598224078949882
- name: heavy_share_of_central_half.main.lz_128.ratio_5
  value: 0.5680269400997788
  stderr: 0.00013132524794708225
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_5
  value: 0.06802694009977883
  stderr: 0.00013132524794708225
- name: peak_area_fraction.main.lz_128.ratio_5
  value: 0.31166926908510256
  stderr: 0.0008444142254739195
- name: transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: 6.084679374065696
  stderr: 0.10861995981948212
- name: recollision_fraction.main.lz_128.ratio_5
  value: 0.14862121527777777
  stderr: 0.00009684003610676707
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
  value: -0.876836341278418
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_5
  value: -0.3426644881485706
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_5
  value: -0.6959023205837335
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_5
  value: 0.10852753547812051
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: -1.7686007993686148
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_5
  value: 1.694135373466966
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_25
  value: 0.92588522458106
  stderr: 0.006769376261979691
  headline: true
- name: bulk_gamma.main.lz_128.ratio_25
  value: 1.0473340858388496
  stderr: 0.005367704807184031
- name: heavy_share_of_central_half.main.lz_128.ratio_25
  value: 0.577314763702285
  stderr: 0.00028469632072254013
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_25
  value: 0.07731476370228496
  stderr: 0.00028469632072254013
- name: peak_area_fraction.main.lz_128.ratio_25
  value: 0.20109063347385384
  stderr: 0.001929797616184734
- name: transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 6.828344049637869
  stderr: 0.10473004486494474
- name: recollision_fraction.main.lz_128.ratio_25
  value: 0.1423707638888889
  stderr: 0.00018068281243173784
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
  value: -1.5363986088057513
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_25
  value: -0.7193201193941025
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_25
  value: -1.1137153625156129
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_25
  value: -0.4233267222864334
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: -0.5742837676282296
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_25
  value: 0.5795290053636557
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_1
  value: 3.370636500755456
  stderr: 0.09566053770040461
  headline: true
- name: bulk_gamma.main.lz_256.ratio_1
  value: 2.585450711420821
  stderr: 0.11179521035779513
- name: heavy_share_of_central_half.main.lz_256.ratio_1
  value: 0.5459812447776176
  stderr: 0.00012035914162297922
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_1
  value: 0.04598124477761756
  stderr: 0.00012035914162297922
- name: peak_area_fraction.main.lz_256.ratio_1
  value: 0.5195091484350863
  stderr: 0.01305832867697496
- name: transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: 2.4414410634412396
  stderr: 0.059193702296437514
- name: recollision_fraction.main.lz_256.ratio_1
  value: 0.19599425925925926
  stderr: 0.0006546923267588422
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
  value: -2.649991149508482
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_1
  value: -2.5876574178762577
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_1
  value: -1.384381717391851
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_1
  value: 1.8865777133301551
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: -0.3782134506310869
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_1
  value: 0.5052990866235683
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_256.ratio_1
  value: 26.850919734462842
  stderr: 0.0
- name: centre_gamma.main.lz_256.ratio_5
  value: 2.9289070673136868
  stderr: 0.1440440990668462
  headline: true
- name: bulk_gamma.main.lz_256.ratio_5
  value: 2.505377048530764
  stderr: 0.10171797673518831
- name: heavy_share_of_central_half.main.lz_256.ratio_5
  value: 0.5462479723782281
  stderr: 0.0001540413549200596
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_5
  value: 0.046247972378228086
  stderr: 0.0001540413549200596
- name: peak_area_fraction.main.lz_256.ratio_5
  value: 0.4958174881833678
  stderr: 0.01100278262689107
- name: transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: 2.293091744418698
  stderr: 0.05374825153594443
- name: recollision_fraction.main.lz_256.ratio_5
  value: 0.19818880208333334
  stderr: 0.0008322097892621113
- name: sampled_collisions.main.lz_256.ratio_5
  value: 172800000.0
  stderr: 0.0
- name: regime.main.lz_256.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_256.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_256.ratio_5
  value: 1.2559341172681873
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_5
  value: 1.610202560319198
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_5
  value: 1.6049640232980826
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_5
  value: -1.3753859654329283
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: -1.3147891174425874
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_5
  value: -1.103150949135032
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_25
  value: 2.7241376708258884
  stderr: 0.27112185178760345
  headline: true
- name: bulk_gamma.main.lz_256.ratio_25
  value: 2.3928343314559237
  stderr: 0.2618841785741961
- name: heavy_share_of_central_half.main.lz_256.ratio_25
  value: 0.5534108634639423
  stderr: 0.0010299460251586322
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_25
  value: 0.053410863463942304
  stderr: 0.0010299460251586322
- name: peak_area_fraction.main.lz_256.ratio_25
  value: 0.33553742277671733
  stderr: 0.020750741857804764
- name: transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: 2.4853302193232225
  stderr: 0.07483139062299633
- name: recollision_fraction.main.lz_256.ratio_25
  value: 0.20174397569444444
  stderr: 0.001203454776959096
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
  value: 0.34707010997327903
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_25
  value: -0.027350380481343948
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_25
  value: 0.6615230669331612
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_25
  value: -1.1413747952041744
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: -0.32252175242262116
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_25
  value: 0.22391528232111974
  stderr: 1.0
- name: centre_gamma_spread.main.lz_16.ratio_25_minus_ratio_1
  value: -0.30631090549303275
  stderr: 0.0014815112673209783
- name: centre_gamma_spread.main.lz_32.ratio_25_minus_ratio_1
  value: -0.11035865418277258
  stderr: 0.001687031851965525
- name: centre_gamma_spread.main.lz_64.ratio_25_minus_ratio_1
  value: -0.050436177260215986
  stderr: 0.002189428700174297
- name: centre_gamma_spread.main.lz_128.ratio_25_minus_ratio_1
  value: -0.021291808153546476
  stderr: 0.0076388257483586365
- name: centre_gamma_spread.main.lz_256.ratio_25_minus_ratio_1
  value: -0.6464988299295675
  stderr: 0.28750303822719814
- name: spread_fit.main.points
  value: 5.0
  stderr: 0.0
- name: spread_fit.main.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.main.limit
  value: -0.021332296556023506
  stderr: 0.004641971073144934
  headline: true
- name: spread_fit.main.amplitude
  value: -29.52135920053894
  stderr: 5.157147187898511
- name: spread_fit.main.exponent
  value: 1.673728314710851
  stderr: 0.06809063211986134
- name: spread_fit.main.chi2
  value: 6.304705103698955
  stderr: 0.0
- name: spread_fit.main.dof
  value: 2.0
  stderr: 0.0
- name: spread_fit.main.p_value
  value: 0.04275143350634168
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.limit
  value: 0.8887144056411083
  stderr: 0.0023934225860892475
- name: centre_gamma_fit.main.ratio_1.amplitude
  value: 6.088378291230546
  stderr: 9.440847656928788
- name: centre_gamma_fit.main.ratio_1.exponent
  value: 1.998440672072433
  stderr: 0.5882939679697708
- name: centre_gamma_fit.main.ratio_1.chi2
  value: 1077.846752398899
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.p_value
  value: 8.882834034809083e-235
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.limit
  value: 0.8614294241825392
  stderr: 0.001771982062699922
- name: centre_gamma_fit.main.ratio_5.amplitude
  value: -86.36688225277285
  stderr: 28.702497716263068
- name: centre_gamma_fit.main.ratio_5.exponent
  value: 2.3203247426581655
  stderr: 0.12338643364307961
- name: centre_gamma_fit.main.ratio_5.chi2
  value: 606.4765151722652
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.p_value
  value: 2.0197519141255395e-132
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.limit
  value: 0.8438926400994717
  stderr: 0.002778459636474212
- name: centre_gamma_fit.main.ratio_25.amplitude
  value: -69.85527343211449
  stderr: 12.912298982733843
- name: centre_gamma_fit.main.ratio_25.exponent
  value: 2.049409663087919
  stderr: 0.07030210037057913
- name: centre_gamma_fit.main.ratio_25.chi2
  value: 228.58242451740702
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.p_value
  value: 2.3118368714713708e-50
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_1
  value: 0.9792742224076103
  stderr: 0.0013312714337824275
- name: bulk_gamma.elastic.lz_16.ratio_1
  value: 0.9754873129231566
  stderr: 0.0011129012538818766
- name: heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 0.5020055142969174
  stderr: 0.000243101901424708
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_1
  value: 0.002005514296917421
  stderr: 0.000243101901424708
- name: peak_area_fraction.elastic.lz_16.ratio_1
  value: 0.11315905072291468
  stderr: 0.00010041827964726667
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: 0.7201517358691036
  stderr: 0.0024989785022182394
- name: recollision_fraction.elastic.lz_16.ratio_1
  value: 0.0776237962962963
  stderr: 0.00008930639343934037
- name: sampled_collisions.elastic.lz_16.ratio_1
  value: 10800000.0
  stderr: 0.0
- name: regime.elastic.lz_16.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_16.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_16.ratio_1
  value: -1.2700649209678103
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_1
  value: -1.5653061413934655
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 0.8495606487265533
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_1
  value: 0.3284811232093474
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: 3.0329907649804424
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_1
  value: 0.4239810015473002
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_16.ratio_1
  value: 37.94288321428746
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_25
  value: 0.6954182718979286
  stderr: 0.0007708235783141008
- name: bulk_gamma.elastic.lz_16.ratio_25
  value: 0.6670726710076249
  stderr: 0.0005772811322134114
- name: heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: 0.5749903986474006
  stderr: 0.00022516400586168996
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_25
  value: 0.07499039864740065
  stderr: 0.00022516400586168996
- name: peak_area_fraction.elastic.lz_16.ratio_25
  value: 0.1304425582748302
  stderr: 0.00015899773500419617
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: 0.945448220549301
  stderr: 0.002523585399760371
- name: recollision_fraction.elastic.lz_16.ratio_25
  value: 0.08327398148148148
  stderr: 0.00008629740957420043
- name: sampled_collisions.elastic.lz_16.ratio_25
  value: 10800000.0
  stderr: 0.0
- name: regime.elastic.lz_16.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_16.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_16.ratio_25
  value: -3.41056241717437
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_25
  value: -2.413921293949517
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: -1.0202892724967578
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_25
  value: -0.1380365342340685
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: 2.251405893825474
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_25
  value: 0.11381178970980765
  stderr: 1.0
- name: centre_gamma.elastic.lz_32.ratio_1
  value: 0.99055320149808
  stderr: 0.0010675124602561145
- name: bulk_gamma.elastic.lz_32.ratio_1
  value: 0.9896857211331102
  stderr: 0.0008192371525972048
- name: heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: 0.5010437704641161
  stderr: 0.0003840655928643987
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_1
  value: 0.0010437704641160783
  stderr: 0.0003840655928643987
- name: peak_area_fraction.elastic.lz_32.ratio_1
  value: 0.11462816065139479
  stderr: 0.00011386525677697029
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: 0.6754485580598327
  stderr: 0.0027090864690672814
- name: recollision_fraction.elastic.lz_32.ratio_1
  value: 0.08163893518518518
  stderr: 0.00006031330108778817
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
  value: 1.1933633191776825
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_1
  value: -0.04898941972431595
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: 1.1402023010102282
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_1
  value: 1.3603196436639584
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: 0.40959442153397096
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_1
  value: 1.23905464147115
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_32.ratio_1
  value: 41.55872658928498
  stderr: 0.0
- name: centre_gamma.elastic.lz_32.ratio_25
  value: 0.924802399156276
  stderr: 0.0011153324881258394
- name: bulk_gamma.elastic.lz_32.ratio_25
  value: 0.900369300667159
  stderr: 0.0007612508879862142
- name: heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 0.555464135548958
  stderr: 0.00031264762953947946
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_25
  value: 0.055464135548958016
  stderr: 0.00031264762953947946
- name: peak_area_fraction.elastic.lz_32.ratio_25
  value: 0.1482756180555024
  stderr: 0.00015522609532272704
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 0.8346038373066845
  stderr: 0.005511192034620451
- name: recollision_fraction.elastic.lz_32.ratio_25
  value: 0.08523824074074074
  stderr: 0.00008145277024361958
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
  value: 0.5905212393264087
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_25
  value: -0.11765487026120813
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 0.6852477666819133
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_25
  value: -0.07441263739147456
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: -0.4128548685491195
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_25
  value: 0.04106217346266389
  stderr: 1.0
- name: centre_gamma.elastic.lz_64.ratio_1
  value: 0.9965932023487939
  stderr: 0.0015528906002203475
- name: bulk_gamma.elastic.lz_64.ratio_1
  value: 0.9970314637004308
  stderr: 0.0006081893707176344
- name: heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: 0.5004577674303908
  stderr: 0.0003827004331117284
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_1
  value: 0.0004577674303908319
  stderr: 0.0003827004331117284
- name: peak_area_fraction.elastic.lz_64.ratio_1
  value: 0.11525143904453149
  stderr: 0.00009502154493770909
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: 0.6656976432482425
  stderr: 0.0032704327159690442
- name: recollision_fraction.elastic.lz_64.ratio_1
  value: 0.08374587962962964
  stderr: 0.00003514921909059904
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
  value: 0.8502898813011326
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_1
  value: 0.8231460718216065
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: -0.19770661483382163
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_1
  value: -1.075329423010037
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: 0.12599849972722701
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_1
  value: -0.589911125835839
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_64.ratio_1
  value: 36.875451835201616
  stderr: 0.0
- name: centre_gamma.elastic.lz_64.ratio_25
  value: 0.992596841327696
  stderr: 0.0011536464342610073
- name: bulk_gamma.elastic.lz_64.ratio_25
  value: 0.9865856426469993
  stderr: 0.0007169107913094238
- name: heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: 0.5308522134118022
  stderr: 0.0002978926238264602
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_25
  value: 0.03085221341180222
  stderr: 0.0002978926238264602
- name: peak_area_fraction.elastic.lz_64.ratio_25
  value: 0.1607860293871949
  stderr: 0.0003217691968489493
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: 0.7092804588418573
  stderr: 0.004377615154642457
- name: recollision_fraction.elastic.lz_64.ratio_25
  value: 0.085958125
  stderr: 0.00004345526891231753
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
  value: -0.618432948840007
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_25
  value: -0.8170392677869881
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: 0.07684738057410075
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_25
  value: -0.454521396327033
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: 0.5663126388713317
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_25
  value: 1.9770795411242654
  stderr: 1.0
- name: centre_gamma.elastic.lz_128.ratio_1
  value: 0.9984458568416079
  stderr: 0.0015551886954969182
- name: bulk_gamma.elastic.lz_128.ratio_1
  value: 0.9988179743869917
  stderr: 0.0006170801534159683
- name: heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: 0.5001496825741075
  stderr: 0.0005067222603659071
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_1
  value: 0.00014968257410752361
  stderr: 0.0005067222603659071
- name: peak_area_fraction.elastic.lz_128.ratio_1
  value: 0.11587911117346641
  stderr: 0.00010146876091098824
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: 0.6577272230705326
  stderr: 0.003284180701066552
- name: recollision_fraction.elastic.lz_128.ratio_1
  value: 0.08473842592592593
  stderr: 0.000027016047966282056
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
  value: 0.38719217758084157
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_1
  value: -0.38431065320443636
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: 0.6722086880013244
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_1
  value: -0.9556359570446831
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: -0.022835097400330743
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_1
  value: -2.560927065704656
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_128.ratio_1
  value: 51.58233074173083
  stderr: 0.0
- name: centre_gamma.elastic.lz_128.ratio_25
  value: 0.9978891943717971
  stderr: 0.001410165659510749
- name: bulk_gamma.elastic.lz_128.ratio_25
  value: 0.9968058657099509
  stderr: 0.0005040660654333401
- name: heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: 0.5148516605581062
  stderr: 0.0007906997332950088
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_25
  value: 0.014851660558106161
  stderr: 0.0007906997332950088
- name: peak_area_fraction.elastic.lz_128.ratio_25
  value: 0.16824474840917988
  stderr: 0.00036866265490937593
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: 0.678319372677711
  stderr: 0.0037925349126025124
- name: recollision_fraction.elastic.lz_128.ratio_25
  value: 0.08619920138888888
  stderr: 0.00002660897457250978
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
  value: -0.13265206070329816
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_25
  value: -0.405047354821202
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: -0.8317649529059473
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_25
  value: 0.8327996590267899
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: -0.766008769746615
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_25
  value: 2.125914287467387
  stderr: 1.0
- name: centre_gamma_spread.elastic.lz_16.ratio_25_minus_ratio_1
  value: -0.2838559505096817
  stderr: 0.0015383278646927238
- name: centre_gamma_spread.elastic.lz_32.ratio_25_minus_ratio_1
  value: -0.06575080234180397
  stderr: 0.0015438748044679783
- name: centre_gamma_spread.elastic.lz_64.ratio_25_minus_ratio_1
  value: -0.003996361021097905
  stderr: 0.0019345204345097644
- name: centre_gamma_spread.elastic.lz_128.ratio_25_minus_ratio_1
  value: -0.0005566624698107869
  stderr: 0.002099328241572716
- name: spread_fit.elastic.points
  value: 3.0
  stderr: 0.0
- name: spread_fit.elastic.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.elastic.limit
  value: -0.0003537716473217018
  stderr: 0.0023666684215519758
- name: spread_fit.elastic.amplitude
  value: -121982.378702015
  stderr: 516190.6502703101
- name: spread_fit.elastic.exponent
  value: 4.166188857184762
  stderr: 1.2289542238556288
- name: spread_fit.elastic.chi2
  value: 1.6444500047804346e-30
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
  value: 0.9992655474944406
  stderr: 0.003800349765981528
- name: centre_gamma_fit.elastic.ratio_1.amplitude
  value: -3.208839118923306
  stderr: 21.079252358868782
- name: centre_gamma_fit.elastic.ratio_1.exponent
  value: 1.7049548988965255
  stderr: 2.007147447952393
- name: centre_gamma_fit.elastic.ratio_1.chi2
  value: 4.991460115218941e-28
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
  value: 0.998337323404514
  stderr: 0.0016725853225889654
- name: centre_gamma_fit.elastic.ratio_25.amplitude
  value: -25364.135795875132
  stderr: 44648.554289192914
- name: centre_gamma_fit.elastic.ratio_25.exponent
  value: 3.679185795479516
  stderr: 0.5131074611859195
- name: centre_gamma_fit.elastic.ratio_25.chi2
  value: 2.9993652045704526e-28
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.dof
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_32.ratio_1
  value: 1.0023506626429939
  stderr: 0.001068053921286258
- name: bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: 1.0004330120540377
  stderr: 0.0010217709452875706
- name: heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: 0.49998557351227374
  stderr: 0.000362457958366151
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_32.ratio_1
  value: -0.000014426487726260095
  stderr: 0.000362457958366151
- name: peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.10570845040429093
  stderr: 0.00010556987660794982
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: 0.6561235923992413
  stderr: 0.0020971509405416215
- name: recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.0827437962962963
  stderr: 0.000053599901560251204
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
  value: -1.3984730071852698
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: -0.0491783799574446
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: 0.03856806387440345
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.15607966580787513
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: 0.4670047351461436
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.18222464174441103
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_32.ratio_1
  value: 3.8732735353688894
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_128.ratio_1
  value: 0.9982283284354195
  stderr: 0.001491558260678008
- name: bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: 0.9991666288426986
  stderr: 0.0005187257218959353
- name: heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: 0.4992949968395634
  stderr: 0.0004779417230186943
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_128.ratio_1
  value: -0.0007050031604365903
  stderr: 0.0004779417230186943
- name: peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.10376289867165561
  stderr: 0.00010103287609697606
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: 0.6580064183765509
  stderr: 0.002477635612273287
- name: recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.08510263888888889
  stderr: 0.000030090159320091626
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
  value: 0.5577305800244241
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: 0.46168872643740994
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: 0.9231604437128059
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: 1.0154253383876433
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: 0.6066707530792836
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: -0.2300282659278924
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_128.ratio_1
  value: 3.2428156974205464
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
  value: 1.0499657794392938
  stderr: 0.009770186472117847
- name: bulk_gamma.lx_24.lz_128.ratio_1
  value: 1.2156801149395378
  stderr: 0.008047185735601651
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: 0.5724432715903847
  stderr: 0.00029374085435054454
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_1
  value: 0.07244327159038466
  stderr: 0.00029374085435054454
- name: peak_area_fraction.lx_24.lz_128.ratio_1
  value: 0.3173812153688625
  stderr: 0.001620894978770672
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: 0.996530432334288
  stderr: 0.007902941429338374
- name: recollision_fraction.lx_24.lz_128.ratio_1
  value: 0.14677884259259258
  stderr: 0.0001308338951476373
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
  value: 0.010062099738741385
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_1
  value: -0.16214824782423679
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: -0.48671990482418714
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_1
  value: -0.28218752874414443
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: -0.04604148196910599
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_1
  value: -0.15759306771603332
  stderr: 1.0
- name: equipartition_max_abs_z.lx_24.lz_128.ratio_1
  value: 45.17278385970964
  stderr: 0.0
- name: centre_gamma.lx_24.lz_128.ratio_25
  value: 0.9546437919259199
  stderr: 0.01343041880882439
- name: bulk_gamma.lx_24.lz_128.ratio_25
  value: 1.1232963953173907
  stderr: 0.013120329993201027
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: 0.5838258297401728
  stderr: 0.0004582874711256137
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_25
  value: 0.08382582974017283
  stderr: 0.0004582874711256137
- name: peak_area_fraction.lx_24.lz_128.ratio_25
  value: 0.1735653286341224
  stderr: 0.0015340675617476636
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: 0.9540988687276246
  stderr: 0.007645517405513052
- name: recollision_fraction.lx_24.lz_128.ratio_25
  value: 0.14508435185185184
  stderr: 0.00027153256523833536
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
  value: -0.07973854544611021
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_25
  value: -0.111074554504329
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: 0.11654083500554932
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_25
  value: 0.4011626601848565
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: 0.11495377650364098
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_25
  value: -0.4444933554816329
  stderr: 1.0
- name: centre_gamma_spread.lx_24.lz_128.ratio_25_minus_ratio_1
  value: -0.09532198751337395
  stderr: 0.016608211615956082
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
  value: 1.0060504497669711
  stderr: 0.005550384014862153
- name: bulk_gamma.lx_96.lz_128.ratio_1
  value: 1.0877609955653484
  stderr: 0.0017315546955971944
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: 0.5581670205486502
  stderr: 0.0002855161163765254
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_1
  value: 0.058167020548650195
  stderr: 0.0002855161163765254
- name: peak_area_fraction.lx_96.lz_128.ratio_1
  value: 0.3545447921566193
  stderr: 0.0007985163657018635
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: 28.586005083538915
  stderr: 0.7546930439048316
- name: recollision_fraction.lx_96.lz_128.ratio_1
  value: 0.15636447916666665
  stderr: 0.00019715032142227264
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
  value: -0.15578084520401067
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_1
  value: -0.2937687355160541
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: 1.4250757828920995
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_1
  value: 0.6155168153755253
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: 0.2897742123693341
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_1
  value: -0.2610639773594981
  stderr: 1.0
- name: equipartition_max_abs_z.lx_96.lz_128.ratio_1
  value: 64.67758458531569
  stderr: 0.0
- name: centre_gamma.lx_96.lz_128.ratio_25
  value: 0.9855521840215747
  stderr: 0.004784649834789744
- name: bulk_gamma.lx_96.lz_128.ratio_25
  value: 1.033548671661243
  stderr: 0.0031086574081028028
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: 0.5706067964266763
  stderr: 0.00023367362729210197
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_25
  value: 0.07060679642667633
  stderr: 0.00023367362729210197
- name: peak_area_fraction.lx_96.lz_128.ratio_25
  value: 0.23379321155803848
  stderr: 0.0013766586428409478
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: 43.064158394522856
  stderr: 0.7050368510952109
- name: recollision_fraction.lx_96.lz_128.ratio_25
  value: 0.14834250578703703
  stderr: 0.0001419090726620116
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
  value: -1.0377987428357343
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_25
  value: 0.07137141305222026
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: -1.9994354556209064
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_25
  value: -0.44108827149842816
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: 0.21890746789654467
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_25
  value: 1.5301575906077243
  stderr: 1.0
- name: centre_gamma_spread.lx_96.lz_128.ratio_25_minus_ratio_1
  value: -0.02049826574539637
  stderr: 0.0073280035994799314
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
  value: 0.9115293169344851
  stderr: 0.0009030404072391622
- name: bulk_gamma.maxwell.lz_32.ratio_1
  value: 0.9217080229521668
  stderr: 0.0007827057020905946
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: 0.524626057175268
  stderr: 0.00022573073662537227
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_1
  value: 0.024626057175268
  stderr: 0.00022573073662537227
- name: peak_area_fraction.maxwell.lz_32.ratio_1
  value: 0.12577326085107224
  stderr: 0.00008919330564856317
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: 0.8848668823839982
  stderr: 0.005357500153739025
- name: recollision_fraction.maxwell.lz_32.ratio_1
  value: 0.08865587962962963
  stderr: 0.00004399597427768388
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
  value: -1.1449497707438139
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_1
  value: -0.42145881463615736
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: -0.20235895511053978
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_1
  value: -0.9518733340471587
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: -0.49420704636169466
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_1
  value: 0.1914157116906799
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_32.ratio_1
  value: 75.40514083267875
  stderr: 0.0
- name: centre_gamma.maxwell.lz_32.ratio_25
  value: 0.78769453027879
  stderr: 0.0009152771686028661
- name: bulk_gamma.maxwell.lz_32.ratio_25
  value: 0.7557412857221899
  stderr: 0.0005073317362610735
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: 0.5667131604625534
  stderr: 0.00018028595344136132
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_25
  value: 0.06671316046255338
  stderr: 0.00018028595344136132
- name: peak_area_fraction.maxwell.lz_32.ratio_25
  value: 0.11789683844014795
  stderr: 0.0001811343982474075
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: 1.1640479373316506
  stderr: 0.0053039944792266465
- name: recollision_fraction.maxwell.lz_32.ratio_25
  value: 0.0902888425925926
  stderr: 0.00007529342681831332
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
  value: 0.7096082911323861
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_25
  value: 1.4972425946638668
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: -1.7815964110664284
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_25
  value: -0.6586138755582999
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: -0.3665917529832021
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_25
  value: -1.3700978504048669
  stderr: 1.0
- name: centre_gamma.maxwell.lz_128.ratio_1
  value: 0.9363936351428093
  stderr: 0.005327592362596726
- name: bulk_gamma.maxwell.lz_128.ratio_1
  value: 1.0743737304368826
  stderr: 0.004112399694630283
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: 0.5600394739102569
  stderr: 0.00025737180980143815
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_1
  value: 0.06003947391025688
  stderr: 0.00025737180980143815
- name: peak_area_fraction.maxwell.lz_128.ratio_1
  value: 0.36656327839130015
  stderr: 0.001421051795231653
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: 5.5376074076840265
  stderr: 0.06938723393764723
- name: recollision_fraction.maxwell.lz_128.ratio_1
  value: 0.1521486226851852
  stderr: 0.00009011120747248086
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
  value: -0.03552797770700245
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_1
  value: -0.5250587097006653
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: 0.49535230628246585
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_1
  value: 1.1936940409821242
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: 2.256888615908508
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_1
  value: -0.7556787650865294
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_128.ratio_1
  value: 39.527251786218145
  stderr: 0.0
- name: centre_gamma.maxwell.lz_128.ratio_25
  value: 0.937506886907867
  stderr: 0.007374136232579732
- name: bulk_gamma.maxwell.lz_128.ratio_25
  value: 1.057661362278513
  stderr: 0.0065944752335693425
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: 0.5763939166586547
  stderr: 0.0004230272002516635
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_25
  value: 0.07639391665865469
  stderr: 0.0004230272002516635
- name: peak_area_fraction.maxwell.lz_128.ratio_25
  value: 0.20563786829410785
  stderr: 0.0023409573326320814
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: 7.023224144241723
  stderr: 0.0900292209171345
- name: recollision_fraction.maxwell.lz_128.ratio_25
  value: 0.14310184027777778
  stderr: 0.00012756990280719688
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
  value: -1.1242002431034648
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_25
  value: -0.9456288148823895
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: -0.35957218147853776
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_25
  value: 1.4098719673092908
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: -0.42589704349152885
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_25
  value: -0.1457620689930836
  stderr: 1.0
- name: centre_gamma_spread.maxwell.lz_32.ratio_25_minus_ratio_1
  value: -0.12383478665569514
  stderr: 0.0012857738029966046
- name: centre_gamma_spread.maxwell.lz_128.ratio_25_minus_ratio_1
  value: 0.0011132517650577212
  stderr: 0.009097314194785414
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
