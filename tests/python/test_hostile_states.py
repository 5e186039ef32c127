"""Crafted and stale serialized FMU states, through ctypes on the extracted binary alone.

A crafted state is a good one decoded, one field changed and encoded again with a fresh
FNV-1a-64 checksum, by the codec below: written here from the format the module
documentation of src/fmi/state.rs states (it shares no code with the FMU), and checked by
decoding and re-encoding a real state to the same bytes. Every refused state must be
fmi2Error from fmi2DeSerializeFMUstate with a logged message naming the field and its value
in short form; the instance that refused it stays usable (a good restore, or a fresh
initialization, works afterwards). Every case runs in a forked child (fmi2_raw.isolated).
"""
import ctypes
import math
import re
import shutil
import struct
from ctypes import byref, c_char, c_void_p
from pathlib import Path

import fmpy
import pytest

from fmi2_raw import CS, OK, Instance, Library, isolated
from test_hostile import _restored, _serialized, expect_error

DATA = Path(__file__).resolve().parents[1] / "data"


@pytest.fixture(scope="module")
def lib(fmu_path, tmp_path_factory):
    return Library(fmpy.extract(fmu_path, unzipdir=str(tmp_path_factory.mktemp("states"))))


# ---- the serialized format, from the documentation ------------------------------------------

def fnv1a(data):
    """64-bit FNV-1a (offset basis cbf29ce484222325, prime 100000001b3)."""
    h = 0xCBF29CE484222325
    for b in data:
        h = ((h ^ b) * 0x100000001B3) & 0xFFFFFFFFFFFFFFFF
    return h


class _Reader:
    def __init__(self, data):
        self.data, self.at = data, 0

    def take(self, n):
        assert self.at + n <= len(self.data), "truncated"
        s = self.data[self.at:self.at + n]
        self.at += n
        return s

    def unpack(self, fmt):
        return struct.unpack("<" + fmt, self.take(struct.calcsize("<" + fmt)))

    def u8(self):
        return self.unpack("B")[0]

    def u32(self):
        return self.unpack("I")[0]

    def f64(self):
        return self.unpack("d")[0]

    def text(self):
        return self.take(self.u32())


def _parameters(lib):
    """(name, type) of every parameter, in the variable table's (the XML's) order."""
    return [(v.name, v.type) for v in lib.md.modelVariables if v.causality == "parameter"]


def _n_inputs(lib):
    return len([v for v in lib.md.modelVariables if v.causality == "input"])


def decode(lib, blob):
    """The fields of a serialized state (versions 7 to 10 of the format; 10 carries each
    blade's and the inflow's sub-step size after their error estimates)."""
    blob = bytes(blob)
    assert blob[:4] == b"RBFS"
    version, n = struct.unpack_from("<IQ", blob, 4)
    payload = blob[16:-8]
    assert len(payload) == n and struct.unpack("<Q", blob[-8:])[0] == fnv1a(payload)
    r = _Reader(payload)
    ni = _n_inputs(lib)
    d = {"version": version, "state": r.u8(), "dirty": r.u8(), "start": r.f64(),
         "inputs": list(r.unpack(f"{ni}d")), "rates": list(r.unpack(f"{ni}d")), "params": {}}
    for name, typ in _parameters(lib):
        d["params"][name] = {"Real": r.f64, "Integer": lambda: r.unpack("i")[0],
                             "Enumeration": lambda: r.unpack("i")[0], "Boolean": r.u8,
                             "String": r.text}[typ]()
    d["blade_applied"] = r.u8()
    d["model"] = None
    if r.u8():
        m = {"time": r.f64(), "trim_inputs": list(r.unpack(f"{ni}d")), "blades": []}
        for _ in range(r.u32()):
            b = {"pairs": [list(r.unpack("2d")) for _ in range(r.u32())],
                 "carrier": list(r.unpack("3d")), "age": r.u32()}
            if version >= 8:
                b["error"] = r.f64()
            if version >= 10:
                b["step_size"] = r.f64()
            m["blades"].append(b)
        m["inflow"] = None
        if r.u8():
            m["inflow"] = list(r.unpack("3d"))
            if version >= 8:
                m["inflow_error"] = r.f64()
            if version >= 10:
                m["inflow_step_size"] = r.f64()
        if version < 8:
            m["error"] = r.f64()
        m["flight"] = r.u8()
        m["controls"] = list(r.unpack("3d"))
        if version >= 8:
            m["files"] = [[r.text(), r.text(), r.unpack("Q")[0]] for _ in range(r.u32())]
        d["model"] = m
    assert r.at == len(payload), "trailing bytes"
    return d


