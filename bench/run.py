"""`make bench`: every RotorBlade benchmark in one command, one table, one JSON file.

1. Rust, in-process (target/release/rotorblade-bench): Model::new at 10..200 elements, one
   communication step + outputs at 5..40 modes, the phases of initialization.
2. The C host (target/c_bench, tests/c/bench.c): 10^6 steps of 1 ms with the outputs read after
   each, ns per step and the real-time factor; and the default hover as the accuracy reference.
3. fmpy end-to-end: fmpy.simulate_fmu of the default 2 s hover at 1 ms output interval, for
   RotorBlade.fmu and for a trivial one-state FMU (bench/trivial), the host's own overhead.
3b. The FMI path (target/bench/fmi_getreal_bench, bench/fmi_getreal_bench.c): the FMU's own binary dlopen()ed,
   fmi2DoStep alone, + one fmi2GetReal of the 7 outputs, + 7 single-variable fmi2GetReal calls,
   and the trivial FMU's fmi2DoStep + fmi2GetReal(1), in the same run.
4. The SciPy implementation of the same modal model (bench/scipy_model.py): solve_ivp with the
   tolerance tightened until tip.w agrees with the exact solution to 1e-6 of its peak.
5. Real blades (issue 11): initialization and step cost of a flap-lag-torsion blade file
   (REAL_BLADE, 40 elements, exact sampling, 10 modes) against the paper's default blade,
   in-process (part 1), through the C API (target/c_bench BLADE) and through FMI
   (target/bench/fmi_bench: fmi2Instantiate .. fmi2ExitInitializationMode, and
   fmi2DoStep + one fmi2GetReal of the seven outputs), printed as ratios.
6. Forward flight (issue 12): the fmi_bench step of part 5 at mu = 0.2 with cyclic against the
   hover step.
7. The rotor (issue 13): at the same flight condition, four blades with Pitt-Peters inflow in
   one instance against one blade, both read for their hub outputs.
6-7. Their floor (bench/floor_flight.c, bench/flight_floor.py): the forward-flight step's
   arithmetic by hand, one blade and four with Pitt-Peters, at the sub-steps its own accuracy
   scan needs; FMI / floor and the real-time factors, and the model's own sub-step count.

Nothing here asserts on wall time: every ratio is between numbers measured in this run.
"""

from __future__ import annotations

import argparse
import csv
import io
import json
import os
import pathlib
import platform
import statistics
import subprocess
import sys
import time

# One BLAS thread: the SciPy model's matrices are small (160 x 160), and on a 2-core machine
# shared with a running benchmark OpenBLAS's spinning threads only add noise.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "bench"))

import scipy_model  # noqa: E402

FMU = ROOT / "fmu" / "RotorBlade.fmu"
# The host-overhead references (bench/trivial/package.py): one output; nine outputs, as many as
# RotorBlade records; RotorBlade's own modelDescription.xml over the trivial binary.
REFERENCES = {name: ROOT / "target" / "bench" / f"{name}.fmu"
              for name in ("Trivial", "Trivial9", "TrivialSameXML")}
TRIVIAL = REFERENCES["Trivial"]
RUST_BENCH = ROOT / "target" / "release" / "rotorblade-bench"
C_BENCH = ROOT / "target" / "c_bench"
FMI_BENCH = ROOT / "target" / "bench" / "fmi_bench"
# The per-step FMI path of issue 14 (bench/fmi_getreal_bench.c): one call of 7 vs 7 calls.
FMI_GETREAL_BENCH = ROOT / "target" / "bench" / "fmi_getreal_bench"
FLOOR = ROOT / "target" / "bench" / "floor"
FLOOR_AVX2 = ROOT / "target" / "bench" / "floor_avx2"
# The forward-flight floor of parts 6 and 7 and its coefficients (bench/flight_floor.py).
FLOOR_FLIGHT = ROOT / "target" / "bench" / "floor_flight"
FLOOR_FLIGHT_AVX2 = ROOT / "target" / "bench" / "floor_flight_avx2"
FLOOR_FLIGHT_COEFFS = ROOT / "target" / "bench" / "floor_flight.dat"
# The forward-flight condition of parts 6 and 7 (fmi_real's "flight" and "rotor4").
FLIGHT_START = {"aero.model": 3, "hub.velocity[1]": 43.7, "rotor.cyclic_sin": -0.04}
ROTOR4_START = dict(FLIGHT_START, **{"rotor.blades": 4, "rotor.inflow": 2})
# The real blade of part 5: BModes certification blade 1 (21 stations, non-uniform), its main
# .bmi file, as the FMU ships it under resources/ (and, absolute, for the C API).
REAL_BLADE = "blades/certtest01_nonunif_blade/Test01_nonunif_blade.bmi"
REAL_BLADE_PATH = ROOT / "tests" / "data" / REAL_BLADE
SEVEN = ("tip.w", "tip.w_dot", "tip.theta", "tip.theta_dot", "root.shear", "root.flap_moment",
         "root.torque")
# The hub outputs a fuselage model reads from the rotor (issue 13).
HUB_OUTPUTS = ("hub.force[1]", "hub.force[2]", "hub.force[3]", "hub.moment[1]", "hub.moment[2]",
               "hub.moment[3]", "rotor.shaft_torque")
ACCURACY = 1e-6  # of the peak |tip.w|

TARGETS = {
    "c_step_ns": 100.0,  # 1 ms step with outputs read, C host, 10 modes
    "fmpy_ratio": 1.2,  # fmpy end-to-end against the trivial FMU
    "scipy_speedup": 1000.0,  # SciPy time / C-host time at equal accuracy
    "init_ms": 5.0,  # Model::new at the default mesh
    "floor_fmi": 1.5,  # FMI step + one fmi2GetReal of the outputs / the hand-written floor
    "floor_native": 1.2,  # native C API step + outputs / the hand-written floor
    "per_vr_ratio": 1.3,  # issue 14: seven fmi2GetReal(1) / one fmi2GetReal(7), with fmi2DoStep
}


def log(*a):
    print(*a, file=sys.stderr, flush=True)


