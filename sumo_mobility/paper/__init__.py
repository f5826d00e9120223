"""The paper's study, apart from the model: its tables, the calibration of its readings to
them, the cell-by-cell report and the plots.  Imports the model layer only."""
