# Parameters of the navigation (navigation_node.navigation_node.NavigationParameters).
# One value per parameter; units in the names. All zero: a pass-through of the truth.
# tests/reentry_sil/test_node_parameters.py checks these values equal the dataclass defaults.
navigation_node:
  ros__parameters:
    position_noise_m: 0.0                          # 1-sigma white noise per ECEF position component [m]
    velocity_noise_mps: 0.0                        # 1-sigma white noise per body velocity component [m/s]
    specific_force_noise_mps2: 0.0                 # 1-sigma white noise per specific-force component [m/s^2]
    specific_force_bias_mps2: [0.0, 0.0, 0.0]      # constant accelerometer bias in base_link [m/s^2]
    noise_seed: 0                                  # seed of the noise generator (a run is reproducible)
