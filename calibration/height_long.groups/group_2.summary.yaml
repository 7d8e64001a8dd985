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
  value: 0.9104883941880213
  stderr: 0.0012792794829549561
  headline: true
- name: bulk_gamma.main.lz_16.ratio_1
  value: 0.9113373835194498
  stderr: 0.0009916133125532607
- name: heavy_share_of_central_half.main.lz_16.ratio_1
  value: 0.5086070836240117
  stderr: 0.00015737543145829597
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_1
  value: 0.008607083624011747
  stderr: 0.00015737543145829597
- name: peak_area_fraction.main.lz_16.ratio_1
  value: 0.10743660716455161
  stderr: 0.00008091513199017827
- name: transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: 0.8349884934270212
  stderr: 0.004565987736508912
- name: recollision_fraction.main.lz_16.ratio_1
  value: 0.08073958333333334
  stderr: 0.00012545957184155647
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
  value: 1.2136773125633713
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_1
  value: 1.1120303973779693
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_1
  value: -0.5027904272493772
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_1
  value: -0.5581870424946438
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: -1.5901697553668377
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_1
  value: -0.15002981855988673
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_16.ratio_1
  value: 63.33965872947729
  stderr: 0.0
- name: centre_gamma.main.lz_16.ratio_5
  value: 0.7205997478274848
  stderr: 0.0011691201165463692
  headline: true
- name: bulk_gamma.main.lz_16.ratio_5
  value: 0.7034418407815979
  stderr: 0.0009443158770970682
- name: heavy_share_of_central_half.main.lz_16.ratio_5
  value: 0.5381916559219844
  stderr: 0.00026225462675700227
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_5
  value: 0.03819165592198437
  stderr: 0.00026225462675700227
- name: peak_area_fraction.main.lz_16.ratio_5
  value: 0.11110217097010455
  stderr: 0.00011460788995395575
- name: transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: 0.9723371976403029
  stderr: 0.003978445311600479
- name: recollision_fraction.main.lz_16.ratio_5
  value: 0.08418958333333333
  stderr: 0.00009913754240858916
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
  value: 0.0880165566042264
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_5
  value: 0.756847451029038
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_5
  value: 2.167166913775143
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_5
  value: -0.7685824965508313
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: 0.7536750090480394
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_5
  value: 0.5194604539358356
  stderr: 1.0
- name: centre_gamma.main.lz_16.ratio_25
  value: 0.6037671810053942
  stderr: 0.0008363450658772926
  headline: true
- name: bulk_gamma.main.lz_16.ratio_25
  value: 0.5792314699320881
  stderr: 0.000685456889310946
- name: heavy_share_of_central_half.main.lz_16.ratio_25
  value: 0.571938533207825
  stderr: 0.0002691652501614581
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_25
  value: 0.07193853320782495
  stderr: 0.0002691652501614581
- name: peak_area_fraction.main.lz_16.ratio_25
  value: 0.12528774540879759
  stderr: 0.00015342982087485134
- name: transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: 1.1464466011495729
  stderr: 0.0037998541323827706
- name: recollision_fraction.main.lz_16.ratio_25
  value: 0.0869875
  stderr: 0.00007674558136635138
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
  value: 0.10234402511344186
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_25
  value: -0.5805152930277143
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_25
  value: -1.8577121473182217
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_25
  value: -0.2199160088673903
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: -0.9537586672561634
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_25
  value: 0.4531207547440759
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_1
  value: 0.9000419965466858
  stderr: 0.001164555626206443
  headline: true
- name: bulk_gamma.main.lz_32.ratio_1
  value: 0.9069382116712381
  stderr: 0.0008277215793335606
- name: heavy_share_of_central_half.main.lz_32.ratio_1
  value: 0.5254606971557045
  stderr: 0.00018452600259652997
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_1
  value: 0.025460697155704537
  stderr: 0.00018452600259652997
- name: peak_area_fraction.main.lz_32.ratio_1
  value: 0.12009333723582206
  stderr: 0.00010807843549743507
- name: transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 0.9276537183475492
  stderr: 0.0038732900035724493
- name: recollision_fraction.main.lz_32.ratio_1
  value: 0.08700708333333333
  stderr: 0.00005797144691490292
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
  value: 0.606212882269046
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_1
  value: 1.1577555775133912
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_1
  value: -0.3590308063111528
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_1
  value: -0.8775076693593962
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 1.2160525601390524
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_1
  value: -0.1663558269661138
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_32.ratio_1
  value: 83.34337751343777
  stderr: 0.0
- name: centre_gamma.main.lz_32.ratio_5
  value: 0.8374366102678739
  stderr: 0.0011741459884106512
  headline: true
- name: bulk_gamma.main.lz_32.ratio_5
  value: 0.8202468192060894
  stderr: 0.0007755031621732517
- name: heavy_share_of_central_half.main.lz_32.ratio_5
  value: 0.5427587892867612
  stderr: 0.0003015595937292721
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_5
  value: 0.042758789286761245
  stderr: 0.0003015595937292721
- name: peak_area_fraction.main.lz_32.ratio_5
  value: 0.11370136336287057
  stderr: 0.00010202700110980926
