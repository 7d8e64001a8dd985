target: fig1
quality: paper
seed: 18159171262220844475
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 16
scene: paper/scenes/fig1.yaml
overrides:
- seed=18159171262220844475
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
  value: 0.9094429006001272
  stderr: 0.0015925706316310831
  headline: true
- name: centre_gamma.gaussian.ratio_1
  value: 0.8996821475902255
  stderr: 0.0025866730393078402
  headline: true
- name: pooled_central_gamma.gaussian.ratio_1
  value: 0.9115862613965984
  stderr: 0.001645346772213604
- name: stationarity_z.bulk_gamma.gaussian.ratio_1
  value: 0.9213237860167555
  stderr: 1.0
- name: stationarity_z.centre_gamma.gaussian.ratio_1
  value: 1.4544873542827863
  stderr: 1.0
- name: stationarity_z.wall_gamma.gaussian.ratio_1
  value: -1.2890150265897606
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.gaussian.ratio_1
  value: -0.7203011685471536
  stderr: 1.0
- name: emission_energy_over_heating.a.gaussian.ratio_1
  value: 2.0004193571726643
  stderr: 0.003105408567005033
- name: wall_power.a.gaussian.ratio_1
  value: 2.208688864408712
  stderr: 0.0076667343985901484
- name: emission_energy_over_heating.b.gaussian.ratio_1
  value: 1.9967447375866274
  stderr: 0.005578074928081829
- name: wall_power.b.gaussian.ratio_1
  value: 0.8040757514361478
  stderr: 0.0072644342233171115
- name: emission_energy_over_heating_exact.gaussian.ratio_1
  value: 2.0
  stderr: 0.0
- name: wall_gamma.gaussian.ratio_1
  value: 0.9363973737946079
  stderr: 0.002939794984268512
  headline: true
- name: bulk_dome.gaussian.ratio_1
  value: -0.012055065293147371
  stderr: 0.002161945508006602
- name: wall_to_bulk_change.gaussian.ratio_1
  value: -0.026954473194480633
  stderr: 0.0028755131389428946
- name: bulk_dome_over_wall_change.gaussian.ratio_1
  value: 0.4472380226527982
  stderr: 0.09510461954467621
- name: wall_nearer_heating_ratio_than_bulk.gaussian.ratio_1
  value: 0.026954473194480633
  stderr: 0.0028755131389428946
- name: wall_density_ratio.gaussian.ratio_1
  value: 1.3252253341332019
  stderr: 0.010712926637711095
- name: centre_density_ratio.gaussian.ratio_1
  value: 0.8686158301373577
  stderr: 0.004930574679416857
  headline: true
- name: bulk_gamma.gaussian.ratio_5
  value: 0.8210149797541086
  stderr: 0.00127153869040883
  headline: true
- name: centre_gamma.gaussian.ratio_5
  value: 0.8369423662866026
  stderr: 0.001673648866230705
  headline: true
- name: pooled_central_gamma.gaussian.ratio_5
  value: 0.821928119005253
  stderr: 0.001272304472938986
- name: stationarity_z.bulk_gamma.gaussian.ratio_5
  value: -0.44138925330671813
  stderr: 1.0
- name: stationarity_z.centre_gamma.gaussian.ratio_5
  value: 0.9504280739346249
  stderr: 1.0
- name: stationarity_z.wall_gamma.gaussian.ratio_5
  value: 0.27895947307937163
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.gaussian.ratio_5
  value: -0.25123562900664886
  stderr: 1.0
- name: emission_energy_over_heating.a.gaussian.ratio_5
  value: 1.9977171173887036
  stderr: 0.0030424014739468194
- name: wall_power.a.gaussian.ratio_5
  value: -0.1430228234083091
  stderr: 0.021358553713823808
- name: emission_energy_over_heating.b.gaussian.ratio_5
  value: 2.001645332867868
  stderr: 0.006425428185621869
- name: wall_power.b.gaussian.ratio_5
  value: 9.509893326775554
  stderr: 0.048366055796166915
- name: emission_energy_over_heating_exact.gaussian.ratio_5
  value: 2.0
  stderr: 0.0
- name: wall_gamma.gaussian.ratio_5
  value: 0.3376251575578406
  stderr: 0.0015058218761151365
  headline: true
- name: bulk_dome.gaussian.ratio_5
  value: 0.02814585720764251
  stderr: 0.0016461000250951115
- name: wall_to_bulk_change.gaussian.ratio_5
  value: 0.483389822196268
  stderr: 0.001238841710778009
- name: bulk_dome_over_wall_change.gaussian.ratio_5
  value: 0.05822600293850334
  stderr: 0.0033835908378063496
- name: wall_nearer_heating_ratio_than_bulk.gaussian.ratio_5
  value: 0.4833898221962681
  stderr: 0.001238841710778089
- name: wall_density_ratio.gaussian.ratio_5
  value: 2.213820911373221
  stderr: 0.012322559889535102
- name: centre_density_ratio.gaussian.ratio_5
  value: 0.8076120156170139
  stderr: 0.0037557697589272188
  headline: true
- name: bulk_gamma.gaussian.ratio_25
  value: 0.7614473098003061
  stderr: 0.0017368105883777732
  headline: true
- name: centre_gamma.gaussian.ratio_25
  value: 0.7899397023652903
  stderr: 0.0025228890117319205
  headline: true
- name: pooled_central_gamma.gaussian.ratio_25
  value: 0.7609791151165239
  stderr: 0.0017283176159312188
- name: stationarity_z.bulk_gamma.gaussian.ratio_25
  value: 0.5847865700328814
  stderr: 1.0
- name: stationarity_z.centre_gamma.gaussian.ratio_25
  value: 0.7534585445081158
  stderr: 1.0
- name: stationarity_z.wall_gamma.gaussian.ratio_25
  value: 1.2706738628200884
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.gaussian.ratio_25
  value: -1.4450933993919581
  stderr: 1.0
- name: emission_energy_over_heating.a.gaussian.ratio_25
  value: 2.0047170604574647
  stderr: 0.003960802228876668
- name: wall_power.a.gaussian.ratio_25
  value: -40.588537000655776
  stderr: 0.23201694906602677
- name: emission_energy_over_heating.b.gaussian.ratio_25
  value: 2.008208130209695
  stderr: 0.005423836096370312
- name: wall_power.b.gaussian.ratio_25
  value: 111.92922103404386
  stderr: 0.5691519630526146
- name: emission_energy_over_heating_exact.gaussian.ratio_25
  value: 2.0
  stderr: 0.0
- name: wall_gamma.gaussian.ratio_25
  value: 0.13639117202720263
  stderr: 0.00038578955040953353
  headline: true
- name: bulk_dome.gaussian.ratio_25
  value: 0.0477480624775225
  stderr: 0.001851183295479115
- name: wall_to_bulk_change.gaussian.ratio_25
  value: 0.6250561377731034
  stderr: 0.0018102805032486115
- name: bulk_dome_over_wall_change.gaussian.ratio_25
  value: 0.07639003857739117
  stderr: 0.002948165170708312
- name: wall_nearer_heating_ratio_than_bulk.gaussian.ratio_25
  value: 0.6250561377731034
  stderr: 0.0018102805032486206
- name: wall_density_ratio.gaussian.ratio_25
  value: 3.422368971385523
  stderr: 0.017109513628293018
- name: centre_density_ratio.gaussian.ratio_25
  value: 0.7414085644369273
  stderr: 0.00291699399835154
  headline: true
- name: bulk_gamma_spread.gaussian.ratio_5_minus_ratio_1
  value: -0.08842792084601858
  stderr: 0.002037913604140379
- name: bulk_gamma_spread.gaussian.ratio_25_minus_ratio_5
  value: -0.05956766995380258
  stderr: 0.0021525151941642015
- name: gamma_z.gaussian.ratio_1.bin_0
  value: 0.9350051052837812
  stderr: 0.0042990040819773125
- name: density_ratio_z.gaussian.ratio_1.bin_0
  value: 1.3221415417979308
  stderr: 0.01042071565682003
- name: gamma_z.gaussian.ratio_1.bin_1
  value: 0.927966197454036
  stderr: 0.0036494625771768168
- name: density_ratio_z.gaussian.ratio_1.bin_1
  value: 1.2873472718001353
  stderr: 0.009036886239142108
- name: gamma_z.gaussian.ratio_1.bin_2
  value: 0.9333065245814598
  stderr: 0.00442280654242515
