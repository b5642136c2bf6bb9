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
  drop:
  - angle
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
selected_at_timesteps: 175000
wall_time_s: 308.4
ppo_steps_per_s: 2539.6
time_to_95_success_s: 65.2
machine:
  platform: Linux-6.18.44-fc-v1607-x86_64-with-glibc2.36
  python: 3.11.7
  cpus: 2
  torch: 2.13.0+cpu
  torch_threads: 1
final_eval:
  phase: ppo
  timesteps: 175000
  wall_s: 257.5
  success_rate: 1.0
  cost_ratio: 1.026973866116115
  length: 100.56
  elbows: 4.88
  install: 0.35895184584600914
  route_ms_median: 6.036420999862457
  observe_ms_median: 0.6900895000399032
last_eval:
  phase: final
  timesteps: 301056
  wall_s: 308.4
  success_rate: 1.0
  cost_ratio: 1.039523472292374
  length: 103.36
  elbows: 5.16
  install: 0.09815187909405106
  route_ms_median: 6.028616499861528
  observe_ms_median: 0.7008245020188042
log: no-angle.log.csv
evaluations:
- phase: bc
  timesteps: 0
  wall_s: 65.2
  success_rate: 0.96
  cost_ratio: 1.659
  length: 104.7708
  elbows: 5.4583
  install: 3.1225
  route_ms_median: 5.6469
  observe_ms_median: 0.6955
- phase: dagger1
  timesteps: 0
  wall_s: 101.7
  success_rate: 0.98
  cost_ratio: 1.0957
  length: 98.5918
  elbows: 5.1837
  install: 0.7067
  route_ms_median: 5.5223
  observe_ms_median: 0.6615
- phase: dagger2
  timesteps: 0
  wall_s: 142.8
  success_rate: 1.0
  cost_ratio: 1.0608
  length: 100.36
  elbows: 5.08
  install: 0.48
  route_ms_median: 5.7161
  observe_ms_median: 0.6969
- phase: dagger3
  timesteps: 0
  wall_s: 186.9
  success_rate: 1.0
  cost_ratio: 1.0549
  length: 98.84
  elbows: 5.52
  install: 0.3398
  route_ms_median: 5.7931
  observe_ms_median: 0.7043
- phase: ppo
  timesteps: 25000
  wall_s: 199.4
  success_rate: 1.0
  cost_ratio: 1.0379
  length: 100.72
  elbows: 4.98
  install: 0.3661
  route_ms_median: 5.8903
  observe_ms_median: 0.7252
- phase: ppo
  timesteps: 50000
  wall_s: 208.7
  success_rate: 1.0
  cost_ratio: 1.0276
  length: 101.32
  elbows: 4.88
  install: 0.291
  route_ms_median: 5.9628
  observe_ms_median: 0.7056
- phase: ppo
  timesteps: 75000
  wall_s: 218.2
  success_rate: 1.0
  cost_ratio: 1.048
  length: 104.6
  elbows: 5.08
  install: 0.1585
  route_ms_median: 5.9465
  observe_ms_median: 0.7164
- phase: ppo
  timesteps: 100000
  wall_s: 228.0
  success_rate: 1.0
  cost_ratio: 1.0493
  length: 104.4
  elbows: 5.08
  install: 0.1666
  route_ms_median: 5.9936
  observe_ms_median: 0.7064
- phase: ppo
  timesteps: 125000
  wall_s: 238.1
  success_rate: 1.0
  cost_ratio: 1.0344
  length: 103.72
  elbows: 5.0
  install: 0.1339
  route_ms_median: 6.1966
  observe_ms_median: 0.6954
- phase: ppo
  timesteps: 150000
  wall_s: 247.7
  success_rate: 1.0
  cost_ratio: 1.0416
  length: 101.72
  elbows: 5.08
  install: 0.2964
  route_ms_median: 5.7621
  observe_ms_median: 0.6785
- phase: ppo
  timesteps: 175000
  wall_s: 257.5
  success_rate: 1.0
  cost_ratio: 1.027
  length: 100.56
  elbows: 4.88
  install: 0.359
  route_ms_median: 6.0364
  observe_ms_median: 0.6901
- phase: ppo
  timesteps: 200000
  wall_s: 268.4
  success_rate: 1.0
  cost_ratio: 1.037
  length: 101.12
  elbows: 5.04
  install: 0.2763
  route_ms_median: 6.0231
  observe_ms_median: 0.6811
- phase: ppo
  timesteps: 225000
  wall_s: 278.3
  success_rate: 1.0
  cost_ratio: 1.0316
  length: 101.48
  elbows: 5.18
  install: 0.1229
  route_ms_median: 6.9799
  observe_ms_median: 0.7442
- phase: ppo
  timesteps: 250000
  wall_s: 288.4
  success_rate: 1.0
  cost_ratio: 1.0364
  length: 101.24
  elbows: 5.1
  install: 0.257
  route_ms_median: 5.9708
  observe_ms_median: 0.6846
- phase: ppo
  timesteps: 275000
  wall_s: 298.1
  success_rate: 1.0
  cost_ratio: 1.0333
  length: 103.6
  elbows: 5.0
  install: 0.1541
  route_ms_median: 5.8835
  observe_ms_median: 0.6987
- phase: ppo
  timesteps: 300000
  wall_s: 307.6
  success_rate: 1.0
  cost_ratio: 1.0377
  length: 103.72
  elbows: 5.08
  install: 0.1385
  route_ms_median: 6.0445
  observe_ms_median: 0.7116
- phase: final
  timesteps: 301056
  wall_s: 308.4
  success_rate: 1.0
  cost_ratio: 1.0395
  length: 103.36
  elbows: 5.16
  install: 0.0982
  route_ms_median: 6.0286
  observe_ms_median: 0.7008
converted_from: 'pipetool/model-1 (a stable-baselines3 MaskablePPO zip and its sidecar .yaml): the inference weights of its
  policy.pth, read with torch.load(weights_only=True); not retrained'
observation_size: 78
actions: 6
