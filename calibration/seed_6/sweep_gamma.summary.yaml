target: sweep_gamma
quality: paper
seed: 791887688147548210
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 16
scene: paper/scenes/sweep_gamma.yaml
overrides:
- seed=791887688147548210
statistics:
- name: q_bulk.energy_ratio_1
  value: 52.06398901007515
  stderr: 0.16349361915420912
  headline: true
- name: q_bulk_a.energy_ratio_1
  value: 43.868216968646315
  stderr: 0.13219062777641144
- name: q_bulk_b.energy_ratio_1
  value: 59.443445592852754
  stderr: 0.2663036298508359
- name: gamma.edmd.energy_ratio_1
  value: 0.9082216293805669
  stderr: 0.0017410366114502264
  headline: true
- name: gamma.model2.energy_ratio_1
  value: 0.9249226985484075
  stderr: 0.0007093019111825881
  headline: true
- name: gamma.model3.energy_ratio_1
  value: 0.9280835924629913
  stderr: 6.882868733082144e-6
  headline: true
- name: gamma.model2_relative_speed.energy_ratio_1
  value: 0.8596726755932323
  stderr: 0.00042257606839543615
  headline: true
- name: gamma_shift.model2_relative_speed_minus_uniform.energy_ratio_1
  value: -0.06525002295517512
  stderr: 0.0008084659328340349
- name: centre_gamma.edmd.energy_ratio_1
  value: 0.9040094951344231
  stderr: 0.0019034871283239378
- name: pooled_central_gamma.edmd.energy_ratio_1
  value: 0.9104095288044441
  stderr: 0.0017654826497329199
- name: stationarity_z.gamma.edmd.energy_ratio_1
  value: 0.5898715253097742
  stderr: 1.0
- name: gamma_limit.model3.energy_ratio_1
  value: 0.9258192993456205
  stderr: 0.0
- name: q_bulk.energy_ratio_2
  value: 50.522201967841774
  stderr: 0.13444222990220023
  headline: true
- name: q_bulk_a.energy_ratio_2
  value: 43.66672622374772
  stderr: 0.22355147543250076
- name: q_bulk_b.energy_ratio_2
  value: 56.53659835772599
  stderr: 0.24617918566132832
- name: gamma.edmd.energy_ratio_2
  value: 0.8760328288794753
  stderr: 0.0015898730670077484
  headline: true
- name: gamma.model2.energy_ratio_2
  value: 0.8247511615341686
  stderr: 0.00043103374825478197
  headline: true
- name: gamma.model3.energy_ratio_2
  value: 0.8447451759907293
  stderr: 0.00003629587760918237
  headline: true
- name: gamma.model2_relative_speed.energy_ratio_2
  value: 0.7963710297857752
  stderr: 0.00029186141204724146
  headline: true
- name: gamma_shift.model2_relative_speed_minus_uniform.energy_ratio_2
  value: -0.028380131748393378
  stderr: 0.0005080207416381043
- name: centre_gamma.edmd.energy_ratio_2
  value: 0.8814665490778042
  stderr: 0.0020446033841070846
- name: pooled_central_gamma.edmd.energy_ratio_2
  value: 0.877787120150454
  stderr: 0.001651297645306206
- name: stationarity_z.gamma.edmd.energy_ratio_2
  value: 0.8950085916861801
  stderr: 1.0
- name: gamma_limit.model3.energy_ratio_2
  value: 0.8589583894424995
  stderr: 0.0
- name: q_bulk.energy_ratio_5
  value: 48.34033539878709
  stderr: 0.17197517499678922
  headline: true
- name: q_bulk_a.energy_ratio_5
  value: 43.83086885775694
  stderr: 0.21525810577479768
- name: q_bulk_b.energy_ratio_5
  value: 52.14431153959678
  stderr: 0.2973236327705606
- name: gamma.edmd.energy_ratio_5
  value: 0.8178491609258177
  stderr: 0.0018335551878792932
  headline: true
