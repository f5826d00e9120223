"""Fault injection: bad input a user can give, signals and kills at named phases, a full
and a read-only disk.  Every case: the exit code, one message naming the file and the key,
no traceback, and the output folder as it was.  Run alone with ``pytest -m faults``."""

import hashlib
import json
import os
import signal
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import REPO, require_unshare_root, wait_until

from sumo_mobility import cli, simulation, stops
from sumo_mobility.simulation import run_folder

pytestmark = pytest.mark.faults

NET = REPO / "networks" / "iri_test_road" / "iri_test_road.net.xml"
ROUTES = """<routes>
    <vType id="car" vClass="passenger"/>
    <flow id="f" type="car" begin="0" end="60" period="20" from="slow_approach" to="slow_exit"/>
</routes>
"""


def _toml(d: dict, prefix="") -> str:
    """A small TOML writer for the test's scenario tables."""
    def value(v):
        if isinstance(v, bool):
            return "true" if v else "false"
        if isinstance(v, str):
            return json.dumps(v)
        if isinstance(v, list):
            return "[" + ", ".join(value(x) for x in v) + "]"
        if isinstance(v, dict):
            return "{" + ", ".join(f"{json.dumps(k)} = {value(x)}" for k, x in v.items()) + "}"
        return repr(v)
    flat = [f"{k} = {value(v)}" for k, v in d.items() if not isinstance(v, dict) or k in
            ("override", "overrides", "types", "classes")]
    tables = [f"\n[{prefix}{k}]\n" + _toml(v, f"{prefix}{k}.") for k, v in d.items()
              if isinstance(v, dict) and k not in ("override", "overrides", "types", "classes")]
    return "\n".join(flat) + "\n" + "".join(tables)


def _base(folder: Path) -> dict:
    (folder / "r.rou.xml").write_text(ROUTES)
    return {"name": "fault", "sumo": {"net": str(NET), "routes": ["r.rou.xml"], "end_s": 200.0},
            "iri": {"default_m_per_km": 2.0}, "vehicle": {"preset": "physical"},
            "rerun": {"mode": "off"}, "corridors": None}


CORRIDOR = '\n[[corridors]]\nname = "test"\nedges = ["slow_test", "slow_exit"]\n'


def _hashes(folder: Path) -> dict:
    return {p.relative_to(folder): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(folder.rglob("*")) if p.is_file()}


@pytest.fixture(scope="module")
def good_out(tmp_path_factory):
    """A folder holding a good run's results: every bad case must leave it as it is."""
    d = tmp_path_factory.mktemp("good")
    raw = _base(d)
    raw.pop("corridors")
    (d / "ok.toml").write_text(_toml(raw) + CORRIDOR)
    assert cli.main(["run", str(d / "ok.toml"), "--out", str(d / "out"), "--no-progress"]) == 0
    return d / "out"


def _edit(raw: dict, key: str, value):
    node = raw
    *path, last = key.split(".")
    for p in path:
        node = node.setdefault(p, {})
    if value is DELETE:
        node.pop(last, None)
    else:
        node[last] = value


