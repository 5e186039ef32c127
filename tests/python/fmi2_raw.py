"""The FMU's binary through ctypes alone: every fmi2 function with its exact C signature, a
capturing logger, and helpers to drive one instance into each state of the FMI 2.0 state
machines. Used by test_hostile.py; nothing here papers over the FMU's behaviour (NULLs,
foreign pointers and wrong types are passed through as given)."""
import ctypes
import functools
import math
import multiprocessing
import resource
import os
import traceback
from ctypes import (CFUNCTYPE, POINTER, Structure, byref, c_char, c_char_p, c_double, c_int,
                    c_size_t, c_uint, c_void_p)

OK, WARNING, DISCARD, ERROR, FATAL = 0, 1, 2, 3, 4
ME, CS = 0, 1

LOGGER = CFUNCTYPE(None, c_void_p, c_char_p, c_int, c_char_p, c_char_p)
ALLOC = CFUNCTYPE(c_void_p, c_size_t, c_size_t)
FREE = CFUNCTYPE(None, c_void_p)
STEP_FINISHED = CFUNCTYPE(None, c_void_p, c_int)


class Callbacks(Structure):
    _fields_ = [("logger", LOGGER), ("allocateMemory", ALLOC), ("freeMemory", FREE),
                ("stepFinished", STEP_FINISHED), ("componentEnvironment", c_void_p)]


class EventInfo(Structure):
    _fields_ = [("newDiscreteStatesNeeded", c_int), ("terminateSimulation", c_int),
                ("nominalsOfContinuousStatesChanged", c_int),
                ("valuesOfContinuousStatesChanged", c_int),
                ("nextEventTimeDefined", c_int), ("nextEventTime", c_double)]


C = c_void_p  # fmi2Component
VR = POINTER(c_uint)
SIGNATURES = {
    "fmi2GetTypesPlatform": (c_char_p, []),
    "fmi2GetVersion": (c_char_p, []),
    "fmi2SetDebugLogging": (c_int, [C, c_int, c_size_t, POINTER(c_char_p)]),
    "fmi2Instantiate": (c_void_p, [c_char_p, c_int, c_char_p, c_char_p, POINTER(Callbacks),
                                   c_int, c_int]),
    "fmi2FreeInstance": (None, [C]),
    "fmi2SetupExperiment": (c_int, [C, c_int, c_double, c_double, c_int, c_double]),
    "fmi2EnterInitializationMode": (c_int, [C]),
    "fmi2ExitInitializationMode": (c_int, [C]),
    "fmi2Terminate": (c_int, [C]),
    "fmi2Reset": (c_int, [C]),
    "fmi2GetReal": (c_int, [C, VR, c_size_t, POINTER(c_double)]),
    "fmi2GetInteger": (c_int, [C, VR, c_size_t, POINTER(c_int)]),
    "fmi2GetBoolean": (c_int, [C, VR, c_size_t, POINTER(c_int)]),
    "fmi2GetString": (c_int, [C, VR, c_size_t, POINTER(c_char_p)]),
    "fmi2SetReal": (c_int, [C, VR, c_size_t, POINTER(c_double)]),
    "fmi2SetInteger": (c_int, [C, VR, c_size_t, POINTER(c_int)]),
    "fmi2SetBoolean": (c_int, [C, VR, c_size_t, POINTER(c_int)]),
    "fmi2SetString": (c_int, [C, VR, c_size_t, POINTER(c_char_p)]),
    "fmi2GetFMUstate": (c_int, [C, POINTER(c_void_p)]),
    "fmi2SetFMUstate": (c_int, [C, c_void_p]),
    "fmi2FreeFMUstate": (c_int, [C, POINTER(c_void_p)]),
    "fmi2SerializedFMUstateSize": (c_int, [C, c_void_p, POINTER(c_size_t)]),
    "fmi2SerializeFMUstate": (c_int, [C, c_void_p, POINTER(c_char), c_size_t]),
    "fmi2DeSerializeFMUstate": (c_int, [C, POINTER(c_char), c_size_t, POINTER(c_void_p)]),
    "fmi2GetDirectionalDerivative": (c_int, [C, VR, c_size_t, VR, c_size_t, POINTER(c_double),
                                             POINTER(c_double)]),
    # Model Exchange
    "fmi2EnterEventMode": (c_int, [C]),
    "fmi2NewDiscreteStates": (c_int, [C, POINTER(EventInfo)]),
    "fmi2EnterContinuousTimeMode": (c_int, [C]),
    "fmi2CompletedIntegratorStep": (c_int, [C, c_int, POINTER(c_int), POINTER(c_int)]),
    "fmi2SetTime": (c_int, [C, c_double]),
    "fmi2SetContinuousStates": (c_int, [C, POINTER(c_double), c_size_t]),
    "fmi2GetDerivatives": (c_int, [C, POINTER(c_double), c_size_t]),
    "fmi2GetEventIndicators": (c_int, [C, POINTER(c_double), c_size_t]),
    "fmi2GetContinuousStates": (c_int, [C, POINTER(c_double), c_size_t]),
    "fmi2GetNominalsOfContinuousStates": (c_int, [C, POINTER(c_double), c_size_t]),
    # Co-Simulation
    "fmi2SetRealInputDerivatives": (c_int, [C, VR, c_size_t, POINTER(c_int), POINTER(c_double)]),
    "fmi2GetRealOutputDerivatives": (c_int, [C, VR, c_size_t, POINTER(c_int),
                                             POINTER(c_double)]),
    "fmi2DoStep": (c_int, [C, c_double, c_double, c_int]),
    "fmi2CancelStep": (c_int, [C]),
    "fmi2GetStatus": (c_int, [C, c_int, POINTER(c_int)]),
    "fmi2GetRealStatus": (c_int, [C, c_int, POINTER(c_double)]),
    "fmi2GetIntegerStatus": (c_int, [C, c_int, POINTER(c_int)]),
    "fmi2GetBooleanStatus": (c_int, [C, c_int, POINTER(c_int)]),
    "fmi2GetStringStatus": (c_int, [C, c_int, POINTER(c_char_p)]),
}


