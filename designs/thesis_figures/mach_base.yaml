schema_version: 1
name: thesis-mach-base
description: >
  Figures 5.1 and 5.2: the engine without MHD and the MHD base case (B 0.5 T, eta 1.6,
  sigma 100 S/m, theta_M 0 deg) at flight Mach 8-16, with the thesis' choke rules.
mode: evaluate
base: {magnetic_field: 0.5, load_factor: 1.6, conductivity: 100.0, generator_angle_deg: 0.0,
       choke_rule: true, enthalpy: thesis}
parameters:
  mhd: [false, true]
  mach: {start: 8, stop: 16, num: 9}
combine: grid
