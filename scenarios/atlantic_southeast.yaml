# Another latitude and heading: entry over the North Atlantic at 38 N heading south-east, target in
# the Gulf of Guinea 5400 km away. The heading is given 2 deg right of the initial bearing (115 deg).
name: atlantic_southeast
description: North Atlantic entry at 38 N heading south-east, target off Sierra Leone (5400 km)
eip: {altitude_m: 120000.0, latitude_deg: 38.0, longitude_deg: -55.0, velocity_mps: 7450.0,
      heading_deg: 117.0, flight_path_angle_deg: -1.3}
target: {latitude_deg: 9.1152, longitude_deg: -11.5626, altitude_m: 26000.0, mach: 1.5}
