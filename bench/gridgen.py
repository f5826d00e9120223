"""Generated urban grid scenarios for the benchmarks: signalised junctions, random trips."""

from __future__ import annotations

import random
import shutil
import subprocess
from pathlib import Path

import sumolib


def netgenerate_binary() -> str:
    import sumo
    exe = Path(sumo.SUMO_HOME) / "bin" / "netgenerate"
    return str(exe) if exe.exists() else shutil.which("netgenerate")


def make_grid(out_dir: Path, junctions: int, length_m: float = 200.0, lanes: int = 2,
              vehicles_per_hour: float = 3600.0, end_s: float = 3600.0, seed: int = 1,
              n_flows: int = 60) -> Path:
    """Write a grid network with traffic lights and ``n_flows`` random origin-destination
    flows; return the .sumocfg."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    net = out_dir / "grid.net.xml"
    subprocess.run([netgenerate_binary(), "--grid", f"--grid.number={junctions}",
                    f"--grid.length={length_m}", f"--default.lanenumber={lanes}",
                    "--default-junction-type=traffic_light", "--no-turnarounds=true",
                    f"--seed={seed}", "-o", str(net)], check=True, capture_output=True)
    edges = [e.getID() for e in sumolib.net.readNet(str(net)).getEdges()
             if not e.getID().startswith(":")]
    rng = random.Random(seed)
    with open(out_dir / "grid.rou.xml", "w") as f:
        f.write('<routes>\n  <vType id="car" maxSpeed="20"/>\n')
        for i in range(n_flows):
            a, b = rng.sample(edges, 2)
            f.write(f'  <flow id="f{i}" type="car" begin="0" end="{end_s}" from="{a}" to="{b}" '
                    f'vehsPerHour="{vehicles_per_hour / n_flows:.3f}" departLane="best" '
                    f'departSpeed="max"/>\n')
        f.write("</routes>\n")
    cfg = out_dir / "grid.sumocfg"
    cfg.write_text(f"""<configuration>
  <input><net-file value="grid.net.xml"/><route-files value="grid.rou.xml"/></input>
  <time><begin value="0"/><end value="{end_s}"/><step-length value="1"/></time>
  <processing><ignore-route-errors value="true"/><time-to-teleport value="300"/></processing>
  <report><no-step-log value="true"/><no-warnings value="true"/>
    <duration-log.disable value="true"/></report>
  <random_number><seed value="{seed}"/></random_number>
</configuration>
""")
    return cfg
