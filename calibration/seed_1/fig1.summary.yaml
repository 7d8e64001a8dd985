target: fig1
quality: paper
seed: 11697065251008716186
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 16
scene: paper/scenes/fig1.yaml
overrides:
- seed=11697065251008716186
geometry:
  bins: 32.0
  energy_ratios:
  - 1.0
  - 5.0
  - 25.0
  lx: 48.0
  lz: 32.0
statistics:
- name: bulk_gamma.gaussian.ratio_1
  value: 0.9055087787749764
  stderr: 0.0011259117059611225
  headline: true
- name: centre_gamma.gaussian.ratio_1
  value: 0.8992546790881997
  stderr: 0.002159961471451765
  headline: true
- name: pooled_central_gamma.gaussian.ratio_1
  value: 0.9074330445860693
  stderr: 0.001181046408886709
- name: stationarity_z.bulk_gamma.gaussian.ratio_1
  value: 0.5239436912617965
  stderr: 1.0
- name: stationarity_z.centre_gamma.gaussian.ratio_1
  value: 2.8045152024881705
  stderr: 1.0
- name: stationarity_z.wall_gamma.gaussian.ratio_1
  value: -0.683583367743544
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.gaussian.ratio_1
  value: -1.0688761454970865
  stderr: 1.0
- name: emission_energy_over_heating.a.gaussian.ratio_1
  value: 2.0016991028559814
  stderr: 0.002999238664939888
- name: wall_power.a.gaussian.ratio_1
  value: 2.206996559455056
  stderr: 0.005167239089314106
- name: emission_energy_over_heating.b.gaussian.ratio_1
  value: 1.9991535042818884
  stderr: 0.005824804057131216
- name: wall_power.b.gaussian.ratio_1
  value: 0.8024812703606584
  stderr: 0.004812064697502127
- name: emission_energy_over_heating_exact.gaussian.ratio_1
  value: 2.0
  stderr: 0.0
- name: wall_gamma.gaussian.ratio_1
  value: 0.9380277046410059
  stderr: 0.004660727490631861
  headline: true
- name: bulk_dome.gaussian.ratio_1
  value: -0.010387432202082159
  stderr: 0.0014758419639886076
- name: wall_to_bulk_change.gaussian.ratio_1
  value: -0.03251892586602956
  stderr: 0.004172586469943634
- name: bulk_dome_over_wall_change.gaussian.ratio_1
  value: 0.319427285048589
  stderr: 0.06226105577466547
- name: wall_nearer_heating_ratio_than_bulk.gaussian.ratio_1
  value: 0.03251892586602956
  stderr: 0.004172586469943634
- name: wall_density_ratio.gaussian.ratio_1
  value: 1.3346594451222988
  stderr: 0.007434016117165406
- name: centre_density_ratio.gaussian.ratio_1
  value: 0.8697731366691771
  stderr: 0.0046717746465114885
  headline: true
- name: bulk_gamma.gaussian.ratio_5
  value: 0.8172545933897899
  stderr: 0.0017008029619849836
  headline: true
- name: centre_gamma.gaussian.ratio_5
  value: 0.8323487198111482
  stderr: 0.0027851671142032084
  headline: true
- name: pooled_central_gamma.gaussian.ratio_5
  value: 0.8180583580315566
  stderr: 0.001744360752790265
- name: stationarity_z.bulk_gamma.gaussian.ratio_5
  value: 0.2206506046349806
  stderr: 1.0
- name: stationarity_z.centre_gamma.gaussian.ratio_5
  value: -0.2953819469006389
  stderr: 1.0
- name: stationarity_z.wall_gamma.gaussian.ratio_5
  value: 1.7467719107310233
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.gaussian.ratio_5
  value: 0.1827287689639801
  stderr: 1.0
- name: emission_energy_over_heating.a.gaussian.ratio_5
  value: 2.0001334743654344
  stderr: 0.002006815427620085
- name: wall_power.a.gaussian.ratio_5
  value: -0.12110277322258785
  stderr: 0.013383903213131815
- name: emission_energy_over_heating.b.gaussian.ratio_5
  value: 1.9964185500995693
  stderr: 0.0028783871267768213
- name: wall_power.b.gaussian.ratio_5
  value: 9.487712612236074
  stderr: 0.04098918898689149
- name: emission_energy_over_heating_exact.gaussian.ratio_5
  value: 2.0
  stderr: 0.0
- name: wall_gamma.gaussian.ratio_5
  value: 0.337613141238656
  stderr: 0.0009656844457294725
  headline: true
- name: bulk_dome.gaussian.ratio_5
  value: 0.0255318731792884
  stderr: 0.0017642086553473642
- name: wall_to_bulk_change.gaussian.ratio_5
  value: 0.4796414521511339
  stderr: 0.0022396588002473053
- name: bulk_dome_over_wall_change.gaussian.ratio_5
  value: 0.05323116478940892
  stderr: 0.0036048676612493603
- name: wall_nearer_heating_ratio_than_bulk.gaussian.ratio_5
  value: 0.47964145215113396
  stderr: 0.0022396588002473353
- name: wall_density_ratio.gaussian.ratio_5
  value: 2.205789194037598
  stderr: 0.011259073136332615
- name: centre_density_ratio.gaussian.ratio_5
  value: 0.8133908883041958
  stderr: 0.005334177984176325
  headline: true
- name: bulk_gamma.gaussian.ratio_25
  value: 0.7586857517680925
  stderr: 0.0013270789045156685
  headline: true
- name: centre_gamma.gaussian.ratio_25
  value: 0.785426489086491
  stderr: 0.0023340596554231896
  headline: true
- name: pooled_central_gamma.gaussian.ratio_25
  value: 0.7582153457846539
  stderr: 0.0013111084192752426
- name: stationarity_z.bulk_gamma.gaussian.ratio_25
  value: -0.3760982181819494
  stderr: 1.0
- name: stationarity_z.centre_gamma.gaussian.ratio_25
  value: -0.8144775535103974
  stderr: 1.0
- name: stationarity_z.wall_gamma.gaussian.ratio_25
  value: 0.799842559575298
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.gaussian.ratio_25
  value: 0.33563028288940416
  stderr: 1.0
- name: emission_energy_over_heating.a.gaussian.ratio_25
  value: 2.000564408749858
  stderr: 0.0021968990836272115
- name: wall_power.a.gaussian.ratio_25
  value: -40.14921738936779
  stderr: 0.16697996032300746
- name: emission_energy_over_heating.b.gaussian.ratio_25
  value: 1.9928816160872584
  stderr: 0.004762251563703328
- name: wall_power.b.gaussian.ratio_25
  value: 111.02692242474676
  stderr: 0.41505682733310734
- name: emission_energy_over_heating_exact.gaussian.ratio_25
  value: 2.0
  stderr: 0.0
- name: wall_gamma.gaussian.ratio_25
  value: 0.13665223057565004
  stderr: 0.00047626463706375093
  headline: true
- name: bulk_dome.gaussian.ratio_25
  value: 0.04531068924692272
  stderr: 0.001696099836525802
- name: wall_to_bulk_change.gaussian.ratio_25
  value: 0.6220335211924425
  stderr: 0.00126451912843718
- name: bulk_dome_over_wall_change.gaussian.ratio_25
  value: 0.07284284158844337
  stderr: 0.002722928196090349
- name: wall_nearer_heating_ratio_than_bulk.gaussian.ratio_25
  value: 0.6220335211924424
  stderr: 0.0012645191284371756
- name: wall_density_ratio.gaussian.ratio_25
  value: 3.4086535086487455
  stderr: 0.014583802031155977
- name: centre_density_ratio.gaussian.ratio_25
  value: 0.7498021140067497
  stderr: 0.0027205719514555144
  headline: true
- name: bulk_gamma_spread.gaussian.ratio_5_minus_ratio_1
  value: -0.08825418538518648
  stderr: 0.002039707794052172
- name: bulk_gamma_spread.gaussian.ratio_25_minus_ratio_5
  value: -0.0585688416216974
  stderr: 0.0021572828127780093
- name: gamma_z.gaussian.ratio_1.bin_0
  value: 0.9317729547932446
  stderr: 0.006134224652822204
- name: density_ratio_z.gaussian.ratio_1.bin_0
  value: 1.337646345577191
  stderr: 0.01579979933713833
- name: gamma_z.gaussian.ratio_1.bin_1
  value: 0.9305648022957945
  stderr: 0.0028262823904019393
