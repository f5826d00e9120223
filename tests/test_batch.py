"""Batch runs with real processes: local process pools, a real Dask cluster on loopback,
a run whose process dies, a batch killed half-way and resumed."""

import json
import os
import re
import shutil
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from conftest import REPO, runs_of, skip_or_fail, wait_until

from sumo_mobility.model import response
from sumo_mobility.model.presets import get as preset
from sumo_mobility.scenario import Scenario, ScenarioError, closure, sweep
from sumo_mobility.studies import batch

SC = REPO / "scenarios"
BIN = Path(sys.executable).parent


def write_sweep(path: Path, body: str, base: Path = SC / "paper_track.toml") -> Path:
    path.write_text(f'name = "{path.stem}"\nbase = "{base.as_posix()}"\n' + body)
    return path


def time_to_1000m(name: str, iri: float, force: float) -> float:
    """The pure model's exact time over the corridor (1000 m from rest), any reading."""
    return float(response.event_times([preset(name)], [iri], [force], settling=[False])[0])


@pytest.fixture(scope="module")
def small(tmp_path_factory):
    """2 IRI levels x 2 pedal forces on the 1000 m track: 4 runs of a second or two."""
    d = tmp_path_factory.mktemp("sweep")
    return write_sweep(d / "small.toml", '[grid]\n"iri.override.t01_run" = [2.0, 3.5]\n'
                                         '"pedal.force_N" = [100.0, 200.0]\n')


@pytest.fixture(scope="module")
def one_by_one(small, tmp_path_factory):
    return batch.run_batch(small, tmp_path_factory.mktemp("serial"), jobs=1)


def test_plan_has_stable_ids_and_every_combination(small):
    a, b = sweep.load(small), sweep.load(small)
    assert [r.run_id for r in a.runs] == [r.run_id for r in b.runs]
    assert len({r.run_id for r in a.runs}) == 4
    assert {dict(r.settings)["pedal.force_N"] for r in a.runs} == {100.0, 200.0}


def test_run_ids_are_the_same_in_every_process(small):
    """Not hash-seed dependent (a set in the scenario, say): resume in another process
    must recognise the runs."""
    code = f"from sumo_mobility import sweep; print(sweep.load({str(small)!r}).runs[0].run_id)"
    ids = {subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=120, env={**os.environ, "PYTHONHASHSEED": seed},
                          check=True).stdout.strip() for seed in ("1", "2", "3")}
    assert ids == {sweep.load(small).runs[0].run_id}


def test_editing_an_input_file_makes_a_new_run(tmp_path):
    shutil.copy(SC / "paper_track.toml", tmp_path / "base.toml")
    shutil.copy(SC / "paper_track.rou.xml", tmp_path / "paper_track.rou.xml")
    text = (tmp_path / "base.toml").read_text().replace('"../networks', f'"{REPO}/networks')
    (tmp_path / "base.toml").write_text(text)
    sw = write_sweep(tmp_path / "s.toml", "", base=tmp_path / "base.toml")
    before = sweep.load(sw).runs[0].run_id
    rou = tmp_path / "paper_track.rou.xml"
    rou.write_text(rou.read_text().replace('maxSpeed="100"', 'maxSpeed="90"'))
    assert sweep.load(sw).runs[0].run_id != before


@pytest.mark.sumo
def test_one_by_one_matches_the_pure_model(one_by_one):
    """Each run's 1000 m time is the paper reading's exact event time; SUMO at dt = 1 s
    agrees with it to 0.01 s (measured 0.003 s, README)."""
    assert one_by_one.complete and len(one_by_one.results) == 4
    for row in one_by_one.results.to_dict("records"):
        want = time_to_1000m("paper", row["iri.override.t01_run"], row["pedal.force_N"])
        assert abs(row["mean_s"] - want) < 0.01


@pytest.mark.sumo
def test_two_processes_give_the_same_table(small, one_by_one, tmp_path):
    r = batch.run_batch(small, tmp_path, jobs=2)
    pd.testing.assert_frame_equal(r.results, one_by_one.results)
    assert (tmp_path / "results.parquet").is_file() and (tmp_path / "manifest.csv").is_file()
    assert set(r.manifest["status"]) == {"ok"}


