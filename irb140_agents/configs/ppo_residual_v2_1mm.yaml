description: 'PPO residual agent on IRB140/CircleTracking-v2: ppo_residual_v2.yaml (residual torques
  up to 20 % of the limits over spong-adaptive with its v2 tuning on `industrial`, chosen on validation
  robots; 8 history frames, 64 batched robots, 4 M steps, learning rate decaying linearly to 0, the 2:1:1
  mixture of paper, wide and industrial) with a 1 mm path scale instead of 5 mm: the v2 robots track
  at 1-5 mm, not v1''s 10-20 mm, and at 5 mm the reward, weighted by the mixture, gains half as much from `paper`''s 1.1 to
  0.75 mm as from `wide`''s 4.3 to 1.5 mm (+0.11 against +0.23 a step); at 1 mm as much (+0.21, +0.21), so the residual no longer trades
  `paper` for the larger errors.'
algorithm: PPO
env_id: IRB140/CircleTracking-v2
env_kwargs:
  action_mode: residual
  base_controller: spong-adaptive
  kp:
  - 7597.0548999170505
  - 9601.572901394591
  - 1830.4565296743865
  kd:
  - 2.326047331818961
  - 1.0079521871036505
  - 6.216284297417372
  controller_options:
    ki:
    - 39.44984675244524
    - 0.16498083717406425
    - 18.61504486070746
    smoothing_s: 0.005294286685351687
    adaptation_rate: 1.0
  speed_scale: 0.9970073486722255
  randomization:
    mixture:
      paper: 2.0
      wide: 1.0
      industrial: 1.0
  history_steps: 8
  path_error_scale_mm: 1.0
n_envs: 64
vec_env: batched
normalize:
  norm_obs: true
  norm_reward: true
  clip_obs: 10.0
timesteps: 4000000
seed: 0
policy: MlpPolicy
policy_kwargs:
  net_arch:
  - 128
  - 128
  log_std_init: -1.5
hyperparameters:
  learning_rate: lin_0.0003
  n_steps: 64
  batch_size: 1024
  n_epochs: 10
  gamma: 0.99
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
eval:
  episodes: 24
  seed: 10000
  freq: 400000
  laps: 3
checkpoint_freq: 400000