- name: transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 1.0684663159207866
  stderr: 0.007042227075632224
- name: recollision_fraction.main.lz_32.ratio_5
  value: 0.08810578125
  stderr: 0.00006970392364804774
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
  value: -0.19980107378258302
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_5
  value: -0.9394948062955817
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_5
  value: 0.008282162600067927
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_5
  value: 0.0777686506389372
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 1.0480886929908164
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_5
  value: -0.5765035566294776
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_25
  value: 0.7884379403486788
  stderr: 0.0009317669571325063
  headline: true
- name: bulk_gamma.main.lz_32.ratio_25
  value: 0.7602799127282805
  stderr: 0.0007026860263573124
- name: heavy_share_of_central_half.main.lz_32.ratio_25
  value: 0.5646984366705933
  stderr: 0.0002748948641696192
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_25
  value: 0.06469843667059327
  stderr: 0.0002748948641696192
- name: peak_area_fraction.main.lz_32.ratio_25
  value: 0.12423875725729555
  stderr: 0.00016630263939517028
- name: transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: 1.214947122301044
  stderr: 0.004698682623705905
- name: recollision_fraction.main.lz_32.ratio_25
  value: 0.08931484375
  stderr: 0.0000863758883600535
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
  value: -1.363082245347216
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_25
  value: -0.3201989199525318
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_25
  value: 0.24535185386502628
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_25
  value: 0.21942487851691092
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: 0.253495082339965
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_25
  value: -0.24006068492441363
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_1
  value: 0.8740922825284644
  stderr: 0.001429084855215133
  headline: true
- name: bulk_gamma.main.lz_64.ratio_1
  value: 0.917444771795804
  stderr: 0.0008114853885594052
- name: heavy_share_of_central_half.main.lz_64.ratio_1
  value: 0.5558016637933594
  stderr: 0.00019078365025142536
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_1
  value: 0.05580166379335938
  stderr: 0.00019078365025142536
- name: peak_area_fraction.main.lz_64.ratio_1
  value: 0.17410950120840013
  stderr: 0.00019715592330889832
- name: transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: 1.6291170454004926
  stderr: 0.012744492692430734
- name: recollision_fraction.main.lz_64.ratio_1
  value: 0.10045638020833333
  stderr: 0.00007898498632854969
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
  value: -1.1154662601752434
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_1
  value: -0.11563930895263319
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_1
  value: 0.8473608002868664
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_1
  value: -0.4827271216313116
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: -0.55203807468018
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_1
  value: -1.1006182859865963
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_64.ratio_1
  value: 120.40823946905373
  stderr: 0.0
- name: centre_gamma.main.lz_64.ratio_5
  value: 0.852471440115631
  stderr: 0.0008610420006105727
  headline: true
- name: bulk_gamma.main.lz_64.ratio_5
  value: 0.8698039643522154
  stderr: 0.0006765579956861767
- name: heavy_share_of_central_half.main.lz_64.ratio_5
  value: 0.5635557088792627
  stderr: 0.00018936171652742515
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_5
  value: 0.06355570887926265
  stderr: 0.00018936171652742515
- name: peak_area_fraction.main.lz_64.ratio_5
  value: 0.16111376140177058
  stderr: 0.00012167890315853862
- name: transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: 1.7373014923197196
  stderr: 0.018199747071316406
- name: recollision_fraction.main.lz_64.ratio_5
  value: 0.09924908854166667
  stderr: 0.00007085221581192835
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
  value: -0.8771069523532156
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_5
  value: 0.8680221381116384
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_5
  value: -0.5482224238180027
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_5
  value: 0.7845449625971146
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: 0.48450744166403725
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_5
  value: 0.2404697844037421
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_25
  value: 0.8243281208401206
  stderr: 0.0011977293125973348
  headline: true
- name: bulk_gamma.main.lz_64.ratio_25
  value: 0.8193007667255995
  stderr: 0.000859522102655843
- name: heavy_share_of_central_half.main.lz_64.ratio_25
  value: 0.5740033679032406
  stderr: 0.00020011742193975167
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_25
  value: 0.07400336790324058
  stderr: 0.00020011742193975167
- name: peak_area_fraction.main.lz_64.ratio_25
  value: 0.13558691108534385
  stderr: 0.00010260886632814548
- name: transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 1.6628852650446655
  stderr: 0.018793924894567774
- name: recollision_fraction.main.lz_64.ratio_25
  value: 0.09565611979166666
  stderr: 0.00006411604829256489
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
  value: 0.9631492114307001
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_25
  value: 2.2387134745692556
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_25
  value: 1.0322895866118251
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_25
  value: 0.2755125821430308
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: -0.23457957212347463
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_25
  value: -2.41202581083188
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_1
  value: 0.9533048579585006
  stderr: 0.004175796303552115
  headline: true
- name: bulk_gamma.main.lz_128.ratio_1
  value: 1.087379497475675
  stderr: 0.00340147321362536
