target: height_long
quality: paper
seed: 2007103206
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+4561b7d48474.src-097cd55617e596d3
replicas: 8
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
  - 256.0
  lx: 48.0
statistics:
- name: cooling_gamma_garzo_dufty
  value: 0.8778930438040193
  stderr: 0.0
  headline: true
- name: centre_gamma.main.lz_16.ratio_1
  value: 0.9120532225261782
  stderr: 0.0019985591864551734
  headline: true
- name: bulk_gamma.main.lz_16.ratio_1
  value: 0.9129287692415649
  stderr: 0.0014846722020797265
- name: heavy_share_of_central_half.main.lz_16.ratio_1
  value: 0.5091467352560745
  stderr: 0.0004173267762721906
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_1
  value: 0.009146735256074456
  stderr: 0.0004173267762721906
- name: peak_area_fraction.main.lz_16.ratio_1
  value: 0.10749804687985519
  stderr: 0.00012233272173094262
- name: transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: 0.8316665851663101
  stderr: 0.00676415574889206
- name: recollision_fraction.main.lz_16.ratio_1
  value: 0.08067208333333334
  stderr: 0.0001247003352485915
- name: sampled_collisions.main.lz_16.ratio_1
  value: 4800000.0
  stderr: 0.0
- name: regime.main.lz_16.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_16.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_16.ratio_1
  value: 0.6696676567965038
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_1
  value: 0.338177883523667
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_1
  value: -0.6079759316550468
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_1
  value: -0.21526659748043547
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: 1.1779243637098216
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_1
  value: 1.3273822465828875
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_16.ratio_1
  value: 50.28106719827356
  stderr: 0.0
- name: centre_gamma.main.lz_16.ratio_5
  value: 0.7211234287340399
  stderr: 0.0009983813806121095
  headline: true
- name: bulk_gamma.main.lz_16.ratio_5
  value: 0.7045036410355381
  stderr: 0.000865200874320715
- name: heavy_share_of_central_half.main.lz_16.ratio_5
  value: 0.5371601534326857
  stderr: 0.00026702124107947717
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_5
  value: 0.03716015343268575
  stderr: 0.00026702124107947717
- name: peak_area_fraction.main.lz_16.ratio_5
  value: 0.11111284589779977
  stderr: 0.0001342193786821924
- name: transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: 0.9639648678782012
  stderr: 0.007100343342174166
- name: recollision_fraction.main.lz_16.ratio_5
  value: 0.08397125
  stderr: 0.00010644123779426188
- name: sampled_collisions.main.lz_16.ratio_5
  value: 4800000.0
  stderr: 0.0
- name: regime.main.lz_16.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_16.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_16.ratio_5
  value: -1.2378689761622428
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_5
  value: -0.29027861301908353
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_5
  value: -2.209924829666812
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_5
  value: 0.8703965013878628
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: -2.065467273889523
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_5
  value: 0.27212324534271953
  stderr: 1.0
- name: centre_gamma.main.lz_16.ratio_25
  value: 0.6036746561824315
  stderr: 0.0007215330275941605
  headline: true
- name: bulk_gamma.main.lz_16.ratio_25
  value: 0.5778940396307356
  stderr: 0.0006107872337890842
- name: heavy_share_of_central_half.main.lz_16.ratio_25
  value: 0.5716694299026862
  stderr: 0.0003805326227227501
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_25
  value: 0.07166942990268621
  stderr: 0.0003805326227227501
- name: peak_area_fraction.main.lz_16.ratio_25
  value: 0.12525393991218328
  stderr: 0.000208881949026217
- name: transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: 1.1349349818466026
  stderr: 0.009482012647814874
- name: recollision_fraction.main.lz_16.ratio_25
  value: 0.08676770833333333
  stderr: 0.00015350725691832065
- name: sampled_collisions.main.lz_16.ratio_25
  value: 4800000.0
  stderr: 0.0
- name: regime.main.lz_16.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_16.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_16.ratio_25
  value: 1.6974565095286922
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_25
  value: 2.3868561673070863
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_25
  value: 1.1665150085963976
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_25
  value: -0.13743194460737157
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: 0.711956877124733
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_25
  value: 0.5741115967345424
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_1
  value: 0.8998351936418614
  stderr: 0.0016451713477497402
  headline: true
- name: bulk_gamma.main.lz_32.ratio_1
  value: 0.9073929738371814
  stderr: 0.0009753588749126435
- name: heavy_share_of_central_half.main.lz_32.ratio_1
  value: 0.5255608834622889
  stderr: 0.0004714752432517086
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_1
  value: 0.025560883462288908
  stderr: 0.0004714752432517086
- name: peak_area_fraction.main.lz_32.ratio_1
  value: 0.12009994230289751
  stderr: 0.00014594533954247243
- name: transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 0.9301751983030264
  stderr: 0.009372841121984256
- name: recollision_fraction.main.lz_32.ratio_1
  value: 0.08690333333333333
  stderr: 0.00012235353245722782
- name: sampled_collisions.main.lz_32.ratio_1
  value: 9600000.0
  stderr: 0.0
- name: regime.main.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_32.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_32.ratio_1
  value: -1.9681687177658773
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_1
  value: -1.3214568299365608
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_1
  value: 0.5254894461142919
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_1
  value: -0.007233900667393532
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 0.5140127357182569
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_1
  value: -1.0170592413453645
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_32.ratio_1
  value: 63.53272545053186
  stderr: 0.0
- name: centre_gamma.main.lz_32.ratio_5
  value: 0.8343465253440765
  stderr: 0.002728685822837995
  headline: true
- name: bulk_gamma.main.lz_32.ratio_5
  value: 0.8192861884679776
  stderr: 0.001506460016476539
- name: heavy_share_of_central_half.main.lz_32.ratio_5
  value: 0.5428842769507018
  stderr: 0.0002202447516484668
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_5
  value: 0.04288427695070185
  stderr: 0.0002202447516484668
- name: peak_area_fraction.main.lz_32.ratio_5
  value: 0.11374099404518138
  stderr: 0.00022605581665829548
- name: transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 1.0667962718677029
  stderr: 0.00783011609687068
- name: recollision_fraction.main.lz_32.ratio_5
  value: 0.08817979166666666
  stderr: 0.0001578191643650194
- name: sampled_collisions.main.lz_32.ratio_5
  value: 9600000.0
  stderr: 0.0
