# Tuned analytic baselines of IRB140/CircleTracking-v1 (agents/tuning.py): per preset
# and baseline, the gains minimising the mean RMS path error on the training
# robots. Regenerate: python scripts/tune_baselines.py (see the README).
format: 1
env_id: IRB140/CircleTracking-v1
presets:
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
      - 0.566865994457751
      - 0.36881337148007787
      - 0.1520020490877707
      - -0.22230233377145747
      - -0.18535243656671208
      - -0.5662847424214816
      values:
        kp_exponent:
        - 0.566865994457751
        - 0.36881337148007787
        - 0.1520020490877707
        kd_exponent:
        - -0.22230233377145747
        - -0.18535243656671208
        - -0.5662847424214816
      effective_gains:
        kp:
        - 2641.204271
        - 1158.999701
        - 470.417067
        kd:
        - 26.995497
        - 29.907729
        - 10.401483
      training:
        path_error_rms_mm_mean: 2.033694
        termination_rate: 0.0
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
        objective: mean over robots of the RMS path error [mm]; a terminated episode
          counts as penalty_mm (the env's path_error_limit_mm)
      interior:
        required: true
        margin: 0.216567
        margins:
          kp_exponent_1: 0.216567
          kp_exponent_2: 0.315593
          kp_exponent_3: 0.423999
          kd_exponent_1: 0.388849
          kd_exponent_2: 0.407324
          kd_exponent_3: 0.216858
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
        wall_time_s: 63.7
        seconds_per_trial: 1.061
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
        - 2564.738911536243
        - 1103.5535272561137
        - 3330.6541510974525
        kd:
        - 25.430051811146534
        - 30.487917031965058
        - 25.568466633953022
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 2564.738911536243
        - 1103.5535272561137
        - 3330.6541510974525
        kd:
        - 25.430051811146534
        - 30.487917031965058
        - 25.568466633953022
      effective_gains:
        kp:
        - 2564.738912
        - 1103.553527
        - 3330.654151
        kd:
        - 25.430052
        - 30.487917
        - 25.568467
      training:
        path_error_rms_mm_mean: 22.30074
        termination_rate: 0.0
        start_path_error_rms_mm_mean: 100.0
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
        objective: mean over robots of the RMS path error [mm]; a terminated episode
          counts as penalty_mm (the env's path_error_limit_mm)
      interior:
        required: false
        margin: 0.336919
        margins:
          kp_1: 0.372338
          kp_2: 0.486644
          kp_3: 0.336919
          kd_1: 0.358996
          kd_2: 0.38707
          kd_3: 0.359836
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
        wall_time_s: 36.6
        seconds_per_trial: 0.611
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
        - 5987.74922688872
        - 2032.2417494428732
        - 1744.123822599153
        kd:
        - 4.246992469973491
        - 2.5982407747725773
        - 8.05057255250244
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 5987.74922688872
        - 2032.2417494428732
        - 1744.123822599153
        kd:
        - 4.246992469973491
        - 2.5982407747725773
        - 8.05057255250244
      effective_gains:
        kp:
        - 5987.749227
        - 2032.241749
        - 1744.123823
        kd:
        - 4.246992
        - 2.598241
        - 8.050573
      training:
        path_error_rms_mm_mean: 6.121659
        termination_rate: 0.0
        start_path_error_rms_mm_mean: 55.960686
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
        objective: mean over robots of the RMS path error [mm]; a terminated episode
          counts as penalty_mm (the env's path_error_limit_mm)
      interior:
        required: false
        margin: 0.005965
        margins:
          kp_1: 0.257417
          kp_2: 0.403881
          kp_3: 0.424604
          kd_1: 0.082012
          kd_2: 0.005965
          kd_3: 0.180989
        at_bound:
        - kd_2
        ok: false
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
        wall_time_s: 37.7
        seconds_per_trial: 0.628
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
        - 4804.65716742838
        - 311.9501600819505
        - 1010.345372549875
        kd:
        - 22.726834289045538
        - 32.36236188786235
        - 4.538452640324127
        controller_options:
          ki:
          - 290.26678168121754
          - 554.3855138015283
          - 255.3767885851252
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 4804.65716742838
        - 311.9501600819505
        - 1010.345372549875
        kd:
        - 22.726834289045538
        - 32.36236188786235
        - 4.538452640324127
        ki:
        - 290.26678168121754
        - 554.3855138015283
        - 255.3767885851252
      effective_gains:
        kp:
        - 4804.657167
        - 311.95016
        - 1010.345373
        kd:
        - 22.726834
        - 32.362362
        - 4.538453
      training:
        path_error_rms_mm_mean: 3.238335
        termination_rate: 0.0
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
        objective: mean over robots of the RMS path error [mm]; a terminated episode
          counts as penalty_mm (the env's path_error_limit_mm)
      interior:
        required: false
        margin: 0.17259
        margins:
          kp_1: 0.376507
          kp_2: 0.347378
          kp_3: 0.466044
          kd_1: 0.356404
          kd_2: 0.396734
          kd_3: 0.17259
          ki_1: 0.422867
          ki_2: 0.376031
          ki_3: 0.432136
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
        wall_time_s: 39.2
        seconds_per_trial: 0.653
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
        - 2641.204271
        - 1158.999701
        - 470.417067
        kd:
        - 26.995497
        - 29.907729
        - 10.401483
        controller_options:
          ki:
          - 300.0
          - 300.0
          - 300.0
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 2641.204271
        - 1158.999701
        - 470.417067
        kd:
        - 26.995497
        - 29.907729
        - 10.401483
        ki:
        - 300.0
        - 300.0
        - 300.0
      effective_gains:
        kp:
        - 2641.204271
        - 1158.999701
        - 470.417067
        kd:
        - 26.995497
        - 29.907729
        - 10.401483
      training:
        path_error_rms_mm_mean: 2.078267
        termination_rate: 0.0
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
        objective: mean over robots of the RMS path error [mm]; a terminated episode
          counts as penalty_mm (the env's path_error_limit_mm)
      interior:
        required: false
        margin: 0.267222
        margins:
          kp_1: 0.436925
          kp_2: 0.479904
          kp_3: 0.388856
          kd_1: 0.376044
          kd_2: 0.387733
          kd_3: 0.267222
          ki_1: 0.42048
          ki_2: 0.42048
          ki_3: 0.42048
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
        wall_time_s: 43.3
        seconds_per_trial: 0.722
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
        - 6439.349147462268
        - 4902.35121402339
        - 1135.2823698126617
        kd:
        - 13.883695212047254
        - 13.608687739065083
        - 6.332832259741903
        controller_options:
          gamma: 4.248636418442313e-05
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 6439.349147462268
        - 4902.35121402339
        - 1135.2823698126617
        kd:
        - 13.883695212047254
        - 13.608687739065083
        - 6.332832259741903
        gamma: 4.248636418442313e-05
      effective_gains:
        kp:
        - 6439.349147
        - 4902.351214
        - 1135.28237
        kd:
        - 13.883695
        - 13.608688
        - 6.332832
      training:
        path_error_rms_mm_mean: 3.302952
        termination_rate: 0.0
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
        objective: mean over robots of the RMS path error [mm]; a terminated episode
          counts as penalty_mm (the env's path_error_limit_mm)
      interior:
        required: false
        margin: 0.104708
        margins:
          kp_1: 0.346937
          kp_2: 0.374474
          kp_3: 0.477817
          kd_1: 0.300171
          kd_2: 0.297888
          kd_3: 0.210604
          gamma: 0.104708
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
        wall_time_s: 67.6
        seconds_per_trial: 1.126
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
        - 1965.9836279804058
        - 1996.447354675802
        - 234.60953339361524
        kd:
        - 24.040113237487276
        - 11.157814461603953
        - 3.146281718799381
        controller_options:
          gamma: 0.00024360593281450577
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 1965.9836279804058
        - 1996.447354675802
        - 234.60953339361524
        kd:
        - 24.040113237487276
        - 11.157814461603953
        - 3.146281718799381
        gamma: 0.00024360593281450577
      effective_gains:
        kp:
        - 1965.983628
        - 1996.447355
        - 234.609533
        kd:
        - 24.040113
        - 11.157814
        - 3.146282
      training:
        path_error_rms_mm_mean: 2.74312
        termination_rate: 0.0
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
        objective: mean over robots of the RMS path error [mm]; a terminated episode
          counts as penalty_mm (the env's path_error_limit_mm)
      interior:
        required: false
        margin: 0.130787
        margins:
          kp_1: 0.466737
          kp_2: 0.465184
          kp_3: 0.318609
          kd_1: 0.362814
          kd_2: 0.275231
          kd_3: 0.130787
          gamma: 0.231115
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
        wall_time_s: 56.3
        seconds_per_trial: 0.939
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
      action:
      - 0.7135812614537538
      - 0.8941790475975597
      - 0.45805515354785054
      - -0.3081763336318786
      - -0.6003038572478208
      - -0.7814887903220634
      values:
        kp_exponent:
        - 0.7135812614537538
        - 0.8941790475975597
        - 0.45805515354785054
        kd_exponent:
        - -0.3081763336318786
        - -0.6003038572478208
        - -0.7814887903220634
      effective_gains:
        kp:
        - 4861.790017
        - 10303.583501
        - 1679.848364
        kd:
        - 21.275938
        - 9.465252
        - 5.727482
      training:
        path_error_rms_mm_mean: 13.440752
        termination_rate: 0.0
        start_path_error_rms_mm_mean: 81.567642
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
        objective: mean over robots of the RMS path error [mm]; a terminated episode
          counts as penalty_mm (the env's path_error_limit_mm)
      interior:
        required: true
        margin: 0.05291
        margins:
          kp_exponent_1: 0.143209
          kp_exponent_2: 0.05291
          kp_exponent_3: 0.270972
          kd_exponent_1: 0.345912
          kd_exponent_2: 0.199848
          kd_exponent_3: 0.109256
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
        wall_time_s: 70.0
        seconds_per_trial: 1.166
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
        - 673.860258812779
        - 813.6595186401236
        - 1564.723238622792
        kd:
        - 56.144824466062545
        - 17.25976677424162
        - 53.576980489573906
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 673.860258812779
        - 813.6595186401236
        - 1564.723238622792
        kd:
        - 56.144824466062545
        - 17.25976677424162
        - 53.576980489573906
      effective_gains:
        kp:
        - 673.860259
        - 813.659519
        - 1564.723239
        kd:
        - 56.144824
        - 17.259767
        - 53.57698
      training:
        path_error_rms_mm_mean: 33.872079
        termination_rate: 0.0
        start_path_error_rms_mm_mean: 100.0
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
        objective: mean over robots of the RMS path error [mm]; a terminated episode
          counts as penalty_mm (the env's path_error_limit_mm)
      interior:
        required: false
        margin: 0.299017
        margins:
          kp_1: 0.446497
          kp_2: 0.472049
          kp_3: 0.439316
          kd_1: 0.481569
          kd_2: 0.299017
          kd_3: 0.474324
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
        seconds_per_trial: 0.649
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
        - 5802.916396396691
        - 1892.0325291570741
        - 1449.915973138918
        kd:
        - 16.21887605115805
        - 6.91732951073016
        - 51.16729092562391
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 5802.916396396691
        - 1892.0325291570741
        - 1449.915973138918
        kd:
        - 16.21887605115805
        - 6.91732951073016
        - 51.16729092562391
      effective_gains:
        kp:
        - 5802.916396
        - 1892.032529
        - 1449.915973
        kd:
        - 16.218876
        - 6.91733
        - 51.167291
      training:
        path_error_rms_mm_mean: 21.052531
        termination_rate: 0.0
        start_path_error_rms_mm_mean: 75.453351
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
        objective: mean over robots of the RMS path error [mm]; a terminated episode
          counts as penalty_mm (the env's path_error_limit_mm)
      interior:
        required: false
        margin: 0.157509
        margins:
          kp_1: 0.261667
          kp_2: 0.413571
          kp_3: 0.449645
          kd_1: 0.28939
          kd_2: 0.157509
          kd_3: 0.467202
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
        wall_time_s: 37.5
        seconds_per_trial: 0.625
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
        - 2424.7043046720605
        - 6474.292789733472
        - 2181.21925930604
        kd:
        - 2.015870626977346
        - 8.429025400101093
        - 2.136778138125309
        controller_options:
          ki:
          - 45.55215239683796
          - 198.7236478954226
          - 640.6018729291179
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 2424.7043046720605
        - 6474.292789733472
        - 2181.21925930604
        kd:
        - 2.015870626977346
        - 8.429025400101093
        - 2.136778138125309
        ki:
        - 45.55215239683796
        - 198.7236478954226
        - 640.6018729291179
      effective_gains:
        kp:
        - 2424.704305
        - 6474.29279
        - 2181.219259
        kd:
        - 2.015871
        - 8.429025
        - 2.136778
      training:
        path_error_rms_mm_mean: 13.858199
        termination_rate: 0.0
        start_path_error_rms_mm_mean: 73.145749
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
        objective: mean over robots of the RMS path error [mm]; a terminated episode
          counts as penalty_mm (the env's path_error_limit_mm)
      interior:
        required: false
        margin: 0.079992
        margins:
          kp_1: 0.445561
          kp_2: 0.346391
          kp_3: 0.456247
          kd_1: 0.079992
          kd_2: 0.24323
          kd_3: 0.086638
          ki_1: 0.443085
          ki_2: 0.450292
          ki_3: 0.365569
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
        wall_time_s: 47.1
        seconds_per_trial: 0.786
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
        - 9667.080946929134
        - 5941.152798941891
        - 1177.7763712640028
        kd:
        - 90.70567170115682
        - 25.58145887178317
        - 12.892955749562258
        controller_options:
          ki:
          - 4.632334235712442
          - 3.280910415268639
          - 9.273281670382326
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 9667.080946929134
        - 5941.152798941891
        - 1177.7763712640028
        kd:
        - 90.70567170115682
        - 25.58145887178317
        - 12.892955749562258
        ki:
        - 4.632334235712442
        - 3.280910415268639
        - 9.273281670382326
      effective_gains:
        kp:
        - 9667.080947
        - 5941.152799
        - 1177.776371
        kd:
        - 90.705672
        - 25.581459
        - 12.892956
      training:
        path_error_rms_mm_mean: 11.26496
        termination_rate: 0.0
        start_path_error_rms_mm_mean: 75.860661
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
        objective: mean over robots of the RMS path error [mm]; a terminated episode
          counts as penalty_mm (the env's path_error_limit_mm)
      interior:
        required: false
        margin: 0.252666
        margins:
          kp_1: 0.305912
          kp_2: 0.355068
          kp_3: 0.481527
          kd_1: 0.48567
          kd_2: 0.369905
          kd_3: 0.291724
          ki_1: 0.277633
          ki_2: 0.252666
          ki_3: 0.327872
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
        wall_time_s: 48.1
        seconds_per_trial: 0.801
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
        - 1890.2751054203031
        - 2460.2716366687023
        - 3078.03670058105
        kd:
        - 12.918867917976094
        - 33.819609746367476
        - 3.813433784348993
        controller_options:
          gamma: 0.0008944299811380242
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 1890.2751054203031
        - 2460.2716366687023
        - 3078.03670058105
        kd:
        - 12.918867917976094
        - 33.819609746367476
        - 3.813433784348993
        gamma: 0.0008944299811380242
      effective_gains:
        kp:
        - 1890.275105
        - 2460.271637
        - 3078.036701
        kd:
        - 12.918868
        - 33.81961
        - 3.813434
      training:
        path_error_rms_mm_mean: 14.859952
        termination_rate: 0.0
        start_path_error_rms_mm_mean: 61.658172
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
        objective: mean over robots of the RMS path error [mm]; a terminated episode
          counts as penalty_mm (the env's path_error_limit_mm)
      interior:
        required: false
        margin: 0.15273
        margins:
          kp_1: 0.470702
          kp_2: 0.444091
          kp_3: 0.42147
          kd_1: 0.291953
          kd_2: 0.401759
          kd_3: 0.15273
          gamma: 0.325258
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
        wall_time_s: 73.4
        seconds_per_trial: 1.223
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
        - 6050.16344138826
        - 15684.751521718095
        - 1970.7397147889083
        kd:
        - 110.84980347008776
        - 12.89562659028402
        - 3.6872756592049436
        controller_options:
          gamma: 1.7742859525468636e-05
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 6050.16344138826
        - 15684.751521718095
        - 1970.7397147889083
        kd:
        - 110.84980347008776
        - 12.89562659028402
        - 3.6872756592049436
        gamma: 1.7742859525468636e-05
      effective_gains:
        kp:
        - 6050.163441
        - 15684.751522
        - 1970.739715
        kd:
        - 110.849803
        - 12.895627
        - 3.687276
      training:
        path_error_rms_mm_mean: 14.651877
        termination_rate: 0.0
        start_path_error_rms_mm_mean: 61.67482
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
        objective: mean over robots of the RMS path error [mm]; a terminated episode
          counts as penalty_mm (the env's path_error_limit_mm)
      interior:
        required: false
        margin: 0.041504
        margins:
          kp_1: 0.353232
          kp_2: 0.257044
          kp_3: 0.466493
          kd_1: 0.462786
          kd_2: 0.291747
          kd_3: 0.148891
          gamma: 0.041504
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
        wall_time_s: 52.3
        seconds_per_trial: 0.872
        optuna: 5.1.0
        cpu_count: 2
  paper:
    best-fixed-gains:
      baseline: best-fixed-gains
      preset: paper
      env_id: IRB140/CircleTracking-v1
      base_controller: orbital
      env_kwargs:
        action_mode: gains
        base_controller: orbital
      action:
      - 0.5754401815203032
      - 0.6268878085701841
      - 0.2011938731464713
      - -0.26767401935646284
      - -0.12180769242433165
      - -0.9495448793711581
      values:
        kp_exponent:
        - 0.5754401815203032
        - 0.6268878085701841
        - 0.2011938731464713
        kd_exponent:
        - -0.26767401935646284
        - -0.12180769242433165
        - -0.9495448793711581
      effective_gains:
        kp:
        - 2737.086465
        - 3390.097556
        - 577.208006
        kd:
        - 23.804461
        - 35.669656
        - 3.594215
      training:
        path_error_rms_mm_mean: 3.351582
        termination_rate: 0.0
        start_path_error_rms_mm_mean: 24.471533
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
        objective: mean over robots of the RMS path error [mm]; a terminated episode
          counts as penalty_mm (the env's path_error_limit_mm)
      interior:
        required: true
        margin: 0.025228
        margins:
          kp_exponent_1: 0.21228
          kp_exponent_2: 0.186556
          kp_exponent_3: 0.399403
          kd_exponent_1: 0.366163
          kd_exponent_2: 0.439096
          kd_exponent_3: 0.025228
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
        wall_time_s: 27.3
        seconds_per_trial: 0.455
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
        - 864.2014514560102
        - 2160.258483767427
        - 5104.849895455824
        kd:
        - 18.915547836360748
        - 27.557453078574746
        - 40.48850496170628
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 864.2014514560102
        - 2160.258483767427
        - 5104.849895455824
        kd:
        - 18.915547836360748
        - 27.557453078574746
        - 40.48850496170628
      effective_gains:
        kp:
        - 864.201451
        - 2160.258484
        - 5104.849895
        kd:
        - 18.915548
        - 27.557453
        - 40.488505
      training:
        path_error_rms_mm_mean: 18.504297
        termination_rate: 0.0
        start_path_error_rms_mm_mean: 100.0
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
        objective: mean over robots of the RMS path error [mm]; a terminated episode
          counts as penalty_mm (the env's path_error_limit_mm)
      interior:
        required: false
        margin: 0.27904
        margins:
          kp_1: 0.480218
          kp_2: 0.395601
          kp_3: 0.27904
          kd_1: 0.313194
          kd_2: 0.37143
          kd_3: 0.430974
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
        wall_time_s: 39.9
        seconds_per_trial: 0.665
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
        - 1915.2002830061695
        - 1347.711542985317
        - 2159.8743324533984
        kd:
        - 35.23176841102932
        - 35.253694562839414
        - 35.690952552192556
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 1915.2002830061695
        - 1347.711542985317
        - 2159.8743324533984
        kd:
        - 35.23176841102932
        - 35.253694562839414
        - 35.690952552192556
      effective_gains:
        kp:
        - 1915.200283
        - 1347.711543
        - 2159.874332
        kd:
        - 35.231768
        - 35.253695
        - 35.690953
      training:
        path_error_rms_mm_mean: 15.252566
        termination_rate: 0.0
        start_path_error_rms_mm_mean: 50.693635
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
        objective: mean over robots of the RMS path error [mm]; a terminated episode
          counts as penalty_mm (the env's path_error_limit_mm)
      interior:
        required: false
        margin: 0.395625
        margins:
          kp_1: 0.411921
          kp_2: 0.459553
          kp_3: 0.395625
          kd_1: 0.409451
          kd_2: 0.409548
          kd_3: 0.411455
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
        wall_time_s: 48.1
        seconds_per_trial: 0.801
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
        - 6642.07079444378
        - 2777.061317444028
        - 1075.060209233256
        kd:
        - 14.260041239145606
        - 45.95909828783038
        - 1.0997924075472545
        controller_options:
          ki:
          - 34.05195754463756
          - 529.50336539561
          - 41.77579182135322
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 6642.07079444378
        - 2777.061317444028
        - 1075.060209233256
        kd:
        - 14.260041239145606
        - 45.95909828783038
        - 1.0997924075472545
        ki:
        - 34.05195754463756
        - 529.50336539561
        - 41.77579182135322
      effective_gains:
        kp:
        - 6642.070794
        - 2777.061317
        - 1075.060209
        kd:
        - 14.260041
        - 45.959098
        - 1.099792
      training:
        path_error_rms_mm_mean: 3.686429
        termination_rate: 0.0
        start_path_error_rms_mm_mean: 22.804822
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
        objective: mean over robots of the RMS path error [mm]; a terminated episode
          counts as penalty_mm (the env's path_error_limit_mm)
      interior:
        required: false
        margin: 0.010854
        margins:
          kp_1: 0.343808
          kp_2: 0.43186
          kp_3: 0.472313
          kd_1: 0.303223
          kd_2: 0.436756
          kd_3: 0.010854
          ki_1: 0.422024
          ki_2: 0.379355
          ki_3: 0.436821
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
        wall_time_s: 49.6
        seconds_per_trial: 0.827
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
        - 4881.814507233783
        - 6128.3845665455665
        - 798.4357879410152
        kd:
        - 27.95445242496228
        - 35.24500595455949
        - 2.7878079944969736
        controller_options:
          ki:
          - 483.7234537559921
          - 361.44155387628314
          - 13.52651555635552
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 4881.814507233783
        - 6128.3845665455665
        - 798.4357879410152
        kd:
        - 27.95445242496228
        - 35.24500595455949
        - 2.7878079944969736
        ki:
        - 483.7234537559921
        - 361.44155387628314
        - 13.52651555635552
      effective_gains:
        kp:
        - 4881.814507
        - 6128.384567
        - 798.435788
        kd:
        - 27.954452
        - 35.245006
        - 2.787808
      training:
        path_error_rms_mm_mean: 3.123707
        termination_rate: 0.0
        start_path_error_rms_mm_mean: 24.686331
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
        objective: mean over robots of the RMS path error [mm]; a terminated episode
          counts as penalty_mm (the env's path_error_limit_mm)
      interior:
        required: false
        margin: 0.116984
        margins:
          kp_1: 0.374898
          kp_2: 0.351935
          kp_3: 0.442275
          kd_1: 0.380027
          kd_2: 0.40647
          kd_3: 0.116984
          ki_1: 0.3859
          ki_2: 0.406994
          ki_3: 0.355198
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
        wall_time_s: 37.5
        seconds_per_trial: 0.625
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
        - 1902.01368863518
        - 1390.5600410910254
        - 121.67237109659374
        kd:
        - 51.830950704346996
        - 12.21352883506096
        - 9.878094531737284
        controller_options:
          gamma: 0.0011940137706387111
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 1902.01368863518
        - 1390.5600410910254
        - 121.67237109659374
        kd:
        - 51.830950704346996
        - 12.21352883506096
        - 9.878094531737284
        gamma: 0.0011940137706387111
      effective_gains:
        kp:
        - 1902.013689
        - 1390.560041
        - 121.672371
        kd:
        - 51.830951
        - 12.213529
        - 9.878095
      training:
        path_error_rms_mm_mean: 4.786414
        termination_rate: 0.0
        start_path_error_rms_mm_mean: 20.485469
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
        objective: mean over robots of the RMS path error [mm]; a terminated episode
          counts as penalty_mm (the env's path_error_limit_mm)
      interior:
        required: false
        margin: 0.25231
        margins:
          kp_1: 0.470077
          kp_2: 0.498297
          kp_3: 0.25231
          kd_1: 0.450475
          kd_2: 0.285546
          kd_3: 0.261331
          gamma: 0.346168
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
        wall_time_s: 70.0
        seconds_per_trial: 1.166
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
        - 2037.3536562999018
        - 5839.648873014765
        - 287.86902189226714
        kd:
        - 21.19842201821102
        - 13.307443154819211
        - 1.0871923693894916
        controller_options:
          gamma: 0.00024360593281450577
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 2037.3536562999018
        - 5839.648873014765
        - 287.86902189226714
        kd:
        - 21.19842201821102
        - 13.307443154819211
        - 1.0871923693894916
        gamma: 0.00024360593281450577
      effective_gains:
        kp:
        - 2037.353656
        - 5839.648873
        - 287.869022
        kd:
        - 21.198422
        - 13.307443
        - 1.087192
      training:
        path_error_rms_mm_mean: 6.43688
        termination_rate: 0.0
        start_path_error_rms_mm_mean: 19.362355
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
        objective: mean over robots of the RMS path error [mm]; a terminated episode
          counts as penalty_mm (the env's path_error_limit_mm)
      interior:
        required: false
        margin: 0.009539
        margins:
          kp_1: 0.463136
          kp_2: 0.356808
          kp_3: 0.339266
          kd_1: 0.348461
          kd_2: 0.295334
          kd_3: 0.009539
          gamma: 0.231115
        at_bound:
        - kd_3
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
          gamma:
            low: 1.0e-05
            high: 10.0
            unit: '1'
            scale: log
            values: 1
            target: option
        batched: true
        wall_time_s: 63.7
        seconds_per_trial: 1.061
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
      action:
      - -0.03390048913336752
      - 0.7660102882175182
      - 0.136760249992121
      - -0.07223590437417715
      - 0.001184089711389058
      - -0.30665610062500503
      values:
        kp_exponent:
        - -0.03390048913336752
        - 0.7660102882175182
        - 0.136760249992121
        kd_exponent:
        - -0.07223590437417715
        - 0.001184089711389058
        - -0.30665610062500503
      effective_gains:
        kp:
        - 227.572486
        - 6046.33832
        - 441.523306
        kd:
        - 40.925058
        - 50.246832
        - 21.365806
      training:
        path_error_rms_mm_mean: 18.317023
        termination_rate: 0.0
        start_path_error_rms_mm_mean: 82.366991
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
        objective: mean over robots of the RMS path error [mm]; a terminated episode
          counts as penalty_mm (the env's path_error_limit_mm)
      interior:
        required: true
        margin: 0.116995
        margins:
          kp_exponent_1: 0.48305
          kp_exponent_2: 0.116995
          kp_exponent_3: 0.43162
          kd_exponent_1: 0.463882
          kd_exponent_2: 0.499408
          kd_exponent_3: 0.346672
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
        wall_time_s: 40.2
        seconds_per_trial: 0.67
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
        - 1902.6222046686964
        - 805.2667634838372
        - 2044.6475106330502
        kd:
        - 29.618997167677527
        - 30.893068648339572
        - 58.379485168075725
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 1902.6222046686964
        - 805.2667634838372
        - 2044.6475106330502
        kd:
        - 29.618997167677527
        - 30.893068648339572
        - 58.379485168075725
      effective_gains:
        kp:
        - 1902.622205
        - 805.266763
        - 2044.647511
        kd:
        - 29.618997
        - 30.893069
        - 58.379485
      training:
        path_error_rms_mm_mean: 31.062683
        termination_rate: 0.0
        start_path_error_rms_mm_mean: 100.0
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
        objective: mean over robots of the RMS path error [mm]; a terminated episode
          counts as penalty_mm (the env's path_error_limit_mm)
      interior:
        required: false
        margin: 0.382595
        margins:
          kp_1: 0.412815
          kp_2: 0.470644
          kp_3: 0.403057
          kd_1: 0.382595
          kd_2: 0.389113
          kd_3: 0.48761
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
        wall_time_s: 40.9
        seconds_per_trial: 0.682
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
        - 498.20428675053853
        - 1881.2905148628327
        - 2968.0209766708567
        kd:
        - 14.549388377657694
        - 3.765244573360904
        - 6.294993509171046
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 498.20428675053853
        - 1881.2905148628327
        - 2968.0209766708567
        kd:
        - 14.549388377657694
        - 3.765244573360904
        - 6.294993509171046
      effective_gains:
        kp:
        - 498.204287
        - 1881.290515
        - 2968.020977
        kd:
        - 14.549388
        - 3.765245
        - 6.294994
      training:
        path_error_rms_mm_mean: 10.435065
        termination_rate: 0.0
        start_path_error_rms_mm_mean: 72.630785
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
        objective: mean over robots of the RMS path error [mm]; a terminated episode
          counts as penalty_mm (the env's path_error_limit_mm)
      interior:
        required: false
        margin: 0.063379
        margins:
          kp_1: 0.405561
          kp_2: 0.414343
          kp_3: 0.352544
          kd_1: 0.272579
          kd_2: 0.063379
          kd_3: 0.142919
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
        wall_time_s: 49.4
        seconds_per_trial: 0.824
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
        - 3294.5885292453495
        - 14607.974881296877
        - 13261.541417743589
        kd:
        - 47.95553723446436
        - 73.34800718656885
        - 5.818790389258122
        controller_options:
          ki:
          - 5.8948322049103155
          - 4.944653855017056
          - 335.2008829396757
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 3294.5885292453495
        - 14607.974881296877
        - 13261.541417743589
        kd:
        - 47.95553723446436
        - 73.34800718656885
        - 5.818790389258122
        ki:
        - 5.8948322049103155
        - 4.944653855017056
        - 335.2008829396757
      effective_gains:
        kp:
        - 3294.588529
        - 14607.974881
        - 13261.541418
        kd:
        - 47.955537
        - 73.348007
        - 5.81879
      training:
        path_error_rms_mm_mean: 14.24838
        termination_rate: 0.0
        start_path_error_rms_mm_mean: 67.31227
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
        objective: mean over robots of the RMS path error [mm]; a terminated episode
          counts as penalty_mm (the env's path_error_limit_mm)
      interior:
        required: false
        margin: 0.200945
        margins:
          kp_1: 0.414605
          kp_2: 0.264225
          kp_3: 0.273989
          kd_1: 0.441608
          kd_2: 0.490095
          kd_3: 0.200945
          ki_1: 0.295079
          ki_2: 0.282356
          ki_3: 0.412449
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
        wall_time_s: 51.8
        seconds_per_trial: 0.863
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
        - 22100.20563838717
        - 14181.008897858828
        - 19826.17090924742
        kd:
        - 15.726423444688258
        - 33.99307840293931
        - 5.720729190387261
        controller_options:
          ki:
          - 1187.742199698222
          - 5789.826974903322
          - 27.287371250403943
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 22100.20563838717
        - 14181.008897858828
        - 19826.17090924742
        kd:
        - 15.726423444688258
        - 33.99307840293931
        - 5.720729190387261
        ki:
        - 1187.742199698222
        - 5789.826974903322
        - 27.287371250403943
      effective_gains:
        kp:
        - 22100.205638
        - 14181.008898
        - 19826.170909
        kd:
        - 15.726423
        - 33.993078
        - 5.720729
      training:
        path_error_rms_mm_mean: 11.19889
        termination_rate: 0.0
        start_path_error_rms_mm_mean: 76.46975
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
        objective: mean over robots of the RMS path error [mm]; a terminated episode
          counts as penalty_mm (the env's path_error_limit_mm)
      interior:
        required: false
        margin: 0.199006
        margins:
          kp_1: 0.22242
          kp_2: 0.26722
          kp_3: 0.233384
          kd_1: 0.314391
          kd_2: 0.402343
          kd_3: 0.199006
          ki_1: 0.32088
          ki_2: 0.206222
          ki_3: 0.405994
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
        wall_time_s: 43.3
        seconds_per_trial: 0.722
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
        - 2078.9907701265533
        - 2158.1625970354175
        - 3641.7530656485224
        kd:
        - 57.58062047839642
        - 8.439997849181646
        - 4.7337346252732155
        controller_options:
          gamma: 0.00013851943108930697
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 2078.9907701265533
        - 2158.1625970354175
        - 3641.7530656485224
        kd:
        - 57.58062047839642
        - 8.439997849181646
        - 4.7337346252732155
        gamma: 0.00013851943108930697
      effective_gains:
        kp:
        - 2078.99077
        - 2158.162597
        - 3641.753066
        kd:
        - 57.58062
        - 8.439998
        - 4.733735
      training:
        path_error_rms_mm_mean: 13.966405
        termination_rate: 0.0
        start_path_error_rms_mm_mean: 61.390041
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
        objective: mean over robots of the RMS path error [mm]; a terminated episode
          counts as penalty_mm (the env's path_error_limit_mm)
      interior:
        required: false
        margin: 0.177397
        margins:
          kp_1: 0.461094
          kp_2: 0.45732
          kp_3: 0.404489
          kd_1: 0.462478
          kd_2: 0.243378
          kd_3: 0.177397
          gamma: 0.190252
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
        wall_time_s: 82.0
        seconds_per_trial: 1.366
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
        - 16002.298196908656
        - 5978.0679809298845
        - 763.4805201762236
        kd:
        - 19.528308105498077
        - 78.16956873290229
        - 6.778325404403204
        controller_options:
          gamma: 0.00041024509733137804
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 16002.298196908656
        - 5978.0679809298845
        - 763.4805201762236
        kd:
        - 19.528308105498077
        - 78.16956873290229
        - 6.778325404403204
        gamma: 0.00041024509733137804
      effective_gains:
        kp:
        - 16002.298197
        - 5978.067981
        - 763.48052
        kd:
        - 19.528308
        - 78.169569
        - 6.778325
      training:
        path_error_rms_mm_mean: 10.691736
        termination_rate: 0.0
        start_path_error_rms_mm_mean: 52.200586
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
        objective: mean over robots of the RMS path error [mm]; a terminated episode
          counts as penalty_mm (the env's path_error_limit_mm)
      interior:
        required: false
        margin: 0.218361
        margins:
          kp_1: 0.25502
          kp_2: 0.354443
          kp_3: 0.437755
          kd_1: 0.339097
          kd_2: 0.497359
          kd_3: 0.218361
          gamma: 0.268841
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
        wall_time_s: 71.9
        seconds_per_trial: 1.198
        optuna: 5.1.0
        cpu_count: 2
