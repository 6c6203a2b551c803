schema_version: 1
name: thesis-angle
description: >
  Figures 5.13 and 5.14: the specific impulses (with the no-MHD Isp) and %MHD versus the
  generator expansion angle (0-15 deg) at Mach 8, 12 and 16 for the MHD base case
  (B 0.5 T, eta 1.6, sigma 100 S/m).
mode: evaluate
base: {magnetic_field: 0.5, load_factor: 1.6, conductivity: 100.0, choke_rule: true,
       enthalpy: thesis}
parameters:
  mach: [8, 12, 16]
  mhd: [true, false]
  generator_angle_deg: {start: 0.0, stop: 15.0, num: 16}
combine: grid
