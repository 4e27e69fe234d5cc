"""perpgyro.sweep against the command-line tool (the same C++ routes, so bit for bit), and
facts of the model through the Python keywords."""

import os

import numpy as np
import pytest

import perpgyro
from conftest import read_csv, same


def cli_omega(table, N):
    return np.column_stack([table[f"omega_{k}"] for k in range(1, N + 1)])


CASES = [
    ([], {}),
    (["--omin", "-40", "--omax", "40", "--step", "0.1"], {}),
    (["--base", "circular-plate", "--omax", "300"], {"base": "circular-plate"}),
    (["--base", "log-plate", "--omax", "300", "--L", "0.3"], {"base": "log-plate", "L": 0.3}),
    (["--base", "square-plate", "--omax", "50", "--side", "2.5"],
     {"base": "square-plate", "side": 2.5}),
    (["--model", "parallel", "--omax", "500"], {"model": "parallel"}),
    (["--model", "ex-ctbc", "--omax", "500"], {"model": "ex-ctbc"}),
    (["--junction-angle", "75", "--omax", "400"], {"junction_angle": 75}),
    (["--omax", "300", "--step", "10", "--rho-x", "2700", "--rho-z", "7800", "--n-branches", "9"],
     {"rho_x": 2700, "rho_z": 7800, "n_branches": 9}),
    (["--base", "log-plate", "--omax", "100", "--step", "25", "--rho-x", "2700"],
     {"base": "log-plate", "rho_x": 2700}),
    (["--omax", "100", "--n-branches", "4"], {"n_branches": 4}),
    (["--model", "parallel", "--omax", "100", "--n-branches", "2"],
     {"model": "parallel", "n_branches": 2}),
]


@pytest.mark.parametrize("args,params", CASES)
def test_sweep_equals_the_tool_bit_for_bit(cli, args, params):
    table = read_csv(cli("sweep", *args).stdout)
    g = dict(zip(args[::2], args[1::2]))
    grid = perpgyro.grid(float(g.get("--omin", 0)), float(g.get("--omax", 1600)),
                         float(g.get("--step", 1)))
    s = perpgyro.sweep(grid, **params)
    assert same(s.Omega, table["Omega"])
    assert same(s.omega, cli_omega(table, s.branches))
    names = np.asarray(perpgyro._core.status_names, dtype=object)[s.point_status]
    assert list(names) == list(table["status"])


def test_beams_with_mass_to_csv_is_the_tools_csv(cli):
    args = ["--omax", "60", "--step", "20", "--rho-x", "2700", "--rho-z", "2700",
            "--n-branches", "12"]
    for layout in ("wide", "long"):
        expected = cli("sweep", *args, "--format", layout).stdout
        s = perpgyro.sweep(perpgyro.grid(0, 60, 20), rho_x=2700, rho_z=2700, n_branches=12)
        assert s.branches == 12
        assert s.csv(layout).encode() == expected
    # the parallel gyroscope: the X-beam alone
    args = ["--model", "parallel", "--omax", "60", "--step", "20", "--rho-x", "7800"]
    expected = cli("sweep", *args).stdout
    s = perpgyro.sweep(perpgyro.grid(0, 60, 20), model="parallel", rho_x=7800)
    assert s.branches == 5 and s.csv("wide").encode() == expected


@pytest.mark.parametrize("layout", ["wide", "long"])
def test_to_csv_is_the_tools_csv_byte_for_byte(cli, tmp_path, layout):
    args = ["--omax", "200", "--step", "0.5", "--base", "circular-plate", "--format", layout]
    expected = cli("sweep", *args).stdout
    s = perpgyro.sweep(perpgyro.grid(0, 200, 0.5), base="circular-plate")
    path = tmp_path / "s.csv"
    s.to_csv(path, layout=layout)
    assert path.read_bytes() == expected
    # a new file's mode, as the tool's (the umask's, not the temporary file's 0600)
    umask = os.umask(0)
    os.umask(umask)
    assert path.stat().st_mode & 0o777 == 0o666 & ~umask
    assert s.csv(layout).encode() == expected


