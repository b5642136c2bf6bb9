# A copy of pipetool-model.yaml inside the .zip, for people; pipetool reads only the .zip.
format: pipetool/model-2
config:
  preset: length
  timesteps: 150000
  seed: 0
  net:
  - 256
  - 256
  n_envs: 8
  n_steps: 256
  batch_size: 512
  n_epochs: 5
  learning_rate: 5.0e-05
  gamma: 0.999
  gae_lambda: 0.95
  clip_range: 0.1
  ent_coef: 0.0
  bc_rooms: 600
  dagger_rounds: 6
  dagger_rooms: 400
  dagger_eps: 0.1
  bc_epochs: 6
  elbow_reward: null
  drop: []
  eval_every: 25000
  eval_rooms: 50
  checkpoint_every: 100000
  threads: 1
  reward_scale: 0.01
  rooms: wide
  critic_warmup_rooms: 100
reward:
  weights:
    length: 1.0
    elbow: 0.0
    install: 0.0
    tee: null
  scale: 1.0
  success: 100.0
  closer: 1.0
  further: -1.0
  fail: -100.0
reward_scale: 0.01
timesteps: 151552
selected_at_timesteps: 0
selected_at_wall_s: 467.6
wall_time_s: 1356.3
ppo_steps_per_s: 810.5
time_to_95_success_s: 190.9
machine:
  platform: Linux-6.18.44-fc-v2771-x86_64-with-glibc2.36
  python: 3.11.7
  cpus: 2
  torch: 2.13.0+cpu
  torch_threads: 1
final_eval:
  phase: dagger3
  timesteps: 0
  wall_s: 467.6
  success_rate: 1.0
  cost_ratio: 1.0139161094871216
  length: 155.44
  elbows: 4.54
  install: 9.995350816212978
  route_ms_median: 10.805385500134435
  observe_ms_median: 2.3256425101862988
last_eval:
  phase: final
  timesteps: 151552
  wall_s: 1356.2
  success_rate: 1.0
  cost_ratio: 1.024967870305324
  length: 157.48
  elbows: 4.66
  install: 10.024227395515073
  route_ms_median: 16.046971000832855
  observe_ms_median: 3.170633504851139
checkpoint: drl-length.ckpt.zip
log: drl-length.log.csv
evaluations:
- phase: bc
  timesteps: 0
  wall_s: 89.1
  success_rate: 0.94
  cost_ratio: 1.102033136659403
  length: 165.36170212765958
  elbows: 4.9787234042553195
  install: 9.750996354680433
  route_ms_median: 24.225143999501597
  observe_ms_median: 5.532543506888032
- phase: dagger1
  timesteps: 0
  wall_s: 190.9
  success_rate: 0.96
  cost_ratio: 1.036826071251517
  length: 155.70833333333334
  elbows: 4.125
  install: 10.035765515742819
  route_ms_median: 28.256475499802036
  observe_ms_median: 5.482082003254618
- phase: dagger2
  timesteps: 0
  wall_s: 330.6
  success_rate: 0.98
  cost_ratio: 1.0040572170142636
  length: 151.42857142857142
  elbows: 3.816326530612245
  install: 10.107298294476669
  route_ms_median: 25.524215999212174
  observe_ms_median: 5.6285784930878435
- phase: dagger3
  timesteps: 0
  wall_s: 467.6
  success_rate: 1.0
  cost_ratio: 1.0139161094871216
  length: 155.44
  elbows: 4.54
  install: 9.995350816212978
  route_ms_median: 10.805385500134435
  observe_ms_median: 2.3256425101862988
- phase: dagger4
  timesteps: 0
  wall_s: 656.3
  success_rate: 0.98
  cost_ratio: 1.010126115803172
  length: 152.3673469387755
  elbows: 4.653061224489796
  install: 10.043645359762724
  route_ms_median: 24.21805050016701
  observe_ms_median: 6.464301001869899
- phase: dagger5
  timesteps: 0
  wall_s: 881.8
  success_rate: 0.96
  cost_ratio: 1.0077271632076694
  length: 152.20833333333334
  elbows: 3.7708333333333335
  install: 10.112822714539007
  route_ms_median: 15.872870500061254
  observe_ms_median: 3.1427375051862327
- phase: dagger6
  timesteps: 0
  wall_s: 1157.0
  success_rate: 0.98
  cost_ratio: 1.014508731439997
  length: 153.26530612244898
  elbows: 4.26530612244898
  install: 9.933655047291758
  route_ms_median: 14.871622000100615
  observe_ms_median: 3.054057505323726
- phase: ppo
  timesteps: 25000
  wall_s: 1203.6
  success_rate: 1.0
  cost_ratio: 1.0205592523894382
  length: 156.32
  elbows: 4.28
  install: 10.061161126731108
  route_ms_median: 21.910888001002604
  observe_ms_median: 4.813547002413543
- phase: ppo
  timesteps: 50000
  wall_s: 1237.7
  success_rate: 1.0
  cost_ratio: 1.021090209269177
  length: 156.28
  elbows: 4.36
  install: 10.073766878013478
  route_ms_median: 18.38233350099472
  observe_ms_median: 3.200036499038106
- phase: ppo
  timesteps: 75000
  wall_s: 1268.7
  success_rate: 1.0
  cost_ratio: 1.0229025174129112
  length: 157.2
  elbows: 4.44
  install: 10.0446425840169
  route_ms_median: 24.14821050115279
  observe_ms_median: 5.56875899201259
- phase: ppo
  timesteps: 100000
  wall_s: 1297.8
  success_rate: 0.96
  cost_ratio: 1.0103829631167396
  length: 152.83333333333334
  elbows: 4.0625
  install: 10.022724290514345
  route_ms_median: 16.88186000137648
  observe_ms_median: 3.7809669993293937
- phase: ppo
  timesteps: 125000
  wall_s: 1327.0
  success_rate: 0.98
  cost_ratio: 1.0203648881845806
  length: 154.08163265306123
  elbows: 4.36734693877551
  install: 9.944899307457739
  route_ms_median: 16.261904500424862
  observe_ms_median: 3.5578904826252256
- phase: ppo
  timesteps: 150000
  wall_s: 1353.5
  success_rate: 0.98
  cost_ratio: 1.019450183841305
  length: 153.9591836734694
  elbows: 4.448979591836735
  install: 9.935527269183362
  route_ms_median: 15.54862350167241
  observe_ms_median: 3.127198480797233
- phase: final
  timesteps: 151552
  wall_s: 1356.2
  success_rate: 1.0
  cost_ratio: 1.024967870305324
  length: 157.48
  elbows: 4.66
  install: 10.024227395515073
  route_ms_median: 16.046971000832855
  observe_ms_median: 3.170633504851139
observation_size: 112
actions: 6
