//! The Python module `nearly_smooth` (compiled part `nearly_smooth._nearly_smooth`).
//!
//! Every function goes through the facade's one-call [`nearly_smooth::Surface`]: the arrays
//! are read without copies where their layout allows it, the GIL is released while the
//! surface is built or asked, and every error of the crates becomes a `ValueError` (an
//! `OSError` for a file that cannot be read) with the crates' one-line message.

use std::borrow::Cow;
use std::error::Error;

use nearly_smooth::fit::SparseOperator;
use nearly_smooth::fit::sprs::CsMat;
use nearly_smooth::mesh::io::{Format, IoError, parse_mesh_bytes};
use nearly_smooth::{
    Curvatures, FacePoint, Field, FieldEvaluation, FitPreset, Method, Source, Surface,
    SurfaceError, SurfaceOptions,
};
use numpy::ndarray::{Array2, Array3};
use numpy::{
    Element, IntoPyArray, PyArray1, PyArray2, PyArrayDescrMethods, PyArrayMethods,
    PyReadonlyArray1, PyReadonlyArray2, PyUntypedArray, PyUntypedArrayMethods,
};
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::sync::GILOnceCell;
use pyo3::types::{PyDict, PyTuple, PyType};

// ---------------------------------------------------------------------------------------------
// Errors.

/// The error and its causes on one line (`a: b: c`), without repeating a cause that the
/// message already ends with.
fn one_line(e: &dyn Error) -> String {
    let mut line = e.to_string();
    let mut source = e.source();
    while let Some(cause) = source {
        let text = cause.to_string();
        if !line.ends_with(&text) {
            line.push_str(": ");
            line.push_str(&text);
        }
        source = cause.source();
    }
    line
}

fn value_error(e: impl Error) -> PyErr {
    PyValueError::new_err(one_line(&e))
}

fn surface_error(e: SurfaceError) -> PyErr {
    value_error(e)
}

// ---------------------------------------------------------------------------------------------
// Inputs.

/// `numpy.asarray(obj, dtype)` (no copy when `obj` already is such an array), mapped to a
/// `ValueError` naming the input when numpy cannot convert it.
fn asarray<'py>(
    py: Python<'py>,
    obj: &Bound<'py, PyAny>,
    dtype: Option<&str>,
    what: &str,
) -> PyResult<Bound<'py, PyUntypedArray>> {
    let numpy = py.import("numpy")?;
    let array = match dtype {
        Some(dtype) => numpy.call_method1("asarray", (obj, dtype)),
        None => numpy.call_method1("asarray", (obj,)),
    }
    .map_err(|e| PyValueError::new_err(format!("{what}: cannot be read as an array ({e})")))?;
    let array = array.downcast_into::<PyUntypedArray>()?;
    // Byte-swapped data are brought to the native order (the only copy made here).
    if !array.dtype().is_native_byteorder().unwrap_or(true) {
        let native = array.dtype().call_method1("newbyteorder", ("=",))?;
        let array = numpy.call_method1("asarray", (array, native))?;
        return Ok(array.into_any().downcast_into::<PyUntypedArray>()?);
    }
    Ok(array)
}

fn shape_text(shape: &[usize]) -> String {
    match shape {
        [n] => format!("({n},)"),
        _ => format!(
            "({})",
            shape
                .iter()
                .map(usize::to_string)
                .collect::<Vec<_>>()
                .join(", ")
        ),
    }
}

/// Checks that `array` has the shape `(n, 3)` (`columns = Some(3)`) or `(n,)` (`None`).
fn check_shape(
    array: &Bound<'_, PyUntypedArray>,
    columns: Option<usize>,
    what: &str,
) -> PyResult<()> {
    let shape = array.shape();
    let ok = match columns {
        Some(c) => shape.len() == 2 && shape[1] == c,
        None => shape.len() == 1,
    };
    if ok {
        return Ok(());
    }
    // The names of the contract: V (n, 3), F (m, 3), values (n,), points (k,) and (k, 3).
    let rows = match (what, columns) {
        ("vertices" | "values", _) => "n",
        ("faces", Some(_)) => "m",
        _ => "k",
    };
    let expected = match columns {
        Some(c) => format!("({rows}, {c})"),
        None => format!("({rows},)"),
    };
    Err(PyValueError::new_err(format!(
        "{what} must have shape {expected}, got {}",
        shape_text(shape)
    )))
}

