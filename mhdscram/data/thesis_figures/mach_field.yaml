schema_version: 1
name: thesis-mach-field
description: >
  Figures 5.3 and 5.6: the specific impulses versus flight Mach number for several magnetic
  field strengths around the MHD base case (eta 1.6, sigma 100 S/m, theta_M 0 deg).
mode: evaluate
base: {load_factor: 1.6, conductivity: 100.0, generator_angle_deg: 0.0, choke_rule: true,
       enthalpy: thesis}
parameters:
  magnetic_field: [0.25, 0.5, 0.75, 1.0]
  mach: {start: 8, stop: 16, num: 9}
combine: grid