def machine():
    model = "unknown"
    try:
        for line in pathlib.Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass

    def version(cmd):
        try:
            return subprocess.run(cmd, capture_output=True, text=True).stdout.splitlines()[0]
        except (OSError, IndexError):
            return "unknown"

    import fmpy
    import scipy

    return {
        "nproc": int(version(["nproc"]) or os.cpu_count() or 0),
        "cpu": model,
        "kernel": platform.release(),
        "load_average_at_start": os.getloadavg(),
        "rustc": version(["rustc", "--version"]),
        "gcc": version(["gcc", "--version"]),
        "python": platform.python_version(),
        "numpy": np.__version__,
        "scipy": scipy.__version__,
        "fmpy": fmpy.__version__,
    }


# ---------------------------------------------------------------------------------------------
# 1. Rust


def rust(out_dir, quick):
    path = out_dir / "rust.json"
    cmd = [str(RUST_BENCH), "--json", str(path)]
    if quick:
        cmd += ["--samples", "5", "--sample-ms", "5"]
    log("[rust] " + " ".join(cmd))
    subprocess.run(cmd, check=True)
    data = json.loads(path.read_text())
    return data


def rust_find(data, group, elements=None, modes=None, name=None):
    for r in data["records"]:
        if r["group"] != group:
            continue
        if elements is not None and r["elements"] != elements:
            continue
        if modes is not None and r["modes"] != modes:
            continue
        if name is not None and name not in r["name"]:
            continue
        return r
    return None


# ---------------------------------------------------------------------------------------------
# 2. The C host


def c_host(quick):
    if not C_BENCH.exists():
        return {"available": False, "why": "target/c_bench was not built (make bench builds it)"}
    out = {"available": True}
    steps = "100000" if quick else "1000000"
    for modes in (10, 30):
        log(f"[c] {C_BENCH.name} {steps} {modes}")
        r = subprocess.run([str(C_BENCH), steps, str(modes)], capture_output=True, text=True)
        if r.returncode != 0:
            return {"available": False, "why": f"c_bench failed: {r.stderr.strip()}"}
        out[f"modes_{modes}"] = json.loads(r.stdout)
    log(f"[c] {C_BENCH.name} {steps} 10 {REAL_BLADE_PATH}")
    r = subprocess.run([str(C_BENCH), steps, "10", str(REAL_BLADE_PATH)], capture_output=True,
                       text=True)
    if r.returncode != 0:
        return {"available": False, "why": f"c_bench (real blade) failed: {r.stderr.strip()}"}
    out["real_modes_10"] = json.loads(r.stdout)
    r = subprocess.run([str(C_BENCH), "--hover"], capture_output=True, text=True)
    if r.returncode != 0:
        return {"available": False, "why": f"c_bench --hover failed: {r.stderr.strip()}"}
    rows = list(csv.DictReader(io.StringIO(r.stdout)))
    out["hover"] = {k: np.array([float(row[k]) for row in rows]) for k in rows[0]}
    return out


# ---------------------------------------------------------------------------------------------
# 3b. The FMI path, from C


def fmi_path(quick):
    """fmi2DoStep + fmi2GetReal through the FMU's own binary (extracted from the FMU), and the
    trivial FMU's the same way, both from bench/fmi_getreal_bench.c."""
    import zipfile

    import fmpy

    if not FMI_GETREAL_BENCH.exists():
        return {"available": False, "why": f"{FMI_GETREAL_BENCH} was not built (make bench builds it)"}
    steps = "100000" if quick else "1000000"
    out = {"available": True}
    for name, fmu, names in (("RotorBlade", FMU, SEVEN), ("Trivial", TRIVIAL, None)):
        md = fmpy.read_model_description(str(fmu), validate=False)
        vr = {v.name: v.valueReference for v in md.modelVariables}
        if names is None:
            names = [v.name for v in md.modelVariables if v.causality == "output"]
        so = FMI_GETREAL_BENCH.parent / f"fmi_{name}.so"
        with zipfile.ZipFile(fmu) as z:
            so.write_bytes(z.read(f"binaries/linux64/{md.coSimulation.modelIdentifier}.so"))
        cmd = [str(FMI_GETREAL_BENCH), str(so), md.guid, steps, *[str(vr[n]) for n in names]]
        log("[fmi] " + " ".join(cmd))
        r = subprocess.run(cmd, capture_output=True, text=True)
        if r.returncode != 0:
            return {"available": False, "why": f"fmi_getreal_bench {name} failed: {r.stderr.strip()}"}
        out[name] = json.loads(r.stdout)
    rb = out["RotorBlade"]
    out["per_vr_ratio_min"] = rb["per_vr_ns_min"] / rb["one_call_ns_min"]
    out["one_call_over_trivial_min"] = rb["one_call_ns_min"] / out["Trivial"]["one_call_ns_min"]
    return out


def flight_steps_of(quick):
    """Steps per run of the forward-flight cases (fmi_bench and the floor alike): a
    forward-flight step costs about a thousand hover steps, so fewer of them."""
    return 2000 if quick else 20000


def has_avx2_fma():
    cpuinfo = pathlib.Path("/proc/cpuinfo")
    flags = cpuinfo.read_text() if cpuinfo.exists() else ""
    return " avx2" in flags and " fma" in flags


def floor_flight(quick):
    """bench/floor_flight.c through bench/flight_floor.py (parts 6 and 7's floor)."""
    import flight_floor

    log("[floor_flight] accuracy scan, timing, the model's sub-steps")
    try:
        return flight_floor.measure(FLOOR_FLIGHT, FLOOR_FLIGHT_AVX2 if has_avx2_fma() else None,
                                    FLOOR_FLIGHT_COEFFS, quick, flight_steps_of(quick), FMU,
                                    {"one blade": FLIGHT_START, "four blades": ROTOR4_START})
    except RuntimeError as e:
        return {"available": False, "why": str(e)}


def floor(quick):
    """bench/floor.c: the hover step's arithmetic written by hand (issue 14's floor), with the
    issue's dense 9 x 25 output map and with RotorBlade's own sparse one."""
    if not FLOOR.exists():
        return {"available": False, "why": f"{FLOOR} was not built (make bench builds it)"}
    def run(exe, kind):
        r = subprocess.run([str(exe), "100000" if quick else "1000000", "5", kind],
                           capture_output=True, text=True)
        return json.loads(r.stdout) if r.returncode == 0 else r.stderr.strip()

    out = {"available": True}
    for kind in ("dense", "sparse"):
        out[kind] = run(FLOOR, kind)
        if isinstance(out[kind], str):
            return {"available": False, "why": f"floor failed: {out[kind]}"}
    # The table's floor is the statement of it (dense).
    out.update({k: out["dense"][k] for k in ("ns_per_step_min", "ns_per_step")})
    # For information (no target): the same floor built for AVX2 + FMA (-mavx2 -mfma, GCC
    # contracting to fused multiply-adds), where the CPU has them; RotorBlade chooses its AVX2
    # kernels at run time (without fused operations, for the same bits everywhere).
    if FLOOR_AVX2.exists() and has_avx2_fma():
        avx = run(FLOOR_AVX2, "dense")
        if not isinstance(avx, str):
            out["dense_avx2"] = avx
    return out


