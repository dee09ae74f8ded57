//! Conformance cases ported to the Rust API (issue 4: the Rust API is held to the same bar as the C ABI).
//!
//! Each test is named after a C case in `conformance/cases/`, makes the same GL calls with the same values
//! in the same order through `gl::Context`, and compares `to_image()` and the printed text with the
//! committed Mesa llvmpipe references using the runner's rule (`conformance::compare`). fixedgl's image
//! goes to `target/conformance/rust/<case>.png` (and the diff heat-map to `<case>.diff.png`).

#[path = "rust_api/fragment.rs"]
mod fragment;
#[path = "rust_api/geometry.rs"]
mod geometry;
#[path = "rust_api/glu.rs"]
mod glu;
#[path = "rust_api/harness.rs"]
mod harness;
#[path = "rust_api/lc.rs"]
mod lc;
#[path = "rust_api/light.rs"]
mod light;
#[path = "rust_api/phong.rs"]
mod phong;
#[path = "rust_api/pitfall.rs"]
mod pitfall;
#[path = "rust_api/state.rs"]
mod state;
