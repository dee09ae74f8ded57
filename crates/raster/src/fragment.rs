//! Per-fragment operations (GL 2.1 §4.1): scissor, alpha test, depth test, blending,
//! colour mask and the conversion to the colour buffer's format.