- name: regime.main.lz_32.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_32.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_32.ratio_5
  value: -0.6115278946380147
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_5
  value: -0.2687673244514094
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_5
  value: -0.18420511946550158
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_5
  value: 0.20246658863086714
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: -0.3269686769387692
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_5
  value: 0.5949453196785608
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_25
  value: 0.7863605216810332
  stderr: 0.0019390042380578113
  headline: true
- name: bulk_gamma.main.lz_32.ratio_25
  value: 0.7588287156888861
  stderr: 0.0010908849911209456
- name: heavy_share_of_central_half.main.lz_32.ratio_25
  value: 0.5646085604769998
  stderr: 0.0003001143678468667
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_25
  value: 0.06460856047699981
  stderr: 0.0003001143678468667
- name: peak_area_fraction.main.lz_32.ratio_25
  value: 0.12419702089001852
  stderr: 0.0002458962183241901
- name: transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: 1.2281355446423776
  stderr: 0.009744063395594079
- name: recollision_fraction.main.lz_32.ratio_25
  value: 0.0894128125
  stderr: 0.00012341846095887093
- name: sampled_collisions.main.lz_32.ratio_25
  value: 9600000.0
  stderr: 0.0
- name: regime.main.lz_32.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_32.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_32.ratio_25
  value: -1.305565787589032
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_25
  value: -1.0534480382367133
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_25
  value: -1.9422831701752288
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_25
  value: 0.7682841134456879
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: 0.49921447566862853
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_25
  value: -0.8683521258586328
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_1
  value: 0.873143395337787
  stderr: 0.0017317550016076185
  headline: true
- name: bulk_gamma.main.lz_64.ratio_1
  value: 0.9169935241033499
  stderr: 0.0012975035503920392
- name: heavy_share_of_central_half.main.lz_64.ratio_1
  value: 0.5560959269828567
  stderr: 0.0004435630797073541
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_1
  value: 0.0560959269828567
  stderr: 0.0004435630797073541
- name: peak_area_fraction.main.lz_64.ratio_1
  value: 0.1741709260388349
  stderr: 0.00026712919503103533
- name: transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: 1.636737745759114
  stderr: 0.03338729484691031
- name: recollision_fraction.main.lz_64.ratio_1
  value: 0.10033260416666667
  stderr: 0.00012857578341528072
- name: sampled_collisions.main.lz_64.ratio_1
  value: 19200000.0
  stderr: 0.0
- name: regime.main.lz_64.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_64.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_64.ratio_1
  value: 0.28291689136861814
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_1
  value: -1.1053379026871695
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_1
  value: 0.22695003587094906
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_1
  value: -1.8533245109649674
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: 1.3613725337379912
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_1
  value: -0.1407396043313324
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_64.ratio_1
  value: 89.85909048716643
  stderr: 0.0
- name: centre_gamma.main.lz_64.ratio_5
  value: 0.8535803735618471
  stderr: 0.0018163689443482622
  headline: true
- name: bulk_gamma.main.lz_64.ratio_5
  value: 0.8689904873759272
  stderr: 0.0010787907268278534
- name: heavy_share_of_central_half.main.lz_64.ratio_5
  value: 0.5630296792396676
  stderr: 0.000491903037053418
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_5
  value: 0.06302967923966762
  stderr: 0.000491903037053418
- name: peak_area_fraction.main.lz_64.ratio_5
  value: 0.16109061527076787
  stderr: 0.00014332434395442143
- name: transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: 1.7801030510160525
  stderr: 0.015969932022652258
- name: recollision_fraction.main.lz_64.ratio_5
  value: 0.0992140625
  stderr: 0.00007996929245413566
- name: sampled_collisions.main.lz_64.ratio_5
  value: 19200000.0
  stderr: 0.0
- name: regime.main.lz_64.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_64.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_64.ratio_5
  value: 0.6891554995012411
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_5
  value: -0.2286463769237275
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_5
  value: -0.0776702440411735
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_5
  value: 0.6176541647995571
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: 1.2535635864741939
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_5
  value: -0.8642826361189591
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_25
  value: 0.8230838841438994
  stderr: 0.0013439715131533096
  headline: true
- name: bulk_gamma.main.lz_64.ratio_25
  value: 0.8188116191303169
  stderr: 0.0014496251177347312
- name: heavy_share_of_central_half.main.lz_64.ratio_25
  value: 0.5728188601669228
  stderr: 0.00025024726282720845
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_25
  value: 0.07281886016692285
  stderr: 0.00025024726282720845
- name: peak_area_fraction.main.lz_64.ratio_25
  value: 0.13597894476987035
  stderr: 0.00024950159498711915
- name: transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 1.7352456191085253
  stderr: 0.016511569920474655
- name: recollision_fraction.main.lz_64.ratio_25
  value: 0.09565286458333333
  stderr: 0.00010889920427095974
- name: sampled_collisions.main.lz_64.ratio_25
  value: 19200000.0
  stderr: 0.0
- name: regime.main.lz_64.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_64.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_64.ratio_25
  value: -0.9765324462460742
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_25
  value: -0.6268248310115292
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_25
  value: -0.36031920236708503
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_25
  value: 0.7320237986571018
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: -0.4256595245861271
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_25
  value: -0.1770938395728052
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_1
  value: 0.9557154744010358
  stderr: 0.00705607789376625
  headline: true
- name: bulk_gamma.main.lz_128.ratio_1
  value: 1.085891935662034
  stderr: 0.008140410419519092
- name: heavy_share_of_central_half.main.lz_128.ratio_1
  value: 0.5635943246293394
  stderr: 0.000311550366797077
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_1
  value: 0.06359432462933945
  stderr: 0.000311550366797077
- name: peak_area_fraction.main.lz_128.ratio_1
  value: 0.3499188475845138
  stderr: 0.003276677992661919
- name: transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 5.4873259723695345
  stderr: 0.23304911475396572
- name: recollision_fraction.main.lz_128.ratio_1
  value: 0.14966549479166666
  stderr: 0.00016140917520427012
- name: sampled_collisions.main.lz_128.ratio_1
  value: 38400000.0
  stderr: 0.0
- name: regime.main.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_128.ratio_1
  value: -0.8016250534993155
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_1
  value: -0.03753339993240097
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_1
  value: -0.5495086653713382
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_1
  value: -0.08096236600901882
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: -0.4606062220142274
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_1
  value: 0.34179296829637357
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_128.ratio_1
  value: 27.617100409098054
  stderr: 0.0
