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
selected_at_timesteps: 50000
selected_at_wall_s: 161.7
wall_time_s: 229.4
ppo_steps_per_s: 3685.9
time_to_95_success_s: 48.0
machine:
  platform: Linux-6.18.44-fc-v1607-x86_64-with-glibc2.36
  python: 3.11.7
  cpus: 2
  torch: 2.13.0+cpu
  torch_threads: 1
final_eval:
  phase: ppo
  timesteps: 50000
  wall_s: 161.7
  success_rate: 1.0
  cost_ratio: 1.0624971781111259
  length: 96.6
  elbows: 7.6
  install: 0.5693442572107655
  route_ms_median: 1.9534424991434207
  observe_ms_median: 0.3707964951900067
last_eval:
  phase: final
  timesteps: 301056
  wall_s: 229.4
  success_rate: 1.0
  cost_ratio: 1.0727179194758483
  length: 97.8
  elbows: 7.92
  install: 0.4425976219299986
  route_ms_median: 1.8791574993883842
  observe_ms_median: 0.34714199318841565
checkpoint: no-angle.ckpt.zip
log: no-angle.log.csv
evaluations:
- phase: bc
  timesteps: 0
  wall_s: 48.0
  success_rate: 0.98
  cost_ratio: 1.6419021399338696
  length: 123.12244897959184
  elbows: 7.081632653061225
  install: 2.661697916032345
  route_ms_median: 2.3990054996829713
  observe_ms_median: 0.45455350391421234
- phase: dagger1
  timesteps: 0
  wall_s: 84.8
  success_rate: 1.0
  cost_ratio: 1.1523446591907283
  length: 98.44
  elbows: 7.16
  install: 1.1408810496302204
  route_ms_median: 2.0491044997470453
  observe_ms_median: 0.44343700574245304
- phase: dagger2
  timesteps: 0
  wall_s: 114.3
  success_rate: 1.0
  cost_ratio: 1.0943395808057397
  length: 96.48
  elbows: 7.3
  install: 0.8432968989673714
  route_ms_median: 1.9159654993927688
  observe_ms_median: 0.37041649648017483
- phase: dagger3
  timesteps: 0
  wall_s: 146.0
  success_rate: 1.0
  cost_ratio: 1.0643800690530802
  length: 95.44
  elbows: 7.28
  install: 0.6725575807977131
  route_ms_median: 1.8144705009035533
  observe_ms_median: 0.3696069916259148
- phase: ppo
  timesteps: 25000
  wall_s: 154.7
  success_rate: 1.0
  cost_ratio: 1.0659181001531506
  length: 96.4
  elbows: 7.78
  install: 0.541269833770725
  route_ms_median: 1.9470080005703494
  observe_ms_median: 0.39304050096689025
- phase: ppo
  timesteps: 50000
  wall_s: 161.7
  success_rate: 1.0
  cost_ratio: 1.0624971781111259
  length: 96.6
  elbows: 7.6
  install: 0.5693442572107655
  route_ms_median: 1.9534424991434207
  observe_ms_median: 0.3707964951900067
- phase: ppo
  timesteps: 75000
  wall_s: 168.3
  success_rate: 1.0
  cost_ratio: 1.0732124821712943
  length: 96.88
  elbows: 7.4
  install: 0.6198745152588814
  route_ms_median: 2.033431499512517
  observe_ms_median: 0.3831470012300997
- phase: ppo
  timesteps: 100000
  wall_s: 175.9
  success_rate: 1.0
  cost_ratio: 1.0713336940253724
  length: 97.0
  elbows: 7.62
  install: 0.5719936945936518
  route_ms_median: 1.9908314989152132
  observe_ms_median: 0.370607002878387
- phase: ppo
  timesteps: 125000
  wall_s: 182.7
  success_rate: 1.0
  cost_ratio: 1.0709471813015967
  length: 98.04
  elbows: 8.22
  install: 0.3823923069997418
  route_ms_median: 2.017236000938283
  observe_ms_median: 0.39796249802748207
- phase: ppo
  timesteps: 150000
  wall_s: 189.4
  success_rate: 1.0
  cost_ratio: 1.1489550533254091
  length: 102.88
  elbows: 9.02
  install: 0.4633070104922834
  route_ms_median: 1.951059500242991
  observe_ms_median: 0.3769944996747654
- phase: ppo
  timesteps: 175000
  wall_s: 196.4
  success_rate: 1.0
  cost_ratio: 1.0859636894906115
  length: 97.96
  elbows: 7.9
  install: 0.5440071137386953
  route_ms_median: 1.9266360004621674
  observe_ms_median: 0.40268200064019766
- phase: ppo
  timesteps: 200000
  wall_s: 203.0
  success_rate: 1.0
  cost_ratio: 1.0846593352650011
  length: 97.08
  elbows: 8.04
  install: 0.53480789165378
  route_ms_median: 2.163645999644359
  observe_ms_median: 0.41262749982706737
- phase: ppo
  timesteps: 225000
  wall_s: 209.7
  success_rate: 1.0
  cost_ratio: 1.0762337682748337
  length: 95.96
  elbows: 7.72
  install: 0.576378557649004
  route_ms_median: 2.0380390005811932
  observe_ms_median: 0.38706749182892963
- phase: ppo
  timesteps: 250000
  wall_s: 216.3
  success_rate: 1.0
  cost_ratio: 1.0663644035460966
  length: 96.6
  elbows: 7.74
  install: 0.4987606043398888
  route_ms_median: 1.875227000709856
  observe_ms_median: 0.35733700133278035
- phase: ppo
  timesteps: 275000
  wall_s: 222.7
  success_rate: 1.0
  cost_ratio: 1.092467462958773
  length: 99.4
  elbows: 8.3
  install: 0.39048361362522777
  route_ms_median: 2.117862500199408
  observe_ms_median: 0.37493450963665964
- phase: ppo
  timesteps: 300000
  wall_s: 228.9
  success_rate: 1.0
  cost_ratio: 1.0721512637283126
  length: 97.88
  elbows: 7.92
  install: 0.44734541257752125
  route_ms_median: 1.9411684997976408
  observe_ms_median: 0.35023450072912965
- phase: final
  timesteps: 301056
  wall_s: 229.4
  success_rate: 1.0
  cost_ratio: 1.0727179194758483
  length: 97.8
  elbows: 7.92
  install: 0.4425976219299986
  route_ms_median: 1.8791574993883842
  observe_ms_median: 0.34714199318841565
observation_size: 84
actions: 6
