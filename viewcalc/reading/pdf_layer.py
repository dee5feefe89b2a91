"""The words of a PDF's text layer, with their boxes, read by pdfplumber in a bounded worker.

Why pdfplumber (pdfminer.six) and not ``pdftotext -tsv``: the reader needs
each character's font size and baseline (a LaTeX subscript is a smaller glyph
on a lower baseline: ``M_{WC,VC}``, ``P_1^{VC}``), the bracket glyphs of a
typeset matrix (CMEX pieces) and the rules of the page (fraction bars, table
rules); ``pdftotext`` gives only words, and splits subscripts into words of
their own (``MW C,V C``).

:func:`read_pdf` checks the file (size, ``%PDF-`` header, a zip renamed
``.pdf``, empty), then parses it in a forked worker with an address-space
limit and a time limit, so a hostile file can neither hang nor exhaust the
caller.  Words are built from characters by :func:`words_from_chars` (pure):
characters of one size on one baseline with no gap form a run; a smaller run
that starts where a bigger one ends (or stacks on another script run) is its
sub- or superscript and joins its word; a stacked numerator and denominator
with a bar between them become one word ``a/b``.  A page whose text is upside
down (a ``/Rotate`` or a rotated content stream) is turned upright first.
"""
from __future__ import annotations

import math
import multiprocessing
import os
import resource
import stat
import time
from dataclasses import dataclass
from pathlib import Path

from .model import Box, Page, Word

MAX_BYTES = 50 * 1024 * 1024
MAX_PAGES = 200
TIME_LIMIT = 60.0               # seconds of wall time for one file's parse
MEMORY_LIMIT = 1536 * 2 ** 20   # bytes of address space for the worker


class PdfError(ValueError):
    """A PDF that cannot be read; ``str(e)`` names the file (and the page when one is to blame)."""


@dataclass(frozen=True)
class PdfText:
    """The pages of one PDF; ``blank`` lists the pages without a text layer (scans)."""

    pages: tuple[Page, ...]
    blank: tuple[int, ...]


class _Parse:
    """One file's parse in a forked worker, started at once; :meth:`result` waits for it."""

    def __init__(self, path: Path):
        ctx = multiprocessing.get_context("fork")
        self.path = path
        self._receive, send = ctx.Pipe(duplex=False)
        self._worker = ctx.Process(target=_worker, args=(str(path), send), daemon=True)
        self._started = time.monotonic()
        self._worker.start()
        send.close()

    def result(self) -> PdfText:
        path, receive = self.path, self._receive
        try:
            if not receive.poll(max(0.0, TIME_LIMIT - (time.monotonic() - self._started))):
                raise PdfError(f"{path}: lezen duurde langer dan {TIME_LIMIT:g} s "
                               "(reading timed out)")
            try:
                kind, payload = receive.recv()
            except (EOFError, OSError):
                raise PdfError(f"{path}: de PDF-lezer stopte (te veel geheugen?) "
                               "(the PDF parser died, out of memory?)") from None
        finally:
            if self._worker.is_alive():
                self._worker.kill()
            self._worker.join()
            receive.close()
        if kind == "error":
            raise PdfError(f"{path}: {payload}")
        return payload


#: A parse started by :func:`read_ahead`, by file name, until :func:`read_pdf` takes it.
_AHEAD: dict = {}


def read_ahead(paths) -> None:
    """Starts the parse of the first PDF among ``paths`` now, for :func:`read_pdf` to take
    later: a command calls this before its own imports (numpy, the grader), which the parse
    then overlaps on a second core.  Only a regular file that is no symbolic link and passes
    the checks of :func:`read_pdf`; anything else is left to it (and its messages)."""
    for name in paths:
        path = Path(name)
        if path.suffix.lower() != ".pdf":
            continue
        try:
            regular = stat.S_ISREG(os.lstat(path).st_mode)  # never open a FIFO or a link here
            if regular:
                _check_file(path)
        except (OSError, PdfError):
            regular = False
        if regular:
            _AHEAD[str(path)] = _Parse(path)
        return


