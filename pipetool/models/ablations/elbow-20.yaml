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
  elbow_reward: -20.0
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
  elbow: -20.0
  install: -0.15
  fail: -100.0
reward_scale: 0.01
timesteps: 301056
selected_at_timesteps: 0
selected_at_wall_s: 264.4
wall_time_s: 382.7
ppo_steps_per_s: 2610.9
time_to_95_success_s: 90.9
machine:
  platform: Linux-6.18.44-fc-v1607-x86_64-with-glibc2.36
  python: 3.11.7
  cpus: 2
  torch: 2.13.0+cpu
  torch_threads: 1
final_eval:
  phase: dagger3
  timesteps: 0
  wall_s: 264.4
  success_rate: 1.0
  cost_ratio: 1.0440310667439623
  length: 98.56
  elbows: 5.52
  install: 0.216585429409117
  route_ms_median: 5.573732999891945
  observe_ms_median: 0.7110004958121863
last_eval:
  phase: final
  timesteps: 301056
  wall_s: 382.7
  success_rate: 1.0
  cost_ratio: 1.0571738417776098
  length: 105.0
  elbows: 4.74
  install: 0.38251120192453614
  route_ms_median: 6.176053000217507
  observe_ms_median: 0.7857265009079129
log: elbow-20.log.csv
evaluations:
- phase: bc
  timesteps: 0
  wall_s: 90.9
  success_rate: 0.96
  cost_ratio: 1.3508
  length: 96.4167
  elbows: 5.8125
  install: 1.6908
  route_ms_median: 5.577
  observe_ms_median: 0.6801
- phase: dagger1
  timesteps: 0
  wall_s: 145.1
  success_rate: 1.0
  cost_ratio: 1.0735
  length: 101.2
  elbows: 5.82
  install: 0.2068
  route_ms_median: 5.8836
  observe_ms_median: 0.7381
- phase: dagger2
  timesteps: 0
  wall_s: 201.8
  success_rate: 1.0
  cost_ratio: 1.0616
  length: 97.6
  elbows: 5.54
  install: 0.3892
  route_ms_median: 5.8493
  observe_ms_median: 0.7142
- phase: dagger3
  timesteps: 0
  wall_s: 264.4
  success_rate: 1.0
  cost_ratio: 1.044
  length: 98.56
  elbows: 5.52
  install: 0.2166
  route_ms_median: 5.5737
  observe_ms_median: 0.711
- phase: ppo
  timesteps: 25000
  wall_s: 277.0
  success_rate: 1.0
  cost_ratio: 1.0473
  length: 100.8
  elbows: 5.26
  install: 0.2591
  route_ms_median: 5.8668
  observe_ms_median: 0.7458
- phase: ppo
  timesteps: 50000
  wall_s: 286.5
  success_rate: 1.0
  cost_ratio: 1.0448
  length: 103.0
  elbows: 5.12
  install: 0.1833
  route_ms_median: 5.9798
  observe_ms_median: 0.744
- phase: ppo
  timesteps: 75000
  wall_s: 296.0
  success_rate: 1.0
  cost_ratio: 1.0628
  length: 104.76
  elbows: 5.06
  install: 0.2217
  route_ms_median: 6.1199
  observe_ms_median: 0.7589
- phase: ppo
  timesteps: 100000
  wall_s: 305.5
  success_rate: 1.0
  cost_ratio: 1.0604
  length: 104.56
  elbows: 4.92
  install: 0.3162
  route_ms_median: 6.117
  observe_ms_median: 0.7549
- phase: ppo
  timesteps: 125000
  wall_s: 315.3
  success_rate: 1.0
  cost_ratio: 1.0864
  length: 103.96
  elbows: 5.12
  install: 0.384
  route_ms_median: 6.1611
  observe_ms_median: 0.7517
- phase: ppo
  timesteps: 150000
  wall_s: 324.8
  success_rate: 1.0
  cost_ratio: 1.0791
  length: 104.72
  elbows: 4.96
  install: 0.3317
  route_ms_median: 5.9876
  observe_ms_median: 0.7498
- phase: ppo
  timesteps: 175000
  wall_s: 334.4
  success_rate: 1.0
  cost_ratio: 1.0801
  length: 103.2
  elbows: 4.9
  install: 0.4276
  route_ms_median: 5.9079
  observe_ms_median: 0.732
- phase: ppo
  timesteps: 200000
  wall_s: 343.8
  success_rate: 1.0
  cost_ratio: 1.063
  length: 104.4
  elbows: 4.86
  install: 0.3386
  route_ms_median: 5.9665
  observe_ms_median: 0.7467
- phase: ppo
  timesteps: 225000
  wall_s: 353.3
  success_rate: 1.0
  cost_ratio: 1.078
  length: 105.32
  elbows: 4.78
  install: 0.4493
  route_ms_median: 6.169
  observe_ms_median: 0.7557
- phase: ppo
  timesteps: 250000
  wall_s: 363.0
  success_rate: 1.0
  cost_ratio: 1.0566
  length: 105.0
  elbows: 4.82
  install: 0.3496
  route_ms_median: 6.1318
  observe_ms_median: 0.7472
- phase: ppo
  timesteps: 275000
  wall_s: 372.5
  success_rate: 1.0
  cost_ratio: 1.0709
  length: 106.32
  elbows: 4.82
  install: 0.3746
  route_ms_median: 6.2059
  observe_ms_median: 0.7628
- phase: ppo
  timesteps: 300000
  wall_s: 381.9
  success_rate: 1.0
  cost_ratio: 1.058
  length: 105.0
  elbows: 4.72
  install: 0.3898
  route_ms_median: 6.2415
  observe_ms_median: 0.7707
- phase: final
  timesteps: 301056
  wall_s: 382.7
  success_rate: 1.0
  cost_ratio: 1.0572
  length: 105.0
  elbows: 4.74
  install: 0.3825
  route_ms_median: 6.1761
  observe_ms_median: 0.7857
converted_from: 'pipetool/model-1 (a stable-baselines3 MaskablePPO zip and its sidecar .yaml): the inference weights of its
  policy.pth, read with torch.load(weights_only=True); not retrained'
observation_size: 98
actions: 6
