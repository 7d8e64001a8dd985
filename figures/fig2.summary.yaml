target: fig2
quality: paper
seed: 2007103202
seeds: PCG64Mcg seeded with SplitMix64(base, case, point, replica); one stream per replica
code_version: 0.1.0+303a1bf719bb-dirty.src-192ba05c347a7069
replicas: 16
statistics:
- name: bulk_gamma.gaussian.ratio_1
  value: 0.9628680565152383
  stderr: 0.0027818199798459345
  headline: true
- name: wall_gamma.gaussian.ratio_1
  value: 0.930689498651279
  stderr: 0.00799576477174299
  headline: true
- name: wall_density_ratio.gaussian.ratio_1
  value: 2.313239757520171
  stderr: 0.018283791829538924
- name: centre_density_ratio.gaussian.ratio_1
  value: 0.6619132083452034
  stderr: 0.006106865557669712
  headline: true
- name: bulk_gamma.gaussian.ratio_5
  value: 0.9016287281990264
  stderr: 0.0017387435211254799
  headline: true
- name: wall_gamma.gaussian.ratio_5
  value: 0.3252398823849264
  stderr: 0.002293942172031831
  headline: true
- name: wall_density_ratio.gaussian.ratio_5
  value: 3.862401350145059
  stderr: 0.03294871978086288
- name: centre_density_ratio.gaussian.ratio_5
  value: 0.6552469711777307
  stderr: 0.0040234882636109815
  headline: true
- name: bulk_gamma.gaussian.ratio_25
  value: 0.8317228294314735
  stderr: 0.0015072041405477725
  headline: true
- name: wall_gamma.gaussian.ratio_25
  value: 0.1230197997364278
  stderr: 0.0006726671288301253
  headline: true
- name: wall_density_ratio.gaussian.ratio_25
  value: 5.508974573380686
  stderr: 0.03999070146578772
- name: centre_density_ratio.gaussian.ratio_25
  value: 0.664058257351959
  stderr: 0.004156911149173662
  headline: true
- name: bulk_gamma_spread.gaussian.ratio_5_minus_ratio_1
  value: -0.06123932831621193
  stderr: 0.0032805108493229934
- name: bulk_gamma_spread.gaussian.ratio_25_minus_ratio_5
  value: -0.06990589876755293
  stderr: 0.00230106352661985
- name: gamma_z.gaussian.ratio_1.bin_0
  value: 0.9278716908352731
  stderr: 0.009295049225576241
- name: density_ratio_z.gaussian.ratio_1.bin_0
  value: 2.367674300624891
  stderr: 0.03745431021739196
- name: gamma_z.gaussian.ratio_1.bin_1
  value: 0.9220671228835788
  stderr: 0.005370165976289634
- name: density_ratio_z.gaussian.ratio_1.bin_1
  value: 2.3170267827703044
  stderr: 0.036386441051029526
- name: gamma_z.gaussian.ratio_1.bin_2
  value: 0.9229934027385062
  stderr: 0.004481109170024947
- name: density_ratio_z.gaussian.ratio_1.bin_2
  value: 2.2142725943073316
  stderr: 0.033844376981764616
- name: gamma_z.gaussian.ratio_1.bin_3
  value: 0.9277033134542315
  stderr: 0.0051123648943898325
- name: density_ratio_z.gaussian.ratio_1.bin_3
  value: 2.1313721037771383
  stderr: 0.03632143651649457
- name: gamma_z.gaussian.ratio_1.bin_4
  value: 0.9263221235409023
  stderr: 0.005109931176395624
- name: density_ratio_z.gaussian.ratio_1.bin_4
  value: 2.0582700585801925
  stderr: 0.0337503631864895
- name: gamma_z.gaussian.ratio_1.bin_5
  value: 0.9338418808935267
  stderr: 0.006074888958850792
- name: density_ratio_z.gaussian.ratio_1.bin_5
  value: 1.958842075550642
  stderr: 0.028173383560709434
- name: gamma_z.gaussian.ratio_1.bin_6
  value: 0.9315551260216254
  stderr: 0.004551908205281685
- name: density_ratio_z.gaussian.ratio_1.bin_6
  value: 1.9033365131540116
  stderr: 0.024576685764218235
- name: gamma_z.gaussian.ratio_1.bin_7
  value: 0.9342637335569021
  stderr: 0.0037125374455536254
- name: density_ratio_z.gaussian.ratio_1.bin_7
  value: 1.8181144783815122
  stderr: 0.02855184550869301
- name: gamma_z.gaussian.ratio_1.bin_8
  value: 0.9345290142575265
  stderr: 0.00486585905248826
- name: density_ratio_z.gaussian.ratio_1.bin_8
  value: 1.7428679775426887
  stderr: 0.028060968270265683
- name: gamma_z.gaussian.ratio_1.bin_9
  value: 0.9383423330476537
  stderr: 0.005542972302088806
- name: density_ratio_z.gaussian.ratio_1.bin_9
  value: 1.6664130682774243
  stderr: 0.023895384504362602
- name: gamma_z.gaussian.ratio_1.bin_10
  value: 0.9494217637721619
  stderr: 0.005143142819543185
- name: density_ratio_z.gaussian.ratio_1.bin_10
  value: 1.585547690790855
  stderr: 0.023291559105920318
- name: gamma_z.gaussian.ratio_1.bin_11
  value: 0.9515455687946214
  stderr: 0.003663673113497564
- name: density_ratio_z.gaussian.ratio_1.bin_11
  value: 1.5199991577614353
  stderr: 0.024188402974207646
- name: gamma_z.gaussian.ratio_1.bin_12
  value: 0.9504294196085055
  stderr: 0.0039283844841128766
- name: density_ratio_z.gaussian.ratio_1.bin_12
  value: 1.4504408247289657
  stderr: 0.023156801522509884
- name: gamma_z.gaussian.ratio_1.bin_13
  value: 0.949425378068293
  stderr: 0.004913535780003285
- name: density_ratio_z.gaussian.ratio_1.bin_13
  value: 1.3779423872743524
  stderr: 0.019591837035226836
- name: gamma_z.gaussian.ratio_1.bin_14
  value: 0.9537151070003405
  stderr: 0.004895312204177311
- name: density_ratio_z.gaussian.ratio_1.bin_14
  value: 1.3026342236877393
  stderr: 0.016848081348294228
- name: gamma_z.gaussian.ratio_1.bin_15
  value: 0.9617082484581602
  stderr: 0.005007368015625222
- name: density_ratio_z.gaussian.ratio_1.bin_15
  value: 1.2347402638238727
  stderr: 0.01447060717044835
- name: gamma_z.gaussian.ratio_1.bin_16
  value: 0.9563020012269338
  stderr: 0.00535681471482672
- name: density_ratio_z.gaussian.ratio_1.bin_16
  value: 1.1759407759775422
  stderr: 0.01428868737267652
- name: gamma_z.gaussian.ratio_1.bin_17
  value: 0.9508762921100378
  stderr: 0.0050519672584780715
- name: density_ratio_z.gaussian.ratio_1.bin_17
  value: 1.1123308746371032
  stderr: 0.010817710337528092
- name: gamma_z.gaussian.ratio_1.bin_18
  value: 0.9473485591964125
  stderr: 0.004389860966353813
- name: density_ratio_z.gaussian.ratio_1.bin_18
  value: 1.056213079351454
  stderr: 0.009655120085022314
- name: gamma_z.gaussian.ratio_1.bin_19
  value: 0.9446378625346178
  stderr: 0.002964651060962317
- name: density_ratio_z.gaussian.ratio_1.bin_19
  value: 1.0006431140443637
  stderr: 0.008408446652061223
- name: gamma_z.gaussian.ratio_1.bin_20
  value: 0.9429615121505848
  stderr: 0.0033490937192924863
- name: density_ratio_z.gaussian.ratio_1.bin_20
  value: 0.9538745012087548
  stderr: 0.008058510632270472
- name: gamma_z.gaussian.ratio_1.bin_21
  value: 0.9424699351015293
  stderr: 0.004387787984808755
- name: density_ratio_z.gaussian.ratio_1.bin_21
  value: 0.9002733508045074
  stderr: 0.006419454001857999
- name: gamma_z.gaussian.ratio_1.bin_22
  value: 0.9300484650878997
  stderr: 0.0041376880987434
- name: density_ratio_z.gaussian.ratio_1.bin_22
  value: 0.8642630852996971
  stderr: 0.006394694982665163
- name: gamma_z.gaussian.ratio_1.bin_23
  value: 0.9240764278023335
  stderr: 0.0030638975678353437
- name: density_ratio_z.gaussian.ratio_1.bin_23
  value: 0.8274316193440371
  stderr: 0.006331013256254724
- name: gamma_z.gaussian.ratio_1.bin_24
  value: 0.914783774412793
  stderr: 0.002664948982159663
- name: density_ratio_z.gaussian.ratio_1.bin_24
  value: 0.7941324366459698
  stderr: 0.006312647302313967
- name: gamma_z.gaussian.ratio_1.bin_25
  value: 0.9026027604312522
  stderr: 0.004029545281280021
- name: density_ratio_z.gaussian.ratio_1.bin_25
  value: 0.7641083248339418
  stderr: 0.006645374928510348
- name: gamma_z.gaussian.ratio_1.bin_26
  value: 0.900658567838221
  stderr: 0.0034766839141894294
- name: density_ratio_z.gaussian.ratio_1.bin_26
  value: 0.7363640579167691
  stderr: 0.007156543967990449
- name: gamma_z.gaussian.ratio_1.bin_27
  value: 0.8945864892590193
  stderr: 0.004307454250349936
- name: density_ratio_z.gaussian.ratio_1.bin_27
  value: 0.7094021552142062
  stderr: 0.0070082569200149445
- name: gamma_z.gaussian.ratio_1.bin_28
  value: 0.8894108697696989
  stderr: 0.003715441271767362
- name: density_ratio_z.gaussian.ratio_1.bin_28
  value: 0.6887350636041207
  stderr: 0.006718384500643657
- name: gamma_z.gaussian.ratio_1.bin_29
  value: 0.8798073070676758
  stderr: 0.0030719042670130487
- name: density_ratio_z.gaussian.ratio_1.bin_29
  value: 0.6762730026646857
  stderr: 0.006160415074319208
- name: gamma_z.gaussian.ratio_1.bin_30
  value: 0.8812180001178562
  stderr: 0.004302028799881051
- name: density_ratio_z.gaussian.ratio_1.bin_30
  value: 0.6617096445068281
  stderr: 0.0059883957571783665
- name: gamma_z.gaussian.ratio_1.bin_31
  value: 0.8775103628462712
  stderr: 0.004087860785289359
- name: density_ratio_z.gaussian.ratio_1.bin_31
  value: 0.6621335698505874
  stderr: 0.006453599518413238
- name: gamma_z.gaussian.ratio_1.bin_32
  value: 0.8742808891604175
  stderr: 0.0035617575071010916
- name: density_ratio_z.gaussian.ratio_1.bin_32
  value: 0.6616931487191494
  stderr: 0.006321674566572492
- name: gamma_z.gaussian.ratio_1.bin_33
  value: 0.8774041538987762
  stderr: 0.0039568296057326605
- name: density_ratio_z.gaussian.ratio_1.bin_33
  value: 0.6647115028531146
  stderr: 0.005184294512281296
- name: gamma_z.gaussian.ratio_1.bin_34
  value: 0.8793288571943647
  stderr: 0.0039973339416616545
- name: density_ratio_z.gaussian.ratio_1.bin_34
  value: 0.6717930508454163
  stderr: 0.005041298214659281
- name: gamma_z.gaussian.ratio_1.bin_35
  value: 0.8846653611563892
  stderr: 0.003437523709432155
- name: density_ratio_z.gaussian.ratio_1.bin_35
  value: 0.6815893076670781
  stderr: 0.004293896815708781
- name: gamma_z.gaussian.ratio_1.bin_36
  value: 0.8885328551650222
  stderr: 0.0028691191224764346
- name: density_ratio_z.gaussian.ratio_1.bin_36
  value: 0.6999347972595519
  stderr: 0.005066330813509577
- name: gamma_z.gaussian.ratio_1.bin_37
  value: 0.8958080976474099
  stderr: 0.004010916858791461
- name: density_ratio_z.gaussian.ratio_1.bin_37
  value: 0.7216925020655843
  stderr: 0.0058601968744149266
- name: gamma_z.gaussian.ratio_1.bin_38
  value: 0.9062253967022699
  stderr: 0.0031537311193517146
- name: density_ratio_z.gaussian.ratio_1.bin_38
  value: 0.7395682954287535
  stderr: 0.006801892973480673
- name: gamma_z.gaussian.ratio_1.bin_39
  value: 0.9159336245998219
  stderr: 0.004227355058364203
- name: density_ratio_z.gaussian.ratio_1.bin_39
  value: 0.7719320993681479
  stderr: 0.0070920401130611325
- name: gamma_z.gaussian.ratio_1.bin_40
  value: 0.9283556145271468
  stderr: 0.0032611242217628882
- name: density_ratio_z.gaussian.ratio_1.bin_40
  value: 0.8057849358726564
  stderr: 0.007604184734786792
- name: gamma_z.gaussian.ratio_1.bin_41
  value: 0.9358857348699932
  stderr: 0.0038542768994166464
