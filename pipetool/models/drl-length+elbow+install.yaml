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
    install: 0.15
  scale: 1.0
  success: 100.0
  closer: 1.0
  further: -1.0
  fail: -100.0
reward_scale: 0.01
timesteps: 301056
selected_at_timesteps: 0
selected_at_wall_s: 302.8
wall_time_s: 392.0
ppo_steps_per_s: 3441.1
time_to_95_success_s: 97.5
machine:
  platform: Linux-6.18.44-fc-v1607-x86_64-with-glibc2.36
  python: 3.11.7
  cpus: 2
  torch: 2.13.0+cpu
  torch_threads: 1
final_eval:
  phase: dagger6
  timesteps: 0
  wall_s: 302.8
  success_rate: 1.0
  cost_ratio: 1.0367426733276097
  length: 96.36
  elbows: 7.48
  install: 0.45381474275473577
  route_ms_median: 1.9815010000456823
  observe_ms_median: 0.4484140044951346
last_eval:
  phase: final
  timesteps: 301056
  wall_s: 392.0
  success_rate: 1.0
  cost_ratio: 1.0775626042302546
  length: 96.16
  elbows: 8.16
  install: 0.5091466547292284
  route_ms_median: 2.1721595012422767
  observe_ms_median: 0.40249450557894306
checkpoint: drl-length+elbow+install.ckpt.zip
log: drl-length+elbow+install.log.csv
evaluations:
- phase: bc
  timesteps: 0
  wall_s: 63.8
  success_rate: 0.88
  cost_ratio: 1.9365500295853117
  length: 138.0
  elbows: 7.409090909090909
  install: 3.0939834206347814
  route_ms_median: 3.327633999106183
  observe_ms_median: 0.6520375000036438
- phase: dagger1
  timesteps: 0
  wall_s: 97.5
  success_rate: 1.0
  cost_ratio: 1.1368038747762845
  length: 96.96
  elbows: 7.76
  install: 1.047321047489871
  route_ms_median: 2.0673025010182755
  observe_ms_median: 0.43783100682048826
- phase: dagger2
  timesteps: 0
  wall_s: 133.6
  success_rate: 1.0
  cost_ratio: 1.2053843939027205
  length: 105.72
  elbows: 8.56
  install: 0.9920253971351434
  route_ms_median: 2.2647679998044623
  observe_ms_median: 0.46190049397409894
- phase: dagger3
  timesteps: 0
  wall_s: 170.7
  success_rate: 1.0
  cost_ratio: 1.0456932576322868
  length: 94.44
  elbows: 7.46
  install: 0.5842556892791919
  route_ms_median: 2.0762100002684747
  observe_ms_median: 0.43068300055892905
- phase: dagger4
  timesteps: 0
  wall_s: 209.2
  success_rate: 1.0
  cost_ratio: 1.0555915177138375
  length: 96.64
  elbows: 7.06
  install: 0.6942127902048278
  route_ms_median: 2.0982549995096633
  observe_ms_median: 0.39989649940253
- phase: dagger5
  timesteps: 0
  wall_s: 253.7
  success_rate: 1.0
  cost_ratio: 1.0381845495888744
  length: 96.0
  elbows: 7.32
  install: 0.5869173891815461
  route_ms_median: 2.274779500112345
  observe_ms_median: 0.5323935001797508
- phase: dagger6
  timesteps: 0
  wall_s: 302.8
  success_rate: 1.0
  cost_ratio: 1.0367426733276097
  length: 96.36
  elbows: 7.48
  install: 0.45381474275473577
  route_ms_median: 1.9815010000456823
  observe_ms_median: 0.4484140044951346
- phase: ppo
  timesteps: 25000
  wall_s: 311.5
  success_rate: 1.0
  cost_ratio: 1.0451191213283983
  length: 96.64
  elbows: 7.98
  install: 0.2912708438799685
  route_ms_median: 2.1474804998433683
  observe_ms_median: 0.40996250663738465
