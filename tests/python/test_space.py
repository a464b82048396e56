# The game in space (3-D scenarios: sphere and ellipsoid targets) in the Python package: solve
# against the CLI's JSON, the vectorised functions over (n, 3) arrays, the barrier surface, the
# figure (its bytes against the CLI's: test_figures.py), and the errors of mixing dimensions.
import json

import numpy as np
import pytest

import tptdg
from conftest import SOURCE_DIR, SPACE_EXAMPLES, as_cli_json, cli_json, run_cli

VP, VE = 1.0, 0.6
SPHERE = tptdg.Target.sphere((0.3, -0.2, 0.1), 1.2)
ELLIPSOID = tptdg.Target.ellipsoid((0, 0, 0), (2, 1, 0.7), rotation_deg=(30, 20, 10))


def random_states(n, seed):
    rng = np.random.default_rng(seed)
    return rng.uniform(-4, 4, (n, 3)), rng.uniform(-4, 4, (n, 3))


@pytest.fixture(params=SPACE_EXAMPLES, ids=lambda p: p.rsplit("/", 1)[-1])
def space_example(request):
    return request.param


def test_every_3d_example_is_found():
    assert [p.rsplit("/", 1)[-1] for p in SPACE_EXAMPLES] == ["ellipsoid-3d.yaml", "sphere-3d.yaml", "superellipsoid-3d.yaml"]


def test_solve_of_a_3d_scenario_equals_the_cli_json(space_example):
    expected = cli_json("solve", space_example)
    got = tptdg.solve(tptdg.load_scenario(space_example))
    assert list(got) == list(expected)
    assert as_cli_json(got) == expected
    point = "capture_point" if got["game"] == "capture" else "attack_point"
    for key in (point, "projection", "u_pursuer", "u_evader"):
        assert len(got[key]) == 3
    assert len(got["apollonius"]["center"]) == 3


def test_both_games_are_among_the_examples():
    games = {tptdg.solve(tptdg.load_scenario(p))["game"] for p in SPACE_EXAMPLES}
    assert games == {"capture", "attack"}


def test_a_3d_scenario_has_3d_positions_and_targets(space_example):
    sc = tptdg.load_scenario(space_example)
    assert sc.dimension == 3 and sc.target.dimension == 3
    assert len(sc.pursuer) == 3 and len(sc.evader) == 3
    from_file = tptdg.solve(sc)
    given = tptdg.solve(sc.target, sc.pursuer, sc.evader, sc.vp, sc.ve)
    assert given["inputs"]["source"] == "python"
    del given["inputs"]["source"], from_file["inputs"]["source"]
    assert given == from_file
    # numpy arrays as positions
    again = tptdg.solve(sc.target, np.array(sc.pursuer), np.array(sc.evader), sc.vp, sc.ve)
    assert again["barrier"] == given["barrier"]


def test_the_built_in_3d_targets_equal_the_files():
    sc = tptdg.load_scenario([p for p in SPACE_EXAMPLES if "ellipsoid" in p][0])
    assert ELLIPSOID.description == sc.target.description
    ours = tptdg.solve(ELLIPSOID, sc.pursuer, sc.evader, sc.vp, sc.ve)
    assert as_cli_json(ours)["inputs"]["target"] == cli_json("solve", SPACE_EXAMPLES[0])["inputs"]["target"]
    assert SPHERE.h(0.3, -0.2, 0.1) == pytest.approx(-1.0)  # h = |z - c|^2 / rho^2 - 1
    assert SPHERE.h(0.3, -0.2, 1.3) == pytest.approx(0.0, abs=1e-12)
    assert ELLIPSOID.h(0, 0, 0) < 0 < ELLIPSOID.h(0, 0, 0.8)
    assert tptdg.Target.circle((0, 0), 1).dimension == 2
    with pytest.raises(tptdg.Error, match="x, y and z"):
        SPHERE.h(0, 0)
    with pytest.raises(tptdg.Error, match="no z"):
        tptdg.Target.circle((0, 0), 1).h(0, 0, 0)
    with pytest.raises(tptdg.Error, match="radius"):
        tptdg.Target.sphere((0, 0, 0), -1)
    with pytest.raises(tptdg.Error, match="semi-ax"):
        tptdg.Target.ellipsoid((0, 0, 0), (1, 0, 1))


