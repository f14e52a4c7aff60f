//! The command-line grammar (clap derive). Names are a contract for scripts: add, never rename.

use std::path::PathBuf;

use clap::{ArgGroup, Args, Parser, Subcommand, ValueEnum};
use dg_cli::input::{self, Quantity, Sample};
use mesh_fit::FitPreset;

/// Nearly smooth differential operators on triangle meshes: curvature, geodesic distance,
/// gradients, Hessians and Laplacians at any point, and pictures of them.
///
/// MESH files are OBJ, PLY, OFF or STL (by extension); vertices and faces are numbered from 0
/// in file order. Exit codes: 0 success, 1 bad input, 2 bad usage.
#[derive(Debug, Parser)]
#[command(name = "dg", version, propagate_version = true, max_term_width = 100)]
pub struct Cli {
    /// Silence progress bars and notes (errors are still printed).
    #[arg(long, global = true)]
    pub quiet: bool,
    /// Number of worker threads (default: all cores).
    #[arg(long, global = true, value_name = "N",
          value_parser = clap::value_parser!(u16).range(1..=1024))]
    pub threads: Option<u16>,
    /// How mesh files are repaired (global).
    #[command(flatten)]
    pub repair: RepairFlags,
    /// The command.
    #[command(subcommand)]
    pub command: Command,
}

/// The commands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Counts, bounding box, components, boundary loops, genus, valence histogram, the
    /// mesh's warnings, and the vertex fit's failures, fallbacks by reason and boundary
    /// vertices.
    Info(InfoArgs),
    /// Curvature (K, H, principal curvatures and directions, normal, metric) at every vertex
    /// or at sample points.
    ///
    /// Columns: x,y,z,nx,ny,nz,K,H,k1,k2,d1x,d1y,d1z,d2x,d2y,d2z,g11,g12,g22 (point on the
    /// smooth surface, unit normal, curvatures with k1 >= k2, principal directions, metric in
    /// the triangle frame). At vertices (no --at) both methods give the vertex patch's values
    /// and its metric in the fit's domain (tangent plane for the jets, polar for the quadrics).
    Curvature(CurvatureArgs),
    /// Exact polyhedral geodesic distance from source vertices or surface points, per vertex.
    Geodesic(GeodesicArgs),
    /// Value, gradient, Hessian eigenvalues and Laplacian of a scalar field.
    ///
    /// Columns: x,y,z,f,gx,gy,gz,hess_min,hess_max,laplacian (gradient in world coordinates,
    /// eigenvalues of the covariant Hessian relative to the metric, Laplace-Beltrami with
    /// Δ = div grad). Rows that cannot be evaluated are NaN and reported on stderr.
    Field(FieldArgs),
    /// Writes sample points (face,alpha,beta) on the mesh.
    Sample(SampleArgs),
    /// Writes the smooth surface as a refined mesh (each triangle split K×K).
    Reconstruct(ReconstructArgs),
    /// Draws a picture (PNG) of a quantity or of vertex values on the mesh.
    Render(RenderArgs),
    /// Runs the paper's pipeline on a built-in shape and writes pictures, meshes and a report,
    /// with the accuracy of every fit, blended and interpolated, on built-in shapes.
    Demo(DemoArgs),
    /// Repairs a mesh file (welds, triangulates, drops degenerate and duplicate faces,
    /// orients, splits non-manifold vertices) and writes the result, printing what was done.
    Repair(RepairArgs),
}

/// How operators are evaluated between vertices.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Method {
    /// Blended vertex patches (the paper's method).
    Smooth,
    /// Vertex estimates interpolated linearly (the paper's baseline).
    Linear,
}

/// The vertex fit, by preset name (`--fit NAME`).
#[derive(Clone, Copy, Debug, Args)]
pub struct FitArg {
    /// The vertex fit: jet4 (the default: degree-4 height jet on the 3-ring, tangent plane,
    /// Gaussian weights, degree-2 fallbacks), jet3 (degree 3, 2-ring), quadric (log-map
    /// quadric, 2-ring, Gaussian weights) or paper (the paper's 1-ring quadric, unweighted).
    #[arg(long = "fit", value_name = "NAME", value_parser = fit_preset, default_value = "jet4")]
    pub preset: FitPreset,
}