- name: density_ratio_z.gaussian.ratio_1.bin_1
  value: 1.2845909445623227
  stderr: 0.010725234360010275
- name: gamma_z.gaussian.ratio_1.bin_2
  value: 0.9312036219475086
  stderr: 0.0032057094803326675
- name: density_ratio_z.gaussian.ratio_1.bin_2
  value: 1.223827719715721
  stderr: 0.009314827640621057
- name: gamma_z.gaussian.ratio_1.bin_3
  value: 0.9356925157264077
  stderr: 0.0037078258147550825
- name: density_ratio_z.gaussian.ratio_1.bin_3
  value: 1.1572462050298928
  stderr: 0.008631591305958166
- name: gamma_z.gaussian.ratio_1.bin_4
  value: 0.9290781213685817
  stderr: 0.003979426105301235
- name: density_ratio_z.gaussian.ratio_1.bin_4
  value: 1.1135683822840505
  stderr: 0.009799955077888339
- name: gamma_z.gaussian.ratio_1.bin_5
  value: 0.9256311168361223
  stderr: 0.0031779346894519637
- name: density_ratio_z.gaussian.ratio_1.bin_5
  value: 1.0676160623977902
  stderr: 0.0063281314969024435
- name: gamma_z.gaussian.ratio_1.bin_6
  value: 0.9233403026936398
  stderr: 0.0028157355668374465
- name: density_ratio_z.gaussian.ratio_1.bin_6
  value: 1.030224462566825
  stderr: 0.006819410142985219
- name: gamma_z.gaussian.ratio_1.bin_7
  value: 0.9302443295600151
  stderr: 0.002725317578780155
- name: density_ratio_z.gaussian.ratio_1.bin_7
  value: 0.9941789184097419
  stderr: 0.005203835513635267
- name: gamma_z.gaussian.ratio_1.bin_8
  value: 0.9227569136812351
  stderr: 0.004467539630544753
- name: density_ratio_z.gaussian.ratio_1.bin_8
  value: 0.96258034902688
  stderr: 0.005445085977393693
- name: gamma_z.gaussian.ratio_1.bin_9
  value: 0.9096311102670693
  stderr: 0.003247465287790428
- name: density_ratio_z.gaussian.ratio_1.bin_9
  value: 0.9414893762926552
  stderr: 0.005381831228086594
- name: gamma_z.gaussian.ratio_1.bin_10
  value: 0.9107876703093014
  stderr: 0.0021379282245997675
- name: density_ratio_z.gaussian.ratio_1.bin_10
  value: 0.9195078599067332
  stderr: 0.005125939473594669
- name: gamma_z.gaussian.ratio_1.bin_11
  value: 0.9081955538286675
  stderr: 0.0032172375764665615
- name: density_ratio_z.gaussian.ratio_1.bin_11
  value: 0.8976691880059298
  stderr: 0.004722703760575362
- name: gamma_z.gaussian.ratio_1.bin_12
  value: 0.9073171824022861
  stderr: 0.002863379744483065
- name: density_ratio_z.gaussian.ratio_1.bin_12
  value: 0.8829246765183836
  stderr: 0.0036304915548161947
- name: gamma_z.gaussian.ratio_1.bin_13
  value: 0.9037449841302155
  stderr: 0.00318975027950475
- name: density_ratio_z.gaussian.ratio_1.bin_13
  value: 0.8788701622958573
  stderr: 0.003771932797105609
- name: gamma_z.gaussian.ratio_1.bin_14
  value: 0.9014601897703338
  stderr: 0.003080397691857877
- name: density_ratio_z.gaussian.ratio_1.bin_14
  value: 0.870475990249251
  stderr: 0.002670118166110353
- name: gamma_z.gaussian.ratio_1.bin_15
  value: 0.9001076891281385
  stderr: 0.003492346404723786
- name: density_ratio_z.gaussian.ratio_1.bin_15
  value: 0.8693082794300045
  stderr: 0.005335704528281894
- name: gamma_z.gaussian.ratio_1.bin_16
  value: 0.896399222990731
  stderr: 0.003595573224735511
- name: density_ratio_z.gaussian.ratio_1.bin_16
  value: 0.8702398588753296
  stderr: 0.00504419127173921
- name: gamma_z.gaussian.ratio_1.bin_17
  value: 0.8990516144635949
  stderr: 0.0026287162320978523
- name: density_ratio_z.gaussian.ratio_1.bin_17
  value: 0.8718978767278677
  stderr: 0.005872961213221013
- name: gamma_z.gaussian.ratio_1.bin_18
  value: 0.9007639953129866
  stderr: 0.0030218736787853136
- name: density_ratio_z.gaussian.ratio_1.bin_18
  value: 0.8808623790278786
  stderr: 0.0046282942471778665
- name: gamma_z.gaussian.ratio_1.bin_19
  value: 0.8936756231931945
  stderr: 0.003253769719477406
- name: density_ratio_z.gaussian.ratio_1.bin_19
  value: 0.8960671152782932
  stderr: 0.0059116697420330665
- name: gamma_z.gaussian.ratio_1.bin_20
  value: 0.9042862531393605
  stderr: 0.0025428434502704467
- name: density_ratio_z.gaussian.ratio_1.bin_20
  value: 0.9023454254475213
  stderr: 0.006075413900852654
- name: gamma_z.gaussian.ratio_1.bin_21
  value: 0.9079553022257223
  stderr: 0.00320326340646565
- name: density_ratio_z.gaussian.ratio_1.bin_21
  value: 0.9268096185061866
  stderr: 0.004400144981696413
- name: gamma_z.gaussian.ratio_1.bin_22
  value: 0.9095045637200786
  stderr: 0.0030087043458762474
- name: density_ratio_z.gaussian.ratio_1.bin_22
  value: 0.9502241284428328
  stderr: 0.0050568347064013945
- name: gamma_z.gaussian.ratio_1.bin_23
  value: 0.912502591836704
  stderr: 0.00249920219080546
- name: density_ratio_z.gaussian.ratio_1.bin_23
  value: 0.9767178942172435
  stderr: 0.004505451210270356
- name: gamma_z.gaussian.ratio_1.bin_24
  value: 0.9214062375391299
  stderr: 0.0038520511634248067
- name: density_ratio_z.gaussian.ratio_1.bin_24
  value: 1.0078227158658144
  stderr: 0.004205413207965043
- name: gamma_z.gaussian.ratio_1.bin_25
  value: 0.9258696334654272
  stderr: 0.0039811313441689795
- name: density_ratio_z.gaussian.ratio_1.bin_25
  value: 1.0381979717893208
  stderr: 0.005913894927042162
- name: gamma_z.gaussian.ratio_1.bin_26
  value: 0.9284156513618106
  stderr: 0.004220000094941528
- name: density_ratio_z.gaussian.ratio_1.bin_26
  value: 1.0774035250799145
  stderr: 0.005153058316816814
- name: gamma_z.gaussian.ratio_1.bin_27
  value: 0.9289262113172901
  stderr: 0.002752978778281659
- name: density_ratio_z.gaussian.ratio_1.bin_27
  value: 1.1217344996971668
  stderr: 0.00528938096489649
- name: gamma_z.gaussian.ratio_1.bin_28
  value: 0.9295014255364059
  stderr: 0.003803384765483413
- name: density_ratio_z.gaussian.ratio_1.bin_28
  value: 1.1807515326126576
  stderr: 0.009152420583473753
- name: gamma_z.gaussian.ratio_1.bin_29
  value: 0.9246118365533523
  stderr: 0.002554856731111468
- name: density_ratio_z.gaussian.ratio_1.bin_29
  value: 1.2397919180242567
  stderr: 0.0108809625825138
- name: gamma_z.gaussian.ratio_1.bin_30
  value: 0.9237651358994547
  stderr: 0.0028526402934951765
- name: density_ratio_z.gaussian.ratio_1.bin_30
  value: 1.301236627461544
  stderr: 0.012408604752268014
- name: gamma_z.gaussian.ratio_1.bin_31
  value: 0.9439782089045586
  stderr: 0.005618445515774731
- name: density_ratio_z.gaussian.ratio_1.bin_31
  value: 1.3316769884069652
  stderr: 0.014082151673802262
- name: gamma_z.gaussian.ratio_5.bin_0
  value: 0.33692425973222273
  stderr: 0.0017319587678293956
- name: density_ratio_z.gaussian.ratio_5.bin_0
  value: 2.2180937345831704
  stderr: 0.02050303974661407