- name: density_ratio_z.gaussian.ratio_1.bin_41
  value: 0.8414100173101192
  stderr: 0.00812270286114298
- name: gamma_z.gaussian.ratio_1.bin_42
  value: 0.9379227917328046
  stderr: 0.00450589920921547
- name: density_ratio_z.gaussian.ratio_1.bin_42
  value: 0.8846653828290679
  stderr: 0.007285264614189888
- name: gamma_z.gaussian.ratio_1.bin_43
  value: 0.9456967035168118
  stderr: 0.0054192449264873965
- name: density_ratio_z.gaussian.ratio_1.bin_43
  value: 0.9286024063717317
  stderr: 0.008638568630711342
- name: gamma_z.gaussian.ratio_1.bin_44
  value: 0.9503975827777669
  stderr: 0.0042344556472943395
- name: density_ratio_z.gaussian.ratio_1.bin_44
  value: 0.9741619332794995
  stderr: 0.01045278611538547
- name: gamma_z.gaussian.ratio_1.bin_45
  value: 0.949756296186247
  stderr: 0.0045539179118308844
- name: density_ratio_z.gaussian.ratio_1.bin_45
  value: 1.0292631377324493
  stderr: 0.01308144957672034
- name: gamma_z.gaussian.ratio_1.bin_46
  value: 0.9566631981053008
  stderr: 0.005690818154375107
- name: density_ratio_z.gaussian.ratio_1.bin_46
  value: 1.0714785830509823
  stderr: 0.015389493654797002
- name: gamma_z.gaussian.ratio_1.bin_47
  value: 0.9596777529723397
  stderr: 0.004660883548462441
- name: density_ratio_z.gaussian.ratio_1.bin_47
  value: 1.1305313221102085
  stderr: 0.016228912116995113
- name: gamma_z.gaussian.ratio_1.bin_48
  value: 0.9504413647696335
  stderr: 0.003969723362163669
- name: density_ratio_z.gaussian.ratio_1.bin_48
  value: 1.1948963971009243
  stderr: 0.018949158726734555
- name: gamma_z.gaussian.ratio_1.bin_49
  value: 0.9510562120527943
  stderr: 0.004214360979988405
- name: density_ratio_z.gaussian.ratio_1.bin_49
  value: 1.2577466359706657
  stderr: 0.01809745119341023
- name: gamma_z.gaussian.ratio_1.bin_50
  value: 0.9513175202878905
  stderr: 0.004623445299832945
- name: density_ratio_z.gaussian.ratio_1.bin_50
  value: 1.3207704271013896
  stderr: 0.018402516313062507
- name: gamma_z.gaussian.ratio_1.bin_51
  value: 0.9459119918355315
  stderr: 0.004564067234363448
- name: density_ratio_z.gaussian.ratio_1.bin_51
  value: 1.392559681618027
  stderr: 0.018548062247540662
- name: gamma_z.gaussian.ratio_1.bin_52
  value: 0.9448178507806864
  stderr: 0.004818296376985133
- name: density_ratio_z.gaussian.ratio_1.bin_52
  value: 1.4681322247371127
  stderr: 0.02314231415880631
- name: gamma_z.gaussian.ratio_1.bin_53
  value: 0.9439952090103546
  stderr: 0.005827228884578546
- name: density_ratio_z.gaussian.ratio_1.bin_53
  value: 1.5364424338848564
  stderr: 0.025240098656480404
- name: gamma_z.gaussian.ratio_1.bin_54
  value: 0.9511428745965568
  stderr: 0.005838704773581137
- name: density_ratio_z.gaussian.ratio_1.bin_54
  value: 1.591688856352032
  stderr: 0.029080981297737906
- name: gamma_z.gaussian.ratio_1.bin_55
  value: 0.946292045285885
  stderr: 0.0045476985256339576
- name: density_ratio_z.gaussian.ratio_1.bin_55
  value: 1.6712967601818585
  stderr: 0.030664543565543025
- name: gamma_z.gaussian.ratio_1.bin_56
  value: 0.9418536656317973
  stderr: 0.004162263208095236
- name: density_ratio_z.gaussian.ratio_1.bin_56
  value: 1.7382567773484463
  stderr: 0.03153722562671886
- name: gamma_z.gaussian.ratio_1.bin_57
  value: 0.9350428882121389
  stderr: 0.005332769975068757
- name: density_ratio_z.gaussian.ratio_1.bin_57
  value: 1.8094256557484754
  stderr: 0.034997730522182954
- name: gamma_z.gaussian.ratio_1.bin_58
  value: 0.9324799391822555
  stderr: 0.004902032388273052
- name: density_ratio_z.gaussian.ratio_1.bin_58
  value: 1.886893769820754
  stderr: 0.042912577610316145
- name: gamma_z.gaussian.ratio_1.bin_59
  value: 0.9354932497895695
  stderr: 0.004272512693756758
- name: density_ratio_z.gaussian.ratio_1.bin_59
  value: 1.9671387892485013
  stderr: 0.042280519819806836
- name: gamma_z.gaussian.ratio_1.bin_60
  value: 0.9365901809022389
  stderr: 0.005112780306826051
- name: density_ratio_z.gaussian.ratio_1.bin_60
  value: 2.0463866629651757
  stderr: 0.040449126225362675
- name: gamma_z.gaussian.ratio_1.bin_61
  value: 0.941223062935999
  stderr: 0.004977759759187227
- name: density_ratio_z.gaussian.ratio_1.bin_61
  value: 2.1129608262261894
  stderr: 0.04326463175981022
- name: gamma_z.gaussian.ratio_1.bin_62
  value: 0.9301313534237203
  stderr: 0.0058381626941344114
- name: density_ratio_z.gaussian.ratio_1.bin_62
  value: 2.214040264457268
  stderr: 0.04765906424176971
- name: gamma_z.gaussian.ratio_1.bin_63
  value: 0.9318498428906048
  stderr: 0.010315066590609033
- name: density_ratio_z.gaussian.ratio_1.bin_63
  value: 2.2602429815783966
  stderr: 0.05170122510371134
- name: gamma_z.gaussian.ratio_5.bin_0
  value: 0.32644170302312064
  stderr: 0.004142234167999691
- name: density_ratio_z.gaussian.ratio_5.bin_0
  value: 3.8013741457664154
  stderr: 0.05565331173855177
- name: gamma_z.gaussian.ratio_5.bin_1
  value: 0.41546557392305644
  stderr: 0.003906097268527399
- name: density_ratio_z.gaussian.ratio_5.bin_1
  value: 3.03726011915194
  stderr: 0.036536711604184396
- name: gamma_z.gaussian.ratio_5.bin_2
  value: 0.497132522156089
  stderr: 0.0034813564758047304
- name: density_ratio_z.gaussian.ratio_5.bin_2
  value: 2.5740634586793774
  stderr: 0.029041848369761866
- name: gamma_z.gaussian.ratio_5.bin_3
  value: 0.5478497520502542
  stderr: 0.003709486392244902
- name: density_ratio_z.gaussian.ratio_5.bin_3
  value: 2.3301450598137685
  stderr: 0.026065491228827557
- name: gamma_z.gaussian.ratio_5.bin_4
  value: 0.6004825505920683
  stderr: 0.003469704414099579
- name: density_ratio_z.gaussian.ratio_5.bin_4
  value: 2.128625828379422
  stderr: 0.021026452180674737
- name: gamma_z.gaussian.ratio_5.bin_5
  value: 0.637516926116532
  stderr: 0.0043882980801652136
- name: density_ratio_z.gaussian.ratio_5.bin_5
  value: 1.9820727343002555
  stderr: 0.023743769720798048
- name: gamma_z.gaussian.ratio_5.bin_6
  value: 0.673674601575365
  stderr: 0.004301406923681743
- name: density_ratio_z.gaussian.ratio_5.bin_6
  value: 1.845633519238497
  stderr: 0.02154015313903939
- name: gamma_z.gaussian.ratio_5.bin_7
  value: 0.7042482958787596
  stderr: 0.004631083313608842
- name: density_ratio_z.gaussian.ratio_5.bin_7
  value: 1.7283991215411596
  stderr: 0.022873685315541323
- name: gamma_z.gaussian.ratio_5.bin_8
  value: 0.7318279103419376
  stderr: 0.0055313818875515714
- name: density_ratio_z.gaussian.ratio_5.bin_8
  value: 1.6356582962151793
  stderr: 0.023154755316640734
- name: gamma_z.gaussian.ratio_5.bin_9
  value: 0.7597823616889967
  stderr: 0.0036713306275380293
- name: density_ratio_z.gaussian.ratio_5.bin_9
  value: 1.5324972507999364
  stderr: 0.020943340899158586
- name: gamma_z.gaussian.ratio_5.bin_10
  value: 0.7825982128620983
  stderr: 0.003800207082895879
- name: density_ratio_z.gaussian.ratio_5.bin_10
  value: 1.4439524906523402
  stderr: 0.020925447946248534
- name: gamma_z.gaussian.ratio_5.bin_11
  value: 0.8046310763321207
  stderr: 0.004430652968465484
- name: density_ratio_z.gaussian.ratio_5.bin_11
  value: 1.3674279114613177
  stderr: 0.019461055867229585
- name: gamma_z.gaussian.ratio_5.bin_12
  value: 0.8216849135759948
  stderr: 0.003184882066938014
- name: density_ratio_z.gaussian.ratio_5.bin_12
  value: 1.2947929135952163
  stderr: 0.018027663652908855
- name: gamma_z.gaussian.ratio_5.bin_13
  value: 0.8306110964603182
  stderr: 0.003820557749707173
- name: density_ratio_z.gaussian.ratio_5.bin_13
  value: 1.2333430388063045
  stderr: 0.014226029616159172
- name: gamma_z.gaussian.ratio_5.bin_14
  value: 0.8449488753848704
  stderr: 0.004430684128207592
- name: density_ratio_z.gaussian.ratio_5.bin_14
  value: 1.162327406749967
  stderr: 0.014252470122574256
- name: gamma_z.gaussian.ratio_5.bin_15
  value: 0.8578022653922184
  stderr: 0.003808440936073786
- name: density_ratio_z.gaussian.ratio_5.bin_15
  value: 1.1053471666333046
  stderr: 0.013530451728436683
- name: gamma_z.gaussian.ratio_5.bin_16
  value: 0.8701318270020111
  stderr: 0.0039450109882820175
- name: density_ratio_z.gaussian.ratio_5.bin_16
  value: 1.0456750156126804
  stderr: 0.011268589713462153
- name: gamma_z.gaussian.ratio_5.bin_17
  value: 0.8768308692372495
  stderr: 0.00508022750593481
- name: density_ratio_z.gaussian.ratio_5.bin_17
  value: 0.9982952061089277
  stderr: 0.012130042482336952
- name: gamma_z.gaussian.ratio_5.bin_18
  value: 0.8785812241459027
  stderr: 0.004883776995599345
- name: density_ratio_z.gaussian.ratio_5.bin_18
  value: 0.9554700523476765
  stderr: 0.009042059935551842
- name: gamma_z.gaussian.ratio_5.bin_19
  value: 0.8822304751925686
  stderr: 0.003306258820541219
- name: density_ratio_z.gaussian.ratio_5.bin_19
  value: 0.910076729841628
  stderr: 0.0073805955024563415
- name: gamma_z.gaussian.ratio_5.bin_20
  value: 0.8823715304283322
  stderr: 0.0035318628570459496
- name: density_ratio_z.gaussian.ratio_5.bin_20
  value: 0.8723472362273976
  stderr: 0.008278298125202081
- name: gamma_z.gaussian.ratio_5.bin_21
  value: 0.8813361002776067
  stderr: 0.0046852549726196825
- name: density_ratio_z.gaussian.ratio_5.bin_21
  value: 0.8414797207452649
  stderr: 0.007195951009353227
- name: gamma_z.gaussian.ratio_5.bin_22
  value: 0.8761330462426027
  stderr: 0.0032852105233267394
- name: density_ratio_z.gaussian.ratio_5.bin_22
  value: 0.8103809086233017
  stderr: 0.006412899836374857
- name: gamma_z.gaussian.ratio_5.bin_23
  value: 0.8768095069192263
  stderr: 0.0029328656144107933
- name: density_ratio_z.gaussian.ratio_5.bin_23
  value: 0.7764481224881044
  stderr: 0.0057487765343664735
- name: gamma_z.gaussian.ratio_5.bin_24
  value: 0.8704634627942219
  stderr: 0.0037993936462103854
- name: density_ratio_z.gaussian.ratio_5.bin_24
  value: 0.7523532459419828
  stderr: 0.00607708567035205
- name: gamma_z.gaussian.ratio_5.bin_25
  value: 0.8709523527624782
  stderr: 0.002693074911100754
- name: density_ratio_z.gaussian.ratio_5.bin_25
  value: 0.7275294927833931
  stderr: 0.004227652510039387
- name: gamma_z.gaussian.ratio_5.bin_26
  value: 0.8694334419366085
  stderr: 0.0033932336486374435
- name: density_ratio_z.gaussian.ratio_5.bin_26
  value: 0.7070385037918467
  stderr: 0.00518869695675281
- name: gamma_z.gaussian.ratio_5.bin_27
  value: 0.8671224115757067
  stderr: 0.003137836888633518
