//! Static/dynamic analysis of RSL shaders (thesis §4.3.1): which expressions depend on the parameters being edited.
//!
//! A data-flow graph is built per shader over the typed HIR (`graph`): a node per expression and per variable
//! definition, a root node *dynamic* with edges to the seeds (`seeds`), and call/return edges labelled with their
//! call site. Dynamic = reachable from the root along paths whose call/return labels match (`cfl`: Reps–Horwitz–
//! Sagiv tabulation with summary edges); the context-insensitive variant ignores the labels. The result is data
//! (`Analysis`): the specializer, the back ends and the editor consume it and never re-derive it.
//!
//! Invariants: no salsa, no files, no LSP; a pure function of a `hir::TypedShader` and a `SeedSet`.

pub mod cfl;
mod graph;

pub use graph::{ShaderGraph, build, solve};
pub mod profile;
mod result;
pub mod seeds;

pub use profile::{CalleeBodies, Counts, Profile, expr_cost, profile, profile_with};
pub use result::{Analysis, CachePoint, CallContext, DefSite, Definition, NodeRef, Stats, Status, Step, Witness};
pub use seeds::{SeedMode, SeedSet};

/// Analysis options.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Options {
    /// Match call and return labels (the thesis' analysis); `false` ignores them, for comparison.
    pub context_sensitive: bool,
}

impl Default for Options {
    fn default() -> Self {
        Options { context_sensitive: true }
    }
}

/// Analyses one checked shader with the given seeds.
pub fn analyze(shader: &hir::TypedShader, seeds: &SeedSet, options: Options) -> Analysis {
    graph::analyze(shader, seeds, options)
}
