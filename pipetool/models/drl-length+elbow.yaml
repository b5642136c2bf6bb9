# A copy of pipetool-model.yaml inside the .zip, for people; pipetool reads only the .zip.
format: pipetool/model-2
config:
  preset: length+elbow
  timesteps: 300000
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
  critic_warmup_rooms: 100
reward:
  weights:
    length: 0.5
    elbow: 5.0
    install: 0.0
  scale: 1.0
  success: 100.0
  closer: 1.0
  further: -1.0
  fail: -100.0
reward_scale: 0.01
timesteps: 301056
selected_at_timesteps: 0
selected_at_wall_s: 273.0
wall_time_s: 407.1
ppo_steps_per_s: 3138.6
time_to_95_success_s: 42.2
machine:
  platform: Linux-6.18.44-fc-v1607-x86_64-with-glibc2.36
  python: 3.11.7
  cpus: 2
  torch: 2.13.0+cpu
  torch_threads: 1
final_eval:
  phase: dagger5
  timesteps: 0
  wall_s: 273.0
  success_rate: 1.0
  cost_ratio: 1.00140350877193
  length: 85.48
  elbows: 2.22
  install: 11.302385724453334
  route_ms_median: 2.232467999419896
  observe_ms_median: 0.46901700443413574
last_eval:
  phase: final
  timesteps: 301056
  wall_s: 407.0
  success_rate: 1.0
  cost_ratio: 1.0031177944862155
  length: 85.52
  elbows: 2.24
  install: 11.493888302295272
  route_ms_median: 2.2720149991073413
  observe_ms_median: 0.4485554973143735
checkpoint: drl-length+elbow.ckpt.zip
log: drl-length+elbow.log.csv
evaluations:
- phase: bc
  timesteps: 0
  wall_s: 42.2
  success_rate: 1.0
  cost_ratio: 1.128633499238732
  length: 90.24
  elbows: 3.42
  install: 10.96397764342965
  route_ms_median: 3.0673435003336635
  observe_ms_median: 0.6641515001319931
- phase: dagger1
  timesteps: 0
  wall_s: 69.5
  success_rate: 1.0
  cost_ratio: 1.0267936567046547
  length: 86.52
  elbows: 2.5
  install: 11.119784898615364
  route_ms_median: 1.892831999612099
  observe_ms_median: 0.3801609918809845
- phase: dagger2
  timesteps: 0
  wall_s: 99.9
  success_rate: 1.0
  cost_ratio: 1.0071194653299917
  length: 85.76
  elbows: 2.28
  install: 11.257242955186575
  route_ms_median: 1.8711924994931906
  observe_ms_median: 0.40700599674892146
- phase: dagger3
  timesteps: 0
  wall_s: 162.8
  success_rate: 1.0
  cost_ratio: 1.009185006541511
  length: 85.68
  elbows: 2.32
  install: 11.240487355372206
  route_ms_median: 5.5243250008061295
  observe_ms_median: 0.5166025030121091
- phase: dagger4
  timesteps: 0
  wall_s: 235.3
  success_rate: 1.0
  cost_ratio: 1.0066272284484796
  length: 85.64
  elbows: 2.28
  install: 11.245903613348576
  route_ms_median: 1.9342169998708414
  observe_ms_median: 0.42901599499600707
- phase: dagger5
  timesteps: 0
  wall_s: 273.0
  success_rate: 1.0
  cost_ratio: 1.00140350877193
  length: 85.48
  elbows: 2.22
  install: 11.302385724453334
  route_ms_median: 2.232467999419896
  observe_ms_median: 0.46901700443413574
- phase: dagger6
  timesteps: 0
  wall_s: 309.5
  success_rate: 1.0
  cost_ratio: 1.0046272284484798
  length: 85.56
  elbows: 2.26
  install: 11.284018565477261
  route_ms_median: 1.892164999844681
  observe_ms_median: 0.38150499585754005
