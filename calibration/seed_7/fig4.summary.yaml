target: fig4
quality: paper
seed: 18071690155647390803
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 16
scene: paper/scenes/fig4.yaml
overrides:
- seed=18071690155647390803
geometry:
  energy_ratios:
  - 1.0
  - 5.0
  - 25.0
  n_total: 200.0
  q_avg:
  - 1.0
  - 2.0
  - 3.0
  - 5.0
  - 10.0
  - 20.0
  - 30.0
  - 50.0
  - 100.0
  - 200.0
  - 300.0
statistics:
- name: model3.gamma_inf.ratio_1
  value: 0.9258192993456205
  stderr: 0.0
  paper: 0.926
  headline: true
- name: model3_eq1.gamma_inf.ratio_1
  value: 0.9258605472197705
  stderr: 0.0
  paper: 0.926
  headline: true
- name: model3.gamma_inf.ratio_5
  value: 0.7980947787290491
  stderr: 0.0
  paper: 0.798
  headline: true
- name: model3_eq1.gamma_inf.ratio_5
  value: 0.7975903614457831
  stderr: 0.0
  paper: 0.798
  headline: true
- name: model3.gamma_inf.ratio_25
  value: 0.7548676718920458
  stderr: 0.0
  paper: 0.755
  headline: true
- name: model3_eq1.gamma_inf.ratio_25
  value: 0.7541952821737833
  stderr: 0.0
  paper: 0.755
  headline: true
- name: model2.n200.ratio_1.q_1
  value: 0.9792790724004812
  stderr: 0.0006506930410259235
- name: model2.n200.ratio_1.q_2
  value: 0.9661997800046408
  stderr: 0.00073281010291313
- name: model2.n200.ratio_1.q_3
  value: 0.9591630553840702
  stderr: 0.0008844569812144766
- name: model2.n200.ratio_1.q_5
  value: 0.9511292740665214
  stderr: 0.000616807909984421
- name: model2.n200.ratio_1.q_10
  value: 0.9400317470655228
  stderr: 0.0010296614291276857
  headline: true
- name: model2.n200.ratio_1.q_20
  value: 0.9286745869019488
  stderr: 0.0007563002521213415
- name: model2.n200.ratio_1.q_30
  value: 0.9279035069830663
  stderr: 0.0014695768717236039
- name: model2.n200.ratio_1.q_50
  value: 0.9246341251341652
  stderr: 0.0013603028514264826
- name: model2.n200.ratio_1.q_100
  value: 0.9162944123321316
  stderr: 0.0011170681132482603
  headline: true
- name: model2.n200.ratio_1.q_200
  value: 0.9064418076456717
  stderr: 0.0013594953999772328
- name: model2.n200.ratio_1.q_300
  value: 0.895787573011739
  stderr: 0.0013618699410857813
- name: model2.n2000.ratio_1.q_1
  value: 0.977416202995067
  stderr: 0.0007297775742571109
- name: model2.n2000.ratio_1.q_2
  value: 0.9665870200549931
  stderr: 0.0006077314281215108
- name: model2.n2000.ratio_1.q_3
  value: 0.9586810465375604
  stderr: 0.0007646989313375474
- name: model2.n2000.ratio_1.q_5
  value: 0.9506538065736606
  stderr: 0.000743653138829371
- name: model2.n2000.ratio_1.q_10
  value: 0.9390458055899561
  stderr: 0.0009104853029607108
  headline: true
- name: model2.n2000.ratio_1.q_20
  value: 0.933931789029307
  stderr: 0.0010032403038880422
- name: model2.n2000.ratio_1.q_30
  value: 0.9317536959055841
  stderr: 0.0014687339536814438
- name: model2.n2000.ratio_1.q_50
  value: 0.929212494305881
  stderr: 0.0012392184951145132
- name: model2.n2000.ratio_1.q_100
  value: 0.9260706168934997
  stderr: 0.0009123881619041743
  headline: true
- name: model2.n2000.ratio_1.q_200
  value: 0.9247737080227774
  stderr: 0.0008355736978436682
- name: model2.n2000.ratio_1.q_300
  value: 0.9235958177835688
  stderr: 0.0010243709216799263
- name: model3.gamma.ratio_1.q_1
  value: 0.9718906410000178
  stderr: 0.0
- name: closure.gamma.ratio_1.q_1
  value: 0.9786309971805885
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_1
  value: 0.007388431400463413
  stderr: 0.0006506930410259235
- name: model3.gamma.ratio_1.q_2
  value: 0.959230213520063
  stderr: 0.0
- name: closure.gamma.ratio_1.q_2
  value: 0.966824169325249
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_2
  value: 0.006969566484577805
  stderr: 0.00073281010291313
- name: model3.gamma.ratio_1.q_3
  value: 0.9520280389188366
  stderr: 0.0
- name: closure.gamma.ratio_1.q_3
  value: 0.9593346861682246
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_3
  value: 0.007135016465233623
  stderr: 0.0008844569812144766
- name: model3.gamma.ratio_1.q_5
  value: 0.9441326555138971
  stderr: 0.0
- name: closure.gamma.ratio_1.q_5
  value: 0.9503717830586925
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_5
  value: 0.006996618552624234
  stderr: 0.000616807909984421
- name: model3.gamma.ratio_1.q_10
  value: 0.9362654201652643
  stderr: 0.0
- name: closure.gamma.ratio_1.q_10
  value: 0.9405432960842635
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_10
  value: 0.0037663269002585764
  stderr: 0.0010296614291276857
- name: model3.gamma.ratio_1.q_20
  value: 0.9314379701613075
  stderr: 0.0
- name: closure.gamma.ratio_1.q_20
  value: 0.9340087678950133
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_20
  value: -0.002763383259358654
  stderr: 0.0007563002521213415
- name: model3.gamma.ratio_1.q_30
  value: 0.9296621017173998
  stderr: 0.0
- name: closure.gamma.ratio_1.q_30
  value: 0.9314992669086363
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_30
  value: -0.0017585947343334851
  stderr: 0.0014695768717236039
- name: model3.gamma.ratio_1.q_50
  value: 0.9281737684417461
  stderr: 0.0
- name: closure.gamma.ratio_1.q_50
  value: 0.9293499339780102
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_50
  value: -0.003539643307580942
  stderr: 0.0013603028514264826
- name: model3.gamma.ratio_1.q_100
  value: 0.927015517666031
  stderr: 0.0
- name: closure.gamma.ratio_1.q_100
  value: 0.9276472872195619
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_100
  value: -0.010721105333899361
  stderr: 0.0011170681132482603
- name: model3.gamma.ratio_1.q_200
  value: 0.9264222701797659
  stderr: 0.0
- name: closure.gamma.ratio_1.q_200
  value: 0.9267648135014389
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_200
  value: -0.019980462534094134
  stderr: 0.0013594953999772328
- name: model3.gamma.ratio_1.q_300
  value: 0.9262223720144511
  stderr: 0.0
- name: closure.gamma.ratio_1.q_300
  value: 0.9264658523420527
  stderr: 0.0
- name: model2_minus_model3.ratio_1.q_300
  value: -0.030434799002712176
  stderr: 0.0013618699410857813
- name: model3_monte_carlo.gamma.ratio_1.q_1
  value: 0.9718480896133247
  stderr: 0.00009577618504834409
- name: model3_monte_carlo.gamma.ratio_1.q_10
  value: 0.9361607452348198
  stderr: 0.00027569752280237077
- name: model3_monte_carlo.gamma.ratio_1.q_100
  value: 0.9284175372926672
  stderr: 0.0016119917289388877
- name: model2.n200.ratio_5.q_1
  value: 0.32533251169462235
  stderr: 0.0001865633837512687
- name: model2.n200.ratio_5.q_2
  value: 0.40711416392626393
  stderr: 0.00034962743392535206
- name: model2.n200.ratio_5.q_3
  value: 0.4642357289175966
  stderr: 0.0003726114936897319
- name: model2.n200.ratio_5.q_5
  value: 0.5395572275876324
  stderr: 0.0005484044971427244
- name: model2.n200.ratio_5.q_10
  value: 0.6292655805333511
  stderr: 0.0005389890887155581
  headline: true
- name: model2.n200.ratio_5.q_20
  value: 0.6952015499096681
  stderr: 0.0004777722780718922
- name: model2.n200.ratio_5.q_30
  value: 0.7186463335840638
  stderr: 0.0005988336524151264
- name: model2.n200.ratio_5.q_50
  value: 0.7366250330828784
  stderr: 0.0008728573069924243
- name: model2.n200.ratio_5.q_100
  value: 0.7389910257900097
  stderr: 0.000582530184346367
  headline: true
- name: model2.n200.ratio_5.q_200
  value: 0.7178021498006463
  stderr: 0.0007192969137608607
- name: model2.n200.ratio_5.q_300
  value: 0.6907650755371527
  stderr: 0.0008317535843422203
- name: model2.n2000.ratio_5.q_1
  value: 0.3257081842483944
  stderr: 0.0001970102614565453
- name: model2.n2000.ratio_5.q_2
  value: 0.40786714290494136
  stderr: 0.0003063672637816533
- name: model2.n2000.ratio_5.q_3
  value: 0.46613606555784604
  stderr: 0.00042089898813897885
- name: model2.n2000.ratio_5.q_5
  value: 0.5417629621046899
  stderr: 0.0006264166228281827
- name: model2.n2000.ratio_5.q_10
  value: 0.6341425747421849
  stderr: 0.0005598815850212756
  headline: true
- name: model2.n2000.ratio_5.q_20
  value: 0.7019374763162703
  stderr: 0.0005096899154040877
- name: model2.n2000.ratio_5.q_30
  value: 0.7307487987010355
  stderr: 0.0009158330907902012
- name: model2.n2000.ratio_5.q_50
  value: 0.7515318645276967
  stderr: 0.001096008121101489
- name: model2.n2000.ratio_5.q_100
  value: 0.7726322549340067
  stderr: 0.0006317458929171188
  headline: true
- name: model2.n2000.ratio_5.q_200
  value: 0.779929412749165
  stderr: 0.0006000397690420178
- name: model2.n2000.ratio_5.q_300
  value: 0.7801914892909487
  stderr: 0.0009472320086937788
