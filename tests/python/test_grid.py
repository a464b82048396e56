# tptdg-figure grid and its files read back by NumPy, h5py and SciPy; shards and --merge;
# tptdg.grid and tptdg.dask.grid.
import json
import pathlib

import h5py
import numpy as np
import pytest
import scipy.io

import tptdg
import tptdg.dask
from conftest import SOURCE_DIR, run_cli

ELLIPSE = str(SOURCE_DIR / "examples" / "ellipse.yaml")
CIRCLE = str(SOURCE_DIR / "examples" / "circle.yaml")
BOX = (-4.0, -3.0, 5.0, 3.5)
SHAPE = (13, 11)


def write_grid(tmp_path, name, *args):
    out = tmp_path / name
    code, stdout, err = run_cli("grid", *args, "-o", out)
    assert code == 0, err
    assert f"wrote: {out}" in stdout
    return out


def read_back(path):
    """(values, axes, metadata) of a grid file, read with NumPy, h5py or SciPy alone."""
    if path.suffix == ".npy":
        meta = json.loads(pathlib.Path(str(path) + ".json").read_text())
        axes = [np.linspace(meta["box"][a % 2], meta["box"][a % 2 + 2], n) for a, n in enumerate(meta["shape"])]
        return np.load(path), axes, meta
    if path.suffix == ".h5":
        with h5py.File(path, "r") as f:
            meta = json.loads(f.attrs["metadata"])
            assert f.attrs["quantity"].decode() == meta["quantity"]
            assert list(f.attrs["box"]) == meta["box"]
            return f["values"][...], [f[name][...] for name in meta["axes"]], meta
    if path.suffix == ".mat":
        m = scipy.io.loadmat(path)
        meta = json.loads(str(m["metadata"][0]))
        return m["values"], [m[name].ravel() for name in meta["axes"]], meta
    raise AssertionError(path)


def signed_value(solution):
    return solution["value"] if solution["game"] == "capture" else -solution["value"]


@pytest.mark.parametrize("suffix", [".npy", ".h5", ".mat", ".csv"])
@pytest.mark.parametrize("quantity", ["barrier", "value", "winner"])
def test_grid_files_equal_one_by_one_solves_on_sampled_nodes(tmp_path, suffix, quantity):
    box = ",".join(map(str, BOX))
    shape = ",".join(map(str, SHAPE))
    path = write_grid(tmp_path, "g" + suffix, ELLIPSE, "--box", box, "--shape", shape, "--quantity", quantity)
    if suffix == ".csv":
        rows = np.loadtxt(path, delimiter=",", skiprows=1)
        assert path.read_text().splitlines()[0] == f"x,y,{quantity}"
        assert rows.shape == (SHAPE[0] * SHAPE[1], 3)
        values = rows[:, 2].reshape(SHAPE)
        axes = [np.unique(rows[:, 0]), np.unique(rows[:, 1])]
    else:
        values, axes, meta = read_back(path)
        assert meta["quantity"] == quantity and meta["over"] == "evader" and meta["shape"] == list(SHAPE)
        assert meta["scenario"]["target"]["ellipse"]["semi_axes"] == [2, 0.8]
    assert values.shape == SHAPE and values.dtype == np.float64
    for a, n in enumerate(SHAPE):
        assert np.array_equal(axes[a], np.linspace(BOX[a], BOX[a + 2], n))  # the nodes, bit for bit
    scenario = tptdg.load_scenario(ELLIPSE)
    rng = np.random.default_rng(7)
    for i, j in zip(rng.integers(0, SHAPE[0], 25), rng.integers(0, SHAPE[1], 25)):
        evader = (float(axes[0][i]), float(axes[1][j]))
        if scenario.target.h(*evader) <= 0:
            if quantity == "value":
                assert np.isnan(values[i, j])
            continue
        s = tptdg.solve(scenario.target, scenario.pursuer, evader, scenario.vp, scenario.ve)
        if quantity == "barrier":
            assert values[i, j] == s["barrier"]
        elif quantity == "winner":
            assert values[i, j] == (1.0 if s["winner"] == "pursuer" else -1.0)
        else:
            assert values[i, j] == pytest.approx(signed_value(s), rel=1e-7, abs=1e-9)
    # The evader's plane is indexed [x, y]: the same as tptdg.grid and the vectorised barrier.
    assert np.array_equal(values, tptdg.grid(ELLIPSE, box=BOX, shape=SHAPE, quantity=quantity), equal_nan=True)


