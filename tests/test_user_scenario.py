"""A user's own SUMO scenario, run as they wrote it: their config, their folder, real SUMO."""

import hashlib
import json
import os
import shutil
import subprocess
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
from conftest import REPO, require_unshare_root

from sumo_mobility import cli, network, scenario, simulation

pytestmark = pytest.mark.sumo

BOLOGNA = REPO.parent / "shared" / "data" / "bologna_acosta"
CORRIDOR_NET = REPO / "networks" / "urban_corridor" / "urban_corridor.net.xml"
CORRIDOR_ROUTES = REPO / "scenarios" / "urban_corridor.rou.xml"
SUMO = network.sumo_binary("sumo")


def _elements(path):
    return [(el.tag, dict(el.attrib)) for el in ET.parse(path).getroot().iter()]


def _sumo_c(cfg, tmp_path, *extra):
    """Plain ``sumo -c`` on the user's config, its statistics beside it."""
    return _sumo_c_done(_sumo_c_started(cfg, tmp_path, *extra), tmp_path)


def _sumo_c_started(cfg, tmp_path, *extra) -> subprocess.Popen:
    """``sumo -c`` started, to run on the other core beside the test's own run."""
    with open(tmp_path / "sumo_c_stderr.txt", "wb") as err:  # a file: a pipe could fill
        return subprocess.Popen([SUMO, "-c", str(cfg), "--statistic-output",
                                 str(tmp_path / "sumo_c_statistics.xml"), *extra],
                                stdout=subprocess.DEVNULL, stderr=err)


def _sumo_c_done(proc: subprocess.Popen, tmp_path) -> dict:
    """The statistics of a ``sumo -c`` started by :func:`_sumo_c_started`, once it ended."""
    try:
        proc.wait(timeout=600)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    err = (tmp_path / "sumo_c_stderr.txt").read_text(errors="replace")
    assert proc.returncode == 0, err[-2000:]
    root = ET.parse(tmp_path / "sumo_c_statistics.xml").getroot()
    return {"inserted": int(root.find("vehicles").get("inserted")),
            "teleports": int(root.find("teleports").get("total"))}


def _plain_run(cfg, out, name="mine"):
    toml = out.parent / f"{name}.toml"
    toml.write_text(f'name = "{name}"\n[sumo]\nconfig = "{cfg}"\n[iri]\ndefault_m_per_km = 1.0\n'
                    '[rerun]\nmode = "off"\n')
    s = scenario.load(toml)
    assert not s.explicit  # nothing of SUMO's set by the scenario: the config governs
    return simulation.run(scenario.with_changes(s, controller=False), out)


@pytest.mark.slow
def test_bologna_plain_is_sumo_c_exactly(tmp_path):
    copy = tmp_path / "copy"
    shutil.copytree(BOLOGNA, copy)
    os.chmod(copy, 0o755)
    for f in copy.iterdir():
        os.chmod(f, 0o644)
    sumo_c = _sumo_c_started(copy / "run.sumocfg", tmp_path)  # beside ours: 2 cores
    try:
        r = _plain_run(BOLOGNA / "run.sumocfg", tmp_path / "ours")
    except BaseException:
        sumo_c.kill()
        sumo_c.wait()
        raise
    ref = _sumo_c_done(sumo_c, tmp_path)
    assert r.stats["departed"] == ref["inserted"] > 8000
    assert r.stats["teleports"] == ref["teleports"]
    ours, theirs = tmp_path / "ours" / "tripinfos.xml", copy / "tripinfos.xml"
    assert _elements(ours) == _elements(theirs)
    assert r.stats["arrived"] == sum(1 for t, _ in _elements(theirs) if t == "tripinfo")
    # the detectors ran too: their output is in the run folder, under the user's name
    assert _elements(tmp_path / "ours" / "e1_output.xml") == _elements(copy / "e1_output.xml")


