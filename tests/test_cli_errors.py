"""The CLI tells our errors from our bugs: one line for a SumoMobilityError, a traceback
for anything else, and a non-zero exit in both cases (docs/errors.md)."""

from __future__ import annotations

import subprocess
import sys

import pytest

from sumo_mobility import cli

#: a child process whose `iri show` command raises ``ERROR``; the CLI's handling is the same
#: for every command
PROBE = """
import sys
from sumo_mobility import cli, errors

def failing(args):
    raise {error}

cli._cmd_iri_show = failing
sys.exit(cli.main(["iri", "show", "any.net.xml"]))
"""


@pytest.mark.parametrize("error,code,traceback", [
    ("errors.SumoMobilityError('x.toml: sumo.seed must be an integer, got 1.5')",
     cli.EXIT_BAD_INPUT, False),
    ("KeyError('a bug of ours')", cli.EXIT_BUG, True),
    ("ValueError('a bug of ours, not a user error')", cli.EXIT_BUG, True),
])
def test_our_errors_are_one_line_and_bugs_keep_their_traceback(tmp_path, error, code, traceback):
    (tmp_path / "probe.py").write_text(PROBE.format(error=error))
    run = subprocess.run([sys.executable, "probe.py"], cwd=tmp_path, capture_output=True,
                         text=True, timeout=120)
    assert run.returncode == code, run.stderr
    assert ("Traceback" in run.stderr) == traceback, run.stderr
    if not traceback:
        assert run.stderr.strip() == ("sumo-mobility iri: error: x.toml: sumo.seed must be an "
                                      "integer, got 1.5")
    else:
        assert "internal error" in run.stderr and "a bug of ours" in run.stderr


WARNS = """
import sys, warnings
from sumo_mobility import cli

def warns(args):
    # as the library warns: from a module of the package (cost_runs, road_user_cost)
    warnings.warn_explicit("state 'today': 2 edge(s) outside the curves' levels 1..4 m/km "
                           "take the nearest level's values: ['1', '14']", UserWarning,
                           cli.__file__, 1)
    warnings.warn("another package's", FutureWarning)
    return 0

cli._cmd_iri_show = warns
sys.exit(cli.main(["iri", "show", "any.net.xml"]))
"""


def test_a_warning_reaches_the_user_as_one_log_line(tmp_path):
    (tmp_path / "probe.py").write_text(WARNS)
    run = subprocess.run([sys.executable, "probe.py"], cwd=tmp_path, capture_output=True,
                         text=True, timeout=120)
    assert run.returncode == cli.EXIT_OK, run.stderr
    ours, theirs = run.stderr.splitlines()
    assert ours == ("WARNING sumo_mobility: state 'today': 2 edge(s) outside the curves' levels "
                    "1..4 m/km take the nearest level's values: ['1', '14']"), run.stderr
    assert theirs.startswith("WARNING py.warnings: FutureWarning: another package's (")
    assert theirs.endswith("probe.py:10)"), run.stderr
