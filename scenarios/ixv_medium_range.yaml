# Medium-range test case: the IXV entry interface with a target 6000 km down the initial great circle.
name: ixv_medium_range
description: IXV entry interface, target 6000 km downrange (medium range of the footprint)
eip: {altitude_m: 120000.0, latitude_deg: -4.48, longitude_deg: 173.48, velocity_mps: 7434.85,
      heading_deg: 86.69, flight_path_angle_deg: -1.2}
target: {latitude_deg: 2.0836, longitude_deg: -132.9798, altitude_m: 26000.0, mach: 1.5}
