"""Rerun logs read back from the .rrd with the Rerun SDK (rerun.chunk.RrdReader)."""

import os
import signal
import subprocess
from collections import defaultdict

import numpy as np
import pytest
from conftest import REPO, wait_until

from sumo_mobility import network, scenario, simulation
from sumo_mobility.scenario import with_changes
from sumo_mobility.simulation import fleet

SC = REPO / "scenarios"


def read_rrd(path):
    """entity path -> list of record batches (as python dicts) from every chunk."""
    from rerun.chunk import RrdReader
    out = defaultdict(list)
    for chunk in RrdReader(path).stream():
        out[chunk.entity_path].append((chunk.is_static, chunk.to_record_batch().to_pydict()))
    return out


def seconds(td) -> float:
    return td.total_seconds()


@pytest.fixture(scope="module")
def corridor_log(tmp_path_factory):
    d = tmp_path_factory.mktemp("rerun")
    running, commanded = {}, defaultdict(dict)

    def observe(t, f, commands):
        running[round(t, 6)] = len(f)
        # the paper's readings log the speed commanded, the physical mode the speed SUMO drove
        for vid, v in zip(f.ids, np.where(f.mode == fleet.PAPER, f.v_sent, f.v_prev)):
            commanded[vid][round(t, 6)] = v

    s = with_changes(scenario.load(SC / "urban_corridor.toml"), end_s=900.0)
    r = simulation.run(s, d, observers=[observe])
    return r, read_rrd(r.files["rerun"]), running, commanded


@pytest.mark.sumo
def test_the_entities_are_there(corridor_log):
    r, log, _, _ = corridor_log
    for entity in ("/network/edges", "/network/legend/scale", "/network/iri_scale", "/vehicles",
                   "/settings", "/corridors/summary", "/corridors/main_eastbound/travel_time_s"):
        assert entity in log, entity
    assert any(e.startswith("/series/") and e.endswith("/speed_m_s") for e in log)
    settings = log["/settings"][0][1]["TextDocument:text"][0][0]
    assert "urban_corridor" in settings and "mass_kg" in settings


@pytest.mark.sumo
def test_the_network_has_one_strip_per_edge(corridor_log):
    r, log, _, _ = corridor_log
    static, batch = log["/network/edges"][0]
    assert static
    n_edges = len(network.edge_table(r.scenario.net))
    assert len(batch["LineStrips2D:strips"][0]) == n_edges
    assert len(batch["LineStrips2D:colors"][0]) == n_edges


@pytest.mark.sumo
def test_vehicle_points_equal_the_vehicles_sumo_had_running(corridor_log):
    _, log, running, _ = corridor_log
    points = {}
    for static, b in log["/vehicles"]:
        if static:
            continue
        for t, pos in zip(b["sim_time"], b["Points2D:positions"]):
            points[round(seconds(t), 6)] = len(pos)
    assert len(points) > 400  # every 2nd of 900 steps (the default cadence)
    for t, n in points.items():
        assert n == running[t], t


@pytest.mark.sumo
def test_each_point_carries_its_vehicles_id(corridor_log):
    _, log, _, commanded = corridor_log
    contexts = [b["AnnotationContext:context"][0][0] for static, b in log["/vehicles"]
                if static and "AnnotationContext:context" in b]
    final = max(contexts, key=len)  # the static context is rewritten as vehicles appear
    label = {e["class_id"]: e["class_description"]["info"]["label"] for e in final}
    assert len(set(label.values())) == len(label)
    frames = [(t, c) for static, b in log["/vehicles"] if not static
              for t, c in zip(b["sim_time"], b["Points2D:class_ids"])]
    assert len(frames) > 400
    for t, classes in frames[::37]:
        t = round(seconds(t), 6)
        running = {vid for vid, times in commanded.items() if t in times}
        assert sorted(label[c] for c in classes) == sorted(running)


@pytest.mark.sumo
def test_the_time_range_matches_the_simulation(corridor_log):
    r, log, running, _ = corridor_log
    every = r.scenario.rerun.every_n_steps
    times = [seconds(t) for st, b in log["/vehicles"] if not st for t in b["sim_time"]]
    # vehicle points from the first step, then every N steps, up to the last one
    assert min(times) == pytest.approx(min(running))
    assert max(running) - (every - 1) * r.scenario.step_length_s - 1e-9 <= max(times) \
        <= max(running)
    # the sampled series are kept at every step, so together they span the run exactly
    series = [seconds(t) for e, chunks in log.items() if e.startswith("/series/")
              for _, b in chunks for t in b["sim_time"]]
    assert min(series) == pytest.approx(min(running))
    assert max(series) <= max(running) and max(series) <= r.scenario.end_s


