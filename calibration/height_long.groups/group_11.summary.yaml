target: height_long
quality: paper
seed: 2007103206
seeds: 'PCG64Mcg seeded with SplitMix64 of the base seed and the job''s coordinates (per target: CONVENTIONS.md, "Seeds and determinism"); one stream per job'
code_version: 0.1.0+d8990b71e7c8.src-1118c6c8484f05f9
replicas: 18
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
  value: 0.9091532650746945
  stderr: 0.0017953645311407694
  headline: true
- name: bulk_gamma.main.lz_16.ratio_1
  value: 0.9107245806726667
  stderr: 0.0013179736948036526
- name: heavy_share_of_central_half.main.lz_16.ratio_1
  value: 0.5085801433094068
  stderr: 0.00025047658981971495
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_1
  value: 0.008580143309406818
  stderr: 0.00025047658981971495
- name: peak_area_fraction.main.lz_16.ratio_1
  value: 0.1074080246283523
  stderr: 0.00008725929378808766
- name: transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: 0.8363830065836474
  stderr: 0.0029374280628620577
- name: recollision_fraction.main.lz_16.ratio_1
  value: 0.08061564814814814
  stderr: 0.00008253508077552115
- name: sampled_collisions.main.lz_16.ratio_1
  value: 10800000.0
  stderr: 0.0
- name: regime.main.lz_16.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_16.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_16.ratio_1
  value: 0.08031098443087478
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_1
  value: 0.08373622047386754
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_1
  value: -0.6603487182879465
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_1
  value: -1.0652305290237745
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_1
  value: -1.1257302425931182
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_1
  value: -0.2808779067562208
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_16.ratio_1
  value: 84.3683936267953
  stderr: 0.0
- name: centre_gamma.main.lz_16.ratio_5
  value: 0.7202843724612035
  stderr: 0.0008338816851836081
  headline: true
- name: bulk_gamma.main.lz_16.ratio_5
  value: 0.7029906379798775
  stderr: 0.0007623985744832896
- name: heavy_share_of_central_half.main.lz_16.ratio_5
  value: 0.5375565107101944
  stderr: 0.00023793917998347384
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_5
  value: 0.03755651071019439
  stderr: 0.00023793917998347384
- name: peak_area_fraction.main.lz_16.ratio_5
  value: 0.11116269868030171
  stderr: 0.00010827374877031199
- name: transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: 0.9751176731737604
  stderr: 0.004097832318181113
- name: recollision_fraction.main.lz_16.ratio_5
  value: 0.08411759259259259
  stderr: 0.00009755174987572837
- name: sampled_collisions.main.lz_16.ratio_5
  value: 10800000.0
  stderr: 0.0
- name: regime.main.lz_16.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_16.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_16.ratio_5
  value: 0.37289011320186166
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_5
  value: 0.7328745054156287
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_5
  value: -0.5572123265735077
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_5
  value: -1.2911653187641476
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_5
  value: 0.7697893418321169
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_5
  value: 0.6514428708700993
  stderr: 1.0
- name: centre_gamma.main.lz_16.ratio_25
  value: 0.6047512317960932
  stderr: 0.0009643294727412084
  headline: true
- name: bulk_gamma.main.lz_16.ratio_25
  value: 0.579496720405619
  stderr: 0.0008148281654628261
- name: heavy_share_of_central_half.main.lz_16.ratio_25
  value: 0.5719649372085978
  stderr: 0.00020581359850068857
- name: heavy_share_of_central_half_minus_mixture.main.lz_16.ratio_25
  value: 0.07196493720859776
  stderr: 0.00020581359850068857
- name: peak_area_fraction.main.lz_16.ratio_25
  value: 0.12540904224262325
  stderr: 0.00013015255958179865
- name: transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: 1.1443964529161192
  stderr: 0.005729270749633948
- name: recollision_fraction.main.lz_16.ratio_25
  value: 0.08705601851851852
  stderr: 0.00007558968602542342
- name: sampled_collisions.main.lz_16.ratio_25
  value: 10800000.0
  stderr: 0.0
- name: regime.main.lz_16.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_16.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_16.ratio_25
  value: -0.4035844491042415
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_16.ratio_25
  value: -0.4326834789218638
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_16.ratio_25
  value: -0.10232253672683049
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_16.ratio_25
  value: -0.3531650391910736
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_16.ratio_25
  value: -0.6356777655136079
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_16.ratio_25
  value: 1.2779908208366053
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_1
  value: 0.9003849457792464
  stderr: 0.0010204192377419852
  headline: true
- name: bulk_gamma.main.lz_32.ratio_1
  value: 0.9081192144237467
  stderr: 0.0007397221711367185
- name: heavy_share_of_central_half.main.lz_32.ratio_1
  value: 0.5256478459343944
  stderr: 0.0003523927297575041
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_1
  value: 0.025647845934394398
  stderr: 0.0003523927297575041
- name: peak_area_fraction.main.lz_32.ratio_1
  value: 0.12003730861852362
  stderr: 0.0001082844728591048
- name: transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 0.927307321069628
  stderr: 0.006697228457161889
- name: recollision_fraction.main.lz_32.ratio_1
  value: 0.08701453703703704
  stderr: 0.0000783337453699305
- name: sampled_collisions.main.lz_32.ratio_1
  value: 21600000.0
  stderr: 0.0
- name: regime.main.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_32.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_32.ratio_1
  value: 0.04862871034236083
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_1
  value: -0.3704134358594558
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_1
  value: 0.2792394576750315
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_1
  value: -1.3552499403262914
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_1
  value: 0.3611238826701807
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_1
  value: 0.5534642849161617
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_32.ratio_1
  value: 81.08792534945934
  stderr: 0.0
- name: centre_gamma.main.lz_32.ratio_5
  value: 0.8367490246976926
  stderr: 0.000947538164747053
  headline: true
- name: bulk_gamma.main.lz_32.ratio_5
  value: 0.8194589100800558
  stderr: 0.000622500142162819
- name: heavy_share_of_central_half.main.lz_32.ratio_5
  value: 0.5429784463530161
  stderr: 0.00023381800319013658
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_5
  value: 0.042978446353016064
  stderr: 0.00023381800319013658
- name: peak_area_fraction.main.lz_32.ratio_5
  value: 0.11355544298533163
  stderr: 0.00008682148248761274
- name: transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 1.0718185278242205
  stderr: 0.0036614578736510134
- name: recollision_fraction.main.lz_32.ratio_5
  value: 0.088115
  stderr: 0.000046198633372538154
- name: sampled_collisions.main.lz_32.ratio_5
  value: 21600000.0
  stderr: 0.0
