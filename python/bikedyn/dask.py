"""Design-space studies on a Dask cluster (``pip install ./python[dask]``).

:func:`map_designs` splits a table of designs into chunks of ``chunk`` rows, runs
:func:`bikedyn.stability_batch` on each chunk on the cluster's workers (each chunk itself
spread over the worker's cores in Rust) and gathers one row per design, in input order; the
numbers are those of a local :func:`bikedyn.stability_batch`, bit for bit. :func:`sweep_grid`
does the same over the Cartesian product of geometry inputs.

The same code runs on a laptop's ``distributed.LocalCluster`` and on a multi-node cluster
(``dask_jobqueue.SLURMCluster``/``PBSCluster``, or ``dask_kubernetes``): pass its ``Client``.
"""

from __future__ import annotations

import os
from typing import Any, Dict, List, Mapping, Optional, Sequence

import numpy as np
import pandas as pd

import bikedyn

__all__ = ["map_designs", "sweep_grid"]

#: Designs per task by default: large enough that scheduling costs little, small enough that
#: every worker gets several tasks.
DEFAULT_CHUNK = 50_000

_RESULT_COLUMNS = ("weave_speed", "capsize_speed", "weave_birth_speed")


def _chunk_stability(columns: Dict[str, np.ndarray], first_index: int, model: str, max_speed: float) -> Dict[str, Any]:
    result = bikedyn.stability_batch(columns, model, max_speed, first_index=first_index)
    return result.to_dict()


def _chunk_geometry(columns: Dict[str, np.ndarray], base: Optional[str], model: str, max_speed: float) -> Dict[str, Any]:
    return bikedyn.geometry_batch(columns, base, model, max_speed).to_dict()


def _frame(inputs: Dict[str, np.ndarray], parts: Sequence[Dict[str, Any]], index: Any = None) -> pd.DataFrame:
    data: Dict[str, Any] = dict(inputs)
    for name in _RESULT_COLUMNS:
        data[name] = np.concatenate([p[name] for p in parts]) if parts else np.zeros(0)
    frame = pd.DataFrame(data)
    # Object dtype keeps None (not NaN) for a valid design.
    frame["error"] = pd.Series([e for p in parts for e in p["error"]], index=frame.index, dtype=object)
    if index is not None:
        frame.index = index
    return frame


def _get_client(client: Any) -> Any:
    if client is not None:
        return client
    try:
        from distributed import get_client

        return get_client()
    except (ImportError, ValueError):
        return None


def _run(client: Any, function: Any, chunks: List[Dict[str, np.ndarray]], extra: List[Any]) -> List[Dict[str, Any]]:
    """``function(chunk, extra[i], *rest)`` for every chunk, on the cluster when there is
    one, in order."""
    if client is None:
        return [function(chunk, *args) for chunk, args in zip(chunks, extra)]
    futures = [client.submit(function, client.scatter([chunk])[0], *args, pure=False) for chunk, args in zip(chunks, extra)]
    return client.gather(futures)


def _split(columns: Dict[str, np.ndarray], n: int, chunk: int) -> List[Dict[str, np.ndarray]]:
    if chunk < 1:
        raise ValueError(f"chunk must be a positive number of designs, got {chunk}")
    return [{k: v[start : start + chunk] for k, v in columns.items()} for start in range(0, n, chunk)]


def map_designs(
    designs: Any,
    client: Any = None,
    chunk: int = DEFAULT_CHUNK,
    model: str = bikedyn.DEFAULT_MODEL,
    max_speed: float = bikedyn.DEFAULT_MAX_SPEED,
) -> Any:
    """Weave, capsize and weave-birth speeds (m/s) of every design, on a Dask cluster.

    ``designs``: every parameter of the model as equal-length columns, a dict of arrays, a
    pandas DataFrame or a Dask DataFrame. ``client``: a ``distributed.Client`` (the current
    one when None; without any, the chunks run in this process). Returns a pandas DataFrame
    (a lazy Dask DataFrame for a Dask DataFrame), one row per design in input order: the
    inputs, ``weave_speed``, ``capsize_speed``, ``weave_birth_speed`` (NaN where none) and
    ``error`` (None, or why the design is invalid).
    """
    try:
        import dask.dataframe as dd
    except ImportError:  # pragma: no cover - the extra is not installed
        dd = None
    if dd is not None and isinstance(designs, dd.DataFrame):
        meta = designs._meta.astype("float64").assign(
            **{name: np.zeros(0) for name in _RESULT_COLUMNS}, error=pd.Series([], dtype=object)
        )
        return designs.map_partitions(_partition_stability, model, max_speed, meta=meta)
    names, columns, n = bikedyn._columns(designs, "designs")
    table = dict(zip(names, columns))
    index = designs.index if isinstance(designs, pd.DataFrame) else None
    chunks = _split(table, n, int(chunk))
    extra = [[i * int(chunk), model, float(max_speed)] for i in range(len(chunks))]
    parts = _run(_get_client(client), _chunk_stability, chunks, extra)
    return _frame(table, parts, index)


def _partition_stability(frame: pd.DataFrame, model: str, max_speed: float) -> pd.DataFrame:
    names, columns, _ = bikedyn._columns(frame, "designs")
    table = dict(zip(names, columns))
    result = bikedyn.stability_batch(table, model, max_speed)
    return _frame(table, [result.to_dict()], frame.index)


def sweep_grid(
    base: Optional[Any],
    grid: Mapping[str, Any],
    client: Any = None,
    chunk: int = DEFAULT_CHUNK,
    model: str = bikedyn.DEFAULT_MODEL,
    max_speed: float = bikedyn.DEFAULT_MAX_SPEED,
) -> pd.DataFrame:
    """Critical speeds over the Cartesian product of geometry inputs.

    ``base``: a geometry file's path, or None for the nominal bicycle and rider. ``grid``:
    input key (see :func:`bikedyn.geometry_inputs`, e.g. ``trail`` in m,
    ``head_tube_angle_deg`` in degrees) to its values. Returns a pandas DataFrame with one row
    per grid point (the last key varying fastest): the inputs, ``weave_speed``,
    ``capsize_speed``, ``weave_birth_speed`` and ``error``.
    """
    if not grid:
        raise ValueError("grid needs at least one input and its values")
    keys = [str(k) for k in grid]
    axes = []
    for key in keys:
        axis = np.atleast_1d(np.asarray(grid[key], dtype=np.float64))
        if axis.ndim != 1:
            raise ValueError(f"grid: `{key}` must be a 1-d array of values, got shape {axis.shape}")
        axes.append(axis)
    mesh = np.meshgrid(*axes, indexing="ij")
    table = {key: np.ascontiguousarray(m.ravel()) for key, m in zip(keys, mesh)}
    n = int(np.prod([len(a) for a in axes]))
    path = None if base is None else os.fspath(base)
    chunks = _split(table, n, int(chunk))
    extra = [[path, model, float(max_speed)] for _ in chunks]
    parts = _run(_get_client(client), _chunk_geometry, chunks, extra)
    return _frame(table, parts)
