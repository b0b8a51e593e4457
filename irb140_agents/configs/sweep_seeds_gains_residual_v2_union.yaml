description: >-
  The v2 gains+residual recipe with wider domain randomisation (ppo_gains_residual_v2_union.yaml: the
  union box of the training presets' ranges instead of their mixture) over 2 training seeds, to compare
  with the shipped recipe's 5 on validation robots (scripts/compare_robustness.py). One trial takes
  about 25 min on one core of a 2-core machine, so the 2 run side by side there.
train_config: ppo_gains_residual_v2_union.yaml
seeds: 2
metric: score_mm_mean
resources: {cpu: 1}
max_failures: 2
