"""Paths as a run's outputs and recordings show them: never this machine's absolute paths.

A run folder, a recording or a table travels (to a colleague, into a report), so a path in
it is relative to the run folder (the files the run wrote), else relative to the scenario
file's folder, as the scenario names it, else under the user's home as ``~/...``.
"""

from __future__ import annotations

import os
from pathlib import Path


def portable_path(path, base: Path | None) -> str:
    """``path`` as a recording shows it, never as this machine's absolute path: relative to
    ``base`` (the scenario file's folder) when the two share a folder below the root
    (``../networks/x.net.xml``, as the scenario file names it), else under the user's home
    as ``~/...``, else by its name alone (where it lies on this machine tells the reader of
    a recording nothing)."""
    p = Path(os.path.abspath(os.path.expanduser(str(path))))
    if base is not None:
        b = Path(os.path.abspath(base))
        if os.path.commonpath([p, b]) != p.anchor:
            return Path(os.path.relpath(p, b)).as_posix()
    home = Path.home()
    if p == home or home in p.parents:
        return "~/" + p.relative_to(home).as_posix()
    return p.name


def portable_command(cmd: list[str], run_dir: Path, base: Path | None) -> list[str]:
    """A command line with each absolute path (or comma-separated list of them) portable:
    relative to ``run_dir`` inside it, else :func:`portable_path` against ``base``."""
    def one(part: str) -> str:
        p = Path(part)
        if p == run_dir or run_dir in p.parents:
            return Path(os.path.relpath(p, run_dir)).as_posix()
        return portable_path(p, base)

    def token(t: str) -> str:
        parts = t.split(",")
        if not all(x.startswith("/") for x in parts):
            return t
        return ",".join(one(x) for x in parts)
    return [token(t) for t in cmd]
