target: fig1
quality: paper
seed: 15809707707550137706
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 16
scene: paper/scenes/fig1.yaml
overrides:
- seed=15809707707550137706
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
  value: 0.9061804094044081
  stderr: 0.0016469034039402251
  headline: true
- name: centre_gamma.gaussian.ratio_1
  value: 0.8994252851484537
  stderr: 0.0022137563304434706
  headline: true
- name: pooled_central_gamma.gaussian.ratio_1
  value: 0.9080689141694915
  stderr: 0.0016727916728098624
- name: stationarity_z.bulk_gamma.gaussian.ratio_1
  value: -0.2936061777666323
  stderr: 1.0
- name: stationarity_z.centre_gamma.gaussian.ratio_1
  value: -0.2968795333737622
  stderr: 1.0
- name: stationarity_z.wall_gamma.gaussian.ratio_1
  value: -0.6962541737756215
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.gaussian.ratio_1
  value: -0.17415654754723675
  stderr: 1.0
- name: emission_energy_over_heating.a.gaussian.ratio_1
  value: 1.9998330144162528
  stderr: 0.0040306988841084185
- name: wall_power.a.gaussian.ratio_1
  value: 2.2010271643904677
  stderr: 0.010341132376778741
- name: emission_energy_over_heating.b.gaussian.ratio_1
  value: 1.9970938160793192
  stderr: 0.004273729463966112
- name: wall_power.b.gaussian.ratio_1
  value: 0.8085826343991687
  stderr: 0.005323732541194645
- name: emission_energy_over_heating_exact.gaussian.ratio_1
  value: 2.0
  stderr: 0.0
- name: wall_gamma.gaussian.ratio_1
  value: 0.9433576902229618
  stderr: 0.0038824428177965304
  headline: true
- name: bulk_dome.gaussian.ratio_1
  value: -0.01041999175351882
  stderr: 0.0024032483786950373
- name: wall_to_bulk_change.gaussian.ratio_1
  value: -0.03717728081855365
  stderr: 0.0044701303990611375
- name: bulk_dome_over_wall_change.gaussian.ratio_1
  value: 0.2802784798698519
  stderr: 0.06987047581812683
- name: wall_nearer_heating_ratio_than_bulk.gaussian.ratio_1
  value: 0.03717728081855365
  stderr: 0.0044701303990611375
- name: wall_density_ratio.gaussian.ratio_1
  value: 1.31588109795555
  stderr: 0.008942408023972614
- name: centre_density_ratio.gaussian.ratio_1
  value: 0.8680303440601821
  stderr: 0.004364590008821547
  headline: true
- name: bulk_gamma.gaussian.ratio_5
  value: 0.8194810883104705
  stderr: 0.0009342856247418206
  headline: true
- name: centre_gamma.gaussian.ratio_5
  value: 0.8351524553440093
  stderr: 0.0021439592430652337
  headline: true
- name: pooled_central_gamma.gaussian.ratio_5
  value: 0.8203932732161043
  stderr: 0.0009732667110362507
- name: stationarity_z.bulk_gamma.gaussian.ratio_5
  value: 1.408853312412577
  stderr: 1.0
- name: stationarity_z.centre_gamma.gaussian.ratio_5
  value: -0.7261018920503819
  stderr: 1.0
- name: stationarity_z.wall_gamma.gaussian.ratio_5
  value: 0.7329607088545731
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.gaussian.ratio_5
  value: 1.5678457099824734
  stderr: 1.0
- name: emission_energy_over_heating.a.gaussian.ratio_5
  value: 1.9993339934757814
  stderr: 0.0026635867754081573
- name: wall_power.a.gaussian.ratio_5
  value: -0.1414441770780676
  stderr: 0.020629943914720776
- name: emission_energy_over_heating.b.gaussian.ratio_5
  value: 2.008257806785472
  stderr: 0.005283556266547554
- name: wall_power.b.gaussian.ratio_5
  value: 9.555655145244756
  stderr: 0.06388676248792116
- name: emission_energy_over_heating_exact.gaussian.ratio_5
  value: 2.0
  stderr: 0.0
- name: wall_gamma.gaussian.ratio_5
  value: 0.337035940452196
  stderr: 0.0017085963942583416
  headline: true
- name: bulk_dome.gaussian.ratio_5
  value: 0.02507269487752717
  stderr: 0.0017552473042097682
- name: wall_to_bulk_change.gaussian.ratio_5
  value: 0.4824451478582745
  stderr: 0.0024144489438101963
- name: bulk_dome_over_wall_change.gaussian.ratio_5
  value: 0.05197004258169604
  stderr: 0.003550166788779176
- name: wall_nearer_heating_ratio_than_bulk.gaussian.ratio_5
  value: 0.48244514785827447
  stderr: 0.0024144489438101564
- name: wall_density_ratio.gaussian.ratio_5
  value: 2.2105655725100513
  stderr: 0.012572761433553842
- name: centre_density_ratio.gaussian.ratio_5
  value: 0.8003034505378457
  stderr: 0.004236115179742276
  headline: true
- name: bulk_gamma.gaussian.ratio_25
  value: 0.758541847793379
  stderr: 0.0018787125044054066
  headline: true
- name: centre_gamma.gaussian.ratio_25
  value: 0.7882602860549544
  stderr: 0.0024886377953135617
  headline: true
- name: pooled_central_gamma.gaussian.ratio_25
  value: 0.7580840780204873
  stderr: 0.0018906351440612027
- name: stationarity_z.bulk_gamma.gaussian.ratio_25
  value: 0.003929250463890235
  stderr: 1.0
- name: stationarity_z.centre_gamma.gaussian.ratio_25
  value: 0.5871192413295677
  stderr: 1.0
- name: stationarity_z.wall_gamma.gaussian.ratio_25
  value: -1.6839355727388825
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.gaussian.ratio_25
  value: -1.688086507124109
  stderr: 1.0
- name: emission_energy_over_heating.a.gaussian.ratio_25
  value: 2.0043300712792083
  stderr: 0.0023366605158484555
- name: wall_power.a.gaussian.ratio_25
  value: -40.31612851101837
  stderr: 0.27989882172651603
- name: emission_energy_over_heating.b.gaussian.ratio_25
  value: 1.9932764841296196
  stderr: 0.004568938467556149
- name: wall_power.b.gaussian.ratio_25
  value: 111.27694987836722
  stderr: 0.6441359043478198
- name: emission_energy_over_heating_exact.gaussian.ratio_25
  value: 2.0
  stderr: 0.0
- name: wall_gamma.gaussian.ratio_25
  value: 0.135871653352664
  stderr: 0.0004876668259367186
  headline: true
- name: bulk_dome.gaussian.ratio_25
  value: 0.047522959943260945
  stderr: 0.00205627560775438
- name: wall_to_bulk_change.gaussian.ratio_25
  value: 0.6226701944407149
  stderr: 0.001978867759041317
- name: bulk_dome_over_wall_change.gaussian.ratio_25
  value: 0.07632123773958102
  stderr: 0.0033041614873465185
- name: wall_nearer_heating_ratio_than_bulk.gaussian.ratio_25
  value: 0.6226701944407149
  stderr: 0.001978867759041381
- name: wall_density_ratio.gaussian.ratio_25
  value: 3.4350388236476217
  stderr: 0.01871429495636465
- name: centre_density_ratio.gaussian.ratio_25
  value: 0.7447242185292444
  stderr: 0.0039132621966444115
  headline: true
- name: bulk_gamma_spread.gaussian.ratio_5_minus_ratio_1
  value: -0.08669932109393763
  stderr: 0.001893457274540177
- name: bulk_gamma_spread.gaussian.ratio_25_minus_ratio_5
  value: -0.06093924051709154
  stderr: 0.0020982016830630103
- name: gamma_z.gaussian.ratio_1.bin_0
  value: 0.9381283255917269
  stderr: 0.005469006078733997
- name: density_ratio_z.gaussian.ratio_1.bin_0
  value: 1.3123009001313433
  stderr: 0.013717097683243001
- name: gamma_z.gaussian.ratio_1.bin_1
  value: 0.927270248474136
  stderr: 0.004837756301018192
- name: density_ratio_z.gaussian.ratio_1.bin_1
  value: 1.2727498585591248
  stderr: 0.010266984316670643
- name: gamma_z.gaussian.ratio_1.bin_2
  value: 0.9248874010261389
  stderr: 0.0043321671070308924