- name: centre_gamma.main.lz_128.ratio_5
  value: 0.9850923927579389
  stderr: 0.005803540331215651
  headline: true
- name: bulk_gamma.main.lz_128.ratio_5
  value: 1.0999070788788374
  stderr: 0.00329889433020199
- name: heavy_share_of_central_half.main.lz_128.ratio_5
  value: 0.5682236368063893
  stderr: 0.00029574541947470327
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_5
  value: 0.06822363680638932
  stderr: 0.00029574541947470327
- name: peak_area_fraction.main.lz_128.ratio_5
  value: 0.31045646647270503
  stderr: 0.0022453463582009846
- name: transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: 6.132430295060485
  stderr: 0.08090664431727508
- name: recollision_fraction.main.lz_128.ratio_5
  value: 0.14856825520833333
  stderr: 0.0001510727284229635
- name: sampled_collisions.main.lz_128.ratio_5
  value: 38400000.0
  stderr: 0.0
- name: regime.main.lz_128.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_128.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_128.ratio_5
  value: -0.33498793648999786
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_5
  value: 1.0027883985041028
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_5
  value: 1.0541212571548761
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_5
  value: 0.5074097374516296
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: 0.9935447868288141
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_5
  value: 0.2224374884624362
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_25
  value: 0.9320167292022523
  stderr: 0.00793148109605129
  headline: true
- name: bulk_gamma.main.lz_128.ratio_25
  value: 1.052032961807625
  stderr: 0.008544596469133268
- name: heavy_share_of_central_half.main.lz_128.ratio_25
  value: 0.5773334036925738
  stderr: 0.0006528586922335584
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_25
  value: 0.0773334036925738
  stderr: 0.0006528586922335584
- name: peak_area_fraction.main.lz_128.ratio_25
  value: 0.1981096025550044
  stderr: 0.002688833303386431
- name: transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 6.797449053460606
  stderr: 0.14094600412039973
- name: recollision_fraction.main.lz_128.ratio_25
  value: 0.142397578125
  stderr: 0.00019596505645277535
- name: sampled_collisions.main.lz_128.ratio_25
  value: 38400000.0
  stderr: 0.0
- name: regime.main.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_128.ratio_25
  value: -0.48270823487980413
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_25
  value: -0.770900648879299
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_25
  value: -0.7215293521376548
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_25
  value: -0.6576185545743481
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 2.3748108011137927
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_25
  value: 1.114316448504825
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_1
  value: 3.3141694712365144
  stderr: 0.2104570598678694
  headline: true
- name: bulk_gamma.main.lz_256.ratio_1
  value: 2.677063749633297
  stderr: 0.17063950396592423
- name: heavy_share_of_central_half.main.lz_256.ratio_1
  value: 0.5459785454905033
  stderr: 0.00023980931955317042
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_1
  value: 0.045978545490503286
  stderr: 0.00023980931955317042
- name: peak_area_fraction.main.lz_256.ratio_1
  value: 0.5153690291368601
  stderr: 0.010946063326529526
- name: transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: 2.4621352761621624
  stderr: 0.06856980043452841
- name: recollision_fraction.main.lz_256.ratio_1
  value: 0.196916328125
  stderr: 0.0007374760013808533
- name: sampled_collisions.main.lz_256.ratio_1
  value: 76800000.0
  stderr: 0.0
- name: regime.main.lz_256.ratio_1
  value: 2.0
  stderr: 0.0
- name: stationary.main.lz_256.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_256.ratio_1
  value: 1.2038386988050602
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_1
  value: 2.4157708251004677
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_1
  value: 2.0924386406030453
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_1
  value: -2.5753897805995214
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: -1.0679940005186082
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_1
  value: -0.1257611041077249
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_256.ratio_1
  value: 25.297657546705388
  stderr: 0.0
- name: centre_gamma.main.lz_256.ratio_5
  value: 3.2214846978347396
  stderr: 0.1747420273328498
  headline: true
- name: bulk_gamma.main.lz_256.ratio_5
  value: 2.489768056040811
  stderr: 0.16814986866778947
- name: heavy_share_of_central_half.main.lz_256.ratio_5
  value: 0.5461809245818545
  stderr: 0.00015574643215074898
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_5
  value: 0.04618092458185452
  stderr: 0.00015574643215074898
- name: peak_area_fraction.main.lz_256.ratio_5
  value: 0.5275458077809342
  stderr: 0.020492098362213756
- name: transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: 2.3102090361844576
  stderr: 0.10896688576494937
- name: recollision_fraction.main.lz_256.ratio_5
  value: 0.19604001302083332
  stderr: 0.0010619859127811366
- name: sampled_collisions.main.lz_256.ratio_5
  value: 76800000.0
  stderr: 0.0
- name: regime.main.lz_256.ratio_5
  value: 2.0
  stderr: 0.0
- name: stationary.main.lz_256.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_256.ratio_5
  value: 0.581779244601683
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_5
  value: 0.3836026666757282
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_5
  value: 1.7229867279929079
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_5
  value: 0.44195865930138084
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: -0.5715197081361538
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_5
  value: 0.1989108722542275
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_25
  value: 3.2504089636976006
  stderr: 0.21149244247191723
  headline: true
- name: bulk_gamma.main.lz_256.ratio_25
  value: 2.484600322371695
  stderr: 0.30416203338337233
- name: heavy_share_of_central_half.main.lz_256.ratio_25
  value: 0.552663984220805
  stderr: 0.001187064910514872
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_25
  value: 0.05266398422080498
  stderr: 0.001187064910514872
- name: peak_area_fraction.main.lz_256.ratio_25
  value: 0.3524016865383042
  stderr: 0.0277122809084968
- name: transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: 2.581579253232041
  stderr: 0.1373921455797003
- name: recollision_fraction.main.lz_256.ratio_25
  value: 0.20106171875
  stderr: 0.002076031833585564
- name: sampled_collisions.main.lz_256.ratio_25
  value: 76800000.0
  stderr: 0.0
- name: regime.main.lz_256.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_256.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_256.ratio_25
  value: 0.9589744722586031
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_25
  value: 0.8400640986542406
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_25
  value: -0.45971375882523424
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_25
  value: 0.8824433604632086
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: 0.8191122415023475
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_25
  value: -0.4690108237958576
  stderr: 1.0
- name: centre_gamma_spread.main.lz_16.ratio_25_minus_ratio_1
  value: -0.3083785663437466
  stderr: 0.0021248173407786277