- name: regime.main.lz_32.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_32.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_32.ratio_5
  value: 0.7753746605997631
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_5
  value: 0.9556706500900664
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_5
  value: 0.12168137352783433
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_5
  value: 1.0266276787238813
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_5
  value: 1.5531555061515592
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_5
  value: -2.5064565898980224
  stderr: 1.0
- name: centre_gamma.main.lz_32.ratio_25
  value: 0.7895141316323522
  stderr: 0.0011873478392298916
  headline: true
- name: bulk_gamma.main.lz_32.ratio_25
  value: 0.7598610220537945
  stderr: 0.0007811540283805631
- name: heavy_share_of_central_half.main.lz_32.ratio_25
  value: 0.5646826935191609
  stderr: 0.00023729739895594361
- name: heavy_share_of_central_half_minus_mixture.main.lz_32.ratio_25
  value: 0.0646826935191609
  stderr: 0.00023729739895594361
- name: peak_area_fraction.main.lz_32.ratio_25
  value: 0.12429111173353803
  stderr: 0.00020229699601725137
- name: transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: 1.2106812705043748
  stderr: 0.005375354481227969
- name: recollision_fraction.main.lz_32.ratio_25
  value: 0.08931175925925926
  stderr: 0.000059303322227961745
- name: sampled_collisions.main.lz_32.ratio_25
  value: 21600000.0
  stderr: 0.0
- name: regime.main.lz_32.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_32.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_32.ratio_25
  value: -0.07566353116052324
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_32.ratio_25
  value: -0.4019034310167639
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_32.ratio_25
  value: -0.41361035951719727
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_32.ratio_25
  value: 0.4987096803110326
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_32.ratio_25
  value: 0.18727004922576682
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_32.ratio_25
  value: -0.9199646874136833
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_1
  value: 0.8736860683869253
  stderr: 0.0012624043192531072
  headline: true
- name: bulk_gamma.main.lz_64.ratio_1
  value: 0.918494914772211
  stderr: 0.0006607668862160929
- name: heavy_share_of_central_half.main.lz_64.ratio_1
  value: 0.5563855460975058
  stderr: 0.0002581040204035497
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_1
  value: 0.05638554609750579
  stderr: 0.0002581040204035497
- name: peak_area_fraction.main.lz_64.ratio_1
  value: 0.17421103884835942
  stderr: 0.00014288852128783444
- name: transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: 1.6083413266059452
  stderr: 0.010715069774329917
- name: recollision_fraction.main.lz_64.ratio_1
  value: 0.10042740740740741
  stderr: 0.00005644101911506985
- name: sampled_collisions.main.lz_64.ratio_1
  value: 43200000.0
  stderr: 0.0
- name: regime.main.lz_64.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_64.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_64.ratio_1
  value: -1.4176779263506092
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_1
  value: -2.041329768746535
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_1
  value: -1.5271746811187454
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_1
  value: -0.37705641797985834
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_1
  value: 1.5437150779940525
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_1
  value: 1.7208422060329578
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_64.ratio_1
  value: 100.0397252730828
  stderr: 0.0
- name: centre_gamma.main.lz_64.ratio_5
  value: 0.852137629894002
  stderr: 0.000770344518058084
  headline: true
- name: bulk_gamma.main.lz_64.ratio_5
  value: 0.8697113525887459
  stderr: 0.0008195190290654869
- name: heavy_share_of_central_half.main.lz_64.ratio_5
  value: 0.563583892431031
  stderr: 0.0002737773439813902
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_5
  value: 0.06358389243103102
  stderr: 0.0002737773439813902
- name: peak_area_fraction.main.lz_64.ratio_5
  value: 0.16106475310547974
  stderr: 0.00017528325856244805
- name: transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: 1.7691884283012587
  stderr: 0.01602902492603724
- name: recollision_fraction.main.lz_64.ratio_5
  value: 0.0991467361111111
  stderr: 0.0000717604506981701
- name: sampled_collisions.main.lz_64.ratio_5
  value: 43200000.0
  stderr: 0.0
- name: regime.main.lz_64.ratio_5
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_64.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_64.ratio_5
  value: -2.7384575270821765
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_5
  value: -0.9199861082202475
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_5
  value: 2.5760107762890865
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_5
  value: -0.1950265721485983
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_5
  value: 0.3147574967708328
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_5
  value: -0.3995218869638752
  stderr: 1.0
- name: centre_gamma.main.lz_64.ratio_25
  value: 0.8257092901524417
  stderr: 0.0010579291236618776
  headline: true
- name: bulk_gamma.main.lz_64.ratio_25
  value: 0.8198803173792577
  stderr: 0.0005485953213755147
- name: heavy_share_of_central_half.main.lz_64.ratio_25
  value: 0.5736237692176664
  stderr: 0.000252571867214715
- name: heavy_share_of_central_half_minus_mixture.main.lz_64.ratio_25
  value: 0.07362376921766645
  stderr: 0.000252571867214715
- name: peak_area_fraction.main.lz_64.ratio_25
  value: 0.13599195713522177
  stderr: 0.0001896046916077576
- name: transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: 1.6744090774631395
  stderr: 0.014539306811028814
- name: recollision_fraction.main.lz_64.ratio_25
  value: 0.09556171296296297
  stderr: 0.000060934449129341936
- name: sampled_collisions.main.lz_64.ratio_25
  value: 43200000.0
  stderr: 0.0
- name: regime.main.lz_64.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.main.lz_64.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_64.ratio_25
  value: 0.7358157773569036
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_64.ratio_25
  value: -0.06544178377531674
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_64.ratio_25
  value: -0.47962753088281695
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_64.ratio_25
  value: -0.8198130445785459
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_64.ratio_25
  value: -0.4933646384717118
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_64.ratio_25
  value: -1.7189153379971194
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_1
  value: 0.9486151450128065
  stderr: 0.005340955141293344
  headline: true
- name: bulk_gamma.main.lz_128.ratio_1
  value: 1.0903547193807936
  stderr: 0.004173410425800746
- name: heavy_share_of_central_half.main.lz_128.ratio_1
  value: 0.5636063624836334
  stderr: 0.00016426394376508493
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_1
  value: 0.06360636248363338
  stderr: 0.00016426394376508493
- name: peak_area_fraction.main.lz_128.ratio_1
  value: 0.3485540723726962
  stderr: 0.0013927007933331812
- name: transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 5.478225456928221
  stderr: 0.1133066913541108
- name: recollision_fraction.main.lz_128.ratio_1
  value: 0.14996296296296296
  stderr: 0.00012888412104909434