- name: density_ratio_z.gaussian.ratio_1.bin_2
  value: 1.219104023527485
  stderr: 0.010091464575009108
- name: gamma_z.gaussian.ratio_1.bin_3
  value: 0.9232690876521419
  stderr: 0.004108130864548217
- name: density_ratio_z.gaussian.ratio_1.bin_3
  value: 1.1673615658099754
  stderr: 0.009617491801416753
- name: gamma_z.gaussian.ratio_1.bin_4
  value: 0.925555120275485
  stderr: 0.004544896640094979
- name: density_ratio_z.gaussian.ratio_1.bin_4
  value: 1.1104570801345417
  stderr: 0.009237079036544554
- name: gamma_z.gaussian.ratio_1.bin_5
  value: 0.9259427196956961
  stderr: 0.0031697849206338315
- name: density_ratio_z.gaussian.ratio_1.bin_5
  value: 1.068556427535809
  stderr: 0.009972587755653784
- name: gamma_z.gaussian.ratio_1.bin_6
  value: 0.9199986802795412
  stderr: 0.0029837946507319736
- name: density_ratio_z.gaussian.ratio_1.bin_6
  value: 1.0376911362862895
  stderr: 0.007921628954922917
- name: gamma_z.gaussian.ratio_1.bin_7
  value: 0.9212521642848324
  stderr: 0.003140265179127414
- name: density_ratio_z.gaussian.ratio_1.bin_7
  value: 0.9977589672193383
  stderr: 0.008441264924128746
- name: gamma_z.gaussian.ratio_1.bin_8
  value: 0.9125191511060989
  stderr: 0.0042407973248887705
- name: density_ratio_z.gaussian.ratio_1.bin_8
  value: 0.9683980617998407
  stderr: 0.0062135810720664346
- name: gamma_z.gaussian.ratio_1.bin_9
  value: 0.9168835347710367
  stderr: 0.004134281488770757
- name: density_ratio_z.gaussian.ratio_1.bin_9
  value: 0.942568434459218
  stderr: 0.006595487554105822
- name: gamma_z.gaussian.ratio_1.bin_10
  value: 0.9111079562784506
  stderr: 0.004219599633204558
- name: density_ratio_z.gaussian.ratio_1.bin_10
  value: 0.9290866616313292
  stderr: 0.005386137464964906
- name: gamma_z.gaussian.ratio_1.bin_11
  value: 0.9047037175994413
  stderr: 0.004226280217394102
- name: density_ratio_z.gaussian.ratio_1.bin_11
  value: 0.9101836872336045
  stderr: 0.004961295056296393
- name: gamma_z.gaussian.ratio_1.bin_12
  value: 0.9041977685585478
  stderr: 0.0033703342661938374
- name: density_ratio_z.gaussian.ratio_1.bin_12
  value: 0.8917510117384725
  stderr: 0.005036839671758658
- name: gamma_z.gaussian.ratio_1.bin_13
  value: 0.902205573774358
  stderr: 0.002649467707394152
- name: density_ratio_z.gaussian.ratio_1.bin_13
  value: 0.8823976789592421
  stderr: 0.0046291106493818795
- name: gamma_z.gaussian.ratio_1.bin_14
  value: 0.8989556515851292
  stderr: 0.0032164604161738545
- name: density_ratio_z.gaussian.ratio_1.bin_14
  value: 0.8782545877739228
  stderr: 0.006572137554349819
- name: gamma_z.gaussian.ratio_1.bin_15
  value: 0.9006449350953166
  stderr: 0.0023528608190159527
- name: density_ratio_z.gaussian.ratio_1.bin_15
  value: 0.8685379541915627
  stderr: 0.005012526010649987
- name: gamma_z.gaussian.ratio_1.bin_16
  value: 0.8996933527163964
  stderr: 0.002925659360898105
- name: density_ratio_z.gaussian.ratio_1.bin_16
  value: 0.8675234122960291
  stderr: 0.005025964782260037
- name: gamma_z.gaussian.ratio_1.bin_17
  value: 0.8984072011969726
  stderr: 0.0029456871036163353
- name: density_ratio_z.gaussian.ratio_1.bin_17
  value: 0.8732821498983524
  stderr: 0.006708688707685022
- name: gamma_z.gaussian.ratio_1.bin_18
  value: 0.9008213434187087
  stderr: 0.003761235839659499
- name: density_ratio_z.gaussian.ratio_1.bin_18
  value: 0.8802573910524472
  stderr: 0.006014179969772989
- name: gamma_z.gaussian.ratio_1.bin_19
  value: 0.9028374818757604
  stderr: 0.004167268528012143
- name: density_ratio_z.gaussian.ratio_1.bin_19
  value: 0.8907131199119558
  stderr: 0.004599441647142248
- name: gamma_z.gaussian.ratio_1.bin_20
  value: 0.9074461168257983
  stderr: 0.002856606965828504
- name: density_ratio_z.gaussian.ratio_1.bin_20
  value: 0.9038430295327228
  stderr: 0.004830703032312955
- name: gamma_z.gaussian.ratio_1.bin_21
  value: 0.9097581446712643
  stderr: 0.0019870717642473225
- name: density_ratio_z.gaussian.ratio_1.bin_21
  value: 0.9184164534258944
  stderr: 0.005315177339083116
- name: gamma_z.gaussian.ratio_1.bin_22
  value: 0.9109880376122486
  stderr: 0.002518151838945507
- name: density_ratio_z.gaussian.ratio_1.bin_22
  value: 0.9418778015516324
  stderr: 0.006286165689451871
- name: gamma_z.gaussian.ratio_1.bin_23
  value: 0.9177165833850012
  stderr: 0.0034038263653115384
- name: density_ratio_z.gaussian.ratio_1.bin_23
  value: 0.9653690639121499
  stderr: 0.00699533590062973
- name: gamma_z.gaussian.ratio_1.bin_24
  value: 0.9176472178985722
  stderr: 0.004237186261273796
- name: density_ratio_z.gaussian.ratio_1.bin_24
  value: 1.0059270870498371
  stderr: 0.008421594849896278
- name: gamma_z.gaussian.ratio_1.bin_25
  value: 0.9216631776971885
  stderr: 0.003764841376390311
- name: density_ratio_z.gaussian.ratio_1.bin_25
  value: 1.045356918140517
  stderr: 0.009399043386425155
- name: gamma_z.gaussian.ratio_1.bin_26
  value: 0.9230043730304696
  stderr: 0.004131766156768709
- name: density_ratio_z.gaussian.ratio_1.bin_26
  value: 1.0807157562032677
  stderr: 0.00690720000967577
- name: gamma_z.gaussian.ratio_1.bin_27
  value: 0.9273328345204395
  stderr: 0.004013420125200583
- name: density_ratio_z.gaussian.ratio_1.bin_27
  value: 1.1266896656101097
  stderr: 0.009804022861380763
- name: gamma_z.gaussian.ratio_1.bin_28
  value: 0.9294556301110168
  stderr: 0.004880643911702147
- name: density_ratio_z.gaussian.ratio_1.bin_28
  value: 1.1663100968832079
  stderr: 0.012861542820295654
- name: gamma_z.gaussian.ratio_1.bin_29
  value: 0.9284757995616052
  stderr: 0.004764267244229882
- name: density_ratio_z.gaussian.ratio_1.bin_29
  value: 1.2298208591582303
  stderr: 0.012150222595307944
- name: gamma_z.gaussian.ratio_1.bin_30
  value: 0.9299225056984437
  stderr: 0.004301193027171092
- name: density_ratio_z.gaussian.ratio_1.bin_30
  value: 1.2900781564350878
  stderr: 0.01324074524063101
- name: gamma_z.gaussian.ratio_1.bin_31
  value: 0.9484442129061276
  stderr: 0.004206460468652273
- name: density_ratio_z.gaussian.ratio_1.bin_31
  value: 1.3194569891751493
  stderr: 0.01625525147943809
- name: gamma_z.gaussian.ratio_5.bin_0
  value: 0.3358101439681344
  stderr: 0.0018270569250348526
- name: density_ratio_z.gaussian.ratio_5.bin_0
  value: 2.1797207244144845
  stderr: 0.02427810473840566
- name: gamma_z.gaussian.ratio_5.bin_1
  value: 0.4552337927851596
  stderr: 0.0021234414012867276
- name: density_ratio_z.gaussian.ratio_5.bin_1
  value: 1.636079646667937
  stderr: 0.01537983800578312
