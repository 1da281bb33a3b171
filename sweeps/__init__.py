"""Shipped sweeps (YAML): the data package ``flightsim.sweeps`` (this folder, mapped into the
namespace by pyproject.toml), found through flightsim.resources.shipped_dir."""
