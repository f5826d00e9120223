"""The fork server of a local batch: forked runs give the results fresh processes give, a
run that crashes kills only itself, libsumo is never started in the server, and a server
that can't start or dies mid-batch leaves the batch to start its runs as processes."""

import os
import signal
import textwrap
from pathlib import Path

import pandas as pd
import pytest
from conftest import REPO

from sumo_mobility.studies import batch, forkserver

SC = REPO / "scenarios"

pytestmark = pytest.mark.sumo


def _sweep(path: Path, body: str, base: Path = SC / "paper_track.toml") -> Path:
    path.write_text(f'name = "{path.stem}"\nbase = "{base.as_posix()}"\n' + body)
    return path


def test_the_server_imports_libsumo_without_starting_it_and_ends_with_its_batch():
    s = forkserver.ForkServer(env=batch._one_thread_env())
    try:
        assert s.libsumo_loaded is False
        assert s.proc.poll() is None and s.alive
        assert os.getpgid(s.proc.pid) != os.getpgid(0)  # a terminal's Ctrl-C: the batch's
    finally:
        s.close()
    assert s.proc.returncode == 0


def test_forked_runs_give_the_results_of_fresh_processes(tmp_path):
    """The same sweep through the fork server and through a fresh Python per run (the path
    before it, and Dask's): the same table, the same travel times byte for byte, in both
    the paper's readings and the physical mode (Rerun recording in the child)."""
    paper = _sweep(tmp_path / "paper.toml", '[grid]\n"vehicle.preset" = ["paper", "settling47"]'
                   '\n"iri.override.t01_run" = [2.0, 3.5]\n"sumo.seed" = [1, 2]\n')
    corridor = _sweep(tmp_path / "corridor.toml", '[set]\n"sumo.end_s" = 240.0\n'
                      '[grid]\n"sumo.seed" = [1, 2]\n', base=SC / "urban_corridor.toml")
    for sw in (paper, corridor):
        forked = batch.run_batch(sw, tmp_path / f"{sw.stem}_fork", jobs=2)
        fresh = batch.run_batch(sw, tmp_path / f"{sw.stem}_spawn", jobs=2, fork_server=False)
        assert forked.complete and fresh.complete
        assert forked.fork_server_s is not None and fresh.fork_server_s is None
        pd.testing.assert_frame_equal(forked.results, fresh.results)
        for rid in forked.manifest["run_id"]:
            for name in ("travel_times.csv", "corridor_summary.csv"):
                a = forked.out_dir / "runs" / rid / name
                b = fresh.out_dir / "runs" / rid / name
                assert a.read_bytes() == b.read_bytes(), (rid, name)
        assert (forked.manifest["startup_s"] > 0).all()


CRASHER = """\
import os, signal
if os.environ.get("CRASH_SEED"):
    from sumo_mobility.simulation import session

    _start = session.Session.start

    def start(self):
        _start(self)  # libsumo is running: the crash takes a live simulation down
        if self.s.seed == int(os.environ["CRASH_SEED"]):
            how = os.environ["CRASH_HOW"]
            if how == "exit":
                os._exit(3)
            os.kill(os.getpid(), getattr(signal, how))

    session.Session.start = start
"""


@pytest.mark.parametrize("fork", [True, False], ids=["fork server", "fresh process"])
@pytest.mark.parametrize("how, said", [("exit", "process exited with status 3"),
                                       ("SIGSEGV", "process died of signal SIGSEGV"),
                                       ("SIGABRT", "process died of signal SIGABRT")])
def test_a_run_that_crashes_kills_only_its_run(how, said, fork, tmp_path, monkeypatch):
    (tmp_path / "hook").mkdir()
    (tmp_path / "hook" / "sitecustomize.py").write_text(textwrap.dedent(CRASHER))
    monkeypatch.setenv("PYTHONPATH", os.pathsep.join(
        [str(tmp_path / "hook"), *filter(None, [os.environ.get("PYTHONPATH")])]))
    monkeypatch.setenv("CRASH_SEED", "2")
    monkeypatch.setenv("CRASH_HOW", how)
    sw = _sweep(tmp_path / "three.toml", '[grid]\n"sumo.seed" = [1, 2, 3]\n')
    r = batch.run_batch(sw, tmp_path / "out", jobs=2, fork_server=fork)
    m = r.manifest.set_index("sumo.seed")
    assert list(m["status"]) == ["ok", "failed", "ok"], m
    assert m.loc[2, "error"].startswith(said), m.loc[2, "error"]
    assert set(r.results["sumo.seed"]) == {1, 3}
    assert not (r.out_dir / ".work").exists()


class _DyingServer(forkserver.ForkServer):
    """A server killed right after it forked its first run."""

    def start(self, argv):
        run = super().start(argv)
        os.kill(self.proc.pid, signal.SIGKILL)
        return run