- name: heavy_share_of_central_half.main.lz_128.ratio_1
  value: 0.5635687306244701
  stderr: 0.00025544104071204297
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_1
  value: 0.0635687306244701
  stderr: 0.00025544104071204297
- name: peak_area_fraction.main.lz_128.ratio_1
  value: 0.3519785713195876
  stderr: 0.0011680496611987095
- name: transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 5.575341338218457
  stderr: 0.11069499636105393
- name: recollision_fraction.main.lz_128.ratio_1
  value: 0.1497737109375
  stderr: 0.00009714956651248677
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
  value: 0.15730570763357038
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_1
  value: 0.9717948938131099
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_1
  value: 0.5153744304376329
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_1
  value: -1.039638729439473
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 0.9562334431713412
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_1
  value: -0.4173585288814993
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_128.ratio_1
  value: 45.887023904852825
  stderr: 0.0
- name: centre_gamma.main.lz_128.ratio_5
  value: 0.9859343159186538
  stderr: 0.005494788075452395
  headline: true
- name: bulk_gamma.main.lz_128.ratio_5
  value: 1.0986036875112228
  stderr: 0.005943751158753399
- name: heavy_share_of_central_half.main.lz_128.ratio_5
  value: 0.5676357411036687
  stderr: 0.00020853427701359714
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_5
  value: 0.06763574110366866
  stderr: 0.00020853427701359714
- name: peak_area_fraction.main.lz_128.ratio_5
  value: 0.31297702380158404
  stderr: 0.0021386903631250907
- name: transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: 6.122966802673148
  stderr: 0.11934950066104104
- name: recollision_fraction.main.lz_128.ratio_5
  value: 0.1486525390625
  stderr: 0.00011933008174621964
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
  value: -0.5060035649012958
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_5
  value: -0.44524808199886123
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_5
  value: -0.989758268299393
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_5
  value: -0.09657922222740242
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: -0.552475395081677
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_5
  value: -0.24294072812069592
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_25
  value: 0.9303853271279987
  stderr: 0.0066926817408175295
  headline: true
- name: bulk_gamma.main.lz_128.ratio_25
  value: 1.0527094220182776
  stderr: 0.005088691271760168
- name: heavy_share_of_central_half.main.lz_128.ratio_25
  value: 0.5769445030587502
  stderr: 0.0002532820272841402
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_25
  value: 0.07694450305875022
  stderr: 0.0002532820272841402
- name: peak_area_fraction.main.lz_128.ratio_25
  value: 0.20208870659740144
  stderr: 0.0025657706282661433
- name: transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 6.849887219186388
  stderr: 0.10499199208958943
- name: recollision_fraction.main.lz_128.ratio_25
  value: 0.14244475260416667
  stderr: 0.000192708993259709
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
  value: -1.1632183728624272
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_25
  value: -0.3315412157664386
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_25
  value: -0.33220412616393413
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_25
  value: -0.6859020915959495
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 0.11071876267364045
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_25
  value: 2.276044463386137
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_1
  value: 3.3574400363310812
  stderr: 0.13438556855541386
  headline: true
- name: bulk_gamma.main.lz_256.ratio_1
  value: 2.723731613689208
  stderr: 0.14139053405926022
- name: heavy_share_of_central_half.main.lz_256.ratio_1
  value: 0.5462619907205469
  stderr: 0.00017442787770167442
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_1
  value: 0.04626199072054693
  stderr: 0.00017442787770167442
- name: peak_area_fraction.main.lz_256.ratio_1
  value: 0.49902601971925237
  stderr: 0.017337262522477862
- name: transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: 2.3338739145530356
  stderr: 0.0820814655304306
- name: recollision_fraction.main.lz_256.ratio_1
  value: 0.1960069140625
  stderr: 0.0008489291548685341
- name: sampled_collisions.main.lz_256.ratio_1
  value: 153600000.0
  stderr: 0.0
- name: regime.main.lz_256.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_256.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_256.ratio_1
  value: 1.0697823332308882
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_1
  value: -0.4432628154561649
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_1
  value: 0.4402543111519959
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_1
  value: 0.446324951042683
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: 1.4917446721192156
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_1
  value: -0.6662854482784389
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_256.ratio_1
  value: 26.745385562915896
  stderr: 0.0
- name: centre_gamma.main.lz_256.ratio_5
  value: 3.278025766313657
  stderr: 0.11619774933699817
  headline: true
- name: bulk_gamma.main.lz_256.ratio_5
  value: 2.613394296656318
  stderr: 0.1367006399371741
- name: heavy_share_of_central_half.main.lz_256.ratio_5
  value: 0.5461701678624469
  stderr: 0.00016921161924135972
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_5
  value: 0.046170167862446876
  stderr: 0.00016921161924135972
- name: peak_area_fraction.main.lz_256.ratio_5
  value: 0.5195585172542598
  stderr: 0.01435653627396478
- name: transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: 2.3200185685414967
  stderr: 0.06194669577159602