- name: centre_gamma_spread.main.lz_32.ratio_25_minus_ratio_1
  value: -0.11347467196082817
  stderr: 0.0025428972056815136
- name: centre_gamma_spread.main.lz_64.ratio_25_minus_ratio_1
  value: -0.05005951119388752
  stderr: 0.0021920845817989323
- name: centre_gamma_spread.main.lz_128.ratio_25_minus_ratio_1
  value: -0.023698745198783455
  stderr: 0.010615866786085617
- name: centre_gamma_spread.main.lz_256.ratio_25_minus_ratio_1
  value: -0.06376050753891382
  stderr: 0.29836425266939265
- name: spread_fit.main.points
  value: 5.0
  stderr: 0.0
- name: spread_fit.main.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.main.limit
  value: -0.018391167976920204
  stderr: 0.005730666124578271
  headline: true
- name: spread_fit.main.amplitude
  value: -24.853355612338508
  stderr: 5.606795017672281
- name: spread_fit.main.exponent
  value: 1.6053530207334472
  stderr: 0.08744878607399112
- name: spread_fit.main.chi2
  value: 0.2728592192008595
  stderr: 0.0
- name: spread_fit.main.dof
  value: 2.0
  stderr: 0.0
- name: spread_fit.main.p_value
  value: 0.8724677314504465
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.limit
  value: 0.8715259357347312
  stderr: 0.009705207792372305
- name: centre_gamma_fit.main.ratio_1.amplitude
  value: 0.552622653831264
  stderr: 0.486326706011726
- name: centre_gamma_fit.main.ratio_1.exponent
  value: 0.9261622061241821
  stderr: 0.3907040856283815
- name: centre_gamma_fit.main.ratio_1.chi2
  value: 304.92314914418523
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.p_value
  value: 6.120395132098516e-67
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.limit
  value: 1.4461185458657426
  stderr: 0.27243679866775417
- name: centre_gamma_fit.main.ratio_5.amplitude
  value: -1.1393139847788778
  stderr: 0.2092728222498764
- name: centre_gamma_fit.main.ratio_5.exponent
  value: 0.16374226080674437
  stderr: 0.06955922870216912
- name: centre_gamma_fit.main.ratio_5.chi2
  value: 484.79854316512956
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.p_value
  value: 5.337451408951904e-106
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.limit
  value: 0.8416963626540279
  stderr: 0.0027917380864930274
- name: centre_gamma_fit.main.ratio_25.amplitude
  value: -64.74834740587798
  stderr: 15.142189854913136
- name: centre_gamma_fit.main.ratio_25.exponent
  value: 2.0219768221354264
  stderr: 0.08803942650651071
- name: centre_gamma_fit.main.ratio_25.chi2
  value: 282.41032379965543
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.p_value
  value: 4.735625720286824e-62
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_1
  value: 0.9720179697427307
  stderr: 0.0018234029866591932
- name: bulk_gamma.elastic.lz_16.ratio_1
  value: 0.9705937624409425
  stderr: 0.0009217730306885719
- name: heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 0.5016621152849695
  stderr: 0.00043156833082085813
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_1
  value: 0.001662115284969512
  stderr: 0.00043156833082085813
- name: peak_area_fraction.elastic.lz_16.ratio_1
  value: 0.1131878953381007
  stderr: 0.00021050397574230825
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: 0.7143199689789589
  stderr: 0.003287943551182958
- name: recollision_fraction.elastic.lz_16.ratio_1
  value: 0.077500625
  stderr: 0.0001410852696896905
- name: sampled_collisions.elastic.lz_16.ratio_1
  value: 4800000.0
  stderr: 0.0
- name: regime.elastic.lz_16.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_16.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_16.ratio_1
  value: 0.8229545387733571
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_1
  value: 1.1315756279609037
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 0.8935178759354295
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_1
  value: 0.5044911891353928
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: -1.1930320054578876
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_1
  value: -1.0460961230792287
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_16.ratio_1
  value: 32.134620371060024
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_25
  value: 0.6978957862993468
  stderr: 0.0013872995208332997
- name: bulk_gamma.elastic.lz_16.ratio_25
  value: 0.6689527765928996
  stderr: 0.0012838425031673675
- name: heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: 0.5746851848335833
  stderr: 0.0003377713766561231
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_25
  value: 0.07468518483358333
  stderr: 0.0003377713766561231
- name: peak_area_fraction.elastic.lz_16.ratio_25
  value: 0.13068537260956595
  stderr: 0.000176975227619577
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: 0.9449515711937067
  stderr: 0.00651064426876247
- name: recollision_fraction.elastic.lz_16.ratio_25
  value: 0.08326375
  stderr: 0.0001278464597159607
- name: sampled_collisions.elastic.lz_16.ratio_25
  value: 4800000.0
  stderr: 0.0
- name: regime.elastic.lz_16.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_16.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_16.ratio_25
  value: 1.0983318860811278
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_25
  value: 0.2864415812127837
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: 0.9066830119399539
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_25
  value: -1.2782995905831218
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: 0.6893251207893617
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_25
  value: 0.2887093121976961
  stderr: 1.0
- name: centre_gamma.elastic.lz_32.ratio_1
  value: 0.9954827680515014
  stderr: 0.0026228933332229656
- name: bulk_gamma.elastic.lz_32.ratio_1
  value: 0.9918393355313089
  stderr: 0.001606234871435495
- name: heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: 0.5011160729609954
  stderr: 0.0004134356853610135
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_1
  value: 0.0011160729609953624
  stderr: 0.0004134356853610135
- name: peak_area_fraction.elastic.lz_32.ratio_1
  value: 0.11454419154677382
  stderr: 0.00014503919479164613
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: 0.6832900756684764
  stderr: 0.004410931627683112
- name: recollision_fraction.elastic.lz_32.ratio_1
  value: 0.08170520833333333
  stderr: 0.00008567958230181038
- name: sampled_collisions.elastic.lz_32.ratio_1
  value: 9600000.0
  stderr: 0.0
- name: regime.elastic.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_32.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_32.ratio_1
  value: -0.5238897260332931
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_1
  value: 0.24554455265547998
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: -0.1946170315700114
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_1
  value: 0.15650419480167785
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: -1.2015580635692014
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_1
  value: -0.4427760175283914
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_32.ratio_1
  value: 28.05197736448657
  stderr: 0.0
