//! The FMU states an instance handed out, for every front end: owned by the instance that
//! made them, by address (the opaque pointer the host holds), until the host frees them or
//! the instance is freed. A pointer not in the store is refused without being read.

use super::failure::Failure;
use super::instance::Saved;
use super::serialize;
use std::collections::HashMap;
use std::ffi::c_void;

/// An FMU state (the host's opaque pointer points to one).
pub struct FmuState {
    pub saved: Saved,
    /// `serialize::encode(&saved)`, made by the first size or serialise call, so that the
    /// usual pair encodes once; dropped whenever `saved` is replaced (only
    /// [`States::store`] does that).
    encoded: Option<Vec<u8>>,
}

impl FmuState {
    /// The serialised bytes of the state.
    pub fn encoded(&mut self) -> Result<&[u8], Failure> {
        if self.encoded.is_none() {
            let bytes = serialize::encode(&self.saved).map_err(|_| Failure::OutOfMemory)?;
            self.encoded = Some(bytes);
        }
        Ok(self.encoded.as_deref().unwrap_or_default())
    }
}

/// The live FMU states of one instance.
#[derive(Default)]
pub struct States {
    live: HashMap<usize, Box<FmuState>>,
}

impl States {
    /// The live state behind `s`.
    pub fn get(&self, s: *mut c_void) -> Result<&FmuState, Failure> {
        if s.is_null() {
            return Err(Failure::StateNull);
        }
        self.live.get(&(s as usize)).map(|b| &**b).ok_or(Failure::NotOurState)
    }

    /// The live state behind `s`, to encode it.
    pub fn get_mut(&mut self, s: *mut c_void) -> Result<&mut FmuState, Failure> {
        if s.is_null() {
            return Err(Failure::StateNull);
        }
        self.live.get_mut(&(s as usize)).map(|b| &mut **b).ok_or(Failure::NotOurState)
    }

    /// Stores `saved` into `*slot`: a new state if `*slot` is NULL, else into the given one
    /// (a live state of this instance).
    pub fn store(&mut self, slot: &mut *mut c_void, saved: Saved) -> Result<(), Failure> {
        if slot.is_null() {
            self.live.try_reserve(1).map_err(|_| Failure::OutOfMemory)?;
            let mut state = Box::new(FmuState { saved, encoded: None });
            let key = &mut *state as *mut FmuState as usize;
            self.live.insert(key, state);
            *slot = key as *mut c_void;
        } else {
            let state = self.get_mut(*slot)?;
            state.saved = saved;
            state.encoded = None;
        }
        Ok(())
    }

    /// Frees `*slot` and sets it to NULL (NULL is a no-op).
    pub fn free(&mut self, slot: &mut *mut c_void) -> Result<(), Failure> {
        if slot.is_null() {
            return Ok(());
        }
        self.live.remove(&(*slot as usize)).ok_or(Failure::NotOurState)?;
        *slot = std::ptr::null_mut();
        Ok(())
    }
}
