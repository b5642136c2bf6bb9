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
  elbow_reward: -20
  drop: []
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
    elbow: 20.0
    install: 0.15
    tee: null
  scale: 1.0
  success: 100.0
  closer: 1.0
  further: -1.0
  fail: -100.0
reward_scale: 0.01
timesteps: 151552
selected_at_timesteps: 100000
selected_at_wall_s: 1327.7
wall_time_s: 1404.8
ppo_steps_per_s: 746.6
time_to_95_success_s: 76.7
machine:
  platform: Linux-6.18.44-fc-v3296-x86_64-with-glibc2.36
  python: 3.11.7
  cpus: 2
  torch: 2.13.0+cpu
  torch_threads: 1
final_eval:
  phase: ppo
  timesteps: 100000
  wall_s: 1327.7
  success_rate: 0.98
  cost_ratio: 1.5705828838297287
  length: 132.30612244897958
  elbows: 5.3061224489795915
  install: 4.196537913469292
  route_ms_median: 13.038086999586085
  observe_ms_median: 1.520816014817683
last_eval:
  phase: final
  timesteps: 151552
  wall_s: 1404.7
  success_rate: 0.98
  cost_ratio: 1.5785117212599535
  length: 132.14285714285714
  elbows: 5.836734693877551
  install: 4.041584496494113
  route_ms_median: 9.293887498643016
  observe_ms_median: 1.6431849944638088
checkpoint: elbow-20.ckpt.zip
log: elbow-20.log.csv
evaluations:
- phase: bc
  timesteps: 0
  wall_s: 76.7
  success_rate: 0.98
  cost_ratio: 1.747949419025714
  length: 128.14285714285714
  elbows: 4.73469387755102
  install: 5.545186557496098
  route_ms_median: 10.316012001567287
  observe_ms_median: 1.0790140004246496
- phase: dagger1
  timesteps: 0
  wall_s: 142.9
  success_rate: 0.92
  cost_ratio: 1.5775202313742331
  length: 133.8695652173913
  elbows: 5.913043478260869
  install: 3.4589815181740504
  route_ms_median: 7.023405996733345
  observe_ms_median: 0.8279534922621679
- phase: dagger2
  timesteps: 0
  wall_s: 224.5
  success_rate: 0.94
  cost_ratio: 1.4682885536101913
  length: 141.31914893617022
  elbows: 6.085106382978723
  install: 3.378497404122741
  route_ms_median: 7.365648496488575
  observe_ms_median: 1.2662935696425848
- phase: dagger3
  timesteps: 0
  wall_s: 354.1
  success_rate: 0.92
  cost_ratio: 1.3067843720944707
  length: 135.91304347826087
  elbows: 6.413043478260869
  install: 2.324012967946981
  route_ms_median: 10.560790004092269
  observe_ms_median: 1.1452010003267787
- phase: dagger4
  timesteps: 0
  wall_s: 610.7
  success_rate: 0.96
  cost_ratio: 1.342197292336477
  length: 133.45833333333334
  elbows: 6.145833333333333
  install: 2.7664296865705027
  route_ms_median: 13.611301998025738
  observe_ms_median: 2.865163995011244
- phase: dagger5
  timesteps: 0
  wall_s: 907.9
  success_rate: 0.94
  cost_ratio: 1.3577360855241747
  length: 135.14893617021278
  elbows: 6.127659574468085
  install: 2.438188326394274
  route_ms_median: 6.692630500765517
  observe_ms_median: 0.9512779906799551
- phase: dagger6
  timesteps: 0
  wall_s: 1187.4
  success_rate: 0.92
  cost_ratio: 1.2997094964968168
  length: 131.15217391304347
  elbows: 6.521739130434782
  install: 2.043244468631119
  route_ms_median: 9.991876500862418
  observe_ms_median: 1.6279545234283432
- phase: ppo
  timesteps: 25000
  wall_s: 1237.4
  success_rate: 0.94
  cost_ratio: 1.251124307423035
  length: 131.0212765957447
  elbows: 6.297872340425532
  install: 1.9702463459812134
  route_ms_median: 14.557950500602601
  observe_ms_median: 1.607469985174248
- phase: ppo
  timesteps: 50000
  wall_s: 1269.5
  success_rate: 0.96
  cost_ratio: 1.39682462792596
  length: 129.66666666666666
  elbows: 6.3125
  install: 2.9358660573603292
  route_ms_median: 9.791404499992495
  observe_ms_median: 1.3171664722904097
- phase: ppo
  timesteps: 75000
  wall_s: 1292.0
  success_rate: 0.96
  cost_ratio: 1.4757720328158206
  length: 133.91666666666666
  elbows: 6.041666666666667
  install: 3.3022694452860715
  route_ms_median: 7.27672200082452
  observe_ms_median: 1.1608340064412914
- phase: ppo
  timesteps: 100000
  wall_s: 1327.7
  success_rate: 0.98
  cost_ratio: 1.5705828838297287
  length: 132.30612244897958
  elbows: 5.3061224489795915
  install: 4.196537913469292
  route_ms_median: 13.038086999586085
  observe_ms_median: 1.520816014817683
- phase: ppo
  timesteps: 125000
  wall_s: 1367.8
  success_rate: 0.98
  cost_ratio: 1.6169745531078055
  length: 136.91836734693877
  elbows: 6.183673469387755
  install: 3.9697377773014813
  route_ms_median: 14.952282002923312
  observe_ms_median: 2.0174819983367343
- phase: ppo
  timesteps: 150000
  wall_s: 1402.3
  success_rate: 0.98
  cost_ratio: 1.5923666533671441
  length: 130.79591836734693
  elbows: 5.63265306122449
  install: 4.2433461229909195
  route_ms_median: 9.279846501158318
  observe_ms_median: 1.708846481051296
- phase: final
  timesteps: 151552
  wall_s: 1404.7
  success_rate: 0.98
  cost_ratio: 1.5785117212599535
  length: 132.14285714285714
  elbows: 5.836734693877551
  install: 4.041584496494113
  route_ms_median: 9.293887498643016
  observe_ms_median: 1.6431849944638088
observation_size: 112
actions: 6