- name: gamma.model2.energy_ratio_5
  value: 0.7355161800438024
  stderr: 0.0005046630092777263
  headline: true
- name: gamma.model3.energy_ratio_5
  value: 0.7688287167818493
  stderr: 0.00009892600846141943
  headline: true
- name: gamma.model2_relative_speed.energy_ratio_5
  value: 0.7324627084697425
  stderr: 0.0002849492302895695
  headline: true
- name: gamma_shift.model2_relative_speed_minus_uniform.energy_ratio_5
  value: -0.003053471574059885
  stderr: 0.0005990270602924785
- name: centre_gamma.edmd.energy_ratio_5
  value: 0.8330626666197257
  stderr: 0.002928252238991024
- name: pooled_central_gamma.edmd.energy_ratio_5
  value: 0.8186750339433446
  stderr: 0.0018492372422200614
- name: stationarity_z.gamma.edmd.energy_ratio_5
  value: -0.8019622260407531
  stderr: 1.0
- name: gamma_limit.model3.energy_ratio_5
  value: 0.7980947787290491
  stderr: 0.0
- name: q_bulk.energy_ratio_10
  value: 46.40995666506802
  stderr: 0.12836299835464102
  headline: true
- name: q_bulk_a.energy_ratio_10
  value: 43.77900631552914
  stderr: 0.25110028003705215
- name: q_bulk_b.energy_ratio_10
  value: 48.559159818169476
  stderr: 0.16303534802041347
- name: gamma.edmd.energy_ratio_10
  value: 0.7848302981300909
  stderr: 0.0018804392500849805
  headline: true
- name: gamma.model2.energy_ratio_10
  value: 0.6978190528899305
  stderr: 0.00046269134669442994
  headline: true
- name: gamma.model3.energy_ratio_10
  value: 0.7357750457775132
  stderr: 0.0000948484381779848
  headline: true
- name: gamma.model2_relative_speed.energy_ratio_10
  value: 0.7006009726764658
  stderr: 0.0003966500949698724
  headline: true
- name: gamma_shift.model2_relative_speed_minus_uniform.energy_ratio_10
  value: 0.002781919786535303
  stderr: 0.0005783788693543879
- name: centre_gamma.edmd.energy_ratio_10
  value: 0.8077289119970843
  stderr: 0.0024454538183188612
- name: pooled_central_gamma.edmd.energy_ratio_10
  value: 0.7850457537906392
  stderr: 0.0018728656980622838
- name: stationarity_z.gamma.edmd.energy_ratio_10
  value: -1.048732796922382
  stderr: 1.0
- name: gamma_limit.model3.energy_ratio_10
  value: 0.7721981894230224
  stderr: 0.0
- name: q_bulk.energy_ratio_25
  value: 44.349221321408194
  stderr: 0.12392349471660342
  headline: true
- name: q_bulk_a.energy_ratio_25
  value: 44.04719823174175
  stderr: 0.13128871385630372
- name: q_bulk_b.energy_ratio_25
  value: 44.57934507146014
  stderr: 0.2272827072122872
- name: gamma.edmd.energy_ratio_25
  value: 0.7601812733731144
  stderr: 0.0015779764675116028
  headline: true
- name: gamma.model2.energy_ratio_25
  value: 0.671897834807934
  stderr: 0.0002736665847271499
  headline: true
- name: gamma.model3.energy_ratio_25
  value: 0.7127880457599081
  stderr: 0.00011049452312075479
  headline: true
- name: gamma.model2_relative_speed.energy_ratio_25
  value: 0.6731480801892882
  stderr: 0.0002737334664214613
  headline: true
- name: gamma_shift.model2_relative_speed_minus_uniform.energy_ratio_25
  value: 0.0012502453813542092
  stderr: 0.0003504127593901847
- name: centre_gamma.edmd.energy_ratio_25
  value: 0.7896793113679743
  stderr: 0.0025991817595245083
- name: pooled_central_gamma.edmd.energy_ratio_25
  value: 0.7597432104824842
  stderr: 0.0015692148253975758
