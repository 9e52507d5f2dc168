"""The deformed beam in 3D over time: a GIF (and an MP4 if ffmpeg is on PATH) of the
centreline with the tip path traced, axes in metres, from a result file or a live FMU.

    python -m quatbeam_fmu.animate result.csv [--out beam.gif] [--fps 25] [--frames 120]
    python -m quatbeam_fmu.animate target/fmu/cantilever.fmu --stop-time 1 --output-interval 1e-3
    python -m quatbeam_fmu.animate scenes/cantilever.xml --points 21 --input tip.force.z=-80 --stop-time 1
    python -m quatbeam_fmu.animate result.csv --strip docs/img/cantilever-strip.png --panels 5

The centreline is read from the shape outputs of a scene (`<shape points="N"/>`): the FMI 3.0
array `shape.position` (N x 3) or the FMI 2.0 scalars `shape[i].position.x|y|z` (i = 0 .. N-1
from the start) if the result has them, else from every
`<port>.position.x|y|z` in the order of the columns, a port named `tip` last (a coarse
polyline: add a `<shape>` to the scene for the deformed shape). The path of the last point is
traced. A result is an
fmpy result (a structured numpy array with a `time` field) or its CSV (`fmpy simulate
--output-file`). `frames(result)` gives the times and the points (T x N x 3); `render_gif`,
`render_strip` draw them. Everything runs headless (matplotlib's Agg backend).
"""

from __future__ import annotations

import argparse
import pathlib
import re
import shutil
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib import animation  # noqa: E402

__all__ = ["Frames", "frames", "read_csv", "simulate", "shape_fmu", "render_gif", "render_mp4", "render_strip", "main"]

ARRAY = "shape.position"
SHAPE = re.compile(r"^shape\[(\d+)\]\.position\.([xyz])$")
PORT = re.compile(r"^(.+)\.position\.([xyz])$")


class Frames:
    """Times (T) and centreline points (T x N x 3, metres), root first; `names` of the points."""

    def __init__(self, time, points, names):
        self.time = np.asarray(time, dtype=float)
        self.points = np.asarray(points, dtype=float)
        self.names = list(names)
        if self.points.ndim != 3 or self.points.shape[0] != self.time.size or self.points.shape[2] != 3:
            raise ValueError(f"points must be T x N x 3 with T = {self.time.size}, got {self.points.shape}")
        if self.points.shape[1] < 2:
            raise ValueError("a centreline needs at least two points (shape outputs or two port positions)")
        if not np.all(np.isfinite(self.points)):
            raise ValueError("the result has non-finite positions")

    @property
    def tip(self):
        """The path of the last point (T x 3)."""
        return self.points[:, -1, :]

    def subsample(self, n):
        """At most `n` frames, equally spaced in index, the first and the last kept."""
        if self.time.size <= n:
            return self
        idx = np.unique(np.round(np.linspace(0, self.time.size - 1, n)).astype(int))
        return Frames(self.time[idx], self.points[idx], self.names)


def _columns(names):
    """The (name, x, y, z) columns of the centreline points, root first."""
    shape = {}
    for n in names:
        m = SHAPE.match(n)
        if m:
            shape.setdefault(int(m.group(1)), {})[m.group(2)] = n
    if shape:
        complete = [i for i in sorted(shape) if len(shape[i]) == 3]
        return [(f"shape[{i}]", shape[i]["x"], shape[i]["y"], shape[i]["z"]) for i in complete]
    ports = {}
    order = []
    for n in names:
        m = PORT.match(n)
        if m and not SHAPE.match(n):
            if m.group(1) not in ports:
                order.append(m.group(1))
            ports.setdefault(m.group(1), {})[m.group(2)] = n
    # a port named tip is the free end: last, so that its path is traced
    order.sort(key=lambda p: p == "tip")
    return [(p, ports[p]["x"], ports[p]["y"], ports[p]["z"]) for p in order if len(ports[p]) == 3]