def read_pdf(path: Path) -> PdfText:
    """The words of every page of ``path``; raises :class:`PdfError` (Dutch with English)."""
    path = Path(path)
    _check_file(path)
    parse = _AHEAD.pop(str(path), None)
    if parse is None:
        import pdfplumber  # noqa: F401  (once here: every later forked worker inherits it)
        parse = _Parse(path)
    return parse.result()


def _check_file(path: Path) -> None:
    try:
        size = path.stat().st_size
        with path.open("rb") as f:
            head = f.read(1024)
    except OSError as exc:
        raise PdfError(f"{path}: kan het bestand niet lezen (cannot read the file): "
                       f"{exc.strerror or exc}") from exc
    if size == 0:
        raise PdfError(f"{path}: leeg bestand (empty file)")
    if size > MAX_BYTES:
        raise PdfError(f"{path}: groter dan {MAX_BYTES // 2 ** 20} MB (larger than "
                       f"{MAX_BYTES // 2 ** 20} MB)")
    if head.startswith(b"PK\x03\x04"):
        raise PdfError(f"{path}: een zip-bestand (bv. .docx) met .pdf als naam, geen PDF "
                       "(a zip file, e.g. .docx, renamed .pdf)")
    if b"%PDF-" not in head:
        raise PdfError(f"{path}: geen PDF (not a PDF: no %PDF- header)")


def _worker(path: str, send) -> None:
    """In the forked child: limits on, parse, send ``("ok", PdfText)`` or ``("error", text)``."""
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_LIMIT, MEMORY_LIMIT))
    try:
        send.send(("ok", _parse(path)))
    except MemoryError:
        send.send(("error", "te veel geheugen nodig (needs too much memory)"))
    except _Refused as exc:
        send.send(("error", str(exc)))
    except Exception as exc:  # pdfminer raises many types for a damaged file
        send.send(("error", f"beschadigde PDF (damaged PDF): {type(exc).__name__}: "
                            f"{str(exc)[:160]}"))
    finally:
        send.close()
        os._exit(0)


class _Refused(Exception):
    pass


def _parse(path: str) -> PdfText:
    import pdfplumber
    from pdfminer.pdfdocument import PDFEncryptionError, PDFPasswordIncorrect

    try:
        pdf = pdfplumber.open(path)
    except Exception as exc:  # pdfplumber wraps pdfminer's errors in its own
        inner = exc.args[0] if exc.args and isinstance(exc.args[0], Exception) else exc
        if isinstance(inner, (PDFPasswordIncorrect, PDFEncryptionError)):
            raise _Refused("versleuteld (encrypted): geef de PDF zonder wachtwoord "
                           "(hand in the PDF without a password)") from exc
        raise
    with pdf:
        count = len(pdf.pages)
        if count == 0:
            raise _Refused("geen pagina's (no pages)")
        if count > MAX_PAGES:
            raise _Refused(f"{count} pagina's, meer dan {MAX_PAGES} (more than {MAX_PAGES} pages)")
        pages, blank = [], []
        for number, page in enumerate(pdf.pages):
            try:
                chars, edges = page.chars, page.lines + page.rects
                width, height = float(page.width), float(page.height)
            except Exception as exc:
                raise _Refused(f"pagina {number + 1}: beschadigd (page {number + 1}: damaged): "
                               f"{type(exc).__name__}") from exc
            chars, edges = _upright(chars, edges, width, height)
            chars = _with_font_extent(chars, _fonts_without_descent(page))
            words = words_from_chars(chars, number, _rules(edges, number))
            if not words:
                blank.append(number)
            pages.append(Page(number, width, height, tuple(words),
                              rules=tuple(_rules(edges, number))))
        return PdfText(tuple(pages), tuple(blank))


