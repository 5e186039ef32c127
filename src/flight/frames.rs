//! The hub and rotating frames, and the mirror image that turns a clockwise rotor into a
//! counter-clockwise one (docs/INTERFACE.md, "Frames").
//!
//! **Hub frame** H: the aircraft's body axes at the hub, x forward, y to starboard, z down;
//! the shaft points up along −z. **Azimuth** ψ = Ωt + ψ₀ from the tail (downwind in forward
//! flight) in the direction of rotation. For a counter-clockwise rotor seen from above
//! (the physics here), the blade's unit vectors in H are
//!
//! ```text
//! e_r = (−cos ψ, sin ψ, 0)   radial, root to tip,
//! e_t = ( sin ψ, cos ψ, 0)   in the direction of rotation (the leading edge),
//! n   = ( 0,     0,    −1)   up the shaft (flap w positive),
//! ```
//!
//! a right-handed triad (e_r × e_t = n): ψ = 90° is the advancing side (starboard). The
//! rotating-frame outputs are components on (e_r, e_t, n). A **clockwise** rotor is the mirror
//! image of a counter-clockwise one in the x–z plane (y → −y): its inputs are mirrored on the
//! way in (polar vectors flip y, axial vectors — angular velocities — flip x and z), the
//! physics is the counter-clockwise one, and the hub-frame outputs are mirrored on the way
//! out; rotating-frame components, ψ and the cyclic pitch mean the same on both (ours).

use nalgebra::Vector3;

/// The rotating triad at azimuth ψ (counter-clockwise rotor), in hub components.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Triad {
    /// Radial.
    pub er: Vector3<f64>,
    /// In the direction of rotation.
    pub et: Vector3<f64>,
    /// Up the shaft.
    pub n: Vector3<f64>,
}

impl Triad {
    /// At azimuth ψ (sin ψ, cos ψ given).
    pub fn at(sin: f64, cos: f64) -> Triad {
        Triad {
            er: Vector3::new(-cos, sin, 0.0),
            et: Vector3::new(sin, cos, 0.0),
            n: Vector3::new(0.0, 0.0, -1.0),
        }
    }

    /// Hub components of rotating components (a_r, a_t, a_n).
    pub fn to_hub(&self, a: [f64; 3]) -> Vector3<f64> {
        self.er * a[0] + self.et * a[1] + self.n * a[2]
    }

    /// Rotating components (·e_r, ·e_t, ·n) of a hub vector.
    pub fn to_rotating(&self, v: &Vector3<f64>) -> [f64; 3] {
        [v.dot(&self.er), v.dot(&self.et), v.dot(&self.n)]
    }
}

/// ψ wrapped to [0, 2π) (`rem_euclid` alone can return 2π for a tiny negative ψ).
///
/// The remainder of ψ by 2π is exact (IEEE fmod), and so is the reduction used for
/// 0 ≤ ψ < 2²⁶·2π (ours: the software `fmod` cost as much as the rest of the frame
/// loads): with 2π = T_hi + T_lo split Cody–Waite style (T_hi the 27 leading bits, T_lo the
/// remaining 26, so T_hi + T_lo is 2π's double exactly), n·T_hi and n·T_lo are exact for
/// n < 2²⁶, ψ − n·T_hi is exact by Sterbenz's lemma, and the last subtraction is exact because
/// its result, ψ − n·2π, is the exact remainder, a double. So it returns the same bits as
/// `rem_euclid` (checked against it in the tests).
pub fn wrap_azimuth(psi: f64) -> f64 {
    use std::f64::consts::TAU;
    if (0.0..TAU).contains(&psi) {
        return psi;
    }
    const T_HI: f64 = f64::from_bits(TAU.to_bits() & !((1u64 << 26) - 1));
    const T_LO: f64 = TAU - T_HI;
    const N_MAX: f64 = (1u64 << 26) as f64;
    if psi > 0.0 && psi < N_MAX * TAU {
        let mut n = (psi / TAU).floor();
        // The quotient rounds: n may be one off.
        for _ in 0..2 {
            let r = (psi - n * T_HI) - n * T_LO;
            if r < 0.0 {
                n -= 1.0;
            } else if r >= TAU {
                n += 1.0;
            } else {
                return r;
            }
        }
    }
    let w = psi.rem_euclid(TAU);
    if w >= TAU { 0.0 } else { w }
}