- name: gamma_z.gaussian.ratio_5.bin_1
  value: 0.45788772485312007
  stderr: 0.002529187291799514
- name: density_ratio_z.gaussian.ratio_5.bin_1
  value: 1.631921596877141
  stderr: 0.014716234833123176
- name: gamma_z.gaussian.ratio_5.bin_2
  value: 0.5633926920955017
  stderr: 0.0027526302235250924
- name: density_ratio_z.gaussian.ratio_5.bin_2
  value: 1.3371424935268805
  stderr: 0.012303039539285738
- name: gamma_z.gaussian.ratio_5.bin_3
  value: 0.6319680663518349
  stderr: 0.002941549456043569
- name: density_ratio_z.gaussian.ratio_5.bin_3
  value: 1.1947191608804104
  stderr: 0.009132625785802902
- name: gamma_z.gaussian.ratio_5.bin_4
  value: 0.6843977003964292
  stderr: 0.0023867047796283557
- name: density_ratio_z.gaussian.ratio_5.bin_4
  value: 1.090872079266395
  stderr: 0.0077313844672915735
- name: gamma_z.gaussian.ratio_5.bin_5
  value: 0.7168005055946943
  stderr: 0.0028378522547042543
- name: density_ratio_z.gaussian.ratio_5.bin_5
  value: 1.0337085844493927
  stderr: 0.008555058111062885
- name: gamma_z.gaussian.ratio_5.bin_6
  value: 0.7457219381630097
  stderr: 0.003618635040667174
- name: density_ratio_z.gaussian.ratio_5.bin_6
  value: 0.9787299434266243
  stderr: 0.006954217434038061
- name: gamma_z.gaussian.ratio_5.bin_7
  value: 0.7670258356294898
  stderr: 0.0031816197725345286
- name: density_ratio_z.gaussian.ratio_5.bin_7
  value: 0.9420020408030398
  stderr: 0.007266597379421805
- name: gamma_z.gaussian.ratio_5.bin_8
  value: 0.7858294849886078
  stderr: 0.0034118382591648883
- name: density_ratio_z.gaussian.ratio_5.bin_8
  value: 0.9090668885376855
  stderr: 0.006396489944165756
- name: gamma_z.gaussian.ratio_5.bin_9
  value: 0.7989647240754653
  stderr: 0.003410090590622799
- name: density_ratio_z.gaussian.ratio_5.bin_9
  value: 0.8827996130493043
  stderr: 0.00485401738864687
- name: gamma_z.gaussian.ratio_5.bin_10
  value: 0.8174446026895371
  stderr: 0.003267222261153573
- name: density_ratio_z.gaussian.ratio_5.bin_10
  value: 0.8575549520772754
  stderr: 0.004729358697002384
- name: gamma_z.gaussian.ratio_5.bin_11
  value: 0.8184857213004616
  stderr: 0.003014497659133614
- name: density_ratio_z.gaussian.ratio_5.bin_11
  value: 0.8492250029344739
  stderr: 0.003449750415811965
- name: gamma_z.gaussian.ratio_5.bin_12
  value: 0.8228863418322693
  stderr: 0.00335086494525885
- name: density_ratio_z.gaussian.ratio_5.bin_12
  value: 0.8314774941785776
  stderr: 0.004360110752330349
- name: gamma_z.gaussian.ratio_5.bin_13
  value: 0.8331061279786877
  stderr: 0.003807847257521967
- name: density_ratio_z.gaussian.ratio_5.bin_13
  value: 0.821201989077373
  stderr: 0.004370522670439924
- name: gamma_z.gaussian.ratio_5.bin_14
  value: 0.8320567149333136
  stderr: 0.002996162549375745
- name: density_ratio_z.gaussian.ratio_5.bin_14
  value: 0.8209458245186968
  stderr: 0.005656788812284924
- name: gamma_z.gaussian.ratio_5.bin_15
  value: 0.8293565631717248
  stderr: 0.0035440818614466698
- name: density_ratio_z.gaussian.ratio_5.bin_15
  value: 0.8168407387876839
  stderr: 0.006172254313144364
- name: gamma_z.gaussian.ratio_5.bin_16
  value: 0.834005401814227
  stderr: 0.004107273649608123
- name: density_ratio_z.gaussian.ratio_5.bin_16
  value: 0.8099566639218891
  stderr: 0.005131310561925002
- name: gamma_z.gaussian.ratio_5.bin_17
  value: 0.8339761993253275
  stderr: 0.0037881296666293224
- name: density_ratio_z.gaussian.ratio_5.bin_17
  value: 0.813404711978952
  stderr: 0.004684493991157336
- name: gamma_z.gaussian.ratio_5.bin_18
  value: 0.8320051804580162
  stderr: 0.0021743956066739003
- name: density_ratio_z.gaussian.ratio_5.bin_18
  value: 0.8191702340414035
  stderr: 0.0038796869999775762
- name: gamma_z.gaussian.ratio_5.bin_19
  value: 0.8227717103219079
  stderr: 0.003127779752642779
- name: density_ratio_z.gaussian.ratio_5.bin_19
  value: 0.8310531267178499
  stderr: 0.00509907365740491
- name: gamma_z.gaussian.ratio_5.bin_20
  value: 0.8189142116550951
  stderr: 0.001817679615356548
- name: density_ratio_z.gaussian.ratio_5.bin_20
  value: 0.8469123110540755
  stderr: 0.0033732834736030924
- name: gamma_z.gaussian.ratio_5.bin_21
  value: 0.8072922520443876
  stderr: 0.002968380401166501
- name: density_ratio_z.gaussian.ratio_5.bin_21
  value: 0.8669562948030283
  stderr: 0.004647137812762781
- name: gamma_z.gaussian.ratio_5.bin_22
  value: 0.798463068878073
  stderr: 0.003170630805701839
- name: density_ratio_z.gaussian.ratio_5.bin_22
  value: 0.8874205113564531
  stderr: 0.004108733835104754
- name: gamma_z.gaussian.ratio_5.bin_23
  value: 0.7905151887695395
  stderr: 0.003990810340241495
- name: density_ratio_z.gaussian.ratio_5.bin_23
  value: 0.909244174591645
  stderr: 0.004686579282347465
- name: gamma_z.gaussian.ratio_5.bin_24
  value: 0.7743877057736706
  stderr: 0.002700515841856955
- name: density_ratio_z.gaussian.ratio_5.bin_24
  value: 0.9406521728247014
  stderr: 0.004783315622533684
- name: gamma_z.gaussian.ratio_5.bin_25
  value: 0.7528375638695987
  stderr: 0.002944919315795231
- name: density_ratio_z.gaussian.ratio_5.bin_25
  value: 0.9847849046762623
  stderr: 0.0059387390051553355
- name: gamma_z.gaussian.ratio_5.bin_26
  value: 0.7225548162220141
  stderr: 0.0027966313465127048
- name: density_ratio_z.gaussian.ratio_5.bin_26
  value: 1.036330929755443
  stderr: 0.007176898488547802
- name: gamma_z.gaussian.ratio_5.bin_27
  value: 0.680797252849792
  stderr: 0.003359768769271519
- name: density_ratio_z.gaussian.ratio_5.bin_27
  value: 1.1082045221565968
  stderr: 0.005547527988211389
- name: gamma_z.gaussian.ratio_5.bin_28
  value: 0.6331660974361134
  stderr: 0.0027175612186776258
- name: density_ratio_z.gaussian.ratio_5.bin_28
  value: 1.2014406954812156
  stderr: 0.007891084628030107
- name: gamma_z.gaussian.ratio_5.bin_29
  value: 0.5674057004933045
  stderr: 0.0024881645015348702
- name: density_ratio_z.gaussian.ratio_5.bin_29
  value: 1.3400343736482736
  stderr: 0.006833536679848016
- name: gamma_z.gaussian.ratio_5.bin_30
  value: 0.45993515870758606
  stderr: 0.0022948843435724306
- name: density_ratio_z.gaussian.ratio_5.bin_30
  value: 1.628017293798993
  stderr: 0.009942394193708452
- name: gamma_z.gaussian.ratio_5.bin_31
  value: 0.3383719268998307
  stderr: 0.0019751190545163866
- name: density_ratio_z.gaussian.ratio_5.bin_31
  value: 2.1936028574176913
  stderr: 0.018958699628332847
- name: gamma_z.gaussian.ratio_25.bin_0
  value: 0.1360161682917589
  stderr: 0.0008306817817119529
