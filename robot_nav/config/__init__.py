"""The configuration layer: parameters declared once (:mod:`robot_nav.config.params`),
one reader for every YAML document (:mod:`robot_nav.config.reader`), and the reference
page generated from the declarations (:mod:`robot_nav.config.reference`).

This package imports nothing of robot_nav's but its errors and assets; the settings
classes import :func:`param` and :func:`check` from it, and the document readers
(:mod:`robot_nav.scenario`, :mod:`robot_nav.sweep.spec`, :mod:`robot_nav.people.settings`)
its reader.
"""

from robot_nav.config.params import (
    Param,
    check,
    declaration,
    declarations,
    keys_within,
    param,
    value_problem,
    yaml_key,
    yaml_keys,
)
from robot_nav.config.reader import (
    DocumentReader,
    error_key,
    join_key,
    key_of,
    located,
    problem_of,
    reported,
)

__all__ = [
    "DocumentReader",
    "Param",
    "check",
    "declaration",
    "declarations",
    "error_key",
    "join_key",
    "key_of",
    "keys_within",
    "located",
    "param",
    "problem_of",
    "reported",
    "value_problem",
    "yaml_key",
    "yaml_keys",
]