# ---------------------------------------------------------------------------------------------
# 3. fmpy end-to-end


def fmpy_bench(repeats):
    import shutil
    import tempfile

    import fmpy

    kw = dict(output_interval=1e-3, fmi_type="CoSimulation")
    res = {}
    # Warm-up (imports, first dlopen, page cache).
    fmpy.simulate_fmu(str(FMU), **kw)
    runs = [("RotorBlade", FMU), *REFERENCES.items()]
    for _name, path in REFERENCES.items():
        fmpy.simulate_fmu(str(path), **kw)
    times = {name: [] for name, _ in runs}
    for _ in range(repeats):  # interleaved, so drifts in machine load hit all alike
        for name, path in runs:
            t0 = time.perf_counter()
            r = fmpy.simulate_fmu(str(path), **kw)
            times[name].append(time.perf_counter() - t0)
            res.setdefault(f"{name}_rows", len(r))
    # Where fmpy's time goes: reading (and validating) modelDescription.xml, and the simulation
    # proper on an already-extracted FMU with its description read once.
    parts = {}
    for name, path in runs:
        t_md = []
        for _ in range(repeats):
            t0 = time.perf_counter()
            fmpy.read_model_description(str(path), validate=True)
            t_md.append(time.perf_counter() - t0)
        tmp = tempfile.mkdtemp(prefix="rb-bench-")
        try:
            fmpy.extract(str(path), tmp)
            md = fmpy.read_model_description(tmp, validate=False)
            t_sim = []
            for _ in range(repeats):
                t0 = time.perf_counter()
                fmpy.simulate_fmu(tmp, validate=False, model_description=md, **kw)
                t_sim.append(time.perf_counter() - t0)
        finally:
            shutil.rmtree(tmp, ignore_errors=True)
        parts[name] = {
            "read_model_description_s": statistics.median(t_md),
            "simulate_extracted_s": statistics.median(t_sim),
        }
    res["diagnosis"] = fmpy_diagnosis(repeats)
    res["end_to_end_s"] = {k: statistics.median(v) for k, v in times.items()}
    res["end_to_end_min_s"] = {k: min(v) for k, v in times.items()}
    res["parts"] = parts
    res["ratio"] = res["end_to_end_s"]["RotorBlade"] / res["end_to_end_s"]["Trivial"]
    res["ratios_min"] = {name: res["end_to_end_min_s"]["RotorBlade"] / res["end_to_end_min_s"][name]
                         for name in REFERENCES}
    res["ratio_simulation_only"] = (
        parts["RotorBlade"]["simulate_extracted_s"] / parts["Trivial"]["simulate_extracted_s"]
    )
    res["repeats"] = repeats
    return res


def fmpy_step_sizes(start=0.0, stop=2.0, interval=1e-3):
    """The communication step sizes fmpy's simulateCS passes for a fixed output interval
    (next point start + (n + 1) * interval, step = next - time), as in fmpy 0.3."""
    hs, t = [], start
    n = int(round((stop - start) / interval))
    for i in range(n):
        nxt = start + (i + 1) * interval
        hs.append(nxt - t)
        t = nxt
    return hs


def fmpy_diagnosis(repeats):
    """Per-call costs through fmpy's FMU2Slave (ctypes), RotorBlade against the trivial FMU:
    instantiate + initialize, doStep at a constant h and at fmpy's own h sequence (which
    varies in the last bits), and reading every output once per step."""
    import shutil
    import tempfile

    import fmpy
    from fmpy.fmi2 import FMU2Slave

    hs = fmpy_step_sizes()
    out = {
        "fmpy_distinct_step_sizes": len(set(hs)),
        "fmpy_step_size_changes": sum(1 for a, b in zip(hs, hs[1:]) if a != b),
        "steps": len(hs),
    }
    for name, path in (("RotorBlade", FMU), ("Trivial", TRIVIAL), ("Trivial9", REFERENCES["Trivial9"])):
        tmp = tempfile.mkdtemp(prefix="rb-bench-")
        try:
            fmpy.extract(str(path), tmp)
            md = fmpy.read_model_description(tmp, validate=False)
            vrs = [v.valueReference for v in md.modelVariables if v.causality == "output"]
            t_init, t_const, t_fmpy, t_get = [], [], [], []
            for _ in range(repeats):
                fmu = FMU2Slave(guid=md.guid, unzipDirectory=tmp, instanceName="bench",
                                modelIdentifier=md.coSimulation.modelIdentifier)
                t0 = time.perf_counter()
                fmu.instantiate()
                fmu.setupExperiment(startTime=0.0, stopTime=2.0)
                fmu.enterInitializationMode()
                fmu.exitInitializationMode()
                t_init.append(time.perf_counter() - t0)
                t, t0 = 0.0, time.perf_counter()
                for _h in hs:
                    fmu.doStep(t, 1e-3)
                    t += 1e-3
                t_const.append((time.perf_counter() - t0) / len(hs))
                fmu.reset()
                fmu.setupExperiment(startTime=0.0, stopTime=2.0)
                fmu.enterInitializationMode()
                fmu.exitInitializationMode()
                t, t0 = 0.0, time.perf_counter()
                for h in hs:
                    fmu.doStep(t, h)
                    t += h
                t_fmpy.append((time.perf_counter() - t0) / len(hs))
                t0 = time.perf_counter()
                for _h in hs:
                    fmu.getReal(vrs)
                t_get.append((time.perf_counter() - t0) / len(hs))
                fmu.terminate()
                fmu.freeInstance()
        finally:
            shutil.rmtree(tmp, ignore_errors=True)
        out[name] = {
            "outputs": len(vrs),
            "instantiate_initialize_s": statistics.median(t_init),
            "doStep_constant_h_s": statistics.median(t_const),
            "doStep_fmpy_h_s": statistics.median(t_fmpy),
            "getReal_outputs_s": statistics.median(t_get),
        }
    return out


