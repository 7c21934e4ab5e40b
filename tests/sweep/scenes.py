"""A tiny walled room for sweep tests: episodes there last a few sim seconds."""

from __future__ import annotations

from pathlib import Path

ROOM_XML = """
<mujoco model="room">
  <option timestep="0.002" integrator="implicitfast"/>
  <worldbody>
    <geom name="floor" type="plane" size="4 3 0.1"/>
    <geom name="north" type="box" size="3.1 0.05 0.3" pos="0 2.05 0.3"/>
    <geom name="south" type="box" size="3.1 0.05 0.3" pos="0 -2.05 0.3"/>
    <geom name="east" type="box" size="0.05 2.1 0.3" pos="3.05 0 0.3"/>
    <geom name="west" type="box" size="0.05 2.1 0.3" pos="-3.05 0 0.3"/>
    <geom name="crate" type="box" size="0.4 0.4 0.3" pos="0 0 0.3"/>
  </worldbody>
</mujoco>
"""


def write_room_sweep(folder: Path, body: str = "", name: str = "room") -> Path:
    """Write ``room.xml`` and a sweep file ``<name>.yaml`` over it; ``body`` adds keys
    (a ``tasks`` line replaces the default one)."""
    (folder / "room.xml").write_text(ROOM_XML)
    tasks = "" if "tasks:" in body else "tasks: {count: 4, seed: 3, min_distance: 1.5, clearance: 0.3}\n"
    path = folder / f"{name}.yaml"
    path.write_text(f"name: {name}\nscene: room.xml\n{tasks}limits: {{time: 30}}\n{body}")
    return path
