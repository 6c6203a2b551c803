schema_version: 1
name: multipoint-m8-m12
description: >
  One generator geometry for the whole Mach 8-12 schedule: the generator angle is shared,
  the magnetic field and the load factor are chosen at each Mach number (as a controller
  would set them in flight). Maximise the mean total Isp (thesis eq. 5.7) over M8, M10 and
  M12 without choking anywhere and below 3500 K static at every point. The angle's box is
  wider than the thesis' 0-15 deg: with 15 deg every point's own optimum sits on that
  bound and sharing the geometry costs nothing (docs/multipoint-and-fronts.md).
flight:
  machs: [8, 10, 12]
  weights: [1, 1, 1]
physics: {enthalpy: thesis}
fixed: {conductivity: 100.0}
shared_variables:
  generator_angle_deg: {initial: 0.0, lower: 0.0, upper: 30.0}
point_variables:
  magnetic_field: {initial: 0.5, lower: 0.0, upper: 2.5}
  load_factor: {initial: 1.6, lower: 1.0, upper: 3.0}
objective: {maximize: total_isp}
constraints:
  min_mach_combustor: {lower: 1.1}
  min_mach_generator: {lower: 1.02}
  max_temperature: {upper: 3500.0}
solver: {max_iter: 300, tolerance: 1.0e-6}