@pytest.mark.sumo
def test_same_seed_same_travel_times_other_seed_other_times(tmp_path):
    sw = write_sweep(tmp_path / "seeds.toml", '[set]\n"sumo.end_s" = 500.0\n'
                     '[grid]\n"sumo.seed" = [1, 2]\n', base=SC / "urban_corridor.toml")
    a = batch.run_batch(sw, tmp_path / "a", jobs=2)
    b = batch.run_batch(sw, tmp_path / "b", jobs=2)
    ids = list(a.manifest["run_id"])
    tt = {(k, rid): (tmp_path / k / "runs" / rid / "travel_times.csv").read_text()
          for k in ("a", "b") for rid in ids}
    assert all(tt["a", rid] == tt["b", rid] for rid in ids)
    assert tt["a", ids[0]] != tt["a", ids[1]]
    pd.testing.assert_frame_equal(a.results, b.results)


# -- a real Dask cluster --------------------------------------------------------------------

def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _stop(procs) -> None:
    """SIGTERM to each process group, then SIGKILL to what hasn't gone within 30 s."""
    for p in procs:
        try:
            os.killpg(p.pid, signal.SIGTERM)
        except ProcessLookupError:
            pass
    for p in procs:
        try:
            p.wait(timeout=30)
        except subprocess.TimeoutExpired:
            os.killpg(p.pid, signal.SIGKILL)
            p.wait(timeout=30)


@pytest.fixture(scope="module")
def dask_cluster():
    """`dask scheduler` and two `dask worker --nthreads 1`, as users start them."""
    port = _free_port()
    address = f"tcp://127.0.0.1:{port}"
    dask = shutil.which("dask", path=str(BIN)) or shutil.which("dask")
    procs = [subprocess.Popen([dask, "scheduler", "--host", "127.0.0.1", "--port", str(port),
                               "--no-dashboard"], stdout=subprocess.DEVNULL,
                              stderr=subprocess.DEVNULL, start_new_session=True)]
    for _ in range(2):
        procs.append(subprocess.Popen([dask, "worker", address, "--nthreads", "1",
                                       "--nworkers", "1", "--no-dashboard", "--host",
                                       "127.0.0.1"], stdout=subprocess.DEVNULL,
                                      stderr=subprocess.DEVNULL, start_new_session=True))
    from distributed import Client
    try:
        with Client(address, timeout="300s") as c:
            c.wait_for_workers(2, timeout=300)
            pids = set(c.run(os.getpid).values())
        yield address, pids
    finally:
        _stop(procs)


@pytest.mark.sumo
@pytest.mark.dask
def test_a_dask_cluster_gives_the_same_table(small, one_by_one, dask_cluster, tmp_path):
    address, worker_pids = dask_cluster
    r = batch.run_batch(small, tmp_path, scheduler=address)
    pd.testing.assert_frame_equal(r.results, one_by_one.results)
    # the runs' processes were children of the cluster's workers, not of this process
    pids = {json.loads((tmp_path / "runs" / rid / "result.json").read_text())["pid"]
            for rid in r.manifest["run_id"]}
    assert len(pids) == 4 and os.getpid() not in pids and not pids & worker_pids


# -- a Dask cluster that doesn't share our paths ---------------------------------------------

def _in_namespace(hidden: Path, command: str, *args: str) -> list[str]:
    """``unshare -m sh -c 'mount -t tmpfs tmpfs HIDDEN && COMMAND'``: COMMAND where
    ``hidden`` is an empty tmpfs (``$1`` is ``hidden``, then ``args``)."""
    return ["unshare", "-m", "sh", "-c", f'mount -t tmpfs tmpfs "$1" && {command}', "sh",
            str(hidden), *args]


