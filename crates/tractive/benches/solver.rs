//! Speed of the stiff integrators on standard problems; the step counts are printed once. With
//! `--features diffsol`, diffsol's BDF runs the Brusselator and Van der Pol as well.

use criterion::{criterion_group, criterion_main, Criterion};
use tractive::sim::solver::test_problems::{Brusselator, StiffChain, VanDerPol};
use tractive::sim::solver::{
    Integrator, NoEvents, NoObserver, OdeSystem, OutputClock, Solver, SolverOptions,
};

/// Our integrator for n states with default options.
fn ours(n: usize) -> Integrator {
    match Integrator::new(n, SolverOptions::default()) {
        Ok(integrator) => integrator,
        Err(error) => panic!("default options rejected: {error}"),
    }
}

/// Integrates `system` from `y0` over [0, t_end] with `solver`; returns the solver.
fn run<V: Solver>(mut solver: V, system: &mut impl OdeSystem, y0: &[f64], t_end: f64) -> V {
    let (mut t, mut y) = (0.0, y0.to_vec());
    let mut clock = OutputClock::never();
    if let Err(error) = solver.integrate(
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
    solver
}

fn van_der_pol(c: &mut Criterion) {
    let mut system = VanDerPol {
        mu: 1000.0,
        analytic_jacobian: false,
    };
    println!(
        "van der pol mu=1000 [0, 2000], FD Jacobian: {:?}",
        run(ours(2), &mut system, &[2.0, 0.0], 2000.0).stats()
    );
    c.bench_function("van_der_pol_mu1000_0_2000", |b| {
        b.iter(|| run(ours(2), &mut system, &[2.0, 0.0], 2000.0))
    });
}

fn stiff_chain(c: &mut Criterion) {
    let mut system = StiffChain::new(20, 1e6, 0.1);
    let y0 = vec![0.0; 20];
    println!(
        "stiff chain n=20, rates 1e6..0.1 1/s, [0, 100], FD Jacobian: {:?}",
        run(ours(20), &mut system, &y0, 100.0).stats()
    );
    c.bench_function("stiff_chain_20_0_100", |b| {
        b.iter(|| run(ours(20), &mut system, &y0, 100.0))
    });
}

/// The chain again, restarted 40 times (every 2.5 s) as after controller events: shows the
/// cost of the fresh Jacobian and step-size estimate at each restart.
fn stiff_chain_restarted(c: &mut Criterion) {
    let mut system = StiffChain::new(20, 1e6, 0.1);
    let y0 = vec![0.0; 20];
    let restarted = |system: &mut StiffChain| {
        let mut integrator = ours(20);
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
            run(ours(128), &mut system, &y0, 10.0).stats()
        );
        group.bench_function(name, |b| b.iter(|| run(ours(128), &mut system, &y0, 10.0)));
    }
    group.finish();
}

/// diffsol's BDF (our finite-difference Jacobians, dense or coloured) on the Brusselator and
/// on Van der Pol μ = 1000, default options.
#[cfg(feature = "diffsol")]
fn diffsol_bdf(c: &mut Criterion) {
    use tractive::sim::solver::DiffsolBdf;
    let bdf = |n: usize| match DiffsolBdf::new(n, SolverOptions::default()) {
        Ok(solver) => solver,
        Err(error) => panic!("default options rejected: {error}"),
    };
    let mut group = c.benchmark_group("diffsol_bdf");
    for (name, declare_sparsity) in [
        ("brusselator_128_dense_jacobian", false),
        ("brusselator_128_coloured_jacobian", true),
    ] {
        let mut system = Brusselator {
            points: 64,
            declare_sparsity,
        };
        let y0 = system.initial_state();
        println!(
            "diffsol BDF, brusselator N=64 [0, 10], {name}: {:?}",
            run(bdf(128), &mut system, &y0, 10.0).stats()
        );
        group.bench_function(name, |b| b.iter(|| run(bdf(128), &mut system, &y0, 10.0)));
    }
    let mut system = VanDerPol {
        mu: 1000.0,
        analytic_jacobian: false,
    };
    println!(
        "diffsol BDF, van der pol mu=1000 [0, 2000]: {:?}",
        run(bdf(2), &mut system, &[2.0, 0.0], 2000.0).stats()
    );
    group.bench_function("van_der_pol_mu1000_0_2000", |b| {
        b.iter(|| run(bdf(2), &mut system, &[2.0, 0.0], 2000.0))
    });
    group.finish();
}

#[cfg(not(feature = "diffsol"))]
criterion_group!(
    benches,
    van_der_pol,
    stiff_chain,
    stiff_chain_restarted,
    brusselator
);
#[cfg(feature = "diffsol")]
criterion_group!(
    benches,
    van_der_pol,
    stiff_chain,
    stiff_chain_restarted,
    brusselator,
    diffsol_bdf
);
criterion_main!(benches);