- phase: ppo
  timesteps: 50000
  wall_s: 319.7
  success_rate: 1.0
  cost_ratio: 1.0411740845617772
  length: 96.44
  elbows: 7.82
  install: 0.3595796627710083
  route_ms_median: 2.2722699995938456
  observe_ms_median: 0.4309685073167202
- phase: ppo
  timesteps: 75000
  wall_s: 326.8
  success_rate: 1.0
  cost_ratio: 1.0705841900855362
  length: 94.16
  elbows: 7.4
  install: 0.7671487789424936
  route_ms_median: 2.032475500527653
  observe_ms_median: 0.4200274997856468
- phase: ppo
  timesteps: 100000
  wall_s: 334.5
  success_rate: 1.0
  cost_ratio: 1.0515678119223102
  length: 95.56
  elbows: 7.58
  install: 0.5238904083522171
  route_ms_median: 3.3250099995711935
  observe_ms_median: 0.7023189982646727
- phase: ppo
  timesteps: 125000
  wall_s: 343.1
  success_rate: 1.0
  cost_ratio: 1.0481439691787788
  length: 95.0
  elbows: 7.5
  install: 0.5762563179990723
  route_ms_median: 2.0749134992001927
  observe_ms_median: 0.45513550321629737
- phase: ppo
  timesteps: 150000
  wall_s: 350.0
  success_rate: 1.0
  cost_ratio: 1.0456845221619673
  length: 95.28
  elbows: 7.52
  install: 0.5389238050926344
  route_ms_median: 2.0897885005979333
  observe_ms_median: 0.40550550056650536
- phase: ppo
  timesteps: 175000
  wall_s: 356.6
  success_rate: 1.0
  cost_ratio: 1.0551005693061148
  length: 95.4
  elbows: 7.56
  install: 0.5464240801570215
  route_ms_median: 1.9299699997645803
  observe_ms_median: 0.37419549880723935
- phase: ppo
  timesteps: 200000
  wall_s: 363.6
  success_rate: 1.0
  cost_ratio: 1.060789887064847
  length: 95.84
  elbows: 7.84
  install: 0.507032284047955
  route_ms_median: 2.54410699926666
  observe_ms_median: 0.5494894930961891
- phase: ppo
  timesteps: 225000
  wall_s: 370.6
  success_rate: 1.0
  cost_ratio: 1.0557506665248761
  length: 96.44
  elbows: 7.78
  install: 0.5318370162438854
  route_ms_median: 1.9147619996147114
  observe_ms_median: 0.42984000174328685
- phase: ppo
  timesteps: 250000
  wall_s: 377.7
  success_rate: 1.0
  cost_ratio: 1.05868277888307
  length: 95.72
  elbows: 7.82
  install: 0.5665975694543054
  route_ms_median: 1.98144499972841
  observe_ms_median: 0.40681049813429127
- phase: ppo
  timesteps: 275000
  wall_s: 384.5
  success_rate: 1.0
  cost_ratio: 1.0818093092488061
  length: 94.2
  elbows: 7.18
  install: 0.9403466907522329
  route_ms_median: 1.9698975002029329
  observe_ms_median: 0.3917855001418502
- phase: ppo
  timesteps: 300000
  wall_s: 391.4
  success_rate: 1.0
  cost_ratio: 1.092745814768989
  length: 95.92
  elbows: 8.18
  install: 0.6418878580264348
  route_ms_median: 2.0875469999737106
  observe_ms_median: 0.4087109937245259
- phase: final
  timesteps: 301056
  wall_s: 392.0
  success_rate: 1.0
  cost_ratio: 1.0775626042302546
  length: 96.16
  elbows: 8.16
  install: 0.5091466547292284
  route_ms_median: 2.1721595012422767
  observe_ms_median: 0.40249450557894306
observation_size: 104
actions: 6
