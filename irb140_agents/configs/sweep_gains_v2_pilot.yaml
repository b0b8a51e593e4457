description: >-
  A pilot for the v2 gain scheduler (ppo_gains_v2.yaml, which misses the bar: it beats its
  base on `paper` and `wide` but loses to it on `industrial` and `held-out`): the 1 mm path
  scale that lifted the residual on every preset, with the gains over 1/4x-4x as shipped
  or over 1/2x-2x (a bound on how far a schedule can take the heavy robots from the
  tuned base), 2 training seeds each, 4 M steps. Compared on validation robots (reset
  seeds 20000-20029 of each training preset) to choose the recipe a 5-seed sweep trains.
train_config: ppo_gains_v2.yaml
overrides:
  env_kwargs.path_error_scale_mm: 1.0
seeds: 2
grid:
  env_kwargs.gain_range: [[0.25, 4.0], [0.5, 2.0]]
metric: score_mm_mean
resources: {cpu: 1}
max_failures: 2
