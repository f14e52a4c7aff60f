//! Writers of the command's tabular outputs.

use std::io::{self, Write};

/// Writes a CSV table: the header `names` joined by commas, then one row per index of the
/// equally long `columns`. Numbers are written in Rust's shortest round-trip form, so parsing
/// them gives back exactly the same `f64`.
///
/// # Errors
/// Any error of `out`.
///
/// # Panics
/// If `names` and `columns` differ in length or the columns differ in length (a programming
/// error of the caller).
///
/// # Example
/// ```
/// let mut out = Vec::new();
/// dg_cli::output::write_csv(&mut out, &["x", "f"], &[&[0.0, 0.5], &[1.0, -2.25]])?;
/// assert_eq!(String::from_utf8(out).unwrap(), "x,f\n0,1\n0.5,-2.25\n");
/// # Ok::<(), std::io::Error>(())
/// ```
pub fn write_csv(out: &mut dyn Write, names: &[&str], columns: &[&[f64]]) -> io::Result<()> {
    assert_eq!(names.len(), columns.len(), "one name per column");
    let n = columns.first().map_or(0, |c| c.len());
    assert!(
        columns.iter().all(|c| c.len() == n),
        "columns of equal length"
    );
    let mut w = io::BufWriter::new(out);
    writeln!(w, "{}", names.join(","))?;
    let mut line = String::new();
    for i in 0..n {
        line.clear();
        for (k, c) in columns.iter().enumerate() {
            if k > 0 {
                line.push(',');
            }
            line.push_str(&c[i].to_string());
        }
        line.push('\n');
        w.write_all(line.as_bytes())?;
    }
    w.flush()
}

/// The kind of file an `-o OUT` argument names.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum OutputKind {
    /// `-` or omitted: CSV on standard output.
    Stdout,
    /// A `.csv` file.
    Csv,
    /// A `.ply` file.
    Ply,
    /// An `.obj` file.
    Obj,
    /// A `.png` file.
    Png,
    /// Anything else (the extension, possibly empty).
    Other(String),
}

impl OutputKind {
    /// Classifies an output argument by its extension (any case).
    ///
    /// ```
    /// use dg_cli::output::OutputKind;
    /// assert_eq!(OutputKind::of("-"), OutputKind::Stdout);
    /// assert_eq!(OutputKind::of("a/b.PLY"), OutputKind::Ply);
    /// assert_eq!(OutputKind::of("x.txt"), OutputKind::Other("txt".into()));
    /// ```
    pub fn of(arg: &str) -> Self {
        if arg == "-" {
            return OutputKind::Stdout;
        }
        let ext = std::path::Path::new(arg)
            .extension()
            .map(|e| e.to_string_lossy().to_ascii_lowercase())
            .unwrap_or_default();
        match ext.as_str() {
            "csv" => OutputKind::Csv,
            "ply" => OutputKind::Ply,
            "obj" => OutputKind::Obj,
            "png" => OutputKind::Png,
            _ => OutputKind::Other(ext),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn csv_numbers_round_trip_exactly() {
        let xs = [
            0.1,
            1.0 / 3.0,
            -2.5e-300,
            1e300,
            f64::MIN_POSITIVE,
            12345.678,
        ];
        let mut out = Vec::new();
        write_csv(&mut out, &["x"], &[&xs]).unwrap();
        let text = String::from_utf8(out).unwrap();
        let mut lines = text.lines();
        assert_eq!(lines.next(), Some("x"));
        let back: Vec<f64> = lines.map(|l| l.parse().unwrap()).collect();
        assert_eq!(back, xs);
    }

    #[test]
    fn empty_tables_have_just_the_header() {
        let mut out = Vec::new();
        write_csv(&mut out, &["a", "b"], &[&[], &[]]).unwrap();
        assert_eq!(out, b"a,b\n");
    }
}
