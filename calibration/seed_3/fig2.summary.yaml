target: fig2
quality: paper
seed: 10544047247486708895
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 16
scene: paper/scenes/fig2.yaml
overrides:
- seed=10544047247486708895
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
  value: 0.9202432638613043
  stderr: 0.0013551967120751223
  headline: true
- name: centre_gamma.gaussian.ratio_1
  value: 0.8759785064802734
  stderr: 0.002384310317650979
  headline: true
- name: pooled_central_gamma.gaussian.ratio_1
  value: 0.96763309169092
  stderr: 0.0018387027678068012
- name: stationarity_z.bulk_gamma.gaussian.ratio_1
  value: 0.4265983313323284
  stderr: 1.0
- name: stationarity_z.centre_gamma.gaussian.ratio_1
  value: 0.7013529710429955
  stderr: 1.0
- name: stationarity_z.wall_gamma.gaussian.ratio_1
  value: 0.35102561834827495
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.gaussian.ratio_1
  value: -1.5277069771574447
  stderr: 1.0
- name: emission_energy_over_heating.a.gaussian.ratio_1
  value: 2.0027954672406247
  stderr: 0.003008659585922031
- name: wall_power.a.gaussian.ratio_1
  value: 1.6602644267384385
  stderr: 0.006011065802467057
- name: emission_energy_over_heating.b.gaussian.ratio_1
  value: 1.995293445535339
  stderr: 0.0076974571471539405
- name: wall_power.b.gaussian.ratio_1
  value: 0.3363879106778746
  stderr: 0.002988714692890713
- name: emission_energy_over_heating_exact.gaussian.ratio_1
  value: 2.0
  stderr: 0.0
- name: wall_gamma.gaussian.ratio_1
  value: 0.9346016366288461
  stderr: 0.0050227409123146695
  headline: true
- name: bulk_dome.gaussian.ratio_1
  value: -0.05094035416029252
  stderr: 0.002525010292733188
- name: wall_to_bulk_change.gaussian.ratio_1
  value: -0.014358372767541816
  stderr: 0.005605547204451704
- name: bulk_dome_over_wall_change.gaussian.ratio_1
  value: 3.547780447339202
  stderr: 1.4628035852378105
- name: wall_nearer_heating_ratio_than_bulk.gaussian.ratio_1
  value: 0.014358372767541816
  stderr: 0.005605547204451704
- name: wall_density_ratio.gaussian.ratio_1
  value: 2.3783962751491825
  stderr: 0.016906426893124882
- name: centre_density_ratio.gaussian.ratio_1
  value: 0.6549822952518927
  stderr: 0.004061905348939658
  headline: true
- name: bulk_gamma.gaussian.ratio_5
  value: 0.8709940719292883
  stderr: 0.0016284216446098858
  headline: true
- name: centre_gamma.gaussian.ratio_5
  value: 0.8550705029513339
  stderr: 0.002482760185012513
  headline: true
- name: pooled_central_gamma.gaussian.ratio_5
  value: 0.899209698500665
  stderr: 0.0017909418432007738
- name: stationarity_z.bulk_gamma.gaussian.ratio_5
  value: -0.8574562376806952
  stderr: 1.0
- name: stationarity_z.centre_gamma.gaussian.ratio_5
  value: -1.2077280438397389
  stderr: 1.0
- name: stationarity_z.wall_gamma.gaussian.ratio_5
  value: -0.8062926372013021
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.gaussian.ratio_5
  value: 0.41454505167332106
  stderr: 1.0
- name: emission_energy_over_heating.a.gaussian.ratio_5
  value: 2.0004121854324293
  stderr: 0.0029264630573642854
- name: wall_power.a.gaussian.ratio_5
  value: 1.3524958539364156
  stderr: 0.011117382482413627
- name: emission_energy_over_heating.b.gaussian.ratio_5
  value: 1.9960605889139664
  stderr: 0.00950535748015371
- name: wall_power.b.gaussian.ratio_5
  value: 3.3856268861112295
  stderr: 0.04012720000690871
- name: emission_energy_over_heating_exact.gaussian.ratio_5
  value: 2.0
  stderr: 0.0
- name: wall_gamma.gaussian.ratio_5
  value: 0.32639956920092084
  stderr: 0.0019075582541804579
  headline: true
- name: bulk_dome.gaussian.ratio_5
  value: -0.014729076240868721
  stderr: 0.0022050767443298645
- name: wall_to_bulk_change.gaussian.ratio_5
  value: 0.5445945027283675
  stderr: 0.002661096808129866
- name: bulk_dome_over_wall_change.gaussian.ratio_5
  value: -0.027045951009562946
  stderr: 0.004104589368102712
- name: wall_nearer_heating_ratio_than_bulk.gaussian.ratio_5
  value: 0.5445945027283676
  stderr: 0.0026610968081298416
- name: wall_density_ratio.gaussian.ratio_5
  value: 3.8338686423712938
  stderr: 0.036621713136188595
- name: centre_density_ratio.gaussian.ratio_5
  value: 0.6570684454063639
  stderr: 0.004841082629390916
  headline: true
- name: bulk_gamma.gaussian.ratio_25
  value: 0.8174094996901223
  stderr: 0.001753221539416504
  headline: true
- name: centre_gamma.gaussian.ratio_25
  value: 0.8223881643364462
  stderr: 0.002322206826769006
  headline: true
- name: pooled_central_gamma.gaussian.ratio_25
  value: 0.8291055394465142
  stderr: 0.0017031264449953007
- name: stationarity_z.bulk_gamma.gaussian.ratio_25
  value: 0.2448753133857704
  stderr: 1.0
- name: stationarity_z.centre_gamma.gaussian.ratio_25
  value: 0.43206336409033974
  stderr: 1.0
- name: stationarity_z.wall_gamma.gaussian.ratio_25
  value: 1.2410315195237125
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.gaussian.ratio_25
  value: 0.12907352096136682
  stderr: 1.0
- name: emission_energy_over_heating.a.gaussian.ratio_25
  value: 1.9971541251807183
  stderr: 0.002851300348551977
- name: wall_power.a.gaussian.ratio_25
  value: -8.486029079790008
  stderr: 0.11272702970298885
- name: emission_energy_over_heating.b.gaussian.ratio_25
  value: 1.9975313673118344
  stderr: 0.006588422670149725
- name: wall_power.b.gaussian.ratio_25
  value: 41.564524892384135
  stderr: 0.36249060180125064
- name: emission_energy_over_heating_exact.gaussian.ratio_25
  value: 2.0
  stderr: 0.0
- name: wall_gamma.gaussian.ratio_25
  value: 0.12217654385261943
  stderr: 0.0006996709056765264
  headline: true
- name: bulk_dome.gaussian.ratio_25
  value: 0.017256956834533543
  stderr: 0.001647908365511793
- name: wall_to_bulk_change.gaussian.ratio_25
  value: 0.6952329558375029
  stderr: 0.0020424109206702967
- name: bulk_dome_over_wall_change.gaussian.ratio_25
  value: 0.024821833731608976
  stderr: 0.002387250168672347
- name: wall_nearer_heating_ratio_than_bulk.gaussian.ratio_25
  value: 0.6952329558375029
  stderr: 0.002042410920670243
- name: wall_density_ratio.gaussian.ratio_25
  value: 5.627674327824061
  stderr: 0.03772982180537307
- name: centre_density_ratio.gaussian.ratio_25
  value: 0.6584554880231817
  stderr: 0.003373904886324621
  headline: true
- name: bulk_gamma_spread.gaussian.ratio_5_minus_ratio_1
  value: -0.049249191932015934
  stderr: 0.002118564415129544
- name: bulk_gamma_spread.gaussian.ratio_25_minus_ratio_5
  value: -0.05358457223916602
  stderr: 0.0023928106525397995
- name: gamma_z.gaussian.ratio_1.bin_0
  value: 0.9304362959915194
  stderr: 0.004864211319782975
- name: density_ratio_z.gaussian.ratio_1.bin_0
  value: 2.38582392667524
  stderr: 0.028231294104909002
- name: gamma_z.gaussian.ratio_1.bin_1
  value: 0.9217740476098496
  stderr: 0.005346426502418244
- name: density_ratio_z.gaussian.ratio_1.bin_1
  value: 2.3111340170337042
  stderr: 0.03384654010755557
- name: gamma_z.gaussian.ratio_1.bin_2
  value: 0.925302184433914
  stderr: 0.004740002844513253
- name: density_ratio_z.gaussian.ratio_1.bin_2
  value: 2.2092610113793576
  stderr: 0.029974023217854282
- name: gamma_z.gaussian.ratio_1.bin_3
  value: 0.9225923415696342
  stderr: 0.005588540325678027
- name: density_ratio_z.gaussian.ratio_1.bin_3
  value: 2.13464346106427
  stderr: 0.03170741650707898
- name: gamma_z.gaussian.ratio_1.bin_4
  value: 0.9275664043992592
  stderr: 0.005343989854585422
- name: density_ratio_z.gaussian.ratio_1.bin_4
  value: 2.0345494361398426
  stderr: 0.03125431460175655
- name: gamma_z.gaussian.ratio_1.bin_5
  value: 0.9318869609068634
  stderr: 0.0034757751200649592
- name: density_ratio_z.gaussian.ratio_1.bin_5
  value: 1.9531296677061536
  stderr: 0.029343836120912785
- name: gamma_z.gaussian.ratio_1.bin_6
  value: 0.9418050162092078
  stderr: 0.004717590563448009
- name: density_ratio_z.gaussian.ratio_1.bin_6
  value: 1.864610610904491
  stderr: 0.03015272310766098
- name: gamma_z.gaussian.ratio_1.bin_7
  value: 0.9412634655822704
  stderr: 0.004841785332940786
- name: density_ratio_z.gaussian.ratio_1.bin_7
  value: 1.7909092490143448
  stderr: 0.02536499278852875
- name: gamma_z.gaussian.ratio_1.bin_8
  value: 0.9413184109865008
  stderr: 0.00410652280672478
- name: density_ratio_z.gaussian.ratio_1.bin_8
  value: 1.7198305922420507
  stderr: 0.021003934148202317
- name: gamma_z.gaussian.ratio_1.bin_9
  value: 0.9465275311554032
  stderr: 0.004514731416080747
- name: density_ratio_z.gaussian.ratio_1.bin_9
  value: 1.6372310259714973
  stderr: 0.02290054098461522
- name: gamma_z.gaussian.ratio_1.bin_10
  value: 0.9430985182833576
  stderr: 0.004234584522272465
- name: density_ratio_z.gaussian.ratio_1.bin_10
  value: 1.559791920355164
  stderr: 0.019355002640774166
- name: gamma_z.gaussian.ratio_1.bin_11
  value: 0.951665727466718
  stderr: 0.004109975441014583
- name: density_ratio_z.gaussian.ratio_1.bin_11
  value: 1.4870212549674628
  stderr: 0.018239507599379357
- name: gamma_z.gaussian.ratio_1.bin_12
  value: 0.9589749237722944
  stderr: 0.005150855985882228
- name: density_ratio_z.gaussian.ratio_1.bin_12
  value: 1.4203330984365203
  stderr: 0.01760687867763639
- name: gamma_z.gaussian.ratio_1.bin_13
  value: 0.9572775648283613
  stderr: 0.0034649512298996006
- name: density_ratio_z.gaussian.ratio_1.bin_13
  value: 1.363383832879162
  stderr: 0.014865274430757509
- name: gamma_z.gaussian.ratio_1.bin_14
  value: 0.9560529625115645
  stderr: 0.0033240743999433018
- name: density_ratio_z.gaussian.ratio_1.bin_14
  value: 1.2946110490969862
  stderr: 0.016187601425605068
- name: gamma_z.gaussian.ratio_1.bin_15
  value: 0.9565356779476415
  stderr: 0.005917356605011401
- name: density_ratio_z.gaussian.ratio_1.bin_15
  value: 1.2260795018913078
  stderr: 0.014247116835710592
- name: gamma_z.gaussian.ratio_1.bin_16
  value: 0.9583387536120794
  stderr: 0.004190760277513032
- name: density_ratio_z.gaussian.ratio_1.bin_16
  value: 1.168477046561909
  stderr: 0.011679899573156337
- name: gamma_z.gaussian.ratio_1.bin_17
  value: 0.9513934309319696
  stderr: 0.0036900122535430016
- name: density_ratio_z.gaussian.ratio_1.bin_17
  value: 1.1121935339053526
  stderr: 0.008618417528280858
- name: gamma_z.gaussian.ratio_1.bin_18
  value: 0.9471493089120004
  stderr: 0.004411663567052398
- name: density_ratio_z.gaussian.ratio_1.bin_18
  value: 1.0630330008934727
  stderr: 0.009446330657283265
- name: gamma_z.gaussian.ratio_1.bin_19
  value: 0.9417536596480648
  stderr: 0.0034587435070804096
- name: density_ratio_z.gaussian.ratio_1.bin_19
  value: 1.010213732840028
  stderr: 0.00986055090782797
- name: gamma_z.gaussian.ratio_1.bin_20
  value: 0.9432753726178036
  stderr: 0.004804844693777753
- name: density_ratio_z.gaussian.ratio_1.bin_20
  value: 0.9472831817650943
  stderr: 0.008093789611626082
- name: gamma_z.gaussian.ratio_1.bin_21
  value: 0.9331035182347527
  stderr: 0.0045928312328093026
- name: density_ratio_z.gaussian.ratio_1.bin_21
  value: 0.9096086261661224
  stderr: 0.009512851130025445
- name: gamma_z.gaussian.ratio_1.bin_22
  value: 0.9344738124900281
  stderr: 0.00420903473448486
- name: density_ratio_z.gaussian.ratio_1.bin_22
  value: 0.8586536371596472
  stderr: 0.00933620117499637
- name: gamma_z.gaussian.ratio_1.bin_23
  value: 0.9273395286529371
  stderr: 0.0037227434926096746
- name: density_ratio_z.gaussian.ratio_1.bin_23
  value: 0.8131927670600115
  stderr: 0.008208592009464504
- name: gamma_z.gaussian.ratio_1.bin_24
  value: 0.9213395834257525
  stderr: 0.0032400682833788877
- name: density_ratio_z.gaussian.ratio_1.bin_24
  value: 0.7779646878768919
  stderr: 0.007438519642853486
- name: gamma_z.gaussian.ratio_1.bin_25
  value: 0.9169893766754292
  stderr: 0.0029855106165543608
- name: density_ratio_z.gaussian.ratio_1.bin_25
  value: 0.7456032245534279
  stderr: 0.007809579794518988
- name: gamma_z.gaussian.ratio_1.bin_26
  value: 0.9023776654465826
  stderr: 0.004197454551687275