@pytest.fixture(scope="module")
def hidden_sweep(tmp_path_factory):
    """A folder with a 3-run sweep (seeds) over the urban corridor for 300 s, its scenario,
    routes and its own copy of the network, all by relative paths."""
    d = tmp_path_factory.mktemp("hidden")
    (d / "networks").mkdir()
    (d / "scenarios").mkdir()
    shutil.copy(REPO / "networks/urban_corridor/urban_corridor.net.xml", d / "networks")
    shutil.copy(SC / "urban_corridor.rou.xml", d / "scenarios")
    text = (SC / "urban_corridor.toml").read_text()
    net = '"../networks/urban_corridor/urban_corridor.net.xml"'
    assert net in text and re.search(r"(?m)^end_s = .*$", text)
    text = text.replace(net, '"../networks/urban_corridor.net.xml"')
    text = re.sub(r"(?m)^end_s = .*$", "end_s = 300", text)
    (d / "scenarios" / "corridor.toml").write_text(text)
    (d / "sweep.toml").write_text('name = "hidden"\nbase = "scenarios/corridor.toml"\n'
                                  '[grid]\n"sumo.seed" = [1, 2, 3]\n')
    return d / "sweep.toml"


@pytest.fixture
def hidden_cluster(hidden_sweep, tmp_path_factory):
    """A scheduler and two `dask worker --nthreads 1`, each worker in a mount namespace
    of its own where the sweep's folder is an empty tmpfs, started in another folder."""
    hidden = hidden_sweep.parent
    if shutil.which("unshare") is None:
        skip_or_fail("no unshare(1): can't start a worker that doesn't see the sweep")
    probe = subprocess.run(_in_namespace(hidden, 'ls -A "$1"'), capture_output=True,
                           text=True, timeout=60)
    if probe.returncode != 0:
        skip_or_fail(f"can't mount over a folder in a mount namespace (root needed): "
                     f"{probe.stderr.strip()}")
    assert os.listdir(hidden) and probe.stdout == "", "the folder is not hidden"

    other = tmp_path_factory.mktemp("elsewhere")
    port = _free_port()
    address = f"tcp://127.0.0.1:{port}"
    dask = shutil.which("dask", path=str(BIN)) or shutil.which("dask")
    logs = [other / f"{n}.log" for n in ("scheduler", "worker0", "worker1")]
    cmds = [[dask, "scheduler", "--host", "127.0.0.1", "--port", str(port), "--no-dashboard"]]
    cmds += [_in_namespace(hidden, 'cd "$2" && exec "$3" worker "$4" --nthreads 1 '
                                   '--nworkers 1 --no-dashboard --host 127.0.0.1',
                           str(other), dask, address)] * 2
    procs = []
    from distributed import Client
    try:
        for cmd, log in zip(cmds, logs):
            with open(log, "wb") as f:
                procs.append(subprocess.Popen(cmd, cwd=other, stdout=f, stderr=f,
                                              start_new_session=True))

        def why() -> str:
            return "\n".join(f"{log.name}: ...{log.read_text(errors='replace')[-1500:]}"
                             for log in logs)

        with Client(address, timeout="300s") as c:
            deadline = time.monotonic() + 300
            while len(c.scheduler_info()["workers"]) < 2:
                died = [p.args for p in procs if p.poll() is not None]
                assert not died, f"a cluster process ended: {died}\n{why()}"
                assert time.monotonic() < deadline, f"the workers didn't join\n{why()}"
                time.sleep(0.1)
            # the workers really don't see the sweep, and work somewhere else
            assert set(c.run(os.path.exists, str(hidden_sweep)).values()) == {False}
            assert set(c.run(os.getcwd).values()) == {str(other)}
            pids = set(c.run(os.getpid).values())
        yield address, pids
    finally:
        _stop(procs)


