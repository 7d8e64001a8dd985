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
  value: 0.911977858258541
  stderr: 0.0018952492196848082
  headline: true
- name: bulk_gamma.main.lz_16.ratio_1
  value: 0.9118821923802256
  stderr: 0.0015797041046734074
- name: heavy_share_of_central_half.main.lz_16.ratio_1
  value: 0.5086260312579614
  stderr: 0.000311819873961427
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_1
  value: 0.008626031257961353
  stderr: 0.000311819873961427
- name: peak_area_fraction.main.lz_16.ratio_1
  value: 0.10763130816938905
  stderr: 0.00010216792003570897
- name: transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: 0.8281134904098253
  stderr: 0.004973187495381074
- name: recollision_fraction.main.lz_16.ratio_1
  value: 0.08048375
  stderr: 0.00009847183043332184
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
  value: 0.19270616498992943
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_1
  value: -0.0005067947754780454
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_1
  value: -0.48622304768914404
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_1
  value: 1.9020669313744016
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: -0.23277188434866847
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_1
  value: 0.5000683175707777
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_16.ratio_1
  value: 82.52478277426081
  stderr: 0.0
- name: centre_gamma.main.lz_16.ratio_5
  value: 0.7205404639208911
  stderr: 0.001444833696243556
  headline: true
- name: bulk_gamma.main.lz_16.ratio_5
  value: 0.703455864529128
  stderr: 0.0011643966610534314
- name: heavy_share_of_central_half.main.lz_16.ratio_5
  value: 0.5380622513525246
  stderr: 0.0004964457912153702
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_5
  value: 0.03806225135252461
  stderr: 0.0004964457912153702
- name: peak_area_fraction.main.lz_16.ratio_5
  value: 0.11112750289284581
  stderr: 0.00014038035607581663
- name: transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: 0.9876328802365579
  stderr: 0.006357349849859407
- name: recollision_fraction.main.lz_16.ratio_5
  value: 0.08411979166666667
  stderr: 0.0001520166805997143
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
  value: 1.0922397789470273
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_5
  value: 0.6736881298859495
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_5
  value: -0.14341096221802355
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_5
  value: -1.1894936375717169
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: -0.8675290850410974
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_5
  value: 0.17103596956400943
  stderr: 1.0
- name: centre_gamma.main.lz_16.ratio_25
  value: 0.6059303299268918
  stderr: 0.001969373018670818
  headline: true
- name: bulk_gamma.main.lz_16.ratio_25
  value: 0.5807802651349157
  stderr: 0.0014351687496048596
- name: heavy_share_of_central_half.main.lz_16.ratio_25
  value: 0.571983699886003
  stderr: 0.0005608802433517229
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_25
  value: 0.07198369988600295
  stderr: 0.0005608802433517229
- name: peak_area_fraction.main.lz_16.ratio_25
  value: 0.12537449657499833
  stderr: 0.0001793897083906295
- name: transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: 1.1390932194828411
  stderr: 0.006450481390963087
- name: recollision_fraction.main.lz_16.ratio_25
  value: 0.08679166666666667
  stderr: 0.0001100387738300993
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
  value: -0.09743107597030441
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_25
  value: 0.38637478354607213
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_25
  value: -0.266175850563185
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_25
  value: -0.20346729386528684
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: -0.48142525433033156
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_25
  value: -0.604038716493725
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_1
  value: 0.9001025029030989
  stderr: 0.0018540821292678952
  headline: true
- name: bulk_gamma.main.lz_32.ratio_1
  value: 0.9074406034815046
  stderr: 0.0016733604316468492
- name: heavy_share_of_central_half.main.lz_32.ratio_1
  value: 0.5256799052150468
  stderr: 0.00047396961875019987
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_1
  value: 0.025679905215046817
  stderr: 0.00047396961875019987
- name: peak_area_fraction.main.lz_32.ratio_1
  value: 0.12025848946715723
  stderr: 0.00010409904366607051
- name: transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 0.9209199634622852
  stderr: 0.006579295931931594
- name: recollision_fraction.main.lz_32.ratio_1
  value: 0.08697
  stderr: 0.00007253146553092315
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
  value: 0.5284068392033856
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_1
  value: -0.03070818163136828
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_1
  value: 0.4615548897677772
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_1
  value: 0.10521444499726458
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 0.027334854363748523
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_1
  value: -0.7764234318464723
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_32.ratio_1
  value: 56.57007464799832
  stderr: 0.0
- name: centre_gamma.main.lz_32.ratio_5
  value: 0.8379276272639385
  stderr: 0.0013295496058076655
  headline: true
- name: bulk_gamma.main.lz_32.ratio_5
  value: 0.8202723927327255
  stderr: 0.0007379212229472251
- name: heavy_share_of_central_half.main.lz_32.ratio_5
  value: 0.5425996291022773
  stderr: 0.00033527300808525146
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_5
  value: 0.042599629102277325
  stderr: 0.00033527300808525146
- name: peak_area_fraction.main.lz_32.ratio_5
  value: 0.11383282681927699
  stderr: 0.00018744688584498343
