target: fig2
quality: paper
seed: 15017316275954640247
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 16
scene: paper/scenes/fig2.yaml
overrides:
- seed=15017316275954640247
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
  value: 0.9180179457880305
  stderr: 0.0013302519500929587
  headline: true
- name: centre_gamma.gaussian.ratio_1
  value: 0.8700211883668759
  stderr: 0.00182015758066732
  headline: true
- name: pooled_central_gamma.gaussian.ratio_1
  value: 0.9641882160805246
  stderr: 0.001897775284329802
- name: stationarity_z.bulk_gamma.gaussian.ratio_1
  value: -0.3842759178370835
  stderr: 1.0
- name: stationarity_z.centre_gamma.gaussian.ratio_1
  value: -0.03256170330813011
  stderr: 1.0
- name: stationarity_z.wall_gamma.gaussian.ratio_1
  value: 0.4874947680550806
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.gaussian.ratio_1
  value: 2.7135358419795055
  stderr: 1.0
- name: emission_energy_over_heating.a.gaussian.ratio_1
  value: 2.0063609522127095
  stderr: 0.0036684651193874033
- name: wall_power.a.gaussian.ratio_1
  value: 1.6591384466154153
  stderr: 0.004993283975937665
- name: emission_energy_over_heating.b.gaussian.ratio_1
  value: 1.997352006316782
  stderr: 0.007483302738414069
- name: wall_power.b.gaussian.ratio_1
  value: 0.34071270462075887
  stderr: 0.003444832303872951
- name: emission_energy_over_heating_exact.gaussian.ratio_1
  value: 2.0
  stderr: 0.0
- name: wall_gamma.gaussian.ratio_1
  value: 0.9448928313768546
  stderr: 0.006214283651211726
  headline: true
- name: bulk_dome.gaussian.ratio_1
  value: -0.052677852135809666
  stderr: 0.0013600024787666853
- name: wall_to_bulk_change.gaussian.ratio_1
  value: -0.026874885588824116
  stderr: 0.005858265727205395
- name: bulk_dome_over_wall_change.gaussian.ratio_1
  value: 1.9601144705045992
  stderr: 0.45246389006215315
- name: wall_nearer_heating_ratio_than_bulk.gaussian.ratio_1
  value: 0.026874885588824116
  stderr: 0.005858265727205395
- name: wall_density_ratio.gaussian.ratio_1
  value: 2.3436419914438025
  stderr: 0.02471565831102241
- name: centre_density_ratio.gaussian.ratio_1
  value: 0.6629414657599757
  stderr: 0.004910507876127482
  headline: true
- name: bulk_gamma.gaussian.ratio_5
  value: 0.8718792076381618
  stderr: 0.0016519869853055496
  headline: true
- name: centre_gamma.gaussian.ratio_5
  value: 0.854441644314779
  stderr: 0.0022622643439859074
  headline: true
- name: pooled_central_gamma.gaussian.ratio_5
  value: 0.9006130142378249
  stderr: 0.001992458834296119
- name: stationarity_z.bulk_gamma.gaussian.ratio_5
  value: 0.4600177441690411
  stderr: 1.0
- name: stationarity_z.centre_gamma.gaussian.ratio_5
  value: 0.909425873330837
  stderr: 1.0
- name: stationarity_z.wall_gamma.gaussian.ratio_5
  value: -0.19270909977655487
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.gaussian.ratio_5
  value: 0.4704986902784659
  stderr: 1.0
- name: emission_energy_over_heating.a.gaussian.ratio_5
  value: 1.9963124900838394
  stderr: 0.003286004854913313
- name: wall_power.a.gaussian.ratio_5
  value: 1.3447607883366306
  stderr: 0.010596301755072663
- name: emission_energy_over_heating.b.gaussian.ratio_5
  value: 2.0015944778793533
  stderr: 0.006084356593847396
- name: wall_power.b.gaussian.ratio_5
  value: 3.405133054966628
  stderr: 0.019079649524301735
- name: emission_energy_over_heating_exact.gaussian.ratio_5
  value: 2.0
  stderr: 0.0
- name: wall_gamma.gaussian.ratio_5
  value: 0.32281669837256094
  stderr: 0.0017583897309536496
  headline: true
- name: bulk_dome.gaussian.ratio_5
  value: -0.014821196114484847
  stderr: 0.002898989949428664
- name: wall_to_bulk_change.gaussian.ratio_5
  value: 0.549062509265601
  stderr: 0.002572443036076121
- name: bulk_dome_over_wall_change.gaussian.ratio_5
  value: -0.02699364073192495
  stderr: 0.005299639976774881
- name: wall_nearer_heating_ratio_than_bulk.gaussian.ratio_5
  value: 0.549062509265601
  stderr: 0.0025724430360761167
- name: wall_density_ratio.gaussian.ratio_5
  value: 3.812969606472883
  stderr: 0.022334776392493195
- name: centre_density_ratio.gaussian.ratio_5
  value: 0.6635716853349929
  stderr: 0.003379917461777635
  headline: true
- name: bulk_gamma.gaussian.ratio_25
  value: 0.8188606219802147
  stderr: 0.0016720251963511206
  headline: true
- name: centre_gamma.gaussian.ratio_25
  value: 0.8225735024599103
  stderr: 0.0029436326806697583
  headline: true
- name: pooled_central_gamma.gaussian.ratio_25
  value: 0.8304648085915243
  stderr: 0.002036309240843947
- name: stationarity_z.bulk_gamma.gaussian.ratio_25
  value: -0.31900592708139985
  stderr: 1.0
- name: stationarity_z.centre_gamma.gaussian.ratio_25
  value: -0.11529227242510891
  stderr: 1.0
- name: stationarity_z.wall_gamma.gaussian.ratio_25
  value: 1.4727974529998842
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.gaussian.ratio_25
  value: 0.5922504097574085
  stderr: 1.0
- name: emission_energy_over_heating.a.gaussian.ratio_25
  value: 2.004914461768637
  stderr: 0.003858679937537021
- name: wall_power.a.gaussian.ratio_25
  value: -8.697341582596557
  stderr: 0.08853238949556604
- name: emission_energy_over_heating.b.gaussian.ratio_25
  value: 2.0014132870736834
  stderr: 0.006532925060529327
- name: wall_power.b.gaussian.ratio_25
  value: 42.424292312310506
  stderr: 0.30184348219603563
- name: emission_energy_over_heating_exact.gaussian.ratio_25
  value: 2.0
  stderr: 0.0
- name: wall_gamma.gaussian.ratio_25
  value: 0.12331763423320131
  stderr: 0.0006877480407516143
  headline: true
- name: bulk_dome.gaussian.ratio_25
  value: 0.014688068047297165
  stderr: 0.0020277892658887354
- name: wall_to_bulk_change.gaussian.ratio_25
  value: 0.6955429877470134
  stderr: 0.0018366951313159273
- name: bulk_dome_over_wall_change.gaussian.ratio_25
  value: 0.021117412303838203
  stderr: 0.0029112656729349327
- name: wall_nearer_heating_ratio_than_bulk.gaussian.ratio_25
  value: 0.6955429877470134
  stderr: 0.0018366951313158572
- name: wall_density_ratio.gaussian.ratio_25
  value: 5.528123822240398
  stderr: 0.034709687213411736
- name: centre_density_ratio.gaussian.ratio_25
  value: 0.661655333241959
  stderr: 0.005844667973247896
  headline: true
- name: bulk_gamma_spread.gaussian.ratio_5_minus_ratio_1
  value: -0.046138738149868685
  stderr: 0.002120997701635963
- name: bulk_gamma_spread.gaussian.ratio_25_minus_ratio_5
  value: -0.05301858565794715
  stderr: 0.0023504742621122065
- name: gamma_z.gaussian.ratio_1.bin_0
  value: 0.9352638922559411
  stderr: 0.007288990815329073
- name: density_ratio_z.gaussian.ratio_1.bin_0
  value: 2.374721606389266
  stderr: 0.018546060234162012
- name: gamma_z.gaussian.ratio_1.bin_1
  value: 0.9352796853016385
  stderr: 0.0054133638444686175
- name: density_ratio_z.gaussian.ratio_1.bin_1
  value: 2.310461535997453
  stderr: 0.024801104292700205
- name: gamma_z.gaussian.ratio_1.bin_2
  value: 0.9188139002826262
  stderr: 0.006151252991292369
- name: density_ratio_z.gaussian.ratio_1.bin_2
  value: 2.218494505609536
  stderr: 0.022634625237936194
- name: gamma_z.gaussian.ratio_1.bin_3
  value: 0.9232400383709561
  stderr: 0.004375854525363257
- name: density_ratio_z.gaussian.ratio_1.bin_3
  value: 2.1507607290759245
  stderr: 0.02526663786244756
- name: gamma_z.gaussian.ratio_1.bin_4
  value: 0.9330808386073974
  stderr: 0.004390880976765739
- name: density_ratio_z.gaussian.ratio_1.bin_4
  value: 2.050463411683603
  stderr: 0.025394111940456106
- name: gamma_z.gaussian.ratio_1.bin_5
  value: 0.942493838500168
  stderr: 0.003992405511251371
- name: density_ratio_z.gaussian.ratio_1.bin_5
  value: 1.9471364269011622
  stderr: 0.02405349568418965
- name: gamma_z.gaussian.ratio_1.bin_6
  value: 0.9509694164227086
  stderr: 0.005845930711053586
- name: density_ratio_z.gaussian.ratio_1.bin_6
  value: 1.8582469200780711
  stderr: 0.024461515247540807
- name: gamma_z.gaussian.ratio_1.bin_7
  value: 0.9326348120703071
  stderr: 0.006272936988240628
- name: density_ratio_z.gaussian.ratio_1.bin_7
  value: 1.819362547427876
  stderr: 0.019512169994455826
- name: gamma_z.gaussian.ratio_1.bin_8
  value: 0.9367223901142802
  stderr: 0.004358728670973892
- name: density_ratio_z.gaussian.ratio_1.bin_8
  value: 1.7423212370419852
  stderr: 0.018721539601228347
- name: gamma_z.gaussian.ratio_1.bin_9
  value: 0.9407375147505558
  stderr: 0.0038862458356672814
- name: density_ratio_z.gaussian.ratio_1.bin_9
  value: 1.6654768580559953
  stderr: 0.020511037786293828
- name: gamma_z.gaussian.ratio_1.bin_10
  value: 0.9444333489569083
  stderr: 0.0053774763475611335
- name: density_ratio_z.gaussian.ratio_1.bin_10
  value: 1.5920451098601278
  stderr: 0.019184843614006127
- name: gamma_z.gaussian.ratio_1.bin_11
  value: 0.9520224570929667
  stderr: 0.004906915462183571
- name: density_ratio_z.gaussian.ratio_1.bin_11
  value: 1.5159138249530617
  stderr: 0.016943428610459728
- name: gamma_z.gaussian.ratio_1.bin_12
  value: 0.9530092647191539
  stderr: 0.005560862181161113
- name: density_ratio_z.gaussian.ratio_1.bin_12
  value: 1.4438658186208022
  stderr: 0.016785156031143528
- name: gamma_z.gaussian.ratio_1.bin_13
  value: 0.9529270353767875
  stderr: 0.0042679708482026525
- name: density_ratio_z.gaussian.ratio_1.bin_13
  value: 1.3797819805280442
  stderr: 0.015520511626620204
- name: gamma_z.gaussian.ratio_1.bin_14
  value: 0.9606135299909278
  stderr: 0.0036770588385907103
- name: density_ratio_z.gaussian.ratio_1.bin_14
  value: 1.3013107634633443
  stderr: 0.011093069712768449
- name: gamma_z.gaussian.ratio_1.bin_15
  value: 0.9580507239420939
  stderr: 0.004041146954002
- name: density_ratio_z.gaussian.ratio_1.bin_15
  value: 1.2418172424342235
  stderr: 0.011926913504802392
- name: gamma_z.gaussian.ratio_1.bin_16
  value: 0.9575629329687522
  stderr: 0.0033515922360828863
- name: density_ratio_z.gaussian.ratio_1.bin_16
  value: 1.1730721055033841
  stderr: 0.01146367126559626
- name: gamma_z.gaussian.ratio_1.bin_17
  value: 0.9516468428810223
  stderr: 0.0028421146351459547
- name: density_ratio_z.gaussian.ratio_1.bin_17
  value: 1.1092980197033415
  stderr: 0.010321972817832224
- name: gamma_z.gaussian.ratio_1.bin_18
  value: 0.9528667690132787
  stderr: 0.002795926179280459
- name: density_ratio_z.gaussian.ratio_1.bin_18
  value: 1.0536174749799572
  stderr: 0.009954660967997202
- name: gamma_z.gaussian.ratio_1.bin_19
  value: 0.9533868627624738
  stderr: 0.00361546800469009
- name: density_ratio_z.gaussian.ratio_1.bin_19
  value: 0.9964811438742704
  stderr: 0.008797710773168594
- name: gamma_z.gaussian.ratio_1.bin_20
  value: 0.9467055607389961
  stderr: 0.0026952481863787765
- name: density_ratio_z.gaussian.ratio_1.bin_20
  value: 0.9483482902463565
  stderr: 0.00755570338481773
- name: gamma_z.gaussian.ratio_1.bin_21
  value: 0.9429806405783148
  stderr: 0.002962975604497467
- name: density_ratio_z.gaussian.ratio_1.bin_21
  value: 0.9020556232082693
  stderr: 0.005803618236889818
- name: gamma_z.gaussian.ratio_1.bin_22
  value: 0.9369167926039365
  stderr: 0.002724642774494788
- name: density_ratio_z.gaussian.ratio_1.bin_22
  value: 0.8561292698184659
  stderr: 0.006400262481577477
- name: gamma_z.gaussian.ratio_1.bin_23
  value: 0.9268697859616567
  stderr: 0.0033962084098329137
- name: density_ratio_z.gaussian.ratio_1.bin_23
  value: 0.8163559236287684
  stderr: 0.00595273759498244
- name: gamma_z.gaussian.ratio_1.bin_24
  value: 0.9174730084086776
  stderr: 0.003045676354601691
- name: density_ratio_z.gaussian.ratio_1.bin_24
  value: 0.7802421405023957
  stderr: 0.003368512184818995
- name: gamma_z.gaussian.ratio_1.bin_25
  value: 0.9111977575576331
  stderr: 0.0028417982427507366
- name: density_ratio_z.gaussian.ratio_1.bin_25
  value: 0.748915218226773
  stderr: 0.0036941922927138985
- name: gamma_z.gaussian.ratio_1.bin_26
  value: 0.9010654327798543
  stderr: 0.0034823803446581442
