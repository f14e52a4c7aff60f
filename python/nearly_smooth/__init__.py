"""Nearly smooth differential operators on triangle meshes.

Curvature, scalar fields with their gradient, Hessian and Laplacian at any point of the
surface, exact polyhedral geodesic distances and sparse operator matrices, computed by the
Rust crates of nearly-smooth (the same code as the ``dg`` command).

>>> import nearly_smooth as ns
>>> V, F = ns.read_mesh("mesh.obj")          # doctest: +SKIP
>>> c = ns.curvature(V, F)                   # doctest: +SKIP
>>> c["K"], c["H"], c.failed                 # doctest: +SKIP
"""

from ._nearly_smooth import (
    DEFAULT_FIT,
    FIT_PRESETS,
    Field,
    Surface,
    __version__,
    curvature,
    geodesic,
    read_mesh,
)
from ._results import Curvatures, FieldEvaluation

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