def encode(lib, d):
    """The serialized bytes of `d` (as `decode` returns), with its checksum."""
    version = d["version"]
    p = bytearray()
    put = lambda fmt, *v: p.extend(struct.pack("<" + fmt, *v))  # noqa: E731
    text = lambda s: (put("I", len(s)), p.extend(s))  # noqa: E731
    put("BBd", d["state"], d["dirty"], d["start"])
    put(f"{len(d['inputs'])}d", *d["inputs"])
    put(f"{len(d['rates'])}d", *d["rates"])
    for name, typ in _parameters(lib):
        v = d["params"][name]
        if typ == "Real":
            put("d", v)
        elif typ in ("Integer", "Enumeration"):
            put("i", v)
        elif typ == "Boolean":
            put("B", v)
        else:
            text(v)
    put("B", d["blade_applied"])
    m = d["model"]
    if m is None:
        put("B", 0)
    else:
        put("B", 1)
        put("d", m["time"])
        put(f"{len(m['trim_inputs'])}d", *m["trim_inputs"])
        put("I", len(m["blades"]))
        for b in m["blades"]:
            put("I", len(b["pairs"]))
            for q, v in b["pairs"]:
                put("2d", q, v)
            put("3d", *b["carrier"])
            put("I", b["age"])
            if version >= 8:
                put("d", b["error"])
            if version >= 10:
                put("d", b["step_size"])
        if m["inflow"] is None:
            put("B", 0)
        else:
            put("B", 1)
            put("3d", *m["inflow"])
            if version >= 8:
                put("d", m["inflow_error"])
            if version >= 10:
                put("d", m["inflow_step_size"])
        if version < 8:
            put("d", m["error"])
        put("B", m["flight"])
        put("3d", *m["controls"])
        if version >= 8:
            put("I", len(m["files"]))
            for param, path, h in m["files"]:
                text(param)
                text(path)
                put("Q", h)
    return b"RBFS" + struct.pack("<IQ", version, len(p)) + bytes(p) + struct.pack(
        "<Q", fnv1a(p))


def _deserialize(inst, data):
    """fmi2DeSerializeFMUstate of `data`: (status, state handle)."""
    back = c_void_p()
    buf = (c_char * len(data)).from_buffer_copy(data)
    return inst.lib.fmi2DeSerializeFMUstate(inst.c, buf, len(data), byref(back)), back


def _free(inst, handle):
    if handle:
        assert inst.lib.fmi2FreeFMUstate(inst.c, byref(handle)) == OK


def _short(text):
    """No number of the message is written out in more than 17 digits (`{:e}` short form,
    not 1e300's 301 digits)."""
    longest = max((len(m) for m in re.findall(r"\d+", text)), default=0)
    assert longest <= 17, text


def _run(inst, t, n, h=1e-3, names=("solver.error_estimate",)):
    """`n` steps from `t`: each step's values of `names` (exact bits)."""
    out = []
    for k in range(n):
        assert inst.do_step(t + k * h, h) == OK, inst.log.messages[-3:]
        out.append([inst.get_real(name)[1].hex() for name in names])
    return out


def test_the_codec_reads_and_writes_a_real_state_unchanged(lib):
    """decode ∘ encode is the identity on states of the paper model, of forward flight with
    Pitt–Peters inflow and of an instance without a model; the inputs sit in the documented
    order (rotor.collective's value found where the test put it)."""
    for config in ({}, _pitt_peters()):
        with _initialized(lib, config) as inst:
            assert inst.set_real("rotor.collective", 0.0123) == OK
            assert inst.do_step(0.0, 1e-3) == OK
            blob = bytes(_serialized(inst))
            d = decode(lib, blob)
            assert encode(lib, d) == blob
            assert 0.0123 in d["inputs"]
    with Instance(lib) as fresh:
        blob = bytes(_serialized(fresh))
        assert encode(lib, decode(lib, blob)) == blob


