target: fig3
quality: paper
seed: 2007103203
seeds: PCG64Mcg seeded with SplitMix64(base, case, point, replica); one stream per replica
code_version: 0.1.0+4e9badd69e6a
statistics:
- name: plateau_energy_a.ratio_1
  value: 0.5359038485058772
  stderr: 0.001954871232299637
- name: plateau_energy_b.ratio_1
  value: 0.6007672586227574
  stderr: 0.0023599345084869645
- name: plateau_gamma.ratio_1
  value: 0.8920323816155066
  stderr: 0.00329624269660524
  headline: true
- name: plateau_gamma_wall_to_wall.ratio_1
  value: 0.881143591866021
  stderr: 0.003951960278661636
  headline: true
- name: wall_to_wall_minus_all.ratio_1
  value: -0.010837209658145788
  stderr: 0.002638660700351711
  headline: true
- name: gamma_q.all.ratio_1.q_0
  value: 0.8502350651917822
  stderr: 0.004268561339080473
- name: gamma_q.all.ratio_1.q_1
  value: 0.8501198713926078
  stderr: 0.003776796586417674
- name: gamma_q.all.ratio_1.q_2
  value: 0.8608691425357978
  stderr: 0.005013845820608394
- name: gamma_q.all.ratio_1.q_3
  value: 0.8556774001386576
  stderr: 0.0037514717957137615
- name: gamma_q.all.ratio_1.q_4
  value: 0.8642296241361483
  stderr: 0.004761843562335484
- name: gamma_q.all.ratio_1.q_5
  value: 0.8698710932898566
  stderr: 0.006741620121302333
- name: gamma_q.all.ratio_1.q_6
  value: 0.8885803163097385
  stderr: 0.005302164993374831
- name: gamma_q.all.ratio_1.q_7
  value: 0.8861637245563977
  stderr: 0.005380947934254862
- name: gamma_q.all.ratio_1.q_8
  value: 0.8937423485701083
  stderr: 0.005324178063570409
- name: gamma_q.all.ratio_1.q_9
  value: 0.9006543243246353
  stderr: 0.005915207175859219
- name: gamma_q.all.ratio_1.q_10
  value: 0.9065604307854997
  stderr: 0.006234334857224654
- name: gamma_q.all.ratio_1.q_11
  value: 0.9016215471535709
  stderr: 0.006928617039701174
- name: gamma_q.all.ratio_1.q_12
  value: 0.8851865326391541
  stderr: 0.008663394089856
- name: gamma_q.all.ratio_1.q_13
  value: 0.8937276775775242
  stderr: 0.005491157424481837
- name: gamma_q.all.ratio_1.q_14
  value: 0.8975436858387065
  stderr: 0.008317584875090666
- name: gamma_q.all.ratio_1.q_15
  value: 0.8896835345337368
  stderr: 0.0058141144145947435
- name: gamma_q.all.ratio_1.q_16
  value: 0.910349224440644
  stderr: 0.0067632643139630706
- name: gamma_q.all.ratio_1.q_17
  value: 0.8959549074485105
  stderr: 0.006686632632591898
- name: gamma_q.all.ratio_1.q_18
  value: 0.9040677023312682
  stderr: 0.008026119642426001
- name: gamma_q.all.ratio_1.q_19
  value: 0.8946984062038197
  stderr: 0.007461457992610966
- name: gamma_q.all.ratio_1.q_20
  value: 0.8990722859929775
  stderr: 0.006796104982853536
- name: gamma_q.all.ratio_1.q_21
  value: 0.8898279039225729
  stderr: 0.009707547674072342
- name: gamma_q.all.ratio_1.q_22
  value: 0.8963925613038052
  stderr: 0.007231479244654196
- name: gamma_q.all.ratio_1.q_23
  value: 0.9070032754472364
  stderr: 0.0091703491138323
- name: gamma_q.all.ratio_1.q_24
  value: 0.8859903853411454
  stderr: 0.005691328156601483
- name: gamma_q.all.ratio_1.q_25
  value: 0.89945586588821
  stderr: 0.010794216148912725
- name: gamma_q.all.ratio_1.q_26
  value: 0.8908623556144959
  stderr: 0.007151873783043399
- name: gamma_q.all.ratio_1.q_27
  value: 0.8902184523805226
  stderr: 0.008525091928357742
- name: gamma_q.all.ratio_1.q_28
  value: 0.8934675189391476
  stderr: 0.006963891730996211
- name: gamma_q.all.ratio_1.q_29
  value: 0.8810823927146104
  stderr: 0.006909188396757346
- name: gamma_q.all.ratio_1.q_30
  value: 0.8897991568514481
  stderr: 0.007391592320116208
- name: gamma_q.all.ratio_1.q_31
  value: 0.8963798981223945
  stderr: 0.007589383923498897
- name: gamma_q.all.ratio_1.q_32
  value: 0.9005408103537399
  stderr: 0.008710160076413325
- name: gamma_q.all.ratio_1.q_33
  value: 0.887634441679559
  stderr: 0.010196564802792006
- name: gamma_q.all.ratio_1.q_34
  value: 0.8907122341675235
  stderr: 0.010796047653240957
- name: gamma_q.all.ratio_1.q_35
  value: 0.8872797034378812
  stderr: 0.00822874936912168
- name: gamma_q.all.ratio_1.q_36
  value: 0.892737388390119
  stderr: 0.008336258448329645
- name: gamma_q.all.ratio_1.q_37
  value: 0.8819211066277705
  stderr: 0.007502088761358703
- name: gamma_q.all.ratio_1.q_38
  value: 0.8837860161597827
  stderr: 0.00874068981936412
- name: gamma_q.all.ratio_1.q_39
  value: 0.8935375003957573
  stderr: 0.010418100548150311
- name: gamma_q.all.ratio_1.q_40
  value: 0.881074457891806
  stderr: 0.008387688047515227
- name: gamma_q.all.ratio_1.q_41
  value: 0.8884827587927308
  stderr: 0.008158810167082252
- name: gamma_q.all.ratio_1.q_42
  value: 0.8879120198580136
  stderr: 0.010648867650884571
- name: gamma_q.all.ratio_1.q_43
  value: 0.8663228225623454
  stderr: 0.010952414865425796
