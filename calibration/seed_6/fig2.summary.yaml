target: fig2
quality: paper
seed: 17930358362898066038
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 16
scene: paper/scenes/fig2.yaml
overrides:
- seed=17930358362898066038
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
  value: 0.9183890107150893
  stderr: 0.0011619255185652455
  headline: true
- name: centre_gamma.gaussian.ratio_1
  value: 0.8740091292821992
  stderr: 0.0022808309750934966
  headline: true
- name: pooled_central_gamma.gaussian.ratio_1
  value: 0.9629757742323525
  stderr: 0.0017865979699452493
- name: stationarity_z.bulk_gamma.gaussian.ratio_1
  value: -0.43531183430650017
  stderr: 1.0
- name: stationarity_z.centre_gamma.gaussian.ratio_1
  value: 1.8507353181259671
  stderr: 1.0
- name: stationarity_z.wall_gamma.gaussian.ratio_1
  value: 1.0023485935281842
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.gaussian.ratio_1
  value: -0.6354587582196999
  stderr: 1.0
- name: emission_energy_over_heating.a.gaussian.ratio_1
  value: 1.9985328698014078
  stderr: 0.003645382008723209
- name: wall_power.a.gaussian.ratio_1
  value: 1.6455316057099196
  stderr: 0.00687974857157955
- name: emission_energy_over_heating.b.gaussian.ratio_1
  value: 2.013794466149067
  stderr: 0.00903624146055197
- name: wall_power.b.gaussian.ratio_1
  value: 0.35194236921194955
  stderr: 0.00255297991079326
- name: emission_energy_over_heating_exact.gaussian.ratio_1
  value: 2.0
  stderr: 0.0
- name: wall_gamma.gaussian.ratio_1
  value: 0.934212513049744
  stderr: 0.005921331220691094
  headline: true
- name: bulk_dome.gaussian.ratio_1
  value: -0.05497063021374071
  stderr: 0.0012757609394481863
- name: wall_to_bulk_change.gaussian.ratio_1
  value: -0.015823502334654682
  stderr: 0.005740180228770072
- name: bulk_dome_over_wall_change.gaussian.ratio_1
  value: 3.4739862927406926
  stderr: 1.390994703441901
- name: wall_nearer_heating_ratio_than_bulk.gaussian.ratio_1
  value: 0.015823502334654682
  stderr: 0.005740180228770072
- name: wall_density_ratio.gaussian.ratio_1
  value: 2.3101518332475606
  stderr: 0.03481622975068502
- name: centre_density_ratio.gaussian.ratio_1
  value: 0.6640908845557766
  stderr: 0.005981205587792913
  headline: true
- name: bulk_gamma.gaussian.ratio_5
  value: 0.8678587001965461
  stderr: 0.0016548037176782463
  headline: true
- name: centre_gamma.gaussian.ratio_5
  value: 0.8484882521495315
  stderr: 0.0030008945222310254
  headline: true
- name: pooled_central_gamma.gaussian.ratio_5
  value: 0.8981636256465485
  stderr: 0.002048107953058791
- name: stationarity_z.bulk_gamma.gaussian.ratio_5
  value: -1.7717583596549347
  stderr: 1.0
- name: stationarity_z.centre_gamma.gaussian.ratio_5
  value: -1.4814839027625581
  stderr: 1.0
- name: stationarity_z.wall_gamma.gaussian.ratio_5
  value: 0.2604718836154261
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.gaussian.ratio_5
  value: 1.1430512025142532
  stderr: 1.0
- name: emission_energy_over_heating.a.gaussian.ratio_5
  value: 2.003406321624897
  stderr: 0.0027242100413788213
- name: wall_power.a.gaussian.ratio_5
  value: 1.3640476776768138
  stderr: 0.010268016199339
- name: emission_energy_over_heating.b.gaussian.ratio_5
  value: 1.9938611204486905
  stderr: 0.006969257289266392
- name: wall_power.b.gaussian.ratio_5
  value: 3.334707393787256
  stderr: 0.03538590280980966
- name: emission_energy_over_heating_exact.gaussian.ratio_5
  value: 2.0
  stderr: 0.0
- name: wall_gamma.gaussian.ratio_5
  value: 0.3273984857182183
  stderr: 0.002749901010392411
  headline: true
- name: bulk_dome.gaussian.ratio_5
  value: -0.014704570819269236
  stderr: 0.002411475299545535
- name: wall_to_bulk_change.gaussian.ratio_5
  value: 0.5404602144783278
  stderr: 0.0023944508821928706
- name: bulk_dome_over_wall_change.gaussian.ratio_5
  value: -0.027207499137494574
  stderr: 0.004480107269346348
- name: wall_nearer_heating_ratio_than_bulk.gaussian.ratio_5
  value: 0.5404602144783279
  stderr: 0.0023944508821929235
- name: wall_density_ratio.gaussian.ratio_5
  value: 3.8756049118384537
  stderr: 0.03624266383577501
- name: centre_density_ratio.gaussian.ratio_5
  value: 0.6536659267047944
  stderr: 0.004057945631130409
  headline: true
- name: bulk_gamma.gaussian.ratio_25
  value: 0.8207650404487813
  stderr: 0.0012555068953706275
  headline: true
- name: centre_gamma.gaussian.ratio_25
  value: 0.8268354572162611
  stderr: 0.0023081712160325243
  headline: true
- name: pooled_central_gamma.gaussian.ratio_25
  value: 0.8318791337222046
  stderr: 0.0012427524945038322
- name: stationarity_z.bulk_gamma.gaussian.ratio_25
  value: 0.8329175563131326
  stderr: 1.0
- name: stationarity_z.centre_gamma.gaussian.ratio_25
  value: 2.036173741539957
  stderr: 1.0
- name: stationarity_z.wall_gamma.gaussian.ratio_25
  value: 1.4232786531928971
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.gaussian.ratio_25
  value: -0.4750454912405797
  stderr: 1.0
- name: emission_energy_over_heating.a.gaussian.ratio_25
  value: 2.002353640444938
  stderr: 0.0018137247248743405
- name: wall_power.a.gaussian.ratio_25
  value: -8.56979572659261
  stderr: 0.07220999087739634
- name: emission_energy_over_heating.b.gaussian.ratio_25
  value: 1.996599778955699
  stderr: 0.0044571955641786905
- name: wall_power.b.gaussian.ratio_25
  value: 41.92638969737249
  stderr: 0.2942219613463077
- name: emission_energy_over_heating_exact.gaussian.ratio_25
  value: 2.0
  stderr: 0.0
- name: wall_gamma.gaussian.ratio_25
  value: 0.1227858270576928
  stderr: 0.0007636705612124248
  headline: true
- name: bulk_dome.gaussian.ratio_25
  value: 0.013750066818189244
  stderr: 0.002271210191928098
- name: wall_to_bulk_change.gaussian.ratio_25
  value: 0.6979792133910885
  stderr: 0.0014838895180142512
- name: bulk_dome_over_wall_change.gaussian.ratio_25
  value: 0.01969982279470101
  stderr: 0.003259722038849894
- name: wall_nearer_heating_ratio_than_bulk.gaussian.ratio_25
  value: 0.6979792133910885
  stderr: 0.0014838895180142068
- name: wall_density_ratio.gaussian.ratio_25
  value: 5.525212288677981
  stderr: 0.024864294646471368
- name: centre_density_ratio.gaussian.ratio_25
  value: 0.6581877167541957
  stderr: 0.00432440332211363
  headline: true
- name: bulk_gamma_spread.gaussian.ratio_5_minus_ratio_1
  value: -0.050530310518543176
  stderr: 0.0020219906663322806
- name: bulk_gamma_spread.gaussian.ratio_25_minus_ratio_5
  value: -0.047093659747764804
  stderr: 0.0020771790746984087
- name: gamma_z.gaussian.ratio_1.bin_0
  value: 0.9390438756942878
  stderr: 0.009777562204295596
- name: density_ratio_z.gaussian.ratio_1.bin_0
  value: 2.328543930998435
  stderr: 0.041292566140440995
- name: gamma_z.gaussian.ratio_1.bin_1
  value: 0.9226298000996598
  stderr: 0.006893050650711426
- name: density_ratio_z.gaussian.ratio_1.bin_1
  value: 2.283760810105001
  stderr: 0.03887873770327432
- name: gamma_z.gaussian.ratio_1.bin_2
  value: 0.923939001457101
  stderr: 0.006753261561422555
- name: density_ratio_z.gaussian.ratio_1.bin_2
  value: 2.1590776531188114
  stderr: 0.04027377578297661
- name: gamma_z.gaussian.ratio_1.bin_3
  value: 0.9255240616425332
  stderr: 0.003427022233148685
- name: density_ratio_z.gaussian.ratio_1.bin_3
  value: 2.070270024650744
  stderr: 0.03784516096759099
- name: gamma_z.gaussian.ratio_1.bin_4
  value: 0.9242494823767327
  stderr: 0.006796940253495031
- name: density_ratio_z.gaussian.ratio_1.bin_4
  value: 1.996273501146642
  stderr: 0.037742871562011705
- name: gamma_z.gaussian.ratio_1.bin_5
  value: 0.9330447933112669
  stderr: 0.00535219876058498
- name: density_ratio_z.gaussian.ratio_1.bin_5
  value: 1.928928160529829
  stderr: 0.03240634131806476
- name: gamma_z.gaussian.ratio_1.bin_6
  value: 0.9437577284134756
  stderr: 0.005098167440808411
- name: density_ratio_z.gaussian.ratio_1.bin_6
  value: 1.8408272351106032
  stderr: 0.03324913492145368
- name: gamma_z.gaussian.ratio_1.bin_7
  value: 0.9354491062317604
  stderr: 0.004386901803872878
- name: density_ratio_z.gaussian.ratio_1.bin_7
  value: 1.7707523081823342
  stderr: 0.030432798773102645
- name: gamma_z.gaussian.ratio_1.bin_8
  value: 0.9390047464769085
  stderr: 0.004445763071592447
- name: density_ratio_z.gaussian.ratio_1.bin_8
  value: 1.6855532518551168
  stderr: 0.028140078048705292
- name: gamma_z.gaussian.ratio_1.bin_9
  value: 0.9436999225838466
  stderr: 0.005153048747048086
- name: density_ratio_z.gaussian.ratio_1.bin_9
  value: 1.6150618731716557
  stderr: 0.025881514909199033
- name: gamma_z.gaussian.ratio_1.bin_10
  value: 0.9549701729277187
  stderr: 0.006256940209720889
- name: density_ratio_z.gaussian.ratio_1.bin_10
  value: 1.5534563498481602
  stderr: 0.022846998444989594
- name: gamma_z.gaussian.ratio_1.bin_11
  value: 0.9525915918938362
  stderr: 0.005253928121185631
- name: density_ratio_z.gaussian.ratio_1.bin_11
  value: 1.4833835327560394
  stderr: 0.021082159914231513
- name: gamma_z.gaussian.ratio_1.bin_12
  value: 0.9506800141825272
  stderr: 0.002871321644182191
- name: density_ratio_z.gaussian.ratio_1.bin_12
  value: 1.4107821372008087
  stderr: 0.023859141596226627
- name: gamma_z.gaussian.ratio_1.bin_13
  value: 0.9504645686485292
  stderr: 0.004366242335388594
- name: density_ratio_z.gaussian.ratio_1.bin_13
  value: 1.3462622426237352
  stderr: 0.021672467789034762
- name: gamma_z.gaussian.ratio_1.bin_14
  value: 0.9592333174739546
  stderr: 0.0042149653753371045
- name: density_ratio_z.gaussian.ratio_1.bin_14
  value: 1.280557133877715
  stderr: 0.020178673430734616
- name: gamma_z.gaussian.ratio_1.bin_15
  value: 0.9554073277357512
  stderr: 0.0038373125772370995
- name: density_ratio_z.gaussian.ratio_1.bin_15
  value: 1.2218523360404854
  stderr: 0.019362550532887778
- name: gamma_z.gaussian.ratio_1.bin_16
  value: 0.9545472507294923
  stderr: 0.004408438545272225
- name: density_ratio_z.gaussian.ratio_1.bin_16
  value: 1.1646443167415914
  stderr: 0.017220962043938897
- name: gamma_z.gaussian.ratio_1.bin_17
  value: 0.9588539183801437
  stderr: 0.00435983376173625
- name: density_ratio_z.gaussian.ratio_1.bin_17
  value: 1.0975197793875575
  stderr: 0.014139488574520862
- name: gamma_z.gaussian.ratio_1.bin_18
  value: 0.9511249990516264
  stderr: 0.003944352425930163
- name: density_ratio_z.gaussian.ratio_1.bin_18
  value: 1.039024357521213
  stderr: 0.013912857078454596
- name: gamma_z.gaussian.ratio_1.bin_19
  value: 0.9472045370719745
  stderr: 0.004044114726214326
- name: density_ratio_z.gaussian.ratio_1.bin_19
  value: 0.9823912848108602
  stderr: 0.0123583633308572
- name: gamma_z.gaussian.ratio_1.bin_20
  value: 0.9458470124992395
  stderr: 0.0038473367763310748
- name: density_ratio_z.gaussian.ratio_1.bin_20
  value: 0.9344901531712694
  stderr: 0.009104527716828365
- name: gamma_z.gaussian.ratio_1.bin_21
  value: 0.9383878339337381
  stderr: 0.003725586778060642
- name: density_ratio_z.gaussian.ratio_1.bin_21
  value: 0.8923507600945558
  stderr: 0.008746946979942898
- name: gamma_z.gaussian.ratio_1.bin_22
  value: 0.9360933825371497
  stderr: 0.004174021143758731
- name: density_ratio_z.gaussian.ratio_1.bin_22
  value: 0.8554453506720566
  stderr: 0.009148934675854375
- name: gamma_z.gaussian.ratio_1.bin_23
  value: 0.9290659042703152
  stderr: 0.003137693375352808
- name: density_ratio_z.gaussian.ratio_1.bin_23
  value: 0.8176490193915906
  stderr: 0.007785051507518715
- name: gamma_z.gaussian.ratio_1.bin_24
  value: 0.9177952797229747
  stderr: 0.0031021508857146537
- name: density_ratio_z.gaussian.ratio_1.bin_24
  value: 0.7863922567107604
  stderr: 0.007948962231363429
- name: gamma_z.gaussian.ratio_1.bin_25
  value: 0.9038912997132376
  stderr: 0.003805509399955124
- name: density_ratio_z.gaussian.ratio_1.bin_25
  value: 0.7564758338363066
  stderr: 0.0077678300711566586
- name: gamma_z.gaussian.ratio_1.bin_26
  value: 0.8950389956062432
  stderr: 0.00398331984467293
