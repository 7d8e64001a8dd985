target: fig1
quality: paper
seed: 2007103201
seeds: PCG64Mcg seeded with SplitMix64(base, case, point, replica); one stream per replica
code_version: 0.1.0+303a1bf719bb-dirty.src-192ba05c347a7069
replicas: 16
statistics:
- name: bulk_gamma.gaussian.ratio_1
  value: 0.909797288166385
  stderr: 0.0014321028093596635
  headline: true
- name: wall_gamma.gaussian.ratio_1
  value: 0.9330785737044288
  stderr: 0.004308236270234769
  headline: true
- name: wall_density_ratio.gaussian.ratio_1
  value: 1.3331535631202824
  stderr: 0.0085623218402677
- name: centre_density_ratio.gaussian.ratio_1
  value: 0.866211413656466
  stderr: 0.0034793985976062695
  headline: true
- name: bulk_gamma.gaussian.ratio_5
  value: 0.8209693973191293
  stderr: 0.001487520895415603
  headline: true
- name: wall_gamma.gaussian.ratio_5
  value: 0.337757374335234
  stderr: 0.001027592768654103
  headline: true
- name: wall_density_ratio.gaussian.ratio_5
  value: 2.1961208785625503
  stderr: 0.008427731239563715
- name: centre_density_ratio.gaussian.ratio_5
  value: 0.8101364448408127
  stderr: 0.005362975298554331
  headline: true
- name: bulk_gamma.gaussian.ratio_25
  value: 0.7588919964276408
  stderr: 0.0011976148420676728
  headline: true
- name: wall_gamma.gaussian.ratio_25
  value: 0.13577302513111655
  stderr: 0.0005123476659893872
  headline: true
- name: wall_density_ratio.gaussian.ratio_25
  value: 3.41584368164937
  stderr: 0.01860336265465592
- name: centre_density_ratio.gaussian.ratio_25
  value: 0.7436528192998686
  stderr: 0.00533143200742959
  headline: true
- name: bulk_gamma_spread.gaussian.ratio_5_minus_ratio_1
  value: -0.08882789084725573
  stderr: 0.0020648575909427455
- name: bulk_gamma_spread.gaussian.ratio_25_minus_ratio_5
  value: -0.0620774008914885
  stderr: 0.0019097119479750903
- name: gamma_z.gaussian.ratio_1.bin_0
  value: 0.9341733023475232
  stderr: 0.006403767776789205
- name: density_ratio_z.gaussian.ratio_1.bin_0
  value: 1.3031255486080233
  stderr: 0.014326721727725745
- name: gamma_z.gaussian.ratio_1.bin_1
  value: 0.9313500861401482
  stderr: 0.003137725600472051
- name: density_ratio_z.gaussian.ratio_1.bin_1
  value: 1.2633720075019426
  stderr: 0.013028641109714415
- name: gamma_z.gaussian.ratio_1.bin_2
  value: 0.9327167085975214
  stderr: 0.0039931999568949455
- name: density_ratio_z.gaussian.ratio_1.bin_2
  value: 1.2058364412438927
  stderr: 0.01028356772026131
- name: gamma_z.gaussian.ratio_1.bin_3
  value: 0.9254511490362132
  stderr: 0.0034060297989781637
- name: density_ratio_z.gaussian.ratio_1.bin_3
  value: 1.1562782187863356
  stderr: 0.009312978415047357
- name: gamma_z.gaussian.ratio_1.bin_4
  value: 0.9263282900120395
  stderr: 0.003327457848013117
- name: density_ratio_z.gaussian.ratio_1.bin_4
  value: 1.1060982259403886
  stderr: 0.007842970241332112
- name: gamma_z.gaussian.ratio_1.bin_5
  value: 0.9265586885906125
  stderr: 0.0035239590003204833
- name: density_ratio_z.gaussian.ratio_1.bin_5
  value: 1.0666709917956552
  stderr: 0.005690288743237306
- name: gamma_z.gaussian.ratio_1.bin_6
  value: 0.9239815602814843
  stderr: 0.003337161645485733
- name: density_ratio_z.gaussian.ratio_1.bin_6
  value: 1.0254066961878978
  stderr: 0.00583172628000747
- name: gamma_z.gaussian.ratio_1.bin_7
  value: 0.9231679870571298
  stderr: 0.002813758511006726
- name: density_ratio_z.gaussian.ratio_1.bin_7
  value: 0.9955778338475632
  stderr: 0.004220624870318674
- name: gamma_z.gaussian.ratio_1.bin_8
  value: 0.9223478031868763
  stderr: 0.0034346870899197397
- name: density_ratio_z.gaussian.ratio_1.bin_8
  value: 0.9644920649845388
  stderr: 0.0054851302358555456
- name: gamma_z.gaussian.ratio_1.bin_9
  value: 0.9203919561671869
  stderr: 0.0032853890860980567
- name: density_ratio_z.gaussian.ratio_1.bin_9
  value: 0.9382418192117858
  stderr: 0.006018373388796347
- name: gamma_z.gaussian.ratio_1.bin_10
  value: 0.911656512121545
  stderr: 0.002925412756523418
- name: density_ratio_z.gaussian.ratio_1.bin_10
  value: 0.9156431399432458
  stderr: 0.005728244677306219
- name: gamma_z.gaussian.ratio_1.bin_11
  value: 0.9070352734154442
  stderr: 0.0024624219393729148
- name: density_ratio_z.gaussian.ratio_1.bin_11
  value: 0.896798227314715
  stderr: 0.006277245197862317
- name: gamma_z.gaussian.ratio_1.bin_12
  value: 0.904138992445425
  stderr: 0.002833442283727649
- name: density_ratio_z.gaussian.ratio_1.bin_12
  value: 0.8831747350277745
  stderr: 0.005677163223455856
- name: gamma_z.gaussian.ratio_1.bin_13
  value: 0.9006027035121541
  stderr: 0.003343176832975079
- name: density_ratio_z.gaussian.ratio_1.bin_13
  value: 0.876012083175631
  stderr: 0.003858349279396536
- name: gamma_z.gaussian.ratio_1.bin_14
  value: 0.8992412116744471
  stderr: 0.003106557788339919
- name: density_ratio_z.gaussian.ratio_1.bin_14
  value: 0.8672447407016268
  stderr: 0.004421585639755148
- name: gamma_z.gaussian.ratio_1.bin_15
  value: 0.8980970988131347
  stderr: 0.002809485651222946
- name: density_ratio_z.gaussian.ratio_1.bin_15
  value: 0.8658466353567751
  stderr: 0.004395371009681736
- name: gamma_z.gaussian.ratio_1.bin_16
  value: 0.8970633035687884
  stderr: 0.002285218918530751
- name: density_ratio_z.gaussian.ratio_1.bin_16
  value: 0.8665771671905983
  stderr: 0.003422185784612861
- name: gamma_z.gaussian.ratio_1.bin_17
  value: 0.9014467596039888
  stderr: 0.00286678309851702
