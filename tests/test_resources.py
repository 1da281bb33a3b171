"""One installed top-level package, ``flightsim``: the repository's ``controllers/``, ``aircraft/``,
``scenarios/`` and ``sweeps/`` are installed inside it (pyproject.toml ``package-dir``), and every
shipped file (those folders' data and ``flightsim/data/``) is package data found through
importlib.resources (flightsim/resources.py). The tests run against the installed package, so in a
regular install (CI) these compare the installed copy with the repository's folders."""

import os
import subprocess
import sys
import tomllib
from fnmatch import fnmatch
from importlib import metadata

import pytest

import flightsim
from conftest import ROOT
from flightsim.bench import DEFAULT_SCENARIO
from flightsim.resources import SHIPPED, shipped_dir
from flightsim.studies.common import SCENARIOS
from flightsim.studies.sweep_bench import SWEEP

SETUPTOOLS = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]
#: shipped name -> (installed package whose package data holds it, its folder in the repository,
#: the package-data glob prefix inside that package)
SOURCES = {
    "aircraft": ("flightsim.aircraft", ROOT / "aircraft", ""),
    "scenarios": ("flightsim.scenarios", ROOT / "scenarios", ""),
    "sweeps": ("flightsim.sweeps", ROOT / "sweeps", ""),
    "data": ("flightsim", ROOT / "flightsim" / "data", "data/"),
}


def _data_files(folder):
    """The shipped (non-Python) files under ``folder``, relative, as posix paths."""
    return sorted(
        p.relative_to(folder).as_posix()
        for p in folder.rglob("*")
        if p.is_file() and p.suffix != ".py" and "__pycache__" not in p.parts
    )


def test_one_top_level_package():
    packages = SETUPTOOLS["packages"]
    assert all(p == "flightsim" or p.startswith("flightsim.") for p in packages), packages
    for pkg, folder in SETUPTOOLS["package-dir"].items():
        assert pkg in packages and (ROOT / folder / "__init__.py").is_file(), (pkg, folder)
    top = metadata.distribution("flightsim").read_text("top_level.txt")
    if top is not None:  # written by setuptools in both a regular and an editable install
        assert top.split() == ["flightsim"]


def test_shipped_folders_hold_every_file_of_the_repositorys_folders(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # a folder of the same name in the working directory is never read
    for name in ("aircraft", "scenarios", "sweeps"):
        (tmp_path / name).mkdir()
    for name in SHIPPED:
        _, repo, _ = SOURCES[name]
        here = shipped_dir(name)
        assert here.is_dir() and not here.is_relative_to(tmp_path), here
        files = _data_files(repo)
        assert files, f"{repo} ships no data"
        for f in files:
            assert (here / f).read_bytes() == (repo / f).read_bytes(), f"{here / f}: not the repository's {repo / f}"
    assert SCENARIOS == shipped_dir("scenarios") and DEFAULT_SCENARIO.is_file() and SWEEP.is_file()
    with pytest.raises(ValueError, match="expected one of aircraft, scenarios, sweeps, data"):
        shipped_dir("logs")


@pytest.mark.parametrize("name", SHIPPED)
def test_a_regular_install_carries_every_shipped_file(name):
    """Static: pyproject's package data covers every data file of the folder (an editable install
    reads the repository, so the comparison above cannot catch a missing glob there)."""
    pkg, repo, prefix = SOURCES[name]
    assert pkg in SETUPTOOLS["packages"], f"{pkg} is not installed as a package"
    globs = SETUPTOOLS["package-data"][pkg]
    missing = [f for f in _data_files(repo) if not any(fnmatch(prefix + f, g) for g in globs)]
    assert not missing, f"{name}: not covered by package-data {pkg} = {globs}: {missing}"


def test_a_source_tree_that_is_not_installed_says_so_in_one_message():
    """The repository's folder on sys.path without the installed package (``python -S``: no site
    packages, no editable finder): one ImportError naming the fix, not a ModuleNotFoundError from deep
    inside."""
    code = f"import sys; sys.path.insert(0, {os.fspath(ROOT)!r}); import flightsim"
    r = subprocess.run([sys.executable, "-S", "-c", code], capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 1
    last = r.stderr.strip().splitlines()[-1]
    assert last.startswith(f"ImportError: flightsim was imported from {ROOT / 'flightsim'}, a source tree"), last
    assert "Run `pip install -e .` in the repository" in last and "ModuleNotFound" not in r.stderr
    assert flightsim.__version__ != "0.0.0+unknown"  # this process's flightsim is the installed one
