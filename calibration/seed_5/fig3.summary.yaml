target: fig3
quality: paper
seed: 18328337223010535235
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 16
scene: paper/scenes/fig3.yaml
overrides:
- seed=18328337223010535235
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
  value: 0.5368457991874378
  stderr: 0.0011382646361864414
- name: plateau_energy_b.ratio_1
  value: 0.6009166541540816
  stderr: 0.0015646166543254695
- name: plateau_gamma.ratio_1
  value: 0.8933781340162104
  stderr: 0.0017651209320010965
  headline: true
- name: stationarity_z.plateau_gamma.ratio_1
  value: 0.06160316438684344
  stderr: 1.0
- name: stationarity_z.plateau_gamma_wall_to_wall.ratio_1
  value: -0.36794746198752337
  stderr: 1.0
- name: gamma_q0.ratio_1
  value: 0.8484480465610021
  stderr: 0.0043961511617052265
  headline: true
- name: emission_energy_over_heating.a.ratio_1
  value: 2.0025277143559577
  stderr: 0.003281647503267971
- name: wall_power.a.ratio_1
  value: 2.203040418504708
  stderr: 0.009497470297006453
- name: emission_energy_over_heating.b.ratio_1
  value: 2.0037025078860657
  stderr: 0.005818055249567895
- name: wall_power.b.ratio_1
  value: 0.8143455426096998
  stderr: 0.005226297496737469
- name: emission_energy_over_heating_exact.ratio_1
  value: 2.0
  stderr: 0.0
- name: plateau_gamma_wall_to_wall.ratio_1
  value: 0.8863678136251653
  stderr: 0.0035724505834658997
  headline: true
- name: wall_to_wall_minus_all.ratio_1
  value: -0.006917688322435264
  stderr: 0.003605762713541955
  headline: true
- name: gamma_q_window_minus_plateau.ratio_1.q_0_1
  value: -0.040603761346106326
  stderr: 0.0037816751359794998
- name: gamma_q_window_minus_plateau.ratio_1.q_2_4
  value: -0.02575987238149835
  stderr: 0.00456938826447544
- name: gamma_q_window_minus_plateau.ratio_1.q_5_9
  value: -0.0028709300419710315
  stderr: 0.004430309910956016
- name: gamma_q_window_minus_plateau.ratio_1.q_10_14
  value: 0.008631287351035688
  stderr: 0.004473002044197044
- name: gamma_q_window_minus_plateau.ratio_1.q_15_19
  value: -0.0031713317190555923
  stderr: 0.004200759101843773
- name: gamma_q_window_minus_plateau.ratio_1.q_41_59
  value: -0.006662888507133702
  stderr: 0.0027642086800771172
- name: gamma_q.all.ratio_1.q_0
  value: 0.8484480465610021
  stderr: 0.0043961511617052265
- name: gamma_q.all.ratio_1.q_1
  value: 0.8523287560977489
  stderr: 0.003610140338993633
- name: gamma_q.all.ratio_1.q_2
  value: 0.8658740955663885
  stderr: 0.004498422583939993
- name: gamma_q.all.ratio_1.q_3
  value: 0.8625596743575733
  stderr: 0.004960249744995521
- name: gamma_q.all.ratio_1.q_4
  value: 0.8666851071020674
  stderr: 0.005803130167800231
- name: gamma_q.all.ratio_1.q_5
  value: 0.8699425215871294
  stderr: 0.005103955571371957
- name: gamma_q.all.ratio_1.q_6
  value: 0.8831035834269256
  stderr: 0.005722760164052561
- name: gamma_q.all.ratio_1.q_7
  value: 0.9027600084556058
  stderr: 0.006944094949180667
- name: gamma_q.all.ratio_1.q_8
  value: 0.8968158510808955
  stderr: 0.008089187525504206
- name: gamma_q.all.ratio_1.q_9
  value: 0.9003399072026305
  stderr: 0.003118231555244505
- name: gamma_q.all.ratio_1.q_10
  value: 0.8971270955054441
  stderr: 0.008242137774873884
- name: gamma_q.all.ratio_1.q_11
  value: 0.9011844451803295
  stderr: 0.005442879026635182
- name: gamma_q.all.ratio_1.q_12
  value: 0.9051401383601959
  stderr: 0.008840531291444395
- name: gamma_q.all.ratio_1.q_13
  value: 0.8977542220300367
  stderr: 0.009013330112193189
- name: gamma_q.all.ratio_1.q_14
  value: 0.90830188132345
  stderr: 0.007145503176239139
- name: gamma_q.all.ratio_1.q_15
  value: 0.8846155283308839
  stderr: 0.007539820528309685
- name: gamma_q.all.ratio_1.q_16
  value: 0.8926376573308048
  stderr: 0.007249929133301254
- name: gamma_q.all.ratio_1.q_17
  value: 0.8987971110780054
  stderr: 0.007692852914559667
- name: gamma_q.all.ratio_1.q_18
  value: 0.8855014196591667
  stderr: 0.004491276231687019
- name: gamma_q.all.ratio_1.q_19
  value: 0.8893168003260101
  stderr: 0.00499639988605989
- name: gamma_q.all.ratio_1.q_20
  value: 0.9010455168380734
  stderr: 0.008141211132243103
- name: gamma_q.all.ratio_1.q_21
  value: 0.8932674379694854
  stderr: 0.010176877488555806
- name: gamma_q.all.ratio_1.q_22
  value: 0.8863263633812065
  stderr: 0.006779919795055597
- name: gamma_q.all.ratio_1.q_23
  value: 0.8983797741897438
  stderr: 0.0057431356101999885
- name: gamma_q.all.ratio_1.q_24
  value: 0.8950470028151932
  stderr: 0.007417805542333856
- name: gamma_q.all.ratio_1.q_25
  value: 0.9021900231691914
  stderr: 0.009702802014924312
- name: gamma_q.all.ratio_1.q_26
  value: 0.9056396301766793
  stderr: 0.0067944686934973495
- name: gamma_q.all.ratio_1.q_27
  value: 0.9029316425860741
  stderr: 0.008371444454444613
- name: gamma_q.all.ratio_1.q_28
  value: 0.8997205272630846
  stderr: 0.006131578956086794
- name: gamma_q.all.ratio_1.q_29
  value: 0.8981929185866213
  stderr: 0.008988211583585554
- name: gamma_q.all.ratio_1.q_30
  value: 0.8971723375127124
  stderr: 0.008029927045205318
- name: gamma_q.all.ratio_1.q_31
  value: 0.8805076818758346
  stderr: 0.007785511559413592
- name: gamma_q.all.ratio_1.q_32
  value: 0.8751580821373579
  stderr: 0.010266694817707148
- name: gamma_q.all.ratio_1.q_33
  value: 0.8752750778741478
  stderr: 0.006960454779863148
- name: gamma_q.all.ratio_1.q_34
  value: 0.8844642533087737
  stderr: 0.012989129150363352
- name: gamma_q.all.ratio_1.q_35
  value: 0.8856228070584029
  stderr: 0.007076593237312181
