"""Aircraft data shipped with flightsim: the data package ``flightsim.aircraft`` (this folder).

Each sub-folder ``<name>/`` holds ``airframe.yaml`` (the single source of truth for the
airframe's numbers, read by the analytic plant and by the controllers' nominal model) and,
where it exists, the JSBSim model ``<name>.xml``. Locate it with
:func:`flightsim.airframe.aircraft_dir`, never through the working directory.
"""