# ---------------------------------------------------------------------------------------------
# 5. Real blades through FMI


def fmi_real(quick):
    """fmi_bench on the paper's default blade and on REAL_BLADE (blade.properties relative to
    the FMU's resources/, solver.elements = 40, solver.property_sampling = 1 exact), one after
    the other, the pair repeated (interleaved) and the minimum kept."""
    import shutil
    import tempfile

    import fmpy

    if not FMI_BENCH.exists():
        return {"available": False, "why": f"{FMI_BENCH} was not built (make bench builds it)"}
    tmp = tempfile.mkdtemp(prefix="rb-bench-fmi-")
    try:
        fmpy.extract(str(FMU), tmp)
        md = fmpy.read_model_description(tmp, validate=False)
        vr = {v.name: v.valueReference for v in md.modelVariables}
        binary = pathlib.Path(tmp, "binaries", "linux64",
                              md.coSimulation.modelIdentifier + ".so")
        uri = pathlib.Path(tmp, "resources").as_uri()
        outs = ",".join(str(vr[n]) for n in SEVEN)
        hub_outs = ",".join(str(vr[n]) for n in HUB_OUTPUTS)
        flight = [f"i:{vr['aero.model']}=3", f"r:{vr['hub.velocity[1]']}=43.7",
                  f"r:{vr['rotor.cyclic_sin']}=-0.04"]
        configs = {
            "default": [],
            "real": [f"s:{vr['blade.properties']}={REAL_BLADE}", f"i:{vr['solver.elements']}=40",
                     f"i:{vr['solver.property_sampling']}=1"],
            # Issue 12: forward flight at mu = 0.2 with cyclic, the paper's blade.
            "flight": flight,
            # Issue 13: the same flight condition, one blade and a four-blade rotor with
            # Pitt-Peters inflow, each read for its hub outputs.
            "flight_hub": flight,
            "rotor4": flight + [f"i:{vr['rotor.blades']}=4", f"i:{vr['rotor.inflow']}=2"],
        }
        out_of = {"flight_hub": hub_outs, "rotor4": hub_outs}
        inits, steps = ("10", "100000") if quick else ("20", "1000000")
        flight_steps = str(flight_steps_of(quick))
        res = {name: [] for name in configs}
        for _ in range(1 if quick else 2):
            for name, sets in configs.items():
                n = flight_steps if name in ("flight", "flight_hub", "rotor4") else steps
                o = out_of.get(name, outs)
                cmd = [str(FMI_BENCH), str(binary), uri, md.guid, inits, n, o, *sets]
                log(f"[fmi] {FMI_BENCH.name} ({name}) {inits} inits, {n} steps")
                r = subprocess.run(cmd, capture_output=True, text=True)
                if r.returncode != 0:
                    return {"available": False, "why": f"fmi_bench {name}: {r.stderr.strip()}"}
                res[name].append(json.loads(r.stdout))
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    out = {"available": True, "blade": REAL_BLADE}
    for name, runs in res.items():
        out[name] = {
            "init_min_s": min(x["init_min_s"] for x in runs),
            "init_s": statistics.median(x["init_s"] for x in runs),
            "ns_per_step_min": min(x["ns_per_step_min"] for x in runs),
            "ns_per_step": statistics.median(x["ns_per_step"] for x in runs),
            "runs": runs,
        }
    return out


# ---------------------------------------------------------------------------------------------
# 4. SciPy


def scipy_bench(reference, reference_name, repeats, budget_s):
    blade, vals = scipy_model.blade_from_fmu(str(FMU))
    t_setup = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        model = scipy_model.ModalModel(blade)
        t_setup.append(time.perf_counter() - t0)
    t = reference["time"]
    ref = reference["tip.w"]
    peak = float(np.max(np.abs(ref)))
    res = {
        "reference": reference_name,
        "trim_pitch_rel_diff": abs(blade.trim_pitch - vals["rotor.pitch_trim"])
        / vals["rotor.pitch_trim"],
        "setup_s": statistics.median(t_setup),
        "setup_min_s": min(t_setup),
        "tip_w_peak_m": peak,
        "criterion": f"max |tip.w - {reference_name}| <= {ACCURACY:g} x peak |tip.w|",
        "atol_over_rtol": 1e-2,
    }
    # The model's own floor: at the tightest tolerance, the two exact-in-space models agree
    # to rounding (so what the scan finds is the integrator's error).
    floor = model.simulate(t, method="DOP853", rtol=1e-12, atol=1e-14)
    res["floor"] = {
        name: float(np.max(np.abs(floor[name] - reference[name])) / np.max(np.abs(reference[name])))
        for name in ("tip.w", "tip.theta", "root.shear", "root.flap_moment", "root.torque")
        if name in reference
    }
    methods = {}
    for method in ("DOP853", "RK45", "LSODA"):
        scan = []
        chosen = None
        for e in range(3, 13):
            rtol = 10.0**-e
            t0 = time.perf_counter()
            out = model.simulate(t, method=method, rtol=rtol, atol=rtol * res["atol_over_rtol"])
            dt = time.perf_counter() - t0
            err = float(np.max(np.abs(out["tip.w"] - ref)) / peak)
            scan.append({"rtol": rtol, "err_over_peak": err, "time_s": dt, "nfev": out["nfev"]})
            log(f"[scipy] {method} rtol {rtol:.0e}: err/peak {err:.2e}, {dt:.2f} s, "
                f"{out['nfev']} RHS calls")
            if err <= ACCURACY:
                chosen = scan[-1]
                break
            if dt > budget_s:
                break
        entry = {"scan": scan}
        if chosen:
            times = [chosen["time_s"]]
            for _ in range(repeats - 1):
                t0 = time.perf_counter()
                model.simulate(t, method=method, rtol=chosen["rtol"],
                               atol=chosen["rtol"] * res["atol_over_rtol"])
                times.append(time.perf_counter() - t0)
            entry.update(rtol=chosen["rtol"], err_over_peak=chosen["err_over_peak"],
                         nfev=chosen["nfev"], run_s=statistics.median(times),
                         run_min_s=min(times))
        methods[method] = entry
    res["methods"] = methods
    ok = {m: e for m, e in methods.items() if "run_s" in e}
    if ok:
        best = min(ok, key=lambda m: ok[m]["run_s"])
        res["best"] = best
        res["best_run_s"] = ok[best]["run_s"]
    return res


