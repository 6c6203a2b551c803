schema_version: 1
name: seeded-power-m10-channel
description: >
  The shipped real-physics design (designs/seeded_power_m10.yaml: maximise the engine's own
  Isp at Mach 10 while the generator delivers at least 1 MW, shifting equilibrium, a
  potassium-seeded plasma, the magnet's stored energy capped at 200 kJ) with a realisable
  MHD channel: finely segmented Faraday electrodes 2 cm apart whose gap voltage stays below
  40 V, a 100 V anode-plus-cathode sheath drop and the resistance of both electrode walls'
  thermal boundary layers, the walls at 2000 K (hot electrodes: with 800 K walls the
  equilibrium layers insulate and no design delivers 1 MW). See docs/real-physics.md,
  section 6.
flight: {mach: 10}
physics:
  enthalpy: thermally_perfect
  chemistry: equilibrium
  conductivity_model: seeded
  seed: K
  electrodes: segmented_faraday
  electrode_losses: boundary_layer
  electrode_sheath_drop: 100.0
  electrode_layer_nodes: 6
  electrode_pitch: 0.02
  generator_wall_temperature: 2000.0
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
  max_interelectrode_voltage: {upper: 40.0}
