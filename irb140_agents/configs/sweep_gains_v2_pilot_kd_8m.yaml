description: >-
  A pilot for the v2 gain scheduler's kd recipe (ppo_gains_v2_kd.yaml) trained twice as
  long, 8 M steps instead of 4 M (the learning rate still decays linearly to 0 over the
  run). Why: the kd agents' periodic evaluations were still falling at 4 M steps, and
  their seeds spread widely on `industrial` (0.73-1.11 of the best baseline on the
  evaluation robots), a sign of training that has not settled. 2 training seeds, compared
  on validation robots (reset seeds 20000-20029 of each training preset) with the kd
  pilot (configs/sweep_gains_v2_pilot_kd.yaml), whose seeds 0 and 100 it shares.
train_config: ppo_gains_v2_kd.yaml
timesteps: 8000000
seeds: 2
metric: score_mm_mean
resources: {cpu: 1}
max_failures: 2