@pytest.mark.sumo
@pytest.mark.dask
def test_a_dask_cluster_that_cant_see_the_sweeps_files_gives_the_same_table(
        hidden_sweep, hidden_cluster, tmp_path):
    address, worker_pids = hidden_cluster
    here = batch.run_batch(hidden_sweep, tmp_path / "here", jobs=1)
    there = batch.run_batch(hidden_sweep, tmp_path / "there", scheduler=address)
    assert here.complete and there.complete and len(there.manifest) == 3
    assert list(there.manifest["run_id"]) == list(here.manifest["run_id"])
    table = {k: pd.read_csv(tmp_path / k / "results.csv") for k in ("here", "there")}
    assert len(table["there"]) == 6  # 3 runs x 2 corridors
    pd.testing.assert_frame_equal(table["there"], table["here"], check_exact=True)
    for rid in there.manifest["run_id"]:  # run folders as a local run leaves them
        assert (tmp_path / "there/runs" / rid / "spec.json").read_text() \
            == (tmp_path / "here/runs" / rid / "spec.json").read_text()
    pids = {json.loads((tmp_path / "there/runs" / rid / "result.json").read_text())["pid"]
            for rid in there.manifest["run_id"]}
    assert len(pids) == 3 and os.getpid() not in pids and not pids & worker_pids
    # each input file went to the cluster once, not once per run
    d = hidden_sweep.parent
    inputs = [d / "scenarios/corridor.toml", d / "scenarios/urban_corridor.rou.xml",
              d / "networks/urban_corridor.net.xml"]
    sent = there.shipped
    assert sent["blobs"] == 3 and sent["blob_bytes"] == sum(p.stat().st_size for p in inputs)
    assert max(sent["task_bytes"]) < 5_000
    print(f"\nsent to the cluster: {sent['blob_bytes']} bytes of input files once for "
          f"{sent['runs']} runs; per run {sent['task_bytes']} bytes of spec and file list")


def test_the_closure_of_a_scenario_is_every_input_file_it_names(tmp_path):
    d = tmp_path
    for name in ("s.toml", "cfg/net.xml", "cfg/w.xml", "iri.csv", "out.xml", "deep.xml",
                 "cfg/unused.rou.xml"):
        (d / name).parent.mkdir(parents=True, exist_ok=True)
        (d / name).write_text("<x/>\n")
    (d / "cfg/run.sumocfg").write_text(
        '<configuration><input><net-file value="net.xml"/>'
        '<route-files value="a.rou.xml, sub/b.rou.xml"/>'
        '<additional-files value="det.add.xml,missing.add.xml"/></input>'
        '<output><tripinfo-output value="../out.xml"/></output>'
        '<processing><weight-files value="w.xml"/></processing></configuration>\n')
    (d / "cfg/a.rou.xml").write_text('<routes><include href="inc/more.xml"/></routes>\n')
    (d / "cfg/inc").mkdir()
    (d / "cfg/inc/more.xml").write_text(  # an include of an include; a missing one; a loop
        '<routes><include href="../../deep.xml"/><include href="gone.xml"/>'
        '<include href="../a.rou.xml"/></routes>\n')
    (d / "cfg/sub").mkdir()
    (d / "cfg/sub/b.rou.xml").write_text('<routes><vehicle id="v" depart="0"/></routes>\n')
    (d / "cfg/det.add.xml").write_text(  # outputs are not inputs
        '<additional><e1Detector id="d" lane="l_0" pos="1" period="60" file="../out.xml"/>'
        '<edgeData id="e" file="../out.xml"/></additional>\n')
    s = Scenario(name="c", source=d / "s.toml", net=d / "cfg/net.xml",
                 routes=(d / "cfg/a.rou.xml", d / "cfg/sub/b.rou.xml"),
                 additional=(d / "cfg/det.add.xml",), sumocfg=d / "cfg/run.sumocfg",
                 iri_csv=d / "iri.csv")
    got = closure.input_files(s)
    want = {d / n for n in ("s.toml", "cfg/run.sumocfg", "cfg/net.xml", "cfg/a.rou.xml",
                            "cfg/sub/b.rou.xml", "cfg/det.add.xml", "iri.csv", "cfg/w.xml",
                            "cfg/inc/more.xml", "deep.xml")}
    assert len(got) == len(set(got)) and set(got) == {p.resolve() for p in want}
    assert all(p.is_absolute() for p in got)
    assert closure.common_root(got) == d.resolve()


