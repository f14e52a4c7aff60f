//! Parsers of the command's inputs: vertex-value files, sample files, and option values
//! (vertex lists, surface points, view angles, image sizes, value ranges, quantities).

use crate::error::{InputError, snippet};

/// The header of a samples file.
pub const SAMPLES_HEADER: &str = "face,alpha,beta";

/// A point of a mesh face: `(1−α−β)·v0 + α·v1 + β·v2` for the face's vertices in file order.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample {
    /// 0-based face index.
    pub face: u32,
    /// Weight of the face's second vertex.
    pub alpha: f64,
    /// Weight of the face's third vertex.
    pub beta: f64,
}

impl Sample {
    /// Barycentric weights `(1−α−β, α, β)` of the face's vertices.
    pub fn barycentrics(&self) -> [f64; 3] {
        [1.0 - self.alpha - self.beta, self.alpha, self.beta]
    }
}

/// Strips a `#` comment and surrounding white space.
fn content(line: &str) -> &str {
    line.split('#').next().unwrap_or("").trim()
}

fn parse_finite(text: &str, line: usize, expected: &'static str) -> Result<f64, InputError> {
    let v: f64 = text.parse().map_err(|_| InputError::Malformed {
        line,
        expected,
        found: snippet(text),
    })?;
    if v.is_finite() {
        Ok(v)
    } else {
        Err(InputError::NonFinite {
            line,
            found: snippet(text),
        })
    }
}

/// Removes a UTF-8 byte-order mark (as spreadsheet programs write) from the start of a file.
fn strip_bom(text: &str) -> &str {
    text.strip_prefix('\u{feff}').unwrap_or(text)
}

/// Whether `line` is a column name (a header), not a value: it does not parse as a number,
/// starts with a letter or `_`, and is one column (no comma).
fn is_column_name(line: &str) -> bool {
    line.parse::<f64>().is_err()
        && line.starts_with(|c: char| c.is_alphabetic() || c == '_')
        && !line.contains(',')
}

/// Parses a vertex-values file: one number per line in vertex order, optionally after a
/// one-column header line (such as the `distance` that `dg geodesic` writes) and a UTF-8
/// byte-order mark; blank lines and `#` comments are ignored. `inf`, `-inf` and `nan` (any
/// case) are read as such — `dg geodesic` writes `inf` for vertices no source reaches; the
/// operators that need such a value are then NaN, and the commands say so.
///
/// # Errors
/// [`InputError::Malformed`] for a line that is not one number (other than the header),
/// [`InputError::Empty`] if there is no value at all.
///
/// # Example
/// ```
/// let v = dg_cli::input::parse_vertex_values("# height\n0.5\n\n-1e-3  # last\n")?;
/// assert_eq!(v, vec![0.5, -1e-3]);
/// // The output of `dg geodesic`, with a byte-order mark as a spreadsheet would add.
/// let d = dg_cli::input::parse_vertex_values("\u{feff}distance\n0\n1.5\ninf\n")?;
/// assert_eq!(d, vec![0.0, 1.5, f64::INFINITY]);
/// # Ok::<(), dg_cli::InputError>(())
/// ```
pub fn parse_vertex_values(text: &str) -> Result<Vec<f64>, InputError> {
    let mut values = Vec::new();
    let mut first = true;
    for (i, raw) in strip_bom(text).lines().enumerate() {
        let line = content(raw);
        if line.is_empty() {
            continue;
        }
        let is_header = first && is_column_name(line);
        first = false;
        if is_header {
            continue;
        }
        let v: f64 = line.parse().map_err(|_| InputError::Malformed {
            line: i + 1,
            expected: if values.is_empty() {
                "one number (or a one-column header such as `distance`)"
            } else {
                "one number"
            },
            found: snippet(line),
        })?;
        values.push(v);
    }
    if values.is_empty() {
        return Err(InputError::Empty { what: "values" });
    }
    Ok(values)
}

/// The number of values that are not finite (NaN or infinite).
pub fn count_non_finite(values: &[f64]) -> usize {
    values.iter().filter(|v| !v.is_finite()).count()
}

/// Checks that there is one value per vertex.
///
/// # Errors
/// [`InputError::CountMismatch`].
pub fn check_value_count(values: &[f64], n_vertices: usize) -> Result<(), InputError> {
    if values.len() == n_vertices {
        Ok(())
    } else {
        Err(InputError::CountMismatch {
            found: values.len(),
            expected: n_vertices,
        })
    }
}

