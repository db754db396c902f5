"""Running the studies with people: the session state machine, joysticks, live apps, cohorts.

``lsa.study.session`` holds the session and its stand-ins; the protocol itself (trial
order, ``Participant``) is data, in ``lsa.data.protocol``, and is named here too.
"""

from lsa.data.protocol import Participant, TrialSpec, cr5_protocol, plane_protocol
from lsa.study.session import (
           CR5,
           PLANE,
           ScriptedParticipant,
           StudyDesign,
           StudySession,
           run_session,
)

__all__ = ["CR5", "PLANE", "Participant", "ScriptedParticipant", "StudyDesign", "StudySession", "TrialSpec",
           "cr5_protocol", "plane_protocol", "run_session"]
