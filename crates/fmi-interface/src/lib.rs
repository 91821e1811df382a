//! Facts about the FMI interface that the library's `build.rs` and `cargo xtask` share, so
//! that each is written once: the GUID derived from a model description's content, and the
//! C functions the library exports.

pub mod arrays;
pub mod functions;
#[cfg(feature = "guid")]
pub mod guid;

/// The value reference of FMI 3.0's independent variable `time` in every FMI 3.0 model
/// description (xtask writes it; the library's fmi3GetFloat64 answers it with the time). No
/// source description may use it.
pub const FMI3_TIME_VALUE_REFERENCE: u32 = 0;
