# Parameters of the entry guidance (guidance_node.parameters.GuidanceParameters).
# One value per parameter; units in the names; sources and tuning in docs/guidance_control.md.
# tests/guidance_node/test_parameters.py checks these values equal the dataclass defaults.
guidance_node:
  ros__parameters:
    # Pre-entry (thesis 3.1)
    pre_entry_end_dynamic_pressure_pa: 478.8   # 10 lb/ft^2: ailerons effective
    pre_entry_bank_deg: 40.0                   # used only when no pre-flight plan gives the bank
    pre_entry_sweep_min_deg: 10.0              # pre-flight sweep: 11 values from 10 to 70 deg
    pre_entry_sweep_max_deg: 70.0
    pre_entry_sweep_count: 11
    # Reference profile (thesis 3.2-3.4)
    heat_rate_reference_wpm2: 600000.0         # constant-heat-rate quadratic (thesis: 500 kW/m^2)
    heat_rate_end_speed_mps: 5000.0            # third point of the quadratic, first V2
    constant_drag_end_speed_mps: 2000.0        # V3: constant drag -> transition
    constant_drag_search_step_mps: 100.0       # narrowest-corridor search for D0
    upper_limit_margin_mps2: 2.0               # bounds of C1, D0, c below the upper limit
    heat_rate_ceiling_margin_mps2: 1.0         # C1 bound above the ceiling
    constant_drag_ceiling_margin_mps2: 3.0     # D0 bound above the ceiling
    transition_slope_min: 1.0e-9               # c bounds [1/m]
    transition_slope_max: 2.0e-5
    # Range correction (thesis 3.5)
    range_error_gain: 1.0
    heat_rate_switch_margin_mps: 300.0         # constant drag from V2 + 300 m/s
    heat_rate_c1_step_max_mps2: 0.4            # |dC1| per step
    constant_drag_recentre_step_mps2: 0.05     # D0 back to mid-corridor per step (heat-rate phase)
    constant_drag_step_max_mps2: 0.005         # |dD0| per step (constant-drag phase)
    transition_slope_step_max: 2.0e-8          # |dc| per step [1/m]
    # Lateral guidance (Shuttle-style deadband on the heading error)
    lateral_deadband_high_speed_deg: 10.0
    lateral_deadband_high_speed_mps: 4000.0
    lateral_deadband_low_speed_deg: 4.0
    lateral_deadband_low_speed_mps: 1000.0
    lateral_reversal_min_speed_mps: 600.0
