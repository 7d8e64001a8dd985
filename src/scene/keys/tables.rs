//! The key tables, one a scene type; keys two scene types share are
//! defined once and listed in both. [`TABLES`] orders them for lookup:
//! specific patterns before the `**.` ones that would also match them.

use super::{
    Key, POSITIVE, Range, at_least, closed, even, key, key_with, open, open_closed, whole, whole_in,
};

/// Largest box side, in diameters.
pub(crate) const MAX_SIDE: f64 = 1e5;
/// Most discs of a box.
pub(crate) const MAX_DISCS: u64 = 10_000_000;

/// Why the box's disc count is bounded.
const ENGINE_LIMIT: &str = "the engine's 32-bit indices and memory";

/// Keys every scene type, or several, has.
pub mod common {
    use super::*;

    /// `target`.
    pub const TARGET: Key = key_with(
        "target",
        "the target this scene belongs to",
        Range::Words,
        "the target's id",
    );
    /// `seed`.
    pub const SEED: Key = key_with(
        "seed",
        "base seed; every replica's stream derives from it and the replica's coordinates",
        Range::Words,
        "0 ..= 2^64 - 1",
    );
    /// `wall`.
    pub const WALL: Key = key_with(
        "wall",
        "thermal wall form",
        Range::Words,
        "gaussian | maxwell",
    );
    /// Profile bins of a fixed count.
    pub const BINS: Key = key("**.bins", "profile bins across the height", whole(4));
    /// Snapshot intervals.
    pub const SAMPLE_INTERVAL: Key = key("**.sample_interval", "time between snapshots", POSITIVE);

    /// The table.
    pub const TABLE: &[&Key] = &[&TARGET, &SEED, &WALL, &BINS, &SAMPLE_INTERVAL];
}

/// The `physics` block.
pub mod physics {
    use super::*;

    /// `physics.eta`.
    pub const ETA: Key = key(
        "physics.eta",
        "coefficient of normal restitution of every pair",
        open_closed(0.0, 1.0),
    );
    /// `physics.mass_a`.
    pub const MASS_A: Key = key("physics.mass_a", "mass of the light species a", POSITIVE);
    /// `physics.mass_b`.
    pub const MASS_B: Key = key("physics.mass_b", "mass of the heavy species b", POSITIVE);
    /// `physics.energy_a`.
    pub const ENERGY_A: Key = key(
        "physics.energy_a",
        "heating energy of species a (unit of energy)",
        POSITIVE,
    );
    /// `physics.energy_ratios`, each element.
    pub const ENERGY_RATIOS: Key = key_with(
        "physics.energy_ratios",
        "heating cases E_b/E_a, one run each",
        POSITIVE,
        "a non-empty list of values in {}",
    );

    /// The table.
    pub const TABLE: &[&Key] = &[&ETA, &MASS_A, &MASS_B, &ENERGY_A, &ENERGY_RATIOS];
}

/// The box of an event-driven scene, at `system` or below another block.
pub mod system {
    use super::*;

    /// Width.
    pub const LX: Key = key(
        "**.system.lx",
        "box width, periodic, in diameters",
        closed(4.0, MAX_SIDE),
    );
    /// Height.
    pub const LZ: Key = key(
        "**.system.lz",
        "box height between the walls, in diameters",
        closed(2.0, MAX_SIDE),
    );
    /// Discs of each species.
    pub const N_PER_SPECIES: Key = key_with(
        "**.system.n_per_species",
        "discs of each species (or give system.area_fraction)",
        whole_in(2, MAX_DISCS / 2),
        "{}, area fraction below 0.7",
    )
    .because(ENGINE_LIMIT);
    /// Area fraction.
    pub const AREA_FRACTION: Key = key(
        "**.system.area_fraction",
        "area fraction of the discs; sets their number (instead of n_per_species)",
        open(0.0, 0.7),
    );
    /// Share of heavy discs.
    pub const HEAVY_FRACTION: Key = key_with(
        "**.system.heavy_fraction",
        "share of heavy discs (species b) among all",
        open(0.0, 1.0),
        "{}, at least 2 discs of each species; default 1/2",
    );
    /// Cell width.
    pub const CELL_SIZE: Key = key(
        "**.system.cell_size",
        "minimum cell width of the engine's cell list, in diameters",
        at_least(1.0),
    );

    /// The table.
    pub const TABLE: &[&Key] = &[
        &LX,
        &LZ,
        &N_PER_SPECIES,
        &AREA_FRACTION,
        &HEAVY_FRACTION,
        &CELL_SIZE,
    ];
}

