target: fig2
quality: paper
seed: 4760707534450610705
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 16
scene: paper/scenes/fig2.yaml
overrides:
- seed=4760707534450610705
geometry:
  bins: 64.0
  energy_ratios:
  - 1.0
  - 5.0
  - 25.0
  lx: 48.0
  lz: 64.0
statistics:
- name: bulk_gamma.gaussian.ratio_1
  value: 0.9167483468675413
  stderr: 0.0019453562087199175
  headline: true
- name: centre_gamma.gaussian.ratio_1
  value: 0.8716230716827149
  stderr: 0.003038892473398268
  headline: true
- name: pooled_central_gamma.gaussian.ratio_1
  value: 0.9609610700203581
  stderr: 0.0023445861509640005
- name: stationarity_z.bulk_gamma.gaussian.ratio_1
  value: 0.23909981225552673
  stderr: 1.0
- name: stationarity_z.centre_gamma.gaussian.ratio_1
  value: -0.7252874567840256
  stderr: 1.0
- name: stationarity_z.wall_gamma.gaussian.ratio_1
  value: -0.3238717652163619
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.gaussian.ratio_1
  value: 0.21339399930591763
  stderr: 1.0
- name: emission_energy_over_heating.a.gaussian.ratio_1
  value: 2.0007345918659727
  stderr: 0.003234648999185599
- name: wall_power.a.gaussian.ratio_1
  value: 1.6564376885894478
  stderr: 0.006455628419469688
- name: emission_energy_over_heating.b.gaussian.ratio_1
  value: 2.004484967555947
  stderr: 0.005239125290391976
- name: wall_power.b.gaussian.ratio_1
  value: 0.34194809506608204
  stderr: 0.0017976623308089109
- name: emission_energy_over_heating_exact.gaussian.ratio_1
  value: 2.0
  stderr: 0.0
- name: wall_gamma.gaussian.ratio_1
  value: 0.9417664237670306
  stderr: 0.0042860598351641506
  headline: true
- name: bulk_dome.gaussian.ratio_1
  value: -0.053898906798349855
  stderr: 0.0016770458595643872
- name: wall_to_bulk_change.gaussian.ratio_1
  value: -0.025018076899489317
  stderr: 0.004465646849360159
- name: bulk_dome_over_wall_change.gaussian.ratio_1
  value: 2.1543984781440204
  stderr: 0.413089416057354
- name: wall_nearer_heating_ratio_than_bulk.gaussian.ratio_1
  value: 0.025018076899489317
  stderr: 0.004465646849360159
- name: wall_density_ratio.gaussian.ratio_1
  value: 2.384035073929123
  stderr: 0.02068870402370984
- name: centre_density_ratio.gaussian.ratio_1
  value: 0.667112615985805
  stderr: 0.004416108951332594
  headline: true
- name: bulk_gamma.gaussian.ratio_5
  value: 0.8681517202599962
  stderr: 0.0018850974327150635
  headline: true
- name: centre_gamma.gaussian.ratio_5
  value: 0.8511814250555277
  stderr: 0.003043752327091024
  headline: true
- name: pooled_central_gamma.gaussian.ratio_5
  value: 0.8978479468216636
  stderr: 0.0019177945534969141
- name: stationarity_z.bulk_gamma.gaussian.ratio_5
  value: 0.9286036440840841
  stderr: 1.0
- name: stationarity_z.centre_gamma.gaussian.ratio_5
  value: 0.22705991453034172
  stderr: 1.0
- name: stationarity_z.wall_gamma.gaussian.ratio_5
  value: -0.20201512089426815
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.gaussian.ratio_5
  value: 0.612995212313672
  stderr: 1.0
- name: emission_energy_over_heating.a.gaussian.ratio_5
  value: 1.999723738264399
  stderr: 0.0036186923383647023
- name: wall_power.a.gaussian.ratio_5
  value: 1.350394391473398
  stderr: 0.010702882615581992
- name: emission_energy_over_heating.b.gaussian.ratio_5
  value: 1.9943327605223398
  stderr: 0.008028192045806995
- name: wall_power.b.gaussian.ratio_5
  value: 3.3559546181581656
  stderr: 0.034924840626749346
- name: emission_energy_over_heating_exact.gaussian.ratio_5
  value: 2.0
  stderr: 0.0
- name: wall_gamma.gaussian.ratio_5
  value: 0.32396152083003116
  stderr: 0.0017308883888018393
  headline: true
- name: bulk_dome.gaussian.ratio_5
  value: -0.012219711778960085
  stderr: 0.0015047437867057522
- name: wall_to_bulk_change.gaussian.ratio_5
  value: 0.544190199429965
  stderr: 0.0019381146244478267
- name: bulk_dome_over_wall_change.gaussian.ratio_5
  value: -0.022454854555925736
  stderr: 0.0027464085444725886
- name: wall_nearer_heating_ratio_than_bulk.gaussian.ratio_5
  value: 0.5441901994299652
  stderr: 0.0019381146244477091
- name: wall_density_ratio.gaussian.ratio_5
  value: 3.821857633492996
  stderr: 0.03718625627954477
- name: centre_density_ratio.gaussian.ratio_5
  value: 0.6559069841428545
  stderr: 0.004297874020393401
  headline: true
- name: bulk_gamma.gaussian.ratio_25
  value: 0.818384402832836
  stderr: 0.0017883541337018558
  headline: true
- name: centre_gamma.gaussian.ratio_25
  value: 0.8248440418936933
  stderr: 0.0030787810629336683
  headline: true
- name: pooled_central_gamma.gaussian.ratio_25
  value: 0.8293518066872264
  stderr: 0.0019743064842340915
- name: stationarity_z.bulk_gamma.gaussian.ratio_25
  value: 1.554731995633809
  stderr: 1.0
- name: stationarity_z.centre_gamma.gaussian.ratio_25
  value: 0.7605170355136504
  stderr: 1.0
- name: stationarity_z.wall_gamma.gaussian.ratio_25
  value: -0.7484770808830625
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.gaussian.ratio_25
  value: -1.0610996430913322
  stderr: 1.0
- name: emission_energy_over_heating.a.gaussian.ratio_25
  value: 2.0024931406385877
  stderr: 0.002586638276278407
- name: wall_power.a.gaussian.ratio_25
  value: -8.811864937276285
  stderr: 0.10186973931980439
- name: emission_energy_over_heating.b.gaussian.ratio_25
  value: 2.0043924504311996
  stderr: 0.006897755315813327
- name: wall_power.b.gaussian.ratio_25
  value: 42.82332057134402
  stderr: 0.32339747466272745
- name: emission_energy_over_heating_exact.gaussian.ratio_25
  value: 2.0
  stderr: 0.0
- name: wall_gamma.gaussian.ratio_25
  value: 0.12321577247209041
  stderr: 0.0007932132071340833
  headline: true
- name: bulk_dome.gaussian.ratio_25
  value: 0.015973829902448666
  stderr: 0.001897008253191176
- name: wall_to_bulk_change.gaussian.ratio_25
  value: 0.6951686303607456
  stderr: 0.0023135569408901306
- name: bulk_dome_over_wall_change.gaussian.ratio_25
  value: 0.022978352596490618
  stderr: 0.0027289895898450177
- name: wall_nearer_heating_ratio_than_bulk.gaussian.ratio_25
  value: 0.6951686303607455
  stderr: 0.002313556940890131
- name: wall_density_ratio.gaussian.ratio_25
  value: 5.482301265259893
  stderr: 0.05404249166000038
- name: centre_density_ratio.gaussian.ratio_25
  value: 0.6633090156338772
  stderr: 0.005757376281494487
  headline: true
- name: bulk_gamma_spread.gaussian.ratio_5_minus_ratio_1
  value: -0.048596626607545046
  stderr: 0.002708874878918193
- name: bulk_gamma_spread.gaussian.ratio_25_minus_ratio_5
  value: -0.04976731742716023
  stderr: 0.0025984231445931663
- name: gamma_z.gaussian.ratio_1.bin_0
  value: 0.9514291725560843
  stderr: 0.006857162151381212
- name: density_ratio_z.gaussian.ratio_1.bin_0
  value: 2.389051701989929
  stderr: 0.050652481062326005
- name: gamma_z.gaussian.ratio_1.bin_1
  value: 0.9310905618350689
  stderr: 0.0066447432162284326
- name: density_ratio_z.gaussian.ratio_1.bin_1
  value: 2.301594198014925
  stderr: 0.053242444939087426
- name: gamma_z.gaussian.ratio_1.bin_2
  value: 0.9238379261650158
  stderr: 0.005813133691313994
- name: density_ratio_z.gaussian.ratio_1.bin_2
  value: 2.185649992660445
  stderr: 0.0486826894749447
- name: gamma_z.gaussian.ratio_1.bin_3
  value: 0.930813586747031
  stderr: 0.004267220560150541
- name: density_ratio_z.gaussian.ratio_1.bin_3
  value: 2.0954915169122983
  stderr: 0.04329743519968069
- name: gamma_z.gaussian.ratio_1.bin_4
  value: 0.9402632602568625
  stderr: 0.005088359590780995
- name: density_ratio_z.gaussian.ratio_1.bin_4
  value: 2.002601143122542
  stderr: 0.041405226848291045
- name: gamma_z.gaussian.ratio_1.bin_5
  value: 0.940013525693452
  stderr: 0.005869129242973952
- name: density_ratio_z.gaussian.ratio_1.bin_5
  value: 1.924004445076234
  stderr: 0.03599504793982026
- name: gamma_z.gaussian.ratio_1.bin_6
  value: 0.9464303433437748
  stderr: 0.004307743367092512
- name: density_ratio_z.gaussian.ratio_1.bin_6
  value: 1.842346679722009
  stderr: 0.03143913093798409
- name: gamma_z.gaussian.ratio_1.bin_7
  value: 0.9354737380286551
  stderr: 0.003608894063884476
- name: density_ratio_z.gaussian.ratio_1.bin_7
  value: 1.777724099763576
  stderr: 0.03193214987636382
- name: gamma_z.gaussian.ratio_1.bin_8
  value: 0.9411613346067895
  stderr: 0.004852543151599076
- name: density_ratio_z.gaussian.ratio_1.bin_8
  value: 1.6929446944061506
  stderr: 0.031485051891346455
- name: gamma_z.gaussian.ratio_1.bin_9
  value: 0.9449578567516045
  stderr: 0.005438525098677199
- name: density_ratio_z.gaussian.ratio_1.bin_9
  value: 1.609301988216667
  stderr: 0.03006694913381284
- name: gamma_z.gaussian.ratio_1.bin_10
  value: 0.9483851789388008
  stderr: 0.006042256976996656
- name: density_ratio_z.gaussian.ratio_1.bin_10
  value: 1.5376079407262164
  stderr: 0.02747839782030609
- name: gamma_z.gaussian.ratio_1.bin_11
  value: 0.9510264634774808
  stderr: 0.005290591341791586
- name: density_ratio_z.gaussian.ratio_1.bin_11
  value: 1.4560202887207088
  stderr: 0.02466802583598607
- name: gamma_z.gaussian.ratio_1.bin_12
  value: 0.9520105549855549
  stderr: 0.004443963972236596
- name: density_ratio_z.gaussian.ratio_1.bin_12
  value: 1.3971073716891644
  stderr: 0.020043148781172908
- name: gamma_z.gaussian.ratio_1.bin_13
  value: 0.9490935272420091
  stderr: 0.0030769248303051085
- name: density_ratio_z.gaussian.ratio_1.bin_13
  value: 1.3345480396224179
  stderr: 0.01924608015567669
- name: gamma_z.gaussian.ratio_1.bin_14
  value: 0.9549798658013474
  stderr: 0.00457199678917284
- name: density_ratio_z.gaussian.ratio_1.bin_14
  value: 1.2661371239340458
  stderr: 0.0183580818284847
- name: gamma_z.gaussian.ratio_1.bin_15
  value: 0.9611268007711172
  stderr: 0.005013448586590018
- name: density_ratio_z.gaussian.ratio_1.bin_15
  value: 1.199447980690898
  stderr: 0.016438667534314333
- name: gamma_z.gaussian.ratio_1.bin_16
  value: 0.9539654046886039
  stderr: 0.005439355189518304
- name: density_ratio_z.gaussian.ratio_1.bin_16
  value: 1.1428515532435615
  stderr: 0.015026247011297149
- name: gamma_z.gaussian.ratio_1.bin_17
  value: 0.9549228542454921
  stderr: 0.004437726539863906
- name: density_ratio_z.gaussian.ratio_1.bin_17
  value: 1.0839240857555297
  stderr: 0.013105517728024
- name: gamma_z.gaussian.ratio_1.bin_18
  value: 0.9594789104416293
  stderr: 0.004824610593496661
- name: density_ratio_z.gaussian.ratio_1.bin_18
  value: 1.0181807075016973
  stderr: 0.010481263206329982
- name: gamma_z.gaussian.ratio_1.bin_19
  value: 0.9469320585683746
  stderr: 0.0037868539513196344
- name: density_ratio_z.gaussian.ratio_1.bin_19
  value: 0.9732916956706953
  stderr: 0.008519840660888789
- name: gamma_z.gaussian.ratio_1.bin_20
  value: 0.9375990938390364
  stderr: 0.003714986241320945
- name: density_ratio_z.gaussian.ratio_1.bin_20
  value: 0.9318444374385271
  stderr: 0.008340253457073092
- name: gamma_z.gaussian.ratio_1.bin_21
  value: 0.9321533702889487
  stderr: 0.004373502923750587
- name: density_ratio_z.gaussian.ratio_1.bin_21
  value: 0.8821904753982324
  stderr: 0.010145105704741478
- name: gamma_z.gaussian.ratio_1.bin_22
  value: 0.9325846997401057
  stderr: 0.004099428939918006
- name: density_ratio_z.gaussian.ratio_1.bin_22
  value: 0.8330856613145234
  stderr: 0.007519668323895644
- name: gamma_z.gaussian.ratio_1.bin_23
  value: 0.9205499760768407
  stderr: 0.002670536507655719
- name: density_ratio_z.gaussian.ratio_1.bin_23
  value: 0.8036275367348509
  stderr: 0.007105389553404682
- name: gamma_z.gaussian.ratio_1.bin_24
  value: 0.916318780537472
  stderr: 0.004214536959586403
- name: density_ratio_z.gaussian.ratio_1.bin_24
  value: 0.7722734440497245
  stderr: 0.005785168892656202
- name: gamma_z.gaussian.ratio_1.bin_25
  value: 0.9067272204750261
  stderr: 0.004445853678869577
- name: density_ratio_z.gaussian.ratio_1.bin_25
  value: 0.7419349505744088
  stderr: 0.005158747743976451
