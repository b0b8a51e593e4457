description: 'PPO gains+residual agent on IRB140/CircleTracking-v1 (the shipped pretrained:gains-residual-v1):
  the recipe of ppo_gains_v1.yaml with residual torques up to 20 % of the limits added: base controller
  computed torque with the gains tuned on `industrial` (configs/baselines_v1.yaml), so the zero action
  is that baseline; a mixture of paper, wide and industrial weighted 2:1:1; the last 8 frames of sync
  error and torque in the observation; path_error_scale_mm 5; 64 batched robots, 4 M steps, learning rate
  decaying linearly to 0. Chosen against the previous recipe on validation robots (reset seeds 20000-20029
  of each preset), never on the evaluation robots (100000-).'
algorithm: PPO
env_id: IRB140/CircleTracking-v1
env_kwargs:
  action_mode: gains+residual
  base_controller: computed-torque
  kp:
  - 731.365484
  - 619.123819
  - 1019.196621
  kd:
  - 7.871164
  - 4.112007
  - 27.181317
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
