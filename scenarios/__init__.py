"""Shipped scenarios (YAML), installed as package data so that the CLI and the studies find them
through flightsim.resources.shipped_dir."""
