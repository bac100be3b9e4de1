//! Speed of the stiff integrator on standard problems; the step counts are printed once.

use criterion::{criterion_group, criterion_main, Criterion};
use tractive::sim::solver::test_problems::{Brusselator, StiffChain, VanDerPol};
use tractive::sim::solver::{
    Integrator, NoEvents, NoObserver, OdeSystem, OutputClock, Solver, SolverOptions,
};

/// Integrates `system` from `y0` over [0, t_end] with default options; returns the integrator.
fn run(system: &mut impl OdeSystem, y0: &[f64], t_end: f64) -> Integrator {
    let mut integrator = match Integrator::new(y0.len(), SolverOptions::default()) {
        Ok(integrator) => integrator,
        Err(error) => panic!("default options rejected: {error}"),
    };
    let (mut t, mut y) = (0.0, y0.to_vec());
    let mut clock = OutputClock::never();
    if let Err(error) = integrator.integrate(
        system,
        &NoEvents,
        &mut t,
        &mut y,
        t_end,
        &mut NoObserver,
        &mut clock,
    ) {
        panic!("integration failed: {error}");
    }
    integrator
}

fn van_der_pol(c: &mut Criterion) {
    let mut system = VanDerPol {
        mu: 1000.0,
        analytic_jacobian: false,
    };
    println!(
        "van der pol mu=1000 [0, 2000], FD Jacobian: {:?}",
        run(&mut system, &[2.0, 0.0], 2000.0).stats()
    );
    c.bench_function("van_der_pol_mu1000_0_2000", |b| {
        b.iter(|| run(&mut system, &[2.0, 0.0], 2000.0))
    });
}

fn stiff_chain(c: &mut Criterion) {
    let mut system = StiffChain::new(20, 1e6, 0.1);
    let y0 = vec![0.0; 20];
    println!(
        "stiff chain n=20, rates 1e6..0.1 1/s, [0, 100], FD Jacobian: {:?}",
        run(&mut system, &y0, 100.0).stats()
    );
    c.bench_function("stiff_chain_20_0_100", |b| {
        b.iter(|| run(&mut system, &y0, 100.0))
    });
}

/// The chain again, restarted 40 times (every 2.5 s) as after controller events: shows the
/// cost of the fresh Jacobian and step-size estimate at each restart.
fn stiff_chain_restarted(c: &mut Criterion) {
    let mut system = StiffChain::new(20, 1e6, 0.1);
    let y0 = vec![0.0; 20];
    let restarted = |system: &mut StiffChain| {
        let mut integrator = match Integrator::new(20, SolverOptions::default()) {
            Ok(integrator) => integrator,
            Err(error) => panic!("default options rejected: {error}"),
        };
        let (mut t, mut y) = (0.0, y0.clone());
        let mut clock = OutputClock::never();
        for k in 1..=40 {
            let t_stop = 2.5 * f64::from(k);
            if let Err(error) = integrator.integrate(
                system,
                &NoEvents,
                &mut t,
                &mut y,
                t_stop,
                &mut NoObserver,
                &mut clock,
            ) {
                panic!("integration failed: {error}");
            }
        }
        integrator
    };
    println!(
        "stiff chain n=20 [0, 100] in 40 segments: {:?}",
        restarted(&mut system).stats()
    );
    c.bench_function("stiff_chain_20_0_100_40_restarts", |b| {
        b.iter(|| restarted(&mut system))
    });
}

/// The 128-state Brusselator over [0, 10] with finite-difference Jacobians, dense (128
/// evaluations each) against coloured by its declared band (4 evaluations each); both runs
/// take the same steps.
fn brusselator(c: &mut Criterion) {
    let mut group = c.benchmark_group("brusselator_128_0_10");
    for (name, declare_sparsity) in [("dense_jacobian", false), ("coloured_jacobian", true)] {
        let mut system = Brusselator {
            points: 64,
            declare_sparsity,
        };
        let y0 = system.initial_state();
        println!(
            "brusselator N=64 (128 states) [0, 10], {name}: {:?}",
            run(&mut system, &y0, 10.0).stats()
        );
        group.bench_function(name, |b| b.iter(|| run(&mut system, &y0, 10.0)));
    }
    group.finish();
}

criterion_group!(
    benches,
    van_der_pol,
    stiff_chain,
    stiff_chain_restarted,
    brusselator
);
criterion_main!(benches);