- name: density_ratio_z.gaussian.ratio_1.bin_26
  value: 0.7291726035733083
  stderr: 0.007941704605845328
- name: gamma_z.gaussian.ratio_1.bin_27
  value: 0.8881120280915725
  stderr: 0.004323693130455003
- name: density_ratio_z.gaussian.ratio_1.bin_27
  value: 0.7082175957452589
  stderr: 0.006499891278302341
- name: gamma_z.gaussian.ratio_1.bin_28
  value: 0.886388317265252
  stderr: 0.0031283207132421515
- name: density_ratio_z.gaussian.ratio_1.bin_28
  value: 0.6889521391408041
  stderr: 0.005652499666261408
- name: gamma_z.gaussian.ratio_1.bin_29
  value: 0.8802763546007383
  stderr: 0.002594770376497581
- name: density_ratio_z.gaussian.ratio_1.bin_29
  value: 0.6810796230101572
  stderr: 0.006461028145004206
- name: gamma_z.gaussian.ratio_1.bin_30
  value: 0.8749419874651908
  stderr: 0.003508552015203094
- name: density_ratio_z.gaussian.ratio_1.bin_30
  value: 0.6688841191271749
  stderr: 0.006223639042531134
- name: gamma_z.gaussian.ratio_1.bin_31
  value: 0.8741100638343415
  stderr: 0.0033736984365086565
- name: density_ratio_z.gaussian.ratio_1.bin_31
  value: 0.6656357391785295
  stderr: 0.006004305058816075
- name: gamma_z.gaussian.ratio_1.bin_32
  value: 0.8750018810180502
  stderr: 0.002272006294501468
- name: density_ratio_z.gaussian.ratio_1.bin_32
  value: 0.6625518668246758
  stderr: 0.006371651911144875
- name: gamma_z.gaussian.ratio_1.bin_33
  value: 0.871982584811214
  stderr: 0.002287996705682523
- name: density_ratio_z.gaussian.ratio_1.bin_33
  value: 0.6677410513883637
  stderr: 0.005887256168729888
- name: gamma_z.gaussian.ratio_1.bin_34
  value: 0.8766069786791819
  stderr: 0.0025924181724911338
- name: density_ratio_z.gaussian.ratio_1.bin_34
  value: 0.6780468769566397
  stderr: 0.005684904410691013
- name: gamma_z.gaussian.ratio_1.bin_35
  value: 0.8836481510710472
  stderr: 0.003282892706785536
- name: density_ratio_z.gaussian.ratio_1.bin_35
  value: 0.6917914166293344
  stderr: 0.0056821501723551765
- name: gamma_z.gaussian.ratio_1.bin_36
  value: 0.890035913367834
  stderr: 0.002930954304142444
- name: density_ratio_z.gaussian.ratio_1.bin_36
  value: 0.7061501441866012
  stderr: 0.004785789173349782
- name: gamma_z.gaussian.ratio_1.bin_37
  value: 0.8985114159999815
  stderr: 0.0037654018321829274
- name: density_ratio_z.gaussian.ratio_1.bin_37
  value: 0.7248555801718295
  stderr: 0.005400729550160936
- name: gamma_z.gaussian.ratio_1.bin_38
  value: 0.9132412843647968
  stderr: 0.003673883499799423
- name: density_ratio_z.gaussian.ratio_1.bin_38
  value: 0.753013888153978
  stderr: 0.005775563542464199
- name: gamma_z.gaussian.ratio_1.bin_39
  value: 0.9248765941198466
  stderr: 0.003017438506837288
- name: density_ratio_z.gaussian.ratio_1.bin_39
  value: 0.7781682818021977
  stderr: 0.006266013442363983
- name: gamma_z.gaussian.ratio_1.bin_40
  value: 0.9300826614534992
  stderr: 0.002922631695160306
- name: density_ratio_z.gaussian.ratio_1.bin_40
  value: 0.8154450485725351
  stderr: 0.006693724757929717
- name: gamma_z.gaussian.ratio_1.bin_41
  value: 0.9384070532587855
  stderr: 0.0037170595997241167
- name: density_ratio_z.gaussian.ratio_1.bin_41
  value: 0.8465144246078217
  stderr: 0.008848747649592613
- name: gamma_z.gaussian.ratio_1.bin_42
  value: 0.9435981888222872
  stderr: 0.0029753337792986253
- name: density_ratio_z.gaussian.ratio_1.bin_42
  value: 0.8858640804694796
  stderr: 0.008715903676346386
- name: gamma_z.gaussian.ratio_1.bin_43
  value: 0.9495452322292145
  stderr: 0.0032159808697373705
- name: density_ratio_z.gaussian.ratio_1.bin_43
  value: 0.9361140232708643
  stderr: 0.01045385490760464
- name: gamma_z.gaussian.ratio_1.bin_44
  value: 0.9522344218425594
  stderr: 0.004007886344694059
- name: density_ratio_z.gaussian.ratio_1.bin_44
  value: 0.9838995861341424
  stderr: 0.010507725582387096
- name: gamma_z.gaussian.ratio_1.bin_45
  value: 0.9526830751258963
  stderr: 0.003563323470007092
- name: density_ratio_z.gaussian.ratio_1.bin_45
  value: 1.032076476444318
  stderr: 0.013444717435232952
- name: gamma_z.gaussian.ratio_1.bin_46
  value: 0.9513602490547528
  stderr: 0.003408135117343458
- name: density_ratio_z.gaussian.ratio_1.bin_46
  value: 1.0952315822447045
  stderr: 0.015748756084410995
- name: gamma_z.gaussian.ratio_1.bin_47
  value: 0.954953492890679
  stderr: 0.004521942789732215
- name: density_ratio_z.gaussian.ratio_1.bin_47
  value: 1.1512368886772317
  stderr: 0.017255125207691676
- name: gamma_z.gaussian.ratio_1.bin_48
  value: 0.9549084114384043
  stderr: 0.004481331830030551
- name: density_ratio_z.gaussian.ratio_1.bin_48
  value: 1.2093743929052474
  stderr: 0.020697423791038963
- name: gamma_z.gaussian.ratio_1.bin_49
  value: 0.9563103506761517
  stderr: 0.0037560664568251573
- name: density_ratio_z.gaussian.ratio_1.bin_49
  value: 1.2815152531801457
  stderr: 0.022117140059247375
- name: gamma_z.gaussian.ratio_1.bin_50
  value: 0.9526460135033178
  stderr: 0.0032275508746275917
- name: density_ratio_z.gaussian.ratio_1.bin_50
  value: 1.3441962435763568
  stderr: 0.02036596663420367
- name: gamma_z.gaussian.ratio_1.bin_51
  value: 0.9541283422389978
  stderr: 0.0032987701597217683
- name: density_ratio_z.gaussian.ratio_1.bin_51
  value: 1.4019467509982475
  stderr: 0.025456125889236188
- name: gamma_z.gaussian.ratio_1.bin_52
  value: 0.9505548843781274
  stderr: 0.0024742958117222914
- name: density_ratio_z.gaussian.ratio_1.bin_52
  value: 1.476373586763067
  stderr: 0.02493130506573236
- name: gamma_z.gaussian.ratio_1.bin_53
  value: 0.9457016184977455
  stderr: 0.0038120123214823278
- name: density_ratio_z.gaussian.ratio_1.bin_53
  value: 1.5523695864225784
  stderr: 0.024127367335098054
- name: gamma_z.gaussian.ratio_1.bin_54
  value: 0.9477525936604035
  stderr: 0.00540721142629703
- name: density_ratio_z.gaussian.ratio_1.bin_54
  value: 1.6091739176386728
  stderr: 0.028257401315870206
- name: gamma_z.gaussian.ratio_1.bin_55
  value: 0.9495189206605966
  stderr: 0.005038885324123885
- name: density_ratio_z.gaussian.ratio_1.bin_55
  value: 1.683812094120715
  stderr: 0.03023670126352925
- name: gamma_z.gaussian.ratio_1.bin_56
  value: 0.942562654331318
  stderr: 0.006468449109061731
- name: density_ratio_z.gaussian.ratio_1.bin_56
  value: 1.757825395002452
  stderr: 0.0314755629164761
- name: gamma_z.gaussian.ratio_1.bin_57
  value: 0.9342436858555373
  stderr: 0.006041438179825639
- name: density_ratio_z.gaussian.ratio_1.bin_57
  value: 1.8481022646128833
  stderr: 0.03296208745167017
- name: gamma_z.gaussian.ratio_1.bin_58
  value: 0.9365465451494019
  stderr: 0.004089425282722653
- name: density_ratio_z.gaussian.ratio_1.bin_58
  value: 1.912790937567865
  stderr: 0.033826900218058904
- name: gamma_z.gaussian.ratio_1.bin_59
  value: 0.9338297839211082
  stderr: 0.004514788468060079
- name: density_ratio_z.gaussian.ratio_1.bin_59
  value: 1.9961992829919624
  stderr: 0.042871327766705186
- name: gamma_z.gaussian.ratio_1.bin_60
  value: 0.9240294913483935
  stderr: 0.00379213428836752
- name: density_ratio_z.gaussian.ratio_1.bin_60
  value: 2.0782171348984986
  stderr: 0.04150632933190474
- name: gamma_z.gaussian.ratio_1.bin_61
  value: 0.9247179685162928
  stderr: 0.004608241614630719
- name: density_ratio_z.gaussian.ratio_1.bin_61
  value: 2.174593128595049
  stderr: 0.04146863399101296
- name: gamma_z.gaussian.ratio_1.bin_62
  value: 0.9343236270628525
  stderr: 0.00512637087715861
- name: density_ratio_z.gaussian.ratio_1.bin_62
  value: 2.2617218021175542
  stderr: 0.046843409496610124
- name: gamma_z.gaussian.ratio_1.bin_63
  value: 0.9286063325249951
  stderr: 0.005587220065110432
- name: density_ratio_z.gaussian.ratio_1.bin_63
  value: 2.291923864136821
  stderr: 0.05763071165230344
- name: gamma_z.gaussian.ratio_5.bin_0
  value: 0.3276922660989049
  stderr: 0.0035145135432452287
- name: density_ratio_z.gaussian.ratio_5.bin_0
  value: 4.003237713430537
  stderr: 0.05630385127344397
- name: gamma_z.gaussian.ratio_5.bin_1
  value: 0.42007228360933185
  stderr: 0.0031685137908895322
- name: density_ratio_z.gaussian.ratio_5.bin_1
  value: 3.201573780594726
  stderr: 0.037914162335000216
- name: gamma_z.gaussian.ratio_5.bin_2
  value: 0.4974954822369465
  stderr: 0.0022365546338022966
- name: density_ratio_z.gaussian.ratio_5.bin_2
  value: 2.7169897424774314
  stderr: 0.03279093555805383
- name: gamma_z.gaussian.ratio_5.bin_3
  value: 0.5573887430633127
  stderr: 0.003850646388281327
- name: density_ratio_z.gaussian.ratio_5.bin_3
  value: 2.425609025901812
  stderr: 0.03396869473500611
- name: gamma_z.gaussian.ratio_5.bin_4
  value: 0.6013160733741335
  stderr: 0.003852069927160428
- name: density_ratio_z.gaussian.ratio_5.bin_4
  value: 2.20592183836195
  stderr: 0.032459989514330295
- name: gamma_z.gaussian.ratio_5.bin_5
  value: 0.6390650244652136
  stderr: 0.004889805783781017
- name: density_ratio_z.gaussian.ratio_5.bin_5
  value: 2.0518557653039964
  stderr: 0.027405207524076245
- name: gamma_z.gaussian.ratio_5.bin_6
  value: 0.6758839962580286
  stderr: 0.004790315405279036
- name: density_ratio_z.gaussian.ratio_5.bin_6
  value: 1.9037668063978908
  stderr: 0.02454436882631092
- name: gamma_z.gaussian.ratio_5.bin_7
  value: 0.706292478676518
  stderr: 0.003930520418529258
- name: density_ratio_z.gaussian.ratio_5.bin_7
  value: 1.7840723168010129
  stderr: 0.018838374672403433
- name: gamma_z.gaussian.ratio_5.bin_8
  value: 0.7345521126060562
  stderr: 0.0030325374190922198
- name: density_ratio_z.gaussian.ratio_5.bin_8
  value: 1.6717394117259203
  stderr: 0.018135448768847137
- name: gamma_z.gaussian.ratio_5.bin_9
  value: 0.7570954063989341
  stderr: 0.0028606833211290692
- name: density_ratio_z.gaussian.ratio_5.bin_9
  value: 1.5900405198488228
  stderr: 0.016047803682364747
- name: gamma_z.gaussian.ratio_5.bin_10
  value: 0.7805826894082328
  stderr: 0.0048607483815722285
- name: density_ratio_z.gaussian.ratio_5.bin_10
  value: 1.502541959096365
  stderr: 0.01271165856796895
- name: gamma_z.gaussian.ratio_5.bin_11
  value: 0.7960352199506651
  stderr: 0.0037585555508484795
- name: density_ratio_z.gaussian.ratio_5.bin_11
  value: 1.4261957156507312
  stderr: 0.01060128281570777
- name: gamma_z.gaussian.ratio_5.bin_12
  value: 0.8156863227918455
  stderr: 0.0045848551502292645
- name: density_ratio_z.gaussian.ratio_5.bin_12
  value: 1.3510368343031864
  stderr: 0.012948483313156246
- name: gamma_z.gaussian.ratio_5.bin_13
  value: 0.8342943858332661
  stderr: 0.004475453694908641
- name: density_ratio_z.gaussian.ratio_5.bin_13
  value: 1.27120735254847
  stderr: 0.011856828438304936
- name: gamma_z.gaussian.ratio_5.bin_14
  value: 0.8421701891346945
  stderr: 0.00433532401612556
- name: density_ratio_z.gaussian.ratio_5.bin_14
  value: 1.2036437275224747
  stderr: 0.010306805356729263
- name: gamma_z.gaussian.ratio_5.bin_15
  value: 0.8545820941525637
  stderr: 0.0050322882812837
- name: density_ratio_z.gaussian.ratio_5.bin_15
  value: 1.1398632004532006
  stderr: 0.011230322184184485
- name: gamma_z.gaussian.ratio_5.bin_16
  value: 0.8629412167433497
  stderr: 0.004323321297142168
- name: density_ratio_z.gaussian.ratio_5.bin_16
  value: 1.0770138682980808
  stderr: 0.011083578804266312
- name: gamma_z.gaussian.ratio_5.bin_17
  value: 0.8636674786907602
  stderr: 0.004029028664440983
