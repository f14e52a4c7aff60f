//! Self-contained properties of exact polyhedral distances, for f32 and f64.

macro_rules! property_tests {
    ($t:ty, $m:ident) => {
        mod $m {
            use crate::common::*;
            use dg_core::{Vector3, lit, to_f64};
            use dg_geodesic::{GeodesicOptions, GeodesicSolver, GeodesicSource, GeodesicStats};
            use dg_mesh::generators::{
                Jitter, icosphere_with, planar_delaunay, prism_with, torus_with,
            };
            use dg_mesh::{FaceId, SurfacePoint, TriMesh, VertexId};

            type T = $t;

            fn vsrc(v: usize) -> GeodesicSource<T> {
                GeodesicSource::Vertex(VertexId(v as u32))
            }

            fn solve(mesh: &TriMesh<T>, s: &[GeodesicSource<T>]) -> Vec<f64> {
                as_f64(&GeodesicSolver::new(mesh).distances(s).expect("solve"))
            }

            fn point_of(mesh: &TriMesh<T>, p: &SurfacePoint<T>) -> Vector3<f64> {
                let x = p.position(mesh);
                Vector3::new(to_f64(x.x), to_f64(x.y), to_f64(x.z))
            }

            fn pos(mesh: &TriMesh<T>, v: usize) -> Vector3<f64> {
                let x = mesh.positions()[v];
                Vector3::new(to_f64(x.x), to_f64(x.y), to_f64(x.z))
            }

            fn nearest_vertex(mesh: &TriMesh<T>, q: Vector3<f64>) -> usize {
                (0..mesh.n_vertices())
                    .min_by(|&a, &b| {
                        (pos(mesh, a) - q)
                            .norm()
                            .total_cmp(&(pos(mesh, b) - q).norm())
                    })
                    .unwrap()
            }

            /// Deterministic barycentric samples (a small xorshift).
            fn samples(n: usize, n_faces: usize, seed: u64) -> Vec<(usize, [T; 3])> {
                let mut s = seed.max(1);
                let mut next = move || {
                    s ^= s << 13;
                    s ^= s >> 7;
                    s ^= s << 17;
                    (s >> 11) as f64 / (1u64 << 53) as f64
                };
                (0..n)
                    .map(|_| {
                        let f = ((next() * n_faces as f64) as usize).min(n_faces - 1);
                        let (a, b) = (next(), next());
                        let (a, b) = if a + b > 1.0 {
                            (1.0 - a, 1.0 - b)
                        } else {
                            (a, b)
                        };
                        (f, [lit::<T>(1.0 - a - b), lit(a), lit(b)])
                    })
                    .collect()
            }

            fn plane() -> TriMesh<T> {
                planar_delaunay::<T>(300, 11, lit(1.0), lit(0.7)).expect("plane")
            }

            fn bumpy_torus() -> TriMesh<T> {
                torus_with::<T>(lit(1.0), lit(0.4), 24, 10, &Jitter::new(0.3, 5)).expect("torus")
            }

            #[test]
            fn plane_with_convex_boundary_gives_euclidean_distance() {
                let mesh = plane();
                let diag = diagonal(&mesh);
                for q in [Vector3::new(0.5, 0.35, 0.0), Vector3::new(0.0, 0.0, 0.0)] {
                    let s = nearest_vertex(&mesh, q);
                    let d = solve(&mesh, &[vsrc(s)]);
                    let exact: Vec<f64> = (0..mesh.n_vertices())
                        .map(|v| (pos(&mesh, v) - pos(&mesh, s)).norm())
                        .collect();
                    let err = max_abs_diff(&d, &exact);
                    assert!(err <= tol::exact::<T>(diag), "plane error {err:e}");
                }
            }

            #[test]
            fn face_point_sources_on_the_plane() {
                let mesh = plane();
                let diag = diagonal(&mesh);
                let solver = GeodesicSolver::new(&mesh);
                // Inside a face, on an edge, at a corner.
                for bary in [[0.2, 0.3, 0.5], [0.5, 0.5, 0.0], [0.0, 1.0, 0.0]] {
                    let p = SurfacePoint {
                        face: FaceId(17),
                        bary: bary.map(lit::<T>),
                    };
                    let x = point_of(&mesh, &p);
                    let d = as_f64(&solver.distances(&[GeodesicSource::Point(p)]).unwrap());
                    let exact: Vec<f64> = (0..mesh.n_vertices())
                        .map(|v| (pos(&mesh, v) - x).norm())
                        .collect();
                    let err = max_abs_diff(&d, &exact);
                    assert!(err <= tol::exact::<T>(diag), "bary {bary:?}: error {err:e}");
                }
                // A corner point is the vertex source.
                let corner = SurfacePoint {
                    face: FaceId(17),
                    bary: [lit::<T>(0.0), lit(0.0), lit(1.0)],
                };
                let v = mesh.faces()[17][2] as usize;
                let a = as_f64(&solver.distances(&[GeodesicSource::Point(corner)]).unwrap());
                let b = solve(&mesh, &[vsrc(v)]);
                assert!(max_abs_diff(&a, &b) <= tol::exact::<T>(diag));
            }

            #[test]
            fn distance_inside_faces_is_euclidean_on_the_plane() {
                let mesh = plane();
                let diag = diagonal(&mesh);
                let s = nearest_vertex(&mesh, Vector3::new(0.3, 0.2, 0.0));
                let options = GeodesicOptions::default().with_keep_windows(true);
                let field = GeodesicSolver::new(&mesh)
                    .solve(&[vsrc(s)], &options)
                    .unwrap();
                for (f, bary) in samples(300, mesh.n_faces(), 3) {
                    let p = SurfacePoint {
                        face: FaceId(f as u32),
                        bary,
                    };
                    let got = to_f64(field.distance_at(&p).unwrap());
                    let exact = (point_of(&mesh, &p) - pos(&mesh, s)).norm();
                    assert!(
                        (got - exact).abs() <= tol::exact::<T>(diag),
                        "face {f}: {got} vs {exact}"
                    );
                }
            }

            #[test]
            fn prism_lateral_surface_gives_unrolled_strip_distance() {
                let n = 12usize;
                let mesh = prism_with::<T>(n, lit(1.0), lit(2.0), 9, &Jitter::new(0.3, 2)).unwrap();
                let diag = diagonal(&mesh);
                let side = 2.0 * (std::f64::consts::PI / n as f64).sin();
                let perimeter = side * n as f64;
                let strip = |v: usize| {
                    let x = pos(&mesh, v);
                    let k = (x.y.atan2(x.x) / (std::f64::consts::TAU / n as f64)).round();
                    ((k.rem_euclid(n as f64)) * side, x.z)
                };
                for s in [0usize, 40, 77] {
                    let d = solve(&mesh, &[vsrc(s)]);
                    let (us, zs) = strip(s);
                    let exact: Vec<f64> = (0..mesh.n_vertices())
                        .map(|v| {
                            let (u, z) = strip(v);
                            let du = (u - us).rem_euclid(perimeter);
                            let du = du.min(perimeter - du);
                            (du * du + (z - zs) * (z - zs)).sqrt()
                        })
                        .collect();
                    let err = max_abs_diff(&d, &exact);
                    assert!(
                        err <= tol::exact::<T>(diag),
                        "prism source {s}: error {err:e}"
                    );
                }
            }

            #[test]
            fn symmetry_and_triangle_inequality() {
                let mesh = bumpy_torus();
                let diag = diagonal(&mesh);
                let picks = [0usize, 37, 101, 180];
                let fields: Vec<Vec<f64>> =
                    picks.iter().map(|&s| solve(&mesh, &[vsrc(s)])).collect();
                for (i, &a) in picks.iter().enumerate() {
                    for (j, &b) in picks.iter().enumerate() {
                        let (dab, dba) = (fields[i][b], fields[j][a]);
                        assert!(
                            (dab - dba).abs() <= tol::exact::<T>(diag),
                            "d({a},{b}) = {dab} != {dba}"
                        );
                        for c in 0..mesh.n_vertices() {
                            assert!(
                                fields[i][c] <= fields[i][b] + fields[j][c] + tol::exact::<T>(diag),
                                "triangle inequality at {a}, {b}, {c}"
                            );
                        }
                    }
                }
            }

            #[test]
            fn bounded_by_euclidean_and_edge_paths() {
                for mesh in [
                    bumpy_torus(),
                    icosphere_with::<T>(2, lit(1.0), &Jitter::new(0.3, 9)).unwrap(),
                ] {
                    let diag = diagonal(&mesh);
                    let d = solve(&mesh, &[vsrc(3)]);
                    let dij = dijkstra(&mesh, 3);
                    let mut strictly_shorter = 0;
                    for v in 0..mesh.n_vertices() {
                        let e = (pos(&mesh, v) - pos(&mesh, 3)).norm();
                        assert!(e <= d[v] + tol::exact::<T>(diag), "below euclidean at {v}");
                        assert!(
                            d[v] <= dij[v] + tol::exact::<T>(diag),
                            "above dijkstra at {v}"
                        );
                        if d[v] < dij[v] - 1e-3 * diag {
                            strictly_shorter += 1;
                        }
                    }
                    // Straight paths across faces beat edge paths on most vertices.
                    assert!(strictly_shorter > mesh.n_vertices() / 2);
                }
            }

            #[test]
            fn invariant_under_rigid_motion_and_scale() {
                let mesh = bumpy_torus();
                let diag = diagonal(&mesh);
                let d = solve(&mesh, &[vsrc(5)]);
                let scale = 2.5;
                let rot = nalgebra::Rotation3::from_euler_angles(0.3, -1.1, 2.0);
                let shift = Vector3::new(1.0, -2.0, 0.5);
                let moved: Vec<Vector3<f64>> = (0..mesh.n_vertices())
                    .map(|v| rot * pos(&mesh, v) * scale + shift)
                    .collect();
                let mesh2 = mesh_as::<T>(&moved, mesh.faces());
                let d2 = solve(&mesh2, &[vsrc(5)]);
                let scaled: Vec<f64> = d.iter().map(|x| x * scale).collect();
                let err = max_abs_diff(&d2, &scaled);
                // Moving the vertices rounds them in T: a few ulps of the coordinates.
                assert!(
                    err <= tol::exact::<T>(scale * diag),
                    "rigid motion / scale: {err:e}"
                );
            }

            #[test]
            fn several_sources_give_the_minimum() {
                let mesh = bumpy_torus();
                let diag = diagonal(&mesh);
                let picks = [2usize, 90, 150];
                let multi = solve(&mesh, &picks.map(vsrc));
                let singles: Vec<Vec<f64>> =
                    picks.iter().map(|&s| solve(&mesh, &[vsrc(s)])).collect();
                let min: Vec<f64> = (0..mesh.n_vertices())
                    .map(|v| singles.iter().map(|d| d[v]).fold(f64::INFINITY, f64::min))
                    .collect();
                assert!(max_abs_diff(&multi, &min) <= tol::exact::<T>(diag));
            }

            #[test]
            fn max_distance_stops_early_and_agrees_below_the_cap() {
                let mesh = bumpy_torus();
                let diag = diagonal(&mesh);
                let solver = GeodesicSolver::new(&mesh);
                let full = solver
                    .solve(&[vsrc(7)], &GeodesicOptions::default())
                    .unwrap();
                let mut sorted = as_f64(full.distances());
                sorted.sort_by(f64::total_cmp);
                let cap = sorted[sorted.len() / 3];
                let options = GeodesicOptions::default().with_max_distance(lit::<T>(cap));
                let capped = solver.solve(&[vsrc(7)], &options).unwrap();
                let (a, b) = (as_f64(full.distances()), as_f64(capped.distances()));
                for v in 0..a.len() {
                    if a[v] <= cap - tol::exact::<T>(diag) {
                        assert!((a[v] - b[v]).abs() <= tol::exact::<T>(diag), "vertex {v}");
                    } else if a[v] > cap + tol::exact::<T>(diag) {
                        assert!(b[v].is_infinite(), "vertex {v} beyond the cap");
                    }
                }
                let (sf, sc): (GeodesicStats, GeodesicStats) = (full.stats(), capped.stats());
                assert!(
                    sc.windows_created < sf.windows_created / 2,
                    "{sc:?} vs {sf:?}"
                );
            }

            #[test]
            fn parallel_queries_equal_sequential_ones() {
                let mesh = bumpy_torus();
                let solver = GeodesicSolver::new(&mesh);
                let queries: Vec<Vec<GeodesicSource<T>>> = [0usize, 50, 120, 200]
                    .iter()
                    .map(|&v| vec![vsrc(v)])
                    .collect();
                let options = GeodesicOptions::default();
                let par = solver.solve_many(&queries, &options);
                let seq_all =
                    solver.solve_many_with(&queries, &options, dg_core::Parallelism::Sequential);
                // A solver built sequentially is the same solver.
                let solver_seq = GeodesicSolver::new_with(&mesh, dg_core::Parallelism::Sequential);
                for ((q, r), s) in queries.iter().zip(&par).zip(&seq_all) {
                    let seq = solver.solve(q, &options).unwrap();
                    assert_eq!(r.as_ref().unwrap().distances(), seq.distances());
                    assert_eq!(s.as_ref().unwrap().distances(), seq.distances());
                    let other = solver_seq.solve(q, &options).unwrap();
                    assert_eq!(other.distances(), seq.distances());
                }
            }

            #[test]
            fn other_components_are_unreachable() {
                let a = icosphere_with::<T>(1, lit(1.0), &Jitter::none()).unwrap();
                let mut p: Vec<Vector3<T>> = a.positions().to_vec();
                let n = p.len() as u32;
                p.extend(
                    a.positions()
                        .iter()
                        .map(|x| x + Vector3::new(lit::<T>(5.0), lit(0.0), lit(0.0))),
                );
                let mut f = a.faces().to_vec();
                f.extend(a.faces().iter().map(|t| t.map(|i| i + n)));
                let mesh = TriMesh::try_new(p, f).unwrap();
                let d = solve(&mesh, &[vsrc(0)]);
                assert!(d[..n as usize].iter().all(|x| x.is_finite()));
                assert!(d[n as usize..].iter().all(|x| x.is_infinite() && *x > 0.0));
            }

            #[test]
            fn degenerate_and_obtuse_triangles_give_no_nan() {
                // A square with a zero-area face (1, 4, 0) along its bottom edge and a very
                // obtuse neighbour; the domain is convex, so distances are Euclidean.
                let p: Vec<Vector3<f64>> = [
                    [0.0, 0.0],
                    [1.0, 0.0],
                    [1.0, 1.0],
                    [0.0, 1.0],
                    [0.5, 0.0],
                    [0.5, 1e-4],
                ]
                .iter()
                .map(|q| Vector3::new(q[0], q[1], 0.0))
                .collect();
                let f = vec![
                    [1, 4, 0],
                    [0, 4, 5],
                    [4, 1, 5],
                    [1, 2, 5],
                    [5, 2, 3],
                    [0, 5, 3],
                ];
                let mesh = mesh_as::<T>(&p, &f);
                for s in 0..mesh.n_vertices() {
                    let d = solve(&mesh, &[vsrc(s)]);
                    for v in 0..mesh.n_vertices() {
                        let exact = (pos(&mesh, v) - pos(&mesh, s)).norm();
                        assert!(
                            (d[v] - exact).abs() <= tol::exact::<T>(2.0),
                            "{s}->{v}: {} vs {exact}",
                            d[v]
                        );
                    }
                }
            }

            #[test]
            fn distance_is_one_lipschitz_along_edges() {
                // The distance field is 1-Lipschitz along edges: |d(a) - d(b)| <= |ab|.
                let mesh = bumpy_torus();
                let diag = diagonal(&mesh);
                let d = solve(&mesh, &[vsrc(11)]);
                for t in mesh.faces() {
                    for i in 0..3 {
                        let (a, b) = (t[i] as usize, t[(i + 1) % 3] as usize);
                        let l = (pos(&mesh, a) - pos(&mesh, b)).norm();
                        assert!((d[a] - d[b]).abs() <= l + tol::exact::<T>(diag));
                    }
                }
            }
        }
    };
}

property_tests!(f64, f64_tests);
property_tests!(f32, f32_tests);