- name: density_ratio_z.gaussian.ratio_1.bin_2
  value: 1.2125986876290749
  stderr: 0.00966655814077733
- name: gamma_z.gaussian.ratio_1.bin_3
  value: 0.9315038735800781
  stderr: 0.003562303535261597
- name: density_ratio_z.gaussian.ratio_1.bin_3
  value: 1.1582452416917812
  stderr: 0.006858767353989974
- name: gamma_z.gaussian.ratio_1.bin_4
  value: 0.9289991084228216
  stderr: 0.003062035180841895
- name: density_ratio_z.gaussian.ratio_1.bin_4
  value: 1.1153815553640187
  stderr: 0.00785551293317834
- name: gamma_z.gaussian.ratio_1.bin_5
  value: 0.9287516393332427
  stderr: 0.003834755547106176
- name: density_ratio_z.gaussian.ratio_1.bin_5
  value: 1.0729951104347812
  stderr: 0.008660802544482694
- name: gamma_z.gaussian.ratio_1.bin_6
  value: 0.9264350229668539
  stderr: 0.004355357806946645
- name: density_ratio_z.gaussian.ratio_1.bin_6
  value: 1.0281205923406034
  stderr: 0.007583202814201015
- name: gamma_z.gaussian.ratio_1.bin_7
  value: 0.9243352857497366
  stderr: 0.0029559467458632233
- name: density_ratio_z.gaussian.ratio_1.bin_7
  value: 0.9890815682639368
  stderr: 0.007656772100725494
- name: gamma_z.gaussian.ratio_1.bin_8
  value: 0.9206755719194176
  stderr: 0.0025789325207871538
- name: density_ratio_z.gaussian.ratio_1.bin_8
  value: 0.9615386948761488
  stderr: 0.007283621528457044
- name: gamma_z.gaussian.ratio_1.bin_9
  value: 0.9178680377293457
  stderr: 0.003211040803945632
- name: density_ratio_z.gaussian.ratio_1.bin_9
  value: 0.9409303397947517
  stderr: 0.00625457695701933
- name: gamma_z.gaussian.ratio_1.bin_10
  value: 0.909403093567713
  stderr: 0.004030638971840209
- name: density_ratio_z.gaussian.ratio_1.bin_10
  value: 0.925192140597239
  stderr: 0.006648101212903326
- name: gamma_z.gaussian.ratio_1.bin_11
  value: 0.9116288440299655
  stderr: 0.003362682904036143
- name: density_ratio_z.gaussian.ratio_1.bin_11
  value: 0.9062671058248557
  stderr: 0.005790002617002216
- name: gamma_z.gaussian.ratio_1.bin_12
  value: 0.909729861947486
  stderr: 0.0030544924237914614
- name: density_ratio_z.gaussian.ratio_1.bin_12
  value: 0.8915000740214499
  stderr: 0.005965527336629829
- name: gamma_z.gaussian.ratio_1.bin_13
  value: 0.9020208766100348
  stderr: 0.002642629451991014
- name: density_ratio_z.gaussian.ratio_1.bin_13
  value: 0.8844398192942587
  stderr: 0.0064238863030604085
- name: gamma_z.gaussian.ratio_1.bin_14
  value: 0.9033506375463154
  stderr: 0.00414107956867771
- name: density_ratio_z.gaussian.ratio_1.bin_14
  value: 0.873227900144775
  stderr: 0.006111963062036333
- name: gamma_z.gaussian.ratio_1.bin_15
  value: 0.9000165374495268
  stderr: 0.003399236846961496
- name: density_ratio_z.gaussian.ratio_1.bin_15
  value: 0.8687568675409035
  stderr: 0.004744843013320682
- name: gamma_z.gaussian.ratio_1.bin_16
  value: 0.8959405873586285
  stderr: 0.003319315820144944
- name: density_ratio_z.gaussian.ratio_1.bin_16
  value: 0.8684746169706813
  stderr: 0.005474087690195655
- name: gamma_z.gaussian.ratio_1.bin_17
  value: 0.8994208280064309
  stderr: 0.002990056592170453
- name: density_ratio_z.gaussian.ratio_1.bin_17
  value: 0.8746799243734048
  stderr: 0.00465964297583931
- name: gamma_z.gaussian.ratio_1.bin_18
  value: 0.903130933063851
  stderr: 0.003107648903734718
- name: density_ratio_z.gaussian.ratio_1.bin_18
  value: 0.8781310303752624
  stderr: 0.004948733754723866
- name: gamma_z.gaussian.ratio_1.bin_19
  value: 0.9137126816461548
  stderr: 0.0035790194965046335
- name: density_ratio_z.gaussian.ratio_1.bin_19
  value: 0.8813182090152095
  stderr: 0.00467369366891335
- name: gamma_z.gaussian.ratio_1.bin_20
  value: 0.9121012385484827
  stderr: 0.0031021787175336325
- name: density_ratio_z.gaussian.ratio_1.bin_20
  value: 0.9085889351254256
  stderr: 0.005632602111750647
- name: gamma_z.gaussian.ratio_1.bin_21
  value: 0.9128780144649912
  stderr: 0.002746823462079885
- name: density_ratio_z.gaussian.ratio_1.bin_21
  value: 0.9274525133351317
  stderr: 0.005784254247554967
- name: gamma_z.gaussian.ratio_1.bin_22
  value: 0.9171021381067002
  stderr: 0.0032329587664078987
- name: density_ratio_z.gaussian.ratio_1.bin_22
  value: 0.9559817492027922
  stderr: 0.004833727655917231
- name: gamma_z.gaussian.ratio_1.bin_23
  value: 0.9221065276069921
  stderr: 0.004255859162293951
- name: density_ratio_z.gaussian.ratio_1.bin_23
  value: 0.9876872335119332
  stderr: 0.005683717097236136
- name: gamma_z.gaussian.ratio_1.bin_24
  value: 0.927460124726817
  stderr: 0.002915322651704868
- name: density_ratio_z.gaussian.ratio_1.bin_24
  value: 1.0076061664293188
  stderr: 0.007779476408293474
- name: gamma_z.gaussian.ratio_1.bin_25
  value: 0.9315572243198876
  stderr: 0.005069653581864922
- name: density_ratio_z.gaussian.ratio_1.bin_25
  value: 1.0329683808172447
  stderr: 0.005993846540490786
- name: gamma_z.gaussian.ratio_1.bin_26
  value: 0.9304898966166489
  stderr: 0.003939241638844987
- name: density_ratio_z.gaussian.ratio_1.bin_26
  value: 1.07324434317218
  stderr: 0.006683409796807285
- name: gamma_z.gaussian.ratio_1.bin_27
  value: 0.9327063329496479
  stderr: 0.0045272081426891335
- name: density_ratio_z.gaussian.ratio_1.bin_27
  value: 1.1209856038202655
  stderr: 0.00710239343653787
- name: gamma_z.gaussian.ratio_1.bin_28
  value: 0.9323763591478755
  stderr: 0.004687369689507323
- name: density_ratio_z.gaussian.ratio_1.bin_28
  value: 1.172626864050794
  stderr: 0.008071886548082963
- name: gamma_z.gaussian.ratio_1.bin_29
  value: 0.9304695563505679
  stderr: 0.004460853220282338
- name: density_ratio_z.gaussian.ratio_1.bin_29
  value: 1.231937254432365
  stderr: 0.011315929713277747
- name: gamma_z.gaussian.ratio_1.bin_30
  value: 0.9272706570015243
  stderr: 0.005116109328597368
- name: density_ratio_z.gaussian.ratio_1.bin_30
  value: 1.2939832423799098
  stderr: 0.014800612437948142
- name: gamma_z.gaussian.ratio_1.bin_31
  value: 0.9377273380967556
  stderr: 0.005665566462318839
- name: density_ratio_z.gaussian.ratio_1.bin_31
  value: 1.3283239641015965
  stderr: 0.01926620634511756
- name: gamma_z.gaussian.ratio_5.bin_0
  value: 0.33779400244818863
  stderr: 0.0016038710842954183
- name: density_ratio_z.gaussian.ratio_5.bin_0
  value: 2.194635758425894
  stderr: 0.01790908610896164
- name: gamma_z.gaussian.ratio_5.bin_1
  value: 0.4572102420253875
  stderr: 0.002311403184560574
- name: density_ratio_z.gaussian.ratio_5.bin_1
  value: 1.631719819530822
  stderr: 0.010430613525951983