def _fonts_without_descent(page) -> dict[str, float]:
    """Font name → its descent in ems (negative) from its own TrueType program, for fonts whose
    descriptor declares none.

    pdfminer puts a glyph's box between ``descent`` and ``descent + size`` about its baseline,
    with the descriptor's ``/Descent``; LibreOffice writes 0 for every font, so a big bracket
    of a Math formula (OpenSymbol scaled to 64 pt) would end at its baseline while its ink
    goes a fifth of its size lower.  The embedded font's ``hhea`` table has the real descent.
    """
    from pdfminer.pdftypes import resolve1
    out = {}
    fonts = resolve1(resolve1(page.page_obj.resources or {}).get("Font")) or {}
    for ref in fonts.values():
        font = resolve1(ref)
        descriptor = resolve1(font.get("FontDescriptor")) or {}
        program, name = descriptor.get("FontFile2"), resolve1(font.get("BaseFont"))
        if program is None or name is None or resolve1(descriptor.get("Descent", 0)) != 0:
            continue
        descent = _truetype_descent(resolve1(program).get_data())
        if descent:
            out[getattr(name, "name", str(name))] = descent
    return out


def _truetype_descent(data: bytes) -> float | None:
    """``hhea.descender / head.unitsPerEm`` of a TrueType font program (None if unreadable)."""
    import struct
    try:
        count = struct.unpack_from(">H", data, 4)[0]
        tables = {data[12 + 16 * k:16 + 16 * k]: struct.unpack_from(">I", data, 20 + 16 * k)[0]
                  for k in range(count)}
        units = struct.unpack_from(">H", data, tables[b"head"] + 18)[0]
        descender = struct.unpack_from(">h", data, tables[b"hhea"] + 6)[0]
    except (struct.error, KeyError):
        return None
    return descender / units if units and descender < 0 else None


def _with_font_extent(chars, descents: dict) -> list[dict]:
    """Bracket characters of such fonts carry their font's descent (``font_descent``, ems)."""
    return [dict(c, font_descent=descents[c.get("fontname")])
            if c["text"] in _BRACKETS and c.get("fontname") in descents else c for c in chars]


_BRACKETS = "[](){}|"


def _rules(edges, number: int) -> list[Box]:
    """Thin lines and rectangles (fraction bars, table rules) as boxes."""
    out = []
    for e in edges:
        x0, x1, top, bottom = float(e["x0"]), float(e["x1"]), float(e["top"]), float(e["bottom"])
        if min(x1 - x0, bottom - top) <= 2.0:
            out.append(Box(number, x0, top, max(x1, x0 + 0.01), max(bottom, top + 0.01)))
    return out


def _upright(chars, edges, width: float, height: float):
    """Characters (and edges) turned so that most of the text reads upright (0° or 180°)."""
    chars = [c for c in chars if c.get("matrix")]
    flipped = sum(1 for c in chars if c["matrix"][0] < 0 and abs(c["matrix"][1]) < 1e-6)
    if flipped * 2 <= len(chars):
        return [dict(c, baseline=height - c["matrix"][5]) for c in chars
                if c["matrix"][0] > 0 and abs(c["matrix"][1]) < 1e-6], edges

    def turn(o, **extra):
        return dict(o, x0=width - o["x1"], x1=width - o["x0"], top=height - o["bottom"],
                    bottom=height - o["top"], **extra)
    return ([turn(c, baseline=c["matrix"][5]) for c in chars
             if c["matrix"][0] < 0 and abs(c["matrix"][1]) < 1e-6],
            [turn(e) for e in edges])


# ---------------------------------------------------------------- characters → words
_GAP = 0.12        # a gap wider than this × the font size ends a word
_BIG = 1.15        # a script's host is at least this much bigger


@dataclass
class _Run:
    text: str
    x0: float
    top: float
    x1: float
    bottom: float
    size: float
    baseline: float
    scripts: list

    def box(self, page: int) -> Box:
        return Box(page, self.x0, self.top, self.x1, self.bottom)


def _is_delimiter(c: dict, body: float) -> bool:
    """A big bracket or a piece of one (TeX's CMEX, private-use code points, a ``[`` taller than
    the body text ``body``)."""
    code = ord(c["text"][0]) if c["text"] else 0
    if c["text"] == "√":  # a display radical is a CMEX glyph, but part of its number
        return False
    return 0xE000 <= code <= 0xF8FF or "CMEX" in c.get("fontname", "") or \
        0x239B <= code <= 0x23AE or c["text"] in _BRACKETS and c["bottom"] - c["top"] > 1.4 * body


