# A copy of pipetool-model.yaml inside the .zip, for people; pipetool reads only the .zip.
format: pipetool/model-2
config:
  preset: length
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
  elbow: 0.0
  install: 0.0
  fail: -100.0
reward_scale: 0.01
timesteps: 301056
selected_at_timesteps: 0
wall_time_s: 255.5
ppo_steps_per_s: 2506.7
time_to_95_success_s: 71.7
machine:
  platform: Linux-6.18.44-fc-v1607-x86_64-with-glibc2.36
  python: 3.11.7
  cpus: 2
  torch: 2.13.0+cpu
  torch_threads: 1
final_eval:
  phase: dagger2
  timesteps: 0
  wall_s: 99.6
  success_rate: 1.0
  cost_ratio: 1.0
  length: 85.44
  elbows: 4.36
  install: 4.498548370264484
  route_ms_median: 5.100380499698076
  observe_ms_median: 0.6288354984462785
last_eval:
  phase: final
  timesteps: 301056
  wall_s: 255.5
  success_rate: 1.0
  cost_ratio: 1.0
  length: 85.44
  elbows: 4.5
  install: 4.500313706980815
  route_ms_median: 4.94927199997619
  observe_ms_median: 0.6127750007181021
log: drl-length.log.csv
evaluations:
- phase: bc
  timesteps: 0
  wall_s: 41.1
  success_rate: 0.92
  cost_ratio: 1.0
  length: 82.9348
  elbows: 4.1304
  install: 4.3655
  route_ms_median: 4.9136
  observe_ms_median: 0.6174
- phase: dagger1
  timesteps: 0
  wall_s: 71.7
  success_rate: 1.0
  cost_ratio: 1.0007
  length: 85.52
  elbows: 4.4
  install: 4.4802
  route_ms_median: 4.8338
  observe_ms_median: 0.5989
- phase: dagger2
  timesteps: 0
  wall_s: 99.6
  success_rate: 1.0
  cost_ratio: 1.0
  length: 85.44
  elbows: 4.36
  install: 4.4985
  route_ms_median: 5.1004
  observe_ms_median: 0.6288
- phase: dagger3
  timesteps: 0
  wall_s: 132.7
  success_rate: 1.0
  cost_ratio: 1.0021
  length: 85.64
  elbows: 4.72
  install: 4.4848
  route_ms_median: 4.8667
  observe_ms_median: 0.6166
- phase: ppo
  timesteps: 25000
  wall_s: 145.3
  success_rate: 1.0
  cost_ratio: 1.0046
  length: 85.88
  elbows: 5.16
  install: 4.4866
  route_ms_median: 5.0036
  observe_ms_median: 0.6356
- phase: ppo
  timesteps: 50000
  wall_s: 155.1
  success_rate: 1.0
  cost_ratio: 1.0004
  length: 85.48
  elbows: 4.4
  install: 4.4835
  route_ms_median: 4.8448
  observe_ms_median: 0.6229
- phase: ppo
  timesteps: 75000
  wall_s: 165.1
  success_rate: 1.0
  cost_ratio: 1.0004
  length: 85.48
  elbows: 4.42
  install: 4.4808
  route_ms_median: 4.8677
  observe_ms_median: 0.6055
- phase: ppo
  timesteps: 100000
  wall_s: 175.0
  success_rate: 1.0
  cost_ratio: 1.0007
  length: 85.52
  elbows: 4.44
  install: 4.4802
  route_ms_median: 4.8668
  observe_ms_median: 0.6136
- phase: ppo
  timesteps: 125000
  wall_s: 185.5
  success_rate: 1.0
  cost_ratio: 1.0
  length: 85.44
  elbows: 4.32
  install: 4.478
  route_ms_median: 4.846
  observe_ms_median: 0.597
- phase: ppo
  timesteps: 150000
  wall_s: 195.3
  success_rate: 1.0
  cost_ratio: 1.0
  length: 85.44
  elbows: 4.46
  install: 4.4859
  route_ms_median: 4.9072
  observe_ms_median: 0.6153
- phase: ppo
  timesteps: 175000
  wall_s: 205.2
  success_rate: 1.0
  cost_ratio: 1.0
  length: 85.44
  elbows: 4.5
  install: 4.4905
  route_ms_median: 4.8665
  observe_ms_median: 0.6238
- phase: ppo
  timesteps: 200000
  wall_s: 215.0
  success_rate: 1.0
  cost_ratio: 1.0
  length: 85.44
  elbows: 4.42
  install: 4.4976
  route_ms_median: 4.8522
  observe_ms_median: 0.616
- phase: ppo
  timesteps: 225000
  wall_s: 224.9
  success_rate: 1.0
  cost_ratio: 1.0
  length: 85.44
  elbows: 4.5
  install: 4.4981
  route_ms_median: 4.9089
  observe_ms_median: 0.6176
- phase: ppo
  timesteps: 250000
  wall_s: 234.9
  success_rate: 1.0
  cost_ratio: 1.0
  length: 85.44
  elbows: 4.6
  install: 4.5016
  route_ms_median: 4.8796
  observe_ms_median: 0.6154
- phase: ppo
  timesteps: 275000
  wall_s: 244.8
  success_rate: 1.0
  cost_ratio: 1.0
  length: 85.44
  elbows: 4.62
  install: 4.5028
  route_ms_median: 4.8555
  observe_ms_median: 0.6073
- phase: ppo
  timesteps: 300000
  wall_s: 254.6
  success_rate: 1.0
  cost_ratio: 1.0
  length: 85.44
  elbows: 4.5
  install: 4.5003
  route_ms_median: 4.888
  observe_ms_median: 0.6067
- phase: final
  timesteps: 301056
  wall_s: 255.5
  success_rate: 1.0
  cost_ratio: 1.0
  length: 85.44
  elbows: 4.5
  install: 4.5003
  route_ms_median: 4.9493
  observe_ms_median: 0.6128
converted_from: 'pipetool/model-1 (a stable-baselines3 MaskablePPO zip and its sidecar .yaml): the inference weights of its
  policy.pth, read with torch.load(weights_only=True); not retrained'
observation_size: 98
actions: 6
