//! The modes shared across the models of one process: models whose eigenproblems
//! are identical (a parameter study, several units of the same blade) solve it once. Ours.
//!
//! Each solve is a [`SharedModes`]: the modes and the finite-element model they are of. The
//! cache holds weak references to them only, keyed by a cheap summary of the matrices and
//! confirmed by equality of everything the solve reads (M, K, the mesh, the configuration
//! and the trial shift), so a hit is exactly the modes a fresh solve would give (the solve is
//! deterministic). A [`SharedModes`] removes its entry when its last holder drops it —
//! exactly once, whichever model or thread that is — so with no model alive the cache is
//! empty and holds no memory (nothing outlives an unload of the library).

use crate::numeric::fnv::{fnv1a, fnv1a_extend};
use crate::structure::fem::{FeModel, Modes, StructureError};
use std::sync::{Arc, Mutex, Weak};

/// Modes solved once and shared; read as [`Modes`].
#[derive(Debug)]
pub struct SharedModes {
    modes: Modes,
    /// The finite-element model they were solved for (what a lookup compares with).
    fe: Arc<FeModel>,
}

impl std::ops::Deref for SharedModes {
    type Target = Modes;
    fn deref(&self) -> &Modes {
        &self.modes
    }
}

impl Drop for SharedModes {
    fn drop(&mut self) {
        let me: *const SharedModes = self;
        let mut c = cache();
        c.retain(|e| e.modes.strong_count() > 0 && !std::ptr::eq(e.modes.as_ptr(), me));
        if c.is_empty() {
            *c = Vec::new();
        }
    }
}

struct Entry {
    key: u64,
    n: usize,
    modes: Weak<SharedModes>,
}

static CACHE: Mutex<Vec<Entry>> = Mutex::new(Vec::new());

fn cache() -> std::sync::MutexGuard<'static, Vec<Entry>> {
    // A panic elsewhere while the lock was held leaves a consistent Vec of weak references.
    CACHE.lock().unwrap_or_else(|e| e.into_inner())
}

/// FNV-1a over the size and the diagonals of M and K (a summary: equality is checked in full).
fn key(fe: &FeModel) -> u64 {
    let n = fe.n_dofs();
    let mut h = fnv1a(&(n as u64).to_le_bytes(), 0);
    for i in 0..n {
        for v in [fe.mass[(i, i)], fe.stiffness[(i, i)]] {
            h = fnv1a_extend(h, &v.to_bits().to_le_bytes());
        }
    }
    h
}

/// Whether `Modes::solve` reads the same of `a` and `b` (bit for bit: M, K, the mesh, the
/// configuration, the trial shift).
fn same_problem(a: &FeModel, b: &FeModel) -> bool {
    a.mesh == b.mesh
        && a.config == b.config
        && a.trial_shift().to_bits() == b.trial_shift().to_bits()
        && a.mass == b.mass
        && a.stiffness == b.stiffness
}

/// The lowest `n` modes of `fe`: a live model's, if one was made of the same eigenproblem
/// with as many modes, else solved now.
pub(super) fn modes(fe: &Arc<FeModel>, n: usize) -> Result<Arc<SharedModes>, StructureError> {
    let k = key(fe);
    // The candidates are taken out of the lock before anything is compared or dropped (a
    // candidate dropped last would take the lock again in its Drop).
    let candidates: Vec<Arc<SharedModes>> = cache()
        .iter()
        .filter(|e| e.key == k && e.n == n)
        .filter_map(|e| e.modes.upgrade())
        .collect();
    if let Some(m) = candidates
        .into_iter()
        .find(|m| Arc::ptr_eq(&m.fe, fe) || same_problem(&m.fe, fe))
    {
        return Ok(m);
    }
    let shared = Arc::new(SharedModes {
        modes: Modes::solve(fe, n)?,
        fe: Arc::clone(fe),
    });
    cache().push(Entry {
        key: k,
        n,
        modes: Arc::downgrade(&shared),
    });
    Ok(shared)
}

#[cfg(test)]
mod tests {
    use crate::model::{Inputs, Model, Parameters};

    /// Two models of the same parameters share one set of modes (kept and reported), a third
    /// one after the first is gone still shares with the second; another rotor speed does
    /// not share.
    #[test]
    fn equal_structures_share() {
        let p = Parameters::default();
        let a = Model::new(p.clone(), Inputs::default(), 0.0).unwrap();
        let b = Model::new(p.clone(), Inputs::default(), 0.0).unwrap();
        assert!(std::ptr::eq(a.modes(), b.modes()));
        let (ra, rb) = (a.reported_modes().unwrap(), b.reported_modes().unwrap());
        assert!(std::ptr::eq(ra, rb));
        drop(a);
        let c = Model::new(p.clone(), Inputs::default(), 0.0).unwrap();
        assert!(std::ptr::eq(b.modes(), c.modes()));
        let mut q = p;
        q.omega = 40.0;
        let d = Model::new(q, Inputs::default(), 0.0).unwrap();
        assert!(!std::ptr::eq(b.modes(), d.modes()));
    }

    /// Models dropped on several threads at once leave no entry of theirs behind (a
    /// [`super::SharedModes`] removes its own entry when its last holder drops it).
    #[test]
    fn concurrent_drops_leave_no_entries() {
        // An operating point no other test uses.
        let p = Parameters {
            elements: 12,
            omega: 31.0,
            ..Default::default()
        };
        for _ in 0..20 {
            let a = Model::new(p.clone(), Inputs::default(), 0.0).unwrap();
            let b = a.clone();
            let c = Model::new(p.clone(), Inputs::default(), 0.0).unwrap();
            let k = super::key(a.fe());
            let hs = [a, b, c].map(|m| std::thread::spawn(move || drop(m)));
            for h in hs {
                h.join().unwrap();
            }
            let left = super::cache().iter().filter(|e| e.key == k).count();
            assert_eq!(left, 0);
        }
    }
}
