target: fig3
quality: paper
seed: 16893721861069932929
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 16
scene: paper/scenes/fig3.yaml
overrides:
- seed=16893721861069932929
geometry:
  energy_ratios:
  - 1.0
  - 5.0
  - 25.0
  l_bin: 0.5
  l_ratio: 5.0
  lz: 32.0
  onset_windows:
  - 0.0
  - 2.0
  - 5.0
  - 10.0
  - 15.0
  - 20.0
  p_l_q_bounds:
  - 0.0
  - 3.0
  - 10.0
  - 20.0
  - 40.0
  - 100000.0
  plateau:
  - 20.0
  - 40.0
  q_max: 60.0
statistics:
- name: plateau_energy_a.ratio_1
  value: 0.5371865512955811
  stderr: 0.0014711336155091785
- name: plateau_energy_b.ratio_1
  value: 0.6008766571431101
  stderr: 0.0013841699698697954
- name: plateau_gamma.ratio_1
  value: 0.8940046928260686
  stderr: 0.002090263738404751
  headline: true
- name: stationarity_z.plateau_gamma.ratio_1
  value: 0.5255758746117023
  stderr: 1.0
- name: stationarity_z.plateau_gamma_wall_to_wall.ratio_1
  value: 0.47737050873339926
  stderr: 1.0
- name: gamma_q0.ratio_1
  value: 0.8510079304205023
  stderr: 0.003989698718926523
  headline: true
- name: emission_energy_over_heating.a.ratio_1
  value: 1.9962369485827873
  stderr: 0.003245474503815221
- name: wall_power.a.ratio_1
  value: 2.203124434757076
  stderr: 0.009642043485587887
- name: emission_energy_over_heating.b.ratio_1
  value: 2.00072743983762
  stderr: 0.0050847723109493145
- name: wall_power.b.ratio_1
  value: 0.8057682984610616
  stderr: 0.005675288663796192
- name: emission_energy_over_heating_exact.ratio_1
  value: 2.0
  stderr: 0.0
- name: plateau_gamma_wall_to_wall.ratio_1
  value: 0.8812100711739912
  stderr: 0.0033440030730914738
  headline: true
- name: wall_to_wall_minus_all.ratio_1
  value: -0.012710315475693297
  stderr: 0.0031672343291840486
  headline: true
- name: gamma_q_window_minus_plateau.ratio_1.q_0_1
  value: -0.04229513315276345
  stderr: 0.004158933450889981
- name: gamma_q_window_minus_plateau.ratio_1.q_2_4
  value: -0.031448449312486804
  stderr: 0.0029812859415102744
- name: gamma_q_window_minus_plateau.ratio_1.q_5_9
  value: -0.005012156370870713
  stderr: 0.003532557969952184
- name: gamma_q_window_minus_plateau.ratio_1.q_10_14
  value: 0.0007900302742348542
  stderr: 0.0036967075677268473
- name: gamma_q_window_minus_plateau.ratio_1.q_15_19
  value: 0.0032197520697934134
  stderr: 0.003908710190204099
- name: gamma_q_window_minus_plateau.ratio_1.q_41_59
  value: -0.005371603027084615
  stderr: 0.0034715133677179154
- name: gamma_q.all.ratio_1.q_0
  value: 0.8510079304205023
  stderr: 0.003989698718926523
- name: gamma_q.all.ratio_1.q_1
  value: 0.8472847622125276
  stderr: 0.004691980693918101
- name: gamma_q.all.ratio_1.q_2
  value: 0.8615409647512042
  stderr: 0.003748982557256533
- name: gamma_q.all.ratio_1.q_3
  value: 0.8568687525751937
  stderr: 0.00377842087743749
- name: gamma_q.all.ratio_1.q_4
  value: 0.8609518860776698
  stderr: 0.0067243526478980515
- name: gamma_q.all.ratio_1.q_5
  value: 0.8781714410898911
  stderr: 0.003643437664973497
- name: gamma_q.all.ratio_1.q_6
  value: 0.8768225178747902
  stderr: 0.005202954416555341
- name: gamma_q.all.ratio_1.q_7
  value: 0.9001936565429585
  stderr: 0.005607202175615114
- name: gamma_q.all.ratio_1.q_8
  value: 0.8967936433760412
  stderr: 0.004043580479195451
- name: gamma_q.all.ratio_1.q_9
  value: 0.8921014966529145
  stderr: 0.004559937837215984
- name: gamma_q.all.ratio_1.q_10
  value: 0.8927344105500362
  stderr: 0.005340920724255683
- name: gamma_q.all.ratio_1.q_11
  value: 0.9080478624115089
  stderr: 0.005741222915871697
- name: gamma_q.all.ratio_1.q_12
  value: 0.8933239865367689
  stderr: 0.0059955481127203485
- name: gamma_q.all.ratio_1.q_13
  value: 0.8931567559956616
  stderr: 0.005821984665080278
- name: gamma_q.all.ratio_1.q_14
  value: 0.8843581609529567
  stderr: 0.007246134255205329
- name: gamma_q.all.ratio_1.q_15
  value: 0.9039134617816031
  stderr: 0.006605129834429586
- name: gamma_q.all.ratio_1.q_16
  value: 0.8824963902624599
  stderr: 0.007046782733731361
- name: gamma_q.all.ratio_1.q_17
  value: 0.9016599049902698
  stderr: 0.007967120956086725
- name: gamma_q.all.ratio_1.q_18
  value: 0.8910982065693585
  stderr: 0.0071703448879757384
- name: gamma_q.all.ratio_1.q_19
  value: 0.9072858710587057
  stderr: 0.005318486536655556
- name: gamma_q.all.ratio_1.q_20
  value: 0.9022428086845719
  stderr: 0.005998228460810444
- name: gamma_q.all.ratio_1.q_21
  value: 0.9089727695059159
  stderr: 0.005534532961053251
- name: gamma_q.all.ratio_1.q_22
  value: 0.9119825161410989
  stderr: 0.007893175947701683
- name: gamma_q.all.ratio_1.q_23
  value: 0.9023961158107393
  stderr: 0.006012198648897243
- name: gamma_q.all.ratio_1.q_24
  value: 0.8954794646864651
  stderr: 0.005950671873377685
- name: gamma_q.all.ratio_1.q_25
  value: 0.8829987089627307
  stderr: 0.005640028607310872
- name: gamma_q.all.ratio_1.q_26
  value: 0.8948487447909779
  stderr: 0.006468661375683167
- name: gamma_q.all.ratio_1.q_27
  value: 0.8953865761731925
  stderr: 0.0051325097406898675
- name: gamma_q.all.ratio_1.q_28
  value: 0.8858844651738612
  stderr: 0.006665733144583235
- name: gamma_q.all.ratio_1.q_29
  value: 0.8846696306551629
  stderr: 0.011362394255688217
- name: gamma_q.all.ratio_1.q_30
  value: 0.909366283210059
  stderr: 0.0076468626890952435
- name: gamma_q.all.ratio_1.q_31
  value: 0.8890175943217353
  stderr: 0.007310447206116975
- name: gamma_q.all.ratio_1.q_32
  value: 0.8869634633497158
  stderr: 0.008285888021931174