- name: gamma_z.gaussian.ratio_5.bin_2
  value: 0.5645078561374465
  stderr: 0.0025977605877197073
- name: density_ratio_z.gaussian.ratio_5.bin_2
  value: 1.3388703314754749
  stderr: 0.010536859629569637
- name: gamma_z.gaussian.ratio_5.bin_3
  value: 0.6296568798441058
  stderr: 0.0032764087462798493
- name: density_ratio_z.gaussian.ratio_5.bin_3
  value: 1.1966749180834033
  stderr: 0.007713176972298504
- name: gamma_z.gaussian.ratio_5.bin_4
  value: 0.6792318844114329
  stderr: 0.002500010495780675
- name: density_ratio_z.gaussian.ratio_5.bin_4
  value: 1.1113362104047178
  stderr: 0.010982948396875166
- name: gamma_z.gaussian.ratio_5.bin_5
  value: 0.7136241723326875
  stderr: 0.0028611934565021
- name: density_ratio_z.gaussian.ratio_5.bin_5
  value: 1.0515846540299572
  stderr: 0.010017133745577566
- name: gamma_z.gaussian.ratio_5.bin_6
  value: 0.7476296204963307
  stderr: 0.0016875721271601225
- name: density_ratio_z.gaussian.ratio_5.bin_6
  value: 0.9885387109554968
  stderr: 0.007437535893671902
- name: gamma_z.gaussian.ratio_5.bin_7
  value: 0.7719899079666898
  stderr: 0.0024206479544028182
- name: density_ratio_z.gaussian.ratio_5.bin_7
  value: 0.9427175351945416
  stderr: 0.004544231416019246
- name: gamma_z.gaussian.ratio_5.bin_8
  value: 0.791878728704343
  stderr: 0.0033429749546207317
- name: density_ratio_z.gaussian.ratio_5.bin_8
  value: 0.9075882923172673
  stderr: 0.004661291917118393
- name: gamma_z.gaussian.ratio_5.bin_9
  value: 0.8067616433729693
  stderr: 0.002243668051319955
- name: density_ratio_z.gaussian.ratio_5.bin_9
  value: 0.875109101575232
  stderr: 0.005682008907828634
- name: gamma_z.gaussian.ratio_5.bin_10
  value: 0.8144102156989474
  stderr: 0.0025110646691896337
- name: density_ratio_z.gaussian.ratio_5.bin_10
  value: 0.8572645345778184
  stderr: 0.005488822143513199
- name: gamma_z.gaussian.ratio_5.bin_11
  value: 0.8229899430259754
  stderr: 0.0020809791719479036
- name: density_ratio_z.gaussian.ratio_5.bin_11
  value: 0.8396906333005828
  stderr: 0.004116395122224712
- name: gamma_z.gaussian.ratio_5.bin_12
  value: 0.8300383800690004
  stderr: 0.0026230226688879854
- name: density_ratio_z.gaussian.ratio_5.bin_12
  value: 0.824230664397319
  stderr: 0.003687924772356866
- name: gamma_z.gaussian.ratio_5.bin_13
  value: 0.833990897449055
  stderr: 0.0024862142474370136
- name: density_ratio_z.gaussian.ratio_5.bin_13
  value: 0.8166329324962139
  stderr: 0.00344392534919769
- name: gamma_z.gaussian.ratio_5.bin_14
  value: 0.8366843365189742
  stderr: 0.002515395489351932
- name: density_ratio_z.gaussian.ratio_5.bin_14
  value: 0.8121174531508751
  stderr: 0.0031357200904337606
- name: gamma_z.gaussian.ratio_5.bin_15
  value: 0.8381118722140075
  stderr: 0.002094670434845429
- name: density_ratio_z.gaussian.ratio_5.bin_15
  value: 0.8069079611899753
  stderr: 0.004050740413183046
- name: gamma_z.gaussian.ratio_5.bin_16
  value: 0.8373984727645776
  stderr: 0.0020619528248061662
- name: density_ratio_z.gaussian.ratio_5.bin_16
  value: 0.8083164831842979
  stderr: 0.0038818695467003838
- name: gamma_z.gaussian.ratio_5.bin_17
  value: 0.8355747836488508
  stderr: 0.003032355979860997
- name: density_ratio_z.gaussian.ratio_5.bin_17
  value: 0.8090388654101158
  stderr: 0.005015926696981547
- name: gamma_z.gaussian.ratio_5.bin_18
  value: 0.8382495280282447
  stderr: 0.0023664645641857216
- name: density_ratio_z.gaussian.ratio_5.bin_18
  value: 0.8123018278624778
  stderr: 0.005487827689386181
- name: gamma_z.gaussian.ratio_5.bin_19
  value: 0.8306549961707311
  stderr: 0.003188963750838763
- name: density_ratio_z.gaussian.ratio_5.bin_19
  value: 0.8238435430276448
  stderr: 0.0052401019786252594
- name: gamma_z.gaussian.ratio_5.bin_20
  value: 0.8203637319544909
  stderr: 0.0029776317555523404
- name: density_ratio_z.gaussian.ratio_5.bin_20
  value: 0.8412505205726132
  stderr: 0.004974059752926772
- name: gamma_z.gaussian.ratio_5.bin_21
  value: 0.8093420878090117
  stderr: 0.003906182705634243
- name: density_ratio_z.gaussian.ratio_5.bin_21
  value: 0.8648978548633264
  stderr: 0.006059422943420794
- name: gamma_z.gaussian.ratio_5.bin_22
  value: 0.8022737325294178
  stderr: 0.0030326302308318564
- name: density_ratio_z.gaussian.ratio_5.bin_22
  value: 0.8883245241162504
  stderr: 0.005543014249074376
- name: gamma_z.gaussian.ratio_5.bin_23
  value: 0.787516326107144
  stderr: 0.0022743527144245884
- name: density_ratio_z.gaussian.ratio_5.bin_23
  value: 0.9169447144323566
  stderr: 0.006420255297381775
- name: gamma_z.gaussian.ratio_5.bin_24
  value: 0.7746758800630107
  stderr: 0.0033035068356105945
- name: density_ratio_z.gaussian.ratio_5.bin_24
  value: 0.9484831466263327
  stderr: 0.007077865623120806
- name: gamma_z.gaussian.ratio_5.bin_25
  value: 0.7499885195624011
  stderr: 0.002784684896968318
- name: density_ratio_z.gaussian.ratio_5.bin_25
  value: 0.9874546989481048
  stderr: 0.006415783410531212
- name: gamma_z.gaussian.ratio_5.bin_26
  value: 0.7204046374214297
  stderr: 0.0028331490268158127
- name: density_ratio_z.gaussian.ratio_5.bin_26
  value: 1.0373741506974687
  stderr: 0.007627523909468631
- name: gamma_z.gaussian.ratio_5.bin_27
  value: 0.6861791286960081
  stderr: 0.003028691212230927
- name: density_ratio_z.gaussian.ratio_5.bin_27
  value: 1.1054812783078571
  stderr: 0.008885360010508415
- name: gamma_z.gaussian.ratio_5.bin_28
  value: 0.6311000885321236
  stderr: 0.0030561641300497567
- name: density_ratio_z.gaussian.ratio_5.bin_28
  value: 1.2087479643217767
  stderr: 0.008109086504100724
- name: gamma_z.gaussian.ratio_5.bin_29
  value: 0.5632924569840952
  stderr: 0.002975822223371163
- name: density_ratio_z.gaussian.ratio_5.bin_29
  value: 1.3546213931263547
  stderr: 0.007501270147670319
- name: gamma_z.gaussian.ratio_5.bin_30
  value: 0.4573318156884314
  stderr: 0.002827628051971552
- name: density_ratio_z.gaussian.ratio_5.bin_30
  value: 1.660392458721782
  stderr: 0.01202920297019357
- name: gamma_z.gaussian.ratio_5.bin_31
  value: 0.33745417132793004
  stderr: 0.0021453853451302673
- name: density_ratio_z.gaussian.ratio_5.bin_31
  value: 2.2332277189623464
  stderr: 0.017563825811046763
- name: gamma_z.gaussian.ratio_25.bin_0
  value: 0.13662224273939658
  stderr: 0.0006108894496101451
- name: density_ratio_z.gaussian.ratio_25.bin_0
  value: 3.410595397692069
  stderr: 0.025570909173215507
