description: >-
  The v2 gains agent with the 1 mm path scale and the smaller exploration noise
  (ppo_gains_v2_1mm.yaml) over 5 training seeds, its full 4 M-step budget and periodic
  evaluation (24 fixed unseen robots every 400 000 steps). One trial takes about 20-25
  min on one core of a 2-core machine, so 2 run side by side there; on a cluster, trials
  run side by side across nodes.
train_config: ppo_gains_v2_1mm.yaml
seeds: 5
metric: score_mm_mean
resources: {cpu: 1}
max_failures: 2
