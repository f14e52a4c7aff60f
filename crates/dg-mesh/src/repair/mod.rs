//! Repair: from a [`PolygonSoup`] as files hold it to a manifold, consistently oriented
//! [`TriMesh`], with a [`RepairReport`] of what was done and [`RepairMaps`] between the two.
//!
//! # Pipeline
//! 1. **Check** (before any numeric work): at least one polygon, every polygon with ≥ 3
//!    corners and indices in range, every coordinate finite, sizes addressable by `u32`.
//! 2. **Triangulate** each polygon inside itself: a triangle is kept; a convex polygon is fanned
//!    from a strictly convex corner (`O(n)`, any size; above 32 corners a zig-zag strip, so that
//!    no vertex gets a huge valence); a non-convex one is ear-clipped in the
//!    plane of its Newell normal (`O(n·r)`, `r` reflex corners), refused above
//!    [`RepairOptions::max_ear_clipping_corners`] ([`RepairError::PolygonTooLarge`]). The
//!    triangles keep the polygon's orientation and cover exactly its area.
//! 3. **Weld** coincident vertices ([`Weld`]: exact by default, or within a tolerance relative to
//!    the bounding-box diagonal, or not at all). A welded vertex takes the position of the
//!    lowest-numbered input vertex of its class. The exact weld runs on the rayon pool
//!    ([`RepairOptions::parallelism`]: the points split into shards by a hash of their
//!    coordinates, each shard welded in input order), with the same classes as on one thread.
//! 4. **Drop** triangles with a repeated vertex (in the file or created by welding) and
//!    triangles on the same three vertices as an earlier one (the first is kept; the dropped
//!    duplicate maps onto it).
//! 5. **Pair** the faces of every edge: an edge on more than two faces is cut; its faces are
//!    paired in input order, the first with the first later face running the edge the other way
//!    (else the next face), and so on; a left-over face gets a boundary edge there.
//! 6. **Orient** every component breadth-first from its lowest face. Where the propagated
//!    orientation conflicts (a non-orientable component) the edge is cut, or the repair is
//!    refused ([`NonOrientable::Refuse`], strict mode). A closed component is then turned
//!    outward (positive signed volume); an open one (or one of zero volume) takes the
//!    orientation of the majority of its input faces (ties: its lowest face's).
//! 7. **Split** every vertex into one vertex per fan of glued faces around it (non-manifold
//!    vertices, and the ends of cut edges).
//! 8. **Compact**: vertices used by no face are left out; the mesh is built with
//!    [`TriMesh::try_new`].
//!
//! # Guarantees
//! The result is a valid [`TriMesh`] (manifold, consistently oriented) or an error; nothing
//! panics on data. A clean input (a valid mesh) comes back unchanged, with the same vertex and
//! face numbering and an empty report. In strict mode ([`RepairOptions::strict`]) any defect
//! is refused with an error naming it. Positions are never moved (welding keeps the
//! representative's position). All decisions are scale-invariant: tolerances are relative to
//! the polygon's extent or the bounding box, so scaling the input by `1e±100` gives the same
//! mesh scaled. Every step is `O(n log n)` or better except ear clipping (bounded by its limit).
//! The result is bit-identical for [`Parallelism::Sequential`](dg_core::Parallelism) and
//! `Rayon` with any number of threads; the steps other than the exact weld run on the calling
//! thread.
//!
//! ```
//! use dg_core::Vector3;
//! use dg_mesh::{PolygonSoup, RepairKind, RepairOptions, repair};
//! // Two triangles of a square, each with its own vertices, the second one flipped.
//! let p = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 0.0], [1.0, 1.0], [0.0, 1.0]]
//!     .map(|[x, y]| Vector3::new(x, y, 0.0));
//! let soup = PolygonSoup::from_triangles(p.to_vec(), &[[0, 1, 2], [3, 5, 4]]);
//! let fixed = repair(soup, &RepairOptions::default())?;
//! assert_eq!((fixed.mesh.n_vertices(), fixed.mesh.n_faces()), (4, 2));
//! assert_eq!(fixed.report.count(RepairKind::VerticesWelded), 2);
//! assert_eq!(fixed.report.count(RepairKind::FacesFlipped), 1);
//! assert!(fixed.maps.triangle_to_face(1).unwrap().is_flipped());
//! # Ok::<(), dg_mesh::RepairError>(())
//! ```

