target: fig4
quality: paper
seed: 20071023
seeds: PCG64Mcg seeded with SplitMix64(base, case, point, replica); one stream per replica
code_version: 0.1.0+8ed8162d393a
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
  value: 0.9792922742630441
  stderr: 0.0005555267524637909
- name: model2.n200.ratio_1.q_2
  value: 0.9673818697303243
  stderr: 0.0005432782761237947
- name: model2.n200.ratio_1.q_3
  value: 0.9603650899282311
  stderr: 0.0008091526143891531
- name: model2.n200.ratio_1.q_5
  value: 0.949595228082752
  stderr: 0.0007351228390054209
- name: model2.n200.ratio_1.q_10
  value: 0.9412284848957392
  stderr: 0.0007033301055710731
  headline: true
- name: model2.n200.ratio_1.q_20
  value: 0.9330775267807748
  stderr: 0.0010949993989108557
- name: model2.n200.ratio_1.q_30
  value: 0.9298732420532327
  stderr: 0.0010718585991139336
- name: model2.n200.ratio_1.q_50
  value: 0.924639148559277
  stderr: 0.0013461220065694951
- name: model2.n200.ratio_1.q_100
  value: 0.916498728531795
  stderr: 0.0013063987241591867
  headline: true
- name: model2.n200.ratio_1.q_200
  value: 0.9073700563344674
  stderr: 0.0010364492217155772
- name: model2.n200.ratio_1.q_300
  value: 0.895786472881417
  stderr: 0.0013486060363182418
- name: model2.n2000.ratio_1.q_1
  value: 0.9782500811332071
  stderr: 0.0005001081207571089
- name: model2.n2000.ratio_1.q_2
  value: 0.9672448784968586
  stderr: 0.0008984578629965413
- name: model2.n2000.ratio_1.q_3
  value: 0.9601001740734644
  stderr: 0.0004804171900669477
- name: model2.n2000.ratio_1.q_5
  value: 0.9515058862737698
  stderr: 0.00092010965225975
- name: model2.n2000.ratio_1.q_10
  value: 0.9392500605612287
  stderr: 0.0008936817038165417
  headline: true
- name: model2.n2000.ratio_1.q_20
  value: 0.9348167344134052
  stderr: 0.0015240779141777719
- name: model2.n2000.ratio_1.q_30
  value: 0.932393175014131
  stderr: 0.0013151282914905997
- name: model2.n2000.ratio_1.q_50
  value: 0.9282796664820411
  stderr: 0.0013819376783471887
- name: model2.n2000.ratio_1.q_100
  value: 0.9252720163907848
  stderr: 0.0008138480117683226
  headline: true
- name: model2.n2000.ratio_1.q_200
  value: 0.924744883796925
  stderr: 0.0010193740976944747
- name: model2.n2000.ratio_1.q_300
  value: 0.9240168112220403
  stderr: 0.0007745902470511805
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
  value: 0.3252874278338748
  stderr: 0.0001406281163743389
- name: model2.n200.ratio_5.q_2
  value: 0.4076770727955457
  stderr: 0.00031565454825163003
- name: model2.n200.ratio_5.q_3
  value: 0.46427829551473393
  stderr: 0.00041645920576445137
- name: model2.n200.ratio_5.q_5
  value: 0.5394458072771884
  stderr: 0.0005029802799468854
- name: model2.n200.ratio_5.q_10
  value: 0.6294401836164881
  stderr: 0.0006058292150981728
  headline: true
- name: model2.n200.ratio_5.q_20
  value: 0.693165144309716
  stderr: 0.0008437595820779496
- name: model2.n200.ratio_5.q_30
  value: 0.7177810218239923
  stderr: 0.0005844130725355056
- name: model2.n200.ratio_5.q_50
  value: 0.7361810950674563
  stderr: 0.001133756455246987
- name: model2.n200.ratio_5.q_100
  value: 0.7411425723439953
  stderr: 0.0010119851959525168
  headline: true
- name: model2.n200.ratio_5.q_200
  value: 0.7195828153293189
  stderr: 0.0006890494419337826