- name: sampled_collisions.main.lz_128.ratio_1
  value: 86400000.0
  stderr: 0.0
- name: regime.main.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_128.ratio_1
  value: 0.8720209535884413
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_1
  value: 0.8394447256121988
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_1
  value: 0.15641429749454
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_1
  value: -0.4246579080759149
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_1
  value: 1.2226829398679302
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_1
  value: -0.013134224667149395
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_128.ratio_1
  value: 45.28635751993512
  stderr: 0.0
- name: centre_gamma.main.lz_128.ratio_5
  value: 0.961193591162455
  stderr: 0.00807346810680205
  headline: true
- name: bulk_gamma.main.lz_128.ratio_5
  value: 1.0868963644589547
  stderr: 0.005371891536663891
- name: heavy_share_of_central_half.main.lz_128.ratio_5
  value: 0.5674494324728718
  stderr: 0.00021047038063269245
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_5
  value: 0.06744943247287183
  stderr: 0.00021047038063269245
- name: peak_area_fraction.main.lz_128.ratio_5
  value: 0.31420106764149747
  stderr: 0.001438864440547722
- name: transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: 5.981316621786159
  stderr: 0.08540360610087601
- name: recollision_fraction.main.lz_128.ratio_5
  value: 0.14871122685185184
  stderr: 0.0001043560953108161
- name: sampled_collisions.main.lz_128.ratio_5
  value: 86400000.0
  stderr: 0.0
- name: regime.main.lz_128.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_128.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_128.ratio_5
  value: -1.1941045737910188
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_5
  value: -1.3981027784375295
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_5
  value: -0.3155024736231808
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_5
  value: 0.9416979846226051
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_5
  value: -0.49395542144831356
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_5
  value: -0.9090855762066308
  stderr: 1.0
- name: centre_gamma.main.lz_128.ratio_25
  value: 0.9293609457763159
  stderr: 0.006189431185291338
  headline: true
- name: bulk_gamma.main.lz_128.ratio_25
  value: 1.0528702202987548
  stderr: 0.00503117476757906
- name: heavy_share_of_central_half.main.lz_128.ratio_25
  value: 0.5765129237010569
  stderr: 0.00036017396814059486
- name: heavy_share_of_central_half_minus_mixture.main.lz_128.ratio_25
  value: 0.07651292370105689
  stderr: 0.00036017396814059486
- name: peak_area_fraction.main.lz_128.ratio_25
  value: 0.1990251198388094
  stderr: 0.00170045183401433
- name: transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 6.970977060840156
  stderr: 0.10626250251768718
- name: recollision_fraction.main.lz_128.ratio_25
  value: 0.14257747685185185
  stderr: 0.0001577869775759529
- name: sampled_collisions.main.lz_128.ratio_25
  value: 86400000.0
  stderr: 0.0
- name: regime.main.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_128.ratio_25
  value: -0.02727223093520604
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_128.ratio_25
  value: -0.39683115206703207
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_128.ratio_25
  value: 0.01102035840972041
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_128.ratio_25
  value: 0.2846094764613674
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_128.ratio_25
  value: 0.8943812410556434
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_128.ratio_25
  value: 0.1945597194358129
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_1
  value: 3.022674070348237
  stderr: 0.13700970614080085
  headline: true
- name: bulk_gamma.main.lz_256.ratio_1
  value: 2.44682685557875
  stderr: 0.13115089201114793
- name: heavy_share_of_central_half.main.lz_256.ratio_1
  value: 0.545974435554839
  stderr: 0.00012515093070184115
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_1
  value: 0.045974435554839044
  stderr: 0.00012515093070184115
- name: peak_area_fraction.main.lz_256.ratio_1
  value: 0.5352280763997924
  stderr: 0.01570350073679322
- name: transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: 2.4568950968895296
  stderr: 0.050683760003050936
- name: recollision_fraction.main.lz_256.ratio_1
  value: 0.19507911458333332
  stderr: 0.0005958203246920474
- name: sampled_collisions.main.lz_256.ratio_1
  value: 172800000.0
  stderr: 0.0
- name: regime.main.lz_256.ratio_1
  value: 2.0
  stderr: 0.0
- name: stationary.main.lz_256.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_256.ratio_1
  value: 0.03826921366322423
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_1
  value: 1.3173359317792002
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_1
  value: 1.6467457543297355
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_1
  value: -1.865922570586618
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_1
  value: -1.0938702946710175
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_1
  value: 0.1601276078057607
  stderr: 1.0
- name: equipartition_max_abs_z.main.lz_256.ratio_1
  value: 20.67935784134594
  stderr: 0.0
- name: centre_gamma.main.lz_256.ratio_5
  value: 3.0454460026957544
  stderr: 0.11956278241336593
  headline: true
- name: bulk_gamma.main.lz_256.ratio_5
  value: 2.4163222840036265
  stderr: 0.08650193521807278
- name: heavy_share_of_central_half.main.lz_256.ratio_5
  value: 0.5460969697337311
  stderr: 0.0001503303741490605
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_5
  value: 0.04609696973373112
  stderr: 0.0001503303741490605
- name: peak_area_fraction.main.lz_256.ratio_5
  value: 0.5340827605415832
  stderr: 0.012725560989548326
- name: transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: 2.3375916691382628
  stderr: 0.05353423606098987
- name: recollision_fraction.main.lz_256.ratio_5
  value: 0.1955147974537037
  stderr: 0.0008323990199302818
- name: sampled_collisions.main.lz_256.ratio_5
  value: 172800000.0
  stderr: 0.0
- name: regime.main.lz_256.ratio_5
  value: 2.0
  stderr: 0.0
- name: stationary.main.lz_256.ratio_5
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_256.ratio_5
  value: -0.24911593271090238
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_5
  value: 0.13786099368774007
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_5
  value: 0.6388145520447818
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_5
  value: -0.7170299796548257
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_5
  value: 0.6817422271004159
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_5
  value: 0.6338776444270402
  stderr: 1.0
- name: centre_gamma.main.lz_256.ratio_25
  value: 3.1518397708388877
  stderr: 0.15011075680586336
  headline: true
- name: bulk_gamma.main.lz_256.ratio_25
  value: 2.698334072683591
  stderr: 0.19201622786813183
- name: heavy_share_of_central_half.main.lz_256.ratio_25
  value: 0.5520253314802172
  stderr: 0.0006855312559937068
- name: heavy_share_of_central_half_minus_mixture.main.lz_256.ratio_25
  value: 0.05202533148021715
  stderr: 0.0006855312559937068
- name: peak_area_fraction.main.lz_256.ratio_25
  value: 0.34586067054322756
  stderr: 0.01731712099810024
