schema_version: 1
name: seeded-power-m10
description: >
  Maximise the engine's own specific impulse (eq. 5.2, the seed's mass in the propellant
  flow) at Mach 10 while the generator delivers at least 1 MW to its load, with the real
  physics: shifting chemical equilibrium, a potassium-seeded plasma whose conductivity and
  Hall parameter follow the local gas, continuous Faraday electrodes (the Hall current
  flows), and the magnet's stored energy capped at 200 kJ (about the thesis' largest magnet:
  2.5 T over its 0.5 m channel at M10). Field, load factor, generator angle, seed fraction
  and generator length are free. See docs/real-physics.md.
flight: {mach: 10}
physics:
  enthalpy: thermally_perfect
  chemistry: equilibrium
  conductivity_model: seeded
  seed: K
  electrodes: continuous_faraday
  # RK4 steps of the combustor and generator marches (default 200): at the optimum every
  # figure of merit is within 4e-5 of a 400-step march (docs/real-physics.md section 5)
  combustor_steps: 50
  generator_steps: 50
design_variables:
  magnetic_field: {initial: 2.0, lower: 0.1, upper: 6.0}
  load_factor: {initial: 1.6, lower: 1.05, upper: 4.0}
  generator_angle_deg: {initial: 2.0, lower: 0.0, upper: 10.0}
  seed_mass_fraction: {initial: 0.01, lower: 0.001, upper: 0.05, scale: 0.01}
  generator_length: {initial: 0.5, lower: 0.2, upper: 2.0, scale: 0.5}
objective: {maximize: isp}
constraints:
  electric_power: {lower: 1.0e6}
  magnet_stored_energy: {upper: 2.0e5}
  max_hall_parameter: {upper: 3.0}
  max_temperature: {upper: 3500.0}
