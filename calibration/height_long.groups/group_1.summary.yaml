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
  value: 0.9125961026165375
  stderr: 0.0011364718215795943
  headline: true
- name: bulk_gamma.main.lz_16.ratio_1
  value: 0.913521763416029
  stderr: 0.0008477782432144676
- name: heavy_share_of_central_half.main.lz_16.ratio_1
  value: 0.509274393260306
  stderr: 0.00024761814937851315
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_1
  value: 0.009274393260305991
  stderr: 0.00024761814937851315
- name: peak_area_fraction.main.lz_16.ratio_1
  value: 0.10746933330151676
  stderr: 0.00006127409125630252
- name: transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: 0.8349694929284408
  stderr: 0.0051020886981046525
- name: recollision_fraction.main.lz_16.ratio_1
  value: 0.0805784375
  stderr: 0.00007873897170721281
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
  value: 1.2352543600600734
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_1
  value: 0.2599027832500846
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_1
  value: 0.41587368395894453
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_1
  value: -0.4407827424565344
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: 0.6916010987604735
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_1
  value: 0.2566909449880473
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_16.ratio_1
  value: 82.7433100397592
  stderr: 0.0
- name: centre_gamma.main.lz_16.ratio_5
  value: 0.7190962784708124
  stderr: 0.0008419785879902374
  headline: true
- name: bulk_gamma.main.lz_16.ratio_5
  value: 0.702451484562188
  stderr: 0.000734967344295937
- name: heavy_share_of_central_half.main.lz_16.ratio_5
  value: 0.5371410435459576
  stderr: 0.00024932402593292723
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_5
  value: 0.0371410435459576
  stderr: 0.00024932402593292723
- name: peak_area_fraction.main.lz_16.ratio_5
  value: 0.11104717234764482
  stderr: 0.00011667940281949518
- name: transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: 0.9690738606949428
  stderr: 0.005053640907346962
- name: recollision_fraction.main.lz_16.ratio_5
  value: 0.08405552083333333
  stderr: 0.00009727820436839327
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
  value: -1.0495456279663302
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_5
  value: -1.1352062122042719
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_5
  value: -2.4024624816293967
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_5
  value: 0.36595941260707954
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: -1.9638788124449609
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_5
  value: -1.0739938014881343
  stderr: 1.0
- name: centre_gamma.main.lz_16.ratio_25
  value: 0.6044456426145748
  stderr: 0.0008227503654665684
  headline: true
- name: bulk_gamma.main.lz_16.ratio_25
  value: 0.5789785107256028
  stderr: 0.0006396006240068951
- name: heavy_share_of_central_half.main.lz_16.ratio_25
  value: 0.5719648731124661
  stderr: 0.00021471518869630354
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_25
  value: 0.07196487311246613
  stderr: 0.00021471518869630354
- name: peak_area_fraction.main.lz_16.ratio_25
  value: 0.1253269039047826
  stderr: 0.00013984773020776317
- name: transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: 1.1393839057295225
  stderr: 0.006125365334149379
- name: recollision_fraction.main.lz_16.ratio_25
  value: 0.0868490625
  stderr: 0.00012318825633493883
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
  value: 0.011327331047518225
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_25
  value: 0.9280517454608814
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_25
  value: 1.3686685835200765
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_25
  value: 0.010112286766916063
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: 0.5566120353769488
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_25
  value: 0.7191556949874286
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_1
  value: 0.8987340249926732
  stderr: 0.0014191900142186454
  headline: true
- name: bulk_gamma.main.lz_32.ratio_1
  value: 0.9063447883021244
  stderr: 0.0007626082826141334
- name: heavy_share_of_central_half.main.lz_32.ratio_1
  value: 0.5253282887151123
  stderr: 0.00032396302765503335
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_1
  value: 0.02532828871511228
  stderr: 0.00032396302765503335
- name: peak_area_fraction.main.lz_32.ratio_1
  value: 0.12010270379842743
  stderr: 0.00009430328699937833
- name: transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 0.9266016970183535
  stderr: 0.0068558349045966735
- name: recollision_fraction.main.lz_32.ratio_1
  value: 0.08701479166666666
  stderr: 0.00008093845183910497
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
  value: -1.097763117031282
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_1
  value: -0.11655025723074568
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_1
  value: -0.14446661230440722
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_1
  value: -0.13856162382878948
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: -0.24441460365954307
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_1
  value: -1.1254103689138777
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_32.ratio_1
  value: 70.2017476873145
  stderr: 0.0
- name: centre_gamma.main.lz_32.ratio_5
  value: 0.834975397658805
  stderr: 0.0015570260265042057
  headline: true
- name: bulk_gamma.main.lz_32.ratio_5
  value: 0.8195043449103816
  stderr: 0.0009107005702822167
- name: heavy_share_of_central_half.main.lz_32.ratio_5
  value: 0.5430538818257336
  stderr: 0.00019449441238853743
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_5
  value: 0.04305388182573355
  stderr: 0.00019449441238853743
- name: peak_area_fraction.main.lz_32.ratio_5
  value: 0.11365740429385651
  stderr: 0.00011486291986353272
