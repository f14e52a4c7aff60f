"""Type stubs of nearly_smooth (the compiled module nearly_smooth._nearly_smooth)."""

import os
from typing import Any, Dict, List, Optional, Tuple, final, type_check_only

import numpy as np
import numpy.typing as npt
import scipy.sparse

from ._results import Curvatures as Curvatures
from ._results import FieldEvaluation as FieldEvaluation

__all__ = [
    "Curvatures",
    "DEFAULT_FIT",
    "FIT_PRESETS",
    "Field",
    "FieldEvaluation",
    "Surface",
    "__version__",
    "curvature",
    "geodesic",
    "read_mesh",
]

__version__: str
#: The fit presets, as the ``dg`` command names them.
FIT_PRESETS: Tuple[str, ...]
#: The preset used when ``fit`` is not given (the default of ``dg``: ``"jet4"``).
DEFAULT_FIT: Optional[str]

_FloatArray = npt.NDArray[np.float64]
_IntArray = npt.NDArray[np.int64]

@type_check_only
class OperatorMatrix(scipy.sparse.csr_matrix[np.float64]):
    """The type of ``Surface.gradient_matrix`` and ``Surface.laplacian_matrix``: at run time a
    plain ``scipy.sparse.csr_matrix`` with one attribute more (only a type here; import it
    under ``typing.TYPE_CHECKING``)."""

    #: The vertices whose rows are zero because the operator is undefined there (a vertex
    #: whose fit failed or that is on no face), int64, increasing. A matrix derived from
    #: this one (``L.tocsc()``, ``2 * L``) does not have it.
    undefined: _IntArray

def read_mesh(path: "str | os.PathLike[str]") -> Tuple[_FloatArray, _IntArray]:
    """The file's vertices float64 (n, 3) and triangulated faces int64 (m, 3)."""

def curvature(
    V: npt.ArrayLike, F: npt.ArrayLike, *, fit: Optional[str] = None
) -> Curvatures:
    """Curvature at every vertex: "K", "H", "k1", "k2" (n,); "normal", "d1", "d2" (n, 3);
    ``failed``: the NaN rows."""

def geodesic(
    V: npt.ArrayLike,
    F: npt.ArrayLike,
    sources: Optional[npt.ArrayLike] = None,
    source_points: Optional[npt.ArrayLike] = None,
) -> _FloatArray:
    """Exact geodesic distance (n,) from vertices and points (face, a, b); inf if unreachable."""

@final
class Field:
    """A scalar field fitted on a Surface."""

    @property
    def values(self) -> _FloatArray:
        """The vertex values (n,)."""
    @property
    def disagreeing_vertices(self) -> _IntArray:
        """Input vertices welded to others with another value (the field takes the mean)."""
    def evaluate(self, faces: npt.ArrayLike, bary: npt.ArrayLike) -> FieldEvaluation:
        """"f", "gradient" (k, 3), "hessian" (k, 3, 3), "hess_min", "hess_max", "laplacian";
        ``failed``: the NaN rows."""
    def at_vertices(self) -> FieldEvaluation:
        """The same keys at every vertex."""

@final
class Surface:
    """A triangle mesh, repaired at construction and fitted once, on first use."""

    def __new__(
        cls,
        V: npt.ArrayLike,
        F: npt.ArrayLike,
        *,
        fit: Optional[str] = None,
        method: str = "smooth",
    ) -> "Surface": ...
    @property
    def n_vertices(self) -> int: ...
    @property
    def n_faces(self) -> int: ...
    @property
    def repair_report(self) -> List[str]: ...
    @property
    def mesh(self) -> Tuple[_FloatArray, _IntArray]: ...
    def repair_maps(self) -> Dict[str, npt.NDArray[Any]]: ...
    @property
    def fit(self) -> Optional[str]: ...
    @property
    def is_fitted(self) -> bool:
        """Whether the vertex fits have been computed (on first use)."""
    def vertex_curvature(self) -> Curvatures:
        """As nearly_smooth.curvature."""
    def curvature_at(self, faces: npt.ArrayLike, bary: npt.ArrayLike) -> Curvatures:
        """The keys of curvature plus "position" (k, 3), at points."""
    def field(self, values: npt.ArrayLike) -> Field:
        """The field of these vertex values (n,)."""
    def geodesic(
        self,
        sources: Optional[npt.ArrayLike] = None,
        source_points: Optional[npt.ArrayLike] = None,
    ) -> _FloatArray:
        """Exact geodesic distance (n,)."""
    def geodesic_field(
        self,
        sources: Optional[npt.ArrayLike] = None,
        source_points: Optional[npt.ArrayLike] = None,
    ) -> Field:
        """The geodesic distance as a Field."""
    def fitting_matrix(self) -> scipy.sparse.csr_matrix[np.float64]:
        """(c·n, n): vertex values to the c coefficients per vertex."""
    def gradient_matrix(self) -> OperatorMatrix:
        """(3n, n): world-space gradient at the vertices. The returned matrix has the attribute
        ``undefined`` (int64): the vertices whose rows are zero (the gradient is undefined)."""
    def laplacian_matrix(self) -> OperatorMatrix:
        """(n, n): Laplace–Beltrami at the vertices; attribute ``undefined`` as gradient_matrix."""
