"""The scenario layer: a TOML file → validated, frozen :class:`Scenario` (paths resolved,
presets expanded, the user's .sumocfg read), the options of Rerun and of the outputs, sweeps.

- :mod:`.schema`: every key of scenario, sweep and study files (type, unit, default,
  meaning), their key/type check, and the reference docs and JSON Schemas made from it;
- :mod:`.scenario_file`: the scenario file and :class:`Scenario`;
- :mod:`.sumocfg`: the user's SUMO configuration, read as ``sumo -c`` reads it;
- :mod:`.rerun_options`: the ``[rerun]`` options;
- :mod:`.sweep`: sweep files, expanded into runs;
- :mod:`.closure`: every input file a scenario reads (for Dask workers);
- :mod:`.provenance`: the versions that made a result.
"""

from .scenario_file import (  # noqa: F401
    SCHEMA,
    SUMO_OPTIONS,
    Corridor,
    Scenario,
    ScenarioError,
    VehicleSpec,
    from_dict,
    load,
    parse_set,
    read_toml,
    with_changes,
)