- name: model3.gamma.ratio_5.q_1
  value: 0.37153867836300714
  stderr: 0.0
- name: closure.gamma.ratio_5.q_1
  value: 0.3259264131335588
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_1
  value: -0.046206166668384785
  stderr: 0.0001865633837512687
- name: model3.gamma.ratio_5.q_2
  value: 0.46661103914749547
  stderr: 0.0
- name: closure.gamma.ratio_5.q_2
  value: 0.4080184271713859
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_2
  value: -0.05949687522123154
  stderr: 0.00034962743392535206
- name: model3.gamma.ratio_5.q_3
  value: 0.5270274926787654
  stderr: 0.0
- name: closure.gamma.ratio_5.q_3
  value: 0.46577084316610695
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_3
  value: -0.06279176376116874
  stderr: 0.0003726114936897319
- name: model3.gamma.ratio_5.q_5
  value: 0.5994410295804512
  stderr: 0.0
- name: closure.gamma.ratio_5.q_5
  value: 0.5416538777258291
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_5
  value: -0.05988380199281884
  stderr: 0.0005484044971427244
- name: model3.gamma.ratio_5.q_10
  value: 0.6789875054351935
  stderr: 0.0
- name: closure.gamma.ratio_5.q_10
  value: 0.6347518052590947
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_10
  value: -0.04972192490184235
  stderr: 0.0005389890887155581
- name: model3.gamma.ratio_5.q_20
  value: 0.731955506629717
  stderr: 0.0
- name: closure.gamma.ratio_5.q_20
  value: 0.7033282506966723
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_20
  value: -0.036753956720048886
  stderr: 0.0004777722780718922
- name: model3.gamma.ratio_5.q_30
  value: 0.7523144167286744
  stderr: 0.0
- name: closure.gamma.ratio_5.q_30
  value: 0.7312614462511796
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_30
  value: -0.03366808314461056
  stderr: 0.0005988336524151264
- name: model3.gamma.ratio_5.q_50
  value: 0.7697589916132442
  stderr: 0.0
- name: closure.gamma.ratio_5.q_50
  value: 0.7559440153319013
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_50
  value: -0.033133958530365826
  stderr: 0.0008728573069924243
- name: model3.gamma.ratio_5.q_100
  value: 0.7835831277368418
  stderr: 0.0
- name: closure.gamma.ratio_5.q_100
  value: 0.7760154040555995
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_100
  value: -0.04459210194683205
  stderr: 0.000582530184346367
- name: model3.gamma.ratio_5.q_200
  value: 0.7907498477273898
  stderr: 0.0
- name: closure.gamma.ratio_5.q_200
  value: 0.7866045713585396
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_200
  value: -0.0729476979267435
  stderr: 0.0007192969137608607
- name: model3.gamma.ratio_5.q_300
  value: 0.7931780312786656
  stderr: 0.0
- name: closure.gamma.ratio_5.q_300
  value: 0.7902213453357181
  stderr: 0.0
- name: model2_minus_model3.ratio_5.q_300
  value: -0.10241295574151288
  stderr: 0.0008317535843422203
- name: model3_monte_carlo.gamma.ratio_5.q_1
  value: 0.37129301749295057
  stderr: 0.000160316421171515
- name: model3_monte_carlo.gamma.ratio_5.q_10
  value: 0.6793912856362087
  stderr: 0.00033049840603390667
- name: model3_monte_carlo.gamma.ratio_5.q_100
  value: 0.7833894682621806
  stderr: 0.0009178842884256952
- name: model2.n200.ratio_25.q_1
  value: 0.17755235425806357
  stderr: 0.00023006952688075087
- name: model2.n200.ratio_25.q_2
  value: 0.27004564650373464
  stderr: 0.0002486007085002509
- name: model2.n200.ratio_25.q_3
  value: 0.336534219371534
  stderr: 0.00023150865736760884
- name: model2.n200.ratio_25.q_5
  value: 0.42634325146638724
  stderr: 0.0004984988587492239
- name: model2.n200.ratio_25.q_10
  value: 0.5385064580615536
  stderr: 0.0006464496304258571
  headline: true
- name: model2.n200.ratio_25.q_20
  value: 0.620113759219631
  stderr: 0.0007921725367441177
- name: model2.n200.ratio_25.q_30
  value: 0.6499747512673846
  stderr: 0.0007615078473413882
- name: model2.n200.ratio_25.q_50
  value: 0.6759651788086292
  stderr: 0.000779778940702697
- name: model2.n200.ratio_25.q_100
  value: 0.6813691269895692
  stderr: 0.0006224230437029056
  headline: true
- name: model2.n200.ratio_25.q_200
  value: 0.6573698448139293
  stderr: 0.0007285993630786176
- name: model2.n200.ratio_25.q_300
  value: 0.6270130098461776
  stderr: 0.0011686442653213599
- name: model2.n2000.ratio_25.q_1
  value: 0.17814729741507646
  stderr: 0.00014914064430593055
- name: model2.n2000.ratio_25.q_2
  value: 0.2710130632073799
  stderr: 0.00024483106121683
- name: model2.n2000.ratio_25.q_3
  value: 0.33845736457381176
  stderr: 0.0003560900445806701
- name: model2.n2000.ratio_25.q_5
  value: 0.42859950477275277
  stderr: 0.0005026676200013942
- name: model2.n2000.ratio_25.q_10
  value: 0.5423655411552256
  stderr: 0.000479213467480603
  headline: true
- name: model2.n2000.ratio_25.q_20
  value: 0.631055087398732
  stderr: 0.0007633749152858851
- name: model2.n2000.ratio_25.q_30
  value: 0.6647895268909748
  stderr: 0.000682818798675367
- name: model2.n2000.ratio_25.q_50
  value: 0.6961647570873883
  stderr: 0.0009082382342430091
- name: model2.n2000.ratio_25.q_100
  value: 0.7214409905999474
  stderr: 0.00047926073370433623
  headline: true
- name: model2.n2000.ratio_25.q_200
  value: 0.7315142167965848
  stderr: 0.0007161692456920865
- name: model2.n2000.ratio_25.q_300
  value: 0.7326206017370972
  stderr: 0.0007707934597382672
- name: model3.gamma.ratio_25.q_1
  value: 0.22944302861224067
  stderr: 0.0
- name: closure.gamma.ratio_25.q_1
  value: 0.17794855719219443
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_1
  value: -0.0518906743541771
  stderr: 0.00023006952688075087
- name: model3.gamma.ratio_25.q_2
  value: 0.33951364446907545
  stderr: 0.0
- name: closure.gamma.ratio_25.q_2
  value: 0.27123375227977775
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_2
  value: -0.06946799796534081
  stderr: 0.0002486007085002509
- name: model3.gamma.ratio_25.q_3
  value: 0.41145481623985175
  stderr: 0.0
- name: closure.gamma.ratio_25.q_3
  value: 0.33852428643579735
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_3
  value: -0.07492059686831776
  stderr: 0.00023150865736760884
- name: model3.gamma.ratio_25.q_5
  value: 0.49980931004417034
  stderr: 0.0
- name: closure.gamma.ratio_25.q_5
  value: 0.4291114731906165
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_5
  value: -0.0734660585777831
  stderr: 0.0004984988587492239
- name: model3.gamma.ratio_25.q_10
  value: 0.5996479986247183
  stderr: 0.0
- name: closure.gamma.ratio_25.q_10
  value: 0.5437612196993097
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_10
  value: -0.061141540563164676
  stderr: 0.0006464496304258571
- name: model3.gamma.ratio_25.q_20
  value: 0.6678059518776752
  stderr: 0.0
- name: closure.gamma.ratio_25.q_20
  value: 0.6307992377364001
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_20
  value: -0.04769219265804425
  stderr: 0.0007921725367441177
- name: model3.gamma.ratio_25.q_30
  value: 0.6943706026679037
  stderr: 0.0
- name: closure.gamma.ratio_25.q_30
  value: 0.6669039609863154
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_30
  value: -0.04439585140051916
  stderr: 0.0007615078473413882
- name: model3.gamma.ratio_25.q_50
  value: 0.7172976560482027
  stderr: 0.0
- name: closure.gamma.ratio_25.q_50
  value: 0.699128301708986
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_50
  value: -0.04133247723957356
  stderr: 0.000779778940702697
- name: model3.gamma.ratio_25.q_100
  value: 0.7355757176821446
  stderr: 0.0
- name: closure.gamma.ratio_25.q_100
  value: 0.7255577650488529
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_100
  value: -0.054206590692575385
  stderr: 0.0006224230437029056
- name: model3.gamma.ratio_25.q_200
  value: 0.7450897577309938
  stderr: 0.0
- name: closure.gamma.ratio_25.q_200
  value: 0.7395835764415627
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_200
  value: -0.08771991291706449
  stderr: 0.0007285993630786176
- name: model3.gamma.ratio_25.q_300
  value: 0.7483192059523197
  stderr: 0.0
- name: closure.gamma.ratio_25.q_300
  value: 0.7443872576321006
  stderr: 0.0
- name: model2_minus_model3.ratio_25.q_300
  value: -0.12130619610614213
  stderr: 0.0011686442653213599
- name: model3_monte_carlo.gamma.ratio_25.q_1
  value: 0.22976061506754947
  stderr: 0.00021449468556924265
- name: model3_monte_carlo.gamma.ratio_25.q_10
  value: 0.5999242252662859
  stderr: 0.0006164558097739985
- name: model3_monte_carlo.gamma.ratio_25.q_100
  value: 0.7368116210697029
  stderr: 0.0011939403712710006
- name: model2_before_heating.n200.ratio_1.q_1
  value: 0.9790494510970176
  stderr: 0.0006509460187936361
- name: model2_event_average.n200.ratio_1.q_1
  value: 0.9791634694453691
  stderr: 0.0006508546880439918
- name: model2_peculiar.n200.ratio_1.q_1
  value: 0.9858319071583715
  stderr: 0.0006581374369005325
- name: recursion.gamma.n200.ratio_1.q_1
  value: 0.9788177466946322
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_1.q_1
  value: 0.9785965740493344
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_1.q_1
  value: 0.9787071790025518
  stderr: 0.0
