target: fig4
quality: paper
seed: 20071023
seeds: PCG64Mcg seeded with SplitMix64(base, case, point, replica); one stream per replica
code_version: 0.1.0+303a1bf719bb-dirty.src-192ba05c347a7069
replicas: 16
statistics:
- name: model3.gamma_inf.ratio_1
  value: 0.9258192993456205
  stderr: 0.0
  paper: 0.926
  headline: true
- name: model3_eq1_literal.gamma_inf.ratio_1
  value: 0.9332135417494873
  stderr: 0.0
  headline: true
- name: model3_p_half.gamma_inf.ratio_1
  value: 0.9258605472197706
  stderr: 0.0
- name: model3.gamma_inf.ratio_5
  value: 0.7980947787290491
  stderr: 0.0
  paper: 0.798
  headline: true
- name: model3_eq1_literal.gamma_inf.ratio_5
  value: 0.7120792896964694
  stderr: 0.0
  headline: true
- name: model3_p_half.gamma_inf.ratio_5
  value: 0.7975903614457837
  stderr: 0.0
- name: model3.gamma_inf.ratio_25
  value: 0.7548676718920458
  stderr: 0.0
  paper: 0.755
  headline: true
- name: model3_eq1_literal.gamma_inf.ratio_25
  value: 0.6420691217559849
  stderr: 0.0
  headline: true
- name: model3_p_half.gamma_inf.ratio_25
  value: 0.7541952821737837
  stderr: 0.0
- name: model2.n200.ratio_1.q_1
  value: 0.9792806177131709
  stderr: 0.0005520392566035352
- name: model2.n200.ratio_1.q_2
  value: 0.9673696057939921
  stderr: 0.0005578170508391027
- name: model2.n200.ratio_1.q_3
  value: 0.9604096852436332
  stderr: 0.0008061656806894672
- name: model2.n200.ratio_1.q_5
  value: 0.9495770431847649
  stderr: 0.000709849161634976
- name: model2.n200.ratio_1.q_10
  value: 0.9411973823174474
  stderr: 0.0007093716973318471
  headline: true
- name: model2.n200.ratio_1.q_20
  value: 0.9330731991357001
  stderr: 0.0010920253783345266
- name: model2.n200.ratio_1.q_30
  value: 0.9297092731927915
  stderr: 0.001074808160730658
- name: model2.n200.ratio_1.q_50
  value: 0.9242867558075399
  stderr: 0.0013573718068596898
- name: model2.n200.ratio_1.q_100
  value: 0.9165579432474609
  stderr: 0.0013867179617992808
  headline: true
- name: model2.n200.ratio_1.q_200
  value: 0.906834755829551
  stderr: 0.0009643668389490506
- name: model2.n200.ratio_1.q_300
  value: 0.8957617522552067
  stderr: 0.0013757205526204275
- name: model2.n2000.ratio_1.q_1
  value: 0.9782078105711793
  stderr: 0.0005010295120454444
- name: model2.n2000.ratio_1.q_2
  value: 0.9673692399803671
  stderr: 0.0008984675978752642
- name: model2.n2000.ratio_1.q_3
  value: 0.9600648194609069
  stderr: 0.0004797444718846172
- name: model2.n2000.ratio_1.q_5
  value: 0.9516171227256265
  stderr: 0.0009126466787768332
- name: model2.n2000.ratio_1.q_10
  value: 0.9395039897277477
  stderr: 0.0007953915970216534
  headline: true
- name: model2.n2000.ratio_1.q_20
  value: 0.9354052127848287
  stderr: 0.0014238157706810454
- name: model2.n2000.ratio_1.q_30
  value: 0.931485235831029
  stderr: 0.0011247474225607292
- name: model2.n2000.ratio_1.q_50
  value: 0.9279654810055832
  stderr: 0.00115109617353665
- name: model2.n2000.ratio_1.q_100
  value: 0.9243067209996171
  stderr: 0.0010640583991454531
  headline: true
- name: model2.n2000.ratio_1.q_200
  value: 0.9242493797386505
  stderr: 0.0009136182962775981
