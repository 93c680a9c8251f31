# IXV-like vehicle. No public IXV aerodynamic database, nose radius or corridor
# limits exist: these are documented, physically plausible choices (docs/models.md).
name: IXV-like
mass_kg: 1840.0           # thesis Table 1
reference_area_m2: 7.26   # thesis Table 1
nose_radius_m: 0.7
aerodynamics:
  model: table
  table_file: ixv_aero.csv
angle_of_attack_schedule:  # about 45 deg hypersonic, decreasing at low Mach (thesis Fig. 5)
  mach:      [1.5, 3.0, 8.0, 30.0]
  alpha_deg: [35.0, 38.0, 45.0, 45.0]
limits:
  heat_flux_wpm2: 1000000.0
  dynamic_pressure_pa: 15000.0
  load_factor_g: 4.0