- name: model2_before_heating.n200.ratio_1.q_2
  value: 0.9658369421807157
  stderr: 0.0007334826054559013
- name: model2_event_average.n200.ratio_1.q_2
  value: 0.9660168984722141
  stderr: 0.0007331061618724526
- name: model2_peculiar.n200.ratio_1.q_2
  value: 0.9727420452365702
  stderr: 0.0007299863821027056
- name: recursion.gamma.n200.ratio_1.q_2
  value: 0.9670941477199684
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_1.q_2
  value: 0.9667380064715859
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_1.q_2
  value: 0.9669160438980613
  stderr: 0.0
- name: model2_before_heating.n200.ratio_1.q_3
  value: 0.958725009185176
  stderr: 0.0008866733111755557
- name: model2_event_average.n200.ratio_1.q_3
  value: 0.9589403499847758
  stderr: 0.0008857035192035158
- name: model2_peculiar.n200.ratio_1.q_3
  value: 0.9657933207894919
  stderr: 0.0008962558531657826
- name: recursion.gamma.n200.ratio_1.q_3
  value: 0.9596532971808555
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_1.q_3
  value: 0.9592004690351276
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_1.q_3
  value: 0.9594267462139678
  stderr: 0.0
- name: model2_before_heating.n200.ratio_1.q_5
  value: 0.9504986696402613
  stderr: 0.0006174185589399972
- name: model2_event_average.n200.ratio_1.q_5
  value: 0.9508103653582668
  stderr: 0.0006180807919426304
- name: model2_peculiar.n200.ratio_1.q_5
  value: 0.9576763895826725
  stderr: 0.0006368750398874625
- name: recursion.gamma.n200.ratio_1.q_5
  value: 0.9507512678207456
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_1.q_5
  value: 0.9501577866365081
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_1.q_5
  value: 0.9504540757846395
  stderr: 0.0
- name: model2_before_heating.n200.ratio_1.q_10
  value: 0.9391847474240108
  stderr: 0.0010246079627422608
- name: model2_event_average.n200.ratio_1.q_10
  value: 0.9396056085280895
  stderr: 0.0010334693087010358
- name: model2_peculiar.n200.ratio_1.q_10
  value: 0.9471195850194828
  stderr: 0.0010197048716568625
- name: recursion.gamma.n200.ratio_1.q_10
  value: 0.941022044198293
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_1.q_10
  value: 0.9401859476272908
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_1.q_10
  value: 0.9406023373461224
  stderr: 0.0
- name: model2_before_heating.n200.ratio_1.q_20
  value: 0.9275212311383735
  stderr: 0.0007555705653478196
- name: model2_event_average.n200.ratio_1.q_20
  value: 0.9280519326501314
  stderr: 0.0007566043568768413
- name: model2_peculiar.n200.ratio_1.q_20
  value: 0.9367013331613281
  stderr: 0.0008114621976370089
- name: recursion.gamma.n200.ratio_1.q_20
  value: 0.9346549003964627
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_1.q_20
  value: 0.9334461056194858
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_1.q_20
  value: 0.9340450589652632
  stderr: 0.0
- name: model2_before_heating.n200.ratio_1.q_30
  value: 0.9263455190443715
  stderr: 0.0014508112313129265
- name: model2_event_average.n200.ratio_1.q_30
  value: 0.9270833380632448
  stderr: 0.0014506296819124759
- name: model2_peculiar.n200.ratio_1.q_30
  value: 0.9369010824752316
  stderr: 0.0014077496309261239
- name: recursion.gamma.n200.ratio_1.q_30
  value: 0.9323097506634355
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_1.q_30
  value: 0.9307625566282799
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_1.q_30
  value: 0.931525254450123
  stderr: 0.0
- name: model2_before_heating.n200.ratio_1.q_50
  value: 0.9221179799009184
  stderr: 0.0012635452867570873
- name: model2_event_average.n200.ratio_1.q_50
  value: 0.9233543868760045
  stderr: 0.00131455526752902
- name: model2_peculiar.n200.ratio_1.q_50
  value: 0.935717326782829
  stderr: 0.00145080802050274
- name: recursion.gamma.n200.ratio_1.q_50
  value: 0.9304927636000253
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_1.q_50
  value: 0.928293375627856
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_1.q_50
  value: 0.9293663740794845
  stderr: 0.0
- name: model2_before_heating.n200.ratio_1.q_100
  value: 0.911965891959789
  stderr: 0.0010185712980136214
- name: model2_event_average.n200.ratio_1.q_100
  value: 0.9138714705268655
  stderr: 0.0010340569521946812
- name: model2_peculiar.n200.ratio_1.q_100
  value: 0.9315615681983378
  stderr: 0.0009271595039889077
- name: recursion.gamma.n200.ratio_1.q_100
  value: 0.9296479222020032
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_1.q_100
  value: 0.9258519787275106
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_1.q_100
  value: 0.927655596758376
  stderr: 0.0
- name: model2_before_heating.n200.ratio_1.q_200
  value: 0.8978360722615409
  stderr: 0.0012185098289364017
- name: model2_event_average.n200.ratio_1.q_200
  value: 0.9018069343766512
  stderr: 0.0012572129562267358
- name: model2_peculiar.n200.ratio_1.q_200
  value: 0.9328693461104065
  stderr: 0.0007288931112228203
- name: recursion.gamma.n200.ratio_1.q_200
  value: 0.9305889053203621
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_1.q_200
  value: 0.923643166423929
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_1.q_200
  value: 0.926768500847504
  stderr: 0.0
- name: model2_before_heating.n200.ratio_1.q_300
  value: 0.8818790227438281
  stderr: 0.0011106760160165482
- name: model2_event_average.n200.ratio_1.q_300
  value: 0.8885324139676753
  stderr: 0.0011915955229504305
- name: model2_peculiar.n200.ratio_1.q_300
  value: 0.9321713699629082
  stderr: 0.0007750554093780042
- name: recursion.gamma.n200.ratio_1.q_300
  value: 0.9322390815674506
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_1.q_300
  value: 0.9221952398634357
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_1.q_300
  value: 0.9264677420710676
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_1.q_1
  value: 0.977393696447517
  stderr: 0.0007296851900411974
- name: model2_event_average.n2000.ratio_1.q_1
  value: 0.9774050911525484
  stderr: 0.0007297843309652397
- name: model2_peculiar.n2000.ratio_1.q_1
  value: 0.9780473322889577
  stderr: 0.0007294379826362249
- name: recursion.gamma.n2000.ratio_1.q_1
  value: 0.978649649300568
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_1.q_1
  value: 0.978627557211255
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_1.q_1
  value: 0.9786386034420703
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_1.q_2
  value: 0.9665510731300561
  stderr: 0.0006078621928569661
- name: model2_event_average.n2000.ratio_1.q_2
  value: 0.966568956099349
  stderr: 0.0006078394211229683
- name: model2_peculiar.n2000.ratio_1.q_2
  value: 0.9672209779769181
  stderr: 0.0006042371591818698
- name: recursion.gamma.n2000.ratio_1.q_2
  value: 0.9668511141212001
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_1.q_2
  value: 0.9668155599959347
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_1.q_2
  value: 0.9668333367274016
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_1.q_3
  value: 0.958636720723865
  stderr: 0.0007646887233781762
- name: model2_event_average.n2000.ratio_1.q_3
  value: 0.9586589375069905
  stderr: 0.0007647906272578993
- name: model2_peculiar.n2000.ratio_1.q_3
  value: 0.9593014569867394
  stderr: 0.0007595862178613916
- name: recursion.gamma.n2000.ratio_1.q_3
  value: 0.9593664670335692
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_1.q_3
  value: 0.9593212736707605
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_1.q_3
  value: 0.9593438689864074
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_1.q_5
  value: 0.9505927819522372
  stderr: 0.0007443138428213132
- name: model2_event_average.n2000.ratio_1.q_5
  value: 0.9506232566561018
  stderr: 0.0007438031622010843
- name: model2_peculiar.n2000.ratio_1.q_5
  value: 0.9513100076844102
  stderr: 0.0007497493546629322
- name: recursion.gamma.n2000.ratio_1.q_5
  value: 0.950409602059731
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_1.q_5
  value: 0.9503503857463484
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_1.q_5
  value: 0.9503799893995372
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_1.q_10
  value: 0.938964149137571
  stderr: 0.0009096301849349944
- name: model2_event_average.n2000.ratio_1.q_10
  value: 0.9390044230272733
  stderr: 0.0009095861867122172
- name: model2_peculiar.n2000.ratio_1.q_10
  value: 0.9397417281036031
  stderr: 0.0009127058856652714
- name: recursion.gamma.n2000.ratio_1.q_10
  value: 0.940590913793087
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_1.q_10
  value: 0.9405074897744444
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_1.q_10
  value: 0.9405491852364352
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_1.q_20
  value: 0.9338167463728374
  stderr: 0.0010033488864257963
- name: model2_event_average.n2000.ratio_1.q_20
  value: 0.9338696617586602
  stderr: 0.0010035569499576812
- name: model2_peculiar.n2000.ratio_1.q_20
  value: 0.9347620028553751
  stderr: 0.0010042359734693815
- name: recursion.gamma.n2000.ratio_1.q_20
  value: 0.9340727791502484
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_1.q_20
  value: 0.9339521186460856
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_1.q_20
  value: 0.9340123945549702
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_1.q_30
  value: 0.9315985791281445
  stderr: 0.0014649110562463478
- name: model2_event_average.n2000.ratio_1.q_30
  value: 0.931682113060001
  stderr: 0.0014644754905003496
- name: model2_peculiar.n2000.ratio_1.q_30
  value: 0.9326774915239409
  stderr: 0.001442746184970011
- name: recursion.gamma.n2000.ratio_1.q_30
  value: 0.9315792301163087
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_1.q_30
  value: 0.931424730137151
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_1.q_30
  value: 0.9315018712730379
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_1.q_50
  value: 0.9289886292875791
  stderr: 0.0012387118721696915
- name: model2_event_average.n2000.ratio_1.q_50
  value: 0.9291083630932315
  stderr: 0.0012395600210368114
- name: model2_peculiar.n2000.ratio_1.q_50
  value: 0.93041096278569
  stderr: 0.0012692285659070058
