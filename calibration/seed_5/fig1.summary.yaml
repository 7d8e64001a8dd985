target: fig1
quality: paper
seed: 14102857353013038444
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 16
scene: paper/scenes/fig1.yaml
overrides:
- seed=14102857353013038444
geometry:
  bins: 32.0
  energy_ratios:
  - 1.0
  - 5.0
  - 25.0
  lx: 48.0
  lz: 32.0
statistics:
- name: bulk_gamma.gaussian.ratio_1
  value: 0.9098384914267855
  stderr: 0.001829471375192688
  headline: true
- name: centre_gamma.gaussian.ratio_1
  value: 0.9020199980110724
  stderr: 0.002703168688547015
  headline: true
- name: pooled_central_gamma.gaussian.ratio_1
  value: 0.9119041369787482
  stderr: 0.0018262934596064565
- name: stationarity_z.bulk_gamma.gaussian.ratio_1
  value: 0.4459786487903567
  stderr: 1.0
- name: stationarity_z.centre_gamma.gaussian.ratio_1
  value: 0.055725905536363286
  stderr: 1.0
- name: stationarity_z.wall_gamma.gaussian.ratio_1
  value: 1.859315581984436
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.gaussian.ratio_1
  value: 0.2948317847629556
  stderr: 1.0
- name: emission_energy_over_heating.a.gaussian.ratio_1
  value: 1.9999805300995113
  stderr: 0.0032928497437409586
- name: wall_power.a.gaussian.ratio_1
  value: 2.216567721662566
  stderr: 0.00802531938186988
- name: emission_energy_over_heating.b.gaussian.ratio_1
  value: 2.00155987204787
  stderr: 0.006240740623946324
- name: wall_power.b.gaussian.ratio_1
  value: 0.8100153188703779
  stderr: 0.007756137632721802
- name: emission_energy_over_heating_exact.gaussian.ratio_1
  value: 2.0
  stderr: 0.0
- name: wall_gamma.gaussian.ratio_1
  value: 0.9344766135009707
  stderr: 0.003154883253055821
  headline: true
- name: bulk_dome.gaussian.ratio_1
  value: -0.014260761838876701
  stderr: 0.0017921975389418464
- name: wall_to_bulk_change.gaussian.ratio_1
  value: -0.024638122074185143
  stderr: 0.004156068649416832
- name: bulk_dome_over_wall_change.gaussian.ratio_1
  value: 0.5788087986550958
  stderr: 0.12868785463037688
- name: wall_nearer_heating_ratio_than_bulk.gaussian.ratio_1
  value: 0.024638122074185143
  stderr: 0.004156068649416832
- name: wall_density_ratio.gaussian.ratio_1
  value: 1.33131954213308
  stderr: 0.00871525932241484
- name: centre_density_ratio.gaussian.ratio_1
  value: 0.8631125702774658
  stderr: 0.004447431545121559
  headline: true
- name: bulk_gamma.gaussian.ratio_5
  value: 0.8187980834227192
  stderr: 0.0017199573571829382
  headline: true
- name: centre_gamma.gaussian.ratio_5
  value: 0.8297922960019277
  stderr: 0.002063170956705042
  headline: true
- name: pooled_central_gamma.gaussian.ratio_5
  value: 0.8196467546184739
  stderr: 0.001691775823985771
- name: stationarity_z.bulk_gamma.gaussian.ratio_5
  value: -0.17423001628690654
  stderr: 1.0
- name: stationarity_z.centre_gamma.gaussian.ratio_5
  value: 0.12047774065697289
  stderr: 1.0
- name: stationarity_z.wall_gamma.gaussian.ratio_5
  value: 1.371148101975246
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.gaussian.ratio_5
  value: -0.8939881593497657
  stderr: 1.0
- name: emission_energy_over_heating.a.gaussian.ratio_5
  value: 2.0041152703344225
  stderr: 0.002563042257970816
- name: wall_power.a.gaussian.ratio_5
  value: -0.1073685728799393
  stderr: 0.022713013389204496
- name: emission_energy_over_heating.b.gaussian.ratio_5
  value: 1.9977369383052792
  stderr: 0.005212359181876631
- name: wall_power.b.gaussian.ratio_5
  value: 9.47504827301642
  stderr: 0.05551825982292252
- name: emission_energy_over_heating_exact.gaussian.ratio_5
  value: 2.0
  stderr: 0.0
- name: wall_gamma.gaussian.ratio_5
  value: 0.3381458234752387
  stderr: 0.0013262491535252596
  headline: true
- name: bulk_dome.gaussian.ratio_5
  value: 0.021256098219605724
  stderr: 0.002119895909497345
- name: wall_to_bulk_change.gaussian.ratio_5
  value: 0.4806522599474805
  stderr: 0.0021444009486329186
- name: bulk_dome_over_wall_change.gaussian.ratio_5
  value: 0.04422344383011601
  stderr: 0.0043851602210016735
- name: wall_nearer_heating_ratio_than_bulk.gaussian.ratio_5
  value: 0.48065225994748045
  stderr: 0.0021444009486328765
- name: wall_density_ratio.gaussian.ratio_5
  value: 2.1968090699123928
  stderr: 0.013387298146000991
- name: centre_density_ratio.gaussian.ratio_5
  value: 0.8148868529209294
  stderr: 0.0046234667356521006
  headline: true
- name: bulk_gamma.gaussian.ratio_25
  value: 0.7590502537793452
  stderr: 0.0013289667212450329
  headline: true
- name: centre_gamma.gaussian.ratio_25
  value: 0.7843018185939968
  stderr: 0.002885139843453172
  headline: true
- name: pooled_central_gamma.gaussian.ratio_25
  value: 0.7586068174219556
  stderr: 0.0013143155258579905
- name: stationarity_z.bulk_gamma.gaussian.ratio_25
  value: 0.6241233124617966
  stderr: 1.0
- name: stationarity_z.centre_gamma.gaussian.ratio_25
  value: 0.46721895725876883
  stderr: 1.0
- name: stationarity_z.wall_gamma.gaussian.ratio_25
  value: 0.7467606610507276
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.gaussian.ratio_25
  value: -0.2419786841142723
  stderr: 1.0
- name: emission_energy_over_heating.a.gaussian.ratio_25
  value: 1.9991221991538761
  stderr: 0.002550275780013333
- name: wall_power.a.gaussian.ratio_25
  value: -40.24767265283778
  stderr: 0.25288903613418706
- name: emission_energy_over_heating.b.gaussian.ratio_25
  value: 1.9923777517123433
  stderr: 0.005673496756799904
- name: wall_power.b.gaussian.ratio_25
  value: 111.10008113998201
  stderr: 0.5913951669113655
- name: emission_energy_over_heating_exact.gaussian.ratio_25
  value: 2.0
  stderr: 0.0
- name: wall_gamma.gaussian.ratio_25
  value: 0.13589140086310014
  stderr: 0.0004406642267906693
  headline: true
- name: bulk_dome.gaussian.ratio_25
  value: 0.04422310069930824
  stderr: 0.002305634159283978
- name: wall_to_bulk_change.gaussian.ratio_25
  value: 0.6231588529162451
  stderr: 0.0014899080941832947
- name: bulk_dome_over_wall_change.gaussian.ratio_25
  value: 0.07096601531431986
  stderr: 0.003631691785926906
- name: wall_nearer_heating_ratio_than_bulk.gaussian.ratio_25
  value: 0.6231588529162451
  stderr: 0.0014899080941833415
- name: wall_density_ratio.gaussian.ratio_25
  value: 3.425685584636744
  stderr: 0.013246147065302805
- name: centre_density_ratio.gaussian.ratio_25
  value: 0.747344315245066
  stderr: 0.0038978617525747368
  headline: true
- name: bulk_gamma_spread.gaussian.ratio_5_minus_ratio_1
  value: -0.09104040800406632
  stderr: 0.002511019478852592
- name: bulk_gamma_spread.gaussian.ratio_25_minus_ratio_5
  value: -0.059747829643373995
  stderr: 0.0021735698416900455
- name: gamma_z.gaussian.ratio_1.bin_0
  value: 0.9373402790952996
  stderr: 0.006326865702547706
- name: density_ratio_z.gaussian.ratio_1.bin_0
  value: 1.3222659453988976
  stderr: 0.01977796722873621
- name: gamma_z.gaussian.ratio_1.bin_1
  value: 0.9368266790613176
  stderr: 0.005257084453374249
