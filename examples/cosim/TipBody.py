"""A rigid point body attached to the beam tip, packed as an FMI 2.0 co-simulation FMU with
pythonfmu:

    pythonfmu build -f examples/cosim/TipBody.py -d target/cosim

Two couplings (parameter `coupling`):

0 = spring-damper attachment (default). The body has its own state (position b, velocity w) and
    is tied to the attachment point (the beam tip: inputs x, y, z and vx, vy, vz) by a stiff
    spring k and a damper c:
        F = k (b - x) + c (w - v)            force on the beam tip (outputs fx, fy, fz)
        m dw/dt = -F + m g                   body (gravity g = gx, gy, gz)
    F is a direct feed-through of the tip kinematics, evaluated when read. In fmi2DoStep the
    body is integrated by RK4 sub-steps (each <= 0.05 / sqrt(k/m)) with the tip motion
    extrapolated linearly from the inputs at the step start (x + v s). This is a force/
    kinematics (Dirichlet-Neumann) explicit coupling: it is stable while the communication step
    resolves the attachment mode, H sqrt(k / m) below about 1 (measured in docs/cosimulation.md),
    and it converges at first order in H.

1 = rigid inertial attachment. The body moves with the tip and loads it with its weight and
    inertia, F = m (g - a), from the tip acceleration input (ax, ay, az). The acceleration comes
    from the previous step, so this explicit coupling lags the added mass by one step: the
    added-mass instability of explicit partitioned schemes. With the 4-element rod of the
    examples it diverges within 0.1 s already for m = 1 % of the rod's mass - kept to show
    that, not for use (a rigid body needs an iterated/implicit coupling or the spring).
"""

import math

from pythonfmu import Fmi2Causality, Fmi2Slave, Fmi2Variability, Integer, Real

AXES = "xyz"


class TipBody(Fmi2Slave):
    author = "quatbeam developers"
    description = "Rigid point body on a spring-damper (or rigid inertial) attachment (examples/cosim)"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.m, self.k, self.c = 0.1, 1e3, 0.0
        self.coupling = 0
        self.g = [0.0, 0.0, 0.0]
        self.b0 = [1.0, 0.0, 0.0]
        self.w0 = [0.0, 0.0, 0.0]
        self.tip = [0.0] * 3
        self.tipv = [0.0] * 3
        self.tipa = [0.0] * 3
        self.b = [1.0, 0.0, 0.0]
        self.w = [0.0, 0.0, 0.0]
        par = dict(causality=Fmi2Causality.parameter, variability=Fmi2Variability.fixed)
        self.register_variable(Real("m", description="Body mass [kg]", **par))
        self.register_variable(Real("k", description="Attachment spring stiffness [N/m]", **par))
        self.register_variable(Real("c", description="Attachment damper [N s/m]", **par))
        self.register_variable(Integer("coupling", description="0: spring-damper, 1: rigid inertial", **par))
        for i, a in enumerate(AXES):
            self._vec(f"g{a}", self.g, i, "Gravitational acceleration on the body [m/s2]", **par)
            self._vec(f"b0{a}", self.b0, i, "Initial body position [m]", **par)
            self._vec(f"w0{a}", self.w0, i, "Initial body velocity [m/s]", **par)
        for i, a in enumerate(AXES):
            self._vec(a, self.tip, i, "Attachment point (beam tip) position [m]", causality=Fmi2Causality.input)
            self._vec(f"v{a}", self.tipv, i, "Attachment point velocity [m/s]", causality=Fmi2Causality.input)
            self._vec(f"a{a}", self.tipa, i, "Attachment point acceleration [m/s2]", causality=Fmi2Causality.input)
        for i, a in enumerate(AXES):
            self.register_variable(Real(f"f{a}", causality=Fmi2Causality.output,
                                        getter=(lambda i=i: self.force(i)),
                                        description="Force of the body on the beam tip [N]"))
        for i, a in enumerate(AXES):
            self.register_variable(Real(f"b{a}", causality=Fmi2Causality.output, getter=(lambda i=i: self._pos(i)),
                                        description="Body position [m]"))
            self.register_variable(Real(f"w{a}", causality=Fmi2Causality.output, getter=(lambda i=i: self._vel(i)),
                                        description="Body velocity [m/s]"))

    def _vec(self, name, store, i, text, **kw):
        def setter(value, store=store, i=i):
            store[i] = float(value)
        self.register_variable(Real(name, description=text, getter=(lambda: store[i]), setter=setter, **kw))

    def _pos(self, i):
        return self.tip[i] if self.coupling == 1 else self.b[i]

    def _vel(self, i):
        return self.tipv[i] if self.coupling == 1 else self.w[i]

    def exit_initialization_mode(self):
        self.b = list(self.b0)
        self.w = list(self.w0)

    def force(self, i):
        if self.coupling == 1:
            return self.m * (self.g[i] - self.tipa[i])
        return self.k * (self.b[i] - self.tip[i]) + self.c * (self.w[i] - self.tipv[i])

    def do_step(self, current_time, step_size):
        if self.coupling == 1:
            return True
        m, k, c = self.m, self.k, self.c
        n = max(1, math.ceil(step_size * math.sqrt(k / m) / 0.05))
        dt = step_size / n
        for i in range(3):
            x0, v0, g = self.tip[i], self.tipv[i], self.g[i]
            b, w = self.b[i], self.w[i]

            def acc(s, b, w):
                return (-k * (b - x0 - v0 * s) - c * (w - v0)) / m + g

            s = 0.0
            for _ in range(n):
                k1b, k1w = w, acc(s, b, w)
                k2b, k2w = w + 0.5 * dt * k1w, acc(s + 0.5 * dt, b + 0.5 * dt * k1b, w + 0.5 * dt * k1w)
                k3b, k3w = w + 0.5 * dt * k2w, acc(s + 0.5 * dt, b + 0.5 * dt * k2b, w + 0.5 * dt * k2w)
                k4b, k4w = w + dt * k3w, acc(s + dt, b + dt * k3b, w + dt * k3w)
                b += dt / 6 * (k1b + 2 * k2b + 2 * k3b + k4b)
                w += dt / 6 * (k1w + 2 * k2w + 2 * k3w + k4w)
                s += dt
            self.b[i], self.w[i] = b, w
        return True
