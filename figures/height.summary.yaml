target: height
quality: paper
seed: 2007103205
seeds: PCG64Mcg seeded with SplitMix64(base, case, point, replica); one stream per replica
code_version: 0.1.0+4ee760bf5692.src-d47a5c426226074f
replicas: 16
statistics:
- name: cooling_gamma_garzo_dufty
  value: 0.8778930438040193
  stderr: 0.0
  headline: true
- name: centre_gamma.lz_16.ratio_1
  value: 0.907129967697418
  stderr: 0.0021866817742909363
  headline: true
- name: bulk_gamma.lz_16.ratio_1
  value: 0.9070318758413923
  stderr: 0.0018143547240925817
  headline: true
- name: heavy_share_in_central_half.lz_16.ratio_1
  value: 0.5079278701425368
  stderr: 0.000502284220380643
  headline: true
- name: stationarity_z.centre_gamma.lz_16.ratio_1
  value: 0.38029234471591494
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_16.ratio_1
  value: 0.33114108154343774
  stderr: 1.0
- name: stationarity_z.heavy_share_in_central_half.lz_16.ratio_1
  value: 0.7170018730624654
  stderr: 1.0
- name: centre_gamma.lz_16.ratio_5
  value: 0.7176601138977512
  stderr: 0.002709851080942336
  headline: true
- name: bulk_gamma.lz_16.ratio_5
  value: 0.7022370409669197
  stderr: 0.0025696702462262443
  headline: true
- name: heavy_share_in_central_half.lz_16.ratio_5
  value: 0.5383500577604978
  stderr: 0.000481094421172934
  headline: true
- name: stationarity_z.centre_gamma.lz_16.ratio_5
  value: -0.3114117037831109
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_16.ratio_5
  value: 0.19503096204060102
  stderr: 1.0
- name: stationarity_z.heavy_share_in_central_half.lz_16.ratio_5
  value: -0.8375439795044973
  stderr: 1.0
- name: centre_gamma.lz_16.ratio_25
  value: 0.6020207434647822
  stderr: 0.0014163527079244917
  headline: true
- name: bulk_gamma.lz_16.ratio_25
  value: 0.5774025993737294
  stderr: 0.0011374579975950018
  headline: true
- name: heavy_share_in_central_half.lz_16.ratio_25
  value: 0.5722049074442798
  stderr: 0.0006045763812432847
  headline: true
- name: stationarity_z.centre_gamma.lz_16.ratio_25
  value: -0.6584789681496596
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_16.ratio_25
  value: 0.21910546864116545
  stderr: 1.0
- name: stationarity_z.heavy_share_in_central_half.lz_16.ratio_25
  value: -0.4519793141157713
  stderr: 1.0
- name: centre_gamma_spread.lz_16.ratio_25_minus_ratio_1
  value: -0.30510922423263587
  stderr: 0.0026053084606743205
  headline: true
- name: centre_gamma.lz_32.ratio_1
  value: 0.901743032629458
  stderr: 0.0018969635688863157
  headline: true
- name: bulk_gamma.lz_32.ratio_1
  value: 0.9092806261748771
  stderr: 0.0012161468236111146
  headline: true
- name: heavy_share_in_central_half.lz_32.ratio_1
  value: 0.5249735007668656
  stderr: 0.0005335090213585356
  headline: true
- name: stationarity_z.centre_gamma.lz_32.ratio_1
  value: 2.384720173353828
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_32.ratio_1
  value: 1.5240097113555686
  stderr: 1.0
- name: stationarity_z.heavy_share_in_central_half.lz_32.ratio_1
  value: -1.4550667842112652
  stderr: 1.0
- name: centre_gamma.lz_32.ratio_5
  value: 0.8350687658730311
  stderr: 0.002673188752941339
  headline: true
- name: bulk_gamma.lz_32.ratio_5
  value: 0.8194780541323727
  stderr: 0.001733582546718497
  headline: true
- name: heavy_share_in_central_half.lz_32.ratio_5
  value: 0.5424149848528114
  stderr: 0.0006723388441318726
  headline: true
- name: stationarity_z.centre_gamma.lz_32.ratio_5
  value: 0.32015939912544944
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_32.ratio_5
  value: -0.050078218402322884
  stderr: 1.0
- name: stationarity_z.heavy_share_in_central_half.lz_32.ratio_5
  value: 0.2033263605631808
  stderr: 1.0
- name: centre_gamma.lz_32.ratio_25
  value: 0.7891294218927232
  stderr: 0.0015845995265198784
  headline: true
- name: bulk_gamma.lz_32.ratio_25
  value: 0.7622340553268366
  stderr: 0.0017006945597747114
  headline: true
- name: heavy_share_in_central_half.lz_32.ratio_25
  value: 0.562841037686891
  stderr: 0.00034159627035988785
  headline: true
- name: stationarity_z.centre_gamma.lz_32.ratio_25
  value: 1.4864139713615603
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_32.ratio_25
  value: 1.355478622441488
  stderr: 1.0
- name: stationarity_z.heavy_share_in_central_half.lz_32.ratio_25
  value: 0.5632363163382158
  stderr: 1.0
