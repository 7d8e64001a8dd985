target: fig2
quality: paper
seed: 2007103202
seeds: PCG64Mcg seeded with SplitMix64(base, case, point, replica); one stream per replica
code_version: 0.1.0+5508084c96e1
statistics:
- name: bulk_gamma.gaussian.ratio_1
  value: 0.9657649046873215
  stderr: 0.0025665525750349157
  headline: true
- name: wall_gamma.gaussian.ratio_1
  value: 0.9273817611389946
  stderr: 0.00420598432224133
  headline: true
- name: wall_density_ratio.gaussian.ratio_1
  value: 2.3686115060789543
  stderr: 0.021726072865546255
- name: centre_density_ratio.gaussian.ratio_1
  value: 0.6617107455475001
  stderr: 0.005040456911482
  headline: true
- name: bulk_gamma.gaussian.ratio_5
  value: 0.8979161333185235
  stderr: 0.002396900955926342
  headline: true
- name: wall_gamma.gaussian.ratio_5
  value: 0.326194576791407
  stderr: 0.002542520291662326
  headline: true
- name: wall_density_ratio.gaussian.ratio_5
  value: 3.8928246313191592
  stderr: 0.036668965628190366
- name: centre_density_ratio.gaussian.ratio_5
  value: 0.6551516527006384
  stderr: 0.0043713225429343385
  headline: true
- name: bulk_gamma.gaussian.ratio_25
  value: 0.8288192210175696
  stderr: 0.0013137791656589728
  headline: true
- name: wall_gamma.gaussian.ratio_25
  value: 0.12277114426394073
  stderr: 0.0009084565726851324
  headline: true
- name: wall_density_ratio.gaussian.ratio_25
  value: 5.516060172785307
  stderr: 0.033617731967004114
- name: centre_density_ratio.gaussian.ratio_25
  value: 0.65902747386336
  stderr: 0.004820765510685127
  headline: true
- name: bulk_gamma_spread.gaussian.ratio_5_minus_ratio_1
  value: -0.06784877136879797
  stderr: 0.0035117412081386305
- name: bulk_gamma_spread.gaussian.ratio_25_minus_ratio_5
  value: -0.06909691230095394
  stderr: 0.0027333404267745717
- name: gamma_z.gaussian.ratio_1.bin_0
  value: 0.9348141305049141
  stderr: 0.006922947602651947
- name: density_ratio_z.gaussian.ratio_1.bin_0
  value: 2.386756222582874
  stderr: 0.05197722810467528
- name: gamma_z.gaussian.ratio_1.bin_1
  value: 0.9239770157072345
  stderr: 0.00697505611964227
- name: density_ratio_z.gaussian.ratio_1.bin_1
  value: 2.299468215408484
  stderr: 0.04911204591469846
- name: gamma_z.gaussian.ratio_1.bin_2
  value: 0.9346861300923919
  stderr: 0.005748607285097747
- name: density_ratio_z.gaussian.ratio_1.bin_2
  value: 2.1796583318197413
  stderr: 0.04582082178016182
- name: gamma_z.gaussian.ratio_1.bin_3
  value: 0.938024113208118
  stderr: 0.007158102600745976
- name: density_ratio_z.gaussian.ratio_1.bin_3
  value: 2.089903141159219
  stderr: 0.04755346764766671
- name: gamma_z.gaussian.ratio_1.bin_4
  value: 0.9418899894713973
  stderr: 0.008311078119858793
- name: density_ratio_z.gaussian.ratio_1.bin_4
  value: 1.992099684981718
  stderr: 0.046417199679502336
- name: gamma_z.gaussian.ratio_1.bin_5
  value: 0.934645099419751
  stderr: 0.005129551464809392
- name: density_ratio_z.gaussian.ratio_1.bin_5
  value: 1.9230242537392777
  stderr: 0.04147407934010461
- name: gamma_z.gaussian.ratio_1.bin_6
  value: 0.9382995501389825
  stderr: 0.004611787558928901
- name: density_ratio_z.gaussian.ratio_1.bin_6
  value: 1.8667078111787503
  stderr: 0.03717896351474067
- name: gamma_z.gaussian.ratio_1.bin_7
  value: 0.9383853592879633
  stderr: 0.004765060812544967
- name: density_ratio_z.gaussian.ratio_1.bin_7
  value: 1.7796105700286806
  stderr: 0.034971269459859754
- name: gamma_z.gaussian.ratio_1.bin_8
  value: 0.9522736728977647
  stderr: 0.004098018218146377
- name: density_ratio_z.gaussian.ratio_1.bin_8
  value: 1.6933252990351917
  stderr: 0.030328403407776178
- name: gamma_z.gaussian.ratio_1.bin_9
  value: 0.9575701448129894
  stderr: 0.00462842239888599
- name: density_ratio_z.gaussian.ratio_1.bin_9
  value: 1.6259243289162908
  stderr: 0.02887345630553206
- name: gamma_z.gaussian.ratio_1.bin_10
  value: 0.9583566802047551
  stderr: 0.004852494718642899
- name: density_ratio_z.gaussian.ratio_1.bin_10
  value: 1.554637833060107
  stderr: 0.0313988833342039
- name: gamma_z.gaussian.ratio_1.bin_11
  value: 0.957322194649341
  stderr: 0.004308769798425768
- name: density_ratio_z.gaussian.ratio_1.bin_11
  value: 1.4791473025964812
  stderr: 0.025563186725911992
- name: gamma_z.gaussian.ratio_1.bin_12
  value: 0.9596351082143695
  stderr: 0.004373802696066662
- name: density_ratio_z.gaussian.ratio_1.bin_12
  value: 1.4162383094167201
  stderr: 0.024692139409185323
- name: gamma_z.gaussian.ratio_1.bin_13
  value: 0.9620970331369784
  stderr: 0.005021172952954943
- name: density_ratio_z.gaussian.ratio_1.bin_13
  value: 1.3624088826008058
  stderr: 0.023261759341765824
- name: gamma_z.gaussian.ratio_1.bin_14
  value: 0.9551547838006692
  stderr: 0.004325011972515595
- name: density_ratio_z.gaussian.ratio_1.bin_14
  value: 1.2995715397175012
  stderr: 0.018563521074781285
- name: gamma_z.gaussian.ratio_1.bin_15
  value: 0.9617610424971904
  stderr: 0.004746052059577609
- name: density_ratio_z.gaussian.ratio_1.bin_15
  value: 1.2277107565125445
  stderr: 0.013325228162382113
- name: gamma_z.gaussian.ratio_1.bin_16
  value: 0.9607589094628641
  stderr: 0.003917467899177447
- name: density_ratio_z.gaussian.ratio_1.bin_16
  value: 1.1621570838030815
  stderr: 0.013388093932004899
- name: gamma_z.gaussian.ratio_1.bin_17
  value: 0.9603286727072257
  stderr: 0.004597787668659796
- name: density_ratio_z.gaussian.ratio_1.bin_17
  value: 1.10733088046431
  stderr: 0.013769853344322031
- name: gamma_z.gaussian.ratio_1.bin_18
  value: 0.9553390548000208
  stderr: 0.0037097134950653345
- name: density_ratio_z.gaussian.ratio_1.bin_18
  value: 1.0556864243783557
  stderr: 0.01021199790004123
- name: gamma_z.gaussian.ratio_1.bin_19
  value: 0.9555859372276904
  stderr: 0.004722969475475321
- name: density_ratio_z.gaussian.ratio_1.bin_19
  value: 1.0005150127668192
  stderr: 0.009564470553638835
- name: gamma_z.gaussian.ratio_1.bin_20
  value: 0.9437323020450621
  stderr: 0.004998116486081613
- name: density_ratio_z.gaussian.ratio_1.bin_20
  value: 0.9547570580994222
  stderr: 0.010090923582530886
- name: gamma_z.gaussian.ratio_1.bin_21
  value: 0.9433976583331736
  stderr: 0.004987471038049847
- name: density_ratio_z.gaussian.ratio_1.bin_21
  value: 0.9007460182245283
  stderr: 0.009175369092403898
- name: gamma_z.gaussian.ratio_1.bin_22
  value: 0.9346461253780011
  stderr: 0.004125322006261861
- name: density_ratio_z.gaussian.ratio_1.bin_22
  value: 0.8621602348945122
  stderr: 0.006684819660912543
- name: gamma_z.gaussian.ratio_1.bin_23
  value: 0.9316732978666591
  stderr: 0.004323898250839671
- name: density_ratio_z.gaussian.ratio_1.bin_23
  value: 0.8235051122730941
  stderr: 0.007363127105478832
- name: gamma_z.gaussian.ratio_1.bin_24
  value: 0.9265705895111752
  stderr: 0.0038404521680168234
- name: density_ratio_z.gaussian.ratio_1.bin_24
  value: 0.780704193792339
  stderr: 0.00835758276721891
- name: gamma_z.gaussian.ratio_1.bin_25
  value: 0.9156927962035979
  stderr: 0.0037486277398514067
- name: density_ratio_z.gaussian.ratio_1.bin_25
  value: 0.7535722155443981
  stderr: 0.006380948147682812
- name: gamma_z.gaussian.ratio_1.bin_26
  value: 0.9080380881498732
  stderr: 0.004252380333584127
- name: density_ratio_z.gaussian.ratio_1.bin_26
  value: 0.72865528807325
  stderr: 0.0064620447614826895
- name: gamma_z.gaussian.ratio_1.bin_27
  value: 0.8976389948515315
  stderr: 0.0036033274761702047
- name: density_ratio_z.gaussian.ratio_1.bin_27
  value: 0.7056769053111843
  stderr: 0.006315274972337423
- name: gamma_z.gaussian.ratio_1.bin_28
  value: 0.886925034350234
  stderr: 0.003915152101323236
- name: density_ratio_z.gaussian.ratio_1.bin_28
  value: 0.6867570858133302
  stderr: 0.00731774911128123
- name: gamma_z.gaussian.ratio_1.bin_29
  value: 0.877498744738151
  stderr: 0.0030634941433308497
- name: density_ratio_z.gaussian.ratio_1.bin_29
  value: 0.6766243663391647
  stderr: 0.005678149653204851
- name: gamma_z.gaussian.ratio_1.bin_30
  value: 0.8765488737569573
  stderr: 0.004354117048775
- name: density_ratio_z.gaussian.ratio_1.bin_30
  value: 0.6645838329399588
  stderr: 0.004517957122785539
- name: gamma_z.gaussian.ratio_1.bin_31
  value: 0.8754002129157156
  stderr: 0.0030668712354027486
- name: density_ratio_z.gaussian.ratio_1.bin_31
  value: 0.6617275996368809
  stderr: 0.005272436107856632
- name: gamma_z.gaussian.ratio_1.bin_32
  value: 0.8694808983946857
  stderr: 0.0030808117486381815
- name: density_ratio_z.gaussian.ratio_1.bin_32
  value: 0.6616939327237925
  stderr: 0.005112684391643141
- name: gamma_z.gaussian.ratio_1.bin_33
  value: 0.8716791746899994
  stderr: 0.0029435425957724977
- name: density_ratio_z.gaussian.ratio_1.bin_33
  value: 0.6657879563042736
  stderr: 0.00532770772120585
- name: gamma_z.gaussian.ratio_1.bin_34
  value: 0.8806619551361788
  stderr: 0.003212611998524038
- name: density_ratio_z.gaussian.ratio_1.bin_34
  value: 0.6725235256433928
  stderr: 0.0053578736981294926
- name: gamma_z.gaussian.ratio_1.bin_35
  value: 0.88336080485952
  stderr: 0.0036442689038510907
- name: density_ratio_z.gaussian.ratio_1.bin_35
  value: 0.685328084964165
  stderr: 0.005012612636331043
- name: gamma_z.gaussian.ratio_1.bin_36
  value: 0.8892261804427479
  stderr: 0.0038735643444977397
- name: density_ratio_z.gaussian.ratio_1.bin_36
  value: 0.7001292770730441
  stderr: 0.005387878786307273
- name: gamma_z.gaussian.ratio_1.bin_37
  value: 0.901288528744728
  stderr: 0.0044108243491118165
- name: density_ratio_z.gaussian.ratio_1.bin_37
  value: 0.7181841708385761
  stderr: 0.006598464530808203
- name: gamma_z.gaussian.ratio_1.bin_38
  value: 0.9085105590730245
  stderr: 0.004512099109087388
- name: density_ratio_z.gaussian.ratio_1.bin_38
  value: 0.7479665590971711
  stderr: 0.007759106508249153
- name: gamma_z.gaussian.ratio_1.bin_39
  value: 0.920188424409536
  stderr: 0.003965653940628506
- name: density_ratio_z.gaussian.ratio_1.bin_39
  value: 0.773963420903168
  stderr: 0.008804169350516729
- name: gamma_z.gaussian.ratio_1.bin_40
  value: 0.9286162233866814
  stderr: 0.0043047475172485064
- name: density_ratio_z.gaussian.ratio_1.bin_40
  value: 0.8054437912527024
  stderr: 0.008464735806693149
- name: gamma_z.gaussian.ratio_1.bin_41
  value: 0.9321159618574691
  stderr: 0.0036678851957967157
- name: density_ratio_z.gaussian.ratio_1.bin_41
  value: 0.8447656560216521
  stderr: 0.008134989827366275
