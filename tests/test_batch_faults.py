"""A batch stopped at a named phase (Ctrl-C, kill -9), a run that stops showing signs of
life, and a disk that fills up half-way: each ends with one message and no traceback, leaves
only complete runs, and a resume then completes the batch with the results a batch never
stopped gives.  Real processes, real SUMO."""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest
from conftest import REPO, require_unshare_root, runs_of, wait_until

from sumo_mobility import cli
from sumo_mobility.studies import batch

pytestmark = pytest.mark.faults


#: what a run produced (timing and provenance columns aside)
RESULT_COLUMNS = ["run_id", "corridor", "count", "mean_s", "p85_s", "departed", "arrived",
                  "teleports"]


def _sweep(d: Path, runs: int = 3) -> Path:
    seeds = ", ".join(str(i + 1) for i in range(runs))
    path = d / "three.toml"
    path.write_text(f'name = "three"\nbase = "{(REPO / "scenarios/urban_corridor.toml")}"\n'
                    f'[set]\n"sumo.end_s" = 600.0\n[grid]\n"sumo.seed" = [{seeds}]\n')
    return path


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    """The batch never stopped: what every stopped-and-resumed one must end with."""
    d = tmp_path_factory.mktemp("ref")
    r = batch.run_batch(_sweep(d), d / "out", jobs=1)
    assert r.complete
    return r.results[RESULT_COLUMNS].sort_values(["run_id", "corridor"]).reset_index(drop=True)


PHASES = {  # what shows that the batch is in the phase
    "start-up": lambda out: (out / ".lock").is_file(),
    "mid-run": lambda out: any(out.glob(".work/*/heartbeat")),
    "after a run was written": lambda out: any(out.glob("runs/*/result.json")),
}