- name: gamma_z.gaussian.ratio_1.bin_26
  value: 0.9012907454170968
  stderr: 0.003895164756081873
- name: density_ratio_z.gaussian.ratio_1.bin_26
  value: 0.723672832720565
  stderr: 0.004420816038991712
- name: gamma_z.gaussian.ratio_1.bin_27
  value: 0.8899863093759044
  stderr: 0.0030311639747112634
- name: density_ratio_z.gaussian.ratio_1.bin_27
  value: 0.7039964120544998
  stderr: 0.004242884493411054
- name: gamma_z.gaussian.ratio_1.bin_28
  value: 0.8815238440619401
  stderr: 0.0023751054187070436
- name: density_ratio_z.gaussian.ratio_1.bin_28
  value: 0.6909740075865712
  stderr: 0.004291639816453155
- name: gamma_z.gaussian.ratio_1.bin_29
  value: 0.8755307775292617
  stderr: 0.003762379264418035
- name: density_ratio_z.gaussian.ratio_1.bin_29
  value: 0.6805488161844767
  stderr: 0.006138664219103994
- name: gamma_z.gaussian.ratio_1.bin_30
  value: 0.873373930541717
  stderr: 0.003482519467581703
- name: density_ratio_z.gaussian.ratio_1.bin_30
  value: 0.6705087554092404
  stderr: 0.004714978977302509
- name: gamma_z.gaussian.ratio_1.bin_31
  value: 0.8716400600659304
  stderr: 0.0040845178977522165
- name: density_ratio_z.gaussian.ratio_1.bin_31
  value: 0.6673997396739548
  stderr: 0.0045967003767094635
- name: gamma_z.gaussian.ratio_1.bin_32
  value: 0.8704474088675299
  stderr: 0.0035430112902493376
- name: density_ratio_z.gaussian.ratio_1.bin_32
  value: 0.6668255201410757
  stderr: 0.004558678429391272
- name: gamma_z.gaussian.ratio_1.bin_33
  value: 0.8710308872556827
  stderr: 0.0033745433590329534
- name: density_ratio_z.gaussian.ratio_1.bin_33
  value: 0.6688943080482901
  stderr: 0.003920548547849001
- name: gamma_z.gaussian.ratio_1.bin_34
  value: 0.8776530947830794
  stderr: 0.003793358152211606
- name: density_ratio_z.gaussian.ratio_1.bin_34
  value: 0.6784216903694195
  stderr: 0.003920621804482493
- name: gamma_z.gaussian.ratio_1.bin_35
  value: 0.8831660820820694
  stderr: 0.0040976904758026
- name: density_ratio_z.gaussian.ratio_1.bin_35
  value: 0.6900936170936941
  stderr: 0.004416265394152196
- name: gamma_z.gaussian.ratio_1.bin_36
  value: 0.8890305119522534
  stderr: 0.003232855844792658
- name: density_ratio_z.gaussian.ratio_1.bin_36
  value: 0.7075402146448229
  stderr: 0.005407022334881637
- name: gamma_z.gaussian.ratio_1.bin_37
  value: 0.8980494086852013
  stderr: 0.004721879599568796
- name: density_ratio_z.gaussian.ratio_1.bin_37
  value: 0.732438783304884
  stderr: 0.004816118650793402
- name: gamma_z.gaussian.ratio_1.bin_38
  value: 0.9124849132251461
  stderr: 0.005182520407416859
- name: density_ratio_z.gaussian.ratio_1.bin_38
  value: 0.7563275571096445
  stderr: 0.005440016403950231
- name: gamma_z.gaussian.ratio_1.bin_39
  value: 0.9185283206385507
  stderr: 0.00427348451587922
- name: density_ratio_z.gaussian.ratio_1.bin_39
  value: 0.7857139882408386
  stderr: 0.004604105016534617
- name: gamma_z.gaussian.ratio_1.bin_40
  value: 0.9265141937914123
  stderr: 0.0027134503795860675
- name: density_ratio_z.gaussian.ratio_1.bin_40
  value: 0.8198841390121752
  stderr: 0.006715931880494686
- name: gamma_z.gaussian.ratio_1.bin_41
  value: 0.9335763882905208
  stderr: 0.004280515464402656
- name: density_ratio_z.gaussian.ratio_1.bin_41
  value: 0.8606108254494511
  stderr: 0.006843247059353485
- name: gamma_z.gaussian.ratio_1.bin_42
  value: 0.9406175803927406
  stderr: 0.004400111252611713
- name: density_ratio_z.gaussian.ratio_1.bin_42
  value: 0.8977977347670163
  stderr: 0.0071730502475338236
- name: gamma_z.gaussian.ratio_1.bin_43
  value: 0.9480538997682525
  stderr: 0.005065828252566146
- name: density_ratio_z.gaussian.ratio_1.bin_43
  value: 0.9449943535754664
  stderr: 0.0071367044958018065
- name: gamma_z.gaussian.ratio_1.bin_44
  value: 0.9506221865288433
  stderr: 0.0055263875869116415
- name: density_ratio_z.gaussian.ratio_1.bin_44
  value: 0.9991800302806478
  stderr: 0.008925940935790943
- name: gamma_z.gaussian.ratio_1.bin_45
  value: 0.952617171512295
  stderr: 0.005752927257217065
- name: density_ratio_z.gaussian.ratio_1.bin_45
  value: 1.0465700449099187
  stderr: 0.010245843619892586
- name: gamma_z.gaussian.ratio_1.bin_46
  value: 0.9556367380956337
  stderr: 0.0038441921500111487
- name: density_ratio_z.gaussian.ratio_1.bin_46
  value: 1.0942158927275016
  stderr: 0.012759039989460477
- name: gamma_z.gaussian.ratio_1.bin_47
  value: 0.9533402779987311
  stderr: 0.005132423559017347
- name: density_ratio_z.gaussian.ratio_1.bin_47
  value: 1.1486235400922857
  stderr: 0.014171023355896963
- name: gamma_z.gaussian.ratio_1.bin_48
  value: 0.9530700270895175
  stderr: 0.006558502185807887
- name: density_ratio_z.gaussian.ratio_1.bin_48
  value: 1.218391349063869
  stderr: 0.015385396620140742
- name: gamma_z.gaussian.ratio_1.bin_49
  value: 0.9568988222955671
  stderr: 0.004720131540710981
- name: density_ratio_z.gaussian.ratio_1.bin_49
  value: 1.2835683171450616
  stderr: 0.014691970174959986
- name: gamma_z.gaussian.ratio_1.bin_50
  value: 0.9580694981306193
  stderr: 0.003898213543672426
- name: density_ratio_z.gaussian.ratio_1.bin_50
  value: 1.3469090716281078
  stderr: 0.014541170345804936
- name: gamma_z.gaussian.ratio_1.bin_51
  value: 0.9517692617775965
  stderr: 0.004226648272970469
- name: density_ratio_z.gaussian.ratio_1.bin_51
  value: 1.4261125922418145
  stderr: 0.01512022196300896
- name: gamma_z.gaussian.ratio_1.bin_52
  value: 0.9548808375509128
  stderr: 0.005230438636350689
- name: density_ratio_z.gaussian.ratio_1.bin_52
  value: 1.4839684947782221
  stderr: 0.015255056805035526
- name: gamma_z.gaussian.ratio_1.bin_53
  value: 0.949472939138641
  stderr: 0.0041742345127543596
- name: density_ratio_z.gaussian.ratio_1.bin_53
  value: 1.552953059755231
  stderr: 0.01992234069542349
- name: gamma_z.gaussian.ratio_1.bin_54
  value: 0.9465946925999247
  stderr: 0.004706124324090571
- name: density_ratio_z.gaussian.ratio_1.bin_54
  value: 1.6336394611124603
  stderr: 0.020237371175124776
- name: gamma_z.gaussian.ratio_1.bin_55
  value: 0.9402259072833934
  stderr: 0.005450276030213836
- name: density_ratio_z.gaussian.ratio_1.bin_55
  value: 1.7228878211450653
  stderr: 0.019967407550979664
- name: gamma_z.gaussian.ratio_1.bin_56
  value: 0.9381748424110292
  stderr: 0.003973376622994136
- name: density_ratio_z.gaussian.ratio_1.bin_56
  value: 1.802304692372841
  stderr: 0.017415831666457285
- name: gamma_z.gaussian.ratio_1.bin_57
  value: 0.9340486586719997
  stderr: 0.005615117317110347
- name: density_ratio_z.gaussian.ratio_1.bin_57
  value: 1.8788388302131203
  stderr: 0.021364136882502882
- name: gamma_z.gaussian.ratio_1.bin_58
  value: 0.9294321501981697
  stderr: 0.0060938300113050166
- name: density_ratio_z.gaussian.ratio_1.bin_58
  value: 1.9611269426229867
  stderr: 0.02762259374205374
- name: gamma_z.gaussian.ratio_1.bin_59
  value: 0.9313584622757334
  stderr: 0.008246141933473358
- name: density_ratio_z.gaussian.ratio_1.bin_59
  value: 2.0254783900718003
  stderr: 0.02829583606932757
- name: gamma_z.gaussian.ratio_1.bin_60
  value: 0.9257165139844254
  stderr: 0.007050542155716969
- name: density_ratio_z.gaussian.ratio_1.bin_60
  value: 2.1021131279938627
  stderr: 0.029004117601769217
- name: gamma_z.gaussian.ratio_1.bin_61
  value: 0.9199211231305112
  stderr: 0.006644074059586963
- name: density_ratio_z.gaussian.ratio_1.bin_61
  value: 2.2086419271008304
  stderr: 0.03144340696922956
- name: gamma_z.gaussian.ratio_1.bin_62
  value: 0.9250931863497514
  stderr: 0.005095760153899387
- name: density_ratio_z.gaussian.ratio_1.bin_62
  value: 2.2883670465334163
  stderr: 0.029530481384389653
- name: gamma_z.gaussian.ratio_1.bin_63
  value: 0.9321158673104334
  stderr: 0.005717987625122587
- name: density_ratio_z.gaussian.ratio_1.bin_63
  value: 2.3790339532193383
  stderr: 0.03723461312600018
- name: gamma_z.gaussian.ratio_5.bin_0
  value: 0.32172448246700963
  stderr: 0.0026478074473866454
- name: density_ratio_z.gaussian.ratio_5.bin_0
  value: 3.841474578264476
  stderr: 0.06650646256160232
- name: gamma_z.gaussian.ratio_5.bin_1
  value: 0.4169752234501675
  stderr: 0.0027362092275772993
- name: density_ratio_z.gaussian.ratio_5.bin_1
  value: 3.1012729256133826
  stderr: 0.045546221915530136
- name: gamma_z.gaussian.ratio_5.bin_2
  value: 0.499489588578017
  stderr: 0.0028941665219300713
- name: density_ratio_z.gaussian.ratio_5.bin_2
  value: 2.6032604456962156
  stderr: 0.03842751670466447
- name: gamma_z.gaussian.ratio_5.bin_3
  value: 0.5574180732033015
  stderr: 0.003217093721080106
- name: density_ratio_z.gaussian.ratio_5.bin_3
  value: 2.3397729812311288
  stderr: 0.03994372932582693
- name: gamma_z.gaussian.ratio_5.bin_4
  value: 0.6061114885775787
  stderr: 0.003495454566821263
- name: density_ratio_z.gaussian.ratio_5.bin_4
  value: 2.157295645698055
  stderr: 0.03170172901508897
- name: gamma_z.gaussian.ratio_5.bin_5
  value: 0.6436832777545246
  stderr: 0.004224433130395166
- name: density_ratio_z.gaussian.ratio_5.bin_5
  value: 2.006121179117353
  stderr: 0.027925551741336443
- name: gamma_z.gaussian.ratio_5.bin_6
  value: 0.6783836831145809
  stderr: 0.003298335491276624
- name: density_ratio_z.gaussian.ratio_5.bin_6
  value: 1.87266620485288
  stderr: 0.026167733047033726
- name: gamma_z.gaussian.ratio_5.bin_7
  value: 0.7029718479787925
  stderr: 0.0041611058972398675
- name: density_ratio_z.gaussian.ratio_5.bin_7
  value: 1.7728926300838896
  stderr: 0.02075818619625631
- name: gamma_z.gaussian.ratio_5.bin_8
  value: 0.7286159628436942
  stderr: 0.003497800752202265
- name: density_ratio_z.gaussian.ratio_5.bin_8
  value: 1.672512241922549
  stderr: 0.021490358112195074
- name: gamma_z.gaussian.ratio_5.bin_9
  value: 0.7519569388388652
  stderr: 0.0031487176452346987
- name: density_ratio_z.gaussian.ratio_5.bin_9
  value: 1.5752060985429852
  stderr: 0.01670855554953329
- name: gamma_z.gaussian.ratio_5.bin_10
  value: 0.7745553410500212
  stderr: 0.003814199800785874
- name: density_ratio_z.gaussian.ratio_5.bin_10
  value: 1.4794398771469588
  stderr: 0.016248986828881495
- name: gamma_z.gaussian.ratio_5.bin_11
  value: 0.7962033018685771
  stderr: 0.0034501611960316395
- name: density_ratio_z.gaussian.ratio_5.bin_11
  value: 1.3984818755193493
  stderr: 0.013168387586543453
- name: gamma_z.gaussian.ratio_5.bin_12
  value: 0.8185731399657883
  stderr: 0.0026096263186823985
- name: density_ratio_z.gaussian.ratio_5.bin_12
  value: 1.3237023653624704
  stderr: 0.013237113939427734
- name: gamma_z.gaussian.ratio_5.bin_13
  value: 0.8310503319660049
  stderr: 0.003980538977848936
- name: density_ratio_z.gaussian.ratio_5.bin_13
  value: 1.266061273787683
  stderr: 0.013637290030911825
- name: gamma_z.gaussian.ratio_5.bin_14
  value: 0.8446805698444054
  stderr: 0.003060829607907732
- name: density_ratio_z.gaussian.ratio_5.bin_14
  value: 1.2033029434042135
  stderr: 0.011560797501588053
- name: gamma_z.gaussian.ratio_5.bin_15
  value: 0.8507933637808469
  stderr: 0.0048105564994403195
- name: density_ratio_z.gaussian.ratio_5.bin_15
  value: 1.1361941940843812
  stderr: 0.009221676955430316
- name: gamma_z.gaussian.ratio_5.bin_16
  value: 0.8602537959584474
  stderr: 0.004981242165972606
- name: density_ratio_z.gaussian.ratio_5.bin_16
  value: 1.0841639388642241
  stderr: 0.009166697989745039
- name: gamma_z.gaussian.ratio_5.bin_17
  value: 0.8710992649101702
  stderr: 0.004558800216793572
