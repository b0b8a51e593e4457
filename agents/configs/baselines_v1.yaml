# Tuned analytic baselines of IRB140/CircleTracking-v1 (agents/tuning.py): per preset
# and baseline, the gains minimising the mean RMS path error on the training
# robots. Regenerate: python scripts/tune_baselines.py (see the README).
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
      action:
      - -0.15575380954842943
      - 0.18299123552451757
      - -0.33133758660639034
      - -0.16610848100085296
      - -0.5867552309423651
      - -0.28718174254204165
      values:
        kp_exponent:
        - -0.15575380954842943
        - 0.18299123552451757
        - -0.33133758660639034
        kd_exponent:
        - -0.16610848100085296
        - -0.5867552309423651
        - -0.28718174254204165
      effective_gains:
        kp:
        - 162.328112
        - 535.124845
        - 99.763065
        kd:
        - 31.546812
        - 9.827574
        - 22.551152
      training:
        objective_mm_mean: 31.585641
        path_error_rms_mm_mean: 9.000798
        path_speed_ratio_mean: 0.99317
        termination_rate: 0.0
        start_objective_mm_mean: 100.0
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
        min_speed_ratio: 0.99
        objective: mean over robots of the RMS path error [mm], plus penalty_mm for every 1
          % of speed/plan below min_speed_ratio (capped at penalty_mm); a terminated episode
          counts as penalty_mm (the env's path_error_limit_mm)
      interior:
        required: true
        margin: 0.206622
        margins:
          kp_exponent_1: 0.422123
          kp_exponent_2: 0.408504
          kp_exponent_3: 0.334331
          kd_exponent_1: 0.416946
          kd_exponent_2: 0.206622
          kd_exponent_3: 0.356409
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
        wall_time_s: 35.5
        seconds_per_trial: 0.592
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
        - 4407.840757262036
        - 694.5014339105937
        - 642.6399296301158
        kd:
        - 62.68256558089128
        - 3.8549982224043604
        - 4.316613148963737
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 4407.840757262036
        - 694.5014339105937
        - 642.6399296301158
        kd:
        - 62.68256558089128
        - 3.8549982224043604
        - 4.316613148963737
      effective_gains:
        kp:
        - 4407.840757
        - 694.501434
        - 642.63993
        kd:
        - 62.682566
        - 3.854998
        - 4.316613
      training:
        objective_mm_mean: 45.108146
        path_error_rms_mm_mean: 15.970847
        path_speed_ratio_mean: 0.99086
        termination_rate: 0.0
        start_objective_mm_mean: 100.0
        start_path_error_rms_mm_mean: 44.160351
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
        objective: mean over robots of the RMS path error [mm], plus penalty_mm for every 1
          % of speed/plan below min_speed_ratio (capped at penalty_mm); a terminated episode
          counts as penalty_mm (the env's path_error_limit_mm)
      interior:
        required: false
        margin: 0.067025
        margins:
          kp_1: 0.298938
          kp_2: 0.450586
          kp_3: 0.440067
          kd_1: 0.498616
          kd_2: 0.067025
          kd_3: 0.084529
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
        wall_time_s: 31.7
        seconds_per_trial: 0.528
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
        path_error_rms_mm_mean: 50.693635
        path_speed_ratio_mean: 0.268101
        termination_rate: 0.0
        start_objective_mm_mean: 100.0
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
        min_speed_ratio: 0.99
        objective: mean over robots of the RMS path error [mm], plus penalty_mm for every 1
          % of speed/plan below min_speed_ratio (capped at penalty_mm); a terminated episode
          counts as penalty_mm (the env's path_error_limit_mm)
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
        wall_time_s: 40.3
        seconds_per_trial: 0.672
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
        - 1947.9026254298335
        - 2467.2236447000128
        - 1053.4902120477177
        kd:
        - 4.709465282367432
        - 8.954012436806973
        - 1.4542418906418353
        controller_options:
          ki:
          - 84.86424236392072
          - 6.724870683512979
          - 632.9368426345566
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 1947.9026254298335
        - 2467.2236447000128
        - 1053.4902120477177
        kd:
        - 4.709465282367432
        - 8.954012436806973
        - 1.4542418906418353
        ki:
        - 84.86424236392072
        - 6.724870683512979
        - 632.9368426345566
      effective_gains:
        kp:
        - 1947.902625
        - 2467.223645
        - 1053.490212
        kd:
        - 4.709465
        - 8.954012
        - 1.454242
      training:
        objective_mm_mean: 4.602618
        path_error_rms_mm_mean: 4.602618
        path_speed_ratio_mean: 1.003298
        termination_rate: 0.0
        start_objective_mm_mean: 43.953712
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
        min_speed_ratio: 0.99
        objective: mean over robots of the RMS path error [mm], plus penalty_mm for every 1
          % of speed/plan below min_speed_ratio (capped at penalty_mm); a terminated episode
          counts as penalty_mm (the env's path_error_limit_mm)
      interior:
        required: false
        margin: 0.04273
        margins:
          kp_1: 0.46767
          kp_2: 0.443806
          kp_3: 0.470267
          kd_1: 0.17681
          kd_2: 0.250124
          kd_3: 0.04273
          ki_1: 0.488121
          ki_2: 0.304614
          ki_3: 0.36644
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 60
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the preset's
          tuned constant gains (best-fixed-gains), sigma = 1/6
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
        wall_time_s: 45.9
        seconds_per_trial: 0.766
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
        - 66.69188536995138
        - 423.43664846527446
        - 11.07669990287755
        kd:
        - 11.915916650465425
        - 9.135868426139579
        - 13.926589677305294
        controller_options:
          ki:
          - 9.468543679203467
          - 2.963990175047258
          - 151.12146378646446
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 66.69188536995138
        - 423.43664846527446
        - 11.07669990287755
        kd:
        - 11.915916650465425
        - 9.135868426139579
        - 13.926589677305294
        ki:
        - 9.468543679203467
        - 2.963990175047258
        - 151.12146378646446
      effective_gains:
        kp:
        - 66.691885
        - 423.436648
        - 11.0767
        kd:
        - 11.915917
        - 9.135868
        - 13.92659
      training:
        objective_mm_mean: 26.052825
        path_error_rms_mm_mean: 15.10569
        path_speed_ratio_mean: 1.009482
        termination_rate: 0.0
        start_objective_mm_mean: 100.0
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
        min_speed_ratio: 0.99
        objective: mean over robots of the RMS path error [mm], plus penalty_mm for every 1
          % of speed/plan below min_speed_ratio (capped at penalty_mm); a terminated episode
          counts as penalty_mm (the env's path_error_limit_mm)
      interior:
        required: false
        margin: 0.010326
        margins:
          kp_1: 0.191599
          kp_2: 0.378232
          kp_3: 0.010326
          kd_1: 0.282732
          kd_2: 0.252418
          kd_3: 0.300523
          ki_1: 0.329381
          ki_2: 0.245313
          ki_3: 0.470112
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 60
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the preset's
          tuned constant gains (best-fixed-gains), sigma = 1/6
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
        wall_time_s: 43.6
        seconds_per_trial: 0.727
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
        - 2646.7248877883058
        - 3661.8679245074186
        - 1029.2011270237017
        kd:
        - 24.580610842085445
        - 40.78370465180977
        - 14.315838567252785
        controller_options:
          gamma: 1.8203041102522975e-05
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 2646.7248877883058
        - 3661.8679245074186
        - 1029.2011270237017
        kd:
        - 24.580610842085445
        - 40.78370465180977
        - 14.315838567252785
        gamma: 1.8203041102522975e-05
      effective_gains:
        kp:
        - 2646.724888
        - 3661.867925
        - 1029.201127
        kd:
        - 24.580611
        - 40.783705
        - 14.315839
      training:
        objective_mm_mean: 3.475385
        path_error_rms_mm_mean: 3.475385
        path_speed_ratio_mean: 0.999866
        termination_rate: 0.0
        start_objective_mm_mean: 26.571717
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
        seeds:
        - 0
        - 15
        robots: 16
        laps: 3
        init: orbit
        penalty_mm: 100.0
        min_speed_ratio: 0.99
        objective: mean over robots of the RMS path error [mm], plus penalty_mm for every 1
          % of speed/plan below min_speed_ratio (capped at penalty_mm); a terminated episode
          counts as penalty_mm (the env's path_error_limit_mm)
      interior:
        required: false
        margin: 0.043357
        margins:
          kp_1: 0.436714
          kp_2: 0.403933
          kp_3: 0.467911
          kd_1: 0.365351
          kd_2: 0.423124
          kd_3: 0.303668
          gamma: 0.043357
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 150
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
        wall_time_s: 4344.1
        seconds_per_trial: 28.961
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
        - 16.594852089484977
        - 668.4460575029716
        - 37.73604067179371
        kd:
        - 15.401696135058492
        - 13.292445081955545
        - 6.658594794200948
        controller_options:
          gamma: 0.0009656642840834105
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 16.594852089484977
        - 668.4460575029716
        - 37.73604067179371
        kd:
        - 15.401696135058492
        - 13.292445081955545
        - 6.658594794200948
        gamma: 0.0009656642840834105
      effective_gains:
        kp:
        - 16.594852
        - 668.446058
        - 37.736041
        kd:
        - 15.401696
        - 13.292445
        - 6.658595
      training:
        objective_mm_mean: 25.064909
        path_error_rms_mm_mean: 14.138809
        path_speed_ratio_mean: 1.001754
        termination_rate: 0.0
        start_objective_mm_mean: 100.0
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
        min_speed_ratio: 0.99
        objective: mean over robots of the RMS path error [mm], plus penalty_mm for every 1
          % of speed/plan below min_speed_ratio (capped at penalty_mm); a terminated episode
          counts as penalty_mm (the env's path_error_limit_mm)
      interior:
        required: false
        margin: 0.051144
        margins:
          kp_1: 0.051144
          kp_2: 0.424332
          kp_3: 0.134097
          kd_1: 0.312011
          kd_2: 0.295205
          kd_3: 0.216328
          gamma: 0.330804
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 60
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the preset's
          tuned constant gains (best-fixed-gains), sigma = 1/6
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
        wall_time_s: 42.9
        seconds_per_trial: 0.715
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
      - 0.2766843836229449
      - -0.010306770025744427
      - -0.2648749733278113
      - -0.13081697768762834
      - 0.054333041554333494
      - -0.36216516099209783
      values:
        kp_exponent:
        - 0.2766843836229449
        - -0.010306770025744427
        - -0.2648749733278113
        kd_exponent:
        - -0.13081697768762834
        - 0.054333041554333494
        - -0.36216516099209783
      effective_gains:
        kp:
        - 790.099494
        - 242.957003
        - 119.949591
        kd:
        - 34.789698
        - 62.676575
        - 18.31807
      training:
        objective_mm_mean: 87.96358
        path_error_rms_mm_mean: 40.366866
        path_speed_ratio_mean: 0.897684
        termination_rate: 0.5
        start_objective_mm_mean: 100.0
        start_path_error_rms_mm_mean: 44.228642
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
        objective: mean over robots of the RMS path error [mm], plus penalty_mm for every 1
          % of speed/plan below min_speed_ratio (capped at penalty_mm); a terminated episode
          counts as penalty_mm (the env's path_error_limit_mm)
      interior:
        required: true
        margin: 0.318917
        margins:
          kp_exponent_1: 0.361658
          kp_exponent_2: 0.494847
          kp_exponent_3: 0.367563
          kd_exponent_1: 0.434592
          kd_exponent_2: 0.472833
          kd_exponent_3: 0.318917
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
        wall_time_s: 38.3
        seconds_per_trial: 0.639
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
        - 731.3654839564333
        - 619.1238188011434
        - 1019.196620642564
        kd:
        - 7.871163614641668
        - 4.112006910546754
        - 27.181317044617934
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 731.3654839564333
        - 619.1238188011434
        - 1019.196620642564
        kd:
        - 7.871163614641668
        - 4.112006910546754
        - 27.181317044617934
      effective_gains:
        kp:
        - 731.365484
        - 619.123819
        - 1019.196621
        kd:
        - 7.871164
        - 4.112007
        - 27.181317
      training:
        objective_mm_mean: 47.27782
        path_error_rms_mm_mean: 17.027248
        path_speed_ratio_mean: 0.986176
        termination_rate: 0.0
        start_objective_mm_mean: 100.0
        start_path_error_rms_mm_mean: 51.418339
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
        objective: mean over robots of the RMS path error [mm], plus penalty_mm for every 1
          % of speed/plan below min_speed_ratio (capped at penalty_mm); a terminated episode
          counts as penalty_mm (the env's path_error_limit_mm)
      interior:
        required: false
        margin: 0.077014
        margins:
          kp_1: 0.457597
          kp_2: 0.435014
          kp_3: 0.497423
          kd_1: 0.177501
          kd_2: 0.077014
          kd_3: 0.369303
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
        wall_time_s: 31.1
        seconds_per_trial: 0.518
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
        path_error_rms_mm_mean: 60.355352
        path_speed_ratio_mean: 0.335064
        termination_rate: 0.375
        start_objective_mm_mean: 100.0
        start_path_error_rms_mm_mean: 60.355352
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
        objective: mean over robots of the RMS path error [mm], plus penalty_mm for every 1
          % of speed/plan below min_speed_ratio (capped at penalty_mm); a terminated episode
          counts as penalty_mm (the env's path_error_limit_mm)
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
        wall_time_s: 43.1
        seconds_per_trial: 0.719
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
        - 2066.9586922972708
        - 556.8574522887184
        - 25.031294684206316
        kd:
        - 6.652598223192559
        - 3.9096530606492927
        - 18.855332093710523
        controller_options:
          ki:
          - 225.9827701919525
          - 14.871117064956529
          - 864.0218741947274
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 2066.9586922972708
        - 556.8574522887184
        - 25.031294684206316
        kd:
        - 6.652598223192559
        - 3.9096530606492927
        - 18.855332093710523
        ki:
        - 225.9827701919525
        - 14.871117064956529
        - 864.0218741947274
      effective_gains:
        kp:
        - 2066.958692
        - 556.857452
        - 25.031295
        kd:
        - 6.652598
        - 3.909653
        - 18.855332
      training:
        objective_mm_mean: 70.747405
        path_error_rms_mm_mean: 40.105194
        path_speed_ratio_mean: 0.952371
        termination_rate: 0.625
        start_objective_mm_mean: 90.743389
        start_path_error_rms_mm_mean: 45.516487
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
        objective: mean over robots of the RMS path error [mm], plus penalty_mm for every 1
          % of speed/plan below min_speed_ratio (capped at penalty_mm); a terminated episode
          counts as penalty_mm (the env's path_error_limit_mm)
      interior:
        required: false
        margin: 0.092648
        margins:
          kp_1: 0.46168
          kp_2: 0.40589
          kp_3: 0.092648
          kd_1: 0.216225
          kd_2: 0.155573
          kd_3: 0.335096
          ki_1: 0.440987
          ki_2: 0.362057
          ki_3: 0.343913
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 60
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the preset's
          tuned constant gains (best-fixed-gains), sigma = 1/6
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
        wall_time_s: 49.4
        seconds_per_trial: 0.824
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
        - 374.44675037785504
        - 169.05975292657175
        - 65.29644527667887
        kd:
        - 14.175207581009328
        - 107.24088950468003
        - 13.17853412116107
        controller_options:
          ki:
          - 46.80814683690973
          - 341.2461564555676
          - 108.88653723045769
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 374.44675037785504
        - 169.05975292657175
        - 65.29644527667887
        kd:
        - 14.175207581009328
        - 107.24088950468003
        - 13.17853412116107
        ki:
        - 46.80814683690973
        - 341.2461564555676
        - 108.88653723045769
      effective_gains:
        kp:
        - 374.44675
        - 169.059753
        - 65.296445
        kd:
        - 14.175208
        - 107.24089
        - 13.178534
      training:
        objective_mm_mean: 84.406878
        path_error_rms_mm_mean: 44.571006
        path_speed_ratio_mean: 0.888779
        termination_rate: 0.5
        start_objective_mm_mean: 100.0
        start_path_error_rms_mm_mean: 44.88334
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
        objective: mean over robots of the RMS path error [mm], plus penalty_mm for every 1
          % of speed/plan below min_speed_ratio (capped at penalty_mm); a terminated episode
          counts as penalty_mm (the env's path_error_limit_mm)
      interior:
        required: false
        margin: 0.189464
        margins:
          kp_1: 0.365817
          kp_2: 0.285522
          kp_3: 0.189464
          kd_1: 0.302542
          kd_2: 0.466562
          kd_3: 0.294223
          ki_1: 0.445054
          ki_2: 0.411155
          ki_3: 0.493838
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 60
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the preset's
          tuned constant gains (best-fixed-gains), sigma = 1/6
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
        wall_time_s: 45.4
        seconds_per_trial: 0.757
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
        - 183.72149677253654
        - 108.97965638388776
        - 146.1597447341276
        kd:
        - 29.698766479637268
        - 37.084980252645266
        - 21.793927514777554
        controller_options:
          gamma: 0.10058849915943759
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 183.72149677253654
        - 108.97965638388776
        - 146.1597447341276
        kd:
        - 29.698766479637268
        - 37.084980252645266
        - 21.793927514777554
        gamma: 0.10058849915943759
      effective_gains:
        kp:
        - 183.721497
        - 108.979656
        - 146.159745
        kd:
        - 29.698766
        - 37.08498
        - 21.793928
      training:
        objective_mm_mean: 19.97732
        path_error_rms_mm_mean: 19.97732
        path_speed_ratio_mean: 1.012405
        termination_rate: 0.0
        start_objective_mm_mean: 75.440643
        start_path_error_rms_mm_mean: 44.295776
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
        objective: mean over robots of the RMS path error [mm], plus penalty_mm for every 1
          % of speed/plan below min_speed_ratio (capped at penalty_mm); a terminated episode
          counts as penalty_mm (the env's path_error_limit_mm)
      interior:
        required: false
        margin: 0.241185
        margins:
          kp_1: 0.29392
          kp_2: 0.241185
          kp_3: 0.270825
          kd_1: 0.386933
          kd_2: 0.412276
          kd_3: 0.351622
          gamma: 0.332909
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 60
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the preset's
          tuned constant gains (best-fixed-gains), sigma = 1/6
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
        wall_time_s: 62.8
        seconds_per_trial: 1.047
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
        - 81.41084103809922
        - 377.32461936702515
        - 32.53733401078142
        kd:
        - 11.465876901190919
        - 23.605409358945302
        - 1.579227172118825
        controller_options:
          gamma: 0.0045985759189089035
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 81.41084103809922
        - 377.32461936702515
        - 32.53733401078142
        kd:
        - 11.465876901190919
        - 23.605409358945302
        - 1.579227172118825
        gamma: 0.0045985759189089035
      effective_gains:
        kp:
        - 81.410841
        - 377.324619
        - 32.537334
        kd:
        - 11.465877
        - 23.605409
        - 1.579227
      training:
        objective_mm_mean: 66.93375
        path_error_rms_mm_mean: 44.008756
        path_speed_ratio_mean: 0.906853
        termination_rate: 0.375
        start_objective_mm_mean: 100.0
        start_path_error_rms_mm_mean: 44.71144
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
        objective: mean over robots of the RMS path error [mm], plus penalty_mm for every 1
          % of speed/plan below min_speed_ratio (capped at penalty_mm); a terminated episode
          counts as penalty_mm (the env's path_error_limit_mm)
      interior:
        required: false
        margin: 0.052137
        margins:
          kp_1: 0.211736
          kp_2: 0.36659
          kp_3: 0.11913
          kd_1: 0.278339
          kd_2: 0.360732
          kd_3: 0.052137
          gamma: 0.443771
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 60
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the preset's
          tuned constant gains (best-fixed-gains), sigma = 1/6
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
        wall_time_s: 49.9
        seconds_per_trial: 0.831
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
        objective: mean over robots of the RMS path error [mm], plus penalty_mm for every 1
          % of speed/plan below min_speed_ratio (capped at penalty_mm); a terminated episode
          counts as penalty_mm (the env's path_error_limit_mm)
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
        objective: mean over robots of the RMS path error [mm], plus penalty_mm for every 1
          % of speed/plan below min_speed_ratio (capped at penalty_mm); a terminated episode
          counts as penalty_mm (the env's path_error_limit_mm)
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
        objective: mean over robots of the RMS path error [mm], plus penalty_mm for every 1
          % of speed/plan below min_speed_ratio (capped at penalty_mm); a terminated episode
          counts as penalty_mm (the env's path_error_limit_mm)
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
        objective: mean over robots of the RMS path error [mm], plus penalty_mm for every 1
          % of speed/plan below min_speed_ratio (capped at penalty_mm); a terminated episode
          counts as penalty_mm (the env's path_error_limit_mm)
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
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the preset's
          tuned constant gains (best-fixed-gains), sigma = 1/6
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
        objective: mean over robots of the RMS path error [mm], plus penalty_mm for every 1
          % of speed/plan below min_speed_ratio (capped at penalty_mm); a terminated episode
          counts as penalty_mm (the env's path_error_limit_mm)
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
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the preset's
          tuned constant gains (best-fixed-gains), sigma = 1/6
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
        objective: mean over robots of the RMS path error [mm], plus penalty_mm for every 1
          % of speed/plan below min_speed_ratio (capped at penalty_mm); a terminated episode
          counts as penalty_mm (the env's path_error_limit_mm)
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
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the preset's
          tuned constant gains (best-fixed-gains), sigma = 1/6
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
        objective: mean over robots of the RMS path error [mm], plus penalty_mm for every 1
          % of speed/plan below min_speed_ratio (capped at penalty_mm); a terminated episode
          counts as penalty_mm (the env's path_error_limit_mm)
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
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the preset's
          tuned constant gains (best-fixed-gains), sigma = 1/6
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
      action:
      - -0.580083350001888
      - 0.34990310564699767
      - 0.08484983590940032
      - -0.9181839465918356
      - 0.012932566610465157
      - -0.4147617608222721
      values:
        kp_exponent:
        - -0.580083350001888
        - 0.34990310564699767
        - 0.08484983590940032
        kd_exponent:
        - -0.9181839465918356
        - 0.012932566610465157
        - -0.4147617608222721
      effective_gains:
        kp:
        - 50.055296
        - 1071.341659
        - 355.790281
        kd:
        - 3.920725
        - 52.762887
        - 15.832412
      training:
        objective_mm_mean: 74.585996
        path_error_rms_mm_mean: 39.038983
        path_speed_ratio_mean: 0.937033
        termination_rate: 0.0
        start_objective_mm_mean: 100.0
        start_path_error_rms_mm_mean: 44.227953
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
        objective: mean over robots of the RMS path error [mm], plus penalty_mm for every 1
          % of speed/plan below min_speed_ratio (capped at penalty_mm); a terminated episode
          counts as penalty_mm (the env's path_error_limit_mm)
      interior:
        required: true
        margin: 0.040908
        margins:
          kp_exponent_1: 0.209958
          kp_exponent_2: 0.325048
          kp_exponent_3: 0.457575
          kd_exponent_1: 0.040908
          kd_exponent_2: 0.493534
          kd_exponent_3: 0.292619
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
        wall_time_s: 45.0
        seconds_per_trial: 0.749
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
        - 1476.9532462987622
        - 1314.567210586327
        - 4150.065110592941
        kd:
        - 6.602652841392186
        - 12.781141169064302
        - 7.96265521734417
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 1476.9532462987622
        - 1314.567210586327
        - 4150.065110592941
        kd:
        - 6.602652841392186
        - 12.781141169064302
        - 7.96265521734417
      effective_gains:
        kp:
        - 1476.953246
        - 1314.567211
        - 4150.065111
        kd:
        - 6.602653
        - 12.781141
        - 7.962655
      training:
        objective_mm_mean: 57.116256
        path_error_rms_mm_mean: 17.480081
        path_speed_ratio_mean: 0.980829
        termination_rate: 0.0
        start_objective_mm_mean: 100.0
        start_path_error_rms_mm_mean: 46.282774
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
        objective: mean over robots of the RMS path error [mm], plus penalty_mm for every 1
          % of speed/plan below min_speed_ratio (capped at penalty_mm); a terminated episode
          counts as penalty_mm (the env's path_error_limit_mm)
      interior:
        required: false
        margin: 0.150303
        margins:
          kp_1: 0.447141
          kp_2: 0.462928
          kp_3: 0.307106
          kd_1: 0.150303
          kd_2: 0.252525
          kd_3: 0.179289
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
        wall_time_s: 41.2
        seconds_per_trial: 0.686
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
        path_error_rms_mm_mean: 56.246556
        path_speed_ratio_mean: 0.275375
        termination_rate: 0.375
        start_objective_mm_mean: 100.0
        start_path_error_rms_mm_mean: 56.246556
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
        objective: mean over robots of the RMS path error [mm], plus penalty_mm for every 1
          % of speed/plan below min_speed_ratio (capped at penalty_mm); a terminated episode
          counts as penalty_mm (the env's path_error_limit_mm)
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
        wall_time_s: 46.9
        seconds_per_trial: 0.782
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
        - 1542.864334337323
        - 2244.4235379437623
        - 2540.9499564196594
        kd:
        - 1.4230489763082235
        - 67.7687868783304
        - 1.6296503752044404
        controller_options:
          ki:
          - 227.34762957264988
          - 842.5047053121269
          - 93.87415395284006
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 1542.864334337323
        - 2244.4235379437623
        - 2540.9499564196594
        kd:
        - 1.4230489763082235
        - 67.7687868783304
        - 1.6296503752044404
        ki:
        - 227.34762957264988
        - 842.5047053121269
        - 93.87415395284006
      effective_gains:
        kp:
        - 1542.864334
        - 2244.423538
        - 2540.949956
        kd:
        - 1.423049
        - 67.768787
        - 1.62965
      training:
        objective_mm_mean: 16.151202
        path_error_rms_mm_mean: 15.760814
        path_speed_ratio_mean: 1.002603
        termination_rate: 0.0
        start_objective_mm_mean: 90.970239
        start_path_error_rms_mm_mean: 45.943524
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
        objective: mean over robots of the RMS path error [mm], plus penalty_mm for every 1
          % of speed/plan below min_speed_ratio (capped at penalty_mm); a terminated episode
          counts as penalty_mm (the env's path_error_limit_mm)
      interior:
        required: false
        margin: 0.040256
        margins:
          kp_1: 0.491208
          kp_2: 0.453362
          kp_3: 0.440833
          kd_1: 0.040256
          kd_2: 0.481068
          kd_3: 0.055724
          ki_1: 0.440552
          ki_2: 0.345738
          ki_3: 0.495424
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 60
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the preset's
          tuned constant gains (best-fixed-gains), sigma = 1/6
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
        wall_time_s: 48.6
        seconds_per_trial: 0.81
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
        - 50.055296
        - 1071.341659
        - 355.790281
        kd:
        - 3.920725
        - 52.762887
        - 15.832412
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
        - 50.055296
        - 1071.341659
        - 355.790281
        kd:
        - 3.920725
        - 52.762887
        - 15.832412
        ki:
        - 300.0
        - 300.0
        - 300.0
      effective_gains:
        kp:
        - 50.055296
        - 1071.341659
        - 355.790281
        kd:
        - 3.920725
        - 52.762887
        - 15.832412
      training:
        objective_mm_mean: 83.001822
        path_error_rms_mm_mean: 35.628348
        path_speed_ratio_mean: 0.89462
        termination_rate: 0.0
        start_objective_mm_mean: 100.0
        start_path_error_rms_mm_mean: 45.245181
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
        objective: mean over robots of the RMS path error [mm], plus penalty_mm for every 1
          % of speed/plan below min_speed_ratio (capped at penalty_mm); a terminated episode
          counts as penalty_mm (the env's path_error_limit_mm)
      interior:
        required: false
        margin: 0.155896
        margins:
          kp_1: 0.162624
          kp_2: 0.471963
          kp_3: 0.360656
          kd_1: 0.155896
          kd_2: 0.452508
          kd_3: 0.315158
          ki_1: 0.42048
          ki_2: 0.42048
          ki_3: 0.42048
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 60
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the preset's
          tuned constant gains (best-fixed-gains), sigma = 1/6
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
        wall_time_s: 51.0
        seconds_per_trial: 0.851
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
        - 87.64477838005017
        - 3098.896853137613
        - 2235.3404966316803
        kd:
        - 55.11313158775517
        - 76.7616361300985
        - 3.764582792504823
        controller_options:
          gamma: 0.006244585620518401
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 87.64477838005017
        - 3098.896853137613
        - 2235.3404966316803
        kd:
        - 55.11313158775517
        - 76.7616361300985
        - 3.764582792504823
        gamma: 0.006244585620518401
      effective_gains:
        kp:
        - 87.644778
        - 3098.896853
        - 2235.340497
        kd:
        - 55.113132
        - 76.761636
        - 3.764583
      training:
        objective_mm_mean: 28.676369
        path_error_rms_mm_mean: 28.676369
        path_speed_ratio_mean: 1.025147
        termination_rate: 0.0
        start_objective_mm_mean: 76.549234
        start_path_error_rms_mm_mean: 44.813827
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
        objective: mean over robots of the RMS path error [mm], plus penalty_mm for every 1
          % of speed/plan below min_speed_ratio (capped at penalty_mm); a terminated episode
          counts as penalty_mm (the env's path_error_limit_mm)
      interior:
        required: false
        margin: 0.151258
        margins:
          kp_1: 0.219186
          kp_2: 0.420788
          kp_3: 0.453772
          kd_1: 0.457481
          kd_2: 0.495285
          kd_3: 0.151258
          gamma: 0.465917
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 60
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the preset's
          tuned constant gains (best-fixed-gains), sigma = 1/6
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
        - 255.75180548170763
        - 244.41347563653076
        - 182.12636856837617
        kd:
        - 5.086322108880359
        - 102.82214926471364
        - 12.874079777523493
        controller_options:
          gamma: 0.0008575531726496255
      action:
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      - 0.0
      values:
        kp:
        - 255.75180548170763
        - 244.41347563653076
        - 182.12636856837617
        kd:
        - 5.086322108880359
        - 102.82214926471364
        - 12.874079777523493
        gamma: 0.0008575531726496255
      effective_gains:
        kp:
        - 255.751805
        - 244.413476
        - 182.126369
        kd:
        - 5.086322
        - 102.822149
        - 12.87408
      training:
        objective_mm_mean: 72.905126
        path_error_rms_mm_mean: 39.182952
        path_speed_ratio_mean: 0.919732
        termination_rate: 0.25
        start_objective_mm_mean: 100.0
        start_path_error_rms_mm_mean: 46.519079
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
        objective: mean over robots of the RMS path error [mm], plus penalty_mm for every 1
          % of speed/plan below min_speed_ratio (capped at penalty_mm); a terminated episode
          counts as penalty_mm (the env's path_error_limit_mm)
      interior:
        required: false
        margin: 0.185594
        margins:
          kp_1: 0.327321
          kp_2: 0.322742
          kp_3: 0.29304
          kd_1: 0.185594
          kd_2: 0.471363
          kd_3: 0.291556
          gamma: 0.32221
        at_bound: []
        ok: true
      search:
        sampler: optuna.samplers.CmaEsSampler
        sampler_seed: 0
        trials: 60
        start: trial 0 = the start values; trial 1 and CMA-ES's initial mean = the preset's
          tuned constant gains (best-fixed-gains), sigma = 1/6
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
        wall_time_s: 77.1
        seconds_per_trial: 1.284
        optuna: 5.1.0
        cpu_count: 2