- name: gamma_q.all.ratio_1.q_36
  value: 0.8915718325038167
  stderr: 0.008083382221134387
- name: gamma_q.all.ratio_1.q_37
  value: 0.8866826668284445
  stderr: 0.010663758392923994
- name: gamma_q.all.ratio_1.q_38
  value: 0.9074754274486209
  stderr: 0.008232610481806873
- name: gamma_q.all.ratio_1.q_39
  value: 0.8904198727109113
  stderr: 0.006015280394225003
- name: gamma_q.all.ratio_1.q_40
  value: 0.8913467727396821
  stderr: 0.010513647279487972
- name: gamma_q.all.ratio_1.q_41
  value: 0.8909586312782661
  stderr: 0.010181860154636943
- name: gamma_q.all.ratio_1.q_42
  value: 0.9030850640270156
  stderr: 0.007305069808756329
- name: gamma_q.all.ratio_1.q_43
  value: 0.8949979728394968
  stderr: 0.009078356642493537
- name: gamma_q.all.ratio_1.q_44
  value: 0.8814430312974536
  stderr: 0.010768412717830507
- name: gamma_q.all.ratio_1.q_45
  value: 0.8807092375334895
  stderr: 0.007526339609249598
- name: gamma_q.all.ratio_1.q_46
  value: 0.8782365756876664
  stderr: 0.010459975238609767
- name: gamma_q.all.ratio_1.q_47
  value: 0.8822572329878128
  stderr: 0.008100982770274627
- name: gamma_q.all.ratio_1.q_48
  value: 0.8868962326690687
  stderr: 0.010323972732100393
- name: gamma_q.all.ratio_1.q_49
  value: 0.8760017600286848
  stderr: 0.0068919740255775075
- name: gamma_q.all.ratio_1.q_50
  value: 0.8883678512707909
  stderr: 0.007933922830379143
- name: gamma_q.all.ratio_1.q_51
  value: 0.8899408099782871
  stderr: 0.008814674612384226
- name: gamma_q.all.ratio_1.q_52
  value: 0.8879971293508951
  stderr: 0.010631634957994004
- name: gamma_q.all.ratio_1.q_53
  value: 0.9061849011678281
  stderr: 0.008851304202035915
- name: gamma_q.all.ratio_1.q_54
  value: 0.8691679739254143
  stderr: 0.013348847742974214
- name: gamma_q.all.ratio_1.q_55
  value: 0.8902409589170157
  stderr: 0.010018860311191922
- name: gamma_q.all.ratio_1.q_56
  value: 0.8864577808859957
  stderr: 0.010278007030491542
- name: gamma_q.all.ratio_1.q_57
  value: 0.8798859585254062
  stderr: 0.010070784153691916
- name: gamma_q.all.ratio_1.q_58
  value: 0.8823453687307496
  stderr: 0.008388410508132266
- name: gamma_q.all.ratio_1.q_59
  value: 0.8915550360415219
  stderr: 0.014485264408017656
- name: gamma_q.all.ratio_1.q_60_plus
  value: 0.8915899782364312
  stderr: 0.0025429354571949955
- name: gamma_q.wall_to_wall.ratio_1.q_0
  value: 0.7738506572296864
  stderr: 0.008479541898988835
- name: gamma_q.wall_to_wall.ratio_1.q_1
  value: 0.7442916166378027
  stderr: 0.007359327270452316
- name: gamma_q.wall_to_wall.ratio_1.q_2
  value: 0.7484266494779925
  stderr: 0.011948749200067412
- name: gamma_q.wall_to_wall.ratio_1.q_3
  value: 0.7471965176300778
  stderr: 0.010041564628752015
- name: gamma_q.wall_to_wall.ratio_1.q_4
  value: 0.7834347304438877
  stderr: 0.0110930086410792
- name: gamma_q.wall_to_wall.ratio_1.q_5
  value: 0.7959258734341932
  stderr: 0.009019522039922154
- name: gamma_q.wall_to_wall.ratio_1.q_6
  value: 0.8198420540290656
  stderr: 0.007924799969303606
- name: gamma_q.wall_to_wall.ratio_1.q_7
  value: 0.8479803770852969
  stderr: 0.009435684344411175
- name: gamma_q.wall_to_wall.ratio_1.q_8
  value: 0.8460307666111329
  stderr: 0.012048748443464857
- name: gamma_q.wall_to_wall.ratio_1.q_9
  value: 0.8430729662947117
  stderr: 0.007013093355280102
- name: gamma_q.wall_to_wall.ratio_1.q_10
  value: 0.8570316598303797
  stderr: 0.010789261983626935
- name: gamma_q.wall_to_wall.ratio_1.q_11
  value: 0.862633172651789
  stderr: 0.010834526175904562
- name: gamma_q.wall_to_wall.ratio_1.q_12
  value: 0.8762645488618953
  stderr: 0.009047255018814648
- name: gamma_q.wall_to_wall.ratio_1.q_13
  value: 0.8905747701872231
  stderr: 0.013526265237491194
- name: gamma_q.wall_to_wall.ratio_1.q_14
  value: 0.8896504820567762
  stderr: 0.011036074801645541
- name: gamma_q.wall_to_wall.ratio_1.q_15
  value: 0.8822208551927235
  stderr: 0.011013864568441863
- name: gamma_q.wall_to_wall.ratio_1.q_16
  value: 0.8692320982540851
  stderr: 0.011305444850394818
- name: gamma_q.wall_to_wall.ratio_1.q_17
  value: 0.8649455711910796
  stderr: 0.009941424938563054
- name: gamma_q.wall_to_wall.ratio_1.q_18
  value: 0.8745182882053432
  stderr: 0.013187489555852019
- name: gamma_q.wall_to_wall.ratio_1.q_19
  value: 0.8771484231146247
  stderr: 0.009325177362683647
- name: gamma_q.wall_to_wall.ratio_1.q_20
  value: 0.8864287410052792
  stderr: 0.010357762645347072
- name: gamma_q.wall_to_wall.ratio_1.q_21
  value: 0.8801673856783809
  stderr: 0.01390830746032309
- name: gamma_q.wall_to_wall.ratio_1.q_22
  value: 0.8898067691048875
  stderr: 0.010206818901897806
- name: gamma_q.wall_to_wall.ratio_1.q_23
  value: 0.8739037816041973
  stderr: 0.007859716363237882
- name: gamma_q.wall_to_wall.ratio_1.q_24
  value: 0.885762515585784
  stderr: 0.01255073579523659
- name: gamma_q.wall_to_wall.ratio_1.q_25
  value: 0.8808170929325316
  stderr: 0.008518611391309541
- name: gamma_q.wall_to_wall.ratio_1.q_26
  value: 0.8824369860384483
  stderr: 0.010960546809729677
- name: gamma_q.wall_to_wall.ratio_1.q_27
  value: 0.9101040574628426
  stderr: 0.010529644369904653
- name: gamma_q.wall_to_wall.ratio_1.q_28
  value: 0.8860125505845003
  stderr: 0.008855010303707223
- name: gamma_q.wall_to_wall.ratio_1.q_29
  value: 0.8920314516118341
  stderr: 0.011391743623549952
