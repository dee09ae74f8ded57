// Sets `cfg(simd_kernel)` when the target has AVX2 and FMA enabled: the gate of the AVX2 forms
// (raster's `wide` lanes, gl's vector powf). The gl crate's build.rs includes this file, so
// the gate is one rule.
fn main() {
    println!("cargo::rustc-check-cfg=cfg(simd_kernel)");
    let arch = std::env::var("CARGO_CFG_TARGET_ARCH").unwrap_or_default();
    let features = std::env::var("CARGO_CFG_TARGET_FEATURE").unwrap_or_default();
    let has = |f: &str| features.split(',').any(|x| x == f);
    if arch == "x86_64" && has("avx2") && has("fma") {
        println!("cargo::rustc-cfg=simd_kernel");
    }
}