mod error;
mod glue;
mod maps;
mod options;
mod report;
mod soup;
mod triangulate;
mod weld;

pub use error::RepairError;
pub use maps::{FaceMap, MeshValues, RepairMaps};
pub use options::{DEFAULT_MAX_EAR_CLIPPING_CORNERS, NonOrientable, RepairOptions, Weld};
pub use report::{Element, MAX_EXAMPLES, RepairAction, RepairKind, RepairReport};
pub use soup::PolygonSoup;

use std::collections::HashMap;

use dg_core::{Real, Vector3, to_f64};

use crate::TriMesh;
use report::Tally;
use triangulate::Method;

/// The result of [`repair`]: the mesh, what was done, and the maps.
#[derive(Debug, Clone)]
pub struct Repaired<T> {
    /// The manifold, consistently oriented mesh.
    pub mesh: TriMesh<T>,
    /// What was done (empty when nothing was needed).
    pub report: RepairReport,
    /// Input ↔ mesh correspondence.
    pub maps: RepairMaps,
}

/// Largest number of vertices or triangles (ids are `u32`, one value reserved).
const LIMIT: usize = u32::MAX as usize - 1;

/// Triangulates the polygons of a soup inside themselves (step 2 of [`repair`]), without
/// any other repair: the triangles, the first triangle of every polygon (`offsets`,
/// `n_polygons + 1` entries), and the numbers of polygons fanned and ear-clipped.
///
/// # Errors
/// [`RepairError::TooFewCorners`], [`RepairError::IndexOutOfRange`],
/// [`RepairError::NonFiniteCoordinate`], [`RepairError::PolygonTooLarge`].
pub fn triangulate_polygons<T: Real>(
    soup: &PolygonSoup<T>,
    max_ear_clipping_corners: usize,
) -> Result<Triangulated, RepairError> {
    let points = check(soup)?;
    triangulate_checked(soup, &points, max_ear_clipping_corners)
}

/// Triangles of a soup's polygons, see [`triangulate_polygons`].
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Triangulated {
    /// The triangles (input vertex indices), polygon by polygon.
    pub triangles: Vec<[u32; 3]>,
    /// Polygon `p` gave `triangles[offsets[p]..offsets[p + 1]]`.
    pub offsets: Vec<usize>,
    /// Convex polygons (> 3 corners) fanned, the first few polygon indices.
    pub fanned: Vec<usize>,
    /// Number of convex polygons fanned.
    pub n_fanned: usize,
    /// Non-convex polygons ear-clipped, the first few polygon indices.
    pub ear_clipped: Vec<usize>,
    /// Number of polygons ear-clipped.
    pub n_ear_clipped: usize,
}

fn check<T: Real>(soup: &PolygonSoup<T>) -> Result<Vec<[f64; 3]>, RepairError> {
    if soup.n_polygons() == 0 {
        return Err(RepairError::Empty);
    }
    let n = soup.n_vertices();
    if n > LIMIT {
        return Err(RepairError::TooLarge { n, limit: LIMIT });
    }
    for (p, poly) in soup.polygons().enumerate() {
        if poly.len() < 3 {
            return Err(RepairError::TooFewCorners {
                polygon: p,
                corners: poly.len(),
            });
        }
        if let Some(&index) = poly.iter().find(|&&i| i as usize >= n) {
            return Err(RepairError::IndexOutOfRange {
                polygon: p,
                index,
                n_vertices: n,
            });
        }
    }
    let mut points = Vec::with_capacity(n);
    for (v, p) in soup.positions().iter().enumerate() {
        let q = [to_f64(p.x), to_f64(p.y), to_f64(p.z)];
        if let Some(axis) = q.iter().position(|c| !c.is_finite()) {
            return Err(RepairError::NonFiniteCoordinate { vertex: v, axis });
        }
        points.push(q);
    }
    Ok(points)
}

