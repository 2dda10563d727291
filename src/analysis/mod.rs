//! Teaching tools on top of the core: what-if sweeps of one input ([`sweep`]), Monte Carlo
//! dispersion ([`dispersion`]), and the error of the chosen integrator and time step
//! ([`accuracy`]). Pure Rust, the same natively (the command line, on all cores) and in the page.

pub mod accuracy;
pub mod dispersion;
pub mod stats;
pub mod sweep;
