"""The typed errors of robot_nav.

Library code raises these and never prints or exits; the CLI turns them into one line
on stderr and exit code 2.
"""

from __future__ import annotations


def first_line(exc: BaseException) -> str:
    """The first line of an exception's message (its type's name when it has none), for
    one-line errors that wrap another library's."""
    text = str(exc).strip()
    return text.splitlines()[0] if text else type(exc).__name__


def one_line(exc: BaseException) -> str:
    """An exception's whole message on one line (its type's name when it has none), for
    one-line errors that wrap another library's without losing its details: MuJoCo's
    parser, for one, puts the line number on a line of its own. Lines are stripped and
    joined by a space after a colon, by '; ' otherwise; a line of punctuation only (the
    closing quote of a quoted message) is appended as it is."""
    lines = [line.strip() for line in str(exc).splitlines() if line.strip()]
    if not lines:
        return type(exc).__name__
    text = lines[0]
    for line in lines[1:]:
        if not any(char.isalnum() for char in line):
            text += line
        elif text.endswith(":"):
            text += " " + line
        else:
            text += "; " + line
    return text


class RobotNavError(Exception):
    """Base class of every error robot_nav raises on purpose."""


class MapFormatError(RobotNavError):
    """A map, scenario-problem or scene file could not be read; the message names the
    file and the line or key."""


class PlanningError(RobotNavError):
    """A planning request cannot be answered."""


class OutOfBounds(PlanningError):
    """A start or goal lies outside the grid."""


class StartOccupied(PlanningError):
    """The start cell is occupied, inflated or unknown."""


class GoalOccupied(PlanningError):
    """The goal cell is occupied, inflated or unknown."""


class NoPathFound(PlanningError):
    """Start and goal are both free but no path joins them; ``nodes_expanded`` is what
    the search expanded before it gave up (None when unknown)."""

    def __init__(self, message: str, nodes_expanded: int | None = None) -> None:
        super().__init__(message)
        self.nodes_expanded = nodes_expanded


class UnknownName(RobotNavError):
    """A method, heuristic, controller or camera name is not registered."""


class PluginError(RobotNavError):
    """A planner or controller plugin failed to load, or loaded something that is no
    entry; the message names the plugin and its error."""


class ScenarioError(RobotNavError):
    """A scenario file is invalid; the message names the file and the key."""


class SceneError(RobotNavError):
    """An MJCF scene or robot cannot be loaded or composed."""


class EpisodeNotRunning(RobotNavError):
    """A step-wise episode was stepped before its reset or after its end."""


class RenderError(RobotNavError):
    """Off-screen rendering cannot start or a video cannot be written."""


class ParameterError(RobotNavError, ValueError):
    """A parameter has a value outside its allowed range.

    ``owner`` and ``field``, when given, name the settings class and its field (``index``:
    the item of a list of them), and ``problem`` says what is wrong and how to fix it: the
    configuration boundary (:mod:`robot_nav.config`) turns them into the line of the file
    and key the value came from. ``key``, the older way for a plugin's params to say it,
    is the key within its section. ``section`` is where ``owner`` is read when the class
    does not say (a plugin's params). ``mentions`` are the other parameters the problem
    names, written ``Owner.field`` (``Owner`` alone: its section) in it, which the
    boundary writes as their keys; ``parts`` are the field errors of a problem with
    several (one line naming each key)."""

    def __init__(
        self,
        message: str,
        key: str | None = None,
        *,
        owner: type | None = None,
        field: str | None = None,
        index: int | None = None,
        problem: str | None = None,
        section: str | None = None,
        mentions: tuple[Mention, ...] = (),
        parts: tuple[ParameterError, ...] = (),
    ) -> None:
        super().__init__(message)
        self.key = key
        self.owner = owner
        self.field = field
        self.index = index
        self.problem = message if problem is None else problem
        self.section = section
        self.mentions = tuple(mentions)
        self.parts = tuple(parts)


Mention = tuple[type, str | None]
"""A parameter a problem names: its settings class and field (None: the class's section)."""


def mention(owner: type, field: str | None = None) -> str:
    """How a problem's text names another parameter (``GridSettings.margin_m``) or, without
    ``field``, a settings class's section (``RobotSpec``); give ``(owner, field)`` in the
    error's ``mentions`` too, so the boundary writes it as its key."""
    return owner.__name__ if field is None else f"{owner.__name__}.{field}"


def field_error(
    owner: type,
    field: str,
    problem: str,
    index: int | None = None,
    *,
    section: str | None = None,
    mentions: tuple[Mention, ...] = (),
) -> ParameterError:
    """The ParameterError of ``owner``'s ``field`` (item ``index`` of a list of them):
    ``Owner.field: problem``, the boundary naming the file and key instead (``section``:
    where ``owner`` is read when the class does not say; ``mentions``: see
    :class:`ParameterError`)."""
    where = f"{owner.__name__}[{index}]" if index is not None else owner.__name__
    return ParameterError(
        f"{where}.{field}: {problem}",
        owner=owner,
        field=field,
        index=index,
        problem=problem,
        section=section,
        mentions=mentions,
    )


def section_error(owner: type, problem: str, mentions: tuple[Mention, ...] = ()) -> ParameterError:
    """The ParameterError of ``owner``'s settings as a whole (the boundary names its
    section's key): ``Owner: problem``."""
    return ParameterError(f"{owner.__name__}: {problem}", owner=owner, problem=problem, mentions=mentions)


def fields_error(
    owner: type, problem: str, parts: tuple[ParameterError, ...], mentions: tuple[Mention, ...] = ()
) -> ParameterError:
    """One ParameterError for several fields of ``owner`` at once: ``problem: `` and each
    part's ``Owner.field: problem``, joined by ``; `` (the boundary names each key;
    ``mentions``: see :class:`ParameterError`)."""
    details = "; ".join(str(part) for part in parts)
    return ParameterError(
        f"{problem}: {details}", owner=owner, problem=problem, mentions=mentions, parts=parts
    )