- name: gamma_z.gaussian.ratio_1.bin_42
  value: 0.9380611326440409
  stderr: 0.004673413731525833
- name: density_ratio_z.gaussian.ratio_1.bin_42
  value: 0.8852877458128515
  stderr: 0.010374451601263563
- name: gamma_z.gaussian.ratio_1.bin_43
  value: 0.9469524796532487
  stderr: 0.003260593663420514
- name: density_ratio_z.gaussian.ratio_1.bin_43
  value: 0.9311011707239375
  stderr: 0.011205966413925275
- name: gamma_z.gaussian.ratio_1.bin_44
  value: 0.9465663387788583
  stderr: 0.004038950146094895
- name: density_ratio_z.gaussian.ratio_1.bin_44
  value: 0.9811710710315895
  stderr: 0.011669768868042408
- name: gamma_z.gaussian.ratio_1.bin_45
  value: 0.9487717039615872
  stderr: 0.0034427027673165182
- name: density_ratio_z.gaussian.ratio_1.bin_45
  value: 1.0342910044169034
  stderr: 0.013304992414436856
- name: gamma_z.gaussian.ratio_1.bin_46
  value: 0.9562793898408165
  stderr: 0.004503486576451575
- name: density_ratio_z.gaussian.ratio_1.bin_46
  value: 1.0873590168573393
  stderr: 0.015463745198907565
- name: gamma_z.gaussian.ratio_1.bin_47
  value: 0.9580280225786069
  stderr: 0.005064084811781932
- name: density_ratio_z.gaussian.ratio_1.bin_47
  value: 1.1406341089889673
  stderr: 0.017917435164376407
- name: gamma_z.gaussian.ratio_1.bin_48
  value: 0.9595409445784929
  stderr: 0.0027807168508213955
- name: density_ratio_z.gaussian.ratio_1.bin_48
  value: 1.210476074700423
  stderr: 0.0190432831071335
- name: gamma_z.gaussian.ratio_1.bin_49
  value: 0.9504431869801917
  stderr: 0.005052742828448718
- name: density_ratio_z.gaussian.ratio_1.bin_49
  value: 1.2852046302463573
  stderr: 0.018898745472938856
- name: gamma_z.gaussian.ratio_1.bin_50
  value: 0.9545154376783149
  stderr: 0.004769280181707835
- name: density_ratio_z.gaussian.ratio_1.bin_50
  value: 1.3513206113535057
  stderr: 0.018758552882709497
- name: gamma_z.gaussian.ratio_1.bin_51
  value: 0.9511468899732733
  stderr: 0.0027984104125810478
- name: density_ratio_z.gaussian.ratio_1.bin_51
  value: 1.429962903807512
  stderr: 0.02139559515676982
- name: gamma_z.gaussian.ratio_1.bin_52
  value: 0.9535189619834347
  stderr: 0.005433091335618235
- name: density_ratio_z.gaussian.ratio_1.bin_52
  value: 1.4853387792199155
  stderr: 0.023089338873763025
- name: gamma_z.gaussian.ratio_1.bin_53
  value: 0.9515869671257896
  stderr: 0.005486189838342112
- name: density_ratio_z.gaussian.ratio_1.bin_53
  value: 1.5461111804676213
  stderr: 0.024808947113021996
- name: gamma_z.gaussian.ratio_1.bin_54
  value: 0.9572435653111082
  stderr: 0.004407820554427746
- name: density_ratio_z.gaussian.ratio_1.bin_54
  value: 1.628270836349597
  stderr: 0.029194100432365193
- name: gamma_z.gaussian.ratio_1.bin_55
  value: 0.9456903690888192
  stderr: 0.004296125201446092
- name: density_ratio_z.gaussian.ratio_1.bin_55
  value: 1.6875963099885982
  stderr: 0.026899710721510595
- name: gamma_z.gaussian.ratio_1.bin_56
  value: 0.9483679015315013
  stderr: 0.0056474633894342185
- name: density_ratio_z.gaussian.ratio_1.bin_56
  value: 1.7542599967430086
  stderr: 0.026867721535065024
- name: gamma_z.gaussian.ratio_1.bin_57
  value: 0.9345126871829394
  stderr: 0.0066127961665329886
- name: density_ratio_z.gaussian.ratio_1.bin_57
  value: 1.8406568204751859
  stderr: 0.03120653582755406
- name: gamma_z.gaussian.ratio_1.bin_58
  value: 0.9365729396290349
  stderr: 0.0051743188601012634
- name: density_ratio_z.gaussian.ratio_1.bin_58
  value: 1.911021731198398
  stderr: 0.032230753228562795
- name: gamma_z.gaussian.ratio_1.bin_59
  value: 0.9253077118119285
  stderr: 0.005997561511913308
- name: density_ratio_z.gaussian.ratio_1.bin_59
  value: 2.01816530012235
  stderr: 0.03149485868322103
- name: gamma_z.gaussian.ratio_1.bin_60
  value: 0.9264028239859411
  stderr: 0.005146539689158349
- name: density_ratio_z.gaussian.ratio_1.bin_60
  value: 2.097090331519719
  stderr: 0.03501708753923743
- name: gamma_z.gaussian.ratio_1.bin_61
  value: 0.9222217761420313
  stderr: 0.004766138491491389
- name: density_ratio_z.gaussian.ratio_1.bin_61
  value: 2.192095154489037
  stderr: 0.037055745682618824
- name: gamma_z.gaussian.ratio_1.bin_62
  value: 0.9271325652185113
  stderr: 0.004359735959711884
- name: density_ratio_z.gaussian.ratio_1.bin_62
  value: 2.2791558418449056
  stderr: 0.03782008258852654
- name: gamma_z.gaussian.ratio_1.bin_63
  value: 0.9199092414023299
  stderr: 0.0073078855750123815
- name: density_ratio_z.gaussian.ratio_1.bin_63
  value: 2.350674312582403
  stderr: 0.032403904488931996
- name: gamma_z.gaussian.ratio_5.bin_0
  value: 0.32733329132394684
  stderr: 0.0033324241630323615
- name: density_ratio_z.gaussian.ratio_5.bin_0
  value: 3.8853196793101126
  stderr: 0.06440166746290298
- name: gamma_z.gaussian.ratio_5.bin_1
  value: 0.414070133199776
  stderr: 0.0037729235015627007
- name: density_ratio_z.gaussian.ratio_5.bin_1
  value: 3.11308263904526
  stderr: 0.04536727008190793
- name: gamma_z.gaussian.ratio_5.bin_2
  value: 0.49446395277779615
  stderr: 0.003337327936787297
- name: density_ratio_z.gaussian.ratio_5.bin_2
  value: 2.6409048774503123
  stderr: 0.03526375966506015
- name: gamma_z.gaussian.ratio_5.bin_3
  value: 0.5525523696186776
  stderr: 0.003938190242463572
- name: density_ratio_z.gaussian.ratio_5.bin_3
  value: 2.364725600638022
  stderr: 0.037237300589021034
- name: gamma_z.gaussian.ratio_5.bin_4
  value: 0.6043126566840464
  stderr: 0.006002040013401584
- name: density_ratio_z.gaussian.ratio_5.bin_4
  value: 2.1595302093855397
  stderr: 0.02990736015161362
- name: gamma_z.gaussian.ratio_5.bin_5
  value: 0.6418042859576378
  stderr: 0.0038579583865060423
- name: density_ratio_z.gaussian.ratio_5.bin_5
  value: 1.995667003735703
  stderr: 0.02477941972393515
- name: gamma_z.gaussian.ratio_5.bin_6
  value: 0.6758586449766127
  stderr: 0.0041131994241588605
- name: density_ratio_z.gaussian.ratio_5.bin_6
  value: 1.8677350344613954
  stderr: 0.02654983875028371
- name: gamma_z.gaussian.ratio_5.bin_7
  value: 0.7111417173864034
  stderr: 0.004112398386863428
- name: density_ratio_z.gaussian.ratio_5.bin_7
  value: 1.7599213121822395
  stderr: 0.02235477236942979
- name: gamma_z.gaussian.ratio_5.bin_8
  value: 0.732539343950564
  stderr: 0.0035776331522323224
- name: density_ratio_z.gaussian.ratio_5.bin_8
  value: 1.6451700680272108
  stderr: 0.023288623431000285
- name: gamma_z.gaussian.ratio_5.bin_9
  value: 0.7559428994433093
  stderr: 0.0043746205021301145
- name: density_ratio_z.gaussian.ratio_5.bin_9
  value: 1.553550825465822
  stderr: 0.022456225567145063
- name: gamma_z.gaussian.ratio_5.bin_10
  value: 0.773806918966564
  stderr: 0.004876004277215159
- name: density_ratio_z.gaussian.ratio_5.bin_10
  value: 1.4577236633139228
  stderr: 0.01970736643721191
- name: gamma_z.gaussian.ratio_5.bin_11
  value: 0.7945200370820419
  stderr: 0.0044553307238931455
- name: density_ratio_z.gaussian.ratio_5.bin_11
  value: 1.385192109017563
  stderr: 0.01856327556359242
- name: gamma_z.gaussian.ratio_5.bin_12
  value: 0.8178437453782201
  stderr: 0.005155168981240179
- name: density_ratio_z.gaussian.ratio_5.bin_12
  value: 1.2998466442145777
  stderr: 0.016611757740898882
- name: gamma_z.gaussian.ratio_5.bin_13
  value: 0.8286577596568612
  stderr: 0.004070362747048827
- name: density_ratio_z.gaussian.ratio_5.bin_13
  value: 1.2350061848876528
  stderr: 0.015764423480242484
- name: gamma_z.gaussian.ratio_5.bin_14
  value: 0.8397689849150053
  stderr: 0.00404561083683173
- name: density_ratio_z.gaussian.ratio_5.bin_14
  value: 1.18002502488121
  stderr: 0.013507240220760506
- name: gamma_z.gaussian.ratio_5.bin_15
  value: 0.8529701849432368
  stderr: 0.0038542591787190665
- name: density_ratio_z.gaussian.ratio_5.bin_15
  value: 1.1230215026170152
  stderr: 0.012041475976725726
- name: gamma_z.gaussian.ratio_5.bin_16
  value: 0.8544201457564509
  stderr: 0.004790673680213853
- name: density_ratio_z.gaussian.ratio_5.bin_16
  value: 1.0740742419332543
  stderr: 0.008437561964795046
- name: gamma_z.gaussian.ratio_5.bin_17
  value: 0.8648637024825064
  stderr: 0.005357451922499115
- name: density_ratio_z.gaussian.ratio_5.bin_17
  value: 1.018337056362387
  stderr: 0.007917344493904443
- name: gamma_z.gaussian.ratio_5.bin_18
  value: 0.8744538420101786
  stderr: 0.004226281022958013
- name: density_ratio_z.gaussian.ratio_5.bin_18
  value: 0.9664185651178839
  stderr: 0.007676743131542828
- name: gamma_z.gaussian.ratio_5.bin_19
  value: 0.8794968975730931
  stderr: 0.004712167678776038
- name: density_ratio_z.gaussian.ratio_5.bin_19
  value: 0.9223043771951066
  stderr: 0.0073425683917761695
- name: gamma_z.gaussian.ratio_5.bin_20
  value: 0.8772154750069306
  stderr: 0.004428667872118445
- name: density_ratio_z.gaussian.ratio_5.bin_20
  value: 0.8791293131028474
  stderr: 0.006409068512645352
- name: gamma_z.gaussian.ratio_5.bin_21
  value: 0.8810439237465798
  stderr: 0.003227216857041302
- name: density_ratio_z.gaussian.ratio_5.bin_21
  value: 0.8371548937565353
  stderr: 0.006158650093772919
- name: gamma_z.gaussian.ratio_5.bin_22
  value: 0.8809848571480315
  stderr: 0.0039522715682764305
- name: density_ratio_z.gaussian.ratio_5.bin_22
  value: 0.8067405222645853
  stderr: 0.006855897845207583
- name: gamma_z.gaussian.ratio_5.bin_23
  value: 0.8800157678240503
  stderr: 0.004443138213872001
- name: density_ratio_z.gaussian.ratio_5.bin_23
  value: 0.7760548341445088
  stderr: 0.007945892627166709
- name: gamma_z.gaussian.ratio_5.bin_24
  value: 0.8712195952011724
  stderr: 0.004135877044848192
- name: density_ratio_z.gaussian.ratio_5.bin_24
  value: 0.7515579314214832
  stderr: 0.006150562114730029
- name: gamma_z.gaussian.ratio_5.bin_25
  value: 0.8724097841572318
  stderr: 0.0038295291920688495
- name: density_ratio_z.gaussian.ratio_5.bin_25
  value: 0.7259214577668941
  stderr: 0.004491362738193813
- name: gamma_z.gaussian.ratio_5.bin_26
  value: 0.8648052876980911
  stderr: 0.004428611100345255
- name: density_ratio_z.gaussian.ratio_5.bin_26
  value: 0.7066223775360261
  stderr: 0.00541402288659695
- name: gamma_z.gaussian.ratio_5.bin_27
  value: 0.8644223437016566
  stderr: 0.004589066222582601
- name: density_ratio_z.gaussian.ratio_5.bin_27
  value: 0.6890423905258027
  stderr: 0.005346391030099511