- name: transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: 2.452116220707243
  stderr: 0.07566990307241654
- name: recollision_fraction.main.lz_256.ratio_25
  value: 0.19992484375
  stderr: 0.000998838869479736
- name: sampled_collisions.main.lz_256.ratio_25
  value: 172800000.0
  stderr: 0.0
- name: regime.main.lz_256.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationary.main.lz_256.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.main.lz_256.ratio_25
  value: -0.6454994181038756
  stderr: 1.0
- name: stationarity_z.bulk_gamma.main.lz_256.ratio_25
  value: -0.2078642602007755
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.main.lz_256.ratio_25
  value: -0.5242357974859196
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.main.lz_256.ratio_25
  value: -0.5083226673263737
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.main.lz_256.ratio_25
  value: -0.45415841246448674
  stderr: 1.0
- name: stationarity_z.recollision_fraction.main.lz_256.ratio_25
  value: -0.7674581535725851
  stderr: 1.0
- name: centre_gamma_spread.main.lz_16.ratio_25_minus_ratio_1
  value: -0.30440203327860127
  stderr: 0.0020379561162291136
- name: centre_gamma_spread.main.lz_32.ratio_25_minus_ratio_1
  value: -0.11087081414689426
  stderr: 0.0015655830581856162
- name: centre_gamma_spread.main.lz_64.ratio_25_minus_ratio_1
  value: -0.04797677823448365
  stderr: 0.0016470818728772682
- name: centre_gamma_spread.main.lz_128.ratio_25_minus_ratio_1
  value: -0.019254199236490632
  stderr: 0.008175259030683049
- name: centre_gamma_spread.main.lz_256.ratio_25_minus_ratio_1
  value: 0.1291657004906508
  stderr: 0.20323606689172485
- name: spread_fit.main.points
  value: 5.0
  stderr: 0.0
- name: spread_fit.main.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.main.limit
  value: -0.016250723842847467
  stderr: 0.004086275819933618
  headline: true
- name: spread_fit.main.amplitude
  value: -24.538159492701986
  stderr: 3.756454054102448
- name: spread_fit.main.exponent
  value: 1.603078827660394
  stderr: 0.059213623674274865
- name: spread_fit.main.chi2
  value: 1.4422856433542952
  stderr: 0.0
- name: spread_fit.main.dof
  value: 2.0
  stderr: 0.0
- name: spread_fit.main.p_value
  value: 0.4861963026687043
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.limit
  value: 0.8615175424120067
  stderr: 0.014398959798472765
- name: centre_gamma_fit.main.ratio_1.amplitude
  value: 0.2777545986611761
  stderr: 0.13069746449460728
- name: centre_gamma_fit.main.ratio_1.exponent
  value: 0.6075541473216259
  stderr: 0.2608253451452187
- name: centre_gamma_fit.main.ratio_1.chi2
  value: 523.301271070142
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_1.p_value
  value: 2.3258023266695952e-114
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.limit
  value: 0.8565281978800015
  stderr: 0.0011238363827549094
- name: centre_gamma_fit.main.ratio_5.amplitude
  value: -276.32433398854204
  stderr: 83.59172014877477
- name: centre_gamma_fit.main.ratio_5.exponent
  value: 2.7465630553663587
  stderr: 0.11130318354906202
- name: centre_gamma_fit.main.ratio_5.chi2
  value: 508.155675566432
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_5.p_value
  value: 4.5226926663834935e-111
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.limit
  value: 0.8422661562834864
  stderr: 0.001940391373079478
- name: centre_gamma_fit.main.ratio_25.amplitude
  value: -85.15012789176268
  stderr: 13.810066321037352
- name: centre_gamma_fit.main.ratio_25.exponent
  value: 2.121648004988326
  stderr: 0.06088422428909022
- name: centre_gamma_fit.main.ratio_25.chi2
  value: 464.94205410387724
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.dof
  value: 2.0
  stderr: 0.0
- name: centre_gamma_fit.main.ratio_25.p_value
  value: 1.0942479683857363e-101
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_1
  value: 0.9759062500056377
  stderr: 0.0012171138968409066
- name: bulk_gamma.elastic.lz_16.ratio_1
  value: 0.973767618822735
  stderr: 0.0008897400390242239
- name: heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: 0.5020022129704782
  stderr: 0.00018700305642229954
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_1
  value: 0.002002212970478201
  stderr: 0.00018700305642229954
- name: peak_area_fraction.elastic.lz_16.ratio_1
  value: 0.11303703487867567
  stderr: 0.00009331253634689149
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: 0.7151600335926676
  stderr: 0.003151977289918212
- name: recollision_fraction.elastic.lz_16.ratio_1
  value: 0.07764101851851851
  stderr: 0.00009852775533304046
- name: sampled_collisions.elastic.lz_16.ratio_1
  value: 10800000.0
  stderr: 0.0
- name: regime.elastic.lz_16.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_16.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_16.ratio_1
  value: 0.07118060705899366
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_1
  value: -0.2509874202742599
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_1
  value: -0.6218244751418561
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_1
  value: -1.7607482142412922
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_1
  value: -0.05565388925864484
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_1
  value: 0.9049167971602171
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_16.ratio_1
  value: 41.968573188680885
  stderr: 0.0
- name: centre_gamma.elastic.lz_16.ratio_25
  value: 0.6963337287093236
  stderr: 0.001136444465884375
- name: bulk_gamma.elastic.lz_16.ratio_25
  value: 0.6676963988571254
  stderr: 0.0007422663948193394
- name: heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: 0.5752527656849928
  stderr: 0.0001950831324532431
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_16.ratio_25
  value: 0.07525276568499284
  stderr: 0.0001950831324532431
- name: peak_area_fraction.elastic.lz_16.ratio_25
  value: 0.13045304039501832
  stderr: 0.00009346044245983788
- name: transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: 0.9492476473321423
  stderr: 0.004972264376749344
- name: recollision_fraction.elastic.lz_16.ratio_25
  value: 0.08334842592592592
  stderr: 0.00007441401097543467
- name: sampled_collisions.elastic.lz_16.ratio_25
  value: 10800000.0
  stderr: 0.0
- name: regime.elastic.lz_16.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_16.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_16.ratio_25
  value: -0.7461444608888554
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_16.ratio_25
  value: -0.956556443810743
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_16.ratio_25
  value: 0.9167449647692563
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_16.ratio_25
  value: -0.379116316682755
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_16.ratio_25
  value: 0.6584719324057487
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_16.ratio_25
  value: -1.8203953123283632
  stderr: 1.0
