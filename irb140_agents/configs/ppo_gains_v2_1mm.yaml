description: 'PPO gain-scheduling agent on IRB140/CircleTracking-v2: ppo_gains_v2.yaml (gains only over
  spong-adaptive with its v2 tuning on `industrial`; 8 history frames, gains 1/4x-4x, 64 batched robots,
  4 M steps, the 2:1:1 mixture of paper, wide and industrial) with the residual''s 1 mm path scale and a
  smaller exploration noise (log_std_init -2.0 instead of -1.0): that base''s Kp sits at its stability
  edge (on `industrial` validation robots a uniform 1.5x Kp already scores 69-87 mm), and at -1.0 one
  standard deviation of the gain action is a 1.67x multiplier, at -2.0 a 1.21x one.'
algorithm: PPO
env_id: IRB140/CircleTracking-v2
env_kwargs:
  action_mode: gains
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
  gain_range:
  - 0.25
  - 4.0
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
  log_std_init: -2.0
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
