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
