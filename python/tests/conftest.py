"""Shared fixtures: the command line, for agreement tests."""

import json
import os
import pathlib
import subprocess

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]


def _cli_path():
    explicit = os.environ.get("BIKEDYN_CLI")
    if explicit:
        return pathlib.Path(explicit)
    target = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", REPO / "target"))
    return target / "release" / "bikedyn"


@pytest.fixture(scope="session")
def cli():
    """Runs `bikedyn ARGS --json` and returns the parsed JSON. Skips when the release binary
    is not built, unless BIKEDYN_REQUIRE_CLI is set (as in CI, after `cargo run --release`)."""
    path = _cli_path()
    if not path.exists():
        if os.environ.get("BIKEDYN_REQUIRE_CLI"):
            pytest.fail(f"the command line {path} is not built (`cargo build --release`)")
        pytest.skip(f"the command line {path} is not built (`cargo build --release`)")

    def run(*args):
        out = subprocess.run([str(path), *args, "--json"], check=True, capture_output=True, text=True)
        return json.loads(out.stdout)

    return run


def random_designs(n, seed=0):
    """n designs around the benchmark bicycle: every parameter but g scaled by a factor in
    [0.9, 1.1] (a wheel's axial moment kept within m r²), as a dict of arrays."""
    import numpy as np

    import bikedyn

    rng = np.random.default_rng(seed)
    benchmark = bikedyn.Bicycle.from_library("Benchmark").parameters
    designs = {k: (np.full(n, v) if k == "g" else v * rng.uniform(0.9, 1.1, n)) for k, v in benchmark.items()}
    # A wheel's axial moment cannot exceed its mass times its radius squared (all of the mass
    # at the rim), which independent factors can break: keep it just inside.
    for wheel in "RF":
        limit = 0.999 * designs[f"m{wheel}"] * designs[f"r{wheel}"] ** 2
        designs[f"I{wheel}yy"] = np.minimum(designs[f"I{wheel}yy"], limit)
    return designs


# With BIKEDYN_REQUIRE_ALL set (as in CI, where every extra is installed), a skipped test or
# module is a failure: a missing dependency must not pass for a green run.
@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item, call):
    outcome = yield
    report = outcome.get_result()
    if os.environ.get("BIKEDYN_REQUIRE_ALL") and report.skipped:
        report.outcome = "failed"


@pytest.hookimpl(hookwrapper=True)
def pytest_make_collect_report(collector):
    outcome = yield
    report = outcome.get_result()
    if os.environ.get("BIKEDYN_REQUIRE_ALL") and report.skipped:
        report.outcome = "failed"