- name: gamma_q.all.ratio_1.q_33
  value: 0.885173023002278
  stderr: 0.008232010390265698
- name: gamma_q.all.ratio_1.q_34
  value: 0.8917299264451726
  stderr: 0.006285707606523934
- name: gamma_q.all.ratio_1.q_35
  value: 0.8909507573204957
  stderr: 0.008760836159914825
- name: gamma_q.all.ratio_1.q_36
  value: 0.8841813793357655
  stderr: 0.010894970870510192
- name: gamma_q.all.ratio_1.q_37
  value: 0.8900737655234534
  stderr: 0.01365235777920635
- name: gamma_q.all.ratio_1.q_38
  value: 0.9042650811178592
  stderr: 0.010177198580940284
- name: gamma_q.all.ratio_1.q_39
  value: 0.8793866036581843
  stderr: 0.008248963855743304
- name: gamma_q.all.ratio_1.q_40
  value: 0.8774785449106838
  stderr: 0.010343408808758368
- name: gamma_q.all.ratio_1.q_41
  value: 0.8795295212505725
  stderr: 0.010445612279257263
- name: gamma_q.all.ratio_1.q_42
  value: 0.8857124232094837
  stderr: 0.006252313452628743
- name: gamma_q.all.ratio_1.q_43
  value: 0.8684851831327152
  stderr: 0.008400926716441907
- name: gamma_q.all.ratio_1.q_44
  value: 0.8903602236616935
  stderr: 0.008691892061788012
- name: gamma_q.all.ratio_1.q_45
  value: 0.8905459152858843
  stderr: 0.010354313823232977
- name: gamma_q.all.ratio_1.q_46
  value: 0.8905948164531072
  stderr: 0.006971033638893118
- name: gamma_q.all.ratio_1.q_47
  value: 0.886736856208064
  stderr: 0.009672818124618364
- name: gamma_q.all.ratio_1.q_48
  value: 0.8870209901079158
  stderr: 0.004967713041491215
- name: gamma_q.all.ratio_1.q_49
  value: 0.8909307406704726
  stderr: 0.008988954324978744
- name: gamma_q.all.ratio_1.q_50
  value: 0.8952500624906933
  stderr: 0.008751953146550095
- name: gamma_q.all.ratio_1.q_51
  value: 0.8901145408525769
  stderr: 0.010590367883869826
- name: gamma_q.all.ratio_1.q_52
  value: 0.8940194351309501
  stderr: 0.009839714334051506
- name: gamma_q.all.ratio_1.q_53
  value: 0.8838518623097079
  stderr: 0.010875382579847019
- name: gamma_q.all.ratio_1.q_54
  value: 0.8841334346139151
  stderr: 0.010673916970145447
- name: gamma_q.all.ratio_1.q_55
  value: 0.9056034986045017
  stderr: 0.00820743479407022
- name: gamma_q.all.ratio_1.q_56
  value: 0.8964659116393869
  stderr: 0.008318105897115395
- name: gamma_q.all.ratio_1.q_57
  value: 0.9058377236738653
  stderr: 0.013711609262377447
- name: gamma_q.all.ratio_1.q_58
  value: 0.878521001972533
  stderr: 0.013429809961390982
- name: gamma_q.all.ratio_1.q_59
  value: 0.8914804006890971
  stderr: 0.009404410196205509
- name: gamma_q.all.ratio_1.q_60_plus
  value: 0.887037883319333
  stderr: 0.0022569810842625044
- name: gamma_q.wall_to_wall.ratio_1.q_0
  value: 0.768648724686621
  stderr: 0.007369261365791334
- name: gamma_q.wall_to_wall.ratio_1.q_1
  value: 0.7626454339563702
  stderr: 0.00927426220948968
- name: gamma_q.wall_to_wall.ratio_1.q_2
  value: 0.7675920050124001
  stderr: 0.008084875121778969
- name: gamma_q.wall_to_wall.ratio_1.q_3
  value: 0.7614949117403144
  stderr: 0.009240171103454962
- name: gamma_q.wall_to_wall.ratio_1.q_4
  value: 0.7821918394675039
  stderr: 0.00844938084062762
- name: gamma_q.wall_to_wall.ratio_1.q_5
  value: 0.821056226979603
  stderr: 0.01224138711387633
- name: gamma_q.wall_to_wall.ratio_1.q_6
  value: 0.8278397621167365
  stderr: 0.011112608584902619
- name: gamma_q.wall_to_wall.ratio_1.q_7
  value: 0.8527157328220295
  stderr: 0.013590645943383552
- name: gamma_q.wall_to_wall.ratio_1.q_8
  value: 0.8579150518917381
  stderr: 0.009979198703095727
- name: gamma_q.wall_to_wall.ratio_1.q_9
  value: 0.8480788721400317
  stderr: 0.010398318178297629
- name: gamma_q.wall_to_wall.ratio_1.q_10
  value: 0.8600608356513247
  stderr: 0.009901506674010139
- name: gamma_q.wall_to_wall.ratio_1.q_11
  value: 0.8699870621974837
  stderr: 0.0070877846956818895
- name: gamma_q.wall_to_wall.ratio_1.q_12
  value: 0.8624569858723947
  stderr: 0.008250377022951637
- name: gamma_q.wall_to_wall.ratio_1.q_13
  value: 0.8688314927304148
  stderr: 0.009414788682101211
- name: gamma_q.wall_to_wall.ratio_1.q_14
  value: 0.8623290203237141
  stderr: 0.015207345254946542
- name: gamma_q.wall_to_wall.ratio_1.q_15
  value: 0.8611753797797348
  stderr: 0.01390789843405574
- name: gamma_q.wall_to_wall.ratio_1.q_16
  value: 0.8570240380127252
  stderr: 0.013818360426655941
- name: gamma_q.wall_to_wall.ratio_1.q_17
  value: 0.8738127521274319
  stderr: 0.008044870367630288
- name: gamma_q.wall_to_wall.ratio_1.q_18
  value: 0.8620951542580335
  stderr: 0.008807005415157002
- name: gamma_q.wall_to_wall.ratio_1.q_19
  value: 0.8908548645130786
  stderr: 0.010918775933397183
- name: gamma_q.wall_to_wall.ratio_1.q_20
  value: 0.8878901148191323
  stderr: 0.009400960509009628
- name: gamma_q.wall_to_wall.ratio_1.q_21
  value: 0.8932843044517169
  stderr: 0.010240275836813048
- name: gamma_q.wall_to_wall.ratio_1.q_22
  value: 0.9075389911718063
  stderr: 0.008170385035426064
- name: gamma_q.wall_to_wall.ratio_1.q_23
  value: 0.8812558440221039
  stderr: 0.0080317039761657
- name: gamma_q.wall_to_wall.ratio_1.q_24
  value: 0.8714736984055339
  stderr: 0.008784926344894405
- name: gamma_q.wall_to_wall.ratio_1.q_25
  value: 0.8782315475624101
  stderr: 0.011358878925382026
- name: gamma_q.wall_to_wall.ratio_1.q_26
  value: 0.876674403597802
  stderr: 0.011504420649238963
