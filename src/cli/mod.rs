//! The `relit` command line: argument definitions and dispatch to one module per subcommand.

pub mod analyze;
pub mod bench;
pub mod bench_analysis;
pub mod bench_lsp;
pub mod bench_render;
pub mod check;
pub mod demo;
pub mod load;
pub mod parse;
pub mod precompute;
pub mod render;
pub mod rerender;
pub mod specialize;
pub mod verify;

use std::path::PathBuf;

use clap::{Parser, Subcommand};

#[derive(Parser)]
#[command(name = "relit", version, about = "Interactive lighting design for RenderMan scenes")]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Subcommand)]
pub enum Command {
    /// Check RSL files (or folders of them): preprocess, parse and type-check, printing diagnostics.
    Check {
        /// Add a folder to the header search path (searched in order, after the including file's folder for "…" names).
        #[arg(short = 'I', value_name = "DIR")]
        include: Vec<PathBuf>,
        /// Define a macro, as `#define NAME VALUE` (VALUE defaults to 1).
        #[arg(short = 'D', value_name = "NAME[=VALUE]", value_parser = check::parse_define)]
        define: Vec<(String, Option<String>)>,
        /// Print one JSON object per file on stdout.
        #[arg(long)]
        json: bool,
        /// Print only the summary (and JSON with --json), not each diagnostic.
        #[arg(short, long)]
        quiet: bool,
        /// Files or folders (searched recursively for *.sl).
        #[arg(required = true, value_name = "FILE")]
        files: Vec<PathBuf>,
    },
    /// Print the syntax tree of a file.
    Parse {
        file: PathBuf,
        /// Print the lossless tree of the file as written (the default).
        #[arg(long)]
        tree: bool,
        /// Print the tree of the preprocessed text instead.
        #[arg(long)]
        expanded: bool,
        #[arg(short = 'I', value_name = "DIR")]
        include: Vec<PathBuf>,
    },
    /// Static/dynamic analysis: the source with dynamic regions (`~`) and cache points (`c`) marked, or JSON.
    Analyze {
        #[arg(short = 'I', value_name = "DIR")]
        include: Vec<PathBuf>,
        file: PathBuf,
        /// Only this shader of the file.
        #[arg(long)]
        shader: Option<String>,
        /// Make a shader parameter editable (a seed of the analysis); repeatable.
        #[arg(long, value_name = "PARAM")]
        editable: Vec<String>,
        /// Remove a parameter from the seeds (by default every light-shader parameter is one); repeatable.
        #[arg(long, value_name = "PARAM")]
        fixed: Vec<String>,
        /// Ignore call/return matching (for comparison with the context-sensitive analysis).
        #[arg(long)]
        context_insensitive: bool,
        /// One JSON object per shader.
        #[arg(long)]
        json: bool,
        /// Explain, for each line with dynamic code, why it is dynamic (a witness path from a seed).
        #[arg(long)]
        why: bool,
    },
    /// Instruction profiles (thesis §6.2.1): Complete, Varying and Dynamic portions of each shader.
    Profile {
        #[arg(short = 'I', value_name = "DIR")]
        include: Vec<PathBuf>,
        file: PathBuf,
        #[arg(long)]
        shader: Option<String>,
        #[arg(long)]
        json: bool,
        /// How the Varying and Dynamic columns count user functions' bodies: `counted` at every call (what the
        /// re-render program runs), or `skipped` (call sites only: the reading that reproduces the thesis'
        /// uberlight table; see docs/profiles.md)
        #[arg(long, value_enum, default_value_t = CalleeBodiesArg::Counted)]
        callee_bodies: CalleeBodiesArg,
    },
    /// Specialize the surface shaders of a file: the precompute shader, the re-render shader, or the slot layout.
    Specialize {
        #[arg(short = 'I', value_name = "DIR")]
        include: Vec<PathBuf>,
        file: PathBuf,
        #[arg(long)]
        shader: Option<String>,
        /// Make a surface parameter editable (recomputed per preview); repeatable.
        #[arg(long, value_name = "PARAM")]
        editable: Vec<String>,
        /// Remove a parameter from the seeds; repeatable.
        #[arg(long, value_name = "PARAM")]
        fixed: Vec<String>,
        #[arg(long, value_enum)]
        emit: specialize::Emit,
        #[arg(short = 'o', value_name = "OUT")]
        out: Option<PathBuf>,
        /// A light shader file the WGSL re-render program runs with (`--emit rerender-wgsl`); repeatable.
        #[arg(long = "light", value_name = "LIGHT.sl")]
        lights: Vec<PathBuf>,
    },
    /// Precompute a scene: specialize its surface shaders, render with the precompute shaders, and write the deep
    /// framebuffer (reference image, cache slots, scene description with the re-render shaders).
    Precompute {
        scene: PathBuf,
        #[arg(short = 'I', value_name = "DIR")]
        include: Vec<PathBuf>,
        #[arg(short = 'o', value_name = "OUT.dfb.exr")]
        output: PathBuf,
        #[arg(long)]
        threads: Option<usize>,
        #[arg(short, long)]
        quiet: bool,
    },
    /// Render a RIB scene with the host renderer: the displays it names (EXR, PNG, TIFF) and AOVs.
    Render {
        scene: PathBuf,
        /// Add a folder to the shader search path (and the header search path of the shaders).
        #[arg(short = 'I', value_name = "DIR")]
        include: Vec<PathBuf>,
        /// Write the primary display here instead (additional displays go beside it).
        #[arg(short = 'o', value_name = "OUT.exr")]
        output: Option<PathBuf>,
        /// Also write an 8-bit PNG preview of the beauty image.
        #[arg(long, value_name = "OUT.png")]
        png: Option<PathBuf>,
        /// Also write the deep framebuffer (material ids, cache outputs, reference Ci/Oi, scene description).
        #[arg(long, value_name = "OUT.dfb.exr")]
        dfb: Option<PathBuf>,
        /// Worker threads (default: one per core). The image is the same for any count.
        #[arg(long)]
        threads: Option<usize>,
        /// No progress bar and no summary.
        #[arg(short, long)]
        quiet: bool,
    },
    /// Re-render light edits from a deep framebuffer (the preview of a lighting change) and write an EXR.
    Rerender {
        /// The deep framebuffer (`relit precompute`).
        dfb: PathBuf,
        /// A light edit, `LIGHT.PARAM=VALUE` (LIGHT: the RIB light handle; PARAM: a light-shader parameter, or
        /// `transform` with 16 numbers to move the light); repeatable.
        #[arg(long = "set", value_name = "LIGHT.PARAM=VALUE")]
        set: Vec<String>,
        /// Add a folder to the shader search path for the light shaders (and to the header search path).
        #[arg(short = 'I', value_name = "DIR")]
        include: Vec<PathBuf>,
        #[arg(long, value_enum, default_value = "cpu")]
        backend: rerender::Backend,
        #[arg(short = 'o', value_name = "OUT.exr")]
        output: PathBuf,
        /// Worker threads (default: one per core). The image is the same for any count.
        #[arg(long)]
        threads: Option<usize>,
        #[arg(short, long)]
        quiet: bool,
    },
    /// Precompute a scene, then compare previews of random light edits with full renders of the edited scene.
    Verify {
        scene: PathBuf,
        #[arg(short = 'I', value_name = "DIR")]
        include: Vec<PathBuf>,
        /// How many random edits.
        #[arg(long, default_value_t = 8)]
        edits: usize,
        #[arg(long, default_value_t = 1)]
        seed: u64,
        #[arg(long, value_enum, default_value = "cpu")]
        backend: verify::VerifyBackend,
        /// End with one JSON line: scene, edits, and per backend max_abs_error, rmse, frame_ms_median.
        #[arg(long)]
        json: bool,
        #[arg(long)]
        threads: Option<usize>,
    },
    /// The production-like scene end to end: precompute, then a light edit as a full render, a re-render of all
    /// lights and of one light with the others cached, in the form of the thesis' Table 6.1.
    Demo {
        #[arg(default_value = "corpus/scenes/production/production.rib")]
        scene: PathBuf,
        #[arg(short = 'I', value_name = "DIR")]
        include: Vec<PathBuf>,
        /// Where the deep framebuffer and the images go.
        #[arg(long, default_value = "target/demo")]
        out: PathBuf,
        #[arg(long)]
        threads: Option<usize>,
        #[arg(long, default_value_t = 3)]
        repeats: usize,
    },
    /// Serve the language server protocol on stdin/stdout (for editors; see lsp/README.md).
    Lsp {
        /// Accepted for editors that pass it; stdio is the only transport.
        #[arg(long)]
        stdio: bool,
    },
    /// Run a benchmark and write a Markdown report.
    Bench {
        #[command(subcommand)]
        which: BenchKind,
    },
}

