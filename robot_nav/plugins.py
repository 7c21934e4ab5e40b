"""Plugins by name, as Nav2 loads controller and planner plugins and Gymnasium resolves
``"module:attr"`` entry points: a name given in a scenario is resolved lazily, in
whatever process runs the episode (the CLI, a sweep's worker, a Ray worker, pytest).

A name resolves, in this order, to:

1. a bundled entry, or one registered in this process (``register_planner`` /
   ``register_controller``);
2. an import string ``package.module:attr`` naming the entry object;
3. an entry point of that name in the group of its kind (``robot_nav.planners`` or
   ``robot_nav.controllers``) of any installed package, whose object is the entry.

The entry object is the kind's entry type (:class:`~robot_nav.planning.PlannerEntry` or
:class:`~robot_nav.control.ControllerEntry`). A name that resolves nowhere is an
UnknownName listing the names known; a plugin that raises while loading, or loads
something that is no entry, is a PluginError naming the plugin and its error. This
module imports nothing of robot_nav's but its errors and the configuration layer's
declarations.
"""

from __future__ import annotations

import functools
import importlib
import importlib.metadata
from collections.abc import Mapping
from typing import Any, Generic, TypeVar

from robot_nav.config.params import yaml_keys
from robot_nav.errors import PluginError, UnknownName, first_line

Entry = TypeVar("Entry")


@functools.cache
def _entry_points(group: str) -> dict[str, importlib.metadata.EntryPoint]:
    """The installed entry points of ``group`` by name (read once per process)."""
    return {point.name: point for point in importlib.metadata.entry_points(group=group)}


def params_keys(params_type: type) -> dict[str, str]:
    """Scenario key -> field of a plugin's params type (a dataclass): its declared keys
    (:func:`robot_nav.config.param`), else its ``KEYS`` mapping where it has one, else
    every field under its own name."""
    return yaml_keys(params_type)


def is_import_string(name: str) -> bool:
    """Whether ``name`` is an import string ``package.module:attr``."""
    module, colon, attr = name.partition(":")
    return bool(colon and module and attr)


class PluginRegistry(Generic[Entry]):
    """The entries of one kind of plugin (planners or controllers): bundled ones,
    runtime registrations, import strings and installed entry points (see the module
    docstring). ``noun`` names the kind in errors (``planner``), ``group`` is its
    entry-point group.

    The module-level registries of :mod:`robot_nav.planning.registry` and
    :mod:`robot_nav.control.registry` are the defaults; a registry of one's own
    (:meth:`copy` of a default, with entries registered on it alone) can be passed
    explicitly where planners and controllers are made (``make_planner(config,
    registry)``, ``make_controller(config, costmap, registry)``)."""

    def __init__(self, noun: str, group: str, entry_type: type, bundled: Mapping[str, Entry]) -> None:
        self.noun = noun
        self.group = group
        self.entry_type = entry_type
        self._bundled = dict(bundled)
        self._registered: dict[str, Entry] = {}
        self._loaded: dict[str, Entry] = {}

    def copy(self) -> PluginRegistry[Entry]:
        """A registry of its own with this one's bundled and registered entries: what is
        registered on either afterwards is not seen by the other."""
        twin: PluginRegistry[Entry] = PluginRegistry(self.noun, self.group, self.entry_type, self._bundled)
        twin._registered = dict(self._registered)
        twin._loaded = dict(self._loaded)
        return twin

    def register(self, name: str, entry: Entry) -> None:
        """Make ``entry`` available by ``name`` in this process. Raises ValueError if
        the name is taken, PluginError if ``entry`` is not of this kind's entry type."""
        if name in self._bundled or name in self._registered:
            raise ValueError(f"a {self.noun} named {name!r} is already registered")
        self._check(name, entry)
        self._registered[name] = entry

    def unregister(self, name: str) -> None:
        """Forget ``name``, registered in this process with :meth:`register`. Raises
        ValueError for a bundled name or one that was never registered."""
        if name not in self._registered:
            raise ValueError(f"no {self.noun} named {name!r} was registered in this process")
        del self._registered[name]

    @property
    def registered(self) -> dict[str, Entry]:
        """The entries registered in this process (not bundled), which worker processes
        need handed to them."""
        return dict(self._registered)

    def bundled_names(self) -> list[str]:
        """The bundled names and those registered in this process, in that order."""
        return [*self._bundled, *self._registered]

    def local(self, name: str) -> Entry | None:
        """The entry of ``name`` where it is bundled or registered in this process; None
        for any other name (a plugin to import or load). Loads nothing."""
        return self._bundled.get(name) or self._registered.get(name)

    def names(self) -> list[str]:
        """Every name known here: bundled, registered, then installed entry points."""
        return [*self.bundled_names(), *(n for n in _entry_points(self.group) if n not in self._bundled)]

    def resolve(self, name: str) -> Entry:
        """The entry of ``name``. Raises UnknownName or PluginError."""
        entry = self._bundled.get(name) or self._registered.get(name) or self._loaded.get(name)
        if entry is not None:
            return entry
        if is_import_string(name):
            entry = self._check(name, self._import(name))
        else:
            point = _entry_points(self.group).get(name)
            if point is None:
                raise UnknownName(
                    f"unknown {self.noun} {name!r}; choose one of {', '.join(self.names())}, or give an "
                    f"import string package.module:attr, or install a package with a {self.group!r} "
                    "entry point of that name"
                )
            entry = self._check(name, self._load(name, point))
        self._loaded[name] = entry
        return entry

    def _import(self, name: str) -> Any:
        module_name, _, attr = name.partition(":")
        try:
            module = importlib.import_module(module_name)
        except Exception as exc:  # the plugin's own import can fail in any way
            raise PluginError(
                f"{self.noun} plugin {name!r} failed to import: {type(exc).__name__}: {first_line(exc)}"
            ) from None
        try:
            return functools.reduce(getattr, attr.split("."), module)
        except AttributeError:
            raise PluginError(
                f"{self.noun} plugin {name!r}: module {module_name!r} has no attribute {attr!r}"
            ) from None

    def _load(self, name: str, point: importlib.metadata.EntryPoint) -> Any:
        try:
            return point.load()
        except Exception as exc:  # the plugin's own import can fail in any way
            raise PluginError(
                f"{self.noun} plugin {name!r} (entry point {point.value!r} in {self.group!r}) failed to "
                f"load: {type(exc).__name__}: {first_line(exc)}"
            ) from None

    def _check(self, name: str, entry: Any) -> Entry:
        if not isinstance(entry, self.entry_type):
            raise PluginError(
                f"{self.noun} plugin {name!r} is a {type(entry).__name__}, not a {self.entry_type.__name__}; "
                f"point it at a {self.entry_type.__name__}(params_type, build)"
            )
        return entry
