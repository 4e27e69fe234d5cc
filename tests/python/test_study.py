"""perpgyro.study and perpgyro.map: each set as its own sweep, bit for bit, here and on a Dask
cluster of worker processes; a rejected set does not stop the others."""

import numpy as np
import pytest

import perpgyro
from conftest import read_csv, same

GRID = perpgyro.grid(0, 400, 2)


def sets(n, seed=1):
    rng = np.random.default_rng(seed)
    return {"ax": 0.02 * (1 + 0.01 * rng.standard_normal(n)),
            "L": 0.5 * (1 + 0.01 * rng.standard_normal(n))}


def test_each_set_is_its_sweep():
    s = sets(7)
    st = perpgyro.study(s, GRID, base="circular-plate")
    assert st.omega.shape == (7, len(GRID), 6) and st.errors == [None] * 7
    for i in range(7):
        one = perpgyro.sweep(GRID, base="circular-plate", ax=s["ax"][i], L=s["L"][i])
        assert same(st.omega[i], one.omega) and same(st.status[i], one.status)
        assert same(st.sweep(i).omega, one.omega)


def test_sets_with_mass_are_their_sweeps():
    # beams with mass beside massless ones, eight branches each: every set its own sweep
    grid = perpgyro.grid(0, 200, 10)
    s = [{"rho_x": 2700, "rho_z": 2700}, {"rho_x": 2700, "L": 0.3}, {"rho_z": 7800},
         {"rho_x": 2700, "base": "circular-plate"}]
    st = perpgyro.study(s, grid, n_branches=8)
    assert st.omega.shape == (4, len(grid), 8) and st.errors == [None] * 4
    for i, kw in enumerate(s):
        one = perpgyro.sweep(grid, n_branches=8, **kw)
        assert same(st.omega[i], one.omega) and same(st.status[i], one.status)
        assert same(st.point_status[i], one.point_status)
    # the default width is the model's six, massless and with mass alike
    both = perpgyro.study([{}, {"rho_x": 2700}], [0.0, 50.0])
    assert both.omega.shape == (2, 2, 6)
    assert same(both.omega[1], perpgyro.sweep([0.0, 50.0], rho_x=2700).omega)
    assert same(both.omega[0], perpgyro.sweep([0.0, 50.0]).omega)


def test_list_of_dicts_and_dict_of_arrays_agree():
    s = sets(5)
    as_list = [{"ax": a, "L": L} for a, L in zip(s["ax"], s["L"])]
    assert same(perpgyro.study(as_list, GRID).omega, perpgyro.study(s, GRID).omega)
    # scalars in a dict apply to every set, as keywords do
    a = perpgyro.study({"L": [0.3, 0.4], "base": "log-plate"}, GRID)
    b = perpgyro.study({"L": [0.3, 0.4]}, GRID, base="log-plate")
    assert same(a.omega, b.omega)


def test_sets_may_differ_in_base():
    st = perpgyro.study([{"base": "clamped"}, {"base": "circular-plate"}], [0.0, 10.0])
    assert same(st.omega[1], perpgyro.sweep([0.0, 10.0], base="circular-plate").omega)
    assert not same(st.omega[0], st.omega[1])


def test_a_rejected_set_gets_nan_and_its_message():
    st = perpgyro.study({"L": [0.5, -1.0, 0.3]}, GRID)
    assert st.errors[0] is None and st.errors[2] is None
    assert st.errors[1] == "L (Z-beam length [m]) must be > 0, got -1"
    assert np.isnan(st.omega[1]).all()
    assert (st.status[1] == perpgyro.Status.failed).all()
    assert same(st.omega[2], perpgyro.sweep(GRID, L=0.3).omega)


def test_type_errors_raise_at_once():
    with pytest.raises(TypeError, match="unexpected keyword argument 'lenght'"):
        perpgyro.study([{"L": 0.5}, {"lenght": 0.5}], GRID)
    with pytest.raises(TypeError, match="set 1 must be a dict"):
        perpgyro.study([{"L": 0.5}, 0.5], GRID)
    with pytest.raises(ValueError, match="differ in length"):
        perpgyro.study({"L": [0.5, 0.4], "ax": [0.02]}, GRID)
    with pytest.raises(ValueError, match="one model per study"):
        perpgyro.study([{"model": "parallel"}, {}], GRID)


def test_map_is_the_tools_map(cli):
    table = read_csv(cli("map", "--vary", "side-y", "--from", "1.5", "--to", "2.5", "--count",
                         "3", "--base", "rectangular-plate", "--omax", "20", "--step", "10").stdout)
    m = perpgyro.map("side_y", [1.5, 2.0, 2.5], perpgyro.grid(0, 20, 10), base="rectangular-plate")
    assert m.name == "side_y" and same(m.values, [1.5, 2.0, 2.5])
    omega = m.omega.reshape(-1, 6)  # the tool's long layout: value, Omega, branch
    assert same(omega.reshape(-1), table["omega"])
    # the bug a map once had: every value computed with one plate
    assert not same(m.omega[0], m.omega[2])


def test_a_dask_cluster_gives_the_local_results():
    distributed = pytest.importorskip("distributed")
    s = sets(23, seed=5)
    s["L"][4] = -2.0  # one rejected set travels too
    local = perpgyro.study(s, GRID, base="circular-plate")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        remote = perpgyro.study(s, GRID, base="circular-plate", client=client, chunk=5)
        # again on the same client, as a notebook does: the first grid is still being released
        again = perpgyro.study(s, GRID, base="circular-plate", client=client, chunk=7)
        # beams with mass and n_branches reach the workers too
        heavy = [{"rho_x": 2700, "L": 0.3 + 0.01 * i} for i in range(4)]
        heavy_remote = perpgyro.study(heavy, [0.0, 100.0], client=client, chunk=3, n_branches=9)
        pids = client.run(lambda: __import__("os").getpid())
    assert len(set(pids.values())) == 2
    assert same(remote.omega, local.omega) and same(remote.status, local.status)
    assert same(remote.point_status, local.point_status) and remote.errors == local.errors
    assert same(again.omega, local.omega) and again.errors == local.errors
    heavy_local = perpgyro.study(heavy, [0.0, 100.0], n_branches=9)
    assert heavy_remote.omega.shape == (4, 2, 9)
    assert same(heavy_remote.omega, heavy_local.omega) and heavy_remote.errors == [None] * 4