- name: density_ratio_z.gaussian.ratio_25.bin_0
  value: 3.4041317283798334
  stderr: 0.0293353099542161
- name: gamma_z.gaussian.ratio_25.bin_1
  value: 0.2653868681059945
  stderr: 0.0017725002580752383
- name: density_ratio_z.gaussian.ratio_25.bin_1
  value: 1.7766819962947025
  stderr: 0.012033822639376641
- name: gamma_z.gaussian.ratio_25.bin_2
  value: 0.38875043095472145
  stderr: 0.0015543189364781546
- name: density_ratio_z.gaussian.ratio_25.bin_2
  value: 1.3190389034753238
  stderr: 0.007619151847064624
- name: gamma_z.gaussian.ratio_25.bin_3
  value: 0.47345463284715045
  stderr: 0.0021648381434140854
- name: density_ratio_z.gaussian.ratio_25.bin_3
  value: 1.1425289332256636
  stderr: 0.007789579948859116
- name: gamma_z.gaussian.ratio_25.bin_4
  value: 0.5406991548448301
  stderr: 0.0015707461061113025
- name: density_ratio_z.gaussian.ratio_25.bin_4
  value: 1.029973357007559
  stderr: 0.007380508194243676
- name: gamma_z.gaussian.ratio_25.bin_5
  value: 0.5926467029041131
  stderr: 0.0025243816943839926
- name: density_ratio_z.gaussian.ratio_25.bin_5
  value: 0.9653118967978545
  stderr: 0.0035986316949960786
- name: gamma_z.gaussian.ratio_25.bin_6
  value: 0.6387774819178001
  stderr: 0.0023454303537586265
- name: density_ratio_z.gaussian.ratio_25.bin_6
  value: 0.9062952462607777
  stderr: 0.0040729960787058185
- name: gamma_z.gaussian.ratio_25.bin_7
  value: 0.67516780280881
  stderr: 0.0031634632725760455
- name: density_ratio_z.gaussian.ratio_25.bin_7
  value: 0.868508509384582
  stderr: 0.004023735141445302
- name: gamma_z.gaussian.ratio_25.bin_8
  value: 0.7022287632660554
  stderr: 0.0027604642528112956
- name: density_ratio_z.gaussian.ratio_25.bin_8
  value: 0.8363667732153102
  stderr: 0.004005228973974068
- name: gamma_z.gaussian.ratio_25.bin_9
  value: 0.7261127879475381
  stderr: 0.002240514750463531
- name: density_ratio_z.gaussian.ratio_25.bin_9
  value: 0.8073632323331309
  stderr: 0.0038637374185359
- name: gamma_z.gaussian.ratio_25.bin_10
  value: 0.7488118676983656
  stderr: 0.0024274768707962897
- name: density_ratio_z.gaussian.ratio_25.bin_10
  value: 0.7845832105863164
  stderr: 0.003198290367930851
- name: gamma_z.gaussian.ratio_25.bin_11
  value: 0.7606617611606842
  stderr: 0.002497401423810146
- name: density_ratio_z.gaussian.ratio_25.bin_11
  value: 0.7739120555657653
  stderr: 0.004023455206840388
- name: gamma_z.gaussian.ratio_25.bin_12
  value: 0.7724963915122189
  stderr: 0.002870230250829745
- name: density_ratio_z.gaussian.ratio_25.bin_12
  value: 0.760266163845005
  stderr: 0.004172556918850752
- name: gamma_z.gaussian.ratio_25.bin_13
  value: 0.7751956693829846
  stderr: 0.003288174391636755
- name: density_ratio_z.gaussian.ratio_25.bin_13
  value: 0.7558489417247166
  stderr: 0.0046219580661293206
- name: gamma_z.gaussian.ratio_25.bin_14
  value: 0.7858163100795844
  stderr: 0.003003873879053755
- name: density_ratio_z.gaussian.ratio_25.bin_14
  value: 0.7471559967735
  stderr: 0.0035397280915602128
- name: gamma_z.gaussian.ratio_25.bin_15
  value: 0.7838404827160423
  stderr: 0.003562430514885418
- name: density_ratio_z.gaussian.ratio_25.bin_15
  value: 0.7499217968458304
  stderr: 0.003093450256519405
- name: gamma_z.gaussian.ratio_25.bin_16
  value: 0.7852630430173902
  stderr: 0.0034536839444927756
- name: density_ratio_z.gaussian.ratio_25.bin_16
  value: 0.7496824049578724
  stderr: 0.0032747826245232785
- name: gamma_z.gaussian.ratio_25.bin_17
  value: 0.7867861205329476
  stderr: 0.0028256196607096408
- name: density_ratio_z.gaussian.ratio_25.bin_17
  value: 0.7453923694320241
  stderr: 0.00333616230672768
- name: gamma_z.gaussian.ratio_25.bin_18
  value: 0.782895930979689
  stderr: 0.0030460612868968987
- name: density_ratio_z.gaussian.ratio_25.bin_18
  value: 0.7501833234138869
  stderr: 0.0031275380718038415
- name: gamma_z.gaussian.ratio_25.bin_19
  value: 0.7784348229115725
  stderr: 0.0038582806439831
- name: density_ratio_z.gaussian.ratio_25.bin_19
  value: 0.7580791789406727
  stderr: 0.004208713839242305
- name: gamma_z.gaussian.ratio_25.bin_20
  value: 0.7633259238174592
  stderr: 0.0038121456090826193
- name: density_ratio_z.gaussian.ratio_25.bin_20
  value: 0.7763171355466337
  stderr: 0.005245535630977574
- name: gamma_z.gaussian.ratio_25.bin_21
  value: 0.7504229186359296
  stderr: 0.003728830857678208
- name: density_ratio_z.gaussian.ratio_25.bin_21
  value: 0.789018302577292
  stderr: 0.004888954159820069
- name: gamma_z.gaussian.ratio_25.bin_22
  value: 0.7266237750679827
  stderr: 0.003028954109797902
- name: density_ratio_z.gaussian.ratio_25.bin_22
  value: 0.8118004483676824
  stderr: 0.0057118440939273145
- name: gamma_z.gaussian.ratio_25.bin_23
  value: 0.7100554595630327
  stderr: 0.0028495113173773318
- name: density_ratio_z.gaussian.ratio_25.bin_23
  value: 0.8332964825078039
  stderr: 0.0064281417370915285
- name: gamma_z.gaussian.ratio_25.bin_24
  value: 0.682276111057069
  stderr: 0.0030581286535040883
- name: density_ratio_z.gaussian.ratio_25.bin_24
  value: 0.8595585858826396
  stderr: 0.005017814573509828
- name: gamma_z.gaussian.ratio_25.bin_25
  value: 0.6419950235713318
  stderr: 0.00287293626266352
- name: density_ratio_z.gaussian.ratio_25.bin_25
  value: 0.9089444169510309
  stderr: 0.00622808114603965
- name: gamma_z.gaussian.ratio_25.bin_26
  value: 0.5969027052631016
  stderr: 0.0026684274138335062
- name: density_ratio_z.gaussian.ratio_25.bin_26
  value: 0.9629476938277367
  stderr: 0.006794590932580041
- name: gamma_z.gaussian.ratio_25.bin_27
  value: 0.5459151048046015
  stderr: 0.0024118372786253992
- name: density_ratio_z.gaussian.ratio_25.bin_27
  value: 1.0291462577870085
  stderr: 0.004129465310841899
- name: gamma_z.gaussian.ratio_25.bin_28
  value: 0.4794803396499507
  stderr: 0.001986219778979388
- name: density_ratio_z.gaussian.ratio_25.bin_28
  value: 1.1356280028073218
  stderr: 0.005676326465739199
- name: gamma_z.gaussian.ratio_25.bin_29
  value: 0.3948783850153013
  stderr: 0.0016737927429846962
- name: density_ratio_z.gaussian.ratio_25.bin_29
  value: 1.3189831655754587
  stderr: 0.005058967075317547
- name: gamma_z.gaussian.ratio_25.bin_30
  value: 0.2674905481824893
  stderr: 0.0009399847306736582
- name: density_ratio_z.gaussian.ratio_25.bin_30
  value: 1.7926704353770375
  stderr: 0.006937698588674633
- name: gamma_z.gaussian.ratio_25.bin_31
  value: 0.13728253704609042
  stderr: 0.0006710549536875396
