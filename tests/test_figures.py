"""The thesis' figures 5.1-5.14 from our own sweeps, and the section 5 trends they show."""

import time

import numpy as np
import pytest

from mhdscram.studies.figures import (DELIVERED, FIGURES, angle_optimum, ideal_isp_fit,
                              make_figures, run_figure_sweeps, thesis_fits)
from mhdscram.studies.sweep import Sweep, run_sweep


@pytest.fixture(scope="module")
def figures(tmp_path_factory):
    out = tmp_path_factory.mktemp("figures")
    start = time.perf_counter()
    files = make_figures(out, progress=False)
    return out, files, time.perf_counter() - start


@pytest.fixture(scope="module")
def sweeps(figures):
    out, _, _ = figures
    return run_figure_sweeps(out, progress=False)  # every point reused from the journals


def test_every_figure_file_is_written(figures):
    out, files, elapsed = figures
    expected = ({f"fig5_{n:02d}.png" for n in FIGURES}
                | {f"fig5_{n:02d}_delivered.png" for n in DELIVERED})
    assert {f.name for f in files} == expected and len(files) == 26
    for f in files:
        assert f.stat().st_size > 20_000, f  # a real plot, not an empty canvas
        assert f.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert elapsed < 180


def test_figure_sweeps_all_succeed(sweeps):
    for name, result in sweeps.items():
        assert not result.failed, (name, result.failed[:1])
        assert result.computed == 0  # the second run reuses every finished point


def test_figures_command_reuses_the_sweeps(figures, capsys):
    """``mhdscram figures -o DIR`` (the command line) on the folder of the first run."""
    from mhdscram.cli import main

    out, _, _ = figures
    assert main(["figures", "-o", str(out)]) == 0
    assert "wrote 26 figures" in capsys.readouterr().out


def _curve(result, x, y, **where):
    rows = sorted(result.select(**where), key=lambda r: r[x])
    return np.array([r[x] for r in rows]), result.column(y, rows)


CURVES = {  # figure: (sweep, x, one curve per value of, extra selection, panels' columns)
    3: ("mach_field", "mach", "magnetic_field", {}, ("isp", "mhd_isp", "total_isp")),
    4: ("mach_conductivity", "mach", "conductivity", {}, ("isp", "mhd_isp", "total_isp")),
    5: ("mach_load_factor", "mach", "load_factor", {}, ("isp", "mhd_isp", "total_isp")),
    7: ("field", "magnetic_field", "mach", {}, ("isp", "mhd_isp", "total_isp")),
    8: ("field", "magnetic_field", "mach", {}, ("percent_mhd",)),
    9: ("conductivity", "conductivity", "mach", {}, ("isp", "mhd_isp", "total_isp")),
    10: ("conductivity", "conductivity", "mach", {}, ("percent_mhd",)),
    11: ("load_factor", "load_factor", "mach", {}, ("isp", "mhd_isp", "total_isp")),
    12: ("load_factor", "load_factor", "mach", {}, ("percent_mhd",)),
    13: ("angle", "generator_angle_deg", "mach", {"mhd": True}, ("isp", "mhd_isp", "total_isp")),
    14: ("angle", "generator_angle_deg", "mach", {"mhd": True}, ("percent_mhd",)),
}
LEGEND = {"mach": "M0 = {:g}", "magnetic_field": "B = {:g} T", "conductivity": "sigma = {:g} S/m",
          "load_factor": "eta = {:g}"}


@pytest.mark.parametrize("accounting", ["thesis", "delivered"])
@pytest.mark.parametrize("number", sorted(CURVES))
def test_each_figure_draws_its_sweeps_columns(sweeps, number, accounting):
    """Every curve of figures 5.3-5.14 is the sweep's column for its panel and legend entry
    (the delivered set: the ``*_delivered`` columns), and the title names the accounting."""
    import matplotlib.pyplot as plt

    sweep, x, group, extra, columns = CURVES[number]
    if accounting == "delivered":
        columns = tuple(c if c == "isp" else f"{c}_delivered" for c in columns)
    fig = FIGURES[number](sweeps, accounting)
    try:
        title = fig.get_suptitle()
        assert ("power delivered to the load" in title) == (accounting == "delivered"), title
        assert ("eq. 5.4" in title) == (accounting == "thesis"), title
        values = sorted(sweeps[sweep].sweep.parameters[group])
        for ax, column in zip(fig.axes, columns):
            drawn = {line.get_label(): line for line in ax.get_lines() if line.get_marker() == "o"}
            assert len(drawn) == len(values), (column, sorted(drawn))
            for value in values:
                xs, ys = _curve(sweeps[sweep], x, column, **{group: value}, **extra)
                line = drawn[LEGEND[group].format(value)]
                np.testing.assert_array_equal(line.get_xdata(), xs)
                np.testing.assert_array_equal(line.get_ydata(), ys)
    finally:
        plt.close(fig)


@pytest.mark.parametrize("sweep, x", [("field", "magnetic_field"),
                                      ("conductivity", "conductivity"),
                                      ("load_factor", "load_factor")])
@pytest.mark.parametrize("mach", [8, 12, 16])
def test_isp_falls_and_mhd_isp_rises(sweeps, sweep, x, mach):
    """Section 5.3-5.5: Isp decreases and MHD_sp increases with B, sigma and eta."""
    _, isp = _curve(sweeps[sweep], x, "isp", mach=mach)
    _, mhd = _curve(sweeps[sweep], x, "mhd_isp", mach=mach)
    xs, delivered = _curve(sweeps[sweep], x, "mhd_isp_delivered", mach=mach)
    assert np.all(np.diff(isp) < 0)
    assert np.all(np.diff(mhd) > 0)
    if x == "load_factor":  # delivered power peaks near eta = 2 (model-notes.md)
        assert 1.8 <= xs[np.argmax(delivered)] <= 2.2
    else:
        assert np.all(np.diff(delivered) > 0)