- name: density_ratio_z.gaussian.ratio_1.bin_26
  value: 0.7213646035407599
  stderr: 0.007978455185361284
- name: gamma_z.gaussian.ratio_1.bin_27
  value: 0.900021900064508
  stderr: 0.003540423952288497
- name: density_ratio_z.gaussian.ratio_1.bin_27
  value: 0.6916745628213331
  stderr: 0.006300091566581376
- name: gamma_z.gaussian.ratio_1.bin_28
  value: 0.8931615937818076
  stderr: 0.003374516502548835
- name: density_ratio_z.gaussian.ratio_1.bin_28
  value: 0.6782472286660807
  stderr: 0.00397457581482778
- name: gamma_z.gaussian.ratio_1.bin_29
  value: 0.8826722161120052
  stderr: 0.003937688870722465
- name: density_ratio_z.gaussian.ratio_1.bin_29
  value: 0.6707470104611353
  stderr: 0.005170066035979323
- name: gamma_z.gaussian.ratio_1.bin_30
  value: 0.8764270680861377
  stderr: 0.0034315598722223554
- name: density_ratio_z.gaussian.ratio_1.bin_30
  value: 0.6589665961425094
  stderr: 0.004047929624966385
- name: gamma_z.gaussian.ratio_1.bin_31
  value: 0.8729169214869953
  stderr: 0.0030622599391891374
- name: density_ratio_z.gaussian.ratio_1.bin_31
  value: 0.655485468390726
  stderr: 0.004333277137045164
- name: gamma_z.gaussian.ratio_1.bin_32
  value: 0.8772224049918216
  stderr: 0.0029276906172451354
- name: density_ratio_z.gaussian.ratio_1.bin_32
  value: 0.6544796522486993
  stderr: 0.004528765980173095
- name: gamma_z.gaussian.ratio_1.bin_33
  value: 0.8773476313561395
  stderr: 0.003639257366901163
- name: density_ratio_z.gaussian.ratio_1.bin_33
  value: 0.6550247722520853
  stderr: 0.003849390635861423
- name: gamma_z.gaussian.ratio_1.bin_34
  value: 0.8810794776666961
  stderr: 0.0033646908676817663
- name: density_ratio_z.gaussian.ratio_1.bin_34
  value: 0.6610709736563003
  stderr: 0.004397218853189111
- name: gamma_z.gaussian.ratio_1.bin_35
  value: 0.889423136772007
  stderr: 0.004337787428186459
- name: density_ratio_z.gaussian.ratio_1.bin_35
  value: 0.6755963614003181
  stderr: 0.00584419019266444
- name: gamma_z.gaussian.ratio_1.bin_36
  value: 0.8922956029220676
  stderr: 0.004270983669835182
- name: density_ratio_z.gaussian.ratio_1.bin_36
  value: 0.6965225461201935
  stderr: 0.005372650271819722
- name: gamma_z.gaussian.ratio_1.bin_37
  value: 0.9003978880567672
  stderr: 0.0045992687360231115
- name: density_ratio_z.gaussian.ratio_1.bin_37
  value: 0.7181535571384121
  stderr: 0.005085921273130753
- name: gamma_z.gaussian.ratio_1.bin_38
  value: 0.9146653344419614
  stderr: 0.0039771675621396736
- name: density_ratio_z.gaussian.ratio_1.bin_38
  value: 0.7382042773007291
  stderr: 0.0046605597580131625
- name: gamma_z.gaussian.ratio_1.bin_39
  value: 0.9180315872118497
  stderr: 0.003247320353170866
- name: density_ratio_z.gaussian.ratio_1.bin_39
  value: 0.7761751798559542
  stderr: 0.005027390575436258
- name: gamma_z.gaussian.ratio_1.bin_40
  value: 0.9252814449108075
  stderr: 0.002743224825457369
- name: density_ratio_z.gaussian.ratio_1.bin_40
  value: 0.81397110042338
  stderr: 0.008406693362297804
- name: gamma_z.gaussian.ratio_1.bin_41
  value: 0.935240673470257
  stderr: 0.003139109983431104
- name: density_ratio_z.gaussian.ratio_1.bin_41
  value: 0.8481138694753824
  stderr: 0.008530004415778284
- name: gamma_z.gaussian.ratio_1.bin_42
  value: 0.9367487738768926
  stderr: 0.004237104662625691
- name: density_ratio_z.gaussian.ratio_1.bin_42
  value: 0.8960292904569438
  stderr: 0.007532969992345534
- name: gamma_z.gaussian.ratio_1.bin_43
  value: 0.948220679184093
  stderr: 0.004759388581780985
- name: density_ratio_z.gaussian.ratio_1.bin_43
  value: 0.9366237797455107
  stderr: 0.009762370840549522
- name: gamma_z.gaussian.ratio_1.bin_44
  value: 0.9562422493806431
  stderr: 0.004675606524236412
- name: density_ratio_z.gaussian.ratio_1.bin_44
  value: 0.9823540971054137
  stderr: 0.011383995820314772
- name: gamma_z.gaussian.ratio_1.bin_45
  value: 0.9594232060453014
  stderr: 0.003113834769401654
- name: density_ratio_z.gaussian.ratio_1.bin_45
  value: 1.0442261417807313
  stderr: 0.012397885841236135
- name: gamma_z.gaussian.ratio_1.bin_46
  value: 0.9662474399065284
  stderr: 0.005815362533663387
- name: density_ratio_z.gaussian.ratio_1.bin_46
  value: 1.0988459409060503
  stderr: 0.013496048924689023
- name: gamma_z.gaussian.ratio_1.bin_47
  value: 0.9671832031890503
  stderr: 0.005843276758876752
- name: density_ratio_z.gaussian.ratio_1.bin_47
  value: 1.1519238030313088
  stderr: 0.015190247027070282
- name: gamma_z.gaussian.ratio_1.bin_48
  value: 0.9587633308703862
  stderr: 0.006023338345433553
- name: density_ratio_z.gaussian.ratio_1.bin_48
  value: 1.2182401862543841
  stderr: 0.015201412969443337
- name: gamma_z.gaussian.ratio_1.bin_49
  value: 0.9588494841124799
  stderr: 0.00505516281920299
- name: density_ratio_z.gaussian.ratio_1.bin_49
  value: 1.2847128942725328
  stderr: 0.013564076799487979
- name: gamma_z.gaussian.ratio_1.bin_50
  value: 0.9655601734624623
  stderr: 0.005618892473568241
- name: density_ratio_z.gaussian.ratio_1.bin_50
  value: 1.348664814521294
  stderr: 0.014218536263139583
- name: gamma_z.gaussian.ratio_1.bin_51
  value: 0.968609142461482
  stderr: 0.0043524795442641175
- name: density_ratio_z.gaussian.ratio_1.bin_51
  value: 1.4128236429042147
  stderr: 0.01340131496759508
- name: gamma_z.gaussian.ratio_1.bin_52
  value: 0.9578222841251178
  stderr: 0.005276858843193122
- name: density_ratio_z.gaussian.ratio_1.bin_52
  value: 1.4933327171756534
  stderr: 0.016293677251462933
- name: gamma_z.gaussian.ratio_1.bin_53
  value: 0.9547800380355568
  stderr: 0.005807266223609701
- name: density_ratio_z.gaussian.ratio_1.bin_53
  value: 1.564726064219404
  stderr: 0.017670438269763052
- name: gamma_z.gaussian.ratio_1.bin_54
  value: 0.9471143822641416
  stderr: 0.0050240048849891925
- name: density_ratio_z.gaussian.ratio_1.bin_54
  value: 1.6467596995903375
  stderr: 0.02099991069520264
- name: gamma_z.gaussian.ratio_1.bin_55
  value: 0.9472607284829418
  stderr: 0.005732575532254442
- name: density_ratio_z.gaussian.ratio_1.bin_55
  value: 1.7262791076461728
  stderr: 0.02553445090197757
- name: gamma_z.gaussian.ratio_1.bin_56
  value: 0.9487104816831083
  stderr: 0.005386848032652402
- name: density_ratio_z.gaussian.ratio_1.bin_56
  value: 1.7877714529427948
  stderr: 0.0227712667155519
- name: gamma_z.gaussian.ratio_1.bin_57
  value: 0.9403350928078962
  stderr: 0.004648107779257783
- name: density_ratio_z.gaussian.ratio_1.bin_57
  value: 1.8685848615496226
  stderr: 0.027373395714946732
- name: gamma_z.gaussian.ratio_1.bin_58
  value: 0.9420948761900453
  stderr: 0.005640334929880839
- name: density_ratio_z.gaussian.ratio_1.bin_58
  value: 1.9485925914777233
  stderr: 0.024011891298535867
- name: gamma_z.gaussian.ratio_1.bin_59
  value: 0.9375813949103327
  stderr: 0.005649931168273403
- name: density_ratio_z.gaussian.ratio_1.bin_59
  value: 2.0231431081433557
  stderr: 0.025226155496797097
- name: gamma_z.gaussian.ratio_1.bin_60
  value: 0.9327880412452929
  stderr: 0.0035649355093478924
- name: density_ratio_z.gaussian.ratio_1.bin_60
  value: 2.1214173989711793
  stderr: 0.02633953382351389
- name: gamma_z.gaussian.ratio_1.bin_61
  value: 0.929801036879313
  stderr: 0.00573148178128998
- name: density_ratio_z.gaussian.ratio_1.bin_61
  value: 2.21094082616389
  stderr: 0.027325831144225883
- name: gamma_z.gaussian.ratio_1.bin_62
  value: 0.9295247346119365
  stderr: 0.005645086359219417
- name: density_ratio_z.gaussian.ratio_1.bin_62
  value: 2.3318181945456162
  stderr: 0.03226782674413322
- name: gamma_z.gaussian.ratio_1.bin_63
  value: 0.938602213981133
  stderr: 0.006922362102733111
- name: density_ratio_z.gaussian.ratio_1.bin_63
  value: 2.370996537914233
  stderr: 0.036540501408929636
- name: gamma_z.gaussian.ratio_5.bin_0
  value: 0.32790355789740044
  stderr: 0.002421605164915397
- name: density_ratio_z.gaussian.ratio_5.bin_0
  value: 3.8500685684178317
  stderr: 0.0566907948273579
- name: gamma_z.gaussian.ratio_5.bin_1
  value: 0.4175021445864815
  stderr: 0.0028834718443291408
- name: density_ratio_z.gaussian.ratio_5.bin_1
  value: 3.115868649072852
  stderr: 0.03650836698232866
- name: gamma_z.gaussian.ratio_5.bin_2
  value: 0.49849734667338
  stderr: 0.0026995604269523113
- name: density_ratio_z.gaussian.ratio_5.bin_2
  value: 2.6288912231156805
  stderr: 0.027561841034445624
- name: gamma_z.gaussian.ratio_5.bin_3
  value: 0.5600860414169203
  stderr: 0.0030522255951102597
- name: density_ratio_z.gaussian.ratio_5.bin_3
  value: 2.325083477473508
  stderr: 0.02564324160674386
- name: gamma_z.gaussian.ratio_5.bin_4
  value: 0.6081692200443002
  stderr: 0.003397990975971462
- name: density_ratio_z.gaussian.ratio_5.bin_4
  value: 2.1193376295335034
  stderr: 0.023284944422353383
- name: gamma_z.gaussian.ratio_5.bin_5
  value: 0.6432716840605908
  stderr: 0.004445551245510564
- name: density_ratio_z.gaussian.ratio_5.bin_5
  value: 1.9949691916441334
  stderr: 0.020164905502140444
- name: gamma_z.gaussian.ratio_5.bin_6
  value: 0.6799778614981973
  stderr: 0.0038145425112211823
- name: density_ratio_z.gaussian.ratio_5.bin_6
  value: 1.8546001458793047
  stderr: 0.017169023974261524
- name: gamma_z.gaussian.ratio_5.bin_7
  value: 0.7110657374384387
  stderr: 0.0020731378831199
- name: density_ratio_z.gaussian.ratio_5.bin_7
  value: 1.7340383415530196
  stderr: 0.013586489650258956
- name: gamma_z.gaussian.ratio_5.bin_8
  value: 0.7359785699130398
  stderr: 0.005076730407420881
- name: density_ratio_z.gaussian.ratio_5.bin_8
  value: 1.6321412206443568
  stderr: 0.014973587367726013
- name: gamma_z.gaussian.ratio_5.bin_9
  value: 0.759098496133732
  stderr: 0.004227219470373687
- name: density_ratio_z.gaussian.ratio_5.bin_9
  value: 1.5447294075288998
  stderr: 0.012915259779017762
- name: gamma_z.gaussian.ratio_5.bin_10
  value: 0.7790107517912722
  stderr: 0.0023265483489447944
- name: density_ratio_z.gaussian.ratio_5.bin_10
  value: 1.4646345336204407
  stderr: 0.013230558965569818
- name: gamma_z.gaussian.ratio_5.bin_11
  value: 0.7950661134159311
  stderr: 0.0026929783876927576
- name: density_ratio_z.gaussian.ratio_5.bin_11
  value: 1.390644825574995
  stderr: 0.012137714541939114
- name: gamma_z.gaussian.ratio_5.bin_12
  value: 0.8131196375751979
  stderr: 0.0043663827685402005
- name: density_ratio_z.gaussian.ratio_5.bin_12
  value: 1.328278049432957
  stderr: 0.010853304413874217
- name: gamma_z.gaussian.ratio_5.bin_13
  value: 0.8348376127181618
  stderr: 0.0034555731150705668
- name: density_ratio_z.gaussian.ratio_5.bin_13
  value: 1.2370741955737035
  stderr: 0.009907770281831714
- name: gamma_z.gaussian.ratio_5.bin_14
  value: 0.8460803020606544
  stderr: 0.003059319217702034
- name: density_ratio_z.gaussian.ratio_5.bin_14
  value: 1.1748870819052253
  stderr: 0.009319956581873892
- name: gamma_z.gaussian.ratio_5.bin_15
  value: 0.8545735576932981
  stderr: 0.002270366891663492
- name: density_ratio_z.gaussian.ratio_5.bin_15
  value: 1.1166714819341552
  stderr: 0.008195903815716483
- name: gamma_z.gaussian.ratio_5.bin_16
  value: 0.8639909398147345
  stderr: 0.003035954013028597
- name: density_ratio_z.gaussian.ratio_5.bin_16
  value: 1.0540467598641523
  stderr: 0.007800107959575061
- name: gamma_z.gaussian.ratio_5.bin_17
  value: 0.8676097909931817
  stderr: 0.004715679702896976
