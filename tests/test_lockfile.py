"""The one lock of batches, studies and single runs: held, stale, another host's, garbage,
and take-overs racing in many processes at once."""

import json
import multiprocessing
import os
import socket
import subprocess
import sys
import time

import pytest
from conftest import REPO, wait_until

from sumo_mobility import cli
from sumo_mobility.simulation import lockfile

pytestmark = pytest.mark.faults


def _lock(tmp_path, what="run"):
    return lockfile.LockFile(tmp_path / ".out.lock", what=what, place=tmp_path / "out",
                             fix="give another --out")


def _dead_pid() -> int:
    p = subprocess.Popen([sys.executable, "-c", "pass"])
    p.wait()
    return p.pid  # gone, and not reused within the test (pids count up)


def test_a_held_lock_refuses_a_second_writer_naming_the_holder(tmp_path):
    holder = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(600)"])
    try:
        (tmp_path / ".out.lock").write_text(json.dumps(
            {"pid": holder.pid, "host": socket.gethostname(), "started": "2026-01-01T10:00"}))
        with pytest.raises(lockfile.LockError) as e:
            _lock(tmp_path).acquire()
        msg = str(e.value)
        assert f"pid {holder.pid}" in msg and socket.gethostname() in msg
        assert "2026-01-01T10:00" in msg and "another run" in msg and "--out" in msg
    finally:
        holder.kill()
        holder.wait()


def test_the_lock_is_ours_while_held_and_gone_after(tmp_path):
    with _lock(tmp_path):
        h = json.loads((tmp_path / ".out.lock").read_text())
        assert h["pid"] == os.getpid() and h["host"] == socket.gethostname()
    assert not (tmp_path / ".out.lock").exists()


@pytest.mark.parametrize("content,age_s,taken", [
    ("{pid}", 0, True),  # its process is gone
    ("garbage", 0, False),  # perhaps being written this instant
    ("garbage", 2 * lockfile.GARBAGE_LOCK_STALE_S, True),
    ('{{"pid": 1, "host": "another-host", "started": "x"}}', 0, False),
], ids=["dead pid", "young garbage", "old garbage", "another host"])
def test_stale_locks_are_taken_over_and_only_those(content, age_s, taken, tmp_path):
    path = tmp_path / ".out.lock"
    dead = json.dumps({"pid": _dead_pid(), "host": socket.gethostname(), "started": "x"})
    path.write_text(dead if content == "{pid}" else content.format())
    os.utime(path, (time.time() - age_s,) * 2)
    lock = _lock(tmp_path)
    if taken:
        lock.acquire()
        assert json.loads(path.read_text())["pid"] == os.getpid()
        lock.release()
    else:
        with pytest.raises(lockfile.LockError):
            lock.acquire()
        assert path.exists()


def _contend(folder: str, start, tried, wins) -> None:
    start.wait(timeout=300)
    lock = lockfile.LockFile(os.path.join(folder, ".out.lock"), what="run", place=folder,
                             fix="give another --out")
    try:
        lock.acquire()
    except lockfile.LockError:
        tried.wait(timeout=300)
        return
    wins.put(os.getpid())
    tried.wait(timeout=300)  # hold it until every other process has tried


def test_of_many_processes_taking_over_one_stale_lock_exactly_one_wins(tmp_path):
    (tmp_path / ".out.lock").write_text(json.dumps(
        {"pid": _dead_pid(), "host": socket.gethostname(), "started": "x"}))
    ctx = multiprocessing.get_context("fork")
    start, tried, wins = ctx.Barrier(8), ctx.Barrier(8), ctx.Queue()
    procs = [ctx.Process(target=_contend, args=(str(tmp_path), start, tried, wins))
             for _ in range(8)]
    for p in procs:
        p.start()
    for p in procs:
        p.join(timeout=300)
        assert p.exitcode == 0
    winners = []
    while not wins.empty():
        winners.append(wins.get())
    assert len(winners) == 1


@pytest.mark.sumo
def test_two_runs_into_one_out_the_second_is_refused(tmp_path, capsys):
    scen = tmp_path / "long.toml"
    scen.write_text(
        f'name = "long"\n[sumo]\nnet = "{REPO / "networks/urban_corridor/urban_corridor.net.xml"}"'
        f'\nroutes = ["{REPO / "scenarios/urban_corridor.rou.xml"}"]\nend_s = 4200\nseed = 3\n'
        '[rerun]\nmode = "off"\n'
        '[[corridors]]\nname = "east"\nedges = ["E0", "E1", "E2", "E3", "E4", "E5"]\n')
    out = tmp_path / "out"
    first = subprocess.Popen([sys.executable, "-m", "sumo_mobility.cli", "run", str(scen),
                              "--out", str(out), "--no-progress"], stderr=subprocess.PIPE)
    try:
        wait_until(lambda: any(tmp_path.glob(".out.partial-*")), 300, "the first run under way",
                   first)
        capsys.readouterr()
        rc = cli.main(["run", str(scen), "--out", str(out), "--no-progress"])
        err = capsys.readouterr().err
        assert rc == 2 and f"pid {first.pid}" in err and "another run" in err, err
        assert "Traceback" not in err
    finally:
        first.kill()
        first.wait()


def test_a_lock_naming_this_pid_that_this_process_does_not_hold_is_stale(tmp_path, caplog):
    """A restarted container reuses pids: the lock its earlier life left names us."""
    (tmp_path / ".out.lock").write_text(json.dumps(
        {"pid": os.getpid(), "host": socket.gethostname(), "started": "x"}))
    first = _lock(tmp_path)
    first.acquire()
    assert "names this process" in caplog.text
    with pytest.raises(lockfile.LockError, match="another run"):  # now held, by us
        _lock(tmp_path).acquire()
    first.release()
    assert not (tmp_path / ".out.lock").exists()
