"""The options of the building generator, validated on construction, and its presets.

:class:`BuildingParams` holds every option with a default (the apartment-like preset);
:func:`building_preset` gives a preset by name, with overrides. Each field declares the
option name a sweep file or the command line uses (``width``, ``rooms``,
``door_width_min`` ...), its unit and bound.

What the options cannot check alone (they do not know the robot) is checked when a
building is built for a robot (:func:`robot_nav.worlds.generate.generate_world`): doors,
corridor and furniture gaps at least the robot's inflated diameter.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field, fields, replace
from typing import Any, ClassVar

from robot_nav.config.params import declaration, hints, param, value_problem, yaml_keys
from robot_nav.errors import ParameterError, UnknownName

FLOOR_MATERIALS = ("wood_floor", "tile_floor", "carpet_floor", "concrete_floor")
"""The floor materials a generated world defines (those of the bundled scenes)."""


def _fail(owner: type, field: str, problem: str) -> ParameterError:
    """The error of a building option: ``building option 'FIELD': problem``, carrying the
    class and field for the configuration boundary."""
    option = f"furniture.{field}" if owner is FurnitureMix else field
    return ParameterError(f"building option '{option}': {problem}", owner=owner, field=field, problem=problem)


def _checked(params: object, name: str, **bounds: float) -> Any:
    """``params``' field ``name``, checked against its declaration with ``bounds`` (the
    ones that depend on other options) in place of its own. Raises ParameterError."""
    owner = type(params)
    spec = replace(declaration(owner, name), **bounds)  # type: ignore[arg-type]
    value = getattr(params, name)
    problem = value_problem(value, hints(owner)[name], spec)
    if problem is not None:
        raise _fail(owner, name, problem)
    return value


@dataclass(frozen=True)
class FurnitureMix:
    """Relative weights with which a furniture piece of each kind is drawn for a room.

    ``table``: a free-standing table (top 0.74 m high on four 5 cm legs, so a scanner
    at 0.17 m sees only the legs) with up to four chairs; ``desk``: a table against a
    wall with a chair in front; ``chair``: a lone chair (seat 0.45 m high on thin legs);
    ``shelf``: a solid bookcase against a wall; ``sofa``: a solid sofa against a wall.
    """

    SECTION: ClassVar[str] = "worlds.generator.furniture"

    table: float = param(1.0, min=0, doc="a free-standing table with up to four chairs")
    desk: float = param(0.5, min=0, doc="a table against a wall with a chair in front")
    chair: float = param(0.3, min=0, doc="a lone chair")
    shelf: float = param(1.0, min=0, doc="a solid bookcase against a wall")
    sofa: float = param(0.8, min=0, doc="a solid sofa against a wall")

    KINDS: ClassVar[tuple[str, ...]] = ("table", "desk", "chair", "shelf", "sofa")

    def __post_init__(self) -> None:
        for kind in self.KINDS:
            _checked(self, kind)

    def weights(self) -> tuple[float, ...]:
        """The weights in the order of :attr:`KINDS`."""
        return tuple(float(getattr(self, kind)) for kind in self.KINDS)


@dataclass(frozen=True)
class BuildingParams:
    """Options of one generated building (lengths in metres).

    Layout: the outer walls enclose ``width_m`` (x) by ``depth_m`` (y), both rounded to
    a multiple of ``snap_m`` (every wall and door edge lies on that lattice, so with the
    default 0.05 m grid doors show in the grid at their exact width). ``room_count``
    rooms, each at least ``min_room_side_m`` a side; ``corridor_width_m`` > 0 adds a
    corridor spine along the longer side with the rooms on both sides of it (the
    corridor is a space of the room graph but not one of the ``room_count`` rooms).

    Doors: each door is drawn ``door_width_min_m`` to ``door_width_max_m`` wide (a
    multiple of ``snap_m``: the minimum rounded up, the maximum down), at least
    ``door_jamb_m`` from the junctions of its wall. A random spanning tree of the rooms
    gets doors (every room touching the corridor is joined to it); every other pair of
    neighbouring spaces gets an extra door with probability ``loop_probability``, so 0
    gives a tree (no loops) and 1 a door wherever two spaces share enough wall.

    Furniture covers about ``furniture_density`` of each room's floor (no furniture in
    corridors), drawn by the weights of ``furniture``; no piece comes within
    ``door_clear_depth_m`` of a door on either side (nor 0.3 m beside it), and pieces keep
    ``furniture_gap_m`` from each other and (free-standing ones) from the walls.

    Walls are ``wall_thickness_m`` thick and ``wall_height_m`` high; the floor has the
    material ``floor_material`` (one of :data:`FLOOR_MATERIALS`). A draw whose plan
    cannot be made, or whose built grid fails the reachability check, is redrawn from
    the next derived seed, at most ``max_attempts`` draws in all.

    Raises ParameterError (one line naming the option and the fix) for a value out of
    range or a request that cannot fit: more rooms than the size holds, doors wider than
    a room side allows.
    """

    SECTION: ClassVar[str] = "worlds.generator"

    width_m: float = param(12.0, yaml="width", unit="m", min=1.0, doc="outer walls' extent in x")
    depth_m: float = param(9.0, yaml="depth", unit="m", min=1.0, doc="outer walls' extent in y")
    room_count: int = param(5, yaml="rooms", min=1, doc="rooms (a corridor is not one)")
    corridor_width_m: float = param(
        0.0, yaml="corridor_width", unit="m", min=0, doc="> 0 adds a corridor spine with rooms both sides"
    )
    min_room_side_m: float = param(2.5, yaml="min_room_side", unit="m", min=1.0, doc="a room's shortest side")
    door_width_min_m: float = param(0.8, yaml="door_width_min", unit="m", gt=0, doc="narrowest door")
    door_width_max_m: float = param(1.0, yaml="door_width_max", unit="m", gt=0, doc="widest door")
    loop_probability: float = param(
        0.3, min=0, max=1, doc="chance of an extra door between neighbouring spaces (0: a tree)"
    )
    furniture_density: float = param(0.12, min=0, max=0.5, doc="share of each room's floor furnished")
    furniture: FurnitureMix = field(default_factory=FurnitureMix)
    floor_material: str = param("wood_floor", choices=FLOOR_MATERIALS, doc="the floor's material")
    wall_thickness_m: float = param(0.1, yaml="wall_thickness", unit="m", gt=0, doc="walls' thickness")
    wall_height_m: float = param(2.5, yaml="wall_height", unit="m", min=0.5, doc="walls' height")
    door_jamb_m: float = param(
        0.3, yaml="door_jamb", unit="m", doc="least wall between a door and a junction (>= half a wall)"
    )
    door_clear_depth_m: float = param(
        1.0, yaml="door_clear_depth", unit="m", min=0, doc="no furniture this near a door"
    )
    furniture_gap_m: float = param(
        0.8, yaml="furniture_gap", unit="m", min=0, doc="gap between pieces and from the walls"
    )
    snap_m: float = param(0.05, yaml="snap", unit="m", gt=0, doc="the lattice walls and doors lie on")
    max_attempts: int = param(10, min=1, doc="draws in all before giving up")

    def __post_init__(self) -> None:
        snap, wall = _checked(self, "snap_m"), _checked(self, "wall_thickness_m")
        _checked(self, "wall_height_m")
        side = _checked(self, "min_room_side_m")
        width, depth = _checked(self, "width_m", min=side), _checked(self, "depth_m", min=side)
        _checked(self, "room_count")
        corridor = _checked(self, "corridor_width_m")
        door_min = _checked(self, "door_width_min_m")
        _checked(self, "door_width_max_m", gt=None, min=door_min)  # type: ignore[arg-type]
        jamb = _checked(self, "door_jamb_m", min=wall / 2.0)
        for name in ("door_clear_depth_m", "furniture_gap_m", "max_attempts"):
            _checked(self, name)
        _checked(self, "loop_probability")
        density = _checked(self, "furniture_density", max=None)  # type: ignore[arg-type]
        if density > 0.5:
            raise _fail(
                BuildingParams,
                "furniture_density",
                f"{density:g} of the floor cannot be furnished and stay passable; use at most 0.5",
            )
        if not isinstance(self.furniture, FurnitureMix):
            raise _fail(BuildingParams, "furniture", f"expected a FurnitureMix, got {self.furniture!r}")
        if density > 0.0 and sum(self.furniture.weights()) <= 0.0:
            raise _fail(
                BuildingParams,
                "furniture",
                "every weight is 0; give one kind a weight or set furniture_density to 0",
            )
        if self.floor_material not in FLOOR_MATERIALS:
            raise _fail(
                BuildingParams,
                "floor_material",
                f"unknown material {self.floor_material!r}; choose one of {FLOOR_MATERIALS}",
            )
        self._check_layout(snap, wall, side, width, depth, corridor, door_min, jamb)

    def _check_layout(
        self,
        snap: float,
        wall: float,
        side: float,
        width: float,
        depth: float,
        corridor: float,
        door_min: float,
        jamb: float,
    ) -> None:
        """The checks of options together: lattice, doors, corridor and room capacity."""
        fail = functools.partial(_fail, BuildingParams)
        if snap > min(wall, door_min):
            raise fail(
                "snap_m", f"{snap:g} is coarser than the walls or doors; use at most {min(wall, door_min):g}"
            )
        if door_min + 2.0 * jamb > side:
            raise fail(
                "door_width_min_m",
                f"a door of {door_min:g} m with {jamb:g} m of wall each side does not fit a room side of "
                f"{side:g} m; lower door_width_min_m or door_jamb_m, or raise min_room_side_m",
            )
        if corridor > 0.0:
            if self.room_count < 2:
                raise fail("room_count", "a corridor needs rooms on both sides: use at least 2 rooms")
            across = min(width, depth)
            if across - corridor < 2.0 * side:
                raise fail(
                    "corridor_width_m",
                    f"a {corridor:g} m corridor leaves {across - corridor:g} m across the building, less "
                    f"than two rooms of {side:g} m; narrow the corridor or enlarge the building",
                )
            if corridor < door_min:
                raise fail(
                    "corridor_width_m",
                    f"{corridor:g} m is narrower than the doors; use at least {door_min:g}",
                )
        capacity = self.room_capacity()
        if self.room_count > capacity:
            raise fail(
                "room_count",
                f"{self.room_count} rooms of at least {side:g} m a side do not fit "
                f"{width:g} x {depth:g} m{' with the corridor' if corridor > 0 else ''} "
                f"(at most {capacity} do); "
                "lower room_count or min_room_side_m, or enlarge width_m / depth_m",
            )

    def room_capacity(self) -> int:
        """The most rooms of ``min_room_side_m`` a side the layout can hold."""
        ticks = self.ticks
        side = ticks(self.min_room_side_m)
        width, depth = ticks(self.width_m), ticks(self.depth_m)
        if self.corridor_width_m <= 0.0:
            return (width // side) * (depth // side)
        length, across = max(width, depth), min(width, depth)
        return (length // side) * ((across - ticks(self.corridor_width_m)) // side)

    def ticks(self, length_m: float) -> int:
        """``length_m`` in whole multiples of ``snap_m`` (rounded to the nearest)."""
        return round(length_m / self.snap_m)

    def options(self) -> dict[str, Any]:
        """The options by their YAML names (for a world's header and records)."""
        values = {key: getattr(self, name) for key, name in yaml_keys(type(self)).items()}
        values["furniture"] = {kind: getattr(self.furniture, kind) for kind in FurnitureMix.KINDS}
        return values


OFFICE_FURNITURE = FurnitureMix(table=0.6, desk=1.5, chair=0.4, shelf=0.8, sofa=0.1)
"""The office preset's furniture: mostly desks and shelves."""


def _presets() -> dict[str, BuildingParams]:
    return {
        "apartment": BuildingParams(),
        "office": BuildingParams(
            width_m=24.0,
            depth_m=14.0,
            room_count=10,
            corridor_width_m=2.0,
            min_room_side_m=3.0,
            door_width_min_m=0.9,
            door_width_max_m=1.1,
            loop_probability=0.3,
            furniture_density=0.10,
            furniture=OFFICE_FURNITURE,
            floor_material="carpet_floor",
            wall_height_m=2.8,
        ),
    }


PRESET_NAMES = ("apartment", "office")
"""The presets :func:`building_preset` knows."""


def building_preset(name: str, **overrides: Any) -> BuildingParams:
    """The preset ``name`` (``apartment``: 12 x 9 m, 5 rooms; ``office``: 24 x 14 m,
    10 offices on a 2 m corridor), with fields replaced by ``overrides`` (field names,
    as ``room_count=8``). Raises UnknownName for an unknown preset, ParameterError for
    an unknown field or a bad value."""
    presets = _presets()
    if name not in presets:
        raise UnknownName(f"unknown building preset {name!r}; choose one of {', '.join(PRESET_NAMES)}")
    known = {f.name for f in fields(BuildingParams)}
    for key in overrides:
        if key not in known:
            raise ParameterError(f"building option '{key}': unknown; options are {', '.join(sorted(known))}")
    return replace(presets[name], **overrides)
