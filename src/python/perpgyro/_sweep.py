"""The result of one sweep."""

import numpy as np

from . import _core


def _full_params(params):
    """Every parameter of a set: the given ones, the defaults, None for an unset optional."""
    full = {"model": params.get("model", "perpendicular"), "base": params.get("base", "clamped")}
    for row in _core.table():
        full[row["keyword"]] = params.get(row["keyword"], row["default"])
    if params.get("side") is not None:
        full["side_y"] = full["side_z"] = params["side"]
    return full


class Sweep:
    """The branches of one parameter set over a gyricity grid.

    Attributes:
        Omega: (n,) gyricities [rad/s].
        omega: (n, N) eigenfrequencies [rad/s], ascending per row; NaN where a root is not
            usable (status not_converged or failed), as in the tool's CSV.
        status: (n, N) int8, each root's Status code.
        point_status: (n,) int8, each point's Status (the worst of its roots).
        params: every parameter of the set (model, base, and each keyword; None: unset).
    """

    def __init__(self, Omega, omega, status, point_status, params):
        self.Omega = Omega
        self.omega = omega
        self.status = status
        self.point_status = point_status
        self.params = _full_params(params)

    @property
    def model(self):
        return self.params["model"]

    @property
    def branches(self):
        return self.omega.shape[1]

    def status_names(self):
        """``status`` as an array of names (ok, multiple, ill_conditioned, ...)."""
        return np.asarray(_core.status_names, dtype=object)[self.status]

    def usable(self):
        """(n, N) bool: the roots whose omega is an eigenfrequency."""
        return ~np.isnan(self.omega)

    def csv(self, layout="wide"):
        """The tool's CSV of this sweep, as text: the bytes ``perpgyro sweep`` writes for the
        same points (``layout``: "wide" or "long", as its --format)."""
        if layout not in ("wide", "long"):
            raise ValueError(f"layout must be wide or long, got {layout!r}")
        return _core.csv(self.Omega, self.omega, self.status, self.point_status,
                         layout == "long").decode()

    def to_csv(self, path, layout="wide"):
        """Writes ``csv(layout)`` to ``path`` (whole, or not at all: through a temporary file
        renamed into place)."""
        import os
        import tempfile

        text = self.csv(layout)
        path = os.fspath(path)
        fd, tmp = tempfile.mkstemp(dir=os.path.dirname(os.path.abspath(path)), suffix=".tmp")
        try:
            # the mode a new file gets (mkstemp's is 0600), as the tool's files have
            umask = os.umask(0)
            os.umask(umask)
            os.chmod(tmp, 0o666 & ~umask)
            with os.fdopen(fd, "w", newline="") as f:
                f.write(text)
            os.replace(tmp, path)
        except BaseException:
            os.unlink(tmp)
            raise

    def to_pandas(self, layout="wide"):
        """The CSV's table as a pandas DataFrame (pandas needed); the same columns."""
        import pandas as pd

        n, N = self.omega.shape
        names = self.status_names()
        if layout == "long":
            return pd.DataFrame({
                "Omega": np.repeat(self.Omega, N),
                "branch": np.tile(np.arange(1, N + 1), n),
                "omega": self.omega.reshape(-1),
                "status": names.reshape(-1),
            })
        if layout != "wide":
            raise ValueError(f"layout must be wide or long, got {layout!r}")
        columns = {"Omega": self.Omega}
        for k in range(N):
            columns[f"omega_{k + 1}"] = self.omega[:, k]
        columns["status"] = np.asarray(_core.status_names, dtype=object)[self.point_status]
        return pd.DataFrame(columns)

    def __len__(self):
        return len(self.Omega)

    def __repr__(self):
        bad = int(np.count_nonzero(np.isnan(self.omega).any(axis=1)))
        span = f"Omega {self.Omega[0]:g} .. {self.Omega[-1]:g}" if len(self) else "no points"
        return (f"<Sweep {self.model}, {self.params['base']} base: {len(self)} points, "
                f"{span}, {self.branches} branches, {bad} points with unusable roots>")
