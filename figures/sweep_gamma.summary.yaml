target: sweep_gamma
quality: paper
seed: 2007103210
seeds: PCG64Mcg seeded with SplitMix64(base, case, point, replica); one stream per replica
code_version: 0.1.0+c995f37828ce.src-12548b8e044ee3ee
statistics:
- name: q_bulk.energy_ratio_1
  value: 52.19961856950017
  stderr: 0.15614084039794351
  headline: true
- name: q_bulk_a.energy_ratio_1
  value: 43.99889829895768
  stderr: 0.13402868167810034
- name: q_bulk_b.energy_ratio_1
  value: 59.61909691987479
  stderr: 0.30699649093902565
- name: gamma.edmd.energy_ratio_1
  value: 0.9092905904071297
  stderr: 0.0013864991938338114
  headline: true
- name: gamma.model2.energy_ratio_1
  value: 0.9242247506100469
  stderr: 0.0006209021575635994
  headline: true
- name: gamma.model3.energy_ratio_1
  value: 0.9280778596308139
  stderr: 6.548373408445356e-6
  headline: true
- name: gamma_limit.model3.energy_ratio_1
  value: 0.9258192993456205
  stderr: 0.0
- name: q_bulk.energy_ratio_2
  value: 50.7365262003602
  stderr: 0.1883395253971867
  headline: true
- name: q_bulk_a.energy_ratio_2
  value: 43.57602771323538
  stderr: 0.20980351130841954
- name: q_bulk_b.energy_ratio_2
  value: 56.96951014576777
  stderr: 0.3256368317046651
- name: gamma.edmd.energy_ratio_2
  value: 0.8784849265430926
  stderr: 0.0012389053572386065
  headline: true
- name: gamma.model2.energy_ratio_2
  value: 0.825310811329924
  stderr: 0.0005402641674214172
  headline: true
- name: gamma.model3.energy_ratio_2
  value: 0.8448015152402161
  stderr: 0.00005084871524913158
  headline: true
- name: gamma_limit.model3.energy_ratio_2
  value: 0.8589583894424995
  stderr: 0.0
- name: q_bulk.energy_ratio_5
  value: 48.318213799618455
  stderr: 0.13418557019887678
  headline: true
- name: q_bulk_a.energy_ratio_5
  value: 43.57090948559064
  stderr: 0.20406845548968666
- name: q_bulk_b.energy_ratio_5
  value: 52.313996731284185
  stderr: 0.2548843395447654
- name: gamma.edmd.energy_ratio_5
  value: 0.8230292435292133
  stderr: 0.0013755798862595096
  headline: true
- name: gamma.model2.energy_ratio_5
  value: 0.7357088339720069
  stderr: 0.000395944455437968
  headline: true
- name: gamma.model3.energy_ratio_5
  value: 0.7688179413700393
  stderr: 0.00007710618983651496
  headline: true
- name: gamma_limit.model3.energy_ratio_5
  value: 0.7980947787290491
  stderr: 0.0
- name: q_bulk.energy_ratio_10
  value: 46.30488682717014
  stderr: 0.1331440823814553
  headline: true
- name: q_bulk_a.energy_ratio_10
  value: 43.576150434290255
  stderr: 0.17779358773163487
- name: q_bulk_b.energy_ratio_10
  value: 48.52774242777546
  stderr: 0.260578664327118
- name: gamma.edmd.energy_ratio_10
  value: 0.7888242840560822
  stderr: 0.0015342605082232686
  headline: true
- name: gamma.model2.energy_ratio_10
  value: 0.6983877405697166
  stderr: 0.0003733016988753166
  headline: true
- name: gamma.model3.energy_ratio_10
  value: 0.7356965419699728
  stderr: 0.0000998734237158804
  headline: true
- name: gamma_limit.model3.energy_ratio_10
  value: 0.7721981894230224
  stderr: 0.0
- name: q_bulk.energy_ratio_25
  value: 44.5851085143752
  stderr: 0.15553088792320627
  headline: true
- name: q_bulk_a.energy_ratio_25
  value: 44.497655291317805
  stderr: 0.2239921559197573
- name: q_bulk_b.energy_ratio_25
  value: 44.6518971836151
  stderr: 0.20814595566301847
- name: gamma.edmd.energy_ratio_25
  value: 0.7630592014380962
  stderr: 0.00193772456459689
  headline: true
- name: gamma.model2.energy_ratio_25
  value: 0.6722986916293121
  stderr: 0.00032553326291372375
  headline: true
- name: gamma.model3.energy_ratio_25
  value: 0.7129952689070145
  stderr: 0.00013615583180774866
  headline: true
- name: gamma_limit.model3.energy_ratio_25
  value: 0.7548676718920458
  stderr: 0.0
- name: q_bulk.energy_ratio_50
  value: 43.35599993622875
  stderr: 0.1379300345135411
  headline: true
- name: q_bulk_a.energy_ratio_50
  value: 44.7369773310189
  stderr: 0.2527889756317797
- name: q_bulk_b.energy_ratio_50
  value: 42.345681207415524
  stderr: 0.19960417289936852
- name: gamma.edmd.energy_ratio_50
  value: 0.7488231870440476
  stderr: 0.0013364439111336272
  headline: true
- name: gamma.model2.energy_ratio_50
  value: 0.6623946314599201
  stderr: 0.0003896579919012963
  headline: true
- name: gamma.model3.energy_ratio_50
  value: 0.7043287467828407
  stderr: 0.0001320666819337191
  headline: true
- name: gamma_limit.model3.energy_ratio_50
  value: 0.7487527292576425
  stderr: 0.0
- name: q_bulk.energy_ratio_100
  value: 42.79239100515179
  stderr: 0.10578031965466073
  headline: true
- name: q_bulk_a.energy_ratio_100
  value: 45.64676523488683
  stderr: 0.1516170782538134
- name: q_bulk_b.energy_ratio_100
  value: 40.82394986518654
  stderr: 0.1710448191338049
- name: gamma.edmd.energy_ratio_100
  value: 0.7524573833930884
  stderr: 0.0012987835820494403
  headline: true
- name: gamma.model2.energy_ratio_100
  value: 0.6577397615192826
  stderr: 0.0002977400340870122
  headline: true
- name: gamma.model3.energy_ratio_100
  value: 0.6999189897629499
  stderr: 0.00010724562941278702
  headline: true
- name: gamma_limit.model3.energy_ratio_100
  value: 0.7456276586807602
  stderr: 0.0
- name: gamma_drop.edmd.energy_ratio_1_to_energy_ratio_100
  value: 0.15683320701404124
  stderr: 0.0018997944119043472
  headline: true
- name: gamma_drop.model2.energy_ratio_1_to_energy_ratio_100
  value: 0.26648498909076435
  stderr: 0.0006885990249523071
  headline: true
- name: gamma_drop.model3.energy_ratio_1_to_energy_ratio_100
  value: 0.22815886986786404
  stderr: 0.00010744536389459195
  headline: true