- name: gamma_q.wall_to_wall.ratio_1.q_30
  value: 0.8909870061905387
  stderr: 0.012182075759898745
- name: gamma_q.wall_to_wall.ratio_1.q_31
  value: 0.8845638822199314
  stderr: 0.014805774212293073
- name: gamma_q.wall_to_wall.ratio_1.q_32
  value: 0.864388872251994
  stderr: 0.017189188663821835
- name: gamma_q.wall_to_wall.ratio_1.q_33
  value: 0.8615124984976477
  stderr: 0.011958773858692637
- name: gamma_q.wall_to_wall.ratio_1.q_34
  value: 0.8975137414853116
  stderr: 0.015740256719631782
- name: gamma_q.wall_to_wall.ratio_1.q_35
  value: 0.8883760527797278
  stderr: 0.011475704353893751
- name: gamma_q.wall_to_wall.ratio_1.q_36
  value: 0.8931309880604925
  stderr: 0.011265891792433081
- name: gamma_q.wall_to_wall.ratio_1.q_37
  value: 0.8931190869558067
  stderr: 0.013362775213223911
- name: gamma_q.wall_to_wall.ratio_1.q_38
  value: 0.906727296056609
  stderr: 0.013252327288247271
- name: gamma_q.wall_to_wall.ratio_1.q_39
  value: 0.8869981192036537
  stderr: 0.011617161102384144
- name: gamma_q.wall_to_wall.ratio_1.q_40
  value: 0.8832083830084003
  stderr: 0.014097882520154136
- name: gamma_q.wall_to_wall.ratio_1.q_41
  value: 0.880778533929727
  stderr: 0.01244501195036157
- name: gamma_q.wall_to_wall.ratio_1.q_42
  value: 0.8976162725075149
  stderr: 0.011457592993323855
- name: gamma_q.wall_to_wall.ratio_1.q_43
  value: 0.901716750664249
  stderr: 0.014727130321746464
- name: gamma_q.wall_to_wall.ratio_1.q_44
  value: 0.8910351013440543
  stderr: 0.014868356179353127
- name: gamma_q.wall_to_wall.ratio_1.q_45
  value: 0.8674914396743578
  stderr: 0.012811095447004142
- name: gamma_q.wall_to_wall.ratio_1.q_46
  value: 0.8711053373663151
  stderr: 0.01267682420929697
- name: gamma_q.wall_to_wall.ratio_1.q_47
  value: 0.8721654400313702
  stderr: 0.011892152178514663
- name: gamma_q.wall_to_wall.ratio_1.q_48
  value: 0.8782941367439162
  stderr: 0.012894942034878929
- name: gamma_q.wall_to_wall.ratio_1.q_49
  value: 0.8715130105096155
  stderr: 0.01119685083465776
- name: gamma_q.wall_to_wall.ratio_1.q_50
  value: 0.8912237017960765
  stderr: 0.013023195966121483
- name: gamma_q.wall_to_wall.ratio_1.q_51
  value: 0.8764384350075723
  stderr: 0.012443673853898498
- name: gamma_q.wall_to_wall.ratio_1.q_52
  value: 0.8856059850048207
  stderr: 0.01463325412280719
- name: gamma_q.wall_to_wall.ratio_1.q_53
  value: 0.8917965230928048
  stderr: 0.013020216657936387
- name: gamma_q.wall_to_wall.ratio_1.q_54
  value: 0.8652214179702248
  stderr: 0.017308267995888013
- name: gamma_q.wall_to_wall.ratio_1.q_55
  value: 0.8866072242520525
  stderr: 0.013702246780674582
- name: gamma_q.wall_to_wall.ratio_1.q_56
  value: 0.8719444205059196
  stderr: 0.012080772787262922
- name: gamma_q.wall_to_wall.ratio_1.q_57
  value: 0.8804458280087922
  stderr: 0.012523473045020703
- name: gamma_q.wall_to_wall.ratio_1.q_58
  value: 0.8639368638919659
  stderr: 0.012779802252064399
- name: gamma_q.wall_to_wall.ratio_1.q_59
  value: 0.8748518821044583
  stderr: 0.015753637909137717
- name: gamma_q.wall_to_wall.ratio_1.q_60_plus
  value: 0.8905955764728946
  stderr: 0.003389822153700352
- name: plateau_energy_a.ratio_5
  value: 1.1847870643195895
  stderr: 0.00343098244456637
- name: plateau_energy_b.ratio_5
  value: 1.4196997527756137
  stderr: 0.00610119263017129
- name: plateau_gamma.ratio_5
  value: 0.8345335427460959
  stderr: 0.002717783787790995
  headline: true
- name: stationarity_z.plateau_gamma.ratio_5
  value: 0.8938161651979493
  stderr: 1.0
- name: stationarity_z.plateau_gamma_wall_to_wall.ratio_5
  value: 0.5536228810448987
  stderr: 1.0
- name: gamma_q0.ratio_5
  value: 0.1972968438720251
  stderr: 0.0010128605002818073
  headline: true
- name: gamma_q0_exact.ratio_5
  value: 0.2
  stderr: 0.0
- name: emission_energy_over_heating.a.ratio_5
  value: 2.0039063471568945
  stderr: 0.0030088677726814715
- name: wall_power.a.ratio_5
  value: -0.11752878187371936
  stderr: 0.020600687942741946
- name: emission_energy_over_heating.b.ratio_5
  value: 2.0044749289230213
  stderr: 0.006751854913030745
- name: wall_power.b.ratio_5
  value: 9.530329245477375
  stderr: 0.05936163103986301
- name: emission_energy_over_heating_exact.ratio_5
  value: 2.0
  stderr: 0.0
- name: plateau_gamma_wall_to_wall.ratio_5
  value: 0.8273608622287401
  stderr: 0.0035310927955799474
  headline: true
- name: wall_to_wall_minus_all.ratio_5
  value: -0.007052949426713327
  stderr: 0.0017239085236722277
  headline: true
- name: gamma_q_window_minus_plateau.ratio_5.q_0_1
  value: -0.5897446530374179
  stderr: 0.0024053800706379997
- name: gamma_q_window_minus_plateau.ratio_5.q_2_4
  value: -0.25840273266004754
  stderr: 0.00386143224394165
- name: gamma_q_window_minus_plateau.ratio_5.q_5_9
  value: -0.029251266439891843
  stderr: 0.003880962364595714
- name: gamma_q_window_minus_plateau.ratio_5.q_10_14
  value: 0.0009010035570551356
  stderr: 0.004330688128232191
- name: gamma_q_window_minus_plateau.ratio_5.q_15_19
  value: -0.0009579447264361773
  stderr: 0.005050137753688244
- name: gamma_q_window_minus_plateau.ratio_5.q_41_59
  value: 0.005480846479456014
  stderr: 0.003647977970507288
- name: gamma_q.all.ratio_5.q_0
  value: 0.1972968438720251
  stderr: 0.0010128605002818073
- name: gamma_q.all.ratio_5.q_1
  value: 0.3241935000154816
  stderr: 0.0016166548379930722
