//! What every scene key means and which values it allows, for `repro
//! scene`. The ranges are those the scenes' `validate` enforces (the named
//! errors of a bad value repeat them); a unit test checks that every key of
//! every committed scene has an entry here.

use serde_yaml_ng::Value;

/// `(pattern, meaning, allowed)`. A pattern is a dotted key in which `*`
/// matches one segment and a leading `**.` any number of leading segments.
const KEYS: &[(&str, &str, &str)] = &[
    (
        "target",
        "the target this scene belongs to",
        "the target's id",
    ),
    (
        "seed",
        "base seed; every replica's stream derives from it and the replica's coordinates",
        "0 ..= 2^64 - 1",
    ),
    (
        "physics.eta",
        "coefficient of normal restitution of every pair",
        "(0, 1]",
    ),
    ("physics.mass_a", "mass of the light species a", "(0, inf)"),
    ("physics.mass_b", "mass of the heavy species b", "(0, inf)"),
    (
        "physics.energy_a",
        "heating energy of species a (unit of energy)",
        "(0, inf)",
    ),
    (
        "physics.energy_ratios",
        "heating cases E_b/E_a, one run each",
        "a non-empty list of values in (0, inf)",
    ),
    ("system.lx", "box width, periodic, in diameters", "[4, 1e5]"),
    (
        "system.lz",
        "box height between the walls, in diameters",
        "[2, inf)",
    ),
    (
        "system.n_per_species",
        "discs of each species (or give system.area_fraction)",
        "[2, inf), area fraction below 0.7",
    ),
    (
        "system.area_fraction",
        "area fraction of the discs; sets their number (instead of n_per_species)",
        "(0, 0.7)",
    ),
    (
        "system.heavy_fraction",
        "share of heavy discs (species b) among all",
        "(0, 1), at least 2 discs of each species; default 1/2",
    ),
    (
        "system.cell_size",
        "minimum cell width of the engine's cell list, in diameters",
        "[1, inf)",
    ),
    (
        "boxes.lx",
        "width of every box, periodic, in diameters",
        "[4, inf)",
    ),
    (
        "boxes.heights",
        "box heights Lz, one set of runs each",
        "a strictly increasing list of heights from 4 to 1e5 diameters",
    ),
    (
        "boxes.area_fraction",
        "area fraction of the discs in every box (sets their number)",
        "(0, 0.7)",
    ),
    (
        "boxes.heavy_fraction",
        "share of heavy discs (species b)",
        "(0, 1); default 1/2",
    ),
    (
        "boxes.cell_size",
        "minimum cell width of the engine's cell list, in diameters",
        "[1, inf)",
    ),
    (
        "boxes",
        "the boxes pictured, each a system block (lx, lz, n_per_species, cell_size)",
        "a non-empty list",
    ),
    ("wall", "thermal wall form", "gaussian | maxwell"),
    (
        "walls",
        "thermal wall forms, the first the paper's, the others variants",
        "a non-empty list of gaussian | maxwell",
    ),
    ("profile.bins", "profile bins across the height", "[4, 1e5]"),
    (
        "profile.bins_per_diameter",
        "profile bins per diameter of height",
        "(0, inf), 8 to 1e5 bins a box",
    ),
    (
        "profile.snapshot_interval",
        "time between the snapshots of the transverse structure (height study)",
        "(0, inf)",
    ),
    (
        "profile.x_bins_per_diameter",
        "bins of the aligned transverse density per diameter of width",
        "[0.01, 10]",
    ),
    (
        "controls",
        "runs beside the height study, each with a name and some of eta, wall, lx, heights, energy_ratios replaced",
        "a list; names of lower-case letters, digits and _, not main, each once",
    ),
    (
        "profile.sampling",
        "how profiles are sampled: exact time averages or snapshots",
        "time_average | snapshots",
    ),
    (
        "profile.sample_interval",
        "time between snapshots",
        "(0, inf), only with sampling: snapshots",
    ),
    ("bins", "profile bins across the height", "[4, inf)"),
    ("sample_interval", "time between snapshots", "(0, inf)"),
    (
        "q.q_max",
        "largest collision count q resolved (larger q pooled in one overflow bin)",
        "[1, inf)",
    ),
    (
        "q.l_bin",
        "width of the bins of the distance l from the last wall, in diameters",
        "(0, inf)",
    ),
    (
        "q.l_ratio",
        "the heating case whose P(l | q) is drawn",
        "one of physics.energy_ratios",
    ),
    (
        "q.p_l_q_bounds",
        "boundaries of the q ranges of P(l | q)",
        "a strictly increasing list of counts from 0",
    ),
    (
        "q.onset_windows",
        "edges of the windows of q whose gamma is compared with the plateau's (the last edge is the plateau's lower end)",
        "an increasing list of at least two counts ending at q.plateau's lower end",
    ),
    (
        "q.plateau",
        "q range [from, to] averaged for the plateau gamma",
        "[from, to] with from < to <= q_max",
    ),
    (
        "model2.n_total",
        "particles 2N of the random-collision model (panel a)",
        "even, [4, inf)",
    ),
    (
        "model2.n_total_large",
        "particles 2N of the second, larger system (panel b)",
        "even, [4, inf)",
    ),
    (
        "model2.heatings_per_step",
        "particles H reheated each step",
        "[1, 2N]",
    ),
    (
        "model2.q_avg",
        "collisions per particle between heatings, q_avg = 2C/H",
        "a list of values in (0, inf)",
    ),
    (
        "model2.heating_study",
        "optional: model 2 at 2N = model2.n_total and one q_avg with several H, every heating case",
        "a map with q_avg and heatings_per_step; leave out for no study",
    ),
    (
        "model2.heating_study.q_avg",
        "q_avg = 2C/H of the heating study",
        "(0, inf), with q_avg * H / 2 whole for every H listed",
    ),
    (
        "model2.heating_study.heatings_per_step",
        "the numbers H of particles reheated a step that the study compares",
        "a non-empty, strictly increasing list of whole numbers in [1, 2N]",
    ),
    (
        "model2.pair_selection",
        "how model 2 picks its colliding pairs",
        "uniform | relative_speed",
    ),
    (
        "model3.curve_points",
        "points of the model-3 curves",
        "[2, inf)",
    ),
    (
        "model3.monte_carlo_q_avg",
        "q_avg of the model-3 Monte Carlo check points",
        "a list of values in (0, inf)",
    ),
    (
        "model3.partner",
        "the partner's species in model 3",
        "other_particles (p = N/(2N-1)) | half (p = 1/2)",
    ),
    (
        "sweep.parameter",
        "the physical parameter swept",
        "energy_ratio | eta | mass_b",
    ),
    (
        "sweep.values",
        "the swept values",
        "a strictly increasing list in the parameter's range",
    ),
    (
        "sweep.from",
        "first value of a swept range",
        "in the parameter's range, below sweep.to",
    ),
    (
        "sweep.to",
        "last value of a swept range",
        "in the parameter's range",
    ),
    ("sweep.points", "values in a swept range", "[2, inf)"),
    ("sweep.spacing", "spacing of a swept range", "log | linear"),
    (
        "equilibrium.energy",
        "energy of both species and both walls (elastic equilibrium)",
        "(0, inf)",
    ),
    (
        "equilibrium.velocity_bins",
        "bins of the velocity histogram",
        "even, [4, inf)",
    ),
    (
        "equilibrium.velocity_range",
        "half-width of the velocity histogram",
        "(0, inf)",
    ),
    (
        "energy_balance.walls",
        "wall forms of the energy-balance check",
        "a non-empty list of gaussian | maxwell",
    ),
    (
        "collision_frequency.temperature",
        "temperature of the periodic box",
        "(0, inf)",
    ),
    (
        "haff.mass",
        "disc mass of the one-species cooling box",
        "(0, inf)",
    ),
    (
        "haff.fit",
        "range of zeta0 t fitted",
        "[start, end] with 0 <= start < end",
    ),
    (
        "haff.samples",
        "temperature samples over the run",
        "[2, inf)",
    ),
    (
        "cooling.snapshots_per_collision",
        "samples of gamma per collision per disc",
        "(0, inf)",
    ),
    (
        "dsmc.n_per_species",
        "particles of each species in DSMC",
        "[2, inf)",
    ),
    (
        "**.box.discs",
        "discs in the periodic box",
        "even whole numbers >= 4, a side of at least 4 d",
    ),
    (
        "**.box.area_fraction",
        "area fraction of the periodic box",
        "(0, 0.5]",
    ),
    (
        "**.box.cell_size",
        "minimum cell width, in diameters",
        "[1, inf)",
    ),
    (
        "**.system.lx",
        "box width, periodic, in diameters",
        "[4, inf)",
    ),
    (
        "**.system.lz",
        "box height between the walls, in diameters",
        "[2, inf)",
    ),
    (
        "**.system.n_per_species",
        "discs of each species",
        "[2, inf), area fraction below 0.7",
    ),
    (
        "**.system.cell_size",
        "minimum cell width, in diameters",
        "[1, inf)",
    ),
    (
        "**.eta",
        "coefficient of normal restitution",
        "(0, 1), or a list of such values",
    ),
    (
        "**.window",
        "sampled window [from, to], in collisions per disc",
        "[from, to] with 0 <= from < to",
    ),
    ("**.bins", "histogram or profile bins", "[4, inf)"),
    ("**.sample_interval", "time between samples", "(0, inf)"),
    (
        "quality.*.replicas",
        "independent replicas (the degrees of freedom of every error)",
        "[2, inf)",
    ),
    (
        "quality.*.warmup_collisions_per_disc_per_lz2",
        "warm-up, discarded: collisions per disc per (Lz/d)^2",
        "[0, inf)",
    ),
    (
        "quality.*.warmup_*",
        "warm-up, discarded, in the units of its name",
        "[0, inf)",
    ),
    (
        "quality.*.sample_*",
        "sampled length, in the units of its name (doubled by `repro bench accuracy`)",
        "(0, inf)",
    ),
    (
        "quality.*.model2_warmup_heatings",
        "model-2 warm-up, discarded, in heatings per particle",
        "[0, inf)",
    ),
    (
        "quality.*.monte_carlo_sweeps",
        "model-3 Monte Carlo sweeps",
        "[1, inf)",
    ),
];