- name: centre_gamma.elastic.lz_32.ratio_1
  value: 0.9952900655680129
  stderr: 0.001216653372985301
- name: bulk_gamma.elastic.lz_32.ratio_1
  value: 0.9935019333604954
  stderr: 0.0006502755076510468
- name: heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: 0.501510106134241
  stderr: 0.00040791145975362076
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_1
  value: 0.0015101061342409627
  stderr: 0.00040791145975362076
- name: peak_area_fraction.elastic.lz_32.ratio_1
  value: 0.11437297454173845
  stderr: 0.0000932173863680517
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: 0.6828208373501319
  stderr: 0.0027855206140796644
- name: recollision_fraction.elastic.lz_32.ratio_1
  value: 0.08158796296296296
  stderr: 0.00005218536725438334
- name: sampled_collisions.elastic.lz_32.ratio_1
  value: 21600000.0
  stderr: 0.0
- name: regime.elastic.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_32.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_32.ratio_1
  value: 1.5960309764031204
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_1
  value: 0.7977636242426774
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_1
  value: -0.38670105623844225
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_1
  value: 0.5950519378925204
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_1
  value: 0.95799992759122
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_1
  value: -1.1286617467896503
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_32.ratio_1
  value: 42.14519160819575
  stderr: 0.0
- name: centre_gamma.elastic.lz_32.ratio_25
  value: 0.9250446504975639
  stderr: 0.0013026011226106207
- name: bulk_gamma.elastic.lz_32.ratio_25
  value: 0.9029733022488659
  stderr: 0.0007372675719162055
- name: heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: 0.5561648233273856
  stderr: 0.00034309370213532296
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_32.ratio_25
  value: 0.05616482332738559
  stderr: 0.00034309370213532296
- name: peak_area_fraction.elastic.lz_32.ratio_25
  value: 0.14820773500106288
  stderr: 0.00019153802061924337
- name: transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: 0.8307781351355877
  stderr: 0.004230185433658955
- name: recollision_fraction.elastic.lz_32.ratio_25
  value: 0.08524416666666666
  stderr: 0.00005813399648089712
- name: sampled_collisions.elastic.lz_32.ratio_25
  value: 21600000.0
  stderr: 0.0
- name: regime.elastic.lz_32.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_32.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_32.ratio_25
  value: 0.09217923920350675
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_32.ratio_25
  value: 0.7588338259801662
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_32.ratio_25
  value: -0.13132083034905934
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_32.ratio_25
  value: 0.1208392606001156
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_32.ratio_25
  value: -0.6823368886720718
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_32.ratio_25
  value: 2.2168907948212375
  stderr: 1.0
- name: centre_gamma.elastic.lz_64.ratio_1
  value: 0.998220438931759
  stderr: 0.0010894176650019635
- name: bulk_gamma.elastic.lz_64.ratio_1
  value: 0.9983066084727402
  stderr: 0.0006531659062804048
- name: heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: 0.5006734480068559
  stderr: 0.00047543494487227347
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_1
  value: 0.0006734480068558701
  stderr: 0.00047543494487227347
- name: peak_area_fraction.elastic.lz_64.ratio_1
  value: 0.11520301406767978
  stderr: 0.00011813020319050069
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: 0.6636959361497994
  stderr: 0.0034105859520597603
- name: recollision_fraction.elastic.lz_64.ratio_1
  value: 0.08371210648148149
  stderr: 0.00005341123625422115
- name: sampled_collisions.elastic.lz_64.ratio_1
  value: 43200000.0
  stderr: 0.0
- name: regime.elastic.lz_64.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_64.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_64.ratio_1
  value: -0.25470423014981564
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_1
  value: -0.6552567415598634
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_1
  value: -2.285022633253838
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_1
  value: 1.452576119580501
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_1
  value: 0.9461473351944883
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_1
  value: -1.2895870095203092
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_64.ratio_1
  value: 41.009019867185174
  stderr: 0.0
- name: centre_gamma.elastic.lz_64.ratio_25
  value: 0.9933774813032084
  stderr: 0.0013459239413959418
- name: bulk_gamma.elastic.lz_64.ratio_25
  value: 0.9853441813381358
  stderr: 0.0007028831274402199
- name: heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: 0.5307519952125126
  stderr: 0.00035404543816239703
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_64.ratio_25
  value: 0.030751995212512595
  stderr: 0.00035404543816239703
- name: peak_area_fraction.elastic.lz_64.ratio_25
  value: 0.16072602584554757
  stderr: 0.00026603651367018553
- name: transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: 0.7100965661697419
  stderr: 0.004079773005777884
- name: recollision_fraction.elastic.lz_64.ratio_25
  value: 0.08595194444444444
  stderr: 0.00003785607694582728
- name: sampled_collisions.elastic.lz_64.ratio_25
  value: 43200000.0
  stderr: 0.0
- name: regime.elastic.lz_64.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_64.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_64.ratio_25
  value: 0.0131224143611366
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_64.ratio_25
  value: -0.1548383938331826
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_64.ratio_25
  value: 0.4050741538878201
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_64.ratio_25
  value: -0.2760256895194964
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_64.ratio_25
  value: 1.060575812391888
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_64.ratio_25
  value: 0.38788022717738113
  stderr: 1.0
- name: centre_gamma.elastic.lz_128.ratio_1
  value: 1.0000786769359786
  stderr: 0.0010792000128439512
- name: bulk_gamma.elastic.lz_128.ratio_1
  value: 1.0003066364581519
  stderr: 0.0003735588365813862
- name: heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: 0.5008974501222861
  stderr: 0.000547515800315782
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_1
  value: 0.0008974501222861475
  stderr: 0.000547515800315782
- name: peak_area_fraction.elastic.lz_128.ratio_1
  value: 0.11571874629631398
  stderr: 0.00013623411770815157
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: 0.6515447044665595
  stderr: 0.004264689323357859
- name: recollision_fraction.elastic.lz_128.ratio_1
  value: 0.08474851851851851
  stderr: 0.000027590575737617444
- name: sampled_collisions.elastic.lz_128.ratio_1
  value: 86400000.0
  stderr: 0.0
- name: regime.elastic.lz_128.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_128.ratio_1
  value: -0.2037431721586221
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_1
  value: 0.31249509123204705
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_1
  value: 0.816443199824456
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_1
  value: -0.17486585113369565
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_1
  value: 0.12212296091647451
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_1
  value: -0.13600934231761844
  stderr: 1.0
- name: equipartition_max_abs_z.elastic.lz_128.ratio_1
  value: 34.295271332387486
  stderr: 0.0
