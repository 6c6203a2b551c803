"""The thesis' figures 5.1-5.14, recomputed from sweeps, with its curve fits (eqs. 6.1-6.4).

:func:`make_figures` runs the sweep files of ``designs/thesis_figures/`` through
:func:`~mhdscram.studies.sweep.run_sweep` (evaluations with the thesis' choke rules and
enthalpy) and draws, as PNG files in the output folder:

- ``fig5_01.png`` ... ``fig5_14.png``: the thesis' figures, with its power accounting
  (eq. 5.4, the Lorentz-force work, Joule heat included);
- ``fig5_03_delivered.png`` ... ``fig5_14_delivered.png``: the same with the power
  delivered to the load (``mhd_isp_delivered``, ``total_isp_delivered``,
  ``percent_mhd_delivered``).

The thesis' curve fits are drawn dashed beside our curves where it offers one:
eq. 6.1 (ideal Isp), eq. 6.2 (no-MHD Isp as a fraction of the ideal), eq. 6.3 (MHD_sp)
and eq. 6.4 (Isp lost to the generator), combined with eqs. 5.7 and 5.9 into the total
Isp and %MHD. The fits describe the thesis' accounting only, so the delivered set shows
only the Isp fit (the engine's Isp does not depend on the accounting).

The sweeps' own files (``points.csv``, ``points.json``) are kept under
``OUTPUT/sweeps/<sweep>/``; running again reuses them (see :mod:`mhdscram.studies.sweep`).
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path

import numpy as np

from ..plots import MARGINS, place_axes, plt, save
from .sweep import SweepResult, load_sweep, process_pool, run_sweep

BASE = {"magnetic_field": 0.5, "load_factor": 1.6, "conductivity": 100.0,
        "generator_angle_deg": 0.0}
"""The thesis' MHD base case (section 5)."""

SWEEPS = ("mach_base", "mach_field", "mach_conductivity", "mach_load_factor", "field",
          "conductivity", "load_factor", "angle")
"""The sweep files (``designs/thesis_figures/NAME.yaml``) the figures are drawn from."""

ACCOUNTING = {
    "thesis": {"mhd_isp": "mhd_isp", "total_isp": "total_isp", "percent": "percent_mhd",
               "suffix": "", "note": "power as eq. 5.4 (Lorentz-force work)"},
    "delivered": {"mhd_isp": "mhd_isp_delivered", "total_isp": "total_isp_delivered",
                  "percent": "percent_mhd_delivered", "suffix": "_delivered",
                  "note": "power delivered to the load"},
}

LABELS = {"magnetic_field": ("B", "T", "magnetic field strength B [T]"),
          "conductivity": ("sigma", "S/m", "gas conductivity sigma [S/m]"),
          "load_factor": ("eta", "", "load factor eta [-]"),
          "generator_angle_deg": ("theta_M", "deg", "generator expansion angle theta_M [deg]"),
          "mach": ("M0", "", "flight Mach number M0 [-]")}


# --- the thesis' curve fits (section 6) ----------------------------------------------

def ideal_isp_fit(mach):
    """Eq. 6.1: the ideal scramjet's specific impulse [s]."""
    m = np.asarray(mach, dtype=float)
    return (72.35 * np.sqrt((43.33 * m ** 2 + 3970.0) / (0.2 * m ** 2 + 1.0)) - 1034.8) * m


