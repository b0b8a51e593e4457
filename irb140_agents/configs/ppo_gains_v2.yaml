description: 'PPO gain-scheduling agent on IRB140/CircleTracking-v2: the recipe of ppo_gains_residual_v2.yaml
  (same base, spong-adaptive with its v2 tuning on `industrial`, chosen on validation robots; 8 history frames,
  5 mm path scale, gains 1/4x-4x, 64 batched robots, 4 M steps, learning rate decaying linearly to 0, the
  2:1:1 mixture of paper, wide and industrial) with gains only (no residual torque) and v1''s gains
  exploration noise (log_std_init -1.0), so the zero action is that baseline.'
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
  path_error_scale_mm: 5.0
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
  log_std_init: -1.0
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
