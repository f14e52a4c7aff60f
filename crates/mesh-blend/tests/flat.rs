//! Flat exactness: on planar meshes every quadratic field is reproduced exactly by the blended
//! operators of every fit preset (value, gradient, Hessian, Laplacian; K = H = 0), and by the linear baseline for
//! everything but the value.

use crate::real_tests;
use crate::support::{Setup, points_in_faces, tol};
use dg_core::{Matrix3, QuadraticField, Real, Vector3, lit, to_f64};
use dg_mesh::generators::{self, Jitter};
use dg_mesh::{FaceId, TriMesh, VertexId};
use mesh_blend::Method;

/// `f = a + b x + c y + d x² + e xy + g y²`.
struct Quadratic([f64; 6]);

impl Quadratic {
    fn value(&self, p: &Vector3<f64>) -> f64 {
        let [a, b, c, d, e, g] = self.0;
        a + b * p.x + c * p.y + d * p.x * p.x + e * p.x * p.y + g * p.y * p.y
    }
    fn gradient(&self, p: &Vector3<f64>) -> Vector3<f64> {
        let [_, b, c, d, e, g] = self.0;
        Vector3::new(
            b + 2.0 * d * p.x + e * p.y,
            c + e * p.x + 2.0 * g * p.y,
            0.0,
        )
    }
    fn hessian(&self) -> Matrix3<f64> {
        let [_, _, _, d, e, g] = self.0;
        Matrix3::new(2.0 * d, e, 0.0, e, 2.0 * g, 0.0, 0.0, 0.0, 0.0)
    }
}

fn interior_faces<T: Real>(mesh: &TriMesh<T>) -> Vec<FaceId> {
    let topo = mesh.topology();
    (0..mesh.n_faces() as u32)
        .map(FaceId)
        .filter(|&f| {
            mesh.face_vertices(f)
                .iter()
                .all(|&v| !topo.is_boundary_vertex(v))
        })
        .collect()
}

/// Every preset (its patches and domains: tangent-plane jets and log-map quadrics).
fn check_flat<T: Real>(mesh: TriMesh<T>, method: Method) {
    for preset in mesh_fit::FitPreset::ALL {
        check_flat_preset(mesh.clone(), method, preset);
    }
}

fn check_flat_preset<T: Real>(mesh: TriMesh<T>, method: Method, preset: mesh_fit::FitPreset) {
    let setup = Setup::with_preset(mesh, preset);
    let eval = setup.evaluator(method);
    let h = setup.h();
    let q = Quadratic([0.3, -1.2, 0.7, 0.9, -1.4, 0.6]);
    let field =
        setup.fit_values(|p| lit(q.value(&Vector3::new(to_f64(p.x), to_f64(p.y), to_f64(p.z)))));
    // Faces whose corners were fitted with full rank (the model class is determined there;
    // the paper's 1-ring is rank-deficient at valence 3 and 4).
    let full_rank = |v: VertexId| setup.fit.report(v).as_ref().is_ok_and(|r| r.is_full_rank());
    let faces: Vec<FaceId> = interior_faces(&setup.mesh)
        .into_iter()
        .filter(|&f| setup.mesh.face_vertices(f).iter().all(|&v| full_rank(v)))
        .collect();
    assert!(faces.len() > 20, "too few interior faces ({preset})");
    let points = points_in_faces::<T>(&faces, 3, 11);
    let (mut e_val, mut e_grad, mut e_hess, mut e_lap, mut e_curv) = (0f64, 0f64, 0f64, 0f64, 0f64);
    for p in &points {
        let frame = eval.frame(p).expect("flat patch is regular");
        let g = frame.geometry().expect("geometry");
        let f = frame.field(&field).expect("field");
        let x = crate::support::v64(&p.position(&setup.mesh));
        if method == Method::Smooth {
            e_val = e_val.max((to_f64(f.value) - q.value(&x)).abs());
            assert!((crate::support::v64(&g.position) - x).norm() <= tol::roundoff::<T>());
        }
        e_grad = e_grad.max((crate::support::v64(&f.gradient) - q.gradient(&x)).norm());
        // Hessian components in the triangle frame.
        let tf = match &frame {
            mesh_blend::PointFrame::Smooth(b) => *b.triangle_frame(),
            mesh_blend::PointFrame::Linear(l) => *l.triangle_frame(),
        };
        let (s, t) = (
            crate::support::v64(&tf.s_axis),
            crate::support::v64(&tf.t_axis),
        );
        let hq = q.hessian();
        let want = [s.dot(&(hq * s)), s.dot(&(hq * t)), t.dot(&(hq * t))];
        let got = [f.hessian[(0, 0)], f.hessian[(0, 1)], f.hessian[(1, 1)]].map(to_f64);
        for k in 0..3 {
            e_hess = e_hess.max((got[k] - want[k]).abs());
        }
        e_lap = e_lap.max((to_f64(f.laplacian) - hq.trace()).abs());
        e_curv = e_curv
            .max(to_f64(g.curvature.gaussian).abs())
            .max(to_f64(g.curvature.mean).abs());
        assert!((crate::support::v64(&g.normal) - Vector3::z()).norm() <= tol::roundoff::<T>());
    }
    println!(
        "{preset} {method:?} {}: h = {h:.3}, max errors value {e_val:.2e} grad {e_grad:.2e} hess {e_hess:.2e} lap {e_lap:.2e} K,H {e_curv:.2e}",
        std::any::type_name::<T>()
    );
    assert!(
        e_val <= tol::roundoff::<T>(),
        "value error {e_val:e} ({preset})"
    );
    assert!(
        e_grad <= tol::derivative::<T>(1, h),
        "gradient error {e_grad:e} ({preset})"
    );
    assert!(
        e_hess <= tol::derivative::<T>(2, h),
        "Hessian error {e_hess:e} ({preset})"
    );
    assert!(
        e_lap <= tol::derivative::<T>(2, h),
        "Laplacian error {e_lap:e} ({preset})"
    );
    assert!(
        e_curv <= tol::derivative::<T>(2, h),
        "curvature {e_curv:e} ({preset})"
    );
}