def test_the_sphere_barrier_is_the_closed_form():
    p, e = random_states(5_000, 11)
    b = tptdg.barrier(SPHERE, p, e, VP, VE)
    gamma = VE / VP
    c = (e - gamma**2 * p) / (1 - gamma**2)
    r = gamma * np.linalg.norm(e - p, axis=1) / (1 - gamma**2)
    closed = np.linalg.norm(c - np.array([0.3, -0.2, 0.1]), axis=1) - 1.2 - r
    outside = np.linalg.norm(c - np.array([0.3, -0.2, 0.1]), axis=1) > 1.2  # C inside: B = -R there
    assert outside.sum() > 1000
    assert np.abs(b[outside] - closed[outside]).max() < 1e-9
    assert (b > 0).any() and (b <= 0).any()


@pytest.mark.parametrize("target", [SPHERE, ELLIPSOID], ids=["sphere", "ellipsoid"])
def test_vectorised_barrier_equals_one_by_one_calls_and_solve(target):
    p, e = random_states(3_000, 12)
    b = tptdg.barrier(target, p, e, VP, VE)
    assert b.shape == (3_000,) and b.dtype == np.float64
    one_by_one = np.array([tptdg.barrier(target, p[i], e[i], VP, VE) for i in range(len(p))])
    assert np.array_equal(b, one_by_one)
    for i in range(10):
        assert b[i] == tptdg.solve(target, p[i], e[i], VP, VE)["barrier"]


@pytest.mark.parametrize("quantity", [tptdg.barrier, tptdg.value, tptdg.winner])
@pytest.mark.parametrize("target", [SPHERE, ELLIPSOID], ids=["sphere", "ellipsoid"])
def test_3d_results_do_not_depend_on_the_thread_count(quantity, target):
    n = 400 if quantity is tptdg.value else 4_000  # value's attack points are Ipopt's, one at a time
    p, e = random_states(n, 13)
    one = quantity(target, p, e, VP, VE, threads=1)
    assert np.array_equal(one, quantity(target, p, e, VP, VE, threads=2))
    assert np.array_equal(one, quantity(target, p, e, VP, VE, threads=5))
    single = np.array([quantity(target, p[i], e[i], VP, VE, threads=1) for i in range(0, n, 17)])
    assert np.array_equal(one[::17], single)


def test_3d_value_and_winner_agree_with_solve():
    p, e = random_states(30, 14)
    v = tptdg.value(ELLIPSOID, p, e, VP, VE)
    w = tptdg.winner(ELLIPSOID, p, e, VP, VE)
    assert np.array_equal(w, np.where(tptdg.barrier(ELLIPSOID, p, e, VP, VE) > 0, 1.0, -1.0))
    games = set()
    for i in range(len(p)):
        s = tptdg.solve(ELLIPSOID, p[i], e[i], VP, VE, attack_solver="newton")
        games.add(s["game"])
        assert w[i] == (1.0 if s["winner"] == "pursuer" else -1.0)
        if ELLIPSOID.h(*e[i]) > 0:
            assert v[i] == pytest.approx(s["value"], abs=1e-8)
    assert games == {"capture", "attack"}


def test_a_single_3d_point_broadcasts_and_nan_gives_nan():
    _, e = random_states(200, 15)
    pursuer = np.array([1.0, -2.5, 0.5])
    expected = tptdg.barrier(ELLIPSOID, np.tile(pursuer, (200, 1)), e, VP, VE)
    assert np.array_equal(tptdg.barrier(ELLIPSOID, pursuer, e, VP, VE), expected)
    assert np.array_equal(tptdg.barrier(ELLIPSOID, pursuer.reshape(1, 3), e, VP, VE), expected)
    assert np.array_equal(tptdg.barrier(ELLIPSOID, [1, -2.5, 0.5], e.tolist(), VP, VE), expected)
    both = tptdg.barrier(ELLIPSOID, pursuer, e[0], VP, VE)
    assert both.shape == () and both == expected[0]
    e[3, 2] = np.nan
    r = tptdg.value(ELLIPSOID, pursuer, e, VP, VE)
    assert np.isnan(r[3]) and not np.isnan(np.delete(r, 3)).any()


