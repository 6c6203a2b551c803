schema_version: 1
name: thesis-base-case-m12
description: >
  Maximise total Isp as the thesis defines it (eq. 5.7, with the Lorentz-force power of
  eq. 5.4) at Mach 12 over the generator angle, field and load factor, with the choking
  and a static-temperature constraint.
flight: {mach: 12}
physics: {enthalpy: thesis}
fixed: {conductivity: 100.0}
design_variables:
  generator_angle_deg: {initial: 0.0, lower: 0.0, upper: 15.0}
  magnetic_field: {initial: 0.5, lower: 0.0, upper: 2.5, scale: 1.0}
  load_factor: {initial: 1.6, lower: 1.0, upper: 3.0}
objective: {maximize: total_isp}
constraints:
  min_mach_combustor: {lower: 1.1}
  min_mach_generator: {lower: 1.02}
  max_temperature: {upper: 3500.0}
