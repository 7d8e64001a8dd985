target: fig3
quality: paper
seed: 8973544811453977114
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 16
scene: paper/scenes/fig3.yaml
overrides:
- seed=8973544811453977114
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
  value: 0.5373935638142434
  stderr: 0.001308447807916763
- name: plateau_energy_b.ratio_1
  value: 0.6026766652617555
  stderr: 0.0017175608192225489
- name: plateau_gamma.ratio_1
  value: 0.8916780668467424
  stderr: 0.0024251961096893523
  headline: true
- name: stationarity_z.plateau_gamma.ratio_1
  value: 2.209218750375822
  stderr: 1.0
- name: stationarity_z.plateau_gamma_wall_to_wall.ratio_1
  value: 2.538016563705869
  stderr: 1.0
- name: gamma_q0.ratio_1
  value: 0.8496823441565018
  stderr: 0.0030144905492568005
  headline: true
- name: emission_energy_over_heating.a.ratio_1
  value: 1.9986498787089169
  stderr: 0.0032963617438374316
- name: wall_power.a.ratio_1
  value: 2.2052753073065707
  stderr: 0.006847492154406505
- name: emission_energy_over_heating.b.ratio_1
  value: 2.002600224678152
  stderr: 0.006084405401526483
- name: wall_power.b.ratio_1
  value: 0.8085458689811953
  stderr: 0.005231079157003953
- name: emission_energy_over_heating_exact.ratio_1
  value: 2.0
  stderr: 0.0
- name: plateau_gamma_wall_to_wall.ratio_1
  value: 0.88517227774794
  stderr: 0.0033120133275025923
  headline: true
- name: wall_to_wall_minus_all.ratio_1
  value: -0.006483858557459442
  stderr: 0.002472787140830928
  headline: true
- name: gamma_q_window_minus_plateau.ratio_1.q_0_1
  value: -0.03956015677276992
  stderr: 0.0040502379342215004
- name: gamma_q_window_minus_plateau.ratio_1.q_2_4
  value: -0.025902877854302897
  stderr: 0.005055443215978595
- name: gamma_q_window_minus_plateau.ratio_1.q_5_9
  value: -0.006001333110088214
  stderr: 0.004518722669715157
- name: gamma_q_window_minus_plateau.ratio_1.q_10_14
  value: 0.00192680456682226
  stderr: 0.005083078609391995
- name: gamma_q_window_minus_plateau.ratio_1.q_15_19
  value: 0.002728973207878904
  stderr: 0.004347177823522177
- name: gamma_q_window_minus_plateau.ratio_1.q_41_59
  value: -0.006656771298392816
  stderr: 0.004361790606580948
- name: gamma_q.all.ratio_1.q_0
  value: 0.8496823441565018
  stderr: 0.0030144905492568005
- name: gamma_q.all.ratio_1.q_1
  value: 0.8495189800360177
  stderr: 0.0041612305269234495
- name: gamma_q.all.ratio_1.q_2
  value: 0.8583662584271465
  stderr: 0.004542008938456254
- name: gamma_q.all.ratio_1.q_3
  value: 0.8638074893804164
  stderr: 0.005887771438249211
- name: gamma_q.all.ratio_1.q_4
  value: 0.869031282303122
  stderr: 0.0056595154559883456
- name: gamma_q.all.ratio_1.q_5
  value: 0.8727523865958069
  stderr: 0.006863829414875179
- name: gamma_q.all.ratio_1.q_6
  value: 0.8793113161370852
  stderr: 0.0057068132449131365
- name: gamma_q.all.ratio_1.q_7
  value: 0.8949430312628722
  stderr: 0.004608859100601262
- name: gamma_q.all.ratio_1.q_8
  value: 0.8884007850760842
  stderr: 0.0060477120678925035
- name: gamma_q.all.ratio_1.q_9
  value: 0.8920638383059477
  stderr: 0.004486953616386726
- name: gamma_q.all.ratio_1.q_10
  value: 0.8956119394614485
  stderr: 0.004906384730624651
- name: gamma_q.all.ratio_1.q_11
  value: 0.8841896073214445
  stderr: 0.007621334076279086
- name: gamma_q.all.ratio_1.q_12
  value: 0.8956745217549589
  stderr: 0.008239425865558557
- name: gamma_q.all.ratio_1.q_13
  value: 0.8891311808630836
  stderr: 0.00784476032595548
- name: gamma_q.all.ratio_1.q_14
  value: 0.902760398126287
  stderr: 0.00411394466833354
- name: gamma_q.all.ratio_1.q_15
  value: 0.8957084148275316
  stderr: 0.006207165569761928
- name: gamma_q.all.ratio_1.q_16
  value: 0.8868815887480561
  stderr: 0.0067436782097698
- name: gamma_q.all.ratio_1.q_17
  value: 0.8883271967549177
  stderr: 0.008700229796727715
- name: gamma_q.all.ratio_1.q_18
  value: 0.8943402514896993
  stderr: 0.008822000625098764
- name: gamma_q.all.ratio_1.q_19
  value: 0.9077682747422244
  stderr: 0.007114680013374958
- name: gamma_q.all.ratio_1.q_20
  value: 0.8969994319503131
  stderr: 0.007638643170678918
- name: gamma_q.all.ratio_1.q_21
  value: 0.8959084081241264
  stderr: 0.007414923133361982
- name: gamma_q.all.ratio_1.q_22
  value: 0.8917400991176803
  stderr: 0.008032272365956697
- name: gamma_q.all.ratio_1.q_23
  value: 0.8925621510702468
  stderr: 0.008164330161561486
- name: gamma_q.all.ratio_1.q_24
  value: 0.897541643861353
  stderr: 0.009856735667336554
- name: gamma_q.all.ratio_1.q_25
  value: 0.9047248712870584
  stderr: 0.006419476882350191
- name: gamma_q.all.ratio_1.q_26
  value: 0.8922419075501844
  stderr: 0.006721611117013483
- name: gamma_q.all.ratio_1.q_27
  value: 0.8985778198687585
  stderr: 0.00588012261281199
- name: gamma_q.all.ratio_1.q_28
  value: 0.8914659907058812
  stderr: 0.008370777259033053
- name: gamma_q.all.ratio_1.q_29
  value: 0.879969333518936
  stderr: 0.00825260531248394
- name: gamma_q.all.ratio_1.q_30
  value: 0.8893470171059281
  stderr: 0.00827424305297775
- name: gamma_q.all.ratio_1.q_31
  value: 0.8897430286297743
  stderr: 0.009175743865761657
- name: gamma_q.all.ratio_1.q_32
  value: 0.8938261506703005
  stderr: 0.007333547908094576
- name: gamma_q.all.ratio_1.q_33
  value: 0.8921885932842601
  stderr: 0.005930502544688726
- name: gamma_q.all.ratio_1.q_34
  value: 0.8890594436936913
  stderr: 0.008149381807932716
- name: gamma_q.all.ratio_1.q_35
  value: 0.8974801634572515
  stderr: 0.007902376146384255
- name: gamma_q.all.ratio_1.q_36
  value: 0.8813372370107416
  stderr: 0.00704314894499626