def thesis_fits(mach, magnetic_field=0.5, load_factor=1.6, conductivity=100.0,
                generator_angle_deg=0.0) -> dict:
    """Eqs. 6.1-6.4 with 5.7 and 5.9: every fitted quantity [s, %] (numpy broadcasting).

    Keys: ``ideal_isp`` (6.1), ``isp_no_mhd`` (6.2 times 6.1), ``mhd_isp`` (6.3),
    ``isp_loss`` (6.4), ``isp`` (no-MHD minus loss), ``total_isp`` (5.7),
    ``percent_mhd`` (5.9).
    """
    m = np.asarray(mach, dtype=float)
    b, eta = np.asarray(magnetic_field, float), np.asarray(load_factor, float)
    sigma, theta = np.asarray(conductivity, float), np.asarray(generator_angle_deg, float)
    ideal = ideal_isp_fit(m)
    no_mhd = ideal * (0.46 + 0.0045 * m - 0.0016 * m ** 2 + 0.0011 * theta)
    interaction = sigma * m ** 2 * b ** 2
    mhd_isp = interaction * (1.0 - 1.0 / eta) * (0.0582 + 0.0032 * theta)
    loss = interaction * (1.0 - 1.0 / eta ** 2) * (0.0304 + 0.0018 * theta)
    isp = no_mhd - loss
    total = isp + mhd_isp
    with np.errstate(divide="ignore", invalid="ignore"):
        percent = 100.0 * mhd_isp / total
    return {"ideal_isp": ideal, "isp_no_mhd": no_mhd, "mhd_isp": mhd_isp, "isp_loss": loss,
            "isp": isp, "total_isp": total, "percent_mhd": percent}


# --- locating and running the sweeps --------------------------------------------------

def sweeps_directory() -> Path:
    """``designs/thesis_figures`` of the source tree, else the package's copy."""
    here = Path(__file__).resolve().parents[2] / "designs" / "thesis_figures"
    if here.is_dir():
        return here
    packaged = resources.files("mhdscram").joinpath("data", "thesis_figures")
    if packaged.is_dir():
        return Path(str(packaged))
    raise FileNotFoundError("the thesis-figure sweeps (designs/thesis_figures/*.yaml) are "
                            "not found beside the package")


def run_figure_sweeps(output_dir, *, jobs=1, progress=True, sweeps_dir=None) -> dict:
    """Run every figure sweep into ``output_dir/sweeps/NAME``; returns NAME -> SweepResult."""
    directory = Path(sweeps_dir) if sweeps_dir is not None else sweeps_directory()
    out = Path(output_dir) / "sweeps"
    pool = process_pool(jobs) if jobs > 1 else None
    try:
        return {name: run_sweep(load_sweep(directory / f"{name}.yaml"), out / name,
                                progress=progress, executor=pool) for name in SWEEPS}
    finally:
        if pool is not None:
            pool.shutdown()


# --- helpers --------------------------------------------------------------------------

def _series(result: SweepResult, x: str, y: str, **where):
    rows = sorted(result.select(**where), key=lambda r: r[x])
    xs = np.array([r[x] for r in rows], dtype=float)
    ys = result.column(y, rows)
    return xs, ys


def _label(name, value):
    symbol, unit, _ = LABELS[name]
    if name == "mach":
        return f"M0 = {value:g}"
    return f"{symbol} = {value:g}" + (f" {unit}" if unit else "")


def _fit_args(name, value, x_name, xs):
    args = dict(BASE)
    args[x_name] = xs
    args[name] = value
    mach = args.pop("mach")
    return mach, args


def _impulse_figure(title, panels=3, height=8.2, acc=None):
    """A figure of ``panels`` stacked axes; with ``acc`` its title names the power accounting."""
    fig, axes = plt.subplots(panels, 1, sharex=True, figsize=(8.4, height))
    if acc is not None:
        title = f"{title}\nMHD power: {ACCOUNTING[acc]['note']}"
    fig.suptitle(title, fontsize=10, y=1.0 - MARGINS["top"] / height, va="top")
    for ax in np.atleast_1d(axes):
        ax.grid(alpha=0.3)
    place_axes(fig, np.atleast_1d(axes))
    return fig, np.atleast_1d(axes)


FIT_STYLE = {"ls": "--", "lw": 0.9, "alpha": 0.8}


def _fit_legend(ax, text="dashed: thesis curve fit"):
    ax.plot([], [], color="0.4", **FIT_STYLE, label=text)