DELETE = object()
# (case id, dotted key → value changes, extra TOML text, words the message must hold)
SCENARIO_CASES = [
    ("unknown top key", {"nmae": "x"}, "", ["nmae", "did you mean 'name'"]),
    ("unknown sumo key", {"sumo.sed": 1}, "", ["sumo.sed"]),
    ("seed not an integer", {"sumo.seed": "abc"}, "", ["sumo.seed", "abc"]),
    ("a step of a million seconds", {"sumo.step_length_s": 1e6}, "", ["sumo.step_length_s"]),
    ("a step of zero", {"sumo.step_length_s": 0.0}, "", ["sumo.step_length_s"]),
    ("end before begin", {"sumo.begin_s": 500.0, "sumo.end_s": 100.0}, "", ["sumo.end_s"]),
    ("negative demand", {"sumo.demand_scale": -1.0}, "", ["sumo.demand_scale"]),
    ("demand beyond memory", {"sumo.demand_scale": 1e9}, "", ["sumo.demand_scale", "GiB"]),
    ("network missing", {"sumo.net": "nope.net.xml"}, "", ["sumo.net", "nope.net.xml"]),
    ("routes missing", {"sumo.routes": ["nope.rou.xml"]}, "", ["sumo.routes", "nope.rou.xml"]),
    ("routes given as the network", {"sumo.net": "r.rou.xml"}, "", ["r.rou.xml", "no edges"]),
    ("iri csv missing", {"iri.csv": "nope.csv"}, "", ["iri.csv", "nope.csv"]),
    ("iri csv empty", {"iri.csv": "empty.csv"}, "", ["empty.csv", "empty"]),
    ("iri csv in UTF-16", {"iri.csv": "u16.csv"}, "", ["u16.csv", "UTF-8"]),
    ("iri csv row with an extra field", {"iri.csv": "extra.csv"}, "", ["extra.csv", "line 3"]),
    ("iri csv unknown edge", {"iri.csv": "unknown.csv"}, "", ["unknown.csv", "NOPE"]),
    ("iri csv value not a number", {"iri.csv": "abc.csv"}, "", ["abc.csv", "line 2", "abc"]),
    ("iri override not a number", {"iri.override": {"slow_test": "rough"}}, "",
     ["iri.override", "rough"]),
    ("iri scale negative", {"iri.scale": -2.0}, "", ["iri.scale", "-2"]),
    ("reference iri out of range", {"iri.reference_m_per_km": 25.0}, "",
     ["iri.reference_m_per_km", "25"]),
    ("uniform iri out of range", {"iri.uniform_m_per_km": 30.0}, "",
     ["iri.uniform_m_per_km", "30"]),
    ("no iri and no default", {"iri.default_m_per_km": DELETE, "sumo.net": str(
        REPO.parent / "shared/data/resco_cologne3/cologne3.net.xml")}, "",
     ["iri.default_m_per_km", "iri.csv"]),
    ("unknown preset", {"vehicle.preset": "fastest"}, "", ["vehicle.preset", "fastest"]),
    ("negative mass", {"vehicle.overrides": {"mass_kg": -1.0}}, "", ["mass_kg", "-1"]),
    ("mass of 1e300 (paper)", {"vehicle.preset": "paper",
                               "vehicle.overrides": {"mass_kg": 1e300}}, "", ["mass_kg"]),
    ("NaN drag area", {"vehicle.overrides": {"cda_m2": float("nan")}}, "", ["cda_m2", "nan"]),
    ("unknown model parameter", {"vehicle.overrides": {"mass": 1.0}}, "", ["mass", "unknown"]),
    ("type preset typo", {"vehicle.types": {"car": {"preset": "physcal"}}}, "",
     ["vehicle.types.car.preset", "physcal"]),
    ("vclass mapped to no class", {"vehicle.classes": {"bicycle": "rocket"}}, "",
     ["vehicle.classes.bicycle", "rocket"]),
    ("pedal mode typo", {"pedal.mode": "drver"}, "", ["pedal.mode", "drver"]),
    ("pedal max of 1e9 N", {"pedal.max_N": 1e9}, "", ["pedal.max_N"]),
    ("pedal force above max", {"pedal.force_N": 500.0}, "", ["pedal.force_N", "500"]),
    ("empty corridors", {"corridors": []}, "", ["corridors"]),
    ("corridor edges that don't join", {}, '\n[[corridors]]\nname = "gap"\n'
     'edges = ["slow_test", "fast_exit"]\n', ["gap", "does not lead onto"]),
    ("corridor in reverse order", {}, '\n[[corridors]]\nname = "back"\n'
     'edges = ["slow_exit", "slow_test"]\n', ["back", "reverse"]),
    ("corridor unknown edge", {}, '\n[[corridors]]\nname = "ghost"\nedges = ["NOPE"]\n',
     ["ghost", "NOPE"]),
    ("corridor name twice", {}, CORRIDOR + CORRIDOR, ["corridors[1]", "used twice"]),
    ("name that climbs out", {"name": "../escape"}, "", ["name", "../escape"]),
    ("rerun every 0 steps", {"rerun.every_n_steps": 0}, "", ["rerun.every_n_steps"]),
    ("rerun mode typo", {"rerun.mode": "sav"}, "", ["sav"]),
    ("physical bike without class", {"vehicle.types": {"bike": {"preset": "physical"}}}, "",
     ["vehicle.types.bike", "bicycle"]),
    ("vtype pedal param not a number", {"pedal.mode": "constant", "vehicle.preset": "paper"},
     "", ["pedal_force_N", "abc"]),
    ("vtype mass param not a number", {}, "", ["mass_kg", "heavy"]),
]
ROUTE_EDITS = {
    "physical bike without class": '<vType id="bike" vClass="bicycle"/>\n'
    '<flow id="b" type="bike" begin="0" end="60" period="30" from="slow_approach" '
    'to="slow_exit"/>',
    "vtype pedal param not a number": '<vType id="p" vClass="passenger"><param '
    'key="pedal_force_N" value="abc"/></vType>\n<flow id="pp" type="p" begin="0" end="30" '
    'period="30" from="slow_approach" to="slow_exit"/>',
    "vtype mass param not a number": '<vType id="m" vClass="passenger"><param key="mass_kg" '
    'value="heavy"/></vType>\n<flow id="mm" type="m" begin="0" end="30" period="30" '
    'from="slow_approach" to="slow_exit"/>',
}


