# Tuned analytic baselines of IRB140/CircleTracking-v2 (irb140_agents/baselines/tuning.py): per preset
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
    computed-torque:
      baseline: computed-torque
      preset: nominal
      env_id: IRB140/CircleTracking-v2
      base_controller: computed-torque
      env_kwargs:
        action_mode: gains
        base_controller: computed-torque
        kp:
        - 250.0
        - 250.0
        - 250.0
        kd:
        - 50.0
        - 50.0
        - 50.0
        speed_scale: 1.0
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 250.0
        - 250.0
        - 250.0
        kd:
        - 50.0
        - 50.0
        - 50.0
        speed_scale: 1.0
      effective_gains:
        kp:
        - 250.0
        - 250.0
        - 250.0
        kd:
        - 50.0
        - 50.0
        - 50.0
      training:
        objective_mm_mean: 100.0
        path_error_rms_mm_mean: 42.160209
        path_speed_ratio_mean: 0.509446
        termination_rate: 1.0
        start_objective_mm_mean: 100.0
        start_path_error_rms_mm_mean: 42.160209
        start_values:
          kp:
          - 250.0
          - 250.0
          - 250.0
          kd:
          - 50.0
          - 50.0
          - 50.0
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
        margin: 0.0
        margins:
          kp_1: 0.312098
          kp_2: 0.312098
          kp_3: 0.312098
          kd_1: 0.46363
          kd_2: 0.46363
          kd_3: 0.46363
          speed_scale: 0.0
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
            low: 25.0
            high: 40000.0
            unit: 1/s^2
            scale: log
            values: 3
            target: env
          kd:
            low: 2.5
            high: 1600.0
            unit: 1/s
            scale: log
            values: 3
            target: env
          speed_scale:
            low: 0.985
            high: 1.0
            unit: '1'
            scale: linear
            values: 1
            target: env
        batched: true
        wall_time_s: 202.9
        seconds_per_trial: 1.353
        optuna: 5.1.0
        cpu_count: 2
    deflection:
      baseline: deflection
      preset: nominal
      env_id: IRB140/CircleTracking-v2
      base_controller: deflection
      env_kwargs:
        action_mode: gains
        base_controller: deflection
        kp:
        - 3725.619446011268
        - 4745.026513709745
        - 713.8899166057603
        kd:
        - 0.6996042870020909
        - 3.1874315735666863
        - 3.3019844505711946
        speed_scale: 0.9947455162339088
        controller_options:
          ki:
          - 45.45146095201296
          - 95.45000204506592
          - 101.642885974926
          smoothing_s: 0.003387531959530402
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 3725.619446011268
        - 4745.026513709745
        - 713.8899166057603
        kd:
        - 0.6996042870020909
        - 3.1874315735666863
        - 3.3019844505711946
        ki:
        - 45.45146095201296
        - 95.45000204506592
        - 101.642885974926
        smoothing_s: 0.003387531959530402
        speed_scale: 0.9947455162339088
      effective_gains:
        kp:
        - 3725.619446
        - 4745.026514
        - 713.889917
        kd:
        - 0.699604
        - 3.187432
        - 3.301984
      training:
        objective_mm_mean: 0.30426
        path_error_rms_mm_mean: 0.30426
        path_speed_ratio_mean: 0.994673
        termination_rate: 0.0
        start_objective_mm_mean: 0.640564
        start_path_error_rms_mm_mean: 0.640564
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
        margin: 0.122577
        margins:
          kp_1: 0.301974
          kp_2: 0.266961
          kp_3: 0.458837
          kd_1: 0.122577
          kd_2: 0.342107
          kd_3: 0.347218
          ki_1: 0.485209
          ki_2: 0.455959
          ki_3: 0.450975
          smoothing_s: 0.40728
          speed_scale: 0.350299
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 150
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the
          start values (speed_scale at its range's centre), sigma = 1/6
        patience: 50
        trials_run: 125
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
        wall_time_s: 776.6
        seconds_per_trial: 6.213
        optuna: 5.1.0
        cpu_count: 2
    adaptive:
      baseline: adaptive
      preset: nominal
      env_id: IRB140/CircleTracking-v2
      base_controller: adaptive
      env_kwargs:
        action_mode: gains
        base_controller: adaptive
        kp:
        - 1204.426700404318
        - 1897.8710912021702
        - 28.869288791968057
        kd:
        - 33.67334559441143
        - 66.53447534652922
        - 3.4954116677014277
        speed_scale: 0.9921193707748184
        controller_options:
          gamma: 3.0619027811693133e-05
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 1204.426700404318
        - 1897.8710912021702
        - 28.869288791968057
        kd:
        - 33.67334559441143
        - 66.53447534652922
        - 3.4954116677014277
        gamma: 3.0619027811693133e-05
        speed_scale: 0.9921193707748184
      effective_gains:
        kp:
        - 1204.4267
        - 1897.871091
        - 28.869289
        kd:
        - 33.673346
        - 66.534475
        - 3.495412
      training:
        objective_mm_mean: 1.228839
        path_error_rms_mm_mean: 1.228839
        path_speed_ratio_mean: 0.991942
        termination_rate: 0.0
        start_objective_mm_mean: 27.492171
        start_path_error_rms_mm_mean: 27.263706
        start_values:
          kp:
          - 250.0
          - 250.0
          - 250.0
          kd:
          - 50.0
          - 50.0
          - 50.0
          gamma: 0.01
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
        margin: 0.080999
        margins:
          kp_1: 0.483787
          kp_2: 0.470297
          kp_3: 0.107053
          kd_1: 0.401265
          kd_2: 0.47897
          kd_3: 0.142794
          gamma: 0.080999
          speed_scale: 0.474625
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
          gamma:
            low: 1.0e-05
            high: 10.0
            unit: '1'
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
        wall_time_s: 1042.3
        seconds_per_trial: 6.949
        optuna: 5.1.0
        cpu_count: 2
    orbital-spong:
      baseline: orbital-spong
      preset: nominal
      env_id: IRB140/CircleTracking-v2
      base_controller: orbital-spong
      env_kwargs:
        action_mode: gains
        base_controller: orbital-spong
        kp:
        - 1806.5145819591553
        - 1018.9941531653719
        - 329.3413910758572
        kd:
        - 10.034952390420509
        - 68.22611855904634
        - 14.457821563462911
        speed_scale: 0.9925982470000492
        controller_options:
          ki:
          - 0.22196067790737795
          - 6.920034577703738
          - 1.2264215790837172
          smoothing_s: 0.0025884942705101063
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 1806.5145819591553
        - 1018.9941531653719
        - 329.3413910758572
        kd:
        - 10.034952390420509
        - 68.22611855904634
        - 14.457821563462911
        ki:
        - 0.22196067790737795
        - 6.920034577703738
        - 1.2264215790837172
        smoothing_s: 0.0025884942705101063
        speed_scale: 0.9925982470000492
      effective_gains:
        kp:
        - 1806.514582
        - 1018.994153
        - 329.341391
        kd:
        - 10.034952
        - 68.226119
        - 14.457822
      training:
        objective_mm_mean: 1.343017
        path_error_rms_mm_mean: 1.343017
        path_speed_ratio_mean: 0.994626
        termination_rate: 0.0
        start_objective_mm_mean: 59.056294
        start_path_error_rms_mm_mean: 4.995139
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
        margin: 0.063222
        margins:
          kp_1: 0.40676
          kp_2: 0.48965
          kp_3: 0.346842
          kd_1: 0.491869
          kd_2: 0.21439
          kd_3: 0.439006
          ki_1: 0.063222
          ki_2: 0.335963
          ki_3: 0.198761
          smoothing_s: 0.317477
          speed_scale: 0.49345
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 150
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the
          start values (speed_scale at its range's centre), sigma = 1/6
        patience: 50
        trials_run: 55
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
        wall_time_s: 192.6
        seconds_per_trial: 3.502
        optuna: 5.1.0
        cpu_count: 2
    orbital-pid:
      baseline: orbital-pid
      preset: nominal
      env_id: IRB140/CircleTracking-v2
      base_controller: orbital-pid
      env_kwargs:
        action_mode: gains
        base_controller: orbital-pid
        kp:
        - 293.5496185043498
        - 270.3525984490906
        - 76.7500429123768
        kd:
        - 39.835059089036385
        - 21.800289020091952
        - 7.042918350057394
        speed_scale: 0.9952298785665298
        controller_options:
          ki:
          - 2.2211357295300957
          - 3.4497790587291686
          - 58.98841885473977
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 293.5496185043498
        - 270.3525984490906
        - 76.7500429123768
        kd:
        - 39.835059089036385
        - 21.800289020091952
        - 7.042918350057394
        ki:
        - 2.2211357295300957
        - 3.4497790587291686
        - 58.98841885473977
        speed_scale: 0.9952298785665298
      effective_gains:
        kp:
        - 293.549619
        - 270.352598
        - 76.750043
        kd:
        - 39.835059
        - 21.800289
        - 7.042918
      training:
        objective_mm_mean: 1.496204
        path_error_rms_mm_mean: 1.496204
        path_speed_ratio_mean: 0.999784
        termination_rate: 0.0
        start_objective_mm_mean: 98.52344
        start_path_error_rms_mm_mean: 22.036021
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
        margin: 0.205783
        margins:
          kp_1: 0.34124
          kp_2: 0.332927
          kp_3: 0.205783
          kd_1: 0.420439
          kd_2: 0.351655
          kd_3: 0.222731
          ki_1: 0.224429
          ki_2: 0.256299
          ki_3: 0.461794
          speed_scale: 0.318008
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
        wall_time_s: 505.3
        seconds_per_trial: 3.369
        optuna: 5.1.0
        cpu_count: 2
    orbital-computed-torque:
      baseline: orbital-computed-torque
      preset: nominal
      env_id: IRB140/CircleTracking-v2
      base_controller: orbital-computed-torque
      env_kwargs:
        action_mode: gains
        base_controller: orbital-computed-torque
        kp:
        - 250.0
        - 250.0
        - 250.0
        kd:
        - 50.0
        - 50.0
        - 50.0
        speed_scale: 1.0
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 250.0
        - 250.0
        - 250.0
        kd:
        - 50.0
        - 50.0
        - 50.0
        speed_scale: 1.0
      effective_gains:
        kp:
        - 250.0
        - 250.0
        - 250.0
        kd:
        - 50.0
        - 50.0
        - 50.0
      training:
        objective_mm_mean: 100.0
        path_error_rms_mm_mean: 48.447137
        path_speed_ratio_mean: 0.262105
        termination_rate: 0.75
        start_objective_mm_mean: 100.0
        start_path_error_rms_mm_mean: 48.447137
        start_values:
          kp:
          - 250.0
          - 250.0
          - 250.0
          kd:
          - 50.0
          - 50.0
          - 50.0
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
        margin: 0.0
        margins:
          kp_1: 0.312098
          kp_2: 0.312098
          kp_3: 0.312098
          kd_1: 0.46363
          kd_2: 0.46363
          kd_3: 0.46363
          speed_scale: 0.0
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
            low: 25.0
            high: 40000.0
            unit: 1/s^2
            scale: log
            values: 3
            target: env
          kd:
            low: 2.5
            high: 1600.0
            unit: 1/s
            scale: log
            values: 3
            target: env
          speed_scale:
            low: 0.985
            high: 1.0
            unit: '1'
            scale: linear
            values: 1
            target: env
        batched: true
        wall_time_s: 297.2
        seconds_per_trial: 1.981
        optuna: 5.1.0
        cpu_count: 2
    orbital-adaptive:
      baseline: orbital-adaptive
      preset: nominal
      env_id: IRB140/CircleTracking-v2
      base_controller: orbital-adaptive
      env_kwargs:
        action_mode: gains
        base_controller: orbital-adaptive
        kp:
        - 250.0
        - 250.0
        - 250.0
        kd:
        - 50.0
        - 50.0
        - 50.0
        speed_scale: 1.0
        controller_options:
          gamma: 0.01
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 250.0
        - 250.0
        - 250.0
        kd:
        - 50.0
        - 50.0
        - 50.0
        gamma: 0.01
        speed_scale: 1.0
      effective_gains:
        kp:
        - 250.0
        - 250.0
        - 250.0
        kd:
        - 50.0
        - 50.0
        - 50.0
      training:
        objective_mm_mean: 82.185384
        path_error_rms_mm_mean: 25.008458
        path_speed_ratio_mean: 0.982917
        termination_rate: 0.0
        start_objective_mm_mean: 82.185384
        start_path_error_rms_mm_mean: 25.008458
        start_values:
          kp:
          - 250.0
          - 250.0
          - 250.0
          kd:
          - 50.0
          - 50.0
          - 50.0
          gamma: 0.01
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
        margin: 0.0
        margins:
          kp_1: 0.325024
          kp_2: 0.325024
          kp_3: 0.325024
          kd_1: 0.446371
          kd_2: 0.446371
          kd_3: 0.446371
          gamma: 0.5
          speed_scale: 0.0
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 150
        start: trial 0 = the start values; CMA-ES from the box centre, sigma = 1/6
        patience: 50
        trials_run: 51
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
          gamma:
            low: 1.0e-05
            high: 10.0
            unit: '1'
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
        wall_time_s: 240.9
        seconds_per_trial: 4.724
        optuna: 5.1.0
        cpu_count: 2
    best-fixed-gains:
      baseline: best-fixed-gains
      preset: nominal
      env_id: IRB140/CircleTracking-v2
      base_controller: orbital
      env_kwargs:
        action_mode: gains
        base_controller: orbital
        speed_scale: 0.9912725763906525
      action:
      - -0.28761491873062484
      - -0.18124052848993666
      - -0.09216413449804806
      - 0.634225091170971
      - -0.07056658739110178
      - 0.22180430929528439
      values:
        kp_exponent:
        - -0.28761491873062484
        - -0.18124052848993666
        - -0.09216413449804806
        kd_exponent:
        - 0.634225091170971
        - -0.07056658739110178
        - 0.22180430929528439
        speed_scale: 0.9912725763906525
      effective_gains:
        kp:
        - 2026.760202
        - 2960.832693
        - 2754.927082
        kd:
        - 31.635092
        - 23.28888
        - 4.269903
      training:
        objective_mm_mean: 98.904483
        path_error_rms_mm_mean: 4.328908
        path_speed_ratio_mean: 0.969255
        termination_rate: 0.0
        start_objective_mm_mean: 100.0
        start_path_error_rms_mm_mean: 14.941967
        start_values:
          kp_exponent:
          - 0.0
          - 0.0
          - 0.0
          kd_exponent:
          - 0.0
          - 0.0
          - 0.0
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
        required: true
        margin: 0.182887
        margins:
          kp_exponent_1: 0.356193
          kp_exponent_2: 0.40938
          kp_exponent_3: 0.453918
          kd_exponent_1: 0.182887
          kd_exponent_2: 0.464717
          kd_exponent_3: 0.389098
          speed_scale: 0.418172
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 150
        start: trial 0 = the start values; CMA-ES from the box centre, sigma = 1/6
        patience: 50
        trials_run: 54
        space:
          kp_exponent:
            low: -1.0
            high: 1.0
            unit: '1'
            scale: linear
            values: 3
            target: action
          kd_exponent:
            low: -1.0
            high: 1.0
            unit: '1'
            scale: linear
            values: 3
            target: action
          speed_scale:
            low: 0.985
            high: 1.0
            unit: '1'
            scale: linear
            values: 1
            target: env
        batched: true
        wall_time_s: 176.2
        seconds_per_trial: 3.263
        optuna: 5.1.0
        cpu_count: 2
  paper:
    spong:
      baseline: spong
      preset: paper
      env_id: IRB140/CircleTracking-v2
      base_controller: spong
      env_kwargs:
        action_mode: gains
        base_controller: spong
        kp:
        - 6656.083638545182
        - 8964.898914058289
        - 1869.4771013830944
        kd:
        - 25.3159749096134
        - 9.41159623748234
        - 1.001381156356559
        speed_scale: 0.99249885846298
        controller_options:
          ki:
          - 45.49911010304175
          - 3.550299443957446
          - 0.2332464709374544
          smoothing_s: 0.0033652734594891796
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 6656.083638545182
        - 8964.898914058289
        - 1869.4771013830944
        kd:
        - 25.3159749096134
        - 9.41159623748234
        - 1.001381156356559
        ki:
        - 45.49911010304175
        - 3.550299443957446
        - 0.2332464709374544
        smoothing_s: 0.0033652734594891796
        speed_scale: 0.99249885846298
      effective_gains:
        kp:
        - 6656.083639
        - 8964.898914
        - 1869.477101
        kd:
        - 25.315975
        - 9.411596
        - 1.001381
      training:
        objective_mm_mean: 0.995371
        path_error_rms_mm_mean: 0.995371
        path_speed_ratio_mean: 0.992324
        termination_rate: 0.0
        start_objective_mm_mean: 4.365679
        start_path_error_rms_mm_mean: 4.365679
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
        margin: 0.067155
        margins:
          kp_1: 0.217967
          kp_2: 0.174859
          kp_3: 0.4018
          kd_1: 0.357909
          kd_2: 0.498847
          kd_3: 0.174493
          ki_1: 0.485292
          ki_2: 0.283044
          ki_3: 0.067155
          smoothing_s: 0.405079
          speed_scale: 0.499924
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 150
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the
          start values (speed_scale at its range's centre), sigma = 1/6
        patience: 50
        trials_run: 124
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
        wall_time_s: 468.2
        seconds_per_trial: 3.775
        optuna: 5.1.0
        cpu_count: 2
    oracle:
      baseline: oracle
      preset: paper
      env_id: IRB140/CircleTracking-v2
      base_controller: spong
      env_kwargs:
        action_mode: gains
        base_controller: spong
        kp:
        - 1002.3891264188768
        - 778.6650355423812
        - 138.05853730596496
        kd:
        - 2.602505266448472
        - 3.975089718906301
        - 2.7654577115207206
        speed_scale: 0.9955562204965593
        controller_options:
          oracle: true
          ki:
          - 14.783479762987879
          - 65.91817750951967
          - 73.56072016795048
          smoothing_s: 0.004067309246998397
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 1002.3891264188768
        - 778.6650355423812
        - 138.05853730596496
        kd:
        - 2.602505266448472
        - 3.975089718906301
        - 2.7654577115207206
        ki:
        - 14.783479762987879
        - 65.91817750951967
        - 73.56072016795048
        smoothing_s: 0.004067309246998397
        speed_scale: 0.9955562204965593
      effective_gains:
        kp:
        - 1002.389126
        - 778.665036
        - 138.058537
        kd:
        - 2.602505
        - 3.97509
        - 2.765458
      training:
        objective_mm_mean: 0.200595
        path_error_rms_mm_mean: 0.200595
        path_speed_ratio_mean: 0.995505
        termination_rate: 0.0
        start_objective_mm_mean: 0.495211
        start_path_error_rms_mm_mean: 0.495211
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
        margin: 0.220981
        margins:
          kp_1: 0.492028
          kp_2: 0.47141
          kp_3: 0.220981
          kd_1: 0.312757
          kd_2: 0.374075
          kd_3: 0.321549
          ki_1: 0.396153
          ki_2: 0.485313
          ki_3: 0.476614
          smoothing_s: 0.468327
          speed_scale: 0.296252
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
        wall_time_s: 465.0
        seconds_per_trial: 3.1
        optuna: 5.1.0
        cpu_count: 2
    pid:
      baseline: pid
      preset: paper
      env_id: IRB140/CircleTracking-v2
      base_controller: pid
      env_kwargs:
        action_mode: gains
        base_controller: pid
        kp:
        - 1877.1313482240466
        - 3460.1772806805916
        - 2199.3176140547966
        kd:
        - 13.272205736918417
        - 49.989394667258864
        - 8.275705142472821
        speed_scale: 0.9937256195464583
        controller_options:
          ki:
          - 92.33474804581803
          - 717.8682001773465
          - 1592.4848754711368
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 1877.1313482240466
        - 3460.1772806805916
        - 2199.3176140547966
        kd:
        - 13.272205736918417
        - 49.989394667258864
        - 8.275705142472821
        ki:
        - 92.33474804581803
        - 717.8682001773465
        - 1592.4848754711368
        speed_scale: 0.9937256195464583
      effective_gains:
        kp:
        - 1877.131348
        - 3460.177281
        - 2199.317614
        kd:
        - 13.272206
        - 49.989395
        - 8.275705
      training:
        objective_mm_mean: 2.411703
        path_error_rms_mm_mean: 2.411703
        path_speed_ratio_mean: 0.993637
        termination_rate: 0.0
        start_objective_mm_mean: 21.237651
        start_path_error_rms_mm_mean: 21.237651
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
        margin: 0.241135
        margins:
          kp_1: 0.471407
          kp_2: 0.409653
          kp_3: 0.455412
          kd_1: 0.295032
          kd_2: 0.446347
          kd_3: 0.241135
          ki_1: 0.494228
          ki_2: 0.357326
          ki_3: 0.299654
          speed_scale: 0.418292
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 150
        start: trial 0 = the start values; CMA-ES from the box centre, sigma = 1/6
        patience: 50
        trials_run: 97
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
        wall_time_s: 283.7
        seconds_per_trial: 2.925
        optuna: 5.1.0
        cpu_count: 2
    computed-torque:
      baseline: computed-torque
      preset: paper
      env_id: IRB140/CircleTracking-v2
      base_controller: computed-torque
      env_kwargs:
        action_mode: gains
        base_controller: computed-torque
        kp:
        - 250.0
        - 250.0
        - 250.0
        kd:
        - 50.0
        - 50.0
        - 50.0
        speed_scale: 1.0
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 250.0
        - 250.0
        - 250.0
        kd:
        - 50.0
        - 50.0
        - 50.0
        speed_scale: 1.0
      effective_gains:
        kp:
        - 250.0
        - 250.0
        - 250.0
        kd:
        - 50.0
        - 50.0
        - 50.0
      training:
        objective_mm_mean: 100.0
        path_error_rms_mm_mean: 40.821117
        path_speed_ratio_mean: 0.499617
        termination_rate: 1.0
        start_objective_mm_mean: 100.0
        start_path_error_rms_mm_mean: 40.821117
        start_values:
          kp:
          - 250.0
          - 250.0
          - 250.0
          kd:
          - 50.0
          - 50.0
          - 50.0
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
        margin: 0.0
        margins:
          kp_1: 0.312098
          kp_2: 0.312098
          kp_3: 0.312098
          kd_1: 0.46363
          kd_2: 0.46363
          kd_3: 0.46363
          speed_scale: 0.0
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
            low: 25.0
            high: 40000.0
            unit: 1/s^2
            scale: log
            values: 3
            target: env
          kd:
            low: 2.5
            high: 1600.0
            unit: 1/s
            scale: log
            values: 3
            target: env
          speed_scale:
            low: 0.985
            high: 1.0
            unit: '1'
            scale: linear
            values: 1
            target: env
        batched: true
        wall_time_s: 148.5
        seconds_per_trial: 0.99
        optuna: 5.1.0
        cpu_count: 2
    deflection:
      baseline: deflection
      preset: paper
      env_id: IRB140/CircleTracking-v2
      base_controller: deflection
      env_kwargs:
        action_mode: gains
        base_controller: deflection
        kp:
        - 7230.674538473466
        - 4954.316970104467
        - 2595.594581612692
        kd:
        - 11.318756362521569
        - 10.465115506100942
        - 1.1812942068875447
        speed_scale: 0.9929886819159118
        controller_options:
          ki:
          - 2.3761397636874717
          - 3.685755330847181
          - 34.36692691606119
          smoothing_s: 0.004429172575063322
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 7230.674538473466
        - 4954.316970104467
        - 2595.594581612692
        kd:
        - 11.318756362521569
        - 10.465115506100942
        - 1.1812942068875447
        ki:
        - 2.3761397636874717
        - 3.685755330847181
        - 34.36692691606119
        smoothing_s: 0.004429172575063322
        speed_scale: 0.9929886819159118
      effective_gains:
        kp:
        - 7230.674538
        - 4954.31697
        - 2595.594582
        kd:
        - 11.318756
        - 10.465116
        - 1.181294
      training:
        objective_mm_mean: 1.198943
        path_error_rms_mm_mean: 1.198943
        path_speed_ratio_mean: 0.992878
        termination_rate: 0.0
        start_objective_mm_mean: 4.387736
        start_path_error_rms_mm_mean: 4.387736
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
        margin: 0.198412
        margins:
          kp_1: 0.205981
          kp_2: 0.260712
          kp_3: 0.354295
          kd_1: 0.474441
          kd_2: 0.485792
          kd_3: 0.198412
          ki_1: 0.251203
          ki_2: 0.286013
          ki_3: 0.463043
          smoothing_s: 0.496778
          speed_scale: 0.467421
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 150
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the
          start values (speed_scale at its range's centre), sigma = 1/6
        patience: 50
        trials_run: 68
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
        wall_time_s: 189.4
        seconds_per_trial: 2.786
        optuna: 5.1.0
        cpu_count: 2
    adaptive:
      baseline: adaptive
      preset: paper
      env_id: IRB140/CircleTracking-v2
      base_controller: adaptive
      env_kwargs:
        action_mode: gains
        base_controller: adaptive
        kp:
        - 1617.6865054320685
        - 1150.6899921658166
        - 649.9754268652531
        kd:
        - 6.918457102397969
        - 46.44423330909615
        - 10.98151706156847
        speed_scale: 0.9939618474569687
        controller_options:
          gamma: 1.905474509462051e-05
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 1617.6865054320685
        - 1150.6899921658166
        - 649.9754268652531
        kd:
        - 6.918457102397969
        - 46.44423330909615
        - 10.98151706156847
        gamma: 1.905474509462051e-05
        speed_scale: 0.9939618474569687
      effective_gains:
        kp:
        - 1617.686505
        - 1150.689992
        - 649.975427
        kd:
        - 6.918457
        - 46.444233
        - 10.981517
      training:
        objective_mm_mean: 3.798302
        path_error_rms_mm_mean: 3.798302
        path_speed_ratio_mean: 0.993878
        termination_rate: 0.0
        start_objective_mm_mean: 26.447055
        start_path_error_rms_mm_mean: 26.318722
        start_values:
          kp:
          - 250.0
          - 250.0
          - 250.0
          kd:
          - 50.0
          - 50.0
          - 50.0
          gamma: 0.01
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
        margin: 0.046667
        margins:
          kp_1: 0.486427
          kp_2: 0.479178
          kp_3: 0.421503
          kd_1: 0.220696
          kd_2: 0.437954
          kd_3: 0.273414
          gamma: 0.046667
          speed_scale: 0.402544
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 150
        start: trial 0 = the start values; CMA-ES from the box centre, sigma = 1/6
        patience: 50
        trials_run: 122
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
          gamma:
            low: 1.0e-05
            high: 10.0
            unit: '1'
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
        wall_time_s: 545.5
        seconds_per_trial: 4.471
        optuna: 5.1.0
        cpu_count: 2
    orbital-spong:
      baseline: orbital-spong
      preset: paper
      env_id: IRB140/CircleTracking-v2
      base_controller: orbital-spong
      env_kwargs:
        action_mode: gains
        base_controller: orbital-spong
        kp:
        - 1806.5145819591553
        - 1018.9941531653719
        - 329.3413910758572
        kd:
        - 10.034952390420509
        - 68.22611855904634
        - 14.457821563462911
        speed_scale: 0.9925982470000492
        controller_options:
          ki:
          - 0.22196067790737795
          - 6.920034577703738
          - 1.2264215790837172
          smoothing_s: 0.0025884942705101063
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 1806.5145819591553
        - 1018.9941531653719
        - 329.3413910758572
        kd:
        - 10.034952390420509
        - 68.22611855904634
        - 14.457821563462911
        ki:
        - 0.22196067790737795
        - 6.920034577703738
        - 1.2264215790837172
        smoothing_s: 0.0025884942705101063
        speed_scale: 0.9925982470000492
      effective_gains:
        kp:
        - 1806.514582
        - 1018.994153
        - 329.341391
        kd:
        - 10.034952
        - 68.226119
        - 14.457822
      training:
        objective_mm_mean: 14.294784
        path_error_rms_mm_mean: 4.236787
        path_speed_ratio_mean: 0.99316
        termination_rate: 0.0
        start_objective_mm_mean: 70.768294
        start_path_error_rms_mm_mean: 9.346053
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
        margin: 0.063222
        margins:
          kp_1: 0.40676
          kp_2: 0.48965
          kp_3: 0.346842
          kd_1: 0.491869
          kd_2: 0.21439
          kd_3: 0.439006
          ki_1: 0.063222
          ki_2: 0.335963
          ki_3: 0.198761
          smoothing_s: 0.317477
          speed_scale: 0.49345
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 150
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the
          start values (speed_scale at its range's centre), sigma = 1/6
        patience: 50
        trials_run: 55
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
        wall_time_s: 161.6
        seconds_per_trial: 2.937
        optuna: 5.1.0
        cpu_count: 2
    orbital-computed-torque:
      baseline: orbital-computed-torque
      preset: paper
      env_id: IRB140/CircleTracking-v2
      base_controller: orbital-computed-torque
      env_kwargs:
        action_mode: gains
        base_controller: orbital-computed-torque
        kp:
        - 250.0
        - 250.0
        - 250.0
        kd:
        - 50.0
        - 50.0
        - 50.0
        speed_scale: 1.0
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 250.0
        - 250.0
        - 250.0
        kd:
        - 50.0
        - 50.0
        - 50.0
        speed_scale: 1.0
      effective_gains:
        kp:
        - 250.0
        - 250.0
        - 250.0
        kd:
        - 50.0
        - 50.0
        - 50.0
      training:
        objective_mm_mean: 100.0
        path_error_rms_mm_mean: 48.432583
        path_speed_ratio_mean: 0.268084
        termination_rate: 0.75
        start_objective_mm_mean: 100.0
        start_path_error_rms_mm_mean: 48.432583
        start_values:
          kp:
          - 250.0
          - 250.0
          - 250.0
          kd:
          - 50.0
          - 50.0
          - 50.0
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
        margin: 0.0
        margins:
          kp_1: 0.312098
          kp_2: 0.312098
          kp_3: 0.312098
          kd_1: 0.46363
          kd_2: 0.46363
          kd_3: 0.46363
          speed_scale: 0.0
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
            low: 25.0
            high: 40000.0
            unit: 1/s^2
            scale: log
            values: 3
            target: env
          kd:
            low: 2.5
            high: 1600.0
            unit: 1/s
            scale: log
            values: 3
            target: env
          speed_scale:
            low: 0.985
            high: 1.0
            unit: '1'
            scale: linear
            values: 1
            target: env
        batched: true
        wall_time_s: 3234.5
        seconds_per_trial: 21.564
        optuna: 5.1.0
        cpu_count: 2
    spong-adaptive:
      baseline: spong-adaptive
      preset: paper
      env_id: IRB140/CircleTracking-v2
      base_controller: spong-adaptive
      env_kwargs:
        action_mode: gains
        base_controller: spong-adaptive
        kp:
        - 9992.106993571313
        - 4157.661260601306
        - 793.1862295743198
        kd:
        - 1.9733138777535675
        - 28.200383875717733
        - 5.958203976744799
        speed_scale: 0.9934402259596391
        controller_options:
          ki:
          - 523.8304165873246
          - 1.8108744289316618
          - 0.15571599189694607
          smoothing_s: 0.007415036974610907
          adaptation_rate: 0.8417688361137017
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 9992.106993571313
        - 4157.661260601306
        - 793.1862295743198
        kd:
        - 1.9733138777535675
        - 28.200383875717733
        - 5.958203976744799
        ki:
        - 523.8304165873246
        - 1.8108744289316618
        - 0.15571599189694607
        smoothing_s: 0.007415036974610907
        adaptation_rate: 0.8417688361137017
        speed_scale: 0.9934402259596391
      effective_gains:
        kp:
        - 9992.106994
        - 4157.661261
        - 793.18623
        kd:
        - 1.973314
        - 28.200384
        - 5.958204
      training:
        objective_mm_mean: 1.086089
        path_error_rms_mm_mean: 1.086089
        path_speed_ratio_mean: 0.993358
        termination_rate: 0.0
        start_objective_mm_mean: 2.787626
        start_path_error_rms_mm_mean: 2.787626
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
        margin: 0.035116
        margins:
          kp_1: 0.159155
          kp_2: 0.286091
          kp_3: 0.474085
          kd_1: 0.272692
          kd_2: 0.342289
          kd_3: 0.432665
          ki_1: 0.320959
          ki_2: 0.229662
          ki_3: 0.035116
          smoothing_s: 0.331212
          adaptation_rate: 0.446326
          speed_scale: 0.437318
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 150
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the
          preset's tuned spong values, sigma = 1/6
        patience: 50
        trials_run: 108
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
        wall_time_s: 467.3
        seconds_per_trial: 4.327
        optuna: 5.1.0
        cpu_count: 2
    orbital-adaptive:
      baseline: orbital-adaptive
      preset: paper
      env_id: IRB140/CircleTracking-v2
      base_controller: orbital-adaptive
      env_kwargs:
        action_mode: gains
        base_controller: orbital-adaptive
        kp:
        - 250.0
        - 250.0
        - 250.0
        kd:
        - 50.0
        - 50.0
        - 50.0
        speed_scale: 1.0
        controller_options:
          gamma: 0.01
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 250.0
        - 250.0
        - 250.0
        kd:
        - 50.0
        - 50.0
        - 50.0
        gamma: 0.01
        speed_scale: 1.0
      effective_gains:
        kp:
        - 250.0
        - 250.0
        - 250.0
        kd:
        - 50.0
        - 50.0
        - 50.0
      training:
        objective_mm_mean: 77.688274
        path_error_rms_mm_mean: 24.451975
        path_speed_ratio_mean: 0.983626
        termination_rate: 0.0
        start_objective_mm_mean: 77.688274
        start_path_error_rms_mm_mean: 24.451975
        start_values:
          kp:
          - 250.0
          - 250.0
          - 250.0
          kd:
          - 50.0
          - 50.0
          - 50.0
          gamma: 0.01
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
        margin: 0.0
        margins:
          kp_1: 0.325024
          kp_2: 0.325024
          kp_3: 0.325024
          kd_1: 0.446371
          kd_2: 0.446371
          kd_3: 0.446371
          gamma: 0.5
          speed_scale: 0.0
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 150
        start: trial 0 = the start values; CMA-ES from the box centre, sigma = 1/6
        patience: 50
        trials_run: 51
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
          gamma:
            low: 1.0e-05
            high: 10.0
            unit: '1'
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
        wall_time_s: 216.8
        seconds_per_trial: 4.251
        optuna: 5.1.0
        cpu_count: 2
    orbital-pid:
      baseline: orbital-pid
      preset: paper
      env_id: IRB140/CircleTracking-v2
      base_controller: orbital-pid
      env_kwargs:
        action_mode: gains
        base_controller: orbital-pid
        kp:
        - 1794.3017543523092
        - 1709.0694662752364
        - 28.48390240924733
        kd:
        - 69.82570139195167
        - 34.53330339793045
        - 14.338241675475013
        speed_scale: 0.998462561855073
        controller_options:
          ki:
          - 0.6801164421434074
          - 66.58358039664105
          - 0.4075739952560031
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 1794.3017543523092
        - 1709.0694662752364
        - 28.48390240924733
        kd:
        - 69.82570139195167
        - 34.53330339793045
        - 14.338241675475013
        ki:
        - 0.6801164421434074
        - 66.58358039664105
        - 0.4075739952560031
        speed_scale: 0.998462561855073
      effective_gains:
        kp:
        - 1794.301754
        - 1709.069466
        - 28.483902
        kd:
        - 69.825701
        - 34.533303
        - 14.338242
      training:
        objective_mm_mean: 5.057745
        path_error_rms_mm_mean: 4.615631
        path_speed_ratio_mean: 1.00473
        termination_rate: 0.0
        start_objective_mm_mean: 84.002805
        start_path_error_rms_mm_mean: 23.491884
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
        margin: 0.101701
        margins:
          kp_1: 0.475964
          kp_2: 0.480878
          kp_3: 0.105695
          kd_1: 0.484479
          kd_2: 0.404142
          kd_3: 0.303847
          ki_1: 0.138764
          ki_2: 0.470561
          ki_3: 0.101701
          speed_scale: 0.102496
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
        wall_time_s: 452.6
        seconds_per_trial: 3.017
        optuna: 5.1.0
        cpu_count: 2
    best-fixed-gains:
      baseline: best-fixed-gains
      preset: paper
      env_id: IRB140/CircleTracking-v2
      base_controller: orbital
      env_kwargs:
        action_mode: gains
        base_controller: orbital
        speed_scale: 0.9978585070531321
      action:
      - -0.671480864865805
      - -0.0854452725832775
      - -0.9099910827043698
      - 0.9690781631292764
      - 0.06128523168068356
      - 0.4069433114112053
      values:
        kp_exponent:
        - -0.671480864865805
        - -0.0854452725832775
        - -0.9099910827043698
        kd_exponent:
        - 0.9690781631292764
        - 0.06128523168068356
        - 0.4069433114112053
        speed_scale: 0.9978585070531321
      effective_gains:
        kp:
        - 1190.397532
        - 3381.336249
        - 886.603053
        kd:
        - 50.323492
        - 27.959622
        - 5.519284
      training:
        objective_mm_mean: 8.520928
        path_error_rms_mm_mean: 3.208301
        path_speed_ratio_mean: 0.994696
        termination_rate: 0.0
        start_objective_mm_mean: 100.0
        start_path_error_rms_mm_mean: 17.655976
        start_values:
          kp_exponent:
          - 0.0
          - 0.0
          - 0.0
          kd_exponent:
          - 0.0
          - 0.0
          - 0.0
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
        required: true
        margin: 0.015461
        margins:
          kp_exponent_1: 0.16426
          kp_exponent_2: 0.457277
          kp_exponent_3: 0.045004
          kd_exponent_1: 0.015461
          kd_exponent_2: 0.469357
          kd_exponent_3: 0.296528
          speed_scale: 0.142766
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
          kp_exponent:
            low: -1.0
            high: 1.0
            unit: '1'
            scale: linear
            values: 3
            target: action
          kd_exponent:
            low: -1.0
            high: 1.0
            unit: '1'
            scale: linear
            values: 3
            target: action
          speed_scale:
            low: 0.985
            high: 1.0
            unit: '1'
            scale: linear
            values: 1
            target: env
        batched: true
        wall_time_s: 933.5
        seconds_per_trial: 6.224
        optuna: 5.1.0
        cpu_count: 2
  wide:
    spong:
      baseline: spong
      preset: wide
      env_id: IRB140/CircleTracking-v2
      base_controller: spong
      env_kwargs:
        action_mode: gains
        base_controller: spong
        kp:
        - 6927.614008283187
        - 6276.120496449905
        - 1991.5431967906984
        kd:
        - 19.919111216598036
        - 0.3926830955867556
        - 2.244768667396724
        speed_scale: 0.9944591987567901
        controller_options:
          ki:
          - 6.822728434839058
          - 1.3754954968897284
          - 178.08321475105816
          smoothing_s: 0.00986816229029229
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 6927.614008283187
        - 6276.120496449905
        - 1991.5431967906984
        kd:
        - 19.919111216598036
        - 0.3926830955867556
        - 2.244768667396724
        ki:
        - 6.822728434839058
        - 1.3754954968897284
        - 178.08321475105816
        smoothing_s: 0.00986816229029229
        speed_scale: 0.9944591987567901
      effective_gains:
        kp:
        - 6927.614008
        - 6276.120496
        - 1991.543197
        kd:
        - 19.919111
        - 0.392683
        - 2.244769
      training:
        objective_mm_mean: 6.461381
        path_error_rms_mm_mean: 6.461381
        path_speed_ratio_mean: 0.994112
        termination_rate: 0.0
        start_objective_mm_mean: 26.348249
        start_path_error_rms_mm_mean: 26.348249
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
        margin: 0.038974
        margins:
          kp_1: 0.212179
          kp_2: 0.226477
          kp_3: 0.392644
          kd_1: 0.392617
          kd_2: 0.038974
          kd_3: 0.29135
          ki_1: 0.33484
          ki_2: 0.207857
          ki_3: 0.406509
          smoothing_s: 0.235808
          speed_scale: 0.369387
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 150
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the
          start values (speed_scale at its range's centre), sigma = 1/6
        patience: 50
        trials_run: 116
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
        wall_time_s: 3207.2
        seconds_per_trial: 27.648
        optuna: 5.1.0
        cpu_count: 2
    spong-adaptive:
      baseline: spong-adaptive
      preset: wide
      env_id: IRB140/CircleTracking-v2
      base_controller: spong-adaptive
      env_kwargs:
        action_mode: gains
        base_controller: spong-adaptive
        kp:
        - 8659.528628752349
        - 9884.498631552824
        - 1751.4728921904268
        kd:
        - 2.9198192446166624
        - 5.768288238949914
        - 1.1229731220821906
        speed_scale: 0.999124883445499
        controller_options:
          ki:
          - 36.42997531851837
          - 3.924578245143967
          - 761.201189672033
          smoothing_s: 0.011105891331625638
          adaptation_rate: 0.023598597740473102
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 8659.528628752349
        - 9884.498631552824
        - 1751.4728921904268
        kd:
        - 2.9198192446166624
        - 5.768288238949914
        - 1.1229731220821906
        ki:
        - 36.42997531851837
        - 3.924578245143967
        - 761.201189672033
        smoothing_s: 0.011105891331625638
        adaptation_rate: 0.023598597740473102
        speed_scale: 0.999124883445499
      effective_gains:
        kp:
        - 8659.528629
        - 9884.498632
        - 1751.472892
        kd:
        - 2.919819
        - 5.768288
        - 1.122973
      training:
        objective_mm_mean: 4.74173
        path_error_rms_mm_mean: 4.74173
        path_speed_ratio_mean: 0.998938
        termination_rate: 0.0
        start_objective_mm_mean: 21.878176
        start_path_error_rms_mm_mean: 21.878176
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
        margin: 0.058341
        margins:
          kp_1: 0.179876
          kp_2: 0.160722
          kp_3: 0.411239
          kd_1: 0.329412
          kd_2: 0.427975
          kd_3: 0.191083
          ki_1: 0.467665
          ki_2: 0.290991
          ki_3: 0.291325
          smoothing_s: 0.196365
          adaptation_rate: 0.10724
          speed_scale: 0.058341
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 150
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the
          preset's tuned spong values, sigma = 1/6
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
        wall_time_s: 492.1
        seconds_per_trial: 3.281
        optuna: 5.1.0
        cpu_count: 2
    oracle:
      baseline: oracle
      preset: wide
      env_id: IRB140/CircleTracking-v2
      base_controller: spong
      env_kwargs:
        action_mode: gains
        base_controller: spong
        kp:
        - 10145.721159155213
        - 6435.186875865945
        - 1497.1692837595697
        kd:
        - 1.3299914138541455
        - 18.979100844722662
        - 4.9322696633727015
        speed_scale: 0.9972015572859013
        controller_options:
          oracle: true
          ki:
          - 1.0966289428830411
          - 1132.5647993883708
          - 9.533135565836703
          smoothing_s: 0.00459803188248148
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 10145.721159155213
        - 6435.186875865945
        - 1497.1692837595697
        kd:
        - 1.3299914138541455
        - 18.979100844722662
        - 4.9322696633727015
        ki:
        - 1.0966289428830411
        - 1132.5647993883708
        - 9.533135565836703
        smoothing_s: 0.00459803188248148
        speed_scale: 0.9972015572859013
      effective_gains:
        kp:
        - 10145.721159
        - 6435.186876
        - 1497.169284
        kd:
        - 1.329991
        - 18.979101
        - 4.93227
      training:
        objective_mm_mean: 0.790633
        path_error_rms_mm_mean: 0.790633
        path_speed_ratio_mean: 0.997117
        termination_rate: 0.0
        start_objective_mm_mean: 2.307416
        start_path_error_rms_mm_mean: 2.307416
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
        margin: 0.156946
        margins:
          kp_1: 0.156946
          kp_2: 0.222853
          kp_3: 0.43395
          kd_1: 0.215576
          kd_2: 0.399615
          kd_3: 0.405309
          ki_1: 0.189892
          ki_2: 0.259819
          ki_3: 0.361364
          smoothing_s: 0.490733
          speed_scale: 0.186563
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 150
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the
          start values (speed_scale at its range's centre), sigma = 1/6
        patience: 50
        trials_run: 116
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
        wall_time_s: 556.2
        seconds_per_trial: 4.795
        optuna: 5.1.0
        cpu_count: 2
    pid:
      baseline: pid
      preset: wide
      env_id: IRB140/CircleTracking-v2
      base_controller: pid
      env_kwargs:
        action_mode: gains
        base_controller: pid
        kp:
        - 2380.344854547136
        - 9433.297153985739
        - 1738.3618458010455
        kd:
        - 12.374683468625628
        - 4.428713574143296
        - 13.187669923683321
        speed_scale: 0.9976046939688636
        controller_options:
          ki:
          - 1669.166164622262
          - 1141.2624060120531
          - 451.79915125675615
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 2380.344854547136
        - 9433.297153985739
        - 1738.3618458010455
        kd:
        - 12.374683468625628
        - 4.428713574143296
        - 13.187669923683321
        ki:
        - 1669.166164622262
        - 1141.2624060120531
        - 451.79915125675615
        speed_scale: 0.9976046939688636
      effective_gains:
        kp:
        - 2380.344855
        - 9433.297154
        - 1738.361846
        kd:
        - 12.374683
        - 4.428714
        - 13.18767
      training:
        objective_mm_mean: 9.777352
        path_error_rms_mm_mean: 9.777352
        path_speed_ratio_mean: 0.997225
        termination_rate: 0.0
        start_objective_mm_mean: 60.783709
        start_path_error_rms_mm_mean: 44.96769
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
        margin: 0.159687
        margins:
          kp_1: 0.447425
          kp_2: 0.308383
          kp_3: 0.479162
          kd_1: 0.287042
          kd_2: 0.169797
          kd_3: 0.294302
          ki_1: 0.29625
          ki_2: 0.323769
          ki_3: 0.390842
          speed_scale: 0.159687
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
        wall_time_s: 832.2
        seconds_per_trial: 5.548
        optuna: 5.1.0
        cpu_count: 2
    computed-torque:
      baseline: computed-torque
      preset: wide
      env_id: IRB140/CircleTracking-v2
      base_controller: computed-torque
      env_kwargs:
        action_mode: gains
        base_controller: computed-torque
        kp:
        - 1149.8313036300951
        - 1128.282406321078
        - 497.064616367092
        kd:
        - 11.183241783292107
        - 11.567481440823226
        - 13.258978016884933
        speed_scale: 0.9974874416811442
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 1149.8313036300951
        - 1128.282406321078
        - 497.064616367092
        kd:
        - 11.183241783292107
        - 11.567481440823226
        - 13.258978016884933
        speed_scale: 0.9974874416811442
      effective_gains:
        kp:
        - 1149.831304
        - 1128.282406
        - 497.064616
        kd:
        - 11.183242
        - 11.567481
        - 13.258978
      training:
        objective_mm_mean: 96.88035
        path_error_rms_mm_mean: 34.556761
        path_speed_ratio_mean: 0.992056
        termination_rate: 0.0
        start_objective_mm_mean: 100.0
        start_path_error_rms_mm_mean: 46.760454
        start_values:
          kp:
          - 250.0
          - 250.0
          - 250.0
          kd:
          - 50.0
          - 50.0
          - 50.0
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
        margin: 0.167504
        margins:
          kp_1: 0.481076
          kp_2: 0.48364
          kp_3: 0.405251
          kd_1: 0.231855
          kd_2: 0.237083
          kd_3: 0.258205
          speed_scale: 0.167504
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
            low: 25.0
            high: 40000.0
            unit: 1/s^2
            scale: log
            values: 3
            target: env
          kd:
            low: 2.5
            high: 1600.0
            unit: 1/s
            scale: log
            values: 3
            target: env
          speed_scale:
            low: 0.985
            high: 1.0
            unit: '1'
            scale: linear
            values: 1
            target: env
        batched: true
        wall_time_s: 238.0
        seconds_per_trial: 1.587
        optuna: 5.1.0
        cpu_count: 2
    deflection:
      baseline: deflection
      preset: wide
      env_id: IRB140/CircleTracking-v2
      base_controller: deflection
      env_kwargs:
        action_mode: gains
        base_controller: deflection
        kp:
        - 7011.883025989087
        - 11132.977938704755
        - 2135.6727951387866
        kd:
        - 9.850741603763852
        - 7.4888465511486775
        - 8.933987919583359
        speed_scale: 0.9973998385390722
        controller_options:
          ki:
          - 1400.3114787580032
          - 244.59576634128547
          - 0.17436769954146175
          smoothing_s: 0.015486660954795534
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 7011.883025989087
        - 11132.977938704755
        - 2135.6727951387866
        kd:
        - 9.850741603763852
        - 7.4888465511486775
        - 8.933987919583359
        ki:
        - 1400.3114787580032
        - 244.59576634128547
        - 0.17436769954146175
        smoothing_s: 0.015486660954795534
        speed_scale: 0.9973998385390722
      effective_gains:
        kp:
        - 7011.883026
        - 11132.977939
        - 2135.672795
        kd:
        - 9.850742
        - 7.488847
        - 8.933988
      training:
        objective_mm_mean: 6.501514
        path_error_rms_mm_mean: 6.501514
        path_speed_ratio_mean: 0.99686
        termination_rate: 0.0
        start_objective_mm_mean: 26.350717
        start_path_error_rms_mm_mean: 26.350717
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
        margin: 0.044086
        margins:
          kp_1: 0.210429
          kp_2: 0.143503
          kp_3: 0.382529
          kd_1: 0.494551
          kd_2: 0.465765
          kd_3: 0.491308
          ki_1: 0.242992
          ki_2: 0.381345
          ki_3: 0.044086
          smoothing_s: 0.085373
          speed_scale: 0.173344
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
        wall_time_s: 702.9
        seconds_per_trial: 4.686
        optuna: 5.1.0
        cpu_count: 2
    adaptive:
      baseline: adaptive
      preset: wide
      env_id: IRB140/CircleTracking-v2
      base_controller: adaptive
      env_kwargs:
        action_mode: gains
        base_controller: adaptive
        kp:
        - 2278.7554568463916
        - 2238.516513794196
        - 1701.8322755924817
        kd:
        - 41.653669522908714
        - 35.4573099977863
        - 20.096473274237855
        speed_scale: 0.9927484838985651
        controller_options:
          gamma: 0.005124611966483523
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 2278.7554568463916
        - 2238.516513794196
        - 1701.8322755924817
        kd:
        - 41.653669522908714
        - 35.4573099977863
        - 20.096473274237855
        gamma: 0.005124611966483523
        speed_scale: 0.9927484838985651
      effective_gains:
        kp:
        - 2278.755457
        - 2238.516514
        - 1701.832276
        kd:
        - 41.65367
        - 35.45731
        - 20.096473
      training:
        objective_mm_mean: 8.617094
        path_error_rms_mm_mean: 8.118535
        path_speed_ratio_mean: 0.99222
        termination_rate: 0.0
        start_objective_mm_mean: 47.61463
        start_path_error_rms_mm_mean: 41.941207
        start_values:
          kp:
          - 250.0
          - 250.0
          - 250.0
          kd:
          - 50.0
          - 50.0
          - 50.0
          gamma: 0.01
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
        margin: 0.342369
        margins:
          kp_1: 0.45183
          kp_2: 0.453628
          kp_3: 0.481306
          kd_1: 0.425532
          kd_2: 0.407155
          kd_3: 0.342369
          gamma: 0.45161
          speed_scale: 0.483434
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 150
        start: trial 0 = the start values; CMA-ES from the box centre, sigma = 1/6
        patience: 50
        trials_run: 122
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
          gamma:
            low: 1.0e-05
            high: 10.0
            unit: '1'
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
        wall_time_s: 823.1
        seconds_per_trial: 6.747
        optuna: 5.1.0
        cpu_count: 2
    orbital-spong:
      baseline: orbital-spong
      preset: wide
      env_id: IRB140/CircleTracking-v2
      base_controller: orbital-spong
      env_kwargs:
        action_mode: gains
        base_controller: orbital-spong
        kp:
        - 1359.0439774875824
        - 2430.3491004345224
        - 151.7423513647347
        kd:
        - 77.90459347583577
        - 54.92420593881041
        - 21.086017267210856
        speed_scale: 0.9980150866436718
        controller_options:
          ki:
          - 431.7038845297642
          - 0.24058240559658614
          - 5.624747853023563
          smoothing_s: 0.007032236948285167
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 1359.0439774875824
        - 2430.3491004345224
        - 151.7423513647347
        kd:
        - 77.90459347583577
        - 54.92420593881041
        - 21.086017267210856
        ki:
        - 431.7038845297642
        - 0.24058240559658614
        - 5.624747853023563
        smoothing_s: 0.007032236948285167
        speed_scale: 0.9980150866436718
      effective_gains:
        kp:
        - 1359.043977
        - 2430.3491
        - 151.742351
        kd:
        - 77.904593
        - 54.924206
        - 21.086017
      training:
        objective_mm_mean: 87.271623
        path_error_rms_mm_mean: 22.08731
        path_speed_ratio_mean: 0.946472
        termination_rate: 0.0
        start_objective_mm_mean: 100.0
        start_path_error_rms_mm_mean: 33.295055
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
        margin: 0.06961
        margins:
          kp_1: 0.447963
          kp_2: 0.363818
          kp_3: 0.234662
          kd_1: 0.195186
          kd_2: 0.245786
          kd_3: 0.384376
          ki_1: 0.336296
          ki_2: 0.06961
          ki_3: 0.31953
          smoothing_s: 0.348905
          speed_scale: 0.132328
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
        wall_time_s: 375.1
        seconds_per_trial: 2.501
        optuna: 5.1.0
        cpu_count: 2
    orbital-pid:
      baseline: orbital-pid
      preset: wide
      env_id: IRB140/CircleTracking-v2
      base_controller: orbital-pid
      env_kwargs:
        action_mode: gains
        base_controller: orbital-pid
        kp:
        - 23.411076533160465
        - 909.8079828792361
        - 117.66570490317494
        kd:
        - 12.169589099093718
        - 53.597664784954304
        - 7.878185968554477
        speed_scale: 0.9930756879060704
        controller_options:
          ki:
          - 10.33629634953664
          - 29.69062782405615
          - 7.375139700998834
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 23.411076533160465
        - 909.8079828792361
        - 117.66570490317494
        kd:
        - 12.169589099093718
        - 53.597664784954304
        - 7.878185968554477
        ki:
        - 10.33629634953664
        - 29.69062782405615
        - 7.375139700998834
        speed_scale: 0.9930756879060704
      effective_gains:
        kp:
        - 23.411077
        - 909.807983
        - 117.665705
        kd:
        - 12.169589
        - 53.597665
        - 7.878186
      training:
        objective_mm_mean: 82.784269
        path_error_rms_mm_mean: 45.38699
        path_speed_ratio_mean: 0.900155
        termination_rate: 0.5
        start_objective_mm_mean: 96.890781
        start_path_error_rms_mm_mean: 46.735577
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
        margin: 0.085891
        margins:
          kp_1: 0.085891
          kp_2: 0.455461
          kp_3: 0.248929
          kd_1: 0.285135
          kd_2: 0.4543
          kd_3: 0.235519
          ki_1: 0.335727
          ki_2: 0.412103
          ki_3: 0.311295
          speed_scale: 0.461621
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
        wall_time_s: 377.2
        seconds_per_trial: 2.515
        optuna: 5.1.0
        cpu_count: 2
    orbital-computed-torque:
      baseline: orbital-computed-torque
      preset: wide
      env_id: IRB140/CircleTracking-v2
      base_controller: orbital-computed-torque
      env_kwargs:
        action_mode: gains
        base_controller: orbital-computed-torque
        kp:
        - 250.0
        - 250.0
        - 250.0
        kd:
        - 50.0
        - 50.0
        - 50.0
        speed_scale: 1.0
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 250.0
        - 250.0
        - 250.0
        kd:
        - 50.0
        - 50.0
        - 50.0
        speed_scale: 1.0
      effective_gains:
        kp:
        - 250.0
        - 250.0
        - 250.0
        kd:
        - 50.0
        - 50.0
        - 50.0
      training:
        objective_mm_mean: 100.0
        path_error_rms_mm_mean: 52.844062
        path_speed_ratio_mean: 0.302691
        termination_rate: 0.8125
        start_objective_mm_mean: 100.0
        start_path_error_rms_mm_mean: 52.844062
        start_values:
          kp:
          - 250.0
          - 250.0
          - 250.0
          kd:
          - 50.0
          - 50.0
          - 50.0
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
        margin: 0.0
        margins:
          kp_1: 0.312098
          kp_2: 0.312098
          kp_3: 0.312098
          kd_1: 0.46363
          kd_2: 0.46363
          kd_3: 0.46363
          speed_scale: 0.0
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
            low: 25.0
            high: 40000.0
            unit: 1/s^2
            scale: log
            values: 3
            target: env
          kd:
            low: 2.5
            high: 1600.0
            unit: 1/s
            scale: log
            values: 3
            target: env
          speed_scale:
            low: 0.985
            high: 1.0
            unit: '1'
            scale: linear
            values: 1
            target: env
        batched: true
        wall_time_s: 211.4
        seconds_per_trial: 1.41
        optuna: 5.1.0
        cpu_count: 2
    orbital-adaptive:
      baseline: orbital-adaptive
      preset: wide
      env_id: IRB140/CircleTracking-v2
      base_controller: orbital-adaptive
      env_kwargs:
        action_mode: gains
        base_controller: orbital-adaptive
        kp:
        - 250.0
        - 250.0
        - 250.0
        kd:
        - 50.0
        - 50.0
        - 50.0
        speed_scale: 1.0
        controller_options:
          gamma: 0.01
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 250.0
        - 250.0
        - 250.0
        kd:
        - 50.0
        - 50.0
        - 50.0
        gamma: 0.01
        speed_scale: 1.0
      effective_gains:
        kp:
        - 250.0
        - 250.0
        - 250.0
        kd:
        - 50.0
        - 50.0
        - 50.0
      training:
        objective_mm_mean: 88.766087
        path_error_rms_mm_mean: 40.401676
        path_speed_ratio_mean: 0.941428
        termination_rate: 0.1875
        start_objective_mm_mean: 88.766087
        start_path_error_rms_mm_mean: 40.401676
        start_values:
          kp:
          - 250.0
          - 250.0
          - 250.0
          kd:
          - 50.0
          - 50.0
          - 50.0
          gamma: 0.01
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
        margin: 0.0
        margins:
          kp_1: 0.325024
          kp_2: 0.325024
          kp_3: 0.325024
          kd_1: 0.446371
          kd_2: 0.446371
          kd_3: 0.446371
          gamma: 0.5
          speed_scale: 0.0
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 150
        start: trial 0 = the start values; CMA-ES from the box centre, sigma = 1/6
        patience: 50
        trials_run: 51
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
          gamma:
            low: 1.0e-05
            high: 10.0
            unit: '1'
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
        wall_time_s: 116.5
        seconds_per_trial: 2.284
        optuna: 5.1.0
        cpu_count: 2
    best-fixed-gains:
      baseline: best-fixed-gains
      preset: wide
      env_id: IRB140/CircleTracking-v2
      base_controller: orbital
      env_kwargs:
        action_mode: gains
        base_controller: orbital
        speed_scale: 0.9977721800244442
      action:
      - 0.8343035703001958
      - 0.11388365982398985
      - -0.8481447276281056
      - 0.4478549388750652
      - 0.11910440319347537
      - -0.6628262999144086
      values:
        kp_exponent:
        - 0.8343035703001958
        - 0.11388365982398985
        - -0.8481447276281056
        kd_exponent:
        - 0.4478549388750652
        - 0.11910440319347537
        - -0.6628262999144086
        speed_scale: 0.9977721800244442
      effective_gains:
        kp:
        - 9599.853198
        - 4457.551132
        - 965.971806
        kd:
        - 24.43223
        - 30.292974
        - 1.252614
      training:
        objective_mm_mean: 93.865257
        path_error_rms_mm_mean: 12.641259
        path_speed_ratio_mean: 0.389686
        termination_rate: 0.0
        start_objective_mm_mean: 100.0
        start_path_error_rms_mm_mean: 19.154071
        start_values:
          kp_exponent:
          - 0.0
          - 0.0
          - 0.0
          kd_exponent:
          - 0.0
          - 0.0
          - 0.0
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
        required: true
        margin: 0.075928
        margins:
          kp_exponent_1: 0.082848
          kp_exponent_2: 0.443058
          kp_exponent_3: 0.075928
          kd_exponent_1: 0.276073
          kd_exponent_2: 0.440448
          kd_exponent_3: 0.168587
          speed_scale: 0.148521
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
          kp_exponent:
            low: -1.0
            high: 1.0
            unit: '1'
            scale: linear
            values: 3
            target: action
          kd_exponent:
            low: -1.0
            high: 1.0
            unit: '1'
            scale: linear
            values: 3
            target: action
          speed_scale:
            low: 0.985
            high: 1.0
            unit: '1'
            scale: linear
            values: 1
            target: env
        batched: true
        wall_time_s: 231.7
        seconds_per_trial: 1.545
        optuna: 5.1.0
        cpu_count: 2
  industrial:
    spong:
      baseline: spong
      preset: industrial
      env_id: IRB140/CircleTracking-v2
      base_controller: spong
      env_kwargs:
        action_mode: gains
        base_controller: spong
        kp:
        - 7597.0548999170505
        - 9601.572901394591
        - 1830.4565296743865
        kd:
        - 2.326047331818961
        - 1.0079521871036505
        - 6.216284297417372
        speed_scale: 0.9970073486722255
        controller_options:
          ki:
          - 39.44984675244524
          - 0.16498083717406425
          - 18.61504486070746
          smoothing_s: 0.005294286685351687
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 7597.0548999170505
        - 9601.572901394591
        - 1830.4565296743865
        kd:
        - 2.326047331818961
        - 1.0079521871036505
        - 6.216284297417372
        ki:
        - 39.44984675244524
        - 0.16498083717406425
        - 18.61504486070746
        smoothing_s: 0.005294286685351687
        speed_scale: 0.9970073486722255
      effective_gains:
        kp:
        - 7597.0549
        - 9601.572901
        - 1830.45653
        kd:
        - 2.326047
        - 1.007952
        - 6.216284
      training:
        objective_mm_mean: 6.884298
        path_error_rms_mm_mean: 6.884298
        path_speed_ratio_mean: 0.996722
        termination_rate: 0.0
        start_objective_mm_mean: 27.945531
        start_path_error_rms_mm_mean: 27.945531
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
        margin: 0.039699
        margins:
          kp_1: 0.198825
          kp_2: 0.164926
          kp_3: 0.404854
          kd_1: 0.296499
          kd_2: 0.17544
          kd_3: 0.438803
          ki_1: 0.47398
          ki_2: 0.039699
          ki_3: 0.414426
          smoothing_s: 0.443666
          speed_scale: 0.19951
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
        wall_time_s: 558.9
        seconds_per_trial: 3.726
        optuna: 5.1.0
        cpu_count: 2
    spong-adaptive:
      baseline: spong-adaptive
      preset: industrial
      env_id: IRB140/CircleTracking-v2
      base_controller: spong-adaptive
      env_kwargs:
        action_mode: gains
        base_controller: spong-adaptive
        kp:
        - 7597.0548999170505
        - 9601.572901394591
        - 1830.4565296743865
        kd:
        - 2.326047331818961
        - 1.0079521871036505
        - 6.216284297417372
        speed_scale: 0.9970073486722255
        controller_options:
          ki:
          - 39.44984675244524
          - 0.16498083717406425
          - 18.61504486070746
          smoothing_s: 0.005294286685351687
          adaptation_rate: 1.0
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 7597.0548999170505
        - 9601.572901394591
        - 1830.4565296743865
        kd:
        - 2.326047331818961
        - 1.0079521871036505
        - 6.216284297417372
        ki:
        - 39.44984675244524
        - 0.16498083717406425
        - 18.61504486070746
        smoothing_s: 0.005294286685351687
        adaptation_rate: 1.0
        speed_scale: 0.9970073486722255
      effective_gains:
        kp:
        - 7597.0549
        - 9601.572901
        - 1830.45653
        kd:
        - 2.326047
        - 1.007952
        - 6.216284
      training:
        objective_mm_mean: 4.390351
        path_error_rms_mm_mean: 4.390351
        path_speed_ratio_mean: 0.996864
        termination_rate: 0.0
        start_objective_mm_mean: 23.20825
        start_path_error_rms_mm_mean: 23.20825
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
        margin: 0.039699
        margins:
          kp_1: 0.198825
          kp_2: 0.164926
          kp_3: 0.404854
          kd_1: 0.296499
          kd_2: 0.17544
          kd_3: 0.438803
          ki_1: 0.47398
          ki_2: 0.039699
          ki_3: 0.414426
          smoothing_s: 0.443666
          adaptation_rate: 0.424812
          speed_scale: 0.19951
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 150
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the
          preset's tuned spong values, sigma = 1/6
        patience: 50
        trials_run: 52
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
        wall_time_s: 159.7
        seconds_per_trial: 3.07
        optuna: 5.1.0
        cpu_count: 2
    oracle:
      baseline: oracle
      preset: industrial
      env_id: IRB140/CircleTracking-v2
      base_controller: spong
      env_kwargs:
        action_mode: gains
        base_controller: spong
        kp:
        - 6703.653178448689
        - 4485.820533149935
        - 2034.3641931167297
        kd:
        - 0.8701237427859855
        - 28.71500954293347
        - 3.062654501468528
        speed_scale: 0.994914023048884
        controller_options:
          oracle: true
          ki:
          - 0.24872077035069584
          - 367.5574879284147
          - 6.561816230968183
          smoothing_s: 0.0029207326025122438
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 6703.653178448689
        - 4485.820533149935
        - 2034.3641931167297
        kd:
        - 0.8701237427859855
        - 28.71500954293347
        - 3.062654501468528
        ki:
        - 0.24872077035069584
        - 367.5574879284147
        - 6.561816230968183
        smoothing_s: 0.0029207326025122438
        speed_scale: 0.994914023048884
      effective_gains:
        kp:
        - 6703.653178
        - 4485.820533
        - 2034.364193
        kd:
        - 0.870124
        - 28.71501
        - 3.062655
      training:
        objective_mm_mean: 1.001095
        path_error_rms_mm_mean: 1.001095
        path_speed_ratio_mean: 0.994827
        termination_rate: 0.0
        start_objective_mm_mean: 2.358965
        start_path_error_rms_mm_mean: 2.358965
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
        margin: 0.072248
        margins:
          kp_1: 0.216937
          kp_2: 0.275093
          kp_3: 0.389564
          kd_1: 0.154153
          kd_2: 0.339671
          kd_3: 0.336326
          ki_1: 0.072248
          ki_2: 0.349051
          ki_3: 0.331748
          smoothing_s: 0.357787
          speed_scale: 0.339065
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 150
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the
          start values (speed_scale at its range's centre), sigma = 1/6
        patience: 50
        trials_run: 112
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
        wall_time_s: 335.5
        seconds_per_trial: 2.995
        optuna: 5.1.0
        cpu_count: 2
    pid:
      baseline: pid
      preset: industrial
      env_id: IRB140/CircleTracking-v2
      base_controller: pid
      env_kwargs:
        action_mode: gains
        base_controller: pid
        kp:
        - 1714.8273735588393
        - 3351.33441111422
        - 1440.9646207074964
        kd:
        - 10.536940238616754
        - 4.868172038792247
        - 20.82010630006156
        speed_scale: 0.9983940860304412
        controller_options:
          ki:
          - 0.5019371277769471
          - 90.98945654405846
          - 848.9982957727715
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 1714.8273735588393
        - 3351.33441111422
        - 1440.9646207074964
        kd:
        - 10.536940238616754
        - 4.868172038792247
        - 20.82010630006156
        ki:
        - 0.5019371277769471
        - 90.98945654405846
        - 848.9982957727715
        speed_scale: 0.9983940860304412
      effective_gains:
        kp:
        - 1714.827374
        - 3351.334411
        - 1440.964621
        kd:
        - 10.53694
        - 4.868172
        - 20.820106
      training:
        objective_mm_mean: 13.930321
        path_error_rms_mm_mean: 13.930321
        path_speed_ratio_mean: 0.997981
        termination_rate: 0.0
        start_objective_mm_mean: 69.971407
        start_path_error_rms_mm_mean: 45.595182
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
        margin: 0.107061
        margins:
          kp_1: 0.480538
          kp_2: 0.412881
          kp_3: 0.498108
          kd_1: 0.268698
          kd_2: 0.180592
          kd_3: 0.346406
          ki_1: 0.116775
          ki_2: 0.493165
          ki_3: 0.345182
          speed_scale: 0.107061
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 150
        start: trial 0 = the start values; CMA-ES from the box centre, sigma = 1/6
        patience: 50
        trials_run: 72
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
        wall_time_s: 220.4
        seconds_per_trial: 3.061
        optuna: 5.1.0
        cpu_count: 2
    computed-torque:
      baseline: computed-torque
      preset: industrial
      env_id: IRB140/CircleTracking-v2
      base_controller: computed-torque
      env_kwargs:
        action_mode: gains
        base_controller: computed-torque
        kp:
        - 210.32020066157315
        - 201.14585642892018
        - 1035.689293635792
        kd:
        - 3.4786069774118635
        - 3.3363394264601025
        - 39.23166120738042
        speed_scale: 0.9925141301826809
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 210.32020066157315
        - 201.14585642892018
        - 1035.689293635792
        kd:
        - 3.4786069774118635
        - 3.3363394264601025
        - 39.23166120738042
        speed_scale: 0.9925141301826809
      effective_gains:
        kp:
        - 210.320201
        - 201.145856
        - 1035.689294
        kd:
        - 3.478607
        - 3.336339
        - 39.231661
      training:
        objective_mm_mean: 40.02615
        path_error_rms_mm_mean: 29.128871
        path_speed_ratio_mean: 0.991183
        termination_rate: 0.0625
        start_objective_mm_mean: 100.0
        start_path_error_rms_mm_mean: 46.892976
        start_values:
          kp:
          - 250.0
          - 250.0
          - 250.0
          kd:
          - 50.0
          - 50.0
          - 50.0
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
        margin: 0.044662
        margins:
          kp_1: 0.288672
          kp_2: 0.282627
          kp_3: 0.495247
          kd_1: 0.051125
          kd_2: 0.044662
          kd_3: 0.426094
          speed_scale: 0.499058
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
            low: 25.0
            high: 40000.0
            unit: 1/s^2
            scale: log
            values: 3
            target: env
          kd:
            low: 2.5
            high: 1600.0
            unit: 1/s
            scale: log
            values: 3
            target: env
          speed_scale:
            low: 0.985
            high: 1.0
            unit: '1'
            scale: linear
            values: 1
            target: env
        batched: true
        wall_time_s: 262.2
        seconds_per_trial: 1.748
        optuna: 5.1.0
        cpu_count: 2
    deflection:
      baseline: deflection
      preset: industrial
      env_id: IRB140/CircleTracking-v2
      base_controller: deflection
      env_kwargs:
        action_mode: gains
        base_controller: deflection
        kp:
        - 2237.509986621501
        - 8086.742601132755
        - 2121.8287270351775
        kd:
        - 17.867222755062368
        - 3.7412648074823305
        - 3.4640411262231177
        speed_scale: 0.9921982254117454
        controller_options:
          ki:
          - 31.773883190722206
          - 48.02671211679942
          - 0.7208376181499329
          smoothing_s: 0.004005465453968786
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 2237.509986621501
        - 8086.742601132755
        - 2121.8287270351775
        kd:
        - 17.867222755062368
        - 3.7412648074823305
        - 3.4640411262231177
        ki:
        - 31.773883190722206
        - 48.02671211679942
        - 0.7208376181499329
        smoothing_s: 0.004005465453968786
        speed_scale: 0.9921982254117454
      effective_gains:
        kp:
        - 2237.509987
        - 8086.742601
        - 2121.828727
        kd:
        - 17.867223
        - 3.741265
        - 3.464041
      training:
        objective_mm_mean: 8.966879
        path_error_rms_mm_mean: 8.684562
        path_speed_ratio_mean: 0.991754
        termination_rate: 0.0
        start_objective_mm_mean: 27.922392
        start_path_error_rms_mm_mean: 27.922392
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
        margin: 0.156622
        margins:
          kp_1: 0.375785
          kp_2: 0.189783
          kp_3: 0.38347
          kd_1: 0.408355
          kd_2: 0.365299
          kd_3: 0.354154
          ki_1: 0.456822
          ki_2: 0.489579
          ki_3: 0.156622
          smoothing_s: 0.463212
          speed_scale: 0.479882
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 150
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the
          start values (speed_scale at its range's centre), sigma = 1/6
        patience: 50
        trials_run: 144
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
        wall_time_s: 420.5
        seconds_per_trial: 2.92
        optuna: 5.1.0
        cpu_count: 2
    adaptive:
      baseline: adaptive
      preset: industrial
      env_id: IRB140/CircleTracking-v2
      base_controller: adaptive
      env_kwargs:
        action_mode: gains
        base_controller: adaptive
        kp:
        - 3575.4893124103755
        - 4384.9586244405455
        - 1461.409617770265
        kd:
        - 29.894733694580594
        - 42.2363879432264
        - 8.612338410375292
        speed_scale: 0.9950179255244376
        controller_options:
          gamma: 0.0020857942209410183
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 3575.4893124103755
        - 4384.9586244405455
        - 1461.409617770265
        kd:
        - 29.894733694580594
        - 42.2363879432264
        - 8.612338410375292
        gamma: 0.0020857942209410183
        speed_scale: 0.9950179255244376
      effective_gains:
        kp:
        - 3575.489312
        - 4384.958624
        - 1461.409618
        kd:
        - 29.894734
        - 42.236388
        - 8.612338
      training:
        objective_mm_mean: 7.201127
        path_error_rms_mm_mean: 7.201127
        path_speed_ratio_mean: 0.994826
        termination_rate: 0.0
        start_objective_mm_mean: 49.830219
        start_path_error_rms_mm_mean: 41.215013
        start_values:
          kp:
          - 250.0
          - 250.0
          - 250.0
          kd:
          - 50.0
          - 50.0
          - 50.0
          gamma: 0.01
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
        margin: 0.245685
        margins:
          kp_1: 0.406343
          kp_2: 0.385737
          kp_3: 0.496685
          kd_1: 0.387684
          kd_2: 0.427118
          kd_3: 0.245685
          gamma: 0.386545
          speed_scale: 0.332138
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
          gamma:
            low: 1.0e-05
            high: 10.0
            unit: '1'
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
        wall_time_s: 3630.0
        seconds_per_trial: 24.2
        optuna: 5.1.0
        cpu_count: 2
    orbital-spong:
      baseline: orbital-spong
      preset: industrial
      env_id: IRB140/CircleTracking-v2
      base_controller: orbital-spong
      env_kwargs:
        action_mode: gains
        base_controller: orbital-spong
        kp:
        - 144.16394753388064
        - 4627.504037437506
        - 338.5835342746818
        kd:
        - 43.660258511627916
        - 40.28448958869614
        - 6.7817790282368415
        speed_scale: 0.9890994456585005
        controller_options:
          ki:
          - 0.9559639662758215
          - 0.49864848842331877
          - 9.530033564430173
          smoothing_s: 0.0047677544056975935
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 144.16394753388064
        - 4627.504037437506
        - 338.5835342746818
        kd:
        - 43.660258511627916
        - 40.28448958869614
        - 6.7817790282368415
        ki:
        - 0.9559639662758215
        - 0.49864848842331877
        - 9.530033564430173
        smoothing_s: 0.0047677544056975935
        speed_scale: 0.9890994456585005
      effective_gains:
        kp:
        - 144.163948
        - 4627.504037
        - 338.583534
        kd:
        - 43.660259
        - 40.28449
        - 6.781779
      training:
        objective_mm_mean: 87.959809
        path_error_rms_mm_mean: 27.121126
        path_speed_ratio_mean: 0.883686
        termination_rate: 0.0
        start_objective_mm_mean: 94.089841
        start_path_error_rms_mm_mean: 31.700573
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
        margin: 0.127402
        margins:
          kp_1: 0.227245
          kp_2: 0.270591
          kp_3: 0.350848
          kd_1: 0.279012
          kd_2: 0.290661
          kd_3: 0.451407
          ki_1: 0.179007
          ki_2: 0.127402
          ki_3: 0.361338
          smoothing_s: 0.478633
          speed_scale: 0.273296
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 150
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the
          start values (speed_scale at its range's centre), sigma = 1/6
        patience: 50
        trials_run: 100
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
        wall_time_s: 294.9
        seconds_per_trial: 2.949
        optuna: 5.1.0
        cpu_count: 2
    orbital-pid:
      baseline: orbital-pid
      preset: industrial
      env_id: IRB140/CircleTracking-v2
      base_controller: orbital-pid
      env_kwargs:
        action_mode: gains
        base_controller: orbital-pid
        kp:
        - 416.14093960427954
        - 661.6284056138097
        - 66.26408447379197
        kd:
        - 22.357110403894765
        - 77.88225643627347
        - 8.687235306918582
        speed_scale: 0.9944331468875907
        controller_options:
          ki:
          - 49.81108894564196
          - 0.7877937900662064
          - 2.2626554385815933
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 416.14093960427954
        - 661.6284056138097
        - 66.26408447379197
        kd:
        - 22.357110403894765
        - 77.88225643627347
        - 8.687235306918582
        ki:
        - 49.81108894564196
        - 0.7877937900662064
        - 2.2626554385815933
        speed_scale: 0.9944331468875907
      effective_gains:
        kp:
        - 416.14094
        - 661.628406
        - 66.264084
        kd:
        - 22.35711
        - 77.882256
        - 8.687235
      training:
        objective_mm_mean: 85.469939
        path_error_rms_mm_mean: 47.380769
        path_speed_ratio_mean: 0.889464
        termination_rate: 0.5625
        start_objective_mm_mean: 95.599319
        start_path_error_rms_mm_mean: 44.448085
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
        margin: 0.149402
        margins:
          kp_1: 0.376477
          kp_2: 0.423297
          kp_3: 0.190949
          kd_1: 0.354533
          kd_2: 0.496939
          kd_3: 0.246673
          ki_1: 0.449554
          ki_2: 0.149402
          ki_3: 0.22577
          speed_scale: 0.371124
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 150
        start: trial 0 = the start values; CMA-ES from the box centre, sigma = 1/6
        patience: 50
        trials_run: 119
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
        wall_time_s: 1278.4
        seconds_per_trial: 10.743
        optuna: 5.1.0
        cpu_count: 2
    orbital-computed-torque:
      baseline: orbital-computed-torque
      preset: industrial
      env_id: IRB140/CircleTracking-v2
      base_controller: orbital-computed-torque
      env_kwargs:
        action_mode: gains
        base_controller: orbital-computed-torque
        kp:
        - 250.0
        - 250.0
        - 250.0
        kd:
        - 50.0
        - 50.0
        - 50.0
        speed_scale: 1.0
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 250.0
        - 250.0
        - 250.0
        kd:
        - 50.0
        - 50.0
        - 50.0
        speed_scale: 1.0
      effective_gains:
        kp:
        - 250.0
        - 250.0
        - 250.0
        kd:
        - 50.0
        - 50.0
        - 50.0
      training:
        objective_mm_mean: 100.0
        path_error_rms_mm_mean: 52.313266
        path_speed_ratio_mean: 0.449586
        termination_rate: 0.875
        start_objective_mm_mean: 100.0
        start_path_error_rms_mm_mean: 52.313266
        start_values:
          kp:
          - 250.0
          - 250.0
          - 250.0
          kd:
          - 50.0
          - 50.0
          - 50.0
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
        margin: 0.0
        margins:
          kp_1: 0.312098
          kp_2: 0.312098
          kp_3: 0.312098
          kd_1: 0.46363
          kd_2: 0.46363
          kd_3: 0.46363
          speed_scale: 0.0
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
            low: 25.0
            high: 40000.0
            unit: 1/s^2
            scale: log
            values: 3
            target: env
          kd:
            low: 2.5
            high: 1600.0
            unit: 1/s
            scale: log
            values: 3
            target: env
          speed_scale:
            low: 0.985
            high: 1.0
            unit: '1'
            scale: linear
            values: 1
            target: env
        batched: true
        wall_time_s: 678.3
        seconds_per_trial: 4.522
        optuna: 5.1.0
        cpu_count: 2
    orbital-adaptive:
      baseline: orbital-adaptive
      preset: industrial
      env_id: IRB140/CircleTracking-v2
      base_controller: orbital-adaptive
      env_kwargs:
        action_mode: gains
        base_controller: orbital-adaptive
        kp:
        - 1333.5439826372285
        - 1559.7565091957229
        - 275.08444140594344
        kd:
        - 117.47412375024574
        - 82.99485864910243
        - 10.56971469806609
        speed_scale: 0.9924655471108456
        controller_options:
          gamma: 0.4230584271203986
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 1333.5439826372285
        - 1559.7565091957229
        - 275.08444140594344
        kd:
        - 117.47412375024574
        - 82.99485864910243
        - 10.56971469806609
        gamma: 0.4230584271203986
        speed_scale: 0.9924655471108456
      effective_gains:
        kp:
        - 1333.543983
        - 1559.756509
        - 275.084441
        kd:
        - 117.474124
        - 82.994859
        - 10.569715
      training:
        objective_mm_mean: 82.798552
        path_error_rms_mm_mean: 24.59347
        path_speed_ratio_mean: 0.942479
        termination_rate: 0.25
        start_objective_mm_mean: 93.141158
        start_path_error_rms_mm_mean: 39.726929
        start_values:
          kp:
          - 250.0
          - 250.0
          - 250.0
          kd:
          - 50.0
          - 50.0
          - 50.0
          gamma: 0.01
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
        margin: 0.228933
        margins:
          kp_1: 0.494069
          kp_2: 0.490109
          kp_3: 0.334679
          kd_1: 0.456163
          kd_2: 0.495807
          kd_3: 0.269053
          gamma: 0.228933
          speed_scale: 0.497703
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 150
        start: trial 0 = the start values; CMA-ES from the box centre, sigma = 1/6
        patience: 50
        trials_run: 86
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
          gamma:
            low: 1.0e-05
            high: 10.0
            unit: '1'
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
        wall_time_s: 1175.8
        seconds_per_trial: 13.672
        optuna: 5.1.0
        cpu_count: 2
    best-fixed-gains:
      baseline: best-fixed-gains
      preset: industrial
      env_id: IRB140/CircleTracking-v2
      base_controller: orbital
      env_kwargs:
        action_mode: gains
        base_controller: orbital
        speed_scale: 0.9881987238314542
      action:
      - 0.41476533909441105
      - -0.04578241529912863
      - -0.7586839649481361
      - 0.09590973228119237
      - 0.20939177405304132
      - 0.3384976040384884
      values:
        kp_exponent:
        - 0.41476533909441105
        - -0.04578241529912863
        - -0.7586839649481361
        kd_exponent:
        - 0.09590973228119237
        - 0.20939177405304132
        - 0.3384976040384884
        speed_scale: 0.9881987238314542
      effective_gains:
        kp:
        - 5366.330407
        - 3572.463309
        - 1093.516089
        kd:
        - 14.9993
        - 34.332096
        - 5.01966
      training:
        objective_mm_mean: 87.669116
        path_error_rms_mm_mean: 16.198841
        path_speed_ratio_mean: 0.694411
        termination_rate: 0.0
        start_objective_mm_mean: 100.0
        start_path_error_rms_mm_mean: 18.720153
        start_values:
          kp_exponent:
          - 0.0
          - 0.0
          - 0.0
          kd_exponent:
          - 0.0
          - 0.0
          - 0.0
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
        required: true
        margin: 0.120658
        margins:
          kp_exponent_1: 0.292617
          kp_exponent_2: 0.477109
          kp_exponent_3: 0.120658
          kd_exponent_1: 0.452045
          kd_exponent_2: 0.395304
          kd_exponent_3: 0.330751
          speed_scale: 0.213248
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 150
        start: trial 0 = the start values; CMA-ES from the box centre, sigma = 1/6
        patience: 50
        trials_run: 118
        space:
          kp_exponent:
            low: -1.0
            high: 1.0
            unit: '1'
            scale: linear
            values: 3
            target: action
          kd_exponent:
            low: -1.0
            high: 1.0
            unit: '1'
            scale: linear
            values: 3
            target: action
          speed_scale:
            low: 0.985
            high: 1.0
            unit: '1'
            scale: linear
            values: 1
            target: env
        batched: true
        wall_time_s: 475.2
        seconds_per_trial: 4.027
        optuna: 5.1.0
        cpu_count: 2