fn triangulate_checked<T>(
    soup: &PolygonSoup<T>,
    points: &[[f64; 3]],
    max_ear: usize,
) -> Result<Triangulated, RepairError> {
    let mut out = Triangulated {
        triangles: Vec::with_capacity(soup.n_corners().saturating_sub(2 * soup.n_polygons())),
        offsets: Vec::with_capacity(soup.n_polygons() + 1),
        fanned: Vec::new(),
        n_fanned: 0,
        ear_clipped: Vec::new(),
        n_ear_clipped: 0,
    };
    out.offsets.push(0);
    for (p, poly) in soup.polygons().enumerate() {
        match triangulate::triangulate(points, poly, max_ear, &mut out.triangles) {
            Ok(Method::Triangle) => {}
            Ok(Method::Fan) => {
                out.n_fanned += 1;
                if out.fanned.len() < MAX_EXAMPLES {
                    out.fanned.push(p);
                }
            }
            Ok(Method::EarClipped) => {
                out.n_ear_clipped += 1;
                if out.ear_clipped.len() < MAX_EXAMPLES {
                    out.ear_clipped.push(p);
                }
            }
            Err(triangulate::TooLarge) => {
                return Err(RepairError::PolygonTooLarge {
                    polygon: p,
                    corners: poly.len(),
                    limit: max_ear,
                });
            }
        }
        if out.triangles.len() > LIMIT {
            return Err(RepairError::TooLarge {
                n: out.triangles.len(),
                limit: LIMIT,
            });
        }
        out.offsets.push(out.triangles.len());
    }
    Ok(out)
}

