"""The robot's footprint: its outline on the floor in the base frame (metres, +x forward),
with the semantics of Nav2's costmap footprint.

A :class:`Footprint` is a simple polygon around the base's origin, or a circle about it.
From it come the two radii Nav2's costmap derives (``calculateMinAndMaxDistances``): the
**inscribed** radius, the least distance from the origin to the outline (a robot whose
centre is nearer an obstacle than this certainly collides), and the **circumscribed**
radius, the largest distance from the origin to a vertex (nearer than this, it may). For
a circle both are its radius.

``footprint_padding`` grows a polygon as Nav2's ``padFootprint`` does: every vertex moves
``padding`` outward along x and along y, each by the sign of its own coordinate (a
coordinate of 0 stays). A circle grows by ``padding`` in radius.

By default a robot's footprint is the outline of its collision geoms projected on the
floor (:func:`outline_footprint`): a circle when the largest of them in plan view is a
round geom on the base's vertical axis (a cylinder standing up, or a sphere), of the
radius of the farthest collision point; otherwise the convex hull of them all. A
scenario may give it instead, as ``robot: {footprint: [[x, y], ...]}`` (Nav2's key).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from robot_nav.errors import ParameterError
from robot_nav.grid.shapes import Shape, ShapeType, surface_points

CIRCLE_VERTICES = 16
"""How many vertices stand for a circular footprint where a polygon is needed (Nav2's
``makeFootprintFromRadius``): on the circle, evenly spaced, the first on +x."""
TOLERANCE_M = 1e-9
"""Lengths below this count as zero in the polygon tests (points on a line, repeated
points, the origin on the outline)."""


ON_AXIS_M = 0.005
"""A round geom whose centre lies this near the base's vertical axis is on it."""
STANDING_MIN = math.cos(math.radians(1.0))
"""A cylinder stands up when its axis is within 1 degree of the vertical."""


class FootprintError(ParameterError):
    """A footprint is not a polygon robot_nav can use: one line, ``field: problem``,
    ``field`` the robot spec's field the footprint came from (``footprint`` or
    ``footprint_padding_m``; ``index``: the point), which the robot spec's checks turn
    into its own field's error."""

    def __init__(self, field: str, problem: str, index: int | None = None) -> None:
        where = f"{field}[{index}]" if index is not None else field
        super().__init__(f"{where}: {problem}", field=field, index=index, problem=problem)