def _impulses(result, acc, x, group, values, title, *, fits=True, no_mhd=None):
    """Three panels (Isp, MHD_sp, total Isp) versus ``x``, one curve per ``group`` value.

    With ``no_mhd``, the no-MHD Isp is drawn dotted in the first panel and a fourth panel
    shows each Isp's change from its value at the first ``x`` (the optimum marked).
    """
    a = ACCOUNTING[acc]
    fig, axes = _impulse_figure(title, panels=3 if no_mhd is None else 4,
                                height=8.2 if no_mhd is None else 10.0, acc=acc)
    ylabels = ("Isp (eq. 5.2) [s]", f"MHD_sp [s]\n({a['note']})", "total Isp [s]")
    columns = ("isp", a["mhd_isp"], a["total_isp"])
    fit_keys = ("isp", "mhd_isp", "total_isp")
    for k, value in enumerate(values):
        color = f"C{k}"
        extra = {} if no_mhd is None else {"mhd": True}
        for ax, column, fit_key in zip(axes, columns, fit_keys):
            xs, ys = _series(result, x, column, **{group: value}, **extra)
            ax.plot(xs, ys, "o-", ms=3, color=color, lw=1.4, label=_label(group, value))
            show_fit = fits and (acc == "thesis" or fit_key == "isp")
            if show_fit and len(xs):
                fine = np.linspace(xs.min(), xs.max(), 100)
                mach, args = _fit_args(group, value, x, fine)
                ax.plot(fine, np.broadcast_to(thesis_fits(mach, **args)[fit_key], fine.shape),
                        color=color, **FIT_STYLE)
        if no_mhd is not None:
            xs, ys = _series(result, x, "isp", **{group: value}, mhd=False)
            axes[0].plot(xs, ys, "s:", ms=3, color=color, lw=1.0,
                         label=f"{_label(group, value)}, no MHD")
            if fits:
                fine = np.linspace(xs.min(), xs.max(), 100)
                mach, args = _fit_args(group, value, x, fine)
                axes[0].plot(fine, thesis_fits(mach, **args)["isp_no_mhd"], color=color,
                             **FIT_STYLE)
            xs, on = _series(result, x, "isp", **{group: value}, mhd=True)
            axes[3].plot(xs, on - on[0], "o-", ms=3, color=color, lw=1.4,
                         label=_label(group, value))
            axes[3].plot(xs, ys - ys[0], "s:", ms=3, color=color, lw=1.0)
            best = angle_optimum(result, value) if x == "generator_angle_deg" else None
            if best is not None:
                peak = float(np.interp(best, xs, on - on[0]))
                axes[3].plot([best], [peak], "v", color=color, ms=7)
                axes[3].annotate(f"{best:.1f} deg", (best, peak), xytext=(4, 6),
                                 textcoords="offset points", fontsize=7, color=color)
    if no_mhd is not None:
        ylabels = ylabels + (f"Isp - Isp({LABELS[x][0]} = {result.column(x).min():g}) [s]\n"
                             "(solid MHD on, dotted no MHD)",)
        axes[3].axhline(0.0, color="0.5", lw=0.6)
    for ax, label in zip(axes, ylabels):
        ax.set_ylabel(label)
    axes[-1].set_xlabel(LABELS[x][2])
    if fits:
        _fit_legend(axes[0])
    legend = fig.legend(*axes[0].get_legend_handles_labels(), loc="upper right", fontsize=7,
                        bbox_to_anchor=(1.0, 1.0))
    place_axes(fig, axes, legend)
    return fig


def _percent(result_groups, acc, x, title, *, fits=True):
    """%MHD versus ``x``: result_groups is a list of (SweepResult, group name, values)."""
    a = ACCOUNTING[acc]
    fig, axes = _impulse_figure(title, panels=1, height=4.6, acc=acc)
    ax = axes[0]
    k = 0
    for result, group, values, extra in result_groups:
        for value in values:
            color = f"C{k % 10}"
            k += 1
            xs, ys = _series(result, x, a["percent"], **{group: value}, **extra)
            label = _label(group, value)
            ax.plot(xs, ys, "o-", ms=3, color=color, lw=1.4, label=label)
            if fits and acc == "thesis" and len(xs):
                fine = np.linspace(xs.min(), xs.max(), 100)
                mach, args = _fit_args(group, value, x, fine)
                ax.plot(fine, np.broadcast_to(thesis_fits(mach, **args)["percent_mhd"],
                                              fine.shape), color=color, **FIT_STYLE)
    ax.set_xlabel(LABELS[x][2])
    ax.set_ylabel(f"%MHD (eq. 5.9) [%]\n({a['note']})")
    if fits and acc == "thesis":
        _fit_legend(ax)
    ax.legend(fontsize=7, ncol=2)
    return fig


