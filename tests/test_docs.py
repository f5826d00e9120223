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
        if command not in _done:
            _done[command] = subprocess.run(["bash", "-o", "pipefail", "-c", command],
                                            cwd=checkout, env=env, capture_output=True,
                                            text=True, timeout=300)
        _check(f"$ {command}", _done[command])


def test_every_block_is_run_or_says_why_not():
    blocks = _blocks()
    assert blocks, "no bash or python blocks found"
    for b in blocks:
        lang, body, why = b.values
        assert why is None or why.strip(), f"{b.id}: a not-run mark must say why"
        assert body.strip(), f"{b.id}: an empty block"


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
    """A ``sumo_mobility/…py`` file the docs name exists, and a ``sumo_mobility.x.y`` they
    name imports; an old path (``sumo_mobility.batch``) only where the line says it is old."""
    import importlib

    moved, bad = _moved(), []
    for n, line in enumerate(doc.read_text().splitlines(), 1):
        for span in CODE_SPAN.findall(line):
            for path in re.findall(r"sumo_mobility/[\w/]+\.(?:py|json)", span):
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
                              f"listed but gone: {sorted(listed - actual)}")