- name: transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 1.0682962007800116
  stderr: 0.004884589548150096
- name: recollision_fraction.main.lz_32.ratio_5
  value: 0.088266875
  stderr: 0.00009404852163269924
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
  value: -1.072599154314809
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_5
  value: 0.15912954876736948
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_5
  value: -0.14473342056754857
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_5
  value: -1.274251308672108
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 0.3557224209170746
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_5
  value: 0.6052548104346542
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_25
  value: 0.7863842318515888
  stderr: 0.0015787071817234995
  headline: true
- name: bulk_gamma.main.lz_32.ratio_25
  value: 0.7591553945231114
  stderr: 0.0009284296247189984
- name: heavy_share_of_central_half.main.lz_32.ratio_25
  value: 0.5640404263631192
  stderr: 0.0003036692321560292
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_25
  value: 0.06404042636311924
  stderr: 0.0003036692321560292
- name: peak_area_fraction.main.lz_32.ratio_25
  value: 0.12400713476683338
  stderr: 0.00018224389369885012
- name: transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: 1.2203326512320254
  stderr: 0.006561725373732431
- name: recollision_fraction.main.lz_32.ratio_25
  value: 0.08942114583333333
  stderr: 0.00007624893271110969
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
  value: -0.44716663248536237
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_25
  value: -0.4512334565868609
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_25
  value: -1.2433696857327814
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_25
  value: 0.030360750357855116
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: -0.3995030576473098
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_25
  value: 0.7817612979367544
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_1
  value: 0.8750751896749132
  stderr: 0.0011656626169190248
  headline: true
- name: bulk_gamma.main.lz_64.ratio_1
  value: 0.9171593017400752
  stderr: 0.0007162813548980423
- name: heavy_share_of_central_half.main.lz_64.ratio_1
  value: 0.5559884323470691
  stderr: 0.00025037836529504204
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_1
  value: 0.05598843234706907
  stderr: 0.00025037836529504204
- name: peak_area_fraction.main.lz_64.ratio_1
  value: 0.17429512903975405
  stderr: 0.0001627637625740086
- name: transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: 1.6536743971118495
  stderr: 0.0178799678294848
- name: recollision_fraction.main.lz_64.ratio_1
  value: 0.10041307291666667
  stderr: 0.00007591955449250396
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
  value: 0.18829615239196637
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_1
  value: -1.2839988197269028
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_1
  value: -0.034871651681779255
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_1
  value: -2.0862037700225295
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: -0.7456819863754927
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_1
  value: 0.2045195442485926
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_64.ratio_1
  value: 106.19290559543951
  stderr: 0.0
- name: centre_gamma.main.lz_64.ratio_5
  value: 0.8521752582522899
  stderr: 0.0011168336371973554
  headline: true
- name: bulk_gamma.main.lz_64.ratio_5
  value: 0.8682021449273767
  stderr: 0.0008232644366668223
- name: heavy_share_of_central_half.main.lz_64.ratio_5
  value: 0.563174561210385
  stderr: 0.0002893303364230089
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_5
  value: 0.063174561210385
  stderr: 0.0002893303364230089
- name: peak_area_fraction.main.lz_64.ratio_5
  value: 0.16074321614440656
  stderr: 0.00015704311525756046
- name: transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: 1.7723564015820024
  stderr: 0.011706465553183748
- name: recollision_fraction.main.lz_64.ratio_5
  value: 0.099146328125
  stderr: 0.00005684645471531897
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
  value: 0.8863271985927981
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_5
  value: 0.1087267843366846
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_5
  value: 0.2990523055651842
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_5
  value: -0.28060191829910613
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: 0.4494477340930048
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_5
  value: -1.4090717848536443
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_25
  value: 0.8238954027918527
  stderr: 0.0008451263685510076
  headline: true
- name: bulk_gamma.main.lz_64.ratio_25
  value: 0.819183103495981
  stderr: 0.0009781819292345503
- name: heavy_share_of_central_half.main.lz_64.ratio_25
  value: 0.5729282587841193
  stderr: 0.000284887098684294
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_25
  value: 0.07292825878411935
  stderr: 0.000284887098684294
- name: peak_area_fraction.main.lz_64.ratio_25
  value: 0.13583729995100524
  stderr: 0.00017273243195957148
- name: transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 1.7131530719209642
  stderr: 0.012311575175875509
- name: recollision_fraction.main.lz_64.ratio_25
  value: 0.09563770833333333
  stderr: 0.00006448610512838894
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
  value: -1.2673289559443006
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_25
  value: -1.127301898435343
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_25
  value: 0.9436085294348028
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_25
  value: 0.04685625772700972
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 0.24635152580763559
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_25
  value: 0.1067222211288328
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_1
  value: 0.9543894933851533
  stderr: 0.005089919824244632
  headline: true
- name: bulk_gamma.main.lz_128.ratio_1
  value: 1.0888913280331722
  stderr: 0.004792543976908346
- name: heavy_share_of_central_half.main.lz_128.ratio_1
  value: 0.5634484189990355
  stderr: 0.00018164860291361331
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_1
  value: 0.06344841899903553
  stderr: 0.00018164860291361331