- name: gamma_q.wall_to_wall.ratio_1.q_27
  value: 0.8746210358026266
  stderr: 0.012357968559795275
- name: gamma_q.wall_to_wall.ratio_1.q_28
  value: 0.879523161177265
  stderr: 0.009095613018041649
- name: gamma_q.wall_to_wall.ratio_1.q_29
  value: 0.8874261671856741
  stderr: 0.013795598818596723
- name: gamma_q.wall_to_wall.ratio_1.q_30
  value: 0.8927932684087553
  stderr: 0.011594550106877098
- name: gamma_q.wall_to_wall.ratio_1.q_31
  value: 0.8768371191589641
  stderr: 0.009610521868661433
- name: gamma_q.wall_to_wall.ratio_1.q_32
  value: 0.8697959997185344
  stderr: 0.014129843329228332
- name: gamma_q.wall_to_wall.ratio_1.q_33
  value: 0.8753558046093802
  stderr: 0.014753596952951874
- name: gamma_q.wall_to_wall.ratio_1.q_34
  value: 0.8778930854258821
  stderr: 0.008628203963777647
- name: gamma_q.wall_to_wall.ratio_1.q_35
  value: 0.8674153769578694
  stderr: 0.013648149232333399
- name: gamma_q.wall_to_wall.ratio_1.q_36
  value: 0.8823360124800522
  stderr: 0.01962879511179594
- name: gamma_q.wall_to_wall.ratio_1.q_37
  value: 0.8974630685841359
  stderr: 0.017572798844748393
- name: gamma_q.wall_to_wall.ratio_1.q_38
  value: 0.8862894288729409
  stderr: 0.015089720013609215
- name: gamma_q.wall_to_wall.ratio_1.q_39
  value: 0.8599372638707652
  stderr: 0.008561454812766186
- name: gamma_q.wall_to_wall.ratio_1.q_40
  value: 0.8761518420893667
  stderr: 0.013299081772026893
- name: gamma_q.wall_to_wall.ratio_1.q_41
  value: 0.8633043258186782
  stderr: 0.011609839841890103
- name: gamma_q.wall_to_wall.ratio_1.q_42
  value: 0.8693048973832487
  stderr: 0.01050541281955665
- name: gamma_q.wall_to_wall.ratio_1.q_43
  value: 0.8716095275204586
  stderr: 0.011478042278907368
- name: gamma_q.wall_to_wall.ratio_1.q_44
  value: 0.8896762079335417
  stderr: 0.011794065144554677
- name: gamma_q.wall_to_wall.ratio_1.q_45
  value: 0.8783174477857834
  stderr: 0.013794260260257318
- name: gamma_q.wall_to_wall.ratio_1.q_46
  value: 0.8816486714111718
  stderr: 0.012856856827305448
- name: gamma_q.wall_to_wall.ratio_1.q_47
  value: 0.8766749681174463
  stderr: 0.008750983009440754
- name: gamma_q.wall_to_wall.ratio_1.q_48
  value: 0.8872535491958831
  stderr: 0.00931976260890525
- name: gamma_q.wall_to_wall.ratio_1.q_49
  value: 0.8803585763667183
  stderr: 0.011117924981918494
- name: gamma_q.wall_to_wall.ratio_1.q_50
  value: 0.87476505208245
  stderr: 0.011281353060470466
- name: gamma_q.wall_to_wall.ratio_1.q_51
  value: 0.8811570547391749
  stderr: 0.014585561968135811
- name: gamma_q.wall_to_wall.ratio_1.q_52
  value: 0.8870089302323193
  stderr: 0.010440404573277669
- name: gamma_q.wall_to_wall.ratio_1.q_53
  value: 0.8812519276897782
  stderr: 0.01481435810903617
- name: gamma_q.wall_to_wall.ratio_1.q_54
  value: 0.885429192694851
  stderr: 0.01521629060699293
- name: gamma_q.wall_to_wall.ratio_1.q_55
  value: 0.9207430263625199
  stderr: 0.01413553217280001
- name: gamma_q.wall_to_wall.ratio_1.q_56
  value: 0.9303179576162862
  stderr: 0.01483552307682929
- name: gamma_q.wall_to_wall.ratio_1.q_57
  value: 0.9150771588519228
  stderr: 0.013117815286070669
- name: gamma_q.wall_to_wall.ratio_1.q_58
  value: 0.8851798023270112
  stderr: 0.01956838969274386
- name: gamma_q.wall_to_wall.ratio_1.q_59
  value: 0.8849925945045136
  stderr: 0.019446397178377785
- name: gamma_q.wall_to_wall.ratio_1.q_60_plus
  value: 0.8895082882168955
  stderr: 0.0019377966811246789
- name: plateau_energy_a.ratio_5
  value: 1.1782361881326417
  stderr: 0.00451958411218651
- name: plateau_energy_b.ratio_5
  value: 1.414923371960231
  stderr: 0.005069065819740159
- name: plateau_gamma.ratio_5
  value: 0.8327208465715825
  stderr: 0.002330336034841297
  headline: true
- name: stationarity_z.plateau_gamma.ratio_5
  value: -0.2506427651124286
  stderr: 1.0
- name: stationarity_z.plateau_gamma_wall_to_wall.ratio_5
  value: 2.3810475184193565
  stderr: 1.0
- name: gamma_q0.ratio_5
  value: 0.20069800884316538
  stderr: 0.0008840333649420034
  headline: true
- name: gamma_q0_exact.ratio_5
  value: 0.2
  stderr: 0.0
- name: emission_energy_over_heating.a.ratio_5
  value: 2.0026243818955747
  stderr: 0.0026445610378342003
- name: wall_power.a.ratio_5
  value: -0.11100527206352036
  stderr: 0.022853814158283133
- name: emission_energy_over_heating.b.ratio_5
  value: 1.9869551387748667
  stderr: 0.004543739038410075
- name: wall_power.b.ratio_5
  value: 9.447452102461902
  stderr: 0.05805506100942536
- name: emission_energy_over_heating_exact.ratio_5
  value: 2.0
  stderr: 0.0
- name: plateau_gamma_wall_to_wall.ratio_5
  value: 0.8296063284896341
  stderr: 0.0033658839290166584
  headline: true
- name: wall_to_wall_minus_all.ratio_5
  value: -0.0030821956949760518
  stderr: 0.0024973999809881505
  headline: true
- name: gamma_q_window_minus_plateau.ratio_5.q_0_1
  value: -0.5855868104087978
  stderr: 0.0026775175740765987
- name: gamma_q_window_minus_plateau.ratio_5.q_2_4
  value: -0.25482073397592486
  stderr: 0.0036357084527716215
- name: gamma_q_window_minus_plateau.ratio_5.q_5_9
  value: -0.029918253904237857
  stderr: 0.003329460824644301
- name: gamma_q_window_minus_plateau.ratio_5.q_10_14
  value: -0.001443595204677961
  stderr: 0.003767530200992652
- name: gamma_q_window_minus_plateau.ratio_5.q_15_19
  value: -0.006762487786005522
  stderr: 0.0035383521211756063
