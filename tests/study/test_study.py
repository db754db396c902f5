"""The study protocols, the session state machine and the joysticks (through the Python API)."""

import io
import zipfile
from collections import Counter

import numpy as np
import pytest

from lsa import study
from lsa.data import logs
from lsa.sim.stick import apply_dead_zone
from lsa.study import joystick as js


def test_plane_protocol_counts_balance_and_seeded_order():
    specs = study.plane_protocol(seed=1)
    phase1 = [s for s in specs if s.phase == 1]
    assert len(phase1) == 15 and Counter(s.lam for s in phase1) == {0.0: 5, 5.0: 5, 10.0: 5}
    assert all(s.pause and not s.rate for s in phase1)
    phase2 = [s for s in specs if s.phase == 2]
    assert [s.lam for s in phase2] == [0.0, 5.0, 10.0] and all(s.rate and not s.pause for s in phase2)
    assert [s.trial for s in specs] == list(range(1, 19))
    assert specs == study.plane_protocol(seed=1) != study.plane_protocol(seed=2)


def test_cr5_protocol_counts():
    specs = study.cr5_protocol(seed=3)
    assert len(specs) == 10 and Counter(s.lam for s in specs) == {0.0: 5, 1.0: 5}
    assert all(s.rate and not s.pause for s in specs)


def test_session_pauses_exactly_once_at_half_way(tmp_path):
    session = study.StudySession(study.PLANE, tmp_path, "S01", seed=5, synthetic=True)
    trial = session.begin_trial()
    stand_in = study.ScriptedParticipant()
    events = []
    while (event := session.tick(50.0 * stand_in.stick(trial))) != "ended":
        events.append(event)
        if event == "pause":
            assert 0.5 <= trial.progress < 0.5 + 2 / trial.start_distance
            assert session.tick(np.zeros(2)) == "pause"  # the trial waits for the answers
            session.answer(*stand_in.answer(trial))
    assert events.count("pause") == 1
    path = session.finish_trial()
    record = logs.load_trials(tmp_path, include=[session.logger.folder]).iloc[0]  # 1 of 18 trials: unfinished
    assert path.name == "trial-001.json" and record.understood in (True, False)
    assert record.robot_goal_at_pause in (0, 1)


def test_full_session_logs_every_trial_and_resume_continues_the_same_order(tmp_path):
    session = study.StudySession(study.PLANE, tmp_path, "S02", seed=6, synthetic=True)
    study.run_session(session, study.ScriptedParticipant(), max_trials=7)
    with pytest.raises(logs.LogError, match="S02 already has 7 trial"):
        study.StudySession(study.PLANE, tmp_path, "S02", synthetic=True)
    resumed = study.StudySession(study.PLANE, tmp_path, "S02", resume=True, synthetic=True)
    assert resumed.seed == 6 and resumed.position == 7 and resumed.specs == session.specs
    study.run_session(resumed, study.ScriptedParticipant())
    trials = logs.load_trials(tmp_path)
    assert len(trials) == 18 and trials.synthetic.all()
    assert trials.lam.tolist() == [s.lam for s in session.specs]
    assert trials[trials.phase == 2].intuitiveness.notna().all()


def test_bad_answers_and_ratings_name_the_value(tmp_path):
    session = study.StudySession(study.PLANE, tmp_path, "S03", seed=7)
    with pytest.raises(ValueError, match="intuitiveness must be an integer rating 1..10, got 11"):
        session.rate(11, 5)
    session.begin_trial()
    with pytest.raises(RuntimeError, match="no question is pending"):
        session.answer(True, 0)


def test_dead_zone_is_radial_and_rescaled():
    assert np.all(apply_dead_zone([0.06, 0.06], 0.1) == 0)  # |v| = 0.085 < 0.1
    np.testing.assert_allclose(apply_dead_zone([1.0, 0.0], 0.1), [1.0, 0.0])
    np.testing.assert_allclose(apply_dead_zone([0.55, 0.0], 0.1), [0.5, 0.0])  # (0.55 - 0.1) / 0.9
    np.testing.assert_allclose(np.linalg.norm(apply_dead_zone([3.0, 4.0], 0.1)), 1.0)


def test_scripted_and_replay_joysticks_map_to_velocities():
    stick = js.ScriptedJoystick(lambda trial: [0.0, 1.0])
    np.testing.assert_allclose(stick.velocity(50.0), [0.0, 50.0])  # +y is down on screen
    replay = js.ReplayJoystick([[0.5, 0.0], [0.0, -0.25]])
    assert [list(replay.velocity(40.0)) for _ in range(3)] == [[20.0, 0.0], [0.0, -10.0], [0.0, 0.0]]


