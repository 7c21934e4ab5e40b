"""The benchmark maps travel with their licence texts, and the maps README points to them."""

from __future__ import annotations

import re

from tests.helpers import MAPS_DIR

README = MAPS_DIR / "README.md"


def _table_rows(prefix: str) -> list[str]:
    return [line for line in README.read_text().splitlines() if line.startswith(f"| {prefix}")]


def test_every_linked_licence_file_exists() -> None:
    links = re.findall(r"\]\(([^)]+)\)", README.read_text())
    local = [link for link in links if "://" not in link]
    assert {"ros_maps/LICENSE-BSD", "ros_maps/LICENSE-Apache-2.0", "movingai/ATTRIBUTION.md"} <= set(local)
    for link in local:
        assert (MAPS_DIR / link).is_file(), link


def test_each_map_row_names_its_licence_file() -> None:
    expected = {"BSD": "ros_maps/LICENSE-BSD", "Apache-2.0": "ros_maps/LICENSE-Apache-2.0"}
    ros_rows = _table_rows("ros_maps/")
    assert len(ros_rows) == 4
    for row in ros_rows:
        licence = row.split("|")[3].strip().split()[0]
        assert f"({expected[licence]})" in row, row
    movingai_rows = _table_rows("movingai/")
    assert len(movingai_rows) == 6
    assert all("(movingai/ATTRIBUTION.md)" in row for row in movingai_rows)


def test_the_licence_texts_are_the_full_texts() -> None:
    apache = (MAPS_DIR / "ros_maps" / "LICENSE-Apache-2.0").read_text()
    assert apache.split()[:5] == ["Apache", "License", "Version", "2.0,", "January"]
    for section in ("1. Definitions.", "4. Redistribution.", "9. Accepting Warranty or Additional"):
        assert section in apache
    assert "END OF TERMS AND CONDITIONS" in apache
    bsd = (MAPS_DIR / "ros_maps" / "LICENSE-BSD").read_text()
    assert "Copyright (c) 2011, Willow Garage, Inc." in bsd
    assert "willow-2010-02-18-0.10.pgm" in bsd
    assert bsd.count("* Redistributions") == 2 and "Neither the name of the Willow Garage, Inc." in bsd
    attribution = " ".join((MAPS_DIR / "movingai" / "ATTRIBUTION.md").read_text().split())
    assert "Open Data Commons Attribution License" in attribution
    assert "https://opendatacommons.org/licenses/by/1-0/" in attribution