- name: gamma_q_window_minus_plateau.ratio_5.q_41_59
  value: 0.0025844466967788193
  stderr: 0.004508144331679377
- name: gamma_q.all.ratio_5.q_0
  value: 0.20069800884316538
  stderr: 0.0008840333649420034
- name: gamma_q.all.ratio_5.q_1
  value: 0.32354475136455696
  stderr: 0.0015560434192050888
- name: gamma_q.all.ratio_5.q_2
  value: 0.47783431657026365
  stderr: 0.0032709277950172286
- name: gamma_q.all.ratio_5.q_3
  value: 0.6079973194171032
  stderr: 0.003438784911229221
- name: gamma_q.all.ratio_5.q_4
  value: 0.705951807943654
  stderr: 0.0043066557154660375
- name: gamma_q.all.ratio_5.q_5
  value: 0.7659255144614764
  stderr: 0.005515451721517713
- name: gamma_q.all.ratio_5.q_6
  value: 0.7954724301300649
  stderr: 0.005045673275611378
- name: gamma_q.all.ratio_5.q_7
  value: 0.8135668559628394
  stderr: 0.004232430702850537
- name: gamma_q.all.ratio_5.q_8
  value: 0.816555494262976
  stderr: 0.006723151964664595
- name: gamma_q.all.ratio_5.q_9
  value: 0.8326133271913256
  stderr: 0.0038061458049829656
- name: gamma_q.all.ratio_5.q_10
  value: 0.8216199718958155
  stderr: 0.004782333318406635
- name: gamma_q.all.ratio_5.q_11
  value: 0.829004989271007
  stderr: 0.005947019088728186
- name: gamma_q.all.ratio_5.q_12
  value: 0.8422991286321158
  stderr: 0.01011131580199001
- name: gamma_q.all.ratio_5.q_13
  value: 0.8310108342597823
  stderr: 0.00809125468341308
- name: gamma_q.all.ratio_5.q_14
  value: 0.8333490967667483
  stderr: 0.007713082061194157
- name: gamma_q.all.ratio_5.q_15
  value: 0.8379951043664696
  stderr: 0.00795453812360235
- name: gamma_q.all.ratio_5.q_16
  value: 0.8205108129521751
  stderr: 0.0057512996849958505
- name: gamma_q.all.ratio_5.q_17
  value: 0.8304065647129115
  stderr: 0.008079231703496358
- name: gamma_q.all.ratio_5.q_18
  value: 0.819193982462949
  stderr: 0.00600293358063437
- name: gamma_q.all.ratio_5.q_19
  value: 0.8205304176739614
  stderr: 0.003815843460381598
- name: gamma_q.all.ratio_5.q_20
  value: 0.8311380545816088
  stderr: 0.008217747047232514
- name: gamma_q.all.ratio_5.q_21
  value: 0.8227490097606674
  stderr: 0.0058141686572389445
- name: gamma_q.all.ratio_5.q_22
  value: 0.8292419400496643
  stderr: 0.006214911927868698
- name: gamma_q.all.ratio_5.q_23
  value: 0.8345815409074011
  stderr: 0.006667330224115969
- name: gamma_q.all.ratio_5.q_24
  value: 0.8256097724356188
  stderr: 0.007838703423576007
- name: gamma_q.all.ratio_5.q_25
  value: 0.833140275457239
  stderr: 0.0071091569449468475
- name: gamma_q.all.ratio_5.q_26
  value: 0.8175848103929968
  stderr: 0.0083689973785885
- name: gamma_q.all.ratio_5.q_27
  value: 0.830335733795186
  stderr: 0.006163683964341738
- name: gamma_q.all.ratio_5.q_28
  value: 0.8344900852965682
  stderr: 0.007709203805884812
- name: gamma_q.all.ratio_5.q_29
  value: 0.847029807979371
  stderr: 0.00606454522008554
- name: gamma_q.all.ratio_5.q_30
  value: 0.8416923364218728
  stderr: 0.010220384296175816
- name: gamma_q.all.ratio_5.q_31
  value: 0.8347245348130119
  stderr: 0.009365316958644588
- name: gamma_q.all.ratio_5.q_32
  value: 0.8297190496573662
  stderr: 0.008221833900296623
- name: gamma_q.all.ratio_5.q_33
  value: 0.8371035971259824
  stderr: 0.006516026890787695
- name: gamma_q.all.ratio_5.q_34
  value: 0.8181143575093028
  stderr: 0.008459243961062995
- name: gamma_q.all.ratio_5.q_35
  value: 0.8372191290995832
  stderr: 0.011769049090807645
- name: gamma_q.all.ratio_5.q_36
  value: 0.8261498325355706
  stderr: 0.0077201325873295906
- name: gamma_q.all.ratio_5.q_37
  value: 0.8417751279526894
  stderr: 0.008078869373050997
- name: gamma_q.all.ratio_5.q_38
  value: 0.847271745409163
  stderr: 0.009369938304128684
- name: gamma_q.all.ratio_5.q_39
  value: 0.8336168034798207
  stderr: 0.011527838086922437
- name: gamma_q.all.ratio_5.q_40
  value: 0.8428116524231616
  stderr: 0.007407815167539198
- name: gamma_q.all.ratio_5.q_41
  value: 0.8242683614157247
  stderr: 0.007892557873007926
- name: gamma_q.all.ratio_5.q_42
  value: 0.8240711758408419
  stderr: 0.006349023612861767
- name: gamma_q.all.ratio_5.q_43
  value: 0.8316505221672863
  stderr: 0.009247303310960424
- name: gamma_q.all.ratio_5.q_44
  value: 0.8286495926279024
  stderr: 0.010276651344931685
- name: gamma_q.all.ratio_5.q_45
  value: 0.8388475492302636
  stderr: 0.01180035996745952
- name: gamma_q.all.ratio_5.q_46
  value: 0.8359847587215732
  stderr: 0.007446622586186627
- name: gamma_q.all.ratio_5.q_47
  value: 0.8535751519656075
  stderr: 0.011913872818509745
- name: gamma_q.all.ratio_5.q_48
  value: 0.8436383681073375
  stderr: 0.00858672597533652
- name: gamma_q.all.ratio_5.q_49
  value: 0.8308335158540114
  stderr: 0.008687999261532627
- name: gamma_q.all.ratio_5.q_50
  value: 0.8230629313674761
  stderr: 0.011589465625818812
- name: gamma_q.all.ratio_5.q_51
  value: 0.8360765305769895
  stderr: 0.011976557861050318
- name: gamma_q.all.ratio_5.q_52
  value: 0.846941758554396
  stderr: 0.01169479313757052
- name: gamma_q.all.ratio_5.q_53
  value: 0.8392622467345354
  stderr: 0.009676939237612252
- name: gamma_q.all.ratio_5.q_54
  value: 0.8467782721287559
  stderr: 0.010589370420482892
- name: gamma_q.all.ratio_5.q_55
  value: 0.8283491502505186
  stderr: 0.010408304563050415
- name: gamma_q.all.ratio_5.q_56
  value: 0.8396000066011475
  stderr: 0.010867763369872316
- name: gamma_q.all.ratio_5.q_57
  value: 0.8110443789188292
  stderr: 0.00757577822398282
