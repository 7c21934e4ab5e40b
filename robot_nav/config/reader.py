"""One YAML reader for the documents robot_nav reads (scenario, sweep, people, the
worlds generator's options, robot): typed access to a parsed document that names the file and the key in
every error, and builds settings dataclasses from a section's keys by their declarations
(:mod:`robot_nav.config.params`).

The boundary's rule: settings classes raise ParameterError naming their class and field
(:func:`~robot_nav.errors.field_error`); :meth:`DocumentReader.build` and
:func:`located` turn that into ``FILE: key 'SECTION.KEY': problem``, one line that names
the file, the key and the fix.
"""

from __future__ import annotations

import contextlib
import difflib
import math
import re
import types
import typing
from collections.abc import Callable, Iterator, Mapping, Sequence
from enum import Enum
from pathlib import Path
from typing import Any

from robot_nav.assets import BUILTIN_PREFIX, builtin_path
from robot_nav.config.params import Param, declaration, declarations, hints, section_of, yaml_key, yaml_keys
from robot_nav.errors import ParameterError, ScenarioError, SceneError, field_error, mention

DID_YOU_MEAN_CUTOFF = 0.6
"""How close (difflib's ratio) an unknown key must be to a known one to be suggested."""


def join_key(*parts: str | None) -> str:
    """Dotted keys joined, empty parts left out (``join_key("", "grid", "margin")``)."""
    return ".".join(part for part in parts if part)


def error_key(exc: ParameterError, section: str | None = None) -> str | None:
    """The document key a ParameterError is about: ``section`` (else the owner's own
    ``SECTION``), the item index, and the YAML key of its field; the older ``key`` of a
    plugin's error within ``section``; None where it names neither."""
    if exc.owner is not None and exc.field is not None:
        where = section if section is not None else (exc.section or section_of(exc.owner))
        if exc.index is not None:
            where = f"{where}[{exc.index}]"
        return join_key(where, yaml_key(exc.owner, exc.field))
    if exc.key:
        return exc.key if "." in exc.key else join_key(section, exc.key)
    if exc.owner is not None and not exc.parts:  # the owner's settings as a whole: its section
        return (section if section is not None else (exc.section or section_of(exc.owner))) or None
    return None


def key_of(owner: type, field: str, index: int | None = None) -> str:
    """The document key of ``owner``'s ``field`` (item ``index`` of a list of them), from
    the class's ``SECTION`` and the field's declaration: ``key_of(LidarParams, "site")``
    is ``sensors.lidar.site``."""
    return error_key(field_error(owner, field, "", index)) or field


def problem_of(exc: ParameterError) -> str:
    """What a ParameterError says is wrong, in the document's words: the parameters it
    mentions (``GridSettings.margin_m``) written as their keys (``grid.margin``), and the
    field names of its owner that it mentions replaced by their YAML keys
    (``max_turn_radius_m`` -> ``max_turn_radius``); its whole message where it names no
    field."""
    if exc.owner is None:
        return str(exc)
    text = exc.problem
    for owner, field in sorted(exc.mentions, key=lambda item: -len(mention(*item))):
        key = key_of(owner, field) if field is not None else (section_of(owner) or owner.__name__)
        text = re.sub(rf"\b{re.escape(mention(owner, field))}\b", key, text)
    for key, name in yaml_keys(exc.owner).items():
        if key != name:
            text = re.sub(rf"\b{re.escape(name)}\b", key, text)
    return text


def located(
    source: object, exc: ParameterError, section: str | None = None, kind: type[Exception] = ScenarioError
) -> Exception:
    """The one-line error (a ``kind``, ScenarioError by default) of ``exc`` for the
    document ``source`` (a path or a name): ``SOURCE: key 'KEY': problem``; for an error
    of several fields ``SOURCE: problem: key 'KEY': problem; ...``; ``SOURCE: message``
    where it names no key."""
    if exc.parts:
        details = "; ".join(f"key '{error_key(part, section)}': {problem_of(part)}" for part in exc.parts)
        return kind(f"{source}: {problem_of(exc)}: {details}")
    key = error_key(exc, section)
    if key is None:
        return kind(f"{source}: {exc}")
    return kind(f"{source}: key '{key}': {problem_of(exc)}")


@contextlib.contextmanager
def reported(
    source: object, kind: type[Exception] = ScenarioError, section: str | None = None
) -> Iterator[None]:
    """The configuration boundary of a set-up from the document ``source`` (a path or a
    name): a ParameterError naming a parameter raised inside becomes its :func:`located`
    line, a ``kind``; one that names none passes unchanged."""
    try:
        yield
    except ParameterError as exc:
        if error_key(exc, section) is None and not exc.parts:
            raise
        raise located(source, exc, section, kind) from None