def test_an_input_file_missing_here_is_an_error_naming_it_and_the_run(tmp_path, monkeypatch):
    shutil.copy(SC / "paper_track.toml", tmp_path / "base.toml")
    shutil.copy(SC / "paper_track.rou.xml", tmp_path / "paper_track.rou.xml")
    text = (tmp_path / "base.toml").read_text().replace('"../networks', f'"{REPO}/networks')
    (tmp_path / "base.toml").write_text(text)
    sw = sweep.load(write_sweep(tmp_path / "s.toml", '[grid]\n"pedal.force_N" = [100.0]\n',
                                base=tmp_path / "base.toml"))
    rid = sw.runs[0].run_id
    # gone between listing the inputs and reading them: checked before the cluster is asked
    listed = closure.input_files
    monkeypatch.setattr(closure, "input_files",
                        lambda s, cache=None: [*listed(s, cache), tmp_path / "gone.add.xml"])
    with pytest.raises(batch.BatchError, match=rf"run {rid} .*gone\.add\.xml.*missing"):
        batch.run_batch(sw, tmp_path / "a", scheduler="tcp://127.0.0.1:9")
    monkeypatch.undo()
    (tmp_path / "paper_track.rou.xml").unlink()  # gone since the sweep was planned
    with pytest.raises(batch.BatchError, match=rf"run {rid} .*paper_track\.rou\.xml"):
        batch.run_batch(sw, tmp_path / "b", scheduler="tcp://127.0.0.1:9")


def test_an_unreachable_scheduler_is_named(small, tmp_path):
    with pytest.raises(batch.BatchError, match="127.0.0.1:9"):
        batch.run_batch(small, tmp_path, scheduler="tcp://127.0.0.1:9", connect_timeout_s=2)


# -- failures ---------------------------------------------------------------------------------

def _segfaulting_scenario(d: Path) -> Path:
    """The urban corridor on its own network with the internal junctions deleted: SUMO
    loads it, then libsumo dies of SIGSEGV in its first steps (SUMO 1.28)."""
    net = (REPO / "networks/urban_corridor/urban_corridor.net.xml").read_text()
    (d / "broken.net.xml").write_text(re.sub(r'<junction id=":[^"]*"[^>]*/>\n', "", net))
    text = (SC / "urban_corridor.toml").read_text()
    text = text.replace('"../networks/urban_corridor/urban_corridor.net.xml"',
                        f'"{(d / "broken.net.xml").as_posix()}"')
    text = text.replace('"urban_corridor.rou.xml"', f'"{(SC / "urban_corridor.rou.xml").as_posix()}"')
    (d / "segfault.toml").write_text(text.replace('name = "urban_corridor"', 'name = "segfault"'))
    return d / "segfault.toml"


@pytest.mark.sumo
def test_a_run_whose_process_dies_is_recorded_and_the_others_finish(tmp_path):
    crash = _segfaulting_scenario(tmp_path)
    sw = write_sweep(tmp_path / "mixed.toml", f'''
[[variants]]
name = "fine"
[[variants]]
name = "dies"
scenario = "{crash.as_posix()}"
[[variants]]
name = "bad_input"
set = {{ "iri.scale" = -1.0 }}
[[variants]]
name = "fine_too"
set = {{ "pedal.force_N" = 150.0 }}
''')
    cmd = [str(BIN / "sumo-mobility"), "batch", str(sw), "--out", str(tmp_path / "out"),
           "--jobs", "2", "--no-progress"]
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    assert p.returncode == 1, p.stderr  # some runs failed
    m = pd.read_csv(tmp_path / "out" / "manifest.csv").set_index("variant")
    assert m.loc["fine", "status"] == "ok" and m.loc["fine_too", "status"] == "ok"
    assert m.loc["dies", "status"] == "failed" and "SIGSEGV" in m.loc["dies", "error"]
    assert m.loc["bad_input", "status"] == "failed"
    assert "iri.scale" in m.loc["bad_input", "error"] and "-1" in m.loc["bad_input", "error"]
    rec = json.loads((tmp_path / "out" / "failed" / f"{m.loc['dies', 'run_id']}.json").read_text())
    assert rec["base"] == str(crash)  # the failure keeps the run's settings
    res = pd.read_csv(tmp_path / "out" / "results.csv")
    assert set(res["variant"]) == {"fine", "fine_too"}


