"""Makes the PDFs: one worked solution per student and the teacher's answer key.

The steps overlap so that the run costs little more than LaTeX itself:

1. the GL process (:class:`~viewcalc.sheets.pictures.PictureWorker`) starts
   first (the command line starts it before it reads the table), runs the referee's probes
   (every student against real OpenGL, for the sheets' stamp:
   :func:`viewcalc.referee.verdicts`), then draws every student's
   pictures, one student after the other;
2. meanwhile the exact solutions are computed (:func:`viewcalc.solution.solve`);
3. one thread renders the documents (jinja2), the answer key first (it needs no
   pictures); ``jobs`` threads compile them, each sheet as soon as its text and
   pictures exist; pdflatex runs once per document, each in its own temporary
   directory (:mod:`viewcalc.latex`);
4. each finished PDF is moved into ``out_dir`` atomically.

A student whose sheet fails is reported with LaTeX's error lines; the others
are still made.
"""
from __future__ import annotations

import os
import shutil
import sys
import traceback
from concurrent.futures import ThreadPoolExecutor, as_completed
from dataclasses import dataclass, field
from pathlib import Path

from ..files import OutputError, file_stem
from ..glcontext import ContextError
from ..neutralise import visible
from .. import referee
from ..solution import solve
from .. import latex
from ..latex import workdirs
from . import content, geometry
from .pictures import PictureWorker

KEY_STEM = "antwoordsleutel"


@dataclass(frozen=True)
class Failure:
    """One document that could not be made: who, and the lines that say why."""

    label: str
    lines: tuple


@dataclass
class BuildResult:
    written: list = field(default_factory=list)
    failures: list = field(default_factory=list)

    @property
    def ok(self) -> bool:
        return not self.failures


def default_jobs() -> int:
    """One pdflatex more than the cores this process may use: while a run starts up or
    its PDF is copied, the extra one keeps the cores busy (measured: 3.7 s instead of 3.8
    for the class on 2 cores, where bare pdflatex gains nothing)."""
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
    return cores + 1


def _compile(workdir: Path, stem: str, tex: str, out_dir: Path, keep_tex: Path | None,
             label: str, ready=None) -> Path | Failure:
    if keep_tex is not None:  # the whole document, as a plain pdflatex run compiles it
        kept = keep_tex / stem
        kept.mkdir(parents=True, exist_ok=True)
        (kept / f"{stem}.tex").write_text(tex, encoding="utf-8")
        for f in workdir.glob("*.png"):
            shutil.copy2(f, kept / f.name)
    result = latex.compile_pdf(tex, out_dir / f"{stem}.pdf", workdir, ready=ready)
    return result.pdf if result.ok else Failure(label, result.log_lines)


def build(students, out_dir, *, lang: str = "nl", convention: str = "opengl",
          jobs: int | None = None, key: bool = True, keep_tex=None,
          progress: bool = False, worker: PictureWorker | None = None) -> BuildResult:
    """Sheets for ``students`` (and the answer key when ``key``) into ``out_dir``.

    ``worker``: a :class:`PictureWorker` the caller started early (it is closed
    here); by default one is started now.

    Raises :class:`~viewcalc.latex.LatexMissing` or
    :class:`~viewcalc.glcontext.ContextError` when pdflatex or OpenGL is missing,
    :class:`~viewcalc.files.OutputError` when a PDF cannot be written (a full disk);
    every other problem is a :class:`Failure` of one document in the result.
    """
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    keep_tex = Path(keep_tex) if keep_tex is not None else None
    result = BuildResult()
    workdirs.sweep()  # what killed runs left behind
    with workdirs.fresh("sheets") as root:
        stems = {s.nr: file_stem(s.nr, s.naam) for s in students}
        dirs = {nr: Path(root, stem) for nr, stem in stems.items()}
        for d in dirs.values():
            d.mkdir()
        worker = worker or PictureWorker()
        worker.send(geometry.request([geometry.job(s.nr, str(dirs[s.nr]), s) for s in students],
                                     referee.probes_of(students)))
        from ..latex import templates  # only now jinja2: the GL worker starts 0.05 s sooner
        with worker, ThreadPoolExecutor(1) as writer, \
                ThreadPoolExecutor(max_workers=jobs or default_jobs()) as pool:
            try:
                solutions = [solve(s, convention, exact=True) for s in students]
                # one thread renders the documents, in order, ahead of LaTeX: a lane goes
                # straight from one pdflatex to the next
                if key:
                    key_tex = writer.submit(lambda: templates.render(
                        "key.tex.j2", content.key_context(solutions, lang)))
                verified = writer.submit(lambda: referee.verdicts(students, worker.readings()))
                sheet_tex = {sol.student.nr: writer.submit(
                    lambda sol=sol: templates.render("sheet.tex.j2", content.sheet_context(
                        sol, lang, verified.result()[sol.student.nr])))
                    for sol in solutions}

                def sheet(sol):
                    st = sol.student
                    tex = sheet_tex[st.nr].result()
                    worker.wait(st.nr)
                    return _compile(dirs[st.nr], stems[st.nr], tex, out_dir, keep_tex, st.label)

                def answer_key():
                    key_dir = Path(root, KEY_STEM)
                    key_dir.mkdir()
                    # compiled at once, published only once GL has answered
                    return _compile(key_dir, KEY_STEM, key_tex.result(), out_dir, keep_tex,
                                    KEY_STEM, ready=worker.readings)

                futures = {}
                if key:
                    futures[pool.submit(answer_key)] = KEY_STEM
                for sol in solutions:
                    futures[pool.submit(sheet, sol)] = sol.student.label
                done = as_completed(futures)
                if progress:  # tqdm only then: even disabled it makes a multiprocessing lock
                    from tqdm import tqdm

                    done = tqdm(done, total=len(futures), unit="pdf", desc="viewcalc sheets",
                                file=sys.stderr)
                for future in done:
                    try:
                        outcome = future.result()
                    except (latex.LatexMissing, ContextError, OutputError):
                        raise
                    except Exception as exc:  # a bug for one student must not stop the others
                        outcome = Failure(futures[future], tuple(
                            traceback.format_exception_only(type(exc), exc)))
                    if isinstance(outcome, Failure):
                        result.failures.append(outcome)
                    else:
                        result.written.append(outcome)
            except BaseException as exc:
                # stop now: the queued documents are cancelled; on an interrupt (not an
                # Exception) also the running pdflatex and the GL worker
                writer.shutdown(wait=False, cancel_futures=True)
                pool.shutdown(wait=False, cancel_futures=True)
                if not isinstance(exc, Exception):
                    latex.stop()
                    worker.kill()
                raise
    result.written.sort()
    result.failures.sort(key=lambda f: f.label)
    return result


def report(result: BuildResult, stream) -> None:
    """Each failure with its LaTeX lines, for stderr."""
    for failure in result.failures:
        print(f"viewcalc: {visible(failure.label)}: mislukt (failed):", file=stream)
        for line in failure.lines:
            print(f"    {visible(line.rstrip())}", file=stream)
