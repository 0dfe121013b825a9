"""Agreement with BicycleParameters (PyPI bicycleparameters 1.5.2), where it is installed."""

import pathlib

import numpy as np
import pytest

import bikedyn
from bikedyn import Bicycle

bp = pytest.importorskip("bicycleparameters")
DATA = pathlib.Path(bp.__file__).parent / "app-data"
NAMES = sorted(p.name for p in (DATA / "bicycles").iterdir() if (p / "Parameters").is_dir())


def sorted_by_real_part(values):
    # Our order: by real part, then imaginary part.
    return np.array([sorted(row, key=lambda z: (z.real, z.imag)) for row in values])


@pytest.mark.parametrize("name", NAMES)
def test_eigenvalues_agree_with_bicycleparameters(name):
    theirs_bike = bp.Bicycle(name, pathToData=str(DATA))
    ours = Bicycle.from_bicycleparameters(theirs_bike)
    speeds = np.linspace(0.0, 10.0, 101)
    evals, _ = theirs_bike.eig(speeds)
    mine = ours.eig(speeds)
    scale = np.abs(evals).max(axis=1, keepdims=True)
    # Dense eigenvalues (LAPACK) against polynomial roots: agree to round-off of the
    # largest eigenvalue; at the double root of the weave's birth, to its square root.
    np.testing.assert_allclose(mine, sorted_by_real_part(evals), rtol=0, atol=1e-7 * scale.max())
    far = np.abs(speeds[:, None] - np.array([ours.stability().weave_birth_speed or -1])) > 0.1
    close = np.abs(mine - sorted_by_real_part(evals)) <= 1e-11 * scale
    assert close[far[:, 0]].all()


def test_canonical_matrices_agree_with_benchmark_par_to_canonical():
    from bicycleparameters.bicycle import benchmark_par_to_canonical

    ours = Bicycle.from_library("Browser+Jason")
    M, C1, K0, K2 = benchmark_par_to_canonical(dict(ours.parameters))
    c = ours.canonical()
    for mine, theirs in ((c["M"], M), (c["C1"], C1), (c["K0"], K0), (c["K2"], K2)):
        np.testing.assert_allclose(mine, np.asarray(theirs, dtype=float), rtol=1e-12, atol=1e-12)