- name: recollision_fraction.main.lz_256.ratio_5
  value: 0.19482472005208334
  stderr: 0.0008444089310551271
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
  value: 0.5760012338726789
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_5
  value: 1.02869413594136
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_5
  value: 0.6955217762394551
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_5
  value: -0.7746546575208704
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: 1.2129451632678234
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_5
  value: 0.3708111059017952
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_25
  value: 3.1691100819005604
  stderr: 0.13276668468451322
  headline: true
- name: bulk_gamma.main.lz_256.ratio_25
  value: 2.787309980921108
  stderr: 0.20699704246735479
- name: heavy_share_of_central_half.main.lz_256.ratio_25
  value: 0.5510528394088884
  stderr: 0.0010085584231206862
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_25
  value: 0.051052839408888384
  stderr: 0.0010085584231206862
- name: peak_area_fraction.main.lz_256.ratio_25
  value: 0.3774356971796768
  stderr: 0.021047465285523547
- name: transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: 2.497534467663782
  stderr: 0.0914396883300701
- name: recollision_fraction.main.lz_256.ratio_25
  value: 0.20013491536458333
  stderr: 0.0015863842290175557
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
  value: 1.0657087641435077
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_25
  value: -0.9050898539396207
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_25
  value: 0.9486614856207044
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_25
  value: -0.6870334206830317
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: 0.9781360729061079
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_25
  value: 0.08973563803516622
  stderr: 1.0
- name: centre_gamma_spread.main.lz_16.ratio_25_minus_ratio_1
  value: -0.30672121318262713
  stderr: 0.0015284073621671655
- name: centre_gamma_spread.main.lz_32.ratio_25_minus_ratio_1
  value: -0.11160405619800706
  stderr: 0.0014914353720269112
- name: centre_gamma_spread.main.lz_64.ratio_25_minus_ratio_1
  value: -0.049764161688343744
  stderr: 0.0018646283891596582
- name: centre_gamma_spread.main.lz_128.ratio_25_minus_ratio_1
  value: -0.02291953083050191
  stderr: 0.007888552696954737
- name: centre_gamma_spread.main.lz_256.ratio_25_minus_ratio_1
  value: -0.1883299544305208
  stderr: 0.18890863823043877
- name: spread_fit.main.points
  value: 5.0
  stderr: 0.0
- name: spread_fit.main.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.main.limit
  value: -0.019687158269604255
  stderr: 0.004215607424758981
  headline: true
- name: spread_fit.main.amplitude
  value: -27.101804656878475
  stderr: 4.157006168490568
- name: spread_fit.main.exponent
  value: 1.6402838015358507
  stderr: 0.05981855510494078
- name: spread_fit.main.chi2
  value: 1.4898685003257803
  stderr: 0.0
- name: spread_fit.main.dof
  value: 2.0
  stderr: 0.0
- name: spread_fit.main.p_value
  value: 0.4747655146689742
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.limit
  value: 0.8846504887248925
  stderr: 0.0037668096156107922
- name: centre_gamma_fit.main.ratio_1.amplitude
  value: 1.22293361092494
  stderr: 1.3378874355973704
- name: centre_gamma_fit.main.ratio_1.exponent
  value: 1.3775920009105604
  stderr: 0.43717360287631213
- name: centre_gamma_fit.main.ratio_1.chi2
  value: 719.7521639217159
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.p_value
  value: 5.102739943077523e-157
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.limit
  value: 0.8621898098259906
  stderr: 0.001456686360977835
- name: centre_gamma_fit.main.ratio_5.amplitude
  value: -101.61946570178618
  stderr: 29.337536450286358
- name: centre_gamma_fit.main.ratio_5.exponent
  value: 2.3723795494644797
  stderr: 0.10681701030294677
- name: centre_gamma_fit.main.ratio_5.chi2
  value: 979.2775528463798
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.p_value
  value: 2.2520668274349497e-213
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.limit
  value: 0.8410003373083035
  stderr: 0.002046275425098471
- name: centre_gamma_fit.main.ratio_25.amplitude
  value: -91.30976398637961
  stderr: 13.625720189853517
- name: centre_gamma_fit.main.ratio_25.exponent
  value: 2.147201782962759
  stderr: 0.05645131383497416
- name: centre_gamma_fit.main.ratio_25.chi2
  value: 512.8451910517786
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.p_value
  value: 4.335924663983452e-112
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_1
  value: 0.9749302779043026
  stderr: 0.0014821283199302803
- name: bulk_gamma.elastic.lz_16.ratio_1
  value: 0.9728992393142597
  stderr: 0.0011784433421411149
- name: heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 0.5020429653370408
  stderr: 0.00027190259021617967
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_1
  value: 0.0020429653370408474
  stderr: 0.00027190259021617967
- name: peak_area_fraction.elastic.lz_16.ratio_1
  value: 0.11310002460560133
  stderr: 0.0000810052221527327
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: 0.7095564228367964
  stderr: 0.0035733340128081452
- name: recollision_fraction.elastic.lz_16.ratio_1
  value: 0.07765197916666666
  stderr: 0.00010387227497317006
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
  value: 0.17575884247456106
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_1
  value: -0.15733797958334353
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 0.699945484864433
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_1
  value: 0.19838190021304078
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: -0.006088461549296091
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_1
  value: 0.7286866400841214
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_16.ratio_1
  value: 41.247386187759474
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_25
  value: 0.696752764221753
  stderr: 0.000849163848192775
