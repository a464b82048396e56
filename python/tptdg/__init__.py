"""tptdg: the target-defense game (Lee & Bakolas), solved exactly: two players or teams.

A thin front end over the C++ libraries of the tptdg-figure tool: the same solver, the same
figures and the same error messages (``tptdg.Error``, a ``ValueError``).

Positions are pairs ``(x, y)``; speeds ``vp > ve > 0``. The vectorised functions (``barrier``,
``value``, ``winner``) take NumPy arrays of points of shape ``(n, 2)`` or one point ``(2,)``, which
broadcasts against the other argument, and return float64 arrays.

The game in space: a ``Target.sphere`` or ``Target.ellipsoid`` (or a loaded scenario with such a
target) is 3-D (``target.dimension == 3``); its positions are triples ``(x, y, z)``, the arrays of
the vectorised functions ``(n, 3)``, ``solve`` gives the CLI's keys with 3-vectors,
``barrier_surface`` the closed surface B = 0, ``simulate`` plays it (rows ``[t, xP, yP, zP, xE,
yE, zE, B]``), and ``render``/``figure`` draw it in space.
"""

import operator as _operator
import os as _os

import numpy as _np

from ._tptdg import Error, Scenario, Target, __version__
from . import _tptdg

__all__ = ["Error", "Figure", "Scenario", "Target", "__version__", "barrier", "barrier_curve", "barrier_surface", "figure", "grid",
           "compare", "load_scenario", "read_grid", "render", "simulate", "solve", "value", "winner"]


def load_scenario(path):
    """Reads and checks a scenario file (YAML, a ``str`` or ``os.PathLike`` path); errors name
    FILE:LINE:COLUMN as the CLI's do."""
    return _tptdg.load_scenario(_os.fspath(path))


def solve(target, pursuer=None, evader=None, vp=None, ve=None, attack_solver="ipopt", max_group=2):
    """Solves the game at one state: a dict with the keys of ``tptdg-figure solve --format json``.

    ``solve(scenario)`` solves a loaded scenario (its ``attack_solver`` and capture radius if set;
    a team scenario, with ``pursuers:`` and ``evaders:`` lists, as ``solve --max-group
    max_group``: pairwise and team barriers, the assignment); ``solve(target, pursuer, evader, vp,
    ve)`` a two-player state given here. Non-finite numbers stay floats (the CLI writes them as null).
    For a 3-D target the positions are ``(x, y, z)`` and the points of the dict (``apollonius.center``,
    ``projection``, ``capture_point`` or ``attack_point``, ``u_pursuer``, ``u_evader``) 3-vectors.
    """
    if isinstance(target, Scenario):
        if pursuer is not None or evader is not None or vp is not None or ve is not None:
            raise Error("solve(scenario) takes no positions or speeds; they come from the scenario")
        return _tptdg.solve_scenario(target, int(max_group))
    if max_group != 2:
        raise Error("max_group applies to a team scenario: pass solve(load_scenario(path), max_group=G)")
    return _tptdg.solve(target, pursuer, evader, vp, ve, attack_solver)


def _points(name, a, dimension):
    """``a`` as C-contiguous float64 points (m, dimension), and whether it was a single point."""
    a = _np.asarray(a)
    if a.dtype.kind not in "fiu":
        raise Error(f"{name}: dtype {a.dtype} is not a real number type; pass float64 coordinates")
    if a.ndim not in (1, 2) or a.shape[-1] != dimension:
        raise Error(f"{name}: shape {a.shape} for a {dimension}-D target; pass an array of points of shape "
                    f"(n, {dimension}) or one point of shape ({dimension},)")
    return _np.ascontiguousarray(a, dtype=_np.float64).reshape(-1, dimension), a.ndim == 1


def _per_state(quantity, target, pursuers, evaders, vp, ve, threads):
    p, p_single = _points("pursuers", pursuers, target.dimension)
    e, e_single = _points("evaders", evaders, target.dimension)
    if len(p) != len(e) and 1 not in (len(p), len(e)):
        raise Error(f"pursuers {p.shape} and evaders {e.shape} do not broadcast; "
                    "give the same number of each, or one of either")
    result = quantity(target, p, e, float(vp), float(ve), threads)
    return result.reshape(()) if p_single and e_single else result