- name: density_ratio_z.gaussian.ratio_5.bin_17
  value: 1.0352934579022546
  stderr: 0.010230261175078685
- name: gamma_z.gaussian.ratio_5.bin_18
  value: 0.8783494470342116
  stderr: 0.0039428918196954335
- name: density_ratio_z.gaussian.ratio_5.bin_18
  value: 0.9745287014174652
  stderr: 0.009353528256205978
- name: gamma_z.gaussian.ratio_5.bin_19
  value: 0.8754730746155993
  stderr: 0.00569940132383591
- name: density_ratio_z.gaussian.ratio_5.bin_19
  value: 0.9360765040540491
  stderr: 0.008788695277849564
- name: gamma_z.gaussian.ratio_5.bin_20
  value: 0.8769902675568596
  stderr: 0.004763512192649979
- name: density_ratio_z.gaussian.ratio_5.bin_20
  value: 0.8887092894185306
  stderr: 0.006521672123975165
- name: gamma_z.gaussian.ratio_5.bin_21
  value: 0.879895554035006
  stderr: 0.003474222878152842
- name: density_ratio_z.gaussian.ratio_5.bin_21
  value: 0.8488811838774587
  stderr: 0.005314505221136706
- name: gamma_z.gaussian.ratio_5.bin_22
  value: 0.8754258321891701
  stderr: 0.004246098721959007
- name: density_ratio_z.gaussian.ratio_5.bin_22
  value: 0.8134478086407576
  stderr: 0.0050088916620097965
- name: gamma_z.gaussian.ratio_5.bin_23
  value: 0.8746145060039366
  stderr: 0.004592108292420692
- name: density_ratio_z.gaussian.ratio_5.bin_23
  value: 0.7795541697958579
  stderr: 0.005481450801285853
- name: gamma_z.gaussian.ratio_5.bin_24
  value: 0.8739012569785398
  stderr: 0.004972489658998658
- name: density_ratio_z.gaussian.ratio_5.bin_24
  value: 0.7481209312306681
  stderr: 0.0050454587330254885
- name: gamma_z.gaussian.ratio_5.bin_25
  value: 0.8656790936112299
  stderr: 0.003945749679707474
- name: density_ratio_z.gaussian.ratio_5.bin_25
  value: 0.7313859474628689
  stderr: 0.004938298050339469
- name: gamma_z.gaussian.ratio_5.bin_26
  value: 0.8663519843686026
  stderr: 0.003075138738164036
- name: density_ratio_z.gaussian.ratio_5.bin_26
  value: 0.7093625207725393
  stderr: 0.0027074581953023254
- name: gamma_z.gaussian.ratio_5.bin_27
  value: 0.8613904805041506
  stderr: 0.0036494961563510227
- name: density_ratio_z.gaussian.ratio_5.bin_27
  value: 0.6979215921130694
  stderr: 0.0036393732789588417
- name: gamma_z.gaussian.ratio_5.bin_28
  value: 0.8561755381220546
  stderr: 0.0034969107117392524
- name: density_ratio_z.gaussian.ratio_5.bin_28
  value: 0.6829719817458159
  stderr: 0.004012543261241493
- name: gamma_z.gaussian.ratio_5.bin_29
  value: 0.8536378646632014
  stderr: 0.0028543996243956325
- name: density_ratio_z.gaussian.ratio_5.bin_29
  value: 0.6636755164180045
  stderr: 0.004925514596713214
- name: gamma_z.gaussian.ratio_5.bin_30
  value: 0.8435683046978024
  stderr: 0.003506700537453813
- name: density_ratio_z.gaussian.ratio_5.bin_30
  value: 0.6601595756013922
  stderr: 0.004391167953025612
- name: gamma_z.gaussian.ratio_5.bin_31
  value: 0.8489623729125505
  stderr: 0.0040080864444508365
- name: density_ratio_z.gaussian.ratio_5.bin_31
  value: 0.6519983513258802
  stderr: 0.004951918142446093
- name: gamma_z.gaussian.ratio_5.bin_32
  value: 0.8486900089617304
  stderr: 0.0035907081287121635
- name: density_ratio_z.gaussian.ratio_5.bin_32
  value: 0.6553430947553249
  stderr: 0.003924474511254898
- name: gamma_z.gaussian.ratio_5.bin_33
  value: 0.8527323220260428
  stderr: 0.003524221394628511
- name: density_ratio_z.gaussian.ratio_5.bin_33
  value: 0.6541835260117275
  stderr: 0.003966417234982702
- name: gamma_z.gaussian.ratio_5.bin_34
  value: 0.85223906773618
  stderr: 0.0029537437275229824
- name: density_ratio_z.gaussian.ratio_5.bin_34
  value: 0.6633728414845433
  stderr: 0.004300067440170443
- name: gamma_z.gaussian.ratio_5.bin_35
  value: 0.855729025749933
  stderr: 0.0029883569930085323
- name: density_ratio_z.gaussian.ratio_5.bin_35
  value: 0.6723037088349164
  stderr: 0.004865098724251268
- name: gamma_z.gaussian.ratio_5.bin_36
  value: 0.8684395570827563
  stderr: 0.0029544479104988636
- name: density_ratio_z.gaussian.ratio_5.bin_36
  value: 0.6789632203471
  stderr: 0.004257749614653938
- name: gamma_z.gaussian.ratio_5.bin_37
  value: 0.8685052535330804
  stderr: 0.003029941916388603
- name: density_ratio_z.gaussian.ratio_5.bin_37
  value: 0.7023300137926382
  stderr: 0.003463762624577407
- name: gamma_z.gaussian.ratio_5.bin_38
  value: 0.8758835659186461
  stderr: 0.0036534740158184202
- name: density_ratio_z.gaussian.ratio_5.bin_38
  value: 0.7205695145741337
  stderr: 0.0032557225835399086
- name: gamma_z.gaussian.ratio_5.bin_39
  value: 0.8762169397240844
  stderr: 0.003732030734277566
- name: density_ratio_z.gaussian.ratio_5.bin_39
  value: 0.745238680397712
  stderr: 0.004434361444098405
- name: gamma_z.gaussian.ratio_5.bin_40
  value: 0.8752641370658061
  stderr: 0.004343241806936581
- name: density_ratio_z.gaussian.ratio_5.bin_40
  value: 0.7824520537355965
  stderr: 0.005750752730098694
- name: gamma_z.gaussian.ratio_5.bin_41
  value: 0.8815355101224563
  stderr: 0.003006012922828311
- name: density_ratio_z.gaussian.ratio_5.bin_41
  value: 0.8048611212413392
  stderr: 0.005265961646406736
- name: gamma_z.gaussian.ratio_5.bin_42
  value: 0.8821212555709744
  stderr: 0.003673624852888348
- name: density_ratio_z.gaussian.ratio_5.bin_42
  value: 0.8357997427072488
  stderr: 0.006305981957853612
- name: gamma_z.gaussian.ratio_5.bin_43
  value: 0.884276611466972
  stderr: 0.0036288963002563714
- name: density_ratio_z.gaussian.ratio_5.bin_43
  value: 0.8748970163672194
  stderr: 0.007202168814247694
- name: gamma_z.gaussian.ratio_5.bin_44
  value: 0.8816985675987176
  stderr: 0.0037185699793446836
- name: density_ratio_z.gaussian.ratio_5.bin_44
  value: 0.918635843877346
  stderr: 0.007085884379066202
- name: gamma_z.gaussian.ratio_5.bin_45
  value: 0.8775797743797037
  stderr: 0.003249295196889939
- name: density_ratio_z.gaussian.ratio_5.bin_45
  value: 0.9591698726519242
  stderr: 0.0068243797255337175
- name: gamma_z.gaussian.ratio_5.bin_46
  value: 0.8707511976347035
  stderr: 0.003516094348260795
- name: density_ratio_z.gaussian.ratio_5.bin_46
  value: 1.008784228170794
  stderr: 0.0066277782580559785
- name: gamma_z.gaussian.ratio_5.bin_47
  value: 0.8627913389906646
  stderr: 0.002655192397637354
- name: density_ratio_z.gaussian.ratio_5.bin_47
  value: 1.0600433163651652
  stderr: 0.006919829045649656
- name: gamma_z.gaussian.ratio_5.bin_48
  value: 0.8623063070250332
  stderr: 0.003465729254618825
- name: density_ratio_z.gaussian.ratio_5.bin_48
  value: 1.1081046903590892
  stderr: 0.008662266334721752
- name: gamma_z.gaussian.ratio_5.bin_49
  value: 0.8463553344716065
  stderr: 0.003983949147182864
- name: density_ratio_z.gaussian.ratio_5.bin_49
  value: 1.1712560824335636
  stderr: 0.007802931048364539
- name: gamma_z.gaussian.ratio_5.bin_50
  value: 0.8323535081392837
  stderr: 0.003019968313234323
- name: density_ratio_z.gaussian.ratio_5.bin_50
  value: 1.2369233371959774
  stderr: 0.00717226744113173
- name: gamma_z.gaussian.ratio_5.bin_51
  value: 0.814890341918969
  stderr: 0.0042695270315896055
- name: density_ratio_z.gaussian.ratio_5.bin_51
  value: 1.3096304163355568
  stderr: 0.011999747261083944
- name: gamma_z.gaussian.ratio_5.bin_52
  value: 0.7976133764591564
  stderr: 0.0032398630364078164
- name: density_ratio_z.gaussian.ratio_5.bin_52
  value: 1.3749755323283204
  stderr: 0.009385222090385463
- name: gamma_z.gaussian.ratio_5.bin_53
  value: 0.7807757710143703
  stderr: 0.003465267774761694
- name: density_ratio_z.gaussian.ratio_5.bin_53
  value: 1.4501721533325627
  stderr: 0.012576379825549875
- name: gamma_z.gaussian.ratio_5.bin_54
  value: 0.7492126440839783
  stderr: 0.0038057695364871243
- name: density_ratio_z.gaussian.ratio_5.bin_54
  value: 1.55178472974609
  stderr: 0.016084846937399797
- name: gamma_z.gaussian.ratio_5.bin_55
  value: 0.7302713475628023
  stderr: 0.0035663585385656343
- name: density_ratio_z.gaussian.ratio_5.bin_55
  value: 1.6355515898749893
  stderr: 0.013965540858617183
- name: gamma_z.gaussian.ratio_5.bin_56
  value: 0.7026969005081908
  stderr: 0.004263107110340037
- name: density_ratio_z.gaussian.ratio_5.bin_56
  value: 1.731216222909415
  stderr: 0.013955339253868757
- name: gamma_z.gaussian.ratio_5.bin_57
  value: 0.6728232161104273
  stderr: 0.004207263467188391
- name: density_ratio_z.gaussian.ratio_5.bin_57
  value: 1.8533351610679085
  stderr: 0.019242082115636085
- name: gamma_z.gaussian.ratio_5.bin_58
  value: 0.640849821558492
  stderr: 0.003892098592672943
- name: density_ratio_z.gaussian.ratio_5.bin_58
  value: 1.9590701839189568
  stderr: 0.0245784681500026
- name: gamma_z.gaussian.ratio_5.bin_59
  value: 0.600041222667656
  stderr: 0.0031559778162738488
- name: density_ratio_z.gaussian.ratio_5.bin_59
  value: 2.0967801544573224
  stderr: 0.024377023471359772
- name: gamma_z.gaussian.ratio_5.bin_60
  value: 0.5546673362696402
  stderr: 0.004617469594860892
- name: density_ratio_z.gaussian.ratio_5.bin_60
  value: 2.2931957370918528
  stderr: 0.028071809165213013
- name: gamma_z.gaussian.ratio_5.bin_61
  value: 0.4983856080688169
  stderr: 0.003621031210166237
- name: density_ratio_z.gaussian.ratio_5.bin_61
  value: 2.5504156106334492
  stderr: 0.03842322541690507
- name: gamma_z.gaussian.ratio_5.bin_62
  value: 0.4142908036560497
  stderr: 0.00378624007504759
- name: density_ratio_z.gaussian.ratio_5.bin_62
  value: 3.046967139666715
  stderr: 0.04621600867800284
- name: gamma_z.gaussian.ratio_5.bin_63
  value: 0.3270374547370674
  stderr: 0.0033743296874934182
- name: density_ratio_z.gaussian.ratio_5.bin_63
  value: 3.752499396224526
  stderr: 0.05972903161463169
- name: gamma_z.gaussian.ratio_25.bin_0
  value: 0.12227115890595168
  stderr: 0.001189545905072684
- name: density_ratio_z.gaussian.ratio_25.bin_0
  value: 5.4848401735132954
  stderr: 0.06509513331108098
- name: gamma_z.gaussian.ratio_25.bin_1
  value: 0.21639285566032457
  stderr: 0.001667207213106285
- name: density_ratio_z.gaussian.ratio_25.bin_1
  value: 3.346591300171455
  stderr: 0.036572897768151334
- name: gamma_z.gaussian.ratio_25.bin_2
  value: 0.30911320550142224
  stderr: 0.0018615944899610431
- name: density_ratio_z.gaussian.ratio_25.bin_2
  value: 2.522116129487723
  stderr: 0.022881739389876875
- name: gamma_z.gaussian.ratio_25.bin_3
  value: 0.37291740808719964
  stderr: 0.0018074574313380694
- name: density_ratio_z.gaussian.ratio_25.bin_3
  value: 2.1635337877588015
  stderr: 0.022176565905193086
- name: gamma_z.gaussian.ratio_25.bin_4
  value: 0.43087783421157244
  stderr: 0.0017752754647634306
- name: density_ratio_z.gaussian.ratio_25.bin_4
  value: 1.9325130169760256
  stderr: 0.01940784381656603
- name: gamma_z.gaussian.ratio_25.bin_5
  value: 0.48257217195501123
  stderr: 0.0025970704638635447
- name: density_ratio_z.gaussian.ratio_25.bin_5
  value: 1.7681371324130588
  stderr: 0.018896091193063035
- name: gamma_z.gaussian.ratio_25.bin_6
  value: 0.523169745818246
  stderr: 0.0028947300733987726
- name: density_ratio_z.gaussian.ratio_25.bin_6
  value: 1.6211921508250848
  stderr: 0.019936635339583293
- name: gamma_z.gaussian.ratio_25.bin_7
  value: 0.5667255410079043
  stderr: 0.0033197944446963948
- name: density_ratio_z.gaussian.ratio_25.bin_7
  value: 1.5049298708785557
  stderr: 0.01641009257991319
- name: gamma_z.gaussian.ratio_25.bin_8
  value: 0.600649412010262
  stderr: 0.002726129095388355
- name: density_ratio_z.gaussian.ratio_25.bin_8
  value: 1.4123413039790822
  stderr: 0.013852056699808211