/// The `quality` block's run lengths.
pub mod quality {
    use super::*;

    /// Replicas.
    pub const REPLICAS: Key = key(
        "quality.*.replicas",
        "independent replicas (the degrees of freedom of every error)",
        whole(2),
    );
    /// The event-driven warm-up.
    pub const WARMUP_PER_LZ2: Key = key(
        "quality.*.warmup_collisions_per_disc_per_lz2",
        "warm-up, discarded: collisions per disc per (Lz/d)^2",
        at_least(0.0),
    );
    /// A floor on sampled collisions, zero for none.
    pub const SAMPLE_COLLISIONS: Key = key(
        "quality.*.sample_collisions",
        "floor on the sampled collisions of a replica (0: none)",
        at_least(0.0),
    );
    /// Any other warm-up.
    pub const WARMUP: Key = key(
        "quality.*.warmup_*",
        "warm-up, discarded, in the units of its name",
        at_least(0.0),
    );
    /// Any other sampled length.
    pub const SAMPLE: Key = key(
        "quality.*.sample_*",
        "sampled length, in the units of its name (doubled by `repro bench accuracy`)",
        POSITIVE,
    );
    /// Model-2 warm-up.
    pub const MODEL2_WARMUP: Key = key(
        "quality.*.model2_warmup_heatings",
        "model-2 warm-up, discarded, in heatings per particle",
        at_least(0.0),
    );
    /// Model-3 sweeps.
    pub const MONTE_CARLO_SWEEPS: Key = key(
        "quality.*.monte_carlo_sweeps",
        "model-3 Monte Carlo sweeps",
        whole(1),
    );

    /// The table.
    pub const TABLE: &[&Key] = &[
        &REPLICAS,
        &WARMUP_PER_LZ2,
        &SAMPLE_COLLISIONS,
        &WARMUP,
        &SAMPLE,
        &MODEL2_WARMUP,
        &MONTE_CARLO_SWEEPS,
    ];
}

/// The `sweep` block.
pub mod sweep {
    use super::*;

    /// The parameter.
    pub const PARAMETER: Key = key_with(
        "sweep.parameter",
        "the physical parameter swept",
        Range::Words,
        "energy_ratio | eta | mass_b",
    );
    /// A list.
    pub const VALUES: Key = key_with(
        "sweep.values",
        "the swept values",
        Range::Words,
        "a strictly increasing list in the parameter's range",
    );
    /// A range's start.
    pub const FROM: Key = key_with(
        "sweep.from",
        "first value of a swept range",
        Range::Words,
        "in the parameter's range, below sweep.to",
    );
    /// A range's end.
    pub const TO: Key = key_with(
        "sweep.to",
        "last value of a swept range",
        Range::Words,
        "in the parameter's range",
    );
    /// A range's points.
    pub const POINTS: Key = key("sweep.points", "values in a swept range", whole(2));
    /// A range's spacing.
    pub const SPACING: Key = key_with(
        "sweep.spacing",
        "spacing of a swept range",
        Range::Words,
        "log | linear",
    );

    /// The table.
    pub const TABLE: &[&Key] = &[&PARAMETER, &VALUES, &FROM, &TO, &POINTS, &SPACING];
}

/// The ratio-profile scenes (`fig1`, `fig2`).
pub mod ratio_profiles {
    use super::*;

    /// Wall forms.
    pub const WALLS: Key = key_with(
        "walls",
        "thermal wall forms, the first the paper's, the others variants",
        Range::Words,
        "a non-empty list of gaussian | maxwell",
    );
    /// Bins.
    pub const BINS: Key = key(
        "profile.bins",
        "profile bins across the height",
        whole_in(4, 100_000),
    );
    /// How profiles are sampled.
    pub const SAMPLING: Key = key_with(
        "profile.sampling",
        "how profiles are sampled: exact time averages or snapshots",
        Range::Words,
        "time_average | snapshots",
    );
    /// Snapshot interval.
    pub const SAMPLE_INTERVAL: Key = key_with(
        "profile.sample_interval",
        "time between snapshots",
        POSITIVE,
        "{}, only with sampling: snapshots",
    );

    /// The table.
    pub const TABLE: &[&Key] = &[&WALLS, &BINS, &SAMPLING, &SAMPLE_INTERVAL];
}

/// The box-height study's scenes (`height`, `height_long`).
pub mod height {
    use super::*;