- name: recursion.gamma.n2000.ratio_1.q_50
  value: 0.9294617467854073
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_1.q_50
  value: 0.9292419765343779
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_1.q_50
  value: 0.9293515947762675
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_1.q_100
  value: 0.9256808371739698
  stderr: 0.0009018163012340188
- name: model2_event_average.n2000.ratio_1.q_100
  value: 0.9258655785624235
  stderr: 0.0009094599190910424
- name: model2_peculiar.n2000.ratio_1.q_100
  value: 0.9276631659876731
  stderr: 0.0008657695374350489
- name: recursion.gamma.n2000.ratio_1.q_100
  value: 0.9278390373488724
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_1.q_100
  value: 0.9274591651664654
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_1.q_100
  value: 0.9276481550925569
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_1.q_200
  value: 0.9240429179712033
  stderr: 0.000823659514681108
- name: model2_event_average.n2000.ratio_1.q_200
  value: 0.9243867828982202
  stderr: 0.0008277429598374663
- name: model2_peculiar.n2000.ratio_1.q_200
  value: 0.9274365944569121
  stderr: 0.0008417675812955921
- name: recursion.gamma.n2000.ratio_1.q_200
  value: 0.927117747271949
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_1.q_200
  value: 0.9264197991705716
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_1.q_200
  value: 0.9267652524462946
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_1.q_300
  value: 0.9225518957674219
  stderr: 0.000985455296814751
- name: model2_event_average.n2000.ratio_1.q_300
  value: 0.9230555616773596
  stderr: 0.0010117568534946321
- name: model2_peculiar.n2000.ratio_1.q_300
  value: 0.9275532401519033
  stderr: 0.0009387319164335437
- name: recursion.gamma.n2000.ratio_1.q_300
  value: 0.9269816012142328
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_1.q_300
  value: 0.9259661124554434
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_1.q_300
  value: 0.9264661413111513
  stderr: 0.0
- name: deviation.total.n200.ratio_1.q_1
  value: 0.0006480752198926298
  stderr: 0.0006506930410259235
- name: deviation.phase.n200.ratio_1.q_1
  value: 0.00011560295511203744
  stderr: 1.634482330885454e-6
- name: deviation.centre_of_mass.n200.ratio_1.q_1
  value: -0.006668437713002406
  stderr: 0.00005092660910648113
- name: deviation.left_over.n200.ratio_1.q_1
  value: 0.007200909977782999
  stderr: 0.0006581374369005325
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_1
  value: -0.006640562912791803
  stderr: 2.5843810108370347e-6
- name: deviation.total.n200.ratio_1.q_2
  value: -0.0006243893206081541
  stderr: 0.00073281010291313
- name: deviation.phase.n200.ratio_1.q_2
  value: 0.00018288153242673744
  stderr: 2.522355609212362e-6
- name: deviation.centre_of_mass.n200.ratio_1.q_2
  value: -0.006725146764356094
  stderr: 0.00005828226066660562
- name: deviation.left_over.n200.ratio_1.q_2
  value: 0.005917875911321202
  stderr: 0.0007299863821027056
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_2
  value: -0.0065881181361628904
  stderr: 2.9380864856977797e-6
- name: deviation.total.n200.ratio_1.q_3
  value: -0.00017163078415438626
  stderr: 0.0008844569812144766
- name: deviation.phase.n200.ratio_1.q_3
  value: 0.00022270539929436506
  stderr: 4.3383931884950875e-6
- name: deviation.centre_of_mass.n200.ratio_1.q_3
  value: -0.00685297080471603
  stderr: 0.00005157199648281581
- name: deviation.left_over.n200.ratio_1.q_3
  value: 0.0064586346212672785
  stderr: 0.0008962558531657826
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_3
  value: -0.006559686867710579
  stderr: 3.56728254961845e-6
- name: deviation.total.n200.ratio_1.q_5
  value: 0.0007574910078288477
  stderr: 0.000616807909984421
- name: deviation.phase.n200.ratio_1.q_5
  value: 0.00031890870825457274
  stderr: 7.269609382993797e-6
- name: deviation.centre_of_mass.n200.ratio_1.q_5
  value: -0.006866024224405742
  stderr: 0.000048370156734548354
- name: deviation.left_over.n200.ratio_1.q_5
  value: 0.007304606523980017
  stderr: 0.0006368750398874625
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_5
  value: -0.006526849378407751
  stderr: 2.5035316270052324e-6
- name: deviation.total.n200.ratio_1.q_10
  value: -0.0005115490187406202
  stderr: 0.0010296614291276857
- name: deviation.phase.n200.ratio_1.q_10
  value: 0.0004261385374333404
  stderr: 0.00001157589458025076
- name: deviation.centre_of_mass.n200.ratio_1.q_10
  value: -0.007513976491393293
  stderr: 0.0001169383836807959
- name: deviation.left_over.n200.ratio_1.q_10
  value: 0.006576288935219332
  stderr: 0.0010197048716568625
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_10
  value: -0.006481288031938481
  stderr: 4.218630439398885e-6
- name: deviation.total.n200.ratio_1.q_20
  value: -0.005334180993064486
  stderr: 0.0007563002521213415
- name: deviation.phase.n200.ratio_1.q_20
  value: 0.0006226542518174005
  stderr: 0.00003039958094933852
- name: deviation.centre_of_mass.n200.ratio_1.q_20
  value: -0.00864940051119667
  stderr: 0.00011195472920954997
- name: deviation.left_over.n200.ratio_1.q_20
  value: 0.0026925652663147837
  stderr: 0.0008114621976370089
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_20
  value: -0.006433938090246616
  stderr: 3.113054165737862e-6
- name: deviation.total.n200.ratio_1.q_30
  value: -0.00359575992556993
  stderr: 0.0014695768717236039
- name: deviation.phase.n200.ratio_1.q_30
  value: 0.0008201689198215067
  stderr: 0.00004025505597975294
- name: deviation.centre_of_mass.n200.ratio_1.q_30
  value: -0.009817744411986795
  stderr: 0.00017805444409461606
- name: deviation.left_over.n200.ratio_1.q_30
  value: 0.005401815566595358
  stderr: 0.0014077496309261239
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_30
  value: -0.006429951481214724
  stderr: 5.972578822988322e-6
- name: deviation.total.n200.ratio_1.q_50
  value: -0.004715808843845037
  stderr: 0.0013603028514264826
- name: deviation.phase.n200.ratio_1.q_50
  value: 0.0012797382581607453
  stderr: 0.00007090203860246304
- name: deviation.centre_of_mass.n200.ratio_1.q_50
  value: -0.012362939906824577
  stderr: 0.00033374209314175466
- name: deviation.left_over.n200.ratio_1.q_50
  value: 0.0063673928048187944
  stderr: 0.00145080802050274
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_50
  value: -0.0064145789671981035
  stderr: 5.426117797710488e-6
- name: deviation.total.n200.ratio_1.q_100
  value: -0.011352874887430309
  stderr: 0.0011170681132482603
  headline: true
- name: deviation.phase.n200.ratio_1.q_100
  value: 0.0024229418052661433
  stderr: 0.0002075935827136309
  headline: true
- name: deviation.centre_of_mass.n200.ratio_1.q_100
  value: -0.017690097671472338
  stderr: 0.0003126509315780085
  headline: true
- name: deviation.left_over.n200.ratio_1.q_100
  value: 0.003914280978775886
  stderr: 0.0009271595039889077
  headline: true
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_100
  value: -0.0063753096497636275
  stderr: 4.29588324979883e-6
  headline: true
- name: deviation.total.n200.ratio_1.q_200
  value: -0.020323005855767184
  stderr: 0.0013594953999772328
- name: deviation.phase.n200.ratio_1.q_200
  value: 0.004634873269020567
  stderr: 0.00025656383521240387
- name: deviation.centre_of_mass.n200.ratio_1.q_200
  value: -0.031062411733755346
  stderr: 0.0009824693738420378
- name: deviation.left_over.n200.ratio_1.q_200
  value: 0.006104532608967594
  stderr: 0.0007288931112228203
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_200
  value: -0.006324984044385751
  stderr: 5.2656311801616106e-6
- name: deviation.total.n200.ratio_1.q_300
  value: -0.03067827933031375
  stderr: 0.0013618699410857813
- name: deviation.phase.n200.ratio_1.q_300
  value: 0.007255159044063597
  stderr: 0.00048579979390359095
- name: deviation.centre_of_mass.n200.ratio_1.q_300
  value: -0.04363895599523282
  stderr: 0.0008915055686850138
- name: deviation.left_over.n200.ratio_1.q_300
  value: 0.005705517620855471
  stderr: 0.0007750554093780042
- name: deviation.centre_of_mass_floor.n200.ratio_1.q_300
  value: -0.006269138014082243
  stderr: 5.035303940605897e-6
- name: model2_before_heating.n200.ratio_5.q_1
  value: 0.326780717837484
  stderr: 0.0001867048899380734
- name: model2_event_average.n200.ratio_5.q_1
  value: 0.3260554826097823
  stderr: 0.00018656096475175939
- name: model2_peculiar.n200.ratio_5.q_1
  value: 0.3293152912378605
  stderr: 0.00018426935874352602
- name: recursion.gamma.n200.ratio_5.q_1
  value: 0.3247072364304417
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_5.q_1
  value: 0.326151394635353
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_5.q_1
  value: 0.3254287871469776
  stderr: 0.0
- name: model2_before_heating.n200.ratio_5.q_2
  value: 0.4097560626736675
  stderr: 0.0003530454538008733
- name: model2_event_average.n200.ratio_5.q_2
  value: 0.40843311846569097
  stderr: 0.0003515156833441128
- name: model2_peculiar.n200.ratio_5.q_2
  value: 0.41210576513495945
  stderr: 0.0003573741800111608
- name: recursion.gamma.n200.ratio_5.q_2
  value: 0.4060240427431938
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_5.q_2
  value: 0.4086561590262277
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_5.q_2
  value: 0.4073390762653875
  stderr: 0.0
- name: model2_before_heating.n200.ratio_5.q_3
  value: 0.46787582234251035
  stderr: 0.0003749326360469871
