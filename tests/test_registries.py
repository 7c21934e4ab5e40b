"""Plugin registries can be passed explicitly where planners and controllers are made;
the process-wide ones stay the default, and a registry of one's own keeps its entries
to itself."""

from __future__ import annotations

from dataclasses import dataclass

import pytest

from robot_nav.control import ControllerConfig, ControllerEntry, PurePursuitController, PurePursuitParams
from robot_nav.control.registry import (
    CONTROLLER_GROUP,
    controller_names,
    controller_registry,
    make_controller,
)
from robot_nav.errors import UnknownName
from robot_nav.planning import PlannerEntry
from robot_nav.planning.planners import AStarParams, AStarPlanner
from robot_nav.planning.registry import (
    bundled_planner_names,
    make_planner,
    planner_entry,
    planner_names,
    planner_registry,
    register_planner,
)
from robot_nav.plugins import PluginRegistry
from tests.helpers import grid_from_rows


@dataclass(frozen=True)
class _LabelledAStar:
    """An A* planner with a label, to tell it from the bundled one."""

    label: str = "own"


def _labelled(params: _LabelledAStar) -> AStarPlanner:
    planner = AStarPlanner(AStarParams())
    planner.label = params.label  # type: ignore[attr-defined]
    return planner


def test_a_copied_registry_keeps_its_registrations_to_itself() -> None:
    own = planner_registry().copy()
    register_planner("labelled_astar", PlannerEntry(_LabelledAStar, _labelled), own)
    assert "labelled_astar" in planner_names(own) and "labelled_astar" in bundled_planner_names(own)
    assert "labelled_astar" not in planner_names()
    with pytest.raises(UnknownName, match="labelled_astar"):
        make_planner("labelled_astar")
    planner = make_planner("labelled_astar", own)
    assert planner.label == "own"  # type: ignore[attr-defined]
    grid = grid_from_rows(["....", ".##.", "...."])
    expected = make_planner("astar").plan(grid, (0, 0), (2, 3))
    assert planner.plan(grid, (0, 0), (2, 3)).length_cells == expected.length_cells
    # the copy has every bundled entry, resolved to the same objects
    assert planner_entry("astar", own) is planner_entry("astar")


def test_a_registry_passed_to_make_controller_decides_what_is_built() -> None:
    built: list[PurePursuitParams] = []

    def build(params: PurePursuitParams, costmap: object) -> PurePursuitController:
        built.append(params)
        return PurePursuitController(params)

    entries = {"pure_pursuit": ControllerEntry(PurePursuitParams, build)}
    own = PluginRegistry("controller", CONTROLLER_GROUP, ControllerEntry, entries)
    config = ControllerConfig("pure_pursuit")
    assert isinstance(make_controller(config, None, own), PurePursuitController)
    assert built == [config.params]
    make_controller(config)  # the process-wide registry: the bundled build, not this one
    assert len(built) == 1
    names = controller_names(own)
    assert names[0] == "pure_pursuit" and "regulated_pure_pursuit" not in names
    assert controller_registry().resolve("pure_pursuit").build is not build  # nothing leaked


def test_unregister_forgets_only_what_was_registered() -> None:
    own = planner_registry().copy()
    register_planner("forgotten_astar", PlannerEntry(_LabelledAStar, _labelled), own)
    own.unregister("forgotten_astar")
    assert "forgotten_astar" not in own.names()
    with pytest.raises(ValueError, match="forgotten_astar"):
        own.unregister("forgotten_astar")
    with pytest.raises(ValueError, match="astar"):
        own.unregister("astar")