UNUSUAL = """<configuration>
    <input>
        <net-file value="{net}"/>
        <route-files value="{routes}"/>
        <additional-files value="meandata.add.xml"/>
    </input>
    <time><begin value="120"/><end value="1500"/><step-length value="0.5"/></time>
    <processing><time-to-teleport value="-1"/><scale value="0.5"/></processing>
    <random_number><seed value="121294"/></random_number>
    <output>
        <tripinfo-output value="trips_of_mine.xml"/>
        <fcd-output value="out/fcd.xml"/>
    </output>
</configuration>
"""
MEANDATA = '<additional><edgeData id="m" period="300" file="edges_of_mine.xml"/></additional>'


def _user_folder(tmp_path):
    user = tmp_path / "user"
    (user / "out").mkdir(parents=True)
    shutil.copy(CORRIDOR_NET, user / "net.net.xml")
    shutil.copy(CORRIDOR_ROUTES, user / "routes.rou.xml")
    (user / "meandata.add.xml").write_text(MEANDATA)
    (user / "unusual.sumocfg").write_text(UNUSUAL.format(net="net.net.xml",
                                                         routes="routes.rou.xml"))
    return user


def _hashes(folder):
    return {p.relative_to(folder): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(folder.rglob("*")) if p.is_file()}


def test_an_unusual_config_is_run_as_it_is_and_its_folder_left_alone(tmp_path):
    user = _user_folder(tmp_path)
    ref_dir = tmp_path / "ref"
    shutil.copytree(user, ref_dir)
    ref = _sumo_c(ref_dir / "unusual.sumocfg", tmp_path)
    before = _hashes(user)
    r = _plain_run(user / "unusual.sumocfg", tmp_path / "run")
    assert _hashes(user) == before  # nothing written beside the user's files
    assert r.stats["departed"] == ref["inserted"] and r.stats["teleports"] == ref["teleports"]
    out = tmp_path / "run"
    assert _elements(out / "trips_of_mine.xml") == _elements(ref_dir / "trips_of_mine.xml")
    assert _elements(out / "edges_of_mine.xml") == _elements(ref_dir / "edges_of_mine.xml")
    assert (out / "out" / "fcd.xml").is_file() or (out / "fcd.xml").is_file()
    st = json.loads((out / "run_stats.json").read_text())
    opts = st["sumo_options"]
    assert (opts["seed"], opts["scale"], opts["time-to-teleport"], opts["step-length"]) == \
        ("121294", "0.5", "-1", "0.5")
    assert st["sumo_command"][:2] == ["sumo", "-c"] and "--seed" not in st["sumo_command"]
    assert not any(t.startswith("/") for t in st["sumo_command"])  # relative to the run folder
    assert isinstance(st["sumo_warnings"], int) and (out / "sumo_log.txt").is_file()
    # SUMO's outputs and log name the folder they are in, not the one the run worked in
    named = [f for f in out.rglob("*") if f.suffix == ".xml" and b"<!--" in f.read_bytes()]
    assert len(named) >= 3
    for f in named + [out / "sumo_log.txt"]:
        text = f.read_text()
        assert ".partial-" not in text, f
    assert f'value="{out / "trips_of_mine.xml"}"/>' in (out / "trips_of_mine.xml").read_text()


def test_the_final_folder_is_named_in_an_xml_header_in_place(tmp_path):
    """Only the header's lines naming the work folder change, padded to their length: the
    body's bytes and the file's size stay, and a value naming another folder is left
    alone."""
    from sumo_mobility.simulation import run_folder
    work, final = tmp_path / ".run.partial-abc123", tmp_path / "run"
    work.mkdir()
    head = (f'<?xml version="1.0"?>\n<!-- generated by SUMO\n<c>\n'
            f'    <tripinfo-output value="{work}/t.xml"/>\n'
            f'    <additional-files value="{work}/a.xml,{work}/b.xml"/>\n'
            f'    <net-file value="/elsewhere/n.xml"/>\n</c>\n-->\n')
    body = "<tripinfos>\n" + '  <tripinfo id="x" note="' + str(work) + '"/>\n' * 2000 \
        + "</tripinfos>\n"
    path = work / "t.xml"
    path.write_text(head + body)
    (work / "sumo_log.txt").write_text(f"Loading additional-files from '{work}/a.xml'\n")
    run_folder.name_final_folder(work, final)
    text = path.read_text()
    assert len(text) == len(head + body) and text.endswith(body)  # the body untouched
    assert f'value="{final}/t.xml"/> ' in text  # the padding at the line's end
    assert f'value="{final}/a.xml,{final}/b.xml"/>' in text
    assert 'value="/elsewhere/n.xml"/>' in text and str(work) not in text[:len(head)]
    ET.fromstring(text.encode())  # still XML
    assert (work / "sumo_log.txt").read_text() == f"Loading additional-files from '{final}/a.xml'\n"