# ---- configurations ---------------------------------------------------------------------------

def _pitt_peters():
    """Three elastic blades in forward flight with Pitt–Peters inflow (small mesh)."""
    return {"integers": [("aero.model", 3), ("rotor.inflow", 2), ("rotor.blades", 3),
                         ("solver.modes", 4)],
            "reals": [("hub.velocity[1]", 30.0), ("aero.V_inf", 0.0)]}


def _initialized(lib, config, name="hostile", strings=()):
    inst = Instance(lib, name=name)
    for n, v in config.get("integers", ()):
        assert inst.set_integer(n, v) == OK
    for n, v in config.get("reals", ()):
        assert inst.set_real(n, v) == OK
    for n, v in strings:
        assert inst.set_string(n, v) == OK
    inst.initialize()
    return inst


# ---- files changed since the state was saved --------------------------------------------------

def _bmi_blade(tmp):
    src = DATA / "blades" / "certtest01_nonunif_blade"
    for f in src.iterdir():
        shutil.copy(f, tmp / f.name)
    return tmp / "Test01_nonunif_blade.bmi"


def _airfoil(path, slope):
    with open(path, "w") as f:
        f.write("alpha_deg, cl, cd, cm\n")
        for a in range(-20, 21):
            f.write(f"{a}, {slope * math.radians(a)}, 0.01, 0.0\n")
    return path


@pytest.mark.parametrize("which", ["blade file", "section file", "airfoil table"])
@isolated
def test_a_state_is_refused_when_a_file_it_was_built_from_changed(lib, tmp_path, which):
    """The model of a state reads a blade file (a .bmi and the section file it names) or an
    airfoil table; rewritten after the state was saved, the restore is refused naming the
    parameter, the file and that it changed (not rebuilt on the new file: the .bmi's rot_rpm
    of 60 rewritten to 72 moves the first frequency of this blade from 1.78 to 1.95 Hz, which
    the saved modal state does not belong to). With the file put back the same bytes restore
    and step; and a fresh instance initializes on the new file."""
    if which == "airfoil table":
        changed = _airfoil(tmp_path / "polar.csv", 5.7)
        config = {"integers": [("aero.model", 3)], "reals": [("aero.V_inf", 0.0)]}
        strings = [("aero.airfoil_table", str(changed))]
        param = "aero.airfoil_table"
    else:
        bmi = _bmi_blade(tmp_path)
        changed = bmi if which == "blade file" else tmp_path / "blade_sec_props.dat"
        config, strings, param = {}, [("blade.properties", str(bmi))], "blade.properties"
    inst = _initialized(lib, config, strings=strings)
    t = 0.0
    for _ in _run(inst, t, 3):
        t += 1e-3
    blob = bytes(_serialized(inst))
    want = _run(inst, t, 2, names=("tip.w",))
    original = changed.read_bytes()
    if which == "blade file":
        new = original.replace(b"60.0      rot_rpm", b"72.0      rot_rpm")
    elif which == "section file":
        new = original + b"\n"  # the same numbers: any change of the bytes is refused
    else:
        new = _airfoil(changed, 6.0).read_bytes()
    assert new != original
    changed.write_bytes(new)
    with Instance(lib, name="other") as other:
        m = other.log.mark()
        s, back = _deserialize(other, blob)
        text = expect_error(other, m, s, "fmi2DeSerializeFMUstate", param, str(changed),
                            "changed since the state was saved")
        _short(text)
        assert not back
        # Put back, the same state restores and continues as the original did.
        changed.write_bytes(original)
        s, back = _deserialize(other, blob)
        assert s == OK and back
        assert other.lib.fmi2SetFMUstate(other.c, back) == OK
        _free(other, back)
        assert _run(other, t, 2, names=("tip.w",)) == want
        # On the new file a fresh initialization works (the instance is usable).
        changed.write_bytes(new)
        other.usable()
    inst.free()


