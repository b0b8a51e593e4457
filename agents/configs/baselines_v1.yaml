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
        - 836.6542600998771
        - 27.69832429476853
        - 169.40889646573015
        kd:
        - 32.977606848522
        - 16.046586336469154
        - 12.440454202782913
        controller_options:
          ki:
          - 13.958493144825717
          - 161.48798092718295
          - 57.977465138817784
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 836.6542600998771
        - 27.69832429476853
        - 169.40889646573015
        kd:
        - 32.977606848522
        - 16.046586336469154
        - 12.440454202782913
        ki:
        - 13.958493144825717
        - 161.48798092718295
        - 57.977465138817784
      effective_gains:
        kp:
        - 836.65426
        - 27.698324
        - 169.408896
        kd:
        - 32.977607
        - 16.046586
        - 12.440454
      training:
        path_error_rms_mm_mean: 2.514729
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
        margin: 0.102872
        margins:
          kp_1: 0.446997
          kp_2: 0.102872
          kp_3: 0.285731
          kd_1: 0.398883
          kd_2: 0.316691
          kd_3: 0.287647
          ki_1: 0.357473
          ki_2: 0.46531
          ki_3: 0.460543
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 60
        start: trial 0 = the start values; CMA-ES from the box centre, sigma = 1/6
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
        wall_time_s: 43.2
        seconds_per_trial: 0.72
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
        - 1871.2346673116958
        - 1146.6676393866967
        - 265.37776394775176
        kd:
        - 50.961464989134264
        - 4.526510142129021
        - 11.976913519210198
        controller_options:
          ki:
          - 3726.6947237572813
          - 1.2375331429455871
          - 65.71841001752142
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 1871.2346673116958
        - 1146.6676393866967
        - 265.37776394775176
        kd:
        - 50.961464989134264
        - 4.526510142129021
        - 11.976913519210198
        ki:
        - 3726.6947237572813
        - 1.2375331429455871
        - 65.71841001752142
      effective_gains:
        kp:
        - 1871.234667
        - 1146.667639
        - 265.377764
        kd:
        - 50.961465
        - 4.52651
        - 11.976914
      training:
        path_error_rms_mm_mean: 2.67054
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
        margin: 0.172289
        margins:
          kp_1: 0.471725
          kp_2: 0.478824
          kp_3: 0.331052
          kd_1: 0.448545
          kd_2: 0.172289
          kd_3: 0.283314
          ki_1: 0.238113
          ki_2: 0.182093
          ki_3: 0.469615
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 60
        start: trial 0 = the start values; CMA-ES from the box centre, sigma = 1/6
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
        wall_time_s: 40.0
        seconds_per_trial: 0.667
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
        - 265.96251706108023
        - 213.3229131475265
        - 2242.321323808447
        kd:
        - 19.609237711683896
        - 45.26555251110376
        - 5.276111299207763
        controller_options:
          gamma: 0.00019971906606524966
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 265.96251706108023
        - 213.3229131475265
        - 2242.321323808447
        kd:
        - 19.609237711683896
        - 45.26555251110376
        - 5.276111299207763
        gamma: 0.00019971906606524966
      effective_gains:
        kp:
        - 265.962517
        - 213.322913
        - 2242.321324
        kd:
        - 19.609238
        - 45.265553
        - 5.276111
      training:
        path_error_rms_mm_mean: 4.123988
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
        margin: 0.189774
        margins:
          kp_1: 0.331274
          kp_2: 0.309004
          kp_3: 0.453457
          kd_1: 0.339569
          kd_2: 0.435021
          kd_3: 0.189774
          gamma: 0.216737
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 60
        start: trial 0 = the start values; CMA-ES from the box centre, sigma = 1/6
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
        wall_time_s: 68.1
        seconds_per_trial: 1.134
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
        - 1579.4627848101175
        - 498.9357768552733
        - 147.26839220539554
        kd:
        - 56.9088843536169
        - 30.04071315590283
        - 23.680291478496784
        controller_options:
          gamma: 0.014861268726598313
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 1579.4627848101175
        - 498.9357768552733
        - 147.26839220539554
        kd:
        - 56.9088843536169
        - 30.04071315590283
        - 23.680291478496784
        gamma: 0.014861268726598313
      effective_gains:
        kp:
        - 1579.462785
        - 498.935777
        - 147.268392
        kd:
        - 56.908884
        - 30.040713
        - 23.680291
      training:
        path_error_rms_mm_mean: 3.000088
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
        margin: 0.271588
        margins:
          kp_1: 0.488841
          kp_2: 0.3948
          kp_3: 0.271588
          kd_1: 0.46114
          kd_2: 0.38824
          kd_3: 0.361094
          gamma: 0.471324
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 60
        start: trial 0 = the start values; CMA-ES from the box centre, sigma = 1/6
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
        wall_time_s: 54.1
        seconds_per_trial: 0.902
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
        - 8470.586702646628
        - 3871.2937562056036
        - 3626.7220623679004
        kd:
        - 2.6920443008564092
        - 40.63321653658246
        - 3.3961357650195105
        controller_options:
          ki:
          - 231.22681856476763
          - 3.0170336718292603
          - 243.53808627547667
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 8470.586702646628
        - 3871.2937562056036
        - 3626.7220623679004
        kd:
        - 2.6920443008564092
        - 40.63321653658246
        - 3.3961357650195105
        ki:
        - 231.22681856476763
        - 3.0170336718292603
        - 243.53808627547667
      effective_gains:
        kp:
        - 8470.586703
        - 3871.293756
        - 3626.722062
        kd:
        - 2.692044
        - 40.633217
        - 3.396136
      training:
        path_error_rms_mm_mean: 14.530764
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
        margin: 0.112996
        margins:
          kp_1: 0.319253
          kp_2: 0.398317
          kp_3: 0.404907
          kd_1: 0.112996
          kd_2: 0.422702
          kd_3: 0.139506
          ki_1: 0.439327
          ki_2: 0.246597
          ki_3: 0.435572
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 60
        start: trial 0 = the start values; CMA-ES from the box centre, sigma = 1/6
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
        wall_time_s: 46.8
        seconds_per_trial: 0.779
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
        - 7365.808008156706
        - 5121.509126689967
        - 20947.056038933635
        kd:
        - 5.513251935561775
        - 25.594292430213102
        - 41.32446829704466
        controller_options:
          ki:
          - 49.242290576066274
          - 25.165357829088073
          - 2.3081225167065775
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 7365.808008156706
        - 5121.509126689967
        - 20947.056038933635
        kd:
        - 5.513251935561775
        - 25.594292430213102
        - 41.32446829704466
        ki:
        - 49.242290576066274
        - 25.165357829088073
        - 2.3081225167065775
      effective_gains:
        kp:
        - 7365.808008
        - 5121.509127
        - 20947.056039
        kd:
        - 5.513252
        - 25.594292
        - 41.324468
      training:
        path_error_rms_mm_mean: 13.60789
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
        margin: 0.194791
        margins:
          kp_1: 0.333364
          kp_2: 0.370058
          kp_3: 0.227831
          kd_1: 0.194791
          kd_2: 0.369962
          kd_3: 0.424627
          ki_1: 0.448723
          ki_2: 0.400134
          ki_3: 0.22721
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 60
        start: trial 0 = the start values; CMA-ES from the box centre, sigma = 1/6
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
      preset: industrial
      env_id: IRB140/CircleTracking-v1
      base_controller: adaptive
      env_kwargs:
        action_mode: gains
        base_controller: adaptive
        kp:
        - 4808.157922275229
        - 8765.971705671014
        - 1548.2901658747112
        kd:
        - 14.215905155015774
        - 77.59833392385353
        - 4.236228932611512
        controller_options:
          gamma: 0.00014810191217885587
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 4808.157922275229
        - 8765.971705671014
        - 1548.2901658747112
        kd:
        - 14.215905155015774
        - 77.59833392385353
        - 4.236228932611512
        gamma: 0.00014810191217885587
      effective_gains:
        kp:
        - 4808.157922
        - 8765.971706
        - 1548.290166
        kd:
        - 14.215905
        - 77.598334
        - 4.236229
      training:
        path_error_rms_mm_mean: 17.428542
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
        margin: 0.164727
        margins:
          kp_1: 0.376433
          kp_2: 0.315792
          kp_3: 0.490854
          kd_1: 0.302869
          kd_2: 0.496522
          kd_3: 0.164727
          gamma: 0.195093
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 60
        start: trial 0 = the start values; CMA-ES from the box centre, sigma = 1/6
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
        wall_time_s: 64.6
        seconds_per_trial: 1.077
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
        - 1932.5877748888172
        - 3657.213418007362
        - 1912.3537212989672
        kd:
        - 64.9122057564259
        - 42.84173439040703
        - 23.04118345169893
        controller_options:
          gamma: 0.00043639490022781904
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 1932.5877748888172
        - 3657.213418007362
        - 1912.3537212989672
        kd:
        - 64.9122057564259
        - 42.84173439040703
        - 23.04118345169893
        gamma: 0.00043639490022781904
      effective_gains:
        kp:
        - 1932.587775
        - 3657.213418
        - 1912.353721
        kd:
        - 64.912206
        - 42.841734
        - 23.041183
      training:
        path_error_rms_mm_mean: 13.700131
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
        margin: 0.273313
        margins:
          kp_1: 0.468467
          kp_2: 0.404061
          kp_3: 0.46953
          kd_1: 0.476154
          kd_2: 0.428741
          kd_3: 0.357972
          gamma: 0.273313
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 60
        start: trial 0 = the start values; CMA-ES from the box centre, sigma = 1/6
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
        wall_time_s: 53.5
        seconds_per_trial: 0.892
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
        wall_time_s: 39.0
        seconds_per_trial: 0.65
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
