"""Planners by name, as scenario files and the CLI choose them: the bundled ones, those
registered in this process, import strings and installed entry points of the group
``robot_nav.planners`` (see :mod:`robot_nav.plugins`).

The module-level registry (:func:`planner_registry`) is the default of every function
here that takes a ``registry``; pass one of your own (``planner_registry().copy()``
with your entries registered on it) to keep them out of the process-wide one."""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, ClassVar

from robot_nav.errors import ParameterError, field_error
from robot_nav.planning.hybrid_astar import HybridAStarParams, HybridAStarPlanner
from robot_nav.planning.planners import (
    AStarParams,
    AStarPlanner,
    BidirectionalAStarParams,
    BidirectionalAStarPlanner,
    DijkstraParams,
    DijkstraPlanner,
    ImprovedAStarParams,
    ImprovedAStarPlanner,
    Planner,
)
from robot_nav.plugins import PluginRegistry
from robot_nav.runtime import set_up

DEFAULT_PLANNER = "improved_astar"

PLANNER_GROUP = "robot_nav.planners"
"""The entry-point group of planner plugins."""


@dataclass(frozen=True)
class PlannerEntry:
    """A planner by name: its parameters type and how to build it.

    ``params_type`` is a frozen dataclass: its fields declared with
    :func:`robot_nav.config.param` (YAML key, unit, bound; else its ``KEYS`` mapping, else
    its field names) are the scenario keys under ``planner``, its defaults are the
    defaults and its ``__post_init__`` validates (:func:`robot_nav.config.check`, raising
    ParameterError). ``build(params)`` returns a :class:`~robot_nav.planning.Planner`.
    """

    params_type: type
    build: Callable[[Any], Planner]


_PLANNERS: PluginRegistry[PlannerEntry] = PluginRegistry(
    "planner",
    PLANNER_GROUP,
    PlannerEntry,
    {
        "dijkstra": PlannerEntry(DijkstraParams, DijkstraPlanner),
        "astar": PlannerEntry(AStarParams, AStarPlanner),
        "bidirectional_astar": PlannerEntry(BidirectionalAStarParams, BidirectionalAStarPlanner),
        "improved_astar": PlannerEntry(ImprovedAStarParams, ImprovedAStarPlanner),
        "hybrid_astar": PlannerEntry(HybridAStarParams, HybridAStarPlanner),
    },
)


PlannerRegistry = PluginRegistry[PlannerEntry]
"""A registry of planners (:class:`~robot_nav.plugins.PluginRegistry`)."""


def planner_registry() -> PlannerRegistry:
    """The process-wide registry of planners, the default wherever a registry can be
    passed (the sweep's workers register what this process registered on it)."""
    return _PLANNERS


def _or_default(registry: PlannerRegistry | None) -> PlannerRegistry:
    return _PLANNERS if registry is None else registry


def register_planner(name: str, entry: PlannerEntry, registry: PlannerRegistry | None = None) -> None:
    """Make a planner available by ``name`` in ``registry`` (default the process-wide
    one, whose registrations sweep workers are given too). Raises ValueError if the name
    is taken."""
    _or_default(registry).register(name, entry)


def planner_names(registry: PlannerRegistry | None = None) -> list[str]:
    """Every planner name known to ``registry`` (default the process-wide one): bundled,
    registered, then installed plugins."""
    return _or_default(registry).names()


def bundled_planner_names(registry: PlannerRegistry | None = None) -> list[str]:
    """The bundled planners and those registered in ``registry`` (no plugin loaded)."""
    return _or_default(registry).bundled_names()


def planner_entry(name: str, registry: PlannerRegistry | None = None) -> PlannerEntry:
    """The entry of ``name`` in ``registry`` (default the process-wide one). Raises
    UnknownName or PluginError."""
    return _or_default(registry).resolve(name)


