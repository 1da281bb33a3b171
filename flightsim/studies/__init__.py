"""Studies behind the documentation's tables (run with ``python -m flightsim.studies.<name>``); they
fly runs and measure them with :mod:`flightsim.analysis` (which measures one run), unlike
:mod:`flightsim.campaigns` (sweep files, many runs) and :mod:`flightsim.bench` (the loop's speed)."""
