target: height
quality: paper
seed: 14080827334227581564
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+fef48ebe6ea3.src-e950daf99cd5ea3d
replicas: 16
scene: paper/scenes/height.yaml
overrides:
- seed=14080827334227581564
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
  value: 0.9114573028942746
  stderr: 0.0020027923276625223
  headline: true
- name: bulk_gamma.lz_16.ratio_1
  value: 0.9115138068373206
  stderr: 0.0017374781966825064
  headline: true
- name: heavy_share_of_central_half.lz_16.ratio_1
  value: 0.508308222724599
  stderr: 0.0003726690676536005
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_16.ratio_1
  value: 0.008308222724598968
  stderr: 0.0003726690676536005
- name: stationarity_z.centre_gamma.lz_16.ratio_1
  value: -0.1819680799494166
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_16.ratio_1
  value: -0.11218797695032998
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_16.ratio_1
  value: 0.4177444733357293
  stderr: 1.0
- name: centre_gamma.lz_16.ratio_5
  value: 0.720307571338082
  stderr: 0.0011380510362671813
  headline: true
- name: bulk_gamma.lz_16.ratio_5
  value: 0.7043686634764267
  stderr: 0.00105991508078633
  headline: true
- name: heavy_share_of_central_half.lz_16.ratio_5
  value: 0.5378312277957589
  stderr: 0.00044744254076608023
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_16.ratio_5
  value: 0.03783122779575887
  stderr: 0.00044744254076608023
- name: stationarity_z.centre_gamma.lz_16.ratio_5
  value: -0.7022698620604584
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_16.ratio_5
  value: -0.6619915749185716
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_16.ratio_5
  value: 1.0055402230390462
  stderr: 1.0
- name: centre_gamma.lz_16.ratio_25
  value: 0.6048396268779928
  stderr: 0.002315712636228845
  headline: true
- name: bulk_gamma.lz_16.ratio_25
  value: 0.5800674972401042
  stderr: 0.001912082365811929
  headline: true
- name: heavy_share_of_central_half.lz_16.ratio_25
  value: 0.5723761629865698
  stderr: 0.000449686505663119
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_16.ratio_25
  value: 0.07237616298656979
  stderr: 0.000449686505663119
- name: stationarity_z.centre_gamma.lz_16.ratio_25
  value: 0.4637581166188383
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_16.ratio_25
  value: 0.6814975563446247
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_16.ratio_25
  value: 2.0701942441246377
  stderr: 1.0
- name: centre_gamma_spread.lz_16.ratio_25_minus_ratio_1
  value: -0.30661767601628187
  stderr: 0.003061650228444427
  headline: true
- name: centre_gamma.lz_32.ratio_1
  value: 0.8983635610343167
  stderr: 0.0026835683767158294
  headline: true
- name: bulk_gamma.lz_32.ratio_1
  value: 0.9071396915031837
  stderr: 0.001469693291094204
  headline: true
- name: heavy_share_of_central_half.lz_32.ratio_1
  value: 0.524502307371396
  stderr: 0.0006493900065885504
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_32.ratio_1
  value: 0.024502307371396026
  stderr: 0.0006493900065885504
- name: stationarity_z.centre_gamma.lz_32.ratio_1
  value: -1.0283777325370054
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_32.ratio_1
  value: -2.512113572977732
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_32.ratio_1
  value: -0.8874873740314825
  stderr: 1.0
- name: centre_gamma.lz_32.ratio_5
  value: 0.8350759926398652
  stderr: 0.0016370148423138903
  headline: true
- name: bulk_gamma.lz_32.ratio_5
  value: 0.819464148163603
  stderr: 0.0013731119021614545
  headline: true
- name: heavy_share_of_central_half.lz_32.ratio_5
  value: 0.5434535514867581
  stderr: 0.0006841641643896554
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_32.ratio_5
  value: 0.04345355148675811
  stderr: 0.0006841641643896554
- name: stationarity_z.centre_gamma.lz_32.ratio_5
  value: 2.1654476505729097
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_32.ratio_5
  value: 1.1170117988491566
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_32.ratio_5
  value: -0.020289644106234128
  stderr: 1.0
- name: centre_gamma.lz_32.ratio_25
  value: 0.7844384648430168
  stderr: 0.0019275580456118396
  headline: true
- name: bulk_gamma.lz_32.ratio_25
  value: 0.7584247471486322
  stderr: 0.0007402239264406163
  headline: true
- name: heavy_share_of_central_half.lz_32.ratio_25
  value: 0.5643338704151603
  stderr: 0.0005956860881776473
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_32.ratio_25
  value: 0.06433387041516025
  stderr: 0.0005956860881776473
- name: stationarity_z.centre_gamma.lz_32.ratio_25
  value: 0.5121538308703861
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_32.ratio_25
  value: -0.7789771767265135
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_32.ratio_25
  value: 0.04974719982113266
  stderr: 1.0
- name: centre_gamma_spread.lz_32.ratio_25_minus_ratio_1
  value: -0.11392509619129987
  stderr: 0.003304091289857495
  headline: true
