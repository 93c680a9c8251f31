# Parameters of the drag controller (control_node.parameters.ControlParameters).
# One value per parameter; units in the names; sources and tuning in docs/guidance_control.md.
# tests/control_node/test_parameters.py checks these values equal the dataclass defaults.
control_node:
  ros__parameters:
    gain_schedule: table18            # table18 (Kp, Kd linear in dynamic pressure) or constant (Table 14)
    kp: 50.0                          # constant gains (Table 14) on the drag error in g
    ki: 2.4                           # [1/s]; also the Ki of the table18 schedule
    kd: 1300.0                        # [s]
    derivative_filter_n_rps: 0.7692   # N [rad/s]
    derivative_on_measurement: false  # true: derivative of the measured drag (no kick on reference steps)
    gain_multiplier: 0.04             # on Kp, Ki, Kd (tuned: 0.35 limit-cycled 0-90 deg at high q)
    cos_bank_min: 0.0                 # PID output saturation, u = cos(bank)
    cos_bank_max: 1.0
    bank_min_deg: 0.0                 # bank magnitude limits
    bank_max_deg: 90.0
    bank_rate_limit_deg_s: 12.0       # thesis L681-L682