- name: model2_event_average.n200.ratio_5.q_3
  value: 0.4660555709867829
  stderr: 0.00037356225548581715
- name: model2_peculiar.n200.ratio_5.q_3
  value: 0.47003065547545986
  stderr: 0.00036737440501186737
- name: recursion.gamma.n200.ratio_5.q_3
  value: 0.4632146067020466
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_5.q_3
  value: 0.46685043354693667
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_5.q_3
  value: 0.4650312944071957
  stderr: 0.0
- name: model2_before_heating.n200.ratio_5.q_5
  value: 0.5448547500634696
  stderr: 0.0005567936103533216
- name: model2_event_average.n200.ratio_5.q_5
  value: 0.5422080378928726
  stderr: 0.0005508861562185814
- name: model2_peculiar.n200.ratio_5.q_5
  value: 0.5468694348485927
  stderr: 0.0005661318132483765
- name: recursion.gamma.n200.ratio_5.q_5
  value: 0.5382772370783824
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_5.q_5
  value: 0.5435647451961533
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_5.q_5
  value: 0.5409203454685335
  stderr: 0.0
- name: model2_before_heating.n200.ratio_5.q_10
  value: 0.6376250381207205
  stderr: 0.0005452612450052037
- name: model2_event_average.n200.ratio_5.q_10
  value: 0.6334520867995392
  stderr: 0.0005424175848396797
- name: model2_peculiar.n200.ratio_5.q_10
  value: 0.6392777790556236
  stderr: 0.0005089944774113416
- name: recursion.gamma.n200.ratio_5.q_10
  value: 0.6299497109358819
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_5.q_10
  value: 0.6383551888850147
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_5.q_10
  value: 0.6341580195139759
  stderr: 0.0
- name: model2_before_heating.n200.ratio_5.q_20
  value: 0.7083204733409226
  stderr: 0.0004908665460750249
- name: model2_event_average.n200.ratio_5.q_20
  value: 0.7018090717352126
  stderr: 0.0004855370676542082
- name: model2_peculiar.n200.ratio_5.q_20
  value: 0.7092747665750772
  stderr: 0.0005104335638784022
- name: recursion.gamma.n200.ratio_5.q_20
  value: 0.6962852121095985
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_5.q_20
  value: 0.7095105161297431
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_5.q_20
  value: 0.7029310764489811
  stderr: 0.0
- name: model2_before_heating.n200.ratio_5.q_30
  value: 0.7358567090878405
  stderr: 0.0006179820904662477
- name: model2_event_average.n200.ratio_5.q_30
  value: 0.7273581244920168
  stderr: 0.0006109113454326975
- name: model2_peculiar.n200.ratio_5.q_30
  value: 0.7363709243300934
  stderr: 0.0006059925037738745
- name: recursion.gamma.n200.ratio_5.q_30
  value: 0.7221377364399345
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_5.q_30
  value: 0.7396411555331424
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_5.q_30
  value: 0.7309673626712903
  stderr: 0.0
- name: model2_before_heating.n200.ratio_5.q_50
  value: 0.7616599957798559
  stderr: 0.0009261153701817678
- name: model2_event_average.n200.ratio_5.q_50
  value: 0.7493559535544498
  stderr: 0.000898269710152312
- name: model2_peculiar.n200.ratio_5.q_50
  value: 0.7611953728804761
  stderr: 0.0008282487698102977
- name: recursion.gamma.n200.ratio_5.q_50
  value: 0.7427307699767962
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_5.q_50
  value: 0.7683439394984797
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_5.q_50
  value: 0.7557524804006548
  stderr: 0.0
- name: model2_before_heating.n200.ratio_5.q_100
  value: 0.7823121082276807
  stderr: 0.0006202006626923289
- name: model2_event_average.n200.ratio_5.q_100
  value: 0.761611080992007
  stderr: 0.0005699418521963142
- name: model2_peculiar.n200.ratio_5.q_100
  value: 0.7800852682702657
  stderr: 0.0008340601494862665
- name: recursion.gamma.n200.ratio_5.q_100
  value: 0.7524789494524966
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_5.q_100
  value: 0.79769512105306
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_5.q_100
  value: 0.7759163058625306
  stderr: 0.0
- name: model2_before_heating.n200.ratio_5.q_200
  value: 0.7941559705414404
  stderr: 0.0008827073324871795
- name: model2_event_average.n200.ratio_5.q_200
  value: 0.7593329049529157
  stderr: 0.0008709209518710578
- name: model2_peculiar.n200.ratio_5.q_200
  value: 0.7914963019925145
  stderr: 0.0007132169940954828
- name: recursion.gamma.n200.ratio_5.q_200
  value: 0.7416284846792459
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_5.q_200
  value: 0.8251242815536389
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_5.q_200
  value: 0.7865600560682059
  stderr: 0.0
- name: model2_before_heating.n200.ratio_5.q_300
  value: 0.7956930886878187
  stderr: 0.0012142696834978079
- name: model2_event_average.n200.ratio_5.q_300
  value: 0.7498793653590221
  stderr: 0.0009280920669326705
- name: model2_peculiar.n200.ratio_5.q_300
  value: 0.7951511198245349
  stderr: 0.0005850452985608516
- name: recursion.gamma.n200.ratio_5.q_300
  value: 0.7229293392536636
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_5.q_300
  value: 0.8435749916217805
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_5.q_300
  value: 0.7901984366257889
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_5.q_1
  value: 0.3258524183435666
  stderr: 0.00019708455423262058
- name: model2_event_average.n2000.ratio_5.q_1
  value: 0.32578032285689656
  stderr: 0.0001970507497453673
- name: model2_peculiar.n2000.ratio_5.q_1
  value: 0.32609342733536173
  stderr: 0.00020056421219889688
- name: recursion.gamma.n2000.ratio_5.q_1
  value: 0.325804540223736
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_5.q_1
  value: 0.32594889241527697
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_5.q_1
  value: 0.32587671104075766
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_5.q_2
  value: 0.4081304386732749
  stderr: 0.00030662221137050556
- name: model2_event_average.n2000.ratio_5.q_2
  value: 0.4079988308490142
  stderr: 0.00030650232951384275
- name: model2_peculiar.n2000.ratio_5.q_2
  value: 0.408360376164862
  stderr: 0.0003069937927628888
- name: recursion.gamma.n2000.ratio_5.q_2
  value: 0.4078191183307872
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_5.q_2
  value: 0.40808212207716293
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_5.q_2
  value: 0.40795060997970617
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_5.q_3
  value: 0.4664998911175598
  stderr: 0.0004212253114998011
- name: model2_event_average.n2000.ratio_5.q_3
  value: 0.4663180075074174
  stderr: 0.0004210896363103792
- name: model2_peculiar.n2000.ratio_5.q_3
  value: 0.4667178502112045
  stderr: 0.0004172185072688909
- name: recursion.gamma.n2000.ratio_5.q_3
  value: 0.46551545002006817
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_5.q_3
  value: 0.4658786544162717
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_5.q_3
  value: 0.4656970400049162
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_5.q_5
  value: 0.542292019886948
  stderr: 0.0006272199798803623
- name: model2_event_average.n2000.ratio_5.q_5
  value: 0.5420276967243876
  stderr: 0.0006267919870105611
- name: model2_peculiar.n2000.ratio_5.q_5
  value: 0.5424957971108431
  stderr: 0.0006229142074748315
- name: recursion.gamma.n2000.ratio_5.q_5
  value: 0.5413166814596739
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_5.q_5
  value: 0.5418447245826137
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_5.q_5
  value: 0.54158069664788
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_5.q_10
  value: 0.6349797555162352
  stderr: 0.0005608300924137416
- name: model2_event_average.n2000.ratio_5.q_10
  value: 0.6345597491869365
  stderr: 0.00056055536745119
- name: model2_peculiar.n2000.ratio_5.q_10
  value: 0.6351711678145613
  stderr: 0.0005586989385719993
- name: recursion.gamma.n2000.ratio_5.q_10
  value: 0.6342728731118248
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_5.q_10
  value: 0.6351121300360318
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_5.q_10
  value: 0.6346925573764945
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_5.q_20
  value: 0.7032556275733575
  stderr: 0.0005114888666638265
- name: model2_event_average.n2000.ratio_5.q_20
  value: 0.7025973456993926
  stderr: 0.0005108124304318772
- name: model2_peculiar.n2000.ratio_5.q_20
  value: 0.7034337247484175
  stderr: 0.0005003862876796411
- name: recursion.gamma.n2000.ratio_5.q_20
  value: 0.7026278311173897
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_5.q_20
  value: 0.7039486076934465
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_5.q_20
  value: 0.703288551502491
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_5.q_30
  value: 0.7324996984556094
  stderr: 0.0009182934541540733
- name: model2_event_average.n2000.ratio_5.q_30
  value: 0.7316278066223321
  stderr: 0.0009164638542204569
- name: model2_peculiar.n2000.ratio_5.q_30
  value: 0.7325528976247765
  stderr: 0.0008856646221145461
- name: recursion.gamma.n2000.ratio_5.q_30
  value: 0.730356883621617
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_5.q_30
  value: 0.7321054978162103
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_5.q_30
  value: 0.7312319697842622
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_5.q_50
  value: 0.7540779502151875
  stderr: 0.0010997980685575719
- name: model2_event_average.n2000.ratio_5.q_50
  value: 0.7528096536629824
  stderr: 0.0010995015402181167
- name: model2_peculiar.n2000.ratio_5.q_50
  value: 0.7541505102565216
  stderr: 0.0011453108795026997
- name: recursion.gamma.n2000.ratio_5.q_50
  value: 0.7546421881381138
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_5.q_50
  value: 0.7572028358261699
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_5.q_50
  value: 0.7559246643036109
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_5.q_100
  value: 0.7771288504071416
  stderr: 0.0006330450888910365
- name: model2_event_average.n2000.ratio_5.q_100
  value: 0.7749012326931513
  stderr: 0.0006362827573882621
- name: model2_peculiar.n2000.ratio_5.q_100
  value: 0.7768896781402322
  stderr: 0.000672607023250012