# --- the figures ----------------------------------------------------------------------

def figure_5_1(results):
    r = results["mach_base"]
    fig, axes = _impulse_figure("Fig. 5.1: ideal scramjet and the modelled engine (no MHD)",
                                panels=1, height=4.8)
    ax = axes[0]
    xs, ideal = _series(r, "mach", "ideal_isp", mhd=False)
    ax.plot(xs, ideal, "k-", lw=1.6, label="ideal scramjet (appendix C)")
    fine = np.linspace(xs.min(), xs.max(), 100)
    ax.plot(fine, ideal_isp_fit(fine), "k", **FIT_STYLE, label="ideal, eq. 6.1 fit")
    xs, isp = _series(r, "mach", "isp", mhd=False)
    ax.plot(xs, isp, "o-", ms=3, color="C0", label="model, stoichiometric (eq. 5.2)")
    xs, bal = _series(r, "mach", "isp_balanced", mhd=False)
    ax.plot(xs, bal, "s--", ms=3, color="C1", label="model, thermally balanced (eq. 5.3)")
    ax.plot(fine, thesis_fits(fine)["isp_no_mhd"], color="C0", **FIT_STYLE,
            label="no MHD, eqs. 6.1 x 6.2 fit")
    ax.set_xlabel(LABELS["mach"][2])
    ax.set_ylabel("specific impulse [s]")
    ax.legend(fontsize=8)
    return fig


def figure_5_2(results):
    r = results["mach_base"]
    fig, axes = _impulse_figure("Fig. 5.2: ideal scramjet, the engine without MHD and the MHD "
                                "base case", panels=1, height=4.8)
    ax = axes[0]
    xs, ideal = _series(r, "mach", "ideal_isp", mhd=False)
    fine = np.linspace(xs.min(), xs.max(), 100)
    fit = thesis_fits(fine)
    ax.plot(xs, ideal, "k-", lw=1.6, label="ideal scramjet (appendix C)")
    ax.plot(fine, fit["ideal_isp"], "k", **FIT_STYLE, label="eq. 6.1 fit")
    xs, isp = _series(r, "mach", "isp", mhd=False)
    ax.plot(xs, isp, "o-", ms=3, color="C0", label="model, no MHD")
    ax.plot(fine, fit["isp_no_mhd"], color="C0", **FIT_STYLE, label="eqs. 6.1 x 6.2 fit")
    xs, isp = _series(r, "mach", "isp", mhd=True)
    ax.plot(xs, isp, "o-", ms=3, color="C3", label="model, MHD base case (Isp, eq. 5.2)")
    ax.plot(fine, fit["isp"], color="C3", **FIT_STYLE, label="eqs. 6.2 - 6.4 fit")
    ax.set_xlabel(LABELS["mach"][2])
    ax.set_ylabel("specific impulse [s]")
    ax.legend(fontsize=8)
    return fig


def _values(result, name):
    return list(result.sweep.parameters[name])


def figure_5_3(results, acc="thesis"):
    r = results["mach_field"]
    return _impulses(r, acc, "mach", "magnetic_field", _values(r, "magnetic_field"),
                     "Fig. 5.3: specific impulses vs Mach number for varying magnetic field\n"
                     "(eta 1.6, sigma 100 S/m, theta_M 0 deg)")