/// Repairs a polygon soup into a manifold, consistently oriented triangle mesh (see the
/// [module docs](self) for the pipeline and the guarantees).
///
/// # Errors
/// Input errors ([`RepairError::Empty`], [`RepairError::NonFiniteCoordinate`],
/// [`RepairError::IndexOutOfRange`], [`RepairError::TooFewCorners`],
/// [`RepairError::PolygonTooLarge`], [`RepairError::TooLarge`],
/// [`RepairError::InvalidTolerance`]); [`RepairError::NothingLeft`] when every face is
/// degenerate; in strict mode [`RepairError::Refused`]; [`RepairError::NonOrientable`] when
/// refused by the options.
pub fn repair<T: Real>(
    soup: PolygonSoup<T>,
    options: &RepairOptions,
) -> Result<Repaired<T>, RepairError> {
    if let Weld::Relative(rel) = options.weld
        && !(rel.is_finite() && (0.0..1.0).contains(&rel))
    {
        return Err(RepairError::InvalidTolerance { value: rel });
    }
    let points = check(&soup)?;
    let tri = triangulate_checked(&soup, &points, options.max_ear_clipping_corners)?;
    let mut report = RepairReport::default();
    report.push(
        RepairKind::PolygonsFanTriangulated,
        tri.n_fanned,
        tri.fanned.iter().map(|&p| Element::Polygon(p)).collect(),
    );
    report.push(
        RepairKind::PolygonsEarClipped,
        tri.n_ear_clipped,
        tri.ear_clipped
            .iter()
            .map(|&p| Element::Polygon(p))
            .collect(),
    );
    let refuse = |report: &RepairReport| -> Result<(), RepairError> {
        if options.strict
            && let Some(a) = report.actions.iter().find(|a| a.kind.is_defect())
        {
            return Err(RepairError::Refused { action: a.clone() });
        }
        Ok(())
    };

    // Weld.
    let class = weld::weld(&points, options.weld, options.parallelism);
    let mut welded = Tally::default();
    for (i, &c) in class.iter().enumerate() {
        if c as usize != i {
            welded.add(Element::Vertex(i));
        }
    }
    welded.into_report(&mut report, RepairKind::VerticesWelded);
    refuse(&report)?;

    // Drop degenerate and duplicate triangles.
    let n_tri = tri.triangles.len();
    let mut faces: Vec<[u32; 3]> = Vec::with_capacity(n_tri);
    let mut source: Vec<u32> = Vec::with_capacity(n_tri);
    let mut duplicate_of: Vec<(u32, u32)> = Vec::new(); // (input triangle, kept face index)
    let mut seen: HashMap<[u32; 3], u32> = HashMap::with_capacity(n_tri);
    let mut degenerate = Tally::default();
    let mut duplicates = Tally::default();
    for (t, tr) in tri.triangles.iter().enumerate() {
        let w = tr.map(|i| class[i as usize]);
        if w[0] == w[1] || w[1] == w[2] || w[2] == w[0] {
            degenerate.add(Element::Triangle(t));
            continue;
        }
        let mut key = w;
        key.sort_unstable();
        match seen.get(&key) {
            Some(&kept) => {
                duplicates.add(Element::Triangle(t));
                duplicate_of.push((t as u32, kept));
            }
            None => {
                seen.insert(key, faces.len() as u32);
                faces.push(w);
                source.push(t as u32);
            }
        }
    }
    drop(seen);
    let n_dropped = degenerate.count;
    degenerate.into_report(&mut report, RepairKind::DegenerateFacesDropped);
    duplicates.into_report(&mut report, RepairKind::DuplicateFacesDropped);
    refuse(&report)?;
    if faces.is_empty() {
        return Err(RepairError::NothingLeft { dropped: n_dropped });
    }

    // Pair, orient, cut.
    let input_vertex = |w: u32| w as usize;
    let mut non_manifold = Tally::default();
    let mut glue = glue::pair(&faces, input_vertex, &mut non_manifold);
    non_manifold.into_report(&mut report, RepairKind::NonManifoldEdgesCut);
    refuse(&report)?;
    let cut = !options.strict && options.non_orientable == NonOrientable::Cut;
    let mut non_orientable = Tally::default();
    let orientation = glue::orient(&faces, &mut glue, cut, &mut non_orientable, input_vertex)
        .map_err(|c| {
            let f = (c.half / 3) as usize;
            let k = (c.half % 3) as usize;
            RepairError::NonOrientable {
                face: source[c.root] as usize,
                edge: [faces[f][k] as usize, faces[f][(k + 1) % 3] as usize],
            }
        })?;
    non_orientable.into_report(&mut report, RepairKind::NonOrientableEdgesCut);
    let flip = orient_components(&points, &faces, &glue, orientation);
    let mut flipped = Tally::default();
    for (f, &fl) in flip.iter().enumerate() {
        if fl {
            flipped.add(Element::Triangle(source[f] as usize));
        }
    }
    flipped.into_report(&mut report, RepairKind::FacesFlipped);
    refuse(&report)?;

    // Compact the referenced welded vertices (in order of their representative), split fans.
    let mut primary = vec![u32::MAX; points.len()];
    for t in &faces {
        for &w in t {
            primary[w as usize] = 0;
        }
    }
    let mut n_primary = 0u32;
    for p in primary.iter_mut() {
        if *p == 0 {
            *p = n_primary;
            n_primary += 1;
        }
    }
    let (corner_vertex, n_vertices, split) =
        glue::split_fans(&faces, &mut glue, &primary, n_primary as usize);
    let mut split_tally = Tally::default();
    for &w in &split {
        split_tally.add(Element::Vertex(w as usize));
    }
    split_tally.into_report(&mut report, RepairKind::NonManifoldVerticesSplit);
    refuse(&report)?;
    let mut unreferenced = Tally::default();
    for (i, &c) in class.iter().enumerate() {
        if primary[c as usize] == u32::MAX {
            unreferenced.add(Element::Vertex(i));
        }
    }
    unreferenced.into_report(&mut report, RepairKind::UnreferencedVerticesRemoved);
    if n_vertices > LIMIT {
        return Err(RepairError::TooLarge {
            n: n_vertices,
            limit: LIMIT,
        });
    }

    // Mesh vertices: the representative's position.
    let mut mesh_to_input = vec![0u32; n_vertices];
    for (c, &m) in corner_vertex.iter().enumerate() {
        mesh_to_input[m as usize] = faces[c / 3][c % 3];
    }
    let positions: Vec<Vector3<T>> = mesh_to_input
        .iter()
        .map(|&i| soup.positions()[i as usize])
        .collect();
    let mesh_faces: Vec<[u32; 3]> = (0..faces.len())
        .map(|f| {
            let c = [0, 1, 2].map(|k| corner_vertex[3 * f + k]);
            if flip[f] { [c[0], c[2], c[1]] } else { c }
        })
        .collect();

    // Maps.
    let input_to_mesh: Vec<u32> = class.iter().map(|&c| primary[c as usize]).collect();
    let mut triangle_to_face: Vec<Option<FaceMap>> = vec![None; n_tri];
    let face_map = |t: usize, f: usize| {
        let w = tri.triangles[t].map(|i| class[i as usize]);
        let pre = faces[f];
        let order = if flip[f] { [0, 2, 1] } else { [0, 1, 2] };
        let perm = order.map(|j| w.iter().position(|&x| x == pre[j]).unwrap_or(0) as u8);
        FaceMap {
            face: crate::FaceId(f as u32),
            perm,
        }
    };
    for (f, &t) in source.iter().enumerate() {
        triangle_to_face[t as usize] = Some(face_map(t as usize, f));
    }
    for &(t, f) in &duplicate_of {
        triangle_to_face[t as usize] = Some(face_map(t as usize, f as usize));
    }
    let maps = RepairMaps {
        input_to_mesh,
        mesh_to_input,
        class_of_input: class,
        polygon_offsets: tri.offsets,
        input_triangles: tri.triangles,
        triangle_to_face,
        face_to_triangle: source,
    };
    let mesh = TriMesh::try_new(positions, mesh_faces)
        .map_err(|source| RepairError::Invalid { source })?;
    Ok(Repaired { mesh, report, maps })
}

