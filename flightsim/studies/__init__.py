"""Studies behind the documentation's tables (run with ``python -m flightsim.studies.<name>``)."""