- name: gamma_z.gaussian.ratio_5.bin_28
  value: 0.8601346896423677
  stderr: 0.0048636329505085335
- name: density_ratio_z.gaussian.ratio_5.bin_28
  value: 0.6713228256087972
  stderr: 0.005601062021271783
- name: gamma_z.gaussian.ratio_5.bin_29
  value: 0.855431556359821
  stderr: 0.004352579163839507
- name: density_ratio_z.gaussian.ratio_5.bin_29
  value: 0.6664450138324985
  stderr: 0.003852475778156456
- name: gamma_z.gaussian.ratio_5.bin_30
  value: 0.8532376933601779
  stderr: 0.0030017809149569174
- name: density_ratio_z.gaussian.ratio_5.bin_30
  value: 0.6568356110702368
  stderr: 0.004598516958563745
- name: gamma_z.gaussian.ratio_5.bin_31
  value: 0.8553048610737485
  stderr: 0.002881536843892928
- name: density_ratio_z.gaussian.ratio_5.bin_31
  value: 0.6549126240303885
  stderr: 0.004321711014835344
- name: gamma_z.gaussian.ratio_5.bin_32
  value: 0.8526056495940912
  stderr: 0.0037693696190858415
- name: density_ratio_z.gaussian.ratio_5.bin_32
  value: 0.6553908599685363
  stderr: 0.005060689024746552
- name: gamma_z.gaussian.ratio_5.bin_33
  value: 0.8558979398459976
  stderr: 0.0032993742614268254
- name: density_ratio_z.gaussian.ratio_5.bin_33
  value: 0.6589619547852213
  stderr: 0.004213856549124403
- name: gamma_z.gaussian.ratio_5.bin_34
  value: 0.8534117835707438
  stderr: 0.0038250189120729154
- name: density_ratio_z.gaussian.ratio_5.bin_34
  value: 0.6652743088940598
  stderr: 0.003574334640568753
- name: gamma_z.gaussian.ratio_5.bin_35
  value: 0.8626548600046634
  stderr: 0.004047822734659129
- name: density_ratio_z.gaussian.ratio_5.bin_35
  value: 0.6721661533273511
  stderr: 0.00409717438978532
- name: gamma_z.gaussian.ratio_5.bin_36
  value: 0.8590307651672758
  stderr: 0.0036596418417282534
- name: density_ratio_z.gaussian.ratio_5.bin_36
  value: 0.6920427853302653
  stderr: 0.0040785117731579265
- name: gamma_z.gaussian.ratio_5.bin_37
  value: 0.8648228387175149
  stderr: 0.0035854112148075764
- name: density_ratio_z.gaussian.ratio_5.bin_37
  value: 0.7080758642543794
  stderr: 0.0030147178542073287
- name: gamma_z.gaussian.ratio_5.bin_38
  value: 0.8695129224879904
  stderr: 0.0032511906559186976
- name: density_ratio_z.gaussian.ratio_5.bin_38
  value: 0.7281521565144654
  stderr: 0.0021489494638165896
- name: gamma_z.gaussian.ratio_5.bin_39
  value: 0.8719682932144628
  stderr: 0.0030293005074262113
- name: density_ratio_z.gaussian.ratio_5.bin_39
  value: 0.7548310924449212
  stderr: 0.004162435333676621
- name: gamma_z.gaussian.ratio_5.bin_40
  value: 0.877706414597571
  stderr: 0.003326112038918725
- name: density_ratio_z.gaussian.ratio_5.bin_40
  value: 0.781419932695976
  stderr: 0.0056877812140925426
- name: gamma_z.gaussian.ratio_5.bin_41
  value: 0.8814922770009953
  stderr: 0.003625252889829802
- name: density_ratio_z.gaussian.ratio_5.bin_41
  value: 0.8054338260318108
  stderr: 0.006043461436645791
- name: gamma_z.gaussian.ratio_5.bin_42
  value: 0.8845515058995668
  stderr: 0.0034881775317416705
- name: density_ratio_z.gaussian.ratio_5.bin_42
  value: 0.8395377014674905
  stderr: 0.00590479579905758
- name: gamma_z.gaussian.ratio_5.bin_43
  value: 0.8822234680210393
  stderr: 0.004971965499255797
- name: density_ratio_z.gaussian.ratio_5.bin_43
  value: 0.8755090691452385
  stderr: 0.004562858199492661
- name: gamma_z.gaussian.ratio_5.bin_44
  value: 0.8749566945401265
  stderr: 0.004282963188457339
- name: density_ratio_z.gaussian.ratio_5.bin_44
  value: 0.9237529063141099
  stderr: 0.00740553590068048
- name: gamma_z.gaussian.ratio_5.bin_45
  value: 0.880850360940025
  stderr: 0.0038523215338308174
- name: density_ratio_z.gaussian.ratio_5.bin_45
  value: 0.9588195669357257
  stderr: 0.008830814046105702
- name: gamma_z.gaussian.ratio_5.bin_46
  value: 0.868119433489612
  stderr: 0.003924350579991922
- name: density_ratio_z.gaussian.ratio_5.bin_46
  value: 1.0110560259728865
  stderr: 0.006518273373617536
- name: gamma_z.gaussian.ratio_5.bin_47
  value: 0.8643433827809149
  stderr: 0.004665554369929759
- name: density_ratio_z.gaussian.ratio_5.bin_47
  value: 1.0653043341496844
  stderr: 0.00852498432509949
- name: gamma_z.gaussian.ratio_5.bin_48
  value: 0.8509530964702214
  stderr: 0.0054326509776465425
- name: density_ratio_z.gaussian.ratio_5.bin_48
  value: 1.1275423255633292
  stderr: 0.011527405442626218
- name: gamma_z.gaussian.ratio_5.bin_49
  value: 0.8379543030634916
  stderr: 0.004915398098738972
- name: density_ratio_z.gaussian.ratio_5.bin_49
  value: 1.199098999239929
  stderr: 0.012744905646706993
- name: gamma_z.gaussian.ratio_5.bin_50
  value: 0.8314753917420287
  stderr: 0.0042490803318955914
- name: density_ratio_z.gaussian.ratio_5.bin_50
  value: 1.260727369349404
  stderr: 0.014669501945844005
- name: gamma_z.gaussian.ratio_5.bin_51
  value: 0.813089345110756
  stderr: 0.005151543639114254
- name: density_ratio_z.gaussian.ratio_5.bin_51
  value: 1.3351789853206284
  stderr: 0.018162505032383206
- name: gamma_z.gaussian.ratio_5.bin_52
  value: 0.795053063182018
  stderr: 0.005803371272269852
- name: density_ratio_z.gaussian.ratio_5.bin_52
  value: 1.406877746196178
  stderr: 0.019490373914413547
- name: gamma_z.gaussian.ratio_5.bin_53
  value: 0.7710781387003544
  stderr: 0.0045155578708784404
- name: density_ratio_z.gaussian.ratio_5.bin_53
  value: 1.4893440482960134
  stderr: 0.01943663365210234
- name: gamma_z.gaussian.ratio_5.bin_54
  value: 0.7541007005128136
  stderr: 0.005149548498559951
- name: density_ratio_z.gaussian.ratio_5.bin_54
  value: 1.5786767147192131
  stderr: 0.02306270626976488
- name: gamma_z.gaussian.ratio_5.bin_55
  value: 0.7326213991690734
  stderr: 0.006896935099756969
- name: density_ratio_z.gaussian.ratio_5.bin_55
  value: 1.6495209551009564
  stderr: 0.025027161193272758
- name: gamma_z.gaussian.ratio_5.bin_56
  value: 0.7055998525136837
  stderr: 0.004958360704775797
- name: density_ratio_z.gaussian.ratio_5.bin_56
  value: 1.7602118173188102
  stderr: 0.026883963378461235
- name: gamma_z.gaussian.ratio_5.bin_57
  value: 0.6772847421016754
  stderr: 0.005724551084602378
- name: density_ratio_z.gaussian.ratio_5.bin_57
  value: 1.876266788915658
  stderr: 0.029326279947502247
- name: gamma_z.gaussian.ratio_5.bin_58
  value: 0.6449256545823053
  stderr: 0.0040727846314937005
- name: density_ratio_z.gaussian.ratio_5.bin_58
  value: 1.9899455097977574
  stderr: 0.028221851557961284
- name: gamma_z.gaussian.ratio_5.bin_59
  value: 0.6062695099150098
  stderr: 0.005479320071938362
- name: density_ratio_z.gaussian.ratio_5.bin_59
  value: 2.159543132982161
  stderr: 0.03004238666032338
- name: gamma_z.gaussian.ratio_5.bin_60
  value: 0.559364727779488
  stderr: 0.0052943309191092
- name: density_ratio_z.gaussian.ratio_5.bin_60
  value: 2.353847208716683
  stderr: 0.04219097485587363
- name: gamma_z.gaussian.ratio_5.bin_61
  value: 0.5046899727755221
  stderr: 0.0038038171570885307
- name: density_ratio_z.gaussian.ratio_5.bin_61
  value: 2.6339206446766372
  stderr: 0.0345647724829402
- name: gamma_z.gaussian.ratio_5.bin_62
  value: 0.41388623104682676
  stderr: 0.0038040434812838973
- name: density_ratio_z.gaussian.ratio_5.bin_62
  value: 3.1174509301027413
  stderr: 0.04350491383382652
- name: gamma_z.gaussian.ratio_5.bin_63
  value: 0.32543341195723136
  stderr: 0.002982935548875151
- name: density_ratio_z.gaussian.ratio_5.bin_63
  value: 3.9003428540575564
  stderr: 0.06878753464801984
- name: gamma_z.gaussian.ratio_25.bin_0
  value: 0.12387837931734064
  stderr: 0.0013135729993958122
- name: density_ratio_z.gaussian.ratio_25.bin_0
  value: 5.493867062814928
  stderr: 0.06497852606673453
- name: gamma_z.gaussian.ratio_25.bin_1
  value: 0.2188156688658823
  stderr: 0.001709071358856395
- name: density_ratio_z.gaussian.ratio_25.bin_1
  value: 3.310066294315238
  stderr: 0.034743307798328606
- name: gamma_z.gaussian.ratio_25.bin_2
  value: 0.31034473676221014
  stderr: 0.002580530082051812
- name: density_ratio_z.gaussian.ratio_25.bin_2
  value: 2.4456543777244617
  stderr: 0.02723490159722643
- name: gamma_z.gaussian.ratio_25.bin_3
  value: 0.3782680665664348
  stderr: 0.0029677990648228586
- name: density_ratio_z.gaussian.ratio_25.bin_3
  value: 2.131669202809994
  stderr: 0.018029030341965922
- name: gamma_z.gaussian.ratio_25.bin_4
  value: 0.4327499372222684
  stderr: 0.0037864627660364417
- name: density_ratio_z.gaussian.ratio_25.bin_4
  value: 1.9024928042382852
  stderr: 0.013972488383450152
- name: gamma_z.gaussian.ratio_25.bin_5
  value: 0.4888250257142563
  stderr: 0.0028698192436087547
- name: density_ratio_z.gaussian.ratio_25.bin_5
  value: 1.731446824763029
  stderr: 0.013805481374977403
- name: gamma_z.gaussian.ratio_25.bin_6
  value: 0.5217107250551465
  stderr: 0.005316272344053931
- name: density_ratio_z.gaussian.ratio_25.bin_6
  value: 1.6020835662656943
  stderr: 0.013362233847439012
- name: gamma_z.gaussian.ratio_25.bin_7
  value: 0.5671865872347879
  stderr: 0.0031634160497699642
- name: density_ratio_z.gaussian.ratio_25.bin_7
  value: 1.4927519107468237
  stderr: 0.015793886273306933
- name: gamma_z.gaussian.ratio_25.bin_8
  value: 0.597569513256241
  stderr: 0.006563569761148139
- name: density_ratio_z.gaussian.ratio_25.bin_8
  value: 1.3955392566605056
  stderr: 0.01371336459590936
- name: gamma_z.gaussian.ratio_25.bin_9
  value: 0.6415602182638246
  stderr: 0.005853667164188291
- name: density_ratio_z.gaussian.ratio_25.bin_9
  value: 1.2892989822162626
  stderr: 0.012262134462113937
- name: gamma_z.gaussian.ratio_25.bin_10
  value: 0.6731772246793521
  stderr: 0.004778799582721897
- name: density_ratio_z.gaussian.ratio_25.bin_10
  value: 1.2289945391309822
  stderr: 0.008701986749190871
- name: gamma_z.gaussian.ratio_25.bin_11
  value: 0.6917232744220343
  stderr: 0.003979295743390813
- name: density_ratio_z.gaussian.ratio_25.bin_11
  value: 1.1679275635885509
  stderr: 0.011460514542761592
- name: gamma_z.gaussian.ratio_25.bin_12
  value: 0.7067087397939404
  stderr: 0.004088092760387212
- name: density_ratio_z.gaussian.ratio_25.bin_12
  value: 1.1064833154132006
  stderr: 0.008430769789413812
- name: gamma_z.gaussian.ratio_25.bin_13
  value: 0.7286760728562355
  stderr: 0.00392010781821515
- name: density_ratio_z.gaussian.ratio_25.bin_13
  value: 1.0612556739022965
  stderr: 0.007733540096693027
