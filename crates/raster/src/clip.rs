//! Homogeneous clipping against the six frustum planes (GL 2.1 §2.12), no guard band.
