//! Shortest paths: tracing a geodesic from a surface point back to its source through the
//! kept windows, and plain writers (CSV of surface points, OBJ polylines).

use std::io::Write;

use dg_core::{Real, Vector3, lit, to_f64};
use dg_mesh::{FaceId, SurfacePoint, TriMesh, VertexId};

use crate::api::{Arrival, GeodesicField, KeptWindows, to_bary, validate_bary};
use crate::error::GeodesicError;
use crate::geometry::{Frames, NONE};

/// A shortest path on the surface, from a query point back to the nearest source: a
/// polyline of surface points, straight inside faces, crossing edges, and bending only at
/// saddle or boundary vertices (and never more than the surface allows).
///
/// Consecutive points lie in a common face; a point on an edge or at a vertex is given in
/// one of its faces (its weights are then exactly 0 or 1 where they should be).
#[derive(Clone, Debug, PartialEq)]
pub struct GeodesicPath<T> {
    points: Vec<SurfacePoint<T>>,
    vertices: Vec<Option<VertexId>>,
    distance: T,
}

impl<T: Real> GeodesicPath<T> {
    /// The points, from the query point (first) to the source (last).
    pub fn points(&self) -> &[SurfacePoint<T>] {
        &self.points
    }

    /// Parallel to [`points`](Self::points): the vertex a point lies at, if it is one (the
    /// saddle and boundary vertices the path bends at, a vertex source, a vertex query).
    pub fn vertices(&self) -> &[Option<VertexId>] {
        &self.vertices
    }

    /// The geodesic distance of the query point (the path's length).
    pub fn distance(&self) -> T {
        self.distance
    }

    /// The 3D positions of the points on `mesh` (the mesh the field was solved on).
    ///
    /// # Panics
    /// If `mesh` has fewer faces than the solved one.
    pub fn positions(&self, mesh: &TriMesh<T>) -> Vec<Vector3<T>> {
        self.points.iter().map(|p| p.position(mesh)).collect()
    }

    /// The length of the 3D polyline on `mesh` (equal to [`distance`](Self::distance) up to
    /// round-off on the mesh the field was solved on).
    pub fn length(&self, mesh: &TriMesh<T>) -> T {
        let x = self.positions(mesh);
        x.windows(2)
            .fold(T::zero(), |acc, s| acc + (s[1] - s[0]).norm())
    }
}

/// Where the tracing stands.
enum At<T> {
    /// A point `q` of `face` (frame of half-edge `3 face`), entered through half-edge `skip`.
    Face {
        face: usize,
        q: [T; 2],
        skip: Option<u32>,
    },
    /// A vertex.
    Vertex(u32),
}

fn frame_point<T: Real>(frames: &Frames<T>, face: usize, bary: [T; 3]) -> [T; 2] {
    let c = frames.face_corners(face);
    [bary[1] * c[1][0] + bary[2] * c[2][0], bary[2] * c[2][1]]
}

/// The point at parameter `x` from the start of half-edge `h`, as weights of its face.
fn edge_bary<T: Real>(frames: &Frames<T>, h: u32, x: T) -> [T; 3] {
    let l = frames.he[h as usize].len;
    let t = if l > T::zero() {
        (x / l).max(T::zero()).min(T::one())
    } else {
        T::zero()
    };
    let j = (h % 3) as usize;
    let mut b = [T::zero(); 3];
    b[j] = T::one() - t;
    b[(j + 1) % 3] = t;
    b
}

fn vertex_point<T: Real>(frames: &Frames<T>, v: u32) -> SurfacePoint<T> {
    let h = frames.out(v as usize)[0];
    let mut bary = [T::zero(); 3];
    bary[(h % 3) as usize] = T::one();
    SurfacePoint {
        face: FaceId(h / 3),
        bary,
    }
}

