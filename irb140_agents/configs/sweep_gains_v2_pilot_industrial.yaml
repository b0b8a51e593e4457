description: >-
  A second pilot for the v2 gain scheduler (ppo_gains_v2.yaml): sweep_gains_v2_pilot.yaml's
  1 mm path scale and 1/4x-4x gains with the training mixture weighted 1:1:2 towards
  `industrial` (instead of 2:1:1 towards `paper`), where the first pilot's runs lost to
  their base; 2 training seeds, 4 M steps. Compared on validation robots (reset seeds
  20000-20029 of each training preset) with the first pilot.
train_config: ppo_gains_v2.yaml
overrides:
  env_kwargs.path_error_scale_mm: 1.0
  env_kwargs.randomization: {mixture: {paper: 1.0, wide: 1.0, industrial: 2.0}}
seeds: 2
metric: score_mm_mean
resources: {cpu: 1}
max_failures: 2