- name: density_ratio_z.gaussian.ratio_1.bin_17
  value: 0.8649792754970758
  stderr: 0.0034625384507590844
- name: gamma_z.gaussian.ratio_1.bin_18
  value: 0.9041185887254789
  stderr: 0.002138567634247486
- name: density_ratio_z.gaussian.ratio_1.bin_18
  value: 0.8725935075156073
  stderr: 0.004475058051444463
- name: gamma_z.gaussian.ratio_1.bin_19
  value: 0.9046272713756754
  stderr: 0.003963450737698626
- name: density_ratio_z.gaussian.ratio_1.bin_19
  value: 0.8876869886372889
  stderr: 0.005225797208377801
- name: gamma_z.gaussian.ratio_1.bin_20
  value: 0.9056496101162447
  stderr: 0.003669082934193861
- name: density_ratio_z.gaussian.ratio_1.bin_20
  value: 0.9038892916651392
  stderr: 0.004943402974496075
- name: gamma_z.gaussian.ratio_1.bin_21
  value: 0.9115900986815348
  stderr: 0.004061510763438615
- name: density_ratio_z.gaussian.ratio_1.bin_21
  value: 0.919657196527857
  stderr: 0.005008674863924965
- name: gamma_z.gaussian.ratio_1.bin_22
  value: 0.9184714021957869
  stderr: 0.004262138539331174
- name: density_ratio_z.gaussian.ratio_1.bin_22
  value: 0.9441978303718099
  stderr: 0.005000802047343681
- name: gamma_z.gaussian.ratio_1.bin_23
  value: 0.9167254599174043
  stderr: 0.003861123227923279
- name: density_ratio_z.gaussian.ratio_1.bin_23
  value: 0.9779400034424848
  stderr: 0.005706533884379791
- name: gamma_z.gaussian.ratio_1.bin_24
  value: 0.9272623312827417
  stderr: 0.0037213408507079707
- name: density_ratio_z.gaussian.ratio_1.bin_24
  value: 1.013426061159234
  stderr: 0.0057972758318209265
- name: gamma_z.gaussian.ratio_1.bin_25
  value: 0.9257715450437605
  stderr: 0.003010849188816941
- name: density_ratio_z.gaussian.ratio_1.bin_25
  value: 1.054670907762735
  stderr: 0.004906658425338975
- name: gamma_z.gaussian.ratio_1.bin_26
  value: 0.9320858797298763
  stderr: 0.0032851616379575036
- name: density_ratio_z.gaussian.ratio_1.bin_26
  value: 1.0965189465129794
  stderr: 0.008892834060980865
- name: gamma_z.gaussian.ratio_1.bin_27
  value: 0.9264325037533243
  stderr: 0.0025594656477494955
- name: density_ratio_z.gaussian.ratio_1.bin_27
  value: 1.1569987632961858
  stderr: 0.008812787551944222
- name: gamma_z.gaussian.ratio_1.bin_28
  value: 0.9255656064930423
  stderr: 0.00301568433460526
- name: density_ratio_z.gaussian.ratio_1.bin_28
  value: 1.2088900787488481
  stderr: 0.009036569260304455
- name: gamma_z.gaussian.ratio_1.bin_29
  value: 0.9268358046390883
  stderr: 0.0029083739828594216
- name: density_ratio_z.gaussian.ratio_1.bin_29
  value: 1.251299818917918
  stderr: 0.009270624025735344
- name: gamma_z.gaussian.ratio_1.bin_30
  value: 0.9243663127926405
  stderr: 0.004148201884869131
- name: density_ratio_z.gaussian.ratio_1.bin_30
  value: 1.3202608457854508
  stderr: 0.010807168316578773
- name: gamma_z.gaussian.ratio_1.bin_31
  value: 0.9316272969307078
  stderr: 0.00522257170742938
- name: density_ratio_z.gaussian.ratio_1.bin_31
  value: 1.3642108077441828
  stderr: 0.017123680194186284
- name: gamma_z.gaussian.ratio_5.bin_0
  value: 0.33630728264466736
  stderr: 0.002122706258692025
- name: density_ratio_z.gaussian.ratio_5.bin_0
  value: 2.1955945959925782
  stderr: 0.01966648405909037
- name: gamma_z.gaussian.ratio_5.bin_1
  value: 0.46081942113863344
  stderr: 0.0022002624267766697
- name: density_ratio_z.gaussian.ratio_5.bin_1
  value: 1.6317050054727313
  stderr: 0.012405834793163213
- name: gamma_z.gaussian.ratio_5.bin_2
  value: 0.5617697885969893
  stderr: 0.0023501570211661394
- name: density_ratio_z.gaussian.ratio_5.bin_2
  value: 1.3425946472555383
  stderr: 0.009223498643200248
- name: gamma_z.gaussian.ratio_5.bin_3
  value: 0.6322534976116732
  stderr: 0.001746510758305811
- name: density_ratio_z.gaussian.ratio_5.bin_3
  value: 1.2009603865084906
  stderr: 0.007637106877994842
- name: gamma_z.gaussian.ratio_5.bin_4
  value: 0.6790633030654483
  stderr: 0.0028748588660990567
- name: density_ratio_z.gaussian.ratio_5.bin_4
  value: 1.1158165566635838
  stderr: 0.009221644502262465
- name: gamma_z.gaussian.ratio_5.bin_5
  value: 0.7163021012806503
  stderr: 0.0026413322743153275
- name: density_ratio_z.gaussian.ratio_5.bin_5
  value: 1.0454740786714014
  stderr: 0.007812584588005983
- name: gamma_z.gaussian.ratio_5.bin_6
  value: 0.746406042323883
  stderr: 0.003686182688728815
- name: density_ratio_z.gaussian.ratio_5.bin_6
  value: 0.9974696206825201
  stderr: 0.008623795205782856
- name: gamma_z.gaussian.ratio_5.bin_7
  value: 0.7719580937857956
  stderr: 0.0027179615259205767
- name: density_ratio_z.gaussian.ratio_5.bin_7
  value: 0.949545901413699
  stderr: 0.0072643911911080454
- name: gamma_z.gaussian.ratio_5.bin_8
  value: 0.7929184293408338
  stderr: 0.0029394390543784127
- name: density_ratio_z.gaussian.ratio_5.bin_8
  value: 0.9160962154370442
  stderr: 0.0075423504507589586
- name: gamma_z.gaussian.ratio_5.bin_9
  value: 0.800900914729904
  stderr: 0.0038487458811263375
- name: density_ratio_z.gaussian.ratio_5.bin_9
  value: 0.8899902883004682
  stderr: 0.007331707235175939
- name: gamma_z.gaussian.ratio_5.bin_10
  value: 0.8136272605483456
  stderr: 0.003000979431246342
- name: density_ratio_z.gaussian.ratio_5.bin_10
  value: 0.867532590306873
  stderr: 0.006450330404835656
- name: gamma_z.gaussian.ratio_5.bin_11
  value: 0.8270428160631615
  stderr: 0.0031005511858765373
- name: density_ratio_z.gaussian.ratio_5.bin_11
  value: 0.8489759370641983
  stderr: 0.00415673381461749
