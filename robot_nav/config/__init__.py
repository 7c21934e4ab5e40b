"""The configuration layer: parameters declared once (:mod:`robot_nav.config.params`),
one reader for every YAML document (:mod:`robot_nav.config.reader`; files parsed and
``--set`` overrides applied by :mod:`robot_nav.config.documents`), and the reference
page generated from the declarations (:mod:`robot_nav.config.reference`).

It is also the one place that writes a document's keys into messages. Domain code
raises :func:`~robot_nav.errors.field_error` (the settings class, the field, the
problem and its fix; other parameters it names as ``mentions``); the boundary, where a
document is read (:class:`DocumentReader`) or a run is set up from one
(:func:`reported` around :func:`robot_nav.sim.first_plan.plan_episode`,
:func:`located` in :func:`robot_nav.sim.world.build_world_of`, the robot binding, the
task sampler), turns it into ``FILE: key 'SECTION.KEY': problem; fix``.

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
