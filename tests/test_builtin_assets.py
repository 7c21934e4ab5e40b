"""Finding the shipped robots and scenes (robot_nav.assets) and naming them in a scenario
file as ``builtin:scenes/...`` / ``builtin:robots/...``."""

from __future__ import annotations

from pathlib import Path

import pytest

import robot_nav
from robot_nav import assets
from robot_nav.assets import asset_path, assets_root, builtin_path, include_fragments, shipped_assets
from robot_nav.errors import ScenarioError, SceneError
from robot_nav.scenario import DocumentReader, scenario_from_dict
from tests.helpers import REPO_ROOT

TASK = {"start": [1.0, 2.6, 0.0], "goal": [15.2, 6.6]}


def _one_line(exc: pytest.ExceptionInfo) -> str:
    message = str(exc.value)
    assert "\n" not in message
    return message


def test_a_checkout_finds_its_top_level_assets_folder() -> None:
    assert Path(robot_nav.__file__).resolve().is_relative_to(REPO_ROOT)  # this copy is the checkout
    assert assets_root() == REPO_ROOT / "assets"
    assert asset_path("robots/diffbot.xml") == REPO_ROOT / "assets" / "robots" / "diffbot.xml"
    shipped = shipped_assets()
    assert "robots/diffbot.xml" in shipped and "scenes/office.xml" in shipped
    assert not [name for name in shipped if name.startswith("maps/")]
    assert shipped_assets("robots") == [name for name in shipped if name.startswith("robots/")]


def test_the_listing_leaves_out_include_fragments_which_still_resolve() -> None:
    # common.xml has no worldbody and the scenes include it; apartment.xml and office.xml are
    # included by their variants but are scenes of their own.
    assert list(include_fragments()) == ["scenes/common.xml"]
    assert "scenes/common.xml" not in shipped_assets() and "scenes/common.xml" not in shipped_assets("scenes")
    assert {"scenes/apartment.xml", "scenes/office.xml", "scenes/apartment_hidden_box.xml"} <= set(
        shipped_assets("scenes")
    )
    assert asset_path("scenes/common.xml") == REPO_ROOT / "assets" / "scenes" / "common.xml"


def test_a_fragment_is_an_included_file_without_a_worldbody(tmp_path: Path, monkeypatch) -> None:
    root = tmp_path / "robot_nav" / "_assets"
    files = {
        "robots/bot.xml": '<mujoco><include file="parts/wheel.xml"/><worldbody/></mujoco>',
        "robots/parts/wheel.xml": "<mujoco><default/></mujoco>",
        "scenes/room.xml": '<mujoco><include file="look.xml"/><worldbody><geom/></worldbody></mujoco>',
        "scenes/look.xml": "<mujoco><asset/></mujoco>",
        "scenes/room_cluttered.xml": '<mujoco><include file="room.xml"/><worldbody/></mujoco>',
        "scenes/unused.xml": "<mujoco><asset/></mujoco>",  # included by nothing: listed
        "scenes/broken.xml": "<mujoco><include file='look.xml'>",  # not XML: listed, includes nothing
        "scenes/textures/floor.png": "",
    }
    for name, text in files.items():
        (root / name).parent.mkdir(parents=True, exist_ok=True)
        (root / name).write_text(text)
    monkeypatch.setattr(assets, "files", lambda name: root.parent)
    assert include_fragments() == {
        "robots/parts/wheel.xml": ["robots/bot.xml"],
        "scenes/look.xml": ["scenes/room.xml"],
    }
    assert shipped_assets() == [
        "robots/bot.xml",
        "scenes/broken.xml",
        "scenes/room.xml",
        "scenes/room_cluttered.xml",
        "scenes/unused.xml",
    ]


def test_a_builtin_include_fragment_is_refused_in_one_line(tmp_path: Path) -> None:
    with pytest.raises(ScenarioError) as exc:
        scenario_from_dict({"scene": "builtin:scenes/common.xml", **TASK}, tmp_path / "mine.yaml")
    message = _one_line(exc)
    assert message.startswith(
        f"{tmp_path / 'mine.yaml'}: key 'scene': builtin:scenes/common.xml is an include fragment "
        "(included by scenes/apartment.xml, scenes/office.xml, scenes/warehouse.xml), "
        "not a scene or robot of its own; robot_nav ships builtin:scenes/apartment.xml, "
    )
    assert message.count("common.xml") == 1


