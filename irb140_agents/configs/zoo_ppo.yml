# rl-zoo3 hyperparameters, PPO, for the IRB 140 circle-tracking envs, in rl-zoo3's own
# per-algorithm format (env id -> hyperparameters), e.g.
#   python -m rl_zoo3.train --algo ppo --env IRB140/CircleTrackingGainsResidual-v1 \
#       --gym-packages irb140_env --conf-file irb140_agents/configs/zoo_ppo.yml
#   python -m rl_zoo3.enjoy --algo ppo --env IRB140/CircleTrackingGainsResidual-v1 \
#       --gym-packages irb140_env -f logs --no-render -n 639
# (`python -m irb140_agents.training.zoo train --algo ppo ...` passes this file itself.)
# v0: the settings of the shipped v0 agents (configs/ppo_gains_n8.yaml, ppo_residual.yaml).
# v1: the settings and the env of the shipped v1 agents: Gains-v1 (and the plain v1 id, whose
# action mode is gains) configs/ppo_gains_v1.yaml, Residual-v1 ppo_residual_v1.yaml,
# GainsResidual-v1 ppo_gains_residual_v1.yaml (tests/test_zoo.py checks them equal). Their env
# (base controller and its tuned gains, preset mixture, history, reward scale) is `env_kwargs`.
# --env-kwargs on rl-zoo3's command line replaces these env_kwargs as a whole. rl-zoo3 2.9.2
# builds its evaluation env without the file's env_kwargs (only --env-kwargs reach it): for
# periodic evaluation repeat them with --eval-env-kwargs (python -m irb140_agents.training.zoo train does),
# or pass --eval-freq -1.
# rl-zoo3 steps the robots in its DummyVecEnv (--vec-env subproc: SubprocVecEnv); the shipped
# agents were trained on the batched env (irb140_agents.training.vec_env), which steps the same robots.
IRB140/CircleTracking-v0: &ppo
  n_envs: 8
  n_timesteps: !!float 1.2e6
  policy: 'MlpPolicy'
  normalize: "{'norm_obs': True, 'norm_reward': True, 'clip_obs': 10.0}"
  n_steps: 256
  batch_size: 256
  n_epochs: 10
  gamma: 0.99
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
  learning_rate: !!float 3e-4
  policy_kwargs: "dict(net_arch=[64, 64], log_std_init=-1.0)"
IRB140/CircleTrackingGains-v0:
  <<: *ppo
IRB140/CircleTrackingResidual-v0:
  <<: *ppo
  policy_kwargs: "dict(net_arch=[64, 64], log_std_init=-1.5)"
IRB140/CircleTrackingGainsResidual-v0:
  <<: *ppo
# v1, gains (ppo_gains_v1.yaml): computed torque with the gains tuned on `industrial`
# (configs/baselines_v1.yaml), robots paper : wide : industrial = 2 : 1 : 1, 8 frames of
# history, gains x1/4 ... x4, reward scale 5 mm; 64 robots, 4 M steps, linear decay to 0.
IRB140/CircleTracking-v1: &ppo_v1
  <<: *ppo
  n_envs: 64
  n_timesteps: !!float 4e6
  n_steps: 64
  batch_size: 1024
  learning_rate: lin_3e-4
  policy_kwargs: "dict(net_arch=[128, 128], log_std_init=-1.0)"
  env_kwargs: &env_v1
    base_controller: computed-torque
    kp: [731.365484, 619.123819, 1019.196621]
    kd: [7.871164, 4.112007, 27.181317]
    randomization:
      mixture: {paper: 2.0, wide: 1.0, industrial: 1.0}
    history_steps: 8
    gain_range: [0.25, 4.0]
    path_error_scale_mm: 5.0
IRB140/CircleTrackingGains-v1:
  <<: *ppo_v1
# v1, residual (ppo_residual_v1.yaml): PID with the gains tuned on `wide`, an equal mixture
# of paper, wide and industrial, 8 frames of history; 16 robots, 1 M steps, 3e-4 constant.
IRB140/CircleTrackingResidual-v1:
  <<: *ppo
  n_envs: 16
  n_timesteps: !!float 1e6
  n_steps: 128
  policy_kwargs: "dict(net_arch=[128, 128], log_std_init=-1.5)"
  env_kwargs:
    base_controller: pid
    kp: [1542.864334, 2244.423538, 2540.949956]
    kd: [1.423049, 67.768787, 1.62965]
    controller_options:
      ki: [227.34763, 842.504705, 93.874154]
    randomization: paper+wide+industrial
    history_steps: 8
# v1, gains + residual (ppo_gains_residual_v1.yaml): the gains recipe with residual torques.
IRB140/CircleTrackingGainsResidual-v1:
  <<: *ppo_v1
  policy_kwargs: "dict(net_arch=[128, 128], log_std_init=-1.5)"
  env_kwargs: *env_v1
# v2: the v1 recipes' settings, and no env_kwargs: v2's defaults are the benchmark's
# configuration (base controller spong-adaptive at its tuned values, the 2:1:1 mixture, 8
# history frames, 5 mm, gains 1/4x-4x; CircleTrackingEnvV2's docstring). No v2 agent ships yet.
IRB140/CircleTracking-v2: &ppo_v2
  <<: *ppo
  n_envs: 64
  n_timesteps: !!float 4e6
  n_steps: 64
  batch_size: 1024
  learning_rate: lin_3e-4
  policy_kwargs: "dict(net_arch=[128, 128], log_std_init=-1.0)"
IRB140/CircleTrackingGains-v2:
  <<: *ppo_v2
IRB140/CircleTrackingResidual-v2:
  <<: *ppo
  n_envs: 16
  n_timesteps: !!float 1e6
  n_steps: 128
  policy_kwargs: "dict(net_arch=[128, 128], log_std_init=-1.5)"
IRB140/CircleTrackingGainsResidual-v2:
  <<: *ppo_v2
  policy_kwargs: "dict(net_arch=[128, 128], log_std_init=-1.5)"