- name: recursion.gamma.n2000.ratio_5.q_100
  value: 0.7737315075155361
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_5.q_100
  value: 0.778261954417901
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_5.q_100
  value: 0.7760050534147672
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_5.q_200
  value: 0.7882470115746661
  stderr: 0.0006076531074369382
- name: model2_event_average.n2000.ratio_5.q_200
  value: 0.7841206766504044
  stderr: 0.0006035440363870667
- name: model2_peculiar.n2000.ratio_5.q_200
  value: 0.7873730447364986
  stderr: 0.000630057226707279
- name: recursion.gamma.n2000.ratio_5.q_200
  value: 0.7823540784035604
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_5.q_200
  value: 0.7907798221883017
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_5.q_200
  value: 0.7865992721007785
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_5.q_300
  value: 0.7922888212786459
  stderr: 0.0009600656378951142
- name: model2_event_average.n2000.ratio_5.q_300
  value: 0.7862977866770986
  stderr: 0.000945824735154026
- name: model2_peculiar.n2000.ratio_5.q_300
  value: 0.7906887856615201
  stderr: 0.0007711661267725377
- name: recursion.gamma.n2000.ratio_5.q_300
  value: 0.7839912701775383
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_5.q_300
  value: 0.7963007317733984
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_5.q_300
  value: 0.7902178421969704
  stderr: 0.0
- name: deviation.total.n200.ratio_5.q_1
  value: -0.0005939014389364505
  stderr: 0.0001865633837512687
- name: deviation.phase.n200.ratio_5.q_1
  value: -0.0007229709151599373
  stderr: 9.565013472883527e-7
- name: deviation.centre_of_mass.n200.ratio_5.q_1
  value: -0.0032598086280782312
  stderr: 0.000019391843148458527
- name: deviation.left_over.n200.ratio_5.q_1
  value: 0.003388878104301718
  stderr: 0.00018426935874352602
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_1
  value: -0.003446886763618262
  stderr: 1.08392385158172e-6
- name: deviation.total.n200.ratio_5.q_2
  value: -0.0009042632451219945
  stderr: 0.00034962743392535206
- name: deviation.phase.n200.ratio_5.q_2
  value: -0.0013189545394270419
  stderr: 2.502036814593152e-6
- name: deviation.centre_of_mass.n200.ratio_5.q_2
  value: -0.0036726466692684756
  stderr: 0.000020412070433810653
- name: deviation.left_over.n200.ratio_5.q_2
  value: 0.004087337963573523
  stderr: 0.0003573741800111608
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_2
  value: -0.0039159354258878065
  stderr: 1.9606685440240565e-6
- name: deviation.total.n200.ratio_5.q_3
  value: -0.0015351142485103275
  stderr: 0.0003726114936897319
- name: deviation.phase.n200.ratio_5.q_3
  value: -0.0018198420691862838
  stderr: 2.4260118796575772e-6
- name: deviation.centre_of_mass.n200.ratio_5.q_3
  value: -0.00397508448867695
  stderr: 0.000033101080782681814
- name: deviation.left_over.n200.ratio_5.q_3
  value: 0.004259812309352906
  stderr: 0.00036737440501186737
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_3
  value: -0.004232659594536614
  stderr: 2.0229639695379252e-6
- name: deviation.total.n200.ratio_5.q_5
  value: -0.0020966501381967095
  stderr: 0.0005484044971427244
- name: deviation.phase.n200.ratio_5.q_5
  value: -0.002650810305240281
  stderr: 5.402836358721612e-6
- name: deviation.centre_of_mass.n200.ratio_5.q_5
  value: -0.0046613969557200985
  stderr: 0.00006273773386174868
- name: deviation.left_over.n200.ratio_5.q_5
  value: 0.00521555712276367
  stderr: 0.0005661318132483765
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_5
  value: -0.004636879203863908
  stderr: 2.865015314486062e-6
- name: deviation.total.n200.ratio_5.q_10
  value: -0.00548622472574356
  stderr: 0.0005389890887155581
- name: deviation.phase.n200.ratio_5.q_10
  value: -0.004186506266188106
  stderr: 9.075598220513055e-6
- name: deviation.centre_of_mass.n200.ratio_5.q_10
  value: -0.005825692256084314
  stderr: 0.00007439297462023023
- name: deviation.left_over.n200.ratio_5.q_10
  value: 0.004525973796528859
  stderr: 0.0005089944774113416
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_10
  value: -0.005099688726369678
  stderr: 2.6815547095322202e-6
- name: deviation.total.n200.ratio_5.q_20
  value: -0.00812670078700417
  stderr: 0.0004777722780718922
- name: deviation.phase.n200.ratio_5.q_20
  value: -0.006607521825544471
  stderr: 0.00002416919326478629
- name: deviation.centre_of_mass.n200.ratio_5.q_20
  value: -0.0074656948398645895
  stderr: 0.00011348912235236839
- name: deviation.left_over.n200.ratio_5.q_20
  value: 0.00594651587840489
  stderr: 0.0005104335638784022
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_20
  value: -0.005431046302377895
  stderr: 2.3068910461282787e-6
- name: deviation.total.n200.ratio_5.q_30
  value: -0.012615112667115791
  stderr: 0.0005988336524151264
- name: deviation.phase.n200.ratio_5.q_30
  value: -0.008711790907952932
  stderr: 0.00003272325881831052
- name: deviation.centre_of_mass.n200.ratio_5.q_30
  value: -0.00901279983807668
  stderr: 0.00015837610353302748
- name: deviation.left_over.n200.ratio_5.q_30
  value: 0.0051094780789138206
  stderr: 0.0006059925037738745
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_30
  value: -0.005551516431581138
  stderr: 2.858627022763734e-6
- name: deviation.total.n200.ratio_5.q_50
  value: -0.019318982249022842
  stderr: 0.0008728573069924243
- name: deviation.phase.n200.ratio_5.q_50
  value: -0.012730920471571427
  stderr: 0.0000440028997049628
- name: deviation.centre_of_mass.n200.ratio_5.q_50
  value: -0.01183941932602628
  stderr: 0.00028213283307521617
- name: deviation.left_over.n200.ratio_5.q_50
  value: 0.005251357548574864
  stderr: 0.0008282487698102977
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_50
  value: -0.005653769349525661
  stderr: 4.1476303465301525e-6
- name: deviation.total.n200.ratio_5.q_100
  value: -0.0370243782655898
  stderr: 0.000582530184346367
  headline: true
- name: deviation.phase.n200.ratio_5.q_100
  value: -0.02262005520199728
  stderr: 0.00009782676324584643
  headline: true
- name: deviation.centre_of_mass.n200.ratio_5.q_100
  value: -0.01847418727825867
  stderr: 0.000400859981751124
  headline: true
- name: deviation.left_over.n200.ratio_5.q_100
  value: 0.004069864214666152
  stderr: 0.0008340601494862665
  headline: true
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_100
  value: -0.005710144236952042
  stderr: 2.6119622449709234e-6
  headline: true
- name: deviation.total.n200.ratio_5.q_200
  value: -0.06880242155789329
  stderr: 0.0007192969137608607
- name: deviation.phase.n200.ratio_5.q_200
  value: -0.04153075515226945
  stderr: 0.0002417591886344057
- name: deviation.centre_of_mass.n200.ratio_5.q_200
  value: -0.03216339703959881
  stderr: 0.0007347108983891321
- name: deviation.left_over.n200.ratio_5.q_200
  value: 0.004891730633974967
  stderr: 0.0007132169940954828
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_200
  value: -0.0056996963761895
  stderr: 3.99689164082599e-6
- name: deviation.total.n200.ratio_5.q_300
  value: -0.09945626979856537
  stderr: 0.0008317535843422203
- name: deviation.phase.n200.ratio_5.q_300
  value: -0.05911428982186939
  stderr: 0.00034003951855981096
- name: deviation.centre_of_mass.n200.ratio_5.q_300
  value: -0.04527175446551279
  stderr: 0.0006978201891681934
- name: deviation.left_over.n200.ratio_5.q_300
  value: 0.004929774488816818
  stderr: 0.0005850452985608516
- name: deviation.centre_of_mass_floor.n200.ratio_5.q_300
  value: -0.005656185742156317
  stderr: 4.283963287798384e-6
- name: model2_before_heating.n200.ratio_25.q_1
  value: 0.17918020338460666
  stderr: 0.0002317458798372921
- name: model2_event_average.n200.ratio_25.q_1
  value: 0.1783642313750723
  stderr: 0.00023101361297459726
- name: model2_peculiar.n200.ratio_25.q_1
  value: 0.18062692731106805
  stderr: 0.00022861549685445883
- name: recursion.gamma.n200.ratio_25.q_1
  value: 0.17658354734866857
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_25.q_1
  value: 0.17820051441343865
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_25.q_1
  value: 0.17739133606973465
  stderr: 0.0
- name: model2_before_heating.n200.ratio_25.q_2
  value: 0.27309463893112185
  stderr: 0.00025075512562436445
- name: model2_event_average.n200.ratio_25.q_2
  value: 0.27156735586902453
  stderr: 0.0002497494541113775
- name: model2_peculiar.n200.ratio_25.q_2
  value: 0.2743165238130319
  stderr: 0.0002516385949081188
- name: recursion.gamma.n200.ratio_25.q_2
  value: 0.2689348822220275
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_25.q_2
  value: 0.27196919474173853
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_25.q_2
  value: 0.2704504991540002
  stderr: 0.0
- name: model2_before_heating.n200.ratio_25.q_3
  value: 0.34081868712097824
  stderr: 0.00023478579373505514
- name: model2_event_average.n200.ratio_25.q_3
  value: 0.33867271178092945
  stderr: 0.00023294021129081086
- name: model2_peculiar.n200.ratio_25.q_3
  value: 0.3418522632838919
  stderr: 0.000245069395350178
- name: recursion.gamma.n200.ratio_25.q_3
  value: 0.3355160873976547
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_25.q_3
  value: 0.3397955943200424
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_25.q_3
  value: 0.33765369311536103
  stderr: 0.0
- name: model2_before_heating.n200.ratio_25.q_5
  value: 0.4327530582455372
  stderr: 0.0005049782659809728
- name: model2_event_average.n200.ratio_25.q_5
  value: 0.4295429243319366
  stderr: 0.000501089903561589
