"""Throughput of the Python package, in one process on this machine:

1. ``Bicycle.eig`` at 100 001 speeds against BicycleParameters' ``Bicycle.eig`` (dense
   eigenvalues of the state matrix, numpy/LAPACK) on the same speeds;
2. ``stability_batch`` of 10⁶ random valid designs (designs/s);
3. ``bikedyn.dask.map_designs`` on a LocalCluster (2 worker processes) on the same designs.

Run: ``python python/benchmarks/compare.py [--designs N]``.
"""

import argparse
import os
import pathlib
import time

import numpy as np

import bikedyn


def random_designs(n, seed=0):
    rng = np.random.default_rng(seed)
    benchmark = bikedyn.Bicycle.from_library("Benchmark").parameters
    designs = {k: (np.full(n, v) if k == "g" else v * rng.uniform(0.9, 1.1, n)) for k, v in benchmark.items()}
    # A wheel's axial moment cannot exceed its mass times its radius squared: keep it inside.
    for wheel in "RF":
        limit = 0.999 * designs[f"m{wheel}"] * designs[f"r{wheel}"] ** 2
        designs[f"I{wheel}yy"] = np.minimum(designs[f"I{wheel}yy"], limit)
    return designs


def timed(f, repeat=1):
    best = float("inf")
    for _ in range(repeat):
        t = time.perf_counter()
        result = f()
        best = min(best, time.perf_counter() - t)
    return best, result


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--speeds", type=int, default=100_001)
    parser.add_argument("--designs", type=int, default=1_000_000)
    parser.add_argument("--workers", type=int, default=2)
    args = parser.parse_args()
    print(f"machine: {os.cpu_count()} logical cores")

    speeds = np.linspace(0.0, 10.0, args.speeds)
    bike = bikedyn.Bicycle.from_library("Benchmark")
    ours, values = timed(lambda: bike.eig(speeds), repeat=3)
    print(f"Bicycle.eig, {args.speeds} speeds: {ours:.3f} s ({args.speeds / ours:,.0f} speeds/s)")
    try:
        import bicycleparameters as bp

        data = pathlib.Path(bp.__file__).parent / "app-data"
        theirs_bike = bp.Bicycle("Benchmark", pathToData=str(data))
        theirs, (evals, _) = timed(lambda: theirs_bike.eig(speeds))
        # BicycleParameters' copy of the benchmark rounds IHxx, IHzz, IHxz to 4 decimals:
        # compare on its own parameters.
        values = bikedyn.Bicycle.from_bicycleparameters(theirs_bike).eig(speeds)
        def canonical_order(z):
            # By real part (rounded, so that a conjugate pair's round-off cannot swap it),
            # then imaginary part.
            keys = np.lexsort((z.imag, np.round(z.real, 8)), axis=-1)
            return np.take_along_axis(z, keys, axis=-1)

        diff = np.abs(canonical_order(values) - canonical_order(evals)).max()
        print(f"BicycleParameters Bicycle.eig, same speeds: {theirs:.3f} s; ratio {theirs / ours:.1f}x; "
              f"largest difference {diff:.1e} 1/s")
    except ImportError:
        print("BicycleParameters not installed: no comparison")

    designs = random_designs(args.designs, seed=1)
    local, batch = timed(lambda: bikedyn.stability_batch(designs))
    valid = sum(e is None for e in batch.error)
    print(f"stability_batch, {args.designs} designs ({valid} valid, "
          f"{int(np.isfinite(batch.weave_speed).sum())} with a weave speed): {local:.2f} s "
          f"({args.designs / local:,.0f} designs/s)")

    try:
        import distributed

        from bikedyn.dask import map_designs
    except ImportError:
        print("dask not installed: no cluster run")
        return
    with distributed.LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, distributed.Client(cluster) as client:
        map_designs(random_designs(1000), client=client)  # warm the workers
        cluster_time, frame = timed(lambda: map_designs(designs, client=client))
    same = np.array_equal(frame["weave_speed"].to_numpy(), batch.weave_speed, equal_nan=True)
    print(f"map_designs on a LocalCluster of {args.workers} processes: {cluster_time:.2f} s "
          f"({args.designs / cluster_time:,.0f} designs/s, {local / cluster_time:.2f}x the single process); "
          f"identical to stability_batch: {same}")


if __name__ == "__main__":
    main()