- name: peak_area_fraction.main.lz_128.ratio_1
  value: 0.35044235588655004
  stderr: 0.0018576636546775323
- name: transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 5.558881238747547
  stderr: 0.14131320162839783
- name: recollision_fraction.main.lz_128.ratio_1
  value: 0.14973139322916668
  stderr: 0.00009705244299993803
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
  value: -0.7471420959588981
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_1
  value: -0.499292323525825
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_1
  value: -0.1904741582290829
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_1
  value: 0.4183468835265896
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: -0.11483098885785259
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_1
  value: 0.18002965804609433
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_128.ratio_1
  value: 39.7284280566551
  stderr: 0.0
- name: centre_gamma.main.lz_128.ratio_5
  value: 0.9797866408675598
  stderr: 0.00424836277911643
  headline: true
- name: bulk_gamma.main.lz_128.ratio_5
  value: 1.0961794003817231
  stderr: 0.0035950714689602105
- name: heavy_share_of_central_half.main.lz_128.ratio_5
  value: 0.5679289929407665
  stderr: 0.0002425378617567192
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_5
  value: 0.06792899294076649
  stderr: 0.0002425378617567192
- name: peak_area_fraction.main.lz_128.ratio_5
  value: 0.3119788748894466
  stderr: 0.0021798091149503535
- name: transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: 6.027617833557853
  stderr: 0.09228063400459448
- name: recollision_fraction.main.lz_128.ratio_5
  value: 0.14865424479166667
  stderr: 0.00009297412716903734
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
  value: -1.1597402371934191
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_5
  value: -0.3484427401707445
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_5
  value: -0.8300495341681584
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_5
  value: 0.6858010880071945
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: 0.6328202584119517
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_5
  value: 1.5097255915986783
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_25
  value: 0.9233092883275001
  stderr: 0.008661455231400161
  headline: true
- name: bulk_gamma.main.lz_128.ratio_25
  value: 1.0471948700855553
  stderr: 0.006408639124037737
- name: heavy_share_of_central_half.main.lz_128.ratio_25
  value: 0.5769562730904892
  stderr: 0.0004475459581000944
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_25
  value: 0.07695627309048925
  stderr: 0.0004475459581000944
- name: peak_area_fraction.main.lz_128.ratio_25
  value: 0.19880118314982945
  stderr: 0.0019438133129854875
- name: transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 6.779135039959292
  stderr: 0.11074837199864908
- name: recollision_fraction.main.lz_128.ratio_25
  value: 0.14240510416666666
  stderr: 0.00013024267741510318
- name: sampled_collisions.main.lz_128.ratio_25
  value: 76800000.0
  stderr: 0.0
- name: regime.main.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_128.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_128.ratio_25
  value: -1.2523375187100285
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_25
  value: -1.6899819648816912
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_25
  value: -0.6265841858365426
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_25
  value: -2.0518446266379526
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 3.627672128829792
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_25
  value: 1.0155072932482425
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_1
  value: 3.1267434225183353
  stderr: 0.1588205556378628
  headline: true
- name: bulk_gamma.main.lz_256.ratio_1
  value: 2.5787456819005787
  stderr: 0.08097524980972405
- name: heavy_share_of_central_half.main.lz_256.ratio_1
  value: 0.5459266891550859
  stderr: 0.00013868601327825377
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_1
  value: 0.04592668915508591
  stderr: 0.00013868601327825377
- name: peak_area_fraction.main.lz_256.ratio_1
  value: 0.5238480808719631
  stderr: 0.006297776269414549
- name: transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: 2.461576972304628
  stderr: 0.07294950364493472
- name: recollision_fraction.main.lz_256.ratio_1
  value: 0.19603201171875
  stderr: 0.0006350244304466287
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
  value: 1.4854722375977292
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_1
  value: 2.000760881515742
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_1
  value: 1.4118143462638162
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_1
  value: -1.5988992060931173
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: 0.8616440259533615
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_1
  value: 0.6510111863946566
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_256.ratio_1
  value: 27.111157654131677
  stderr: 0.0
- name: centre_gamma.main.lz_256.ratio_5
  value: 3.192345040507472
  stderr: 0.12054940341495622
  headline: true
- name: bulk_gamma.main.lz_256.ratio_5
  value: 2.5171111222287808
  stderr: 0.1074118232317281
- name: heavy_share_of_central_half.main.lz_256.ratio_5
  value: 0.54634062340533
  stderr: 0.00021170953384292438
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_5
  value: 0.04634062340532996
  stderr: 0.00021170953384292438
- name: peak_area_fraction.main.lz_256.ratio_5
  value: 0.5224412218390456
  stderr: 0.01671946387902731
- name: transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: 2.405469942079311
  stderr: 0.0735283773667062
- name: recollision_fraction.main.lz_256.ratio_5
  value: 0.195767265625
  stderr: 0.0007210233992394391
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
  value: -1.1100183545413775
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_5
  value: -0.6069524636490756
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_5
  value: 0.9666691335211283
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_5
  value: 0.34883042428861066
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: -0.3973156873464332
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_5
  value: 0.14738561042880569
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_25
  value: 3.1932381285529603
  stderr: 0.10983922196908527
  headline: true
