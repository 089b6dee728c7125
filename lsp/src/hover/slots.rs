//! Where a cache point lives in the deep framebuffer: the specializer's slots (`specialize::Slot`, written by the
//! precompute shader's `output varying __cache_N` parameters) and the `cache.NNN` channels the renderer stores
//! them in. The channels follow runtime/render/src/dfb.rs: the precompute shader's non-array `output varying`
//! parameters in declaration order — the shader's own first, then the slots — a float taking one channel, a
//! triple or color three, a matrix sixteen.

use db::ShaderLoc;
use hir::{Body, Expr, ExprId, ShaderKind, VarKind};
use rustc_hash::FxHashMap;
use smol_str::SmolStr;

use crate::context::FileCtx;

/// One slot and its channels.
pub(crate) struct SlotPlace {
    pub index: usize,
    /// The precompute shader's parameter (`__cache_4`).
    pub param: String,
    pub ty: hir::Type,
    pub first_channel: usize,
    pub components: usize,
    /// A global's value on entry (`Cs`), rather than an expression of the body.
    pub global: Option<SmolStr>,
}

impl SlotPlace {
    /// "`cache.012`–`cache.014`" (one name for a float).
    pub fn channels(&self) -> String {
        let name = |c: usize| format!("`cache.{c:03}`");
        match self.components {
            0 => "no channel".to_string(),
            1 => name(self.first_channel),
            n => format!("{}–{}", name(self.first_channel), name(self.first_channel + n - 1)),
        }
    }

    /// "slot 4 (`__cache_4`, normal): channels `cache.012`–`cache.014`".
    pub fn describe(&self) -> String {
        let what = match &self.global {
            Some(g) => format!(", `{g}` on entry"),
            None => String::new(),
        };
        format!("slot {} (`{}`, {}{what}): channels {}", self.index, self.param, self.ty, self.channels())
    }
}

/// The slots of one surface shader's specialization.
pub(crate) struct CacheLayout {
    pub slots: Vec<SlotPlace>,
    by_expr: FxHashMap<ExprId, Vec<usize>>,
    by_global: FxHashMap<SmolStr, usize>,
}

impl CacheLayout {
    /// The slots that hold `expr` (one per call path it is cached on), or, for a read of a global whose value on
    /// entry the re-render takes from a slot, that slot.
    pub fn slots_of(&self, body: &Body, expr: ExprId) -> Vec<&SlotPlace> {
        if let Some(found) = self.by_expr.get(&expr) {
            return found.iter().map(|&i| &self.slots[i]).collect();
        }
        if (u32::from(expr.into_raw()) as usize) < body.exprs.len()
            && let Expr::Var(var) = body.exprs[expr]
            && matches!(body.vars[var].kind, VarKind::Global { .. })
            && let Some(&i) = self.by_global.get(&body.vars[var].name)
        {
            return vec![&self.slots[i]];
        }
        Vec::new()
    }
}

/// The specialization's slots of shader `loc`, or why there are none (not a surface shader, or what the
/// specializer refused).
pub(crate) fn cache_layout(ctx: &FileCtx<'_>, loc: ShaderLoc<'_>) -> Result<CacheLayout, String> {
    let typed = db::check_shader(ctx.db, loc);
    let body = &typed.body;
    if body.shader.kind != ShaderKind::Surface {
        return Err(format!(
            "{} shaders are not specialized: only surfaces cache values in the deep framebuffer",
            body.shader.kind.name()
        ));
    }
    let specialized = db::shader_specialization(ctx.db, ctx.db.analysis_request(loc, true)).as_ref()?;
    // The shader's own `output varying` parameters take the first channels.
    let mut channel: usize = body
        .shader
        .params
        .iter()
        .map(|p| &body.vars[p.var])
        .filter(|v| matches!(v.kind, VarKind::ShaderParam { output: true }))
        .filter(|v| v.detail() == hir::Detail::Varying)
        .map(|v| v.ty.image_channels())
        .sum();
    let mut layout = CacheLayout { slots: Vec::new(), by_expr: FxHashMap::default(), by_global: FxHashMap::default() };
    for slot in &specialized.slots {
        let components = slot.ty.image_channels();
        let at = layout.slots.len();
        let global = match &slot.source {
            specialize::SlotSource::Expr { expr, .. } => {
                layout.by_expr.entry(*expr).or_default().push(at);
                None
            }
            specialize::SlotSource::Global(name) => {
                layout.by_global.insert(name.clone(), at);
                Some(name.clone())
            }
            // A coordinate-system matrix: no expression of the shader to hover.
            specialize::SlotSource::Space { .. } => None,
        };
        layout.slots.push(SlotPlace {
            index: slot.index,
            param: slot.name(),
            ty: slot.ty,
            first_channel: channel,
            components,
            global,
        });
        channel += components;
    }
    Ok(layout)
}