def test_an_unusable_root_is_written_as_nan():
    # the tool's rule, in the same writer: a root whose status is not usable has no value
    s = perpgyro.sweep([0.0, 1.0])
    s.status[1, 2] = perpgyro.Status.not_converged
    s.point_status[1] = perpgyro.Status.not_converged
    line = s.csv().splitlines()[2].split(",")
    assert line[3] == "nan" and line[-1] == "not_converged" and line[2] != "nan"


def test_every_keyword_reaches_the_model_as_the_tools_option(cli):
    # each row of the parameter table, moved off its default, gives the tool's result for the
    # same option: no keyword is dropped or sent to another parameter
    moved = {"junction_angle": 80.0, "nu": 0.25, "rho_x": 2700.0, "rho_z": 2700.0}
    for row in perpgyro.parameters():
        key, option = row["keyword"], row["option"]
        value = moved.get(key, 1.1 * (row["default"] if row["default"] is not None else 2.0))
        base = "rectangular-plate" if key in ("side_y", "side_z") else "circular-plate"
        if key == "R":
            value = 1.3
        args = ["--base", base, "--omax", "30", "--step", "15", f"--{option}", repr(value)]
        table = read_csv(cli("sweep", *args).stdout)
        s = perpgyro.sweep(perpgyro.grid(0, 30, 15), base=base, **{key: value})
        assert same(s.omega, cli_omega(table, 6)), key
        default = perpgyro.sweep(perpgyro.grid(0, 30, 15), base=base)
        assert not same(s.omega, default.omega), f"{key} changes nothing"


def test_threads_do_not_change_a_bit():
    grid = perpgyro.grid(0, 3000, 0.5)
    one = perpgyro.sweep(grid, threads=1)
    assert same(one.omega, perpgyro.sweep(grid, threads=2).omega)
    assert same(one.omega, perpgyro.sweep(grid, threads=5).omega)
    assert same(one.status, perpgyro.sweep(grid).status)


def test_any_order_of_points_gives_the_same_branches():
    # continuation from point to point is only a start: reversed and shuffled grids agree with
    # the sweep to the solver's accuracy (1e-12 relative), not by replaying it
    grid = perpgyro.grid(0, 1000, 1)
    ref = perpgyro.sweep(grid).omega
    order = np.random.default_rng(3).permutation(len(grid))
    shuffled = perpgyro.sweep(grid[order]).omega
    assert np.allclose(shuffled, ref[order], rtol=1e-11, atol=0)
    assert np.allclose(perpgyro.sweep(grid[::-1]).omega, ref[::-1], rtol=1e-11, atol=0)


def test_nutation_slope_is_I1_over_I0():
    # the paper's high-spin limit: omega_6 / Omega -> I1 / I0, whatever the beams
    for I0, I1 in [(4.0, 2.0), (4.0, 3.0), (2.0, 0.5)]:
        s = perpgyro.sweep([1e6], I0=I0, I1=I1)
        assert s.omega[0, 5] / 1e6 == pytest.approx(I1 / I0, rel=1e-6)


def test_clamped_base_ignores_the_plate():
    # the plate's values only matter on a plate base (they are still checked)
    a = perpgyro.sweep([0.0, 50.0])
    b = perpgyro.sweep([0.0, 50.0], R=3.0, thickness=0.05, Ep=1e9, nu=0.1)
    assert same(a.omega, b.omega)


def test_side_sets_both_sides():
    a = perpgyro.sweep([0.0], base="rectangular-plate", side=2.5)
    b = perpgyro.sweep([0.0], base="rectangular-plate", side_y=2.5, side_z=2.5)
    assert same(a.omega, b.omega)


def test_params_round_trip():
    s = perpgyro.sweep([0.0, 10.0], L=0.3, base="log-plate")
    assert s.params["L"] == 0.3 and s.params["base"] == "log-plate" and s.params["Iz"] is None
    assert same(perpgyro.sweep([0.0, 10.0], **s.params).omega, s.omega)


