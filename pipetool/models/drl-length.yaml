# A copy of pipetool-model.yaml inside the .zip, for people; pipetool reads only the .zip.
format: pipetool/model-2
config:
  preset: length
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
    length: 1.0
    elbow: 0.0
    install: 0.0
  scale: 1.0
  success: 100.0
  closer: 1.0
  further: -1.0
  fail: -100.0
reward_scale: 0.01
timesteps: 301056
selected_at_timesteps: 125000
selected_at_wall_s: 157.2
wall_time_s: 213.3
ppo_steps_per_s: 3089.9
time_to_95_success_s: 69.5
machine:
  platform: Linux-6.18.44-fc-v1607-x86_64-with-glibc2.36
  python: 3.11.7
  cpus: 2
  torch: 2.13.0+cpu
  torch_threads: 1
final_eval:
  phase: ppo
  timesteps: 125000
  wall_s: 157.2
  success_rate: 1.0
  cost_ratio: 1.0006473243068987
  length: 85.52
  elbows: 2.92
  install: 10.536081819823703
  route_ms_median: 2.036316000157967
  observe_ms_median: 0.40232700121123344
last_eval:
  phase: final
  timesteps: 301056
  wall_s: 213.2
  success_rate: 1.0
  cost_ratio: 1.0027588178404825
  length: 85.68
  elbows: 3.08
  install: 10.02907280771648
  route_ms_median: 1.9470705010462552
  observe_ms_median: 0.36337700475996826
checkpoint: drl-length.ckpt.zip
log: drl-length.log.csv
evaluations:
- phase: bc
  timesteps: 0
  wall_s: 48.0
  success_rate: 0.9
  cost_ratio: 1.0013333333333334
  length: 81.2
  elbows: 2.888888888888889
  install: 10.063005936159051
  route_ms_median: 2.8973219996260013
  observe_ms_median: 0.6262729984882753
- phase: dagger1
  timesteps: 0
  wall_s: 69.5
  success_rate: 0.98
  cost_ratio: 1.0039724134897088
  length: 84.79591836734694
  elbows: 3.122448979591837
  install: 10.083231350852651
  route_ms_median: 1.7911209997691913
  observe_ms_median: 0.34792948554240866
- phase: dagger2
  timesteps: 0
  wall_s: 89.7
  success_rate: 1.0
  cost_ratio: 1.0030764352982533
  length: 85.8
  elbows: 3.14
  install: 10.171146174897899
  route_ms_median: 1.992551999137504
  observe_ms_median: 0.411448500926781
- phase: dagger3
  timesteps: 0
  wall_s: 113.6
  success_rate: 1.0
  cost_ratio: 1.0009574018262786
  length: 85.56
  elbows: 3.06
  install: 10.225474647297569
  route_ms_median: 3.6640774997067638
  observe_ms_median: 0.8554530013498152
- phase: ppo
  timesteps: 25000
  wall_s: 124.3
  success_rate: 1.0
  cost_ratio: 1.0009574018262786
  length: 85.56
  elbows: 3.06
  install: 10.23263061060032
  route_ms_median: 2.3899314992377185
  observe_ms_median: 0.4823354956897674
- phase: ppo
  timesteps: 50000
  wall_s: 132.7
  success_rate: 1.0
  cost_ratio: 1.0022355926712319
  length: 85.68
  elbows: 3.02
  install: 10.382221392224478
  route_ms_median: 2.7053794992752955
  observe_ms_median: 0.5455550017359201
- phase: ppo
  timesteps: 75000
  wall_s: 141.6
  success_rate: 1.0
  cost_ratio: 1.0036089458516828
  length: 85.76
  elbows: 3.26
  install: 10.37994185016127
  route_ms_median: 1.9044735008719726
  observe_ms_median: 0.4076924979017349
- phase: ppo
  timesteps: 100000
  wall_s: 149.6
  success_rate: 1.0
  cost_ratio: 1.003714450111566
  length: 85.76
  elbows: 3.1
  install: 10.432344205869247
  route_ms_median: 2.4087909996524104
  observe_ms_median: 0.4901595075352816
- phase: ppo
  timesteps: 125000
  wall_s: 157.2
  success_rate: 1.0
  cost_ratio: 1.0006473243068987
  length: 85.52
  elbows: 2.92
  install: 10.536081819823703
  route_ms_median: 2.036316000157967
  observe_ms_median: 0.40232700121123344
- phase: ppo
  timesteps: 150000
  wall_s: 164.4
  success_rate: 1.0
  cost_ratio: 1.003378816752677
  length: 85.72
  elbows: 3.24
  install: 10.570263408428024
  route_ms_median: 1.844569500462967
  observe_ms_median: 0.3503990037643234
- phase: ppo
  timesteps: 175000
  wall_s: 173.0
  success_rate: 1.0
  cost_ratio: 1.0026245970341714
  length: 85.64
  elbows: 2.98
  install: 10.479248685323032
  route_ms_median: 3.072232000704389
  observe_ms_median: 0.6049609983165283
- phase: ppo
  timesteps: 200000
  wall_s: 181.2
  success_rate: 1.0
  cost_ratio: 1.0006473243068987
  length: 85.52
  elbows: 2.96
  install: 10.2595064023073
  route_ms_median: 1.9243610004195943
  observe_ms_median: 0.37286399037839146
- phase: ppo
  timesteps: 225000
  wall_s: 190.5
  success_rate: 1.0
  cost_ratio: 1.0006473243068987
  length: 85.52
  elbows: 2.88
  install: 10.353348792540691
  route_ms_median: 2.8869155003121705
  observe_ms_median: 0.542830498488911
- phase: ppo
  timesteps: 250000
  wall_s: 198.5
  success_rate: 1.0
  cost_ratio: 1.005968998818996
  length: 85.88
  elbows: 3.32
  install: 9.497672706222255
  route_ms_median: 1.8651150003279326
  observe_ms_median: 0.3804044981734478
- phase: ppo
  timesteps: 275000
  wall_s: 205.7
  success_rate: 1.0
  cost_ratio: 1.0038417965638866
  length: 85.72
  elbows: 3.2
  install: 9.942579614051413
  route_ms_median: 1.853712498814275
  observe_ms_median: 0.39766649933881126
- phase: ppo
  timesteps: 300000
  wall_s: 212.7
  success_rate: 1.0
  cost_ratio: 1.0027588178404825
  length: 85.68
  elbows: 3.08
  install: 10.091593344940737
  route_ms_median: 1.9254640001236112
  observe_ms_median: 0.3621829937401344
- phase: final
  timesteps: 301056
  wall_s: 213.2
  success_rate: 1.0
  cost_ratio: 1.0027588178404825
  length: 85.68
  elbows: 3.08
  install: 10.02907280771648
  route_ms_median: 1.9470705010462552
  observe_ms_median: 0.36337700475996826
observation_size: 104
actions: 6
