"""perpgyro.plot.campbell with the Agg backend: what is drawn is the sweep's data."""

import numpy as np
import pytest

matplotlib = pytest.importorskip("matplotlib")
matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402

import perpgyro  # noqa: E402
import perpgyro.plot  # noqa: E402


def test_campbell_draws_every_branch_and_renders(tmp_path):
    s = perpgyro.sweep(perpgyro.grid(0, 800, 4), base="circular-plate")
    ax = perpgyro.plot.campbell(s, orders=[1])
    lines = ax.get_lines()
    assert len(lines) == 6 + 1
    for k in range(6):
        assert np.array_equal(lines[k].get_ydata(), s.omega[:, k], equal_nan=True)
    assert np.allclose(lines[6].get_ydata(), s.Omega)
    assert ax.get_title() == "Perpendicular gyroscope, circular-plate base, L = 0.5 m"
    assert [t.get_text() for t in ax.get_legend().get_texts()][:2] == ["$\\omega_{1}$", "$\\omega_{2}$"]
    path = tmp_path / "campbell.png"
    ax.figure.savefig(path, dpi=60)
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    plt.close(ax.figure)


def test_campbell_options():
    s = perpgyro.sweep(perpgyro.grid(0, 100, 1), model="parallel")
    fig, ax = plt.subplots()
    out = perpgyro.plot.campbell(s, ax, branches=[2, 3], omega_range=(0, 80), title="",
                                 legend=["b", "c"])
    assert out is ax and len(ax.get_lines()) == 2
    assert ax.get_ylim() == (0, 80) and ax.get_title() == ""
    assert [t.get_text() for t in ax.get_legend().get_texts()] == ["b", "c"]
    with pytest.raises(ValueError, match="not a branch of this sweep"):
        perpgyro.plot.campbell(s, ax, branches=[6])
    with pytest.raises(ValueError, match="2 labels for 1 branches"):
        perpgyro.plot.campbell(s, ax, branches=[1], legend=["a", "b"])
    with pytest.raises(ValueError, match="omega_range"):
        perpgyro.plot.campbell(s, ax, omega_range=(5, 1))
    plt.close(fig)
    # the parallel gyroscope has no Z-beam: no L in its title
    ax = perpgyro.plot.campbell(s)
    assert ax.get_title() == "Parallel gyroscope, clamped base"
    plt.close(ax.figure)


def test_modes_draws_each_tip_orbit(tmp_path):
    m = perpgyro.modes(1000.0)
    axes = perpgyro.plot.modes(m)
    assert len(axes) == 6
    # the drawn orbit is the tip's (u, v) amplitude turned over one period
    x, y = axes[5].get_lines()[0].get_data()
    assert np.isclose(x[0], m["tip"][5, 0].real) and np.isclose(y[0], m["tip"][5, 1].real)
    assert "forward whirl" in axes[5].get_title()
    axes[0].figure.savefig(tmp_path / "modes.png", dpi=60)
    plt.close(axes[0].figure)
    with pytest.raises(ValueError, match="not a branch"):
        perpgyro.plot.modes(perpgyro.modes(10.0, model="parallel"), branches=[6])
