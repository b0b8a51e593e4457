# rl-zoo3 hyperparameters, SAC, for the IRB 140 circle-tracking envs, in rl-zoo3's own
# per-algorithm format (env id -> hyperparameters):
#   python -m rl_zoo3.train --algo sac --env IRB140/CircleTracking-v0 \
#       --gym-packages irb140_env --conf-file irb140_agents/configs/zoo_sac.yml
# Starting points (rl-zoo3's MuJoCo settings, 300 k steps), run end to end in the tests but
# not tuned for this env; the envs' default arguments.
IRB140/CircleTracking-v0: &sac
  n_timesteps: !!float 3e5
  policy: 'MlpPolicy'
  normalize: "{'norm_obs': True, 'norm_reward': False, 'clip_obs': 10.0}"
  learning_starts: 10000
  buffer_size: 300000
  batch_size: 256
  learning_rate: !!float 3e-4
  gamma: 0.99
  tau: 0.005
  train_freq: 1
  gradient_steps: 1
  ent_coef: 'auto'
  policy_kwargs: "dict(net_arch=[256, 256], log_std_init=-3)"
IRB140/CircleTrackingGains-v0:
  <<: *sac
IRB140/CircleTrackingResidual-v0:
  <<: *sac
IRB140/CircleTrackingGainsResidual-v0:
  <<: *sac
IRB140/CircleTracking-v1:
  <<: *sac
IRB140/CircleTrackingGains-v1:
  <<: *sac
IRB140/CircleTrackingResidual-v1:
  <<: *sac
IRB140/CircleTrackingGainsResidual-v1:
  <<: *sac
IRB140/CircleTracking-v2:
  <<: *sac
IRB140/CircleTrackingGains-v2:
  <<: *sac
IRB140/CircleTrackingResidual-v2:
  <<: *sac
IRB140/CircleTrackingGainsResidual-v2:
  <<: *sac
