# Short-range test case: the IXV entry interface (thesis Table 1) with a target 5000 km down the
# initial great circle (about 0.4 of the way from the footprint's minimum to its maximum range).
name: ixv_short_range
description: IXV entry interface, target 5000 km downrange (short range of the footprint)
eip: {altitude_m: 120000.0, latitude_deg: -4.48, longitude_deg: 173.48, velocity_mps: 7434.85,
      heading_deg: 86.69, flight_path_angle_deg: -1.2}
target: {latitude_deg: 0.9555, longitude_deg: -141.8951, altitude_m: 26000.0, mach: 1.5}
