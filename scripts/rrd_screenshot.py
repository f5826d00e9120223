"""Open a run's .rrd in the Rerun web viewer in headless Chromium and save a screenshot.

Run: python scripts/rrd_screenshot.py out/urban_corridor/urban_corridor.rrd -o shot.png

Needs Debian's ``chromium`` (``apt-get install chromium``; or ``CHROMIUM_PATH``), ``node``
and ``playwright-core`` from npm (``npm install --prefix scripts``); ``.ci/run`` installs
them, and :func:`missing_tools` says which are missing.  The ``rerun`` binary (from
rerun-sdk) serves the recording and the web viewer on 127.0.0.1 only.

The viewer follows the recording to its end (a proxy source plays in "following" mode), so
the picture shows the run's last logged time; the default layout's time series span the
whole run.
"""

from __future__ import annotations

import argparse
import os
import shutil
import signal
import socket
import subprocess
import sys
import time
import urllib.parse
import urllib.request
from pathlib import Path

HERE = Path(__file__).resolve().parent


def chromium_path() -> str | None:
    """The chromium the screenshot drives: ``CHROMIUM_PATH``, else ``chromium`` on PATH."""
    exe = os.environ.get("CHROMIUM_PATH") or shutil.which("chromium") \
        or shutil.which("chromium-browser")
    return exe if exe and os.access(exe, os.X_OK) else None


def missing_tools() -> list[str]:
    """What this script needs and does not find, each with how to get it (empty: all there)."""
    missing = []
    if chromium_path() is None:
        missing.append("chromium (apt-get install chromium, or set CHROMIUM_PATH)")
    if shutil.which("node") is None:
        missing.append("node (apt-get install nodejs)")
    if not (HERE / "node_modules" / "playwright-core").is_dir():
        missing.append("playwright-core in scripts/node_modules (npm install --prefix scripts)")
    return missing


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def rerun_binary() -> str:
    exe = Path(sys.executable).parent / "rerun"
    return str(exe) if exe.exists() else (shutil.which("rerun") or "rerun")


def wait_http(url: str, timeout_s: float) -> None:
    end = time.monotonic() + timeout_s
    while time.monotonic() < end:
        try:
            with urllib.request.urlopen(url, timeout=2):
                return
        except OSError:
            time.sleep(0.3)
    raise TimeoutError(f"the web viewer did not answer at {url} within {timeout_s:g} s")


def screenshot(rrd: Path, out: Path, wait_ms: int = 15000, max_wait_ms: int = 90000) -> Path:
    """Shoot ``rrd`` as the web viewer shows it: after ``wait_ms``, once two shots 2 s apart
    are the same picture (the viewer has taken the whole recording in), or at ``max_wait_ms``."""
    rrd, out = Path(rrd).resolve(), Path(out).resolve()
    if not rrd.is_file():
        raise FileNotFoundError(f"{rrd}: no such recording")
    missing = missing_tools()
    if missing:
        raise RuntimeError("a screenshot needs " + "; ".join(missing))
    grpc, web = free_port(), free_port()
    server = subprocess.Popen([rerun_binary(), "--serve-web", "--bind", "127.0.0.1",
                               "--port", str(grpc), "--web-viewer-port", str(web), str(rrd)],
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                              start_new_session=True)
    try:
        base = f"http://127.0.0.1:{web}/"
        wait_http(base, 30)
        source = urllib.parse.quote(f"rerun+http://127.0.0.1:{grpc}/proxy", safe="")
        env = dict(os.environ, NODE_PATH=str(HERE / "node_modules"),
                   CHROMIUM_PATH=chromium_path())
        subprocess.run(["node", str(HERE / "screenshot.mjs"), f"{base}?url={source}", str(out),
                        str(wait_ms), str(max_wait_ms)], check=True, env=env, cwd=HERE,
                       timeout=max(wait_ms, max_wait_ms) / 1000 + 90)
    finally:
        # `rerun` may be a launcher that starts the real binary as a child: end the group
        os.killpg(server.pid, signal.SIGTERM)
        try:
            server.wait(10)
        except subprocess.TimeoutExpired:
            os.killpg(server.pid, signal.SIGKILL)
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("rrd")
    ap.add_argument("-o", "--output", required=True)
    ap.add_argument("--wait-ms", type=int, default=15000,
                    help="wait this long after the page loaded before the first shot")
    ap.add_argument("--max-wait-ms", type=int, default=90000,
                    help="shoot at the latest this long after load, even if the page still "
                         "changes")
    args = ap.parse_args(argv)
    print(screenshot(Path(args.rrd), Path(args.output), args.wait_ms, args.max_wait_ms))
    return 0


if __name__ == "__main__":
    sys.exit(main())
