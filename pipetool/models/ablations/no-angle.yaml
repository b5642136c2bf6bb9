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
  dagger_rounds: 6
  dagger_rooms: 400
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
  weights:
    length: 0.5
    elbow: 5.0
    install: 0.15
  scale: 1.0
  success: 100.0
  closer: 1.0
  further: -1.0
  fail: -100.0
reward_scale: 0.01
timesteps: 301056
selected_at_timesteps: 0
selected_at_wall_s: 315.4
wall_time_s: 403.9
ppo_steps_per_s: 3474.5
time_to_95_success_s: 47.7
machine:
  platform: Linux-6.18.44-fc-v1607-x86_64-with-glibc2.36
  python: 3.11.7
  cpus: 2
  torch: 2.13.0+cpu
  torch_threads: 1
final_eval:
  phase: dagger6
  timesteps: 0
  wall_s: 315.4
  success_rate: 1.0
  cost_ratio: 1.0564433208338615
  length: 95.88
  elbows: 7.68
  install: 0.5914356182869926
  route_ms_median: 2.9848529993614648
  observe_ms_median: 0.5636704954667948
last_eval:
  phase: final
  timesteps: 301056
  wall_s: 403.8
  success_rate: 1.0
  cost_ratio: 1.0914957355765087
  length: 96.8
  elbows: 8.4
  install: 0.5930504768569419
  route_ms_median: 1.9301740003356826
  observe_ms_median: 0.3726940003616619
checkpoint: no-angle.ckpt.zip
log: no-angle.log.csv
evaluations:
- phase: bc
  timesteps: 0
  wall_s: 47.7
  success_rate: 0.98
  cost_ratio: 1.6419021399338696
  length: 123.12244897959184
  elbows: 7.081632653061225
  install: 2.661697916032345
  route_ms_median: 2.3052980004649726
  observe_ms_median: 0.4417655036377255
- phase: dagger1
  timesteps: 0
  wall_s: 85.2
  success_rate: 1.0
  cost_ratio: 1.1969658487893757
  length: 98.88
  elbows: 7.34
  install: 1.3514978125072474
  route_ms_median: 3.553364500476164
  observe_ms_median: 0.6571450057890615
- phase: dagger2
  timesteps: 0
  wall_s: 130.0
  success_rate: 1.0
  cost_ratio: 1.0751587027394165
  length: 96.12
  elbows: 7.54
  install: 0.6848058549896854
  route_ms_median: 3.35820700001932
  observe_ms_median: 0.7370229986918275
- phase: dagger3
  timesteps: 0
  wall_s: 173.0
  success_rate: 1.0
  cost_ratio: 1.0661623637476194
  length: 97.68
  elbows: 7.68
  install: 0.476008178877938
  route_ms_median: 2.059228500002064
  observe_ms_median: 0.38854599642945686
- phase: dagger4
  timesteps: 0
  wall_s: 219.4
  success_rate: 1.0
  cost_ratio: 1.0837326261308968
  length: 99.2
  elbows: 7.46
  install: 0.7501906197411959
  route_ms_median: 2.9147219993319595
  observe_ms_median: 0.7583304977742955
- phase: dagger5
  timesteps: 0
  wall_s: 267.6
  success_rate: 1.0
  cost_ratio: 1.0763301488582957
  length: 99.16
  elbows: 7.84
  install: 0.5225438491675475
  route_ms_median: 1.9903415004591807
  observe_ms_median: 0.42457350173208397
- phase: dagger6
  timesteps: 0
  wall_s: 315.4
  success_rate: 1.0
  cost_ratio: 1.0564433208338615
  length: 95.88
  elbows: 7.68
  install: 0.5914356182869926
  route_ms_median: 2.9848529993614648
  observe_ms_median: 0.5636704954667948
- phase: ppo
  timesteps: 25000
  wall_s: 324.2
  success_rate: 1.0
  cost_ratio: 1.0659109262484403
  length: 98.24
  elbows: 7.58
  install: 0.6204265363411593
  route_ms_median: 2.52518900015275
  observe_ms_median: 0.4671539963965188