def test_a_typo_in_a_sweep_is_an_error_naming_it(tmp_path):
    sw = write_sweep(tmp_path / "typo.toml", '[grid]\n"pedal.forc_N" = [1.0]\n')
    with pytest.raises(ScenarioError, match=r"typo.toml.*pedal.forc_N.*pedal.force_N"):
        sweep.load(sw)
    sw = write_sweep(tmp_path / "notlist.toml", '[grid]\n"pedal.force_N" = 100.0\n')
    with pytest.raises(ScenarioError, match=r"grid.pedal.force_N must be a non-empty list"):
        sweep.load(sw)


@pytest.mark.sumo
def test_an_output_folder_with_results_is_not_overwritten(small, one_by_one):
    with pytest.raises(batch.BatchError, match="--resume"):
        batch.run_batch(small, one_by_one.out_dir, jobs=1)


# -- killed and resumed -----------------------------------------------------------------------

@pytest.mark.sumo
def test_a_killed_batch_resumes_with_every_run_complete_and_none_run_twice(tmp_path):
    sw = write_sweep(tmp_path / "six.toml", '[grid]\n"iri.override.t01_run" = [2.0, 3.0, 3.5]\n'
                                            '"pedal.force_N" = [100.0, 200.0]\n')
    out = tmp_path / "out"
    cmd = [str(BIN / "sumo-mobility"), "batch", str(sw), "--out", str(out), "--jobs", "1",
           "--no-progress"]
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    wait_until(lambda: len(list(out.glob("runs/*/result.json"))) >= 2, 300,
               "two runs complete, with the batch still going", p)
    p.send_signal(signal.SIGKILL)
    p.wait()
    # the run in progress dies with its batch (PDEATHSIG)
    wait_until(lambda: not runs_of(out, p.pid), 120, "the batch's run ending with it")
    done = {d.name: (d / "result.json").read_text() for d in (out / "runs").iterdir()}
    assert 2 <= len(done) < 6
    assert all(json.loads(t)["status"] == "ok" for t in done.values())  # only complete runs
    r = batch.run_batch(sw, out, jobs=2, resume=True)
    assert r.complete and r.skipped == len(done) and r.ran == 6 - len(done)
    for rid, text in done.items():  # the complete ones were not run again
        assert (out / "runs" / rid / "result.json").read_text() == text
    starts = [json.loads((out / "runs" / rid / "result.json").read_text())["started_at"]
              for rid in r.manifest["run_id"]]
    assert len(set(starts)) == 6
    assert not (out / ".work").exists()


# -- the shipped sweeps ------------------------------------------------------------------------

@pytest.mark.sumo
@pytest.mark.slow
def test_the_shipped_paper_sweep_reproduces_the_model_in_every_cell(tmp_path):
    r = batch.run_batch(SC / "sweep_paper.toml", tmp_path, jobs=2)
    assert r.complete and len(r.results) == 48
    res = r.results
    for (name, iri, force), d in res.groupby(["vehicle.preset", "iri.override.t01_run",
                                               "pedal.force_N"]):
        want = time_to_1000m(name, iri, force)
        # SUMO at dt = 1 s against the exact event time: within 0.01 s (measured 0.003 s)
        assert np.all(np.abs(d["mean_s"] - want) < 0.01), (name, iri, force)
        assert d["mean_s"].nunique() == 1  # every seed the same: the model is deterministic
    from sumo_mobility.studies import batch_report
    _, files = batch_report.report(tmp_path)
    assert files and all(f.stat().st_size > 10_000 for f in files)