- name: density_ratio_z.gaussian.ratio_5.bin_17
  value: 1.0023583063380812
  stderr: 0.010151315252547878
- name: gamma_z.gaussian.ratio_5.bin_18
  value: 0.8754736036196968
  stderr: 0.0036844855856547174
- name: density_ratio_z.gaussian.ratio_5.bin_18
  value: 0.9584773599394483
  stderr: 0.00764620102070095
- name: gamma_z.gaussian.ratio_5.bin_19
  value: 0.878931679719122
  stderr: 0.0023717535300568776
- name: density_ratio_z.gaussian.ratio_5.bin_19
  value: 0.9109976892977563
  stderr: 0.006348567380594704
- name: gamma_z.gaussian.ratio_5.bin_20
  value: 0.8839180924798317
  stderr: 0.0036800884365842377
- name: density_ratio_z.gaussian.ratio_5.bin_20
  value: 0.8732646370947407
  stderr: 0.005333047538794457
- name: gamma_z.gaussian.ratio_5.bin_21
  value: 0.8792882106625357
  stderr: 0.003867342480542524
- name: density_ratio_z.gaussian.ratio_5.bin_21
  value: 0.8339970150279914
  stderr: 0.0043513236467784605
- name: gamma_z.gaussian.ratio_5.bin_22
  value: 0.8792873812183929
  stderr: 0.0024162606784117416
- name: density_ratio_z.gaussian.ratio_5.bin_22
  value: 0.8031778290153279
  stderr: 0.0048983446116962984
- name: gamma_z.gaussian.ratio_5.bin_23
  value: 0.8796426925473155
  stderr: 0.00403223555289436
- name: density_ratio_z.gaussian.ratio_5.bin_23
  value: 0.7737860215930661
  stderr: 0.004832360327070392
- name: gamma_z.gaussian.ratio_5.bin_24
  value: 0.8820378280578606
  stderr: 0.003986189223143335
- name: density_ratio_z.gaussian.ratio_5.bin_24
  value: 0.7464974888250631
  stderr: 0.007028537551683643
- name: gamma_z.gaussian.ratio_5.bin_25
  value: 0.8709917701849826
  stderr: 0.003713062075553368
- name: density_ratio_z.gaussian.ratio_5.bin_25
  value: 0.7291770021290406
  stderr: 0.005173320535597094
- name: gamma_z.gaussian.ratio_5.bin_26
  value: 0.8640203193874358
  stderr: 0.0034493815409618145
- name: density_ratio_z.gaussian.ratio_5.bin_26
  value: 0.7055032847585142
  stderr: 0.004976828268749086
- name: gamma_z.gaussian.ratio_5.bin_27
  value: 0.8623341416525763
  stderr: 0.0037801908054191755
- name: density_ratio_z.gaussian.ratio_5.bin_27
  value: 0.6880777591956369
  stderr: 0.005280571220885619
- name: gamma_z.gaussian.ratio_5.bin_28
  value: 0.8615468656690323
  stderr: 0.0036610918956679274
- name: density_ratio_z.gaussian.ratio_5.bin_28
  value: 0.6749775717644597
  stderr: 0.005398431437954727
- name: gamma_z.gaussian.ratio_5.bin_29
  value: 0.8590137093824033
  stderr: 0.003259665717332061
- name: density_ratio_z.gaussian.ratio_5.bin_29
  value: 0.6637053123024201
  stderr: 0.004488330943220524
- name: gamma_z.gaussian.ratio_5.bin_30
  value: 0.8579912312243875
  stderr: 0.0031834168016349456
- name: density_ratio_z.gaussian.ratio_5.bin_30
  value: 0.6592030521406326
  stderr: 0.005112833999182085
- name: gamma_z.gaussian.ratio_5.bin_31
  value: 0.8537747318250584
  stderr: 0.003386297331419715
- name: density_ratio_z.gaussian.ratio_5.bin_31
  value: 0.6591636745998968
  stderr: 0.005155822260090595
- name: gamma_z.gaussian.ratio_5.bin_32
  value: 0.8543210698391214
  stderr: 0.002309002361546726
- name: density_ratio_z.gaussian.ratio_5.bin_32
  value: 0.6549836301972309
  stderr: 0.0050110264695938985
- name: gamma_z.gaussian.ratio_5.bin_33
  value: 0.8541949789167684
  stderr: 0.003155315261787484
- name: density_ratio_z.gaussian.ratio_5.bin_33
  value: 0.6632512996313655
  stderr: 0.005209627672142524
- name: gamma_z.gaussian.ratio_5.bin_34
  value: 0.8545748166174024
  stderr: 0.003821924879352892
- name: density_ratio_z.gaussian.ratio_5.bin_34
  value: 0.6725538559609333
  stderr: 0.005366987382109706
- name: gamma_z.gaussian.ratio_5.bin_35
  value: 0.8577723892723381
  stderr: 0.003749966313141143
- name: density_ratio_z.gaussian.ratio_5.bin_35
  value: 0.687315126798874
  stderr: 0.005434425478796677
- name: gamma_z.gaussian.ratio_5.bin_36
  value: 0.8628310549799568
  stderr: 0.003734720253022137
- name: density_ratio_z.gaussian.ratio_5.bin_36
  value: 0.7005376906358564
  stderr: 0.00443392111968574
- name: gamma_z.gaussian.ratio_5.bin_37
  value: 0.872853121871115
  stderr: 0.004005581537852674
- name: density_ratio_z.gaussian.ratio_5.bin_37
  value: 0.7103547890093536
  stderr: 0.004138554757636775
- name: gamma_z.gaussian.ratio_5.bin_38
  value: 0.8726832879317914
  stderr: 0.004372503249234218
- name: density_ratio_z.gaussian.ratio_5.bin_38
  value: 0.7339418509357204
  stderr: 0.005169658688488751
- name: gamma_z.gaussian.ratio_5.bin_39
  value: 0.8771312241294318
  stderr: 0.0030294976577117465
- name: density_ratio_z.gaussian.ratio_5.bin_39
  value: 0.7538327872360523
  stderr: 0.0044130029601009875
- name: gamma_z.gaussian.ratio_5.bin_40
  value: 0.8773175413949786
  stderr: 0.0019021389968112389
- name: density_ratio_z.gaussian.ratio_5.bin_40
  value: 0.7869452050891254
  stderr: 0.00490424153130092
- name: gamma_z.gaussian.ratio_5.bin_41
  value: 0.8817508412592853
  stderr: 0.002848772249127005
- name: density_ratio_z.gaussian.ratio_5.bin_41
  value: 0.8174327872355823
  stderr: 0.005695878054500532
- name: gamma_z.gaussian.ratio_5.bin_42
  value: 0.8887924126765004
  stderr: 0.003498082853587396
- name: density_ratio_z.gaussian.ratio_5.bin_42
  value: 0.8444807862723666
  stderr: 0.004931795009326936
- name: gamma_z.gaussian.ratio_5.bin_43
  value: 0.8864324439965893
  stderr: 0.0038549479884768477
- name: density_ratio_z.gaussian.ratio_5.bin_43
  value: 0.879714256653545
  stderr: 0.006839978071541154
- name: gamma_z.gaussian.ratio_5.bin_44
  value: 0.8871367816273781
  stderr: 0.0032190929183450586
- name: density_ratio_z.gaussian.ratio_5.bin_44
  value: 0.916290280849845
  stderr: 0.00882161161177503
- name: gamma_z.gaussian.ratio_5.bin_45
  value: 0.8814101955519937
  stderr: 0.00467696570648531
- name: density_ratio_z.gaussian.ratio_5.bin_45
  value: 0.9642049886740306
  stderr: 0.011239607123986792
- name: gamma_z.gaussian.ratio_5.bin_46
  value: 0.8790990728372098
  stderr: 0.0038235747692869477
- name: density_ratio_z.gaussian.ratio_5.bin_46
  value: 1.004170450912933
  stderr: 0.011325869786718406
- name: gamma_z.gaussian.ratio_5.bin_47
  value: 0.8636560803968174
  stderr: 0.004849907011497584
- name: density_ratio_z.gaussian.ratio_5.bin_47
  value: 1.0676727192124864
  stderr: 0.012536180413658731
- name: gamma_z.gaussian.ratio_5.bin_48
  value: 0.8557592930762811
  stderr: 0.005610439245807341
- name: density_ratio_z.gaussian.ratio_5.bin_48
  value: 1.1234843482496268
  stderr: 0.014202416154168064
- name: gamma_z.gaussian.ratio_5.bin_49
  value: 0.8453831231936538
  stderr: 0.00488203747411623
- name: density_ratio_z.gaussian.ratio_5.bin_49
  value: 1.1854802038378809
  stderr: 0.015112745748829357
- name: gamma_z.gaussian.ratio_5.bin_50
  value: 0.8285591717014457
  stderr: 0.0037062611821706577
- name: density_ratio_z.gaussian.ratio_5.bin_50
  value: 1.2554850227967977
  stderr: 0.015305022877995032
- name: gamma_z.gaussian.ratio_5.bin_51
  value: 0.8147009426771091
  stderr: 0.003300455762331692
- name: density_ratio_z.gaussian.ratio_5.bin_51
  value: 1.3198076819713096
  stderr: 0.014597107336495708
- name: gamma_z.gaussian.ratio_5.bin_52
  value: 0.792978070651859
  stderr: 0.004911730369557143
- name: density_ratio_z.gaussian.ratio_5.bin_52
  value: 1.3939690039550878
  stderr: 0.013504695960904419
- name: gamma_z.gaussian.ratio_5.bin_53
  value: 0.7715347423148735
  stderr: 0.003724060869776243
- name: density_ratio_z.gaussian.ratio_5.bin_53
  value: 1.4770500835121037
  stderr: 0.01876780068442282
- name: gamma_z.gaussian.ratio_5.bin_54
  value: 0.7541008696566353
  stderr: 0.0032294850677625254
- name: density_ratio_z.gaussian.ratio_5.bin_54
  value: 1.5482701151205638
  stderr: 0.01945518128349584
- name: gamma_z.gaussian.ratio_5.bin_55
  value: 0.731655782446698
  stderr: 0.0037847272443454916
- name: density_ratio_z.gaussian.ratio_5.bin_55
  value: 1.638761906561772
  stderr: 0.023998740067009482
- name: gamma_z.gaussian.ratio_5.bin_56
  value: 0.7045993137665428
  stderr: 0.00418915282363834
- name: density_ratio_z.gaussian.ratio_5.bin_56
  value: 1.742546861072355
  stderr: 0.023852106653089778
- name: gamma_z.gaussian.ratio_5.bin_57
  value: 0.6653904999262038
  stderr: 0.003365328860724725
- name: density_ratio_z.gaussian.ratio_5.bin_57
  value: 1.87742199754684
  stderr: 0.026245702661376758
- name: gamma_z.gaussian.ratio_5.bin_58
  value: 0.6317785424224316
  stderr: 0.002924714555350571
- name: density_ratio_z.gaussian.ratio_5.bin_58
  value: 2.028009003060439
  stderr: 0.029607098441769373
- name: gamma_z.gaussian.ratio_5.bin_59
  value: 0.5930056799844184
  stderr: 0.0030023715098874628
- name: density_ratio_z.gaussian.ratio_5.bin_59
  value: 2.1723845998330176
  stderr: 0.031354981375172376
- name: gamma_z.gaussian.ratio_5.bin_60
  value: 0.5519166936341776
  stderr: 0.003224312081540677
- name: density_ratio_z.gaussian.ratio_5.bin_60
  value: 2.35258648434411
  stderr: 0.03456513060652151
- name: gamma_z.gaussian.ratio_5.bin_61
  value: 0.49608734961882955
  stderr: 0.003477988729433441
- name: density_ratio_z.gaussian.ratio_5.bin_61
  value: 2.6278415665232306
  stderr: 0.05409910800443655
- name: gamma_z.gaussian.ratio_5.bin_62
  value: 0.4133524245397463
  stderr: 0.0025142322547105174
- name: density_ratio_z.gaussian.ratio_5.bin_62
  value: 3.10186231326301
  stderr: 0.05525850619329412
- name: gamma_z.gaussian.ratio_5.bin_63
  value: 0.32487521631511806
  stderr: 0.0024828438784604947
- name: density_ratio_z.gaussian.ratio_5.bin_63
  value: 3.8178041247157193
  stderr: 0.06471143161976231
- name: gamma_z.gaussian.ratio_25.bin_0
  value: 0.12147447799908874
  stderr: 0.0007922564501152862
- name: density_ratio_z.gaussian.ratio_25.bin_0
  value: 5.650350578850063
  stderr: 0.0513518920175307
- name: gamma_z.gaussian.ratio_25.bin_1
  value: 0.21531362992898068
  stderr: 0.001034277919683443
- name: density_ratio_z.gaussian.ratio_25.bin_1
  value: 3.396457212019855
  stderr: 0.02339904290069624
- name: gamma_z.gaussian.ratio_25.bin_2
  value: 0.31011272439410276
  stderr: 0.001959572327600891
- name: density_ratio_z.gaussian.ratio_25.bin_2
  value: 2.5241218667499057
  stderr: 0.022165052999841877
- name: gamma_z.gaussian.ratio_25.bin_3
  value: 0.378968521996587
  stderr: 0.0020335286339224256
- name: density_ratio_z.gaussian.ratio_25.bin_3
  value: 2.1539888516885437
  stderr: 0.017701670377627998
- name: gamma_z.gaussian.ratio_25.bin_4
  value: 0.436221066009132
  stderr: 0.0029449548597434757
- name: density_ratio_z.gaussian.ratio_25.bin_4
  value: 1.9186258719180862
  stderr: 0.019921605604777116
- name: gamma_z.gaussian.ratio_25.bin_5
  value: 0.4846139809995303
  stderr: 0.002517307020825107
- name: density_ratio_z.gaussian.ratio_25.bin_5
  value: 1.7455585321865803
  stderr: 0.012773691623360848
- name: gamma_z.gaussian.ratio_25.bin_6
  value: 0.5296903622044951
  stderr: 0.002766798339035288
- name: density_ratio_z.gaussian.ratio_25.bin_6
  value: 1.6110078405473554
  stderr: 0.015946539183174714
- name: gamma_z.gaussian.ratio_25.bin_7
  value: 0.5696377508959007
  stderr: 0.002130234869836853
- name: density_ratio_z.gaussian.ratio_25.bin_7
  value: 1.4956525098161706
  stderr: 0.013505442968857447
- name: gamma_z.gaussian.ratio_25.bin_8
  value: 0.6063705359785918
  stderr: 0.0024410871198151706
- name: density_ratio_z.gaussian.ratio_25.bin_8
  value: 1.3958232816377862
  stderr: 0.010500564049336605