- name: bulk_gamma.elastic.lz_16.ratio_25
  value: 0.6673970597598542
  stderr: 0.0005624044753672781
- name: heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: 0.57480234190169
  stderr: 0.0002755223868243102
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_25
  value: 0.07480234190169
  stderr: 0.0002755223868243102
- name: peak_area_fraction.elastic.lz_16.ratio_25
  value: 0.13041725844191862
  stderr: 0.00015747299990060857
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: 0.9364823775649725
  stderr: 0.0038937210214860275
- name: recollision_fraction.elastic.lz_16.ratio_25
  value: 0.08336177083333333
  stderr: 0.00008571856792860857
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
  value: -1.8581850874362533
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_25
  value: -2.127215656492398
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: -1.2546989915738735
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_25
  value: -0.7178921795486899
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: 0.2792482426274543
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_25
  value: -0.49857019511347583
  stderr: 1.0
- name: centre_gamma.elastic.lz_32.ratio_1
  value: 0.9933850181205959
  stderr: 0.0007596706407268852
- name: bulk_gamma.elastic.lz_32.ratio_1
  value: 0.9917300401617446
  stderr: 0.0006125590518011505
- name: heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: 0.5012809960441572
  stderr: 0.0004087993664933937
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_1
  value: 0.0012809960441572121
  stderr: 0.0004087993664933937
- name: peak_area_fraction.elastic.lz_32.ratio_1
  value: 0.114417037752003
  stderr: 0.0000804585906579988
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: 0.6858527011944913
  stderr: 0.0031175743370068214
- name: recollision_fraction.elastic.lz_32.ratio_1
  value: 0.08171020833333334
  stderr: 0.000051453159883888935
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
  value: 0.9167993322896063
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_1
  value: -1.278317660427046
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: -0.6528600791618788
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_1
  value: -0.7062994142430461
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: 1.0173073626492826
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_1
  value: -1.1918569733823086
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_32.ratio_1
  value: 41.084713444469244
  stderr: 0.0
- name: centre_gamma.elastic.lz_32.ratio_25
  value: 0.9267718141947512
  stderr: 0.0013328018546573974
- name: bulk_gamma.elastic.lz_32.ratio_25
  value: 0.9020987143997379
  stderr: 0.0007294212429606583
- name: heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 0.5552969557380454
  stderr: 0.00047328624675571645
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_25
  value: 0.055296955738045384
  stderr: 0.00047328624675571645
- name: peak_area_fraction.elastic.lz_32.ratio_25
  value: 0.14813169271719684
  stderr: 0.00017522415973674182
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 0.8334984123393323
  stderr: 0.0033609183384703243
- name: recollision_fraction.elastic.lz_32.ratio_25
  value: 0.08525848958333333
  stderr: 0.00006595010822715616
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
  value: -1.5360040811039595
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_25
  value: -1.155856898171806
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 1.5488360419507672
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_25
  value: -0.02039159920692104
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: -0.5567435853350254
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_25
  value: 0.42252839560315963
  stderr: 1.0
- name: centre_gamma.elastic.lz_64.ratio_1
  value: 0.9980587660194876
  stderr: 0.0014526365495093228
- name: bulk_gamma.elastic.lz_64.ratio_1
  value: 0.998478332704182
  stderr: 0.000921740717831985
- name: heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: 0.5016475400876305
  stderr: 0.0003396032585379418
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_1
  value: 0.0016475400876304613
  stderr: 0.0003396032585379418
- name: peak_area_fraction.elastic.lz_64.ratio_1
  value: 0.11516247243105966
  stderr: 0.00011315857845016261
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: 0.6570278473898079
  stderr: 0.0028731352860322974
- name: recollision_fraction.elastic.lz_64.ratio_1
  value: 0.08365052083333334
  stderr: 0.00003104494063644462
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
  value: 0.4870812018918419
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_1
  value: 0.14173495934399252
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: -0.45397308955806853
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_1
  value: -0.3952728707845228
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: -0.12687318987609073
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_1
  value: 1.0309512050365173
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_64.ratio_1
  value: 34.20466896260611
  stderr: 0.0
- name: centre_gamma.elastic.lz_64.ratio_25
  value: 0.9909340187313977
  stderr: 0.001250356072289581
- name: bulk_gamma.elastic.lz_64.ratio_25
  value: 0.984856950943159
  stderr: 0.0008026694202658667
- name: heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: 0.5307958230626257
  stderr: 0.0004855916140071332
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_25
  value: 0.030795823062625738
  stderr: 0.0004855916140071332
- name: peak_area_fraction.elastic.lz_64.ratio_25
  value: 0.16105190491222432
  stderr: 0.00025979650702024075
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: 0.7157996615017631
  stderr: 0.0045216550053354355
- name: recollision_fraction.elastic.lz_64.ratio_25
  value: 0.0859340625
  stderr: 0.000042186625505339696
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
  value: 1.025981268075855
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_25
  value: -0.21556944285691765
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: -0.05367936531535278
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_25
  value: -0.14943482356256696
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: -0.16428508055698307
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_25
  value: 0.4713159196968415
  stderr: 1.0
