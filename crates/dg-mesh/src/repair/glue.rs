//! Gluing triangles along their edges: pairing faces on non-manifold edges, orienting each
//! component, cutting non-orientable components, splitting vertices into fans.
//!
//! The triangles are given on welded vertex ids. Two faces are *glued* along an edge when they
//! share its two vertices and the pairing rule puts them together; the glue graph decides both
//! orientation (glued faces must traverse their edge in opposite directions) and fans (the
//! corners at a vertex joined through glued edges form one fan, one output vertex).

use super::report::{Element, Tally};

/// No mate.
pub(crate) const NONE: u32 = u32::MAX;

/// The glue: `mate[3f + k]` is the half-edge glued to edge `k` of face `f` (from corner `k` to
/// corner `k + 1`), or [`NONE`].
pub(crate) struct Glue {
    pub(crate) mate: Vec<u32>,
}

/// Pairs the faces of every edge. An edge on two faces glues them. An edge on more than two
/// faces is non-manifold: its faces are paired in order of face index — the first unpaired face
/// with the first later unpaired one that runs the edge in the opposite direction (a
/// consistently oriented neighbour), else with the next unpaired one — and a face left over
/// gets a boundary edge there.
pub(crate) fn pair(
    faces: &[[u32; 3]],
    input_vertex: impl Fn(u32) -> usize,
    tally: &mut Tally,
) -> Glue {
    let mut halves: Vec<(u32, u32, u32)> = Vec::with_capacity(3 * faces.len());
    for (f, t) in faces.iter().enumerate() {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            halves.push((a.min(b), a.max(b), (3 * f + k) as u32));
        }
    }
    halves.sort_unstable();
    let mut mate = vec![NONE; 3 * faces.len()];
    let from = |h: u32| faces[(h / 3) as usize][(h % 3) as usize];
    let mut start = 0;
    while start < halves.len() {
        let (a, b, _) = halves[start];
        let mut end = start + 1;
        while end < halves.len() && halves[end].0 == a && halves[end].1 == b {
            end += 1;
        }
        let group: Vec<u32> = halves[start..end].iter().map(|h| h.2).collect();
        if group.len() == 2 {
            mate[group[0] as usize] = group[1];
            mate[group[1] as usize] = group[0];
        } else if group.len() > 2 {
            tally.add(Element::Edge([input_vertex(a), input_vertex(b)]));
            let mut used = vec![false; group.len()];
            for i in 0..group.len() {
                if used[i] {
                    continue;
                }
                let hi = group[i];
                let candidates = (i + 1..group.len()).filter(|&j| !used[j]);
                let opposite = candidates
                    .clone()
                    .find(|&j| from(group[j]) != from(hi))
                    .or_else(|| candidates.clone().next());
                if let Some(j) = opposite {
                    used[i] = true;
                    used[j] = true;
                    mate[hi as usize] = group[j];
                    mate[group[j] as usize] = hi;
                }
            }
        }
        start = end;
    }
    Glue { mate }
}

/// Whether half-edges `h` and `g` (glued) run their edge in the same direction.
fn same_direction(faces: &[[u32; 3]], h: u32, g: u32) -> bool {
    faces[(h / 3) as usize][(h % 3) as usize] == faces[(g / 3) as usize][(g % 3) as usize]
}

/// Orientation of the faces and the components.
pub(crate) struct Orientation {
    /// Whether each face is reversed.
    pub(crate) flip: Vec<bool>,
    /// Component index of each face.
    pub(crate) component: Vec<u32>,
    /// Number of components.
    pub(crate) n_components: usize,
}

/// A conflict found while orienting: the first face of the component and the half-edge.
pub(crate) struct Conflict {
    pub(crate) root: usize,
    pub(crate) half: u32,
}

/// Orients each component breadth-first from its lowest face; a glued edge whose faces cannot
/// agree is cut (`cut = true`) or reported as the first conflict (`cut = false`).
pub(crate) fn orient(
    faces: &[[u32; 3]],
    glue: &mut Glue,
    cut: bool,
    tally: &mut Tally,
    input_vertex: impl Fn(u32) -> usize,
) -> Result<Orientation, Conflict> {
    let nf = faces.len();
    let mut flip = vec![false; nf];
    let mut component = vec![u32::MAX; nf];
    let mut queue = std::collections::VecDeque::new();
    let mut n_components = 0;
    for root in 0..nf {
        if component[root] != u32::MAX {
            continue;
        }
        let c = n_components as u32;
        n_components += 1;
        component[root] = c;
        queue.push_back(root);
        while let Some(f) = queue.pop_front() {
            for k in 0..3 {
                let h = (3 * f + k) as u32;
                let g = glue.mate[h as usize];
                if g == NONE {
                    continue;
                }
                let other = (g / 3) as usize;
                let want = flip[f] ^ same_direction(faces, h, g);
                if component[other] == u32::MAX {
                    component[other] = c;
                    flip[other] = want;
                    queue.push_back(other);
                } else if flip[other] != want {
                    if !cut {
                        return Err(Conflict { root, half: h });
                    }
                    let (a, b) = (faces[f][k], faces[f][(k + 1) % 3]);
                    tally.add(Element::Edge([input_vertex(a), input_vertex(b)]));
                    glue.mate[h as usize] = NONE;
                    glue.mate[g as usize] = NONE;
                }
            }
        }
    }
    Ok(Orientation {
        flip,
        component,
        n_components,
    })
}

