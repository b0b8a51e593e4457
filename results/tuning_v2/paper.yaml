# Tuned analytic baselines of IRB140/CircleTracking-v2 (irb140_agents/baselines/tuning.py): per preset
# and baseline, the values minimising the benchmark's score (irb140_env.envs.score)
# on the training robots, at the budget each entry's `search` records.
# Regenerate: python scripts/tune_baselines.py (docs/bar.md).
format: 1
env_id: IRB140/CircleTracking-v2
presets:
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