#[derive(Subcommand)]
pub enum BenchKind {
    /// Front-end throughput (lines/s) and the cold check time of the largest shader.
    Frontend {
        #[arg(short = 'I', value_name = "DIR")]
        include: Vec<PathBuf>,
        /// Timed cold runs of the whole set (the largest shader gets five times as many).
        #[arg(long, default_value_t = 10)]
        iterations: usize,
        /// Where to write the report.
        #[arg(long, default_value = "target/bench/frontend.md")]
        out: PathBuf,
        /// Files or folders (searched recursively for *.sl).
        #[arg(required = true, value_name = "FILE")]
        files: Vec<PathBuf>,
    },
    /// Time per frame of the host renderer (load, prepare, visibility, shading; 1 thread and all cores).
    Render {
        /// The scene (default: the production-like scene of the corpus).
        #[arg(default_value = "corpus/scenes/production/production.rib")]
        scene: PathBuf,
        #[arg(short = 'I', value_name = "DIR")]
        include: Vec<PathBuf>,
        #[arg(long, default_value_t = 3)]
        iterations: usize,
        #[arg(long, default_value = "target/bench/render.md")]
        out: PathBuf,
    },
    /// Toggle latency of an editable parameter, and cache points / dynamic work with and without context sensitivity.
    Analysis {
        #[arg(short = 'I', value_name = "DIR")]
        include: Vec<PathBuf>,
        #[arg(long, default_value_t = 10)]
        iterations: usize,
        #[arg(long, default_value = "target/bench/analysis.md")]
        out: PathBuf,
        #[arg(required = true, value_name = "FILE")]
        files: Vec<PathBuf>,
    },
    /// Language-server latencies through the protocol: tokens after a one-character edit, the editable toggle to
    /// refreshed tokens, and memory with the whole corpus open.
    Lsp {
        #[arg(short = 'I', value_name = "DIR", default_value = "corpus/shaders/include")]
        include: Vec<PathBuf>,
        #[arg(long, default_value_t = 50)]
        iterations: usize,
        #[arg(long, default_value = "target/bench/lsp.md")]
        out: PathBuf,
        /// The shader edited (default: the corpus' 500-line light).
        #[arg(long, default_value = "corpus/shaders/library/studio_a/uberlight_big.sl")]
        shader: PathBuf,
        /// The surface whose parameter is toggled.
        #[arg(long, default_value = "corpus/shaders/standard/plastic.sl")]
        surface: PathBuf,
        #[arg(long, default_value = "Kd")]
        parameter: String,
        /// The folder of shaders opened at once for the memory figure.
        #[arg(long, default_value = "corpus/shaders")]
        corpus: PathBuf,
    },
}