- name: density_ratio_z.gaussian.ratio_1.bin_1
  value: 1.2779512742760537
  stderr: 0.016375084133072284
- name: gamma_z.gaussian.ratio_1.bin_2
  value: 0.9312592876524284
  stderr: 0.004254018860470372
- name: density_ratio_z.gaussian.ratio_1.bin_2
  value: 1.21794746356252
  stderr: 0.012870719197455027
- name: gamma_z.gaussian.ratio_1.bin_3
  value: 0.9281133025802166
  stderr: 0.003783972632268539
- name: density_ratio_z.gaussian.ratio_1.bin_3
  value: 1.168272478089364
  stderr: 0.012025160509188934
- name: gamma_z.gaussian.ratio_1.bin_4
  value: 0.9302286766923077
  stderr: 0.0036196147209512945
- name: density_ratio_z.gaussian.ratio_1.bin_4
  value: 1.1195674172053647
  stderr: 0.011419320762987652
- name: gamma_z.gaussian.ratio_1.bin_5
  value: 0.9262988130452505
  stderr: 0.004161063385372683
- name: density_ratio_z.gaussian.ratio_1.bin_5
  value: 1.0784481693191552
  stderr: 0.010505546529171302
- name: gamma_z.gaussian.ratio_1.bin_6
  value: 0.927727646406501
  stderr: 0.003515991891493545
- name: density_ratio_z.gaussian.ratio_1.bin_6
  value: 1.0395295058802345
  stderr: 0.0077284731568047875
- name: gamma_z.gaussian.ratio_1.bin_7
  value: 0.9210919209809295
  stderr: 0.0029033536572070405
- name: density_ratio_z.gaussian.ratio_1.bin_7
  value: 1.0033028652369884
  stderr: 0.007839259739336683
- name: gamma_z.gaussian.ratio_1.bin_8
  value: 0.9226895762028511
  stderr: 0.002793007663963156
- name: density_ratio_z.gaussian.ratio_1.bin_8
  value: 0.9656689229670895
  stderr: 0.006827534294323422
- name: gamma_z.gaussian.ratio_1.bin_9
  value: 0.9152741098947209
  stderr: 0.0037573993087582445
- name: density_ratio_z.gaussian.ratio_1.bin_9
  value: 0.9374975725558057
  stderr: 0.005803980808821835
- name: gamma_z.gaussian.ratio_1.bin_10
  value: 0.9107588880528704
  stderr: 0.0028700658385351603
- name: density_ratio_z.gaussian.ratio_1.bin_10
  value: 0.9177717565203308
  stderr: 0.004432556031992832
- name: gamma_z.gaussian.ratio_1.bin_11
  value: 0.9074707704964967
  stderr: 0.0029668742781684253
- name: density_ratio_z.gaussian.ratio_1.bin_11
  value: 0.8976670467130503
  stderr: 0.005087494608906632
- name: gamma_z.gaussian.ratio_1.bin_12
  value: 0.9058339631947057
  stderr: 0.003883748315028925
- name: density_ratio_z.gaussian.ratio_1.bin_12
  value: 0.8875490305689733
  stderr: 0.005982439033970231
- name: gamma_z.gaussian.ratio_1.bin_13
  value: 0.9027432744906908
  stderr: 0.0033085309092200886
- name: density_ratio_z.gaussian.ratio_1.bin_13
  value: 0.8784324338199806
  stderr: 0.005510598114485534
- name: gamma_z.gaussian.ratio_1.bin_14
  value: 0.902963321881495
  stderr: 0.0032695030506130697
- name: density_ratio_z.gaussian.ratio_1.bin_14
  value: 0.8674479558841892
  stderr: 0.004399377669500433
- name: gamma_z.gaussian.ratio_1.bin_15
  value: 0.8996081059755006
  stderr: 0.0038541601180835214
- name: density_ratio_z.gaussian.ratio_1.bin_15
  value: 0.863100171792946
  stderr: 0.004437313048517532
- name: gamma_z.gaussian.ratio_1.bin_16
  value: 0.9010887049368516
  stderr: 0.003465270948702837
- name: density_ratio_z.gaussian.ratio_1.bin_16
  value: 0.8631249831631715
  stderr: 0.005117204887048347
- name: gamma_z.gaussian.ratio_1.bin_17
  value: 0.9044198592504424
  stderr: 0.00334952126974565
- name: density_ratio_z.gaussian.ratio_1.bin_17
  value: 0.8671664087430512
  stderr: 0.00610510625485496
- name: gamma_z.gaussian.ratio_1.bin_18
  value: 0.9020942802953755
  stderr: 0.002978692158763224
- name: density_ratio_z.gaussian.ratio_1.bin_18
  value: 0.8782514353568157
  stderr: 0.005333181849369112
- name: gamma_z.gaussian.ratio_1.bin_19
  value: 0.9029133740337161
  stderr: 0.0027955815345869234
- name: density_ratio_z.gaussian.ratio_1.bin_19
  value: 0.8896387670557517
  stderr: 0.006136868577268978
- name: gamma_z.gaussian.ratio_1.bin_20
  value: 0.9128720309984361
  stderr: 0.003240869871718206
- name: density_ratio_z.gaussian.ratio_1.bin_20
  value: 0.8977322512967849
  stderr: 0.006291259979416869
- name: gamma_z.gaussian.ratio_1.bin_21
  value: 0.9230890019816004
  stderr: 0.003969245851587757
- name: density_ratio_z.gaussian.ratio_1.bin_21
  value: 0.9167077233318012
  stderr: 0.005659254548961606
- name: gamma_z.gaussian.ratio_1.bin_22
  value: 0.9191658447797791
  stderr: 0.004752073990104714
- name: density_ratio_z.gaussian.ratio_1.bin_22
  value: 0.9489673697608592
  stderr: 0.00761875894759321
- name: gamma_z.gaussian.ratio_1.bin_23
  value: 0.9244307563630356
  stderr: 0.003024209219704371
- name: density_ratio_z.gaussian.ratio_1.bin_23
  value: 0.9715128963578223
  stderr: 0.006158087509422954
- name: gamma_z.gaussian.ratio_1.bin_24
  value: 0.9303609997641071
  stderr: 0.0039804240260140015
- name: density_ratio_z.gaussian.ratio_1.bin_24
  value: 1.0057301942559913
  stderr: 0.008319699485220057
- name: gamma_z.gaussian.ratio_1.bin_25
  value: 0.9238362127623546
  stderr: 0.0031151903292278523
- name: density_ratio_z.gaussian.ratio_1.bin_25
  value: 1.0438674347703474
  stderr: 0.007786762661953166
- name: gamma_z.gaussian.ratio_1.bin_26
  value: 0.9222502788714476
  stderr: 0.004998195868730075
- name: density_ratio_z.gaussian.ratio_1.bin_26
  value: 1.090842664633323
  stderr: 0.007431577456849638
- name: gamma_z.gaussian.ratio_1.bin_27
  value: 0.9237900673819462
  stderr: 0.004163358158116917
- name: density_ratio_z.gaussian.ratio_1.bin_27
  value: 1.1369179747164473
  stderr: 0.00778317462349589
- name: gamma_z.gaussian.ratio_1.bin_28
  value: 0.9201344126859079
  stderr: 0.004717455126950332
- name: density_ratio_z.gaussian.ratio_1.bin_28
  value: 1.186099987843657
  stderr: 0.009305857770532533
- name: gamma_z.gaussian.ratio_1.bin_29
  value: 0.9220619402111038
  stderr: 0.004443716202988506
- name: density_ratio_z.gaussian.ratio_1.bin_29
  value: 1.2417614698429178
  stderr: 0.011326770415213848
- name: gamma_z.gaussian.ratio_1.bin_30
  value: 0.9332845249994859
  stderr: 0.002208129909965149
- name: density_ratio_z.gaussian.ratio_1.bin_30
  value: 1.2941614522815355
  stderr: 0.009665838935749767
- name: gamma_z.gaussian.ratio_1.bin_31
  value: 0.9313963784973794
  stderr: 0.005727922349854919
- name: density_ratio_z.gaussian.ratio_1.bin_31
  value: 1.3404920431440064
  stderr: 0.010874857854405656
- name: gamma_z.gaussian.ratio_5.bin_0
  value: 0.3366156247859585
  stderr: 0.0019159187233501246
- name: density_ratio_z.gaussian.ratio_5.bin_0
  value: 2.1853018501117787
  stderr: 0.02226397868790506
