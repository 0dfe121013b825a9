"""BicycleParameters' YAML parameter sets (its `ParameterSet.to_yaml`), read by the bikedyn
command line, against BicycleParameters' own models computed here (PyPI bicycleparameters
1.5.2, where it is installed): the leaning rider (`MooreRiderLean2012Model`, with and
without a hip spring and damper) to 1e-8, the benchmark and principal sets
(`Meijaard2007Model`) to 1e-10."""

import pathlib

import numpy as np
import pytest

bp = pytest.importorskip("bicycleparameters")
yaml = pytest.importorskip("yaml")
from bicycleparameters import parameter_dicts  # noqa: E402
from bicycleparameters.models import Meijaard2007Model, MooreRiderLean2012Model  # noqa: E402
from bicycleparameters.parameter_sets import (  # noqa: E402
    Meijaard2007ParameterSet,
    Moore2019ParameterSet,
    MooreRiderLean2012ParameterSet,
)

REPO = pathlib.Path(__file__).resolve().parents[2]
SETS = REPO / "runtime" / "data" / "bicycleparameters" / "parameter-sets"
SPEEDS = np.linspace(0.0, 10.0, 21)
# MooreRiderLean2012Model's 12 states include the ignorable coordinates q1, q2, q3, q6, q8 and
# the rear wheel's rate u6: six eigenvalues that are zero at every speed, dropped as the six
# of least modulus (each checked to be below 1e-9); bikedyn's rider_lean model has the other six.
ZERO_EIGENVALUES = 6


def nonzero(row, zeros):
    row = sorted(row, key=abs)
    assert all(abs(e) < 1e-9 for e in row[:zeros])
    return np.array(row[zeros:])


def set_distance(a, b):
    """The largest distance from an eigenvalue of either set to the nearest of the other."""
    d = np.abs(np.asarray(a)[:, None] - np.asarray(b)[None, :])
    return max(d.min(axis=1).max(), d.min(axis=0).max())


def cli_eigenvalues(cli, path, model):
    out = cli("eig", "--model", model, "--params", str(path), "--speeds", "0:10:0.5")
    assert out["speeds"] == pytest.approx(list(SPEEDS))
    return [np.array([complex(re, im) for re, im in row]) for row in out["eigenvalues"]]


def leaning_rider_sets(tmp_path):
    """The shipped files and one written here by to_yaml with another hip spring and damper."""
    fresh = tmp_path / "leaning-fresh.yml"
    values = {**parameter_dicts.mooreriderlean2012_browser_jason, "k9": 40.0, "c9": 3.0}
    MooreRiderLean2012ParameterSet(values).to_yaml(str(fresh))
    shipped = [SETS / "mooreriderlean2012-browser-jason.yml", SETS / "mooreriderlean2012-browser-jason-hip.yml"]
    return shipped + [fresh]


def test_leaning_rider_agrees_with_moore_rider_lean_2012_model(cli, tmp_path):
    at_five = []
    for path in leaning_rider_sets(tmp_path):
        with open(path) as f:
            values = yaml.safe_load(f)["values"]
        theirs, _ = MooreRiderLean2012Model(MooreRiderLean2012ParameterSet(values)).calc_eigen(v=SPEEDS)
        ours = cli_eigenvalues(cli, path, "rider_lean")
        for v, their_row, our_row in zip(SPEEDS, theirs, ours):
            their_row = nonzero(their_row, ZERO_EIGENVALUES)
            assert len(our_row) == len(their_row) == 6
            assert set_distance(our_row, their_row) <= 1e-8, (path.name, v, our_row, their_row)
        at_five.append(ours[10])
    # The hip spring and damper matter: the three sets differ.
    assert set_distance(at_five[0], at_five[1]) > 0.1 and set_distance(at_five[1], at_five[2]) > 0.1


@pytest.mark.parametrize(
    "parameter_set",
    [
        lambda: Meijaard2007ParameterSet(parameter_dicts.meijaard2007_browser_jason, True),
        lambda: Moore2019ParameterSet(parameter_dicts.moore2019_browser_jason),
    ],
    ids=["Meijaard2007", "Moore2019"],
)
def test_benchmark_and_principal_sets_agree_with_meijaard_2007_model(cli, tmp_path, parameter_set):
    parameter_set = parameter_set()
    path = tmp_path / "set.yml"
    parameter_set.to_yaml(str(path))
    theirs, _ = Meijaard2007Model(parameter_set.to_parameterization("Meijaard2007")).calc_eigen(v=SPEEDS)
    ours = cli_eigenvalues(cli, path, "whipple")
    for v, their_row, our_row in zip(SPEEDS, theirs, ours):
        assert set_distance(our_row, their_row) <= 1e-10 * max(1.0, np.abs(their_row).max()), (v, our_row, their_row)
