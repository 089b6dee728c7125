//! Contribution caching (thesis §3): for a material whose outputs are proven sums of per-light terms
//! (`specialize::light_additivity_with`), an edit re-runs the re-render program with the edited light alone — one
//! light's work, not every light's.
//!
//! Writing `out(S)` for the outputs with the light set `S`, additivity gives `out(S) = out(∅) + Σₖ (out({k}) −
//! out(∅))`, so replacing light `k` by its edited version `k'` changes the outputs by `out({k'}) − out({k})`. The
//! deep framebuffer holds `out` with every light as recorded (the reference beauty), so a frame is
//! `reference + Σ over edited lights (out({k'}) − out({k}))`, summed in f64: lights never edited cost nothing (no
//! shading when the engine opens), and an edited light runs alone at its recorded version once (kept) and at each
//! new version. The analysis proves the sum equal to the program's output with every light in exact arithmetic; in
//! floating point they differ by round-off (the engine tests bound it against full renders). Materials it cannot
//! prove keep light-result caching (`cache.rs`), which is exact for any shader.

use interp::{Instance, RuntimeError};

/// The outputs of one run of a batch: `Ci` and `Oi` per pixel.
#[derive(Debug, Clone, Default)]
pub(crate) struct Outputs {
    pub(crate) ci: Vec<[f32; 3]>,
    pub(crate) oi: Vec<[f32; 3]>,
}

/// A light of a material for one frame: its instance and version now, and as the deep framebuffer recorded it.
pub(crate) struct FrameLight<'a> {
    pub(crate) now: &'a Instance,
    pub(crate) version: u64,
    pub(crate) recorded: &'a Instance,
    pub(crate) recorded_version: u64,
}

/// The kept runs of one batch, per light of the material.
#[derive(Default)]
pub(crate) struct BatchContributions {
    /// The outputs with the light alone as recorded (kept from its first edit on).
    recorded: Vec<Option<Outputs>>,
    /// The version it last ran at, and the outputs with it alone then.
    edited: Vec<Option<(u64, Outputs)>>,
}

/// What one frame of a batch cost.
pub(crate) struct Combined {
    pub(crate) outputs: Outputs,
    /// Runs of the program this frame (each with one light).
    pub(crate) run: u64,
    /// Lights whose contribution came from the reference or a kept run.
    pub(crate) cached: u64,
}

fn finite(o: &Outputs) -> bool {
    o.ci.iter().chain(&o.oi).all(|c| c.iter().all(|v| v.is_finite()))
}

impl BatchContributions {
    /// Bytes held, for reports.
    pub(crate) fn approx_bytes(&self) -> usize {
        let size = |o: &Outputs| (o.ci.len() + o.oi.len()) * 12;
        self.recorded.iter().flatten().map(size).sum::<usize>()
            + self.edited.iter().flatten().map(|(_, o)| size(o)).sum::<usize>()
    }

    /// The batch's outputs with `lights`, from `reference` (the recorded outputs with every light, these pixels):
    /// runs `shade` with single lights, as the module doc says. `None` when a value it would sum is not finite:
    /// a sum with infinities is not what the program computes, so the caller evaluates every light.
    pub(crate) fn frame(
        &mut self,
        lights: &[FrameLight<'_>],
        reference: &Outputs,
        mut shade: impl FnMut(&[Instance]) -> Result<Outputs, RuntimeError>,
    ) -> Result<Option<Combined>, RuntimeError> {
        self.recorded.resize_with(lights.len(), || None);
        self.edited.resize_with(lights.len(), || None);
        let (mut run, mut cached) = (0, 0);
        let mut edited: Vec<usize> = Vec::new();
        for (k, light) in lights.iter().enumerate() {
            if light.version == light.recorded_version {
                cached += 1;
                continue;
            }
            if self.recorded[k].is_none() {
                self.recorded[k] = Some(shade(std::slice::from_ref(light.recorded))?);
                run += 1;
            }
            if self.edited[k].as_ref().is_some_and(|(v, _)| *v == light.version) {
                cached += 1;
            } else {
                self.edited[k] = Some((light.version, shade(std::slice::from_ref(light.now))?));
                run += 1;
            }
            edited.push(k);
        }
        let pairs: Vec<(&Outputs, &Outputs)> = edited
            .iter()
            .map(|&k| {
                let recorded = self.recorded[k].as_ref().expect("set above");
                let edited = &self.edited[k].as_ref().expect("set above").1;
                (edited, recorded)
            })
            .collect();
        if !finite(reference) || !pairs.iter().all(|(a, b)| finite(a) && finite(b)) {
            return Ok(None);
        }
        let outputs = Outputs {
            ci: sum(&reference.ci, pairs.iter().map(|(a, b)| (a.ci.as_slice(), b.ci.as_slice()))),
            oi: sum(&reference.oi, pairs.iter().map(|(a, b)| (a.oi.as_slice(), b.oi.as_slice()))),
        };
        Ok(Some(Combined { outputs, run, cached }))
    }
}

/// `start + Σ (plus − minus)` per pixel and channel, in f64.
fn sum<'a>(start: &[[f32; 3]], terms: impl Iterator<Item = (&'a [[f32; 3]], &'a [[f32; 3]])> + Clone) -> Vec<[f32; 3]> {
    start
        .iter()
        .enumerate()
        .map(|(i, s)| {
            let mut out = [s[0] as f64, s[1] as f64, s[2] as f64];
            for (plus, minus) in terms.clone() {
                for c in 0..3 {
                    out[c] += plus[i][c] as f64 - minus[i][c] as f64;
                }
            }
            out.map(|v| v as f32)
        })
        .collect()
}