def test_a_server_that_dies_takes_its_runs_and_the_rest_start_as_processes(
        tmp_path, monkeypatch):
    monkeypatch.setattr(batch, "ForkServer", _DyingServer)
    sw = _sweep(tmp_path / "three.toml", '[grid]\n"sumo.seed" = [1, 2, 3]\n')
    r = batch.run_batch(sw, tmp_path / "out", jobs=1)
    m = r.manifest.set_index("sumo.seed")
    assert m.loc[1, "status"] == "failed" and "SIGKILL" in m.loc[1, "error"]
    assert list(m.loc[[2, 3], "status"]) == ["ok", "ok"]  # started as processes of their own


def test_a_server_that_cant_start_leaves_the_batch_to_fresh_processes(tmp_path, monkeypatch,
                                                                      caplog):
    def refuse(**_):
        raise forkserver.ForkServerError("the fork server did not start: no")

    monkeypatch.setattr(batch, "ForkServer", refuse)
    sw = _sweep(tmp_path / "two.toml", '[grid]\n"sumo.seed" = [1, 2]\n')
    r = batch.run_batch(sw, tmp_path / "out", jobs=2)
    assert r.complete and r.fork_server_s is None
    assert "each run starts a Python process of its own" in caplog.text


@pytest.mark.parametrize("flag, servers", [([], 1), (["--no-fork-server"], 0)],
                         ids=["default", "--no-fork-server"])
def test_the_cli_forks_runs_from_a_server_unless_told_not_to(flag, servers, tmp_path,
                                                            monkeypatch):
    from sumo_mobility import cli

    made = []

    def counted(**kw):
        made.append(kw)
        return forkserver.ForkServer(**kw)

    monkeypatch.setattr(batch, "ForkServer", counted)
    sw = _sweep(tmp_path / "one.toml", '[grid]\n"sumo.seed" = [1]\n')
    out = tmp_path / "out"
    assert cli.main(["batch", str(sw), "--out", str(out), "--jobs", "1", "--no-progress",
                     *flag]) == 0
    assert len(made) == servers
    m = pd.read_csv(out / "manifest.csv")
    assert list(m["status"]) == ["ok"] and (m["startup_s"] > 0).all()


SERVER_HOOK = """\
import os, sys
if "sumo_mobility.studies.forkserver" in open("/proc/self/cmdline").read().split("\\0"):
    print("the server's imports say this", file=sys.stderr, flush=True)
    if os.environ.get("SERVER_FAILS"):
        os._exit(7)
"""


@pytest.fixture
def server_hook(tmp_path, monkeypatch):
    """A sitecustomize that has the fork server (only) write to stderr as it imports."""
    (tmp_path / "hook").mkdir()
    (tmp_path / "hook" / "sitecustomize.py").write_text(SERVER_HOOK)
    monkeypatch.setenv("PYTHONPATH", os.pathsep.join(
        [str(tmp_path / "hook"), *filter(None, [os.environ.get("PYTHONPATH")])]))
    return tmp_path


def test_a_server_started_before_its_folder_is_known_logs_there_all_it_said(server_hook):
    """A batch starts its server before it has loaded the sweep (the server's imports and
    the loading overlap): what the server writes to stderr until the folder is known comes
    down a pipe, and log_to puts it, and what follows, in the folder's file."""
    log = server_hook / "forkserver.txt"
    s = forkserver.ForkServer(env={**batch._one_thread_env(), **os.environ}, wait=False)
    try:
        s.log_to(log)
        s.wait_ready()
        assert s.ready and s.libsumo_loaded is False and s.startup_s > 0
    finally:
        s.close()
    assert s.proc.returncode == 0
    assert "the server's imports say this" in log.read_text()


def test_a_server_that_dies_as_it_imports_is_named_and_the_runs_start_as_processes(
        server_hook, monkeypatch, caplog):
    monkeypatch.setenv("SERVER_FAILS", "1")
    sw = _sweep(server_hook / "two.toml", '[grid]\n"sumo.seed" = [1, 2]\n')
    r = batch.run_batch(sw, server_hook / "out", jobs=2)
    assert r.complete and r.fork_server_s is None
    assert "the fork server did not start: the server's imports say this" in caplog.text
    assert "each run starts a Python process of its own" in caplog.text


def test_a_sweep_that_does_not_load_ends_the_server_it_started(tmp_path, monkeypatch):
    made = []

    def kept(**kw):
        made.append(forkserver.ForkServer(**kw))
        return made[-1]

    monkeypatch.setattr(batch, "ForkServer", kept)
    bad = tmp_path / "bad.toml"
    bad.write_text('name = "bad"\nbase = "no_such_scenario.toml"\n')
    with pytest.raises(Exception, match="no_such_scenario"):
        batch.run_batch(bad, tmp_path / "out", jobs=1)
    assert len(made) == 1 and made[0].proc.returncode is not None
    assert not (tmp_path / "out").exists()
