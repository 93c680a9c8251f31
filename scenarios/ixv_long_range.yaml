# Long-range test case: the IXV entry interface with a target 7600 km down the initial great circle,
# 500 km beyond the thesis' IXV target and near the footprint's long end.
name: ixv_long_range
description: IXV entry interface, target 7600 km downrange (long range of the footprint)
eip: {altitude_m: 120000.0, latitude_deg: -4.48, longitude_deg: 173.48, velocity_mps: 7434.85,
      heading_deg: 86.69, flight_path_angle_deg: -1.2}
target: {latitude_deg: 3.7727, longitude_deg: -118.6871, altitude_m: 26000.0, mach: 1.5}
