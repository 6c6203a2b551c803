"""The cost of the real MHD channel (issue 17): electrode losses and one load per section.

Times the generator marched alone at the shipped real-physics design's entry (designs/
seeded_power_m10.yaml's optimum: M10, B 0.86 T, eta 1.353, 0.1 % K seeded plasma, continuous
Faraday, theta_M 10 deg, L_M 2 m, 50 steps; frozen products at 2771 K, 1.9 bar, 2427 m/s,
0.163 m^2), each configuration built first (JIT-compiled step, as the engine builds it), then
the median of ``--repeats`` calls, and the ratio to the ideal channel's. ``--engine`` also
times a whole seeded evaluation (minutes to build cold). Asserts nothing. Run:
``python benchmarks/bench_channel.py [--repeats 20] [--engine]``.
"""

from __future__ import annotations

import argparse
import math
import statistics
import time

from mhdscram import evaluate
from mhdscram.components.duct import SeededGas
from mhdscram.components.generator import generator
from mhdscram.config import EngineConfig
from mhdscram.flow.state import FlowState
from mhdscram.gas.species import ATOMIC_WEIGHTS
from mhdscram.gas.thermo import Mixture

DESIGN = dict(magnetic_field=0.86, load_factor=1.353, angle=math.radians(10.0), length=2.0)
CASES = {"ideal (none)": {},
         "sheath 100 V": dict(electrode_losses="sheath", electrode_sheath_drop=100.0),
         "boundary_layer, 12 nodes": dict(electrode_losses="boundary_layer",
                                          electrode_sheath_drop=100.0),
         "boundary_layer, 6 nodes": dict(electrode_losses="boundary_layer",
                                         electrode_sheath_drop=100.0, electrode_layer_nodes=6),
         "one pair (sections 1)": dict(electrode_sections=1),
         "one pair + boundary_layer": dict(electrode_sections=1,
                                           electrode_losses="boundary_layer",
                                           electrode_sheath_drop=100.0)}
PHYSICS = dict(electrodes="continuous_faraday", conductivity_model="seeded",
               generator_steps=50)


def _entry():
    gas = SeededGas(Mixture.from_specific_moles([0.0268, 1e-6, 1e-6, 0.0140]), "K",
                    0.001 / ATOMIC_WEIGHTS["K"])
    return FlowState(1.9e5, 2771.0, 2427.0, gas, 0.163)


def _time(call, repeats):
    begin = time.perf_counter()
    value = call()
    build = time.perf_counter() - begin
    times = []
    for _ in range(repeats):
        begin = time.perf_counter()
        call()
        times.append(time.perf_counter() - begin)
    return value, build, statistics.median(times)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--repeats", type=int, default=20)
    parser.add_argument("--engine", action="store_true")
    args = parser.parse_args(argv)
    entry = _entry()
    mass_flow = entry.density * entry.velocity * entry.area
    base = None
    print("generator alone (seeded M10 entry, 50 steps):")
    for name, options in CASES.items():
        config = EngineConfig(**PHYSICS, **options)

        def call():
            g = generator(entry, mass_flow=mass_flow, conductivity=0.0, upstream_length=0.5,
                          config=config, **DESIGN)
            return -mass_flow * g.integral("em_heat")
        power, build, median = _time(call, args.repeats)
        base = median if base is None else base
        print(f"  {name:<28} build {build:6.1f} s  median {1e3 * median:8.2f} ms  "
              f"x{median / base:5.2f}  delivered {power / 1e3:8.1f} kW")
    if args.engine:
        physics = dict(enthalpy="thermally_perfect", chemistry="equilibrium",
                       formulation="smooth", **PHYSICS, combustor_steps=50)
        design = dict(magnetic_field=0.86, load_factor=1.353, generator_angle_deg=10.0,
                      seed_mass_fraction=0.001, generator_length=2.0, choke_rule=False)
        print("whole seeded evaluation at M10:")
        base = None
        for name in ("ideal (none)", "boundary_layer, 12 nodes"):
            config = EngineConfig(**physics, **CASES[name])
            result, build, median = _time(lambda: evaluate(10.0, config=config, **design),
                                          max(3, args.repeats // 4))
            base = median if base is None else base
            print(f"  {name:<28} build {build:6.1f} s  median {1e3 * median:8.2f} ms  "
                  f"x{median / base:5.2f}  delivered {result.electric_power / 1e3:8.1f} kW")


if __name__ == "__main__":
    main()