- name: density_ratio_z.gaussian.ratio_5.bin_17
  value: 1.0296726588651308
  stderr: 0.010294520809675712
- name: gamma_z.gaussian.ratio_5.bin_18
  value: 0.879044424047901
  stderr: 0.004519040769131502
- name: density_ratio_z.gaussian.ratio_5.bin_18
  value: 0.9707354656650201
  stderr: 0.009175128134705222
- name: gamma_z.gaussian.ratio_5.bin_19
  value: 0.8781166871313104
  stderr: 0.003832431677069952
- name: density_ratio_z.gaussian.ratio_5.bin_19
  value: 0.9268929706175802
  stderr: 0.009014732398861393
- name: gamma_z.gaussian.ratio_5.bin_20
  value: 0.8844049483839118
  stderr: 0.0043232101546134515
- name: density_ratio_z.gaussian.ratio_5.bin_20
  value: 0.8814544815107012
  stderr: 0.008396227061622661
- name: gamma_z.gaussian.ratio_5.bin_21
  value: 0.8862947268270748
  stderr: 0.0026903925152817333
- name: density_ratio_z.gaussian.ratio_5.bin_21
  value: 0.840539878544609
  stderr: 0.0060823003664756325
- name: gamma_z.gaussian.ratio_5.bin_22
  value: 0.8803847747360956
  stderr: 0.0032244048020689613
- name: density_ratio_z.gaussian.ratio_5.bin_22
  value: 0.8122991889616763
  stderr: 0.006177622354878986
- name: gamma_z.gaussian.ratio_5.bin_23
  value: 0.8733290183481706
  stderr: 0.0034098829303851864
- name: density_ratio_z.gaussian.ratio_5.bin_23
  value: 0.7826550874608654
  stderr: 0.004350208026489614
- name: gamma_z.gaussian.ratio_5.bin_24
  value: 0.872717010909705
  stderr: 0.003091460600865596
- name: density_ratio_z.gaussian.ratio_5.bin_24
  value: 0.7531872978007674
  stderr: 0.0044459985456501705
- name: gamma_z.gaussian.ratio_5.bin_25
  value: 0.8727236008199277
  stderr: 0.00431627043764216
- name: density_ratio_z.gaussian.ratio_5.bin_25
  value: 0.7264445630076749
  stderr: 0.0044405750644275835
- name: gamma_z.gaussian.ratio_5.bin_26
  value: 0.8666322636574064
  stderr: 0.0031805918062816447
- name: density_ratio_z.gaussian.ratio_5.bin_26
  value: 0.7102717623283565
  stderr: 0.004331796144378279
- name: gamma_z.gaussian.ratio_5.bin_27
  value: 0.8676710864814516
  stderr: 0.0029485057144898394
- name: density_ratio_z.gaussian.ratio_5.bin_27
  value: 0.687310275167101
  stderr: 0.003933450415943487
- name: gamma_z.gaussian.ratio_5.bin_28
  value: 0.863487647382862
  stderr: 0.0033800411002299804
- name: density_ratio_z.gaussian.ratio_5.bin_28
  value: 0.6738146435201491
  stderr: 0.004444572396012839
- name: gamma_z.gaussian.ratio_5.bin_29
  value: 0.8552091510603499
  stderr: 0.003274927903733237
- name: density_ratio_z.gaussian.ratio_5.bin_29
  value: 0.6675191300421789
  stderr: 0.004587079106435024
- name: gamma_z.gaussian.ratio_5.bin_30
  value: 0.8513157981330902
  stderr: 0.004470716035204663
- name: density_ratio_z.gaussian.ratio_5.bin_30
  value: 0.6604987448101876
  stderr: 0.004363853051025565
- name: gamma_z.gaussian.ratio_5.bin_31
  value: 0.8535942980134235
  stderr: 0.004082567647454966
- name: density_ratio_z.gaussian.ratio_5.bin_31
  value: 0.6538604387127952
  stderr: 0.004584736647019536
- name: gamma_z.gaussian.ratio_5.bin_32
  value: 0.8490104096688484
  stderr: 0.003814217221024567
- name: density_ratio_z.gaussian.ratio_5.bin_32
  value: 0.6579642562614139
  stderr: 0.004682535262643753
- name: gamma_z.gaussian.ratio_5.bin_33
  value: 0.8508051944067486
  stderr: 0.004007053647980476
- name: density_ratio_z.gaussian.ratio_5.bin_33
  value: 0.6580404890037393
  stderr: 0.0049674683042638945
- name: gamma_z.gaussian.ratio_5.bin_34
  value: 0.8574483378747626
  stderr: 0.004285484732443648
- name: density_ratio_z.gaussian.ratio_5.bin_34
  value: 0.6645312893716372
  stderr: 0.0046160611272634405
- name: gamma_z.gaussian.ratio_5.bin_35
  value: 0.8601365332527909
  stderr: 0.0032208862704769373
- name: density_ratio_z.gaussian.ratio_5.bin_35
  value: 0.6719289154325306
  stderr: 0.00408713117499074
- name: gamma_z.gaussian.ratio_5.bin_36
  value: 0.859849453105628
  stderr: 0.0032000838215998865
- name: density_ratio_z.gaussian.ratio_5.bin_36
  value: 0.6853592286052688
  stderr: 0.003520924359456453
- name: gamma_z.gaussian.ratio_5.bin_37
  value: 0.8617563351425406
  stderr: 0.0031347976983434837
- name: density_ratio_z.gaussian.ratio_5.bin_37
  value: 0.705883781342472
  stderr: 0.004199031566402699
- name: gamma_z.gaussian.ratio_5.bin_38
  value: 0.8739289016929791
  stderr: 0.0030614356136694147
- name: density_ratio_z.gaussian.ratio_5.bin_38
  value: 0.7223725360183093
  stderr: 0.005462554277327271
- name: gamma_z.gaussian.ratio_5.bin_39
  value: 0.8763838083257464
  stderr: 0.003991655853615048
- name: density_ratio_z.gaussian.ratio_5.bin_39
  value: 0.745152341254163
  stderr: 0.005974592533652572
- name: gamma_z.gaussian.ratio_5.bin_40
  value: 0.8741239541478666
  stderr: 0.003890971123135879
- name: density_ratio_z.gaussian.ratio_5.bin_40
  value: 0.7830649150451395
  stderr: 0.00819178922759578
- name: gamma_z.gaussian.ratio_5.bin_41
  value: 0.8793316705942232
  stderr: 0.0034005745369932185
- name: density_ratio_z.gaussian.ratio_5.bin_41
  value: 0.8084848156143104
  stderr: 0.007239070220359164
- name: gamma_z.gaussian.ratio_5.bin_42
  value: 0.8759287827964948
  stderr: 0.0030565914087869028
- name: density_ratio_z.gaussian.ratio_5.bin_42
  value: 0.8392624519550957
  stderr: 0.00717776478128134
- name: gamma_z.gaussian.ratio_5.bin_43
  value: 0.8765233885905687
  stderr: 0.003587891503192739
- name: density_ratio_z.gaussian.ratio_5.bin_43
  value: 0.8763622690550659
  stderr: 0.00848627542350712
- name: gamma_z.gaussian.ratio_5.bin_44
  value: 0.8736408559806065
  stderr: 0.0035561125458519406
- name: density_ratio_z.gaussian.ratio_5.bin_44
  value: 0.9203600265025699
  stderr: 0.008183709442045686
- name: gamma_z.gaussian.ratio_5.bin_45
  value: 0.870015476703539
  stderr: 0.0053290154830007925
- name: density_ratio_z.gaussian.ratio_5.bin_45
  value: 0.9709326411775288
  stderr: 0.010414155258070306
- name: gamma_z.gaussian.ratio_5.bin_46
  value: 0.8631145443128102
  stderr: 0.004365065717925752
- name: density_ratio_z.gaussian.ratio_5.bin_46
  value: 1.0215019448800804
  stderr: 0.00840995454418589
- name: gamma_z.gaussian.ratio_5.bin_47
  value: 0.8625789049224304
  stderr: 0.004686313185260699
- name: density_ratio_z.gaussian.ratio_5.bin_47
  value: 1.0660299613975253
  stderr: 0.009973418730970652
- name: gamma_z.gaussian.ratio_5.bin_48
  value: 0.8535336371559824
  stderr: 0.004843927427836579
- name: density_ratio_z.gaussian.ratio_5.bin_48
  value: 1.1257253398975244
  stderr: 0.013524975816634578
- name: gamma_z.gaussian.ratio_5.bin_49
  value: 0.841949105041018
  stderr: 0.00414450052130109
- name: density_ratio_z.gaussian.ratio_5.bin_49
  value: 1.1905659108111042
  stderr: 0.015954312450129824
- name: gamma_z.gaussian.ratio_5.bin_50
  value: 0.8300799920407721
  stderr: 0.003977296944477324
- name: density_ratio_z.gaussian.ratio_5.bin_50
  value: 1.2494619547667731
  stderr: 0.01342058039002623
- name: gamma_z.gaussian.ratio_5.bin_51
  value: 0.8129396742763194
  stderr: 0.005133928497510275
- name: density_ratio_z.gaussian.ratio_5.bin_51
  value: 1.3215973851228004
  stderr: 0.013350733256352778
- name: gamma_z.gaussian.ratio_5.bin_52
  value: 0.794515212518992
  stderr: 0.004217320990421426
- name: density_ratio_z.gaussian.ratio_5.bin_52
  value: 1.3956337027362669
  stderr: 0.016788714217462024
- name: gamma_z.gaussian.ratio_5.bin_53
  value: 0.7763831795149242
  stderr: 0.00414334211587373
- name: density_ratio_z.gaussian.ratio_5.bin_53
  value: 1.473008856295827
  stderr: 0.020112143535001275
- name: gamma_z.gaussian.ratio_5.bin_54
  value: 0.7557979944974987
  stderr: 0.003987508645803468
- name: density_ratio_z.gaussian.ratio_5.bin_54
  value: 1.5555023607382095
  stderr: 0.021858650868588687
- name: gamma_z.gaussian.ratio_5.bin_55
  value: 0.7357664856079942
  stderr: 0.004495416647471457
- name: density_ratio_z.gaussian.ratio_5.bin_55
  value: 1.637878642619293
  stderr: 0.024092350617400216
- name: gamma_z.gaussian.ratio_5.bin_56
  value: 0.7057771495402004
  stderr: 0.005220497590654795
- name: density_ratio_z.gaussian.ratio_5.bin_56
  value: 1.7482078150768885
  stderr: 0.024630124676478175
- name: gamma_z.gaussian.ratio_5.bin_57
  value: 0.6789835913065829
  stderr: 0.004401470925950475
- name: density_ratio_z.gaussian.ratio_5.bin_57
  value: 1.838797828307627
  stderr: 0.027102718332480586
- name: gamma_z.gaussian.ratio_5.bin_58
  value: 0.6446281995120821
  stderr: 0.005457713567283839
- name: density_ratio_z.gaussian.ratio_5.bin_58
  value: 1.9525850801707392
  stderr: 0.029783815552691925
- name: gamma_z.gaussian.ratio_5.bin_59
  value: 0.6049749385482639
  stderr: 0.0031544258082029293
- name: density_ratio_z.gaussian.ratio_5.bin_59
  value: 2.0990351870616157
  stderr: 0.034832119948733954
- name: gamma_z.gaussian.ratio_5.bin_60
  value: 0.5552073225728712
  stderr: 0.003927574635808913
- name: density_ratio_z.gaussian.ratio_5.bin_60
  value: 2.314081078998244
  stderr: 0.04228788077960224
- name: gamma_z.gaussian.ratio_5.bin_61
  value: 0.501090047868126
  stderr: 0.003364531584163619
- name: density_ratio_z.gaussian.ratio_5.bin_61
  value: 2.5695400799114734
  stderr: 0.04600622074546396
- name: gamma_z.gaussian.ratio_5.bin_62
  value: 0.41577791407611114
  stderr: 0.002584238251293062
- name: density_ratio_z.gaussian.ratio_5.bin_62
  value: 3.076957402116532
  stderr: 0.055318750693178
- name: gamma_z.gaussian.ratio_5.bin_63
  value: 0.3264123260875584
  stderr: 0.0028747832419165785
- name: density_ratio_z.gaussian.ratio_5.bin_63
  value: 3.802147713351497
  stderr: 0.08656271517615709
- name: gamma_z.gaussian.ratio_25.bin_0
  value: 0.12415102063514835
  stderr: 0.0008512323668857254
- name: density_ratio_z.gaussian.ratio_25.bin_0
  value: 5.499336956576524
  stderr: 0.06464128698133861
- name: gamma_z.gaussian.ratio_25.bin_1
  value: 0.2166834729697012
  stderr: 0.0017578105329521575
- name: density_ratio_z.gaussian.ratio_25.bin_1
  value: 3.34007738964488
  stderr: 0.032651317831062086
- name: gamma_z.gaussian.ratio_25.bin_2
  value: 0.30901533573050527
  stderr: 0.0017787447236685997
- name: density_ratio_z.gaussian.ratio_25.bin_2
  value: 2.4958595843008826
  stderr: 0.02220770634080919
- name: gamma_z.gaussian.ratio_25.bin_3
  value: 0.3735080979538357
  stderr: 0.002704523173377076
- name: density_ratio_z.gaussian.ratio_25.bin_3
  value: 2.1377572310674195
  stderr: 0.016942660850858215
- name: gamma_z.gaussian.ratio_25.bin_4
  value: 0.4306190202955788
  stderr: 0.003319664192048906
- name: density_ratio_z.gaussian.ratio_25.bin_4
  value: 1.904914831477509
  stderr: 0.015241106679640307
- name: gamma_z.gaussian.ratio_25.bin_5
  value: 0.4824010036514206
  stderr: 0.003025925864143184
- name: density_ratio_z.gaussian.ratio_25.bin_5
  value: 1.7400657193836717
  stderr: 0.011810460408934555
- name: gamma_z.gaussian.ratio_25.bin_6
  value: 0.5268469224807678
  stderr: 0.002881759801267522
- name: density_ratio_z.gaussian.ratio_25.bin_6
  value: 1.600719909591426
  stderr: 0.01183151260353248
- name: gamma_z.gaussian.ratio_25.bin_7
  value: 0.5663521210434054
  stderr: 0.003347579355356488
- name: density_ratio_z.gaussian.ratio_25.bin_7
  value: 1.4957249210290762
  stderr: 0.010587937883567107
- name: gamma_z.gaussian.ratio_25.bin_8
  value: 0.6079745178134468
  stderr: 0.003256185281819838
