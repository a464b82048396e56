# tptdg-figure compare on value arrays written by NumPy, h5py and SciPy (as other tools export
# them): the exact barrier grid with a known set of nodes flipped; --sign; bad input; tptdg.compare.
import json

import h5py
import numpy as np
import pytest
import scipy.io

import tptdg
from conftest import SOURCE_DIR, run_cli

CIRCLE = str(SOURCE_DIR / "examples" / "circle.yaml")
BOX = "-3,-2.5,4,3.5"
SHAPE = (29, 23)
LATTICE = ["--box", BOX, "--shape", ",".join(map(str, SHAPE))]


@pytest.fixture(scope="module")
def exact(tmp_path_factory):
    """The exact barrier on the lattice, as `grid` writes it."""
    out = tmp_path_factory.mktemp("exact") / "b.npy"
    code, _, err = run_cli("grid", CIRCLE, *LATTICE, "-o", out)
    assert code == 0, err
    return np.load(out)


def flipped(b, nodes):
    """b with the winner at `nodes` (flat C-order indices) flipped, keeping |value| > 0."""
    v = b.copy().reshape(-1)
    v[nodes] = np.where(v[nodes] > 0, -v[nodes], 1.0 - v[nodes])
    return v.reshape(b.shape)


def save(path, values):
    """`values` in the file format of `path`, written the way users of other tools do."""
    if path.suffix == ".npy":
        np.save(path, values)
    elif path.suffix == ".h5":
        with h5py.File(path, "w") as f:
            f["data"] = values  # the only dataset at the root, under another name
    elif path.name.endswith(".z.mat"):
        scipy.io.savemat(path, {"data": values}, do_compression=True)  # as MATLAB's default v7 save
    else:
        scipy.io.savemat(path, {"data": values})  # MATLAB order: data(i, j) is values[i-1, j-1]


def compare_json(values_path, *args):
    code, out, err = run_cli("compare", CIRCLE, "--values", values_path, *LATTICE, "--format", "json", *args)
    assert code == 0, err
    return json.loads(out)


NODES = np.array([0, 3, 50, 51, 52, 300, 301, 402, 666 - 1])


@pytest.mark.parametrize("suffix", [".npy", ".h5", ".mat", ".z.mat"])
def test_flipped_nodes_are_exactly_reported_in_every_format(exact, tmp_path, suffix):
    path = tmp_path / ("v" + suffix)
    save(path, flipped(exact, NODES))
    j = compare_json(path)
    assert j["wrong_nodes"] == len(NODES)
    assert j["wrong_share"] == pytest.approx(len(NODES) / exact.size)
    listed = [n["index"] for n in j["first_wrong_nodes"]]
    assert listed == [list(np.unravel_index(k, SHAPE)) for k in NODES]
    x, y = np.linspace(-3, 4, SHAPE[0]), np.linspace(-2.5, 3.5, SHAPE[1])
    for n in j["first_wrong_nodes"]:
        assert n["state"] == [x[n["index"][0]], y[n["index"][1]]]
        assert n["barrier"] == exact[tuple(n["index"])]
    assert sum(b["count"] for b in j["cells_from_barrier_histogram"]) == len(NODES)
    assert max(n["cells_from_barrier"] for n in j["first_wrong_nodes"]) == j["max_cells_from_barrier"]


def test_sign_evader_positive_reads_the_negated_array(exact, tmp_path):
    save(tmp_path / "neg.npy", -flipped(exact, NODES))
    assert compare_json(tmp_path / "neg.npy", "--sign", "evader-positive")["wrong_nodes"] == len(NODES)
    assert compare_json(tmp_path / "neg.npy")["wrong_nodes"] == np.count_nonzero(exact) - len(NODES)


def test_zero_level_error_is_small_for_the_exact_grid_and_grows_with_a_shift(exact, tmp_path):
    save(tmp_path / "b.npy", exact)
    save(tmp_path / "s.npy", exact + 0.2)
    e = compare_json(tmp_path / "b.npy")["zero_level_error"]
    s = compare_json(tmp_path / "s.npy")["zero_level_error"]
    assert e["samples"] > 100
    assert e["max_cells"] < 0.2
    assert s["mean_cells"] > 5 * e["mean_cells"]
    assert s["mean_distance"] > 0.2 * 0.4 - e["max_distance"]  # |grad B| <= 1 / (1 - gamma), gamma = 0.6


def test_bad_input_is_one_line_exit_2_and_no_figure(exact, tmp_path):
    save(tmp_path / "v.npy", exact)
    (tmp_path / "cut.npy").write_bytes((tmp_path / "v.npy").read_bytes()[:300])
    (tmp_path / "junk.h5").write_bytes(b"not an HDF5 file at all" * 10)
    (tmp_path / "junk.mat").write_bytes(b"MATLAB 5.0 MAT-file" + b"\0" * 50)
    fig = tmp_path / "c.png"
    for values, lattice, message in [
        ("v.npy", ["--box", BOX, "--shape", "23,29"], "does not match the lattice's (23, 29)"),
        ("cut.npy", LATTICE, "cut.npy"),
        ("junk.h5", LATTICE, "junk.h5"),
        ("junk.mat", LATTICE, "junk.mat"),
        ("v.npy", ["--box", "4,-2.5,-3,3.5", "--shape", "29,23"], "XMIN < XMAX"),
        ("v.npy", ["--box", BOX, "--shape", "29"], "needs 2"),
    ]:
        code, out, err = run_cli("compare", CIRCLE, "--values", tmp_path / values, *lattice, "-o", fig)
        assert code == 2, (values, err)
        assert out == ""
        assert len(err.strip().splitlines()) == 1 and message in err, err
        assert not fig.exists()


def test_python_compare_equals_the_cli(exact, tmp_path):
    values = flipped(exact, NODES)
    save(tmp_path / "v.npy", values)
    cli = compare_json(tmp_path / "v.npy")
    py = tptdg.compare(CIRCLE, values, box=(-3, -2.5, 4, 3.5), shape=SHAPE)
    assert set(py) == set(cli) - {"tptdg", "command", "inputs", "values", "warnings"}
    for key in py:
        assert py[key] == cli[key], key
    # Integers and float32 are read as float64; the sign convention is a keyword.
    assert tptdg.compare(CIRCLE, np.sign(values).astype(np.int8), box=(-3, -2.5, 4, 3.5), shape=SHAPE)["wrong_nodes"] == len(NODES)
    assert tptdg.compare(CIRCLE, -values, box=(-3, -2.5, 4, 3.5), shape=SHAPE, sign="evader-positive")["wrong_nodes"] == len(NODES)


def test_python_compare_refuses_the_wrong_shape_or_dtype(exact):
    box = (-3, -2.5, 4, 3.5)
    with pytest.raises(tptdg.Error, match="do not match the lattice's shape"):
        tptdg.compare(CIRCLE, exact.T, box=box, shape=SHAPE)
    with pytest.raises(tptdg.Error, match="dtype"):
        tptdg.compare(CIRCLE, exact.astype(str), box=box, shape=SHAPE)
    with pytest.raises(tptdg.Error, match="unknown --sign"):
        tptdg.compare(CIRCLE, exact, box=box, shape=SHAPE, sign="negative")