- name: gamma_z.gaussian.ratio_25.bin_14
  value: 0.7560921343675612
  stderr: 0.0035758576513782135
- name: density_ratio_z.gaussian.ratio_25.bin_14
  value: 1.003249102054803
  stderr: 0.007315999477251515
- name: gamma_z.gaussian.ratio_25.bin_15
  value: 0.7815678026522667
  stderr: 0.004829732665580177
- name: density_ratio_z.gaussian.ratio_25.bin_15
  value: 0.9635126379795329
  stderr: 0.0052947517588650865
- name: gamma_z.gaussian.ratio_25.bin_16
  value: 0.7810754373679069
  stderr: 0.004964575235269314
- name: density_ratio_z.gaussian.ratio_25.bin_16
  value: 0.931137793375068
  stderr: 0.005169025354498446
- name: gamma_z.gaussian.ratio_25.bin_17
  value: 0.7916297268354008
  stderr: 0.002084914700296539
- name: density_ratio_z.gaussian.ratio_25.bin_17
  value: 0.8983263292526951
  stderr: 0.0053093385796950865
- name: gamma_z.gaussian.ratio_25.bin_18
  value: 0.8036843262867019
  stderr: 0.003806452886242435
- name: density_ratio_z.gaussian.ratio_25.bin_18
  value: 0.8702169722209542
  stderr: 0.004524112117274706
- name: gamma_z.gaussian.ratio_25.bin_19
  value: 0.8063237711987701
  stderr: 0.004925291883882454
- name: density_ratio_z.gaussian.ratio_25.bin_19
  value: 0.8376747554508348
  stderr: 0.005099681544017451
- name: gamma_z.gaussian.ratio_25.bin_20
  value: 0.8097592275331633
  stderr: 0.006570505853319388
- name: density_ratio_z.gaussian.ratio_25.bin_20
  value: 0.8085221814793184
  stderr: 0.0053447163689671045
- name: gamma_z.gaussian.ratio_25.bin_21
  value: 0.8196623050453608
  stderr: 0.003972385078024668
- name: density_ratio_z.gaussian.ratio_25.bin_21
  value: 0.7873360489797921
  stderr: 0.007882389072549735
- name: gamma_z.gaussian.ratio_25.bin_22
  value: 0.8187959039741546
  stderr: 0.003258676889101081
- name: density_ratio_z.gaussian.ratio_25.bin_22
  value: 0.7634656209458662
  stderr: 0.006663345333749979
- name: gamma_z.gaussian.ratio_25.bin_23
  value: 0.820757765331167
  stderr: 0.004254228853286052
- name: density_ratio_z.gaussian.ratio_25.bin_23
  value: 0.7423569486937434
  stderr: 0.0049760424711936665
- name: gamma_z.gaussian.ratio_25.bin_24
  value: 0.8259888055818867
  stderr: 0.0032831689196197835
- name: density_ratio_z.gaussian.ratio_25.bin_24
  value: 0.7319168335981212
  stderr: 0.005782981281472087
- name: gamma_z.gaussian.ratio_25.bin_25
  value: 0.8215101690701824
  stderr: 0.002989513295260107
- name: density_ratio_z.gaussian.ratio_25.bin_25
  value: 0.7173231569705751
  stderr: 0.005402848491499978
- name: gamma_z.gaussian.ratio_25.bin_26
  value: 0.8189008373162558
  stderr: 0.003413698708687452
- name: density_ratio_z.gaussian.ratio_25.bin_26
  value: 0.6991301711430095
  stderr: 0.004545657434957927
- name: gamma_z.gaussian.ratio_25.bin_27
  value: 0.819265645688516
  stderr: 0.003403423663869747
- name: density_ratio_z.gaussian.ratio_25.bin_27
  value: 0.6808834187338682
  stderr: 0.004792712686492325
- name: gamma_z.gaussian.ratio_25.bin_28
  value: 0.8207587075706588
  stderr: 0.0035658156001337057
- name: density_ratio_z.gaussian.ratio_25.bin_28
  value: 0.6723444837149695
  stderr: 0.004176182462446243
- name: gamma_z.gaussian.ratio_25.bin_29
  value: 0.8224209551376297
  stderr: 0.003689716453973406
- name: density_ratio_z.gaussian.ratio_25.bin_29
  value: 0.6670416281404054
  stderr: 0.005160628849901115
- name: gamma_z.gaussian.ratio_25.bin_30
  value: 0.8253934868155657
  stderr: 0.00410245584958394
- name: density_ratio_z.gaussian.ratio_25.bin_30
  value: 0.6605302347454638
  stderr: 0.005921289949031967
- name: gamma_z.gaussian.ratio_25.bin_31
  value: 0.8196118477876754
  stderr: 0.0033899624572536545
- name: density_ratio_z.gaussian.ratio_25.bin_31
  value: 0.6599591462093379
  stderr: 0.00555066791297302
- name: gamma_z.gaussian.ratio_25.bin_32
  value: 0.8246566582192589
  stderr: 0.0038862760357296004
- name: density_ratio_z.gaussian.ratio_25.bin_32
  value: 0.6580983667057569
  stderr: 0.004595014195780713
- name: gamma_z.gaussian.ratio_25.bin_33
  value: 0.8272338818724728
  stderr: 0.00465031943174827
- name: density_ratio_z.gaussian.ratio_25.bin_33
  value: 0.6622900503026686
  stderr: 0.004553979472431131
- name: gamma_z.gaussian.ratio_25.bin_34
  value: 0.8297701201511518
  stderr: 0.0037173313999639395
- name: density_ratio_z.gaussian.ratio_25.bin_34
  value: 0.6644421016500356
  stderr: 0.0038717641825872827
- name: gamma_z.gaussian.ratio_25.bin_35
  value: 0.8247115056465909
  stderr: 0.0023217572334499562
- name: density_ratio_z.gaussian.ratio_25.bin_35
  value: 0.6722926715322662
  stderr: 0.0038277341070165447
- name: gamma_z.gaussian.ratio_25.bin_36
  value: 0.83105491380947
  stderr: 0.00444308006252593
- name: density_ratio_z.gaussian.ratio_25.bin_36
  value: 0.6802484995582456
  stderr: 0.005468217458364103
- name: gamma_z.gaussian.ratio_25.bin_37
  value: 0.8264793615022333
  stderr: 0.00483035475510579
- name: density_ratio_z.gaussian.ratio_25.bin_37
  value: 0.6913636245820481
  stderr: 0.0044254559622842835
- name: gamma_z.gaussian.ratio_25.bin_38
  value: 0.8347800824908855
  stderr: 0.0043985380455419205
- name: density_ratio_z.gaussian.ratio_25.bin_38
  value: 0.7098330815589019
  stderr: 0.00458804399855834
- name: gamma_z.gaussian.ratio_25.bin_39
  value: 0.8268064337681066
  stderr: 0.0034676492529901425
- name: density_ratio_z.gaussian.ratio_25.bin_39
  value: 0.7238241553714548
  stderr: 0.004831333826201517
- name: gamma_z.gaussian.ratio_25.bin_40
  value: 0.8283681157517381
  stderr: 0.002608403963119573
- name: density_ratio_z.gaussian.ratio_25.bin_40
  value: 0.7421027897637459
  stderr: 0.004758884405862594
- name: gamma_z.gaussian.ratio_25.bin_41
  value: 0.8258473240056939
  stderr: 0.00382781127324311
- name: density_ratio_z.gaussian.ratio_25.bin_41
  value: 0.7707352858524695
  stderr: 0.0039655640956378895
- name: gamma_z.gaussian.ratio_25.bin_42
  value: 0.8277990399346751
  stderr: 0.004134033767474933
- name: density_ratio_z.gaussian.ratio_25.bin_42
  value: 0.7856172556218449
  stderr: 0.005256146607708596
- name: gamma_z.gaussian.ratio_25.bin_43
  value: 0.819824758583892
  stderr: 0.0038320727480846872
- name: density_ratio_z.gaussian.ratio_25.bin_43
  value: 0.812587939137343
  stderr: 0.007101377864755353
- name: gamma_z.gaussian.ratio_25.bin_44
  value: 0.8101803420244358
  stderr: 0.003926327363794816
- name: density_ratio_z.gaussian.ratio_25.bin_44
  value: 0.8411183100379921
  stderr: 0.005858193654887553
- name: gamma_z.gaussian.ratio_25.bin_45
  value: 0.798879624840207
  stderr: 0.005165350668465551
- name: density_ratio_z.gaussian.ratio_25.bin_45
  value: 0.8625178180301081
  stderr: 0.006637712385393458
- name: gamma_z.gaussian.ratio_25.bin_46
  value: 0.8027771527895989
  stderr: 0.003173130403179743
- name: density_ratio_z.gaussian.ratio_25.bin_46
  value: 0.8991148757970877
  stderr: 0.005487006035100167
- name: gamma_z.gaussian.ratio_25.bin_47
  value: 0.784334775092247
  stderr: 0.0056776781377800315
- name: density_ratio_z.gaussian.ratio_25.bin_47
  value: 0.9415413954709347
  stderr: 0.006489275869677888
- name: gamma_z.gaussian.ratio_25.bin_48
  value: 0.7763869009034251
  stderr: 0.00452600983999424
- name: density_ratio_z.gaussian.ratio_25.bin_48
  value: 0.9762586403080749
  stderr: 0.006697623792218279
- name: gamma_z.gaussian.ratio_25.bin_49
  value: 0.7536599764028803
  stderr: 0.004232688069503801
- name: density_ratio_z.gaussian.ratio_25.bin_49
  value: 1.0245695401141035
  stderr: 0.007774397873248463
- name: gamma_z.gaussian.ratio_25.bin_50
  value: 0.7406387830897652
  stderr: 0.003797493244504889
- name: density_ratio_z.gaussian.ratio_25.bin_50
  value: 1.0789335339490786
  stderr: 0.005963415280925618
- name: gamma_z.gaussian.ratio_25.bin_51
  value: 0.7086612859001753
  stderr: 0.004469543845837094
- name: density_ratio_z.gaussian.ratio_25.bin_51
  value: 1.1296135991781135
  stderr: 0.007247569700281733
- name: gamma_z.gaussian.ratio_25.bin_52
  value: 0.6919629434161594
  stderr: 0.004986665537397424
- name: density_ratio_z.gaussian.ratio_25.bin_52
  value: 1.194757899315654
  stderr: 0.006748678093383668
- name: gamma_z.gaussian.ratio_25.bin_53
  value: 0.6628867331655923
  stderr: 0.004516092254163756
- name: density_ratio_z.gaussian.ratio_25.bin_53
  value: 1.2595437765401276
  stderr: 0.00782675726540951
- name: gamma_z.gaussian.ratio_25.bin_54
  value: 0.6460937067713023
  stderr: 0.004816935114936053
- name: density_ratio_z.gaussian.ratio_25.bin_54
  value: 1.3261949900721313
  stderr: 0.010085017316868117
- name: gamma_z.gaussian.ratio_25.bin_55
  value: 0.6102483155187914
  stderr: 0.005747633960783919
- name: density_ratio_z.gaussian.ratio_25.bin_55
  value: 1.391455699930496
  stderr: 0.012992655203769285
- name: gamma_z.gaussian.ratio_25.bin_56
  value: 0.569256021957222
  stderr: 0.005924073729666354
- name: density_ratio_z.gaussian.ratio_25.bin_56
  value: 1.5035869979922818
  stderr: 0.011869257485988704
- name: gamma_z.gaussian.ratio_25.bin_57
  value: 0.527737071917226
  stderr: 0.0032763976115558046
- name: density_ratio_z.gaussian.ratio_25.bin_57
  value: 1.6313464751085867
  stderr: 0.012515919560402917
- name: gamma_z.gaussian.ratio_25.bin_58
  value: 0.4788563238882702
  stderr: 0.004445168707082962
- name: density_ratio_z.gaussian.ratio_25.bin_58
  value: 1.7736209837930055
  stderr: 0.01667443760878777
- name: gamma_z.gaussian.ratio_25.bin_59
  value: 0.4362165101956134
  stderr: 0.00346928621440901
- name: density_ratio_z.gaussian.ratio_25.bin_59
  value: 1.9468171374510068
  stderr: 0.012833264996279741
- name: gamma_z.gaussian.ratio_25.bin_60
  value: 0.37241537250038775
  stderr: 0.004015998615557094
- name: density_ratio_z.gaussian.ratio_25.bin_60
  value: 2.1659273181959366
  stderr: 0.019593327497266694
- name: gamma_z.gaussian.ratio_25.bin_61
  value: 0.3101507727483857
  stderr: 0.001873365650760537
- name: density_ratio_z.gaussian.ratio_25.bin_61
  value: 2.529376782990166
  stderr: 0.026560443639693752
- name: gamma_z.gaussian.ratio_25.bin_62
  value: 0.2164344851203453
  stderr: 0.0019204885274352237
- name: density_ratio_z.gaussian.ratio_25.bin_62
  value: 3.328418600978999
  stderr: 0.033721745114667426
- name: gamma_z.gaussian.ratio_25.bin_63
  value: 0.12168367381417275
  stderr: 0.0012214417977816031
- name: density_ratio_z.gaussian.ratio_25.bin_63
  value: 5.538393163774469
  stderr: 0.048374768529873026
