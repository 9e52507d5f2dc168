"""Reductions of an output's time series to one number per run (`name@reducer` in a study's
outputs), and the linear-beam-theory references the examples compare with."""

from __future__ import annotations

import math

import numpy as np


def final(t, y):
    return float(y[-1])


def minimum(t, y):
    return float(np.min(y))


def maximum(t, y):
    return float(np.max(y))


def mean(t, y):
    return float(np.mean(y))


def amplitude(t, y):
    return float(0.5 * (np.max(y) - np.min(y)))


def freq(t, y):
    """Mean frequency [Hz] from the upward crossings of y - mean(y), linearly interpolated
    between samples: (crossings - 1) / (last - first). A constant offset shifts all upward
    crossings alike, so the period does not depend on the exact mean; the response should be
    dominated by one mode (a tip load step excites mainly the first bending mode). NaN with
    fewer than two crossings."""
    t = np.asarray(t, float)
    y = np.asarray(y, float) - np.mean(y)
    i = np.nonzero((y[:-1] < 0) & (y[1:] >= 0))[0]
    if len(i) < 2:
        return math.nan
    tc = t[i] - y[i] * (t[i + 1] - t[i]) / (y[i + 1] - y[i])
    return float((len(tc) - 1) / (tc[-1] - tc[0]))


def fft_peak(t, y):
    """Frequency [Hz] of the largest peak of the Hann-windowed spectrum of y - mean(y), refined
    by a parabola through the log magnitudes of the peak bin and its neighbours."""
    t = np.asarray(t, float)
    y = np.asarray(y, float) - np.mean(y)
    dt = (t[-1] - t[0]) / (len(t) - 1)
    spec = np.abs(np.fft.rfft(y * np.hanning(len(y))))
    k = int(np.argmax(spec[1:]) + 1)
    if 1 <= k < len(spec) - 1 and min(spec[k - 1:k + 2]) > 0:
        a, b, c = np.log(spec[k - 1:k + 2])
        k = k + 0.5 * (a - c) / (a - 2 * b + c)
    return float(k / (len(y) * dt))


REDUCERS = {"final": final, "min": minimum, "max": maximum, "mean": mean, "amplitude": amplitude,
            "freq": freq, "fft": fft_peak}


def split(column: str) -> tuple[str, str]:
    """'tip.position.z@freq' -> ('tip.position.z', 'freq'); a bare name is its final value."""
    name, _, reducer = column.partition("@")
    reducer = reducer or "final"
    if reducer not in REDUCERS:
        raise ValueError(f"unknown reducer {reducer!r} in {column!r} (known: {', '.join(REDUCERS)})")
    return name, reducer


# -- linear beam theory ------------------------------------------------------------------------

EB_LAMBDA1 = 1.8751040687119611  # first root of 1 + cos(l) cosh(l) = 0


def tip_deflection(P: float, L: float, EI: float, GA: float = math.inf) -> float:
    """Timoshenko cantilever, tip load P: P L^3 / (3 EI) + P L / GA (GA with the shear
    coefficient; GA = inf is Euler-Bernoulli)."""
    return P * L ** 3 / (3 * EI) + P * L / GA


def first_frequency_eb(L: float, EI: float, rhoA: float) -> float:
    """Euler-Bernoulli cantilever: f1 = lambda1^2 / (2 pi) sqrt(EI / (rhoA L^4)) [Hz]."""
    return EB_LAMBDA1 ** 2 / (2 * math.pi) * math.sqrt(EI / (rhoA * L ** 4))


def first_frequency_timoshenko(L: float, EI: float, rhoA: float, GA: float, rhoI: float) -> float:
    """Timoshenko cantilever (shear and rotary inertia): the first root b of the clamped-free
    frequency equation (Huang 1961), found by bisection below the Euler-Bernoulli value, with
    b^2 = rhoA w^2 L^4 / EI, r^2 = rhoI / (rhoA L^2), s^2 = EI / (GA L^2):
      2 + [b^2 (r^2 - s^2)^2 + 2] cosh(b a) cos(b c)
        - b (r^2 + s^2) / sqrt(1 - b^2 r^2 s^2) sinh(b a) sin(b c) = 0,
      a, c = sqrt((-/+ (r^2 + s^2) + sqrt((r^2 - s^2)^2 + 4 / b^2)) / 2).
    r = s = 0 gives 1 + cos(l) cosh(l) = 0 with b = l^2."""
    r2 = rhoI / (rhoA * L ** 2)
    s2 = EI / (GA * L ** 2)

    def f(b):
        root = math.sqrt((r2 - s2) ** 2 + 4 / b ** 2)
        a = math.sqrt((-(r2 + s2) + root) / 2)
        c = math.sqrt(((r2 + s2) + root) / 2)
        return (2 + (b ** 2 * (r2 - s2) ** 2 + 2) * math.cosh(b * a) * math.cos(b * c)
                - b * (r2 + s2) / math.sqrt(1 - b ** 2 * r2 * s2) * math.sinh(b * a) * math.sin(b * c))

    b = bisect(f, 0.5, EB_LAMBDA1 ** 2 * (1 + 1e-9))
    return b / (2 * math.pi) * math.sqrt(EI / (rhoA * L ** 4))


def bisect(f, lo: float, hi: float, steps: int = 200) -> float:
    """The root of f in [lo, hi] (f changes sign there) by bisection to round-off."""
    flo = f(lo)
    for _ in range(steps):
        mid = 0.5 * (lo + hi)
        fm = f(mid)
        if (fm > 0) == (flo > 0):
            lo, flo = mid, fm
        else:
            hi = mid
    return 0.5 * (lo + hi)