- name: gamma_q.all.ratio_5.q_2
  value: 0.47298803301955533
  stderr: 0.00234154080806534
- name: gamma_q.all.ratio_5.q_3
  value: 0.6096181721487266
  stderr: 0.003941928529206301
- name: gamma_q.all.ratio_5.q_4
  value: 0.707340079311069
  stderr: 0.005425134245352285
- name: gamma_q.all.ratio_5.q_5
  value: 0.7689520655234281
  stderr: 0.0038967439035588036
- name: gamma_q.all.ratio_5.q_6
  value: 0.7991438518290431
  stderr: 0.005716245046314095
- name: gamma_q.all.ratio_5.q_7
  value: 0.8162889104026476
  stderr: 0.00472788568897407
- name: gamma_q.all.ratio_5.q_8
  value: 0.8146125066232129
  stderr: 0.0064312453412377875
- name: gamma_q.all.ratio_5.q_9
  value: 0.8370514101303941
  stderr: 0.006534793479717646
- name: gamma_q.all.ratio_5.q_10
  value: 0.8387032649448205
  stderr: 0.0050404029630193295
- name: gamma_q.all.ratio_5.q_11
  value: 0.8338549128638372
  stderr: 0.006919932555744875
- name: gamma_q.all.ratio_5.q_12
  value: 0.8308739475446287
  stderr: 0.0072038277005521505
- name: gamma_q.all.ratio_5.q_13
  value: 0.838557111903394
  stderr: 0.0047131716678581
- name: gamma_q.all.ratio_5.q_14
  value: 0.8346377108913189
  stderr: 0.006266395892334372
- name: gamma_q.all.ratio_5.q_15
  value: 0.8244844651266898
  stderr: 0.0072054267592829065
- name: gamma_q.all.ratio_5.q_16
  value: 0.8318916237938422
  stderr: 0.007501338465995398
- name: gamma_q.all.ratio_5.q_17
  value: 0.8364696950638052
  stderr: 0.007510308687751941
- name: gamma_q.all.ratio_5.q_18
  value: 0.8403453755983074
  stderr: 0.007160698400851025
- name: gamma_q.all.ratio_5.q_19
  value: 0.8359638509357308
  stderr: 0.008031571213942807
- name: gamma_q.all.ratio_5.q_20
  value: 0.8309839980510073
  stderr: 0.0070994129068969875
- name: gamma_q.all.ratio_5.q_21
  value: 0.831306494373459
  stderr: 0.008938396726921335
- name: gamma_q.all.ratio_5.q_22
  value: 0.8223025354889117
  stderr: 0.006824349741180422
- name: gamma_q.all.ratio_5.q_23
  value: 0.8224423829615417
  stderr: 0.008541680006351292
- name: gamma_q.all.ratio_5.q_24
  value: 0.8495339117026086
  stderr: 0.007992576980547806
- name: gamma_q.all.ratio_5.q_25
  value: 0.830168186686629
  stderr: 0.008597029094643382
- name: gamma_q.all.ratio_5.q_26
  value: 0.8276579062700937
  stderr: 0.010542043936507872
- name: gamma_q.all.ratio_5.q_27
  value: 0.826512697570964
  stderr: 0.007195624030047865
- name: gamma_q.all.ratio_5.q_28
  value: 0.8360611661793067
  stderr: 0.00676977345674904
- name: gamma_q.all.ratio_5.q_29
  value: 0.8348628012234505
  stderr: 0.008575425582790844
- name: gamma_q.all.ratio_5.q_30
  value: 0.837034497883918
  stderr: 0.0073074732521853
- name: gamma_q.all.ratio_5.q_31
  value: 0.8391342616259988
  stderr: 0.007238105815875786
- name: gamma_q.all.ratio_5.q_32
  value: 0.8461824530568895
  stderr: 0.009260940178580892
- name: gamma_q.all.ratio_5.q_33
  value: 0.8365005019714212
  stderr: 0.01185797789379613
- name: gamma_q.all.ratio_5.q_34
  value: 0.8340944250485717
  stderr: 0.009779212183473572
- name: gamma_q.all.ratio_5.q_35
  value: 0.8519788350224959
  stderr: 0.008055972086108075
- name: gamma_q.all.ratio_5.q_36
  value: 0.8415842847126536
  stderr: 0.006425928765593739
- name: gamma_q.all.ratio_5.q_37
  value: 0.8415119688203542
  stderr: 0.008831010868217897
- name: gamma_q.all.ratio_5.q_38
  value: 0.8337566880011016
  stderr: 0.010892354331346046
- name: gamma_q.all.ratio_5.q_39
  value: 0.8269803556884212
  stderr: 0.006159220548222848
- name: gamma_q.all.ratio_5.q_40
  value: 0.8347228599425655
  stderr: 0.007900416301022745
- name: gamma_q.all.ratio_5.q_41
  value: 0.8466691066223997
  stderr: 0.008306836034327329
- name: gamma_q.all.ratio_5.q_42
  value: 0.8446975148384769
  stderr: 0.012232758437346685
- name: gamma_q.all.ratio_5.q_43
  value: 0.8541880312059947
  stderr: 0.008100674693311006
- name: gamma_q.all.ratio_5.q_44
  value: 0.8472299754312053
  stderr: 0.011656672299892017
- name: gamma_q.all.ratio_5.q_45
  value: 0.836001752137573
  stderr: 0.011527168587764982
- name: gamma_q.all.ratio_5.q_46
  value: 0.8530557662428871
  stderr: 0.0103394070596726
- name: gamma_q.all.ratio_5.q_47
  value: 0.836597174298284
  stderr: 0.010766434052913028
- name: gamma_q.all.ratio_5.q_48
  value: 0.8409216281985785
  stderr: 0.009621673472344909
- name: gamma_q.all.ratio_5.q_49
  value: 0.8488942768481579
  stderr: 0.009365751201819952
- name: gamma_q.all.ratio_5.q_50
  value: 0.8341966427211536
  stderr: 0.011845389388795664
- name: gamma_q.all.ratio_5.q_51
  value: 0.8399927116079364
  stderr: 0.011534645102692725
- name: gamma_q.all.ratio_5.q_52
  value: 0.8347852900809063
  stderr: 0.006898665452862013
- name: gamma_q.all.ratio_5.q_53
  value: 0.8266221917307345
  stderr: 0.0133097563115355
- name: gamma_q.all.ratio_5.q_54
  value: 0.8226810344305936
  stderr: 0.00948872750275826
- name: gamma_q.all.ratio_5.q_55
  value: 0.844511114975325
  stderr: 0.009117007143994329
- name: gamma_q.all.ratio_5.q_56
  value: 0.8327095998561621
  stderr: 0.009688109089289418
- name: gamma_q.all.ratio_5.q_57
  value: 0.8411536311449611
  stderr: 0.014202432440825113
- name: gamma_q.all.ratio_5.q_58
  value: 0.8362042531230519
  stderr: 0.01003598439556247
- name: gamma_q.all.ratio_5.q_59
  value: 0.8293525612141565
  stderr: 0.01024227730023895