- name: bulk_gamma.maxwell.ratio_1
  value: 0.9841229227577593
  stderr: 0.0012118381753532144
  headline: true
- name: wall_gamma.maxwell.ratio_1
  value: 0.971082588052314
  stderr: 0.00566194372926557
  headline: true
- name: wall_density_ratio.maxwell.ratio_1
  value: 2.430781719686862
  stderr: 0.01800534482066474
- name: centre_density_ratio.maxwell.ratio_1
  value: 0.6511501168995668
  stderr: 0.0031591449925187833
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_1
  value: 0.018358018070437798
  stderr: 0.0028382642378153877
  headline: true
- name: bulk_gamma.maxwell.ratio_5
  value: 0.9069445730426877
  stderr: 0.0015967939919520995
  headline: true
- name: wall_gamma.maxwell.ratio_5
  value: 0.3841678350836829
  stderr: 0.0017232570206571986
  headline: true
- name: wall_density_ratio.maxwell.ratio_5
  value: 3.7541138111977177
  stderr: 0.025806602301896048
- name: centre_density_ratio.maxwell.ratio_5
  value: 0.6552943784017657
  stderr: 0.003590584844644738
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_5
  value: 0.009028439724164228
  stderr: 0.0028800842427357805
  headline: true
- name: bulk_gamma.maxwell.ratio_25
  value: 0.8325403785603537
  stderr: 0.0017651075736925476
  headline: true
- name: wall_gamma.maxwell.ratio_25
  value: 0.15616278166223052
  stderr: 0.001146656569417795
  headline: true
- name: wall_density_ratio.maxwell.ratio_25
  value: 5.1358288770053475
  stderr: 0.032727122878052
- name: centre_density_ratio.maxwell.ratio_25
  value: 0.6600192137634004
  stderr: 0.0030647297560543376
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_25
  value: 0.003721157542784126
  stderr: 0.002200368251640252
  headline: true
- name: bulk_gamma_spread.maxwell.ratio_5_minus_ratio_1
  value: -0.07717834971507154
  stderr: 0.002004570481668761
- name: bulk_gamma_spread.maxwell.ratio_25_minus_ratio_5
  value: -0.07440419448233404
  stderr: 0.0023802007897320582
- name: gamma_z.maxwell.ratio_1.bin_0
  value: 0.9766020711834644
  stderr: 0.007344827171088963
- name: density_ratio_z.maxwell.ratio_1.bin_0
  value: 2.397985725614592
  stderr: 0.040445675791273984
- name: gamma_z.maxwell.ratio_1.bin_1
  value: 0.9768504685505709
  stderr: 0.005906271792998479
- name: density_ratio_z.maxwell.ratio_1.bin_1
  value: 2.3412187571748646
  stderr: 0.0313741711978981
- name: gamma_z.maxwell.ratio_1.bin_2
  value: 0.9837793306413978
  stderr: 0.006430487875404595
- name: density_ratio_z.maxwell.ratio_1.bin_2
  value: 2.2658364320447095
  stderr: 0.03187302981806635
- name: gamma_z.maxwell.ratio_1.bin_3
  value: 0.9822139860349233
  stderr: 0.006112670036309745
- name: density_ratio_z.maxwell.ratio_1.bin_3
  value: 2.179219935434531
  stderr: 0.03191462296805013
- name: gamma_z.maxwell.ratio_1.bin_4
  value: 0.9890963755396528
  stderr: 0.0060081371533656815
- name: density_ratio_z.maxwell.ratio_1.bin_4
  value: 2.0767437957973636
  stderr: 0.030431312530049225
- name: gamma_z.maxwell.ratio_1.bin_5
  value: 0.9789299415542814
  stderr: 0.004378864967659128
- name: density_ratio_z.maxwell.ratio_1.bin_5
  value: 2.0317205986508298
  stderr: 0.02882838017786457
- name: gamma_z.maxwell.ratio_1.bin_6
  value: 0.9713108560045438
  stderr: 0.00426016968839351
- name: density_ratio_z.maxwell.ratio_1.bin_6
  value: 1.9545052479423535
  stderr: 0.026849072898383012
- name: gamma_z.maxwell.ratio_1.bin_7
  value: 0.9801036620499648
  stderr: 0.005469602725666778
- name: density_ratio_z.maxwell.ratio_1.bin_7
  value: 1.8582932668526544
  stderr: 0.025986855958755335
- name: gamma_z.maxwell.ratio_1.bin_8
  value: 0.9729403776693171
  stderr: 0.005576378198653186
- name: density_ratio_z.maxwell.ratio_1.bin_8
  value: 1.7790246580355917
  stderr: 0.02100558634491129
- name: gamma_z.maxwell.ratio_1.bin_9
  value: 0.9789208169851369
  stderr: 0.005155796478513371
- name: density_ratio_z.maxwell.ratio_1.bin_9
  value: 1.688116439220039
  stderr: 0.021847815804001924
- name: gamma_z.maxwell.ratio_1.bin_10
  value: 0.9797573278892391
  stderr: 0.006055004757199059
- name: density_ratio_z.maxwell.ratio_1.bin_10
  value: 1.5972054165285816
  stderr: 0.02142842547380721
- name: gamma_z.maxwell.ratio_1.bin_11
  value: 0.9810356757737081
  stderr: 0.006433157185625374
- name: density_ratio_z.maxwell.ratio_1.bin_11
  value: 1.5246166663712264
  stderr: 0.022185334759301234
- name: gamma_z.maxwell.ratio_1.bin_12
  value: 0.9760384029644902
  stderr: 0.006396692081671338
- name: density_ratio_z.maxwell.ratio_1.bin_12
  value: 1.4643534406393743
  stderr: 0.020100713292180127
- name: gamma_z.maxwell.ratio_1.bin_13
  value: 0.9786478481405491
  stderr: 0.007027240870278489
- name: density_ratio_z.maxwell.ratio_1.bin_13
  value: 1.3890497507223811
  stderr: 0.017898688971853094
- name: gamma_z.maxwell.ratio_1.bin_14
  value: 0.9761738962733109
  stderr: 0.005985653407228139
- name: density_ratio_z.maxwell.ratio_1.bin_14
  value: 1.321461874548629
  stderr: 0.014197638046202212
- name: gamma_z.maxwell.ratio_1.bin_15
  value: 0.975277422986324
  stderr: 0.005994533932713258
- name: density_ratio_z.maxwell.ratio_1.bin_15
  value: 1.2612744361189596
  stderr: 0.013498696867908961
- name: gamma_z.maxwell.ratio_1.bin_16
  value: 0.9727481804480389
  stderr: 0.00414710538348225
- name: density_ratio_z.maxwell.ratio_1.bin_16
  value: 1.1993590237726497
  stderr: 0.01428700791020426
- name: gamma_z.maxwell.ratio_1.bin_17
  value: 0.9700397149134508
  stderr: 0.0036343311764794094
- name: density_ratio_z.maxwell.ratio_1.bin_17
  value: 1.130338975104318
  stderr: 0.014750923849690413
- name: gamma_z.maxwell.ratio_1.bin_18
  value: 0.9651763847238458
  stderr: 0.0036321642013733167
- name: density_ratio_z.maxwell.ratio_1.bin_18
  value: 1.0665104042655342
  stderr: 0.01374340782559353
- name: gamma_z.maxwell.ratio_1.bin_19
  value: 0.9578096922602296
  stderr: 0.004575508026403654
- name: density_ratio_z.maxwell.ratio_1.bin_19
  value: 1.021229173284052
  stderr: 0.013509719018957433
- name: gamma_z.maxwell.ratio_1.bin_20
  value: 0.9607730373319924
  stderr: 0.00351731285900098
- name: density_ratio_z.maxwell.ratio_1.bin_20
  value: 0.9602114263351613
  stderr: 0.010867447196560555
- name: gamma_z.maxwell.ratio_1.bin_21
  value: 0.9543957726103761
  stderr: 0.0032000260525677448
- name: density_ratio_z.maxwell.ratio_1.bin_21
  value: 0.908163203222205
  stderr: 0.010243125908921083
- name: gamma_z.maxwell.ratio_1.bin_22
  value: 0.9443810961521062
  stderr: 0.003593975393652077
- name: density_ratio_z.maxwell.ratio_1.bin_22
  value: 0.866519090698476
  stderr: 0.007579249215951066
- name: gamma_z.maxwell.ratio_1.bin_23
  value: 0.9318663051262528
  stderr: 0.004722369929539048
- name: density_ratio_z.maxwell.ratio_1.bin_23
  value: 0.8196368854764609
  stderr: 0.00863303696349358
- name: gamma_z.maxwell.ratio_1.bin_24
  value: 0.9247132838480812
  stderr: 0.004510416107167193
- name: density_ratio_z.maxwell.ratio_1.bin_24
  value: 0.7834736772876633
  stderr: 0.0062696977641781785
- name: gamma_z.maxwell.ratio_1.bin_25
  value: 0.9174811934702326
  stderr: 0.004359421141182614
- name: density_ratio_z.maxwell.ratio_1.bin_25
  value: 0.7473902206750113
  stderr: 0.005977550513637942
- name: gamma_z.maxwell.ratio_1.bin_26
  value: 0.9105484215313029
  stderr: 0.0025635818559764864
- name: density_ratio_z.maxwell.ratio_1.bin_26
  value: 0.7222935336477269
  stderr: 0.006675031729090877
- name: gamma_z.maxwell.ratio_1.bin_27
  value: 0.8957197069495382
  stderr: 0.0028931646628592564
- name: density_ratio_z.maxwell.ratio_1.bin_27
  value: 0.7005767984178299
  stderr: 0.006230126308649582
- name: gamma_z.maxwell.ratio_1.bin_28
  value: 0.8865154470134564
  stderr: 0.0024162683638370265
- name: density_ratio_z.maxwell.ratio_1.bin_28
  value: 0.6849409449796036
  stderr: 0.004917158733740865
- name: gamma_z.maxwell.ratio_1.bin_29
  value: 0.8815529126631853
  stderr: 0.0022706727006690393
- name: density_ratio_z.maxwell.ratio_1.bin_29
  value: 0.6710149694724329
  stderr: 0.004090715527177454
- name: gamma_z.maxwell.ratio_1.bin_30
  value: 0.8797667795760832
  stderr: 0.0028193735671221444
- name: density_ratio_z.maxwell.ratio_1.bin_30
  value: 0.6558638653392603
  stderr: 0.00361505726283124
- name: gamma_z.maxwell.ratio_1.bin_31
  value: 0.8783698896114096
  stderr: 0.002519385989052615
- name: density_ratio_z.maxwell.ratio_1.bin_31
  value: 0.653443989743131
  stderr: 0.0035883741001521254
- name: gamma_z.maxwell.ratio_1.bin_32
  value: 0.8792347160150509
  stderr: 0.002675227695673408
- name: density_ratio_z.maxwell.ratio_1.bin_32
  value: 0.6488649738427894
  stderr: 0.0037337169334839713
- name: gamma_z.maxwell.ratio_1.bin_33
  value: 0.8858859659684174
  stderr: 0.003070767356928874
- name: density_ratio_z.maxwell.ratio_1.bin_33
  value: 0.6506540811347209
  stderr: 0.0034840649198813385
- name: gamma_z.maxwell.ratio_1.bin_34
  value: 0.8940655388752423
  stderr: 0.004269162781198687
- name: density_ratio_z.maxwell.ratio_1.bin_34
  value: 0.6554367584124121
  stderr: 0.005848731895829892
- name: gamma_z.maxwell.ratio_1.bin_35
  value: 0.900185974983765
  stderr: 0.003745723874417525
- name: density_ratio_z.maxwell.ratio_1.bin_35
  value: 0.6719531796980545
  stderr: 0.004917955742303073
- name: gamma_z.maxwell.ratio_1.bin_36
  value: 0.9029586244538832
  stderr: 0.003967043081449973
- name: density_ratio_z.maxwell.ratio_1.bin_36
  value: 0.7017899943482547
  stderr: 0.005487142198653288
- name: gamma_z.maxwell.ratio_1.bin_37
  value: 0.9162118508318478
  stderr: 0.0041562862694924175
- name: density_ratio_z.maxwell.ratio_1.bin_37
  value: 0.7257410326816635
  stderr: 0.005902026859351516
- name: gamma_z.maxwell.ratio_1.bin_38
  value: 0.9204278177527214
  stderr: 0.004076509147665251
- name: density_ratio_z.maxwell.ratio_1.bin_38
  value: 0.7531110910295112
  stderr: 0.005967064361995073
- name: gamma_z.maxwell.ratio_1.bin_39
  value: 0.9278078986955821
  stderr: 0.004304848894274793
- name: density_ratio_z.maxwell.ratio_1.bin_39
  value: 0.787372218146246
  stderr: 0.007489878572022776
- name: gamma_z.maxwell.ratio_1.bin_40
  value: 0.9394291534029414
  stderr: 0.003899338258005258
- name: density_ratio_z.maxwell.ratio_1.bin_40
  value: 0.8210759204671385
  stderr: 0.005952311796447005
- name: gamma_z.maxwell.ratio_1.bin_41
  value: 0.9478122563137102
  stderr: 0.003887769598825251
- name: density_ratio_z.maxwell.ratio_1.bin_41
  value: 0.8591842354455206
  stderr: 0.008582989170093274