- name: gamma_q.all.ratio_1.q_44
  value: 0.8855709343241245
  stderr: 0.008693472466608815
- name: gamma_q.all.ratio_1.q_45
  value: 0.877266870117707
  stderr: 0.007389615424555339
- name: gamma_q.all.ratio_1.q_46
  value: 0.9024708081356261
  stderr: 0.006543014115347224
- name: gamma_q.all.ratio_1.q_47
  value: 0.8898711985866962
  stderr: 0.012367825632137347
- name: gamma_q.all.ratio_1.q_48
  value: 0.9041315091956529
  stderr: 0.009561653801848787
- name: gamma_q.all.ratio_1.q_49
  value: 0.8957698964239187
  stderr: 0.011977718881324467
- name: gamma_q.all.ratio_1.q_50
  value: 0.8742150524127597
  stderr: 0.009893729092522585
- name: gamma_q.all.ratio_1.q_51
  value: 0.8786936925259912
  stderr: 0.010784197524801946
- name: gamma_q.all.ratio_1.q_52
  value: 0.8733602520531075
  stderr: 0.0065745508905458525
- name: gamma_q.all.ratio_1.q_53
  value: 0.8718029006245533
  stderr: 0.008840801858282411
- name: gamma_q.all.ratio_1.q_54
  value: 0.8910629079009207
  stderr: 0.009357924673981366
- name: gamma_q.all.ratio_1.q_55
  value: 0.882879664207856
  stderr: 0.01320241332623073
- name: gamma_q.all.ratio_1.q_56
  value: 0.8803135091126734
  stderr: 0.008314140045794017
- name: gamma_q.all.ratio_1.q_57
  value: 0.8970411738214211
  stderr: 0.010447016821242699
- name: gamma_q.all.ratio_1.q_58
  value: 0.8999682719777155
  stderr: 0.009450066178484111
- name: gamma_q.all.ratio_1.q_59
  value: 0.8912396531352653
  stderr: 0.01046056085425886
- name: gamma_q.all.ratio_1.q_60
  value: 0.8892842676947886
  stderr: 0.002690318886054777
- name: gamma_q.wall_to_wall.ratio_1.q_0
  value: 0.7654316636059822
  stderr: 0.008255052414489901
- name: gamma_q.wall_to_wall.ratio_1.q_1
  value: 0.7642911403418482
  stderr: 0.007890642789850057
- name: gamma_q.wall_to_wall.ratio_1.q_2
  value: 0.7445967733153435
  stderr: 0.009732215978264236
- name: gamma_q.wall_to_wall.ratio_1.q_3
  value: 0.7611172384327617
  stderr: 0.00913904476960419
- name: gamma_q.wall_to_wall.ratio_1.q_4
  value: 0.7727484743777341
  stderr: 0.008333356000602461
- name: gamma_q.wall_to_wall.ratio_1.q_5
  value: 0.7886739293751629
  stderr: 0.012159142171046088
- name: gamma_q.wall_to_wall.ratio_1.q_6
  value: 0.8141086163455545
  stderr: 0.008335984105232995
- name: gamma_q.wall_to_wall.ratio_1.q_7
  value: 0.8215159656264546
  stderr: 0.009716118236681883
- name: gamma_q.wall_to_wall.ratio_1.q_8
  value: 0.8345736384451098
  stderr: 0.008252654037022435
- name: gamma_q.wall_to_wall.ratio_1.q_9
  value: 0.8500705327001671
  stderr: 0.010236619342547566
- name: gamma_q.wall_to_wall.ratio_1.q_10
  value: 0.8462589632711193
  stderr: 0.009484992110398435
- name: gamma_q.wall_to_wall.ratio_1.q_11
  value: 0.8589924016230319
  stderr: 0.010409764577064337
- name: gamma_q.wall_to_wall.ratio_1.q_12
  value: 0.8517290517368379
  stderr: 0.011217825797741849
- name: gamma_q.wall_to_wall.ratio_1.q_13
  value: 0.8683969027593025
  stderr: 0.010223095284416266
- name: gamma_q.wall_to_wall.ratio_1.q_14
  value: 0.8647627261625335
  stderr: 0.010886084728289114
- name: gamma_q.wall_to_wall.ratio_1.q_15
  value: 0.8668926944935875
  stderr: 0.012355538822023988
- name: gamma_q.wall_to_wall.ratio_1.q_16
  value: 0.8850977118955822
  stderr: 0.01104076825412889
- name: gamma_q.wall_to_wall.ratio_1.q_17
  value: 0.8727713199302367
  stderr: 0.007237923252311844
- name: gamma_q.wall_to_wall.ratio_1.q_18
  value: 0.8768569738683072
  stderr: 0.013713252980116672
- name: gamma_q.wall_to_wall.ratio_1.q_19
  value: 0.8833678502106984
  stderr: 0.013983177969377024
- name: gamma_q.wall_to_wall.ratio_1.q_20
  value: 0.8765458782938841
  stderr: 0.011690868317467518
- name: gamma_q.wall_to_wall.ratio_1.q_21
  value: 0.8669187536451891
  stderr: 0.011500408376871692
- name: gamma_q.wall_to_wall.ratio_1.q_22
  value: 0.8643145455433856
  stderr: 0.012104621779839576
- name: gamma_q.wall_to_wall.ratio_1.q_23
  value: 0.8803161952724654
  stderr: 0.014534069461939107
- name: gamma_q.wall_to_wall.ratio_1.q_24
  value: 0.8815701811157189
  stderr: 0.009417839689605708
- name: gamma_q.wall_to_wall.ratio_1.q_25
  value: 0.8856231486749191
  stderr: 0.01249435384480068
- name: gamma_q.wall_to_wall.ratio_1.q_26
  value: 0.8760825172442688
  stderr: 0.010257918363410785
- name: gamma_q.wall_to_wall.ratio_1.q_27
  value: 0.8907325985655593
  stderr: 0.011813243086910608
- name: gamma_q.wall_to_wall.ratio_1.q_28
  value: 0.8962372672047456
  stderr: 0.009062982820399041
- name: gamma_q.wall_to_wall.ratio_1.q_29
  value: 0.8672643001007311
  stderr: 0.011552307901110642
- name: gamma_q.wall_to_wall.ratio_1.q_30
  value: 0.8832864767474694
  stderr: 0.013439763161760382