@pytest.mark.parametrize("quantity", [tptdg.barrier, tptdg.value, tptdg.winner])
def test_arrays_of_the_other_dimension_raise_one_line(quantity):
    circle = tptdg.Target.circle((0, 0), 1)
    cases = [(ELLIPSOID, np.zeros((4, 2)), np.zeros((4, 3)), r"shape \(4, 2\) for a 3-D target"),
             (ELLIPSOID, np.zeros(3), np.zeros(2), r"shape \(2,\) for a 3-D target"),
             (circle, np.zeros((4, 3)), np.zeros((4, 2)), r"shape \(4, 3\) for a 2-D target")]
    for target, p, e, message in cases:
        with pytest.raises(tptdg.Error, match=message) as error:
            quantity(target, p, e, VP, VE)
        assert "\n" not in str(error.value)
    with pytest.raises(tptdg.Error, match="broadcast"):
        quantity(ELLIPSOID, np.zeros((3, 3)), np.ones((4, 3)), VP, VE)


def test_positions_of_the_other_dimension_raise_one_line():
    for call in (lambda: tptdg.solve(ELLIPSOID, (0, -3), (3, 1, 0), VP, VE),
                 lambda: tptdg.solve(tptdg.Target.circle((0, 0), 1), (0, -3, 0), (3, 1), VP, VE)):
        with pytest.raises(tptdg.Error) as error:
            call()
        assert "\n" not in str(error.value) and "-D" in str(error.value)


def test_barrier_surface_is_closed_on_b_zero_and_equals_the_cli(tmp_path):
    sc = tptdg.load_scenario([p for p in SPACE_EXAMPLES if "ellipsoid" in p][0])
    vertices, triangles = tptdg.barrier_surface(sc.target, sc.pursuer, sc.vp, sc.ve, points=2000)
    assert vertices.dtype == np.float64 and vertices.shape[1] == 3
    assert triangles.dtype == np.int64 and triangles.shape[1] == 3
    assert abs(len(vertices) - 2000) < 400 and len(triangles) == 2 * len(vertices) - 4  # a closed genus-0 mesh
    assert np.abs(tptdg.barrier(sc.target, sc.pursuer, vertices, sc.vp, sc.ve)).max() <= 1e-9
    edges = {}
    for a, b, c in triangles:
        for edge in ((a, b), (b, c), (c, a)):
            edges[edge] = edges.get(edge, 0) + 1
    assert set(edges.values()) == {1}  # each directed edge once...
    assert all((b, a) in edges for a, b in edges)  # ...and its reverse once: every edge in two triangles
    expected = cli_json("barrier", SPACE_EXAMPLES[0], "--points", 2000)
    assert vertices.tolist() == expected["vertices"]
    assert triangles.tolist() == expected["triangles"]
    default_vertices, _ = tptdg.barrier_surface(sc.target, sc.pursuer, sc.vp, sc.ve)
    assert len(default_vertices) == len(cli_json("barrier", SPACE_EXAMPLES[0])["vertices"]) == 642


def test_barrier_surface_and_curve_refuse_the_other_dimension():
    with pytest.raises(tptdg.Error, match="barrier_curve"):
        tptdg.barrier_surface(tptdg.Target.circle((0, 0), 1), (0, -3, 0), VP, VE)
    with pytest.raises(tptdg.Error, match="barrier_surface"):
        tptdg.barrier_curve(SPHERE, (0, -3), VP, VE)
    with pytest.raises(tptdg.Error, match="points"):
        tptdg.barrier_surface(SPHERE, (0, -3, 0), VP, VE, points=4)
    with pytest.raises(tptdg.Error, match="finite"):
        tptdg.barrier_surface(SPHERE, (0, np.nan, 0), VP, VE)
    with pytest.raises(tptdg.Error, match="evader speed"):
        tptdg.barrier_surface(SPHERE, (0, -3, 0), 0.5, 0.6)


def test_figure_of_a_3d_scenario_shows_itself(tmp_path):
    sc = tptdg.load_scenario(SPACE_EXAMPLES[-1])
    png = tptdg.figure(sc)._repr_png_()
    assert png.startswith(b"\x89PNG\r\n\x1a\n")
    tptdg.render(sc, tmp_path / "same.png")
    assert (tmp_path / "same.png").read_bytes() == png
    assert "<svg" in tptdg.figure(sc)._repr_svg_()
    with pytest.raises(tptdg.Error, match="raster"):
        tptdg.render(sc, tmp_path / "x.tikz")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["same.png"]


