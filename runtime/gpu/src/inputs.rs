//! The three buffers of a module's layout, filled by name: per-point inputs and uniforms in, outputs back.

use shadeops::M44;
use wgsl::{Layout, ShaderRef, Slot, SlotKind};

/// What one dispatch reads: `n` points' inputs (structure of arrays) and the uniform words.
#[derive(Debug, Clone)]
pub struct Inputs {
    pub n: usize,
    pub points: Vec<f32>,
    pub uniforms: Vec<f32>,
    /// The texture buffer (`@binding(3)`): [`crate::pack_maps`] of the module's `textures`, in that order.
    pub textures: Vec<f32>,
    layout: Layout,
}

impl Inputs {
    /// Inputs for `n` points: every parameter unbound (its default is computed), `Cs`, `Os` and `Oi` white, other
    /// globals zero, every coordinate system the identity, every light on.
    pub fn new(layout: &Layout, n: usize) -> Inputs {
        let mut inputs = Inputs {
            n,
            points: vec![0.0; layout.point_words as usize * n],
            uniforms: vec![0.0; layout.uniform_words as usize],
            textures: Vec::new(),
            layout: layout.clone(),
        };
        inputs.uniforms[0] = f32::from_bits(n as u32);
        for name in ["Cs", "Os", "Oi"] {
            if layout.point_input(name).is_some() {
                for i in 0..n {
                    inputs.set_global(name, i, &[1.0; 3]);
                }
            }
        }
        let spaces: Vec<Slot> =
            layout.uniforms.iter().filter(|s| matches!(s.kind, SlotKind::Space(_))).cloned().collect();
        for s in spaces {
            inputs.write_space(&s, &shadeops::matrix::IDENTITY);
        }
        inputs
    }

    pub fn layout(&self) -> &Layout {
        &self.layout
    }

    /// A per-point global (`P`, `N`, …) at point `i`; ignored when the module does not read it.
    pub fn set_global(&mut self, name: &str, i: usize, value: &[f32]) {
        if let Some(slot) =
            self.layout.point_inputs.iter().find(|s| s.kind == SlotKind::Global && s.name == name).cloned()
        {
            self.write_point(&slot, i, value);
        } else if let Some(slot) =
            self.layout.uniforms.iter().find(|s| s.kind == SlotKind::Global && s.name == name).cloned()
        {
            self.uniforms[slot.offset as usize..(slot.offset + slot.words) as usize]
                .copy_from_slice(&value[..slot.words as usize]);
        }
    }

    /// A per-point global at every point: `values` holds the `n` values one after the other (a uniform global
    /// takes the first). Returns false when the module does not read it.
    pub fn set_global_points(&mut self, name: &str, values: &[f32]) -> bool {
        if let Some(slot) =
            self.layout.point_inputs.iter().find(|s| s.kind == SlotKind::Global && s.name == name).cloned()
        {
            let w = slot.words as usize;
            for i in 0..self.n.min(values.len() / w.max(1)) {
                self.write_point(&slot, i, &values[i * w..(i + 1) * w]);
            }
            true
        } else if self.layout.uniforms.iter().any(|s| s.kind == SlotKind::Global && s.name == name) {
            self.set_global(name, 0, values);
            true
        } else {
            false
        }
    }

    fn write_point(&mut self, slot: &Slot, i: usize, value: &[f32]) {
        for (w, x) in value.iter().take(slot.words as usize).enumerate() {
            self.points[(slot.offset as usize + w) * self.n + i] = *x;
        }
    }

    /// Binds a parameter: `values` holds one value (uniform) or `n` values one after the other (per point,
    /// for varying surface parameters). Returns false when the module has no such parameter.
    pub fn bind_param(&mut self, shader: ShaderRef, name: &str, values: &[f32]) -> bool {
        let Some(slot) = self.layout.param(shader, name).cloned() else { return false };
        let w = slot.words as usize;
        let per_point = self.layout.point_inputs.contains(&slot);
        if per_point {
            for i in 0..self.n {
                let v = if values.len() >= w * self.n { &values[i * w..(i + 1) * w] } else { &values[..w] };
                self.write_point(&slot, i, v);
            }
        } else {
            self.uniforms[slot.offset as usize..slot.offset as usize + w].copy_from_slice(&values[..w]);
        }
        if let Some(flag) = slot.flag {
            self.uniforms[flag as usize] = 1.0;
        }
        true
    }

    /// The lights this dispatch runs (the module's light mask, `wgsl::SlotKind::LightMask`): `None` every light
    /// (the default), `Some(ks)` only the lights at those indices of the module's `lights` — the others behave
    /// as if they were not in the scene. A module without lights ignores it.
    pub fn set_lights(&mut self, only: Option<&[usize]>) {
        let Some(slot) = self.layout.light_mask().cloned() else { return };
        for k in 0..slot.words as usize {
            let on = only.is_none_or(|ks| ks.contains(&k));
            self.uniforms[slot.offset as usize + k] = if on { 0.0 } else { 1.0 };
        }
    }

    /// A coordinate system's matrix to "current" (its inverse is computed here, in f64 as the interpreter does).
    /// `owner` is `None` for scene-wide names, `Some` for "shader" and "object" of one shader.
    pub fn set_space(&mut self, owner: Option<ShaderRef>, name: &str, to_current: &M44) {
        let slots: Vec<Slot> = self
            .layout
            .uniforms
            .iter()
            .filter(|s| s.kind == SlotKind::Space(owner) && s.name == name)
            .cloned()
            .collect();
        for s in slots {
            self.write_space(&s, to_current);
        }
    }

    /// The names of the coordinate systems the module reads.
    pub fn spaces(&self) -> Vec<(Option<ShaderRef>, String)> {
        self.layout
            .uniforms
            .iter()
            .filter_map(|s| match s.kind {
                SlotKind::Space(owner) => Some((owner, s.name.to_string())),
                _ => None,
            })
            .collect()
    }

    fn write_space(&mut self, slot: &Slot, m: &M44) {
        // A singular matrix has no inverse: NaN, and the interpreter would stop where it is used.
        let inv = shadeops::matrix::inverse(m).unwrap_or([f32::NAN; 16]);
        let o = slot.offset as usize;
        self.uniforms[o..o + 16].copy_from_slice(m);
        self.uniforms[o + 16..o + 32].copy_from_slice(&inv);
    }
}

/// What a dispatch wrote: per point, `Ci`, `Oi`, the surface's output parameters and the error bits.
#[derive(Debug, Clone)]
pub struct Outputs {
    pub n: usize,
    pub data: Vec<f32>,
    pub layout: Layout,
}

impl Outputs {
    /// The value of output `name` at point `i`.
    pub fn get(&self, name: &str, i: usize) -> Option<Vec<f32>> {
        let slot = self.layout.output(name)?;
        Some((0..slot.words as usize).map(|w| self.data[(slot.offset as usize + w) * self.n + i]).collect())
    }

    /// The error bits at point `i` (`wgsl::ERROR_BITS`): nonzero where the interpreter would have stopped.
    pub fn error(&self, i: usize) -> u32 {
        self.get("error", i).map_or(0, |v| v[0] as u32)
    }
}
