"""``robot-nav run`` shows its ``add --video`` hint once per user."""

from __future__ import annotations

from pathlib import Path

import pytest

from robot_nav.cli import main
from tests.helpers import REPO_ROOT

HINT = "add --video to also write an MP4"


def _short_scenario(folder: Path) -> Path:
    path = folder / "short.yaml"
    scene = REPO_ROOT / "assets" / "scenes" / "apartment_hidden_box.xml"
    path.write_text(
        f"scene: {scene}\nnavigation: {{mode: static}}\nstart: [5.3, 3.6, -0.6]\ngoal: [8.0, 1.6]\n"
        "limits: {time: 0.5}\nexpect: timeout\n"
    )
    return path


def _run_output(scenario: Path, out: Path, capsys: pytest.CaptureFixture[str]) -> str:
    assert main(["run", str(scenario), "--out", str(out)]) == 0
    return capsys.readouterr().out


def test_the_video_hint_shows_on_the_first_run_only(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    scenario = _short_scenario(tmp_path)
    assert HINT in _run_output(scenario, tmp_path / "out", capsys)
    assert HINT not in _run_output(scenario, tmp_path / "out", capsys)
    assert (tmp_path / "cache" / "robot_nav" / "hints" / "run-video").is_file()


def test_an_unwritable_cache_shows_the_hint_and_is_no_error(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    blocked = tmp_path / "cache"
    blocked.write_text("a file, so no folder can be made here")
    monkeypatch.setenv("XDG_CACHE_HOME", str(blocked))
    scenario = _short_scenario(tmp_path)
    assert HINT in _run_output(scenario, tmp_path / "out", capsys)
    assert HINT in _run_output(scenario, tmp_path / "out", capsys)