@pytest.mark.sumo
def test_a_logged_speed_series_is_the_speed_driven(corridor_log):
    _, log, _, commanded = corridor_log
    series = [e for e in log if e.startswith("/series/") and e.endswith("/speed_m_s")]
    assert len(series) == 50  # the default sample
    for entity in series[:10]:
        vid = entity.split("/")[2]
        got = {round(seconds(t), 6): v[0] for _, b in log[entity]
               for t, v in zip(b["sim_time"], b["Scalars:scalars"])}
        assert len(got) > 5
        for t, v in got.items():
            assert v == pytest.approx(commanded[vid][t], abs=1e-9)


@pytest.mark.sumo
def test_traversals_are_logged_as_they_happen(corridor_log):
    r, log, _, _ = corridor_log
    east = r.travel_times[r.travel_times["corridor"] == "main_eastbound"]
    logged = sorted((seconds(t), v[0]) for _, b in log["/corridors/main_eastbound/travel_time_s"]
                    for t, v in zip(b["sim_time"], b["Scalars:scalars"]))
    assert len(logged) == len(east)
    assert np.allclose([x for x, _ in logged], np.sort(east["exit_s"]), atol=1e-6)


@pytest.mark.sumo
def test_rerun_off_writes_no_rrd(tmp_path):
    s = scenario.load(SC / "paper_1000m.toml", [("rerun.mode", "off")])
    r = simulation.run(s, tmp_path)
    assert "rerun" not in r.files and not list(tmp_path.glob("*.rrd"))


@pytest.mark.sumo
def test_cadence_logs_every_nth_step(tmp_path):
    s = scenario.load(SC / "paper_1000m.toml", [("rerun.every_n_steps", 5)])
    r = simulation.run(s, tmp_path)
    log = read_rrd(r.files["rerun"])
    times = sorted(seconds(t) for st, b in log["/vehicles"] if not st for t in b["sim_time"])
    assert len(times) > 5 and np.allclose(np.diff(times), 5.0)


@pytest.mark.parametrize("key, value, words", [("rerun.mode", "film", "rerun.mode"),
                                               ("rerun.every_n_steps", 0, "every_n_steps"),
                                               ("rerun.mode", "connect", "address")])
def test_bad_rerun_settings_are_named(key, value, words):
    with pytest.raises(scenario.ScenarioError, match=words):
        scenario.load(SC / "paper_1000m.toml", [(key, value)])


def _free_port() -> int:
    import socket
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _listening(port: int) -> bool:
    import socket
    with socket.socket() as s:
        return s.connect_ex(("127.0.0.1", port)) == 0


def _vehicle_points(log) -> int:
    return sum(len(p) for st, b in log["/vehicles"] if not st
               for p in b.get("Points2D:positions", []))


def _written_in_full(path, want) -> bool:
    """The proxy writes what it received on its own time: true once the file it writes holds
    the recording ``want`` (its entities and every vehicle point)."""
    try:
        got = read_rrd(path)
    except Exception:  # not there yet, or its last chunk half written
        return False
    return set(got) == set(want) and _vehicle_points(got) == _vehicle_points(want)


#: how long the proxy may take to exit after Ctrl-C before it is killed [s]: by then the
#: recording was checked to be written in full, so a slow shutdown is not what is tested
PROXY_EXIT_S = 60


def _stop(proc) -> None:
    """Ctrl-C to the launcher and the real binary; SIGKILL if they don't exit.  A process
    started where SIGINT is ignored (a background job of a shell without job control)
    never sees the Ctrl-C."""
    os.killpg(proc.pid, signal.SIGINT)
    try:
        proc.wait(timeout=PROXY_EXIT_S)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait(timeout=PROXY_EXIT_S)


@pytest.mark.sumo
def test_connect_streams_the_run_to_a_listening_rerun(tmp_path):
    """--rerun connect against a real `rerun --save` gRPC proxy on loopback: what it
    receives and writes is the same recording a local save gives."""
    import shutil
    import sys
    from pathlib import Path
    saved = simulation.run(scenario.load(SC / "paper_1000m.toml"), tmp_path / "save")
    want = read_rrd(saved.files["rerun"])
    assert _vehicle_points(want) > 0
    exe = shutil.which("rerun") or str(Path(sys.executable).with_name("rerun"))
    port, received = _free_port(), tmp_path / "received.rrd"
    proc = subprocess.Popen([exe, "--save", str(received), "--port", str(port),
                             "--bind", "127.0.0.1"], start_new_session=True,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        # generous bounds: the waits end on their conditions, even on a busy 2-core machine
        wait_until(lambda: _listening(port), 300, f"rerun listening on 127.0.0.1:{port}", proc)
        s = scenario.load(SC / "paper_1000m.toml", [
            ("rerun.mode", "connect"), ("rerun.address", f"rerun+http://127.0.0.1:{port}/proxy")])
        r = simulation.run(s, tmp_path / "connect")
        assert "rerun" not in r.files  # nothing saved locally
        wait_until(lambda: _written_in_full(received, want), 300,
                   "the proxy wrote the whole recording it received", proc, interval_s=0.3)
    finally:
        _stop(proc)
    got = read_rrd(received)
    assert _vehicle_points(got) == _vehicle_points(want) and set(got) == set(want)
