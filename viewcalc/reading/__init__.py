"""Reading students' reports: typed PDFs and scanned paper, into items with their boxes.

Layers (``shared/READING.md``), one module each:

- :mod:`.model` — the shared types: :class:`~.model.Word`, :class:`~.model.Page`,
  :class:`~.model.Reading`, :class:`~.model.ReportReading`;
- the page sources: a PDF's text layer (:mod:`.pdf_layer`), and OCR
  (:mod:`.ocr`, tesseract) for pages without one;
- :mod:`.layout` — lines, tuples and grids from the words' geometry;
- :mod:`.labels` — what a label names, from its words (the label table as data);
- :mod:`.place` — items from structures and labels by position (never from
  the expected answer): :func:`read_pages`;
- :mod:`.document` — one file: :func:`read_report`;
- :mod:`.identify` — whose report: :func:`identify_student`;
- the annotated copy of a report (``NN-Naam.nagekeken.pdf``).
"""
__all__ = ["read_report", "read_pages", "identify_student"]


def __getattr__(name: str):
    """The layers load on first use, not with the package: ``viewcalc grade`` starts a
    report's parse (:func:`.pdf_layer.read_ahead`) before numpy and the grader are imported."""
    if name == "read_report":
        from .document import read_report
        return read_report
    if name == "identify_student":
        from .identify import identify_student
        return identify_student
    if name == "read_pages":
        from .place import read_pages
        return read_pages
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