def test_simulate_in_3d_from_arguments_and_its_errors():
    r = tptdg.simulate(SPHERE, (0, -3, 0), (3, 2, 1), VP, VE, pursuer_strategy="pure-pursuit",
                       evader_strategy="straight:0.3,-0.2,0.1", dt=0.01, t_max=30)
    assert r["strategies"] == {"pursuer": "pure-pursuit", "evader": "straight:0.3,-0.2,0.1"}
    assert r["outcome"] in ("capture", "attack")
    assert len(r["final"]["evader"]) == 3
    for kwargs, message in (({"evader_strategy": "straight:1,2"}, "use straight:X,Y,Z"),
                            ({"capture_radius": 0.1}, "capture radius is 2-D only")):
        with pytest.raises(tptdg.Error, match=message) as error:
            tptdg.simulate(SPHERE, (0, -3, 0), (3, 2, 1), VP, VE, **kwargs)
        assert "\n" not in str(error.value)
    with pytest.raises(tptdg.Error, match="3"):
        tptdg.simulate(SPHERE, (0, -3), (3, 2, 1), VP, VE)


def test_an_expression_with_z_is_a_target_in_space():
    # The same body as the built-in ellipsoid with semi-axes (1, 1, 2): the same B everywhere.
    expression = tptdg.Target("x^2 + y^2 + (z/2)^2 - 1", interior_point=(0, 0, 0.5))
    shape = tptdg.Target.ellipsoid((0, 0, 0), (1, 1, 2))
    assert expression.dimension == 3
    p, e = random_states(200, 7)
    outside = (np.linalg.norm(e, axis=1) > 2.5) & (np.linalg.norm(p, axis=1) > 2.5)
    p, e = p[outside], e[outside]
    assert np.allclose(tptdg.barrier(expression, p, e, VP, VE), tptdg.barrier(shape, p, e, VP, VE), rtol=1e-9, atol=1e-9)
    assert tptdg.simulate(expression, (0, -3, 0), (3, 2, 1), VP, VE)["trajectory"].shape[1] == 8
    for text, point, message in (("x^2 + y^2 + z^2 - 1", (0, 0), r"2 coordinates but the target is 3-D; pass \(x, y, z\)"),
                                 ("x^2 + y^2 + z^2 - 1", (0, 0, 0, 0), "4 coordinates but the target is 3-D"),
                                 ("x^2 + y^2 - 1", (0, 0, 0), r"3 coordinates but the target is 2-D; pass \(x, y\)"),
                                 ("x^2 + y^2 + z^2 - 1", (2, 0, 0), "not inside the target")):
        with pytest.raises(tptdg.Error, match=message) as error:
            tptdg.Target(text, interior_point=point)
        assert "\n" not in str(error.value)


def test_the_camera_of_a_3d_figure_is_the_cli_s_azimuth_and_elevation(tmp_path):
    sphere = str(SOURCE_DIR / "examples" / "sphere-3d.yaml")
    sc = tptdg.load_scenario(sphere)
    tptdg.render(sc, tmp_path / "ours.png", azimuth=-30, elevation=35)
    code, _, err = run_cli("render", sphere, "--azimuth", "-30", "--elevation", "35", "-o", tmp_path / "cli.png")
    assert code == 0, err
    turned = (tmp_path / "ours.png").read_bytes()
    assert turned == (tmp_path / "cli.png").read_bytes()
    assert tptdg.figure(sc, azimuth=-30, elevation=35)._repr_png_() == turned
    assert tptdg.figure(sc)._repr_png_() != turned
    with pytest.raises(tptdg.Error, match="elevation") as error:
        tptdg.render(sc, tmp_path / "x.png", elevation=95)
    assert "\n" not in str(error.value)
    circle = tptdg.load_scenario(str(SOURCE_DIR / "examples" / "circle.yaml"))
    with pytest.raises(tptdg.Error, match="this scenario is 2-D: leave them out"):
        tptdg.figure(circle, azimuth=10).to_bytes("png")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["cli.png", "ours.png"]
