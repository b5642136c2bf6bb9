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
  drop:
  - angle
  guide_block: 1
  eval_every: 25000
  eval_rooms: 50
  checkpoint_every: 100000
  threads: 1
  reward_scale: 0.01
  rooms: world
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
selected_at_timesteps: 151552
selected_at_wall_s: 1322.6
wall_time_s: 1322.8
ppo_steps_per_s: 757.8
time_to_95_success_s: 177.3
machine:
  platform: Linux-6.18.44-fc-v3296-x86_64-with-glibc2.36
  python: 3.11.7
  cpus: 2
  torch: 2.13.0+cpu
  torch_threads: 1
final_eval:
  phase: final
  timesteps: 151552
  wall_s: 1322.6
  success_rate: 1.0
  cost_ratio: 1.2125611599757518
  length: 137.62
  elbows: 7.9
  install: 1.6363369218782366
  route_ms_median: 13.905322997743497
  observe_ms_median: 1.273605492315255
last_eval:
  phase: final
  timesteps: 151552
  wall_s: 1322.6
  success_rate: 1.0
  cost_ratio: 1.2125611599757518
  length: 137.62
  elbows: 7.9
  install: 1.6363369218782366
  route_ms_median: 13.905322997743497
  observe_ms_median: 1.273605492315255
checkpoint: no-angle.ckpt.zip
log: no-angle.log.csv
evaluations:
- phase: bc
  timesteps: 0
  wall_s: 41.2
  success_rate: 0.94
  cost_ratio: 1.5303324254928206
  length: 138.27659574468086
  elbows: 5.617021276595745
  install: 3.5508136126156202
  route_ms_median: 4.682165999838617
  observe_ms_median: 1.161495009000646
- phase: dagger1
  timesteps: 0
  wall_s: 102.2
  success_rate: 0.94
  cost_ratio: 1.2111814700242138
  length: 144.53191489361703
  elbows: 8.297872340425531
  install: 0.7710610743720214
  route_ms_median: 5.723324000427965
  observe_ms_median: 1.1445595118857455
- phase: dagger2
  timesteps: 0
  wall_s: 177.3
  success_rate: 0.98
  cost_ratio: 1.272692307920291
  length: 147.9795918367347
  elbows: 10.551020408163266
  install: 1.1008337226025782
  route_ms_median: 11.31568350319867
  observe_ms_median: 1.132864985265769
- phase: dagger3
  timesteps: 0
  wall_s: 311.3
  success_rate: 0.96
  cost_ratio: 1.2970197454761807
  length: 151.66666666666666
  elbows: 10.3125
  install: 1.0686013693489802
  route_ms_median: 7.596079998620553
  observe_ms_median: 1.1752930258808192
- phase: dagger4
  timesteps: 0
  wall_s: 473.7
  success_rate: 0.94
  cost_ratio: 1.2812185068702469
  length: 152.04255319148936
  elbows: 10.042553191489361
  install: 0.9495863490103269
  route_ms_median: 6.5996830016956665
  observe_ms_median: 1.1055040122300852
- phase: dagger5
  timesteps: 0
  wall_s: 744.0
  success_rate: 0.9
  cost_ratio: 1.2249544414408655
  length: 137.73333333333332
  elbows: 8.88888888888889
  install: 1.108124791589185
  route_ms_median: 7.077877500705654
  observe_ms_median: 1.1321350139041897
- phase: dagger6
  timesteps: 0
  wall_s: 1105.1
  success_rate: 0.92
  cost_ratio: 1.1533677334705053
  length: 135.84782608695653
  elbows: 8.652173913043478
  install: 0.9149853516312458
  route_ms_median: 18.264113998156972
  observe_ms_median: 1.5355139839812182
- phase: ppo
  timesteps: 25000
  wall_s: 1161.6
  success_rate: 0.94
  cost_ratio: 1.2468476611632442
  length: 142.9787234042553
  elbows: 9.76595744680851
  install: 1.1243657187782745
  route_ms_median: 8.322277000843314
  observe_ms_median: 0.9383264696225524
- phase: ppo
  timesteps: 50000
  wall_s: 1191.9
  success_rate: 0.92
  cost_ratio: 1.176927007379955
  length: 131.02173913043478
  elbows: 8.173913043478262
  install: 1.2195341630541061
  route_ms_median: 7.329745501920115
  observe_ms_median: 0.8548690166207962
- phase: ppo
  timesteps: 75000
  wall_s: 1223.4
  success_rate: 0.94
  cost_ratio: 1.1625396168213946
  length: 134.14893617021278
  elbows: 8.425531914893616
  install: 0.9536272076577073
  route_ms_median: 5.9784570003103
  observe_ms_median: 0.7942645024741068
- phase: ppo
  timesteps: 100000
  wall_s: 1246.8
  success_rate: 0.96
  cost_ratio: 1.272997390117803
  length: 134.0
  elbows: 9.145833333333334
  install: 1.342260397417242
  route_ms_median: 10.389561502961442
  observe_ms_median: 1.6778465032984968
- phase: ppo
  timesteps: 125000
  wall_s: 1278.8
  success_rate: 0.96
  cost_ratio: 1.1999845154842574
  length: 131.5
  elbows: 8.0
  install: 1.3021002798551886
  route_ms_median: 13.614646999485558
  observe_ms_median: 1.661559519561706
- phase: ppo
  timesteps: 150000
  wall_s: 1318.8
  success_rate: 1.0
  cost_ratio: 1.2193710690864263
  length: 138.34
  elbows: 8.18
  install: 1.5676095951002644
  route_ms_median: 11.523016502906103
  observe_ms_median: 1.4724190114066005
- phase: final
  timesteps: 151552
  wall_s: 1322.6
  success_rate: 1.0
  cost_ratio: 1.2125611599757518
  length: 137.62
  elbows: 7.9
  install: 1.6363369218782366
  route_ms_median: 13.905322997743497
  observe_ms_median: 1.273605492315255
observation_size: 92
actions: 6
