"""The bench reports the interpreter's build: libpython shared or linked into the executable."""

import shutil
import subprocess
import sys

import pytest

from flightsim.bench import _machine, libpython_shared


@pytest.mark.skipif(shutil.which("ldd") is None or not sys.platform.startswith("linux"), reason="needs ldd")
def test_libpython_shared_agrees_with_the_dynamic_linker():
    out = subprocess.run(["ldd", sys.executable], capture_output=True, text=True, check=True).stdout
    assert libpython_shared() is ("libpython" in out)


def test_machine_names_the_interpreter_build():
    m = _machine()
    assert m["python_executable"] == sys.executable
    assert m["libpython"] in ("shared", "linked in", "unknown")
    assert m["libpython"] == {True: "shared", False: "linked in", None: "unknown"}[libpython_shared()]
