schema_version: 1
name: thesis-field
description: >
  Figures 5.7 and 5.8: the specific impulses and %MHD versus magnetic field strength
  (0-2.5 T) at Mach 8, 12 and 16 (eta 1.6, sigma 100 S/m, theta_M 0 deg; the choke rule
  opens the generator where it would choke).
mode: evaluate
base: {load_factor: 1.6, conductivity: 100.0, generator_angle_deg: 0.0, choke_rule: true,
       enthalpy: thesis}
parameters:
  mach: [8, 12, 16]
  magnetic_field: {start: 0.0, stop: 2.5, num: 11}
combine: grid