- name: centre_gamma.elastic.lz_128.ratio_25
  value: 0.9980781032700439
  stderr: 0.0013803048828918152
- name: bulk_gamma.elastic.lz_128.ratio_25
  value: 0.9969697524052084
  stderr: 0.0005567512260808666
- name: heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: 0.514572839010305
  stderr: 0.0005014764148447514
- name: heavy_share_of_central_half_minus_mixture.elastic.lz_128.ratio_25
  value: 0.014572839010305039
  stderr: 0.0005014764148447514
- name: peak_area_fraction.elastic.lz_128.ratio_25
  value: 0.16832882810052457
  stderr: 0.0003124029965469381
- name: transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: 0.6800022261897148
  stderr: 0.003291289731340994
- name: recollision_fraction.elastic.lz_128.ratio_25
  value: 0.08617549768518519
  stderr: 0.000030641391703587155
- name: sampled_collisions.elastic.lz_128.ratio_25
  value: 86400000.0
  stderr: 0.0
- name: regime.elastic.lz_128.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.elastic.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic.lz_128.ratio_25
  value: -0.36378385827199944
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic.lz_128.ratio_25
  value: -0.2472467374280118
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic.lz_128.ratio_25
  value: 1.1690176280538387
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic.lz_128.ratio_25
  value: -0.9668444606340956
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic.lz_128.ratio_25
  value: -0.24576997228999917
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic.lz_128.ratio_25
  value: -0.9885619088648266
  stderr: 1.0
- name: centre_gamma_spread.elastic.lz_16.ratio_25_minus_ratio_1
  value: -0.27957252129631405
  stderr: 0.001665194361605419
- name: centre_gamma_spread.elastic.lz_32.ratio_25_minus_ratio_1
  value: -0.07024541507044901
  stderr: 0.0017824183332267873
- name: centre_gamma_spread.elastic.lz_64.ratio_25_minus_ratio_1
  value: -0.0048429576285506926
  stderr: 0.0017315721483210328
- name: centre_gamma_spread.elastic.lz_128.ratio_25_minus_ratio_1
  value: -0.0020005736659347573
  stderr: 0.001752117072988381
- name: spread_fit.elastic.points
  value: 4.0
  stderr: 0.0
- name: spread_fit.elastic.fitted
  value: 1.0
  stderr: 0.0
- name: spread_fit.elastic.limit
  value: 0.007833827833110943
  stderr: 0.0019273558278686104
- name: spread_fit.elastic.amplitude
  value: -61.608424419116695
  stderr: 8.470732377092437
- name: spread_fit.elastic.exponent
  value: 1.9356094827890624
  stderr: 0.05106913933243165
- name: spread_fit.elastic.chi2
  value: 26.07141157854329
  stderr: 0.0
- name: spread_fit.elastic.dof
  value: 1.0
  stderr: 0.0
- name: spread_fit.elastic.p_value
  value: 3.290197672312063e-7
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.limit
  value: 0.9998200381943647
  stderr: 0.0010441078531691894
- name: centre_gamma_fit.elastic.ratio_1.amplitude
  value: -14.8844461247011
  stderr: 20.444688108434388
- name: centre_gamma_fit.elastic.ratio_1.exponent
  value: 2.3207829693241973
  stderr: 0.503649559746118
- name: centre_gamma_fit.elastic.ratio_1.chi2
  value: 0.5650577942178201
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_1.p_value
  value: 0.4522295282565355
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.fitted
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.limit
  value: 1.007842169809784
  stderr: 0.0014866477957430368
- name: centre_gamma_fit.elastic.ratio_25.amplitude
  value: -70.01746796350176
  stderr: 6.678897812951029
- name: centre_gamma_fit.elastic.ratio_25.exponent
  value: 1.9528450381529059
  stderr: 0.03552103673443604
- name: centre_gamma_fit.elastic.ratio_25.chi2
  value: 35.3630902055039
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.dof
  value: 1.0
  stderr: 0.0
- name: centre_gamma_fit.elastic.ratio_25.p_value
  value: 2.736233559477376e-9
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_32.ratio_1
  value: 1.000091760099104
  stderr: 0.0016077374909634465
- name: bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: 1.0002315434138598
  stderr: 0.0009467321403541136
- name: heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: 0.5000834979218169
  stderr: 0.00027154514294659774
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_32.ratio_1
  value: 0.00008349792181694404
  stderr: 0.00027154514294659774
- name: peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.10575570351783116
  stderr: 0.00008327631291377324
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: 0.6577011123163613
  stderr: 0.00231428005113418
- name: recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: 0.08283384259259259
  stderr: 0.00005829410986347828
- name: sampled_collisions.elastic_maxwell.lz_32.ratio_1
  value: 21600000.0
  stderr: 0.0
- name: regime.elastic_maxwell.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic_maxwell.lz_32.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic_maxwell.lz_32.ratio_1
  value: -0.7431110624136483
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_32.ratio_1
  value: -1.0176226547556901
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_32.ratio_1
  value: 0.16737071439068757
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_32.ratio_1
  value: -0.9527624266776987
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_32.ratio_1
  value: -0.3404750726509704
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_32.ratio_1
  value: 1.0788534181951814
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_32.ratio_1
  value: 2.345601667136883
  stderr: 0.0
- name: centre_gamma.elastic_maxwell.lz_128.ratio_1
  value: 0.9995702307435217
  stderr: 0.00171773069848423
- name: bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: 1.000194623550149
  stderr: 0.00046975113919103036
- name: heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: 0.5013437258288376
  stderr: 0.0004902249813336153
- name: heavy_share_of_central_half_minus_mixture.elastic_maxwell.lz_128.ratio_1
  value: 0.001343725828837572
  stderr: 0.0004902249813336153
- name: peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.10360622619950993
  stderr: 0.00018296052667953426
- name: transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: 0.6600763882000628
  stderr: 0.00251164658793946
- name: recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.08503004629629629
  stderr: 0.0000332351988328472
- name: sampled_collisions.elastic_maxwell.lz_128.ratio_1
  value: 86400000.0
  stderr: 0.0
- name: regime.elastic_maxwell.lz_128.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.elastic_maxwell.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.elastic_maxwell.lz_128.ratio_1
  value: 0.8614972231873866
  stderr: 1.0
- name: stationarity_z.bulk_gamma.elastic_maxwell.lz_128.ratio_1
  value: 0.11928221743103341
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.elastic_maxwell.lz_128.ratio_1
  value: 2.144507400020373
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.elastic_maxwell.lz_128.ratio_1
  value: 1.2899092135437888
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.elastic_maxwell.lz_128.ratio_1
  value: 0.5481576216027564
  stderr: 1.0
