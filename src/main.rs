//! The `tandem` binary: the command-line tool and the native window (`src/cli/`), or the
//! web app's entry point on wasm32 (`src/web.rs`).

#[cfg(not(target_arch = "wasm32"))]
mod cli;
#[cfg(all(target_arch = "wasm32", feature = "app"))]
mod web;

#[cfg(not(target_arch = "wasm32"))]
fn main() -> std::process::ExitCode {
    cli::main()
}

#[cfg(all(target_arch = "wasm32", feature = "app"))]
fn main() {
    web::start();
}

/// The web entry needs the app.
#[cfg(all(target_arch = "wasm32", not(feature = "app")))]
fn main() {}