def test_the_state_grid_is_indexed_xp_yp_xe_ye():
    shape = (3, 4, 5, 6)
    g = tptdg.grid(CIRCLE, over="state", box=BOX, shape=shape)
    axes = [np.linspace(BOX[a % 2], BOX[a % 2 + 2], n) for a, n in enumerate(shape)]
    xp, yp, xe, ye = np.meshgrid(*axes, indexing="ij")
    scenario = tptdg.load_scenario(CIRCLE)
    b = tptdg.barrier(scenario.target, np.stack([xp.ravel(), yp.ravel()], 1), np.stack([xe.ravel(), ye.ravel()], 1),
                      scenario.vp, scenario.ve)
    assert np.array_equal(g, b.reshape(shape))


@pytest.mark.parametrize("suffix", [".npy", ".h5", ".mat", ".csv"])
def test_shards_merged_are_the_whole_file_byte_for_byte(tmp_path, suffix):
    args = [CIRCLE, "--over", "state", "--box", "-3,-3,3,3", "--shape", "7,6,5,9", "--quantity", "value"]
    whole = write_grid(tmp_path, "whole" + suffix, *args)
    shards = [write_grid(tmp_path, f"s{k}.h5" if suffix == ".csv" else f"s{k}{suffix}", *args, "--shard", f"{k}/3")
              for k in (1, 2, 3)]
    if suffix != ".csv":
        values, _, meta = read_back(shards[1])
        assert meta["shard"]["k"] == 2 and meta["shard"]["n"] == 3 and values.ravel().size == meta["shard"]["end"] - meta["shard"]["first"]
    merged = tmp_path / ("merged" + suffix)
    code, _, err = run_cli("grid", "--merge", shards[2], shards[0], shards[1], "-o", merged)
    assert code == 0, err
    assert merged.read_bytes() == whole.read_bytes()
    if suffix == ".npy":
        assert pathlib.Path(str(merged) + ".json").read_bytes() == pathlib.Path(str(whole) + ".json").read_bytes()


@pytest.fixture(scope="module")
def client():
    from dask.distributed import Client, LocalCluster

    # Two worker processes, one thread each: the tasks and the scenario travel pickled, as on a cluster.
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0") as cluster:
        with Client(cluster) as c:
            yield c


@pytest.mark.parametrize("quantity", ["value", "winner"])
def test_dask_grid_equals_the_single_process_grid(client, quantity):
    shape = (6, 5, 7, 8)
    one = tptdg.grid(ELLIPSE, over="state", box=BOX, shape=shape, quantity=quantity)
    many = tptdg.dask.grid(ELLIPSE, over="state", box=BOX, shape=shape, quantity=quantity, client=client, chunks=97)
    assert many.shape == shape and many.dtype == np.float64
    assert one.tobytes() == many.tobytes()  # bit-identical, NaNs included
    if quantity == "value":
        assert np.isnan(one).any() and (one > 0).any() and (one < 0).any()


def test_dask_grid_starts_its_own_local_cluster():
    g = tptdg.dask.grid(CIRCLE, box=BOX, shape=(20, 30))
    assert g.tobytes() == tptdg.grid(CIRCLE, box=BOX, shape=(20, 30)).tobytes()


@pytest.mark.parametrize("args, message", [
    (["--box", "-1,-1,1,1", "--shape", "100000,1.5"], "whole number"),
    (["--over", "state", "--box", "-1,-1,1,1", "--shape", "2000000,2000000,2000000,2000000"], "overflows"),
    (["--box", "-1,-1,1,1", "--shape", "5,5,5,5"], "--over evader needs 2"),
    (["--over", "state", "--box", "-1,-1,1,1", "--shape", "5,5"], "--over state needs 4"),
    (["--box", "1,-1,1,1", "--shape", "5,5"], "XMIN < XMAX"),
    (["--box", "-1,2,1,1", "--shape", "5,5"], "YMIN < YMAX"),
    (["--box", "-1,-1,1,1", "--shape", "5,5", "--quantity", "cost"], "unknown --quantity"),
    (["--box", "-1,-1,1,1", "--shape", "5,5", "--shard", "4/3"], "--shard"),
    (["--box", "-1,-1,1,1", "--shape", "20000,20000"], "do not fit in a .mat"),
])
def test_bad_grid_input_is_one_line_exit_2_and_nothing_written(tmp_path, args, message):
    out = tmp_path / "g.mat"
    code, stdout, err = run_cli("grid", CIRCLE, *args, "-o", out)
    assert code == 2 and stdout == "" and len(err.strip().splitlines()) == 1 and message in err, err
    assert list(tmp_path.iterdir()) == []


