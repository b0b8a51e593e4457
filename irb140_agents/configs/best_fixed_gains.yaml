# best-fixed-gains: constant orbital PD+ gain exponents a (multiplier gain_range**a)
# minimising the mean RMS path error on the training robots (reset seeds listed).
# Regenerate: python -m irb140_agents.baselines.analytic --search --robots 8 --levels 9 --rounds 2
action:
- 1.0
- 1.0
- -1.0
- 0.0
- 1.0
- 1.0
kp_multiplier:
- 4.0
- 4.0
- 0.25
kd_multiplier:
- 1.0
- 4.0
- 4.0
path_error_rms_mm_mean: 2.3339
orbital_path_error_rms_mm_mean: 12.0085
search:
  training_seeds:
  - 0
  - 1
  - 2
  - 3
  - 4
  - 5
  - 6
  - 7
  levels: 9
  refine_rounds: 2
  evaluated_points: 153
  wall_time_s: 314.6
env_kwargs: {}
randomization: paper
