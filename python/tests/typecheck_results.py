"""Checked by mypy in python/ci.sh (never run; pytest does not collect it): what the stubs
declare about the results, as a user's code sees it. With scipy-stubs installed, an attribute
that the stubs do not declare is an error here."""

from typing import TYPE_CHECKING

import numpy as np
import numpy.typing as npt
import scipy.sparse
from typing_extensions import assert_type

import nearly_smooth as ns

if TYPE_CHECKING:
    # Only a type (at run time the matrices are plain csr_matrix objects).
    from nearly_smooth import OperatorMatrix

IntArray = npt.NDArray[np.int64]
FloatArray = npt.NDArray[np.float64]


def failed_rows(V: FloatArray, F: IntArray, faces: IntArray, bary: FloatArray) -> None:
    """Every result dict lists its NaN rows as ``failed``."""
    c = ns.curvature(V, F)
    assert_type(c, ns.Curvatures)
    assert_type(c.failed, IntArray)
    assert_type(c["K"], FloatArray)
    s = ns.Surface(V, F)
    assert_type(s.vertex_curvature().failed, IntArray)
    assert_type(s.curvature_at(faces, bary).failed, IntArray)
    field = s.field(V[:, 2])
    assert_type(field.evaluate(faces, bary), ns.FieldEvaluation)
    assert_type(field.evaluate(faces, bary).failed, IntArray)
    assert_type(field.at_vertices().failed, IntArray)


def undefined_rows(s: ns.Surface) -> None:
    """The vertex operators list their zero rows as ``undefined``; they are CSR matrices."""
    for m in (s.gradient_matrix(), s.laplacian_matrix()):
        assert_type(m, "OperatorMatrix")
        assert_type(m.undefined, IntArray)
        csr: scipy.sparse.csr_matrix[np.float64] = m
        assert_type(csr.shape, tuple[int, int])
    assert_type(s.fitting_matrix(), scipy.sparse.csr_matrix[np.float64])