- name: gamma_z.gaussian.ratio_5.bin_1
  value: 0.4537025889334274
  stderr: 0.001221360852022984
- name: density_ratio_z.gaussian.ratio_5.bin_1
  value: 1.6395315712022074
  stderr: 0.011945916863902855
- name: gamma_z.gaussian.ratio_5.bin_2
  value: 0.5627253697033093
  stderr: 0.002011591091612093
- name: density_ratio_z.gaussian.ratio_5.bin_2
  value: 1.3392864306728456
  stderr: 0.009260194255733543
- name: gamma_z.gaussian.ratio_5.bin_3
  value: 0.6291534932713907
  stderr: 0.0028979577636531148
- name: density_ratio_z.gaussian.ratio_5.bin_3
  value: 1.1989554640563809
  stderr: 0.009530684565403642
- name: gamma_z.gaussian.ratio_5.bin_4
  value: 0.6820223109870537
  stderr: 0.00323702987626184
- name: density_ratio_z.gaussian.ratio_5.bin_4
  value: 1.102720454592394
  stderr: 0.007761344798715254
- name: gamma_z.gaussian.ratio_5.bin_5
  value: 0.7211879866232982
  stderr: 0.003089356270077256
- name: density_ratio_z.gaussian.ratio_5.bin_5
  value: 1.0357115362005087
  stderr: 0.006268612267201478
- name: gamma_z.gaussian.ratio_5.bin_6
  value: 0.7493100096371423
  stderr: 0.0031308656485279475
- name: density_ratio_z.gaussian.ratio_5.bin_6
  value: 0.9823656961186988
  stderr: 0.0046399343739065135
- name: gamma_z.gaussian.ratio_5.bin_7
  value: 0.7721381776641736
  stderr: 0.0024148192766106726
- name: density_ratio_z.gaussian.ratio_5.bin_7
  value: 0.9374260225838792
  stderr: 0.004105178803294586
- name: gamma_z.gaussian.ratio_5.bin_8
  value: 0.7866614611938252
  stderr: 0.002639656148811075
- name: density_ratio_z.gaussian.ratio_5.bin_8
  value: 0.9072294393031392
  stderr: 0.004553456932306943
- name: gamma_z.gaussian.ratio_5.bin_9
  value: 0.801542630007043
  stderr: 0.003155885420549522
- name: density_ratio_z.gaussian.ratio_5.bin_9
  value: 0.883366457849294
  stderr: 0.004550761804352896
- name: gamma_z.gaussian.ratio_5.bin_10
  value: 0.8141691611234738
  stderr: 0.0029818722279459564
- name: density_ratio_z.gaussian.ratio_5.bin_10
  value: 0.8634753251096452
  stderr: 0.003995428365084149
- name: gamma_z.gaussian.ratio_5.bin_11
  value: 0.8263046750440455
  stderr: 0.002844353085332937
- name: density_ratio_z.gaussian.ratio_5.bin_11
  value: 0.8398951233518062
  stderr: 0.0045634928089905305
- name: gamma_z.gaussian.ratio_5.bin_12
  value: 0.8272396659247186
  stderr: 0.0036134079275328846
- name: density_ratio_z.gaussian.ratio_5.bin_12
  value: 0.8347027894553709
  stderr: 0.004357196491724487
- name: gamma_z.gaussian.ratio_5.bin_13
  value: 0.8287615372541889
  stderr: 0.0030397407590382185
- name: density_ratio_z.gaussian.ratio_5.bin_13
  value: 0.8227557042140601
  stderr: 0.004487367501590873
- name: gamma_z.gaussian.ratio_5.bin_14
  value: 0.825244707844235
  stderr: 0.002496860378248068
- name: density_ratio_z.gaussian.ratio_5.bin_14
  value: 0.8183750550189041
  stderr: 0.004182528909129496
- name: gamma_z.gaussian.ratio_5.bin_15
  value: 0.8278210988170938
  stderr: 0.0025271725453784753
- name: density_ratio_z.gaussian.ratio_5.bin_15
  value: 0.8189513777913923
  stderr: 0.005507520960648605
- name: gamma_z.gaussian.ratio_5.bin_16
  value: 0.8316943508694828
  stderr: 0.002243400115074889
- name: density_ratio_z.gaussian.ratio_5.bin_16
  value: 0.8108388024454234
  stderr: 0.004131664366865726
- name: gamma_z.gaussian.ratio_5.bin_17
  value: 0.8344090264768994
  stderr: 0.003218965454128512
- name: density_ratio_z.gaussian.ratio_5.bin_17
  value: 0.8132593217756027
  stderr: 0.0027826512843804095
- name: gamma_z.gaussian.ratio_5.bin_18
  value: 0.8316220594815943
  stderr: 0.0032902716601802807
- name: density_ratio_z.gaussian.ratio_5.bin_18
  value: 0.8216121787400814
  stderr: 0.0038729071332930477
- name: gamma_z.gaussian.ratio_5.bin_19
  value: 0.8286166135919647
  stderr: 0.0026229095750562857
- name: density_ratio_z.gaussian.ratio_5.bin_19
  value: 0.8332665396669358
  stderr: 0.00331834370006251
- name: gamma_z.gaussian.ratio_5.bin_20
  value: 0.826366819244785
  stderr: 0.002604523577167851
- name: density_ratio_z.gaussian.ratio_5.bin_20
  value: 0.8418489677146336
  stderr: 0.0034936276366102003
- name: gamma_z.gaussian.ratio_5.bin_21
  value: 0.8176260503708981
  stderr: 0.0039499581619454795
- name: density_ratio_z.gaussian.ratio_5.bin_21
  value: 0.8567066036638732
  stderr: 0.0045557887413759735
- name: gamma_z.gaussian.ratio_5.bin_22
  value: 0.8031665072607275
  stderr: 0.0038578401129134086
- name: density_ratio_z.gaussian.ratio_5.bin_22
  value: 0.8810135261688106
  stderr: 0.004612250159657749
- name: gamma_z.gaussian.ratio_5.bin_23
  value: 0.7895229702585351
  stderr: 0.003253412758394166
- name: density_ratio_z.gaussian.ratio_5.bin_23
  value: 0.9089720828828864
  stderr: 0.00442495365165881
- name: gamma_z.gaussian.ratio_5.bin_24
  value: 0.7754631170614323
  stderr: 0.003209755417753475
- name: density_ratio_z.gaussian.ratio_5.bin_24
  value: 0.9444267498313924
  stderr: 0.006207199646963166
- name: gamma_z.gaussian.ratio_5.bin_25
  value: 0.7496382147951416
  stderr: 0.0028210963144283435
- name: density_ratio_z.gaussian.ratio_5.bin_25
  value: 0.9912567851809064
  stderr: 0.004968245344042001
- name: gamma_z.gaussian.ratio_5.bin_26
  value: 0.7264845559223759
  stderr: 0.002710493015501779
- name: density_ratio_z.gaussian.ratio_5.bin_26
  value: 1.0351293469954337
  stderr: 0.008009461008564728
- name: gamma_z.gaussian.ratio_5.bin_27
  value: 0.6823728599412381
  stderr: 0.002490714861905877
- name: density_ratio_z.gaussian.ratio_5.bin_27
  value: 1.113180713331167
  stderr: 0.00750821145157141
- name: gamma_z.gaussian.ratio_5.bin_28
  value: 0.6314341435507566
  stderr: 0.0029618588736817224
- name: density_ratio_z.gaussian.ratio_5.bin_28
  value: 1.2109707655725348
  stderr: 0.009022713877497207
- name: gamma_z.gaussian.ratio_5.bin_29
  value: 0.5690444385164458
  stderr: 0.0031496970339881854
- name: density_ratio_z.gaussian.ratio_5.bin_29
  value: 1.3393892699046366
  stderr: 0.008173833706944094
- name: gamma_z.gaussian.ratio_5.bin_30
  value: 0.4620966483111917
  stderr: 0.0021727891148150265
- name: density_ratio_z.gaussian.ratio_5.bin_30
  value: 1.6241328763167864
  stderr: 0.012815481003840815
- name: gamma_z.gaussian.ratio_5.bin_31
  value: 0.33974186632772513
  stderr: 0.0017374611005779674
- name: density_ratio_z.gaussian.ratio_5.bin_31
  value: 2.2083846503411677
  stderr: 0.01734306767447628
- name: gamma_z.gaussian.ratio_25.bin_0
  value: 0.13552355302040472
  stderr: 0.000624937897674018