- name: gamma_q.all.ratio_1.q_37
  value: 0.8784201769255373
  stderr: 0.008957081834891727
- name: gamma_q.all.ratio_1.q_38
  value: 0.888295657048085
  stderr: 0.008228499629228838
- name: gamma_q.all.ratio_1.q_39
  value: 0.8805507770744218
  stderr: 0.005932473500291467
- name: gamma_q.all.ratio_1.q_40
  value: 0.8885862458052629
  stderr: 0.011209779629870176
- name: gamma_q.all.ratio_1.q_41
  value: 0.9013813887470409
  stderr: 0.008024991709568136
- name: gamma_q.all.ratio_1.q_42
  value: 0.8842112274051823
  stderr: 0.009245809737678023
- name: gamma_q.all.ratio_1.q_43
  value: 0.900800423101575
  stderr: 0.010159771925444504
- name: gamma_q.all.ratio_1.q_44
  value: 0.8841962963788041
  stderr: 0.007677893059247672
- name: gamma_q.all.ratio_1.q_45
  value: 0.8728080963654096
  stderr: 0.0063992982867888334
- name: gamma_q.all.ratio_1.q_46
  value: 0.8830413589823805
  stderr: 0.008622702673129605
- name: gamma_q.all.ratio_1.q_47
  value: 0.8912566536453435
  stderr: 0.011356730636037086
- name: gamma_q.all.ratio_1.q_48
  value: 0.8794439228687353
  stderr: 0.008655320334551747
- name: gamma_q.all.ratio_1.q_49
  value: 0.8754340165499741
  stderr: 0.0100735047266007
- name: gamma_q.all.ratio_1.q_50
  value: 0.8883817051392937
  stderr: 0.014382767660345833
- name: gamma_q.all.ratio_1.q_51
  value: 0.8895719716779205
  stderr: 0.00816057590324457
- name: gamma_q.all.ratio_1.q_52
  value: 0.8679539819164062
  stderr: 0.014465378702258617
- name: gamma_q.all.ratio_1.q_53
  value: 0.8890631752266769
  stderr: 0.00787264499213989
- name: gamma_q.all.ratio_1.q_54
  value: 0.8842683069326839
  stderr: 0.012826125741898408
- name: gamma_q.all.ratio_1.q_55
  value: 0.8816250307717864
  stderr: 0.012647752389286676
- name: gamma_q.all.ratio_1.q_56
  value: 0.8755246495842947
  stderr: 0.01136142901582343
- name: gamma_q.all.ratio_1.q_57
  value: 0.8780028010058667
  stderr: 0.010824875380384348
- name: gamma_q.all.ratio_1.q_58
  value: 0.9026090828710361
  stderr: 0.007384857357311842
- name: gamma_q.all.ratio_1.q_59
  value: 0.8842188309365289
  stderr: 0.012001344773968702
- name: gamma_q.all.ratio_1.q_60_plus
  value: 0.8875835897724819
  stderr: 0.0014026077599410137
- name: gamma_q.wall_to_wall.ratio_1.q_0
  value: 0.7937565352888666
  stderr: 0.008057979016904485
- name: gamma_q.wall_to_wall.ratio_1.q_1
  value: 0.7677348489696134
  stderr: 0.009601051676131582
- name: gamma_q.wall_to_wall.ratio_1.q_2
  value: 0.7506478661678264
  stderr: 0.009125058322891046
- name: gamma_q.wall_to_wall.ratio_1.q_3
  value: 0.7610883214043535
  stderr: 0.008944650244162692
- name: gamma_q.wall_to_wall.ratio_1.q_4
  value: 0.7831475678839538
  stderr: 0.012575064467313038
- name: gamma_q.wall_to_wall.ratio_1.q_5
  value: 0.7912715787697384
  stderr: 0.00842709806694429
- name: gamma_q.wall_to_wall.ratio_1.q_6
  value: 0.8130016040614826
  stderr: 0.009473819557672746
- name: gamma_q.wall_to_wall.ratio_1.q_7
  value: 0.8303978029772282
  stderr: 0.011287134503199093
- name: gamma_q.wall_to_wall.ratio_1.q_8
  value: 0.8391526918521626
  stderr: 0.012759891041605484
- name: gamma_q.wall_to_wall.ratio_1.q_9
  value: 0.8405475094653053
  stderr: 0.010376096088251793
- name: gamma_q.wall_to_wall.ratio_1.q_10
  value: 0.8431988850222698
  stderr: 0.011732328941232174
- name: gamma_q.wall_to_wall.ratio_1.q_11
  value: 0.8632006942085516
  stderr: 0.01291931776252218
- name: gamma_q.wall_to_wall.ratio_1.q_12
  value: 0.8606933128688663
  stderr: 0.009468291605134007
- name: gamma_q.wall_to_wall.ratio_1.q_13
  value: 0.8633266546756941
  stderr: 0.011814817135466622
- name: gamma_q.wall_to_wall.ratio_1.q_14
  value: 0.8693721710205461
  stderr: 0.0114135037051521
- name: gamma_q.wall_to_wall.ratio_1.q_15
  value: 0.866612307072217
  stderr: 0.009964564212461904
- name: gamma_q.wall_to_wall.ratio_1.q_16
  value: 0.8652173379740732
  stderr: 0.01139440451282182
- name: gamma_q.wall_to_wall.ratio_1.q_17
  value: 0.8698121915620595
  stderr: 0.01444249888732767
- name: gamma_q.wall_to_wall.ratio_1.q_18
  value: 0.8874166310242294
  stderr: 0.012743989844408563
- name: gamma_q.wall_to_wall.ratio_1.q_19
  value: 0.8867953581015546
  stderr: 0.012447479200144457
- name: gamma_q.wall_to_wall.ratio_1.q_20
  value: 0.881518668077715
  stderr: 0.010197101719730393
- name: gamma_q.wall_to_wall.ratio_1.q_21
  value: 0.878810080870269
  stderr: 0.010013131957581573
- name: gamma_q.wall_to_wall.ratio_1.q_22
  value: 0.8882198748303837
  stderr: 0.013551501413874425
- name: gamma_q.wall_to_wall.ratio_1.q_23
  value: 0.8852072057709284
  stderr: 0.012426706392296963
- name: gamma_q.wall_to_wall.ratio_1.q_24
  value: 0.8994213542445363
  stderr: 0.013039717788175434
- name: gamma_q.wall_to_wall.ratio_1.q_25
  value: 0.9066540822789955
  stderr: 0.007459047427785171
- name: gamma_q.wall_to_wall.ratio_1.q_26
  value: 0.8899443192730092
  stderr: 0.013665037470422017
- name: gamma_q.wall_to_wall.ratio_1.q_27
  value: 0.9018216344808374
  stderr: 0.011142312760821593
- name: gamma_q.wall_to_wall.ratio_1.q_28
  value: 0.8654050241538312
  stderr: 0.00944366786328297
- name: gamma_q.wall_to_wall.ratio_1.q_29
  value: 0.8684864754530942
  stderr: 0.012908774320152142
