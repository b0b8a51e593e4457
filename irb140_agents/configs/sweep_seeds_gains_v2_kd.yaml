description: >-
  The v2 gains agent over twice its base's Kd with both gains over 1/4x-1.25x and the 1 mm
  path scale (ppo_gains_v2_kd.yaml, the recipe of the pilot sweep_gains_v2_pilot_kd.yaml)
  over 5 training seeds, its full 4 M-step budget and periodic evaluation (24 fixed unseen
  robots every 400 000 steps). One trial takes about 22 min on one core of a 2-core
  machine, so 2 run side by side there; on a cluster, trials run side by side across nodes.
train_config: ppo_gains_v2_kd.yaml
seeds: 5
metric: score_mm_mean
resources: {cpu: 1}
max_failures: 2