- name: gamma_z.gaussian.ratio_5.bin_12
  value: 0.82953054159786
  stderr: 0.00340610967502372
- name: density_ratio_z.gaussian.ratio_5.bin_12
  value: 0.8290422645751929
  stderr: 0.004103113082517319
- name: gamma_z.gaussian.ratio_5.bin_13
  value: 0.8297143256726945
  stderr: 0.0032080191088602467
- name: density_ratio_z.gaussian.ratio_5.bin_13
  value: 0.8265549500288314
  stderr: 0.0037493011175093295
- name: gamma_z.gaussian.ratio_5.bin_14
  value: 0.8348018808877321
  stderr: 0.0032320459688736586
- name: density_ratio_z.gaussian.ratio_5.bin_14
  value: 0.8179338019078973
  stderr: 0.004237090302042775
- name: gamma_z.gaussian.ratio_5.bin_15
  value: 0.83635483721609
  stderr: 0.004037098961805917
- name: density_ratio_z.gaussian.ratio_5.bin_15
  value: 0.8107266665941099
  stderr: 0.0060047061962992905
- name: gamma_z.gaussian.ratio_5.bin_16
  value: 0.8345763826213995
  stderr: 0.003465471098143811
- name: density_ratio_z.gaussian.ratio_5.bin_16
  value: 0.809546040666639
  stderr: 0.0050427122099328675
- name: gamma_z.gaussian.ratio_5.bin_17
  value: 0.8382696316002879
  stderr: 0.003147395131837108
- name: density_ratio_z.gaussian.ratio_5.bin_17
  value: 0.8109524457409517
  stderr: 0.004150456673178423
- name: gamma_z.gaussian.ratio_5.bin_18
  value: 0.8340393616868916
  stderr: 0.002468431754130951
- name: density_ratio_z.gaussian.ratio_5.bin_18
  value: 0.8177817879738276
  stderr: 0.0029971937597262277
- name: gamma_z.gaussian.ratio_5.bin_19
  value: 0.8238127790565399
  stderr: 0.00314993607910154
- name: density_ratio_z.gaussian.ratio_5.bin_19
  value: 0.8319324088947482
  stderr: 0.0047439576964908355
- name: gamma_z.gaussian.ratio_5.bin_20
  value: 0.8228750161871782
  stderr: 0.002370214746765559
- name: density_ratio_z.gaussian.ratio_5.bin_20
  value: 0.8427027610022741
  stderr: 0.004341579630165328
- name: gamma_z.gaussian.ratio_5.bin_21
  value: 0.8113108032629704
  stderr: 0.0033429226354834978
- name: density_ratio_z.gaussian.ratio_5.bin_21
  value: 0.8590213374137688
  stderr: 0.004878396038732769
- name: gamma_z.gaussian.ratio_5.bin_22
  value: 0.7997433390502267
  stderr: 0.0025713575672732633
- name: density_ratio_z.gaussian.ratio_5.bin_22
  value: 0.8891018024849177
  stderr: 0.004593834884136777
- name: gamma_z.gaussian.ratio_5.bin_23
  value: 0.7914037605404873
  stderr: 0.00195227306126303
- name: density_ratio_z.gaussian.ratio_5.bin_23
  value: 0.9049918045870914
  stderr: 0.006078138338788318
- name: gamma_z.gaussian.ratio_5.bin_24
  value: 0.7718233573478417
  stderr: 0.0032544819550000734
- name: density_ratio_z.gaussian.ratio_5.bin_24
  value: 0.9338888301453644
  stderr: 0.0060071179548540615
- name: gamma_z.gaussian.ratio_5.bin_25
  value: 0.7500200391766191
  stderr: 0.0030166316091783944
- name: density_ratio_z.gaussian.ratio_5.bin_25
  value: 0.9741053443534052
  stderr: 0.007080465720761075
- name: gamma_z.gaussian.ratio_5.bin_26
  value: 0.721760093699789
  stderr: 0.0016801349142680864
- name: density_ratio_z.gaussian.ratio_5.bin_26
  value: 1.0295916408449113
  stderr: 0.006630991115105946
- name: gamma_z.gaussian.ratio_5.bin_27
  value: 0.6808126027042205
  stderr: 0.002675901089400525
- name: density_ratio_z.gaussian.ratio_5.bin_27
  value: 1.0997769595115772
  stderr: 0.008515131941653842
- name: gamma_z.gaussian.ratio_5.bin_28
  value: 0.6319378333072851
  stderr: 0.0029737108184249798
- name: density_ratio_z.gaussian.ratio_5.bin_28
  value: 1.1949875363867257
  stderr: 0.010576895735014807
- name: gamma_z.gaussian.ratio_5.bin_29
  value: 0.56611554068922
  stderr: 0.0027460974378404725
- name: density_ratio_z.gaussian.ratio_5.bin_29
  value: 1.3310310312290163
  stderr: 0.011269286452529071
- name: gamma_z.gaussian.ratio_5.bin_30
  value: 0.45913958336720456
  stderr: 0.002243657227645967
- name: density_ratio_z.gaussian.ratio_5.bin_30
  value: 1.62448401157345
  stderr: 0.013662735968477738
- name: gamma_z.gaussian.ratio_5.bin_31
  value: 0.33907541812388625
  stderr: 0.0017920793987569103
- name: density_ratio_z.gaussian.ratio_5.bin_31
  value: 2.1966448463936863
  stderr: 0.022073133455830552
- name: gamma_z.gaussian.ratio_25.bin_0
  value: 0.1367917133649035
  stderr: 0.0011073552481755957
- name: density_ratio_z.gaussian.ratio_25.bin_0
  value: 3.43429424740516
  stderr: 0.032280085176498705
- name: gamma_z.gaussian.ratio_25.bin_1
  value: 0.268446076985503
  stderr: 0.0015750529917954188
- name: density_ratio_z.gaussian.ratio_25.bin_1
  value: 1.7842514146155117
  stderr: 0.014643344572931325
- name: gamma_z.gaussian.ratio_25.bin_2
  value: 0.3956522620751728
  stderr: 0.0019235685074276646
- name: density_ratio_z.gaussian.ratio_25.bin_2
  value: 1.3189400880037712
  stderr: 0.010214868841959737
- name: gamma_z.gaussian.ratio_25.bin_3
  value: 0.4768836254482077
  stderr: 0.0020295763067676
- name: density_ratio_z.gaussian.ratio_25.bin_3
  value: 1.1483413428232454
  stderr: 0.010731270546427063
- name: gamma_z.gaussian.ratio_25.bin_4
  value: 0.5438950698615426
  stderr: 0.001611809735424939
- name: density_ratio_z.gaussian.ratio_25.bin_4
  value: 1.0394922824381414
  stderr: 0.007008727403658855
- name: gamma_z.gaussian.ratio_25.bin_5
  value: 0.6001383647100135
  stderr: 0.0031846062895975204
- name: density_ratio_z.gaussian.ratio_25.bin_5
  value: 0.9621459072832488
  stderr: 0.007511474904018589