- name: transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 1.0625994326698196
  stderr: 0.009733303176186807
- name: recollision_fraction.main.lz_32.ratio_5
  value: 0.08806697916666667
  stderr: 0.0001057837502781815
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
  value: -1.2251685843558804
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_5
  value: -2.5988077900651696
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_5
  value: -2.1669793896731417
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_5
  value: 0.2894256320001135
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 0.5543102445263606
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_5
  value: -0.44784129067085787
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_25
  value: 0.7885844157657746
  stderr: 0.0014274039502403502
  headline: true
- name: bulk_gamma.main.lz_32.ratio_25
  value: 0.7604884986373011
  stderr: 0.0007275503237594123
- name: heavy_share_of_central_half.main.lz_32.ratio_25
  value: 0.5640499282808862
  stderr: 0.0003605541579128156
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_25
  value: 0.06404992828088618
  stderr: 0.0003605541579128156
- name: peak_area_fraction.main.lz_32.ratio_25
  value: 0.12393638363080292
  stderr: 0.000228806595239205
- name: transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: 1.2386066197499321
  stderr: 0.009014675442807901
- name: recollision_fraction.main.lz_32.ratio_25
  value: 0.08942822916666666
  stderr: 0.000054446948271609036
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
  value: -1.371732009797209
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_25
  value: -0.6048667825002944
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_25
  value: -0.2004913972311402
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_25
  value: 0.15296032654155203
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: -1.5181795170960066
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_25
  value: -0.7174176477579982
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_1
  value: 0.8771035236834579
  stderr: 0.001595591374560451
  headline: true
- name: bulk_gamma.main.lz_64.ratio_1
  value: 0.9190416372778109
  stderr: 0.0012109382696990102
- name: heavy_share_of_central_half.main.lz_64.ratio_1
  value: 0.555929173987098
  stderr: 0.0004411240045615302
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_1
  value: 0.05592917398709796
  stderr: 0.0004411240045615302
- name: peak_area_fraction.main.lz_64.ratio_1
  value: 0.17417766713243948
  stderr: 0.0004124704262300085
- name: transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: 1.5917648584116506
  stderr: 0.023875432989232212
- name: recollision_fraction.main.lz_64.ratio_1
  value: 0.10034302083333334
  stderr: 0.000060929715620013475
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
  value: -0.8308484581828891
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_1
  value: -0.5205393038258733
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_1
  value: -0.6864785575808201
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_1
  value: -1.3080633418329102
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: -0.16222985940274204
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_1
  value: 0.25398920761808674
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_64.ratio_1
  value: 124.71951979629794
  stderr: 0.0
- name: centre_gamma.main.lz_64.ratio_5
  value: 0.8492193136699985
  stderr: 0.001804084436062345
  headline: true
- name: bulk_gamma.main.lz_64.ratio_5
  value: 0.8677011268745318
  stderr: 0.0010275783217562392
- name: heavy_share_of_central_half.main.lz_64.ratio_5
  value: 0.5636068768256066
  stderr: 0.00019489864856813866
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_5
  value: 0.06360687682560662
  stderr: 0.00019489864856813866
- name: peak_area_fraction.main.lz_64.ratio_5
  value: 0.16087256126666155
  stderr: 0.00023743792450767426
- name: transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: 1.7451635905009155
  stderr: 0.016420740446568213
- name: recollision_fraction.main.lz_64.ratio_5
  value: 0.0990953125
  stderr: 0.00009489161887562727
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
  value: 0.07722202379327675
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_5
  value: -0.40013290987907596
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_5
  value: -0.31090182960687107
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_5
  value: -0.10471425237435168
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: 1.4752835019679156
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_5
  value: -0.4782117647170484
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_25
  value: 0.8222488876124949
  stderr: 0.0009756894945375649
  headline: true
- name: bulk_gamma.main.lz_64.ratio_25
  value: 0.819058381142561
  stderr: 0.0017254996198081355
- name: heavy_share_of_central_half.main.lz_64.ratio_25
  value: 0.5734962400164002
  stderr: 0.00040749534998716253
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_25
  value: 0.0734962400164002
  stderr: 0.00040749534998716253
- name: peak_area_fraction.main.lz_64.ratio_25
  value: 0.13520549769990292
  stderr: 0.00019900026910175231
- name: transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 1.7020782628572928
  stderr: 0.022633573884269998
- name: recollision_fraction.main.lz_64.ratio_25
  value: 0.09568807291666667
  stderr: 0.00006687847387042488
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
  value: 1.908420996136161
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_25
  value: 0.9386575888307518
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_25
  value: -0.31036379621770704
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_25
  value: 1.483873327221092
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 0.1328656642853946
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_25
  value: 1.5498921981977816
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_1
  value: 0.9603646235735495
  stderr: 0.007731286247208959
  headline: true
- name: bulk_gamma.main.lz_128.ratio_1
  value: 1.0994789778637142
  stderr: 0.007854273839086955