- name: density_ratio_z.gaussian.ratio_25.bin_8
  value: 1.3962126216008508
  stderr: 0.010281392297357176
- name: gamma_z.gaussian.ratio_25.bin_9
  value: 0.6376118787704648
  stderr: 0.003461598183256187
- name: density_ratio_z.gaussian.ratio_25.bin_9
  value: 1.3172095022345274
  stderr: 0.0071960038317778465
- name: gamma_z.gaussian.ratio_25.bin_10
  value: 0.6618832434718577
  stderr: 0.0032920214574717545
- name: density_ratio_z.gaussian.ratio_25.bin_10
  value: 1.2542249722865795
  stderr: 0.007084261694951698
- name: gamma_z.gaussian.ratio_25.bin_11
  value: 0.6919067403236954
  stderr: 0.0047496102280730436
- name: density_ratio_z.gaussian.ratio_25.bin_11
  value: 1.1737522866564267
  stderr: 0.009050150229240548
- name: gamma_z.gaussian.ratio_25.bin_12
  value: 0.7214432678707099
  stderr: 0.0031031445660711088
- name: density_ratio_z.gaussian.ratio_25.bin_12
  value: 1.1021916679232886
  stderr: 0.007920415125951
- name: gamma_z.gaussian.ratio_25.bin_13
  value: 0.7404942448476236
  stderr: 0.003516222854548386
- name: density_ratio_z.gaussian.ratio_25.bin_13
  value: 1.0480572714170302
  stderr: 0.0055150749921559755
- name: gamma_z.gaussian.ratio_25.bin_14
  value: 0.7561702499979834
  stderr: 0.004193136427673522
- name: density_ratio_z.gaussian.ratio_25.bin_14
  value: 1.0080014155746626
  stderr: 0.006541668442018538
- name: gamma_z.gaussian.ratio_25.bin_15
  value: 0.7661844733500863
  stderr: 0.004389070329480789
- name: density_ratio_z.gaussian.ratio_25.bin_15
  value: 0.9702171449003781
  stderr: 0.007540355925168485
- name: gamma_z.gaussian.ratio_25.bin_16
  value: 0.7818131984664425
  stderr: 0.004032159225166968
- name: density_ratio_z.gaussian.ratio_25.bin_16
  value: 0.9353412851976555
  stderr: 0.0052780774868626265
- name: gamma_z.gaussian.ratio_25.bin_17
  value: 0.7901923230098377
  stderr: 0.0031023215089296843
- name: density_ratio_z.gaussian.ratio_25.bin_17
  value: 0.9035013998072043
  stderr: 0.004909673194294711
- name: gamma_z.gaussian.ratio_25.bin_18
  value: 0.7993409837623787
  stderr: 0.003054632662890201
- name: density_ratio_z.gaussian.ratio_25.bin_18
  value: 0.8711451532079642
  stderr: 0.00490181784709718
- name: gamma_z.gaussian.ratio_25.bin_19
  value: 0.8087252284965278
  stderr: 0.003793642226727168
- name: density_ratio_z.gaussian.ratio_25.bin_19
  value: 0.8375886994185182
  stderr: 0.0054081649848365864
- name: gamma_z.gaussian.ratio_25.bin_20
  value: 0.8124998239078015
  stderr: 0.004646411949515088
- name: density_ratio_z.gaussian.ratio_25.bin_20
  value: 0.8104885813801371
  stderr: 0.005458138039200482
- name: gamma_z.gaussian.ratio_25.bin_21
  value: 0.8155103957593948
  stderr: 0.0035310103882947867
- name: density_ratio_z.gaussian.ratio_25.bin_21
  value: 0.7880261512904536
  stderr: 0.004652314289649323
- name: gamma_z.gaussian.ratio_25.bin_22
  value: 0.820977181646249
  stderr: 0.004530810861454208
- name: density_ratio_z.gaussian.ratio_25.bin_22
  value: 0.7636336271823322
  stderr: 0.005120295466325417
- name: gamma_z.gaussian.ratio_25.bin_23
  value: 0.8259384493722239
  stderr: 0.0038227795059499812
- name: density_ratio_z.gaussian.ratio_25.bin_23
  value: 0.7395440251484736
  stderr: 0.006031136922270984
- name: gamma_z.gaussian.ratio_25.bin_24
  value: 0.827612430352153
  stderr: 0.003058485698022786
- name: density_ratio_z.gaussian.ratio_25.bin_24
  value: 0.7258106687765136
  stderr: 0.005187286740290536
- name: gamma_z.gaussian.ratio_25.bin_25
  value: 0.8299891464396872
  stderr: 0.003230561859466772
- name: density_ratio_z.gaussian.ratio_25.bin_25
  value: 0.7097079651729002
  stderr: 0.004652928569431157
- name: gamma_z.gaussian.ratio_25.bin_26
  value: 0.826233199444628
  stderr: 0.0037593116886105037
- name: density_ratio_z.gaussian.ratio_25.bin_26
  value: 0.6976714720523444
  stderr: 0.0042808866786817985
- name: gamma_z.gaussian.ratio_25.bin_27
  value: 0.8282848867985563
  stderr: 0.003790772342699927
- name: density_ratio_z.gaussian.ratio_25.bin_27
  value: 0.6826685080650086
  stderr: 0.005441153546567095
- name: gamma_z.gaussian.ratio_25.bin_28
  value: 0.8276233049060994
  stderr: 0.003544564897437033
- name: density_ratio_z.gaussian.ratio_25.bin_28
  value: 0.6714941035586123
  stderr: 0.005980008625522292
- name: gamma_z.gaussian.ratio_25.bin_29
  value: 0.8256190716081351
  stderr: 0.003750884098892231
- name: density_ratio_z.gaussian.ratio_25.bin_29
  value: 0.6695758869338476
  stderr: 0.006322997293214245
- name: gamma_z.gaussian.ratio_25.bin_30
  value: 0.8251307972759236
  stderr: 0.0033146572345137985
- name: density_ratio_z.gaussian.ratio_25.bin_30
  value: 0.6630245431885392
  stderr: 0.0065257789085317415
- name: gamma_z.gaussian.ratio_25.bin_31
  value: 0.8251137363938092
  stderr: 0.0036091118144893574
- name: density_ratio_z.gaussian.ratio_25.bin_31
  value: 0.6616342423648777
  stderr: 0.00580134436003692
- name: gamma_z.gaussian.ratio_25.bin_32
  value: 0.8236475463184442
  stderr: 0.004082329639600673
- name: density_ratio_z.gaussian.ratio_25.bin_32
  value: 0.6649823695403345
  stderr: 0.006032667887046992
- name: gamma_z.gaussian.ratio_25.bin_33
  value: 0.8254840875865959
  stderr: 0.003956369320827252
- name: density_ratio_z.gaussian.ratio_25.bin_33
  value: 0.666684758837219
  stderr: 0.004397382790241174
- name: gamma_z.gaussian.ratio_25.bin_34
  value: 0.825928380005342
  stderr: 0.0032343138421809903
- name: density_ratio_z.gaussian.ratio_25.bin_34
  value: 0.6738923269392748
  stderr: 0.0034105639969735646
- name: gamma_z.gaussian.ratio_25.bin_35
  value: 0.8259675230798065
  stderr: 0.004038838485265969
- name: density_ratio_z.gaussian.ratio_25.bin_35
  value: 0.6763402443756168
  stderr: 0.002974971940200059
- name: gamma_z.gaussian.ratio_25.bin_36
  value: 0.8274312408199502
  stderr: 0.0035323184823213456
- name: density_ratio_z.gaussian.ratio_25.bin_36
  value: 0.6868120202904014
  stderr: 0.002933535937273293
- name: gamma_z.gaussian.ratio_25.bin_37
  value: 0.8250762636214881
  stderr: 0.003051610479444411
- name: density_ratio_z.gaussian.ratio_25.bin_37
  value: 0.6997213272104855
  stderr: 0.004724889260238967
- name: gamma_z.gaussian.ratio_25.bin_38
  value: 0.8264027133065606
  stderr: 0.003454465558859724
- name: density_ratio_z.gaussian.ratio_25.bin_38
  value: 0.7163750621415587
  stderr: 0.00483626108578148
- name: gamma_z.gaussian.ratio_25.bin_39
  value: 0.8263967565877879
  stderr: 0.0033163407874434976
- name: density_ratio_z.gaussian.ratio_25.bin_39
  value: 0.7300153072268865
  stderr: 0.004236905086475468
- name: gamma_z.gaussian.ratio_25.bin_40
  value: 0.8270759455539292
  stderr: 0.0031684596039474786
- name: density_ratio_z.gaussian.ratio_25.bin_40
  value: 0.7425258155792599
  stderr: 0.004109787326560357
- name: gamma_z.gaussian.ratio_25.bin_41
  value: 0.8268084007686427
  stderr: 0.002554966988572229
- name: density_ratio_z.gaussian.ratio_25.bin_41
  value: 0.7535896698456583
  stderr: 0.004601092051051496
- name: gamma_z.gaussian.ratio_25.bin_42
  value: 0.8223860048061609
  stderr: 0.0037363280229497867
- name: density_ratio_z.gaussian.ratio_25.bin_42
  value: 0.7754736123097312
  stderr: 0.005536551279045906
- name: gamma_z.gaussian.ratio_25.bin_43
  value: 0.8195515363096856
  stderr: 0.003313984397841165
- name: density_ratio_z.gaussian.ratio_25.bin_43
  value: 0.8022660947587336
  stderr: 0.0055545291828310835
- name: gamma_z.gaussian.ratio_25.bin_44
  value: 0.8211839858289814
  stderr: 0.0038922438344072222
- name: density_ratio_z.gaussian.ratio_25.bin_44
  value: 0.8267135729773554
  stderr: 0.00681022593416018
- name: gamma_z.gaussian.ratio_25.bin_45
  value: 0.8128103727388322
  stderr: 0.004811805155983628
- name: density_ratio_z.gaussian.ratio_25.bin_45
  value: 0.8574921088935605
  stderr: 0.007372809499865033
- name: gamma_z.gaussian.ratio_25.bin_46
  value: 0.7976782480148256
  stderr: 0.0034458772655195495
- name: density_ratio_z.gaussian.ratio_25.bin_46
  value: 0.8923839424967668
  stderr: 0.0060501192221660074
- name: gamma_z.gaussian.ratio_25.bin_47
  value: 0.7838677276638754
  stderr: 0.002606486887608264
- name: density_ratio_z.gaussian.ratio_25.bin_47
  value: 0.9323289764096881
  stderr: 0.005287466835425802
- name: gamma_z.gaussian.ratio_25.bin_48
  value: 0.7674698746961125
  stderr: 0.003660251944790779
- name: density_ratio_z.gaussian.ratio_25.bin_48
  value: 0.9716201824142588
  stderr: 0.006756232736038803
- name: gamma_z.gaussian.ratio_25.bin_49
  value: 0.7540490383233075
  stderr: 0.0034635581133976166
- name: density_ratio_z.gaussian.ratio_25.bin_49
  value: 1.0157106686049753
  stderr: 0.007742872743494197
- name: gamma_z.gaussian.ratio_25.bin_50
  value: 0.7379885950797058
  stderr: 0.003630524931997303
- name: density_ratio_z.gaussian.ratio_25.bin_50
  value: 1.0669137305472989
  stderr: 0.006783522559095587
- name: gamma_z.gaussian.ratio_25.bin_51
  value: 0.712140025769389
  stderr: 0.004502006053518822
- name: density_ratio_z.gaussian.ratio_25.bin_51
  value: 1.122499393051266
  stderr: 0.010541292724514735
- name: gamma_z.gaussian.ratio_25.bin_52
  value: 0.68486540859287
  stderr: 0.004944813633659633
- name: density_ratio_z.gaussian.ratio_25.bin_52
  value: 1.1926891712780654
  stderr: 0.011708286123116004
- name: gamma_z.gaussian.ratio_25.bin_53
  value: 0.6604823593798651
  stderr: 0.003907395464512363
- name: density_ratio_z.gaussian.ratio_25.bin_53
  value: 1.2523069401052145
  stderr: 0.013024775728248653
- name: gamma_z.gaussian.ratio_25.bin_54
  value: 0.6347179184294072
  stderr: 0.00363452492513799
- name: density_ratio_z.gaussian.ratio_25.bin_54
  value: 1.3229926708582693
  stderr: 0.01521105828989571
- name: gamma_z.gaussian.ratio_25.bin_55
  value: 0.5998934296496783
  stderr: 0.003657758943401362
- name: density_ratio_z.gaussian.ratio_25.bin_55
  value: 1.4052039785123362
  stderr: 0.014356273561407694
- name: gamma_z.gaussian.ratio_25.bin_56
  value: 0.5649153606359594
  stderr: 0.0038481819063026067
- name: density_ratio_z.gaussian.ratio_25.bin_56
  value: 1.4961339484581506
  stderr: 0.01590501996477356
- name: gamma_z.gaussian.ratio_25.bin_57
  value: 0.5275756131590721
  stderr: 0.0031622319682883906
- name: density_ratio_z.gaussian.ratio_25.bin_57
  value: 1.595460821882811
  stderr: 0.015259763276028699
- name: gamma_z.gaussian.ratio_25.bin_58
  value: 0.48269122313491886
  stderr: 0.004130117411362083
- name: density_ratio_z.gaussian.ratio_25.bin_58
  value: 1.7318603253270304
  stderr: 0.017897195043268494
- name: gamma_z.gaussian.ratio_25.bin_59
  value: 0.4306902936186951
  stderr: 0.003357815890401638
- name: density_ratio_z.gaussian.ratio_25.bin_59
  value: 1.9056622900129612
  stderr: 0.023338843840964105
- name: gamma_z.gaussian.ratio_25.bin_60
  value: 0.3747878967793227
  stderr: 0.003356384519398237
- name: density_ratio_z.gaussian.ratio_25.bin_60
  value: 2.1295710455599717
  stderr: 0.022510710678931702
- name: gamma_z.gaussian.ratio_25.bin_61
  value: 0.30727278837912464
  stderr: 0.0025675141116057957
- name: density_ratio_z.gaussian.ratio_25.bin_61
  value: 2.503018741557695
  stderr: 0.028233582034077723
- name: gamma_z.gaussian.ratio_25.bin_62
  value: 0.2139939353020469
  stderr: 0.0015595535022902849
- name: density_ratio_z.gaussian.ratio_25.bin_62
  value: 3.3372177650198185
  stderr: 0.04380822825689309
- name: gamma_z.gaussian.ratio_25.bin_63
  value: 0.12231404365524702
  stderr: 0.0011542122817703449
- name: density_ratio_z.gaussian.ratio_25.bin_63
  value: 5.465299487156921
  stderr: 0.08375919562316282
