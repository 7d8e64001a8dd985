target: fig2
quality: paper
seed: 1671822419075102769
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 16
scene: paper/scenes/fig2.yaml
overrides:
- seed=1671822419075102769
geometry:
  bins: 64.0
  energy_ratios:
  - 1.0
  - 5.0
  - 25.0
  lx: 48.0
  lz: 64.0
statistics:
- name: bulk_gamma.gaussian.ratio_1
  value: 0.9204974479957398
  stderr: 0.001029872246572798
  headline: true
- name: centre_gamma.gaussian.ratio_1
  value: 0.8790891044975735
  stderr: 0.002357009844801019
  headline: true
- name: pooled_central_gamma.gaussian.ratio_1
  value: 0.9670438526693319
  stderr: 0.0011690982657291567
- name: stationarity_z.bulk_gamma.gaussian.ratio_1
  value: 1.8116036289973985
  stderr: 1.0
- name: stationarity_z.centre_gamma.gaussian.ratio_1
  value: 0.9549176899355613
  stderr: 1.0
- name: stationarity_z.wall_gamma.gaussian.ratio_1
  value: 0.9540926640892085
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.gaussian.ratio_1
  value: 0.31959219984816106
  stderr: 1.0
- name: emission_energy_over_heating.a.gaussian.ratio_1
  value: 2.002474072176636
  stderr: 0.0026300965232164283
- name: wall_power.a.gaussian.ratio_1
  value: 1.6556389657067232
  stderr: 0.005003609040641707
- name: emission_energy_over_heating.b.gaussian.ratio_1
  value: 2.0078715914107055
  stderr: 0.00955765707091655
- name: wall_power.b.gaussian.ratio_1
  value: 0.3413967061557485
  stderr: 0.0033896522016562216
- name: emission_energy_over_heating_exact.gaussian.ratio_1
  value: 2.0
  stderr: 0.0
- name: wall_gamma.gaussian.ratio_1
  value: 0.9328195762270871
  stderr: 0.005200462645076775
  headline: true
- name: bulk_dome.gaussian.ratio_1
  value: -0.04949965497869735
  stderr: 0.0020456478714996696
- name: wall_to_bulk_change.gaussian.ratio_1
  value: -0.012322128231347262
  stderr: 0.005520390622637768
- name: bulk_dome_over_wall_change.gaussian.ratio_1
  value: 4.017135193640589
  stderr: 1.890073816261678
- name: wall_nearer_heating_ratio_than_bulk.gaussian.ratio_1
  value: 0.012322128231347262
  stderr: 0.005520390622637768
- name: wall_density_ratio.gaussian.ratio_1
  value: 2.3535437630853258
  stderr: 0.011034457760765205
- name: centre_density_ratio.gaussian.ratio_1
  value: 0.6589192255832657
  stderr: 0.0030005647986218126
  headline: true
- name: bulk_gamma.gaussian.ratio_5
  value: 0.8701822263535535
  stderr: 0.001874764510643894
  headline: true
- name: centre_gamma.gaussian.ratio_5
  value: 0.8533131077820658
  stderr: 0.0028853340350028034
  headline: true
- name: pooled_central_gamma.gaussian.ratio_5
  value: 0.9002249430380368
  stderr: 0.0021244193059935398
- name: stationarity_z.bulk_gamma.gaussian.ratio_5
  value: 0.9673957723759756
  stderr: 1.0
- name: stationarity_z.centre_gamma.gaussian.ratio_5
  value: 1.939131232119592
  stderr: 1.0
- name: stationarity_z.wall_gamma.gaussian.ratio_5
  value: 1.0301204460538833
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.gaussian.ratio_5
  value: -1.1122486074795157
  stderr: 1.0
- name: emission_energy_over_heating.a.gaussian.ratio_5
  value: 1.99712478163023
  stderr: 0.003495905257619305
- name: wall_power.a.gaussian.ratio_5
  value: 1.359767983387124
  stderr: 0.010192807383662942
- name: emission_energy_over_heating.b.gaussian.ratio_5
  value: 2.0093067961670505
  stderr: 0.008927685945130093
- name: wall_power.b.gaussian.ratio_5
  value: 3.3805266762321056
  stderr: 0.033614437719992875
- name: emission_energy_over_heating_exact.gaussian.ratio_5
  value: 2.0
  stderr: 0.0
- name: wall_gamma.gaussian.ratio_5
  value: 0.3256640878616329
  stderr: 0.0012924636569504875
  headline: true
- name: bulk_dome.gaussian.ratio_5
  value: -0.012815119036874378
  stderr: 0.0018296910087863669
- name: wall_to_bulk_change.gaussian.ratio_5
  value: 0.5445181384919205
  stderr: 0.002245533902491497
- name: bulk_dome_over_wall_change.gaussian.ratio_5
  value: -0.023534788156675018
  stderr: 0.003382960420084333
- name: wall_nearer_heating_ratio_than_bulk.gaussian.ratio_5
  value: 0.5445181384919207
  stderr: 0.0022455339024914124
- name: wall_density_ratio.gaussian.ratio_5
  value: 3.8850091664331683
  stderr: 0.03356676686178428
- name: centre_density_ratio.gaussian.ratio_5
  value: 0.6502661072751772
  stderr: 0.004853377459506648
  headline: true
- name: bulk_gamma.gaussian.ratio_25
  value: 0.8199169584765024
  stderr: 0.0012757128822772851
  headline: true
- name: centre_gamma.gaussian.ratio_25
  value: 0.82452948707988
  stderr: 0.0017641065609651666
  headline: true
- name: pooled_central_gamma.gaussian.ratio_25
  value: 0.8312764905983709
  stderr: 0.0012420645270094937
- name: stationarity_z.bulk_gamma.gaussian.ratio_25
  value: 0.03979497039984531
  stderr: 1.0
- name: stationarity_z.centre_gamma.gaussian.ratio_25
  value: 0.29305467549390085
  stderr: 1.0
- name: stationarity_z.wall_gamma.gaussian.ratio_25
  value: -0.22919605885113156
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.gaussian.ratio_25
  value: -0.017727530261288475
  stderr: 1.0
- name: emission_energy_over_heating.a.gaussian.ratio_25
  value: 2.0033482165915806
  stderr: 0.002529078473319529
- name: wall_power.a.gaussian.ratio_25
  value: -8.683837918532003
  stderr: 0.08147286328603144
- name: emission_energy_over_heating.b.gaussian.ratio_25
  value: 1.9966211710238562
  stderr: 0.006461763545665791
- name: wall_power.b.gaussian.ratio_25
  value: 42.26663641012918
  stderr: 0.24874528688768213
- name: emission_energy_over_heating_exact.gaussian.ratio_25
  value: 2.0
  stderr: 0.0
- name: wall_gamma.gaussian.ratio_25
  value: 0.12370017241937714
  stderr: 0.0007100988422676125
  headline: true
- name: bulk_dome.gaussian.ratio_25
  value: 0.01119469457788913
  stderr: 0.002150749251272563
- name: wall_to_bulk_change.gaussian.ratio_25
  value: 0.6962167860571252
  stderr: 0.001651732935282476
- name: bulk_dome_over_wall_change.gaussian.ratio_25
  value: 0.01607932299548232
  stderr: 0.0030999919852028614
- name: wall_nearer_heating_ratio_than_bulk.gaussian.ratio_25
  value: 0.6962167860571252
  stderr: 0.0016517329352824278
- name: wall_density_ratio.gaussian.ratio_25
  value: 5.488369974498938
  stderr: 0.03096763362198374
- name: centre_density_ratio.gaussian.ratio_25
  value: 0.6630761659908152
  stderr: 0.004750221074601505
  headline: true
- name: bulk_gamma_spread.gaussian.ratio_5_minus_ratio_1
  value: -0.05031522164218638
  stderr: 0.0021390135143637455
- name: bulk_gamma_spread.gaussian.ratio_25_minus_ratio_5
  value: -0.0502652678770511
  stderr: 0.0022676387120478558
- name: gamma_z.gaussian.ratio_1.bin_0
  value: 0.9411931473231608
  stderr: 0.00739132100894471
- name: density_ratio_z.gaussian.ratio_1.bin_0
  value: 2.3718233722707884
  stderr: 0.04157627123476976
- name: gamma_z.gaussian.ratio_1.bin_1
  value: 0.9299695272023856
  stderr: 0.004852952784994022
- name: density_ratio_z.gaussian.ratio_1.bin_1
  value: 2.3285492841722215
  stderr: 0.03331360714542767
- name: gamma_z.gaussian.ratio_1.bin_2
  value: 0.9302836824349201
  stderr: 0.005178780124397086
- name: density_ratio_z.gaussian.ratio_1.bin_2
  value: 2.223666759999253
  stderr: 0.03153809486769128
- name: gamma_z.gaussian.ratio_1.bin_3
  value: 0.9321098679551711
  stderr: 0.006415537101097895
- name: density_ratio_z.gaussian.ratio_1.bin_3
  value: 2.1217814996080944
  stderr: 0.04013896053379581
- name: gamma_z.gaussian.ratio_1.bin_4
  value: 0.9430209645585372
  stderr: 0.005148500186668624
- name: density_ratio_z.gaussian.ratio_1.bin_4
  value: 2.026619236101378
  stderr: 0.0314744764854752
- name: gamma_z.gaussian.ratio_1.bin_5
  value: 0.9391859454882756
  stderr: 0.004321449157959824
- name: density_ratio_z.gaussian.ratio_1.bin_5
  value: 1.9493861615685253
  stderr: 0.03302218408940838
- name: gamma_z.gaussian.ratio_1.bin_6
  value: 0.9406182254635638
  stderr: 0.005102199041077346
- name: density_ratio_z.gaussian.ratio_1.bin_6
  value: 1.877020715549124
  stderr: 0.030440270086256698
- name: gamma_z.gaussian.ratio_1.bin_7
  value: 0.9384861563783011
  stderr: 0.005033278792723301
- name: density_ratio_z.gaussian.ratio_1.bin_7
  value: 1.7984996368613542
  stderr: 0.027040309540170743
- name: gamma_z.gaussian.ratio_1.bin_8
  value: 0.9398501229915097
  stderr: 0.0038361708796808697
- name: density_ratio_z.gaussian.ratio_1.bin_8
  value: 1.729936781128211
  stderr: 0.02768084335214224
- name: gamma_z.gaussian.ratio_1.bin_9
  value: 0.9438564107499859
  stderr: 0.004270358338300946
- name: density_ratio_z.gaussian.ratio_1.bin_9
  value: 1.6574974895694319
  stderr: 0.02553009927575098
- name: gamma_z.gaussian.ratio_1.bin_10
  value: 0.947772438090408
  stderr: 0.0024258676384183676
- name: density_ratio_z.gaussian.ratio_1.bin_10
  value: 1.579178192308947
  stderr: 0.025079473709275647
- name: gamma_z.gaussian.ratio_1.bin_11
  value: 0.9530821445265297
  stderr: 0.004668078903212199
- name: density_ratio_z.gaussian.ratio_1.bin_11
  value: 1.5057803581586116
  stderr: 0.021717049710205903
- name: gamma_z.gaussian.ratio_1.bin_12
  value: 0.9528405632521937
  stderr: 0.004189667931383567
- name: density_ratio_z.gaussian.ratio_1.bin_12
  value: 1.431025451812157
  stderr: 0.021393662171212916
- name: gamma_z.gaussian.ratio_1.bin_13
  value: 0.951463646148669
  stderr: 0.004329638216406468
- name: density_ratio_z.gaussian.ratio_1.bin_13
  value: 1.376863132554228
  stderr: 0.02086739421671349
- name: gamma_z.gaussian.ratio_1.bin_14
  value: 0.9528752225428493
  stderr: 0.0032934209595852373
- name: density_ratio_z.gaussian.ratio_1.bin_14
  value: 1.3027104362637116
  stderr: 0.015836801897164444
- name: gamma_z.gaussian.ratio_1.bin_15
  value: 0.9566781315337681
  stderr: 0.004497855076056871
- name: density_ratio_z.gaussian.ratio_1.bin_15
  value: 1.2353020947945943
  stderr: 0.015848589350797967
- name: gamma_z.gaussian.ratio_1.bin_16
  value: 0.9579513160001264
  stderr: 0.005111596747360536
- name: density_ratio_z.gaussian.ratio_1.bin_16
  value: 1.1730607082042666
  stderr: 0.013180531417877847
- name: gamma_z.gaussian.ratio_1.bin_17
  value: 0.9559837875440549
  stderr: 0.004929131208660467
- name: density_ratio_z.gaussian.ratio_1.bin_17
  value: 1.114031598288181
  stderr: 0.012022915415640208
- name: gamma_z.gaussian.ratio_1.bin_18
  value: 0.9536126456739615
  stderr: 0.0032465583727074106
- name: density_ratio_z.gaussian.ratio_1.bin_18
  value: 1.0535344613852606
  stderr: 0.011075787665477304
- name: gamma_z.gaussian.ratio_1.bin_19
  value: 0.9472249062455091
  stderr: 0.004999408015516577
- name: density_ratio_z.gaussian.ratio_1.bin_19
  value: 1.0114263220679707
  stderr: 0.0116274844914813
- name: gamma_z.gaussian.ratio_1.bin_20
  value: 0.9421933125682761
  stderr: 0.004634229167847595
- name: density_ratio_z.gaussian.ratio_1.bin_20
  value: 0.9557906505353095
  stderr: 0.009551971135952832
- name: gamma_z.gaussian.ratio_1.bin_21
  value: 0.9378953372356225
  stderr: 0.004853707764027452
- name: density_ratio_z.gaussian.ratio_1.bin_21
  value: 0.9107287179856236
  stderr: 0.008642868158469392
- name: gamma_z.gaussian.ratio_1.bin_22
  value: 0.9377358909294841
  stderr: 0.0031833092543414178
- name: density_ratio_z.gaussian.ratio_1.bin_22
  value: 0.8603614905738445
  stderr: 0.008446472135688759
- name: gamma_z.gaussian.ratio_1.bin_23
  value: 0.934483072370285
  stderr: 0.003304753851138224
- name: density_ratio_z.gaussian.ratio_1.bin_23
  value: 0.8226305274744977
  stderr: 0.007177011544882714
- name: gamma_z.gaussian.ratio_1.bin_24
  value: 0.9219086546948806
  stderr: 0.003320790549953318
- name: density_ratio_z.gaussian.ratio_1.bin_24
  value: 0.7899817908014669
  stderr: 0.006902340781778784
- name: gamma_z.gaussian.ratio_1.bin_25
  value: 0.9109766880766145
  stderr: 0.002975296210394989