- name: heavy_share_of_central_half.main.lz_128.ratio_1
  value: 0.5635352098907794
  stderr: 0.0003114059564558446
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_1
  value: 0.06353520989077943
  stderr: 0.0003114059564558446
- name: peak_area_fraction.main.lz_128.ratio_1
  value: 0.34454474246493205
  stderr: 0.0023388553726762756
- name: transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 5.65482672978414
  stderr: 0.20638149601113695
- name: recollision_fraction.main.lz_128.ratio_1
  value: 0.14976669270833334
  stderr: 0.00022952951671029946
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
  value: -2.025609137862292
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_1
  value: -2.0991310901087625
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_1
  value: -2.8665917141695636
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_1
  value: 1.693989349276986
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: -0.6088822282942605
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_1
  value: 1.493195794565941
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_128.ratio_1
  value: 35.8580235066635
  stderr: 0.0
- name: centre_gamma.main.lz_128.ratio_5
  value: 0.9672587237248295
  stderr: 0.006258145250719835
  headline: true
- name: bulk_gamma.main.lz_128.ratio_5
  value: 1.0892368408675006
  stderr: 0.0063695814124743915
- name: heavy_share_of_central_half.main.lz_128.ratio_5
  value: 0.5673595564989956
  stderr: 0.0004528087918027265
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_5
  value: 0.06735955649899561
  stderr: 0.0004528087918027265
- name: peak_area_fraction.main.lz_128.ratio_5
  value: 0.31572405243585533
  stderr: 0.0012358306099304551
- name: transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: 6.533640889622901
  stderr: 0.15505381234173762
- name: recollision_fraction.main.lz_128.ratio_5
  value: 0.1488471875
  stderr: 0.00014134151674281245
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
  value: -2.395611286695967
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_5
  value: -1.9435462118584186
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_5
  value: -0.9811684111444002
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_5
  value: -0.8011993706688092
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: 1.0817645093639652
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_5
  value: 1.1400978061961717
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_25
  value: 0.9171517059811218
  stderr: 0.009471458828076543
  headline: true
- name: bulk_gamma.main.lz_128.ratio_25
  value: 1.0399484292857293
  stderr: 0.008906593136278661
- name: heavy_share_of_central_half.main.lz_128.ratio_25
  value: 0.5766983657033704
  stderr: 0.0004696552470490117
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_25
  value: 0.07669836570337041
  stderr: 0.0004696552470490117
- name: peak_area_fraction.main.lz_128.ratio_25
  value: 0.2037928158598664
  stderr: 0.0034465757872769627
- name: transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 6.928032553553705
  stderr: 0.2307838083893206
- name: recollision_fraction.main.lz_128.ratio_25
  value: 0.14240752604166668
  stderr: 0.0002675251986093385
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
  value: 0.36279435924341613
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_25
  value: 0.44052418943323934
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_25
  value: -1.7448176272222184
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_25
  value: -0.4295190743493905
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: -0.2968736776997706
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_25
  value: 0.5647632022821372
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_1
  value: 3.4206592491574104
  stderr: 0.19776615557860652
  headline: true
- name: bulk_gamma.main.lz_256.ratio_1
  value: 2.6325071103356805
  stderr: 0.20316857736393526
- name: heavy_share_of_central_half.main.lz_256.ratio_1
  value: 0.546154986561493
  stderr: 0.00020615565853683787
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_1
  value: 0.04615498656149297
  stderr: 0.00020615565853683787
- name: peak_area_fraction.main.lz_256.ratio_1
  value: 0.5158245947405399
  stderr: 0.020349382159593938
- name: transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: 2.437174948002134
  stderr: 0.13615135940554077
- name: recollision_fraction.main.lz_256.ratio_1
  value: 0.1961190625
  stderr: 0.0008986533475187729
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
  value: 0.7797785071183788
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_1
  value: 0.540006475706631
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_1
  value: 1.9089840853367859
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_1
  value: -0.8993558623426912
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: -1.6554704472549309
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_1
  value: -0.9332617116746414
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_256.ratio_1
  value: 26.388609195395425
  stderr: 0.0
- name: centre_gamma.main.lz_256.ratio_5
  value: 3.0106211988679563
  stderr: 0.2535416348199404
  headline: true
- name: bulk_gamma.main.lz_256.ratio_5
  value: 2.5485202218118417
  stderr: 0.2005130887999629
- name: heavy_share_of_central_half.main.lz_256.ratio_5
  value: 0.5461602472886231
  stderr: 0.00022741218150714593
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_5
  value: 0.04616024728862311
  stderr: 0.00022741218150714593
- name: peak_area_fraction.main.lz_256.ratio_5
  value: 0.5071231813950512
  stderr: 0.022127668918173932
- name: transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: 2.399192171803349
  stderr: 0.07735997709072763
- name: recollision_fraction.main.lz_256.ratio_5
  value: 0.19561908854166668
  stderr: 0.001113055234080137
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
  value: -1.3703183880455156
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_5
  value: -0.9881834923622687
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_5
  value: 0.04907317974610665
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_5
  value: -0.07230021942260452
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: -1.0925757334624964
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_5
  value: -0.0702522012119449
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_25
  value: 3.074904665596441
  stderr: 0.224114500747572
  headline: true