- name: density_ratio_z.gaussian.ratio_5.bin_27
  value: 0.6920679843353273
  stderr: 0.005208141751939101
- name: gamma_z.gaussian.ratio_5.bin_28
  value: 0.8603331236113508
  stderr: 0.003177324612998963
- name: density_ratio_z.gaussian.ratio_5.bin_28
  value: 0.6825623646997256
  stderr: 0.0037525635261697853
- name: gamma_z.gaussian.ratio_5.bin_29
  value: 0.8589205160746194
  stderr: 0.002839842629602756
- name: density_ratio_z.gaussian.ratio_5.bin_29
  value: 0.6713482462771144
  stderr: 0.002741418053370282
- name: gamma_z.gaussian.ratio_5.bin_30
  value: 0.8539133727333817
  stderr: 0.00231818412926086
- name: density_ratio_z.gaussian.ratio_5.bin_30
  value: 0.6643859435579748
  stderr: 0.002943031217074823
- name: gamma_z.gaussian.ratio_5.bin_31
  value: 0.8527487273947337
  stderr: 0.002654319297881416
- name: density_ratio_z.gaussian.ratio_5.bin_31
  value: 0.6587993391368141
  stderr: 0.003317723877490027
- name: gamma_z.gaussian.ratio_5.bin_32
  value: 0.8588444309878703
  stderr: 0.002739931092841397
- name: density_ratio_z.gaussian.ratio_5.bin_32
  value: 0.6517077809997549
  stderr: 0.0049856192115546975
- name: gamma_z.gaussian.ratio_5.bin_33
  value: 0.854144462631542
  stderr: 0.003515465927205764
- name: density_ratio_z.gaussian.ratio_5.bin_33
  value: 0.658479086909911
  stderr: 0.006233893295847424
- name: gamma_z.gaussian.ratio_5.bin_34
  value: 0.8576438329406423
  stderr: 0.003320796083578241
- name: density_ratio_z.gaussian.ratio_5.bin_34
  value: 0.6628240698584646
  stderr: 0.0061949130425453
- name: gamma_z.gaussian.ratio_5.bin_35
  value: 0.8637896670159155
  stderr: 0.0030691708983968443
- name: density_ratio_z.gaussian.ratio_5.bin_35
  value: 0.6714639918630761
  stderr: 0.004955815616527686
- name: gamma_z.gaussian.ratio_5.bin_36
  value: 0.8717536657534899
  stderr: 0.0026456350631941187
- name: density_ratio_z.gaussian.ratio_5.bin_36
  value: 0.6806939918604211
  stderr: 0.006104546833877842
- name: gamma_z.gaussian.ratio_5.bin_37
  value: 0.8756123701116737
  stderr: 0.0026168175832652894
- name: density_ratio_z.gaussian.ratio_5.bin_37
  value: 0.6958408592671976
  stderr: 0.006486013313198626
- name: gamma_z.gaussian.ratio_5.bin_38
  value: 0.8801732108768553
  stderr: 0.0027874569529047852
- name: density_ratio_z.gaussian.ratio_5.bin_38
  value: 0.7224423191744928
  stderr: 0.006659638911395433
- name: gamma_z.gaussian.ratio_5.bin_39
  value: 0.8833872219499692
  stderr: 0.003119657508980859
- name: density_ratio_z.gaussian.ratio_5.bin_39
  value: 0.7495546626865469
  stderr: 0.00847962394367545
- name: gamma_z.gaussian.ratio_5.bin_40
  value: 0.8817995288014012
  stderr: 0.002597952650122121
- name: density_ratio_z.gaussian.ratio_5.bin_40
  value: 0.7804890289715773
  stderr: 0.007995862585760122
- name: gamma_z.gaussian.ratio_5.bin_41
  value: 0.8843286084797654
  stderr: 0.0022735911396956215
- name: density_ratio_z.gaussian.ratio_5.bin_41
  value: 0.8111622655528121
  stderr: 0.009115613802735649
- name: gamma_z.gaussian.ratio_5.bin_42
  value: 0.8862498108889539
  stderr: 0.002603195455447165
- name: density_ratio_z.gaussian.ratio_5.bin_42
  value: 0.8496394161673282
  stderr: 0.00814708640473289
- name: gamma_z.gaussian.ratio_5.bin_43
  value: 0.8834180595725583
  stderr: 0.004059847713444371
- name: density_ratio_z.gaussian.ratio_5.bin_43
  value: 0.8927673625608626
  stderr: 0.007207347443567976
- name: gamma_z.gaussian.ratio_5.bin_44
  value: 0.88233838210542
  stderr: 0.004192364403445412
- name: density_ratio_z.gaussian.ratio_5.bin_44
  value: 0.9301493423475645
  stderr: 0.007846387080302206
- name: gamma_z.gaussian.ratio_5.bin_45
  value: 0.8791486631155137
  stderr: 0.004182218842993016
- name: density_ratio_z.gaussian.ratio_5.bin_45
  value: 0.9785925955323822
  stderr: 0.006993943302489361
- name: gamma_z.gaussian.ratio_5.bin_46
  value: 0.8748212494020374
  stderr: 0.0038759160069750157
- name: density_ratio_z.gaussian.ratio_5.bin_46
  value: 1.026517557131213
  stderr: 0.008658319265922565
- name: gamma_z.gaussian.ratio_5.bin_47
  value: 0.8649201234011008
  stderr: 0.003615969256142483
- name: density_ratio_z.gaussian.ratio_5.bin_47
  value: 1.0784618010118352
  stderr: 0.009319355298869325
- name: gamma_z.gaussian.ratio_5.bin_48
  value: 0.8540010248587071
  stderr: 0.0043008065489850535
- name: density_ratio_z.gaussian.ratio_5.bin_48
  value: 1.1408740089602025
  stderr: 0.013211270197727592
- name: gamma_z.gaussian.ratio_5.bin_49
  value: 0.8483046576139645
  stderr: 0.004145053279725502
- name: density_ratio_z.gaussian.ratio_5.bin_49
  value: 1.196730976922073
  stderr: 0.013174286264817791
- name: gamma_z.gaussian.ratio_5.bin_50
  value: 0.8293278419704976
  stderr: 0.004105727968493227
- name: density_ratio_z.gaussian.ratio_5.bin_50
  value: 1.2673879698873045
  stderr: 0.015310350097587805
- name: gamma_z.gaussian.ratio_5.bin_51
  value: 0.8167223777574579
  stderr: 0.004296514473846339
- name: density_ratio_z.gaussian.ratio_5.bin_51
  value: 1.3486178364299177
  stderr: 0.017277680887535105
- name: gamma_z.gaussian.ratio_5.bin_52
  value: 0.7976297074357585
  stderr: 0.0038564764313561077
- name: density_ratio_z.gaussian.ratio_5.bin_52
  value: 1.4201500093978099
  stderr: 0.018338599462419405
- name: gamma_z.gaussian.ratio_5.bin_53
  value: 0.7767137053104851
  stderr: 0.0036175334821525484
- name: density_ratio_z.gaussian.ratio_5.bin_53
  value: 1.4995796152567413
  stderr: 0.019210154107778894
- name: gamma_z.gaussian.ratio_5.bin_54
  value: 0.7572461251537181
  stderr: 0.002893401030091098
- name: density_ratio_z.gaussian.ratio_5.bin_54
  value: 1.5829121321525594
  stderr: 0.01877464435460016
- name: gamma_z.gaussian.ratio_5.bin_55
  value: 0.7359936140222401
  stderr: 0.004197519344527875
- name: density_ratio_z.gaussian.ratio_5.bin_55
  value: 1.6809458401714041
  stderr: 0.019619875437765145
- name: gamma_z.gaussian.ratio_5.bin_56
  value: 0.7105573364308198
  stderr: 0.0032383062514316284
- name: density_ratio_z.gaussian.ratio_5.bin_56
  value: 1.7823954582512809
  stderr: 0.023942041969531414
- name: gamma_z.gaussian.ratio_5.bin_57
  value: 0.6797170457115607
  stderr: 0.004697464742629472
- name: density_ratio_z.gaussian.ratio_5.bin_57
  value: 1.9088566936380802
  stderr: 0.02389405681400355
- name: gamma_z.gaussian.ratio_5.bin_58
  value: 0.6432527925240661
  stderr: 0.003347710025192443
- name: density_ratio_z.gaussian.ratio_5.bin_58
  value: 2.0294980879508056
  stderr: 0.022247908166559194
- name: gamma_z.gaussian.ratio_5.bin_59
  value: 0.6037620255761881
  stderr: 0.0027432658610747887
- name: density_ratio_z.gaussian.ratio_5.bin_59
  value: 2.190842325833334
  stderr: 0.023193343511608868
- name: gamma_z.gaussian.ratio_5.bin_60
  value: 0.5576955822572274
  stderr: 0.0029912603638723675
- name: density_ratio_z.gaussian.ratio_5.bin_60
  value: 2.3880785804454896
  stderr: 0.02923345755559219
- name: gamma_z.gaussian.ratio_5.bin_61
  value: 0.5006717252076575
  stderr: 0.0021850263881165095
- name: density_ratio_z.gaussian.ratio_5.bin_61
  value: 2.656399352145002
  stderr: 0.029599464422171998
- name: gamma_z.gaussian.ratio_5.bin_62
  value: 0.41327619747315303
  stderr: 0.002754298498398418
- name: density_ratio_z.gaussian.ratio_5.bin_62
  value: 3.1457153828704647
  stderr: 0.03722093846485006
- name: gamma_z.gaussian.ratio_5.bin_63
  value: 0.3238709490936627
  stderr: 0.003457692610502133
- name: density_ratio_z.gaussian.ratio_5.bin_63
  value: 3.9246864839130304
  stderr: 0.05790199336432528
- name: gamma_z.gaussian.ratio_25.bin_0
  value: 0.12331350272837124
  stderr: 0.0009453837970039254
- name: density_ratio_z.gaussian.ratio_25.bin_0
  value: 5.575229777087401
  stderr: 0.06150129767244006
- name: gamma_z.gaussian.ratio_25.bin_1
  value: 0.21872421044606008
  stderr: 0.0011614870911967154
- name: density_ratio_z.gaussian.ratio_25.bin_1
  value: 3.3851127420604654
  stderr: 0.033888395436579406
- name: gamma_z.gaussian.ratio_25.bin_2
  value: 0.31074621199204006
  stderr: 0.0020425087211536847
- name: density_ratio_z.gaussian.ratio_25.bin_2
  value: 2.5376056989985925
  stderr: 0.02579625726267778
- name: gamma_z.gaussian.ratio_25.bin_3
  value: 0.3801750443066485
  stderr: 0.0019506129989032713
- name: density_ratio_z.gaussian.ratio_25.bin_3
  value: 2.164522495709389
  stderr: 0.022143777165257596
- name: gamma_z.gaussian.ratio_25.bin_4
  value: 0.4368793641655863
  stderr: 0.0024665475562176903
- name: density_ratio_z.gaussian.ratio_25.bin_4
  value: 1.9311612809558898
  stderr: 0.018422478786884577
- name: gamma_z.gaussian.ratio_25.bin_5
  value: 0.486109468056508
  stderr: 0.002746367640478869
- name: density_ratio_z.gaussian.ratio_25.bin_5
  value: 1.749691930396235
  stderr: 0.01234413437189888
- name: gamma_z.gaussian.ratio_25.bin_6
  value: 0.5323595814187204
  stderr: 0.0032807253722996663
- name: density_ratio_z.gaussian.ratio_25.bin_6
  value: 1.6204555155064981
  stderr: 0.011350838944884563
- name: gamma_z.gaussian.ratio_25.bin_7
  value: 0.5716637180412082
  stderr: 0.0024853376363726284
- name: density_ratio_z.gaussian.ratio_25.bin_7
  value: 1.506761374209678
  stderr: 0.010543266269688831
- name: gamma_z.gaussian.ratio_25.bin_8
  value: 0.6092420970584658
  stderr: 0.0027203989722224394
- name: density_ratio_z.gaussian.ratio_25.bin_8
  value: 1.399941753139247
  stderr: 0.011175611901045789
- name: gamma_z.gaussian.ratio_25.bin_9
  value: 0.6443217111267701
  stderr: 0.0036648570094793003
- name: density_ratio_z.gaussian.ratio_25.bin_9
  value: 1.3073183154462533
  stderr: 0.010918835087333692
- name: gamma_z.gaussian.ratio_25.bin_10
  value: 0.6682582358889935
  stderr: 0.0029163646092854024
- name: density_ratio_z.gaussian.ratio_25.bin_10
  value: 1.2503707350624713
  stderr: 0.009770135234944228
- name: gamma_z.gaussian.ratio_25.bin_11
  value: 0.6962591860191417
  stderr: 0.0028294099495386367
- name: density_ratio_z.gaussian.ratio_25.bin_11
  value: 1.1761451145216903
  stderr: 0.010528736447892125
- name: gamma_z.gaussian.ratio_25.bin_12
  value: 0.7248581453351265
  stderr: 0.0038070891702722412
- name: density_ratio_z.gaussian.ratio_25.bin_12
  value: 1.1165102581828914
  stderr: 0.008805949477687177
- name: gamma_z.gaussian.ratio_25.bin_13
  value: 0.7450326092194456
  stderr: 0.0038076648094672433