def frames(result) -> Frames:
    """The centreline over time of an fmpy result (structured array with `time`)."""
    names = result.dtype.names
    if "time" not in names:
        raise ValueError("the result has no time column")
    if ARRAY in names:
        # FMI 3.0: the array output shape.position, N x 3 per time
        return Frames(result["time"], result[ARRAY], [f"shape[{i}]" for i in range(result[ARRAY].shape[1])])
    cols = _columns(names)
    if len(cols) < 2:
        raise ValueError(
            "the result has no centreline: it needs shape[i].position.x|y|z outputs (a <shape> in the scene) "
            "or the positions of at least two ports"
        )
    pts = np.stack([np.stack([result[x], result[y], result[z]], axis=-1) for _, x, y, z in cols], axis=1)
    return Frames(result["time"], pts, [c[0] for c in cols])


def read_csv(path) -> np.ndarray:
    """An fmpy result CSV (a header of quoted names, then numbers) as a structured array."""
    with open(path, encoding="utf-8") as f:
        header = [h.strip().strip('"') for h in f.readline().strip().split(",")]
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    if data.shape[1] != len(header):
        raise ValueError(f"{path}: {len(header)} names but {data.shape[1]} columns")
    out = np.empty(data.shape[0], dtype=[(h, float) for h in header])
    for k, h in enumerate(header):
        out[h] = data[:, k]
    return out


def simulate(fmu, stop_time=None, output_interval=None, **kw) -> np.ndarray:
    """A live run of an FMU (FMI 2.0 or 3.0) in fmpy, recording the centreline columns only."""
    from fmpy import read_model_description, simulate_fmu

    md = read_model_description(str(fmu))
    names = [v.name for v in md.modelVariables if v.causality == "output"]
    if ARRAY in names:
        return simulate_fmu(str(fmu), stop_time=stop_time, output_interval=output_interval, output=[ARRAY], **kw)
    cols = _columns(names)
    if len(cols) < 2:
        raise ValueError(f"{fmu} has no centreline outputs (shape[i].position.* or two port positions)")
    outputs = [n for c in cols for n in c[1:]]
    return simulate_fmu(str(fmu), stop_time=stop_time, output_interval=output_interval, output=outputs, **kw)


def shape_fmu(scene, points=21, out_dir=None) -> pathlib.Path:
    """The FMI 3.0 FMU of a scene file with `<shape points="N"/>` added (a copy named
    `<scene>-shape`, written to `out_dir`, default `out/`), packed by `cargo xtask fmu PATH
    --fmi3`: the FMU of a scene that has no shape outputs of its own."""
    from . import artefacts

    scene = pathlib.Path(scene)
    text = scene.read_text(encoding="utf-8")
    name = re.search(r'<scene\s+name="([^"]+)"', text)
    if name is None or "<shape" in text:
        raise ValueError(f"{scene}: not a scene file without <shape>")
    shaped = name.group(1) + "-shape"
    text = text.replace(f'name="{name.group(1)}"', f'name="{shaped}"', 1).replace("</scene>", f'  <shape points="{points}"/>\n</scene>')
    out_dir = pathlib.Path(out_dir or artefacts.ROOT / "out")
    out_dir.mkdir(parents=True, exist_ok=True)
    path = out_dir / f"{shaped}.xml"
    path.write_text(text, encoding="utf-8")
    artefacts.cargo("xtask", "fmu", str(path), "--fmi3")
    fmu = artefacts.target_dir() / "fmu" / f"{shaped}.fmi3.fmu"
    assert fmu.exists(), f"{fmu} was not written"
    return fmu


def _inputs(pairs):
    """`name=value` pairs as a constant fmpy input signal (None if there are none)."""
    if not pairs:
        return None
    names, values = zip(*(p.split("=", 1) for p in pairs))
    return np.array([(0.0, *map(float, values))], dtype=[("time", float)] + [(n, float) for n in names])


