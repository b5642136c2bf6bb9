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
  weights:
    length: 0.5
    elbow: 5.0
    install: 0.0
  scale: 1.0
  success: 100.0
  closer: 1.0
  further: -1.0
  fail: -100.0
reward_scale: 0.01
timesteps: 301056
selected_at_timesteps: 75000
selected_at_wall_s: 121.4
wall_time_s: 189.5
ppo_steps_per_s: 3388.0
time_to_95_success_s: 34.6
machine:
  platform: Linux-6.18.44-fc-v1607-x86_64-with-glibc2.36
  python: 3.11.7
  cpus: 2
  torch: 2.13.0+cpu
  torch_threads: 1
final_eval:
  phase: ppo
  timesteps: 75000
  wall_s: 121.4
  success_rate: 1.0
  cost_ratio: 1.0017142857142858
  length: 85.48
  elbows: 2.22
  install: 11.415732730547266
  route_ms_median: 1.9079625008089351
  observe_ms_median: 0.3557765039658989
last_eval:
  phase: final
  timesteps: 301056
  wall_s: 189.4
  success_rate: 1.0
  cost_ratio: 1.0068197074010328
  length: 85.52
  elbows: 2.3
  install: 11.523615879671508
  route_ms_median: 1.7877974996736157
  observe_ms_median: 0.33613100640650373
checkpoint: drl-length+elbow.ckpt.zip
log: drl-length+elbow.log.csv
evaluations:
- phase: bc
  timesteps: 0
  wall_s: 34.6
  success_rate: 1.0
  cost_ratio: 1.128633499238732
  length: 90.24
  elbows: 3.42
  install: 10.96397764342965
  route_ms_median: 2.2212214998944546
  observe_ms_median: 0.491513999804738
- phase: dagger1
  timesteps: 0
  wall_s: 55.0
  success_rate: 1.0
  cost_ratio: 1.176765218957766
  length: 90.68
  elbows: 4.3
  install: 10.984272416980357
  route_ms_median: 1.9852670002364903
  observe_ms_median: 0.4082609966644668
- phase: dagger2
  timesteps: 0
  wall_s: 76.1
  success_rate: 1.0
  cost_ratio: 1.0102147495737905
  length: 85.84
  elbows: 2.32
  install: 11.224429329955836
  route_ms_median: 1.9881524995071231
  observe_ms_median: 0.3675734997159452
- phase: dagger3
  timesteps: 0
  wall_s: 99.1
  success_rate: 1.0
  cost_ratio: 1.0031177944862155
  length: 85.52
  elbows: 2.24
  install: 11.294108597769128
  route_ms_median: 1.9665110003188602
  observe_ms_median: 0.39153799752966734
- phase: ppo
  timesteps: 25000
  wall_s: 107.5
  success_rate: 1.0
  cost_ratio: 1.0057968190917546
  length: 85.56
  elbows: 2.28
  install: 11.321677693251353
  route_ms_median: 1.8628159996296745
  observe_ms_median: 0.3466014932200778
- phase: ppo
  timesteps: 50000
  wall_s: 114.5
  success_rate: 1.0
  cost_ratio: 1.0057968190917546
  length: 85.56
  elbows: 2.28
  install: 11.422574067292425
  route_ms_median: 1.736449999953038
  observe_ms_median: 0.3398240041860845
- phase: ppo
  timesteps: 75000
  wall_s: 121.4
  success_rate: 1.0
  cost_ratio: 1.0017142857142858
  length: 85.48
  elbows: 2.22
  install: 11.415732730547266
  route_ms_median: 1.9079625008089351
  observe_ms_median: 0.3557765039658989
- phase: ppo
  timesteps: 100000
  wall_s: 128.4
  success_rate: 1.0
  cost_ratio: 1.0032237196765499
  length: 85.52
  elbows: 2.24
  install: 11.358612263579467
  route_ms_median: 1.971158999367617
  observe_ms_median: 0.3804334983215085
- phase: ppo
  timesteps: 125000
  wall_s: 135.9
  success_rate: 1.0
  cost_ratio: 1.0032237196765499
  length: 85.52
  elbows: 2.24
  install: 11.464954300005859
  route_ms_median: 3.0875669999659294
  observe_ms_median: 0.6481569989773561
- phase: ppo
  timesteps: 150000
  wall_s: 143.9
  success_rate: 1.0
  cost_ratio: 1.0058743220861883
  length: 85.56
  elbows: 2.28
  install: 11.639444693243476
  route_ms_median: 2.0011460001114756
  observe_ms_median: 0.3998154988948954
- phase: ppo
  timesteps: 175000
  wall_s: 151.2
  success_rate: 1.0
  cost_ratio: 1.0061152859416103
  length: 85.6
  elbows: 2.28
  install: 11.692509979341414
  route_ms_median: 2.4336369997399743
  observe_ms_median: 0.518344500051171
- phase: ppo
  timesteps: 200000
  wall_s: 159.4
  success_rate: 1.0
  cost_ratio: 1.0086730788701024
  length: 85.6
  elbows: 2.3
  install: 11.70498466585995
  route_ms_median: 1.9666904991026968
  observe_ms_median: 0.3814710025835666
- phase: ppo
  timesteps: 225000
  wall_s: 166.6
  success_rate: 1.0
  cost_ratio: 1.00857917383821
  length: 85.56
  elbows: 2.32
  install: 11.438825748755917
  route_ms_median: 3.3849290002763155
  observe_ms_median: 0.6226644964044681
- phase: ppo
  timesteps: 250000
  wall_s: 173.9
  success_rate: 1.0
  cost_ratio: 1.0068648881239242
  length: 85.52
  elbows: 2.3
  install: 11.324502766201775
  route_ms_median: 2.4395230002483004
  observe_ms_median: 0.49814700105343945
- phase: ppo
  timesteps: 275000
  wall_s: 180.7
  success_rate: 1.0
  cost_ratio: 1.0043648881239242
  length: 85.52
  elbows: 2.26
  install: 11.683929838674633
  route_ms_median: 1.8727900005615084
  observe_ms_median: 0.3579914982765331
- phase: ppo
  timesteps: 300000
  wall_s: 189.0
  success_rate: 1.0
  cost_ratio: 1.0029642857142858
  length: 85.48
  elbows: 2.24
  install: 11.498043227366948
  route_ms_median: 1.9440670002950355
  observe_ms_median: 0.3601950002121157
- phase: final
  timesteps: 301056
  wall_s: 189.4
  success_rate: 1.0
  cost_ratio: 1.0068197074010328
  length: 85.52
  elbows: 2.3
  install: 11.523615879671508
  route_ms_median: 1.7877974996736157
  observe_ms_median: 0.33613100640650373
observation_size: 104
actions: 6