- name: gamma_q.all.ratio_5.q_58
  value: 0.8478445367484089
  stderr: 0.013218216691910398
- name: gamma_q.all.ratio_5.q_59
  value: 0.8498520503612715
  stderr: 0.010780255464723023
- name: gamma_q.all.ratio_5.q_60_plus
  value: 0.839052640893805
  stderr: 0.0021687645561427474
- name: gamma_q.wall_to_wall.ratio_5.q_0
  value: 0.19369825079107705
  stderr: 0.0021858732423003725
- name: gamma_q.wall_to_wall.ratio_5.q_1
  value: 0.29327329165743365
  stderr: 0.003545531320517167
- name: gamma_q.wall_to_wall.ratio_5.q_2
  value: 0.4200602379984401
  stderr: 0.00643489477323152
- name: gamma_q.wall_to_wall.ratio_5.q_3
  value: 0.5254237088451328
  stderr: 0.00743873987909642
- name: gamma_q.wall_to_wall.ratio_5.q_4
  value: 0.6267838367246291
  stderr: 0.008013632574137862
- name: gamma_q.wall_to_wall.ratio_5.q_5
  value: 0.7169399123729939
  stderr: 0.008944106820182289
- name: gamma_q.wall_to_wall.ratio_5.q_6
  value: 0.7439873251162611
  stderr: 0.005885436499604162
- name: gamma_q.wall_to_wall.ratio_5.q_7
  value: 0.7725787601593497
  stderr: 0.01183064762739144
- name: gamma_q.wall_to_wall.ratio_5.q_8
  value: 0.7762753309487819
  stderr: 0.008982971047484247
- name: gamma_q.wall_to_wall.ratio_5.q_9
  value: 0.8017601480848956
  stderr: 0.00676734185031957
- name: gamma_q.wall_to_wall.ratio_5.q_10
  value: 0.7850018878493789
  stderr: 0.009246367170042435
- name: gamma_q.wall_to_wall.ratio_5.q_11
  value: 0.8076369983272305
  stderr: 0.007355814131145526
- name: gamma_q.wall_to_wall.ratio_5.q_12
  value: 0.8228349067452284
  stderr: 0.015422067932822876
- name: gamma_q.wall_to_wall.ratio_5.q_13
  value: 0.8211170785259342
  stderr: 0.009803474119735691
- name: gamma_q.wall_to_wall.ratio_5.q_14
  value: 0.8207300490337863
  stderr: 0.013830867648139098
- name: gamma_q.wall_to_wall.ratio_5.q_15
  value: 0.8244918810696181
  stderr: 0.010426983230519524
- name: gamma_q.wall_to_wall.ratio_5.q_16
  value: 0.8286930477877351
  stderr: 0.00787443125376371
- name: gamma_q.wall_to_wall.ratio_5.q_17
  value: 0.8241527627044648
  stderr: 0.008570793961523744
- name: gamma_q.wall_to_wall.ratio_5.q_18
  value: 0.8119889771756466
  stderr: 0.010641965181559992
- name: gamma_q.wall_to_wall.ratio_5.q_19
  value: 0.810753711230667
  stderr: 0.007763883155516344
- name: gamma_q.wall_to_wall.ratio_5.q_20
  value: 0.824680043268285
  stderr: 0.012122762983864978
- name: gamma_q.wall_to_wall.ratio_5.q_21
  value: 0.8219423425394223
  stderr: 0.009266912698133453
- name: gamma_q.wall_to_wall.ratio_5.q_22
  value: 0.8248879130295912
  stderr: 0.009894065701442729
- name: gamma_q.wall_to_wall.ratio_5.q_23
  value: 0.831409235465002
  stderr: 0.010412592642159817
- name: gamma_q.wall_to_wall.ratio_5.q_24
  value: 0.8400927708286406
  stderr: 0.009994387576514304
- name: gamma_q.wall_to_wall.ratio_5.q_25
  value: 0.8327102117804029
  stderr: 0.011514566193086216
- name: gamma_q.wall_to_wall.ratio_5.q_26
  value: 0.8156863968876039
  stderr: 0.011654984445412124
- name: gamma_q.wall_to_wall.ratio_5.q_27
  value: 0.8097912896376662
  stderr: 0.008302610982500439
- name: gamma_q.wall_to_wall.ratio_5.q_28
  value: 0.8364130970142547
  stderr: 0.009210441433608852
- name: gamma_q.wall_to_wall.ratio_5.q_29
  value: 0.8360423531845435
  stderr: 0.01068500970648191
- name: gamma_q.wall_to_wall.ratio_5.q_30
  value: 0.8329969380248851
  stderr: 0.011363002529043218
- name: gamma_q.wall_to_wall.ratio_5.q_31
  value: 0.8430575992462782
  stderr: 0.016186956677680147
- name: gamma_q.wall_to_wall.ratio_5.q_32
  value: 0.8182252499584112
  stderr: 0.015917003439907387
- name: gamma_q.wall_to_wall.ratio_5.q_33
  value: 0.8442961046721343
  stderr: 0.00933331901561836
- name: gamma_q.wall_to_wall.ratio_5.q_34
  value: 0.8027721038865223
  stderr: 0.01406013511725551
- name: gamma_q.wall_to_wall.ratio_5.q_35
  value: 0.8310976103211462
  stderr: 0.013663746883267618
- name: gamma_q.wall_to_wall.ratio_5.q_36
  value: 0.8120085294089074
  stderr: 0.015052857020132348
- name: gamma_q.wall_to_wall.ratio_5.q_37
  value: 0.8379828318993048
  stderr: 0.016097371729350066
- name: gamma_q.wall_to_wall.ratio_5.q_38
  value: 0.8509313514549066
  stderr: 0.013937633921311782
- name: gamma_q.wall_to_wall.ratio_5.q_39
  value: 0.8469850862071183
  stderr: 0.015061398819376477
- name: gamma_q.wall_to_wall.ratio_5.q_40
  value: 0.841127207413809
  stderr: 0.01046118594183847
- name: gamma_q.wall_to_wall.ratio_5.q_41
  value: 0.8304694151919251
  stderr: 0.011944164320700347
- name: gamma_q.wall_to_wall.ratio_5.q_42
  value: 0.8262335638030225
  stderr: 0.009955851760951958
- name: gamma_q.wall_to_wall.ratio_5.q_43
  value: 0.8295567535195802
  stderr: 0.013095486590328746
- name: gamma_q.wall_to_wall.ratio_5.q_44
  value: 0.814141073271469
  stderr: 0.013266835570756747
- name: gamma_q.wall_to_wall.ratio_5.q_45
  value: 0.8354814466505263
  stderr: 0.013481821641883648
- name: gamma_q.wall_to_wall.ratio_5.q_46
  value: 0.8395341133998669
  stderr: 0.011477701742020518
- name: gamma_q.wall_to_wall.ratio_5.q_47
  value: 0.8422250280645186
  stderr: 0.014171113551311199
- name: gamma_q.wall_to_wall.ratio_5.q_48
  value: 0.8368631334033586
  stderr: 0.009787461020948574