/// The mirror image through the x–z plane of a polar vector (velocity, acceleration, force).
pub fn mirror_polar(v: Vector3<f64>) -> Vector3<f64> {
    Vector3::new(v.x, -v.y, v.z)
}

/// The mirror image through the x–z plane of an axial vector (angular velocity, moment).
pub fn mirror_axial(v: Vector3<f64>) -> Vector3<f64> {
    Vector3::new(-v.x, v.y, -v.z)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_azimuth_wraps_into_the_half_open_interval() {
        use std::f64::consts::TAU;
        assert_eq!(wrap_azimuth(-1e-17), 0.0);
        assert!((wrap_azimuth(TAU + 0.5) - 0.5).abs() < 1e-15);
        assert!((wrap_azimuth(-0.5) - (TAU - 0.5)).abs() < 1e-15);
    }

    /// The Cody–Waite reduction against `rem_euclid` (the exact fmod), bit for bit: ψ = Ωt at
    /// the default rotor speed over 10⁶ steps of 1 ms and at long times, ψ just below, at and
    /// above multiples of 2π up to the 2²⁶ limit and past it, and random ψ over 1 … 10⁹ rad.
    #[test]
    fn the_fast_wrap_equals_the_exact_remainder() {
        use std::f64::consts::TAU;
        let exact = |p: f64| {
            let w = p.rem_euclid(TAU);
            if w >= TAU { 0.0 } else { w }
        };
        let mut cases = Vec::new();
        let mut t = 0.0;
        for _ in 0..1_000_000 {
            t += 1e-3;
            cases.push(44.4 * t);
        }
        for k in [
            1.0, 2.0, 3.0, 7.0, 1e3, 123456.0, 1e6, 3e7, 67108863.0, 67108864.0, 1e8,
        ] {
            let m = k * TAU;
            for p in [m, m.next_up(), m.next_down(), m + 1e-9, m - 1e-9, m + 3.0] {
                cases.push(p);
            }
        }
        let mut seed = 0x243f_6a88_85a3_08d3u64;
        for _ in 0..200_000 {
            let u = crate::numeric::lanczos::next_random(&mut seed) + 0.5;
            cases.push(10f64.powf(9.0 * u));
        }
        for p in cases {
            assert_eq!(wrap_azimuth(p).to_bits(), exact(p).to_bits(), "psi = {p:e}");
        }
    }

    #[test]
    fn the_triad_is_right_handed_and_turns_with_the_blade() {
        for psi in [0.0f64, 0.7, 2.0, 4.5] {
            let t = Triad::at(psi.sin(), psi.cos());
            assert!((t.er.cross(&t.et) - t.n).norm() < 1e-15);
            // d e_r/dψ = e_t: the blade moves in the direction of rotation.
            let h = 1e-6;
            let t2 = Triad::at((psi + h).sin(), (psi + h).cos());
            assert!(((t2.er - t.er) / h - t.et).norm() < 1e-5);
        }
        // ψ = 0 over the tail, ψ = 90° to starboard (advancing side of a CCW rotor).
        assert!((Triad::at(0.0, 1.0).er - Vector3::new(-1.0, 0.0, 0.0)).norm() < 1e-15);
        assert!((Triad::at(1.0, 0.0).er - Vector3::new(0.0, 1.0, 0.0)).norm() < 1e-15);
        // The shaft's angular velocity of a CCW rotor, Ω n, turns e_r into e_t.
        let t = Triad::at(0.3f64.sin(), 0.3f64.cos());
        assert!((t.n.cross(&t.er) - t.et).norm() < 1e-15);
    }

    /// Axial vectors transform as ω' = det(M)·Mω under the reflection M = diag(1, −1, 1), so
    /// (Ma) × (Mb) = det(M)·M(a × b) is the mirrored axial vector of a × b, and a velocity
    /// ω × r mirrors as a polar vector.
    #[test]
    fn mirrors_respect_the_cross_product() {
        let (a, b) = (Vector3::new(1.0, 2.0, 3.0), Vector3::new(-0.5, 0.4, 2.0));
        let lhs = mirror_axial(a.cross(&b));
        assert!((lhs - mirror_polar(a).cross(&mirror_polar(b))).norm() < 1e-15);
        let w = Vector3::new(0.1, -0.2, 0.3);
        // ω × r is a velocity: mirror(ω × r) = mirror_axial(ω) × mirror_polar(r).
        let v = w.cross(&a);
        assert!((mirror_polar(v) - mirror_axial(w).cross(&mirror_polar(a))).norm() < 1e-15);
    }
}