- name: density_ratio_z.gaussian.ratio_25.bin_31
  value: 3.413191116958866
  stderr: 0.02090497042891584
- name: bulk_gamma.maxwell.ratio_1
  value: 0.9208336412024589
  stderr: 0.0019632001744365117
  headline: true
- name: centre_gamma.maxwell.ratio_1
  value: 0.9085890178618413
  stderr: 0.002852192956296095
  headline: true
- name: pooled_central_gamma.maxwell.ratio_1
  value: 0.9235668228580203
  stderr: 0.00204541955054311
- name: stationarity_z.bulk_gamma.maxwell.ratio_1
  value: -0.692687961271141
  stderr: 1.0
- name: stationarity_z.centre_gamma.maxwell.ratio_1
  value: -0.4674750695898201
  stderr: 1.0
- name: stationarity_z.wall_gamma.maxwell.ratio_1
  value: -0.7156629989327208
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.maxwell.ratio_1
  value: -0.7549948296498085
  stderr: 1.0
- name: emission_energy_over_heating.a.maxwell.ratio_1
  value: 3.001054730109968
  stderr: 0.0038231184156243096
- name: wall_power.a.maxwell.ratio_1
  value: 3.9155793002467303
  stderr: 0.010821415048300718
- name: emission_energy_over_heating.b.maxwell.ratio_1
  value: 3.002796271135538
  stderr: 0.0069873872116114994
- name: wall_power.b.maxwell.ratio_1
  value: 1.3746321914290263
  stderr: 0.006226878908689759
- name: emission_energy_over_heating_exact.maxwell.ratio_1
  value: 3.0
  stderr: 0.0
- name: wall_gamma.maxwell.ratio_1
  value: 0.9918792518878317
  stderr: 0.002804243089445941
  headline: true
- name: bulk_dome.maxwell.ratio_1
  value: -0.020509604023062566
  stderr: 0.002332922219039925
- name: wall_to_bulk_change.maxwell.ratio_1
  value: -0.07104561068537274
  stderr: 0.0032125895348738866
- name: bulk_dome_over_wall_change.maxwell.ratio_1
  value: 0.28868221168356
  stderr: 0.032978805315934785
- name: wall_nearer_heating_ratio_than_bulk.maxwell.ratio_1
  value: 0.07104561068537274
  stderr: 0.0032125895348738866
- name: wall_density_ratio.maxwell.ratio_1
  value: 1.3163155736986816
  stderr: 0.007974947748800205
- name: centre_density_ratio.maxwell.ratio_1
  value: 0.8660099467634641
  stderr: 0.00509459677461082
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_1
  value: 0.015324862427482544
  stderr: 0.0022631465031075285
  headline: true
- name: bulk_gamma.maxwell.ratio_5
  value: 0.8208223406752971
  stderr: 0.0013406721754965541
  headline: true
- name: centre_gamma.maxwell.ratio_5
  value: 0.8366786785769517
  stderr: 0.0014916036492570051
  headline: true
- name: pooled_central_gamma.maxwell.ratio_5
  value: 0.8219004418346584
  stderr: 0.0013428605928581183
- name: stationarity_z.bulk_gamma.maxwell.ratio_5
  value: 0.11985782503583134
  stderr: 1.0
- name: stationarity_z.centre_gamma.maxwell.ratio_5
  value: 0.9032382887132823
  stderr: 1.0
- name: stationarity_z.wall_gamma.maxwell.ratio_5
  value: 1.2131099944979313
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.maxwell.ratio_5
  value: -0.8444018840732527
  stderr: 1.0
- name: emission_energy_over_heating.a.maxwell.ratio_5
  value: 3.0071572763250636
  stderr: 0.003916439209531514
- name: wall_power.a.maxwell.ratio_5
  value: 0.5397380597805238
  stderr: 0.029770678327195283
- name: emission_energy_over_heating.b.maxwell.ratio_5
  value: 2.9856934866179072
  stderr: 0.008482644784336916
- name: wall_power.b.maxwell.ratio_5
  value: 15.812694017708983
  stderr: 0.09070020495704112
- name: emission_energy_over_heating_exact.maxwell.ratio_5
  value: 3.0
  stderr: 0.0
- name: wall_gamma.maxwell.ratio_5
  value: 0.38898848598323144
  stderr: 0.0016690182127730839
  headline: true
- name: bulk_dome.maxwell.ratio_5
  value: 0.026665083699034864
  stderr: 0.0020294348222019776
- name: wall_to_bulk_change.maxwell.ratio_5
  value: 0.4318338546920657
  stderr: 0.0018250489388237036
- name: bulk_dome_over_wall_change.maxwell.ratio_5
  value: 0.061748478979373536
  stderr: 0.004870544414828033
- name: wall_nearer_heating_ratio_than_bulk.maxwell.ratio_5
  value: 0.43183385469206564
  stderr: 0.0018250489388236867
- name: wall_density_ratio.maxwell.ratio_5
  value: 2.1736644629212956
  stderr: 0.009750271867558155
- name: centre_density_ratio.maxwell.ratio_5
  value: 0.8034434753874918
  stderr: 0.0034434979157087547
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_5
  value: 0.003567747285507239
  stderr: 0.0021656713965067637
  headline: true
- name: bulk_gamma.maxwell.ratio_25
  value: 0.7583933320090395
  stderr: 0.0017553672130956252
  headline: true
- name: centre_gamma.maxwell.ratio_25
  value: 0.7895815987645851
  stderr: 0.0023251197628728153
  headline: true
- name: pooled_central_gamma.maxwell.ratio_25
  value: 0.7578569717836545
  stderr: 0.0017689783693000528
- name: stationarity_z.bulk_gamma.maxwell.ratio_25
  value: -0.6737646310674122
  stderr: 1.0
- name: stationarity_z.centre_gamma.maxwell.ratio_25
  value: -1.0278358869534179
  stderr: 1.0
- name: stationarity_z.wall_gamma.maxwell.ratio_25
  value: 0.792638025235907
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.maxwell.ratio_25
  value: 0.6399567920810086
  stderr: 1.0
- name: emission_energy_over_heating.a.maxwell.ratio_25
  value: 3.004190413549805
  stderr: 0.0043198429149748085
- name: wall_power.a.maxwell.ratio_25
  value: -62.10099469915748
  stderr: 0.2525992261119346
- name: emission_energy_over_heating.b.maxwell.ratio_25
  value: 2.9962758953090636
  stderr: 0.003558724318911486
- name: wall_power.b.maxwell.ratio_25
  value: 188.9658352964659
  stderr: 0.639630303755731
- name: emission_energy_over_heating_exact.maxwell.ratio_25
  value: 3.0
  stderr: 0.0
- name: wall_gamma.maxwell.ratio_25
  value: 0.16064376139244183
  stderr: 0.00040935240611984834
  headline: true
- name: bulk_dome.maxwell.ratio_25
  value: 0.05024923313072416
  stderr: 0.001694043889560026
- name: wall_to_bulk_change.maxwell.ratio_25
  value: 0.5977495706165976
  stderr: 0.0018650064487754333
- name: bulk_dome_over_wall_change.maxwell.ratio_25
  value: 0.08406402212700961
  stderr: 0.002890999675736751
- name: wall_nearer_heating_ratio_than_bulk.maxwell.ratio_25
  value: 0.5977495706165976
  stderr: 0.0018650064487753658
- name: wall_density_ratio.maxwell.ratio_25
  value: 3.4644506752415647
  stderr: 0.014168605682221596
- name: centre_density_ratio.maxwell.ratio_25
  value: 0.729294891625281
  stderr: 0.003527670517557759
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_25
  value: -0.00029241975905303086
  stderr: 0.002200557309324529
  headline: true
- name: bulk_gamma_spread.maxwell.ratio_5_minus_ratio_1
  value: -0.10001130052716178
  stderr: 0.0023773003190716594
- name: bulk_gamma_spread.maxwell.ratio_25_minus_ratio_5
  value: -0.06242900866625767
  stderr: 0.0022087815498509048
- name: gamma_z.maxwell.ratio_1.bin_0
  value: 0.9988326452185751
  stderr: 0.003674265896222105
- name: density_ratio_z.maxwell.ratio_1.bin_0
  value: 1.3189622492342048
  stderr: 0.016693178566095833
- name: gamma_z.maxwell.ratio_1.bin_1
  value: 0.9939408302829503
  stderr: 0.004842544837017276
- name: density_ratio_z.maxwell.ratio_1.bin_1
  value: 1.297003462828581
  stderr: 0.015253820846599766