- name: model2.n2000.ratio_1.q_300
  value: 0.9239760513429465
  stderr: 0.0006827893942818918
- name: model3.gamma.ratio_1.q_10
  value: 0.9362654201652643
  stderr: 0.0
- name: closure.gamma.ratio_1.q_10
  value: 0.9405432960842635
  stderr: 0.0
- name: model3.gamma.ratio_1.q_100
  value: 0.927015517666031
  stderr: 0.0
- name: closure.gamma.ratio_1.q_100
  value: 0.9276472872195619
  stderr: 0.0
- name: model3_monte_carlo.gamma.ratio_1.q_1
  value: 0.9719095940564366
  stderr: 0.00006527054832882964
- name: model3_monte_carlo.gamma.ratio_1.q_10
  value: 0.9365676594857547
  stderr: 0.0002868840973509962
- name: model3_monte_carlo.gamma.ratio_1.q_100
  value: 0.9266866452805759
  stderr: 0.0013122483826114636
- name: model2.n200.ratio_5.q_1
  value: 0.3252872253116196
  stderr: 0.0001413813612119819
- name: model2.n200.ratio_5.q_2
  value: 0.4076786301620003
  stderr: 0.0003197859688236278
- name: model2.n200.ratio_5.q_3
  value: 0.4642836175944551
  stderr: 0.0004083855705340443
- name: model2.n200.ratio_5.q_5
  value: 0.5394558302654265
  stderr: 0.000493966573035205
- name: model2.n200.ratio_5.q_10
  value: 0.6294676970370092
  stderr: 0.000616506322481142
  headline: true
- name: model2.n200.ratio_5.q_20
  value: 0.6931230643793058
  stderr: 0.0007945721631068091
- name: model2.n200.ratio_5.q_30
  value: 0.7177404346885858
  stderr: 0.0006362529450482069
- name: model2.n200.ratio_5.q_50
  value: 0.7362072844401762
  stderr: 0.0010854064786181253
- name: model2.n200.ratio_5.q_100
  value: 0.7411557966010923
  stderr: 0.0010228229531750413
  headline: true
- name: model2.n200.ratio_5.q_200
  value: 0.7197668898368823
  stderr: 0.0007127422464701219
- name: model2.n200.ratio_5.q_300
  value: 0.6897733485254149
  stderr: 0.0008352429836065337
- name: model2.n2000.ratio_5.q_1
  value: 0.32628442191235346
  stderr: 0.00022494966645750326
- name: model2.n2000.ratio_5.q_2
  value: 0.40808023982935776
  stderr: 0.00029531592501005904
- name: model2.n2000.ratio_5.q_3
  value: 0.46589719385337813
  stderr: 0.00038083712026057366
- name: model2.n2000.ratio_5.q_5
  value: 0.5407276488773303
  stderr: 0.0004157386846896543
- name: model2.n2000.ratio_5.q_10
  value: 0.6347520677359485
  stderr: 0.0004586919415381906
  headline: true
- name: model2.n2000.ratio_5.q_20
  value: 0.702110419364131
  stderr: 0.0006523375308266717
- name: model2.n2000.ratio_5.q_30
  value: 0.728523761614133
  stderr: 0.0009308519355416913
- name: model2.n2000.ratio_5.q_50
  value: 0.7534044207483077
  stderr: 0.0009657968198209065
- name: model2.n2000.ratio_5.q_100
  value: 0.7731002325485388
  stderr: 0.0009308343691837567
  headline: true
- name: model2.n2000.ratio_5.q_200
  value: 0.7788845741121838
  stderr: 0.000509124505625354
- name: model2.n2000.ratio_5.q_300
  value: 0.7802725177388224
  stderr: 0.0006859780106580552
- name: model3.gamma.ratio_5.q_10
  value: 0.6789875054351935
  stderr: 0.0
- name: closure.gamma.ratio_5.q_10
  value: 0.6347518052590947
  stderr: 0.0
- name: model3.gamma.ratio_5.q_100
  value: 0.7835831277368418
  stderr: 0.0