- name: density_ratio_z.gaussian.ratio_1.bin_26
  value: 0.728967693623203
  stderr: 0.004083009012117993
- name: gamma_z.gaussian.ratio_1.bin_27
  value: 0.8962154316759591
  stderr: 0.0024214859089876795
- name: density_ratio_z.gaussian.ratio_1.bin_27
  value: 0.7017980836808762
  stderr: 0.0048864358488241435
- name: gamma_z.gaussian.ratio_1.bin_28
  value: 0.8876982301409305
  stderr: 0.0028266492733475534
- name: density_ratio_z.gaussian.ratio_1.bin_28
  value: 0.6841552369169617
  stderr: 0.004842044312435637
- name: gamma_z.gaussian.ratio_1.bin_29
  value: 0.8738533505316634
  stderr: 0.0019641954715059317
- name: density_ratio_z.gaussian.ratio_1.bin_29
  value: 0.6734298587575295
  stderr: 0.0048837254455182805
- name: gamma_z.gaussian.ratio_1.bin_30
  value: 0.8723905029765121
  stderr: 0.0024776961802211064
- name: density_ratio_z.gaussian.ratio_1.bin_30
  value: 0.6637653450802382
  stderr: 0.005515869745712646
- name: gamma_z.gaussian.ratio_1.bin_31
  value: 0.8674915484909526
  stderr: 0.0026026055457451323
- name: density_ratio_z.gaussian.ratio_1.bin_31
  value: 0.6614933399332505
  stderr: 0.005060918875462178
- name: gamma_z.gaussian.ratio_1.bin_32
  value: 0.8676860613115127
  stderr: 0.002759549625009805
- name: density_ratio_z.gaussian.ratio_1.bin_32
  value: 0.6643939913089376
  stderr: 0.005338030600275881
- name: gamma_z.gaussian.ratio_1.bin_33
  value: 0.8725166406885263
  stderr: 0.002700281469660831
- name: density_ratio_z.gaussian.ratio_1.bin_33
  value: 0.6667225041906133
  stderr: 0.005822034327359694
- name: gamma_z.gaussian.ratio_1.bin_34
  value: 0.8785793130540045
  stderr: 0.0032421859691528975
- name: density_ratio_z.gaussian.ratio_1.bin_34
  value: 0.6718714972298647
  stderr: 0.0045947708146178755
- name: gamma_z.gaussian.ratio_1.bin_35
  value: 0.8915366716384485
  stderr: 0.003156115809412033
- name: density_ratio_z.gaussian.ratio_1.bin_35
  value: 0.6815758773417955
  stderr: 0.0044037839444201945
- name: gamma_z.gaussian.ratio_1.bin_36
  value: 0.8948402297933131
  stderr: 0.002554422003441334
- name: density_ratio_z.gaussian.ratio_1.bin_36
  value: 0.6965614390124502
  stderr: 0.004241166249637871
- name: gamma_z.gaussian.ratio_1.bin_37
  value: 0.9014201690746526
  stderr: 0.004662598483200891
- name: density_ratio_z.gaussian.ratio_1.bin_37
  value: 0.7180559990235933
  stderr: 0.005696419342349253
- name: gamma_z.gaussian.ratio_1.bin_38
  value: 0.911382632506493
  stderr: 0.00389705816822269
- name: density_ratio_z.gaussian.ratio_1.bin_38
  value: 0.74507483121559
  stderr: 0.00566051529119639
- name: gamma_z.gaussian.ratio_1.bin_39
  value: 0.921517334892878
  stderr: 0.004102137217310957
- name: density_ratio_z.gaussian.ratio_1.bin_39
  value: 0.7719597595224743
  stderr: 0.005442703728526273
- name: gamma_z.gaussian.ratio_1.bin_40
  value: 0.9304525493916757
  stderr: 0.0038519090744472727
- name: density_ratio_z.gaussian.ratio_1.bin_40
  value: 0.8041328091335447
  stderr: 0.005076106174472876
- name: gamma_z.gaussian.ratio_1.bin_41
  value: 0.930578609439729
  stderr: 0.004256746526533033
- name: density_ratio_z.gaussian.ratio_1.bin_41
  value: 0.845714538495547
  stderr: 0.007128401617834009
- name: gamma_z.gaussian.ratio_1.bin_42
  value: 0.9349511886836135
  stderr: 0.003183451309435935
- name: density_ratio_z.gaussian.ratio_1.bin_42
  value: 0.8910140404421838
  stderr: 0.006745063774109717
- name: gamma_z.gaussian.ratio_1.bin_43
  value: 0.9444939077437252
  stderr: 0.0031045486219696333
- name: density_ratio_z.gaussian.ratio_1.bin_43
  value: 0.941375487045134
  stderr: 0.0057666259503285225
- name: gamma_z.gaussian.ratio_1.bin_44
  value: 0.9427990797931116
  stderr: 0.004541453970688492
- name: density_ratio_z.gaussian.ratio_1.bin_44
  value: 0.992852305432449
  stderr: 0.006677443820093797
- name: gamma_z.gaussian.ratio_1.bin_45
  value: 0.9497486899070716
  stderr: 0.004146483754698036
- name: density_ratio_z.gaussian.ratio_1.bin_45
  value: 1.0420955962251726
  stderr: 0.008434310066635685
- name: gamma_z.gaussian.ratio_1.bin_46
  value: 0.9545959464467252
  stderr: 0.0036648334470091772
- name: density_ratio_z.gaussian.ratio_1.bin_46
  value: 1.0863782954255776
  stderr: 0.008263911756760124
- name: gamma_z.gaussian.ratio_1.bin_47
  value: 0.9531537907808849
  stderr: 0.003391934377924164
- name: density_ratio_z.gaussian.ratio_1.bin_47
  value: 1.145633018955692
  stderr: 0.009891031524894763
- name: gamma_z.gaussian.ratio_1.bin_48
  value: 0.948950381945318
  stderr: 0.003923325661525401
- name: density_ratio_z.gaussian.ratio_1.bin_48
  value: 1.2100653946958517
  stderr: 0.01022622300405717
- name: gamma_z.gaussian.ratio_1.bin_49
  value: 0.9510038966898091
  stderr: 0.003946033511451322
- name: density_ratio_z.gaussian.ratio_1.bin_49
  value: 1.2749036325766805
  stderr: 0.00984524297545827
- name: gamma_z.gaussian.ratio_1.bin_50
  value: 0.9434346764132937
  stderr: 0.0041665015390574415
- name: density_ratio_z.gaussian.ratio_1.bin_50
  value: 1.343876208278118
  stderr: 0.010637882133267851
- name: gamma_z.gaussian.ratio_1.bin_51
  value: 0.9418347418376214
  stderr: 0.004413035183836969
- name: density_ratio_z.gaussian.ratio_1.bin_51
  value: 1.4082551201243734
  stderr: 0.010322522674757107
- name: gamma_z.gaussian.ratio_1.bin_52
  value: 0.9448766167588175
  stderr: 0.005416512426112743
- name: density_ratio_z.gaussian.ratio_1.bin_52
  value: 1.4621105942983805
  stderr: 0.013489692226126736
- name: gamma_z.gaussian.ratio_1.bin_53
  value: 0.9465547027701051
  stderr: 0.004530527565404915
- name: density_ratio_z.gaussian.ratio_1.bin_53
  value: 1.5288907238101208
  stderr: 0.014340599643129457
- name: gamma_z.gaussian.ratio_1.bin_54
  value: 0.9499030482583108
  stderr: 0.0031076058176910757
- name: density_ratio_z.gaussian.ratio_1.bin_54
  value: 1.5997382572340137
  stderr: 0.01620896907042415
- name: gamma_z.gaussian.ratio_1.bin_55
  value: 0.9396158998404861
  stderr: 0.00422729577270285
- name: density_ratio_z.gaussian.ratio_1.bin_55
  value: 1.6773407619991487
  stderr: 0.01566864144905434
- name: gamma_z.gaussian.ratio_1.bin_56
  value: 0.9381726137110458
  stderr: 0.005552626998754485
- name: density_ratio_z.gaussian.ratio_1.bin_56
  value: 1.7525337388571198
  stderr: 0.020255823913371808
- name: gamma_z.gaussian.ratio_1.bin_57
  value: 0.9319499651471674
  stderr: 0.003926026857097942
- name: density_ratio_z.gaussian.ratio_1.bin_57
  value: 1.821536767044259
  stderr: 0.022133768173250364
- name: gamma_z.gaussian.ratio_1.bin_58
  value: 0.9281590793124702
  stderr: 0.006606864222586981
- name: density_ratio_z.gaussian.ratio_1.bin_58
  value: 1.9006278802744678
  stderr: 0.01996102604546946
- name: gamma_z.gaussian.ratio_1.bin_59
  value: 0.9285305062395509
  stderr: 0.005273787346209203
- name: density_ratio_z.gaussian.ratio_1.bin_59
  value: 1.980509637986242
  stderr: 0.02489422154925355
- name: gamma_z.gaussian.ratio_1.bin_60
  value: 0.9249906021364618
  stderr: 0.0031031153267300324
- name: density_ratio_z.gaussian.ratio_1.bin_60
  value: 2.065921246283014
  stderr: 0.025503408579767455
- name: gamma_z.gaussian.ratio_1.bin_61
  value: 0.9211333023938973
  stderr: 0.004714018300436933
- name: density_ratio_z.gaussian.ratio_1.bin_61
  value: 2.1530784023289447
  stderr: 0.03279439247501926
- name: gamma_z.gaussian.ratio_1.bin_62
  value: 0.9305632809137349
  stderr: 0.005326772548812515
- name: density_ratio_z.gaussian.ratio_1.bin_62
  value: 2.2534060136090046
  stderr: 0.03774584234512726
- name: gamma_z.gaussian.ratio_1.bin_63
  value: 0.954457455589002
  stderr: 0.008375441188851909
- name: density_ratio_z.gaussian.ratio_1.bin_63
  value: 2.3130383882285717
  stderr: 0.04164243666039451
- name: gamma_z.gaussian.ratio_5.bin_0
  value: 0.3227452367823082
  stderr: 0.0021707727612259252
- name: density_ratio_z.gaussian.ratio_5.bin_0
  value: 3.777505097548806
  stderr: 0.04296430948325102
- name: gamma_z.gaussian.ratio_5.bin_1
  value: 0.41275284725950434
  stderr: 0.0029417513665796428
- name: density_ratio_z.gaussian.ratio_5.bin_1
  value: 3.0323964883381884
  stderr: 0.04057706250268348
- name: gamma_z.gaussian.ratio_5.bin_2
  value: 0.49743334319362215
  stderr: 0.0033527752173173183
- name: density_ratio_z.gaussian.ratio_5.bin_2
  value: 2.580463836372869
  stderr: 0.032142015648618544
- name: gamma_z.gaussian.ratio_5.bin_3
  value: 0.5585304984407474
  stderr: 0.0030002416976471673
- name: density_ratio_z.gaussian.ratio_5.bin_3
  value: 2.2903965994678392
  stderr: 0.030211879140723704
- name: gamma_z.gaussian.ratio_5.bin_4
  value: 0.6027354594494809
  stderr: 0.0037750315748738467
- name: density_ratio_z.gaussian.ratio_5.bin_4
  value: 2.095494890531341
  stderr: 0.028497089038595155
- name: gamma_z.gaussian.ratio_5.bin_5
  value: 0.6437849584009724
  stderr: 0.004276193128876966
- name: density_ratio_z.gaussian.ratio_5.bin_5
  value: 1.9410638502616973
  stderr: 0.025379036418926814
- name: gamma_z.gaussian.ratio_5.bin_6
  value: 0.6740652838042199
  stderr: 0.004043231171113328
- name: density_ratio_z.gaussian.ratio_5.bin_6
  value: 1.8214375182623994
  stderr: 0.018365899244329888
- name: gamma_z.gaussian.ratio_5.bin_7
  value: 0.7000738799587922
  stderr: 0.0027992776375780223
- name: density_ratio_z.gaussian.ratio_5.bin_7
  value: 1.7274004495400943
  stderr: 0.018058836765356422
- name: gamma_z.gaussian.ratio_5.bin_8
  value: 0.727939834353192
  stderr: 0.004894339015980187
- name: density_ratio_z.gaussian.ratio_5.bin_8
  value: 1.6353759714985752
  stderr: 0.017230940551497938
- name: gamma_z.gaussian.ratio_5.bin_9
  value: 0.7509134210031423
  stderr: 0.0033489786760000375
- name: density_ratio_z.gaussian.ratio_5.bin_9
  value: 1.5404455596005364
  stderr: 0.014765013160874235
- name: gamma_z.gaussian.ratio_5.bin_10
  value: 0.7736605370379114
  stderr: 0.004468250711452179
- name: density_ratio_z.gaussian.ratio_5.bin_10
  value: 1.4522095611471337
  stderr: 0.011757188025658269
- name: gamma_z.gaussian.ratio_5.bin_11
  value: 0.7985013380861942
  stderr: 0.003910594317865597
- name: density_ratio_z.gaussian.ratio_5.bin_11
  value: 1.3608471867329557
  stderr: 0.012997890248039172
- name: gamma_z.gaussian.ratio_5.bin_12
  value: 0.8132050142861033
  stderr: 0.005607082357943728
- name: density_ratio_z.gaussian.ratio_5.bin_12
  value: 1.288332161713907
  stderr: 0.013654295726927017
- name: gamma_z.gaussian.ratio_5.bin_13
  value: 0.8321188342633142
  stderr: 0.0039645855808724964
- name: density_ratio_z.gaussian.ratio_5.bin_13
  value: 1.220331241611712
  stderr: 0.0102540467364789
- name: gamma_z.gaussian.ratio_5.bin_14
  value: 0.845448951606596
  stderr: 0.003789437429120127
- name: density_ratio_z.gaussian.ratio_5.bin_14
  value: 1.163542596494701
  stderr: 0.007541037355739864
- name: gamma_z.gaussian.ratio_5.bin_15
  value: 0.8537171670990288
  stderr: 0.003298784485993452
- name: density_ratio_z.gaussian.ratio_5.bin_15
  value: 1.1134720790983696
  stderr: 0.008166228549368416
- name: gamma_z.gaussian.ratio_5.bin_16
  value: 0.8638921696482572
  stderr: 0.0031970039008145284
- name: density_ratio_z.gaussian.ratio_5.bin_16
  value: 1.0625764214717428
  stderr: 0.0062867760574117195
- name: gamma_z.gaussian.ratio_5.bin_17
  value: 0.8712134183848044
  stderr: 0.0038387203713573324
- name: density_ratio_z.gaussian.ratio_5.bin_17
  value: 1.0164459662170553
  stderr: 0.0063552225246991815
