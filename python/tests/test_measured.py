"""Benchmark parameters from raw measurements (BicycleParameters' Measured.txt files), computed
live with BicycleParameters, against the values pinned in
runtime/tests/data/bicycleparameters-measured.json, which bikedyn's Rust tests compare its own
computation with (`runtime/src/params/measured/tests.rs`).

`python python/tests/test_measured.py` rewrites that file.
"""

import json
import math
import pathlib
import re
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
DATA = ROOT / "runtime" / "data" / "bicycleparameters"
PINNED = ROOT / "runtime" / "tests" / "data" / "bicycleparameters-measured.json"

# Only raw data: the library computes these three from it.
RAW_ONLY = ["Gyro", "Rigidcl", "Stratos"]
# Measured with the table-height geometry, where BicycleParameters solves the steer axis tilt.
TABLE_HEIGHTS = ["Balanceassistv1", "Gyro", "Rigid", "Rigidcl"]


def correlated_lambda_from_abc(rF, rR, a, b, c):
    """The steer axis tilt as a function of the measurements: the root of
    sin(lam) (a + b) = rF - rR + c cos(lam), its derivatives by the implicit-function theorem.
    BicycleParameters' own lambda_from_abc returns a new independent variable instead, with the
    uncertainty of its initial guess atan(c / (a + b))."""
    from scipy.optimize import newton
    from uncertainties import wrap

    def tilt(rF, rR, a, b, c):
        return newton(lambda lam: math.sin(lam) * (a + b) - (rF - rR + c * math.cos(lam)),
                      math.atan(c / (a + b)), tol=1e-15)

    def slope(rF, rR, a, b, c):
        lam = tilt(rF, rR, a, b, c)
        return lam, (a + b) * math.cos(lam) + c * math.sin(lam)

    derivatives = [
        lambda *p: 1.0 / slope(*p)[1],
        lambda *p: -1.0 / slope(*p)[1],
        lambda *p: -math.sin(slope(*p)[0]) / slope(*p)[1],
        lambda *p: -math.sin(slope(*p)[0]) / slope(*p)[1],
        lambda *p: math.cos(slope(*p)[0]) / slope(*p)[1],
    ]
    return wrap(tilt, derivatives)(rF, rR, a, b, c)


def from_measured(name, correlated_tilt=False):
    """{parameter: [value, std]} of BicycleParameters' calculate_benchmark_from_measured."""
    import bicycleparameters as bp
    from bicycleparameters import geometry

    original = geometry.lambda_from_abc
    if correlated_tilt:
        geometry.lambda_from_abc = correlated_lambda_from_abc
    try:
        bike = bp.Bicycle(name, pathToData=str(DATA), forceRawCalc=True)
    finally:
        geometry.lambda_from_abc = original
    return {key: [value.nominal_value, value.std_dev] if hasattr(value, "std_dev") else [value, 0.0]
            for key, value in sorted(bike.parameters["Benchmark"].items())}


def compute_all():
    import bicycleparameters as bp

    return {
        "comment": (
            "Computed with BicycleParameters " + bp.__version__ + " from runtime/data/bicycleparameters: "
            "bicycleparameters.Bicycle(NAME, pathToData='runtime/data/bicycleparameters', forceRawCalc=True)"
            ".parameters['Benchmark'], each value as [nominal_value, std_dev]. 'stock': as BicycleParameters "
            "computes them. 'correlated_tilt': the same with geometry.lambda_from_abc replaced by the steer "
            "axis tilt as a function of the measurements (implicit-function derivatives, uncertainties.wrap), "
            "for the bicycles measured with the table-height geometry. Written by "
            "`python python/tests/test_measured.py`."
        ),
        "stock": {name: from_measured(name) for name in RAW_ONLY},
        "correlated_tilt": {name: from_measured(name, correlated_tilt=True) for name in TABLE_HEIGHTS},
    }


@pytest.fixture(scope="module")
def pinned():
    return json.loads(PINNED.read_text())


@pytest.mark.parametrize("name", RAW_ONLY)
def test_pinned_values_are_bicycleparameters_own(pinned, name):
    pytest.importorskip("bicycleparameters")
    live = from_measured(name)
    assert live.keys() == pinned["stock"][name].keys()
    for key, (value, std) in live.items():
        assert value == pytest.approx(pinned["stock"][name][key][0], rel=1e-12, abs=1e-15), key
        assert std == pytest.approx(pinned["stock"][name][key][1], rel=1e-9, abs=1e-15), key


@pytest.mark.parametrize("name", TABLE_HEIGHTS)
def test_pinned_correlated_tilt_values(pinned, name):
    pytest.importorskip("bicycleparameters")
    live = from_measured(name, correlated_tilt=True)
    for key, (value, std) in live.items():
        assert value == pytest.approx(pinned["correlated_tilt"][name][key][0], rel=1e-12, abs=1e-15), key
        assert std == pytest.approx(pinned["correlated_tilt"][name][key][1], rel=1e-9, abs=1e-15), key


if __name__ == "__main__":
    text = json.dumps(compute_all(), indent=1, sort_keys=True)
    # One parameter a line: [value, std] inline.
    text = re.sub(r"\[\s+(\S+),\s+(\S+)\s+\]", r"[\1, \2]", text)
    PINNED.write_text(text + "\n")
    print(f"wrote {PINNED}", file=sys.stderr)