- name: gamma_q.wall_to_wall.ratio_1.q_30
  value: 0.8836509196275083
  stderr: 0.010977465594115228
- name: gamma_q.wall_to_wall.ratio_1.q_31
  value: 0.8754325350415553
  stderr: 0.012654435922653492
- name: gamma_q.wall_to_wall.ratio_1.q_32
  value: 0.9028649959857612
  stderr: 0.010759422681214667
- name: gamma_q.wall_to_wall.ratio_1.q_33
  value: 0.8814075147636738
  stderr: 0.011691725946390423
- name: gamma_q.wall_to_wall.ratio_1.q_34
  value: 0.8851670088354888
  stderr: 0.01149767845193285
- name: gamma_q.wall_to_wall.ratio_1.q_35
  value: 0.8909957186007273
  stderr: 0.011881159298038731
- name: gamma_q.wall_to_wall.ratio_1.q_36
  value: 0.8738855644574957
  stderr: 0.010350837141231368
- name: gamma_q.wall_to_wall.ratio_1.q_37
  value: 0.8678081841626248
  stderr: 0.009150045861097638
- name: gamma_q.wall_to_wall.ratio_1.q_38
  value: 0.8844387622102898
  stderr: 0.013130904745639575
- name: gamma_q.wall_to_wall.ratio_1.q_39
  value: 0.8809748122611168
  stderr: 0.011270819449126489
- name: gamma_q.wall_to_wall.ratio_1.q_40
  value: 0.8954612318092419
  stderr: 0.014136350095472327
- name: gamma_q.wall_to_wall.ratio_1.q_41
  value: 0.9091900755931666
  stderr: 0.014635738954161114
- name: gamma_q.wall_to_wall.ratio_1.q_42
  value: 0.8983796522287893
  stderr: 0.014748086837317105
- name: gamma_q.wall_to_wall.ratio_1.q_43
  value: 0.9124009931825933
  stderr: 0.013549772323669345
- name: gamma_q.wall_to_wall.ratio_1.q_44
  value: 0.8870360788231966
  stderr: 0.01206042274866307
- name: gamma_q.wall_to_wall.ratio_1.q_45
  value: 0.869843226248189
  stderr: 0.010610370037322642
- name: gamma_q.wall_to_wall.ratio_1.q_46
  value: 0.8903417013041176
  stderr: 0.013302203778242271
- name: gamma_q.wall_to_wall.ratio_1.q_47
  value: 0.8844559851627147
  stderr: 0.013793121416555051
- name: gamma_q.wall_to_wall.ratio_1.q_48
  value: 0.8712319774963703
  stderr: 0.012248972377080822
- name: gamma_q.wall_to_wall.ratio_1.q_49
  value: 0.856135504403962
  stderr: 0.02055639928422439
- name: gamma_q.wall_to_wall.ratio_1.q_50
  value: 0.8706159631321695
  stderr: 0.019729712426336844
- name: gamma_q.wall_to_wall.ratio_1.q_51
  value: 0.909011906594884
  stderr: 0.015366946745430904
- name: gamma_q.wall_to_wall.ratio_1.q_52
  value: 0.8709200351039292
  stderr: 0.016601044117044064
- name: gamma_q.wall_to_wall.ratio_1.q_53
  value: 0.8965952820999836
  stderr: 0.012025331473169951
- name: gamma_q.wall_to_wall.ratio_1.q_54
  value: 0.8820847593818762
  stderr: 0.017927787624328437
- name: gamma_q.wall_to_wall.ratio_1.q_55
  value: 0.8861171818780694
  stderr: 0.012781275330289667
- name: gamma_q.wall_to_wall.ratio_1.q_56
  value: 0.876943540411269
  stderr: 0.012272041619620706
- name: gamma_q.wall_to_wall.ratio_1.q_57
  value: 0.884512761480393
  stderr: 0.01830070659512202
- name: gamma_q.wall_to_wall.ratio_1.q_58
  value: 0.9172850741990222
  stderr: 0.012894298721286439
- name: gamma_q.wall_to_wall.ratio_1.q_59
  value: 0.8952187816464142
  stderr: 0.015322033737550712
- name: gamma_q.wall_to_wall.ratio_1.q_60_plus
  value: 0.8856354892243996
  stderr: 0.0026224283001948035
- name: plateau_energy_a.ratio_5
  value: 1.1884529298635411
  stderr: 0.0028502908983151914
- name: plateau_energy_b.ratio_5
  value: 1.422787025317313
  stderr: 0.006050390517379221
- name: plateau_gamma.ratio_5
  value: 0.8352992462793156
  stderr: 0.002458607674225453
  headline: true
- name: stationarity_z.plateau_gamma.ratio_5
  value: -0.8095182648866095
  stderr: 1.0
- name: stationarity_z.plateau_gamma_wall_to_wall.ratio_5
  value: -1.337211815342294
  stderr: 1.0
- name: gamma_q0.ratio_5
  value: 0.19772152378545604
  stderr: 0.0009562025906017909
  headline: true
- name: gamma_q0_exact.ratio_5
  value: 0.2
  stderr: 0.0
- name: emission_energy_over_heating.a.ratio_5
  value: 1.9992950171605532
  stderr: 0.003456024413219749
- name: wall_power.a.ratio_5
  value: -0.11432484944403634
  stderr: 0.01792197808378489
- name: emission_energy_over_heating.b.ratio_5
  value: 2.0018696622322967
  stderr: 0.004288779792601742
- name: wall_power.b.ratio_5
  value: 9.54069363566088
  stderr: 0.041417132003441784
- name: emission_energy_over_heating_exact.ratio_5
  value: 2.0
  stderr: 0.0
- name: plateau_gamma_wall_to_wall.ratio_5
  value: 0.8288759192141253
  stderr: 0.003015759835092446
  headline: true
- name: wall_to_wall_minus_all.ratio_5
  value: -0.006434692908071672
  stderr: 0.0026738487627873957
  headline: true
- name: gamma_q_window_minus_plateau.ratio_5.q_0_1
  value: -0.5919421929901587
  stderr: 0.002324346368675651
- name: gamma_q_window_minus_plateau.ratio_5.q_2_4
  value: -0.2667927529949593
  stderr: 0.0034134272726207312
- name: gamma_q_window_minus_plateau.ratio_5.q_5_9
  value: -0.031540992237387155
  stderr: 0.0032935842810560695
- name: gamma_q_window_minus_plateau.ratio_5.q_10_14
  value: -0.006760858563047867
  stderr: 0.00401392438440971
- name: gamma_q_window_minus_plateau.ratio_5.q_15_19
  value: 0.0029342833847531002
  stderr: 0.0038055341126767635
- name: gamma_q_window_minus_plateau.ratio_5.q_41_59
  value: 0.004239430050030912
  stderr: 0.00276626720848991
- name: gamma_q.all.ratio_5.q_0
  value: 0.19772152378545604
  stderr: 0.0009562025906017909
- name: gamma_q.all.ratio_5.q_1
  value: 0.31799625185465225
  stderr: 0.0015806109470496064