/// The rows of a `(n, 3)` array: borrowed when it is C-contiguous, gathered otherwise.
fn rows3<'a, T: Element + Copy>(array: &'a PyReadonlyArray2<'_, T>) -> Cow<'a, [[T; 3]]> {
    // `as_slice` also accepts Fortran order (memory order, not rows): only C order is borrowed.
    match array.as_slice() {
        Ok(flat) if array.is_c_contiguous() => Cow::Borrowed(flat.as_chunks::<3>().0),
        _ => Cow::Owned(
            array
                .as_array()
                .rows()
                .into_iter()
                .map(|r| [r[0], r[1], r[2]])
                .collect(),
        ),
    }
}

/// The values of a `(n,)` array: borrowed when contiguous, gathered otherwise.
fn values1<'a, T: Element + Copy>(array: &'a PyReadonlyArray1<'_, T>) -> Cow<'a, [T]> {
    match array.as_slice() {
        Ok(flat) if array.is_c_contiguous() => Cow::Borrowed(flat),
        _ => Cow::Owned(array.as_array().iter().copied().collect()),
    }
}

/// An array-like as a float64 `(n, 3)` array.
fn float_rows<'py>(
    py: Python<'py>,
    obj: &Bound<'py, PyAny>,
    what: &str,
) -> PyResult<PyReadonlyArray2<'py, f64>> {
    let array = asarray(py, obj, Some("float64"), what)?;
    check_shape(&array, Some(3), what)?;
    Ok(array
        .into_any()
        .downcast_into::<PyArray2<f64>>()?
        .readonly())
}

/// An array-like as a float64 `(n,)` array.
fn float_values<'py>(
    py: Python<'py>,
    obj: &Bound<'py, PyAny>,
    what: &str,
) -> PyResult<PyReadonlyArray1<'py, f64>> {
    let array = asarray(py, obj, Some("float64"), what)?;
    check_shape(&array, None, what)?;
    Ok(array
        .into_any()
        .downcast_into::<PyArray1<f64>>()?
        .readonly())
}

/// An array-like of integers in the native byte order (any integer dtype), its shape checked.
fn int_array<'py>(
    py: Python<'py>,
    obj: &Bound<'py, PyAny>,
    columns: Option<usize>,
    what: &str,
) -> PyResult<Bound<'py, PyUntypedArray>> {
    let array = asarray(py, obj, None, what)?;
    check_shape(&array, columns, what)?;
    let kind = array.dtype().kind();
    // An empty list reads as float64: it is accepted as an empty index array.
    let empty_float = array.len() == 0 && kind == b'f';
    if !(kind == b'i' || kind == b'u' || empty_float) {
        return Err(PyValueError::new_err(format!(
            "{what} must be integers, got dtype {}",
            array.dtype()
        )));
    }
    if empty_float {
        return asarray(py, array.as_any(), Some("int64"), what);
    }
    Ok(array)
}

/// Face indices `(k,)` of any integer dtype as `usize`, negative ones rejected.
fn face_indices(py: Python<'_>, obj: &Bound<'_, PyAny>, what: &str) -> PyResult<Vec<usize>> {
    let array = int_array(py, obj, None, what)?;
    if array.dtype().kind() == b'u' {
        let array = asarray(py, array.as_any(), Some("uint64"), what)?
            .into_any()
            .downcast_into::<PyArray1<u64>>()?
            .readonly();
        return values1(&array)
            .iter()
            .map(|&f| {
                usize::try_from(f)
                    .map_err(|_| PyValueError::new_err(format!("{what}: face {f} is out of range")))
            })
            .collect();
    }
    let array = asarray(py, array.as_any(), Some("int64"), what)?
        .into_any()
        .downcast_into::<PyArray1<i64>>()?
        .readonly();
    values1(&array)
        .iter()
        .map(|&f| {
            usize::try_from(f)
                .map_err(|_| PyValueError::new_err(format!("{what}: face index {f} is negative")))
        })
        .collect()
}

/// Points given as face indices `(k,)` and barycentric weights `(k, 3)`.
fn face_points(
    py: Python<'_>,
    faces: &Bound<'_, PyAny>,
    bary: &Bound<'_, PyAny>,
) -> PyResult<Vec<FacePoint<f64>>> {
    let faces = face_indices(py, faces, "faces")?;
    let bary = float_rows(py, bary, "bary")?;
    let bary = rows3(&bary);
    if faces.len() != bary.len() {
        return Err(PyValueError::new_err(format!(
            "faces has {} entries, bary has {} rows",
            faces.len(),
            bary.len()
        )));
    }
    Ok(faces
        .into_iter()
        .zip(bary.iter())
        .map(|(f, &b)| FacePoint::new(f, b))
        .collect())
}