_VECTORISED_DOC = """

    ``pursuers`` and ``evaders`` are points of shape ``(n, 2)`` or a single point ``(2,)`` (or
    ``(1, 2)``); for a 3-D target ``(n, 3)``, ``(3,)`` or ``(1, 3)``. They are broadcast as NumPy
    does; the result has shape ``(n,)`` (``()`` for two single
    points), float64. A state with a NaN or infinite coordinate gives NaN. Computed on ``threads``
    threads (None: all cores) with the GIL released; the result does not depend on the thread
    count. Arrays of another shape or of a non-real dtype raise ``tptdg.Error``.
    """


def barrier(target, pursuers, evaders, vp, ve, threads=None):
    return _per_state(_tptdg.barrier, target, pursuers, evaders, vp, ve, threads)


def value(target, pursuers, evaders, vp, ve, threads=None):
    return _per_state(_tptdg.value, target, pursuers, evaders, vp, ve, threads)


def winner(target, pursuers, evaders, vp, ve, threads=None):
    return _per_state(_tptdg.winner, target, pursuers, evaders, vp, ve, threads)


barrier.__doc__ = ("The barrier B = dist(C, target) - R at each state: > 0 where the pursuer wins "
                   "(capture), <= 0 where the evader does (attack)." + _VECTORISED_DOC)
value.__doc__ = ("The game's value at each state: Vc = B in the capture set, Va (the pursuer's distance "
                 "to the attack point when the evader arrives, by the newton attack-point solver) in "
                 "the attack set." + _VECTORISED_DOC)
winner.__doc__ = ("Who wins at each state: +1.0 the pursuer (B > 0), -1.0 the evader (B <= 0)."
                  + _VECTORISED_DOC)


def _scenario(scenario):
    """A loaded scenario, from a ``Scenario`` or a path to a scenario file."""
    return scenario if isinstance(scenario, Scenario) else load_scenario(str(scenario))


def _lattice(over, box, shape):
    """``box`` and ``shape`` as the C++ side takes them; the checks of ``tptdg-figure grid``
    (box min < max, 2 or 4 axes for ``over``, no overflow) are made there."""
    if box is None or shape is None:
        raise Error("grid needs box=(xmin, ymin, xmax, ymax) and shape=(n1, n2) or (n1, n2, n3, n4)")
    box = tuple(float(v) for v in box)
    if len(box) != 4:
        raise Error(f"box has {len(box)} numbers; pass (xmin, ymin, xmax, ymax)")
    try:
        shape = tuple(_operator.index(n) for n in shape)
    except TypeError:
        shape = (0,)
    if any(n < 2 or n >= 2**62 for n in shape):
        raise Error(f"shape {shape}: every axis is a whole number of nodes, at least 2")
    return str(over), box, shape


def grid(scenario, over="evader", box=None, shape=None, quantity="barrier", threads=None):
    """``quantity`` on a lattice of states, as ``tptdg-figure grid`` writes it: a float64 array.

    ``scenario`` is a ``Scenario`` or a scenario file's path. Nodes are ``numpy.linspace(min, max,
    n)`` on each axis of ``box = (xmin, ymin, xmax, ymax)``. ``over="evader"``: the pursuer at the
    scenario's start, ``shape=(nx, ny)``, the result indexed ``[x, y]`` (``indexing="ij"``);
    ``over="state"``: ``shape=(nxp, nyp, nxe, nye)``, indexed ``[xP, yP, xE, yE]``, both players over
    the box. ``quantity``: ``"barrier"`` (B), ``"value"`` (signed: +Vc in the capture set, -Va in the
    attack set, NaN with the evader in the target or where the attack-point solve failed) or
    ``"winner"`` (+1.0 the pursuer, -1.0 the evader). Computed on ``threads`` threads (None: all
    cores) with the GIL released; the same doubles as the CLI's file and ``tptdg.dask.grid``.
    """
    over, box, shape = _lattice(over, box, shape)
    values = _tptdg.grid_values(_scenario(scenario), over, box, list(shape), str(quantity), 0, None, threads)
    return values.reshape(shape)


