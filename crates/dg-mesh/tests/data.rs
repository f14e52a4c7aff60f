//! The repository's test meshes (`data/meshes`): topology agrees with `meshes.csv`, fans and polar coordinates
//! satisfy their invariants, and the flat/developable meshes map isometrically.

use crate::polar::{assert_flat_isometry, assert_isometry};
use crate::topology::check_topology_invariants;
use dg_core::to_f64;
use dg_mesh::io::read_mesh;
use dg_mesh::polar::{PolarCoordinates, PolarStatus};
use dg_mesh::{TriMesh, VertexId};

/// Rows of `meshes.csv` as (name, column → value) maps.
fn mesh_table() -> Vec<std::collections::HashMap<String, String>> {
    let csv = dg_testdata::read_to_string("meshes/meshes.csv");
    let mut lines = csv.lines();
    let header: Vec<String> = lines
        .next()
        .expect("meshes.csv has a header")
        .split(',')
        .map(str::to_owned)
        .collect();
    lines
        .map(|l| {
            header
                .iter()
                .cloned()
                .zip(l.split(',').map(str::to_owned))
                .collect()
        })
        .collect()
}

fn load(name: &str) -> TriMesh<f64> {
    read_mesh::<f64>(dg_testdata::path(&format!("meshes/{name}.obj")))
        .unwrap_or_else(|e| panic!("{e}"))
        .mesh
}

#[test]
fn test_meshes_topology_matches_table() {
    let rows = mesh_table();
    for row in &rows {
        let name = &row["name"];
        let mesh = load(name);
        let topo = mesh.topology();
        let num = |c: &str| row[c].parse::<usize>().unwrap();
        assert_eq!(topo.n_edges(), num("edges"), "{name}");
        assert_eq!(topo.n_boundary_edges(), num("boundary_edges"), "{name}");
        assert_eq!(
            topo.euler_characteristic(),
            row["euler"].parse::<i64>().unwrap(),
            "{name}"
        );
        assert_eq!(topo.n_components(), 1, "{name}");
        // The table leaves the genus of bounded meshes open ("None"); ours is defined there
        // by χ = 2 − 2g − b, and all the bounded test meshes are genus 0.
        let expected_genus = row["genus"].parse::<i64>().unwrap_or(0);
        assert_eq!(topo.genus(), Some(expected_genus), "{name}");
        check_topology_invariants(&mesh);
        assert!(mesh.report().zero_area_faces.is_empty(), "{name}");
        let min_angle: f64 = row["min_angle_deg"].parse().unwrap();
        assert!(
            (mesh.report().min_angle_degrees - min_angle).abs() < 1e-3,
            "{name}"
        );
        // Every star is regular; closed stars rescale to a full turn.
        let polar = PolarCoordinates::compute(&mesh);
        for vi in 0..mesh.n_vertices() as u32 {
            let v = VertexId(vi);
            assert_eq!(polar.status(v), PolarStatus::Regular, "{name} {v}");
            if !topo.is_boundary_vertex(v) {
                let turn = polar.angle_scale(v) * polar.angle_sum(v);
                assert!((turn - std::f64::consts::TAU).abs() < 1e-12, "{name} {v}");
            }
        }
    }
}

#[test]
fn flat_test_meshes_map_isometrically() {
    assert_flat_isometry(&load("plane_jit_17"));
    // prism_24x33: every vertex is on one of the 24 vertical edges (circumradius 1).
    let prism = load("prism_24x33");
    let n_sides = 24i64;
    let side = 2.0 * (std::f64::consts::PI / n_sides as f64).sin();
    let edge_of = |v: VertexId| {
        let p = prism.position(v);
        (to_f64(p.y).atan2(to_f64(p.x)) / (std::f64::consts::TAU / n_sides as f64)).round() as i64
    };
    let unrolled = |a: VertexId, b: VertexId| {
        let di = (edge_of(a) - edge_of(b)).rem_euclid(n_sides);
        let di = di.min(n_sides - di) as f64;
        let dz = prism.position(a).z - prism.position(b).z;
        ((di * side).powi(2) + dz * dz).sqrt()
    };
    assert_isometry(&prism, unrolled);
}

#[test]
fn generators_reproduce_the_regular_test_meshes() {
    let rows = mesh_table();
    let row = |name: &str| rows.iter().find(|r| r["name"] == name).unwrap();
    for level in 0..4u32 {
        let name = format!("icosphere_L{level}");
        let ours = dg_mesh::generators::icosphere::<f64>(level, 1.0).unwrap();
        let theirs = load(&name);
        assert_eq!(
            (ours.n_vertices(), ours.n_faces()),
            (theirs.n_vertices(), theirs.n_faces())
        );
        let min_angle: f64 = row(&name)["min_angle_deg"].parse().unwrap();
        assert!(
            (ours.report().min_angle_degrees - min_angle).abs() < 1e-3,
            "{name}"
        );
        let mean: f64 = row(&name)["mean_edge"].parse().unwrap();
        assert!((ours.mean_edge_length() - mean).abs() < 1e-5, "{name}");
    }
    // Same layout as torus_reg_20x8: vertex (i, j) has id i·nv + j.
    let ours = dg_mesh::generators::torus::<f64>(1.0, 0.4, 20, 8).unwrap();
    let theirs = load("torus_reg_20x8");
    for (a, b) in ours.positions().iter().zip(theirs.positions()) {
        assert!((a - b).norm() < 1e-15);
    }
    let min_angle: f64 = row("torus_reg_20x8")["min_angle_deg"].parse().unwrap();
    assert!((ours.report().min_angle_degrees - min_angle).abs() < 1e-3);
}
