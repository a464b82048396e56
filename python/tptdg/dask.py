"""Value grids on a ``dask.distributed`` cluster: ``tptdg.dask.grid``.

The lattice is cut into chunks of consecutive nodes (flat C order); each chunk is one task that
computes its nodes with the same C++ code as ``tptdg.grid`` and ``tptdg-figure grid``, so the
assembled array is bit-identical to theirs. The workers need the ``tptdg`` package; the scenario
travels to them as its file's text, so they need no shared file system.
"""

import math
import os
import pathlib
import tempfile

import numpy as _np

from . import Error, _lattice, _scenario, _tptdg

__all__ = ["grid"]

# Chunks of fewer nodes cost more in scheduling than they compute.
_MIN_CHUNK = 1 << 16


def _chunk(scenario_text, suffix, over, box, shape, quantity, first, count):
    """One task: the values of nodes [first, first + count), a 1-D float64 array."""
    with tempfile.TemporaryDirectory(prefix="tptdg-dask-") as tmp:
        path = pathlib.Path(tmp) / ("scenario" + suffix)
        path.write_text(scenario_text, encoding="utf-8")
        scenario = _tptdg.load_scenario(str(path))
    return _tptdg.grid_values(scenario, over, box, list(shape), quantity, first, count, 1)


def grid(scenario, over="evader", box=None, shape=None, quantity="barrier", client=None, chunks=None):
    """``tptdg.grid`` computed on a Dask cluster: the same arguments, the same array, bit for bit.

    ``client``: a ``dask.distributed.Client`` (of any scheduler address); None starts a
    ``LocalCluster`` on this machine for the call and closes it after. ``chunks``: nodes per task
    (default: the nodes split into four tasks per worker, at least 65536 nodes each). Each task
    runs on one thread of its worker (Dask runs as many tasks at once as the workers have threads).
    """
    from dask.distributed import Client, LocalCluster

    over, box, shape = _lattice(over, box, shape)
    quantity = str(quantity)
    loaded = _scenario(scenario)
    # Checks the lattice, quantity and scenario here, before any task is sent (a 0-node request).
    _tptdg.grid_values(loaded, over, box, list(shape), quantity, 0, 0, 1)
    source = pathlib.Path(loaded.source)
    text = source.read_text(encoding="utf-8")
    nodes = math.prod(shape)
    own = client is None
    if own:
        cluster = LocalCluster(n_workers=min(2, os.cpu_count() or 1), threads_per_worker=1, processes=True,
                               dashboard_address=":0")
        client = Client(cluster)
    try:
        if chunks is None:
            workers = max(1, sum(client.nthreads().values()))
            chunks = max(_MIN_CHUNK, -(-nodes // (4 * workers)))
        chunks = int(chunks)
        if chunks < 1:
            raise Error(f"chunks={chunks}: pass a positive number of nodes per task, or None")
        starts = range(0, nodes, chunks)
        futures = [client.submit(_chunk, text, source.suffix, over, box, shape, quantity, first,
                                 min(chunks, nodes - first), pure=False) for first in starts]
        parts = client.gather(futures)
    finally:
        if own:
            client.close()
            cluster.close()
    return _np.concatenate(parts).reshape(shape)