- phase: ppo
  timesteps: 50000
  wall_s: 331.7
  success_rate: 1.0
  cost_ratio: 1.0623137921765329
  length: 97.68
  elbows: 7.92
  install: 0.44694992962048163
  route_ms_median: 2.0693449996542768
  observe_ms_median: 0.4212969970467384
- phase: ppo
  timesteps: 75000
  wall_s: 339.6
  success_rate: 1.0
  cost_ratio: 1.066877501886664
  length: 95.56
  elbows: 7.36
  install: 0.7956881996473523
  route_ms_median: 2.3456139997506398
  observe_ms_median: 0.4532784960247227
- phase: ppo
  timesteps: 100000
  wall_s: 346.5
  success_rate: 1.0
  cost_ratio: 1.0661220371710165
  length: 96.28
  elbows: 7.6
  install: 0.7387840964305731
  route_ms_median: 1.819765000618645
  observe_ms_median: 0.3532165010255994
- phase: ppo
  timesteps: 125000
  wall_s: 355.5
  success_rate: 1.0
  cost_ratio: 1.072840822419475
  length: 96.6
  elbows: 7.86
  install: 0.6394517305843863
  route_ms_median: 3.0946819997552666
  observe_ms_median: 0.5680209987986018
- phase: ppo
  timesteps: 150000
  wall_s: 363.0
  success_rate: 1.0
  cost_ratio: 1.072461521823087
  length: 96.16
  elbows: 7.74
  install: 0.6722699585144706
  route_ms_median: 2.9224435002106475
  observe_ms_median: 0.5767449983977713
- phase: ppo
  timesteps: 175000
  wall_s: 370.8
  success_rate: 1.0
  cost_ratio: 1.0798722163262446
  length: 97.28
  elbows: 7.98
  install: 0.6196029169324069
  route_ms_median: 2.015089000451553
  observe_ms_median: 0.42568149910948705
- phase: ppo
  timesteps: 200000
  wall_s: 377.3
  success_rate: 1.0
  cost_ratio: 1.0839020143052247
  length: 95.48
  elbows: 7.62
  install: 0.8727720862980561
  route_ms_median: 1.8995339996763505
  observe_ms_median: 0.35190849666832946
- phase: ppo
  timesteps: 225000
  wall_s: 383.8
  success_rate: 1.0
  cost_ratio: 1.0898689384367897
  length: 98.6
  elbows: 8.06
  install: 0.614884839683494
  route_ms_median: 2.046328500000527
  observe_ms_median: 0.3471369991530082
- phase: ppo
  timesteps: 250000
  wall_s: 390.1
  success_rate: 1.0
  cost_ratio: 1.0764201000687612
  length: 97.96
  elbows: 8.44
  install: 0.33661338537452695
  route_ms_median: 1.904398999613477
  observe_ms_median: 0.35283649867778877
- phase: ppo
  timesteps: 275000
  wall_s: 396.2
  success_rate: 1.0
  cost_ratio: 1.0573930013380788
  length: 94.64
  elbows: 7.88
  install: 0.5547197616243098
  route_ms_median: 1.9313574994157534
  observe_ms_median: 0.3555484936441644
- phase: ppo
  timesteps: 300000
  wall_s: 403.3
  success_rate: 1.0
  cost_ratio: 1.070979182734118
  length: 95.32
  elbows: 8.04
  install: 0.6037504829857631
  route_ms_median: 2.0368525001686066
  observe_ms_median: 0.3813795010501053
- phase: final
  timesteps: 301056
  wall_s: 403.8
  success_rate: 1.0
  cost_ratio: 1.0914957355765087
  length: 96.8
  elbows: 8.4
  install: 0.5930504768569419
  route_ms_median: 1.9301740003356826
  observe_ms_median: 0.3726940003616619
observation_size: 84
actions: 6
