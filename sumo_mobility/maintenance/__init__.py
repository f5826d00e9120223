"""Road-asset economics, pure (no SUMO, no I/O): beside the model layer, importing nothing of ours.

- :mod:`.deterioration`: IRI progression fitted on LTPP series;
- :mod:`.economics`: NPV, BCR, EIRR, incremental BCR, residual value;
- :mod:`.road_user_cost`: road-user cost per edge as a function of IRI;
- :mod:`.programme`: the exact multi-year programme (``scipy.optimize.milp``).
"""