def _table(times, inputs):
    """An fmpy input table of the host inputs `inputs(t, h) -> {name: (value, slope)}` at `times`."""
    rows = [inputs(t, 1e-9) for t in times]
    names = sorted(rows[0])
    table = np.zeros(len(times), dtype=[("time", float)] + [(n, float) for n in names])
    table["time"] = times
    for n in names:
        table[n] = [r[n][0] for r in rows]
    return table


def benchmark_strips(out_dir, points=21, panels=5):
    """The frame strip of each benchmark scene with a scene file (docs/scenes.md: S1, S2, S3,
    S5, S6), driven by the hosts' inputs of `quatbeam_fmu.loads`, into `out_dir/<scene>-strip.png`."""
    from . import artefacts, loads

    runs = {
        # scene: (stop time, output interval, inputs, panels)
        "right-angle": (10.0, 0.05, loads.s1_inputs, panels),
        "flying-spaghetti": (10.0, 0.05, loads.s2_inputs, panels),
        "cantilever": (1.0, 0.01, loads.s3_inputs, panels),
        # static: each step solves equilibrium under the force set at its start (200 N/s ramp)
        "bend-45": (3.0, 0.25, lambda t, h: {"tip.force.z": (200.0 * t, 0.0)}, 4),
        "spin-up": (20.0, 0.05, loads.s6_inputs(6.0, slopes=False), panels),
    }
    written = []
    for scene, (stop, dt, inputs, n) in runs.items():
        fmu = shape_fmu(artefacts.ROOT / "scenes" / f"{scene}.xml", points=points)
        times = np.arange(0.0, stop + dt / 2, dt)
        r = simulate(fmu, stop_time=stop, output_interval=dt, input=_table(times, inputs))
        written.append(render_strip(frames(r), pathlib.Path(out_dir) / f"{scene}-strip.png", panels=n, title=scene))
    return written


def _limits(f: Frames):
    """Equal-scale axis limits (metres) that hold every frame, with a margin."""
    lo, hi = f.points.reshape(-1, 3).min(axis=0), f.points.reshape(-1, 3).max(axis=0)
    centre, half = (lo + hi) / 2, max((hi - lo).max() / 2, 1e-6) * 1.08
    return [(c - half, c + half) for c in centre]


def _axes(ax, f: Frames, title=None):
    for (a, b), set_lim in zip(_limits(f), (ax.set_xlim, ax.set_ylim, ax.set_zlim)):
        set_lim(a, b)
    ax.set_box_aspect((1, 1, 1))
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_zlabel("z [m]")
    if title:
        ax.set_title(title, fontsize=9)


def _draw(ax, f: Frames, k, trace=True):
    p = f.points[k]
    ref = f.points[0]
    artists = [
        ax.plot(ref[:, 0], ref[:, 1], ref[:, 2], color="0.75", lw=1, ls="--")[0],
        ax.plot(p[:, 0], p[:, 1], p[:, 2], color="tab:blue", lw=2.5, marker="o", ms=2.5)[0],
    ]
    if trace:
        tip = f.tip[: k + 1]
        artists.append(ax.plot(tip[:, 0], tip[:, 1], tip[:, 2], color="tab:red", lw=1)[0])
    return artists


def _animation(f: Frames, fps, title):
    fig = plt.figure(figsize=(5.6, 4.6), dpi=80)
    ax = fig.add_subplot(projection="3d")
    _axes(ax, f)
    lines = _draw(ax, f, 0)
    label = fig.suptitle("", fontsize=10)

    def update(k):
        ref, beam, tip = lines
        beam.set_data_3d(f.points[k, :, 0], f.points[k, :, 1], f.points[k, :, 2])
        t = f.tip[: k + 1]
        tip.set_data_3d(t[:, 0], t[:, 1], t[:, 2])
        label.set_text(f"{title}  t = {f.time[k]:.3f} s")
        return [beam, tip, label]

    return fig, animation.FuncAnimation(fig, update, frames=f.time.size, interval=1000 / fps, blit=False)


