schema_version: 1
name: thesis-load-factor
description: >
  Figures 5.11 and 5.12: the specific impulses and %MHD versus load factor (1-3) at
  Mach 8, 12 and 16 (B 0.5 T, sigma 100 S/m, theta_M 0 deg).
mode: evaluate
base: {magnetic_field: 0.5, conductivity: 100.0, generator_angle_deg: 0.0, choke_rule: true,
       enthalpy: thesis}
parameters:
  mach: [8, 12, 16]
  load_factor: {start: 1.0, stop: 3.0, num: 11}
combine: grid