    /// Width; checked as the box's [`system::LX`].
    pub const LX: Key = key(
        "boxes.lx",
        "width of every box, periodic, in diameters",
        system::LX.range,
    );
    /// Heights.
    pub const HEIGHTS: Key = key_with(
        "boxes.heights",
        "box heights Lz, one set of runs each",
        closed(4.0, MAX_SIDE),
        "a non-empty, strictly increasing list of heights in {}",
    );
    /// Area fraction; checked as the box's [`system::AREA_FRACTION`].
    pub const AREA_FRACTION: Key = key(
        "boxes.area_fraction",
        "area fraction of the discs in every box (sets their number)",
        system::AREA_FRACTION.range,
    );
    /// Share of heavy discs; checked as the box's [`system::HEAVY_FRACTION`].
    pub const HEAVY_FRACTION: Key = key_with(
        "boxes.heavy_fraction",
        "share of heavy discs (species b)",
        system::HEAVY_FRACTION.range,
        "{}; default 1/2",
    );
    /// Cell width; checked as the box's [`system::CELL_SIZE`].
    pub const CELL_SIZE: Key = key(
        "boxes.cell_size",
        "minimum cell width of the engine's cell list, in diameters",
        system::CELL_SIZE.range,
    );
    /// Profile bins per diameter.
    pub const BINS_PER_DIAMETER: Key = key_with(
        "profile.bins_per_diameter",
        "profile bins per diameter of height",
        POSITIVE,
        "{}, 8 to 1e5 bins a box",
    );
    /// Snapshot interval.
    pub const SNAPSHOT_INTERVAL: Key = key(
        "profile.snapshot_interval",
        "time between the snapshots of the transverse structure (height study)",
        POSITIVE,
    );
    /// Transverse bins per diameter.
    pub const X_BINS_PER_DIAMETER: Key = key(
        "profile.x_bins_per_diameter",
        "bins of the aligned transverse density per diameter of width",
        closed(0.01, 10.0),
    );
    /// Controls.
    pub const CONTROLS: Key = key_with(
        "controls",
        "runs beside the height study, each with a name and some of eta, wall, lx, heights, energy_ratios replaced",
        Range::Words,
        "a list; names of lower-case letters, digits and _, not main, each once",
    );
    /// Reruns.
    pub const RERUNS: Key = key_with(
        "reruns",
        "points (a study's name and one of its heights) rerun with a longer warm-up",
        Range::Words,
        "a list of {study, height, warmup_factor in [1, 1000]}, each study and height once",
    );
    /// A rerun's warm-up factor: an element's field, checked by [`RERUNS`]'s
    /// range words rather than listed on its own.
    pub const WARMUP_FACTOR: Key = key(
        "reruns.warmup_factor",
        "factor on the warm-up of a rerun point",
        closed(1.0, 1000.0),
    );

    /// The table.
    pub const TABLE: &[&Key] = &[
        &LX,
        &HEIGHTS,
        &AREA_FRACTION,
        &HEAVY_FRACTION,
        &CELL_SIZE,
        &BINS_PER_DIAMETER,
        &SNAPSHOT_INTERVAL,
        &X_BINS_PER_DIAMETER,
        &CONTROLS,
        &RERUNS,
    ];
}

/// The collision-count scene (`fig3`).
pub mod fig3 {
    use super::*;

    /// Largest q.
    pub const Q_MAX: Key = key(
        "q.q_max",
        "largest collision count q resolved (larger q pooled in one overflow bin)",
        whole(2),
    );
    /// Width of the l bins.
    pub const L_BIN: Key = key(
        "q.l_bin",
        "width of the bins of the distance l from the last wall, in diameters",
        POSITIVE,
    );
    /// The heating case of P(l | q).
    pub const L_RATIO: Key = key_with(
        "q.l_ratio",
        "the heating case whose P(l | q) is drawn",
        Range::Words,
        "one of physics.energy_ratios",
    );
    /// Bounds of the q ranges of P(l | q).
    pub const P_L_Q_BOUNDS: Key = key_with(
        "q.p_l_q_bounds",
        "boundaries of the q ranges of P(l | q)",
        Range::Words,
        "a strictly increasing list of at least two counts",
    );
    /// Onset windows.
    pub const ONSET_WINDOWS: Key = key_with(
        "q.onset_windows",
        "edges of the windows of q whose gamma is compared with the plateau's (the last edge is the plateau's lower end)",
        Range::Words,
        "an increasing list of at least two counts ending at q.plateau's lower end",
    );
    /// The plateau.
    pub const PLATEAU: Key = key_with(
        "q.plateau",
        "q range [from, to] averaged for the plateau gamma",
        Range::Words,
        "[from, to] with from <= to < q_max - 1",
    );