- name: centre_gamma.elastic.lz_32.ratio_25
  value: 0.9309802087951283
  stderr: 0.002250079293093666
- name: bulk_gamma.elastic.lz_32.ratio_25
  value: 0.9038058096270608
  stderr: 0.0012305319250963886
- name: heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 0.5560493522223455
  stderr: 0.00036000731816537813
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_25
  value: 0.05604935222234553
  stderr: 0.00036000731816537813
- name: peak_area_fraction.elastic.lz_32.ratio_25
  value: 0.14852612849728533
  stderr: 0.0003399128346682912
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 0.8423956123370526
  stderr: 0.007219001172710027
- name: recollision_fraction.elastic.lz_32.ratio_25
  value: 0.0849640625
  stderr: 0.00009946676250264676
- name: sampled_collisions.elastic.lz_32.ratio_25
  value: 9600000.0
  stderr: 0.0
- name: regime.elastic.lz_32.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_32.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_32.ratio_25
  value: -0.23072085840776604
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_25
  value: -1.13722520943732
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 0.6619094392615966
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_25
  value: 0.5044598784406276
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 1.185610155871718
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_25
  value: 0.2599284121431016
  stderr: 1.0
- name: centre_gamma.elastic.lz_64.ratio_1
  value: 0.9979971859130772
  stderr: 0.002293164264711185
- name: bulk_gamma.elastic.lz_64.ratio_1
  value: 0.9978330433568664
  stderr: 0.0008509569110939996
- name: heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: 0.5000149542276906
  stderr: 0.0006564536449810518
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_1
  value: 0.000014954227690600064
  stderr: 0.0006564536449810518
- name: peak_area_fraction.elastic.lz_64.ratio_1
  value: 0.11531729047093116
  stderr: 0.0001873634101867656
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: 0.6669395915094429
  stderr: 0.0034905407276386636
- name: recollision_fraction.elastic.lz_64.ratio_1
  value: 0.08370296875
  stderr: 0.00010118826618078605
- name: sampled_collisions.elastic.lz_64.ratio_1
  value: 19200000.0
  stderr: 0.0
- name: regime.elastic.lz_64.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_64.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_64.ratio_1
  value: 0.05313987201560835
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_1
  value: -0.06857386598560423
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: 0.07908183300978171
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_1
  value: -0.10760298596198609
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: -1.1545733278436487
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_1
  value: 0.7671708989588139
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_64.ratio_1
  value: 33.88184646548552
  stderr: 0.0
- name: centre_gamma.elastic.lz_64.ratio_25
  value: 0.9931356838867192
  stderr: 0.0023745530914695604
- name: bulk_gamma.elastic.lz_64.ratio_25
  value: 0.98498622521963
  stderr: 0.0009643344717685929
- name: heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: 0.5313502658221054
  stderr: 0.0007642742232771875
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_25
  value: 0.03135026582210543
  stderr: 0.0007642742232771875
- name: peak_area_fraction.elastic.lz_64.ratio_25
  value: 0.16069490679354242
  stderr: 0.0005185426487464691
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: 0.7123988316790745
  stderr: 0.0037586447239869795
- name: recollision_fraction.elastic.lz_64.ratio_25
  value: 0.08597010416666667
  stderr: 0.00004100507115729809
- name: sampled_collisions.elastic.lz_64.ratio_25
  value: 19200000.0
  stderr: 0.0
- name: regime.elastic.lz_64.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_64.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_64.ratio_25
  value: -1.1521146597692136
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_25
  value: -2.6042637412703846
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: -1.4964435832251886
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_25
  value: -0.4283639536785796
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: -1.6715613707819654
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_25
  value: -1.6451776528995594
  stderr: 1.0
- name: centre_gamma.elastic.lz_128.ratio_1
  value: 1.0024478716216145
  stderr: 0.0019996230609976152
- name: bulk_gamma.elastic.lz_128.ratio_1
  value: 0.9997950706949389
  stderr: 0.0005858913809152949
- name: heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: 0.5005492053653778
  stderr: 0.0009267217105601564
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_1
  value: 0.0005492053653778362
  stderr: 0.0009267217105601564
- name: peak_area_fraction.elastic.lz_128.ratio_1
  value: 0.11570702611053345
  stderr: 0.00014256809098026928
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: 0.659611248727958
  stderr: 0.0049403243269491495
- name: recollision_fraction.elastic.lz_128.ratio_1
  value: 0.084792265625
  stderr: 0.00005062052078061764
- name: sampled_collisions.elastic.lz_128.ratio_1
  value: 38400000.0
  stderr: 0.0
- name: regime.elastic.lz_128.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_128.ratio_1
  value: 0.07241500240029282
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_1
  value: 0.7041631075870424
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: 1.0968260782840789
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_1
  value: 0.36934716723862837
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: 0.17009430296568523
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_1
  value: -1.1136475973087663
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_128.ratio_1
  value: 36.33842527781826
  stderr: 0.0
- name: centre_gamma.elastic.lz_128.ratio_25
  value: 1.0002498223095206
  stderr: 0.0023245231192144445
- name: bulk_gamma.elastic.lz_128.ratio_25
  value: 0.9968232438446896
  stderr: 0.0004981289088117033
- name: heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: 0.5131290987284866
  stderr: 0.0010062068336476487
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_25
  value: 0.013129098728486555
  stderr: 0.0010062068336476487
- name: peak_area_fraction.elastic.lz_128.ratio_25
  value: 0.1679852823316055
  stderr: 0.00040475948071539737
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: 0.6702867702599343
  stderr: 0.003452685713016777
- name: recollision_fraction.elastic.lz_128.ratio_25
  value: 0.08619403645833333
  stderr: 0.00005138462792941286
- name: sampled_collisions.elastic.lz_128.ratio_25
  value: 38400000.0
  stderr: 0.0
- name: regime.elastic.lz_128.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_128.ratio_25
  value: -0.10385865112000238
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_25
  value: 1.073147401291635
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: -0.25880381108345896
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_25
  value: -0.1371344082268587
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: 1.6298175413759461
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_25
  value: -0.8815706893502028
  stderr: 1.0
- name: centre_gamma_spread.elastic.lz_16.ratio_25_minus_ratio_1
  value: -0.2741221834433839
  stderr: 0.0022911565665100168
- name: centre_gamma_spread.elastic.lz_32.ratio_25_minus_ratio_1
  value: -0.06450255925637305
  stderr: 0.003455781570451809