- name: gamma_z.gaussian.ratio_5.bin_2
  value: 0.5612898460884336
  stderr: 0.002666335125534201
- name: density_ratio_z.gaussian.ratio_5.bin_2
  value: 1.340815225496078
  stderr: 0.011056670079923466
- name: gamma_z.gaussian.ratio_5.bin_3
  value: 0.627813219988452
  stderr: 0.0032237494216944057
- name: density_ratio_z.gaussian.ratio_5.bin_3
  value: 1.19831348393545
  stderr: 0.014560139737778439
- name: gamma_z.gaussian.ratio_5.bin_4
  value: 0.6782958094628381
  stderr: 0.0039018611804247194
- name: density_ratio_z.gaussian.ratio_5.bin_4
  value: 1.1026189234790291
  stderr: 0.010113693769448713
- name: gamma_z.gaussian.ratio_5.bin_5
  value: 0.7181521650384423
  stderr: 0.002981142178741293
- name: density_ratio_z.gaussian.ratio_5.bin_5
  value: 1.0298245818699514
  stderr: 0.006980676583212842
- name: gamma_z.gaussian.ratio_5.bin_6
  value: 0.7457736179228602
  stderr: 0.003586007479709233
- name: density_ratio_z.gaussian.ratio_5.bin_6
  value: 0.9787763814640361
  stderr: 0.005092606299148152
- name: gamma_z.gaussian.ratio_5.bin_7
  value: 0.769815077266036
  stderr: 0.0025471684399510936
- name: density_ratio_z.gaussian.ratio_5.bin_7
  value: 0.9350501776050495
  stderr: 0.0047728913227522
- name: gamma_z.gaussian.ratio_5.bin_8
  value: 0.7923308640210663
  stderr: 0.0018145059376795507
- name: density_ratio_z.gaussian.ratio_5.bin_8
  value: 0.8987360518667643
  stderr: 0.003801730556439466
- name: gamma_z.gaussian.ratio_5.bin_9
  value: 0.8085725155205555
  stderr: 0.0020640041473440934
- name: density_ratio_z.gaussian.ratio_5.bin_9
  value: 0.8750851521383862
  stderr: 0.00329140781890712
- name: gamma_z.gaussian.ratio_5.bin_10
  value: 0.8135684582828308
  stderr: 0.002221899053214199
- name: density_ratio_z.gaussian.ratio_5.bin_10
  value: 0.8544260964442774
  stderr: 0.003313382021896325
- name: gamma_z.gaussian.ratio_5.bin_11
  value: 0.8202507252197974
  stderr: 0.002920385231214352
- name: density_ratio_z.gaussian.ratio_5.bin_11
  value: 0.8383727257788987
  stderr: 0.004158870160503524
- name: gamma_z.gaussian.ratio_5.bin_12
  value: 0.8254788291154562
  stderr: 0.003044866220754206
- name: density_ratio_z.gaussian.ratio_5.bin_12
  value: 0.8251608265362828
  stderr: 0.003958643405408502
- name: gamma_z.gaussian.ratio_5.bin_13
  value: 0.8320207346513364
  stderr: 0.0027908023280100937
- name: density_ratio_z.gaussian.ratio_5.bin_13
  value: 0.8132281124231877
  stderr: 0.004295654765490528
- name: gamma_z.gaussian.ratio_5.bin_14
  value: 0.8339926999761281
  stderr: 0.0020073856293697395
- name: density_ratio_z.gaussian.ratio_5.bin_14
  value: 0.8063609536066128
  stderr: 0.0044146425459776085
- name: gamma_z.gaussian.ratio_5.bin_15
  value: 0.8351182085840627
  stderr: 0.0029011647690474402
- name: density_ratio_z.gaussian.ratio_5.bin_15
  value: 0.8005321395644409
  stderr: 0.004572453551082481
- name: gamma_z.gaussian.ratio_5.bin_16
  value: 0.8363532019234076
  stderr: 0.0027775325422532806
- name: density_ratio_z.gaussian.ratio_5.bin_16
  value: 0.8000750625169059
  stderr: 0.0045234489718326
- name: gamma_z.gaussian.ratio_5.bin_17
  value: 0.8351457108924385
  stderr: 0.003189521448989023
- name: density_ratio_z.gaussian.ratio_5.bin_17
  value: 0.8103576300906833
  stderr: 0.005299157700479544
- name: gamma_z.gaussian.ratio_5.bin_18
  value: 0.8334719844584307
  stderr: 0.0030954211095639813
- name: density_ratio_z.gaussian.ratio_5.bin_18
  value: 0.8214880740292674
  stderr: 0.005072961623382627
- name: gamma_z.gaussian.ratio_5.bin_19
  value: 0.8245581163926115
  stderr: 0.002803178429496945
- name: density_ratio_z.gaussian.ratio_5.bin_19
  value: 0.8325249444033523
  stderr: 0.005845609629202113
- name: gamma_z.gaussian.ratio_5.bin_20
  value: 0.8166705321489255
  stderr: 0.0024638768993546466
- name: density_ratio_z.gaussian.ratio_5.bin_20
  value: 0.8421495360570604
  stderr: 0.005688088978668592
- name: gamma_z.gaussian.ratio_5.bin_21
  value: 0.8132276512828494
  stderr: 0.0022587217529930113
- name: density_ratio_z.gaussian.ratio_5.bin_21
  value: 0.8647643558433
  stderr: 0.0044309722512506375
- name: gamma_z.gaussian.ratio_5.bin_22
  value: 0.801338119408249
  stderr: 0.003581677281416852
- name: density_ratio_z.gaussian.ratio_5.bin_22
  value: 0.8893592066829966
  stderr: 0.003490856427940221
- name: gamma_z.gaussian.ratio_5.bin_23
  value: 0.7895990610893807
  stderr: 0.0024940053046546284
- name: density_ratio_z.gaussian.ratio_5.bin_23
  value: 0.913866834181075
  stderr: 0.004759703246677123
- name: gamma_z.gaussian.ratio_5.bin_24
  value: 0.7714620370724966
  stderr: 0.002140508291280126
- name: density_ratio_z.gaussian.ratio_5.bin_24
  value: 0.9519649167566839
  stderr: 0.005867633754463438
- name: gamma_z.gaussian.ratio_5.bin_25
  value: 0.7455025695221653
  stderr: 0.0029215576122545712
- name: density_ratio_z.gaussian.ratio_5.bin_25
  value: 0.9967418135404461
  stderr: 0.006780487011180334
- name: gamma_z.gaussian.ratio_5.bin_26
  value: 0.7175254007530505
  stderr: 0.0024625491721232415
- name: density_ratio_z.gaussian.ratio_5.bin_26
  value: 1.0492088620111373
  stderr: 0.007232590860758099
- name: gamma_z.gaussian.ratio_5.bin_27
  value: 0.6744253173098135
  stderr: 0.0020346692068478906
- name: density_ratio_z.gaussian.ratio_5.bin_27
  value: 1.1268220079213624
  stderr: 0.007396336233116793
- name: gamma_z.gaussian.ratio_5.bin_28
  value: 0.6305925725079901
  stderr: 0.0021529912924563178
- name: density_ratio_z.gaussian.ratio_5.bin_28
  value: 1.223500544866628
  stderr: 0.009561547740987093
- name: gamma_z.gaussian.ratio_5.bin_29
  value: 0.5618612672066603
  stderr: 0.0021163666188058366
- name: density_ratio_z.gaussian.ratio_5.bin_29
  value: 1.3649198767479291
  stderr: 0.007924074142782712
- name: gamma_z.gaussian.ratio_5.bin_30
  value: 0.4565287448805004
  stderr: 0.0011370568506656234
- name: density_ratio_z.gaussian.ratio_5.bin_30
  value: 1.67173475503135
  stderr: 0.011153830866333073
- name: gamma_z.gaussian.ratio_5.bin_31
  value: 0.33836887281503947
  stderr: 0.002590470585253911
- name: density_ratio_z.gaussian.ratio_5.bin_31
  value: 2.2418959205048723
  stderr: 0.021030056336438632
- name: gamma_z.gaussian.ratio_25.bin_0
  value: 0.13503818059603181
  stderr: 0.0008449614336283316
- name: density_ratio_z.gaussian.ratio_25.bin_0
  value: 3.4553560623350226
  stderr: 0.03506677450031151