def test_scalar_and_empty_gyricities():
    assert perpgyro.sweep(25.0).omega.shape == (1, 6)
    e = perpgyro.sweep([])
    assert e.omega.shape == (0, 6) and e.csv() == perpgyro.sweep([0.0]).csv().splitlines()[0] + "\n"


def test_to_pandas_has_the_csvs_columns():
    pd = pytest.importorskip("pandas")
    s = perpgyro.sweep(perpgyro.grid(0, 20, 1))
    df = s.to_pandas()
    assert list(df.columns) == s.csv().splitlines()[0].split(",")
    assert same(df["omega_3"].to_numpy(), s.omega[:, 2])
    long = s.to_pandas("long")
    assert len(long) == 21 * 6 and list(long.columns) == ["Omega", "branch", "omega", "status"]
    assert isinstance(df, pd.DataFrame)


def test_sensitivity_equals_the_tools_columns(cli):
    args = ["--omax", "100", "--step", "5", "--sensitivity", "L,Omega,junction-angle,ax"]
    table = read_csv(cli("sweep", *args).stdout)
    d = perpgyro.sensitivity(perpgyro.grid(0, 100, 5), ["L", "Omega", "junction_angle", "ax"])
    for name, column in [("L", "L"), ("Omega", "Omega"), ("junction_angle", "junction-angle"),
                         ("ax", "ax")]:
        expected = np.column_stack([table[f"domega_{k}_d{column}"] for k in range(1, 7)])
        assert same(d[name], expected), name


def test_sensitivity_of_L_is_the_slope_of_a_sweep_in_L():
    # an independent route: central differences of two sweeps
    h = 1e-5
    grid = [0.0, 40.0, 200.0]
    up = perpgyro.sweep(grid, L=0.5 + h).omega
    down = perpgyro.sweep(grid, L=0.5 - h).omega
    d = perpgyro.sensitivity(grid, "L")["L"]
    assert np.allclose(d, (up - down) / (2 * h), rtol=1e-6, atol=1e-6)


def test_critical_equals_the_tool(cli):
    table = read_csv(cli("critical", "--orders", "1,3", "--base", "circular-plate").stdout)
    c = perpgyro.critical([1, 3], base="circular-plate")
    assert same(c["order"], table["order"]) and same(c["branch"], table["branch"])
    assert same(c["Omega"], table["Omega"]) and same(c["omega"], table["omega"])


def test_critical_with_mass_equals_the_tool(cli):
    args = ["--orders", "1,3", "--rho-x", "2700", "--rho-z", "1000", "--n-branches", "7"]
    table = read_csv(cli("critical", *args).stdout)
    c = perpgyro.critical([1, 3], rho_x=2700, rho_z=1000, n_branches=7)
    assert len(c["branch"]) == 14 and list(c["missing"]) == ["none", "none"]
    assert same(c["order"], table["order"]) and same(c["branch"], table["branch"])
    assert same(c["Omega"], table["Omega"]) and same(c["omega"], table["omega"])
    args = ["--model", "parallel", "--orders", "2", "--rho-x", "2700", "--n-branches", "4"]
    table = read_csv(cli("critical", *args).stdout)
    c = perpgyro.critical([2], model="parallel", rho_x=2700, n_branches=4)
    assert len(c["branch"]) == len(table["branch"]) > 0
    assert same(c["Omega"], table["Omega"]) and same(c["omega"], table["omega"])


def test_sensitivity_with_mass_equals_the_tool(cli):
    args = ["--omax", "60", "--step", "20", "--rho-x", "2700", "--rho-z", "1200",
            "--n-branches", "7", "--sensitivity", "Omega,L,rho-z"]
    table = read_csv(cli("sweep", *args).stdout)
    d = perpgyro.sensitivity(perpgyro.grid(0, 60, 20), ["Omega", "L", "rho_z"], rho_x=2700,
                             rho_z=1200, n_branches=7)
    for name, column in (("Omega", "dOmega"), ("L", "dL"), ("rho_z", "drho-z")):
        assert d[name].shape == (4, 7)
        for k in range(7):
            assert same(d[name][:, k], table[f"domega_{k + 1}_{column}"]), (name, k)