- name: centre_gamma_spread.elastic.lz_64.ratio_25_minus_ratio_1
  value: -0.004861502026357933
  stderr: 0.003301076298596571
- name: centre_gamma_spread.elastic.lz_128.ratio_25_minus_ratio_1
  value: -0.002198049312093886
  stderr: 0.0030662518027448305
- name: spread_fit.elastic.points
  value: 4.0
  stderr: 0.0
- name: spread_fit.elastic.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.elastic.limit
  value: 0.005259210684310585
  stderr: 0.003293814388070408
- name: spread_fit.elastic.amplitude
  value: -83.00710539544203
  stderr: 23.35926330353627
- name: spread_fit.elastic.exponent
  value: 2.0535653011915898
  stderr: 0.10433428924085851
- name: spread_fit.elastic.chi2
  value: 5.251558964700893
  stderr: 0.0
- name: spread_fit.elastic.dof
  value: 1.0
  stderr: 0.0
- name: spread_fit.elastic.p_value
  value: 0.021927117399450958
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.limit
  value: 1.001861513142485
  stderr: 0.0022500925578234784
- name: centre_gamma_fit.elastic.ratio_1.amplitude
  value: -7.945727514342257
  stderr: 14.964702738931686
- name: centre_gamma_fit.elastic.ratio_1.exponent
  value: 2.014793282023414
  stderr: 0.6965821836512717
- name: centre_gamma_fit.elastic.ratio_1.chi2
  value: 1.2050291848419934
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.p_value
  value: 0.2723188183087538
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.limit
  value: 1.0072529476562673
  stderr: 0.0024359068972497357
- name: centre_gamma_fit.elastic.ratio_25.amplitude
  value: -89.88229340892543
  stderr: 15.445011528017142
- name: centre_gamma_fit.elastic.ratio_25.exponent
  value: 2.0455914388467797
  stderr: 0.06398259413068239
- name: centre_gamma_fit.elastic.ratio_25.chi2
  value: 4.495302372445629
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.p_value
  value: 0.03398810235114413
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_32.ratio_1
  value: 0.9996924845290922
  stderr: 0.002036597329928913
- name: bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: 0.9988433029727
  stderr: 0.0009213569866098535
- name: heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: 0.5000799737339204
  stderr: 0.00044613801275333995
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_32.ratio_1
  value: 0.00007997373392043539
  stderr: 0.00044613801275333995
- name: peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.10559951154945561
  stderr: 0.0000902227856280103
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: 0.6548317739941929
  stderr: 0.005577158933699446
- name: recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.08294333333333333
  stderr: 0.0000814668960911741
- name: sampled_collisions.elastic_maxwell.lz_32.ratio_1
  value: 9600000.0
  stderr: 0.0
- name: regime.elastic_maxwell.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic_maxwell.lz_32.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic_maxwell.lz_32.ratio_1
  value: 0.738224102285473
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: -1.2236058743624842
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: 0.12185626187311815
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.26554717814893314
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: -0.28454094283236925
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.18088140726285604
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_32.ratio_1
  value: 2.7760333982980554
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_128.ratio_1
  value: 1.000082220715407
  stderr: 0.0018171298877422714
- name: bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: 0.999282961278379
  stderr: 0.0007125665192508429
- name: heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: 0.5003493060769271
  stderr: 0.0007763635842260111
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_128.ratio_1
  value: 0.0003493060769270695
  stderr: 0.0007763635842260111
- name: peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.10354777854337817
  stderr: 0.00013057036788961175
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: 0.6587020024518313
  stderr: 0.006920681851024615
- name: recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.08509104166666667
  stderr: 0.00004751815716562109
- name: sampled_collisions.elastic_maxwell.lz_128.ratio_1
  value: 38400000.0
  stderr: 0.0
- name: regime.elastic_maxwell.lz_128.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic_maxwell.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic_maxwell.lz_128.ratio_1
  value: 0.825852880864037
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: 0.9870118561488788
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: 1.1651425905792847
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.5221786513377968
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: -0.19817360671835493
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.39373958266177544
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_128.ratio_1
  value: 5.681476504170263
  stderr: 0.0
- name: centre_gamma_fit.elastic_maxwell.ratio_1.fitted
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.elastic_maxwell.ratio_1.limit
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.elastic_maxwell.ratio_1.amplitude
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.elastic_maxwell.ratio_1.exponent
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.elastic_maxwell.ratio_1.chi2
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.elastic_maxwell.ratio_1.dof
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.elastic_maxwell.ratio_1.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma.lx_24.lz_128.ratio_1
  value: 1.0564078947775115
  stderr: 0.009324796857378257
- name: bulk_gamma.lx_24.lz_128.ratio_1
  value: 1.226196030077886
  stderr: 0.008855917803631775
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: 0.5727565061896717
  stderr: 0.0005746868330363667
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_1
  value: 0.07275650618967167
  stderr: 0.0005746868330363667
- name: peak_area_fraction.lx_24.lz_128.ratio_1
  value: 0.3156922552987251
  stderr: 0.002429968454516815
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: 0.9899383283060729
  stderr: 0.013461613938298273
- name: recollision_fraction.lx_24.lz_128.ratio_1
  value: 0.14694833333333332
  stderr: 0.0002087003612210806
- name: sampled_collisions.lx_24.lz_128.ratio_1
  value: 19200000.0
  stderr: 0.0
- name: regime.lx_24.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationary.lx_24.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.lx_24.lz_128.ratio_1
  value: 2.158700815714483
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_1
  value: 1.2240782021228307
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: 0.6321407011446414
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_1
  value: -0.6591949212161483
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: -0.47737013361158714
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_1
  value: 0.8412563487192214
  stderr: 1.0
- name: equipartition_max_abs_z.lx_24.lz_128.ratio_1
  value: 34.427063691154515
  stderr: 0.0
- name: centre_gamma.lx_24.lz_128.ratio_25
  value: 1.0077078390210692
  stderr: 0.017311543779202573
- name: bulk_gamma.lx_24.lz_128.ratio_25
  value: 1.1569147502555626
  stderr: 0.012930510902614408
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: 0.5842610685168218
  stderr: 0.0004528254190190015
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_25
  value: 0.0842610685168218
  stderr: 0.0004528254190190015
- name: peak_area_fraction.lx_24.lz_128.ratio_25
  value: 0.17818534162080446
  stderr: 0.0036050750499909555
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: 0.9475805575920891
  stderr: 0.01086412563232839
