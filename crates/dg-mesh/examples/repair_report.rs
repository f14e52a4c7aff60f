//! Prints what `repair` does to each model of `data/real/` (a look at the reports; the tests
//! assert them).
fn main() -> Result<(), Box<dyn std::error::Error>> {
    for name in [
        "cow",
        "teapot",
        "suzanne",
        "beetle",
        "alligator",
        "woody",
        "homer",
        "rocker-arm",
    ] {
        let path = dg_testdata::path(&format!("real/{name}.obj"));
        let read =
            dg_mesh::io::read_mesh_repaired::<f64>(&path, &dg_mesh::RepairOptions::default())?;
        let m = &read.repaired.mesh;
        let t = m.topology();
        println!(
            "{name}: {} V {} F, boundary loops {}, components {}, chi {}\n  {}",
            m.n_vertices(),
            m.n_faces(),
            t.boundary_loops().len(),
            t.n_components(),
            t.euler_characteristic(),
            read.repaired.report.to_string().replace('\n', "\n  ")
        );
    }
    Ok(())
}
