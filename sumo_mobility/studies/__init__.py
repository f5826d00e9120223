"""Studies over many runs: batch sweeps (local processes or Dask), prioritisation and
multi-year works programmes, with their reports."""