- name: gamma_z.gaussian.ratio_25.bin_1
  value: 0.26617428340770505
  stderr: 0.0012360518022355483
- name: density_ratio_z.gaussian.ratio_25.bin_1
  value: 1.7914716312614338
  stderr: 0.014692252070319049
- name: gamma_z.gaussian.ratio_25.bin_2
  value: 0.3881471025970828
  stderr: 0.0017744955405448993
- name: density_ratio_z.gaussian.ratio_25.bin_2
  value: 1.3387604226145218
  stderr: 0.008730463996110738
- name: gamma_z.gaussian.ratio_25.bin_3
  value: 0.47411976749988466
  stderr: 0.0016537272306171083
- name: density_ratio_z.gaussian.ratio_25.bin_3
  value: 1.1505937913996256
  stderr: 0.007115315673705613
- name: gamma_z.gaussian.ratio_25.bin_4
  value: 0.5396266675797203
  stderr: 0.002511413105358703
- name: density_ratio_z.gaussian.ratio_25.bin_4
  value: 1.0474277727847054
  stderr: 0.007121647382884823
- name: gamma_z.gaussian.ratio_25.bin_5
  value: 0.5941121743153127
  stderr: 0.003136085123453488
- name: density_ratio_z.gaussian.ratio_25.bin_5
  value: 0.9654416339110512
  stderr: 0.006900216519505343
- name: gamma_z.gaussian.ratio_25.bin_6
  value: 0.6409194035728712
  stderr: 0.0029594958437682882
- name: density_ratio_z.gaussian.ratio_25.bin_6
  value: 0.9039140252648024
  stderr: 0.007574177752834137
- name: gamma_z.gaussian.ratio_25.bin_7
  value: 0.6776813088715702
  stderr: 0.002189028350734057
- name: density_ratio_z.gaussian.ratio_25.bin_7
  value: 0.8683908396832456
  stderr: 0.005837546555297881
- name: gamma_z.gaussian.ratio_25.bin_8
  value: 0.702269848894898
  stderr: 0.0031176616135095273
- name: density_ratio_z.gaussian.ratio_25.bin_8
  value: 0.8391184084827146
  stderr: 0.005244605708738511
- name: gamma_z.gaussian.ratio_25.bin_9
  value: 0.7245060537258612
  stderr: 0.0034305430292706574
- name: density_ratio_z.gaussian.ratio_25.bin_9
  value: 0.8084420309003324
  stderr: 0.005113644122391676
- name: gamma_z.gaussian.ratio_25.bin_10
  value: 0.7455790298809317
  stderr: 0.003445391651443193
- name: density_ratio_z.gaussian.ratio_25.bin_10
  value: 0.7866831427728652
  stderr: 0.005928279192702478
- name: gamma_z.gaussian.ratio_25.bin_11
  value: 0.7640839613680659
  stderr: 0.0035050946109357033
- name: density_ratio_z.gaussian.ratio_25.bin_11
  value: 0.7691719936174687
  stderr: 0.004430526170322477
- name: gamma_z.gaussian.ratio_25.bin_12
  value: 0.7718411107891824
  stderr: 0.0039009418094906457
- name: density_ratio_z.gaussian.ratio_25.bin_12
  value: 0.7618248229320302
  stderr: 0.0038040543422109946
- name: gamma_z.gaussian.ratio_25.bin_13
  value: 0.7768869907401177
  stderr: 0.002788589064413083
- name: density_ratio_z.gaussian.ratio_25.bin_13
  value: 0.7554182244061638
  stderr: 0.003334623994066097
- name: gamma_z.gaussian.ratio_25.bin_14
  value: 0.7872471870469233
  stderr: 0.0033624468284770546
- name: density_ratio_z.gaussian.ratio_25.bin_14
  value: 0.7486945829298207
  stderr: 0.003211916585297736
- name: gamma_z.gaussian.ratio_25.bin_15
  value: 0.7899162709218562
  stderr: 0.003561913697019623
- name: density_ratio_z.gaussian.ratio_25.bin_15
  value: 0.7448537606507231
  stderr: 0.0043267544658582326
- name: gamma_z.gaussian.ratio_25.bin_16
  value: 0.7883463497537458
  stderr: 0.003345038427051931
- name: density_ratio_z.gaussian.ratio_25.bin_16
  value: 0.7445944886655765
  stderr: 0.004237650816859096
- name: gamma_z.gaussian.ratio_25.bin_17
  value: 0.7875313364972923
  stderr: 0.0032229634599480776
- name: density_ratio_z.gaussian.ratio_25.bin_17
  value: 0.7463256869602305
  stderr: 0.003648695271758828
- name: gamma_z.gaussian.ratio_25.bin_18
  value: 0.7822449954571352
  stderr: 0.003626260776319818
- name: density_ratio_z.gaussian.ratio_25.bin_18
  value: 0.7477164281912494
  stderr: 0.004443683308640752
- name: gamma_z.gaussian.ratio_25.bin_19
  value: 0.774412380913821
  stderr: 0.00373690551454368
- name: density_ratio_z.gaussian.ratio_25.bin_19
  value: 0.7594238115216444
  stderr: 0.00405358294730111
- name: gamma_z.gaussian.ratio_25.bin_20
  value: 0.7611416017755135
  stderr: 0.003003562788662395
- name: density_ratio_z.gaussian.ratio_25.bin_20
  value: 0.7724227013370147
  stderr: 0.004107533427766643
- name: gamma_z.gaussian.ratio_25.bin_21
  value: 0.7460368048571187
  stderr: 0.00425734200402261
- name: density_ratio_z.gaussian.ratio_25.bin_21
  value: 0.785999543973245
  stderr: 0.005420853711856605
- name: gamma_z.gaussian.ratio_25.bin_22
  value: 0.7258719549033943
  stderr: 0.0030491784339495022
- name: density_ratio_z.gaussian.ratio_25.bin_22
  value: 0.8068530633453348
  stderr: 0.0068684444414025434
- name: gamma_z.gaussian.ratio_25.bin_23
  value: 0.7087536871682041
  stderr: 0.003463866125528044
- name: density_ratio_z.gaussian.ratio_25.bin_23
  value: 0.8296358560078823
  stderr: 0.007023498336166344
- name: gamma_z.gaussian.ratio_25.bin_24
  value: 0.6827135233644192
  stderr: 0.0028128160431629035
- name: density_ratio_z.gaussian.ratio_25.bin_24
  value: 0.8592365186767768
  stderr: 0.005768983418206084
- name: gamma_z.gaussian.ratio_25.bin_25
  value: 0.6443681858220986
  stderr: 0.0020542725849474557
- name: density_ratio_z.gaussian.ratio_25.bin_25
  value: 0.9053662002100561
  stderr: 0.006328078090439658
- name: gamma_z.gaussian.ratio_25.bin_26
  value: 0.5984265636832654
  stderr: 0.0016533869935430193
- name: density_ratio_z.gaussian.ratio_25.bin_26
  value: 0.9534995617652486
  stderr: 0.008028448816569795
- name: gamma_z.gaussian.ratio_25.bin_27
  value: 0.5475101927124619
  stderr: 0.002061971969613013
- name: density_ratio_z.gaussian.ratio_25.bin_27
  value: 1.0219474807559559
  stderr: 0.007290607800329704
- name: gamma_z.gaussian.ratio_25.bin_28
  value: 0.4762696147995916
  stderr: 0.001975626582413388
- name: density_ratio_z.gaussian.ratio_25.bin_28
  value: 1.1465330084356549
  stderr: 0.008044968852621591
- name: gamma_z.gaussian.ratio_25.bin_29
  value: 0.39089726495067123
  stderr: 0.0019085817731858358
- name: density_ratio_z.gaussian.ratio_25.bin_29
  value: 1.3161944572176325
  stderr: 0.009155635040802922
- name: gamma_z.gaussian.ratio_25.bin_30
  value: 0.26942888177045576
  stderr: 0.0012047803016119443
- name: density_ratio_z.gaussian.ratio_25.bin_30
  value: 1.775710749224769
  stderr: 0.013349984402707139
- name: gamma_z.gaussian.ratio_25.bin_31
  value: 0.13672549706027318
  stderr: 0.0006542951668965978
- name: density_ratio_z.gaussian.ratio_25.bin_31
  value: 3.414999699957761
  stderr: 0.027267643699571107