- name: gamma_q.wall_to_wall.ratio_5.q_49
  value: 0.8300847429442493
  stderr: 0.015196751269397157
- name: gamma_q.wall_to_wall.ratio_5.q_50
  value: 0.8307651279332843
  stderr: 0.01459257982047548
- name: gamma_q.wall_to_wall.ratio_5.q_51
  value: 0.8366742123353929
  stderr: 0.018460157863979275
- name: gamma_q.wall_to_wall.ratio_5.q_52
  value: 0.8569463752743426
  stderr: 0.01098428865877477
- name: gamma_q.wall_to_wall.ratio_5.q_53
  value: 0.8316217761055062
  stderr: 0.01849101199390703
- name: gamma_q.wall_to_wall.ratio_5.q_54
  value: 0.8337057004501575
  stderr: 0.011785263225618039
- name: gamma_q.wall_to_wall.ratio_5.q_55
  value: 0.8408347640050223
  stderr: 0.013117765711865542
- name: gamma_q.wall_to_wall.ratio_5.q_56
  value: 0.822631333390537
  stderr: 0.019188784011593015
- name: gamma_q.wall_to_wall.ratio_5.q_57
  value: 0.8029580298374692
  stderr: 0.013265002402849694
- name: gamma_q.wall_to_wall.ratio_5.q_58
  value: 0.8405268438331152
  stderr: 0.01989609210550165
- name: gamma_q.wall_to_wall.ratio_5.q_59
  value: 0.8539466147199587
  stderr: 0.015387009980023836
- name: gamma_q.wall_to_wall.ratio_5.q_60_plus
  value: 0.8378619409050168
  stderr: 0.0035751610737535444
- name: plateau_energy_a.ratio_25
  value: 4.796037891004849
  stderr: 0.02078734238291625
- name: plateau_energy_b.ratio_25
  value: 6.115325428794268
  stderr: 0.0295058645881398
- name: plateau_gamma.ratio_25
  value: 0.7842653587039705
  stderr: 0.002443277539867056
  headline: true
- name: stationarity_z.plateau_gamma.ratio_25
  value: -0.8124124692148145
  stderr: 1.0
- name: stationarity_z.plateau_gamma_wall_to_wall.ratio_25
  value: 1.1569518166974404
  stderr: 1.0
- name: gamma_q0.ratio_25
  value: 0.04628274880437767
  stderr: 0.0001248219719029411
  headline: true
- name: emission_energy_over_heating.a.ratio_25
  value: 2.004479474779953
  stderr: 0.002690153635719207
- name: wall_power.a.ratio_25
  value: -39.94923422297069
  stderr: 0.23294409245732078
- name: emission_energy_over_heating.b.ratio_25
  value: 1.9956630136903009
  stderr: 0.006141091785377042
- name: wall_power.b.ratio_25
  value: 110.45794391286883
  stderr: 0.6241405483595058
- name: emission_energy_over_heating_exact.ratio_25
  value: 2.0
  stderr: 0.0
- name: plateau_gamma_wall_to_wall.ratio_25
  value: 0.7854089704533214
  stderr: 0.0034773155942100157
  headline: true
- name: wall_to_wall_minus_all.ratio_25
  value: 0.0012731769187491748
  stderr: 0.0030067887273066193
  headline: true
- name: gamma_q_window_minus_plateau.ratio_25.q_0_1
  value: -0.7053100740296188
  stderr: 0.002395218381159158
- name: gamma_q_window_minus_plateau.ratio_25.q_2_4
  value: -0.3920886675671498
  stderr: 0.0025351783474907397
- name: gamma_q_window_minus_plateau.ratio_25.q_5_9
  value: -0.08884607400172195
  stderr: 0.004256170731278775
- name: gamma_q_window_minus_plateau.ratio_25.q_10_14
  value: -0.02675254152341311
  stderr: 0.004816192129895919
- name: gamma_q_window_minus_plateau.ratio_25.q_15_19
  value: -0.013839714220659882
  stderr: 0.0032863996541961263
- name: gamma_q_window_minus_plateau.ratio_25.q_41_59
  value: 0.009428401324566349
  stderr: 0.004512642398438931
- name: gamma_q.all.ratio_25.q_0
  value: 0.04628274880437767
  stderr: 0.0001248219719029411
- name: gamma_q.all.ratio_25.q_1
  value: 0.14487291287275478
  stderr: 0.0007402920950321429
- name: gamma_q.all.ratio_25.q_2
  value: 0.2829246422175544
  stderr: 0.0011418446668392947
- name: gamma_q.all.ratio_25.q_3
  value: 0.4278685717328085
  stderr: 0.0026796787484787044
- name: gamma_q.all.ratio_25.q_4
  value: 0.5549785722079821
  stderr: 0.0043646519682377085
- name: gamma_q.all.ratio_25.q_5
  value: 0.636367209043986
  stderr: 0.005063639599000096
- name: gamma_q.all.ratio_25.q_6
  value: 0.6857323848519138
  stderr: 0.003384663903643231
- name: gamma_q.all.ratio_25.q_7
  value: 0.7154179318000966
  stderr: 0.006664957746155162
- name: gamma_q.all.ratio_25.q_8
  value: 0.7324291766948648
  stderr: 0.006086428936585486
- name: gamma_q.all.ratio_25.q_9
  value: 0.7269101315921505
  stderr: 0.007031577668687377
- name: gamma_q.all.ratio_25.q_10
  value: 0.740792901416015
  stderr: 0.006880200005879889
- name: gamma_q.all.ratio_25.q_11
  value: 0.7728922686072413
  stderr: 0.006970578474985969
- name: gamma_q.all.ratio_25.q_12
  value: 0.7602208005264537
  stderr: 0.00570733742333971
- name: gamma_q.all.ratio_25.q_13
  value: 0.75506553382925
  stderr: 0.005880046496526491
- name: gamma_q.all.ratio_25.q_14
  value: 0.7601196631738486
  stderr: 0.0065899488611807855
- name: gamma_q.all.ratio_25.q_15
  value: 0.7698562363458008
  stderr: 0.00650812368682003
- name: gamma_q.all.ratio_25.q_16
  value: 0.7581773471835698
  stderr: 0.006535026412847979
- name: gamma_q.all.ratio_25.q_17
  value: 0.7723839459379535
  stderr: 0.006064862344380636
- name: gamma_q.all.ratio_25.q_18
  value: 0.7858674626912561
  stderr: 0.00593166576261425
- name: gamma_q.all.ratio_25.q_19
  value: 0.7669164285923078
  stderr: 0.005327001021251338
- name: gamma_q.all.ratio_25.q_20
  value: 0.774625534230513
  stderr: 0.007117714033200197
- name: gamma_q.all.ratio_25.q_21
  value: 0.7795780132130998
  stderr: 0.006847381735779234
- name: gamma_q.all.ratio_25.q_22
  value: 0.7701624812836801
  stderr: 0.006635566707920074
- name: gamma_q.all.ratio_25.q_23
  value: 0.7762494305539219
  stderr: 0.009373019145707828
- name: gamma_q.all.ratio_25.q_24
  value: 0.7869081312823114
  stderr: 0.008406925290411232