    /// The table.
    pub const TABLE: &[&Key] = &[
        &Q_MAX,
        &L_BIN,
        &L_RATIO,
        &P_L_Q_BOUNDS,
        &ONSET_WINDOWS,
        &PLATEAU,
    ];
}

/// The random-collision models' scene (`fig4`); `model2.heatings_per_step`
/// is also the sweep's.
pub mod fig4 {
    use super::*;

    /// Why model 2 needs four particles.
    const TWO_PER_SPECIES: &str = "N >= 2 per species";

    /// 2N of panel a.
    pub const N_TOTAL: Key = key(
        "model2.n_total",
        "particles 2N of the random-collision model (panel a)",
        even(4),
    )
    .because(TWO_PER_SPECIES);
    /// 2N of panel b.
    pub const N_TOTAL_LARGE: Key = key(
        "model2.n_total_large",
        "particles 2N of the second, larger system (panel b)",
        even(4),
    )
    .because(TWO_PER_SPECIES);
    /// H. A heating picks its particle at random, so H above 2N is allowed.
    pub const HEATINGS_PER_STEP: Key = key(
        "model2.heatings_per_step",
        "particles H reheated each step",
        whole(1),
    );
    /// q_avg, each element.
    pub const Q_AVG: Key = key_with(
        "model2.q_avg",
        "collisions per particle between heatings, q_avg = 2C/H",
        POSITIVE,
        "a non-empty list of values in {}, with q_avg * H / 2 whole",
    );
    /// The heating study.
    pub const HEATING_STUDY: Key = key_with(
        "model2.heating_study",
        "optional: model 2 at 2N = model2.n_total and one q_avg with several H, every heating case",
        Range::Words,
        "a map with q_avg and heatings_per_step; leave out for no study",
    );
    /// The heating study's q_avg.
    pub const STUDY_Q_AVG: Key = key_with(
        "model2.heating_study.q_avg",
        "q_avg = 2C/H of the heating study",
        POSITIVE,
        "{}, with q_avg * H / 2 whole for every H listed",
    );
    /// The heating study's H.
    pub const STUDY_HEATINGS_PER_STEP: Key = key_with(
        "model2.heating_study.heatings_per_step",
        "the numbers H of particles reheated a step that the study compares",
        Range::Words,
        "a non-empty, strictly increasing list of whole numbers in [1, 2N]",
    );
    /// Pair selection.
    pub const PAIR_SELECTION: Key = key_with(
        "model2.pair_selection",
        "how model 2 picks its colliding pairs",
        Range::Words,
        "uniform | relative_speed",
    );
    /// Model-3 curve points.
    pub const CURVE_POINTS: Key = key(
        "model3.curve_points",
        "points of the model-3 curves",
        whole(2),
    );
    /// Model-3 Monte Carlo points, each element.
    pub const MONTE_CARLO_Q_AVG: Key = key_with(
        "model3.monte_carlo_q_avg",
        "q_avg of the model-3 Monte Carlo check points",
        POSITIVE,
        "a list of values in {}",
    );
    /// Model-3 partner.
    pub const PARTNER: Key = key_with(
        "model3.partner",
        "the partner's species in model 3",
        Range::Words,
        "other_particles (p = N/(2N-1)) | half (p = 1/2)",
    );

    /// The table.
    pub const TABLE: &[&Key] = &[
        &N_TOTAL,
        &N_TOTAL_LARGE,
        &HEATINGS_PER_STEP,
        &Q_AVG,
        &HEATING_STUDY,
        &STUDY_Q_AVG,
        &STUDY_HEATINGS_PER_STEP,
        &PAIR_SELECTION,
        &CURVE_POINTS,
        &MONTE_CARLO_Q_AVG,
        &PARTNER,
    ];
}

/// The sweep scene (`sweep_gamma`): the shared blocks and model 2's H.
pub mod sweep_gamma {
    use super::*;

    /// The table.
    pub const TABLE: &[&Key] = &[&fig4::HEATINGS_PER_STEP];
}

/// The box pictures' scene (`system`).
pub mod pictures {
    use super::*;

