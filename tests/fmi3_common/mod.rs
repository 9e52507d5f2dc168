//! The C host of the FMI 3 C-API tests (`tests/fmi3_c_api.rs`, `tests/fmi3_states.rs`), the
//! twin of `tests/common`: a logger that records every message, and instantiation of the
//! built-in scene or of a scene file, with or without an intermediate update callback.

use quatbeam::fmi::fmi3::api::*;
use quatbeam::fmi::fmi3::ffi::*;
use std::ffi::{c_void, CStr, CString};
use std::ptr::{null, null_mut};

/// Every message the FMU logged: status, category, text.
pub type Log = std::sync::Mutex<Vec<(fmi3Status, String, String)>>;

/// An input the intermediate update callback sets: value reference, value at time t.
pub type TimedInput = (fmi3ValueReference, fn(f64) -> f64);

/// What the host's environment pointer points to: the log, and what the intermediate update
/// callback does.
#[derive(Default)]
pub struct Env {
    pub log: Log,
    /// The instance, so that the callback can set inputs (set after instantiation).
    pub instance: std::sync::atomic::AtomicPtr<c_void>,
    /// The input the callback sets at each intermediate update: value reference and value as
    /// a function of the intermediate update time.
    pub input: Option<TimedInput>,
    /// The intermediate update times seen, and the status of each call the callback made.
    pub updates: std::sync::Mutex<Vec<(f64, fmi3Status)>>,
    /// Ask for an early return at the first intermediate update at or after this time.
    pub early_return_at: Option<f64>,
}

unsafe extern "C" fn record(env: fmi3InstanceEnvironment, status: fmi3Status, category: fmi3String, message: fmi3String) {
    let env = unsafe { &*(env as *const Env) };
    let cat = unsafe { CStr::from_ptr(category) }.to_string_lossy().into_owned();
    let msg = unsafe { CStr::from_ptr(message) }.to_string_lossy().into_owned();
    env.log.lock().unwrap().push((status, cat, msg));
}

/// The intermediate update callback: records the time; sets the host's input if asked to.
unsafe extern "C" fn intermediate(
    env: fmi3InstanceEnvironment,
    time: fmi3Float64,
    set_requested: fmi3Boolean,
    _get_allowed: fmi3Boolean,
    _finished: fmi3Boolean,
    can_return_early: fmi3Boolean,
    early_return_requested: *mut fmi3Boolean,
    early_return_time: *mut fmi3Float64,
) {
    let env = unsafe { &*(env as *const Env) };
    let c = env.instance.load(std::sync::atomic::Ordering::SeqCst);
    let mut status = fmi3Status::fmi3OK;
    if let (Some((vr, f)), true) = (env.input, set_requested != 0) {
        status = unsafe { fmi3SetFloat64(c, &vr, 1, &f(time), 1) };
    }
    // reading an output is allowed; stepping or saving a state is not
    let mut t = 0.0;
    assert_eq!(unsafe { fmi3DoStep(c, time, 1e-3, 0, &mut 0, &mut 0, &mut 0, &mut t) }, fmi3Status::fmi3Error);
    let mut s: fmi3FMUState = null_mut();
    assert_eq!(unsafe { fmi3GetFMUState(c, &mut s) }, fmi3Status::fmi3Error);
    if let Some(at) = env.early_return_at {
        if can_return_early != 0 && time >= at {
            unsafe {
                *early_return_requested = fmi3True;
                *early_return_time = time;
            }
        }
    }
    env.updates.lock().unwrap().push((time, status));
}

/// The host's environment and callbacks.
pub struct Host {
    pub env: Box<Env>,
}

impl Host {
    pub fn new() -> Host {
        Host { env: Box::default() }
    }

    /// A host whose intermediate update callback sets input `vr` to `f(t)` (and asks for an
    /// early return at `early` if given).
    pub fn with_intermediate_update(input: Option<TimedInput>, early: Option<f64>) -> Host {
        Host { env: Box::new(Env { input, early_return_at: early, ..Env::default() }) }
    }

    fn env_ptr(&self) -> fmi3InstanceEnvironment {
        (&*self.env as *const Env) as *mut c_void
    }

    /// `fmi3InstantiateCoSimulation` of the built-in scene (`dir` None) or of the scene file in
    /// `dir`; NULL when the FMU refuses.
    pub fn try_instantiate(&self, token: &str, dir: Option<&std::path::Path>) -> fmi3Instance {
        self.try_instantiate_with(token, dir, false, false, &[])
    }

    /// [`Host::try_instantiate`] with the flags and the required intermediate variables; the
    /// intermediate update callback is passed if the host has an input to set or an early return.
    pub fn try_instantiate_with(
        &self,
        token: &str,
        dir: Option<&std::path::Path>,
        event_mode: bool,
        early_return: bool,
        required: &[fmi3ValueReference],
    ) -> fmi3Instance {
        let name = CString::new("host").unwrap();
        let token = CString::new(token).unwrap();
        let res = dir.map(|d| CString::new(format!("{}/", d.display())).unwrap());
        let callback: fmi3IntermediateUpdateCallback =
            (self.env.input.is_some() || self.env.early_return_at.is_some()).then_some(intermediate as _);
        let c = unsafe {
            fmi3InstantiateCoSimulation(
                name.as_ptr(),
                token.as_ptr(),
                res.as_ref().map_or(null(), |r| r.as_ptr()),
                0,
                0,
                u8::from(event_mode),
                u8::from(early_return),
                if required.is_empty() { null() } else { required.as_ptr() },
                required.len(),
                self.env_ptr(),
                Some(record),
                callback,
            )
        };
        self.env.instance.store(c, std::sync::atomic::Ordering::SeqCst);
        c
    }

    /// [`Host::try_instantiate`] that must succeed.
    pub fn instantiate(&self, token: &str, dir: Option<&std::path::Path>) -> fmi3Instance {
        let c = self.try_instantiate(token, dir);
        assert!(!c.is_null(), "{}", self.last());
        c
    }

    /// The last message logged.
    pub fn last(&self) -> String {
        self.env.log.lock().unwrap().last().map(|m| m.2.clone()).unwrap_or_default()
    }

    /// The last message logged, with its status and category.
    pub fn last_entry(&self) -> (fmi3Status, String, String) {
        self.env.log.lock().unwrap().last().cloned().unwrap_or((fmi3Status::fmi3OK, String::new(), String::new()))
    }

    pub fn log_len(&self) -> usize {
        self.env.log.lock().unwrap().len()
    }
}