impl<T: Real> KeptWindows<T> {
    /// How vertex `v` is reached: through a window crossing the edge opposite `v` in one of
    /// its faces, from a neighbour along an edge, or from a point source in one of its
    /// faces. Windows win ties (within the tolerance), so that a path grazing a flat vertex
    /// does not bend there.
    fn best_at_vertex(&self, dist: &[T], v: u32) -> (T, Option<(usize, Arrival<T>)>) {
        let frames = &self.frames;
        let inf = lit::<T>(f64::INFINITY);
        let (mut best_w, mut how_w) = (inf, None);
        let (mut best_c, mut how_c) = (inf, None);
        let rel = crate::geometry::rel_tol::<T>();
        let mut scale = T::zero();
        for &hout in frames.out(v as usize) {
            let face = (hout / 3) as usize;
            let h = Frames::<T>::next(hout);
            let e = frames.he[h as usize];
            scale = scale.max(e.len);
            let lo = self.start[h as usize] as usize;
            let hi = self.start[h as usize + 1] as usize;
            for w in &self.windows[lo..hi] {
                let x = w.crossing(e.cx, e.cy);
                let reach = w.reach_tol(rel, e.len);
                if x >= w.b0 - reach && x <= w.b1 + reach {
                    let d = w.dist_to(e.cx, e.cy);
                    if d < best_w {
                        best_w = d;
                        how_w = Some((
                            face,
                            Arrival::Window {
                                he: h,
                                x: x.max(w.b0).min(w.b1),
                            },
                        ));
                    }
                }
            }
            let k = (hout % 3) as usize;
            let q = frames.face_corners(face)[k];
            for (i, c) in frames.face_corners(face).iter().enumerate() {
                if i == k {
                    continue;
                }
                let d = dist[frames.faces[face][i] as usize] + crate::window::dist2(q, *c);
                if d < best_c {
                    best_c = d;
                    how_c = Some((face, Arrival::Corner(i)));
                }
            }
            for p in self.points.iter().filter(|p| p.face as usize == face) {
                let d = crate::window::dist2(q, p.p);
                if d < best_c {
                    best_c = d;
                    how_c = Some((face, Arrival::Point));
                }
            }
        }
        if how_w.is_none() || best_c < best_w - rel * (scale + best_w) {
            (best_c, how_c)
        } else {
            (best_w, how_w)
        }
    }
}

impl<T: Real> GeodesicField<T> {
    /// The shortest path from `point` back to the nearest source (see [`GeodesicPath`]).
    ///
    /// The path is rebuilt from the kept windows: at each point, the window (or vertex, or
    /// point source) that gives its distance is found, and the path runs straight along that
    /// window's ray to the next edge, or to the vertex, where it continues the same way.
    ///
    /// # Errors
    /// [`GeodesicError::WindowsNotKept`] without [`crate::GeodesicOptions::with_keep_windows`];
    /// [`GeodesicError::FaceOutOfRange`] / [`GeodesicError::InvalidBarycentrics`] for a bad
    /// point; [`GeodesicError::Unreachable`] if no source reaches the point (or it lies beyond
    /// the distance cap); [`GeodesicError::PathNotTraced`] if the tracing does not reach a
    /// source (a defect: please report the mesh).
    ///
    /// # Example
    /// ```
    /// use dg_geodesic::{GeodesicOptions, GeodesicSolver, GeodesicSource};
    /// use dg_mesh::{generators, SurfacePoint, VertexId};
    /// let mesh = generators::planar_grid::<f64>(5, 5, 1.0, 1.0)?;
    /// let field = GeodesicSolver::new(&mesh).solve(
    ///     &[GeodesicSource::Vertex(VertexId(0))],
    ///     &GeodesicOptions::default().with_keep_windows(true),
    /// )?;
    /// let target = SurfacePoint::at_vertex(&mesh, VertexId(24))?;
    /// let path = field.trace_path(&target)?;
    /// // On the plane the path is the straight segment.
    /// assert!((path.length(&mesh) - 2f64.sqrt()).abs() < 1e-14);
    /// assert_eq!(path.vertices().last(), Some(&Some(VertexId(0))));
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn trace_path(&self, point: &SurfacePoint<T>) -> Result<GeodesicPath<T>, GeodesicError> {
        let kept = self.windows.as_ref().ok_or(GeodesicError::WindowsNotKept)?;
        let frames = &kept.frames;
        let face = point.face.index();
        let b = validate_bary(frames, face, point.bary)?;
        let dist = &self.distances;
        let q = frame_point(frames, face, b);
        let (d0, _) = kept.best(dist, face, q, None);
        if !d0.is_finite() || kept.max_distance.is_some_and(|m| d0 > m) {
            return Err(GeodesicError::Unreachable);
        }
        let mut points = vec![SurfacePoint {
            face: point.face,
            bary: b,
        }];
        let at_corner = |bary: &[T; 3]| bary.iter().position(|x| *x == T::one());
        let mut vertices = vec![at_corner(&b).map(|k| VertexId(frames.faces[face][k]))];
        let mut at = match at_corner(&b) {
            Some(k) => At::Vertex(frames.faces[face][k]),
            None => At::Face {
                face,
                q,
                skip: None,
            },
        };
        let limit = 4 * (frames.faces.len() + frames.n_vertices) + 16;
        for _ in 0..limit {
            let (face, how) = match at {
                At::Vertex(v) => {
                    if dist[v as usize] == T::zero() {
                        return Ok(GeodesicPath {
                            points,
                            vertices,
                            distance: d0,
                        });
                    }
                    match kept.best_at_vertex(dist, v) {
                        (_, Some((face, how))) => (face, how),
                        _ => break,
                    }
                }
                At::Face { face, q, skip } => (face, kept.best(dist, face, q, skip).1),
            };
            match how {
                Arrival::Window { he, x } => {
                    points.push(SurfacePoint {
                        face: FaceId(he / 3),
                        bary: edge_bary(frames, he, x),
                    });
                    vertices.push(None);
                    let t = frames.he[he as usize].twin;
                    if t == NONE {
                        break;
                    }
                    let g = (t / 3) as usize;
                    let xt = frames.he[t as usize].len - x;
                    let bt = edge_bary(frames, t, xt);
                    at = At::Face {
                        face: g,
                        q: frame_point(frames, g, bt),
                        skip: Some(t),
                    };
                }
                Arrival::Corner(i) => {
                    let v = frames.faces[face][i];
                    points.push(vertex_point(frames, v));
                    vertices.push(Some(VertexId(v)));
                    at = At::Vertex(v);
                }
                Arrival::Point => {
                    let p = kept
                        .points
                        .iter()
                        .find(|p| p.face as usize == face)
                        .ok_or(GeodesicError::PathNotTraced)?;
                    let e = frames.he[3 * face];
                    let (b1, b2) = to_bary(e.len, e.cx, e.cy, p.p);
                    points.push(SurfacePoint {
                        face: FaceId(face as u32),
                        bary: [T::one() - b1 - b2, b1, b2],
                    });
                    vertices.push(None);
                    return Ok(GeodesicPath {
                        points,
                        vertices,
                        distance: d0,
                    });
                }
                Arrival::None => break,
            }
        }
        Err(GeodesicError::PathNotTraced)
    }

