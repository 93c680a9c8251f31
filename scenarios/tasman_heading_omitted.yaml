# Heading omitted: the vehicle starts on the initial great-circle bearing to the target (70 deg).
# Entry east of Australia at 35 S, target in the central Pacific 5800 km away.
name: tasman_heading_omitted
description: Entry east of Australia at 35 S on the bearing to a central-Pacific target (5800 km), heading omitted
eip: {altitude_m: 120000.0, latitude_deg: -35.0, longitude_deg: 150.0, velocity_mps: 7420.0,
      flight_path_angle_deg: -1.1}
target: {latitude_deg: -7.5412, longitude_deg: -161.5835, altitude_m: 26000.0, mach: 1.5}