/// Parses a samples file: the header `face,alpha,beta` (after an optional UTF-8 byte-order
/// mark), then one `face,alpha,beta` row per sample (white space around fields allowed; blank
/// lines and `#` comments ignored). Whether the face exists and the weights are inside it is
/// checked against the mesh by the caller.
///
/// # Errors
/// [`InputError::Empty`] without header, [`InputError::BadHeader`], [`InputError::Malformed`]
/// for a row without three fields or with a bad number, [`InputError::NonFinite`] for an
/// `inf` or `nan` weight (no point of a face has one).
///
/// # Example
/// ```
/// use dg_cli::input::{parse_samples, Sample};
/// let s = parse_samples("face,alpha,beta\n3,0.25,0.5\n")?;
/// assert_eq!(s, vec![Sample { face: 3, alpha: 0.25, beta: 0.5 }]);
/// # Ok::<(), dg_cli::InputError>(())
/// ```
pub fn parse_samples(text: &str) -> Result<Vec<Sample>, InputError> {
    let mut lines = strip_bom(text)
        .lines()
        .enumerate()
        .map(|(i, l)| (i + 1, content(l)))
        .filter(|(_, l)| !l.is_empty());
    let (_, header) = lines.next().ok_or(InputError::Empty { what: "header" })?;
    let fields: Vec<&str> = header.split(',').map(str::trim).collect();
    if fields != ["face", "alpha", "beta"] {
        return Err(InputError::BadHeader {
            expected: SAMPLES_HEADER,
            found: snippet(header),
        });
    }
    let mut samples = Vec::new();
    for (line, row) in lines {
        let fields: Vec<&str> = row.split(',').map(str::trim).collect();
        let [face, alpha, beta] = fields[..] else {
            return Err(InputError::Malformed {
                line,
                expected: "three fields face,alpha,beta",
                found: snippet(row),
            });
        };
        let face: u32 = face.parse().map_err(|_| InputError::Malformed {
            line,
            expected: "a face index (a non-negative integer)",
            found: snippet(face),
        })?;
        let alpha = parse_finite(alpha, line, "a number for alpha")?;
        let beta = parse_finite(beta, line, "a number for beta")?;
        samples.push(Sample { face, alpha, beta });
    }
    Ok(samples)
}

/// Parses a vertex list `V[,V...]` of 0-based vertex indices.
///
/// # Errors
/// [`InputError::BadValue`].
///
/// ```
/// assert_eq!(dg_cli::input::parse_vertex_list("4, 17,0")?, vec![4, 17, 0]);
/// assert!(dg_cli::input::parse_vertex_list("4,,5").is_err());
/// # Ok::<(), dg_cli::InputError>(())
/// ```
pub fn parse_vertex_list(text: &str) -> Result<Vec<u32>, InputError> {
    let bad = || InputError::BadValue {
        expected: "vertex indices V[,V...] (non-negative integers)",
        found: snippet(text),
    };
    text.split(',')
        .map(|t| t.trim().parse::<u32>().map_err(|_| bad()))
        .collect()
}

/// Parses a surface point `F:A:B` (face, α, β) as a [`Sample`].
///
/// # Errors
/// [`InputError::BadValue`] unless there are three `:`-separated fields, an integer face and
/// finite weights.
///
/// ```
/// let p = dg_cli::input::parse_surface_point("12:0.2:0.3")?;
/// assert_eq!((p.face, p.alpha, p.beta), (12, 0.2, 0.3));
/// # Ok::<(), dg_cli::InputError>(())
/// ```
pub fn parse_surface_point(text: &str) -> Result<Sample, InputError> {
    let bad = || InputError::BadValue {
        expected: "a surface point F:A:B (face index, alpha, beta)",
        found: snippet(text),
    };
    let fields: Vec<&str> = text.split(':').map(str::trim).collect();
    let [f, a, b] = fields[..] else {
        return Err(bad());
    };
    let face = f.parse().map_err(|_| bad())?;
    let alpha: f64 = a.parse().map_err(|_| bad())?;
    let beta: f64 = b.parse().map_err(|_| bad())?;
    if !(alpha.is_finite() && beta.is_finite()) {
        return Err(bad());
    }
    Ok(Sample { face, alpha, beta })
}