- name: gamma_z.gaussian.ratio_25.bin_6
  value: 0.6472144037164939
  stderr: 0.003700872322015265
- name: density_ratio_z.gaussian.ratio_25.bin_6
  value: 0.9017794622026125
  stderr: 0.00699886692062551
- name: gamma_z.gaussian.ratio_25.bin_7
  value: 0.6816140719681445
  stderr: 0.0031620338395596794
- name: density_ratio_z.gaussian.ratio_25.bin_7
  value: 0.8626985032558335
  stderr: 0.0062956173381246115
- name: gamma_z.gaussian.ratio_25.bin_8
  value: 0.7137048213935413
  stderr: 0.0029667813526173784
- name: density_ratio_z.gaussian.ratio_25.bin_8
  value: 0.8317667326887459
  stderr: 0.005663616604593107
- name: gamma_z.gaussian.ratio_25.bin_9
  value: 0.7354277808727009
  stderr: 0.0029185623921536294
- name: density_ratio_z.gaussian.ratio_25.bin_9
  value: 0.8060438905880686
  stderr: 0.005506957842637967
- name: gamma_z.gaussian.ratio_25.bin_10
  value: 0.7526827674423608
  stderr: 0.0019785078347924067
- name: density_ratio_z.gaussian.ratio_25.bin_10
  value: 0.7836564822362069
  stderr: 0.0041234476410469635
- name: gamma_z.gaussian.ratio_25.bin_11
  value: 0.7641676214056796
  stderr: 0.002154158415829306
- name: density_ratio_z.gaussian.ratio_25.bin_11
  value: 0.7686544067613695
  stderr: 0.004249507058154375
- name: gamma_z.gaussian.ratio_25.bin_12
  value: 0.7753926178278449
  stderr: 0.0030549084224899287
- name: density_ratio_z.gaussian.ratio_25.bin_12
  value: 0.7607874974615383
  stderr: 0.004679287305863244
- name: gamma_z.gaussian.ratio_25.bin_13
  value: 0.7783800829211716
  stderr: 0.0029840661170595444
- name: density_ratio_z.gaussian.ratio_25.bin_13
  value: 0.754443934264083
  stderr: 0.005386081514318346
- name: gamma_z.gaussian.ratio_25.bin_14
  value: 0.7855487816400646
  stderr: 0.0035365646224251542
- name: density_ratio_z.gaussian.ratio_25.bin_14
  value: 0.7476360280000444
  stderr: 0.005674436700231165
- name: gamma_z.gaussian.ratio_25.bin_15
  value: 0.7909208477672757
  stderr: 0.0027052166493024927
- name: density_ratio_z.gaussian.ratio_25.bin_15
  value: 0.7431708056901973
  stderr: 0.005512554683976753
- name: gamma_z.gaussian.ratio_25.bin_16
  value: 0.791729919293842
  stderr: 0.0036198366057373092
- name: density_ratio_z.gaussian.ratio_25.bin_16
  value: 0.7441371086424579
  stderr: 0.005373616686000078
- name: gamma_z.gaussian.ratio_25.bin_17
  value: 0.7842416547743043
  stderr: 0.00390539868200182
- name: density_ratio_z.gaussian.ratio_25.bin_17
  value: 0.7511214943819935
  stderr: 0.005301763794760665
- name: gamma_z.gaussian.ratio_25.bin_18
  value: 0.7793968495809243
  stderr: 0.004144145691624656
- name: density_ratio_z.gaussian.ratio_25.bin_18
  value: 0.7562856359712873
  stderr: 0.005917646073164827
- name: gamma_z.gaussian.ratio_25.bin_19
  value: 0.7693938490770952
  stderr: 0.0025779892242535794
- name: density_ratio_z.gaussian.ratio_25.bin_19
  value: 0.7593005430892402
  stderr: 0.004066519285775978
- name: gamma_z.gaussian.ratio_25.bin_20
  value: 0.7605743428330223
  stderr: 0.0026805412424817884
- name: density_ratio_z.gaussian.ratio_25.bin_20
  value: 0.7717883821026517
  stderr: 0.004937587280638662
- name: gamma_z.gaussian.ratio_25.bin_21
  value: 0.7436499155504374
  stderr: 0.002380368624050649
- name: density_ratio_z.gaussian.ratio_25.bin_21
  value: 0.7894809934122383
  stderr: 0.005154377299781819
- name: gamma_z.gaussian.ratio_25.bin_22
  value: 0.7239523322085629
  stderr: 0.0027262083680809446
- name: density_ratio_z.gaussian.ratio_25.bin_22
  value: 0.8095222798855156
  stderr: 0.0049284157636813
- name: gamma_z.gaussian.ratio_25.bin_23
  value: 0.6998510311193817
  stderr: 0.002960018458262361
- name: density_ratio_z.gaussian.ratio_25.bin_23
  value: 0.8371863043338917
  stderr: 0.005452538979520028
- name: gamma_z.gaussian.ratio_25.bin_24
  value: 0.6723746945556839
  stderr: 0.002865839940409702
- name: density_ratio_z.gaussian.ratio_25.bin_24
  value: 0.8660435722178303
  stderr: 0.003825168783064177
- name: gamma_z.gaussian.ratio_25.bin_25
  value: 0.6426629802388338
  stderr: 0.0027480874547922383
- name: density_ratio_z.gaussian.ratio_25.bin_25
  value: 0.9012671200178783
  stderr: 0.004875038746759941
- name: gamma_z.gaussian.ratio_25.bin_26
  value: 0.595316669395792
  stderr: 0.003157850476868895
- name: density_ratio_z.gaussian.ratio_25.bin_26
  value: 0.9575899770570974
  stderr: 0.007557045735111169
- name: gamma_z.gaussian.ratio_25.bin_27
  value: 0.5410217758220975
  stderr: 0.002267191413793317
- name: density_ratio_z.gaussian.ratio_25.bin_27
  value: 1.039183467159749
  stderr: 0.007521738388872078
- name: gamma_z.gaussian.ratio_25.bin_28
  value: 0.4758412000613099
  stderr: 0.002374774871529999
- name: density_ratio_z.gaussian.ratio_25.bin_28
  value: 1.1417851906381609
  stderr: 0.008476420090651242
- name: gamma_z.gaussian.ratio_25.bin_29
  value: 0.3895448942981773
  stderr: 0.0018736263396834422
- name: density_ratio_z.gaussian.ratio_25.bin_29
  value: 1.3263585160962956
  stderr: 0.01249841986836028
- name: gamma_z.gaussian.ratio_25.bin_30
  value: 0.26606290454191406
  stderr: 0.0014726632247354997
- name: density_ratio_z.gaussian.ratio_25.bin_30
  value: 1.7854433118272912
  stderr: 0.017543870514628985
- name: gamma_z.gaussian.ratio_25.bin_31
  value: 0.13480417092692853
  stderr: 0.0006778412473937085
- name: density_ratio_z.gaussian.ratio_25.bin_31
  value: 3.397541573774728
  stderr: 0.03259849618735001
