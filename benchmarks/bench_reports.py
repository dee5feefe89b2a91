"""Benchmark: read every report of the corpus and score it against its truth.

For each typed report, scan and photo of ``tests/corpus`` (see its README paragraph):
``viewcalc.reading.read_report`` (a JPEG photo: ``ocr.ocr_image`` + ``read_pages``), then
:mod:`scoring` per item: right, misread, missed, spurious.  Prints per style (typed) or
resolution (scans) and in total, with the seconds per report (wall, and CPU of this process
and its finished children: a reader's worker, tesseract) and per page; then
grades a few typed reports end to end through the CLI in a fresh process each
(``viewcalc grade X.pdf --no-pdf --format json``).  Targets beside: typed ≥ 95 % read and 0
misread; scans at 200 dpi ≥ 85 % read and 0 misread; < 1 s per typed report (graded end to
end), < 5 s per scanned page.  Exit status 1 when a bar is missed.

    .venv/bin/python benchmarks/bench_reports.py                     # everything
    .venv/bin/python benchmarks/bench_reports.py --only typed --details
    .venv/bin/python benchmarks/bench_reports.py --only scan --match '0[1-3]-*-200dpi.pdf'  # a few
    PYTHONPATH=/work/wt-reader /work/wt-reader/.venv/bin/python benchmarks/bench_reports.py \\
        --corpus /work/wt-corpus/tests/corpus                        # another tree's reader
"""
from __future__ import annotations

import argparse
import fnmatch
import json
import resource
import statistics
import subprocess
import sys
import time
from pathlib import Path

DEFAULT_CORPUS = Path(__file__).resolve().parent.parent / "tests" / "corpus"
KINDS = ("typed", "shuffled", "scan", "photo")
CHOICES = KINDS + ("pile",)
BARS = {"typed": (0.95, "≥ 95 % read, 0 misread"),
        "scan-200dpi": (0.85, "≥ 85 % read, 0 misread, < 5 s per page")}
TYPED_SECONDS, SCAN_PAGE_SECONDS = 1.0, 5.0


def read(doc):
    """item → values read from one corpus document, and the number of pages."""
    from viewcalc.reading import read_pages, read_report
    if doc.path.suffix.lower() in (".jpg", ".jpeg", ".png"):
        from viewcalc.reading.ocr import ocr_image
        pages = ocr_image(doc.path)
        reading = read_pages(str(doc.path), pages)
    else:
        reading = read_report(doc.path)
    return reading.values(), len(reading.pages)


def cpu_seconds() -> float:
    """CPU time of this process and of its finished children (a reader's worker, tesseract)."""
    children = resource.getrusage(resource.RUSAGE_CHILDREN)
    return time.process_time() + children.ru_utime + children.ru_stime


def grade_end_to_end(paths, repeats: int) -> list[tuple[str, float, float, str]]:
    """(file, wall seconds, CPU seconds, outcome) of ``viewcalc grade FILE --no-pdf --format
    json``, each in a fresh process (imports included, as a teacher runs it); the least of
    ``repeats`` runs each, CPU with the process's PDF worker."""
    out = []
    for path in paths:
        times, cpus, outcome = [], [], ""
        for _ in range(repeats):
            t0, c0 = time.perf_counter(), resource.getrusage(resource.RUSAGE_CHILDREN)
            done = subprocess.run([sys.executable, "-m", "viewcalc", "grade", str(path),
                                   "--no-pdf", "--format", "json"], capture_output=True,
                                  text=True, timeout=120)
            times.append(time.perf_counter() - t0)
            c1 = resource.getrusage(resource.RUSAGE_CHILDREN)
            cpus.append(c1.ru_utime + c1.ru_stime - c0.ru_utime - c0.ru_stime)
            if done.returncode == 0:
                try:
                    graded = json.loads(done.stdout)
                    graded = graded[0] if isinstance(graded, list) else graded
                    outcome = f"{graded.get('score')}/{graded.get('max')}"
                except (ValueError, AttributeError, IndexError):
                    outcome = "ok (no JSON score)"
            else:
                outcome = f"exit {done.returncode}: {done.stderr.strip().splitlines()[-1:]}"
        out.append((path.name, min(times), min(cpus), outcome))
    return out


