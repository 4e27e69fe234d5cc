"""Campbell diagrams with matplotlib (imported only when a plot is drawn)."""

import numpy as np

from . import _core


def _title(sweep):
    p = sweep.params
    titles = {name: title for name, _, title in _core.models}
    where = f"{p['base']} base"
    if p["model"] != "parallel":  # the parallel gyroscope has no Z-beam
        where += f", L = {p['L']:g} m"
    return f"{titles[p['model']]}, {where}"


def campbell(sweep, ax=None, *, branches=None, omega_range=None, title=None, legend=True,
             orders=(), **line_kw):
    """Draws the branches omega_k(Omega) of a Sweep on ``ax`` (default: a new figure's axes)
    and returns the axes.

    ``branches``: the 1-based branches to draw (default: all); ``omega_range``: (lo, hi) of the
    omega axis [rad/s]; ``title``: None for the model, base and L, "" for none; ``legend``:
    True, False, or one label per branch drawn; ``orders``: excitation orders k, drawn as the
    lines omega = k Omega. Unusable roots (NaN) leave gaps. Other keywords go to ``ax.plot``.
    """
    import matplotlib.pyplot as plt

    n = sweep.branches
    shown = list(range(1, n + 1)) if branches is None else [int(k) for k in branches]
    for k in shown:
        if not 1 <= k <= n:
            raise ValueError(f"branches: {k} is not a branch of this sweep (1..{n})")
    labels = None
    if legend is not True and legend is not False:
        labels = list(legend)
        if len(labels) != len(shown):
            raise ValueError(f"legend: {len(labels)} labels for {len(shown)} branches")
    if ax is None:
        _, ax = plt.subplots(figsize=(7, 4.5))
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for i, k in enumerate(shown):
        kw = {"color": colors[(k - 1) % len(colors)], "lw": 1.5, **line_kw}
        ax.plot(sweep.Omega, sweep.omega[:, k - 1],
                label=labels[i] if labels else f"$\\omega_{{{k}}}$", **kw)
    for k in orders:
        if not k > 0:
            raise ValueError(f"orders: each must be > 0, got {k}")
        ax.plot(sweep.Omega, k * np.asarray(sweep.Omega), color="0.5", lw=0.8, ls="--",
                label=f"$\\omega = {k:g}\\,\\Omega$")
    ax.set_xlabel(r"gyricity $\Omega$ [rad/s]")
    ax.set_ylabel(r"eigenfrequency $\omega$ [rad/s]")
    if len(sweep.Omega):
        ax.set_xlim(sweep.Omega.min(), sweep.Omega.max())
    if omega_range is not None:
        lo, hi = omega_range
        if not 0 <= lo < hi:
            raise ValueError(f"omega_range must be (lo, hi) with 0 <= lo < hi, got {omega_range}")
        ax.set_ylim(lo, hi)
    else:
        drawn = sweep.omega[:, [k - 1 for k in shown]]
        top = np.nanmax(drawn) if np.isfinite(drawn).any() else 1.0
        ax.set_ylim(0, 1.05 * top)
    ax.set_title(_title(sweep) if title is None else title)
    if legend is not False:
        ax.legend(loc="best", fontsize="small")
    ax.grid(True, lw=0.3, alpha=0.5)
    return ax