- name: bulk_gamma.main.lz_256.ratio_25
  value: 2.65684824655237
  stderr: 0.23254602360949708
- name: heavy_share_of_central_half.main.lz_256.ratio_25
  value: 0.5522560560077949
  stderr: 0.0009678395724613567
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_25
  value: 0.05225605600779493
  stderr: 0.0009678395724613567
- name: peak_area_fraction.main.lz_256.ratio_25
  value: 0.3581238097474132
  stderr: 0.01889510412566117
- name: transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: 2.58675312825582
  stderr: 0.07880703785177061
- name: recollision_fraction.main.lz_256.ratio_25
  value: 0.20121856119791667
  stderr: 0.0013694135707526009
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
  value: -0.3853561534868191
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_25
  value: -0.623761324863948
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_25
  value: 0.3613340535069712
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_25
  value: 0.760407190754223
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: 0.36451560308219066
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_25
  value: 0.21513523065032775
  stderr: 1.0
- name: centre_gamma_spread.main.lz_16.ratio_25_minus_ratio_1
  value: -0.30815046000196267
  stderr: 0.0014030275710476302
- name: centre_gamma_spread.main.lz_32.ratio_25_minus_ratio_1
  value: -0.1123497931410844
  stderr: 0.0021228322265509523
- name: centre_gamma_spread.main.lz_64.ratio_25_minus_ratio_1
  value: -0.05117978688306046
  stderr: 0.0014397944003581632
- name: centre_gamma_spread.main.lz_128.ratio_25_minus_ratio_1
  value: -0.031080205057653187
  stderr: 0.010046297354885915
- name: centre_gamma_spread.main.lz_256.ratio_25_minus_ratio_1
  value: 0.06649470603462504
  stderr: 0.1931026244666122
- name: spread_fit.main.points
  value: 4.0
  stderr: 0.0
- name: spread_fit.main.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.main.limit
  value: -0.02334996923868146
  stderr: 0.00415249145522786
  headline: true
- name: spread_fit.main.amplitude
  value: -29.847368581053704
  stderr: 5.794417287530129
- name: spread_fit.main.exponent
  value: 1.6778780580590311
  stderr: 0.07465201993327959
- name: spread_fit.main.chi2
  value: 0.22984825214790755
  stderr: 0.0
- name: spread_fit.main.dof
  value: 1.0
  stderr: 0.0
- name: spread_fit.main.p_value
  value: 0.6316363700590871
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.limit
  value: 0.8755576373341819
  stderr: 0.00485126212016977
- name: centre_gamma_fit.main.ratio_1.amplitude
  value: 1.0250880966716656
  stderr: 0.8434257722091802
- name: centre_gamma_fit.main.ratio_1.exponent
  value: 1.1902640076727153
  stderr: 0.33852571749531474
- name: centre_gamma_fit.main.ratio_1.chi2
  value: 487.82881524629056
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.p_value
  value: 1.17305591185226e-106
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.limit
  value: 0.9005906907970415
  stderr: 0.004902182555292484
- name: centre_gamma_fit.main.ratio_5.amplitude
  value: -4.671895457913999
  stderr: 0.8106479881380139
- name: centre_gamma_fit.main.ratio_5.exponent
  value: 1.1730465552555154
  stderr: 0.07171306759181435
- name: centre_gamma_fit.main.ratio_5.chi2
  value: 1084.0055794562668
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.p_value
  value: 4.084879454038891e-236
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.limit
  value: 0.8341811322948905
  stderr: 0.0017171736437272711
- name: centre_gamma_fit.main.ratio_25.amplitude
  value: -119.57725618852811
  stderr: 25.6045967104277
- name: centre_gamma_fit.main.ratio_25.exponent
  value: 2.2559513131646383
  stderr: 0.07947680885385126
- name: centre_gamma_fit.main.ratio_25.chi2
  value: 461.55129367299725
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.p_value
  value: 2.2095518343765103e-102
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_1
  value: 0.9722806176666143
  stderr: 0.0015506759967631005
- name: bulk_gamma.elastic.lz_16.ratio_1
  value: 0.9715112272064595
  stderr: 0.00109121005910223
- name: heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 0.5017671806611369
  stderr: 0.00030889662248987043
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_1
  value: 0.0017671806611369023
  stderr: 0.00030889662248987043
- name: peak_area_fraction.elastic.lz_16.ratio_1
  value: 0.11316212973871498
  stderr: 0.00010831696573239081
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: 0.7136351406815342
  stderr: 0.0030020821021370225
- name: recollision_fraction.elastic.lz_16.ratio_1
  value: 0.077629375
  stderr: 0.00010193144880079764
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
  value: 1.7430677840397362
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_1
  value: 1.701043787784607
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 0.6171934290218206
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_1
  value: 1.1173128476364347
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: -0.7936383816815903
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_1
  value: -1.1432684263251625
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_16.ratio_1
  value: 35.146491528618014
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_25
  value: 0.696661783288328
  stderr: 0.0009895397812117056