/// The names of the presets, as a list for messages: `jet4, jet3, quadric, paper`.
pub fn preset_names() -> String {
    FitPreset::ALL.map(|p| p.name()).join(", ")
}

fn fit_preset(text: &str) -> Result<FitPreset, String> {
    text.parse::<FitPreset>()
        .map_err(|_| format!("unknown fit {text:?}; the fits are {}", preset_names()))
}

/// `dg info`.
#[derive(Debug, Args)]
pub struct InfoArgs {
    /// The mesh file.
    #[arg(value_name = "MESH")]
    pub mesh: PathBuf,
    /// The fit whose fallbacks are counted.
    #[command(flatten)]
    pub fit: FitArg,
}

/// `dg curvature`.
#[derive(Debug, Args)]
pub struct CurvatureArgs {
    /// The mesh file.
    #[arg(value_name = "MESH")]
    pub mesh: PathBuf,
    /// Evaluate at the points of this CSV file (header face,alpha,beta) instead of the vertices.
    #[arg(long, value_name = "SAMPLES")]
    pub at: Option<PathBuf>,
    /// Evaluation method.
    #[arg(long, value_enum, default_value_t = Method::Smooth)]
    pub method: Method,
    /// Output: .csv, .ply (per-vertex only), or - for standard output (the default).
    #[arg(short = 'o', long = "output", value_name = "OUT")]
    pub out: Option<String>,
    /// The vertex fit.
    #[command(flatten)]
    pub fit: FitArg,
}

/// A list of vertices `V[,V...]`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct VertexList(pub Vec<u32>);

fn vertex_list(text: &str) -> Result<VertexList, String> {
    input::parse_vertex_list(text)
        .map(VertexList)
        .map_err(|e| e.to_string())
}

fn surface_point(text: &str) -> Result<Sample, String> {
    input::parse_surface_point(text).map_err(|e| e.to_string())
}

/// `dg geodesic`.
#[derive(Debug, Args)]
pub struct GeodesicArgs {
    /// The mesh file.
    #[arg(value_name = "MESH")]
    pub mesh: PathBuf,
    /// Source vertices (0-based), comma separated; may be repeated.
    #[arg(long, value_name = "V[,V...]", value_parser = vertex_list,
          required_unless_present = "source_point")]
    pub source: Vec<VertexList>,
    /// A source point inside face F with weights (1-A-B, A, B); may be repeated.
    #[arg(long = "source-point", value_name = "F:A:B", value_parser = surface_point)]
    pub source_point: Vec<Sample>,
    /// Output: .csv, .ply, or - for standard output (the default).
    #[arg(short = 'o', long = "output", value_name = "OUT")]
    pub out: Option<String>,
    /// Trace the shortest paths from these vertices to their nearest source (needs --paths-out).
    #[arg(long = "path-to", value_name = "V[,V...]", value_parser = vertex_list, requires = "paths_out")]
    pub path_to: Vec<VertexList>,
    /// Where the paths go: .csv (surface points) or .obj (polylines).
    #[arg(long = "paths-out", value_name = "FILE", requires = "path_to")]
    pub paths_out: Option<PathBuf>,
}

/// `dg field`.
#[derive(Debug, Args)]
#[command(group(ArgGroup::new("field").required(true).args(["values", "geodesic"])))]
pub struct FieldArgs {
    /// The mesh file.
    #[arg(value_name = "MESH")]
    pub mesh: PathBuf,
    /// The field: one value per vertex, one per line.
    #[arg(long, value_name = "FILE")]
    pub values: Option<PathBuf>,
    /// The field: exact geodesic distance from these vertices.
    #[arg(long, value_name = "V[,V...]", value_parser = vertex_list)]
    pub geodesic: Option<VertexList>,
    /// Evaluate at the points of this CSV file (header face,alpha,beta) instead of the vertices.
    #[arg(long, value_name = "SAMPLES")]
    pub at: Option<PathBuf>,
    /// Evaluation method.
    #[arg(long, value_enum, default_value_t = Method::Smooth)]
    pub method: Method,
    /// Output: .csv, .ply (per-vertex only), or - for standard output (the default).
    #[arg(short = 'o', long = "output", value_name = "OUT")]
    pub out: Option<String>,
    /// The vertex fit.
    #[command(flatten)]
    pub fit: FitArg,
}