@dataclass(frozen=True)
class Footprint:
    """A footprint in the base frame (metres): a polygon (``points_m``, its vertices in
    order, either way round, the last joined to the first) or, when ``points_m`` is
    empty, a circle of ``radius_m`` about the origin. Make one with :meth:`polygon` or
    :meth:`circle`, which check it."""

    points_m: tuple[tuple[float, float], ...] = ()
    radius_m: float = 0.0

    def __post_init__(self) -> None:
        """Raises FootprintError for neither a polygon nor a positive radius, or both."""
        if bool(self.points_m) == (self.radius_m > 0.0):
            raise FootprintError(
                "footprint", "a footprint is a polygon or a circle of positive radius, one of them"
            )

    @classmethod
    def polygon(cls, points_m: Sequence[Sequence[float]], field: str = "footprint") -> Footprint:
        """The polygon of ``points_m`` ([x, y] pairs).

        Raises FootprintError, one line naming ``field``, for fewer than 3 points, a point
        that is not two finite numbers, a polygon that is not simple (two edges cross or
        touch, or a point repeats) or one that leaves the origin outside or on its edge.
        """
        points = _as_points(points_m, field)
        check_polygon(points, field)
        return cls(points_m=points)

    @classmethod
    def circle(cls, radius_m: float, field: str = "footprint") -> Footprint:
        """The circle of ``radius_m`` about the origin. Raises FootprintError (naming
        ``field``) unless the radius is positive and finite."""
        if not (math.isfinite(radius_m) and radius_m > 0.0):
            raise FootprintError(field, f"a round footprint needs a positive radius, got {radius_m}")
        return cls(radius_m=float(radius_m))

    @property
    def is_circle(self) -> bool:
        """Whether the footprint is a circle (no polygon)."""
        return not self.points_m

    @cached_property
    def inscribed_radius_m(self) -> float:
        """The least distance from the origin to the outline (Nav2's inscribed radius)."""
        return self.radius_m if self.is_circle else _min_max_distances(self.points_m)[0]

    @cached_property
    def circumscribed_radius_m(self) -> float:
        """The largest distance from the origin to the outline (Nav2's circumscribed
        radius)."""
        return self.radius_m if self.is_circle else _min_max_distances(self.points_m)[1]

    def padded(self, padding_m: float, field: str = "footprint_padding_m") -> Footprint:
        """This footprint grown by ``padding_m`` as Nav2's ``padFootprint`` does (see the
        module docstring); 0 gives it back. Raises FootprintError (naming ``field``) for a
        padding that is not finite or one so negative the footprint no longer holds the
        origin."""
        if not math.isfinite(padding_m):
            raise FootprintError(field, f"expected a finite length in metres, got {padding_m}")
        if padding_m == 0.0:
            return self
        if self.is_circle:
            return Footprint.circle(self.radius_m + padding_m, field)
        grown = tuple((x + _sign0(x) * padding_m, y + _sign0(y) * padding_m) for x, y in self.points_m)
        return Footprint.polygon(grown, field)

    def vertices_m(self) -> np.ndarray:
        """The outline's vertices as an (N, 2) array: the polygon's, or for a circle
        :data:`CIRCLE_VERTICES` points on it."""
        if self.is_circle:
            angles = np.arange(CIRCLE_VERTICES) * (2.0 * math.pi / CIRCLE_VERTICES)
            return np.column_stack([np.cos(angles), np.sin(angles)]) * self.radius_m
        return np.array(self.points_m, dtype=np.float64)

    def at_pose(self, x_m: float, y_m: float, yaw_rad: float) -> np.ndarray:
        """The outline's vertices (N, 2) in the world with the base at (x_m, y_m) facing
        ``yaw_rad`` (Nav2's ``transformFootprint``)."""
        cos_yaw, sin_yaw = math.cos(yaw_rad), math.sin(yaw_rad)
        local = self.vertices_m()
        rotation = np.array([[cos_yaw, -sin_yaw], [sin_yaw, cos_yaw]])
        return local @ rotation.T + (x_m, y_m)


def _sign0(value: float) -> float:
    """-1, 0 or 1 by the sign of ``value`` (0 for 0)."""
    return float(value > 0.0) - float(value < 0.0)


def _as_points(points_m: Sequence[Sequence[float]], field: str) -> tuple[tuple[float, float], ...]:
    """The points as a tuple of (x, y) floats. Raises FootprintError naming ``field``."""
    try:
        pairs = [tuple(point) for point in points_m]
    except TypeError:
        raise FootprintError(field, f"expected a list of [x, y] points, got {points_m!r}") from None
    points = []
    for index, pair in enumerate(pairs):
        if len(pair) != 2 or not all(
            isinstance(value, int | float) and not isinstance(value, bool) and math.isfinite(value)
            for value in pair
        ):
            raise FootprintError(field, f"expected [x, y], two finite numbers in metres, got {pair!r}", index)
        points.append((float(pair[0]), float(pair[1])))
    return tuple(points)


def check_polygon(points: Sequence[tuple[float, float]], field: str) -> None:
    """Raise FootprintError naming ``field`` unless ``points`` make a simple polygon of at
    least 3 points holding the origin strictly inside."""
    if len(points) < 3:
        raise FootprintError(field, f"a footprint polygon needs at least 3 points, got {len(points)}")
    count = len(points)
    edges = [(points[i], points[(i + 1) % count]) for i in range(count)]
    for i, (start, end) in enumerate(edges):
        if math.dist(start, end) <= TOLERANCE_M:
            raise FootprintError(
                field, f"points {i} and {(i + 1) % count} are the same point; not a simple polygon"
            )
        for j in range(i + 1, count):
            adjacent = j == i + 1 or (i == 0 and j == count - 1)
            if _edges_meet(edges[i], edges[j], adjacent):
                raise FootprintError(
                    field,
                    f"edges {i}-{(i + 1) % count} and {j}-{(j + 1) % count} cross or touch; "
                    "not a simple polygon (list the points in order around the robot)",
                )
    if _min_max_distances(tuple(points))[0] <= TOLERANCE_M or not _holds_origin(points):
        raise FootprintError(field, "the robot's origin (0, 0) must lie inside the footprint polygon")