- name: bulk_gamma.maxwell.ratio_1
  value: 0.9228708077650936
  stderr: 0.0022061389248236823
  headline: true
- name: wall_gamma.maxwell.ratio_1
  value: 0.9904052660057361
  stderr: 0.0036381322406646983
  headline: true
- name: wall_density_ratio.maxwell.ratio_1
  value: 1.3242787276421681
  stderr: 0.006230389409069902
- name: centre_density_ratio.maxwell.ratio_1
  value: 0.8630901614042295
  stderr: 0.0043994675896730975
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_1
  value: 0.013073519598708505
  stderr: 0.0026302029222472615
  headline: true
- name: bulk_gamma.maxwell.ratio_5
  value: 0.8211473421959257
  stderr: 0.0017670803567857896
  headline: true
- name: wall_gamma.maxwell.ratio_5
  value: 0.38678175189959246
  stderr: 0.0010840298615134533
  headline: true
- name: wall_density_ratio.maxwell.ratio_5
  value: 2.176858789819763
  stderr: 0.010025478484364763
- name: centre_density_ratio.maxwell.ratio_5
  value: 0.8012242730095033
  stderr: 0.00347970176672595
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_5
  value: 0.0001779448767963432
  stderr: 0.0023098249720782376
  headline: true
- name: bulk_gamma.maxwell.ratio_25
  value: 0.755719500368022
  stderr: 0.0013870807878436247
  headline: true
- name: wall_gamma.maxwell.ratio_25
  value: 0.16089899169314292
  stderr: 0.0003715887794600834
  headline: true
- name: wall_density_ratio.maxwell.ratio_25
  value: 3.4379892650206614
  stderr: 0.011354827334923103
- name: centre_density_ratio.maxwell.ratio_25
  value: 0.7236931019115749
  stderr: 0.003161593975500931
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_25
  value: -0.003172496059618779
  stderr: 0.0018325595275312798
  headline: true
- name: bulk_gamma_spread.maxwell.ratio_5_minus_ratio_1
  value: -0.10172346556916789
  stderr: 0.0028265919307463513
- name: bulk_gamma_spread.maxwell.ratio_25_minus_ratio_5
  value: -0.06542784182790362
  stderr: 0.0022464563426301174
- name: gamma_z.maxwell.ratio_1.bin_0
  value: 0.9876704973795732
  stderr: 0.004672863082363458
- name: density_ratio_z.maxwell.ratio_1.bin_0
  value: 1.3253081776644309
  stderr: 0.015119942137882227
- name: gamma_z.maxwell.ratio_1.bin_1
  value: 0.9917353637809059
  stderr: 0.0031559711025045414
- name: density_ratio_z.maxwell.ratio_1.bin_1
  value: 1.285405466922612
  stderr: 0.014660586992767793
- name: gamma_z.maxwell.ratio_1.bin_2
  value: 0.985869821229094
  stderr: 0.003031456161637127
- name: density_ratio_z.maxwell.ratio_1.bin_2
  value: 1.2401226315160956
  stderr: 0.010126528671015244
- name: gamma_z.maxwell.ratio_1.bin_3
  value: 0.9801688491676966
  stderr: 0.004985163332349275
- name: density_ratio_z.maxwell.ratio_1.bin_3
  value: 1.187420317495634
  stderr: 0.01090367588038292
- name: gamma_z.maxwell.ratio_1.bin_4
  value: 0.9729339987496233
  stderr: 0.004244190415552873
- name: density_ratio_z.maxwell.ratio_1.bin_4
  value: 1.1368756471166797
  stderr: 0.009692612420498983
- name: gamma_z.maxwell.ratio_1.bin_5
  value: 0.9630979743102217
  stderr: 0.0032162181073239707
- name: density_ratio_z.maxwell.ratio_1.bin_5
  value: 1.0968242430113824
  stderr: 0.006622379977837312
- name: gamma_z.maxwell.ratio_1.bin_6
  value: 0.9504822353493222
  stderr: 0.0031441116633003975
- name: density_ratio_z.maxwell.ratio_1.bin_6
  value: 1.0612576842712238
  stderr: 0.00613174313163256
- name: gamma_z.maxwell.ratio_1.bin_7
  value: 0.9475340991429392
  stderr: 0.0036086341726402457
- name: density_ratio_z.maxwell.ratio_1.bin_7
  value: 1.0179191455881718
  stderr: 0.006657185545594713
- name: gamma_z.maxwell.ratio_1.bin_8
  value: 0.9405825251528751
  stderr: 0.0036519970001190503
- name: density_ratio_z.maxwell.ratio_1.bin_8
  value: 0.9825547406441271
  stderr: 0.005161240854846595
- name: gamma_z.maxwell.ratio_1.bin_9
  value: 0.9326975212181342
  stderr: 0.005122343732255795
- name: density_ratio_z.maxwell.ratio_1.bin_9
  value: 0.9567428291006121
  stderr: 0.006546923885737572
- name: gamma_z.maxwell.ratio_1.bin_10
  value: 0.9313709639949674
  stderr: 0.004538066407070726
- name: density_ratio_z.maxwell.ratio_1.bin_10
  value: 0.927751346115073
  stderr: 0.005754947363916895
- name: gamma_z.maxwell.ratio_1.bin_11
  value: 0.9201329505096227
  stderr: 0.003256401468471781
- name: density_ratio_z.maxwell.ratio_1.bin_11
  value: 0.910115969100606
  stderr: 0.00500658582505554
- name: gamma_z.maxwell.ratio_1.bin_12
  value: 0.9171666557535307
  stderr: 0.0035291135541687135
- name: density_ratio_z.maxwell.ratio_1.bin_12
  value: 0.8832979273384526
  stderr: 0.005005153389108856
- name: gamma_z.maxwell.ratio_1.bin_13
  value: 0.9108095256369466
  stderr: 0.005137916070721518
- name: density_ratio_z.maxwell.ratio_1.bin_13
  value: 0.8737033544791469
  stderr: 0.004867849962050272
- name: gamma_z.maxwell.ratio_1.bin_14
  value: 0.9048242478075142
  stderr: 0.004690494569350154
- name: density_ratio_z.maxwell.ratio_1.bin_14
  value: 0.8734385658125527
  stderr: 0.0063528526868758374
- name: gamma_z.maxwell.ratio_1.bin_15
  value: 0.9063244390378189
  stderr: 0.003840005692051838
- name: density_ratio_z.maxwell.ratio_1.bin_15
  value: 0.8644992474425508
  stderr: 0.004838638171480068
- name: gamma_z.maxwell.ratio_1.bin_16
  value: 0.9060942710314713
  stderr: 0.003661636176530563
- name: density_ratio_z.maxwell.ratio_1.bin_16
  value: 0.8616845210247972
  stderr: 0.004774197550330847
- name: gamma_z.maxwell.ratio_1.bin_17
  value: 0.9099326382093083
  stderr: 0.0037436369489255634
- name: density_ratio_z.maxwell.ratio_1.bin_17
  value: 0.8692900925028992
  stderr: 0.004889303757443474