/// `dg sample`.
#[derive(Debug, Args)]
#[command(group(ArgGroup::new("pattern").required(true).args(["regular", "poisson"])))]
pub struct SampleArgs {
    /// The mesh file.
    #[arg(value_name = "MESH")]
    pub mesh: PathBuf,
    /// The regular pattern of each triangle split K×K (K ≤ 1024).
    #[arg(long, value_name = "K", value_parser = clap::value_parser!(u32).range(1..=1024))]
    pub regular: Option<u32>,
    /// N random points, uniform by area.
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u64).range(1..))]
    pub poisson: Option<u64>,
    /// Seed of the random points.
    #[arg(long, value_name = "S", default_value_t = 0)]
    pub seed: u64,
    /// Output CSV file (or - for standard output).
    #[arg(short = 'o', long = "output", value_name = "SAMPLES")]
    pub out: String,
}

/// `dg reconstruct`.
#[derive(Debug, Args)]
pub struct ReconstructArgs {
    /// The mesh file.
    #[arg(value_name = "MESH")]
    pub mesh: PathBuf,
    /// Split every triangle into K×K.
    #[arg(long, value_name = "K", value_parser = clap::value_parser!(u32).range(1..))]
    pub subdivisions: u32,
    /// Output mesh: .ply or .obj.
    #[arg(short = 'o', long = "output", value_name = "OUT.ply|OUT.obj", value_parser = mesh_output)]
    pub out: PathBuf,
    /// The vertex fit.
    #[command(flatten)]
    pub fit: FitArg,
}

fn mesh_output(text: &str) -> Result<PathBuf, String> {
    use dg_cli::output::OutputKind;
    match OutputKind::of(text) {
        OutputKind::Ply | OutputKind::Obj => Ok(PathBuf::from(text)),
        _ => Err(format!("{text:?} must end in .ply or .obj")),
    }
}

fn png_output(text: &str) -> Result<PathBuf, String> {
    use dg_cli::output::OutputKind;
    match OutputKind::of(text) {
        OutputKind::Png => Ok(PathBuf::from(text)),
        _ => Err(format!("{text:?} must end in .png")),
    }
}

fn quantity(text: &str) -> Result<Quantity, String> {
    input::parse_quantity(text).map_err(|e| e.to_string())
}

fn view(text: &str) -> Result<(f64, f64), String> {
    input::parse_view(text).map_err(|e| e.to_string())
}

fn size(text: &str) -> Result<(u32, u32), String> {
    input::parse_size(text).map_err(|e| e.to_string())
}

fn range(text: &str) -> Result<(f64, f64), String> {
    input::parse_range(text).map_err(|e| e.to_string())
}

/// Glyphs to draw.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum GlyphKind {
    /// Metric-tensor crosses.
    Metric,
    /// Gradient arrows.
    Gradient,
}

/// The world axis that is up in pictures.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Up {
    /// +x is up.
    X,
    /// +y is up.
    Y,
    /// +z is up.
    Z,
}

/// Colour map choice.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum ColourMapArg {
    /// Diverging for values of both signs, sequential otherwise.
    Auto,
    /// Perceptual sequential map.
    Sequential,
    /// Blue-white-red, centred at 0.
    Diverging,
}