- name: gamma_z.gaussian.ratio_25.bin_9
  value: 0.6364208416877866
  stderr: 0.003337543430856035
- name: density_ratio_z.gaussian.ratio_25.bin_9
  value: 1.323882655186684
  stderr: 0.012378081655264371
- name: gamma_z.gaussian.ratio_25.bin_10
  value: 0.6662524378322068
  stderr: 0.0030372415689167366
- name: density_ratio_z.gaussian.ratio_25.bin_10
  value: 1.2463848590996143
  stderr: 0.00906442335001404
- name: gamma_z.gaussian.ratio_25.bin_11
  value: 0.6934631827861917
  stderr: 0.0028046870639597955
- name: density_ratio_z.gaussian.ratio_25.bin_11
  value: 1.1846847084117338
  stderr: 0.0077834679804209125
- name: gamma_z.gaussian.ratio_25.bin_12
  value: 0.7098545826644324
  stderr: 0.0020650121377268995
- name: density_ratio_z.gaussian.ratio_25.bin_12
  value: 1.1384636731489137
  stderr: 0.006411430678694091
- name: gamma_z.gaussian.ratio_25.bin_13
  value: 0.7296812725442374
  stderr: 0.003996537218992377
- name: density_ratio_z.gaussian.ratio_25.bin_13
  value: 1.0794678971276876
  stderr: 0.00842747940860949
- name: gamma_z.gaussian.ratio_25.bin_14
  value: 0.7553957057702497
  stderr: 0.0034601101627884196
- name: density_ratio_z.gaussian.ratio_25.bin_14
  value: 1.013500808979759
  stderr: 0.008045603076751002
- name: gamma_z.gaussian.ratio_25.bin_15
  value: 0.7701144400386278
  stderr: 0.0031521242344976484
- name: density_ratio_z.gaussian.ratio_25.bin_15
  value: 0.9748723233013421
  stderr: 0.00930963387681286
- name: gamma_z.gaussian.ratio_25.bin_16
  value: 0.7842773747456913
  stderr: 0.004015240232175599
- name: density_ratio_z.gaussian.ratio_25.bin_16
  value: 0.9337481672743597
  stderr: 0.008050488446572626
- name: gamma_z.gaussian.ratio_25.bin_17
  value: 0.7966054113960704
  stderr: 0.0033286088116920155
- name: density_ratio_z.gaussian.ratio_25.bin_17
  value: 0.8973955626368367
  stderr: 0.006689275213003216
- name: gamma_z.gaussian.ratio_25.bin_18
  value: 0.8075966561912675
  stderr: 0.0030412706256347463
- name: density_ratio_z.gaussian.ratio_25.bin_18
  value: 0.8687426243678936
  stderr: 0.006737708790976271
- name: gamma_z.gaussian.ratio_25.bin_19
  value: 0.8167745762290628
  stderr: 0.003398374880342518
- name: density_ratio_z.gaussian.ratio_25.bin_19
  value: 0.8352564461388721
  stderr: 0.004443037796058837
- name: gamma_z.gaussian.ratio_25.bin_20
  value: 0.8196886240885032
  stderr: 0.0036711674386138344
- name: density_ratio_z.gaussian.ratio_25.bin_20
  value: 0.8096545349734685
  stderr: 0.00495268674964518
- name: gamma_z.gaussian.ratio_25.bin_21
  value: 0.8269554930275881
  stderr: 0.003553450780567527
- name: density_ratio_z.gaussian.ratio_25.bin_21
  value: 0.7799236890598498
  stderr: 0.004595564062339749
- name: gamma_z.gaussian.ratio_25.bin_22
  value: 0.8284258667951734
  stderr: 0.004822192424563416
- name: density_ratio_z.gaussian.ratio_25.bin_22
  value: 0.7556682420794424
  stderr: 0.00493244242340863
- name: gamma_z.gaussian.ratio_25.bin_23
  value: 0.8341126000422047
  stderr: 0.0035317093699715643
- name: density_ratio_z.gaussian.ratio_25.bin_23
  value: 0.7362303672440602
  stderr: 0.003311392851252783
- name: gamma_z.gaussian.ratio_25.bin_24
  value: 0.8301951671435962
  stderr: 0.003139279918952796
- name: density_ratio_z.gaussian.ratio_25.bin_24
  value: 0.7245601886609304
  stderr: 0.004522265002275181
- name: gamma_z.gaussian.ratio_25.bin_25
  value: 0.828467375861821
  stderr: 0.003417394762067272
- name: density_ratio_z.gaussian.ratio_25.bin_25
  value: 0.7107309557680858
  stderr: 0.004070714287736667
- name: gamma_z.gaussian.ratio_25.bin_26
  value: 0.825071519368714
  stderr: 0.003511718579202447
- name: density_ratio_z.gaussian.ratio_25.bin_26
  value: 0.7066694369806493
  stderr: 0.0031835503296370267
- name: gamma_z.gaussian.ratio_25.bin_27
  value: 0.8261621099284309
  stderr: 0.0037475365389034246
- name: density_ratio_z.gaussian.ratio_25.bin_27
  value: 0.6897615441341747
  stderr: 0.0038878139801423626
- name: gamma_z.gaussian.ratio_25.bin_28
  value: 0.8280077119195094
  stderr: 0.0032551840865927737
- name: density_ratio_z.gaussian.ratio_25.bin_28
  value: 0.677855315639661
  stderr: 0.003882041963953232
- name: gamma_z.gaussian.ratio_25.bin_29
  value: 0.8242482273178124
  stderr: 0.003417891944237361
- name: density_ratio_z.gaussian.ratio_25.bin_29
  value: 0.6720496984952231
  stderr: 0.0038977768081113148
- name: gamma_z.gaussian.ratio_25.bin_30
  value: 0.8245265521311995
  stderr: 0.0033289475009232795
- name: density_ratio_z.gaussian.ratio_25.bin_30
  value: 0.6650269847573299
  stderr: 0.0037504561170228156
- name: gamma_z.gaussian.ratio_25.bin_31
  value: 0.8249548219092178
  stderr: 0.0032870312916859707
- name: density_ratio_z.gaussian.ratio_25.bin_31
  value: 0.6604946660974884
  stderr: 0.00447499581067654
- name: gamma_z.gaussian.ratio_25.bin_32
  value: 0.8323680471515659
  stderr: 0.0029804445899684244
- name: density_ratio_z.gaussian.ratio_25.bin_32
  value: 0.6558845286432102
  stderr: 0.0045475146367204775
- name: gamma_z.gaussian.ratio_25.bin_33
  value: 0.8254924076730612
  stderr: 0.002044714892519187
- name: density_ratio_z.gaussian.ratio_25.bin_33
  value: 0.6625154306364878
  stderr: 0.004358501028785321
- name: gamma_z.gaussian.ratio_25.bin_34
  value: 0.8290603315524102
  stderr: 0.002332570971690374
- name: density_ratio_z.gaussian.ratio_25.bin_34
  value: 0.6672017365380003
  stderr: 0.00510416751192751
- name: gamma_z.gaussian.ratio_25.bin_35
  value: 0.8337430740783562
  stderr: 0.002794784181995993
- name: density_ratio_z.gaussian.ratio_25.bin_35
  value: 0.6688499971499084
  stderr: 0.0047127722202555304
- name: gamma_z.gaussian.ratio_25.bin_36
  value: 0.8269234668308075
  stderr: 0.0022014883533263397
- name: density_ratio_z.gaussian.ratio_25.bin_36
  value: 0.6827806546644618
  stderr: 0.00489138539719378
- name: gamma_z.gaussian.ratio_25.bin_37
  value: 0.8296159246522604
  stderr: 0.0038956971671610147
- name: density_ratio_z.gaussian.ratio_25.bin_37
  value: 0.6948001308067867
  stderr: 0.005586181229606299
- name: gamma_z.gaussian.ratio_25.bin_38
  value: 0.8274084423696693
  stderr: 0.003844550227772667
- name: density_ratio_z.gaussian.ratio_25.bin_38
  value: 0.7035347966850893
  stderr: 0.006016069431706125
- name: gamma_z.gaussian.ratio_25.bin_39
  value: 0.8259960018375848
  stderr: 0.003869892314496182
- name: density_ratio_z.gaussian.ratio_25.bin_39
  value: 0.7151404741265497
  stderr: 0.006578909753402217
- name: gamma_z.gaussian.ratio_25.bin_40
  value: 0.8241289090721471
  stderr: 0.0037635402276704317
- name: density_ratio_z.gaussian.ratio_25.bin_40
  value: 0.7350188393833246
  stderr: 0.00610264780730976
- name: gamma_z.gaussian.ratio_25.bin_41
  value: 0.8228201544360454
  stderr: 0.0034460338521945227
- name: density_ratio_z.gaussian.ratio_25.bin_41
  value: 0.7558105517985487
  stderr: 0.007946661802539298
- name: gamma_z.gaussian.ratio_25.bin_42
  value: 0.8267986071004644
  stderr: 0.004217699583139452
- name: density_ratio_z.gaussian.ratio_25.bin_42
  value: 0.7766218982155392
  stderr: 0.006642467054661069
- name: gamma_z.gaussian.ratio_25.bin_43
  value: 0.8214397882403258
  stderr: 0.0039215860982289635
- name: density_ratio_z.gaussian.ratio_25.bin_43
  value: 0.7955483086112737
  stderr: 0.006167985579246697
- name: gamma_z.gaussian.ratio_25.bin_44
  value: 0.8177514075748252
  stderr: 0.0035703949756554663
- name: density_ratio_z.gaussian.ratio_25.bin_44
  value: 0.826171618763656
  stderr: 0.005580983427662967
- name: gamma_z.gaussian.ratio_25.bin_45
  value: 0.8091201355833894
  stderr: 0.0037750530105020714
- name: density_ratio_z.gaussian.ratio_25.bin_45
  value: 0.8550093404605988
  stderr: 0.005417407982091104
- name: gamma_z.gaussian.ratio_25.bin_46
  value: 0.8015805136172831
  stderr: 0.003342050599968474
- name: density_ratio_z.gaussian.ratio_25.bin_46
  value: 0.8848659798946604
  stderr: 0.006544697975470679
- name: gamma_z.gaussian.ratio_25.bin_47
  value: 0.7841639944949469
  stderr: 0.00413220694083382
- name: density_ratio_z.gaussian.ratio_25.bin_47
  value: 0.9248889850725291
  stderr: 0.007477592979752498
- name: gamma_z.gaussian.ratio_25.bin_48
  value: 0.7698080425615231
  stderr: 0.0044562828684529664
- name: density_ratio_z.gaussian.ratio_25.bin_48
  value: 0.9714226595857522
  stderr: 0.006243318645207298
- name: gamma_z.gaussian.ratio_25.bin_49
  value: 0.7554905804357568
  stderr: 0.003644925794434932
- name: density_ratio_z.gaussian.ratio_25.bin_49
  value: 1.012142107822932
  stderr: 0.00715181133556106
- name: gamma_z.gaussian.ratio_25.bin_50
  value: 0.7375297641888252
  stderr: 0.00350224573350883
- name: density_ratio_z.gaussian.ratio_25.bin_50
  value: 1.0636904005226002
  stderr: 0.006360124902534271
- name: gamma_z.gaussian.ratio_25.bin_51
  value: 0.7155138025373132
  stderr: 0.0031227162075678915
- name: density_ratio_z.gaussian.ratio_25.bin_51
  value: 1.1245280928850498
  stderr: 0.006908422652819269
- name: gamma_z.gaussian.ratio_25.bin_52
  value: 0.6951204133363049
  stderr: 0.0035641594563605907
- name: density_ratio_z.gaussian.ratio_25.bin_52
  value: 1.182607743888989
  stderr: 0.008659173199077953
- name: gamma_z.gaussian.ratio_25.bin_53
  value: 0.6665627940453418
  stderr: 0.004246062609317261
- name: density_ratio_z.gaussian.ratio_25.bin_53
  value: 1.2466876345300724
  stderr: 0.009746494936154447
- name: gamma_z.gaussian.ratio_25.bin_54
  value: 0.6377025449445745
  stderr: 0.004615995836254999
- name: density_ratio_z.gaussian.ratio_25.bin_54
  value: 1.3221575305525357
  stderr: 0.01164818735080039
- name: gamma_z.gaussian.ratio_25.bin_55
  value: 0.599142922517525
  stderr: 0.003910705589004766
- name: density_ratio_z.gaussian.ratio_25.bin_55
  value: 1.4283570599718285
  stderr: 0.012746925872210624
- name: gamma_z.gaussian.ratio_25.bin_56
  value: 0.5628779312294283
  stderr: 0.0037664332336966484
- name: density_ratio_z.gaussian.ratio_25.bin_56
  value: 1.521699566576971
  stderr: 0.011258607198307319
- name: gamma_z.gaussian.ratio_25.bin_57
  value: 0.5259211783134672
  stderr: 0.0029944541647605426
- name: density_ratio_z.gaussian.ratio_25.bin_57
  value: 1.6277633440269275
  stderr: 0.010101545077011474
- name: gamma_z.gaussian.ratio_25.bin_58
  value: 0.4791105882510332
  stderr: 0.00282548626479564
- name: density_ratio_z.gaussian.ratio_25.bin_58
  value: 1.7657803390224127
  stderr: 0.0129861378414504
- name: gamma_z.gaussian.ratio_25.bin_59
  value: 0.4313066741854941
  stderr: 0.002603623750980264
- name: density_ratio_z.gaussian.ratio_25.bin_59
  value: 1.9214908335565013
  stderr: 0.018149367837035135
- name: gamma_z.gaussian.ratio_25.bin_60
  value: 0.3757014159266097
  stderr: 0.0023551950868659164
- name: density_ratio_z.gaussian.ratio_25.bin_60
  value: 2.160568843188261
  stderr: 0.02033055423577612
- name: gamma_z.gaussian.ratio_25.bin_61
  value: 0.30980032584068545
  stderr: 0.0012901144558680575
- name: density_ratio_z.gaussian.ratio_25.bin_61
  value: 2.5363983449275023
  stderr: 0.019881551074528183
- name: gamma_z.gaussian.ratio_25.bin_62
  value: 0.21690701710898647
  stderr: 0.001344383764621795
- name: density_ratio_z.gaussian.ratio_25.bin_62
  value: 3.387299104587893
  stderr: 0.03801053894507713
- name: gamma_z.gaussian.ratio_25.bin_63
  value: 0.12329910555670152
  stderr: 0.0008183076850798337
- name: density_ratio_z.gaussian.ratio_25.bin_63
  value: 5.565615997997439
  stderr: 0.0593841528665927