- name: bulk_gamma.maxwell.ratio_1
  value: 0.9263067181275962
  stderr: 0.0015944088648215892
  headline: true
- name: centre_gamma.maxwell.ratio_1
  value: 0.8758442540886837
  stderr: 0.002082432539851384
  headline: true
- name: pooled_central_gamma.maxwell.ratio_1
  value: 0.9801540587672568
  stderr: 0.0019668379696220627
- name: stationarity_z.bulk_gamma.maxwell.ratio_1
  value: -0.16512655787472935
  stderr: 1.0
- name: stationarity_z.centre_gamma.maxwell.ratio_1
  value: -0.9543856924142528
  stderr: 1.0
- name: stationarity_z.wall_gamma.maxwell.ratio_1
  value: -1.1069455637963503
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.maxwell.ratio_1
  value: 0.2826595214045627
  stderr: 1.0
- name: emission_energy_over_heating.a.maxwell.ratio_1
  value: 2.9926512327168124
  stderr: 0.005901693851317478
- name: wall_power.a.maxwell.ratio_1
  value: 2.9296091654781304
  stderr: 0.011694509957181
- name: emission_energy_over_heating.b.maxwell.ratio_1
  value: 2.9902912173947813
  stderr: 0.009747410609225939
- name: wall_power.b.maxwell.ratio_1
  value: 0.5694743068659677
  stderr: 0.00488510511555822
- name: emission_energy_over_heating_exact.maxwell.ratio_1
  value: 3.0
  stderr: 0.0
- name: wall_gamma.maxwell.ratio_1
  value: 0.9690606546573751
  stderr: 0.004967055299291934
  headline: true
- name: bulk_dome.maxwell.ratio_1
  value: -0.05550457243891205
  stderr: 0.0019883218621506746
- name: wall_to_bulk_change.maxwell.ratio_1
  value: -0.04275393652977888
  stderr: 0.005059758680090323
- name: bulk_dome_over_wall_change.maxwell.ratio_1
  value: 1.29823302703956
  stderr: 0.16058281443936448
- name: wall_nearer_heating_ratio_than_bulk.maxwell.ratio_1
  value: 0.04275393652977888
  stderr: 0.005059758680090323
- name: wall_density_ratio.maxwell.ratio_1
  value: 2.380566722004066
  stderr: 0.01902340187315472
- name: centre_density_ratio.maxwell.ratio_1
  value: 0.6455687770219997
  stderr: 0.003427151018459049
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_1
  value: 0.009558371260054987
  stderr: 0.002515263486600718
  headline: true
- name: bulk_gamma.maxwell.ratio_5
  value: 0.8742007710607377
  stderr: 0.0014292302769079435
  headline: true
- name: centre_gamma.maxwell.ratio_5
  value: 0.8583182862019817
  stderr: 0.0032134233796466175
  headline: true
- name: pooled_central_gamma.maxwell.ratio_5
  value: 0.9070376664850995
  stderr: 0.0017876651388562825
- name: stationarity_z.bulk_gamma.maxwell.ratio_5
  value: -1.6357533111897975
  stderr: 1.0
- name: stationarity_z.centre_gamma.maxwell.ratio_5
  value: -0.9466335925205823
  stderr: 1.0
- name: stationarity_z.wall_gamma.maxwell.ratio_5
  value: -0.23725652395240074
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.maxwell.ratio_5
  value: 0.15617357486437994
  stderr: 1.0
- name: emission_energy_over_heating.a.maxwell.ratio_5
  value: 2.9981973222687843
  stderr: 0.0031958387486082022
- name: wall_power.a.maxwell.ratio_5
  value: 2.683339214837939
  stderr: 0.010355037051572848
- name: emission_energy_over_heating.b.maxwell.ratio_5
  value: 2.998000750937481
  stderr: 0.015882488911765337
- name: wall_power.b.maxwell.ratio_5
  value: 5.4892070194242395
  stderr: 0.04679595141222658
- name: emission_energy_over_heating_exact.maxwell.ratio_5
  value: 3.0
  stderr: 0.0
- name: wall_gamma.maxwell.ratio_5
  value: 0.3836354909907406
  stderr: 0.002461095658274291
  headline: true
- name: bulk_dome.maxwell.ratio_5
  value: -0.013933962715414805
  stderr: 0.0021920417808467727
- name: wall_to_bulk_change.maxwell.ratio_5
  value: 0.49056528006999706
  stderr: 0.0026285461561289993
- name: bulk_dome_over_wall_change.maxwell.ratio_5
  value: -0.028403890942764267
  stderr: 0.004515865032897922
- name: wall_nearer_heating_ratio_than_bulk.maxwell.ratio_5
  value: 0.490565280069997
  stderr: 0.0026285461561290895
- name: wall_density_ratio.maxwell.ratio_5
  value: 3.777120830301756
  stderr: 0.03224803297972692
- name: centre_density_ratio.maxwell.ratio_5
  value: 0.650882268350654
  stderr: 0.004802352927520031
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_5
  value: 0.006049050800741473
  stderr: 0.002365648223058382
  headline: true
- name: bulk_gamma.maxwell.ratio_25
  value: 0.819273203710313
  stderr: 0.0014004445208505795
  headline: true
- name: centre_gamma.maxwell.ratio_25
  value: 0.8307273940854727
  stderr: 0.0021791291288356333
  headline: true
- name: pooled_central_gamma.maxwell.ratio_25
  value: 0.8313985364559201
  stderr: 0.0015147164064546177
- name: stationarity_z.bulk_gamma.maxwell.ratio_25
  value: 2.019196984726527
  stderr: 1.0
- name: stationarity_z.centre_gamma.maxwell.ratio_25
  value: 0.23175967248180082
  stderr: 1.0
- name: stationarity_z.wall_gamma.maxwell.ratio_25
  value: 1.4465098827763563
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.maxwell.ratio_25
  value: -0.8623171865092649
  stderr: 1.0
- name: emission_energy_over_heating.a.maxwell.ratio_25
  value: 3.0019111794628732
  stderr: 0.0035044191038074144
- name: wall_power.a.maxwell.ratio_25
  value: -11.310419664882938
  stderr: 0.14886061842125306
- name: emission_energy_over_heating.b.maxwell.ratio_25
  value: 2.992328828010196
  stderr: 0.011410686505119182
- name: wall_power.b.maxwell.ratio_25
  value: 71.11387902660708
  stderr: 0.6357878719479547
- name: emission_energy_over_heating_exact.maxwell.ratio_25
  value: 3.0
  stderr: 0.0
- name: wall_gamma.maxwell.ratio_25
  value: 0.15710208403729395
  stderr: 0.0007207656476694331
  headline: true
- name: bulk_dome.maxwell.ratio_25
  value: 0.022373064847546864
  stderr: 0.0018198777446467947
- name: wall_to_bulk_change.maxwell.ratio_25
  value: 0.662171119673019
  stderr: 0.0016526688999124917
- name: bulk_dome_over_wall_change.maxwell.ratio_25
  value: 0.03378743678612065
  stderr: 0.002753409317734395
- name: wall_nearer_heating_ratio_than_bulk.maxwell.ratio_25
  value: 0.662171119673019
  stderr: 0.0016526688999124698
- name: wall_density_ratio.maxwell.ratio_25
  value: 5.193476337218666
  stderr: 0.018399609224890843
- name: centre_density_ratio.maxwell.ratio_25
  value: 0.6581541220502111
  stderr: 0.004254924527471275
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_25
  value: 0.0008888008774770029
  stderr: 0.002271443453733534
  headline: true
- name: bulk_gamma_spread.maxwell.ratio_5_minus_ratio_1
  value: -0.05210594706685856
  stderr: 0.002141223671794244
- name: bulk_gamma_spread.maxwell.ratio_25_minus_ratio_5
  value: -0.0549275673504247
  stderr: 0.002000985767168464
- name: gamma_z.maxwell.ratio_1.bin_0
  value: 0.9754829853980687
  stderr: 0.005744520772550836
- name: density_ratio_z.maxwell.ratio_1.bin_0
  value: 2.3626680451111204
  stderr: 0.03773230904137084
- name: gamma_z.maxwell.ratio_1.bin_1
  value: 0.979573109491203
  stderr: 0.005668351605413887
- name: density_ratio_z.maxwell.ratio_1.bin_1
  value: 2.3194664302946455
  stderr: 0.037942781999226426
- name: gamma_z.maxwell.ratio_1.bin_2
  value: 0.9790428473812833
  stderr: 0.005673498271085914
- name: density_ratio_z.maxwell.ratio_1.bin_2
  value: 2.244077274769086
  stderr: 0.04068418118568107
- name: gamma_z.maxwell.ratio_1.bin_3
  value: 0.9826630125738763
  stderr: 0.005686722207588447
- name: density_ratio_z.maxwell.ratio_1.bin_3
  value: 2.13567760467203
  stderr: 0.03722008088115846
- name: gamma_z.maxwell.ratio_1.bin_4
  value: 0.9801851442210269
  stderr: 0.005100806672303106
- name: density_ratio_z.maxwell.ratio_1.bin_4
  value: 2.066967239657219
  stderr: 0.030656405545211853
- name: gamma_z.maxwell.ratio_1.bin_5
  value: 0.9833495566486442
  stderr: 0.005415831672485197
- name: density_ratio_z.maxwell.ratio_1.bin_5
  value: 1.9844295278887296
  stderr: 0.028570764861329596
- name: gamma_z.maxwell.ratio_1.bin_6
  value: 0.9839200767295292
  stderr: 0.006050254332809674
- name: density_ratio_z.maxwell.ratio_1.bin_6
  value: 1.9207383678169512
  stderr: 0.02452700846108866
- name: gamma_z.maxwell.ratio_1.bin_7
  value: 0.9842497094893573
  stderr: 0.004287670791094948
- name: density_ratio_z.maxwell.ratio_1.bin_7
  value: 1.8330083762591596
  stderr: 0.026315299016453582
- name: gamma_z.maxwell.ratio_1.bin_8
  value: 0.9766696801145867
  stderr: 0.00410546918693947
- name: density_ratio_z.maxwell.ratio_1.bin_8
  value: 1.778170960490396
  stderr: 0.022879027750457203
- name: gamma_z.maxwell.ratio_1.bin_9
  value: 0.9741524110449546
  stderr: 0.003575435477588174
- name: density_ratio_z.maxwell.ratio_1.bin_9
  value: 1.707690362858458
  stderr: 0.022944056745761537
- name: gamma_z.maxwell.ratio_1.bin_10
  value: 0.9773909689995435
  stderr: 0.004344974701215691
- name: density_ratio_z.maxwell.ratio_1.bin_10
  value: 1.627702217192535
  stderr: 0.026716913562456337
- name: gamma_z.maxwell.ratio_1.bin_11
  value: 0.97809454179812
  stderr: 0.004174246449560118
- name: density_ratio_z.maxwell.ratio_1.bin_11
  value: 1.5456309678886186
  stderr: 0.020182978461284154
- name: gamma_z.maxwell.ratio_1.bin_12
  value: 0.9727848533382719
  stderr: 0.005270833629385916
- name: density_ratio_z.maxwell.ratio_1.bin_12
  value: 1.4641346705477893
  stderr: 0.02037544353409604
- name: gamma_z.maxwell.ratio_1.bin_13
  value: 0.9744368423528297
  stderr: 0.004537064980270639
- name: density_ratio_z.maxwell.ratio_1.bin_13
  value: 1.4018737882341514
  stderr: 0.0194937407915804
- name: gamma_z.maxwell.ratio_1.bin_14
  value: 0.9726965060963966
  stderr: 0.004434266989676591
- name: density_ratio_z.maxwell.ratio_1.bin_14
  value: 1.3328139192558268
  stderr: 0.017459327908047842
- name: gamma_z.maxwell.ratio_1.bin_15
  value: 0.9709168145824157
  stderr: 0.004838090039914427
- name: density_ratio_z.maxwell.ratio_1.bin_15
  value: 1.2631472967719783
  stderr: 0.016398933580467595
- name: gamma_z.maxwell.ratio_1.bin_16
  value: 0.9667898139822129
  stderr: 0.004063043305814909
- name: density_ratio_z.maxwell.ratio_1.bin_16
  value: 1.2011369042709095
  stderr: 0.015585770793231654
- name: gamma_z.maxwell.ratio_1.bin_17
  value: 0.9680943583190045
  stderr: 0.00492527444913479
- name: density_ratio_z.maxwell.ratio_1.bin_17
  value: 1.1307283964768973
  stderr: 0.0145489307878119
- name: gamma_z.maxwell.ratio_1.bin_18
  value: 0.9627401765128952
  stderr: 0.005347292880833331
- name: density_ratio_z.maxwell.ratio_1.bin_18
  value: 1.0847238589537787
  stderr: 0.013273950264129402
- name: gamma_z.maxwell.ratio_1.bin_19
  value: 0.9539750957437958
  stderr: 0.005148207647380322
- name: density_ratio_z.maxwell.ratio_1.bin_19
  value: 1.0229017546862873
  stderr: 0.013146495125514204
- name: gamma_z.maxwell.ratio_1.bin_20
  value: 0.9532615637241281
  stderr: 0.004844810966604134
- name: density_ratio_z.maxwell.ratio_1.bin_20
  value: 0.9702690278639869
  stderr: 0.011038711536990183
- name: gamma_z.maxwell.ratio_1.bin_21
  value: 0.9547724745970616
  stderr: 0.003966255300051459
- name: density_ratio_z.maxwell.ratio_1.bin_21
  value: 0.9147649481244663
  stderr: 0.00894551452822883
- name: gamma_z.maxwell.ratio_1.bin_22
  value: 0.9473311246506129
  stderr: 0.004481575072954056
- name: density_ratio_z.maxwell.ratio_1.bin_22
  value: 0.874746682353372
  stderr: 0.007305817059569154
- name: gamma_z.maxwell.ratio_1.bin_23
  value: 0.9358868970524259
  stderr: 0.003861134877755235
- name: density_ratio_z.maxwell.ratio_1.bin_23
  value: 0.8385778274335093
  stderr: 0.006872441923606764
- name: gamma_z.maxwell.ratio_1.bin_24
  value: 0.929405902565885
  stderr: 0.003677372709184685
- name: density_ratio_z.maxwell.ratio_1.bin_24
  value: 0.7988635784432275
  stderr: 0.0066933442135760825
- name: gamma_z.maxwell.ratio_1.bin_25
  value: 0.9180920978251311
  stderr: 0.0036441318241300243
- name: density_ratio_z.maxwell.ratio_1.bin_25
  value: 0.7601395962168558
  stderr: 0.005706025993585713
