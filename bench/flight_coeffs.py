"""The forward-flight floor's coefficients (bench/floor_flight.c) from RotorBlade's own C API.

The floor's operation count does not depend on the values; its sub-step count does (the
accuracy scan of `floor_flight ... accuracy`), so the floor steps the paper's blade's own
modes: `rb_modal_analysis` of the default configuration (40 elements, 10 modes) at Ω and the
forward-flight pitch, the mass-normalised shapes w and θ at the model's 120 aerodynamic
stations (three Gauss–Legendre points per element, src/flight/response.rs `AERO_GAUSS`), w′
by a central difference of w (the element shapes are cubic Hermite: the difference's error is
δ²/6 w‴, ~1e-11 of the slope at δ = 1e-5 m), and the section's mass per length ρA and centre
of mass offset e for the root-load functionals.

    python bench/flight_coeffs.py LIBROTORBLADE.so OUT [PITCH]

writes OUT: a text file of numbers the floor reads (`floor_flight.c`, `read_coefficients`).
"""

from __future__ import annotations

import ctypes
import math
import sys

MODES = 10
ELEMENTS = 40
LENGTH = 4.91  # blade.length, m (docs/INTERFACE.md)
OMEGA = 44.5  # rotor.omega, rad/s
# rotor.pitch of the mu = 0.2 case (the paper's trim of Eq. 25; bench/run.py's "flight").
PITCH = 0.08459647381870646
GAUSS = ((0.11270166537925831, 5.0 / 18.0), (0.5, 8.0 / 18.0), (0.8872983346207417, 5.0 / 18.0))


class Section(ctypes.Structure):
    _fields_ = [(n, ctypes.c_double) for n in (
        "ei", "gj", "mass", "polar_inertia", "offset", "inertia_difference", "e_shell",
        "g_shell", "e_core", "g_core", "neutral_axis", "j_bar")]


class Mode(ctypes.Structure):
    _fields_ = [("frequency", ctypes.c_double), ("kind", ctypes.c_int32),
                ("bending_share", ctypes.c_double)]


def coefficients(lib_path: str, pitch: float = PITCH):
    lib = ctypes.CDLL(lib_path)
    lib.rb_config_new.restype = ctypes.c_void_p
    lib.rb_last_error.restype = ctypes.c_char_p
    lib.rb_config_free.argtypes = [ctypes.c_void_p]
    lib.rb_modes_free.argtypes = [ctypes.c_void_p]
    lib.rb_section_properties.argtypes = [ctypes.c_void_p, ctypes.POINTER(Section)]
    lib.rb_modal_analysis.argtypes = [ctypes.c_void_p, ctypes.c_double, ctypes.c_double,
                                      ctypes.c_size_t, ctypes.POINTER(ctypes.c_void_p)]
    lib.rb_modes_get.argtypes = [ctypes.c_void_p, ctypes.c_size_t, ctypes.POINTER(Mode)]
    dp = ctypes.POINTER(ctypes.c_double)
    lib.rb_modes_shape.argtypes = [ctypes.c_void_p, ctypes.c_size_t, dp, ctypes.c_size_t, dp, dp]

    def ok(status, what):
        if status != 0:
            raise RuntimeError(f"{what}: {lib.rb_last_error().decode()}")

    cfg = lib.rb_config_new()
    modes = ctypes.c_void_p()
    try:
        sec = Section()
        ok(lib.rb_section_properties(cfg, ctypes.byref(sec)), "rb_section_properties")
        ok(lib.rb_modal_analysis(cfg, OMEGA, pitch, MODES, ctypes.byref(modes)),
           "rb_modal_analysis")
        h = LENGTH / ELEMENTS
        xs, dxs = [], []
        for e in range(ELEMENTS):
            for xi, wt in GAUSS:
                xs.append(e * h + xi * h)
                dxs.append(wt * h)
        n = len(xs)
        delta = 1e-5
        arr = ctypes.c_double * n
        x = arr(*xs)
        xp, xm = arr(*[v + delta for v in xs]), arr(*[v - delta for v in xs])
        freq, w, wx, th = [], [], [], []
        for i in range(MODES):
            m = Mode()
            ok(lib.rb_modes_get(modes, i, ctypes.byref(m)), "rb_modes_get")
            freq.append(2.0 * math.pi * m.frequency)
            wv, tv, wp, wm = arr(), arr(), arr(), arr()
            ok(lib.rb_modes_shape(modes, i, x, n, wv, tv), "rb_modes_shape")
            ok(lib.rb_modes_shape(modes, i, xp, n, wp, None), "rb_modes_shape")
            ok(lib.rb_modes_shape(modes, i, xm, n, wm, None), "rb_modes_shape")
            w.append(list(wv))
            th.append(list(tv))
            wx.append([(a - b) / (2.0 * delta) for a, b in zip(wp, wm)])
    finally:
        if modes:
            lib.rb_modes_free(modes)
        lib.rb_config_free(cfg)
    return {"omega": OMEGA, "length": LENGTH, "pitch": pitch, "mass": sec.mass,
            "offset": sec.offset, "polar_inertia": sec.polar_inertia, "freq": freq, "x": xs,
            "dx": dxs, "w": w, "wx": wx, "theta": th}


def write(c, path):
    """One header line (modes, stations, Ω, l, pitch, ρA, e, I_cg), the circular frequencies, then
    one line per station: x, dx, then w, w′, θ of every mode."""
    n_modes, n_st = len(c["freq"]), len(c["x"])
    lines = [f"{n_modes} {n_st} {c['omega']!r} {c['length']!r} {c['pitch']!r} {c['mass']!r} "
             f"{c['offset']!r} {c['polar_inertia']!r}", " ".join(repr(f) for f in c["freq"])]
    for k in range(n_st):
        vals = [c["x"][k], c["dx"][k]]
        for field in ("w", "wx", "theta"):
            vals += [c[field][i][k] for i in range(n_modes)]
        lines.append(" ".join(repr(v) for v in vals))
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    write(coefficients(sys.argv[1], float(sys.argv[3]) if len(sys.argv) > 3 else PITCH),
          sys.argv[2])