def test_scenario_and_sumo_args_set_options_over_the_config(tmp_path):
    user = _user_folder(tmp_path)
    toml = tmp_path / "s.toml"
    toml.write_text(f'[sumo]\nconfig = "{user / "unusual.sumocfg"}"\nseed = 5\nend_s = 600\n'
                    'args = ["--seed", "7", "--time-to-teleport", "100"]\n'
                    '[iri]\ndefault_m_per_km = 1.0\n[rerun]\nmode = "off"\n')
    r = simulation.run(scenario.load(toml), tmp_path / "out")
    opts = r.stats["sumo_options"]
    assert (opts["seed"], opts["time-to-teleport"], opts["end"]) == ("7", "100", "600.0")
    assert r.stats["sumo_command"].count("--seed") == 1


def test_a_run_from_a_read_only_mount_writes_nothing_there(tmp_path):
    require_unshare_root("a read-only bind mount")
    user = _user_folder(tmp_path)
    toml = user / "scenario.toml"
    toml.write_text('name = "ro"\n[sumo]\nconfig = "unusual.sumocfg"\nend_s = 600\n'
                    '[iri]\ndefault_m_per_km = 1.0\n[rerun]\nmode = "off"\n')
    before = _hashes(user)
    out = tmp_path / "out"
    script = (f"mount --bind {user} {user} && mount -o remount,ro,bind {user} {user} && "
              f"touch {user}/probe 2>/dev/null && echo WRITABLE; "
              f"sumo-mobility run {toml} --out {out} --no-progress")
    run = subprocess.run(["unshare", "-m", "sh", "-c", script], capture_output=True, text=True,
                         timeout=300)
    assert "WRITABLE" not in run.stdout, "the bind mount is not read-only"
    assert run.returncode == 0, run.stderr
    assert _hashes(user) == before
    assert (out / "edges_of_mine.xml").is_file() and (out / "sumo_log.txt").is_file()


@pytest.mark.parametrize("bad,quoted", [('<scale value="lots"/>', "lots"),
                                       ('<no-such-option value="1"/>', "no-such-option")])
def test_a_config_with_an_invalid_option_quotes_sumo_and_names_the_file(tmp_path, capsys, bad,
                                                                         quoted):
    user = _user_folder(tmp_path)
    cfg = user / "unusual.sumocfg"
    cfg.write_text(cfg.read_text().replace('<scale value="0.5"/>', bad))
    toml = tmp_path / "s.toml"
    toml.write_text(f'[sumo]\nconfig = "{cfg}"\n[iri]\ndefault_m_per_km = 1.0\n'
                    '[rerun]\nmode = "off"\n')
    assert cli.main(["run", str(toml), "--out", str(tmp_path / "o"), "--no-progress"]) != 0
    err = capsys.readouterr().err
    assert "unusual.sumocfg" in err and quoted in err and "Traceback" not in err


