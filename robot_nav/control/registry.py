"""Controllers by name, each with its own parameters type, as scenario files pick them
(as Nav2 loads controller plugins): the bundled ones, those registered in this process,
import strings and installed entry points of the group ``robot_nav.controllers`` (see
:mod:`robot_nav.plugins`)."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, ClassVar

from robot_nav.control.base import Controller
from robot_nav.control.pure_pursuit import PurePursuitController, PurePursuitParams
from robot_nav.control.regulated_pure_pursuit import (
    RegulatedPurePursuitController,
    RegulatedPurePursuitParams,
)
from robot_nav.costmap import Costmap
from robot_nav.errors import ParameterError, field_error
from robot_nav.plugins import PluginRegistry, params_keys

DEFAULT_CONTROLLER = "regulated_pure_pursuit"

CONTROLLER_GROUP = "robot_nav.controllers"
"""The entry-point group of controller plugins."""


@dataclass(frozen=True)
class ControllerEntry:
    """A controller by name: its parameters type and how to build it.

    ``params_type`` is a frozen dataclass: its fields declared with
    :func:`robot_nav.config.param` (YAML key, unit, bound; else its ``KEYS`` mapping, else
    its field names) are the scenario keys under ``controller``, its defaults are the
    defaults and its ``__post_init__`` validates (:func:`robot_nav.config.check`, raising
    ParameterError). ``build(params, costmap)`` returns a
    :class:`~robot_nav.control.Controller` following paths on ``costmap`` (the live
    costmap in replanning mode, the map's in static mode). A params type's
    ``TOP_SPEED_KEY`` (optional) names the key of its top speed, which is checked
    against the robot's wheels.
    """

    params_type: type
    build: Callable[[Any, Costmap | None], Controller]


def _pure_pursuit(params: PurePursuitParams, costmap: Costmap | None) -> Controller:
    return PurePursuitController(params)


_CONTROLLERS: PluginRegistry[ControllerEntry] = PluginRegistry(
    "controller",
    CONTROLLER_GROUP,
    ControllerEntry,
    {
        "regulated_pure_pursuit": ControllerEntry(RegulatedPurePursuitParams, RegulatedPurePursuitController),
        "pure_pursuit": ControllerEntry(PurePursuitParams, _pure_pursuit),
    },
)


def controller_registry() -> PluginRegistry[ControllerEntry]:
    """The registry of controllers (for the sweep's workers, which register what this
    process registered)."""
    return _CONTROLLERS


def register_controller(name: str, entry: ControllerEntry) -> None:
    """Make a controller available by ``name`` in this process (sweep workers are given
    it too). Raises ValueError if the name is taken."""
    _CONTROLLERS.register(name, entry)


def controller_names() -> list[str]:
    """Every controller name known: bundled, registered here, then installed plugins."""
    return _CONTROLLERS.names()


def controller_entry(name: str) -> ControllerEntry:
    """The entry of ``name``. Raises UnknownName or PluginError."""
    return _CONTROLLERS.resolve(name)


@dataclass(frozen=True)
class ControllerConfig:
    """A controller chosen by name (bundled, an installed plugin's name or an import
    string) with its parameters (of that controller's type; None: its defaults).

    Making one loads no plugin: a bundled or registered name gets its params (their
    defaults where None) at once, any other name when a run is set up
    (:meth:`resolved`, :func:`make_controller`), which raises UnknownName or PluginError for a
    name that resolves nowhere and ParameterError for params of another type."""

    SECTION: ClassVar[str] = "controller"

    type: str = DEFAULT_CONTROLLER
    params: Any = None

    def __post_init__(self) -> None:
        if not isinstance(self.type, str) or not self.type:
            raise field_error(type(self), "type", f"expected a controller's name, got {self.type!r}")
        entry = _CONTROLLERS.local(self.type)  # a plugin's name is resolved at set-up
        if entry is not None:
            object.__setattr__(self, "params", self._checked(entry))

    def _checked(self, entry: Any) -> Any:
        """``params`` for ``entry`` (its defaults where None). Raises ParameterError for
        params of another type than the entry's."""
        if self.params is None:
            return entry.params_type()
        if not isinstance(self.params, entry.params_type):
            raise ParameterError(
                f"controller {self.type!r} takes {entry.params_type.__name__}, "
                f"got {type(self.params).__name__}"
            )
        return self.params

    def resolved(self) -> ControllerConfig:
        """This controller with its entry resolved (a plugin imported or loaded where it is
        one): ``params`` filled with the entry's defaults where None. Raises UnknownName
        or PluginError for the name, ParameterError for params of another type than the
        entry's."""
        params = self._checked(controller_entry(self.type))
        return self if params is self.params else ControllerConfig(self.type, params)


@dataclass(frozen=True)
class TopSpeed:
    """A controller's fastest commanded forward speed: the scenario key that sets it (under
    ``controller``), the params field holding it, and its value."""

    key: str
    field_name: str
    speed_mps: float


def top_speed(config: ControllerConfig) -> TopSpeed | None:
    """The top speed of ``config``'s controller, from its params type's ``TOP_SPEED_KEY``;
    None for a controller whose params do not say which key it is. Resolves the
    controller's name (raises as :meth:`ControllerConfig.resolved`)."""
    params = config.resolved().params
    key = getattr(params, "TOP_SPEED_KEY", None)
    if key is None:
        return None
    field_name = params_keys(type(params))[key]
    return TopSpeed(key, field_name, float(getattr(params, field_name)))


def make_controller(config: ControllerConfig, costmap: Costmap | None = None) -> Controller:
    """Build the controller a config asks for, on ``costmap`` (which controllers that
    check collisions or regulate speed by cost need). Raises UnknownName, PluginError or
    ParameterError."""
    config = config.resolved()
    return controller_entry(config.type).build(config.params, costmap)