- name: density_ratio_z.gaussian.ratio_25.bin_13
  value: 1.0660237210104766
  stderr: 0.00927644728052007
- name: gamma_z.gaussian.ratio_25.bin_14
  value: 0.7609472718205001
  stderr: 0.003408453446428771
- name: density_ratio_z.gaussian.ratio_25.bin_14
  value: 1.0148454448463777
  stderr: 0.007733760140684618
- name: gamma_z.gaussian.ratio_25.bin_15
  value: 0.7807156890016838
  stderr: 0.0026595045792477613
- name: density_ratio_z.gaussian.ratio_25.bin_15
  value: 0.9707284263378595
  stderr: 0.004805275735686484
- name: gamma_z.gaussian.ratio_25.bin_16
  value: 0.7894402170232103
  stderr: 0.003985576935675079
- name: density_ratio_z.gaussian.ratio_25.bin_16
  value: 0.9312768093463818
  stderr: 0.006470561164056594
- name: gamma_z.gaussian.ratio_25.bin_17
  value: 0.80077958931935
  stderr: 0.0032419774129007475
- name: density_ratio_z.gaussian.ratio_25.bin_17
  value: 0.8926302772093069
  stderr: 0.005662143240072291
- name: gamma_z.gaussian.ratio_25.bin_18
  value: 0.8090532030714505
  stderr: 0.0029525383895510097
- name: density_ratio_z.gaussian.ratio_25.bin_18
  value: 0.8562880014396516
  stderr: 0.005257910494753824
- name: gamma_z.gaussian.ratio_25.bin_19
  value: 0.8166021873320081
  stderr: 0.003347046970193453
- name: density_ratio_z.gaussian.ratio_25.bin_19
  value: 0.8293535886077273
  stderr: 0.005619355510014494
- name: gamma_z.gaussian.ratio_25.bin_20
  value: 0.820255482560459
  stderr: 0.003390015228338304
- name: density_ratio_z.gaussian.ratio_25.bin_20
  value: 0.8061493179901663
  stderr: 0.006520213508072371
- name: gamma_z.gaussian.ratio_25.bin_21
  value: 0.8244756062841524
  stderr: 0.0034460600861076084
- name: density_ratio_z.gaussian.ratio_25.bin_21
  value: 0.779766037240415
  stderr: 0.00581217076806252
- name: gamma_z.gaussian.ratio_25.bin_22
  value: 0.8301215289735454
  stderr: 0.0029970429146012538
- name: density_ratio_z.gaussian.ratio_25.bin_22
  value: 0.7518165911837028
  stderr: 0.004350995605724376
- name: gamma_z.gaussian.ratio_25.bin_23
  value: 0.8332225029840549
  stderr: 0.0031287233053790236
- name: density_ratio_z.gaussian.ratio_25.bin_23
  value: 0.7307931912741706
  stderr: 0.005088664790696048
- name: gamma_z.gaussian.ratio_25.bin_24
  value: 0.8346741500911183
  stderr: 0.0030281183421535067
- name: density_ratio_z.gaussian.ratio_25.bin_24
  value: 0.7139309738604662
  stderr: 0.005321329872072963
- name: gamma_z.gaussian.ratio_25.bin_25
  value: 0.8345143212352284
  stderr: 0.003402595475732858
- name: density_ratio_z.gaussian.ratio_25.bin_25
  value: 0.7005919411511752
  stderr: 0.004066105480179433
- name: gamma_z.gaussian.ratio_25.bin_26
  value: 0.8287888002203522
  stderr: 0.003020380981151038
- name: density_ratio_z.gaussian.ratio_25.bin_26
  value: 0.6865010950903059
  stderr: 0.005646449927742434
- name: gamma_z.gaussian.ratio_25.bin_27
  value: 0.8234515650579832
  stderr: 0.0029422152208148583
- name: density_ratio_z.gaussian.ratio_25.bin_27
  value: 0.6807871099616881
  stderr: 0.004413326663463731
- name: gamma_z.gaussian.ratio_25.bin_28
  value: 0.8202905456709099
  stderr: 0.002839534765248986
- name: density_ratio_z.gaussian.ratio_25.bin_28
  value: 0.6746381903513224
  stderr: 0.0031468470109566006
- name: gamma_z.gaussian.ratio_25.bin_29
  value: 0.8165167666505044
  stderr: 0.003319717394607193
- name: density_ratio_z.gaussian.ratio_25.bin_29
  value: 0.6724654027236862
  stderr: 0.004506952682783396
- name: gamma_z.gaussian.ratio_25.bin_30
  value: 0.8175402238380818
  stderr: 0.0028341727758668914
- name: density_ratio_z.gaussian.ratio_25.bin_30
  value: 0.6722954991938876
  stderr: 0.003564342780578298
- name: gamma_z.gaussian.ratio_25.bin_31
  value: 0.8227931130125631
  stderr: 0.0026135994061625765
- name: density_ratio_z.gaussian.ratio_25.bin_31
  value: 0.666314369540135
  stderr: 0.004374872370902873
- name: gamma_z.gaussian.ratio_25.bin_32
  value: 0.8277719060169664
  stderr: 0.002131420387086382
- name: density_ratio_z.gaussian.ratio_25.bin_32
  value: 0.6618121072443789
  stderr: 0.004461168646887082
- name: gamma_z.gaussian.ratio_25.bin_33
  value: 0.825815668689503
  stderr: 0.002773041470037161
- name: density_ratio_z.gaussian.ratio_25.bin_33
  value: 0.6698093698416911
  stderr: 0.0048375519857054685
- name: gamma_z.gaussian.ratio_25.bin_34
  value: 0.8260226731817508
  stderr: 0.0036699568842624877
- name: density_ratio_z.gaussian.ratio_25.bin_34
  value: 0.6744233092839916
  stderr: 0.0048948458439316235
- name: gamma_z.gaussian.ratio_25.bin_35
  value: 0.8290845746349094
  stderr: 0.003964555383905204
- name: density_ratio_z.gaussian.ratio_25.bin_35
  value: 0.6786015221689907
  stderr: 0.006390292335437411
- name: gamma_z.gaussian.ratio_25.bin_36
  value: 0.8311194650648901
  stderr: 0.003027721261917121
- name: density_ratio_z.gaussian.ratio_25.bin_36
  value: 0.6862939674677371
  stderr: 0.00580388180611008
- name: gamma_z.gaussian.ratio_25.bin_37
  value: 0.8274432007746433
  stderr: 0.0034471525557206464
- name: density_ratio_z.gaussian.ratio_25.bin_37
  value: 0.7020848186506699
  stderr: 0.004658975377399394
- name: gamma_z.gaussian.ratio_25.bin_38
  value: 0.8268931950113141
  stderr: 0.00381184602418318
- name: density_ratio_z.gaussian.ratio_25.bin_38
  value: 0.7125984464972753
  stderr: 0.004838796488716906
- name: gamma_z.gaussian.ratio_25.bin_39
  value: 0.8270393163523128
  stderr: 0.004045823645544823
- name: density_ratio_z.gaussian.ratio_25.bin_39
  value: 0.723522151334104
  stderr: 0.004092287659811999
- name: gamma_z.gaussian.ratio_25.bin_40
  value: 0.8319061272561481
  stderr: 0.0036602020448779763
- name: density_ratio_z.gaussian.ratio_25.bin_40
  value: 0.7352150089160102
  stderr: 0.004558810929539966
- name: gamma_z.gaussian.ratio_25.bin_41
  value: 0.8276632386900821
  stderr: 0.004528057998848725
- name: density_ratio_z.gaussian.ratio_25.bin_41
  value: 0.7611550391836823
  stderr: 0.00558007355149343
- name: gamma_z.gaussian.ratio_25.bin_42
  value: 0.8231997014535264
  stderr: 0.003085237853536367
- name: density_ratio_z.gaussian.ratio_25.bin_42
  value: 0.7829336554523539
  stderr: 0.006865965666101859
- name: gamma_z.gaussian.ratio_25.bin_43
  value: 0.8212065398701139
  stderr: 0.004300231810693567
- name: density_ratio_z.gaussian.ratio_25.bin_43
  value: 0.8085983177893789
  stderr: 0.006331620464507396
- name: gamma_z.gaussian.ratio_25.bin_44
  value: 0.8111421378222546
  stderr: 0.002991157329904678
- name: density_ratio_z.gaussian.ratio_25.bin_44
  value: 0.8435850081644408
  stderr: 0.0054911774303302045
- name: gamma_z.gaussian.ratio_25.bin_45
  value: 0.8031833269501593
  stderr: 0.0027460698093057607
- name: density_ratio_z.gaussian.ratio_25.bin_45
  value: 0.8735997396709787
  stderr: 0.005912371949861893
- name: gamma_z.gaussian.ratio_25.bin_46
  value: 0.7942429787653495
  stderr: 0.0028883805290476783
- name: density_ratio_z.gaussian.ratio_25.bin_46
  value: 0.9044272248569493
  stderr: 0.007247317788361979
- name: gamma_z.gaussian.ratio_25.bin_47
  value: 0.787471981444535
  stderr: 0.003622612722186481
- name: density_ratio_z.gaussian.ratio_25.bin_47
  value: 0.9318959619479208
  stderr: 0.006920646714152909
- name: gamma_z.gaussian.ratio_25.bin_48
  value: 0.769225349203959
  stderr: 0.003780819518188837
- name: density_ratio_z.gaussian.ratio_25.bin_48
  value: 0.9775312213699751
  stderr: 0.006504480887104666
- name: gamma_z.gaussian.ratio_25.bin_49
  value: 0.7475337691612857
  stderr: 0.0047558263243366134
- name: density_ratio_z.gaussian.ratio_25.bin_49
  value: 1.0262996994937805
  stderr: 0.0058445880347286
- name: gamma_z.gaussian.ratio_25.bin_50
  value: 0.7292263462477422
  stderr: 0.0035712544093090544
- name: density_ratio_z.gaussian.ratio_25.bin_50
  value: 1.0747955145607417
  stderr: 0.0074361890801445205
- name: gamma_z.gaussian.ratio_25.bin_51
  value: 0.7101236914558529
  stderr: 0.002983679205103576
- name: density_ratio_z.gaussian.ratio_25.bin_51
  value: 1.123275747647724
  stderr: 0.007581097136681139
- name: gamma_z.gaussian.ratio_25.bin_52
  value: 0.6884546528247254
  stderr: 0.0040773955391729035
- name: density_ratio_z.gaussian.ratio_25.bin_52
  value: 1.1791264816156297
  stderr: 0.008170772864469841
- name: gamma_z.gaussian.ratio_25.bin_53
  value: 0.6614118490016934
  stderr: 0.0033794657243607566
- name: density_ratio_z.gaussian.ratio_25.bin_53
  value: 1.2489976682574337
  stderr: 0.013442029776269678
- name: gamma_z.gaussian.ratio_25.bin_54
  value: 0.6317693041816348
  stderr: 0.00371044391350633
- name: density_ratio_z.gaussian.ratio_25.bin_54
  value: 1.3272981922161848
  stderr: 0.013362615639701118
- name: gamma_z.gaussian.ratio_25.bin_55
  value: 0.5953861086605227
  stderr: 0.0036945247875119834
- name: density_ratio_z.gaussian.ratio_25.bin_55
  value: 1.4192951505824267
  stderr: 0.015976575733782698
- name: gamma_z.gaussian.ratio_25.bin_56
  value: 0.5635083912436394
  stderr: 0.0024352309369183034
- name: density_ratio_z.gaussian.ratio_25.bin_56
  value: 1.507583311725246
  stderr: 0.014335616938499707
- name: gamma_z.gaussian.ratio_25.bin_57
  value: 0.5192053660781464
  stderr: 0.0034758749503844763
- name: density_ratio_z.gaussian.ratio_25.bin_57
  value: 1.6125885878974218
  stderr: 0.02065892670657146
- name: gamma_z.gaussian.ratio_25.bin_58
  value: 0.4770082864884862
  stderr: 0.0025890466869899795
- name: density_ratio_z.gaussian.ratio_25.bin_58
  value: 1.744524003091881
  stderr: 0.018975444365501616
- name: gamma_z.gaussian.ratio_25.bin_59
  value: 0.4258599837242404
  stderr: 0.0019469952366120888
- name: density_ratio_z.gaussian.ratio_25.bin_59
  value: 1.9235588205117504
  stderr: 0.02018767261429913
- name: gamma_z.gaussian.ratio_25.bin_60
  value: 0.37325741423060416
  stderr: 0.0019967846960450633
- name: density_ratio_z.gaussian.ratio_25.bin_60
  value: 2.144286991822441
  stderr: 0.023526902216160495
- name: gamma_z.gaussian.ratio_25.bin_61
  value: 0.30625929808839314
  stderr: 0.0017276049635720047
- name: density_ratio_z.gaussian.ratio_25.bin_61
  value: 2.503000311430418
  stderr: 0.0295542218631632
- name: gamma_z.gaussian.ratio_25.bin_62
  value: 0.21430209084416577
  stderr: 0.0013940644417276813
- name: density_ratio_z.gaussian.ratio_25.bin_62
  value: 3.3734614722032545
  stderr: 0.045323253291548835
- name: gamma_z.gaussian.ratio_25.bin_63
  value: 0.12278743645877406
  stderr: 0.0008566046031829914