@pytest.mark.sumo
@pytest.mark.parametrize("how", ["SIGINT", "SIGKILL"])
@pytest.mark.parametrize("phase", list(PHASES))
def test_a_batch_stopped_at_a_phase_resumes_to_the_results_of_one_never_stopped(
        phase, how, reference, tmp_path, capsys):
    sw, out = _sweep(tmp_path), tmp_path / "out"
    proc = subprocess.Popen([sys.executable, "-m", "sumo_mobility.cli", "batch", str(sw),
                             "--out", str(out), "--jobs", "1", "--no-progress"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    wait_until(lambda: PHASES[phase](out), 300, phase, proc)
    complete_before = {p.parent.name for p in out.glob("runs/*/result.json")}
    proc.send_signal(getattr(signal, how))
    rc = proc.wait(timeout=120)
    err = proc.stderr.read()
    if how == "SIGINT":
        assert rc == 130, err
        assert "interrupted (Ctrl-C)" in err and "Traceback" not in err
        assert len(err.strip().splitlines()) == 1, err
        assert not (out / ".lock").exists() and not (out / ".work").exists()
    else:
        assert rc == -signal.SIGKILL
    # a killed batch's run dies with it (PDEATHSIG)
    wait_until(lambda: not runs_of(out, proc.pid), 120, "the batch's runs ending with it")
    complete = {p.parent.name for p in out.glob("runs/*/result.json")}
    assert complete_before <= complete and len(complete) < 3
    kept = {rid: (out / "runs" / rid / "result.json").read_text() for rid in complete}

    capsys.readouterr()
    assert cli.main(["batch", str(sw), "--out", str(out), "--resume", "--no-progress"]) == 0
    m = pd.read_csv(out / "manifest.csv")
    assert len(m) == 3 and set(m["status"]) == {"ok"}
    for rid, text in kept.items():  # complete runs are not run again
        assert (out / "runs" / rid / "result.json").read_text() == text
    got = pd.read_csv(out / "results.csv")[RESULT_COLUMNS]
    pd.testing.assert_frame_equal(got.sort_values(["run_id", "corridor"]).reset_index(drop=True),
                                  reference, check_dtype=False)


@pytest.mark.sumo
def test_a_run_that_stops_showing_signs_of_life_is_killed_and_recorded(tmp_path):
    """A frozen run process (SIGSTOP: as a SUMO stuck in one call, it stops beating)."""
    sw = _sweep(tmp_path, runs=2)
    sw.write_text(sw.read_text() + "[batch]\nstall_s = 5\n")
    out = tmp_path / "out"
    proc = subprocess.Popen([sys.executable, "-m", "sumo_mobility.cli", "batch", str(sw),
                             "--out", str(out), "--jobs", "1", "--no-progress"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    wait_until(lambda: runs_of(out) and any(out.glob(".work/*/heartbeat")), 300, "a run",
               proc)
    frozen = runs_of(out)[0]
    os.kill(frozen, signal.SIGSTOP)
    rc = proc.wait(timeout=180)
    err = proc.stderr.read()
    assert rc == 1 and "Traceback" not in err, err
    m = pd.read_csv(out / "manifest.csv")
    failed = m[m["status"] == "failed"]
    assert len(failed) == 1 and (m["status"] == "ok").sum() == 1
    assert "no sign of life for 5 s" in failed["error"].iloc[0]
    assert "batch.stall_s" in failed["error"].iloc[0]
    with pytest.raises(ProcessLookupError):
        os.kill(frozen, 0)  # killed, not left stopped


@pytest.mark.sumo
def test_a_disk_that_fills_up_during_a_batch_keeps_its_complete_runs_and_resumes(
        reference, tmp_path):
    require_unshare_root("a small tmpfs disk to fill")
    sw, disk = _sweep(tmp_path), tmp_path / "disk"
    disk.mkdir()
    py, out = sys.executable, disk / "out"
    cmd = f"{py} -m sumo_mobility.cli batch {sw} --out {out} --jobs 1 --no-progress"
    # the batch starts on a 64 MiB disk; once its first run is in place the disk is filled
    script = f"""
mount -t tmpfs -o size=64m tmpfs {disk} || exit 99
export SUMO_MOBILITY_MIN_FREE_BYTES=1000000
{cmd} 2> {tmp_path}/first.err &
pid=$!
until ls {out}/runs/*/result.json >/dev/null 2>&1; do
  kill -0 $pid 2>/dev/null || break; sleep 0.05
done
head -c 100m /dev/zero > {disk}/filler 2>/dev/null
wait $pid; echo "first=$?"
ls {out}/runs > {tmp_path}/runs_after_full.txt
rm -f {disk}/filler
{cmd} --resume 2> {tmp_path}/resume.err; echo "resume=$?"
cp {out}/results.csv {out}/manifest.csv {tmp_path}/
"""
    run = subprocess.run(["unshare", "-m", "sh", "-c", script], capture_output=True, text=True,
                         timeout=600)
    assert "first=" in run.stdout, (run.stdout, run.stderr)
    first_err = (tmp_path / "first.err").read_text()
    assert "first=0" not in run.stdout and "Traceback" not in first_err, first_err
    assert "No space left" in first_err and "--resume" in first_err, first_err
    assert len(first_err.strip().splitlines()) <= 2, first_err  # the error, or a failed run
    assert (tmp_path / "runs_after_full.txt").read_text().split()  # a complete run kept
    assert "resume=0" in run.stdout, (tmp_path / "resume.err").read_text()
    m = pd.read_csv(tmp_path / "manifest.csv")
    assert len(m) == 3 and set(m["status"]) == {"ok"}
    got = pd.read_csv(tmp_path / "results.csv")[RESULT_COLUMNS]
    pd.testing.assert_frame_equal(got.sort_values(["run_id", "corridor"]).reset_index(drop=True),
                                  reference, check_dtype=False)


@pytest.mark.parametrize("key,value", [("stall_s", "0"), ("stall_s", "-3"), ("stall_s", '"x"'),
                                       ("timeout_s", "true"), ("stall_s", "inf"),
                                       ("stall_s", "1")])
def test_a_bad_batch_bound_is_refused_by_name(key, value, tmp_path, capsys):
    sw = _sweep(tmp_path, runs=1)
    sw.write_text(sw.read_text() + f"[batch]\n{key} = {value}\n")
    capsys.readouterr()
    rc = cli.main(["batch", str(sw), "--out", str(tmp_path / "out"), "--no-progress"])
    err = capsys.readouterr().err
    assert rc == 2 and "three.toml" in err and f"batch.{key}" in err, err
    assert "Traceback" not in err and not (tmp_path / "out").exists()


def _dask(*args: str) -> subprocess.Popen:
    import shutil
    dask = shutil.which("dask", path=str(Path(sys.executable).parent)) or shutil.which("dask")
    return subprocess.Popen([dask, *args, "--no-dashboard"], stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL, start_new_session=True)


@pytest.fixture
def scheduler():
    """A real `dask scheduler`, with no worker yet."""
    import socket
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    sched = _dask("scheduler", "--host", "127.0.0.1", "--port", str(port))

    def listening() -> bool:
        with socket.socket() as s:
            return s.connect_ex(("127.0.0.1", port)) == 0
    # up before a test gives run_batch its short connect_timeout_s (what it tests)
    wait_until(listening, 300, f"the dask scheduler listening on 127.0.0.1:{port}", sched)
    yield f"tcp://127.0.0.1:{port}"
    sched.kill()
    sched.wait(timeout=60)


@pytest.mark.dask
def test_a_cluster_no_worker_joins_is_one_message(scheduler, tmp_path):
    with pytest.raises(batch.BatchError, match="no worker joined within 5 s") as e:
        batch.run_batch(_sweep(tmp_path, runs=1), tmp_path / "out", scheduler=scheduler,
                        connect_timeout_s=5)
    assert f"dask worker {scheduler}" in str(e.value)
    assert not (tmp_path / "out" / ".lock").exists()


@pytest.mark.sumo
@pytest.mark.dask
def test_a_dask_worker_killed_mid_run_is_a_recorded_failure_and_resume_completes(
        scheduler, reference, tmp_path):
    """Its run and the input files it held are lost: the batch records the run as failed
    (it doesn't wait for it), and a resume with a new worker completes the batch."""
    import threading
    worker = _dask("worker", scheduler, "--nthreads", "1", "--no-nanny", "--host", "127.0.0.1")
    killed = threading.Event()

    def kill_when_running():
        deadline = time.monotonic() + 300  # a generous bound: it ends when a run starts
        while time.monotonic() < deadline and worker.poll() is None:
            if any("sumo_mobility.studies.worker" in _cmdline(p) for p in _children(worker.pid)):
                worker.kill()
                killed.set()
                return
            time.sleep(0.02)
    threading.Thread(target=kill_when_running, daemon=True).start()
    sw, out = _sweep(tmp_path), tmp_path / "out"
    again = None
    try:
        r = batch.run_batch(sw, out, scheduler=scheduler, connect_timeout_s=300)
        assert killed.is_set() and not r.complete
        errors = r.manifest.loc[r.manifest["status"] == "failed", "error"]
        assert len(errors) >= 1 and all("--resume" in e for e in errors)
        assert not (out / ".lock").exists()
        again = _dask("worker", scheduler, "--nthreads", "1", "--host", "127.0.0.1")
        r = batch.run_batch(sw, out, scheduler=scheduler, resume=True, connect_timeout_s=300)
        assert r.complete
        got = r.results[RESULT_COLUMNS].sort_values(["run_id", "corridor"])
        pd.testing.assert_frame_equal(got.reset_index(drop=True), reference, check_dtype=False)
    finally:
        for w in (worker, again):
            if w is not None:
                w.kill()
                w.wait(timeout=60)


def _children(pid: int) -> list[int]:
    """Children of any of the process's threads (``task/*/children`` lists one thread's)."""
    found = []
    for task in Path(f"/proc/{pid}/task").glob("*"):
        try:
            found += [int(c) for c in (task / "children").read_text().split()]
        except OSError:
            pass
    return found


def _cmdline(pid: int) -> str:
    try:
        return Path(f"/proc/{pid}/cmdline").read_bytes().replace(b"\0", b" ").decode()
    except OSError:
        return ""


@pytest.mark.sumo
def test_a_run_whose_batch_is_gone_stops_at_once_and_a_batch_as_pid_1_is_no_orphan(tmp_path):
    """The worker is told its batch's pid: another parent means the batch died (even where
    PR_SET_PDEATHSIG doesn't exist), while a batch that is pid 1 itself is fine."""
    spec = {"run_id": "x", "index": 0, "variant": "", "settings": [], "error": None,
            "base": str(REPO / "scenarios" / "paper_track.toml"), "overrides": []}
    (tmp_path / "spec.json").write_text(json.dumps(spec))
    gone = subprocess.run([sys.executable, "-m", "sumo_mobility.studies.worker",
                           str(tmp_path / "spec.json"), str(tmp_path), "0", str(_dead_pid())],
                          capture_output=True, text=True, timeout=120)
    assert gone.returncode == 1 and not (tmp_path / "result.json").exists()
    ours = subprocess.run([sys.executable, "-m", "sumo_mobility.studies.worker",
                           str(tmp_path / "spec.json"), str(tmp_path), "0", str(os.getpid())],
                          capture_output=True, text=True, timeout=300)
    assert ours.returncode == 0, ours.stderr
    assert json.loads((tmp_path / "result.json").read_text())["status"] == "ok"


def _dead_pid() -> int:
    p = subprocess.Popen([sys.executable, "-c", "pass"])
    p.wait()
    return p.pid