- name: density_ratio_z.gaussian.ratio_1.bin_25
  value: 0.7597532420552621
  stderr: 0.005896589466582511
- name: gamma_z.gaussian.ratio_1.bin_26
  value: 0.9044381890932184
  stderr: 0.004102295762645424
- name: density_ratio_z.gaussian.ratio_1.bin_26
  value: 0.7346809303860743
  stderr: 0.00690055879179182
- name: gamma_z.gaussian.ratio_1.bin_27
  value: 0.8973873368704487
  stderr: 0.0035286901403680532
- name: density_ratio_z.gaussian.ratio_1.bin_27
  value: 0.7068810529012625
  stderr: 0.004845964170290833
- name: gamma_z.gaussian.ratio_1.bin_28
  value: 0.8907743263530362
  stderr: 0.004343212471761239
- name: density_ratio_z.gaussian.ratio_1.bin_28
  value: 0.6829844802551864
  stderr: 0.0041479738792665425
- name: gamma_z.gaussian.ratio_1.bin_29
  value: 0.8889026378877486
  stderr: 0.004271422505767658
- name: density_ratio_z.gaussian.ratio_1.bin_29
  value: 0.6669753099816917
  stderr: 0.004330125772591255
- name: gamma_z.gaussian.ratio_1.bin_30
  value: 0.8833979681269268
  stderr: 0.003850216686739784
- name: density_ratio_z.gaussian.ratio_1.bin_30
  value: 0.6591771886906861
  stderr: 0.004659688714802832
- name: gamma_z.gaussian.ratio_1.bin_31
  value: 0.8771523913237027
  stderr: 0.0023838103522557533
- name: density_ratio_z.gaussian.ratio_1.bin_31
  value: 0.6576401396244976
  stderr: 0.003485677477053828
- name: gamma_z.gaussian.ratio_1.bin_32
  value: 0.8770508578403083
  stderr: 0.0033249222959842303
- name: density_ratio_z.gaussian.ratio_1.bin_32
  value: 0.6601978293015901
  stderr: 0.003455785296024898
- name: gamma_z.gaussian.ratio_1.bin_33
  value: 0.878755200699356
  stderr: 0.003033766418923503
- name: density_ratio_z.gaussian.ratio_1.bin_33
  value: 0.6610528717267563
  stderr: 0.003258067142477425
- name: gamma_z.gaussian.ratio_1.bin_34
  value: 0.8840411520598093
  stderr: 0.002889419275576283
- name: density_ratio_z.gaussian.ratio_1.bin_34
  value: 0.6666514412068261
  stderr: 0.003957284387895141
- name: gamma_z.gaussian.ratio_1.bin_35
  value: 0.8899256740538484
  stderr: 0.003960964387682618
- name: density_ratio_z.gaussian.ratio_1.bin_35
  value: 0.6798691135173948
  stderr: 0.004402143777260292
- name: gamma_z.gaussian.ratio_1.bin_36
  value: 0.8943005593206315
  stderr: 0.004138452542344461
- name: density_ratio_z.gaussian.ratio_1.bin_36
  value: 0.702064979814765
  stderr: 0.006551630521357179
- name: gamma_z.gaussian.ratio_1.bin_37
  value: 0.9061954001171045
  stderr: 0.002589698973431696
- name: density_ratio_z.gaussian.ratio_1.bin_37
  value: 0.7192824621366054
  stderr: 0.005976855405291995
- name: gamma_z.gaussian.ratio_1.bin_38
  value: 0.9079086921960741
  stderr: 0.0033307848039610117
- name: density_ratio_z.gaussian.ratio_1.bin_38
  value: 0.7472193770197862
  stderr: 0.006318508127872611
- name: gamma_z.gaussian.ratio_1.bin_39
  value: 0.9188461993885509
  stderr: 0.003399407234489262
- name: density_ratio_z.gaussian.ratio_1.bin_39
  value: 0.7738515032132658
  stderr: 0.007739975719481264
- name: gamma_z.gaussian.ratio_1.bin_40
  value: 0.9306386026345579
  stderr: 0.003471556524561771
- name: density_ratio_z.gaussian.ratio_1.bin_40
  value: 0.8024690682843723
  stderr: 0.008857376308296437
- name: gamma_z.gaussian.ratio_1.bin_41
  value: 0.9322119354701953
  stderr: 0.003994591835752666
- name: density_ratio_z.gaussian.ratio_1.bin_41
  value: 0.8382807339366687
  stderr: 0.008640600373656809
- name: gamma_z.gaussian.ratio_1.bin_42
  value: 0.9414945309094056
  stderr: 0.003974024097784209
- name: density_ratio_z.gaussian.ratio_1.bin_42
  value: 0.8792473844879628
  stderr: 0.00846038987129108
- name: gamma_z.gaussian.ratio_1.bin_43
  value: 0.9468450151252122
  stderr: 0.003948973030394209
- name: density_ratio_z.gaussian.ratio_1.bin_43
  value: 0.9300089799906083
  stderr: 0.010987983511956657
- name: gamma_z.gaussian.ratio_1.bin_44
  value: 0.9503155458234324
  stderr: 0.00505638694456864
- name: density_ratio_z.gaussian.ratio_1.bin_44
  value: 0.9834214304708284
  stderr: 0.012013122271186767
- name: gamma_z.gaussian.ratio_1.bin_45
  value: 0.9523616053632863
  stderr: 0.0028193528061508976
- name: density_ratio_z.gaussian.ratio_1.bin_45
  value: 1.0356090611265911
  stderr: 0.012047497316515422
- name: gamma_z.gaussian.ratio_1.bin_46
  value: 0.9490031964794183
  stderr: 0.004850872085446033
- name: density_ratio_z.gaussian.ratio_1.bin_46
  value: 1.0992578423778556
  stderr: 0.016367539203272524
- name: gamma_z.gaussian.ratio_1.bin_47
  value: 0.9540057073885877
  stderr: 0.0037267738011006156
- name: density_ratio_z.gaussian.ratio_1.bin_47
  value: 1.1383389148652518
  stderr: 0.018004474955809115
- name: gamma_z.gaussian.ratio_1.bin_48
  value: 0.9495155937035662
  stderr: 0.005028147138174732
- name: density_ratio_z.gaussian.ratio_1.bin_48
  value: 1.2045282765648362
  stderr: 0.017724278293769883
- name: gamma_z.gaussian.ratio_1.bin_49
  value: 0.9497167664197661
  stderr: 0.003650004915496974
- name: density_ratio_z.gaussian.ratio_1.bin_49
  value: 1.262745845249198
  stderr: 0.016079686418225055
- name: gamma_z.gaussian.ratio_1.bin_50
  value: 0.9482965150218571
  stderr: 0.0038753451031815285
- name: density_ratio_z.gaussian.ratio_1.bin_50
  value: 1.3288465481054765
  stderr: 0.01798881946205763
- name: gamma_z.gaussian.ratio_1.bin_51
  value: 0.9495819833473198
  stderr: 0.004470974109095508
- name: density_ratio_z.gaussian.ratio_1.bin_51
  value: 1.3969850451869466
  stderr: 0.020488594070503813
- name: gamma_z.gaussian.ratio_1.bin_52
  value: 0.9568000310244653
  stderr: 0.004363601765258654
- name: density_ratio_z.gaussian.ratio_1.bin_52
  value: 1.4700414869561764
  stderr: 0.01846980502492056
- name: gamma_z.gaussian.ratio_1.bin_53
  value: 0.9454184211628692
  stderr: 0.004906251804717905
- name: density_ratio_z.gaussian.ratio_1.bin_53
  value: 1.5427263297292537
  stderr: 0.018274991624680628
- name: gamma_z.gaussian.ratio_1.bin_54
  value: 0.9452699063291301
  stderr: 0.006608800876346787
- name: density_ratio_z.gaussian.ratio_1.bin_54
  value: 1.6115134313950938
  stderr: 0.017219738772765218
- name: gamma_z.gaussian.ratio_1.bin_55
  value: 0.9452410911487217
  stderr: 0.006478588622480756
- name: density_ratio_z.gaussian.ratio_1.bin_55
  value: 1.6816145093795494
  stderr: 0.019031280660777982
- name: gamma_z.gaussian.ratio_1.bin_56
  value: 0.9333334523362885
  stderr: 0.005076740898626674
- name: density_ratio_z.gaussian.ratio_1.bin_56
  value: 1.76161621034185
  stderr: 0.019426749164048306
- name: gamma_z.gaussian.ratio_1.bin_57
  value: 0.9245394867918713
  stderr: 0.004065610126158126
- name: density_ratio_z.gaussian.ratio_1.bin_57
  value: 1.8496650101817662
  stderr: 0.021030339425346156
- name: gamma_z.gaussian.ratio_1.bin_58
  value: 0.9328751343688867
  stderr: 0.0048328702153005
- name: density_ratio_z.gaussian.ratio_1.bin_58
  value: 1.907416263219311
  stderr: 0.022790996961859825
- name: gamma_z.gaussian.ratio_1.bin_59
  value: 0.9328064732102093
  stderr: 0.005367863370685465
- name: density_ratio_z.gaussian.ratio_1.bin_59
  value: 1.980766698054966
  stderr: 0.022930414679318084
- name: gamma_z.gaussian.ratio_1.bin_60
  value: 0.933410537610737
  stderr: 0.006366340918046928
- name: density_ratio_z.gaussian.ratio_1.bin_60
  value: 2.050814978340527
  stderr: 0.025188015551607133
- name: gamma_z.gaussian.ratio_1.bin_61
  value: 0.9236832139983351
  stderr: 0.005110490754678717
- name: density_ratio_z.gaussian.ratio_1.bin_61
  value: 2.1749950570464764
  stderr: 0.03192458426382686
- name: gamma_z.gaussian.ratio_1.bin_62
  value: 0.9273949581662688
  stderr: 0.004848946261675743
- name: density_ratio_z.gaussian.ratio_1.bin_62
  value: 2.2723428693702465
  stderr: 0.03492223531749935
- name: gamma_z.gaussian.ratio_1.bin_63
  value: 0.9245131416028115
  stderr: 0.009324582761340948
- name: density_ratio_z.gaussian.ratio_1.bin_63
  value: 2.335431742070696
  stderr: 0.044125634783638165
- name: gamma_z.gaussian.ratio_5.bin_0
  value: 0.3268003348285651
  stderr: 0.002673553312584533
- name: density_ratio_z.gaussian.ratio_5.bin_0
  value: 3.8268983763815365
  stderr: 0.07513353715029679
- name: gamma_z.gaussian.ratio_5.bin_1
  value: 0.41682395510545095
  stderr: 0.0022146600339907
- name: density_ratio_z.gaussian.ratio_5.bin_1
  value: 3.1038035157461623
  stderr: 0.04658445498892093
- name: gamma_z.gaussian.ratio_5.bin_2
  value: 0.49998365941400186
  stderr: 0.002639689129429335
- name: density_ratio_z.gaussian.ratio_5.bin_2
  value: 2.6026431905687626
  stderr: 0.041900131085857106
- name: gamma_z.gaussian.ratio_5.bin_3
  value: 0.5555474282033276
  stderr: 0.0036510166780981223
- name: density_ratio_z.gaussian.ratio_5.bin_3
  value: 2.324998227890065
  stderr: 0.03497952866584466
- name: gamma_z.gaussian.ratio_5.bin_4
  value: 0.5984972948159772
  stderr: 0.0031640243698128163
- name: density_ratio_z.gaussian.ratio_5.bin_4
  value: 2.138914214733362
  stderr: 0.035693005619650636
- name: gamma_z.gaussian.ratio_5.bin_5
  value: 0.6442246719499453
  stderr: 0.00403579422752398
- name: density_ratio_z.gaussian.ratio_5.bin_5
  value: 1.960679143386986
  stderr: 0.02539195471935003
- name: gamma_z.gaussian.ratio_5.bin_6
  value: 0.6776598290445397
  stderr: 0.004156797887901871
- name: density_ratio_z.gaussian.ratio_5.bin_6
  value: 1.8440644176233973
  stderr: 0.023816373105713648
- name: gamma_z.gaussian.ratio_5.bin_7
  value: 0.7023531113304832
  stderr: 0.003867938575246958
- name: density_ratio_z.gaussian.ratio_5.bin_7
  value: 1.743727545196463
  stderr: 0.020740360675218998
- name: gamma_z.gaussian.ratio_5.bin_8
  value: 0.7318067324559516
  stderr: 0.00437250616177421
- name: density_ratio_z.gaussian.ratio_5.bin_8
  value: 1.639898008957434
  stderr: 0.023142929551190298
- name: gamma_z.gaussian.ratio_5.bin_9
  value: 0.7552604447073369
  stderr: 0.0035032437704818242
- name: density_ratio_z.gaussian.ratio_5.bin_9
  value: 1.5419320586235836
  stderr: 0.01987433179051893
- name: gamma_z.gaussian.ratio_5.bin_10
  value: 0.7790649364792044
  stderr: 0.0038605162789455173
- name: density_ratio_z.gaussian.ratio_5.bin_10
  value: 1.4674222635503678
  stderr: 0.01567059581968283
- name: gamma_z.gaussian.ratio_5.bin_11
  value: 0.7952900488048974
  stderr: 0.004070553103870803
- name: density_ratio_z.gaussian.ratio_5.bin_11
  value: 1.394073420054274
  stderr: 0.016322010716676306
- name: gamma_z.gaussian.ratio_5.bin_12
  value: 0.8108542363105743
  stderr: 0.004429295053465911
- name: density_ratio_z.gaussian.ratio_5.bin_12
  value: 1.3184977352778455
  stderr: 0.019100732972650077
- name: gamma_z.gaussian.ratio_5.bin_13
  value: 0.8280247349863917
  stderr: 0.0032233548501549724
- name: density_ratio_z.gaussian.ratio_5.bin_13
  value: 1.2511474750551057
  stderr: 0.01790519779320935
- name: gamma_z.gaussian.ratio_5.bin_14
  value: 0.8403942614984238
  stderr: 0.0034358354631451793
- name: density_ratio_z.gaussian.ratio_5.bin_14
  value: 1.1859455880855798
  stderr: 0.016283010846966907
- name: gamma_z.gaussian.ratio_5.bin_15
  value: 0.8536070890094698
  stderr: 0.0034784838745922234
- name: density_ratio_z.gaussian.ratio_5.bin_15
  value: 1.1249635506918563
  stderr: 0.01482396695349024
- name: gamma_z.gaussian.ratio_5.bin_16
  value: 0.8653384045035774
  stderr: 0.004558868855726485
- name: density_ratio_z.gaussian.ratio_5.bin_16
  value: 1.064937383523453
  stderr: 0.015132236555522016
