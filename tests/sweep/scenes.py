"""A tiny walled room for sweep tests: episodes there last a few sim seconds."""

from __future__ import annotations

from pathlib import Path


def walled_room(name: str, half_x_m: float, half_y_m: float, inside: str = "") -> str:
    """MJCF of a room centred on the origin, ``2 half_x_m`` by ``2 half_y_m`` inside its
    0.1 m walls (0.6 m high), with the geoms ``inside`` added."""
    wall_x_m, wall_y_m = half_x_m + 0.05, half_y_m + 0.05
    return f"""
<mujoco model="{name}">
  <option timestep="0.002" integrator="implicitfast"/>
  <worldbody>
    <geom name="floor" type="plane" size="{half_x_m + 1:g} {half_y_m + 1:g} 0.1"/>
    <geom name="north" type="box" size="{half_x_m + 0.1:g} 0.05 0.3" pos="0 {wall_y_m:g} 0.3"/>
    <geom name="south" type="box" size="{half_x_m + 0.1:g} 0.05 0.3" pos="0 {-wall_y_m:g} 0.3"/>
    <geom name="east" type="box" size="0.05 {half_y_m + 0.1:g} 0.3" pos="{wall_x_m:g} 0 0.3"/>
    <geom name="west" type="box" size="0.05 {half_y_m + 0.1:g} 0.3" pos="{-wall_x_m:g} 0 0.3"/>
    {inside}
  </worldbody>
</mujoco>
"""


ROOM_XML = walled_room("room", 3.0, 2.0, '<geom name="crate" type="box" size="0.4 0.4 0.3" pos="0 0 0.3"/>')


def write_room_sweep(folder: Path, body: str = "", name: str = "room") -> Path:
    """Write ``room.xml`` and a sweep file ``<name>.yaml`` over it; ``body`` adds keys
    (a ``tasks`` line replaces the default one)."""
    (folder / "room.xml").write_text(ROOM_XML)
    tasks = "" if "tasks:" in body else "tasks: {count: 4, seed: 3, min_distance: 1.5, clearance: 0.3}\n"
    path = folder / f"{name}.yaml"
    path.write_text(f"name: {name}\nscene: room.xml\n{tasks}limits: {{time: 30}}\n{body}")
    return path
