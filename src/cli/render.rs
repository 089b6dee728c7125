//! `relit render SCENE.rib`: the host renderer's command. Loads the scene and its shaders, reports every problem
//! with a code frame (RIB lines, shader source lines, the shader line a runtime error happened on), renders
//! with a progress bar for renders longer than a second, and writes the displays.

use std::path::PathBuf;
use std::time::{Duration, Instant};

use codespan_reporting::diagnostic::{Diagnostic as Frame, Label};
use codespan_reporting::files::SimpleFile;
use codespan_reporting::term;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use render::shaders::ShaderError;

pub struct RenderOptions {
    pub scene: PathBuf,
    pub include_paths: Vec<PathBuf>,
    pub output: Option<PathBuf>,
    pub png: Option<PathBuf>,
    pub dfb: Option<PathBuf>,
    pub threads: Option<usize>,
    pub quiet: bool,
}

/// Loads a scene and prepares its frame, reporting every problem with a code frame; `Err` is the exit code.
pub fn load_and_prepare(
    scene: &std::path::Path,
    include_paths: &[PathBuf],
) -> Result<(render::LoadedScene, render::Prepared), i32> {
    let mut loaded = match render::load_scene(scene, include_paths) {
        Ok(l) => l,
        Err(e) => {
            eprintln!("error[unreadable-file]: cannot read `{}`: {e}", scene.display());
            return Err(1);
        }
    };
    for d in &loaded.diagnostics {
        eprint!("{}", rib_frame(d));
    }
    for e in &loaded.shader_errors {
        report_shader_error(&loaded, e);
    }
    // Binding shader parameters finds more problems (unknown parameters, shaders of the wrong kind): report them
    // with the RIB's own, unless shaders are missing, which makes binding moot.
    let prepared = if loaded.shader_errors.is_empty() { Some(render::Prepared::new(&mut loaded)) } else { None };
    let setup_failed = matches!(prepared, Some(Err(_)));
    if let Some(Err(errors)) = &prepared {
        for e in errors {
            eprintln!("{e}");
        }
    }
    if loaded.has_errors() || setup_failed {
        eprintln!("error: the scene has errors; nothing was rendered");
        return Err(1);
    }
    let Some(Ok(prepared)) = prepared else { return Err(1) };
    let mut trace_errors = false;
    for issue in prepared.trace.issues() {
        eprintln!("{issue}");
        trace_errors |= issue.severity == rib::Severity::Error;
    }
    if trace_errors {
        return Err(1);
    }
    Ok((loaded, prepared))
}

/// Renders the prepared frame with a progress bar for renders longer than a second; `Err` is the exit code.
pub fn render_with_progress(
    loaded: &render::LoadedScene,
    prepared: &render::Prepared,
    threads: Option<usize>,
    quiet: bool,
) -> Result<render::Framebuffer, i32> {
    let bar = progress_bar(quiet);
    let started = Instant::now();
    let progress = |done: usize, total: usize| {
        if started.elapsed() > Duration::from_secs(1) && bar.is_hidden() && !quiet {
            bar.set_draw_target(ProgressDrawTarget::stderr());
        }
        bar.set_length(total as u64);
        bar.set_position(done as u64);
    };
    let frame = render::render_frame(prepared, &loaded.scene, threads, &progress);
    bar.finish_and_clear();
    frame.map_err(|e| {
        report_runtime_error(loaded, &e);
        1
    })
}

pub fn run(options: RenderOptions) -> i32 {
    let (loaded, mut prepared) = match load_and_prepare(&options.scene, &options.include_paths) {
        Ok(x) => x,
        Err(code) => return code,
    };
    prepared.collect_cache = options.dfb.is_some();
    let fb = match render_with_progress(&loaded, &prepared, options.threads, options.quiet) {
        Ok(fb) => fb,
        Err(code) => return code,
    };
    let written =
        match render::output::write_displays(&loaded.scene, prepared.trace.camera(), &fb, options.output.as_deref()) {
            Ok(w) => w,
            Err(e) => {
                eprintln!("error[write-failed]: {e}");
                return 1;
            }
        };
    if let Some(png) = &options.png
        && let Err(e) = render::output::write_png_preview(&fb, png)
    {
        eprintln!("error[write-failed]: {e}");
        return 1;
    }
    if let Some(dfb) = &options.dfb
        && let Err(e) = render::dfb::write_dfb(dfb, &loaded, &prepared, &fb)
    {
        eprintln!("error[write-failed]: {e}");
        return 1;
    }
    if !options.quiet {
        let s = &fb.stats;
        eprintln!(
            "rendered {}×{} in {:.3} s ({} shading points in {} batches; visibility {:.3} s, shading {:.3} s summed over threads)",
            fb.width,
            fb.height,
            s.wall.as_secs_f64(),
            s.shaded_points,
            s.batches,
            s.visibility.as_secs_f64(),
            s.shading.as_secs_f64()
        );
        for w in &written {
            eprintln!("wrote {} ({})", w.path.display(), w.mode);
        }
        if let Some(png) = &options.png {
            eprintln!("wrote {} (png preview)", png.display());
        }
        if let Some(dfb) = &options.dfb {
            eprintln!("wrote {} (deep framebuffer, {} cache channels)", dfb.display(), prepared.cache.channels);
        }
    }
    0
}