- name: gamma_q.all.ratio_5.q_2
  value: 0.47029879828157123
  stderr: 0.00255032658168232
- name: gamma_q.all.ratio_5.q_3
  value: 0.6015866198565049
  stderr: 0.002522861456577734
- name: gamma_q.all.ratio_5.q_4
  value: 0.6908762099231722
  stderr: 0.003966328962191759
- name: gamma_q.all.ratio_5.q_5
  value: 0.7560788961032681
  stderr: 0.005858209924293257
- name: gamma_q.all.ratio_5.q_6
  value: 0.8044857400570018
  stderr: 0.004804952803491092
- name: gamma_q.all.ratio_5.q_7
  value: 0.8224556616724812
  stderr: 0.005949010373381374
- name: gamma_q.all.ratio_5.q_8
  value: 0.8254324685635569
  stderr: 0.00468481913828167
- name: gamma_q.all.ratio_5.q_9
  value: 0.821141159203333
  stderr: 0.00488465557863242
- name: gamma_q.all.ratio_5.q_10
  value: 0.8219325433796608
  stderr: 0.004948344829151223
- name: gamma_q.all.ratio_5.q_11
  value: 0.8206420989576101
  stderr: 0.004807178751799139
- name: gamma_q.all.ratio_5.q_12
  value: 0.8282453669193744
  stderr: 0.00898858903062654
- name: gamma_q.all.ratio_5.q_13
  value: 0.8399708341521882
  stderr: 0.005706178472355207
- name: gamma_q.all.ratio_5.q_14
  value: 0.833005015705295
  stderr: 0.0068958518667711355
- name: gamma_q.all.ratio_5.q_15
  value: 0.8397708506679417
  stderr: 0.005250418571620337
- name: gamma_q.all.ratio_5.q_16
  value: 0.837814303648964
  stderr: 0.004778910811827018
- name: gamma_q.all.ratio_5.q_17
  value: 0.8333149645923353
  stderr: 0.007643383114987275
- name: gamma_q.all.ratio_5.q_18
  value: 0.8376443016349725
  stderr: 0.006421837051663129
- name: gamma_q.all.ratio_5.q_19
  value: 0.8428876446983866
  stderr: 0.0044777720763711035
- name: gamma_q.all.ratio_5.q_20
  value: 0.8389432951704044
  stderr: 0.006759911157859032
- name: gamma_q.all.ratio_5.q_21
  value: 0.8350843177750304
  stderr: 0.009540723377249215
- name: gamma_q.all.ratio_5.q_22
  value: 0.835290880434831
  stderr: 0.008111077559705799
- name: gamma_q.all.ratio_5.q_23
  value: 0.8245482492013184
  stderr: 0.00667409317442427
- name: gamma_q.all.ratio_5.q_24
  value: 0.84437646697458
  stderr: 0.007985800648774246
- name: gamma_q.all.ratio_5.q_25
  value: 0.8423776933601137
  stderr: 0.006868506633082573
- name: gamma_q.all.ratio_5.q_26
  value: 0.8354244294853809
  stderr: 0.008723174686719095
- name: gamma_q.all.ratio_5.q_27
  value: 0.829379672525783
  stderr: 0.00848001167538658
- name: gamma_q.all.ratio_5.q_28
  value: 0.8325007435932589
  stderr: 0.008881906955697688
- name: gamma_q.all.ratio_5.q_29
  value: 0.8377365909200253
  stderr: 0.006370768261542594
- name: gamma_q.all.ratio_5.q_30
  value: 0.8334543306662253
  stderr: 0.008002817435143183
- name: gamma_q.all.ratio_5.q_31
  value: 0.8370177947312157
  stderr: 0.010457882182646335
- name: gamma_q.all.ratio_5.q_32
  value: 0.8411753201788916
  stderr: 0.008504856936345463
- name: gamma_q.all.ratio_5.q_33
  value: 0.8419326717402941
  stderr: 0.008288024401585822
- name: gamma_q.all.ratio_5.q_34
  value: 0.8330701876632353
  stderr: 0.007204732279292481
- name: gamma_q.all.ratio_5.q_35
  value: 0.8324486485763324
  stderr: 0.00569774380651925
- name: gamma_q.all.ratio_5.q_36
  value: 0.8376382651611317
  stderr: 0.009372385730547652
- name: gamma_q.all.ratio_5.q_37
  value: 0.8369600230417795
  stderr: 0.008956543250590723
- name: gamma_q.all.ratio_5.q_38
  value: 0.8231832856824757
  stderr: 0.010127704010756472
- name: gamma_q.all.ratio_5.q_39
  value: 0.8361459417409375
  stderr: 0.008768189212493779
- name: gamma_q.all.ratio_5.q_40
  value: 0.8275147720608934
  stderr: 0.007424838606901014
- name: gamma_q.all.ratio_5.q_41
  value: 0.839274020281517
  stderr: 0.009112258569484232
- name: gamma_q.all.ratio_5.q_42
  value: 0.8498220178747555
  stderr: 0.011494384535074445
- name: gamma_q.all.ratio_5.q_43
  value: 0.8315841288927935
  stderr: 0.008876810271094542
- name: gamma_q.all.ratio_5.q_44
  value: 0.833339487041078
  stderr: 0.0050406758058536335
- name: gamma_q.all.ratio_5.q_45
  value: 0.8273262941162337
  stderr: 0.009354532362008056
- name: gamma_q.all.ratio_5.q_46
  value: 0.8406897682980738
  stderr: 0.007637827771067437
- name: gamma_q.all.ratio_5.q_47
  value: 0.851219768459276
  stderr: 0.007074225938490063
- name: gamma_q.all.ratio_5.q_48
  value: 0.8458894788930409
  stderr: 0.008119745475076294
- name: gamma_q.all.ratio_5.q_49
  value: 0.8379726256084403
  stderr: 0.009444864630235056
- name: gamma_q.all.ratio_5.q_50
  value: 0.837320723516271
  stderr: 0.005022077562821995
- name: gamma_q.all.ratio_5.q_51
  value: 0.8473616875418565
  stderr: 0.009400319964804966
- name: gamma_q.all.ratio_5.q_52
  value: 0.8296229763954747
  stderr: 0.008964401496661865
- name: gamma_q.all.ratio_5.q_53
  value: 0.8428223931068203
  stderr: 0.009347639487460348
- name: gamma_q.all.ratio_5.q_54
  value: 0.8400248457534852
  stderr: 0.013482217597140245
- name: gamma_q.all.ratio_5.q_55
  value: 0.8525175861618848
  stderr: 0.00897023288950834
- name: gamma_q.all.ratio_5.q_56
  value: 0.8432627765399284
  stderr: 0.013385175239361625
- name: gamma_q.all.ratio_5.q_57
  value: 0.830955152477182
  stderr: 0.0127051968653322
- name: gamma_q.all.ratio_5.q_58
  value: 0.8391798000233648
  stderr: 0.013953268066715983
- name: gamma_q.all.ratio_5.q_59
  value: 0.835616363759697
  stderr: 0.009100956924196687