@pytest.mark.sumo
@pytest.mark.slow
def test_the_shipped_corridor_sweep_runs(tmp_path):
    sw = sweep.load(SC / "sweep_corridor.toml", [("sumo.end_s", 400.0)])
    assert len(sw.runs) == 12
    r = batch.run_batch(sw, tmp_path, jobs=2)
    assert r.complete
    east = r.results[r.results["corridor"] == "main_eastbound"]
    assert len(east) == 12 and (east["count"] > 0).all()
    cli = subprocess.run([str(BIN / "sumo-mobility"), "batch-report", str(tmp_path)],
                         capture_output=True, text=True, timeout=300)
    assert cli.returncode == 0, cli.stderr
    assert "main_eastbound" in cli.stdout and list((tmp_path / "report").glob("*.png"))


@pytest.mark.sumo
def test_a_run_past_its_time_limit_is_killed_and_recorded(tmp_path):
    sw = write_sweep(tmp_path / "slow.toml", '[batch]\ntimeout_s = 0.3\n'
                     '[grid]\n"sumo.seed" = [1, 2]\n', base=SC / "urban_corridor.toml")
    r = batch.run_batch(sw, tmp_path / "out", jobs=2)
    assert r.failed == 2 and not r.complete
    assert all("timed out" in e for e in r.manifest["error"])
    assert r.results.empty and not list((tmp_path / "out" / "runs").iterdir())


