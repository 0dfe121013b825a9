"""stability_batch and geometry_batch: the same numbers as one Bicycle at a time."""

import math

import numpy as np
import pandas as pd
import pytest

import bikedyn
from bikedyn import Bicycle

from conftest import random_designs


def as_array(values):
    return np.array([np.nan if v is None else v for v in values])


def test_batch_equals_one_design_at_a_time():
    designs = random_designs(120, seed=1)
    batch = bikedyn.stability_batch(designs)
    assert len(batch) == 120 and batch.error == [None] * 120
    for i in range(120):
        s = Bicycle({k: v[i] for k, v in designs.items()}).stability()
        got = (batch.weave_speed[i], batch.capsize_speed[i], batch.weave_birth_speed[i])
        np.testing.assert_array_equal(got, as_array([s.weave_speed, s.capsize_speed, s.weave_birth_speed]))
    assert np.isfinite(batch.weave_speed).sum() > 60


def test_dataframe_structured_array_and_scalars_give_the_same():
    designs = random_designs(50, seed=2)
    reference = bikedyn.stability_batch(designs)
    frame = pd.DataFrame(designs)
    structured = np.rec.fromarrays(list(designs.values()), names=list(designs)).view(np.ndarray)
    scalar_g = {**designs, "g": 9.81}
    for data in (frame, structured, scalar_g):
        result = bikedyn.stability_batch(data)
        np.testing.assert_array_equal(result.weave_speed, reference.weave_speed)
        np.testing.assert_array_equal(result.capsize_speed, reference.capsize_speed)


def test_max_speed_and_model_are_passed_on():
    designs = random_designs(20, seed=3)
    low = bikedyn.stability_batch(designs, max_speed=5.0)
    for i in range(20):
        s = Bicycle({k: v[i] for k, v in designs.items()}).stability(5.0)
        np.testing.assert_array_equal(low.capsize_speed[i], as_array([s.capsize_speed]))
    with pytest.raises(bikedyn.UnknownModelError):
        bikedyn.stability_batch(designs, model="nope")
    with pytest.raises(bikedyn.AnalysisError, match="maximum speed"):
        bikedyn.stability_batch(designs, max_speed=0.0)


def test_a_bad_design_never_fails_the_batch():
    designs = random_designs(10, seed=4)
    clean = bikedyn.stability_batch(designs)
    designs["mB"][3] = -1.0
    designs["w"][7] = np.nan
    batch = bikedyn.stability_batch(designs)
    assert [i for i, e in enumerate(batch.error) if e] == [3, 7]
    assert batch.error[3].startswith("design 3: mB = -1.0")
    assert batch.error[7].startswith("design 7: w = NaN")
    assert np.isnan(batch.weave_speed[[3, 7]]).all() and np.isnan(batch.capsize_speed[[3, 7]]).all()
    good = [i for i in range(10) if i not in (3, 7)]
    np.testing.assert_array_equal(batch.weave_speed[good], clean.weave_speed[good])
    assert np.isfinite(clean.weave_speed).sum() >= 5
    offset = bikedyn.stability_batch(designs, first_index=100)
    assert offset.error[3].startswith("design 103: mB")


def test_wrong_lengths_and_missing_or_unknown_columns_are_named():
    designs = random_designs(10)
    with pytest.raises(ValueError, match="`IBxz` has 9 values"):
        bikedyn.stability_batch({**designs, "IBxz": designs["IBxz"][:9]})
    partial = dict(designs)
    del partial["zH"]
    with pytest.raises(bikedyn.ParameterError, match="missing parameters: zH"):
        bikedyn.stability_batch(partial)
    with pytest.raises(bikedyn.ParameterError, match="unknown parameter `zz`"):
        bikedyn.stability_batch({**designs, "zz": 1.0})
    with pytest.raises(TypeError):
        bikedyn.stability_batch([1, 2, 3])


def test_geometry_batch_equals_from_geometry():
    trail = bikedyn.geometry_inputs()["frame.trail"]
    trails = trail + np.array([-0.02, 0.0, 0.03, 0.05])
    angles = np.array([68.0, 70.0, 72.0, 74.0])
    batch = bikedyn.geometry_batch({"trail": trails, "head_tube_angle_deg": angles})
    for i in range(4):
        s = Bicycle.from_geometry({"trail": trails[i], "head_tube_angle_deg": angles[i]}).stability()
        np.testing.assert_array_equal(batch.weave_speed[i], as_array([s.weave_speed]))
    bad = bikedyn.geometry_batch({"rider.mass": [70.0, -5.0]})
    assert bad.error[0] is None and "mass" in bad.error[1]
    with pytest.raises(bikedyn.GeometryError, match="nope"):
        bikedyn.geometry_batch({"nope": [1.0]})