- name: stationarity_z.recollision_fraction.elastic_maxwell.lz_128.ratio_1
  value: 0.7994551653365856
  stderr: 1.0
- name: equipartition_max_abs_z.elastic_maxwell.lz_128.ratio_1
  value: 3.583847703132262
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
  value: 1.0646488144476027
  stderr: 0.008156522300325006
- name: bulk_gamma.lx_24.lz_128.ratio_1
  value: 1.2288132188440228
  stderr: 0.0068026676112662565
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: 0.5721751131369937
  stderr: 0.00026509711820104287
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_1
  value: 0.07217511313699365
  stderr: 0.00026509711820104287
- name: peak_area_fraction.lx_24.lz_128.ratio_1
  value: 0.3165807330402948
  stderr: 0.001906333307633271
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: 0.9967220913719466
  stderr: 0.008339859727293448
- name: recollision_fraction.lx_24.lz_128.ratio_1
  value: 0.1469955324074074
  stderr: 0.0001256012627448809
- name: sampled_collisions.lx_24.lz_128.ratio_1
  value: 43200000.0
  stderr: 0.0
- name: regime.lx_24.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationary.lx_24.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.lx_24.lz_128.ratio_1
  value: -1.00715935542414
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_1
  value: 0.4734766061423558
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_1
  value: -0.24764575178879245
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_1
  value: -0.6099381169879924
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_1
  value: 1.4567085425126416
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_1
  value: 1.5057141208258122
  stderr: 1.0
- name: equipartition_max_abs_z.lx_24.lz_128.ratio_1
  value: 60.350954796807116
  stderr: 0.0
- name: centre_gamma.lx_24.lz_128.ratio_25
  value: 0.9612358064632109
  stderr: 0.011983021399800712
- name: bulk_gamma.lx_24.lz_128.ratio_25
  value: 1.1236324306252252
  stderr: 0.009016557460393017
- name: heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: 0.5837611021061426
  stderr: 0.00031904484864917105
- name: heavy_share_of_central_half_minus_mixture.lx_24.lz_128.ratio_25
  value: 0.08376110210614263
  stderr: 0.00031904484864917105
- name: peak_area_fraction.lx_24.lz_128.ratio_25
  value: 0.17639970979996072
  stderr: 0.0019250199174555493
- name: transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: 0.9681080366268372
  stderr: 0.009066852076334016
- name: recollision_fraction.lx_24.lz_128.ratio_25
  value: 0.14509178240740742
  stderr: 0.0002758158344845682
- name: sampled_collisions.lx_24.lz_128.ratio_25
  value: 43200000.0
  stderr: 0.0
- name: regime.lx_24.lz_128.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.lx_24.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.lx_24.lz_128.ratio_25
  value: 0.1801031658363934
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_24.lz_128.ratio_25
  value: 0.7076636888440352
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_24.lz_128.ratio_25
  value: 1.6945014115419144
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_24.lz_128.ratio_25
  value: 0.43748852536477384
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_24.lz_128.ratio_25
  value: -1.3529048020267407
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_24.lz_128.ratio_25
  value: -2.250705089451957
  stderr: 1.0
- name: centre_gamma_spread.lx_24.lz_128.ratio_25_minus_ratio_1
  value: -0.10341300798439179
  stderr: 0.014495573734895108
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
  value: 1.0020897908536224
  stderr: 0.003817590770042858
- name: bulk_gamma.lx_96.lz_128.ratio_1
  value: 1.0896254538578571
  stderr: 0.002372739897969117
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: 0.5577560827762743
  stderr: 0.00018534732098533837
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_1
  value: 0.05775608277627431
  stderr: 0.00018534732098533837
- name: peak_area_fraction.lx_96.lz_128.ratio_1
  value: 0.35301410100452335
  stderr: 0.001290783115438949
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: 28.621282770627452
  stderr: 0.7679325811474247
- name: recollision_fraction.lx_96.lz_128.ratio_1
  value: 0.15646895833333332
  stderr: 0.00016536273206081234
- name: sampled_collisions.lx_96.lz_128.ratio_1
  value: 172800000.0
  stderr: 0.0
- name: regime.lx_96.lz_128.ratio_1
  value: 2.0
  stderr: 0.0
- name: stationary.lx_96.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.lx_96.lz_128.ratio_1
  value: -1.1967035696542307
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_1
  value: -0.8591717091482273
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_1
  value: -0.4553413829164458
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_1
  value: -0.023101144968912923
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_1
  value: -1.1603934565663685
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_1
  value: -0.8365799645286072
  stderr: 1.0
- name: equipartition_max_abs_z.lx_96.lz_128.ratio_1
  value: 49.34117025593665
  stderr: 0.0
- name: centre_gamma.lx_96.lz_128.ratio_25
  value: 0.989433754170796
  stderr: 0.005685229844064863
- name: bulk_gamma.lx_96.lz_128.ratio_25
  value: 1.0359571853414251
  stderr: 0.0034272889798702666
- name: heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: 0.5707788062734935
  stderr: 0.00029886837696954357
- name: heavy_share_of_central_half_minus_mixture.lx_96.lz_128.ratio_25
  value: 0.07077880627349353
  stderr: 0.00029886837696954357
- name: peak_area_fraction.lx_96.lz_128.ratio_25
  value: 0.23326175206241737
  stderr: 0.0015169414398895585
- name: transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: 41.84565784046765
  stderr: 0.7124234872910382
- name: recollision_fraction.lx_96.lz_128.ratio_25
  value: 0.14815302083333334
  stderr: 0.00018083920165290956
- name: sampled_collisions.lx_96.lz_128.ratio_25
  value: 172800000.0
  stderr: 0.0
- name: regime.lx_96.lz_128.ratio_25
  value: 2.0
  stderr: 0.0
- name: stationary.lx_96.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.lx_96.lz_128.ratio_25
  value: 0.3481832127031762
  stderr: 1.0
- name: stationarity_z.bulk_gamma.lx_96.lz_128.ratio_25
  value: 0.6817768502434721
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.lx_96.lz_128.ratio_25
  value: -0.9131711539884435
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.lx_96.lz_128.ratio_25
  value: -1.0501937735403226
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.lx_96.lz_128.ratio_25
  value: 0.46185177569426955
  stderr: 1.0
- name: stationarity_z.recollision_fraction.lx_96.lz_128.ratio_25
  value: 0.5974122828372564
  stderr: 1.0
- name: centre_gamma_spread.lx_96.lz_128.ratio_25_minus_ratio_1
  value: -0.012656036682826333
  stderr: 0.006848053567792983
