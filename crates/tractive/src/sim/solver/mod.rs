//! Stiff ODE integrator with error control, dense output and event location.