- name: gamma_q.all.ratio_5.q_60_plus
  value: 0.8360662155035419
  stderr: 0.0021092276784253957
- name: gamma_q.wall_to_wall.ratio_5.q_0
  value: 0.1923339738071495
  stderr: 0.0017029535412192741
- name: gamma_q.wall_to_wall.ratio_5.q_1
  value: 0.284147522579634
  stderr: 0.003176761276443568
- name: gamma_q.wall_to_wall.ratio_5.q_2
  value: 0.4053294111301323
  stderr: 0.005247712274114336
- name: gamma_q.wall_to_wall.ratio_5.q_3
  value: 0.5243712122344772
  stderr: 0.007664780485710185
- name: gamma_q.wall_to_wall.ratio_5.q_4
  value: 0.6127078086182755
  stderr: 0.007889958572819919
- name: gamma_q.wall_to_wall.ratio_5.q_5
  value: 0.6881934305463332
  stderr: 0.009448658795293526
- name: gamma_q.wall_to_wall.ratio_5.q_6
  value: 0.7520176595077815
  stderr: 0.011154185926377834
- name: gamma_q.wall_to_wall.ratio_5.q_7
  value: 0.7722871510288494
  stderr: 0.013683622130282081
- name: gamma_q.wall_to_wall.ratio_5.q_8
  value: 0.7861166710416239
  stderr: 0.009856320549171772
- name: gamma_q.wall_to_wall.ratio_5.q_9
  value: 0.7928853782391694
  stderr: 0.004390447854297385
- name: gamma_q.wall_to_wall.ratio_5.q_10
  value: 0.7837474847888225
  stderr: 0.0082550290667023
- name: gamma_q.wall_to_wall.ratio_5.q_11
  value: 0.7956404453743655
  stderr: 0.009858574413281421
- name: gamma_q.wall_to_wall.ratio_5.q_12
  value: 0.8161369562491878
  stderr: 0.015648653364019074
- name: gamma_q.wall_to_wall.ratio_5.q_13
  value: 0.8224504303991785
  stderr: 0.009203988604625922
- name: gamma_q.wall_to_wall.ratio_5.q_14
  value: 0.8189943015188569
  stderr: 0.01060050444155617
- name: gamma_q.wall_to_wall.ratio_5.q_15
  value: 0.811032073896388
  stderr: 0.008817541859721816
- name: gamma_q.wall_to_wall.ratio_5.q_16
  value: 0.8241369002652896
  stderr: 0.011215480625599157
- name: gamma_q.wall_to_wall.ratio_5.q_17
  value: 0.8124264310924896
  stderr: 0.011195389412722197
- name: gamma_q.wall_to_wall.ratio_5.q_18
  value: 0.834549515013163
  stderr: 0.006338468301448756
- name: gamma_q.wall_to_wall.ratio_5.q_19
  value: 0.8537202811187374
  stderr: 0.007923492837920501
- name: gamma_q.wall_to_wall.ratio_5.q_20
  value: 0.8296613030612808
  stderr: 0.011077463781934062
- name: gamma_q.wall_to_wall.ratio_5.q_21
  value: 0.8319491139731365
  stderr: 0.011838015383536153
- name: gamma_q.wall_to_wall.ratio_5.q_22
  value: 0.8273866918166617
  stderr: 0.012293693210254385
- name: gamma_q.wall_to_wall.ratio_5.q_23
  value: 0.8134250024510423
  stderr: 0.012148817361012585
- name: gamma_q.wall_to_wall.ratio_5.q_24
  value: 0.8351633965240839
  stderr: 0.009382804391771759
- name: gamma_q.wall_to_wall.ratio_5.q_25
  value: 0.8501109154385238
  stderr: 0.013737072421814999
- name: gamma_q.wall_to_wall.ratio_5.q_26
  value: 0.8426268202668831
  stderr: 0.010836722389058574
- name: gamma_q.wall_to_wall.ratio_5.q_27
  value: 0.8111317318686158
  stderr: 0.010001724582291616
- name: gamma_q.wall_to_wall.ratio_5.q_28
  value: 0.8086227915640419
  stderr: 0.010281718736696343
- name: gamma_q.wall_to_wall.ratio_5.q_29
  value: 0.8270951368030287
  stderr: 0.011730537213484812
- name: gamma_q.wall_to_wall.ratio_5.q_30
  value: 0.8257558578733819
  stderr: 0.010756672016773387
- name: gamma_q.wall_to_wall.ratio_5.q_31
  value: 0.8283364142180604
  stderr: 0.017361562006890936
- name: gamma_q.wall_to_wall.ratio_5.q_32
  value: 0.8255048258910685
  stderr: 0.01386624717307433
- name: gamma_q.wall_to_wall.ratio_5.q_33
  value: 0.8396763482471226
  stderr: 0.014680335457803522
- name: gamma_q.wall_to_wall.ratio_5.q_34
  value: 0.8260939448012156
  stderr: 0.015045436714544943
- name: gamma_q.wall_to_wall.ratio_5.q_35
  value: 0.8420557387551628
  stderr: 0.011143851279100392
- name: gamma_q.wall_to_wall.ratio_5.q_36
  value: 0.8339888528185581
  stderr: 0.013612570115748287
- name: gamma_q.wall_to_wall.ratio_5.q_37
  value: 0.8331120011204263
  stderr: 0.013627035864018712
- name: gamma_q.wall_to_wall.ratio_5.q_38
  value: 0.8319731885646211
  stderr: 0.007618488327809702
- name: gamma_q.wall_to_wall.ratio_5.q_39
  value: 0.8336472211282802
  stderr: 0.012124999128371297
- name: gamma_q.wall_to_wall.ratio_5.q_40
  value: 0.8121678200087323
  stderr: 0.009508029469361032
- name: gamma_q.wall_to_wall.ratio_5.q_41
  value: 0.830852356459989
  stderr: 0.014133010714752217
- name: gamma_q.wall_to_wall.ratio_5.q_42
  value: 0.8364964234696277
  stderr: 0.017862394286413043
- name: gamma_q.wall_to_wall.ratio_5.q_43
  value: 0.8159381257090085
  stderr: 0.010701392028411453
- name: gamma_q.wall_to_wall.ratio_5.q_44
  value: 0.8399447267826478
  stderr: 0.013689308613447164
- name: gamma_q.wall_to_wall.ratio_5.q_45
  value: 0.8248281885212481
  stderr: 0.016024129374994627
- name: gamma_q.wall_to_wall.ratio_5.q_46
  value: 0.8370451007909744
  stderr: 0.014903161842690351
- name: gamma_q.wall_to_wall.ratio_5.q_47
  value: 0.8550749621196878
  stderr: 0.013680049390917078
- name: gamma_q.wall_to_wall.ratio_5.q_48
  value: 0.8391367043792802
  stderr: 0.013806591033741593
- name: gamma_q.wall_to_wall.ratio_5.q_49
  value: 0.8399508739877188
  stderr: 0.013605693456368435
- name: gamma_q.wall_to_wall.ratio_5.q_50
  value: 0.8476161715040607
  stderr: 0.010050802693409728
