"""The Bicycle API: every constructor and method, against the command line and physics."""

import math
import pathlib

import numpy as np
import pytest

import bikedyn
from bikedyn import Bicycle

REPO = pathlib.Path(__file__).resolve().parents[2]
BENCHMARK = Bicycle.from_library("Benchmark").parameters
USABLE = [b["name"] for b in bikedyn.bicycles() if b["valid"]]


def test_models_lists_the_generated_models_with_their_parameters():
    models = {m["name"]: m for m in bikedyn.models()}
    assert {"whipple", "rider_lean", "cargo_bike"} <= set(models)
    whipple = models["whipple"]
    assert whipple["default"] and whipple["coordinates"][:2] == [whipple["lean"], whipple["steer"]]
    assert [p[0] for p in whipple["parameters"]] == list(BENCHMARK)
    assert len(whipple["parameters"]) == 26


def test_bicycles_lists_the_library_and_refuses_the_two_mass_skate():
    entries = {b["name"]: b for b in bikedyn.bicycles()}
    assert "Browser+Jason" in entries and entries["Browser+Jason"]["valid"]
    assert not entries["Tms"]["valid"] and "rR" in entries["Tms"]["problem"]


def test_published_benchmark_speeds():
    s = Bicycle.from_library("benchmark").stability()
    # Meijaard et al. (2007): v_w = 4.292 382 536 341 1, v_c = 6.024 262 015 388 3 m/s.
    assert s.weave_speed == pytest.approx(4.2923825363411, abs=1e-12)
    assert s.capsize_speed == pytest.approx(6.0242620153883, abs=1e-12)
    assert s.stable_range == (s.weave_speed, s.capsize_speed)
    assert "self-stable from 4.2924" in str(s)
    with pytest.raises(Exception):
        s.weave_speed = 1.0  # frozen


@pytest.mark.parametrize("name", USABLE)
def test_stability_and_eigenvalues_match_the_cli(cli, name):
    bike = Bicycle.from_library(name)
    theirs = cli("stability", "--bicycle", name)
    ours = bike.stability()
    for key in ("weave_speed", "capsize_speed", "weave_birth_speed"):
        if theirs[key] is None:
            assert getattr(ours, key) is None, key
        else:
            assert getattr(ours, key) == pytest.approx(theirs[key], rel=1e-14, abs=1e-14), key
    np.testing.assert_allclose(np.array(ours.stable_intervals).reshape(-1, 2),
                               np.array(theirs["stable_intervals"]).reshape(-1, 2), rtol=1e-14, atol=1e-14)
    assert list(ours.warnings) == theirs.get("warnings", [])

    table = cli("eig", "--bicycle", name, "--speeds", "-1:10:0.25", "--vectors")
    speeds = np.array(table["speeds"])
    expected = np.array(table["eigenvalues"])
    expected = expected[..., 0] + 1j * expected[..., 1]
    values, shapes = bike.eig(speeds, vectors=True)
    assert values.shape == (len(speeds), 4) and values.dtype == np.complex128
    np.testing.assert_allclose(values, expected, rtol=1e-14, atol=1e-14)
    vectors = np.array(table["eigenvectors"])
    vectors = vectors[..., 0] + 1j * vectors[..., 1]
    assert shapes.shape == (len(speeds), 4, 2)
    np.testing.assert_allclose(shapes, vectors, rtol=1e-14, atol=1e-14)
    np.testing.assert_array_equal(bike.eig(speeds), values)


def test_canonical_matches_the_cli_and_the_eigenvalues(cli):
    bike = Bicycle.from_library("Browser+Jason")
    theirs = cli("matrices", "--bicycle", "Browser+Jason")
    ours = bike.canonical()
    for key in ("M", "C1", "K0", "K2"):
        assert ours[key].shape == (2, 2)
        np.testing.assert_allclose(ours[key], np.array(theirs[key]), rtol=1e-14, atol=1e-14)
    # The eigenvalues are those of the state matrix built from the matrices.
    v, g = 5.0, ours["g"]
    minv = np.linalg.inv(ours["M"])
    a = np.block([[np.zeros((2, 2)), np.eye(2)],
                  [-minv @ (g * ours["K0"] + v**2 * ours["K2"]), -minv @ (v * ours["C1"])]])
    dense = np.sort_complex(np.linalg.eigvals(a))
    np.testing.assert_allclose(np.sort_complex(bike.eig(v)[0]), dense, rtol=1e-10, atol=1e-10)