/// A frame from kept outputs with no light (`base`) and each light alone: `base + Σ (one − base)` in f64, or
/// `None` when one is not finite (the caller then evaluates every light). The GPU path's contribution caching.
pub(crate) fn combine(base: &Outputs, alone: &[&Outputs]) -> Option<Outputs> {
    if !finite(base) || !alone.iter().all(|o| finite(o)) {
        return None;
    }
    Some(Outputs {
        ci: sum(&base.ci, alone.iter().map(|o| (o.ci.as_slice(), base.ci.as_slice()))),
        oi: sum(&base.oi, alone.iter().map(|o| (o.oi.as_slice(), base.oi.as_slice()))),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_frame_runs_only_edited_lights_and_sums_their_changes_on_the_reference() {
        let mut kept = BatchContributions::default();
        let program = std::sync::Arc::new(test_program());
        let recorded = [
            Instance::new(program.clone(), shadeops::matrix::IDENTITY),
            Instance::new(program.clone(), shadeops::matrix::IDENTITY),
        ];
        let brighter = Instance::new(program, shadeops::matrix::scaling([2.0, 2.0, 2.0]));
        // A fake shader: Ci = 1 + Σ over its lights of 2 (4 for the scaled light), per pixel; the reference is
        // the recorded scene's: 1 + 2 + 2.
        let runs = std::cell::Cell::new(0);
        let shade = |lights: &[Instance]| {
            runs.set(runs.get() + 1);
            let v = 1.0 + lights.iter().map(|l| if l.shader_to_current[0] > 1.0 { 4.0 } else { 2.0 }).sum::<f32>();
            Ok(Outputs { ci: vec![[v; 3]; 4], oi: vec![[1.0; 3]; 4] })
        };
        let reference = Outputs { ci: vec![[5.0; 3]; 4], oi: vec![[1.0; 3]; 4] };
        let light = |now: &'static str, version| -> FrameLight<'_> {
            let (k, now) = if now == "a" {
                (0, &recorded[0])
            } else if now == "b" {
                (1, &recorded[1])
            } else {
                (1, &brighter)
            };
            FrameLight { now, version, recorded: &recorded[k], recorded_version: k as u64 + 1 }
        };
        // Nothing edited: the reference, no run.
        let first = kept.frame(&[light("a", 1), light("b", 2)], &reference, shade).unwrap().unwrap();
        assert_eq!((first.run, first.cached, runs.get()), (0, 2, 0));
        assert_eq!(first.outputs.ci[0], [5.0; 3]);
        // Light 1 edited: it runs as recorded (kept) and as edited: 5 + (5 − 3).
        let second = kept.frame(&[light("a", 1), light("brighter", 3)], &reference, shade).unwrap().unwrap();
        assert_eq!((second.run, second.cached, runs.get()), (2, 1, 2));
        assert_eq!(second.outputs.ci[3], [7.0; 3]);
        assert_eq!(second.outputs.oi[3], [1.0; 3]);
        // Another version of the same edit: only the edited run again.
        let third = kept.frame(&[light("a", 1), light("brighter", 4)], &reference, shade).unwrap().unwrap();
        assert_eq!((third.run, runs.get()), (1, 3));
        // An infinite contribution: the caller must evaluate every light.
        let infinite = |_: &[Instance]| Ok(Outputs { ci: vec![[f32::INFINITY; 3]; 4], oi: vec![[1.0; 3]; 4] });
        assert!(kept.frame(&[light("a", 1), light("brighter", 5)], &reference, infinite).unwrap().is_none());
    }

    fn test_program() -> interp::Program {
        let text = "light l() { }";
        let parse = syntax::parse_file(text);
        let lowered = hir::lower_shader(&parse.tree(), 0);
        interp::Program::new(std::sync::Arc::new(hir::check_shader(&lowered)))
    }
}
