"""The forward-flight floor (bench/floor_flight.c): its coefficients, its sub-step count and
its timing, for bench/run.py (parts 6 and 7).

**Coefficients.** The floor's operation count does not depend on the values; its sub-step
count does (the accuracy scan below), so the floor steps the paper's blade's own modes:
`rb_modal_analysis` of the default configuration (40 elements, 10 modes) at Ω and the
forward-flight pitch through RotorBlade's C API, the mass-normalised shapes w and θ at the
model's 120 aerodynamic stations (three Gauss–Legendre points per element,
src/flight/response.rs `AERO_GAUSS`), w′ by a central difference of w (the element shapes are
cubic Hermite: the difference's error is δ²/6 w‴, about 1e-11 of the slope at δ = 1e-5 m), and
the section's ρA, e and I_cg for the root-load functionals.

**Sub-steps.** `floor_flight COEFFS BLADES accuracy STEPS` runs the floor at N = 1, 2, 4, 8, 16
sub-steps per 1 ms against its own N = 256 and reports the largest error over STEPS steps
relative to the peak, of blade 1's root shear and the three hub moments; the floor is timed at
the smallest N within ACCURACY (the project's criterion) in all four. Beside it, what the model
itself takes at the same condition (`model_substeps`): the FMU run at solver.tolerance = 1e-2
(one sub-step always, the estimate then that of one sub-step) and at its default, the accepted
count per step inferred from the ratio of the two estimates (step doubling's estimate falls as
the fifth power of the sub-step, so n = round(2^(log2(ratio)/5))).

    python bench/flight_floor.py LIBROTORBLADE.so OUT [PITCH]

writes OUT, the text file of numbers the floor reads (`floor_flight.c`, `read_coefficients`).
"""

from __future__ import annotations

import ctypes
import json
import math
import pathlib
import subprocess
import sys

MODES = 10
ELEMENTS = 40
LENGTH = 4.91  # blade.length, m (docs/INTERFACE.md)
OMEGA = 44.5  # rotor.omega, rad/s
# rotor.pitch of the mu = 0.2 case (the paper's trim of Eq. 25; bench/run.py's "flight").
PITCH = 0.08459647381870646
# The project's accuracy criterion: the error of the root shear and hub moments relative to
# their peak.
ACCURACY = 4e-7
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


def accuracy(exe, coeffs, blades, steps):
    """The floor's own sub-step scan; `chosen` the smallest N within ACCURACY."""
    r = subprocess.run([str(exe), str(coeffs), str(blades), "accuracy", str(steps)],
                       capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError(f"floor_flight accuracy: {r.stderr.strip()}")
    scan = json.loads(r.stdout)
    ok = [int(n) for n, errs in scan["relative_error"].items() if max(errs) <= ACCURACY]
    scan["chosen"] = min(ok) if ok else None
    return scan


def timing(exe, coeffs, blades, substeps, steps, repeats=5):
    r = subprocess.run([str(exe), str(coeffs), str(blades), str(substeps), str(steps),
                        str(repeats)], capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError(f"floor_flight: {r.stderr.strip()}")
    return json.loads(r.stdout)


def model_substeps(fmu, configs, stop=1.0):
    """The model's accepted sub-steps per 1 ms step, from `solver.error_estimate` at the
    default tolerance and at 1e-2 (module documentation): {name: {n: count of steps}}."""
    import fmpy
    import numpy as np

    out = {}
    for name, start in configs.items():
        est = {}
        for tol in (None, 1e-2):
            sv = dict(start)
            if tol is not None:
                sv["solver.tolerance"] = tol
            r = fmpy.simulate_fmu(str(fmu), start_values=sv, stop_time=stop, step_size=1e-3,
                                  output_interval=1e-3, output=["solver.error_estimate"],
                                  fmi_type="CoSimulation")
            est[tol] = np.asarray(r["solver.error_estimate"][1:])
        n = np.round(2.0 ** (np.log2(est[1e-2] / est[None]) / 5.0)).astype(int)
        values, counts = np.unique(n, return_counts=True)
        out[name] = {"substeps": {int(v): int(c) for v, c in zip(values, counts)},
                     "estimate_one_substep_median": float(np.median(est[1e-2])),
                     "estimate_default_median": float(np.median(est[None]))}
    return out


def measure(exe, exe_avx2, coeffs, quick, steps, fmu=None, configs=None):
    """Parts 6 and 7's floor: the accuracy scan and the timing at the chosen N, one blade
    (Glauert's inflow) and four blades with Pitt–Peters; the model's own sub-steps."""
    exe, coeffs = pathlib.Path(exe), pathlib.Path(coeffs)
    if not exe.exists() or not coeffs.exists():
        return {"available": False, "why": f"{exe} or {coeffs} missing (make bench builds them)"}
    out = {"available": True, "accuracy": ACCURACY}
    # Timed as bench/fmi_bench.c times the FMU in parts 6 and 7 (5 runs of `steps` steps,
    # bench/run.py `fmi_real`), so that on a shared machine both see its load alike.
    repeats = 5
    for key, blades in (("one", 1), ("four", 4)):
        scan = accuracy(exe, coeffs, blades, 300)
        n = scan["chosen"]
        if n is None:
            return {"available": False, "why": f"floor_flight {blades} blades: no N <= 16 "
                    f"within {ACCURACY:g}: {scan}"}
        rec = {"scan": scan, "substeps": n,
               "time": timing(exe, coeffs, blades, n, steps, repeats)}
        if exe_avx2 is not None and pathlib.Path(exe_avx2).exists():
            rec["time_avx2"] = timing(exe_avx2, coeffs, blades, n, steps, repeats)
        out[key] = rec
    if fmu is not None and configs:
        out["model"] = model_substeps(fmu, configs, stop=0.3 if quick else 1.0)
    return out


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    write(coefficients(sys.argv[1], float(sys.argv[3]) if len(sys.argv) > 3 else PITCH),
          sys.argv[2])