def _cross(o: tuple[float, float], a: tuple[float, float], b: tuple[float, float]) -> float:
    """The z of (a - o) x (b - o): positive when o, a, b turn left."""
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


def _on_segment(point: tuple[float, float], start: tuple[float, float], end: tuple[float, float]) -> bool:
    """Whether ``point``, on the line of the segment, lies within it."""
    return (
        min(start[0], end[0]) - TOLERANCE_M <= point[0] <= max(start[0], end[0]) + TOLERANCE_M
        and min(start[1], end[1]) - TOLERANCE_M <= point[1] <= max(start[1], end[1]) + TOLERANCE_M
    )


def _edges_meet(first: tuple, second: tuple, adjacent: bool) -> bool:
    """Whether two edges share a point other than, for adjacent edges, their common
    vertex (an adjacent edge folding back along the other counts)."""
    (a, b), (c, d) = first, second
    d1, d2 = _cross(c, d, a), _cross(c, d, b)
    d3, d4 = _cross(a, b, c), _cross(a, b, d)
    if adjacent:
        shared, far_first, far_second = (b, a, d) if b == c else (a, b, c)
        # they meet beyond the shared vertex only when collinear and folding back
        return abs(_cross(shared, far_first, far_second)) <= TOLERANCE_M and (
            (far_first[0] - shared[0]) * (far_second[0] - shared[0])
            + (far_first[1] - shared[1]) * (far_second[1] - shared[1])
            > 0.0
        )
    if ((d1 > TOLERANCE_M and d2 < -TOLERANCE_M) or (d1 < -TOLERANCE_M and d2 > TOLERANCE_M)) and (
        (d3 > TOLERANCE_M and d4 < -TOLERANCE_M) or (d3 < -TOLERANCE_M and d4 > TOLERANCE_M)
    ):
        return True
    return any(
        abs(value) <= TOLERANCE_M and _on_segment(point, *segment)
        for value, point, segment in ((d1, a, (c, d)), (d2, b, (c, d)), (d3, c, (a, b)), (d4, d, (a, b)))
    )


def _holds_origin(points: Sequence[tuple[float, float]]) -> bool:
    """Whether the origin is inside the polygon (crossings of the +x ray)."""
    inside = False
    for (x0, y0), (x1, y1) in zip(points, points[1:] + points[:1], strict=True):
        if (y0 > 0.0) != (y1 > 0.0) and x0 + (0.0 - y0) * (x1 - x0) / (y1 - y0) > 0.0:
            inside = not inside
    return inside


def _segment_distance(a: tuple[float, float], b: tuple[float, float]) -> float:
    """Distance from the origin to the segment a-b."""
    ax, ay = a
    dx, dy = b[0] - ax, b[1] - ay
    length2 = dx * dx + dy * dy
    t = 0.0 if length2 == 0.0 else min(1.0, max(0.0, -(ax * dx + ay * dy) / length2))
    return math.hypot(ax + t * dx, ay + t * dy)


def _min_max_distances(points: tuple[tuple[float, float], ...]) -> tuple[float, float]:
    """Nav2's ``calculateMinAndMaxDistances``: the least and the largest, over every
    vertex and edge, of the distance from the origin (a vertex's own, an edge's nearest
    point's)."""
    nearest, farthest = math.inf, 0.0
    for start, end in zip(points, points[1:] + points[:1], strict=True):
        vertex, edge = math.hypot(*start), _segment_distance(start, end)
        nearest = min(nearest, vertex, edge)
        farthest = max(farthest, vertex, edge)
    return nearest, farthest


