from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
SHARED = REPO.parent / "shared"


def workers_of(out: Path) -> list[int]:
    """The pids of batch run processes (``sumo_mobility.studies.worker``) working under ``out``."""
    found = []
    for p in Path("/proc").iterdir():
        if p.name.isdigit():
            try:
                cmd = (p / "cmdline").read_bytes().replace(b"\0", b" ").decode()
            except OSError:
                continue
            if "sumo_mobility.studies.worker" in cmd and str(out) in cmd:
                found.append(int(p.name))
    return found


@pytest.fixture(scope="session")
def paper_tables():
    from sumo_mobility.paper import tables as paper_tables
    return paper_tables.load(SHARED / "paper")


@pytest.fixture(scope="session")
def calibration(paper_tables):
    from sumo_mobility.paper import calibration
    return calibration.calibrate(paper_tables)