- name: gamma_z.gaussian.ratio_25.bin_9
  value: 0.6409310891452301
  stderr: 0.0025605439340975005
- name: density_ratio_z.gaussian.ratio_25.bin_9
  value: 1.3138708116887534
  stderr: 0.01035225036895254
- name: gamma_z.gaussian.ratio_25.bin_10
  value: 0.662206441502404
  stderr: 0.0034143769489876977
- name: density_ratio_z.gaussian.ratio_25.bin_10
  value: 1.2495117004888487
  stderr: 0.011494136144227647
- name: gamma_z.gaussian.ratio_25.bin_11
  value: 0.6921540481253375
  stderr: 0.0024794758835895506
- name: density_ratio_z.gaussian.ratio_25.bin_11
  value: 1.1848218405755833
  stderr: 0.011689227182002585
- name: gamma_z.gaussian.ratio_25.bin_12
  value: 0.714981370664179
  stderr: 0.0026772524482075273
- name: density_ratio_z.gaussian.ratio_25.bin_12
  value: 1.1177661599339903
  stderr: 0.009794764739327043
- name: gamma_z.gaussian.ratio_25.bin_13
  value: 0.7344708493354766
  stderr: 0.003056152046866913
- name: density_ratio_z.gaussian.ratio_25.bin_13
  value: 1.0703241721588836
  stderr: 0.008331460931413027
- name: gamma_z.gaussian.ratio_25.bin_14
  value: 0.7534842546180027
  stderr: 0.003095973876712685
- name: density_ratio_z.gaussian.ratio_25.bin_14
  value: 1.0233464472704845
  stderr: 0.006627464530762215
- name: gamma_z.gaussian.ratio_25.bin_15
  value: 0.7727037318922976
  stderr: 0.004400924052725638
- name: density_ratio_z.gaussian.ratio_25.bin_15
  value: 0.974759831558213
  stderr: 0.007877672567931598
- name: gamma_z.gaussian.ratio_25.bin_16
  value: 0.7827416507866264
  stderr: 0.004451140781070702
- name: density_ratio_z.gaussian.ratio_25.bin_16
  value: 0.9378787612647335
  stderr: 0.006728052093586529
- name: gamma_z.gaussian.ratio_25.bin_17
  value: 0.7932445304544082
  stderr: 0.004438904116483049
- name: density_ratio_z.gaussian.ratio_25.bin_17
  value: 0.9006005986164071
  stderr: 0.00577400642802256
- name: gamma_z.gaussian.ratio_25.bin_18
  value: 0.806563890230775
  stderr: 0.004898332026423753
- name: density_ratio_z.gaussian.ratio_25.bin_18
  value: 0.8575966614790693
  stderr: 0.005339739752680313
- name: gamma_z.gaussian.ratio_25.bin_19
  value: 0.8115670476263874
  stderr: 0.003826594671935292
- name: density_ratio_z.gaussian.ratio_25.bin_19
  value: 0.8229317947323987
  stderr: 0.005863257502034082
- name: gamma_z.gaussian.ratio_25.bin_20
  value: 0.8120509757197998
  stderr: 0.0033537452295177225
- name: density_ratio_z.gaussian.ratio_25.bin_20
  value: 0.8008661105651417
  stderr: 0.005765735002459879
- name: gamma_z.gaussian.ratio_25.bin_21
  value: 0.8180322825560655
  stderr: 0.0033273905578457166
- name: density_ratio_z.gaussian.ratio_25.bin_21
  value: 0.7737964690917594
  stderr: 0.004639558006019089
- name: gamma_z.gaussian.ratio_25.bin_22
  value: 0.8217444819498125
  stderr: 0.003941086358214994
- name: density_ratio_z.gaussian.ratio_25.bin_22
  value: 0.7491699882802846
  stderr: 0.005081841953281511
- name: gamma_z.gaussian.ratio_25.bin_23
  value: 0.8222836824757527
  stderr: 0.003478985734423381
- name: density_ratio_z.gaussian.ratio_25.bin_23
  value: 0.7296917495060457
  stderr: 0.0055718321122481835
- name: gamma_z.gaussian.ratio_25.bin_24
  value: 0.8257957388797753
  stderr: 0.0021574845978562314
- name: density_ratio_z.gaussian.ratio_25.bin_24
  value: 0.7153525008142999
  stderr: 0.005866208346593272
- name: gamma_z.gaussian.ratio_25.bin_25
  value: 0.8269215194804868
  stderr: 0.002763000552676656
- name: density_ratio_z.gaussian.ratio_25.bin_25
  value: 0.6974673988774619
  stderr: 0.005251873996226219
- name: gamma_z.gaussian.ratio_25.bin_26
  value: 0.8251345781930031
  stderr: 0.003237421761429913
- name: density_ratio_z.gaussian.ratio_25.bin_26
  value: 0.6855453054143094
  stderr: 0.005181314755080522
- name: gamma_z.gaussian.ratio_25.bin_27
  value: 0.8239672382989567
  stderr: 0.0035452517788874534
- name: density_ratio_z.gaussian.ratio_25.bin_27
  value: 0.6758124850715089
  stderr: 0.0047842036970678365
- name: gamma_z.gaussian.ratio_25.bin_28
  value: 0.8265508430305593
  stderr: 0.003385604152851169
- name: density_ratio_z.gaussian.ratio_25.bin_28
  value: 0.6749110367500419
  stderr: 0.005012109839360628
- name: gamma_z.gaussian.ratio_25.bin_29
  value: 0.8279149446573286
  stderr: 0.004144290446863487
- name: density_ratio_z.gaussian.ratio_25.bin_29
  value: 0.6693034972368594
  stderr: 0.004433643242517792
- name: gamma_z.gaussian.ratio_25.bin_30
  value: 0.825746403661053
  stderr: 0.0030602797786277868
- name: density_ratio_z.gaussian.ratio_25.bin_30
  value: 0.6610132191363123
  stderr: 0.003291477289512603
- name: gamma_z.gaussian.ratio_25.bin_31
  value: 0.8231008701972916
  stderr: 0.003475783650299932
- name: density_ratio_z.gaussian.ratio_25.bin_31
  value: 0.6573233071884877
  stderr: 0.0031418390603541093
- name: gamma_z.gaussian.ratio_25.bin_32
  value: 0.8187107061042481
  stderr: 0.002973045483795559
- name: density_ratio_z.gaussian.ratio_25.bin_32
  value: 0.6595909749653234
  stderr: 0.003917186871571953
- name: gamma_z.gaussian.ratio_25.bin_33
  value: 0.8219946773831923
  stderr: 0.0027896210413391807
- name: density_ratio_z.gaussian.ratio_25.bin_33
  value: 0.6591778019996312
  stderr: 0.002811569300786415
- name: gamma_z.gaussian.ratio_25.bin_34
  value: 0.8260456458961863
  stderr: 0.004237221740490592
- name: density_ratio_z.gaussian.ratio_25.bin_34
  value: 0.6640153912752212
  stderr: 0.0031595863550639355
- name: gamma_z.gaussian.ratio_25.bin_35
  value: 0.8303818262289877
  stderr: 0.004630290414138038
- name: density_ratio_z.gaussian.ratio_25.bin_35
  value: 0.6678821788825874
  stderr: 0.0036091554444723714
- name: gamma_z.gaussian.ratio_25.bin_36
  value: 0.8294318867923488
  stderr: 0.00425794556587784
- name: density_ratio_z.gaussian.ratio_25.bin_36
  value: 0.6774993464452841
  stderr: 0.0037556320344550665
- name: gamma_z.gaussian.ratio_25.bin_37
  value: 0.8300618821066014
  stderr: 0.004217862963337421
- name: density_ratio_z.gaussian.ratio_25.bin_37
  value: 0.6895257521722352
  stderr: 0.0043696108781924835
- name: gamma_z.gaussian.ratio_25.bin_38
  value: 0.8278676335329261
  stderr: 0.0040505686302444955
- name: density_ratio_z.gaussian.ratio_25.bin_38
  value: 0.7019695799291614
  stderr: 0.003780819689900337
- name: gamma_z.gaussian.ratio_25.bin_39
  value: 0.8269812552752815
  stderr: 0.003312114901413505
- name: density_ratio_z.gaussian.ratio_25.bin_39
  value: 0.7169066096817197
  stderr: 0.004224642684254112
- name: gamma_z.gaussian.ratio_25.bin_40
  value: 0.8237686969789776
  stderr: 0.0034255002154759432
- name: density_ratio_z.gaussian.ratio_25.bin_40
  value: 0.738098687651146
  stderr: 0.004122670903406293
- name: gamma_z.gaussian.ratio_25.bin_41
  value: 0.8238742840103992
  stderr: 0.003283059718774316
- name: density_ratio_z.gaussian.ratio_25.bin_41
  value: 0.7620151381833634
  stderr: 0.004471246244522724
- name: gamma_z.gaussian.ratio_25.bin_42
  value: 0.82008345661315
  stderr: 0.0029246710408609836
- name: density_ratio_z.gaussian.ratio_25.bin_42
  value: 0.7878732383155626
  stderr: 0.005513323673237942
- name: gamma_z.gaussian.ratio_25.bin_43
  value: 0.8176982662735366
  stderr: 0.00280679613706743
- name: density_ratio_z.gaussian.ratio_25.bin_43
  value: 0.817071613626119
  stderr: 0.005188132975356746
- name: gamma_z.gaussian.ratio_25.bin_44
  value: 0.8093753996479643
  stderr: 0.0029442359355506538
- name: density_ratio_z.gaussian.ratio_25.bin_44
  value: 0.8450663070218855
  stderr: 0.005378909547760171
- name: gamma_z.gaussian.ratio_25.bin_45
  value: 0.8015054353474315
  stderr: 0.0038005544614824146
- name: density_ratio_z.gaussian.ratio_25.bin_45
  value: 0.8713871650410404
  stderr: 0.006578668867929908
- name: gamma_z.gaussian.ratio_25.bin_46
  value: 0.7958984446470954
  stderr: 0.005230260687870018
- name: density_ratio_z.gaussian.ratio_25.bin_46
  value: 0.9030266531928401
  stderr: 0.0074854750015171286
- name: gamma_z.gaussian.ratio_25.bin_47
  value: 0.7800638150475101
  stderr: 0.0030728577239848096
- name: density_ratio_z.gaussian.ratio_25.bin_47
  value: 0.9402138626738127
  stderr: 0.0063871471307906935
- name: gamma_z.gaussian.ratio_25.bin_48
  value: 0.7681347410747245
  stderr: 0.004352669318131751
- name: density_ratio_z.gaussian.ratio_25.bin_48
  value: 0.981541355739824
  stderr: 0.006000512333353587
- name: gamma_z.gaussian.ratio_25.bin_49
  value: 0.7563033203174085
  stderr: 0.0030540573876239314
- name: density_ratio_z.gaussian.ratio_25.bin_49
  value: 1.0255115224763554
  stderr: 0.006603617930906963
- name: gamma_z.gaussian.ratio_25.bin_50
  value: 0.7332797840026627
  stderr: 0.00261909377273888
- name: density_ratio_z.gaussian.ratio_25.bin_50
  value: 1.0770045675280915
  stderr: 0.007407047371003426
- name: gamma_z.gaussian.ratio_25.bin_51
  value: 0.715386064622871
  stderr: 0.0029670283566825923
- name: density_ratio_z.gaussian.ratio_25.bin_51
  value: 1.1348085252118851
  stderr: 0.008900817319432089
- name: gamma_z.gaussian.ratio_25.bin_52
  value: 0.6941751220343214
  stderr: 0.0036004556932787875
- name: density_ratio_z.gaussian.ratio_25.bin_52
  value: 1.199912388040196
  stderr: 0.009189854373531661
- name: gamma_z.gaussian.ratio_25.bin_53
  value: 0.6688594060923796
  stderr: 0.0033792261734633716
- name: density_ratio_z.gaussian.ratio_25.bin_53
  value: 1.2542410918776437
  stderr: 0.011456788583444724
- name: gamma_z.gaussian.ratio_25.bin_54
  value: 0.6365890731021879
  stderr: 0.0026571043712179487
- name: density_ratio_z.gaussian.ratio_25.bin_54
  value: 1.3385211970330049
  stderr: 0.00907687060250232
- name: gamma_z.gaussian.ratio_25.bin_55
  value: 0.6044940698326196
  stderr: 0.002501655211301606
- name: density_ratio_z.gaussian.ratio_25.bin_55
  value: 1.4251045450734496
  stderr: 0.008093445639827933
- name: gamma_z.gaussian.ratio_25.bin_56
  value: 0.5633842021886077
  stderr: 0.002650314223778265
- name: density_ratio_z.gaussian.ratio_25.bin_56
  value: 1.5388204560037493
  stderr: 0.01236621879203917
- name: gamma_z.gaussian.ratio_25.bin_57
  value: 0.5256331413043933
  stderr: 0.002211625721917512
- name: density_ratio_z.gaussian.ratio_25.bin_57
  value: 1.6436453842104095
  stderr: 0.014334183995398549
- name: gamma_z.gaussian.ratio_25.bin_58
  value: 0.4785910856522004
  stderr: 0.002704097124482664
- name: density_ratio_z.gaussian.ratio_25.bin_58
  value: 1.7776785096468313
  stderr: 0.01445280587626103
- name: gamma_z.gaussian.ratio_25.bin_59
  value: 0.43429617474218357
  stderr: 0.0020761507576529423
- name: density_ratio_z.gaussian.ratio_25.bin_59
  value: 1.937867013424723
  stderr: 0.02106500928841793
- name: gamma_z.gaussian.ratio_25.bin_60
  value: 0.3742757967457184
  stderr: 0.0019175453506593
- name: density_ratio_z.gaussian.ratio_25.bin_60
  value: 2.1802272394032363
  stderr: 0.02037901551094796
- name: gamma_z.gaussian.ratio_25.bin_61
  value: 0.31051692104872697
  stderr: 0.001554600628241105
- name: density_ratio_z.gaussian.ratio_25.bin_61
  value: 2.5349191761605265
  stderr: 0.02248948642224155
- name: gamma_z.gaussian.ratio_25.bin_62
  value: 0.21637225058824044
  stderr: 0.0017050827880119098
- name: density_ratio_z.gaussian.ratio_25.bin_62
  value: 3.4039790934689065
  stderr: 0.035871250211660086
- name: gamma_z.gaussian.ratio_25.bin_63
  value: 0.12291023745104189
  stderr: 0.00102536240540894
- name: density_ratio_z.gaussian.ratio_25.bin_63
  value: 5.605113558600803
  stderr: 0.07416577654227378
