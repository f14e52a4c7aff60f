"""The result types: dicts of numpy arrays that also say which rows have no value."""

from typing import Any, Dict

import numpy as np
import numpy.typing as npt

__all__ = ["Curvatures", "FieldEvaluation", "Rows"]


class Rows(Dict[str, "npt.NDArray[np.float64]"]):
    """A dict of numpy arrays with one row per place (an input vertex or a point), and
    ``failed``: the rows without a value (NaN in every array), an int64 array, increasing.

    It is a ``dict`` (``r["K"]``, ``r.keys()``, ``dict(r)`` as before) with one attribute
    more; ``dict(r)`` and ``r.copy()`` drop it.
    """

    failed: "npt.NDArray[np.int64]"

    def __init__(self, arrays: Any = (), failed: "npt.ArrayLike" = ()) -> None:
        super().__init__(arrays)
        self.failed = np.asarray(failed, dtype=np.int64)

    def __repr__(self) -> str:
        return f"{type(self).__name__}({dict.__repr__(self)}, failed={self.failed!r})"


class Curvatures(Rows):
    """Curvature quantities, one row per vertex or point (``nearly_smooth.curvature``,
    ``Surface.vertex_curvature``, ``Surface.curvature_at``).

    ``failed`` lists the NaN rows: at vertices, a vertex whose fit failed or that is on no
    face; at points, a point whose blended patch is degenerate.
    """


class FieldEvaluation(Rows):
    """A field's value and operators, one row per point or vertex (``Field.evaluate``,
    ``Field.at_vertices``).

    ``failed`` lists the NaN rows: a degenerate blended patch, a non-finite value in the
    stencil, a vertex on no face.
    """