- name: gamma_q.wall_to_wall.ratio_1.q_31
  value: 0.8829963693641271
  stderr: 0.011010588436829113
- name: gamma_q.wall_to_wall.ratio_1.q_32
  value: 0.8825483948797707
  stderr: 0.014491547096289751
- name: gamma_q.wall_to_wall.ratio_1.q_33
  value: 0.878556962912382
  stderr: 0.010236604554248185
- name: gamma_q.wall_to_wall.ratio_1.q_34
  value: 0.887294423604844
  stderr: 0.010683846567355009
- name: gamma_q.wall_to_wall.ratio_1.q_35
  value: 0.8734618562813933
  stderr: 0.012565689600798064
- name: gamma_q.wall_to_wall.ratio_1.q_36
  value: 0.8992292551830547
  stderr: 0.011805519239829178
- name: gamma_q.wall_to_wall.ratio_1.q_37
  value: 0.8820962867714678
  stderr: 0.012303825780607824
- name: gamma_q.wall_to_wall.ratio_1.q_38
  value: 0.8951315213079417
  stderr: 0.01321119201099134
- name: gamma_q.wall_to_wall.ratio_1.q_39
  value: 0.8833607799570972
  stderr: 0.00987853864669142
- name: gamma_q.wall_to_wall.ratio_1.q_40
  value: 0.8768775662265725
  stderr: 0.014129980922412933
- name: gamma_q.wall_to_wall.ratio_1.q_41
  value: 0.8890342451987608
  stderr: 0.010113272788140677
- name: gamma_q.wall_to_wall.ratio_1.q_42
  value: 0.8752399934590553
  stderr: 0.013232474284261598
- name: gamma_q.wall_to_wall.ratio_1.q_43
  value: 0.8488944509453463
  stderr: 0.013828392095491212
- name: gamma_q.wall_to_wall.ratio_1.q_44
  value: 0.8868282439878556
  stderr: 0.015740326912400408
- name: gamma_q.wall_to_wall.ratio_1.q_45
  value: 0.8810897409284405
  stderr: 0.012738369364302976
- name: gamma_q.wall_to_wall.ratio_1.q_46
  value: 0.8979523313462254
  stderr: 0.012811953066474738
- name: gamma_q.wall_to_wall.ratio_1.q_47
  value: 0.8890355161026686
  stderr: 0.015401892331639641
- name: gamma_q.wall_to_wall.ratio_1.q_48
  value: 0.9092556303523488
  stderr: 0.014474258758053136
- name: gamma_q.wall_to_wall.ratio_1.q_49
  value: 0.9062381818033926
  stderr: 0.018054668894395724
- name: gamma_q.wall_to_wall.ratio_1.q_50
  value: 0.8601639527378143
  stderr: 0.01160428613528915
- name: gamma_q.wall_to_wall.ratio_1.q_51
  value: 0.8608133800637322
  stderr: 0.015646655081710793
- name: gamma_q.wall_to_wall.ratio_1.q_52
  value: 0.8820845416585676
  stderr: 0.011737628865267634
- name: gamma_q.wall_to_wall.ratio_1.q_53
  value: 0.893272979828946
  stderr: 0.013192386434140058
- name: gamma_q.wall_to_wall.ratio_1.q_54
  value: 0.9035354593695495
  stderr: 0.016414936028357734
- name: gamma_q.wall_to_wall.ratio_1.q_55
  value: 0.8833107240638101
  stderr: 0.01427185022685999
- name: gamma_q.wall_to_wall.ratio_1.q_56
  value: 0.869261339080224
  stderr: 0.014333256275970504
- name: gamma_q.wall_to_wall.ratio_1.q_57
  value: 0.8994228360589781
  stderr: 0.019635720608294712
- name: gamma_q.wall_to_wall.ratio_1.q_58
  value: 0.8959439072568561
  stderr: 0.014909610711391866
- name: gamma_q.wall_to_wall.ratio_1.q_59
  value: 0.9003872052163608
  stderr: 0.012486827347218815
- name: gamma_q.wall_to_wall.ratio_1.q_60
  value: 0.8873768817970956
  stderr: 0.0035985600076242153
- name: plateau_energy_a.ratio_5
  value: 1.1871623342160345
  stderr: 0.0028410908954679937
- name: plateau_energy_b.ratio_5
  value: 1.4218039047846018
  stderr: 0.005266187810839242
- name: plateau_gamma.ratio_5
  value: 0.8349691052479458
  stderr: 0.002415679701015535
  headline: true
- name: plateau_gamma_wall_to_wall.ratio_5
  value: 0.8290924639801432
  stderr: 0.004400405136853596
  headline: true
- name: wall_to_wall_minus_all.ratio_5
  value: -0.0057635038156213375
  stderr: 0.0033480095974685077
  headline: true
- name: gamma_q.all.ratio_5.q_0
  value: 0.19798933595990495
  stderr: 0.0011172299646123006
- name: gamma_q.all.ratio_5.q_1
  value: 0.3219386826050917
  stderr: 0.0017767434415947613
- name: gamma_q.all.ratio_5.q_2
  value: 0.47251594926872514
  stderr: 0.0022617625971856907
- name: gamma_q.all.ratio_5.q_3
  value: 0.6020073695060413
  stderr: 0.00292843487855664
- name: gamma_q.all.ratio_5.q_4
  value: 0.7043298973322436
  stderr: 0.004425520328833523
- name: gamma_q.all.ratio_5.q_5
  value: 0.7622895106314428
  stderr: 0.006520649774774717
- name: gamma_q.all.ratio_5.q_6
  value: 0.7916212350840334
  stderr: 0.003991376313993039
- name: gamma_q.all.ratio_5.q_7
  value: 0.8096972946819851
  stderr: 0.004608004025666769
- name: gamma_q.all.ratio_5.q_8
  value: 0.8262181163667635
  stderr: 0.00456474719417761
- name: gamma_q.all.ratio_5.q_9
  value: 0.8309781572110082
  stderr: 0.006721713086364242
- name: gamma_q.all.ratio_5.q_10
  value: 0.8315368004049759
  stderr: 0.006282077801126257
- name: gamma_q.all.ratio_5.q_11
  value: 0.8391549523757903
  stderr: 0.006829430512440752
