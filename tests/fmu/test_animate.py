"""quatbeam_fmu.animate: the centreline read from a result (shape outputs in index order, else
port positions), the GIF and the frame strip it writes, the CSV reader against fmpy's writer,
and a live run of an FMI 3.0 FMU."""

import numpy as np
import pytest
from PIL import Image

from quatbeam_fmu import animate, artefacts


def synthetic(n_points=6, n_times=31, shuffle=False):
    """A bending centreline along x, tip moving in z: z = -0.1 s^2 sin(5 t)."""
    t = np.linspace(0.0, 1.0, n_times)
    s = np.linspace(0.0, 1.0, n_points)
    names = [f"shape[{i}].position.{c}" for i in range(n_points) for c in "xyz"]
    if shuffle:
        names = names[::-1]
    r = np.zeros(t.size, dtype=[("time", float)] + [(n, float) for n in names] + [("tip.force.z", float)])
    r["time"] = t
    for i, si in enumerate(s):
        r[f"shape[{i}].position.x"] = si
        r[f"shape[{i}].position.z"] = -0.1 * si**2 * np.sin(5 * t)
    return r, s, t


def test_the_centreline_in_index_order():
    r, s, t = synthetic(shuffle=True)
    f = animate.frames(r)
    assert f.points.shape == (t.size, s.size, 3)
    assert f.names == [f"shape[{i}]" for i in range(s.size)]
    np.testing.assert_array_equal(f.points[3, :, 0], s)
    np.testing.assert_array_equal(f.tip[:, 2], -0.1 * np.sin(5 * t))
    sub = f.subsample(7)
    assert sub.time.size == 7 and sub.time[0] == t[0] and sub.time[-1] == t[-1]


def test_port_positions_without_shape_outputs_and_refusals():
    t = np.linspace(0, 1, 5)
    cols = [f"{p}.position.{c}" for p in ("root", "elbow", "tip") for c in "xyz"]
    r = np.zeros(t.size, dtype=[("time", float)] + [(n, float) for n in cols])
    r["time"], r["elbow.position.x"], r["tip.position.x"], r["tip.position.y"] = t, 1.0, 1.0, 1.0
    f = animate.frames(r)
    assert f.names == ["root", "elbow", "tip"]
    one = np.zeros(3, dtype=[("time", float), ("tip.position.x", float), ("tip.position.y", float), ("tip.position.z", float)])
    with pytest.raises(ValueError, match="no centreline"):
        animate.frames(one)
    r["tip.position.z"][2] = np.nan
    with pytest.raises(ValueError, match="non-finite"):
        animate.frames(r)


def test_gif_and_strip(tmp_path):
    r, s, t = synthetic()
    f = animate.frames(r)
    gif = animate.render_gif(f, tmp_path / "beam.gif", fps=10, max_frames=12, title="test")
    with Image.open(gif) as im:
        assert im.format == "GIF"
        assert im.n_frames == 12
        first = np.asarray(im.convert("RGB")).copy()
        im.seek(11)
        last = np.asarray(im.convert("RGB"))
    assert (first != last).any(), "the beam moves"
    assert gif.stat().st_size < 1 << 20
    png = animate.render_strip(f, tmp_path / "strip.png", panels=4)
    with Image.open(png) as im:
        assert im.format == "PNG" and im.size[0] > 3 * im.size[1]


def test_csv_round_trip_and_the_command(tmp_path):
    from fmpy.util import write_csv

    r, s, t = synthetic(n_points=4, n_times=9)
    path = tmp_path / "result.csv"
    write_csv(str(path), r)
    back = animate.read_csv(path)
    assert back.dtype.names == r.dtype.names
    for n in r.dtype.names:
        np.testing.assert_allclose(back[n], r[n], rtol=1e-12, atol=1e-15)
    out = tmp_path / "cmd.gif"
    assert animate.main([str(path), "--out", str(out), "--frames", "5", "--strip", str(tmp_path / "s.png"), "--panels", "3"]) == 0
    with Image.open(out) as im:
        assert im.n_frames == 5
    assert (tmp_path / "s.png").exists()


def test_a_live_fmi3_fmu():
    """The FMI 3.0 FMU of the driven cantilever (root and tip positions) simulated live."""
    fmu = artefacts.fmu_dir() / "driven-cantilever.fmi3.fmu"
    assert fmu.exists(), f"{fmu} is missing (cargo xtask fmu --all)"
    r = animate.simulate(fmu, stop_time=0.01, output_interval=1e-3)
    f = animate.frames(r)
    assert f.points.shape == (11, 2, 3) and f.names == ["root", "tip"]
    length = np.linalg.norm(f.points[0, 1] - f.points[0, 0])
    assert length > 0.1