- name: model2_peculiar.n200.ratio_25.q_5
  value: 0.433407290783524
  stderr: 0.0004803346319900856
- name: recursion.gamma.n200.ratio_25.q_5
  value: 0.4250268422314103
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_25.q_5
  value: 0.4314252451575756
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_25.q_5
  value: 0.428223708028817
  stderr: 0.0
- name: model2_before_heating.n200.ratio_25.q_10
  value: 0.549023452289979
  stderr: 0.0006547085191031124
- name: model2_event_average.n200.ratio_25.q_10
  value: 0.5437565991393628
  stderr: 0.0006540735409527659
- name: model2_peculiar.n200.ratio_25.q_10
  value: 0.5489586916251123
  stderr: 0.0006522360659441859
- name: recursion.gamma.n200.ratio_25.q_10
  value: 0.5377499029503308
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_25.q_10
  value: 0.5482790714974288
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_25.q_10
  value: 0.5430173270137189
  stderr: 0.0
- name: model2_before_heating.n200.ratio_25.q_20
  value: 0.6369843484243984
  stderr: 0.0008203701261498141
- name: model2_event_average.n200.ratio_25.q_20
  value: 0.628563308764018
  stderr: 0.0008069634257662363
- name: model2_peculiar.n200.ratio_25.q_20
  value: 0.6354586896839304
  stderr: 0.0008369331574071728
- name: recursion.gamma.n200.ratio_25.q_20
  value: 0.6217560750216163
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_25.q_20
  value: 0.638757089572153
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_25.q_20
  value: 0.6302886296216181
  stderr: 0.0
- name: model2_before_heating.n200.ratio_25.q_30
  value: 0.6723256435074406
  stderr: 0.0007991885999542723
- name: model2_event_average.n200.ratio_25.q_30
  value: 0.6612376223110004
  stderr: 0.0007878187041377731
- name: model2_peculiar.n200.ratio_25.q_30
  value: 0.6696380860759737
  stderr: 0.0007477640927205641
- name: recursion.gamma.n200.ratio_25.q_30
  value: 0.655069048952796
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_25.q_30
  value: 0.6778100752379267
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_25.q_30
  value: 0.6665218461081152
  stderr: 0.0
- name: model2_before_heating.n200.ratio_25.q_50
  value: 0.7088233903873222
  stderr: 0.0008426424812247856
- name: model2_event_average.n200.ratio_25.q_50
  value: 0.6926129250029859
  stderr: 0.0007965444134564743
- name: model2_peculiar.n200.ratio_25.q_50
  value: 0.7044267423844744
  stderr: 0.0007126803234058614
- name: recursion.gamma.n200.ratio_25.q_50
  value: 0.6818399818929759
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_25.q_50
  value: 0.715432164052378
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_25.q_50
  value: 0.6988770714528553
  stderr: 0.0
- name: model2_before_heating.n200.ratio_25.q_100
  value: 0.738346997884133
  stderr: 0.0007252882083985048
- name: model2_event_average.n200.ratio_25.q_100
  value: 0.7107412348783467
  stderr: 0.0006880614047238543
- name: model2_peculiar.n200.ratio_25.q_100
  value: 0.7291039143511867
  stderr: 0.00039305985797263415
- name: recursion.gamma.n200.ratio_25.q_100
  value: 0.6945861302307824
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_25.q_100
  value: 0.7543349162731717
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_25.q_100
  value: 0.7254267746548636
  stderr: 0.0
- name: model2_before_heating.n200.ratio_25.q_200
  value: 0.7585444327539089
  stderr: 0.000977930182760698
- name: model2_event_average.n200.ratio_25.q_200
  value: 0.7119455026748428
  stderr: 0.0008197280192965739
- name: model2_peculiar.n200.ratio_25.q_200
  value: 0.744443509744756
  stderr: 0.0006889064068772894
- name: recursion.gamma.n200.ratio_25.q_200
  value: 0.6804016822559552
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_25.q_200
  value: 0.7910904399911405
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_25.q_200
  value: 0.7395244943475104
  stderr: 0.0
- name: model2_before_heating.n200.ratio_25.q_300
  value: 0.7677398798351334
  stderr: 0.001760511631096218
- name: model2_event_average.n200.ratio_25.q_300
  value: 0.7056397319954653
  stderr: 0.0015758774394654743
- name: model2_peculiar.n200.ratio_25.q_300
  value: 0.749893405583808
  stderr: 0.0006670408902196022
- name: recursion.gamma.n200.ratio_25.q_300
  value: 0.6560942577835107
  stderr: 0.0
- name: recursion_before_heating.gamma.n200.ratio_25.q_300
  value: 0.8160354342396952
  stderr: 0.0
- name: recursion_event_average.gamma.n200.ratio_25.q_300
  value: 0.7443568099706991
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_25.q_1
  value: 0.1783092647654926
  stderr: 0.00014927421115346287
- name: model2_event_average.n2000.ratio_25.q_1
  value: 0.17822827027475666
  stderr: 0.000149199312050392
- name: model2_peculiar.n2000.ratio_25.q_1
  value: 0.17845496582059345
  stderr: 0.0001513946961117161
- name: recursion.gamma.n2000.ratio_25.q_1
  value: 0.17781207985269695
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_25.q_1
  value: 0.1779737308822453
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_25.q_1
  value: 0.17789289842480885
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_25.q_2
  value: 0.27131625359761885
  stderr: 0.0002450229833906573
- name: model2_event_average.n2000.ratio_25.q_2
  value: 0.271164685323473
  stderr: 0.0002449118378487637
- name: model2_peculiar.n2000.ratio_25.q_2
  value: 0.2714419755722389
  stderr: 0.00024446800527542465
- name: recursion.gamma.n2000.ratio_25.q_2
  value: 0.2710039406845523
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_25.q_2
  value: 0.2713071986883415
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_25.q_2
  value: 0.2711555543203386
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_25.q_3
  value: 0.33888479490884027
  stderr: 0.00035638212671542676
- name: model2_event_average.n2000.ratio_25.q_3
  value: 0.33867075510143724
  stderr: 0.0003562301520059936
- name: model2_peculiar.n2000.ratio_25.q_3
  value: 0.338991499011087
  stderr: 0.0003593420646147953
- name: recursion.gamma.n2000.ratio_25.q_3
  value: 0.33822361244099286
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_25.q_3
  value: 0.338651220827107
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_25.q_3
  value: 0.3384373952169641
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_25.q_5
  value: 0.4292380883156446
  stderr: 0.0005032352374775566
- name: model2_event_average.n2000.ratio_25.q_5
  value: 0.42891866112859184
  stderr: 0.0005029784098424756
- name: model2_peculiar.n2000.ratio_25.q_5
  value: 0.4293126794112848
  stderr: 0.0005051235863726241
- name: recursion.gamma.n2000.ratio_25.q_5
  value: 0.42870334812179917
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_25.q_5
  value: 0.4293424868586263
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_25.q_5
  value: 0.4290228942685787
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_25.q_10
  value: 0.5434172590370713
  stderr: 0.00048024607932611754
- name: model2_event_average.n2000.ratio_25.q_10
  value: 0.542891160539143
  stderr: 0.00047976550613905346
- name: model2_peculiar.n2000.ratio_25.q_10
  value: 0.5433977722314837
  stderr: 0.0004837500697883342
- name: recursion.gamma.n2000.ratio_25.q_10
  value: 0.5431612023102772
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_25.q_10
  value: 0.5442127138534812
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_25.q_10
  value: 0.5436869867417707
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_25.q_20
  value: 0.6327529724860217
  stderr: 0.0007657867670172367
- name: model2_event_average.n2000.ratio_25.q_20
  value: 0.6319026310897852
  stderr: 0.0007646633396144071
- name: model2_peculiar.n2000.ratio_25.q_20
  value: 0.6325868995881173
  stderr: 0.0007733278115276632
- name: recursion.gamma.n2000.ratio_25.q_20
  value: 0.6298988284530993
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_25.q_20
  value: 0.6315969238416644
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_25.q_20
  value: 0.6307481969062051
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_25.q_30
  value: 0.6670554612466358
  stderr: 0.0006868206231751857
- name: model2_event_average.n2000.ratio_25.q_30
  value: 0.6659200885080745
  stderr: 0.000683603979241323
- name: model2_peculiar.n2000.ratio_25.q_30
  value: 0.6667417580637877
  stderr: 0.0006770541540015179
- name: recursion.gamma.n2000.ratio_25.q_30
  value: 0.6657287622137478
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_25.q_30
  value: 0.6680009096046268
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_25.q_30
  value: 0.6668656590718185
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_25.q_50
  value: 0.6995122429165771
  stderr: 0.0009139629600383165
- name: model2_event_average.n2000.ratio_25.q_50
  value: 0.6978275364013965
  stderr: 0.000911491195948952
- name: model2_peculiar.n2000.ratio_25.q_50
  value: 0.6991715642359472
  stderr: 0.0009147111076046735
- name: recursion.gamma.n2000.ratio_25.q_50
  value: 0.6974210991897956
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_25.q_50
  value: 0.7007799146854246
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_25.q_50
  value: 0.6991029187465955
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_25.q_100
  value: 0.7274075678546882
  stderr: 0.00048568556523665465
- name: model2_event_average.n2000.ratio_25.q_100
  value: 0.7244256102364246
  stderr: 0.0004833219837374299
- name: model2_peculiar.n2000.ratio_25.q_100
  value: 0.7260992149250993
  stderr: 0.0004741350114832009
- name: recursion.gamma.n2000.ratio_25.q_100
  value: 0.7225401215334744
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_25.q_100
  value: 0.7285286482397856
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_25.q_100
  value: 0.7255440830876575
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_25.q_200
  value: 0.7426115990179362
  stderr: 0.0007367048618530232
- name: model2_event_average.n2000.ratio_25.q_200
  value: 0.737127608057835
  stderr: 0.0007276095463431562
- name: model2_peculiar.n2000.ratio_25.q_200
  value: 0.7403797191053543
  stderr: 0.0006472397467279215
- name: recursion.gamma.n2000.ratio_25.q_200
  value: 0.7339467514103776
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_25.q_200
  value: 0.745129604905311
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_25.q_200
  value: 0.7395765430468295
  stderr: 0.0