- name: bulk_gamma.maxwell.ratio_1
  value: 0.9292490434710713
  stderr: 0.0011036892805689426
  headline: true
- name: centre_gamma.maxwell.ratio_1
  value: 0.8788832146262753
  stderr: 0.002633708228671142
  headline: true
- name: pooled_central_gamma.maxwell.ratio_1
  value: 0.9820851175713857
  stderr: 0.0017599816425023203
- name: stationarity_z.bulk_gamma.maxwell.ratio_1
  value: -1.2085212531167004
  stderr: 1.0
- name: stationarity_z.centre_gamma.maxwell.ratio_1
  value: 0.5560701155516766
  stderr: 1.0
- name: stationarity_z.wall_gamma.maxwell.ratio_1
  value: -1.0261334023722808
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.maxwell.ratio_1
  value: -0.47276200296593124
  stderr: 1.0
- name: emission_energy_over_heating.a.maxwell.ratio_1
  value: 3.0009897792866744
  stderr: 0.00405288356055836
- name: wall_power.a.maxwell.ratio_1
  value: 2.9461180238965703
  stderr: 0.009196052891459765
- name: emission_energy_over_heating.b.maxwell.ratio_1
  value: 2.985529521208954
  stderr: 0.012775407557612896
- name: wall_power.b.maxwell.ratio_1
  value: 0.5710594484478423
  stderr: 0.004669414745108404
- name: emission_energy_over_heating_exact.maxwell.ratio_1
  value: 3.0
  stderr: 0.0
- name: wall_gamma.maxwell.ratio_1
  value: 0.9734909326233694
  stderr: 0.004467181938144794
  headline: true
- name: bulk_dome.maxwell.ratio_1
  value: -0.059509857382993414
  stderr: 0.0013115151559238755
- name: wall_to_bulk_change.maxwell.ratio_1
  value: -0.0442418891522981
  stderr: 0.004787724356584098
- name: bulk_dome_over_wall_change.maxwell.ratio_1
  value: 1.3451020859018232
  stderr: 0.15178305474010723
- name: wall_nearer_heating_ratio_than_bulk.maxwell.ratio_1
  value: 0.0442418891522981
  stderr: 0.004787724356584098
- name: wall_density_ratio.maxwell.ratio_1
  value: 2.376730763054008
  stderr: 0.021580903526203957
- name: centre_density_ratio.maxwell.ratio_1
  value: 0.6510983916745097
  stderr: 0.0044918972530462965
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_1
  value: 0.010860032755982019
  stderr: 0.0016025607441641344
  headline: true
- name: bulk_gamma.maxwell.ratio_5
  value: 0.8740286717364499
  stderr: 0.0014499592495272491
  headline: true
- name: centre_gamma.maxwell.ratio_5
  value: 0.8567950346692232
  stderr: 0.0021989249112425264
  headline: true
- name: pooled_central_gamma.maxwell.ratio_5
  value: 0.9060222191161683
  stderr: 0.0020081063797975805
- name: stationarity_z.bulk_gamma.maxwell.ratio_5
  value: -0.41569531228973755
  stderr: 1.0
- name: stationarity_z.centre_gamma.maxwell.ratio_5
  value: 0.4582047583370481
  stderr: 1.0
- name: stationarity_z.wall_gamma.maxwell.ratio_5
  value: -1.4716603601724878
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.maxwell.ratio_5
  value: -0.2152709684772963
  stderr: 1.0
- name: emission_energy_over_heating.a.maxwell.ratio_5
  value: 3.0011482855518326
  stderr: 0.005031173015984636
- name: wall_power.a.maxwell.ratio_5
  value: 2.6628821395607383
  stderr: 0.01633868716040672
- name: emission_energy_over_heating.b.maxwell.ratio_5
  value: 3.012293625769064
  stderr: 0.011543466238787636
- name: wall_power.b.maxwell.ratio_5
  value: 5.586833182298513
  stderr: 0.04841484339531568
- name: emission_energy_over_heating_exact.maxwell.ratio_5
  value: 3.0
  stderr: 0.0
- name: wall_gamma.maxwell.ratio_5
  value: 0.38209466845979995
  stderr: 0.0015568780837531525
  headline: true
- name: bulk_dome.maxwell.ratio_5
  value: -0.015023974247193594
  stderr: 0.0017270908366562214
- name: wall_to_bulk_change.maxwell.ratio_5
  value: 0.49193400327665
  stderr: 0.002247114094187882
- name: bulk_dome_over_wall_change.maxwell.ratio_5
  value: -0.030540629733099643
  stderr: 0.0034934614401117307
- name: wall_nearer_heating_ratio_than_bulk.maxwell.ratio_5
  value: 0.49193400327664993
  stderr: 0.002247114094187949
- name: wall_density_ratio.maxwell.ratio_5
  value: 3.750223736032138
  stderr: 0.02372669461723767
- name: centre_density_ratio.maxwell.ratio_5
  value: 0.6599385245267598
  stderr: 0.004087771659616941
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_5
  value: 0.00616997153990384
  stderr: 0.0022001720772092735
  headline: true
- name: bulk_gamma.maxwell.ratio_25
  value: 0.8189368808324402
  stderr: 0.001123779164384178
  headline: true
- name: centre_gamma.maxwell.ratio_25
  value: 0.8287415570846859
  stderr: 0.0021958093515853905
  headline: true
- name: pooled_central_gamma.maxwell.ratio_25
  value: 0.8315996324132414
  stderr: 0.001331885212793717
- name: stationarity_z.bulk_gamma.maxwell.ratio_25
  value: 0.8484040154595138
  stderr: 1.0
- name: stationarity_z.centre_gamma.maxwell.ratio_25
  value: 0.7198376371574937
  stderr: 1.0
- name: stationarity_z.wall_gamma.maxwell.ratio_25
  value: 0.20602720885277068
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.maxwell.ratio_25
  value: -0.9694217653152135
  stderr: 1.0
- name: emission_energy_over_heating.a.maxwell.ratio_25
  value: 2.995216447138471
  stderr: 0.004884304158816051
- name: wall_power.a.maxwell.ratio_25
  value: -11.200878301717049
  stderr: 0.12053072239832745
- name: emission_energy_over_heating.b.maxwell.ratio_25
  value: 2.9973376544199817
  stderr: 0.0084925323884626
- name: wall_power.b.maxwell.ratio_25
  value: 70.7834757556719
  stderr: 0.5834936054087919
- name: emission_energy_over_heating_exact.maxwell.ratio_25
  value: 3.0
  stderr: 0.0
- name: wall_gamma.maxwell.ratio_25
  value: 0.1565586650585078
  stderr: 0.0008188048002277943
  headline: true
- name: bulk_dome.maxwell.ratio_25
  value: 0.02076898482902989
  stderr: 0.0018899085614907283
- name: wall_to_bulk_change.maxwell.ratio_25
  value: 0.6623782157739324
  stderr: 0.0015035136818785033
- name: bulk_dome_over_wall_change.maxwell.ratio_25
  value: 0.031355174935460556
  stderr: 0.00287273890211541
- name: wall_nearer_heating_ratio_than_bulk.maxwell.ratio_25
  value: 0.6623782157739324
  stderr: 0.0015035136818785772
- name: wall_density_ratio.maxwell.ratio_25
  value: 5.219491264774782
  stderr: 0.035081233226434715
- name: centre_density_ratio.maxwell.ratio_25
  value: 0.6520486295363417
  stderr: 0.004091538531297244
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_25
  value: -0.0018281596163410851
  stderr: 0.0016849858084349533
  headline: true
- name: bulk_gamma_spread.maxwell.ratio_5_minus_ratio_1
  value: -0.055220371734621354
  stderr: 0.001822227168421219
- name: bulk_gamma_spread.maxwell.ratio_25_minus_ratio_5
  value: -0.05509179090400973
  stderr: 0.001834464890804298
- name: gamma_z.maxwell.ratio_1.bin_0
  value: 0.9746427279830545
  stderr: 0.005071967449309002
- name: density_ratio_z.maxwell.ratio_1.bin_0
  value: 2.3481340322650404
  stderr: 0.041173715769169505
- name: gamma_z.maxwell.ratio_1.bin_1
  value: 0.9808506267653156
  stderr: 0.005781202638075056
- name: density_ratio_z.maxwell.ratio_1.bin_1
  value: 2.3095517503347267
  stderr: 0.03654521234178304
- name: gamma_z.maxwell.ratio_1.bin_2
  value: 0.9800118051306347
  stderr: 0.004880727852733839
- name: density_ratio_z.maxwell.ratio_1.bin_2
  value: 2.2443739673007963
  stderr: 0.03173723927633732
- name: gamma_z.maxwell.ratio_1.bin_3
  value: 0.9755504089053328
  stderr: 0.005253377034614065
- name: density_ratio_z.maxwell.ratio_1.bin_3
  value: 2.154003370978447
  stderr: 0.031658733125950675
- name: gamma_z.maxwell.ratio_1.bin_4
  value: 0.9818682767463015
  stderr: 0.005766814783549704
- name: density_ratio_z.maxwell.ratio_1.bin_4
  value: 2.047791965775051
  stderr: 0.03030483064021115
- name: gamma_z.maxwell.ratio_1.bin_5
  value: 0.9799739623900938
  stderr: 0.0046160259001460195
- name: density_ratio_z.maxwell.ratio_1.bin_5
  value: 1.9768668874540098
  stderr: 0.03471318931221964
- name: gamma_z.maxwell.ratio_1.bin_6
  value: 0.9676067494663061
  stderr: 0.006159019138688017
- name: density_ratio_z.maxwell.ratio_1.bin_6
  value: 1.924671768477504
  stderr: 0.030817261765922938
- name: gamma_z.maxwell.ratio_1.bin_7
  value: 0.9744031806105437
  stderr: 0.0066908324538328436
- name: density_ratio_z.maxwell.ratio_1.bin_7
  value: 1.8326511549101647
  stderr: 0.0298289266375144
- name: gamma_z.maxwell.ratio_1.bin_8
  value: 0.9757409983004007
  stderr: 0.0051018020201058925
- name: density_ratio_z.maxwell.ratio_1.bin_8
  value: 1.7515152952024657
  stderr: 0.030081348233418608
- name: gamma_z.maxwell.ratio_1.bin_9
  value: 0.9766133483350928
  stderr: 0.004643283209990091
- name: density_ratio_z.maxwell.ratio_1.bin_9
  value: 1.6713041132863935
  stderr: 0.026532958493256167
- name: gamma_z.maxwell.ratio_1.bin_10
  value: 0.9787207247503293
  stderr: 0.005301983383392536
- name: density_ratio_z.maxwell.ratio_1.bin_10
  value: 1.6128924276673506
  stderr: 0.02412323843257436
- name: gamma_z.maxwell.ratio_1.bin_11
  value: 0.9756062387856175
  stderr: 0.005994470261385698
- name: density_ratio_z.maxwell.ratio_1.bin_11
  value: 1.5407570436022164
  stderr: 0.024152445417887497
- name: gamma_z.maxwell.ratio_1.bin_12
  value: 0.9803805803641426
  stderr: 0.005132571687829821
- name: density_ratio_z.maxwell.ratio_1.bin_12
  value: 1.465137604278027
  stderr: 0.021939909299099714
- name: gamma_z.maxwell.ratio_1.bin_13
  value: 0.9806791623536688
  stderr: 0.004503724260851447
- name: density_ratio_z.maxwell.ratio_1.bin_13
  value: 1.390897118169247
  stderr: 0.02132592992299393
- name: gamma_z.maxwell.ratio_1.bin_14
  value: 0.9744325803093277
  stderr: 0.0044330501943783615
- name: density_ratio_z.maxwell.ratio_1.bin_14
  value: 1.3247166690144765
  stderr: 0.018421297958216214
- name: gamma_z.maxwell.ratio_1.bin_15
  value: 0.9690274394391323
  stderr: 0.004571158283700302
- name: density_ratio_z.maxwell.ratio_1.bin_15
  value: 1.263405089822514
  stderr: 0.016984632199117063
- name: gamma_z.maxwell.ratio_1.bin_16
  value: 0.9694121964844206
  stderr: 0.004339439182373249
- name: density_ratio_z.maxwell.ratio_1.bin_16
  value: 1.1867155071880655
  stderr: 0.01830299622302186
- name: gamma_z.maxwell.ratio_1.bin_17
  value: 0.9720624945501006
  stderr: 0.003438557005124194
- name: density_ratio_z.maxwell.ratio_1.bin_17
  value: 1.1171578304740963
  stderr: 0.015305883774739933
- name: gamma_z.maxwell.ratio_1.bin_18
  value: 0.9633344773232417
  stderr: 0.0051815398410911566
- name: density_ratio_z.maxwell.ratio_1.bin_18
  value: 1.0689957085711923
  stderr: 0.015202681750800884
- name: gamma_z.maxwell.ratio_1.bin_19
  value: 0.9566303851604191
  stderr: 0.003837617084110824
- name: density_ratio_z.maxwell.ratio_1.bin_19
  value: 1.01499163262763
  stderr: 0.013115845534456116
- name: gamma_z.maxwell.ratio_1.bin_20
  value: 0.9556139669277289
  stderr: 0.003596604278483633
- name: density_ratio_z.maxwell.ratio_1.bin_20
  value: 0.9521503400340185
  stderr: 0.011198509591541062
- name: gamma_z.maxwell.ratio_1.bin_21
  value: 0.9529671416662592
  stderr: 0.004853343585741995
- name: density_ratio_z.maxwell.ratio_1.bin_21
  value: 0.8996407795319762
  stderr: 0.010409219300339995
- name: gamma_z.maxwell.ratio_1.bin_22
  value: 0.9437459324897448
  stderr: 0.004486541306572778
- name: density_ratio_z.maxwell.ratio_1.bin_22
  value: 0.8619553774735113
  stderr: 0.008733206807485187
- name: gamma_z.maxwell.ratio_1.bin_23
  value: 0.9311525368240562
  stderr: 0.004044717050373594
- name: density_ratio_z.maxwell.ratio_1.bin_23
  value: 0.8240000092041776
  stderr: 0.007642947802800234
- name: gamma_z.maxwell.ratio_1.bin_24
  value: 0.927776282301766
  stderr: 0.003220837276775602
- name: density_ratio_z.maxwell.ratio_1.bin_24
  value: 0.7847409893819874
  stderr: 0.007937271370193047
- name: gamma_z.maxwell.ratio_1.bin_25
  value: 0.9193917097483971
  stderr: 0.003146025883822236
- name: density_ratio_z.maxwell.ratio_1.bin_25
  value: 0.7506342956915011
  stderr: 0.007110050731066831
