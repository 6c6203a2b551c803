schema_version: 1
name: power-for-systems-m10
description: >
  Maximise the engine's own specific impulse (eq. 5.2) at Mach 10 while the MHD generator
  delivers at least 1 MW to the vehicle's systems (power to the load, -mdot sum dq_EM,
  not the thesis' eq. 5.4), within the choking and temperature limits.
flight: {mach: 10}
physics: {enthalpy: thesis}
fixed: {conductivity: 100.0}
design_variables:
  generator_angle_deg: {initial: 2.0, lower: 0.0, upper: 10.0}
  magnetic_field: {initial: 1.0, lower: 0.0, upper: 2.5}
  load_factor: {initial: 1.6, lower: 1.0, upper: 3.0}
objective: {maximize: isp}
constraints:
  electric_power: {lower: 1.0e6}
  max_temperature: {upper: 3500.0}