- name: gamma_q.all.ratio_5.q_60_plus
  value: 0.8400675605907613
  stderr: 0.0024230759276645418
- name: gamma_q.wall_to_wall.ratio_5.q_0
  value: 0.18935622766147597
  stderr: 0.0019921160927353324
- name: gamma_q.wall_to_wall.ratio_5.q_1
  value: 0.29098765394101506
  stderr: 0.0032933051588117154
- name: gamma_q.wall_to_wall.ratio_5.q_2
  value: 0.412562460573878
  stderr: 0.003276198493868631
- name: gamma_q.wall_to_wall.ratio_5.q_3
  value: 0.537347930006861
  stderr: 0.003988821901207246
- name: gamma_q.wall_to_wall.ratio_5.q_4
  value: 0.6451951280216905
  stderr: 0.008038145635632531
- name: gamma_q.wall_to_wall.ratio_5.q_5
  value: 0.7112866705120127
  stderr: 0.011183782855651211
- name: gamma_q.wall_to_wall.ratio_5.q_6
  value: 0.751463301401749
  stderr: 0.011128867156703394
- name: gamma_q.wall_to_wall.ratio_5.q_7
  value: 0.7710344581008929
  stderr: 0.008469646917074726
- name: gamma_q.wall_to_wall.ratio_5.q_8
  value: 0.7803960879254604
  stderr: 0.009459587361685444
- name: gamma_q.wall_to_wall.ratio_5.q_9
  value: 0.8070039108646503
  stderr: 0.0092273196836679
- name: gamma_q.wall_to_wall.ratio_5.q_10
  value: 0.8148967083689188
  stderr: 0.008550801214943348
- name: gamma_q.wall_to_wall.ratio_5.q_11
  value: 0.8201925966948154
  stderr: 0.011112161337734891
- name: gamma_q.wall_to_wall.ratio_5.q_12
  value: 0.8043788473828922
  stderr: 0.011826826069710741
- name: gamma_q.wall_to_wall.ratio_5.q_13
  value: 0.8011030412763382
  stderr: 0.010142008392005682
- name: gamma_q.wall_to_wall.ratio_5.q_14
  value: 0.81225357728048
  stderr: 0.010601044402495916
- name: gamma_q.wall_to_wall.ratio_5.q_15
  value: 0.8108070581381613
  stderr: 0.013660821296814195
- name: gamma_q.wall_to_wall.ratio_5.q_16
  value: 0.810412197323802
  stderr: 0.012087290488346414
- name: gamma_q.wall_to_wall.ratio_5.q_17
  value: 0.814434281658709
  stderr: 0.011341238240107234
- name: gamma_q.wall_to_wall.ratio_5.q_18
  value: 0.8341182762229498
  stderr: 0.011030802371856035
- name: gamma_q.wall_to_wall.ratio_5.q_19
  value: 0.8309384986602641
  stderr: 0.016759685598260948
- name: gamma_q.wall_to_wall.ratio_5.q_20
  value: 0.8179477223270837
  stderr: 0.0064028400288070565
- name: gamma_q.wall_to_wall.ratio_5.q_21
  value: 0.8171623305909558
  stderr: 0.011755506494756257
- name: gamma_q.wall_to_wall.ratio_5.q_22
  value: 0.8059554786096155
  stderr: 0.014454125733364133
- name: gamma_q.wall_to_wall.ratio_5.q_23
  value: 0.8129003727477343
  stderr: 0.014210881047173196
- name: gamma_q.wall_to_wall.ratio_5.q_24
  value: 0.8518208456779505
  stderr: 0.009859909560645192
- name: gamma_q.wall_to_wall.ratio_5.q_25
  value: 0.822301122827557
  stderr: 0.012367833042790282
- name: gamma_q.wall_to_wall.ratio_5.q_26
  value: 0.8105628335792711
  stderr: 0.015922379741697804
- name: gamma_q.wall_to_wall.ratio_5.q_27
  value: 0.826114437719958
  stderr: 0.01057629477683569
- name: gamma_q.wall_to_wall.ratio_5.q_28
  value: 0.8318638169821664
  stderr: 0.009271058303182048
- name: gamma_q.wall_to_wall.ratio_5.q_29
  value: 0.8262852778231163
  stderr: 0.013394878145186936
- name: gamma_q.wall_to_wall.ratio_5.q_30
  value: 0.843219625608101
  stderr: 0.012114830591284514
- name: gamma_q.wall_to_wall.ratio_5.q_31
  value: 0.8252467957818951
  stderr: 0.009873958208274239
- name: gamma_q.wall_to_wall.ratio_5.q_32
  value: 0.8454675242629126
  stderr: 0.015197132194267026
- name: gamma_q.wall_to_wall.ratio_5.q_33
  value: 0.8236155113567792
  stderr: 0.012361599816882366
- name: gamma_q.wall_to_wall.ratio_5.q_34
  value: 0.8262656844051339
  stderr: 0.01416135922083311
- name: gamma_q.wall_to_wall.ratio_5.q_35
  value: 0.8518502543291814
  stderr: 0.010689205907795528
- name: gamma_q.wall_to_wall.ratio_5.q_36
  value: 0.8328973171268146
  stderr: 0.011297935451465067
- name: gamma_q.wall_to_wall.ratio_5.q_37
  value: 0.8436777242913239
  stderr: 0.014218428335997827
- name: gamma_q.wall_to_wall.ratio_5.q_38
  value: 0.8213052040386676
  stderr: 0.014406386626074437
- name: gamma_q.wall_to_wall.ratio_5.q_39
  value: 0.8274328463040146
  stderr: 0.00821625565885778
- name: gamma_q.wall_to_wall.ratio_5.q_40
  value: 0.8236179398410453
  stderr: 0.010661232497102541
- name: gamma_q.wall_to_wall.ratio_5.q_41
  value: 0.8299170291881446
  stderr: 0.012124775501264022
- name: gamma_q.wall_to_wall.ratio_5.q_42
  value: 0.8294681533208722
  stderr: 0.012498414377129095
- name: gamma_q.wall_to_wall.ratio_5.q_43
  value: 0.8586322311066045
  stderr: 0.014023031475147444
- name: gamma_q.wall_to_wall.ratio_5.q_44
  value: 0.8258733135550469
  stderr: 0.013578994246443344
- name: gamma_q.wall_to_wall.ratio_5.q_45
  value: 0.8376399231352495
  stderr: 0.016422736139869117
- name: gamma_q.wall_to_wall.ratio_5.q_46
  value: 0.8486360905753604
  stderr: 0.016146586510936284
- name: gamma_q.wall_to_wall.ratio_5.q_47
  value: 0.8287887207916717
  stderr: 0.01621825567342172
- name: gamma_q.wall_to_wall.ratio_5.q_48
  value: 0.8381867722907042
  stderr: 0.011060125703815683
- name: gamma_q.wall_to_wall.ratio_5.q_49
  value: 0.8429355183163324
  stderr: 0.01555267565036156
- name: gamma_q.wall_to_wall.ratio_5.q_50
  value: 0.823250737907834
  stderr: 0.013335278840578139