- name: gamma_q.all.ratio_5.q_12
  value: 0.8347846255943415
  stderr: 0.005398398320177206
- name: gamma_q.all.ratio_5.q_13
  value: 0.8237790658693154
  stderr: 0.008672994760674565
- name: gamma_q.all.ratio_5.q_14
  value: 0.8286453296762897
  stderr: 0.006202422819062112
- name: gamma_q.all.ratio_5.q_15
  value: 0.8311942323603916
  stderr: 0.004993837473481466
- name: gamma_q.all.ratio_5.q_16
  value: 0.841096050834079
  stderr: 0.0047438234203529125
- name: gamma_q.all.ratio_5.q_17
  value: 0.8299955204508281
  stderr: 0.006252293063344402
- name: gamma_q.all.ratio_5.q_18
  value: 0.8320419195349139
  stderr: 0.009523970877876351
- name: gamma_q.all.ratio_5.q_19
  value: 0.823344323438055
  stderr: 0.006961176185391083
- name: gamma_q.all.ratio_5.q_20
  value: 0.825464798196608
  stderr: 0.006483512485001839
- name: gamma_q.all.ratio_5.q_21
  value: 0.825822107281343
  stderr: 0.009023373480375683
- name: gamma_q.all.ratio_5.q_22
  value: 0.8294010507580091
  stderr: 0.007253326787484159
- name: gamma_q.all.ratio_5.q_23
  value: 0.8358372286504149
  stderr: 0.00692342579984742
- name: gamma_q.all.ratio_5.q_24
  value: 0.8298084106408083
  stderr: 0.00938390943944614
- name: gamma_q.all.ratio_5.q_25
  value: 0.8271212857019431
  stderr: 0.005427650843906036
- name: gamma_q.all.ratio_5.q_26
  value: 0.8353800794244814
  stderr: 0.008506508565729307
- name: gamma_q.all.ratio_5.q_27
  value: 0.8479761291103326
  stderr: 0.00961194992553284
- name: gamma_q.all.ratio_5.q_28
  value: 0.8338027923003078
  stderr: 0.00824434439162485
- name: gamma_q.all.ratio_5.q_29
  value: 0.8517884682304514
  stderr: 0.008137863652340784
- name: gamma_q.all.ratio_5.q_30
  value: 0.8459923976824826
  stderr: 0.010333072574108695
- name: gamma_q.all.ratio_5.q_31
  value: 0.8295683282831456
  stderr: 0.007790692956617461
- name: gamma_q.all.ratio_5.q_32
  value: 0.8538018655376778
  stderr: 0.007796078759815179
- name: gamma_q.all.ratio_5.q_33
  value: 0.8382238441113309
  stderr: 0.00534707768424142
- name: gamma_q.all.ratio_5.q_34
  value: 0.8348355815686019
  stderr: 0.005814280132547309
- name: gamma_q.all.ratio_5.q_35
  value: 0.8230729653288198
  stderr: 0.009293355837817137
- name: gamma_q.all.ratio_5.q_36
  value: 0.8332368888608833
  stderr: 0.009572202594342693
- name: gamma_q.all.ratio_5.q_37
  value: 0.8276201319916968
  stderr: 0.007512545460213334
- name: gamma_q.all.ratio_5.q_38
  value: 0.8349150790037762
  stderr: 0.010990954750701085
- name: gamma_q.all.ratio_5.q_39
  value: 0.833916241253584
  stderr: 0.00806891699667005
- name: gamma_q.all.ratio_5.q_40
  value: 0.8420206183725758
  stderr: 0.006139805024208458
- name: gamma_q.all.ratio_5.q_41
  value: 0.839169420696896
  stderr: 0.00727435227472065
- name: gamma_q.all.ratio_5.q_42
  value: 0.8335278487480187
  stderr: 0.009186655838525633
- name: gamma_q.all.ratio_5.q_43
  value: 0.8381962437397513
  stderr: 0.011392558347923338
- name: gamma_q.all.ratio_5.q_44
  value: 0.8267559865909591
  stderr: 0.007480511465097566
- name: gamma_q.all.ratio_5.q_45
  value: 0.8334771973278026
  stderr: 0.011102567691047562
- name: gamma_q.all.ratio_5.q_46
  value: 0.8374921168956513
  stderr: 0.0072379343747710975
- name: gamma_q.all.ratio_5.q_47
  value: 0.8374784285656455
  stderr: 0.009250530373861273
- name: gamma_q.all.ratio_5.q_48
  value: 0.8328666559008392
  stderr: 0.006924231193913995
- name: gamma_q.all.ratio_5.q_49
  value: 0.8347634463663312
  stderr: 0.010248387037985132
- name: gamma_q.all.ratio_5.q_50
  value: 0.8294528949343812
  stderr: 0.011383795156593124
- name: gamma_q.all.ratio_5.q_51
  value: 0.8187180199149097
  stderr: 0.012065137760224734
- name: gamma_q.all.ratio_5.q_52
  value: 0.8292359616491833
  stderr: 0.01081352662289271
- name: gamma_q.all.ratio_5.q_53
  value: 0.8365679947581757
  stderr: 0.007508847292201111
- name: gamma_q.all.ratio_5.q_54
  value: 0.83567357386812
  stderr: 0.010589297539294483
- name: gamma_q.all.ratio_5.q_55
  value: 0.8211919410745364
  stderr: 0.008933094143445798
- name: gamma_q.all.ratio_5.q_56
  value: 0.8272700319455725
  stderr: 0.012497184924352362
- name: gamma_q.all.ratio_5.q_57
  value: 0.8475680106948182
  stderr: 0.00968135962582157
- name: gamma_q.all.ratio_5.q_58
  value: 0.8345088179220043
  stderr: 0.011309257120562865
- name: gamma_q.all.ratio_5.q_59
  value: 0.8545036524196107
  stderr: 0.011082707249353228
- name: gamma_q.all.ratio_5.q_60
  value: 0.8405107378765158
  stderr: 0.002067241613550069
- name: gamma_q.wall_to_wall.ratio_5.q_0
  value: 0.19029139500194373
  stderr: 0.0014443031412797814
- name: gamma_q.wall_to_wall.ratio_5.q_1
  value: 0.2818954772149383
  stderr: 0.0028990607110610843
