description: >-
  A pilot for the v2 gain scheduler's kd recipe (ppo_gains_v2_kd.yaml) with 16 history
  frames instead of 8 (64 ms of sync error and torque instead of 32 ms). Why: its agents
  miss `held-out` largely by the score's chatter charge (torques that change by more than
  a quarter of their limit a period) on robots softer and slower than any they trained
  on, and a longer history lets a policy see an oscillation build up and the robot's
  stiffness and delay. 2 training
  seeds, 4 M steps, compared on validation robots (reset seeds 20000-20029 of each
  training preset) with the kd pilot (configs/sweep_gains_v2_pilot_kd.yaml), whose seeds
  0 and 100 it shares.
train_config: ppo_gains_v2_kd.yaml
overrides:
  env_kwargs.history_steps: 16
seeds: 2
metric: score_mm_mean
resources: {cpu: 1}
max_failures: 2