- name: centre_gamma.lz_64.ratio_1
  value: 0.8766617040513046
  stderr: 0.0021681589539401707
  headline: true
- name: bulk_gamma.lz_64.ratio_1
  value: 0.9182273710534586
  stderr: 0.0015635618819283424
  headline: true
- name: heavy_share_of_central_half.lz_64.ratio_1
  value: 0.5555036853698632
  stderr: 0.000482668921824407
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_64.ratio_1
  value: 0.055503685369863165
  stderr: 0.000482668921824407
- name: stationarity_z.centre_gamma.lz_64.ratio_1
  value: -1.2614872966005735
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_64.ratio_1
  value: -0.07491706075968323
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_64.ratio_1
  value: 0.12777805622991678
  stderr: 1.0
- name: centre_gamma.lz_64.ratio_5
  value: 0.854315652487108
  stderr: 0.0025103208222980603
  headline: true
- name: bulk_gamma.lz_64.ratio_5
  value: 0.8682312912993444
  stderr: 0.0015773553113370485
  headline: true
- name: heavy_share_of_central_half.lz_64.ratio_5
  value: 0.5628050149029061
  stderr: 0.0006096132563223018
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_64.ratio_5
  value: 0.06280501490290613
  stderr: 0.0006096132563223018
- name: stationarity_z.centre_gamma.lz_64.ratio_5
  value: -2.007459742098892
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_64.ratio_5
  value: -0.26868744030828207
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_64.ratio_5
  value: 0.021920758844846136
  stderr: 1.0
- name: centre_gamma.lz_64.ratio_25
  value: 0.8270894194903046
  stderr: 0.0027106473936187076
  headline: true
- name: bulk_gamma.lz_64.ratio_25
  value: 0.8210829525503534
  stderr: 0.001794601236647889
  headline: true
- name: heavy_share_of_central_half.lz_64.ratio_25
  value: 0.5740678791863364
  stderr: 0.0006869193866394181
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_64.ratio_25
  value: 0.0740678791863364
  stderr: 0.0006869193866394181
- name: stationarity_z.centre_gamma.lz_64.ratio_25
  value: 0.04554095728532509
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_64.ratio_25
  value: -0.553288401159645
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_64.ratio_25
  value: -0.6403831608866085
  stderr: 1.0
- name: centre_gamma_spread.lz_64.ratio_25_minus_ratio_1
  value: -0.049572284561000046
  stderr: 0.003471098175229682
  headline: true
- name: centre_gamma.lz_128.ratio_1
  value: 0.948636360274779
  stderr: 0.009694327925845363
  headline: true
- name: bulk_gamma.lz_128.ratio_1
  value: 1.0831701629766917
  stderr: 0.008519405177433144
  headline: true
- name: heavy_share_of_central_half.lz_128.ratio_1
  value: 0.5636787362885184
  stderr: 0.00029507512258154393
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_128.ratio_1
  value: 0.06367873628851839
  stderr: 0.00029507512258154393
- name: stationarity_z.centre_gamma.lz_128.ratio_1
  value: -0.6852409959543043
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_128.ratio_1
  value: -0.8137233103082255
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_128.ratio_1
  value: 1.0533444271254966
  stderr: 1.0
- name: centre_gamma.lz_128.ratio_5
  value: 0.9627389663465258
  stderr: 0.009792857549474775
  headline: true
- name: bulk_gamma.lz_128.ratio_5
  value: 1.083248550964443
  stderr: 0.0076536009855006915
  headline: true
- name: heavy_share_of_central_half.lz_128.ratio_5
  value: 0.5673517381239168
  stderr: 0.0005324371409212348
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_128.ratio_5
  value: 0.06735173812391682
  stderr: 0.0005324371409212348
- name: stationarity_z.centre_gamma.lz_128.ratio_5
  value: 1.3713167594681555
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_128.ratio_5
  value: 1.4845016993132023
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_128.ratio_5
  value: 1.291529562966832
  stderr: 1.0
- name: centre_gamma.lz_128.ratio_25
  value: 0.9271746677577868
  stderr: 0.01767298569011571
  headline: true
- name: bulk_gamma.lz_128.ratio_25
  value: 1.048299636317225
  stderr: 0.013972984328991888
  headline: true
- name: heavy_share_of_central_half.lz_128.ratio_25
  value: 0.5774153647152834
  stderr: 0.0008415484020612884
  headline: true
- name: heavy_share_of_central_half_minus_mixture.lz_128.ratio_25
  value: 0.07741536471528343
  stderr: 0.0008415484020612884
- name: stationarity_z.centre_gamma.lz_128.ratio_25
  value: 2.0840067945849294
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lz_128.ratio_25
  value: 0.3803324373872223
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lz_128.ratio_25
  value: 1.1803040621325227
  stderr: 1.0
- name: centre_gamma_spread.lz_128.ratio_25_minus_ratio_1
  value: -0.02146169251699226
  stderr: 0.020157242299899555
  headline: true
