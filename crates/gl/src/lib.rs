//! fixedgl's GL 1.x front end: API state, transform & lighting, primitive assembly.
pub mod enums;
pub mod types;
pub use enums::*;
pub use types::*;
