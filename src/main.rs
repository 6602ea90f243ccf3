//! The `apf` command line (native only; see `apf --help`).

#[cfg(not(target_arch = "wasm32"))]
fn main() -> std::process::ExitCode {
    apf::cli::main()
}

#[cfg(target_arch = "wasm32")]
fn main() {}