- name: gamma_z.gaussian.ratio_5.bin_17
  value: 0.8729668350946362
  stderr: 0.003577058378157979
- name: density_ratio_z.gaussian.ratio_5.bin_17
  value: 1.0167431924970627
  stderr: 0.013636797654259012
- name: gamma_z.gaussian.ratio_5.bin_18
  value: 0.8762701032640406
  stderr: 0.004315683118672349
- name: density_ratio_z.gaussian.ratio_5.bin_18
  value: 0.9676172586239394
  stderr: 0.01116906869856534
- name: gamma_z.gaussian.ratio_5.bin_19
  value: 0.8843794489413265
  stderr: 0.003466674646710944
- name: density_ratio_z.gaussian.ratio_5.bin_19
  value: 0.9239568271911214
  stderr: 0.009242934980870922
- name: gamma_z.gaussian.ratio_5.bin_20
  value: 0.8851451216209228
  stderr: 0.004180597525602119
- name: density_ratio_z.gaussian.ratio_5.bin_20
  value: 0.8858652787309282
  stderr: 0.009701372187241493
- name: gamma_z.gaussian.ratio_5.bin_21
  value: 0.8816905799994578
  stderr: 0.0034352471573462166
- name: density_ratio_z.gaussian.ratio_5.bin_21
  value: 0.847477504343584
  stderr: 0.007787550265277742
- name: gamma_z.gaussian.ratio_5.bin_22
  value: 0.8788227359281894
  stderr: 0.0044443012566047595
- name: density_ratio_z.gaussian.ratio_5.bin_22
  value: 0.8134566733757682
  stderr: 0.0076552471687650215
- name: gamma_z.gaussian.ratio_5.bin_23
  value: 0.87839134955414
  stderr: 0.003540075025072235
- name: density_ratio_z.gaussian.ratio_5.bin_23
  value: 0.7787375060946882
  stderr: 0.007737974206307771
- name: gamma_z.gaussian.ratio_5.bin_24
  value: 0.8807547907128
  stderr: 0.0038668856023707614
- name: density_ratio_z.gaussian.ratio_5.bin_24
  value: 0.744378773690129
  stderr: 0.007025131821629634
- name: gamma_z.gaussian.ratio_5.bin_25
  value: 0.876420294461598
  stderr: 0.003541775484322003
- name: density_ratio_z.gaussian.ratio_5.bin_25
  value: 0.7226846226050063
  stderr: 0.005680772328482925
- name: gamma_z.gaussian.ratio_5.bin_26
  value: 0.8692551450327456
  stderr: 0.003554847531995685
- name: density_ratio_z.gaussian.ratio_5.bin_26
  value: 0.7015513419863666
  stderr: 0.004678562836674199
- name: gamma_z.gaussian.ratio_5.bin_27
  value: 0.8662636980882125
  stderr: 0.0032961029600649017
- name: density_ratio_z.gaussian.ratio_5.bin_27
  value: 0.6810513282838544
  stderr: 0.005209645175891859
- name: gamma_z.gaussian.ratio_5.bin_28
  value: 0.8621447386516075
  stderr: 0.004104423302747939
- name: density_ratio_z.gaussian.ratio_5.bin_28
  value: 0.6689180042052015
  stderr: 0.0044575416767463774
- name: gamma_z.gaussian.ratio_5.bin_29
  value: 0.8564027202552962
  stderr: 0.0030744447103528295
- name: density_ratio_z.gaussian.ratio_5.bin_29
  value: 0.6581546094028584
  stderr: 0.004218264879665722
- name: gamma_z.gaussian.ratio_5.bin_30
  value: 0.8523887406960067
  stderr: 0.003967295122293741
- name: density_ratio_z.gaussian.ratio_5.bin_30
  value: 0.6556699538170416
  stderr: 0.004509484854625526
- name: gamma_z.gaussian.ratio_5.bin_31
  value: 0.851167496819757
  stderr: 0.0031354239618199857
- name: density_ratio_z.gaussian.ratio_5.bin_31
  value: 0.6524330482878768
  stderr: 0.0047366510541270845
- name: gamma_z.gaussian.ratio_5.bin_32
  value: 0.8529735693498893
  stderr: 0.0035188856568138254
- name: density_ratio_z.gaussian.ratio_5.bin_32
  value: 0.6481095888939568
  stderr: 0.005303339179418158
- name: gamma_z.gaussian.ratio_5.bin_33
  value: 0.8567226242626101
  stderr: 0.0030870470695445137
- name: density_ratio_z.gaussian.ratio_5.bin_33
  value: 0.6522566573917036
  stderr: 0.0040787208457936505
- name: gamma_z.gaussian.ratio_5.bin_34
  value: 0.8603695769120322
  stderr: 0.004584982794010432
- name: density_ratio_z.gaussian.ratio_5.bin_34
  value: 0.6595274727848031
  stderr: 0.003938807458985113
- name: gamma_z.gaussian.ratio_5.bin_35
  value: 0.8608442379401716
  stderr: 0.003750813750500094
- name: density_ratio_z.gaussian.ratio_5.bin_35
  value: 0.6726748536790402
  stderr: 0.004449921278161891
- name: gamma_z.gaussian.ratio_5.bin_36
  value: 0.8645282391542853
  stderr: 0.0035487211450416687
- name: density_ratio_z.gaussian.ratio_5.bin_36
  value: 0.6885876543363252
  stderr: 0.004885938685671548
- name: gamma_z.gaussian.ratio_5.bin_37
  value: 0.8654762207421584
  stderr: 0.004458803126663099
- name: density_ratio_z.gaussian.ratio_5.bin_37
  value: 0.7091844178176302
  stderr: 0.004225824546196205
- name: gamma_z.gaussian.ratio_5.bin_38
  value: 0.8705672286671304
  stderr: 0.0033948025612518234
- name: density_ratio_z.gaussian.ratio_5.bin_38
  value: 0.7266536725716966
  stderr: 0.005895892516448182
- name: gamma_z.gaussian.ratio_5.bin_39
  value: 0.8741153476155589
  stderr: 0.003116794455837194
- name: density_ratio_z.gaussian.ratio_5.bin_39
  value: 0.7485018082002703
  stderr: 0.0057264029950250496
- name: gamma_z.gaussian.ratio_5.bin_40
  value: 0.8741934737420003
  stderr: 0.00415878446676382
- name: density_ratio_z.gaussian.ratio_5.bin_40
  value: 0.7819730365968695
  stderr: 0.005298171962289502
- name: gamma_z.gaussian.ratio_5.bin_41
  value: 0.8763909728035134
  stderr: 0.0036280832374055005
- name: density_ratio_z.gaussian.ratio_5.bin_41
  value: 0.8185913818696852
  stderr: 0.007642239024171512
- name: gamma_z.gaussian.ratio_5.bin_42
  value: 0.8780798662996416
  stderr: 0.003704965723315941
- name: density_ratio_z.gaussian.ratio_5.bin_42
  value: 0.8524669676537996
  stderr: 0.007086301617805528
- name: gamma_z.gaussian.ratio_5.bin_43
  value: 0.8817557366486178
  stderr: 0.002832268854208347
- name: density_ratio_z.gaussian.ratio_5.bin_43
  value: 0.8836335440894013
  stderr: 0.00644570297156119
- name: gamma_z.gaussian.ratio_5.bin_44
  value: 0.8813978032542588
  stderr: 0.004690749040832547
- name: density_ratio_z.gaussian.ratio_5.bin_44
  value: 0.9259284901936558
  stderr: 0.007780211458447289
- name: gamma_z.gaussian.ratio_5.bin_45
  value: 0.8774088549789496
  stderr: 0.0032461291737051136
- name: density_ratio_z.gaussian.ratio_5.bin_45
  value: 0.9664967367752301
  stderr: 0.009041992137556515
- name: gamma_z.gaussian.ratio_5.bin_46
  value: 0.8706363516613326
  stderr: 0.004133186412002604
- name: density_ratio_z.gaussian.ratio_5.bin_46
  value: 1.0159687396001775
  stderr: 0.009290383731052813
- name: gamma_z.gaussian.ratio_5.bin_47
  value: 0.8625689356572441
  stderr: 0.005225178326184309
- name: density_ratio_z.gaussian.ratio_5.bin_47
  value: 1.068162807614701
  stderr: 0.011157366385911045
- name: gamma_z.gaussian.ratio_5.bin_48
  value: 0.8565410031759866
  stderr: 0.004737893664144027
- name: density_ratio_z.gaussian.ratio_5.bin_48
  value: 1.1288182973546914
  stderr: 0.010901238297861122
- name: gamma_z.gaussian.ratio_5.bin_49
  value: 0.8462775986233231
  stderr: 0.003931976427058283
- name: density_ratio_z.gaussian.ratio_5.bin_49
  value: 1.190949035407251
  stderr: 0.012021472550689114
- name: gamma_z.gaussian.ratio_5.bin_50
  value: 0.8273878402948697
  stderr: 0.00424126715915612
- name: density_ratio_z.gaussian.ratio_5.bin_50
  value: 1.2658078032359508
  stderr: 0.014796031333249617
- name: gamma_z.gaussian.ratio_5.bin_51
  value: 0.8157659749097158
  stderr: 0.004215322635226985
- name: density_ratio_z.gaussian.ratio_5.bin_51
  value: 1.3333444251276
  stderr: 0.018506653836359473
- name: gamma_z.gaussian.ratio_5.bin_52
  value: 0.795642800017987
  stderr: 0.0045337813284292055
- name: density_ratio_z.gaussian.ratio_5.bin_52
  value: 1.407303277603763
  stderr: 0.017466111781212903
- name: gamma_z.gaussian.ratio_5.bin_53
  value: 0.7738614078940258
  stderr: 0.004652237570888551
- name: density_ratio_z.gaussian.ratio_5.bin_53
  value: 1.4884450173243824
  stderr: 0.01896789152495781
- name: gamma_z.gaussian.ratio_5.bin_54
  value: 0.754885543809648
  stderr: 0.004463929523831244
- name: density_ratio_z.gaussian.ratio_5.bin_54
  value: 1.575289899335825
  stderr: 0.020627403301276732
- name: gamma_z.gaussian.ratio_5.bin_55
  value: 0.7335810199036782
  stderr: 0.004799158900380486
- name: density_ratio_z.gaussian.ratio_5.bin_55
  value: 1.6532799251963546
  stderr: 0.02403320606499143
- name: gamma_z.gaussian.ratio_5.bin_56
  value: 0.709922982972185
  stderr: 0.005094557345297811
- name: density_ratio_z.gaussian.ratio_5.bin_56
  value: 1.7497088939193326
  stderr: 0.02696614453514053
- name: gamma_z.gaussian.ratio_5.bin_57
  value: 0.6740554088418907
  stderr: 0.0045550027109300855
- name: density_ratio_z.gaussian.ratio_5.bin_57
  value: 1.8758356679912216
  stderr: 0.02847173546586115
- name: gamma_z.gaussian.ratio_5.bin_58
  value: 0.6372425647710885
  stderr: 0.00470358343817864
- name: density_ratio_z.gaussian.ratio_5.bin_58
  value: 2.0263615128834256
  stderr: 0.030085260473044367
- name: gamma_z.gaussian.ratio_5.bin_59
  value: 0.6029204640528254
  stderr: 0.004283291778801738
- name: density_ratio_z.gaussian.ratio_5.bin_59
  value: 2.1662717128316697
  stderr: 0.033605214794079845
- name: gamma_z.gaussian.ratio_5.bin_60
  value: 0.5542733630262373
  stderr: 0.003627706064230994
- name: density_ratio_z.gaussian.ratio_5.bin_60
  value: 2.376763069938522
  stderr: 0.03715628742881425
- name: gamma_z.gaussian.ratio_5.bin_61
  value: 0.4973517913497861
  stderr: 0.003409665602651353
- name: density_ratio_z.gaussian.ratio_5.bin_61
  value: 2.6458625060954692
  stderr: 0.03824280521363625
- name: gamma_z.gaussian.ratio_5.bin_62
  value: 0.41516411039827
  stderr: 0.0030337054287503202
- name: density_ratio_z.gaussian.ratio_5.bin_62
  value: 3.1652612787826246
  stderr: 0.04914175732039081
- name: gamma_z.gaussian.ratio_5.bin_63
  value: 0.3247108436078805
  stderr: 0.0019339247664007702
- name: density_ratio_z.gaussian.ratio_5.bin_63
  value: 3.9438864238848548
  stderr: 0.05593768531411252
- name: gamma_z.gaussian.ratio_25.bin_0
  value: 0.12352936485365291
  stderr: 0.0011948688206669987
- name: density_ratio_z.gaussian.ratio_25.bin_0
  value: 5.577944115688236
  stderr: 0.07597392458487257
- name: gamma_z.gaussian.ratio_25.bin_1
  value: 0.2166437780935274
  stderr: 0.0015114939592605892
- name: density_ratio_z.gaussian.ratio_25.bin_1
  value: 3.4216309692624076
  stderr: 0.03472546276880017
- name: gamma_z.gaussian.ratio_25.bin_2
  value: 0.31089334046758815
  stderr: 0.0017974823894897104
- name: density_ratio_z.gaussian.ratio_25.bin_2
  value: 2.551614840697781
  stderr: 0.023403223682323126
- name: gamma_z.gaussian.ratio_25.bin_3
  value: 0.37771541449688606
  stderr: 0.0029537050504027935
- name: density_ratio_z.gaussian.ratio_25.bin_3
  value: 2.167277479601334
  stderr: 0.0208931244940119
- name: gamma_z.gaussian.ratio_25.bin_4
  value: 0.43416808463039475
  stderr: 0.0023626801686049
- name: density_ratio_z.gaussian.ratio_25.bin_4
  value: 1.9343471968075836
  stderr: 0.01602321241450139
- name: gamma_z.gaussian.ratio_25.bin_5
  value: 0.4834192220334655
  stderr: 0.003344060271329263
- name: density_ratio_z.gaussian.ratio_25.bin_5
  value: 1.760905852078753
  stderr: 0.017468363713883606
- name: gamma_z.gaussian.ratio_25.bin_6
  value: 0.52388372599176
  stderr: 0.002628921811996391
- name: density_ratio_z.gaussian.ratio_25.bin_6
  value: 1.6316148909816175
  stderr: 0.015278052875438992
- name: gamma_z.gaussian.ratio_25.bin_7
  value: 0.5599769267627244
  stderr: 0.0023863298167088706
- name: density_ratio_z.gaussian.ratio_25.bin_7
  value: 1.5190691577090438
  stderr: 0.01725776616356482
- name: gamma_z.gaussian.ratio_25.bin_8
  value: 0.6010759847503393
  stderr: 0.002091251008778205
