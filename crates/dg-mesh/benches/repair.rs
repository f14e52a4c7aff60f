//! Repair on the pathological shapes of issue 11: the valence-4000 fan (as a clean mesh and as
//! an unwelded soup), a convex 300k-gon (strip triangulation) and a non-convex one (refused),
//! a sphere soup of 1.3M triangles, the teapot and the rocker arm unwelded. Group
//! `repair_one_thread` repeats the cases that weld with `Parallelism::Sequential`, beside
//! `repair` (the default: the exact weld on the rayon pool).

use criterion::measurement::WallTime;
use criterion::{
    BatchSize, BenchmarkGroup, BenchmarkId, Criterion, criterion_group, criterion_main,
};
use dg_core::{Parallelism, Vector3};
use dg_mesh::generators;
use dg_mesh::io::read_polygon_soup;
use dg_mesh::{PolygonSoup, RepairOptions, repair};
use std::hint::black_box;
use std::time::Duration;

fn disk_fan(m: usize) -> PolygonSoup<f64> {
    let mut p = vec![Vector3::new(0.0, 0.0, 0.0)];
    p.extend((0..m).map(|k| {
        let t = std::f64::consts::TAU * k as f64 / m as f64;
        Vector3::new(t.cos(), t.sin(), 0.0)
    }));
    let faces: Vec<[u32; 3]> = (0..m as u32)
        .map(|k| [0, 1 + k, 1 + (k + 1) % m as u32])
        .collect();
    PolygonSoup::from_triangles(p, &faces)
}

/// Every triangle with its own three vertices.
fn unwelded(soup: &PolygonSoup<f64>) -> PolygonSoup<f64> {
    let mut p = Vec::new();
    let mut t = Vec::new();
    for poly in soup.polygons() {
        let base = p.len() as u32;
        p.extend(poly.iter().map(|&i| soup.positions()[i as usize]));
        t.push([base, base + 1, base + 2]);
    }
    PolygonSoup::from_triangles(p, &t)
}

fn polygon(n: usize, star: bool) -> PolygonSoup<f64> {
    let p = (0..n)
        .map(|k| {
            let t = std::f64::consts::TAU * k as f64 / n as f64;
            let r = if star && k % 2 == 1 { 0.9 } else { 1.0 };
            Vector3::new(r * t.cos(), r * t.sin(), 0.0)
        })
        .collect();
    let mut soup = PolygonSoup::new(p);
    soup.push_polygon(&(0..n as u32).collect::<Vec<_>>());
    soup
}

fn bench_repair(c: &mut Criterion) {
    let mut group = c.benchmark_group("repair");
    group
        .sample_size(10)
        .measurement_time(Duration::from_secs(5));
    let options = RepairOptions::default();
    let fan = disk_fan(4000);
    let sphere = generators::icosphere::<f64>(8, 1.0).unwrap();
    let sphere_soup = unwelded(&PolygonSoup::from_triangles(
        sphere.positions().to_vec(),
        sphere.faces(),
    ));
    let teapot = read_polygon_soup::<f64>(dg_testdata::path("real/teapot.obj"))
        .unwrap()
        .soup;
    let rocker = read_polygon_soup::<f64>(dg_testdata::path("real/rocker-arm.obj"))
        .unwrap()
        .soup;
    let cases: Vec<(&str, usize, PolygonSoup<f64>)> = vec![
        ("fan_4000/clean", 4000, fan.clone()),
        ("fan_4000/unwelded", 4000, unwelded(&fan)),
        ("polygon_300k/convex", 300_000, polygon(300_000, false)),
        ("polygon_300k/star_refused", 300_000, polygon(300_000, true)),
        ("sphere_soup", sphere.n_faces(), sphere_soup),
        ("teapot", teapot.n_polygons(), teapot),
        (
            "rocker_arm/unwelded",
            rocker.n_polygons(),
            unwelded(&rocker),
        ),
    ];
    let run = |group: &mut BenchmarkGroup<'_, WallTime>,
               (name, n, soup): &(&str, usize, PolygonSoup<f64>),
               options: &RepairOptions| {
        group.bench_function(BenchmarkId::new(*name, n), |b| {
            b.iter_batched(
                || soup.clone(),
                |s| black_box(repair(s, options).map(|r| r.mesh.n_faces())),
                BatchSize::LargeInput,
            )
        });
    };
    for case in &cases {
        run(&mut group, case, &options);
    }
    group.finish();
    // The cases that weld, on the calling thread.
    let mut group = c.benchmark_group("repair_one_thread");
    group
        .sample_size(10)
        .measurement_time(Duration::from_secs(5));
    let one_thread = options.with_parallelism(Parallelism::Sequential);
    for case in cases
        .iter()
        .filter(|c| c.0.contains("unwelded") || c.0 == "sphere_soup" || c.0 == "teapot")
    {
        run(&mut group, case, &one_thread);
    }
    group.finish();
}

criterion_group!(benches, bench_repair);
criterion_main!(benches);
