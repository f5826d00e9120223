"""The suite's own helpers (tests/conftest.py): a missing tool skips on a newcomer's machine and
fails under CI; waits end on their condition; every test lands in a tier."""

import subprocess
import sys
import time

import pytest
from conftest import HEAVY, require_tool, skip_or_fail, wait_until

MISSING = "no-such-program-sumo-mobility-test"


def test_a_missing_tool_skips_with_the_reason_outside_ci(monkeypatch):
    monkeypatch.delenv("CI", raising=False)
    with pytest.raises(pytest.skip.Exception, match=rf"needs {MISSING} \(to draw\)"):
        require_tool(MISSING, "to draw")


def test_a_missing_tool_fails_under_ci(monkeypatch):
    monkeypatch.setenv("CI", "true")
    with pytest.raises(pytest.fail.Exception, match=rf"needs {MISSING} \(to draw\).*\.ci/run"):
        require_tool(MISSING, "to draw")
    with pytest.raises(pytest.fail.Exception, match="no display"):
        skip_or_fail("no display")


def test_a_tool_that_is_there_is_its_path(monkeypatch):
    monkeypatch.setenv("CI", "true")
    assert require_tool("sh", "to run scripts").endswith("/sh")


def test_wait_until_returns_as_soon_as_the_condition_holds():
    t0 = time.monotonic()
    calls = []
    assert wait_until(lambda: calls.append(1) or (len(calls) >= 3 and "done"), 300, "three") \
        == "done"
    assert len(calls) == 3 and time.monotonic() - t0 < 60


def test_wait_until_fails_naming_what_it_waited_for():
    with pytest.raises(pytest.fail.Exception, match=r"not within 0.1 s: Godot"):
        wait_until(lambda: False, 0.1, "Godot")


def test_wait_until_fails_at_once_when_the_process_ends_first():
    proc = subprocess.Popen([sys.executable, "-c", "import sys; sys.exit('gone')"],
                            stderr=subprocess.PIPE, text=True)
    t0 = time.monotonic()
    with pytest.raises(pytest.fail.Exception, match=r"(?s)status 1\) before the file.*gone"):
        wait_until(lambda: False, 300, "the file", proc)
    assert time.monotonic() - t0 < 60  # not the bound


def test_every_test_is_in_a_tier(request):
    """The quick tier is what carries none of the heavy markers."""
    session = request.session
    for item in session.items:
        heavy = [m for m in HEAVY if item.get_closest_marker(m)]
        assert bool(heavy) != bool(item.get_closest_marker("quick")), item.nodeid