- name: gamma_z.gaussian.ratio_5.bin_18
  value: 0.8751895599049888
  stderr: 0.003914244114163024
- name: density_ratio_z.gaussian.ratio_5.bin_18
  value: 0.9692164094595777
  stderr: 0.005547387891631996
- name: gamma_z.gaussian.ratio_5.bin_19
  value: 0.8853059964246699
  stderr: 0.0031263303483221325
- name: density_ratio_z.gaussian.ratio_5.bin_19
  value: 0.9181896474649437
  stderr: 0.004803718749065305
- name: gamma_z.gaussian.ratio_5.bin_20
  value: 0.8823119213680198
  stderr: 0.002813874876830805
- name: density_ratio_z.gaussian.ratio_5.bin_20
  value: 0.8771235160426313
  stderr: 0.0034616110348233394
- name: gamma_z.gaussian.ratio_5.bin_21
  value: 0.8895723005449426
  stderr: 0.0028444259176866864
- name: density_ratio_z.gaussian.ratio_5.bin_21
  value: 0.8338709138207553
  stderr: 0.004379374359811349
- name: gamma_z.gaussian.ratio_5.bin_22
  value: 0.8859430329190379
  stderr: 0.0033189288644202342
- name: density_ratio_z.gaussian.ratio_5.bin_22
  value: 0.8047702162523078
  stderr: 0.003553972758754983
- name: gamma_z.gaussian.ratio_5.bin_23
  value: 0.8786892962576746
  stderr: 0.003733431360626762
- name: density_ratio_z.gaussian.ratio_5.bin_23
  value: 0.7779398233447608
  stderr: 0.004185403033002191
- name: gamma_z.gaussian.ratio_5.bin_24
  value: 0.8730646907891727
  stderr: 0.0029337912950243637
- name: density_ratio_z.gaussian.ratio_5.bin_24
  value: 0.7553040818993464
  stderr: 0.0056037738076927775
- name: gamma_z.gaussian.ratio_5.bin_25
  value: 0.8683192425473367
  stderr: 0.003729327693011571
- name: density_ratio_z.gaussian.ratio_5.bin_25
  value: 0.7296382668787844
  stderr: 0.005639496559466327
- name: gamma_z.gaussian.ratio_5.bin_26
  value: 0.8690607438982513
  stderr: 0.002617638681251155
- name: density_ratio_z.gaussian.ratio_5.bin_26
  value: 0.7047490624202761
  stderr: 0.004557235499879099
- name: gamma_z.gaussian.ratio_5.bin_27
  value: 0.8662060373497115
  stderr: 0.003475023718588394
- name: density_ratio_z.gaussian.ratio_5.bin_27
  value: 0.6866248628571006
  stderr: 0.0034948486002827164
- name: gamma_z.gaussian.ratio_5.bin_28
  value: 0.8638850597541788
  stderr: 0.002905148044970685
- name: density_ratio_z.gaussian.ratio_5.bin_28
  value: 0.677706206147488
  stderr: 0.004456477335832283
- name: gamma_z.gaussian.ratio_5.bin_29
  value: 0.8583037899371986
  stderr: 0.0033098164815073363
- name: density_ratio_z.gaussian.ratio_5.bin_29
  value: 0.6689378677776867
  stderr: 0.0047441336051336205
- name: gamma_z.gaussian.ratio_5.bin_30
  value: 0.8606612178806108
  stderr: 0.002990371471704759
- name: density_ratio_z.gaussian.ratio_5.bin_30
  value: 0.6599145659438961
  stderr: 0.0049529670658492895
- name: gamma_z.gaussian.ratio_5.bin_31
  value: 0.8555027126923705
  stderr: 0.0028626126011528138
- name: density_ratio_z.gaussian.ratio_5.bin_31
  value: 0.6633861374912562
  stderr: 0.004095343852555858
- name: gamma_z.gaussian.ratio_5.bin_32
  value: 0.8501043511049765
  stderr: 0.0032816071015788753
- name: density_ratio_z.gaussian.ratio_5.bin_32
  value: 0.6637573095717018
  stderr: 0.003331249789702747
- name: gamma_z.gaussian.ratio_5.bin_33
  value: 0.8514982955811582
  stderr: 0.0032481027305125555
- name: density_ratio_z.gaussian.ratio_5.bin_33
  value: 0.6649520475482449
  stderr: 0.0029109537319210814
- name: gamma_z.gaussian.ratio_5.bin_34
  value: 0.8547030801906146
  stderr: 0.004186319211413734
- name: density_ratio_z.gaussian.ratio_5.bin_34
  value: 0.6729432476293847
  stderr: 0.0026273640228971066
- name: gamma_z.gaussian.ratio_5.bin_35
  value: 0.8627963954345697
  stderr: 0.0030501557467574286
- name: density_ratio_z.gaussian.ratio_5.bin_35
  value: 0.6749413584350239
  stderr: 0.0040692086802618255
- name: gamma_z.gaussian.ratio_5.bin_36
  value: 0.8700906123555019
  stderr: 0.0034075321114938805
- name: density_ratio_z.gaussian.ratio_5.bin_36
  value: 0.6893274997021931
  stderr: 0.004777586881609874
- name: gamma_z.gaussian.ratio_5.bin_37
  value: 0.8715268552728065
  stderr: 0.0036136958242136462
- name: density_ratio_z.gaussian.ratio_5.bin_37
  value: 0.7063802489966201
  stderr: 0.004465548019193231
- name: gamma_z.gaussian.ratio_5.bin_38
  value: 0.8767270987276486
  stderr: 0.005122340053982586
- name: density_ratio_z.gaussian.ratio_5.bin_38
  value: 0.7245573080555948
  stderr: 0.003796720572054769
- name: gamma_z.gaussian.ratio_5.bin_39
  value: 0.8790475697786041
  stderr: 0.003811711839684974
- name: density_ratio_z.gaussian.ratio_5.bin_39
  value: 0.7500472674587962
  stderr: 0.0048919089166776
- name: gamma_z.gaussian.ratio_5.bin_40
  value: 0.8828257218612986
  stderr: 0.0032748094872605176
- name: density_ratio_z.gaussian.ratio_5.bin_40
  value: 0.7783848749776537
  stderr: 0.004364741864431871
- name: gamma_z.gaussian.ratio_5.bin_41
  value: 0.8857040144694474
  stderr: 0.004545869040768294
- name: density_ratio_z.gaussian.ratio_5.bin_41
  value: 0.8102336581854658
  stderr: 0.005814234125988744
- name: gamma_z.gaussian.ratio_5.bin_42
  value: 0.8842257451055092
  stderr: 0.0037111255012113814
- name: density_ratio_z.gaussian.ratio_5.bin_42
  value: 0.8465300439426326
  stderr: 0.0056954306639336255
- name: gamma_z.gaussian.ratio_5.bin_43
  value: 0.8822659662072407
  stderr: 0.004145889719465711
- name: density_ratio_z.gaussian.ratio_5.bin_43
  value: 0.881526855730126
  stderr: 0.005124077612309685
- name: gamma_z.gaussian.ratio_5.bin_44
  value: 0.8809999343001987
  stderr: 0.00437269543117319
- name: density_ratio_z.gaussian.ratio_5.bin_44
  value: 0.9243670240129086
  stderr: 0.004667325670756104
- name: gamma_z.gaussian.ratio_5.bin_45
  value: 0.8773924556005354
  stderr: 0.005501191173184512
- name: density_ratio_z.gaussian.ratio_5.bin_45
  value: 0.9666363345187746
  stderr: 0.0067797086411367
- name: gamma_z.gaussian.ratio_5.bin_46
  value: 0.8750114657124328
  stderr: 0.004473850906298565
- name: density_ratio_z.gaussian.ratio_5.bin_46
  value: 1.018926347462917
  stderr: 0.006366128529983062
- name: gamma_z.gaussian.ratio_5.bin_47
  value: 0.8680938924174117
  stderr: 0.004057243110745551
- name: density_ratio_z.gaussian.ratio_5.bin_47
  value: 1.0676248040149718
  stderr: 0.007820402773695919
- name: gamma_z.gaussian.ratio_5.bin_48
  value: 0.8574516858674673
  stderr: 0.004567196576275501
- name: density_ratio_z.gaussian.ratio_5.bin_48
  value: 1.1263465813039353
  stderr: 0.007287250100999006
- name: gamma_z.gaussian.ratio_5.bin_49
  value: 0.8447881246908493
  stderr: 0.003964474582989332
- name: density_ratio_z.gaussian.ratio_5.bin_49
  value: 1.184547319680213
  stderr: 0.012231749707856674
- name: gamma_z.gaussian.ratio_5.bin_50
  value: 0.8299730349121881
  stderr: 0.004518700286108979
- name: density_ratio_z.gaussian.ratio_5.bin_50
  value: 1.252003625198408
  stderr: 0.01355760347681237
- name: gamma_z.gaussian.ratio_5.bin_51
  value: 0.8139856006397882
  stderr: 0.0039547873569889536
- name: density_ratio_z.gaussian.ratio_5.bin_51
  value: 1.335604609946568
  stderr: 0.011729563924333811
- name: gamma_z.gaussian.ratio_5.bin_52
  value: 0.7907940058965778
  stderr: 0.0031626248824420584
- name: density_ratio_z.gaussian.ratio_5.bin_52
  value: 1.4136617955111002
  stderr: 0.013397820352772635
- name: gamma_z.gaussian.ratio_5.bin_53
  value: 0.7727350784942804
  stderr: 0.004632224023986919
- name: density_ratio_z.gaussian.ratio_5.bin_53
  value: 1.4971003343506877
  stderr: 0.015968127280879173
- name: gamma_z.gaussian.ratio_5.bin_54
  value: 0.7541662453938516
  stderr: 0.004229795769665714
- name: density_ratio_z.gaussian.ratio_5.bin_54
  value: 1.5805619333929954
  stderr: 0.017143900868827076
- name: gamma_z.gaussian.ratio_5.bin_55
  value: 0.732539676320698
  stderr: 0.004931680985773948
- name: density_ratio_z.gaussian.ratio_5.bin_55
  value: 1.6611317591632877
  stderr: 0.01613118624738195
- name: gamma_z.gaussian.ratio_5.bin_56
  value: 0.7021391489119807
  stderr: 0.005916739966810713
- name: density_ratio_z.gaussian.ratio_5.bin_56
  value: 1.7636383446544668
  stderr: 0.01601356503322746
- name: gamma_z.gaussian.ratio_5.bin_57
  value: 0.6742467716018541
  stderr: 0.004802112189330532
- name: density_ratio_z.gaussian.ratio_5.bin_57
  value: 1.876550291471923
  stderr: 0.019036903420579992
- name: gamma_z.gaussian.ratio_5.bin_58
  value: 0.6350190378648403
  stderr: 0.0032698998401410485
- name: density_ratio_z.gaussian.ratio_5.bin_58
  value: 2.0236482281994888
  stderr: 0.02116888108517326
- name: gamma_z.gaussian.ratio_5.bin_59
  value: 0.5985077036690926
  stderr: 0.004822673495591269
- name: density_ratio_z.gaussian.ratio_5.bin_59
  value: 2.1663608835415986
  stderr: 0.020608929548222334
- name: gamma_z.gaussian.ratio_5.bin_60
  value: 0.5538939862943795
  stderr: 0.0035898877312583355
- name: density_ratio_z.gaussian.ratio_5.bin_60
  value: 2.3854200105186445
  stderr: 0.02519616106583132
- name: gamma_z.gaussian.ratio_5.bin_61
  value: 0.4969620131778925
  stderr: 0.0028225442348897736
- name: density_ratio_z.gaussian.ratio_5.bin_61
  value: 2.6242469830198583
  stderr: 0.026586769509719076
- name: gamma_z.gaussian.ratio_5.bin_62
  value: 0.41178141218055836
  stderr: 0.0024732728370496955
- name: density_ratio_z.gaussian.ratio_5.bin_62
  value: 3.0938363620868583
  stderr: 0.036430668908218
- name: gamma_z.gaussian.ratio_5.bin_63
  value: 0.3229263963458664
  stderr: 0.0034237873792297923
- name: density_ratio_z.gaussian.ratio_5.bin_63
  value: 3.84864569294473
  stderr: 0.04159743531917586
- name: gamma_z.gaussian.ratio_25.bin_0
  value: 0.12319662296739056
  stderr: 0.0011700619130636796
- name: density_ratio_z.gaussian.ratio_25.bin_0
  value: 5.5946732260398875
  stderr: 0.0546562304807031
- name: gamma_z.gaussian.ratio_25.bin_1
  value: 0.2143200400861705
  stderr: 0.0015298840488906363
- name: density_ratio_z.gaussian.ratio_25.bin_1
  value: 3.38799976714524
  stderr: 0.04016790141953619
- name: gamma_z.gaussian.ratio_25.bin_2
  value: 0.3071331687728559
  stderr: 0.002065324200624528
- name: density_ratio_z.gaussian.ratio_25.bin_2
  value: 2.5340446177504723
  stderr: 0.029308174402692164
- name: gamma_z.gaussian.ratio_25.bin_3
  value: 0.374077932058803
  stderr: 0.0015569846430217814
- name: density_ratio_z.gaussian.ratio_25.bin_3
  value: 2.169730528164268
  stderr: 0.02416462973287832
- name: gamma_z.gaussian.ratio_25.bin_4
  value: 0.42973690050467295
  stderr: 0.0029948446872684106
- name: density_ratio_z.gaussian.ratio_25.bin_4
  value: 1.9389414610284637
  stderr: 0.02149028525734954
- name: gamma_z.gaussian.ratio_25.bin_5
  value: 0.4788343996739971
  stderr: 0.0027419499490196667
- name: density_ratio_z.gaussian.ratio_25.bin_5
  value: 1.762649330966094
  stderr: 0.01992464404621523
- name: gamma_z.gaussian.ratio_25.bin_6
  value: 0.5217742033671715
  stderr: 0.0025971292600175445
- name: density_ratio_z.gaussian.ratio_25.bin_6
  value: 1.639010786206079
  stderr: 0.01975257373644639
- name: gamma_z.gaussian.ratio_25.bin_7
  value: 0.5629201506653189
  stderr: 0.0029865142979338547
- name: density_ratio_z.gaussian.ratio_25.bin_7
  value: 1.5212450446235128
  stderr: 0.01588660563644123
- name: gamma_z.gaussian.ratio_25.bin_8
  value: 0.5987789678124872
  stderr: 0.0034005038337125756
- name: density_ratio_z.gaussian.ratio_25.bin_8
  value: 1.4123632921371063
  stderr: 0.01386372938051056
