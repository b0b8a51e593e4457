# Tuned analytic baselines of IRB140/CircleTracking-v2 (agents/tuning.py): per preset
# and baseline, the values minimising the benchmark's score (irb140_env.envs.score)
# on the training robots, at the budget each entry's `search` records.
# Regenerate: python scripts/tune_baselines.py (docs/bar.md).
format: 1
env_id: IRB140/CircleTracking-v2
presets:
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