def convex_hull(points_xy: np.ndarray) -> np.ndarray:
    """The convex hull of (N, 2) points, counter-clockwise, without points on its edges
    (Andrew's monotone chain)."""
    ordered = sorted({(float(x), float(y)) for x, y in np.asarray(points_xy, dtype=np.float64)})
    if len(ordered) < 3:
        return np.array(ordered, dtype=np.float64).reshape(-1, 2)

    def half(sequence: list[tuple[float, float]]) -> list[tuple[float, float]]:
        chain: list[tuple[float, float]] = []
        for point in sequence:
            while len(chain) >= 2 and _cross(chain[-2], chain[-1], point) <= TOLERANCE_M * TOLERANCE_M:
                chain.pop()
            chain.append(point)
        return chain[:-1]

    return np.array(half(ordered) + half(ordered[::-1]), dtype=np.float64)


def _area(polygon: np.ndarray) -> float:
    """The area of a polygon (N, 2) (shoelace)."""
    if len(polygon) < 3:
        return 0.0
    x, y = polygon[:, 0], polygon[:, 1]
    return 0.5 * abs(float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1))))


@dataclass(frozen=True)
class GeomOutline:
    """One collision geom seen from above in the base frame: its surface points projected
    on the floor (N, 2), and whether it is round about the base's vertical axis (a
    standing cylinder or a sphere centred on it)."""

    points_xy_m: np.ndarray
    round_on_axis: bool


def outline_footprint(geoms: Sequence[GeomOutline]) -> Footprint:
    """The default footprint of a robot whose collision geoms are ``geoms`` (see the
    module docstring): a circle of the farthest point's distance when the geom of the
    largest plan area is round on the axis, else the convex hull of every point.

    Raises FootprintError (field ``footprint``) when there is no geom or the hull
    does not hold the origin (then the scenario must give the footprint)."""
    if not geoms:
        raise FootprintError("footprint", "the robot has no collision geom to outline")
    hulls = [convex_hull(geom.points_xy_m) for geom in geoms]
    largest = max(range(len(geoms)), key=lambda index: _area(hulls[index]))
    points = np.concatenate([geom.points_xy_m for geom in geoms])
    if geoms[largest].round_on_axis:
        return Footprint.circle(float(np.hypot(points[:, 0], points[:, 1]).max()))
    hull = convex_hull(points)
    try:
        return Footprint.polygon([tuple(point) for point in hull.tolist()])
    except FootprintError as exc:
        raise FootprintError(
            "footprint",
            f"the outline of the robot's collision geoms will not do ({exc.problem}); give the footprint",
        ) from None


def geom_outline(shape: Shape, base_xy_m: tuple[float, float], base_yaw_rad: float) -> GeomOutline:
    """The outline of one collision geom's shape (world frame) in the frame of a base at
    ``base_xy_m`` facing ``base_yaw_rad`` (its +z up)."""
    points = surface_points(shape)
    cos_yaw, sin_yaw = math.cos(base_yaw_rad), math.sin(base_yaw_rad)
    dx, dy = points[:, 0] - base_xy_m[0], points[:, 1] - base_xy_m[1]
    local = np.column_stack([cos_yaw * dx + sin_yaw * dy, -sin_yaw * dx + cos_yaw * dy])
    centred = math.hypot(shape.position[0] - base_xy_m[0], shape.position[1] - base_xy_m[1]) <= ON_AXIS_M
    standing = abs(float(shape.rotation[2, 2])) >= STANDING_MIN
    round_shape = shape.shape_type is ShapeType.SPHERE or (
        shape.shape_type is ShapeType.CYLINDER and standing
    )
    return GeomOutline(local, centred and round_shape)


def robot_footprint(
    shapes: Sequence[Shape],
    base_xy_m: tuple[float, float],
    base_yaw_rad: float,
    given_m: Sequence[Sequence[float]] | None,
    padding_m: float,
) -> Footprint:
    """The robot's footprint, padded by ``padding_m``: the polygon ``given_m`` (the
    scenario's ``robot.footprint``), or else the outline of its collision geoms'
    ``shapes`` (world frame, the base at ``base_xy_m`` facing ``base_yaw_rad``).
    Raises FootprintError naming the field (see :class:`Footprint`)."""
    if given_m is not None:
        footprint = Footprint.polygon(given_m)
    else:
        footprint = outline_footprint([geom_outline(shape, base_xy_m, base_yaw_rad) for shape in shapes])
    return footprint.padded(padding_m)
