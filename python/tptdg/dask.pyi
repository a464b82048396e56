# Type stubs of tptdg.dask (see its docstrings).
from os import PathLike
from typing import Any, Optional, Sequence, Union

import numpy as np
import numpy.typing as npt

from . import Scenario

def grid(scenario: Union[Scenario, str, PathLike[str]], over: str = ..., box: Optional[Sequence[float]] = ...,
         shape: Optional[Sequence[int]] = ..., quantity: str = ..., client: Optional[Any] = ...,
         chunks: Optional[int] = ...) -> npt.NDArray[np.float64]: ...