- name: bulk_gamma.maxwell.ratio_1
  value: 0.9291171371611585
  stderr: 0.001272548995361623
  headline: true
- name: centre_gamma.maxwell.ratio_1
  value: 0.8804581938100614
  stderr: 0.0019710111170131643
  headline: true
- name: pooled_central_gamma.maxwell.ratio_1
  value: 0.9803344202962274
  stderr: 0.0016428130222744888
- name: stationarity_z.bulk_gamma.maxwell.ratio_1
  value: -0.17604046524634775
  stderr: 1.0
- name: stationarity_z.centre_gamma.maxwell.ratio_1
  value: -0.01995273423956315
  stderr: 1.0
- name: stationarity_z.wall_gamma.maxwell.ratio_1
  value: 1.2139378777793304
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.maxwell.ratio_1
  value: 0.40441708167924434
  stderr: 1.0
- name: emission_energy_over_heating.a.maxwell.ratio_1
  value: 3.005821736579253
  stderr: 0.00666587334546955
- name: wall_power.a.maxwell.ratio_1
  value: 2.950622375830552
  stderr: 0.011272821791603384
- name: emission_energy_over_heating.b.maxwell.ratio_1
  value: 2.9808244456552715
  stderr: 0.009311663096985582
- name: wall_power.b.maxwell.ratio_1
  value: 0.5686739134224558
  stderr: 0.004634728075454137
- name: emission_energy_over_heating_exact.maxwell.ratio_1
  value: 3.0
  stderr: 0.0
- name: wall_gamma.maxwell.ratio_1
  value: 0.9782751623898944
  stderr: 0.005141060020577385
  headline: true
- name: bulk_dome.maxwell.ratio_1
  value: -0.057667965587913095
  stderr: 0.0015353894713162708
- name: wall_to_bulk_change.maxwell.ratio_1
  value: -0.04915802522873591
  stderr: 0.004834631746405373
- name: bulk_dome_over_wall_change.maxwell.ratio_1
  value: 1.1731139589025352
  stderr: 0.11403359585536009
- name: wall_nearer_heating_ratio_than_bulk.maxwell.ratio_1
  value: 0.04915802522873591
  stderr: 0.004834631746405373
- name: wall_density_ratio.maxwell.ratio_1
  value: 2.3763622234117823
  stderr: 0.017711551491990447
- name: centre_density_ratio.maxwell.ratio_1
  value: 0.6582934911200277
  stderr: 0.005702066596082208
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_1
  value: 0.008873873299854229
  stderr: 0.0018590156196264457
  headline: true
- name: bulk_gamma.maxwell.ratio_5
  value: 0.8749704692277063
  stderr: 0.0013955037084720757
  headline: true
- name: centre_gamma.maxwell.ratio_5
  value: 0.8575542725691843
  stderr: 0.003209208708679327
  headline: true
- name: pooled_central_gamma.maxwell.ratio_5
  value: 0.9078609983871022
  stderr: 0.0018130662052547512
- name: stationarity_z.bulk_gamma.maxwell.ratio_5
  value: 0.4646968289506339
  stderr: 1.0
- name: stationarity_z.centre_gamma.maxwell.ratio_5
  value: -0.7468547199681244
  stderr: 1.0
- name: stationarity_z.wall_gamma.maxwell.ratio_5
  value: -0.18638136151992776
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.maxwell.ratio_5
  value: -0.4676605672421385
  stderr: 1.0
- name: emission_energy_over_heating.a.maxwell.ratio_5
  value: 2.9983393793894826
  stderr: 0.003483827869580969
- name: wall_power.a.maxwell.ratio_5
  value: 2.6911501346641074
  stderr: 0.014638939140033724
- name: emission_energy_over_heating.b.maxwell.ratio_5
  value: 3.000599338075627
  stderr: 0.007307974360750222
- name: wall_power.b.maxwell.ratio_5
  value: 5.469387582043653
  stderr: 0.038227182774687875
- name: emission_energy_over_heating_exact.maxwell.ratio_5
  value: 3.0
  stderr: 0.0
- name: wall_gamma.maxwell.ratio_5
  value: 0.3832200774649354
  stderr: 0.0015955519772713877
  headline: true
- name: bulk_dome.maxwell.ratio_5
  value: -0.014159828724269463
  stderr: 0.0022497107269151134
- name: wall_to_bulk_change.maxwell.ratio_5
  value: 0.49175039176277086
  stderr: 0.0021452173683575086
- name: bulk_dome_over_wall_change.maxwell.ratio_5
  value: -0.028794748232962093
  stderr: 0.004587485199973477
- name: wall_nearer_heating_ratio_than_bulk.maxwell.ratio_5
  value: 0.4917503917627709
  stderr: 0.0021452173683574574
- name: wall_density_ratio.maxwell.ratio_5
  value: 3.805381748316845
  stderr: 0.04144995413292812
- name: centre_density_ratio.maxwell.ratio_5
  value: 0.6529207681492024
  stderr: 0.0028031173981944253
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_5
  value: 0.003976397298417922
  stderr: 0.0021445716712185864
  headline: true
- name: bulk_gamma.maxwell.ratio_25
  value: 0.8189159683222675
  stderr: 0.0015326056330011476
  headline: true
- name: centre_gamma.maxwell.ratio_25
  value: 0.8280233883359852
  stderr: 0.0021756388712597997
  headline: true
- name: pooled_central_gamma.maxwell.ratio_25
  value: 0.831337391192769
  stderr: 0.0016190390688593092
- name: stationarity_z.bulk_gamma.maxwell.ratio_25
  value: -1.2793714321629723
  stderr: 1.0
- name: stationarity_z.centre_gamma.maxwell.ratio_25
  value: -0.13747030900048543
  stderr: 1.0
- name: stationarity_z.wall_gamma.maxwell.ratio_25
  value: 1.649171335381547
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.maxwell.ratio_25
  value: 1.3637545622745424
  stderr: 1.0
- name: emission_energy_over_heating.a.maxwell.ratio_25
  value: 2.995447122160366
  stderr: 0.003821992574931537
- name: wall_power.a.maxwell.ratio_25
  value: -11.513102342559476
  stderr: 0.12116856228169476
- name: emission_energy_over_heating.b.maxwell.ratio_25
  value: 2.9960697560857676
  stderr: 0.008948353721797156
- name: wall_power.b.maxwell.ratio_25
  value: 71.71084090896932
  stderr: 0.5024308911008399
- name: emission_energy_over_heating_exact.maxwell.ratio_25
  value: 3.0
  stderr: 0.0
- name: wall_gamma.maxwell.ratio_25
  value: 0.1567535073194463
  stderr: 0.0006718598190535524
  headline: true
- name: bulk_dome.maxwell.ratio_25
  value: 0.02111987629386569
  stderr: 0.00191780367792024
- name: wall_to_bulk_change.maxwell.ratio_25
  value: 0.6621624610028213
  stderr: 0.0016218118322859395
- name: bulk_dome_over_wall_change.maxwell.ratio_25
  value: 0.03189530898788856
  stderr: 0.00287737795135476
- name: wall_nearer_heating_ratio_than_bulk.maxwell.ratio_25
  value: 0.6621624610028212
  stderr: 0.001621811832285882
- name: wall_density_ratio.maxwell.ratio_25
  value: 5.155986581868134
  stderr: 0.02975366730843824
- name: centre_density_ratio.maxwell.ratio_25
  value: 0.6570797496151085
  stderr: 0.0035274504904966213
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_25
  value: 0.001506468632145208
  stderr: 0.0023286618029634155
  headline: true
- name: bulk_gamma_spread.maxwell.ratio_5_minus_ratio_1
  value: -0.05414666793345224
  stderr: 0.0018886004198758381
- name: bulk_gamma_spread.maxwell.ratio_25_minus_ratio_5
  value: -0.05605450090543873
  stderr: 0.002072754357531583
- name: gamma_z.maxwell.ratio_1.bin_0
  value: 0.9740351127278046
  stderr: 0.006397769696868191
- name: density_ratio_z.maxwell.ratio_1.bin_0
  value: 2.3755154371448737
  stderr: 0.045835142190404916
- name: gamma_z.maxwell.ratio_1.bin_1
  value: 0.9807431084927299
  stderr: 0.009284546401232992
- name: density_ratio_z.maxwell.ratio_1.bin_1
  value: 2.336840544427108
  stderr: 0.0605541870884811
- name: gamma_z.maxwell.ratio_1.bin_2
  value: 0.981919710261687
  stderr: 0.0076715932672752835
- name: density_ratio_z.maxwell.ratio_1.bin_2
  value: 2.2681052326745528
  stderr: 0.057596798845951765
- name: gamma_z.maxwell.ratio_1.bin_3
  value: 0.98642538622342
  stderr: 0.006260829422181292
- name: density_ratio_z.maxwell.ratio_1.bin_3
  value: 2.1753237817625855
  stderr: 0.04918222084679274
- name: gamma_z.maxwell.ratio_1.bin_4
  value: 0.986612176054631
  stderr: 0.0059529715280201975
- name: density_ratio_z.maxwell.ratio_1.bin_4
  value: 2.0855339263912596
  stderr: 0.04220527435078164
- name: gamma_z.maxwell.ratio_1.bin_5
  value: 0.9864307172441339
  stderr: 0.0053139340746487735
- name: density_ratio_z.maxwell.ratio_1.bin_5
  value: 2.004993755142547
  stderr: 0.040506410993390654
- name: gamma_z.maxwell.ratio_1.bin_6
  value: 0.9821703620285653
  stderr: 0.0058521047512127096
- name: density_ratio_z.maxwell.ratio_1.bin_6
  value: 1.9252357946131688
  stderr: 0.03568201180141084
- name: gamma_z.maxwell.ratio_1.bin_7
  value: 0.989508444831122
  stderr: 0.004998796951202956
- name: density_ratio_z.maxwell.ratio_1.bin_7
  value: 1.8275208515795813
  stderr: 0.03515527938804183
- name: gamma_z.maxwell.ratio_1.bin_8
  value: 0.982116102739676
  stderr: 0.005749120544542734
- name: density_ratio_z.maxwell.ratio_1.bin_8
  value: 1.7601405041469524
  stderr: 0.03787155047101681
- name: gamma_z.maxwell.ratio_1.bin_9
  value: 0.9801232322099814
  stderr: 0.005620458202230501
- name: density_ratio_z.maxwell.ratio_1.bin_9
  value: 1.682653378922715
  stderr: 0.03304906209950028
- name: gamma_z.maxwell.ratio_1.bin_10
  value: 0.9796227314840668
  stderr: 0.004101615482141728
- name: density_ratio_z.maxwell.ratio_1.bin_10
  value: 1.6165036077916835
  stderr: 0.02733626987502934
- name: gamma_z.maxwell.ratio_1.bin_11
  value: 0.9781715412988526
  stderr: 0.004653474123536334
- name: density_ratio_z.maxwell.ratio_1.bin_11
  value: 1.5497668817371035
  stderr: 0.02623979073974249
- name: gamma_z.maxwell.ratio_1.bin_12
  value: 0.9778111195459279
  stderr: 0.0040959396467569855
- name: density_ratio_z.maxwell.ratio_1.bin_12
  value: 1.467747591225635
  stderr: 0.027484958385206027
- name: gamma_z.maxwell.ratio_1.bin_13
  value: 0.9791841322633054
  stderr: 0.004840370487352088
- name: density_ratio_z.maxwell.ratio_1.bin_13
  value: 1.3833183504226396
  stderr: 0.024361730191883507
- name: gamma_z.maxwell.ratio_1.bin_14
  value: 0.9741529964276104
  stderr: 0.004970638174336902
- name: density_ratio_z.maxwell.ratio_1.bin_14
  value: 1.3176743120859533
  stderr: 0.021438585476497296
- name: gamma_z.maxwell.ratio_1.bin_15
  value: 0.9855663720533483
  stderr: 0.004253187597494502
- name: density_ratio_z.maxwell.ratio_1.bin_15
  value: 1.228379058965086
  stderr: 0.021168771311998336
- name: gamma_z.maxwell.ratio_1.bin_16
  value: 0.9761120432217237
  stderr: 0.0050756905983938925
- name: density_ratio_z.maxwell.ratio_1.bin_16
  value: 1.1698634606088099
  stderr: 0.020173349676495495
- name: gamma_z.maxwell.ratio_1.bin_17
  value: 0.9694052523490867
  stderr: 0.0031293544294565693
- name: density_ratio_z.maxwell.ratio_1.bin_17
  value: 1.116979381881671
  stderr: 0.017447760114365725
- name: gamma_z.maxwell.ratio_1.bin_18
  value: 0.9642905167799338
  stderr: 0.004382266553191463
- name: density_ratio_z.maxwell.ratio_1.bin_18
  value: 1.0543066560452345
  stderr: 0.01622523175157257
- name: gamma_z.maxwell.ratio_1.bin_19
  value: 0.9659766799934663
  stderr: 0.003413975077047339
- name: density_ratio_z.maxwell.ratio_1.bin_19
  value: 0.9954877764822181
  stderr: 0.015463360767592471
- name: gamma_z.maxwell.ratio_1.bin_20
  value: 0.9591091258223442
  stderr: 0.003753867975111268
- name: density_ratio_z.maxwell.ratio_1.bin_20
  value: 0.9490531489039936
  stderr: 0.013988982683953028
- name: gamma_z.maxwell.ratio_1.bin_21
  value: 0.9472246313616047
  stderr: 0.004154063629732141
- name: density_ratio_z.maxwell.ratio_1.bin_21
  value: 0.9074930042809594
  stderr: 0.011893388454130866
- name: gamma_z.maxwell.ratio_1.bin_22
  value: 0.9433388974064949
  stderr: 0.002833008142987657
- name: density_ratio_z.maxwell.ratio_1.bin_22
  value: 0.8642828385311614
  stderr: 0.010615376478059275
- name: gamma_z.maxwell.ratio_1.bin_23
  value: 0.9328219033449102
  stderr: 0.0038668992098679494
- name: density_ratio_z.maxwell.ratio_1.bin_23
  value: 0.8280515668528272
  stderr: 0.010082197293302914
- name: gamma_z.maxwell.ratio_1.bin_24
  value: 0.9283825013584917
  stderr: 0.0034300667131779146
- name: density_ratio_z.maxwell.ratio_1.bin_24
  value: 0.7885594844694117
  stderr: 0.009171666275652784
- name: gamma_z.maxwell.ratio_1.bin_25
  value: 0.9234409086208285
  stderr: 0.002821637194600293
- name: density_ratio_z.maxwell.ratio_1.bin_25
  value: 0.7531967508222738
  stderr: 0.007812221305656119
