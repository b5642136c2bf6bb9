# A copy of pipetool-model.yaml inside the .zip, for people; pipetool reads only the .zip.
format: pipetool/model-2
config:
  preset: length+elbow+install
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
timesteps: 151552
selected_at_timesteps: 0
selected_at_wall_s: 1144.6
wall_time_s: 1835.1
ppo_steps_per_s: 1597.5
time_to_95_success_s: 1144.6
machine:
  platform: Linux-6.18.44-fc-v2771-x86_64-with-glibc2.36
  python: 3.11.7
  cpus: 2
  torch: 2.13.0+cpu
  torch_threads: 1
final_eval:
  phase: dagger5
  timesteps: 0
  wall_s: 1144.6
  success_rate: 0.96
  cost_ratio: 1.2995980461535874
  length: 193.8125
  elbows: 11.958333333333334
  install: 0.5664167682278729
  route_ms_median: 11.165099000209011
  observe_ms_median: 2.147553510440048
last_eval:
  phase: final
  timesteps: 151552
  wall_s: 1835.0
  success_rate: 0.94
  cost_ratio: 1.363317354875694
  length: 199.14893617021278
  elbows: 12.808510638297872
  install: 0.6970413746655161
  route_ms_median: 13.279150999551348
  observe_ms_median: 2.5522524965708726
checkpoint: drl-length+elbow+install.ckpt.zip
log: drl-length+elbow+install.log.csv
evaluations:
- phase: bc
  timesteps: 0
  wall_s: 60.8
  success_rate: 0.88
  cost_ratio: 2.0872027665814077
  length: 203.1590909090909
  elbows: 6.25
  install: 4.409962930175111
  route_ms_median: 11.89127249926969
  observe_ms_median: 2.259859501464234
- phase: dagger1
  timesteps: 0
  wall_s: 117.5
  success_rate: 0.94
  cost_ratio: 1.2740588918313345
  length: 183.80851063829786
  elbows: 8.808510638297872
  install: 1.0298490287020214
  route_ms_median: 10.493611499441613
  observe_ms_median: 1.927354001054482
- phase: dagger2
  timesteps: 0
  wall_s: 319.0
  success_rate: 0.88
  cost_ratio: 1.2520452731085936
  length: 182.6590909090909
  elbows: 9.795454545454545
  install: 0.6849761642883946
  route_ms_median: 24.153249999471882
  observe_ms_median: 4.60919400666171
- phase: dagger3
  timesteps: 0
  wall_s: 526.7
  success_rate: 0.94
  cost_ratio: 1.2660587917835158
  length: 194.9787234042553
  elbows: 10.02127659574468
  install: 0.6284259611456855
  route_ms_median: 12.521683500381187
  observe_ms_median: 2.3934890086820815
- phase: dagger4
  timesteps: 0
  wall_s: 789.9
  success_rate: 0.9
  cost_ratio: 1.3940209274319304
  length: 184.55555555555554
  elbows: 12.311111111111112
  install: 0.7055223393201906
  route_ms_median: 14.42498049891583
  observe_ms_median: 2.6270154894518782
- phase: dagger5
  timesteps: 0
  wall_s: 1144.6
  success_rate: 0.96
  cost_ratio: 1.2995980461535874
  length: 193.8125
  elbows: 11.958333333333334
  install: 0.5664167682278729
  route_ms_median: 11.165099000209011
  observe_ms_median: 2.147553510440048
- phase: dagger6
  timesteps: 0
  wall_s: 1730.6
  success_rate: 0.92
  cost_ratio: 1.1356588088563806
  length: 169.2608695652174
  elbows: 9.369565217391305
  install: 0.5545078368017615
  route_ms_median: 10.764834000838164
  observe_ms_median: 2.4785290042927954
- phase: ppo
  timesteps: 25000
  wall_s: 1757.5
  success_rate: 0.94
  cost_ratio: 1.3109179760377125
  length: 188.46808510638297
  elbows: 10.957446808510639
  install: 0.8136465620380671
  route_ms_median: 11.978440999882878
  observe_ms_median: 2.2525860094901873
- phase: ppo
  timesteps: 50000
  wall_s: 1772.9
  success_rate: 0.92
  cost_ratio: 1.288931663696106
  length: 182.54347826086956
  elbows: 10.717391304347826
  install: 0.7530126941574767
  route_ms_median: 12.273112999537261
  observe_ms_median: 2.32157801019639
- phase: ppo
  timesteps: 75000
  wall_s: 1787.1
  success_rate: 0.9
  cost_ratio: 1.454946327921237
  length: 203.82222222222222
  elbows: 15.11111111111111
  install: 0.7794565766833453
  route_ms_median: 12.418439999237307
  observe_ms_median: 2.358347497647628
- phase: ppo
  timesteps: 100000
  wall_s: 1803.7
  success_rate: 0.88
  cost_ratio: 1.4361146302343553
  length: 205.11363636363637
  elbows: 14.772727272727273
  install: 1.1267917110968633
  route_ms_median: 14.832849001322757
  observe_ms_median: 2.535250006985734
- phase: ppo
  timesteps: 125000
  wall_s: 1818.4
  success_rate: 0.9
  cost_ratio: 1.3020759212783057
  length: 181.44444444444446
  elbows: 11.377777777777778
  install: 0.8086748603712127
  route_ms_median: 12.247384500369662
  observe_ms_median: 2.3312185103350203
- phase: ppo
  timesteps: 150000
  wall_s: 1833.2
  success_rate: 0.92
  cost_ratio: 1.2606355402917486
  length: 178.2826086956522
  elbows: 9.5
  install: 0.9123765204177051
  route_ms_median: 12.342292499852192
  observe_ms_median: 2.3391194990836084
- phase: final
  timesteps: 151552
  wall_s: 1835.0
  success_rate: 0.94
  cost_ratio: 1.363317354875694
  length: 199.14893617021278
  elbows: 12.808510638297872
  install: 0.6970413746655161
  route_ms_median: 13.279150999551348
  observe_ms_median: 2.5522524965708726
observation_size: 112
actions: 6
