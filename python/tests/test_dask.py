"""bikedyn.dask on a LocalCluster of two worker processes: the local batch, bit for bit."""

import numpy as np
import pandas as pd
import pytest

import bikedyn

distributed = pytest.importorskip("distributed")
dd = pytest.importorskip("dask.dataframe")
from bikedyn.dask import map_designs, sweep_grid  # noqa: E402

from conftest import random_designs  # noqa: E402

N = 200_000


@pytest.fixture(scope="module")
def client():
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        with distributed.Client(cluster) as client:
            yield client


def assert_same(frame, batch):
    for name in ("weave_speed", "capsize_speed", "weave_birth_speed"):
        np.testing.assert_array_equal(frame[name].to_numpy(), getattr(batch, name), err_msg=name)
    assert list(frame["error"]) == batch.error


def test_two_hundred_thousand_designs_on_two_workers_equal_the_local_batch(client):
    designs = random_designs(N, seed=7)
    designs["mB"][12_345] = -2.0  # one invalid design, in the first chunk
    designs["IBxx"][N - 1] = np.nan  # and one in the last
    frame = map_designs(designs, client=client, chunk=30_000)
    local = bikedyn.stability_batch(designs)
    assert isinstance(frame, pd.DataFrame) and len(frame) == N
    # The inputs come back in input order, row by row.
    for name, column in designs.items():
        np.testing.assert_array_equal(frame[name].to_numpy(), column)
    assert_same(frame, local)
    assert frame["error"][12_345].startswith("design 12345: mB = -2.0")
    assert frame["error"][N - 1].startswith(f"design {N - 1}: IBxx = NaN")
    assert frame["weave_speed"].notna().sum() > N // 2


def test_a_pandas_frame_keeps_its_index_and_a_dask_frame_stays_lazy(client):
    designs = pd.DataFrame(random_designs(1_000, seed=8), index=np.arange(1_000) * 3 + 5)
    local = bikedyn.stability_batch(designs)
    frame = map_designs(designs, client=client, chunk=300)
    assert (frame.index == designs.index).all()
    assert_same(frame, local)
    lazy = map_designs(dd.from_pandas(designs, npartitions=4), client=client)
    assert isinstance(lazy, dd.DataFrame)
    computed = lazy.compute()
    np.testing.assert_array_equal(computed["weave_speed"].to_numpy(), local.weave_speed)
    assert (computed.index == designs.index).all()


def test_without_a_client_the_chunks_run_here():
    designs = random_designs(500, seed=9)
    frame = map_designs(designs, chunk=128)
    assert_same(frame, bikedyn.stability_batch(designs))
    with pytest.raises(ValueError, match="chunk"):
        map_designs(designs, chunk=0)
    with pytest.raises(ValueError, match="`c` has 3 values"):
        map_designs({**designs, "c": [0.1, 0.2, 0.3]})


def test_sweep_grid_is_the_cartesian_product(client):
    trail = bikedyn.geometry_inputs()["frame.trail"]
    trails = trail + np.linspace(-0.03, 0.05, 9)
    angles = np.linspace(66.0, 76.0, 6)
    frame = sweep_grid(None, {"trail": trails, "head_tube_angle_deg": angles}, client=client, chunk=10)
    assert len(frame) == 54
    np.testing.assert_array_equal(frame["trail"].to_numpy(), np.repeat(trails, 6))
    np.testing.assert_array_equal(frame["head_tube_angle_deg"].to_numpy(), np.tile(angles, 9))
    local = bikedyn.geometry_batch({"trail": np.repeat(trails, 6), "head_tube_angle_deg": np.tile(angles, 9)})
    assert_same(frame, local)
    one = bikedyn.Bicycle.from_geometry({"trail": trails[4], "head_tube_angle_deg": angles[2]}).stability()
    assert frame["weave_speed"][4 * 6 + 2] == one.weave_speed
    with pytest.raises(ValueError):
        sweep_grid(None, {})
