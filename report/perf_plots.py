"""The work-precision report, plots: one log-log error-against-CPU figure per scene
(docs/img/perf_<scene>.png) from the analysis (perf_analysis.Perf)."""

from quatbeam_report.perf_analysis import LEVELS, pareto
from quatbeam_report.perf_sections import CODE_NAMES


def plot(scene, runs_by_code, u_ref, path, title):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(9.8, 5.4), dpi=120)
    colors = {1: "#9467bd", 2: "#1f77b4", 3: "#2ca02c", 4: "#d62728", 5: "#8c564b", 6: "#e377c2"}
    q = [r for r in runs_by_code.get("quatbeam", []) if r["e"] is not None and r.get("tag") != "reference"]
    for order in sorted({r["order"] for r in q}):
        mid = [r for r in q if r["order"] == order and r.get("scheme", "mid") == "mid"]
        if mid:
            ax.scatter([r["cpu_s"] for r in mid], [r["e"] for r in mid], s=9, color=colors.get(order, "k"), alpha=0.35)
            front = pareto(mid)
            ax.plot([r["cpu_s"] for r in front], [r["e"] for r in front], "-o", ms=4, color=colors.get(order, "k"),
                    label=f"quatbeam order {order} (midpoint)")
        bg = [r for r in q if r["order"] == order and r.get("scheme", "mid") != "mid"]
        if bg:
            ax.scatter([r["cpu_s"] for r in bg], [r["e"] for r in bg], s=22, facecolors="none", edgecolors=colors.get(order, "k"),
                       marker="^", label=f"quatbeam order {order} (beta-gamma)")
    styles = {"exudyn": ("k", "s", "--"), "pyelastica": ("#ff7f0e", "D", ":")}
    for code in ("exudyn", "pyelastica"):
        runs = [r for r in runs_by_code.get(code, []) if r["e"] is not None]
        if not runs:
            continue
        c, m, ls = styles[code]
        ax.scatter([r["cpu_s"] for r in runs], [r["e"] for r in runs], s=14, color=c, marker=m, alpha=0.4)
        front = pareto(runs)
        ax.plot([r["cpu_s"] for r in front], [r["e"] for r in front], ls, marker=m, ms=5, color=c, label=CODE_NAMES[code])
    for lv in LEVELS:
        ax.axhline(lv, color="0.6", lw=0.7, ls=":")
    if u_ref:
        ax.axhspan(1e-12, 3 * u_ref, color="0.85", alpha=0.6, lw=0, label="below 3 x estimated reference error")
    es = [r["e"] for rs in runs_by_code.values() for r in rs if r["e"]]
    ylabel = "error: max over outputs |r_A - r_A,ref| / L" if scene == "s2" else "error: max over outputs |r_tip - r_ref| / L"
    finish(fig, ax, es, ylabel, title, path)


def finish(fig, ax, es, ylabel, title, path):
    """The common end of an error-against-CPU figure: log axes, the error range `es` with
    margins, labels, grid, the legend outside, written to `path` and closed."""
    import matplotlib.pyplot as plt

    ax.set_xscale("log")
    ax.set_yscale("log")
    if es:
        ax.set_ylim(max(min(es) / 3, 1e-9), min(max(es) * 3, 10))
    ax.set_xlabel("CPU time of the solve, one thread [s]")
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=10)
    ax.grid(True, which="major", alpha=0.3)
    ax.legend(fontsize=7.5, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