- name: gamma_z.maxwell.ratio_1.bin_26
  value: 0.9091281914409477
  stderr: 0.00384613908048561
- name: density_ratio_z.maxwell.ratio_1.bin_26
  value: 0.7292498281558446
  stderr: 0.0070968963404170115
- name: gamma_z.maxwell.ratio_1.bin_27
  value: 0.8943093127973493
  stderr: 0.003615826669043789
- name: density_ratio_z.maxwell.ratio_1.bin_27
  value: 0.7104122068323754
  stderr: 0.005829200809031051
- name: gamma_z.maxwell.ratio_1.bin_28
  value: 0.8918750612173244
  stderr: 0.0036482822294424083
- name: density_ratio_z.maxwell.ratio_1.bin_28
  value: 0.6848538170067183
  stderr: 0.0060077055229389754
- name: gamma_z.maxwell.ratio_1.bin_29
  value: 0.8834957868355526
  stderr: 0.002595189050152572
- name: density_ratio_z.maxwell.ratio_1.bin_29
  value: 0.6721718356370564
  stderr: 0.004389712455891589
- name: gamma_z.maxwell.ratio_1.bin_30
  value: 0.8815875947275619
  stderr: 0.0025407531333779152
- name: density_ratio_z.maxwell.ratio_1.bin_30
  value: 0.664747048215459
  stderr: 0.005189315549359481
- name: gamma_z.maxwell.ratio_1.bin_31
  value: 0.8816606525226757
  stderr: 0.002880748496576226
- name: density_ratio_z.maxwell.ratio_1.bin_31
  value: 0.6569047924998312
  stderr: 0.006251460731649153
- name: gamma_z.maxwell.ratio_1.bin_32
  value: 0.8780285518771552
  stderr: 0.0024807063375478855
- name: density_ratio_z.maxwell.ratio_1.bin_32
  value: 0.6596846362627328
  stderr: 0.005599390459765078
- name: gamma_z.maxwell.ratio_1.bin_33
  value: 0.8805559761128531
  stderr: 0.002433969814809789
- name: density_ratio_z.maxwell.ratio_1.bin_33
  value: 0.6634304242410556
  stderr: 0.00466655363673731
- name: gamma_z.maxwell.ratio_1.bin_34
  value: 0.8893267653767778
  stderr: 0.003149913261516867
- name: density_ratio_z.maxwell.ratio_1.bin_34
  value: 0.672426063307153
  stderr: 0.00479429752240567
- name: gamma_z.maxwell.ratio_1.bin_35
  value: 0.8947356390444305
  stderr: 0.0030769545180147867
- name: density_ratio_z.maxwell.ratio_1.bin_35
  value: 0.6838697030158938
  stderr: 0.005884835176272532
- name: gamma_z.maxwell.ratio_1.bin_36
  value: 0.9018159999042652
  stderr: 0.0035910411888770855
- name: density_ratio_z.maxwell.ratio_1.bin_36
  value: 0.7036149818827239
  stderr: 0.00560263699341908
- name: gamma_z.maxwell.ratio_1.bin_37
  value: 0.912367790249228
  stderr: 0.004856222420417542
- name: density_ratio_z.maxwell.ratio_1.bin_37
  value: 0.7309296243438735
  stderr: 0.006538686034289847
- name: gamma_z.maxwell.ratio_1.bin_38
  value: 0.9232256765829162
  stderr: 0.003943837425844893
- name: density_ratio_z.maxwell.ratio_1.bin_38
  value: 0.7606337560978689
  stderr: 0.0064858769468418755
- name: gamma_z.maxwell.ratio_1.bin_39
  value: 0.9305940612068734
  stderr: 0.005383796048497354
- name: density_ratio_z.maxwell.ratio_1.bin_39
  value: 0.794970807574947
  stderr: 0.007570107132314211
- name: gamma_z.maxwell.ratio_1.bin_40
  value: 0.9356994214991128
  stderr: 0.0024867706343864593
- name: density_ratio_z.maxwell.ratio_1.bin_40
  value: 0.8360416340428565
  stderr: 0.009855911128891691
- name: gamma_z.maxwell.ratio_1.bin_41
  value: 0.9383698101589873
  stderr: 0.003847454379653409
- name: density_ratio_z.maxwell.ratio_1.bin_41
  value: 0.8774521347779278
  stderr: 0.01299738028699551
- name: gamma_z.maxwell.ratio_1.bin_42
  value: 0.9521012836715043
  stderr: 0.0029997640722988893
- name: density_ratio_z.maxwell.ratio_1.bin_42
  value: 0.9186382372100119
  stderr: 0.012274357098305311
- name: gamma_z.maxwell.ratio_1.bin_43
  value: 0.9601173116135076
  stderr: 0.0038498623770636094
- name: density_ratio_z.maxwell.ratio_1.bin_43
  value: 0.9590420996295361
  stderr: 0.014132855272194031
- name: gamma_z.maxwell.ratio_1.bin_44
  value: 0.972914520534967
  stderr: 0.003516412361981212
- name: density_ratio_z.maxwell.ratio_1.bin_44
  value: 1.0022168933700941
  stderr: 0.017130166262989327
- name: gamma_z.maxwell.ratio_1.bin_45
  value: 0.9714985044387898
  stderr: 0.0037361636371863937
- name: density_ratio_z.maxwell.ratio_1.bin_45
  value: 1.0572966444732257
  stderr: 0.015980968532688853
- name: gamma_z.maxwell.ratio_1.bin_46
  value: 0.9687566193520332
  stderr: 0.0033207606066249645
- name: density_ratio_z.maxwell.ratio_1.bin_46
  value: 1.124434219485608
  stderr: 0.019205294135019924
- name: gamma_z.maxwell.ratio_1.bin_47
  value: 0.9694813977333738
  stderr: 0.0032515510937347167
- name: density_ratio_z.maxwell.ratio_1.bin_47
  value: 1.1839694807043954
  stderr: 0.01861298559460785
- name: gamma_z.maxwell.ratio_1.bin_48
  value: 0.9740346884698192
  stderr: 0.00373377053905636
- name: density_ratio_z.maxwell.ratio_1.bin_48
  value: 1.2613165076927864
  stderr: 0.017256657799549647
- name: gamma_z.maxwell.ratio_1.bin_49
  value: 0.9755906099885036
  stderr: 0.004449075144209058
- name: density_ratio_z.maxwell.ratio_1.bin_49
  value: 1.317889128034244
  stderr: 0.020540034737003086
- name: gamma_z.maxwell.ratio_1.bin_50
  value: 0.9770856116286253
  stderr: 0.005200070215204076
- name: density_ratio_z.maxwell.ratio_1.bin_50
  value: 1.39664130940509
  stderr: 0.024382135854936406
- name: gamma_z.maxwell.ratio_1.bin_51
  value: 0.980841723877636
  stderr: 0.005661550329764413
- name: density_ratio_z.maxwell.ratio_1.bin_51
  value: 1.472355810421683
  stderr: 0.025620453818578606
- name: gamma_z.maxwell.ratio_1.bin_52
  value: 0.9854961393773586
  stderr: 0.00505119997317677
- name: density_ratio_z.maxwell.ratio_1.bin_52
  value: 1.5543997214949705
  stderr: 0.026621042189491947
- name: gamma_z.maxwell.ratio_1.bin_53
  value: 0.9849259534840775
  stderr: 0.005018074050000173
- name: density_ratio_z.maxwell.ratio_1.bin_53
  value: 1.628550187750145
  stderr: 0.022753101882418067
- name: gamma_z.maxwell.ratio_1.bin_54
  value: 0.9848768859357312
  stderr: 0.004349992800021558
- name: density_ratio_z.maxwell.ratio_1.bin_54
  value: 1.7110742984409066
  stderr: 0.02879103943415183
- name: gamma_z.maxwell.ratio_1.bin_55
  value: 0.9819829387406488
  stderr: 0.004720697759497963
- name: density_ratio_z.maxwell.ratio_1.bin_55
  value: 1.7917992136664238
  stderr: 0.03190361964717036
- name: gamma_z.maxwell.ratio_1.bin_56
  value: 0.9847866248365719
  stderr: 0.005581487671045873
- name: density_ratio_z.maxwell.ratio_1.bin_56
  value: 1.868416409028276
  stderr: 0.032383007916966654
- name: gamma_z.maxwell.ratio_1.bin_57
  value: 0.9807651017689674
  stderr: 0.004610709427528847
- name: density_ratio_z.maxwell.ratio_1.bin_57
  value: 1.9546607517862045
  stderr: 0.03388854264513901
- name: gamma_z.maxwell.ratio_1.bin_58
  value: 0.980840304339835
  stderr: 0.005791903919229608
- name: density_ratio_z.maxwell.ratio_1.bin_58
  value: 2.028757668525782
  stderr: 0.03800394724227795
- name: gamma_z.maxwell.ratio_1.bin_59
  value: 0.9810034687466255
  stderr: 0.005264642908933541
- name: density_ratio_z.maxwell.ratio_1.bin_59
  value: 2.1025102233918296
  stderr: 0.043465453428491146
- name: gamma_z.maxwell.ratio_1.bin_60
  value: 0.9870982757946793
  stderr: 0.00589890227188615
- name: density_ratio_z.maxwell.ratio_1.bin_60
  value: 2.1650949230251992
  stderr: 0.04233218276591952
- name: gamma_z.maxwell.ratio_1.bin_61
  value: 0.9894507163030252
  stderr: 0.005730885369882263
- name: density_ratio_z.maxwell.ratio_1.bin_61
  value: 2.2568549600354837
  stderr: 0.042134227289106554
- name: gamma_z.maxwell.ratio_1.bin_62
  value: 0.9957185123220432
  stderr: 0.007224283494476793
- name: density_ratio_z.maxwell.ratio_1.bin_62
  value: 2.3168336385294372
  stderr: 0.036220911854588665
- name: gamma_z.maxwell.ratio_1.bin_63
  value: 0.9823152828525634
  stderr: 0.006514910888610851
- name: density_ratio_z.maxwell.ratio_1.bin_63
  value: 2.3772102505092296
  stderr: 0.04414871931088395
- name: gamma_z.maxwell.ratio_5.bin_0
  value: 0.3837359042969964
  stderr: 0.0022393755975282795
- name: density_ratio_z.maxwell.ratio_5.bin_0
  value: 3.86283864932908
  stderr: 0.07574528222291348
- name: gamma_z.maxwell.ratio_5.bin_1
  value: 0.42936936184520247
  stderr: 0.0034489879430699504
- name: density_ratio_z.maxwell.ratio_5.bin_1
  value: 3.4008445297225482
  stderr: 0.06241702148393825
- name: gamma_z.maxwell.ratio_5.bin_2
  value: 0.49581038117305404
  stderr: 0.0038646832242669707
- name: density_ratio_z.maxwell.ratio_5.bin_2
  value: 2.914597049178421
  stderr: 0.048545720955568555
- name: gamma_z.maxwell.ratio_5.bin_3
  value: 0.5501181654646815
  stderr: 0.0031820661468675362
- name: density_ratio_z.maxwell.ratio_5.bin_3
  value: 2.6106541723670733
  stderr: 0.04060827143742691
- name: gamma_z.maxwell.ratio_5.bin_4
  value: 0.5900122499354576
  stderr: 0.003646626786060505
- name: density_ratio_z.maxwell.ratio_5.bin_4
  value: 2.4007896740328762
  stderr: 0.03365623525388983
- name: gamma_z.maxwell.ratio_5.bin_5
  value: 0.6258996682208409
  stderr: 0.0036056358765153
- name: density_ratio_z.maxwell.ratio_5.bin_5
  value: 2.210569446928003
  stderr: 0.03259268010996266
- name: gamma_z.maxwell.ratio_5.bin_6
  value: 0.6649924880613921
  stderr: 0.0038004993359580038
- name: density_ratio_z.maxwell.ratio_5.bin_6
  value: 2.0497175163504013
  stderr: 0.029242442142937208
- name: gamma_z.maxwell.ratio_5.bin_7
  value: 0.6931872654099157
  stderr: 0.0028028349286430545
- name: density_ratio_z.maxwell.ratio_5.bin_7
  value: 1.9114009569521417
  stderr: 0.024422499697169503
- name: gamma_z.maxwell.ratio_5.bin_8
  value: 0.7289109361795083
  stderr: 0.003470201925251101
- name: density_ratio_z.maxwell.ratio_5.bin_8
  value: 1.7749916460718924
  stderr: 0.01929888479225329
- name: gamma_z.maxwell.ratio_5.bin_9
  value: 0.7567572446800535
  stderr: 0.004556912113746906
- name: density_ratio_z.maxwell.ratio_5.bin_9
  value: 1.6583095207388594
  stderr: 0.019941077620458856
- name: gamma_z.maxwell.ratio_5.bin_10
  value: 0.7737809226117884
  stderr: 0.004063524934868132
- name: density_ratio_z.maxwell.ratio_5.bin_10
  value: 1.570927616814281
  stderr: 0.01904902344895187
- name: gamma_z.maxwell.ratio_5.bin_11
  value: 0.7919397482005087
  stderr: 0.003413337845753411
- name: density_ratio_z.maxwell.ratio_5.bin_11
  value: 1.4628807530953625
  stderr: 0.015237617424040431
- name: gamma_z.maxwell.ratio_5.bin_12
  value: 0.809430657574555
  stderr: 0.005054573344983296
- name: density_ratio_z.maxwell.ratio_5.bin_12
  value: 1.3760113060066659
  stderr: 0.013400413568316534
- name: gamma_z.maxwell.ratio_5.bin_13
  value: 0.8252149358376689
  stderr: 0.004474475764641358
- name: density_ratio_z.maxwell.ratio_5.bin_13
  value: 1.3036889133371725
  stderr: 0.01398686232091157
- name: gamma_z.maxwell.ratio_5.bin_14
  value: 0.8389979876576796
  stderr: 0.004194744251031512
- name: density_ratio_z.maxwell.ratio_5.bin_14
  value: 1.2358850818227014
  stderr: 0.011666610927088702
- name: gamma_z.maxwell.ratio_5.bin_15
  value: 0.8580939310361759
  stderr: 0.0052107133378792095
- name: density_ratio_z.maxwell.ratio_5.bin_15
  value: 1.163264355533654
  stderr: 0.01057027278188136
- name: gamma_z.maxwell.ratio_5.bin_16
  value: 0.8630270912069182
  stderr: 0.004626900259062235
- name: density_ratio_z.maxwell.ratio_5.bin_16
  value: 1.1059567805740347
  stderr: 0.010984165687377041
- name: gamma_z.maxwell.ratio_5.bin_17
  value: 0.8709054763193391
  stderr: 0.00417655940795642