/// Geodesic sources: vertex indices and points `(face, a, b)` with weights `(1 - a - b, a, b)`
/// (the `dg geodesic --source-point F:A:B` convention).
fn sources(
    py: Python<'_>,
    vertices: Option<&Bound<'_, PyAny>>,
    points: Option<&Bound<'_, PyAny>>,
) -> PyResult<Vec<Source<f64>>> {
    let mut out = Vec::new();
    if let Some(vertices) = vertices {
        out.extend(
            face_indices(py, vertices, "sources")?
                .into_iter()
                .map(Source::Vertex),
        );
    }
    if let Some(points) = points {
        let points = float_rows(py, points, "source_points")?;
        for (i, &[f, a, b]) in rows3(&points).iter().enumerate() {
            if !(f >= 0.0 && f.fract() == 0.0 && f < u32::MAX as f64) {
                return Err(PyValueError::new_err(format!(
                    "source_points row {i}: the face {f} is not a face index"
                )));
            }
            out.push(Source::Point(FacePoint::new(
                f as usize,
                [1.0 - a - b, a, b],
            )));
        }
    }
    Ok(out)
}

/// The surface options of `fit` (a preset name, `None` for the default of `dg`) and `method`.
fn options(fit: Option<&str>, method: &str) -> PyResult<SurfaceOptions> {
    let mut options = SurfaceOptions::default();
    if let Some(fit) = fit {
        let preset = fit.parse::<FitPreset>().map_err(|e| {
            PyValueError::new_err(format!("{} (presets: {})", one_line(&e), preset_names()))
        })?;
        options = options.with_preset(preset);
    }
    let method = match method {
        "smooth" => Method::Smooth,
        "linear" => Method::Linear,
        other => {
            return Err(PyValueError::new_err(format!(
                "unknown method {other:?} (methods: smooth, linear)"
            )));
        }
    };
    Ok(options.with_method(method))
}

fn preset_names() -> String {
    FitPreset::ALL
        .iter()
        .map(FitPreset::name)
        .collect::<Vec<_>>()
        .join(", ")
}

/// Builds (repairs) the surface of `vertices`, `faces` with the GIL released; it is fitted on
/// first use.
fn build_surface(
    py: Python<'_>,
    vertices: &Bound<'_, PyAny>,
    faces: &Bound<'_, PyAny>,
    options: &SurfaceOptions,
) -> PyResult<Surface<f64>> {
    let vertices = float_rows(py, vertices, "vertices")?;
    let positions = rows3(&vertices);
    let positions: &[[f64; 3]] = &positions;
    let faces = int_array(py, faces, Some(3), "faces")?;
    macro_rules! by_dtype {
        ($($t:ty),*) => {$(
            if let Ok(array) = faces.downcast::<PyArray2<$t>>() {
                let array = array.readonly();
                let rows = rows3(&array);
                let rows: &[[$t; 3]] = &rows;
                return py
                    .allow_threads(|| Surface::from_arrays(positions, rows, options))
                    .map_err(surface_error);
            }
        )*};
    }
    by_dtype!(i64, i32, u64, u32, i16, u16, i8, u8);
    Err(PyValueError::new_err(format!(
        "faces: unsupported integer dtype {}",
        faces.dtype()
    )))
}

// ---------------------------------------------------------------------------------------------
// Outputs.

fn rows_array<'py>(py: Python<'py>, rows: Vec<[f64; 3]>) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let n = rows.len();
    Array2::from_shape_vec((n, 3), rows.into_flattened())
        .map(|a| a.into_pyarray(py))
        .map_err(|e| PyRuntimeError::new_err(e.to_string()))
}

/// An instance of a result class of `nearly_smooth._results` (a dict with `failed`).
fn rows_result<'py>(
    py: Python<'py>,
    class: &'static GILOnceCell<Py<PyType>>,
    name: &str,
    arrays: Bound<'py, PyDict>,
    failed: Vec<usize>,
) -> PyResult<Bound<'py, PyAny>> {
    let failed = indices_array(py, failed)?;
    class
        .import(py, "nearly_smooth._results", name)?
        .call1((arrays, failed))
}