- name: gamma_q.wall_to_wall.ratio_5.q_51
  value: 0.8539676423068058
  stderr: 0.019700545761242888
- name: gamma_q.wall_to_wall.ratio_5.q_52
  value: 0.8359758923513768
  stderr: 0.012675414320137926
- name: gamma_q.wall_to_wall.ratio_5.q_53
  value: 0.8056400766794054
  stderr: 0.0196163658406732
- name: gamma_q.wall_to_wall.ratio_5.q_54
  value: 0.8160567553321856
  stderr: 0.013355758722424168
- name: gamma_q.wall_to_wall.ratio_5.q_55
  value: 0.8434896935427277
  stderr: 0.01744859527056948
- name: gamma_q.wall_to_wall.ratio_5.q_56
  value: 0.8421403407265791
  stderr: 0.01633266272724584
- name: gamma_q.wall_to_wall.ratio_5.q_57
  value: 0.8377355267312705
  stderr: 0.018210536197392574
- name: gamma_q.wall_to_wall.ratio_5.q_58
  value: 0.8328795986228228
  stderr: 0.01128501093163561
- name: gamma_q.wall_to_wall.ratio_5.q_59
  value: 0.8109381715155358
  stderr: 0.010938264922497512
- name: gamma_q.wall_to_wall.ratio_5.q_60_plus
  value: 0.8380934308657529
  stderr: 0.00439720513397794
- name: plateau_energy_a.ratio_25
  value: 4.801898369257329
  stderr: 0.017020281824123018
- name: plateau_energy_b.ratio_25
  value: 6.121754265631975
  stderr: 0.035852378311636235
- name: plateau_gamma.ratio_25
  value: 0.7843990726997285
  stderr: 0.0029135327484172673
  headline: true
- name: stationarity_z.plateau_gamma.ratio_25
  value: -1.3363356820705388
  stderr: 1.0
- name: stationarity_z.plateau_gamma_wall_to_wall.ratio_25
  value: 0.06346438246630022
  stderr: 1.0
- name: gamma_q0.ratio_25
  value: 0.04585997919583034
  stderr: 0.00025771807271507315
  headline: true
- name: emission_energy_over_heating.a.ratio_25
  value: 1.9980418385679048
  stderr: 0.00261542663778745
- name: wall_power.a.ratio_25
  value: -40.346786051737496
  stderr: 0.29482073262340247
- name: emission_energy_over_heating.b.ratio_25
  value: 1.9992643778252916
  stderr: 0.006976105236340584
- name: wall_power.b.ratio_25
  value: 110.98348880427095
  stderr: 0.7374625738603556
- name: emission_energy_over_heating_exact.ratio_25
  value: 2.0
  stderr: 0.0
- name: plateau_gamma_wall_to_wall.ratio_25
  value: 0.7850661545567522
  stderr: 0.00355181484539112
  headline: true
- name: wall_to_wall_minus_all.ratio_25
  value: 0.0007083834352547141
  stderr: 0.0021256876678299804
  headline: true
- name: gamma_q_window_minus_plateau.ratio_25.q_0_1
  value: -0.706019164457241
  stderr: 0.002775188436881002
- name: gamma_q_window_minus_plateau.ratio_25.q_2_4
  value: -0.3899646743936294
  stderr: 0.003373734374165826
- name: gamma_q_window_minus_plateau.ratio_25.q_5_9
  value: -0.08033363625401135
  stderr: 0.004350829283858514
- name: gamma_q_window_minus_plateau.ratio_25.q_10_14
  value: -0.02913288376887535
  stderr: 0.004475451858712876
- name: gamma_q_window_minus_plateau.ratio_25.q_15_19
  value: -0.014908268688084814
  stderr: 0.005071740967262975
- name: gamma_q_window_minus_plateau.ratio_25.q_41_59
  value: 0.0018179877036338388
  stderr: 0.0038019399365971387
- name: gamma_q.all.ratio_25.q_0
  value: 0.04585997919583034
  stderr: 0.00025771807271507315
- name: gamma_q.all.ratio_25.q_1
  value: 0.14455939428728126
  stderr: 0.0009061133634641372
- name: gamma_q.all.ratio_25.q_2
  value: 0.2842312272601794
  stderr: 0.0017837860959113035
- name: gamma_q.all.ratio_25.q_3
  value: 0.43238451355346175
  stderr: 0.003008529208477624
- name: gamma_q.all.ratio_25.q_4
  value: 0.5557655563918686
  stderr: 0.0045601755111916355
- name: gamma_q.all.ratio_25.q_5
  value: 0.6403578309062683
  stderr: 0.004636971005649653
- name: gamma_q.all.ratio_25.q_6
  value: 0.6890307718036434
  stderr: 0.0048435709178650185
- name: gamma_q.all.ratio_25.q_7
  value: 0.7187930964687413
  stderr: 0.00657092370438679
- name: gamma_q.all.ratio_25.q_8
  value: 0.7420612250912599
  stderr: 0.0060268404528147045
- name: gamma_q.all.ratio_25.q_9
  value: 0.7534130102055573
  stderr: 0.0049709743158254166
- name: gamma_q.all.ratio_25.q_10
  value: 0.7532950120571955
  stderr: 0.005246135408557238
- name: gamma_q.all.ratio_25.q_11
  value: 0.7539614215091883
  stderr: 0.007308886947615649
- name: gamma_q.all.ratio_25.q_12
  value: 0.7514893167521279
  stderr: 0.008398725394622716
- name: gamma_q.all.ratio_25.q_13
  value: 0.7649064265369553
  stderr: 0.007318683430162748
- name: gamma_q.all.ratio_25.q_14
  value: 0.7527439384124884
  stderr: 0.004801493971003984
- name: gamma_q.all.ratio_25.q_15
  value: 0.762900357511486
  stderr: 0.005954658620585797
- name: gamma_q.all.ratio_25.q_16
  value: 0.7618784892615836
  stderr: 0.007273932350006662
- name: gamma_q.all.ratio_25.q_17
  value: 0.7774392709306333
  stderr: 0.006185101137119259
- name: gamma_q.all.ratio_25.q_18
  value: 0.7702110266097163
  stderr: 0.006803330435589489
- name: gamma_q.all.ratio_25.q_19
  value: 0.776272002172533
  stderr: 0.005316009841871998
- name: gamma_q.all.ratio_25.q_20
  value: 0.7733526139788298
  stderr: 0.007093798033313347
- name: gamma_q.all.ratio_25.q_21
  value: 0.7789010583950177
  stderr: 0.006586329287631487
- name: gamma_q.all.ratio_25.q_22
  value: 0.7797936991653074
  stderr: 0.008861976711628066
- name: gamma_q.all.ratio_25.q_23
  value: 0.7709247888882054
  stderr: 0.005629361430022747
- name: gamma_q.all.ratio_25.q_24
  value: 0.7858589646446885
  stderr: 0.008373726199433041
- name: gamma_q.all.ratio_25.q_25
  value: 0.778096151745031
  stderr: 0.008316286098679834