class Library:
    """binaries/linux64/RotorBlade.so with every fmi2 signature declared."""

    def __init__(self, unzipdir):
        from fmpy.model_description import read_model_description

        self.dir = str(unzipdir)
        self.md = read_model_description(self.dir)
        self.guid = self.md.guid
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.dll = ctypes.CDLL(os.path.join(self.dir, "binaries", "linux64", "RotorBlade.so"))
        for name, (restype, argtypes) in SIGNATURES.items():
            f = getattr(self.dll, name)
            f.restype = restype
            f.argtypes = argtypes
        # Continuous states (Model Exchange): one per state derivative.
        self.n_states = len([v for v in self.md.modelVariables if v.derivative is not None])

    def __getattr__(self, name):
        return getattr(self.dll, name)

    def resource_uri(self):
        return "file://" + os.path.join(self.dir, "resources")


def printf_unescape(raw):
    """The text a printf-style logger prints for `raw`; raises if `raw` holds a conversion
    (an unescaped '%'), which would read arguments the FMU never passed."""
    out, i = [], 0
    while i < len(raw):
        if raw[i] == "%":
            if raw[i + 1:i + 2] != "%":
                raise AssertionError(f"unescaped % in logger format: {raw!r}")
            out.append("%")
            i += 2
        else:
            out.append(raw[i])
            i += 1
    return "".join(out)


class Log:
    """A capturing fmi2CallbackLogger: records (instance name, status, category, text)."""

    def __init__(self):
        self.messages = []

        def logger(env, name, status, category, message):
            raw = message.decode("utf-8", "replace") if message else ""
            self.messages.append((name.decode() if name else None, status,
                                  category.decode() if category else None,
                                  printf_unescape(raw), raw))

        self._fn = LOGGER(logger)
        self.callbacks = Callbacks()
        self.callbacks.logger = self._fn
        self.callbacks.componentEnvironment = None

    def mark(self):
        return len(self.messages)

    def since(self, mark):
        return self.messages[mark:]

    def errors_since(self, mark):
        return [m for m in self.messages[mark:] if m[1] >= ERROR]