- name: gamma_z.maxwell.ratio_1.bin_26
  value: 0.9136068761309986
  stderr: 0.004360990300555136
- name: density_ratio_z.maxwell.ratio_1.bin_26
  value: 0.7211223004593885
  stderr: 0.006155769722231778
- name: gamma_z.maxwell.ratio_1.bin_27
  value: 0.9056433860385855
  stderr: 0.003963031551355054
- name: density_ratio_z.maxwell.ratio_1.bin_27
  value: 0.6966311480561075
  stderr: 0.005683449166377963
- name: gamma_z.maxwell.ratio_1.bin_28
  value: 0.8863013337670901
  stderr: 0.00228561816589304
- name: density_ratio_z.maxwell.ratio_1.bin_28
  value: 0.6833583920124587
  stderr: 0.005773539108094353
- name: gamma_z.maxwell.ratio_1.bin_29
  value: 0.8774965197890575
  stderr: 0.002416599581105441
- name: density_ratio_z.maxwell.ratio_1.bin_29
  value: 0.6672218596130176
  stderr: 0.005721574609265764
- name: gamma_z.maxwell.ratio_1.bin_30
  value: 0.8814917902088607
  stderr: 0.0037923004025797367
- name: density_ratio_z.maxwell.ratio_1.bin_30
  value: 0.6481847662204218
  stderr: 0.005373164842773482
- name: gamma_z.maxwell.ratio_1.bin_31
  value: 0.8752924043800345
  stderr: 0.0032649420919684236
- name: density_ratio_z.maxwell.ratio_1.bin_31
  value: 0.6505218091334877
  stderr: 0.005074283998932326
- name: gamma_z.maxwell.ratio_1.bin_32
  value: 0.8772503594289905
  stderr: 0.0037824940465310533
- name: density_ratio_z.maxwell.ratio_1.bin_32
  value: 0.6516751430568406
  stderr: 0.004414801362905568
- name: gamma_z.maxwell.ratio_1.bin_33
  value: 0.8814983044872149
  stderr: 0.003284825725750798
- name: density_ratio_z.maxwell.ratio_1.bin_33
  value: 0.6565068317245911
  stderr: 0.0036571213028598363
- name: gamma_z.maxwell.ratio_1.bin_34
  value: 0.881831985152485
  stderr: 0.002656947095935414
- name: density_ratio_z.maxwell.ratio_1.bin_34
  value: 0.6708592580273182
  stderr: 0.003929088327923107
- name: gamma_z.maxwell.ratio_1.bin_35
  value: 0.8945937092434493
  stderr: 0.003255385987800622
- name: density_ratio_z.maxwell.ratio_1.bin_35
  value: 0.6844557017389049
  stderr: 0.004555678170018548
- name: gamma_z.maxwell.ratio_1.bin_36
  value: 0.9065755271007557
  stderr: 0.0034854266741069146
- name: density_ratio_z.maxwell.ratio_1.bin_36
  value: 0.7017978624620295
  stderr: 0.0058700192265420045
- name: gamma_z.maxwell.ratio_1.bin_37
  value: 0.9109621534003886
  stderr: 0.003137327607984241
- name: density_ratio_z.maxwell.ratio_1.bin_37
  value: 0.7256974049751089
  stderr: 0.00655232352313229
- name: gamma_z.maxwell.ratio_1.bin_38
  value: 0.9202166622192297
  stderr: 0.002957957778459235
- name: density_ratio_z.maxwell.ratio_1.bin_38
  value: 0.7546632635772921
  stderr: 0.006637503468817287
- name: gamma_z.maxwell.ratio_1.bin_39
  value: 0.9319768330758897
  stderr: 0.004297274893410792
- name: density_ratio_z.maxwell.ratio_1.bin_39
  value: 0.7865975510537805
  stderr: 0.007681044823310054
- name: gamma_z.maxwell.ratio_1.bin_40
  value: 0.9386384050020818
  stderr: 0.0034259693187515356
- name: density_ratio_z.maxwell.ratio_1.bin_40
  value: 0.8307461795282837
  stderr: 0.008314545798004634
- name: gamma_z.maxwell.ratio_1.bin_41
  value: 0.9498231496076301
  stderr: 0.0034478403971301887
- name: density_ratio_z.maxwell.ratio_1.bin_41
  value: 0.8716639830917368
  stderr: 0.009921917215729947
- name: gamma_z.maxwell.ratio_1.bin_42
  value: 0.9533539925348259
  stderr: 0.004024884751529625
- name: density_ratio_z.maxwell.ratio_1.bin_42
  value: 0.9188281467062961
  stderr: 0.011208916506087706
- name: gamma_z.maxwell.ratio_1.bin_43
  value: 0.968680379163338
  stderr: 0.0027741966112694834
- name: density_ratio_z.maxwell.ratio_1.bin_43
  value: 0.9591601207981927
  stderr: 0.012668253430530635
- name: gamma_z.maxwell.ratio_1.bin_44
  value: 0.971059242727675
  stderr: 0.003996004530745991
- name: density_ratio_z.maxwell.ratio_1.bin_44
  value: 1.0192721703080787
  stderr: 0.017086619671436522
- name: gamma_z.maxwell.ratio_1.bin_45
  value: 0.9696844340506712
  stderr: 0.003664678653802363
- name: density_ratio_z.maxwell.ratio_1.bin_45
  value: 1.0729283779814356
  stderr: 0.017862538282783166
- name: gamma_z.maxwell.ratio_1.bin_46
  value: 0.9718215769825158
  stderr: 0.003471706833730783
- name: density_ratio_z.maxwell.ratio_1.bin_46
  value: 1.133263988237268
  stderr: 0.019173077378629486
- name: gamma_z.maxwell.ratio_1.bin_47
  value: 0.9760832431063793
  stderr: 0.0034114185542731216
- name: density_ratio_z.maxwell.ratio_1.bin_47
  value: 1.2092613933260676
  stderr: 0.020633702879479545
- name: gamma_z.maxwell.ratio_1.bin_48
  value: 0.9793822304898832
  stderr: 0.003218707933877832
- name: density_ratio_z.maxwell.ratio_1.bin_48
  value: 1.281172668832243
  stderr: 0.020652331545111872
- name: gamma_z.maxwell.ratio_1.bin_49
  value: 0.982042508456009
  stderr: 0.004437642362002085
- name: density_ratio_z.maxwell.ratio_1.bin_49
  value: 1.3448317218810422
  stderr: 0.021320286178965635
- name: gamma_z.maxwell.ratio_1.bin_50
  value: 0.9832882416364249
  stderr: 0.004912961594857122
- name: density_ratio_z.maxwell.ratio_1.bin_50
  value: 1.4199868048828568
  stderr: 0.022973722079615864
- name: gamma_z.maxwell.ratio_1.bin_51
  value: 0.9712864267726499
  stderr: 0.004682227085460697
- name: density_ratio_z.maxwell.ratio_1.bin_51
  value: 1.5068671193721552
  stderr: 0.02012795843194806
- name: gamma_z.maxwell.ratio_1.bin_52
  value: 0.9723475265374674
  stderr: 0.004071571069359471
- name: density_ratio_z.maxwell.ratio_1.bin_52
  value: 1.5750825283925816
  stderr: 0.02403678838515534
- name: gamma_z.maxwell.ratio_1.bin_53
  value: 0.9762678203521677
  stderr: 0.0054410540418233936
- name: density_ratio_z.maxwell.ratio_1.bin_53
  value: 1.6480941074723148
  stderr: 0.024861668457914345
- name: gamma_z.maxwell.ratio_1.bin_54
  value: 0.9786771780320965
  stderr: 0.00518876101489932
- name: density_ratio_z.maxwell.ratio_1.bin_54
  value: 1.7244448417240117
  stderr: 0.027924094411662454
- name: gamma_z.maxwell.ratio_1.bin_55
  value: 0.9815290304473467
  stderr: 0.005025948196146414
- name: density_ratio_z.maxwell.ratio_1.bin_55
  value: 1.7942910831624035
  stderr: 0.030764885702270574
- name: gamma_z.maxwell.ratio_1.bin_56
  value: 0.9809901049521543
  stderr: 0.005825608649652122
- name: density_ratio_z.maxwell.ratio_1.bin_56
  value: 1.8735323352262871
  stderr: 0.030336239596780484
- name: gamma_z.maxwell.ratio_1.bin_57
  value: 0.9822762100723202
  stderr: 0.006274918237504679
- name: density_ratio_z.maxwell.ratio_1.bin_57
  value: 1.9648157271181823
  stderr: 0.033364879068526324
- name: gamma_z.maxwell.ratio_1.bin_58
  value: 0.9879307653614579
  stderr: 0.005734266784013242
- name: density_ratio_z.maxwell.ratio_1.bin_58
  value: 2.0259884397205146
  stderr: 0.03270591768125511
- name: gamma_z.maxwell.ratio_1.bin_59
  value: 0.9825142166868064
  stderr: 0.0052260499453512564
- name: density_ratio_z.maxwell.ratio_1.bin_59
  value: 2.117841910552864
  stderr: 0.03660548739251682
- name: gamma_z.maxwell.ratio_1.bin_60
  value: 0.9825750377149721
  stderr: 0.006140133768232299
- name: density_ratio_z.maxwell.ratio_1.bin_60
  value: 2.1967288018160875
  stderr: 0.04046407037236195
- name: gamma_z.maxwell.ratio_1.bin_61
  value: 0.9774710030722333
  stderr: 0.005022426447751287
- name: density_ratio_z.maxwell.ratio_1.bin_61
  value: 2.2850549092521226
  stderr: 0.04097125990122733
- name: gamma_z.maxwell.ratio_1.bin_62
  value: 0.9781756575324132
  stderr: 0.0069733783658605395
- name: density_ratio_z.maxwell.ratio_1.bin_62
  value: 2.337302709922834
  stderr: 0.04287120154486278
- name: gamma_z.maxwell.ratio_1.bin_63
  value: 0.9716620313936546
  stderr: 0.007307404317622908
- name: density_ratio_z.maxwell.ratio_1.bin_63
  value: 2.4057896184358394
  stderr: 0.04918334533746665
- name: gamma_z.maxwell.ratio_5.bin_0
  value: 0.38526188360429475
  stderr: 0.0026164478875956776
- name: density_ratio_z.maxwell.ratio_5.bin_0
  value: 3.717722038519019
  stderr: 0.05028962155075161
- name: gamma_z.maxwell.ratio_5.bin_1
  value: 0.42878210972894404
  stderr: 0.0023016153907245594
- name: density_ratio_z.maxwell.ratio_5.bin_1
  value: 3.2941286445066003
  stderr: 0.05039904196746635
- name: gamma_z.maxwell.ratio_5.bin_2
  value: 0.48818340642047053
  stderr: 0.0036749783488132367
- name: density_ratio_z.maxwell.ratio_5.bin_2
  value: 2.8781768193411694
  stderr: 0.04338138684679822
- name: gamma_z.maxwell.ratio_5.bin_3
  value: 0.5456591433604076
  stderr: 0.003087623434505655
- name: density_ratio_z.maxwell.ratio_5.bin_3
  value: 2.536247775559854
  stderr: 0.03991138327580067
- name: gamma_z.maxwell.ratio_5.bin_4
  value: 0.5944374632223419
  stderr: 0.003074950598443136
- name: density_ratio_z.maxwell.ratio_5.bin_4
  value: 2.316385842582861
  stderr: 0.02838718746313124
- name: gamma_z.maxwell.ratio_5.bin_5
  value: 0.6325445763695464
  stderr: 0.0027723976148245444
- name: density_ratio_z.maxwell.ratio_5.bin_5
  value: 2.136023492079555
  stderr: 0.026218974234127744
- name: gamma_z.maxwell.ratio_5.bin_6
  value: 0.6686327274235851
  stderr: 0.003805008216434098
- name: density_ratio_z.maxwell.ratio_5.bin_6
  value: 1.958652030355279
  stderr: 0.022811391521435805
- name: gamma_z.maxwell.ratio_5.bin_7
  value: 0.6974244188102269
  stderr: 0.003732220005403854
- name: density_ratio_z.maxwell.ratio_5.bin_7
  value: 1.8371271101050293
  stderr: 0.015994251370904426
- name: gamma_z.maxwell.ratio_5.bin_8
  value: 0.7265429635618307
  stderr: 0.0035049957275362816
- name: density_ratio_z.maxwell.ratio_5.bin_8
  value: 1.72803775177312
  stderr: 0.018374111631877597
- name: gamma_z.maxwell.ratio_5.bin_9
  value: 0.743742323960325
  stderr: 0.0050103197192479815
- name: density_ratio_z.maxwell.ratio_5.bin_9
  value: 1.630243763354121
  stderr: 0.017362871454118432
- name: gamma_z.maxwell.ratio_5.bin_10
  value: 0.7707477991613575
  stderr: 0.0029734610428204865
- name: density_ratio_z.maxwell.ratio_5.bin_10
  value: 1.534544444487856
  stderr: 0.013696392218825444
- name: gamma_z.maxwell.ratio_5.bin_11
  value: 0.7924565684946763
  stderr: 0.0031020845554891887
- name: density_ratio_z.maxwell.ratio_5.bin_11
  value: 1.4412689142146131
  stderr: 0.012741443380318488
- name: gamma_z.maxwell.ratio_5.bin_12
  value: 0.8076331325268709
  stderr: 0.0031987045211355363
- name: density_ratio_z.maxwell.ratio_5.bin_12
  value: 1.3653328628037202
  stderr: 0.014443170006103477
- name: gamma_z.maxwell.ratio_5.bin_13
  value: 0.824956592966909
  stderr: 0.0034885807022819212
- name: density_ratio_z.maxwell.ratio_5.bin_13
  value: 1.2894294050448871
  stderr: 0.010737475590790862
- name: gamma_z.maxwell.ratio_5.bin_14
  value: 0.8377453693472884
  stderr: 0.004921905971979234
- name: density_ratio_z.maxwell.ratio_5.bin_14
  value: 1.2164942885871954
  stderr: 0.010133091692976983
- name: gamma_z.maxwell.ratio_5.bin_15
  value: 0.8544001721884524
  stderr: 0.0049368709333727214
- name: density_ratio_z.maxwell.ratio_5.bin_15
  value: 1.1453378070447833
  stderr: 0.00935406398100837
- name: gamma_z.maxwell.ratio_5.bin_16
  value: 0.8661506290112734
  stderr: 0.003578247081037155
- name: density_ratio_z.maxwell.ratio_5.bin_16
  value: 1.0845367604355505
  stderr: 0.010320839899567997
- name: gamma_z.maxwell.ratio_5.bin_17
  value: 0.8716353279750704
  stderr: 0.0032437667152436112