- name: recollision_fraction.lx_24.lz_128.ratio_25
  value: 0.14443463541666668
  stderr: 0.000407302432855361
- name: sampled_collisions.lx_24.lz_128.ratio_25
  value: 19200000.0
  stderr: 0.0
- name: regime.lx_24.lz_128.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.lx_24.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.lx_24.lz_128.ratio_25
  value: 0.8541111472543405
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_25
  value: 0.6562966741637377
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: -0.3852566610552817
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_25
  value: 0.05606912275797637
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: 1.8403643441298818
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_25
  value: 1.120537173690265
  stderr: 1.0
- name: centre_gamma_spread.lx_24.lz_128.ratio_25_minus_ratio_1
  value: -0.04870005575644232
  stderr: 0.01966319873394506
- name: spread_fit.lx_24.points
  value: 1.0
  stderr: 0.0
- name: spread_fit.lx_24.fitted
  value: 0.0
  stderr: 0.0
- name: spread_fit.lx_24.limit
  value: .nan
  stderr: .nan
- name: spread_fit.lx_24.amplitude
  value: .nan
  stderr: .nan
- name: spread_fit.lx_24.exponent
  value: .nan
  stderr: .nan
- name: spread_fit.lx_24.chi2
  value: .nan
  stderr: 0.0
- name: spread_fit.lx_24.dof
  value: .nan
  stderr: 0.0
- name: spread_fit.lx_24.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.lx_24.ratio_1.fitted
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.lx_24.ratio_1.limit
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.lx_24.ratio_1.amplitude
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.lx_24.ratio_1.exponent
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.lx_24.ratio_1.chi2
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.lx_24.ratio_1.dof
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.lx_24.ratio_1.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.lx_24.ratio_25.fitted
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.lx_24.ratio_25.limit
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.lx_24.ratio_25.amplitude
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.lx_24.ratio_25.exponent
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.lx_24.ratio_25.chi2
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.lx_24.ratio_25.dof
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.lx_24.ratio_25.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma.lx_96.lz_128.ratio_1
  value: 1.0050444702014771
  stderr: 0.006857079698661938
- name: bulk_gamma.lx_96.lz_128.ratio_1
  value: 1.0882847579050907
  stderr: 0.00403564027122879
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: 0.5569635080207073
  stderr: 0.000228660050877394
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_1
  value: 0.056963508020707265
  stderr: 0.000228660050877394
- name: peak_area_fraction.lx_96.lz_128.ratio_1
  value: 0.3535644606573251
  stderr: 0.0017637278918618776
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: 28.80863491089145
  stderr: 1.0263131135728631
- name: recollision_fraction.lx_96.lz_128.ratio_1
  value: 0.15670990885416666
  stderr: 0.0002955867591927837
- name: sampled_collisions.lx_96.lz_128.ratio_1
  value: 76800000.0
  stderr: 0.0
- name: regime.lx_96.lz_128.ratio_1
  value: 2.0
  stderr: 0.0
- name: stationary.lx_96.lz_128.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.lx_96.lz_128.ratio_1
  value: 0.017624892935505735
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_1
  value: -1.5820040783737797
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: 3.8818113034960255
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_1
  value: 1.6159930624086234
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: -1.8077361776564402
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_1
  value: -1.5012577865475567
  stderr: 1.0
- name: equipartition_max_abs_z.lx_96.lz_128.ratio_1
  value: 55.020865500559424
  stderr: 0.0
- name: centre_gamma.lx_96.lz_128.ratio_25
  value: 0.9782029719068942
  stderr: 0.004702760125750371
- name: bulk_gamma.lx_96.lz_128.ratio_25
  value: 1.014384826232265
  stderr: 0.005276139862925413
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: 0.5704581879089006
  stderr: 0.0004177988293094898
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_25
  value: 0.07045818790890057
  stderr: 0.0004177988293094898
- name: peak_area_fraction.lx_96.lz_128.ratio_25
  value: 0.2398649440210512
  stderr: 0.0024386262862097865
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: 43.065525418624176
  stderr: 1.2713555559728646
- name: recollision_fraction.lx_96.lz_128.ratio_25
  value: 0.1483657421875
  stderr: 0.0002580820901659163
- name: sampled_collisions.lx_96.lz_128.ratio_25
  value: 76800000.0
  stderr: 0.0
- name: regime.lx_96.lz_128.ratio_25
  value: 2.0
  stderr: 0.0
- name: stationary.lx_96.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.lx_96.lz_128.ratio_25
  value: 2.7085934863834145
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_25
  value: 2.3772801652961952
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: 2.5752866426863603
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_25
  value: -0.4387049394074468
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: -1.6907152688223501
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_25
  value: -2.0431020817261
  stderr: 1.0
- name: centre_gamma_spread.lx_96.lz_128.ratio_25_minus_ratio_1
  value: -0.026841498294582933
  stderr: 0.008314775691150625
- name: spread_fit.lx_96.points
  value: 0.0
  stderr: 0.0
- name: spread_fit.lx_96.fitted
  value: 0.0
  stderr: 0.0
- name: spread_fit.lx_96.limit
  value: .nan
  stderr: .nan
- name: spread_fit.lx_96.amplitude
  value: .nan
  stderr: .nan
- name: spread_fit.lx_96.exponent
  value: .nan
  stderr: .nan
- name: spread_fit.lx_96.chi2
  value: .nan
  stderr: 0.0
- name: spread_fit.lx_96.dof
  value: .nan
  stderr: 0.0
- name: spread_fit.lx_96.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.lx_96.ratio_1.fitted
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.lx_96.ratio_1.limit
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.lx_96.ratio_1.amplitude
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.lx_96.ratio_1.exponent
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.lx_96.ratio_1.chi2
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.lx_96.ratio_1.dof
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.lx_96.ratio_1.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.lx_96.ratio_25.fitted
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.lx_96.ratio_25.limit
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.lx_96.ratio_25.amplitude
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.lx_96.ratio_25.exponent
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.lx_96.ratio_25.chi2
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.lx_96.ratio_25.dof
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.lx_96.ratio_25.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma.maxwell.lz_32.ratio_1
  value: 0.9095266434654325
  stderr: 0.001418487264578532
- name: bulk_gamma.maxwell.lz_32.ratio_1
  value: 0.9224888431684504
  stderr: 0.001187249244227006
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: 0.5247496810491189
  stderr: 0.0003721589198390631
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_1
  value: 0.0247496810491189
  stderr: 0.0003721589198390631
