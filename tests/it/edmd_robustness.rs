//! Event-driven engine: invariants over long runs, momentum conservation,
//! time rebasing, the TC guard and collapse detection, dense starts.

use repro::paper;

use crate::common::{periodic, start};
use repro::models::edmd::config::DEFAULT_CELL_SIZE;
use repro::models::edmd::engine::Stop;
use repro::models::edmd::{Config, Edmd, EngineError, init, invariants};
use repro::seeds;

#[test]
fn paper_scene_keeps_its_invariants() {
    let mut sim = start(
        &paper::edmd_config(200, 5.0, DEFAULT_CELL_SIZE),
        [1.0, 5.0],
        1,
        &[],
    );
    for _ in 0..100 {
        sim.run(Stop::Collisions(10_000), &mut ()).unwrap();
        sim.synchronise();
        invariants::check(&sim).unwrap();
    }
    let c = sim.counts();
    assert_eq!(c.collisions, 1_000_000);
    assert!(c.wall_events > 0 && c.cell_events > 0);
}

#[test]
fn discs_at_rest_stop_with_no_events_not_a_hang() {
    for cfg in [
        periodic(50, 0.1, 0.9, 5.0),
        paper::edmd_config(50, 5.0, DEFAULT_CELL_SIZE),
    ] {
        let mut rng = seeds::rng(3, &[]);
        let mut discs = init::place(&cfg, [1.0, 1.0], &mut rng).unwrap().discs;
        for d in &mut discs {
            d.v = [0.0, 0.0];
        }
        let mut sim = Edmd::new(cfg, discs, rng);
        // A time limit, so that an engine that queues events at infinity
        // fails here instead of hanging.
        assert_eq!(
            sim.run(Stop::Time(10.0), &mut ()),
            Err(EngineError::NoEvents)
        );
        assert_eq!(sim.counts().cell_events, 0);
    }
}

#[test]
fn a_disc_with_a_nan_state_is_frozen_not_a_spin() {
    // A broken state (here a NaN velocity) must not make its disc cross
    // cells at once, forever, at the same time: the run would hang (it did,
    // before exit_time mapped NaN to never). The NaN component gets no
    // events, and the others go on. Run in a thread, so that a regression
    // fails instead of hanging.
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let cfg = paper::edmd_config(200, 5.0, DEFAULT_CELL_SIZE);
        let mut rng = seeds::rng(4, &[]);
        let mut discs = init::place(&cfg, [1.0, 5.0], &mut rng).unwrap().discs;
        discs[7].v[0] = f64::NAN;
        let mut sim = Edmd::new(cfg, discs, rng);
        let result = sim.run(Stop::Time(20.0), &mut ());
        tx.send((result, sim.time(), sim.counts().collisions))
            .unwrap();
    });
    let (result, time, collisions) = rx
        .recv_timeout(std::time::Duration::from_secs(60))
        .expect("the run hung");
    assert_eq!(result, Ok(()));
    assert_eq!(time, 20.0);
    assert!(collisions > 100, "{collisions} collisions");
}

#[test]
fn momentum_is_conserved_in_the_periodic_box() {
    // 4000 discs at eta = 0.999: 2500 collisions per disc cool the gas by
    // exp(-(1 - eta^2) 2500 / 2) ~ 0.08 and leave it far from clustering.
    let mut sim = start(&periodic(4000, 0.1, 0.999, 5.0), [1.0, 1.0], 2, &[]);
    let p0 = sim.momentum();
    let scale: f64 = sim
        .discs()
        .iter()
        .map(|d| {
            let m = sim.config().mass[d.species as usize];
            m * d.speed2().sqrt()
        })
        .sum();
    for _ in 0..10 {
        sim.run(Stop::Collisions(1_000_000), &mut ()).unwrap();
    }
    let p1 = sim.momentum();
    let drift = (p1[0] - p0[0]).hypot(p1[1] - p0[1]) / scale;
    assert!(
        drift < 1e-12,
        "relative momentum drift {drift:e} over 1e7 collisions"
    );
    sim.synchronise();
    invariants::check(&sim).unwrap();
}

#[test]
fn time_rebases_keep_long_runs_exact() {
    // Many rebases (every 1000 time units): the run stays overlap-free and
    // the absolute time keeps advancing.
    let mut sim = start(
        &paper::edmd_config(200, 5.0, DEFAULT_CELL_SIZE),
        [1.0, 5.0],
        3,
        &[],
    );
    let mut last = sim.time();
    for _ in 0..20 {
        sim.run(Stop::Time(2500.0), &mut ()).unwrap();
        assert!(sim.time() > last + 2499.0);
        last = sim.time();
        sim.synchronise();
        invariants::check(&sim).unwrap();
    }
}

#[test]
fn collapse_is_reported_not_hung_and_the_tc_guard_prevents_it() {
    // Dense, very inelastic, periodic: cooling drives inelastic collapse.
    let cfg = periodic(400, 0.5, 0.3, 5.0);
    let mut sim = start(&cfg, [1.0, 1.0], 4, &[]);
    let err = sim.run(Stop::Collisions(50_000_000), &mut ()).unwrap_err();
    assert!(matches!(err, EngineError::Collapse { .. }), "{err}");
    assert!(err.to_string().contains("TC guard"));
    let guarded = Config {
        tc: Some(1e-6),
        ..cfg
    };
    let mut sim = start(&guarded, [1.0, 1.0], 4, &[]);
    sim.run(Stop::Collisions(2_000_000), &mut ()).unwrap();
    sim.synchronise();
    invariants::check(&sim).unwrap();
}

#[test]
fn too_dense_for_random_insertion_falls_back_to_a_lattice() {
    let cfg = periodic(400, 0.75, 1.0, 5.0);
    let mut rng = seeds::rng(5, &[]);
    let p = init::place(&cfg, [1.0, 1.0], &mut rng).unwrap();
    assert!(p.lattice);
    let mut sim = Edmd::new(cfg, p.discs, rng);
    invariants::check(&sim).unwrap();
    sim.run(Stop::Collisions(100_000), &mut ()).unwrap();
    sim.synchronise();
    invariants::check(&sim).unwrap();
    let impossible = periodic(400, 0.9, 1.0, 5.0);
    assert!(init::place(&impossible, [1.0, 1.0], &mut seeds::rng(5, &[])).is_err());
}