def _write_inputs(d: Path) -> None:
    (d / "empty.csv").write_text("")
    (d / "u16.csv").write_text("edge_id,iri_m_per_km\nslow_test,2.0\n", encoding="utf-16")
    (d / "extra.csv").write_text("edge_id,iri_m_per_km\nslow_test,2.0\nslow_exit,3.0,x\n")
    (d / "unknown.csv").write_text("edge_id,iri_m_per_km\nNOPE,2.0\n")
    (d / "abc.csv").write_text("edge_id,iri_m_per_km\nslow_test,abc\n")


def _check(rc, err, file_name, words, out, before, code=2):
    assert rc == code, err
    assert "Traceback" not in err
    assert len([ln for ln in err.splitlines() if ln.startswith("sumo-mobility")]) == 1, err
    assert file_name in err, err
    for w in words:
        assert w in err, (w, err)
    assert _results(out) == before


def _results(folder: Path) -> dict:
    """The folder's hashes, less the record a failed run leaves beside the results."""
    h = _hashes(folder)
    h.pop(Path(simulation.FAILED_FILE), None)
    return h


@pytest.mark.sumo
@pytest.mark.parametrize("case,changes,extra,words", SCENARIO_CASES,
                         ids=[c[0] for c in SCENARIO_CASES])
def test_a_bad_scenario_is_one_clear_message(case, changes, extra, words, good_out, tmp_path,
                                             capsys):
    d = tmp_path
    raw = _base(d)
    _write_inputs(d)
    if case in ROUTE_EDITS:
        (d / "r.rou.xml").write_text(ROUTES.replace("</routes>", ROUTE_EDITS[case] +
                                                    "\n</routes>"))
    for k, v in changes.items():
        _edit(raw, k, v)
    corridors = raw.pop("corridors", None)
    text = _toml(raw) + (extra if extra else (CORRIDOR if corridors is None else ""))
    if corridors == []:
        text = "corridors = []\n" + text
    (d / "bad.toml").write_text(text)
    before = _results(good_out)
    capsys.readouterr()
    rc = cli.main(["run", str(d / "bad.toml"), "--out", str(good_out), "--no-progress"])
    err = capsys.readouterr().err
    # errors found by SUMO or at run time name their own file; the rest name the scenario
    _check(rc, err, "bad.toml" if not any(w.endswith(".csv") or w == "r.rou.xml" for w in words)
           else next(w for w in words if "." in w), words, good_out, before)