@pytest.mark.parametrize("mach", [8, 12, 16])
def test_thesis_total_isp_rises_with_conductivity_and_load_factor(sweeps, mach):
    """Sections 5.4-5.5 (thesis accounting): total Isp grows with sigma and eta. With the
    power delivered to the load it falls instead (the Joule heat is not output)."""
    for sweep, x in (("conductivity", "conductivity"), ("load_factor", "load_factor")):
        _, total = _curve(sweeps[sweep], x, "total_isp", mach=mach)
        _, delivered = _curve(sweeps[sweep], x, "total_isp_delivered", mach=mach)
        assert total[-1] > total[0]
        assert delivered[-1] < delivered[0]


@pytest.mark.parametrize("mach", [8, 12, 16])
@pytest.mark.parametrize("column", ["percent_mhd", "percent_mhd_delivered"])
def test_percent_mhd_is_linear_in_the_generator_angle(sweeps, mach, column):
    """Section 5.6 / fig. 5.14: %MHD varies linearly with theta_M."""
    x, y = _curve(sweeps["angle"], "generator_angle_deg", column, mach=mach, mhd=True)
    slope, intercept = np.polyfit(x, y, 1)
    residual = y - (slope * x + intercept)
    r2 = 1.0 - residual.var() / y.var()
    assert r2 > 0.99 and slope > 0  # measured: >= 0.9998 (thesis), >= 0.9988 (delivered)


def test_percent_mhd_rises_faster_with_angle_at_higher_mach(sweeps):
    slopes = [np.polyfit(*_curve(sweeps["angle"], "generator_angle_deg", "percent_mhd",
                                 mach=m, mhd=True), 1)[0] for m in (8, 12, 16)]
    assert slopes[0] < slopes[1] < slopes[2]


def test_no_mhd_isp_rises_with_the_generator_angle(sweeps):
    """Section 5.6: without MHD an expanding generator acts as extra closed nozzle."""
    for mach in (8, 12, 16):
        _, isp = _curve(sweeps["angle"], "generator_angle_deg", "isp", mach=mach, mhd=False)
        assert np.all(np.diff(isp) > 0)


def test_isp_optimum_in_generator_angle(sweeps):
    """Section 5.6: with MHD (base case) Isp rises to ~6 deg at M12, ~3 deg at M16 and then
    falls; at M8 it rises throughout 0-15 deg.

    Our model agrees at M8 (no interior optimum) and at M12 (6.3 deg); at M16 its optimum is
    at about 0.6 deg, not 3 deg: the Isp curve is very flat there (254.0 s at 0 and 1 deg,
    252.5 s at 3 deg), so a small difference in the MHD loss moves the peak a lot. The test
    pins what the model does; the thesis' angle is not tuned for.
    """
    angle = sweeps["angle"]
    assert angle_optimum(angle, 8) == 15.0
    assert angle_optimum(angle, 12) == pytest.approx(6.0, abs=1.0)
    m16 = angle_optimum(angle, 16)
    assert 0.0 < m16 < 1.5
    # the optimum with MHD lies below the thesis' M16 value but the ordering holds:
    assert m16 < angle_optimum(angle, 12) < angle_optimum(angle, 8)


def test_section_5_2_mhd_costs_isp(sweeps):
    """Section 5.1-5.2: the base case costs 26.4 s of Isp at M8 and 108 s at M16."""
    r = sweeps["mach_base"]
    _, off = _curve(r, "mach", "isp", mhd=False)
    _, on = _curve(r, "mach", "isp", mhd=True)
    assert off[0] - on[0] == pytest.approx(26.4, rel=0.05)
    assert off[-1] - on[-1] == pytest.approx(108.0, rel=0.05)


def test_curve_fits_match_the_thesis_numbers():
    """Eqs. 6.3 / 6.4 at the M8 base case give 34.9 / 29.6 s (docs/model-notes.md, Reference results)."""
    fit = thesis_fits(8.0)
    assert fit["mhd_isp"] == pytest.approx(34.9, abs=0.05)
    assert fit["isp_loss"] == pytest.approx(29.6, abs=0.05)
    assert ideal_isp_fit(8.0) == pytest.approx(fit["ideal_isp"])


def test_dask_cluster_gives_the_serial_results(tmp_path):
    distributed = pytest.importorskip("distributed")
    sweep = Sweep("dask", "evaluate", {"choke_rule": True},
                  {"mach": [8, 12], "magnetic_field": [0.25, 0.5, 1.0], "load_factor": [1.6, 0.5]})
    serial = run_sweep(sweep, tmp_path / "serial", progress=False)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster:
        on_dask = run_sweep(sweep, tmp_path / "dask", scheduler=cluster.scheduler_address,
                            progress=False)
    assert on_dask.csv_path.read_text() == serial.csv_path.read_text()


def test_forked_drawing_gives_the_serial_files(sweeps, tmp_path):
    """The figures drawn in two forked processes are pixel for pixel those drawn in this one
    (each worker starts from the same loaded sweeps)."""
    from PIL import Image

    from mhdscram.studies.figures import draw_figures, figure_files

    pixels = {}
    for workers in (1, 2):
        files = figure_files(tmp_path / str(workers))[4:7]  # figs 5.4, 5.4 delivered, 5.5
        (tmp_path / str(workers)).mkdir()
        written = draw_figures(sweeps, files, workers)
        assert written == [path for _, _, path in files]
        pixels[workers] = [np.asarray(Image.open(path)) for path in written]
    for serial, forked in zip(pixels[1], pixels[2]):
        np.testing.assert_array_equal(serial, forked)