- name: gamma_z.maxwell.ratio_1.bin_42
  value: 0.9544707562127044
  stderr: 0.004243619094400194
- name: density_ratio_z.maxwell.ratio_1.bin_42
  value: 0.9118496185647069
  stderr: 0.00840807278615484
- name: gamma_z.maxwell.ratio_1.bin_43
  value: 0.9626672948954211
  stderr: 0.0021167064218646937
- name: density_ratio_z.maxwell.ratio_1.bin_43
  value: 0.964882309846018
  stderr: 0.010877283960174806
- name: gamma_z.maxwell.ratio_1.bin_44
  value: 0.9651245360465622
  stderr: 0.00410865296340088
- name: density_ratio_z.maxwell.ratio_1.bin_44
  value: 1.0193157996247155
  stderr: 0.012455256028918098
- name: gamma_z.maxwell.ratio_1.bin_45
  value: 0.975774683027818
  stderr: 0.004733418638384956
- name: density_ratio_z.maxwell.ratio_1.bin_45
  value: 1.0765835612664554
  stderr: 0.013050653027494403
- name: gamma_z.maxwell.ratio_1.bin_46
  value: 0.9729169506026889
  stderr: 0.004311028541126397
- name: density_ratio_z.maxwell.ratio_1.bin_46
  value: 1.1477844637178
  stderr: 0.015853952922611575
- name: gamma_z.maxwell.ratio_1.bin_47
  value: 0.9743981894825118
  stderr: 0.004536086762805274
- name: density_ratio_z.maxwell.ratio_1.bin_47
  value: 1.2082122897136858
  stderr: 0.020775074394424116
- name: gamma_z.maxwell.ratio_1.bin_48
  value: 0.9769021410945676
  stderr: 0.004651949339223312
- name: density_ratio_z.maxwell.ratio_1.bin_48
  value: 1.274296068780281
  stderr: 0.019646542656637952
- name: gamma_z.maxwell.ratio_1.bin_49
  value: 0.9826224605690749
  stderr: 0.004358704823676224
- name: density_ratio_z.maxwell.ratio_1.bin_49
  value: 1.3473851827019778
  stderr: 0.019575229153458974
- name: gamma_z.maxwell.ratio_1.bin_50
  value: 0.9786640358984408
  stderr: 0.0037950104699372897
- name: density_ratio_z.maxwell.ratio_1.bin_50
  value: 1.4269978104089789
  stderr: 0.022115413960957085
- name: gamma_z.maxwell.ratio_1.bin_51
  value: 0.9800417979105819
  stderr: 0.004238118516198396
- name: density_ratio_z.maxwell.ratio_1.bin_51
  value: 1.503732568503019
  stderr: 0.024288026323486613
- name: gamma_z.maxwell.ratio_1.bin_52
  value: 0.979976676021881
  stderr: 0.005780892660533696
- name: density_ratio_z.maxwell.ratio_1.bin_52
  value: 1.575787362159289
  stderr: 0.024139261286265444
- name: gamma_z.maxwell.ratio_1.bin_53
  value: 0.9787097365972791
  stderr: 0.005322796642475054
- name: density_ratio_z.maxwell.ratio_1.bin_53
  value: 1.6578178429560837
  stderr: 0.0299790167225626
- name: gamma_z.maxwell.ratio_1.bin_54
  value: 0.9776115738900975
  stderr: 0.004208533733300294
- name: density_ratio_z.maxwell.ratio_1.bin_54
  value: 1.7286486763976112
  stderr: 0.032451253780423586
- name: gamma_z.maxwell.ratio_1.bin_55
  value: 0.9779709729012173
  stderr: 0.005033304895382246
- name: density_ratio_z.maxwell.ratio_1.bin_55
  value: 1.806668156341359
  stderr: 0.034232699611809476
- name: gamma_z.maxwell.ratio_1.bin_56
  value: 0.9832757442624966
  stderr: 0.0052595722848296335
- name: density_ratio_z.maxwell.ratio_1.bin_56
  value: 1.8686941072841552
  stderr: 0.03492384755824509
- name: gamma_z.maxwell.ratio_1.bin_57
  value: 0.9828206351165145
  stderr: 0.0061396665307448224
- name: density_ratio_z.maxwell.ratio_1.bin_57
  value: 1.953791788319202
  stderr: 0.041110974108433423
- name: gamma_z.maxwell.ratio_1.bin_58
  value: 0.9762456389782226
  stderr: 0.007456395180595038
- name: density_ratio_z.maxwell.ratio_1.bin_58
  value: 2.0513064188753183
  stderr: 0.040031522862527556
- name: gamma_z.maxwell.ratio_1.bin_59
  value: 0.9779144667166354
  stderr: 0.00611063145383736
- name: density_ratio_z.maxwell.ratio_1.bin_59
  value: 2.140831128286155
  stderr: 0.04294517104381943
- name: gamma_z.maxwell.ratio_1.bin_60
  value: 0.9727042910051266
  stderr: 0.005001431790134527
- name: density_ratio_z.maxwell.ratio_1.bin_60
  value: 2.237449427711885
  stderr: 0.04286742912211591
- name: gamma_z.maxwell.ratio_1.bin_61
  value: 0.9784142586075886
  stderr: 0.006788302879613949
- name: density_ratio_z.maxwell.ratio_1.bin_61
  value: 2.3460719945664477
  stderr: 0.04158029962695517
- name: gamma_z.maxwell.ratio_1.bin_62
  value: 0.9699532876194901
  stderr: 0.005511510069963047
- name: density_ratio_z.maxwell.ratio_1.bin_62
  value: 2.4388955464794932
  stderr: 0.04645819614314545
- name: gamma_z.maxwell.ratio_1.bin_63
  value: 0.9649040954090797
  stderr: 0.007469863554464702
- name: density_ratio_z.maxwell.ratio_1.bin_63
  value: 2.4644766001825054
  stderr: 0.04834200685248637
- name: gamma_z.maxwell.ratio_5.bin_0
  value: 0.3851971902486557
  stderr: 0.003158801651316948
- name: density_ratio_z.maxwell.ratio_5.bin_0
  value: 3.767203327124742
  stderr: 0.04036780604865578
- name: gamma_z.maxwell.ratio_5.bin_1
  value: 0.4330970952513479
  stderr: 0.0028920507778221315
- name: density_ratio_z.maxwell.ratio_5.bin_1
  value: 3.3148434092811088
  stderr: 0.03222135895070717
- name: gamma_z.maxwell.ratio_5.bin_2
  value: 0.4982797088021628
  stderr: 0.0027802895026852897
- name: density_ratio_z.maxwell.ratio_5.bin_2
  value: 2.8159707382043355
  stderr: 0.029553558885943087
- name: gamma_z.maxwell.ratio_5.bin_3
  value: 0.5510827687605183
  stderr: 0.002761291449165977
- name: density_ratio_z.maxwell.ratio_5.bin_3
  value: 2.5276005160930364
  stderr: 0.025695497486727024
- name: gamma_z.maxwell.ratio_5.bin_4
  value: 0.5975859283503954
  stderr: 0.003162415493769107
- name: density_ratio_z.maxwell.ratio_5.bin_4
  value: 2.286498361979288
  stderr: 0.01872271513591874
- name: gamma_z.maxwell.ratio_5.bin_5
  value: 0.6391756202916312
  stderr: 0.003849496433114516
- name: density_ratio_z.maxwell.ratio_5.bin_5
  value: 2.125493603464231
  stderr: 0.01533075035036891
- name: gamma_z.maxwell.ratio_5.bin_6
  value: 0.6727532347030052
  stderr: 0.004392085780831698
- name: density_ratio_z.maxwell.ratio_5.bin_6
  value: 1.9770829449540694
  stderr: 0.015713559085620627
- name: gamma_z.maxwell.ratio_5.bin_7
  value: 0.698619851724616
  stderr: 0.005959465203127621
- name: density_ratio_z.maxwell.ratio_5.bin_7
  value: 1.8636538427407665
  stderr: 0.019520507377095774
- name: gamma_z.maxwell.ratio_5.bin_8
  value: 0.7267246817969505
  stderr: 0.0064599268360716715
- name: density_ratio_z.maxwell.ratio_5.bin_8
  value: 1.7364563897367313
  stderr: 0.016523871381254353
- name: gamma_z.maxwell.ratio_5.bin_9
  value: 0.7596623235570492
  stderr: 0.006132331184573623
- name: density_ratio_z.maxwell.ratio_5.bin_9
  value: 1.6325702537338513
  stderr: 0.014043444891477267
- name: gamma_z.maxwell.ratio_5.bin_10
  value: 0.7770251240096974
  stderr: 0.005493607120881794
- name: density_ratio_z.maxwell.ratio_5.bin_10
  value: 1.524600132425871
  stderr: 0.012233497325624303
- name: gamma_z.maxwell.ratio_5.bin_11
  value: 0.7952883906005349
  stderr: 0.006459109353828086
- name: density_ratio_z.maxwell.ratio_5.bin_11
  value: 1.4401331759385496
  stderr: 0.013895641260132128
- name: gamma_z.maxwell.ratio_5.bin_12
  value: 0.809570573639171
  stderr: 0.006462828744566678
- name: density_ratio_z.maxwell.ratio_5.bin_12
  value: 1.3658984610160072
  stderr: 0.013204372061295891
- name: gamma_z.maxwell.ratio_5.bin_13
  value: 0.8232075789235097
  stderr: 0.004829190684941279
- name: density_ratio_z.maxwell.ratio_5.bin_13
  value: 1.294939248133183
  stderr: 0.012421766750937917
- name: gamma_z.maxwell.ratio_5.bin_14
  value: 0.8447240364837015
  stderr: 0.004505168987420696
- name: density_ratio_z.maxwell.ratio_5.bin_14
  value: 1.2191717977369767
  stderr: 0.00920365738445635
- name: gamma_z.maxwell.ratio_5.bin_15
  value: 0.8548380429588216
  stderr: 0.0065892614422915635
- name: density_ratio_z.maxwell.ratio_5.bin_15
  value: 1.15292129640886
  stderr: 0.010233924390416881
- name: gamma_z.maxwell.ratio_5.bin_16
  value: 0.8605893200948264
  stderr: 0.002948666539036467
- name: density_ratio_z.maxwell.ratio_5.bin_16
  value: 1.1006485436015638
  stderr: 0.009685522250906561
- name: gamma_z.maxwell.ratio_5.bin_17
  value: 0.867280488156002
  stderr: 0.003683886578978789
- name: density_ratio_z.maxwell.ratio_5.bin_17
  value: 1.0443260184807293
  stderr: 0.008820129618210612
- name: gamma_z.maxwell.ratio_5.bin_18
  value: 0.8834163850373176
  stderr: 0.003573302963202667
- name: density_ratio_z.maxwell.ratio_5.bin_18
  value: 0.9899815800493297
  stderr: 0.007619862857375905
- name: gamma_z.maxwell.ratio_5.bin_19
  value: 0.8815641378413893
  stderr: 0.004757476975976979
- name: density_ratio_z.maxwell.ratio_5.bin_19
  value: 0.9388856909004236
  stderr: 0.007808274336458826
- name: gamma_z.maxwell.ratio_5.bin_20
  value: 0.8876702464042743
  stderr: 0.004138370018529714
- name: density_ratio_z.maxwell.ratio_5.bin_20
  value: 0.8999098759221998
  stderr: 0.007521152725365459
- name: gamma_z.maxwell.ratio_5.bin_21
  value: 0.8886528082178639
  stderr: 0.00468137098095328
- name: density_ratio_z.maxwell.ratio_5.bin_21
  value: 0.853221992054317
  stderr: 0.007628797805943586
- name: gamma_z.maxwell.ratio_5.bin_22
  value: 0.8947063968077954
  stderr: 0.004830899047019459
- name: density_ratio_z.maxwell.ratio_5.bin_22
  value: 0.8138074545341007
  stderr: 0.006999583578087088
- name: gamma_z.maxwell.ratio_5.bin_23
  value: 0.8893214343884306
  stderr: 0.004964058001134602
- name: density_ratio_z.maxwell.ratio_5.bin_23
  value: 0.7837447556196584
  stderr: 0.006812712998163814
- name: gamma_z.maxwell.ratio_5.bin_24
  value: 0.8822963228027658
  stderr: 0.002426187562556415
- name: density_ratio_z.maxwell.ratio_5.bin_24
  value: 0.7583724749548366
  stderr: 0.005881728123990193
- name: gamma_z.maxwell.ratio_5.bin_25
  value: 0.8820510535698769
  stderr: 0.003168353225113276
- name: density_ratio_z.maxwell.ratio_5.bin_25
  value: 0.7318860248466583
  stderr: 0.004995606831441384
- name: gamma_z.maxwell.ratio_5.bin_26
  value: 0.8703445952458368
  stderr: 0.003203703941691745
- name: density_ratio_z.maxwell.ratio_5.bin_26
  value: 0.7115188811355853
  stderr: 0.005268929600347394
- name: gamma_z.maxwell.ratio_5.bin_27
  value: 0.8695891355217279
  stderr: 0.0026981230168978683
- name: density_ratio_z.maxwell.ratio_5.bin_27
  value: 0.6934505358888373
  stderr: 0.005250195335509167