@pytest.mark.sumo
@pytest.mark.parametrize("argv,words", [
    (["run", "{ok}", "--rerun-every", "0"], ["--rerun-every", ">= 1"]),
    (["batch", "{sweep}", "--jobs", "0"], ["--jobs", ">= 1"]),
], ids=["rerun every 0", "jobs 0"])
def test_bad_flags_are_refused_by_name(argv, words, good_out, capsys):
    argv = [a.format(ok=good_out.parent / "ok.toml", sweep=REPO / "scenarios" /
                     "sweep_paper.toml") for a in argv]
    with pytest.raises(SystemExit) as stop:
        cli.main(argv)
    assert stop.value.code == 2
    err = capsys.readouterr().err
    assert all(w in err for w in words) and "Traceback" not in err


@pytest.mark.sumo
def test_other_bad_command_lines(good_out, tmp_path, capsys):
    ok = good_out.parent / "ok.toml"
    before = _results(good_out)
    cases = [
        (["run", str(tmp_path / "missing.toml"), "--out", str(good_out)],
         ["missing.toml", "not found"]),
        (["run", str(ok), "--out", str(good_out), "--set", "sumo.seed"], ["--set", "key=value"]),
        (["run", str(ok), "--out", str(ok)], ["ok.toml", "is a file"]),
        (["prioritize", str(REPO / "scenarios" / "prioritize_urban_corridor.toml"),
          "--seeds", "1,x", "--out", str(tmp_path / "p")], ["--seeds", "1,x"]),
        (["iri", "show", str(good_out.parent / "r.rou.xml")], ["r.rou.xml", "no edges"]),
    ]
    (tmp_path / "broken.toml").write_text("name = [unclosed\n")
    cases.append((["run", str(tmp_path / "broken.toml"), "--out", str(good_out)],
                  ["broken.toml", "not valid TOML"]))
    foreign = tmp_path / "theirs"
    foreign.mkdir()
    (foreign / "notes.txt").write_text("mine")
    cases.append((["run", str(ok), "--out", str(foreign)], ["notes.txt", "--force"]))
    for argv, words in cases:
        capsys.readouterr()
        rc = cli.main(argv + ["--no-progress"] if argv[0] == "run" else argv)
        err = capsys.readouterr().err
        assert rc == 2, (argv, err)
        assert "Traceback" not in err and all(w in err for w in words), (argv, err)
    assert _results(good_out) == before
    assert (foreign / "notes.txt").read_text() == "mine" and len(list(foreign.iterdir())) == 1


def test_iri_show_into_a_closed_pipe_is_quiet():
    run = subprocess.run(f"sumo-mobility iri show {NET} --csv | head -1", shell=True,
                         capture_output=True, text=True, timeout=120)
    assert run.stdout.startswith("edge_id") and "Traceback" not in run.stderr
    assert "BrokenPipe" not in run.stderr


def _long_scenario(d: Path) -> Path:
    (d / "long.toml").write_text(
        f'name = "long"\n[sumo]\nnet = "{REPO / "networks/urban_corridor/urban_corridor.net.xml"}"'
        f'\nroutes = ["{REPO / "scenarios/urban_corridor.rou.xml"}"]\nend_s = 4200\nseed = 3\n'
        '[vehicle]\npreset = "physical"\n'
        '[[corridors]]\nname = "east"\nedges = ["E0", "E1", "E2", "E3", "E4", "E5"]\n')
    return d / "long.toml"


