"""The network layer: IRI on SUMO networks, offline, and the only importer of sumolib.

- :mod:`.edges`: a network's normal edges as a table (parsed once per run);
- :mod:`.iri`: IRI CSVs read and validated, every edge's IRI resolved for a run;
- :mod:`.write`: IRI written into a byte-for-byte copy of the network;
- :mod:`.survey`: survey points or OSM ways matched onto edges;
- :mod:`.routes`: the edges of each corridor.
"""

from .edges import (  # noqa: F401
    EDGE_COLUMNS,
    IRI_KEY,
    IRI_MAX_M_PER_KM,
    ROAD_CLASSES,
    NetworkError,
    edge_shapes,
    edge_table,
    edge_table_of,
    load_net,
    parse_iri,
    sumo_binary,
)
from .iri import IRI_CSV_FIX, check_known, read_iri_csv, read_table, resolve_iri  # noqa: F401
from .routes import corridor_edges  # noqa: F401
from .survey import DEFAULT_MATCH_DISTANCE_M, MatchReport, iri_from_points, iri_from_ways  # noqa: F401
from .write import apply_iri  # noqa: F401
