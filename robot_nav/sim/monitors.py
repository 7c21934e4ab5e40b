"""Monitors that watch every physics step: collisions, arrival and numerical health."""

from __future__ import annotations

import contextlib
import math
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from typing import Any

import mujoco
import numba
import numpy as np

from robot_nav.grid.shapes import ShapeType
from robot_nav.sim.scene import ComposedScene


@dataclass(frozen=True)
class CollisionEvent:
    """The start of a contact between a robot geom and a non-floor geom.
    ``since_other_body_touched_s``: how long before this step the robot last touched the
    other geom's body through any pair (0 for the second of two pairs with one body that
    start at the same step; None: never before); not written by :meth:`to_dict`."""

    time_s: float
    x_m: float
    y_m: float
    robot_geom: str
    other_geom: str
    other_body: str
    penetration_m: float
    since_other_body_touched_s: float | None = None

    def to_dict(self) -> dict[str, object]:
        """A JSON-ready dict."""
        return {
            "time_s": self.time_s,
            "position": [self.x_m, self.y_m],
            "robot_geom": self.robot_geom,
            "other_geom": self.other_geom,
            "other_body": self.other_body,
            "penetration_m": self.penetration_m,
        }


class CollisionMonitor:
    """Logs a :class:`CollisionEvent` when a robot/obstacle geom pair starts touching.

    A pair that stays in contact is logged once; it is logged again only after it
    separated. Contact sets repeat from step to step (the wheels on the floor), so the
    classification of a set of contacts is memoised on its raw bytes.
    """

    _CACHE_LIMIT = 4096

    def __init__(self, scene: ComposedScene) -> None:
        model = scene.model
        robot = np.zeros(model.ngeom, dtype=bool)
        robot[list(scene.robot.geom_ids)] = True
        floor = model.geom_type == ShapeType.PLANE
        obstacle = ~robot & ~floor
        self._collides = (robot[:, None] & obstacle[None, :]) | (obstacle[:, None] & robot[None, :])
        self._robot = robot
        self._model = model
        self._position_xy = scene.robot.position_xy
        self._active: set[tuple[int, int]] = set()
        self._last_touch_s: dict[int, float] = {}  # other body id -> last step it touched the robot
        self._cache: dict[bytes, bool] = {b"": False}
        self._data: mujoco.MjData | None = None
        self._contacts: Any = None  # mujoco's contact list wrapper for self._data

    def _touching(self, data: mujoco.MjData) -> dict[tuple[int, int], float]:
        count = data.ncon
        if count == 0:
            return {}
        geoms = data.contact.geom[:count]
        key = geoms.tobytes()
        any_hit = self._cache.get(key)
        if any_hit is None:
            any_hit = bool(self._collides[geoms[:, 0], geoms[:, 1]].any())
            if len(self._cache) > self._CACHE_LIMIT:
                self._cache.clear()
            self._cache[key] = any_hit
        if not any_hit:
            return {}
        pairs: dict[tuple[int, int], float] = {}
        dists = data.contact.dist[:count]
        for (first, second), dist in zip(geoms.tolist(), dists.tolist(), strict=True):
            if self._collides[first, second]:
                pair = (first, second) if self._robot[first] else (second, first)
                pairs[pair] = max(pairs.get(pair, 0.0), -dist)
        return pairs

    @property
    def idle(self) -> bool:
        """True while no robot/obstacle pair is in contact."""
        return not self._active

    def quiet(self, data: mujoco.MjData) -> bool:
        """True when nothing can have changed: no pair was active and the current contacts
        are a set already known to hold no collision (the wheels on the floor). Cheap
        enough to call after every physics step; call :meth:`check` when it is False."""
        if self._active:
            return False
        if data is not self._data:  # the contact list wrapper follows ncon; keep one per data
            self._data, self._contacts = data, data.contact
        return self._cache.get(self._contacts.geom.tobytes()) is False

    def check(self, data: mujoco.MjData) -> list[CollisionEvent]:
        """New collision events at the current step (usually none)."""
        if self.quiet(data):
            return []
        touching = self._touching(data)
        if not touching and not self._active:
            return []
        new = [pair for pair in touching if pair not in self._active]
        self._active = set(touching)
        model = self._model
        time_s = float(data.time)
        last_touch = dict(self._last_touch_s)
        for _, other_geom in touching:
            self._last_touch_s[int(model.geom_bodyid[other_geom])] = time_s
        if not new:
            return []
        events = []
        x_m, y_m = self._position_xy(data)
        for robot_geom, other_geom in sorted(new):
            other_body = int(model.geom_bodyid[other_geom])
            touched_s = last_touch.get(other_body)
            last_touch[other_body] = time_s  # a second pair with the body at this step: 0 s since
            events.append(
                CollisionEvent(
                    time_s=time_s,
                    x_m=x_m,
                    y_m=y_m,
                    robot_geom=model.geom(robot_geom).name,
                    other_geom=model.geom(other_geom).name or f"geom {other_geom}",
                    other_body=model.body(other_body).name
                    or ("world" if other_body == 0 else f"body {other_body}"),
                    penetration_m=float(touching[(robot_geom, other_geom)]),
                    since_other_body_touched_s=None if touched_s is None else time_s - touched_s,
                )
            )
        return events


