"""``robot-nav import-map`` names the map file and the option's flag for a bad option,
and the map's YAML file and key for a bad map."""

from __future__ import annotations

from pathlib import Path

import pytest

from robot_nav.cli import main


def _map(folder: Path, yaml_text: str) -> Path:
    (folder / "room.pgm").write_bytes(b"P5\n3 2\n255\n" + bytes([0, 254, 0, 0, 254, 0]))
    path = folder / "room.yaml"
    path.write_text(yaml_text)
    return path


def test_a_bad_option_names_the_map_and_the_flag(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = _map(tmp_path, "image: room.pgm\nresolution: 0.5\norigin: [0.0, 0.0, 0.0]\n")
    out = tmp_path / "world.xml"
    assert main(["import-map", str(path), "--out", str(out), "--wall-height", "0.1"]) == 2
    error = capsys.readouterr().err
    assert f"{path}: option --wall-height: 0.1 m is below a scanner's height; use at least 0.2" in error
    assert main(["import-map", str(path), "--out", str(out), "--crop-margin", "-1"]) == 2
    assert f"{path}: option --crop-margin: " in capsys.readouterr().err
    assert not out.exists()


def test_a_bad_map_key_names_the_file_and_key(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = _map(tmp_path, "image: room.pgm\nresolution: 0\norigin: [0.0, 0.0, 0.0]\n")
    assert main(["import-map", str(path), "--out", str(tmp_path / "world.xml")]) == 2
    assert f"{path}: key 'resolution': must be positive metres per pixel, got 0" in capsys.readouterr().err
