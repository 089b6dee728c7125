//! The WGSL back end: a typed surface shader and the light shaders it is run with become one WGSL compute module
//! that shades one point per invocation with exactly the interpreter's (`runtime/interp`) semantics, plus the
//! binding layout the executor (`runtime/gpu`) fills. Every module is validated with naga before it is returned.
//!
//! What cannot run on a GPU (processing of non-constant strings, ray tracing, DSO shadeops, derivatives of varying
//! values, texture lookups for now) is an [`Unsupported`] at the source construct with the reason, never a
//! silently different result. `README.md` beside this file has the RSL→WGSL mapping and the numeric notes.
//!
//! Invariants: no GPU, no files; a pure function of the typed HIR and the [`Options`].

mod consts;
mod emit;
mod layout;
mod module;
mod prelude;
mod types;

use hir::{ExprId, StmtId};
use smol_str::SmolStr;

pub use layout::{ERROR_BITS, Layout, ShaderRef, Slot, SlotKind};
pub use module::{NEIGHBOUR_INPUTS, generate};

/// Invocations per workgroup of the generated entry point.
pub const WORKGROUP_SIZE: u32 = 64;

/// What `generate` needs besides the shaders.
#[derive(Debug, Clone)]
pub struct Options {
    /// Values of string parameters (light-type selectors, map and space names): strings are compile-time
    /// constants, so a scene's bindings are given here; a parameter without one takes its default.
    pub string_params: Vec<(ShaderRef, SmolStr, SmolStr)>,
    /// Generates `texture()` lookups (`emit/texture.rs`); off, they are refused (the material renders on the
    /// CPU). On by default; [`Options::texture_lookups_from_env`] is the switch users have.
    pub texture_lookups: bool,
    /// Values of string-array parameters (`shadowmaps[]`), as `string_params`.
    pub string_array_params: Vec<(ShaderRef, SmolStr, Vec<SmolStr>)>,
    /// Values of uniform float parameters for this frame. They stay uniforms of the module (an edit binds a new
    /// value without generating again), except where a branch that holds a construct the GPU cannot run is
    /// decided by them (`if (debug != 0) printf(…)`-style switches, `if (raytraceshadows != 0) …`): that branch
    /// is decided here, and `Module::assumed` lists the values it assumed.
    pub float_params: Vec<(ShaderRef, SmolStr, f32)>,
}

impl Default for Options {
    fn default() -> Options {
        Options {
            string_params: Vec::new(),
            texture_lookups: true,
            string_array_params: Vec::new(),
            float_params: Vec::new(),
        }
    }
}

impl Options {
    /// Whether `texture()` runs on the GPU for this process: yes unless `RELIT_GPU_TEXTURES=0` (lavapipe takes
    /// ~25 s to compile the production key light's module with its lookups; this sends those materials to the
    /// CPU instead). The engine and the language server both ask this, so the editor's warnings match.
    pub fn texture_lookups_from_env() -> bool {
        std::env::var_os("RELIT_GPU_TEXTURES").is_none_or(|v| v != "0")
    }

    pub fn with_string(mut self, shader: ShaderRef, name: &str, value: &str) -> Options {
        self.string_params.push((shader, SmolStr::new(name), SmolStr::new(value)));
        self
    }
}

/// A generated, validated module.
#[derive(Debug, Clone)]
pub struct Module {
    /// The WGSL text: prelude, shader functions and the `main` entry point.
    pub source: String,
    pub layout: Layout,
    /// The string table: a string value `k` at run time is `strings[k]`.
    pub strings: Vec<SmolStr>,
    /// The texture maps the module reads, by name: map `k`'s header is at word `8 k` of the texture buffer
    /// (`@binding(3)`, see `gpu::pack_maps`). Empty when the module does no lookups (no binding 3 then).
    pub textures: Vec<SmolStr>,
    /// The float parameter values (shader, parameter, value) some branch was decided by (see
    /// `Options::float_params`): binding another value to one of them needs a new module.
    pub assumed: Vec<(ShaderRef, SmolStr, f32)>,
}

/// Where in a shader an unsupported construct is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum At {
    Expr(ExprId),
    Stmt(StmtId),
    /// The shader as a whole (or the generated module, for an internal validation failure).
    Shader,
}

/// A construct that cannot run on the GPU, and why.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Unsupported {
    pub shader: SmolStr,
    pub at: At,
    pub reason: String,
}

/// Parses and validates WGSL text with naga; the error is naga's report.
pub fn validate(source: &str) -> Result<(), String> {
    let module = naga::front::wgsl::parse_str(source).map_err(|e| e.emit_to_string(source))?;
    let mut validator =
        naga::valid::Validator::new(naga::valid::ValidationFlags::all(), naga::valid::Capabilities::default());
    validator.validate(&module).map_err(|e| e.emit_to_string(source))?;
    Ok(())
}

/// The prelude every module starts with (buffer bindings and the RSL library), for tests that call library
/// functions directly from a kernel of their own (`runtime/gpu/tests/prelude_accuracy.rs`).
pub fn prelude() -> String {
    prelude::text()
}