/// Final flips: each component outward when closed (positive signed volume), else the
/// majority orientation of its input faces.
fn orient_components(
    points: &[[f64; 3]],
    faces: &[[u32; 3]],
    glue: &glue::Glue,
    o: glue::Orientation,
) -> Vec<bool> {
    let nc = o.n_components;
    let mut closed = vec![true; nc];
    let mut kept = vec![0usize; nc];
    let mut reversed = vec![0usize; nc];
    let mut volume = vec![0.0f64; nc];
    // Positions normalised by the bounding box, so the volume test cannot overflow.
    let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
    for p in points {
        for k in 0..3 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    let centre = [0, 1, 2].map(|k| 0.5 * lo[k] + 0.5 * hi[k]);
    let extent = (0..3)
        .map(|k| 0.5 * hi[k] - 0.5 * lo[k])
        .fold(0.0f64, f64::max)
        .max(f64::MIN_POSITIVE);
    let q = |i: u32| {
        let p = points[i as usize];
        [0, 1, 2].map(|k| (p[k] - centre[k]) / extent)
    };
    let mut volume_scale = vec![0.0f64; nc];
    for (f, t) in faces.iter().enumerate() {
        let c = o.component[f] as usize;
        if (0..3).any(|k| glue.mate[3 * f + k] == glue::NONE) {
            closed[c] = false;
        }
        if o.flip[f] {
            reversed[c] += 1;
        } else {
            kept[c] += 1;
        }
        let [a, b, cc] = t.map(q);
        let (b, cc) = if o.flip[f] { (cc, b) } else { (b, cc) };
        let det = a[0] * (b[1] * cc[2] - b[2] * cc[1]) - a[1] * (b[0] * cc[2] - b[2] * cc[0])
            + a[2] * (b[0] * cc[1] - b[1] * cc[0]);
        volume[c] += det;
        volume_scale[c] += det.abs();
    }
    let reverse_component: Vec<bool> = (0..nc)
        .map(|c| {
            if closed[c] && volume[c].abs() > 1e-9 * volume_scale[c] {
                volume[c] < 0.0
            } else {
                reversed[c] > kept[c]
            }
        })
        .collect();
    o.flip
        .iter()
        .zip(&o.component)
        .map(|(&fl, &c)| fl ^ reverse_component[c as usize])
        .collect()
}