- name: gamma_z.maxwell.ratio_1.bin_18
  value: 0.913309849908883
  stderr: 0.0037257963298824594
- name: density_ratio_z.maxwell.ratio_1.bin_18
  value: 0.8787615101395895
  stderr: 0.006199137804960534
- name: gamma_z.maxwell.ratio_1.bin_19
  value: 0.9159167119349069
  stderr: 0.0032710135678680747
- name: density_ratio_z.maxwell.ratio_1.bin_19
  value: 0.8925580496834992
  stderr: 0.004881960358295976
- name: gamma_z.maxwell.ratio_1.bin_20
  value: 0.9180414701591186
  stderr: 0.004487142050417046
- name: density_ratio_z.maxwell.ratio_1.bin_20
  value: 0.9101545690444571
  stderr: 0.004839743455286498
- name: gamma_z.maxwell.ratio_1.bin_21
  value: 0.9263184684137372
  stderr: 0.004339991390765469
- name: density_ratio_z.maxwell.ratio_1.bin_21
  value: 0.9344304050719697
  stderr: 0.005800320906762097
- name: gamma_z.maxwell.ratio_1.bin_22
  value: 0.9312340374229581
  stderr: 0.003926208812648063
- name: density_ratio_z.maxwell.ratio_1.bin_22
  value: 0.9583428123887284
  stderr: 0.006588427280179727
- name: gamma_z.maxwell.ratio_1.bin_23
  value: 0.9378249870059798
  stderr: 0.0036909752970478243
- name: density_ratio_z.maxwell.ratio_1.bin_23
  value: 0.9928499000127187
  stderr: 0.006261465425140968
- name: gamma_z.maxwell.ratio_1.bin_24
  value: 0.9466290232300404
  stderr: 0.0038180494830577067
- name: density_ratio_z.maxwell.ratio_1.bin_24
  value: 1.022615443493243
  stderr: 0.007021170558214093
- name: gamma_z.maxwell.ratio_1.bin_25
  value: 0.9542319856976762
  stderr: 0.003257532251151897
- name: density_ratio_z.maxwell.ratio_1.bin_25
  value: 1.0563529091756099
  stderr: 0.007481056066330838
- name: gamma_z.maxwell.ratio_1.bin_26
  value: 0.9635828784423242
  stderr: 0.00397464532811096
- name: density_ratio_z.maxwell.ratio_1.bin_26
  value: 1.092295766138372
  stderr: 0.007447851241951357
- name: gamma_z.maxwell.ratio_1.bin_27
  value: 0.9702823236703779
  stderr: 0.0046152417754376385
- name: density_ratio_z.maxwell.ratio_1.bin_27
  value: 1.1343607936457323
  stderr: 0.008307937065379405
- name: gamma_z.maxwell.ratio_1.bin_28
  value: 0.9831207633356053
  stderr: 0.003955754854815003
- name: density_ratio_z.maxwell.ratio_1.bin_28
  value: 1.1906318042734096
  stderr: 0.009661946188316462
- name: gamma_z.maxwell.ratio_1.bin_29
  value: 0.988073534306893
  stderr: 0.00324003518025434
- name: density_ratio_z.maxwell.ratio_1.bin_29
  value: 1.24572634113328
  stderr: 0.010914101723029057
- name: gamma_z.maxwell.ratio_1.bin_30
  value: 0.9951583719911462
  stderr: 0.00470009284942166
- name: density_ratio_z.maxwell.ratio_1.bin_30
  value: 1.2906103880094597
  stderr: 0.0118139865258276
- name: gamma_z.maxwell.ratio_1.bin_31
  value: 0.9933310704253409
  stderr: 0.005171067101866364
- name: density_ratio_z.maxwell.ratio_1.bin_31
  value: 1.3232477890280256
  stderr: 0.012904913045466973
- name: gamma_z.maxwell.ratio_5.bin_0
  value: 0.3885683634288188
  stderr: 0.0014622012156757583
- name: density_ratio_z.maxwell.ratio_5.bin_0
  value: 2.144395284394136
  stderr: 0.018122313525403003
- name: gamma_z.maxwell.ratio_5.bin_1
  value: 0.46164645106693564
  stderr: 0.0017931156304041135
- name: density_ratio_z.maxwell.ratio_5.bin_1
  value: 1.7539777702268258
  stderr: 0.01284044798757616
- name: gamma_z.maxwell.ratio_5.bin_2
  value: 0.554943231432331
  stderr: 0.0019108287867906928
- name: density_ratio_z.maxwell.ratio_5.bin_2
  value: 1.4328835718274548
  stderr: 0.012257474625562495
- name: gamma_z.maxwell.ratio_5.bin_3
  value: 0.623271292294737
  stderr: 0.002552427660278491
- name: density_ratio_z.maxwell.ratio_5.bin_3
  value: 1.2638014422558075
  stderr: 0.011346855233397433
- name: gamma_z.maxwell.ratio_5.bin_4
  value: 0.6725936919540291
  stderr: 0.0028525254406396344
- name: density_ratio_z.maxwell.ratio_5.bin_4
  value: 1.1521745382675526
  stderr: 0.010200363733181641
- name: gamma_z.maxwell.ratio_5.bin_5
  value: 0.7085080988385926
  stderr: 0.003245191429919549
- name: density_ratio_z.maxwell.ratio_5.bin_5
  value: 1.0667553391580795
  stderr: 0.009383507627826063
- name: gamma_z.maxwell.ratio_5.bin_6
  value: 0.7410968291765008
  stderr: 0.0031211463708351087
- name: density_ratio_z.maxwell.ratio_5.bin_6
  value: 1.0052643415599969
  stderr: 0.008049458618210568
- name: gamma_z.maxwell.ratio_5.bin_7
  value: 0.769572776646012
  stderr: 0.002763949658102536
- name: density_ratio_z.maxwell.ratio_5.bin_7
  value: 0.951158505290296
  stderr: 0.006378038712110223
- name: gamma_z.maxwell.ratio_5.bin_8
  value: 0.7847524638755063
  stderr: 0.003665392112729269
- name: density_ratio_z.maxwell.ratio_5.bin_8
  value: 0.9183741886435249
  stderr: 0.0045960517930677255
- name: gamma_z.maxwell.ratio_5.bin_9
  value: 0.8028060508911729
  stderr: 0.003231000556104202
- name: density_ratio_z.maxwell.ratio_5.bin_9
  value: 0.880220279021027
  stderr: 0.004566275629604735
- name: gamma_z.maxwell.ratio_5.bin_10
  value: 0.8143311480321391
  stderr: 0.003077831686140047
- name: density_ratio_z.maxwell.ratio_5.bin_10
  value: 0.852670870797347
  stderr: 0.004868905140019307
- name: gamma_z.maxwell.ratio_5.bin_11
  value: 0.8227075205948655
  stderr: 0.003841433534275196
- name: density_ratio_z.maxwell.ratio_5.bin_11
  value: 0.8379765174472299
  stderr: 0.004096530015376808