- name: bulk_gamma.main.lz_256.ratio_25
  value: 2.7244184468997226
  stderr: 0.16249186453861517
- name: heavy_share_of_central_half.main.lz_256.ratio_25
  value: 0.550569088246875
  stderr: 0.0010562961710755706
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_25
  value: 0.050569088246875005
  stderr: 0.0010562961710755706
- name: peak_area_fraction.main.lz_256.ratio_25
  value: 0.41464820813163356
  stderr: 0.030682011210079733
- name: transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: 2.5156787911218563
  stderr: 0.1200463528689072
- name: recollision_fraction.main.lz_256.ratio_25
  value: 0.20002682291666668
  stderr: 0.001491393060668022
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
  value: -0.03883234266426452
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_25
  value: 1.8535345810443273
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_25
  value: 0.7431804605883883
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_25
  value: -1.97867165956935
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: 0.6663698261363421
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_25
  value: 0.3489982367123735
  stderr: 1.0
- name: centre_gamma_spread.main.lz_16.ratio_25_minus_ratio_1
  value: -0.3060475283316493
  stderr: 0.0027332031924802965
- name: centre_gamma_spread.main.lz_32.ratio_25_minus_ratio_1
  value: -0.11151808713732425
  stderr: 0.0023398937110972215
- name: centre_gamma_spread.main.lz_64.ratio_25_minus_ratio_1
  value: -0.05485463607096297
  stderr: 0.0018702625014480395
- name: centre_gamma_spread.main.lz_128.ratio_25_minus_ratio_1
  value: -0.043212917592427624
  stderr: 0.012226255328931727
- name: centre_gamma_spread.main.lz_256.ratio_25_minus_ratio_1
  value: -0.3457545835609692
  stderr: 0.29889590451806974
- name: spread_fit.main.points
  value: 5.0
  stderr: 0.0
- name: spread_fit.main.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.main.limit
  value: -0.03208911111586289
  stderr: 0.00443655472806623
  headline: true
- name: spread_fit.main.amplitude
  value: -39.0360625616176
  stderr: 9.3387066837129
- name: spread_fit.main.exponent
  value: 1.7886474670707484
  stderr: 0.09071694351828144
- name: spread_fit.main.chi2
  value: 1.2351880768532884
  stderr: 0.0
- name: spread_fit.main.dof
  value: 2.0
  stderr: 0.0
- name: spread_fit.main.p_value
  value: 0.5392402694758904
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.limit
  value: 0.875113974697266
  stderr: 0.008610746328399933
- name: centre_gamma_fit.main.ratio_1.amplitude
  value: 0.6474179819135605
  stderr: 0.6938189193821169
- name: centre_gamma_fit.main.ratio_1.exponent
  value: 1.0212020757684703
  stderr: 0.4594702900767284
- name: centre_gamma_fit.main.ratio_1.chi2
  value: 306.68605689860306
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.p_value
  value: 2.534947131241225e-67
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.limit
  value: 0.8689271518427493
  stderr: 0.0029074380756285638
- name: centre_gamma_fit.main.ratio_5.amplitude
  value: -57.986852496521195
  stderr: 19.722489305170285
- name: centre_gamma_fit.main.ratio_5.exponent
  value: 2.1532229660820907
  stderr: 0.1284474248607607
- name: centre_gamma_fit.main.ratio_5.chi2
  value: 375.7067539288279
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.p_value
  value: 2.608044380800691e-82
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.limit
  value: 0.8324474742240173
  stderr: 0.001734282813901927
- name: centre_gamma_fit.main.ratio_25.amplitude
  value: -147.95677363878602
  stderr: 32.11922676125213
- name: centre_gamma_fit.main.ratio_25.exponent
  value: 2.338082871703925
  stderr: 0.07996823941972749
- name: centre_gamma_fit.main.ratio_25.chi2
  value: 185.77575048439724
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.p_value
  value: 4.5636081451989555e-41
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_1
  value: 0.974714744511935
  stderr: 0.0027710369273230653
- name: bulk_gamma.elastic.lz_16.ratio_1
  value: 0.9737907428337089
  stderr: 0.0020902284193644624
- name: heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 0.5011705188505668
  stderr: 0.0002896729477496109
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_1
  value: 0.0011705188505668485
  stderr: 0.0002896729477496109
- name: peak_area_fraction.elastic.lz_16.ratio_1
  value: 0.11310875738848364
  stderr: 0.00012354433149363054
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: 0.7121142261016283
  stderr: 0.0016078461948441341
- name: recollision_fraction.elastic.lz_16.ratio_1
  value: 0.07757979166666666
  stderr: 0.00012304641557926328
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
  value: -0.4062775104256998
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_1
  value: -0.5115962306752536
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: -0.10434560727628772
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_1
  value: -0.652302959187558
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: -0.6178193980331657
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_1
  value: -0.19476646429350886
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_16.ratio_1
  value: 27.176937165762578
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_25
  value: 0.6961071629619294
  stderr: 0.0018244506698336187