- name: gamma_z.maxwell.ratio_5.bin_28
  value: 0.8584039965735322
  stderr: 0.0035960217812010067
- name: density_ratio_z.maxwell.ratio_5.bin_28
  value: 0.6811843912317457
  stderr: 0.004205864375559454
- name: gamma_z.maxwell.ratio_5.bin_29
  value: 0.8590448741337412
  stderr: 0.0028427967267139072
- name: density_ratio_z.maxwell.ratio_5.bin_29
  value: 0.6713043810438541
  stderr: 0.0035981947039007826
- name: gamma_z.maxwell.ratio_5.bin_30
  value: 0.8546309729805973
  stderr: 0.004175498253037349
- name: density_ratio_z.maxwell.ratio_5.bin_30
  value: 0.6619822524937288
  stderr: 0.003536398533586768
- name: gamma_z.maxwell.ratio_5.bin_31
  value: 0.8578179257394576
  stderr: 0.002274721415095566
- name: density_ratio_z.maxwell.ratio_5.bin_31
  value: 0.653133708612959
  stderr: 0.0035912588557334203
- name: gamma_z.maxwell.ratio_5.bin_32
  value: 0.8595492829561752
  stderr: 0.0035457697754153316
- name: density_ratio_z.maxwell.ratio_5.bin_32
  value: 0.6574597159924321
  stderr: 0.004108278329642137
- name: gamma_z.maxwell.ratio_5.bin_33
  value: 0.8550735833438624
  stderr: 0.003247578952598636
- name: density_ratio_z.maxwell.ratio_5.bin_33
  value: 0.6658116501594763
  stderr: 0.00425167331156712
- name: gamma_z.maxwell.ratio_5.bin_34
  value: 0.8573539111330295
  stderr: 0.0036516397012314426
- name: density_ratio_z.maxwell.ratio_5.bin_34
  value: 0.6723128543329863
  stderr: 0.0034866823194212885
- name: gamma_z.maxwell.ratio_5.bin_35
  value: 0.86382693045231
  stderr: 0.003855223752963703
- name: density_ratio_z.maxwell.ratio_5.bin_35
  value: 0.677382882113296
  stderr: 0.0035506357081987482
- name: gamma_z.maxwell.ratio_5.bin_36
  value: 0.8774099972519498
  stderr: 0.0030805242978245773
- name: density_ratio_z.maxwell.ratio_5.bin_36
  value: 0.6862141399506299
  stderr: 0.005157671115989543
- name: gamma_z.maxwell.ratio_5.bin_37
  value: 0.8749170254132999
  stderr: 0.0037838937767740257
- name: density_ratio_z.maxwell.ratio_5.bin_37
  value: 0.7132371303200028
  stderr: 0.007147111021996542
- name: gamma_z.maxwell.ratio_5.bin_38
  value: 0.8718013492772808
  stderr: 0.002921513949037273
- name: density_ratio_z.maxwell.ratio_5.bin_38
  value: 0.7338459219993133
  stderr: 0.005301971896561994
- name: gamma_z.maxwell.ratio_5.bin_39
  value: 0.8807435631939607
  stderr: 0.003491494491015297
- name: density_ratio_z.maxwell.ratio_5.bin_39
  value: 0.75619553777464
  stderr: 0.005593309636748792
- name: gamma_z.maxwell.ratio_5.bin_40
  value: 0.8852644222920318
  stderr: 0.003718385596342023
- name: density_ratio_z.maxwell.ratio_5.bin_40
  value: 0.7809651479144332
  stderr: 0.006591555730133988
- name: gamma_z.maxwell.ratio_5.bin_41
  value: 0.8859534449806216
  stderr: 0.00472892702467347
- name: density_ratio_z.maxwell.ratio_5.bin_41
  value: 0.8101295783469248
  stderr: 0.0076583783948048455
- name: gamma_z.maxwell.ratio_5.bin_42
  value: 0.8887207494668397
  stderr: 0.004946369331935018
- name: density_ratio_z.maxwell.ratio_5.bin_42
  value: 0.8525945075849959
  stderr: 0.008260847915183113
- name: gamma_z.maxwell.ratio_5.bin_43
  value: 0.8886538995132607
  stderr: 0.003149429844447791
- name: density_ratio_z.maxwell.ratio_5.bin_43
  value: 0.8900355760503281
  stderr: 0.00746020182875551
- name: gamma_z.maxwell.ratio_5.bin_44
  value: 0.8864350176744666
  stderr: 0.004204807733602961
- name: density_ratio_z.maxwell.ratio_5.bin_44
  value: 0.9343364577086267
  stderr: 0.009469287459042543
- name: gamma_z.maxwell.ratio_5.bin_45
  value: 0.8836487320211787
  stderr: 0.003351432521796219
- name: density_ratio_z.maxwell.ratio_5.bin_45
  value: 0.9723801378477638
  stderr: 0.00836506185885171
- name: gamma_z.maxwell.ratio_5.bin_46
  value: 0.8727236112243256
  stderr: 0.0057730585420419575
- name: density_ratio_z.maxwell.ratio_5.bin_46
  value: 1.034190386193003
  stderr: 0.009652700466501723
- name: gamma_z.maxwell.ratio_5.bin_47
  value: 0.8658519041657408
  stderr: 0.003706279469631865
- name: density_ratio_z.maxwell.ratio_5.bin_47
  value: 1.0845424333306315
  stderr: 0.010582970611318817
- name: gamma_z.maxwell.ratio_5.bin_48
  value: 0.8525832306069466
  stderr: 0.0046562558388125955
- name: density_ratio_z.maxwell.ratio_5.bin_48
  value: 1.147854313780114
  stderr: 0.009994198402572102
- name: gamma_z.maxwell.ratio_5.bin_49
  value: 0.8432058158191165
  stderr: 0.004417546015936015
- name: density_ratio_z.maxwell.ratio_5.bin_49
  value: 1.2126837474290144
  stderr: 0.01056956275396406
- name: gamma_z.maxwell.ratio_5.bin_50
  value: 0.831363845020288
  stderr: 0.00513927684342091
- name: density_ratio_z.maxwell.ratio_5.bin_50
  value: 1.276198943718098
  stderr: 0.008855492351320056
- name: gamma_z.maxwell.ratio_5.bin_51
  value: 0.8179328608040448
  stderr: 0.006107726677704674
- name: density_ratio_z.maxwell.ratio_5.bin_51
  value: 1.3495383650396615
  stderr: 0.01189075126930727
- name: gamma_z.maxwell.ratio_5.bin_52
  value: 0.7943350835037721
  stderr: 0.004436699444570966
- name: density_ratio_z.maxwell.ratio_5.bin_52
  value: 1.4192238005807845
  stderr: 0.012129158491766052
- name: gamma_z.maxwell.ratio_5.bin_53
  value: 0.776127128066541
  stderr: 0.003181365579941985
- name: density_ratio_z.maxwell.ratio_5.bin_53
  value: 1.5190854520571457
  stderr: 0.011321807918797007
- name: gamma_z.maxwell.ratio_5.bin_54
  value: 0.7590287689591885
  stderr: 0.0043980045025010335
- name: density_ratio_z.maxwell.ratio_5.bin_54
  value: 1.6058549606708767
  stderr: 0.013559532306280183
- name: gamma_z.maxwell.ratio_5.bin_55
  value: 0.7329915126600586
  stderr: 0.003513278329082011
- name: density_ratio_z.maxwell.ratio_5.bin_55
  value: 1.7034411981655495
  stderr: 0.016855234827683693
- name: gamma_z.maxwell.ratio_5.bin_56
  value: 0.696432497717881
  stderr: 0.005416558031422306
- name: density_ratio_z.maxwell.ratio_5.bin_56
  value: 1.83898051502297
  stderr: 0.016552587970573084
- name: gamma_z.maxwell.ratio_5.bin_57
  value: 0.6646551912551538
  stderr: 0.005488532883465163
- name: density_ratio_z.maxwell.ratio_5.bin_57
  value: 1.9743793496789408
  stderr: 0.023344805107569498
- name: gamma_z.maxwell.ratio_5.bin_58
  value: 0.6343016360790353
  stderr: 0.005159930495624095
- name: density_ratio_z.maxwell.ratio_5.bin_58
  value: 2.1303114945373545
  stderr: 0.026337830381185354
- name: gamma_z.maxwell.ratio_5.bin_59
  value: 0.5966235133904857
  stderr: 0.003728958141790745
- name: density_ratio_z.maxwell.ratio_5.bin_59
  value: 2.295918129110082
  stderr: 0.02718457748924999
- name: gamma_z.maxwell.ratio_5.bin_60
  value: 0.5493497679074474
  stderr: 0.005625227674036471
- name: density_ratio_z.maxwell.ratio_5.bin_60
  value: 2.5190872309999652
  stderr: 0.03257943132160023
- name: gamma_z.maxwell.ratio_5.bin_61
  value: 0.4955348185309574
  stderr: 0.003056614565106765
- name: density_ratio_z.maxwell.ratio_5.bin_61
  value: 2.8405840614085127
  stderr: 0.03336014031181472
- name: gamma_z.maxwell.ratio_5.bin_62
  value: 0.4296765372508998
  stderr: 0.004561659501984737
- name: density_ratio_z.maxwell.ratio_5.bin_62
  value: 3.336521987435751
  stderr: 0.03471656723981021
- name: gamma_z.maxwell.ratio_5.bin_63
  value: 0.3829432961471724
  stderr: 0.0032915745138247
- name: density_ratio_z.maxwell.ratio_5.bin_63
  value: 3.74106756859853
  stderr: 0.04897658905967599
- name: gamma_z.maxwell.ratio_25.bin_0
  value: 0.15514449559194882
  stderr: 0.0024047505006594234
- name: density_ratio_z.maxwell.ratio_25.bin_0
  value: 5.092334616730836
  stderr: 0.06320623680528902
- name: gamma_z.maxwell.ratio_25.bin_1
  value: 0.211037781374307
  stderr: 0.0018347648637632161
- name: density_ratio_z.maxwell.ratio_25.bin_1
  value: 3.7104029709938753
  stderr: 0.05132659571446709
- name: gamma_z.maxwell.ratio_25.bin_2
  value: 0.28927722021550334
  stderr: 0.003085344749663968
- name: density_ratio_z.maxwell.ratio_25.bin_2
  value: 2.7584750817090917
  stderr: 0.031967548572919856
- name: gamma_z.maxwell.ratio_25.bin_3
  value: 0.348118388932356
  stderr: 0.0030632069001690805
- name: density_ratio_z.maxwell.ratio_25.bin_3
  value: 2.332776732683731
  stderr: 0.0280496238222815
- name: gamma_z.maxwell.ratio_25.bin_4
  value: 0.40461124977766005
  stderr: 0.003236505492675957
- name: density_ratio_z.maxwell.ratio_25.bin_4
  value: 2.067448680351906
  stderr: 0.01880361854678125
- name: gamma_z.maxwell.ratio_25.bin_5
  value: 0.4543316578434965
  stderr: 0.0041518496157185985
- name: density_ratio_z.maxwell.ratio_25.bin_5
  value: 1.870993401428184
  stderr: 0.015294490534947195
- name: gamma_z.maxwell.ratio_25.bin_6
  value: 0.5013176266761271
  stderr: 0.004074153131377542
- name: density_ratio_z.maxwell.ratio_25.bin_6
  value: 1.7156807114122379
  stderr: 0.016550801961644154
- name: gamma_z.maxwell.ratio_25.bin_7
  value: 0.5375612364135021
  stderr: 0.003534315939687433
- name: density_ratio_z.maxwell.ratio_25.bin_7
  value: 1.5839337776753868
  stderr: 0.01741752603159971
- name: gamma_z.maxwell.ratio_25.bin_8
  value: 0.5703081665303771
  stderr: 0.0047671519868334525
- name: density_ratio_z.maxwell.ratio_25.bin_8
  value: 1.4783810301309945
  stderr: 0.012940048821646557
- name: gamma_z.maxwell.ratio_25.bin_9
  value: 0.611422747584827
  stderr: 0.0043259247542143196
- name: density_ratio_z.maxwell.ratio_25.bin_9
  value: 1.3640952600381209
  stderr: 0.01389261550727954
- name: gamma_z.maxwell.ratio_25.bin_10
  value: 0.6409985739161677
  stderr: 0.0038019419618018895
- name: density_ratio_z.maxwell.ratio_25.bin_10
  value: 1.2853241282626091
  stderr: 0.009874394079688828
- name: gamma_z.maxwell.ratio_25.bin_11
  value: 0.6779583180426405
  stderr: 0.004604364147384662
- name: density_ratio_z.maxwell.ratio_25.bin_11
  value: 1.2175781421038476
  stderr: 0.010767595423484138
- name: gamma_z.maxwell.ratio_25.bin_12
  value: 0.6972715228176751
  stderr: 0.005496155225563152
- name: density_ratio_z.maxwell.ratio_25.bin_12
  value: 1.1564722786268153
  stderr: 0.010380300929825767
- name: gamma_z.maxwell.ratio_25.bin_13
  value: 0.7179271211933469
  stderr: 0.005061075417272418
- name: density_ratio_z.maxwell.ratio_25.bin_13
  value: 1.0868898956295938
  stderr: 0.007072202513409702