- name: gamma_z.gaussian.ratio_25.bin_1
  value: 0.2659146579344955
  stderr: 0.0011408663883827853
- name: density_ratio_z.gaussian.ratio_25.bin_1
  value: 1.7744310664006653
  stderr: 0.013336912220608696
- name: gamma_z.gaussian.ratio_25.bin_2
  value: 0.3914058954330796
  stderr: 0.0020020067451542453
- name: density_ratio_z.gaussian.ratio_25.bin_2
  value: 1.3122626319888206
  stderr: 0.009041066539140368
- name: gamma_z.gaussian.ratio_25.bin_3
  value: 0.4756996735406893
  stderr: 0.001870114178257979
- name: density_ratio_z.gaussian.ratio_25.bin_3
  value: 1.1399965466190018
  stderr: 0.007628884085129425
- name: gamma_z.gaussian.ratio_25.bin_4
  value: 0.5423701768832935
  stderr: 0.0022591467090091345
- name: density_ratio_z.gaussian.ratio_25.bin_4
  value: 1.037315550996355
  stderr: 0.005625805769925902
- name: gamma_z.gaussian.ratio_25.bin_5
  value: 0.6013983325040095
  stderr: 0.0028519260272472395
- name: density_ratio_z.gaussian.ratio_25.bin_5
  value: 0.9625151480920009
  stderr: 0.00627742272178154
- name: gamma_z.gaussian.ratio_25.bin_6
  value: 0.6435228972690136
  stderr: 0.00288507736932608
- name: density_ratio_z.gaussian.ratio_25.bin_6
  value: 0.9024326836261266
  stderr: 0.006102564744284041
- name: gamma_z.gaussian.ratio_25.bin_7
  value: 0.6769122877123278
  stderr: 0.0016800655841358858
- name: density_ratio_z.gaussian.ratio_25.bin_7
  value: 0.8640960662908134
  stderr: 0.00434979598568554
- name: gamma_z.gaussian.ratio_25.bin_8
  value: 0.7072731336986554
  stderr: 0.0027892919123621023
- name: density_ratio_z.gaussian.ratio_25.bin_8
  value: 0.8382023777650761
  stderr: 0.005425421263718738
- name: gamma_z.gaussian.ratio_25.bin_9
  value: 0.736905424261871
  stderr: 0.0032581767057869456
- name: density_ratio_z.gaussian.ratio_25.bin_9
  value: 0.8064197673761215
  stderr: 0.006277893739707514
- name: gamma_z.gaussian.ratio_25.bin_10
  value: 0.7547202730740046
  stderr: 0.0034224983092393858
- name: density_ratio_z.gaussian.ratio_25.bin_10
  value: 0.782810748885639
  stderr: 0.004703365132640401
- name: gamma_z.gaussian.ratio_25.bin_11
  value: 0.7655973798518415
  stderr: 0.002649718239417964
- name: density_ratio_z.gaussian.ratio_25.bin_11
  value: 0.7696461808346042
  stderr: 0.0035082082709442107
- name: gamma_z.gaussian.ratio_25.bin_12
  value: 0.7775948509347527
  stderr: 0.0029945746903866748
- name: density_ratio_z.gaussian.ratio_25.bin_12
  value: 0.7620619569732724
  stderr: 0.00465785642202963
- name: gamma_z.gaussian.ratio_25.bin_13
  value: 0.7851751328896219
  stderr: 0.0020945410709790942
- name: density_ratio_z.gaussian.ratio_25.bin_13
  value: 0.7540881824757276
  stderr: 0.004355732694287039
- name: gamma_z.gaussian.ratio_25.bin_14
  value: 0.7895292406617159
  stderr: 0.004135186157484305
- name: density_ratio_z.gaussian.ratio_25.bin_14
  value: 0.7431894727686326
  stderr: 0.005334273308976526
- name: gamma_z.gaussian.ratio_25.bin_15
  value: 0.7902786447536785
  stderr: 0.0033714449385513407
- name: density_ratio_z.gaussian.ratio_25.bin_15
  value: 0.7389243295742899
  stderr: 0.003719233638121105
- name: gamma_z.gaussian.ratio_25.bin_16
  value: 0.7898255718838151
  stderr: 0.002609884694996812
- name: density_ratio_z.gaussian.ratio_25.bin_16
  value: 0.7438998581658608
  stderr: 0.0026009654875493128
- name: gamma_z.gaussian.ratio_25.bin_17
  value: 0.7901253521619518
  stderr: 0.0023528639162373106
- name: density_ratio_z.gaussian.ratio_25.bin_17
  value: 0.7420960677554387
  stderr: 0.00242393670799661
- name: gamma_z.gaussian.ratio_25.bin_18
  value: 0.7847149213633393
  stderr: 0.003528397504648863
- name: density_ratio_z.gaussian.ratio_25.bin_18
  value: 0.7461054331624276
  stderr: 0.004448528336204507
- name: gamma_z.gaussian.ratio_25.bin_19
  value: 0.7753270136636633
  stderr: 0.002951680685443338
- name: density_ratio_z.gaussian.ratio_25.bin_19
  value: 0.759269847060986
  stderr: 0.003963635057849514
- name: gamma_z.gaussian.ratio_25.bin_20
  value: 0.758657259820236
  stderr: 0.0030981127183286167
- name: density_ratio_z.gaussian.ratio_25.bin_20
  value: 0.7748823335599409
  stderr: 0.0038087749405921537
- name: gamma_z.gaussian.ratio_25.bin_21
  value: 0.7451388474711867
  stderr: 0.0024294500985507653
- name: density_ratio_z.gaussian.ratio_25.bin_21
  value: 0.7884295041983475
  stderr: 0.004549013913614392
- name: gamma_z.gaussian.ratio_25.bin_22
  value: 0.7286060112956432
  stderr: 0.0023607116288187945
- name: density_ratio_z.gaussian.ratio_25.bin_22
  value: 0.8065052063095289
  stderr: 0.005573580147380988
- name: gamma_z.gaussian.ratio_25.bin_23
  value: 0.7036878990189205
  stderr: 0.002524487793065421
- name: density_ratio_z.gaussian.ratio_25.bin_23
  value: 0.8385852004784835
  stderr: 0.004090605420137674
- name: gamma_z.gaussian.ratio_25.bin_24
  value: 0.6753138652706159
  stderr: 0.002768874092000412
- name: density_ratio_z.gaussian.ratio_25.bin_24
  value: 0.8722227395348461
  stderr: 0.0067667443361047385
- name: gamma_z.gaussian.ratio_25.bin_25
  value: 0.6386646708839487
  stderr: 0.0024202132319966355
- name: density_ratio_z.gaussian.ratio_25.bin_25
  value: 0.9133235662285992
  stderr: 0.0055738765793133
- name: gamma_z.gaussian.ratio_25.bin_26
  value: 0.594353386658151
  stderr: 0.0024868214730074975
- name: density_ratio_z.gaussian.ratio_25.bin_26
  value: 0.9666023287730959
  stderr: 0.006160337391187471
- name: gamma_z.gaussian.ratio_25.bin_27
  value: 0.5384716229232303
  stderr: 0.0020491242604946257
- name: density_ratio_z.gaussian.ratio_25.bin_27
  value: 1.0416556880930425
  stderr: 0.007737989568969581
- name: gamma_z.gaussian.ratio_25.bin_28
  value: 0.47266637651619414
  stderr: 0.0019389165939239501
- name: density_ratio_z.gaussian.ratio_25.bin_28
  value: 1.1582525570489934
  stderr: 0.00949294360511137
- name: gamma_z.gaussian.ratio_25.bin_29
  value: 0.3921813312907832
  stderr: 0.0012154807440929803
- name: density_ratio_z.gaussian.ratio_25.bin_29
  value: 1.324581341735808
  stderr: 0.009641350724247617
- name: gamma_z.gaussian.ratio_25.bin_30
  value: 0.2662061297091763
  stderr: 0.00124493021479608
- name: density_ratio_z.gaussian.ratio_25.bin_30
  value: 1.7856393046274421
  stderr: 0.011684764499209705
- name: gamma_z.gaussian.ratio_25.bin_31
  value: 0.1361474351090699
  stderr: 0.000652576471437173
- name: density_ratio_z.gaussian.ratio_25.bin_31
  value: 3.4341806310927447
  stderr: 0.022074683226911813
- name: bulk_gamma.maxwell.ratio_1
  value: 0.919823948302696
  stderr: 0.0017131969416164235
  headline: true