- name: gamma_q.wall_to_wall.ratio_5.q_51
  value: 0.852825285741616
  stderr: 0.016280158611481438
- name: gamma_q.wall_to_wall.ratio_5.q_52
  value: 0.8386163385230313
  stderr: 0.01611692131420985
- name: gamma_q.wall_to_wall.ratio_5.q_53
  value: 0.8191878950021546
  stderr: 0.012051398560714997
- name: gamma_q.wall_to_wall.ratio_5.q_54
  value: 0.8244199662761366
  stderr: 0.01854886853909591
- name: gamma_q.wall_to_wall.ratio_5.q_55
  value: 0.8512286093664061
  stderr: 0.016257207320299408
- name: gamma_q.wall_to_wall.ratio_5.q_56
  value: 0.8431527134044502
  stderr: 0.017699971290827093
- name: gamma_q.wall_to_wall.ratio_5.q_57
  value: 0.8113801847737864
  stderr: 0.012405753658610253
- name: gamma_q.wall_to_wall.ratio_5.q_58
  value: 0.8312968190290315
  stderr: 0.01975847644793639
- name: gamma_q.wall_to_wall.ratio_5.q_59
  value: 0.8320161530387382
  stderr: 0.013083377991013504
- name: gamma_q.wall_to_wall.ratio_5.q_60_plus
  value: 0.834257994940578
  stderr: 0.002776204958267528
- name: plateau_energy_a.ratio_25
  value: 4.816135320483073
  stderr: 0.019283953353846098
- name: plateau_energy_b.ratio_25
  value: 6.137612329556333
  stderr: 0.027977487325039244
- name: plateau_gamma.ratio_25
  value: 0.7846920042979018
  stderr: 0.001975861461603181
  headline: true
- name: stationarity_z.plateau_gamma.ratio_25
  value: 0.42020179397992014
  stderr: 1.0
- name: stationarity_z.plateau_gamma_wall_to_wall.ratio_25
  value: -0.3180108906463576
  stderr: 1.0
- name: gamma_q0.ratio_25
  value: 0.04580307073287667
  stderr: 0.00021504623679007777
  headline: true
- name: emission_energy_over_heating.a.ratio_25
  value: 1.9959360801260524
  stderr: 0.00361297975617486
- name: wall_power.a.ratio_25
  value: -40.52521582942923
  stderr: 0.1748680475582319
- name: emission_energy_over_heating.b.ratio_25
  value: 2.0046176317205577
  stderr: 0.003891235113732202
- name: wall_power.b.ratio_25
  value: 111.38756891001456
  stderr: 0.517851512178117
- name: emission_energy_over_heating_exact.ratio_25
  value: 2.0
  stderr: 0.0
- name: plateau_gamma_wall_to_wall.ratio_25
  value: 0.7824946561882878
  stderr: 0.0037762663270650087
  headline: true
- name: wall_to_wall_minus_all.ratio_25
  value: -0.0020968915580835135
  stderr: 0.0028774748645351974
  headline: true
- name: gamma_q_window_minus_plateau.ratio_25.q_0_1
  value: -0.7062220920554125
  stderr: 0.0019423569556439439
- name: gamma_q_window_minus_plateau.ratio_25.q_2_4
  value: -0.3904619407339051
  stderr: 0.0028349920753701625
- name: gamma_q_window_minus_plateau.ratio_25.q_5_9
  value: -0.08572937247553847
  stderr: 0.0037226240447415537
- name: gamma_q_window_minus_plateau.ratio_25.q_10_14
  value: -0.03230622977308917
  stderr: 0.0048934440014776
- name: gamma_q_window_minus_plateau.ratio_25.q_15_19
  value: -0.015853653148895752
  stderr: 0.004531429714780833
- name: gamma_q_window_minus_plateau.ratio_25.q_41_59
  value: 0.004351840778817229
  stderr: 0.0026849550105991498
- name: gamma_q.all.ratio_25.q_0
  value: 0.04580307073287667
  stderr: 0.00021504623679007777
- name: gamma_q.all.ratio_25.q_1
  value: 0.14468936644699287
  stderr: 0.0008805432333261017
- name: gamma_q.all.ratio_25.q_2
  value: 0.28544397062291804
  stderr: 0.00195996190620918
- name: gamma_q.all.ratio_25.q_3
  value: 0.4328723652017413
  stderr: 0.003014749640222153
- name: gamma_q.all.ratio_25.q_4
  value: 0.5501841248761767
  stderr: 0.00497578468633707
- name: gamma_q.all.ratio_25.q_5
  value: 0.6379650799235052
  stderr: 0.003737336118386817
- name: gamma_q.all.ratio_25.q_6
  value: 0.6848043588203205
  stderr: 0.0049995315129815
- name: gamma_q.all.ratio_25.q_7
  value: 0.719136885950555
  stderr: 0.006255132465492403
- name: gamma_q.all.ratio_25.q_8
  value: 0.7321094815189925
  stderr: 0.004881049344763783
- name: gamma_q.all.ratio_25.q_9
  value: 0.7420848789349472
  stderr: 0.005182001774945177
- name: gamma_q.all.ratio_25.q_10
  value: 0.7398277736251051
  stderr: 0.006386053902139522
- name: gamma_q.all.ratio_25.q_11
  value: 0.7467046280464441
  stderr: 0.007247639827703679
- name: gamma_q.all.ratio_25.q_12
  value: 0.7492431290491036
  stderr: 0.00840930872370159
- name: gamma_q.all.ratio_25.q_13
  value: 0.7637474829079179
  stderr: 0.007640204813215376
- name: gamma_q.all.ratio_25.q_14
  value: 0.7658072012815578
  stderr: 0.005732663300648774
- name: gamma_q.all.ratio_25.q_15
  value: 0.7593574740904009
  stderr: 0.007042994674244389
- name: gamma_q.all.ratio_25.q_16
  value: 0.7690147203870296
  stderr: 0.0069513327765781075
- name: gamma_q.all.ratio_25.q_17
  value: 0.780665898370256
  stderr: 0.007130758073560019
- name: gamma_q.all.ratio_25.q_18
  value: 0.7704962813123885
  stderr: 0.009068313664501759
- name: gamma_q.all.ratio_25.q_19
  value: 0.7651353096628031
  stderr: 0.006643616610553108
- name: gamma_q.all.ratio_25.q_20
  value: 0.7689934843782033
  stderr: 0.007879673490824983
- name: gamma_q.all.ratio_25.q_21
  value: 0.7701428556349361
  stderr: 0.007521293363838738
- name: gamma_q.all.ratio_25.q_22
  value: 0.7668682407872532
  stderr: 0.007914227254941793
- name: gamma_q.all.ratio_25.q_23
  value: 0.7735325926513339
  stderr: 0.006608612952992822
- name: gamma_q.all.ratio_25.q_24
  value: 0.7807134457675206
  stderr: 0.008510426617213119
- name: gamma_q.all.ratio_25.q_25
  value: 0.7920770937592987
  stderr: 0.009208434641305555
- name: gamma_q.all.ratio_25.q_26
  value: 0.8082228410317688
  stderr: 0.006388028564159035
