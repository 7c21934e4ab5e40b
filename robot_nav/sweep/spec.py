"""Sweep files: a scenario file whose ``start`` and ``goal`` are replaced by ``tasks``, the
recipe for drawing random start/goal pairs, and an optional verdict over all of them.

::

    name: office_random
    scene: ../assets/scenes/office.xml
    tasks: {count: 200, seed: 1, min_distance: 3.0, clearance: 0.3}  # metres
    controller: {desired_linear_vel: 0.5}
    limits: {time: 120}
    expect: {min_success: 0.99, max_collisions: 0}                  # optional

``tasks`` also takes ``min_path_ratio`` (the shortest path at least that many times the
straight line) and ``path_length: [shortest, longest]`` (metres of shortest path). Instead
of ``scene``, ``worlds`` runs ``tasks.count`` tasks in each of many worlds::

    worlds: {generator: {preset: office, rooms: 8, loop_probability: 0.5}, count: 100, seed: 7}
    worlds: [../scenes/a.xml, ../scenes/b.xml]      # or {folder: ../scenes}
    worlds: {barn: {mapped: false}}                 # BARN's 300 (robot_nav.benchmarks.barn_worlds)

Every other key is a scenario key, validated by the same code with the same defaults.
The settings this reads into are in :mod:`robot_nav.sweep.settings`.
"""

from __future__ import annotations

import dataclasses
import functools
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from robot_nav.benchmarks.barn_worlds import read_barn_worlds
from robot_nav.config.params import yaml_keys
from robot_nav.scenario import (
    SHARED_KEYS,
    DocumentReader,
    apply_overrides,
    find_scenarios,
    load_document,
    read_name,
    read_settings,
)
from robot_nav.sweep.settings import GeneratedWorlds, SceneWorlds, Sweep, SweepExpect, TaskParams, Worlds
from robot_nav.worlds.params import PRESET_NAMES, BuildingParams, FurnitureMix, building_preset

_WORLDS_KEYS = {"generator", "folder", "scenes", "barn", *yaml_keys(GeneratedWorlds)}
GENERATED_SCENE = Path("(generated worlds)")
"""The template scene of a sweep over generated worlds (each world has its own file)."""


def is_sweep_document(doc: Any) -> bool:
    """Whether a parsed YAML document is a sweep (it has ``tasks``) rather than a scenario."""
    return isinstance(doc, dict) and "tasks" in doc


def _tasks(reader: DocumentReader, raw: Any) -> TaskParams:
    if raw is None:
        raise reader.fail("tasks", "missing; a sweep needs {count, seed, min_distance, clearance}")
    return reader.params(reader.mapping(raw, "tasks", yaml_keys(TaskParams)), "tasks", TaskParams)


def _generator(reader: DocumentReader, raw: Any) -> BuildingParams:
    """``worlds.generator``: a preset (``apartment``, the default, or ``office``) and the
    options it changes (:class:`~robot_nav.worlds.params.BuildingParams`' keys, and
    ``furniture`` weights)."""
    section = BuildingParams.SECTION
    doc = reader.mapping(raw, section, [*yaml_keys(BuildingParams), "preset", "furniture"])
    preset = doc.get("preset", "apartment")
    if preset not in PRESET_NAMES:
        raise reader.fail(f"{section}.preset", f"expected one of {', '.join(PRESET_NAMES)}, got {preset!r}")
    base = building_preset(preset)
    mix = reader.mapping(doc.get("furniture"), FurnitureMix.SECTION, yaml_keys(FurnitureMix))
    furniture = reader.params(
        mix, FurnitureMix.SECTION, FurnitureMix, base=functools.partial(dataclasses.replace, base.furniture)
    )
    change = functools.partial(dataclasses.replace, base, furniture=furniture)
    return reader.params(doc, section, BuildingParams, {"preset", "furniture"}, base=change)


