description: >-
  A third pilot for the v2 gain scheduler (ppo_gains_v2.yaml), from where the gains can
  gain (scripts/gain_headroom.py on the validation robots, results/agents_v2/gain_headroom.json):
  the base's Kp sits at its stability edge (a uniform 1.5x Kp scores 69-87 mm on
  `industrial`) while 1.5x-2.5x its Kd helps on every training preset. So the schedule
  starts from the base with twice its Kd and scales both over 1/4x-1.25x: Kp up to 1.25x
  of the tuned value, Kd from 1/2x to 2.5x of it. With the 1 mm path scale, v1's
  exploration noise (log_std_init -1.0), 2 training seeds, 4 M steps. Compared on
  validation robots (reset seeds 20000-20029 of each training preset) with the earlier
  pilots.
train_config: ppo_gains_v2.yaml
overrides:
  env_kwargs.path_error_scale_mm: 1.0
  env_kwargs.kd: [4.652094663637922, 2.015904374207301, 12.432568594834744]
  env_kwargs.gain_range: [0.25, 1.25]
seeds: 2
metric: score_mm_mean
resources: {cpu: 1}
max_failures: 2