@dataclass(frozen=True)
class PlannerConfig:
    """A planner chosen by name (a bundled method, an installed plugin's name or an
    import string) with its parameters, of that planner's params type (None: its
    defaults).

    Making one loads no plugin: a bundled or registered name gets its params (their
    defaults where None) at once, any other name when a run is set up
    (:meth:`resolved`, :func:`make_planner`), which raises UnknownName or PluginError for a
    name that resolves nowhere and ParameterError for params of another type."""

    SECTION: ClassVar[str] = "planner"

    method: str = DEFAULT_PLANNER
    params: Any = None

    def __post_init__(self) -> None:
        if not isinstance(self.method, str) or not self.method:
            raise field_error(type(self), "method", f"expected a planner's name, got {self.method!r}")
        entry = _PLANNERS.local(self.method)  # a plugin's name is resolved at set-up
        if entry is not None:
            object.__setattr__(self, "params", self._checked(entry))

    def _checked(self, entry: Any) -> Any:
        """``params`` for ``entry`` (its defaults where None). Raises ParameterError for
        params of another type than the entry's."""
        if self.params is None:
            return entry.params_type()
        if not isinstance(self.params, entry.params_type):
            raise ParameterError(
                f"planner {self.method!r} takes {entry.params_type.__name__}, "
                f"got {type(self.params).__name__}"
            )
        return self.params

    def resolved(self, registry: PlannerRegistry | None = None) -> PlannerConfig:
        """This planner with its entry in ``registry`` (default the process-wide one)
        resolved (a plugin imported or loaded where it is one): ``params`` filled with the
        entry's defaults where None. Raises UnknownName or PluginError for the name,
        ParameterError for params of another type than the entry's."""
        params = self._checked(planner_entry(self.method, registry))
        return self if params is self.params else PlannerConfig(self.method, params)

    @classmethod
    def of(cls, method: str = DEFAULT_PLANNER, **options: Any) -> PlannerConfig:
        """The planner ``method`` with the params fields ``options`` set and the rest at
        their defaults. Raises UnknownName or PluginError for the method, ParameterError
        for an option its params do not have or a value they refuse."""
        params_type = planner_entry(method).params_type
        fields = {item.name for item in dataclasses.fields(params_type)}
        unknown = sorted(set(options) - fields)
        if unknown:
            raise ParameterError(
                f"planner {method} takes no {unknown[0]!r}; it takes {', '.join(sorted(fields))}",
                key=unknown[0],
            )
        return cls(method, params_type(**options))

    def with_params(self, **changes: Any) -> PlannerConfig:
        """This planner with the params fields ``changes`` replaced. Raises
        ParameterError as :meth:`of`."""
        return PlannerConfig.of(self.method, **{**_fields_of(self.resolved().params), **changes})

    @property
    def heuristic(self) -> str | None:
        """The params' heuristic, for planners that have one (None otherwise)."""
        return getattr(self.params, "heuristic", None)

    @property
    def label(self) -> str:
        """``method``, or ``method:heuristic`` when the heuristic is not the method's
        default."""
        default = getattr(type(self.params)(), "heuristic", None) if self.heuristic is not None else None
        return self.method if self.heuristic == default else f"{self.method}:{self.heuristic}"


def _fields_of(params: Any) -> dict[str, Any]:
    return {item.name: getattr(params, item.name) for item in dataclasses.fields(params)}


def make_planner(config: PlannerConfig | str, registry: PlannerRegistry | None = None) -> Planner:
    """Build the planner a config (or a bare method name, at its defaults) asks for, by
    its entry in ``registry`` (default the process-wide one). Raises UnknownName or
    PluginError for an unknown method. Sets the process up first
    (:func:`robot_nav.runtime.set_up`): its kernels are cached in robot_nav's folder."""
    set_up()
    if isinstance(config, str):
        config = PlannerConfig(method=config)
    config = config.resolved(registry)
    return planner_entry(config.method, registry).build(config.params)


def parse_method_label(label: str) -> PlannerConfig:
    """``"astar:manhattan"`` -> the A* planner with the manhattan heuristic. Raises as
    :meth:`PlannerConfig.of`."""
    method, _, heuristic = label.strip().partition(":")
    return PlannerConfig.of(method, heuristic=heuristic) if heuristic else PlannerConfig.of(method)