def test_bad_shards_on_merge_are_refused_and_nothing_written(tmp_path):
    args = [CIRCLE, "--box", "-3,-3,3,3", "--shape", "9,8"]
    s1, s2 = (write_grid(tmp_path, f"s{k}.h5", *args, "--shard", f"{k}/2") for k in (1, 2))
    other = write_grid(tmp_path, "o2.h5", *args, "--quantity", "winner", "--shard", "2/2")
    whole = write_grid(tmp_path, "whole.npy", *args)
    truncated = tmp_path / "t.h5"
    truncated.write_bytes(s2.read_bytes()[:-100])
    corrupt = tmp_path / "c.npy"
    corrupt.write_bytes(b"\x93NUMPY\x01\x00" + b"garbage" * 20)
    before = sorted(tmp_path.iterdir())
    for shards, message in [([s1], "shards missing: 2/2"), ([s1, s1, s2], "given twice"), ([s1, other], "another grid"),
                            ([s1, whole], "is not a shard"), ([s1, truncated], "t.h5"), ([s1, corrupt], "c.npy"),
                            ([s1, tmp_path / "none.h5"], "no such file"), ([s1, tmp_path / "s.csv"], "unknown grid format")]:
        code, stdout, err = run_cli("grid", "--merge", *shards, "-o", tmp_path / "m.h5")
        assert code == 2 and stdout == "" and len(err.strip().splitlines()) == 1 and message in err, (message, err)
    assert sorted(tmp_path.iterdir()) == before


def test_python_grid_errors_are_tptdg_errors():
    with pytest.raises(tptdg.Error, match="XMIN < XMAX"):
        tptdg.grid(CIRCLE, box=(1, 0, 1, 1), shape=(3, 3))
    with pytest.raises(tptdg.Error, match="needs 4"):
        tptdg.grid(CIRCLE, over="state", box=BOX, shape=(3, 3))
    with pytest.raises(tptdg.Error, match="whole number"):
        tptdg.grid(CIRCLE, box=BOX, shape=(3.5, 3))
    with pytest.raises(tptdg.Error, match="unknown --over"):
        tptdg.dask.grid(CIRCLE, over="both", box=BOX, shape=(3, 3))


def test_read_grid_reads_ours_and_other_tools_files(tmp_path):
    path = write_grid(tmp_path, "g.mat", CIRCLE, "--box", "-3,-3,3,3", "--shape", "6,4", "--quantity", "value")
    values, meta = tptdg.read_grid(path)
    assert meta["shape"] == [6, 4] and meta["quantity"] == "value"
    assert np.array_equal(values, tptdg.grid(CIRCLE, box=(-3, -3, 3, 3), shape=(6, 4), quantity="value"), equal_nan=True)
    a = np.arange(24, dtype=np.float32).reshape(2, 3, 4)
    np.save(tmp_path / "f.npy", np.asfortranarray(a))
    scipy.io.savemat(tmp_path / "m.mat", {"V": a.astype(np.int16)})
    with h5py.File(tmp_path / "o.h5", "w") as f:
        f["data"] = a.astype(">f8")
    for name in ("f.npy", "m.mat", "o.h5"):
        values, meta = tptdg.read_grid(tmp_path / name)
        assert meta is None and values.dtype == np.float64 and np.array_equal(values, a), name
    (tmp_path / "bad.h5").write_bytes(b"\x89HDF\r\n\x1a\n" + bytes(100))
    with pytest.raises(tptdg.Error, match="bad.h5"):
        tptdg.read_grid(tmp_path / "bad.h5")