- name: density_ratio_z.maxwell.ratio_5.bin_17
  value: 1.0418483385769601
  stderr: 0.010417472367844387
- name: gamma_z.maxwell.ratio_5.bin_18
  value: 0.879710542466448
  stderr: 0.0035453403977598187
- name: density_ratio_z.maxwell.ratio_5.bin_18
  value: 0.9894603597954711
  stderr: 0.009963277888560539
- name: gamma_z.maxwell.ratio_5.bin_19
  value: 0.8853152493602261
  stderr: 0.004214154417774813
- name: density_ratio_z.maxwell.ratio_5.bin_19
  value: 0.9380142913704292
  stderr: 0.008771858336080253
- name: gamma_z.maxwell.ratio_5.bin_20
  value: 0.8889970013101101
  stderr: 0.003669910211261204
- name: density_ratio_z.maxwell.ratio_5.bin_20
  value: 0.8931049643985702
  stderr: 0.00837284307041146
- name: gamma_z.maxwell.ratio_5.bin_21
  value: 0.8907212600195633
  stderr: 0.0036831237443595093
- name: density_ratio_z.maxwell.ratio_5.bin_21
  value: 0.8506995982766667
  stderr: 0.00869079355501839
- name: gamma_z.maxwell.ratio_5.bin_22
  value: 0.8913999679428869
  stderr: 0.0035431927946159747
- name: density_ratio_z.maxwell.ratio_5.bin_22
  value: 0.8100638747657849
  stderr: 0.006971392241034143
- name: gamma_z.maxwell.ratio_5.bin_23
  value: 0.886515195939458
  stderr: 0.003932188022761714
- name: density_ratio_z.maxwell.ratio_5.bin_23
  value: 0.7759338804235013
  stderr: 0.005259941282932439
- name: gamma_z.maxwell.ratio_5.bin_24
  value: 0.8844796686285213
  stderr: 0.00318271807081655
- name: density_ratio_z.maxwell.ratio_5.bin_24
  value: 0.7534209326346414
  stderr: 0.003837721275573509
- name: gamma_z.maxwell.ratio_5.bin_25
  value: 0.875164611815684
  stderr: 0.002736252731078058
- name: density_ratio_z.maxwell.ratio_5.bin_25
  value: 0.7366628649949909
  stderr: 0.004000198622277856
- name: gamma_z.maxwell.ratio_5.bin_26
  value: 0.8734372083256347
  stderr: 0.0027250432265117407
- name: density_ratio_z.maxwell.ratio_5.bin_26
  value: 0.7089432138053058
  stderr: 0.00438106930610444
- name: gamma_z.maxwell.ratio_5.bin_27
  value: 0.8667094346601989
  stderr: 0.0027512457423048134
- name: density_ratio_z.maxwell.ratio_5.bin_27
  value: 0.6937180849605875
  stderr: 0.0046798757183791635
- name: gamma_z.maxwell.ratio_5.bin_28
  value: 0.8609533000677935
  stderr: 0.003104154613393282
- name: density_ratio_z.maxwell.ratio_5.bin_28
  value: 0.6794825555598569
  stderr: 0.0047955785150848775
- name: gamma_z.maxwell.ratio_5.bin_29
  value: 0.8589434792676081
  stderr: 0.003551167761755748
- name: density_ratio_z.maxwell.ratio_5.bin_29
  value: 0.6670153349751873
  stderr: 0.0041323182270994185
- name: gamma_z.maxwell.ratio_5.bin_30
  value: 0.8603217744845667
  stderr: 0.0041171496081558534
- name: density_ratio_z.maxwell.ratio_5.bin_30
  value: 0.6570868941138136
  stderr: 0.0038235065387251478
- name: gamma_z.maxwell.ratio_5.bin_31
  value: 0.8595733075343321
  stderr: 0.003629730204167731
- name: density_ratio_z.maxwell.ratio_5.bin_31
  value: 0.6529734513516434
  stderr: 0.0027061293175869644
- name: gamma_z.maxwell.ratio_5.bin_32
  value: 0.8532139122120791
  stderr: 0.003881440221121966
- name: density_ratio_z.maxwell.ratio_5.bin_32
  value: 0.6528681264706957
  stderr: 0.0034588439932114147
- name: gamma_z.maxwell.ratio_5.bin_33
  value: 0.8571080960457592
  stderr: 0.003834159412120476
- name: density_ratio_z.maxwell.ratio_5.bin_33
  value: 0.6613747351094978
  stderr: 0.004330683666551801
- name: gamma_z.maxwell.ratio_5.bin_34
  value: 0.8596995353472977
  stderr: 0.0028624040771745075
- name: density_ratio_z.maxwell.ratio_5.bin_34
  value: 0.6692235888064887
  stderr: 0.003696287802230044
- name: gamma_z.maxwell.ratio_5.bin_35
  value: 0.860735119691456
  stderr: 0.003121738163311226
- name: density_ratio_z.maxwell.ratio_5.bin_35
  value: 0.6764924457317363
  stderr: 0.003894725460628152
- name: gamma_z.maxwell.ratio_5.bin_36
  value: 0.8673190910337617
  stderr: 0.0031377041751209605
- name: density_ratio_z.maxwell.ratio_5.bin_36
  value: 0.688470619804202
  stderr: 0.004149718170125917
- name: gamma_z.maxwell.ratio_5.bin_37
  value: 0.8795806534707071
  stderr: 0.0033679567273819894
- name: density_ratio_z.maxwell.ratio_5.bin_37
  value: 0.6987224768695662
  stderr: 0.00532986470924823
- name: gamma_z.maxwell.ratio_5.bin_38
  value: 0.8828345722467036
  stderr: 0.0049569966238982525
- name: density_ratio_z.maxwell.ratio_5.bin_38
  value: 0.7211363224872924
  stderr: 0.006165594810629024
- name: gamma_z.maxwell.ratio_5.bin_39
  value: 0.8861751130170408
  stderr: 0.0027019355376245854
- name: density_ratio_z.maxwell.ratio_5.bin_39
  value: 0.7453625373832252
  stderr: 0.006029706494974264
- name: gamma_z.maxwell.ratio_5.bin_40
  value: 0.8847936855591279
  stderr: 0.0031863318476402828
- name: density_ratio_z.maxwell.ratio_5.bin_40
  value: 0.7721725712886287
  stderr: 0.007062020056826157
- name: gamma_z.maxwell.ratio_5.bin_41
  value: 0.8880078310711993
  stderr: 0.0030757949763978143
- name: density_ratio_z.maxwell.ratio_5.bin_41
  value: 0.8124542934979079
  stderr: 0.007356548684363263
- name: gamma_z.maxwell.ratio_5.bin_42
  value: 0.8884138243341917
  stderr: 0.003653140287347614
- name: density_ratio_z.maxwell.ratio_5.bin_42
  value: 0.851442768036702
  stderr: 0.008195189976045078
- name: gamma_z.maxwell.ratio_5.bin_43
  value: 0.8891412193856589
  stderr: 0.003584607876288398
- name: density_ratio_z.maxwell.ratio_5.bin_43
  value: 0.8869220701042283
  stderr: 0.00859880963035297
- name: gamma_z.maxwell.ratio_5.bin_44
  value: 0.8870470197826067
  stderr: 0.003898710793727289
- name: density_ratio_z.maxwell.ratio_5.bin_44
  value: 0.9272151293120865
  stderr: 0.010481406944288034
- name: gamma_z.maxwell.ratio_5.bin_45
  value: 0.8785276312824268
  stderr: 0.003364303899765468
- name: density_ratio_z.maxwell.ratio_5.bin_45
  value: 0.9771355732470735
  stderr: 0.01061477761722078
- name: gamma_z.maxwell.ratio_5.bin_46
  value: 0.8736190956465126
  stderr: 0.003724845307242412
- name: density_ratio_z.maxwell.ratio_5.bin_46
  value: 1.0260512204614258
  stderr: 0.009687348071179415
- name: gamma_z.maxwell.ratio_5.bin_47
  value: 0.8666640458107868
  stderr: 0.003939528261452108
- name: density_ratio_z.maxwell.ratio_5.bin_47
  value: 1.0950094590060466
  stderr: 0.011021450214014324
- name: gamma_z.maxwell.ratio_5.bin_48
  value: 0.852723635499713
  stderr: 0.0031346495407999927
- name: density_ratio_z.maxwell.ratio_5.bin_48
  value: 1.1610362047863265
  stderr: 0.011143094022936019
- name: gamma_z.maxwell.ratio_5.bin_49
  value: 0.8387574499269969
  stderr: 0.004179240254008798
- name: density_ratio_z.maxwell.ratio_5.bin_49
  value: 1.2325274782325193
  stderr: 0.012045419179097384
- name: gamma_z.maxwell.ratio_5.bin_50
  value: 0.8204205230926355
  stderr: 0.003357025926470242
- name: density_ratio_z.maxwell.ratio_5.bin_50
  value: 1.299908641418017
  stderr: 0.014703593638202794
- name: gamma_z.maxwell.ratio_5.bin_51
  value: 0.8077391451149756
  stderr: 0.004005422367086875
- name: density_ratio_z.maxwell.ratio_5.bin_51
  value: 1.3659579424450137
  stderr: 0.017822881132184606
- name: gamma_z.maxwell.ratio_5.bin_52
  value: 0.7891446150097948
  stderr: 0.0036099433967207288
- name: density_ratio_z.maxwell.ratio_5.bin_52
  value: 1.45659196465287
  stderr: 0.01708398147508769
- name: gamma_z.maxwell.ratio_5.bin_53
  value: 0.7791845978260052
  stderr: 0.004049007142376344
- name: density_ratio_z.maxwell.ratio_5.bin_53
  value: 1.528709650899641
  stderr: 0.017358697486990225
- name: gamma_z.maxwell.ratio_5.bin_54
  value: 0.7557541232520519
  stderr: 0.0038465454170137927
- name: density_ratio_z.maxwell.ratio_5.bin_54
  value: 1.6157925897472964
  stderr: 0.021699137976203094
- name: gamma_z.maxwell.ratio_5.bin_55
  value: 0.7300883094549863
  stderr: 0.0042311765575866744
- name: density_ratio_z.maxwell.ratio_5.bin_55
  value: 1.719059776651783
  stderr: 0.02572724421896313
- name: gamma_z.maxwell.ratio_5.bin_56
  value: 0.7029138105560863
  stderr: 0.004938229544311411
- name: density_ratio_z.maxwell.ratio_5.bin_56
  value: 1.8339433040948983
  stderr: 0.02373891415719609
- name: gamma_z.maxwell.ratio_5.bin_57
  value: 0.6665549061898562
  stderr: 0.004100919963583737
- name: density_ratio_z.maxwell.ratio_5.bin_57
  value: 1.988497564439936
  stderr: 0.025832577848683716
- name: gamma_z.maxwell.ratio_5.bin_58
  value: 0.6346664873794537
  stderr: 0.0028812867257929117
- name: density_ratio_z.maxwell.ratio_5.bin_58
  value: 2.129881861004662
  stderr: 0.030141428377845007
- name: gamma_z.maxwell.ratio_5.bin_59
  value: 0.5926274344894157
  stderr: 0.003987469586650474
- name: density_ratio_z.maxwell.ratio_5.bin_59
  value: 2.301409448540936
  stderr: 0.03651192757601439
- name: gamma_z.maxwell.ratio_5.bin_60
  value: 0.545930820282978
  stderr: 0.0029348083961540324
- name: density_ratio_z.maxwell.ratio_5.bin_60
  value: 2.5349384818785463
  stderr: 0.03642674060439853
- name: gamma_z.maxwell.ratio_5.bin_61
  value: 0.4965717630101595
  stderr: 0.0025937227695697297
- name: density_ratio_z.maxwell.ratio_5.bin_61
  value: 2.8466490549228323
  stderr: 0.04024007538521548
- name: gamma_z.maxwell.ratio_5.bin_62
  value: 0.4315028367791802
  stderr: 0.0019325527394393497
- name: density_ratio_z.maxwell.ratio_5.bin_62
  value: 3.2843912610276833
  stderr: 0.05142968530184374
- name: gamma_z.maxwell.ratio_5.bin_63
  value: 0.3827427411546751
  stderr: 0.0023658744275470564
- name: density_ratio_z.maxwell.ratio_5.bin_63
  value: 3.7491413289218753
  stderr: 0.06515305142819254
- name: gamma_z.maxwell.ratio_25.bin_0
  value: 0.15485112368539097
  stderr: 0.000995101805947888
- name: density_ratio_z.maxwell.ratio_25.bin_0
  value: 5.20975905048985
  stderr: 0.06406898382152405
- name: gamma_z.maxwell.ratio_25.bin_1
  value: 0.20871250165717634
  stderr: 0.0011736669763189502
- name: density_ratio_z.maxwell.ratio_25.bin_1
  value: 3.7438849761773922
  stderr: 0.036279852646441575
- name: gamma_z.maxwell.ratio_25.bin_2
  value: 0.2857179403383348
  stderr: 0.0018828029670934741
- name: density_ratio_z.maxwell.ratio_25.bin_2
  value: 2.8095968816719576
  stderr: 0.02151761945883215
- name: gamma_z.maxwell.ratio_25.bin_3
  value: 0.345586790520583
  stderr: 0.0013833533087971844
- name: density_ratio_z.maxwell.ratio_25.bin_3
  value: 2.400804579535358
  stderr: 0.023017678389180275
- name: gamma_z.maxwell.ratio_25.bin_4
  value: 0.3994280208361279
  stderr: 0.0020231326665604323
- name: density_ratio_z.maxwell.ratio_25.bin_4
  value: 2.117062363037355
  stderr: 0.018598670506805588
- name: gamma_z.maxwell.ratio_25.bin_5
  value: 0.4481497553301248
  stderr: 0.00307840103190498
- name: density_ratio_z.maxwell.ratio_25.bin_5
  value: 1.9205942015982544
  stderr: 0.02142769346422324
- name: gamma_z.maxwell.ratio_25.bin_6
  value: 0.49499410049414005
  stderr: 0.002617611857002139
- name: density_ratio_z.maxwell.ratio_25.bin_6
  value: 1.7437347027643069
  stderr: 0.014274352012110086
- name: gamma_z.maxwell.ratio_25.bin_7
  value: 0.535719550149722
  stderr: 0.002223927144715558
- name: density_ratio_z.maxwell.ratio_25.bin_7
  value: 1.6057127602611077
  stderr: 0.015485390448506794
- name: gamma_z.maxwell.ratio_25.bin_8
  value: 0.5746351685908886
  stderr: 0.0033308458451013793
- name: density_ratio_z.maxwell.ratio_25.bin_8
  value: 1.492176281937221
  stderr: 0.013046710083464282