- name: centre_gamma.maxwell.ratio_1
  value: 0.9073982696181198
  stderr: 0.002429676247719366
  headline: true
- name: pooled_central_gamma.maxwell.ratio_1
  value: 0.922554559634531
  stderr: 0.0017142241506709695
- name: stationarity_z.bulk_gamma.maxwell.ratio_1
  value: -1.0365500875207891
  stderr: 1.0
- name: stationarity_z.centre_gamma.maxwell.ratio_1
  value: -1.4637385618144443
  stderr: 1.0
- name: stationarity_z.wall_gamma.maxwell.ratio_1
  value: 1.49765323472775
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.maxwell.ratio_1
  value: 0.679824388645331
  stderr: 1.0
- name: emission_energy_over_heating.a.maxwell.ratio_1
  value: 3.0000422228788595
  stderr: 0.004430351376722445
- name: wall_power.a.maxwell.ratio_1
  value: 3.936055653483391
  stderr: 0.012713634789957946
- name: emission_energy_over_heating.b.maxwell.ratio_1
  value: 3.003372544632997
  stderr: 0.004886568463592576
- name: wall_power.b.maxwell.ratio_1
  value: 1.3791878132483324
  stderr: 0.005660748311933896
- name: emission_energy_over_heating_exact.maxwell.ratio_1
  value: 3.0
  stderr: 0.0
- name: wall_gamma.maxwell.ratio_1
  value: 0.9879921247769757
  stderr: 0.003702506118898707
  headline: true
- name: bulk_dome.maxwell.ratio_1
  value: -0.01983527759555992
  stderr: 0.0018574170697104198
- name: wall_to_bulk_change.maxwell.ratio_1
  value: -0.06816817647427975
  stderr: 0.0033959343149381413
- name: bulk_dome_over_wall_change.maxwell.ratio_1
  value: 0.29097562266527527
  stderr: 0.03145870401023005
- name: wall_nearer_heating_ratio_than_bulk.maxwell.ratio_1
  value: 0.06816817647427975
  stderr: 0.0033959343149381413
- name: wall_density_ratio.maxwell.ratio_1
  value: 1.3187265890312265
  stderr: 0.0069912356677941725
- name: centre_density_ratio.maxwell.ratio_1
  value: 0.8646925980193471
  stderr: 0.004546174666979759
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_1
  value: 0.010381047702568758
  stderr: 0.002339086355288683
  headline: true
- name: bulk_gamma.maxwell.ratio_5
  value: 0.8207623187260669
  stderr: 0.0018326944849041261
  headline: true
- name: centre_gamma.maxwell.ratio_5
  value: 0.8384646673370435
  stderr: 0.003141772130464755
  headline: true
- name: pooled_central_gamma.maxwell.ratio_5
  value: 0.8219059343469595
  stderr: 0.0018220482221777189
- name: stationarity_z.bulk_gamma.maxwell.ratio_5
  value: -0.22981931397867042
  stderr: 1.0
- name: stationarity_z.centre_gamma.maxwell.ratio_5
  value: -0.4553908480883833
  stderr: 1.0
- name: stationarity_z.wall_gamma.maxwell.ratio_5
  value: 0.5847405876554869
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.maxwell.ratio_5
  value: -1.5565238795810679
  stderr: 1.0
- name: emission_energy_over_heating.a.maxwell.ratio_5
  value: 3.0056518487445114
  stderr: 0.00444988614349538
- name: wall_power.a.maxwell.ratio_5
  value: 0.4774925089506296
  stderr: 0.021307340521362923
- name: emission_energy_over_heating.b.maxwell.ratio_5
  value: 3.005846244554208
  stderr: 0.005326310665583674
- name: wall_power.b.maxwell.ratio_5
  value: 15.973226577541102
  stderr: 0.055507823132269596
- name: emission_energy_over_heating_exact.maxwell.ratio_5
  value: 3.0
  stderr: 0.0
- name: wall_gamma.maxwell.ratio_5
  value: 0.38682309073198673
  stderr: 0.0012087741531981184
  headline: true
- name: bulk_dome.maxwell.ratio_5
  value: 0.029295582571180145
  stderr: 0.002128915658590569
- name: wall_to_bulk_change.maxwell.ratio_5
  value: 0.43393922799408013
  stderr: 0.002384374484235933
- name: bulk_dome_over_wall_change.maxwell.ratio_5
  value: 0.06751079570888623
  stderr: 0.004724345888677196
- name: wall_nearer_heating_ratio_than_bulk.maxwell.ratio_5
  value: 0.4339392279940802
  stderr: 0.002384374484235902
- name: wall_density_ratio.maxwell.ratio_5
  value: 2.1746983394864965
  stderr: 0.008798499947750022
- name: centre_density_ratio.maxwell.ratio_5
  value: 0.7991003347793718
  stderr: 0.0030777481857426248
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_5
  value: -0.0002526610280417785
  stderr: 0.0022306007523097008
  headline: true
- name: bulk_gamma.maxwell.ratio_25
  value: 0.7549200722755284
  stderr: 0.0012954533276508078
  headline: true
- name: centre_gamma.maxwell.ratio_25
  value: 0.7856370263813959
  stderr: 0.0018683052576960852
  headline: true
- name: pooled_central_gamma.maxwell.ratio_25
  value: 0.7543524942630835
  stderr: 0.001293589695734516
- name: stationarity_z.bulk_gamma.maxwell.ratio_25
  value: 2.052037963190808
  stderr: 1.0
- name: stationarity_z.centre_gamma.maxwell.ratio_25
  value: 2.0630433821977485
  stderr: 1.0
- name: stationarity_z.wall_gamma.maxwell.ratio_25
  value: -0.7672238894993431
  stderr: 1.0
- name: stationarity_z.centre_density_ratio.maxwell.ratio_25
  value: -0.19743850365862456
  stderr: 1.0
- name: emission_energy_over_heating.a.maxwell.ratio_25
  value: 3.004262617600354
  stderr: 0.0047234916745961305
- name: wall_power.a.maxwell.ratio_25
  value: -62.735887192278355
  stderr: 0.3373742612229439
- name: emission_energy_over_heating.b.maxwell.ratio_25
  value: 3.0000596122740477
  stderr: 0.007814869492617678
- name: wall_power.b.maxwell.ratio_25
  value: 190.76927648717663
  stderr: 0.9065817093893871
- name: emission_energy_over_heating_exact.maxwell.ratio_25
  value: 3.0
  stderr: 0.0
- name: wall_gamma.maxwell.ratio_25
  value: 0.16070822371053584
  stderr: 0.0004960903869330254
  headline: true
- name: bulk_dome.maxwell.ratio_25
  value: 0.051830210198556825
  stderr: 0.001412629584679334
- name: wall_to_bulk_change.maxwell.ratio_25
  value: 0.5942118485649925
  stderr: 0.00146496765272588
- name: bulk_dome_over_wall_change.maxwell.ratio_25
  value: 0.08722513750563128
  stderr: 0.002355915386592176
- name: wall_nearer_heating_ratio_than_bulk.maxwell.ratio_25
  value: 0.5942118485649925
  stderr: 0.0014649676527258863
- name: wall_density_ratio.maxwell.ratio_25
  value: 3.4312610338057206
  stderr: 0.017335758072757675
- name: centre_density_ratio.maxwell.ratio_25
  value: 0.7212169815222732
  stderr: 0.0031895351578944834
  headline: true
- name: bulk_gamma_shift.maxwell_minus_gaussian.ratio_25
  value: -0.006527237524777685
  stderr: 0.0021667280272389283
  headline: true
- name: bulk_gamma_spread.maxwell.ratio_5_minus_ratio_1
  value: -0.09906162957662912
  stderr: 0.0025087472642260854
- name: bulk_gamma_spread.maxwell.ratio_25_minus_ratio_5
  value: -0.06584224645053849
  stderr: 0.002244319139320331
- name: gamma_z.maxwell.ratio_1.bin_0
  value: 0.9859915826995498
  stderr: 0.004219402327489006
- name: density_ratio_z.maxwell.ratio_1.bin_0
  value: 1.3128958262446355
  stderr: 0.012531346566793911
- name: gamma_z.maxwell.ratio_1.bin_1
  value: 0.9862711639829362
  stderr: 0.0038406641124951726
- name: density_ratio_z.maxwell.ratio_1.bin_1
  value: 1.2939290336618956
  stderr: 0.011443276364554578