- name: gamma_q.all.ratio_25.q_25
  value: 0.7775280077205903
  stderr: 0.007339290834651906
- name: gamma_q.all.ratio_25.q_26
  value: 0.7870212015608153
  stderr: 0.00790343668949565
- name: gamma_q.all.ratio_25.q_27
  value: 0.7971140674428807
  stderr: 0.005989276504588846
- name: gamma_q.all.ratio_25.q_28
  value: 0.7835303198011176
  stderr: 0.00718635951184314
- name: gamma_q.all.ratio_25.q_29
  value: 0.7853083780995082
  stderr: 0.005759028533983995
- name: gamma_q.all.ratio_25.q_30
  value: 0.7916215744629761
  stderr: 0.010807228265487972
- name: gamma_q.all.ratio_25.q_31
  value: 0.7916806662036527
  stderr: 0.008433268626358079
- name: gamma_q.all.ratio_25.q_32
  value: 0.7992351793947978
  stderr: 0.01177425739601539
- name: gamma_q.all.ratio_25.q_33
  value: 0.7847227600476065
  stderr: 0.008039469962002253
- name: gamma_q.all.ratio_25.q_34
  value: 0.7667733286500507
  stderr: 0.008508352931359445
- name: gamma_q.all.ratio_25.q_35
  value: 0.7858416773678765
  stderr: 0.007993139612829464
- name: gamma_q.all.ratio_25.q_36
  value: 0.7782755699122319
  stderr: 0.010786069737460475
- name: gamma_q.all.ratio_25.q_37
  value: 0.7885421472905252
  stderr: 0.009879558514146554
- name: gamma_q.all.ratio_25.q_38
  value: 0.7970722434184108
  stderr: 0.0102795821886177
- name: gamma_q.all.ratio_25.q_39
  value: 0.7872532599472709
  stderr: 0.009747728199341171
- name: gamma_q.all.ratio_25.q_40
  value: 0.7941984270075889
  stderr: 0.011604412100041853
- name: gamma_q.all.ratio_25.q_41
  value: 0.7836061663254337
  stderr: 0.009222197358235016
- name: gamma_q.all.ratio_25.q_42
  value: 0.7822611361992995
  stderr: 0.008833876139983116
- name: gamma_q.all.ratio_25.q_43
  value: 0.7928358180396267
  stderr: 0.010884411011430138
- name: gamma_q.all.ratio_25.q_44
  value: 0.7952148468852083
  stderr: 0.006400314987467072
- name: gamma_q.all.ratio_25.q_45
  value: 0.7990189471063042
  stderr: 0.006830005956108694
- name: gamma_q.all.ratio_25.q_46
  value: 0.783465694833606
  stderr: 0.011523261056620803
- name: gamma_q.all.ratio_25.q_47
  value: 0.7999816262552777
  stderr: 0.00967600519251049
- name: gamma_q.all.ratio_25.q_48
  value: 0.7977049631602542
  stderr: 0.012556039089329646
- name: gamma_q.all.ratio_25.q_49
  value: 0.8219414331007298
  stderr: 0.012651329117005106
- name: gamma_q.all.ratio_25.q_50
  value: 0.8142936507308555
  stderr: 0.011523839637195662
- name: gamma_q.all.ratio_25.q_51
  value: 0.7993709773173021
  stderr: 0.014160904775087744
- name: gamma_q.all.ratio_25.q_52
  value: 0.7850136511352754
  stderr: 0.014592252712026015
- name: gamma_q.all.ratio_25.q_53
  value: 0.7867768591669914
  stderr: 0.01054549884680638
- name: gamma_q.all.ratio_25.q_54
  value: 0.8166646494071477
  stderr: 0.008332267158618473
- name: gamma_q.all.ratio_25.q_55
  value: 0.8019496232692519
  stderr: 0.012026732525622268
- name: gamma_q.all.ratio_25.q_56
  value: 0.7826667058495395
  stderr: 0.00753156110676187
- name: gamma_q.all.ratio_25.q_57
  value: 0.7920696622445622
  stderr: 0.013118716931419793
- name: gamma_q.all.ratio_25.q_58
  value: 0.762285426468292
  stderr: 0.014248639130440147
- name: gamma_q.all.ratio_25.q_59
  value: 0.7847242239786832
  stderr: 0.009674344889285764
- name: gamma_q.all.ratio_25.q_60_plus
  value: 0.7917919479850972
  stderr: 0.0019598259282369397
- name: gamma_q.wall_to_wall.ratio_25.q_0
  value: 0.04754402367000851
  stderr: 0.0005859157135038152
- name: gamma_q.wall_to_wall.ratio_25.q_1
  value: 0.13060048758154552
  stderr: 0.001536454148817117
- name: gamma_q.wall_to_wall.ratio_25.q_2
  value: 0.25243620369736325
  stderr: 0.0039496854155283735
- name: gamma_q.wall_to_wall.ratio_25.q_3
  value: 0.39178758283826265
  stderr: 0.004775106737001462
- name: gamma_q.wall_to_wall.ratio_25.q_4
  value: 0.507636743198289
  stderr: 0.009637411234238455
- name: gamma_q.wall_to_wall.ratio_25.q_5
  value: 0.5976183597926829
  stderr: 0.006470349858197777
- name: gamma_q.wall_to_wall.ratio_25.q_6
  value: 0.6527655216673226
  stderr: 0.008303306794288751
- name: gamma_q.wall_to_wall.ratio_25.q_7
  value: 0.6815519137258683
  stderr: 0.008741264155516956
- name: gamma_q.wall_to_wall.ratio_25.q_8
  value: 0.7043541718413877
  stderr: 0.0069952588446604985
- name: gamma_q.wall_to_wall.ratio_25.q_9
  value: 0.7022366070730054
  stderr: 0.012177729081898167
- name: gamma_q.wall_to_wall.ratio_25.q_10
  value: 0.7292278783021714
  stderr: 0.014169340304363336
- name: gamma_q.wall_to_wall.ratio_25.q_11
  value: 0.7653884617075415
  stderr: 0.013224716236945348
- name: gamma_q.wall_to_wall.ratio_25.q_12
  value: 0.7682928601021728
  stderr: 0.007963487684232154
- name: gamma_q.wall_to_wall.ratio_25.q_13
  value: 0.7573451458516828
  stderr: 0.01196169450563421
- name: gamma_q.wall_to_wall.ratio_25.q_14
  value: 0.7549656059943278
  stderr: 0.01065435506142306
- name: gamma_q.wall_to_wall.ratio_25.q_15
  value: 0.7505956781579105
  stderr: 0.014159374138782248
- name: gamma_q.wall_to_wall.ratio_25.q_16
  value: 0.7620416531437972
  stderr: 0.011202307335099478
- name: gamma_q.wall_to_wall.ratio_25.q_17
  value: 0.7659802960683293
  stderr: 0.012497506670855077
- name: gamma_q.wall_to_wall.ratio_25.q_18
  value: 0.7966912916774006
  stderr: 0.010894045335148874
- name: gamma_q.wall_to_wall.ratio_25.q_19
  value: 0.7732597779291163
  stderr: 0.007837203319916648
