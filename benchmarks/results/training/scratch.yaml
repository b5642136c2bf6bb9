# A copy of pipetool-model.yaml inside the .zip, for people; pipetool reads only the .zip.
format: pipetool/model-2
config:
  preset: length+elbow+install
  timesteps: 600000
  seed: 0
  net:
  - 256
  - 256
  n_envs: 8
  n_steps: 256
  batch_size: 512
  n_epochs: 5
  learning_rate: 0.0003
  gamma: 0.99
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.01
  bc_rooms: 0
  dagger_rounds: 0
  dagger_rooms: 400
  dagger_eps: 0.1
  bc_epochs: 6
  elbow_reward: null
  drop: []
  eval_every: 50000
  eval_rooms: 50
  checkpoint_every: 100000
  threads: 1
  reward_scale: 0.01
  rooms: wide
  critic_warmup_rooms: 0
reward:
  weights:
    length: 0.5
    elbow: 5.0
    install: 0.15
    tee: null
  scale: 1.0
  success: 100.0
  closer: 1.0
  further: -1.0
  fail: -100.0
reward_scale: 0.01
timesteps: 600064
selected_at_timesteps: 600000
selected_at_wall_s: 503.0
wall_time_s: 508.5
ppo_steps_per_s: 1250.6
time_to_95_success_s: null
machine:
  platform: Linux-6.18.44-fc-v2771-x86_64-with-glibc2.36
  python: 3.11.7
  cpus: 2
  torch: 2.13.0+cpu
  torch_threads: 1
final_eval:
  phase: ppo
  timesteps: 600000
  wall_s: 503.0
  success_rate: 0.18
  cost_ratio: 1.8574510869607204
  length: 192.88888888888889
  elbows: 9.11111111111111
  install: 1.4077989782624667
  route_ms_median: 92.49093799917318
  observe_ms_median: 14.63022699317662
last_eval:
  phase: final
  timesteps: 600064
  wall_s: 508.3
  success_rate: 0.16
  cost_ratio: 1.775129565098762
  length: 182.75
  elbows: 8.375
  install: 1.5819035831371357
  route_ms_median: 76.30275750034343
  observe_ms_median: 16.606776991466177
checkpoint: scratch.ckpt.zip
log: scratch.log.csv
evaluations:
- phase: init
  timesteps: 0
  wall_s: 24.1
  success_rate: 0.0
  cost_ratio: null
  length: null
  elbows: null
  install: null
  route_ms_median: 54.71421349921002
  observe_ms_median: 9.689247513051669
- phase: ppo
  timesteps: 50000
  wall_s: 67.7
  success_rate: 0.04
  cost_ratio: 2.9982176250908665
  length: 349.0
  elbows: 23.0
  install: 0.3632816637830585
  route_ms_median: 43.497207500877266
  observe_ms_median: 8.846701004586066
- phase: ppo
  timesteps: 100000
  wall_s: 103.6
  success_rate: 0.04
  cost_ratio: 2.9982176250908665
  length: 349.0
  elbows: 23.0
  install: 0.3632816637830585
  route_ms_median: 41.59917500055599
  observe_ms_median: 8.421537501817511
- phase: ppo
  timesteps: 150000
  wall_s: 129.4
  success_rate: 0.06
  cost_ratio: 2.261291212988268
  length: 192.33333333333334
  elbows: 14.666666666666666
  install: 0.8224700897308076
  route_ms_median: 43.89532249933836
  observe_ms_median: 8.508929491654271
- phase: ppo
  timesteps: 200000
  wall_s: 156.3
  success_rate: 0.12
  cost_ratio: 2.3537196456033587
  length: 218.66666666666666
  elbows: 13.833333333333334
  install: 1.6860857173554271
  route_ms_median: 40.09080600008019
  observe_ms_median: 7.491602988920931
- phase: ppo
  timesteps: 250000
  wall_s: 181.2
  success_rate: 0.1
  cost_ratio: 2.098660332860093
  length: 184.4
  elbows: 12.6
  install: 1.8769103723911353
  route_ms_median: 36.56828799921641
  observe_ms_median: 7.265426002049935
- phase: ppo
  timesteps: 300000
  wall_s: 207.0
  success_rate: 0.08
  cost_ratio: 1.6540403756736992
  length: 142.0
  elbows: 9.0
  install: 2.9481605967404123
  route_ms_median: 38.440897499640414
  observe_ms_median: 7.760607025375066
- phase: ppo
  timesteps: 350000
  wall_s: 231.4
  success_rate: 0.12
  cost_ratio: 2.1446341174535277
  length: 169.5
  elbows: 10.833333333333334
  install: 0.21318154933544983
  route_ms_median: 35.3506395003933
  observe_ms_median: 7.1475729910162045
- phase: ppo
  timesteps: 400000
  wall_s: 283.3
  success_rate: 0.1
  cost_ratio: 2.062276391457302
  length: 165.2
  elbows: 12.2
  install: 0.2226400808502615
  route_ms_median: 71.84331050029868
  observe_ms_median: 15.992452008504188
- phase: ppo
  timesteps: 450000
  wall_s: 333.1
  success_rate: 0.16
  cost_ratio: 2.007084010234285
  length: 202.25
  elbows: 12.0
  install: 1.6332678241297165
  route_ms_median: 53.77645850057888
  observe_ms_median: 9.247964977475931
- phase: ppo
  timesteps: 500000
  wall_s: 389.3
  success_rate: 0.1
  cost_ratio: 1.997135316500818
  length: 154.8
  elbows: 9.8
  install: 0.25188669429783717
  route_ms_median: 67.88572749974264
  observe_ms_median: 12.981771496924921
- phase: ppo
  timesteps: 550000
  wall_s: 437.1
  success_rate: 0.14
  cost_ratio: 2.6688759987430726
  length: 245.71428571428572
  elbows: 18.142857142857142
  install: 1.6893438488529837
  route_ms_median: 63.78642449999461
  observe_ms_median: 14.426068501961709
- phase: ppo
  timesteps: 600000
  wall_s: 503.0
  success_rate: 0.18
  cost_ratio: 1.8574510869607204
  length: 192.88888888888889
  elbows: 9.11111111111111
  install: 1.4077989782624667
  route_ms_median: 92.49093799917318
  observe_ms_median: 14.63022699317662
- phase: final
  timesteps: 600064
  wall_s: 508.3
  success_rate: 0.16
  cost_ratio: 1.775129565098762
  length: 182.75
  elbows: 8.375
  install: 1.5819035831371357
  route_ms_median: 76.30275750034343
  observe_ms_median: 16.606776991466177
observation_size: 112
actions: 6