- name: density_ratio_z.gaussian.ratio_25.bin_8
  value: 1.4140356480801226
  stderr: 0.01787004820651424
- name: gamma_z.gaussian.ratio_25.bin_9
  value: 0.6398033826341544
  stderr: 0.003210255874893208
- name: density_ratio_z.gaussian.ratio_25.bin_9
  value: 1.326920845677055
  stderr: 0.01831547054818373
- name: gamma_z.gaussian.ratio_25.bin_10
  value: 0.6684121112133306
  stderr: 0.0025399198802530756
- name: density_ratio_z.gaussian.ratio_25.bin_10
  value: 1.2629710360641866
  stderr: 0.01535071571293288
- name: gamma_z.gaussian.ratio_25.bin_11
  value: 0.6918649404916696
  stderr: 0.0035406689746778157
- name: density_ratio_z.gaussian.ratio_25.bin_11
  value: 1.1915581904062824
  stderr: 0.016634346606596424
- name: gamma_z.gaussian.ratio_25.bin_12
  value: 0.718376464953468
  stderr: 0.003961030172175624
- name: density_ratio_z.gaussian.ratio_25.bin_12
  value: 1.1269963655139894
  stderr: 0.013741433402257714
- name: gamma_z.gaussian.ratio_25.bin_13
  value: 0.7409117299089266
  stderr: 0.002498381905995438
- name: density_ratio_z.gaussian.ratio_25.bin_13
  value: 1.0661047880705727
  stderr: 0.012383382650498593
- name: gamma_z.gaussian.ratio_25.bin_14
  value: 0.7535564116687266
  stderr: 0.0032328453948100005
- name: density_ratio_z.gaussian.ratio_25.bin_14
  value: 1.027248429520429
  stderr: 0.009803204925451973
- name: gamma_z.gaussian.ratio_25.bin_15
  value: 0.7748166332700513
  stderr: 0.003489298763080563
- name: density_ratio_z.gaussian.ratio_25.bin_15
  value: 0.9780599555666055
  stderr: 0.009617059401035789
- name: gamma_z.gaussian.ratio_25.bin_16
  value: 0.7869559913080109
  stderr: 0.004476502897715537
- name: density_ratio_z.gaussian.ratio_25.bin_16
  value: 0.9407529060241182
  stderr: 0.010030826606518202
- name: gamma_z.gaussian.ratio_25.bin_17
  value: 0.7995008321092024
  stderr: 0.00476195110386726
- name: density_ratio_z.gaussian.ratio_25.bin_17
  value: 0.9013137234023373
  stderr: 0.008307496195063326
- name: gamma_z.gaussian.ratio_25.bin_18
  value: 0.8085555009247395
  stderr: 0.004162257833847015
- name: density_ratio_z.gaussian.ratio_25.bin_18
  value: 0.8694875468362294
  stderr: 0.007712980083356989
- name: gamma_z.gaussian.ratio_25.bin_19
  value: 0.8159925401246466
  stderr: 0.003640423366158785
- name: density_ratio_z.gaussian.ratio_25.bin_19
  value: 0.8425522516247834
  stderr: 0.007345937701441622
- name: gamma_z.gaussian.ratio_25.bin_20
  value: 0.8195134379837308
  stderr: 0.0037897970129530125
- name: density_ratio_z.gaussian.ratio_25.bin_20
  value: 0.817140807610451
  stderr: 0.006896125860939517
- name: gamma_z.gaussian.ratio_25.bin_21
  value: 0.8204896638220589
  stderr: 0.003126517242401075
- name: density_ratio_z.gaussian.ratio_25.bin_21
  value: 0.7901480905824196
  stderr: 0.004607148605631766
- name: gamma_z.gaussian.ratio_25.bin_22
  value: 0.8240155176602305
  stderr: 0.0040270691872471495
- name: density_ratio_z.gaussian.ratio_25.bin_22
  value: 0.7614667370242727
  stderr: 0.005142789387162782
- name: gamma_z.gaussian.ratio_25.bin_23
  value: 0.8250462478918517
  stderr: 0.002718769336024314
- name: density_ratio_z.gaussian.ratio_25.bin_23
  value: 0.7434437094010139
  stderr: 0.005179133240576674
- name: gamma_z.gaussian.ratio_25.bin_24
  value: 0.828633495441963
  stderr: 0.003212609318590176
- name: density_ratio_z.gaussian.ratio_25.bin_24
  value: 0.723993210649385
  stderr: 0.003930542904552117
- name: gamma_z.gaussian.ratio_25.bin_25
  value: 0.8236032735139183
  stderr: 0.0031503193101222963
- name: density_ratio_z.gaussian.ratio_25.bin_25
  value: 0.7106917962101212
  stderr: 0.0036574747558658824
- name: gamma_z.gaussian.ratio_25.bin_26
  value: 0.8246160267121094
  stderr: 0.0027824196049662958
- name: density_ratio_z.gaussian.ratio_25.bin_26
  value: 0.6952121825068978
  stderr: 0.004457372452165811
- name: gamma_z.gaussian.ratio_25.bin_27
  value: 0.8276915164870592
  stderr: 0.0026026170916723713
- name: density_ratio_z.gaussian.ratio_25.bin_27
  value: 0.6870403215521496
  stderr: 0.0036953365967902487
- name: gamma_z.gaussian.ratio_25.bin_28
  value: 0.8226469207133894
  stderr: 0.0026781940363536333
- name: density_ratio_z.gaussian.ratio_25.bin_28
  value: 0.6764413261576763
  stderr: 0.00404196450398397
- name: gamma_z.gaussian.ratio_25.bin_29
  value: 0.8250923270072795
  stderr: 0.0022488163512860656
- name: density_ratio_z.gaussian.ratio_25.bin_29
  value: 0.6741270427071376
  stderr: 0.003070226504038136
- name: gamma_z.gaussian.ratio_25.bin_30
  value: 0.8286332946377997
  stderr: 0.002435762983224454
- name: density_ratio_z.gaussian.ratio_25.bin_30
  value: 0.6637806727447971
  stderr: 0.004066748732366144
- name: gamma_z.gaussian.ratio_25.bin_31
  value: 0.8199657280997673
  stderr: 0.0029784053041190905
- name: density_ratio_z.gaussian.ratio_25.bin_31
  value: 0.661986976540742
  stderr: 0.005107397700503622
- name: gamma_z.gaussian.ratio_25.bin_32
  value: 0.822240466993041
  stderr: 0.002213433865346639
- name: density_ratio_z.gaussian.ratio_25.bin_32
  value: 0.664170535702283
  stderr: 0.005029936880658852
- name: gamma_z.gaussian.ratio_25.bin_33
  value: 0.8272784585889122
  stderr: 0.003629710934113399
- name: density_ratio_z.gaussian.ratio_25.bin_33
  value: 0.6634632502966934
  stderr: 0.004522216896631386
- name: gamma_z.gaussian.ratio_25.bin_34
  value: 0.8228472313274151
  stderr: 0.0025269242759430517
- name: density_ratio_z.gaussian.ratio_25.bin_34
  value: 0.6723892501518227
  stderr: 0.004665166268478777
- name: gamma_z.gaussian.ratio_25.bin_35
  value: 0.8220996033362912
  stderr: 0.00241215326616749
- name: density_ratio_z.gaussian.ratio_25.bin_35
  value: 0.6762453557542343
  stderr: 0.004120664701931835
- name: gamma_z.gaussian.ratio_25.bin_36
  value: 0.8233147173589869
  stderr: 0.003259360470695352
- name: density_ratio_z.gaussian.ratio_25.bin_36
  value: 0.6814265712832892
  stderr: 0.0034729223008042867
- name: gamma_z.gaussian.ratio_25.bin_37
  value: 0.827495238103059
  stderr: 0.0034166079416317794
- name: density_ratio_z.gaussian.ratio_25.bin_37
  value: 0.6935603211531617
  stderr: 0.004758937131740922
- name: gamma_z.gaussian.ratio_25.bin_38
  value: 0.8300821821606829
  stderr: 0.0033157644342188845
- name: density_ratio_z.gaussian.ratio_25.bin_38
  value: 0.7037824978954238
  stderr: 0.004908067975548901
- name: gamma_z.gaussian.ratio_25.bin_39
  value: 0.8319884117654754
  stderr: 0.002573104126626006
- name: density_ratio_z.gaussian.ratio_25.bin_39
  value: 0.7206801234769018
  stderr: 0.005861429355320453
- name: gamma_z.gaussian.ratio_25.bin_40
  value: 0.8326364537606238
  stderr: 0.0018434750348451468
- name: density_ratio_z.gaussian.ratio_25.bin_40
  value: 0.7349179169388408
  stderr: 0.004803259831574605
- name: gamma_z.gaussian.ratio_25.bin_41
  value: 0.8239923125592189
  stderr: 0.0028963585358854995
- name: density_ratio_z.gaussian.ratio_25.bin_41
  value: 0.7588334815004406
  stderr: 0.004055206590638515
- name: gamma_z.gaussian.ratio_25.bin_42
  value: 0.8285943551234555
  stderr: 0.003537906979646961
- name: density_ratio_z.gaussian.ratio_25.bin_42
  value: 0.7790694610030622
  stderr: 0.005266277699305072
- name: gamma_z.gaussian.ratio_25.bin_43
  value: 0.8235650651129769
  stderr: 0.004438140363639234
- name: density_ratio_z.gaussian.ratio_25.bin_43
  value: 0.8007676762135106
  stderr: 0.006315424384837383
- name: gamma_z.gaussian.ratio_25.bin_44
  value: 0.8183849633522485
  stderr: 0.004360346879237735
- name: density_ratio_z.gaussian.ratio_25.bin_44
  value: 0.8254333478923623
  stderr: 0.006201809536626544
- name: gamma_z.gaussian.ratio_25.bin_45
  value: 0.8131273337363365
  stderr: 0.0042088011365500975
- name: density_ratio_z.gaussian.ratio_25.bin_45
  value: 0.8553090644368024
  stderr: 0.007362109212002735
- name: gamma_z.gaussian.ratio_25.bin_46
  value: 0.7997831080174729
  stderr: 0.003720078356073156
- name: density_ratio_z.gaussian.ratio_25.bin_46
  value: 0.8950380936547384
  stderr: 0.007281537856068678
- name: gamma_z.gaussian.ratio_25.bin_47
  value: 0.7889604555141213
  stderr: 0.004543185389181209
- name: density_ratio_z.gaussian.ratio_25.bin_47
  value: 0.9305355153187107
  stderr: 0.006288745562521384
- name: gamma_z.gaussian.ratio_25.bin_48
  value: 0.7760910110306608
  stderr: 0.004439845453266427
- name: density_ratio_z.gaussian.ratio_25.bin_48
  value: 0.9672914603863285
  stderr: 0.007653389918973479
- name: gamma_z.gaussian.ratio_25.bin_49
  value: 0.758277783318493
  stderr: 0.003852602069539605
- name: density_ratio_z.gaussian.ratio_25.bin_49
  value: 1.0077780063118273
  stderr: 0.007595406631090001
- name: gamma_z.gaussian.ratio_25.bin_50
  value: 0.7376451744898181
  stderr: 0.0037098646223891513
- name: density_ratio_z.gaussian.ratio_25.bin_50
  value: 1.0594429708792636
  stderr: 0.010749357520691989
- name: gamma_z.gaussian.ratio_25.bin_51
  value: 0.7164600045473496
  stderr: 0.002990785026501205
- name: density_ratio_z.gaussian.ratio_25.bin_51
  value: 1.1154312701530351
  stderr: 0.010067068944485547
- name: gamma_z.gaussian.ratio_25.bin_52
  value: 0.6925918202232496
  stderr: 0.003363185640610401
- name: density_ratio_z.gaussian.ratio_25.bin_52
  value: 1.1730779066343169
  stderr: 0.008034592121880022
- name: gamma_z.gaussian.ratio_25.bin_53
  value: 0.6673969131740942
  stderr: 0.0035056463662140463
- name: density_ratio_z.gaussian.ratio_25.bin_53
  value: 1.2378345406902065
  stderr: 0.010305314724386781
- name: gamma_z.gaussian.ratio_25.bin_54
  value: 0.6382760407106868
  stderr: 0.0041710294425589215
- name: density_ratio_z.gaussian.ratio_25.bin_54
  value: 1.307410556512984
  stderr: 0.013323781447601232
- name: gamma_z.gaussian.ratio_25.bin_55
  value: 0.6050064942083336
  stderr: 0.003366752493051635
- name: density_ratio_z.gaussian.ratio_25.bin_55
  value: 1.3941757541448845
  stderr: 0.012350471245603721
- name: gamma_z.gaussian.ratio_25.bin_56
  value: 0.5667691377904946
  stderr: 0.0025137138014606594
- name: density_ratio_z.gaussian.ratio_25.bin_56
  value: 1.4884499949590517
  stderr: 0.015480464886466155
- name: gamma_z.gaussian.ratio_25.bin_57
  value: 0.5245255866908078
  stderr: 0.002760174201511724
- name: density_ratio_z.gaussian.ratio_25.bin_57
  value: 1.5939008640205692
  stderr: 0.011689232538693757
- name: gamma_z.gaussian.ratio_25.bin_58
  value: 0.4793279514163498
  stderr: 0.003630008333350489
- name: density_ratio_z.gaussian.ratio_25.bin_58
  value: 1.7343602216875778
  stderr: 0.016927740570443692
- name: gamma_z.gaussian.ratio_25.bin_59
  value: 0.4302748447627279
  stderr: 0.002803193195342849
- name: density_ratio_z.gaussian.ratio_25.bin_59
  value: 1.8994382446037121
  stderr: 0.01719312569676022
- name: gamma_z.gaussian.ratio_25.bin_60
  value: 0.37711930535661187
  stderr: 0.0019646596736515314
- name: density_ratio_z.gaussian.ratio_25.bin_60
  value: 2.1164629389352534
  stderr: 0.019070744508136284
- name: gamma_z.gaussian.ratio_25.bin_61
  value: 0.30966213236238116
  stderr: 0.0013060055308413742
- name: density_ratio_z.gaussian.ratio_25.bin_61
  value: 2.470629969729225
  stderr: 0.028662810600063947
- name: gamma_z.gaussian.ratio_25.bin_62
  value: 0.2175889230644769
  stderr: 0.00157032202021781
- name: density_ratio_z.gaussian.ratio_25.bin_62
  value: 3.292867427984972
  stderr: 0.035313072681038365
- name: gamma_z.gaussian.ratio_25.bin_63
  value: 0.12390325085056812
  stderr: 0.0007557885335036266
- name: density_ratio_z.gaussian.ratio_25.bin_63
  value: 5.400625662073327
  stderr: 0.067707419240886
