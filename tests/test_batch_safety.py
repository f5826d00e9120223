"""A batch's folder is locked while it works in it; --jobs, a folder that can't be written and
a study's money are checked before anything runs.  Real processes, no mocks."""

import json
import os
import re
import shutil
import socket
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest
from conftest import REPO, skip_or_fail, wait_until

from sumo_mobility import cli
from sumo_mobility.scenario import ScenarioError
from sumo_mobility.simulation import lockfile
from sumo_mobility.studies import batch, prioritize
from sumo_mobility.studies import prioritize_study as study

SC = REPO / "scenarios"
BIN = Path(sys.executable).parent
CLI = str(BIN / "sumo-mobility")


def write_sweep(path: Path, body: str, base: Path = SC / "paper_track.toml") -> Path:
    path.write_text(f'name = "{path.stem}"\nbase = "{base.as_posix()}"\n' + body)
    return path


def _dead_pid() -> int:
    """The pid of a process that has ended (and been reaped)."""
    p = subprocess.Popen(["true"])
    p.wait()
    return p.pid


def _write_lock(folder: Path, **holder) -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    lock = folder / ".lock"
    lock.write_text(json.dumps({"pid": os.getpid(), "host": socket.gethostname(),
                                "started": "2021-03-04T05:06:07+00:00", **holder}))
    return lock


@pytest.fixture(scope="module")
def one_run(tmp_path_factory):
    """One run of the 1000 m track: a second or two."""
    return write_sweep(tmp_path_factory.mktemp("one") / "one.toml",
                       '[grid]\n"pedal.force_N" = [150.0]\n')


# -- the lock -----------------------------------------------------------------------------------

@pytest.mark.sumo
def test_a_second_batch_into_a_busy_folder_is_refused_and_the_first_completes(tmp_path):
    sw = write_sweep(tmp_path / "busy.toml", '[set]\n"sumo.end_s" = 900.0\n'
                     '[grid]\n"sumo.seed" = [1, 2, 3]\n', base=SC / "urban_corridor.toml")
    out = tmp_path / "out"
    cmd = [CLI, "batch", str(sw), "--out", str(out), "--jobs", "1", "--no-progress"]
    first = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        # the lock held and a run in progress in .work/ (which a second batch used to clear)
        wait_until(lambda: (out / ".lock").is_file() and (out / ".work").is_dir()
                   and any((out / ".work").iterdir()), 300, "a run is in progress", first)
        holder = json.loads((out / ".lock").read_text())
        assert holder["pid"] == first.pid and holder["host"] == socket.gethostname()
        assert holder["started"]

        second = subprocess.run([*cmd, "--resume"], capture_output=True, text=True,
                                timeout=120)
        assert second.returncode == 2, second.stderr
        msg = second.stderr.strip()
        assert "Traceback" not in msg and len(msg.splitlines()) == 1, msg
        assert f"pid {first.pid} on host {socket.gethostname()}" in msg
        assert holder["started"] in msg and str(out / ".lock") in msg and "Wait" in msg
        with pytest.raises(batch.BatchError, match=rf"another batch .*pid {first.pid} "):
            batch.run_batch(sw, out, jobs=1)
        assert first.poll() is None, "the first batch ended before the second was refused"
    finally:
        stdout, stderr = first.communicate(timeout=300)
    assert first.returncode == 0, stderr
    m = pd.read_csv(out / "manifest.csv")
    assert len(m) == 3 and set(m["status"]) == {"ok"} and m["error"].isna().all()
    assert not list((out / "failed").iterdir())
    assert len(pd.read_csv(out / "results.csv")) == 6  # 3 runs x 2 corridors
    assert not (out / ".lock").exists() and not (out / ".work").exists()