def test_keyboard_joystick_holds_keys_until_released():

    keys = js.KeyboardJoystick()
    keys.handle({"type": "keydown", "key": "ArrowRight"})
    np.testing.assert_allclose(keys.read(), [1.0, 0.0])
    keys.handle({"type": "keydown", "key": "S"})  # WASD, either case
    np.testing.assert_allclose(keys.read(), [2**-0.5, 2**-0.5])
    keys.handle({"type": "keyup", "key": "ArrowRight"})
    keys.handle({"type": "keyup", "key": "s"})
    np.testing.assert_allclose(keys.read(), [0.0, 0.0])


def test_gamepad_joystick_reads_the_left_stick():
    class Axis:
        def __init__(self, v):
            self.value = v

    class Pad:
        connected, axes = True, [Axis(0.5), Axis(-1.0), Axis(0.9)]

    pad = js.GamepadJoystick(controller=Pad())
    np.testing.assert_allclose(np.linalg.norm(pad.read()), 1.0)
    assert pad.read()[1] < 0 < pad.read()[0]
    Pad.connected = False
    assert np.all(pad.read() == 0)


def test_any_joystick_takes_the_first_deflected_input():
    idle, push = js.ScriptedJoystick(lambda t: [0.05, 0.0]), js.ScriptedJoystick(lambda t: [0.0, 1.0])
    np.testing.assert_allclose(js.AnyJoystick([idle, push]).read(), [0.0, 1.0])


def test_a_fresh_seed_still_fits_the_logs_int64(tmp_path):
    # each trial logs seed * 1000 + trial: a fresh session seed must leave room for that
    session = study.StudySession(study.PLANE, tmp_path, "P11", per_condition=1)
    study.run_session(session, study.ScriptedParticipant(), max_trials=1)
    trials = logs.load_trials(tmp_path, include=[tmp_path / "plane" / "P11"])  # one trial of six: unfinished
    assert session.seed < 2**32 and int(trials.seed.iloc[0]) == session.seed * 1000 + 1


def test_study_form_feedback(tmp_path, monkeypatch):
    import asyncio

    from lsa.study import live

    monkeypatch.delenv("LSA_HEADLESS", raising=False)

    async def play():
        app = live.StudyApp(study.PLANE, root=tmp_path, per_condition=1)
        assert "No trials of yours yet" in app.my_trials().data
        app.start("")
        assert "Enter a participant ID" in app.message.value
        app.start("P12")
        assert app.begin.disabled and app.participant.disabled  # one session at a time
        await asyncio.sleep(0.1)
        app.go.click()
        app.joystick = js.toward_goal()  # a stick held straight at the goal, in place of a person
        for _ in range(600):
            await asyncio.sleep(0.02)
            if app.questions.layout.display is None:
                break
        assert app.q_submit.disabled
        app.q_understood.value = True
        assert app.q_submit.disabled
        app.q_goal.value = 0
        assert not app.q_submit.disabled
        app.q_submit.click()
        for _ in range(3000):
            await asyncio.sleep(0.02)
            if "saved" in app.saved.value:
                break
        assert "Trial 1 of 6 saved" in app.saved.value
        assert list(app.my_trials().participant) == ["P12"]
        app.task.cancel()
        again = live.StudyApp(study.PLANE, root=tmp_path, per_condition=1)
        again.start("P12")
        assert "Tick “resume this participant”" in again.message.value and "resume=True" not in again.message.value

    asyncio.run(play())


def _app(root, design=study.PLANE):
    from lsa.study import live

    return live.StudyApp(design, root=root, per_condition=1)


def test_resuming_an_id_needs_its_resume_code_and_export_stays_with_its_owner(tmp_path, monkeypatch):
    """Issue 22, failure 4: typing another participant's ID and ticking resume opened their session."""
    import asyncio
    import re

    monkeypatch.delenv("LSA_HEADLESS", raising=False)

    async def play():
        owner = _app(tmp_path)
        owner.start("P02")
        code = re.search(r">([A-Z2-9]{4}-[A-Z2-9]{4})<", owner.code_line.value).group(1)
        owner.task.cancel()
        await asyncio.sleep(0.05)
        owner.session.close()
        folder = tmp_path / "plane" / "P02"
        # a finished trial in the folder, as the owner's session would have logged it
        study.run_session(study.StudySession(study.PLANE, tmp_path, "P02", resume=True, synthetic=True),
                          study.ScriptedParticipant(), max_trials=1)
        # only a salted hash is kept, nowhere the plain code
        assert all(code.replace("-", "") not in p.read_text(errors="replace").replace("-", "")
                   for p in folder.rglob("*") if p.is_file())
        other = _app(tmp_path)
        for resume, typed, refusal in ((False, "", "Tick “resume this participant”"),
                                       (True, "", "Enter the resume code"),
                                       (True, "ABCD-EFGH", "does not open ID P02"),
                                       (True, code[::-1], "does not open ID P02")):
            other.participant.value = "P02"
            other.start("P02", resume=resume, code=typed)
            assert refusal in other.message.value, (resume, typed, other.message.value)
            assert other.session is None and other.task is None
            assert other.export.export() is None, "another ID's session was exported"
        assert logs.completed_trials(folder) == [1]
        # the right code (any case, with or without its dash) opens it, at the next trial
        other.participant.value = "P02"
        other.start("P02", resume=True, code=code.lower().replace("-", ""))
        assert other.session is not None and other.session.position == 1
        assert "your 1 saved trial(s) are kept" in other.saved.value
        name, data = other.export.export()
        assert name == "lsa-plane-P02.zip" and data
        from lsa.study.session import RESUME_FILE

        assert not any(n.endswith(RESUME_FILE) for n in zipfile.ZipFile(io.BytesIO(data)).namelist())
        other.participant.value = "P03"  # the form no longer names the open session's participant
        assert other.export.export() is None
        other.task.cancel()

    asyncio.run(play())


