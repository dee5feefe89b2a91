"""One report file read: a PDF's text layer, OCR for pages without one, then the layout.

:func:`read_report` is the only function here that touches files; what it
reads goes through the same pure layers whichever the source
(:func:`~.place.read_pages`).  Pages without a text layer (a scan inside a
PDF, a photo as JPEG/PNG) go to :mod:`.ocr` (tesseract), imported only when
such a page exists, so typed PDFs never need tesseract; an item read from OCR'd
words that tesseract was unsure of is withheld (``ocr.withhold_doubtful``).

A PDF's scanned pages are OCR'd side by side (:func:`ocr_pages`): a forked
process per page, as many at once as there are cores (``os.sched_getaffinity``),
each page's tesseract still on one thread, so on 2 idle cores a page's wall time
is about halved while its CPU time stays.  The last pages all start at once when
they are one more than the cores (:func:`may_start`): 3 pages on 2 cores take 1.5
pages' time instead of 2, no core idle beside the last page.  A stop signal
(Ctrl-C) ends the workers: each one's page unwinds (its tesseract killed, its
temporary directory removed) before the run exits.
"""
from __future__ import annotations

import os
import signal
from pathlib import Path

from ..interrupt import SIGNALS, Interrupted
from .model import ReportReading
from .pdf_layer import read_pdf
from .place import read_pages

IMAGE_SUFFIXES = (".jpg", ".jpeg", ".png", ".tif", ".tiff")


def read_report(path) -> ReportReading:
    """Every item a report shows, with page, box and evidence.

    Raises :class:`~.pdf_layer.PdfError` for a file that is no readable PDF,
    and lets :mod:`.ocr`'s ``OcrMissing`` (no tesseract: the CLI's exit 3) and
    ``OcrError`` through.
    """
    path = Path(path)
    if path.suffix.lower() in IMAGE_SUFFIXES:
        from .ocr import ocr_image, withhold_doubtful
        return withhold_doubtful(read_pages(str(path), ocr_image(path)))
    text = read_pdf(path)
    pages = list(text.pages)
    if not text.blank:
        return read_pages(str(path), pages)
    from .ocr import withhold_doubtful
    for page in ocr_pages(path, list(text.blank)):
        pages[page.number] = page
    return withhold_doubtful(read_pages(str(path), pages))


def cores() -> int:
    """The cores this process may run on."""
    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else \
        os.cpu_count() or 1


def ocr_pages(path, page_numbers, workers: int | None = None) -> list:
    """``ocr.ocr_pdf_pages(path, page_numbers)``, the pages OCR'd ``workers`` at a time
    (default: :func:`cores`; the last ones together, :func:`may_start`), each in a forked
    process of its own (nothing shared between them: no queue or lock a killed worker could
    leave held); the pages in the order asked.  The first ``OcrError``/``OcrMissing`` of a
    page ends the other workers and is raised."""
    from .ocr import OcrError, ocr_pdf_pages

    page_numbers = list(page_numbers)
    workers = min(workers or cores(), len(page_numbers))
    if workers <= 1:
        return ocr_pdf_pages(path, page_numbers)
    import multiprocessing
    from multiprocessing.connection import wait

    ctx = multiprocessing.get_context("fork")
    todo, running, done = list(page_numbers), {}, {}  # running: pipe's end → (process, page)
    try:
        while todo or running:
            while todo and may_start(len(running), len(todo), workers):
                receive, send = ctx.Pipe(duplex=False)
                worker = ctx.Process(target=_ocr_page, args=(str(path), todo[0], send),
                                     daemon=True)
                worker.start()
                send.close()
                running[receive] = (worker, todo.pop(0))
            for receive in wait(list(running)):
                worker, n = running.pop(receive)
                try:
                    kind, payload = receive.recv()
                except (EOFError, OSError):
                    kind, payload = "error", OcrError(
                        f"{path}, pagina (page) {n + 1}: de OCR stopte (the OCR worker died)")
                receive.close()
                worker.join()
                if kind == "error":
                    raise payload
                done[n] = payload
    finally:  # an error, or a stop signal here: SIGTERM, each page unwinds (_ocr_page)
        for worker, _ in running.values():
            worker.terminate()
        for receive, (worker, _) in running.items():
            worker.join()
            receive.close()
    return [done[n] for n in page_numbers]


def may_start(running: int, waiting: int, workers: int) -> bool:
    """Whether one more page may start beside ``running`` ones, ``waiting`` pages not started.

    Up to ``workers`` (the cores) at a time; and all of them once the pages left are one
    more than the cores: they share the cores to the end instead of one page running alone
    after the others (2 cores: the last 3 pages of a PDF run together).  One core is never
    shared: it would not end sooner."""
    return running < workers or (workers > 1 and running + waiting <= workers + 1)


def _ocr_page(path: str, number: int, send) -> None:
    """In a worker: OCR one page and send ``("ok", Page)`` or ``("error", exception)``.

    A stop signal (the parent's SIGTERM, Ctrl-C's SIGINT) raises :class:`Interrupted`
    in the page being read — ``subprocess.run`` kills its tesseract, the ``with`` blocks
    remove its temporary directories — and the worker ends quietly; further signals are
    ignored meanwhile (by this handler: a handler switched to ``SIG_IGN`` while a second
    signal is arriving makes Python print "Signal 15 ignored due to race condition")."""
    stopped = []

    def stop(signum, frame):
        if not stopped:
            stopped.append(signum)
            raise Interrupted(signum)

    for s in SIGNALS:
        signal.signal(s, stop)
    try:
        from .ocr import ocr_pdf_pages

        send.send(("ok", ocr_pdf_pages(path, [number])[0]))
    except Interrupted:
        pass
    except Exception as exc:  # noqa: BLE001 — OcrError, OcrMissing: raised in the parent
        send.send(("error", exc))
    finally:
        send.close()
        os._exit(0)