# ---- impossible values under a valid checksum -------------------------------------------------

def _set(path, value):
    """A change of the decoded state: the field at `path` (keys and indices) set to `value`."""

    def change(d):
        at = d
        for k in path[:-1]:
            at = at[k]
        at[path[-1]] = value

    return change


PAPER_CASES = [
    # (label, change, fragments of the message)
    ("trim controls of 10 rad", _set(["model", "controls", 0], 10.0), ["trim.collective", "1e1"]),
    ("a cyclic control", _set(["model", "controls", 2], -0.5), ["trim.cyclic_sin", "-5e-1"]),
    ("azimuth (5, 7)", lambda d: d["model"]["blades"][0].update(carrier=[1e-3, 5.0, 7.0]),
     ["azimuth", "5e0", "7e0"]),
    ("azimuth (5, 7) with no time", lambda d: d["model"]["blades"][0].update(
        carrier=[math.nan, 5.0, 7.0]), ["azimuth", "5e0", "7e0"]),
    ("azimuth time", lambda d: d["model"]["blades"][0].update(carrier=[1e300, 0.0, 1.0]),
     ["azimuth", "1e300"]),
    ("modal coordinate", _set(["model", "blades", 0, "pairs", 0, 0], 1e300),
     ["modal coordinate", "1e300"]),
    ("modal velocity", _set(["model", "blades", 0, "pairs", 1, 1], -1e300),
     ["modal velocit", "-1e300"]),
    ("model time", _set(["model", "time"], 1e300), ["time", "1e300"]),
    ("start time", _set(["start"], 1e300), ["start time", "1e300"]),
    ("an input", _set(["inputs", 0], 1e300), [" = 1e300"]),
    ("an input rate", _set(["rates", 0], math.inf), ["der(", "inf"]),
    ("a trim input", _set(["model", "trim_inputs", 0], 1e300), [" = 1e300"]),
    ("a Real parameter", lambda d: d["params"].update({"blade.length": math.nan}),
     ["blade.length", "NaN"]),
]

FLIGHT_CASES = [
    ("inflow", _set(["model", "inflow", 0], 1e300), ["inflow", "1e300"]),
    ("inflow NaN", _set(["model", "inflow", 2], math.nan), ["inflow", "NaN"]),
    ("modal coordinate", _set(["model", "blades", 1, "pairs", 0, 0], 1e300),
     ["modal coordinate", "1e300"]),
    ("trim controls of 10 rad", _set(["model", "controls", 1], 10.0),
     ["trim.cyclic_cos", "1e1"]),
]


def _refused_cases(lib, config, cases):
    """Each crafted state refused by name; the good one restores and the instance steps."""
    with _initialized(lib, config) as inst:
        t = 0.0
        for _ in _run(inst, t, 3):
            t += 1e-3
        good = bytes(_serialized(inst))
        want = _run(inst, t, 2, names=("tip.w", "solver.error_estimate"))
        base = decode(lib, good)
        wrong = []
        for label, change, fragments in cases:
            d = decode(lib, good)
            change(d)
            crafted = encode(lib, d)
            assert crafted != good and decode(lib, crafted) != base, label
            m = inst.log.mark()
            s, back = _deserialize(inst, crafted)
            if s == OK:
                # The state was accepted: show what a host gets from it.
                st = inst.lib.fmi2SetFMUstate(inst.c, back)
                _free(inst, back)
                step = inst.do_step(t, 1e-3)
                wrong.append(f"{label}: accepted (set {st}, then fmi2DoStep {step})")
                inst.usable()
                continue
            try:
                text = expect_error(inst, m, s, "fmi2DeSerializeFMUstate", *fragments)
                _short(text)
            except AssertionError as e:
                wrong.append(f"{label}: {e}")
            assert not back, label
        assert not wrong, "\n".join(wrong)
        # The instance is as it was: the good state restores and continues bit for bit.
        s, back = _deserialize(inst, good)
        assert s == OK
        assert inst.lib.fmi2SetFMUstate(inst.c, back) == OK
        _free(inst, back)
        assert _run(inst, t, 2, names=("tip.w", "solver.error_estimate")) == want
        inst.usable()