def figure_5_4(results, acc="thesis"):
    r = results["mach_conductivity"]
    return _impulses(r, acc, "mach", "conductivity", _values(r, "conductivity"),
                     "Fig. 5.4: specific impulses vs Mach number for varying conductivity\n"
                     "(B 0.5 T, eta 1.6, theta_M 0 deg)")


def figure_5_5(results, acc="thesis"):
    r = results["mach_load_factor"]
    return _impulses(r, acc, "mach", "load_factor", _values(r, "load_factor"),
                     "Fig. 5.5: specific impulses vs Mach number for varying load factor\n"
                     "(B 0.5 T, sigma 100 S/m, theta_M 0 deg)")


def figure_5_6(results, acc="thesis"):
    groups = [(results[name], group, [v for v in _values(results[name], group)
                                      if v != BASE[group]], {})
              for name, group in (("mach_field", "magnetic_field"),
                                  ("mach_conductivity", "conductivity"),
                                  ("mach_load_factor", "load_factor"))]
    fig = _percent(groups, acc, "mach",
                   "Fig. 5.6: %MHD vs Mach number for MHD generator configurations\n"
                   "(each varies one parameter around B 0.5 T, eta 1.6, sigma 100 S/m)")
    ax = fig.axes[0]
    a = ACCOUNTING[acc]
    xs, ys = _series(results["mach_base"], "mach", a["percent"], mhd=True)
    ax.plot(xs, ys, "k-", lw=2.0, label="MHD base case", zorder=5)
    if acc == "thesis":
        fine = np.linspace(xs.min(), xs.max(), 100)
        ax.plot(fine, thesis_fits(fine)["percent_mhd"], "k", **FIT_STYLE)
    ax.legend(fontsize=7, ncol=2)
    return fig


def _vs(results, name, x, acc, title, no_mhd=None):
    r = results[name]
    return _impulses(r, acc, x, "mach", _values(r, "mach"), title, no_mhd=no_mhd)


VERSUS = {  # (impulses figure, %MHD figure): (sweep, swept input, their titles)
    (7, 8): ("field", "magnetic_field",
             "Fig. 5.7: specific impulses vs magnetic field strength\n"
             "(eta 1.6, sigma 100 S/m, theta_M 0 deg; choke rule)",
             "Fig. 5.8: %MHD vs magnetic field strength (eta 1.6, sigma 100 S/m)"),
    (9, 10): ("conductivity", "conductivity",
              "Fig. 5.9: specific impulses vs gas conductivity\n"
              "(B 0.5 T, eta 1.6, theta_M 0 deg; choke rule)",
              "Fig. 5.10: %MHD vs gas conductivity (B 0.5 T, eta 1.6)"),
    (11, 12): ("load_factor", "load_factor",
               "Fig. 5.11: specific impulses vs load factor\n"
               "(B 0.5 T, sigma 100 S/m, theta_M 0 deg)",
               "Fig. 5.12: %MHD vs load factor (B 0.5 T, sigma 100 S/m)"),
}
"""Figures 5.7-5.12: the impulses and %MHD against one input at M8, M12 and M16."""


def _versus_impulses(sweep, x, title):
    def figure(results, acc="thesis"):
        return _vs(results, sweep, x, acc, title)
    return figure


def _versus_percent(sweep, x, title):
    def figure(results, acc="thesis"):
        r = results[sweep]
        return _percent([(r, "mach", _values(r, "mach"), {})], acc, x, title)
    return figure


def angle_optimum(result: SweepResult, mach: float, column: str = "isp") -> float:
    """Generator angle [deg] maximising ``column`` at ``mach`` (MHD on): the sampled
    maximum refined by the parabola through it and its neighbours."""
    xs, ys = _series(result, "generator_angle_deg", column, mach=mach, mhd=True)
    i = int(np.nanargmax(ys))
    if i == 0 or i == len(xs) - 1:
        return float(xs[i])
    x0, x1, x2 = xs[i - 1:i + 2]
    y0, y1, y2 = ys[i - 1:i + 2]
    denominator = (y0 - 2 * y1 + y2)
    step = x1 - x0
    return float(x1 + 0.5 * step * (y0 - y2) / denominator) if denominator else float(x1)