- name: density_ratio_z.gaussian.ratio_25.bin_63
  value: 5.44313442798027
  stderr: 0.08299762796207644
- name: bulk_gamma.maxwell.ratio_1
  value: 0.9812478408241068
  stderr: 0.0017243489262632205
  headline: true
- name: wall_gamma.maxwell.ratio_1
  value: 0.9656945256886007
  stderr: 0.0029181789464797483
  headline: true
- name: wall_density_ratio.maxwell.ratio_1
  value: 2.4102029784299375
  stderr: 0.019863092223830106
- name: centre_density_ratio.maxwell.ratio_1
  value: 0.662118108104108
  stderr: 0.0043366492239634066
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_1
  value: 0.01837978430886844
  stderr: 0.0032729041568269543
  headline: true
- name: bulk_gamma.maxwell.ratio_5
  value: 0.9067600635491534
  stderr: 0.002358972691622998
  headline: true
- name: wall_gamma.maxwell.ratio_5
  value: 0.3851040541125403
  stderr: 0.0017865314093512671
  headline: true
- name: wall_density_ratio.maxwell.ratio_5
  value: 3.7423854976007918
  stderr: 0.03667482031605508
- name: centre_density_ratio.maxwell.ratio_5
  value: 0.648918320320236
  stderr: 0.004883354370279276
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_5
  value: 0.005131335350126998
  stderr: 0.002930525753525958
  headline: true
- name: bulk_gamma.maxwell.ratio_25
  value: 0.8305892422282026
  stderr: 0.0018643382465818989
  headline: true
- name: wall_gamma.maxwell.ratio_25
  value: 0.15624917088586351
  stderr: 0.000670457604127224
  headline: true
- name: wall_density_ratio.maxwell.ratio_25
  value: 5.207155986041422
  stderr: 0.03602976032725641
- name: centre_density_ratio.maxwell.ratio_25
  value: 0.6626928485923127
  stderr: 0.004918048971083232
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_25
  value: -0.001133587203270836
  stderr: 0.00239737803004708
  headline: true
- name: bulk_gamma_spread.maxwell.ratio_5_minus_ratio_1
  value: -0.07448777727495337
  stderr: 0.0029220081073344363
- name: bulk_gamma_spread.maxwell.ratio_25_minus_ratio_5
  value: -0.07617082132095077
  stderr: 0.0030067439627429406
- name: gamma_z.maxwell.ratio_1.bin_0
  value: 0.9646051676540106
  stderr: 0.005197012410678391
- name: density_ratio_z.maxwell.ratio_1.bin_0
  value: 2.4371329692563735
  stderr: 0.046160792040924575
- name: gamma_z.maxwell.ratio_1.bin_1
  value: 0.9737342177627698
  stderr: 0.0063857825524319895
- name: density_ratio_z.maxwell.ratio_1.bin_1
  value: 2.357263981829108
  stderr: 0.036289863709161756
- name: gamma_z.maxwell.ratio_1.bin_2
  value: 0.9739807026712006
  stderr: 0.009181461447727109
- name: density_ratio_z.maxwell.ratio_1.bin_2
  value: 2.269856301589915
  stderr: 0.041882677265176256
- name: gamma_z.maxwell.ratio_1.bin_3
  value: 0.973252350611087
  stderr: 0.007189131587455862
- name: density_ratio_z.maxwell.ratio_1.bin_3
  value: 2.1938071484466746
  stderr: 0.040320386754485425
- name: gamma_z.maxwell.ratio_1.bin_4
  value: 0.9786794545936017
  stderr: 0.006661817297971399
- name: density_ratio_z.maxwell.ratio_1.bin_4
  value: 2.0945576744772065
  stderr: 0.0364390732176518
- name: gamma_z.maxwell.ratio_1.bin_5
  value: 0.9824642253134908
  stderr: 0.0057017191211471765
- name: density_ratio_z.maxwell.ratio_1.bin_5
  value: 2.0058505122818286
  stderr: 0.028583277363295703
- name: gamma_z.maxwell.ratio_1.bin_6
  value: 0.9845404819379325
  stderr: 0.005394144768971605
- name: density_ratio_z.maxwell.ratio_1.bin_6
  value: 1.9284389145432481
  stderr: 0.02661335109240063
- name: gamma_z.maxwell.ratio_1.bin_7
  value: 0.9822407852317657
  stderr: 0.004133547310206678
- name: density_ratio_z.maxwell.ratio_1.bin_7
  value: 1.8573803750178826
  stderr: 0.026879167671942077
- name: gamma_z.maxwell.ratio_1.bin_8
  value: 0.9859530576487152
  stderr: 0.005172398654554578
- name: density_ratio_z.maxwell.ratio_1.bin_8
  value: 1.7756805725821458
  stderr: 0.026608278522547296
- name: gamma_z.maxwell.ratio_1.bin_9
  value: 0.981625105587028
  stderr: 0.005001083941650791
- name: density_ratio_z.maxwell.ratio_1.bin_9
  value: 1.7028583289975454
  stderr: 0.025593284894193987
- name: gamma_z.maxwell.ratio_1.bin_10
  value: 0.9849459870001014
  stderr: 0.004381763120290649
- name: density_ratio_z.maxwell.ratio_1.bin_10
  value: 1.6198364727237713
  stderr: 0.021527749556866534
- name: gamma_z.maxwell.ratio_1.bin_11
  value: 0.9764671800132986
  stderr: 0.0030853155769098766
- name: density_ratio_z.maxwell.ratio_1.bin_11
  value: 1.543089181393028
  stderr: 0.019982155650625073
- name: gamma_z.maxwell.ratio_1.bin_12
  value: 0.9771890513624107
  stderr: 0.003250664763371199
- name: density_ratio_z.maxwell.ratio_1.bin_12
  value: 1.4694136750188194
  stderr: 0.02316939988775792
- name: gamma_z.maxwell.ratio_1.bin_13
  value: 0.9754347536965186
  stderr: 0.003757100583726351
- name: density_ratio_z.maxwell.ratio_1.bin_13
  value: 1.399954633511203
  stderr: 0.021763244072318666
- name: gamma_z.maxwell.ratio_1.bin_14
  value: 0.9757063007827655
  stderr: 0.0031091974289375853
- name: density_ratio_z.maxwell.ratio_1.bin_14
  value: 1.3253078222780164
  stderr: 0.019829347920547424
- name: gamma_z.maxwell.ratio_1.bin_15
  value: 0.9823385334737728
  stderr: 0.004142948057233858
- name: density_ratio_z.maxwell.ratio_1.bin_15
  value: 1.2538600556005373
  stderr: 0.017443955413149973
- name: gamma_z.maxwell.ratio_1.bin_16
  value: 0.9744931727277646
  stderr: 0.004246867774489862
- name: density_ratio_z.maxwell.ratio_1.bin_16
  value: 1.1878267737968229
  stderr: 0.015095343235912379
- name: gamma_z.maxwell.ratio_1.bin_17
  value: 0.9713983182337558
  stderr: 0.005216268729702591
- name: density_ratio_z.maxwell.ratio_1.bin_17
  value: 1.1279115469081578
  stderr: 0.015220000834987903
- name: gamma_z.maxwell.ratio_1.bin_18
  value: 0.9682590426885946
  stderr: 0.004138447797839139
- name: density_ratio_z.maxwell.ratio_1.bin_18
  value: 1.0626397573240767
  stderr: 0.012606746388769515
- name: gamma_z.maxwell.ratio_1.bin_19
  value: 0.9651841696151586
  stderr: 0.004346409143365137
- name: density_ratio_z.maxwell.ratio_1.bin_19
  value: 1.0106023478400408
  stderr: 0.011856305907899007
- name: gamma_z.maxwell.ratio_1.bin_20
  value: 0.9641660142496656
  stderr: 0.003004859258043464
- name: density_ratio_z.maxwell.ratio_1.bin_20
  value: 0.9562585301802342
  stderr: 0.011486763597359445
- name: gamma_z.maxwell.ratio_1.bin_21
  value: 0.9537634758276297
  stderr: 0.003352965941721956
- name: density_ratio_z.maxwell.ratio_1.bin_21
  value: 0.9101187886447994
  stderr: 0.010759670362862963
- name: gamma_z.maxwell.ratio_1.bin_22
  value: 0.9418345743059087
  stderr: 0.004096662746570745
- name: density_ratio_z.maxwell.ratio_1.bin_22
  value: 0.8669502995277802
  stderr: 0.007903404178238515
- name: gamma_z.maxwell.ratio_1.bin_23
  value: 0.9380504125328695
  stderr: 0.004447930456895823
- name: density_ratio_z.maxwell.ratio_1.bin_23
  value: 0.8200316681740345
  stderr: 0.00772095046651619
- name: gamma_z.maxwell.ratio_1.bin_24
  value: 0.9225212823980996
  stderr: 0.0027504494282895335
- name: density_ratio_z.maxwell.ratio_1.bin_24
  value: 0.7884386761516118
  stderr: 0.005874831849103269
- name: gamma_z.maxwell.ratio_1.bin_25
  value: 0.9181022189102508
  stderr: 0.0037606896360468426
- name: density_ratio_z.maxwell.ratio_1.bin_25
  value: 0.75316175773972
  stderr: 0.005207720849108219
- name: gamma_z.maxwell.ratio_1.bin_26
  value: 0.9099364574312363
  stderr: 0.0035806096455369427
- name: density_ratio_z.maxwell.ratio_1.bin_26
  value: 0.7245505098998974
  stderr: 0.005010092129943651
- name: gamma_z.maxwell.ratio_1.bin_27
  value: 0.8972518012639256
  stderr: 0.0029260511732616067
- name: density_ratio_z.maxwell.ratio_1.bin_27
  value: 0.7038448969842128
  stderr: 0.003992407929240749
- name: gamma_z.maxwell.ratio_1.bin_28
  value: 0.8932866737950503
  stderr: 0.002790677765839522
- name: density_ratio_z.maxwell.ratio_1.bin_28
  value: 0.6802838435381297
  stderr: 0.0043828696305020865
- name: gamma_z.maxwell.ratio_1.bin_29
  value: 0.8874112896759374
  stderr: 0.003290323950883009
- name: density_ratio_z.maxwell.ratio_1.bin_29
  value: 0.668911956200522
  stderr: 0.004036729005788012
- name: gamma_z.maxwell.ratio_1.bin_30
  value: 0.8828484419848702
  stderr: 0.0033085142805253675
- name: density_ratio_z.maxwell.ratio_1.bin_30
  value: 0.6631133346261169
  stderr: 0.004550623965676305
- name: gamma_z.maxwell.ratio_1.bin_31
  value: 0.8759407074555531
  stderr: 0.0024630005107906987
- name: density_ratio_z.maxwell.ratio_1.bin_31
  value: 0.6652149807105687
  stderr: 0.004412437920745901
- name: gamma_z.maxwell.ratio_1.bin_32
  value: 0.8779525732196178
  stderr: 0.0032840467309823754
- name: density_ratio_z.maxwell.ratio_1.bin_32
  value: 0.659031325021737
  stderr: 0.004891034339078597
- name: gamma_z.maxwell.ratio_1.bin_33
  value: 0.8832652004246532
  stderr: 0.0033867728420742204
- name: density_ratio_z.maxwell.ratio_1.bin_33
  value: 0.6552246757552087
  stderr: 0.004390014985104158
- name: gamma_z.maxwell.ratio_1.bin_34
  value: 0.8852465204328649
  stderr: 0.0035366289445341237
- name: density_ratio_z.maxwell.ratio_1.bin_34
  value: 0.6667789586053519
  stderr: 0.0050571018925676565
- name: gamma_z.maxwell.ratio_1.bin_35
  value: 0.8955964492558642
  stderr: 0.0037424911349965605
- name: density_ratio_z.maxwell.ratio_1.bin_35
  value: 0.6813720200374925
  stderr: 0.005805604122846342
- name: gamma_z.maxwell.ratio_1.bin_36
  value: 0.8985972687894204
  stderr: 0.003719807754900826
- name: density_ratio_z.maxwell.ratio_1.bin_36
  value: 0.7014607665303456
  stderr: 0.005693646061145519
- name: gamma_z.maxwell.ratio_1.bin_37
  value: 0.9093475934791989
  stderr: 0.00377734468351873
- name: density_ratio_z.maxwell.ratio_1.bin_37
  value: 0.7229813269217867
  stderr: 0.006260049519561007
- name: gamma_z.maxwell.ratio_1.bin_38
  value: 0.9183903587067885
  stderr: 0.0032661195754296575
- name: density_ratio_z.maxwell.ratio_1.bin_38
  value: 0.7498018811714617
  stderr: 0.006337277229024923
- name: gamma_z.maxwell.ratio_1.bin_39
  value: 0.9266157556199143
  stderr: 0.003708437275893683
- name: density_ratio_z.maxwell.ratio_1.bin_39
  value: 0.7839713263282241
  stderr: 0.007698421071604865
- name: gamma_z.maxwell.ratio_1.bin_40
  value: 0.9377018200984084
  stderr: 0.003508598199960184
- name: density_ratio_z.maxwell.ratio_1.bin_40
  value: 0.8203816884602205
  stderr: 0.008310251177340144
- name: gamma_z.maxwell.ratio_1.bin_41
  value: 0.9431006082589971
  stderr: 0.0025769454954337047
