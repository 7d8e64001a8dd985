target: fig4
quality: paper
seed: 20071023
seeds: PCG64Mcg seeded with SplitMix64(base, case, point, replica); one stream per replica
code_version: 0.1.0+unknown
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
  value: 0.9792922742630439
  stderr: 0.0005555267524638071
- name: model2.n200.ratio_1.q_2
  value: 0.967381869730324
  stderr: 0.0005432782761238038
- name: model2.n200.ratio_1.q_3
  value: 0.9603650899282308
  stderr: 0.0008091526143891369
- name: model2.n200.ratio_1.q_5
  value: 0.9495952280827517
  stderr: 0.0007351228390054165
- name: model2.n200.ratio_1.q_10
  value: 0.9412284848957392
  stderr: 0.0007033301055710509
  headline: true
- name: model2.n200.ratio_1.q_20
  value: 0.9330775267807749
  stderr: 0.0010949993989108672
- name: model2.n200.ratio_1.q_30
  value: 0.9298732420532324
  stderr: 0.0010718585991139182
- name: model2.n200.ratio_1.q_50
  value: 0.924639148559277
  stderr: 0.001346122006569495
- name: model2.n200.ratio_1.q_100
  value: 0.9164987285317946
  stderr: 0.0013063987241592114
  headline: true
- name: model2.n200.ratio_1.q_200
  value: 0.9073700563344673
  stderr: 0.0010364492217155418
- name: model2.n200.ratio_1.q_300
  value: 0.8957864728814173
  stderr: 0.0013486060363182373
- name: model2.n2000.ratio_1.q_1
  value: 0.9782500811332072
  stderr: 0.0005001081207571013
- name: model2.n2000.ratio_1.q_2
  value: 0.9672448784968585
  stderr: 0.0008984578629965383
- name: model2.n2000.ratio_1.q_3
  value: 0.9601001740734638
  stderr: 0.0004804171900669422
- name: model2.n2000.ratio_1.q_5
  value: 0.9515058862737693
  stderr: 0.0009201096522597383
- name: model2.n2000.ratio_1.q_10
  value: 0.9392500605612284
  stderr: 0.000893681703816538
  headline: true
- name: model2.n2000.ratio_1.q_20
  value: 0.934816734413405
  stderr: 0.0015240779141777992
- name: model2.n2000.ratio_1.q_30
  value: 0.9323931750141304
  stderr: 0.0013151282914906084
- name: model2.n2000.ratio_1.q_50
  value: 0.9282796664820411
  stderr: 0.0013819376783471944
- name: model2.n2000.ratio_1.q_100
  value: 0.9252720163907846
  stderr: 0.0008138480117682918
  headline: true
- name: model2.n2000.ratio_1.q_200
  value: 0.9247448837969249
  stderr: 0.0010193740976945226
- name: model2.n2000.ratio_1.q_300
  value: 0.9240168112220396
  stderr: 0.0007745902470511739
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
  value: 0.9718452953709098
  stderr: 0.00004074795599120627
- name: model3_monte_carlo.gamma.ratio_1.q_10
  value: 0.9365750411286575
  stderr: 0.00017259082558757777
- name: model3_monte_carlo.gamma.ratio_1.q_100
  value: 0.9265009025601569
  stderr: 0.0008891527136922589
- name: model2.n200.ratio_5.q_1
  value: 0.32528742783387476
  stderr: 0.00014062811637434263
- name: model2.n200.ratio_5.q_2
  value: 0.4076770727955456
  stderr: 0.0003156545482516221
- name: model2.n200.ratio_5.q_3
  value: 0.4642782955147338
  stderr: 0.0004164592057644371
- name: model2.n200.ratio_5.q_5
  value: 0.5394458072771883
  stderr: 0.0005029802799468861
- name: model2.n200.ratio_5.q_10
  value: 0.6294401836164875
  stderr: 0.0006058292150981755
  headline: true
- name: model2.n200.ratio_5.q_20
  value: 0.6931651443097155
  stderr: 0.0008437595820779619
- name: model2.n200.ratio_5.q_30
  value: 0.7177810218239921
  stderr: 0.0005844130725355072
- name: model2.n200.ratio_5.q_50
  value: 0.7361810950674561
  stderr: 0.0011337564552470103
- name: model2.n200.ratio_5.q_100
  value: 0.7411425723439949
  stderr: 0.0010119851959524983
  headline: true
- name: model2.n200.ratio_5.q_200
  value: 0.7195828153293184
  stderr: 0.0006890494419337674
- name: model2.n200.ratio_5.q_300
  value: 0.6901489456183847
  stderr: 0.0009402665089931194
- name: model2.n2000.ratio_5.q_1
  value: 0.32629431815987725
  stderr: 0.00022910826144387306
