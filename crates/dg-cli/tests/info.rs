//! `dg info`.

use crate::common::*;

fn field<'a>(out: &'a str, key: &str) -> &'a str {
    out.lines()
        .find_map(|l| l.strip_prefix(&format!("{key}: ")))
        .unwrap_or_else(|| panic!("no {key:?} line in {out}"))
}

fn histogram(out: &str) -> Vec<(usize, usize)> {
    out.lines()
        .skip_while(|l| *l != "valence histogram:")
        .skip(1)
        .take_while(|l| l.starts_with("  "))
        .map(|l| {
            let (a, b) = l.trim().split_once(": ").unwrap();
            (a.parse().unwrap(), b.parse().unwrap())
        })
        .collect()
}

#[test]
fn closed_surface_has_genus_zero_and_no_boundary() {
    let dir = tempfile::tempdir().unwrap();
    let (p, f) = octahedron();
    let path = write_obj(dir.path(), "octa.obj", &p, &f);
    let out = ok(&dg(&["info", s(&path)]));
    assert_eq!(field(&out, "vertices"), "6");
    assert_eq!(field(&out, "faces"), "8");
    assert_eq!(field(&out, "edges"), "12");
    assert_eq!(field(&out, "components"), "1");
    assert_eq!(field(&out, "boundary loops"), "0");
    assert_eq!(field(&out, "euler characteristic"), "2");
    assert_eq!(field(&out, "genus"), "0");
    assert_eq!(field(&out, "bbox min"), "-1 -1 -1");
    assert_eq!(field(&out, "bbox max"), "1 1 1");
    assert_eq!(histogram(&out), vec![(4, 6)]);
    assert_eq!(field(&out, "warnings"), "none");
}

#[test]
fn grid_has_one_boundary_loop_and_a_consistent_valence_histogram() {
    let dir = tempfile::tempdir().unwrap();
    let n = 4;
    let (p, f) = grid(n);
    let path = write_off(dir.path(), "grid.off", &p, &f);
    let out = ok(&dg(&["info", s(&path)]));
    let v = (n + 1) * (n + 1);
    assert_eq!(field(&out, "vertices"), v.to_string());
    assert_eq!(field(&out, "faces"), (2 * n * n).to_string());
    // One loop through the 4n boundary vertices; a disc: χ = 1, genus 0.
    assert_eq!(
        field(&out, "boundary loops"),
        format!("1 (vertices: {})", 4 * n)
    );
    assert_eq!(field(&out, "euler characteristic"), "1");
    assert_eq!(field(&out, "genus"), "0");
    let h = histogram(&out);
    assert_eq!(h.iter().map(|x| x.1).sum::<usize>(), v);
    // Sum of valences = twice the edge count.
    let edges: usize = field(&out, "edges").parse().unwrap();
    assert_eq!(h.iter().map(|(val, c)| val * c).sum::<usize>(), 2 * edges);
    // The interior vertices of this grid have valence 6.
    assert!(h.contains(&(6, (n - 1) * (n - 1))));
}

#[test]
fn two_components_and_an_isolated_vertex_are_reported() {
    let dir = tempfile::tempdir().unwrap();
    let (mut p, mut f) = octahedron();
    let (q, g) = octahedron();
    let offset = p.len() as u32;
    p.extend(q.iter().map(|x| [x[0] + 5.0, x[1], x[2]]));
    f.extend(g.iter().map(|t| t.map(|v| v + offset)));
    p.push([9.0, 9.0, 9.0]);
    let path = write_obj(dir.path(), "two.obj", &p, &f);
    let out = ok(&dg(&["info", s(&path)]));
    // Repair drops the vertex on no face (and says so); the mesh has the two octahedra.
    assert_eq!(field(&out, "input vertices"), "13");
    assert_eq!(field(&out, "vertices"), "12");
    assert_eq!(field(&out, "repair"), "1");
    assert!(out.contains("vertex 12"), "{out}");
    assert_eq!(field(&out, "components"), "2");
    assert!(field(&out, "genus").starts_with("undefined"));
}