- name: gamma_z.maxwell.ratio_5.bin_12
  value: 0.8279075557845201
  stderr: 0.0031157255700006827
- name: density_ratio_z.maxwell.ratio_5.bin_12
  value: 0.8246327887442942
  stderr: 0.003608914385058427
- name: gamma_z.maxwell.ratio_5.bin_13
  value: 0.8351597038209
  stderr: 0.003127190702921744
- name: density_ratio_z.maxwell.ratio_5.bin_13
  value: 0.8097974479937464
  stderr: 0.004495056862696192
- name: gamma_z.maxwell.ratio_5.bin_14
  value: 0.8359939561116339
  stderr: 0.00382949473544846
- name: density_ratio_z.maxwell.ratio_5.bin_14
  value: 0.8043191019819551
  stderr: 0.0033181975016294556
- name: gamma_z.maxwell.ratio_5.bin_15
  value: 0.8361094334930992
  stderr: 0.003123277566031023
- name: density_ratio_z.maxwell.ratio_5.bin_15
  value: 0.7999021309368393
  stderr: 0.00353552295503184
- name: gamma_z.maxwell.ratio_5.bin_16
  value: 0.8321230852780511
  stderr: 0.002998847428018657
- name: density_ratio_z.maxwell.ratio_5.bin_16
  value: 0.8025439978184503
  stderr: 0.004096503587985917
- name: gamma_z.maxwell.ratio_5.bin_17
  value: 0.8347597337818836
  stderr: 0.0034942752180321403
- name: density_ratio_z.maxwell.ratio_5.bin_17
  value: 0.8058095953476119
  stderr: 0.004061076644925388
- name: gamma_z.maxwell.ratio_5.bin_18
  value: 0.8339803922576923
  stderr: 0.0035065677685066836
- name: density_ratio_z.maxwell.ratio_5.bin_18
  value: 0.8185990780305804
  stderr: 0.005712494784105562
- name: gamma_z.maxwell.ratio_5.bin_19
  value: 0.8305080412830725
  stderr: 0.003796041563916977
- name: density_ratio_z.maxwell.ratio_5.bin_19
  value: 0.8311688053628112
  stderr: 0.005011602395762531
- name: gamma_z.maxwell.ratio_5.bin_20
  value: 0.824527509628581
  stderr: 0.0034761391739292257
- name: density_ratio_z.maxwell.ratio_5.bin_20
  value: 0.8467389739584926
  stderr: 0.004804126259786292
- name: gamma_z.maxwell.ratio_5.bin_21
  value: 0.8165438082210775
  stderr: 0.004470139459893742
- name: density_ratio_z.maxwell.ratio_5.bin_21
  value: 0.8661909517950843
  stderr: 0.004895744428526615
- name: gamma_z.maxwell.ratio_5.bin_22
  value: 0.8032010349468746
  stderr: 0.0030587855097524643
- name: density_ratio_z.maxwell.ratio_5.bin_22
  value: 0.8924806471745107
  stderr: 0.0061714081050488565
- name: gamma_z.maxwell.ratio_5.bin_23
  value: 0.7851523863608472
  stderr: 0.003584628592156298
- name: density_ratio_z.maxwell.ratio_5.bin_23
  value: 0.9197402291821274
  stderr: 0.007647513105611568
- name: gamma_z.maxwell.ratio_5.bin_24
  value: 0.7671711247153883
  stderr: 0.003135936447371647
- name: density_ratio_z.maxwell.ratio_5.bin_24
  value: 0.9635962036735672
  stderr: 0.006167874752513601
- name: gamma_z.maxwell.ratio_5.bin_25
  value: 0.7434237168266385
  stderr: 0.0026551261754989126
- name: density_ratio_z.maxwell.ratio_5.bin_25
  value: 1.0215257383854337
  stderr: 0.006785243057529283
- name: gamma_z.maxwell.ratio_5.bin_26
  value: 0.7114117956872845
  stderr: 0.0024973568150680274
- name: density_ratio_z.maxwell.ratio_5.bin_26
  value: 1.0858210782167461
  stderr: 0.005735491811028071
- name: gamma_z.maxwell.ratio_5.bin_27
  value: 0.671120333090939
  stderr: 0.003069600172572881
- name: density_ratio_z.maxwell.ratio_5.bin_27
  value: 1.1732892201865346
  stderr: 0.008023025537365027
- name: gamma_z.maxwell.ratio_5.bin_28
  value: 0.6177241335925301
  stderr: 0.00332196063881547
- name: density_ratio_z.maxwell.ratio_5.bin_28
  value: 1.287028204439122
  stderr: 0.01019167827239682
- name: gamma_z.maxwell.ratio_5.bin_29
  value: 0.5512803114920135
  stderr: 0.003231730895370018
- name: density_ratio_z.maxwell.ratio_5.bin_29
  value: 1.4593018091858587
  stderr: 0.012276886968194461
- name: gamma_z.maxwell.ratio_5.bin_30
  value: 0.4574123268971495
  stderr: 0.0023284870000449534
- name: density_ratio_z.maxwell.ratio_5.bin_30
  value: 1.7930318762876196
  stderr: 0.01490653286726284
- name: gamma_z.maxwell.ratio_5.bin_31
  value: 0.38500667180533305
  stderr: 0.002252097436881084
- name: density_ratio_z.maxwell.ratio_5.bin_31
  value: 2.209817273607777
  stderr: 0.018182574356667362
- name: gamma_z.maxwell.ratio_25.bin_0
  value: 0.16060146464030195
  stderr: 0.0007200326912460998
- name: density_ratio_z.maxwell.ratio_25.bin_0
  value: 3.428639438411971
  stderr: 0.019592768884909427
- name: gamma_z.maxwell.ratio_25.bin_1
  value: 0.24635191572807258
  stderr: 0.0009731569109723257
- name: density_ratio_z.maxwell.ratio_25.bin_1
  value: 2.0648022722835635
  stderr: 0.012720008253435135
- name: gamma_z.maxwell.ratio_25.bin_2
  value: 0.36071185006896545
  stderr: 0.0016880495844279343
- name: density_ratio_z.maxwell.ratio_25.bin_2
  value: 1.4595572718130843
  stderr: 0.010311798115471386
- name: gamma_z.maxwell.ratio_25.bin_3
  value: 0.441388696667534
  stderr: 0.002257646995507602
- name: density_ratio_z.maxwell.ratio_25.bin_3
  value: 1.236964488574707
  stderr: 0.0102400862786815
- name: gamma_z.maxwell.ratio_25.bin_4
  value: 0.5088201677149502
  stderr: 0.0008110436269384652
- name: density_ratio_z.maxwell.ratio_25.bin_4
  value: 1.1035013004098604
  stderr: 0.006208723995051913
- name: gamma_z.maxwell.ratio_25.bin_5
  value: 0.5697380698458009
  stderr: 0.002086023108654288
- name: density_ratio_z.maxwell.ratio_25.bin_5
  value: 1.0035624382598323
  stderr: 0.005502586670374179