/// Half-edge (`3f + k`) → half-edge at the same vertex: the corners joined by gluing `h`.
/// Returns the two pairs of corners (corner ids `3f + k`) that become the same vertex.
fn joined_corners(faces: &[[u32; 3]], h: u32, g: u32) -> [(u32, u32); 2] {
    let (f, k) = (h / 3, h % 3);
    let (gf, gk) = (g / 3, g % 3);
    let next = |face: u32, k: u32| 3 * face + (k + 1) % 3;
    if same_direction(faces, h, g) {
        [(3 * f + k, 3 * gf + gk), (next(f, k), next(gf, gk))]
    } else {
        [(3 * f + k, next(gf, gk)), (next(f, k), 3 * gf + gk)]
    }
}

fn find(parent: &mut [u32], mut x: u32) -> u32 {
    while parent[x as usize] != x {
        let p = parent[x as usize];
        parent[x as usize] = parent[p as usize];
        x = p;
    }
    x
}

/// Output vertex of every corner: one per fan of corners around each welded vertex. The fan
/// holding the lowest corner keeps the vertex's id from `primary`; further fans get new ids
/// from `n_primary` on, in corner order. Faces that share both welded ends of an edge without
/// being glued there (a cut edge whose ends stay joined through other faces) get that edge's
/// far end separated by cutting one more glued edge of the face at that end.
pub(crate) fn split_fans(
    faces: &[[u32; 3]],
    glue: &mut Glue,
    primary: &[u32],
    n_primary: usize,
) -> (Vec<u32>, usize, Vec<u32>) {
    loop {
        let nc = 3 * faces.len();
        let mut parent: Vec<u32> = (0..nc as u32).collect();
        for h in 0..nc as u32 {
            let g = glue.mate[h as usize];
            if g != NONE && h < g {
                for (x, y) in joined_corners(faces, h, g) {
                    let (rx, ry) = (find(&mut parent, x), find(&mut parent, y));
                    if rx != ry {
                        parent[rx.max(ry) as usize] = rx.min(ry);
                    }
                }
            }
        }
        // Corner → output vertex.
        let mut id_of_root = vec![NONE; nc];
        let mut has_primary = vec![false; primary.len()];
        let mut corner_vertex = vec![0u32; nc];
        let mut next_id = n_primary as u32;
        let mut split_welded: Vec<u32> = Vec::new();
        let mut is_split = vec![false; primary.len()];
        for c in 0..nc as u32 {
            let r = find(&mut parent, c);
            if id_of_root[r as usize] == NONE {
                let w = faces[(c / 3) as usize][(c % 3) as usize] as usize;
                id_of_root[r as usize] = if has_primary[w] {
                    if !is_split[w] {
                        is_split[w] = true;
                        split_welded.push(w as u32);
                    }
                    next_id += 1;
                    next_id - 1
                } else {
                    has_primary[w] = true;
                    primary[w]
                };
            }
            corner_vertex[c as usize] = id_of_root[r as usize];
        }
        // Faces sharing an output edge without being glued along it.
        let mut edges: Vec<(u32, u32, u32)> = Vec::with_capacity(nc);
        for h in 0..nc as u32 {
            let f = h / 3;
            let (a, b) = (
                corner_vertex[h as usize],
                corner_vertex[(3 * f + (h + 1) % 3) as usize],
            );
            edges.push((a.min(b), a.max(b), h));
        }
        edges.sort_unstable();
        let mut extra_cuts = Vec::new();
        let mut s = 0;
        while s < edges.len() {
            let mut e = s + 1;
            while e < edges.len() && edges[e].0 == edges[s].0 && edges[e].1 == edges[s].1 {
                e += 1;
            }
            if e - s > 1 {
                for i in s..e {
                    let h = edges[i].2;
                    let m = glue.mate[h as usize];
                    let glued_inside = m != NONE && edges[s..e].iter().any(|x| x.2 == m);
                    if !glued_inside {
                        // Cut the face's other edge at the far end of this edge.
                        let f = h / 3;
                        let other = 3 * f + (h % 3 + 1) % 3;
                        if glue.mate[other as usize] != NONE {
                            extra_cuts.push(other);
                        }
                    }
                }
            }
            s = e;
        }
        if extra_cuts.is_empty() {
            let n_vertices = next_id as usize;
            return (corner_vertex, n_vertices, split_welded);
        }
        for h in extra_cuts {
            let g = glue.mate[h as usize];
            if g != NONE {
                glue.mate[h as usize] = NONE;
                glue.mate[g as usize] = NONE;
            }
        }
    }
}