- name: bulk_gamma.maxwell.ratio_1
  value: 0.9197039508658519
  stderr: 0.001152943477154208
  headline: true
- name: centre_gamma.maxwell.ratio_1
  value: 0.9081756593984807
  stderr: 0.002970948981375317
  headline: true
- name: pooled_central_gamma.maxwell.ratio_1
  value: 0.9222203477776135
  stderr: 0.0011730522396818954
- name: stationarity_z.bulk_gamma.maxwell.ratio_1
  value: -0.7256103304840623
  stderr: 1.0
- name: stationarity_z.centre_gamma.maxwell.ratio_1
  value: -0.9295348643287941
  stderr: 1.0
- name: stationarity_z.wall_gamma.maxwell.ratio_1
  value: -0.10531902634316045
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.maxwell.ratio_1
  value: 0.7478655114664595
  stderr: 1.0
- name: emission_energy_over_heating.a.maxwell.ratio_1
  value: 2.998999175896716
  stderr: 0.003597811672744315
- name: wall_power.a.maxwell.ratio_1
  value: 3.9520240481142923
  stderr: 0.0119463676591341
- name: emission_energy_over_heating.b.maxwell.ratio_1
  value: 2.986354004087789
  stderr: 0.0067218513412373075
- name: wall_power.b.maxwell.ratio_1
  value: 1.3594818858891509
  stderr: 0.008043344876403912
- name: emission_energy_over_heating_exact.maxwell.ratio_1
  value: 3.0
  stderr: 0.0
- name: wall_gamma.maxwell.ratio_1
  value: 0.9899485144667904
  stderr: 0.00294571331331078
  headline: true
- name: bulk_dome.maxwell.ratio_1
  value: -0.019219997324085525
  stderr: 0.002459542044679576
- name: wall_to_bulk_change.maxwell.ratio_1
  value: -0.07024456360093856
  stderr: 0.003101322792208851
- name: bulk_dome_over_wall_change.maxwell.ratio_1
  value: 0.2736154420899373
  stderr: 0.033580770520632026
- name: wall_nearer_heating_ratio_than_bulk.maxwell.ratio_1
  value: 0.07024456360093856
  stderr: 0.003101322792208851
- name: wall_density_ratio.maxwell.ratio_1
  value: 1.3225917114850096
  stderr: 0.0075692804142817195
- name: centre_density_ratio.maxwell.ratio_1
  value: 0.865623548110811
  stderr: 0.004465443489082599
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_1
  value: 0.013523541461443744
  stderr: 0.0020103655099066777
  headline: true
- name: bulk_gamma.maxwell.ratio_5
  value: 0.820981651773629
  stderr: 0.0013793447797460481
  headline: true
- name: centre_gamma.maxwell.ratio_5
  value: 0.8389132787742664
  stderr: 0.002985593267381253
  headline: true
- name: pooled_central_gamma.maxwell.ratio_5
  value: 0.8222097393850711
  stderr: 0.0013958195165772167
- name: stationarity_z.bulk_gamma.maxwell.ratio_5
  value: 0.7833644614683851
  stderr: 1.0
- name: stationarity_z.centre_gamma.maxwell.ratio_5
  value: 1.6157215844839345
  stderr: 1.0
- name: stationarity_z.wall_gamma.maxwell.ratio_5
  value: 0.8408120534908998
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.maxwell.ratio_5
  value: -0.14060160270449157
  stderr: 1.0
- name: emission_energy_over_heating.a.maxwell.ratio_5
  value: 3.00750641214614
  stderr: 0.004802744321012022
- name: wall_power.a.maxwell.ratio_5
  value: 0.5212279428659801
  stderr: 0.022912903118182257
- name: emission_energy_over_heating.b.maxwell.ratio_5
  value: 3.001017672762896
  stderr: 0.005618783166740217
- name: wall_power.b.maxwell.ratio_5
  value: 15.925346818299623
  stderr: 0.06782862017636776
- name: emission_energy_over_heating_exact.maxwell.ratio_5
  value: 3.0
  stderr: 0.0
- name: wall_gamma.maxwell.ratio_5
  value: 0.3849284761111376
  stderr: 0.0011220146542759333
  headline: true
- name: bulk_dome.maxwell.ratio_5
  value: 0.03044526939161485
  stderr: 0.0021936381738712043
- name: wall_to_bulk_change.maxwell.ratio_5
  value: 0.4360531756624914
  stderr: 0.001990821642335257
- name: bulk_dome_over_wall_change.maxwell.ratio_5
  value: 0.06982008408804646
  stderr: 0.004936983209259794
- name: wall_nearer_heating_ratio_than_bulk.maxwell.ratio_5
  value: 0.43605317566249147
  stderr: 0.0019908216423352703
- name: wall_density_ratio.maxwell.ratio_5
  value: 2.1820126814091534
  stderr: 0.00900420431114612
- name: centre_density_ratio.maxwell.ratio_5
  value: 0.7984358222703966
  stderr: 0.003578490441808244
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_5
  value: 0.0015005634631585218
  stderr: 0.0016659776859285626
  headline: true
- name: bulk_gamma.maxwell.ratio_25
  value: 0.7573523118486416
  stderr: 0.0014248461266641512
  headline: true
- name: centre_gamma.maxwell.ratio_25
  value: 0.7882379094343124
  stderr: 0.0020768256701076326
  headline: true
- name: pooled_central_gamma.maxwell.ratio_25
  value: 0.7568143053394044
  stderr: 0.001422547135403982
- name: stationarity_z.bulk_gamma.maxwell.ratio_25
  value: 0.19620263269126417
  stderr: 1.0
- name: stationarity_z.centre_gamma.maxwell.ratio_25
  value: 1.0046818629387186
  stderr: 1.0
- name: stationarity_z.wall_gamma.maxwell.ratio_25
  value: 2.229566730765609
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.maxwell.ratio_25
  value: -0.2081438905862723
  stderr: 1.0
- name: emission_energy_over_heating.a.maxwell.ratio_25
  value: 3.0008280684671607
  stderr: 0.003070426269981203
- name: wall_power.a.maxwell.ratio_25
  value: -62.799582616441434
  stderr: 0.33428340511173565
- name: emission_energy_over_heating.b.maxwell.ratio_25
  value: 2.997843628382909
  stderr: 0.006834844733563004
- name: wall_power.b.maxwell.ratio_25
  value: 190.77296360043428
  stderr: 0.8907255147356673
- name: emission_energy_over_heating_exact.maxwell.ratio_25
  value: 3.0
  stderr: 0.0
- name: wall_gamma.maxwell.ratio_25
  value: 0.1607884824790268
  stderr: 0.00039161283620569004
  headline: true
- name: bulk_dome.maxwell.ratio_25
  value: 0.051761712606331334
  stderr: 0.0019686183692896662
- name: wall_to_bulk_change.maxwell.ratio_25
  value: 0.5965638293696148
  stderr: 0.0014783350647020119
- name: bulk_dome_over_wall_change.maxwell.ratio_25
  value: 0.08676642809710337
  stderr: 0.0032617342298694174
- name: wall_nearer_heating_ratio_than_bulk.maxwell.ratio_25
  value: 0.5965638293696147
  stderr: 0.0014783350647020249
- name: wall_density_ratio.maxwell.ratio_25
  value: 3.433655762071449
  stderr: 0.012581910475177533
- name: centre_density_ratio.maxwell.ratio_25
  value: 0.7288469447367186
  stderr: 0.0042846964138029495
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_25
  value: -0.0011895359447373632
  stderr: 0.0023579116096408424
  headline: true
- name: bulk_gamma_spread.maxwell.ratio_5_minus_ratio_1
  value: -0.09872229909222285
  stderr: 0.0017977404381403646
- name: bulk_gamma_spread.maxwell.ratio_25_minus_ratio_5
  value: -0.06362933992498743
  stderr: 0.001983123421797672
- name: gamma_z.maxwell.ratio_1.bin_0
  value: 0.9912375516493103
  stderr: 0.003631428348866184
- name: density_ratio_z.maxwell.ratio_1.bin_0
  value: 1.335014386566622
  stderr: 0.009922545178808733
- name: gamma_z.maxwell.ratio_1.bin_1
  value: 0.99295421902317
  stderr: 0.002930373392842884
- name: density_ratio_z.maxwell.ratio_1.bin_1
  value: 1.3026667366858893
  stderr: 0.0100983247450095
