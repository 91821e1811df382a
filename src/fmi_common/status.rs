//! The status every FMI call returns. FMI 2.0 (`fmi2Status`) and FMI 3.0 (`fmi3Status`) give
//! OK..Fatal the same numbers; only FMI 2.0 has Pending, which this library never returns.

/// fmi2Status / fmi3Status. The discriminants are fixed by the standards.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Status {
    Ok = 0,
    Warning = 1,
    Discard = 2,
    Error = 3,
    Fatal = 4,
    Pending = 5,
}

impl Status {
    /// The C value (an `int` in both standards).
    pub fn c(self) -> std::os::raw::c_int {
        self as std::os::raw::c_int
    }
}
