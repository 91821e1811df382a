//! The guards every exported function of both C layers runs in: the instance pointer is
//! checked (NULL, not ours, freed), the call is checked against the state machine, the body
//! runs inside `catch_unwind` (a panic never crosses the C boundary) and every failure becomes
//! a logged message and an error status.

use super::instance::{CallResult, Component};
use super::logger;
use super::state_machine::Call;
use super::status::Status;
use std::ffi::{c_void, CStr};
use std::os::raw::{c_char, c_int};
use std::panic::{catch_unwind, AssertUnwindSafe};

/// One C API (FMI 2.0 or FMI 3.0): its instance handle's magic number, and what else its
/// instances carry beside the shared [`Component`].
pub trait Api: 'static {
    /// Distinct per API, so that an instance of one API handed to the other is refused.
    const MAGIC: u64;
    /// The handle's C type name, for messages.
    const HANDLE: &'static str;
    /// Per-instance data of this API only (FMI 3.0: its callbacks and the step mode).
    type Extra: Send + Default;
    /// A rule of this API beyond the shared state machine (FMI 3.0: only getters inside the
    /// intermediate-update callback).
    fn check(_extra: &Self::Extra, _call: Option<Call>, _function: &str) -> Result<(), String> {
        Ok(())
    }
}

/// What an instance handle points to. `magic` comes first (repr(C)) so that it can be checked
/// before anything else is read, whatever the API.
#[repr(C)]
pub struct ComponentBox<A: Api> {
    magic: u64,
    pub inner: Box<dyn Component>,
    pub extra: A::Extra,
}

const FREED_MAGIC: u64 = 0xdead_dead_dead_dead;

/// A new handle for the host.
pub fn into_handle<A: Api>(inner: Box<dyn Component>, extra: A::Extra) -> *mut c_void {
    Box::into_raw(Box::new(ComponentBox::<A> {
        magic: A::MAGIC,
        inner,
        extra,
    })) as *mut c_void
}

/// Frees a handle (the FreeInstance functions); NULL or a handle not ours is ignored with a
/// note on stderr.
///
/// # Safety
/// As for [`component`]; `c` is invalid afterwards.
pub unsafe fn free<A: Api>(c: *mut c_void, function: &str) {
    // SAFETY: checked by `component` (null and magic).
    if unsafe { component::<A>(c, function) }.is_none() {
        return;
    }
    // SAFETY: c is a live ComponentBox<A> allocated by Box::into_raw in `into_handle`.
    let mut b = unsafe { Box::from_raw(c as *mut ComponentBox<A>) };
    b.magic = FREED_MAGIC;
    let _ = caught(move || drop(b));
}

/// Where the last panic on this thread happened, as "file:line" in a fixed buffer (a plain
/// `Copy` value: no thread-local destructor, so the library can still be unloaded).
#[derive(Clone, Copy)]
struct PanicLocation {
    text: [u8; 160],
    len: usize,
}

thread_local! {
    static LAST_PANIC: std::cell::Cell<Option<PanicLocation>> = const { std::cell::Cell::new(None) };
    /// Depth of FMI calls on this thread: the hook keeps quiet only inside them.
    static IN_CALL: std::cell::Cell<u32> = const { std::cell::Cell::new(0) };
}

/// `catch_unwind` for the body of an FMI call, marked so that the panic hook knows the panic
/// is ours (and caught).
pub fn caught<R>(f: impl FnOnce() -> R) -> std::thread::Result<R> {
    IN_CALL.with(|d| d.set(d.get() + 1));
    let r = catch_unwind(AssertUnwindSafe(f));
    IN_CALL.with(|d| d.set(d.get() - 1));
    r
}

/// Replaces the default panic output on stderr (the host's, not ours) by a note of the
/// location, which `guarded` adds to the message it sends through the host's logger.
/// The hook belongs to this library's copy of the Rust runtime only.
pub fn install_panic_hook() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        // A panic outside our calls (in a Rust host sharing this runtime) still reaches the
        // host's own hook.
        let previous = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            if IN_CALL.with(|d| d.get()) == 0 {
                previous(info);
                return;
            }
            if let Some(l) = info.location() {
                let s = format!("{}:{}", l.file(), l.line());
                let mut text = [0u8; 160];
                let len = s.len().min(text.len());
                text[..len].copy_from_slice(&s.as_bytes()[..len]);
                LAST_PANIC.with(|c| c.set(Some(PanicLocation { text, len })));
            }
        }));
    });
}