def figure_5_13(results, acc="thesis"):
    fig = _vs(results, "angle", "generator_angle_deg", acc,
              "Fig. 5.13: specific impulses vs generator expansion angle\n"
              "(B 0.5 T, eta 1.6, sigma 100 S/m; dotted: no MHD)", no_mhd=True)
    return fig


def figure_5_14(results, acc="thesis"):
    r = results["angle"]
    return _percent([(r, "mach", _values(r, "mach"), {"mhd": True})], acc,
                    "generator_angle_deg",
                    "Fig. 5.14: %MHD vs generator expansion angle (B 0.5 T, eta 1.6, "
                    "sigma 100 S/m)")


FIGURES = dict(sorted({
    1: figure_5_1, 2: figure_5_2, 3: figure_5_3, 4: figure_5_4, 5: figure_5_5, 6: figure_5_6,
    13: figure_5_13, 14: figure_5_14,
    **{i: _versus_impulses(sweep, x, title) for (i, _), (sweep, x, title, _) in VERSUS.items()},
    **{j: _versus_percent(sweep, x, title) for (_, j), (sweep, x, _, title) in VERSUS.items()},
}.items()))
"""Figure number -> function(results[, accounting]) -> matplotlib Figure."""

DELIVERED = tuple(range(3, 15))
"""Figures that involve the generator's power, drawn again with the delivered power."""


def figure_files(output_dir) -> list[tuple]:
    """(figure number, accounting, path) of every figure :func:`make_figures` writes."""
    out = Path(output_dir)
    files = []
    for number in FIGURES:
        files.append((number, "thesis", out / f"fig5_{number:02d}.png"))
        if number in DELIVERED:
            files.append((number, "delivered", out / f"fig5_{number:02d}_delivered.png"))
    return files


_RESULTS: dict = {}
"""The sweeps the drawing processes read (set before they are forked)."""


def _draw(task) -> Path:
    number, accounting, path = task
    figure = FIGURES[number]
    save(figure(_RESULTS) if accounting == "thesis" else figure(_RESULTS, accounting), path)
    return path


def draw_figures(results: dict, files, workers: int = 1) -> list[Path]:
    """Draw ``files`` (from :func:`figure_files`) from the sweeps ``results``: in this
    process, or in ``workers`` processes forked once the sweeps are loaded (each starts
    with them and matplotlib imported) where the platform forks. The same files either
    way; forking pays only when cores are idle (docs/performance.md)."""
    import multiprocessing

    _RESULTS.clear()
    _RESULTS.update(results)
    try:
        if workers < 2 or "fork" not in multiprocessing.get_all_start_methods():
            return [_draw(task) for task in files]
        with multiprocessing.get_context("fork").Pool(workers) as pool:
            return pool.map(_draw, files, chunksize=1)
    finally:
        _RESULTS.clear()


def make_figures(output_dir, *, jobs: int = 1, progress: bool = True, sweeps_dir=None,
                 draw_workers: int | None = None) -> list[Path]:
    """Run the figure sweeps and write every figure as PNG; returns the files written.

    ``output_dir/fig5_NN.png`` (thesis accounting), ``output_dir/fig5_NN_delivered.png``
    (delivered power, figures 5.3-5.14) and the sweeps' files under ``output_dir/sweeps``.
    ``jobs`` processes run the sweeps, ``draw_workers`` (default ``jobs``) draw the figures.
    """
    out = Path(output_dir)
    out.mkdir(parents=True, exist_ok=True)
    results = run_figure_sweeps(out, jobs=jobs, progress=progress, sweeps_dir=sweeps_dir)
    workers = jobs if draw_workers is None else draw_workers
    return draw_figures(results, figure_files(out), workers)


__all__ = ["FIGURES", "SWEEPS", "angle_optimum", "draw_figures",
           "figure_files", "ideal_isp_fit", "make_figures", "run_figure_sweeps",
           "thesis_fits"]
