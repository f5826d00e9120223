"""Open a run's .rrd in the Rerun web viewer in headless Chromium and save a screenshot.

Run: python scripts/rrd_screenshot.py out/urban_corridor/urban_corridor.rrd -o shot.png

Needs Debian's ``chromium`` (``apt-get install chromium``) and ``playwright-core`` from
npm (``npm install --prefix scripts``); ``.ci/run`` installs both.  The ``rerun`` binary
(from rerun-sdk) serves the recording and the web viewer on 127.0.0.1 only.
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


def screenshot(rrd: Path, out: Path, wait_ms: int = 15000) -> Path:
    rrd, out = Path(rrd).resolve(), Path(out).resolve()
    if not rrd.is_file():
        raise FileNotFoundError(f"{rrd}: no such recording")
    grpc, web = free_port(), free_port()
    server = subprocess.Popen([rerun_binary(), "--serve-web", "--bind", "127.0.0.1",
                               "--port", str(grpc), "--web-viewer-port", str(web), str(rrd)],
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                              start_new_session=True)
    try:
        base = f"http://127.0.0.1:{web}/"
        wait_http(base, 30)
        source = urllib.parse.quote(f"rerun+http://127.0.0.1:{grpc}/proxy", safe="")
        env = dict(os.environ, NODE_PATH=str(HERE / "node_modules"))
        subprocess.run(["node", str(HERE / "screenshot.mjs"), f"{base}?url={source}", str(out),
                        str(wait_ms)], check=True, env=env, cwd=HERE, timeout=180)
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
    ap.add_argument("--wait-ms", type=int, default=15000)
    args = ap.parse_args(argv)
    print(screenshot(Path(args.rrd), Path(args.output), args.wait_ms))
    return 0


if __name__ == "__main__":
    sys.exit(main())