- name: bulk_gamma.maxwell.ratio_1
  value: 0.9281759047639806
  stderr: 0.0017274355959030513
  headline: true
- name: centre_gamma.maxwell.ratio_1
  value: 0.8792208253390073
  stderr: 0.0017348417806426354
  headline: true
- name: pooled_central_gamma.maxwell.ratio_1
  value: 0.9813880197171742
  stderr: 0.0021443253727340336
- name: stationarity_z.bulk_gamma.maxwell.ratio_1
  value: -0.6219828571045348
  stderr: 1.0
- name: stationarity_z.centre_gamma.maxwell.ratio_1
  value: 0.3888131985929017
  stderr: 1.0
- name: stationarity_z.wall_gamma.maxwell.ratio_1
  value: 0.5992043412183379
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.maxwell.ratio_1
  value: -2.8323164992940453
  stderr: 1.0
- name: emission_energy_over_heating.a.maxwell.ratio_1
  value: 3.002949473494081
  stderr: 0.005554994970946505
- name: wall_power.a.maxwell.ratio_1
  value: 2.9407729532058124
  stderr: 0.010396097313793078
- name: emission_energy_over_heating.b.maxwell.ratio_1
  value: 2.9922712439845633
  stderr: 0.008243934075542254
- name: wall_power.b.maxwell.ratio_1
  value: 0.5724670038711716
  stderr: 0.004596120680108905
- name: emission_energy_over_heating_exact.maxwell.ratio_1
  value: 3.0
  stderr: 0.0
- name: wall_gamma.maxwell.ratio_1
  value: 0.967170489693669
  stderr: 0.004812910991579401
  headline: true
- name: bulk_dome.maxwell.ratio_1
  value: -0.05563547845574646
  stderr: 0.0011463653432405442
- name: wall_to_bulk_change.maxwell.ratio_1
  value: -0.038994584929688436
  stderr: 0.0055754571056502965
- name: bulk_dome_over_wall_change.maxwell.ratio_1
  value: 1.426748830794414
  stderr: 0.20966833371866087
- name: wall_nearer_heating_ratio_than_bulk.maxwell.ratio_1
  value: 0.038994584929688436
  stderr: 0.0055754571056502965
- name: wall_density_ratio.maxwell.ratio_1
  value: 2.3705256305136237
  stderr: 0.015885471292471847
- name: centre_density_ratio.maxwell.ratio_1
  value: 0.6514669249773887
  stderr: 0.003911407140992192
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_1
  value: 0.007678456768240749
  stderr: 0.002011136639379292
  headline: true
- name: bulk_gamma.maxwell.ratio_5
  value: 0.8741898453597993
  stderr: 0.001464486602289802
  headline: true
- name: centre_gamma.maxwell.ratio_5
  value: 0.8572317827729641
  stderr: 0.0023387969798074823
  headline: true
- name: pooled_central_gamma.maxwell.ratio_5
  value: 0.9074153827719234
  stderr: 0.00198627962085794
- name: stationarity_z.bulk_gamma.maxwell.ratio_5
  value: 1.1215182546530198
  stderr: 1.0
- name: stationarity_z.centre_gamma.maxwell.ratio_5
  value: 2.6291089314817375
  stderr: 1.0
- name: stationarity_z.wall_gamma.maxwell.ratio_5
  value: 0.7264636608019097
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.maxwell.ratio_5
  value: -0.14459754829101065
  stderr: 1.0
- name: emission_energy_over_heating.a.maxwell.ratio_5
  value: 3.000520227490547
  stderr: 0.004509655390828761
- name: wall_power.a.maxwell.ratio_5
  value: 2.677610833874522
  stderr: 0.014508161349839795
- name: emission_energy_over_heating.b.maxwell.ratio_5
  value: 3.0081685789895243
  stderr: 0.010730932869465748
- name: wall_power.b.maxwell.ratio_5
  value: 5.523509269601899
  stderr: 0.0570836238851523
- name: emission_energy_over_heating_exact.maxwell.ratio_5
  value: 3.0
  stderr: 0.0
- name: wall_gamma.maxwell.ratio_5
  value: 0.3854668715845659
  stderr: 0.0018830048914744626
  headline: true
- name: bulk_dome.maxwell.ratio_5
  value: -0.010240898496089446
  stderr: 0.0019055654321268969
- name: wall_to_bulk_change.maxwell.ratio_5
  value: 0.4887229737752334
  stderr: 0.0024627914838844965
- name: bulk_dome_over_wall_change.maxwell.ratio_5
  value: -0.020954403712560677
  stderr: 0.003913644606706206
- name: wall_nearer_heating_ratio_than_bulk.maxwell.ratio_5
  value: 0.4887229737752333
  stderr: 0.002462791483884585
- name: wall_density_ratio.maxwell.ratio_5
  value: 3.781176705694459
  stderr: 0.035331360531300676
- name: centre_density_ratio.maxwell.ratio_5
  value: 0.656649304343899
  stderr: 0.0033566451100376076
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_5
  value: 0.0040076190062457995
  stderr: 0.0023789625845431384
  headline: true
- name: bulk_gamma.maxwell.ratio_25
  value: 0.8204407321339192
  stderr: 0.0017597662835418296
  headline: true
- name: centre_gamma.maxwell.ratio_25
  value: 0.8338782375119064
  stderr: 0.0023214622469504057
  headline: true
- name: pooled_central_gamma.maxwell.ratio_25
  value: 0.8326028541073649
  stderr: 0.0018336707502638432
- name: stationarity_z.bulk_gamma.maxwell.ratio_25
  value: 0.488614398392054
  stderr: 1.0
- name: stationarity_z.centre_gamma.maxwell.ratio_25
  value: 0.8256912778860102
  stderr: 1.0
- name: stationarity_z.wall_gamma.maxwell.ratio_25
  value: 0.13449499271456572
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.maxwell.ratio_25
  value: -0.4657009362670584
  stderr: 1.0
- name: emission_energy_over_heating.a.maxwell.ratio_25
  value: 3.000364917202195
  stderr: 0.004593960330495605
- name: wall_power.a.maxwell.ratio_25
  value: -11.311171815952129
  stderr: 0.1422646078017313
- name: emission_energy_over_heating.b.maxwell.ratio_25
  value: 2.9871515624386022
  stderr: 0.00931057000704372
- name: wall_power.b.maxwell.ratio_25
  value: 71.61381361990085
  stderr: 0.5501161732416001
- name: emission_energy_over_heating_exact.maxwell.ratio_25
  value: 3.0
  stderr: 0.0
- name: wall_gamma.maxwell.ratio_25
  value: 0.157220628635539
  stderr: 0.0006252499486794204
  headline: true
- name: bulk_dome.maxwell.ratio_25
  value: 0.023691492627123
  stderr: 0.0017467559469792236
- name: wall_to_bulk_change.maxwell.ratio_25
  value: 0.6632201034983802
  stderr: 0.002027020909785222
- name: bulk_dome_over_wall_change.maxwell.ratio_25
  value: 0.03572191569910827
  stderr: 0.002677333299423767
- name: wall_nearer_heating_ratio_than_bulk.maxwell.ratio_25
  value: 0.6632201034983802
  stderr: 0.002027020909785203
- name: wall_density_ratio.maxwell.ratio_25
  value: 5.157061882190978
  stderr: 0.041868943998682046
- name: centre_density_ratio.maxwell.ratio_25
  value: 0.6534990611978423
  stderr: 0.003986375085195301
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_25
  value: 0.0005237736574168483
  stderr: 0.0021735272555684325
  headline: true
- name: bulk_gamma_spread.maxwell.ratio_5_minus_ratio_1
  value: -0.05398605940418133
  stderr: 0.002264675417422828
- name: bulk_gamma_spread.maxwell.ratio_25_minus_ratio_5
  value: -0.05374911322588005
  stderr: 0.0022894318904429
- name: gamma_z.maxwell.ratio_1.bin_0
  value: 0.9651838976088247
  stderr: 0.007199418463497134
- name: density_ratio_z.maxwell.ratio_1.bin_0
  value: 2.366222572622628
  stderr: 0.04679876765509485
- name: gamma_z.maxwell.ratio_1.bin_1
  value: 0.9781150195578844
  stderr: 0.004638692961013742
- name: density_ratio_z.maxwell.ratio_1.bin_1
  value: 2.3164858310885323
  stderr: 0.04389108943671624
- name: gamma_z.maxwell.ratio_1.bin_2
  value: 0.9793967452590752
  stderr: 0.006607059213014922
- name: density_ratio_z.maxwell.ratio_1.bin_2
  value: 2.2394558738196664
  stderr: 0.0362787426765017
- name: gamma_z.maxwell.ratio_1.bin_3
  value: 0.979678021881334
  stderr: 0.007061239993743842
- name: density_ratio_z.maxwell.ratio_1.bin_3
  value: 2.1707282688451013
  stderr: 0.03922428166496223
- name: gamma_z.maxwell.ratio_1.bin_4
  value: 0.9833059308478511
  stderr: 0.007038491466689913
- name: density_ratio_z.maxwell.ratio_1.bin_4
  value: 2.0793156432738003
  stderr: 0.03945956551023464
- name: gamma_z.maxwell.ratio_1.bin_5
  value: 0.9840471075907186
  stderr: 0.006813689011948457
- name: density_ratio_z.maxwell.ratio_1.bin_5
  value: 1.9844034195670732
  stderr: 0.03353971579324474
- name: gamma_z.maxwell.ratio_1.bin_6
  value: 0.9769685782451368
  stderr: 0.006172071376635214
- name: density_ratio_z.maxwell.ratio_1.bin_6
  value: 1.9168944859810473
  stderr: 0.03341497062426444
- name: gamma_z.maxwell.ratio_1.bin_7
  value: 0.9855894971257148
  stderr: 0.005386624305495214
- name: density_ratio_z.maxwell.ratio_1.bin_7
  value: 1.8381076549236788
  stderr: 0.029212901562713865
- name: gamma_z.maxwell.ratio_1.bin_8
  value: 0.9765381939116085
  stderr: 0.00563094005295355
- name: density_ratio_z.maxwell.ratio_1.bin_8
  value: 1.7648908058170558
  stderr: 0.02822610127100026
- name: gamma_z.maxwell.ratio_1.bin_9
  value: 0.9758638392115694
  stderr: 0.004730242177694615
- name: density_ratio_z.maxwell.ratio_1.bin_9
  value: 1.6879358839800718
  stderr: 0.023053857400273346
- name: gamma_z.maxwell.ratio_1.bin_10
  value: 0.9830024832605302
  stderr: 0.005242070958069953
- name: density_ratio_z.maxwell.ratio_1.bin_10
  value: 1.5901005578806375
  stderr: 0.019928251745733944
- name: gamma_z.maxwell.ratio_1.bin_11
  value: 0.9775779983984346
  stderr: 0.0032148754907546373
- name: density_ratio_z.maxwell.ratio_1.bin_11
  value: 1.5280417331842158
  stderr: 0.017687081039659273
- name: gamma_z.maxwell.ratio_1.bin_12
  value: 0.9664447441359981
  stderr: 0.0026726685454117843
- name: density_ratio_z.maxwell.ratio_1.bin_12
  value: 1.4752518700595803
  stderr: 0.01609785361100357
- name: gamma_z.maxwell.ratio_1.bin_13
  value: 0.9713808396132411
  stderr: 0.0034778910510829177
- name: density_ratio_z.maxwell.ratio_1.bin_13
  value: 1.3958445857946011
  stderr: 0.017512183422454784
- name: gamma_z.maxwell.ratio_1.bin_14
  value: 0.9725061595833523
  stderr: 0.005185521197939245
- name: density_ratio_z.maxwell.ratio_1.bin_14
  value: 1.3255081766457195
  stderr: 0.015221735981410002
- name: gamma_z.maxwell.ratio_1.bin_15
  value: 0.9698267020076277
  stderr: 0.005824630322815907
- name: density_ratio_z.maxwell.ratio_1.bin_15
  value: 1.2571629695560644
  stderr: 0.01708585567111712
- name: gamma_z.maxwell.ratio_1.bin_16
  value: 0.9683897208320196
  stderr: 0.005957253732420257
- name: density_ratio_z.maxwell.ratio_1.bin_16
  value: 1.189636823647333
  stderr: 0.017692506293806077
- name: gamma_z.maxwell.ratio_1.bin_17
  value: 0.9707392020785441
  stderr: 0.003970699084389694
- name: density_ratio_z.maxwell.ratio_1.bin_17
  value: 1.1320302697334854
  stderr: 0.014378184733572415
- name: gamma_z.maxwell.ratio_1.bin_18
  value: 0.965977370312003
  stderr: 0.0031829483348279884
- name: density_ratio_z.maxwell.ratio_1.bin_18
  value: 1.0730784771143675
  stderr: 0.014172015267212727
- name: gamma_z.maxwell.ratio_1.bin_19
  value: 0.9603944708784614
  stderr: 0.0032987807620673483
- name: density_ratio_z.maxwell.ratio_1.bin_19
  value: 1.0171440306857606
  stderr: 0.012886698627002154
- name: gamma_z.maxwell.ratio_1.bin_20
  value: 0.9549015497173263
  stderr: 0.0036310167099538933
- name: density_ratio_z.maxwell.ratio_1.bin_20
  value: 0.9643104445882215
  stderr: 0.01263140443685226
- name: gamma_z.maxwell.ratio_1.bin_21
  value: 0.9490654165826046
  stderr: 0.003246610055448439
- name: density_ratio_z.maxwell.ratio_1.bin_21
  value: 0.9134453566133635
  stderr: 0.009128071586157572
- name: gamma_z.maxwell.ratio_1.bin_22
  value: 0.9407586600159868
  stderr: 0.003645676440722123
- name: density_ratio_z.maxwell.ratio_1.bin_22
  value: 0.8670753291655631
  stderr: 0.007856759822208442
- name: gamma_z.maxwell.ratio_1.bin_23
  value: 0.9316342584517837
  stderr: 0.0034059903109866685
- name: density_ratio_z.maxwell.ratio_1.bin_23
  value: 0.8224621304549129
  stderr: 0.005449309011219712
- name: gamma_z.maxwell.ratio_1.bin_24
  value: 0.9278537009106844
  stderr: 0.004173548267330812
- name: density_ratio_z.maxwell.ratio_1.bin_24
  value: 0.7853646879000372
  stderr: 0.007804341624336926
- name: gamma_z.maxwell.ratio_1.bin_25
  value: 0.9205568660828471
  stderr: 0.003974107894629894
- name: density_ratio_z.maxwell.ratio_1.bin_25
  value: 0.753015084590551
  stderr: 0.005852835926658658
