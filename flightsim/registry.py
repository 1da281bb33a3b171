"""A table of named extensions, owned by the module of its concept (docs/architecture.md, "Extension
points"): the fault kinds (flightsim.faults), the plant kinds (flightsim.plants), ... Every other module
asks the table (``names()``, ``get(name)``) instead of switching on a name.

An entry is registered in-process (``register(name, obj)`` or the decorator ``register(name)``) or by a
user's installed package under the table's entry-point group (``[project.entry-points."<group>"]`` in its
``pyproject.toml``: ``my-name = "mypkg.mod:Obj"`` registers ``Obj`` as ``my-name``, or ``= "mypkg.mod"``,
a module whose import registers its entries). Entry points are loaded on the first lookup, so a table
costs nothing until it is asked.
"""

from __future__ import annotations

import os
import sys
from collections.abc import Callable, Iterator, Sequence
from importlib.metadata import EntryPoint, EntryPoints, entry_points
from typing import Generic, TypeVar

from flightsim.errors import FlightsimError

T = TypeVar("T")

_SCANNED: tuple[tuple, EntryPoints] | None = None


def _path_key() -> tuple:
    """``sys.path`` with each folder's modification time (a distribution installed there changes it)."""
    out = []
    for p in sys.path:
        try:
            out.append((p, os.stat(p or ".").st_mtime_ns))
        except OSError:
            out.append((p, None))
    return tuple(out)


def _entry_points(group: str) -> EntryPoints:
    """The installed entry points of ``group``: the installed distributions are scanned once for all the
    tables (about 20 ms a scan here), again only when ``sys.path`` or one of its folders has changed."""
    global _SCANNED
    key = _path_key()
    if _SCANNED is None or _SCANNED[0] != key:
        _SCANNED = (key, entry_points())
    return _SCANNED[1].select(group=group)


class Registry(Generic[T]):
    """Name -> entry, in registration order (the shipped entries first). ``what`` names an entry in
    messages (``"fault kind"``); ``group`` is the entry-point group a user's package registers under;
    ``check(obj)`` returns what is wrong with an entry (None: fine); ``from_module(module)``, when given,
    makes the entry of an entry point that names a module (the aircraft table: the module's folder),
    which otherwise is imported for the entries its import registers. ``discover()``, when given, runs
    on the first lookup before the entry points are loaded (the controllers: import the package's
    modules, which register the shipped laws); ``named(name, obj)`` is told each registration (the
    controllers: ``cls.name = name``)."""

    def __init__(
        self,
        what: str,
        group: str,
        check: Callable[[object], str | None] | None = None,
        from_module: Callable[[object], T] | None = None,
        discover: Callable[[], None] | None = None,
        named: Callable[[str, T], None] | None = None,
    ) -> None:
        self.what = what
        self.group = group
        self._check = check
        self._from_module = from_module
        self._discover = discover
        self._named = named
        self._entries: dict[str, T] = {}
        self._loaded = False

    def register(self, name: str, obj: T | None = None):
        """Register ``obj`` as ``name``; without ``obj``, a decorator doing so. Registering another
        object under a taken name is a ValueError (the same one again is a no-op)."""

        def add(o: T) -> T:
            problem = self._check(o) if self._check else None
            if problem:
                raise ValueError(f"{self.what} {name!r}: {problem}")
            if name in self._entries and self._entries[name] is not o:
                raise ValueError(f"{self.what} {name!r} registered twice")
            if self._named is not None:
                self._named(name, o)
            self._entries[name] = o
            return o

        return add if obj is None else add(obj)

    def unregister(self, name: str) -> None:
        """Take ``name`` off the table (a test's in-process entry, after the test)."""
        self._entries.pop(name, None)

    def _load(self) -> None:
        if self._loaded:
            return
        self._loaded = True
        try:
            if self._discover is not None:
                self._discover()
            for ep in _entry_points(self.group):
                self._load_entry_point(ep)
        except BaseException:
            self._loaded = False  # the next lookup tries again and fails the same way
            raise

    def _load_entry_point(self, ep: EntryPoint) -> None:
        dist = getattr(ep, "dist", None)
        where = (
            f"entry point {ep.name} = {ep.value!r} (group {self.group}, from "
            f"{dist.name if dist is not None else 'an unknown distribution'})"
        )
        try:
            obj = ep.load()
        except Exception as e:
            raise FlightsimError(f"{where}: cannot be loaded: {type(e).__name__}: {e}") from e
        if ep.attr is None:  # a module: its import registered its entries, or it is the entry's source
            if self._from_module is not None:
                self.register(ep.name, self._from_module(obj))
            return
        if obj in self._entries.values():
            return
        problem = self._check(obj) if self._check else None
        if problem:
            raise FlightsimError(f"{where}: {problem}")
        self.register(ep.name, obj)

    def names(self) -> tuple[str, ...]:
        """The registered names, in registration order."""
        self._load()
        return tuple(self._entries)

    def get(self, name: str) -> T:
        """The entry registered as ``name``; KeyError names the known ones."""
        self._load()
        try:
            return self._entries[name]
        except KeyError:
            raise KeyError(f"unknown {self.what} {name!r}; known: {', '.join(self._entries)}") from None

    def __contains__(self, name: object) -> bool:
        self._load()
        return name in self._entries

    def __iter__(self) -> Iterator[str]:
        return iter(self.names())

    def items(self) -> list[tuple[str, T]]:
        self._load()
        return list(self._entries.items())

    def view(self) -> NamesView:
        """The names as a sequence read on use (argparse ``choices``: the table is asked when an option
        is parsed or the help printed, not when the parser is built)."""
        return NamesView(self)


class NamesView(Sequence[str]):
    """A :class:`Registry`'s names, asked for on each use."""

    def __init__(self, registry: Registry) -> None:
        self._registry = registry

    def __getitem__(self, k):  # type: ignore[override]
        return self._registry.names()[k]

    def __len__(self) -> int:
        return len(self._registry.names())

    def __contains__(self, name: object) -> bool:
        return name in self._registry

    def __iter__(self) -> Iterator[str]:
        return iter(self._registry.names())

    def __repr__(self) -> str:
        return repr(self._registry.names())