- name: gamma_z.maxwell.ratio_1.bin_2
  value: 0.9865274444584826
  stderr: 0.004315340607213224
- name: density_ratio_z.maxwell.ratio_1.bin_2
  value: 1.2423680746331267
  stderr: 0.011160789403744167
- name: gamma_z.maxwell.ratio_1.bin_3
  value: 0.977857878337183
  stderr: 0.004580870848677633
- name: density_ratio_z.maxwell.ratio_1.bin_3
  value: 1.1892691220680098
  stderr: 0.009818825209214215
- name: gamma_z.maxwell.ratio_1.bin_4
  value: 0.9714300453584334
  stderr: 0.003370699927538232
- name: density_ratio_z.maxwell.ratio_1.bin_4
  value: 1.1428712833188694
  stderr: 0.009469425520773608
- name: gamma_z.maxwell.ratio_1.bin_5
  value: 0.9640209250833629
  stderr: 0.0030397137585181366
- name: density_ratio_z.maxwell.ratio_1.bin_5
  value: 1.0946481935333072
  stderr: 0.009104696112463971
- name: gamma_z.maxwell.ratio_1.bin_6
  value: 0.9558924318436698
  stderr: 0.0029957848113243515
- name: density_ratio_z.maxwell.ratio_1.bin_6
  value: 1.0536423135237798
  stderr: 0.008057362785243887
- name: gamma_z.maxwell.ratio_1.bin_7
  value: 0.9410684421729462
  stderr: 0.0021076721887127708
- name: density_ratio_z.maxwell.ratio_1.bin_7
  value: 1.0261966926290227
  stderr: 0.008331206843623309
- name: gamma_z.maxwell.ratio_1.bin_8
  value: 0.9388189404731894
  stderr: 0.0024888507653100947
- name: density_ratio_z.maxwell.ratio_1.bin_8
  value: 0.9936728953949728
  stderr: 0.008413478439088377
- name: gamma_z.maxwell.ratio_1.bin_9
  value: 0.9339387559195039
  stderr: 0.003569783213053648
- name: density_ratio_z.maxwell.ratio_1.bin_9
  value: 0.9619523365866091
  stderr: 0.0062951250528008535
- name: gamma_z.maxwell.ratio_1.bin_10
  value: 0.9266672412802964
  stderr: 0.0035224550360037033
- name: density_ratio_z.maxwell.ratio_1.bin_10
  value: 0.938066944614067
  stderr: 0.006374815762361442
- name: gamma_z.maxwell.ratio_1.bin_11
  value: 0.9177137284971021
  stderr: 0.00408927650731125
- name: density_ratio_z.maxwell.ratio_1.bin_11
  value: 0.9201646572744173
  stderr: 0.005927936570061167
- name: gamma_z.maxwell.ratio_1.bin_12
  value: 0.9120415468223795
  stderr: 0.002732600979830303
- name: density_ratio_z.maxwell.ratio_1.bin_12
  value: 0.9059585522875145
  stderr: 0.004830653353336348
- name: gamma_z.maxwell.ratio_1.bin_13
  value: 0.9112183894511882
  stderr: 0.0024365314949023682
- name: density_ratio_z.maxwell.ratio_1.bin_13
  value: 0.8846896497747935
  stderr: 0.006097999602099407
- name: gamma_z.maxwell.ratio_1.bin_14
  value: 0.91338112986783
  stderr: 0.004424086365875355
- name: density_ratio_z.maxwell.ratio_1.bin_14
  value: 0.8660455376904582
  stderr: 0.00739916618464169
- name: gamma_z.maxwell.ratio_1.bin_15
  value: 0.9066596177309248
  stderr: 0.0038024893461916665
- name: density_ratio_z.maxwell.ratio_1.bin_15
  value: 0.8668460895874053
  stderr: 0.0064799080964200945
- name: gamma_z.maxwell.ratio_1.bin_16
  value: 0.905885955962513
  stderr: 0.0030018335010550514
- name: density_ratio_z.maxwell.ratio_1.bin_16
  value: 0.8651746158206575
  stderr: 0.0046020759167535044
- name: gamma_z.maxwell.ratio_1.bin_17
  value: 0.9084293678860972
  stderr: 0.0031854643366816264
- name: density_ratio_z.maxwell.ratio_1.bin_17
  value: 0.8713834986594781
  stderr: 0.005680606520645439
- name: gamma_z.maxwell.ratio_1.bin_18
  value: 0.9095821985832337
  stderr: 0.0032755932374789382
- name: density_ratio_z.maxwell.ratio_1.bin_18
  value: 0.8790486300445287
  stderr: 0.0050643642716013725
- name: gamma_z.maxwell.ratio_1.bin_19
  value: 0.9174325072232546
  stderr: 0.004209252172105092
- name: density_ratio_z.maxwell.ratio_1.bin_19
  value: 0.8890062300173628
  stderr: 0.0055984790713342275
- name: gamma_z.maxwell.ratio_1.bin_20
  value: 0.9228017999832526
  stderr: 0.004209023161828707
- name: density_ratio_z.maxwell.ratio_1.bin_20
  value: 0.9092296344451779
  stderr: 0.00606860554943134
- name: gamma_z.maxwell.ratio_1.bin_21
  value: 0.9312141416680559
  stderr: 0.004158440636919985
- name: density_ratio_z.maxwell.ratio_1.bin_21
  value: 0.9226495331902757
  stderr: 0.006421962736344046
- name: gamma_z.maxwell.ratio_1.bin_22
  value: 0.9374161291531783
  stderr: 0.004145086876668768
- name: density_ratio_z.maxwell.ratio_1.bin_22
  value: 0.951103797435117
  stderr: 0.005088002727781179
- name: gamma_z.maxwell.ratio_1.bin_23
  value: 0.9401368087373431
  stderr: 0.0033805940356573727
- name: density_ratio_z.maxwell.ratio_1.bin_23
  value: 0.9807293366413575
  stderr: 0.005680723789080026
- name: gamma_z.maxwell.ratio_1.bin_24
  value: 0.9477415489286327
  stderr: 0.003873246897312514
- name: density_ratio_z.maxwell.ratio_1.bin_24
  value: 1.010911786306571
  stderr: 0.005842772470485752
- name: gamma_z.maxwell.ratio_1.bin_25
  value: 0.951438262357119
  stderr: 0.0029784876596566762
- name: density_ratio_z.maxwell.ratio_1.bin_25
  value: 1.0442744658473964
  stderr: 0.007177110471559795
- name: gamma_z.maxwell.ratio_1.bin_26
  value: 0.9593356264786095
  stderr: 0.003963419988503678
- name: density_ratio_z.maxwell.ratio_1.bin_26
  value: 1.0889171130424942
  stderr: 0.007167363730008596
- name: gamma_z.maxwell.ratio_1.bin_27
  value: 0.9682374253301518
  stderr: 0.004888339446141521
- name: density_ratio_z.maxwell.ratio_1.bin_27
  value: 1.1348523320575388
  stderr: 0.008130039330016402
- name: gamma_z.maxwell.ratio_1.bin_28
  value: 0.9750067635402846
  stderr: 0.0034483889122984123
- name: density_ratio_z.maxwell.ratio_1.bin_28
  value: 1.1781899514422713
  stderr: 0.010542145257474942
- name: gamma_z.maxwell.ratio_1.bin_29
  value: 0.9777365754439207
  stderr: 0.0036037908444190333
- name: density_ratio_z.maxwell.ratio_1.bin_29
  value: 1.2301358316974011
  stderr: 0.01199988186734861
- name: gamma_z.maxwell.ratio_1.bin_30
  value: 0.9856363561178371
  stderr: 0.0030728503118210675
- name: density_ratio_z.maxwell.ratio_1.bin_30
  value: 1.280868803330184
  stderr: 0.011013654569728946
- name: gamma_z.maxwell.ratio_1.bin_31
  value: 0.9848312287331573
  stderr: 0.0037177439530376426
- name: density_ratio_z.maxwell.ratio_1.bin_31
  value: 1.313672322824356
  stderr: 0.010407576136409519
- name: gamma_z.maxwell.ratio_5.bin_0
  value: 0.38890861104440144
  stderr: 0.002361297406729827
- name: density_ratio_z.maxwell.ratio_5.bin_0
  value: 2.1736701397283125
  stderr: 0.014388860447675659
- name: gamma_z.maxwell.ratio_5.bin_1
  value: 0.4585053539286632
  stderr: 0.0019469239833649087