def _worlds(reader: DocumentReader, raw: Any) -> Worlds:
    """``worlds``: ``{generator: {...}, count, seed}``, a list of scene files, or
    ``{folder: PATH}`` (every ``*.xml`` in it, sorted)."""
    if isinstance(raw, list):
        return SceneWorlds(tuple(reader.file(item, f"worlds[{i}]") for i, item in enumerate(raw)))
    doc = reader.mapping(raw, "worlds", _WORLDS_KEYS)
    if "barn" in doc:  # BARN's worlds: robot_nav.benchmarks.barn_worlds
        if set(doc) != {"barn"}:
            raise reader.fail("worlds", "BARN's worlds take their options under worlds.barn")
        return read_barn_worlds(reader, doc["barn"])
    if "folder" in doc:
        if set(doc) != {"folder"}:
            raise reader.fail("worlds", "a folder of scenes takes no other key")
        folder = (reader.folder / str(doc["folder"])).resolve()
        scenes = tuple(sorted(folder.glob("*.xml"))) if folder.is_dir() else ()
        if not scenes:
            raise reader.fail("worlds.folder", f"{folder} holds no *.xml scene")
        return SceneWorlds(scenes)
    if "generator" not in doc:
        raise reader.fail(
            "worlds", "expected {generator: {...}, count, seed}, a list of scene files or {folder: PATH}"
        )
    building = _generator(reader, doc["generator"])
    if "count" not in doc:
        raise reader.fail("worlds.count", "missing; say how many worlds to generate")
    return reader.params(
        doc, "worlds", GeneratedWorlds, {"generator", "folder", "scenes"}, given={"building": building}
    )


def _expect(reader: DocumentReader, raw: Any) -> SweepExpect | None:
    if raw is None:
        return None
    return reader.params(reader.mapping(raw, "expect", yaml_keys(SweepExpect)), "expect", SweepExpect)


def sweep_from_dict(doc: Any, source: Path | None = None, overrides: Sequence[str] = ()) -> Sweep:
    """Validate a parsed sweep document (read with the ``--set`` ``overrides``, which the
    sweep records). Raises ScenarioError naming the file and key."""
    reader = DocumentReader(source)
    doc = reader.mapping(doc, "", SHARED_KEYS | {"name", "tasks", "expect", "worlds"})
    name = read_name(reader, doc, source, "sweep")
    tasks = _tasks(reader, doc.get("tasks"))
    worlds = None
    scene = None
    if "worlds" in doc:
        if "scene" in doc:
            raise reader.fail("worlds", "give either scene (one world) or worlds (many), not both")
        worlds = _worlds(reader, doc["worlds"])
        scene = worlds.scenes[0] if isinstance(worlds, SceneWorlds) else GENERATED_SCENE
    world, episode = read_settings(reader, doc, scene)
    expect = _expect(reader, doc.get("expect"))
    return reader.build(
        Sweep,
        "",
        name=name,
        source=source,
        world=world,
        tasks=tasks,
        episode=episode,
        expect=expect,
        overrides=tuple(overrides),
        worlds=worlds,
    )


def load_sweep(path: str | Path, overrides: Sequence[str] = ()) -> Sweep:
    """Read and validate a sweep file, with the ``--set`` ``overrides`` applied. Raises
    ScenarioError, also for a scenario file (one with ``start`` and ``goal`` but no
    ``tasks``)."""
    path, doc = load_document(path)
    if isinstance(doc, dict) and "tasks" not in doc and ("start" in doc or "goal" in doc):
        raise DocumentReader(Path(path)).fail(
            "tasks", "missing; this is a scenario file (start/goal), run it with 'robot-nav run'"
        )
    return sweep_from_dict(apply_overrides(doc, overrides, str(path)), path, overrides)


def find_sweeps(paths: list[str | Path]) -> list[Path]:
    """Sweep files named directly or found (``*.yaml``, sorted) in folders. Raises
    ScenarioError for a path that does not exist or a folder with none."""
    return find_scenarios(paths)