def test_parallel_sensitivity_with_mass_equals_the_tool(cli):
    args = ["--omax", "60", "--step", "20", "--model", "parallel", "--rho-x", "2700",
            "--sensitivity", "Omega,H,rho-x"]
    table = read_csv(cli("sweep", *args).stdout)
    d = perpgyro.sensitivity(perpgyro.grid(0, 60, 20), ["Omega", "H", "rho_x"],
                             model="parallel", rho_x=2700)
    for name, column in (("Omega", "dOmega"), ("H", "dH"), ("rho_x", "drho-x")):
        assert d[name].shape == (4, 5)
        for k in range(5):
            assert same(d[name][:, k], table[f"domega_{k + 1}_{column}"]), (name, k)
    # the parallel gyroscope has no Z-beam and no junction: their constants are refused
    for name in ("L", "junction_angle", "az", "Gz", "rho_z"):
        with pytest.raises(ValueError, match=f"^sensitivity: '{name}' is not a parameter of the "
                                             "parallel gyroscope"):
            perpgyro.sensitivity([10.0], name, model="parallel", rho_x=2700)
    with pytest.raises(ValueError, match="^sensitivity: 'L' is not a parameter of the parallel"):
        perpgyro.sensitivity([10.0], "L", model="parallel")


def test_critical_lies_on_its_line_and_on_a_branch():
    c = perpgyro.critical([2])
    assert np.allclose(c["omega"], 2 * c["Omega"], rtol=1e-14)
    for W, w, k in zip(c["Omega"], c["omega"], c["branch"]):
        assert perpgyro.sweep([W]).omega[0, k - 1] == pytest.approx(w, rel=1e-10)


def test_asymptotes_equal_the_tool(cli):
    table = read_csv(cli("asymptotes", "--L", "0.3").stdout)
    a = perpgyro.asymptotes(L=0.3)
    assert list(a["kind"]) == list(table["asymptote"])
    assert same(a["coefficient"], table["coefficient"])
    assert same(a["correction"], table["correction"])


def test_asymptotes_with_mass_equal_the_tool(cli):
    # the tool's rows: branches 1..N, then the nutation without a branch number
    table = read_csv(cli("asymptotes", "-q", "--rho-x", "2700", "--rho-z", "7800",
                         "--n-branches", "8").stdout)
    a = perpgyro.asymptotes(rho_x=2700, rho_z=7800, n_branches=8)
    assert list(a["kind"]) == list(table["asymptote"])
    assert list(a["branch"]) == list(range(1, 9)) + [0]
    assert same(a["coefficient"], table["coefficient"])
    assert same(a["correction"], table["correction"])
    assert np.isnan(a["nutation_offset"]) and np.isnan(a["correction"][-1])
    # the lowest branch at high spin: omega_1 Omega -> P with the correction
    Om = 1e5
    w = perpgyro.sweep([Om], rho_x=2700, rho_z=7800, n_branches=1).omega[0, 0]
    P, c = a["coefficient"][0], a["correction"][0]
    assert w * Om == pytest.approx(P * (1 + c / Om**2), rel=1e-11)
    with pytest.raises(ValueError, match=r"^n_branches is for beams with mass"):
        perpgyro.asymptotes(n_branches=3)


def test_parallel_asymptotes_with_mass_equal_the_tool(cli):
    table = read_csv(cli("asymptotes", "-q", "--model", "parallel", "--rho-x", "2700").stdout)
    a = perpgyro.asymptotes(model="parallel", rho_x=2700)
    assert list(a["kind"]) == list(table["asymptote"])
    assert list(a["branch"]) == list(range(1, 6)) + [0]
    assert same(a["coefficient"], table["coefficient"])
    assert same(a["correction"], table["correction"])
    # the lowest branch at high spin: omega_1 Omega -> P with the correction
    Om = 1e5
    w = perpgyro.sweep([Om], model="parallel", rho_x=2700, n_branches=1).omega[0, 0]
    P, c = a["coefficient"][0], a["correction"][0]
    assert w * Om == pytest.approx(P * (1 + c / Om**2), rel=1e-11)