/// Indices as an int64 array.
fn indices_array(py: Python<'_>, indices: Vec<usize>) -> PyResult<Bound<'_, PyArray1<i64>>> {
    let indices = indices
        .into_iter()
        .map(|i| i64::try_from(i).map_err(|e| PyRuntimeError::new_err(e.to_string())))
        .collect::<PyResult<Vec<i64>>>()?;
    Ok(indices.into_pyarray(py))
}

/// A `Curvatures` (the dict of arrays and the failed rows).
fn curvature_dict<'py>(
    py: Python<'py>,
    c: Curvatures<f64>,
    with_position: bool,
) -> PyResult<Bound<'py, PyAny>> {
    static CLASS: GILOnceCell<Py<PyType>> = GILOnceCell::new();
    let d = PyDict::new(py);
    if with_position {
        d.set_item("position", rows_array(py, c.position)?)?;
    }
    d.set_item("K", c.gaussian.into_pyarray(py))?;
    d.set_item("H", c.mean.into_pyarray(py))?;
    d.set_item("k1", c.k1.into_pyarray(py))?;
    d.set_item("k2", c.k2.into_pyarray(py))?;
    d.set_item("normal", rows_array(py, c.normal)?)?;
    d.set_item("d1", rows_array(py, c.d1)?)?;
    d.set_item("d2", rows_array(py, c.d2)?)?;
    rows_result(py, &CLASS, "Curvatures", d, c.failed)
}

/// A `FieldEvaluation` (the dict of arrays and the failed rows).
fn field_dict<'py>(py: Python<'py>, e: FieldEvaluation<f64>) -> PyResult<Bound<'py, PyAny>> {
    static CLASS: GILOnceCell<Py<PyType>> = GILOnceCell::new();
    let d = PyDict::new(py);
    let k = e.hessian.len();
    let hessian = Array3::from_shape_vec((k, 3, 3), e.hessian.into_flattened().into_flattened())
        .map_err(|e| PyRuntimeError::new_err(e.to_string()))?;
    d.set_item("f", e.value.into_pyarray(py))?;
    d.set_item("gradient", rows_array(py, e.gradient)?)?;
    d.set_item("hessian", hessian.into_pyarray(py))?;
    d.set_item("hess_min", e.hess_min.into_pyarray(py))?;
    d.set_item("hess_max", e.hess_max.into_pyarray(py))?;
    d.set_item("laplacian", e.laplacian.into_pyarray(py))?;
    rows_result(py, &CLASS, "FieldEvaluation", d, e.failed)
}

/// A vertex operator as `csr_matrix` with the attribute `undefined`: the vertices whose rows
/// are zero because the operator is undefined there (int64, increasing).
fn operator_matrix<'py>(py: Python<'py>, op: SparseOperator<f64>) -> PyResult<Bound<'py, PyAny>> {
    let undefined = op.undefined.iter().map(|v| v.index()).collect();
    let matrix = csr_matrix(py, op.matrix)?;
    matrix.setattr("undefined", indices_array(py, undefined)?)?;
    Ok(matrix)
}

/// A sprs matrix as `scipy.sparse.csr_matrix`.
fn csr_matrix<'py>(py: Python<'py>, matrix: CsMat<f64>) -> PyResult<Bound<'py, PyAny>> {
    let matrix = if matrix.is_csr() {
        matrix
    } else {
        matrix.to_csr()
    };
    let shape = (matrix.rows(), matrix.cols());
    let (indptr, indices, data) = matrix.into_raw_storage();
    let to_i64 = |v: Vec<usize>| -> PyResult<Vec<i64>> {
        v.into_iter()
            .map(|i| i64::try_from(i).map_err(|e| PyRuntimeError::new_err(e.to_string())))
            .collect()
    };
    let parts = PyTuple::new(
        py,
        [
            data.into_pyarray(py).into_any(),
            to_i64(indices)?.into_pyarray(py).into_any(),
            to_i64(indptr)?.into_pyarray(py).into_any(),
        ],
    )?;
    py.import("scipy.sparse")?
        .getattr("csr_matrix")?
        .call1((parts, shape))
}

// ---------------------------------------------------------------------------------------------
// The module.

/// `(V, F)` as numpy arrays.
type MeshArrays<'py> = (Bound<'py, PyArray2<f64>>, Bound<'py, PyArray2<i64>>);

