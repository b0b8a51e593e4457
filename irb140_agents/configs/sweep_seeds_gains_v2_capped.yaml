description: >-
  The v2 gains agent with Kp capped at its tuned value (ppo_gains_v2_capped.yaml: the base
  re-centred at 0.85x Kp and 2x Kd, gains over 1/2x-1/0.85x, the 1 mm path scale) over 5
  training seeds, its full 4 M-step budget and periodic evaluation (24 fixed unseen robots
  every 400 000 steps). One trial takes about 22 min on one core of a 2-core machine, so 2
  run side by side there; on a cluster, trials run side by side across nodes.
train_config: ppo_gains_v2_capped.yaml
seeds: 5
metric: score_mm_mean
resources: {cpu: 1}
max_failures: 2
