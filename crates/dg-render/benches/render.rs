//! Criterion benchmarks of dg-render: a 1024×768 picture of a sphere of about 150 000
//! triangles (the size `dg render` tessellates to), flat and smooth shading, with values.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use dg_render::{Normals, RenderOptions, Scene, Values, render};

/// A latitude–longitude unit sphere with `rings × segments` quads split in two.
fn sphere(rings: usize, segments: usize) -> (Vec<[f64; 3]>, Vec<[u32; 3]>) {
    let mut positions = Vec::new();
    for i in 0..=rings {
        let theta = std::f64::consts::PI * i as f64 / rings as f64;
        for j in 0..segments {
            let phi = std::f64::consts::TAU * j as f64 / segments as f64;
            positions.push([
                theta.sin() * phi.cos(),
                theta.sin() * phi.sin(),
                theta.cos(),
            ]);
        }
    }
    let id = |i: usize, j: usize| (i * segments + j % segments) as u32;
    let mut triangles = Vec::new();
    for i in 0..rings {
        for j in 0..segments {
            triangles.push([id(i, j), id(i + 1, j), id(i + 1, j + 1)]);
            triangles.push([id(i, j), id(i + 1, j + 1), id(i, j + 1)]);
        }
    }
    (positions, triangles)
}

fn bench(c: &mut Criterion) {
    let (positions, triangles) = sphere(200, 375);
    let values: Vec<f64> = positions.iter().map(|p| p[0] * p[2]).collect();
    let options = RenderOptions::default().with_isolines(10);
    let scene = Scene::new(&positions, &triangles).with_values(Values::PerVertex(&values));
    let name = format!("render/sphere/{}", triangles.len());
    let mut group = c.benchmark_group(name);
    group.sample_size(10);
    group.bench_function("flat", |b| {
        b.iter(|| render(black_box(&scene), &options).unwrap())
    });
    let smooth = scene.with_normals(Normals::PerVertex(&positions));
    group.bench_function("smooth", |b| {
        b.iter(|| render(black_box(&smooth), &options).unwrap())
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