- name: bulk_gamma.elastic.lz_16.ratio_25
  value: 0.6670995020533226
  stderr: 0.0009722222812454267
- name: heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: 0.5749117068572078
  stderr: 0.0002484857498271832
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_25
  value: 0.07491170685720783
  stderr: 0.0002484857498271832
- name: peak_area_fraction.elastic.lz_16.ratio_25
  value: 0.13066272745234173
  stderr: 0.00013286004814790306
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: 0.9443822398575626
  stderr: 0.004086784988290706
- name: recollision_fraction.elastic.lz_16.ratio_25
  value: 0.08335208333333333
  stderr: 0.00009673770139077302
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
  value: -0.24578084977121986
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_25
  value: -0.4800298565400212
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: 0.7241385761356772
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_25
  value: -1.452349323707459
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: -0.06741722085648384
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_25
  value: 0.2067812790250728
  stderr: 1.0
- name: centre_gamma.elastic.lz_32.ratio_1
  value: 0.992727697908601
  stderr: 0.0018017061271690953
- name: bulk_gamma.elastic.lz_32.ratio_1
  value: 0.9907882226819811
  stderr: 0.0009412109898767833
- name: heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: 0.5011646964733416
  stderr: 0.0003302776466317709
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_1
  value: 0.0011646964733416088
  stderr: 0.0003302776466317709
- name: peak_area_fraction.elastic.lz_32.ratio_1
  value: 0.1144988042688374
  stderr: 0.00011388479761823438
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: 0.6833234206523984
  stderr: 0.0025293812761630276
- name: recollision_fraction.elastic.lz_32.ratio_1
  value: 0.08169010416666667
  stderr: 0.00005053801254309033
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
  value: -0.7634419569698832
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_1
  value: 0.2973880430324657
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: 0.21609948121361974
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_1
  value: -0.5287345577487802
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: -2.2306497375288665
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_1
  value: 0.5731480075609063
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_32.ratio_1
  value: 40.85189759635073
  stderr: 0.0
- name: centre_gamma.elastic.lz_32.ratio_25
  value: 0.9296315030849711
  stderr: 0.0017342110557667823
- name: bulk_gamma.elastic.lz_32.ratio_25
  value: 0.9034458935010578
  stderr: 0.0010957853824140385
- name: heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 0.5559195507259105
  stderr: 0.0002949751045869926
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_25
  value: 0.05591955072591048
  stderr: 0.0002949751045869926
- name: peak_area_fraction.elastic.lz_32.ratio_25
  value: 0.1481921588317123
  stderr: 0.0002639517382609421
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 0.8370254384022175
  stderr: 0.004378037571276468
- name: recollision_fraction.elastic.lz_32.ratio_25
  value: 0.08515411458333333
  stderr: 0.00008932830199185299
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
  value: -0.4449251808369505
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_25
  value: -0.24354619289362742
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: -0.25772780666957923
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_25
  value: -0.17539853074651648
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 1.7798960144174076
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_25
  value: -0.5931974644430442
  stderr: 1.0
- name: centre_gamma.elastic.lz_64.ratio_1
  value: 0.9991710079858341
  stderr: 0.0013370168718838309
- name: bulk_gamma.elastic.lz_64.ratio_1
  value: 0.9979690717053439
  stderr: 0.0005183413413454896
- name: heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: 0.5000236785238875
  stderr: 0.0003732289788955149
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_1
  value: 0.0000236785238875159
  stderr: 0.0003732289788955149
- name: peak_area_fraction.elastic.lz_64.ratio_1
  value: 0.11534479319689271
  stderr: 0.00011231822164240813
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: 0.6644387247150534
  stderr: 0.0030781658413495485
- name: recollision_fraction.elastic.lz_64.ratio_1
  value: 0.08370260416666667
  stderr: 0.00005545525885751237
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
  value: -1.185943819621805
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_1
  value: -1.0648986505787092
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: 0.11430060538678868
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_1
  value: 1.1190816798965941
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: -2.3348463221415816
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_1
  value: 0.5799087132198861
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_64.ratio_1
  value: 53.066788753548764
  stderr: 0.0
- name: centre_gamma.elastic.lz_64.ratio_25
  value: 0.9943554404733933
  stderr: 0.0014333175530731094
- name: bulk_gamma.elastic.lz_64.ratio_25
  value: 0.9854172594375895
  stderr: 0.0005680386594661563
- name: heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: 0.5310817921036041
  stderr: 0.0005399856394149887
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_25
  value: 0.031081792103604067
  stderr: 0.0005399856394149887
- name: peak_area_fraction.elastic.lz_64.ratio_25
  value: 0.16059464565800524
  stderr: 0.00015311006237949776
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: 0.7126467074766499
  stderr: 0.0032642591004316264
- name: recollision_fraction.elastic.lz_64.ratio_25
  value: 0.08600848958333333
  stderr: 0.000045127902642742774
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
  value: -0.5045050967397117
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_25
  value: -2.774431966637017
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: -1.8027493560621388
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_25
  value: -0.2772717408549526
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: -0.95472276246083
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_25
  value: -1.233858724211088
  stderr: 1.0
