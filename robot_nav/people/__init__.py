"""People and moving objects: crowds walking goal to goal (a social force model on the
building's grid), scripted patrols of people and carts, their MuJoCo bodies, who caused a
robot-person contact, and social metrics.

Per world (once): :func:`people_space` of the world's occupancy grid for the crowd's
radius; at scene composition :func:`add_people` with :func:`body_shapes`, then
:meth:`PeopleBodies.bind` on the compiled model. Per episode: a :class:`People`, stepped
once per control tick (:meth:`People.step`), its poses written with
:meth:`PeopleBodies.write`; contacts attributed with :func:`attribute_contact`; the run
sampled into a :class:`TrajectoryRecorder` and measured with :func:`social_metrics`.
"""

from robot_nav.people.bodies import (
    PEOPLE_GROUP,
    BodyLookParams,
    BodyShape,
    PeopleBodies,
    add_people,
    body_shapes,
)
from robot_nav.people.contacts import (
    CONTACT_GAP_S,
    ROBOT_CAUSED_SPEED_MPS,
    ContactCause,
    PersonContact,
    attribute_contact,
    continues_contact,
    count_contacts,
)
from robot_nav.people.crowd import Crowd, Discs
from robot_nav.people.metrics import (
    INTIMATE_ZONE_M,
    PERSONAL_ZONE_M,
    SocialMetrics,
    SocialSummary,
    SocialTrajectory,
    TrajectoryRecorder,
    social_metrics,
    summarize_social,
)
from robot_nav.people.patrols import Patrol, PatrolState
from robot_nav.people.population import People, PeopleState
from robot_nav.people.routes import PeopleSpace, RouteParams, check_patrol, people_space
from robot_nav.people.settings import (
    BodyKind,
    CrowdParams,
    PatrolMode,
    PatrolParams,
    PeopleParams,
    people_from_dict,
)
from robot_nav.people.social_force import SocialForceParams

__all__ = [
    "CONTACT_GAP_S",
    "INTIMATE_ZONE_M",
    "PEOPLE_GROUP",
    "PERSONAL_ZONE_M",
    "ROBOT_CAUSED_SPEED_MPS",
    "BodyKind",
    "BodyLookParams",
    "BodyShape",
    "ContactCause",
    "Crowd",
    "CrowdParams",
    "Discs",
    "Patrol",
    "PatrolMode",
    "PatrolParams",
    "PatrolState",
    "People",
    "PeopleBodies",
    "PeopleParams",
    "PeopleSpace",
    "PeopleState",
    "PersonContact",
    "RouteParams",
    "SocialForceParams",
    "SocialMetrics",
    "SocialSummary",
    "SocialTrajectory",
    "TrajectoryRecorder",
    "add_people",
    "attribute_contact",
    "body_shapes",
    "check_patrol",
    "continues_contact",
    "count_contacts",
    "people_from_dict",
    "people_space",
    "social_metrics",
    "summarize_social",
]