class Instance:
    """One fmi2Component and the calls that test_hostile needs, each returning the status."""

    def __init__(self, lib, kind=CS, name="hostile", log=None, logging_on=False, guid=None,
                 elements=10):
        self.lib, self.kind, self.name = lib, kind, name
        self.log = log or Log()
        self.c = lib.fmi2Instantiate(name.encode(), kind, (guid or lib.guid).encode(),
                                     lib.resource_uri().encode(), byref(self.log.callbacks),
                                     0, int(logging_on))
        assert self.c, f"fmi2Instantiate returned NULL: {self.log.messages}"
        self.elements = elements
        self.configure()

    def configure(self):
        """A small mesh keeps the many initializations of this suite fast; the state machine
        does not depend on it."""
        if self.elements:
            assert self.set_integer("solver.elements", self.elements) == OK

    def free(self):
        if self.c:
            self.lib.fmi2FreeInstance(self.c)
            self.c = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.free()

    # -- typed access by name -----------------------------------------------------------
    def vrs(self, names):
        return (c_uint * len(names))(*[self.lib.vr[n] for n in names])

    def set_real(self, name, value):
        return self.lib.fmi2SetReal(self.c, self.vrs([name]), 1, (c_double * 1)(value))

    def get_real(self, name):
        out = (c_double * 1)()
        s = self.lib.fmi2GetReal(self.c, self.vrs([name]), 1, out)
        return s, out[0]

    def set_integer(self, name, value):
        return self.lib.fmi2SetInteger(self.c, self.vrs([name]), 1, (c_int * 1)(value))

    def get_integer(self, name):
        out = (c_int * 1)()
        s = self.lib.fmi2GetInteger(self.c, self.vrs([name]), 1, out)
        return s, out[0]

    def set_boolean(self, name, value):
        return self.lib.fmi2SetBoolean(self.c, self.vrs([name]), 1, (c_int * 1)(value))

    def set_string(self, name, value):
        raw = value if isinstance(value, bytes) or value is None else value.encode()
        return self.lib.fmi2SetString(self.c, self.vrs([name]), 1, (c_char_p * 1)(raw))

    def get_string(self, name):
        out = (c_char_p * 1)()
        s = self.lib.fmi2GetString(self.c, self.vrs([name]), 1, out)
        return s, (out[0].decode() if out[0] else None)

    # -- the state machine ----------------------------------------------------------------
    def setup(self, start=0.0):
        return self.lib.fmi2SetupExperiment(self.c, 0, 0.0, start, 0, 0.0)

    def enter_init(self):
        return self.lib.fmi2EnterInitializationMode(self.c)

    def exit_init(self):
        return self.lib.fmi2ExitInitializationMode(self.c)

    def initialize(self):
        assert self.setup() == OK
        assert self.enter_init() == OK
        assert self.exit_init() == OK, self.log.messages[-3:]

    def do_step(self, t, h):
        return self.lib.fmi2DoStep(self.c, t, h, 1)

    def terminate(self):
        return self.lib.fmi2Terminate(self.c)

    def reset(self):
        return self.lib.fmi2Reset(self.c)

    def states(self):
        x = (c_double * self.lib.n_states)()
        s = self.lib.fmi2GetContinuousStates(self.c, x, self.lib.n_states)
        return s, list(x)

    def derivatives(self):
        dx = (c_double * self.lib.n_states)()
        s = self.lib.fmi2GetDerivatives(self.c, dx, self.lib.n_states)
        return s, list(dx)

    def go_to(self, state):
        """Drive a fresh instance into `state` (names as in the standard)."""
        if state == "Instantiated":
            return
        if state == "Error":
            # A physically impossible parameter: exit initialization fails and the instance
            # enters its error state (the only way into it).
            assert self.set_real("blade.length", -1.0) == OK
            assert self.setup() == OK and self.enter_init() == OK
            assert self.exit_init() == ERROR
            return
        assert self.setup() == OK and self.enter_init() == OK
        if state == "InitializationMode":
            return
        assert self.exit_init() == OK, self.log.messages[-3:]
        if state in ("StepComplete", "EventMode"):
            return
        if state == "ContinuousTimeMode":
            assert self.lib.fmi2EnterContinuousTimeMode(self.c) == OK
            return
        if state == "Terminated":
            assert self.terminate() == OK
            return
        raise ValueError(state)

    def usable(self):
        """After whatever happened: reset and a short, correct run must work."""
        assert self.reset() == OK, self.log.messages[-3:]
        self.configure()
        self.initialize()
        if self.kind == CS:
            for k in range(3):
                assert self.do_step(k * 1e-3, 1e-3) == OK, self.log.messages[-3:]
        else:
            assert self.lib.fmi2EnterContinuousTimeMode(self.c) == OK
            s, dx = self.derivatives()
            assert s == OK and all(math.isfinite(v) for v in dx)
        s, w = self.get_real("tip.w")
        assert s == OK and math.isfinite(w), (s, w)


def guarded(seconds=120, address_space=None):
    """Run the test in a forked child, so that a crash (segfault, abort) inside the FMU fails
    this test with the signal instead of killing the whole pytest run; a child that gives
    no answer within `seconds` is killed and fails the test as hung, and `address_space`
    (bytes, None for no limit) caps its memory, so that unbounded reading fails too."""

    def wrap(test):
        @functools.wraps(test)
        def wrapper(*args, **kwargs):
            ctx = multiprocessing.get_context("fork")
            parent, child = ctx.Pipe(duplex=False)

            def target():
                try:
                    if address_space is not None:
                        resource.setrlimit(resource.RLIMIT_AS, (address_space, address_space))
                    test(*args, **kwargs)
                    child.send(None)
                except BaseException:  # noqa: BLE001 - everything goes back to the parent
                    child.send(traceback.format_exc())
                finally:
                    child.close()
                    os._exit(0)

            p = ctx.Process(target=target)
            p.start()
            child.close()
            result = "no result: the child died"
            got = False
            try:
                got = parent.poll(seconds)
                if got:
                    result = parent.recv()
            except EOFError:
                got = False
            p.join(10 if got else 0.1)
            if p.exitcode is None:
                p.kill()
                p.join()
                raise AssertionError(f"{test.__name__}: no answer within {seconds} s (hung)")
            if p.exitcode != 0 or not got:
                raise AssertionError(f"{test.__name__}: the process crashed (exit code "
                                     f"{p.exitcode}, negative = signal)")
            if result is not None:
                raise AssertionError(result)

        return wrapper

    return wrap


def isolated(test):
    """[`guarded`] with its defaults: a crash or a hang fails the test, not the run."""
    return guarded()(test)
