//! WebAssembly boundary (filled in by the wasm API work).
