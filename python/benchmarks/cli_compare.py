"""Whole-process figures of the ``bikedyn`` command line, side by side with BicycleParameters.

1. ``bikedyn eig --speeds 0:10:0.0001`` (100 001 speeds) to /dev/null with ``--json``,
   ``--csv`` and the table: wall time (best and median of the runs) and peak resident memory;
   BicycleParameters' ``Bicycle.eig`` on the same speeds, in process.
2. ``bikedyn stability --batch`` on N random valid designs (the benchmark's parameters
   scaled by U(0.9, 1.1) each, g fixed) from a CSV file, and the same rows as geometry
   inputs with ``--geometry``: wall time and designs/s; BicycleParameters computing the same
   weave and capsize speeds per design (the benchmark state matrix's eigenvalues on a 0.01 m/s
   grid to bracket the sign changes of the largest real part, refined by Brent's method) on
   a sample of the designs, per design.

Run: ``python python/benchmarks/cli_compare.py [--bikedyn target/release/bikedyn]
[--designs N] [--runs R] [--sample S]``.
"""

import argparse
import os
import pathlib
import resource
import statistics
import subprocess
import tempfile
import time

import numpy as np

from compare import random_designs

ROOT = pathlib.Path(__file__).resolve().parents[2]


def whole_process(command, runs):
    """Best and median wall time (s) of `runs` runs, and the largest peak RSS (MiB)."""
    times = []
    for _ in range(runs):
        start = time.perf_counter()
        subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
        times.append(time.perf_counter() - start)
    peak = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024
    return min(times), statistics.median(times), peak


def write_csv(path, columns):
    names = list(columns)
    table = np.column_stack([columns[name] for name in names])
    np.savetxt(path, table, delimiter=",", header=",".join(names), comments="", fmt="%.17g")


def bicycleparameters_critical_speeds(par):
    """Weave and capsize speeds with BicycleParameters' canonical matrices and state matrix."""
    from bicycleparameters.bicycle import ab_matrix, benchmark_par_to_canonical
    from scipy.optimize import brentq

    M, C1, K0, K2 = benchmark_par_to_canonical(par)

    def largest_real_part(v):
        A, _ = ab_matrix(M, C1, K0, K2, v, par["g"])
        return np.linalg.eigvals(A).real.max()

    grid = np.arange(0.0, 20.0 + 1e-9, 0.01)
    values = np.array([largest_real_part(v) for v in grid])
    crossings = [
        brentq(largest_real_part, grid[i], grid[i + 1], xtol=1e-14)
        for i in range(len(grid) - 1)
        if np.sign(values[i]) != np.sign(values[i + 1])
    ]
    # Unstable at rest: the first crossing is the weave speed, the second the capsize speed.
    return (crossings + [None, None])[:2]


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--bikedyn", default=str(ROOT / "target/release/bikedyn"))
    parser.add_argument("--designs", type=int, default=1_000_000)
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--sample", type=int, default=20)
    args = parser.parse_args()
    print(f"machine: {os.cpu_count()} logical cores")
    bikedyn = args.bikedyn

    speeds = "0:10:0.0001"
    for flag in ["--json", "--csv", None]:
        command = [bikedyn, "eig", "--speeds", speeds] + ([flag] if flag else [])
        best, median, peak = whole_process(command, args.runs)
        print(f"eig {speeds} {flag or '(table)'}: best {best * 1e3:.1f} ms, median {median * 1e3:.1f} ms, "
              f"peak RSS so far {peak:.1f} MiB")
    try:
        import bicycleparameters as bp

        bike = bp.Bicycle("Benchmark", pathToData=str(pathlib.Path(bp.__file__).parent / "app-data"))
        start = time.perf_counter()
        bike.eig(np.linspace(0.0, 10.0, 100_001))
        print(f"BicycleParameters Bicycle.eig, 100 001 speeds: {time.perf_counter() - start:.2f} s")
    except Exception as error:  # the comparison is optional: say why it is missing
        print(f"BicycleParameters Bicycle.eig not run: {error}")

    with tempfile.TemporaryDirectory() as scratch:
        designs = random_designs(args.designs)
        path = pathlib.Path(scratch) / "designs.csv"
        write_csv(path, designs)
        best, median, _ = whole_process([bikedyn, "stability", "--batch", str(path)], args.runs)
        print(f"stability --batch, {args.designs} designs: best {best:.2f} s, median {median:.2f} s "
              f"({args.designs / best:,.0f} designs/s)")
        ours_per_design = best / args.designs

        rng = np.random.default_rng(1)
        geometry = {
            "frame.wheelbase": rng.uniform(0.95, 1.10, args.designs),
            "frame.trail": rng.uniform(0.04, 0.09, args.designs),
        }
        geometry_path = pathlib.Path(scratch) / "geometry.csv"
        write_csv(geometry_path, geometry)
        base = str(ROOT / "runtime/data/nominal-bicycle.toml")
        best, median, _ = whole_process(
            [bikedyn, "stability", "--batch", str(geometry_path), "--geometry", base], args.runs
        )
        print(f"stability --batch --geometry, {args.designs} designs: best {best:.2f} s, median {median:.2f} s "
              f"({args.designs / best:,.0f} designs/s)")

        try:
            sample = [{k: float(v[i]) for k, v in designs.items()} for i in range(args.sample)]
            start = time.perf_counter()
            for par in sample:
                bicycleparameters_critical_speeds(par)
            theirs = (time.perf_counter() - start) / args.sample
            print(f"BicycleParameters weave and capsize speeds: {theirs * 1e3:.1f} ms a design "
                  f"(mean of {args.sample}); bikedyn is {theirs / ours_per_design:,.0f}x faster a design")
        except Exception as error:
            print(f"BicycleParameters critical speeds not run: {error}")


if __name__ == "__main__":
    main()
