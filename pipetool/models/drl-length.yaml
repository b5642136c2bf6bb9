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
selected_at_timesteps: 0
selected_at_wall_s: 161.2
wall_time_s: 296.9
ppo_steps_per_s: 3009.4
time_to_95_success_s: 53.8
machine:
  platform: Linux-6.18.44-fc-v1607-x86_64-with-glibc2.36
  python: 3.11.7
  cpus: 2
  torch: 2.13.0+cpu
  torch_threads: 1
final_eval:
  phase: dagger5
  timesteps: 0
  wall_s: 161.2
  success_rate: 1.0
  cost_ratio: 1.0002836879432624
  length: 85.48
  elbows: 2.98
  install: 10.228943402332733
  route_ms_median: 3.3412794991818373
  observe_ms_median: 0.6518555028378614
last_eval:
  phase: final
  timesteps: 301056
  wall_s: 296.9
  success_rate: 1.0
  cost_ratio: 1.0019239380235747
  length: 85.6
  elbows: 3.3
  install: 9.760457910133628
  route_ms_median: 1.9682884994836058
  observe_ms_median: 0.39415800347342156
checkpoint: drl-length.ckpt.zip
log: drl-length.log.csv
evaluations:
- phase: bc
  timesteps: 0
  wall_s: 29.3
  success_rate: 0.9
  cost_ratio: 1.0013333333333334
  length: 81.2
  elbows: 2.888888888888889
  install: 10.063005936159051
  route_ms_median: 1.9471060004434548
  observe_ms_median: 0.39963950166566065
- phase: dagger1
  timesteps: 0
  wall_s: 53.8
  success_rate: 1.0
  cost_ratio: 1.0240274696396883
  length: 88.68
  elbows: 3.42
  install: 10.000763823001002
  route_ms_median: 2.478437000718259
  observe_ms_median: 0.49780149856815115
- phase: dagger2
  timesteps: 0
  wall_s: 79.3
  success_rate: 1.0
  cost_ratio: 1.0006473243068987
  length: 85.52
  elbows: 3.02
  install: 10.226844010718361
  route_ms_median: 2.065311499791278
  observe_ms_median: 0.45953899825690314
- phase: dagger3
  timesteps: 0
  wall_s: 104.5
  success_rate: 1.0
  cost_ratio: 1.001327772196649
  length: 85.6
  elbows: 3.1
  install: 10.191420593243514
  route_ms_median: 1.9627005003712839
  observe_ms_median: 0.4201084921078291
- phase: dagger4
  timesteps: 0
  wall_s: 133.3
  success_rate: 1.0
  cost_ratio: 1.001327772196649
  length: 85.6
  elbows: 3.1
  install: 10.191420593243514
  route_ms_median: 1.8261214991071029
  observe_ms_median: 0.38764149576309137
- phase: dagger5
  timesteps: 0
  wall_s: 161.2
  success_rate: 1.0
  cost_ratio: 1.0002836879432624
  length: 85.48
  elbows: 2.98
  install: 10.228943402332733
  route_ms_median: 3.3412794991818373
  observe_ms_median: 0.6518555028378614
- phase: dagger6
  timesteps: 0
  wall_s: 194.8
  success_rate: 1.0
  cost_ratio: 1.0006473243068987
  length: 85.52
  elbows: 3.02
  install: 10.270917053107791
  route_ms_median: 2.193021499806491
  observe_ms_median: 0.46652250057377387
- phase: ppo
  timesteps: 25000
  wall_s: 206.4
  success_rate: 1.0
  cost_ratio: 1.0002836879432624
  length: 85.48
  elbows: 3.14
  install: 10.187001361275676
  route_ms_median: 1.920716000313405
  observe_ms_median: 0.39820149959268747
- phase: ppo
  timesteps: 50000
  wall_s: 214.0
  success_rate: 1.0
  cost_ratio: 1.0002836879432624
  length: 85.48
  elbows: 3.04
  install: 10.262144047689628
  route_ms_median: 2.0066130000486737
  observe_ms_median: 0.40047450238489546
- phase: ppo
  timesteps: 75000
  wall_s: 222.7
  success_rate: 1.0
  cost_ratio: 1.0002836879432624
  length: 85.48
  elbows: 3.12
  install: 10.214268194713107
  route_ms_median: 2.3013620002529933
  observe_ms_median: 0.4394109982968075
- phase: ppo
  timesteps: 100000
  wall_s: 231.9
  success_rate: 1.0
  cost_ratio: 1.0015776695522047
  length: 85.6
  elbows: 3.24
  install: 10.00281143709699
  route_ms_median: 2.5290334997407626
  observe_ms_median: 0.534436005182215
- phase: ppo
  timesteps: 125000
  wall_s: 240.0
  success_rate: 1.0
  cost_ratio: 1.0012627089222834
  length: 85.56
  elbows: 3.18
  install: 10.07588168651603
  route_ms_median: 2.060980499663856
  observe_ms_median: 0.42799950460903347
- phase: ppo
  timesteps: 150000
  wall_s: 247.8
  success_rate: 1.0
  cost_ratio: 1.0009310122501611
  length: 85.56
  elbows: 3.22
  install: 10.08043667863128
  route_ms_median: 1.8683574999158736
  observe_ms_median: 0.36505949628917733
- phase: ppo
  timesteps: 175000
  wall_s: 255.6
  success_rate: 1.0
  cost_ratio: 1.0009310122501611
  length: 85.56
  elbows: 3.22
  install: 10.008056464619552
  route_ms_median: 2.3860100000092643
  observe_ms_median: 0.5105679992993828
- phase: ppo
  timesteps: 200000
  wall_s: 262.9
  success_rate: 1.0
  cost_ratio: 1.0021450454387295
  length: 85.68
  elbows: 3.24
  install: 10.031661931759238
  route_ms_median: 1.8527644997448078
  observe_ms_median: 0.3594429945223965
- phase: ppo
  timesteps: 225000
  wall_s: 270.7
  success_rate: 1.0
  cost_ratio: 1.002349451966473
  length: 85.76
  elbows: 3.28
  install: 9.829566536909631
  route_ms_median: 2.3315015005209716
  observe_ms_median: 0.4332435009928304
- phase: ppo
  timesteps: 250000
  wall_s: 278.9
  success_rate: 1.0
  cost_ratio: 1.002349451966473
  length: 85.76
  elbows: 3.34
  install: 9.610661596565429
  route_ms_median: 2.8401489998941543
  observe_ms_median: 0.6009574963172781
- phase: ppo
  timesteps: 275000
  wall_s: 287.7
  success_rate: 1.0
  cost_ratio: 1.0012147001934235
  length: 85.6
  elbows: 3.38
  install: 9.795598809382339
  route_ms_median: 1.8903844993474195
  observe_ms_median: 0.38828149627079256
- phase: ppo
  timesteps: 300000
  wall_s: 296.2
  success_rate: 1.0
  cost_ratio: 1.0009483282674771
  length: 85.56
  elbows: 3.3
  install: 9.773071921608311
  route_ms_median: 2.853199501259951
  observe_ms_median: 0.5798785023216624
- phase: final
  timesteps: 301056
  wall_s: 296.9
  success_rate: 1.0
  cost_ratio: 1.0019239380235747
  length: 85.6
  elbows: 3.3
  install: 9.760457910133628
  route_ms_median: 1.9682884994836058
  observe_ms_median: 0.39415800347342156
observation_size: 104
actions: 6
