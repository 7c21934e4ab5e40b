"""Controllers by name, each with its own parameters type, as scenario files pick them
(as Nav2 loads controller plugins)."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from robot_nav.control.base import Controller
from robot_nav.control.pure_pursuit import PurePursuitController, PurePursuitParams
from robot_nav.control.regulated_pure_pursuit import (
    RegulatedPurePursuitController,
    RegulatedPurePursuitParams,
)
from robot_nav.costmap import Costmap
from robot_nav.errors import ParameterError, UnknownName

DEFAULT_CONTROLLER = "regulated_pure_pursuit"


@dataclass(frozen=True)
class ControllerEntry:
    """A registered controller: its parameters type (a frozen dataclass with a ``KEYS``
    mapping from scenario key to field) and how to build it."""

    params_type: type
    build: Callable[[Any, Costmap | None], Controller]


@dataclass(frozen=True)
class ControllerConfig:
    """A controller chosen by name with its parameters (of that controller's type)."""

    type: str = DEFAULT_CONTROLLER
    params: Any = None

    def __post_init__(self) -> None:
        entry = controller_entry(self.type)
        if self.params is None:
            object.__setattr__(self, "params", entry.params_type())
        elif not isinstance(self.params, entry.params_type):
            raise ParameterError(
                f"controller {self.type!r} takes {entry.params_type.__name__}, "
                f"got {type(self.params).__name__}"
            )


@dataclass(frozen=True)
class TopSpeed:
    """A controller's fastest commanded forward speed: the scenario key that sets it (under
    ``controller``), the params field holding it, and its value."""

    key: str
    field_name: str
    speed_mps: float


def top_speed(config: ControllerConfig) -> TopSpeed | None:
    """The top speed of ``config``'s controller, from its params type's ``TOP_SPEED_KEY``;
    None for a controller whose params do not say which key it is."""
    params = config.params
    key = getattr(params, "TOP_SPEED_KEY", None)
    if key is None:
        return None
    field_name = params.KEYS[key]
    return TopSpeed(key, field_name, float(getattr(params, field_name)))


_CONTROLLERS: dict[str, ControllerEntry] = {
    "regulated_pure_pursuit": ControllerEntry(RegulatedPurePursuitParams, RegulatedPurePursuitController),
    "pure_pursuit": ControllerEntry(PurePursuitParams, lambda params, costmap: PurePursuitController(params)),
}


def register_controller(name: str, entry: ControllerEntry) -> None:
    """Make a controller available by ``name``. Raises ValueError if the name is taken."""
    if name in _CONTROLLERS:
        raise ValueError(f"a controller named {name!r} is already registered")
    _CONTROLLERS[name] = entry


def controller_names() -> list[str]:
    """Names of every registered controller, in registration order."""
    return list(_CONTROLLERS)


def controller_entry(name: str) -> ControllerEntry:
    """The registry entry of ``name``. Raises UnknownName."""
    entry = _CONTROLLERS.get(name)
    if entry is None:
        raise UnknownName(f"unknown controller {name!r}; choose one of {', '.join(_CONTROLLERS)}")
    return entry


def make_controller(config: ControllerConfig, costmap: Costmap | None = None) -> Controller:
    """Build the controller a config asks for, on ``costmap`` (which controllers that
    check collisions or regulate speed by cost need). Raises UnknownName or
    ParameterError."""
    return controller_entry(config.type).build(config.params, costmap)
