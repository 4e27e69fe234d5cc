"""Eigenfrequency branches of the perpendicular gyroscope (Madine & Colquitt 2024).

The functions take the model's parameters as keywords: the command-line tool's option names
with ``-`` as ``_`` (``H``, ``L``, ``ax``, ``junction_angle``, ``thickness``, ``side_y``, ...),
plus ``model`` and ``base``. Unset parameters take the paper's Table 1 values; ``None`` means
unset. Every value is checked as the tool checks it: a value out of range raises ValueError
with the tool's message, an unknown keyword or a value of the wrong type raises TypeError.

    >>> import perpgyro
    >>> s = perpgyro.sweep(perpgyro.grid(0, 1600, 1), L=0.5)
    >>> s.omega.shape
    (1601, 6)
"""

import enum as _enum

import numpy as _np

from . import _core
from ._study import Study, study
from ._sweep import Sweep

__version__ = _core.__version__
__all__ = [
    "Status", "Sweep", "Study", "grid", "sweep", "study", "map", "modes", "crossings", "sensitivity", "critical",
    "asymptotes", "base_springs", "parameters", "models", "check",
]

Status = _enum.IntEnum("Status", [(n, i) for i, n in enumerate(_core.status_names)])
Status.__doc__ = """Outcome of a root or a point; ok, multiple and ill_conditioned are usable
(multiple: a repeated root; ill_conditioned: accurate to 1e-6 only), not_converged and failed
are not (their omega is NaN)."""


def parameters():
    """The parameter table: one dict per parameter (keyword, option, member, what, unit, range,
    plate, default, unset), in the tool's help order."""
    return _core.table()


def models():
    """{name: (branches, title)} of every model."""
    return {name: (n, title) for name, n, title in _core.models}


def check(**params):
    """Raises as the solvers would (ValueError, TypeError) unless the parameters are valid."""
    _core.check(params)


def grid(omin=0.0, omax=1600.0, step=1.0):
    """The tool's Omega grid: omin, omin + step, ..., up to omax (included when on the grid).
    Decimal steps give the decimals meant (0.1 + 2*0.1 is 0.3), exactly as ``perpgyro sweep``."""
    return _core.grid(float(omin), float(omax), float(step))


def _gyricities(Omega):
    if Omega is None:
        return grid()
    if _np.iscomplexobj(Omega):
        raise TypeError("Omega must be real, got complex values")
    a = _np.asarray(Omega, dtype=_np.float64)
    if a.ndim == 0:
        a = a.reshape(1)
    return _np.ascontiguousarray(a)


def _threads(threads):
    if isinstance(threads, bool) or not isinstance(threads, (int, _np.integer)) or threads < 0:
        raise ValueError(f"threads must be an int >= 0 (0: all cores), got {threads!r}")
    return int(threads)


def _n_branches(n):
    """The tool's --n-branches: None (0, the default), or an integer in 1..200."""
    if n is None:
        return 0
    if isinstance(n, bool) or not isinstance(n, (int, _np.integer)) or not 1 <= n <= 200:
        raise ValueError(f"n_branches must be an integer in [1, 200], got {n!r}")
    return int(n)


def sweep(Omega=None, *, threads=0, n_branches=None, **params):
    """The eigenfrequencies at every gyricity of ``Omega`` [rad/s] (1-D; default: ``grid()``).

    Returns a Sweep. Where ``Omega`` is ``grid(omin, omax, step)``, the values are those of
    ``perpgyro sweep --omin .. --omax .. --step ..`` bit for bit, whatever ``threads``.
    ``n_branches``: the lowest branches to compute, 1..200, as the tool's --n-branches
    (default: all six, five for the parallel model). Beams with mass (``rho_x``, ``rho_z``
    [kg/m^3], 0 by default) have as many as asked; every one is certified by the
    Wittrick-Williams count.
    """
    Omega = _gyricities(Omega)
    omega, root_status, status = _core.sweep(Omega, params, _threads(threads),
                                             _n_branches(n_branches))
    return Sweep(Omega, omega, root_status, status, params)


def map(name, values, Omega=None, *, threads=0, client=None, chunk=1000, **params):
    """The branches over ``Omega`` for each value of the parameter ``name`` (a keyword): a
    Study of one set per value, as ``perpgyro map --vary``, with ``.values`` and ``.name``."""
    keywords = [k for k in _core.keywords() if k not in ("model", "base")]  # the numbers
    if name not in keywords:
        raise ValueError(f"map: unknown parameter {name!r}; one of {', '.join(keywords)}")
    if name in params:
        raise TypeError(f"map: {name} is varied; do not also give it as a keyword")
    values = _np.asarray(values, dtype=_np.float64).reshape(-1)
    result = study({name: values}, Omega, threads=threads, client=client, chunk=chunk, **params)
    result.name, result.values = name, values
    return result


