//! Continuity across edges and at vertices: evaluated from either incident face, the blended
//! normal, K, H, gradient and Laplacian agree to round-off; the piecewise-linear gradient jumps.

use crate::real_tests;
use crate::support::{Setup, tol, v64};
use dg_core::{AmbientField, Polynomial3, Real, Vector3, lit, to_f64};
use dg_mesh::generators::{self, Jitter};
use dg_mesh::{FaceId, SurfacePoint, TriMesh, VertexId};
use mesh_blend::{Method, PointEvaluation, SurfaceEvaluator};

fn field_of<T: Real>() -> Polynomial3<T> {
    // A degree-3 harmonic plus a z term: not reproduced exactly by the fit, so nothing is
    // trivially continuous.
    let (re, _) = Polynomial3::<T>::harmonic_re_im(3);
    let mut terms = re.terms;
    terms.push((lit(0.7), [0, 0, 1]));
    terms.push((lit(0.4), [1, 1, 0]));
    Polynomial3::new(terms)
}

struct Worst {
    position: f64,
    normal: f64,
    k: f64,
    h: f64,
    gradient: f64,
    laplacian: f64,
}

fn compare<T: Real>(a: &PointEvaluation<T>, b: &PointEvaluation<T>, w: &mut Worst) {
    let rel = |x: f64, y: f64| (x - y).abs() / x.abs().max(y.abs()).max(1.0);
    w.position = w
        .position
        .max((v64(&a.geometry.position) - v64(&b.geometry.position)).norm());
    w.normal = w
        .normal
        .max((v64(&a.geometry.normal) - v64(&b.geometry.normal)).norm());
    let (ca, cb) = (&a.geometry.curvature, &b.geometry.curvature);
    w.k = w.k.max(rel(to_f64(ca.gaussian), to_f64(cb.gaussian)));
    w.h = w.h.max(rel(to_f64(ca.mean), to_f64(cb.mean)));
    let (fa, fb) = (&a.fields[0], &b.fields[0]);
    let gscale = v64(&fa.gradient).norm().max(1.0);
    w.gradient = w
        .gradient
        .max((v64(&fa.gradient) - v64(&fb.gradient)).norm() / gscale);
    w.laplacian = w
        .laplacian
        .max(rel(to_f64(fa.laplacian), to_f64(fb.laplacian)));
}

fn edges_and_vertices_are_continuous<T: Real>() {
    let mesh = generators::icosphere_with::<T>(2, lit(1.0), &Jitter::new(0.3, 17)).unwrap();
    for preset in mesh_fit::FitPreset::ALL {
        continuity_of(mesh.clone(), preset);
    }
}

/// Continuity of one preset's blend (its patches and corner domains).
fn continuity_of<T: Real>(mesh: TriMesh<T>, preset: mesh_fit::FitPreset) {
    let setup = Setup::with_preset(mesh, preset);
    let eval: SurfaceEvaluator<'_, T> = setup.evaluator(Method::Smooth);
    let poly = field_of::<T>();
    let field = setup.fit_values(|p| poly.value(p));
    let topo = setup.mesh.topology();
    let mut worst = Worst {
        position: 0.0,
        normal: 0.0,
        k: 0.0,
        h: 0.0,
        gradient: 0.0,
        laplacian: 0.0,
    };
    let mut pl_jump = 0f64;
    let values: Vec<T> = field.iter().map(|f| f.value).collect();
    let mut n_edges = 0;
    for f in 0..setup.mesh.n_faces() as u32 {
        let f = FaceId(f);
        for k in 0..3 {
            let Some((g, kk)) = topo.across_edge(f, k) else {
                continue;
            };
            if g.0 < f.0 {
                continue;
            }
            n_edges += 1;
            for lambda in [0.13, 0.5, 0.77] {
                let mut bf = [T::zero(); 3];
                bf[k] = lit(lambda);
                bf[(k + 1) % 3] = lit(1.0 - lambda);
                let mut bg = [T::zero(); 3];
                bg[(kk + 1) % 3] = lit(lambda);
                bg[kk] = lit(1.0 - lambda);
                let a = eval
                    .evaluate(&SurfacePoint { face: f, bary: bf }, &[&field])
                    .unwrap();
                let b = eval
                    .evaluate(&SurfacePoint { face: g, bary: bg }, &[&field])
                    .unwrap();
                compare(&a, &b, &mut worst);
            }
            let ga = mesh_blend::piecewise_linear_gradient(&setup.mesh, f, &values).unwrap();
            let gb = mesh_blend::piecewise_linear_gradient(&setup.mesh, g, &values).unwrap();
            pl_jump = pl_jump.max((v64(&ga) - v64(&gb)).norm() / v64(&ga).norm().max(1.0));
        }
    }
    assert_eq!(n_edges, topo.n_edges());
    // Vertices: every incident face gives the same values.
    for v in 0..setup.mesh.n_vertices() as u32 {
        let v = VertexId(v);
        let mut first: Option<PointEvaluation<T>> = None;
        for &f in topo.vertex_faces(v) {
            let mut bary = [T::zero(); 3];
            let c = setup
                .mesh
                .face_vertices(f)
                .iter()
                .position(|&w| w == v)
                .unwrap();
            bary[c] = T::one();
            let e = eval
                .evaluate(&SurfacePoint { face: f, bary }, &[&field])
                .unwrap();
            // At a vertex the blended point is the vertex itself.
            assert_eq!(e.geometry.position, setup.mesh.position(v));
            match &first {
                None => first = Some(e),
                Some(a) => compare(a, &e, &mut worst),
            }
        }
    }
    let t = tol::roundoff::<T>();
    println!(
        "{}: max jumps position {:.1e} normal {:.1e} K {:.1e} H {:.1e} grad {:.1e} lap {:.1e}; piecewise-linear gradient jump {:.2e}",
        std::any::type_name::<T>(),
        worst.position,
        worst.normal,
        worst.k,
        worst.h,
        worst.gradient,
        worst.laplacian,
        pl_jump
    );
    for (name, x) in [
        ("position", worst.position),
        ("normal", worst.normal),
        ("K", worst.k),
        ("H", worst.h),
        ("gradient", worst.gradient),
        ("laplacian", worst.laplacian),
    ] {
        assert!(x <= t, "{name} jumps by {x:e} > {t:e}");
    }
    // The baseline's per-face gradient is discontinuous: its jump is first order in h (the
    // field has O(1) second derivatives), far above round-off.
    assert!(
        pl_jump > 0.1 * setup.h(),
        "piecewise-linear gradient jump only {pl_jump:e}"
    );
    let _ = Vector3::<T>::zeros();
}

real_tests!(edges_and_vertices_are_continuous);
