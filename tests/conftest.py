"""Shared helpers of the test suite, and its tiers.

Markers (registered in ``pyproject.toml``, checked with ``--strict-markers``) say what a test
needs: ``sumo``, ``slow``, ``dask``, ``browser``, ``gui``, ``faults``.  A test with none of
them is marked ``quick`` here, so ``python -m pytest -m quick`` is the quick tier: the model
and the pure layers, well under a minute.

Tools a newcomer may not have (chromium, ``scripts/node_modules``, Xvfb, ``unshare -m`` as
root): :func:`require_tool` and :func:`skip_or_fail` skip with the reason on such a machine,
and fail under ``CI=true``, where ``.ci/run`` installs them and the tests must run.
"""

import os
import shutil
import subprocess
import time
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
SHARED = REPO.parent / "shared"

#: markers that keep a test out of the quick tier
HEAVY = ("sumo", "slow", "dask", "browser", "gui", "faults")

def in_ci() -> bool:
    """Under CI (``CI=true``) every tool is installed and every test must run."""
    return os.environ.get("CI") == "true"


def skip_or_fail(reason: str):
    """Skip the test with ``reason``; under CI, where it must run, fail it instead."""
    if in_ci():
        pytest.fail(f"{reason} (CI=true: .ci/run must provide it)", pytrace=False)
    pytest.skip(reason)


def require_tool(name: str, why: str) -> str:
    """The path of the program ``name``, or a skip saying ``why`` the test needs it (a
    failure under CI)."""
    path = shutil.which(name)
    if path is None:
        skip_or_fail(f"needs {name} ({why})")
    return path


def require_unshare_root(why: str) -> None:
    """``unshare -m`` works here (root, mount namespaces), or a skip (a failure under CI)."""
    if shutil.which("unshare") is None:
        skip_or_fail(f"needs unshare(1) ({why})")
    probe = subprocess.run(["unshare", "-m", "true"], capture_output=True, text=True)
    if probe.returncode != 0:
        skip_or_fail(f"needs unshare -m as root ({why}): {probe.stderr.strip()}")


def wait_until(predicate, timeout_s: float, what: str, proc: subprocess.Popen | None = None,
               interval_s: float = 0.02):
    """Poll ``predicate`` until it is true and return its value.  Fails the test when ``proc``
    (if given) ends first, with its stderr, or after ``timeout_s`` (a generous bound: the
    wait is for the condition, not for the time), killing ``proc``."""
    deadline = time.monotonic() + timeout_s
    while True:
        got = predicate()
        if got:
            return got
        if proc is not None and proc.poll() is not None:
            err = proc.stderr.read() if proc.stderr is not None else ""
            pytest.fail(f"the process ended (status {proc.returncode}) before {what}:\n{err}",
                        pytrace=False)
        if time.monotonic() > deadline:
            if proc is not None:
                proc.kill()
                proc.wait()
            pytest.fail(f"not within {timeout_s:g} s: {what}", pytrace=False)
        time.sleep(interval_s)


def pytest_collection_modifyitems(config, items):
    """A test that carries none of the heavy markers is in the quick tier."""
    for item in items:
        if not any(item.get_closest_marker(m) for m in HEAVY):
            item.add_marker("quick")


def runs_of(out: Path, batch_pid: int | None = None) -> list[int]:
    """The pids of the batch's run processes working under ``out`` (a run's process, forked
    or spawned, works in its folder under ``out/.work``) and, given the batch's pid, of its
    fork server."""
    found, work = [], str(out / ".work") + os.sep
    server = f"sumo_mobility.studies.forkserver {batch_pid}"
    for p in Path("/proc").iterdir():
        if not p.name.isdigit():
            continue
        try:
            cwd = os.readlink(p / "cwd") + os.sep
            cmd = (p / "cmdline").read_bytes().replace(b"\0", b" ").decode().strip()
        except OSError:
            continue
        if cwd.startswith(work) or (batch_pid is not None and cmd.endswith(server)):
            found.append(int(p.name))
    return found


@pytest.fixture(scope="session")
def paper_tables():
    from sumo_mobility.paper import tables as paper_tables
    return paper_tables.load(SHARED / "paper")


@pytest.fixture(scope="session")
def calibration(paper_tables):
    from sumo_mobility.paper import calibration
    return calibration.calibrate(paper_tables)