@isolated
def test_impossible_values_of_the_paper_model_are_refused_by_name(lib):
    _refused_cases(lib, {}, PAPER_CASES)


@isolated
def test_impossible_values_of_forward_flight_are_refused_by_name(lib):
    _refused_cases(lib, _pitt_peters(), FLIGHT_CASES + [
        ("an error estimate above solver.tolerance",
         lambda d: d["model"]["blades"][0].update(error=1e-3)
         if d["version"] >= 8 else d["model"].update(error=1e-3),
         ["error estimate", "1e-3", "solver.tolerance"]),
        ("a negative carried sub-step size",
         lambda d: d["model"]["blades"][0].update(step_size=-1e-3),
         ["blade 1's sub-step size", "-1e-3"]),
    ])


@isolated
def test_trim_controls_beyond_the_trims_pitch_range_are_refused(lib):
    """A trimmed rotor's controls travel in the state; a state with a collective the trim
    could never have reached (1 rad, past the ±0.35 rad of linear lift) is refused naming
    the three controls, where the good one restores the same controls."""
    config = {"integers": [("rotor.blades", 4), ("trim.mode", 2), ("solver.modes", 3)],
              "reals": [("hub.velocity[1]", 30.0), ("trim.thrust_target", 15000.0)]}
    _refused_cases(lib, config, [
        ("collective 1 rad", _set(["model", "controls", 0], 1.0),
         ["trim.collective = 1e0", "trim.cyclic_cos", "trim.cyclic_sin", "0.35"]),
        ("cyclic 0.4 rad", _set(["model", "controls", 2], 0.4),
         ["trim.cyclic_sin = 4e-1", "0.35"]),
    ])


# ---- the error estimate continues bit for bit -----------------------------------------------

@isolated
def test_a_restored_pitt_peters_state_steps_the_same_error_estimate(lib):
    """Serialized mid-transient and restored into a second instance, a Pitt–Peters rotor
    steps on with the same solver.error_estimate as the original, bit for bit, whichever is
    larger (the estimate is the last step's, not a maximum since the save), and the same
    outputs."""
    names = ("solver.error_estimate", "tip.w", "inflow.state[1]")
    with _initialized(lib, _pitt_peters()) as inst:
        # A transient from rest: the first steps' estimates are the largest.
        t = 0.0
        early = _run(inst, t, 20, names=names)
        t += 20e-3
        blob = _serialized(inst)
        want = _run(inst, t, 20, names=names)
        saved = float.fromhex(early[-1][0])
        assert min(float.fromhex(w[0]) for w in want) < saved, (saved, want)
        other = _restored(lib, blob, CS, "restored")
        got = _run(other, t, 20, names=names)
        other.free()
        assert got == want


# ---- strings that C cannot carry -----------------------------------------------------------

@isolated
def test_a_state_with_a_nul_in_a_string_parameter_is_refused(lib):
    """A string parameter holding a NUL byte cannot reach a C host (fmi2GetString would cut
    or drop it): such a state is refused naming the parameter, and nothing else moved."""
    for state in ("StepComplete", "Instantiated"):
        with Instance(lib) as inst:
            if state == "StepComplete":
                inst.initialize()
            good = bytes(_serialized(inst))
            d = decode(lib, good)
            d["params"]["shell.layup"] = b"[0/90]\0s"
            m = inst.log.mark()
            s, back = _deserialize(inst, encode(lib, d))
            if s == OK:
                assert inst.lib.fmi2SetFMUstate(inst.c, back) == OK
                _free(inst, back)
                got = inst.get_string("shell.layup") if state == "StepComplete" else None
                raise AssertionError(f"{state}: accepted; fmi2GetString then gives {got}")
            expect_error(inst, m, s, "fmi2DeSerializeFMUstate", "shell.layup", "NUL")
            assert not back
            inst.usable()
            layup = decode(lib, good)["params"]["shell.layup"].decode()
            assert inst.get_string("shell.layup") == (OK, layup)
