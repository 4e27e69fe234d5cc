"""Bad input: the tool's messages for values out of range, TypeError for wrong keywords and
types, and no input that crashes the interpreter."""

import math

import numpy as np
import pytest

import perpgyro

# (tool options, Python keywords): each rejected by the tool's check
OUT_OF_RANGE = [
    (["--ax", "-1"], {"ax": -1}),
    (["--L", "0"], {"L": 0}),
    (["--nu", "0.6"], {"nu": 0.6}),
    (["--junction-angle", "200"], {"junction_angle": 200}),
    (["--H", "0.2", "--L", "1", "--junction-angle", "20"], {"H": 0.2, "L": 1, "junction_angle": 20}),
    (["--base", "circular-plate", "--ax", "2"], {"base": "circular-plate", "ax": 2}),
    (["--base", "square-plate", "--side-y", "2", "--side-z", "3"],
     {"base": "square-plate", "side_y": 2, "side_z": 3}),
    (["--base", "rectangular-plate", "--side-y", "1", "--side-z", "5"],
     {"base": "rectangular-plate", "side_y": 1, "side_z": 5}),
    (["--thickness", "-0.01"], {"thickness": -0.01}),  # checked on the clamped base too
    (["--Iz", "inf"], {"Iz": math.inf}),
    (["--m", "nan"], {"m": math.nan}),
]


@pytest.mark.parametrize("args,params", OUT_OF_RANGE)
def test_value_error_with_the_tools_message(cli, args, params):
    r = cli("sweep", "--omax", "1", *args, check=False)
    assert r.returncode == 2
    tool = r.stderr.decode().strip()
    assert tool.startswith("error: --")
    expected = tool[len("error: "):].replace("--", "").replace("-", "_").replace("'inf'", "inf").replace("'nan'", "nan")
    with pytest.raises(ValueError) as e:
        perpgyro.sweep([0.0], **params)
    assert str(e.value).replace("-", "_") == expected
    for f in (perpgyro.check, perpgyro.asymptotes, perpgyro.base_springs):
        with pytest.raises(ValueError):
            f(**params)


def test_beams_with_mass_outside_sweep_and_branch_counts():
    # the massless routes refuse a density rather than drop it; sweep checks n_branches
    with pytest.raises(ValueError, match=r"^sensitivity: 'L' is not a parameter of the parallel"):
        perpgyro.sensitivity([0.0], "L", model="parallel", rho_x=2700)
    with pytest.raises(ValueError, match=r"^sensitivity: unknown parameter 'Iz'"):
        perpgyro.sensitivity([0.0], "Iz", rho_x=2700)
    with pytest.raises(ValueError, match=r"^n_branches is for beams with mass"):
        perpgyro.modes(10.0, n_branches=3)
    with pytest.raises(ValueError, match=r"^n_branches is for beams with mass"):
        perpgyro.critical([1], n_branches=3)
    with pytest.raises(ValueError, match=r"model='perpendicular' and 'parallel' .* got 'ex-ctbc'"):
        perpgyro.critical([1], model="ex-ctbc", rho_x=1)
    with pytest.raises(ValueError, match=r"model='perpendicular' and 'parallel' .* got 'ex-ctbc'"):
        perpgyro.modes(10.0, model="ex-ctbc", rho_x=1)
    with pytest.raises(ValueError, match=r"^n_branches must be an integer in \[1, 200\]"):
        perpgyro.critical([1], rho_x=1, n_branches=0)
    with pytest.raises(ValueError, match=r"^n_branches = 7: massless beams have 6 branches"):
        perpgyro.sweep([0.0], n_branches=7)
    with pytest.raises(ValueError, match=r"^rho_z = 1: the parallel gyroscope has no Z-beam"):
        perpgyro.sweep([0.0], model="parallel", rho_z=1)
    with pytest.raises(ValueError, match=r"model='perpendicular' and 'parallel' .* got 'ex-ctbc'"):
        perpgyro.sweep([0.0], model="ex-ctbc", rho_z=1)
    for bad in (0, 201, 2.5, True, "3"):
        with pytest.raises(ValueError, match=r"^n_branches must be an integer in \[1, 200\]"):
            perpgyro.sweep([0.0], n_branches=bad, rho_x=1)
    with pytest.raises(ValueError, match=r"^rho_z \(Z-beam density \[kg/m\^3\]\) must be >= 0"):
        perpgyro.sweep([0.0], rho_z=-1)
    # a study rejects the set, not the study: more branches than a massless set has, and the
    # Ex-CTBC model with mass
    st = perpgyro.study([{"rho_x": 2700}, {"L": 0.4}], [0.0, 10.0], n_branches=8)
    assert st.errors[0] is None and st.errors[1].startswith("n_branches = 8: massless beams have 6")
    assert np.isnan(st.omega[1]).all() and not np.isnan(st.omega[0]).any()
    st = perpgyro.study([{"rho_z": 1}, {}], [0.0], model="ex-ctbc")
    assert "got 'ex-ctbc'" in st.errors[0] and st.errors[1] is None
    with pytest.raises(ValueError, match=r"^n_branches must be an integer in \[1, 200\]"):
        perpgyro.study([{}], [0.0], n_branches=0)


