description: 'PPO gain-scheduling agent on IRB140/CircleTracking-v2 over spong-adaptive with its v2
  tuning on `industrial` and twice that tuning''s Kd, both gains scaled over 1/4x-1.25x (Kp up to 1.25x
  of its tuned value, Kd from 1/2x to 2.5x of it), with the 1 mm path scale; otherwise ppo_gains_v2.yaml
  (8 history frames, 64 batched robots, 4 M steps, learning rate decaying linearly to 0, log_std_init
  -1.0, the 2:1:1 mixture of paper, wide and industrial). Why: the tuned base''s Kp sits at its
  stability edge (a uniform 1.5x Kp scores 69-87 mm on `industrial` validation robots) while 1.5x-2.5x
  its Kd helps on every training preset (scripts/gain_headroom.py); chosen on validation robots
  (configs/sweep_gains_v2_pilot_kd.yaml).'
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
  - 4.652094663637922
  - 2.015904374207301
  - 12.432568594834744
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
  - 1.25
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
