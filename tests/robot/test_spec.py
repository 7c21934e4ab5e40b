"""The scenario's ``robot`` key: a file with the built-in names, or a mapping naming the
parts; a bad entry is one ScenarioError naming its key."""

from __future__ import annotations

from pathlib import Path

import pytest

from robot_nav.errors import ParameterError, ScenarioError
from robot_nav.robot.spec import RobotSpec
from robot_nav.scenario import load_scenario
from tests.helpers import REPO_ROOT

SCENE = REPO_ROOT / "assets" / "scenes" / "warehouse.xml"
CARRIER = REPO_ROOT / "assets" / "robots" / "carrier.xml"


def load(tmp_path: Path, robot: str) -> RobotSpec:
    path = tmp_path / "case.yaml"
    path.write_text(f"scene: {SCENE}\nstart: [1, 2, 0]\ngoal: [3, 4]\nrobot: {robot}\n")
    return load_scenario(path).world.robot


def test_a_file_keeps_the_builtin_names(tmp_path: Path) -> None:
    assert load(tmp_path, str(CARRIER)) == RobotSpec(file=CARRIER)


def test_a_mapping_names_the_parts(tmp_path: Path) -> None:
    spec = load(
        tmp_path,
        f"{{file: {CARRIER}, base: carrier, left_wheel: wheel_l, right_wheel: wheel_r, "
        "left_actuator: drive_l, right_actuator: drive_r, motor_kv: 2}",
    )
    assert spec == RobotSpec(CARRIER, "carrier", "wheel_l", "wheel_r", "drive_l", "drive_r", 2.0)


def test_a_mapping_without_file_renames_the_builtin_robot(tmp_path: Path) -> None:
    assert load(tmp_path, "{base: chassis}") == RobotSpec(base="chassis")


def test_the_spec_checks_its_own_values() -> None:
    with pytest.raises(ParameterError, match=r"^RobotSpec\.motor_kv: must be > 0"):
        RobotSpec(motor_kv=0.0)
    with pytest.raises(ParameterError, match=r"^RobotSpec\.left_wheel: expected the name of a part"):
        RobotSpec(left_wheel="")


@pytest.mark.parametrize(
    ("robot", "key"),
    [
        ("{file: nowhere.xml}", "robot.file"),
        ("{wheels: 2}", "robot.wheels"),
        ("{base: 3}", "robot.base"),
        ("{left_wheel: ''}", "robot.left_wheel"),
        ("{motor_kv: -1}", "robot.motor_kv"),
        ("[a, b]", "robot"),
    ],
)
def test_a_bad_robot_entry_names_its_key(tmp_path: Path, robot: str, key: str) -> None:
    with pytest.raises(ScenarioError, match=rf"case\.yaml: key '{key}'"):
        load(tmp_path, robot)


@pytest.mark.parametrize(
    "path",
    [
        *sorted((REPO_ROOT / "scenarios").glob("warehouse_carrier_*.yaml")),
        REPO_ROOT / "scenarios" / "sweeps" / "warehouse_carrier_random.yaml",
    ],
    ids=lambda path: path.stem,
)
def test_the_bundled_carrier_files_name_its_parts(path: Path) -> None:
    from robot_nav.sweep.spec import load_sweep

    world = load_sweep(path).world if path.parent.name == "sweeps" else load_scenario(path).world
    assert world.robot == RobotSpec(CARRIER, "carrier", "wheel_l", "wheel_r", "drive_l", "drive_r")