def pile(corpus: Path) -> bool:
    """Split ``scans/stapel.pdf`` per student (OCR side by side, ``reading.document.ocr_pages``;
    ``reading.pile.split_pile``) and print per page right / wrong / left unattributed against
    its truth, and how each page was attributed or why not; True when none is wrong."""
    from viewcalc.reading.document import ocr_pages
    from viewcalc.reading.pile import split_pile
    from viewcalc.table import read_table
    truth = json.loads((corpus / "scans" / "stapel.truth.json").read_text(encoding="utf-8"))
    t0, c0 = time.perf_counter(), cpu_seconds()
    pages = ocr_pages(corpus / "scans" / "stapel.pdf", list(range(len(truth["pages"]))))
    split = split_pile(pages, read_table(None))
    wall, cpu = time.perf_counter() - t0, cpu_seconds() - c0
    given = {p: r.student.nr for r in split.reports for p in r.pages}
    counts = {"right": 0, "wrong": 0, "unattributed": 0}
    wrong = []
    for page, owner in enumerate(truth["pages"]):
        got = given.get(page)
        if got == owner:
            counts["right"] += 1
        elif got is None:
            counts["unattributed"] += 1
        else:
            counts["wrong"] += 1
            wrong.append(f"page {page}: {got} (truth {owner})")
    how = {p: h for r in split.reports for p, h in zip(r.pages, r.how)} | {
        p: f"listed: {why}" for p, why in split.unattributed}
    print(f"\npile stapel.pdf, {len(truth['pages'])} pages (a listed page without an owner "
          f"counts as right): right {counts['right']}, wrong {counts['wrong']}, left "
          f"unattributed {counts['unattributed']} (target: 0 wrong); "
          f"{wall / len(truth['pages']):.2f} s/page wall, "
          f"{cpu / len(truth['pages']):.2f} CPU-s/page"
          + "".join(f"\n  {w}" for w in wrong)
          + "".join(f"\n  page {p} (truth {truth['pages'][p]}): {how[p][:150]}"
                    for p in sorted(how)))
    return counts["wrong"] == 0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--corpus", type=Path, default=DEFAULT_CORPUS, help="the corpus folder")
    ap.add_argument("--only", action="append", choices=CHOICES,
                    help="kinds to read (repeatable)")
    ap.add_argument("--match", metavar="GLOB",
                    help="only the documents whose file name matches GLOB (e.g. '*-200dpi*')")
    ap.add_argument("--details", action="store_true", help="list the items behind the counts")
    ap.add_argument("--grade-repeats", type=int, default=3,
                    help="runs per end-to-end grading (the best is printed); 0: none")
    args = ap.parse_args(argv)
    sys.path.insert(0, str(args.corpus))
    from scoring import Score, documents, score

    docs = [d for d in documents(args.corpus) if (not args.only or d.kind in args.only)
            and (not args.match or fnmatch.fnmatch(d.path.name, args.match))]
    groups: dict[str, dict] = {}
    failures = []
    for doc in docs:
        g = groups.setdefault(doc.group, {"kind": doc.kind, "score": Score(), "wall": [],
                                          "cpu": [], "pages": 0})
        t0, c0 = time.perf_counter(), cpu_seconds()
        try:
            values, pages = read(doc)
        except Exception as exc:  # a failed read counts as every item missed, and is listed
            values, pages = {}, 0
            failures.append(f"{doc.path.name}: {type(exc).__name__}: {exc}")
        g["wall"].append(time.perf_counter() - t0)
        g["cpu"].append(cpu_seconds() - c0)
        g["pages"] += pages
        doc_score = score(doc.truth["items"], values, doc.path.stem)
        g["score"].add(doc_score)
        print(f"{doc.path.name}: {doc_score.right}/{doc_score.truth_items} right, "
              f"{doc_score.misread} misread, {g['wall'][-1]:.1f} s", file=sys.stderr, flush=True)

    print(f"{'group':22} {'n':>3} {'items':>5} {'right':>5} {'misrd':>5} {'missed':>6} "
          f"{'spur':>5} {'read':>8} {'s/report':>9} {'cpu-s':>6} {'s/page':>8}")
    totals = {k: Score() for k in KINDS}
    wall_by_kind = {k: [] for k in KINDS}
    pages_by_kind = {k: 0 for k in KINDS}
    for name in sorted(groups, key=lambda n: (KINDS.index(groups[n]["kind"]), n)):
        g = groups[name]
        s = g["score"]
        totals[g["kind"]].add(s)
        wall_by_kind[g["kind"]].extend(g["wall"])
        pages_by_kind[g["kind"]] += g["pages"]
        per_page = sum(g["wall"]) / g["pages"] if g["pages"] else float("nan")
        print(f"{name:22} {len(g['wall']):3} {s.truth_items:5} {s.right:5} {s.misread:5} "
              f"{s.missed:6} {s.spurious:5} {100 * s.read_rate:7.1f}% "
              f"{statistics.mean(g['wall']):9.2f} {statistics.mean(g['cpu']):6.2f} "
              f"{per_page:8.2f}")
    print()
    ok = True
    for kind in KINDS:
        s = totals[kind]
        if not wall_by_kind[kind]:
            continue
        pages = pages_by_kind[kind]
        per_page = sum(wall_by_kind[kind]) / pages if pages else float("nan")
        print(f"total {kind:16} {len(wall_by_kind[kind]):3} {s.truth_items:5} {s.right:5} "
              f"{s.misread:5} {s.missed:6} {s.spurious:5} {100 * s.read_rate:7.1f}% "
              f"{statistics.mean(wall_by_kind[kind]):9.2f} {'':6} {per_page:8.2f}")
    for key, (bar, text) in BARS.items():
        s = totals["typed"] if key == "typed" else groups.get(key, {}).get("score")
        if s is None or not s.truth_items:
            continue
        met = s.read_rate >= bar and s.misread == 0
        if key == "scan-200dpi":
            g = groups[key]
            met = met and g["pages"] and sum(g["wall"]) / g["pages"] < SCAN_PAGE_SECONDS
        ok &= bool(met)
        print(f"target {key}: {text} -> {100 * s.read_rate:.1f} %, {s.misread} misread: "
              f"{'met' if met else 'NOT met'}")

    if args.grade_repeats and (not args.only or "typed" in args.only):
        sample = [d.path for d in docs if d.kind == "typed"][::8]
        print(f"\nviewcalc grade X.pdf --no-pdf --format json (a fresh process, best of "
              f"{args.grade_repeats}; target < {TYPED_SECONDS:g} s):")
        for name, seconds, cpu, outcome in grade_end_to_end(sample, args.grade_repeats):
            met = seconds < TYPED_SECONDS and not outcome.startswith("exit")
            ok &= met
            print(f"  {name:32} {seconds:6.2f} s  {cpu:5.2f} CPU-s  {outcome}")
    if args.only is None or "pile" in args.only:
        ok &= pile(args.corpus)
    if failures:
        print("\nnot read:")
        for f in failures:
            print("  " + f)
    if args.details:
        for kind in KINDS:
            for verdict in ("misread", "missed", "spurious"):
                items = totals[kind].details[verdict]
                if items:
                    print(f"\n{kind} {verdict} ({len(items)}): " + ", ".join(items))
    print("\n(2 cores, no GPU, Debian 12; under load from parallel work, times are noisy)")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