- name: gamma_z.maxwell.ratio_1.bin_2
  value: 0.9911995097521822
  stderr: 0.0029886255527445294
- name: density_ratio_z.maxwell.ratio_1.bin_2
  value: 1.2470630609873437
  stderr: 0.008375188003819825
- name: gamma_z.maxwell.ratio_1.bin_3
  value: 0.9799790369305684
  stderr: 0.0026795316044572154
- name: density_ratio_z.maxwell.ratio_1.bin_3
  value: 1.1997144339958823
  stderr: 0.008598660720108666
- name: gamma_z.maxwell.ratio_1.bin_4
  value: 0.9754595209822131
  stderr: 0.0020272407135928042
- name: density_ratio_z.maxwell.ratio_1.bin_4
  value: 1.1500441397150751
  stderr: 0.007258772232703599
- name: gamma_z.maxwell.ratio_1.bin_5
  value: 0.966833357847764
  stderr: 0.0025121156646447343
- name: density_ratio_z.maxwell.ratio_1.bin_5
  value: 1.0959958654639437
  stderr: 0.007047662476158119
- name: gamma_z.maxwell.ratio_1.bin_6
  value: 0.9543060670825129
  stderr: 0.003965317805776238
- name: density_ratio_z.maxwell.ratio_1.bin_6
  value: 1.0620395013776436
  stderr: 0.00667259414984049
- name: gamma_z.maxwell.ratio_1.bin_7
  value: 0.9482084484277533
  stderr: 0.003965968098334591
- name: density_ratio_z.maxwell.ratio_1.bin_7
  value: 1.018224471852686
  stderr: 0.00745705877299598
- name: gamma_z.maxwell.ratio_1.bin_8
  value: 0.9417658174100259
  stderr: 0.0034425377251506703
- name: density_ratio_z.maxwell.ratio_1.bin_8
  value: 0.9859313493783581
  stderr: 0.006854762114111743
- name: gamma_z.maxwell.ratio_1.bin_9
  value: 0.9336704948976026
  stderr: 0.0030455861137587193
- name: density_ratio_z.maxwell.ratio_1.bin_9
  value: 0.9506956312862339
  stderr: 0.005021420319485218
- name: gamma_z.maxwell.ratio_1.bin_10
  value: 0.9261867774012086
  stderr: 0.003163278777767158
- name: density_ratio_z.maxwell.ratio_1.bin_10
  value: 0.9307992878537574
  stderr: 0.005432369685607336
- name: gamma_z.maxwell.ratio_1.bin_11
  value: 0.9233575892925552
  stderr: 0.0027887029604602557
- name: density_ratio_z.maxwell.ratio_1.bin_11
  value: 0.9107018539799742
  stderr: 0.004374345756323463
- name: gamma_z.maxwell.ratio_1.bin_12
  value: 0.9156162931418682
  stderr: 0.002867974834045451
- name: density_ratio_z.maxwell.ratio_1.bin_12
  value: 0.8962532396249762
  stderr: 0.003978569671903488
- name: gamma_z.maxwell.ratio_1.bin_13
  value: 0.9102938679092637
  stderr: 0.0026473924526626983
- name: density_ratio_z.maxwell.ratio_1.bin_13
  value: 0.8816200362497355
  stderr: 0.0033709280203928324
- name: gamma_z.maxwell.ratio_1.bin_14
  value: 0.9064551156168351
  stderr: 0.0026923672150784236
- name: density_ratio_z.maxwell.ratio_1.bin_14
  value: 0.8728540743435403
  stderr: 0.0037253021616697876
- name: gamma_z.maxwell.ratio_1.bin_15
  value: 0.9071637016834592
  stderr: 0.0035581536225424656
- name: density_ratio_z.maxwell.ratio_1.bin_15
  value: 0.8681353211940566
  stderr: 0.005032784039120359
- name: gamma_z.maxwell.ratio_1.bin_16
  value: 0.9086258112299347
  stderr: 0.004401220726911524
- name: density_ratio_z.maxwell.ratio_1.bin_16
  value: 0.8631167512079035
  stderr: 0.004541025599300912
- name: gamma_z.maxwell.ratio_1.bin_17
  value: 0.9104580090636938
  stderr: 0.0036387686972502507
- name: density_ratio_z.maxwell.ratio_1.bin_17
  value: 0.8677952188641416
  stderr: 0.00449383190304165
- name: gamma_z.maxwell.ratio_1.bin_18
  value: 0.9116745695263921
  stderr: 0.0038595583450108137
- name: density_ratio_z.maxwell.ratio_1.bin_18
  value: 0.8762477353713779
  stderr: 0.004743625372554202
- name: gamma_z.maxwell.ratio_1.bin_19
  value: 0.9104642494590258
  stderr: 0.0032884840394498413
- name: density_ratio_z.maxwell.ratio_1.bin_19
  value: 0.8916889641958496
  stderr: 0.00500484161852724
- name: gamma_z.maxwell.ratio_1.bin_20
  value: 0.9179117683670747
  stderr: 0.003347041041476761
- name: density_ratio_z.maxwell.ratio_1.bin_20
  value: 0.9060754097492174
  stderr: 0.005258808769633414
- name: gamma_z.maxwell.ratio_1.bin_21
  value: 0.9259753346616043
  stderr: 0.003686025705035372
- name: density_ratio_z.maxwell.ratio_1.bin_21
  value: 0.9261446649567344
  stderr: 0.0053893467458856195
- name: gamma_z.maxwell.ratio_1.bin_22
  value: 0.9304516050086882
  stderr: 0.003484820482270274
- name: density_ratio_z.maxwell.ratio_1.bin_22
  value: 0.9536621549987192
  stderr: 0.004251708172189144
- name: gamma_z.maxwell.ratio_1.bin_23
  value: 0.9351922091843968
  stderr: 0.0028562429139951293
- name: density_ratio_z.maxwell.ratio_1.bin_23
  value: 0.9841862994934238
  stderr: 0.006155817034361309
- name: gamma_z.maxwell.ratio_1.bin_24
  value: 0.9424514796325364
  stderr: 0.004419218224629634
- name: density_ratio_z.maxwell.ratio_1.bin_24
  value: 1.0156127232715866
  stderr: 0.00631615752029714
- name: gamma_z.maxwell.ratio_1.bin_25
  value: 0.953695323418583
  stderr: 0.0037575751965121355
- name: density_ratio_z.maxwell.ratio_1.bin_25
  value: 1.0548328308098613
  stderr: 0.006757636109977825
- name: gamma_z.maxwell.ratio_1.bin_26
  value: 0.9673723632361987
  stderr: 0.0035998720172111154
- name: density_ratio_z.maxwell.ratio_1.bin_26
  value: 1.0842962540302001
  stderr: 0.008298897179161928
- name: gamma_z.maxwell.ratio_1.bin_27
  value: 0.972484646089604
  stderr: 0.003692944272089636
- name: density_ratio_z.maxwell.ratio_1.bin_27
  value: 1.134279016606586
  stderr: 0.0079269103454844
- name: gamma_z.maxwell.ratio_1.bin_28
  value: 0.9795819175305432
  stderr: 0.003697519949010023
- name: density_ratio_z.maxwell.ratio_1.bin_28
  value: 1.1834491426965745
  stderr: 0.008710964892966942
- name: gamma_z.maxwell.ratio_1.bin_29
  value: 0.982408278728871
  stderr: 0.004897254220930054
- name: density_ratio_z.maxwell.ratio_1.bin_29
  value: 1.2387945122400232
  stderr: 0.01126788225602774
- name: gamma_z.maxwell.ratio_1.bin_30
  value: 0.9937166018218936
  stderr: 0.0032261325125101156
- name: density_ratio_z.maxwell.ratio_1.bin_30
  value: 1.2752028047884183
  stderr: 0.011235429301343428
- name: gamma_z.maxwell.ratio_1.bin_31
  value: 0.9885763336733581
  stderr: 0.004531450514189975
- name: density_ratio_z.maxwell.ratio_1.bin_31
  value: 1.31025150670194
  stderr: 0.015034871581934154
- name: gamma_z.maxwell.ratio_5.bin_0
  value: 0.3829523037658759
  stderr: 0.0016544927536053155
- name: density_ratio_z.maxwell.ratio_5.bin_0
  value: 2.192335925247693
  stderr: 0.016535868307345755
- name: gamma_z.maxwell.ratio_5.bin_1
  value: 0.4588591405607321
  stderr: 0.0013921638879969202
