//! The modes shared across the models of one process (issue 14): instances whose
//! finite-element matrices are identical (a parameter study, several units of the same
//! blade) solve the eigenproblem once. Ours.
//!
//! The cache holds weak references only, keyed by a cheap summary of the matrices and
//! confirmed by equality of M, K and the mesh (all the eigenproblem reads), so a hit is
//! exactly the modes a fresh solve would give (the solve is deterministic). An entry leaves the cache with the
//! last model that holds it ([`release`]); with no model alive the cache holds no memory
//! (nothing outlives an unload of the library).

use crate::structure::fem::{FeModel, Modes, StructureError};
use std::sync::{Arc, Mutex, Weak};

struct Entry {
    key: u64,
    n: usize,
    fe: Weak<FeModel>,
    modes: Weak<Modes>,
}

static CACHE: Mutex<Vec<Entry>> = Mutex::new(Vec::new());

fn cache() -> std::sync::MutexGuard<'static, Vec<Entry>> {
    // A panic elsewhere while the lock was held leaves a consistent Vec of weak references.
    CACHE.lock().unwrap_or_else(|e| e.into_inner())
}

/// FNV-1a over the size and the diagonals of M and K (a summary: equality is checked in full).
fn key(fe: &FeModel) -> u64 {
    let n = fe.n_dofs();
    let mut h = crate::fmi::description::fnv1a(&(n as u64).to_le_bytes(), 0);
    for i in 0..n {
        for v in [fe.mass[(i, i)], fe.stiffness[(i, i)]] {
            for b in v.to_bits().to_le_bytes() {
                h ^= u64::from(b);
                h = h.wrapping_mul(0x0100_0000_01b3);
            }
        }
    }
    h
}

/// Whether the eigenproblems of `a` and `b` are the same (bit for bit: M, K, the mesh).
fn same_problem(a: &FeModel, b: &FeModel) -> bool {
    a.mesh == b.mesh && a.mass == b.mass && a.stiffness == b.stiffness
}

/// The lowest `n` modes of `fe`: a live model's, if one was made of the same eigenproblem
/// with as many modes, else solved now.
pub(super) fn modes(fe: &Arc<FeModel>, n: usize) -> Result<Arc<Modes>, StructureError> {
    let k = key(fe);
    {
        let mut c = cache();
        c.retain(|e| e.fe.strong_count() > 0 && e.modes.strong_count() > 0);
        for e in c.iter().filter(|e| e.key == k && e.n == n) {
            if let (Some(f), Some(m)) = (e.fe.upgrade(), e.modes.upgrade())
                && (Arc::ptr_eq(&f, fe) || same_problem(&f, fe))
            {
                return Ok(m);
            }
        }
    }
    let modes = Arc::new(Modes::solve(fe, n)?);
    cache().push(Entry {
        key: k,
        n,
        fe: Arc::downgrade(fe),
        modes: Arc::downgrade(&modes),
    });
    Ok(modes)
}

/// A model holding `fe` is going away: drop the entries only it keeps alive (and the dead
/// ones); an empty cache frees its buffer.
pub(super) fn release(fe: &Arc<FeModel>) {
    let last = Arc::strong_count(fe) == 1;
    let mut c = cache();
    c.retain(|e| {
        e.fe.strong_count() > 0
            && e.modes.strong_count() > 0
            && !(last && std::ptr::eq(e.fe.as_ptr(), Arc::as_ptr(fe)))
    });
    if c.is_empty() {
        *c = Vec::new();
    }
}

/// Drop the dead entries (a model that failed to build after its modes were solved); an
/// empty cache frees its buffer.
pub(super) fn prune() {
    let mut c = cache();
    c.retain(|e| e.fe.strong_count() > 0 && e.modes.strong_count() > 0);
    if c.is_empty() {
        *c = Vec::new();
    }
}

#[cfg(test)]
mod tests {
    use crate::model::{Inputs, Model, Parameters};

    /// Two models of the same parameters share one set of modes (kept and reported);
    /// another rotor speed does not.
    #[test]
    fn equal_structures_share() {
        let p = Parameters::default();
        let a = Model::new(p.clone(), Inputs::default(), 0.0).unwrap();
        let b = Model::new(p.clone(), Inputs::default(), 0.0).unwrap();
        assert!(std::ptr::eq(a.modes(), b.modes()));
        let (ra, rb) = (a.reported_modes().unwrap(), b.reported_modes().unwrap());
        assert!(std::ptr::eq(ra, rb));
        let mut q = p;
        q.omega = 40.0;
        let c = Model::new(q, Inputs::default(), 0.0).unwrap();
        assert!(!std::ptr::eq(a.modes(), c.modes()));
    }
}