- name: gamma_q.wall_to_wall.ratio_5.q_2
  value: 0.4034766819346735
  stderr: 0.003634983721977363
- name: gamma_q.wall_to_wall.ratio_5.q_3
  value: 0.5270649653976323
  stderr: 0.006109281048732813
- name: gamma_q.wall_to_wall.ratio_5.q_4
  value: 0.6381638848004377
  stderr: 0.007444550744532195
- name: gamma_q.wall_to_wall.ratio_5.q_5
  value: 0.698838680920878
  stderr: 0.01107156162330022
- name: gamma_q.wall_to_wall.ratio_5.q_6
  value: 0.742012050149102
  stderr: 0.008748944106830098
- name: gamma_q.wall_to_wall.ratio_5.q_7
  value: 0.763803672692538
  stderr: 0.012133371932857122
- name: gamma_q.wall_to_wall.ratio_5.q_8
  value: 0.7989740514984727
  stderr: 0.010687378663212541
- name: gamma_q.wall_to_wall.ratio_5.q_9
  value: 0.7964958007958742
  stderr: 0.007413026282034002
- name: gamma_q.wall_to_wall.ratio_5.q_10
  value: 0.7943338851211932
  stderr: 0.009781506280388142
- name: gamma_q.wall_to_wall.ratio_5.q_11
  value: 0.8116476949780457
  stderr: 0.01293210371361813
- name: gamma_q.wall_to_wall.ratio_5.q_12
  value: 0.8104182535145722
  stderr: 0.015423397280748874
- name: gamma_q.wall_to_wall.ratio_5.q_13
  value: 0.8008095158767266
  stderr: 0.012355735128500155
- name: gamma_q.wall_to_wall.ratio_5.q_14
  value: 0.8114412009660544
  stderr: 0.008871385941000632
- name: gamma_q.wall_to_wall.ratio_5.q_15
  value: 0.8209190437750509
  stderr: 0.00894821462059828
- name: gamma_q.wall_to_wall.ratio_5.q_16
  value: 0.8119004532199504
  stderr: 0.009337933004022986
- name: gamma_q.wall_to_wall.ratio_5.q_17
  value: 0.8064641288199189
  stderr: 0.007996605384726749
- name: gamma_q.wall_to_wall.ratio_5.q_18
  value: 0.8184355440156483
  stderr: 0.016947556406867816
- name: gamma_q.wall_to_wall.ratio_5.q_19
  value: 0.8092692237259034
  stderr: 0.009071635587866889
- name: gamma_q.wall_to_wall.ratio_5.q_20
  value: 0.8046839331126733
  stderr: 0.012600656132809133
- name: gamma_q.wall_to_wall.ratio_5.q_21
  value: 0.8081095907688718
  stderr: 0.011311476372963477
- name: gamma_q.wall_to_wall.ratio_5.q_22
  value: 0.8244379363066301
  stderr: 0.010646341612085981
- name: gamma_q.wall_to_wall.ratio_5.q_23
  value: 0.833390038790075
  stderr: 0.015845739022490788
- name: gamma_q.wall_to_wall.ratio_5.q_24
  value: 0.8213360496695888
  stderr: 0.011167528938027345
- name: gamma_q.wall_to_wall.ratio_5.q_25
  value: 0.8375342266857151
  stderr: 0.009055692640297751
- name: gamma_q.wall_to_wall.ratio_5.q_26
  value: 0.8299132249190242
  stderr: 0.011042455681910378
- name: gamma_q.wall_to_wall.ratio_5.q_27
  value: 0.8556785815328538
  stderr: 0.00936617435505457
- name: gamma_q.wall_to_wall.ratio_5.q_28
  value: 0.8301522536278617
  stderr: 0.012402421746682525
- name: gamma_q.wall_to_wall.ratio_5.q_29
  value: 0.835381151114742
  stderr: 0.007259239499994996
- name: gamma_q.wall_to_wall.ratio_5.q_30
  value: 0.8295636222030167
  stderr: 0.01694903056579467
- name: gamma_q.wall_to_wall.ratio_5.q_31
  value: 0.8304788943725973
  stderr: 0.010784711000178823
- name: gamma_q.wall_to_wall.ratio_5.q_32
  value: 0.8384119197956265
  stderr: 0.01357354256040806
- name: gamma_q.wall_to_wall.ratio_5.q_33
  value: 0.8308687490211304
  stderr: 0.012140814290179104
- name: gamma_q.wall_to_wall.ratio_5.q_34
  value: 0.8182181069535616
  stderr: 0.010919703763539686
- name: gamma_q.wall_to_wall.ratio_5.q_35
  value: 0.8154712823404158
  stderr: 0.012352043851349971
- name: gamma_q.wall_to_wall.ratio_5.q_36
  value: 0.8322275563376271
  stderr: 0.014031640391118889
- name: gamma_q.wall_to_wall.ratio_5.q_37
  value: 0.8260169350744853
  stderr: 0.008872624973086043
- name: gamma_q.wall_to_wall.ratio_5.q_38
  value: 0.8261700938291584
  stderr: 0.011127617232978651
- name: gamma_q.wall_to_wall.ratio_5.q_39
  value: 0.8489031459064624
  stderr: 0.010476722937574984
- name: gamma_q.wall_to_wall.ratio_5.q_40
  value: 0.844725119654641
  stderr: 0.01444861829661196
- name: gamma_q.wall_to_wall.ratio_5.q_41
  value: 0.8413451012655376
  stderr: 0.011521375601228548
- name: gamma_q.wall_to_wall.ratio_5.q_42
  value: 0.8394396733658486
  stderr: 0.013128273896294727
- name: gamma_q.wall_to_wall.ratio_5.q_43
  value: 0.8563846726380544
  stderr: 0.010829571496440718
- name: gamma_q.wall_to_wall.ratio_5.q_44
  value: 0.8228940554195608
  stderr: 0.01293253742499855
- name: gamma_q.wall_to_wall.ratio_5.q_45
  value: 0.819039660086739
  stderr: 0.013522223751728632
- name: gamma_q.wall_to_wall.ratio_5.q_46
  value: 0.826275617488649
  stderr: 0.012754333175019285
- name: gamma_q.wall_to_wall.ratio_5.q_47
  value: 0.8372127976213531
  stderr: 0.016536783596666736
