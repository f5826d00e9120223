from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
SHARED = REPO.parent / "shared"


@pytest.fixture(scope="session")
def paper_tables():
    from sumo_mobility import paper_tables
    return paper_tables.load(SHARED / "paper")


@pytest.fixture(scope="session")
def calibration(paper_tables):
    from sumo_mobility import calibration
    return calibration.calibrate(paper_tables)
