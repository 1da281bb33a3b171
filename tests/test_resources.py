"""The shipped data (aircraft, scenarios, sweeps) is found through the package and is installed by a
regular (non-editable) install: each is a package listed in pyproject.toml with package data that
covers its files, so `flightsim bench`, the studies and the sweeps find them in site-packages."""

import tomllib
from fnmatch import fnmatch

import pytest

from conftest import ROOT
from flightsim.bench import DEFAULT_SCENARIO
from flightsim.resources import SHIPPED, shipped_dir
from flightsim.studies.common import SCENARIOS
from flightsim.studies.sweep_bench import SWEEP


def test_shipped_folders_are_the_source_trees_here():
    for name in SHIPPED:
        assert shipped_dir(name) == ROOT / name
    assert DEFAULT_SCENARIO.is_file() and SCENARIOS == ROOT / "scenarios" and SWEEP.is_file()
    with pytest.raises(ValueError, match="expected one of aircraft, scenarios, sweeps"):
        shipped_dir("logs")


@pytest.mark.parametrize("name", SHIPPED)
def test_a_regular_install_carries_every_shipped_file(name):
    cfg = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]
    assert name in cfg["packages"], f"{name} is not installed as a package"
    globs = cfg["package-data"][name]
    files = [p.relative_to(ROOT / name).as_posix() for p in (ROOT / name).rglob("*") if p.is_file()]
    data = [f for f in files if not f.endswith(".py") and "__pycache__" not in f]
    assert data, f"{name} ships no data"
    missing = [f for f in data if not any(fnmatch(f, g) for g in globs)]
    assert not missing, f"{name}: not covered by package-data {globs}: {missing}"
    assert (ROOT / name / "__init__.py").is_file()
