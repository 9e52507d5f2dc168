"""A small co-simulation master for one FMU with time-varying inputs, given with their slopes.

    from quatbeam_fmu.master import simulate
    r = simulate("right-angle.fmu", stop_time=30, step=0.1,
                 inputs={"elbow.force.z": ([0, 1, 2, 30], [0, 50, 0, 0])},   # piecewise linear
                 outputs=["elbow.position.z", "tip.position.z"])
    r["time"], r["elbow.position.z"]                                        # numpy arrays

Over each communication step [t, t + H] every input gets its value u(t) (fmi2SetReal) and the
secant slope (u(t + H) - u(t)) / H (fmi2SetRealInputDerivatives, order 1), so the FMU sees the
input interpolated linearly between the communication points: exact for piecewise-linear
inputs whose corners are communication points. fmpy's `simulate_fmu` holds each input over
the step instead (its `set_input_derivatives=True` raises unless the FMU has exactly 9
continuous inputs: fmpy 0.3.32, fmpy/simulation.py line 291, a derivative buffer of 9 values),
which costs one order of accuracy (docs/cosimulation.md, "Inputs with slopes").

Any FMI 2.0 co-simulation FMU whose model description says `canInterpolateInputs="true"` works;
with `slopes=False` (or an FMU that cannot interpolate) inputs are held as fmpy holds them.
Start values and input names are checked against the model description: a misspelt name is an
error here (fmpy's `simulate_fmu` ignores it unless `validate=True`, its CLI unless `--validate`).
"""

from __future__ import annotations

from typing import Callable

import numpy as np

from .harness import STATUS, FMICallException, Slave


class SimulationError(RuntimeError):
    """An FMI call failed: which, when, its status and the FMU's log messages."""


def as_signal(name, spec) -> Callable[[float], float]:
    """An input as a function of time: a callable, a (times, values) pair (linear between the
    points, held outside), or a constant."""
    if callable(spec):
        return lambda t: float(spec(t))
    if isinstance(spec, (int, float)):
        return lambda t: float(spec)
    times, values = (np.asarray(x, dtype=float) for x in spec)
    if times.ndim != 1 or times.shape != values.shape or np.any(np.diff(times) < 0):
        raise ValueError(f"input {name!r}: give (times, values) of the same length, times ascending")
    return lambda t: float(np.interp(t, times, values))


def signals_of(table) -> dict:
    """fmpy's input format (a structured array with a 'time' field and one field per input)
    as `inputs` for `simulate`."""
    return {n: (table["time"], table[n]) for n in table.dtype.names if n != "time"}


def simulate(fmu, stop_time: float, step: float, inputs: dict | None = None, start_values: dict | None = None,
             outputs: list[str] | None = None, start_time: float = 0.0, slopes: bool = True,
             logging_on: bool = False) -> np.ndarray:
    """Runs `fmu` from `start_time` to `stop_time` in communication steps `step` (a fixed grid
    t_k = start_time + k step), the `inputs` {name: function of t | (times, values) | constant}
    set with their slopes at every step. Returns a structured array with 'time' and the
    `outputs` (default: every Real output) at every communication point, t_0 included."""
    inputs = {n: as_signal(n, s) for n, s in (inputs or {}).items()}
    n = int(round((stop_time - start_time) / step))
    if n < 1 or not np.isclose(start_time + n * step, stop_time, rtol=1e-9, atol=1e-12):
        raise ValueError(f"stop_time - start_time = {stop_time - start_time} is not a whole number of steps {step}")
    slave = Slave(fmu, "master", logging_on=logging_on)
    try:
        md = slave.md
        interpolate = slopes and bool(md.coSimulation.canInterpolateInputs)
        unknown = [k for k in [*(start_values or {}), *inputs] if k not in slave.vars]
        if unknown:
            raise KeyError(f"{md.modelName}: no variables named {', '.join(map(repr, unknown))}")
        not_inputs = [k for k in inputs if slave.vars[k].causality != "input" or slave.vars[k].type != "Real"]
        if not_inputs:
            raise ValueError(f"not Real inputs: {', '.join(not_inputs)}")
        outputs = list(outputs) if outputs is not None else slave.outputs("Real")
        refs = slave.refs(outputs)
        result = np.zeros(n + 1, dtype=[("time", float), *((o, float) for o in outputs)])

        def record(k, t):
            result["time"][k] = t
            if refs:
                row = slave.fmu.getReal(refs)
                for o, v in zip(outputs, row):
                    result[o][k] = v

        def set_inputs(t, h):
            values = {name: u(t) for name, u in inputs.items()}
            if interpolate:
                slave.set_inputs({name: (values[name], (inputs[name](t + h) - values[name]) / h) for name in values})
            elif values:
                slave.set(values)

        call, t = "fmi2SetupExperiment", start_time
        try:
            slave.fmu.setupExperiment(startTime=start_time, stopTime=stop_time)
            call = "fmi2SetReal (start values)"
            if start_values:
                slave.set(start_values)
            call = "fmi2EnterInitializationMode"
            slave.fmu.enterInitializationMode()
            if inputs:
                slave.set({name: u(start_time) for name, u in inputs.items()})
            call = "fmi2ExitInitializationMode"
            slave.fmu.exitInitializationMode()
            record(0, start_time)
            for k in range(n):
                t = start_time + k * step
                call = "fmi2SetReal / fmi2SetRealInputDerivatives"
                set_inputs(t, step)
                call = "fmi2DoStep"
                slave.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=step)
                record(k + 1, start_time + (k + 1) * step)
        except FMICallException as e:
            status = STATUS[e.status] if 0 <= e.status < len(STATUS) else str(e.status)
            log = "; ".join(m for _, _, m in slave.log[-3:]) or "(nothing logged)"
            raise SimulationError(f"{call} returned {status} at t = {t:g}: {log}") from None
        return result
    finally:
        slave.free()
