description: >-
  The shipped gain scheduler (ppo_gains_n8.yaml, pretrained:gains) retrained over 5 training
  seeds: its full 1.2 M-step budget and periodic evaluation (10 fixed unseen robots every
  100 000 steps). Seed 0 is the shipped agent's own run. One trial takes ~14 min with
  both cores of a 2-core machine; on a cluster, trials run side by side across nodes.
train_config: ppo_gains_n8.yaml
seeds: 5
metric: score_mm_mean
resources: {cpu: 2}
max_failures: 2