# ---------------------------------------------------------------------------------------------
# The table


def fmt_ns(ns):
    if ns is None:
        return "n/a"
    if ns >= 1e6:
        return f"{ns / 1e6:.3f} ms"
    if ns >= 1e3:
        return f"{ns / 1e3:.2f} us"
    return f"{ns:.1f} ns"


def verdict(ok):
    return "met" if ok else "MISSED"


def report(results):
    """The table. Verdicts and the small tables use the best (minimum) of the repeated
    measurements: on a shared machine other processes only ever add time, so the minimum is
    the most repeatable estimate of what the code costs; the median is shown beside it."""
    m = results["machine"]
    rs = results["rust"]
    c = results["c_host"]
    fm = results["fmpy"]
    sp = results["scipy"]
    lines = []
    add = lines.append
    add(f"Machine: nproc {m['nproc']}, {m['cpu']}; load average {m['load_average_at_start'][0]:.2f} "
        f"at start, {m['load_average_at_end'][0]:.2f} at end; {m['rustc']}; Python {m['python']}, "
        f"NumPy {m['numpy']}, SciPy {m['scipy']}, FMPy {m['fmpy']}")
    add(f"Rust: {rs['harness']} ({rs['samples']} samples of ~{rs['sample_ms']} ms). "
        "Verdicts on the best (min) of the repeats; the median beside it.")
    add("")
    w = 60
    add(f"{'benchmark':<{w}} {'best':>11} {'median':>11}   {'target':>11}  verdict")
    add("-" * (w + 50))
    targets = []

    def row(name, best, median="", target="", ok=None):
        add(f"{name:<{w}} {best:>11} {median:>11}   {target:>11}  {'' if ok is None else verdict(ok)}")
        if ok is not None:
            targets.append(f"  {name.strip()}: {best} (target {target}): {verdict(ok)}")

    def ms(sec):
        return f"{sec * 1e3:.1f} ms"

    def rrow(name, rec, target="", limit=None):
        ok = None if limit is None else rec["min_ns"] <= limit
        row(name, fmt_ns(rec["min_ns"]), fmt_ns(rec["median_ns"]), target, ok)

    init40 = rust_find(rs, "init", elements=40, modes=10)
    rrow("Rust  Model::new, 40 elements (default), 10 modes", init40,
         f"<= {TARGETS['init_ms']:g} ms", TARGETS["init_ms"] * 1e6)
    # Issue 14: the kept modes only at initialization, the other reported ones on first read.
    # The path before (every reported mode solved at initialization) is reconstructed from the
    # phases of this same run: Model::new - solve(kept) + solve(reported).
    s_kept = rust_find(rs, "init_phase", name="Modes::solve, 10 modes of 160 DOFs")
    s_all = rust_find(rs, "init_phase", name="Modes::solve, 40 modes of 160 DOFs")
    before = init40["min_ns"] - s_kept["min_ns"] + s_all["min_ns"]
    row("Rust    the path before (40 modes solved at init), reconstructed", fmt_ns(before))
    ratio = init40["min_ns"] / before
    row("Rust    Model::new now / before", f"{ratio:.2f} x", "", "<= 0.5 x", ratio <= 0.5)
    rrow("Rust    Model::new + every reported mode read (lazy solve)",
         rust_find(rs, "init_phase", name="Model::new + every reported mode read"))
    rrow("Rust    Model::new while an equal model is alive (modes shared)",
         rust_find(rs, "init_phase", name="while an equal model is alive"))
    rrow("Rust  Model::new, 200 elements", rust_find(rs, "init", elements=200, modes=10))
    for n in (10, 30):
        rrow(f"Rust  step(1 ms) + outputs(), {n} modes", rust_find(rs, "step", elements=40, modes=n))
    rrow("Rust    step(1 ms) alone, 10 modes", rust_find(rs, "step_phase", name="alone"))
    rrow("Rust    outputs() alone, 10 modes (same state: overlaps)",
         rust_find(rs, "step_phase", name="outputs"))
    if c["available"]:
        for n in (10, 30):
            cc = c[f"modes_{n}"]
            lim = TARGETS["c_step_ns"] if n == 10 else None
            row(f"C host 1 ms step + 7 outputs read, {n} modes ({cc['steps']:.0e} steps)",
                fmt_ns(cc["ns_per_step_min"]), fmt_ns(cc["ns_per_step"]),
                f"<= {lim:g} ns" if lim else "", cc["ns_per_step_min"] <= lim if lim else None)
            rtf = 1e-3 / (cc["ns_per_step_min"] * 1e-9)
            row(f"C host   real-time factor, {n} modes", f"{rtf:.3g} x",
                f"{cc['realtime_factor']:.3g} x", ">= 1e4 x" if lim else "",
                rtf >= 1e4 if lim else None)
        c10 = c["modes_10"]
        row("C host   step without reading outputs, 10 modes",
            fmt_ns(c10["ns_per_step_without_outputs_min"]), fmt_ns(c10["ns_per_step_without_outputs"]))
        row("C host rb_instance_new, defaults", fmt_ns(c10["init_ms_min"] * 1e6),
            fmt_ns(c10["init_ms"] * 1e6), f"<= {TARGETS['init_ms']:g} ms",
            c10["init_ms_min"] <= TARGETS["init_ms"])
    else:
        row("C host 1 ms step + 7 outputs read, 10 modes", "unavailable", "",
            f"<= {TARGETS['c_step_ns']:g} ns")
    fp = results["fmi_path"]
    if fp["available"]:
        rb, tr = fp["RotorBlade"], fp["Trivial"]
        n = rb["vrs"]
        row("FMI  fmi2DoStep alone, 10 modes (C host, FMU binary)", fmt_ns(rb["step_only_ns_min"]),
            fmt_ns(rb["step_only_ns_median"]))
        row(f"FMI  fmi2DoStep + one fmi2GetReal of {n} outputs", fmt_ns(rb["one_call_ns_min"]),
            fmt_ns(rb["one_call_ns_median"]))
        row(f"FMI  fmi2DoStep + {n} fmi2GetReal calls of one output", fmt_ns(rb["per_vr_ns_min"]),
            fmt_ns(rb["per_vr_ns_median"]))
        row(f"FMI    ratio {n} calls / one call", f"{fp['per_vr_ratio_min']:.2f} x",
            f"{rb['per_vr_ns_median'] / rb['one_call_ns_median']:.2f} x",
            f"<= {TARGETS['per_vr_ratio']:g} x", fp["per_vr_ratio_min"] <= TARGETS["per_vr_ratio"])
        row("FMI  trivial one-state FMU, fmi2DoStep + fmi2GetReal(1)", fmt_ns(tr["one_call_ns_min"]),
            fmt_ns(tr["one_call_ns_median"]))
        row("FMI    ratio RotorBlade one call / trivial", f"{fp['one_call_over_trivial_min']:.2f} x",
            f"{rb['one_call_ns_median'] / tr['one_call_ns_median']:.2f} x")
        fl = results.get("floor", {})
        if fl.get("available"):
            row("Floor hand-written C of the hover step, the issue's 9 x 25 output map",
                fmt_ns(fl["ns_per_step_min"]), fmt_ns(fl["ns_per_step"]))
            sparse = fl["sparse"]
            row("Floor   the same with RotorBlade's own sparse output map (8 x 15)",
                fmt_ns(sparse["ns_per_step_min"]), fmt_ns(sparse["ns_per_step"]))
            row("FMI    ratio one call of the outputs / sparse floor",
                f"{rb['one_call_ns_min'] / sparse['ns_per_step_min']:.2f} x")
            if "dense_avx2" in fl:
                avx = fl["dense_avx2"]
                row("Floor   the 9 x 25 floor built for AVX2 + FMA (information)",
                    fmt_ns(avx["ns_per_step_min"]), fmt_ns(avx["ns_per_step"]))
                row("FMI    ratio one call of the outputs / AVX2 + FMA floor",
                    f"{rb['one_call_ns_min'] / avx['ns_per_step_min']:.2f} x")
            ratio = rb["one_call_ns_min"] / fl["ns_per_step_min"]
            row("FMI    ratio one call of the outputs / floor", f"{ratio:.2f} x", "",
                f"<= {TARGETS['floor_fmi']:g} x", ratio <= TARGETS["floor_fmi"])
            if c["available"]:
                native = c["modes_10"]["ns_per_step_min"] / fl["ns_per_step_min"]
                row("C host ratio native step + outputs / floor", f"{native:.2f} x", "",
                    f"<= {TARGETS['floor_native']:g} x", native <= TARGETS["floor_native"])
    else:
        row("FMI  fmi2DoStep + fmi2GetReal", "unavailable", "")
    e2e, e2m = fm["end_to_end_s"], fm["end_to_end_min_s"]
    row("fmpy simulate_fmu, 2 s hover at 1 ms, RotorBlade.fmu", ms(e2m["RotorBlade"]),
        ms(e2e["RotorBlade"]))
    row("fmpy simulate_fmu, 2 s at 1 ms, trivial one-state FMU", ms(e2m["Trivial"]), ms(e2e["Trivial"]))
    ratio_min = e2m["RotorBlade"] / e2m["Trivial"]
    row("fmpy   ratio RotorBlade / trivial, end to end", f"{ratio_min:.2f} x", f"{fm['ratio']:.2f} x",
        f"<= {TARGETS['fmpy_ratio']:g} x", ratio_min <= TARGETS["fmpy_ratio"])
    labels = {"Trivial9": "trivial FMU with RotorBlade's nine outputs",
              "TrivialSameXML": "trivial binary under RotorBlade's own modelDescription.xml"}
    for name, label in labels.items():
        row(f"fmpy simulate_fmu, {label}", ms(e2m[name]), ms(e2e[name]))
        row(f"fmpy   ratio RotorBlade / {name}, end to end",
            f"{e2m['RotorBlade'] / e2m[name]:.2f} x", f"{e2e['RotorBlade'] / e2e[name]:.2f} x")
    for name in ("RotorBlade", "Trivial", "Trivial9", "TrivialSameXML"):
        p = fm["parts"][name]
        row(f"fmpy   {name}: read + validate modelDescription.xml", "",
            ms(p["read_model_description_s"]))
        row(f"fmpy   {name}: simulate_fmu on the extracted FMU", "", ms(p["simulate_extracted_s"]))
    dg = fm["diagnosis"]
    for name in ("RotorBlade", "Trivial", "Trivial9"):
        d = dg[name]
        row(f"fmpy   {name}: instantiate .. exitInitializationMode", "",
            f"{d['instantiate_initialize_s'] * 1e3:.2f} ms")
        row(f"fmpy   {name}: doStep, constant h = 1 ms", "", fmt_ns(d["doStep_constant_h_s"] * 1e9))
        row(f"fmpy   {name}: doStep, fmpy's own h sequence", "", fmt_ns(d["doStep_fmpy_h_s"] * 1e9))
        row(f"fmpy   {name}: getReal of its {d['outputs']} output(s)", "",
            fmt_ns(d["getReal_outputs_s"] * 1e9))
    row("SciPy set-up (NumPy assembly, eigh, modal data)", ms(sp["setup_min_s"]), ms(sp["setup_s"]))
    for meth, e in sp["methods"].items():
        if "run_s" in e:
            row(f"SciPy solve_ivp {meth}: rtol {e['rtol']:.0e} needed (err {e['err_over_peak']:.1e})",
                ms(e["run_min_s"]), ms(e["run_s"]))
        else:
            row(f"SciPy solve_ivp {meth}: 1e-6 of peak not reached", "", "")
    if "best" in sp:
        best = sp["methods"][sp["best"]]["run_min_s"]
        if c["available"]:
            c10 = c["modes_10"]
            c_run = c10["ns_per_step_min"] * 1e-9 * 2000
            c_total = c_run + c10["init_ms_min"] * 1e-3
            row(f"SciPy {sp['best']} / C host, 2 s hover, time stepping", f"{best / c_run:.3g} x",
                "", f">= {TARGETS['scipy_speedup']:g} x", best / c_run >= TARGETS["scipy_speedup"])
            row(f"SciPy {sp['best']} / C host, set-up + 2 s hover",
                f"{(best + sp['setup_min_s']) / c_total:.3g} x")
        row(f"SciPy {sp['best']} (set-up + run) / fmpy RotorBlade end to end",
            f"{(best + sp['setup_min_s']) / e2m['RotorBlade']:.3g} x")
    add("")
    if c["available"] and "hover_vs_fmu_max_abs_diff" in c:
        d = c["hover_vs_fmu_max_abs_diff"]
        add("C host hover against the FMU through fmpy, max |diff|: "
            + ", ".join(f"{k} {d[k]:.1e}" for k in ("tip.w", "root.shear", "root.torque") if k in d))
    add(f"SciPy accuracy: {sp['criterion']}, tolerance scanned by decades, atol = "
        f"{sp['atol_over_rtol']:g} rtol; the two models' own floor (DOP853, rtol 1e-12), "
        "max|diff|/peak: " + ", ".join(f"{k} {v:.1e}" for k, v in sp["floor"].items()))
    add(f"fmpy's simulateCS passes h = next point - time: {dg['fmpy_distinct_step_sizes']} distinct "
        f"step sizes (1 ms up to the last bits), changing {dg['fmpy_step_size_changes']} times in "
        f"{dg['steps']} steps.")
    add("")
    add("How cost grows (Rust, in-process, best of samples)")
    add(f"  {'elements':>8} {'DOFs':>5} {'Model::new':>11}      {'modes':>5} {'step+outputs':>13}"
        f" {'Model::new':>11}")
    els = [10, 20, 40, 80, 160, 200]
    mods = [5, 10, 20, 30, 40]
    for i in range(max(len(els), len(mods))):
        left, right = " " * 29, ""
        if i < len(els):
            r = rust_find(rs, "init", elements=els[i], modes=10)
            left = f"  {els[i]:>8} {4 * els[i]:>5} {fmt_ns(r['min_ns']):>11}"
        if i < len(mods):
            st = rust_find(rs, "step", elements=40, modes=mods[i])
            ini = rust_find(rs, "init", elements=40, modes=mods[i])
            right = f"      {mods[i]:>5} {fmt_ns(st['min_ns']):>13} {fmt_ns(ini['min_ns']):>11}"
        add(left + right)
    add("  (left: 10 modes kept; right: 40 elements. Model::new solves the kept modes only;")
    add("   the rest of modes.frequency[1..40] is solved on first read, issue 14.)")
    add("")
    add("Model::new at the default mesh, by phase (Rust, best of samples)")
    total = init40["min_ns"]
    acc = 0.0
    for r in rs["records"]:
        if r["group"] == "init_phase":
            add(f"  {r['name']:<52} {fmt_ns(r['min_ns']):>11}  {100 * r['min_ns'] / total:5.1f} %")
            if "Modes::solve" not in r["name"] or r["modes"] > 10:
                acc += r["min_ns"]
    rest = max(total - acc, 0.0)
    add(f"  {'rest: trim, Response::new (banded K solves, functionals)':<52} {fmt_ns(rest):>11}  "
        f"{100 * rest / total:5.1f} %")
    for r in rs["records"]:
        if r["group"] == "eigen_growth":
            add(f"  finer meshes: {r['name']:<38} {fmt_ns(r['min_ns']):>11}")
    add("")
    lines.extend(real_blade_report(results))
    lines.extend(forward_flight_report(results))
    lines.extend(rotor_report(results))
    add("")
    add("Targets (issues 7 and 14):")
    lines.extend(targets)
    if not c["available"]:
        add("")
        add(f"C host: unavailable ({c['why']})")
    if not fp["available"]:
        add(f"FMI path: unavailable ({fp['why']})")
    return "\n".join(lines)


