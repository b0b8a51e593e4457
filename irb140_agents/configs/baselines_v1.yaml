# Tuned analytic baselines of IRB140/CircleTracking-v1 (irb140_agents/baselines/tuning.py): per preset
# and baseline, the values minimising the benchmark's score (irb140_env.envs.score)
# on the training robots, at the budget each entry's `search` records.
# Regenerate: python scripts/tune_baselines.py (docs/bar.md).
format: 1
env_id: IRB140/CircleTracking-v1
presets:
  paper:
    best-fixed-gains:
      baseline: best-fixed-gains
      preset: paper
      env_id: IRB140/CircleTracking-v1
      base_controller: orbital
      env_kwargs:
        action_mode: gains
        base_controller: orbital
        speed_scale: 0.9992612693761722
      action:
      - 0.015473838110759752
      - 0.18843903025611608
      - -0.6529067095750365
      - -0.4048192661162848
      - -0.2799852233218394
      - -0.2548144534965445
      values:
        kp_exponent:
        - 0.015473838110759752
        - 0.18843903025611608
        - -0.6529067095750365
        kd_exponent:
        - -0.4048192661162848
        - -0.2799852233218394
        - -0.2548144534965445
        speed_scale: 0.9992612693761722
      effective_gains:
        kp:
        - 266.617434
        - 547.38741
        - 40.903643
        kd:
        - 16.274926
        - 23.005634
        - 24.668505
      training:
        objective_mm_mean: 20.063188
        path_error_rms_mm_mean: 15.039297
        path_speed_ratio_mean: 1.004996
        termination_rate: 0.0
        start_objective_mm_mean: 100.0
        start_path_error_rms_mm_mean: 29.145678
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
          episode scores 100 mm (the env''s termination bound path_error_limit_mm)'
      interior:
        required: true
        margin: 0.049249
        margins:
          kp_exponent_1: 0.492263
          kp_exponent_2: 0.40578
          kp_exponent_3: 0.173547
          kd_exponent_1: 0.29759
          kd_exponent_2: 0.360007
          kd_exponent_3: 0.372593
          speed_scale: 0.049249
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 150
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the
          preset's tuned best-fixed-gains (earlier tuning) values, sigma = 1/6
        patience: 50
        trials_run: 55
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
        wall_time_s: 174.7
        seconds_per_trial: 3.177
        optuna: 5.1.0
        cpu_count: 2
    computed-torque:
      baseline: computed-torque
      preset: paper
      env_id: IRB140/CircleTracking-v1
      base_controller: computed-torque
      env_kwargs:
        action_mode: gains
        base_controller: computed-torque
        kp:
        - 718.5037823849963
        - 1023.7171950481835
        - 2051.8808442482796
        kd:
        - 6.7969766517830665
        - 3.327920404824378
        - 2.591569486575228
        speed_scale: 0.9948599971339599
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 718.5037823849963
        - 1023.7171950481835
        - 2051.8808442482796
        kd:
        - 6.7969766517830665
        - 3.327920404824378
        - 2.591569486575228
        speed_scale: 0.9948599971339599
      effective_gains:
        kp:
        - 718.503782
        - 1023.717195
        - 2051.880844
        kd:
        - 6.796977
        - 3.32792
        - 2.591569
      training:
        objective_mm_mean: 4.129563
        path_error_rms_mm_mean: 4.129563
        path_speed_ratio_mean: 0.993919
        termination_rate: 0.0
        start_objective_mm_mean: 100.0
        start_path_error_rms_mm_mean: 41.19539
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
          episode scores 100 mm (the env''s termination bound path_error_limit_mm)'
      interior:
        required: false
        margin: 0.005567
        margins:
          kp_1: 0.455192
          kp_2: 0.496823
          kp_3: 0.402578
          kd_1: 0.154793
          kd_2: 0.044271
          kd_3: 0.005567
          speed_scale: 0.342667
        at_bound:
        - kd_3
        ok: false
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 150
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the
          preset's tuned computed-torque (earlier tuning) values, sigma = 1/6
        patience: 50
        trials_run: 84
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
        wall_time_s: 206.8
        seconds_per_trial: 2.462
        optuna: 5.1.0
        cpu_count: 2
    orbital-computed-torque:
      baseline: orbital-computed-torque
      preset: paper
      env_id: IRB140/CircleTracking-v1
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
        path_error_rms_mm_mean: 46.601914
        path_speed_ratio_mean: 0.29847
        termination_rate: 0.4375
        start_objective_mm_mean: 100.0
        start_path_error_rms_mm_mean: 46.601914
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
          episode scores 100 mm (the env''s termination bound path_error_limit_mm)'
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
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the
          preset's tuned orbital-computed-torque (earlier tuning) values, sigma =
          1/6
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
        wall_time_s: 148.9
        seconds_per_trial: 0.993
        optuna: 5.1.0
        cpu_count: 2
    pid:
      baseline: pid
      preset: paper
      env_id: IRB140/CircleTracking-v1
      base_controller: pid
      env_kwargs:
        action_mode: gains
        base_controller: pid
        kp:
        - 2286.5125186103846
        - 5760.181165629533
        - 1082.2960395110076
        kd:
        - 1.4248585036367747
        - 8.993737662982857
        - 16.622337284057163
        speed_scale: 0.9975882315777351
        controller_options:
          ki:
          - 177.3905414147832
          - 1.2928602475254294
          - 5268.298805263302
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 2286.5125186103846
        - 5760.181165629533
        - 1082.2960395110076
        kd:
        - 1.4248585036367747
        - 8.993737662982857
        - 16.622337284057163
        ki:
        - 177.3905414147832
        - 1.2928602475254294
        - 5268.298805263302
        speed_scale: 0.9975882315777351
      effective_gains:
        kp:
        - 2286.512519
        - 5760.181166
        - 1082.29604
        kd:
        - 1.424859
        - 8.993738
        - 16.622337
      training:
        objective_mm_mean: 4.740732
        path_error_rms_mm_mean: 4.740732
        path_speed_ratio_mean: 0.997533
        termination_rate: 0.0
        start_objective_mm_mean: 22.433614
        start_path_error_rms_mm_mean: 22.433614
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
          episode scores 100 mm (the env''s termination bound path_error_limit_mm)'
      interior:
        required: false
        margin: 0.040401
        margins:
          kp_1: 0.451486
          kp_2: 0.358192
          kp_3: 0.47299
          kd_1: 0.040401
          kd_2: 0.250629
          kd_3: 0.320713
          ki_1: 0.458512
          ki_2: 0.185259
          ki_3: 0.213055
          speed_scale: 0.160785
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 150
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the
          preset's tuned pid (earlier tuning) values, sigma = 1/6
        patience: 50
        trials_run: 55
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
        wall_time_s: 232.4
        seconds_per_trial: 4.226
        optuna: 5.1.0
        cpu_count: 2
    orbital-pid:
      baseline: orbital-pid
      preset: paper
      env_id: IRB140/CircleTracking-v1
      base_controller: orbital-pid
      env_kwargs:
        action_mode: gains
        base_controller: orbital-pid
        kp:
        - 180.80659849439516
        - 402.15261263301204
        - 26.549265995953792
        kd:
        - 18.548435577456466
        - 22.430333208139125
        - 11.459794535602416
        speed_scale: 0.9986516680418522
        controller_options:
          ki:
          - 2.4583496059113275
          - 2.0619207519184215
          - 36.1002237040545
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 180.80659849439516
        - 402.15261263301204
        - 26.549265995953792
        kd:
        - 18.548435577456466
        - 22.430333208139125
        - 11.459794535602416
        ki:
        - 2.4583496059113275
        - 2.0619207519184215
        - 36.1002237040545
        speed_scale: 0.9986516680418522
      effective_gains:
        kp:
        - 180.806598
        - 402.152613
        - 26.549266
        kd:
        - 18.548436
        - 22.430333
        - 11.459795
      training:
        objective_mm_mean: 19.629793
        path_error_rms_mm_mean: 12.569658
        path_speed_ratio_mean: 1.003083
        termination_rate: 0.0
        start_objective_mm_mean: 100.0
        start_path_error_rms_mm_mean: 27.83536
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
          episode scores 100 mm (the env''s termination bound path_error_limit_mm)'
      interior:
        required: false
        margin: 0.089889
        margins:
          kp_1: 0.292305
          kp_2: 0.373025
          kp_3: 0.098593
          kd_1: 0.333223
          kd_2: 0.354906
          kd_3: 0.278278
          ki_1: 0.231774
          ki_2: 0.219045
          ki_3: 0.426252
          speed_scale: 0.089889
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 150
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the
          preset's tuned orbital-pid (earlier tuning) values, sigma = 1/6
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
        wall_time_s: 244.3
        seconds_per_trial: 1.629
        optuna: 5.1.0
        cpu_count: 2
    adaptive:
      baseline: adaptive
      preset: paper
      env_id: IRB140/CircleTracking-v1
      base_controller: adaptive
      env_kwargs:
        action_mode: gains
        base_controller: adaptive
        kp:
        - 1625.1319542009298
        - 3907.271256178374
        - 1850.0821196075467
        kd:
        - 52.05402219353027
        - 41.76902296711872
        - 3.49817727655608
        speed_scale: 0.9997512833475517
        controller_options:
          gamma: 2.2763855328385296e-05
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 1625.1319542009298
        - 3907.271256178374
        - 1850.0821196075467
        kd:
        - 52.05402219353027
        - 41.76902296711872
        - 3.49817727655608
        gamma: 2.2763855328385296e-05
        speed_scale: 0.9997512833475517
      effective_gains:
        kp:
        - 1625.131954
        - 3907.271256
        - 1850.08212
        kd:
        - 52.054022
        - 41.769023
        - 3.498177
      training:
        objective_mm_mean: 3.334699
        path_error_rms_mm_mean: 3.334699
        path_speed_ratio_mean: 0.999572
        termination_rate: 0.0
        start_objective_mm_mean: 26.577993
        start_path_error_rms_mm_mean: 26.54869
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
          episode scores 100 mm (the env''s termination bound path_error_limit_mm)'
      interior:
        required: false
        margin: 0.016581
        margins:
          kp_1: 0.485963
          kp_2: 0.397383
          kp_3: 0.472873
          kd_1: 0.450965
          kd_2: 0.425848
          kd_3: 0.142884
          gamma: 0.059541
          speed_scale: 0.016581
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 150
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the
          preset's tuned adaptive (earlier tuning) values, sigma = 1/6
        patience: 50
        trials_run: 55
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
        wall_time_s: 412.7
        seconds_per_trial: 7.504
        optuna: 5.1.0
        cpu_count: 2
    orbital-adaptive:
      baseline: orbital-adaptive
      preset: paper
      env_id: IRB140/CircleTracking-v1
      base_controller: orbital-adaptive
      env_kwargs:
        action_mode: gains
        base_controller: orbital-adaptive
        kp:
        - 226.44160571695056
        - 544.384716149794
        - 51.55943071695177
        kd:
        - 11.784994956097364
        - 55.511442132009705
        - 20.85108059699886
        speed_scale: 0.995042459848207
        controller_options:
          gamma: 7.475799171367403e-05
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 226.44160571695056
        - 544.384716149794
        - 51.55943071695177
        kd:
        - 11.784994956097364
        - 55.511442132009705
        - 20.85108059699886
        gamma: 7.475799171367403e-05
        speed_scale: 0.995042459848207
      effective_gains:
        kp:
        - 226.441606
        - 544.384716
        - 51.559431
        kd:
        - 11.784995
        - 55.511442
        - 20.851081
      training:
        objective_mm_mean: 19.789487
        path_error_rms_mm_mean: 14.157344
        path_speed_ratio_mean: 1.002321
        termination_rate: 0.0
        start_objective_mm_mean: 100.0
        start_path_error_rms_mm_mean: 20.322361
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
          episode scores 100 mm (the env''s termination bound path_error_limit_mm)'
      interior:
        required: false
        margin: 0.14561
        margins:
          kp_1: 0.315031
          kp_2: 0.403602
          kp_3: 0.165613
          kd_1: 0.281471
          kd_2: 0.458303
          kd_3: 0.346575
          gamma: 0.14561
          speed_scale: 0.330503
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 150
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the
          preset's tuned orbital-adaptive (earlier tuning) values, sigma = 1/6
        patience: 50
        trials_run: 98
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
        wall_time_s: 207.1
        seconds_per_trial: 2.113
        optuna: 5.1.0
        cpu_count: 2
    spong:
      baseline: spong
      preset: paper
      env_id: IRB140/CircleTracking-v1
      base_controller: spong
      env_kwargs:
        action_mode: gains
        base_controller: spong
        kp:
        - 4930.241796520616
        - 5494.781369111425
        - 1456.1513978711773
        kd:
        - 40.676906951114155
        - 19.05049392061448
        - 4.663469490452548
        speed_scale: 0.9979262995988311
        controller_options:
          ki:
          - 48.125247674935956
          - 0.23759692841321264
          - 0.8934400493161043
          smoothing_s: 0.004310241466482543
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 4930.241796520616
        - 5494.781369111425
        - 1456.1513978711773
        kd:
        - 40.676906951114155
        - 19.05049392061448
        - 4.663469490452548
        ki:
        - 48.125247674935956
        - 0.23759692841321264
        - 0.8934400493161043
        smoothing_s: 0.004310241466482543
        speed_scale: 0.9979262995988311
      effective_gains:
        kp:
        - 4930.241797
        - 5494.781369
        - 1456.151398
        kd:
        - 40.676907
        - 19.050494
        - 4.663469
      training:
        objective_mm_mean: 1.45766
        path_error_rms_mm_mean: 1.45766
        path_speed_ratio_mean: 0.997688
        termination_rate: 0.0
        start_objective_mm_mean: 4.849787
        start_path_error_rms_mm_mean: 4.849787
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
          episode scores 100 mm (the env''s termination bound path_error_limit_mm)'
      interior:
        required: false
        margin: 0.06862
        margins:
          kp_1: 0.261418
          kp_2: 0.245724
          kp_3: 0.437972
          kd_1: 0.289258
          kd_2: 0.399072
          kd_3: 0.397196
          ki_1: 0.489741
          ki_2: 0.06862
          ki_3: 0.173643
          smoothing_s: 0.487692
          speed_scale: 0.138247
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 150
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the
          start values (speed_scale at its range's centre), sigma = 1/6
        patience: 50
        trials_run: 84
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
        wall_time_s: 300.8
        seconds_per_trial: 3.581
        optuna: 5.1.0
        cpu_count: 2
    oracle:
      baseline: oracle
      preset: paper
      env_id: IRB140/CircleTracking-v1
      base_controller: spong
      env_kwargs:
        action_mode: gains
        base_controller: spong
        kp:
        - 2683.471076834781
        - 978.5925563745795
        - 959.3687664091055
        kd:
        - 13.042617210402586
        - 12.247799455003921
        - 3.164657516062622
        speed_scale: 0.9939985246125276
        controller_options:
          oracle: true
          ki:
          - 0.3455619944170471
          - 0.443564415513978
          - 0.16055173194887634
          smoothing_s: 0.0030727834680565596
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 2683.471076834781
        - 978.5925563745795
        - 959.3687664091055
        kd:
        - 13.042617210402586
        - 12.247799455003921
        - 3.164657516062622
        ki:
        - 0.3455619944170471
        - 0.443564415513978
        - 0.16055173194887634
        smoothing_s: 0.0030727834680565596
        speed_scale: 0.9939985246125276
      effective_gains:
        kp:
        - 2683.471077
        - 978.592556
        - 959.368766
        kd:
        - 13.042617
        - 12.247799
        - 3.164658
      training:
        objective_mm_mean: 0.276507
        path_error_rms_mm_mean: 0.276507
        path_speed_ratio_mean: 0.993697
        termination_rate: 0.0
        start_objective_mm_mean: 1.045085
        start_path_error_rms_mm_mean: 1.045085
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
          episode scores 100 mm (the env''s termination bound path_error_limit_mm)'
      interior:
        required: false
        margin: 0.037541
        margins:
          kp_1: 0.349475
          kp_2: 0.495506
          kp_3: 0.498379
          kd_1: 0.453919
          kd_2: 0.463021
          kd_3: 0.341068
          ki_1: 0.098323
          ki_2: 0.11812
          ki_3: 0.037541
          smoothing_s: 0.374728
          speed_scale: 0.400098
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 150
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the
          start values (speed_scale at its range's centre), sigma = 1/6
        patience: 50
        trials_run: 66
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
        wall_time_s: 237.1
        seconds_per_trial: 3.592
        optuna: 5.1.0
        cpu_count: 2
    deflection:
      baseline: deflection
      preset: paper
      env_id: IRB140/CircleTracking-v1
      base_controller: deflection
      env_kwargs:
        action_mode: gains
        base_controller: deflection
        kp:
        - 4930.241796520616
        - 5494.781369111425
        - 1456.1513978711773
        kd:
        - 40.676906951114155
        - 19.05049392061448
        - 4.663469490452548
        speed_scale: 0.9979262995988311
        controller_options:
          ki:
          - 48.125247674935956
          - 0.23759692841321264
          - 0.8934400493161043
          smoothing_s: 0.004310241466482543
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 4930.241796520616
        - 5494.781369111425
        - 1456.1513978711773
        kd:
        - 40.676906951114155
        - 19.05049392061448
        - 4.663469490452548
        ki:
        - 48.125247674935956
        - 0.23759692841321264
        - 0.8934400493161043
        smoothing_s: 0.004310241466482543
        speed_scale: 0.9979262995988311
      effective_gains:
        kp:
        - 4930.241797
        - 5494.781369
        - 1456.151398
        kd:
        - 40.676907
        - 19.050494
        - 4.663469
      training:
        objective_mm_mean: 1.410428
        path_error_rms_mm_mean: 1.410428
        path_speed_ratio_mean: 0.997717
        termination_rate: 0.0
        start_objective_mm_mean: 5.103822
        start_path_error_rms_mm_mean: 5.103822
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
          episode scores 100 mm (the env''s termination bound path_error_limit_mm)'
      interior:
        required: false
        margin: 0.06862
        margins:
          kp_1: 0.261418
          kp_2: 0.245724
          kp_3: 0.437972
          kd_1: 0.289258
          kd_2: 0.399072
          kd_3: 0.397196
          ki_1: 0.489741
          ki_2: 0.06862
          ki_3: 0.173643
          smoothing_s: 0.487692
          speed_scale: 0.138247
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 150
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the
          start values (speed_scale at its range's centre), sigma = 1/6
        patience: 50
        trials_run: 84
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
        wall_time_s: 280.5
        seconds_per_trial: 3.34
        optuna: 5.1.0
        cpu_count: 2
    orbital-spong:
      baseline: orbital-spong
      preset: paper
      env_id: IRB140/CircleTracking-v1
      base_controller: orbital-spong
      env_kwargs:
        action_mode: gains
        base_controller: orbital-spong
        kp:
        - 87.4564484652941
        - 477.6165896140671
        - 52.95684194029728
        kd:
        - 6.352900017884566
        - 34.53628091740589
        - 26.21539115486205
        speed_scale: 0.9973183886853337
        controller_options:
          ki:
          - 55.71483376061495
          - 1.928750190746615
          - 44.75844440294728
          smoothing_s: 0.005245984793976312
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 87.4564484652941
        - 477.6165896140671
        - 52.95684194029728
        kd:
        - 6.352900017884566
        - 34.53628091740589
        - 26.21539115486205
        ki:
        - 55.71483376061495
        - 1.928750190746615
        - 44.75844440294728
        smoothing_s: 0.005245984793976312
        speed_scale: 0.9973183886853337
      effective_gains:
        kp:
        - 87.456448
        - 477.61659
        - 52.956842
        kd:
        - 6.3529
        - 34.536281
        - 26.215391
      training:
        objective_mm_mean: 18.480387
        path_error_rms_mm_mean: 12.077267
        path_speed_ratio_mean: 1.012189
        termination_rate: 0.0
        start_objective_mm_mean: 100.0
        start_path_error_rms_mm_mean: 17.359917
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
          episode scores 100 mm (the env''s termination bound path_error_limit_mm)'
      interior:
        required: false
        margin: 0.082267
        margins:
          kp_1: 0.15489
          kp_2: 0.400653
          kp_3: 0.082267
          kd_1: 0.44195
          kd_2: 0.312949
          kd_3: 0.352855
          ki_1: 0.498647
          ki_2: 0.234663
          ki_3: 0.483991
          smoothing_s: 0.446725
          speed_scale: 0.178774
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 150
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the
          start values (speed_scale at its range's centre), sigma = 1/6
        patience: 50
        trials_run: 114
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
        wall_time_s: 358.3
        seconds_per_trial: 3.143
        optuna: 5.1.0
        cpu_count: 2
    spong-adaptive:
      baseline: spong-adaptive
      preset: paper
      env_id: IRB140/CircleTracking-v1
      base_controller: spong-adaptive
      env_kwargs:
        action_mode: gains
        base_controller: spong-adaptive
        kp:
        - 4930.241796520616
        - 5494.781369111425
        - 1456.1513978711773
        kd:
        - 40.676906951114155
        - 19.05049392061448
        - 4.663469490452548
        speed_scale: 0.9979262995988311
        controller_options:
          ki:
          - 48.125247674935956
          - 0.23759692841321264
          - 0.8934400493161043
          smoothing_s: 0.004310241466482543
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
        - 4930.241796520616
        - 5494.781369111425
        - 1456.1513978711773
        kd:
        - 40.676906951114155
        - 19.05049392061448
        - 4.663469490452548
        ki:
        - 48.125247674935956
        - 0.23759692841321264
        - 0.8934400493161043
        smoothing_s: 0.004310241466482543
        adaptation_rate: 1.0
        speed_scale: 0.9979262995988311
      effective_gains:
        kp:
        - 4930.241797
        - 5494.781369
        - 1456.151398
        kd:
        - 40.676907
        - 19.050494
        - 4.663469
      training:
        objective_mm_mean: 1.062133
        path_error_rms_mm_mean: 1.062133
        path_speed_ratio_mean: 0.997764
        termination_rate: 0.0
        start_objective_mm_mean: 3.003368
        start_path_error_rms_mm_mean: 3.003368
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
          episode scores 100 mm (the env''s termination bound path_error_limit_mm)'
      interior:
        required: false
        margin: 0.06862
        margins:
          kp_1: 0.261418
          kp_2: 0.245724
          kp_3: 0.437972
          kd_1: 0.289258
          kd_2: 0.399072
          kd_3: 0.397196
          ki_1: 0.489741
          ki_2: 0.06862
          ki_3: 0.173643
          smoothing_s: 0.487692
          adaptation_rate: 0.424812
          speed_scale: 0.138247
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
        wall_time_s: 215.0
        seconds_per_trial: 4.134
        optuna: 5.1.0
        cpu_count: 2
  industrial:
    best-fixed-gains:
      baseline: best-fixed-gains
      preset: industrial
      env_id: IRB140/CircleTracking-v1
      base_controller: orbital
      env_kwargs:
        action_mode: gains
        base_controller: orbital
        speed_scale: 0.9920329380761636
      action:
      - -0.6743397458601086
      - 0.0628443119919917
      - -0.28736069154291155
      - -0.5686562663249435
      - 0.00038190186102649015
      - -0.2648590000883292
      values:
        kp_exponent:
        - -0.6743397458601086
        - 0.0628443119919917
        - -0.28736069154291155
        kd_exponent:
        - -0.5686562663249435
        - 0.00038190186102649015
        - -0.2648590000883292
        speed_scale: 0.9920329380761636
      effective_gains:
        kp:
        - 38.543754
        - 324.674477
        - 112.699827
        kd:
        - 10.333314
        - 50.079477
        - 23.990981
      training:
        objective_mm_mean: 82.849635
        path_error_rms_mm_mean: 49.542351
        path_speed_ratio_mean: 0.859306
        termination_rate: 0.75
        start_objective_mm_mean: 100.0
        start_path_error_rms_mm_mean: 45.523418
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
          episode scores 100 mm (the env''s termination bound path_error_limit_mm)'
      interior:
        required: true
        margin: 0.16283
        margins:
          kp_exponent_1: 0.16283
          kp_exponent_2: 0.468578
          kp_exponent_3: 0.35632
          kd_exponent_1: 0.215672
          kd_exponent_2: 0.499809
          kd_exponent_3: 0.36757
          speed_scale: 0.468863
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 150
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the
          preset's tuned best-fixed-gains (earlier tuning) values, sigma = 1/6
        patience: 50
        trials_run: 122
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
        wall_time_s: 360.3
        seconds_per_trial: 2.954
        optuna: 5.1.0
        cpu_count: 2
    computed-torque:
      baseline: computed-torque
      preset: industrial
      env_id: IRB140/CircleTracking-v1
      base_controller: computed-torque
      env_kwargs:
        action_mode: gains
        base_controller: computed-torque
        kp:
        - 649.5779891415076
        - 847.1964817952924
        - 1253.176859819403
        kd:
        - 6.596491438345433
        - 4.573783833003023
        - 25.6029473726786
        speed_scale: 0.9986707609748525
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 649.5779891415076
        - 847.1964817952924
        - 1253.176859819403
        kd:
        - 6.596491438345433
        - 4.573783833003023
        - 25.6029473726786
        speed_scale: 0.9986707609748525
      effective_gains:
        kp:
        - 649.577989
        - 847.196482
        - 1253.17686
        kd:
        - 6.596491
        - 4.573784
        - 25.602947
      training:
        objective_mm_mean: 23.181513
        path_error_rms_mm_mean: 22.520209
        path_speed_ratio_mean: 0.994989
        termination_rate: 0.0
        start_objective_mm_mean: 100.0
        start_path_error_rms_mm_mean: 49.586387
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
          episode scores 100 mm (the env''s termination bound path_error_limit_mm)'
      interior:
        required: false
        margin: 0.088616
        margins:
          kp_1: 0.441523
          kp_2: 0.477524
          kp_3: 0.469411
          kd_1: 0.150159
          kd_2: 0.093485
          kd_3: 0.360045
          speed_scale: 0.088616
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 150
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the
          preset's tuned computed-torque (earlier tuning) values, sigma = 1/6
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
        wall_time_s: 662.9
        seconds_per_trial: 4.419
        optuna: 5.1.0
        cpu_count: 2
    orbital-computed-torque:
      baseline: orbital-computed-torque
      preset: industrial
      env_id: IRB140/CircleTracking-v1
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
        path_error_rms_mm_mean: 53.900603
        path_speed_ratio_mean: 0.375568
        termination_rate: 0.75
        start_objective_mm_mean: 100.0
        start_path_error_rms_mm_mean: 53.900603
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
          episode scores 100 mm (the env''s termination bound path_error_limit_mm)'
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
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the
          preset's tuned orbital-computed-torque (earlier tuning) values, sigma =
          1/6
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
        wall_time_s: 97.7
        seconds_per_trial: 0.652
        optuna: 5.1.0
        cpu_count: 2
    pid:
      baseline: pid
      preset: industrial
      env_id: IRB140/CircleTracking-v1
      base_controller: pid
      env_kwargs:
        action_mode: gains
        base_controller: pid
        kp:
        - 2696.041789837936
        - 5041.060718659984
        - 2908.737275697786
        kd:
        - 25.577800243377002
        - 11.276470511746671
        - 3.812937147117097
        speed_scale: 0.9953856534274702
        controller_options:
          ki:
          - 1102.0877267069002
          - 1157.8936731852768
          - 68.70611261500476
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 2696.041789837936
        - 5041.060718659984
        - 2908.737275697786
        kd:
        - 25.577800243377002
        - 11.276470511746671
        - 3.812937147117097
        ki:
        - 1102.0877267069002
        - 1157.8936731852768
        - 68.70611261500476
        speed_scale: 0.9953856534274702
      effective_gains:
        kp:
        - 2696.04179
        - 5041.060719
        - 2908.737276
        kd:
        - 25.5778
        - 11.276471
        - 3.812937
      training:
        objective_mm_mean: 19.303969
        path_error_rms_mm_mean: 14.929697
        path_speed_ratio_mean: 0.992846
        termination_rate: 0.0625
        start_objective_mm_mean: 78.993035
        start_path_error_rms_mm_mean: 46.480796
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
          episode scores 100 mm (the env''s termination bound path_error_limit_mm)'
      interior:
        required: false
        margin: 0.152715
        margins:
          kp_1: 0.43485
          kp_2: 0.371657
          kp_3: 0.427183
          kd_1: 0.369889
          kd_2: 0.276438
          kd_3: 0.152715
          ki_1: 0.326297
          ki_2: 0.322722
          ki_3: 0.472833
          speed_scale: 0.307623
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 150
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the
          preset's tuned pid (earlier tuning) values, sigma = 1/6
        patience: 50
        trials_run: 147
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
        wall_time_s: 784.2
        seconds_per_trial: 5.334
        optuna: 5.1.0
        cpu_count: 2
    orbital-pid:
      baseline: orbital-pid
      preset: industrial
      env_id: IRB140/CircleTracking-v1
      base_controller: orbital-pid
      env_kwargs:
        action_mode: gains
        base_controller: orbital-pid
        kp:
        - 311.8354099007214
        - 141.10000354299717
        - 29.87503079044641
        kd:
        - 30.71573870596358
        - 52.75985234779818
        - 10.127255933009065
        speed_scale: 0.9991834825954323
        controller_options:
          ki:
          - 1282.1049210194326
          - 13.806570486559705
          - 88.08429075316913
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 311.8354099007214
        - 141.10000354299717
        - 29.87503079044641
        kd:
        - 30.71573870596358
        - 52.75985234779818
        - 10.127255933009065
        ki:
        - 1282.1049210194326
        - 13.806570486559705
        - 88.08429075316913
        speed_scale: 0.9991834825954323
      effective_gains:
        kp:
        - 311.83541
        - 141.100004
        - 29.875031
        kd:
        - 30.715739
        - 52.759852
        - 10.127256
      training:
        objective_mm_mean: 89.813409
        path_error_rms_mm_mean: 47.270124
        path_speed_ratio_mean: 0.881145
        termination_rate: 0.875
        start_objective_mm_mean: 100.0
        start_path_error_rms_mm_mean: 44.312263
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
          episode scores 100 mm (the env''s termination bound path_error_limit_mm)'
      interior:
        required: false
        margin: 0.054434
        margins:
          kp_1: 0.347341
          kp_2: 0.267268
          kp_3: 0.11051
          kd_1: 0.390775
          kd_2: 0.452502
          kd_3: 0.264173
          ki_1: 0.315346
          ki_2: 0.356681
          ki_3: 0.490816
          speed_scale: 0.054434
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 150
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the
          preset's tuned orbital-pid (earlier tuning) values, sigma = 1/6
        patience: 50
        trials_run: 69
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
        wall_time_s: 61.8
        seconds_per_trial: 0.895
        optuna: 5.1.0
        cpu_count: 2
    adaptive:
      baseline: adaptive
      preset: industrial
      env_id: IRB140/CircleTracking-v1
      base_controller: adaptive
      env_kwargs:
        action_mode: gains
        base_controller: adaptive
        kp:
        - 71.16394771623605
        - 186.23299175294426
        - 1936.8713098191254
        kd:
        - 49.80336556753419
        - 38.1278722576381
        - 11.558190533422849
        speed_scale: 0.9985037781022622
        controller_options:
          gamma: 2.0083884461283805
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 71.16394771623605
        - 186.23299175294426
        - 1936.8713098191254
        kd:
        - 49.80336556753419
        - 38.1278722576381
        - 11.558190533422849
        gamma: 2.0083884461283805
        speed_scale: 0.9985037781022622
      effective_gains:
        kp:
        - 71.163948
        - 186.232992
        - 1936.87131
        kd:
        - 49.803366
        - 38.127872
        - 11.558191
      training:
        objective_mm_mean: 38.357661
        path_error_rms_mm_mean: 35.373549
        path_speed_ratio_mean: 0.999567
        termination_rate: 0.0625
        start_objective_mm_mean: 74.793249
        start_path_error_rms_mm_mean: 45.899421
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
          episode scores 100 mm (the env''s termination bound path_error_limit_mm)'
      interior:
        required: false
        margin: 0.099748
        margins:
          kp_1: 0.198153
          kp_2: 0.295291
          kp_3: 0.468243
          kd_1: 0.445922
          kd_2: 0.415441
          kd_3: 0.279254
          gamma: 0.116192
          speed_scale: 0.099748
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 150
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the
          preset's tuned adaptive (earlier tuning) values, sigma = 1/6
        patience: 50
        trials_run: 68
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
        wall_time_s: 310.7
        seconds_per_trial: 4.569
        optuna: 5.1.0
        cpu_count: 2
    orbital-adaptive:
      baseline: orbital-adaptive
      preset: industrial
      env_id: IRB140/CircleTracking-v1
      base_controller: orbital-adaptive
      env_kwargs:
        action_mode: gains
        base_controller: orbital-adaptive
        kp:
        - 29.689839838510906
        - 459.83048648390667
        - 100.48695278335936
        kd:
        - 7.442972394598681
        - 27.10377069928278
        - 17.54876393276957
        speed_scale: 0.9974972698004237
        controller_options:
          gamma: 0.0004477563895646587
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 29.689839838510906
        - 459.83048648390667
        - 100.48695278335936
        kd:
        - 7.442972394598681
        - 27.10377069928278
        - 17.54876393276957
        gamma: 0.0004477563895646587
        speed_scale: 0.9974972698004237
      effective_gains:
        kp:
        - 29.68984
        - 459.830486
        - 100.486953
        kd:
        - 7.442972
        - 27.103771
        - 17.548764
      training:
        objective_mm_mean: 78.476597
        path_error_rms_mm_mean: 47.091832
        path_speed_ratio_mean: 0.881895
        termination_rate: 0.625
        start_objective_mm_mean: 100.0
        start_path_error_rms_mm_mean: 44.198192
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
          episode scores 100 mm (the env''s termination bound path_error_limit_mm)'
      interior:
        required: false
        margin: 0.109882
        margins:
          kp_1: 0.109882
          kp_2: 0.386558
          kp_3: 0.232993
          kd_1: 0.229034
          kd_2: 0.376501
          kd_3: 0.326902
          gamma: 0.275174
          speed_scale: 0.166849
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 150
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the
          preset's tuned orbital-adaptive (earlier tuning) values, sigma = 1/6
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
        wall_time_s: 283.2
        seconds_per_trial: 1.888
        optuna: 5.1.0
        cpu_count: 2
    spong:
      baseline: spong
      preset: industrial
      env_id: IRB140/CircleTracking-v1
      base_controller: spong
      env_kwargs:
        action_mode: gains
        base_controller: spong
        kp:
        - 3019.6992684920724
        - 3806.548609689491
        - 3130.3873510272274
        kd:
        - 13.131937733271178
        - 25.682282929027835
        - 3.13963232997274
        speed_scale: 0.9924396471117445
        controller_options:
          ki:
          - 0.2416881973488086
          - 14.303350881664747
          - 69.6305726278168
          smoothing_s: 0.004868634176422558
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 3019.6992684920724
        - 3806.548609689491
        - 3130.3873510272274
        kd:
        - 13.131937733271178
        - 25.682282929027835
        - 3.13963232997274
        ki:
        - 0.2416881973488086
        - 14.303350881664747
        - 69.6305726278168
        smoothing_s: 0.004868634176422558
        speed_scale: 0.9924396471117445
      effective_gains:
        kp:
        - 3019.699268
        - 3806.54861
        - 3130.387351
        kd:
        - 13.131938
        - 25.682283
        - 3.139632
      training:
        objective_mm_mean: 13.827511
        path_error_rms_mm_mean: 11.777048
        path_speed_ratio_mean: 0.99148
        termination_rate: 0.0
        start_objective_mm_mean: 57.847497
        start_path_error_rms_mm_mean: 38.679564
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
          episode scores 100 mm (the env''s termination bound path_error_limit_mm)'
      interior:
        required: false
        margin: 0.069974
        margins:
          kp_1: 0.332386
          kp_2: 0.298863
          kp_3: 0.327174
          kd_1: 0.452931
          kd_2: 0.355829
          kd_3: 0.339919
          ki_1: 0.069974
          ki_2: 0.393535
          ki_3: 0.480968
          smoothing_s: 0.471644
          speed_scale: 0.495976
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 150
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the
          start values (speed_scale at its range's centre), sigma = 1/6
        patience: 50
        trials_run: 96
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
        wall_time_s: 198.9
        seconds_per_trial: 2.072
        optuna: 5.1.0
        cpu_count: 2
    oracle:
      baseline: oracle
      preset: industrial
      env_id: IRB140/CircleTracking-v1
      base_controller: spong
      env_kwargs:
        action_mode: gains
        base_controller: spong
        kp:
        - 2715.754178491323
        - 2306.317022319415
        - 1567.9928347334132
        kd:
        - 2.848275649766829
        - 8.857651903997807
        - 3.671244278141667
        speed_scale: 0.9944311945018756
        controller_options:
          oracle: true
          ki:
          - 40.36746628348028
          - 0.7067942432633709
          - 4.003459555255732
          smoothing_s: 0.006200852302682705
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 2715.754178491323
        - 2306.317022319415
        - 1567.9928347334132
        kd:
        - 2.848275649766829
        - 8.857651903997807
        - 3.671244278141667
        ki:
        - 40.36746628348028
        - 0.7067942432633709
        - 4.003459555255732
        smoothing_s: 0.006200852302682705
        speed_scale: 0.9944311945018756
      effective_gains:
        kp:
        - 2715.754178
        - 2306.317022
        - 1567.992835
        kd:
        - 2.848276
        - 8.857652
        - 3.671244
      training:
        objective_mm_mean: 1.559612
        path_error_rms_mm_mean: 1.559612
        path_speed_ratio_mean: 0.994135
        termination_rate: 0.0
        start_objective_mm_mean: 4.551016
        start_path_error_rms_mm_mean: 4.551016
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
          episode scores 100 mm (the env''s termination bound path_error_limit_mm)'
      interior:
        required: false
        margin: 0.155062
        margins:
          kp_1: 0.347744
          kp_2: 0.371401
          kp_3: 0.427259
          kd_1: 0.32582
          kd_2: 0.490066
          kd_3: 0.362564
          ki_1: 0.475803
          ki_2: 0.155062
          ki_3: 0.292569
          smoothing_s: 0.390905
          speed_scale: 0.371254
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 150
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the
          start values (speed_scale at its range's centre), sigma = 1/6
        patience: 50
        trials_run: 54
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
        wall_time_s: 119.8
        seconds_per_trial: 2.218
        optuna: 5.1.0
        cpu_count: 2
    deflection:
      baseline: deflection
      preset: industrial
      env_id: IRB140/CircleTracking-v1
      base_controller: deflection
      env_kwargs:
        action_mode: gains
        base_controller: deflection
        kp:
        - 2393.4819976626313
        - 4837.506174442725
        - 3056.70184833361
        kd:
        - 5.93131606491889
        - 58.11588956200424
        - 4.359106535598956
        speed_scale: 0.9950304187643636
        controller_options:
          ki:
          - 0.9879440853297092
          - 1.3050249855643
          - 3.5422386412399653
          smoothing_s: 0.0024080534493242448
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 2393.4819976626313
        - 4837.506174442725
        - 3056.70184833361
        kd:
        - 5.93131606491889
        - 58.11588956200424
        - 4.359106535598956
        ki:
        - 0.9879440853297092
        - 1.3050249855643
        - 3.5422386412399653
        smoothing_s: 0.0024080534493242448
        speed_scale: 0.9950304187643636
      effective_gains:
        kp:
        - 2393.481998
        - 4837.506174
        - 3056.701848
        kd:
        - 5.931316
        - 58.11589
        - 4.359107
      training:
        objective_mm_mean: 12.729203
        path_error_rms_mm_mean: 12.729203
        path_speed_ratio_mean: 0.99387
        termination_rate: 0.0
        start_objective_mm_mean: 57.823784
        start_path_error_rms_mm_mean: 38.977534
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
          episode scores 100 mm (the env''s termination bound path_error_limit_mm)'
      interior:
        required: false
        margin: 0.181616
        margins:
          kp_1: 0.36603
          kp_2: 0.264167
          kp_3: 0.330623
          kd_1: 0.43201
          kd_2: 0.237609
          kd_3: 0.387425
          ki_1: 0.181616
          ki_2: 0.203687
          ki_3: 0.282864
          smoothing_s: 0.293357
          speed_scale: 0.331305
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
        wall_time_s: 281.0
        seconds_per_trial: 1.874
        optuna: 5.1.0
        cpu_count: 2
    orbital-spong:
      baseline: orbital-spong
      preset: industrial
      env_id: IRB140/CircleTracking-v1
      base_controller: orbital-spong
      env_kwargs:
        action_mode: gains
        base_controller: orbital-spong
        kp:
        - 143.41920096004142
        - 2216.3834947213263
        - 148.66229275244908
        kd:
        - 23.232252036691477
        - 10.69751193264999
        - 11.888495029051828
        speed_scale: 0.9917798170442211
        controller_options:
          ki:
          - 0.18149638462155993
          - 3.133994751062787
          - 0.43806179992789307
          smoothing_s: 0.0025408326198797077
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 143.41920096004142
        - 2216.3834947213263
        - 148.66229275244908
        kd:
        - 23.232252036691477
        - 10.69751193264999
        - 11.888495029051828
        ki:
        - 0.18149638462155993
        - 3.133994751062787
        - 0.43806179992789307
        smoothing_s: 0.0025408326198797077
        speed_scale: 0.9917798170442211
      effective_gains:
        kp:
        - 143.419201
        - 2216.383495
        - 148.662293
        kd:
        - 23.232252
        - 10.697512
        - 11.888495
      training:
        objective_mm_mean: 88.956628
        path_error_rms_mm_mean: 39.749459
        path_speed_ratio_mean: 0.864952
        termination_rate: 0.25
        start_objective_mm_mean: 100.0
        start_path_error_rms_mm_mean: 34.256298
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
          episode scores 100 mm (the env''s termination bound path_error_limit_mm)'
      interior:
        required: false
        margin: 0.047264
        margins:
          kp_1: 0.226495
          kp_2: 0.377159
          kp_3: 0.231693
          kd_1: 0.370343
          kd_2: 0.482613
          kd_3: 0.467331
          ki_1: 0.047264
          ki_2: 0.273154
          ki_3: 0.11713
          smoothing_s: 0.311273
          speed_scale: 0.451988
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 150
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the
          start values (speed_scale at its range's centre), sigma = 1/6
        patience: 50
        trials_run: 82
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
        wall_time_s: 254.5
        seconds_per_trial: 3.104
        optuna: 5.1.0
        cpu_count: 2
    spong-adaptive:
      baseline: spong-adaptive
      preset: industrial
      env_id: IRB140/CircleTracking-v1
      base_controller: spong-adaptive
      env_kwargs:
        action_mode: gains
        base_controller: spong-adaptive
        kp:
        - 3019.6992684920724
        - 3806.548609689491
        - 3130.3873510272274
        kd:
        - 13.131937733271178
        - 25.682282929027835
        - 3.13963232997274
        speed_scale: 0.9924396471117445
        controller_options:
          ki:
          - 0.2416881973488086
          - 14.303350881664747
          - 69.6305726278168
          smoothing_s: 0.004868634176422558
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
        - 3019.6992684920724
        - 3806.548609689491
        - 3130.3873510272274
        kd:
        - 13.131937733271178
        - 25.682282929027835
        - 3.13963232997274
        ki:
        - 0.2416881973488086
        - 14.303350881664747
        - 69.6305726278168
        smoothing_s: 0.004868634176422558
        adaptation_rate: 1.0
        speed_scale: 0.9924396471117445
      effective_gains:
        kp:
        - 3019.699268
        - 3806.54861
        - 3130.387351
        kd:
        - 13.131938
        - 25.682283
        - 3.139632
      training:
        objective_mm_mean: 6.909727
        path_error_rms_mm_mean: 6.909727
        path_speed_ratio_mean: 0.991819
        termination_rate: 0.0
        start_objective_mm_mean: 20.946793
        start_path_error_rms_mm_mean: 20.946793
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
          episode scores 100 mm (the env''s termination bound path_error_limit_mm)'
      interior:
        required: false
        margin: 0.069974
        margins:
          kp_1: 0.332386
          kp_2: 0.298863
          kp_3: 0.327174
          kd_1: 0.452931
          kd_2: 0.355829
          kd_3: 0.339919
          ki_1: 0.069974
          ki_2: 0.393535
          ki_3: 0.480968
          smoothing_s: 0.471644
          adaptation_rate: 0.424812
          speed_scale: 0.495976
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
        wall_time_s: 230.9
        seconds_per_trial: 4.44
        optuna: 5.1.0
        cpu_count: 2
  nominal:
    best-fixed-gains:
      baseline: best-fixed-gains
      preset: nominal
      env_id: IRB140/CircleTracking-v1
      base_controller: orbital
      env_kwargs:
        action_mode: gains
        base_controller: orbital
      action:
      - -0.7557033869155674
      - -0.024419963543124035
      - -0.5353973531319003
      - -0.22978374924473777
      - -0.2274208322380865
      - -0.44724047492346486
      values:
        kp_exponent:
        - -0.7557033869155674
        - -0.024419963543124035
        - -0.5353973531319003
        kd_exponent:
        - -0.22978374924473777
        - -0.2274208322380865
        - -0.44724047492346486
      effective_gains:
        kp:
        - 30.759726
        - 233.633676
        - 56.657494
        kd:
        - 26.4413
        - 26.615096
        - 14.46901
      training:
        objective_mm_mean: 7.025373
        path_error_rms_mm_mean: 5.432322
        path_speed_ratio_mean: 1.002421
        termination_rate: 0.0
        start_objective_mm_mean: 100.0
        start_path_error_rms_mm_mean: 22.560886
        start_values:
          kp_exponent:
          - 0.0
          - 0.0
          - 0.0
          kd_exponent:
          - 0.0
          - 0.0
          - 0.0
        seeds:
        - 0
        - 7
        robots: 8
        laps: 1
        init: orbit
        penalty_mm: 100.0
        min_speed_ratio: 0.99
        objective: mean over robots of the RMS path error [mm], plus penalty_mm for
          every 1 % of speed/plan below min_speed_ratio (capped at penalty_mm); a
          terminated episode counts as penalty_mm (the env's path_error_limit_mm)
      interior:
        required: true
        margin: 0.122148
        margins:
          kp_exponent_1: 0.122148
          kp_exponent_2: 0.48779
          kp_exponent_3: 0.232301
          kd_exponent_1: 0.385108
          kd_exponent_2: 0.38629
          kd_exponent_3: 0.27638
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 60
        start: trial 0 = the start values; CMA-ES from the box centre, sigma = 1/6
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
        batched: true
        wall_time_s: 34.5
        seconds_per_trial: 0.575
        optuna: 5.1.0
        cpu_count: 2
    computed-torque:
      baseline: computed-torque
      preset: nominal
      env_id: IRB140/CircleTracking-v1
      base_controller: computed-torque
      env_kwargs:
        action_mode: gains
        base_controller: computed-torque
        kp:
        - 3017.362091466029
        - 738.1829322746039
        - 1006.4653631645481
        kd:
        - 20.33304321462732
        - 4.884479591892452
        - 8.33480314472776
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 3017.362091466029
        - 738.1829322746039
        - 1006.4653631645481
        kd:
        - 20.33304321462732
        - 4.884479591892452
        - 8.33480314472776
      effective_gains:
        kp:
        - 3017.362091
        - 738.182932
        - 1006.465363
        kd:
        - 20.333043
        - 4.88448
        - 8.334803
      training:
        objective_mm_mean: 10.703776
        path_error_rms_mm_mean: 9.709538
        path_speed_ratio_mean: 0.998442
        termination_rate: 0.0
        start_objective_mm_mean: 100.0
        start_path_error_rms_mm_mean: 43.905267
        start_values:
          kp:
          - 250.0
          - 250.0
          - 250.0
          kd:
          - 50.0
          - 50.0
          - 50.0
        seeds:
        - 0
        - 7
        robots: 8
        laps: 1
        init: orbit
        penalty_mm: 100.0
        min_speed_ratio: 0.99
        objective: mean over robots of the RMS path error [mm], plus penalty_mm for
          every 1 % of speed/plan below min_speed_ratio (capped at penalty_mm); a
          terminated episode counts as penalty_mm (the env's path_error_limit_mm)
      interior:
        required: false
        margin: 0.103656
        margins:
          kp_1: 0.350309
          kp_2: 0.458854
          kp_3: 0.499126
          kd_1: 0.324378
          kd_2: 0.103656
          kd_3: 0.186358
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 60
        start: trial 0 = the start values; CMA-ES from the box centre, sigma = 1/6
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
        batched: true
        wall_time_s: 39.0
        seconds_per_trial: 0.65
        optuna: 5.1.0
        cpu_count: 2
    orbital-computed-torque:
      baseline: orbital-computed-torque
      preset: nominal
      env_id: IRB140/CircleTracking-v1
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
        path_error_rms_mm_mean: 50.235774
        path_speed_ratio_mean: 0.268046
        termination_rate: 0.125
        start_objective_mm_mean: 100.0
        start_path_error_rms_mm_mean: 50.235774
        start_values:
          kp:
          - 250.0
          - 250.0
          - 250.0
          kd:
          - 50.0
          - 50.0
          - 50.0
        seeds:
        - 0
        - 7
        robots: 8
        laps: 1
        init: orbit
        penalty_mm: 100.0
        min_speed_ratio: 0.99
        objective: mean over robots of the RMS path error [mm], plus penalty_mm for
          every 1 % of speed/plan below min_speed_ratio (capped at penalty_mm); a
          terminated episode counts as penalty_mm (the env's path_error_limit_mm)
      interior:
        required: false
        margin: 0.312098
        margins:
          kp_1: 0.312098
          kp_2: 0.312098
          kp_3: 0.312098
          kd_1: 0.46363
          kd_2: 0.46363
          kd_3: 0.46363
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 60
        start: trial 0 = the start values; CMA-ES from the box centre, sigma = 1/6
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
        batched: true
        wall_time_s: 48.3
        seconds_per_trial: 0.806
        optuna: 5.1.0
        cpu_count: 2
    pid:
      baseline: pid
      preset: nominal
      env_id: IRB140/CircleTracking-v1
      base_controller: pid
      env_kwargs:
        action_mode: gains
        base_controller: pid
        kp:
        - 5329.803126157023
        - 275.66343606208324
        - 202.31074555760804
        kd:
        - 18.107421237918558
        - 65.01166496514413
        - 5.107654653916895
        controller_options:
          ki:
          - 120.09920806267932
          - 92.6754217311094
          - 29.59988705548214
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 5329.803126157023
        - 275.66343606208324
        - 202.31074555760804
        kd:
        - 18.107421237918558
        - 65.01166496514413
        - 5.107654653916895
        ki:
        - 120.09920806267932
        - 92.6754217311094
        - 29.59988705548214
      effective_gains:
        kp:
        - 5329.803126
        - 275.663436
        - 202.310746
        kd:
        - 18.107421
        - 65.011665
        - 5.107655
      training:
        objective_mm_mean: 3.654282
        path_error_rms_mm_mean: 3.654282
        path_speed_ratio_mean: 0.997433
        termination_rate: 0.0
        start_objective_mm_mean: 40.925015
        start_path_error_rms_mm_mean: 18.038242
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
        seeds:
        - 0
        - 7
        robots: 8
        laps: 1
        init: orbit
        penalty_mm: 100.0
        min_speed_ratio: 0.99
        objective: mean over robots of the RMS path error [mm], plus penalty_mm for
          every 1 % of speed/plan below min_speed_ratio (capped at penalty_mm); a
          terminated episode counts as penalty_mm (the env's path_error_limit_mm)
      interior:
        required: false
        margin: 0.186071
        margins:
          kp_1: 0.366033
          kp_2: 0.334892
          kp_3: 0.303653
          kd_1: 0.330477
          kd_2: 0.476328
          kd_3: 0.186071
          ki_1: 0.486743
          ki_2: 0.494494
          ki_3: 0.411882
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 60
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the
          preset's tuned constant gains (best-fixed-gains), sigma = 1/6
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
        batched: true
        wall_time_s: 42.4
        seconds_per_trial: 0.707
        optuna: 5.1.0
        cpu_count: 2
    orbital-pid:
      baseline: orbital-pid
      preset: nominal
      env_id: IRB140/CircleTracking-v1
      base_controller: orbital-pid
      env_kwargs:
        action_mode: gains
        base_controller: orbital-pid
        kp:
        - 62.04294060379165
        - 219.85339512498982
        - 10.613021310211364
        kd:
        - 35.10475149411721
        - 41.8445427593223
        - 10.936096713480838
        controller_options:
          ki:
          - 11.424034535814581
          - 121.88307532371353
          - 39.37740729218533
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 62.04294060379165
        - 219.85339512498982
        - 10.613021310211364
        kd:
        - 35.10475149411721
        - 41.8445427593223
        - 10.936096713480838
        ki:
        - 11.424034535814581
        - 121.88307532371353
        - 39.37740729218533
      effective_gains:
        kp:
        - 62.042941
        - 219.853395
        - 10.613021
        kd:
        - 35.104751
        - 41.844543
        - 10.936097
      training:
        objective_mm_mean: 3.948838
        path_error_rms_mm_mean: 3.948838
        path_speed_ratio_mean: 0.997923
        termination_rate: 0.0
        start_objective_mm_mean: 100.0
        start_path_error_rms_mm_mean: 22.230539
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
        seeds:
        - 0
        - 7
        robots: 8
        laps: 1
        init: orbit
        penalty_mm: 100.0
        min_speed_ratio: 0.99
        objective: mean over robots of the RMS path error [mm], plus penalty_mm for
          every 1 % of speed/plan below min_speed_ratio (capped at penalty_mm); a
          terminated episode counts as penalty_mm (the env's path_error_limit_mm)
      interior:
        required: false
        margin: 0.006008
        margins:
          kp_1: 0.184303
          kp_2: 0.312049
          kp_3: 0.006008
          kd_1: 0.406015
          kd_2: 0.426054
          kd_3: 0.272941
          ki_1: 0.34297
          ki_2: 0.485676
          ki_3: 0.432541
        at_bound:
        - kp_3
        ok: false
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 60
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the
          preset's tuned constant gains (best-fixed-gains), sigma = 1/6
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
        batched: true
        wall_time_s: 44.3
        seconds_per_trial: 0.738
        optuna: 5.1.0
        cpu_count: 2
    adaptive:
      baseline: adaptive
      preset: nominal
      env_id: IRB140/CircleTracking-v1
      base_controller: adaptive
      env_kwargs:
        action_mode: gains
        base_controller: adaptive
        kp:
        - 1047.713643206213
        - 19.12174066974631
        - 318.5000060372171
        kd:
        - 37.29555888646863
        - 18.593271707367347
        - 4.562140394377006
        controller_options:
          gamma: 0.00044397474732880347
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 1047.713643206213
        - 19.12174066974631
        - 318.5000060372171
        kd:
        - 37.29555888646863
        - 18.593271707367347
        - 4.562140394377006
        gamma: 0.00044397474732880347
      effective_gains:
        kp:
        - 1047.713643
        - 19.121741
        - 318.500006
        kd:
        - 37.295559
        - 18.593272
        - 4.56214
      training:
        objective_mm_mean: 2.50127
        path_error_rms_mm_mean: 2.50127
        path_speed_ratio_mean: 0.998241
        termination_rate: 0.0
        start_objective_mm_mean: 41.343615
        start_path_error_rms_mm_mean: 18.259933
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
        seeds:
        - 0
        - 7
        robots: 8
        laps: 1
        init: orbit
        penalty_mm: 100.0
        min_speed_ratio: 0.99
        objective: mean over robots of the RMS path error [mm], plus penalty_mm for
          every 1 % of speed/plan below min_speed_ratio (capped at penalty_mm); a
          terminated episode counts as penalty_mm (the env's path_error_limit_mm)
      interior:
        required: false
        margin: 0.065456
        margins:
          kp_1: 0.469711
          kp_2: 0.065456
          kp_3: 0.349477
          kd_1: 0.412922
          kd_2: 0.333499
          kd_3: 0.173184
          gamma: 0.27456
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 60
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the
          preset's tuned constant gains (best-fixed-gains), sigma = 1/6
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
        batched: true
        wall_time_s: 75.5
        seconds_per_trial: 1.258
        optuna: 5.1.0
        cpu_count: 2
    orbital-adaptive:
      baseline: orbital-adaptive
      preset: nominal
      env_id: IRB140/CircleTracking-v1
      base_controller: orbital-adaptive
      env_kwargs:
        action_mode: gains
        base_controller: orbital-adaptive
        kp:
        - 32.44564488200215
        - 264.39832323738966
        - 25.964625220156652
        kd:
        - 34.71547967212164
        - 31.05234653739095
        - 15.95504949938833
        controller_options:
          gamma: 0.00018789326063042345
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 32.44564488200215
        - 264.39832323738966
        - 25.964625220156652
        kd:
        - 34.71547967212164
        - 31.05234653739095
        - 15.95504949938833
        gamma: 0.00018789326063042345
      effective_gains:
        kp:
        - 32.445645
        - 264.398323
        - 25.964625
        kd:
        - 34.71548
        - 31.052347
        - 15.955049
      training:
        objective_mm_mean: 4.071358
        path_error_rms_mm_mean: 4.071358
        path_speed_ratio_mean: 0.998541
        termination_rate: 0.0
        start_objective_mm_mean: 100.0
        start_path_error_rms_mm_mean: 18.836375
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
        seeds:
        - 0
        - 7
        robots: 8
        laps: 1
        init: orbit
        penalty_mm: 100.0
        min_speed_ratio: 0.99
        objective: mean over robots of the RMS path error [mm], plus penalty_mm for
          every 1 % of speed/plan below min_speed_ratio (capped at penalty_mm); a
          terminated episode counts as penalty_mm (the env's path_error_limit_mm)
      interior:
        required: false
        margin: 0.096345
        margins:
          kp_1: 0.118845
          kp_2: 0.330679
          kp_3: 0.096345
          kd_1: 0.404743
          kd_2: 0.392019
          kd_3: 0.316038
          gamma: 0.212319
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 60
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the
          preset's tuned constant gains (best-fixed-gains), sigma = 1/6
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
        batched: true
        wall_time_s: 73.2
        seconds_per_trial: 1.22
        optuna: 5.1.0
        cpu_count: 2
  wide:
    best-fixed-gains:
      baseline: best-fixed-gains
      preset: wide
      env_id: IRB140/CircleTracking-v1
      base_controller: orbital
      env_kwargs:
        action_mode: gains
        base_controller: orbital
        speed_scale: 0.9975539126431436
      action:
      - -0.5932181417757264
      - 0.1868255020057481
      - -0.27320928271074574
      - -0.8051072929511289
      - -0.0006031231048195806
      - -0.47912081254944394
      values:
        kp_exponent:
        - -0.5932181417757264
        - 0.1868255020057481
        - -0.27320928271074574
        kd_exponent:
        - -0.8051072929511289
        - -0.0006031231048195806
        - -0.47912081254944394
        speed_scale: 0.9975539126431436
      effective_gains:
        kp:
        - 48.265208
        - 543.726479
        - 117.209621
        kd:
        - 5.364438
        - 49.916459
        - 13.244972
      training:
        objective_mm_mean: 81.542855
        path_error_rms_mm_mean: 55.360883
        path_speed_ratio_mean: 0.918026
        termination_rate: 0.5625
        start_objective_mm_mean: 99.786784
        start_path_error_rms_mm_mean: 45.036909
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
          episode scores 100 mm (the env''s termination bound path_error_limit_mm)'
      interior:
        required: true
        margin: 0.097446
        margins:
          kp_exponent_1: 0.203391
          kp_exponent_2: 0.406587
          kp_exponent_3: 0.363395
          kd_exponent_1: 0.097446
          kd_exponent_2: 0.499698
          kd_exponent_3: 0.26044
          speed_scale: 0.163072
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 150
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the
          preset's tuned best-fixed-gains (earlier tuning) values, sigma = 1/6
        patience: 50
        trials_run: 57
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
        wall_time_s: 368.7
        seconds_per_trial: 6.468
        optuna: 5.1.0
        cpu_count: 2
    computed-torque:
      baseline: computed-torque
      preset: wide
      env_id: IRB140/CircleTracking-v1
      base_controller: computed-torque
      env_kwargs:
        action_mode: gains
        base_controller: computed-torque
        kp:
        - 585.6464613431997
        - 865.8717615690525
        - 1073.6607432978412
        kd:
        - 5.952626990734702
        - 2.9864353912625727
        - 21.93621634296516
        speed_scale: 0.9982134077366283
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 585.6464613431997
        - 865.8717615690525
        - 1073.6607432978412
        kd:
        - 5.952626990734702
        - 2.9864353912625727
        - 21.93621634296516
        speed_scale: 0.9982134077366283
      effective_gains:
        kp:
        - 585.646461
        - 865.871762
        - 1073.660743
        kd:
        - 5.952627
        - 2.986435
        - 21.936216
      training:
        objective_mm_mean: 18.897891
        path_error_rms_mm_mean: 18.386029
        path_speed_ratio_mean: 0.995408
        termination_rate: 0.0
        start_objective_mm_mean: 100.0
        start_path_error_rms_mm_mean: 45.54296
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
          episode scores 100 mm (the env''s termination bound path_error_limit_mm)'
      interior:
        required: false
        margin: 0.027515
        margins:
          kp_1: 0.427479
          kp_2: 0.480479
          kp_3: 0.490366
          kd_1: 0.134264
          kd_2: 0.027515
          kd_3: 0.336123
          speed_scale: 0.119106
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 150
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the
          preset's tuned computed-torque (earlier tuning) values, sigma = 1/6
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
        wall_time_s: 530.4
        seconds_per_trial: 3.536
        optuna: 5.1.0
        cpu_count: 2
    orbital-computed-torque:
      baseline: orbital-computed-torque
      preset: wide
      env_id: IRB140/CircleTracking-v1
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
        path_error_rms_mm_mean: 55.309501
        path_speed_ratio_mean: 0.287463
        termination_rate: 0.75
        start_objective_mm_mean: 100.0
        start_path_error_rms_mm_mean: 55.309501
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
          episode scores 100 mm (the env''s termination bound path_error_limit_mm)'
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
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the
          preset's tuned orbital-computed-torque (earlier tuning) values, sigma =
          1/6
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
        wall_time_s: 165.6
        seconds_per_trial: 1.104
        optuna: 5.1.0
        cpu_count: 2
    pid:
      baseline: pid
      preset: wide
      env_id: IRB140/CircleTracking-v1
      base_controller: pid
      env_kwargs:
        action_mode: gains
        base_controller: pid
        kp:
        - 2461.3398734259913
        - 5252.01962936202
        - 3905.72402921669
        kd:
        - 75.11108765279724
        - 106.14072257742927
        - 8.309559990739238
        speed_scale: 0.9976331089746899
        controller_options:
          ki:
          - 36.664500902114916
          - 16.510458288058516
          - 220.1697854017246
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 2461.3398734259913
        - 5252.01962936202
        - 3905.72402921669
        kd:
        - 75.11108765279724
        - 106.14072257742927
        - 8.309559990739238
        ki:
        - 36.664500902114916
        - 16.510458288058516
        - 220.1697854017246
        speed_scale: 0.9976331089746899
      effective_gains:
        kp:
        - 2461.339873
        - 5252.019629
        - 3905.724029
        kd:
        - 75.111088
        - 106.140723
        - 8.30956
      training:
        objective_mm_mean: 13.508381
        path_error_rms_mm_mean: 13.508381
        path_speed_ratio_mean: 0.994579
        termination_rate: 0.0
        start_objective_mm_mean: 70.080731
        start_path_error_rms_mm_mean: 46.814306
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
          episode scores 100 mm (the env''s termination bound path_error_limit_mm)'
      interior:
        required: false
        margin: 0.157793
        margins:
          kp_1: 0.444047
          kp_2: 0.367517
          kp_3: 0.397423
          kd_1: 0.492805
          kd_2: 0.467739
          kd_3: 0.241601
          ki_1: 0.427374
          ki_2: 0.369627
          ki_3: 0.442874
          speed_scale: 0.157793
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 150
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the
          preset's tuned pid (earlier tuning) values, sigma = 1/6
        patience: 50
        trials_run: 82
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
        wall_time_s: 191.5
        seconds_per_trial: 2.335
        optuna: 5.1.0
        cpu_count: 2
    orbital-pid:
      baseline: orbital-pid
      preset: wide
      env_id: IRB140/CircleTracking-v1
      base_controller: orbital-pid
      env_kwargs:
        action_mode: gains
        base_controller: orbital-pid
        kp:
        - 56.467361011085046
        - 1723.9452288836426
        - 378.6554230199562
        kd:
        - 10.042952924151392
        - 164.01216875020742
        - 75.86136861266061
        speed_scale: 0.9946980807580607
        controller_options:
          ki:
          - 39.21540456319088
          - 0.7383094755122753
          - 93.21474030456406
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 56.467361011085046
        - 1723.9452288836426
        - 378.6554230199562
        kd:
        - 10.042952924151392
        - 164.01216875020742
        - 75.86136861266061
        ki:
        - 39.21540456319088
        - 0.7383094755122753
        - 93.21474030456406
        speed_scale: 0.9946980807580607
      effective_gains:
        kp:
        - 56.467361
        - 1723.945229
        - 378.655423
        kd:
        - 10.042953
        - 164.012169
        - 75.861369
      training:
        objective_mm_mean: 86.079176
        path_error_rms_mm_mean: 45.282179
        path_speed_ratio_mean: 0.931217
        termination_rate: 0.375
        start_objective_mm_mean: 100.0
        start_path_error_rms_mm_mean: 45.950623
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
          episode scores 100 mm (the env''s termination bound path_error_limit_mm)'
      interior:
        required: false
        margin: 0.144706
        margins:
          kp_1: 0.174795
          kp_2: 0.480003
          kp_3: 0.366946
          kd_1: 0.26322
          kd_2: 0.418084
          kd_3: 0.493939
          ki_1: 0.432243
          ki_2: 0.144706
          ki_3: 0.494914
          speed_scale: 0.353461
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 150
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the
          preset's tuned orbital-pid (earlier tuning) values, sigma = 1/6
        patience: 50
        trials_run: 116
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
        wall_time_s: 166.7
        seconds_per_trial: 1.437
        optuna: 5.1.0
        cpu_count: 2
    adaptive:
      baseline: adaptive
      preset: wide
      env_id: IRB140/CircleTracking-v1
      base_controller: adaptive
      env_kwargs:
        action_mode: gains
        base_controller: adaptive
        kp:
        - 3134.6485546812523
        - 3177.227000070408
        - 2340.7445297964337
        kd:
        - 62.47685369672937
        - 21.756073381810364
        - 7.476577189009668
        speed_scale: 0.999117389683427
        controller_options:
          gamma: 0.00047500886903833686
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 3134.6485546812523
        - 3177.227000070408
        - 2340.7445297964337
        kd:
        - 62.47685369672937
        - 21.756073381810364
        - 7.476577189009668
        gamma: 0.00047500886903833686
        speed_scale: 0.999117389683427
      effective_gains:
        kp:
        - 3134.648555
        - 3177.227
        - 2340.74453
        kd:
        - 62.476854
        - 21.756073
        - 7.476577
      training:
        objective_mm_mean: 13.443029
        path_error_rms_mm_mean: 13.443029
        path_speed_ratio_mean: 0.997459
        termination_rate: 0.0
        start_objective_mm_mean: 64.243788
        start_path_error_rms_mm_mean: 45.476448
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
          episode scores 100 mm (the env''s termination bound path_error_limit_mm)'
      interior:
        required: false
        margin: 0.058841
        margins:
          kp_1: 0.41963
          kp_2: 0.418268
          kp_3: 0.449119
          kd_1: 0.47179
          kd_2: 0.351423
          kd_3: 0.229548
          gamma: 0.27945
          speed_scale: 0.058841
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 150
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the
          preset's tuned adaptive (earlier tuning) values, sigma = 1/6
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
        wall_time_s: 418.6
        seconds_per_trial: 2.791
        optuna: 5.1.0
        cpu_count: 2
    orbital-adaptive:
      baseline: orbital-adaptive
      preset: wide
      env_id: IRB140/CircleTracking-v1
      base_controller: orbital-adaptive
      env_kwargs:
        action_mode: gains
        base_controller: orbital-adaptive
        kp:
        - 22.962727504883322
        - 1661.687093614231
        - 76.97825818317881
        kd:
        - 22.53825520181499
        - 104.87423117755841
        - 12.42018974765729
        speed_scale: 0.9997199926396542
        controller_options:
          gamma: 0.006234184447698134
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 22.962727504883322
        - 1661.687093614231
        - 76.97825818317881
        kd:
        - 22.53825520181499
        - 104.87423117755841
        - 12.42018974765729
        gamma: 0.006234184447698134
        speed_scale: 0.9997199926396542
      effective_gains:
        kp:
        - 22.962728
        - 1661.687094
        - 76.978258
        kd:
        - 22.538255
        - 104.874231
        - 12.42019
      training:
        objective_mm_mean: 75.04952
        path_error_rms_mm_mean: 41.515754
        path_speed_ratio_mean: 0.983813
        termination_rate: 0.25
        start_objective_mm_mean: 97.024322
        start_path_error_rms_mm_mean: 43.06136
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
          episode scores 100 mm (the env''s termination bound path_error_limit_mm)'
      interior:
        required: false
        margin: 0.018667
        margins:
          kp_1: 0.083939
          kp_2: 0.483717
          kp_3: 0.206083
          kd_1: 0.355454
          kd_2: 0.469108
          kd_3: 0.287461
          gamma: 0.465797
          speed_scale: 0.018667
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 150
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the
          preset's tuned orbital-adaptive (earlier tuning) values, sigma = 1/6
        patience: 50
        trials_run: 90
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
        wall_time_s: 192.7
        seconds_per_trial: 2.142
        optuna: 5.1.0
        cpu_count: 2
    spong:
      baseline: spong
      preset: wide
      env_id: IRB140/CircleTracking-v1
      base_controller: spong
      env_kwargs:
        action_mode: gains
        base_controller: spong
        kp:
        - 1558.8254475539175
        - 12968.629758735304
        - 3310.655818178727
        kd:
        - 2.572913707435833
        - 13.824365405341888
        - 4.481908497019708
        speed_scale: 0.9950826225705327
        controller_options:
          ki:
          - 297.94418477000147
          - 0.42897710609805334
          - 15.743286745375196
          smoothing_s: 0.0057261570264071655
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 1558.8254475539175
        - 12968.629758735304
        - 3310.655818178727
        kd:
        - 2.572913707435833
        - 13.824365405341888
        - 4.481908497019708
        ki:
        - 297.94418477000147
        - 0.42897710609805334
        - 15.743286745375196
        smoothing_s: 0.0057261570264071655
        speed_scale: 0.9950826225705327
      effective_gains:
        kp:
        - 1558.825448
        - 12968.629759
        - 3310.655818
        kd:
        - 2.572914
        - 13.824365
        - 4.481908
      training:
        objective_mm_mean: 14.8568
        path_error_rms_mm_mean: 14.8568
        path_speed_ratio_mean: 0.994202
        termination_rate: 0.0
        start_objective_mm_mean: 47.052919
        start_path_error_rms_mm_mean: 34.216618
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
          episode scores 100 mm (the env''s termination bound path_error_limit_mm)'
      interior:
        required: false
        margin: 0.115468
        margins:
          kp_1: 0.428108
          kp_2: 0.121409
          kp_3: 0.319069
          kd_1: 0.311101
          kd_2: 0.445492
          kd_3: 0.391447
          ki_1: 0.365701
          ki_2: 0.115468
          ki_3: 0.401141
          smoothing_s: 0.41749
          speed_scale: 0.327825
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 150
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the
          start values (speed_scale at its range's centre), sigma = 1/6
        patience: 50
        trials_run: 86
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
        wall_time_s: 216.6
        seconds_per_trial: 2.518
        optuna: 5.1.0
        cpu_count: 2
    oracle:
      baseline: oracle
      preset: wide
      env_id: IRB140/CircleTracking-v1
      base_controller: spong
      env_kwargs:
        action_mode: gains
        base_controller: spong
        kp:
        - 2715.754178491323
        - 2306.317022319415
        - 1567.9928347334132
        kd:
        - 2.848275649766829
        - 8.857651903997807
        - 3.671244278141667
        speed_scale: 0.9944311945018756
        controller_options:
          oracle: true
          ki:
          - 40.36746628348028
          - 0.7067942432633709
          - 4.003459555255732
          smoothing_s: 0.006200852302682705
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 2715.754178491323
        - 2306.317022319415
        - 1567.9928347334132
        kd:
        - 2.848275649766829
        - 8.857651903997807
        - 3.671244278141667
        ki:
        - 40.36746628348028
        - 0.7067942432633709
        - 4.003459555255732
        smoothing_s: 0.006200852302682705
        speed_scale: 0.9944311945018756
      effective_gains:
        kp:
        - 2715.754178
        - 2306.317022
        - 1567.992835
        kd:
        - 2.848276
        - 8.857652
        - 3.671244
      training:
        objective_mm_mean: 2.030051
        path_error_rms_mm_mean: 2.030051
        path_speed_ratio_mean: 0.994084
        termination_rate: 0.0
        start_objective_mm_mean: 4.144497
        start_path_error_rms_mm_mean: 4.144497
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
          episode scores 100 mm (the env''s termination bound path_error_limit_mm)'
      interior:
        required: false
        margin: 0.155062
        margins:
          kp_1: 0.347744
          kp_2: 0.371401
          kp_3: 0.427259
          kd_1: 0.32582
          kd_2: 0.490066
          kd_3: 0.362564
          ki_1: 0.475803
          ki_2: 0.155062
          ki_3: 0.292569
          smoothing_s: 0.390905
          speed_scale: 0.371254
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 150
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the
          start values (speed_scale at its range's centre), sigma = 1/6
        patience: 50
        trials_run: 54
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
        wall_time_s: 246.9
        seconds_per_trial: 4.572
        optuna: 5.1.0
        cpu_count: 2
    deflection:
      baseline: deflection
      preset: wide
      env_id: IRB140/CircleTracking-v1
      base_controller: deflection
      env_kwargs:
        action_mode: gains
        base_controller: deflection
        kp:
        - 3119.7972467491795
        - 4632.902899938809
        - 3444.14780633223
        kd:
        - 62.43898577050022
        - 9.286079858274933
        - 2.033208927077143
        speed_scale: 0.9937807630254626
        controller_options:
          ki:
          - 2.957120539231642
          - 0.22441100379345186
          - 8.151811817377148
          smoothing_s: 0.004253187114800502
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 3119.7972467491795
        - 4632.902899938809
        - 3444.14780633223
        kd:
        - 62.43898577050022
        - 9.286079858274933
        - 2.033208927077143
        ki:
        - 2.957120539231642
        - 0.22441100379345186
        - 8.151811817377148
        smoothing_s: 0.004253187114800502
        speed_scale: 0.9937807630254626
      effective_gains:
        kp:
        - 3119.797247
        - 4632.9029
        - 3444.147806
        kd:
        - 62.438986
        - 9.28608
        - 2.033209
      training:
        objective_mm_mean: 11.086804
        path_error_rms_mm_mean: 9.240695
        path_speed_ratio_mean: 0.992208
        termination_rate: 0.0
        start_objective_mm_mean: 47.011502
        start_path_error_rms_mm_mean: 34.243132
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
          episode scores 100 mm (the env''s termination bound path_error_limit_mm)'
      interior:
        required: false
        margin: 0.064093
        margins:
          kp_1: 0.327665
          kp_2: 0.270423
          kp_3: 0.313346
          kd_1: 0.227222
          kd_2: 0.496904
          kd_3: 0.27702
          ki_1: 0.268548
          ki_2: 0.064093
          ki_3: 0.348952
          smoothing_s: 0.483244
          speed_scale: 0.414616
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 150
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the
          start values (speed_scale at its range's centre), sigma = 1/6
        patience: 50
        trials_run: 78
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
        wall_time_s: 311.6
        seconds_per_trial: 3.994
        optuna: 5.1.0
        cpu_count: 2
    orbital-spong:
      baseline: orbital-spong
      preset: wide
      env_id: IRB140/CircleTracking-v1
      base_controller: orbital-spong
      env_kwargs:
        action_mode: gains
        base_controller: orbital-spong
        kp:
        - 503.1964378219369
        - 795.1747956888714
        - 85.54686893005702
        kd:
        - 21.255387160982703
        - 10.975503344523508
        - 18.212070190946402
        speed_scale: 0.9933623390485896
        controller_options:
          ki:
          - 46.876210709953384
          - 0.24487197316704212
          - 38.71957834874259
          smoothing_s: 0.0037003832012668042
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 503.1964378219369
        - 795.1747956888714
        - 85.54686893005702
        kd:
        - 21.255387160982703
        - 10.975503344523508
        - 18.212070190946402
        ki:
        - 46.876210709953384
        - 0.24487197316704212
        - 38.71957834874259
        smoothing_s: 0.0037003832012668042
        speed_scale: 0.9933623390485896
      effective_gains:
        kp:
        - 503.196438
        - 795.174796
        - 85.546869
        kd:
        - 21.255387
        - 10.975503
        - 18.21207
      training:
        objective_mm_mean: 90.955308
        path_error_rms_mm_mean: 40.529311
        path_speed_ratio_mean: 0.913425
        termination_rate: 0.5
        start_objective_mm_mean: 100.0
        start_path_error_rms_mm_mean: 34.864479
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
          episode scores 100 mm (the env''s termination bound path_error_limit_mm)'
      interior:
        required: false
        margin: 0.071012
        margins:
          kp_1: 0.408205
          kp_2: 0.474447
          kp_3: 0.151694
          kd_1: 0.383217
          kd_2: 0.478899
          kd_3: 0.405587
          ki_1: 0.487656
          ki_2: 0.071012
          ki_3: 0.472498
          smoothing_s: 0.436767
          speed_scale: 0.442511
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 150
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the
          start values (speed_scale at its range's centre), sigma = 1/6
        patience: 50
        trials_run: 70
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
        wall_time_s: 279.7
        seconds_per_trial: 3.996
        optuna: 5.1.0
        cpu_count: 2
    spong-adaptive:
      baseline: spong-adaptive
      preset: wide
      env_id: IRB140/CircleTracking-v1
      base_controller: spong-adaptive
      env_kwargs:
        action_mode: gains
        base_controller: spong-adaptive
        kp:
        - 1217.3292026421707
        - 3454.7532808461983
        - 3407.840862734127
        kd:
        - 39.28694150568022
        - 48.0665761842138
        - 2.9560946456051895
        speed_scale: 0.9934705526849518
        controller_options:
          ki:
          - 62.059505363479
          - 7.889297919692904
          - 18.894391568812477
          smoothing_s: 0.006462225020138419
          adaptation_rate: 1.6083560059923583
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 1217.3292026421707
        - 3454.7532808461983
        - 3407.840862734127
        kd:
        - 39.28694150568022
        - 48.0665761842138
        - 2.9560946456051895
        ki:
        - 62.059505363479
        - 7.889297919692904
        - 18.894391568812477
        smoothing_s: 0.006462225020138419
        adaptation_rate: 1.6083560059923583
        speed_scale: 0.9934705526849518
      effective_gains:
        kp:
        - 1217.329203
        - 3454.753281
        - 3407.840863
        kd:
        - 39.286942
        - 48.066576
        - 2.956095
      training:
        objective_mm_mean: 4.873657
        path_error_rms_mm_mean: 4.873657
        path_speed_ratio_mean: 0.993209
        termination_rate: 0.0
        start_objective_mm_mean: 17.944519
        start_path_error_rms_mm_mean: 17.944519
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
          episode scores 100 mm (the env''s termination bound path_error_limit_mm)'
      interior:
        required: false
        margin: 0.265093
        margins:
          kp_1: 0.463904
          kp_2: 0.312901
          kp_3: 0.314881
          kd_1: 0.294291
          kd_2: 0.265093
          kd_3: 0.331199
          ki_1: 0.490096
          ki_2: 0.346357
          ki_3: 0.415608
          smoothing_s: 0.377123
          adaptation_rate: 0.365457
          speed_scale: 0.435296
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
        wall_time_s: 598.3
        seconds_per_trial: 3.989
        optuna: 5.1.0
        cpu_count: 2
