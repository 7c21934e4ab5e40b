"""The documentation the tests check: README.md and every page under docs/, and the
fenced blocks and links in them."""

from __future__ import annotations

import re
import shlex
from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parents[1]
README = REPO_ROOT / "README.md"
DOCS = REPO_ROOT / "docs"

_FENCE = re.compile(r"^```(\w*)\n(.*?)^```", re.S | re.M)
_LINK = re.compile(r"(?<!!)\[[^\]]*\]\(([^)\s]+)\)|!\[[^\]]*\]\(([^)\s]+)\)")


def pages() -> list[Path]:
    """README.md, then every docs/*.md page by name."""
    return [README, *sorted(DOCS.glob("*.md"))]


def page(name: str) -> Path:
    """A page by its name (``README.md`` or a docs page's file name). Raises
    FileNotFoundError when there is none."""
    path = README if name == README.name else DOCS / name
    if not path.is_file():
        raise FileNotFoundError(path)
    return path


def label(path: Path) -> str:
    """A page's path relative to the repository root, for test ids and messages."""
    return path.relative_to(REPO_ROOT).as_posix()


def blocks(path: Path, language: str) -> list[str]:
    """The code of every ```language block of a page, in order."""
    return [code for lang, code in _FENCE.findall(path.read_text()) if lang == language]


def without_blocks(text: str) -> str:
    """A page's text with its fenced blocks left out (links and headings in code are none)."""
    return _FENCE.sub("", text)


def links(path: Path) -> list[str]:
    """Every link target of a page's text outside fenced blocks (pictures included)."""
    return [a or b for a, b in _LINK.findall(without_blocks(path.read_text()))]


def heading_anchors(path: Path) -> set[str]:
    """The anchors GitHub gives a page's headings: lower case, punctuation but hyphens
    and underscores dropped, spaces made hyphens (a repeated heading gets ``-1``, ...)."""
    anchors: set[str] = set()
    for heading in re.findall(r"^#+ (.+)$", without_blocks(path.read_text()), re.M):
        slug = re.sub(r"[^\w\- ]", "", heading.strip().lower()).replace(" ", "-")
        candidate, count = slug, 0
        while candidate in anchors:
            count += 1
            candidate = f"{slug}-{count}"
        anchors.add(candidate)
    return anchors


def command_lines(path: Path, program: str = "robot-nav") -> list[list[str]]:
    """The ``program`` commands of a page's ```bash blocks as argument lists (without the
    program), lines continued with a backslash joined, comments and leading environment
    assignments (``MUJOCO_GL=egl``) dropped."""
    commands = []
    for code in blocks(path, "bash"):
        for line in code.replace("\\\n", " ").splitlines():
            words = shlex.split(line, comments=True)
            while words and re.match(r"^[A-Z_][A-Z0-9_]*=", words[0]):
                words = words[1:]
            if words and words[0] == program:
                commands.append(words[1:])
    return commands