- name: density_ratio_z.maxwell.ratio_5.bin_1
  value: 1.7720165842979023
  stderr: 0.009534986783103133
- name: gamma_z.maxwell.ratio_5.bin_2
  value: 0.5520611850584431
  stderr: 0.002214450311734892
- name: density_ratio_z.maxwell.ratio_5.bin_2
  value: 1.4449339257674694
  stderr: 0.0089107458368256
- name: gamma_z.maxwell.ratio_5.bin_3
  value: 0.621247896845099
  stderr: 0.0021122641673064265
- name: density_ratio_z.maxwell.ratio_5.bin_3
  value: 1.271436232934677
  stderr: 0.0077258337899230554
- name: gamma_z.maxwell.ratio_5.bin_4
  value: 0.6748220086647222
  stderr: 0.0024163798432683624
- name: density_ratio_z.maxwell.ratio_5.bin_4
  value: 1.1606357705593704
  stderr: 0.0051741246720625605
- name: gamma_z.maxwell.ratio_5.bin_5
  value: 0.7167399095079909
  stderr: 0.003835806436268322
- name: density_ratio_z.maxwell.ratio_5.bin_5
  value: 1.074660368306488
  stderr: 0.005173285248535917
- name: gamma_z.maxwell.ratio_5.bin_6
  value: 0.7497079467891027
  stderr: 0.0033328274112076816
- name: density_ratio_z.maxwell.ratio_5.bin_6
  value: 1.0074672242732572
  stderr: 0.004681371346742424
- name: gamma_z.maxwell.ratio_5.bin_7
  value: 0.7729743733266063
  stderr: 0.0017821634788862898
- name: density_ratio_z.maxwell.ratio_5.bin_7
  value: 0.9571252978986455
  stderr: 0.005712147480492211
- name: gamma_z.maxwell.ratio_5.bin_8
  value: 0.7883778357957485
  stderr: 0.0029548540764006777
- name: density_ratio_z.maxwell.ratio_5.bin_8
  value: 0.9163372111325353
  stderr: 0.003392565539075817
- name: gamma_z.maxwell.ratio_5.bin_9
  value: 0.8013516437121093
  stderr: 0.003282112355546828
- name: density_ratio_z.maxwell.ratio_5.bin_9
  value: 0.8823559833675094
  stderr: 0.0029608233995017815
- name: gamma_z.maxwell.ratio_5.bin_10
  value: 0.8135506796994625
  stderr: 0.003515257329526857
- name: density_ratio_z.maxwell.ratio_5.bin_10
  value: 0.8585681367113572
  stderr: 0.004018399354822582
- name: gamma_z.maxwell.ratio_5.bin_11
  value: 0.8220746866632501
  stderr: 0.0029500017327286675
- name: density_ratio_z.maxwell.ratio_5.bin_11
  value: 0.8431675086017634
  stderr: 0.003692259178635223
- name: gamma_z.maxwell.ratio_5.bin_12
  value: 0.8318723941932815
  stderr: 0.0022212672020548215
- name: density_ratio_z.maxwell.ratio_5.bin_12
  value: 0.8256647718899928
  stderr: 0.0034369310667623685
- name: gamma_z.maxwell.ratio_5.bin_13
  value: 0.83236779446863
  stderr: 0.003033950481557246
- name: density_ratio_z.maxwell.ratio_5.bin_13
  value: 0.8141567779525503
  stderr: 0.004254631001183825
- name: gamma_z.maxwell.ratio_5.bin_14
  value: 0.8331470196309032
  stderr: 0.002639739630516107
- name: density_ratio_z.maxwell.ratio_5.bin_14
  value: 0.8064919076633764
  stderr: 0.0040148710785676365
- name: gamma_z.maxwell.ratio_5.bin_15
  value: 0.8387312086987848
  stderr: 0.002912774185375674
- name: density_ratio_z.maxwell.ratio_5.bin_15
  value: 0.8021729438874904
  stderr: 0.004268631946514126
- name: gamma_z.maxwell.ratio_5.bin_16
  value: 0.8384685147960138
  stderr: 0.002076300543708912
- name: density_ratio_z.maxwell.ratio_5.bin_16
  value: 0.8047153559593078
  stderr: 0.0035464259763727103
- name: gamma_z.maxwell.ratio_5.bin_17
  value: 0.8363679711821049
  stderr: 0.002306285963916917
- name: density_ratio_z.maxwell.ratio_5.bin_17
  value: 0.8120664466552557
  stderr: 0.00459976344108524
- name: gamma_z.maxwell.ratio_5.bin_18
  value: 0.8323299959042483
  stderr: 0.0017401770549777497
- name: density_ratio_z.maxwell.ratio_5.bin_18
  value: 0.8201015330008795
  stderr: 0.0032299678270018323
- name: gamma_z.maxwell.ratio_5.bin_19
  value: 0.8299541613245505
  stderr: 0.0027347866261519236
- name: density_ratio_z.maxwell.ratio_5.bin_19
  value: 0.8303231524582788
  stderr: 0.005473541359412976
- name: gamma_z.maxwell.ratio_5.bin_20
  value: 0.8248237623852164
  stderr: 0.0025877117505085437
- name: density_ratio_z.maxwell.ratio_5.bin_20
  value: 0.8383425145581449
  stderr: 0.004559719453245102
- name: gamma_z.maxwell.ratio_5.bin_21
  value: 0.817261410818773
  stderr: 0.0025840027990351507
- name: density_ratio_z.maxwell.ratio_5.bin_21
  value: 0.8588942031801599
  stderr: 0.0042297908176239275
- name: gamma_z.maxwell.ratio_5.bin_22
  value: 0.8059451820937791
  stderr: 0.0026970110626711487
- name: density_ratio_z.maxwell.ratio_5.bin_22
  value: 0.8872285837919209
  stderr: 0.0045121907879476135
- name: gamma_z.maxwell.ratio_5.bin_23
  value: 0.7865331894378993
  stderr: 0.00359413035021695
- name: density_ratio_z.maxwell.ratio_5.bin_23
  value: 0.9255144842074211
  stderr: 0.0065701893232684395
- name: gamma_z.maxwell.ratio_5.bin_24
  value: 0.7663712735247189
  stderr: 0.0031529288137310575
- name: density_ratio_z.maxwell.ratio_5.bin_24
  value: 0.9629604227320172
  stderr: 0.006595433669967447
- name: gamma_z.maxwell.ratio_5.bin_25
  value: 0.7461473110701466
  stderr: 0.0025705351939844003
- name: density_ratio_z.maxwell.ratio_5.bin_25
  value: 1.0090533066810317
  stderr: 0.005645027178308633
- name: gamma_z.maxwell.ratio_5.bin_26
  value: 0.7081732212923986
  stderr: 0.0025414109387652535
- name: density_ratio_z.maxwell.ratio_5.bin_26
  value: 1.0798052940711347
  stderr: 0.0070279303192959915
- name: gamma_z.maxwell.ratio_5.bin_27
  value: 0.6689500677128303
  stderr: 0.004285849472613456
- name: density_ratio_z.maxwell.ratio_5.bin_27
  value: 1.156591620851682
  stderr: 0.006726044917995144
- name: gamma_z.maxwell.ratio_5.bin_28
  value: 0.6223208229882397
  stderr: 0.002565337150197368
- name: density_ratio_z.maxwell.ratio_5.bin_28
  value: 1.277532907480188
  stderr: 0.00789650511415683
- name: gamma_z.maxwell.ratio_5.bin_29
  value: 0.553957983474449
  stderr: 0.0019316865693559673
- name: density_ratio_z.maxwell.ratio_5.bin_29
  value: 1.4515127638978529
  stderr: 0.010727484118201945
- name: gamma_z.maxwell.ratio_5.bin_30
  value: 0.45808325855606896
  stderr: 0.0016926424779434735
- name: density_ratio_z.maxwell.ratio_5.bin_30
  value: 1.7832471168499375
  stderr: 0.013670992633815614
- name: gamma_z.maxwell.ratio_5.bin_31
  value: 0.38904061297890025
  stderr: 0.0018704772978678011
- name: density_ratio_z.maxwell.ratio_5.bin_31
  value: 2.173658798689274
  stderr: 0.01764481678019583
- name: gamma_z.maxwell.ratio_25.bin_0
  value: 0.16045527447753855
  stderr: 0.0006978596054079748