- name: gamma_q.wall_to_wall.ratio_5.q_48
  value: 0.8237068255189269
  stderr: 0.013441774512034333
- name: gamma_q.wall_to_wall.ratio_5.q_49
  value: 0.839795517028865
  stderr: 0.010668583605132521
- name: gamma_q.wall_to_wall.ratio_5.q_50
  value: 0.808809726284341
  stderr: 0.018348058146894775
- name: gamma_q.wall_to_wall.ratio_5.q_51
  value: 0.8162225772015882
  stderr: 0.016290882934429197
- name: gamma_q.wall_to_wall.ratio_5.q_52
  value: 0.8384196273641036
  stderr: 0.01728401821301701
- name: gamma_q.wall_to_wall.ratio_5.q_53
  value: 0.843404392518235
  stderr: 0.012885435764136937
- name: gamma_q.wall_to_wall.ratio_5.q_54
  value: 0.8336868912603492
  stderr: 0.015039862490098997
- name: gamma_q.wall_to_wall.ratio_5.q_55
  value: 0.8188486933837215
  stderr: 0.013520961324330411
- name: gamma_q.wall_to_wall.ratio_5.q_56
  value: 0.8528691680917051
  stderr: 0.015708129607148708
- name: gamma_q.wall_to_wall.ratio_5.q_57
  value: 0.8600501590476675
  stderr: 0.010375579160476859
- name: gamma_q.wall_to_wall.ratio_5.q_58
  value: 0.8453401732207978
  stderr: 0.020246814541509475
- name: gamma_q.wall_to_wall.ratio_5.q_59
  value: 0.8504270862567452
  stderr: 0.018079810484904712
- name: gamma_q.wall_to_wall.ratio_5.q_60
  value: 0.8363636400315687
  stderr: 0.0021472363119924773
- name: plateau_energy_a.ratio_25
  value: 4.813102328003232
  stderr: 0.021294314643965796
- name: plateau_energy_b.ratio_25
  value: 6.119893822439684
  stderr: 0.025019799503236375
- name: plateau_gamma.ratio_25
  value: 0.7864682734127074
  stderr: 0.0019485194789870329
  headline: true
- name: plateau_gamma_wall_to_wall.ratio_25
  value: 0.7882000416878933
  stderr: 0.0041380348370814906
  headline: true
- name: wall_to_wall_minus_all.ratio_25
  value: 0.0017911221833961863
  stderr: 0.003330196512778468
  headline: true
- name: gamma_q.all.ratio_25.q_0
  value: 0.046165810961406
  stderr: 0.0002379860148385241
- name: gamma_q.all.ratio_25.q_1
  value: 0.14597055921072238
  stderr: 0.0006639610814452765
- name: gamma_q.all.ratio_25.q_2
  value: 0.2848756182842257
  stderr: 0.0016020729537423208
- name: gamma_q.all.ratio_25.q_3
  value: 0.4383186468288741
  stderr: 0.0032048631287760975
- name: gamma_q.all.ratio_25.q_4
  value: 0.5587532833993114
  stderr: 0.0031687473099189607
- name: gamma_q.all.ratio_25.q_5
  value: 0.6416528350287918
  stderr: 0.0031467224006114713
- name: gamma_q.all.ratio_25.q_6
  value: 0.6857318913280506
  stderr: 0.004855028626398981
- name: gamma_q.all.ratio_25.q_7
  value: 0.7259992075519768
  stderr: 0.004602942482979773
- name: gamma_q.all.ratio_25.q_8
  value: 0.7346600072687721
  stderr: 0.005709228242492542
- name: gamma_q.all.ratio_25.q_9
  value: 0.7537228387700566
  stderr: 0.00620877517020744
- name: gamma_q.all.ratio_25.q_10
  value: 0.752023114670405
  stderr: 0.005963057098521369
- name: gamma_q.all.ratio_25.q_11
  value: 0.7524263720530653
  stderr: 0.005654054002984445
- name: gamma_q.all.ratio_25.q_12
  value: 0.767577808060682
  stderr: 0.006087208631437007
- name: gamma_q.all.ratio_25.q_13
  value: 0.7650194239666446
  stderr: 0.004742809872934675
- name: gamma_q.all.ratio_25.q_14
  value: 0.7735036151301725
  stderr: 0.007377087513916212
- name: gamma_q.all.ratio_25.q_15
  value: 0.7812669010266925
  stderr: 0.007498447286896042
- name: gamma_q.all.ratio_25.q_16
  value: 0.7697033714619986
  stderr: 0.0060305927982830555
- name: gamma_q.all.ratio_25.q_17
  value: 0.7781504568834928
  stderr: 0.006098041728802629
- name: gamma_q.all.ratio_25.q_18
  value: 0.774794817122664
  stderr: 0.0043508122531936335
- name: gamma_q.all.ratio_25.q_19
  value: 0.7791793693033605
  stderr: 0.005880376226621128
- name: gamma_q.all.ratio_25.q_20
  value: 0.7913035455458632
  stderr: 0.00697697110164921
- name: gamma_q.all.ratio_25.q_21
  value: 0.7853346276495081
  stderr: 0.006660693809660061
- name: gamma_q.all.ratio_25.q_22
  value: 0.7904941915789877
  stderr: 0.007458626053814931
- name: gamma_q.all.ratio_25.q_23
  value: 0.785331428264068
  stderr: 0.006589367408637853
- name: gamma_q.all.ratio_25.q_24
  value: 0.7837834989971185
  stderr: 0.008351105692796538
- name: gamma_q.all.ratio_25.q_25
  value: 0.7903313950180921
  stderr: 0.006531638548262642
- name: gamma_q.all.ratio_25.q_26
  value: 0.7752018403163117
  stderr: 0.009601817848808779
- name: gamma_q.all.ratio_25.q_27
  value: 0.7867218720848849
  stderr: 0.009538759232667721
- name: gamma_q.all.ratio_25.q_28
  value: 0.7823776864617543
  stderr: 0.00812585325763686
- name: gamma_q.all.ratio_25.q_29
  value: 0.7917289340634583
  stderr: 0.008428037989480795
- name: gamma_q.all.ratio_25.q_30
  value: 0.7822702375052957
  stderr: 0.00621589492275675
- name: gamma_q.all.ratio_25.q_31
  value: 0.7994063481498899
  stderr: 0.009267572686455379
