"""Live play in JupyterLab and Voilà, by the names the notebooks use (``from lsa.study import live``).

The code lives by role in three modules: ``lsa.study.loop`` (the frame clock, headless or not, where logs go),
``lsa.study.views`` (the 2D workspace and the CR5 picture drawn in the browser, the goals' labels) and
``lsa.study.apps`` (``PlayApp``, ``StudyApp``, their shared setup and input wiring, ``participant_app``).
"""

from lsa.study.apps import (
    ANSWER_FIRST,
    RATE_FIRST,
    STATUS_EVERY,
    LiveApp,
    PlayApp,
    Rating,
    StudyApp,
    describe_state,
    free_play_help,
    input_joystick,
    participant_app,
)
from lsa.study.loop import FrameClock, headless, log_root
from lsa.study.views import (
    GOAL_COLOURS,
    ArmView,
    Carrier,
    PlaneView,
    goal_legend,
    label_goals,
    make_view,
)

__all__ = ["ANSWER_FIRST", "GOAL_COLOURS", "RATE_FIRST", "STATUS_EVERY", "ArmView", "Carrier", "FrameClock",
           "LiveApp", "PlaneView", "PlayApp", "Rating", "StudyApp", "describe_state", "free_play_help", "goal_legend",
           "headless", "input_joystick", "label_goals", "log_root", "make_view", "participant_app"]
