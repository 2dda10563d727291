//! Teaching tools on top of the core: what-if sweeps of one input ([`sweep`]), Monte Carlo
//! dispersion ([`dispersion`]), where its flights land ([`landing`]) and its result in words
//! ([`dispersion_text`]), the error of the
//! chosen integrator and time step ([`accuracy`]), and the report's own program beside the
//! model ([`report`]). Pure Rust, the same natively (the command line, on all cores) and in
//! the page.

pub mod accuracy;
pub mod dispersion;
pub mod dispersion_text;
pub mod landing;
pub mod report;
pub mod stats;
pub mod sweep;