- name: gamma_q.all.ratio_25.q_32
  value: 0.7944137945667663
  stderr: 0.008695722839497537
- name: gamma_q.all.ratio_25.q_33
  value: 0.7942330829142886
  stderr: 0.011350225879682338
- name: gamma_q.all.ratio_25.q_34
  value: 0.7905752215554196
  stderr: 0.009834945827561597
- name: gamma_q.all.ratio_25.q_35
  value: 0.7821286510544891
  stderr: 0.007924471023837998
- name: gamma_q.all.ratio_25.q_36
  value: 0.7890049307984602
  stderr: 0.008651454319395081
- name: gamma_q.all.ratio_25.q_37
  value: 0.7785767100517005
  stderr: 0.007800379670041668
- name: gamma_q.all.ratio_25.q_38
  value: 0.778677545777954
  stderr: 0.00816069029614787
- name: gamma_q.all.ratio_25.q_39
  value: 0.7740456354486214
  stderr: 0.011026427575129063
- name: gamma_q.all.ratio_25.q_40
  value: 0.7869696516256397
  stderr: 0.010703869864265997
- name: gamma_q.all.ratio_25.q_41
  value: 0.7966305271963063
  stderr: 0.014740561647634353
- name: gamma_q.all.ratio_25.q_42
  value: 0.8084338116896612
  stderr: 0.012108326291176436
- name: gamma_q.all.ratio_25.q_43
  value: 0.7804921153028134
  stderr: 0.011062683092453122
- name: gamma_q.all.ratio_25.q_44
  value: 0.8000546963485542
  stderr: 0.00905503655790661
- name: gamma_q.all.ratio_25.q_45
  value: 0.7875211348989297
  stderr: 0.01000986085338321
- name: gamma_q.all.ratio_25.q_46
  value: 0.7942539632029152
  stderr: 0.009206561398883416
- name: gamma_q.all.ratio_25.q_47
  value: 0.7914661627316267
  stderr: 0.0115072472638373
- name: gamma_q.all.ratio_25.q_48
  value: 0.7924933808544401
  stderr: 0.010506530136696427
- name: gamma_q.all.ratio_25.q_49
  value: 0.8036990641066798
  stderr: 0.007128643823340452
- name: gamma_q.all.ratio_25.q_50
  value: 0.8106102013575402
  stderr: 0.01125747196429628
- name: gamma_q.all.ratio_25.q_51
  value: 0.8047947820524062
  stderr: 0.012487080822597914
- name: gamma_q.all.ratio_25.q_52
  value: 0.7863456716368016
  stderr: 0.012388200917175846
- name: gamma_q.all.ratio_25.q_53
  value: 0.7620832856328964
  stderr: 0.01101018558396583
- name: gamma_q.all.ratio_25.q_54
  value: 0.7865756139282912
  stderr: 0.010135782481210116
- name: gamma_q.all.ratio_25.q_55
  value: 0.785610113197619
  stderr: 0.008956001602802346
- name: gamma_q.all.ratio_25.q_56
  value: 0.792941517509671
  stderr: 0.012985018417719277
- name: gamma_q.all.ratio_25.q_57
  value: 0.8008366875222502
  stderr: 0.007971500481427841
- name: gamma_q.all.ratio_25.q_58
  value: 0.7777576475997637
  stderr: 0.016643693766761895
- name: gamma_q.all.ratio_25.q_59
  value: 0.7986814542449847
  stderr: 0.013921606586659264
- name: gamma_q.all.ratio_25.q_60
  value: 0.7922278362607353
  stderr: 0.00226812332221907
- name: gamma_q.wall_to_wall.ratio_25.q_0
  value: 0.046845883103326574
  stderr: 0.0005426800716298776
- name: gamma_q.wall_to_wall.ratio_25.q_1
  value: 0.1304582134546428
  stderr: 0.0017363078169209782
- name: gamma_q.wall_to_wall.ratio_25.q_2
  value: 0.25306803270750705
  stderr: 0.004263096473763449
- name: gamma_q.wall_to_wall.ratio_25.q_3
  value: 0.40679669849025973
  stderr: 0.008724039790330282
- name: gamma_q.wall_to_wall.ratio_25.q_4
  value: 0.5207346553003385
  stderr: 0.006306743833849518
- name: gamma_q.wall_to_wall.ratio_25.q_5
  value: 0.6112362882212351
  stderr: 0.006877056270508483
- name: gamma_q.wall_to_wall.ratio_25.q_6
  value: 0.6496330978645576
  stderr: 0.007370472525332132
- name: gamma_q.wall_to_wall.ratio_25.q_7
  value: 0.7221154628441725
  stderr: 0.008407224317105546
- name: gamma_q.wall_to_wall.ratio_25.q_8
  value: 0.7242779798228027
  stderr: 0.00844076319188879
- name: gamma_q.wall_to_wall.ratio_25.q_9
  value: 0.7503685940399991
  stderr: 0.010301247141240122
- name: gamma_q.wall_to_wall.ratio_25.q_10
  value: 0.7427044059150569
  stderr: 0.010465559898362942
- name: gamma_q.wall_to_wall.ratio_25.q_11
  value: 0.7436543021800063
  stderr: 0.009934991542694055
- name: gamma_q.wall_to_wall.ratio_25.q_12
  value: 0.7690833308941318
  stderr: 0.012293878377940978
- name: gamma_q.wall_to_wall.ratio_25.q_13
  value: 0.759802519225535
  stderr: 0.007162444644210809
- name: gamma_q.wall_to_wall.ratio_25.q_14
  value: 0.7610743865212746
  stderr: 0.014470573520236181
- name: gamma_q.wall_to_wall.ratio_25.q_15
  value: 0.770549942990122
  stderr: 0.008466094088370088
- name: gamma_q.wall_to_wall.ratio_25.q_16
  value: 0.7492566289179284
  stderr: 0.009960224126482165
- name: gamma_q.wall_to_wall.ratio_25.q_17
  value: 0.7642091323058137
  stderr: 0.009929572789789117
- name: gamma_q.wall_to_wall.ratio_25.q_18
  value: 0.7671221634943742
  stderr: 0.007948929434874578
- name: gamma_q.wall_to_wall.ratio_25.q_19
  value: 0.7833925413710661
  stderr: 0.007833306296056598