- name: gamma_z.maxwell.ratio_1.bin_26
  value: 0.9084858106315018
  stderr: 0.003080116976638267
- name: density_ratio_z.maxwell.ratio_1.bin_26
  value: 0.7303646901807296
  stderr: 0.004962143234373559
- name: gamma_z.maxwell.ratio_1.bin_27
  value: 0.8982143975931522
  stderr: 0.0036524397208861194
- name: density_ratio_z.maxwell.ratio_1.bin_27
  value: 0.7058487755880337
  stderr: 0.003999503332776147
- name: gamma_z.maxwell.ratio_1.bin_28
  value: 0.8933808754279504
  stderr: 0.00395245187479118
- name: density_ratio_z.maxwell.ratio_1.bin_28
  value: 0.681074336076136
  stderr: 0.005822307159905895
- name: gamma_z.maxwell.ratio_1.bin_29
  value: 0.8846964520652618
  stderr: 0.0029781110859014343
- name: density_ratio_z.maxwell.ratio_1.bin_29
  value: 0.6652480170796741
  stderr: 0.004927266287445814
- name: gamma_z.maxwell.ratio_1.bin_30
  value: 0.8770651820531893
  stderr: 0.0023752997537985995
- name: density_ratio_z.maxwell.ratio_1.bin_30
  value: 0.6530112702894467
  stderr: 0.004596465399579986
- name: gamma_z.maxwell.ratio_1.bin_31
  value: 0.8734972501696054
  stderr: 0.00260215240576366
- name: density_ratio_z.maxwell.ratio_1.bin_31
  value: 0.646132464792912
  stderr: 0.0037394268241924193
- name: gamma_z.maxwell.ratio_1.bin_32
  value: 0.8761133059151002
  stderr: 0.0029470839996570456
- name: density_ratio_z.maxwell.ratio_1.bin_32
  value: 0.6450056743524836
  stderr: 0.004108744131548614
- name: gamma_z.maxwell.ratio_1.bin_33
  value: 0.8767012782168399
  stderr: 0.003649431341497657
- name: density_ratio_z.maxwell.ratio_1.bin_33
  value: 0.6512673213016977
  stderr: 0.003935560721559185
- name: gamma_z.maxwell.ratio_1.bin_34
  value: 0.8852507236554213
  stderr: 0.004604843195777279
- name: density_ratio_z.maxwell.ratio_1.bin_34
  value: 0.6614682821952794
  stderr: 0.004228714427314944
- name: gamma_z.maxwell.ratio_1.bin_35
  value: 0.8928739024565323
  stderr: 0.003994597860055005
- name: density_ratio_z.maxwell.ratio_1.bin_35
  value: 0.6770076791832943
  stderr: 0.004944658954242009
- name: gamma_z.maxwell.ratio_1.bin_36
  value: 0.9041376901387583
  stderr: 0.0035214787366937826
- name: density_ratio_z.maxwell.ratio_1.bin_36
  value: 0.6944823040697377
  stderr: 0.0048925896067428575
- name: gamma_z.maxwell.ratio_1.bin_37
  value: 0.9092667054846936
  stderr: 0.0038688879946415294
- name: density_ratio_z.maxwell.ratio_1.bin_37
  value: 0.7225255317596634
  stderr: 0.004689581137735876
- name: gamma_z.maxwell.ratio_1.bin_38
  value: 0.9232998710710876
  stderr: 0.0036982658413808865
- name: density_ratio_z.maxwell.ratio_1.bin_38
  value: 0.7448302535163074
  stderr: 0.0055769430499989425
- name: gamma_z.maxwell.ratio_1.bin_39
  value: 0.926389465260132
  stderr: 0.0046392138769264565
- name: density_ratio_z.maxwell.ratio_1.bin_39
  value: 0.785924844519713
  stderr: 0.007982393173688665
- name: gamma_z.maxwell.ratio_1.bin_40
  value: 0.9283815567485931
  stderr: 0.0050227224553286
- name: density_ratio_z.maxwell.ratio_1.bin_40
  value: 0.8299328439610005
  stderr: 0.008196052382670996
- name: gamma_z.maxwell.ratio_1.bin_41
  value: 0.9418973407013932
  stderr: 0.0033017362588234666
- name: density_ratio_z.maxwell.ratio_1.bin_41
  value: 0.8634596901139715
  stderr: 0.009131329575572191
- name: gamma_z.maxwell.ratio_1.bin_42
  value: 0.9482187193001977
  stderr: 0.002918438420911907
- name: density_ratio_z.maxwell.ratio_1.bin_42
  value: 0.9105458910799805
  stderr: 0.008314210373514463
- name: gamma_z.maxwell.ratio_1.bin_43
  value: 0.9521018996914298
  stderr: 0.0023705866771521924
- name: density_ratio_z.maxwell.ratio_1.bin_43
  value: 0.9668694611664991
  stderr: 0.009167453724239641
- name: gamma_z.maxwell.ratio_1.bin_44
  value: 0.9602205407049762
  stderr: 0.003236212597926434
- name: density_ratio_z.maxwell.ratio_1.bin_44
  value: 1.0185516297810318
  stderr: 0.011408332778807673
- name: gamma_z.maxwell.ratio_1.bin_45
  value: 0.9572377091399947
  stderr: 0.003212652418762258
- name: density_ratio_z.maxwell.ratio_1.bin_45
  value: 1.0780289748778322
  stderr: 0.012295492210147708
- name: gamma_z.maxwell.ratio_1.bin_46
  value: 0.9656116490068697
  stderr: 0.005301307790931636
- name: density_ratio_z.maxwell.ratio_1.bin_46
  value: 1.1356810261065495
  stderr: 0.013882317893373597
- name: gamma_z.maxwell.ratio_1.bin_47
  value: 0.9684231496772447
  stderr: 0.004479363404438821
- name: density_ratio_z.maxwell.ratio_1.bin_47
  value: 1.1999872692833085
  stderr: 0.01419128797492305
- name: gamma_z.maxwell.ratio_1.bin_48
  value: 0.9725448301753882
  stderr: 0.004543744607704534
- name: density_ratio_z.maxwell.ratio_1.bin_48
  value: 1.2636187297524553
  stderr: 0.018415568099095572
- name: gamma_z.maxwell.ratio_1.bin_49
  value: 0.9755976070207868
  stderr: 0.004432132992281036
- name: density_ratio_z.maxwell.ratio_1.bin_49
  value: 1.3331009023548819
  stderr: 0.020089889753189653
- name: gamma_z.maxwell.ratio_1.bin_50
  value: 0.9831363227885985
  stderr: 0.005037417686468448
- name: density_ratio_z.maxwell.ratio_1.bin_50
  value: 1.4000908479565333
  stderr: 0.016932179889423055
- name: gamma_z.maxwell.ratio_1.bin_51
  value: 0.9815756640814551
  stderr: 0.005596663243895262
- name: density_ratio_z.maxwell.ratio_1.bin_51
  value: 1.4830093240961748
  stderr: 0.020745579178454987
- name: gamma_z.maxwell.ratio_1.bin_52
  value: 0.9806011396846137
  stderr: 0.005748951630891468
- name: density_ratio_z.maxwell.ratio_1.bin_52
  value: 1.5538727053036565
  stderr: 0.023388654082411465
- name: gamma_z.maxwell.ratio_1.bin_53
  value: 0.9792074617107336
  stderr: 0.005119742226036502
- name: density_ratio_z.maxwell.ratio_1.bin_53
  value: 1.6238454239627027
  stderr: 0.020728554398011714
- name: gamma_z.maxwell.ratio_1.bin_54
  value: 0.9910724321071779
  stderr: 0.003710801989045343
- name: density_ratio_z.maxwell.ratio_1.bin_54
  value: 1.6975528965272837
  stderr: 0.02200641732397923
- name: gamma_z.maxwell.ratio_1.bin_55
  value: 0.9911188158166455
  stderr: 0.00560661738621541
- name: density_ratio_z.maxwell.ratio_1.bin_55
  value: 1.7707375308119184
  stderr: 0.01943773795618391
- name: gamma_z.maxwell.ratio_1.bin_56
  value: 0.9812167587455555
  stderr: 0.006593649696095134
- name: density_ratio_z.maxwell.ratio_1.bin_56
  value: 1.8548889154985126
  stderr: 0.019772051247031373
- name: gamma_z.maxwell.ratio_1.bin_57
  value: 0.9869234157822329
  stderr: 0.005299998528144766
- name: density_ratio_z.maxwell.ratio_1.bin_57
  value: 1.9301609577500725
  stderr: 0.01790082639301305
- name: gamma_z.maxwell.ratio_1.bin_58
  value: 0.9721505263567997
  stderr: 0.005018629245269825
- name: density_ratio_z.maxwell.ratio_1.bin_58
  value: 2.049050784896716
  stderr: 0.02096399218409578
- name: gamma_z.maxwell.ratio_1.bin_59
  value: 0.9769662757838729
  stderr: 0.006131243420208708
- name: density_ratio_z.maxwell.ratio_1.bin_59
  value: 2.107237632095175
  stderr: 0.02189987471025442
- name: gamma_z.maxwell.ratio_1.bin_60
  value: 0.978867151001584
  stderr: 0.0050883032183128875
- name: density_ratio_z.maxwell.ratio_1.bin_60
  value: 2.197196813091462
  stderr: 0.026020194210151816
- name: gamma_z.maxwell.ratio_1.bin_61
  value: 0.980363552195227
  stderr: 0.004747116100601154
- name: density_ratio_z.maxwell.ratio_1.bin_61
  value: 2.2699836498881285
  stderr: 0.020111882299327203
- name: gamma_z.maxwell.ratio_1.bin_62
  value: 0.9752826132610217
  stderr: 0.004848447331770505
- name: density_ratio_z.maxwell.ratio_1.bin_62
  value: 2.3387096600022637
  stderr: 0.023299637720894113
- name: gamma_z.maxwell.ratio_1.bin_63
  value: 0.9626132294571129
  stderr: 0.006603559945840567
- name: density_ratio_z.maxwell.ratio_1.bin_63
  value: 2.3985029246159115
  stderr: 0.027254816531810482
- name: gamma_z.maxwell.ratio_5.bin_0
  value: 0.38141052720455143
  stderr: 0.003812441691229897
- name: density_ratio_z.maxwell.ratio_5.bin_0
  value: 3.74060606531143
  stderr: 0.06529440836450565
- name: gamma_z.maxwell.ratio_5.bin_1
  value: 0.4303623202537528
  stderr: 0.0036957575512942633
- name: density_ratio_z.maxwell.ratio_5.bin_1
  value: 3.3036825669473595
  stderr: 0.04621692924973604
- name: gamma_z.maxwell.ratio_5.bin_2
  value: 0.4936088970740453
  stderr: 0.003586538105805794
- name: density_ratio_z.maxwell.ratio_5.bin_2
  value: 2.8653527909132652
  stderr: 0.03514733739080698
- name: gamma_z.maxwell.ratio_5.bin_3
  value: 0.5509328518307971
  stderr: 0.0030377333792614147
- name: density_ratio_z.maxwell.ratio_5.bin_3
  value: 2.527367774648546
  stderr: 0.03278059760648296
- name: gamma_z.maxwell.ratio_5.bin_4
  value: 0.593339157038123
  stderr: 0.0033826212201044713
- name: density_ratio_z.maxwell.ratio_5.bin_4
  value: 2.3137886317493312
  stderr: 0.03193408410825495
- name: gamma_z.maxwell.ratio_5.bin_5
  value: 0.6334118897035977
  stderr: 0.005085334038291996
- name: density_ratio_z.maxwell.ratio_5.bin_5
  value: 2.1118100009813476
  stderr: 0.030936525993370656
- name: gamma_z.maxwell.ratio_5.bin_6
  value: 0.6704117517016127
  stderr: 0.005612714255560833
- name: density_ratio_z.maxwell.ratio_5.bin_6
  value: 1.9572257552935788
  stderr: 0.02588071247567589
- name: gamma_z.maxwell.ratio_5.bin_7
  value: 0.705833813373036
  stderr: 0.005297281143438103
- name: density_ratio_z.maxwell.ratio_5.bin_7
  value: 1.8215262093717108
  stderr: 0.02524212842680465
- name: gamma_z.maxwell.ratio_5.bin_8
  value: 0.733815465001502
  stderr: 0.00471360354779301
- name: density_ratio_z.maxwell.ratio_5.bin_8
  value: 1.6936676466216793
  stderr: 0.02311096302195927
- name: gamma_z.maxwell.ratio_5.bin_9
  value: 0.7595502913770077
  stderr: 0.004407077789661891
- name: density_ratio_z.maxwell.ratio_5.bin_9
  value: 1.5936535780513432
  stderr: 0.019048427415326728
- name: gamma_z.maxwell.ratio_5.bin_10
  value: 0.7812205097631159
  stderr: 0.003918126305533039
- name: density_ratio_z.maxwell.ratio_5.bin_10
  value: 1.4944831976988235
  stderr: 0.018160190751539126
- name: gamma_z.maxwell.ratio_5.bin_11
  value: 0.8010305835067942
  stderr: 0.003450340841814474
- name: density_ratio_z.maxwell.ratio_5.bin_11
  value: 1.4157833397170874
  stderr: 0.013074437303272231
- name: gamma_z.maxwell.ratio_5.bin_12
  value: 0.8171070256607021
  stderr: 0.004012824259820128
- name: density_ratio_z.maxwell.ratio_5.bin_12
  value: 1.3440357487261547
  stderr: 0.013623118923638562
- name: gamma_z.maxwell.ratio_5.bin_13
  value: 0.8297360587064103
  stderr: 0.0041748818811339315
- name: density_ratio_z.maxwell.ratio_5.bin_13
  value: 1.2705527435250195
  stderr: 0.011798442594831423
- name: gamma_z.maxwell.ratio_5.bin_14
  value: 0.8471713524147354
  stderr: 0.0039055810504533433
- name: density_ratio_z.maxwell.ratio_5.bin_14
  value: 1.2012305393492622
  stderr: 0.009367785371985645
- name: gamma_z.maxwell.ratio_5.bin_15
  value: 0.8589136546194822
  stderr: 0.005051791176850793
- name: density_ratio_z.maxwell.ratio_5.bin_15
  value: 1.1306934055947637
  stderr: 0.009273178714799301
- name: gamma_z.maxwell.ratio_5.bin_16
  value: 0.8676807638793678
  stderr: 0.0033037217937282415
- name: density_ratio_z.maxwell.ratio_5.bin_16
  value: 1.0730759372538872
  stderr: 0.007286648470293901
- name: gamma_z.maxwell.ratio_5.bin_17
  value: 0.8746384407165807
  stderr: 0.004095024935326983
