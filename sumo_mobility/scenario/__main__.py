"""``python -m sumo_mobility.scenario --write docs | --check docs``: the scenario reference and
JSON Schemas, generated from :mod:`.schema`."""

import sys

from .schema import main

sys.exit(main())
