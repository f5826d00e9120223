"""The commands and snippets the docs show, run as shown; and the docs' links and paths.

Every fenced ```bash and ```python block of README.md and docs/*.md is run, in a folder of
its own that looks like a checkout (``scenarios/``, ``networks/``, ``examples/`` linked in,
``../shared`` beside it), so that nothing lands in the repository's ``out/``:

- a bash block line by line, each line through ``bash -c`` (a line ending in ``\\`` goes on
  to the next); a line the docs show twice is run once;
- a python block as one script in a fresh interpreter (libsumo is one simulation per
  process), with the old module paths' deprecation warnings as errors;
- ``python -m pip install -e … && `` in front of a command is dropped: the suite runs in the
  installed package already, and reinstalling from inside a test would change the
  environment of every other test running.

A block that is too slow for the suite, or needs a viewer, a GUI, a cluster or your own files,
has ``<!-- not-run: why -->`` on the line just before it; its test skips with that reason.
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import REPO

DOCS = [REPO / "README.md"] + sorted((REPO / "docs").glob("*.md"))
#: what the docs' commands find beside them, as in a checkout
CHECKOUT = ("scenarios", "networks", "examples")

BLOCK = re.compile(r"^(?P<indent>[ \t]*)```(?P<lang>bash|python)[ \t]*\n(?P<body>.*?)^(?P=indent)```[ \t]*$",
                   re.S | re.M)
NOT_RUN = re.compile(r"<!--\s*not-run:\s*(?P<why>.*?)\s*-->\s*$")
INSTALL = re.compile(r"^python -m pip install -e \S+ && ")


def _blocks():
    found = []
    for doc in DOCS:
        text = doc.read_text()
        for m in BLOCK.finditer(text):
            line = text.count("\n", 0, m.start()) + 1
            before = text[:m.start()].rstrip("\n").rsplit("\n", 1)[-1]
            why = NOT_RUN.search(before)
            body = "\n".join(row[len(m["indent"]):] for row in m["body"].splitlines())
            found.append(pytest.param(m["lang"], body, why["why"] if why else None,
                                      id=f"{doc.relative_to(REPO)}:{line}"))
    return found


def _commands(body: str) -> list[str]:
    """The shell commands of a bash block: comment lines dropped, continuations joined."""
    out, pending = [], ""
    for row in body.splitlines():
        if not pending and (not row.strip() or row.lstrip().startswith("#")):
            continue
        if row.rstrip().endswith("\\"):
            pending += row.rstrip()[:-1] + " "
            continue
        out.append((pending + row).strip())
        pending = ""
    return out


@pytest.fixture(scope="module")
def checkout(tmp_path_factory):
    """A folder laid out as the docs assume: ``main/`` with the shipped inputs, ``shared/``
    beside it."""
    root = tmp_path_factory.mktemp("docs")
    main = root / "main"
    main.mkdir()
    for name in CHECKOUT:
        (main / name).symlink_to(REPO / name)
    if (REPO.parent / "shared").exists():
        (root / "shared").symlink_to(REPO.parent / "shared")
    return main


@pytest.fixture(scope="module")
def env():
    e = dict(os.environ, MPLBACKEND="Agg")
    # the interpreter running the tests, and the sumo-mobility installed with it
    e["PATH"] = os.pathsep.join([str(Path(sys.executable).parent), e.get("PATH", "")])
    return e


_done: dict[str, subprocess.CompletedProcess] = {}


def _run(command: str, checkout: Path, env: dict) -> subprocess.CompletedProcess:
    """A shell command of the docs, run once per session however often the docs show it."""
    if command not in _done:
        _done[command] = subprocess.run(["bash", "-o", "pipefail", "-c", command],
                                        cwd=checkout, env=env, capture_output=True, text=True,
                                        timeout=300)
    return _done[command]


def _check(what: str, p: subprocess.CompletedProcess) -> None:
    assert p.returncode == 0, (f"{what}\nexit {p.returncode}\n--- stdout\n{p.stdout[-3000:]}"
                               f"\n--- stderr\n{p.stderr[-3000:]}")


@pytest.mark.sumo
@pytest.mark.parametrize("lang,body,not_run", _blocks())
def test_the_docs_commands_run_as_shown(lang, body, not_run, checkout, env):
    if not_run is not None:
        pytest.skip(f"marked not-run: {not_run}")
    if lang == "python":
        p = subprocess.run([sys.executable, "-W", "error:sumo_mobility.:DeprecationWarning",
                            "-c", body], cwd=checkout, env=env, capture_output=True, text=True,
                           timeout=300)
        _check(f"python block:\n{body}", p)
        return
    for command in _commands(body):
        command = INSTALL.sub("", command)
        _check(f"$ {command}", _run(command, checkout, env))


def test_every_block_is_run_or_says_why_not():
    blocks = _blocks()
    assert blocks, "no bash or python blocks found"
    for b in blocks:
        lang, body, why = b.values
        assert why is None or why.strip(), f"{b.id}: a not-run mark must say why"
        assert body.strip(), f"{b.id}: an empty block"


# -- the numbers next to the commands ---------------------------------------------------------

#: a corridor's row as `sumo-mobility run` prints it: corridor, count, length_m,
#: iri_mean_m_per_km, mean_s, median_s, p85_s, p95_s, mean_speed_m_s
CORRIDOR_ROW = re.compile(r"^\s*(?P<corridor>[a-z]\w*)\s+(?P<count>\d+)\s+[\d.]+\s+(?P<iri>[\d.]+)"
                          r"\s+(?P<mean>[\d.]+)\s+(?P<median>[\d.]+)\s+(?P<p85>[\d.]+)"
                          r"\s+(?P<p95>[\d.]+)\s+[\d.]+\s*$", re.M)


def _table(doc: Path, header: str) -> list[list[str]]:
    """The body rows of the Markdown table of ``doc`` whose header row starts with ``header``."""
    lines = doc.read_text().splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith(header))
    rows = []
    for line in lines[start + 2:]:
        if not line.startswith("|"):
            break
        rows.append([cell.strip() for cell in line.strip().strip("|").split("|")])
    return rows


def _printed(command: str, checkout: Path, env: dict) -> dict:
    p = _run(command, checkout, env)
    _check(f"$ {command}", p)
    return {m["corridor"]: m for m in CORRIDOR_ROW.finditer(p.stdout)}


def _one(x: str) -> str:
    return f"{float(x):.1f}"


@pytest.mark.sumo
def test_the_corridor_tables_are_what_their_commands_print(checkout, env):
    """docs/results.md's urban-corridor table and the README's summary of it, cell by cell
    against the runs of the commands shown with them."""
    run = None
    for cells in _table(REPO / "docs" / "results.md", "| run | corridor | IRI |"):
        run = cells[0].strip("`") or run
        got = _printed(f"sumo-mobility run scenarios/{run}", checkout, env)[cells[1]]
        assert cells[2:] == [got["iri"], got["count"], *map(_one, (got["mean"], got["median"],
                                                                    got["p85"], got["p95"]))], run
    for cells in _table(REPO / "README.md", "| run | main_eastbound | main_westbound |"):
        got = _printed(f"sumo-mobility run scenarios/{cells[0].strip('`')}", checkout, env)
        assert cells[1:] == [_one(got["main_eastbound"]["mean"]),
                             _one(got["main_westbound"]["mean"])], cells[0]
    main = _run("sumo-mobility run scenarios/urban_corridor.toml", checkout, env).stdout
    assert "vehicles departed 2571, arrived 2571" in main and "collisions 0, teleports 0" in main


@pytest.mark.sumo
def test_the_papers_experiment_table_is_what_its_command_prints(checkout, env):
    """docs/results.md's 1000 m table against `sumo-mobility run scenarios/paper_1000m.toml`."""
    out = _run("sumo-mobility run scenarios/paper_1000m.toml", checkout, env)
    _check("paper_1000m", out)
    printed = {}
    for m in re.finditer(r"^\s*iri(?P<iri>[\d.]+)_fy(?P<fy>\d+)\s+paper\s+[\d.]+\s+[\d.]+"
                         r"\s+(?P<sumo>[\d.]+)\s+(?P<model>[\d.]+)\s+-?[\d.]+"
                         r"\s+(?P<paper>[\d.]+)\s+(?P<text>[\d.]+)\s*$", out.stdout, re.M):
        printed[(m["iri"], m["fy"])] = m
    rows = _table(REPO / "docs" / "results.md", "| IRI | pedal [N] | SUMO [s] |")
    assert len(rows) == len(printed) == 12
    for iri, fy, sumo, model, paper, text in rows:
        got = printed[(iri, fy)]
        assert (sumo, model) == (got["sumo"], got["model"]), (iri, fy)
        assert float(paper) == float(got["paper"]), (iri, fy)
        # the text column is empty where the paper's text agrees with its table
        assert float(text or paper) == float(got["text"]), (iri, fy)