def read_grid(path):
    """A grid file read back: ``(values, metadata)``. ``values`` is a float64 array of the file's
    shape in C order, from ``.npy`` (any of ``<f8 >f8 <f4 >f4 |i1 |u1 <i2 <i4 <i8``, either
    order), ``.h5`` (dataset ``values`` or the only one) or ``.mat`` (v5 or v7.3, variable ``values``
    or the only numeric one, MATLAB's ``a(i, j)`` at ``[i - 1, j - 1]``); ``metadata`` is the dict
    ``tptdg-figure grid`` stores (lattice, quantity, scenario, shard) or None for another tool's
    file. A corrupt or truncated file raises ``tptdg.Error``."""
    import json

    values, metadata = _tptdg.read_grid(str(path))
    return values, (json.loads(metadata) if metadata is not None else None)


def compare(scenario, values, over="evader", box=None, shape=None, sign="pursuer-positive", threads=None):
    """Scores another tool's value array on a lattice against the exact winner, as
    ``tptdg-figure compare --format json`` does: a dict with its keys (``lattice``, ``sign``,
    ``wrong_share``, ``wrong_nodes``, ``first_wrong_nodes``, ``max_cells_from_barrier``,
    ``cells_from_barrier_histogram``, ``zero_level_error``, ``zero_level_note``).

    ``values`` is a NumPy array (or anything ``numpy.asarray`` turns into real numbers) of exactly
    ``shape``, on ``grid``'s lattice (nodes ``numpy.linspace(min, max, n)`` per axis, indexed
    ``[x, y]`` or ``[xP, yP, xE, yE]``); it is read as float64. ``sign="pursuer-positive"``: a value
    > 0 means the pursuer wins; ``"evader-positive"``: a value < 0 does. NaN names no winner and
    counts as wrong. Raises ``tptdg.Error`` for an array of another shape or of non-numeric dtype.
    """
    over, box, shape = _lattice(over, box, shape)
    a = _np.asarray(values)
    if a.dtype.kind not in "biuf":
        raise Error(f"values of dtype {a.dtype}: pass real numbers (float64, or a type convertible to it)")
    if a.shape != shape:
        raise Error(f"values of shape {a.shape} do not match the lattice's shape {shape}")
    flat = _np.ascontiguousarray(a, dtype=_np.float64).reshape(-1)
    return _tptdg.compare_values(_scenario(scenario), flat, over, box, list(shape), str(sign), threads)


def barrier_curve(target, pursuer, vp, ve, points=400):
    """The evader positions where B = 0 for the pursuer at ``pursuer``: an array ``(points, 2)``,
    nearly equally spaced along the curve (all loops in order for a non-convex target)."""
    return _tptdg.barrier_curve(target, pursuer, vp, ve, points)


def barrier_surface(target, pursuer, vp, ve, points=642):
    """The closed surface of evader positions where B = 0 for the pursuer at ``pursuer`` (a 3-D
    target; ``(x, y, z)``), as ``tptdg-figure barrier --format json`` gives it: ``(vertices,
    triangles)``, a float64 array ``(V, 3)`` and an int64 array ``(T, 3)`` of vertex indices, every
    triangle counter-clockwise seen from outside, every edge in exactly two triangles. About
    ``points`` vertices (a geodesic sphere's count: 642 by default, ``10 m^2 + 2``), at least 8. The
    GIL is released while the mesh is made."""
    return _tptdg.barrier_surface(target, pursuer, vp, ve, points)


