"""(b) Chain of two half-length beams, A clamped and B with a driven root (issue 4's driven-root
FMU), against one full-length beam. Skipped until target/fmu/ holds an FMU with the driven-root
interface (inputs root.velocity.*, root.angularVelocity.*; outputs root.force.*, root.moment.*,
tip.* as the cantilever) or $QUATBEAM_DRIVEN_FMU names one."""

import numpy as np
import pytest

import cosim

DRIVEN = cosim.find_driven_fmu()
pytestmark = pytest.mark.skipif(DRIVEN is None, reason="no driven-root FMU yet (issue 4: cargo xtask fmu <scene>)")

ROD = dict(cosim.SOFT_ROD)


def smooth_load(t, T=0.1, F=(0.0, 0.0, -0.05)):
    s = 0.5 * (1 - np.cos(np.pi * min(t, T) / T))
    return [F[0] * s, F[1] * s, F[2] * s, 0.0, 0.0, 0.0]


def release_load(t):
    """A smooth tip load for 0.5 s, then free vibration."""
    return smooth_load(t) if t < 0.4 else smooth_load(max(0.0, 0.5 - t))


@pytest.fixture(scope="module")
def reference(beam_fmu):
    return cosim.single_beam(beam_fmu, 5e-4, 2.0, ROD, release_load, maxStep=5e-4)


def test_chain_agrees_with_the_single_beam_and_converges(beam_fmu, reference):
    errs = {}
    for H in (2e-3, 1e-3, 5e-4):
        r = cosim.chain(beam_fmu, DRIVEN, H, 2.0, ROD, release_load, maxStep=5e-4)
        ref = reference[:: int(round(H / 5e-4))]
        errs[H] = np.max(np.abs(r["z"] - ref["z"])) / ROD["length"]
    assert errs[1e-3] < 1e-2
    orders = np.log2([errs[2e-3] / errs[1e-3], errs[1e-3] / errs[5e-4]])
    assert np.all(orders > 0.7), (errs, orders)


def test_chain_is_stable_over_20_s_of_free_vibration(beam_fmu):
    r = cosim.chain(beam_fmu, DRIVEN, 1e-3, 20.0, ROD, release_load, maxStep=1e-3)
    free = r[r["time"] > 0.6]
    amp_early = np.max(np.abs(free["z"][free["time"] < 3.0]))
    amp_late = np.max(np.abs(free["z"][free["time"] > 17.0]))
    assert np.isfinite(r["z"]).all() and amp_late < 1.5 * amp_early