/// Reads a mesh file (OBJ, PLY, OFF or STL, by extension) with the readers of `dg`.
///
/// Returns ``(V, F)``: the file's vertices as float64 ``(n, 3)`` and its faces, triangulated
/// as ``dg`` triangulates them, as int64 ``(m, 3)``, numbered from 0 in file order. The
/// triangles are not validated here: the functions that take ``V, F`` do that.
///
/// Raises ``OSError`` if the file cannot be read, ``ValueError`` if it cannot be parsed.
#[pyfunction]
fn read_mesh<'py>(py: Python<'py>, path: std::path::PathBuf) -> PyResult<MeshArrays<'py>> {
    let raw = py.allow_threads(|| -> PyResult<_> {
        let format = Format::from_path(&path).map_err(value_error)?;
        let bytes = std::fs::read(&path)?;
        parse_mesh_bytes::<f64>(&bytes, format, &path.display().to_string())
            .map_err(|e: IoError| value_error(e))
    })?;
    mesh_arrays(py, &raw.positions, &raw.faces)
}

/// Positions and triangles as numpy arrays (float64 `(n, 3)`, int64 `(m, 3)`).
fn mesh_arrays<'py>(
    py: Python<'py>,
    positions: &[nearly_smooth::core::Vector3<f64>],
    faces: &[[u32; 3]],
) -> PyResult<MeshArrays<'py>> {
    let positions: Vec<[f64; 3]> = positions.iter().map(|p| [p.x, p.y, p.z]).collect();
    let faces: Vec<[i64; 3]> = faces.iter().map(|f| f.map(i64::from)).collect();
    let m = faces.len();
    let faces = Array2::from_shape_vec((m, 3), faces.into_flattened())
        .map_err(|e| PyRuntimeError::new_err(e.to_string()))?;
    Ok((rows_array(py, positions)?, faces.into_pyarray(py)))
}

/// Curvature of the fitted surface at every vertex of ``V, F``.
///
/// ``V``: array-like convertible to float64 ``(n, 3)``; ``F``: integer array-like ``(m, 3)``
/// (any integer dtype, any memory layout). ``fit``: a preset name (``"jet4"``, the default of
/// ``dg``, ``"jet3"``, ``"quadric"``, ``"paper"``; see ``FIT_PRESETS``).
///
/// Returns a ``Curvatures``, a dict of numpy arrays with one row per input vertex: ``"K"``
/// (Gaussian curvature), ``"H"`` (mean curvature, positive on a sphere with outward normals),
/// ``"k1" >= "k2"`` (principal curvatures), all ``(n,)``; ``"normal"``, ``"d1"``, ``"d2"``
/// (unit normal and principal directions) ``(n, 3)``. Rows whose fit failed, and rows of
/// vertices on no face, are NaN; their indices are the attribute ``failed`` (int64,
/// increasing).
///
/// Raises ``ValueError`` for invalid input (wrong shape, index out of range, NaN, no faces,
/// non-manifold mesh, unknown preset).
#[pyfunction]
#[pyo3(signature = (V, F, *, fit = None))]
#[allow(non_snake_case)]
fn curvature<'py>(
    py: Python<'py>,
    V: &Bound<'py, PyAny>,
    F: &Bound<'py, PyAny>,
    fit: Option<&str>,
) -> PyResult<Bound<'py, PyAny>> {
    let options = options(fit, "smooth")?;
    let surface = build_surface(py, V, F, &options)?;
    let c = py
        .allow_threads(|| surface.vertex_curvature())
        .map_err(surface_error)?;
    curvature_dict(py, c, false)
}

/// Exact polyhedral geodesic distance (MMP) from the nearest source to every vertex of ``V, F``.
///
/// ``sources``: vertex indices; ``source_points``: rows ``(face, a, b)``, the point of
/// ``face`` with weights ``(1 - a - b, a, b)`` of its three vertices (as
/// ``dg geodesic --source-point F:A:B``). At least one source is needed.
///
/// Returns float64 ``(n,)``: ``inf`` where no source is reachable.
#[pyfunction]
#[pyo3(signature = (V, F, sources = None, source_points = None))]
#[allow(non_snake_case)]
fn geodesic<'py>(
    py: Python<'py>,
    V: &Bound<'py, PyAny>,
    F: &Bound<'py, PyAny>,
    sources: Option<&Bound<'py, PyAny>>,
    source_points: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let sources = self::sources(py, sources, source_points)?;
    let surface = build_surface(py, V, F, &SurfaceOptions::default())?;
    let d = py
        .allow_threads(|| surface.geodesic_distances(&sources))
        .map_err(surface_error)?;
    Ok(d.into_pyarray(py))
}