def render_gif(f: Frames, path, fps=25, max_frames=120, title="quatbeam") -> pathlib.Path:
    """The animation as a GIF (Pillow); at most `max_frames` frames."""
    path = pathlib.Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig, anim = _animation(f.subsample(max_frames), fps, title)
    anim.save(str(path), writer=animation.PillowWriter(fps=fps))
    plt.close(fig)
    return path


def render_mp4(f: Frames, path, fps=25, max_frames=300, title="quatbeam"):
    """The animation as an MP4 if ffmpeg is on PATH (else None)."""
    if shutil.which("ffmpeg") is None:
        return None
    path = pathlib.Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig, anim = _animation(f.subsample(max_frames), fps, title)
    anim.save(str(path), writer=animation.FFMpegWriter(fps=fps))
    plt.close(fig)
    return path


def render_strip(f: Frames, path, panels=5, title="quatbeam") -> pathlib.Path:
    """`panels` frames side by side at equally spaced times (a PNG), the tip path so far in each."""
    path = pathlib.Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    idx = np.unique(np.round(np.linspace(0, f.time.size - 1, panels)).astype(int))
    fig = plt.figure(figsize=(2.6 * len(idx), 2.9), dpi=90)
    for j, k in enumerate(idx):
        ax = fig.add_subplot(1, len(idx), j + 1, projection="3d")
        _axes(ax, f, f"t = {f.time[k]:.3g} s")
        _draw(ax, f, k)
        ax.tick_params(labelsize=6)
        for a in (ax.xaxis, ax.yaxis, ax.zaxis):
            a.label.set_size(7)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return path


def main(argv=None):
    p = argparse.ArgumentParser(prog="python -m quatbeam_fmu.animate", description=__doc__.split("\n\n")[0])
    p.add_argument("source", help="a result CSV (fmpy), an FMU to simulate, or a scene file (with --points)")
    p.add_argument("--points", type=int, default=21, help="scene file source: the shape's points")
    p.add_argument("--input", action="append", default=[], metavar="NAME=VALUE", help="FMU source: a constant input")
    p.add_argument("--out", help="the GIF to write (default: the source's name with .gif)")
    p.add_argument("--fps", type=float, default=25)
    p.add_argument("--frames", type=int, default=120, help="at most this many frames in the GIF")
    p.add_argument("--mp4", action="store_true", help="also an MP4 (needs ffmpeg on PATH)")
    p.add_argument("--strip", help="also a frame strip (PNG) at this path")
    p.add_argument("--panels", type=int, default=5)
    p.add_argument("--stop-time", type=float, help="FMU source: simulation stop time [s]")
    p.add_argument("--output-interval", type=float, help="FMU source: output interval [s]")
    p.add_argument("--title", help="the title (default: the source's name)")
    p.add_argument("--benchmark-strips", metavar="DIR", help="write the frame strip of each benchmark scene into DIR (source: ignored)")
    a = p.parse_args(argv)
    if a.benchmark_strips:
        for path in benchmark_strips(a.benchmark_strips, points=a.points, panels=a.panels):
            print(f"wrote {path}")
        return 0
    src = pathlib.Path(a.source)
    if src.suffix == ".xml":
        src = shape_fmu(src, points=a.points)
    if src.suffix == ".fmu":
        result = simulate(src, stop_time=a.stop_time, output_interval=a.output_interval, input=_inputs(a.input))
    else:
        result = read_csv(src)
    f = frames(result)
    title = a.title or src.stem
    out = pathlib.Path(a.out) if a.out else src.with_suffix(".gif")
    render_gif(f, out, fps=a.fps, max_frames=a.frames, title=title)
    print(f"wrote {out} ({out.stat().st_size // 1024} kB, {min(f.time.size, a.frames)} frames, {f.points.shape[1]} points)")
    if a.mp4:
        mp4 = render_mp4(f, out.with_suffix(".mp4"), fps=a.fps, title=title)
        print(f"wrote {mp4}" if mp4 else "no ffmpeg on PATH: no MP4")
    if a.strip:
        s = render_strip(f, a.strip, panels=a.panels, title=title)
        print(f"wrote {s}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