- name: gamma_z.maxwell.ratio_25.bin_6
  value: 0.6213136111365718
  stderr: 0.001748379281131292
- name: density_ratio_z.maxwell.ratio_25.bin_6
  value: 0.9290983770116538
  stderr: 0.005220416482569187
- name: gamma_z.maxwell.ratio_25.bin_7
  value: 0.6610715666231968
  stderr: 0.002720627746891141
- name: density_ratio_z.maxwell.ratio_25.bin_7
  value: 0.8750012358187824
  stderr: 0.0051064082033825285
- name: gamma_z.maxwell.ratio_25.bin_8
  value: 0.6950050787532237
  stderr: 0.002848063041994021
- name: density_ratio_z.maxwell.ratio_25.bin_8
  value: 0.8379474437351007
  stderr: 0.006177127521471176
- name: gamma_z.maxwell.ratio_25.bin_9
  value: 0.7209024538718508
  stderr: 0.003363920148202878
- name: density_ratio_z.maxwell.ratio_25.bin_9
  value: 0.8040779182379372
  stderr: 0.00567565363217353
- name: gamma_z.maxwell.ratio_25.bin_10
  value: 0.7429910107994866
  stderr: 0.003504024185476029
- name: density_ratio_z.maxwell.ratio_25.bin_10
  value: 0.7789686977539308
  stderr: 0.005927485690031318
- name: gamma_z.maxwell.ratio_25.bin_11
  value: 0.755561420134611
  stderr: 0.00265120117500663
- name: density_ratio_z.maxwell.ratio_25.bin_11
  value: 0.7632512365139876
  stderr: 0.0036698969099477697
- name: gamma_z.maxwell.ratio_25.bin_12
  value: 0.7682637954206865
  stderr: 0.003555296639396475
- name: density_ratio_z.maxwell.ratio_25.bin_12
  value: 0.751476513785059
  stderr: 0.0040730952549585045
- name: gamma_z.maxwell.ratio_25.bin_13
  value: 0.7818682072674421
  stderr: 0.0036662921462410057
- name: density_ratio_z.maxwell.ratio_25.bin_13
  value: 0.7354889224444188
  stderr: 0.0027832571761568677
- name: gamma_z.maxwell.ratio_25.bin_14
  value: 0.7884280871376277
  stderr: 0.0034064999887036796
- name: density_ratio_z.maxwell.ratio_25.bin_14
  value: 0.7268462567962692
  stderr: 0.0033832719679255732
- name: gamma_z.maxwell.ratio_25.bin_15
  value: 0.7929634652664881
  stderr: 0.002949781756999827
- name: density_ratio_z.maxwell.ratio_25.bin_15
  value: 0.7224563249216452
  stderr: 0.003365815401604899
- name: gamma_z.maxwell.ratio_25.bin_16
  value: 0.7926901194321309
  stderr: 0.002077364215442722
- name: density_ratio_z.maxwell.ratio_25.bin_16
  value: 0.7249314922182309
  stderr: 0.003424637623193501
- name: gamma_z.maxwell.ratio_25.bin_17
  value: 0.7879449066851004
  stderr: 0.0036104151831676513
- name: density_ratio_z.maxwell.ratio_25.bin_17
  value: 0.7300932383834019
  stderr: 0.004522889709882448
- name: gamma_z.maxwell.ratio_25.bin_18
  value: 0.7845114523062023
  stderr: 0.0032051644295774404
- name: density_ratio_z.maxwell.ratio_25.bin_18
  value: 0.7356449173628533
  stderr: 0.003825726901077424
- name: gamma_z.maxwell.ratio_25.bin_19
  value: 0.7765842817887756
  stderr: 0.00259000478005114
- name: density_ratio_z.maxwell.ratio_25.bin_19
  value: 0.7472687276441855
  stderr: 0.004020470549366951
- name: gamma_z.maxwell.ratio_25.bin_20
  value: 0.7588959458255646
  stderr: 0.0028775363174116317
- name: density_ratio_z.maxwell.ratio_25.bin_20
  value: 0.7613605715904971
  stderr: 0.004338756515934269
- name: gamma_z.maxwell.ratio_25.bin_21
  value: 0.7400552888067408
  stderr: 0.003022396825242706
- name: density_ratio_z.maxwell.ratio_25.bin_21
  value: 0.7845061358599528
  stderr: 0.0050821923070030655
- name: gamma_z.maxwell.ratio_25.bin_22
  value: 0.7195094522131074
  stderr: 0.0029675780186517917
- name: density_ratio_z.maxwell.ratio_25.bin_22
  value: 0.8032363866547604
  stderr: 0.0057286600681139875
- name: gamma_z.maxwell.ratio_25.bin_23
  value: 0.6958139482326513
  stderr: 0.0031094868016405147
- name: density_ratio_z.maxwell.ratio_25.bin_23
  value: 0.8328655656330503
  stderr: 0.0062111166005868815
- name: gamma_z.maxwell.ratio_25.bin_24
  value: 0.6608100338714251
  stderr: 0.002025477140182285
- name: density_ratio_z.maxwell.ratio_25.bin_24
  value: 0.8807571725065808
  stderr: 0.005243228598620676
- name: gamma_z.maxwell.ratio_25.bin_25
  value: 0.6195033822464284
  stderr: 0.0018073513415886788
- name: density_ratio_z.maxwell.ratio_25.bin_25
  value: 0.9319385025138487
  stderr: 0.00631001367856645
- name: gamma_z.maxwell.ratio_25.bin_26
  value: 0.5709087953879477
  stderr: 0.0016408636442182033
- name: density_ratio_z.maxwell.ratio_25.bin_26
  value: 1.0052128439539345
  stderr: 0.0073689144217746316
- name: gamma_z.maxwell.ratio_25.bin_27
  value: 0.5132206533351896
  stderr: 0.0023012187694536838
- name: density_ratio_z.maxwell.ratio_25.bin_27
  value: 1.10517248429242
  stderr: 0.008369386104683714
- name: gamma_z.maxwell.ratio_25.bin_28
  value: 0.44381261517867615
  stderr: 0.0022540253392489885
- name: density_ratio_z.maxwell.ratio_25.bin_28
  value: 1.2410195891643594
  stderr: 0.009854857466030762
- name: gamma_z.maxwell.ratio_25.bin_29
  value: 0.3591597539711035
  stderr: 0.0016823628772874178
- name: density_ratio_z.maxwell.ratio_25.bin_29
  value: 1.4729553505089796
  stderr: 0.009788100604098378
- name: gamma_z.maxwell.ratio_25.bin_30
  value: 0.24707350811559245
  stderr: 0.0009364626115425502
- name: density_ratio_z.maxwell.ratio_25.bin_30
  value: 2.069617405847695
  stderr: 0.01396034686370182
- name: gamma_z.maxwell.ratio_25.bin_31
  value: 0.161180843853785
  stderr: 0.0007630632696529717
- name: density_ratio_z.maxwell.ratio_25.bin_31
  value: 3.447323951005598
  stderr: 0.026094237211648136