- name: gamma_q.all.ratio_25.q_27
  value: 0.7896434279442619
  stderr: 0.010050719002538048
- name: gamma_q.all.ratio_25.q_28
  value: 0.7779153638363396
  stderr: 0.009075210592419261
- name: gamma_q.all.ratio_25.q_29
  value: 0.7811050525256111
  stderr: 0.0096979238574815
- name: gamma_q.all.ratio_25.q_30
  value: 0.7975449611327524
  stderr: 0.008436105949492392
- name: gamma_q.all.ratio_25.q_31
  value: 0.7921146518082806
  stderr: 0.01264703956326743
- name: gamma_q.all.ratio_25.q_32
  value: 0.795824022269373
  stderr: 0.01172697428764201
- name: gamma_q.all.ratio_25.q_33
  value: 0.7799029890368541
  stderr: 0.008239325508435771
- name: gamma_q.all.ratio_25.q_34
  value: 0.7795390508132818
  stderr: 0.006579243533109064
- name: gamma_q.all.ratio_25.q_35
  value: 0.7769946137049908
  stderr: 0.008580327567380818
- name: gamma_q.all.ratio_25.q_36
  value: 0.8018784929003294
  stderr: 0.006654264296966437
- name: gamma_q.all.ratio_25.q_37
  value: 0.800109793257295
  stderr: 0.010102234848671864
- name: gamma_q.all.ratio_25.q_38
  value: 0.7864547822134237
  stderr: 0.007559700436592676
- name: gamma_q.all.ratio_25.q_39
  value: 0.7881422396254587
  stderr: 0.00992091148089853
- name: gamma_q.all.ratio_25.q_40
  value: 0.7919291822692702
  stderr: 0.007480659731725702
- name: gamma_q.all.ratio_25.q_41
  value: 0.7754116936843102
  stderr: 0.008608294907077702
- name: gamma_q.all.ratio_25.q_42
  value: 0.7947950687749392
  stderr: 0.011431466149610874
- name: gamma_q.all.ratio_25.q_43
  value: 0.7950710939122307
  stderr: 0.013002406722013785
- name: gamma_q.all.ratio_25.q_44
  value: 0.7957446478138132
  stderr: 0.010792162550537051
- name: gamma_q.all.ratio_25.q_45
  value: 0.792703883200131
  stderr: 0.010660499101451068
- name: gamma_q.all.ratio_25.q_46
  value: 0.793658137291336
  stderr: 0.008348149458580686
- name: gamma_q.all.ratio_25.q_47
  value: 0.7915809647056085
  stderr: 0.011775549817525318
- name: gamma_q.all.ratio_25.q_48
  value: 0.799079565435313
  stderr: 0.010121490092440394
- name: gamma_q.all.ratio_25.q_49
  value: 0.7792576704221557
  stderr: 0.012713979447439837
- name: gamma_q.all.ratio_25.q_50
  value: 0.7756271354091541
  stderr: 0.013003938532318125
- name: gamma_q.all.ratio_25.q_51
  value: 0.7887667707336316
  stderr: 0.011519724265495175
- name: gamma_q.all.ratio_25.q_52
  value: 0.7815901854417736
  stderr: 0.011874001084460182
- name: gamma_q.all.ratio_25.q_53
  value: 0.7927862524175929
  stderr: 0.009576309045409228
- name: gamma_q.all.ratio_25.q_54
  value: 0.7828538098569968
  stderr: 0.012052735878541684
- name: gamma_q.all.ratio_25.q_55
  value: 0.8036307040143323
  stderr: 0.010023832631797397
- name: gamma_q.all.ratio_25.q_56
  value: 0.7790239306975001
  stderr: 0.01046665438589934
- name: gamma_q.all.ratio_25.q_57
  value: 0.7978699834327596
  stderr: 0.009147200178860025
- name: gamma_q.all.ratio_25.q_58
  value: 0.7800081739202798
  stderr: 0.014122160322898317
- name: gamma_q.all.ratio_25.q_59
  value: 0.795600495018628
  stderr: 0.011450237639935237
- name: gamma_q.all.ratio_25.q_60_plus
  value: 0.7940900577589122
  stderr: 0.003104678032877823
- name: gamma_q.wall_to_wall.ratio_25.q_0
  value: 0.04636204494025057
  stderr: 0.0005586539814253707
- name: gamma_q.wall_to_wall.ratio_25.q_1
  value: 0.13104916775877506
  stderr: 0.0022977354583689513
- name: gamma_q.wall_to_wall.ratio_25.q_2
  value: 0.2520302813336215
  stderr: 0.00439524378835653
- name: gamma_q.wall_to_wall.ratio_25.q_3
  value: 0.38265122889156306
  stderr: 0.0046689070493666825
- name: gamma_q.wall_to_wall.ratio_25.q_4
  value: 0.5085656540944533
  stderr: 0.007761039182386535
- name: gamma_q.wall_to_wall.ratio_25.q_5
  value: 0.5970178583580731
  stderr: 0.006582267221098652
- name: gamma_q.wall_to_wall.ratio_25.q_6
  value: 0.6420499729571543
  stderr: 0.009679866870440148
- name: gamma_q.wall_to_wall.ratio_25.q_7
  value: 0.7133647932585988
  stderr: 0.010835031653872658
- name: gamma_q.wall_to_wall.ratio_25.q_8
  value: 0.7332439717100463
  stderr: 0.00726191955090047
- name: gamma_q.wall_to_wall.ratio_25.q_9
  value: 0.7292463448090201
  stderr: 0.01118068608982874
- name: gamma_q.wall_to_wall.ratio_25.q_10
  value: 0.7339910267154466
  stderr: 0.013394937713126259
- name: gamma_q.wall_to_wall.ratio_25.q_11
  value: 0.742720256181665
  stderr: 0.00889660865092901
- name: gamma_q.wall_to_wall.ratio_25.q_12
  value: 0.7547670088193527
  stderr: 0.010044244083837956
- name: gamma_q.wall_to_wall.ratio_25.q_13
  value: 0.7537220637010857
  stderr: 0.011572487056692001
- name: gamma_q.wall_to_wall.ratio_25.q_14
  value: 0.7579731387547877
  stderr: 0.008640838773494227
- name: gamma_q.wall_to_wall.ratio_25.q_15
  value: 0.7489952223101579
  stderr: 0.011590616978376555
- name: gamma_q.wall_to_wall.ratio_25.q_16
  value: 0.7746997319245423
  stderr: 0.013307464545264488
- name: gamma_q.wall_to_wall.ratio_25.q_17
  value: 0.7851265737176186
  stderr: 0.009137210989123436
- name: gamma_q.wall_to_wall.ratio_25.q_18
  value: 0.7701281138558438
  stderr: 0.011432780274642364
- name: gamma_q.wall_to_wall.ratio_25.q_19
  value: 0.7701098406829708
  stderr: 0.011350014511507479
- name: gamma_q.wall_to_wall.ratio_25.q_20
  value: 0.756446510881578
  stderr: 0.011486717227453877