- name: density_ratio_z.gaussian.ratio_25.bin_0
  value: 3.4542141001576474
  stderr: 0.028779584811395465
- name: gamma_z.gaussian.ratio_25.bin_1
  value: 0.2685291984374921
  stderr: 0.0011451473594631366
- name: density_ratio_z.gaussian.ratio_25.bin_1
  value: 1.783724062915499
  stderr: 0.012843995117616882
- name: gamma_z.gaussian.ratio_25.bin_2
  value: 0.3921104713773019
  stderr: 0.0019085160982594608
- name: density_ratio_z.gaussian.ratio_25.bin_2
  value: 1.3300135693247945
  stderr: 0.009948167513356377
- name: gamma_z.gaussian.ratio_25.bin_3
  value: 0.4721651060437791
  stderr: 0.0014589803477947651
- name: density_ratio_z.gaussian.ratio_25.bin_3
  value: 1.1627758417184895
  stderr: 0.007455023610617135
- name: gamma_z.gaussian.ratio_25.bin_4
  value: 0.5412890127361752
  stderr: 0.002040334411052289
- name: density_ratio_z.gaussian.ratio_25.bin_4
  value: 1.0518085320633426
  stderr: 0.006044291135242238
- name: gamma_z.gaussian.ratio_25.bin_5
  value: 0.5943776236078747
  stderr: 0.0027123360007504566
- name: density_ratio_z.gaussian.ratio_25.bin_5
  value: 0.9757782072612797
  stderr: 0.008324818341616379
- name: gamma_z.gaussian.ratio_25.bin_6
  value: 0.6394050965922041
  stderr: 0.0023517545432557583
- name: density_ratio_z.gaussian.ratio_25.bin_6
  value: 0.918360231574057
  stderr: 0.005248851382805766
- name: gamma_z.gaussian.ratio_25.bin_7
  value: 0.6756082375338966
  stderr: 0.003180806900271031
- name: density_ratio_z.gaussian.ratio_25.bin_7
  value: 0.871205528565933
  stderr: 0.005497425652128451
- name: gamma_z.gaussian.ratio_25.bin_8
  value: 0.7061311580084336
  stderr: 0.003543391477501315
- name: density_ratio_z.gaussian.ratio_25.bin_8
  value: 0.8350734624668029
  stderr: 0.003929051031914466
- name: gamma_z.gaussian.ratio_25.bin_9
  value: 0.7286887338352396
  stderr: 0.003543996892997596
- name: density_ratio_z.gaussian.ratio_25.bin_9
  value: 0.8090200587497646
  stderr: 0.004696718518284386
- name: gamma_z.gaussian.ratio_25.bin_10
  value: 0.7446690053917989
  stderr: 0.0043788030686206176
- name: density_ratio_z.gaussian.ratio_25.bin_10
  value: 0.7910679212826144
  stderr: 0.0057502850747945845
- name: gamma_z.gaussian.ratio_25.bin_11
  value: 0.758961109060368
  stderr: 0.003700394597143078
- name: density_ratio_z.gaussian.ratio_25.bin_11
  value: 0.7749588470245032
  stderr: 0.0053745753131836565
- name: gamma_z.gaussian.ratio_25.bin_12
  value: 0.7743158259013904
  stderr: 0.00319147822700794
- name: density_ratio_z.gaussian.ratio_25.bin_12
  value: 0.7613632492245409
  stderr: 0.005094683511195355
- name: gamma_z.gaussian.ratio_25.bin_13
  value: 0.7822953225459165
  stderr: 0.0022597515574179247
- name: density_ratio_z.gaussian.ratio_25.bin_13
  value: 0.7494661201722903
  stderr: 0.003604920611470513
- name: gamma_z.gaussian.ratio_25.bin_14
  value: 0.7847625638838222
  stderr: 0.0033658573116210153
- name: density_ratio_z.gaussian.ratio_25.bin_14
  value: 0.7461488312463779
  stderr: 0.004157191134437812
- name: gamma_z.gaussian.ratio_25.bin_15
  value: 0.7882232606721375
  stderr: 0.004929087618354405
- name: density_ratio_z.gaussian.ratio_25.bin_15
  value: 0.7447225000094756
  stderr: 0.004768821739922914
- name: gamma_z.gaussian.ratio_25.bin_16
  value: 0.7817197747731742
  stderr: 0.003412589407755625
- name: density_ratio_z.gaussian.ratio_25.bin_16
  value: 0.7499749065650351
  stderr: 0.003348141666506396
- name: gamma_z.gaussian.ratio_25.bin_17
  value: 0.7825016750468533
  stderr: 0.0029006086382122776
- name: density_ratio_z.gaussian.ratio_25.bin_17
  value: 0.7510942681782309
  stderr: 0.003593922479845925
- name: gamma_z.gaussian.ratio_25.bin_18
  value: 0.7813238940566418
  stderr: 0.003969801102495143
- name: density_ratio_z.gaussian.ratio_25.bin_18
  value: 0.7482429172132405
  stderr: 0.004755429433985057
- name: gamma_z.gaussian.ratio_25.bin_19
  value: 0.7741521161520589
  stderr: 0.003421964228676717
- name: density_ratio_z.gaussian.ratio_25.bin_19
  value: 0.7529615135799239
  stderr: 0.005071670285551752
- name: gamma_z.gaussian.ratio_25.bin_20
  value: 0.764405943929025
  stderr: 0.0032000682674517694
- name: density_ratio_z.gaussian.ratio_25.bin_20
  value: 0.7625852104913887
  stderr: 0.005467955178747895
- name: gamma_z.gaussian.ratio_25.bin_21
  value: 0.7508334280168257
  stderr: 0.003183273101167879
- name: density_ratio_z.gaussian.ratio_25.bin_21
  value: 0.7781201166401566
  stderr: 0.005867063658251494
- name: gamma_z.gaussian.ratio_25.bin_22
  value: 0.7330520573018874
  stderr: 0.002834659310742508
- name: density_ratio_z.gaussian.ratio_25.bin_22
  value: 0.8008593770563138
  stderr: 0.005488442571700514
- name: gamma_z.gaussian.ratio_25.bin_23
  value: 0.7087681918939501
  stderr: 0.0027296448637985655
- name: density_ratio_z.gaussian.ratio_25.bin_23
  value: 0.8314704304890551
  stderr: 0.004663659893820074
- name: gamma_z.gaussian.ratio_25.bin_24
  value: 0.6841829127808972
  stderr: 0.002686440424075915
- name: density_ratio_z.gaussian.ratio_25.bin_24
  value: 0.8611787210323862
  stderr: 0.006358744011315682
- name: gamma_z.gaussian.ratio_25.bin_25
  value: 0.6457260964504852
  stderr: 0.002362525534858974
- name: density_ratio_z.gaussian.ratio_25.bin_25
  value: 0.9019402573240123
  stderr: 0.007235637787929059
- name: gamma_z.gaussian.ratio_25.bin_26
  value: 0.5992689150229005
  stderr: 0.002097198256750864
- name: density_ratio_z.gaussian.ratio_25.bin_26
  value: 0.960007477504834
  stderr: 0.006271887754465855
- name: gamma_z.gaussian.ratio_25.bin_27
  value: 0.5450970138181793
  stderr: 0.0027055752725491993
- name: density_ratio_z.gaussian.ratio_25.bin_27
  value: 1.0267848051920756
  stderr: 0.009107811937077355
- name: gamma_z.gaussian.ratio_25.bin_28
  value: 0.4788226504400512
  stderr: 0.002906590193279062
- name: density_ratio_z.gaussian.ratio_25.bin_28
  value: 1.1315810722687012
  stderr: 0.010074251091331698
- name: gamma_z.gaussian.ratio_25.bin_29
  value: 0.3946765264998281
  stderr: 0.0019735528135888356
- name: density_ratio_z.gaussian.ratio_25.bin_29
  value: 1.309587747169092
  stderr: 0.013275915912424068
- name: gamma_z.gaussian.ratio_25.bin_30
  value: 0.2702857528050457
  stderr: 0.0011203864837789508
- name: density_ratio_z.gaussian.ratio_25.bin_30
  value: 1.7638007719955504
  stderr: 0.015953530779907
- name: gamma_z.gaussian.ratio_25.bin_31
  value: 0.13630171234343105
  stderr: 0.0006695910566083323
- name: density_ratio_z.gaussian.ratio_25.bin_31
  value: 3.3973099317842035
  stderr: 0.03333835751666781