- name: density_ratio_z.maxwell.ratio_5.bin_1
  value: 1.775056279024052
  stderr: 0.011788668126892976
- name: gamma_z.maxwell.ratio_5.bin_2
  value: 0.5515689767521477
  stderr: 0.0025232905870484507
- name: density_ratio_z.maxwell.ratio_5.bin_2
  value: 1.4647856775601282
  stderr: 0.010551140443644549
- name: gamma_z.maxwell.ratio_5.bin_3
  value: 0.617254029966881
  stderr: 0.0031519780182838876
- name: density_ratio_z.maxwell.ratio_5.bin_3
  value: 1.2857870342435356
  stderr: 0.010833582340301427
- name: gamma_z.maxwell.ratio_5.bin_4
  value: 0.6651350468890008
  stderr: 0.002615765510011155
- name: density_ratio_z.maxwell.ratio_5.bin_4
  value: 1.172165054214704
  stderr: 0.00935921015144901
- name: gamma_z.maxwell.ratio_5.bin_5
  value: 0.7122654131831222
  stderr: 0.0025648924191434695
- name: density_ratio_z.maxwell.ratio_5.bin_5
  value: 1.0789736266808703
  stderr: 0.008529924452362168
- name: gamma_z.maxwell.ratio_5.bin_6
  value: 0.7398613338121267
  stderr: 0.0025473061930406213
- name: density_ratio_z.maxwell.ratio_5.bin_6
  value: 1.014278108155085
  stderr: 0.006763148012018427
- name: gamma_z.maxwell.ratio_5.bin_7
  value: 0.769414201875834
  stderr: 0.002179240562755531
- name: density_ratio_z.maxwell.ratio_5.bin_7
  value: 0.9638845836357045
  stderr: 0.004081591740133567
- name: gamma_z.maxwell.ratio_5.bin_8
  value: 0.7927368146621016
  stderr: 0.003540936698890044
- name: density_ratio_z.maxwell.ratio_5.bin_8
  value: 0.9167330998161205
  stderr: 0.005862223870805723
- name: gamma_z.maxwell.ratio_5.bin_9
  value: 0.804417565375634
  stderr: 0.00391336723568547
- name: density_ratio_z.maxwell.ratio_5.bin_9
  value: 0.8892319673905981
  stderr: 0.005667588940309731
- name: gamma_z.maxwell.ratio_5.bin_10
  value: 0.8144006856239382
  stderr: 0.0019247746938849625
- name: density_ratio_z.maxwell.ratio_5.bin_10
  value: 0.8589845942070262
  stderr: 0.0046835856511387485
- name: gamma_z.maxwell.ratio_5.bin_11
  value: 0.8217888035782277
  stderr: 0.0026051905817539517
- name: density_ratio_z.maxwell.ratio_5.bin_11
  value: 0.8430192496584566
  stderr: 0.004457409192394711
- name: gamma_z.maxwell.ratio_5.bin_12
  value: 0.8314152598787491
  stderr: 0.00404486929666003
- name: density_ratio_z.maxwell.ratio_5.bin_12
  value: 0.8233936947884865
  stderr: 0.004796832330401772
- name: gamma_z.maxwell.ratio_5.bin_13
  value: 0.837649767510214
  stderr: 0.0035974499045734803
- name: density_ratio_z.maxwell.ratio_5.bin_13
  value: 0.8120184816572386
  stderr: 0.005025664255577032
- name: gamma_z.maxwell.ratio_5.bin_14
  value: 0.838875156695293
  stderr: 0.004289337223612382
- name: density_ratio_z.maxwell.ratio_5.bin_14
  value: 0.8093193998768612
  stderr: 0.004706280746470717
- name: gamma_z.maxwell.ratio_5.bin_15
  value: 0.8380142717667612
  stderr: 0.003740379920789841
- name: density_ratio_z.maxwell.ratio_5.bin_15
  value: 0.7998153113760783
  stderr: 0.003759914634816683
- name: gamma_z.maxwell.ratio_5.bin_16
  value: 0.8403193846080262
  stderr: 0.0032979470609350494
- name: density_ratio_z.maxwell.ratio_5.bin_16
  value: 0.7970607905895138
  stderr: 0.00422226268297729
- name: gamma_z.maxwell.ratio_5.bin_17
  value: 0.8384443020269846
  stderr: 0.0028035620761423688
- name: density_ratio_z.maxwell.ratio_5.bin_17
  value: 0.7967421121831021
  stderr: 0.004039825390493344
- name: gamma_z.maxwell.ratio_5.bin_18
  value: 0.8354362921299376
  stderr: 0.0026847353778642977
- name: density_ratio_z.maxwell.ratio_5.bin_18
  value: 0.803865615430108
  stderr: 0.003436477577495121
- name: gamma_z.maxwell.ratio_5.bin_19
  value: 0.8294798571395253
  stderr: 0.0034845390233537135
- name: density_ratio_z.maxwell.ratio_5.bin_19
  value: 0.8246624440781352
  stderr: 0.00538394496207066
- name: gamma_z.maxwell.ratio_5.bin_20
  value: 0.8183542558460996
  stderr: 0.00294057372958845
- name: density_ratio_z.maxwell.ratio_5.bin_20
  value: 0.8464393843301468
  stderr: 0.004793748985922624
- name: gamma_z.maxwell.ratio_5.bin_21
  value: 0.8103714568495999
  stderr: 0.003863897554798877
- name: density_ratio_z.maxwell.ratio_5.bin_21
  value: 0.865680023050559
  stderr: 0.004596015105295863
- name: gamma_z.maxwell.ratio_5.bin_22
  value: 0.7992051891085048
  stderr: 0.002868501713944818
- name: density_ratio_z.maxwell.ratio_5.bin_22
  value: 0.887817719800719
  stderr: 0.004523615183657803
- name: gamma_z.maxwell.ratio_5.bin_23
  value: 0.7847973655784676
  stderr: 0.0026164755563262082
- name: density_ratio_z.maxwell.ratio_5.bin_23
  value: 0.9205661917277095
  stderr: 0.004814952898809405
- name: gamma_z.maxwell.ratio_5.bin_24
  value: 0.7665175004239998
  stderr: 0.002851252276194102
- name: density_ratio_z.maxwell.ratio_5.bin_24
  value: 0.962241365318957
  stderr: 0.0037741231670169973
- name: gamma_z.maxwell.ratio_5.bin_25
  value: 0.7394477632765956
  stderr: 0.0024983541283335217
- name: density_ratio_z.maxwell.ratio_5.bin_25
  value: 1.0142172875807023
  stderr: 0.005181101838426869
- name: gamma_z.maxwell.ratio_5.bin_26
  value: 0.7067579398535957
  stderr: 0.002677188005285515
- name: density_ratio_z.maxwell.ratio_5.bin_26
  value: 1.0710917993570617
  stderr: 0.0068792933932379325
- name: gamma_z.maxwell.ratio_5.bin_27
  value: 0.6697999550920058
  stderr: 0.0027721680907288257
- name: density_ratio_z.maxwell.ratio_5.bin_27
  value: 1.157145343832736
  stderr: 0.008057543015471706
- name: gamma_z.maxwell.ratio_5.bin_28
  value: 0.6187795068243064
  stderr: 0.0023022147440864347
- name: density_ratio_z.maxwell.ratio_5.bin_28
  value: 1.2750437296405248
  stderr: 0.008997383241770575
- name: gamma_z.maxwell.ratio_5.bin_29
  value: 0.5506894924212258
  stderr: 0.003158571067166588
- name: density_ratio_z.maxwell.ratio_5.bin_29
  value: 1.4479585460236748
  stderr: 0.012373537540633119
- name: gamma_z.maxwell.ratio_5.bin_30
  value: 0.4585331365142708
  stderr: 0.002491564672014674
- name: density_ratio_z.maxwell.ratio_5.bin_30
  value: 1.767499763205336
  stderr: 0.014187918132717714
- name: gamma_z.maxwell.ratio_5.bin_31
  value: 0.38681676132872994
  stderr: 0.00214669952925386
- name: density_ratio_z.maxwell.ratio_5.bin_31
  value: 2.171747133141409
  stderr: 0.01950455282259122
- name: gamma_z.maxwell.ratio_25.bin_0
  value: 0.16054173397479052
  stderr: 0.000817022255260744
- name: density_ratio_z.maxwell.ratio_25.bin_0
  value: 3.4693475477240936
  stderr: 0.020261873212672955
