"""The network layer: IRI on SUMO networks, offline, and the only importer of sumolib.

- :mod:`.edges`: a network's normal edges as a table (parsed once per run);
- :mod:`.iri`: IRI CSVs read and validated, every edge's IRI resolved for a run;
- :mod:`.write`: IRI written into a byte-for-byte copy of the network;
- :mod:`.survey`: survey points, lines, edge ranges or OSM ways matched onto edges;
- :mod:`.nearest`: the spatial index the survey matching measures against;
- :mod:`.survey_files`: survey files read in chunks (CSV; GeoJSON and GeoPackage through
  the optional ``[gis]`` extra);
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
from .survey import (  # noqa: F401
    DEFAULT_MATCH_DISTANCE_M,
    MatchReport,
    iri_from_edge_ranges,
    iri_from_lines,
    iri_from_points,
    iri_from_ways,
)
from .survey_files import read_survey  # noqa: F401
from .write import apply_iri  # noqa: F401
