description: 'PPO gains+residual agent on IRB140/CircleTracking-v2, wider domain randomisation: the recipe
  of ppo_gains_residual_v2.yaml (same base, spong-adaptive with its v2 tuning on `industrial`; 8 history
  frames, 5 mm path scale, gains 1/4x-4x, residual torques up to 20 % of the limits, 64 batched robots,
  4 M steps) with its training robots drawn from the union box of the training presets'' ranges (every
  quantity over the widest range any of paper, wide and industrial gives it, drawn together, so the box''s
  corners combine what no preset combines), instead of their 2:1:1 mixture. Held-out stays unseen: its
  gear stiffness (x0.5-0.7), friction (x1.5-2.0) and payload COM (z 0.10-0.15 m, x and y beyond 0.03 m)
  lie outside the box.'
algorithm: PPO
env_id: IRB140/CircleTracking-v2
env_kwargs:
  action_mode: gains+residual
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
    link_mass_scale: [0.8, 1.2]
    link_com_scale: [0.8, 1.2]
    payload_kg: [0.0, 6.0]
    payload_com_m: [[-0.03, 0.03], [-0.03, 0.03], [0.0, 0.1]]
    gear_stiffness_scale: [0.7, 1.3]
    coulomb_scale: [0.5, 1.5]
    viscous_scale: [0.5, 1.5]
    armature_scale: [0.8, 1.2]
    encoder_noise_rad: [0.0, 2.0e-05]
    delay_steps: [1, 2]
    velocity_filter_hz: 100.0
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
