//! The binding layout of a generated module: which f32 words of the three buffers hold what.
//!
//! - **Per-point inputs** (`@binding(0)`, read-only storage), structure of arrays: word `w` of slot `s` for point
//!   `i` is at `(s.offset + w) * n + i`. The surface's globals (those it names and those its built-ins and lights
//!   read: `P`, `N`, `E`, `Ng`, …) and its varying parameters.
//! - **Uniforms** (`@binding(1)`, read-only storage): word 0 is the point count `n` (as u32 bits); then the
//!   surface's uniform parameters, every light's parameters, uniform globals (`E`, `time`, …) and the coordinate
//!   systems the shaders name (each 32 words: the matrix to "current", then its inverse). Every parameter has a
//!   *bound* flag word: 0 means "not bound: compute the shader's default", as the interpreter does. Last, when
//!   the module has lights, the light mask ([`SlotKind::LightMask`]: one word per light, 0 = on), so that a
//!   dispatch can run any subset of the lights (the re-render engine's contribution caching).
//! - **Outputs** (`@binding(2)`, read-write storage), structure of arrays like the inputs: `Ci`, `Oi`, the
//!   surface's output parameters, and the error word (see [`ERROR_BITS`]).

use hir::Type;
use smol_str::SmolStr;

/// Which shader of the module a slot belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum ShaderRef {
    Surface,
    /// The light at this index of the `lights` given to `generate`.
    Light(usize),
}

#[derive(Debug, Clone, PartialEq, Eq)]
pub enum SlotKind {
    /// A global variable of the surface (`P`, `N`, `Ci`, …).
    Global,
    /// A shader parameter.
    Param(ShaderRef),
    /// A coordinate system: `None` for scene-wide names ("world", "camera", a `CoordinateSystem`), `Some` for
    /// "shader" and "object" of that shader. 32 words: to "current", then from "current".
    Space(Option<ShaderRef>),
    /// The per-point error word (outputs only).
    Error,
    /// The light mask (uniforms only): one word per light of the module, in `lights` order; 0.0 (the default)
    /// runs the light, any other value makes the module behave as if the light were not in the scene.
    LightMask,
}

/// One named value in a buffer.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Slot {
    pub kind: SlotKind,
    pub name: SmolStr,
    pub ty: Type,
    /// The first word (for per-point buffers: the first component row).
    pub offset: u32,
    pub words: u32,
    /// The uniform word that says whether a parameter is bound (1.0) or takes its default (0.0).
    pub flag: Option<u32>,
}

/// Bits of the per-point error word: the interpreter would have stopped the shader with a runtime error here.
pub const ERROR_BITS: &[(u32, &str)] = &[
    (1, "an array index outside the array"),
    (2, "the inverse of a singular matrix"),
    (4, "a component index outside the value"),
    (8, "a texture option out of range (a negative or infinite blur or width, samples outside 1 to 256)"),
    (
        16,
        "a one-point texture lookup in a light whose light-loop point is not the pixel's P (the GPU evaluates \
         the lookup's coordinates at the neighbouring pixels' P for the footprint)",
    ),
    (32, "a shadow() lookup of a map that is not a shadow map"),
    (64, "an environment() lookup of a cube-face map (only lat-long maps are read)"),
    (128, "a lookup of a map whose name, chosen at run time, is empty"),
    (
        256,
        "a map channel that is not a channel number (negative, 65536 or more, NaN), or a channel of a shadow map other than 0",
    ),
];

#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct Layout {
    pub point_inputs: Vec<Slot>,
    /// Words per point in the input buffer.
    pub point_words: u32,
    pub uniforms: Vec<Slot>,
    /// Words of the uniform buffer (word 0, the point count, included).
    pub uniform_words: u32,
    pub outputs: Vec<Slot>,
    /// Words per point in the output buffer.
    pub output_words: u32,
}

impl Layout {
    pub(crate) fn new() -> Layout {
        Layout { uniform_words: 1, ..Layout::default() }
    }

    /// The light mask: one uniform word per light (0.0 runs it); `None` for a module without lights.
    pub fn light_mask(&self) -> Option<&Slot> {
        self.uniforms.iter().find(|s| s.kind == SlotKind::LightMask)
    }

    pub fn point_input(&self, name: &str) -> Option<&Slot> {
        self.point_inputs.iter().find(|s| s.name == name)
    }

    pub fn output(&self, name: &str) -> Option<&Slot> {
        self.outputs.iter().find(|s| s.name == name)
    }

    /// The parameter slot of `shader` called `name`, per point or uniform.
    pub fn param(&self, shader: ShaderRef, name: &str) -> Option<&Slot> {
        self.point_inputs.iter().chain(&self.uniforms).find(|s| s.kind == SlotKind::Param(shader) && s.name == name)
    }

    pub(crate) fn add_point(&mut self, kind: SlotKind, name: &str, ty: Type) -> u32 {
        let words = crate::types::words(ty);
        let offset = self.point_words;
        self.point_words += words;
        self.point_inputs.push(Slot { kind, name: SmolStr::new(name), ty, offset, words, flag: None });
        offset
    }

    pub(crate) fn add_uniform(&mut self, kind: SlotKind, name: &str, ty: Type, words: u32) -> u32 {
        let offset = self.uniform_words;
        self.uniform_words += words;
        self.uniforms.push(Slot { kind, name: SmolStr::new(name), ty, offset, words, flag: None });
        offset
    }

    pub(crate) fn add_flag(&mut self) -> u32 {
        self.uniform_words += 1;
        self.uniform_words - 1
    }

    pub(crate) fn add_output(&mut self, kind: SlotKind, name: &str, ty: Type) -> u32 {
        let words = crate::types::words(ty).max(1);
        let offset = self.output_words;
        self.output_words += words;
        self.outputs.push(Slot { kind, name: SmolStr::new(name), ty, offset, words, flag: None });
        offset
    }
}
