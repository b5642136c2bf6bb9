# A copy of pipetool-model.yaml inside the .zip, for people; pipetool reads only the .zip.
format: pipetool/model-2
config:
  preset: length+elbow+install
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
  dagger_rounds: 3
  dagger_rooms: 300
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
  success: 100.0
  closer: 1.0
  further: -1.0
  step: -0.5
  elbow: -5.0
  install: -0.15
  fail: -100.0
reward_scale: 0.01
timesteps: 301056
selected_at_timesteps: 250000
wall_time_s: 298.8
ppo_steps_per_s: 2590.8
time_to_95_success_s: 58.2
machine:
  platform: Linux-6.18.44-fc-v1607-x86_64-with-glibc2.36
  python: 3.11.7
  cpus: 2
  torch: 2.13.0+cpu
  torch_threads: 1
final_eval:
  phase: ppo
  timesteps: 250000
  wall_s: 279.0
  success_rate: 1.0
  cost_ratio: 1.0380034647922027
  length: 101.36
  elbows: 5.18
  install: 0.1716787839546954
  route_ms_median: 5.921359999774722
  observe_ms_median: 0.731285495476186
last_eval:
  phase: final
  timesteps: 301056
  wall_s: 298.8
  success_rate: 1.0
  cost_ratio: 1.0538275501669312
  length: 102.0
  elbows: 5.12
  install: 0.31114838300837827
  route_ms_median: 5.924195500028873
  observe_ms_median: 0.7510365007874498
log: drl-length+elbow+install.log.csv
evaluations:
- phase: bc
  timesteps: 0
  wall_s: 58.2
  success_rate: 0.96
  cost_ratio: 1.3508
  length: 96.4167
  elbows: 5.8125
  install: 1.6908
  route_ms_median: 5.4776
  observe_ms_median: 0.6861
- phase: dagger1
  timesteps: 0
  wall_s: 94.5
  success_rate: 1.0
  cost_ratio: 1.0735
  length: 101.2
  elbows: 5.82
  install: 0.2068
  route_ms_median: 5.697
  observe_ms_median: 0.7117
- phase: dagger2
  timesteps: 0
  wall_s: 135.2
  success_rate: 1.0
  cost_ratio: 1.0616
  length: 97.6
  elbows: 5.54
  install: 0.3892
  route_ms_median: 5.8002
  observe_ms_median: 0.7198
- phase: dagger3
  timesteps: 0
  wall_s: 179.6
  success_rate: 1.0
  cost_ratio: 1.044
  length: 98.56
  elbows: 5.52
  install: 0.2166
  route_ms_median: 5.5693
  observe_ms_median: 0.693
- phase: ppo
  timesteps: 25000
  wall_s: 192.3
  success_rate: 1.0
  cost_ratio: 1.0612
  length: 97.72
  elbows: 5.56
  install: 0.436
  route_ms_median: 5.6013
  observe_ms_median: 0.7048
- phase: ppo
  timesteps: 50000
  wall_s: 201.9
  success_rate: 1.0
  cost_ratio: 1.0498
  length: 100.96
  elbows: 5.3
  install: 0.2725
  route_ms_median: 5.9256
  observe_ms_median: 0.7282
- phase: ppo
  timesteps: 75000
  wall_s: 211.5
  success_rate: 1.0
  cost_ratio: 1.0403
  length: 102.08
  elbows: 5.26
  install: 0.151
  route_ms_median: 6.0046
  observe_ms_median: 0.7299
- phase: ppo
  timesteps: 100000
  wall_s: 221.2
  success_rate: 1.0
  cost_ratio: 1.07
  length: 102.04
  elbows: 5.28
  install: 0.3239
  route_ms_median: 5.8047
  observe_ms_median: 0.7224
- phase: ppo
  timesteps: 125000
  wall_s: 231.0
  success_rate: 1.0
  cost_ratio: 1.0506
  length: 101.84
  elbows: 5.04
  install: 0.2978
  route_ms_median: 5.9319
  observe_ms_median: 0.7293
- phase: ppo
  timesteps: 150000
  wall_s: 240.5
  success_rate: 1.0
  cost_ratio: 1.0766
  length: 104.88
  elbows: 5.3
  install: 0.2328
  route_ms_median: 6.1911
  observe_ms_median: 0.7851
- phase: ppo
  timesteps: 175000
  wall_s: 250.1
  success_rate: 1.0
  cost_ratio: 1.0539
  length: 104.12
  elbows: 5.1
  install: 0.2011
  route_ms_median: 6.1754
  observe_ms_median: 0.7695
- phase: ppo
  timesteps: 200000
  wall_s: 259.7
  success_rate: 1.0
  cost_ratio: 1.0796
  length: 105.76
  elbows: 5.2
  install: 0.2082
  route_ms_median: 6.3404
  observe_ms_median: 0.7907
- phase: ppo
  timesteps: 225000
  wall_s: 269.2
  success_rate: 1.0
  cost_ratio: 1.0577
  length: 104.04
  elbows: 5.16
  install: 0.2372
  route_ms_median: 6.1353
  observe_ms_median: 0.7591
- phase: ppo
  timesteps: 250000
  wall_s: 279.0
  success_rate: 1.0
  cost_ratio: 1.038
  length: 101.36
  elbows: 5.18
  install: 0.1717
  route_ms_median: 5.9214
  observe_ms_median: 0.7313
- phase: ppo
  timesteps: 275000
  wall_s: 288.5
  success_rate: 1.0
  cost_ratio: 1.0523
  length: 102.76
  elbows: 5.02
  install: 0.2863
  route_ms_median: 6.2337
  observe_ms_median: 0.7696
- phase: ppo
  timesteps: 300000
  wall_s: 298.0
  success_rate: 1.0
  cost_ratio: 1.0575
  length: 102.76
  elbows: 5.12
  install: 0.3032
  route_ms_median: 6.0308
  observe_ms_median: 0.7329
- phase: final
  timesteps: 301056
  wall_s: 298.8
  success_rate: 1.0
  cost_ratio: 1.0538
  length: 102.0
  elbows: 5.12
  install: 0.3111
  route_ms_median: 5.9242
  observe_ms_median: 0.751
converted_from: 'pipetool/model-1 (a stable-baselines3 MaskablePPO zip and its sidecar .yaml): the inference weights of its
  policy.pth, read with torch.load(weights_only=True); not retrained'
observation_size: 98
actions: 6