- name: gamma_z.maxwell.ratio_1.bin_26
  value: 0.913673143183028
  stderr: 0.0041784327555812895
- name: density_ratio_z.maxwell.ratio_1.bin_26
  value: 0.7264645075040158
  stderr: 0.00531107050292134
- name: gamma_z.maxwell.ratio_1.bin_27
  value: 0.9032698755470276
  stderr: 0.00307754529646222
- name: density_ratio_z.maxwell.ratio_1.bin_27
  value: 0.7044230270644535
  stderr: 0.005299333811183621
- name: gamma_z.maxwell.ratio_1.bin_28
  value: 0.897952312700303
  stderr: 0.002745022267817752
- name: density_ratio_z.maxwell.ratio_1.bin_28
  value: 0.6845196098813247
  stderr: 0.00552416854523529
- name: gamma_z.maxwell.ratio_1.bin_29
  value: 0.8877302173949564
  stderr: 0.002919115447941308
- name: density_ratio_z.maxwell.ratio_1.bin_29
  value: 0.6694850209528646
  stderr: 0.0043572165002310976
- name: gamma_z.maxwell.ratio_1.bin_30
  value: 0.8795327015268252
  stderr: 0.0022502506193696286
- name: density_ratio_z.maxwell.ratio_1.bin_30
  value: 0.6602441320005583
  stderr: 0.0047199298984930685
- name: gamma_z.maxwell.ratio_1.bin_31
  value: 0.8786568052759547
  stderr: 0.003316327649971503
- name: density_ratio_z.maxwell.ratio_1.bin_31
  value: 0.6523032858305469
  stderr: 0.004382571744975621
- name: gamma_z.maxwell.ratio_1.bin_32
  value: 0.880895111924025
  stderr: 0.0022104940840551868
- name: density_ratio_z.maxwell.ratio_1.bin_32
  value: 0.6506321856737693
  stderr: 0.004029130048585
- name: gamma_z.maxwell.ratio_1.bin_33
  value: 0.8777986826292239
  stderr: 0.0029417181820334064
- name: density_ratio_z.maxwell.ratio_1.bin_33
  value: 0.6600680185020913
  stderr: 0.00377834063475446
- name: gamma_z.maxwell.ratio_1.bin_34
  value: 0.8886203464195648
  stderr: 0.004138136827037723
- name: density_ratio_z.maxwell.ratio_1.bin_34
  value: 0.6666950560929747
  stderr: 0.0054242322076151085
- name: gamma_z.maxwell.ratio_1.bin_35
  value: 0.8944646217345598
  stderr: 0.003422926691921432
- name: density_ratio_z.maxwell.ratio_1.bin_35
  value: 0.6863791137056405
  stderr: 0.005687418540196371
- name: gamma_z.maxwell.ratio_1.bin_36
  value: 0.9076825043285514
  stderr: 0.0029507673222184815
- name: density_ratio_z.maxwell.ratio_1.bin_36
  value: 0.7021000834369031
  stderr: 0.006846195875617365
- name: gamma_z.maxwell.ratio_1.bin_37
  value: 0.9069675534264627
  stderr: 0.0030174887521665895
- name: density_ratio_z.maxwell.ratio_1.bin_37
  value: 0.7317830598617276
  stderr: 0.0073996875959231045
- name: gamma_z.maxwell.ratio_1.bin_38
  value: 0.9130594270575898
  stderr: 0.0023964850410474166
- name: density_ratio_z.maxwell.ratio_1.bin_38
  value: 0.757549640775945
  stderr: 0.00865787326770056
- name: gamma_z.maxwell.ratio_1.bin_39
  value: 0.9270167784361134
  stderr: 0.0034451047464688785
- name: density_ratio_z.maxwell.ratio_1.bin_39
  value: 0.7898008042532477
  stderr: 0.008694369553882728
- name: gamma_z.maxwell.ratio_1.bin_40
  value: 0.9409477354577465
  stderr: 0.00416607877407708
- name: density_ratio_z.maxwell.ratio_1.bin_40
  value: 0.821539377963203
  stderr: 0.00876075634552186
- name: gamma_z.maxwell.ratio_1.bin_41
  value: 0.9460929978036638
  stderr: 0.0034227620115397806
- name: density_ratio_z.maxwell.ratio_1.bin_41
  value: 0.8608467229800292
  stderr: 0.010086150133362972
- name: gamma_z.maxwell.ratio_1.bin_42
  value: 0.9528623676658061
  stderr: 0.0036277631976328753
- name: density_ratio_z.maxwell.ratio_1.bin_42
  value: 0.9094121178604736
  stderr: 0.00865378643757301
- name: gamma_z.maxwell.ratio_1.bin_43
  value: 0.9524993153706726
  stderr: 0.003541534761116795
- name: density_ratio_z.maxwell.ratio_1.bin_43
  value: 0.9720081832021062
  stderr: 0.008491860420867619
- name: gamma_z.maxwell.ratio_1.bin_44
  value: 0.9560497874413697
  stderr: 0.004632741817397966
- name: density_ratio_z.maxwell.ratio_1.bin_44
  value: 1.0293488151185233
  stderr: 0.011033178729240839
- name: gamma_z.maxwell.ratio_1.bin_45
  value: 0.9707291591555066
  stderr: 0.0024451311725435633
- name: density_ratio_z.maxwell.ratio_1.bin_45
  value: 1.0779486291265878
  stderr: 0.010769395601690367
- name: gamma_z.maxwell.ratio_1.bin_46
  value: 0.9691686258868026
  stderr: 0.003857336831675148
- name: density_ratio_z.maxwell.ratio_1.bin_46
  value: 1.1439073577237437
  stderr: 0.013305268870412274
- name: gamma_z.maxwell.ratio_1.bin_47
  value: 0.9656876662193655
  stderr: 0.0040233134342449305
- name: density_ratio_z.maxwell.ratio_1.bin_47
  value: 1.2084782124411722
  stderr: 0.013224073185619207
- name: gamma_z.maxwell.ratio_1.bin_48
  value: 0.9711850658291676
  stderr: 0.0054016739717674235
- name: density_ratio_z.maxwell.ratio_1.bin_48
  value: 1.2651980260989346
  stderr: 0.013472904499032743
- name: gamma_z.maxwell.ratio_1.bin_49
  value: 0.9806810671132122
  stderr: 0.005216363404749827
- name: density_ratio_z.maxwell.ratio_1.bin_49
  value: 1.3246285176662431
  stderr: 0.015208513517090697
- name: gamma_z.maxwell.ratio_1.bin_50
  value: 0.9736044496602584
  stderr: 0.004446074053042197
- name: density_ratio_z.maxwell.ratio_1.bin_50
  value: 1.4034796234810365
  stderr: 0.018694621005927954
- name: gamma_z.maxwell.ratio_1.bin_51
  value: 0.9751780683896791
  stderr: 0.005138138043314279
- name: density_ratio_z.maxwell.ratio_1.bin_51
  value: 1.4738275146129904
  stderr: 0.019933197476018474
- name: gamma_z.maxwell.ratio_1.bin_52
  value: 0.9767324047759646
  stderr: 0.005821411114020876
- name: density_ratio_z.maxwell.ratio_1.bin_52
  value: 1.5422353532876634
  stderr: 0.02080955534443267
- name: gamma_z.maxwell.ratio_1.bin_53
  value: 0.9735934922910157
  stderr: 0.005117688492108338
- name: density_ratio_z.maxwell.ratio_1.bin_53
  value: 1.6211447887765222
  stderr: 0.022943898593009094
- name: gamma_z.maxwell.ratio_1.bin_54
  value: 0.9729754569162653
  stderr: 0.0037218761554880936
- name: density_ratio_z.maxwell.ratio_1.bin_54
  value: 1.7080034239700896
  stderr: 0.023008486062939138
- name: gamma_z.maxwell.ratio_1.bin_55
  value: 0.9755450208987241
  stderr: 0.0052346874181996555
- name: density_ratio_z.maxwell.ratio_1.bin_55
  value: 1.778520258500497
  stderr: 0.02254199956764849
- name: gamma_z.maxwell.ratio_1.bin_56
  value: 0.9795372964641721
  stderr: 0.004157996314720194
- name: density_ratio_z.maxwell.ratio_1.bin_56
  value: 1.8340809627774999
  stderr: 0.024865800211481208
- name: gamma_z.maxwell.ratio_1.bin_57
  value: 0.9837859921504933
  stderr: 0.00577223445592767
- name: density_ratio_z.maxwell.ratio_1.bin_57
  value: 1.924139885805537
  stderr: 0.028379228449903017
- name: gamma_z.maxwell.ratio_1.bin_58
  value: 0.9835113199443155
  stderr: 0.004666635407029697
- name: density_ratio_z.maxwell.ratio_1.bin_58
  value: 1.9888708114089182
  stderr: 0.02711083394633073
- name: gamma_z.maxwell.ratio_1.bin_59
  value: 0.9803738524838901
  stderr: 0.005917769240332971
- name: density_ratio_z.maxwell.ratio_1.bin_59
  value: 2.0708282048309377
  stderr: 0.0267466349795596
- name: gamma_z.maxwell.ratio_1.bin_60
  value: 0.9813053378284261
  stderr: 0.005425616773526653
- name: density_ratio_z.maxwell.ratio_1.bin_60
  value: 2.1648653794659416
  stderr: 0.029575265097580496
- name: gamma_z.maxwell.ratio_1.bin_61
  value: 0.9818092913336646
  stderr: 0.0054147806458540336
- name: density_ratio_z.maxwell.ratio_1.bin_61
  value: 2.239588551507479
  stderr: 0.03213140843546621
- name: gamma_z.maxwell.ratio_1.bin_62
  value: 0.9751539303207084
  stderr: 0.0060134630508903155
- name: density_ratio_z.maxwell.ratio_1.bin_62
  value: 2.314806156638737
  stderr: 0.03537489252558138
- name: gamma_z.maxwell.ratio_1.bin_63
  value: 0.9685895838220984
  stderr: 0.0050537151030743506
- name: density_ratio_z.maxwell.ratio_1.bin_63
  value: 2.3748310340513403
  stderr: 0.03831464730066305
- name: gamma_z.maxwell.ratio_5.bin_0
  value: 0.3848001088223775
  stderr: 0.0021602889371074973
- name: density_ratio_z.maxwell.ratio_5.bin_0
  value: 3.8001456507997613
  stderr: 0.05768258619654216
- name: gamma_z.maxwell.ratio_5.bin_1
  value: 0.430126480577121
  stderr: 0.0026413553908875014
- name: density_ratio_z.maxwell.ratio_5.bin_1
  value: 3.382492983986679
  stderr: 0.046989313634325146
- name: gamma_z.maxwell.ratio_5.bin_2
  value: 0.4974448121486678
  stderr: 0.0036610674600676056
- name: density_ratio_z.maxwell.ratio_5.bin_2
  value: 2.9015959751454763
  stderr: 0.03314954411729222
- name: gamma_z.maxwell.ratio_5.bin_3
  value: 0.556571179986265
  stderr: 0.004391759809147214
- name: density_ratio_z.maxwell.ratio_5.bin_3
  value: 2.5525121652898455
  stderr: 0.029855530768930574
- name: gamma_z.maxwell.ratio_5.bin_4
  value: 0.6010091340134684
  stderr: 0.004636976740669254
- name: density_ratio_z.maxwell.ratio_5.bin_4
  value: 2.3122620290392955
  stderr: 0.026226832848620974
- name: gamma_z.maxwell.ratio_5.bin_5
  value: 0.642131574580536
  stderr: 0.0035444618203819772
- name: density_ratio_z.maxwell.ratio_5.bin_5
  value: 2.1301892148240262
  stderr: 0.024837935777028267
- name: gamma_z.maxwell.ratio_5.bin_6
  value: 0.6727087289528466
  stderr: 0.005418779687483501
- name: density_ratio_z.maxwell.ratio_5.bin_6
  value: 1.9872385379735658
  stderr: 0.018379828911016343
- name: gamma_z.maxwell.ratio_5.bin_7
  value: 0.705499883524119
  stderr: 0.004234465633518576
- name: density_ratio_z.maxwell.ratio_5.bin_7
  value: 1.8403244674108032
  stderr: 0.02321471208447401
- name: gamma_z.maxwell.ratio_5.bin_8
  value: 0.7280080831513567
  stderr: 0.004350063148560648
- name: density_ratio_z.maxwell.ratio_5.bin_8
  value: 1.731047483615979
  stderr: 0.01891477973245604
- name: gamma_z.maxwell.ratio_5.bin_9
  value: 0.7515804762073067
  stderr: 0.004605112600683576
- name: density_ratio_z.maxwell.ratio_5.bin_9
  value: 1.6256458997639587
  stderr: 0.017941984684441976
- name: gamma_z.maxwell.ratio_5.bin_10
  value: 0.7771922548064365
  stderr: 0.0042525083268757195
- name: density_ratio_z.maxwell.ratio_5.bin_10
  value: 1.5236463126574276
  stderr: 0.015225867775493071
- name: gamma_z.maxwell.ratio_5.bin_11
  value: 0.7926130131926963
  stderr: 0.004651018520342192
- name: density_ratio_z.maxwell.ratio_5.bin_11
  value: 1.4487920310429099
  stderr: 0.01309496617971779
- name: gamma_z.maxwell.ratio_5.bin_12
  value: 0.8061109078078204
  stderr: 0.005526369008867966
- name: density_ratio_z.maxwell.ratio_5.bin_12
  value: 1.3822197915484162
  stderr: 0.013583282055528284
- name: gamma_z.maxwell.ratio_5.bin_13
  value: 0.8228361107239529
  stderr: 0.004560088978687034
- name: density_ratio_z.maxwell.ratio_5.bin_13
  value: 1.3210587346816343
  stderr: 0.011838990166977417
- name: gamma_z.maxwell.ratio_5.bin_14
  value: 0.8426824281023425
  stderr: 0.004900723898565681
- name: density_ratio_z.maxwell.ratio_5.bin_14
  value: 1.23987652992089
  stderr: 0.012445632888098267
- name: gamma_z.maxwell.ratio_5.bin_15
  value: 0.8555015146983809
  stderr: 0.004445477553163077
- name: density_ratio_z.maxwell.ratio_5.bin_15
  value: 1.157553703037795
  stderr: 0.010130416814992799
- name: gamma_z.maxwell.ratio_5.bin_16
  value: 0.8635417864997118
  stderr: 0.004541991212132313
- name: density_ratio_z.maxwell.ratio_5.bin_16
  value: 1.0942443897711687
  stderr: 0.009717078329592243
- name: gamma_z.maxwell.ratio_5.bin_17
  value: 0.8684208297343154
  stderr: 0.003987420161420457