- name: bulk_gamma.maxwell.ratio_1
  value: 0.9222056029068322
  stderr: 0.0012973894863859555
  headline: true
- name: centre_gamma.maxwell.ratio_1
  value: 0.9094824191348574
  stderr: 0.003049513417793523
  headline: true
- name: pooled_central_gamma.maxwell.ratio_1
  value: 0.9249316619744212
  stderr: 0.0012904655000668007
- name: stationarity_z.bulk_gamma.maxwell.ratio_1
  value: -0.354055180033862
  stderr: 1.0
- name: stationarity_z.centre_gamma.maxwell.ratio_1
  value: -1.2483146432908023
  stderr: 1.0
- name: stationarity_z.wall_gamma.maxwell.ratio_1
  value: 1.5508504424920293
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.maxwell.ratio_1
  value: 0.13284741638131992
  stderr: 1.0
- name: emission_energy_over_heating.a.maxwell.ratio_1
  value: 3.0032433877035642
  stderr: 0.004628830572609024
- name: wall_power.a.maxwell.ratio_1
  value: 3.953077254361799
  stderr: 0.01089981744830048
- name: emission_energy_over_heating.b.maxwell.ratio_1
  value: 2.99700329469329
  stderr: 0.006947896861039725
- name: wall_power.b.maxwell.ratio_1
  value: 1.3562787389038635
  stderr: 0.010016435410926592
- name: emission_energy_over_heating_exact.maxwell.ratio_1
  value: 3.0
  stderr: 0.0
- name: wall_gamma.maxwell.ratio_1
  value: 0.9827272655981443
  stderr: 0.0027286760429445496
  headline: true
- name: bulk_dome.maxwell.ratio_1
  value: -0.01921724298100369
  stderr: 0.002567974709610578
- name: wall_to_bulk_change.maxwell.ratio_1
  value: -0.060521662691312095
  stderr: 0.003324589920160685
- name: bulk_dome_over_wall_change.maxwell.ratio_1
  value: 0.31752668592434974
  stderr: 0.04260449161962498
- name: wall_nearer_heating_ratio_than_bulk.maxwell.ratio_1
  value: 0.060521662691312095
  stderr: 0.003324589920160685
- name: wall_density_ratio.maxwell.ratio_1
  value: 1.328101324400905
  stderr: 0.00935356691011745
- name: centre_density_ratio.maxwell.ratio_1
  value: 0.8646421192115042
  stderr: 0.003982268226240717
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_1
  value: 0.012367111480046655
  stderr: 0.0022428073907570035
  headline: true
- name: bulk_gamma.maxwell.ratio_5
  value: 0.8190544360039668
  stderr: 0.0017892656616127695
  headline: true
- name: centre_gamma.maxwell.ratio_5
  value: 0.8345073186540448
  stderr: 0.0022047964138513752
  headline: true
- name: pooled_central_gamma.maxwell.ratio_5
  value: 0.8202332930925528
  stderr: 0.0017852762411087624
- name: stationarity_z.bulk_gamma.maxwell.ratio_5
  value: -0.6985634110892266
  stderr: 1.0
- name: stationarity_z.centre_gamma.maxwell.ratio_5
  value: 0.01665632702025609
  stderr: 1.0
- name: stationarity_z.wall_gamma.maxwell.ratio_5
  value: -0.6526209547971024
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.maxwell.ratio_5
  value: 0.09787168972706213
  stderr: 1.0
- name: emission_energy_over_heating.a.maxwell.ratio_5
  value: 3.0006364025035905
  stderr: 0.004289722588414389
- name: wall_power.a.maxwell.ratio_5
  value: 0.4852628046444305
  stderr: 0.03675054399621232
- name: emission_energy_over_heating.b.maxwell.ratio_5
  value: 2.9917085073205287
  stderr: 0.007883328918201123
- name: wall_power.b.maxwell.ratio_5
  value: 15.878279505958158
  stderr: 0.09905706023677102
- name: emission_energy_over_heating_exact.maxwell.ratio_5
  value: 3.0
  stderr: 0.0
- name: wall_gamma.maxwell.ratio_5
  value: 0.3861356966002406
  stderr: 0.001199568112797942
  headline: true
- name: bulk_dome.maxwell.ratio_5
  value: 0.026247084970644208
  stderr: 0.0013573946082170618
- name: wall_to_bulk_change.maxwell.ratio_5
  value: 0.43291873940372616
  stderr: 0.00212530389951566
- name: bulk_dome_over_wall_change.maxwell.ratio_5
  value: 0.06062820243539289
  stderr: 0.0032271126684056315
- name: wall_nearer_heating_ratio_than_bulk.maxwell.ratio_5
  value: 0.4329187394037261
  stderr: 0.0021253038995156727
- name: wall_density_ratio.maxwell.ratio_5
  value: 2.1779379424000536
  stderr: 0.013572225286475555
- name: centre_density_ratio.maxwell.ratio_5
  value: 0.8046028372483669
  stderr: 0.003919799280470871
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_5
  value: 0.0002563525812475653
  stderr: 0.002481879311802711
  headline: true
- name: bulk_gamma.maxwell.ratio_25
  value: 0.7557966741031071
  stderr: 0.0015920288477196327
  headline: true
- name: centre_gamma.maxwell.ratio_25
  value: 0.7909305530437666
  stderr: 0.002431718948348816
  headline: true
- name: pooled_central_gamma.maxwell.ratio_25
  value: 0.7551486875744872
  stderr: 0.0015777681764675244
- name: stationarity_z.bulk_gamma.maxwell.ratio_25
  value: 0.46268110472388685
  stderr: 1.0
- name: stationarity_z.centre_gamma.maxwell.ratio_25
  value: -0.13380962830018014
  stderr: 1.0
- name: stationarity_z.wall_gamma.maxwell.ratio_25
  value: 0.5637374128527326
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.maxwell.ratio_25
  value: -0.41757938750672985
  stderr: 1.0
- name: emission_energy_over_heating.a.maxwell.ratio_25
  value: 3.00310818547612
  stderr: 0.0034025623263682844
- name: wall_power.a.maxwell.ratio_25
  value: -63.10752664772691
  stderr: 0.36336421758751813
- name: emission_energy_over_heating.b.maxwell.ratio_25
  value: 3.003838754344507
  stderr: 0.0064999506175831565
- name: wall_power.b.maxwell.ratio_25
  value: 191.74829982610368
  stderr: 1.0206277879249799
- name: emission_energy_over_heating_exact.maxwell.ratio_25
  value: 3.0
  stderr: 0.0
- name: wall_gamma.maxwell.ratio_25
  value: 0.16171729512574512
  stderr: 0.0004583748728176004
  headline: true
- name: bulk_dome.maxwell.ratio_25
  value: 0.05789887045028952
  stderr: 0.0019086551856925392
- name: wall_to_bulk_change.maxwell.ratio_25
  value: 0.594079378977362
  stderr: 0.0016910234885337248
- name: bulk_dome_over_wall_change.maxwell.ratio_25
  value: 0.09745982186750134
  stderr: 0.0030895885294864155
- name: wall_nearer_heating_ratio_than_bulk.maxwell.ratio_25
  value: 0.594079378977362
  stderr: 0.0016910234885337046
- name: wall_density_ratio.maxwell.ratio_25
  value: 3.427906010824178
  stderr: 0.016824637376152442
- name: centre_density_ratio.maxwell.ratio_25
  value: 0.7209095596943862
  stderr: 0.0032330829630018323
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_25
  value: -0.003253579676238072
  stderr: 0.002073814938259505
  headline: true
- name: bulk_gamma_spread.maxwell.ratio_5_minus_ratio_1
  value: -0.10315116690286541
  stderr: 0.002210133726092472
- name: bulk_gamma_spread.maxwell.ratio_25_minus_ratio_5
  value: -0.06325776190085963
  stderr: 0.0023950005135277286
- name: gamma_z.maxwell.ratio_1.bin_0
  value: 0.9804747813345284
  stderr: 0.005378502053130981
- name: density_ratio_z.maxwell.ratio_1.bin_0
  value: 1.3212809849902791
  stderr: 0.017116559086852747
- name: gamma_z.maxwell.ratio_1.bin_1
  value: 0.9856504102916003
  stderr: 0.0035631124278990354
- name: density_ratio_z.maxwell.ratio_1.bin_1
  value: 1.281509902448675
  stderr: 0.01396500811744579
