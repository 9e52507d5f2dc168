"""PD (optionally PID) tip controller, packed as an FMI 2.0 co-simulation FMU with pythonfmu.

    pythonfmu build -f examples/cosim/PDController.py -d target/cosim

Control law (one axis; the beam tip z in the examples):

    e = setpoint - y
    u = u0 + Kp e - Kd v + Ki I,     I(t) = integral of e dt

u is the force to apply at the tip; y and v are the measured tip position and velocity (v is
the `tip.velocity.*` output of the beam; with `derivative = 1` the controller differentiates y
itself by a backward difference over the communication step instead). The output is a direct
feed-through of the inputs: it is evaluated when it is read, from the inputs set last, so a
Gauss-Seidel master (beam outputs -> controller inputs -> controller output -> beam input)
applies u(t_k) over [t_k, t_k + H] (zero-order hold, no extra step of delay). The integral and
the backward difference advance in fmi2DoStep (explicit Euler on the held error).
"""

from pythonfmu import Fmi2Causality, Fmi2Slave, Fmi2Variability, Integer, Real


class PDController(Fmi2Slave):
    author = "quatbeam developers"
    description = "PD(+I) tip position controller for the quatbeam cantilever (examples/cosim)"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.setpoint = 0.0
        self.Kp = 0.0
        self.Kd = 0.0
        self.Ki = 0.0
        self.u0 = 0.0
        self.uMax = 1e30
        self.derivative = 0
        self.y = 0.0
        self.v = 0.0
        self.integral = 0.0
        self._y_prev = None
        self._v_fd = 0.0
        par = dict(causality=Fmi2Causality.parameter, variability=Fmi2Variability.tunable)
        for name, text in [("setpoint", "Set point of the measured position [m]"),
                           ("Kp", "Proportional gain [N/m]"), ("Kd", "Derivative gain [N s/m]"),
                           ("Ki", "Integral gain [N/(m s)] (0: pure PD)"),
                           ("u0", "Feed-forward force [N]"), ("uMax", "Saturation |u| <= uMax [N]")]:
            self.register_variable(Real(name, description=text, **par))
        self.register_variable(Integer("derivative", description="0: D term from the velocity input v; "
                                       "1: backward difference of y over the communication step", **par))
        self.register_variable(Real("y", causality=Fmi2Causality.input, description="Measured position [m]"))
        self.register_variable(Real("v", causality=Fmi2Causality.input, description="Measured velocity [m/s]"))
        self.register_variable(Real("u", causality=Fmi2Causality.output, getter=self.law,
                                    description="Force command [N] (direct feed-through of y and v)"))
        self.register_variable(Real("integral", causality=Fmi2Causality.local,
                                    description="Integral of the error [m s]"))

    def law(self):
        e = self.setpoint - self.y
        rate = self.v if self.derivative == 0 else self._v_fd
        u = self.u0 + self.Kp * e - self.Kd * rate + self.Ki * self.integral
        return max(-self.uMax, min(self.uMax, u))

    def do_step(self, current_time, step_size):
        self.integral += (self.setpoint - self.y) * step_size
        if self._y_prev is not None:
            self._v_fd = (self.y - self._y_prev) / step_size
        self._y_prev = self.y
        return True