- name: gamma_z.gaussian.ratio_25.bin_9
  value: 0.6317038716678681
  stderr: 0.0023302118726292406
- name: density_ratio_z.gaussian.ratio_25.bin_9
  value: 1.3306021741008656
  stderr: 0.012717079053008258
- name: gamma_z.gaussian.ratio_25.bin_10
  value: 0.6598330730234612
  stderr: 0.0023855795206314365
- name: density_ratio_z.gaussian.ratio_25.bin_10
  value: 1.2576833924843795
  stderr: 0.01160032703001265
- name: gamma_z.gaussian.ratio_25.bin_11
  value: 0.6873536975390282
  stderr: 0.002306250951987897
- name: density_ratio_z.gaussian.ratio_25.bin_11
  value: 1.1921775430454251
  stderr: 0.01255642872419567
- name: gamma_z.gaussian.ratio_25.bin_12
  value: 0.7126932432548527
  stderr: 0.0032531753591101744
- name: density_ratio_z.gaussian.ratio_25.bin_12
  value: 1.1276819171912982
  stderr: 0.011687973003841286
- name: gamma_z.gaussian.ratio_25.bin_13
  value: 0.7331296090839923
  stderr: 0.003036047181910873
- name: density_ratio_z.gaussian.ratio_25.bin_13
  value: 1.077176508098339
  stderr: 0.009452383758944376
- name: gamma_z.gaussian.ratio_25.bin_14
  value: 0.7511499729850631
  stderr: 0.0035537298971601897
- name: density_ratio_z.gaussian.ratio_25.bin_14
  value: 1.0333571251950275
  stderr: 0.010018247355546734
- name: gamma_z.gaussian.ratio_25.bin_15
  value: 0.7644832009304696
  stderr: 0.004482119309407238
- name: density_ratio_z.gaussian.ratio_25.bin_15
  value: 0.988355065327538
  stderr: 0.01049750916653847
- name: gamma_z.gaussian.ratio_25.bin_16
  value: 0.7842570710674028
  stderr: 0.003778241628794572
- name: density_ratio_z.gaussian.ratio_25.bin_16
  value: 0.9366083760042674
  stderr: 0.010299945814435304
- name: gamma_z.gaussian.ratio_25.bin_17
  value: 0.7963619545446889
  stderr: 0.0035379751693818268
- name: density_ratio_z.gaussian.ratio_25.bin_17
  value: 0.9002847945160981
  stderr: 0.009210303126754076
- name: gamma_z.gaussian.ratio_25.bin_18
  value: 0.8073060275862622
  stderr: 0.0032442441749134707
- name: density_ratio_z.gaussian.ratio_25.bin_18
  value: 0.8749331200950582
  stderr: 0.008145180793645283
- name: gamma_z.gaussian.ratio_25.bin_19
  value: 0.8132145786022131
  stderr: 0.0038729744663963646
- name: density_ratio_z.gaussian.ratio_25.bin_19
  value: 0.843238148454376
  stderr: 0.0057054891953173285
- name: gamma_z.gaussian.ratio_25.bin_20
  value: 0.8221635018688045
  stderr: 0.004160600772345179
- name: density_ratio_z.gaussian.ratio_25.bin_20
  value: 0.8106068788718137
  stderr: 0.007043353264893869
- name: gamma_z.gaussian.ratio_25.bin_21
  value: 0.8269171926004751
  stderr: 0.004397017867423048
- name: density_ratio_z.gaussian.ratio_25.bin_21
  value: 0.7799265011149648
  stderr: 0.005738578506649413
- name: gamma_z.gaussian.ratio_25.bin_22
  value: 0.8284399822358115
  stderr: 0.0031221214321824385
- name: density_ratio_z.gaussian.ratio_25.bin_22
  value: 0.7563741466604054
  stderr: 0.004832673833679664
- name: gamma_z.gaussian.ratio_25.bin_23
  value: 0.8342947739633031
  stderr: 0.002628728129828214
- name: density_ratio_z.gaussian.ratio_25.bin_23
  value: 0.7334206730095189
  stderr: 0.0038821565204448247
- name: gamma_z.gaussian.ratio_25.bin_24
  value: 0.8304844395480884
  stderr: 0.003710868835670452
- name: density_ratio_z.gaussian.ratio_25.bin_24
  value: 0.7181762864831132
  stderr: 0.0034445824219365927
- name: gamma_z.gaussian.ratio_25.bin_25
  value: 0.8214731535349618
  stderr: 0.003691059711209775
- name: density_ratio_z.gaussian.ratio_25.bin_25
  value: 0.709203488957727
  stderr: 0.0041386933384732335
- name: gamma_z.gaussian.ratio_25.bin_26
  value: 0.8256076524301422
  stderr: 0.0038305902753050973
- name: density_ratio_z.gaussian.ratio_25.bin_26
  value: 0.6934997228450867
  stderr: 0.0046145474112143404
- name: gamma_z.gaussian.ratio_25.bin_27
  value: 0.831244619736206
  stderr: 0.003326765445117105
- name: density_ratio_z.gaussian.ratio_25.bin_27
  value: 0.6805084514264838
  stderr: 0.003936739005532372
- name: gamma_z.gaussian.ratio_25.bin_28
  value: 0.831856605377506
  stderr: 0.003530826485871869
- name: density_ratio_z.gaussian.ratio_25.bin_28
  value: 0.6708172024547463
  stderr: 0.0037578310186911997
- name: gamma_z.gaussian.ratio_25.bin_29
  value: 0.8304000377937902
  stderr: 0.002893971960269492
- name: density_ratio_z.gaussian.ratio_25.bin_29
  value: 0.6646801851992691
  stderr: 0.004508093809618387
- name: gamma_z.gaussian.ratio_25.bin_30
  value: 0.826685951708088
  stderr: 0.002487534767477619
- name: density_ratio_z.gaussian.ratio_25.bin_30
  value: 0.657128179057863
  stderr: 0.004977947396017463
- name: gamma_z.gaussian.ratio_25.bin_31
  value: 0.822676336659755
  stderr: 0.0026977964411351195
- name: density_ratio_z.gaussian.ratio_25.bin_31
  value: 0.6590078828559441
  stderr: 0.005428198482481619
- name: gamma_z.gaussian.ratio_25.bin_32
  value: 0.8167154225941886
  stderr: 0.003832147489270217
- name: density_ratio_z.gaussian.ratio_25.bin_32
  value: 0.6643112911781484
  stderr: 0.006485495960002016
- name: gamma_z.gaussian.ratio_25.bin_33
  value: 0.8242162988776097
  stderr: 0.004164357742590607
- name: density_ratio_z.gaussian.ratio_25.bin_33
  value: 0.6578177865825813
  stderr: 0.0059850797109991674
- name: gamma_z.gaussian.ratio_25.bin_34
  value: 0.8255937327635158
  stderr: 0.0043159780807835195
- name: density_ratio_z.gaussian.ratio_25.bin_34
  value: 0.6639176412173583
  stderr: 0.0047178482335591635
- name: gamma_z.gaussian.ratio_25.bin_35
  value: 0.8273931538598985
  stderr: 0.004114760092454725
- name: density_ratio_z.gaussian.ratio_25.bin_35
  value: 0.6689732487226502
  stderr: 0.005726140422529959
- name: gamma_z.gaussian.ratio_25.bin_36
  value: 0.8286095683615219
  stderr: 0.0029391205670531687
- name: density_ratio_z.gaussian.ratio_25.bin_36
  value: 0.6752827192624915
  stderr: 0.004113151034429933
- name: gamma_z.gaussian.ratio_25.bin_37
  value: 0.8251474232681871
  stderr: 0.0030981137396020432
- name: density_ratio_z.gaussian.ratio_25.bin_37
  value: 0.6890242952840183
  stderr: 0.004319743951348838
- name: gamma_z.gaussian.ratio_25.bin_38
  value: 0.8273457420654998
  stderr: 0.00318581208964896
- name: density_ratio_z.gaussian.ratio_25.bin_38
  value: 0.7012833245479547
  stderr: 0.004529636647313823
- name: gamma_z.gaussian.ratio_25.bin_39
  value: 0.8238243574828541
  stderr: 0.0026916260485694886
- name: density_ratio_z.gaussian.ratio_25.bin_39
  value: 0.7203386346667092
  stderr: 0.004412013818824555
- name: gamma_z.gaussian.ratio_25.bin_40
  value: 0.8250734782739385
  stderr: 0.003430389798970209
- name: density_ratio_z.gaussian.ratio_25.bin_40
  value: 0.7356524143126123
  stderr: 0.004452467850386957
- name: gamma_z.gaussian.ratio_25.bin_41
  value: 0.8201720168790443
  stderr: 0.003897785001566756
- name: density_ratio_z.gaussian.ratio_25.bin_41
  value: 0.7504281714638593
  stderr: 0.006224253080567538
- name: gamma_z.gaussian.ratio_25.bin_42
  value: 0.8187589798457767
  stderr: 0.004236567237810311
- name: density_ratio_z.gaussian.ratio_25.bin_42
  value: 0.7766963498686538
  stderr: 0.005577330446607845
- name: gamma_z.gaussian.ratio_25.bin_43
  value: 0.8148020502077169
  stderr: 0.0025331976999696947
- name: density_ratio_z.gaussian.ratio_25.bin_43
  value: 0.804034223182068
  stderr: 0.004462888275418806
- name: gamma_z.gaussian.ratio_25.bin_44
  value: 0.8082047953822413
  stderr: 0.003413256144141992
- name: density_ratio_z.gaussian.ratio_25.bin_44
  value: 0.8310420455573473
  stderr: 0.0060425328737319615
- name: gamma_z.gaussian.ratio_25.bin_45
  value: 0.8008728313336186
  stderr: 0.0027404959718154804
- name: density_ratio_z.gaussian.ratio_25.bin_45
  value: 0.8669992602293433
  stderr: 0.006589131657891904
- name: gamma_z.gaussian.ratio_25.bin_46
  value: 0.7947104457289222
  stderr: 0.0032875122419552764
- name: density_ratio_z.gaussian.ratio_25.bin_46
  value: 0.8981481436153471
  stderr: 0.0065896653735941805
- name: gamma_z.gaussian.ratio_25.bin_47
  value: 0.7887157271848371
  stderr: 0.00256585842027888
- name: density_ratio_z.gaussian.ratio_25.bin_47
  value: 0.9258863174780547
  stderr: 0.006951230147556665
- name: gamma_z.gaussian.ratio_25.bin_48
  value: 0.7745476723642641
  stderr: 0.0030626366893332212
- name: density_ratio_z.gaussian.ratio_25.bin_48
  value: 0.9744113636852589
  stderr: 0.009802694101837954
- name: gamma_z.gaussian.ratio_25.bin_49
  value: 0.7559315614867513
  stderr: 0.0031255332984879126
- name: density_ratio_z.gaussian.ratio_25.bin_49
  value: 1.0196508998949496
  stderr: 0.011007456276677024
- name: gamma_z.gaussian.ratio_25.bin_50
  value: 0.7392235839054663
  stderr: 0.00423900343194995
- name: density_ratio_z.gaussian.ratio_25.bin_50
  value: 1.0566384373155207
  stderr: 0.01062150668795787
- name: gamma_z.gaussian.ratio_25.bin_51
  value: 0.71566312527617
  stderr: 0.0037166994067249744
- name: density_ratio_z.gaussian.ratio_25.bin_51
  value: 1.1202675092448555
  stderr: 0.009689266651380394
- name: gamma_z.gaussian.ratio_25.bin_52
  value: 0.6838182064115736
  stderr: 0.002431339184848838
- name: density_ratio_z.gaussian.ratio_25.bin_52
  value: 1.1957878884689719
  stderr: 0.010236642216657104
- name: gamma_z.gaussian.ratio_25.bin_53
  value: 0.6631656904399664
  stderr: 0.0032918706505147047
- name: density_ratio_z.gaussian.ratio_25.bin_53
  value: 1.2513547254278963
  stderr: 0.009780625030264329
- name: gamma_z.gaussian.ratio_25.bin_54
  value: 0.6368578839421261
  stderr: 0.0026616104330665856
- name: density_ratio_z.gaussian.ratio_25.bin_54
  value: 1.317732319303418
  stderr: 0.011321034861034843
- name: gamma_z.gaussian.ratio_25.bin_55
  value: 0.6035401173997895
  stderr: 0.002718763341085491
- name: density_ratio_z.gaussian.ratio_25.bin_55
  value: 1.405256226688457
  stderr: 0.009386829143806799
- name: gamma_z.gaussian.ratio_25.bin_56
  value: 0.5703152910952657
  stderr: 0.0027884887695855966
- name: density_ratio_z.gaussian.ratio_25.bin_56
  value: 1.4910800041505092
  stderr: 0.009637593033933325
- name: gamma_z.gaussian.ratio_25.bin_57
  value: 0.5242946465428733
  stderr: 0.0038626393208868112
- name: density_ratio_z.gaussian.ratio_25.bin_57
  value: 1.6125498630236
  stderr: 0.015881936221153407
- name: gamma_z.gaussian.ratio_25.bin_58
  value: 0.47982370418639936
  stderr: 0.0027751807889570927
- name: density_ratio_z.gaussian.ratio_25.bin_58
  value: 1.7416325505203591
  stderr: 0.016968550996741896
- name: gamma_z.gaussian.ratio_25.bin_59
  value: 0.4327078067728154
  stderr: 0.0031000721739586614
- name: density_ratio_z.gaussian.ratio_25.bin_59
  value: 1.9011557984620506
  stderr: 0.017267326230320172
- name: gamma_z.gaussian.ratio_25.bin_60
  value: 0.3769830023526161
  stderr: 0.002862881268557232
- name: density_ratio_z.gaussian.ratio_25.bin_60
  value: 2.1334379259477902
  stderr: 0.019332056185360214
- name: gamma_z.gaussian.ratio_25.bin_61
  value: 0.3088901293525902
  stderr: 0.002126359526382903
- name: density_ratio_z.gaussian.ratio_25.bin_61
  value: 2.477103923228653
  stderr: 0.027551499486453454
- name: gamma_z.gaussian.ratio_25.bin_62
  value: 0.21496755606800552
  stderr: 0.0012654257837471988
- name: density_ratio_z.gaussian.ratio_25.bin_62
  value: 3.3292304836451456
  stderr: 0.0354659596425114
- name: gamma_z.gaussian.ratio_25.bin_63
  value: 0.123426677019341
  stderr: 0.0010202431419737905
- name: density_ratio_z.gaussian.ratio_25.bin_63
  value: 5.462434805035283
  stderr: 0.05479584063244662
