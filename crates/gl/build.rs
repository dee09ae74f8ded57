// The same `cfg(simd_kernel)` gate as the raster crate's (one build rule: its build.rs).
include!("../raster/build.rs");