- name: centre_gamma.elastic.lz_128.ratio_1
  value: 1.0018192577513683
  stderr: 0.001132770875868719
- name: bulk_gamma.elastic.lz_128.ratio_1
  value: 0.9998689915358236
  stderr: 0.0003502370501127552
- name: heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: 0.5000387703679565
  stderr: 0.0005904349667145015
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_1
  value: 0.00003877036795651989
  stderr: 0.0005904349667145015
- name: peak_area_fraction.elastic.lz_128.ratio_1
  value: 0.11553703650524023
  stderr: 0.00012452394354634856
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: 0.656138280297106
  stderr: 0.003588239978447164
- name: recollision_fraction.elastic.lz_128.ratio_1
  value: 0.08479618489583333
  stderr: 0.000032822213722847185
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
  value: -0.612011513216388
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_1
  value: 0.6130255515089872
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: 0.10318559267580085
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_1
  value: 0.20756002494210835
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: -1.0765126029065872
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_1
  value: -1.1906313615581994
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_128.ratio_1
  value: 46.74386523319946
  stderr: 0.0
- name: centre_gamma.elastic.lz_128.ratio_25
  value: 0.9978054615394923
  stderr: 0.0017611873961499618
- name: bulk_gamma.elastic.lz_128.ratio_25
  value: 0.9973713422441585
  stderr: 0.000435989727903032
- name: heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: 0.5140104553608377
  stderr: 0.0006802432203324814
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_25
  value: 0.01401045536083767
  stderr: 0.0006802432203324814
- name: peak_area_fraction.elastic.lz_128.ratio_25
  value: 0.16793681493369822
  stderr: 0.00034368589771051843
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: 0.6757393745483935
  stderr: 0.00284688628158156
- name: recollision_fraction.elastic.lz_128.ratio_25
  value: 0.08615078125
  stderr: 0.0000318370808630745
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
  value: 0.18013531379964606
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_25
  value: 0.5629635162594651
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: -1.070923694903499
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_25
  value: 0.30095512680762465
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: 1.0623926717500387
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_25
  value: 0.6090897533183106
  stderr: 1.0
- name: centre_gamma_spread.elastic.lz_16.ratio_25_minus_ratio_1
  value: -0.2756188343782864
  stderr: 0.0018395067343007325
- name: centre_gamma_spread.elastic.lz_32.ratio_25_minus_ratio_1
  value: -0.06309619482362994
  stderr: 0.0025007264853682816
- name: centre_gamma_spread.elastic.lz_64.ratio_25_minus_ratio_1
  value: -0.004815567512440833
  stderr: 0.001960105436870555
- name: centre_gamma_spread.elastic.lz_128.ratio_25_minus_ratio_1
  value: -0.00401379621187592
  stderr: 0.002094027435726158
- name: spread_fit.elastic.points
  value: 4.0
  stderr: 0.0
- name: spread_fit.elastic.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.elastic.limit
  value: 0.0038478376588801794
  stderr: 0.0021451013878423675
- name: spread_fit.elastic.amplitude
  value: -104.24533286451629
  stderr: 21.974310186070056
- name: spread_fit.elastic.exponent
  value: 2.135537296861799
  stderr: 0.07779496875778454
- name: spread_fit.elastic.chi2
  value: 15.323527110988625
  stderr: 0.0
- name: spread_fit.elastic.dof
  value: 1.0
  stderr: 0.0
- name: spread_fit.elastic.p_value
  value: 0.00009058133916516387
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.limit
  value: 1.0029170385511927
  stderr: 0.0017617812977723413
- name: centre_gamma_fit.elastic.ratio_1.amplitude
  value: -2.3147716131389844
  stderr: 2.16953410528801
- name: centre_gamma_fit.elastic.ratio_1.exponent
  value: 1.560113893082022
  stderr: 0.35092249684285315
- name: centre_gamma_fit.elastic.ratio_1.chi2
  value: 0.04723331451945334
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.p_value
  value: 0.8279494121303557
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.limit
  value: 1.0073635663605578
  stderr: 0.0017623097827895182
- name: centre_gamma_fit.elastic.ratio_25.amplitude
  value: -91.60023811919346
  stderr: 12.022705119978973
- name: centre_gamma_fit.elastic.ratio_25.exponent
  value: 2.0508085113242247
  stderr: 0.048838312854411606
- name: centre_gamma_fit.elastic.ratio_25.chi2
  value: 23.790796129348134
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.p_value
  value: 1.0739476739142412e-6
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_32.ratio_1
  value: 1.0013808472539147
  stderr: 0.0013657748496707961
- name: bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: 1.000309243546543
  stderr: 0.0009717399890375889
- name: heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: 0.4999448918926884
  stderr: 0.00027071783868142706
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_32.ratio_1
  value: -0.00005510810731157445
  stderr: 0.00027071783868142706
- name: peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.10558487459636956
  stderr: 0.00008581397689605519
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: 0.6536557708265555
  stderr: 0.0034351983376655418
