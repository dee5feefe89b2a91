"""Reading students' reports: typed PDFs and scanned paper, into items with their boxes.

Layers (``shared/READING.md``), one module each:

- :mod:`.model` — the shared types: :class:`~.model.Word`, :class:`~.model.Page`,
  :class:`~.model.Reading`, :class:`~.model.ReportReading`;
- the page sources: a PDF's text layer, and OCR (tesseract) for pages without one;
- grids from the words' geometry, labels from the words alone, items from both
  (never from the expected answer);
- the annotated copy of a report (``NN-Naam.nagekeken.pdf``).
"""