- name: gamma_z.maxwell.ratio_25.bin_1
  value: 0.24898968973172245
  stderr: 0.001056458263754435
- name: density_ratio_z.maxwell.ratio_25.bin_1
  value: 2.0527163289098507
  stderr: 0.00684843375210063
- name: gamma_z.maxwell.ratio_25.bin_2
  value: 0.3627588448111907
  stderr: 0.0014132043878595292
- name: density_ratio_z.maxwell.ratio_25.bin_2
  value: 1.4620927184810544
  stderr: 0.007121716552441057
- name: gamma_z.maxwell.ratio_25.bin_3
  value: 0.44444164149670473
  stderr: 0.0012481576085504346
- name: density_ratio_z.maxwell.ratio_25.bin_3
  value: 1.240260955477045
  stderr: 0.006371914961762626
- name: gamma_z.maxwell.ratio_25.bin_4
  value: 0.5135187518987958
  stderr: 0.0017421011581946655
- name: density_ratio_z.maxwell.ratio_25.bin_4
  value: 1.10198405273643
  stderr: 0.007173615207997466
- name: gamma_z.maxwell.ratio_25.bin_5
  value: 0.5721137528060939
  stderr: 0.001866245514577344
- name: density_ratio_z.maxwell.ratio_25.bin_5
  value: 0.9995504015231135
  stderr: 0.006016754667083422
- name: gamma_z.maxwell.ratio_25.bin_6
  value: 0.6208203584291143
  stderr: 0.0027254105992489106
- name: density_ratio_z.maxwell.ratio_25.bin_6
  value: 0.9344522285287409
  stderr: 0.004306709269715602
- name: gamma_z.maxwell.ratio_25.bin_7
  value: 0.664516829387449
  stderr: 0.003426941890852889
- name: density_ratio_z.maxwell.ratio_25.bin_7
  value: 0.8750279158848069
  stderr: 0.0038165335829172505
- name: gamma_z.maxwell.ratio_25.bin_8
  value: 0.6998992845277442
  stderr: 0.0036472714231054874
- name: density_ratio_z.maxwell.ratio_25.bin_8
  value: 0.8342811266112768
  stderr: 0.0044643992446164165
- name: gamma_z.maxwell.ratio_25.bin_9
  value: 0.7261388256738212
  stderr: 0.003023991190583701
- name: density_ratio_z.maxwell.ratio_25.bin_9
  value: 0.8018787099472217
  stderr: 0.0046296099619016345
- name: gamma_z.maxwell.ratio_25.bin_10
  value: 0.7445718323827526
  stderr: 0.0030176016055252154
- name: density_ratio_z.maxwell.ratio_25.bin_10
  value: 0.7780227728167098
  stderr: 0.005123633080843567
- name: gamma_z.maxwell.ratio_25.bin_11
  value: 0.762460125227095
  stderr: 0.0029279048811840383
- name: density_ratio_z.maxwell.ratio_25.bin_11
  value: 0.7634365465428016
  stderr: 0.005009247477866959
- name: gamma_z.maxwell.ratio_25.bin_12
  value: 0.776572822236519
  stderr: 0.003475803917681656
- name: density_ratio_z.maxwell.ratio_25.bin_12
  value: 0.7429961633864804
  stderr: 0.00505881428644546
- name: gamma_z.maxwell.ratio_25.bin_13
  value: 0.783067678477263
  stderr: 0.0022732170683087715
- name: density_ratio_z.maxwell.ratio_25.bin_13
  value: 0.7372404972583281
  stderr: 0.0032857805052752243
- name: gamma_z.maxwell.ratio_25.bin_14
  value: 0.7853385083574258
  stderr: 0.0026616009031818592
- name: density_ratio_z.maxwell.ratio_25.bin_14
  value: 0.7374767957340082
  stderr: 0.0035894882370290848
- name: gamma_z.maxwell.ratio_25.bin_15
  value: 0.7897148816658801
  stderr: 0.0034178403612404977
- name: density_ratio_z.maxwell.ratio_25.bin_15
  value: 0.7298981597231244
  stderr: 0.005285249899011333
- name: gamma_z.maxwell.ratio_25.bin_16
  value: 0.78994945164543
  stderr: 0.00266764705681128
- name: density_ratio_z.maxwell.ratio_25.bin_16
  value: 0.7277987354295281
  stderr: 0.004299552683993705
- name: gamma_z.maxwell.ratio_25.bin_17
  value: 0.7879487960685134
  stderr: 0.002953187669754843
- name: density_ratio_z.maxwell.ratio_25.bin_17
  value: 0.7314706006110004
  stderr: 0.003538034220665936
- name: gamma_z.maxwell.ratio_25.bin_18
  value: 0.7811006108064963
  stderr: 0.0033847734075249285
- name: density_ratio_z.maxwell.ratio_25.bin_18
  value: 0.7393219082197905
  stderr: 0.004282273178571564
- name: gamma_z.maxwell.ratio_25.bin_19
  value: 0.7721725959569307
  stderr: 0.00348718655042953
- name: density_ratio_z.maxwell.ratio_25.bin_19
  value: 0.7479100696953722
  stderr: 0.003339932649276384
- name: gamma_z.maxwell.ratio_25.bin_20
  value: 0.7600583582619751
  stderr: 0.003237231799706348
- name: density_ratio_z.maxwell.ratio_25.bin_20
  value: 0.7581009987087884
  stderr: 0.0031907605998393114
- name: gamma_z.maxwell.ratio_25.bin_21
  value: 0.7440766572920103
  stderr: 0.0026853476809901473
- name: density_ratio_z.maxwell.ratio_25.bin_21
  value: 0.7787309240595779
  stderr: 0.0033204844990531498
- name: gamma_z.maxwell.ratio_25.bin_22
  value: 0.7221609005576867
  stderr: 0.002121726278057711
- name: density_ratio_z.maxwell.ratio_25.bin_22
  value: 0.8033755289344622
  stderr: 0.0036979053983690964
- name: gamma_z.maxwell.ratio_25.bin_23
  value: 0.6924056604407216
  stderr: 0.002549372414588267
- name: density_ratio_z.maxwell.ratio_25.bin_23
  value: 0.8406256809058439
  stderr: 0.005007553383889316
- name: gamma_z.maxwell.ratio_25.bin_24
  value: 0.6571996454462548
  stderr: 0.002078911202534494
- name: density_ratio_z.maxwell.ratio_25.bin_24
  value: 0.8861581777630619
  stderr: 0.0047050676294434065
- name: gamma_z.maxwell.ratio_25.bin_25
  value: 0.6126543777623358
  stderr: 0.0020989255209409212
- name: density_ratio_z.maxwell.ratio_25.bin_25
  value: 0.9428343649574251
  stderr: 0.005789640020695504
- name: gamma_z.maxwell.ratio_25.bin_26
  value: 0.5651737694414327
  stderr: 0.0028406296973385284
- name: density_ratio_z.maxwell.ratio_25.bin_26
  value: 1.009027957353537
  stderr: 0.0057470746195006275
- name: gamma_z.maxwell.ratio_25.bin_27
  value: 0.5087618795654311
  stderr: 0.0029581502780368697
- name: density_ratio_z.maxwell.ratio_25.bin_27
  value: 1.10244862276899
  stderr: 0.007233437472660553
- name: gamma_z.maxwell.ratio_25.bin_28
  value: 0.43780790421248184
  stderr: 0.002082465080216054
- name: density_ratio_z.maxwell.ratio_25.bin_28
  value: 1.239508044124911
  stderr: 0.0074990531934782355
- name: gamma_z.maxwell.ratio_25.bin_29
  value: 0.35888702167676656
  stderr: 0.0010395757372633823
- name: density_ratio_z.maxwell.ratio_25.bin_29
  value: 1.4578550827630847
  stderr: 0.010178852402994366
- name: gamma_z.maxwell.ratio_25.bin_30
  value: 0.2479010168498489
  stderr: 0.000786256832766881
- name: density_ratio_z.maxwell.ratio_25.bin_30
  value: 2.0392629532043487
  stderr: 0.012882051060457013
- name: gamma_z.maxwell.ratio_25.bin_31
  value: 0.16103318291150465
  stderr: 0.0006005165663159973
- name: density_ratio_z.maxwell.ratio_25.bin_31
  value: 3.398096029889749
  stderr: 0.022780743419753585
