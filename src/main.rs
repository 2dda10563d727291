//! The web app's entry point: installs the panic banner and mounts the app.

#[cfg(target_arch = "wasm32")]
fn main() {
    rocket_sim::ui::start();
}

#[cfg(not(target_arch = "wasm32"))]
fn main() {
    eprintln!(
        "rocket-sim-app is the browser app: serve it with `./scripts/serve` (see README.md)."
    );
    std::process::exit(2);
}