def sensitivity(Omega, names, *, threads=0, n_branches=None, **params):
    """d omega_k / d p at every gyricity of ``Omega`` for each p of ``names`` (keywords, or
    "Omega" for the branch slope), in rad/s per unit of p (per degree for junction_angle):
    {name: array (n, N)}, NaN where a root is multiple or unusable. With beams with mass
    (rho_x, rho_z) the ``n_branches`` lowest (default 6, 5 for model="parallel"), every
    parameter, the densities included, as ``perpgyro sweep --sensitivity``. The parallel model
    has no Z-beam and no junction: L, junction_angle, az, Ez, Gz and rho_z are refused."""
    if isinstance(names, str):
        names = [names]
    names = list(names)
    Omega = _gyricities(Omega)
    d = _core.sensitivity(Omega, names, params, _threads(threads), _n_branches(n_branches))
    return {n: d[:, :, i] for i, n in enumerate(names)}


def modes(Omega, *, n_branches=None, **params):
    """The modes of every branch at the gyricity ``Omega`` [rad/s], as ``perpgyro modes``:
    a dict of per-branch arrays: branch, omega, whirl (forward, backward, linear, undetermined:
    the tip orbit's sense relative to the spin), ellipticity, residual, status, sense,
    axis_whirl, axis_ellipticity, and tip (branches, dofs) complex amplitudes of the tip DOFs
    named by ``dofs`` (the largest real and 1). On the perpendicular model (any junction angle,
    massless or with mass) also junction_whirl, junction_ellipticity, junction (branches, 6;
    then the largest junction amplitude is 1) and base (branches, 3: U_p, phi_y, phi_z). With
    beams with mass (rho_x, rho_z) the ``n_branches`` lowest branches (1..200, default 6, or 5
    for the parallel model, whose tip is the X-beam's top), as ``perpgyro modes --n-branches``.
    A branch without a single mode (a multiple or unusable root) has NaN amplitudes and whirl
    undetermined."""
    if isinstance(Omega, bool) or _np.ndim(Omega) != 0:
        raise TypeError(f"Omega must be one real number, got {type(Omega).__name__}")
    d = _core.modes(float(Omega), params, _n_branches(n_branches))
    for key in ("whirl", "axis_whirl", "junction_whirl"):
        if key in d:
            d[key] = _np.asarray(d[key], dtype=object)
    d["Omega"] = float(Omega)
    d["model"] = params.get("model") or "perpendicular"
    return d


def crossings(Omega=None, *, threads=0, n_branches=None, **params):
    """Every local minimum of each gap omega_{k+1} - omega_k over the grid ``Omega`` (the
    points of ``grid(omin, omax, step)``; default ``grid()``), located to 1e-9 rad/s in Omega,
    as ``perpgyro sweep --crossings``: a dict of arrays lower_branch, upper_branch, Omega,
    Omega_error, gap, omega_lower, omega_upper, kind (avoided, crossing, at_end, not_located)
    and status, one entry per minimum, in order of Omega. With beams with mass (rho_x, rho_z)
    those of the ``n_branches`` lowest branches (default 6, 5 for model="parallel")."""
    Omega = _gyricities(Omega)
    n = len(Omega)
    step = float(f"{(Omega[-1] - Omega[0]) / (n - 1):.12g}") if n > 1 else 1.0
    if n == 0 or not _np.array_equal(grid(Omega[0], Omega[-1], step), Omega):
        raise ValueError("crossings: Omega must be the points of a grid: "
                         "perpgyro.grid(omin, omax, step)")
    d = _core.crossings(float(Omega[0]), float(Omega[-1]), step, params, _threads(threads),
                        _n_branches(n_branches))
    d["kind"] = _np.asarray(d["kind"], dtype=object)
    return d


def critical(orders, *, n_branches=None, **params):
    """The exact crossings of every branch with the lines omega = k Omega, k in ``orders``:
    a dict of arrays order, branch, Omega, omega, status (one entry per crossing) and
    ``missing``, per order the reason a branch has no crossing ("none" when every one has).
    With beams with mass (rho_x, rho_z) the crossings of the ``n_branches`` lowest branches
    (1..200, default 6; the tool's critical --n-branches), each located on the count of
    the branches below the line; ``missing`` is then "above_line" for an order where some of
    them never meet it."""
    orders = [float(k) for k in _np.atleast_1d(_np.asarray(orders, dtype=_np.float64))]
    return _core.critical(orders, params, _n_branches(n_branches))


def asymptotes(*, n_branches=None, **params):
    """The high-spin asymptotes per branch: kind (precession, locked, nutation), branch,
    coefficient (omega_1 ~ c/|Omega|, the middle branches ~ c, the nutation ~ c*|Omega|),
    correction (omega = asymptote*(1 + correction/Omega^2 + ...)), and nutation_offset.
    With beams with mass (rho_x, rho_z) the rows are branches 1..``n_branches`` (1..200,
    default 6, 5 for model="parallel"; the tool's asymptotes --n-branches), the precession
    and the frequencies with the tip's tilts held, then the nutation with branch 0: it rises
    through the others, and its correction and nutation_offset are NaN."""
    return _core.asymptotes(params, _n_branches(n_branches))


def base_springs(**params):
    """The base's springs on the X-beam (k_axial [N/m], k_tilt_y, k_tilt_z [N m/rad]; infinite
    on the clamped base), their estimated errors and the plate solve's status."""
    return _core.base_springs(params)
