"""One report file read: a PDF's text layer, OCR for pages without one, then the layout.

:func:`read_report` is the only function here that touches files; what it
reads goes through the same pure layers whichever the source
(:func:`~.place.read_pages`).  Pages without a text layer (a scan inside a
PDF, a photo as JPEG/PNG) go to :mod:`.ocr` (tesseract), imported only when
such a page exists, so typed PDFs never need tesseract; an item read from OCR'd
words that tesseract was unsure of is withheld (``ocr.withhold_doubtful``).
"""
from __future__ import annotations

from pathlib import Path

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
    from .ocr import ocr_pdf_pages, withhold_doubtful
    for page in ocr_pdf_pages(path, list(text.blank)):
        pages[page.number] = page
    return withhold_doubtful(read_pages(str(path), pages))