def test_base_springs():
    assert perpgyro.base_springs()["clamped"]
    s = perpgyro.base_springs(base="circular-plate")
    # a plate of radius R about a rigid inclusion: stiffer as the plate gets thicker, as D = E h^3
    t = perpgyro.base_springs(base="circular-plate", thickness=0.02)
    assert t["k_axial"] == pytest.approx(8 * s["k_axial"], rel=1e-12)
    assert t["k_tilt_y"] == pytest.approx(8 * s["k_tilt_y"], rel=1e-12)


def test_grid_is_the_tools_grid(cli):
    table = read_csv(cli("sweep", "--omin", "0.1", "--omax", "2.3", "--step", "0.1").stdout)
    assert same(perpgyro.grid(0.1, 2.3, 0.1), table["Omega"])
    assert perpgyro.grid(0, 0.3, 0.1)[3] == 0.3


@pytest.mark.parametrize("args,params", [
    (["--Omega", "100"], {}),
    (["--Omega", "-35.5", "--base", "circular-plate"], {"base": "circular-plate"}),
    (["--Omega", "0"], {}),  # the near-double roots at rest
    (["--Omega", "80", "--junction-angle", "70"], {"junction_angle": 70}),
    (["--Omega", "120", "--model", "parallel"], {"model": "parallel"}),
    (["--Omega", "120", "--model", "ex-ctbc"], {"model": "ex-ctbc"}),
])
def test_modes_equal_the_tools_columns(cli, args, params):
    table = read_csv(cli("modes", *args, check=False).stdout)
    m = perpgyro.modes(float(args[1]), **params)
    for key in ("branch", "omega", "ellipticity", "residual", "sense", "axis_ellipticity"):
        assert same(m[key], table[key]), key
    assert list(m["whirl"]) == list(table["whirl"]) and list(m["axis_whirl"]) == list(table["axis_whirl"])
    short = {"theta_x": "thx", "theta_y": "thy", "theta_z": "thz"}
    for j, dof in enumerate(m["dofs"]):
        d = short.get(dof, dof)
        assert same(m["tip"][:, j].real, table[f"tip_{d}_re"]), dof
        assert same(m["tip"][:, j].imag, table[f"tip_{d}_im"]), dof
    # the perpendicular model has its beams' fields at every angle, the others the tip only
    assert ("junction" in m) == (params.get("model", "perpendicular") == "perpendicular")
    if "junction" in m:
        assert list(m["junction_whirl"]) == list(table["junction_whirl"])
        assert same(m["base"][:, 0].real, table["base_Up_re"])
        assert same(m["junction"][:, 3].imag, table["junction_thx_im"])


def test_modes_with_mass_equal_the_tools_columns(cli):
    table = read_csv(cli("modes", "--Omega", "250", "--rho-x", "2700", "--rho-z", "900",
                         "--n-branches", "9").stdout)
    m = perpgyro.modes(250.0, rho_x=2700, rho_z=900, n_branches=9)
    assert len(m["branch"]) == 9
    for key in ("branch", "omega", "ellipticity", "residual", "sense", "axis_ellipticity",
                "junction_ellipticity"):
        assert same(m[key], table[key]), key
    assert list(m["whirl"]) == list(table["whirl"])
    assert list(m["junction_whirl"]) == list(table["junction_whirl"])
    assert same(m["tip"][:, 0].real, table["tip_u_re"])
    assert same(m["junction"][:, 4].imag, table["junction_thy_im"])
    assert same(m["base"][:, 0].real, table["base_Up_re"])
    # scaled as the massless modes: the largest junction amplitude is 1
    assert np.allclose(np.abs(m["junction"]).max(axis=1), 1, rtol=1e-14)