@pytest.mark.sumo
def test_a_relative_output_folder_works_from_any_directory(small, one_by_one, tmp_path):
    p = subprocess.run([str(BIN / "sumo-mobility"), "batch", str(small), "--out", "rel",
                        "--jobs", "2", "--no-progress"], cwd=tmp_path, capture_output=True,
                       text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    got = pd.read_parquet(tmp_path / "rel" / "results.parquet")
    pd.testing.assert_frame_equal(got, one_by_one.results)


@pytest.mark.sumo
def test_results_record_their_versions_and_resume_refuses_another_version(small, tmp_path):
    first = batch.run_batch(small, tmp_path / "b", jobs=2)
    recorded = json.loads((first.out_dir / "manifest.json").read_text())["versions"]
    assert recorded["eclipse-sumo"] == "1.28.0" and recorded["sumo-mobility"]
    run = next((first.out_dir / "runs").iterdir())
    stats = json.loads((run / "run_stats.json").read_text())
    assert stats["versions"]["sumo_reported"] == "SUMO 1.28.0"
    assert stats["sumo_options"]["seed"] and stats["sumo_command"][0] == "sumo"
    # the folder's runs now seem to come from another release: resume is refused
    versions = first.out_dir / batch.VERSIONS_FILE
    other = {**json.loads(versions.read_text()), "sumo-mobility": "0.0.1"}
    versions.write_text(json.dumps(other))
    with pytest.raises(batch.BatchError, match=r"0\.0\.1 there.*--resume-any-version"):
        batch.run_batch(small, tmp_path / "b", resume=True)
    again = batch.run_batch(small, tmp_path / "b", resume=True, any_version=True)
    assert again.skipped == 4 and again.ran == 0


@pytest.mark.sumo
def test_a_sweep_of_a_scenario_without_corridors_tabulates_each_run_once(tmp_path):
    """Found on a user's Cologne scenario: such a run's empty corridor summary used to stop
    the whole batch with "No columns to parse from file"."""
    (tmp_path / "r.rou.xml").write_text(
        '<routes><flow id="f" begin="0" end="60" period="20" from="slow_approach" '
        'to="slow_exit"/></routes>')
    net = REPO / "networks" / "iri_test_road" / "iri_test_road.net.xml"
    (tmp_path / "base.toml").write_text(
        f'name = "plain"\n[sumo]\nnet = "{net}"\nroutes = ["r.rou.xml"]\nend_s = 200.0\n'
        '[iri]\ndefault_m_per_km = 1.0\n')
    sw = write_sweep(tmp_path / "nocorr.toml", '[grid]\n"iri.default_m_per_km" = [1.0, 4.0]\n',
                     base=tmp_path / "base.toml")
    r = batch.run_batch(sw, tmp_path / "out", jobs=2)
    assert r.complete and len(r.results) == 2
    assert r.results["corridor"].isna().all() and (r.results["departed"] == 3).all()
    for d in (tmp_path / "out" / "runs").iterdir():
        head = (d / "corridor_summary.csv").read_text().splitlines()
        assert head[0].startswith("corridor,count,") and len(head) == 1


def _tables_run_by_run(root: Path, sw) -> pd.DataFrame:
    """The results table as each run's own summary reads with pandas, row by row (the way
    batch.tables built it before it parsed every summary at once)."""
    rows = []
    for spec in sw.runs:
        res = root / "runs" / spec.run_id / "result.json"
        if not res.is_file():
            continue
        rec = {"run_id": spec.run_id, "variant": spec.variant,
               **{k: batch._cell(v) for k, v in spec.settings}}
        stats = {k: json.loads(res.read_text())["stats"].get(k) for k in batch.STATS_COLUMNS}
        path = root / "runs" / spec.run_id / "corridor_summary.csv"
        summary = pd.read_csv(path) if path.read_text() else pd.DataFrame()
        for c in summary.to_dict("records"):
            rows.append({**rec, "corridor": c["corridor"],
                         **{k: c.get(k) for k in batch.SUMMARY_COLUMNS}, **stats})
        if summary.empty:
            rows.append({**rec, "corridor": None, **stats})
    cols = ["run_id", "variant", *sw.varied, "corridor", *batch.SUMMARY_COLUMNS,
            *batch.STATS_COLUMNS]
    return batch._numeric(pd.DataFrame(rows, columns=cols))


def test_the_results_table_holds_each_runs_summary_as_it_reads_alone(small, tmp_path):
    """One parse of every run's summary gives the rows, values and types that each file
    parsed alone gives: several corridors, a name with a comma, quotes and a line break, an
    empty summary, a summary lacking a column (an earlier commit's), a failed run."""
    sw = sweep.load(small)
    root = tmp_path / "out"
    folder = batch.Folder(root)
    for d in (folder.runs, folder.failed):
        d.mkdir(parents=True)
    head = "corridor," + ",".join(batch.SUMMARY_COLUMNS) + ",routed,warning\n"
    bodies = [
        head + "main,3,1000.0,2.5,37.2,37.1,38.0,38.5,26.9,3,\n"
               '"side, ""B""\nlane",2,450.5,4.0,20.25,20.25,21.0,21.0,22.2,2,slow\n',
        "",  # a run without corridors, as earlier commits wrote it
        "corridor," + ",".join(c for c in batch.SUMMARY_COLUMNS if c != "p95_s") + "\n"
        "main,1,1000.0,2.5,36.9,36.9,36.9,26.95\n",
    ]
    specs = list(sw.runs)
    for k, (spec, body) in enumerate(zip(specs, bodies)):
        d = folder.runs / spec.run_id
        d.mkdir()
        (d / "corridor_summary.csv").write_text(body)
        stats = {"departed": 3 + k, "arrived": 3, "teleports": k % 2, "collisions": 0}
        (d / "result.json").write_text(json.dumps({"started_at": 0.0, "finished_at": 2.0,
                                                   "startup_s": 0.1, "stats": stats}))
    (folder.failed / f"{specs[3].run_id}.json").write_text(
        json.dumps({"error": "SUMO failed", "duration_s": 1.0}))
    manifest, results = batch.tables(root, sw)
    expected = _tables_run_by_run(root, sw)
    pd.testing.assert_frame_equal(results, expected)
    assert list(results["run_id"]) == [specs[0].run_id] * 2 + [specs[1].run_id, specs[2].run_id]
    assert results["corridor"].iloc[1] == 'side, "B"\nlane'
    assert np.isnan(results["p95_s"].iloc[3]) and results["p95_s"].iloc[0] == 38.5
    assert list(manifest["status"]) == ["ok", "ok", "ok", "failed"]
    assert pd.read_csv(root / "results.csv").shape == results.shape
