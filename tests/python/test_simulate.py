# tptdg.simulate against the CLI's `simulate --format json`, and the controls along the trajectory.
import numpy as np
import pytest

import tptdg
from conftest import SOURCE_DIR, SPACE_EXAMPLES, TEAM_EXAMPLES, as_cli_json, cli_json

CIRCLE = str(SOURCE_DIR / "examples" / "circle.yaml")


# The plane's circle and every 3-D example: rows [t, xP, xE, B] with D coordinates each.
SCENARIOS = [CIRCLE, *SPACE_EXAMPLES]


@pytest.mark.parametrize("path", SCENARIOS, ids=lambda p: p.rsplit("/", 1)[-1])
def test_simulate_equals_the_cli_json(path):
    expected = cli_json("simulate", path)
    sc = tptdg.load_scenario(path)
    got = tptdg.simulate(sc)
    d = sc.dimension
    assert got["trajectory"].shape == (len(expected["trajectory"]), 2 * d + 2)
    assert np.array_equal(got["trajectory"], np.array(expected["trajectory"]))
    for key in ("outcome", "t_final", "t_switch", "capture_radius", "dt", "strategies", "warnings"):
        assert got[key] == expected[key], key
    assert [list(got["final"][k]) for k in ("pursuer", "evader")] == [expected["final"][k] for k in ("pursuer", "evader")]


@pytest.mark.parametrize("path", SCENARIOS, ids=lambda p: p.rsplit("/", 1)[-1])
def test_the_controls_move_the_players_along_the_trajectory(path):
    sc = tptdg.load_scenario(path)
    d = sc.dimension
    r = tptdg.simulate(sc)
    tr, up, ue = r["trajectory"], r["u_pursuer"], r["u_evader"]
    assert up.shape == ue.shape == (len(tr), d)
    step = np.diff(tr[:, 0])[:, None]
    # Controls are held over each step, so the motion is exactly speed * control * dt.
    assert np.allclose(np.diff(tr[:, 1:1 + d], axis=0), sc.vp * up[:-1] * step, atol=1e-12)
    assert np.allclose(np.diff(tr[:, 1 + d:1 + 2 * d], axis=0), sc.ve * ue[:-1] * step, atol=1e-12)
    assert np.all(np.linalg.norm(up, axis=1) <= 1 + 1e-12)
    assert not up[-1].any() and not ue[-1].any()


def test_simulate_from_arguments_with_strategies():
    target = tptdg.Target.circle((0, 0), 1)
    r = tptdg.simulate(target, (0, -3), (3, 2), 1, 0.5, pursuer_strategy="pure-pursuit",
                       evader_strategy="straight:0,0", dt=0.01, t_max=30)
    assert r["strategies"] == {"pursuer": "pure-pursuit", "evader": "straight:0,0"}
    heading = -r["trajectory"][:-1, 3:5] / np.linalg.norm(r["trajectory"][:-1, 3:5], axis=1)[:, None]
    assert np.allclose(r["u_evader"][:-1], heading, atol=1e-9)
    assert r["outcome"] in ("capture", "attack")
    with pytest.raises(tptdg.Error, match="strategy"):
        tptdg.simulate(target, (0, -3), (3, 2), 1, 0.5, evader_strategy="teleport")
    with pytest.raises(tptdg.Error, match="dt"):
        tptdg.simulate(target, (0, -3), (3, 2), 1, 0.5, dt=-1)


@pytest.mark.parametrize("max_group,reassign", [(1, "never"), (2, "events")])
def test_a_team_scenario_plays_as_the_cli_does(max_group, reassign):
    assert TEAM_EXAMPLES
    for path in TEAM_EXAMPLES:
        sc = tptdg.load_scenario(path)
        assert sc.is_team
        expected = cli_json("simulate", path, "--max-group", max_group, "--reassign", reassign)
        got = tptdg.simulate(sc, max_group=max_group, reassign=reassign)
        players = len(expected["pursuers"]) + len(expected["evaders"])
        assert got["trajectory"].shape == (len(expected["trajectory"]), 1 + 2 * players)
        assert np.array_equal(got["trajectory"], np.array(expected["trajectory"]))
        for key in ("dt", "max_group", "reassign", "evaders", "pursuers", "t_final", "capture_radius", "warnings"):
            assert as_cli_json(got[key]) == expected[key], key


def test_team_options_are_refused_for_a_two_player_game():
    sc = tptdg.load_scenario(CIRCLE)
    assert not sc.is_team
    with pytest.raises(tptdg.Error, match="max_group and reassign apply to a team scenario"):
        tptdg.simulate(sc, max_group=1)
    with pytest.raises(tptdg.Error, match="reassign"):
        tptdg.simulate(tptdg.load_scenario(TEAM_EXAMPLES[0]), reassign="sometimes")