- phase: ppo
  timesteps: 25000
  wall_s: 319.2
  success_rate: 1.0
  cost_ratio: 1.0102606516290726
  length: 86.32
  elbows: 2.26
  install: 11.29409201880966
  route_ms_median: 1.794488500308944
  observe_ms_median: 0.3766344952964573
- phase: ppo
  timesteps: 50000
  wall_s: 328.1
  success_rate: 1.0
  cost_ratio: 1.0153246241115503
  length: 86.36
  elbows: 2.32
  install: 11.2873844633353
  route_ms_median: 2.4077845000647358
  observe_ms_median: 0.45772049725201214
- phase: ppo
  timesteps: 75000
  wall_s: 335.3
  success_rate: 1.0
  cost_ratio: 1.0046272284484798
  length: 85.56
  elbows: 2.26
  install: 11.38106785169908
  route_ms_median: 1.8523030003052554
  observe_ms_median: 0.3726379982254002
- phase: ppo
  timesteps: 100000
  wall_s: 342.3
  success_rate: 1.0
  cost_ratio: 1.0046272284484798
  length: 85.56
  elbows: 2.26
  install: 11.373728402157797
  route_ms_median: 1.8483730000298237
  observe_ms_median: 0.3498370006127516
- phase: ppo
  timesteps: 125000
  wall_s: 349.4
  success_rate: 1.0
  cost_ratio: 1.009338613798798
  length: 85.6
  elbows: 2.32
  install: 11.324466419355334
  route_ms_median: 1.784160499482823
  observe_ms_median: 0.3586919983717962
- phase: ppo
  timesteps: 150000
  wall_s: 357.4
  success_rate: 1.0
  cost_ratio: 1.006350442734194
  length: 85.56
  elbows: 2.28
  install: 11.272920537189982
  route_ms_median: 1.7864149995148182
  observe_ms_median: 0.3556059946276946
- phase: ppo
  timesteps: 175000
  wall_s: 366.8
  success_rate: 1.0
  cost_ratio: 1.0031177944862155
  length: 85.52
  elbows: 2.24
  install: 11.369139535367093
  route_ms_median: 2.45791850011301
  observe_ms_median: 0.46756200936215464
- phase: ppo
  timesteps: 200000
  wall_s: 374.8
  success_rate: 1.0
  cost_ratio: 1.0031177944862155
  length: 85.52
  elbows: 2.24
  install: 11.375708878432787
  route_ms_median: 3.149982499962789
  observe_ms_median: 0.6551095029863063
- phase: ppo
  timesteps: 225000
  wall_s: 383.0
  success_rate: 1.0
  cost_ratio: 1.0031177944862155
  length: 85.52
  elbows: 2.24
  install: 11.399787238698384
  route_ms_median: 2.102322499922593
  observe_ms_median: 0.44295850329945097
- phase: ppo
  timesteps: 250000
  wall_s: 391.1
  success_rate: 1.0
  cost_ratio: 1.0031177944862155
  length: 85.52
  elbows: 2.24
  install: 11.418342858930293
  route_ms_median: 2.6212330003545503
  observe_ms_median: 0.5225849963608198
- phase: ppo
  timesteps: 275000
  wall_s: 398.7
  success_rate: 1.0
  cost_ratio: 1.00140350877193
  length: 85.48
  elbows: 2.22
  install: 11.414842680005181
  route_ms_median: 1.9620875000327942
  observe_ms_median: 0.39604599896847503
- phase: ppo
  timesteps: 300000
  wall_s: 406.4
  success_rate: 1.0
  cost_ratio: 1.0017142857142858
  length: 85.48
  elbows: 2.22
  install: 11.494231965057923
  route_ms_median: 1.9339685004524654
  observe_ms_median: 0.3757049944397295
- phase: final
  timesteps: 301056
  wall_s: 407.0
  success_rate: 1.0
  cost_ratio: 1.0031177944862155
  length: 85.52
  elbows: 2.24
  install: 11.493888302295272
  route_ms_median: 2.2720149991073413
  observe_ms_median: 0.4485554973143735
observation_size: 104
actions: 6