- name: centre_gamma.elastic.lz_128.ratio_1
  value: 0.9980522368956195
  stderr: 0.000905615055524042
- name: bulk_gamma.elastic.lz_128.ratio_1
  value: 0.9999507674736049
  stderr: 0.0003083515062190605
- name: heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: 0.5018764496242097
  stderr: 0.0004222814774024671
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_1
  value: 0.0018764496242097417
  stderr: 0.0004222814774024671
- name: peak_area_fraction.elastic.lz_128.ratio_1
  value: 0.11581586482351859
  stderr: 0.00015393394350707225
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: 0.6572057522031128
  stderr: 0.00395695533468392
- name: recollision_fraction.elastic.lz_128.ratio_1
  value: 0.08478591145833334
  stderr: 0.00003378093508414389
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
  value: 2.5926161945015305
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_1
  value: 1.3001702729603186
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: 0.9269960393794889
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_1
  value: -0.6977056972293254
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: -0.6005116395605061
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_1
  value: -1.1760967470746935
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_128.ratio_1
  value: 37.899450895024955
  stderr: 0.0
- name: centre_gamma.elastic.lz_128.ratio_25
  value: 0.9963854530869871
  stderr: 0.0013635506416369108
- name: bulk_gamma.elastic.lz_128.ratio_25
  value: 0.9969902097032854
  stderr: 0.0005462641473680163
- name: heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: 0.5150772252071918
  stderr: 0.00048684052230763464
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_25
  value: 0.015077225207191791
  stderr: 0.00048684052230763464
- name: peak_area_fraction.elastic.lz_128.ratio_25
  value: 0.16796538346446754
  stderr: 0.0002352473438806982
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: 0.672854497251841
  stderr: 0.0036171955172608393
- name: recollision_fraction.elastic.lz_128.ratio_25
  value: 0.08613825520833333
  stderr: 0.00004222324392409894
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
  value: 1.512281427701877
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_25
  value: -0.283650648000777
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: -0.418722607720581
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_25
  value: -0.5720469863319516
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: -0.3747732725756254
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_25
  value: -1.6901334324908328
  stderr: 1.0
- name: centre_gamma_spread.elastic.lz_16.ratio_25_minus_ratio_1
  value: -0.2781775136825496
  stderr: 0.0017081521003168652
- name: centre_gamma_spread.elastic.lz_32.ratio_25_minus_ratio_1
  value: -0.06661320392584469
  stderr: 0.0015340991709014754
- name: centre_gamma_spread.elastic.lz_64.ratio_25_minus_ratio_1
  value: -0.007124747288089872
  stderr: 0.0019166489643337873
- name: centre_gamma_spread.elastic.lz_128.ratio_25_minus_ratio_1
  value: -0.0016667838086323883
  stderr: 0.0016368900332949202
- name: spread_fit.elastic.points
  value: 4.0
  stderr: 0.0
- name: spread_fit.elastic.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.elastic.limit
  value: 0.005247661052226876
  stderr: 0.001778639267542236
- name: spread_fit.elastic.amplitude
  value: -73.78369312805644
  stderr: 9.53157032616715
- name: spread_fit.elastic.exponent
  value: 2.0058297053115344
  stderr: 0.04783515792926661
- name: spread_fit.elastic.chi2
  value: 10.46120866873296
  stderr: 0.0
- name: spread_fit.elastic.dof
  value: 1.0
  stderr: 0.0
- name: spread_fit.elastic.p_value
  value: 0.0012190748835098572
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.limit
  value: 0.9984612134073744
  stderr: 0.0009575119631869616
- name: centre_gamma_fit.elastic.ratio_1.amplitude
  value: -11.449718224030391
  stderr: 10.928389660030243
- name: centre_gamma_fit.elastic.ratio_1.exponent
  value: 2.2312966725615047
  stderr: 0.3477836576300186
- name: centre_gamma_fit.elastic.ratio_1.chi2
  value: 0.2567269440090232
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.p_value
  value: 0.6123777580967893
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.limit
  value: 1.0048670421432904
  stderr: 0.0014169276139443445
- name: centre_gamma_fit.elastic.ratio_25.amplitude
  value: -83.11346131493583
  stderr: 8.340192845124468
- name: centre_gamma_fit.elastic.ratio_25.exponent
  value: 2.018761778555778
  stderr: 0.0373714578878211
- name: centre_gamma_fit.elastic.ratio_25.chi2
  value: 25.28025808287078
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.p_value
  value: 4.957570335051886e-7
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_32.ratio_1
  value: 1.0025362621318283
  stderr: 0.0008983096348475751
- name: bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: 0.9999051878694071
  stderr: 0.0005576439773587677
- name: heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: 0.5002073034316564
  stderr: 0.0003157737205099862
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_32.ratio_1
  value: 0.00020730343165642484
  stderr: 0.0003157737205099862
- name: peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.10555628348488405
  stderr: 0.00009337480918303494
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: 0.653048958690991
  stderr: 0.003340270496154958