@pytest.mark.sumo
def test_a_stale_lock_of_a_dead_process_is_taken_over(one_run, tmp_path, caplog):
    out = tmp_path / "out"
    lock = _write_lock(out, pid=_dead_pid())
    (out / ".work" / "left-by-the-dead-one").mkdir(parents=True)
    r = batch.run_batch(one_run, out, jobs=1)
    assert r.complete and r.ran == 1
    assert not lock.exists() and not (out / ".work").exists()
    assert "took over a stale lock" in caplog.text and "is gone" in caplog.text


@pytest.mark.sumo
def test_an_unreadable_lock_is_refused_while_young_and_taken_over_when_old(one_run, tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    lock = out / ".lock"
    lock.write_text("")  # a batch that died between creating its lock and writing it
    with pytest.raises(batch.BatchError, match=r"isn't readable as a lock .*try again in a "
                                               r"minute"):
        batch.run_batch(one_run, out, jobs=1)
    assert lock.read_text() == "" and not (out / "runs").exists()
    old = time.time() - 2 * lockfile.GARBAGE_LOCK_STALE_S
    os.utime(lock, (old, old))
    assert batch.run_batch(one_run, out, jobs=1).complete
    assert not lock.exists()


def test_a_lock_of_another_host_is_never_taken_over(one_run, tmp_path):
    out = tmp_path / "out"
    lock = _write_lock(out, pid=_dead_pid(), host="elsewhere.example")
    before = lock.read_text()
    with pytest.raises(batch.BatchError) as e:
        batch.run_batch(one_run, out, jobs=1, resume=True)
    msg = str(e.value)
    assert "on host elsewhere.example" in msg and "2021-03-04T05:06:07+00:00" in msg
    assert "never taken over" in msg and str(lock) in msg
    assert lock.read_text() == before and not (out / "runs").exists()


@pytest.mark.sumo
def test_the_lock_is_let_go_of_when_a_batch_fails(one_run, tmp_path):
    out = tmp_path / "out"
    assert batch.run_batch(one_run, out, jobs=1).complete
    with pytest.raises(batch.BatchError, match="already holds a batch's results"):
        batch.run_batch(one_run, out, jobs=1)  # refused after the lock was taken
    assert not (out / ".lock").exists()
    with pytest.raises(batch.BatchError, match="127.0.0.1:9"):  # raised while running
        batch.run_batch(one_run, out, resume=True, scheduler="tcp://127.0.0.1:9",
                        connect_timeout_s=2)
    assert not (out / ".lock").exists()


def test_a_study_folder_is_locked(tmp_path):
    out = tmp_path / "study"
    _write_lock(out, pid=os.getppid())  # alive: pytest's parent
    with pytest.raises(batch.BatchError, match=rf"another study .*pid {os.getppid()} "):
        study.run_study(SC / "prioritize_urban_corridor.toml", out, jobs=1)
    assert sorted(p.name for p in out.iterdir()) == [".lock"]


# -- checked before anything runs -----------------------------------------------------------

def test_jobs_below_one_is_refused_before_anything_runs(one_run, tmp_path, capsys):
    out = tmp_path / "out"
    with pytest.raises(batch.BatchError, match=r"^jobs must be >= 1, got 0"):
        batch.run_batch(one_run, out, jobs=0)
    try:  # refused by the command line's parser, or else by run_batch
        rc = cli.main(["batch", str(one_run), "--out", str(out), "--jobs", "0", "--no-progress"])
    except SystemExit as stop:
        rc = stop.code
    err = capsys.readouterr().err
    assert rc == 2 and "--jobs" in err and ">= 1" in err and "Traceback" not in err
    with pytest.raises(batch.BatchError, match=r"^jobs must be >= 1, got -2"):
        study.run_study(SC / "prioritize_urban_corridor.toml", tmp_path / "study", jobs=-2)
    assert not out.exists() and not (tmp_path / "study").exists()


@pytest.fixture
def read_only(tmp_path):
    """A folder, and how to run a command where it is a read-only bind mount of itself
    (chmod would not stop root): ``unshare -m``."""
    d = tmp_path / "ro"
    d.mkdir()
    mount = 'mount --bind "$1" "$1" && mount -o remount,ro,bind "$1" "$1"'
    if shutil.which("unshare") is None:
        skip_or_fail("no unshare(1): can't make a read-only folder")
    probe = subprocess.run(["unshare", "-m", "sh", "-c", f'{mount} && ! touch "$1/x"', "sh",
                            str(d)], capture_output=True, text=True, timeout=60)
    if probe.returncode != 0:
        skip_or_fail(f"can't bind-mount a folder read-only in a mount namespace (root "
                     f"needed): {probe.stderr.strip()}")

    def run(*args: str) -> subprocess.CompletedProcess:
        return subprocess.run(["unshare", "-m", "sh", "-c", f'{mount} && shift && exec "$@"',
                               "sh", str(d), *args], capture_output=True, text=True,
                              timeout=120)
    return d, run


@pytest.mark.parametrize("where", ["itself", "inside"])
def test_a_read_only_batch_folder_is_a_clear_error_before_any_run(one_run, read_only, where):
    d, run = read_only
    out = d if where == "itself" else d / "out"
    p = run(CLI, "batch", str(one_run), "--out", str(out), "--no-progress")
    msg = p.stderr.strip()
    assert p.returncode != 0 and "Traceback" not in msg and len(msg.splitlines()) == 1, msg
    assert f"{out}: can't" in msg and "Read-only file system" in msg
    assert "give --out a folder you can write to" in msg and "Nothing has run" in msg
    assert not list(d.iterdir())


# -- a study's money ----------------------------------------------------------------------------

def _study(tmp_path: Path, key: str, value: str) -> Path:
    """The shipped study with ``key = value`` (the line of that key replaced)."""
    text = (SC / "prioritize_urban_corridor.toml").read_text()
    text = text.replace('base = "urban_corridor.toml"',
                        f'base = "{(SC / "urban_corridor.toml").as_posix()}"')
    text, n = re.subn(rf"(?m)^{key} = [^#\n]*", f"{key} = {value} ", text)
    assert n == 1, key
    path = tmp_path / "study.toml"
    path.write_text(text)
    return path


@pytest.mark.parametrize("key, value, where, said", [
    ("budget", "0", "budget", r"must be > 0, got 0: budget 0 runs every simulation and "
                              r"funds nothing; give a budget > 0"),
    ("budget", "-1.0", "budget", r"must be > 0, got -1.0"),
    ("per_year", "0", "period.per_year", r"must be > 0, got 0: how many such periods a year"),
    ("hours", "0.0", "period.hours", r"must be > 0, got 0.0"),
    ("discount_rate", "1e6", "money.discount_rate",
     r"must be <= 0.5, got 1000000.0: a yearly rate .*means nothing"),
    ("discount_rate", "-0.5", "money.discount_rate", r"must be > -0.5, got -0.5"),
])
def test_a_study_with_meaningless_money_is_refused_before_any_simulation(
        tmp_path, key, value, where, said):
    path = _study(tmp_path, key, value)
    with pytest.raises(ScenarioError, match=rf"^{re.escape(str(path))}: {re.escape(where)}: "
                                            rf"{said}"):
        study.run_study(path, tmp_path / "out", jobs=1)
    assert not (tmp_path / "out").exists()  # nothing ran


def test_sane_money_is_accepted_and_the_cli_names_the_key(tmp_path, capsys):
    st = prioritize.load(_study(tmp_path, "discount_rate", "-0.02"))
    assert st.money.discount_rate == -0.02 and st.budget == 450000.0
    assert st.periods_per_year == 500
    path = _study(tmp_path, "budget", "0")
    assert cli.main(["prioritize", str(path), "--out", str(tmp_path / "out"),
                     "--no-progress"]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and f"{path}: budget: must be > 0, got 0" in err
    assert not (tmp_path / "out").exists()