- name: spread_fit.lx_96.points
  value: 1.0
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
  value: 0.9077462378409251
  stderr: 0.0012701322973992792
- name: bulk_gamma.maxwell.lz_32.ratio_1
  value: 0.920941280535152
  stderr: 0.0008918850354417786
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: 0.5247225632502948
  stderr: 0.00030837589044190825
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_1
  value: 0.02472256325029476
  stderr: 0.00030837589044190825
- name: peak_area_fraction.maxwell.lz_32.ratio_1
  value: 0.12579785526532325
  stderr: 0.0000774826622922207
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: 0.8762262181526089
  stderr: 0.0044340877663493275
- name: recollision_fraction.maxwell.lz_32.ratio_1
  value: 0.0887300462962963
  stderr: 0.00007325999849418088
- name: sampled_collisions.maxwell.lz_32.ratio_1
  value: 21600000.0
  stderr: 0.0
- name: regime.maxwell.lz_32.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationary.maxwell.lz_32.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.maxwell.lz_32.ratio_1
  value: -0.6448305755077729
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_1
  value: -0.9976904679218074
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_1
  value: -0.3695949342250051
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_1
  value: -0.9840299150973687
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_1
  value: -1.1333273596528624
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_1
  value: 0.1772009069442855
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_32.ratio_1
  value: 79.82391138477288
  stderr: 0.0
- name: centre_gamma.maxwell.lz_32.ratio_25
  value: 0.7887318531860361
  stderr: 0.0009565872554891892
- name: bulk_gamma.maxwell.lz_32.ratio_25
  value: 0.7560720728637378
  stderr: 0.0004987982021689155
- name: heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: 0.5670607624648055
  stderr: 0.00021172471317432103
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_32.ratio_25
  value: 0.06706076246480552
  stderr: 0.00021172471317432103
- name: peak_area_fraction.maxwell.lz_32.ratio_25
  value: 0.11806340096688869
  stderr: 0.0002399349807297797
- name: transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: 1.1761173110028882
  stderr: 0.0060390245451327675
- name: recollision_fraction.maxwell.lz_32.ratio_25
  value: 0.09030074074074074
  stderr: 0.00005793510540520272
- name: sampled_collisions.maxwell.lz_32.ratio_25
  value: 21600000.0
  stderr: 0.0
- name: regime.maxwell.lz_32.ratio_25
  value: 0.0
  stderr: 0.0
- name: stationary.maxwell.lz_32.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.maxwell.lz_32.ratio_25
  value: 1.4585245825448223
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_32.ratio_25
  value: 0.9632909091994989
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_32.ratio_25
  value: -2.63235728097087
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_32.ratio_25
  value: 0.6031609379110755
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_32.ratio_25
  value: -0.04025748710601959
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_32.ratio_25
  value: -0.4838187246054417
  stderr: 1.0
- name: centre_gamma.maxwell.lz_128.ratio_1
  value: 0.9470661529423942
  stderr: 0.0028467478009051098
- name: bulk_gamma.maxwell.lz_128.ratio_1
  value: 1.085331053989254
  stderr: 0.002655066753355321
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: 0.5605613681900875
  stderr: 0.00020399893787917173
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_1
  value: 0.060561368190087506
  stderr: 0.00020399893787917173
- name: peak_area_fraction.maxwell.lz_128.ratio_1
  value: 0.36416378018929085
  stderr: 0.0013410961638984633
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: 5.507425993150885
  stderr: 0.13828150937017214
- name: recollision_fraction.maxwell.lz_128.ratio_1
  value: 0.15187027777777778
  stderr: 0.0001513829037313017
- name: sampled_collisions.maxwell.lz_128.ratio_1
  value: 86400000.0
  stderr: 0.0
- name: regime.maxwell.lz_128.ratio_1
  value: 1.0
  stderr: 0.0
- name: stationary.maxwell.lz_128.ratio_1
  value: 0.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.maxwell.lz_128.ratio_1
  value: -3.458094744292243
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_1
  value: -1.7591032026247535
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_1
  value: 0.309698774499666
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_1
  value: 0.4248077064891673
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_1
  value: -1.4815834704775683
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_1
  value: -0.32285698360007825
  stderr: 1.0
- name: equipartition_max_abs_z.maxwell.lz_128.ratio_1
  value: 63.96408519252203
  stderr: 0.0
- name: centre_gamma.maxwell.lz_128.ratio_25
  value: 0.9475345057115494
  stderr: 0.008513808318205852
- name: bulk_gamma.maxwell.lz_128.ratio_25
  value: 1.0549203626957984
  stderr: 0.006924695592622133
- name: heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: 0.5762373165588147
  stderr: 0.0003934461192408817
- name: heavy_share_of_central_half_minus_mixture.maxwell.lz_128.ratio_25
  value: 0.07623731655881472
  stderr: 0.0003934461192408817
- name: peak_area_fraction.maxwell.lz_128.ratio_25
  value: 0.20822081240111395
  stderr: 0.0018062008034918392
- name: transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: 6.867098077913924
  stderr: 0.08610181256332708
- name: recollision_fraction.maxwell.lz_128.ratio_25
  value: 0.1427710300925926
  stderr: 0.00015385398433395673
- name: sampled_collisions.maxwell.lz_128.ratio_25
  value: 86400000.0
  stderr: 0.0
- name: regime.maxwell.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationary.maxwell.lz_128.ratio_25
  value: 1.0
  stderr: 0.0
- name: stationarity_z.centre_gamma.maxwell.lz_128.ratio_25
  value: -0.4102948370454287
  stderr: 1.0
- name: stationarity_z.bulk_gamma.maxwell.lz_128.ratio_25
  value: -0.7550516496471527
  stderr: 1.0
- name: stationarity_z.heavy_share_of_central_half.maxwell.lz_128.ratio_25
  value: -0.946259969092895
  stderr: 1.0
- name: stationarity_z.peak_area_fraction.maxwell.lz_128.ratio_25
  value: 1.5151362422315315
  stderr: 1.0
- name: stationarity_z.transverse_mode_power_per_disc.maxwell.lz_128.ratio_25
  value: 1.9737726743283228
  stderr: 1.0
- name: stationarity_z.recollision_fraction.maxwell.lz_128.ratio_25
  value: 0.8099787209500895
  stderr: 1.0
- name: centre_gamma_spread.maxwell.lz_32.ratio_25_minus_ratio_1
  value: -0.119014384654889
  stderr: 0.001590061391978659
- name: centre_gamma_spread.maxwell.lz_128.ratio_25_minus_ratio_1
  value: 0.0004683527691552447
  stderr: 0.008977132343967601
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
