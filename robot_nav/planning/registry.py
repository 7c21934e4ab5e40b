"""Planners by name, as scenario files and the CLI choose them: the bundled ones, those
registered in this process, import strings and installed entry points of the group
``robot_nav.planners`` (see :mod:`robot_nav.plugins`)."""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, ClassVar

from robot_nav.errors import ParameterError, field_error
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
    },
)


def planner_registry() -> PluginRegistry[PlannerEntry]:
    """The registry of planners (for the sweep's workers, which register what this
    process registered)."""
    return _PLANNERS


def register_planner(name: str, entry: PlannerEntry) -> None:
    """Make a planner available by ``name`` in this process (sweep workers are given it
    too). Raises ValueError if the name is taken."""
    _PLANNERS.register(name, entry)


def planner_names() -> list[str]:
    """Every planner name known: bundled, registered here, then installed plugins."""
    return _PLANNERS.names()


def bundled_planner_names() -> list[str]:
    """The bundled planners and those registered in this process (no plugin loaded)."""
    return _PLANNERS.bundled_names()


def planner_entry(name: str) -> PlannerEntry:
    """The entry of ``name``. Raises UnknownName or PluginError."""
    return _PLANNERS.resolve(name)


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

    def resolved(self) -> PlannerConfig:
        """This planner with its entry resolved (a plugin imported or loaded where it is
        one): ``params`` filled with the entry's defaults where None. Raises UnknownName
        or PluginError for the name, ParameterError for params of another type than the
        entry's."""
        params = self._checked(planner_entry(self.method))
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


def make_planner(config: PlannerConfig | str) -> Planner:
    """Build the planner a config (or a bare method name, at its defaults) asks for.
    Raises UnknownName or PluginError for an unknown method."""
    if isinstance(config, str):
        config = PlannerConfig(method=config)
    config = config.resolved()
    return planner_entry(config.method).build(config.params)


def parse_method_label(label: str) -> PlannerConfig:
    """``"astar:manhattan"`` -> the A* planner with the manhattan heuristic. Raises as
    :meth:`PlannerConfig.of`."""
    method, _, heuristic = label.strip().partition(":")
    return PlannerConfig.of(method, heuristic=heuristic) if heuristic else PlannerConfig.of(method)
