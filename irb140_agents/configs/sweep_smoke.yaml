description: >-
  Smoke sweep (CI): the gain scheduler's PPO at two learning rates x 2 training seeds,
  3 072 env steps each on one-lap episodes, in-process envs and small networks so that
  the 4 trials finish in under 2 minutes on 2 cores.
train_config: ppo_gains.yaml
overrides:
  n_envs: 2
  vec_env: dummy
  env_kwargs.laps: 1
  policy_kwargs.net_arch: [16, 16]
  hyperparameters.n_steps: 256
  hyperparameters.batch_size: 128
  hyperparameters.n_epochs: 4
  eval: {episodes: 2, seed: 10000, freq: 1536}
timesteps: 3072               # 6 PPO rollouts of 2 x 256 steps
seeds: 2
grid:
  hyperparameters.learning_rate: [0.0003, 0.001]
metric: score_mm_mean
resources: {cpu: 1}
max_failures: 1