/// A triangle mesh fitted once and ready to answer: curvature at vertices and at any point,
/// scalar fields with their gradient, Hessian and Laplacian, geodesic distances and the sparse
/// operator matrices.
///
/// The constructor repairs the mesh; the vertex fits are computed on the first call that
/// needs them (curvature, fields, matrices) and kept, so a surface asked only for geodesic
/// distances, its mesh or its repair never fits.
///
/// ``Surface(V, F, fit=None, method="smooth")``: ``V`` float64-convertible ``(n, 3)``, ``F``
/// integer ``(m, 3)``; ``fit`` a preset name (default ``"jet4"``, as ``dg``); ``method``
/// ``"smooth"`` (blended patches) or ``"linear"`` (vertex values interpolated linearly, the
/// baseline). Points are given as face indices ``(k,)`` with barycentric weights ``(k, 3)``
/// of the face's vertices in the order ``F`` lists them.
#[pyclass(name = "Surface", module = "nearly_smooth", frozen)]
struct PySurface {
    inner: Surface<f64>,
}

#[pymethods]
impl PySurface {
    #[new]
    #[pyo3(signature = (V, F, *, fit = None, method = "smooth"))]
    #[allow(non_snake_case)]
    fn new(
        py: Python<'_>,
        V: &Bound<'_, PyAny>,
        F: &Bound<'_, PyAny>,
        fit: Option<&str>,
        method: &str,
    ) -> PyResult<Self> {
        let options = options(fit, method)?;
        Ok(Self {
            inner: build_surface(py, V, F, &options)?,
        })
    }

    /// Number of input vertices (the length of every per-vertex answer).
    #[getter]
    fn n_vertices(&self) -> usize {
        self.inner.n_vertices()
    }

    /// Number of input faces (the range of face indices).
    #[getter]
    fn n_faces(&self) -> usize {
        self.inner.n_faces()
    }

    /// What repair did to the input, one line per kind of repair (empty for a valid
    /// manifold mesh): the notes ``dg`` prints.
    #[getter]
    fn repair_report(&self) -> Vec<String> {
        self.inner
            .repair_report()
            .map(|r| r.lines())
            .unwrap_or_default()
    }