- name: gamma_q.all.ratio_25.q_26
  value: 0.7869578722152377
  stderr: 0.005904883479993693
- name: gamma_q.all.ratio_25.q_27
  value: 0.7895341346157748
  stderr: 0.010046270540476531
- name: gamma_q.all.ratio_25.q_28
  value: 0.785943060136015
  stderr: 0.0074424977656071456
- name: gamma_q.all.ratio_25.q_29
  value: 0.7951461902109886
  stderr: 0.006957975179134562
- name: gamma_q.all.ratio_25.q_30
  value: 0.7886344558642457
  stderr: 0.009402469541835191
- name: gamma_q.all.ratio_25.q_31
  value: 0.7759707012429603
  stderr: 0.00752981219507465
- name: gamma_q.all.ratio_25.q_32
  value: 0.7904018561386418
  stderr: 0.007559152363283373
- name: gamma_q.all.ratio_25.q_33
  value: 0.7870781817721538
  stderr: 0.0090442611759838
- name: gamma_q.all.ratio_25.q_34
  value: 0.7854861232068711
  stderr: 0.012248357421778685
- name: gamma_q.all.ratio_25.q_35
  value: 0.8027139251183435
  stderr: 0.007175927538912249
- name: gamma_q.all.ratio_25.q_36
  value: 0.8071472185644505
  stderr: 0.009250490129748738
- name: gamma_q.all.ratio_25.q_37
  value: 0.782957485830504
  stderr: 0.008087825011877112
- name: gamma_q.all.ratio_25.q_38
  value: 0.7893912985260702
  stderr: 0.01065574227110993
- name: gamma_q.all.ratio_25.q_39
  value: 0.7749624946672025
  stderr: 0.01270151844907309
- name: gamma_q.all.ratio_25.q_40
  value: 0.7769183629777072
  stderr: 0.009943508820753745
- name: gamma_q.all.ratio_25.q_41
  value: 0.7838746326463694
  stderr: 0.011317872535839707
- name: gamma_q.all.ratio_25.q_42
  value: 0.7949429852737175
  stderr: 0.013503280426939988
- name: gamma_q.all.ratio_25.q_43
  value: 0.8065335348555629
  stderr: 0.009972618118825733
- name: gamma_q.all.ratio_25.q_44
  value: 0.7915265779497523
  stderr: 0.008914043675934291
- name: gamma_q.all.ratio_25.q_45
  value: 0.7655012292207547
  stderr: 0.0075609427569998215
- name: gamma_q.all.ratio_25.q_46
  value: 0.7733181334154279
  stderr: 0.012139526437103
- name: gamma_q.all.ratio_25.q_47
  value: 0.7866967645391005
  stderr: 0.00802452642217848
- name: gamma_q.all.ratio_25.q_48
  value: 0.783334300270133
  stderr: 0.009641418606890164
- name: gamma_q.all.ratio_25.q_49
  value: 0.7757146326132736
  stderr: 0.012022926303179794
- name: gamma_q.all.ratio_25.q_50
  value: 0.7836400244990077
  stderr: 0.009151358198161399
- name: gamma_q.all.ratio_25.q_51
  value: 0.7870760435320429
  stderr: 0.011927307984535476
- name: gamma_q.all.ratio_25.q_52
  value: 0.7891554289893152
  stderr: 0.011121463544241837
- name: gamma_q.all.ratio_25.q_53
  value: 0.7837742064588384
  stderr: 0.011900614924307005
- name: gamma_q.all.ratio_25.q_54
  value: 0.7887062890795506
  stderr: 0.01013043862316631
- name: gamma_q.all.ratio_25.q_55
  value: 0.7880708157390978
  stderr: 0.009366612638783732
- name: gamma_q.all.ratio_25.q_56
  value: 0.7773142480435714
  stderr: 0.010725700444027698
- name: gamma_q.all.ratio_25.q_57
  value: 0.8016016829941571
  stderr: 0.013349643506757053
- name: gamma_q.all.ratio_25.q_58
  value: 0.7930653261268095
  stderr: 0.009672115599708573
- name: gamma_q.all.ratio_25.q_59
  value: 0.7912577613506339
  stderr: 0.00900356672274539
- name: gamma_q.all.ratio_25.q_60_plus
  value: 0.7878603533873408
  stderr: 0.002673404145087095
- name: gamma_q.wall_to_wall.ratio_25.q_0
  value: 0.046826326120302665
  stderr: 0.0004261019161990582
- name: gamma_q.wall_to_wall.ratio_25.q_1
  value: 0.13273408609845416
  stderr: 0.0019935996170744705
- name: gamma_q.wall_to_wall.ratio_25.q_2
  value: 0.25722987456542884
  stderr: 0.0036690159912001427
- name: gamma_q.wall_to_wall.ratio_25.q_3
  value: 0.3930000361591315
  stderr: 0.004847955097691674
- name: gamma_q.wall_to_wall.ratio_25.q_4
  value: 0.5181716065782636
  stderr: 0.0071147529298038765
- name: gamma_q.wall_to_wall.ratio_25.q_5
  value: 0.6033330911395375
  stderr: 0.008282984922509824
- name: gamma_q.wall_to_wall.ratio_25.q_6
  value: 0.6661938522209212
  stderr: 0.008989761248698902
- name: gamma_q.wall_to_wall.ratio_25.q_7
  value: 0.6876035050717966
  stderr: 0.013611729515226996
- name: gamma_q.wall_to_wall.ratio_25.q_8
  value: 0.7334543653452719
  stderr: 0.011750957069766164
- name: gamma_q.wall_to_wall.ratio_25.q_9
  value: 0.7397974912167371
  stderr: 0.00954702392612074
- name: gamma_q.wall_to_wall.ratio_25.q_10
  value: 0.755252602269776
  stderr: 0.008133618055600506
- name: gamma_q.wall_to_wall.ratio_25.q_11
  value: 0.7420942848492691
  stderr: 0.01116519706747811
- name: gamma_q.wall_to_wall.ratio_25.q_12
  value: 0.7304445355427737
  stderr: 0.008947805479534977
- name: gamma_q.wall_to_wall.ratio_25.q_13
  value: 0.7437685976069749
  stderr: 0.010203959874237362
- name: gamma_q.wall_to_wall.ratio_25.q_14
  value: 0.7552233417115121
  stderr: 0.01140775791201697
- name: gamma_q.wall_to_wall.ratio_25.q_15
  value: 0.7546422333385306
  stderr: 0.009513802503853782
- name: gamma_q.wall_to_wall.ratio_25.q_16
  value: 0.7707840875601157
  stderr: 0.013693268953863434
- name: gamma_q.wall_to_wall.ratio_25.q_17
  value: 0.7761642045718298
  stderr: 0.006063552694628362
- name: gamma_q.wall_to_wall.ratio_25.q_18
  value: 0.7515878270016357
  stderr: 0.00950582460467728
- name: gamma_q.wall_to_wall.ratio_25.q_19
  value: 0.7697998018877085
  stderr: 0.012276923264441603
- name: gamma_q.wall_to_wall.ratio_25.q_20
  value: 0.7765191254333175
  stderr: 0.011196157616548953