- name: recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.08284307291666666
  stderr: 0.00007482408840560082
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
  value: 0.6259062194636353
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: 0.28376451868322417
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: 0.5879344751234604
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: -0.7123032174757228
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: 0.4201777221145529
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: -1.065554642858083
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_32.ratio_1
  value: 3.4463633645062393
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_128.ratio_1
  value: 1.001377538431355
  stderr: 0.0013966832862852185
- name: bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: 0.9993356219776957
  stderr: 0.00038116166089567226
- name: heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: 0.5001935638233451
  stderr: 0.0005289190530586264
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_128.ratio_1
  value: 0.000193563823345122
  stderr: 0.0005289190530586264
- name: peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.10364529231357136
  stderr: 0.00014709411502798262
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: 0.657612867472152
  stderr: 0.0038758911813265586
- name: recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.08513548177083333
  stderr: 0.0000486532780362049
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
  value: -0.1400229812294666
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: 0.7762702354482537
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: -1.2696035635029859
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: 1.579965937325247
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: 0.48640803405592625
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.020292652302116212
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_128.ratio_1
  value: 3.1427346522529573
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
  value: 1.0637916017597633
  stderr: 0.00728264109602101
- name: bulk_gamma.lx_24.lz_128.ratio_1
  value: 1.2304184143006285
  stderr: 0.007930201149785673
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: 0.5723341335056596
  stderr: 0.00025015788263567775
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_1
  value: 0.07233413350565965
  stderr: 0.00025015788263567775
- name: peak_area_fraction.lx_24.lz_128.ratio_1
  value: 0.3152742811810523
  stderr: 0.0026215208490012027
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: 1.0065118266592477
  stderr: 0.01742859334760649
- name: recollision_fraction.lx_24.lz_128.ratio_1
  value: 0.146864375
  stderr: 0.00014397141763982955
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
  value: 2.1979029103580747
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_1
  value: 1.2117975826294074
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: 1.448946855454207
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_1
  value: 0.023186316939154208
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: 0.5890361347734149
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_1
  value: -0.7153477859408193
  stderr: 1.0
- name: equipartition_max_abs_z.lx_24.lz_128.ratio_1
  value: 43.45025488791611
  stderr: 0.0
- name: centre_gamma.lx_24.lz_128.ratio_25
  value: 0.9747199201973196
  stderr: 0.013442930680038444
- name: bulk_gamma.lx_24.lz_128.ratio_25
  value: 1.126060919526304
  stderr: 0.01136996186427309
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: 0.5838802412776142
  stderr: 0.00035143523144953796
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_25
  value: 0.08388024127761418
  stderr: 0.00035143523144953796
- name: peak_area_fraction.lx_24.lz_128.ratio_25
  value: 0.1795620727815399
  stderr: 0.0013984582828798383
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: 0.9446976657743996
  stderr: 0.006439431601045791
- name: recollision_fraction.lx_24.lz_128.ratio_25
  value: 0.14469190104166665
  stderr: 0.00021610718017420043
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
  value: 1.6038752569474648
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_25
  value: 1.2656651224266289
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: 1.3442458375247637
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_25
  value: -1.555208454091726
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: 0.41794120233878873
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_25
  value: 1.1038539748577432
  stderr: 1.0
- name: centre_gamma_spread.lx_24.lz_128.ratio_25_minus_ratio_1
  value: -0.08907168156244372
  stderr: 0.015288860212644138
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
  value: 1.0046885771742178
  stderr: 0.0050481788921216495
- name: bulk_gamma.lx_96.lz_128.ratio_1
  value: 1.0862750207270624
  stderr: 0.002698863977127169
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: 0.5576973740555901
  stderr: 0.00024557360322685303
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_1
  value: 0.057697374055590056
  stderr: 0.00024557360322685303
- name: peak_area_fraction.lx_96.lz_128.ratio_1
  value: 0.3547859171128517
  stderr: 0.0008833376369447373
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: 29.240880161151715
  stderr: 0.9283113677810064
- name: recollision_fraction.lx_96.lz_128.ratio_1
  value: 0.15652884765625
  stderr: 0.00019272181645510684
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
  value: 1.805742232434042
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_1
  value: -0.13735016604171896
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: -0.019020599510292942
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_1
  value: -0.08882554598888306
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: 0.2247145636092229
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_1
  value: -0.524715890134164
  stderr: 1.0
- name: equipartition_max_abs_z.lx_96.lz_128.ratio_1
  value: 46.80407086783205
  stderr: 0.0
- name: centre_gamma.lx_96.lz_128.ratio_25
  value: 0.987294925786642
  stderr: 0.004650403377508029
- name: bulk_gamma.lx_96.lz_128.ratio_25
  value: 1.0234038175187392
  stderr: 0.004144104495899361
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: 0.5708017820311134
  stderr: 0.0002612953164899048
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_25
  value: 0.07080178203111342
  stderr: 0.0002612953164899048
- name: peak_area_fraction.lx_96.lz_128.ratio_25
  value: 0.23910797429440117
  stderr: 0.0012807956815301625
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: 45.70761263580911
  stderr: 1.689605085997081
