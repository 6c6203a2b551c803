schema_version: 1
name: thesis-conductivity
description: >
  Figures 5.9 and 5.10: the specific impulses and %MHD versus gas conductivity
  (0-1000 S/m, the thesis' extended range) at Mach 8, 12 and 16 (B 0.5 T, eta 1.6,
  theta_M 0 deg).
mode: evaluate
base: {magnetic_field: 0.5, load_factor: 1.6, generator_angle_deg: 0.0, choke_rule: true,
       enthalpy: thesis}
parameters:
  mach: [8, 12, 16]
  conductivity: {start: 0.0, stop: 1000.0, num: 11}
combine: grid
