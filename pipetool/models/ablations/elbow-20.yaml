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
selected_at_timesteps: 0
selected_at_wall_s: 291.9
wall_time_s: 437.0
ppo_steps_per_s: 3251.0
time_to_95_success_s: 91.2
machine:
  platform: Linux-6.18.44-fc-v1607-x86_64-with-glibc2.36
  python: 3.11.7
  cpus: 2
  torch: 2.13.0+cpu
  torch_threads: 1
final_eval:
  phase: dagger5
  timesteps: 0
  wall_s: 291.9
  success_rate: 1.0
  cost_ratio: 1.179963729701515
  length: 91.72
  elbows: 4.44
  install: 2.667746097448314
  route_ms_median: 2.2289309999905527
  observe_ms_median: 0.4908129994873889
last_eval:
  phase: final
  timesteps: 301056
  wall_s: 436.9
  success_rate: 1.0
  cost_ratio: 1.2321947395991513
  length: 88.48
  elbows: 4.16
  install: 3.4899612840691843
  route_ms_median: 1.8063504985548207
  observe_ms_median: 0.3371365028215223
checkpoint: elbow-20.ckpt.zip
log: elbow-20.log.csv
evaluations:
- phase: bc
  timesteps: 0
  wall_s: 52.8
  success_rate: 0.94
  cost_ratio: 2.101046144389524
  length: 98.53191489361703
  elbows: 4.48936170212766
  install: 8.090527140800155
  route_ms_median: 2.0020020001538796
  observe_ms_median: 0.42615950314939255
- phase: dagger1
  timesteps: 0
  wall_s: 91.2
  success_rate: 1.0
  cost_ratio: 1.4302750494491634
  length: 91.92
  elbows: 4.0
  install: 4.373540949007489
  route_ms_median: 1.9570314998418326
  observe_ms_median: 0.4198929918857175
- phase: dagger2
  timesteps: 0
  wall_s: 143.5
  success_rate: 1.0
  cost_ratio: 1.2752800721172437
  length: 94.0
  elbows: 4.64
  install: 3.141505285882937
  route_ms_median: 3.1166500002655084
  observe_ms_median: 0.6569809984284802
- phase: dagger3
  timesteps: 0
  wall_s: 195.5
  success_rate: 1.0
  cost_ratio: 1.256705945198045
  length: 96.24
  elbows: 4.68
  install: 2.919339188815941
  route_ms_median: 2.2525214999404852
  observe_ms_median: 0.49693849268805934
- phase: dagger4
  timesteps: 0
  wall_s: 245.2
  success_rate: 1.0
  cost_ratio: 1.2487796558910575
  length: 94.68
  elbows: 4.44
  install: 3.028051452790276
  route_ms_median: 2.0511504999376484
  observe_ms_median: 0.4217370023980038
- phase: dagger5
  timesteps: 0
  wall_s: 291.9
  success_rate: 1.0
  cost_ratio: 1.179963729701515
  length: 91.72
  elbows: 4.44
  install: 2.667746097448314
  route_ms_median: 2.2289309999905527
  observe_ms_median: 0.4908129994873889
- phase: dagger6
  timesteps: 0
  wall_s: 342.7
  success_rate: 1.0
  cost_ratio: 1.2614551228544277
  length: 92.4
  elbows: 4.14
  install: 3.3924520180693203
  route_ms_median: 2.012834000197472
  observe_ms_median: 0.4451675040400005
- phase: ppo
  timesteps: 25000
  wall_s: 351.1
  success_rate: 1.0
  cost_ratio: 1.2127193175081028
  length: 90.48
  elbows: 4.2
  install: 3.093272907706377
  route_ms_median: 1.8470980003257864
  observe_ms_median: 0.38123650392662967
- phase: ppo
  timesteps: 50000
  wall_s: 358.1
  success_rate: 1.0
  cost_ratio: 1.239787124751019
  length: 93.24
  elbows: 4.68
  install: 3.045397562224589
  route_ms_median: 1.9621215005827253
  observe_ms_median: 0.3811425031017279
- phase: ppo
  timesteps: 75000
  wall_s: 365.3
  success_rate: 1.0
  cost_ratio: 1.2448652605928092
  length: 89.48
  elbows: 4.14
  install: 3.420209676658593
  route_ms_median: 1.9402709995119949
  observe_ms_median: 0.4057475034642266
- phase: ppo
  timesteps: 100000
  wall_s: 372.7
  success_rate: 1.0
  cost_ratio: 1.2127829083641994
  length: 89.48
  elbows: 4.36
  install: 3.1170790943813005
  route_ms_median: 1.9107395000901306
  observe_ms_median: 0.364702490514901
- phase: ppo
  timesteps: 125000
  wall_s: 380.3
  success_rate: 1.0
  cost_ratio: 1.2097957907315076
  length: 91.08
  elbows: 4.52
  install: 2.924392911746431
  route_ms_median: 1.9362145003469777
  observe_ms_median: 0.3656860026239883
- phase: ppo
  timesteps: 150000
  wall_s: 387.6
  success_rate: 1.0
  cost_ratio: 1.1928639470298465
  length: 90.2
  elbows: 4.46
  install: 2.8319618131423083
  route_ms_median: 1.9622429999799351
  observe_ms_median: 0.4396089971123729
- phase: ppo
  timesteps: 175000
  wall_s: 396.5
  success_rate: 1.0
  cost_ratio: 1.2041240880220154
  length: 89.28
  elbows: 4.42
  install: 2.97528467341999
  route_ms_median: 2.9496064998966176
  observe_ms_median: 0.5974594951112522
- phase: ppo
  timesteps: 200000
  wall_s: 405.1
  success_rate: 1.0
  cost_ratio: 1.2319268436463011
  length: 87.52
  elbows: 4.24
  install: 3.447227943692663
  route_ms_median: 2.334246999453171
  observe_ms_median: 0.49276500521955313
- phase: ppo
  timesteps: 225000
  wall_s: 413.9
  success_rate: 1.0
  cost_ratio: 1.244923091943846
  length: 87.72
  elbows: 4.14
  install: 3.4762122548928853
  route_ms_median: 2.8002399994875304
  observe_ms_median: 0.6197724969752016
- phase: ppo
  timesteps: 250000
  wall_s: 422.3
  success_rate: 1.0
  cost_ratio: 1.2289763345615976
  length: 89.4
  elbows: 4.26
  install: 3.3359610182684976
  route_ms_median: 1.8512544993427582
  observe_ms_median: 0.36323849963082466
- phase: ppo
  timesteps: 275000
  wall_s: 429.5
  success_rate: 1.0
  cost_ratio: 1.2149683575983727
  length: 89.88
  elbows: 4.28
  install: 3.1904673244827304
  route_ms_median: 1.8960524994326988
  observe_ms_median: 0.36508750417851843
- phase: ppo
  timesteps: 300000
  wall_s: 436.4
  success_rate: 1.0
  cost_ratio: 1.233881486587103
  length: 88.48
  elbows: 4.16
  install: 3.5032946174025175
  route_ms_median: 1.868434999778401
  observe_ms_median: 0.340673003847769
- phase: final
  timesteps: 301056
  wall_s: 436.9
  success_rate: 1.0
  cost_ratio: 1.2321947395991513
  length: 88.48
  elbows: 4.16
  install: 3.4899612840691843
  route_ms_median: 1.8063504985548207
  observe_ms_median: 0.3371365028215223
observation_size: 104
actions: 6