- name: density_ratio_z.maxwell.ratio_5.bin_17
  value: 1.031863488461779
  stderr: 0.008230766349942135
- name: gamma_z.maxwell.ratio_5.bin_18
  value: 0.8757941076380724
  stderr: 0.004455210560696259
- name: density_ratio_z.maxwell.ratio_5.bin_18
  value: 0.9854315401932658
  stderr: 0.008614150763601
- name: gamma_z.maxwell.ratio_5.bin_19
  value: 0.8850718659318418
  stderr: 0.003388275652020849
- name: density_ratio_z.maxwell.ratio_5.bin_19
  value: 0.9359745832378931
  stderr: 0.0063965431913474815
- name: gamma_z.maxwell.ratio_5.bin_20
  value: 0.886420453670126
  stderr: 0.0036821744978362395
- name: density_ratio_z.maxwell.ratio_5.bin_20
  value: 0.8940547734338815
  stderr: 0.006169245135000956
- name: gamma_z.maxwell.ratio_5.bin_21
  value: 0.8837358050191708
  stderr: 0.004567530629066405
- name: density_ratio_z.maxwell.ratio_5.bin_21
  value: 0.8541053936653833
  stderr: 0.006226896298523141
- name: gamma_z.maxwell.ratio_5.bin_22
  value: 0.8872848975552782
  stderr: 0.00368417537132112
- name: density_ratio_z.maxwell.ratio_5.bin_22
  value: 0.8155240150415204
  stderr: 0.004555961833024383
- name: gamma_z.maxwell.ratio_5.bin_23
  value: 0.8809340493386412
  stderr: 0.003917402020909401
- name: density_ratio_z.maxwell.ratio_5.bin_23
  value: 0.78966034301037
  stderr: 0.004785621123642841
- name: gamma_z.maxwell.ratio_5.bin_24
  value: 0.8794546610098835
  stderr: 0.003717349565996406
- name: density_ratio_z.maxwell.ratio_5.bin_24
  value: 0.7545429847907408
  stderr: 0.00511276029475847
- name: gamma_z.maxwell.ratio_5.bin_25
  value: 0.8759538116160276
  stderr: 0.004098036307240676
- name: density_ratio_z.maxwell.ratio_5.bin_25
  value: 0.7291406420957797
  stderr: 0.004374511694372982
- name: gamma_z.maxwell.ratio_5.bin_26
  value: 0.8674549933707356
  stderr: 0.002686034727585674
- name: density_ratio_z.maxwell.ratio_5.bin_26
  value: 0.7102622778725315
  stderr: 0.004183899813976152
- name: gamma_z.maxwell.ratio_5.bin_27
  value: 0.8623211689677421
  stderr: 0.0035974885236902516
- name: density_ratio_z.maxwell.ratio_5.bin_27
  value: 0.6915299955665498
  stderr: 0.0030884021956076087
- name: gamma_z.maxwell.ratio_5.bin_28
  value: 0.8624026308008516
  stderr: 0.0031280902952125636
- name: density_ratio_z.maxwell.ratio_5.bin_28
  value: 0.6763006872661473
  stderr: 0.003508694866625801
- name: gamma_z.maxwell.ratio_5.bin_29
  value: 0.8601088371969687
  stderr: 0.0036845284470555426
- name: density_ratio_z.maxwell.ratio_5.bin_29
  value: 0.6670649242612054
  stderr: 0.004085876680111987
- name: gamma_z.maxwell.ratio_5.bin_30
  value: 0.8551137417205492
  stderr: 0.003097908381323265
- name: density_ratio_z.maxwell.ratio_5.bin_30
  value: 0.6632886986984083
  stderr: 0.004282809440642088
- name: gamma_z.maxwell.ratio_5.bin_31
  value: 0.8549527135413691
  stderr: 0.0025846679389567653
- name: density_ratio_z.maxwell.ratio_5.bin_31
  value: 0.6604736813235561
  stderr: 0.004671593876285322
- name: gamma_z.maxwell.ratio_5.bin_32
  value: 0.8578687227460757
  stderr: 0.00249269126680726
- name: density_ratio_z.maxwell.ratio_5.bin_32
  value: 0.6594036162993294
  stderr: 0.004061843333962705
- name: gamma_z.maxwell.ratio_5.bin_33
  value: 0.859244960668899
  stderr: 0.0033944545888531068
- name: density_ratio_z.maxwell.ratio_5.bin_33
  value: 0.6624593801223277
  stderr: 0.005304544945790933
- name: gamma_z.maxwell.ratio_5.bin_34
  value: 0.8620071596990679
  stderr: 0.0034072880013854786
- name: density_ratio_z.maxwell.ratio_5.bin_34
  value: 0.669482868678118
  stderr: 0.005536362430763771
- name: gamma_z.maxwell.ratio_5.bin_35
  value: 0.8615229375513168
  stderr: 0.003371376169442571
- name: density_ratio_z.maxwell.ratio_5.bin_35
  value: 0.676882737008385
  stderr: 0.005326064360789431
- name: gamma_z.maxwell.ratio_5.bin_36
  value: 0.866982380743118
  stderr: 0.003075189641156487
- name: density_ratio_z.maxwell.ratio_5.bin_36
  value: 0.6935998045083327
  stderr: 0.005480075249122456
- name: gamma_z.maxwell.ratio_5.bin_37
  value: 0.8747398603342184
  stderr: 0.0032910351974766816
- name: density_ratio_z.maxwell.ratio_5.bin_37
  value: 0.7125811120041968
  stderr: 0.004303224456898673
- name: gamma_z.maxwell.ratio_5.bin_38
  value: 0.8813491665621398
  stderr: 0.003510855970301168
- name: density_ratio_z.maxwell.ratio_5.bin_38
  value: 0.729149682618822
  stderr: 0.00504928629571596
- name: gamma_z.maxwell.ratio_5.bin_39
  value: 0.8827892072766882
  stderr: 0.003955576317878274
- name: density_ratio_z.maxwell.ratio_5.bin_39
  value: 0.7482841795117411
  stderr: 0.006133283882449866
- name: gamma_z.maxwell.ratio_5.bin_40
  value: 0.8874616169357176
  stderr: 0.003425914387022554
- name: density_ratio_z.maxwell.ratio_5.bin_40
  value: 0.7800460082618865
  stderr: 0.006129099786819709
- name: gamma_z.maxwell.ratio_5.bin_41
  value: 0.8881479555221569
  stderr: 0.003475788331746637
- name: density_ratio_z.maxwell.ratio_5.bin_41
  value: 0.8135252911820948
  stderr: 0.00509513157748367
- name: gamma_z.maxwell.ratio_5.bin_42
  value: 0.8890521035592835
  stderr: 0.005505623275709206
- name: density_ratio_z.maxwell.ratio_5.bin_42
  value: 0.850430473042381
  stderr: 0.005940596258104316
- name: gamma_z.maxwell.ratio_5.bin_43
  value: 0.8961888598023774
  stderr: 0.0029777846827995576
- name: density_ratio_z.maxwell.ratio_5.bin_43
  value: 0.8863422739840096
  stderr: 0.007378681336715529
- name: gamma_z.maxwell.ratio_5.bin_44
  value: 0.8910462949361966
  stderr: 0.004182788180574974
- name: density_ratio_z.maxwell.ratio_5.bin_44
  value: 0.9303583567812727
  stderr: 0.006971068177548339
- name: gamma_z.maxwell.ratio_5.bin_45
  value: 0.8786584906876663
  stderr: 0.0039000897975068655
- name: density_ratio_z.maxwell.ratio_5.bin_45
  value: 0.9858598769979791
  stderr: 0.009430598801795385
- name: gamma_z.maxwell.ratio_5.bin_46
  value: 0.8705479849466892
  stderr: 0.0028222877162252234
- name: density_ratio_z.maxwell.ratio_5.bin_46
  value: 1.0386021674113506
  stderr: 0.00996004015073953
- name: gamma_z.maxwell.ratio_5.bin_47
  value: 0.866520099231187
  stderr: 0.00230942529282301
- name: density_ratio_z.maxwell.ratio_5.bin_47
  value: 1.086845116104788
  stderr: 0.009982851513434917
- name: gamma_z.maxwell.ratio_5.bin_48
  value: 0.8607161396770913
  stderr: 0.0032030993748826944
- name: density_ratio_z.maxwell.ratio_5.bin_48
  value: 1.1400042966434027
  stderr: 0.01255331330958276
- name: gamma_z.maxwell.ratio_5.bin_49
  value: 0.8447340135669412
  stderr: 0.003653544888567465
- name: density_ratio_z.maxwell.ratio_5.bin_49
  value: 1.2174209108795975
  stderr: 0.013276086969082782
- name: gamma_z.maxwell.ratio_5.bin_50
  value: 0.8307663684985525
  stderr: 0.003483792953224376
- name: density_ratio_z.maxwell.ratio_5.bin_50
  value: 1.2887381038489085
  stderr: 0.014077317537918072
- name: gamma_z.maxwell.ratio_5.bin_51
  value: 0.8121921514090413
  stderr: 0.0031285724135411016
- name: density_ratio_z.maxwell.ratio_5.bin_51
  value: 1.3758330607818219
  stderr: 0.014263385638686319
- name: gamma_z.maxwell.ratio_5.bin_52
  value: 0.796940249395037
  stderr: 0.003317958340204456
- name: density_ratio_z.maxwell.ratio_5.bin_52
  value: 1.4512657145382415
  stderr: 0.011976417489035518
- name: gamma_z.maxwell.ratio_5.bin_53
  value: 0.778219309862504
  stderr: 0.003544812191468991
- name: density_ratio_z.maxwell.ratio_5.bin_53
  value: 1.5195886214011185
  stderr: 0.012784484173154
- name: gamma_z.maxwell.ratio_5.bin_54
  value: 0.7531778823057411
  stderr: 0.0029448629135914186
- name: density_ratio_z.maxwell.ratio_5.bin_54
  value: 1.6173584502280054
  stderr: 0.013328827655584172
- name: gamma_z.maxwell.ratio_5.bin_55
  value: 0.7303546293407956
  stderr: 0.002648663738380746
- name: density_ratio_z.maxwell.ratio_5.bin_55
  value: 1.7347341462300452
  stderr: 0.013710692974390048
- name: gamma_z.maxwell.ratio_5.bin_56
  value: 0.6954387998402679
  stderr: 0.0035048634320743273
- name: density_ratio_z.maxwell.ratio_5.bin_56
  value: 1.871855264233117
  stderr: 0.014721515899975769
- name: gamma_z.maxwell.ratio_5.bin_57
  value: 0.6643116292453723
  stderr: 0.0034567638555102246
- name: density_ratio_z.maxwell.ratio_5.bin_57
  value: 1.9955376608499438
  stderr: 0.0153095829822472
- name: gamma_z.maxwell.ratio_5.bin_58
  value: 0.6326295643340206
  stderr: 0.003758320133822641
- name: density_ratio_z.maxwell.ratio_5.bin_58
  value: 2.1504424997721587
  stderr: 0.0222173972952701
- name: gamma_z.maxwell.ratio_5.bin_59
  value: 0.5915182970109841
  stderr: 0.003283632606831625
- name: density_ratio_z.maxwell.ratio_5.bin_59
  value: 2.3477038878937133
  stderr: 0.02189160978250435
- name: gamma_z.maxwell.ratio_5.bin_60
  value: 0.5452673854490524
  stderr: 0.0030374727124314327
- name: density_ratio_z.maxwell.ratio_5.bin_60
  value: 2.577969121565933
  stderr: 0.030604480100042707
- name: gamma_z.maxwell.ratio_5.bin_61
  value: 0.49297042067309604
  stderr: 0.0036344407753815555
- name: density_ratio_z.maxwell.ratio_5.bin_61
  value: 2.8655942799065457
  stderr: 0.03314462058428743
- name: gamma_z.maxwell.ratio_5.bin_62
  value: 0.42762402609333156
  stderr: 0.0033905107417492187
- name: density_ratio_z.maxwell.ratio_5.bin_62
  value: 3.321609025220884
  stderr: 0.033446413717403645
- name: gamma_z.maxwell.ratio_5.bin_63
  value: 0.37919438070036526
  stderr: 0.002236311204123221
- name: density_ratio_z.maxwell.ratio_5.bin_63
  value: 3.78314969355789
  stderr: 0.04015603124425019
- name: gamma_z.maxwell.ratio_25.bin_0
  value: 0.15712343477819052
  stderr: 0.001503125818324073
- name: density_ratio_z.maxwell.ratio_25.bin_0
  value: 5.197017381161468
  stderr: 0.05953406373369876
- name: gamma_z.maxwell.ratio_25.bin_1
  value: 0.2115248349164844
  stderr: 0.0018837011035288391
- name: density_ratio_z.maxwell.ratio_25.bin_1
  value: 3.7590846795684594
  stderr: 0.04387144837299254
- name: gamma_z.maxwell.ratio_25.bin_2
  value: 0.2900012718822604
  stderr: 0.0024386267739359355
- name: density_ratio_z.maxwell.ratio_25.bin_2
  value: 2.8219353280849075
  stderr: 0.027954318689245687
- name: gamma_z.maxwell.ratio_25.bin_3
  value: 0.3528971942485837
  stderr: 0.00236086896654482
- name: density_ratio_z.maxwell.ratio_25.bin_3
  value: 2.372123362084168
  stderr: 0.021134957755520576
- name: gamma_z.maxwell.ratio_25.bin_4
  value: 0.40478720455625816
  stderr: 0.0024170939634106763
- name: density_ratio_z.maxwell.ratio_25.bin_4
  value: 2.092372488627805
  stderr: 0.017852927998933857
- name: gamma_z.maxwell.ratio_25.bin_5
  value: 0.4523297490026835
  stderr: 0.0026011141091721026
- name: density_ratio_z.maxwell.ratio_25.bin_5
  value: 1.8907140208836206
  stderr: 0.015142629520184568
- name: gamma_z.maxwell.ratio_25.bin_6
  value: 0.494235370192709
  stderr: 0.0037157995234095346
- name: density_ratio_z.maxwell.ratio_25.bin_6
  value: 1.7292568410917368
  stderr: 0.016977586270600455
- name: gamma_z.maxwell.ratio_25.bin_7
  value: 0.5348003570757306
  stderr: 0.003718088949666861
- name: density_ratio_z.maxwell.ratio_25.bin_7
  value: 1.5974643574430465
  stderr: 0.015340056107168872
- name: gamma_z.maxwell.ratio_25.bin_8
  value: 0.5734905643899461
  stderr: 0.004057059103774361
- name: density_ratio_z.maxwell.ratio_25.bin_8
  value: 1.473358181587998
  stderr: 0.015766072529073954