/// `dg render`.
#[derive(Debug, Args)]
#[command(group(ArgGroup::new("scalar").required(true).multiple(true).args(["quantity", "values"])))]
pub struct RenderArgs {
    /// The mesh file.
    #[arg(value_name = "MESH")]
    pub mesh: PathBuf,
    /// What to draw: K, H, geodesic:V[,V...], laplacian, hess_min or hess_max. The field
    /// operators act on the --values field, or on a distance named in the quantity:
    /// laplacian:geodesic:V[,V...] (likewise hess_min:..., hess_max:...).
    #[arg(long, value_name = "NAME", value_parser = quantity)]
    pub quantity: Option<Quantity>,
    /// The field, one value per vertex (one per line): drawn itself without --quantity, else
    /// the field of laplacian / hess_min / hess_max and of gradient glyphs.
    #[arg(long, value_name = "FILE")]
    pub values: Option<PathBuf>,
    /// smooth: the blended surface and operators, drawn on the RS reconstruction (each face
    /// split K×K, see --subdivisions); linear: the baseline (vertex estimates interpolated) on
    /// the same tessellation of the flat faces.
    #[arg(long, value_enum, default_value_t = Method::Smooth)]
    pub method: Method,
    /// Split each face K×K for drawing (default: about 150 000 triangles in all, K ≤ 12).
    #[arg(long, value_name = "K", value_parser = clap::value_parser!(u32).range(1..=64))]
    pub subdivisions: Option<u32>,
    /// Number of glyphs (Poisson disk samples).
    #[arg(long = "glyph-count", value_name = "N", default_value_t = 150,
          value_parser = clap::value_parser!(u32).range(1..=100000))]
    pub glyph_count: u32,
    /// Number of isolines (evenly spaced levels, at most 1000).
    #[arg(long, value_name = "N", default_value_t = 0,
          value_parser = clap::value_parser!(u16).range(0..=1000))]
    pub isolines: u16,
    /// Glyphs on top: metric crosses or gradient arrows.
    #[arg(long, value_enum)]
    pub glyphs: Option<GlyphKind>,
    /// Camera azimuth and elevation in degrees. With --up z, 0,0 looks from the -y side with
    /// x to the right, 0,90 straight down with x right and y up; with --up y, 0,0 looks from +z.
    #[arg(long, value_name = "AZ,EL", value_parser = view, default_value = "30,20",
          allow_hyphen_values = true)]
    pub view: (f64, f64),
    /// The world axis that is up.
    #[arg(long, value_enum, default_value_t = Up::Z)]
    pub up: Up,
    /// Image size in pixels.
    #[arg(long, value_name = "WxH", value_parser = size, default_value = "1024x768")]
    pub size: (u32, u32),
    /// Colour map.
    #[arg(long = "colormap", value_enum, default_value_t = ColourMapArg::Auto)]
    pub colour_map: ColourMapArg,
    /// Values mapped to the ends of the colour map (default: the data's range).
    #[arg(long, value_name = "LO,HI", value_parser = range, allow_hyphen_values = true)]
    pub range: Option<(f64, f64)>,
    /// Output PNG file.
    #[arg(short = 'o', long = "output", value_name = "OUT.png", value_parser = png_output)]
    pub out: PathBuf,
    /// Draw the shortest paths from these vertices to the sources of --quantity geodesic:S.
    #[arg(long = "paths-to", value_name = "V[,V...]", value_parser = vertex_list)]
    pub paths_to: Vec<VertexList>,
    /// The vertex fit.
    #[command(flatten)]
    pub fit: FitArg,
}

/// `dg demo`.
#[derive(Debug, Args)]
pub struct DemoArgs {
    /// Output folder.
    #[arg(
        short = 'o',
        long = "output",
        value_name = "DIR",
        default_value = "demo-out"
    )]
    pub out: PathBuf,
    /// Smaller meshes and pictures (for tests).
    #[arg(long, hide = true)]
    pub quick: bool,
    /// The vertex fit.
    #[command(flatten)]
    pub fit: FitArg,
}

/// The repair flags every command takes (`--strict`, `--weld TOL`, `--no-weld`).
#[derive(Clone, Copy, Debug, Default, Args)]
pub struct RepairFlags {
    /// Refuse a mesh file that needs repair instead of repairing it.
    #[arg(long, global = true)]
    pub strict: bool,
    /// Weld vertices closer than TOL times the bounding-box diagonal (default: exact duplicates).
    #[arg(long, global = true, value_name = "TOL", value_parser = weld_tolerance,
          conflicts_with = "no_weld")]
    pub weld: Option<f64>,
    /// Do not weld coincident vertices.
    #[arg(long = "no-weld", global = true)]
    pub no_weld: bool,
}

fn weld_tolerance(text: &str) -> Result<f64, String> {
    match text.parse::<f64>() {
        Ok(t) if t.is_finite() && (0.0..1.0).contains(&t) => Ok(t),
        _ => Err(format!(
            "expected a tolerance in [0, 1) relative to the bounding-box diagonal, found {text:?}"
        )),
    }
}