- name: density_ratio_z.maxwell.ratio_5.bin_17
  value: 1.0413663552086976
  stderr: 0.00842039226343769
- name: gamma_z.maxwell.ratio_5.bin_18
  value: 0.8719930718551113
  stderr: 0.0038692466287433554
- name: density_ratio_z.maxwell.ratio_5.bin_18
  value: 0.9893941775584411
  stderr: 0.006430208723655094
- name: gamma_z.maxwell.ratio_5.bin_19
  value: 0.8818539667182033
  stderr: 0.003905652654863198
- name: density_ratio_z.maxwell.ratio_5.bin_19
  value: 0.939990664692596
  stderr: 0.005263294251775412
- name: gamma_z.maxwell.ratio_5.bin_20
  value: 0.8827840986887242
  stderr: 0.002446909509822632
- name: density_ratio_z.maxwell.ratio_5.bin_20
  value: 0.8930598366249402
  stderr: 0.006313425595981712
- name: gamma_z.maxwell.ratio_5.bin_21
  value: 0.8896239123347344
  stderr: 0.003426971772950606
- name: density_ratio_z.maxwell.ratio_5.bin_21
  value: 0.8475046014667648
  stderr: 0.006479795026169925
- name: gamma_z.maxwell.ratio_5.bin_22
  value: 0.886338908242461
  stderr: 0.0038338644144088703
- name: density_ratio_z.maxwell.ratio_5.bin_22
  value: 0.8156057399769676
  stderr: 0.005784983026033704
- name: gamma_z.maxwell.ratio_5.bin_23
  value: 0.887879630556782
  stderr: 0.004991425901182622
- name: density_ratio_z.maxwell.ratio_5.bin_23
  value: 0.7765384151364851
  stderr: 0.00604095070672081
- name: gamma_z.maxwell.ratio_5.bin_24
  value: 0.8840480093927038
  stderr: 0.004538271193239123
- name: density_ratio_z.maxwell.ratio_5.bin_24
  value: 0.7509425150677397
  stderr: 0.00561597846523205
- name: gamma_z.maxwell.ratio_5.bin_25
  value: 0.8760871583051225
  stderr: 0.004514784940921122
- name: density_ratio_z.maxwell.ratio_5.bin_25
  value: 0.7282580404364248
  stderr: 0.004898202847101488
- name: gamma_z.maxwell.ratio_5.bin_26
  value: 0.876016999957302
  stderr: 0.004718334730901624
- name: density_ratio_z.maxwell.ratio_5.bin_26
  value: 0.7051576669543301
  stderr: 0.004262129054811604
- name: gamma_z.maxwell.ratio_5.bin_27
  value: 0.8671303544218145
  stderr: 0.0026526862537411626
- name: density_ratio_z.maxwell.ratio_5.bin_27
  value: 0.6924359570439391
  stderr: 0.0034939271037667274
- name: gamma_z.maxwell.ratio_5.bin_28
  value: 0.8669659439854179
  stderr: 0.00392365544378006
- name: density_ratio_z.maxwell.ratio_5.bin_28
  value: 0.6750674132925947
  stderr: 0.003716701865486606
- name: gamma_z.maxwell.ratio_5.bin_29
  value: 0.8617132889308028
  stderr: 0.003277377032051371
- name: density_ratio_z.maxwell.ratio_5.bin_29
  value: 0.6574734390144192
  stderr: 0.002333080387991058
- name: gamma_z.maxwell.ratio_5.bin_30
  value: 0.8644200480573264
  stderr: 0.00364065555360668
- name: density_ratio_z.maxwell.ratio_5.bin_30
  value: 0.6519427160292803
  stderr: 0.0027720546350550857
- name: gamma_z.maxwell.ratio_5.bin_31
  value: 0.8576417954208583
  stderr: 0.002636095593880297
- name: density_ratio_z.maxwell.ratio_5.bin_31
  value: 0.6563249836100307
  stderr: 0.0028256458880942924
- name: gamma_z.maxwell.ratio_5.bin_32
  value: 0.8519590484242157
  stderr: 0.0035989929030983137
- name: density_ratio_z.maxwell.ratio_5.bin_32
  value: 0.6569736778980548
  stderr: 0.004587876937820745
- name: gamma_z.maxwell.ratio_5.bin_33
  value: 0.8549062391894557
  stderr: 0.003971503518297414
- name: density_ratio_z.maxwell.ratio_5.bin_33
  value: 0.6574958874883434
  stderr: 0.004279481954667091
- name: gamma_z.maxwell.ratio_5.bin_34
  value: 0.8596797243290886
  stderr: 0.0028836775286957936
- name: density_ratio_z.maxwell.ratio_5.bin_34
  value: 0.6657891393646397
  stderr: 0.005549383943362981
- name: gamma_z.maxwell.ratio_5.bin_35
  value: 0.8684527526535964
  stderr: 0.002808138647820048
- name: density_ratio_z.maxwell.ratio_5.bin_35
  value: 0.6707435597933809
  stderr: 0.00498766460960504
- name: gamma_z.maxwell.ratio_5.bin_36
  value: 0.8743973505769785
  stderr: 0.004073367440853048
- name: density_ratio_z.maxwell.ratio_5.bin_36
  value: 0.6879903017637533
  stderr: 0.005591284786779648
- name: gamma_z.maxwell.ratio_5.bin_37
  value: 0.8771152201301678
  stderr: 0.002814251740592144
- name: density_ratio_z.maxwell.ratio_5.bin_37
  value: 0.7069980826163248
  stderr: 0.0057905590908753244
- name: gamma_z.maxwell.ratio_5.bin_38
  value: 0.8788200813885634
  stderr: 0.0037622419287816
- name: density_ratio_z.maxwell.ratio_5.bin_38
  value: 0.7272814492011985
  stderr: 0.004380962042146495
- name: gamma_z.maxwell.ratio_5.bin_39
  value: 0.885756322624657
  stderr: 0.0029590805841748
- name: density_ratio_z.maxwell.ratio_5.bin_39
  value: 0.7546955975444223
  stderr: 0.004928331241934924
- name: gamma_z.maxwell.ratio_5.bin_40
  value: 0.8839241835846953
  stderr: 0.003682288761249951
- name: density_ratio_z.maxwell.ratio_5.bin_40
  value: 0.7863708825156484
  stderr: 0.004344731642238864
- name: gamma_z.maxwell.ratio_5.bin_41
  value: 0.8875085121947501
  stderr: 0.003413276600700318
- name: density_ratio_z.maxwell.ratio_5.bin_41
  value: 0.8153294647518067
  stderr: 0.003961529183040346
- name: gamma_z.maxwell.ratio_5.bin_42
  value: 0.8873527217546444
  stderr: 0.002852516771686109
- name: density_ratio_z.maxwell.ratio_5.bin_42
  value: 0.8545500766346478
  stderr: 0.004054045130084945
- name: gamma_z.maxwell.ratio_5.bin_43
  value: 0.8884882425492386
  stderr: 0.0037293573466366877
- name: density_ratio_z.maxwell.ratio_5.bin_43
  value: 0.8941005764078679
  stderr: 0.004835658879909347
- name: gamma_z.maxwell.ratio_5.bin_44
  value: 0.8838231276772798
  stderr: 0.0037452606212271906
- name: density_ratio_z.maxwell.ratio_5.bin_44
  value: 0.9444716995730001
  stderr: 0.005808806319229733
- name: gamma_z.maxwell.ratio_5.bin_45
  value: 0.8772135509802181
  stderr: 0.002553484360663839
- name: density_ratio_z.maxwell.ratio_5.bin_45
  value: 0.9929996071273571
  stderr: 0.006879327465313452
- name: gamma_z.maxwell.ratio_5.bin_46
  value: 0.8645807639465584
  stderr: 0.00391086195442776
- name: density_ratio_z.maxwell.ratio_5.bin_46
  value: 1.0458121909014395
  stderr: 0.006609449393372766
- name: gamma_z.maxwell.ratio_5.bin_47
  value: 0.8636374064080741
  stderr: 0.003193460175257954
- name: density_ratio_z.maxwell.ratio_5.bin_47
  value: 1.094764948704199
  stderr: 0.006307916263515402
- name: gamma_z.maxwell.ratio_5.bin_48
  value: 0.8597788110658162
  stderr: 0.003655111226317896
- name: density_ratio_z.maxwell.ratio_5.bin_48
  value: 1.1498463198363877
  stderr: 0.008681147707843765
- name: gamma_z.maxwell.ratio_5.bin_49
  value: 0.8428607458865374
  stderr: 0.004175149736331715
- name: density_ratio_z.maxwell.ratio_5.bin_49
  value: 1.2329034922550546
  stderr: 0.01070749679743076
- name: gamma_z.maxwell.ratio_5.bin_50
  value: 0.8295688086109002
  stderr: 0.004445331233657713
- name: density_ratio_z.maxwell.ratio_5.bin_50
  value: 1.2972621033298455
  stderr: 0.012276075729980322
- name: gamma_z.maxwell.ratio_5.bin_51
  value: 0.8139248232344317
  stderr: 0.0032619127410803057
- name: density_ratio_z.maxwell.ratio_5.bin_51
  value: 1.3701754518179432
  stderr: 0.012658921895301224
- name: gamma_z.maxwell.ratio_5.bin_52
  value: 0.7949984390352717
  stderr: 0.0034839340670436017
- name: density_ratio_z.maxwell.ratio_5.bin_52
  value: 1.4587595965465674
  stderr: 0.01552818746960979
- name: gamma_z.maxwell.ratio_5.bin_53
  value: 0.778041146031599
  stderr: 0.0035408431873956317
- name: density_ratio_z.maxwell.ratio_5.bin_53
  value: 1.5486376654144824
  stderr: 0.017524639142234188
- name: gamma_z.maxwell.ratio_5.bin_54
  value: 0.755248620901496
  stderr: 0.0035997327105566222
- name: density_ratio_z.maxwell.ratio_5.bin_54
  value: 1.648365365747639
  stderr: 0.01888764988297034
- name: gamma_z.maxwell.ratio_5.bin_55
  value: 0.729064525329627
  stderr: 0.003955915236911618
- name: density_ratio_z.maxwell.ratio_5.bin_55
  value: 1.7425935047556746
  stderr: 0.023266252645249286
- name: gamma_z.maxwell.ratio_5.bin_56
  value: 0.7059587088510916
  stderr: 0.00487360533601898
- name: density_ratio_z.maxwell.ratio_5.bin_56
  value: 1.845941086016339
  stderr: 0.02095089188444754
- name: gamma_z.maxwell.ratio_5.bin_57
  value: 0.6698981594103003
  stderr: 0.0033529912657491866
- name: density_ratio_z.maxwell.ratio_5.bin_57
  value: 1.989097092784578
  stderr: 0.03258598746599123
- name: gamma_z.maxwell.ratio_5.bin_58
  value: 0.638103914346394
  stderr: 0.0036281078459513894
- name: density_ratio_z.maxwell.ratio_5.bin_58
  value: 2.127861236416498
  stderr: 0.031307611375156044
- name: gamma_z.maxwell.ratio_5.bin_59
  value: 0.5915369089124849
  stderr: 0.0031540582881107596
- name: density_ratio_z.maxwell.ratio_5.bin_59
  value: 2.348083047057509
  stderr: 0.03429210365262482
- name: gamma_z.maxwell.ratio_5.bin_60
  value: 0.5544800106654815
  stderr: 0.0019508773528832894
- name: density_ratio_z.maxwell.ratio_5.bin_60
  value: 2.554585367723834
  stderr: 0.04604296883899446
- name: gamma_z.maxwell.ratio_5.bin_61
  value: 0.5001801150373172
  stderr: 0.0028122322129573558
- name: density_ratio_z.maxwell.ratio_5.bin_61
  value: 2.857378200001891
  stderr: 0.052639687220820144
- name: gamma_z.maxwell.ratio_5.bin_62
  value: 0.430708923482825
  stderr: 0.0024497652634200046
- name: density_ratio_z.maxwell.ratio_5.bin_62
  value: 3.329385577866809
  stderr: 0.06053895440503191
- name: gamma_z.maxwell.ratio_5.bin_63
  value: 0.3862595355154061
  stderr: 0.0027286271688212187
- name: density_ratio_z.maxwell.ratio_5.bin_63
  value: 3.762197022006281
  stderr: 0.06669967558550065
- name: gamma_z.maxwell.ratio_25.bin_0
  value: 0.15737480991934308
  stderr: 0.000879165363726301
- name: density_ratio_z.maxwell.ratio_25.bin_0
  value: 5.193963161274789
  stderr: 0.060709017762006184
- name: gamma_z.maxwell.ratio_25.bin_1
  value: 0.21119076618910124
  stderr: 0.0014330151912837446
- name: density_ratio_z.maxwell.ratio_25.bin_1
  value: 3.7447313575300303
  stderr: 0.04479934464507277
- name: gamma_z.maxwell.ratio_25.bin_2
  value: 0.2882177598707885
  stderr: 0.0012035061431934426
- name: density_ratio_z.maxwell.ratio_25.bin_2
  value: 2.796020141727934
  stderr: 0.026092444395779128
- name: gamma_z.maxwell.ratio_25.bin_3
  value: 0.3501664908302379
  stderr: 0.0015931187604968618
- name: density_ratio_z.maxwell.ratio_25.bin_3
  value: 2.373618535716519
  stderr: 0.020855964380295026
- name: gamma_z.maxwell.ratio_25.bin_4
  value: 0.4046041133092497
  stderr: 0.002076876197184761
- name: density_ratio_z.maxwell.ratio_25.bin_4
  value: 2.092276529784031
  stderr: 0.016188339823843247
- name: gamma_z.maxwell.ratio_25.bin_5
  value: 0.4532258392820036
  stderr: 0.002702190865568452
- name: density_ratio_z.maxwell.ratio_25.bin_5
  value: 1.8775725705274509
  stderr: 0.013064684594227962
- name: gamma_z.maxwell.ratio_25.bin_6
  value: 0.4980831849013778
  stderr: 0.0030937994510270165
- name: density_ratio_z.maxwell.ratio_25.bin_6
  value: 1.722668500795567
  stderr: 0.010282434056914959
- name: gamma_z.maxwell.ratio_25.bin_7
  value: 0.5387460571607704
  stderr: 0.002894366760954433
- name: density_ratio_z.maxwell.ratio_25.bin_7
  value: 1.5772820660774014
  stderr: 0.010458250886049864
- name: gamma_z.maxwell.ratio_25.bin_8
  value: 0.5794047745571318
  stderr: 0.002882395525132154
- name: density_ratio_z.maxwell.ratio_25.bin_8
  value: 1.4752462591190327
  stderr: 0.011149009486209381