- name: bulk_gamma.maxwell.ratio_1
  value: 0.9285758778510407
  stderr: 0.0019542497504685804
  headline: true
- name: centre_gamma.maxwell.ratio_1
  value: 0.8777576993347346
  stderr: 0.0027543970276983384
  headline: true
- name: pooled_central_gamma.maxwell.ratio_1
  value: 0.980852973323777
  stderr: 0.002322024512855176
- name: stationarity_z.bulk_gamma.maxwell.ratio_1
  value: -0.38167621265460605
  stderr: 1.0
- name: stationarity_z.centre_gamma.maxwell.ratio_1
  value: 0.5020168556908978
  stderr: 1.0
- name: stationarity_z.wall_gamma.maxwell.ratio_1
  value: -0.10470302749779012
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.maxwell.ratio_1
  value: -0.9458842938068798
  stderr: 1.0
- name: emission_energy_over_heating.a.maxwell.ratio_1
  value: 2.995025182535014
  stderr: 0.006106127695574209
- name: wall_power.a.maxwell.ratio_1
  value: 2.930880121225339
  stderr: 0.014013339517250097
- name: emission_energy_over_heating.b.maxwell.ratio_1
  value: 3.000406150112813
  stderr: 0.008127076965875097
- name: wall_power.b.maxwell.ratio_1
  value: 0.5713810624958748
  stderr: 0.0046335102030416915
- name: emission_energy_over_heating_exact.maxwell.ratio_1
  value: 3.0
  stderr: 0.0
- name: wall_gamma.maxwell.ratio_1
  value: 0.9720716449861975
  stderr: 0.0034858183388670988
  headline: true
- name: bulk_dome.maxwell.ratio_1
  value: -0.05955956558249331
  stderr: 0.002017478711271146
- name: wall_to_bulk_change.maxwell.ratio_1
  value: -0.04349576713515679
  stderr: 0.004346130802069556
- name: bulk_dome_over_wall_change.maxwell.ratio_1
  value: 1.3693186603059695
  stderr: 0.15931999902257762
- name: wall_nearer_heating_ratio_than_bulk.maxwell.ratio_1
  value: 0.04349576713515679
  stderr: 0.004346130802069556
- name: wall_density_ratio.maxwell.ratio_1
  value: 2.3819763869955595
  stderr: 0.022715188898106572
- name: centre_density_ratio.maxwell.ratio_1
  value: 0.661944466067218
  stderr: 0.003920090258581547
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_1
  value: 0.010557932063010145
  stderr: 0.0023640351811960473
  headline: true
- name: bulk_gamma.maxwell.ratio_5
  value: 0.8764908797786809
  stderr: 0.0016194586326073203
  headline: true
- name: centre_gamma.maxwell.ratio_5
  value: 0.8587344172671822
  stderr: 0.003062464127047195
  headline: true
- name: pooled_central_gamma.maxwell.ratio_5
  value: 0.9097972472629705
  stderr: 0.002006832671276307
- name: stationarity_z.bulk_gamma.maxwell.ratio_5
  value: -0.49244116963622875
  stderr: 1.0
- name: stationarity_z.centre_gamma.maxwell.ratio_5
  value: 0.22103320689167186
  stderr: 1.0
- name: stationarity_z.wall_gamma.maxwell.ratio_5
  value: 0.14245001072160238
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.maxwell.ratio_5
  value: -1.9021481745697573
  stderr: 1.0
- name: emission_energy_over_heating.a.maxwell.ratio_5
  value: 2.987827755451918
  stderr: 0.00480436963771007
- name: wall_power.a.maxwell.ratio_5
  value: 2.653015591998619
  stderr: 0.016433551565231422
- name: emission_energy_over_heating.b.maxwell.ratio_5
  value: 2.9997677150818927
  stderr: 0.012573290535772892
- name: wall_power.b.maxwell.ratio_5
  value: 5.537508553539913
  stderr: 0.0539637933967962
- name: emission_energy_over_heating_exact.maxwell.ratio_5
  value: 3.0
  stderr: 0.0
- name: wall_gamma.maxwell.ratio_5
  value: 0.38605397584627205
  stderr: 0.001650592314851178
  headline: true
- name: bulk_dome.maxwell.ratio_5
  value: -0.015455421910962275
  stderr: 0.0022229993837577485
- name: wall_to_bulk_change.maxwell.ratio_5
  value: 0.49043690393240885
  stderr: 0.0010290793564653226
- name: bulk_dome_over_wall_change.maxwell.ratio_5
  value: -0.031513578580726696
  stderr: 0.004520309622775762
- name: wall_nearer_heating_ratio_than_bulk.maxwell.ratio_5
  value: 0.4904369039324088
  stderr: 0.0010290793564652677
- name: wall_density_ratio.maxwell.ratio_5
  value: 3.7489191804749806
  stderr: 0.02951249410510952
- name: centre_density_ratio.maxwell.ratio_5
  value: 0.6519468643968415
  stderr: 0.002592155548834174
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_5
  value: 0.004611672140519052
  stderr: 0.002313375728744747
  headline: true
- name: bulk_gamma.maxwell.ratio_25
  value: 0.8183201138247869
  stderr: 0.001908359258811426
  headline: true
- name: centre_gamma.maxwell.ratio_25
  value: 0.8250919736680242
  stderr: 0.0024988023422808743
  headline: true
- name: pooled_central_gamma.maxwell.ratio_25
  value: 0.830990096094335
  stderr: 0.0020694548066660535
- name: stationarity_z.bulk_gamma.maxwell.ratio_25
  value: -1.920051801055382
  stderr: 1.0
- name: stationarity_z.centre_gamma.maxwell.ratio_25
  value: -1.8547029252693226
  stderr: 1.0
- name: stationarity_z.wall_gamma.maxwell.ratio_25
  value: 0.9017555026420602
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.maxwell.ratio_25
  value: 0.4780245795603238
  stderr: 1.0
- name: emission_energy_over_heating.a.maxwell.ratio_25
  value: 3.002406755437271
  stderr: 0.003058193326874448
- name: wall_power.a.maxwell.ratio_25
  value: -11.448099844025293
  stderr: 0.16228532223374645
- name: emission_energy_over_heating.b.maxwell.ratio_25
  value: 3.0135280813287606
  stderr: 0.01111427258690415
- name: wall_power.b.maxwell.ratio_25
  value: 71.74482313848549
  stderr: 0.7067896006027757
- name: emission_energy_over_heating_exact.maxwell.ratio_25
  value: 3.0
  stderr: 0.0
- name: wall_gamma.maxwell.ratio_25
  value: 0.15763299516220713
  stderr: 0.0007167306131398732
  headline: true
- name: bulk_dome.maxwell.ratio_25
  value: 0.018937129258154828
  stderr: 0.001911022392295457
- name: wall_to_bulk_change.maxwell.ratio_25
  value: 0.6606871186625798
  stderr: 0.002141889589441884
- name: bulk_dome_over_wall_change.maxwell.ratio_25
  value: 0.02866277958693823
  stderr: 0.0028608788784190904
- name: wall_nearer_heating_ratio_than_bulk.maxwell.ratio_25
  value: 0.6606871186625797
  stderr: 0.0021418895894419494
- name: wall_density_ratio.maxwell.ratio_25
  value: 5.193988364159403
  stderr: 0.03441342213782635
- name: centre_density_ratio.maxwell.ratio_25
  value: 0.653785159361391
  stderr: 0.00476093811646154
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_25
  value: -0.0005405081554278324
  stderr: 0.0025372235451225616
  headline: true
- name: bulk_gamma_spread.maxwell.ratio_5_minus_ratio_1
  value: -0.05208499807235978
  stderr: 0.002538057987898007
- name: bulk_gamma_spread.maxwell.ratio_25_minus_ratio_5
  value: -0.05817076595389403
  stderr: 0.00250289458895449
- name: gamma_z.maxwell.ratio_1.bin_0
  value: 0.9753559966672646
  stderr: 0.005706830654099404
- name: density_ratio_z.maxwell.ratio_1.bin_0
  value: 2.3562711258108964
  stderr: 0.031962208453943965
- name: gamma_z.maxwell.ratio_1.bin_1
  value: 0.9788487956731475
  stderr: 0.0034548235991983724
- name: density_ratio_z.maxwell.ratio_1.bin_1
  value: 2.3194990992628646
  stderr: 0.030702518520284282
- name: gamma_z.maxwell.ratio_1.bin_2
  value: 0.9827476668562177
  stderr: 0.005277169731782603
- name: density_ratio_z.maxwell.ratio_1.bin_2
  value: 2.224364192217112
  stderr: 0.03485864062573918
- name: gamma_z.maxwell.ratio_1.bin_3
  value: 0.9951634204394046
  stderr: 0.005412081533008099
- name: density_ratio_z.maxwell.ratio_1.bin_3
  value: 2.1230681184253006
  stderr: 0.027733348481739747
- name: gamma_z.maxwell.ratio_1.bin_4
  value: 0.9898853826928603
  stderr: 0.0046336178076102595
- name: density_ratio_z.maxwell.ratio_1.bin_4
  value: 2.0500265893068335
  stderr: 0.0239873994549519
- name: gamma_z.maxwell.ratio_1.bin_5
  value: 0.9891052484151331
  stderr: 0.005481298362620619
- name: density_ratio_z.maxwell.ratio_1.bin_5
  value: 1.9679486260845647
  stderr: 0.023733999807094588
- name: gamma_z.maxwell.ratio_1.bin_6
  value: 0.990679799684999
  stderr: 0.005108659176350505
- name: density_ratio_z.maxwell.ratio_1.bin_6
  value: 1.8955447332707416
  stderr: 0.021087877810394322
- name: gamma_z.maxwell.ratio_1.bin_7
  value: 0.9806911516228977
  stderr: 0.004137563621810914
- name: density_ratio_z.maxwell.ratio_1.bin_7
  value: 1.8507238753597275
  stderr: 0.016291233062866003
- name: gamma_z.maxwell.ratio_1.bin_8
  value: 0.9860465317617403
  stderr: 0.0038599242732007192
- name: density_ratio_z.maxwell.ratio_1.bin_8
  value: 1.7794698987140385
  stderr: 0.019435310936072436
- name: gamma_z.maxwell.ratio_1.bin_9
  value: 0.9807839099826758
  stderr: 0.004144752966385173
- name: density_ratio_z.maxwell.ratio_1.bin_9
  value: 1.7016461932954206
  stderr: 0.020494994167101568
- name: gamma_z.maxwell.ratio_1.bin_10
  value: 0.9794901808056604
  stderr: 0.004503577158743506
- name: density_ratio_z.maxwell.ratio_1.bin_10
  value: 1.6246268893256433
  stderr: 0.018146485419549222
- name: gamma_z.maxwell.ratio_1.bin_11
  value: 0.9805231284518499
  stderr: 0.0045651670494075225
- name: density_ratio_z.maxwell.ratio_1.bin_11
  value: 1.537556004914451
  stderr: 0.019194206192270174
- name: gamma_z.maxwell.ratio_1.bin_12
  value: 0.977644317769169
  stderr: 0.004607118215099392
- name: density_ratio_z.maxwell.ratio_1.bin_12
  value: 1.4602507509784415
  stderr: 0.018727275859165275
- name: gamma_z.maxwell.ratio_1.bin_13
  value: 0.976716468042516
  stderr: 0.005368561777676821
- name: density_ratio_z.maxwell.ratio_1.bin_13
  value: 1.3965162491756673
  stderr: 0.013439284699910773
- name: gamma_z.maxwell.ratio_1.bin_14
  value: 0.975897197782862
  stderr: 0.004094469788183527
- name: density_ratio_z.maxwell.ratio_1.bin_14
  value: 1.3217269881870553
  stderr: 0.009065129773439587
- name: gamma_z.maxwell.ratio_1.bin_15
  value: 0.9702176026099395
  stderr: 0.004389175736126341
- name: density_ratio_z.maxwell.ratio_1.bin_15
  value: 1.2501671946221269
  stderr: 0.009216742528017565
- name: gamma_z.maxwell.ratio_1.bin_16
  value: 0.9698553646771577
  stderr: 0.0035294764859680424
- name: density_ratio_z.maxwell.ratio_1.bin_16
  value: 1.1909458678256521
  stderr: 0.010839600882403076
- name: gamma_z.maxwell.ratio_1.bin_17
  value: 0.9734106604097217
  stderr: 0.0053108142917263615
- name: density_ratio_z.maxwell.ratio_1.bin_17
  value: 1.1270253294437043
  stderr: 0.01005354006105017
- name: gamma_z.maxwell.ratio_1.bin_18
  value: 0.963814940860435
  stderr: 0.0068025658671234095
- name: density_ratio_z.maxwell.ratio_1.bin_18
  value: 1.064929180020576
  stderr: 0.01072982538269427
- name: gamma_z.maxwell.ratio_1.bin_19
  value: 0.9616187033213237
  stderr: 0.003721532159574117
- name: density_ratio_z.maxwell.ratio_1.bin_19
  value: 1.0076280119395926
  stderr: 0.00850034834623501
- name: gamma_z.maxwell.ratio_1.bin_20
  value: 0.9543056581148868
  stderr: 0.005709028874914331
- name: density_ratio_z.maxwell.ratio_1.bin_20
  value: 0.9537884625605059
  stderr: 0.008938398858381607
- name: gamma_z.maxwell.ratio_1.bin_21
  value: 0.9539264287280143
  stderr: 0.0027340162419043895
- name: density_ratio_z.maxwell.ratio_1.bin_21
  value: 0.9020772093238387
  stderr: 0.007327156576329777
- name: gamma_z.maxwell.ratio_1.bin_22
  value: 0.9430548944933032
  stderr: 0.002838170864379986
- name: density_ratio_z.maxwell.ratio_1.bin_22
  value: 0.8642565587205085
  stderr: 0.00558869423678016
- name: gamma_z.maxwell.ratio_1.bin_23
  value: 0.9374121116256482
  stderr: 0.0027708396584714013
- name: density_ratio_z.maxwell.ratio_1.bin_23
  value: 0.8222082949241353
  stderr: 0.005227224439213627
- name: gamma_z.maxwell.ratio_1.bin_24
  value: 0.9217687651469493
  stderr: 0.002607161112664789
- name: density_ratio_z.maxwell.ratio_1.bin_24
  value: 0.7936517606688284
  stderr: 0.005766858127489289
- name: gamma_z.maxwell.ratio_1.bin_25
  value: 0.9189232133139356
  stderr: 0.0048773279691891325
- name: density_ratio_z.maxwell.ratio_1.bin_25
  value: 0.7543217514507696
  stderr: 0.004597199602373376