pub fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    let what = if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic".to_string()
    };
    match LAST_PANIC.with(|c| c.take()) {
        Some(l) => format!("{what} (at {})", String::from_utf8_lossy(&l.text[..l.len])),
        None => what,
    }
}

/// # Safety
/// `c` must be null or a pointer returned by `into_handle` (live or freed-but-unreused).
pub unsafe fn component<'a, A: Api>(
    c: *mut c_void,
    function: &str,
) -> Option<&'a mut ComponentBox<A>> {
    if c.is_null() {
        eprintln!("powertrain-fmu: {function}: the {} is NULL", A::HANDLE);
        return None;
    }
    // SAFETY: per the contract, c points to a ComponentBox we allocated; its first field, the
    // magic number, is read alone and checked before anything else is used.
    let magic = unsafe { *(c as *const u64) };
    if magic != A::MAGIC {
        eprintln!(
            "powertrain-fmu: {function}: not a live {} of this FMU",
            A::HANDLE
        );
        return None;
    }
    // SAFETY: the magic number says this is a live ComponentBox<A>.
    Some(unsafe { &mut *(c as *mut ComponentBox<A>) })
}

/// Runs `f` on the instance behind `c` with all the guards. `call` is the state-machine rule.
///
/// # Safety
/// As for [`component`].
pub unsafe fn guarded<A: Api>(
    c: *mut c_void,
    function: &str,
    call: Option<Call>,
    f: impl FnOnce(&mut ComponentBox<A>) -> CallResult,
) -> c_int {
    // SAFETY: forwarded.
    let Some(b) = (unsafe { component::<A>(c, function) }) else {
        return Status::Error.c();
    };
    if b.inner.logger().is_enabled(logger::CALLS) {
        b.inner.logger().log(Status::Ok, logger::CALLS, function);
    }
    if let Some(call) = call {
        if let Err(msg) = b.inner.check(call) {
            return b.inner.fail(function, &msg, false).c();
        }
    }
    if let Err(msg) = A::check(&b.extra, call, function) {
        return b.inner.fail(function, &msg, false).c();
    }
    let result = caught(|| f(&mut *b));
    match result {
        Ok(Ok(status)) => status.c(),
        Ok(Err(msg)) => b.inner.fail(function, &msg, false).c(),
        Err(payload) => {
            let msg = format!(
                "internal error (panic): {}",
                panic_message(payload.as_ref())
            );
            b.inner.fail(function, &msg, false).c()
        }
    }
}

/// A slice from a C array; NULL is allowed only for an empty array.
///
/// # Safety
/// A non-null `p` must point to `n` valid, initialized elements.
pub unsafe fn slice<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T], String> {
    if n == 0 {
        return Ok(&[]);
    }
    if p.is_null() {
        return Err(format!("{what} is NULL but {n} elements were announced"));
    }
    // SAFETY: non-null and, by the caller's contract, n valid elements.
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

/// # Safety
/// A non-null `p` must point to `n` writable elements.
pub unsafe fn slice_mut<'a, T>(p: *mut T, n: usize, what: &str) -> Result<&'a mut [T], String> {
    if n == 0 {
        return Ok(&mut []);
    }
    if p.is_null() {
        return Err(format!("{what} is NULL but {n} elements were announced"));
    }
    // SAFETY: non-null and, by the caller's contract, n writable elements.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

/// # Safety
/// A non-null `s` must be a NUL-terminated string.
pub unsafe fn c_str(s: *const c_char) -> Option<String> {
    if s.is_null() {
        return None;
    }
    // SAFETY: non-null and NUL-terminated per the contract.
    Some(unsafe { CStr::from_ptr(s) }.to_string_lossy().into_owned())
}