    /// [`trace_path`](Self::trace_path) from vertex `v`.
    ///
    /// # Errors
    /// As [`trace_path`](Self::trace_path), and [`GeodesicError::SourceVertexOutOfRange`]
    /// for a vertex out of range (or without faces).
    pub fn trace_path_from_vertex(&self, v: VertexId) -> Result<GeodesicPath<T>, GeodesicError> {
        let kept = self.windows.as_ref().ok_or(GeodesicError::WindowsNotKept)?;
        let frames = &kept.frames;
        let n = frames.n_vertices;
        if v.index() >= n || frames.out(v.index()).is_empty() {
            return Err(GeodesicError::SourceVertexOutOfRange {
                vertex: v.index(),
                n_vertices: n,
            });
        }
        self.trace_path(&vertex_point(frames, v.0))
    }
}

/// Writes paths as CSV, one row per point: `path,point,face,b0,b1,b2,x,y,z,vertex`
/// (`vertex` empty unless the point is a vertex).
///
/// # Errors
/// The writer's.
pub fn write_paths_csv<T: Real>(
    mut out: impl Write,
    mesh: &TriMesh<T>,
    paths: &[GeodesicPath<T>],
) -> std::io::Result<()> {
    writeln!(out, "path,point,face,b0,b1,b2,x,y,z,vertex")?;
    for (i, path) in paths.iter().enumerate() {
        let x = path.positions(mesh);
        for (k, p) in path.points.iter().enumerate() {
            let v = path.vertices[k].map_or(String::new(), |v| v.0.to_string());
            writeln!(
                out,
                "{i},{k},{},{},{},{},{},{},{},{v}",
                p.face.0,
                to_f64(p.bary[0]),
                to_f64(p.bary[1]),
                to_f64(p.bary[2]),
                to_f64(x[k].x),
                to_f64(x[k].y),
                to_f64(x[k].z)
            )?;
        }
    }
    Ok(())
}

/// Writes paths as OBJ polylines: the points as `v` lines, one `l` line per path.
///
/// # Errors
/// The writer's.
pub fn write_paths_obj<T: Real>(
    mut out: impl Write,
    mesh: &TriMesh<T>,
    paths: &[GeodesicPath<T>],
) -> std::io::Result<()> {
    let mut first = 1usize;
    for path in paths {
        let x = path.positions(mesh);
        for p in &x {
            writeln!(out, "v {} {} {}", to_f64(p.x), to_f64(p.y), to_f64(p.z))?;
        }
        write!(out, "l")?;
        for k in 0..x.len() {
            write!(out, " {}", first + k)?;
        }
        writeln!(out)?;
        first += x.len();
    }
    Ok(())
}
