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
  weights:
    length: 0.5
    elbow: 20.0
    install: 0.15
  scale: 1.0
  success: 100.0
  closer: 1.0
  further: -1.0
  fail: -100.0
reward_scale: 0.01
timesteps: 301056
selected_at_timesteps: 75000
selected_at_wall_s: 160.1
wall_time_s: 222.0
ppo_steps_per_s: 3716.4
time_to_95_success_s: 79.3
machine:
  platform: Linux-6.18.44-fc-v1607-x86_64-with-glibc2.36
  python: 3.11.7
  cpus: 2
  torch: 2.13.0+cpu
  torch_threads: 1
final_eval:
  phase: ppo
  timesteps: 75000
  wall_s: 160.1
  success_rate: 1.0
  cost_ratio: 1.2735603277692948
  length: 94.24
  elbows: 4.24
  install: 3.3644239066099484
  route_ms_median: 1.8769100006466033
  observe_ms_median: 0.33822900059021777
last_eval:
  phase: final
  timesteps: 301056
  wall_s: 222.0
  success_rate: 1.0
  cost_ratio: 1.335582717778406
  length: 86.72
  elbows: 4.0
  install: 4.1629725557790165
  route_ms_median: 1.7825970007834258
  observe_ms_median: 0.34409400450385874
checkpoint: elbow-20.ckpt.zip
log: elbow-20.log.csv
evaluations:
- phase: bc
  timesteps: 0
  wall_s: 51.7
  success_rate: 0.94
  cost_ratio: 2.101046144389524
  length: 98.53191489361703
  elbows: 4.48936170212766
  install: 8.090527140800155
  route_ms_median: 2.418423999188235
  observe_ms_median: 0.4573659971356392
- phase: dagger1
  timesteps: 0
  wall_s: 79.3
  success_rate: 1.0
  cost_ratio: 1.650305737236755
  length: 97.36
  elbows: 4.36
  install: 4.985372384847063
  route_ms_median: 2.3023860003377195
  observe_ms_median: 0.5236690021774848
- phase: dagger2
  timesteps: 0
  wall_s: 108.7
  success_rate: 1.0
  cost_ratio: 1.4687451043969617
  length: 93.28
  elbows: 3.88
  install: 4.522415374723977
  route_ms_median: 1.9856099988828646
  observe_ms_median: 0.4174934983893763
- phase: dagger3
  timesteps: 0
  wall_s: 139.0
  success_rate: 1.0
  cost_ratio: 1.2742617910328127
  length: 96.64
  elbows: 4.66
  install: 2.984975512408198
  route_ms_median: 1.8880729994634748
  observe_ms_median: 0.3866840024784324
- phase: ppo
  timesteps: 25000
  wall_s: 147.2
  success_rate: 1.0
  cost_ratio: 1.2829915454268173
  length: 97.6
  elbows: 4.34
  install: 3.1481912519566215
  route_ms_median: 1.7996450005739462
  observe_ms_median: 0.33654950311756693
- phase: ppo
  timesteps: 50000
  wall_s: 153.8
  success_rate: 1.0
  cost_ratio: 1.3269547086435218
  length: 92.16
  elbows: 4.12
  install: 3.8453862205255054
  route_ms_median: 1.8106989991792943
  observe_ms_median: 0.335930501933035
- phase: ppo
  timesteps: 75000
  wall_s: 160.1
  success_rate: 1.0
  cost_ratio: 1.2735603277692948
  length: 94.24
  elbows: 4.24
  install: 3.3644239066099484
  route_ms_median: 1.8769100006466033
  observe_ms_median: 0.33822900059021777
- phase: ppo
  timesteps: 100000
  wall_s: 166.6
  success_rate: 1.0
  cost_ratio: 1.3444785906769803
  length: 94.44
  elbows: 4.22
  install: 3.8038185331482457
  route_ms_median: 1.8249814993396285
  observe_ms_median: 0.32496399126102915
- phase: ppo
  timesteps: 125000
  wall_s: 173.1
  success_rate: 1.0
  cost_ratio: 1.2889472159342006
  length: 93.0
  elbows: 4.38
  install: 3.468720904572663
  route_ms_median: 2.398733000518405
  observe_ms_median: 0.4719940043287352
- phase: ppo
  timesteps: 150000
  wall_s: 179.9
  success_rate: 1.0
  cost_ratio: 1.327000037076044
  length: 91.36
  elbows: 4.12
  install: 3.8545630545638336
  route_ms_median: 1.8617665000419947
  observe_ms_median: 0.345303000358399
- phase: ppo
  timesteps: 175000
  wall_s: 186.4
  success_rate: 1.0
  cost_ratio: 1.343274417784213
  length: 89.32
  elbows: 4.42
  install: 3.9096315835127933
  route_ms_median: 1.8779194988383097
  observe_ms_median: 0.35614250191429164
- phase: ppo
  timesteps: 200000
  wall_s: 192.9
  success_rate: 1.0
  cost_ratio: 1.3887480454765369
  length: 89.0
  elbows: 3.88
  install: 4.445694261166899
  route_ms_median: 1.9153200000801007
  observe_ms_median: 0.35066350665147183
- phase: ppo
  timesteps: 225000
  wall_s: 199.8
  success_rate: 1.0
  cost_ratio: 1.3207612874032009
  length: 90.4
  elbows: 4.04
  install: 3.8510821272385116
  route_ms_median: 1.8160404997615842
  observe_ms_median: 0.35520598885341315
- phase: ppo
  timesteps: 250000
  wall_s: 207.0
  success_rate: 1.0
  cost_ratio: 1.354236156845963
  length: 89.08
  elbows: 4.06
  install: 4.130722083958553
  route_ms_median: 2.6026605009974446
  observe_ms_median: 0.5601420025413972
- phase: ppo
  timesteps: 275000
  wall_s: 214.6
  success_rate: 1.0
  cost_ratio: 1.3547794199773213
  length: 90.36
  elbows: 3.94
  install: 4.071108739878714
  route_ms_median: 2.9326514995773323
  observe_ms_median: 0.5926460080445395
- phase: ppo
  timesteps: 300000
  wall_s: 221.5
  success_rate: 1.0
  cost_ratio: 1.352645763855363
  length: 86.72
  elbows: 3.96
  install: 4.303828281058138
  route_ms_median: 1.8889675002355943
  observe_ms_median: 0.38049850354582304
- phase: final
  timesteps: 301056
  wall_s: 222.0
  success_rate: 1.0
  cost_ratio: 1.335582717778406
  length: 86.72
  elbows: 4.0
  install: 4.1629725557790165
  route_ms_median: 1.7825970007834258
  observe_ms_median: 0.34409400450385874
observation_size: 104
actions: 6
