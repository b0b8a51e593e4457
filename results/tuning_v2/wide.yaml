# Tuned analytic baselines of IRB140/CircleTracking-v2 (irb140_agents/baselines/tuning.py): per preset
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