def real_blade_report(results):
    """Issue 11's ratios: the flap-lag-torsion blade file at 40 elements (exact sampling,
    10 kept modes) against the paper's default blade, each path measured in this run (min of
    repeats)."""
    rs, c, fi = results["rust"], results["c_host"], results["fmi_real"]
    lines = [f"Real blade (issue 11): {REAL_BLADE} (BModes certification blade 1, coupled "
             "flap-lag-torsion), 40 elements, exact sampling, 10 modes, against the paper's "
             "default blade; best of repeats",
             f"  {'path':<58} {'paper':>11} {'real':>11} {'ratio':>7}  target"]

    def line(name, paper, real, target, limit):
        if paper is None or real is None:
            lines.append(f"  {name:<58} {'n/a':>11} {'n/a':>11}")
            return
        ratio = real / paper
        ok = ratio <= limit
        lines.append(f"  {name:<58} {fmt_ns(paper):>11} {fmt_ns(real):>11} {ratio:>6.2f}x  "
                     f"{target} {verdict(ok)}")

    def rmin(rec):
        return rec["min_ns"] if rec else None

    line("Rust Model::new (in-process)", rmin(rust_find(rs, "init", elements=40, modes=10)),
         rmin(rust_find(rs, "init_real")), "<= 3x", 3.0)
    if c["available"] and "real_modes_10" in c:
        line("C API rb_instance_new", c["modes_10"]["init_ms_min"] * 1e6,
             c["real_modes_10"]["init_ms_min"] * 1e6, "<= 3x", 3.0)
    if fi.get("available"):
        line("FMI fmi2Instantiate .. fmi2ExitInitializationMode",
             fi["default"]["init_min_s"] * 1e9, fi["real"]["init_min_s"] * 1e9, "<= 3x", 3.0)
    # "Per kept mode unchanged": the same 10 modes kept, so equal cost per step is ratio 1
    # (the verdict allows 10 % of noise on a shared machine).
    line("Rust step(1 ms) + outputs()", rmin(rust_find(rs, "step", elements=40, modes=10)),
         rmin(rust_find(rs, "step_real")), "~1 (<= 1.1x)", 1.1)
    if c["available"] and "real_modes_10" in c:
        line("C API rb_instance_step + rb_instance_outputs", c["modes_10"]["ns_per_step_min"],
             c["real_modes_10"]["ns_per_step_min"], "~1 (<= 1.1x)", 1.1)
    if fi.get("available"):
        line("FMI fmi2DoStep(1 ms) + fmi2GetReal(7 outputs)", fi["default"]["ns_per_step_min"],
             fi["real"]["ns_per_step_min"], "~1 (<= 1.1x)", 1.1)
    else:
        lines.append(f"  FMI: unavailable ({fi.get('why')})")
    return lines


