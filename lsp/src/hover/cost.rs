//! Instruction counts in words, for hovers (the cost model is `analysis::expr_cost`; rules in docs/profiles.md).

use analysis::Counts;

/// "6 instructions (5 arithmetic, 1 texture lookup)"; "no instructions" when free.
pub(crate) fn describe(counts: &Counts) -> String {
    let plural = |n: u32, one: &str, many: &str| format!("{n} {}", if n == 1 { one } else { many });
    if counts.instructions == 0 {
        return "no instructions".to_string();
    }
    let mut parts = Vec::new();
    if counts.arithmetic > 0 {
        let mut part = format!("{} arithmetic", counts.arithmetic);
        if counts.unhandled > 0 {
            part.push_str(&format!(" ({} with no GPU equivalent)", counts.unhandled));
        }
        parts.push(part);
    }
    if counts.texture > 0 {
        parts.push(plural(counts.texture, "texture lookup", "texture lookups"));
    }
    if counts.conditionals > 0 {
        parts.push(plural(counts.conditionals, "conditional", "conditionals"));
    }
    if counts.loops > 0 {
        parts.push(plural(counts.loops, "loop", "loops"));
    }
    for (name, &n) in &counts.message_passing {
        parts.push(format!("{} `{name}`", plural(n, "message-passing call", "message-passing calls")));
    }
    if counts.dso > 0 {
        parts.push(plural(counts.dso, "DSO shadeop", "DSO shadeops"));
    }
    format!("{} ({})", plural(counts.instructions, "instruction", "instructions"), parts.join(", "))
}
