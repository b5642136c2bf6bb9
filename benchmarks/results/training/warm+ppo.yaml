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
selected_at_wall_s: 1739.0
wall_time_s: 2526.6
ppo_steps_per_s: 1008.2
time_to_95_success_s: 1739.0
machine:
  platform: Linux-6.18.44-fc-v2771-x86_64-with-glibc2.36
  python: 3.11.7
  cpus: 2
  torch: 2.13.0+cpu
  torch_threads: 1
final_eval:
  phase: dagger5
  timesteps: 0
  wall_s: 1739.0
  success_rate: 0.96
  cost_ratio: 1.2995980461535874
  length: 193.8125
  elbows: 11.958333333333334
  install: 0.5664167682278729
  route_ms_median: 29.27334800006065
  observe_ms_median: 6.538396993164497
last_eval:
  phase: final
  timesteps: 151552
  wall_s: 2526.4
  success_rate: 0.92
  cost_ratio: 1.3677632679560927
  length: 194.8913043478261
  elbows: 13.23913043478261
  install: 0.8499222230971825
  route_ms_median: 10.08899499902327
  observe_ms_median: 1.8788714860420441
checkpoint: warm+ppo.ckpt.zip
log: warm+ppo.log.csv
evaluations:
- phase: bc
  timesteps: 0
  wall_s: 159.0
  success_rate: 0.88
  cost_ratio: 2.0872027665814077
  length: 203.1590909090909
  elbows: 6.25
  install: 4.409962930175111
  route_ms_median: 16.183030999854964
  observe_ms_median: 5.501953506609425
- phase: dagger1
  timesteps: 0
  wall_s: 298.0
  success_rate: 0.94
  cost_ratio: 1.2740588918313345
  length: 183.80851063829786
  elbows: 8.808510638297872
  install: 1.0298490287020214
  route_ms_median: 9.677203499450115
  observe_ms_median: 2.1285800021360046
- phase: dagger2
  timesteps: 0
  wall_s: 473.8
  success_rate: 0.88
  cost_ratio: 1.2520452731085936
  length: 182.6590909090909
  elbows: 9.795454545454545
  install: 0.6849761642883946
  route_ms_median: 48.57813750004425
  observe_ms_median: 11.39690399850224
- phase: dagger3
  timesteps: 0
  wall_s: 696.5
  success_rate: 0.94
  cost_ratio: 1.2660587917835158
  length: 194.9787234042553
  elbows: 10.02127659574468
  install: 0.6284259611456855
  route_ms_median: 36.18885749983747
  observe_ms_median: 9.398224991855386
- phase: dagger4
  timesteps: 0
  wall_s: 1080.5
  success_rate: 0.9
  cost_ratio: 1.3940209274319304
  length: 184.55555555555554
  elbows: 12.311111111111112
  install: 0.7055223393201906
  route_ms_median: 16.59319850114116
  observe_ms_median: 4.374707017632318
- phase: dagger5
  timesteps: 0
  wall_s: 1739.0
  success_rate: 0.96
  cost_ratio: 1.2995980461535874
  length: 193.8125
  elbows: 11.958333333333334
  install: 0.5664167682278729
  route_ms_median: 29.27334800006065
  observe_ms_median: 6.538396993164497
- phase: dagger6
  timesteps: 0
  wall_s: 2345.1
  success_rate: 0.92
  cost_ratio: 1.1356588088563806
  length: 169.2608695652174
  elbows: 9.369565217391305
  install: 0.5545078368017615
  route_ms_median: 16.970329998912348
  observe_ms_median: 3.253781485000218
- phase: final
  timesteps: 0
  wall_s: 2360.5
  success_rate: 0.92
  cost_ratio: 1.1356588088563806
  length: 169.2608695652174
  elbows: 9.369565217391305
  install: 0.5545078368017615
  route_ms_median: 18.69134650041815
  observe_ms_median: 3.11391599552735
- phase: ppo
  timesteps: 25000
  wall_s: 2411.6
  success_rate: 0.94
  cost_ratio: 1.3109179760377125
  length: 188.46808510638297
  elbows: 10.957446808510639
  install: 0.8136465620380671
  route_ms_median: 26.094974498846568
  observe_ms_median: 5.2841750148218125
- phase: ppo
  timesteps: 50000
  wall_s: 2438.5
  success_rate: 0.92
  cost_ratio: 1.288931663696106
  length: 182.54347826086956
  elbows: 10.717391304347826
  install: 0.7530126941574767
  route_ms_median: 25.229830000171205
  observe_ms_median: 4.676962533267215
- phase: ppo
  timesteps: 75000
  wall_s: 2463.4
  success_rate: 0.9
  cost_ratio: 1.454946327921237
  length: 203.82222222222222
  elbows: 15.11111111111111
  install: 0.7794565766833453
  route_ms_median: 16.98427600058494
  observe_ms_median: 4.812838489669957
- phase: ppo
  timesteps: 100000
  wall_s: 2481.4
  success_rate: 0.82
  cost_ratio: 1.3649640598861277
  length: 193.9512195121951
  elbows: 11.292682926829269
  install: 1.1382142577191614
  route_ms_median: 13.232959499873687
  observe_ms_median: 2.100146022712579
- phase: ppo
  timesteps: 125000
  wall_s: 2500.5
  success_rate: 0.84
  cost_ratio: 1.3152283047884032
  length: 191.28571428571428
  elbows: 10.452380952380953
  install: 0.7511155084825353
  route_ms_median: 15.741855000669602
  observe_ms_median: 2.636922483361559
- phase: ppo
  timesteps: 150000
  wall_s: 2524.0
  success_rate: 0.86
  cost_ratio: 1.2416046487657288
  length: 185.93023255813952
  elbows: 11.186046511627907
  install: 0.7783763225404468
  route_ms_median: 23.88267350033857
  observe_ms_median: 3.3311399947706377
- phase: final
  timesteps: 151552
  wall_s: 2526.4
  success_rate: 0.92
  cost_ratio: 1.3677632679560927
  length: 194.8913043478261
  elbows: 13.23913043478261
  install: 0.8499222230971825
  route_ms_median: 10.08899499902327
  observe_ms_median: 1.8788714860420441
observation_size: 112
actions: 6