def forward_flight_report(results):
    """Issue 12's forward-flight step through FMI (mu = 0.2 with cyclic, the paper's blade,
    aero.model = blade_element: strip loads at every quadrature station, Lawson RK4 with step
    doubling) against the hover step (exact stepping) in the same run; no target yet (issue
    14 grows with it), the ratio is what it costs."""
    fi = results["fmi_real"]
    if not fi.get("available") or "flight" not in fi:
        return ["Forward flight (issue 12): unavailable"]
    hover, flight = fi["default"]["ns_per_step_min"], fi["flight"]["ns_per_step_min"]
    return ["Forward flight (issue 12), FMI fmi2DoStep(1 ms) + fmi2GetReal(7 outputs), best of repeats",
            f"  hover (exact) {fmt_ns(hover)}, forward flight mu = 0.2 {fmt_ns(flight)}: "
            f"{flight / hover:.0f}x; real-time factor {1e6 / flight:.0f} (1 ms steps)",
            *flight_floor_lines(results, "one", "flight_hub", "one blade, Glauert's inflow")]


def flight_floor_lines(results, key, fmi_name, what):
    """The forward-flight floor beside the FMI step of the same case: ns per step, FMI /
    floor, the real-time factors, the sub-steps (the floor's by its accuracy scan, the
    model's accepted counts)."""
    ff, fi = results.get("floor_flight", {}), results["fmi_real"]
    if not ff.get("available"):
        return [f"  floor (bench/floor_flight.c): unavailable ({ff.get('why')})"]
    rec = ff[key]
    fl = rec["time"]["ns_per_step_min"]
    fmi = fi[fmi_name]["ns_per_step_min"]
    errs = rec["scan"]["relative_error"]
    scan = ", ".join(f"N={n} {max(e):.1e}" for n, e in errs.items())
    lines = [f"  floor, {what} (bench/floor_flight.c, -O3 baseline, N = {rec['substeps']} "
             f"sub-steps): {fmt_ns(fl)}; FMI {fmt_ns(fmi)} (hub outputs) / floor "
             f"{fmi / fl:.2f}x; real-time factor FMI {1e6 / fmi:.1f}, floor {1e6 / fl:.1f}",
             f"    the floor's N: the smallest with max|error|/peak <= {ff['accuracy']:g} "
             f"(root shear, hub moments) against N = {rec['scan']['reference_substeps']}: "
             + scan]
    if "time_avx2" in rec:
        lines.append(f"    floor built -mavx2 -mfma (information): "
                     f"{fmt_ns(rec['time_avx2']['ns_per_step_min'])}")
    model = ff.get("model", {}).get("one blade" if key == "one" else "four blades")
    if model:
        counts = ", ".join(f"{n} on {c}" for n, c in model["substeps"].items())
        lines.append(f"    the model's accepted sub-steps per 1 ms step (of step doubling: "
                     f"each 3 RK4 steps, after a rejected pass of 1): {counts} steps")
    return lines