- name: density_ratio_z.maxwell.ratio_5.bin_17
  value: 1.022044941469426
  stderr: 0.005940105262435283
- name: gamma_z.maxwell.ratio_5.bin_18
  value: 0.8761870162049962
  stderr: 0.0035441783451197265
- name: density_ratio_z.maxwell.ratio_5.bin_18
  value: 0.9731605925889981
  stderr: 0.0044689686473934325
- name: gamma_z.maxwell.ratio_5.bin_19
  value: 0.8801367199196694
  stderr: 0.004070892657925051
- name: density_ratio_z.maxwell.ratio_5.bin_19
  value: 0.9257681189121084
  stderr: 0.006192824967561284
- name: gamma_z.maxwell.ratio_5.bin_20
  value: 0.8879283253654248
  stderr: 0.0027718937545355093
- name: density_ratio_z.maxwell.ratio_5.bin_20
  value: 0.8749240905823171
  stderr: 0.0058530959271046535
- name: gamma_z.maxwell.ratio_5.bin_21
  value: 0.8924510557079312
  stderr: 0.0028050535659392395
- name: density_ratio_z.maxwell.ratio_5.bin_21
  value: 0.8358415081216276
  stderr: 0.0050317668579208516
- name: gamma_z.maxwell.ratio_5.bin_22
  value: 0.8835072465732285
  stderr: 0.001929944296123249
- name: density_ratio_z.maxwell.ratio_5.bin_22
  value: 0.8100886457736923
  stderr: 0.00580106768084983
- name: gamma_z.maxwell.ratio_5.bin_23
  value: 0.8771667293210943
  stderr: 0.0023978664482277594
- name: density_ratio_z.maxwell.ratio_5.bin_23
  value: 0.7825629144435451
  stderr: 0.004333386960651009
- name: gamma_z.maxwell.ratio_5.bin_24
  value: 0.8782150260181802
  stderr: 0.0037530147536231863
- name: density_ratio_z.maxwell.ratio_5.bin_24
  value: 0.7501306457187507
  stderr: 0.0043488622460214135
- name: gamma_z.maxwell.ratio_5.bin_25
  value: 0.8757661614289898
  stderr: 0.003937636074137796
- name: density_ratio_z.maxwell.ratio_5.bin_25
  value: 0.7265048266313929
  stderr: 0.0033411356098250284
- name: gamma_z.maxwell.ratio_5.bin_26
  value: 0.8726132882764602
  stderr: 0.0038833261022212335
- name: density_ratio_z.maxwell.ratio_5.bin_26
  value: 0.7038371012717232
  stderr: 0.0025253428299378466
- name: gamma_z.maxwell.ratio_5.bin_27
  value: 0.8685622673708326
  stderr: 0.0032070043089021476
- name: density_ratio_z.maxwell.ratio_5.bin_27
  value: 0.6917002254588244
  stderr: 0.003033386762825139
- name: gamma_z.maxwell.ratio_5.bin_28
  value: 0.8620034580780997
  stderr: 0.0034936420282321544
- name: density_ratio_z.maxwell.ratio_5.bin_28
  value: 0.6843143039709167
  stderr: 0.003790096887046739
- name: gamma_z.maxwell.ratio_5.bin_29
  value: 0.8621238349559405
  stderr: 0.003733860345475082
- name: density_ratio_z.maxwell.ratio_5.bin_29
  value: 0.6701272099440466
  stderr: 0.0035839081348526093
- name: gamma_z.maxwell.ratio_5.bin_30
  value: 0.8628807765108295
  stderr: 0.003935456536989363
- name: density_ratio_z.maxwell.ratio_5.bin_30
  value: 0.6603359896294995
  stderr: 0.004699234473265313
- name: gamma_z.maxwell.ratio_5.bin_31
  value: 0.8559003597954942
  stderr: 0.004247115436407635
- name: density_ratio_z.maxwell.ratio_5.bin_31
  value: 0.65272868970901
  stderr: 0.0052441319955567394
- name: gamma_z.maxwell.ratio_5.bin_32
  value: 0.8559653386417886
  stderr: 0.0042450354550874194
- name: density_ratio_z.maxwell.ratio_5.bin_32
  value: 0.6490398369398755
  stderr: 0.005113223927474783
- name: gamma_z.maxwell.ratio_5.bin_33
  value: 0.8585266698598145
  stderr: 0.004302465008540393
- name: density_ratio_z.maxwell.ratio_5.bin_33
  value: 0.6538967922951162
  stderr: 0.004612805406109872
- name: gamma_z.maxwell.ratio_5.bin_34
  value: 0.8610353339949548
  stderr: 0.00319412488365367
- name: density_ratio_z.maxwell.ratio_5.bin_34
  value: 0.6643272087708674
  stderr: 0.0033659369437220475
- name: gamma_z.maxwell.ratio_5.bin_35
  value: 0.8683329470417847
  stderr: 0.0031407054350587184
- name: density_ratio_z.maxwell.ratio_5.bin_35
  value: 0.6761007760402539
  stderr: 0.0038881613908313293
- name: gamma_z.maxwell.ratio_5.bin_36
  value: 0.8676316716164708
  stderr: 0.0024072312843261795
- name: density_ratio_z.maxwell.ratio_5.bin_36
  value: 0.6973520513134535
  stderr: 0.0037434245276351903
- name: gamma_z.maxwell.ratio_5.bin_37
  value: 0.8713584311623559
  stderr: 0.003155796401422057
- name: density_ratio_z.maxwell.ratio_5.bin_37
  value: 0.7159294513971429
  stderr: 0.004711228180414538
- name: gamma_z.maxwell.ratio_5.bin_38
  value: 0.87520246652654
  stderr: 0.0023626951101611694
- name: density_ratio_z.maxwell.ratio_5.bin_38
  value: 0.7315037358232849
  stderr: 0.0052281262596256374
- name: gamma_z.maxwell.ratio_5.bin_39
  value: 0.879622603969946
  stderr: 0.00342036617891631
- name: density_ratio_z.maxwell.ratio_5.bin_39
  value: 0.75911815487563
  stderr: 0.004307924228955603
- name: gamma_z.maxwell.ratio_5.bin_40
  value: 0.8840372931455959
  stderr: 0.0023168093996092536
- name: density_ratio_z.maxwell.ratio_5.bin_40
  value: 0.7872084698611495
  stderr: 0.004776405397909124
- name: gamma_z.maxwell.ratio_5.bin_41
  value: 0.8842604419611526
  stderr: 0.0026983413194371785
- name: density_ratio_z.maxwell.ratio_5.bin_41
  value: 0.8267149260284471
  stderr: 0.008379687026667802
- name: gamma_z.maxwell.ratio_5.bin_42
  value: 0.8895104144112796
  stderr: 0.004614790184738857
- name: density_ratio_z.maxwell.ratio_5.bin_42
  value: 0.8609870250884791
  stderr: 0.00902019854275069
- name: gamma_z.maxwell.ratio_5.bin_43
  value: 0.8854105397956075
  stderr: 0.0030291678405424283
- name: density_ratio_z.maxwell.ratio_5.bin_43
  value: 0.9065388292793618
  stderr: 0.0074941824873660835
- name: gamma_z.maxwell.ratio_5.bin_44
  value: 0.8894149364411532
  stderr: 0.003983096803790164
- name: density_ratio_z.maxwell.ratio_5.bin_44
  value: 0.9495089518809909
  stderr: 0.008330573517004735
- name: gamma_z.maxwell.ratio_5.bin_45
  value: 0.882240779005357
  stderr: 0.005091965504217357
- name: density_ratio_z.maxwell.ratio_5.bin_45
  value: 1.0025497718544953
  stderr: 0.008722942832865285
- name: gamma_z.maxwell.ratio_5.bin_46
  value: 0.8745034178069069
  stderr: 0.006581500793934435
- name: density_ratio_z.maxwell.ratio_5.bin_46
  value: 1.0518903438786669
  stderr: 0.010699308916687703
- name: gamma_z.maxwell.ratio_5.bin_47
  value: 0.8696099184397744
  stderr: 0.004174682386666547
- name: density_ratio_z.maxwell.ratio_5.bin_47
  value: 1.1074890404779667
  stderr: 0.011211201961117802
- name: gamma_z.maxwell.ratio_5.bin_48
  value: 0.861595301235526
  stderr: 0.004045107282912031
- name: density_ratio_z.maxwell.ratio_5.bin_48
  value: 1.1676072654408391
  stderr: 0.011407970387105643
- name: gamma_z.maxwell.ratio_5.bin_49
  value: 0.8440384129069115
  stderr: 0.005389202235492513
- name: density_ratio_z.maxwell.ratio_5.bin_49
  value: 1.2474806329520642
  stderr: 0.011717149773624704
- name: gamma_z.maxwell.ratio_5.bin_50
  value: 0.8360824345582439
  stderr: 0.004731671678947429
- name: density_ratio_z.maxwell.ratio_5.bin_50
  value: 1.3185521641676212
  stderr: 0.014026981298196482
- name: gamma_z.maxwell.ratio_5.bin_51
  value: 0.8216839296745492
  stderr: 0.005616949412943177
- name: density_ratio_z.maxwell.ratio_5.bin_51
  value: 1.3988981428791287
  stderr: 0.01391853099967521
- name: gamma_z.maxwell.ratio_5.bin_52
  value: 0.8013434134686082
  stderr: 0.006318842021450991
- name: density_ratio_z.maxwell.ratio_5.bin_52
  value: 1.479388662403519
  stderr: 0.015742937016007305
- name: gamma_z.maxwell.ratio_5.bin_53
  value: 0.7792836424155664
  stderr: 0.005004202864652929
- name: density_ratio_z.maxwell.ratio_5.bin_53
  value: 1.5633122884203092
  stderr: 0.013914827673735152
- name: gamma_z.maxwell.ratio_5.bin_54
  value: 0.7524290528536207
  stderr: 0.0035843984557409024
- name: density_ratio_z.maxwell.ratio_5.bin_54
  value: 1.6700312675921922
  stderr: 0.015367021809058141
- name: gamma_z.maxwell.ratio_5.bin_55
  value: 0.729672230677792
  stderr: 0.004219873727789364
- name: density_ratio_z.maxwell.ratio_5.bin_55
  value: 1.7842241166389428
  stderr: 0.020131139555987367
- name: gamma_z.maxwell.ratio_5.bin_56
  value: 0.703557800849243
  stderr: 0.0046554514319902774
- name: density_ratio_z.maxwell.ratio_5.bin_56
  value: 1.8776394392839333
  stderr: 0.025941892308826812
- name: gamma_z.maxwell.ratio_5.bin_57
  value: 0.669075496185983
  stderr: 0.005415100198333604
- name: density_ratio_z.maxwell.ratio_5.bin_57
  value: 2.020334984567436
  stderr: 0.023232549172273964
- name: gamma_z.maxwell.ratio_5.bin_58
  value: 0.6350853528529147
  stderr: 0.0051778680263758975
- name: density_ratio_z.maxwell.ratio_5.bin_58
  value: 2.1913673275090964
  stderr: 0.02475709295905693
- name: gamma_z.maxwell.ratio_5.bin_59
  value: 0.5960996010852115
  stderr: 0.0035640176267065856
- name: density_ratio_z.maxwell.ratio_5.bin_59
  value: 2.371678697259765
  stderr: 0.024360157786498058
- name: gamma_z.maxwell.ratio_5.bin_60
  value: 0.5486032685866256
  stderr: 0.003304506382410264
- name: density_ratio_z.maxwell.ratio_5.bin_60
  value: 2.6070572422276657
  stderr: 0.03336667098240269
- name: gamma_z.maxwell.ratio_5.bin_61
  value: 0.5016516537950314
  stderr: 0.003404760679239824
- name: density_ratio_z.maxwell.ratio_5.bin_61
  value: 2.9065374638937245
  stderr: 0.03038904852655214
- name: gamma_z.maxwell.ratio_5.bin_62
  value: 0.43121462583119524
  stderr: 0.0022789847715185374
- name: density_ratio_z.maxwell.ratio_5.bin_62
  value: 3.3778197963639376
  stderr: 0.05623855626722577
- name: gamma_z.maxwell.ratio_5.bin_63
  value: 0.3859460585352947
  stderr: 0.002802134050806949
- name: density_ratio_z.maxwell.ratio_5.bin_63
  value: 3.813996792140418
  stderr: 0.06241713533921333
- name: gamma_z.maxwell.ratio_25.bin_0
  value: 0.15737420429996507
  stderr: 0.0009397303877341694
- name: density_ratio_z.maxwell.ratio_25.bin_0
  value: 5.112809566362653
  stderr: 0.030778783688030668
- name: gamma_z.maxwell.ratio_25.bin_1
  value: 0.21108002131289444
  stderr: 0.0011046411295591715
- name: density_ratio_z.maxwell.ratio_25.bin_1
  value: 3.705089220422185
  stderr: 0.021540813045695106
- name: gamma_z.maxwell.ratio_25.bin_2
  value: 0.28927147436665096
  stderr: 0.0019902068497724694
- name: density_ratio_z.maxwell.ratio_25.bin_2
  value: 2.782541968181493
  stderr: 0.02234442439405502
- name: gamma_z.maxwell.ratio_25.bin_3
  value: 0.34941490761772986
  stderr: 0.002792199280235173
- name: density_ratio_z.maxwell.ratio_25.bin_3
  value: 2.3866344003272415
  stderr: 0.019617952288605932
- name: gamma_z.maxwell.ratio_25.bin_4
  value: 0.402522923904126
  stderr: 0.0028810595851298283
- name: density_ratio_z.maxwell.ratio_25.bin_4
  value: 2.1021217198046416
  stderr: 0.01748488269963998
- name: gamma_z.maxwell.ratio_25.bin_5
  value: 0.45061643928890327
  stderr: 0.00249938644053247
- name: density_ratio_z.maxwell.ratio_25.bin_5
  value: 1.8939109275225212
  stderr: 0.017335259254456174
- name: gamma_z.maxwell.ratio_25.bin_6
  value: 0.49745831510275335
  stderr: 0.0032844721553133968
- name: density_ratio_z.maxwell.ratio_25.bin_6
  value: 1.7180347013474897
  stderr: 0.013780701908315967
- name: gamma_z.maxwell.ratio_25.bin_7
  value: 0.5389413130487614
  stderr: 0.003118596091057492
- name: density_ratio_z.maxwell.ratio_25.bin_7
  value: 1.579490669837685
  stderr: 0.013260847187253427
- name: gamma_z.maxwell.ratio_25.bin_8
  value: 0.5785403480086667
  stderr: 0.004073954664116072
- name: density_ratio_z.maxwell.ratio_25.bin_8
  value: 1.478213555530197
  stderr: 0.013916134399566979