fn matches(pattern: &str, key: &str) -> bool {
    let k: Vec<&str> = key.split('.').collect();
    let (any_prefix, p) = match pattern.strip_prefix("**.") {
        Some(rest) => (true, rest.split('.').collect::<Vec<_>>()),
        None => (false, pattern.split('.').collect()),
    };
    if k.len() < p.len() || (!any_prefix && k.len() != p.len()) {
        return false;
    }
    let tail = &k[k.len() - p.len()..];
    p.iter().zip(tail).all(|(p, k)| match p.strip_suffix('*') {
        Some(stem) => k.starts_with(stem),
        None => p == k,
    })
}

/// The meaning and allowed values of `key`, if documented.
pub fn lookup(key: &str) -> Option<(&'static str, &'static str)> {
    KEYS.iter()
        .find(|(p, _, _)| matches(p, key))
        .map(|(_, m, a)| (*m, *a))
}

/// Every leaf of the scene tree `text` (lists are leaves): its dotted key
/// and value, in file order.
pub fn leaves(text: &str) -> Result<Vec<(String, String)>, serde_yaml_ng::Error> {
    fn walk(v: &Value, key: String, out: &mut Vec<(String, String)>) {
        match v {
            Value::Mapping(m) => {
                for (k, x) in m {
                    let name = k.as_str().map_or_else(|| format!("{k:?}"), str::to_string);
                    let full = if key.is_empty() {
                        name
                    } else {
                        format!("{key}.{name}")
                    };
                    walk(x, full, out);
                }
            }
            other => out.push((key, flow(other))),
        }
    }
    /// A value on one line, lists in brackets.
    fn flow(v: &Value) -> String {
        match v {
            Value::Sequence(items) => {
                format!(
                    "[{}]",
                    items.iter().map(flow).collect::<Vec<_>>().join(", ")
                )
            }
            other => serde_yaml_ng::to_string(other)
                .map(|s| s.trim_end().replace('\n', " "))
                .unwrap_or_default(),
        }
    }
    let tree: Value = serde_yaml_ng::from_str(text)?;
    let mut out = Vec::new();
    walk(&tree, String::new(), &mut out);
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_key_of_every_committed_scene_is_documented() {
        let dir = crate::scene::project_root().join("paper").join("scenes");
        let mut missing = Vec::new();
        for entry in std::fs::read_dir(&dir).unwrap() {
            let path = entry.unwrap().path();
            let text = std::fs::read_to_string(&path).unwrap();
            for (key, _) in leaves(&text).unwrap() {
                if lookup(&key).is_none() {
                    missing.push(format!("{}: {key}", path.display()));
                }
            }
        }
        assert!(
            missing.is_empty(),
            "undocumented keys:\n{}",
            missing.join("\n")
        );
    }

    #[test]
    fn patterns_match_by_segment() {
        assert!(matches("quality.*.replicas", "quality.paper.replicas"));
        assert!(matches(
            "quality.*.sample_*",
            "quality.quick.sample_collisions"
        ));
        assert!(matches("**.box.discs", "haff.box.discs"));
        assert!(!matches("physics.eta", "haff.eta"));
        assert!(matches("**.eta", "haff.eta"));
        assert!(!matches("system.lx", "equilibrium.system.lx"));
    }
}