def test_eig_order_is_by_real_part():
    values = Bicycle.from_library("Benchmark").eig(np.linspace(0, 10, 41))
    assert np.all(np.diff(values.real, axis=1) >= 0)


def test_mode_shapes_solve_the_eigenproblem():
    bike = Bicycle.from_library("Benchmark")
    c = bike.canonical()
    speeds = np.array([1.0, 4.0, 7.0])
    values, shapes = bike.eig(speeds, vectors=True)
    for v, row, vecs in zip(speeds, values, shapes):
        for lam, x in zip(row, vecs):
            r = (c["M"] * lam**2 + v * c["C1"] * lam + c["g"] * c["K0"] + v**2 * c["K2"]) @ x
            assert np.linalg.norm(r) < 1e-9 * max(1.0, abs(lam) ** 2)
            assert np.max(np.abs(x)) == pytest.approx(1.0)


def test_check_speed_matches_the_cli(cli):
    bike = Bicycle.from_library("Benchmark")
    for speed in (2.0, 5.0, 8.0):
        theirs = cli("stability", "--check-speed", str(speed))
        ours = bike.check_speed(speed)
        assert ours.speed == speed and bool(ours) == ours.self_stable == theirs["self_stable"]
        assert ours.below_weave_by == (None if theirs["below_weave_by"] is None else pytest.approx(theirs["below_weave_by"], rel=1e-14))
    assert bike.check_speed(8.0).above_capsize_by == pytest.approx(8.0 - bike.stability().capsize_speed)
    assert bike.check_speed(2.0).below_weave_by == pytest.approx(bike.stability().weave_speed - 2.0)


def test_parameters_from_a_dict_a_file_and_bicycleparameters_text(tmp_path):
    from_dict = Bicycle(BENCHMARK)
    assert from_dict.source == "parameters"
    toml = tmp_path / "bike.toml"
    toml.write_text("".join(f"{k} = {v!r}\n" for k, v in BENCHMARK.items()))
    text = tmp_path / "bike.txt"
    text.write_text("".join(f"{k} = {v!r}+/-0.0\n" for k, v in BENCHMARK.items()))
    for bike in (Bicycle.from_file(toml), Bicycle.from_file(text), Bicycle.from_bicycleparameters(BENCHMARK)):
        assert bike.parameters == BENCHMARK
        np.testing.assert_array_equal(bike.eig([0, 3, 6]), from_dict.eig([0, 3, 6]))


def test_from_bicycleparameters_takes_nominal_values_of_uncertain_numbers():
    class Uncertain:
        def __init__(self, value):
            self.nominal_value, self.std_dev = value, 0.1

    class FakeBicycle:
        bicycleName = "Fake"
        parameters = {"Benchmark": {**{k: Uncertain(v) for k, v in BENCHMARK.items()}, "IRzz": Uncertain(1.0)}}

    bike = Bicycle.from_bicycleparameters(FakeBicycle())
    assert bike.parameters == BENCHMARK and "Fake" in bike.source
    with pytest.raises(TypeError):
        Bicycle.from_bicycleparameters(42)


def test_geometry_nominal_changed_and_from_file(cli, tmp_path):
    nominal = Bicycle.from_geometry()
    trail = bikedyn.geometry_inputs()["frame.trail"]
    changed = Bicycle.from_geometry({"trail": trail + 0.02})
    assert changed.stability().weave_speed != nominal.stability().weave_speed
    assert "trail" in changed.source
    theirs = cli("stability", "--geometry", str(REPO / "runtime" / "data" / "nominal-bicycle.toml"))
    assert nominal.stability().weave_speed == pytest.approx(theirs["weave_speed"], rel=1e-14)
    from_file = Bicycle.from_geometry(REPO / "runtime" / "data" / "nominal-bicycle.toml", changes={"trail": trail + 0.02})
    assert from_file.stability().weave_speed == changed.stability().weave_speed


def test_eom_matches_the_cli(cli):
    bike = Bicycle.from_library("Benchmark")
    ours = bike.eom(5.0, lean=0.1, steer_rate=0.2, steer_torque=0.3)
    theirs = cli("eom", "--speed", "5", "--lean", "0.1", "--steer-rate", "0.2", "--steer-torque", "0.3")
    assert set(ours) == set(theirs)
    for key, value in theirs.items():
        if key != "units":
            assert ours[key] == pytest.approx(value, rel=1e-14, abs=1e-14), key
    assert ours["units"] == theirs["units"]
    assert ours[f"{bike.lean}_acc"] != 0.0