    /// The boxes.
    pub const BOXES: Key = key_with(
        "boxes",
        "the boxes pictured, each a system block (lx, lz, n_per_species, cell_size)",
        Range::Words,
        "a non-empty list",
    );

    /// The table.
    pub const TABLE: &[&Key] = &[&BOXES];
}

/// The engines' checks against exact results (`validation`).
pub mod validation {
    use super::*;

    /// Elastic energy.
    pub const ENERGY: Key = key(
        "equilibrium.energy",
        "energy of both species and both walls (elastic equilibrium)",
        POSITIVE,
    );
    /// Velocity histogram bins.
    pub const VELOCITY_BINS: Key = key(
        "equilibrium.velocity_bins",
        "bins of the velocity histogram",
        even(4),
    );
    /// Velocity histogram half-width.
    pub const VELOCITY_RANGE: Key = key(
        "equilibrium.velocity_range",
        "half-width of the velocity histogram",
        POSITIVE,
    );
    /// The energy balance's walls.
    pub const BALANCE_WALLS: Key = key_with(
        "energy_balance.walls",
        "wall forms of the energy-balance check",
        Range::Words,
        "a non-empty list of gaussian | maxwell",
    );
    /// The periodic box's temperature.
    pub const TEMPERATURE: Key = key(
        "collision_frequency.temperature",
        "temperature of the periodic box",
        POSITIVE,
    );
    /// Haff's mass.
    pub const HAFF_MASS: Key = key(
        "haff.mass",
        "disc mass of the one-species cooling box",
        POSITIVE,
    );
    /// Haff's fit.
    pub const HAFF_FIT: Key = key_with(
        "haff.fit",
        "range of zeta0 t fitted",
        Range::Words,
        "[start, end] with 0 <= start < end",
    );
    /// Haff's samples.
    pub const HAFF_SAMPLES: Key = key("haff.samples", "temperature samples over the run", whole(4));
    /// Snapshots of the cooling state.
    pub const SNAPSHOTS_PER_COLLISION: Key = key(
        "cooling.snapshots_per_collision",
        "samples of gamma per collision per disc",
        whole(1),
    );
    /// DSMC particles.
    pub const DSMC_N_PER_SPECIES: Key = key(
        "dsmc.n_per_species",
        "particles of each species in DSMC",
        whole(2),
    );
    /// A periodic box's discs.
    pub const BOX_DISCS: Key = key_with(
        "**.box.discs",
        "discs in the periodic box",
        even(4),
        "{}, a side of at least 4 d",
    );
    /// A periodic box's area fraction.
    pub const BOX_AREA_FRACTION: Key = key(
        "**.box.area_fraction",
        "area fraction of the periodic box",
        open_closed(0.0, 0.5),
    );
    /// A periodic box's cell width.
    pub const BOX_CELL_SIZE: Key = key(
        "**.box.cell_size",
        "minimum cell width, in diameters",
        system::CELL_SIZE.range,
    );
    /// Restitution of a cooling part.
    pub const ETA: Key = key_with(
        "**.eta",
        "coefficient of normal restitution",
        open(0.0, 1.0),
        "{}, or a list of such values",
    );
    /// A sampled window.
    pub const WINDOW: Key = key_with(
        "**.window",
        "sampled window [from, to], in collisions per disc",
        Range::Words,
        "[from, to] with 0 <= from < to",
    );

    /// The table.
    pub const TABLE: &[&Key] = &[
        &ENERGY,
        &VELOCITY_BINS,
        &VELOCITY_RANGE,
        &BALANCE_WALLS,
        &TEMPERATURE,
        &HAFF_MASS,
        &HAFF_FIT,
        &HAFF_SAMPLES,
        &SNAPSHOTS_PER_COLLISION,
        &DSMC_N_PER_SPECIES,
        &BOX_DISCS,
        &BOX_AREA_FRACTION,
        &BOX_CELL_SIZE,
        &ETA,
        &WINDOW,
    ];
}

/// Every table, in lookup order: the first key whose pattern matches is a
/// key's definition, so the `**.` patterns of `common` and `validation`
/// come after the specific keys they would also match.
pub const TABLES: &[&[&Key]] = &[
    physics::TABLE,
    system::TABLE,
    quality::TABLE,
    sweep::TABLE,
    ratio_profiles::TABLE,
    height::TABLE,
    fig3::TABLE,
    fig4::TABLE,
    sweep_gamma::TABLE,
    pictures::TABLE,
    validation::TABLE,
    common::TABLE,
];
