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
