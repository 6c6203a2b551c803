schema_version: 1
name: thesis-mach-load-factor
description: >
  Figures 5.5 and 5.6: the specific impulses versus flight Mach number for several load
  factors around the MHD base case (B 0.5 T, sigma 100 S/m, theta_M 0 deg).
mode: evaluate
base: {magnetic_field: 0.5, conductivity: 100.0, generator_angle_deg: 0.0, choke_rule: true,
       enthalpy: thesis}
parameters:
  load_factor: [1.2, 1.6, 2.0, 3.0]
  mach: {start: 8, stop: 16, num: 9}
combine: grid