@pytest.mark.sumo
@pytest.mark.parametrize("how,phase", [
    ("SIGINT", "start-up"), ("SIGINT", "mid-run"), ("SIGTERM", "mid-run"),
    ("SIGKILL", "mid-run"),
])
def test_a_run_stopped_at_a_phase_leaves_the_earlier_results_and_runs_again(how, phase,
                                                                            tmp_path):
    scen = _long_scenario(tmp_path)
    out = tmp_path / "out"
    first = subprocess.run([sys.executable, "-m", "sumo_mobility.cli", "run", str(scen),
                            "--out", str(out), "--no-progress", "--set", "sumo.end_s=300"],
                           capture_output=True, text=True, timeout=300)
    assert first.returncode == 0, first.stderr
    before = _results(out)
    proc = subprocess.Popen([sys.executable, "-m", "sumo_mobility.cli", "run", str(scen),
                             "--out", str(out), "--no-progress"], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)

    def partial():
        return next(iter(tmp_path.glob(".out.partial-*")), None)
    if phase == "start-up":
        wait_until(lambda: (tmp_path / ".out.lock").exists(), 300, "its lock", proc)
    else:  # the recording grows as the simulation goes: it is under way
        wait_until(lambda: partial() is not None and (partial() / "long.rrd").exists()
                   and (partial() / "long.rrd").stat().st_size > 200_000, 300, "SUMO running",
                   proc)
    proc.send_signal(getattr(signal, how))
    rc = proc.wait(timeout=120)
    err = proc.stderr.read()
    expected = {"SIGINT": 130, "SIGTERM": 143, "SIGKILL": -9}[how]
    assert rc == expected, err
    assert "Traceback" not in err
    if how != "SIGKILL":
        assert "interrupted" in err or "terminated" in err
    assert _results(out) == before  # the earlier results, intact
    again = subprocess.run([sys.executable, "-m", "sumo_mobility.cli", "run", str(scen),
                            "--out", str(out), "--no-progress", "--set", "sumo.end_s=600"],
                           capture_output=True, text=True, timeout=300)
    assert again.returncode == 0, again.stderr  # a stale lock from a killed run is taken over
    assert not (out / simulation.FAILED_FILE).exists()
    assert json.loads((out / "run_stats.json").read_text())["steps"] >= 599


PROBE = """
import ctypes, sys
from sumo_mobility import cli

def interrupted_inside_pyrun_string(args):
    # as an extension module runs Python code: CPython flags a KeyboardInterrupt that
    # leaves PyRun_String, and at exit would kill the process with SIGINT
    run = ctypes.pythonapi.PyRun_String
    run.restype, run.argtypes = ctypes.py_object, [ctypes.c_char_p, ctypes.c_int,
                                                   ctypes.py_object, ctypes.py_object]
    env = {}
    run(b"import os, signal, time; os.kill(os.getpid(), signal.SIGINT); time.sleep(60)", 257,
        env, env)
    return 0

cli._cmd_iri_show = interrupted_inside_pyrun_string
sys.exit(cli.main(["iri", "show", sys.argv[1]]))
"""


