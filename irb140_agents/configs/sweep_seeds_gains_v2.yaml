description: >-
  The v2 gains agent (ppo_gains_v2.yaml: PPO gains over spong-adaptive tuned on
  industrial, the 2:1:1 training mixture) over 5 training seeds, its full 4 M-step budget
  and periodic evaluation (24 fixed unseen robots every 400 000 steps). One trial takes
  about 25 min on one core of a 2-core machine, so 2 run side by side there; on a cluster,
  trials run side by side across nodes.
train_config: ppo_gains_v2.yaml
seeds: 5
metric: score_mm_mean
resources: {cpu: 1}
max_failures: 2
