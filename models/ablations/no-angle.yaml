format: pipetool/model-1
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
checkpoint: no-angle.ckpt.zip
log: no-angle.log.csv
