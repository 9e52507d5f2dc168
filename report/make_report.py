"""Reads the JSON-lines run records (quatbeam, Exudyn, PyElastica), measures every run against ONE
common reference trajectory per scene (quatbeam's finest run, tagged `reference`), and writes
docs/performance.md with tables and docs/img/perf_*.png work-precision plots.

    python report/make_report.py --runs target/perf --doc docs/performance.md --img docs/img [--quick | --targets]

--targets: the page of a `report/run.py --targets` run (the targets of issues 13 and 12, the references,
the FMU per step, every run), not the whole work-precision report; if --doc already holds a whole
report (from `bash report/run.sh`), that part is kept below the new one, marked with the commit and
date it was measured at (a --targets run does not re-measure it).

Three steps: perf_analysis.analyse (records -> numbers), perf_plots.plot (one figure per scene),
perf_sections.render (one renderer per section of the document).
"""

import argparse
import os
import re

from quatbeam_report import perf_analysis, perf_plots, perf_sections, perf_targets


MARKER = "<!-- the whole work-precision report (bash report/run.sh), kept by --targets runs -->"
FULL_TITLE = "# Performance: speed against error, side by side with peer codes"


def kept_full_report(doc, meta):
    """The whole-report part of an existing `doc` (after MARKER, or the whole file if it is a
    whole report), with a note of when it was measured; "" if there is none."""
    if not os.path.exists(doc):
        return ""
    with open(doc) as f:
        old = f.read()
    if MARKER in old:
        part = old.split(MARKER, 1)[1].lstrip("\n")
        part = part.split("\n", 1)[1] if part.startswith("> ") else part  # the previous note
    elif old.startswith(FULL_TITLE):
        part = old
    else:
        return ""
    machine = part.split("### Machine", 1)[-1]
    m = re.search(r"^\| quatbeam commit[^|]*\| ([^|]+) \|", machine, re.M)
    r = re.search(r"^\| run \| ([^|]+) \|", machine, re.M)
    when = f"at {m.group(1).strip()}" if m else "at an earlier commit"
    when += f" ({r.group(1).strip()})" if r else ""
    part = part.replace(FULL_TITLE, "# The whole work-precision report: speed against error, side by side with peer codes", 1)
    note = (f"> Measured {when} by `bash report/run.sh`; not re-measured by the `--targets` run above "
            f"({meta.get('git', '?')}, {meta.get('started', '?')}). Where the two differ, the run above is the current code.\n")
    return f"\n\n{MARKER}\n\n{note}\n{part}"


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
    # (a --targets page has no whole-report plots: it keeps those of the whole report's run)
    for scene in [] if args.targets else p.scenes:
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
    text = perf_sections.render(p, out, sections)
    if args.targets:
        text += kept_full_report(args.doc, p.meta)
    with open(args.doc, "w") as f:
        f.write(text)
    print(f"wrote {args.doc} and {len(images) + len(adaptive)} plots in {args.img}")


if __name__ == "__main__":
    main()
