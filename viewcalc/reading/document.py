"""One report file read: a PDF's text layer, OCR for pages without one, then the layout.

:func:`read_report` is the only function here that touches files; what it
reads goes through the same pure layers whichever the source
(:func:`~.place.read_pages`).  Pages without a text layer (a scan inside a
PDF, a photo as JPEG/PNG) go to :mod:`.ocr` (tesseract), imported only when
such a page exists, so typed PDFs never need tesseract; an item read from OCR'd
words that tesseract was unsure of is withheld (``ocr.withhold_doubtful``).

A PDF's scanned pages are OCR'd side by side (:func:`ocr_pages`): one worker
process per core (``os.sched_getaffinity``), each page's tesseract still on one
thread, so a page's wall time is about halved on 2 cores while its CPU time
stays.  A stop signal (Ctrl-C) ends the workers: each one's page unwinds (its
tesseract killed, its temporary directory removed) before the run exits.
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
    """``ocr.ocr_pdf_pages(path, page_numbers)``, the pages OCR'd ``workers`` at a time (default:
    :func:`cores`) in forked worker processes; the pages in the order asked.  The first
    ``OcrError``/``OcrMissing`` of a page ends the other workers and is raised."""
    from .ocr import ocr_pdf_pages

    page_numbers = list(page_numbers)
    workers = min(workers or cores(), len(page_numbers))
    if workers <= 1:
        return ocr_pdf_pages(path, page_numbers)
    import multiprocessing

    with multiprocessing.get_context("fork").Pool(workers, initializer=_worker_signals) as pool:
        # leaving the block terminates the pool: on an error or a stop signal here, each
        # worker is sent SIGTERM and its page unwinds (_worker_signals); then they are joined
        return pool.map(_ocr_page, [(str(path), n) for n in page_numbers], chunksize=1)


_busy = False  # in a worker: a page is being read


def _worker_signals() -> None:
    """In a worker: a stop signal (the pool's SIGTERM, Ctrl-C's SIGINT) unwinds the page being
    read — ``subprocess.run`` kills its tesseract, the ``with`` blocks remove its temporary
    directories — and the worker ends quietly; further signals are ignored meanwhile."""
    def stop(signum, frame):
        for s in SIGNALS:
            signal.signal(s, signal.SIG_IGN)
        if _busy:
            raise Interrupted(signum)
        os._exit(128 + signum)

    for s in SIGNALS:
        signal.signal(s, stop)


def _ocr_page(job):
    from .ocr import ocr_pdf_pages

    global _busy
    path, n = job
    _busy = True
    try:
        return ocr_pdf_pages(path, [n])[0]
    except Interrupted as stopped:
        os._exit(stopped.exit_status)  # unwound: no traceback from the pool's worker loop
    finally:
        _busy = False