- name: gamma_z.maxwell.ratio_1.bin_2
  value: 0.9832787385326723
  stderr: 0.002038113510724886
- name: density_ratio_z.maxwell.ratio_1.bin_2
  value: 1.2314820502996244
  stderr: 0.011036167156835964
- name: gamma_z.maxwell.ratio_1.bin_3
  value: 0.9743734628927812
  stderr: 0.0034297757550381695
- name: density_ratio_z.maxwell.ratio_1.bin_3
  value: 1.184213788809399
  stderr: 0.009962205839443745
- name: gamma_z.maxwell.ratio_1.bin_4
  value: 0.9687564312273821
  stderr: 0.00316158747156038
- name: density_ratio_z.maxwell.ratio_1.bin_4
  value: 1.13908433886044
  stderr: 0.008565722213142132
- name: gamma_z.maxwell.ratio_1.bin_5
  value: 0.9629057599410482
  stderr: 0.0030233893320697367
- name: density_ratio_z.maxwell.ratio_1.bin_5
  value: 1.0963091442713253
  stderr: 0.006577044067238177
- name: gamma_z.maxwell.ratio_1.bin_6
  value: 0.9590646571753022
  stderr: 0.0028605971768806697
- name: density_ratio_z.maxwell.ratio_1.bin_6
  value: 1.0480931764570995
  stderr: 0.006662287894003617
- name: gamma_z.maxwell.ratio_1.bin_7
  value: 0.9566890157883855
  stderr: 0.003919133319406065
- name: density_ratio_z.maxwell.ratio_1.bin_7
  value: 1.0010604333795168
  stderr: 0.007027679552732527
- name: gamma_z.maxwell.ratio_1.bin_8
  value: 0.9472215077472066
  stderr: 0.0032365769990118274
- name: density_ratio_z.maxwell.ratio_1.bin_8
  value: 0.9748838197543787
  stderr: 0.008844791378044453
- name: gamma_z.maxwell.ratio_1.bin_9
  value: 0.9346742604276487
  stderr: 0.0036668023859533078
- name: density_ratio_z.maxwell.ratio_1.bin_9
  value: 0.9483320560986167
  stderr: 0.009264888637228734
- name: gamma_z.maxwell.ratio_1.bin_10
  value: 0.9254261861394655
  stderr: 0.002914822219650109
- name: density_ratio_z.maxwell.ratio_1.bin_10
  value: 0.9249889085560983
  stderr: 0.006982416954764272
- name: gamma_z.maxwell.ratio_1.bin_11
  value: 0.9257357860880338
  stderr: 0.0033676180157280306
- name: density_ratio_z.maxwell.ratio_1.bin_11
  value: 0.9026154492810016
  stderr: 0.005431687883637054
- name: gamma_z.maxwell.ratio_1.bin_12
  value: 0.9202227051680233
  stderr: 0.0035174177068670394
- name: density_ratio_z.maxwell.ratio_1.bin_12
  value: 0.885456488435368
  stderr: 0.003961446296101244
- name: gamma_z.maxwell.ratio_1.bin_13
  value: 0.9131882959403722
  stderr: 0.0032532597740489878
- name: density_ratio_z.maxwell.ratio_1.bin_13
  value: 0.8755029801921598
  stderr: 0.004882207728835354
- name: gamma_z.maxwell.ratio_1.bin_14
  value: 0.9105935993553178
  stderr: 0.003064106526366887
- name: density_ratio_z.maxwell.ratio_1.bin_14
  value: 0.8669541463619307
  stderr: 0.004948510026895953
- name: gamma_z.maxwell.ratio_1.bin_15
  value: 0.9072291448778755
  stderr: 0.0034766496503015948
- name: density_ratio_z.maxwell.ratio_1.bin_15
  value: 0.8636941922597473
  stderr: 0.004343930640850787
- name: gamma_z.maxwell.ratio_1.bin_16
  value: 0.9097041365455202
  stderr: 0.004117487245864425
- name: density_ratio_z.maxwell.ratio_1.bin_16
  value: 0.8655900803297948
  stderr: 0.004759786685525257
- name: gamma_z.maxwell.ratio_1.bin_17
  value: 0.910402795760716
  stderr: 0.0039617959557421405
- name: density_ratio_z.maxwell.ratio_1.bin_17
  value: 0.8729869292657507
  stderr: 0.00586012556198313
- name: gamma_z.maxwell.ratio_1.bin_18
  value: 0.9151469325668611
  stderr: 0.0034492099376778897
- name: density_ratio_z.maxwell.ratio_1.bin_18
  value: 0.8754705780787563
  stderr: 0.0053624350590944165
- name: gamma_z.maxwell.ratio_1.bin_19
  value: 0.9142882411159559
  stderr: 0.0029063750150234192
- name: density_ratio_z.maxwell.ratio_1.bin_19
  value: 0.891434549478661
  stderr: 0.005459311328616408
- name: gamma_z.maxwell.ratio_1.bin_20
  value: 0.9205229760679391
  stderr: 0.0032552866758493774
- name: density_ratio_z.maxwell.ratio_1.bin_20
  value: 0.9102434093378778
  stderr: 0.005098559072209891
- name: gamma_z.maxwell.ratio_1.bin_21
  value: 0.9262517570214189
  stderr: 0.0034520856674174053
- name: density_ratio_z.maxwell.ratio_1.bin_21
  value: 0.9332858578829684
  stderr: 0.00736602919979005
- name: gamma_z.maxwell.ratio_1.bin_22
  value: 0.9305468171800524
  stderr: 0.003578796530144318
- name: density_ratio_z.maxwell.ratio_1.bin_22
  value: 0.9630746087719714
  stderr: 0.0075258142865354755
- name: gamma_z.maxwell.ratio_1.bin_23
  value: 0.9441345045069077
  stderr: 0.003216615294824043
- name: density_ratio_z.maxwell.ratio_1.bin_23
  value: 0.9918927634300342
  stderr: 0.00488593223523317
- name: gamma_z.maxwell.ratio_1.bin_24
  value: 0.9506537045963565
  stderr: 0.0036823221947483017
- name: density_ratio_z.maxwell.ratio_1.bin_24
  value: 1.0280414492438175
  stderr: 0.007004625384314889
- name: gamma_z.maxwell.ratio_1.bin_25
  value: 0.9551627425045945
  stderr: 0.001983148610752837
- name: density_ratio_z.maxwell.ratio_1.bin_25
  value: 1.0709876060878956
  stderr: 0.00748028949033757
- name: gamma_z.maxwell.ratio_1.bin_26
  value: 0.9669383119764754
  stderr: 0.002620834649931166
- name: density_ratio_z.maxwell.ratio_1.bin_26
  value: 1.1058751760138663
  stderr: 0.007751112859866402
- name: gamma_z.maxwell.ratio_1.bin_27
  value: 0.9697175126411037
  stderr: 0.0027448767659625168
- name: density_ratio_z.maxwell.ratio_1.bin_27
  value: 1.1530001949464401
  stderr: 0.010679497280625394
- name: gamma_z.maxwell.ratio_1.bin_28
  value: 0.9819360673590526
  stderr: 0.0031076530190268
- name: density_ratio_z.maxwell.ratio_1.bin_28
  value: 1.19810209299934
  stderr: 0.012238104814893874
- name: gamma_z.maxwell.ratio_1.bin_29
  value: 0.982298305280422
  stderr: 0.0032779673644288956
- name: density_ratio_z.maxwell.ratio_1.bin_29
  value: 1.2600532936045867
  stderr: 0.012496305406278862
- name: gamma_z.maxwell.ratio_1.bin_30
  value: 0.9890280556224718
  stderr: 0.0034557290302736944
- name: density_ratio_z.maxwell.ratio_1.bin_30
  value: 1.3054764934735703
  stderr: 0.012530363711967177
- name: gamma_z.maxwell.ratio_1.bin_31
  value: 0.984619396199772
  stderr: 0.005014008834205188
- name: density_ratio_z.maxwell.ratio_1.bin_31
  value: 1.3349463443176082
  stderr: 0.011747164229302111
- name: gamma_z.maxwell.ratio_5.bin_0
  value: 0.3868411589019885
  stderr: 0.0016304407789753301
- name: density_ratio_z.maxwell.ratio_5.bin_0
  value: 2.161714195352579
  stderr: 0.021763601217405826
- name: gamma_z.maxwell.ratio_5.bin_1
  value: 0.4597041497497525
  stderr: 0.002139617604616702