- name: gamma_z.maxwell.ratio_1.bin_26
  value: 0.913117142929266
  stderr: 0.00325031352859576
- name: density_ratio_z.maxwell.ratio_1.bin_26
  value: 0.7243667646418234
  stderr: 0.004551857890469793
- name: gamma_z.maxwell.ratio_1.bin_27
  value: 0.9000295223330422
  stderr: 0.0029886303853702625
- name: density_ratio_z.maxwell.ratio_1.bin_27
  value: 0.703824079783654
  stderr: 0.003549669410843391
- name: gamma_z.maxwell.ratio_1.bin_28
  value: 0.8965440754542809
  stderr: 0.0036320537146639436
- name: density_ratio_z.maxwell.ratio_1.bin_28
  value: 0.6792363298305973
  stderr: 0.004452446805770269
- name: gamma_z.maxwell.ratio_1.bin_29
  value: 0.8847710275159395
  stderr: 0.004633258086776944
- name: density_ratio_z.maxwell.ratio_1.bin_29
  value: 0.6687167823468065
  stderr: 0.004663092006170252
- name: gamma_z.maxwell.ratio_1.bin_30
  value: 0.8778816258028251
  stderr: 0.0034392620451986116
- name: density_ratio_z.maxwell.ratio_1.bin_30
  value: 0.66568482196131
  stderr: 0.004978082973746349
- name: gamma_z.maxwell.ratio_1.bin_31
  value: 0.8782616798762723
  stderr: 0.004380516124056193
- name: density_ratio_z.maxwell.ratio_1.bin_31
  value: 0.6621566785854861
  stderr: 0.004700307325559056
- name: gamma_z.maxwell.ratio_1.bin_32
  value: 0.8768655344959123
  stderr: 0.0024047702365252274
- name: density_ratio_z.maxwell.ratio_1.bin_32
  value: 0.6617321954432136
  stderr: 0.0037145721026480036
- name: gamma_z.maxwell.ratio_1.bin_33
  value: 0.8780219571639286
  stderr: 0.0032391413794240318
- name: density_ratio_z.maxwell.ratio_1.bin_33
  value: 0.6672936107707454
  stderr: 0.0035856122316741223
- name: gamma_z.maxwell.ratio_1.bin_34
  value: 0.8845994495534505
  stderr: 0.004746091131211638
- name: density_ratio_z.maxwell.ratio_1.bin_34
  value: 0.6750825802221382
  stderr: 0.004821951808647844
- name: gamma_z.maxwell.ratio_1.bin_35
  value: 0.8887996351571209
  stderr: 0.004149170233040678
- name: density_ratio_z.maxwell.ratio_1.bin_35
  value: 0.6904442610988887
  stderr: 0.004336722259301274
- name: gamma_z.maxwell.ratio_1.bin_36
  value: 0.8972153120759522
  stderr: 0.0027972021441645097
- name: density_ratio_z.maxwell.ratio_1.bin_36
  value: 0.7017173364187047
  stderr: 0.005467375474898437
- name: gamma_z.maxwell.ratio_1.bin_37
  value: 0.9101640049646786
  stderr: 0.0034138270196303502
- name: density_ratio_z.maxwell.ratio_1.bin_37
  value: 0.7250483512131141
  stderr: 0.006077920086620996
- name: gamma_z.maxwell.ratio_1.bin_38
  value: 0.9239266202521771
  stderr: 0.003899656289608227
- name: density_ratio_z.maxwell.ratio_1.bin_38
  value: 0.7563770993964581
  stderr: 0.0052447871653270115
- name: gamma_z.maxwell.ratio_1.bin_39
  value: 0.9298479549209703
  stderr: 0.003946114910957521
- name: density_ratio_z.maxwell.ratio_1.bin_39
  value: 0.7910919597992663
  stderr: 0.004827117889596345
- name: gamma_z.maxwell.ratio_1.bin_40
  value: 0.9410563573577305
  stderr: 0.004133570192007437
- name: density_ratio_z.maxwell.ratio_1.bin_40
  value: 0.8283225915579814
  stderr: 0.005600806643676236
- name: gamma_z.maxwell.ratio_1.bin_41
  value: 0.9454620720487965
  stderr: 0.004658929087660368
- name: density_ratio_z.maxwell.ratio_1.bin_41
  value: 0.870926719943113
  stderr: 0.007747364852430076
- name: gamma_z.maxwell.ratio_1.bin_42
  value: 0.9546688500310272
  stderr: 0.005413931023130995
- name: density_ratio_z.maxwell.ratio_1.bin_42
  value: 0.9111118875216582
  stderr: 0.00612565609173867
- name: gamma_z.maxwell.ratio_1.bin_43
  value: 0.958057815430502
  stderr: 0.004542541758820419
- name: density_ratio_z.maxwell.ratio_1.bin_43
  value: 0.9569078635979179
  stderr: 0.006697124982625393
- name: gamma_z.maxwell.ratio_1.bin_44
  value: 0.9667148471747672
  stderr: 0.004444195306572059
- name: density_ratio_z.maxwell.ratio_1.bin_44
  value: 1.0162852604578345
  stderr: 0.007388469993887422
- name: gamma_z.maxwell.ratio_1.bin_45
  value: 0.9702989474681528
  stderr: 0.0038912570323321066
- name: density_ratio_z.maxwell.ratio_1.bin_45
  value: 1.0758003228048127
  stderr: 0.0085461359524272
- name: gamma_z.maxwell.ratio_1.bin_46
  value: 0.9708739183257822
  stderr: 0.005162847327123747
- name: density_ratio_z.maxwell.ratio_1.bin_46
  value: 1.1348994329390976
  stderr: 0.010126483273368281
- name: gamma_z.maxwell.ratio_1.bin_47
  value: 0.9691590002093434
  stderr: 0.0035513008170877046
- name: density_ratio_z.maxwell.ratio_1.bin_47
  value: 1.2085212246379275
  stderr: 0.011348611312649106
- name: gamma_z.maxwell.ratio_1.bin_48
  value: 0.9745007812287452
  stderr: 0.004517376263513334
- name: density_ratio_z.maxwell.ratio_1.bin_48
  value: 1.2649173780344232
  stderr: 0.011246398477792427
- name: gamma_z.maxwell.ratio_1.bin_49
  value: 0.9737498815547533
  stderr: 0.00473749189801784
- name: density_ratio_z.maxwell.ratio_1.bin_49
  value: 1.3283884801632317
  stderr: 0.009954483973482857
- name: gamma_z.maxwell.ratio_1.bin_50
  value: 0.9812201877097593
  stderr: 0.006249062879553231
- name: density_ratio_z.maxwell.ratio_1.bin_50
  value: 1.388680816269504
  stderr: 0.012345838481997735
- name: gamma_z.maxwell.ratio_1.bin_51
  value: 0.9837386332573514
  stderr: 0.003807137418480167
- name: density_ratio_z.maxwell.ratio_1.bin_51
  value: 1.4533693883091086
  stderr: 0.01346781799365474
- name: gamma_z.maxwell.ratio_1.bin_52
  value: 0.9787801926830858
  stderr: 0.0056976671385064485
- name: density_ratio_z.maxwell.ratio_1.bin_52
  value: 1.5387985795430394
  stderr: 0.014076972981452225
- name: gamma_z.maxwell.ratio_1.bin_53
  value: 0.9784905147079355
  stderr: 0.00585588820212505
- name: density_ratio_z.maxwell.ratio_1.bin_53
  value: 1.610852429480032
  stderr: 0.015846557842071285
- name: gamma_z.maxwell.ratio_1.bin_54
  value: 0.9835871814122268
  stderr: 0.005436447174885368
- name: density_ratio_z.maxwell.ratio_1.bin_54
  value: 1.6848342781691616
  stderr: 0.0145970154943259
- name: gamma_z.maxwell.ratio_1.bin_55
  value: 0.9874577797127568
  stderr: 0.00559350652853825
- name: density_ratio_z.maxwell.ratio_1.bin_55
  value: 1.757283186471694
  stderr: 0.019380390373474683
- name: gamma_z.maxwell.ratio_1.bin_56
  value: 0.9806451100837188
  stderr: 0.004873192019756023
- name: density_ratio_z.maxwell.ratio_1.bin_56
  value: 1.8699124932445494
  stderr: 0.024654193584705282
- name: gamma_z.maxwell.ratio_1.bin_57
  value: 0.9847337843548292
  stderr: 0.004404607608946055
- name: density_ratio_z.maxwell.ratio_1.bin_57
  value: 1.9254889916366726
  stderr: 0.026101755783330138
- name: gamma_z.maxwell.ratio_1.bin_58
  value: 0.9868567748248588
  stderr: 0.004883177779932303
- name: density_ratio_z.maxwell.ratio_1.bin_58
  value: 2.0079643883195555
  stderr: 0.02959452795503359
- name: gamma_z.maxwell.ratio_1.bin_59
  value: 0.9894628234179074
  stderr: 0.003914048046215487
- name: density_ratio_z.maxwell.ratio_1.bin_59
  value: 2.0925583325259507
  stderr: 0.035594704119234696
- name: gamma_z.maxwell.ratio_1.bin_60
  value: 0.9782525055535054
  stderr: 0.005061755317941627
- name: density_ratio_z.maxwell.ratio_1.bin_60
  value: 2.1793778954208
  stderr: 0.0383296542503675
- name: gamma_z.maxwell.ratio_1.bin_61
  value: 0.9730631293561725
  stderr: 0.0048215538739833
- name: density_ratio_z.maxwell.ratio_1.bin_61
  value: 2.281121711859858
  stderr: 0.03958764323721322
- name: gamma_z.maxwell.ratio_1.bin_62
  value: 0.9705979823072091
  stderr: 0.0058086813496553025
- name: density_ratio_z.maxwell.ratio_1.bin_62
  value: 2.348293731838569
  stderr: 0.046909955371887364
- name: gamma_z.maxwell.ratio_1.bin_63
  value: 0.9686983608728403
  stderr: 0.005669321070239213
- name: density_ratio_z.maxwell.ratio_1.bin_63
  value: 2.408151231753194
  stderr: 0.04519756344887008
- name: gamma_z.maxwell.ratio_5.bin_0
  value: 0.3857010808604769
  stderr: 0.001981527798281358
- name: density_ratio_z.maxwell.ratio_5.bin_0
  value: 3.7573161610763806
  stderr: 0.04135911398097041
- name: gamma_z.maxwell.ratio_5.bin_1
  value: 0.4305244744326716
  stderr: 0.00196949292437859
- name: density_ratio_z.maxwell.ratio_5.bin_1
  value: 3.333794818415813
  stderr: 0.048640930845351114
- name: gamma_z.maxwell.ratio_5.bin_2
  value: 0.49833189124388416
  stderr: 0.0033670698937260006
- name: density_ratio_z.maxwell.ratio_5.bin_2
  value: 2.8473440003522295
  stderr: 0.03651476759641011
- name: gamma_z.maxwell.ratio_5.bin_3
  value: 0.547527822392767
  stderr: 0.00358119491770766
- name: density_ratio_z.maxwell.ratio_5.bin_3
  value: 2.565484625443424
  stderr: 0.035053486675117214
- name: gamma_z.maxwell.ratio_5.bin_4
  value: 0.5923526924164095
  stderr: 0.0034327564807409548
- name: density_ratio_z.maxwell.ratio_5.bin_4
  value: 2.3317765093478235
  stderr: 0.035520187412146756
- name: gamma_z.maxwell.ratio_5.bin_5
  value: 0.6309326579600046
  stderr: 0.005180129034295846
- name: density_ratio_z.maxwell.ratio_5.bin_5
  value: 2.1560531905019196
  stderr: 0.029964609404800478
- name: gamma_z.maxwell.ratio_5.bin_6
  value: 0.6662195186897264
  stderr: 0.004277461440823649
- name: density_ratio_z.maxwell.ratio_5.bin_6
  value: 2.0124130734923966
  stderr: 0.02062431608401747
- name: gamma_z.maxwell.ratio_5.bin_7
  value: 0.7009228634067561
  stderr: 0.003329005753407756
- name: density_ratio_z.maxwell.ratio_5.bin_7
  value: 1.8639043589519297
  stderr: 0.01971723511836732
- name: gamma_z.maxwell.ratio_5.bin_8
  value: 0.7280242365769384
  stderr: 0.0037922709793249514
- name: density_ratio_z.maxwell.ratio_5.bin_8
  value: 1.748256725269137
  stderr: 0.019378430343403755
- name: gamma_z.maxwell.ratio_5.bin_9
  value: 0.7539439698695268
  stderr: 0.0033037867025931806
- name: density_ratio_z.maxwell.ratio_5.bin_9
  value: 1.6407079067181685
  stderr: 0.018237509576863667
- name: gamma_z.maxwell.ratio_5.bin_10
  value: 0.773534999892463
  stderr: 0.004018950105590526
- name: density_ratio_z.maxwell.ratio_5.bin_10
  value: 1.5491797706427286
  stderr: 0.018478918179000416
- name: gamma_z.maxwell.ratio_5.bin_11
  value: 0.7921383478643216
  stderr: 0.003331411218152218
- name: density_ratio_z.maxwell.ratio_5.bin_11
  value: 1.4721072083834734
  stderr: 0.017193805888213794
- name: gamma_z.maxwell.ratio_5.bin_12
  value: 0.8180372517806054
  stderr: 0.0033869352558556515
- name: density_ratio_z.maxwell.ratio_5.bin_12
  value: 1.3705894471524676
  stderr: 0.014543343738465862
- name: gamma_z.maxwell.ratio_5.bin_13
  value: 0.8311128097476398
  stderr: 0.004377801976083222
- name: density_ratio_z.maxwell.ratio_5.bin_13
  value: 1.2944890396592332
  stderr: 0.011909267254106154
- name: gamma_z.maxwell.ratio_5.bin_14
  value: 0.8468161778199296
  stderr: 0.0035402061999319817
- name: density_ratio_z.maxwell.ratio_5.bin_14
  value: 1.2276413753205593
  stderr: 0.010511697158406849
- name: gamma_z.maxwell.ratio_5.bin_15
  value: 0.8597358253933135
  stderr: 0.002470273222964996
- name: density_ratio_z.maxwell.ratio_5.bin_15
  value: 1.1640314354912116
  stderr: 0.009249484639163443
- name: gamma_z.maxwell.ratio_5.bin_16
  value: 0.8681693880305028
  stderr: 0.003539402017830401
- name: density_ratio_z.maxwell.ratio_5.bin_16
  value: 1.099851923068906
  stderr: 0.007539972128647387
- name: gamma_z.maxwell.ratio_5.bin_17
  value: 0.8800186969059081
  stderr: 0.003227347660133942
