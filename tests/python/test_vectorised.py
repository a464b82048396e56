# tptdg.barrier, value and winner over arrays of states.
import numpy as np
import pytest

import tptdg

TARGET = tptdg.Target.ellipse((0.2, -0.1), (1.5, 0.8), rotation_deg=25)
VP, VE = 1.0, 0.6


def random_states(n, seed):
    rng = np.random.default_rng(seed)
    return rng.uniform(-4, 4, (n, 2)), rng.uniform(-4, 4, (n, 2))


def test_barrier_equals_one_by_one_calls_on_1e5_states():
    p, e = random_states(100_000, 1)
    b = tptdg.barrier(TARGET, p, e, VP, VE)
    assert b.shape == (100_000,) and b.dtype == np.float64
    one_by_one = np.array([tptdg.barrier(TARGET, p[i], e[i], VP, VE) for i in range(len(p))])
    assert np.array_equal(b, one_by_one)
    assert (b > 0).any() and (b <= 0).any()  # both sets are sampled


def test_barrier_equals_solve():
    p, e = random_states(20, 2)
    b = tptdg.barrier(TARGET, p, e, VP, VE)
    for i in range(len(p)):
        assert b[i] == tptdg.solve(TARGET, tuple(p[i]), tuple(e[i]), VP, VE)["barrier"]


@pytest.mark.parametrize("quantity", [tptdg.barrier, tptdg.value, tptdg.winner])
def test_the_result_does_not_depend_on_the_thread_count(quantity):
    p, e = random_states(5_000, 3)
    one = quantity(TARGET, p, e, VP, VE, threads=1)
    two = quantity(TARGET, p, e, VP, VE, threads=2)
    assert np.array_equal(one, two)
    assert np.array_equal(one, quantity(TARGET, p, e, VP, VE, threads=7))


def test_value_equals_solve_with_the_newton_attack_solver():
    p, e = random_states(40, 4)
    v = tptdg.value(TARGET, p, e, VP, VE)
    games = set()
    for i in range(len(p)):
        s = tptdg.solve(TARGET, tuple(p[i]), tuple(e[i]), VP, VE, attack_solver="newton")
        games.add(s["game"])
        if TARGET.h(*e[i]) > 0:  # an evader already inside has attacked: solve says so, value does not
            assert v[i] == pytest.approx(s["value"], abs=1e-9)
    assert games == {"capture", "attack"}


def test_winner_is_the_sign_of_the_barrier():
    p, e = random_states(2_000, 5)
    w = tptdg.winner(TARGET, p, e, VP, VE)
    assert np.array_equal(w, np.where(tptdg.barrier(TARGET, p, e, VP, VE) > 0, 1.0, -1.0))
    s = tptdg.solve(TARGET, tuple(p[0]), tuple(e[0]), VP, VE)
    assert w[0] == (1.0 if s["winner"] == "pursuer" else -1.0)


def test_a_single_point_broadcasts():
    _, e = random_states(300, 6)
    pursuer = np.array([1.0, -0.5])
    expected = tptdg.barrier(TARGET, np.tile(pursuer, (300, 1)), e, VP, VE)
    assert np.array_equal(tptdg.barrier(TARGET, pursuer, e, VP, VE), expected)
    assert np.array_equal(tptdg.barrier(TARGET, pursuer.reshape(1, 2), e, VP, VE), expected)
    assert np.array_equal(tptdg.barrier(TARGET, e, pursuer, VP, VE), tptdg.barrier(TARGET, e, np.tile(pursuer, (300, 1)), VP, VE))
    both = tptdg.barrier(TARGET, pursuer, e[0], VP, VE)
    assert both.shape == () and both == expected[0]


def test_lists_integers_and_strided_arrays_are_accepted():
    _, e = random_states(10, 7)
    expected = tptdg.barrier(TARGET, (1.0, -3.0), e, VP, VE)
    assert np.array_equal(tptdg.barrier(TARGET, [1, -3], e.tolist(), VP, VE), expected)
    wide = np.zeros((10, 4))
    wide[:, ::2] = e
    assert np.array_equal(tptdg.barrier(TARGET, np.array([1, -3], dtype=np.int32), wide[:, ::2], VP, VE), expected)


def test_nan_states_give_nan_and_leave_the_others():
    p, e = random_states(6, 8)
    e[1, 0] = np.nan
    p[4, 1] = np.inf
    for quantity in (tptdg.barrier, tptdg.value, tptdg.winner):
        r = quantity(TARGET, p, e, VP, VE)
        assert np.isnan(r[[1, 4]]).all()
        keep = [0, 2, 3, 5]
        assert np.array_equal(r[keep], quantity(TARGET, p[keep], e[keep], VP, VE))


@pytest.mark.parametrize("bad, what", [
    (np.zeros((5, 3)), "shape"),
    (np.zeros((2, 2, 2)), "shape"),
    (np.zeros(3), "shape"),
    (np.zeros((5, 2), dtype=complex), "dtype"),
    (np.array([["a", "b"]]), "dtype"),
    (np.array([[1, 2]], dtype=object), "dtype"),
])
def test_bad_arrays_raise(bad, what):
    with pytest.raises(tptdg.Error, match=what):
        tptdg.barrier(TARGET, bad, np.zeros((5, 2)), VP, VE)
    with pytest.raises(tptdg.Error, match=what):
        tptdg.value(TARGET, (0, -3), bad, VP, VE)


def test_arrays_that_do_not_broadcast_and_bad_arguments_raise():
    with pytest.raises(tptdg.Error, match="broadcast"):
        tptdg.barrier(TARGET, np.zeros((3, 2)), np.ones((4, 2)), VP, VE)
    with pytest.raises(tptdg.Error, match="threads"):
        tptdg.barrier(TARGET, (0, -3), (3, 3), VP, VE, threads=0)
    with pytest.raises(tptdg.Error, match="evader speed"):
        tptdg.winner(TARGET, (0, -3), (3, 3), 0.5, 0.6)


def test_barrier_curve_points_are_on_the_barrier():
    curve = tptdg.barrier_curve(TARGET, (1.0, -2.5), VP, VE, points=300)
    assert curve.shape == (300, 2)
    assert np.abs(tptdg.barrier(TARGET, (1.0, -2.5), curve, VP, VE)).max() < 1e-9
    with pytest.raises(tptdg.Error):
        tptdg.barrier_curve(TARGET, (1.0, -2.5), VP, VE, points=2)