- name: recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.08284427083333333
  stderr: 0.00006242114817578522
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
  value: 0.07818563550050862
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: -0.6936383045159369
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: -0.5966349881024086
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: 1.7152524632569526
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: 0.07723711747816035
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: -0.8277573339555645
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_32.ratio_1
  value: 3.8202697321667833
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_128.ratio_1
  value: 1.000293476320749
  stderr: 0.0013380327672960508
- name: bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: 0.9997970045226984
  stderr: 0.0004642564026195632
- name: heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: 0.5002922877172715
  stderr: 0.0005247182714251648
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_128.ratio_1
  value: 0.00029228771727152214
  stderr: 0.0005247182714251648
- name: peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.10352922483247656
  stderr: 0.00012056524441235988
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: 0.6568747273701747
  stderr: 0.004250694736298741
- name: recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.0850975390625
  stderr: 0.000028550005236900648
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
  value: 1.0278278943155912
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: 1.0709985728440021
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: 0.6460261331875664
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.8067340532915607
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: 0.03780696517849239
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.42539674499558394
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_128.ratio_1
  value: 3.98716476703262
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
  value: 1.0584486583655457
  stderr: 0.008473899071292888
- name: bulk_gamma.lx_24.lz_128.ratio_1
  value: 1.22839988597568
  stderr: 0.007140898736602233
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: 0.5726956154216526
  stderr: 0.0003338741567625018
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_1
  value: 0.07269561542165259
  stderr: 0.0003338741567625018
- name: peak_area_fraction.lx_24.lz_128.ratio_1
  value: 0.3141255933733383
  stderr: 0.001690070515810965
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: 0.9992392987384214
  stderr: 0.008695864658930602
- name: recollision_fraction.lx_24.lz_128.ratio_1
  value: 0.14698065104166666
  stderr: 0.00014095401823188545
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
  value: 1.7103544227100225
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_1
  value: 0.5014051869391324
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: 0.29316158775151013
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_1
  value: 0.23860190722316188
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: -1.5101144003757516
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_1
  value: 0.13448970298850876
  stderr: 1.0
- name: equipartition_max_abs_z.lx_24.lz_128.ratio_1
  value: 43.20334240511279
  stderr: 0.0
- name: centre_gamma.lx_24.lz_128.ratio_25
  value: 0.9845518148484602
  stderr: 0.013142065405587494
- name: bulk_gamma.lx_24.lz_128.ratio_25
  value: 1.1377479737174157
  stderr: 0.01019890150213971
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: 0.5842483542819159
  stderr: 0.0002883468207092972
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_25
  value: 0.0842483542819159
  stderr: 0.0002883468207092972
- name: peak_area_fraction.lx_24.lz_128.ratio_25
  value: 0.17720685172779752
  stderr: 0.002173408498020349
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: 0.9547654381748144
  stderr: 0.009195973558638208
- name: recollision_fraction.lx_24.lz_128.ratio_25
  value: 0.14461080729166667
  stderr: 0.00025761625238068423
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
  value: 0.7935473018625873
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_25
  value: 0.9284317758621837
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: 0.38639081391805885
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_25
  value: -0.07032383651007869
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: 1.174945614538526
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_25
  value: 0.5109338205267764
  stderr: 1.0
- name: centre_gamma_spread.lx_24.lz_128.ratio_25_minus_ratio_1
  value: -0.07389684351708548
  stderr: 0.015637162421462472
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
  value: 1.003388365220151
  stderr: 0.005184271209656545
- name: bulk_gamma.lx_96.lz_128.ratio_1
  value: 1.0888331629183359
  stderr: 0.0023985958322007912
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: 0.5574831411521006
  stderr: 0.0002653229776739792
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_1
  value: 0.057483141152100625
  stderr: 0.0002653229776739792
- name: peak_area_fraction.lx_96.lz_128.ratio_1
  value: 0.3540671903043569
  stderr: 0.001086775637910667
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: 29.031724696315408
  stderr: 0.629794847973569
- name: recollision_fraction.lx_96.lz_128.ratio_1
  value: 0.15664649088541666
  stderr: 0.0001736489266242925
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
  value: -0.10213388767577801
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_1
  value: -1.5829211328288233
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: 1.5691413310436784
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_1
  value: 1.4838214040869369
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: -1.57905079098667
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_1
  value: -1.7028121211929848
  stderr: 1.0
- name: equipartition_max_abs_z.lx_96.lz_128.ratio_1
  value: 65.2237647193757
  stderr: 0.0
- name: centre_gamma.lx_96.lz_128.ratio_25
  value: 0.9855140045337363
  stderr: 0.0049425776156999555
- name: bulk_gamma.lx_96.lz_128.ratio_25
  value: 1.0258833387737114
  stderr: 0.0043223602525610414
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: 0.5708675298509528
  stderr: 0.0002958130521505497
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_25
  value: 0.07086752985095279
  stderr: 0.0002958130521505497
- name: peak_area_fraction.lx_96.lz_128.ratio_25
  value: 0.2379457673749895
  stderr: 0.0015716753818987804
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: 43.770758451903234
  stderr: 1.044361506422212