def test_bad_ids_are_refused_on_the_page_and_nothing_is_written(tmp_path, monkeypatch):
    monkeypatch.delenv("LSA_HEADLESS", raising=False)
    app = _app(tmp_path)
    for bad in ("alice", "P 01", "../P01", "<b>P1</b>"):
        app.start(bad)
        assert "participant" in app.message.value.lower() and app.session is None, (bad, app.message.value)
        assert "<b>P1</b>" not in app.message.value  # the page shows the text, never runs it as markup
    assert not (tmp_path / "plane").exists() or not any((tmp_path / "plane").iterdir())


def test_a_rating_has_no_value_until_the_participant_gives_one():
    from lsa.study import live

    rating = live.Rating("How intuitive?", "not at all", "very", "lsa-r-test")
    assert rating.value is None and "Not rated yet" in rating.readout.value
    rating.slider.value = 7  # a drag or an arrow key
    assert rating.value == 7 and "7" in rating.readout.value
    rating.reset()
    assert rating.value is None
    rating.keep.click()  # "5 is my answer": the middle, confirmed
    assert rating.value == 5


def test_submitting_without_both_ratings_says_so_and_waits(tmp_path, monkeypatch):
    import asyncio

    monkeypatch.delenv("LSA_HEADLESS", raising=False)

    class Session:
        rated = None

        def rate(self, *values):
            self.rated = values

    async def play():
        app, session = _app(tmp_path), Session()
        task = asyncio.get_event_loop().create_task(app._rate(session))
        await asyncio.sleep(0.1)
        assert app.ratings.layout.display is None
        app.r_submit.click()  # nothing rated: refused with a message, still waiting
        await asyncio.sleep(0.15)
        assert "Please give both ratings" in app.r_hint.value and not task.done()
        app.r_intuitive.slider.value = 7
        app.r_submit.click()  # one skipped
        await asyncio.sleep(0.15)
        assert not task.done() and session.rated is None
        app.r_collab.slider.value = 3
        assert app.r_hint.value == ""  # both given: the early refusal is gone
        app.r_submit.click()
        await asyncio.wait_for(task, 2)
        assert session.rated == (7, 3)

    asyncio.run(play())


def test_cr5_goals_are_named_by_colour_and_side_and_labelled_in_the_view(tmp_path):
    """Issue 27 item 2: "move to Goal 0" beside two unlabelled boxes."""
    from lsa.data.protocol import GOAL_DESCRIPTIONS
    from lsa.sim.worlds import arm
    from lsa.study import live

    session_world = study.CR5.make_world(study.CR5.preset)
    try:
        session_world.reset(seed=0)
        assert session_world.goal_colours == arm.STUDY_GOAL_COLOURS
        columns = session_world.goal_box_pixels(480, 360)[:, 0]
        assert columns[0] < columns[1]  # Goal 0 is the left one, as the instructions say
        for (r, _g, b, _), text in zip(arm.STUDY_GOAL_COLOURS, GOAL_DESCRIPTIONS["cr5"], strict=True):
            assert ("orange" in text) == (r > b) and ("blue" in text) == (b > r)
        view = live.ArmView(study.CR5)
        raw = np.asarray(session_world.render(480, 360), dtype=int)
        labelled = np.asarray(view._picture(session_world), dtype=int)
        for x, y in session_world.goal_box_pixels(480, 360).astype(int):  # tags drawn beside each box
            near = (slice(max(0, y - 60), y + 30), slice(max(0, x - 90), x + 90))
            assert np.abs(labelled[near] - raw[near]).max() > 100
    finally:
        session_world.close()
    s = study.StudySession(study.CR5, tmp_path, "S01", seed=1, per_condition=1)
    goal = s.spec.goal
    assert f"move to Goal {goal}, {GOAL_DESCRIPTIONS['cr5'][goal]}." in s.instructions()
    s.close()
    assert "Goal 0, the orange box on the left" in live.goal_legend("cr5", 2)
    # the paper's scene figure (notebook 04) keeps its colours
    assert arm.ArmWorld.__init__.__defaults__[-1] == arm.FIGURE_GOAL_COLOURS
