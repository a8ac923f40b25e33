"""Type stubs of the compiled module ``meshseg._meshseg`` (see ``meshseg`` for the docs)."""

from typing import Any, Dict, List, Optional, Sequence, Tuple

import numpy as np
import numpy.typing as npt

__version__: str

def read_mesh(path: str) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.int64]]: ...
def segment(
    vertices: npt.ArrayLike,
    faces: npt.ArrayLike,
    preset: str,
    without: List[str],
    threads: Optional[int],
    parts: Optional[int] = None,
) -> npt.NDArray[np.int32]: ...
def segment_file(
    path: str,
    preset: str,
    without: List[str],
    threads: Optional[int],
    parts: Optional[int] = None,
) -> npt.NDArray[np.int32]: ...
def features(
    vertices: npt.ArrayLike, faces: npt.ArrayLike, preset: str
) -> List[Dict[str, Any]]: ...
def geodesic_distance(
    vertices: npt.ArrayLike, faces: npt.ArrayLike, sources: npt.ArrayLike, method: str
) -> npt.NDArray[np.float64]: ...
def evaluate(
    vertices: npt.ArrayLike,
    faces: npt.ArrayLike,
    labels: npt.ArrayLike,
    references: Sequence[npt.ArrayLike],
    raw: bool,
) -> Dict[str, Any]: ...
def write_segments(
    path: str, vertices: npt.ArrayLike, faces: npt.ArrayLike, labels: npt.ArrayLike
) -> None: ...
def write_seg(path: str, labels: npt.ArrayLike) -> None: ...
def read_seg(path: str, num_faces: Optional[int] = None) -> npt.NDArray[np.int32]: ...
def extensions() -> List[str]: ...
def check_params(preset: str, without: List[str]) -> None: ...
def _segment_timed(
    vertices: npt.ArrayLike,
    faces: npt.ArrayLike,
    preset: str,
    without: List[str],
    threads: Optional[int],
) -> Tuple[npt.NDArray[np.int32], float]: ...