- name: density_ratio_z.maxwell.ratio_5.bin_17
  value: 1.037523430911127
  stderr: 0.00804621328974409
- name: gamma_z.maxwell.ratio_5.bin_18
  value: 0.8823689261815024
  stderr: 0.004399989632848477
- name: density_ratio_z.maxwell.ratio_5.bin_18
  value: 0.982099213273097
  stderr: 0.006444400569008945
- name: gamma_z.maxwell.ratio_5.bin_19
  value: 0.886329470696609
  stderr: 0.003207744410346233
- name: density_ratio_z.maxwell.ratio_5.bin_19
  value: 0.9365964582146824
  stderr: 0.006098047879634274
- name: gamma_z.maxwell.ratio_5.bin_20
  value: 0.8897150204841905
  stderr: 0.0031444752564678165
- name: density_ratio_z.maxwell.ratio_5.bin_20
  value: 0.8945486669565236
  stderr: 0.006613864438159943
- name: gamma_z.maxwell.ratio_5.bin_21
  value: 0.8889250432088279
  stderr: 0.0041957499988848216
- name: density_ratio_z.maxwell.ratio_5.bin_21
  value: 0.8565442543824909
  stderr: 0.004947998007281668
- name: gamma_z.maxwell.ratio_5.bin_22
  value: 0.8905237123951151
  stderr: 0.00401083821777447
- name: density_ratio_z.maxwell.ratio_5.bin_22
  value: 0.8174062107176004
  stderr: 0.004930612728176601
- name: gamma_z.maxwell.ratio_5.bin_23
  value: 0.8875085265011439
  stderr: 0.003960268811106926
- name: density_ratio_z.maxwell.ratio_5.bin_23
  value: 0.7853413967364031
  stderr: 0.0055810950611540795
- name: gamma_z.maxwell.ratio_5.bin_24
  value: 0.8876966443525036
  stderr: 0.003981706590555442
- name: density_ratio_z.maxwell.ratio_5.bin_24
  value: 0.7569068577297255
  stderr: 0.0064490210862272945
- name: gamma_z.maxwell.ratio_5.bin_25
  value: 0.8797313116036884
  stderr: 0.003712635332232896
- name: density_ratio_z.maxwell.ratio_5.bin_25
  value: 0.7320690112124422
  stderr: 0.005604633655215822
- name: gamma_z.maxwell.ratio_5.bin_26
  value: 0.8671495175419631
  stderr: 0.00410801627141381
- name: density_ratio_z.maxwell.ratio_5.bin_26
  value: 0.7148729745807785
  stderr: 0.005127301092656829
- name: gamma_z.maxwell.ratio_5.bin_27
  value: 0.8705559524341286
  stderr: 0.0028758794752348107
- name: density_ratio_z.maxwell.ratio_5.bin_27
  value: 0.6867498546017895
  stderr: 0.004213009319042835
- name: gamma_z.maxwell.ratio_5.bin_28
  value: 0.862974971023449
  stderr: 0.0030007856921414828
- name: density_ratio_z.maxwell.ratio_5.bin_28
  value: 0.6736822463207478
  stderr: 0.0042209575650851185
- name: gamma_z.maxwell.ratio_5.bin_29
  value: 0.859601180011988
  stderr: 0.003272218052199824
- name: density_ratio_z.maxwell.ratio_5.bin_29
  value: 0.663588518925338
  stderr: 0.005899459162043247
- name: gamma_z.maxwell.ratio_5.bin_30
  value: 0.858342276693197
  stderr: 0.0031578937411847635
- name: density_ratio_z.maxwell.ratio_5.bin_30
  value: 0.6547312640289911
  stderr: 0.0040602192265649095
- name: gamma_z.maxwell.ratio_5.bin_31
  value: 0.8567029608797612
  stderr: 0.0034479020201360643
- name: density_ratio_z.maxwell.ratio_5.bin_31
  value: 0.6533605231058992
  stderr: 0.0032175751694688325
- name: gamma_z.maxwell.ratio_5.bin_32
  value: 0.8585271245894089
  stderr: 0.004189433830251052
- name: density_ratio_z.maxwell.ratio_5.bin_32
  value: 0.650534051695193
  stderr: 0.0030914319008093437
- name: gamma_z.maxwell.ratio_5.bin_33
  value: 0.8613653069063617
  stderr: 0.004336651693959782
- name: density_ratio_z.maxwell.ratio_5.bin_33
  value: 0.6527490161777451
  stderr: 0.00501372112083404
- name: gamma_z.maxwell.ratio_5.bin_34
  value: 0.8609351250395025
  stderr: 0.0041567473442252175
- name: density_ratio_z.maxwell.ratio_5.bin_34
  value: 0.6642843180367253
  stderr: 0.005502308088602338
- name: gamma_z.maxwell.ratio_5.bin_35
  value: 0.8612833166155913
  stderr: 0.0033220624264734284
- name: density_ratio_z.maxwell.ratio_5.bin_35
  value: 0.6795830163288867
  stderr: 0.004825084365384322
- name: gamma_z.maxwell.ratio_5.bin_36
  value: 0.8685321288303578
  stderr: 0.00344016410747535
- name: density_ratio_z.maxwell.ratio_5.bin_36
  value: 0.693745146396352
  stderr: 0.0034140575249644455
- name: gamma_z.maxwell.ratio_5.bin_37
  value: 0.8758366915898127
  stderr: 0.0039968089528366465
- name: density_ratio_z.maxwell.ratio_5.bin_37
  value: 0.707282744144473
  stderr: 0.004005542029281042
- name: gamma_z.maxwell.ratio_5.bin_38
  value: 0.8837942667476334
  stderr: 0.0031521477228940577
- name: density_ratio_z.maxwell.ratio_5.bin_38
  value: 0.7331920527333983
  stderr: 0.003520875477099811
- name: gamma_z.maxwell.ratio_5.bin_39
  value: 0.8871819263118512
  stderr: 0.003012757416489658
- name: density_ratio_z.maxwell.ratio_5.bin_39
  value: 0.7615538032750863
  stderr: 0.0038998454147692644
- name: gamma_z.maxwell.ratio_5.bin_40
  value: 0.8904471879233631
  stderr: 0.0045225484012860456
- name: density_ratio_z.maxwell.ratio_5.bin_40
  value: 0.7888333472169387
  stderr: 0.004404193188568194
- name: gamma_z.maxwell.ratio_5.bin_41
  value: 0.894310560877274
  stderr: 0.003798229870332865
- name: density_ratio_z.maxwell.ratio_5.bin_41
  value: 0.8160632753641195
  stderr: 0.004952300952481412
- name: gamma_z.maxwell.ratio_5.bin_42
  value: 0.8909146009247462
  stderr: 0.0034019956899884666
- name: density_ratio_z.maxwell.ratio_5.bin_42
  value: 0.8546086819504026
  stderr: 0.004906154143624429
- name: gamma_z.maxwell.ratio_5.bin_43
  value: 0.8878631454028981
  stderr: 0.0040906665144480325
- name: density_ratio_z.maxwell.ratio_5.bin_43
  value: 0.89093012084952
  stderr: 0.007660512977537844
- name: gamma_z.maxwell.ratio_5.bin_44
  value: 0.889068316311342
  stderr: 0.003270425155021286
- name: density_ratio_z.maxwell.ratio_5.bin_44
  value: 0.9354248995496586
  stderr: 0.006487834378837823
- name: gamma_z.maxwell.ratio_5.bin_45
  value: 0.8808297779943822
  stderr: 0.003618134722265635
- name: density_ratio_z.maxwell.ratio_5.bin_45
  value: 0.987940881443855
  stderr: 0.009823606558866573
- name: gamma_z.maxwell.ratio_5.bin_46
  value: 0.8738225756623837
  stderr: 0.004762731155012197
- name: density_ratio_z.maxwell.ratio_5.bin_46
  value: 1.040557133189173
  stderr: 0.00893149850020084
- name: gamma_z.maxwell.ratio_5.bin_47
  value: 0.8666825022464059
  stderr: 0.004647069579211281
- name: density_ratio_z.maxwell.ratio_5.bin_47
  value: 1.0874451957473346
  stderr: 0.007271933859530311
- name: gamma_z.maxwell.ratio_5.bin_48
  value: 0.856629670289656
  stderr: 0.00443478711320707
- name: density_ratio_z.maxwell.ratio_5.bin_48
  value: 1.148365075446581
  stderr: 0.009267309151983124
- name: gamma_z.maxwell.ratio_5.bin_49
  value: 0.8421455691749806
  stderr: 0.005238616108438733
- name: density_ratio_z.maxwell.ratio_5.bin_49
  value: 1.2224971333476347
  stderr: 0.012967410275846879
- name: gamma_z.maxwell.ratio_5.bin_50
  value: 0.8311634644737536
  stderr: 0.004892064925115572
- name: density_ratio_z.maxwell.ratio_5.bin_50
  value: 1.291578028534075
  stderr: 0.011574620454611838
- name: gamma_z.maxwell.ratio_5.bin_51
  value: 0.8107560038700241
  stderr: 0.004721257097536312
- name: density_ratio_z.maxwell.ratio_5.bin_51
  value: 1.3746332366648908
  stderr: 0.011061914761932594
- name: gamma_z.maxwell.ratio_5.bin_52
  value: 0.7923270285799868
  stderr: 0.004634290187337984
- name: density_ratio_z.maxwell.ratio_5.bin_52
  value: 1.442790460253291
  stderr: 0.01382954421346083
- name: gamma_z.maxwell.ratio_5.bin_53
  value: 0.7708309255853795
  stderr: 0.0036825200750847864
- name: density_ratio_z.maxwell.ratio_5.bin_53
  value: 1.5163010640080865
  stderr: 0.015385747910553273
- name: gamma_z.maxwell.ratio_5.bin_54
  value: 0.7466511739483969
  stderr: 0.004037409827254789
- name: density_ratio_z.maxwell.ratio_5.bin_54
  value: 1.6195950580012155
  stderr: 0.016518440204476122
- name: gamma_z.maxwell.ratio_5.bin_55
  value: 0.7246024911763473
  stderr: 0.0044981276566390845
- name: density_ratio_z.maxwell.ratio_5.bin_55
  value: 1.7226958820495166
  stderr: 0.0163530797128663
- name: gamma_z.maxwell.ratio_5.bin_56
  value: 0.7003104871582136
  stderr: 0.004412609141512269
- name: density_ratio_z.maxwell.ratio_5.bin_56
  value: 1.8358608569317305
  stderr: 0.021163209020236596
- name: gamma_z.maxwell.ratio_5.bin_57
  value: 0.6649781759252683
  stderr: 0.0035271707245152395
- name: density_ratio_z.maxwell.ratio_5.bin_57
  value: 1.96628552965385
  stderr: 0.01622352954636433
- name: gamma_z.maxwell.ratio_5.bin_58
  value: 0.6300983517598752
  stderr: 0.0038286233007314586
- name: density_ratio_z.maxwell.ratio_5.bin_58
  value: 2.1191699558186397
  stderr: 0.012027081701238031
- name: gamma_z.maxwell.ratio_5.bin_59
  value: 0.5916551932107859
  stderr: 0.0034387782188057743
- name: density_ratio_z.maxwell.ratio_5.bin_59
  value: 2.297769931453939
  stderr: 0.01782981683559008
- name: gamma_z.maxwell.ratio_5.bin_60
  value: 0.5462675235267542
  stderr: 0.0033302045208825587
- name: density_ratio_z.maxwell.ratio_5.bin_60
  value: 2.529615704549431
  stderr: 0.02486099098401588
- name: gamma_z.maxwell.ratio_5.bin_61
  value: 0.49278191329953674
  stderr: 0.0028284086055941743
- name: density_ratio_z.maxwell.ratio_5.bin_61
  value: 2.8380694462842406
  stderr: 0.026048752683618583
- name: gamma_z.maxwell.ratio_5.bin_62
  value: 0.4297533911664968
  stderr: 0.0024684660766784083
- name: density_ratio_z.maxwell.ratio_5.bin_62
  value: 3.3204947147309207
  stderr: 0.03362288985309586
- name: gamma_z.maxwell.ratio_5.bin_63
  value: 0.38649923784067836
  stderr: 0.0021501803867849346
- name: density_ratio_z.maxwell.ratio_5.bin_63
  value: 3.740534974000089
  stderr: 0.0393490735092187
- name: gamma_z.maxwell.ratio_25.bin_0
  value: 0.15724271469902817
  stderr: 0.0009547665536675699
- name: density_ratio_z.maxwell.ratio_25.bin_0
  value: 5.281507165890035
  stderr: 0.04624470078306238
- name: gamma_z.maxwell.ratio_25.bin_1
  value: 0.2111865149491641
  stderr: 0.0012805841342638411
- name: density_ratio_z.maxwell.ratio_25.bin_1
  value: 3.803271941344546
  stderr: 0.03695923482811669
- name: gamma_z.maxwell.ratio_25.bin_2
  value: 0.2897483329507344
  stderr: 0.0022998510849856083
- name: density_ratio_z.maxwell.ratio_25.bin_2
  value: 2.854283076311165
  stderr: 0.028472348860200777
- name: gamma_z.maxwell.ratio_25.bin_3
  value: 0.35033885768624645
  stderr: 0.0023313935385796906
- name: density_ratio_z.maxwell.ratio_25.bin_3
  value: 2.4026862377610505
  stderr: 0.02004094484983305
- name: gamma_z.maxwell.ratio_25.bin_4
  value: 0.4011836311154678
  stderr: 0.00281890942531144
- name: density_ratio_z.maxwell.ratio_25.bin_4
  value: 2.136669612869107
  stderr: 0.021197496412288214
- name: gamma_z.maxwell.ratio_25.bin_5
  value: 0.4515408263053366
  stderr: 0.003246457230462856
- name: density_ratio_z.maxwell.ratio_25.bin_5
  value: 1.909240099049268
  stderr: 0.01205799116672422
- name: gamma_z.maxwell.ratio_25.bin_6
  value: 0.49836469483979595
  stderr: 0.0026318797700286044
- name: density_ratio_z.maxwell.ratio_25.bin_6
  value: 1.7323559378122595
  stderr: 0.011692774657006006
- name: gamma_z.maxwell.ratio_25.bin_7
  value: 0.537931897911278
  stderr: 0.002890250763434725
- name: density_ratio_z.maxwell.ratio_25.bin_7
  value: 1.6076071038581767
  stderr: 0.010979954133049606
- name: gamma_z.maxwell.ratio_25.bin_8
  value: 0.5761398193524576
  stderr: 0.002957271316711429
- name: density_ratio_z.maxwell.ratio_25.bin_8
  value: 1.492019337195601
  stderr: 0.008744708019171083
