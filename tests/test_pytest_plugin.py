"""The pytest plugin: scenario and sweep files collected as test items with
``--robot-nav``, their failures explained, pytest's own options working on them."""

import importlib.metadata
from pathlib import Path

import pytest

from tests.sweep.scenes import ROOM_XML, write_room_sweep
from tests.timeouts import RUN_S

pytest_plugins = ["pytester"]

HIDDEN_BOX = '<geom name="hidden" type="box" size="0.2 0.6 0.3" pos="0.9 -1.0 0.3" group="3"/>'


def _room(folder: Path, extra_geoms: str = "") -> None:
    (folder / "room.xml").write_text(ROOM_XML.replace("</worldbody>", extra_geoms + "</worldbody>"))


def _scenario(folder: Path, name: str, body: str) -> None:
    (folder / f"{name}.yaml").write_text(
        f"scene: room.xml\nstart: [-2.0, -1.0, 0.0]\ngoal: [2.0, -1.0]\nlimits: {{time: 30}}\n{body}"
    )


def test_the_plugin_is_registered_under_pytest11() -> None:
    names = {entry.value for entry in importlib.metadata.entry_points(group="pytest11")}
    assert "robot_nav.pytest_plugin" in names


@pytest.mark.slow  # tens of seconds or more (subprocesses, sweeps or many examples)
def test_scenarios_pass_and_fail_with_their_expectation(pytester: pytest.Pytester) -> None:
    _room(pytester.path, HIDDEN_BOX)
    _scenario(pytester.path, "goes_round", "expect: reached\n")
    _scenario(pytester.path, "blind", "navigation: {mode: static}\nexpect: reached\n")
    _scenario(pytester.path, "broken", "planner: {method: nope}\n")
    result = pytester.runpytest_subprocess(
        "--robot-nav", str(pytester.path), "--junitxml", "report.xml", timeout=RUN_S
    )
    result.assert_outcomes(passed=1, failed=2)
    text = result.stdout.str()
    assert "blind.yaml: outcome collision, expected reached; arrival none" in text
    assert "collision at" in text and "robot/" in text and "with hidden" in text
    assert "broken.yaml: key 'planner.method': unknown planner 'nope'" in text
    assert "Traceback" not in text
    assert (pytester.path / "report.xml").read_text().count("<testcase") == 3


@pytest.mark.slow  # tens of seconds or more (subprocesses, sweeps or many examples)
def test_selection_and_stop_at_first_failure_work(pytester: pytest.Pytester) -> None:
    _room(pytester.path)
    _scenario(pytester.path, "a_fails", "expect: collision\n")
    _scenario(pytester.path, "b_passes", "expect: reached\n")
    pytester.runpytest_subprocess(
        "--robot-nav", str(pytester.path), "-k", "b_passes", timeout=RUN_S
    ).assert_outcomes(passed=1)
    pytester.runpytest_subprocess("--robot-nav", str(pytester.path), "-x", timeout=RUN_S).assert_outcomes(
        failed=1
    )


def test_without_the_option_yaml_files_are_not_collected(pytester: pytest.Pytester) -> None:
    _room(pytester.path)
    _scenario(pytester.path, "plain", "expect: reached\n")
    result = pytester.runpytest_subprocess(str(pytester.path), timeout=RUN_S)
    result.assert_outcomes()
    assert "no tests ran" in result.stdout.str()


@pytest.mark.slow  # tens of seconds or more (subprocesses, sweeps or many examples)
def test_a_sweep_file_is_one_item_judged_by_its_expect(pytester: pytest.Pytester) -> None:
    write_room_sweep(
        pytester.path,
        "tasks: {count: 2, seed: 3, min_distance: 1.5, clearance: 0.3}\n"
        "expect: {min_success: 1.0, max_collisions: 0}\n",
        name="room_sweep",
    )
    pytester.runpytest_subprocess("--robot-nav", str(pytester.path), timeout=RUN_S).assert_outcomes(passed=1)
    # a 1 s limit: no task can be reached, so the sweep misses its expectation
    write_room_sweep(
        pytester.path,
        "tasks: {count: 2, seed: 3, min_distance: 1.5, clearance: 0.3}\n"
        "limits: {time: 1}\nexpect: {min_success: 1.0}\n",
        name="room_sweep",
    )
    result = pytester.runpytest_subprocess("--robot-nav", str(pytester.path), timeout=RUN_S)
    result.assert_outcomes(failed=1)
    assert "success 0.0 %" in result.stdout.str() and "expected success >= 100.0 %" in result.stdout.str()