- name: gamma_z.maxwell.ratio_1.bin_2
  value: 0.9825129931880598
  stderr: 0.004316585523002088
- name: density_ratio_z.maxwell.ratio_1.bin_2
  value: 1.244571150868922
  stderr: 0.012483827521506372
- name: gamma_z.maxwell.ratio_1.bin_3
  value: 0.9793941831516146
  stderr: 0.0036408606777787256
- name: density_ratio_z.maxwell.ratio_1.bin_3
  value: 1.1935545085341532
  stderr: 0.0116632773787214
- name: gamma_z.maxwell.ratio_1.bin_4
  value: 0.9715787181635874
  stderr: 0.004192190375439985
- name: density_ratio_z.maxwell.ratio_1.bin_4
  value: 1.1481440077521838
  stderr: 0.006631302635525799
- name: gamma_z.maxwell.ratio_1.bin_5
  value: 0.9604882157356925
  stderr: 0.004165298163340548
- name: density_ratio_z.maxwell.ratio_1.bin_5
  value: 1.0985126291309741
  stderr: 0.010317322630041238
- name: gamma_z.maxwell.ratio_1.bin_6
  value: 0.9486676941426868
  stderr: 0.004139626400510938
- name: density_ratio_z.maxwell.ratio_1.bin_6
  value: 1.06877648974055
  stderr: 0.008301244840203576
- name: gamma_z.maxwell.ratio_1.bin_7
  value: 0.943572874998782
  stderr: 0.004000047378992529
- name: density_ratio_z.maxwell.ratio_1.bin_7
  value: 1.0195150482217985
  stderr: 0.00810362646459652
- name: gamma_z.maxwell.ratio_1.bin_8
  value: 0.937351388052961
  stderr: 0.003785060843592518
- name: density_ratio_z.maxwell.ratio_1.bin_8
  value: 0.9823439257208901
  stderr: 0.006477075379871154
- name: gamma_z.maxwell.ratio_1.bin_9
  value: 0.9308500356290951
  stderr: 0.004865436907142088
- name: density_ratio_z.maxwell.ratio_1.bin_9
  value: 0.9578497549036963
  stderr: 0.006704794503382253
- name: gamma_z.maxwell.ratio_1.bin_10
  value: 0.9320886928723068
  stderr: 0.005398333451722677
- name: density_ratio_z.maxwell.ratio_1.bin_10
  value: 0.9281303654158455
  stderr: 0.0070689255094243935
- name: gamma_z.maxwell.ratio_1.bin_11
  value: 0.923092281382165
  stderr: 0.002666752077532764
- name: density_ratio_z.maxwell.ratio_1.bin_11
  value: 0.9098745770522101
  stderr: 0.00727119301116892
- name: gamma_z.maxwell.ratio_1.bin_12
  value: 0.9178754652087145
  stderr: 0.0022488877398788515
- name: density_ratio_z.maxwell.ratio_1.bin_12
  value: 0.8888852583969996
  stderr: 0.005330363615965983
- name: gamma_z.maxwell.ratio_1.bin_13
  value: 0.9145030543811692
  stderr: 0.003230720454366821
- name: density_ratio_z.maxwell.ratio_1.bin_13
  value: 0.878248461573836
  stderr: 0.0038633317621176743
- name: gamma_z.maxwell.ratio_1.bin_14
  value: 0.9091972047532247
  stderr: 0.003731728064275319
- name: density_ratio_z.maxwell.ratio_1.bin_14
  value: 0.875394930614069
  stderr: 0.005081441707484032
- name: gamma_z.maxwell.ratio_1.bin_15
  value: 0.9071485505808794
  stderr: 0.0036373193279654395
- name: density_ratio_z.maxwell.ratio_1.bin_15
  value: 0.8656416507765249
  stderr: 0.005458438101098608
- name: gamma_z.maxwell.ratio_1.bin_16
  value: 0.9052903477832797
  stderr: 0.003105587326186277
- name: density_ratio_z.maxwell.ratio_1.bin_16
  value: 0.863744257071826
  stderr: 0.0046261347703317164
- name: gamma_z.maxwell.ratio_1.bin_17
  value: 0.907956975355095
  stderr: 0.002920390592528946
- name: density_ratio_z.maxwell.ratio_1.bin_17
  value: 0.8671565613387759
  stderr: 0.005386527081686469
- name: gamma_z.maxwell.ratio_1.bin_18
  value: 0.9099224940150804
  stderr: 0.0030702481489845337
- name: density_ratio_z.maxwell.ratio_1.bin_18
  value: 0.8779395681594594
  stderr: 0.004808899188371292
- name: gamma_z.maxwell.ratio_1.bin_19
  value: 0.9073563839618847
  stderr: 0.0030214361826461826
- name: density_ratio_z.maxwell.ratio_1.bin_19
  value: 0.8909540198748813
  stderr: 0.006151413591134035
- name: gamma_z.maxwell.ratio_1.bin_20
  value: 0.9164769156800058
  stderr: 0.003718399322289721
- name: density_ratio_z.maxwell.ratio_1.bin_20
  value: 0.9061193938388972
  stderr: 0.0067856321206495535
- name: gamma_z.maxwell.ratio_1.bin_21
  value: 0.9251232806620491
  stderr: 0.0033195976398257485
- name: density_ratio_z.maxwell.ratio_1.bin_21
  value: 0.9307261562126707
  stderr: 0.005229171380254178
- name: gamma_z.maxwell.ratio_1.bin_22
  value: 0.9309226743823424
  stderr: 0.0027760940230846945
- name: density_ratio_z.maxwell.ratio_1.bin_22
  value: 0.9528868997836848
  stderr: 0.0070790412412658705
- name: gamma_z.maxwell.ratio_1.bin_23
  value: 0.9420274281428809
  stderr: 0.004324825740951591
- name: density_ratio_z.maxwell.ratio_1.bin_23
  value: 0.9830358112815716
  stderr: 0.009295899506013542
- name: gamma_z.maxwell.ratio_1.bin_24
  value: 0.94931728317623
  stderr: 0.005100964385097964
- name: density_ratio_z.maxwell.ratio_1.bin_24
  value: 1.0116198595095796
  stderr: 0.008711051543465543
- name: gamma_z.maxwell.ratio_1.bin_25
  value: 0.9606840219434024
  stderr: 0.004180963930264335
- name: density_ratio_z.maxwell.ratio_1.bin_25
  value: 1.05342097648021
  stderr: 0.008627623259496122
- name: gamma_z.maxwell.ratio_1.bin_26
  value: 0.9629306525146893
  stderr: 0.003381083013801038
- name: density_ratio_z.maxwell.ratio_1.bin_26
  value: 1.0976937424784254
  stderr: 0.010919659746986273
- name: gamma_z.maxwell.ratio_1.bin_27
  value: 0.9742970105769632
  stderr: 0.0031264458542094023
- name: density_ratio_z.maxwell.ratio_1.bin_27
  value: 1.1365923450908433
  stderr: 0.01219129100857699
- name: gamma_z.maxwell.ratio_1.bin_28
  value: 0.9815421358114091
  stderr: 0.004009221563243846
- name: density_ratio_z.maxwell.ratio_1.bin_28
  value: 1.1841722016205383
  stderr: 0.013900167477090906
- name: gamma_z.maxwell.ratio_1.bin_29
  value: 0.9811824789804447
  stderr: 0.0031841090978813043
- name: density_ratio_z.maxwell.ratio_1.bin_29
  value: 1.2392181553833055
  stderr: 0.011794565786979273
- name: gamma_z.maxwell.ratio_1.bin_30
  value: 0.9855184525998913
  stderr: 0.004064666000885297
- name: density_ratio_z.maxwell.ratio_1.bin_30
  value: 1.297498844073366
  stderr: 0.013365056775844996
- name: gamma_z.maxwell.ratio_1.bin_31
  value: 0.9897504584951344
  stderr: 0.004576995802356907
- name: density_ratio_z.maxwell.ratio_1.bin_31
  value: 1.3246054146335802
  stderr: 0.012708941276456723
- name: gamma_z.maxwell.ratio_5.bin_0
  value: 0.3903426074807115
  stderr: 0.0017212445053958738
- name: density_ratio_z.maxwell.ratio_5.bin_0
  value: 2.1621603253787645
  stderr: 0.015119427598950356
- name: gamma_z.maxwell.ratio_5.bin_1
  value: 0.46034944758844754
  stderr: 0.0019742331579602323