class DocumentReader:
    """Typed access to a parsed YAML document that names the file and key in every error.

    ``fail`` makes the error of a key (default: a ``kind``, ScenarioError unless told,
    ``LABEL: key 'KEY': problem``); ``folder`` is where relative file paths start."""

    def __init__(
        self,
        path: Path | None,
        fail: Callable[[str, str], Exception] | None = None,
        default_label: str = "<scenario>",
        kind: type[Exception] = ScenarioError,
    ) -> None:
        self.label = str(path) if path is not None else default_label
        self.folder = path.parent if path is not None else Path.cwd()
        self._fail = fail
        self.kind = kind

    def fail(self, key: str, problem: str) -> Exception:
        """The error for ``key``."""
        if self._fail is not None:
            return self._fail(key, problem)
        return self.kind(f"{self.label}: key '{key}': {problem}")

    def problem(self, problem: str) -> Exception:
        """The error of the document as a whole: ``LABEL: problem``."""
        return self.kind(f"{self.label}: {problem}")

    def located(self, exc: ParameterError, section: str | None = None) -> Exception:
        """The error of the key a ParameterError names (within ``section``; the
        section itself where it names no field), in the document's words
        (:func:`problem_of`)."""
        return self.fail(error_key(exc, section) or section or "", problem_of(exc))

    def mapping(
        self, value: Any, key: str, allowed: Sequence[str] | Mapping[str, str] | set[str]
    ) -> dict[str, Any]:
        """``value`` as a mapping whose keys are all ``allowed`` (None: empty)."""
        if value is None:
            return {}
        if not isinstance(value, dict):
            raise self.fail(key, f"expected a mapping with keys {sorted(allowed)}, got {value!r}")
        for name in value:
            if name not in allowed:
                close = difflib.get_close_matches(str(name), list(allowed), n=1, cutoff=DID_YOU_MEAN_CUTOFF)
                hint = f"did you mean {close[0]!r}? " if close else ""
                raise self.fail(
                    join_key(key, str(name)),
                    f"unknown key; {hint}allowed keys are {', '.join(sorted(allowed))}",
                )
        return value

    def section(self, doc: Mapping[str, Any], key: str) -> dict[str, Any]:
        """``doc[key]``, a mapping or absent (an empty one)."""
        raw = doc.get(key)
        if raw is not None and not isinstance(raw, dict):
            raise self.fail(key, f"expected a mapping, got {raw!r}")
        return dict(raw or {})

    def number(self, value: Any, key: str, positive: bool = False) -> float:
        """A finite number (positive, when asked)."""
        if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
            raise self.fail(key, f"expected a number, got {value!r}")
        if positive and value <= 0:
            raise self.fail(key, f"must be positive, got {value}")
        return float(value)

    def vector(self, value: Any, key: str, length: int, meaning: str) -> list[float]:
        """A list of ``length`` numbers."""
        if not isinstance(value, list) or len(value) != length:
            raise self.fail(key, f"expected [{meaning}], got {value!r}")
        return [self.number(v, key) for v in value]

    def whole(self, value: Any, key: str, minimum: int | None = None) -> int:
        """A whole number (at least ``minimum``, when given)."""
        if isinstance(value, bool) or not isinstance(value, int) or (minimum is not None and value < minimum):
            at_least = f" >= {minimum}" if minimum is not None else ""
            raise self.fail(key, f"expected a whole number{at_least}, got {value!r}")
        return value

    def boolean(self, value: Any, key: str) -> bool:
        """true or false."""
        if not isinstance(value, bool):
            raise self.fail(key, f"expected true or false, got {value!r}")
        return value

    def string(self, value: Any, key: str) -> str:
        """A non-empty string."""
        if not isinstance(value, str) or not value:
            raise self.fail(key, f"expected a non-empty string, got {value!r}")
        return value

    def choice(self, value: Any, key: str, choices: Sequence[str]) -> str:
        """One of ``choices``."""
        if not isinstance(value, str) or value not in choices:
            raise self.fail(key, f"expected one of {', '.join(choices)}, got {value!r}")
        return value

    def file(self, value: Any, key: str) -> Path:
        """An existing file, relative to the document's folder, or a ``builtin:`` asset."""
        if not isinstance(value, str) or not value:
            raise self.fail(key, f"expected a file path, got {value!r}")
        if value.startswith(BUILTIN_PREFIX):  # a file robot_nav ships: builtin:scenes/office.xml
            try:
                return builtin_path(value)
            except SceneError as exc:
                raise self.fail(key, str(exc)) from None
        path = (self.folder / value).resolve()
        if not path.is_file():
            raise self.fail(key, f"file {path} not found (relative paths are relative to the scenario file)")
        return path

    def typed(self, value: Any, hint: Any, key: str, spec: Param | None = None) -> Any:
        """``value`` read as a field of type ``hint`` (a number, a whole number, a flag, a
        string, an enum, a path, a list or tuple of those, or any of them or None); a value
        of a type this cannot check is passed on for the field's own check. ``spec``, the
        field's declaration, words the error of a list (``[x, y in metres]``)."""
        origin, args = typing.get_origin(hint), typing.get_args(hint)
        if origin in (typing.Union, types.UnionType) and type(None) in args:
            others = [arg for arg in args if arg is not type(None)]
            return (
                None
                if value is None
                else self.typed(value, others[0] if len(others) == 1 else Any, key, spec)
            )
        if hint is bool:
            return self.boolean(value, key)
        if hint is int:
            return self.whole(value, key)
        if hint is float:
            return self.number(value, key)
        if hint is str:
            if spec is not None and spec.choices:
                return self.choice(value, key, spec.choices)
            if spec is not None and spec.meaning and (not isinstance(value, str) or not value):
                raise self.fail(key, f"expected {spec.meaning}, got {value!r}")
            return self.string(value, key)
        if hint is Path:
            return self.file(value, key)
        if isinstance(hint, type) and issubclass(hint, Enum):
            allowed = [
                str(getattr(choice, "value", choice))
                for choice in (spec.choices if spec and spec.choices else hint)
            ]
            if not isinstance(value, str | int) or str(value) not in allowed:
                raise self.fail(key, f"expected one of {', '.join(allowed)}, got {value!r}")
            return hint(value)
        if origin in (tuple, list):
            return self._sequence(value, origin, args, key, spec)
        return value

    def _sequence(self, value: Any, origin: Any, args: tuple[Any, ...], key: str, spec: Param | None) -> Any:
        fixed = len(args) if args and not (len(args) == 2 and args[1] is Ellipsis) else None
        meaning = spec.meaning if spec is not None else None
        if not isinstance(value, list) or (fixed is not None and meaning and len(value) != fixed):
            raise self.fail(
                key, f"expected [{meaning}], got {value!r}" if meaning else f"expected a list, got {value!r}"
            )
        item = args[0] if args else Any
        items = [self.typed(v, item, key, spec if fixed is None else None) for v in value]
        return tuple(items) if origin is tuple else items

    def dotted(self, doc: Mapping[str, Any], cls: type) -> dict[str, Any]:
        """The fields of ``cls`` whose keys, dotted paths from the top of ``doc``
        (``limits.time``), ``doc`` sets, each read as its field's type."""
        values = {}
        for name, spec in declarations(cls):
            key = spec.yaml or name
            *path, last = key.split(".")
            holder: Any = doc
            for part in path:
                holder = holder.get(part) if isinstance(holder, dict) else None
            if isinstance(holder, dict) and last in holder:
                values[name] = self.typed(holder[last], hints(cls)[name], key, spec)
        return values

    def build(self, cls: Callable[..., Any], section: str, **values: Any) -> Any:
        """``cls(**values)``, a ParameterError from its checks turned into the error of
        its key (within ``section``)."""
        return self.made(cls, section, cls, values)

    def made(self, make: Callable[..., Any], section: str, owner: Any, values: Mapping[str, Any]) -> Any:
        """``make(**values)`` for the settings class ``owner`` read from ``section``, a
        ParameterError turned into the error of its key: a field of ``owner`` within
        ``section``, a field of another class within that class's own section."""
        try:
            return make(**values)
        except ParameterError as exc:
            within = section if exc.owner in (None, owner) else (section_of(exc.owner) or section)
            key = error_key(exc, within)
            raise self.fail(key or section or getattr(owner, "__name__", ""), problem_of(exc)) from None

    def params(
        self,
        doc: Mapping[str, Any],
        section: str,
        params_type: type,
        skip: set[str] | frozenset[str] = frozenset(),
        base: Callable[..., Any] | None = None,
        given: Mapping[str, Any] | None = None,
    ) -> Any:
        """A params dataclass from a section's keys (its declared YAML keys, see
        :func:`~robot_nav.config.params.yaml_keys`), each value read as its field's type,
        the dataclass's defaults elsewhere (``base(**changes)`` instead of the type, where
        given: a preset with changes), ``given`` the fields read apart; keys in ``skip``
        belong to the section but not to the params."""
        keys = yaml_keys(params_type)
        types_of = hints(params_type)
        self.mapping(dict(doc), section, [*keys, *skip])
        values = {
            keys[key]: self.typed(
                value, types_of[keys[key]], join_key(section, key), declaration(params_type, keys[key])
            )
            for key, value in doc.items()
            if key not in skip
        }
        return self.made(base or params_type, section, params_type, {**values, **(given or {})})
