# Tuned analytic baselines of IRB140/CircleTracking-v2 (irb140_agents/baselines/tuning.py): per preset
# and baseline, the values minimising the benchmark's score (irb140_env.envs.score)
# on the training robots, at the budget each entry's `search` records.
# Regenerate: python scripts/tune_baselines.py (docs/bar.md).
format: 1
env_id: IRB140/CircleTracking-v2
presets:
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