- name: density_ratio_z.maxwell.ratio_5.bin_1
  value: 1.773666134139361
  stderr: 0.012123106996254079
- name: gamma_z.maxwell.ratio_5.bin_2
  value: 0.5531377588609927
  stderr: 0.002637543485848562
- name: density_ratio_z.maxwell.ratio_5.bin_2
  value: 1.445318294651739
  stderr: 0.01330777986933868
- name: gamma_z.maxwell.ratio_5.bin_3
  value: 0.6213987984264877
  stderr: 0.002544803819622393
- name: density_ratio_z.maxwell.ratio_5.bin_3
  value: 1.2689027584645995
  stderr: 0.009329531529255607
- name: gamma_z.maxwell.ratio_5.bin_4
  value: 0.6701665646457321
  stderr: 0.0024942101543129003
- name: density_ratio_z.maxwell.ratio_5.bin_4
  value: 1.1584060002483252
  stderr: 0.00795031744606088
- name: gamma_z.maxwell.ratio_5.bin_5
  value: 0.7099428521602211
  stderr: 0.0026531402005710906
- name: density_ratio_z.maxwell.ratio_5.bin_5
  value: 1.0754441462046982
  stderr: 0.007397204878506137
- name: gamma_z.maxwell.ratio_5.bin_6
  value: 0.7400577149923636
  stderr: 0.00305557439744574
- name: density_ratio_z.maxwell.ratio_5.bin_6
  value: 1.0132639524942915
  stderr: 0.0066163433508290076
- name: gamma_z.maxwell.ratio_5.bin_7
  value: 0.7624512455025569
  stderr: 0.0027284401389859447
- name: density_ratio_z.maxwell.ratio_5.bin_7
  value: 0.9693206842494066
  stderr: 0.006545441757914782
- name: gamma_z.maxwell.ratio_5.bin_8
  value: 0.7822686538024792
  stderr: 0.002455822058647655
- name: density_ratio_z.maxwell.ratio_5.bin_8
  value: 0.9254026636094452
  stderr: 0.007293601862270358
- name: gamma_z.maxwell.ratio_5.bin_9
  value: 0.802635313449262
  stderr: 0.0023941658139430178
- name: density_ratio_z.maxwell.ratio_5.bin_9
  value: 0.8940692630042102
  stderr: 0.006150857990236938
- name: gamma_z.maxwell.ratio_5.bin_10
  value: 0.8148165333304743
  stderr: 0.004053724149911707
- name: density_ratio_z.maxwell.ratio_5.bin_10
  value: 0.8651287019085357
  stderr: 0.00717969290242896
- name: gamma_z.maxwell.ratio_5.bin_11
  value: 0.8240324112016716
  stderr: 0.0035772635465909862
- name: density_ratio_z.maxwell.ratio_5.bin_11
  value: 0.8449025840449723
  stderr: 0.006732269788557003
- name: gamma_z.maxwell.ratio_5.bin_12
  value: 0.8270078680304925
  stderr: 0.0030721163467077486
- name: density_ratio_z.maxwell.ratio_5.bin_12
  value: 0.8303689972918001
  stderr: 0.0046231218775173635
- name: gamma_z.maxwell.ratio_5.bin_13
  value: 0.8349271857789344
  stderr: 0.003970844258284116
- name: density_ratio_z.maxwell.ratio_5.bin_13
  value: 0.8146992477627896
  stderr: 0.004562965855644437
- name: gamma_z.maxwell.ratio_5.bin_14
  value: 0.8366195582323698
  stderr: 0.00406687147352258
- name: density_ratio_z.maxwell.ratio_5.bin_14
  value: 0.8054563436981964
  stderr: 0.0048661825998176315
- name: gamma_z.maxwell.ratio_5.bin_15
  value: 0.8400812350678379
  stderr: 0.0035437177220014634
- name: density_ratio_z.maxwell.ratio_5.bin_15
  value: 0.798253013685742
  stderr: 0.004371150676384254
- name: gamma_z.maxwell.ratio_5.bin_16
  value: 0.8396077138770445
  stderr: 0.003571122955947092
- name: density_ratio_z.maxwell.ratio_5.bin_16
  value: 0.799948498673582
  stderr: 0.0025171934186253254
- name: gamma_z.maxwell.ratio_5.bin_17
  value: 0.8375501621709216
  stderr: 0.0035446173939384863
- name: density_ratio_z.maxwell.ratio_5.bin_17
  value: 0.8055631244503646
  stderr: 0.0036754285809711827
- name: gamma_z.maxwell.ratio_5.bin_18
  value: 0.835837095802774
  stderr: 0.0028193954401073613
- name: density_ratio_z.maxwell.ratio_5.bin_18
  value: 0.8100118688991413
  stderr: 0.0038119068478717016
- name: gamma_z.maxwell.ratio_5.bin_19
  value: 0.8316500611328805
  stderr: 0.0033169929443256814
- name: density_ratio_z.maxwell.ratio_5.bin_19
  value: 0.8206189664910447
  stderr: 0.0038900067610967686
- name: gamma_z.maxwell.ratio_5.bin_20
  value: 0.8210332657883682
  stderr: 0.0034726008894820936
- name: density_ratio_z.maxwell.ratio_5.bin_20
  value: 0.842777862330871
  stderr: 0.005914201438021998
- name: gamma_z.maxwell.ratio_5.bin_21
  value: 0.8135823867874892
  stderr: 0.002032490553957634
- name: density_ratio_z.maxwell.ratio_5.bin_21
  value: 0.861006522440896
  stderr: 0.007279471080119211
- name: gamma_z.maxwell.ratio_5.bin_22
  value: 0.8027801502705745
  stderr: 0.002497142423214798
- name: density_ratio_z.maxwell.ratio_5.bin_22
  value: 0.8824058386737542
  stderr: 0.007755296242895226
- name: gamma_z.maxwell.ratio_5.bin_23
  value: 0.7877675048934945
  stderr: 0.0031670140194294673
- name: density_ratio_z.maxwell.ratio_5.bin_23
  value: 0.9173791920311744
  stderr: 0.006795527108825644
- name: gamma_z.maxwell.ratio_5.bin_24
  value: 0.7697892520828417
  stderr: 0.003258496676399136
- name: density_ratio_z.maxwell.ratio_5.bin_24
  value: 0.9553854451723345
  stderr: 0.006096194308462837
- name: gamma_z.maxwell.ratio_5.bin_25
  value: 0.7422848380942672
  stderr: 0.0024665847600124063
- name: density_ratio_z.maxwell.ratio_5.bin_25
  value: 1.012801689529736
  stderr: 0.007671708073026553
- name: gamma_z.maxwell.ratio_5.bin_26
  value: 0.7086210466669678
  stderr: 0.0026413361729237203
- name: density_ratio_z.maxwell.ratio_5.bin_26
  value: 1.0806678644133336
  stderr: 0.008802519311130946
- name: gamma_z.maxwell.ratio_5.bin_27
  value: 0.6656930578607614
  stderr: 0.002977915178855106
- name: density_ratio_z.maxwell.ratio_5.bin_27
  value: 1.1610836691246176
  stderr: 0.007818013046238165
- name: gamma_z.maxwell.ratio_5.bin_28
  value: 0.6165910323192507
  stderr: 0.002720370833096411
- name: density_ratio_z.maxwell.ratio_5.bin_28
  value: 1.2754670791295302
  stderr: 0.007295585639415223
- name: gamma_z.maxwell.ratio_5.bin_29
  value: 0.5493092010206175
  stderr: 0.002812528425540804
- name: density_ratio_z.maxwell.ratio_5.bin_29
  value: 1.4552065510244485
  stderr: 0.01048683942542212
- name: gamma_z.maxwell.ratio_5.bin_30
  value: 0.4549989761178306
  stderr: 0.002120755691851162
- name: density_ratio_z.maxwell.ratio_5.bin_30
  value: 1.7826933123808086
  stderr: 0.014500286149383167
- name: gamma_z.maxwell.ratio_5.bin_31
  value: 0.38326126050357545
  stderr: 0.0019854959839800427
- name: density_ratio_z.maxwell.ratio_5.bin_31
  value: 2.1873114425492095
  stderr: 0.01809979293071755
- name: gamma_z.maxwell.ratio_25.bin_0
  value: 0.1602278228780636
  stderr: 0.0005446310263677303
- name: density_ratio_z.maxwell.ratio_25.bin_0
  value: 3.4708089445166697
  stderr: 0.022151167433517402
