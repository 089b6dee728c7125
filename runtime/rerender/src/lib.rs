//! The re-render engine (issue 5, thesis §3 and §5): light edits previewed from the deep framebuffer. It opens
//! the deep framebuffer the host renderer wrote with each material's precompute shader, compiles each
//! material's re-render program (carried as RSL text in the file), rebuilds the lights from the recorded scene,
//! and renders each edit on the CPU through the RSL interpreter — the same semantics as the reference render —
//! evaluating only the edited light: for materials proven to be sums of per-light terms the other lights'
//! contributions are kept per pixel (`contributions.rs`); for the others, the other lights' results come from the
//! light cache (`cache.rs`), exact for any shader.
//!
//! - [`Engine`] (`engine.rs`): open, render an edit list to a [`Frame`], batches on rayon.
//! - [`Edit`] (`edit.rs`): `LIGHT.PARAM=VALUE`, checked against the light shader.
//! - [`scene`]: the `relit:scene` JSON read back.
//! - [`verify`]: random edits, reference renders with the host renderer, and the error statistics of
//!   `relit verify`.
//!
//! - [`gpu_backend`]: the GPU path (`Engine::attach_gpu`, `Engine::render_gpu`): one wgpu dispatch per material,
//!   materials the WGSL back end refuses on the CPU path with the reasons.
//!
//! Invariants: the CPU path is deterministic (any thread count gives the same bits); every problem is an [`Error`] with
//! a stable code and a message that says what to do.

pub mod cache;
pub mod compile;
mod contributions;
pub mod edit;
pub mod engine;
pub mod gpu_backend;
pub mod scene;
mod setup;
pub mod verify;

use std::fmt;

pub use edit::{Edit, EditError, EditValue};
pub use engine::{Engine, EngineOptions, Frame, FrameStats};
pub use gpu_backend::{Fallback, GpuContext, NoAdapter};

/// A problem of the engine: a stable kebab-case code and what went wrong.
#[derive(Debug, Clone, PartialEq)]
pub struct Error {
    pub code: &'static str,
    pub message: String,
}

impl Error {
    pub fn new(code: &'static str, message: impl Into<String>) -> Error {
        Error { code, message: message.into() }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "error[{}]: {}", self.code, self.message)
    }
}

impl std::error::Error for Error {}