class GoalMonitor:
    """True from the first step at which the base is within the goal tolerance."""

    def __init__(self, scene: ComposedScene, goal_xy_m: tuple[float, float], tolerance_m: float) -> None:
        self._position_xy = scene.robot.position_xy
        self._goal_x, self._goal_y = goal_xy_m
        self._tolerance_sq = tolerance_m * tolerance_m

    def reached(self, data: mujoco.MjData) -> bool:
        """Whether the base is within tolerance now."""
        x_m, y_m = self._position_xy(data)
        dx = x_m - self._goal_x
        dy = y_m - self._goal_y
        return dx * dx + dy * dy <= self._tolerance_sq


_WARNINGS = {
    mujoco.mjtWarning.mjWARN_BADQACC: "bad acceleration (NaN or huge) in the physics",
    mujoco.mjtWarning.mjWARN_BADQVEL: "bad velocity (NaN or huge) in the physics",
    mujoco.mjtWarning.mjWARN_BADQPOS: "bad position (NaN or huge) in the physics",
    mujoco.mjtWarning.mjWARN_CONTACTFULL: "contact buffer full",
    mujoco.mjtWarning.mjWARN_CNSTRFULL: "constraint buffer full",
}


class StabilityMonitor:
    """Reports the first MuJoCo warning or non-finite state as an error message.

    Between :meth:`capture` and :meth:`release` (an episode holds them from its reset to
    its end), MuJoCo's warnings come here instead of being printed by the library, so the
    run's result carries the message. Warnings are detected from the data's warning
    counters whether or not the capture is on; the capture gives their text.
    """

    def __init__(self) -> None:
        self._codes = np.array([int(w) for w in _WARNINGS])
        self._seen = np.zeros(len(_WARNINGS), dtype=np.int64)
        self._total = 0
        self.messages: list[str] = []
        self._data: mujoco.MjData | None = None
        self._numbers = np.zeros(0, dtype=np.int32)
        self._depth = 0

    def record(self, message: str) -> None:
        """MuJoCo's warning callback."""
        self.messages.append(message.strip())

    def capture(self) -> None:
        """Route MuJoCo's process-wide warnings to :meth:`record` until the matching
        :meth:`release` (captures nest: the outermost release ends it)."""
        self._depth += 1
        if self._depth == 1:
            _WARNING_ROUTE.enter(self.record)

    def release(self) -> None:
        """End a :meth:`capture`; after the outermost, MuJoCo's warnings go where they
        went before, or to the newest monitor still capturing (without a capture:
        nothing)."""
        if self._depth == 0:
            return
        self._depth -= 1
        if self._depth == 0:
            _WARNING_ROUTE.leave(self.record)

    @contextlib.contextmanager
    def capturing(self) -> Iterator[None]:
        """:meth:`capture` for the ``with`` block, then :meth:`release`."""
        self.capture()
        try:
            yield
        finally:
            self.release()

    def problem(self, data: mujoco.MjData) -> str | None:
        """A message if the simulation became unstable since the last call, else None."""
        if data is not self._data:  # a live view of the data's warning counters; keep one per data
            self._data, self._numbers = data, data.warning.number
        numbers = self._numbers
        total, plain = _health(numbers, data.qpos, data.qvel)
        if total != self._total:
            self._total = total
            counts = numbers[self._codes]
            if (counts > self._seen).any():
                index = int(np.argmax(counts > self._seen))
                self._seen = counts.astype(np.int64)
                warning = list(_WARNINGS)[index]
                detail = f": {self.messages[0]}" if self.messages else ""
                return f"MuJoCo warning {warning.name} ({_WARNINGS[warning]}){detail}"
        # a plain state (every number finite and far from overflow) sums to a finite number
        if not plain and not math.isfinite(float(data.qpos.sum()) + float(data.qvel.sum())):
            return f"non-finite state at t = {data.time:.3f} s"
        return None


PLAIN_BOUND = 1e300
"""The largest magnitude :func:`_health` calls plain: a sum of fewer than 10^8 numbers no
larger than this cannot overflow."""


@numba.njit(cache=True)
def _health(numbers, qpos, qvel):  # type: ignore[no-untyped-def]
    """The total of the warning counters ``numbers``, and whether every number of
    ``qpos`` and ``qvel`` is finite and at most :data:`PLAIN_BOUND` in magnitude (then
    their sums are finite; otherwise the caller sums them as it always did)."""
    total = 0
    for count in numbers:
        total += count
    plain = len(qpos) + len(qvel) < 100_000_000
    for values in (qpos, qvel):
        for value in values:
            if not abs(value) <= PLAIN_BOUND:  # False for nan too
                plain = False
    return total, plain


class _WarningRoute:
    """Where MuJoCo's process-wide warning callback points: the handler of the newest
    monitor still capturing, or, with none, the callback found when the first began (so
    episodes that run side by side in one process, as a vector of environments does,
    each end without putting back another's finished handler)."""

    def __init__(self) -> None:
        self._handlers: list[Callable[[str], None]] = []
        self._outer: Callable[[str], None] | None = None

    def enter(self, handler: Callable[[str], None]) -> None:
        """Send warnings to ``handler`` from now on."""
        if not self._handlers:
            self._outer = mujoco.get_mju_user_warning()
        self._handlers.append(handler)
        mujoco.set_mju_user_warning(handler)

    def leave(self, handler: Callable[[str], None]) -> None:
        """Stop sending warnings to ``handler`` (entered before)."""
        handlers = self._handlers
        for index in range(len(handlers) - 1, -1, -1):
            if handlers[index] == handler:
                del handlers[index]
                break
        mujoco.set_mju_user_warning(handlers[-1] if handlers else self._outer)
        if not handlers:
            self._outer = None


_WARNING_ROUTE = _WarningRoute()
"""The one route of this process's MuJoCo warnings (nothing is set until a capture)."""