    /// The repaired mesh the surface computes on: ``(vertices (p, 3), faces (q, 3))``.
    #[getter]
    fn mesh<'py>(&self, py: Python<'py>) -> PyResult<MeshArrays<'py>> {
        let mesh = self.inner.mesh();
        mesh_arrays(py, mesh.positions(), mesh.faces())
    }

    /// The maps between the input and ``mesh``: ``"input_to_mesh"`` ``(n,)`` (the mesh vertex
    /// of each input vertex, its primary copy when split; -1 for a vertex on no face),
    /// ``"mesh_to_input"`` ``(p,)``, ``"face_to_mesh"`` ``(m,)`` (the mesh face of each input
    /// triangle; -1 when dropped as degenerate) and ``"face_flipped"`` ``(m,)`` bool.
    fn repair_maps<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        let n = self.inner.n_vertices();
        let m = self.inner.n_faces();
        let (to_mesh, to_input, faces, flipped): (Vec<i64>, Vec<i64>, Vec<i64>, Vec<bool>) =
            match self.inner.repair_maps() {
                Some(maps) => (
                    (0..n)
                        .map(|i| maps.mesh_vertex(i).map_or(-1, |v| v.index() as i64))
                        .collect(),
                    (0..maps.n_mesh_vertices())
                        .map(|v| maps.input_vertex(nearly_smooth::mesh::VertexId(v as u32)) as i64)
                        .collect(),
                    (0..m)
                        .map(|t| {
                            maps.triangle_to_face(t)
                                .map_or(-1, |f| f.face.index() as i64)
                        })
                        .collect(),
                    (0..m)
                        .map(|t| maps.triangle_to_face(t).is_some_and(|f| f.is_flipped()))
                        .collect(),
                ),
                None => (
                    (0..n as i64).collect(),
                    (0..n as i64).collect(),
                    (0..m as i64).collect(),
                    vec![false; m],
                ),
            };
        d.set_item("input_to_mesh", to_mesh.into_pyarray(py))?;
        d.set_item("mesh_to_input", to_input.into_pyarray(py))?;
        d.set_item("face_to_mesh", faces.into_pyarray(py))?;
        d.set_item("face_flipped", flipped.into_pyarray(py))?;
        Ok(d)
    }

    /// The fit preset's name (``None`` for custom options).
    #[getter]
    fn fit(&self) -> Option<&'static str> {
        self.inner.options().fit.preset().map(|p| p.name())
    }

    /// Whether the vertex fits have been computed (by the first call that needs them).
    #[getter]
    fn is_fitted(&self) -> bool {
        self.inner.is_fitted()
    }

    /// Curvature at every vertex: the same ``Curvatures`` as ``nearly_smooth.curvature`` (NaN
    /// rows listed in ``failed``).
    fn vertex_curvature<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let c = py
            .allow_threads(|| self.inner.vertex_curvature())
            .map_err(surface_error)?;
        curvature_dict(py, c, false)
    }

    /// Curvature of the smooth surface at points: ``faces`` ``(k,)`` integers, ``bary``
    /// ``(k, 3)`` barycentric weights (non-negative, summing to 1).
    ///
    /// Returns a ``Curvatures`` with the keys of ``curvature`` plus ``"position"`` ``(k, 3)``,
    /// the point on the smooth surface. Rows whose patch is degenerate are NaN; their indices
    /// are ``failed``.
    fn curvature_at<'py>(
        &self,
        py: Python<'py>,
        faces: &Bound<'py, PyAny>,
        bary: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let points = face_points(py, faces, bary)?;
        let c = py
            .allow_threads(|| self.inner.curvature_at(&points))
            .map_err(surface_error)?;
        curvature_dict(py, c, true)
    }

    /// Fits the scalar field with these values ``(n,)`` at the vertices; returns a ``Field``.
    fn field(
        slf: &Bound<'_, Self>,
        py: Python<'_>,
        values: &Bound<'_, PyAny>,
    ) -> PyResult<PyField> {
        let values = float_values(py, values, "values")?;
        let values = values1(&values);
        let values: &[f64] = &values;
        let surface = slf.get();
        let field = py
            .allow_threads(|| surface.inner.field(values))
            .map_err(surface_error)?;
        Ok(PyField {
            surface: slf.clone().unbind(),
            inner: field,
        })
    }

    /// Exact geodesic distance from the sources to every vertex ``(n,)`` (see
    /// ``nearly_smooth.geodesic``).
    #[pyo3(signature = (sources = None, source_points = None))]
    fn geodesic<'py>(
        &self,
        py: Python<'py>,
        sources: Option<&Bound<'py, PyAny>>,
        source_points: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let sources = self::sources(py, sources, source_points)?;
        let d = py
            .allow_threads(|| self.inner.geodesic_distances(&sources))
            .map_err(surface_error)?;
        Ok(d.into_pyarray(py))
    }

    /// The geodesic distance from the sources as a ``Field``, ready to evaluate.
    #[pyo3(signature = (sources = None, source_points = None))]
    fn geodesic_field(
        slf: &Bound<'_, Self>,
        py: Python<'_>,
        sources: Option<&Bound<'_, PyAny>>,
        source_points: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<PyField> {
        let sources = self::sources(py, sources, source_points)?;
        let surface = slf.get();
        let field = py
            .allow_threads(|| surface.inner.geodesic_field(&sources))
            .map_err(surface_error)?;
        Ok(PyField {
            surface: slf.clone().unbind(),
            inner: field,
        })
    }

    /// The fitting matrix, ``scipy.sparse.csr_matrix`` of shape ``(c·n, n)``: rows
    /// ``c·i .. c·(i+1)`` map vertex values to the ``c`` coefficients of the fitted field at
    /// vertex ``i``.
    fn fitting_matrix<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let m = py
            .allow_threads(|| self.inner.fitting_matrix())
            .map_err(surface_error)?;
        csr_matrix(py, m)
    }

    /// The gradient operator at the vertices, ``csr_matrix`` ``(3n, n)``: rows ``3i .. 3i+3``
    /// give the world-space gradient at vertex ``i``. Where the gradient is undefined (a
    /// vertex whose fit failed or that is on no face) the rows are zero; those vertices are
    /// the matrix's attribute ``undefined`` (int64, increasing; set on the returned object, so
    /// a matrix derived from it, e.g. ``G.tocsc()``, does not carry it).
    fn gradient_matrix<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let m = py
            .allow_threads(|| self.inner.gradient_matrix())
            .map_err(surface_error)?;
        operator_matrix(py, m)
    }

    /// The Laplace–Beltrami operator at the vertices, ``csr_matrix`` ``(n, n)`` (not
    /// symmetric). Its zero rows, where it is undefined, are the attribute ``undefined`` as
    /// for ``gradient_matrix``.
    fn laplacian_matrix<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let m = py
            .allow_threads(|| self.inner.laplacian_matrix())
            .map_err(surface_error)?;
        operator_matrix(py, m)
    }

    fn __repr__(&self) -> String {
        format!(
            "Surface({} vertices, {} faces, fit={})",
            self.inner.n_vertices(),
            self.inner.n_faces(),
            self.fit().unwrap_or("custom")
        )
    }
}

