//! [`RepairReport`]: what [`repair`](super::repair) did, per kind, with where.

use std::fmt;

/// How many example locations an action keeps.
pub const MAX_EXAMPLES: usize = 5;

/// An element of the **input** soup, named in a report.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Element {
    /// An input vertex (0-based index in the soup).
    Vertex(usize),
    /// An input polygon (0-based index in the soup).
    Polygon(usize),
    /// An input triangle: polygons after triangulation, numbered in polygon order (see
    /// [`RepairMaps::polygon_triangles`](super::RepairMaps::polygon_triangles)).
    Triangle(usize),
    /// An edge between two input vertices.
    Edge([usize; 2]),
}

impl fmt::Display for Element {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Element::Vertex(v) => write!(f, "vertex {v}"),
            Element::Polygon(p) => write!(f, "polygon {p}"),
            Element::Triangle(t) => write!(f, "triangle {t}"),
            Element::Edge([a, b]) => write!(f, "edge {a}–{b}"),
        }
    }
}

/// A kind of repair.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum RepairKind {
    /// Convex polygons with more than three corners fan-triangulated (not a defect).
    PolygonsFanTriangulated,
    /// Non-convex polygons triangulated inside themselves by ear clipping (not a defect).
    PolygonsEarClipped,
    /// Input vertices merged into an earlier coincident vertex (count = vertices merged away).
    VerticesWelded,
    /// Vertices used by no face, left out of the mesh (not a defect).
    UnreferencedVerticesRemoved,
    /// Triangles with a repeated vertex (in the file or after welding) dropped.
    DegenerateFacesDropped,
    /// Triangles on the same three vertices as an earlier one dropped.
    DuplicateFacesDropped,
    /// Triangles reversed to orient their component consistently (outward for closed ones).
    FacesFlipped,
    /// Edges on more than two faces cut into manifold edges.
    NonManifoldEdgesCut,
    /// Edges cut to make a non-orientable component orientable.
    NonOrientableEdgesCut,
    /// Vertices whose faces form several fans, split into one vertex per fan.
    NonManifoldVerticesSplit,
}

impl RepairKind {
    /// Whether the kind is a defect of the input (refused in strict mode).
    pub fn is_defect(self) -> bool {
        !matches!(
            self,
            RepairKind::PolygonsFanTriangulated
                | RepairKind::PolygonsEarClipped
                | RepairKind::UnreferencedVerticesRemoved
        )
    }

    /// A short description of `count` such elements, e.g. "3 non-manifold vertices".
    pub fn describe(self, count: usize) -> String {
        let s = if count == 1 { "" } else { "s" };
        let es = if count == 1 { "" } else { "es" };
        let (what, done) = match self {
            RepairKind::PolygonsFanTriangulated => {
                (format!("convex polygon{s}"), "fan-triangulated")
            }
            RepairKind::PolygonsEarClipped => (
                format!("non-convex polygon{s}"),
                "triangulated by ear clipping",
            ),
            RepairKind::VerticesWelded => (
                format!("duplicate vert{}", if count == 1 { "ex" } else { "ices" }),
                "welded",
            ),
            RepairKind::UnreferencedVerticesRemoved => (
                format!(
                    "unreferenced vert{}",
                    if count == 1 { "ex" } else { "ices" }
                ),
                "removed",
            ),
            RepairKind::DegenerateFacesDropped => {
                (format!("face{s} with a repeated vertex"), "dropped")
            }
            RepairKind::DuplicateFacesDropped => (format!("duplicate face{s}"), "dropped"),
            RepairKind::FacesFlipped => (format!("inconsistently oriented face{s}"), "flipped"),
            RepairKind::NonManifoldEdgesCut => {
                (format!("non-manifold edge{s} (on 3 or more faces)"), "cut")
            }
            RepairKind::NonOrientableEdgesCut => {
                (format!("edge{s} of a non-orientable component"), "cut")
            }
            RepairKind::NonManifoldVerticesSplit => (
                format!(
                    "non-manifold vert{}",
                    if count == 1 { "ex" } else { "ices" }
                ),
                "split into one vertex per fan",
            ),
        };
        let _ = es;
        format!("{count} {what} {done}")
    }
}

/// One kind of repair: how many elements, and the first few of them.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub struct RepairAction {
    /// What was done.
    pub kind: RepairKind,
    /// How many elements it was done to.
    pub count: usize,
    /// The first [`MAX_EXAMPLES`] of them (input elements).
    pub examples: Vec<Element>,
}

impl fmt::Display for RepairAction {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.kind.describe(self.count))?;
        if !self.examples.is_empty() {
            let list: Vec<String> = self.examples.iter().map(ToString::to_string).collect();
            let more = if self.count > self.examples.len() {
                ", …"
            } else {
                ""
            };
            write!(f, " ({}{more})", list.join(", "))?;
        }
        Ok(())
    }
}

/// What [`repair`](super::repair) did, one [`RepairAction`] per kind, in pipeline order.
///
/// `Display` writes one line per action (no trailing newline), each suitable for a
/// `dg: note: …` line, and nothing when the input needed no repair.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct RepairReport {
    /// The actions, in pipeline order; kinds that did not occur are absent.
    pub actions: Vec<RepairAction>,
}

impl RepairReport {
    /// Whether nothing at all was done (not even triangulation).
    pub fn is_empty(&self) -> bool {
        self.actions.is_empty()
    }

    /// Whether no defect was repaired (triangulation and unreferenced vertices aside).
    pub fn is_clean(&self) -> bool {
        self.actions.iter().all(|a| !a.kind.is_defect())
    }

    /// The action of a kind, if it occurred.
    pub fn get(&self, kind: RepairKind) -> Option<&RepairAction> {
        self.actions.iter().find(|a| a.kind == kind)
    }

    /// How many elements a kind of repair touched (0 if it did not occur).
    pub fn count(&self, kind: RepairKind) -> usize {
        self.get(kind).map_or(0, |a| a.count)
    }

    /// The lines of the `Display` output.
    pub fn lines(&self) -> Vec<String> {
        self.actions.iter().map(ToString::to_string).collect()
    }

    /// Records `count` elements of `kind` (no-op for 0).
    pub(crate) fn push(&mut self, kind: RepairKind, count: usize, examples: Vec<Element>) {
        if count > 0 {
            let mut examples = examples;
            examples.truncate(MAX_EXAMPLES);
            self.actions.push(RepairAction {
                kind,
                count,
                examples,
            });
        }
    }
}

impl fmt::Display for RepairReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, a) in self.actions.iter().enumerate() {
            if i > 0 {
                writeln!(f)?;
            }
            write!(f, "{a}")?;
        }
        Ok(())
    }
}

/// Collects up to [`MAX_EXAMPLES`] examples and a count.
#[derive(Debug, Default)]
pub(crate) struct Tally {
    pub(crate) count: usize,
    pub(crate) examples: Vec<Element>,
}

impl Tally {
    pub(crate) fn add(&mut self, e: Element) {
        self.count += 1;
        if self.examples.len() < MAX_EXAMPLES {
            self.examples.push(e);
        }
    }

    pub(crate) fn into_report(self, report: &mut RepairReport, kind: RepairKind) {
        report.push(kind, self.count, self.examples);
    }
}