def test_messages_name_keywords():
    with pytest.raises(ValueError, match=r"^junction_angle \(angle between"):
        perpgyro.sweep([0.0], junction_angle=0)
    with pytest.raises(ValueError, match=r"^side_z .* use side, or rectangular-plate"):
        perpgyro.sweep([0.0], base="square-plate", side_z=3)


def test_unknown_keyword_suggests_the_nearest():
    with pytest.raises(TypeError, match=r"unexpected keyword argument 'a_x'; did you mean 'ax'\?"):
        perpgyro.sweep([0.0], a_x=0.02)
    with pytest.raises(TypeError, match=r"unexpected keyword argument 'lenght'"):
        perpgyro.sweep([0.0], lenght=1)


@pytest.mark.parametrize("value", ["0.5", True, np.bool_(True), [0.5], {"L": 1}, 1j, object()])
def test_wrong_types_raise_type_error(value):
    with pytest.raises(TypeError, match=r"^L must be a real number, got "):
        perpgyro.sweep([0.0], L=value)


def test_numpy_scalars_are_numbers():
    a = perpgyro.sweep([0.0], L=np.float32(0.25), m=np.int64(2))
    b = perpgyro.sweep([0.0], L=float(np.float32(0.25)), m=2.0)
    assert np.array_equal(a.omega, b.omega)


def test_names():
    with pytest.raises(ValueError, match=r"^base must be clamped\|log-plate\|.*, got 'squareplate'; did you mean 'square-plate'\?"):
        perpgyro.sweep([0.0], base="squareplate")
    with pytest.raises(ValueError, match=r"^model must be perpendicular\|ex-ctbc\|parallel, got 'paralel'; did you mean 'parallel'\?"):
        perpgyro.sweep([0.0], model="paralel")
    with pytest.raises(TypeError, match=r"^base must be a str, got int"):
        perpgyro.sweep([0.0], base=3)
    with pytest.raises(ValueError, match=r"^side sets both side_y and side_z"):
        perpgyro.sweep([0.0], side=2, side_y=2)


def test_gyricities():
    with pytest.raises(ValueError, match=r"^Omega must be 1-D, got 2 dimensions"):
        perpgyro.sweep(np.zeros((2, 2)))
    with pytest.raises(ValueError, match=r"^Omega must be finite, got nan at index 1"):
        perpgyro.sweep([0.0, math.nan])
    with pytest.raises(ValueError, match=r"^Omega must be finite, got inf at index 0"):
        perpgyro.sweep([math.inf])
    with pytest.raises(TypeError, match=r"^Omega must be real"):
        perpgyro.sweep([1j])
    with pytest.raises(ValueError):
        perpgyro.sweep(["a"])
    with pytest.raises(ValueError, match=r"^threads must be an int >= 0"):
        perpgyro.sweep([0.0], threads=-1)
    with pytest.raises(ValueError, match=r"^omax must be >= omin"):
        perpgyro.grid(10, 0, 1)
    with pytest.raises(ValueError, match=r"^step must be finite and > 0"):
        perpgyro.grid(0, 10, 0)


def test_other_functions():
    with pytest.raises(ValueError, match=r"^sensitivity: unknown parameter 'side_y'"):
        perpgyro.sensitivity([0.0], ["side_y"])
    with pytest.raises(ValueError, match=r"not on square-plate"):
        perpgyro.sensitivity([0.0], ["L"], base="square-plate")
    with pytest.raises(ValueError, match=r"^orders must be finite and > 0, got -1"):
        perpgyro.critical([1, -1])
    with pytest.raises(ValueError, match=r"^map: unknown parameter 'length'"):
        perpgyro.map("length", [1, 2], [0.0])
    with pytest.raises(ValueError, match=r"^layout must be wide or long"):
        perpgyro.sweep([0.0]).csv("tall")


def test_no_input_crashes_the_interpreter():
    # every keyword against values of every kind: only TypeError and ValueError come out
    junk = [None, 0, -1, 1e308, -1e-308, math.nan, math.inf, "", "x", b"1", [], (), {}, True,
            np.array([1.0, 2.0]), np.array(1.5), np.float16(3), 2**70, object(), slice(1), 1j]
    keys = perpgyro._core.keywords()
    for key in keys:
        for value in junk:
            try:
                perpgyro.sweep([0.0, 1.0], **{key: value})
            except (TypeError, ValueError, OverflowError):
                pass
    for Omega in junk:
        try:
            perpgyro.sweep(Omega)
        except (TypeError, ValueError, OverflowError):
            pass
