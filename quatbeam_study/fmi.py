"""A thin layer over fmpy's low-level FMI 2.0 co-simulation API (FMU2Slave) shared by the study
runner and the co-simulation masters in examples/cosim/.

- `unpack(fmu)` extracts an FMU once per process (cached by content hash) and reads its
  model description;
- `Slave` is one instance with a capturing logger (every message the FMU logs through the
  fmi2CallbackLogger is kept in `.log`), name-based typed get/set, and the FMI call sequence
  (`start()` = setupExperiment, parameters, enter/exit initialisation) as one call.
"""

from __future__ import annotations

import ctypes
import hashlib
import itertools
import pathlib
import tempfile
import weakref
from dataclasses import dataclass

from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE
from fmpy.logging import addLoggerProxy

STATUS = ["OK", "Warning", "Discard", "Error", "Fatal", "Pending"]

__all__ = ["FMICallException", "STATUS", "Slave", "Unpacked", "unpack", "digest", "logging_callbacks", "forget"]


@dataclass(frozen=True)
class Unpacked:
    """An FMU extracted to a directory, with its model description."""
    path: str
    unzipdir: str
    md: object
    digest: str

    @property
    def variables(self):
        return {v.name: v for v in self.md.modelVariables}


_UNPACKED: dict[str, Unpacked] = {}


def digest(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()[:16]


def unpack(fmu, data: bytes | None = None) -> Unpacked:
    """Extracts `fmu` (a path, or its bytes in `data`) once per process and content."""
    if data is None:
        data = pathlib.Path(fmu).read_bytes()
    key = digest(data)
    if key not in _UNPACKED:
        base = pathlib.Path(tempfile.mkdtemp(prefix=f"fmu-{key}-"))
        path = base / (pathlib.Path(str(fmu)).name if fmu else "model.fmu")
        path.write_bytes(data)
        unzipdir = extract(str(path), unzipdir=str(base / "unzipped"))
        _UNPACKED[key] = Unpacked(str(path), unzipdir, read_model_description(str(path), validate=False), key)
    return _UNPACKED[key]


# fmpy's logger proxy (fmpy.logging.addLoggerProxy, which formats the variadic message in C)
# keeps one process-wide pointer to a Python logger: the last one registered, used for the
# messages of every instance. A logger per instance would send A's messages to the instance made
# last, and leave that pointer dangling (a crash at the next message) once it is collected. So
# every instance registers the same logger, alive for the whole process, which routes each
# message through componentEnvironment (a per-instance number) to its owner.
_OWNERS: dict[int, weakref.ref] = {}
_OWNER_IDS = itertools.count(1)


def _route(env, name, status, category, message):
    ref = _OWNERS.get(env or 0)
    owner = ref() if ref is not None else None
    if owner is not None:
        owner._record(status, category, message)


_LOGGER = fmi2CallbackLoggerTYPE(_route)


def logging_callbacks(owner) -> tuple[fmi2CallbackFunctions, int]:
    """fmi2CallbackFunctions whose log messages reach `owner._record(status, category,
    message)` (status an int, category and message bytes), and the routing id to pass to
    `forget` once the instance is freed. `owner` is held weakly."""
    ident = next(_OWNER_IDS)
    _OWNERS[ident] = weakref.ref(owner)
    callbacks = fmi2CallbackFunctions()
    callbacks.logger = _LOGGER
    callbacks.componentEnvironment = ident
    addLoggerProxy(ctypes.byref(callbacks))
    return callbacks, ident


def forget(ident: int) -> None:
    _OWNERS.pop(ident, None)


class Slave:
    """One co-simulation instance. Values are set and read by variable name; a failing FMI call
    raises fmpy's FMICallException (`.function`, `.status`); `.log` holds (status, category,
    message) of every log message, `log_text()` formats them."""

    def __init__(self, fmu, name: str = "instance", logging_on: bool = False):
        self.unpacked = fmu if isinstance(fmu, Unpacked) else unpack(fmu)
        md = self.unpacked.md
        self.md = md
        self.vars = self.unpacked.variables
        self.name = name
        self.log: list[tuple[str, str, str]] = []
        self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=self.unpacked.unzipdir,
                             modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        self._callbacks, self._id = logging_callbacks(self)
        self.fmu.instantiate(callbacks=self._callbacks, loggingOn=logging_on)
        self.time = 0.0

    # -- logging -------------------------------------------------------------------------------
    def _record(self, status, category, message):
        self.log.append((STATUS[status] if 0 <= status < len(STATUS) else str(status),
                         category.decode(errors="replace"), message.decode(errors="replace")))

    def log_text(self) -> str:
        return "\n".join(f"[{s}] {c}: {m}" for s, c, m in self.log)

    # -- values --------------------------------------------------------------------------------
    def set(self, values: dict | None = None, **kw):
        """Sets variables by name; the FMI type (Real, Integer, Boolean) comes from the XML."""
        values = {**(values or {}), **kw}
        by_type: dict[str, tuple[list, list]] = {}
        for name, value in values.items():
            v = self.vars.get(name)
            if v is None:
                raise KeyError(f"{self.name}: no variable named {name!r}")
            refs, vals = by_type.setdefault(v.type, ([], []))
            refs.append(v.valueReference)
            vals.append(value)
        for typ, (refs, vals) in by_type.items():
            if typ == "Real":
                self.fmu.setReal(refs, [float(x) for x in vals])
            elif typ in ("Integer", "Enumeration"):
                self.fmu.setInteger(refs, [int(round(float(x))) for x in vals])
            elif typ == "Boolean":
                self.fmu.setBoolean(refs, [_as_bool(x) for x in vals])
            else:
                self.fmu.setString(refs, [str(x) for x in vals])

    def get(self, names):
        """Values of `names` (a list) in that order, or of one name."""
        if isinstance(names, str):
            return self.get([names])[0]
        out = []
        for name in names:
            v = self.vars[name]
            if v.type == "Real":
                out.append(self.fmu.getReal([v.valueReference])[0])
            elif v.type in ("Integer", "Enumeration"):
                out.append(self.fmu.getInteger([v.valueReference])[0])
            elif v.type == "Boolean":
                out.append(bool(self.fmu.getBoolean([v.valueReference])[0]))
            else:
                out.append(self.fmu.getString([v.valueReference])[0])
        return out

    def get_real(self, refs):
        return self.fmu.getReal(refs)

    def refs(self, names):
        return [self.vars[n].valueReference for n in names]

    # -- call sequence -------------------------------------------------------------------------
    def start(self, parameters: dict | None = None, inputs: dict | None = None, t0: float = 0.0,
              stop: float | None = None):
        """setupExperiment, parameters (start values), enter initialisation, inputs at t0, exit."""
        self.fmu.setupExperiment(startTime=t0, stopTime=stop)
        if parameters:
            self.set(parameters)
        self.fmu.enterInitializationMode()
        if inputs:
            self.set(inputs)
        self.fmu.exitInitializationMode()
        self.time = t0
        return self

    def step(self, t: float, h: float):
        self.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        self.time = t + h

    def reset(self):
        self.fmu.reset()
        self.log.clear()

    def free(self):
        try:
            self.fmu.terminate()
        except Exception:
            pass
        try:
            self.fmu.freeInstance()
        except Exception:
            pass
        forget(self._id)


def _as_bool(x) -> bool:
    if isinstance(x, str):
        return x.strip().lower() in ("1", "true", "yes", "on")
    return bool(x)
