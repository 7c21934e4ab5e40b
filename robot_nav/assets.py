"""The data robot_nav ships beside its code: the built-in robots and the bundled scenes.

In a checkout (and an editable install) they are the repository's top-level ``assets/``
folder; an installed wheel carries ``assets/robots/`` and ``assets/scenes/`` as the
package data ``robot_nav/_assets/`` (pyproject.toml maps the one onto the other; the
benchmark maps under ``assets/maps/`` stay out of the wheel). :func:`asset_path` finds a
file in whichever of the two this copy of robot_nav has, the packaged one first.

Scenario files name a shipped file as ``builtin:`` + its path here, for example
``scene: builtin:scenes/office.xml`` (:data:`BUILTIN_PREFIX`). An include fragment such as
``scenes/common.xml`` (a file another shipped file ``<include>``s, with no ``<worldbody>``
of its own) ships too, for the scenes that include it, but is neither listed by
:func:`shipped_assets` nor accepted as a ``builtin:`` name.
"""

from __future__ import annotations

import xml.etree.ElementTree as ElementTree
from importlib.resources import files
from pathlib import Path, PurePosixPath

from robot_nav.errors import SceneError

BUILTIN_PREFIX = "builtin:"
"""The prefix that makes a scenario's file value a path under :func:`assets_root`."""

ASSET_FOLDERS = ("robots", "scenes")
"""The folders robot_nav ships (``assets/maps/`` is benchmark data, not shipped)."""

PACKAGED_ASSETS = "_assets"
"""The folder inside the installed ``robot_nav`` package that holds a wheel's assets."""

_CHECKOUT_ASSETS = Path(__file__).resolve().parents[1] / "assets"


def _has_assets(folder: Path) -> bool:
    """Whether ``folder`` holds the shipped folders (``robots/`` and ``scenes/``)."""
    return all((folder / name).is_dir() for name in ASSET_FOLDERS)


def _packaged_assets() -> Path | None:
    """The installed wheel's ``robot_nav/_assets/`` folder, or None when this copy of
    robot_nav has none (a checkout, an editable install, or a package inside a zip)."""
    root = files("robot_nav") / PACKAGED_ASSETS
    # A wheel installed by pip is a folder on disk; MuJoCo needs real files, so a package
    # imported from a zip archive counts as having none.
    return root if isinstance(root, Path) and _has_assets(root) else None


def assets_root() -> Path:
    """The folder holding ``robots/`` and ``scenes/``: an installed wheel's
    ``robot_nav/_assets/``, else the checkout's ``assets/``. Raises SceneError when this
    copy of robot_nav has neither."""
    packaged = _packaged_assets()
    if packaged is not None:
        return packaged
    if _has_assets(_CHECKOUT_ASSETS):
        return _CHECKOUT_ASSETS
    looked = Path(str(files("robot_nav"))) / PACKAGED_ASSETS
    raise SceneError(
        f"robot_nav's assets are missing (looked in {looked} and {_CHECKOUT_ASSETS}); "
        "reinstall robot_nav ('pip install .' or 'pip install -e .' from a checkout)"
    )


def _model_files(root: Path, folders: tuple[str, ...]) -> list[Path]:
    """The MJCF files directly in ``root``'s ``folders`` (not those in subfolders: meshes,
    textures and the like)."""
    return sorted(path for name in folders for path in (root / name).glob("*.xml") if path.is_file())


def _parse(path: Path) -> ElementTree.Element | None:
    """``path``'s XML root element, or None when it is not well-formed XML."""
    try:
        return ElementTree.parse(path).getroot()
    except (ElementTree.ParseError, OSError):
        return None


def include_fragments(root: Path | None = None) -> dict[str, list[str]]:
    """The shipped include fragments, each with the shipped files that include it:
    ``{"scenes/common.xml": ["scenes/apartment.xml", ...]}``.

    A fragment is a file that another shipped MJCF file names in an ``<include file=...>``
    element (resolved against the including file's folder) and that has no ``<worldbody>``
    of its own. A full scene that others build on (``scenes/apartment.xml``, which the
    apartment variants include) is no fragment."""
    root = (assets_root() if root is None else root).resolve()
    included_by: dict[Path, set[str]] = {}
    for path in _model_files(root, ASSET_FOLDERS):
        element = _parse(path)
        for include in () if element is None else element.iter("include"):
            if target := include.get("file"):
                includer = path.relative_to(root).as_posix()
                included_by.setdefault((path.parent / target).resolve(), set()).add(includer)
    fragments = {}
    for target, includers in sorted(included_by.items()):
        element = _parse(target) if target.is_relative_to(root) and target.is_file() else None
        if element is not None and element.find(".//worldbody") is None:
            fragments[target.relative_to(root).as_posix()] = sorted(includers)
    return fragments


def shipped_assets(folder: str | None = None) -> list[str]:
    """The shipped robots' and scenes' paths under :func:`assets_root`
    (``robots/diffbot.xml``, ...), sorted; only those in ``folder`` (``robots`` or
    ``scenes``) when given. Include fragments (:func:`include_fragments`) are left out."""
    root = assets_root()
    fragments = include_fragments(root)
    return [
        name
        for name in (path.relative_to(root).as_posix() for path in _model_files(root, ASSET_FOLDERS))
        if name not in fragments and (folder is None or name.startswith(f"{folder}/"))
    ]


def builtin_path(value: str) -> Path:
    """The shipped file a scenario names as ``builtin:`` + its path (``builtin:scenes/office.xml``).
    Raises SceneError, listing what is shipped in those words, when there is no such file
    or when it names an include fragment (``builtin:scenes/common.xml``), which is no scene
    or robot of its own."""
    relative = value.removeprefix(BUILTIN_PREFIX)
    folder = PurePosixPath(relative).parts[:1]
    try:
        path = asset_path(relative)
    except SceneError:
        problem = f"unknown {BUILTIN_PREFIX}{relative}"
    else:
        element = _parse(path)
        if element is not None and element.find(".//worldbody") is not None:
            return path  # a model of its own: never a fragment, no need to read the others
        includers = include_fragments().get("/".join(PurePosixPath(relative).parts))
        if includers is None:
            return path
        problem = (
            f"{BUILTIN_PREFIX}{relative} is an include fragment (included by {', '.join(includers)}), "
            "not a scene or robot of its own"
        )
    shipped = shipped_assets(folder[0] if folder and folder[0] in ASSET_FOLDERS else None)
    raise SceneError(
        f"{problem}; robot_nav ships " + ", ".join(BUILTIN_PREFIX + name for name in shipped)
    ) from None


def asset_path(relative: str) -> Path:
    """The shipped file at ``relative`` (for example ``robots/diffbot.xml``). Raises
    SceneError, listing what is shipped, when there is no such file."""
    parts = PurePosixPath(relative).parts
    if not parts or parts[0] not in ASSET_FOLDERS or ".." in parts or "\\" in relative:
        raise SceneError(
            f"{relative!r} is not a shipped asset: name one as robots/NAME.xml or scenes/NAME.xml "
            f"(robot_nav ships {', '.join(shipped_assets())})"
        )
    path = assets_root().joinpath(*parts)
    if not path.is_file():
        raise SceneError(
            f"{relative!r}: robot_nav ships no such file (it ships {', '.join(shipped_assets(parts[0]))}); "
            "if it should, reinstall robot_nav"
        )
    return path