def simulate(target, pursuer=None, evader=None, vp=None, ve=None, *, pursuer_strategy="optimal",
             evader_strategy="optimal", dt=1e-3, t_max=100.0, capture_radius=None, attack_solver="newton",
             max_group=2, reassign="events"):
    """Plays the game as ``tptdg-figure simulate`` does: ``simulate(scenario)`` or
    ``simulate(target, pursuer, evader, vp, ve, ...)``.

    Returns a dict: ``outcome`` (capture, attack or timeout), ``t_final``, ``t_switch`` (None if B
    never changes sign), ``final``, ``capture_radius``, ``dt``, ``strategies``, ``warnings``,
    ``trajectory`` (an ``(n, 6)`` array of rows ``[t, xP, yP, xE, yE, B]``), and ``u_pursuer``,
    ``u_evader`` (``(n, 2)``: the controls, fractions of top speed, held from each row to the next;
    zero on the last row).

    A team scenario plays as ``simulate --max-group max_group --reassign reassign`` (``events`` or
    ``never``) does, with the keys of its JSON: ``dt``, ``max_group``, ``reassign``, ``evaders``
    (name, outcome ``captured``/``attack``/``timeout``, ``t``, ``by``, ``final``), ``pursuers``
    (name, ``final``), ``t_final``, ``capture_radius``, ``warnings``, and ``trajectory``, an
    ``(n, 1 + 2 P + 2 E)`` array of rows ``[t, xP_0, yP_0, ..., xE_0, yE_0, ...]``.

    In 3-D (a 3-D target, positions ``(x, y, z)``) ``trajectory`` is ``(n, 8)``, rows ``[t, xP, yP,
    zP, xE, yE, zE, B]``, and ``u_pursuer``, ``u_evader`` are ``(n, 3)``; ``straight:X,Y,Z``; a
    capture radius is an error there (the capture-radius game is 2-D).
    """
    if isinstance(target, Scenario):
        if pursuer is not None or evader is not None or vp is not None or ve is not None:
            raise Error("simulate(scenario) takes no positions or speeds; they come from the scenario")
        if not target.is_team and (max_group != 2 or reassign != "events"):
            raise Error("max_group and reassign apply to a team scenario; this one has one pursuer and one evader")
        return _tptdg.simulate_scenario(target, int(max_group), reassign)
    if max_group != 2 or reassign != "events":
        raise Error("max_group and reassign apply to a team scenario: pass simulate(load_scenario(path), max_group=G)")
    return _tptdg.simulate(target, pursuer, evader, vp, ve, pursuer_strategy, evader_strategy, dt, t_max,
                           capture_radius, attack_solver)


def render(scenario, path, style=None, *, azimuth=None, elevation=None):
    """Draws the scenario's plane figure to ``path`` (.png, .svg, .pdf, .pgf or .tikz) as
    ``tptdg-figure render SCENARIO -o PATH`` does; ``style`` overrides its ``figure: style``.
    A 3-D scenario is drawn in space as ``render`` draws it (target and barrier surfaces, the
    Apollonius sphere, the simulated paths; camera ``azimuth`` and ``elevation`` in degrees,
    -60 and 25 unless given, as ``--azimuth``/``--elevation``): a raster, so .png, or .svg and .pdf
    with it embedded under vector labels (not .pgf or .tikz). ``azimuth``/``elevation`` on a 2-D
    scenario raise ``tptdg.Error``."""
    _tptdg.render(scenario, str(path), style, azimuth, elevation)


class Figure:
    """A scenario's figure, drawn on demand; shows itself in Jupyter (PNG and SVG). A 3-D
    scenario's is its view in space (``render``), from ``azimuth`` and ``elevation``."""

    def __init__(self, scenario, style=None, *, azimuth=None, elevation=None):
        self.scenario = scenario
        self.style = style
        self.azimuth = azimuth
        self.elevation = elevation

    def to_bytes(self, format="png"):
        """The figure as ``png``, ``svg`` or ``pdf`` bytes."""
        return _tptdg.render_bytes(self.scenario, format, self.style, self.azimuth, self.elevation)

    def _repr_png_(self):
        return self.to_bytes("png")

    def _repr_svg_(self):
        return self.to_bytes("svg").decode("utf-8")

    def save(self, path):
        """Writes the figure to ``path`` (format by extension), as ``render`` does."""
        render(self.scenario, path, self.style, azimuth=self.azimuth, elevation=self.elevation)


def figure(scenario, style=None, *, azimuth=None, elevation=None):
    """The scenario's figure as a ``Figure`` (``_repr_png_``, ``_repr_svg_``, ``to_bytes``): the plane
    view, or the view in space of a 3-D scenario (from ``azimuth`` and ``elevation``)."""
    return Figure(scenario, style, azimuth=azimuth, elevation=elevation)
