"""Reads the JSON-lines run records (quatbeam, Exudyn, PyElastica), measures every run against ONE
common reference trajectory per scene (quatbeam's finest run, tagged `reference`), and writes
docs/performance.md with tables and docs/img/perf_*.png work-precision plots.

    python report/make_report.py --runs target/perf --doc docs/performance.md --img docs/img [--quick | --targets]

--targets: the page of a `report/run.py --targets` run (the targets of issues 13 and 12, the references,
the FMU per step, every run), not the whole work-precision report.

Three steps: perf_analysis.analyse (records -> numbers), perf_plots.plot (one figure per scene),
perf_sections.render (one renderer per section of the document).
"""

import argparse
import os

from quatbeam_report import perf_analysis, perf_plots, perf_sections, perf_targets


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--runs", required=True, help="folder with the *.jsonl records and meta.json")
    ap.add_argument("--doc", required=True)
    ap.add_argument("--img", required=True)
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--targets", action="store_true")
    args = ap.parse_args()

    p = perf_analysis.analyse(perf_analysis.load(args.runs), perf_analysis.load_meta(args.runs),
                              perf_analysis.load_fmi(args.runs), perf_analysis.load_bench(args.runs))
    os.makedirs(args.img, exist_ok=True)
    doc_dir = os.path.dirname(os.path.abspath(args.doc))
    images = {}
    for scene in p.scenes:
        a = p.scene[scene]
        img = os.path.join(args.img, f"perf_{scene}.png")
        perf_plots.plot(scene, a["by_code"], a["u_ref"], img,
                        f"{perf_sections.SCENE_NAMES[scene]}: work-precision (one common reference: quatbeam's finest run)")
        images[scene] = os.path.relpath(img, doc_dir)
    adaptive = {}
    for scene in p.scenes:
        a = p.scene[scene]
        if a["adaptive"]:
            img = os.path.join(args.img, f"perf_adaptive_{scene}.png")
            perf_targets.plot_adaptive(scene, a, img, f"{perf_sections.SCENE_NAMES[scene]}: error-controlled steps against fixed steps")
            adaptive[scene] = os.path.relpath(img, doc_dir)
    out = perf_sections.Output(runs=args.runs, doc=args.doc, img=args.img, images=images, quick=args.quick, targets=args.targets)

    def targets(p, out):
        return perf_targets.targets(p, out, adaptive)

    if args.targets:
        sections = (perf_sections.targets_title, targets, perf_sections.references, perf_sections.fmi, perf_sections.failures,
                    perf_sections.all_runs, perf_sections.reproduce)
    else:
        s = list(perf_sections.SECTIONS)
        sections = s[:s.index(perf_sections.goals) + 1] + [targets] + s[s.index(perf_sections.goals) + 1:]
    with open(args.doc, "w") as f:
        f.write(perf_sections.render(p, out, sections))
    print(f"wrote {args.doc} and {len(p.scenes)} plots in {args.img}")


if __name__ == "__main__":
    main()