def test_a_failed_run_leaves_nothing_half_written_and_the_previous_results_intact(tmp_path):
    user = _user_folder(tmp_path)
    toml = tmp_path / "s.toml"
    toml.write_text(f'[sumo]\nconfig = "{user / "unusual.sumocfg"}"\nend_s = 300\n'
                    '[iri]\ndefault_m_per_km = 1.0\n[rerun]\nmode = "off"\n')
    out = tmp_path / "out"
    simulation.run(scenario.load(toml), out)
    before = _hashes(out)
    # the same scenario with a vType parameter that is not a number fails at the first
    # departure, after SUMO has started writing its outputs
    routes = user / "routes.rou.xml"
    routes.write_text(routes.read_text().replace(
        'maxSpeed="50" sigma="0.5"/>', 'maxSpeed="50" sigma="0.5"><param key="mass_kg" '
        'value="heavy"/></vType>', 1))
    with pytest.raises(simulation.SimulationError, match="mass_kg='heavy'"):
        simulation.run(scenario.load(toml, [("vehicle.preset", "physical")]), out)
    after = _hashes(out)
    record = after.pop(Path(simulation.FAILED_FILE))  # and a clearly named record of it
    assert after == before and record
    assert "mass_kg='heavy'" in (out / simulation.FAILED_FILE).read_text()
    assert [p.name for p in tmp_path.iterdir() if ".partial-" in p.name] == []
    # the next good run replaces its own files and clears the record
    routes.write_text(routes.read_text().replace('<param key="mass_kg" value="heavy"/>', ''))
    simulation.run(scenario.load(toml, [("vehicle.preset", "physical")]), out)
    assert not (out / simulation.FAILED_FILE).exists()


def test_the_recorded_command_is_relative_to_the_run_folder_from_a_relative_out(tmp_path,
                                                                                 monkeypatch):
    user = _user_folder(tmp_path)
    (tmp_path / "s.toml").write_text(f'[sumo]\nconfig = "{user / "unusual.sumocfg"}"\n'
                                     'end_s = 300\n[iri]\ndefault_m_per_km = 1.0\n')
    monkeypatch.chdir(tmp_path)
    assert cli.main(["run", "s.toml", "--out", "rel", "--no-progress", "--rerun", "off"]) == 0
    cmd = json.loads((tmp_path / "rel" / "run_stats.json").read_text())["sumo_command"]
    assert cmd[cmd.index("--log") + 1] == "sumo_log.txt"
    assert cmd[cmd.index("--tripinfo-output") + 1] == "trips_of_mine.xml"


COLOGNE = REPO.parent / "shared" / "data" / "resco_cologne3"
REROUTING = ("--device.rerouting.probability", "0.5", "--device.rerouting.period", "60")


def _trips(path) -> dict:
    return {t.get("id"): (t.get("duration"), t.get("routeLength"), t.get("rerouteNo"))
            for t in ET.parse(path).getroot().iter("tripinfo")}


def test_a_scenarios_own_probabilistic_devices_go_to_the_vehicles_plain_sumo_gives_them(
        tmp_path):
    """With ``output.trips`` every vehicle gets SUMO's emissions device (the trips' fuel),
    deterministically: drawn by probability, it shifted SUMO's equipment random numbers,
    and the user's own rerouting device (probability 0.5) went to other vehicles.  Now the
    physical mode at the reference IRI drives every trip of the real Cologne scenario as
    plain ``sumo -c`` does, reroutes included."""
    ref = tmp_path / "plain_trips.xml"
    subprocess.run([SUMO, "-c", str(COLOGNE / "cologne3.sumocfg"), "--seed", "42", *REROUTING,
                    "--tripinfo-output", str(ref)], check=True, capture_output=True,
                   timeout=600)
    toml = tmp_path / "cologne.toml"
    toml.write_text(f'name = "cologne"\n[sumo]\nconfig = "{COLOGNE / "cologne3.sumocfg"}"\n'
                    f'seed = 42\nargs = {list(REROUTING)!r}\n[vehicle]\npreset = "physical"\n'
                    '[output]\ntrips = true\n[iri]\nuniform_m_per_km = 1.0\n'
                    '[rerun]\nmode = "off"\n')
    simulation.run(scenario.load(toml), tmp_path / "ours")
    plain, ours = _trips(ref), _trips(tmp_path / "ours" / "tripinfo.xml")
    assert len(plain) > 2500
    assert sum(1 for *_, n in plain.values() if n not in (None, "0")) > 50  # reroutes happen
    assert {k: ours.get(k) for k in plain} == plain