- name: gamma_q.wall_to_wall.ratio_25.q_20
  value: 0.7722882290751183
  stderr: 0.013534772452821945
- name: gamma_q.wall_to_wall.ratio_25.q_21
  value: 0.7890631777406257
  stderr: 0.009778848610563584
- name: gamma_q.wall_to_wall.ratio_25.q_22
  value: 0.7863418873333262
  stderr: 0.013537656892866507
- name: gamma_q.wall_to_wall.ratio_25.q_23
  value: 0.7782050988945654
  stderr: 0.017381846644044165
- name: gamma_q.wall_to_wall.ratio_25.q_24
  value: 0.7848440608204922
  stderr: 0.010331306197858037
- name: gamma_q.wall_to_wall.ratio_25.q_25
  value: 0.7662241273495707
  stderr: 0.01177706657730168
- name: gamma_q.wall_to_wall.ratio_25.q_26
  value: 0.7968221685253088
  stderr: 0.00916546039394048
- name: gamma_q.wall_to_wall.ratio_25.q_27
  value: 0.7909371420841441
  stderr: 0.007042645741471851
- name: gamma_q.wall_to_wall.ratio_25.q_28
  value: 0.7890159558863532
  stderr: 0.013228444333068067
- name: gamma_q.wall_to_wall.ratio_25.q_29
  value: 0.7887144202002074
  stderr: 0.008736184617056646
- name: gamma_q.wall_to_wall.ratio_25.q_30
  value: 0.7801586036518555
  stderr: 0.01467866320059693
- name: gamma_q.wall_to_wall.ratio_25.q_31
  value: 0.7993522086392266
  stderr: 0.013795682763074496
- name: gamma_q.wall_to_wall.ratio_25.q_32
  value: 0.7923637886462946
  stderr: 0.016009190060351643
- name: gamma_q.wall_to_wall.ratio_25.q_33
  value: 0.7947713360516131
  stderr: 0.012262239020498179
- name: gamma_q.wall_to_wall.ratio_25.q_34
  value: 0.7649863769063867
  stderr: 0.014569099949969421
- name: gamma_q.wall_to_wall.ratio_25.q_35
  value: 0.7721216807827346
  stderr: 0.011814419634064353
- name: gamma_q.wall_to_wall.ratio_25.q_36
  value: 0.7801381609186842
  stderr: 0.01569513170350842
- name: gamma_q.wall_to_wall.ratio_25.q_37
  value: 0.7867555678138062
  stderr: 0.011002695826356029
- name: gamma_q.wall_to_wall.ratio_25.q_38
  value: 0.8013868296246471
  stderr: 0.009480997713879176
- name: gamma_q.wall_to_wall.ratio_25.q_39
  value: 0.7886364667079245
  stderr: 0.015579857118244021
- name: gamma_q.wall_to_wall.ratio_25.q_40
  value: 0.7973031934720335
  stderr: 0.012849443452273693
- name: gamma_q.wall_to_wall.ratio_25.q_41
  value: 0.7852891016927052
  stderr: 0.01491312368692622
- name: gamma_q.wall_to_wall.ratio_25.q_42
  value: 0.7859438192806474
  stderr: 0.012561069999665456
- name: gamma_q.wall_to_wall.ratio_25.q_43
  value: 0.7835096262019317
  stderr: 0.009409063881017954
- name: gamma_q.wall_to_wall.ratio_25.q_44
  value: 0.7808174877962262
  stderr: 0.010948733541348439
- name: gamma_q.wall_to_wall.ratio_25.q_45
  value: 0.7871754438562035
  stderr: 0.01353335103601347
- name: gamma_q.wall_to_wall.ratio_25.q_46
  value: 0.7880807711072265
  stderr: 0.01700803416990891
- name: gamma_q.wall_to_wall.ratio_25.q_47
  value: 0.7796883156391572
  stderr: 0.014696767775031446
- name: gamma_q.wall_to_wall.ratio_25.q_48
  value: 0.81231892249573
  stderr: 0.01746123197007067
- name: gamma_q.wall_to_wall.ratio_25.q_49
  value: 0.8190635155620457
  stderr: 0.017183673856109527
- name: gamma_q.wall_to_wall.ratio_25.q_50
  value: 0.8083946877781727
  stderr: 0.014281130111541522
- name: gamma_q.wall_to_wall.ratio_25.q_51
  value: 0.7802178336800857
  stderr: 0.014518925170254488
- name: gamma_q.wall_to_wall.ratio_25.q_52
  value: 0.7831246012640004
  stderr: 0.016740404577872743
- name: gamma_q.wall_to_wall.ratio_25.q_53
  value: 0.7772528655835068
  stderr: 0.010465275273204353
- name: gamma_q.wall_to_wall.ratio_25.q_54
  value: 0.8309230709826442
  stderr: 0.017632643356543336
- name: gamma_q.wall_to_wall.ratio_25.q_55
  value: 0.8163241426038579
  stderr: 0.016610677064347917
- name: gamma_q.wall_to_wall.ratio_25.q_56
  value: 0.7940526910529846
  stderr: 0.015429322440998304
- name: gamma_q.wall_to_wall.ratio_25.q_57
  value: 0.7937988155879767
  stderr: 0.015525824028968366
- name: gamma_q.wall_to_wall.ratio_25.q_58
  value: 0.753707321881052
  stderr: 0.017822216643071136
- name: gamma_q.wall_to_wall.ratio_25.q_59
  value: 0.7944224521048255
  stderr: 0.017698670800873166
- name: gamma_q.wall_to_wall.ratio_25.q_60_plus
  value: 0.790316847466863
  stderr: 0.0030769056690347673
- name: mean_l.ratio_5.q_0_3
  value: 3.053261721795897
  stderr: 0.004131866370941838
- name: mode_l.ratio_5.q_0_3
  value: 0.75
  stderr: 0.0
- name: fwhm_l.ratio_5.q_0_3
  value: 1.0
  stderr: 0.0
- name: mean_l.ratio_5.q_3_10
  value: 7.435139314917506
  stderr: 0.011079038878528307
- name: mode_l.ratio_5.q_3_10
  value: 3.75
  stderr: 0.0
- name: fwhm_l.ratio_5.q_3_10
  value: 10.0
  stderr: 0.0
- name: mean_l.ratio_5.q_10_20
  value: 11.118238995472003
  stderr: 0.011913106847418201
- name: mode_l.ratio_5.q_10_20
  value: 7.25
  stderr: 1.795175827043134
- name: fwhm_l.ratio_5.q_10_20
  value: 15.5
  stderr: 0.0
- name: mean_l.ratio_5.q_20_40
  value: 14.03811777139597
  stderr: 0.018412993197847508
- name: mode_l.ratio_5.q_20_40
  value: 12.25
  stderr: 0.0
- name: fwhm_l.ratio_5.q_20_40
  value: 20.5
  stderr: 0.755836663902989
- name: mean_l.ratio_5.q_40_100000
  value: 15.790753078232804
  stderr: 0.01770695752864099
- name: mode_l.ratio_5.q_40_100000
  value: 15.75
  stderr: 0.9375
- name: fwhm_l.ratio_5.q_40_100000
  value: 22.5
  stderr: 0.0