/// A scalar field fitted on a ``Surface`` (from ``Surface.field`` or
/// ``Surface.geodesic_field``).
#[pyclass(name = "Field", module = "nearly_smooth", frozen)]
struct PyField {
    surface: Py<PySurface>,
    inner: Field<f64>,
}

#[pymethods]
impl PyField {
    /// The vertex values the field was fitted to ``(n,)``.
    #[getter]
    fn values<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, self.inner.values())
    }

    /// Input vertices welded to others with a different value (the field takes the mean of
    /// the values there), int64, by increasing vertex of the repaired mesh.
    #[getter]
    fn disagreeing_vertices<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray1<i64>>> {
        indices_array(py, self.inner.disagreeing_vertices().to_vec())
    }

    /// The value, gradient, Hessian and Laplacian at points (``faces`` ``(k,)``, ``bary``
    /// ``(k, 3)``).
    ///
    /// Returns a ``FieldEvaluation``, a dict: ``"f"`` ``(k,)``; ``"gradient"`` ``(k, 3)``
    /// (Riemannian gradient, world coordinates); ``"hessian"`` ``(k, 3, 3)`` (covariant
    /// Hessian as a symmetric world-space tangent tensor); ``"hess_min"``, ``"hess_max"`` (its
    /// eigenvalues relative to the metric) and ``"laplacian"`` (Laplace–Beltrami,
    /// ``Δ = div grad``), ``(k,)``. Rows that cannot be evaluated (a degenerate patch, a
    /// non-finite value in the stencil) are NaN; their indices are the attribute ``failed``.
    fn evaluate<'py>(
        &self,
        py: Python<'py>,
        faces: &Bound<'py, PyAny>,
        bary: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let points = face_points(py, faces, bary)?;
        let surface = &self.surface.get().inner;
        let e = py
            .allow_threads(|| surface.evaluate_field(&self.inner, &points))
            .map_err(surface_error)?;
        field_dict(py, e)
    }

    /// The same quantities at every vertex, from the fitted polynomials ``(n, …)``, as a
    /// ``FieldEvaluation`` (``failed``: vertices without a value, e.g. on no face).
    fn at_vertices<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let surface = &self.surface.get().inner;
        let e = py
            .allow_threads(|| surface.field_at_vertices(&self.inner))
            .map_err(surface_error)?;
        field_dict(py, e)
    }

    fn __repr__(&self) -> String {
        format!("Field({} vertex values)", self.inner.values().len())
    }
}

/// Nearly smooth differential operators on triangle meshes: curvature, scalar fields with
/// their gradient, Hessian and Laplacian at any point, exact geodesic distances and sparse
/// operator matrices, computed by the Rust crates of nearly-smooth.
#[pymodule]
fn _nearly_smooth(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(read_mesh, m)?)?;
    m.add_function(wrap_pyfunction!(curvature, m)?)?;
    m.add_function(wrap_pyfunction!(geodesic, m)?)?;
    m.add_class::<PySurface>()?;
    m.add_class::<PyField>()?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    let presets: Vec<&str> = FitPreset::ALL.iter().map(FitPreset::name).collect();
    m.add("FIT_PRESETS", PyTuple::new(m.py(), presets)?)?;
    m.add(
        "DEFAULT_FIT",
        SurfaceOptions::default().fit.preset().map(|p| p.name()),
    )?;
    Ok(())
}
