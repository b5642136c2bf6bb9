# A copy of pipetool-model.yaml inside the .zip, for people; pipetool reads only the .zip.
format: pipetool/model-2
config:
  preset: length+elbow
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
    install: 0.0
    tee: null
  scale: 1.0
  success: 100.0
  closer: 1.0
  further: -1.0
  fail: -100.0
reward_scale: 0.01
timesteps: 151552
selected_at_timesteps: 0
selected_at_wall_s: 1600.3
wall_time_s: 1833.8
ppo_steps_per_s: 693.7
time_to_95_success_s: 97.8
machine:
  platform: Linux-6.18.44-fc-v2771-x86_64-with-glibc2.36
  python: 3.11.7
  cpus: 2
  torch: 2.13.0+cpu
  torch_threads: 1
final_eval:
  phase: dagger6
  timesteps: 0
  wall_s: 1600.3
  success_rate: 0.98
  cost_ratio: 1.0243418378969371
  length: 151.79591836734693
  elbows: 3.0816326530612246
  install: 10.734420632749513
  route_ms_median: 24.060882000412676
  observe_ms_median: 7.468961993254197
last_eval:
  phase: final
  timesteps: 151552
  wall_s: 1833.6
  success_rate: 0.98
  cost_ratio: 1.0304197382972908
  length: 152.12244897959184
  elbows: 3.183673469387755
  install: 10.66642846624046
  route_ms_median: 22.57772049961204
  observe_ms_median: 4.4441104955694755
checkpoint: drl-length+elbow.ckpt.zip
log: drl-length+elbow.log.csv
evaluations:
- phase: bc
  timesteps: 0
  wall_s: 97.8
  success_rate: 0.96
  cost_ratio: 1.2597801281052163
  length: 175.45833333333334
  elbows: 5.4375
  install: 10.261244580545414
  route_ms_median: 9.995870499551529
  observe_ms_median: 2.0421844974407577
- phase: dagger1
  timesteps: 0
  wall_s: 201.8
  success_rate: 0.96
  cost_ratio: 1.048821625983298
  length: 156.375
  elbows: 3.2083333333333335
  install: 10.570382783125345
  route_ms_median: 12.708798500170815
  observe_ms_median: 2.81661949793488
- phase: dagger2
  timesteps: 0
  wall_s: 320.5
  success_rate: 0.98
  cost_ratio: 1.0525491835542815
  length: 153.22448979591837
  elbows: 3.5510204081632653
  install: 10.646449397779268
  route_ms_median: 10.226923000118404
  observe_ms_median: 2.097528010381211
- phase: dagger3
  timesteps: 0
  wall_s: 453.4
  success_rate: 0.98
  cost_ratio: 1.0519538449896062
  length: 157.30612244897958
  elbows: 3.326530612244898
  install: 10.740203961435789
  route_ms_median: 9.586469001078513
  observe_ms_median: 2.093980492645642
- phase: dagger4
  timesteps: 0
  wall_s: 657.5
  success_rate: 0.96
  cost_ratio: 1.0271612454181538
  length: 152.89583333333334
  elbows: 3.0
  install: 10.969856745229855
  route_ms_median: 10.459167000590242
  observe_ms_median: 2.2382099969036062
- phase: dagger5
  timesteps: 0
  wall_s: 1054.0
  success_rate: 0.96
  cost_ratio: 1.021240349145925
  length: 152.35416666666666
  elbows: 3.0208333333333335
  install: 10.87880047854776
  route_ms_median: 22.384679000424512
  observe_ms_median: 1.461851994463359
- phase: dagger6
  timesteps: 0
  wall_s: 1600.3
  success_rate: 0.98
  cost_ratio: 1.0243418378969371
  length: 151.79591836734693
  elbows: 3.0816326530612246
  install: 10.734420632749513
  route_ms_median: 24.060882000412676
  observe_ms_median: 7.468961993254197
- phase: ppo
  timesteps: 25000
  wall_s: 1657.6
  success_rate: 0.98
  cost_ratio: 1.025710407103204
  length: 152.0
  elbows: 3.0816326530612246
  install: 10.732585255070749
  route_ms_median: 23.736054499750026
  observe_ms_median: 5.810023999401892
- phase: ppo
  timesteps: 50000
  wall_s: 1691.1
  success_rate: 0.98
  cost_ratio: 1.0307238542088988
  length: 152.6122448979592
  elbows: 3.163265306122449
  install: 10.75998790012877
  route_ms_median: 10.059659500257112
  observe_ms_median: 1.9307465063320706
- phase: ppo
  timesteps: 75000
  wall_s: 1720.0
  success_rate: 0.98
  cost_ratio: 1.0318660881621005
  length: 151.91836734693877
  elbows: 3.2244897959183674
  install: 10.612769883680606
  route_ms_median: 18.92903599946294
  observe_ms_median: 2.726402490225155
- phase: ppo
  timesteps: 100000
  wall_s: 1750.3
  success_rate: 0.98
  cost_ratio: 1.0403733795136978
  length: 152.12244897959184
  elbows: 3.2857142857142856
  install: 10.541458791305326
  route_ms_median: 19.747382999412366
  observe_ms_median: 3.517268008181418
- phase: ppo
  timesteps: 125000
  wall_s: 1790.9
  success_rate: 0.98
  cost_ratio: 1.0347065050820712
  length: 152.3265306122449
  elbows: 3.2653061224489797
  install: 10.645333777208126
  route_ms_median: 23.603005499353458
  observe_ms_median: 4.1939345028367825
- phase: ppo
  timesteps: 150000
  wall_s: 1829.6
  success_rate: 0.98
  cost_ratio: 1.030363794867287
  length: 152.12244897959184
  elbows: 3.183673469387755
  install: 10.666298391253628
  route_ms_median: 23.517714999798045
  observe_ms_median: 5.569696496422694
- phase: final
  timesteps: 151552
  wall_s: 1833.6
  success_rate: 0.98
  cost_ratio: 1.0304197382972908
  length: 152.12244897959184
  elbows: 3.183673469387755
  install: 10.66642846624046
  route_ms_median: 22.57772049961204
  observe_ms_median: 4.4441104955694755
observation_size: 112
actions: 6