pub fn run(cli: Cli) -> i32 {
    match cli.command {
        Command::Check { include, define, json, quiet, files } => {
            check::run(check::CheckOptions { include_paths: include, defines: define, files, json, quiet })
        }
        Command::Parse { file, tree: _, expanded, include } => parse::run(file, include, expanded),
        Command::Analyze { include, file, shader, editable, fixed, context_insensitive, json, why } => {
            analyze::run_analyze(analyze::AnalyzeOptions {
                include_paths: include,
                file,
                shader,
                editable,
                fixed,
                context_insensitive,
                json,
                why,
            })
        }
        Command::Demo { scene, include, out, threads, repeats } => {
            demo::run(demo::DemoOptions { scene, include_paths: include, out, threads, repeats })
        }
        Command::Precompute { scene, include, output, threads, quiet } => {
            precompute::run(precompute::PrecomputeOptions { scene, include_paths: include, output, threads, quiet })
        }
        Command::Specialize { include, file, shader, editable, fixed, emit, out, lights } => {
            specialize::run(specialize::SpecializeOptions {
                include_paths: include,
                file,
                shader,
                editable,
                fixed,
                emit,
                out,
                lights,
            })
        }
        Command::Render { scene, include, output, png, dfb, threads, quiet } => {
            render::run(render::RenderOptions { scene, include_paths: include, output, png, dfb, threads, quiet })
        }
        Command::Rerender { dfb, set, include, backend, output, threads, quiet } => {
            rerender::run(rerender::RerenderOptions {
                dfb,
                set,
                include_paths: include,
                backend,
                output,
                threads,
                quiet,
            })
        }
        Command::Verify { scene, include, edits, seed, backend, json, threads } => {
            verify::run(verify::VerifyOptions { scene, include_paths: include, edits, seed, backend, json, threads })
        }
        Command::Profile { include, file, shader, json, callee_bodies } => {
            let callees = match callee_bodies {
                CalleeBodiesArg::Counted => analysis::CalleeBodies::Counted,
                CalleeBodiesArg::Skipped => analysis::CalleeBodies::Skipped,
            };
            analyze::run_profile(include, file, shader, json, callees)
        }
        Command::Lsp { stdio: _ } => match lsp::run_stdio() {
            Ok(()) => 0,
            Err(e) => {
                eprintln!("relit lsp: {e}");
                1
            }
        },
        Command::Bench { which: BenchKind::Frontend { include, iterations, out, files } } => {
            bench::run(bench::BenchOptions { include_paths: include, files, iterations, out })
        }
        Command::Bench { which: BenchKind::Render { scene, include, iterations, out } } => {
            bench_render::run(bench_render::RenderBenchOptions { scene, include_paths: include, iterations, out })
        }
        Command::Bench { which: BenchKind::Lsp { include, iterations, out, shader, surface, parameter, corpus } } => {
            bench_lsp::run(bench_lsp::LspBenchOptions {
                include_paths: include,
                iterations,
                out,
                shader,
                surface,
                parameter,
                corpus,
            })
        }
        Command::Bench { which: BenchKind::Analysis { include, iterations, out, files } } => {
            bench_analysis::run(bench_analysis::AnalysisBenchOptions { include_paths: include, files, iterations, out })
        }
    }
}

/// `relit profile --callee-bodies`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub(crate) enum CalleeBodiesArg {
    Counted,
    Skipped,
}
