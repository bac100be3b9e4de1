//! The examples in `examples/` run as tests, so they keep working as the library changes.

#[path = "../examples/startup.rs"]
mod startup;

#[test]
fn startup_example_runs() {
    startup::main().expect("the start-up example runs");
}