- name: density_ratio_z.maxwell.ratio_1.bin_41
  value: 0.8713197814213447
  stderr: 0.011028478097785847
- name: gamma_z.maxwell.ratio_1.bin_42
  value: 0.9496591214066247
  stderr: 0.004096292898288765
- name: density_ratio_z.maxwell.ratio_1.bin_42
  value: 0.9124562472816136
  stderr: 0.011035120046524401
- name: gamma_z.maxwell.ratio_1.bin_43
  value: 0.95802991549953
  stderr: 0.0026689164407651526
- name: density_ratio_z.maxwell.ratio_1.bin_43
  value: 0.9594204006931888
  stderr: 0.011392830710013985
- name: gamma_z.maxwell.ratio_1.bin_44
  value: 0.9623395561530989
  stderr: 0.003969776014097754
- name: density_ratio_z.maxwell.ratio_1.bin_44
  value: 1.0122650349060969
  stderr: 0.012892062869090731
- name: gamma_z.maxwell.ratio_1.bin_45
  value: 0.9628263814391593
  stderr: 0.0035197251059069213
- name: density_ratio_z.maxwell.ratio_1.bin_45
  value: 1.0774583600869667
  stderr: 0.014593132941143217
- name: gamma_z.maxwell.ratio_1.bin_46
  value: 0.9630992197149641
  stderr: 0.003200676395694715
- name: density_ratio_z.maxwell.ratio_1.bin_46
  value: 1.1374457130182423
  stderr: 0.012526981720973567
- name: gamma_z.maxwell.ratio_1.bin_47
  value: 0.9667117529847604
  stderr: 0.0032672767596849724
- name: density_ratio_z.maxwell.ratio_1.bin_47
  value: 1.2116552153183224
  stderr: 0.014656859481781337
- name: gamma_z.maxwell.ratio_1.bin_48
  value: 0.9734731390276837
  stderr: 0.004224612549923687
- name: density_ratio_z.maxwell.ratio_1.bin_48
  value: 1.2713894931916816
  stderr: 0.016081891520738183
- name: gamma_z.maxwell.ratio_1.bin_49
  value: 0.97393836102669
  stderr: 0.0030374954949297203
- name: density_ratio_z.maxwell.ratio_1.bin_49
  value: 1.3387132737510794
  stderr: 0.017046393440163496
- name: gamma_z.maxwell.ratio_1.bin_50
  value: 0.9728630597223924
  stderr: 0.0035423414613076146
- name: density_ratio_z.maxwell.ratio_1.bin_50
  value: 1.4182258059855106
  stderr: 0.015819704575521922
- name: gamma_z.maxwell.ratio_1.bin_51
  value: 0.971195263979635
  stderr: 0.004936274908513889
- name: density_ratio_z.maxwell.ratio_1.bin_51
  value: 1.485532742571519
  stderr: 0.016277687824603343
- name: gamma_z.maxwell.ratio_1.bin_52
  value: 0.9728378337763008
  stderr: 0.003999696175873102
- name: density_ratio_z.maxwell.ratio_1.bin_52
  value: 1.5667178838080595
  stderr: 0.015662916948149735
- name: gamma_z.maxwell.ratio_1.bin_53
  value: 0.9747623994270475
  stderr: 0.004709394563185494
- name: density_ratio_z.maxwell.ratio_1.bin_53
  value: 1.6271817712888903
  stderr: 0.01731578063282774
- name: gamma_z.maxwell.ratio_1.bin_54
  value: 0.9766972399834305
  stderr: 0.004153982559387786
- name: density_ratio_z.maxwell.ratio_1.bin_54
  value: 1.6936083033131437
  stderr: 0.013887808833102174
- name: gamma_z.maxwell.ratio_1.bin_55
  value: 0.9788142565393112
  stderr: 0.004964742742513854
- name: density_ratio_z.maxwell.ratio_1.bin_55
  value: 1.778849585041689
  stderr: 0.01572066441727523
- name: gamma_z.maxwell.ratio_1.bin_56
  value: 0.9810483957193886
  stderr: 0.005810894593887029
- name: density_ratio_z.maxwell.ratio_1.bin_56
  value: 1.8577460027098434
  stderr: 0.021734777871038002
- name: gamma_z.maxwell.ratio_1.bin_57
  value: 0.9792757888781936
  stderr: 0.005006259798527663
- name: density_ratio_z.maxwell.ratio_1.bin_57
  value: 1.9290366023609822
  stderr: 0.023430064103060606
- name: gamma_z.maxwell.ratio_1.bin_58
  value: 0.9825639243472276
  stderr: 0.004960373652286459
- name: density_ratio_z.maxwell.ratio_1.bin_58
  value: 1.9985340691376774
  stderr: 0.022913379209438537
- name: gamma_z.maxwell.ratio_1.bin_59
  value: 0.9797535371647811
  stderr: 0.005833465638750203
- name: density_ratio_z.maxwell.ratio_1.bin_59
  value: 2.07508661259264
  stderr: 0.028734555211160823
- name: gamma_z.maxwell.ratio_1.bin_60
  value: 0.9815221366304853
  stderr: 0.007305430006020313
- name: density_ratio_z.maxwell.ratio_1.bin_60
  value: 2.158803353129258
  stderr: 0.03328596792759035
- name: gamma_z.maxwell.ratio_1.bin_61
  value: 0.9796309833347583
  stderr: 0.009075157775519826
- name: density_ratio_z.maxwell.ratio_1.bin_61
  value: 2.231955997987105
  stderr: 0.03002968371621569
- name: gamma_z.maxwell.ratio_1.bin_62
  value: 0.9726939379820743
  stderr: 0.0061006879810364505
- name: density_ratio_z.maxwell.ratio_1.bin_62
  value: 2.3351815112115415
  stderr: 0.034054424345686986
- name: gamma_z.maxwell.ratio_1.bin_63
  value: 0.9661360781532152
  stderr: 0.005055117613870706
- name: density_ratio_z.maxwell.ratio_1.bin_63
  value: 2.3836332334066146
  stderr: 0.04015383471821522
- name: gamma_z.maxwell.ratio_5.bin_0
  value: 0.38477483998993117
  stderr: 0.002975064552762648
- name: density_ratio_z.maxwell.ratio_5.bin_0
  value: 3.762464655205203
  stderr: 0.06904587708772988
- name: gamma_z.maxwell.ratio_5.bin_1
  value: 0.42837781112532747
  stderr: 0.003976647505719353
- name: density_ratio_z.maxwell.ratio_5.bin_1
  value: 3.323044902950183
  stderr: 0.05968117074594931
- name: gamma_z.maxwell.ratio_5.bin_2
  value: 0.4935192635917037
  stderr: 0.004420059835918595
- name: density_ratio_z.maxwell.ratio_5.bin_2
  value: 2.8479351668457906
  stderr: 0.044450633170479606
- name: gamma_z.maxwell.ratio_5.bin_3
  value: 0.5464442300772097
  stderr: 0.004015802701530401
- name: density_ratio_z.maxwell.ratio_5.bin_3
  value: 2.548429121025074
  stderr: 0.043021232025123646
- name: gamma_z.maxwell.ratio_5.bin_4
  value: 0.5912561725153436
  stderr: 0.004430989939311909
- name: density_ratio_z.maxwell.ratio_5.bin_4
  value: 2.3288521421115442
  stderr: 0.03569355712587017
- name: gamma_z.maxwell.ratio_5.bin_5
  value: 0.6276863474382801
  stderr: 0.004644021281477439
- name: density_ratio_z.maxwell.ratio_5.bin_5
  value: 2.1407780744443823
  stderr: 0.03414506050216467
- name: gamma_z.maxwell.ratio_5.bin_6
  value: 0.6645278513589323
  stderr: 0.0032594956353561044
- name: density_ratio_z.maxwell.ratio_5.bin_6
  value: 1.9830892653598635
  stderr: 0.02611262453770641
- name: gamma_z.maxwell.ratio_5.bin_7
  value: 0.6905282959707876
  stderr: 0.004917233791777194
- name: density_ratio_z.maxwell.ratio_5.bin_7
  value: 1.8725696373646528
  stderr: 0.020914820187927986
- name: gamma_z.maxwell.ratio_5.bin_8
  value: 0.7192810828801032
  stderr: 0.004009934540873112
- name: density_ratio_z.maxwell.ratio_5.bin_8
  value: 1.7561702588759218
  stderr: 0.020767901604311998
- name: gamma_z.maxwell.ratio_5.bin_9
  value: 0.7433588768470281
  stderr: 0.004805798921382161
- name: density_ratio_z.maxwell.ratio_5.bin_9
  value: 1.651561134976946
  stderr: 0.02045621613830148
- name: gamma_z.maxwell.ratio_5.bin_10
  value: 0.7682008474588369
  stderr: 0.0033853296575811205
- name: density_ratio_z.maxwell.ratio_5.bin_10
  value: 1.555189355724592
  stderr: 0.018443110098159864
- name: gamma_z.maxwell.ratio_5.bin_11
  value: 0.7938718476699281
  stderr: 0.003830174084230519
- name: density_ratio_z.maxwell.ratio_5.bin_11
  value: 1.4476865232789322
  stderr: 0.019681789062813107
- name: gamma_z.maxwell.ratio_5.bin_12
  value: 0.8116098789720866
  stderr: 0.0036989215536365866
- name: density_ratio_z.maxwell.ratio_5.bin_12
  value: 1.3704677510377634
  stderr: 0.021314945386134238
- name: gamma_z.maxwell.ratio_5.bin_13
  value: 0.8312213939946362
  stderr: 0.004102624953738072
- name: density_ratio_z.maxwell.ratio_5.bin_13
  value: 1.2923757153758186
  stderr: 0.01690260196665724
- name: gamma_z.maxwell.ratio_5.bin_14
  value: 0.8430918503439236
  stderr: 0.0031116720643584394
- name: density_ratio_z.maxwell.ratio_5.bin_14
  value: 1.222733537604633
  stderr: 0.014533292237207722
- name: gamma_z.maxwell.ratio_5.bin_15
  value: 0.8549255250687493
  stderr: 0.004501007012041516
- name: density_ratio_z.maxwell.ratio_5.bin_15
  value: 1.148443193169868
  stderr: 0.012434603005733723
- name: gamma_z.maxwell.ratio_5.bin_16
  value: 0.8658945172315862
  stderr: 0.004953663116544617
- name: density_ratio_z.maxwell.ratio_5.bin_16
  value: 1.0848232167734255
  stderr: 0.01092134204740208
- name: gamma_z.maxwell.ratio_5.bin_17
  value: 0.8762827934118216
  stderr: 0.004166379332125502
- name: density_ratio_z.maxwell.ratio_5.bin_17
  value: 1.028178277759974
  stderr: 0.01016632385491807
- name: gamma_z.maxwell.ratio_5.bin_18
  value: 0.8821151686555905
  stderr: 0.0042781668176862875
- name: density_ratio_z.maxwell.ratio_5.bin_18
  value: 0.981430612674305
  stderr: 0.00954668696872504
- name: gamma_z.maxwell.ratio_5.bin_19
  value: 0.8814477185030661
  stderr: 0.0034176702580988928
- name: density_ratio_z.maxwell.ratio_5.bin_19
  value: 0.9373398636620411
  stderr: 0.007878707984037111
- name: gamma_z.maxwell.ratio_5.bin_20
  value: 0.8871521155833247
  stderr: 0.0038449328882490677
- name: density_ratio_z.maxwell.ratio_5.bin_20
  value: 0.8919347859614589
  stderr: 0.006791271080188899
- name: gamma_z.maxwell.ratio_5.bin_21
  value: 0.8883333296378736
  stderr: 0.004738743346119995
- name: density_ratio_z.maxwell.ratio_5.bin_21
  value: 0.8488419717731078
  stderr: 0.007686357499055432
- name: gamma_z.maxwell.ratio_5.bin_22
  value: 0.8860658884380596
  stderr: 0.0045564519715733404
- name: density_ratio_z.maxwell.ratio_5.bin_22
  value: 0.808504374694643
  stderr: 0.007026074848297276
- name: gamma_z.maxwell.ratio_5.bin_23
  value: 0.8808677639202595
  stderr: 0.0033560774183389527
- name: density_ratio_z.maxwell.ratio_5.bin_23
  value: 0.7791943938660978
  stderr: 0.006325542400211823
- name: gamma_z.maxwell.ratio_5.bin_24
  value: 0.8803557749102282
  stderr: 0.004355127971419339
- name: density_ratio_z.maxwell.ratio_5.bin_24
  value: 0.7536238218014013
  stderr: 0.006288865948235127
- name: gamma_z.maxwell.ratio_5.bin_25
  value: 0.8721470768448374
  stderr: 0.0034635254646183397
- name: density_ratio_z.maxwell.ratio_5.bin_25
  value: 0.7320306302337029
  stderr: 0.004146557081214193
- name: gamma_z.maxwell.ratio_5.bin_26
  value: 0.8719363032747625
  stderr: 0.003819993767534652
- name: density_ratio_z.maxwell.ratio_5.bin_26
  value: 0.7051123327939504
  stderr: 0.005154404399754356
- name: gamma_z.maxwell.ratio_5.bin_27
  value: 0.8655993600008968
  stderr: 0.0023648046710761667
- name: density_ratio_z.maxwell.ratio_5.bin_27
  value: 0.689624095338999
  stderr: 0.0042816406578927695
