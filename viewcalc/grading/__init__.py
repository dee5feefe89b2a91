"""Grading what students hand in (issue 5): answer forms, class sheets, typed reports.

- :mod:`.numbers_text`, :mod:`.safe_load`: reading untrusted numbers and files, bounded;
- :mod:`.submission`, :mod:`.form`: forms and class sheets in and out, drafts from a
  report read by :mod:`viewcalc.reading`;
- :mod:`.items`, :mod:`.compare`, :mod:`.followthrough`, :mod:`.diagnose`,
  :mod:`.score`, :mod:`.grade`: the pure grading;
- :mod:`.report`, :mod:`.texts`: feedback (Markdown, LaTeX, JSON, class CSV) in Dutch and English;
- :mod:`.batch`, :mod:`.commands`: files and the ``form``/``grade`` subcommands.
"""