def test_ctrl_c_inside_an_extension_module_still_exits_130(tmp_path):
    """Run as ``python -m``: the way the fault tests and Dask start us."""
    (tmp_path / "probe.py").write_text(PROBE)
    run = subprocess.run([sys.executable, "-m", "probe", str(NET)], cwd=tmp_path,
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 130, run.stderr
    assert "interrupted (Ctrl-C)" in run.stderr and "Traceback" not in run.stderr


@pytest.mark.sumo
def test_a_signal_during_a_compiled_call_stops_the_run_as_anywhere_else(monkeypatch):
    """A signal that arrives while a numba kernel runs has its handler run as the kernel
    boxes its results, and numba hands the handler's exception back inside SystemErrors,
    or loses it.  The step must raise the stop itself (the CLI then exits 130 or 143), not
    call it SUMO failing, nor go on.  The signal is sent for real, from compiled code, in a
    real run, and handled by the CLI's own handler."""
    import ctypes

    import numpy as np
    from numba import njit

    from sumo_mobility import scenario
    from sumo_mobility.simulation import step_kernels

    kill = ctypes.CDLL(None).kill
    kill.argtypes, kill.restype = [ctypes.c_int, ctypes.c_int], ctypes.c_int

    @njit
    def signal_then_box(pid, sig):  # the signal arrives inside the call; results boxed after
        kill(pid, sig)
        return np.zeros(1), np.zeros(1)

    signal_then_box(os.getpid(), 0)  # compiled here (signal 0 sends nothing)
    calls = []
    for name in ("paper_stage", "physical_stage"):
        real = getattr(step_kernels, name)

        def stage(*args, _real=real):
            if not calls:
                calls.append(1)
                signal_then_box(os.getpid(), signal.SIGTERM)
            return _real(*args)
        monkeypatch.setattr(step_kernels, name, stage)
    s = scenario.load(REPO / "scenarios" / "paper_track.toml")
    session = simulation.Session(s, None)
    session.start()
    previous = signal.signal(signal.SIGTERM, cli._on_sigterm)  # the CLI's own handler
    try:
        with pytest.raises(cli.Terminated):
            for _ in range(600):
                session.step()
        assert calls  # the stop came from the compiled call
        assert not stops.PENDING  # raised once, and no more
    finally:
        signal.signal(signal.SIGTERM, previous)
        stops.clear()
        session.close()


@pytest.mark.sumo
def test_a_run_killed_between_its_two_renames_is_recovered(tmp_path):
    """The one moment of a run's swap that isn't atomic: the earlier folder moved aside,
    the new one not yet in place.  The next run puts the earlier results back first."""
    scen = _long_scenario(tmp_path)
    out = tmp_path / "out"
    assert cli.main(["run", str(scen), "--out", str(out), "--no-progress", "--rerun", "off",
                     "--set", "sumo.end_s=200"]) == 0
    before = _results(out)
    os.rename(out, tmp_path / ".out.previous")  # as a kill -9 between the renames leaves it
    run_folder._recover(out)
    assert _results(out) == before
    assert cli.main(["run", str(scen), "--out", str(out), "--no-progress", "--rerun", "off",
                     "--set", "sumo.end_s=300"]) == 0
    assert not (tmp_path / ".out.previous").exists()


@pytest.mark.sumo
def test_a_run_again_leaves_only_its_own_files_and_the_users(tmp_path):
    """A run into a folder an earlier run of ours wrote replaces that run's files: those it
    doesn't write again (the .rrd of a run that logged Rerun) go, so that nothing in the
    folder passes for this run's; a file of the user's, kept with --force, stays."""
    scen = _long_scenario(tmp_path)
    out = tmp_path / "out"
    assert cli.main(["run", str(scen), "--out", str(out), "--no-progress",
                     "--set", "sumo.end_s=200"]) == 0
    assert (out / "long.rrd").is_file()
    (out / "notes.txt").write_text("mine")
    assert cli.main(["run", str(scen), "--out", str(out), "--no-progress", "--rerun", "off",
                     "--force", "--set", "sumo.end_s=300"]) == 0
    listed = set(json.loads((out / simulation.OWN_FILE).read_text())["files"])
    here = {p.name for p in out.iterdir()} - {simulation.OWN_FILE}
    assert not (out / "long.rrd").exists()
    assert (out / "notes.txt").read_text() == "mine"
    assert listed == here - {"notes.txt"}
    assert json.loads((out / "run_stats.json").read_text())["steps"] >= 299


@pytest.mark.sumo
def test_a_full_disk_during_a_run_is_one_message_and_no_half_written_folder(tmp_path):
    require_unshare_root("a small tmpfs disk to fill")
    scen = _long_scenario(tmp_path)
    disk = tmp_path / "disk"
    disk.mkdir()
    # a 2 MiB disk: the run starts (the free-space check is for runs' usual outputs, so it is
    # lowered here by a scenario small enough to pass it), then SUMO's FCD output fills it
    script = (f"mount -t tmpfs -o size=2m tmpfs {disk} && "
              f"SUMO_MOBILITY_MIN_FREE_BYTES=1 {sys.executable} -m sumo_mobility.cli run {scen} "
              f"--out {disk}/out --no-progress --set 'sumo.args=[\"--fcd-output\", "
              f"\"{disk}/fcd.xml\"]'; echo rc=$?; ls -A {disk}")
    run = subprocess.run(["unshare", "-m", "sh", "-c", script], capture_output=True, text=True,
                         timeout=300)
    assert "rc=0" not in run.stdout, run.stdout
    assert "Traceback" not in run.stderr, run.stderr
    listing = run.stdout.split("\n", 1)[1] if "\n" in run.stdout else ""
    assert ".out.partial" not in listing and ".out.lock" not in listing
