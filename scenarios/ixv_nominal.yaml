# The IXV entry case of the thesis (Table 1, Table 23).
name: ixv_nominal
description: IXV re-entry from the entry interface over the Pacific to the splashdown area west of the Galapagos
eip: {altitude_m: 120000.0, latitude_deg: -4.48, longitude_deg: 173.48, velocity_mps: 7434.85,
      heading_deg: 86.69, flight_path_angle_deg: -1.2}
target: {latitude_deg: 3.2721, longitude_deg: -123.1265, altitude_m: 26000.0, mach: 1.5}