fn parse_pair(text: &str, sep: char, expected: &'static str) -> Result<(f64, f64), InputError> {
    let bad = || InputError::BadValue {
        expected,
        found: snippet(text),
    };
    let (a, b) = text.split_once(sep).ok_or_else(bad)?;
    let a: f64 = a.trim().parse().map_err(|_| bad())?;
    let b: f64 = b.trim().parse().map_err(|_| bad())?;
    if a.is_finite() && b.is_finite() {
        Ok((a, b))
    } else {
        Err(bad())
    }
}

/// Parses view angles `AZ,EL` in degrees.
///
/// # Errors
/// [`InputError::BadValue`].
///
/// ```
/// assert_eq!(dg_cli::input::parse_view("30,-20")?, (30.0, -20.0));
/// # Ok::<(), dg_cli::InputError>(())
/// ```
pub fn parse_view(text: &str) -> Result<(f64, f64), InputError> {
    parse_pair(text, ',', "AZ,EL (azimuth and elevation in degrees)")
}

/// Parses a value range `LO,HI` with `LO < HI`.
///
/// # Errors
/// [`InputError::BadValue`].
pub fn parse_range(text: &str) -> Result<(f64, f64), InputError> {
    let (lo, hi) = parse_pair(text, ',', "LO,HI (two numbers, LO < HI)")?;
    if lo < hi {
        Ok((lo, hi))
    } else {
        Err(InputError::BadValue {
            expected: "LO,HI (two numbers, LO < HI)",
            found: snippet(text),
        })
    }
}

/// Parses an image size `WxH` (each side 1 to 8192 pixels, at most 4096 × 4096 pixels in all).
///
/// # Errors
/// [`InputError::BadValue`].
///
/// ```
/// assert_eq!(dg_cli::input::parse_size("1024x768")?, (1024, 768));
/// # Ok::<(), dg_cli::InputError>(())
/// ```
pub fn parse_size(text: &str) -> Result<(u32, u32), InputError> {
    let bad = || InputError::BadValue {
        expected: "WxH in pixels, e.g. 1024x768 (each side 1..=8192, at most 4096x4096 pixels)",
        found: snippet(text),
    };
    let (w, h) = text.split_once(['x', 'X']).ok_or_else(bad)?;
    let w: u32 = w.trim().parse().map_err(|_| bad())?;
    let h: u32 = h.trim().parse().map_err(|_| bad())?;
    let max = dg_render::MAX_IMAGE_SIDE;
    let pixels = u64::from(w) * u64::from(h);
    if (1..=max).contains(&w) && (1..=max).contains(&h) && pixels <= dg_render::MAX_PIXELS {
        Ok((w, h))
    } else {
        Err(bad())
    }
}

/// A quantity `dg render --quantity` can draw.
///
/// The field operators (`laplacian`, `hess_min`, `hess_max`) act on the field given by
/// `--values FILE`, or on the geodesic distance named in the quantity itself:
/// `laplacian:geodesic:V[,V...]`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Quantity {
    /// Gaussian curvature.
    GaussianCurvature,
    /// Mean curvature.
    MeanCurvature,
    /// Exact geodesic distance from the listed vertices.
    Geodesic(Vec<u32>),
    /// Laplacian of the field (of the distance from the listed vertices, if given).
    Laplacian(Option<Vec<u32>>),
    /// Smaller eigenvalue of the covariant Hessian (of the distance, if given).
    HessMin(Option<Vec<u32>>),
    /// Larger eigenvalue of the covariant Hessian (of the distance, if given).
    HessMax(Option<Vec<u32>>),
}

fn list_name(v: &[u32]) -> String {
    let list: Vec<String> = v.iter().map(u32::to_string).collect();
    format!("geodesic:{}", list.join(","))
}

impl Quantity {
    /// The name as written on the command line.
    pub fn name(&self) -> String {
        let op = |name: &str, src: &Option<Vec<u32>>| match src {
            None => name.to_string(),
            Some(v) => format!("{name}:{}", list_name(v)),
        };
        match self {
            Quantity::GaussianCurvature => "K".into(),
            Quantity::MeanCurvature => "H".into(),
            Quantity::Geodesic(v) => list_name(v),
            Quantity::Laplacian(s) => op("laplacian", s),
            Quantity::HessMin(s) => op("hess_min", s),
            Quantity::HessMax(s) => op("hess_max", s),
        }
    }