- name: model2.n2000.ratio_5.q_2
  value: 0.40803643292592057
  stderr: 0.0002827541179200487
- name: model2.n2000.ratio_5.q_3
  value: 0.46594179390978896
  stderr: 0.0003810406836107909
- name: model2.n2000.ratio_5.q_5
  value: 0.5407998218734503
  stderr: 0.0004503983084593434
- name: model2.n2000.ratio_5.q_10
  value: 0.634659299485123
  stderr: 0.00041225623398262375
  headline: true
- name: model2.n2000.ratio_5.q_20
  value: 0.7026157169794023
  stderr: 0.0008221850568369281
- name: model2.n2000.ratio_5.q_30
  value: 0.7284521132799835
  stderr: 0.0007826162250766859
- name: model2.n2000.ratio_5.q_50
  value: 0.7525355399430036
  stderr: 0.0010939635586619827
- name: model2.n2000.ratio_5.q_100
  value: 0.772914441470015
  stderr: 0.0009485659616726383
  headline: true
- name: model2.n2000.ratio_5.q_200
  value: 0.7789697995305328
  stderr: 0.0006808627636453701
- name: model2.n2000.ratio_5.q_300
  value: 0.780949507448794
  stderr: 0.0007715880765585032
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
  value: 0.37152661965947104
  stderr: 0.0001045756513010866
- name: model3_monte_carlo.gamma.ratio_5.q_10
  value: 0.6790645105417996
  stderr: 0.0002819140952085038
- name: model3_monte_carlo.gamma.ratio_5.q_100
  value: 0.7833359364565436
  stderr: 0.0006640819423654618
- name: model2.n200.ratio_25.q_1
  value: 0.17751186642138422
  stderr: 0.0001402662023508035
- name: model2.n200.ratio_25.q_2
  value: 0.2700209448436262
  stderr: 0.0002580770228134538
- name: model2.n200.ratio_25.q_3
  value: 0.3364542487027748
  stderr: 0.00028388684907857797
- name: model2.n200.ratio_25.q_5
  value: 0.42632667898061466
  stderr: 0.0004561618241810877
- name: model2.n200.ratio_25.q_10
  value: 0.5379998072732354
  stderr: 0.0006349315978718614
  headline: true
- name: model2.n200.ratio_25.q_20
  value: 0.6203190358600326
  stderr: 0.0009345199762247705
- name: model2.n200.ratio_25.q_30
  value: 0.6516701467199429
  stderr: 0.0009411932716134478
- name: model2.n200.ratio_25.q_50
  value: 0.6755860683049983
  stderr: 0.0006911445772676576
- name: model2.n200.ratio_25.q_100
  value: 0.6821937876563826
  stderr: 0.0008361843676106136
  headline: true
- name: model2.n200.ratio_25.q_200
  value: 0.6596802829492613
  stderr: 0.0006271586920505431
- name: model2.n200.ratio_25.q_300
  value: 0.6273995663182178
  stderr: 0.0009159674920962433
- name: model2.n2000.ratio_25.q_1
  value: 0.17808197207238075
  stderr: 0.00016503141317704333
- name: model2.n2000.ratio_25.q_2
  value: 0.2711751909053504
  stderr: 0.00021299925399475149
- name: model2.n2000.ratio_25.q_3
  value: 0.3383730692964295
  stderr: 0.0002902237956920835
- name: model2.n2000.ratio_25.q_5
  value: 0.428418904779712
  stderr: 0.00045180594945400115
- name: model2.n2000.ratio_25.q_10
  value: 0.5427585160619794
  stderr: 0.00043208499778379244
  headline: true
- name: model2.n2000.ratio_25.q_20
  value: 0.629003793811726
  stderr: 0.0008196189401717678
- name: model2.n2000.ratio_25.q_30
  value: 0.665108024425471
  stderr: 0.0005642165195427203
- name: model2.n2000.ratio_25.q_50
  value: 0.6958821216197624
  stderr: 0.0009715744221931977
- name: model2.n2000.ratio_25.q_100
  value: 0.7213088489760429
  stderr: 0.0007484685003439659
  headline: true
- name: model2.n2000.ratio_25.q_200
  value: 0.7311839487373408
  stderr: 0.0006797612158806012
- name: model2.n2000.ratio_25.q_300
  value: 0.7333776505249071
  stderr: 0.0005866648871985089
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
  value: 0.2290810037899361
  stderr: 0.00009248513536572241
- name: model3_monte_carlo.gamma.ratio_25.q_10
  value: 0.5996949839959945
  stderr: 0.0003280050287852812
- name: model3_monte_carlo.gamma.ratio_25.q_100
  value: 0.7364732476101061
  stderr: 0.0009993657817887929
