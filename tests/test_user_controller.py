"""A user adds a controller from their own package, through the entry-point group
``flightsim.controllers`` (flightsim/controllers/__init__.py), without writing into the installed
tree: each test puts a real distribution (a package and its ``.dist-info`` with ``entry_points.txt``)
in a temporary folder on ``sys.path``, as ``pip install`` of the user's package would leave it."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

from conftest import BASE, write_scenario
from flightsim import controllers
from flightsim.errors import FlightsimError
from flightsim.log.reader import read_log

#: The user's module: a PID subclass that counts its updates, and a module that registers itself.
LAWS = '''
from flightsim.controllers import register
from flightsim.controllers.pid import PIDController

updates = []


class CountingPID(PIDController):
    """The PID baseline, recording the time of every update."""

    def update(self, t, state, reference, neighbours):
        updates.append(t)
        return super().update(t, state, reference, neighbours)


@register("user-self-registered")
class SelfRegistered(PIDController):
    pass


class NotALaw:
    pass
'''


def _user_dist(site: Path, pkg: str, entry_points: dict[str, str]) -> None:
    """Package ``pkg`` (LAWS as its ``laws`` module) and ``pkg-0.1.dist-info`` declaring ``entry_points``
    in the group flightsim.controllers, in folder ``site``."""
    (site / pkg).mkdir(parents=True)
    (site / pkg / "__init__.py").write_text("")
    (site / pkg / "laws.py").write_text(LAWS)
    info = site / f"{pkg}-0.1.dist-info"
    info.mkdir()
    info.joinpath("METADATA").write_text(f"Metadata-Version: 2.1\nName: {pkg}\nVersion: 0.1\n")
    lines = [f"{name} = {value}" for name, value in entry_points.items()]
    info.joinpath("entry_points.txt").write_text("[flightsim.controllers]\n" + "\n".join(lines) + "\n")


@pytest.fixture
def user_site(tmp_path, monkeypatch):
    """A factory ``(pkg, entry_points) -> None`` installing a user's distribution on ``sys.path`` for
    the test; the registry is a copy holding the shipped controllers, restored after the test."""
    site = tmp_path / "site"
    controllers.available()  # the shipped modules imported and registered (an import registers once)
    monkeypatch.setattr(controllers.CONTROLLERS, "_entries", dict(controllers.CONTROLLERS._entries))
    monkeypatch.setattr(controllers.CONTROLLERS, "_loaded", False)
    added: list[str] = []

    def install(pkg: str, entry_points: dict[str, str]) -> None:
        _user_dist(site, pkg, entry_points)
        monkeypatch.syspath_prepend(str(site))
        added.append(pkg)

    yield install
    for pkg in added:
        for name in [m for m in sys.modules if m == pkg or m.startswith(pkg + ".")]:
            del sys.modules[name]


def test_an_entry_point_naming_a_class_registers_it_under_the_entry_points_name(user_site, tmp_path):
    user_site("userlaws_a", {"user-pid": "userlaws_a.laws:CountingPID", "user-mod": "userlaws_a.laws"})
    names = controllers.available()
    assert {"user-pid", "user-self-registered", "fixed-time-ftc", "pid"} <= set(names)
    laws = sys.modules["userlaws_a.laws"]
    assert controllers.get("user-pid") is laws.CountingPID and laws.CountingPID.name == "user-pid"
    assert controllers.get("user-self-registered") is laws.SelfRegistered
    assert controllers.get("pid").__module__ == "flightsim.controllers.pid"  # the shipped one, untouched

    # a scenario names the user's controller like a shipped one; the run flies it
    from flightsim.cli import main

    data = {**BASE, "duration_s": 0.1, "controller": {"name": "user-pid", "gains": {"user-pid": {"k_V": 0.4}}}}
    out = tmp_path / "u.mcap"
    assert main(["run", str(write_scenario(tmp_path, data)), "-o", str(out), "-q"]) == 0
    ticks = round(0.1 / BASE["dt_s"])
    assert len(laws.updates) == ticks * len(BASE["uavs"])  # every UAV's law, every tick
    assert read_log(out).metadata["run"]["controller"] == "user-pid"


def test_a_broken_entry_point_is_one_error_naming_it_and_its_distribution(user_site):
    user_site("userlaws_b", {"user-missing": "userlaws_b.laws:NoSuchClass"})
    with pytest.raises(FlightsimError) as e:
        controllers.available()
    msg = str(e.value)
    assert "entry point user-missing = 'userlaws_b.laws:NoSuchClass'" in msg and "from userlaws_b" in msg
    assert "NoSuchClass" in msg


def test_an_entry_point_naming_something_else_than_a_controller_is_refused(user_site):
    user_site("userlaws_c", {"user-not-a-law": "userlaws_c.laws:NotALaw"})
    with pytest.raises(FlightsimError, match="is not a flightsim.control.Controller subclass"):
        controllers.available()