- name: gamma_z.maxwell.ratio_25.bin_9
  value: 0.6113605433917179
  stderr: 0.0034666723365855776
- name: density_ratio_z.maxwell.ratio_25.bin_9
  value: 1.3859017196434358
  stderr: 0.01207780032074788
- name: gamma_z.maxwell.ratio_25.bin_10
  value: 0.6421902092120494
  stderr: 0.002984485037914198
- name: density_ratio_z.maxwell.ratio_25.bin_10
  value: 1.2902080430871805
  stderr: 0.007934193810115177
- name: gamma_z.maxwell.ratio_25.bin_11
  value: 0.6749778217001334
  stderr: 0.0031525984123045424
- name: density_ratio_z.maxwell.ratio_25.bin_11
  value: 1.2168714805681564
  stderr: 0.006952132321203723
- name: gamma_z.maxwell.ratio_25.bin_12
  value: 0.6994839009540089
  stderr: 0.003417053574613585
- name: density_ratio_z.maxwell.ratio_25.bin_12
  value: 1.1554154115793327
  stderr: 0.008611039379384105
- name: gamma_z.maxwell.ratio_25.bin_13
  value: 0.7208943065057887
  stderr: 0.003271715400937445
- name: density_ratio_z.maxwell.ratio_25.bin_13
  value: 1.0935634474753015
  stderr: 0.008647166855048618
- name: gamma_z.maxwell.ratio_25.bin_14
  value: 0.7434688623115507
  stderr: 0.004440561467205865
- name: density_ratio_z.maxwell.ratio_25.bin_14
  value: 1.0385600138021347
  stderr: 0.008081891611038484
- name: gamma_z.maxwell.ratio_25.bin_15
  value: 0.7592079604312708
  stderr: 0.003540835905825924
- name: density_ratio_z.maxwell.ratio_25.bin_15
  value: 0.9910341414438621
  stderr: 0.007273924644982509
- name: gamma_z.maxwell.ratio_25.bin_16
  value: 0.7763145692616621
  stderr: 0.004007425469415911
- name: density_ratio_z.maxwell.ratio_25.bin_16
  value: 0.9517947577106267
  stderr: 0.006840182680141381
- name: gamma_z.maxwell.ratio_25.bin_17
  value: 0.7838256278665251
  stderr: 0.004259384619954102
- name: density_ratio_z.maxwell.ratio_25.bin_17
  value: 0.9109956128129607
  stderr: 0.006327832857767747
- name: gamma_z.maxwell.ratio_25.bin_18
  value: 0.7973448076825497
  stderr: 0.0035397447066417677
- name: density_ratio_z.maxwell.ratio_25.bin_18
  value: 0.871497324177198
  stderr: 0.006915761515643115
- name: gamma_z.maxwell.ratio_25.bin_19
  value: 0.8028677705313367
  stderr: 0.002715754137193514
- name: density_ratio_z.maxwell.ratio_25.bin_19
  value: 0.8478735302721326
  stderr: 0.005966657524583122
- name: gamma_z.maxwell.ratio_25.bin_20
  value: 0.8093275371096211
  stderr: 0.003174570586479208
- name: density_ratio_z.maxwell.ratio_25.bin_20
  value: 0.8116742090546024
  stderr: 0.006242865221176781
- name: gamma_z.maxwell.ratio_25.bin_21
  value: 0.819818646410724
  stderr: 0.0028018288867605956
- name: density_ratio_z.maxwell.ratio_25.bin_21
  value: 0.7833465732609476
  stderr: 0.005811881019271051
- name: gamma_z.maxwell.ratio_25.bin_22
  value: 0.8219228608115487
  stderr: 0.0037516942112904295
- name: density_ratio_z.maxwell.ratio_25.bin_22
  value: 0.7602791639974048
  stderr: 0.005234268067032701
- name: gamma_z.maxwell.ratio_25.bin_23
  value: 0.826053778522909
  stderr: 0.003915343907718589
- name: density_ratio_z.maxwell.ratio_25.bin_23
  value: 0.737067221524535
  stderr: 0.004239111864149208
- name: gamma_z.maxwell.ratio_25.bin_24
  value: 0.8290160863454519
  stderr: 0.0029796503684656507
- name: density_ratio_z.maxwell.ratio_25.bin_24
  value: 0.7144744363652888
  stderr: 0.004053621895763596
- name: gamma_z.maxwell.ratio_25.bin_25
  value: 0.828241018798801
  stderr: 0.004353738696878673
- name: density_ratio_z.maxwell.ratio_25.bin_25
  value: 0.7027516803098346
  stderr: 0.00499223329224502
- name: gamma_z.maxwell.ratio_25.bin_26
  value: 0.8300223379207473
  stderr: 0.005248300234606615
- name: density_ratio_z.maxwell.ratio_25.bin_26
  value: 0.6888707197335023
  stderr: 0.005781267570639654
- name: gamma_z.maxwell.ratio_25.bin_27
  value: 0.8320958906175654
  stderr: 0.0038014029816614094
- name: density_ratio_z.maxwell.ratio_25.bin_27
  value: 0.6729760499839662
  stderr: 0.0034060005540782535
- name: gamma_z.maxwell.ratio_25.bin_28
  value: 0.8294887917982846
  stderr: 0.003804172895694978
- name: density_ratio_z.maxwell.ratio_25.bin_28
  value: 0.6652337831406108
  stderr: 0.003599792049995519
- name: gamma_z.maxwell.ratio_25.bin_29
  value: 0.8310841675697901
  stderr: 0.003232410930972169
- name: density_ratio_z.maxwell.ratio_25.bin_29
  value: 0.6557200420535396
  stderr: 0.003362189211994693
- name: gamma_z.maxwell.ratio_25.bin_30
  value: 0.8275991539314279
  stderr: 0.002930003701998753
- name: density_ratio_z.maxwell.ratio_25.bin_30
  value: 0.656125801002855
  stderr: 0.003495697161377084
- name: gamma_z.maxwell.ratio_25.bin_31
  value: 0.8283868406266843
  stderr: 0.0025310219714510794
- name: density_ratio_z.maxwell.ratio_25.bin_31
  value: 0.656714704617804
  stderr: 0.003346984498561305
- name: gamma_z.maxwell.ratio_25.bin_32
  value: 0.8300554438226747
  stderr: 0.0029830298696917287
- name: density_ratio_z.maxwell.ratio_25.bin_32
  value: 0.6574450883005022
  stderr: 0.004304475772790535
- name: gamma_z.maxwell.ratio_25.bin_33
  value: 0.8260521149631538
  stderr: 0.0024319244876579585
- name: density_ratio_z.maxwell.ratio_25.bin_33
  value: 0.6620134445719222
  stderr: 0.003320297647211752
- name: gamma_z.maxwell.ratio_25.bin_34
  value: 0.822749440549262
  stderr: 0.0029498755330091206
- name: density_ratio_z.maxwell.ratio_25.bin_34
  value: 0.6634596774984514
  stderr: 0.0036044308255526437
- name: gamma_z.maxwell.ratio_25.bin_35
  value: 0.8296693721335384
  stderr: 0.002820828250789679
- name: density_ratio_z.maxwell.ratio_25.bin_35
  value: 0.6680719829008639
  stderr: 0.004449441132790868
- name: gamma_z.maxwell.ratio_25.bin_36
  value: 0.8317300183238482
  stderr: 0.0029951928199888123
- name: density_ratio_z.maxwell.ratio_25.bin_36
  value: 0.6781437875851631
  stderr: 0.004090146641877451
- name: gamma_z.maxwell.ratio_25.bin_37
  value: 0.830417743501512
  stderr: 0.0018584380405710515
- name: density_ratio_z.maxwell.ratio_25.bin_37
  value: 0.6877763440203073
  stderr: 0.004246287291603456
- name: gamma_z.maxwell.ratio_25.bin_38
  value: 0.8316088813456509
  stderr: 0.003083269445374617
- name: density_ratio_z.maxwell.ratio_25.bin_38
  value: 0.6986437497195194
  stderr: 0.003894757426758011
- name: gamma_z.maxwell.ratio_25.bin_39
  value: 0.8333972012588129
  stderr: 0.004153714252411424
- name: density_ratio_z.maxwell.ratio_25.bin_39
  value: 0.7173620995948
  stderr: 0.004641274102233979
- name: gamma_z.maxwell.ratio_25.bin_40
  value: 0.8339130314776824
  stderr: 0.004454146190945144
- name: density_ratio_z.maxwell.ratio_25.bin_40
  value: 0.7388383213226138
  stderr: 0.003605364561416611
- name: gamma_z.maxwell.ratio_25.bin_41
  value: 0.8297478992848151
  stderr: 0.003919826783278438
- name: density_ratio_z.maxwell.ratio_25.bin_41
  value: 0.7556186479777302
  stderr: 0.004144830612146862
- name: gamma_z.maxwell.ratio_25.bin_42
  value: 0.8261439439041215
  stderr: 0.003483121365530414
- name: density_ratio_z.maxwell.ratio_25.bin_42
  value: 0.7817934238183671
  stderr: 0.0028472453662534646
- name: gamma_z.maxwell.ratio_25.bin_43
  value: 0.8219707577227435
  stderr: 0.003893735955036022
- name: density_ratio_z.maxwell.ratio_25.bin_43
  value: 0.8035115348688073
  stderr: 0.004549474915841979
- name: gamma_z.maxwell.ratio_25.bin_44
  value: 0.8138505723254922
  stderr: 0.004168065057853575
- name: density_ratio_z.maxwell.ratio_25.bin_44
  value: 0.8373058221092491
  stderr: 0.005459849849060542
- name: gamma_z.maxwell.ratio_25.bin_45
  value: 0.8026874708113535
  stderr: 0.005093635475598062
- name: density_ratio_z.maxwell.ratio_25.bin_45
  value: 0.8658875655390933
  stderr: 0.007264008265938106
- name: gamma_z.maxwell.ratio_25.bin_46
  value: 0.7917624333095681
  stderr: 0.003591438944380311
- name: density_ratio_z.maxwell.ratio_25.bin_46
  value: 0.8998071018454042
  stderr: 0.0055986196207638665
- name: gamma_z.maxwell.ratio_25.bin_47
  value: 0.7761447757727009
  stderr: 0.0034473776066064397
- name: density_ratio_z.maxwell.ratio_25.bin_47
  value: 0.9402293647323859
  stderr: 0.005635340062084509
- name: gamma_z.maxwell.ratio_25.bin_48
  value: 0.7564952431058561
  stderr: 0.0024327836641217077
- name: density_ratio_z.maxwell.ratio_25.bin_48
  value: 0.9904292771844988
  stderr: 0.004905771716762475
- name: gamma_z.maxwell.ratio_25.bin_49
  value: 0.7413071524203175
  stderr: 0.002814928018238578
- name: density_ratio_z.maxwell.ratio_25.bin_49
  value: 1.0352325702313707
  stderr: 0.004793911524735027
- name: gamma_z.maxwell.ratio_25.bin_50
  value: 0.7221503227227393
  stderr: 0.003278039003286516
- name: density_ratio_z.maxwell.ratio_25.bin_50
  value: 1.087316699699132
  stderr: 0.004930549354872935
- name: gamma_z.maxwell.ratio_25.bin_51
  value: 0.6944160809117954
  stderr: 0.0027663961321361535
- name: density_ratio_z.maxwell.ratio_25.bin_51
  value: 1.153809653586849
  stderr: 0.005402053989149051
- name: gamma_z.maxwell.ratio_25.bin_52
  value: 0.6706164776095822
  stderr: 0.002553474920905202
- name: density_ratio_z.maxwell.ratio_25.bin_52
  value: 1.2156863513581992
  stderr: 0.005270871845626174
- name: gamma_z.maxwell.ratio_25.bin_53
  value: 0.6428384085214934
  stderr: 0.003366816071410199
- name: density_ratio_z.maxwell.ratio_25.bin_53
  value: 1.2956797407385774
  stderr: 0.009790370444550828
- name: gamma_z.maxwell.ratio_25.bin_54
  value: 0.6111832384312594
  stderr: 0.0035166475183395496
- name: density_ratio_z.maxwell.ratio_25.bin_54
  value: 1.380387010373768
  stderr: 0.01085664533686364
- name: gamma_z.maxwell.ratio_25.bin_55
  value: 0.5712701738206315
  stderr: 0.003501173180361803
- name: density_ratio_z.maxwell.ratio_25.bin_55
  value: 1.4923495182756503
  stderr: 0.010995494126214162
- name: gamma_z.maxwell.ratio_25.bin_56
  value: 0.5378140732950981
  stderr: 0.0028143209820448815
- name: density_ratio_z.maxwell.ratio_25.bin_56
  value: 1.5918505316702172
  stderr: 0.014097038049109915
- name: gamma_z.maxwell.ratio_25.bin_57
  value: 0.49549078082583264
  stderr: 0.0016872993864501858
- name: density_ratio_z.maxwell.ratio_25.bin_57
  value: 1.7214839060223894
  stderr: 0.009395239249775667
- name: gamma_z.maxwell.ratio_25.bin_58
  value: 0.4551860151224602
  stderr: 0.0018637221176872646
- name: density_ratio_z.maxwell.ratio_25.bin_58
  value: 1.8734310570521493
  stderr: 0.014831971297895343
- name: gamma_z.maxwell.ratio_25.bin_59
  value: 0.4027341088776395
  stderr: 0.0018175447047742463
- name: density_ratio_z.maxwell.ratio_25.bin_59
  value: 2.0720903840306524
  stderr: 0.019530466577410168
- name: gamma_z.maxwell.ratio_25.bin_60
  value: 0.3504247582823519
  stderr: 0.0022873730590035517
- name: density_ratio_z.maxwell.ratio_25.bin_60
  value: 2.3396575041582324
  stderr: 0.025620861585708945
- name: gamma_z.maxwell.ratio_25.bin_61
  value: 0.2893303636087934
  stderr: 0.001455923896457263
- name: density_ratio_z.maxwell.ratio_25.bin_61
  value: 2.7921359153210386
  stderr: 0.024634374236099276
- name: gamma_z.maxwell.ratio_25.bin_62
  value: 0.21245612299295902
  stderr: 0.0013688003162458087
- name: density_ratio_z.maxwell.ratio_25.bin_62
  value: 3.6920842593416556
  stderr: 0.032342021320122094
- name: gamma_z.maxwell.ratio_25.bin_63
  value: 0.15860773736725348
  stderr: 0.0013250867159003796
- name: density_ratio_z.maxwell.ratio_25.bin_63
  value: 5.102847030238012
  stderr: 0.0541207778968199