- name: gamma_z.maxwell.ratio_25.bin_14
  value: 0.7423841724187774
  stderr: 0.004238212343492606
- name: density_ratio_z.maxwell.ratio_25.bin_14
  value: 1.031160817991181
  stderr: 0.007814793166407855
- name: gamma_z.maxwell.ratio_25.bin_15
  value: 0.7570576197279927
  stderr: 0.0038753306894931104
- name: density_ratio_z.maxwell.ratio_25.bin_15
  value: 0.9893652658683533
  stderr: 0.00647577851793603
- name: gamma_z.maxwell.ratio_25.bin_16
  value: 0.7782777696837575
  stderr: 0.004838655703405086
- name: density_ratio_z.maxwell.ratio_25.bin_16
  value: 0.946903326487148
  stderr: 0.007597901704433634
- name: gamma_z.maxwell.ratio_25.bin_17
  value: 0.7833027678208564
  stderr: 0.0037742201742329896
- name: density_ratio_z.maxwell.ratio_25.bin_17
  value: 0.9170316589124745
  stderr: 0.007425726664070971
- name: gamma_z.maxwell.ratio_25.bin_18
  value: 0.809043348341129
  stderr: 0.004660702220724753
- name: density_ratio_z.maxwell.ratio_25.bin_18
  value: 0.8733696236848334
  stderr: 0.006587594822221395
- name: gamma_z.maxwell.ratio_25.bin_19
  value: 0.8131094748524056
  stderr: 0.0037862803595960855
- name: density_ratio_z.maxwell.ratio_25.bin_19
  value: 0.8437035481493377
  stderr: 0.006789033400656319
- name: gamma_z.maxwell.ratio_25.bin_20
  value: 0.8195899107569409
  stderr: 0.00324139847128573
- name: density_ratio_z.maxwell.ratio_25.bin_20
  value: 0.8084553226373111
  stderr: 0.006003359696794904
- name: gamma_z.maxwell.ratio_25.bin_21
  value: 0.8251016229685438
  stderr: 0.004726118406166198
- name: density_ratio_z.maxwell.ratio_25.bin_21
  value: 0.7856263049584666
  stderr: 0.0055793221116580685
- name: gamma_z.maxwell.ratio_25.bin_22
  value: 0.8233304592220366
  stderr: 0.005028130505962524
- name: density_ratio_z.maxwell.ratio_25.bin_22
  value: 0.7581247263042277
  stderr: 0.005038678482722062
- name: gamma_z.maxwell.ratio_25.bin_23
  value: 0.8246590630541587
  stderr: 0.004457482166000295
- name: density_ratio_z.maxwell.ratio_25.bin_23
  value: 0.736153494180666
  stderr: 0.006986700631477897
- name: gamma_z.maxwell.ratio_25.bin_24
  value: 0.8340820804327083
  stderr: 0.0048840177218683264
- name: density_ratio_z.maxwell.ratio_25.bin_24
  value: 0.7109039901694837
  stderr: 0.005210435883210448
- name: gamma_z.maxwell.ratio_25.bin_25
  value: 0.8349818464647909
  stderr: 0.0039513509924209945
- name: density_ratio_z.maxwell.ratio_25.bin_25
  value: 0.6954331063569485
  stderr: 0.005149737423728023
- name: gamma_z.maxwell.ratio_25.bin_26
  value: 0.8335553886588869
  stderr: 0.005311173633632732
- name: density_ratio_z.maxwell.ratio_25.bin_26
  value: 0.6846486595241688
  stderr: 0.003766182086422289
- name: gamma_z.maxwell.ratio_25.bin_27
  value: 0.8284956911943825
  stderr: 0.004435965780009749
- name: density_ratio_z.maxwell.ratio_25.bin_27
  value: 0.6758442385923639
  stderr: 0.005563884127146345
- name: gamma_z.maxwell.ratio_25.bin_28
  value: 0.8280215535224961
  stderr: 0.004025927227459055
- name: density_ratio_z.maxwell.ratio_25.bin_28
  value: 0.6651157062527034
  stderr: 0.004866926932836771
- name: gamma_z.maxwell.ratio_25.bin_29
  value: 0.8335640959980534
  stderr: 0.004578946901892487
- name: density_ratio_z.maxwell.ratio_25.bin_29
  value: 0.6605241495719257
  stderr: 0.00371639267881118
- name: gamma_z.maxwell.ratio_25.bin_30
  value: 0.8312259672807858
  stderr: 0.003726224811428992
- name: density_ratio_z.maxwell.ratio_25.bin_30
  value: 0.6614510293788374
  stderr: 0.0037359452872592577
- name: gamma_z.maxwell.ratio_25.bin_31
  value: 0.8246749688654684
  stderr: 0.0033842184213268693
- name: density_ratio_z.maxwell.ratio_25.bin_31
  value: 0.6597995463758608
  stderr: 0.003635117812129908
- name: gamma_z.maxwell.ratio_25.bin_32
  value: 0.8274144888274982
  stderr: 0.003919547079834797
- name: density_ratio_z.maxwell.ratio_25.bin_32
  value: 0.6602382985215633
  stderr: 0.003650701152358361
- name: gamma_z.maxwell.ratio_25.bin_33
  value: 0.8299582515058641
  stderr: 0.00446545791848252
- name: density_ratio_z.maxwell.ratio_25.bin_33
  value: 0.6661606072712745
  stderr: 0.0035879548162577966
- name: gamma_z.maxwell.ratio_25.bin_34
  value: 0.8316827784995822
  stderr: 0.004471454698665326
- name: density_ratio_z.maxwell.ratio_25.bin_34
  value: 0.6694391960757434
  stderr: 0.004940665231893644
- name: gamma_z.maxwell.ratio_25.bin_35
  value: 0.8260939492144146
  stderr: 0.003120572124056539
- name: density_ratio_z.maxwell.ratio_25.bin_35
  value: 0.6708995758078278
  stderr: 0.004116416613420324
- name: gamma_z.maxwell.ratio_25.bin_36
  value: 0.8342140034186122
  stderr: 0.004523337835199385
- name: density_ratio_z.maxwell.ratio_25.bin_36
  value: 0.6833152492984111
  stderr: 0.004061468635886293
- name: gamma_z.maxwell.ratio_25.bin_37
  value: 0.834859850487723
  stderr: 0.00364475084318321
- name: density_ratio_z.maxwell.ratio_25.bin_37
  value: 0.693260512488733
  stderr: 0.0047108458939302995
- name: gamma_z.maxwell.ratio_25.bin_38
  value: 0.8298865090135351
  stderr: 0.003309733787185783
- name: density_ratio_z.maxwell.ratio_25.bin_38
  value: 0.7088540307537669
  stderr: 0.0037022643426945175
- name: gamma_z.maxwell.ratio_25.bin_39
  value: 0.8271793084193325
  stderr: 0.004223769301643776
- name: density_ratio_z.maxwell.ratio_25.bin_39
  value: 0.7251228093467871
  stderr: 0.005660248220972028
- name: gamma_z.maxwell.ratio_25.bin_40
  value: 0.8288780807928064
  stderr: 0.004945535688184656
- name: density_ratio_z.maxwell.ratio_25.bin_40
  value: 0.736446640949818
  stderr: 0.004620681251862179
- name: gamma_z.maxwell.ratio_25.bin_41
  value: 0.8286944372222208
  stderr: 0.004028423745826294
- name: density_ratio_z.maxwell.ratio_25.bin_41
  value: 0.7536738011666909
  stderr: 0.00440639457646969
- name: gamma_z.maxwell.ratio_25.bin_42
  value: 0.8275446487549678
  stderr: 0.00451350574809139
- name: density_ratio_z.maxwell.ratio_25.bin_42
  value: 0.7792194837198476
  stderr: 0.005351999111632502
- name: gamma_z.maxwell.ratio_25.bin_43
  value: 0.8093789049369369
  stderr: 0.005919637139300754
- name: density_ratio_z.maxwell.ratio_25.bin_43
  value: 0.806891567568821
  stderr: 0.0057322076852147855
- name: gamma_z.maxwell.ratio_25.bin_44
  value: 0.8086524006526119
  stderr: 0.0027311430999142293
- name: density_ratio_z.maxwell.ratio_25.bin_44
  value: 0.8345570575722226
  stderr: 0.005691474047855515
- name: gamma_z.maxwell.ratio_25.bin_45
  value: 0.8097969200809433
  stderr: 0.0038172401384687174
- name: density_ratio_z.maxwell.ratio_25.bin_45
  value: 0.8684863103550421
  stderr: 0.006078412066978158
- name: gamma_z.maxwell.ratio_25.bin_46
  value: 0.7911649371671564
  stderr: 0.004913576758220121
- name: density_ratio_z.maxwell.ratio_25.bin_46
  value: 0.9010843962490556
  stderr: 0.0069023048908603045
- name: gamma_z.maxwell.ratio_25.bin_47
  value: 0.7776476330003925
  stderr: 0.004706088211890003
- name: density_ratio_z.maxwell.ratio_25.bin_47
  value: 0.9336650315346882
  stderr: 0.008026295996445668
- name: gamma_z.maxwell.ratio_25.bin_48
  value: 0.7618420193918637
  stderr: 0.004963234070131506
- name: density_ratio_z.maxwell.ratio_25.bin_48
  value: 0.9862790697674418
  stderr: 0.008153471197709736
- name: gamma_z.maxwell.ratio_25.bin_49
  value: 0.7376712308710244
  stderr: 0.0037760616215921283
- name: density_ratio_z.maxwell.ratio_25.bin_49
  value: 1.0343866752937738
  stderr: 0.01098978174145125
- name: gamma_z.maxwell.ratio_25.bin_50
  value: 0.7138243902729726
  stderr: 0.00399728289526116
- name: density_ratio_z.maxwell.ratio_25.bin_50
  value: 1.0896740031615835
  stderr: 0.01229634114457796
- name: gamma_z.maxwell.ratio_25.bin_51
  value: 0.6996425215138723
  stderr: 0.0031955429023513863
- name: density_ratio_z.maxwell.ratio_25.bin_51
  value: 1.1399744497996631
  stderr: 0.01248954658502592
- name: gamma_z.maxwell.ratio_25.bin_52
  value: 0.6734972150972766
  stderr: 0.004916857524168283
- name: density_ratio_z.maxwell.ratio_25.bin_52
  value: 1.2180391039302176
  stderr: 0.014478559468892324
- name: gamma_z.maxwell.ratio_25.bin_53
  value: 0.6470294255156631
  stderr: 0.0039718793953775885
- name: density_ratio_z.maxwell.ratio_25.bin_53
  value: 1.2943010703172797
  stderr: 0.01316808168470281
- name: gamma_z.maxwell.ratio_25.bin_54
  value: 0.6060208096621872
  stderr: 0.005819324632558463
- name: density_ratio_z.maxwell.ratio_25.bin_54
  value: 1.379489961263761
  stderr: 0.01568131315909431
- name: gamma_z.maxwell.ratio_25.bin_55
  value: 0.5662982117024092
  stderr: 0.004599869519995557
- name: density_ratio_z.maxwell.ratio_25.bin_55
  value: 1.4901444388074845
  stderr: 0.016313059592864925
- name: gamma_z.maxwell.ratio_25.bin_56
  value: 0.5388154036349023
  stderr: 0.00442206241267995
- name: density_ratio_z.maxwell.ratio_25.bin_56
  value: 1.6050910992938714
  stderr: 0.02578978648829765
- name: gamma_z.maxwell.ratio_25.bin_57
  value: 0.49113350960465835
  stderr: 0.005235723134821037
- name: density_ratio_z.maxwell.ratio_25.bin_57
  value: 1.734610157760127
  stderr: 0.02234190052881813
- name: gamma_z.maxwell.ratio_25.bin_58
  value: 0.45262545018273187
  stderr: 0.0044350000002456825
- name: density_ratio_z.maxwell.ratio_25.bin_58
  value: 1.909015198834062
  stderr: 0.02226353888675588
- name: gamma_z.maxwell.ratio_25.bin_59
  value: 0.40705436325203026
  stderr: 0.003527038730871197
- name: density_ratio_z.maxwell.ratio_25.bin_59
  value: 2.089494313683845
  stderr: 0.02696026145308084
- name: gamma_z.maxwell.ratio_25.bin_60
  value: 0.3459297110943079
  stderr: 0.004157609934111581
- name: density_ratio_z.maxwell.ratio_25.bin_60
  value: 2.3781107755136768
  stderr: 0.023240851677624758
- name: gamma_z.maxwell.ratio_25.bin_61
  value: 0.2905475793463477
  stderr: 0.0026656083727155475
- name: density_ratio_z.maxwell.ratio_25.bin_61
  value: 2.816217323707712
  stderr: 0.029179683331265326
- name: gamma_z.maxwell.ratio_25.bin_62
  value: 0.21170588563988657
  stderr: 0.0013481057303833916
- name: density_ratio_z.maxwell.ratio_25.bin_62
  value: 3.768214215752754
  stderr: 0.03310653868262364
- name: gamma_z.maxwell.ratio_25.bin_63
  value: 0.15710247948180642
  stderr: 0.0021075083240004394
- name: density_ratio_z.maxwell.ratio_25.bin_63
  value: 5.179483576321799
  stderr: 0.04820670126179731
