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
  install: 0.0
  fail: -100.0
reward_scale: 0.01
timesteps: 301056
selected_at_timesteps: 25000
wall_time_s: 260.6
ppo_steps_per_s: 2518.4
time_to_95_success_s: 72.8
machine:
  platform: Linux-6.18.44-fc-v1607-x86_64-with-glibc2.36
  python: 3.11.7
  cpus: 2
  torch: 2.13.0+cpu
  torch_threads: 1
final_eval:
  phase: ppo
  timesteps: 25000
  wall_s: 151.1
  success_rate: 1.0
  cost_ratio: 1.0
  length: 85.44
  elbows: 2.2
  install: 7.2584272870962785
  route_ms_median: 5.1125429999956395
  observe_ms_median: 0.6420514978344727
last_eval:
  phase: final
  timesteps: 301056
  wall_s: 260.6
  success_rate: 1.0
  cost_ratio: 1.0068170509886756
  length: 85.76
  elbows: 2.26
  install: 7.2738410218801155
  route_ms_median: 4.923544499888521
  observe_ms_median: 0.6135754988463304
log: drl-length+elbow.log.csv
evaluations:
- phase: bc
  timesteps: 0
  wall_s: 45.1
  success_rate: 0.92
  cost_ratio: 1.0
  length: 82.3696
  elbows: 2.1522
  install: 7.166
  route_ms_median: 5.0197
  observe_ms_median: 0.6235
- phase: dagger1
  timesteps: 0
  wall_s: 72.8
  success_rate: 1.0
  cost_ratio: 1.0145
  length: 86.12
  elbows: 2.34
  install: 7.139
  route_ms_median: 4.9563
  observe_ms_median: 0.6015
- phase: dagger2
  timesteps: 0
  wall_s: 104.1
  success_rate: 1.0
  cost_ratio: 1.013
  length: 86.12
  elbows: 2.32
  install: 7.1373
  route_ms_median: 4.9531
  observe_ms_median: 0.631
- phase: dagger3
  timesteps: 0
  wall_s: 138.5
  success_rate: 1.0
  cost_ratio: 1.0032
  length: 85.52
  elbows: 2.24
  install: 7.1832
  route_ms_median: 4.9061
  observe_ms_median: 0.6076
- phase: ppo
  timesteps: 25000
  wall_s: 151.1
  success_rate: 1.0
  cost_ratio: 1.0
  length: 85.44
  elbows: 2.2
  install: 7.2584
  route_ms_median: 5.1125
  observe_ms_median: 0.6421
- phase: ppo
  timesteps: 50000
  wall_s: 160.9
  success_rate: 1.0
  cost_ratio: 1.0079
  length: 85.44
  elbows: 2.28
  install: 7.3449
  route_ms_median: 4.8966
  observe_ms_median: 0.6025
- phase: ppo
  timesteps: 75000
  wall_s: 170.7
  success_rate: 1.0
  cost_ratio: 1.004
  length: 85.44
  elbows: 2.26
  install: 7.3023
  route_ms_median: 4.8829
  observe_ms_median: 0.6052
- phase: ppo
  timesteps: 100000
  wall_s: 180.6
  success_rate: 1.0
  cost_ratio: 1.0107
  length: 85.72
  elbows: 2.3
  install: 7.2573
  route_ms_median: 4.8753
  observe_ms_median: 0.6054
- phase: ppo
  timesteps: 125000
  wall_s: 190.7
  success_rate: 1.0
  cost_ratio: 1.0046
  length: 85.44
  elbows: 2.26
  install: 7.297
  route_ms_median: 4.901
  observe_ms_median: 0.6185
- phase: ppo
  timesteps: 150000
  wall_s: 200.6
  success_rate: 1.0
  cost_ratio: 1.006
  length: 85.72
  elbows: 2.26
  install: 7.27
  route_ms_median: 5.0749
  observe_ms_median: 0.6185
- phase: ppo
  timesteps: 175000
  wall_s: 210.4
  success_rate: 1.0
  cost_ratio: 1.0028
  length: 85.72
  elbows: 2.22
  install: 7.4577
  route_ms_median: 4.8926
  observe_ms_median: 0.6106
- phase: ppo
  timesteps: 200000
  wall_s: 220.2
  success_rate: 1.0
  cost_ratio: 1.0028
  length: 85.72
  elbows: 2.22
  install: 7.243
  route_ms_median: 4.8933
  observe_ms_median: 0.6088
- phase: ppo
  timesteps: 225000
  wall_s: 230.2
  success_rate: 1.0
  cost_ratio: 1.0
  length: 85.44
  elbows: 2.2
  install: 7.2841
  route_ms_median: 4.908
  observe_ms_median: 0.6058
- phase: ppo
  timesteps: 250000
  wall_s: 240.2
  success_rate: 1.0
  cost_ratio: 1.0028
  length: 85.72
  elbows: 2.22
  install: 7.2568
  route_ms_median: 4.9336
  observe_ms_median: 0.6248
- phase: ppo
  timesteps: 275000
  wall_s: 250.0
  success_rate: 1.0
  cost_ratio: 1.0028
  length: 85.72
  elbows: 2.22
  install: 7.2327
  route_ms_median: 4.8567
  observe_ms_median: 0.5897
- phase: ppo
  timesteps: 300000
  wall_s: 259.8
  success_rate: 1.0
  cost_ratio: 1.0068
  length: 85.76
  elbows: 2.26
  install: 7.2753
  route_ms_median: 4.8537
  observe_ms_median: 0.5981
- phase: final
  timesteps: 301056
  wall_s: 260.6
  success_rate: 1.0
  cost_ratio: 1.0068
  length: 85.76
  elbows: 2.26
  install: 7.2738
  route_ms_median: 4.9235
  observe_ms_median: 0.6136
converted_from: 'pipetool/model-1 (a stable-baselines3 MaskablePPO zip and its sidecar .yaml): the inference weights of its
  policy.pth, read with torch.load(weights_only=True); not retrained'
observation_size: 98
actions: 6
