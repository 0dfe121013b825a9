"""Writes BicycleParameters' YAML parameter sets and the leaning-rider model's eigenvalues
that bikedyn's tests compare with.

Run with BicycleParameters 1.5.2 installed (`pip install bicycleparameters==1.5.2`), from
the repository root:

    python tests/data/bicycleparameters_sets.py

It writes, with each parameter set class's own `to_yaml`:

- runtime/data/bicycleparameters/parameter-sets/*.yml: the benchmark bicycle
  (`Meijaard2007`, the values of BicycleParameters' tests/parameter_sets/benchmark-benchmark.yml),
  Jason on the Browser as `Meijaard2007` and `Moore2019` sets
  (`parameter_dicts.meijaard2007_browser_jason`, `moore2019_browser_jason`), and Moore's
  leaning rider (`parameter_dicts.mooreriderlean2012_browser_jason`) as it is (no hip
  spring or damper) and with k9 = 300 N m/rad, c9 = 10 N m s/rad;
- tests/data/mooreriderlean2012-eigenvalues.json: the eigenvalues of BicycleParameters'
  `MooreRiderLean2012Model` for both leaning-rider sets at 0, 0.5, ..., 10 m/s
  (`calc_eigen(v=speeds)`), without the zero eigenvalues: the model's 12 states include
  the ignorable coordinates q1, q2, q3, q6, q8 and the rear wheel's rate u6, whose six
  eigenvalues are zero at every speed; they are the six of least modulus, each checked
  below 1e-9 here, and dropped.
"""

import json
import pathlib

import numpy as np
import yaml
from bicycleparameters import __version__
from bicycleparameters import parameter_dicts as dicts
from bicycleparameters.models import MooreRiderLean2012Model
from bicycleparameters.parameter_sets import (
    Meijaard2007ParameterSet,
    Moore2019ParameterSet,
    MooreRiderLean2012ParameterSet,
)

REPO = pathlib.Path(__file__).resolve().parents[2]
SETS = REPO / "runtime" / "data" / "bicycleparameters" / "parameter-sets"
SPEEDS = np.linspace(0.0, 10.0, 21)
HIP = {"k9": 300.0, "c9": 10.0}
ZEROS = 6


def benchmark_values():
    # BicycleParameters' own test set, read as its test reads it.
    import bicycleparameters.tests as tests

    path = pathlib.Path(tests.__file__).parent / "parameter_sets" / "benchmark-benchmark.yml"
    with open(path) as f:
        return yaml.load(f, Loader=yaml.FullLoader)["values"]


def leaning_rider_eigenvalues(values):
    model = MooreRiderLean2012Model(MooreRiderLean2012ParameterSet(values))
    eigenvalues, _ = model.calc_eigen(v=SPEEDS)
    rows = []
    for v, row in zip(SPEEDS, eigenvalues):
        row = sorted(row, key=abs)
        assert max(abs(e) for e in row[:ZEROS]) < 1e-9 < min(abs(e) for e in row[ZEROS:]), (v, row)
        kept = sorted(row[ZEROS:], key=lambda e: (e.real, e.imag))
        rows.append({"v": float(v), "eigenvalues_re_im": [[float(e.real), float(e.imag)] for e in kept]})
    return rows


def main():
    SETS.mkdir(parents=True, exist_ok=True)
    Meijaard2007ParameterSet(benchmark_values(), True).to_yaml(SETS / "meijaard2007-benchmark.yml")
    Meijaard2007ParameterSet(dicts.meijaard2007_browser_jason, True).to_yaml(SETS / "meijaard2007-browser-jason.yml")
    Moore2019ParameterSet(dicts.moore2019_browser_jason).to_yaml(SETS / "moore2019-browser-jason.yml")
    leaning = {
        "mooreriderlean2012-browser-jason.yml": dict(dicts.mooreriderlean2012_browser_jason),
        "mooreriderlean2012-browser-jason-hip.yml": {**dicts.mooreriderlean2012_browser_jason, **HIP},
    }
    reference = {
        "comment": (
            "Eigenvalues (1/s) of BicycleParameters' MooreRiderLean2012Model, written by "
            "tests/data/bicycleparameters_sets.py with BicycleParameters " + __version__ + ": "
            "calc_eigen(v=speeds) on each parameter set file, the six zero eigenvalues of the "
            "ignorable coordinates and the rear wheel's rate (those of least modulus, each below "
            "1e-9) dropped, the others sorted by real then imaginary part."
        ),
        "sets": {},
    }
    for name, values in leaning.items():
        MooreRiderLean2012ParameterSet(values).to_yaml(SETS / name)
        reference["sets"][name] = leaning_rider_eigenvalues(values)
    # One line a speed.
    sets = ",\n".join(
        f"  {json.dumps(name)}: [\n" + ",\n".join("   " + json.dumps(row) for row in rows) + "\n  ]"
        for name, rows in reference["sets"].items()
    )
    text = f'{{\n "comment": {json.dumps(reference["comment"])},\n "sets": {{\n{sets}\n }}\n}}\n'
    assert json.loads(text) == reference
    with open(REPO / "tests" / "data" / "mooreriderlean2012-eigenvalues.json", "w") as f:
        f.write(text)


if __name__ == "__main__":
    main()
