"""Controllers by name, each with its own parameters type, as scenario files pick them
(as Nav2 loads controller plugins): the bundled ones, those registered in this process,
import strings and installed entry points of the group ``robot_nav.controllers`` (see
:mod:`robot_nav.plugins`).

The module-level registry (:func:`controller_registry`) is the default of every function
here that takes a ``registry``; pass one of your own (``controller_registry().copy()``
with your entries registered on it) to keep them out of the process-wide one."""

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
from robot_nav.runtime import set_up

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


ControllerRegistry = PluginRegistry[ControllerEntry]
"""A registry of controllers (:class:`~robot_nav.plugins.PluginRegistry`)."""


def controller_registry() -> ControllerRegistry:
    """The process-wide registry of controllers, the default wherever a registry can be
    passed (the sweep's workers register what this process registered on it)."""
    return _CONTROLLERS


def _or_default(registry: ControllerRegistry | None) -> ControllerRegistry:
    return _CONTROLLERS if registry is None else registry


def register_controller(
    name: str, entry: ControllerEntry, registry: ControllerRegistry | None = None
) -> None:
    """Make a controller available by ``name`` in ``registry`` (default the process-wide
    one, whose registrations sweep workers are given too). Raises ValueError if the name
    is taken."""
    _or_default(registry).register(name, entry)


def controller_names(registry: ControllerRegistry | None = None) -> list[str]:
    """Every controller name known to ``registry`` (default the process-wide one):
    bundled, registered, then installed plugins."""
    return _or_default(registry).names()


def controller_entry(name: str, registry: ControllerRegistry | None = None) -> ControllerEntry:
    """The entry of ``name`` in ``registry`` (default the process-wide one). Raises
    UnknownName or PluginError."""
    return _or_default(registry).resolve(name)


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

    def resolved(self, registry: ControllerRegistry | None = None) -> ControllerConfig:
        """This controller with its entry in ``registry`` (default the process-wide one)
        resolved (a plugin imported or loaded where it is one): ``params`` filled with the
        entry's defaults where None. Raises UnknownName or PluginError for the name,
        ParameterError for params of another type than the entry's."""
        params = self._checked(controller_entry(self.type, registry))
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


def make_controller(
    config: ControllerConfig, costmap: Costmap | None = None, registry: ControllerRegistry | None = None
) -> Controller:
    """Build the controller a config asks for, by its entry in ``registry`` (default the
    process-wide one), on ``costmap`` (which controllers that check collisions or
    regulate speed by cost need). Raises UnknownName, PluginError or ParameterError.
    Sets the process up first (:func:`robot_nav.runtime.set_up`): its kernels are cached
    in robot_nav's folder."""
    set_up()
    config = config.resolved(registry)
    return controller_entry(config.type, registry).build(config.params, costmap)
