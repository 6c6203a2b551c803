"""What the real physics changes: the thesis model against equilibrium gas, seeded plasma
and real electrode wiring (issue 11, docs/real-physics.md).

Three tables at each flight Mach number, every entry one exact evaluation
(:func:`~mhdscram.analysis.evaluate`, the thesis' choke rules):

- :func:`no_mhd_table`: the Isp without MHD (B = 0) of the thesis model, of the frozen
  gas with thermally perfect enthalpy and of shifting equilibrium (the same enthalpy: only
  the chemistry differs), with the combustor's peak temperature of the last two;
- :func:`conductivity_table`: the base case's delivered power with the thesis' constant
  100 S/m and with the seeded plasma (1 % K, frozen gas: only sigma differs), and with the
  whole real-physics gas (equilibrium and seeded);
- :func:`wiring_table`: the real-physics gas at the base case's eta 1.6 and B = 1.5 T (a
  strong field, where the Hall parameter matters) with segmented Faraday,
  continuous Faraday and Hall wiring, and the largest Hall parameter.

And :func:`fronts`: the Isp / delivered-power front (:func:`~mhdscram.studies.front.
trade_off_front`) of the thesis box for the thesis model and for the real-physics model
(the same variables; 1 % K; continuous Faraday electrodes), drawn on one plot by
:func:`front_figure`, every Mach number side by side by :func:`summary_figure` and
summarised by :func:`front_table`. :func:`write_study` writes all of it (``mhdscram
figures --real-physics``).
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

from ..analysis import evaluate
from ..config import EngineConfig
from ..output import json_text, write_text
from .front import draw_front, front_problem, trade_off_front

MACHS = (8.0, 12.0, 16.0)
SEED = 0.01
"""Seed mass fraction of the study (1 % K by mass, the usual seeding of MHD channels)."""
STRONG_FIELD = 1.5
"""Field [T] of the wiring table (at 2.5 T, the top of the thesis' box, the seeded
segmented generator chokes at M8)."""

THESIS = EngineConfig()
FROZEN = EngineConfig(enthalpy="thermally_perfect")
EQUILIBRIUM = EngineConfig(enthalpy="thermally_perfect", chemistry="equilibrium")
SEEDED = EngineConfig(conductivity_model="seeded")
WIRINGS = ("segmented_faraday", "continuous_faraday", "hall")
FRONT_WIRING = "continuous_faraday"
FRONT_POINTS = 4
"""Power bounds per front (plus the base case's power): docs/real-physics.md's fronts."""


def real_config(electrodes: str = "segmented_faraday") -> EngineConfig:
    """Equilibrium chemistry, the K-seeded plasma and the given electrode wiring."""
    return replace(EQUILIBRIUM, conductivity_model="seeded", seed="K", electrodes=electrodes)


def no_mhd_table(machs=MACHS) -> list[dict]:
    """Isp [s] without MHD: thesis, frozen (thermally perfect), equilibrium; combustor
    peak temperatures [K] of the last two."""
    rows = []
    for m in machs:
        r = {name: evaluate(m, mhd=False, config=c) for name, c in
             (("thesis", THESIS), ("frozen", FROZEN), ("equilibrium", EQUILIBRIUM))}
        rows.append({"mach": float(m), **{f"isp_{k}": v.isp for k, v in r.items()},
                     "t_combustor_frozen": r["frozen"].max_temperature_combustor,
                     "t_combustor_equilibrium": r["equilibrium"].max_temperature_combustor})
    return rows


def conductivity_table(machs=MACHS) -> list[dict]:
    """The base case's delivered power [W] with constant and seeded sigma (segmented)."""
    rows = []
    for m in machs:
        constant = evaluate(m, config=THESIS)
        seeded = evaluate(m, seed_mass_fraction=SEED, config=SEEDED)
        real = evaluate(m, seed_mass_fraction=SEED, config=real_config())
        rows.append({"mach": float(m), "power_constant": constant.electric_power,
                     "power_seeded": seeded.electric_power, "power_real": real.electric_power,
                     "beta_seeded": seeded.max_hall_parameter})
    return rows


def wiring_table(machs=MACHS, magnetic_field: float = STRONG_FIELD) -> list[dict]:
    """Delivered power [W] of each wiring (real physics, eta 1.6), the segmented channel's
    largest beta."""
    rows = []
    for m in machs:
        r = {w: evaluate(m, magnetic_field=magnetic_field, seed_mass_fraction=SEED,
                         config=real_config(w)) for w in WIRINGS}
        rows.append({"mach": float(m), **{f"power_{w}": v.electric_power for w, v in r.items()},
                     "beta": r["segmented_faraday"].max_hall_parameter})
    return rows


def real_front_problem(mach: float):
    """The thesis' front box (:func:`front_problem`) on the real-physics gas, 1 % K."""
    base = front_problem(mach, enthalpy="thermally_perfect")
    return replace(base, name=f"real-front-m{mach:g}",
                   fixed={**base.fixed, "seed_mass_fraction": SEED},
                   physics={"chemistry": "equilibrium", "conductivity_model": "seeded",
                            "seed": "K", "electrodes": FRONT_WIRING})


def fronts(mach: float, n_points: int = FRONT_POINTS) -> dict:
    """The thesis model's and the real-physics model's fronts at one Mach number."""
    return {"thesis": trade_off_front(front_problem(mach), n_points),
            "real": trade_off_front(real_front_problem(mach), n_points)}


MODELS = {"thesis": ("C0", "thesis model (frozen, sigma 100 S/m, segmented)"),
          "real": ("C3", f"real physics (equilibrium, 1 % K seeded, "
                         f"{FRONT_WIRING.replace('_', ' ')})")}
"""Colour and legend label of each model's front."""


def front_figure(pair: dict, path=None, ax=None):
    """Both fronts of :func:`fronts` on one plot (on ``ax`` if given), each with its base
    case; failed points marked (:func:`~mhdscram.studies.front.draw_front`)."""
    from ..plots import plt, save

    if ax is None:
        _, ax = plt.subplots(figsize=(7.0, 4.8), constrained_layout=True)
    for name, front in pair.items():
        colour, label = MODELS[name]
        draw_front(ax, front, colour, label)
        b = front.base_case
        if b is not None:
            ax.plot(b["electric_power"] / 1e6, b["isp"], "*", color=colour, ms=12)
    ax.set_xlabel("electric power delivered to the load [MW]")
    ax.set_ylabel("specific impulse Isp (eq. 5.2) [s]")
    mach = next(iter(pair.values())).mach
    ax.set_title(f"M0 = {mach:g}: max Isp at each delivered power (stars: base case)",
                 fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="lower left")
    if path is not None:
        save(ax.figure, path)
    return ax.figure


def summary_figure(pairs: dict, path=None):
    """The fronts at every Mach number side by side (``pairs``: Mach -> :func:`fronts`)."""
    from ..plots import plt, save

    fig, axes = plt.subplots(1, len(pairs), figsize=(5.0 * len(pairs), 4.6),
                             constrained_layout=True, squeeze=False)
    for ax, pair in zip(axes[0], pairs.values()):
        front_figure(pair, ax=ax)
    if path is not None:
        save(fig, path)
    return fig


def front_table(pairs: dict) -> list[dict]:
    """Per Mach number and model: the largest power the box allows, the Isp with no power
    drawn, the base case and the front's Isp at the base case's power, failed points."""
    rows = []
    for mach, pair in pairs.items():
        for name, front in pair.items():
            b = front.base_case or {}
            power = b.get("electric_power")
            rows.append({"mach": float(mach), "model": name, "max_power": front.max_power,
                         "isp_no_power": front.points[0].isp,
                         "base_power": power, "base_isp": b.get("isp"),
                         "front_isp_at_base": None if power is None else front.isp_at(power),
                         "points": len(front.points), "failed": len(front.failed)})
    return rows


def front_markdown(rows) -> str:
    """:func:`front_table` in Markdown."""
    def number(value, fmt, factor=1.0):
        return "-" if value is None else format(value * factor, fmt)

    lines = ["| M0 | model | largest power [MW] | Isp at no power [s] | base case [MW, s] | "
             "front at the base power [s] | base below front [s] | failed points |",
             "|" + "---|" * 8]
    for r in rows:
        gap = (None if r["base_isp"] is None or r["front_isp_at_base"] is None
               else r["front_isp_at_base"] - r["base_isp"])
        lines.append(f"| {r['mach']:g} | {r['model']} | {r['max_power'] / 1e6:.4g} | "
                     f"{number(r['isp_no_power'], '.1f')} | "
                     f"{number(r['base_power'], '.4g', 1e-6)}, "
                     f"{number(r['base_isp'], '.1f')} | "
                     f"{number(r['front_isp_at_base'], '.1f')} | {number(gap, '.1f')} | "
                     f"{r['failed']} of {r['points']} |")
    return "\n".join(lines) + "\n"


def tables_figure(no_mhd, conductivity, wiring, path=None):
    """The three tables against the Mach number, one panel each."""
    from ..plots import plt, save

    fig, axes = plt.subplots(1, 3, figsize=(13.0, 4.0), constrained_layout=True)
    m = [r["mach"] for r in no_mhd]
    for key, label in (("isp_thesis", "thesis"), ("isp_frozen", "frozen, thermally perfect"),
                       ("isp_equilibrium", "shifting equilibrium")):
        axes[0].plot(m, [r[key] for r in no_mhd], "o-", label=label)
    axes[0].set_ylabel("Isp without MHD [s]")
    m = [r["mach"] for r in conductivity]
    for key, label in (("power_constant", "constant 100 S/m"), ("power_seeded", "seeded 1 % K"),
                       ("power_real", "seeded 1 % K, equilibrium")):
        axes[1].semilogy(m, [r[key] / 1e6 for r in conductivity], "o-", label=label)
    axes[1].set_ylabel("base-case delivered power [MW]")
    m = [r["mach"] for r in wiring]
    for w in WIRINGS:
        axes[2].semilogy(m, [r[f"power_{w}"] / 1e6 for r in wiring], "o-",
                         label=w.replace("_", " "))
    axes[2].set_ylabel(f"delivered power at {STRONG_FIELD:g} T, eta 1.6 [MW]")
    for ax in axes:
        ax.set_xlabel("flight Mach number")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    if path is not None:
        save(fig, path)
    return fig


def markdown(no_mhd, conductivity, wiring) -> str:
    """The three tables in Markdown (the numbers of docs/real-physics.md)."""
    def table(head, rows):
        return "\n".join(["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
                         + ["| " + " | ".join(r) + " |" for r in rows])

    parts = [table(("M0", "Isp thesis [s]", "Isp frozen [s]", "Isp equilibrium [s]",
                    "equilibrium / frozen", "T_max combustor frozen / equilibrium [K]"),
                   [(f"{r['mach']:g}", f"{r['isp_thesis']:.1f}", f"{r['isp_frozen']:.1f}",
                     f"{r['isp_equilibrium']:.1f}",
                     f"{r['isp_equilibrium'] / r['isp_frozen']:.4f}",
                     f"{r['t_combustor_frozen']:.0f} / {r['t_combustor_equilibrium']:.0f}")
                    for r in no_mhd]),
             table(("M0", "constant 100 S/m [MW]", "seeded 1 % K [MW]", "seeded / constant",
                    "seeded, equilibrium [MW]", "max beta (seeded)"),
                   [(f"{r['mach']:g}", f"{r['power_constant'] / 1e6:.4g}",
                     f"{r['power_seeded'] / 1e6:.4g}",
                     f"{r['power_seeded'] / r['power_constant']:.3g}",
                     f"{r['power_real'] / 1e6:.4g}", f"{r['beta_seeded']:.3g}")
                    for r in conductivity]),
             table(("M0", "segmented [MW]", "continuous [MW]", "Hall [MW]",
                    "continuous / segmented", "Hall / segmented", "max beta"),
                   [(f"{r['mach']:g}", f"{r['power_segmented_faraday'] / 1e6:.4g}",
                     f"{r['power_continuous_faraday'] / 1e6:.4g}",
                     f"{r['power_hall'] / 1e6:.4g}",
                     f"{r['power_continuous_faraday'] / r['power_segmented_faraday']:.3f}",
                     f"{r['power_hall'] / r['power_segmented_faraday']:.3f}",
                     f"{r['beta']:.3g}") for r in wiring])]
    return "\n\n".join(parts) + "\n"


def write_study(output_dir, machs=MACHS, front_machs=MACHS,
                n_points: int = FRONT_POINTS) -> list[Path]:
    """Tables (tables.md, tables.json) and their figure; per Mach number of ``front_machs``
    one front plot (front_mM.png, both models) with each model's front_mM_MODEL.csv and
    .json; and with fronts, all of them side by side (fronts.png) and their summary
    (fronts.md, fronts.json), in ``output_dir``, each written whole (a temporary file
    renamed into place). Returns the files written."""
    out = Path(output_dir)
    out.mkdir(parents=True, exist_ok=True)
    tables = (no_mhd_table(machs), conductivity_table(machs), wiring_table(machs))
    written = [out / "tables.md", out / "tables.json", out / "tables.png"]
    write_text(written[0], markdown(*tables))
    write_text(written[1], json_text(dict(zip(("no_mhd", "conductivity", "wiring"), tables)),
                                     indent=1))
    tables_figure(*tables, path=written[2])
    pairs = {}
    for m in front_machs:
        pairs[m] = pair = fronts(m, n_points)
        for name, front in pair.items():
            csv_path, json_path = (out / f"front_m{m:g}_{name}.{ext}" for ext in ("csv", "json"))
            front.write_csv(csv_path)
            write_text(json_path, json_text(front.to_dict(), indent=1))
            written += [csv_path, json_path]
        written.append(out / f"front_m{m:g}.png")
        front_figure(pair, written[-1])
    if pairs:
        rows = front_table(pairs)
        written += [out / "fronts.png", out / "fronts.md", out / "fronts.json"]
        summary_figure(pairs, written[-3])
        write_text(written[-2], front_markdown(rows))
        write_text(written[-1], json_text(rows, indent=1))
    return written


__all__ = ["FRONT_POINTS", "MACHS", "SEED", "conductivity_table", "front_figure",
           "front_markdown", "front_table", "fronts", "markdown",
           "no_mhd_table", "real_config", "real_front_problem", "summary_figure",
           "tables_figure", "wiring_table", "write_study"]