- name: gamma_q.wall_to_wall.ratio_25.q_21
  value: 0.7862370280012477
  stderr: 0.008753253831046878
- name: gamma_q.wall_to_wall.ratio_25.q_22
  value: 0.7825636745281421
  stderr: 0.01400030817450203
- name: gamma_q.wall_to_wall.ratio_25.q_23
  value: 0.7788610867768738
  stderr: 0.007601265816152127
- name: gamma_q.wall_to_wall.ratio_25.q_24
  value: 0.7788513071089329
  stderr: 0.009168632855674801
- name: gamma_q.wall_to_wall.ratio_25.q_25
  value: 0.7746959922245095
  stderr: 0.010189018961185577
- name: gamma_q.wall_to_wall.ratio_25.q_26
  value: 0.7901719972262492
  stderr: 0.010379648586505126
- name: gamma_q.wall_to_wall.ratio_25.q_27
  value: 0.7975189806573892
  stderr: 0.013540786094621483
- name: gamma_q.wall_to_wall.ratio_25.q_28
  value: 0.779994316341993
  stderr: 0.011662910291057241
- name: gamma_q.wall_to_wall.ratio_25.q_29
  value: 0.7910661325630235
  stderr: 0.009282292428251926
- name: gamma_q.wall_to_wall.ratio_25.q_30
  value: 0.7963729496559122
  stderr: 0.01590966163132552
- name: gamma_q.wall_to_wall.ratio_25.q_31
  value: 0.7812474369959526
  stderr: 0.009576376274185849
- name: gamma_q.wall_to_wall.ratio_25.q_32
  value: 0.7944110365471281
  stderr: 0.012256170413793795
- name: gamma_q.wall_to_wall.ratio_25.q_33
  value: 0.7843216443609291
  stderr: 0.015399930264521897
- name: gamma_q.wall_to_wall.ratio_25.q_34
  value: 0.7762630162145162
  stderr: 0.017336976035469142
- name: gamma_q.wall_to_wall.ratio_25.q_35
  value: 0.7895063836384717
  stderr: 0.012973078983337985
- name: gamma_q.wall_to_wall.ratio_25.q_36
  value: 0.8048731125098432
  stderr: 0.008867558810761553
- name: gamma_q.wall_to_wall.ratio_25.q_37
  value: 0.7763687492670165
  stderr: 0.016282780025324347
- name: gamma_q.wall_to_wall.ratio_25.q_38
  value: 0.7964728247756924
  stderr: 0.01657149370587362
- name: gamma_q.wall_to_wall.ratio_25.q_39
  value: 0.7813925154015722
  stderr: 0.01346121537140027
- name: gamma_q.wall_to_wall.ratio_25.q_40
  value: 0.7773550665606375
  stderr: 0.015227022147210525
- name: gamma_q.wall_to_wall.ratio_25.q_41
  value: 0.7706966237351971
  stderr: 0.01677278951393262
- name: gamma_q.wall_to_wall.ratio_25.q_42
  value: 0.7906350126307773
  stderr: 0.015618167476790921
- name: gamma_q.wall_to_wall.ratio_25.q_43
  value: 0.8025645141919127
  stderr: 0.013839991891212355
- name: gamma_q.wall_to_wall.ratio_25.q_44
  value: 0.77877623473558
  stderr: 0.015561316237607446
- name: gamma_q.wall_to_wall.ratio_25.q_45
  value: 0.7504165154256877
  stderr: 0.012925544198581747
- name: gamma_q.wall_to_wall.ratio_25.q_46
  value: 0.7740994442397454
  stderr: 0.017454018757034118
- name: gamma_q.wall_to_wall.ratio_25.q_47
  value: 0.7715307980946071
  stderr: 0.014319549853664777
- name: gamma_q.wall_to_wall.ratio_25.q_48
  value: 0.7789157753028411
  stderr: 0.012760263919726933
- name: gamma_q.wall_to_wall.ratio_25.q_49
  value: 0.7799176255011508
  stderr: 0.016070363913374373
- name: gamma_q.wall_to_wall.ratio_25.q_50
  value: 0.7940806313957006
  stderr: 0.015976632014858824
- name: gamma_q.wall_to_wall.ratio_25.q_51
  value: 0.7846790874786459
  stderr: 0.01726268326112222
- name: gamma_q.wall_to_wall.ratio_25.q_52
  value: 0.793690311160784
  stderr: 0.016600712823360373
- name: gamma_q.wall_to_wall.ratio_25.q_53
  value: 0.7801778369786415
  stderr: 0.023307161405197667
- name: gamma_q.wall_to_wall.ratio_25.q_54
  value: 0.7824377650309582
  stderr: 0.01882265689838448
- name: gamma_q.wall_to_wall.ratio_25.q_55
  value: 0.770330327387646
  stderr: 0.01631040432964857
- name: gamma_q.wall_to_wall.ratio_25.q_56
  value: 0.7923181895056047
  stderr: 0.017212367569076226
- name: gamma_q.wall_to_wall.ratio_25.q_57
  value: 0.7995859490640755
  stderr: 0.0184136854480309
- name: gamma_q.wall_to_wall.ratio_25.q_58
  value: 0.8073198057747645
  stderr: 0.017877468285437032
- name: gamma_q.wall_to_wall.ratio_25.q_59
  value: 0.8087184339818451
  stderr: 0.016142744006007292
- name: gamma_q.wall_to_wall.ratio_25.q_60_plus
  value: 0.7854871338468802
  stderr: 0.0042877226600127145
- name: mean_l.ratio_5.q_0_3
  value: 3.0560776526798907
  stderr: 0.004593411504603685
- name: mode_l.ratio_5.q_0_3
  value: 0.75
  stderr: 0.0
- name: fwhm_l.ratio_5.q_0_3
  value: 1.0
  stderr: 0.0
- name: mean_l.ratio_5.q_3_10
  value: 7.418023581922557
  stderr: 0.009196975530238169
- name: mode_l.ratio_5.q_3_10
  value: 3.75
  stderr: 0.0
- name: fwhm_l.ratio_5.q_3_10
  value: 10.0
  stderr: 0.0
- name: mean_l.ratio_5.q_10_20
  value: 11.090777324896584
  stderr: 0.012154729450203725
- name: mode_l.ratio_5.q_10_20
  value: 8.25
  stderr: 0.0
- name: fwhm_l.ratio_5.q_10_20
  value: 15.5
  stderr: 0.0
- name: mean_l.ratio_5.q_20_40
  value: 13.982946364723507
  stderr: 0.017601765857781577
- name: mode_l.ratio_5.q_20_40
  value: 11.75
  stderr: 0.0
- name: fwhm_l.ratio_5.q_20_40
  value: 20.0
  stderr: 0.0
- name: mean_l.ratio_5.q_40_100000
  value: 15.73564304843554
  stderr: 0.018009864918145067
- name: mode_l.ratio_5.q_40_100000
  value: 15.25
  stderr: 0.0
- name: fwhm_l.ratio_5.q_40_100000
  value: 22.0
  stderr: 0.0
