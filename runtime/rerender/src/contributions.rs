//! Contribution caching (thesis §3): for a material whose outputs are proven sums of per-light terms
//! (`specialize::light_additivity`), each light's contribution to `Ci`/`Oi` is kept per pixel, so an edit re-runs
//! the re-render program with the edited light alone — one light's work, not every light's.
//!
//! Per batch: `out(∅)`, the outputs with no light, and `out({k})` for each light `k` of the material, tagged with the
//! light's version. A frame is `out(∅) + Σₖ (out({k}) − out(∅))`, summed in f64; a light whose version changed (an
//! edit, a move) runs again, alone. The analysis proves the sum equals the program's output with every light in
//! exact arithmetic; in floating point they differ by round-off (the engine tests bound it against full renders).
//! Materials it cannot prove keep light-result caching (`cache.rs`), which is exact for any shader.

use interp::{Instance, RuntimeError};

/// The outputs of one run of a batch: `Ci` and `Oi` per pixel.
#[derive(Debug, Clone, Default)]
pub(crate) struct Outputs {
    pub(crate) ci: Vec<[f32; 3]>,
    pub(crate) oi: Vec<[f32; 3]>,
}

/// The kept runs of one batch.
#[derive(Default)]
pub(crate) struct BatchContributions {
    /// The outputs with no light.
    base: Option<Outputs>,
    /// Per light of the material: the version it ran at, and the outputs with that light alone.
    alone: Vec<Option<(u64, Outputs)>>,
}

/// What one frame of a batch cost.
pub(crate) struct Combined {
    pub(crate) outputs: Outputs,
    /// Lights run this frame (each alone).
    pub(crate) run: u64,
    /// Lights whose kept contribution was used.
    pub(crate) cached: u64,
}

impl BatchContributions {
    /// Bytes held, for reports.
    pub(crate) fn approx_bytes(&self) -> usize {
        let size = |o: &Outputs| (o.ci.len() + o.oi.len()) * 12;
        self.base.as_ref().map_or(0, size) + self.alone.iter().flatten().map(|(_, o)| size(o)).sum::<usize>()
    }

    /// The batch's outputs with every light of `lights` (whose versions are `versions`): runs `shade` with no light
    /// (once) and with each light whose kept run is missing or of another version, alone. `None` when a kept output
    /// is not finite: a sum of infinities is not what the program computes, so the caller evaluates every light.
    pub(crate) fn frame(
        &mut self,
        lights: &[Instance],
        versions: &[u64],
        mut shade: impl FnMut(&[Instance]) -> Result<Outputs, RuntimeError>,
    ) -> Result<Option<Combined>, RuntimeError> {
        if self.base.is_none() {
            self.base = Some(shade(&[])?);
        }
        self.alone.resize_with(lights.len(), || None);
        let (mut run, mut cached) = (0, 0);
        for (k, light) in lights.iter().enumerate() {
            let current = self.alone[k].as_ref().is_some_and(|(version, _)| Some(version) == versions.get(k));
            if current {
                cached += 1;
                continue;
            }
            let outputs = shade(std::slice::from_ref(light))?;
            self.alone[k] = Some((versions.get(k).copied().unwrap_or(0), outputs));
            run += 1;
        }
        let base = self.base.as_ref().expect("set above");
        let alone: Vec<&Outputs> = self.alone.iter().flatten().map(|(_, o)| o).collect();
        let finite = |o: &Outputs| o.ci.iter().chain(&o.oi).all(|c| c.iter().all(|v| v.is_finite()));
        if !finite(base) || !alone.iter().all(|o| finite(o)) {
            return Ok(None);
        }
        let outputs = Outputs {
            ci: sum(&base.ci, alone.iter().map(|o| o.ci.as_slice())),
            oi: sum(&base.oi, alone.iter().map(|o| o.oi.as_slice())),
        };
        Ok(Some(Combined { outputs, run, cached }))
    }
}

/// A frame from kept outputs, as [`BatchContributions::frame`] combines them: `base + Σ (one − base)` in f64, or
/// `None` when one is not finite (the caller then evaluates every light). The GPU path's contribution caching.
pub(crate) fn combine(base: &Outputs, alone: &[&Outputs]) -> Option<Outputs> {
    let finite = |o: &Outputs| o.ci.iter().chain(&o.oi).all(|c| c.iter().all(|v| v.is_finite()));
    if !finite(base) || !alone.iter().all(|o| finite(o)) {
        return None;
    }
    Some(Outputs {
        ci: sum(&base.ci, alone.iter().map(|o| o.ci.as_slice())),
        oi: sum(&base.oi, alone.iter().map(|o| o.oi.as_slice())),
    })
}

/// `base + Σ (one − base)` per pixel and channel, in f64.
fn sum<'a>(base: &[[f32; 3]], alone: impl Iterator<Item = &'a [[f32; 3]]> + Clone) -> Vec<[f32; 3]> {
    base.iter()
        .enumerate()
        .map(|(i, b)| {
            let mut out = [b[0] as f64, b[1] as f64, b[2] as f64];
            for one in alone.clone() {
                for c in 0..3 {
                    out[c] += one[i][c] as f64 - b[c] as f64;
                }
            }
            out.map(|v| v as f32)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_frame_runs_only_lights_whose_version_changed() {
        let mut kept = BatchContributions::default();
        let lights = vec![
            Instance::new(std::sync::Arc::new(test_program()), shadeops::matrix::IDENTITY),
            Instance::new(std::sync::Arc::new(test_program()), shadeops::matrix::IDENTITY),
        ];
        // A fake shader: Ci = 1 + (number of lights) × 2, per pixel.
        let runs = std::cell::Cell::new(0);
        let shade = |lights: &[Instance]| {
            runs.set(runs.get() + 1);
            let v = 1.0 + 2.0 * lights.len() as f32;
            Ok(Outputs { ci: vec![[v; 3]; 4], oi: vec![[1.0; 3]; 4] })
        };
        let first = kept.frame(&lights, &[1, 2], shade).unwrap().unwrap();
        assert_eq!((first.run, first.cached, runs.get()), (2, 0, 3));
        assert_eq!(first.outputs.ci[0], [5.0; 3]);
        assert_eq!(first.outputs.oi[0], [1.0; 3]);
        let second = kept.frame(&lights, &[1, 3], shade).unwrap().unwrap();
        assert_eq!((second.run, second.cached, runs.get()), (1, 1, 4));
        assert_eq!(second.outputs.ci[3], [5.0; 3]);
        // An infinite contribution: the caller must evaluate every light.
        let infinite = |_: &[Instance]| Ok(Outputs { ci: vec![[f32::INFINITY; 3]; 4], oi: vec![[1.0; 3]; 4] });
        assert!(kept.frame(&lights, &[4, 5], infinite).unwrap().is_none());
    }

    fn test_program() -> interp::Program {
        let text = "light l() { }";
        let parse = syntax::parse_file(text);
        let lowered = hir::lower_shader(&parse.tree(), 0);
        interp::Program::new(std::sync::Arc::new(hir::check_shader(&lowered)))
    }
}
