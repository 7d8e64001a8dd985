target: height
quality: paper
seed: 1360080562164272678
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+fef48ebe6ea3.src-e950daf99cd5ea3d
replicas: 16
scene: paper/scenes/height.yaml
overrides:
- seed=1360080562164272678
geometry:
  energy_ratios:
  - 1.0
  - 5.0
  - 25.0
  heights:
  - 16.0
  - 32.0
  - 64.0
  - 128.0
  lx: 48.0
statistics:
- name: cooling_gamma_garzo_dufty
  value: 0.8778930438040193
  stderr: 0.0
  headline: true
- name: centre_gamma.lz_16.ratio_1
  value: 0.9078126142680845
  stderr: 0.0028732242659775054
  headline: true
- name: bulk_gamma.lz_16.ratio_1
  value: 0.9086499082386842
  stderr: 0.0025586207453962015
  headline: true
- name: heavy_share_of_central_half.lz_16.ratio_1
  value: 0.5082535610614984
  stderr: 0.0004256181275797739
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_16.ratio_1
  value: 0.008253561061498438
  stderr: 0.0004256181275797739
- name: stationarity_z.centre_gamma.lz_16.ratio_1
  value: -1.034480080816961
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_16.ratio_1
  value: -0.3240899578136172
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_16.ratio_1
  value: 1.8550692540044837
  stderr: 1.0
- name: centre_gamma.lz_16.ratio_5
  value: 0.7201187710549614
  stderr: 0.0023486403554581745
  headline: true
- name: bulk_gamma.lz_16.ratio_5
  value: 0.7018319253785237
  stderr: 0.001591886133600751
  headline: true
- name: heavy_share_of_central_half.lz_16.ratio_5
  value: 0.5379108448751301
  stderr: 0.0005510280300532744
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_16.ratio_5
  value: 0.03791084487513008
  stderr: 0.0005510280300532744
- name: stationarity_z.centre_gamma.lz_16.ratio_5
  value: -0.5143170527250682
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_16.ratio_5
  value: -0.20721567348816805
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_16.ratio_5
  value: 0.9865001693589758
  stderr: 1.0
- name: centre_gamma.lz_16.ratio_25
  value: 0.6050763466871723
  stderr: 0.002005468497447392
  headline: true
- name: bulk_gamma.lz_16.ratio_25
  value: 0.5793247292739029
  stderr: 0.0017555768189911481
  headline: true
- name: heavy_share_of_central_half.lz_16.ratio_25
  value: 0.5723562886164464
  stderr: 0.0005298286170426778
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_16.ratio_25
  value: 0.07235628861644638
  stderr: 0.0005298286170426778
- name: stationarity_z.centre_gamma.lz_16.ratio_25
  value: -2.100662098417196
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_16.ratio_25
  value: -1.665500108437435
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_16.ratio_25
  value: -1.437931658448366
  stderr: 1.0
- name: centre_gamma_spread.lz_16.ratio_25_minus_ratio_1
  value: -0.3027362675809122
  stderr: 0.00350390090853835
  headline: true
- name: centre_gamma.lz_32.ratio_1
  value: 0.9029412877644598
  stderr: 0.002877966563990059
  headline: true
- name: bulk_gamma.lz_32.ratio_1
  value: 0.9082913540949262
  stderr: 0.0019410008794279788
  headline: true
- name: heavy_share_of_central_half.lz_32.ratio_1
  value: 0.5260423415753053
  stderr: 0.0005172466099932807
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_32.ratio_1
  value: 0.026042341575305272
  stderr: 0.0005172466099932807
- name: stationarity_z.centre_gamma.lz_32.ratio_1
  value: 0.333436515939747
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_32.ratio_1
  value: 1.318492391216254
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_32.ratio_1
  value: -1.5468041364405636
  stderr: 1.0
- name: centre_gamma.lz_32.ratio_5
  value: 0.8380708780785737
  stderr: 0.002102507044226065
  headline: true
- name: bulk_gamma.lz_32.ratio_5
  value: 0.8211570963113547
  stderr: 0.0015755072179180548
  headline: true
- name: heavy_share_of_central_half.lz_32.ratio_5
  value: 0.5429961799906196
  stderr: 0.0005014905928421234
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_32.ratio_5
  value: 0.042996179990619554
  stderr: 0.0005014905928421234
- name: stationarity_z.centre_gamma.lz_32.ratio_5
  value: 2.8578031280328795
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_32.ratio_5
  value: 0.9038731239935963
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_32.ratio_5
  value: 0.7144170689263947
  stderr: 1.0
- name: centre_gamma.lz_32.ratio_25
  value: 0.783213188472825
  stderr: 0.0023984297710901922
  headline: true
- name: bulk_gamma.lz_32.ratio_25
  value: 0.757492218264118
  stderr: 0.0012864151512215019
  headline: true
- name: heavy_share_of_central_half.lz_32.ratio_25
  value: 0.5645436508574009
  stderr: 0.0006589886364329188
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_32.ratio_25
  value: 0.06454365085740088
  stderr: 0.0006589886364329188