# -- links and paths -----------------------------------------------------------------------

LINK = re.compile(r"\]\((?P<target>[^)\s]+)\)")
HEADING = re.compile(r"^#{1,6}\s+(?P<title>.+?)\s*$", re.M)
CODE_SPAN = re.compile(r"`([^`]+)`")
#: files other work generates; a link to one is checked once it exists
MADE_ELSEWHERE = {"docs/scenario-reference.md", "CHANGELOG.md"}


def _anchor(title: str) -> str:
    """GitHub's anchor of a heading."""
    title = title.replace("`", "").strip().lower()
    title = re.sub(r"[^\w\- ]", "", title)
    return title.replace(" ", "-")


def _outside_code(text: str) -> str:
    return re.sub(r"^```.*?^```", "", text, flags=re.S | re.M)


@pytest.mark.parametrize("doc", DOCS, ids=lambda d: str(d.relative_to(REPO)))
def test_every_link_leads_somewhere(doc):
    text = _outside_code(doc.read_text())
    bad = []
    for m in LINK.finditer(text):
        target = m["target"]
        if re.match(r"[a-z]+:", target):
            continue  # https:, mailto:
        path, _, anchor = target.partition("#")
        dest = (doc.parent / path).resolve() if path else doc
        rel = str(dest.relative_to(REPO)) if dest.is_relative_to(REPO) else str(dest)
        if not dest.exists():
            if rel not in MADE_ELSEWHERE:
                bad.append(f"{target}: no such file")
            continue
        if anchor and dest.suffix == ".md":
            anchors = {_anchor(h) for h in HEADING.findall(_outside_code(dest.read_text()))}
            if anchor not in anchors:
                bad.append(f"{target}: no heading #{anchor} in {rel}")
    assert not bad, f"{doc.relative_to(REPO)}:\n" + "\n".join(bad)