def test_simulate_matches_the_cli(cli):
    bike = Bicycle.from_library("Benchmark")
    ours = bike.simulate(5.0, lean_rate=0.5, duration=3.0, step=0.1, pulse=(1.0, 0.5, 0.1))
    theirs = cli("simulate", "--speed", "5", "--lean-rate", "0.5", "--duration", "3", "--step", "0.1", "--pulse", "1,0.5,0.1")
    assert list(ours["units"]) == [k for k in theirs["units"]] or set(ours["units"]) == set(theirs["units"])
    for name in theirs["units"]:
        assert isinstance(ours[name], np.ndarray)
        np.testing.assert_allclose(ours[name], theirs[name], rtol=1e-14, atol=1e-14)
    assert ours["summary"] == theirs["summary"]
    assert ours["t"][-1] == 3.0 and not ours["summary"]["fell_over"]


def test_simulate_below_the_weave_speed_falls():
    bike = Bicycle.from_library("Benchmark")
    run = bike.simulate(3.0, lean_rate=0.5, duration=10.0)
    summary = run["summary"]
    assert summary["fell_over"] and summary["fall_time"] < 10.0 and run["t"][-1] == summary["fall_time"]
    coordinate, limit = {"lean": (bike.lean, summary["fall_lean"]), "steer": (bike.steer, summary["steer_limit"])}[
        summary["fall_cause"]
    ]
    assert abs(run[coordinate][-1]) == pytest.approx(limit, rel=1e-9)
    steady = bike.simulate(5.0, lean_rate=0.5, duration=10.0)
    assert not steady["summary"]["fell_over"] and steady["t"][-1] == 10.0


def test_another_model_by_keyword():
    with pytest.raises(bikedyn.ParameterError, match="missing"):
        Bicycle.from_library("Benchmark", model="rider_lean")
    with pytest.raises(bikedyn.UnknownModelError, match="unknown model `nope`"):
        Bicycle.from_library("Benchmark", model="nope")


# -- bad input ------------------------------------------------------------------------------


def test_missing_parameter_is_named():
    partial = dict(BENCHMARK)
    del partial["IHxz"]
    with pytest.raises(bikedyn.ParameterError, match="missing parameters: IHxz"):
        Bicycle(partial)


def test_nan_and_negative_mass_are_named():
    with pytest.raises(bikedyn.ParameterError, match=r"w = NaN"):
        Bicycle({**BENCHMARK, "w": float("nan")})
    with pytest.raises(bikedyn.ParameterError, match=r"mB = -1\.0"):
        Bicycle({**BENCHMARK, "mB": -1.0})
    with pytest.raises(bikedyn.ParameterError, match="`mB` = 'heavy'"):
        Bicycle({**BENCHMARK, "mB": "heavy"})
    with pytest.raises(bikedyn.ParameterError, match="unknown parameter `mX`"):
        Bicycle({**BENCHMARK, "mX": 1.0})


def test_unknown_bicycle_lists_the_library():
    with pytest.raises(bikedyn.UnknownBicycleError, match="no bicycle `Tandem` in the library") as info:
        Bicycle.from_library("Tandem")
    assert isinstance(info.value, ValueError) and isinstance(info.value, bikedyn.ParameterError)
    assert "Browser" in str(info.value)


def test_errors_are_value_errors_with_the_cli_message(tmp_path):
    with pytest.raises(bikedyn.ParameterError, match="cannot read the file"):
        Bicycle.from_file(tmp_path / "absent.toml")
    with pytest.raises(bikedyn.GeometryError, match="trail|unknown"):
        Bicycle.from_geometry({"no_such_input": 1.0})
    bike = Bicycle.from_library("Benchmark")
    with pytest.raises(bikedyn.AnalysisError, match="maximum speed must be positive"):
        bike.stability(max_speed=-1)
    with pytest.raises(bikedyn.AnalysisError, match="speed must be finite"):
        bike.eig([1.0, float("nan")])
    with pytest.raises(bikedyn.SimulationError, match="step"):
        bike.simulate(5.0, duration=1.0, step=0.0)
    for error in (bikedyn.ParameterError, bikedyn.GeometryError, bikedyn.AnalysisError, bikedyn.SimulationError):
        assert issubclass(error, bikedyn.BikedynError) and issubclass(error, ValueError)