- name: bulk_gamma.elastic.lz_16.ratio_25
  value: 0.6680970747061288
  stderr: 0.0014376093532731532
- name: heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: 0.5753821820553161
  stderr: 0.00010846083881422884
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_25
  value: 0.0753821820553161
  stderr: 0.00010846083881422884
- name: peak_area_fraction.elastic.lz_16.ratio_25
  value: 0.13065592313908625
  stderr: 0.00022212502152075923
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: 0.940294068293831
  stderr: 0.008251442384802013
- name: recollision_fraction.elastic.lz_16.ratio_25
  value: 0.08330833333333333
  stderr: 0.0001265749981581282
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
  value: 0.40670317766798747
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_25
  value: -0.013992143194505481
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: -1.3934562208050778
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_25
  value: -0.8902066402877044
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: -1.1109692064928414
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_25
  value: -0.47025579132791245
  stderr: 1.0
- name: centre_gamma.elastic.lz_32.ratio_1
  value: 0.9932591073880999
  stderr: 0.0030967585443811246
- name: bulk_gamma.elastic.lz_32.ratio_1
  value: 0.9909649812966638
  stderr: 0.0018193160530324604
- name: heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: 0.5021849699268585
  stderr: 0.0004949067081010489
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_1
  value: 0.00218496992685846
  stderr: 0.0004949067081010489
- name: peak_area_fraction.elastic.lz_32.ratio_1
  value: 0.11430444759554872
  stderr: 0.0001460637009672993
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: 0.6770837637275186
  stderr: 0.003728023603585368
- name: recollision_fraction.elastic.lz_32.ratio_1
  value: 0.08172927083333334
  stderr: 0.00007246483094377794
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
  value: 0.7151499906927683
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_1
  value: 0.9118901166903869
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: -0.6316846562158676
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_1
  value: 1.3783373056628017
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: 0.2700026434646225
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_1
  value: 0.751934062353798
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_32.ratio_1
  value: 73.66023473705165
  stderr: 0.0
- name: centre_gamma.elastic.lz_32.ratio_25
  value: 0.9263233067362201
  stderr: 0.001673239036073044
- name: bulk_gamma.elastic.lz_32.ratio_25
  value: 0.9022742439546029
  stderr: 0.001200550053602904
- name: heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 0.5564173949868055
  stderr: 0.000304362246546815
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_25
  value: 0.056417394986805536
  stderr: 0.000304362246546815
- name: peak_area_fraction.elastic.lz_32.ratio_25
  value: 0.1483645613828762
  stderr: 0.00019353121512113796
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 0.8388652821298286
  stderr: 0.004573338418290251
- name: recollision_fraction.elastic.lz_32.ratio_25
  value: 0.0851778125
  stderr: 0.00009737297605482647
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
  value: -1.4499342173413252
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_25
  value: -0.7677291594718798
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 2.160440553570219
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_25
  value: -1.2991454634229451
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: -1.5177919549517858
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_25
  value: 1.2565531384182356
  stderr: 1.0
- name: centre_gamma.elastic.lz_64.ratio_1
  value: 0.9998782069556341
  stderr: 0.0016254347870842518
- name: bulk_gamma.elastic.lz_64.ratio_1
  value: 1.0001818582415936
  stderr: 0.0009279038770146472
- name: heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: 0.5005515801477267
  stderr: 0.0006577871391886671
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_1
  value: 0.0005515801477267157
  stderr: 0.0006577871391886671
- name: peak_area_fraction.elastic.lz_64.ratio_1
  value: 0.11554527392514245
  stderr: 0.00018622809308005444
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: 0.6627173249448998
  stderr: 0.00438845593552244
- name: recollision_fraction.elastic.lz_64.ratio_1
  value: 0.08372453125
  stderr: 0.00008775460539612246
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
  value: 0.5838441769933127
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_1
  value: 0.3811045420330868
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: 0.268149430614868
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_1
  value: -0.32421364741837727
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: -1.1658504393593365
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_1
  value: -0.7639161999517362
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_64.ratio_1
  value: 25.720260853804852
  stderr: 0.0
- name: centre_gamma.elastic.lz_64.ratio_25
  value: 0.9948335785941977
  stderr: 0.0017751556959523802
- name: bulk_gamma.elastic.lz_64.ratio_25
  value: 0.9858814261560028
  stderr: 0.0007987688083814119
- name: heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: 0.5318046172254254
  stderr: 0.0005953249371097401
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_25
  value: 0.03180461722542538
  stderr: 0.0005953249371097401
- name: peak_area_fraction.elastic.lz_64.ratio_25
  value: 0.16079056717601198
  stderr: 0.00022556120868844534
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: 0.7127112702139675
  stderr: 0.007221180492897093
- name: recollision_fraction.elastic.lz_64.ratio_25
  value: 0.08607072916666667
  stderr: 0.00007159247223593535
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
  value: 0.8613049237517377
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_25
  value: 0.7985714246468819
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: -0.2521673132385374
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_25
  value: 2.293803792055436
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: -0.060645979144573314
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_25
  value: -1.9538611449364376
  stderr: 1.0
