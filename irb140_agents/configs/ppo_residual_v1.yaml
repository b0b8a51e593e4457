description: 'PPO residual agent on IRB140/CircleTracking-v1 (the shipped pretrained:residual-v1):
  base controller PID with the gains tuned on `wide` (configs/baselines_v1.yaml), so the zero
  action is that baseline; trained on an equal mixture of the paper, wide and industrial presets;
  the observation carries the last 8 frames of sync error and torque (history_steps) so that
  the policy can tell the robots apart.'
algorithm: PPO
env_id: IRB140/CircleTracking-v1
env_kwargs:
  action_mode: residual
  base_controller: pid
  kp:
  - 1542.864334
  - 2244.423538
  - 2540.949956
  kd:
  - 1.423049
  - 67.768787
  - 1.62965
  controller_options:
    ki:
    - 227.34763
    - 842.504705
    - 93.874154
  randomization: paper+wide+industrial
  history_steps: 8
n_envs: 16
vec_env: batched
normalize:
  norm_obs: true
  norm_reward: true
  clip_obs: 10.0
timesteps: 1000000
seed: 0
policy: MlpPolicy
policy_kwargs:
  net_arch:
  - 128
  - 128
  log_std_init: -1.5
hyperparameters:
  learning_rate: 0.0003
  n_steps: 128
  batch_size: 256
  n_epochs: 10
  gamma: 0.99
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
eval:
  episodes: 12
  seed: 10000
  freq: 100000
  laps: 3
checkpoint_freq: 100000