- name: gamma_z.maxwell.ratio_25.bin_9
  value: 0.6102299498285704
  stderr: 0.0033990359027853555
- name: density_ratio_z.maxwell.ratio_25.bin_9
  value: 1.3831523299361346
  stderr: 0.009787140347066996
- name: gamma_z.maxwell.ratio_25.bin_10
  value: 0.6404587271338779
  stderr: 0.0036873920822609965
- name: density_ratio_z.maxwell.ratio_25.bin_10
  value: 1.2948315723334904
  stderr: 0.009083982896304356
- name: gamma_z.maxwell.ratio_25.bin_11
  value: 0.6701148763542282
  stderr: 0.0036635680154975298
- name: density_ratio_z.maxwell.ratio_25.bin_11
  value: 1.223163174213192
  stderr: 0.006691918925546101
- name: gamma_z.maxwell.ratio_25.bin_12
  value: 0.7029824621015925
  stderr: 0.0023557145802910492
- name: density_ratio_z.maxwell.ratio_25.bin_12
  value: 1.1455735235393472
  stderr: 0.005977163835174777
- name: gamma_z.maxwell.ratio_25.bin_13
  value: 0.7252161941372222
  stderr: 0.0029569823609343236
- name: density_ratio_z.maxwell.ratio_25.bin_13
  value: 1.0788052007461473
  stderr: 0.005916732767483129
- name: gamma_z.maxwell.ratio_25.bin_14
  value: 0.7472330318758044
  stderr: 0.0031989026922404876
- name: density_ratio_z.maxwell.ratio_25.bin_14
  value: 1.0263316119315946
  stderr: 0.006386589322036178
- name: gamma_z.maxwell.ratio_25.bin_15
  value: 0.7626387189751884
  stderr: 0.0038424761936696095
- name: density_ratio_z.maxwell.ratio_25.bin_15
  value: 0.9858008005011001
  stderr: 0.006307224585882368
- name: gamma_z.maxwell.ratio_25.bin_16
  value: 0.7770657792769428
  stderr: 0.003266280632963571
- name: density_ratio_z.maxwell.ratio_25.bin_16
  value: 0.9433857514781226
  stderr: 0.0055169719319943505
- name: gamma_z.maxwell.ratio_25.bin_17
  value: 0.7916115331300883
  stderr: 0.0043518016705993345
- name: density_ratio_z.maxwell.ratio_25.bin_17
  value: 0.904805727994597
  stderr: 0.0065421181607663165
- name: gamma_z.maxwell.ratio_25.bin_18
  value: 0.7996390704713924
  stderr: 0.003372015620126959
- name: density_ratio_z.maxwell.ratio_25.bin_18
  value: 0.8691558932067782
  stderr: 0.005701768484523869
- name: gamma_z.maxwell.ratio_25.bin_19
  value: 0.8061911030796013
  stderr: 0.003253435721123552
- name: density_ratio_z.maxwell.ratio_25.bin_19
  value: 0.8410801375579177
  stderr: 0.005421965573109493
- name: gamma_z.maxwell.ratio_25.bin_20
  value: 0.8162597548337728
  stderr: 0.003782890065181118
- name: density_ratio_z.maxwell.ratio_25.bin_20
  value: 0.8067652132119779
  stderr: 0.005429505976931232
- name: gamma_z.maxwell.ratio_25.bin_21
  value: 0.8254862992737467
  stderr: 0.002963606365220523
- name: density_ratio_z.maxwell.ratio_25.bin_21
  value: 0.7784293565831948
  stderr: 0.003952273586751217
- name: gamma_z.maxwell.ratio_25.bin_22
  value: 0.8337213199878394
  stderr: 0.00427809994790073
- name: density_ratio_z.maxwell.ratio_25.bin_22
  value: 0.7555042186505492
  stderr: 0.004608292530954706
- name: gamma_z.maxwell.ratio_25.bin_23
  value: 0.836671133195317
  stderr: 0.0033370059078738222
- name: density_ratio_z.maxwell.ratio_25.bin_23
  value: 0.7324400353813729
  stderr: 0.004253306185570419
- name: gamma_z.maxwell.ratio_25.bin_24
  value: 0.8325722510951442
  stderr: 0.003830325537460874
- name: density_ratio_z.maxwell.ratio_25.bin_24
  value: 0.7156272623328539
  stderr: 0.004099966746680154
- name: gamma_z.maxwell.ratio_25.bin_25
  value: 0.8347321774171684
  stderr: 0.0042003159037412394
- name: density_ratio_z.maxwell.ratio_25.bin_25
  value: 0.6999252471519232
  stderr: 0.004145434202561083
- name: gamma_z.maxwell.ratio_25.bin_26
  value: 0.8335151698666388
  stderr: 0.0028696923541420257
- name: density_ratio_z.maxwell.ratio_25.bin_26
  value: 0.684989085569444
  stderr: 0.004974877688319583
- name: gamma_z.maxwell.ratio_25.bin_27
  value: 0.8343418799193163
  stderr: 0.003864002301574731
- name: density_ratio_z.maxwell.ratio_25.bin_27
  value: 0.670927785441847
  stderr: 0.004036823348221656
- name: gamma_z.maxwell.ratio_25.bin_28
  value: 0.8320325318959988
  stderr: 0.0035661214273198898
- name: density_ratio_z.maxwell.ratio_25.bin_28
  value: 0.6662328549993836
  stderr: 0.0041685342430311636
- name: gamma_z.maxwell.ratio_25.bin_29
  value: 0.8273237020316864
  stderr: 0.00397127652962402
- name: density_ratio_z.maxwell.ratio_25.bin_29
  value: 0.6628268311093036
  stderr: 0.003862853733673404
- name: gamma_z.maxwell.ratio_25.bin_30
  value: 0.8314080285532853
  stderr: 0.0032795234902113788
- name: density_ratio_z.maxwell.ratio_25.bin_30
  value: 0.6561783048698127
  stderr: 0.004717161692278972
- name: gamma_z.maxwell.ratio_25.bin_31
  value: 0.8280478890664592
  stderr: 0.0035805931933846065
- name: density_ratio_z.maxwell.ratio_25.bin_31
  value: 0.6556859281207666
  stderr: 0.005206958424679619
- name: gamma_z.maxwell.ratio_25.bin_32
  value: 0.8311242922064442
  stderr: 0.0030430083845043353
- name: density_ratio_z.maxwell.ratio_25.bin_32
  value: 0.6606282088889935
  stderr: 0.003967996503538332
- name: gamma_z.maxwell.ratio_25.bin_33
  value: 0.8323293665157021
  stderr: 0.0029465295847090275
- name: density_ratio_z.maxwell.ratio_25.bin_33
  value: 0.6607880912016617
  stderr: 0.004128413114923163
- name: gamma_z.maxwell.ratio_25.bin_34
  value: 0.8326425680982061
  stderr: 0.0027737868703793665
- name: density_ratio_z.maxwell.ratio_25.bin_34
  value: 0.6626449581511538
  stderr: 0.004762237358697619
- name: gamma_z.maxwell.ratio_25.bin_35
  value: 0.8266819260927156
  stderr: 0.0038975204057606063
- name: density_ratio_z.maxwell.ratio_25.bin_35
  value: 0.6699267065993235
  stderr: 0.004138970722427998
- name: gamma_z.maxwell.ratio_25.bin_36
  value: 0.8280166882531772
  stderr: 0.0034931362937454047
- name: density_ratio_z.maxwell.ratio_25.bin_36
  value: 0.6790444667279141
  stderr: 0.003930622927774435
- name: gamma_z.maxwell.ratio_25.bin_37
  value: 0.8333769325430214
  stderr: 0.003110870435359933
- name: density_ratio_z.maxwell.ratio_25.bin_37
  value: 0.6857960406244455
  stderr: 0.0028690334936162295
- name: gamma_z.maxwell.ratio_25.bin_38
  value: 0.8253524615008527
  stderr: 0.0036097729085267866
- name: density_ratio_z.maxwell.ratio_25.bin_38
  value: 0.7042939996526433
  stderr: 0.003102833759947349
- name: gamma_z.maxwell.ratio_25.bin_39
  value: 0.8238579130895614
  stderr: 0.0035743274958465114
- name: density_ratio_z.maxwell.ratio_25.bin_39
  value: 0.7206149515571268
  stderr: 0.003170683894414573
- name: gamma_z.maxwell.ratio_25.bin_40
  value: 0.8251106237360858
  stderr: 0.0031128793367164406
- name: density_ratio_z.maxwell.ratio_25.bin_40
  value: 0.7332574059330046
  stderr: 0.004939829410004059
- name: gamma_z.maxwell.ratio_25.bin_41
  value: 0.823023478487695
  stderr: 0.0036754901396706193
- name: density_ratio_z.maxwell.ratio_25.bin_41
  value: 0.7555574431189913
  stderr: 0.005668097970562704
- name: gamma_z.maxwell.ratio_25.bin_42
  value: 0.8205806066719499
  stderr: 0.0032745803608854387
- name: density_ratio_z.maxwell.ratio_25.bin_42
  value: 0.7750119138486781
  stderr: 0.004871267766940384
- name: gamma_z.maxwell.ratio_25.bin_43
  value: 0.812517535632127
  stderr: 0.0035549606091582232
- name: density_ratio_z.maxwell.ratio_25.bin_43
  value: 0.8017567129988231
  stderr: 0.005787381827268224
- name: gamma_z.maxwell.ratio_25.bin_44
  value: 0.8035834743707246
  stderr: 0.0050006510729305315
- name: density_ratio_z.maxwell.ratio_25.bin_44
  value: 0.8330237379623129
  stderr: 0.0051086943336243595
- name: gamma_z.maxwell.ratio_25.bin_45
  value: 0.8001433388553656
  stderr: 0.004736216557469459
- name: density_ratio_z.maxwell.ratio_25.bin_45
  value: 0.867479862974026
  stderr: 0.006072786326111988
- name: gamma_z.maxwell.ratio_25.bin_46
  value: 0.7834819136903237
  stderr: 0.0032666902514046346
- name: density_ratio_z.maxwell.ratio_25.bin_46
  value: 0.911680845287815
  stderr: 0.00564258055905828
- name: gamma_z.maxwell.ratio_25.bin_47
  value: 0.7742997758916572
  stderr: 0.004179352071999996
- name: density_ratio_z.maxwell.ratio_25.bin_47
  value: 0.9500257938304024
  stderr: 0.006107849494469773
- name: gamma_z.maxwell.ratio_25.bin_48
  value: 0.7608553053265968
  stderr: 0.004117723715854604
- name: density_ratio_z.maxwell.ratio_25.bin_48
  value: 0.9890242943968554
  stderr: 0.00862393387610032
- name: gamma_z.maxwell.ratio_25.bin_49
  value: 0.74505060739159
  stderr: 0.00403706985238317
- name: density_ratio_z.maxwell.ratio_25.bin_49
  value: 1.0320304968612808
  stderr: 0.009120196941935116
- name: gamma_z.maxwell.ratio_25.bin_50
  value: 0.7279299205692327
  stderr: 0.004142863697567885
- name: density_ratio_z.maxwell.ratio_25.bin_50
  value: 1.088639458365898
  stderr: 0.008966437843134336
- name: gamma_z.maxwell.ratio_25.bin_51
  value: 0.7053141732003155
  stderr: 0.003476420219282308
- name: density_ratio_z.maxwell.ratio_25.bin_51
  value: 1.1544058227244138
  stderr: 0.009726643625120388
- name: gamma_z.maxwell.ratio_25.bin_52
  value: 0.6779548223849685
  stderr: 0.004190035627056813
- name: density_ratio_z.maxwell.ratio_25.bin_52
  value: 1.220921259952901
  stderr: 0.00919609914580711
- name: gamma_z.maxwell.ratio_25.bin_53
  value: 0.6487881912468512
  stderr: 0.00322429590621214
- name: density_ratio_z.maxwell.ratio_25.bin_53
  value: 1.304736222677819
  stderr: 0.008289031506608922
- name: gamma_z.maxwell.ratio_25.bin_54
  value: 0.611077882940797
  stderr: 0.0041155064265387285
- name: density_ratio_z.maxwell.ratio_25.bin_54
  value: 1.4101462697700444
  stderr: 0.011186674616480043
- name: gamma_z.maxwell.ratio_25.bin_55
  value: 0.5768204768463542
  stderr: 0.002691376461677411
- name: density_ratio_z.maxwell.ratio_25.bin_55
  value: 1.4951219245100356
  stderr: 0.008918597885871645
- name: gamma_z.maxwell.ratio_25.bin_56
  value: 0.542183758272171
  stderr: 0.0029293949477507825
- name: density_ratio_z.maxwell.ratio_25.bin_56
  value: 1.6064584371461479
  stderr: 0.012666333284719684
- name: gamma_z.maxwell.ratio_25.bin_57
  value: 0.5017731818001508
  stderr: 0.0022703185333041325
- name: density_ratio_z.maxwell.ratio_25.bin_57
  value: 1.7345502290090995
  stderr: 0.010332577456434162
- name: gamma_z.maxwell.ratio_25.bin_58
  value: 0.45919714868425077
  stderr: 0.002121314068212605
- name: density_ratio_z.maxwell.ratio_25.bin_58
  value: 1.8918103677697327
  stderr: 0.0117461267956018
- name: gamma_z.maxwell.ratio_25.bin_59
  value: 0.4072186908466171
  stderr: 0.002430861983033153
- name: density_ratio_z.maxwell.ratio_25.bin_59
  value: 2.115149283712445
  stderr: 0.015508605131008671
- name: gamma_z.maxwell.ratio_25.bin_60
  value: 0.3533736825835308
  stderr: 0.0019219154942235076
- name: density_ratio_z.maxwell.ratio_25.bin_60
  value: 2.399862764552691
  stderr: 0.014666520651946971
- name: gamma_z.maxwell.ratio_25.bin_61
  value: 0.29090101134014773
  stderr: 0.0017803740791718702
- name: density_ratio_z.maxwell.ratio_25.bin_61
  value: 2.8418373814861786
  stderr: 0.022607145810824614
- name: gamma_z.maxwell.ratio_25.bin_62
  value: 0.21115627903788797
  stderr: 0.0016529983412193617
- name: density_ratio_z.maxwell.ratio_25.bin_62
  value: 3.8269672909939794
  stderr: 0.034565336955622424
- name: gamma_z.maxwell.ratio_25.bin_63
  value: 0.1568355535504805
  stderr: 0.0009092569277096357
- name: density_ratio_z.maxwell.ratio_25.bin_63
  value: 5.274496281754818
  stderr: 0.03596831308896435