- name: gamma_z.maxwell.ratio_25.bin_9
  value: 0.611526227909346
  stderr: 0.003179674358573799
- name: density_ratio_z.maxwell.ratio_25.bin_9
  value: 1.3567100740786757
  stderr: 0.01357803323441267
- name: gamma_z.maxwell.ratio_25.bin_10
  value: 0.6488489918990475
  stderr: 0.003283883717878539
- name: density_ratio_z.maxwell.ratio_25.bin_10
  value: 1.2690809575660666
  stderr: 0.010326756988857521
- name: gamma_z.maxwell.ratio_25.bin_11
  value: 0.6776244175681393
  stderr: 0.0027888119812099293
- name: density_ratio_z.maxwell.ratio_25.bin_11
  value: 1.188648156287673
  stderr: 0.009791333288253025
- name: gamma_z.maxwell.ratio_25.bin_12
  value: 0.6986255033756424
  stderr: 0.003015814436814578
- name: density_ratio_z.maxwell.ratio_25.bin_12
  value: 1.1377014193746806
  stderr: 0.009637620449387842
- name: gamma_z.maxwell.ratio_25.bin_13
  value: 0.7223669366155041
  stderr: 0.0031636568465430474
- name: density_ratio_z.maxwell.ratio_25.bin_13
  value: 1.0808393963398029
  stderr: 0.00992411394045607
- name: gamma_z.maxwell.ratio_25.bin_14
  value: 0.7353464006876276
  stderr: 0.002264220164241477
- name: density_ratio_z.maxwell.ratio_25.bin_14
  value: 1.0337953713360293
  stderr: 0.007753308548570385
- name: gamma_z.maxwell.ratio_25.bin_15
  value: 0.7547790990873167
  stderr: 0.002703067948512633
- name: density_ratio_z.maxwell.ratio_25.bin_15
  value: 0.9903024592887945
  stderr: 0.006502964737764602
- name: gamma_z.maxwell.ratio_25.bin_16
  value: 0.7781662698144111
  stderr: 0.0033790274365881616
- name: density_ratio_z.maxwell.ratio_25.bin_16
  value: 0.9357411626930207
  stderr: 0.00584752304544419
- name: gamma_z.maxwell.ratio_25.bin_17
  value: 0.7928718800082961
  stderr: 0.0033744943596826765
- name: density_ratio_z.maxwell.ratio_25.bin_17
  value: 0.8924008501857008
  stderr: 0.006565684340057642
- name: gamma_z.maxwell.ratio_25.bin_18
  value: 0.8029696250957182
  stderr: 0.003340148987417911
- name: density_ratio_z.maxwell.ratio_25.bin_18
  value: 0.8548234910302174
  stderr: 0.004657955850639334
- name: gamma_z.maxwell.ratio_25.bin_19
  value: 0.8136998460883976
  stderr: 0.004135739102914712
- name: density_ratio_z.maxwell.ratio_25.bin_19
  value: 0.8249324455131718
  stderr: 0.004419002129945135
- name: gamma_z.maxwell.ratio_25.bin_20
  value: 0.8212667071187295
  stderr: 0.004110744251020391
- name: density_ratio_z.maxwell.ratio_25.bin_20
  value: 0.8000241621305445
  stderr: 0.004161367445769501
- name: gamma_z.maxwell.ratio_25.bin_21
  value: 0.8260102170627612
  stderr: 0.0034028869391127003
- name: density_ratio_z.maxwell.ratio_25.bin_21
  value: 0.7751677975629994
  stderr: 0.004135518416348925
- name: gamma_z.maxwell.ratio_25.bin_22
  value: 0.8214754185157321
  stderr: 0.0035314712751069043
- name: density_ratio_z.maxwell.ratio_25.bin_22
  value: 0.7584090427444922
  stderr: 0.004611921277507556
- name: gamma_z.maxwell.ratio_25.bin_23
  value: 0.8263425791999147
  stderr: 0.00412077459881946
- name: density_ratio_z.maxwell.ratio_25.bin_23
  value: 0.7355561760779823
  stderr: 0.005424593392473217
- name: gamma_z.maxwell.ratio_25.bin_24
  value: 0.8279134268352596
  stderr: 0.0040220874465501325
- name: density_ratio_z.maxwell.ratio_25.bin_24
  value: 0.7173835413439694
  stderr: 0.004896895613107374
- name: gamma_z.maxwell.ratio_25.bin_25
  value: 0.8244499882495928
  stderr: 0.003308812414754915
- name: density_ratio_z.maxwell.ratio_25.bin_25
  value: 0.7034007814783046
  stderr: 0.004438579683613338
- name: gamma_z.maxwell.ratio_25.bin_26
  value: 0.8263242187933512
  stderr: 0.003211137590294259
- name: density_ratio_z.maxwell.ratio_25.bin_26
  value: 0.689353949159768
  stderr: 0.0032442586065545686
- name: gamma_z.maxwell.ratio_25.bin_27
  value: 0.8285600352560766
  stderr: 0.003245006569385995
- name: density_ratio_z.maxwell.ratio_25.bin_27
  value: 0.6762080217934704
  stderr: 0.004020845407449626
- name: gamma_z.maxwell.ratio_25.bin_28
  value: 0.8280541220726327
  stderr: 0.0030829486321307165
- name: density_ratio_z.maxwell.ratio_25.bin_28
  value: 0.6662571247269006
  stderr: 0.004471462824401604
- name: gamma_z.maxwell.ratio_25.bin_29
  value: 0.8266688873109994
  stderr: 0.002890075811446998
- name: density_ratio_z.maxwell.ratio_25.bin_29
  value: 0.657977625853832
  stderr: 0.004688721137922972
- name: gamma_z.maxwell.ratio_25.bin_30
  value: 0.826662476664393
  stderr: 0.001865152364250191
- name: density_ratio_z.maxwell.ratio_25.bin_30
  value: 0.6490309168791727
  stderr: 0.0041441768326356135
- name: gamma_z.maxwell.ratio_25.bin_31
  value: 0.8272124751146133
  stderr: 0.003330980033776094
- name: density_ratio_z.maxwell.ratio_25.bin_31
  value: 0.6499811251198793
  stderr: 0.004376474335781953
- name: gamma_z.maxwell.ratio_25.bin_32
  value: 0.8283341065295201
  stderr: 0.0033185985784088623
- name: density_ratio_z.maxwell.ratio_25.bin_32
  value: 0.6541185382800033
  stderr: 0.00447276038887992
- name: gamma_z.maxwell.ratio_25.bin_33
  value: 0.832757170030217
  stderr: 0.0025165366295525687
- name: density_ratio_z.maxwell.ratio_25.bin_33
  value: 0.6507974480020494
  stderr: 0.003493069970148127
- name: gamma_z.maxwell.ratio_25.bin_34
  value: 0.8289686885690295
  stderr: 0.0026842918922744935
- name: density_ratio_z.maxwell.ratio_25.bin_34
  value: 0.6595120308435445
  stderr: 0.0029663658044724547
- name: gamma_z.maxwell.ratio_25.bin_35
  value: 0.8318444682034382
  stderr: 0.003908936458453126
- name: density_ratio_z.maxwell.ratio_25.bin_35
  value: 0.6647692934543358
  stderr: 0.004209858789995345
- name: gamma_z.maxwell.ratio_25.bin_36
  value: 0.836102383415554
  stderr: 0.004002320843246385
- name: density_ratio_z.maxwell.ratio_25.bin_36
  value: 0.670867561850097
  stderr: 0.004529226940103845
- name: gamma_z.maxwell.ratio_25.bin_37
  value: 0.8341128391230944
  stderr: 0.003594198201765753
- name: density_ratio_z.maxwell.ratio_25.bin_37
  value: 0.6853931145699919
  stderr: 0.004575676580312172
- name: gamma_z.maxwell.ratio_25.bin_38
  value: 0.8337786690892602
  stderr: 0.0031669122114821252
- name: density_ratio_z.maxwell.ratio_25.bin_38
  value: 0.7026991086869117
  stderr: 0.004134260336537079
- name: gamma_z.maxwell.ratio_25.bin_39
  value: 0.8273980166942533
  stderr: 0.0032546993340465424
- name: density_ratio_z.maxwell.ratio_25.bin_39
  value: 0.719787188985955
  stderr: 0.0047159087020795624
- name: gamma_z.maxwell.ratio_25.bin_40
  value: 0.8277243557000575
  stderr: 0.004815030439235603
- name: density_ratio_z.maxwell.ratio_25.bin_40
  value: 0.7413363435196383
  stderr: 0.005672116681811142
- name: gamma_z.maxwell.ratio_25.bin_41
  value: 0.8254526225719755
  stderr: 0.0038882107257008657
- name: density_ratio_z.maxwell.ratio_25.bin_41
  value: 0.7627709235437882
  stderr: 0.0049772642958386135
- name: gamma_z.maxwell.ratio_25.bin_42
  value: 0.8182327952628277
  stderr: 0.003071372211829559
- name: density_ratio_z.maxwell.ratio_25.bin_42
  value: 0.7905066102956988
  stderr: 0.004965171178891751
- name: gamma_z.maxwell.ratio_25.bin_43
  value: 0.8152637301523142
  stderr: 0.004573151389797278
- name: density_ratio_z.maxwell.ratio_25.bin_43
  value: 0.8150031601951228
  stderr: 0.006314489371704782
- name: gamma_z.maxwell.ratio_25.bin_44
  value: 0.8099052082752624
  stderr: 0.004495620405339348
- name: density_ratio_z.maxwell.ratio_25.bin_44
  value: 0.8462550189813899
  stderr: 0.007676423954667992
- name: gamma_z.maxwell.ratio_25.bin_45
  value: 0.7986796889020968
  stderr: 0.004198021797700715
- name: density_ratio_z.maxwell.ratio_25.bin_45
  value: 0.8790758259070696
  stderr: 0.008342496274775863
- name: gamma_z.maxwell.ratio_25.bin_46
  value: 0.7894138891755625
  stderr: 0.0032550494348645154
- name: density_ratio_z.maxwell.ratio_25.bin_46
  value: 0.9165492339742942
  stderr: 0.006573084766139056
- name: gamma_z.maxwell.ratio_25.bin_47
  value: 0.7693633817427513
  stderr: 0.0030694978408815736
- name: density_ratio_z.maxwell.ratio_25.bin_47
  value: 0.9586415631809696
  stderr: 0.007343576442194592
- name: gamma_z.maxwell.ratio_25.bin_48
  value: 0.7540883479288717
  stderr: 0.004042950979199957
- name: density_ratio_z.maxwell.ratio_25.bin_48
  value: 1.0028611057902357
  stderr: 0.006291483098081149
- name: gamma_z.maxwell.ratio_25.bin_49
  value: 0.7376267488933881
  stderr: 0.004162621873059561
- name: density_ratio_z.maxwell.ratio_25.bin_49
  value: 1.0409334851723524
  stderr: 0.005510624054150558
- name: gamma_z.maxwell.ratio_25.bin_50
  value: 0.719574549015272
  stderr: 0.004464032638654856
- name: density_ratio_z.maxwell.ratio_25.bin_50
  value: 1.1024878660120094
  stderr: 0.008702292633396983
- name: gamma_z.maxwell.ratio_25.bin_51
  value: 0.697279306946999
  stderr: 0.003984823125464141
- name: density_ratio_z.maxwell.ratio_25.bin_51
  value: 1.1679906029990164
  stderr: 0.008457182795032743
- name: gamma_z.maxwell.ratio_25.bin_52
  value: 0.669295530517001
  stderr: 0.0030595857718829686
- name: density_ratio_z.maxwell.ratio_25.bin_52
  value: 1.236450060968627
  stderr: 0.008850399262610572
- name: gamma_z.maxwell.ratio_25.bin_53
  value: 0.6408889333097754
  stderr: 0.0029888561525642674
- name: density_ratio_z.maxwell.ratio_25.bin_53
  value: 1.3121948700249784
  stderr: 0.00981695183582361
- name: gamma_z.maxwell.ratio_25.bin_54
  value: 0.6074022871543817
  stderr: 0.0034037512553062132
- name: density_ratio_z.maxwell.ratio_25.bin_54
  value: 1.3957237447662771
  stderr: 0.012361792085086101
- name: gamma_z.maxwell.ratio_25.bin_55
  value: 0.5737785992021821
  stderr: 0.0030772725570720927
- name: density_ratio_z.maxwell.ratio_25.bin_55
  value: 1.4957574268395604
  stderr: 0.014335364472472483
- name: gamma_z.maxwell.ratio_25.bin_56
  value: 0.538294403906242
  stderr: 0.0026234925905415725
- name: density_ratio_z.maxwell.ratio_25.bin_56
  value: 1.6096709752561136
  stderr: 0.015196429836162472
- name: gamma_z.maxwell.ratio_25.bin_57
  value: 0.4949483759666592
  stderr: 0.0025541663309886237
- name: density_ratio_z.maxwell.ratio_25.bin_57
  value: 1.7497963957530034
  stderr: 0.017204767260405582
- name: gamma_z.maxwell.ratio_25.bin_58
  value: 0.448417941879229
  stderr: 0.0026176903655143456
- name: density_ratio_z.maxwell.ratio_25.bin_58
  value: 1.938553801947554
  stderr: 0.01546132966057883
- name: gamma_z.maxwell.ratio_25.bin_59
  value: 0.39938659260389076
  stderr: 0.0028039442166214647
- name: density_ratio_z.maxwell.ratio_25.bin_59
  value: 2.1442787868031945
  stderr: 0.02066459017142808
- name: gamma_z.maxwell.ratio_25.bin_60
  value: 0.3480748176956862
  stderr: 0.002253341856692722
- name: density_ratio_z.maxwell.ratio_25.bin_60
  value: 2.430028576923005
  stderr: 0.022128590907998652
- name: gamma_z.maxwell.ratio_25.bin_61
  value: 0.28726674075213404
  stderr: 0.0021282164676465027
- name: density_ratio_z.maxwell.ratio_25.bin_61
  value: 2.8717619695237655
  stderr: 0.025026441834260494
- name: gamma_z.maxwell.ratio_25.bin_62
  value: 0.2094608791979535
  stderr: 0.0014129938797880846
- name: density_ratio_z.maxwell.ratio_25.bin_62
  value: 3.7835975993808986
  stderr: 0.04052362080403398
- name: gamma_z.maxwell.ratio_25.bin_63
  value: 0.15597908355940676
  stderr: 0.0009426034826432556
- name: density_ratio_z.maxwell.ratio_25.bin_63
  value: 5.242247263766293
  stderr: 0.057672018392029664
