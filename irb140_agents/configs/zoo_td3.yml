# rl-zoo3 hyperparameters, TD3, for the IRB 140 circle-tracking envs, in rl-zoo3's own
# per-algorithm format (env id -> hyperparameters):
#   python -m rl_zoo3.train --algo td3 --env IRB140/CircleTracking-v0 \
#       --gym-packages irb140_env --conf-file irb140_agents/configs/zoo_td3.yml
# Starting points (rl-zoo3's MuJoCo settings, 300 k steps), run end to end in the tests but
# not tuned for this env; the envs' default arguments.
IRB140/CircleTracking-v0: &td3
  n_timesteps: !!float 3e5
  policy: 'MlpPolicy'
  normalize: "{'norm_obs': True, 'norm_reward': False, 'clip_obs': 10.0}"
  learning_starts: 10000
  buffer_size: 300000
  batch_size: 256
  learning_rate: !!float 1e-3
  gamma: 0.99
  train_freq: 1
  gradient_steps: 1
  noise_type: 'normal'
  noise_std: 0.1
  policy_kwargs: "dict(net_arch=[256, 256])"
IRB140/CircleTrackingGains-v0:
  <<: *td3
IRB140/CircleTrackingResidual-v0:
  <<: *td3
IRB140/CircleTrackingGainsResidual-v0:
  <<: *td3
IRB140/CircleTracking-v1:
  <<: *td3
IRB140/CircleTrackingGains-v1:
  <<: *td3
IRB140/CircleTrackingResidual-v1:
  <<: *td3
IRB140/CircleTrackingGainsResidual-v1:
  <<: *td3
IRB140/CircleTracking-v2:
  <<: *td3
IRB140/CircleTrackingGains-v2:
  <<: *td3
IRB140/CircleTrackingResidual-v2:
  <<: *td3
IRB140/CircleTrackingGainsResidual-v2:
  <<: *td3