- name: centre_gamma.elastic.lz_128.ratio_1
  value: 1.00402662768296
  stderr: 0.001201078442870555
- name: bulk_gamma.elastic.lz_128.ratio_1
  value: 0.9999112854668512
  stderr: 0.00045305680952763
- name: heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: 0.498831883008322
  stderr: 0.0005410756501237702
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_1
  value: -0.0011681169916780143
  stderr: 0.0005410756501237702
- name: peak_area_fraction.elastic.lz_128.ratio_1
  value: 0.11605177878320415
  stderr: 0.00018650343550850998
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: 0.6685164084009971
  stderr: 0.005272165044859369
- name: recollision_fraction.elastic.lz_128.ratio_1
  value: 0.08481221354166667
  stderr: 0.00003202900416778378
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
  value: 1.6535818556359154
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_1
  value: 0.39567573238529724
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: 0.5737655595012313
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_1
  value: 0.32683845646060217
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: -0.17573278293039724
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_1
  value: 1.1129984212852226
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_128.ratio_1
  value: 38.75120124162487
  stderr: 0.0
- name: centre_gamma.elastic.lz_128.ratio_25
  value: 0.9983362629726164
  stderr: 0.0025111161921566854
- name: bulk_gamma.elastic.lz_128.ratio_25
  value: 0.9982462570065727
  stderr: 0.0007353522783997851
- name: heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: 0.5161507368896899
  stderr: 0.0008438371581111788
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_25
  value: 0.01615073688968993
  stderr: 0.0008438371581111788
- name: peak_area_fraction.elastic.lz_128.ratio_25
  value: 0.16794999499029178
  stderr: 0.0006212030800647435
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: 0.675213346940555
  stderr: 0.008607432944987076
- name: recollision_fraction.elastic.lz_128.ratio_25
  value: 0.08612684895833334
  stderr: 0.00002425823034923074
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
  value: -0.4128003201265936
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_25
  value: -0.38874101845474535
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: 0.03154584589012035
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_25
  value: 0.8787323371519141
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: 0.44101007765551553
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_25
  value: 0.8592424987998231
  stderr: 1.0
- name: centre_gamma_spread.elastic.lz_16.ratio_25_minus_ratio_1
  value: -0.27860758155000553
  stderr: 0.0033177199850566645
- name: centre_gamma_spread.elastic.lz_32.ratio_25_minus_ratio_1
  value: -0.06693580065187976
  stderr: 0.0035198923781894456
- name: centre_gamma_spread.elastic.lz_64.ratio_25_minus_ratio_1
  value: -0.005044628361436376
  stderr: 0.0024069100506532866
- name: centre_gamma_spread.elastic.lz_128.ratio_25_minus_ratio_1
  value: -0.005690364710343565
  stderr: 0.002783575750081152
- name: spread_fit.elastic.points
  value: 4.0
  stderr: 0.0
- name: spread_fit.elastic.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.elastic.limit
  value: 0.003786934507453696
  stderr: 0.002882178607004671
- name: spread_fit.elastic.amplitude
  value: -96.51973465786152
  stderr: 27.62203501912622
- name: spread_fit.elastic.exponent
  value: 2.1036615345180114
  stderr: 0.10526140887277838
- name: spread_fit.elastic.chi2
  value: 13.730745028451253
  stderr: 0.0
- name: spread_fit.elastic.dof
  value: 1.0
  stderr: 0.0
- name: spread_fit.elastic.p_value
  value: 0.00021097246987174123
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.limit
  value: 1.0068950515954798
  stderr: 0.0035514823836098885
- name: centre_gamma_fit.elastic.ratio_1.amplitude
  value: -0.7573401172783977
  stderr: 0.8015641496687836
- name: centre_gamma_fit.elastic.ratio_1.exponent
  value: 1.1406674106362458
  stderr: 0.4074596247419178
- name: centre_gamma_fit.elastic.ratio_1.chi2
  value: 0.16503733388300765
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.p_value
  value: 0.6845604824400242
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.limit
  value: 1.0112361596165786
  stderr: 0.0024183656602805915
- name: centre_gamma_fit.elastic.ratio_25.amplitude
  value: -65.68448326246752
  stderr: 8.803968653106047
- name: centre_gamma_fit.elastic.ratio_25.exponent
  value: 1.9255674866835464
  stderr: 0.05018680694830215
- name: centre_gamma_fit.elastic.ratio_25.chi2
  value: 18.830175638194195
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.p_value
  value: 0.000014288849615783358
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_32.ratio_1
  value: 1.0021230012588185
  stderr: 0.0014381626115916985
- name: bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: 1.001394484680187
  stderr: 0.0007831194916761956
- name: heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: 0.5002141221316465
  stderr: 0.0005232158726766462
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_32.ratio_1
  value: 0.00021412213164651028
  stderr: 0.0005232158726766462
- name: peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.10549018142858012
  stderr: 0.00021432558591997177
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: 0.6569837886907162
  stderr: 0.0037806823978312615