- name: stationarity_z.centre_gamma.lz_32.ratio_25
  value: -0.3542994003986074
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_32.ratio_25
  value: -0.48047488504797486
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_32.ratio_25
  value: 0.4336666518106824
  stderr: 1.0
- name: centre_gamma_spread.lz_32.ratio_25_minus_ratio_1
  value: -0.11972809929163486
  stderr: 0.0037463524807866784
  headline: true
- name: centre_gamma.lz_64.ratio_1
  value: 0.8712861929678581
  stderr: 0.0030064678865226145
  headline: true
- name: bulk_gamma.lz_64.ratio_1
  value: 0.9171915477303302
  stderr: 0.001919791022659819
  headline: true
- name: heavy_share_of_central_half.lz_64.ratio_1
  value: 0.5565994995984203
  stderr: 0.00046731325152280905
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_64.ratio_1
  value: 0.056599499598420255
  stderr: 0.00046731325152280905
- name: stationarity_z.centre_gamma.lz_64.ratio_1
  value: 0.290252775264155
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_64.ratio_1
  value: -0.38166661483023645
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_64.ratio_1
  value: -0.21974466984157834
  stderr: 1.0
- name: centre_gamma.lz_64.ratio_5
  value: 0.8485400107411233
  stderr: 0.0019362916765251112
  headline: true
- name: bulk_gamma.lz_64.ratio_5
  value: 0.870018286610847
  stderr: 0.001681709843761424
  headline: true
- name: heavy_share_of_central_half.lz_64.ratio_5
  value: 0.5635390135258059
  stderr: 0.00033287014380383676
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_64.ratio_5
  value: 0.06353901352580593
  stderr: 0.00033287014380383676
- name: stationarity_z.centre_gamma.lz_64.ratio_5
  value: 0.42924932501770835
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_64.ratio_5
  value: 1.4873566278751795
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_64.ratio_5
  value: 0.16603721645649203
  stderr: 1.0
- name: centre_gamma.lz_64.ratio_25
  value: 0.8233823407195697
  stderr: 0.0022489406282475543
  headline: true
- name: bulk_gamma.lz_64.ratio_25
  value: 0.818171331271233
  stderr: 0.0013073870675890144
  headline: true
- name: heavy_share_of_central_half.lz_64.ratio_25
  value: 0.5729358285704195
  stderr: 0.0006898859223664326
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_64.ratio_25
  value: 0.07293582857041947
  stderr: 0.0006898859223664326
- name: stationarity_z.centre_gamma.lz_64.ratio_25
  value: 2.3045957762705704
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_64.ratio_25
  value: 0.9078889801287836
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_64.ratio_25
  value: -0.30894018438481174
  stderr: 1.0
- name: centre_gamma_spread.lz_64.ratio_25_minus_ratio_1
  value: -0.047903852248288414
  stderr: 0.0037545416633823978
  headline: true
- name: centre_gamma.lz_128.ratio_1
  value: 0.9462025167584532
  stderr: 0.01177400585579747
  headline: true
- name: bulk_gamma.lz_128.ratio_1
  value: 1.0895575327490103
  stderr: 0.009186699524755131
  headline: true
- name: heavy_share_of_central_half.lz_128.ratio_1
  value: 0.5633581765845307
  stderr: 0.0004265542814649295
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_128.ratio_1
  value: 0.06335817658453069
  stderr: 0.0004265542814649295
- name: stationarity_z.centre_gamma.lz_128.ratio_1
  value: -0.8341820181164427
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_128.ratio_1
  value: 0.3140491216557842
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_128.ratio_1
  value: -0.5338152917682705
  stderr: 1.0
- name: centre_gamma.lz_128.ratio_5
  value: 0.9563915570000601
  stderr: 0.015289350710401732
  headline: true
- name: bulk_gamma.lz_128.ratio_5
  value: 1.080306554099606
  stderr: 0.013095367921167193
  headline: true
- name: heavy_share_of_central_half.lz_128.ratio_5
  value: 0.5670375265340264
  stderr: 0.00031711907183253556
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_128.ratio_5
  value: 0.06703752653402639
  stderr: 0.00031711907183253556
- name: stationarity_z.centre_gamma.lz_128.ratio_5
  value: 1.7621776005034655
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_128.ratio_5
  value: 0.6240363661489844
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_128.ratio_5
  value: 0.23243185767355165
  stderr: 1.0
- name: centre_gamma.lz_128.ratio_25
  value: 0.902112530546686
  stderr: 0.019746757107229743
  headline: true
- name: bulk_gamma.lz_128.ratio_25
  value: 1.0080667595799748
  stderr: 0.01682460440491735
  headline: true
- name: heavy_share_of_central_half.lz_128.ratio_25
  value: 0.5753446597248719
  stderr: 0.0006971957291299406
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_128.ratio_25
  value: 0.07534465972487192
  stderr: 0.0006971957291299406
- name: stationarity_z.centre_gamma.lz_128.ratio_25
  value: -0.009457999790082263
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_128.ratio_25
  value: -0.34940761008330345
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_128.ratio_25
  value: -0.5293508767020525
  stderr: 1.0
- name: centre_gamma_spread.lz_128.ratio_25_minus_ratio_1
  value: -0.044089986211767185
  stderr: 0.0229904682454334
  headline: true