- name: density_ratio_z.maxwell.ratio_5.bin_1
  value: 1.76176654914679
  stderr: 0.015618544419259604
- name: gamma_z.maxwell.ratio_5.bin_2
  value: 0.55337239573924
  stderr: 0.0020260359131507814
- name: density_ratio_z.maxwell.ratio_5.bin_2
  value: 1.4307346990386294
  stderr: 0.012718665956231567
- name: gamma_z.maxwell.ratio_5.bin_3
  value: 0.6227566108086443
  stderr: 0.0027297243924298896
- name: density_ratio_z.maxwell.ratio_5.bin_3
  value: 1.267588544596783
  stderr: 0.009683965432034527
- name: gamma_z.maxwell.ratio_5.bin_4
  value: 0.6740665226901705
  stderr: 0.002817361122945894
- name: density_ratio_z.maxwell.ratio_5.bin_4
  value: 1.1600302316895625
  stderr: 0.005624255513998837
- name: gamma_z.maxwell.ratio_5.bin_5
  value: 0.7169340807678481
  stderr: 0.003257871046489689
- name: density_ratio_z.maxwell.ratio_5.bin_5
  value: 1.0731576558776317
  stderr: 0.007450775616788937
- name: gamma_z.maxwell.ratio_5.bin_6
  value: 0.7423894602583724
  stderr: 0.003252868992519396
- name: density_ratio_z.maxwell.ratio_5.bin_6
  value: 1.0124836571914797
  stderr: 0.006613932349602807
- name: gamma_z.maxwell.ratio_5.bin_7
  value: 0.7706346608873957
  stderr: 0.0023957516991495926
- name: density_ratio_z.maxwell.ratio_5.bin_7
  value: 0.9550262613521059
  stderr: 0.005202308800754711
- name: gamma_z.maxwell.ratio_5.bin_8
  value: 0.7897054985910694
  stderr: 0.0020450212853396813
- name: density_ratio_z.maxwell.ratio_5.bin_8
  value: 0.9170186827336053
  stderr: 0.00453304577877995
- name: gamma_z.maxwell.ratio_5.bin_9
  value: 0.8044478287955098
  stderr: 0.0029849068874336026
- name: density_ratio_z.maxwell.ratio_5.bin_9
  value: 0.8918509170314924
  stderr: 0.004810667485956634
- name: gamma_z.maxwell.ratio_5.bin_10
  value: 0.8161775254341908
  stderr: 0.0028730019154163387
- name: density_ratio_z.maxwell.ratio_5.bin_10
  value: 0.8608618947165556
  stderr: 0.005091316115402819
- name: gamma_z.maxwell.ratio_5.bin_11
  value: 0.8236788093856952
  stderr: 0.002991850570945793
- name: density_ratio_z.maxwell.ratio_5.bin_11
  value: 0.8402918266151371
  stderr: 0.004746491728143807
- name: gamma_z.maxwell.ratio_5.bin_12
  value: 0.8275718316696382
  stderr: 0.003476925951036591
- name: density_ratio_z.maxwell.ratio_5.bin_12
  value: 0.8270168838110961
  stderr: 0.0047558939077870415
- name: gamma_z.maxwell.ratio_5.bin_13
  value: 0.827091497582853
  stderr: 0.0035450870451731995
- name: density_ratio_z.maxwell.ratio_5.bin_13
  value: 0.819037611113185
  stderr: 0.00366667056066071
- name: gamma_z.maxwell.ratio_5.bin_14
  value: 0.8319317935544623
  stderr: 0.003349068835928886
- name: density_ratio_z.maxwell.ratio_5.bin_14
  value: 0.8099667062859489
  stderr: 0.0035237188541257774
- name: gamma_z.maxwell.ratio_5.bin_15
  value: 0.8330093265921661
  stderr: 0.0028478141497368724
- name: density_ratio_z.maxwell.ratio_5.bin_15
  value: 0.8063929750683665
  stderr: 0.00455565794057219
- name: gamma_z.maxwell.ratio_5.bin_16
  value: 0.8330890162582086
  stderr: 0.003220012911508086
- name: density_ratio_z.maxwell.ratio_5.bin_16
  value: 0.8028134462055252
  stderr: 0.004198053111246704
- name: gamma_z.maxwell.ratio_5.bin_17
  value: 0.8399991382113423
  stderr: 0.0028199416366905777
- name: density_ratio_z.maxwell.ratio_5.bin_17
  value: 0.8006066024686684
  stderr: 0.0052317959407049254
- name: gamma_z.maxwell.ratio_5.bin_18
  value: 0.8365856845855956
  stderr: 0.0025978987800706005
- name: density_ratio_z.maxwell.ratio_5.bin_18
  value: 0.8131843621138831
  stderr: 0.004266919092268985
- name: gamma_z.maxwell.ratio_5.bin_19
  value: 0.8281455394600451
  stderr: 0.0029108242333010137
- name: density_ratio_z.maxwell.ratio_5.bin_19
  value: 0.8295557557546145
  stderr: 0.004982048848674558
- name: gamma_z.maxwell.ratio_5.bin_20
  value: 0.8198570599799213
  stderr: 0.0025009617406897334
- name: density_ratio_z.maxwell.ratio_5.bin_20
  value: 0.8486301927369356
  stderr: 0.005809223452948995
- name: gamma_z.maxwell.ratio_5.bin_21
  value: 0.8104131271896561
  stderr: 0.003603067180376835
- name: density_ratio_z.maxwell.ratio_5.bin_21
  value: 0.8667614921929151
  stderr: 0.006412386420242858
- name: gamma_z.maxwell.ratio_5.bin_22
  value: 0.8011767318701283
  stderr: 0.0032328310678857016
- name: density_ratio_z.maxwell.ratio_5.bin_22
  value: 0.8896392514893313
  stderr: 0.005985694420881744
- name: gamma_z.maxwell.ratio_5.bin_23
  value: 0.7819905669029867
  stderr: 0.0030248667995989987
- name: density_ratio_z.maxwell.ratio_5.bin_23
  value: 0.9188899473643319
  stderr: 0.0055247549053152965
- name: gamma_z.maxwell.ratio_5.bin_24
  value: 0.7670367236981461
  stderr: 0.0024955703898156428
- name: density_ratio_z.maxwell.ratio_5.bin_24
  value: 0.954716941305737
  stderr: 0.005489370559970621
- name: gamma_z.maxwell.ratio_5.bin_25
  value: 0.7453248438988215
  stderr: 0.0030164115526946393
- name: density_ratio_z.maxwell.ratio_5.bin_25
  value: 1.003066957401473
  stderr: 0.004540386652512014
- name: gamma_z.maxwell.ratio_5.bin_26
  value: 0.709174859935318
  stderr: 0.003005220817639117
- name: density_ratio_z.maxwell.ratio_5.bin_26
  value: 1.0750081698432128
  stderr: 0.003958169816152172
- name: gamma_z.maxwell.ratio_5.bin_27
  value: 0.669770939748246
  stderr: 0.0034740915255112317
- name: density_ratio_z.maxwell.ratio_5.bin_27
  value: 1.1605986854941166
  stderr: 0.006649318195151575
- name: gamma_z.maxwell.ratio_5.bin_28
  value: 0.6168860889298846
  stderr: 0.0036826660866603822
- name: density_ratio_z.maxwell.ratio_5.bin_28
  value: 1.2832882237993477
  stderr: 0.008344990407767594
- name: gamma_z.maxwell.ratio_5.bin_29
  value: 0.5510883639810635
  stderr: 0.0023751120060206085
- name: density_ratio_z.maxwell.ratio_5.bin_29
  value: 1.4510132290535058
  stderr: 0.012003607263737169
- name: gamma_z.maxwell.ratio_5.bin_30
  value: 0.4559380623005451
  stderr: 0.0020674469712741073
- name: density_ratio_z.maxwell.ratio_5.bin_30
  value: 1.7901784864774648
  stderr: 0.016303636781157888
- name: gamma_z.maxwell.ratio_5.bin_31
  value: 0.385384946106088
  stderr: 0.0023060684707176538
- name: density_ratio_z.maxwell.ratio_5.bin_31
  value: 2.1943561043095605
  stderr: 0.020996703414339537
- name: gamma_z.maxwell.ratio_25.bin_0
  value: 0.16221741916343507
  stderr: 0.0006854703460978135