- name: recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.08276520833333334
  stderr: 0.000069403236781822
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
  value: 0.8060904739250018
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: 0.08380669669049581
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: -0.8318546780596763
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.8010468097082218
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: 2.3220383504270004
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: -1.7903909714382613
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_32.ratio_1
  value: 6.086472304034015
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_128.ratio_1
  value: 0.9970411979653653
  stderr: 0.0019576650757410254
- name: bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: 1.0003616966007696
  stderr: 0.0005459854397202355
- name: heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: 0.4989065038438338
  stderr: 0.001325410390326315
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_128.ratio_1
  value: -0.0010934961561662182
  stderr: 0.001325410390326315
- name: peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.10370419821191855
  stderr: 0.0002077299607359616
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: 0.637608008259115
  stderr: 0.005370078927171325
- name: recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.08504924479166667
  stderr: 0.000030457102156469075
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
  value: -2.0699450386456024
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: 0.5593931923445058
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: 0.037396203053041574
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.40481824430238367
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: -0.582828193087079
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: -0.8770127037368675
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_128.ratio_1
  value: 7.1667448661824675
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
  value: 1.04663004486495
  stderr: 0.014814092320206905
- name: bulk_gamma.lx_24.lz_128.ratio_1
  value: 1.2136455549608798
  stderr: 0.011101905999649594
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: 0.5723092683055019
  stderr: 0.0005126388506673124
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_1
  value: 0.07230926830550188
  stderr: 0.0005126388506673124
- name: peak_area_fraction.lx_24.lz_128.ratio_1
  value: 0.31780043913746836
  stderr: 0.0032027518096731274
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: 1.0102856410080594
  stderr: 0.012725077671296388
- name: recollision_fraction.lx_24.lz_128.ratio_1
  value: 0.14681708333333332
  stderr: 0.00019501260706601136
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
  value: -1.0751494293580715
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_1
  value: -0.33065158068436834
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: 0.4844638537838217
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_1
  value: 0.49873999157396526
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: 1.7886021185176744
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_1
  value: 0.380093278869503
  stderr: 1.0
- name: equipartition_max_abs_z.lx_24.lz_128.ratio_1
  value: 23.255284975434364
  stderr: 0.0
- name: centre_gamma.lx_24.lz_128.ratio_25
  value: 0.9480262679114171
  stderr: 0.022727810880634157
- name: bulk_gamma.lx_24.lz_128.ratio_25
  value: 1.1000177315145698
  stderr: 0.019413224695645968
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: 0.5827175419947266
  stderr: 0.0004688387583612899
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_25
  value: 0.08271754199472658
  stderr: 0.0004688387583612899
- name: peak_area_fraction.lx_24.lz_128.ratio_25
  value: 0.17659228939722552
  stderr: 0.003423646330932952
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: 0.9782680889889955
  stderr: 0.01067725825002051
- name: recollision_fraction.lx_24.lz_128.ratio_25
  value: 0.1457534375
  stderr: 0.0002209908993976165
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
  value: -0.37649648860798995
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_25
  value: -0.8554023994050346
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: -0.698797432144901
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_25
  value: 1.033150666265151
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: 0.750293363637282
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_25
  value: -0.572350465854061
  stderr: 1.0
- name: centre_gamma_spread.lx_24.lz_128.ratio_25_minus_ratio_1
  value: -0.09860377695353284
  stderr: 0.02712951747999742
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
  value: 0.9916556451875813
  stderr: 0.006409452652941169
- name: bulk_gamma.lx_96.lz_128.ratio_1
  value: 1.0848902648085794
  stderr: 0.0025245933377119178
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: 0.5579569373287949
  stderr: 0.00037680343376849426
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_1
  value: 0.05795693732879492
  stderr: 0.00037680343376849426
- name: peak_area_fraction.lx_96.lz_128.ratio_1
  value: 0.35464556768925426
  stderr: 0.0015384915948259516
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: 28.61745899651649
  stderr: 1.1783233567331448
- name: recollision_fraction.lx_96.lz_128.ratio_1
  value: 0.15648743489583333
  stderr: 0.0003360333363538241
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
  value: -1.240482163147348
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_1
  value: -1.1099043295108881
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: 0.4435613427864763
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_1
  value: 0.2589399159886659
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: 0.33263500491590975
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_1
  value: 0.31934456072911843
  stderr: 1.0
- name: equipartition_max_abs_z.lx_96.lz_128.ratio_1
  value: 42.16250749780612
  stderr: 0.0
- name: centre_gamma.lx_96.lz_128.ratio_25
  value: 0.9835261286754677
  stderr: 0.0045373010326737375
- name: bulk_gamma.lx_96.lz_128.ratio_25
  value: 1.0302581028568372
  stderr: 0.0051282530025065064
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: 0.5711238189962241
  stderr: 0.0004180593188885733
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_25
  value: 0.07112381899622411
  stderr: 0.0004180593188885733
- name: peak_area_fraction.lx_96.lz_128.ratio_25
  value: 0.23079636094912298
  stderr: 0.00265071245227201
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: 45.24225540107462
  stderr: 0.861081491875267