/// `dg repair`.
#[derive(Debug, Args)]
pub struct RepairArgs {
    /// The mesh file.
    #[arg(value_name = "MESH")]
    pub mesh: PathBuf,
    /// Output mesh: .ply or .obj.
    #[arg(short = 'o', long = "output", value_name = "OUT.ply|OUT.obj", value_parser = mesh_output)]
    pub out: PathBuf,
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::CommandFactory;

    #[test]
    fn the_grammar_is_consistent() {
        Cli::command().debug_assert();
    }

    #[test]
    fn issue_examples_parse() {
        for line in [
            "dg info m.obj",
            "dg curvature m.obj --at s.csv --method linear -o out.csv",
            "dg geodesic m.obj --source 1,2 --source-point 3:0.1:0.2 --source-point 4:0:0 -o d.ply",
            "dg geodesic m.obj --source-point 3:0.1:0.2",
            "dg field m.obj --values f.txt --at s.csv --method smooth -o -",
            "dg field m.obj --geodesic 0,5",
            "dg sample m.obj --regular 3 -o s.csv",
            "dg sample m.obj --poisson 100 --seed 7 -o s.csv",
            "dg reconstruct m.obj --subdivisions 4 -o r.ply",
            "dg render m.obj --quantity geodesic:0,1 --isolines 10 --glyphs gradient --view -30,-10 -o a.png",
            "dg render m.obj --values f.txt --view 0,90 --range -1,1 --size 640x480 --up y -o a.png",
            "dg demo",
            "dg --quiet --threads 2 demo -o x",
            "dg demo --quiet --threads 1",
            "dg curvature m.obj --fit jet3",
            "dg field m.obj --geodesic 0 --fit quadric --method linear",
            "dg render m.obj --quantity K --fit paper -o a.png",
            "dg reconstruct m.obj --subdivisions 2 --fit jet4 -o r.ply",
            "dg demo --fit quadric",
            "dg info m.obj --fit jet3",
        ] {
            let args: Vec<&str> = line.split_whitespace().collect();
            if let Err(e) = Cli::try_parse_from(&args) {
                panic!("{line}: {e}");
            }
        }
    }

    #[test]
    fn fit_defaults_to_jet4_and_takes_every_preset_name() {
        let parse = |line: &str| {
            let args: Vec<&str> = line.split_whitespace().collect();
            match Cli::try_parse_from(&args).unwrap().command {
                Command::Curvature(a) => a.fit.preset,
                other => panic!("{other:?}"),
            }
        };
        assert_eq!(parse("dg curvature m.obj"), FitPreset::Jet4);
        for p in FitPreset::ALL {
            assert_eq!(parse(&format!("dg curvature m.obj --fit {}", p.name())), p);
        }
        let err = fit_preset("Jet4").unwrap_err();
        for p in FitPreset::ALL {
            assert!(err.contains(p.name()), "{err}");
        }
    }

    #[test]
    fn usage_errors_are_rejected() {
        for line in [
            "dg",
            "dg info",
            "dg geodesic m.obj",
            "dg geodesic m.obj --source x",
            "dg field m.obj",
            "dg field m.obj --values f --geodesic 1",
            "dg sample m.obj --regular 2 --poisson 3 -o s.csv",
            "dg sample m.obj --regular 0 -o s.csv",
            "dg reconstruct m.obj --subdivisions 2 -o r.csv",
            "dg render m.obj --values f -o a.jpg",
            "dg render m.obj -o a.png",
            "dg render m.obj --quantity curvature -o a.png",
            "dg render m.obj --values f --view 30 -o a.png",
            "dg --threads 0 info m.obj",
            "dg --threads 5000 info m.obj",
            "dg render m.obj --values f --isolines 1001 -o a.png",
            "dg curvature m.obj --method cubic",
            "dg curvature m.obj --fit jet5",
            "dg curvature m.obj --fit",
            "dg sample m.obj --regular 2 --fit jet4 -o s.csv",
            "dg geodesic m.obj --source 1 --fit jet4",
        ] {
            let args: Vec<&str> = line.split_whitespace().collect();
            assert!(
                Cli::try_parse_from(&args).is_err(),
                "{line} should be a usage error"
            );
        }
    }
}