- name: density_ratio_z.maxwell.ratio_25.bin_0
  value: 3.427747199362485
  stderr: 0.022596107351586292
- name: gamma_z.maxwell.ratio_25.bin_1
  value: 0.24784449662305
  stderr: 0.0012094621082759894
- name: density_ratio_z.maxwell.ratio_25.bin_1
  value: 2.0561465962330208
  stderr: 0.01568430709554295
- name: gamma_z.maxwell.ratio_25.bin_2
  value: 0.358075675845466
  stderr: 0.0017112803216582696
- name: density_ratio_z.maxwell.ratio_25.bin_2
  value: 1.4725450246242706
  stderr: 0.0138395850416326
- name: gamma_z.maxwell.ratio_25.bin_3
  value: 0.4408595669966202
  stderr: 0.0016418151662567738
- name: density_ratio_z.maxwell.ratio_25.bin_3
  value: 1.2451776312860432
  stderr: 0.011003501412336393
- name: gamma_z.maxwell.ratio_25.bin_4
  value: 0.5111175001873515
  stderr: 0.002151406227851716
- name: density_ratio_z.maxwell.ratio_25.bin_4
  value: 1.1001597162540693
  stderr: 0.006899500350375902
- name: gamma_z.maxwell.ratio_25.bin_5
  value: 0.5691662965394021
  stderr: 0.0013832967280137274
- name: density_ratio_z.maxwell.ratio_25.bin_5
  value: 1.0026417564010606
  stderr: 0.0074195424714177975
- name: gamma_z.maxwell.ratio_25.bin_6
  value: 0.6213898831958882
  stderr: 0.002390066969493169
- name: density_ratio_z.maxwell.ratio_25.bin_6
  value: 0.9301135737694766
  stderr: 0.005118727246916881
- name: gamma_z.maxwell.ratio_25.bin_7
  value: 0.6606845841379699
  stderr: 0.0029486775115855194
- name: density_ratio_z.maxwell.ratio_25.bin_7
  value: 0.8768607116199848
  stderr: 0.005301116698280606
- name: gamma_z.maxwell.ratio_25.bin_8
  value: 0.6919175315814159
  stderr: 0.0030412216582863575
- name: density_ratio_z.maxwell.ratio_25.bin_8
  value: 0.8389601386793415
  stderr: 0.0046306265471793675
- name: gamma_z.maxwell.ratio_25.bin_9
  value: 0.7212289113850662
  stderr: 0.002885840828085294
- name: density_ratio_z.maxwell.ratio_25.bin_9
  value: 0.8025112722204182
  stderr: 0.004710715189240377
- name: gamma_z.maxwell.ratio_25.bin_10
  value: 0.7388178606946382
  stderr: 0.0032622485940294195
- name: density_ratio_z.maxwell.ratio_25.bin_10
  value: 0.782193592854348
  stderr: 0.004504691265616376
- name: gamma_z.maxwell.ratio_25.bin_11
  value: 0.7524524239528259
  stderr: 0.0032735418205654446
- name: density_ratio_z.maxwell.ratio_25.bin_11
  value: 0.766392674505794
  stderr: 0.004208354963464031
- name: gamma_z.maxwell.ratio_25.bin_12
  value: 0.7742150216923125
  stderr: 0.003302871618320283
- name: density_ratio_z.maxwell.ratio_25.bin_12
  value: 0.7444723763515788
  stderr: 0.0027162789019644987
- name: gamma_z.maxwell.ratio_25.bin_13
  value: 0.7847054008705429
  stderr: 0.0020595030248679413
- name: density_ratio_z.maxwell.ratio_25.bin_13
  value: 0.7285260828033502
  stderr: 0.003420676034059031
- name: gamma_z.maxwell.ratio_25.bin_14
  value: 0.7883109071021843
  stderr: 0.00358148948034673
- name: density_ratio_z.maxwell.ratio_25.bin_14
  value: 0.7221172332794746
  stderr: 0.004406387670724729
- name: gamma_z.maxwell.ratio_25.bin_15
  value: 0.793405966800708
  stderr: 0.0027626011977494387
- name: density_ratio_z.maxwell.ratio_25.bin_15
  value: 0.7196420007680189
  stderr: 0.003959936215612773
- name: gamma_z.maxwell.ratio_25.bin_16
  value: 0.7919665942090989
  stderr: 0.0028164636782428655
- name: density_ratio_z.maxwell.ratio_25.bin_16
  value: 0.7221793456223269
  stderr: 0.0033531308973600805
- name: gamma_z.maxwell.ratio_25.bin_17
  value: 0.7900387440630751
  stderr: 0.0027905592776371942
- name: density_ratio_z.maxwell.ratio_25.bin_17
  value: 0.7241489043877577
  stderr: 0.0033855954834282474
- name: gamma_z.maxwell.ratio_25.bin_18
  value: 0.7843594038911255
  stderr: 0.0038046296460223315
- name: density_ratio_z.maxwell.ratio_25.bin_18
  value: 0.734718566779915
  stderr: 0.0040518619334717195
- name: gamma_z.maxwell.ratio_25.bin_19
  value: 0.770966835996969
  stderr: 0.0034309085682429014
- name: density_ratio_z.maxwell.ratio_25.bin_19
  value: 0.7480545956590374
  stderr: 0.003907633044821596
- name: gamma_z.maxwell.ratio_25.bin_20
  value: 0.7614992740629759
  stderr: 0.003257640952885891
- name: density_ratio_z.maxwell.ratio_25.bin_20
  value: 0.759433708718276
  stderr: 0.005595183211500772
- name: gamma_z.maxwell.ratio_25.bin_21
  value: 0.7399552174392761
  stderr: 0.002988365772188517
- name: density_ratio_z.maxwell.ratio_25.bin_21
  value: 0.7836735550474705
  stderr: 0.00399674209059453
- name: gamma_z.maxwell.ratio_25.bin_22
  value: 0.717275696930769
  stderr: 0.0029159938338869135
- name: density_ratio_z.maxwell.ratio_25.bin_22
  value: 0.8139614179709924
  stderr: 0.004896214944737212
- name: gamma_z.maxwell.ratio_25.bin_23
  value: 0.6916309949767317
  stderr: 0.002274514165548319
- name: density_ratio_z.maxwell.ratio_25.bin_23
  value: 0.8417214586558184
  stderr: 0.006190953516643952
- name: gamma_z.maxwell.ratio_25.bin_24
  value: 0.6530927071045635
  stderr: 0.0015880015724517146
- name: density_ratio_z.maxwell.ratio_25.bin_24
  value: 0.885610570625391
  stderr: 0.005587728677706876
- name: gamma_z.maxwell.ratio_25.bin_25
  value: 0.6137928677835541
  stderr: 0.0018538959094027887
- name: density_ratio_z.maxwell.ratio_25.bin_25
  value: 0.9402428999261095
  stderr: 0.0077357938336083875
- name: gamma_z.maxwell.ratio_25.bin_26
  value: 0.5681766027940995
  stderr: 0.0022615154803319747
- name: density_ratio_z.maxwell.ratio_25.bin_26
  value: 1.0055265783533782
  stderr: 0.007037423262481879
- name: gamma_z.maxwell.ratio_25.bin_27
  value: 0.5091342428307578
  stderr: 0.0022581381680162474
- name: density_ratio_z.maxwell.ratio_25.bin_27
  value: 1.1075332476431672
  stderr: 0.010094909691118372
- name: gamma_z.maxwell.ratio_25.bin_28
  value: 0.44311681631967187
  stderr: 0.0018769462755785014
- name: density_ratio_z.maxwell.ratio_25.bin_28
  value: 1.2384427519029122
  stderr: 0.010365495084275547
- name: gamma_z.maxwell.ratio_25.bin_29
  value: 0.3577921903763985
  stderr: 0.0013241631290558853
- name: density_ratio_z.maxwell.ratio_25.bin_29
  value: 1.470551299128269
  stderr: 0.010452891350098416
- name: gamma_z.maxwell.ratio_25.bin_30
  value: 0.24565213239192074
  stderr: 0.0007080089148203721
- name: density_ratio_z.maxwell.ratio_25.bin_30
  value: 2.060411156363089
  stderr: 0.01836283243051941
- name: gamma_z.maxwell.ratio_25.bin_31
  value: 0.16123497386438498
  stderr: 0.0006450061028143298
- name: density_ratio_z.maxwell.ratio_25.bin_31
  value: 3.4280648400239344
  stderr: 0.03712730345323943