- name: closure.gamma.ratio_5.q_100
  value: 0.7760154040555995
  stderr: 0.0
- name: model3_monte_carlo.gamma.ratio_5.q_1
  value: 0.371500974347546
  stderr: 0.00020325431438297028
- name: model3_monte_carlo.gamma.ratio_5.q_10
  value: 0.6790763736193275
  stderr: 0.000358380280798492
- name: model3_monte_carlo.gamma.ratio_5.q_100
  value: 0.7837467541381797
  stderr: 0.000946993557466293
- name: model2.n200.ratio_25.q_1
  value: 0.17751766243094858
  stderr: 0.00014145634226184984
- name: model2.n200.ratio_25.q_2
  value: 0.27001993497655896
  stderr: 0.000261260089406367
- name: model2.n200.ratio_25.q_3
  value: 0.3364468853676635
  stderr: 0.0002885717701253794
- name: model2.n200.ratio_25.q_5
  value: 0.42634484476951456
  stderr: 0.00046205298710317113
- name: model2.n200.ratio_25.q_10
  value: 0.5380760626334826
  stderr: 0.0006324286437636048
  headline: true
- name: model2.n200.ratio_25.q_20
  value: 0.6203641497780537
  stderr: 0.0009140213191492468
- name: model2.n200.ratio_25.q_30
  value: 0.6517443568232919
  stderr: 0.0009898540176567017
- name: model2.n200.ratio_25.q_50
  value: 0.6757638334316897
  stderr: 0.0006993839704086334
- name: model2.n200.ratio_25.q_100
  value: 0.6822294912988132
  stderr: 0.0008516533387356115
  headline: true
- name: model2.n200.ratio_25.q_200
  value: 0.6599217289478346
  stderr: 0.0007002425471061807
- name: model2.n200.ratio_25.q_300
  value: 0.627439915968875
  stderr: 0.0008574295127149577
- name: model2.n2000.ratio_25.q_1
  value: 0.17808967046419946
  stderr: 0.00016077283005946525
- name: model2.n2000.ratio_25.q_2
  value: 0.27118095437752143
  stderr: 0.00021536511546191148
- name: model2.n2000.ratio_25.q_3
  value: 0.33833429869414267
  stderr: 0.00028487602484365604
- name: model2.n2000.ratio_25.q_5
  value: 0.42841107507118736
  stderr: 0.00046284129623018326
- name: model2.n2000.ratio_25.q_10
  value: 0.5426367471819954
  stderr: 0.0004518783523335536
  headline: true
- name: model2.n2000.ratio_25.q_20
  value: 0.6285792935308199
  stderr: 0.0008802718425771008
- name: model2.n2000.ratio_25.q_30
  value: 0.6656716472647833
  stderr: 0.0006840492174452729
- name: model2.n2000.ratio_25.q_50
  value: 0.6962907180461746
  stderr: 0.0009242514044502588
- name: model2.n2000.ratio_25.q_100
  value: 0.7208720374611141
  stderr: 0.0007098976095831056
  headline: true
- name: model2.n2000.ratio_25.q_200
  value: 0.7310451449222889
  stderr: 0.0007311741704794562
- name: model2.n2000.ratio_25.q_300
  value: 0.733414511408407
  stderr: 0.0006245897541245127
- name: model3.gamma.ratio_25.q_10
  value: 0.5996479986247183
  stderr: 0.0
- name: closure.gamma.ratio_25.q_10
  value: 0.5437612196993097
  stderr: 0.0
- name: model3.gamma.ratio_25.q_100
  value: 0.7355757176821446
  stderr: 0.0
- name: closure.gamma.ratio_25.q_100
  value: 0.7255577650488529
  stderr: 0.0
- name: model3_monte_carlo.gamma.ratio_25.q_1
  value: 0.22904510913554835
  stderr: 0.0001643776139612613
- name: model3_monte_carlo.gamma.ratio_25.q_10
  value: 0.5995714290444902
  stderr: 0.0005368806615647463
- name: model3_monte_carlo.gamma.ratio_25.q_100
  value: 0.7357955183230128
  stderr: 0.0015848445404542937