- name: gamma_z.maxwell.ratio_25.bin_9
  value: 0.6075687556021985
  stderr: 0.002514338278118719
- name: density_ratio_z.maxwell.ratio_25.bin_9
  value: 1.403112462017474
  stderr: 0.01015379589077299
- name: gamma_z.maxwell.ratio_25.bin_10
  value: 0.6420265034911083
  stderr: 0.0026188523959857816
- name: density_ratio_z.maxwell.ratio_25.bin_10
  value: 1.3098062692970618
  stderr: 0.012439303266993265
- name: gamma_z.maxwell.ratio_25.bin_11
  value: 0.6698462561763222
  stderr: 0.0022498639885923217
- name: density_ratio_z.maxwell.ratio_25.bin_11
  value: 1.2411835184543725
  stderr: 0.011463645159534066
- name: gamma_z.maxwell.ratio_25.bin_12
  value: 0.7017878883771287
  stderr: 0.002766679323047027
- name: density_ratio_z.maxwell.ratio_25.bin_12
  value: 1.164411094652202
  stderr: 0.011579300781184649
- name: gamma_z.maxwell.ratio_25.bin_13
  value: 0.7247153306626068
  stderr: 0.003035579503802341
- name: density_ratio_z.maxwell.ratio_25.bin_13
  value: 1.0984416582738665
  stderr: 0.009577779939465694
- name: gamma_z.maxwell.ratio_25.bin_14
  value: 0.7456911759194909
  stderr: 0.003274263371850533
- name: density_ratio_z.maxwell.ratio_25.bin_14
  value: 1.0396933868945952
  stderr: 0.008511029599868518
- name: gamma_z.maxwell.ratio_25.bin_15
  value: 0.7596146121047538
  stderr: 0.004183260517266089
- name: density_ratio_z.maxwell.ratio_25.bin_15
  value: 1.001781681104445
  stderr: 0.009953194058112165
- name: gamma_z.maxwell.ratio_25.bin_16
  value: 0.7737001256596788
  stderr: 0.003918602651905118
- name: density_ratio_z.maxwell.ratio_25.bin_16
  value: 0.9571276829095953
  stderr: 0.008582623428231089
- name: gamma_z.maxwell.ratio_25.bin_17
  value: 0.7921761657142671
  stderr: 0.004045187608022322
- name: density_ratio_z.maxwell.ratio_25.bin_17
  value: 0.9034003189716057
  stderr: 0.007967397208922524
- name: gamma_z.maxwell.ratio_25.bin_18
  value: 0.8021239682139263
  stderr: 0.002575208056437682
- name: density_ratio_z.maxwell.ratio_25.bin_18
  value: 0.8690986674839236
  stderr: 0.006622975194468959
- name: gamma_z.maxwell.ratio_25.bin_19
  value: 0.806678158430241
  stderr: 0.0038968980201450985
- name: density_ratio_z.maxwell.ratio_25.bin_19
  value: 0.8341447248356854
  stderr: 0.007760714032067839
- name: gamma_z.maxwell.ratio_25.bin_20
  value: 0.8197638392940114
  stderr: 0.0042483121312330285
- name: density_ratio_z.maxwell.ratio_25.bin_20
  value: 0.7956042688332373
  stderr: 0.00663169967231063
- name: gamma_z.maxwell.ratio_25.bin_21
  value: 0.8210577893079924
  stderr: 0.003019882554858058
- name: density_ratio_z.maxwell.ratio_25.bin_21
  value: 0.7759045567069282
  stderr: 0.005302459159258547
- name: gamma_z.maxwell.ratio_25.bin_22
  value: 0.82923118848409
  stderr: 0.004125416684491311
- name: density_ratio_z.maxwell.ratio_25.bin_22
  value: 0.7508163554151789
  stderr: 0.0055317092000338524
- name: gamma_z.maxwell.ratio_25.bin_23
  value: 0.8274272824998291
  stderr: 0.004395627592471896
- name: density_ratio_z.maxwell.ratio_25.bin_23
  value: 0.7293006901544826
  stderr: 0.006528857641967296
- name: gamma_z.maxwell.ratio_25.bin_24
  value: 0.8279296124478077
  stderr: 0.0036378440140903963
- name: density_ratio_z.maxwell.ratio_25.bin_24
  value: 0.713323445472638
  stderr: 0.005865091852252242
- name: gamma_z.maxwell.ratio_25.bin_25
  value: 0.8316094730636608
  stderr: 0.0030897476421509187
- name: density_ratio_z.maxwell.ratio_25.bin_25
  value: 0.6934693286815693
  stderr: 0.005596426581241166
- name: gamma_z.maxwell.ratio_25.bin_26
  value: 0.8322300247759603
  stderr: 0.0036737638718130194
- name: density_ratio_z.maxwell.ratio_25.bin_26
  value: 0.6767263174804583
  stderr: 0.004731069229802914
- name: gamma_z.maxwell.ratio_25.bin_27
  value: 0.8263041287687528
  stderr: 0.0028741390196298086
- name: density_ratio_z.maxwell.ratio_25.bin_27
  value: 0.6689095430561925
  stderr: 0.004016094862544928
- name: gamma_z.maxwell.ratio_25.bin_28
  value: 0.8259059069543914
  stderr: 0.0030522762189616115
- name: density_ratio_z.maxwell.ratio_25.bin_28
  value: 0.6581769238570032
  stderr: 0.0036462423159758805
- name: gamma_z.maxwell.ratio_25.bin_29
  value: 0.824461311275633
  stderr: 0.0028028048691418543
- name: density_ratio_z.maxwell.ratio_25.bin_29
  value: 0.6522987106637774
  stderr: 0.00387672170936852
- name: gamma_z.maxwell.ratio_25.bin_30
  value: 0.8199526390948537
  stderr: 0.0037619055967496704
- name: density_ratio_z.maxwell.ratio_25.bin_30
  value: 0.6554961488089162
  stderr: 0.0036646456896437824
- name: gamma_z.maxwell.ratio_25.bin_31
  value: 0.8221898601890155
  stderr: 0.0040202878900251725
- name: density_ratio_z.maxwell.ratio_25.bin_31
  value: 0.6521033960630348
  stderr: 0.004733564570805709
- name: gamma_z.maxwell.ratio_25.bin_32
  value: 0.8262454518198245
  stderr: 0.003314245827628575
- name: density_ratio_z.maxwell.ratio_25.bin_32
  value: 0.6554735586714634
  stderr: 0.005261468063478335
- name: gamma_z.maxwell.ratio_25.bin_33
  value: 0.8319799435684033
  stderr: 0.0032747773321309204
- name: density_ratio_z.maxwell.ratio_25.bin_33
  value: 0.6572793494360905
  stderr: 0.004169934801543107
- name: gamma_z.maxwell.ratio_25.bin_34
  value: 0.8291524883409956
  stderr: 0.0029446473302282305
- name: density_ratio_z.maxwell.ratio_25.bin_34
  value: 0.6611730343877488
  stderr: 0.0047508461086701835
- name: gamma_z.maxwell.ratio_25.bin_35
  value: 0.8277047977609346
  stderr: 0.004332656555538181
- name: density_ratio_z.maxwell.ratio_25.bin_35
  value: 0.6678821725215626
  stderr: 0.0053298059214425255
- name: gamma_z.maxwell.ratio_25.bin_36
  value: 0.8311502909638304
  stderr: 0.003798278870453061
- name: density_ratio_z.maxwell.ratio_25.bin_36
  value: 0.6746944715901042
  stderr: 0.0051434668532891435
- name: gamma_z.maxwell.ratio_25.bin_37
  value: 0.8277141234760945
  stderr: 0.003993894256255825
- name: density_ratio_z.maxwell.ratio_25.bin_37
  value: 0.6875406202333071
  stderr: 0.00497851631366466
- name: gamma_z.maxwell.ratio_25.bin_38
  value: 0.8304403947557251
  stderr: 0.00468162224903629
- name: density_ratio_z.maxwell.ratio_25.bin_38
  value: 0.7000336719644695
  stderr: 0.005563625512389654
- name: gamma_z.maxwell.ratio_25.bin_39
  value: 0.8296484080059456
  stderr: 0.004208203621772505
- name: density_ratio_z.maxwell.ratio_25.bin_39
  value: 0.7159667359073182
  stderr: 0.00478929422839732
- name: gamma_z.maxwell.ratio_25.bin_40
  value: 0.8250505355913662
  stderr: 0.00432454793973066
- name: density_ratio_z.maxwell.ratio_25.bin_40
  value: 0.7408168809253425
  stderr: 0.0055475741035564815
- name: gamma_z.maxwell.ratio_25.bin_41
  value: 0.8209177921594697
  stderr: 0.0038833906590152643
- name: density_ratio_z.maxwell.ratio_25.bin_41
  value: 0.7637777827559957
  stderr: 0.005596707324579456
- name: gamma_z.maxwell.ratio_25.bin_42
  value: 0.822515495776902
  stderr: 0.0044099824037773195
- name: density_ratio_z.maxwell.ratio_25.bin_42
  value: 0.7817772424055055
  stderr: 0.006742000726878865
- name: gamma_z.maxwell.ratio_25.bin_43
  value: 0.8194157377978519
  stderr: 0.002583802541635242
- name: density_ratio_z.maxwell.ratio_25.bin_43
  value: 0.8059749828097136
  stderr: 0.007171307317344979
- name: gamma_z.maxwell.ratio_25.bin_44
  value: 0.8109958485964757
  stderr: 0.004109278824924071
- name: density_ratio_z.maxwell.ratio_25.bin_44
  value: 0.8353288704429879
  stderr: 0.007362545740366332
- name: gamma_z.maxwell.ratio_25.bin_45
  value: 0.8061523706279082
  stderr: 0.0030178021018529154
- name: density_ratio_z.maxwell.ratio_25.bin_45
  value: 0.8634189215531973
  stderr: 0.006362129037926107
- name: gamma_z.maxwell.ratio_25.bin_46
  value: 0.7895387121147175
  stderr: 0.002694889296242955
- name: density_ratio_z.maxwell.ratio_25.bin_46
  value: 0.9011572316385191
  stderr: 0.006795046846879304
- name: gamma_z.maxwell.ratio_25.bin_47
  value: 0.7748797768626255
  stderr: 0.0040560243245046325
- name: density_ratio_z.maxwell.ratio_25.bin_47
  value: 0.9405004140767289
  stderr: 0.009178624405948051
- name: gamma_z.maxwell.ratio_25.bin_48
  value: 0.7563019607830874
  stderr: 0.003973573231729376
- name: density_ratio_z.maxwell.ratio_25.bin_48
  value: 0.9935153033084887
  stderr: 0.010644788557430293
- name: gamma_z.maxwell.ratio_25.bin_49
  value: 0.7375852670199651
  stderr: 0.0031144033148601544
- name: density_ratio_z.maxwell.ratio_25.bin_49
  value: 1.042390344209425
  stderr: 0.01022246044264534
- name: gamma_z.maxwell.ratio_25.bin_50
  value: 0.7146830735439303
  stderr: 0.0034163391502235203
- name: density_ratio_z.maxwell.ratio_25.bin_50
  value: 1.1015069531258783
  stderr: 0.007250251846384778
- name: gamma_z.maxwell.ratio_25.bin_51
  value: 0.6911604192931361
  stderr: 0.0037062784524299476
- name: density_ratio_z.maxwell.ratio_25.bin_51
  value: 1.1665022524303035
  stderr: 0.010810906639704002
- name: gamma_z.maxwell.ratio_25.bin_52
  value: 0.6626297548911684
  stderr: 0.0037203339651920462
- name: density_ratio_z.maxwell.ratio_25.bin_52
  value: 1.2351397058587361
  stderr: 0.012469043794639117
- name: gamma_z.maxwell.ratio_25.bin_53
  value: 0.6380660604647497
  stderr: 0.003883712508314893
- name: density_ratio_z.maxwell.ratio_25.bin_53
  value: 1.3035390261989188
  stderr: 0.012834954691994771
- name: gamma_z.maxwell.ratio_25.bin_54
  value: 0.6078115525317889
  stderr: 0.0036739810558911808
- name: density_ratio_z.maxwell.ratio_25.bin_54
  value: 1.3847030883750029
  stderr: 0.011554772464949209
- name: gamma_z.maxwell.ratio_25.bin_55
  value: 0.5740696469167075
  stderr: 0.004036431926327496
- name: density_ratio_z.maxwell.ratio_25.bin_55
  value: 1.479368435883573
  stderr: 0.014574275771531897
- name: gamma_z.maxwell.ratio_25.bin_56
  value: 0.5345998545540599
  stderr: 0.00275831177443686
- name: density_ratio_z.maxwell.ratio_25.bin_56
  value: 1.6007167308642283
  stderr: 0.01409071807108993
- name: gamma_z.maxwell.ratio_25.bin_57
  value: 0.4947170561928343
  stderr: 0.003122186386782684
- name: density_ratio_z.maxwell.ratio_25.bin_57
  value: 1.7323631641678057
  stderr: 0.019063397363401534
- name: gamma_z.maxwell.ratio_25.bin_58
  value: 0.452232225584369
  stderr: 0.0031507192973642384
- name: density_ratio_z.maxwell.ratio_25.bin_58
  value: 1.8829713995645314
  stderr: 0.01801326351781106
- name: gamma_z.maxwell.ratio_25.bin_59
  value: 0.40116067997608773
  stderr: 0.0021001608996301995
- name: density_ratio_z.maxwell.ratio_25.bin_59
  value: 2.0972677534155086
  stderr: 0.01970475353069851
- name: gamma_z.maxwell.ratio_25.bin_60
  value: 0.3478134100339236
  stderr: 0.0015277329405272717
- name: density_ratio_z.maxwell.ratio_25.bin_60
  value: 2.3707381772544793
  stderr: 0.02673727835515775
- name: gamma_z.maxwell.ratio_25.bin_61
  value: 0.2844550692223802
  stderr: 0.00145640341257213
- name: density_ratio_z.maxwell.ratio_25.bin_61
  value: 2.8197864551534315
  stderr: 0.03387147888945202
- name: gamma_z.maxwell.ratio_25.bin_62
  value: 0.20961248084038292
  stderr: 0.0009142337046642438
- name: density_ratio_z.maxwell.ratio_25.bin_62
  value: 3.7222578536810182
  stderr: 0.03788979253773696
- name: gamma_z.maxwell.ratio_25.bin_63
  value: 0.1580172243755566
  stderr: 0.0009788978559547511
- name: density_ratio_z.maxwell.ratio_25.bin_63
  value: 5.107601833975626
  stderr: 0.05273906511246646
