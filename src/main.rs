//! The `tandem` binary: the command-line tool and the native window (`src/cli.rs`), or the
//! web app's entry point on wasm32 (`src/web.rs`).

#[cfg(not(target_arch = "wasm32"))]
mod cli;
#[cfg(target_arch = "wasm32")]
mod web;

#[cfg(not(target_arch = "wasm32"))]
fn main() -> std::process::ExitCode {
    cli::main()
}

#[cfg(target_arch = "wasm32")]
fn main() {
    web::start();
}