- name: recollision_fraction.lx_96.lz_128.ratio_25
  value: 0.14832173828125
  stderr: 0.00019868125811165255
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
  value: 1.680763860771308
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_25
  value: 0.9823682387870293
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: 1.5106341628582136
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_25
  value: 0.14062096513080577
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: -0.9968796298849983
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_25
  value: -2.174295227679667
  stderr: 1.0
- name: centre_gamma_spread.lx_96.lz_128.ratio_25_minus_ratio_1
  value: -0.01787436068641468
  stderr: 0.00716280262624149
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
  value: 0.9090126962952452
  stderr: 0.0009025071552065068
- name: bulk_gamma.maxwell.lz_32.ratio_1
  value: 0.9218728588024901
  stderr: 0.0006962286964256412
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: 0.5245640475843348
  stderr: 0.00019987723467917515
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_1
  value: 0.024564047584334836
  stderr: 0.00019987723467917515
- name: peak_area_fraction.maxwell.lz_32.ratio_1
  value: 0.12565008976882844
  stderr: 0.00008476481346407582
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: 0.876184854588726
  stderr: 0.004624410346600397
- name: recollision_fraction.maxwell.lz_32.ratio_1
  value: 0.08873119791666667
  stderr: 0.00005902967164037004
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
  value: -0.34526927074492725
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_1
  value: -0.07733177467969983
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: -1.2567647664089299
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_1
  value: 0.6236994520362962
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: 1.8416152621341977
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_1
  value: 2.232394230019885
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_32.ratio_1
  value: 83.01597021076346
  stderr: 0.0
- name: centre_gamma.maxwell.lz_32.ratio_25
  value: 0.7897862795417434
  stderr: 0.0011186486141248186
- name: bulk_gamma.maxwell.lz_32.ratio_25
  value: 0.756111250392785
  stderr: 0.0005669042045058245
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: 0.567125034548649
  stderr: 0.00024979734643492356
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_25
  value: 0.06712503454864904
  stderr: 0.00024979734643492356
- name: peak_area_fraction.maxwell.lz_32.ratio_25
  value: 0.11821685682573108
  stderr: 0.00015958664117653117
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: 1.1696707910135242
  stderr: 0.004733136503779584
- name: recollision_fraction.maxwell.lz_32.ratio_25
  value: 0.09027067708333333
  stderr: 0.00006773408564753011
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
  value: -1.4793926725924713
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_25
  value: -2.768624865035414
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: -0.6124127281581035
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_25
  value: -0.5566482723793343
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: 1.5258043240921575
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_25
  value: -0.7679506267725069
  stderr: 1.0
- name: centre_gamma.maxwell.lz_128.ratio_1
  value: 0.945656285484862
  stderr: 0.004608881817195416
- name: bulk_gamma.maxwell.lz_128.ratio_1
  value: 1.080114556317685
  stderr: 0.0027172642025029797
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: 0.5601699070183852
  stderr: 0.00024575867126254165
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_1
  value: 0.060169907018385205
  stderr: 0.00024575867126254165
- name: peak_area_fraction.maxwell.lz_128.ratio_1
  value: 0.36687746280604827
  stderr: 0.0017655229403177306
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: 5.640086247338593
  stderr: 0.1392596069453779
- name: recollision_fraction.maxwell.lz_128.ratio_1
  value: 0.15191829427083334
  stderr: 0.00010821804632667864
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
  value: 0.009583301613110965
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_1
  value: 0.5047730714135326
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: 1.0102303020734635
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_1
  value: 0.023390369513927447
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: 0.42608416418247336
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_1
  value: 1.0301964511420518
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_128.ratio_1
  value: 48.29866020440161
  stderr: 0.0
- name: centre_gamma.maxwell.lz_128.ratio_25
  value: 0.938549525592979
  stderr: 0.008442331008835232
- name: bulk_gamma.maxwell.lz_128.ratio_25
  value: 1.054019266423687
  stderr: 0.005954662591042406
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: 0.5764729667194173
  stderr: 0.00032214611972672543
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_25
  value: 0.07647296671941728
  stderr: 0.00032214611972672543
- name: peak_area_fraction.maxwell.lz_128.ratio_25
  value: 0.21017431964020516
  stderr: 0.001734753221741541
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: 7.204886381685218
  stderr: 0.11383756452062394
- name: recollision_fraction.maxwell.lz_128.ratio_25
  value: 0.1427323828125
  stderr: 0.00011824939708333481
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
  value: 0.12802563137738715
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_25
  value: -0.30689104085688246
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: -0.25061321412471765
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_25
  value: -1.76145008693003
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: -0.23675934174679433
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_25
  value: -0.31591031034851685
  stderr: 1.0
- name: centre_gamma_spread.maxwell.lz_32.ratio_25_minus_ratio_1
  value: -0.11922641675350176
  stderr: 0.0014373217757629357
- name: centre_gamma_spread.maxwell.lz_128.ratio_25_minus_ratio_1
  value: -0.00710675989188303
  stderr: 0.009618458528663281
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