    /// The geodesic sources that define the quantity's field, if the quantity names them.
    pub fn geodesic_sources(&self) -> Option<&[u32]> {
        match self {
            Quantity::Geodesic(v) => Some(v),
            Quantity::Laplacian(s) | Quantity::HessMin(s) | Quantity::HessMax(s) => s.as_deref(),
            _ => None,
        }
    }
}

/// Parses a quantity name: `K`, `H`, `geodesic:V[,V...]`, and `laplacian`, `hess_min`,
/// `hess_max`, each optionally followed by `:geodesic:V[,V...]`.
///
/// # Errors
/// [`InputError::BadValue`].
///
/// ```
/// use dg_cli::input::{parse_quantity, Quantity};
/// assert_eq!(parse_quantity("geodesic:0,7")?, Quantity::Geodesic(vec![0, 7]));
/// assert_eq!(parse_quantity("K")?, Quantity::GaussianCurvature);
/// assert_eq!(parse_quantity("laplacian:geodesic:3")?, Quantity::Laplacian(Some(vec![3])));
/// # Ok::<(), dg_cli::InputError>(())
/// ```
pub fn parse_quantity(text: &str) -> Result<Quantity, InputError> {
    let bad = || InputError::BadValue {
        expected: "one of K, H, geodesic:V[,V...], laplacian, hess_min, hess_max \
                   (the last three optionally followed by :geodesic:V[,V...])",
        found: snippet(text),
    };
    let (head, rest) = match text.split_once(':') {
        Some((h, r)) => (h, Some(r)),
        None => (text, None),
    };
    let sources = |rest: Option<&str>| -> Result<Option<Vec<u32>>, InputError> {
        match rest {
            None => Ok(None),
            Some(r) => match r.strip_prefix("geodesic:") {
                Some(list) => Ok(Some(parse_vertex_list(list)?)),
                None => Err(bad()),
            },
        }
    };
    Ok(match (head, rest) {
        ("K", None) => Quantity::GaussianCurvature,
        ("H", None) => Quantity::MeanCurvature,
        ("geodesic", Some(list)) => Quantity::Geodesic(parse_vertex_list(list)?),
        ("laplacian", r) => Quantity::Laplacian(sources(r)?),
        ("hess_min", r) => Quantity::HessMin(sources(r)?),
        ("hess_max", r) => Quantity::HessMax(sources(r)?),
        _ => return Err(bad()),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn vertex_values_skip_comments_and_blank_lines_and_keep_order() {
        let v = parse_vertex_values("1\n  2.5 \n# c\n\n-3e2\n").unwrap();
        assert_eq!(v, vec![1.0, 2.5, -300.0]);
        assert_eq!(
            parse_vertex_values("1\nx\n"),
            Err(InputError::Malformed {
                line: 2,
                expected: "one number",
                found: "x".into()
            })
        );
        assert_eq!(
            parse_vertex_values("1 2\n").unwrap_err(),
            InputError::Malformed {
                line: 1,
                expected: "one number (or a one-column header such as `distance`)",
                found: "1 2".into()
            }
        );
        assert_eq!(
            parse_vertex_values("# only\n\n"),
            Err(InputError::Empty { what: "values" })
        );
        assert_eq!(
            check_value_count(&[1.0, 2.0], 3),
            Err(InputError::CountMismatch {
                found: 2,
                expected: 3
            })
        );
    }

    #[test]
    fn vertex_values_take_a_bom_a_header_and_non_finite_values() {
        // What `dg geodesic` writes (the header and `inf` for unreachable vertices), as a
        // spreadsheet saves it (byte-order mark, CRLF).
        let v = parse_vertex_values("\u{feff}distance\r\n0\r\n0.25\r\ninf\r\n").unwrap();
        assert_eq!(v, vec![0.0, 0.25, f64::INFINITY]);
        // The byte-order mark alone, and before a value.
        assert_eq!(
            parse_vertex_values("\u{feff}2\n3\n").unwrap(),
            vec![2.0, 3.0]
        );
        // Every spelling Rust writes or reads: inf, -inf, NaN, infinity, any case.
        let v = parse_vertex_values("f\n-inf\nNaN\nnan\nInfinity\n1e308\n").unwrap();
        assert_eq!(v[0], f64::NEG_INFINITY);
        assert!(v[1].is_nan() && v[2].is_nan());
        assert_eq!(v[3], f64::INFINITY);
        assert_eq!(count_non_finite(&v), 4);
        // A header after a comment is still the first line of content.
        assert_eq!(
            parse_vertex_values("# from dg\nvalue\n7\n").unwrap(),
            vec![7.0]
        );
        // Only the first line may be a header; a second name is an error on its line.
        assert!(matches!(
            parse_vertex_values("distance\n1\nother\n"),
            Err(InputError::Malformed { line: 3, .. })
        ));
        assert!(matches!(
            parse_vertex_values("a\nb\n"),
            Err(InputError::Malformed { line: 2, .. })
        ));
        // A header without values, a several-column header, a number with garbage.
        assert_eq!(
            parse_vertex_values("distance\n"),
            Err(InputError::Empty { what: "values" })
        );
        assert!(matches!(
            parse_vertex_values("x,y\n1,2\n"),
            Err(InputError::Malformed { line: 1, .. })
        ));
        assert!(matches!(
            parse_vertex_values("1.0.0\n"),
            Err(InputError::Malformed { line: 1, .. })
        ));
    }

    #[test]
    fn samples_take_a_bom_but_no_non_finite_weights() {
        let s = parse_samples("\u{feff}face,alpha,beta\r\n2,0.5,0.25\r\n").unwrap();
        assert_eq!(
            s,
            vec![Sample {
                face: 2,
                alpha: 0.5,
                beta: 0.25
            }]
        );
        for bad in ["inf", "-inf", "NaN"] {
            assert!(matches!(
                parse_samples(&format!("face,alpha,beta\n1,{bad},0\n")),
                Err(InputError::NonFinite { line: 2, .. })
            ));
        }
    }

    #[test]
    fn samples_need_the_header_and_three_fields() {
        let s = parse_samples("face, alpha ,beta\n0,0,0\n# x\n7, 0.5, 0.25\r\n").unwrap();
        assert_eq!(s.len(), 2);
        assert_eq!(s[1].barycentrics(), [0.25, 0.5, 0.25]);
        assert!(parse_samples("face,alpha,beta\n").unwrap().is_empty());
        assert!(matches!(parse_samples(""), Err(InputError::Empty { .. })));
        assert!(matches!(
            parse_samples("f,a,b\n1,0,0"),
            Err(InputError::BadHeader { .. })
        ));
        assert!(matches!(
            parse_samples("face,alpha,beta\n1,0\n"),
            Err(InputError::Malformed { line: 2, .. })
        ));
        assert!(matches!(
            parse_samples("face,alpha,beta\n-1,0,0\n"),
            Err(InputError::Malformed { line: 2, .. })
        ));
        assert!(matches!(
            parse_samples("face,alpha,beta\n\n1,0,nan\n"),
            Err(InputError::NonFinite { line: 3, .. })
        ));
    }

    #[test]
    fn option_values_parse_or_say_what_was_expected() {
        assert_eq!(parse_vertex_list("3").unwrap(), vec![3]);
        assert!(parse_vertex_list("").is_err());
        assert!(parse_vertex_list("-1").is_err());
        assert!(parse_surface_point("1:0.1").is_err());
        assert!(parse_surface_point("1:0.1:inf").is_err());
        assert!(parse_surface_point("a:0.1:0.2").is_err());
        assert_eq!(parse_view(" 0 , 90 ").unwrap(), (0.0, 90.0));
        assert!(parse_view("30").is_err());
        assert!(parse_view("30,nan").is_err());
        assert_eq!(parse_range("-1,2").unwrap(), (-1.0, 2.0));
        assert!(parse_range("2,1").is_err());
        assert!(parse_size("0x10").is_err());
        assert!(parse_size("10x").is_err());
        assert!(parse_size("100000x10").is_err());
        assert!(parse_size("8192x8192").is_err());
        assert_eq!(parse_size("8192x100").unwrap(), (8192, 100));
        for name in [
            "K",
            "H",
            "laplacian",
            "hess_min",
            "hess_max",
            "geodesic:1,2",
            "laplacian:geodesic:4",
            "hess_min:geodesic:1,0",
            "hess_max",
        ] {
            assert_eq!(parse_quantity(name).unwrap().name(), name);
        }
        assert!(parse_quantity("k").is_err());
        assert!(parse_quantity("geodesic:").is_err());
        assert!(parse_quantity("K:geodesic:1").is_err());
        assert!(parse_quantity("laplacian:values").is_err());
        assert_eq!(
            parse_quantity("hess_max:geodesic:2,5")
                .unwrap()
                .geodesic_sources(),
            Some(&[2, 5][..])
        );
    }
}