- name: recollision_fraction.lx_96.lz_128.ratio_25
  value: 0.14869822916666667
  stderr: 0.000157565623188369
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
  value: 0.23044547600824705
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_25
  value: -0.48025210285276987
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: -0.05670423209734386
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_25
  value: 0.9998807445083123
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: -0.3835407007329118
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_25
  value: -0.1129475594581802
  stderr: 1.0
- name: centre_gamma_spread.lx_96.lz_128.ratio_25_minus_ratio_1
  value: -0.008129516512113577
  stderr: 0.007852909267997229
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
  value: 0.910905641087533
  stderr: 0.002102607171310061
- name: bulk_gamma.maxwell.lz_32.ratio_1
  value: 0.9225681599954405
  stderr: 0.0011330090983329975
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: 0.5251065647783193
  stderr: 0.0003260372694862763
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_1
  value: 0.025106564778319296
  stderr: 0.0003260372694862763
- name: peak_area_fraction.maxwell.lz_32.ratio_1
  value: 0.12579679314936865
  stderr: 0.0002041192056765692
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: 0.8854445696373027
  stderr: 0.00915332182330332
- name: recollision_fraction.maxwell.lz_32.ratio_1
  value: 0.0886925
  stderr: 0.00006422847981267826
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
  value: 0.1059333763885311
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_1
  value: -0.503021060905159
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: -0.7659586044050679
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_1
  value: -1.4878692274803378
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: -1.10304231585364
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_1
  value: 2.4280261736194624
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_32.ratio_1
  value: 47.91830741147076
  stderr: 0.0
- name: centre_gamma.maxwell.lz_32.ratio_25
  value: 0.7865691392601354
  stderr: 0.0012506694794802064
- name: bulk_gamma.maxwell.lz_32.ratio_25
  value: 0.7546732070018534
  stderr: 0.0007877749118432598
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: 0.5669206496601007
  stderr: 0.00042293257622168717
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_25
  value: 0.0669206496601007
  stderr: 0.00042293257622168717
- name: peak_area_fraction.maxwell.lz_32.ratio_25
  value: 0.11804723428100163
  stderr: 0.0002490771921224109
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: 1.1687147131286542
  stderr: 0.012413833651815791
- name: recollision_fraction.maxwell.lz_32.ratio_25
  value: 0.09025197916666666
  stderr: 0.00014270530823175376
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
  value: -0.06899818967780016
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_25
  value: -0.41216232573885386
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: 1.2028644883116182
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_25
  value: 0.12764591247095894
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: 0.5190116478419531
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_25
  value: 0.3979518353601812
  stderr: 1.0
- name: centre_gamma.maxwell.lz_128.ratio_1
  value: 0.9466364382898087
  stderr: 0.00490320515812475
- name: bulk_gamma.maxwell.lz_128.ratio_1
  value: 1.0803775897315853
  stderr: 0.005748839623036809
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: 0.5595762928543547
  stderr: 0.0003130415079485429
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_1
  value: 0.05957629285435473
  stderr: 0.0003130415079485429
- name: peak_area_fraction.maxwell.lz_128.ratio_1
  value: 0.3655864978523871
  stderr: 0.0020512912055581137
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: 6.129196101471418
  stderr: 0.19218520631365302
- name: recollision_fraction.maxwell.lz_128.ratio_1
  value: 0.15218619791666665
  stderr: 0.00019749669865352852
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
  value: -0.1873614264871889
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_1
  value: 0.19949411126884378
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: 0.8839227584844556
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_1
  value: -1.2151038662722111
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: 0.10548632397613572
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_1
  value: -0.8720247142700769
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_128.ratio_1
  value: 30.268086614705272
  stderr: 0.0
- name: centre_gamma.maxwell.lz_128.ratio_25
  value: 0.9518573788425421
  stderr: 0.014193053226230688
- name: bulk_gamma.maxwell.lz_128.ratio_25
  value: 1.0621163663807083
  stderr: 0.008537145373692
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: 0.5768119339003344
  stderr: 0.00037524145408586457
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_25
  value: 0.07681193390033436
  stderr: 0.00037524145408586457
- name: peak_area_fraction.maxwell.lz_128.ratio_25
  value: 0.2103155718027285
  stderr: 0.0022298805477973
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: 7.099338259170677
  stderr: 0.1706641537042119
- name: recollision_fraction.maxwell.lz_128.ratio_25
  value: 0.142884375
  stderr: 0.00023932123020676326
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
  value: 0.5067384421331537
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_25
  value: 0.11114790794221714
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: 0.028656122666600628
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_25
  value: 1.1375604462260809
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: -0.744617897573613
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_25
  value: -0.3234103075458272
  stderr: 1.0
- name: centre_gamma_spread.maxwell.lz_32.ratio_25_minus_ratio_1
  value: -0.12433650182739764
  stderr: 0.0024464527511782823
- name: centre_gamma_spread.maxwell.lz_128.ratio_25_minus_ratio_1
  value: 0.005220940552733366
  stderr: 0.015016130683544229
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