def _delimiter_box(c: dict, page: int) -> Box:
    """A bracket's box; one size high from its font's own descent below the baseline, where
    the PDF declares none (:func:`_fonts_without_descent`)."""
    if "font_descent" not in c:
        return Box(page, float(c["x0"]), float(c["top"]), float(c["x1"]), float(c["bottom"]))
    bottom = c["baseline"] - c["font_descent"] * float(c["size"])
    return Box(page, float(c["x0"]), bottom - float(c["size"]), float(c["x1"]), bottom)


def words_from_chars(chars, page: int, rules=()) -> list[Word]:
    """Words of one page from pdfplumber characters (with ``baseline``); pure.

    Bracket pieces become one-character words of their own; sub- and
    superscripts join their host (``M`` + ``WC,VC`` → ``"MWC,VC"``,
    ``P`` + ``1`` + ``VC`` → ``"P1VC"``); a stacked fraction becomes ``"a/b"``.
    """
    heights = sorted(c["bottom"] - c["top"] for c in chars)
    body = heights[len(heights) // 2] if heights else 0.0
    delimiters = [c for c in chars if _is_delimiter(c, body)]
    text_chars = [c for c in chars if not _is_delimiter(c, body) and c["text"].strip() != ""]
    spaces = [c for c in chars if c["text"].strip() == ""]
    runs = _runs(text_chars, spaces)
    runs = _fractions(runs, rules)
    words = _attach_scripts(runs)
    out = [Word(r.box(page), r.text) for r in words]
    out += [Word(_delimiter_box(c, page), c["text"]) for c in delimiters]
    out.sort(key=lambda w: (round(w.box.top), w.box.x0))
    return out


def _runs(chars, spaces) -> list[_Run]:
    """Characters of one size on one baseline, touching, as runs (√ takes its radicand's line)."""
    chars = sorted(chars, key=lambda c: (c["x0"], c["top"]))
    lines: list[list[dict]] = []   # each: chars of one (size, baseline)
    # lines by the whole point of their last character's baseline: a character looks only at
    # the lines it could join (baselines within 0.2 × its size), still the first one made
    ending: dict[int, set[int]] = {}
    for c in chars:
        size = float(c["size"]) or (c["bottom"] - c["top"])
        base = c["baseline"]
        if c["text"] == "√":  # the radical hangs above: it belongs to what follows it
            nxt = next((d for d in chars if -0.5 <= d["x0"] - c["x1"] < 1.0 and d["text"] != "√"
                        and abs(float(d["size"]) - size) < 0.3
                        and abs(d["top"] - c["top"]) < 1.5 * size), None)
            base = nxt["baseline"] if nxt else base
        reach = (base - 0.2 * size, base + 0.2 * size)
        keys = range(math.floor(reach[0]), math.floor(reach[1]) + 1) \
            if all(map(math.isfinite, reach)) else ending  # a hostile file's inf: every line
        near = sorted({i for k in (*keys, None) for i in ending.get(k, ())})
        for i in near:
            line = lines[i]
            last = line[-1]
            gap = (0.35 if c["text"] == "√" else _GAP) * size  # display maths: 2 √5
            if abs(last["_size"] - size) < 0.3 and abs(last["_base"] - base) < 0.2 * size \
                    and -0.35 * size < c["x0"] - last["x1"] < gap \
                    and not any(last["x1"] - 0.2 <= s["x0"] and s["x1"] <= c["x0"] + 0.2 and
                                s["top"] < c["bottom"] and s["bottom"] > c["top"]
                                for s in spaces):
                ending[_whole(last["_base"])].discard(i)
                line.append(dict(c, _size=size, _base=base))
                break
        else:
            i = len(lines)
            lines.append([dict(c, _size=size, _base=base)])
        ending.setdefault(_whole(base), set()).add(i)
    return [_Run("".join(c["text"] for c in line), min(c["x0"] for c in line),
                 min(c["top"] for c in line), max(c["x1"] for c in line),
                 max(c["bottom"] for c in line), line[0]["_size"], line[0]["_base"], [])
            for line in lines]


def _whole(base: float) -> int | None:
    """A baseline's whole point, the key of :func:`_runs`'s lines (``None``: not finite)."""
    return math.floor(base) if math.isfinite(base) else None


def _numeric(text: str) -> bool:
    return bool(text) and all(ch.isdigit() or ch in ".,√" for ch in text) and \
        any(ch.isdigit() for ch in text)


def _fractions(runs: list[_Run], rules) -> list[_Run]:
    """A numeric run over a numeric run, centred, a bar between: one run ``num/den`` (+ sign)."""
    out = list(runs)
    for bar in rules:
        if bar.bottom - bar.top > 1.5 or bar.x1 - bar.x0 < 2:
            continue
        # by baselines: a radical's tall glyph makes a run's top useless here
        within = [r for r in out if _numeric(r.text) and r.x0 >= bar.x0 - 1 and r.x1 <= bar.x1 + 1]
        over = [r for r in within if 0 <= bar.top - r.baseline < 0.5 * r.size]
        under = [r for r in within if -0.2 * r.size <= r.baseline - 0.7 * r.size - bar.bottom
                 < 0.4 * r.size]
        if len(over) != 1 or len(under) != 1:
            continue
        num, den = over[0], under[0]
        widest = max(num.x1, den.x1) - min(num.x0, den.x0)
        if not widest - 1 <= bar.x1 - bar.x0 <= widest + 0.8 * num.size:
            continue  # a table's rule between two cells, not a fraction bar
        merged = _Run(f"{num.text}/{den.text}", min(num.x0, den.x0, bar.x0), num.top,
                      max(num.x1, den.x1, bar.x1), den.bottom, max(num.size, den.size),
                      (bar.top + bar.bottom) / 2, [])
        sign = [r for r in out if r.text in ("−", "-", "+")
                and 0 <= merged.x0 - r.x1 < 0.4 * r.size
                and merged.top < (r.top + r.bottom) / 2 < merged.bottom]
        out = [r for r in out if r is not num and r is not den]
        if len(sign) == 1:
            out.remove(sign[0])
            merged.text, merged.x0 = sign[0].text + merged.text, sign[0].x0
            merged.top = min(merged.top, sign[0].top)
        out.append(merged)
    return out


def _attach_scripts(runs: list[_Run]) -> list[_Run]:
    """Smaller runs that start where a bigger run ends (or continue one of its scripts) join it.

    The text reads host, subscripts, superscripts: ``P`` ``1`` ``VC`` → ``"P1VC"``.
    """
    runs = sorted(runs, key=lambda r: (r.x0, r.top))
    hosts: list[tuple[_Run, float]] = []   # (run, x1 of its own text)
    for r in runs:
        host = None
        # the host whose baseline is nearest (a table's next row holds a P too), among those
        # big enough and high enough: the others are passed over before the sort is needed
        able = [(h, own_x1) for h, own_x1 in hosts
                if h.size >= _BIG * r.size and "/" not in h.text
                and h.top - 0.6 * h.size < r.baseline < h.bottom + 0.5 * r.size]
        for h, own_x1 in sorted(able, key=lambda h: abs(h[0].baseline - r.baseline)):
            starts_here = -0.5 < r.x0 - own_x1 < 0.25 * h.size
            goes_on = any(abs(s.baseline - r.baseline) < 0.2 * r.size
                          and -0.35 * r.size < r.x0 - s.x1 < 0.35 * r.size
                          or s.size >= _BIG * r.size and -0.5 < r.x0 - s.x1 < 0.25 * s.size
                          for s in h.scripts)
            if starts_here or goes_on:
                host = h
                break
        if host is None:
            hosts.append((r, r.x1))
            continue
        host.scripts.append(r)
        host.x1, host.top = max(host.x1, r.x1), min(host.top, r.top)
        host.bottom = max(host.bottom, r.bottom)
    out = []
    for h, _ in hosts:
        if h.scripts:
            h.text += "".join(s.text for s in sorted(
                h.scripts, key=lambda s: (s.baseline <= h.baseline, s.x0)))
        out.append(h)
    return out
