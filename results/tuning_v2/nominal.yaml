# Tuned analytic baselines of IRB140/CircleTracking-v2 (agents/tuning.py): per preset
# and baseline, the values minimising the benchmark's score (irb140_env.envs.score)
# on the training robots, at the budget each entry's `search` records.
# Regenerate: python scripts/tune_baselines.py (docs/bar.md).
format: 1
env_id: IRB140/CircleTracking-v2
presets:
  nominal:
    spong:
      baseline: spong
      preset: nominal
      env_id: IRB140/CircleTracking-v2
      base_controller: spong
      env_kwargs:
        action_mode: gains
        base_controller: spong
        kp:
        - 8429.77338243663
        - 2813.934759492821
        - 317.22263704979247
        kd:
        - 6.299510993870335
        - 1.5278856067850501
        - 3.580795879868555
        speed_scale: 0.9955234199904244
        controller_options:
          ki:
          - 3.5208967280781436
          - 2.843770710413251
          - 3.804006694008476
          smoothing_s: 0.0023534984264821073
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 8429.77338243663
        - 2813.934759492821
        - 317.22263704979247
        kd:
        - 6.299510993870335
        - 1.5278856067850501
        - 3.580795879868555
        ki:
        - 3.5208967280781436
        - 2.843770710413251
        - 3.804006694008476
        smoothing_s: 0.0023534984264821073
        speed_scale: 0.9955234199904244
      effective_gains:
        kp:
        - 8429.773382
        - 2813.934759
        - 317.222637
        kd:
        - 6.299511
        - 1.527886
        - 3.580796
      training:
        objective_mm_mean: 0.245819
        path_error_rms_mm_mean: 0.245819
        path_speed_ratio_mean: 0.995459
        termination_rate: 0.0
        start_objective_mm_mean: 0.495062
        start_path_error_rms_mm_mean: 0.495062
        start_values:
          kp:
          - 1000.0
          - 1000.0
          - 1000.0
          kd:
          - 10.0
          - 10.0
          - 10.0
          ki:
          - 1.0
          - 1.0
          - 1.0
          smoothing_s: 0.003
          speed_scale: 1.0
        seeds:
        - 0
        - 15
        robots: 16
        laps: 3
        init: orbit
        penalty_mm: 100.0
        min_speed_ratio: 0.99
        objective: 'mean over robots of the episode score [mm]: the RMS path error,
          plus 100 mm for every 1 % of speed/plan (progress against the plan''s own
          progress over the same time) below 0.99, capped at 100 mm; a terminated
          episode scores 100 mm (the env''s termination bound path_error_limit_mm);
          plus 10 mm for every 0.01 of RMS torque increment per control period (share
          of tau_max) above 0.25, within the same cap'
      interior:
        required: false
        margin: 0.183768
        margins:
          kp_1: 0.183768
          kp_2: 0.342602
          kp_3: 0.341414
          kd_1: 0.440729
          kd_2: 0.235657
          kd_3: 0.358953
          ki_1: 0.282384
          ki_2: 0.265449
          ki_3: 0.288517
          smoothing_s: 0.285707
          speed_scale: 0.298439
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 150
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the
          start values (speed_scale at its range's centre), sigma = 1/6
        patience: 50
        trials_run: 150
        space:
          kp:
            low: 30.0
            high: 30000.0
            unit: N m/rad
            scale: log
            values: 3
            target: env
          kd:
            low: 0.3
            high: 300.0
            unit: N m s/rad
            scale: log
            values: 3
            target: env
          ki:
            low: 0.1
            high: 30000.0
            unit: N m/(rad s)
            scale: log
            values: 3
            target: option
          smoothing_s:
            low: 0.001
            high: 0.02
            unit: s
            scale: log
            values: 1
            target: option
          speed_scale:
            low: 0.985
            high: 1.0
            unit: '1'
            scale: linear
            values: 1
            target: env
        batched: true
        wall_time_s: 1276.2
        seconds_per_trial: 8.508
        optuna: 5.1.0
        cpu_count: 2
    spong-adaptive:
      baseline: spong-adaptive
      preset: nominal
      env_id: IRB140/CircleTracking-v2
      base_controller: spong-adaptive
      env_kwargs:
        action_mode: gains
        base_controller: spong-adaptive
        kp:
        - 4657.813053854288
        - 1739.2026148639488
        - 201.46095531524497
        kd:
        - 9.303721042157564
        - 5.463755037086527
        - 2.0067112737874395
        speed_scale: 0.9969797975665645
        controller_options:
          ki:
          - 1.7298420706376416
          - 26.65021225804565
          - 3.7099941929625877
          smoothing_s: 0.0033254752556607405
          adaptation_rate: 0.017403673028381816
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 4657.813053854288
        - 1739.2026148639488
        - 201.46095531524497
        kd:
        - 9.303721042157564
        - 5.463755037086527
        - 2.0067112737874395
        ki:
        - 1.7298420706376416
        - 26.65021225804565
        - 3.7099941929625877
        smoothing_s: 0.0033254752556607405
        adaptation_rate: 0.017403673028381816
        speed_scale: 0.9969797975665645
      effective_gains:
        kp:
        - 4657.813054
        - 1739.202615
        - 201.460955
        kd:
        - 9.303721
        - 5.463755
        - 2.006711
      training:
        objective_mm_mean: 0.292058
        path_error_rms_mm_mean: 0.292058
        path_speed_ratio_mean: 0.996951
        termination_rate: 0.0
        start_objective_mm_mean: 0.670163
        start_path_error_rms_mm_mean: 0.670163
        start_values:
          kp:
          - 1000.0
          - 1000.0
          - 1000.0
          kd:
          - 10.0
          - 10.0
          - 10.0
          ki:
          - 1.0
          - 1.0
          - 1.0
          smoothing_s: 0.003
          adaptation_rate: 1.0
          speed_scale: 1.0
        seeds:
        - 0
        - 15
        robots: 16
        laps: 3
        init: orbit
        penalty_mm: 100.0
        min_speed_ratio: 0.99
        objective: 'mean over robots of the episode score [mm]: the RMS path error,
          plus 100 mm for every 1 % of speed/plan (progress against the plan''s own
          progress over the same time) below 0.99, capped at 100 mm; a terminated
          episode scores 100 mm (the env''s termination bound path_error_limit_mm);
          plus 10 mm for every 0.01 of RMS torque increment per control period (share
          of tau_max) above 0.25, within the same cap'
      interior:
        required: false
        margin: 0.069207
        margins:
          kp_1: 0.269646
          kp_2: 0.412257
          kp_3: 0.27569
          kd_1: 0.497178
          kd_2: 0.420123
          kd_3: 0.275121
          ki_1: 0.226032
          ki_2: 0.442879
          ki_3: 0.286532
          smoothing_s: 0.401108
          adaptation_rate: 0.069207
          speed_scale: 0.201347
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 150
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the
          preset's tuned spong values, sigma = 1/6
        patience: 50
        trials_run: 138
        space:
          kp:
            low: 30.0
            high: 30000.0
            unit: N m/rad
            scale: log
            values: 3
            target: env
          kd:
            low: 0.3
            high: 300.0
            unit: N m s/rad
            scale: log
            values: 3
            target: env
          ki:
            low: 0.1
            high: 30000.0
            unit: N m/(rad s)
            scale: log
            values: 3
            target: option
          smoothing_s:
            low: 0.001
            high: 0.02
            unit: s
            scale: log
            values: 1
            target: option
          adaptation_rate:
            low: 0.01
            high: 30.0
            unit: 1/s
            scale: log
            values: 1
            target: option
          speed_scale:
            low: 0.985
            high: 1.0
            unit: '1'
            scale: linear
            values: 1
            target: env
        batched: true
        wall_time_s: 582.9
        seconds_per_trial: 4.224
        optuna: 5.1.0
        cpu_count: 2
    oracle:
      baseline: oracle
      preset: nominal
      env_id: IRB140/CircleTracking-v2
      base_controller: spong
      env_kwargs:
        action_mode: gains
        base_controller: spong
        kp:
        - 8429.77338243663
        - 2813.934759492821
        - 317.22263704979247
        kd:
        - 6.299510993870335
        - 1.5278856067850501
        - 3.580795879868555
        speed_scale: 0.9955234199904244
        controller_options:
          oracle: true
          ki:
          - 3.5208967280781436
          - 2.843770710413251
          - 3.804006694008476
          smoothing_s: 0.0023534984264821073
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 8429.77338243663
        - 2813.934759492821
        - 317.22263704979247
        kd:
        - 6.299510993870335
        - 1.5278856067850501
        - 3.580795879868555
        ki:
        - 3.5208967280781436
        - 2.843770710413251
        - 3.804006694008476
        smoothing_s: 0.0023534984264821073
        speed_scale: 0.9955234199904244
      effective_gains:
        kp:
        - 8429.773382
        - 2813.934759
        - 317.222637
        kd:
        - 6.299511
        - 1.527886
        - 3.580796
      training:
        objective_mm_mean: 0.245819
        path_error_rms_mm_mean: 0.245819
        path_speed_ratio_mean: 0.995459
        termination_rate: 0.0
        start_objective_mm_mean: 0.495062
        start_path_error_rms_mm_mean: 0.495062
        start_values:
          kp:
          - 1000.0
          - 1000.0
          - 1000.0
          kd:
          - 10.0
          - 10.0
          - 10.0
          ki:
          - 1.0
          - 1.0
          - 1.0
          smoothing_s: 0.003
          speed_scale: 1.0
        seeds:
        - 0
        - 15
        robots: 16
        laps: 3
        init: orbit
        penalty_mm: 100.0
        min_speed_ratio: 0.99
        objective: 'mean over robots of the episode score [mm]: the RMS path error,
          plus 100 mm for every 1 % of speed/plan (progress against the plan''s own
          progress over the same time) below 0.99, capped at 100 mm; a terminated
          episode scores 100 mm (the env''s termination bound path_error_limit_mm);
          plus 10 mm for every 0.01 of RMS torque increment per control period (share
          of tau_max) above 0.25, within the same cap'
      interior:
        required: false
        margin: 0.183768
        margins:
          kp_1: 0.183768
          kp_2: 0.342602
          kp_3: 0.341414
          kd_1: 0.440729
          kd_2: 0.235657
          kd_3: 0.358953
          ki_1: 0.282384
          ki_2: 0.265449
          ki_3: 0.288517
          smoothing_s: 0.285707
          speed_scale: 0.298439
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 150
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the
          start values (speed_scale at its range's centre), sigma = 1/6
        patience: 50
        trials_run: 150
        space:
          kp:
            low: 30.0
            high: 30000.0
            unit: N m/rad
            scale: log
            values: 3
            target: env
          kd:
            low: 0.3
            high: 300.0
            unit: N m s/rad
            scale: log
            values: 3
            target: env
          ki:
            low: 0.1
            high: 30000.0
            unit: N m/(rad s)
            scale: log
            values: 3
            target: option
          smoothing_s:
            low: 0.001
            high: 0.02
            unit: s
            scale: log
            values: 1
            target: option
          speed_scale:
            low: 0.985
            high: 1.0
            unit: '1'
            scale: linear
            values: 1
            target: env
        batched: true
        wall_time_s: 718.4
        seconds_per_trial: 4.79
        optuna: 5.1.0
        cpu_count: 2
    pid:
      baseline: pid
      preset: nominal
      env_id: IRB140/CircleTracking-v2
      base_controller: pid
      env_kwargs:
        action_mode: gains
        base_controller: pid
        kp:
        - 1628.1177435412444
        - 610.3766545813553
        - 47.180475336776645
        kd:
        - 15.07329213947254
        - 29.267841150833036
        - 2.8601833386930857
        speed_scale: 0.9966965444066088
        controller_options:
          ki:
          - 28.728493729478163
          - 98.40793284110174
          - 120.72327374269535
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 1628.1177435412444
        - 610.3766545813553
        - 47.180475336776645
        kd:
        - 15.07329213947254
        - 29.267841150833036
        - 2.8601833386930857
        ki:
        - 28.728493729478163
        - 98.40793284110174
        - 120.72327374269535
        speed_scale: 0.9966965444066088
      effective_gains:
        kp:
        - 1628.117744
        - 610.376655
        - 47.180475
        kd:
        - 15.073292
        - 29.267841
        - 2.860183
      training:
        objective_mm_mean: 1.736883
        path_error_rms_mm_mean: 1.736883
        path_speed_ratio_mean: 0.996583
        termination_rate: 0.0
        start_objective_mm_mean: 20.265
        start_path_error_rms_mm_mean: 20.265
        start_values:
          kp:
          - 250.0
          - 250.0
          - 250.0
          kd:
          - 50.0
          - 50.0
          - 50.0
          ki:
          - 300.0
          - 300.0
          - 300.0
          speed_scale: 1.0
        seeds:
        - 0
        - 15
        robots: 16
        laps: 3
        init: orbit
        penalty_mm: 100.0
        min_speed_ratio: 0.99
        objective: 'mean over robots of the episode score [mm]: the RMS path error,
          plus 100 mm for every 1 % of speed/plan (progress against the plan''s own
          progress over the same time) below 0.99, capped at 100 mm; a terminated
          episode scores 100 mm (the env''s termination bound path_error_limit_mm);
          plus 10 mm for every 0.01 of RMS torque increment per control period (share
          of tau_max) above 0.25, within the same cap'
      interior:
        required: false
        margin: 0.119909
        margins:
          kp_1: 0.485778
          kp_2: 0.415156
          kp_3: 0.156651
          kd_1: 0.309551
          kd_2: 0.385266
          kd_3: 0.119909
          ki_1: 0.409719
          ki_2: 0.498838
          ki_3: 0.486368
          speed_scale: 0.22023
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 150
        start: trial 0 = the start values; CMA-ES from the box centre, sigma = 1/6
        patience: 50
        trials_run: 150
        space:
          kp:
            low: 10.0
            high: 200000.0
            unit: N m/rad
            scale: log
            values: 3
            target: env
          kd:
            low: 1.0
            high: 6400.0
            unit: N m s/rad
            scale: log
            values: 3
            target: env
          ki:
            low: 0.1
            high: 100000.0
            unit: N m/(rad s)
            scale: log
            values: 3
            target: option
          speed_scale:
            low: 0.985
            high: 1.0
            unit: '1'
            scale: linear
            values: 1
            target: env
        batched: true
        wall_time_s: 756.3
        seconds_per_trial: 5.042
        optuna: 5.1.0
        cpu_count: 2
