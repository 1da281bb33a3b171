"""Shipped scenarios (YAML): the data package ``flightsim.scenarios`` (this folder, mapped into the
namespace by pyproject.toml), found through flightsim.resources.shipped_dir."""