- name: gamma_z.maxwell.ratio_25.bin_9
  value: 0.6143483244067129
  stderr: 0.00370344424342889
- name: density_ratio_z.maxwell.ratio_25.bin_9
  value: 1.3801848802777195
  stderr: 0.01069667746500823
- name: gamma_z.maxwell.ratio_25.bin_10
  value: 0.6455522123666334
  stderr: 0.003845969165020119
- name: density_ratio_z.maxwell.ratio_25.bin_10
  value: 1.2887059380259018
  stderr: 0.011478557822936787
- name: gamma_z.maxwell.ratio_25.bin_11
  value: 0.6743930392667569
  stderr: 0.004018268384187257
- name: density_ratio_z.maxwell.ratio_25.bin_11
  value: 1.2191482354755774
  stderr: 0.011443430358975363
- name: gamma_z.maxwell.ratio_25.bin_12
  value: 0.6965550116704492
  stderr: 0.005031861258502167
- name: density_ratio_z.maxwell.ratio_25.bin_12
  value: 1.1569438689488432
  stderr: 0.01138767776900197
- name: gamma_z.maxwell.ratio_25.bin_13
  value: 0.721519437118691
  stderr: 0.003842732457557594
- name: density_ratio_z.maxwell.ratio_25.bin_13
  value: 1.0950122647853042
  stderr: 0.008388145433657498
- name: gamma_z.maxwell.ratio_25.bin_14
  value: 0.7429655686312842
  stderr: 0.0034393613147138285
- name: density_ratio_z.maxwell.ratio_25.bin_14
  value: 1.0403637379343307
  stderr: 0.007005993641837546
- name: gamma_z.maxwell.ratio_25.bin_15
  value: 0.7592745147677241
  stderr: 0.0037813605012357063
- name: density_ratio_z.maxwell.ratio_25.bin_15
  value: 0.9964143540579959
  stderr: 0.007135342663246334
- name: gamma_z.maxwell.ratio_25.bin_16
  value: 0.7746411515452672
  stderr: 0.004184185834468503
- name: density_ratio_z.maxwell.ratio_25.bin_16
  value: 0.9451185368662589
  stderr: 0.006472903049539143
- name: gamma_z.maxwell.ratio_25.bin_17
  value: 0.7857579763036877
  stderr: 0.0031546770221223767
- name: density_ratio_z.maxwell.ratio_25.bin_17
  value: 0.9058416881840242
  stderr: 0.0052927922877121876
- name: gamma_z.maxwell.ratio_25.bin_18
  value: 0.7996883428227711
  stderr: 0.0030506108320173773
- name: density_ratio_z.maxwell.ratio_25.bin_18
  value: 0.8715678730118085
  stderr: 0.00484604556634573
- name: gamma_z.maxwell.ratio_25.bin_19
  value: 0.8111472492164545
  stderr: 0.0034218424418019588
- name: density_ratio_z.maxwell.ratio_25.bin_19
  value: 0.8436491772325326
  stderr: 0.005477676014670116
- name: gamma_z.maxwell.ratio_25.bin_20
  value: 0.8153762163978926
  stderr: 0.003251294006531347
- name: density_ratio_z.maxwell.ratio_25.bin_20
  value: 0.8178962162492648
  stderr: 0.006277210125529848
- name: gamma_z.maxwell.ratio_25.bin_21
  value: 0.8205633651827631
  stderr: 0.004138893775906801
- name: density_ratio_z.maxwell.ratio_25.bin_21
  value: 0.7877109346985657
  stderr: 0.006080271343570051
- name: gamma_z.maxwell.ratio_25.bin_22
  value: 0.8179819325502937
  stderr: 0.0035544351948956646
- name: density_ratio_z.maxwell.ratio_25.bin_22
  value: 0.7706774075491919
  stderr: 0.005226067371203679
- name: gamma_z.maxwell.ratio_25.bin_23
  value: 0.824050034821562
  stderr: 0.0027520036069537115
- name: density_ratio_z.maxwell.ratio_25.bin_23
  value: 0.7498986249794218
  stderr: 0.00494118975208285
- name: gamma_z.maxwell.ratio_25.bin_24
  value: 0.82783337948982
  stderr: 0.003191467948844967
- name: density_ratio_z.maxwell.ratio_25.bin_24
  value: 0.7260854970499422
  stderr: 0.0047238176423568595
- name: gamma_z.maxwell.ratio_25.bin_25
  value: 0.827191730355623
  stderr: 0.0038883427554091466
- name: density_ratio_z.maxwell.ratio_25.bin_25
  value: 0.7081040452721844
  stderr: 0.00408554957782491
- name: gamma_z.maxwell.ratio_25.bin_26
  value: 0.8296267800670167
  stderr: 0.0036675061817141347
- name: density_ratio_z.maxwell.ratio_25.bin_26
  value: 0.6928163577301973
  stderr: 0.003774836511590848
- name: gamma_z.maxwell.ratio_25.bin_27
  value: 0.8302132442965919
  stderr: 0.003829833862419219
- name: density_ratio_z.maxwell.ratio_25.bin_27
  value: 0.6782423602040649
  stderr: 0.004589421599411691
- name: gamma_z.maxwell.ratio_25.bin_28
  value: 0.8312162840054903
  stderr: 0.003044354377495717
- name: density_ratio_z.maxwell.ratio_25.bin_28
  value: 0.6679711408871578
  stderr: 0.004108604885956177
- name: gamma_z.maxwell.ratio_25.bin_29
  value: 0.8294935125657336
  stderr: 0.00340501741291308
- name: density_ratio_z.maxwell.ratio_25.bin_29
  value: 0.6610670429205906
  stderr: 0.004373060529814538
- name: gamma_z.maxwell.ratio_25.bin_30
  value: 0.8309738142236711
  stderr: 0.0037008003014118336
- name: density_ratio_z.maxwell.ratio_25.bin_30
  value: 0.6586544155744306
  stderr: 0.0040119196502323914
- name: gamma_z.maxwell.ratio_25.bin_31
  value: 0.8356841979823195
  stderr: 0.0024567483119780765
- name: density_ratio_z.maxwell.ratio_25.bin_31
  value: 0.6508919515766833
  stderr: 0.0042043755929221435
- name: gamma_z.maxwell.ratio_25.bin_32
  value: 0.8341199849135219
  stderr: 0.0027226208768874596
- name: density_ratio_z.maxwell.ratio_25.bin_32
  value: 0.6561248898206508
  stderr: 0.003910876256555734
- name: gamma_z.maxwell.ratio_25.bin_33
  value: 0.8347349529281128
  stderr: 0.0027076392053298906
- name: density_ratio_z.maxwell.ratio_25.bin_33
  value: 0.6598901748785749
  stderr: 0.004588558928639839
- name: gamma_z.maxwell.ratio_25.bin_34
  value: 0.8329111725071325
  stderr: 0.003321036309213479
- name: density_ratio_z.maxwell.ratio_25.bin_34
  value: 0.660170000430279
  stderr: 0.002578268802481383
- name: gamma_z.maxwell.ratio_25.bin_35
  value: 0.8337318233793015
  stderr: 0.003057409094414122
- name: density_ratio_z.maxwell.ratio_25.bin_35
  value: 0.6625691711294456
  stderr: 0.002923733014675771
- name: gamma_z.maxwell.ratio_25.bin_36
  value: 0.8360030435034503
  stderr: 0.0037945734833072986
- name: density_ratio_z.maxwell.ratio_25.bin_36
  value: 0.6700086925322477
  stderr: 0.003344478509612331
- name: gamma_z.maxwell.ratio_25.bin_37
  value: 0.8369140294070307
  stderr: 0.003394847136951369
- name: density_ratio_z.maxwell.ratio_25.bin_37
  value: 0.6822163651909843
  stderr: 0.0037939813020445804
- name: gamma_z.maxwell.ratio_25.bin_38
  value: 0.8315555448349814
  stderr: 0.0028946277808896835
- name: density_ratio_z.maxwell.ratio_25.bin_38
  value: 0.7006571275969593
  stderr: 0.004692474980321943
- name: gamma_z.maxwell.ratio_25.bin_39
  value: 0.8343801606998954
  stderr: 0.002343479202671541
- name: density_ratio_z.maxwell.ratio_25.bin_39
  value: 0.7154232773800514
  stderr: 0.0038144473273601398
- name: gamma_z.maxwell.ratio_25.bin_40
  value: 0.832227590466065
  stderr: 0.003937813147263314
- name: density_ratio_z.maxwell.ratio_25.bin_40
  value: 0.7342567147500862
  stderr: 0.004726743893758909
- name: gamma_z.maxwell.ratio_25.bin_41
  value: 0.8328435038354433
  stderr: 0.003882681064599085
- name: density_ratio_z.maxwell.ratio_25.bin_41
  value: 0.7519439210768272
  stderr: 0.003989825040777066
- name: gamma_z.maxwell.ratio_25.bin_42
  value: 0.8263049259015888
  stderr: 0.004994634340106903
- name: density_ratio_z.maxwell.ratio_25.bin_42
  value: 0.7767289158870251
  stderr: 0.00539478048103455
- name: gamma_z.maxwell.ratio_25.bin_43
  value: 0.8190836618846387
  stderr: 0.00450102415353622
- name: density_ratio_z.maxwell.ratio_25.bin_43
  value: 0.8068363728571252
  stderr: 0.0062459654990804445
- name: gamma_z.maxwell.ratio_25.bin_44
  value: 0.8160083793077201
  stderr: 0.00401256035267096
- name: density_ratio_z.maxwell.ratio_25.bin_44
  value: 0.8323712899212606
  stderr: 0.004802475050502204
- name: gamma_z.maxwell.ratio_25.bin_45
  value: 0.8020178809340534
  stderr: 0.003505957774110704
- name: density_ratio_z.maxwell.ratio_25.bin_45
  value: 0.8694691837117647
  stderr: 0.004555430116315076
- name: gamma_z.maxwell.ratio_25.bin_46
  value: 0.7880652072917648
  stderr: 0.0026017957444049917
- name: density_ratio_z.maxwell.ratio_25.bin_46
  value: 0.9042961808782862
  stderr: 0.0057685425362471975
- name: gamma_z.maxwell.ratio_25.bin_47
  value: 0.7717623546637576
  stderr: 0.0031313292053137994
- name: density_ratio_z.maxwell.ratio_25.bin_47
  value: 0.9518700153117563
  stderr: 0.005625838353055006
- name: gamma_z.maxwell.ratio_25.bin_48
  value: 0.7608618047095648
  stderr: 0.0027945778676590725
- name: density_ratio_z.maxwell.ratio_25.bin_48
  value: 0.9931721158004204
  stderr: 0.004767506154635426
- name: gamma_z.maxwell.ratio_25.bin_49
  value: 0.741284748723643
  stderr: 0.0025737847050387756
- name: density_ratio_z.maxwell.ratio_25.bin_49
  value: 1.040194919868976
  stderr: 0.005874361562339987
- name: gamma_z.maxwell.ratio_25.bin_50
  value: 0.7221719004941449
  stderr: 0.0025284018855475975
- name: density_ratio_z.maxwell.ratio_25.bin_50
  value: 1.088664245862148
  stderr: 0.009222960825288406
- name: gamma_z.maxwell.ratio_25.bin_51
  value: 0.6940196796645366
  stderr: 0.003444511962418384
- name: density_ratio_z.maxwell.ratio_25.bin_51
  value: 1.1486913435265493
  stderr: 0.00893720287904415
- name: gamma_z.maxwell.ratio_25.bin_52
  value: 0.6661798410882753
  stderr: 0.003072676465230964
- name: density_ratio_z.maxwell.ratio_25.bin_52
  value: 1.2147313675125402
  stderr: 0.009470862737064866
- name: gamma_z.maxwell.ratio_25.bin_53
  value: 0.6406490147030117
  stderr: 0.0031650709301907012
- name: density_ratio_z.maxwell.ratio_25.bin_53
  value: 1.2848007465794915
  stderr: 0.008954431090178109
- name: gamma_z.maxwell.ratio_25.bin_54
  value: 0.6085726078298614
  stderr: 0.0036167842660459366
- name: density_ratio_z.maxwell.ratio_25.bin_54
  value: 1.3690605060972068
  stderr: 0.005435936919997987
- name: gamma_z.maxwell.ratio_25.bin_55
  value: 0.5728788715368602
  stderr: 0.0033251570487856487
- name: density_ratio_z.maxwell.ratio_25.bin_55
  value: 1.4744854857670346
  stderr: 0.010624383185606942
- name: gamma_z.maxwell.ratio_25.bin_56
  value: 0.5309032685724276
  stderr: 0.003531627389689006
- name: density_ratio_z.maxwell.ratio_25.bin_56
  value: 1.5934458931357174
  stderr: 0.009028229291325096
- name: gamma_z.maxwell.ratio_25.bin_57
  value: 0.4929738536214901
  stderr: 0.0022093048910410604
- name: density_ratio_z.maxwell.ratio_25.bin_57
  value: 1.7201981700989053
  stderr: 0.010271277752845497
- name: gamma_z.maxwell.ratio_25.bin_58
  value: 0.4513098536109921
  stderr: 0.0019925336579967915
- name: density_ratio_z.maxwell.ratio_25.bin_58
  value: 1.8732994582827387
  stderr: 0.010732784033553763
- name: gamma_z.maxwell.ratio_25.bin_59
  value: 0.4039964673710475
  stderr: 0.002680482092289048
- name: density_ratio_z.maxwell.ratio_25.bin_59
  value: 2.0669048908369216
  stderr: 0.016095522033161423
- name: gamma_z.maxwell.ratio_25.bin_60
  value: 0.3518839241531413
  stderr: 0.002206244694233291
- name: density_ratio_z.maxwell.ratio_25.bin_60
  value: 2.3391390644221386
  stderr: 0.021889796561481937
- name: gamma_z.maxwell.ratio_25.bin_61
  value: 0.28993099914728465
  stderr: 0.0018231304716197286
- name: density_ratio_z.maxwell.ratio_25.bin_61
  value: 2.7637339074101286
  stderr: 0.026862428249740337
- name: gamma_z.maxwell.ratio_25.bin_62
  value: 0.21224129067451522
  stderr: 0.0013704703230722481
- name: density_ratio_z.maxwell.ratio_25.bin_62
  value: 3.6762391318894587
  stderr: 0.04591013771965416
- name: gamma_z.maxwell.ratio_25.bin_63
  value: 0.15714407840528086
  stderr: 0.0008109162705007084
- name: density_ratio_z.maxwell.ratio_25.bin_63
  value: 5.120501140707915
  stderr: 0.05767378780586886