- name: centre_gamma_spread.lz_32.ratio_25_minus_ratio_1
  value: -0.11261361073673481
  stderr: 0.002471725397597583
  headline: true
- name: centre_gamma.lz_64.ratio_1
  value: 0.877021501238521
  stderr: 0.002408120877554869
  headline: true
- name: bulk_gamma.lz_64.ratio_1
  value: 0.919123478988603
  stderr: 0.0019294379170202297
  headline: true
- name: heavy_share_in_central_half.lz_64.ratio_1
  value: 0.5551745787507272
  stderr: 0.0005590079968272274
  headline: true
- name: stationarity_z.centre_gamma.lz_64.ratio_1
  value: -3.118833345627364
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_64.ratio_1
  value: -0.9554041980717782
  stderr: 1.0
- name: stationarity_z.heavy_share_in_central_half.lz_64.ratio_1
  value: -0.37384249569858724
  stderr: 1.0
- name: centre_gamma.lz_64.ratio_5
  value: 0.8518370184342705
  stderr: 0.0029978796437662224
  headline: true
- name: bulk_gamma.lz_64.ratio_5
  value: 0.868409000208656
  stderr: 0.001585891708910552
  headline: true
- name: heavy_share_in_central_half.lz_64.ratio_5
  value: 0.5638243533259351
  stderr: 0.0005070495253357743
  headline: true
- name: stationarity_z.centre_gamma.lz_64.ratio_5
  value: 0.042503286356824405
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_64.ratio_5
  value: 0.18903575043334636
  stderr: 1.0
- name: stationarity_z.heavy_share_in_central_half.lz_64.ratio_5
  value: -0.30327876175107
  stderr: 1.0
- name: centre_gamma.lz_64.ratio_25
  value: 0.8255620837798161
  stderr: 0.003216772511267994
  headline: true
- name: bulk_gamma.lz_64.ratio_25
  value: 0.8166762360480464
  stderr: 0.001510659410200377
  headline: true
- name: heavy_share_in_central_half.lz_64.ratio_25
  value: 0.5731738762650433
  stderr: 0.0005031274138499966
  headline: true
- name: stationarity_z.centre_gamma.lz_64.ratio_25
  value: -1.3943864040467229
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_64.ratio_25
  value: -2.5018067708104166
  stderr: 1.0
- name: stationarity_z.heavy_share_in_central_half.lz_64.ratio_25
  value: 0.02919586526031118
  stderr: 1.0
- name: centre_gamma_spread.lz_64.ratio_25_minus_ratio_1
  value: -0.05145941745870486
  stderr: 0.004018292118570405
  headline: true
- name: centre_gamma.lz_128.ratio_1
  value: 0.9612858892106095
  stderr: 0.010258563340665881
  headline: true
- name: bulk_gamma.lz_128.ratio_1
  value: 1.0786054583012339
  stderr: 0.008110669767123591
  headline: true
- name: heavy_share_in_central_half.lz_128.ratio_1
  value: 0.5635346080311607
  stderr: 0.0003600186261118841
  headline: true
- name: stationarity_z.centre_gamma.lz_128.ratio_1
  value: -0.4069580349915483
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_128.ratio_1
  value: -0.7923602673249258
  stderr: 1.0
- name: stationarity_z.heavy_share_in_central_half.lz_128.ratio_1
  value: 0.07343574481209342
  stderr: 1.0
- name: centre_gamma.lz_128.ratio_5
  value: 0.9677623702514153
  stderr: 0.01094015259644801
  headline: true
- name: bulk_gamma.lz_128.ratio_5
  value: 1.0919712965045605
  stderr: 0.01180201044447973
  headline: true
- name: heavy_share_in_central_half.lz_128.ratio_5
  value: 0.5673676080353549
  stderr: 0.00033111246953068885
  headline: true
- name: stationarity_z.centre_gamma.lz_128.ratio_5
  value: -1.4239221643426727
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_128.ratio_5
  value: -1.5777280549248747
  stderr: 1.0
- name: stationarity_z.heavy_share_in_central_half.lz_128.ratio_5
  value: 0.054693900685291064
  stderr: 1.0
- name: centre_gamma.lz_128.ratio_25
  value: 0.9283017127497317
  stderr: 0.011830079341996846
  headline: true
- name: bulk_gamma.lz_128.ratio_25
  value: 1.0428897596532345
  stderr: 0.010051361118719727
  headline: true
- name: heavy_share_in_central_half.lz_128.ratio_25
  value: 0.5773119159777854
  stderr: 0.0008446691561783438
  headline: true
- name: stationarity_z.centre_gamma.lz_128.ratio_25
  value: 1.736425577983615
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_128.ratio_25
  value: 2.5399618083734876
  stderr: 1.0
- name: stationarity_z.heavy_share_in_central_half.lz_128.ratio_25
  value: 0.9970673201714525
  stderr: 1.0
- name: centre_gamma_spread.lz_128.ratio_25_minus_ratio_1
  value: -0.03298417646087781
  stderr: 0.015658508838723897
  headline: true