- name: density_ratio_z.maxwell.ratio_25.bin_0
  value: 3.483756888632646
  stderr: 0.022519592196721297
- name: gamma_z.maxwell.ratio_25.bin_1
  value: 0.2465547868995997
  stderr: 0.0013532037012966586
- name: density_ratio_z.maxwell.ratio_25.bin_1
  value: 2.078347602531474
  stderr: 0.012404015985359531
- name: gamma_z.maxwell.ratio_25.bin_2
  value: 0.36194861215449114
  stderr: 0.0019230625328851068
- name: density_ratio_z.maxwell.ratio_25.bin_2
  value: 1.4680644318266183
  stderr: 0.006906314835908123
- name: gamma_z.maxwell.ratio_25.bin_3
  value: 0.445760265027012
  stderr: 0.0016142049176918246
- name: density_ratio_z.maxwell.ratio_25.bin_3
  value: 1.2449326121172575
  stderr: 0.007859179988145417
- name: gamma_z.maxwell.ratio_25.bin_4
  value: 0.5121302138840812
  stderr: 0.0020253288162963966
- name: density_ratio_z.maxwell.ratio_25.bin_4
  value: 1.1030841111093246
  stderr: 0.004991542949988574
- name: gamma_z.maxwell.ratio_25.bin_5
  value: 0.569447158025557
  stderr: 0.0028663813424170672
- name: density_ratio_z.maxwell.ratio_25.bin_5
  value: 1.0090477474562767
  stderr: 0.006460797379191825
- name: gamma_z.maxwell.ratio_25.bin_6
  value: 0.6203182475575464
  stderr: 0.0028925316682368645
- name: density_ratio_z.maxwell.ratio_25.bin_6
  value: 0.9403239869145145
  stderr: 0.007201805196192378
- name: gamma_z.maxwell.ratio_25.bin_7
  value: 0.6625780629037085
  stderr: 0.003007638184322591
- name: density_ratio_z.maxwell.ratio_25.bin_7
  value: 0.8798414960764664
  stderr: 0.006760180790798887
- name: gamma_z.maxwell.ratio_25.bin_8
  value: 0.6974134054052031
  stderr: 0.003689236882351983
- name: density_ratio_z.maxwell.ratio_25.bin_8
  value: 0.8352117361554907
  stderr: 0.006452229880275595
- name: gamma_z.maxwell.ratio_25.bin_9
  value: 0.7246405609563766
  stderr: 0.002760196253824267
- name: density_ratio_z.maxwell.ratio_25.bin_9
  value: 0.8075899162120181
  stderr: 0.005792194882669003
- name: gamma_z.maxwell.ratio_25.bin_10
  value: 0.7482188659689654
  stderr: 0.0030880675461421123
- name: density_ratio_z.maxwell.ratio_25.bin_10
  value: 0.7817251200600678
  stderr: 0.00417604360958398
- name: gamma_z.maxwell.ratio_25.bin_11
  value: 0.7642158550702761
  stderr: 0.0028279454952661667
- name: density_ratio_z.maxwell.ratio_25.bin_11
  value: 0.763629046185345
  stderr: 0.003676960744022729
- name: gamma_z.maxwell.ratio_25.bin_12
  value: 0.7714207768727855
  stderr: 0.0024118204224417984
- name: density_ratio_z.maxwell.ratio_25.bin_12
  value: 0.7515887934929985
  stderr: 0.003779390180825422
- name: gamma_z.maxwell.ratio_25.bin_13
  value: 0.7775224027143066
  stderr: 0.0026064519660178
- name: density_ratio_z.maxwell.ratio_25.bin_13
  value: 0.7435653278839295
  stderr: 0.003991138411978968
- name: gamma_z.maxwell.ratio_25.bin_14
  value: 0.7872318767122544
  stderr: 0.003356698145146071
- name: density_ratio_z.maxwell.ratio_25.bin_14
  value: 0.7307881264724893
  stderr: 0.004740759368754181
- name: gamma_z.maxwell.ratio_25.bin_15
  value: 0.7894412801537406
  stderr: 0.002897014772452255
- name: density_ratio_z.maxwell.ratio_25.bin_15
  value: 0.7297084724595961
  stderr: 0.0037506343031438287
- name: gamma_z.maxwell.ratio_25.bin_16
  value: 0.7908782991118564
  stderr: 0.003154932431510511
- name: density_ratio_z.maxwell.ratio_25.bin_16
  value: 0.7288821045439143
  stderr: 0.004091445552345022
- name: gamma_z.maxwell.ratio_25.bin_17
  value: 0.7907749390804895
  stderr: 0.0026573530054061715
- name: density_ratio_z.maxwell.ratio_25.bin_17
  value: 0.7247403328713846
  stderr: 0.004021463046657903
- name: gamma_z.maxwell.ratio_25.bin_18
  value: 0.7821034422938428
  stderr: 0.002600556948275486
- name: density_ratio_z.maxwell.ratio_25.bin_18
  value: 0.733013591315775
  stderr: 0.004294448677114129
- name: gamma_z.maxwell.ratio_25.bin_19
  value: 0.7787705716559361
  stderr: 0.0027202783035178875
- name: density_ratio_z.maxwell.ratio_25.bin_19
  value: 0.7420840938943788
  stderr: 0.004373943695090118
- name: gamma_z.maxwell.ratio_25.bin_20
  value: 0.7655277509708557
  stderr: 0.0021845048307748876
- name: density_ratio_z.maxwell.ratio_25.bin_20
  value: 0.7565540841395184
  stderr: 0.004010296577425525
- name: gamma_z.maxwell.ratio_25.bin_21
  value: 0.7450170091864017
  stderr: 0.0029896241839343354
- name: density_ratio_z.maxwell.ratio_25.bin_21
  value: 0.7763165048795856
  stderr: 0.0036509942233977455
- name: gamma_z.maxwell.ratio_25.bin_22
  value: 0.7228902873583757
  stderr: 0.0035908098620979602
- name: density_ratio_z.maxwell.ratio_25.bin_22
  value: 0.8011398018583503
  stderr: 0.005763524465559991
- name: gamma_z.maxwell.ratio_25.bin_23
  value: 0.6982259886329645
  stderr: 0.003132648293154876
- name: density_ratio_z.maxwell.ratio_25.bin_23
  value: 0.8274436206622598
  stderr: 0.005939373356460515
- name: gamma_z.maxwell.ratio_25.bin_24
  value: 0.6573314782739305
  stderr: 0.0026983094869139895
- name: density_ratio_z.maxwell.ratio_25.bin_24
  value: 0.8817553027099476
  stderr: 0.006005849015153652
- name: gamma_z.maxwell.ratio_25.bin_25
  value: 0.6183776366197221
  stderr: 0.002873433460704865
- name: density_ratio_z.maxwell.ratio_25.bin_25
  value: 0.9344170205660332
  stderr: 0.006931623976464213
- name: gamma_z.maxwell.ratio_25.bin_26
  value: 0.5709900512215391
  stderr: 0.0026021147417108572
- name: density_ratio_z.maxwell.ratio_25.bin_26
  value: 0.9984603359498622
  stderr: 0.008582132525989824
- name: gamma_z.maxwell.ratio_25.bin_27
  value: 0.5122507501143405
  stderr: 0.0022699967331671262
- name: density_ratio_z.maxwell.ratio_25.bin_27
  value: 1.1027502684489816
  stderr: 0.00795402857061586
- name: gamma_z.maxwell.ratio_25.bin_28
  value: 0.4441803428094937
  stderr: 0.0024797194003916448
- name: density_ratio_z.maxwell.ratio_25.bin_28
  value: 1.2380627564315734
  stderr: 0.009016004205050773
- name: gamma_z.maxwell.ratio_25.bin_29
  value: 0.3606652650594741
  stderr: 0.001737376393299945
- name: density_ratio_z.maxwell.ratio_25.bin_29
  value: 1.4628663661958374
  stderr: 0.009022460501087824
- name: gamma_z.maxwell.ratio_25.bin_30
  value: 0.2489432234828382
  stderr: 0.001047593295487932
- name: density_ratio_z.maxwell.ratio_25.bin_30
  value: 2.0467833477193933
  stderr: 0.012600259199991195
- name: gamma_z.maxwell.ratio_25.bin_31
  value: 0.16082264514368716
  stderr: 0.0007639031470389749
- name: density_ratio_z.maxwell.ratio_25.bin_31
  value: 3.4452404133327357
  stderr: 0.029357387933037105