fn flat_delaunay_smooth<T: Real>() {
    let mesh = generators::planar_delaunay::<T>(150, 3, lit(1.0), lit(1.0)).unwrap();
    check_flat(mesh, Method::Smooth);
}

fn flat_jittered_grid_smooth<T: Real>() {
    let mesh = generators::planar_grid_with::<T>(13, 11, lit(1.3), lit(1.0), &Jitter::new(0.3, 5))
        .unwrap();
    check_flat(mesh, Method::Smooth);
}

fn flat_delaunay_linear<T: Real>() {
    let mesh = generators::planar_delaunay::<T>(150, 4, lit(1.0), lit(1.0)).unwrap();
    check_flat(mesh, Method::Linear);
}

/// Hand-made exact vertex quadrics (no fit involved): the plane and the quadratic field
/// expanded about each vertex in its own polar frame. Needs only the polar coordinates.
fn flat_hand_made_quadrics<T: Real>() {
    use dg_core::Quadric;
    use dg_mesh::polar::PolarCoordinates;
    let mesh = generators::planar_delaunay::<T>(80, 9, lit(1.0), lit(1.0)).unwrap();
    let polar = PolarCoordinates::compute(&mesh);
    let corners = mesh_blend::FaceCorners::from_polar(&mesh, &polar).unwrap();
    let q = Quadratic([0.1, 0.4, -0.8, 1.1, 0.5, -0.7]);
    let mut quadrics = Vec::new();
    let mut fields = Vec::new();
    for v in 0..mesh.n_vertices() {
        let v = VertexId(v as u32);
        // Frame of the domain: the first fan neighbour lies on the first axis; a flat interior
        // (or, with σ = 1, boundary) star is an isometry, so the axes are e1 = (x_f0 − x_v)/r
        // and e2 = z × e1.
        let x = crate::support::v64(&mesh.position(v));
        let (w, u) = polar.one_ring(v)[0];
        let e1 = (crate::support::v64(&mesh.position(w)) - x) / to_f64(u.x);
        let e2 = Vector3::z().cross(&e1);
        let c = |a: Vector3<f64>| Vector3::new(lit::<T>(a.x), lit(a.y), lit(a.z));
        quadrics.push(Quadric::new([
            c(x),
            c(e1),
            c(e2),
            Vector3::zeros(),
            Vector3::zeros(),
            Vector3::zeros(),
        ]));
        let g = q.gradient(&x);
        let hq = q.hessian();
        fields.push(QuadraticField::new(
            [
                q.value(&x),
                g.dot(&e1),
                g.dot(&e2),
                e1.dot(&(hq * e1)) / 2.0,
                e1.dot(&(hq * e2)),
                e2.dot(&(hq * e2)) / 2.0,
            ]
            .map(lit::<T>),
        ));
    }
    let eval =
        mesh_blend::SurfaceEvaluator::try_new(&mesh, &corners, &quadrics, Method::Smooth).unwrap();
    let all: Vec<FaceId> = (0..mesh.n_faces() as u32).map(FaceId).collect();
    let h = to_f64(mesh.mean_edge_length());
    for p in points_in_faces::<T>(&all, 2, 5) {
        let f = eval.frame(&p).unwrap().field(&fields).unwrap();
        let x = crate::support::v64(&p.position(&mesh));
        assert!((to_f64(f.value) - q.value(&x)).abs() <= tol::roundoff::<T>());
        assert!(
            (crate::support::v64(&f.gradient) - q.gradient(&x)).norm()
                <= tol::derivative::<T>(1, h)
        );
        assert!((to_f64(f.laplacian) - q.hessian().trace()).abs() <= tol::derivative::<T>(2, h));
    }
}

real_tests!(
    flat_delaunay_smooth,
    flat_jittered_grid_smooth,
    flat_delaunay_linear,
    flat_hand_made_quadrics
);