- name: gamma_z.maxwell.ratio_5.bin_28
  value: 0.8622260184564629
  stderr: 0.002863538243838024
- name: density_ratio_z.maxwell.ratio_5.bin_28
  value: 0.675837015214194
  stderr: 0.004754219297467043
- name: gamma_z.maxwell.ratio_5.bin_29
  value: 0.8593927941513242
  stderr: 0.002830046216781272
- name: density_ratio_z.maxwell.ratio_5.bin_29
  value: 0.6662762478682522
  stderr: 0.003445547752804842
- name: gamma_z.maxwell.ratio_5.bin_30
  value: 0.8592247745021528
  stderr: 0.002706915005032294
- name: density_ratio_z.maxwell.ratio_5.bin_30
  value: 0.6546471954157237
  stderr: 0.005618669298373171
- name: gamma_z.maxwell.ratio_5.bin_31
  value: 0.85617507736034
  stderr: 0.0037830785998978394
- name: density_ratio_z.maxwell.ratio_5.bin_31
  value: 0.6486779542891873
  stderr: 0.005487233288505985
- name: gamma_z.maxwell.ratio_5.bin_32
  value: 0.8565013351331892
  stderr: 0.003969665646046872
- name: density_ratio_z.maxwell.ratio_5.bin_32
  value: 0.6491582386180912
  stderr: 0.005313986845818069
- name: gamma_z.maxwell.ratio_5.bin_33
  value: 0.8594310828730427
  stderr: 0.0038554376170976835
- name: density_ratio_z.maxwell.ratio_5.bin_33
  value: 0.6531819935964492
  stderr: 0.005136724869906011
- name: gamma_z.maxwell.ratio_5.bin_34
  value: 0.8631824889611307
  stderr: 0.0034387774769846133
- name: density_ratio_z.maxwell.ratio_5.bin_34
  value: 0.6628031860808128
  stderr: 0.005443045236430001
- name: gamma_z.maxwell.ratio_5.bin_35
  value: 0.861538044060833
  stderr: 0.003926001705989946
- name: density_ratio_z.maxwell.ratio_5.bin_35
  value: 0.6730432666141629
  stderr: 0.005842791640355804
- name: gamma_z.maxwell.ratio_5.bin_36
  value: 0.8644468340092094
  stderr: 0.0035529728060353497
- name: density_ratio_z.maxwell.ratio_5.bin_36
  value: 0.6932740419380343
  stderr: 0.005016165335613618
- name: gamma_z.maxwell.ratio_5.bin_37
  value: 0.8709075500739673
  stderr: 0.004261072974276449
- name: density_ratio_z.maxwell.ratio_5.bin_37
  value: 0.709113830170723
  stderr: 0.005700169199980861
- name: gamma_z.maxwell.ratio_5.bin_38
  value: 0.875380938856174
  stderr: 0.0033251296169713325
- name: density_ratio_z.maxwell.ratio_5.bin_38
  value: 0.7279742574137433
  stderr: 0.004698261920639502
- name: gamma_z.maxwell.ratio_5.bin_39
  value: 0.8825978394293148
  stderr: 0.004058773936320652
- name: density_ratio_z.maxwell.ratio_5.bin_39
  value: 0.7540842960598328
  stderr: 0.005546312952542252
- name: gamma_z.maxwell.ratio_5.bin_40
  value: 0.8870906729709023
  stderr: 0.003438130984190272
- name: density_ratio_z.maxwell.ratio_5.bin_40
  value: 0.779165422250744
  stderr: 0.006051852937718794
- name: gamma_z.maxwell.ratio_5.bin_41
  value: 0.887311241819078
  stderr: 0.003565678425435804
- name: density_ratio_z.maxwell.ratio_5.bin_41
  value: 0.8166752909408486
  stderr: 0.004771700050571202
- name: gamma_z.maxwell.ratio_5.bin_42
  value: 0.8883148060085198
  stderr: 0.0035582749142563596
- name: density_ratio_z.maxwell.ratio_5.bin_42
  value: 0.8573230757954288
  stderr: 0.0056890604384959445
- name: gamma_z.maxwell.ratio_5.bin_43
  value: 0.8849103407511024
  stderr: 0.0032021083770982766
- name: density_ratio_z.maxwell.ratio_5.bin_43
  value: 0.9046084618718528
  stderr: 0.0066355147227089096
- name: gamma_z.maxwell.ratio_5.bin_44
  value: 0.885907814935556
  stderr: 0.0028441400712909642
- name: density_ratio_z.maxwell.ratio_5.bin_44
  value: 0.9388816829100957
  stderr: 0.008978414622970065
- name: gamma_z.maxwell.ratio_5.bin_45
  value: 0.8823177053972813
  stderr: 0.004621246251894031
- name: density_ratio_z.maxwell.ratio_5.bin_45
  value: 0.9807876654522124
  stderr: 0.01060297594079493
- name: gamma_z.maxwell.ratio_5.bin_46
  value: 0.876312389487542
  stderr: 0.004446908419785687
- name: density_ratio_z.maxwell.ratio_5.bin_46
  value: 1.036233464313261
  stderr: 0.010071147683327276
- name: gamma_z.maxwell.ratio_5.bin_47
  value: 0.8638000105192385
  stderr: 0.004607138960883276
- name: density_ratio_z.maxwell.ratio_5.bin_47
  value: 1.1003278326833137
  stderr: 0.010354075351511163
- name: gamma_z.maxwell.ratio_5.bin_48
  value: 0.8508396251976981
  stderr: 0.004039536799812986
- name: density_ratio_z.maxwell.ratio_5.bin_48
  value: 1.1616091347347133
  stderr: 0.011248860883569713
- name: gamma_z.maxwell.ratio_5.bin_49
  value: 0.8412129893652389
  stderr: 0.0030763696116541607
- name: density_ratio_z.maxwell.ratio_5.bin_49
  value: 1.2274865869214204
  stderr: 0.011176963131133694
- name: gamma_z.maxwell.ratio_5.bin_50
  value: 0.8287104352590432
  stderr: 0.0034701556905035076
- name: density_ratio_z.maxwell.ratio_5.bin_50
  value: 1.294616067027041
  stderr: 0.01483769693679371
- name: gamma_z.maxwell.ratio_5.bin_51
  value: 0.8159073565835875
  stderr: 0.0036914256336672414
- name: density_ratio_z.maxwell.ratio_5.bin_51
  value: 1.3745091853539233
  stderr: 0.016627473795958424
- name: gamma_z.maxwell.ratio_5.bin_52
  value: 0.7967690153331479
  stderr: 0.005010315673207377
- name: density_ratio_z.maxwell.ratio_5.bin_52
  value: 1.4608577827269467
  stderr: 0.01709729601320052
- name: gamma_z.maxwell.ratio_5.bin_53
  value: 0.7713199438755426
  stderr: 0.00472359891715904
- name: density_ratio_z.maxwell.ratio_5.bin_53
  value: 1.5541860607855877
  stderr: 0.020085846019557797
- name: gamma_z.maxwell.ratio_5.bin_54
  value: 0.7482517404020483
  stderr: 0.0052404208442133155
- name: density_ratio_z.maxwell.ratio_5.bin_54
  value: 1.650601371167258
  stderr: 0.02139452828446797
- name: gamma_z.maxwell.ratio_5.bin_55
  value: 0.7259716772756538
  stderr: 0.005540457533487054
- name: density_ratio_z.maxwell.ratio_5.bin_55
  value: 1.7649966795905694
  stderr: 0.022451939228650446
- name: gamma_z.maxwell.ratio_5.bin_56
  value: 0.6966591478300992
  stderr: 0.005707696308381343
- name: density_ratio_z.maxwell.ratio_5.bin_56
  value: 1.8793894438865926
  stderr: 0.020423459636568796
- name: gamma_z.maxwell.ratio_5.bin_57
  value: 0.6597996660362997
  stderr: 0.0038934316149360827
- name: density_ratio_z.maxwell.ratio_5.bin_57
  value: 2.004783368367891
  stderr: 0.02091032490744668
- name: gamma_z.maxwell.ratio_5.bin_58
  value: 0.6298618782166765
  stderr: 0.0038290195067186765
- name: density_ratio_z.maxwell.ratio_5.bin_58
  value: 2.1391972560921966
  stderr: 0.02149605314027355
- name: gamma_z.maxwell.ratio_5.bin_59
  value: 0.5897474987285095
  stderr: 0.004656137157799665
- name: density_ratio_z.maxwell.ratio_5.bin_59
  value: 2.341863568049092
  stderr: 0.02693188901345704
- name: gamma_z.maxwell.ratio_5.bin_60
  value: 0.545911831980653
  stderr: 0.0038323473550167172
- name: density_ratio_z.maxwell.ratio_5.bin_60
  value: 2.536217054325868
  stderr: 0.03469368248774166
- name: gamma_z.maxwell.ratio_5.bin_61
  value: 0.49370503710185987
  stderr: 0.003774956519234986
- name: density_ratio_z.maxwell.ratio_5.bin_61
  value: 2.8489757607593846
  stderr: 0.03588562657377796
- name: gamma_z.maxwell.ratio_5.bin_62
  value: 0.43176830351158896
  stderr: 0.0034608389695275346
- name: density_ratio_z.maxwell.ratio_5.bin_62
  value: 3.2972853812088565
  stderr: 0.04158064977604209
- name: gamma_z.maxwell.ratio_5.bin_63
  value: 0.3856276216585766
  stderr: 0.0022488071992045294
- name: density_ratio_z.maxwell.ratio_5.bin_63
  value: 3.7224628670255133
  stderr: 0.050299834594229514
- name: gamma_z.maxwell.ratio_25.bin_0
  value: 0.15633209982219257
  stderr: 0.0011224638291917697
- name: density_ratio_z.maxwell.ratio_25.bin_0
  value: 5.1911303196103455
  stderr: 0.03749537091271913
- name: gamma_z.maxwell.ratio_25.bin_1
  value: 0.21009764640960657
  stderr: 0.0013248243512727941
- name: density_ratio_z.maxwell.ratio_25.bin_1
  value: 3.7345046606258907
  stderr: 0.028217529333334476
- name: gamma_z.maxwell.ratio_25.bin_2
  value: 0.2889475385500331
  stderr: 0.0019141517086541263
- name: density_ratio_z.maxwell.ratio_25.bin_2
  value: 2.7741591259390774
  stderr: 0.024952490713445005
- name: gamma_z.maxwell.ratio_25.bin_3
  value: 0.3455005985326158
  stderr: 0.0019931241683526966
- name: density_ratio_z.maxwell.ratio_25.bin_3
  value: 2.3858901518010067
  stderr: 0.022559541401741046
- name: gamma_z.maxwell.ratio_25.bin_4
  value: 0.4027291036371802
  stderr: 0.0028551494846720355
- name: density_ratio_z.maxwell.ratio_25.bin_4
  value: 2.087490171449996
  stderr: 0.020633233129504366
- name: gamma_z.maxwell.ratio_25.bin_5
  value: 0.44809282207798057
  stderr: 0.003717691657868022
- name: density_ratio_z.maxwell.ratio_25.bin_5
  value: 1.8908010798734773
  stderr: 0.012997584000283008
- name: gamma_z.maxwell.ratio_25.bin_6
  value: 0.4922372397383816
  stderr: 0.0032955473550495633
- name: density_ratio_z.maxwell.ratio_25.bin_6
  value: 1.7274886922003538
  stderr: 0.013556332856754403
- name: gamma_z.maxwell.ratio_25.bin_7
  value: 0.5369839574897103
  stderr: 0.003493258347538072
- name: density_ratio_z.maxwell.ratio_25.bin_7
  value: 1.5832214321295006
  stderr: 0.014087779331745818
- name: gamma_z.maxwell.ratio_25.bin_8
  value: 0.5782039485205889
  stderr: 0.004139828705035931
- name: density_ratio_z.maxwell.ratio_25.bin_8
  value: 1.4663980957202265
  stderr: 0.014723260993642871
- name: gamma_z.maxwell.ratio_25.bin_9
  value: 0.6110655412326239
  stderr: 0.0026679985922587455
- name: density_ratio_z.maxwell.ratio_25.bin_9
  value: 1.3707964881539922
  stderr: 0.011127178435284393
- name: gamma_z.maxwell.ratio_25.bin_10
  value: 0.6446775032450024
  stderr: 0.003302502857943345
- name: density_ratio_z.maxwell.ratio_25.bin_10
  value: 1.2824546792188838
  stderr: 0.01204520757817077
- name: gamma_z.maxwell.ratio_25.bin_11
  value: 0.6695270025785784
  stderr: 0.004976603944549596
- name: density_ratio_z.maxwell.ratio_25.bin_11
  value: 1.2068422674303736
  stderr: 0.012023310410003764
- name: gamma_z.maxwell.ratio_25.bin_12
  value: 0.6944999785358094
  stderr: 0.004387746231255048
- name: density_ratio_z.maxwell.ratio_25.bin_12
  value: 1.14596212510985
  stderr: 0.008875347747872943
- name: gamma_z.maxwell.ratio_25.bin_13
  value: 0.7194602506864828
  stderr: 0.002681833910413241
- name: density_ratio_z.maxwell.ratio_25.bin_13
  value: 1.0745864248733543
  stderr: 0.006500753266238019
