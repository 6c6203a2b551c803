schema_version: 1
name: thesis-mach-conductivity
description: >
  Figures 5.4 and 5.6: the specific impulses versus flight Mach number for several gas
  conductivities around the MHD base case (B 0.5 T, eta 1.6, theta_M 0 deg).
mode: evaluate
base: {magnetic_field: 0.5, load_factor: 1.6, generator_angle_deg: 0.0, choke_rule: true,
       enthalpy: thesis}
parameters:
  conductivity: [50.0, 100.0, 200.0, 300.0]
  mach: {start: 8, stop: 16, num: 9}
combine: grid