- name: gamma_z.maxwell.ratio_25.bin_1
  value: 0.2484911106826052
  stderr: 0.0010522110980994118
- name: density_ratio_z.maxwell.ratio_25.bin_1
  value: 2.070087251113264
  stderr: 0.010380767477106959
- name: gamma_z.maxwell.ratio_25.bin_2
  value: 0.3601219363857955
  stderr: 0.0013921197764542284
- name: density_ratio_z.maxwell.ratio_25.bin_2
  value: 1.4793577408340826
  stderr: 0.007567895457236764
- name: gamma_z.maxwell.ratio_25.bin_3
  value: 0.4404869814971577
  stderr: 0.0021733311048900725
- name: density_ratio_z.maxwell.ratio_25.bin_3
  value: 1.2574255739829405
  stderr: 0.009520678791302667
- name: gamma_z.maxwell.ratio_25.bin_4
  value: 0.5104311545686112
  stderr: 0.0022068319591854835
- name: density_ratio_z.maxwell.ratio_25.bin_4
  value: 1.1121700379638555
  stderr: 0.00871749820797541
- name: gamma_z.maxwell.ratio_25.bin_5
  value: 0.5700432587090905
  stderr: 0.0022565787735430677
- name: density_ratio_z.maxwell.ratio_25.bin_5
  value: 1.012919440173827
  stderr: 0.008087712465714452
- name: gamma_z.maxwell.ratio_25.bin_6
  value: 0.6180169395116463
  stderr: 0.002397022667743391
- name: density_ratio_z.maxwell.ratio_25.bin_6
  value: 0.9394697088853683
  stderr: 0.006561820667705676
- name: gamma_z.maxwell.ratio_25.bin_7
  value: 0.6596838504376615
  stderr: 0.0020416280845665267
- name: density_ratio_z.maxwell.ratio_25.bin_7
  value: 0.8865375632946849
  stderr: 0.006065135122349068
- name: gamma_z.maxwell.ratio_25.bin_8
  value: 0.6915046683405615
  stderr: 0.0018197885121916588
- name: density_ratio_z.maxwell.ratio_25.bin_8
  value: 0.8476570634148957
  stderr: 0.005728564322655559
- name: gamma_z.maxwell.ratio_25.bin_9
  value: 0.7205580217294075
  stderr: 0.0026106731644704763
- name: density_ratio_z.maxwell.ratio_25.bin_9
  value: 0.8116672058821266
  stderr: 0.004141894178302033
- name: gamma_z.maxwell.ratio_25.bin_10
  value: 0.7426296265259338
  stderr: 0.0030421453249985936
- name: density_ratio_z.maxwell.ratio_25.bin_10
  value: 0.7814687278631584
  stderr: 0.005010153314288671
- name: gamma_z.maxwell.ratio_25.bin_11
  value: 0.7614033258062186
  stderr: 0.0029932523129285967
- name: density_ratio_z.maxwell.ratio_25.bin_11
  value: 0.760225404932772
  stderr: 0.0033205462252205837
- name: gamma_z.maxwell.ratio_25.bin_12
  value: 0.7708921875384036
  stderr: 0.003422112696895062
- name: density_ratio_z.maxwell.ratio_25.bin_12
  value: 0.7442583307571349
  stderr: 0.0034048097057304307
- name: gamma_z.maxwell.ratio_25.bin_13
  value: 0.7792507702134516
  stderr: 0.003520823551829494
- name: density_ratio_z.maxwell.ratio_25.bin_13
  value: 0.7325225696824161
  stderr: 0.00374749059049784
- name: gamma_z.maxwell.ratio_25.bin_14
  value: 0.7806645443155595
  stderr: 0.0026160387021077207
- name: density_ratio_z.maxwell.ratio_25.bin_14
  value: 0.7303361561493223
  stderr: 0.003550274644428175
- name: gamma_z.maxwell.ratio_25.bin_15
  value: 0.7872635952686552
  stderr: 0.002463491892795112
- name: density_ratio_z.maxwell.ratio_25.bin_15
  value: 0.7234397713142269
  stderr: 0.003199762619088386
- name: gamma_z.maxwell.ratio_25.bin_16
  value: 0.7885915113392948
  stderr: 0.0025373561551666527
- name: density_ratio_z.maxwell.ratio_25.bin_16
  value: 0.7189935218832474
  stderr: 0.0036479273533866763
- name: gamma_z.maxwell.ratio_25.bin_17
  value: 0.7860284546020744
  stderr: 0.0027137795269742125
- name: density_ratio_z.maxwell.ratio_25.bin_17
  value: 0.7258421420012068
  stderr: 0.003672060684869264
- name: gamma_z.maxwell.ratio_25.bin_18
  value: 0.7798585286418129
  stderr: 0.0017932789093872798
- name: density_ratio_z.maxwell.ratio_25.bin_18
  value: 0.7310664382672805
  stderr: 0.0037278632788041344
- name: gamma_z.maxwell.ratio_25.bin_19
  value: 0.7741318270792029
  stderr: 0.003156818858101258
- name: density_ratio_z.maxwell.ratio_25.bin_19
  value: 0.7376192585055122
  stderr: 0.0046940214300588085
- name: gamma_z.maxwell.ratio_25.bin_20
  value: 0.7614373551744575
  stderr: 0.00275528669261051
- name: density_ratio_z.maxwell.ratio_25.bin_20
  value: 0.7557268401616372
  stderr: 0.0036732733604917162
- name: gamma_z.maxwell.ratio_25.bin_21
  value: 0.7442854635289077
  stderr: 0.003188378502077412
- name: density_ratio_z.maxwell.ratio_25.bin_21
  value: 0.7778956605184828
  stderr: 0.005909374571962498
- name: gamma_z.maxwell.ratio_25.bin_22
  value: 0.7200027761228583
  stderr: 0.0030817906934099406
- name: density_ratio_z.maxwell.ratio_25.bin_22
  value: 0.802185071957684
  stderr: 0.006266691505291937
- name: gamma_z.maxwell.ratio_25.bin_23
  value: 0.6902185001816562
  stderr: 0.002903297158607296
- name: density_ratio_z.maxwell.ratio_25.bin_23
  value: 0.8409900829502401
  stderr: 0.005725263669167215
- name: gamma_z.maxwell.ratio_25.bin_24
  value: 0.6574284505323638
  stderr: 0.0031598194326135733
- name: density_ratio_z.maxwell.ratio_25.bin_24
  value: 0.8767652290072669
  stderr: 0.0069313448605766975
- name: gamma_z.maxwell.ratio_25.bin_25
  value: 0.6194751333945345
  stderr: 0.002373053529666481
- name: density_ratio_z.maxwell.ratio_25.bin_25
  value: 0.9267553187636804
  stderr: 0.005648727773163859
- name: gamma_z.maxwell.ratio_25.bin_26
  value: 0.5688732361076242
  stderr: 0.0022800026210673522
- name: density_ratio_z.maxwell.ratio_25.bin_26
  value: 0.9948657079560087
  stderr: 0.005778004618035487
- name: gamma_z.maxwell.ratio_25.bin_27
  value: 0.510656137064651
  stderr: 0.0018232384138695996
- name: density_ratio_z.maxwell.ratio_25.bin_27
  value: 1.0959211135368823
  stderr: 0.00540598432981635
- name: gamma_z.maxwell.ratio_25.bin_28
  value: 0.44266912419708443
  stderr: 0.0013423557544828433
- name: density_ratio_z.maxwell.ratio_25.bin_28
  value: 1.2400859849038548
  stderr: 0.004436542071644587
- name: gamma_z.maxwell.ratio_25.bin_29
  value: 0.3593448808455848
  stderr: 0.001673533043973964
- name: density_ratio_z.maxwell.ratio_25.bin_29
  value: 1.4671705566594286
  stderr: 0.010577016462164185
- name: gamma_z.maxwell.ratio_25.bin_30
  value: 0.24620581366218947
  stderr: 0.0009109767546623947
- name: density_ratio_z.maxwell.ratio_25.bin_30
  value: 2.0549764878580246
  stderr: 0.011609559447479524
- name: gamma_z.maxwell.ratio_25.bin_31
  value: 0.1612006938765416
  stderr: 0.0008656301698122955
- name: density_ratio_z.maxwell.ratio_25.bin_31
  value: 3.392020474043815
  stderr: 0.027421414870078726