- name: gamma_z.maxwell.ratio_25.bin_14
  value: 0.7375813321127901
  stderr: 0.003371426995311911
- name: density_ratio_z.maxwell.ratio_25.bin_14
  value: 1.0230956985792476
  stderr: 0.006564806312076291
- name: gamma_z.maxwell.ratio_25.bin_15
  value: 0.757018035817448
  stderr: 0.0025359298765856597
- name: density_ratio_z.maxwell.ratio_25.bin_15
  value: 0.9774627529679382
  stderr: 0.008089486690894586
- name: gamma_z.maxwell.ratio_25.bin_16
  value: 0.7767955816603953
  stderr: 0.0028938037102316213
- name: density_ratio_z.maxwell.ratio_25.bin_16
  value: 0.9302694974869299
  stderr: 0.007442073715342373
- name: gamma_z.maxwell.ratio_25.bin_17
  value: 0.7908000971649136
  stderr: 0.004566662875119063
- name: density_ratio_z.maxwell.ratio_25.bin_17
  value: 0.8990171904545193
  stderr: 0.007057696682352284
- name: gamma_z.maxwell.ratio_25.bin_18
  value: 0.794787165312344
  stderr: 0.00441793107732408
- name: density_ratio_z.maxwell.ratio_25.bin_18
  value: 0.8690132249714668
  stderr: 0.007804948483739532
- name: gamma_z.maxwell.ratio_25.bin_19
  value: 0.80703182717445
  stderr: 0.0035533536975903657
- name: density_ratio_z.maxwell.ratio_25.bin_19
  value: 0.8354593816835667
  stderr: 0.005610470142008705
- name: gamma_z.maxwell.ratio_25.bin_20
  value: 0.8151986514830902
  stderr: 0.00366586541280658
- name: density_ratio_z.maxwell.ratio_25.bin_20
  value: 0.8045050044328138
  stderr: 0.00584478961906242
- name: gamma_z.maxwell.ratio_25.bin_21
  value: 0.8221032586679078
  stderr: 0.004049411195761688
- name: density_ratio_z.maxwell.ratio_25.bin_21
  value: 0.7765497422647735
  stderr: 0.006651062492328559
- name: gamma_z.maxwell.ratio_25.bin_22
  value: 0.8230717971902408
  stderr: 0.003262025705199838
- name: density_ratio_z.maxwell.ratio_25.bin_22
  value: 0.750698921194772
  stderr: 0.005499880471555818
- name: gamma_z.maxwell.ratio_25.bin_23
  value: 0.8229059081971769
  stderr: 0.004171213631491774
- name: density_ratio_z.maxwell.ratio_25.bin_23
  value: 0.7338252773808732
  stderr: 0.00431988090609199
- name: gamma_z.maxwell.ratio_25.bin_24
  value: 0.8262219668809961
  stderr: 0.0036244862649021173
- name: density_ratio_z.maxwell.ratio_25.bin_24
  value: 0.7168442939447496
  stderr: 0.004756027176904714
- name: gamma_z.maxwell.ratio_25.bin_25
  value: 0.8329625213480831
  stderr: 0.003846839770005281
- name: density_ratio_z.maxwell.ratio_25.bin_25
  value: 0.6982237912448147
  stderr: 0.004667531398834952
- name: gamma_z.maxwell.ratio_25.bin_26
  value: 0.8304951510602707
  stderr: 0.0028909461553841883
- name: density_ratio_z.maxwell.ratio_25.bin_26
  value: 0.6889763520942075
  stderr: 0.003696319426272944
- name: gamma_z.maxwell.ratio_25.bin_27
  value: 0.8276706958183632
  stderr: 0.0035723876536410946
- name: density_ratio_z.maxwell.ratio_25.bin_27
  value: 0.6791365136348372
  stderr: 0.003475403230626521
- name: gamma_z.maxwell.ratio_25.bin_28
  value: 0.8326563450822683
  stderr: 0.0034255806878800868
- name: density_ratio_z.maxwell.ratio_25.bin_28
  value: 0.6663766461439414
  stderr: 0.00310957454976522
- name: gamma_z.maxwell.ratio_25.bin_29
  value: 0.8306624683788589
  stderr: 0.0027766027745690577
- name: density_ratio_z.maxwell.ratio_25.bin_29
  value: 0.6615267654865868
  stderr: 0.004487589326471104
- name: gamma_z.maxwell.ratio_25.bin_30
  value: 0.8210959821485413
  stderr: 0.0035405100702604296
- name: density_ratio_z.maxwell.ratio_25.bin_30
  value: 0.6658384255590254
  stderr: 0.0048843172948148635
- name: gamma_z.maxwell.ratio_25.bin_31
  value: 0.8205070730124899
  stderr: 0.003168091822858131
- name: density_ratio_z.maxwell.ratio_25.bin_31
  value: 0.6653812337445792
  stderr: 0.005853522506674063
- name: gamma_z.maxwell.ratio_25.bin_32
  value: 0.8258932659603737
  stderr: 0.003130006802238935
- name: density_ratio_z.maxwell.ratio_25.bin_32
  value: 0.6600157032501152
  stderr: 0.004358318593040305
- name: gamma_z.maxwell.ratio_25.bin_33
  value: 0.8267324936877641
  stderr: 0.0031269406583290978
- name: density_ratio_z.maxwell.ratio_25.bin_33
  value: 0.6573128427509152
  stderr: 0.004099338273095572
- name: gamma_z.maxwell.ratio_25.bin_34
  value: 0.8280074175850575
  stderr: 0.0031572688098200634
- name: density_ratio_z.maxwell.ratio_25.bin_34
  value: 0.6605033648452717
  stderr: 0.003919783050718711
- name: gamma_z.maxwell.ratio_25.bin_35
  value: 0.8246715887551204
  stderr: 0.0033211936634304356
- name: density_ratio_z.maxwell.ratio_25.bin_35
  value: 0.6677404642031814
  stderr: 0.004154238310683034
- name: gamma_z.maxwell.ratio_25.bin_36
  value: 0.8263661556492966
  stderr: 0.0029276384557699654
- name: density_ratio_z.maxwell.ratio_25.bin_36
  value: 0.6767145813029793
  stderr: 0.005384711579126668
- name: gamma_z.maxwell.ratio_25.bin_37
  value: 0.8318295710028774
  stderr: 0.0037235382116643317
- name: density_ratio_z.maxwell.ratio_25.bin_37
  value: 0.6845100777413323
  stderr: 0.005425185406320276
- name: gamma_z.maxwell.ratio_25.bin_38
  value: 0.8334809312518984
  stderr: 0.0038342352094733133
- name: density_ratio_z.maxwell.ratio_25.bin_38
  value: 0.6974481547244447
  stderr: 0.006176585798096355
- name: gamma_z.maxwell.ratio_25.bin_39
  value: 0.8339704167369079
  stderr: 0.00287445212883874
- name: density_ratio_z.maxwell.ratio_25.bin_39
  value: 0.714118259034791
  stderr: 0.004475054525691538
- name: gamma_z.maxwell.ratio_25.bin_40
  value: 0.8339187072571081
  stderr: 0.0034277145839749497
- name: density_ratio_z.maxwell.ratio_25.bin_40
  value: 0.7350153529111441
  stderr: 0.005053264035181745
- name: gamma_z.maxwell.ratio_25.bin_41
  value: 0.8296561808952618
  stderr: 0.002930814091848345
- name: density_ratio_z.maxwell.ratio_25.bin_41
  value: 0.7535570175466804
  stderr: 0.005011822395116161
- name: gamma_z.maxwell.ratio_25.bin_42
  value: 0.8290644585580558
  stderr: 0.002652188534217401
- name: density_ratio_z.maxwell.ratio_25.bin_42
  value: 0.7755300006680877
  stderr: 0.005386091394896394
- name: gamma_z.maxwell.ratio_25.bin_43
  value: 0.8142968408368776
  stderr: 0.002868599008460776
- name: density_ratio_z.maxwell.ratio_25.bin_43
  value: 0.813495589066325
  stderr: 0.006975845851547439
- name: gamma_z.maxwell.ratio_25.bin_44
  value: 0.8079903590067514
  stderr: 0.004431073870105129
- name: density_ratio_z.maxwell.ratio_25.bin_44
  value: 0.848749306949283
  stderr: 0.005723021434168214
- name: gamma_z.maxwell.ratio_25.bin_45
  value: 0.8009222918072678
  stderr: 0.004168895383398917
- name: density_ratio_z.maxwell.ratio_25.bin_45
  value: 0.8809448316989167
  stderr: 0.0063029296585238315
- name: gamma_z.maxwell.ratio_25.bin_46
  value: 0.7928684181607693
  stderr: 0.005934853572896161
- name: density_ratio_z.maxwell.ratio_25.bin_46
  value: 0.914431236048928
  stderr: 0.006950367840184741
- name: gamma_z.maxwell.ratio_25.bin_47
  value: 0.772751414080602
  stderr: 0.004532281309955899
- name: density_ratio_z.maxwell.ratio_25.bin_47
  value: 0.9613187011882708
  stderr: 0.004607668325314108
- name: gamma_z.maxwell.ratio_25.bin_48
  value: 0.7487677995319001
  stderr: 0.0061896784894821125
- name: density_ratio_z.maxwell.ratio_25.bin_48
  value: 1.0104136803904211
  stderr: 0.007248512004709678
- name: gamma_z.maxwell.ratio_25.bin_49
  value: 0.7366414025442573
  stderr: 0.003235117570283033
- name: density_ratio_z.maxwell.ratio_25.bin_49
  value: 1.0512291132872391
  stderr: 0.004975272934619345
- name: gamma_z.maxwell.ratio_25.bin_50
  value: 0.720704544536109
  stderr: 0.0037302048864605755
- name: density_ratio_z.maxwell.ratio_25.bin_50
  value: 1.0983441226795037
  stderr: 0.006791164092146727
- name: gamma_z.maxwell.ratio_25.bin_51
  value: 0.7002729477032686
  stderr: 0.002940924874468945
- name: density_ratio_z.maxwell.ratio_25.bin_51
  value: 1.149653391823739
  stderr: 0.008043550861337435
- name: gamma_z.maxwell.ratio_25.bin_52
  value: 0.669842238903058
  stderr: 0.002989230849361675
- name: density_ratio_z.maxwell.ratio_25.bin_52
  value: 1.2223776953051235
  stderr: 0.010345430396879452
- name: gamma_z.maxwell.ratio_25.bin_53
  value: 0.6430247772762727
  stderr: 0.003507191147376368
- name: density_ratio_z.maxwell.ratio_25.bin_53
  value: 1.2928015435826175
  stderr: 0.008641972236680997
- name: gamma_z.maxwell.ratio_25.bin_54
  value: 0.6109024765999211
  stderr: 0.0031458209073890455
- name: density_ratio_z.maxwell.ratio_25.bin_54
  value: 1.3795257569491606
  stderr: 0.011258208551190056
- name: gamma_z.maxwell.ratio_25.bin_55
  value: 0.5786258183118186
  stderr: 0.004075534655826653
- name: density_ratio_z.maxwell.ratio_25.bin_55
  value: 1.47254440438609
  stderr: 0.013207224169238346
- name: gamma_z.maxwell.ratio_25.bin_56
  value: 0.5390862579538636
  stderr: 0.0035157263398418125
- name: density_ratio_z.maxwell.ratio_25.bin_56
  value: 1.588724109512549
  stderr: 0.011758277447296722
- name: gamma_z.maxwell.ratio_25.bin_57
  value: 0.49644446709945445
  stderr: 0.0027709006581840413
- name: density_ratio_z.maxwell.ratio_25.bin_57
  value: 1.738886495203011
  stderr: 0.01375938720156464
- name: gamma_z.maxwell.ratio_25.bin_58
  value: 0.4537381553680223
  stderr: 0.002877173429447766
- name: density_ratio_z.maxwell.ratio_25.bin_58
  value: 1.9033834385632094
  stderr: 0.01581025433444077
- name: gamma_z.maxwell.ratio_25.bin_59
  value: 0.40333095551889253
  stderr: 0.0025793967024745515
- name: density_ratio_z.maxwell.ratio_25.bin_59
  value: 2.125035727692287
  stderr: 0.020614186450637905
- name: gamma_z.maxwell.ratio_25.bin_60
  value: 0.3474328993975803
  stderr: 0.002341829947431331
- name: density_ratio_z.maxwell.ratio_25.bin_60
  value: 2.4039997788322607
  stderr: 0.020273681072928908
- name: gamma_z.maxwell.ratio_25.bin_61
  value: 0.29084416024866083
  stderr: 0.0020054317428814914
- name: density_ratio_z.maxwell.ratio_25.bin_61
  value: 2.7920823420443
  stderr: 0.023024256674516116
- name: gamma_z.maxwell.ratio_25.bin_62
  value: 0.21109680731093278
  stderr: 0.0018136799336025628
- name: density_ratio_z.maxwell.ratio_25.bin_62
  value: 3.7534505399109537
  stderr: 0.04070360454450134
- name: gamma_z.maxwell.ratio_25.bin_63
  value: 0.1561053019370028
  stderr: 0.001006714088824452
- name: density_ratio_z.maxwell.ratio_25.bin_63
  value: 5.223260772594272
  stderr: 0.057514924246944175
