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
selected_at_wall_s: 133.4
wall_time_s: 214.5
ppo_steps_per_s: 3791.7
time_to_95_success_s: 76.1
machine:
  platform: Linux-6.18.44-fc-v1607-x86_64-with-glibc2.36
  python: 3.11.7
  cpus: 2
  torch: 2.13.0+cpu
  torch_threads: 1
final_eval:
  phase: dagger3
  timesteps: 0
  wall_s: 133.4
  success_rate: 1.0
  cost_ratio: 1.042664241495936
  length: 94.44
  elbows: 7.48
  install: 0.5559600772117531
  route_ms_median: 1.9363279998287908
  observe_ms_median: 0.4140504970564507
last_eval:
  phase: final
  timesteps: 301056
  wall_s: 214.5
  success_rate: 1.0
  cost_ratio: 1.0917981310011506
  length: 98.08
  elbows: 7.86
  install: 0.5909529428105732
  route_ms_median: 1.994180499423237
  observe_ms_median: 0.3768265014514327
checkpoint: drl-length+elbow+install.ckpt.zip
log: drl-length+elbow+install.log.csv
evaluations:
- phase: bc
  timesteps: 0
  wall_s: 48.6
  success_rate: 0.88
  cost_ratio: 1.9365500295853117
  length: 138.0
  elbows: 7.409090909090909
  install: 3.0939834206347814
  route_ms_median: 4.603815000336908
  observe_ms_median: 0.9279944961235742
- phase: dagger1
  timesteps: 0
  wall_s: 76.1
  success_rate: 1.0
  cost_ratio: 1.1651843027500117
  length: 97.92
  elbows: 7.64
  install: 1.144290175144341
  route_ms_median: 1.9918134994441061
  observe_ms_median: 0.43272899984003743
- phase: dagger2
  timesteps: 0
  wall_s: 104.6
  success_rate: 1.0
  cost_ratio: 1.0584315992128588
  length: 95.8
  elbows: 7.82
  install: 0.5021447148887642
  route_ms_median: 2.1569729997281684
  observe_ms_median: 0.5040145060775103
- phase: dagger3
  timesteps: 0
  wall_s: 133.4
  success_rate: 1.0
  cost_ratio: 1.042664241495936
  length: 94.44
  elbows: 7.48
  install: 0.5559600772117531
  route_ms_median: 1.9363279998287908
  observe_ms_median: 0.4140504970564507
- phase: ppo
  timesteps: 25000
  wall_s: 141.5
  success_rate: 1.0
  cost_ratio: 1.0710564048094466
  length: 96.52
  elbows: 8.02
  install: 0.5179083715459929
  route_ms_median: 1.9735960004254594
  observe_ms_median: 0.36950999310647603
- phase: ppo
  timesteps: 50000
  wall_s: 147.6
  success_rate: 1.0
  cost_ratio: 1.1560426470801395
  length: 97.24
  elbows: 8.32
  install: 0.8394296458405881
  route_ms_median: 1.8443680000927998
  observe_ms_median: 0.3675705083878711
- phase: ppo
  timesteps: 75000
  wall_s: 153.9
  success_rate: 1.0
  cost_ratio: 1.0862684358408377
  length: 94.68
  elbows: 7.1
  install: 0.9543515909983387
  route_ms_median: 1.9064405005337903
  observe_ms_median: 0.4068675061716931
- phase: ppo
  timesteps: 100000
  wall_s: 160.5
  success_rate: 1.0
  cost_ratio: 1.0728270653418948
  length: 94.32
  elbows: 7.1
  install: 0.8658611536861671
  route_ms_median: 1.9683509999595117
  observe_ms_median: 0.3689565055537969
- phase: ppo
  timesteps: 125000
  wall_s: 167.1
  success_rate: 1.0
  cost_ratio: 1.058276136309975
  length: 94.8
  elbows: 7.3
  install: 0.6915985835615281
  route_ms_median: 1.9522410002537072
  observe_ms_median: 0.3454340039752424
- phase: ppo
  timesteps: 150000
  wall_s: 173.3
  success_rate: 1.0
  cost_ratio: 1.0786933717355485
  length: 95.4
  elbows: 7.62
  install: 0.6616953116634755
  route_ms_median: 2.049214499493246
  observe_ms_median: 0.3669399975478882
- phase: ppo
  timesteps: 175000
  wall_s: 179.9
  success_rate: 1.0
  cost_ratio: 1.07524865006461
  length: 96.4
  elbows: 7.64
  install: 0.624783682889234
  route_ms_median: 2.004015999773401
  observe_ms_median: 0.39680600093561225
- phase: ppo
  timesteps: 200000
  wall_s: 186.6
  success_rate: 1.0
  cost_ratio: 1.1090258510644282
  length: 95.52
  elbows: 7.58
  install: 0.8568403955185958
  route_ms_median: 2.0222040002408903
  observe_ms_median: 0.423241499447613
- phase: ppo
  timesteps: 225000
  wall_s: 193.3
  success_rate: 1.0
  cost_ratio: 1.1311956839886232
  length: 96.76
  elbows: 7.86
  install: 0.8615713619620503
  route_ms_median: 2.1996200002831756
  observe_ms_median: 0.4836719936065492
- phase: ppo
  timesteps: 250000
  wall_s: 200.3
  success_rate: 1.0
  cost_ratio: 1.102133725709985
  length: 97.28
  elbows: 8.08
  install: 0.6368205204485028
  route_ms_median: 2.0456844995351275
  observe_ms_median: 0.44896550116391154
- phase: ppo
  timesteps: 275000
  wall_s: 207.2
  success_rate: 1.0
  cost_ratio: 1.1235305570948444
  length: 95.04
  elbows: 7.48
  install: 1.1103331435057564
  route_ms_median: 2.253634999760834
  observe_ms_median: 0.47572400399076287
- phase: ppo
  timesteps: 300000
  wall_s: 213.9
  success_rate: 1.0
  cost_ratio: 1.1112943233931418
  length: 97.6
  elbows: 7.86
  install: 0.7723679181627686
  route_ms_median: 2.036282499830122
  observe_ms_median: 0.3905400035364437
- phase: final
  timesteps: 301056
  wall_s: 214.5
  success_rate: 1.0
  cost_ratio: 1.0917981310011506
  length: 98.08
  elbows: 7.86
  install: 0.5909529428105732
  route_ms_median: 1.994180499423237
  observe_ms_median: 0.3768265014514327
observation_size: 104
actions: 6