def test_parallel_modes_with_mass_equal_the_tools_columns(cli):
    table = read_csv(cli("modes", "--model", "parallel", "--Omega", "250", "--rho-x", "2700",
                         "--n-branches", "7").stdout)
    m = perpgyro.modes(250.0, model="parallel", rho_x=2700, n_branches=7)
    assert len(m["branch"]) == 7 and list(m["dofs"]) == ["u", "v", "w", "theta_y", "theta_z"]
    assert "junction" not in m
    for key in ("branch", "omega", "ellipticity", "residual", "sense", "axis_ellipticity"):
        assert same(m[key], table[key]), key
    assert list(m["whirl"]) == list(table["whirl"])
    assert same(m["tip"][:, 1].real, table["tip_v_re"]) and same(m["tip"][:, 4].imag, table["tip_thz_im"])


def test_modes_whirl_as_rotordynamics_says():
    # the falling branch (omega_1 ~ P/Omega) whirls backward, the rising nutation branch
    # (omega_N ~ I1/I0 Omega) forward, on every model; the frequencies are the sweep's
    for model in ("perpendicular", "ex-ctbc", "parallel"):
        m = perpgyro.modes(1000.0, model=model)
        # (the parallel model's axial mode, linear, may lie above the nutation)
        whirling = [w for w in m["whirl"] if w != "linear"]
        assert whirling[0] == "backward" and whirling[-1] == "forward", model
        assert np.allclose(m["omega"], perpgyro.sweep([1000.0], model=model).omega[0], rtol=1e-12)
        # scaled so that the largest amplitude is 1: the junction's where there is a frame
        scaled = m["junction"] if "junction" in m else m["tip"]
        assert np.allclose(np.abs(scaled).max(axis=1), 1, rtol=1e-14), model
    with pytest.raises(TypeError, match="one real number"):
        perpgyro.modes([1.0, 2.0])
    with pytest.raises(ValueError, match="must be a finite number, got inf"):
        perpgyro.modes(float("inf"))


@pytest.mark.parametrize("args,params", [
    (["--omax", "400"], {}),
    (["--omin", "-100", "--omax", "100", "--step", "0.5", "--base", "circular-plate"],
     {"base": "circular-plate"}),
    (["--omax", "900", "--step", "3", "--model", "parallel"], {"model": "parallel"}),
    (["--omax", "200", "--step", "2", "--rho-x", "2700", "--rho-z", "2700"],
     {"rho_x": 2700, "rho_z": 2700}),
    (["--omax", "600", "--step", "3", "--model", "parallel", "--rho-x", "7800", "--base",
      "circular-plate"], {"model": "parallel", "rho_x": 7800, "base": "circular-plate"}),
])
def test_crossings_equal_the_tools_report(cli, tmp_path, args, params):
    report = tmp_path / "crossings.csv"
    cli("sweep", *args, "-o", "/dev/null", "--crossings", report)
    table = read_csv(report.read_bytes())
    g = dict(zip(args[::2], args[1::2]))
    grid = perpgyro.grid(float(g.get("--omin", 0)), float(g.get("--omax", 1600)),
                         float(g.get("--step", 1)))
    c = perpgyro.crossings(grid, **params)
    for key in ("lower_branch", "upper_branch", "Omega", "Omega_error", "gap", "omega_lower",
                "omega_upper"):
        assert same(c[key], table[key]), key
    assert list(c["kind"]) == list(table["kind"])


def test_crossing_gap_is_the_smallest_on_a_fine_grid():
    # an independent route: a 1e-3 grid around the located minimum of branches 2 and 3
    c = perpgyro.crossings(perpgyro.grid(0, 200, 1))
    i = [k for k in range(len(c["Omega"])) if c["lower_branch"][k] == 2][0]
    W = c["Omega"][i]
    fine = perpgyro.sweep(np.linspace(W - 0.5, W + 0.5, 1001)).omega
    gaps = fine[:, 2] - fine[:, 1]
    assert c["kind"][i] == "avoided"
    assert c["gap"][i] <= gaps.min() * (1 + 1e-9)
    assert abs(np.linspace(W - 0.5, W + 0.5, 1001)[gaps.argmin()] - W) <= 1e-3
    with pytest.raises(ValueError, match="must be the points of a grid"):
        perpgyro.crossings([0.0, 1.0, 3.0])
