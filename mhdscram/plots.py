"""Figures. Each function takes an optional ``ax``/``fig``, returns the Figure and never shows it."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")  # files, not windows: the CLI and the tests have no display
import matplotlib.pyplot as plt  # noqa: E402

COMPONENTS = ("inlet", "combustor", "generator", "nozzle")


def profile_figure(result, title: str | None = None):
    """Mach number, static temperature and pressure along the flowpath of an EngineResult,
    and the generator's load voltage E_y h, axial current J_x A and electrode drop.

    Component boundaries are shaded; x is measured from the vehicle nose [m].
    """
    profiles = result.profiles
    fig, axes = plt.subplots(4, 1, sharex=True, figsize=(7.5, 9.5), constrained_layout=True)
    series = (("mach", "Mach number [-]", 1.0), ("temperature", "static temperature [K]", 1.0),
              ("pressure", "static pressure [kPa]", 1e-3))
    x = profiles["x"]
    _generator_panel(axes[3], result)
    for ax, (name, label, factor) in zip(axes, series):
        ax.plot(x, profiles[name] * factor, color="C0", lw=1.6)
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    _shade_components(axes, result)
    axes[1].axhline(3500.0, color="C3", lw=0.8, ls="--", label="3500 K")
    axes[0].axhline(1.0, color="0.4", lw=0.8, ls=":")
    axes[2].set_yscale("log")
    axes[-1].set_xlabel("distance from the nose x [m]")
    fig.suptitle(title or (f"M0 = {result.mach:g}: B = {result.magnetic_field:.3g} T, "
                                f"eta = {result.load_factor:.3g}, theta_M = "
                                f"{result.generator_angle_deg:.3g} deg"))
    return fig


def _generator_panel(ax, result):
    """E_y h, J_x A and the electrode drop over the generator (its stations from the nose)."""
    rows = result.generator_profiles
    if not rows:
        return
    start = result.profiles["x"][2] + result.options["lengths"][0]
    x = start + rows["x"]
    ax.plot(x, rows["faraday_voltage"], color="C0", lw=1.6, label="load voltage E_y h [V]")
    ax.plot(x, rows["electrode_drop"], color="C3", lw=1.2, label="electrode drop [V]")
    ax.plot(x, rows["hall_current"], color="C2", lw=1.2, ls="--", label="J_x A [A]")
    ax.set_ylabel("generator [V], [A]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="upper left")


def _shade_components(axes, result):
    x = result.profiles["x"]
    inlet_end = x[2]
    lengths = result.options.get("lengths")
    edges = [0.0, inlet_end] + ([inlet_end + s for s in lengths] if lengths else [])
    for ax in axes:
        for i in range(len(edges) - 1):
            if i % 2:
                ax.axvspan(edges[i], edges[i + 1], color="0.92", zorder=0)
    for left, right, name in zip(edges[:-1], edges[1:], COMPONENTS):
        axes[0].text(0.5 * (left + right), 1.02, name, transform=axes[0].get_xaxis_transform(),
                     ha="center", va="bottom", fontsize=7, color="0.35",
                     rotation=0 if right - left > 1.0 else 45)


MARGINS = {"left": 1.05, "right": 0.15, "bottom": 0.55, "top": 0.15, "gap": 0.12}
"""Fixed margins [in] of :func:`place_axes`: room for two-line y labels beside five-digit
tick labels, the x label, and the gap between stacked panels."""
TITLE_LINE = 10.0 * 1.3 / 72.0
"""Height [in] of one line of a 10-pt figure title."""


def place_axes(fig, axes, legend=None) -> None:
    """Stack ``axes`` (one column) in ``fig`` with the fixed :data:`MARGINS`, below the
    figure title's lines and, given a figure ``legend``, left of it (its width measured
    from its own text alone).

    This replaces a layout engine: constrained layout measures every tick label of every
    axes twice per figure, about a quarter of the drawing time of these figures."""
    width, height = fig.get_size_inches()
    title = fig.get_suptitle()
    top = MARGINS["top"] + (title.count("\n") + 1) * TITLE_LINE if title else MARGINS["top"]
    right = MARGINS["right"]
    if legend is not None:
        box = legend.get_window_extent(fig.canvas.get_renderer())
        right += box.width / fig.dpi
    n = len(axes)
    panel = (height - MARGINS["bottom"] - top - (n - 1) * MARGINS["gap"]) / n
    fig.subplots_adjust(left=MARGINS["left"] / width, right=1.0 - right / width,
                        bottom=MARGINS["bottom"] / height, top=1.0 - top / height,
                        hspace=MARGINS["gap"] / panel)


PNG_COMPRESSION = 1
"""zlib level of the PNG files: lossless at every level; 1 encodes a figure in about 2/3 of
the time of the default 6 for files about 5 % larger."""


def save(fig, path) -> None:
    """Write ``fig`` to ``path`` (PNG) at 120 dpi, whole (a temporary file renamed into
    place: :func:`mhdscram.output.temporary`), and close it."""
    from .output import temporary

    try:
        with temporary(path) as spare:
            fig.savefig(spare, format="png", dpi=120,
                        pil_kwargs={"compress_level": PNG_COMPRESSION})
    finally:
        plt.close(fig)