def _moved() -> dict:
    from sumo_mobility._moved import MOVED
    return MOVED


@pytest.mark.parametrize("doc", DOCS, ids=lambda d: str(d.relative_to(REPO)))
def test_module_paths_in_the_docs_are_todays(doc):
    """A file of ours the docs name (``sumo_mobility/…py``, ``tests/…``, ``bench/…``) exists, and a ``sumo_mobility.x.y`` they
    name imports; an old path (``sumo_mobility.batch``) only where the line says it is old."""
    import importlib

    moved, bad = _moved(), []
    for n, line in enumerate(doc.read_text().splitlines(), 1):
        for span in CODE_SPAN.findall(line):
            for path in re.findall(r"\b(?:sumo_mobility|tests|bench|scripts|examples|networks)/"
                                   r"[\w/.-]+\.(?:py|json|mjs)\b", span):
                if not (REPO / path).exists():
                    bad.append(f"line {n}: {path} does not exist")
            for dotted in re.findall(r"\bsumo_mobility(?:\.\w+)+", span):
                parts = dotted.split(".")
                if parts[1] in moved:
                    if not re.search(r"\bold\b|deprecat", line, re.I):
                        bad.append(f"line {n}: {dotted} is an old path: "
                                   f"sumo_mobility.{moved[parts[1]]}")
                    continue
                obj, i = None, len(parts)
                while i > 0:  # the longest importable prefix, then attributes
                    try:
                        obj = importlib.import_module(".".join(parts[:i]))
                        break
                    except ImportError:
                        i -= 1
                try:
                    for attr in parts[i:]:
                        obj = getattr(obj, attr)
                except AttributeError:
                    bad.append(f"line {n}: {dotted} does not resolve")
    assert not bad, f"{doc.relative_to(REPO)}:\n" + "\n".join(bad)


def test_the_controllers_stages_are_its_methods():
    """docs/controller.md names the controller's stages by method: each one exists."""
    from sumo_mobility.simulation.controller import Controller

    named = set(re.findall(r"`Controller\.(\w+)`", (REPO / "docs" / "controller.md").read_text()))
    assert named, "docs/controller.md names no Controller methods"
    missing = sorted(name for name in named if not callable(getattr(Controller, name, None)))
    assert not missing, f"docs/controller.md names Controller methods that don't exist: {missing}"


def test_the_architecture_lists_every_module_and_no_other():
    """docs/architecture.md's tree against ``find sumo_mobility -name '*.py'``."""
    text = (REPO / "docs" / "architecture.md").read_text()
    tree = text.split("## Every module", 1)[1]
    listed, stack = set(), []
    for m in re.finditer(r"^(?P<indent> *)- `(?P<name>[^`]+)`", tree, re.M):
        depth = len(m["indent"]) // 2
        name = m["name"]
        del stack[depth:]
        if name.endswith("/"):
            stack.append(name.rstrip("/"))
            listed.add("/".join(stack) + "/__init__.py")
        else:
            listed.add("/".join(stack + [name]))
    actual = {str(p.relative_to(REPO)) for p in (REPO / "sumo_mobility").rglob("*.py")}
    assert listed == actual, (f"missing from docs/architecture.md: {sorted(actual - listed)}; "
                              f"listed but gone: {sorted(listed - actual)} (its 'Every module' "
                              f"list has one line per module: the first sentence of its "
                              f"docstring)")