def test_packaged_assets_come_before_the_checkout(tmp_path: Path, monkeypatch) -> None:
    package = tmp_path / "robot_nav"
    for folder in ("robots", "scenes"):
        (package / "_assets" / folder).mkdir(parents=True)
    (package / "_assets" / "robots" / "diffbot.xml").write_text("<mujoco/>")
    monkeypatch.setattr(assets, "files", lambda name: package)
    assert assets_root() == package / "_assets"
    assert asset_path("robots/diffbot.xml") == package / "_assets" / "robots" / "diffbot.xml"


def test_no_assets_at_all_says_to_reinstall(tmp_path: Path, monkeypatch) -> None:
    monkeypatch.setattr(assets, "files", lambda name: tmp_path / "site" / "robot_nav")
    monkeypatch.setattr(assets, "_CHECKOUT_ASSETS", tmp_path / "assets")
    with pytest.raises(SceneError) as exc:
        asset_path("robots/diffbot.xml")
    assert "assets are missing" in _one_line(exc) and "reinstall robot_nav" in str(exc.value)
    with pytest.raises(ScenarioError) as exc:
        scenario_from_dict({"scene": "builtin:scenes/office.xml", **TASK}, tmp_path / "mine.yaml")
    message = _one_line(exc)
    assert message.startswith(f"{tmp_path / 'mine.yaml'}: key 'scene': ") and "reinstall" in message


def test_a_scenario_outside_the_checkout_names_a_bundled_scene(tmp_path: Path) -> None:
    scenario = scenario_from_dict({"scene": "builtin:scenes/office.xml", **TASK}, tmp_path / "mine.yaml")
    assert scenario.world.scene == assets_root() / "scenes" / "office.xml"
    assert scenario.world.scene.is_file()


@pytest.mark.parametrize("key", ["robot", "robot.file"])
def test_a_builtin_robot_resolves_for_either_robot_key(tmp_path: Path, key: str) -> None:
    reader = DocumentReader(tmp_path / "mine.yaml")
    assert reader.file("builtin:robots/diffbot.xml", key) == asset_path("robots/diffbot.xml")


def test_a_relative_path_is_still_relative_to_the_scenario(tmp_path: Path) -> None:
    (tmp_path / "builtin").mkdir()  # a folder called builtin is no prefix: no colon
    (tmp_path / "builtin" / "room.xml").write_text("<mujoco/>")
    assert DocumentReader(tmp_path / "mine.yaml").file("builtin/room.xml", "scene") == (
        tmp_path / "builtin" / "room.xml"
    )


def test_an_unknown_builtin_scene_names_the_key_and_lists_the_shipped_scenes(tmp_path: Path) -> None:
    with pytest.raises(ScenarioError) as exc:
        scenario_from_dict({"scene": "builtin:scenes/nope.xml", **TASK}, tmp_path / "mine.yaml")
    message = _one_line(exc)
    assert message.startswith(f"{tmp_path / 'mine.yaml'}: key 'scene': unknown builtin:scenes/nope.xml;")
    for name in shipped_assets("scenes"):
        assert f"builtin:{name}" in message
    assert "robots/" not in message and "common.xml" not in message


def test_an_unknown_builtin_robot_lists_the_shipped_robots(tmp_path: Path) -> None:
    with pytest.raises(ScenarioError) as exc:
        DocumentReader(tmp_path / "mine.yaml").file("builtin:robots/nope.xml", "robot")
    message = _one_line(exc)
    assert "key 'robot': unknown builtin:robots/nope.xml; robot_nav ships builtin:robots/" in message
    for name in shipped_assets("robots"):
        assert f"builtin:{name}" in message
    assert "scenes/" not in message


@pytest.mark.parametrize(
    "value", ["builtin:", "builtin:office.xml", "builtin:maps/README.md", "builtin:../scenarios/x.yaml"]
)
def test_a_builtin_outside_the_shipped_folders_lists_everything(tmp_path: Path, value: str) -> None:
    with pytest.raises(ScenarioError) as exc:
        DocumentReader(tmp_path / "mine.yaml").file(value, "scene")
    message = _one_line(exc)
    assert f"key 'scene': unknown {value};" in message
    assert "builtin:robots/diffbot.xml" in message and "builtin:scenes/office.xml" in message
    assert "common.xml" not in message


@pytest.mark.parametrize("relative", ["scenes/../../pyproject.toml", "/etc/hostname", "robots\\diffbot.xml"])
def test_asset_path_stays_inside_the_assets(relative: str) -> None:
    with pytest.raises(SceneError) as exc:
        asset_path(relative)
    message = _one_line(exc)
    assert "is not a shipped asset" in message and "scenes/office.xml" in message
    assert "common.xml" not in message


def test_builtin_path_takes_the_prefix_or_not() -> None:
    assert builtin_path("builtin:scenes/office.xml") == builtin_path("scenes/office.xml")