- name: recollision_fraction.lx_96.lz_128.ratio_25
  value: 0.14869337239583333
  stderr: 0.00032923885019056956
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
  value: 0.7069331252659384
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_25
  value: 1.3046629600089392
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: 1.1091346029473328
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_25
  value: -0.402351733283252
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: -0.35189849144750973
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_25
  value: -0.16957457929372713
  stderr: 1.0
- name: centre_gamma_spread.lx_96.lz_128.ratio_25_minus_ratio_1
  value: -0.01739365138757576
  stderr: 0.00686369883520545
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
  value: 0.9067734963382827
  stderr: 0.0015512935721718954
- name: bulk_gamma.maxwell.lz_32.ratio_1
  value: 0.9196508372809407
  stderr: 0.0008410130863167464
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: 0.5243161956782734
  stderr: 0.00027692936574813363
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_1
  value: 0.024316195678273367
  stderr: 0.00027692936574813363
- name: peak_area_fraction.maxwell.lz_32.ratio_1
  value: 0.12573309798592214
  stderr: 0.0000976629331293002
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: 0.8785402995895573
  stderr: 0.0051599960268968
- name: recollision_fraction.maxwell.lz_32.ratio_1
  value: 0.08869536458333334
  stderr: 0.00006056041179320448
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
  value: 0.9513458083277964
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_1
  value: 0.44767872986253704
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: 0.4899133750828818
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_1
  value: -0.6495320788641061
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: -0.15014748051998655
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_1
  value: -1.7828607673299526
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_32.ratio_1
  value: 77.83167831437045
  stderr: 0.0
- name: centre_gamma.maxwell.lz_32.ratio_25
  value: 0.7887950692880971
  stderr: 0.001005737790647957
- name: bulk_gamma.maxwell.lz_32.ratio_25
  value: 0.7556846897457326
  stderr: 0.0005273759970117604
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: 0.5668319046107363
  stderr: 0.0002409269743739862
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_25
  value: 0.06683190461073629
  stderr: 0.0002409269743739862
- name: peak_area_fraction.maxwell.lz_32.ratio_25
  value: 0.11799690680007
  stderr: 0.00019515998461045893
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: 1.1732289270528544
  stderr: 0.007864984801896277
- name: recollision_fraction.maxwell.lz_32.ratio_25
  value: 0.09043083333333334
  stderr: 0.000060805311278124626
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
  value: -0.4977217903219165
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_25
  value: -2.476063096635812
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: -0.22991550104537883
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_25
  value: 0.1618560837545134
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: -0.2098319313410475
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_25
  value: 0.5767769923119805
  stderr: 1.0
- name: centre_gamma.maxwell.lz_128.ratio_1
  value: 0.9381394932678868
  stderr: 0.004732523969774122
- name: bulk_gamma.maxwell.lz_128.ratio_1
  value: 1.0777414373705771
  stderr: 0.0032472939893675628
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: 0.5605755284532149
  stderr: 0.00018818150484964187
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_1
  value: 0.0605755284532149
  stderr: 0.00018818150484964187
- name: peak_area_fraction.maxwell.lz_128.ratio_1
  value: 0.36733404118984647
  stderr: 0.0014192316804867828
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: 5.61546199665507
  stderr: 0.0910610324983034
- name: recollision_fraction.maxwell.lz_128.ratio_1
  value: 0.151796875
  stderr: 0.00006239119580243199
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
  value: 0.3672113941482245
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_1
  value: 0.4902430894938995
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: 0.4373053193946449
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_1
  value: 0.05655508228611292
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: -0.48888345739729716
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_1
  value: -0.18578834193439234
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_128.ratio_1
  value: 47.98331300708117
  stderr: 0.0
- name: centre_gamma.maxwell.lz_128.ratio_25
  value: 0.9336567509577307
  stderr: 0.007670844084806457
- name: bulk_gamma.maxwell.lz_128.ratio_25
  value: 1.049968803306562
  stderr: 0.006851861657761102
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: 0.5761487330064274
  stderr: 0.0002557955179611056
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_25
  value: 0.07614873300642744
  stderr: 0.0002557955179611056
- name: peak_area_fraction.maxwell.lz_128.ratio_25
  value: 0.2067237666510198
  stderr: 0.001804584800671531
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: 6.876070699941657
  stderr: 0.10631717474586018
- name: recollision_fraction.maxwell.lz_128.ratio_25
  value: 0.1428355078125
  stderr: 0.0001059532040159404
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
  value: -0.8655374581848801
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_25
  value: -0.6747054019892129
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: -0.09500352058956321
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_25
  value: -0.9875827924105788
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: -0.026338485017438032
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_25
  value: -0.05078947797587635
  stderr: 1.0
- name: centre_gamma_spread.maxwell.lz_32.ratio_25_minus_ratio_1
  value: -0.11797842705018569
  stderr: 0.001848788860470355
- name: centre_gamma_spread.maxwell.lz_128.ratio_25_minus_ratio_1
  value: -0.004482742310156107
  stderr: 0.00901324758884925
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
