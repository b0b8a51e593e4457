description: 'PPO gain-scheduling agent on IRB140/CircleTracking-v2 over spong-adaptive with its v2
  tuning on `industrial` re-centred at 0.85x its Kp and 2x its Kd, both gains scaled over
  1/2x-1/0.85x, so that Kp spans 0.425x-1x of its tuned value (never above it) and Kd 1x-2.35x,
  with the 1 mm path scale; otherwise ppo_gains_v2_kd.yaml (8 history frames, 64 batched robots,
  4 M steps, learning rate decaying linearly to 0, log_std_init -1.0, the 2:1:1 mixture of paper,
  wide and industrial). Why: on the validation robots of every training preset a uniform Kp above
  the tuned value scores worse than the tuned value at every Kd (1.2x: 2.3-5.1 mm on `paper`,
  11-22 mm on `industrial`; scripts/gain_headroom.py), so the schedule gets no room past that edge,
  and (0.85x, 2x) is the best pair of the grid whose Kp leaves room both ways on the 2:1:1 mixture
  (0.97 of the best baselines, against 0.93 for (1x, 1.5x) and (1x, 2x), which leave none above).'
algorithm: PPO
env_id: IRB140/CircleTracking-v2
env_kwargs:
  action_mode: gains
  base_controller: spong-adaptive
  kp:
  - 6457.496664929493
  - 8161.336966185402
  - 1555.8880502232284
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
  - 0.5
  - 1.1764705882352942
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
