"""Many parameter sets on one gyricity grid, here or on a Dask cluster."""

import numpy as np

from . import _core


def _sets_list(param_sets):
    """A list of dicts, or a dict of equal-length sequences (scalars apply to every set), as a
    list of dicts."""
    if isinstance(param_sets, dict):
        lengths = {k: len(v) for k, v in param_sets.items()
                   if not isinstance(v, str) and np.ndim(v) > 0}
        if len(set(lengths.values())) > 1:
            raise ValueError(f"study: the sequences of the sets differ in length: {lengths}")
        n = next(iter(lengths.values()), 1)
        # tolist: Python floats, made faster than NumPy scalars
        columns = {k: ((v.tolist() if isinstance(v, np.ndarray) else list(v)) if k in lengths
                       else [v] * n) for k, v in param_sets.items()}
        return [dict(zip(columns, row)) for row in zip(*columns.values())] if columns else [{}] * n
    if isinstance(param_sets, (str, bytes)) or not hasattr(param_sets, "__iter__"):
        raise TypeError("study: param_sets must be a list of dicts or a dict of sequences, got "
                        + type(param_sets).__name__)
    return list(param_sets)


def _run(Omega, sets, common, threads, n_branches=0):
    """One chunk of sets (on a Dask worker, or here)."""
    return _core.study(Omega, sets, common, threads, n_branches)


class Study:
    """The branches of many parameter sets over one gyricity grid.

    Attributes:
        Omega: (n,) gyricities [rad/s].
        omega: (sets, n, N) eigenfrequencies [rad/s]; NaN where unusable.
        status: (sets, n, N) int8 Status codes; point_status: (sets, n).
        errors: per set, None, or the message of the ValueError its parameters raise (its rows
            are then NaN and its status failed).
        sets: the parameter sets, as given (after the common keywords).
    """

    def __init__(self, Omega, omega, status, point_status, errors, sets, common):
        self.Omega = Omega
        self.omega = omega
        self.status = status
        self.point_status = point_status
        self.errors = errors
        self.sets = sets
        self.common = common

    def sweep(self, i):
        """Set ``i`` as a Sweep."""
        from ._sweep import Sweep

        return Sweep(self.Omega, self.omega[i], self.status[i], self.point_status[i],
                     {**self.common, **self.sets[i]})

    def __len__(self):
        return len(self.sets)

    def __repr__(self):
        bad = sum(e is not None for e in self.errors)
        return (f"<Study: {len(self)} sets x {len(self.Omega)} points x {self.omega.shape[2]} "
                f"branches, {bad} sets rejected>")


def study(param_sets, Omega=None, *, client=None, chunk=1000, threads=None, n_branches=None,
          **common):
    """The branches of every parameter set of ``param_sets`` on one gyricity grid ``Omega``.

    ``param_sets``: a list of dicts of keywords, or a dict of equal-length sequences (one set per
    index); ``common``: keywords of every set. Each set's branches are those ``sweep`` gives it,
    bit for bit, wherever it runs. A set whose values are out of range gets NaN rows and its
    message in ``errors``; the others go on. Unknown keywords and wrong types raise TypeError.

    ``n_branches``: how many of the lowest branches every set gives (default: the model's six,
    five for the parallel model). Sets with beams with mass (``rho_x``, ``rho_z``) may ask for
    up to 200; a massless set asked for more than its model has is rejected like a bad value.

    ``client``: a ``dask.distributed.Client``; the sets then go to its workers in chunks of
    ``chunk`` sets. ``threads``: per chunk (default: all cores here, 1 on a cluster's worker,
    whose processes are the parallelism).
    """
    from . import _gyricities, _n_branches, _threads

    Omega = _gyricities(Omega)
    sets = _sets_list(param_sets)
    if isinstance(chunk, bool) or not isinstance(chunk, (int, np.integer)) or chunk < 1:
        raise ValueError(f"chunk must be an int >= 1, got {chunk!r}")
    n_branches = _n_branches(n_branches)
    if client is None:
        omega, status, point_status, errors = _run(Omega, sets, common,
                                                   _threads(0 if threads is None else threads),
                                                   n_branches)
        return Study(Omega, omega, status, point_status, errors, sets, common)
    t = _threads(1 if threads is None else threads)
    # every set's keywords checked here (a TypeError at once, not on a worker), on no points
    empty = _core.study(Omega[:0], sets or [{}], common, 1, n_branches)
    N = empty[0].shape[2]
    # sent once, not with every chunk; a key of its own (hash=False): a grid scattered by an
    # earlier study, still being released, must not be taken for this one
    grid = client.scatter(Omega, broadcast=True, hash=False)
    parts = [sets[i:i + chunk] for i in range(0, len(sets), chunk)]
    futures = client.map(_run, [grid] * len(parts), parts, [common] * len(parts),
                         [t] * len(parts), [n_branches] * len(parts), pure=False)
    results = client.gather(futures)
    if not results:
        shape = (0, len(Omega))
        return Study(Omega, np.empty(shape + (N,)), np.empty(shape + (N,), np.int8),
                     np.empty(shape, np.int8), [], sets, common)
    omega, status, point_status = (np.concatenate([r[i] for r in results]) for i in range(3))
    errors = [e for r in results for e in r[3]]
    return Study(Omega, omega, status, point_status, errors, sets, common)