- name: model2_before_heating.n2000.ratio_25.q_300
  value: 0.7487788846223186
  stderr: 0.0007994300757911924
- name: model2_event_average.n2000.ratio_25.q_300
  value: 0.7407813411531342
  stderr: 0.0007770100371509299
- name: model2_peculiar.n2000.ratio_25.q_300
  value: 0.7455754964777346
  stderr: 0.0006722534718917256
- name: recursion.gamma.n2000.ratio_25.q_300
  value: 0.7361168348213875
  stderr: 0.0
- name: recursion_before_heating.gamma.n2000.ratio_25.q_300
  value: 0.7524767967272665
  stderr: 0.0
- name: recursion_event_average.gamma.n2000.ratio_25.q_300
  value: 0.7443826016396258
  stderr: 0.0
- name: deviation.total.n200.ratio_25.q_1
  value: -0.00039620293413086816
  stderr: 0.00023006952688075087
- name: deviation.phase.n200.ratio_25.q_1
  value: -0.0008118771170087247
  stderr: 1.0381663608427809e-6
- name: deviation.centre_of_mass.n200.ratio_25.q_1
  value: -0.002262695935995762
  stderr: 9.584208749685796e-6
- name: deviation.left_over.n200.ratio_25.q_1
  value: 0.0026783701188736186
  stderr: 0.00022861549685445883
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_1
  value: -0.002558034010934296
  stderr: 1.438441380192882e-6
- name: deviation.total.n200.ratio_25.q_2
  value: -0.0011881057760431135
  stderr: 0.0002486007085002509
- name: deviation.phase.n200.ratio_25.q_2
  value: -0.0015217093652898916
  stderr: 1.882824263532431e-6
- name: deviation.centre_of_mass.n200.ratio_25.q_2
  value: -0.002749167944007369
  stderr: 0.000022405022774624044
- name: deviation.left_over.n200.ratio_25.q_2
  value: 0.003082771533254147
  stderr: 0.0002516385949081188
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_2
  value: -0.0031261227580730577
  stderr: 1.4894313514523992e-6
- name: deviation.total.n200.ratio_25.q_3
  value: -0.0019900670642633567
  stderr: 0.00023150865736760884
- name: deviation.phase.n200.ratio_25.q_3
  value: -0.002138492409395454
  stderr: 2.6021813455897e-6
- name: deviation.centre_of_mass.n200.ratio_25.q_3
  value: -0.003179551502962452
  stderr: 0.00002790335265144749
- name: deviation.left_over.n200.ratio_25.q_3
  value: 0.0033279768480945493
  stderr: 0.000245069395350178
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_3
  value: -0.0035199687145771597
  stderr: 1.345100332512189e-6
- name: deviation.total.n200.ratio_25.q_5
  value: -0.0027682217242292473
  stderr: 0.0004984988587492239
- name: deviation.phase.n200.ratio_25.q_5
  value: -0.003199672865549341
  stderr: 5.7827919157766355e-6
- name: deviation.centre_of_mass.n200.ratio_25.q_5
  value: -0.003864366451587442
  stderr: 0.000035897936158590906
- name: deviation.left_over.n200.ratio_25.q_5
  value: 0.004295817592907536
  stderr: 0.0004803346319900856
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_5
  value: -0.004033052655985636
  stderr: 2.7651383232415626e-6
- name: deviation.total.n200.ratio_25.q_10
  value: -0.005254761637756067
  stderr: 0.0006464496304258571
- name: deviation.phase.n200.ratio_25.q_10
  value: -0.0052501410778091895
  stderr: 0.000010134559006243242
- name: deviation.centre_of_mass.n200.ratio_25.q_10
  value: -0.005202092485749543
  stderr: 0.0000614734568833644
- name: deviation.left_over.n200.ratio_25.q_10
  value: 0.005197471925802666
  stderr: 0.0006522360659441859
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_10
  value: -0.004644929489058813
  stderr: 3.398812252554372e-6
- name: deviation.total.n200.ratio_25.q_20
  value: -0.010685478516769154
  stderr: 0.0007921725367441177
- name: deviation.phase.n200.ratio_25.q_20
  value: -0.008449549544387036
  stderr: 0.000020479087757271564
- name: deviation.centre_of_mass.n200.ratio_25.q_20
  value: -0.006895380919912375
  stderr: 0.0001037953362189391
- name: deviation.left_over.n200.ratio_25.q_20
  value: 0.004659451947530258
  stderr: 0.0008369331574071728
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_20
  value: -0.0050754863736808264
  stderr: 4.000503422490289e-6
- name: deviation.total.n200.ratio_25.q_30
  value: -0.01692920971893086
  stderr: 0.0007615078473413882
- name: deviation.phase.n200.ratio_25.q_30
  value: -0.011262871043615785
  stderr: 0.000040415844784501384
- name: deviation.centre_of_mass.n200.ratio_25.q_30
  value: -0.008400463764973387
  stderr: 0.00013720356280456068
- name: deviation.left_over.n200.ratio_25.q_30
  value: 0.0027341250896583125
  stderr: 0.0007477640927205641
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_30
  value: -0.005235965184802294
  stderr: 3.833098830189081e-6
- name: deviation.total.n200.ratio_25.q_50
  value: -0.023163122900356825
  stderr: 0.000779778940702697
- name: deviation.phase.n200.ratio_25.q_50
  value: -0.016647746194356716
  stderr: 0.00003567902017402531
- name: deviation.centre_of_mass.n200.ratio_25.q_50
  value: -0.011813817381488567
  stderr: 0.0002263975040341141
- name: deviation.left_over.n200.ratio_25.q_50
  value: 0.005298440675488458
  stderr: 0.0007126803234058614
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_50
  value: -0.005387234373038674
  stderr: 3.805178940861907e-6
- name: deviation.total.n200.ratio_25.q_100
  value: -0.04418863805928375
  stderr: 0.0006224230437029056
  headline: true
- name: deviation.phase.n200.ratio_25.q_100
  value: -0.029372107888777532
  stderr: 0.0000989948807275427
  headline: true
- name: deviation.centre_of_mass.n200.ratio_25.q_100
  value: -0.018362679472839982
  stderr: 0.0005018205118672907
  headline: true
- name: deviation.left_over.n200.ratio_25.q_100
  value: 0.0035461493023337676
  stderr: 0.00039305985797263415
  headline: true
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_100
  value: -0.005473372612692984
  stderr: 3.251823697200655e-6
  headline: true
- name: deviation.total.n200.ratio_25.q_200
  value: -0.08221373162763335
  stderr: 0.0007285993630786176
- name: deviation.phase.n200.ratio_25.q_200
  value: -0.05457565786091345
  stderr: 0.00019049079681107751
- name: deviation.centre_of_mass.n200.ratio_25.q_200
  value: -0.03249800706991324
  stderr: 0.000659835109885172
- name: deviation.left_over.n200.ratio_25.q_200
  value: 0.004859933303193342
  stderr: 0.0006889064068772894
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_200
  value: -0.005479062020330994
  stderr: 3.871309448958593e-6
- name: deviation.total.n200.ratio_25.q_300
  value: -0.11737424778592298
  stderr: 0.0011686442653213599
- name: deviation.phase.n200.ratio_25.q_300
  value: -0.07862672214928768
  stderr: 0.00045748290614878046
- name: deviation.centre_of_mass.n200.ratio_25.q_300
  value: -0.04425367358834276
  stderr: 0.0011709694084026238
- name: deviation.left_over.n200.ratio_25.q_300
  value: 0.005506147951707452
  stderr: 0.0006670408902196022
- name: deviation.centre_of_mass_floor.n200.ratio_25.q_300
  value: -0.00544922593531405
  stderr: 7.470335993327202e-6
- name: model2_heatings.h_1.ratio_1.q_100
  value: 0.9167109267065499
  stderr: 0.0009681017585677608
- name: model2_heatings.h_2.ratio_1.q_100
  value: 0.9175723885689601
  stderr: 0.0008986220069772179
- name: model2_heatings.h_10.ratio_1.q_100
  value: 0.9276428633456438
  stderr: 0.0014310324610134612
- name: model2_heatings_diff.h_1_minus_h_2.ratio_1
  value: -0.0008614618624102066
  stderr: 0.0013208870225593686
- name: model2_heatings_diff.h_1_minus_h_10.ratio_1
  value: -0.010931936639093975
  stderr: 0.0017277369358256582
- name: model2_heatings_diff.h_2_minus_h_10.ratio_1
  value: -0.010070474776683769
  stderr: 0.0016897856124070906
- name: model2_heatings.h_1.ratio_5.q_100
  value: 0.7513487973967983
  stderr: 0.0008194636623961148
- name: model2_heatings.h_2.ratio_5.q_100
  value: 0.740311346035245
  stderr: 0.0006717424224987349
- name: model2_heatings.h_10.ratio_5.q_100
  value: 0.6425241555970549
  stderr: 0.0008155277610320302
- name: model2_heatings_diff.h_1_minus_h_2.ratio_5
  value: 0.011037451361553319
  stderr: 0.0010596030276344638
- name: model2_heatings_diff.h_1_minus_h_10.ratio_5
  value: 0.10882464179974338
  stderr: 0.001156116872552931
- name: model2_heatings_diff.h_2_minus_h_10.ratio_5
  value: 0.09778719043819006
  stderr: 0.0010565620716258865
- name: model2_heatings.h_1.ratio_25.q_100
  value: 0.6985519352114071
  stderr: 0.0007361173007510161
- name: model2_heatings.h_2.ratio_25.q_100
  value: 0.6835265853859505
  stderr: 0.0005781283731220126
- name: model2_heatings.h_10.ratio_25.q_100
  value: 0.5568000507053578
  stderr: 0.00037416204852897813
- name: model2_heatings_diff.h_1_minus_h_2.ratio_25
  value: 0.015025349825456669
  stderr: 0.0009360027223644528
- name: model2_heatings_diff.h_1_minus_h_10.ratio_25
  value: 0.14175188450604936
  stderr: 0.0008257517296526622
- name: model2_heatings_diff.h_2_minus_h_10.ratio_25
  value: 0.1267265346805927
  stderr: 0.000688643343370214
