//! The full operator set from one jet: metric data, curvatures, and every field operator.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use dg_core::{
    AmbientField, JetGeometry, LocalParametrization, Polynomial3, Real, Torus, Vector3, lit,
};

fn full_operator_set<T: Real>(c: &mut Criterion, name: &str) {
    let torus = Torus::new(Vector3::zeros(), lit::<T>(1.0), lit(0.4));
    let (re, _) = Polynomial3::<T>::harmonic_re_im(3);
    let jets: Vec<_> = (0..256)
        .map(|k| {
            let (s, t) = (lit::<T>(0.1 * k as f64), lit::<T>(0.37 * k as f64));
            let jet = torus.jet(s, t);
            (jet, re.restrict(&jet))
        })
        .collect();
    c.bench_function(&format!("operators/full/{name}"), |b| {
        let mut k = 0;
        b.iter(|| {
            let (jet, field) = &jets[k % jets.len()];
            k += 1;
            let g = JetGeometry::try_new(black_box(jet)).unwrap();
            black_box((
                g.normal(),
                g.metric(),
                g.curvature(),
                g.field_operators(black_box(field)),
            ))
        })
    });
}

fn benches(c: &mut Criterion) {
    full_operator_set::<f32>(c, "f32");
    full_operator_set::<f64>(c, "f64");
}

criterion_group!(operator_benches, benches);
criterion_main!(operator_benches);