- name: stationarity_z.gamma.edmd.energy_ratio_25
  value: -0.5555973267091976
  stderr: 1.0
- name: gamma_limit.model3.energy_ratio_25
  value: 0.7548676718920458
  stderr: 0.0
- name: q_bulk.energy_ratio_50
  value: 43.50674991714847
  stderr: 0.153961275022995
  headline: true
- name: q_bulk_a.energy_ratio_50
  value: 45.09537358687978
  stderr: 0.21939897075881637
- name: q_bulk_b.energy_ratio_50
  value: 42.34042244468755
  stderr: 0.17325431365157018
- name: gamma.edmd.energy_ratio_50
  value: 0.7543610633300303
  stderr: 0.0017483295449738244
  headline: true
- name: gamma.model2.energy_ratio_50
  value: 0.6621158033864606
  stderr: 0.00033981680484103627
  headline: true
- name: gamma.model3.energy_ratio_50
  value: 0.7044718702134569
  stderr: 0.00014746874556133095
  headline: true
- name: gamma.model2_relative_speed.energy_ratio_50
  value: 0.6621287635004691
  stderr: 0.0003236667093872123
  headline: true
- name: gamma_shift.model2_relative_speed_minus_uniform.energy_ratio_50
  value: 0.000012960114008531143
  stderr: 0.0005421893453183296
- name: centre_gamma.edmd.energy_ratio_50
  value: 0.7848207586215379
  stderr: 0.002465333619085244
- name: pooled_central_gamma.edmd.energy_ratio_50
  value: 0.7536389300486107
  stderr: 0.0017705680624451852
- name: stationarity_z.gamma.edmd.energy_ratio_50
  value: 0.5617599477768623
  stderr: 1.0
- name: gamma_limit.model3.energy_ratio_50
  value: 0.7487527292576425
  stderr: 0.0
- name: q_bulk.energy_ratio_100
  value: 42.8264785810047
  stderr: 0.0783757332949301
  headline: true
- name: q_bulk_a.energy_ratio_100
  value: 45.37432607787832
  stderr: 0.18435111933098994
- name: q_bulk_b.energy_ratio_100
  value: 41.06828082370222
  stderr: 0.12232071452490746
- name: gamma.edmd.energy_ratio_100
  value: 0.7512820219049298
  stderr: 0.001966875069105984
  headline: true
- name: gamma.model2.energy_ratio_100
  value: 0.6570830681492085
  stderr: 0.000286201115407494
  headline: true
- name: gamma.model3.energy_ratio_100
  value: 0.6999548320431312
  stderr: 0.00007795158620710426
  headline: true
- name: gamma.model2_relative_speed.energy_ratio_100
  value: 0.6552195385381254
  stderr: 0.00027228264683003777
  headline: true
- name: gamma_shift.model2_relative_speed_minus_uniform.energy_ratio_100
  value: -0.001863529611083048
  stderr: 0.0003992729797556037
- name: centre_gamma.edmd.energy_ratio_100
  value: 0.7856955739009998
  stderr: 0.0028873956297623894
- name: pooled_central_gamma.edmd.energy_ratio_100
  value: 0.7504376523359033
  stderr: 0.001981386530016472
- name: stationarity_z.gamma.edmd.energy_ratio_100
  value: 0.5273749457654828
  stderr: 1.0
- name: gamma_limit.model3.energy_ratio_100
  value: 0.7456276586807602
  stderr: 0.0
- name: gamma_drop.edmd.energy_ratio_1_to_energy_ratio_100
  value: 0.15693960747563718
  stderr: 0.002626748183568565
  headline: true
- name: gamma_drop.model2.energy_ratio_1_to_energy_ratio_100
  value: 0.267839630399199
  stderr: 0.0007648661841575727
  headline: true
- name: gamma_drop.model3.energy_ratio_1_to_energy_ratio_100
  value: 0.22812876041986008
  stderr: 0.0000782548635817637
  headline: true
