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


# The DOFs whose orbit turns about the spin axis, per model (the tool's orbit planes).
_ORBIT = {"perpendicular": ("u", "v"), "ex-ctbc": ("u", "v"), "parallel": ("v", "w")}


def modes(modes, axes=None, *, branches=None):
    """Draws the tip orbit of each branch of ``perpgyro.modes(...)`` over one period, in the
    plane normal to the spin axis, with its whirl; returns the axes (one per branch drawn)."""
    import matplotlib.pyplot as plt

    a, b = (modes["dofs"].index(n) for n in _ORBIT[modes["model"]])
    shown = list(modes["branch"]) if branches is None else [int(k) for k in branches]
    rows = {int(k): i for i, k in enumerate(modes["branch"])}
    for k in shown:
        if k not in rows:
            raise ValueError(f"branches: {k} is not a branch of these modes")
    if axes is None:
        _, axes = plt.subplots(1, len(shown), figsize=(2.6 * len(shown), 3.0),
                               constrained_layout=True, squeeze=False)
        axes = axes[0]
    if len(axes) != len(shown):
        raise ValueError(f"{len(axes)} axes for {len(shown)} branches")
    phase = np.linspace(0, 2 * np.pi, 181)
    turn = np.exp(1j * phase)
    for ax, k in zip(axes, shown):
        i = rows[k]
        x, y = (turn * modes["tip"][i, a]).real, (turn * modes["tip"][i, b]).real
        ax.plot(x, y, color=f"C{k - 1}", lw=1.5)
        if np.isfinite(x).all():
            ax.annotate("", (x[8], y[8]), (x[0], y[0]),
                        arrowprops={"arrowstyle": "->", "color": f"C{k - 1}"})
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_title(f"branch {k}: {modes['omega'][i]:.5g} rad/s\n{modes['whirl'][i]} whirl, "
                     f"ellipticity {modes['ellipticity'][i]:.2g}", fontsize="small")
        names = _ORBIT[modes["model"]]
        ax.set_xlabel(f"tip {names[0]}", fontsize="small")
        ax.set_ylabel(f"tip {names[1]}", fontsize="small")
        ax.tick_params(labelsize="x-small")
        ax.grid(True, lw=0.3, alpha=0.5)
    return axes