- name: peak_area_fraction.maxwell.lz_32.ratio_1
  value: 0.1256302523937874
  stderr: 0.00013488056399801394
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: 0.8805059718070841
  stderr: 0.007635184218470047
- name: recollision_fraction.maxwell.lz_32.ratio_1
  value: 0.088761875
  stderr: 0.00010887145995010201
- name: sampled_collisions.maxwell.lz_32.ratio_1
  value: 9600000.0
  stderr: 0.0
- name: regime.maxwell.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.maxwell.lz_32.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.maxwell.lz_32.ratio_1
  value: 1.52023714159883
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_1
  value: 1.6390692509565852
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: 0.44746158385824797
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_1
  value: 1.2216116480823467
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: 0.7187960206023343
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_1
  value: 1.0423027847564048
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_32.ratio_1
  value: 67.66762313872272
  stderr: 0.0
- name: centre_gamma.maxwell.lz_32.ratio_25
  value: 0.7895260412159189
  stderr: 0.0017977961513456011
- name: bulk_gamma.maxwell.lz_32.ratio_25
  value: 0.7567626324601602
  stderr: 0.0007289466353757008
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: 0.5673234728267786
  stderr: 0.00040851677377184764
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_25
  value: 0.06732347282677864
  stderr: 0.00040851677377184764
- name: peak_area_fraction.maxwell.lz_32.ratio_25
  value: 0.11836190456785022
  stderr: 0.00023274831405631496
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: 1.1711463965186033
  stderr: 0.007246042010232688
- name: recollision_fraction.maxwell.lz_32.ratio_25
  value: 0.09025020833333333
  stderr: 0.0000701924349669343
- name: sampled_collisions.maxwell.lz_32.ratio_25
  value: 9600000.0
  stderr: 0.0
- name: regime.maxwell.lz_32.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.maxwell.lz_32.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.maxwell.lz_32.ratio_25
  value: -2.1720539459218022
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_25
  value: -5.3454545049754225
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: -0.9291298793375479
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_25
  value: -0.9606778349125431
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: 2.5212524696882914
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_25
  value: 0.6262973171589109
  stderr: 1.0
- name: centre_gamma.maxwell.lz_128.ratio_1
  value: 0.9447471876881578
  stderr: 0.005557563221085481
- name: bulk_gamma.maxwell.lz_128.ratio_1
  value: 1.0772492735458465
  stderr: 0.0032826884504077915
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: 0.5606600234956969
  stderr: 0.00024745517609358296
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_1
  value: 0.06066002349569688
  stderr: 0.00024745517609358296
- name: peak_area_fraction.maxwell.lz_128.ratio_1
  value: 0.36938839865682865
  stderr: 0.0020828277141069717
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: 5.690840430840435
  stderr: 0.25140847777347325
- name: recollision_fraction.maxwell.lz_128.ratio_1
  value: 0.15182
  stderr: 0.00017046289958934973
- name: sampled_collisions.maxwell.lz_128.ratio_1
  value: 38400000.0
  stderr: 0.0
- name: regime.maxwell.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationary.maxwell.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.maxwell.lz_128.ratio_1
  value: -0.14753454958558918
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_1
  value: 0.031019685154508075
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: 0.8521754849437241
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_1
  value: 0.689391214507828
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: -0.4000236233732028
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_1
  value: 0.6963853372536281
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_128.ratio_1
  value: 49.07599246132206
  stderr: 0.0
- name: centre_gamma.maxwell.lz_128.ratio_25
  value: 0.9480340807222365
  stderr: 0.014430508652726815
- name: bulk_gamma.maxwell.lz_128.ratio_25
  value: 1.058685681931847
  stderr: 0.01078916945600723
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: 0.5763888884135323
  stderr: 0.0005986956534850622
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_25
  value: 0.07638888841353231
  stderr: 0.0005986956534850622
- name: peak_area_fraction.maxwell.lz_128.ratio_25
  value: 0.21009648773236428
  stderr: 0.002034381682140473
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: 7.1056014070813776
  stderr: 0.17845454459680735
- name: recollision_fraction.maxwell.lz_128.ratio_25
  value: 0.142634375
  stderr: 0.00014646679491068523
- name: sampled_collisions.maxwell.lz_128.ratio_25
  value: 38400000.0
  stderr: 0.0
- name: regime.maxwell.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationary.maxwell.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.maxwell.lz_128.ratio_25
  value: -0.01845060357786104
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_25
  value: -0.41917633532163673
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: 0.005520445381458721
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_25
  value: -1.1534907966436383
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: -0.40717785074576585
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_25
  value: -1.4385595299735014
  stderr: 1.0
- name: centre_gamma_spread.maxwell.lz_32.ratio_25_minus_ratio_1
  value: -0.1200006022495137
  stderr: 0.0022900168387076417
- name: centre_gamma_spread.maxwell.lz_128.ratio_25_minus_ratio_1
  value: 0.0032868930340786973
  stderr: 0.015463702303548963
- name: spread_fit.maxwell.points
  value: 1.0
  stderr: 0.0
- name: spread_fit.maxwell.fitted
  value: 0.0
  stderr: 0.0
- name: spread_fit.maxwell.limit
  value: .nan
  stderr: .nan
- name: spread_fit.maxwell.amplitude
  value: .nan
  stderr: .nan
- name: spread_fit.maxwell.exponent
  value: .nan
  stderr: .nan
- name: spread_fit.maxwell.chi2
  value: .nan
  stderr: 0.0
- name: spread_fit.maxwell.dof
  value: .nan
  stderr: 0.0
- name: spread_fit.maxwell.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.maxwell.ratio_1.fitted
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.maxwell.ratio_1.limit
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.maxwell.ratio_1.amplitude
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.maxwell.ratio_1.exponent
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.maxwell.ratio_1.chi2
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.maxwell.ratio_1.dof
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.maxwell.ratio_1.p_value
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.maxwell.ratio_25.fitted
  value: 0.0
  stderr: 0.0
- name: centre_gamma_fit.maxwell.ratio_25.limit
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.maxwell.ratio_25.amplitude
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.maxwell.ratio_25.exponent
  value: .nan
  stderr: .nan
- name: centre_gamma_fit.maxwell.ratio_25.chi2
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.maxwell.ratio_25.dof
  value: .nan
  stderr: 0.0
- name: centre_gamma_fit.maxwell.ratio_25.p_value
  value: .nan
  stderr: 0.0