- name: model2.n200.ratio_5.q_300
  value: 0.6901489456183854
  stderr: 0.000940266508993125
- name: model2.n2000.ratio_5.q_1
  value: 0.3262943181598773
  stderr: 0.00022910826144386417
- name: model2.n2000.ratio_5.q_2
  value: 0.40803643292592057
  stderr: 0.00028275411792005477
- name: model2.n2000.ratio_5.q_3
  value: 0.46594179390978907
  stderr: 0.0003810406836107965
- name: model2.n2000.ratio_5.q_5
  value: 0.5407998218734504
  stderr: 0.00045039830845936403
- name: model2.n2000.ratio_5.q_10
  value: 0.6346592994851229
  stderr: 0.0004122562339826007
  headline: true
- name: model2.n2000.ratio_5.q_20
  value: 0.7026157169794026
  stderr: 0.0008221850568369387
- name: model2.n2000.ratio_5.q_30
  value: 0.7284521132799835
  stderr: 0.0007826162250766965
- name: model2.n2000.ratio_5.q_50
  value: 0.752535539943004
  stderr: 0.0010939635586619848
- name: model2.n2000.ratio_5.q_100
  value: 0.7729144414700155
  stderr: 0.0009485659616726374
  headline: true
- name: model2.n2000.ratio_5.q_200
  value: 0.7789697995305338
  stderr: 0.0006808627636454027
- name: model2.n2000.ratio_5.q_300
  value: 0.7809495074487945
  stderr: 0.000771588076558502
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
  value: 0.17751186642138428
  stderr: 0.0001402662023508089
- name: model2.n200.ratio_25.q_2
  value: 0.2700209448436263
  stderr: 0.000258077022813449
- name: model2.n200.ratio_25.q_3
  value: 0.3364542487027749
  stderr: 0.00028388684907858024
- name: model2.n200.ratio_25.q_5
  value: 0.42632667898061477
  stderr: 0.0004561618241810733
- name: model2.n200.ratio_25.q_10
  value: 0.5379998072732355
  stderr: 0.0006349315978718624
  headline: true
- name: model2.n200.ratio_25.q_20
  value: 0.620319035860033
  stderr: 0.0009345199762247665
- name: model2.n200.ratio_25.q_30
  value: 0.6516701467199429
  stderr: 0.0009411932716134524
- name: model2.n200.ratio_25.q_50
  value: 0.6755860683049988
  stderr: 0.0006911445772676689
- name: model2.n200.ratio_25.q_100
  value: 0.6821937876563832
  stderr: 0.0008361843676106378
  headline: true
- name: model2.n200.ratio_25.q_200
  value: 0.6596802829492617
  stderr: 0.0006271586920505479
- name: model2.n200.ratio_25.q_300
  value: 0.6273995663182185
  stderr: 0.0009159674920962674
- name: model2.n2000.ratio_25.q_1
  value: 0.17808197207238077
  stderr: 0.00016503141317704471
- name: model2.n2000.ratio_25.q_2
  value: 0.27117519090535036
  stderr: 0.000212999253994754
- name: model2.n2000.ratio_25.q_3
  value: 0.33837306929642963
  stderr: 0.00029022379569208074
- name: model2.n2000.ratio_25.q_5
  value: 0.4284189047797122
  stderr: 0.0004518059494539959
- name: model2.n2000.ratio_25.q_10
  value: 0.5427585160619798
  stderr: 0.0004320849977837898
  headline: true
- name: model2.n2000.ratio_25.q_20
  value: 0.6290037938117264
  stderr: 0.0008196189401717759
- name: model2.n2000.ratio_25.q_30
  value: 0.6651080244254712
  stderr: 0.0005642165195427232
- name: model2.n2000.ratio_25.q_50
  value: 0.695882121619763
  stderr: 0.00097157442219321
- name: model2.n2000.ratio_25.q_100
  value: 0.7213088489760434
  stderr: 0.0007484685003439625
  headline: true
- name: model2.n2000.ratio_25.q_200
  value: 0.7311839487373416
  stderr: 0.000679761215880608
- name: model2.n2000.ratio_25.q_300
  value: 0.7333776505249078
  stderr: 0.0005866648871984766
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