def rotor_report(results):
    """Issue 13's acceptance: a four-blade rotor with Pitt-Peters inflow through fmi2DoStep
    + fmi2GetReal of the hub outputs, against one blade in the same flight condition and
    run, at most 4.5x (the modal analysis is done once; the four blades' strip loads are the
    cost)."""
    fi = results["fmi_real"]
    if not fi.get("available") or "rotor4" not in fi:
        return ["Rotor (issue 13): unavailable"]
    one, four = fi["flight_hub"]["ns_per_step_min"], fi["rotor4"]["ns_per_step_min"]
    i1, i4 = fi["flight_hub"]["init_min_s"], fi["rotor4"]["init_min_s"]
    ratio = four / one
    return ["Rotor (issue 13), FMI fmi2DoStep(1 ms) + fmi2GetReal(hub outputs), mu = 0.2, best of repeats",
            f"  one blade {fmt_ns(one)}, four blades + Pitt-Peters {fmt_ns(four)}: {ratio:.2f}x "
            f"(target <= 4.5x: {'met' if ratio <= 4.5 else 'NOT met'}); "
            f"init {i1 * 1e3:.2f} ms vs {i4 * 1e3:.2f} ms ({i4 / i1:.2f}x)",
            *flight_floor_lines(results, "four", "rotor4", "four blades + Pitt-Peters")]


def jsonable(o):
    if isinstance(o, dict):
        return {k: jsonable(v) for k, v in o.items() if k != "hover"}
    if isinstance(o, (list, tuple)):
        return [jsonable(v) for v in o]
    if isinstance(o, np.ndarray):
        return o.tolist()
    if isinstance(o, np.generic):
        return o.item()
    return o


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=str(ROOT / "bench" / "results.json"))
    ap.add_argument("--quick", action="store_true", help="fewer samples (a smoke run)")
    args = ap.parse_args()
    out = pathlib.Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    for p in (FMU, TRIVIAL, RUST_BENCH, REAL_BLADE_PATH):
        if not p.exists():
            sys.exit(f"{p} is missing: run `make bench`")
    results = {"machine": machine()}
    results["rust"] = rust(out.parent, args.quick)
    results["c_host"] = c_host(args.quick)
    results["fmi_real"] = fmi_real(args.quick)
    results["fmi_path"] = fmi_path(args.quick)
    results["floor"] = floor(args.quick)
    results["floor_flight"] = floor_flight(args.quick)
    repeats = 3 if args.quick else 5
    log("[fmpy] simulate_fmu, RotorBlade and trivial, interleaved")
    results["fmpy"] = fmpy_bench(repeats)
    import fmpy

    fmu_hover = fmpy.simulate_fmu(str(FMU), output_interval=1e-3, fmi_type="CoSimulation")
    fmu_ref = {n: np.asarray(fmu_hover[n]) for n in fmu_hover.dtype.names}
    if results["c_host"]["available"]:
        hover = results["c_host"]["hover"]
        results["c_host"]["hover_vs_fmu_max_abs_diff"] = {
            n: float(np.max(np.abs(hover[n] - fmu_ref[n]))) for n in fmu_ref if n in hover
        }
        reference, ref_name = hover, "C host"
    else:
        reference, ref_name = fmu_ref, "FMU"
    results["scipy"] = scipy_bench(reference, ref_name, repeats=2 if args.quick else 3,
                                   budget_s=10.0 if args.quick else 30.0)
    results["machine"]["load_average_at_end"] = os.getloadavg()
    table = report(results)
    results["table"] = table.splitlines()
    out.write_text(json.dumps(jsonable(results), indent=2) + "\n")
    print(table)
    print(f"\n(written to {out.relative_to(ROOT) if out.is_relative_to(ROOT) else out})")


if __name__ == "__main__":
    main()