- name: gamma_q.wall_to_wall.ratio_25.q_21
  value: 0.7752560856454086
  stderr: 0.01540017474403554
- name: gamma_q.wall_to_wall.ratio_25.q_22
  value: 0.773951455857337
  stderr: 0.010295775645880608
- name: gamma_q.wall_to_wall.ratio_25.q_23
  value: 0.7732098002889496
  stderr: 0.012646778770900728
- name: gamma_q.wall_to_wall.ratio_25.q_24
  value: 0.7816621727276506
  stderr: 0.012218238121151387
- name: gamma_q.wall_to_wall.ratio_25.q_25
  value: 0.7965505531399646
  stderr: 0.014586633147215684
- name: gamma_q.wall_to_wall.ratio_25.q_26
  value: 0.8200912854368739
  stderr: 0.010651426831604976
- name: gamma_q.wall_to_wall.ratio_25.q_27
  value: 0.78450650705921
  stderr: 0.011168948879574106
- name: gamma_q.wall_to_wall.ratio_25.q_28
  value: 0.7724516675535893
  stderr: 0.014415029288150168
- name: gamma_q.wall_to_wall.ratio_25.q_29
  value: 0.7789320922590693
  stderr: 0.01099649825399668
- name: gamma_q.wall_to_wall.ratio_25.q_30
  value: 0.8063372428555627
  stderr: 0.01220847202001603
- name: gamma_q.wall_to_wall.ratio_25.q_31
  value: 0.7829856248320236
  stderr: 0.014269016516710137
- name: gamma_q.wall_to_wall.ratio_25.q_32
  value: 0.7961738631416782
  stderr: 0.01588184325308913
- name: gamma_q.wall_to_wall.ratio_25.q_33
  value: 0.7798910028511147
  stderr: 0.012416120994963064
- name: gamma_q.wall_to_wall.ratio_25.q_34
  value: 0.7777931696752206
  stderr: 0.011807685603601435
- name: gamma_q.wall_to_wall.ratio_25.q_35
  value: 0.7692949420753294
  stderr: 0.010171539083567493
- name: gamma_q.wall_to_wall.ratio_25.q_36
  value: 0.7820849034873061
  stderr: 0.012256072412513459
- name: gamma_q.wall_to_wall.ratio_25.q_37
  value: 0.7881772644261656
  stderr: 0.016331882554339486
- name: gamma_q.wall_to_wall.ratio_25.q_38
  value: 0.7719423364016169
  stderr: 0.01152801250921579
- name: gamma_q.wall_to_wall.ratio_25.q_39
  value: 0.7950132686641957
  stderr: 0.013604001909444103
- name: gamma_q.wall_to_wall.ratio_25.q_40
  value: 0.7814443712909749
  stderr: 0.015518451925882339
- name: gamma_q.wall_to_wall.ratio_25.q_41
  value: 0.7970095461623035
  stderr: 0.016561439685289392
- name: gamma_q.wall_to_wall.ratio_25.q_42
  value: 0.807338736311296
  stderr: 0.0129306527713679
- name: gamma_q.wall_to_wall.ratio_25.q_43
  value: 0.8019040646901133
  stderr: 0.014221838208207679
- name: gamma_q.wall_to_wall.ratio_25.q_44
  value: 0.8046888443017539
  stderr: 0.020642846472823422
- name: gamma_q.wall_to_wall.ratio_25.q_45
  value: 0.8057863206646693
  stderr: 0.015102582810238501
- name: gamma_q.wall_to_wall.ratio_25.q_46
  value: 0.7882579968071463
  stderr: 0.01272607518059672
- name: gamma_q.wall_to_wall.ratio_25.q_47
  value: 0.7864563804700507
  stderr: 0.02125816744890312
- name: gamma_q.wall_to_wall.ratio_25.q_48
  value: 0.80079237336626
  stderr: 0.013437651956016336
- name: gamma_q.wall_to_wall.ratio_25.q_49
  value: 0.7812577547656724
  stderr: 0.018395684243600635
- name: gamma_q.wall_to_wall.ratio_25.q_50
  value: 0.7597831956401271
  stderr: 0.011588181146415745
- name: gamma_q.wall_to_wall.ratio_25.q_51
  value: 0.785476389249582
  stderr: 0.013580026901377211
- name: gamma_q.wall_to_wall.ratio_25.q_52
  value: 0.7890881893791585
  stderr: 0.013314346401984289
- name: gamma_q.wall_to_wall.ratio_25.q_53
  value: 0.7897607735604922
  stderr: 0.014103636674095832
- name: gamma_q.wall_to_wall.ratio_25.q_54
  value: 0.7877910419887996
  stderr: 0.015768302201867132
- name: gamma_q.wall_to_wall.ratio_25.q_55
  value: 0.8281954673135737
  stderr: 0.018813152942327858
- name: gamma_q.wall_to_wall.ratio_25.q_56
  value: 0.7831725457347685
  stderr: 0.01367710482780332
- name: gamma_q.wall_to_wall.ratio_25.q_57
  value: 0.7966899513387987
  stderr: 0.014646758615944184
- name: gamma_q.wall_to_wall.ratio_25.q_58
  value: 0.7789629110803172
  stderr: 0.016648310880845254
- name: gamma_q.wall_to_wall.ratio_25.q_59
  value: 0.7828599958427808
  stderr: 0.015084790771845545
- name: gamma_q.wall_to_wall.ratio_25.q_60_plus
  value: 0.7961363062414671
  stderr: 0.003706152262425221
- name: mean_l.ratio_5.q_0_3
  value: 3.054973497794645
  stderr: 0.0032748982817376107
- name: mode_l.ratio_5.q_0_3
  value: 0.75
  stderr: 0.0
- name: fwhm_l.ratio_5.q_0_3
  value: 1.0
  stderr: 0.0
- name: mean_l.ratio_5.q_3_10
  value: 7.423759953413708
  stderr: 0.0073348171406257285
- name: mode_l.ratio_5.q_3_10
  value: 3.75
  stderr: 0.0
- name: fwhm_l.ratio_5.q_3_10
  value: 10.0
  stderr: 0.0
- name: mean_l.ratio_5.q_10_20
  value: 11.13360610337459
  stderr: 0.014440908759874433
- name: mode_l.ratio_5.q_10_20
  value: 8.25
  stderr: 0.897587913521567
- name: fwhm_l.ratio_5.q_10_20
  value: 16.0
  stderr: 0.0
- name: mean_l.ratio_5.q_20_40
  value: 14.026559021061646
  stderr: 0.017889254802884103
- name: mode_l.ratio_5.q_20_40
  value: 11.75
  stderr: 0.755836663902989
- name: fwhm_l.ratio_5.q_20_40
  value: 20.5
  stderr: 0.0
- name: mean_l.ratio_5.q_40_100000
  value: 15.792169577337514
  stderr: 0.014341431776762793
- name: mode_l.ratio_5.q_40_100000
  value: 16.25
  stderr: 0.9606516343087124
- name: fwhm_l.ratio_5.q_40_100000
  value: 22.5
  stderr: 0.0