- name: gamma_q.wall_to_wall.ratio_25.q_20
  value: 0.790653932999806
  stderr: 0.012336442928560898
- name: gamma_q.wall_to_wall.ratio_25.q_21
  value: 0.7771889690824023
  stderr: 0.012058862415514371
- name: gamma_q.wall_to_wall.ratio_25.q_22
  value: 0.7869253677794731
  stderr: 0.012851320832492408
- name: gamma_q.wall_to_wall.ratio_25.q_23
  value: 0.8067679161007126
  stderr: 0.012918657233772031
- name: gamma_q.wall_to_wall.ratio_25.q_24
  value: 0.787705410435589
  stderr: 0.011519710519361638
- name: gamma_q.wall_to_wall.ratio_25.q_25
  value: 0.7883141257966004
  stderr: 0.009438259851871236
- name: gamma_q.wall_to_wall.ratio_25.q_26
  value: 0.7755979073345105
  stderr: 0.01321698666059645
- name: gamma_q.wall_to_wall.ratio_25.q_27
  value: 0.7828168227353381
  stderr: 0.014221154471424663
- name: gamma_q.wall_to_wall.ratio_25.q_28
  value: 0.7809208433757819
  stderr: 0.010280546568402604
- name: gamma_q.wall_to_wall.ratio_25.q_29
  value: 0.7901385630200621
  stderr: 0.015341496944325456
- name: gamma_q.wall_to_wall.ratio_25.q_30
  value: 0.7952176210664155
  stderr: 0.01280593908307848
- name: gamma_q.wall_to_wall.ratio_25.q_31
  value: 0.8006968390757346
  stderr: 0.01231593300358666
- name: gamma_q.wall_to_wall.ratio_25.q_32
  value: 0.7967705299653233
  stderr: 0.015943293721773485
- name: gamma_q.wall_to_wall.ratio_25.q_33
  value: 0.7926051370090546
  stderr: 0.01730967592700715
- name: gamma_q.wall_to_wall.ratio_25.q_34
  value: 0.7933120627284072
  stderr: 0.01512116246544568
- name: gamma_q.wall_to_wall.ratio_25.q_35
  value: 0.8085614710436951
  stderr: 0.013453872438939845
- name: gamma_q.wall_to_wall.ratio_25.q_36
  value: 0.7831812836088542
  stderr: 0.010525039395327177
- name: gamma_q.wall_to_wall.ratio_25.q_37
  value: 0.7663227506957143
  stderr: 0.015581116609360115
- name: gamma_q.wall_to_wall.ratio_25.q_38
  value: 0.7730077617031347
  stderr: 0.0104080873808022
- name: gamma_q.wall_to_wall.ratio_25.q_39
  value: 0.7777922803052362
  stderr: 0.011921283388334859
- name: gamma_q.wall_to_wall.ratio_25.q_40
  value: 0.7951054242697291
  stderr: 0.017603390665382093
- name: gamma_q.wall_to_wall.ratio_25.q_41
  value: 0.7997943000250712
  stderr: 0.01366888339514568
- name: gamma_q.wall_to_wall.ratio_25.q_42
  value: 0.8018480385953105
  stderr: 0.017899388764337235
- name: gamma_q.wall_to_wall.ratio_25.q_43
  value: 0.7880841138615061
  stderr: 0.013267400136987028
- name: gamma_q.wall_to_wall.ratio_25.q_44
  value: 0.7881519526285524
  stderr: 0.01410722828911951
- name: gamma_q.wall_to_wall.ratio_25.q_45
  value: 0.7755772256820079
  stderr: 0.01627912345793119
- name: gamma_q.wall_to_wall.ratio_25.q_46
  value: 0.7794082813165396
  stderr: 0.01617965619020176
- name: gamma_q.wall_to_wall.ratio_25.q_47
  value: 0.8154504909940031
  stderr: 0.013911191696442152
- name: gamma_q.wall_to_wall.ratio_25.q_48
  value: 0.7971296391110069
  stderr: 0.01690161270743383
- name: gamma_q.wall_to_wall.ratio_25.q_49
  value: 0.807977100639332
  stderr: 0.017877387978304998
- name: gamma_q.wall_to_wall.ratio_25.q_50
  value: 0.8125889280353565
  stderr: 0.017596383979334825
- name: gamma_q.wall_to_wall.ratio_25.q_51
  value: 0.7977798692371314
  stderr: 0.02224862047042006
- name: gamma_q.wall_to_wall.ratio_25.q_52
  value: 0.8171983142292656
  stderr: 0.01482826368394355
- name: gamma_q.wall_to_wall.ratio_25.q_53
  value: 0.7764804227082609
  stderr: 0.015046863408467972
- name: gamma_q.wall_to_wall.ratio_25.q_54
  value: 0.7701873872149982
  stderr: 0.011928206444203358
- name: gamma_q.wall_to_wall.ratio_25.q_55
  value: 0.7943665209331394
  stderr: 0.019911620374391956
- name: gamma_q.wall_to_wall.ratio_25.q_56
  value: 0.7691453718180031
  stderr: 0.014247988840443614
- name: gamma_q.wall_to_wall.ratio_25.q_57
  value: 0.8012292247624833
  stderr: 0.015162054530022902
- name: gamma_q.wall_to_wall.ratio_25.q_58
  value: 0.7774849118794163
  stderr: 0.015302811134577697
- name: gamma_q.wall_to_wall.ratio_25.q_59
  value: 0.7888077263375212
  stderr: 0.015383044814962098
- name: gamma_q.wall_to_wall.ratio_25.q_60
  value: 0.7894794453116152
  stderr: 0.0038346011256933654
- name: mean_l.ratio_5.q_0_3
  value: 3.0533004689604333
  stderr: 0.007116900968989024
- name: mean_l.ratio_5.q_3_10
  value: 7.436078455318718
  stderr: 0.010792827581149007
- name: mean_l.ratio_5.q_10_20
  value: 11.163347324389692
  stderr: 0.012894624120825366
- name: mean_l.ratio_5.q_20_40
  value: 14.060782468970253
  stderr: 0.021886457767793844
- name: mean_l.ratio_5.q_40_100000
  value: 15.777331287763195
  stderr: 0.01575327017649611
