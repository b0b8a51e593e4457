description: >-
  PPO gain scheduler on orbital PD+ trained on "wide" robots (an experiment, not shipped): Kp, Kd
  multipliers 4**a; wide: all links +-20 %, payload 0-6 kg, friction, delay.
algorithm: PPO
env_id: IRB140/CircleTracking-v0
env_kwargs:
  action_mode: gains
  base_controller: orbital
  randomization: wide
n_envs: 8
vec_env: batched
normalize: {norm_obs: true, norm_reward: true, clip_obs: 10.0}
timesteps: 1200000
seed: 0
policy: MlpPolicy
policy_kwargs: {net_arch: [64, 64], log_std_init: -1.0}
hyperparameters:
  learning_rate: 0.0003
  n_steps: 256
  batch_size: 256
  n_epochs: 10
  gamma: 0.99
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
eval: {episodes: 10, seed: 10000, freq: 100000}
checkpoint_freq: 250000