fn progress_bar(quiet: bool) -> ProgressBar {
    let bar = ProgressBar::with_draw_target(None, ProgressDrawTarget::hidden());
    if !quiet {
        bar.set_style(
            ProgressStyle::with_template("rendering {bar:40} {pos}/{len} tiles, {elapsed} elapsed, eta {eta}")
                .unwrap_or_else(|_| ProgressStyle::default_bar()),
        );
    }
    bar
}

/// A RIB diagnostic with the line it is about.
fn rib_frame(d: &rib::Diagnostic) -> String {
    let source = std::fs::read(d.file.as_str()).map(|b| String::from_utf8_lossy(&b).into_owned()).unwrap_or_default();
    let offset = byte_offset(&source, d.line, d.col);
    let file = SimpleFile::new(d.file.to_string(), source);
    let mut frame = match d.severity {
        rib::Severity::Error => Frame::error(),
        rib::Severity::Warning => Frame::warning(),
        rib::Severity::Note => Frame::note(),
    }
    .with_code(d.code)
    .with_message(&d.message)
    .with_labels(vec![Label::primary((), offset..offset)]);
    if let Some(help) = &d.help {
        frame = frame.with_note(format!("help: {help}"));
    }
    term::emit_into_string(&term::Config::default(), &file, &frame)
        .unwrap_or_else(|_| format!("{}:{}:{}: {}\n", d.file, d.line, d.col, d.message))
}

/// The byte offset of a 1-based line and (character) column.
fn byte_offset(text: &str, line: u32, col: u32) -> usize {
    let mut start = 0;
    for _ in 1..line.max(1) {
        match text[start..].find('\n') {
            Some(i) => start += i + 1,
            None => return text.len(),
        }
    }
    let line_text = &text[start..];
    start + line_text.char_indices().nth(col.saturating_sub(1) as usize).map_or(line_text.len(), |(i, _)| i)
}

fn report_shader_error(loaded: &render::LoadedScene, e: &ShaderError) {
    let referenced = match e {
        ShaderError::NotFound { name, .. }
        | ShaderError::NoSuchShader { name, .. }
        | ShaderError::Compile { name, .. } => first_use(&loaded.scene, name),
    };
    let at = referenced.map(|l| format!("{l}: ")).unwrap_or_default();
    eprintln!("{at}error[shader]: {e}");
    if let ShaderError::Compile { errors, .. } = e {
        for d in errors {
            eprint!("{}", crate::render::render(loaded.shaders.database(), d));
        }
    }
}

/// Where the scene first names a shader.
fn first_use(scene: &rib::Scene, name: &str) -> Option<rib::Location> {
    let lights = scene.lights.iter().map(|l| &l.shader);
    let attrs = scene.attributes.iter().flat_map(|a| a.surface.iter().chain(a.displacement.iter()));
    lights.chain(attrs).find(|s| s.name == name).map(|s| s.location.clone())
}

fn report_runtime_error(loaded: &render::LoadedScene, e: &render::ShadeError) {
    let message = format!("{} (shading pixel {}, {})", e.error.message, e.pixel.0, e.pixel.1);
    match loaded.shaders.locate(&e.shader, e.error.at) {
        Some(range) => {
            let d = syntax::Diagnostic::error("runtime-error", range, message)
                .with_help("the host renderer stops at the first runtime error so that no image is silently wrong");
            eprint!("{}", crate::render::render(loaded.shaders.database(), &d));
        }
        None => eprintln!("error[runtime-error]: in shader `{}`: {message}", e.shader.name),
    }
}
