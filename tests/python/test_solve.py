# tptdg.solve and the scenario objects against the CLI's `solve --format json`.
import pytest

import tptdg
from conftest import EXAMPLES, SOURCE_DIR, TEAM_EXAMPLES, as_cli_json, cli_json, run_cli


def test_examples_exist():
    assert len(EXAMPLES) >= 5


def test_solve_scenario_equals_the_cli_json(example):
    expected = cli_json("solve", example)
    got = tptdg.solve(tptdg.load_scenario(example))
    assert list(got) == list(expected)  # the same keys, in the same order
    assert as_cli_json(got) == expected


@pytest.mark.parametrize("max_group", [1, 2])
def test_a_team_scenario_equals_the_cli_json(max_group):
    assert TEAM_EXAMPLES
    for path in TEAM_EXAMPLES:
        expected = cli_json("solve", path, "--max-group", max_group)
        got = tptdg.solve(tptdg.load_scenario(path), max_group=max_group)
        assert list(got) == list(expected)
        assert as_cli_json(got) == expected
        assert got["max_group"] == max_group
    with pytest.raises(tptdg.Error, match="max_group applies to a team scenario"):
        tptdg.solve(tptdg.Target.circle((0, 0), 1), (2, 0), (3, 1), 1, 0.5, max_group=1)


def test_a_scenario_capture_radius_is_solved_as_the_cli_does(tmp_path):
    text = (SOURCE_DIR / "examples" / "circle.yaml").read_text()
    path = tmp_path / "radius.yaml"
    path.write_text(text + "\ncapture_radius: 0.2\n")
    expected = cli_json("solve", path)
    got = tptdg.solve(tptdg.load_scenario(path))  # a pathlib.Path, as any os.PathLike
    assert got["capture_radius"] == 0.2
    assert as_cli_json(got) == expected
    assert got["barrier"] != tptdg.solve(tptdg.load_scenario(SOURCE_DIR / "examples" / "circle.yaml"))["barrier"]


def test_solve_from_arguments_equals_the_scenario(example):
    sc = tptdg.load_scenario(example)
    from_file = tptdg.solve(sc)
    given = tptdg.solve(sc.target, sc.pursuer, sc.evader, sc.vp, sc.ve)
    assert given["inputs"]["source"] == "python"
    del given["inputs"]["source"], from_file["inputs"]["source"]
    assert given == from_file


def test_an_expression_target_equals_the_cli_flags():
    flags = ["--target", "x^2 + y^2/4 - 1", "--pursuer", "1,-2", "--evader", "3,2", "--vp", "1", "--ve", "0.6"]
    expected = cli_json("solve", *flags)
    got = tptdg.solve(tptdg.Target("x^2 + y^2/4 - 1"), (1, -2), (3, 2), 1, 0.6)
    got["inputs"]["source"] = expected["inputs"]["source"]  # "python" against "command line"
    assert as_cli_json(got) == expected


def test_ellipse_and_polygon_targets_are_built():
    e = tptdg.Target.ellipse((0, 0), (2, 1), rotation_deg=30)
    p = tptdg.Target.polygon([(1.5, 0), (0.6, 1.2), (-1.2, 0.9), (-1.4, -0.6), (0.4, -1.3)])
    assert e.h(0, 0) < 0 < e.h(3, 0)
    assert p.h(0, 0) < 0 < p.h(3, 0)
    assert "ellipse" in e.description and "polygon" in p.description


def test_errors_are_value_errors_with_the_cli_message():
    assert issubclass(tptdg.Error, ValueError)
    code, _, err = run_cli("solve", EXAMPLES[0], "--vp", "0.5", "--ve", "1")
    assert code == 2
    with pytest.raises(tptdg.Error) as e:
        tptdg.solve(tptdg.Target.circle((0, 0), 1), (0, -2), (3, 2), 0.5, 1)
    assert str(e.value) in err
    with pytest.raises(tptdg.Error, match="radius"):
        tptdg.Target.circle((0, 0), -1)
    with pytest.raises(tptdg.Error):
        tptdg.Target("x^2 + (y")
    with pytest.raises(tptdg.Error, match="no-such-file"):
        tptdg.load_scenario("no-such-file.yaml")


def test_solve_scenario_refuses_extra_arguments():
    with pytest.raises(tptdg.Error, match="no positions"):
        tptdg.solve(tptdg.load_scenario(EXAMPLES[0]), (0, 0))
