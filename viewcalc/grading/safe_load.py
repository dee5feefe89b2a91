"""Reading untrusted YAML and JSON with bounds: size, nesting depth, node count, no aliases.

A submission is written by a student, so its file is treated as hostile:

- the file may be at most :data:`MAX_BYTES` long;
- YAML goes through libyaml's parser (C) and PyYAML's safe composer and
  constructor (no Python objects), extended to refuse aliases (``*ref``; the
  "billion laughs" bomb and ``<<`` merges are built from them), nesting deeper
  than :data:`MAX_DEPTH` and more than :data:`MAX_NODES` nodes;
- YAML and JSON numbers stay text (``"0.5571"``, ``"1e999999"``), so the one
  bounded number parser (:mod:`.numbers_text`) decides what a number is; JSON's
  ``NaN``/``Infinity`` are refused;
- only a regular file is opened, never through a symbolic link (a student's zip may
  hold a link to ``~/.ssh/id_rsa``), never a FIFO or a device (opened non-blocking, so a
  FIFO cannot make it wait);
- a key given twice (the last would silently win) is refused, naming the key;
- a text with a control character (NUL, ESC, DEL, form feed …), a lone surrogate or a
  noncharacter (U+FFFE), typed or escaped (``"\\ud800"``), is refused, naming the field.

Every refusal is a :class:`LoadError` with a message in Dutch and English.
"""
from __future__ import annotations

import errno
import json
import os
import stat
from pathlib import Path

import yaml
from yaml.composer import Composer
from yaml.constructor import SafeConstructor
from yaml.resolver import Resolver

try:
    from yaml.cyaml import CParser as _EventParser
except ImportError:  # a PyYAML built without libyaml: its pure-Python scanner, slower, the same
    from yaml.parser import Parser
    from yaml.reader import Reader
    from yaml.scanner import Scanner

    class _EventParser(Reader, Scanner, Parser):
        def __init__(self, stream):
            Reader.__init__(self, stream)
            Scanner.__init__(self)
            Parser.__init__(self)

from ..neutralise import odd_character, visible

MAX_BYTES = 256 * 1024   # a filled-in form is about 4 kB
MAX_DEPTH = 8            # form → points → P1 → NC → list: 5 levels
MAX_NODES = 5000         # a full form has about 250 nodes


class LoadError(ValueError):
    """A file that is refused before any grading; ``str(e)`` names the file."""

    def __init__(self, source: str, message: str):
        self.source, self.message = source, message
        super().__init__(f"{source}: {message}")


_TOO_DEEP = f"dieper genest dan {MAX_DEPTH} niveaus (nested deeper than {MAX_DEPTH} levels)"
#: libyaml's scanner, reading ahead, stops deep flow nesting (``[[[…``) before the composer
#: sees it
_LIBYAML_TOO_DEEP = "exceeded maximum nesting depth"


class _BoundedLoader(_EventParser, Composer, SafeConstructor, Resolver):
    """A safe loader without aliases, with a depth and a node budget; scalars stay text.

    libyaml scans and parses (PyYAML's pure-Python scanner took some 40 ms a form, most
    of grading a class); the nodes are composed here from its events, by PyYAML's
    composer with the checks below — libyaml's own composer would take aliases and any
    depth before a check could see them.
    """

    get_single_node = Composer.get_single_node
    get_node = Composer.get_node
    check_node = Composer.check_node

    def __init__(self, stream):
        _EventParser.__init__(self, stream)
        Composer.__init__(self)
        SafeConstructor.__init__(self)
        Resolver.__init__(self)
        self._depth = 0
        self._nodes = 0

    def compose_node(self, parent, index):
        if self.check_event(yaml.AliasEvent):
            event = self.peek_event()
            raise yaml.YAMLError(
                f"regel {event.start_mark.line + 1}: verwijzingen (aliassen '*{event.anchor}') "
                "zijn niet toegestaan (aliases are not allowed)")
        self._nodes += 1
        if self._nodes > MAX_NODES:
            raise yaml.YAMLError(f"meer dan {MAX_NODES} elementen (more than {MAX_NODES} nodes)")
        self._depth += 1
        try:
            if self._depth > MAX_DEPTH:
                raise yaml.YAMLError(_TOO_DEEP)
            return super().compose_node(parent, index)
        finally:
            self._depth -= 1

    def construct_mapping(self, node, deep=False):
        seen = set()
        for key_node, _ in node.value:
            key = self.construct_object(key_node, deep=True)
            if not isinstance(key, str):
                continue  # an unhashable key is refused by SafeConstructor itself
            if key in seen:
                raise yaml.YAMLError(f"regel {key_node.start_mark.line + 1}: dubbele sleutel "
                                     f"'{visible(key)}' (duplicate key)")
            seen.add(key)
        return super().construct_mapping(node, deep)


def _scalar_text(loader, node):
    return loader.construct_scalar(node)


for _tag in ("tag:yaml.org,2002:int", "tag:yaml.org,2002:float",
             "tag:yaml.org,2002:timestamp"):
    _BoundedLoader.add_constructor(_tag, _scalar_text)


_KINDS = ((stat.S_ISDIR, "een map (a directory)"), (stat.S_ISFIFO, "een FIFO (a FIFO)"),
          (stat.S_ISCHR, "een apparaat (a device)"), (stat.S_ISBLK, "een apparaat (a device)"),
          (stat.S_ISSOCK, "een socket (a socket)"))


def open_regular(path: Path):
    """``path`` opened for reading (binary) when it is a regular file and no symbolic link;
    a FIFO or a device is refused at once, without waiting on it."""
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NOFOLLOW | os.O_NONBLOCK | os.O_CLOEXEC)
    except OSError as exc:
        if exc.errno == errno.ELOOP:
            raise LoadError(str(path), "een symbolische koppeling, niet gevolgd "
                                       "(a symbolic link, not followed)") from None
        raise LoadError(str(path), f"kan het bestand niet lezen (cannot read the file): "
                                   f"{exc.strerror or exc}") from exc
    fh = os.fdopen(fd, "rb")
    mode = os.fstat(fd).st_mode
    if not stat.S_ISREG(mode):
        fh.close()
        kind = next((what for test, what in _KINDS if test(mode)), "?")
        raise LoadError(str(path), f"geen gewoon bestand maar {kind} (not a regular file)")
    return fh


def read_bounded(path: Path, limit: int = MAX_BYTES) -> str:
    """The text (UTF-8, BOM dropped) of a regular file that is no symbolic link, refused
    above ``limit`` bytes."""
    with open_regular(path) as fh:
        try:
            raw = fh.read(limit + 1)
        except OSError as exc:
            raise LoadError(str(path), f"kan het bestand niet lezen (cannot read the file): "
                                       f"{exc.strerror or exc}") from exc
    if len(raw) > limit:
        raise LoadError(str(path), f"bestand groter dan {limit // 1024} kB "
                                   f"(file larger than {limit // 1024} kB)")
    try:
        return raw.decode("utf-8").lstrip("\ufeff")
    except UnicodeDecodeError as exc:
        raise LoadError(str(path), f"geen UTF-8-tekst (not UTF-8 text): byte {exc.start}") from exc


def load_yaml(text: str, source: str):
    """One YAML document, bounded as described above."""
    if len(text) > MAX_BYTES:
        raise LoadError(source, f"tekst groter dan {MAX_BYTES // 1024} kB (text too large)")
    check_characters(text, source)
    loader = _BoundedLoader(text)
    try:
        data = loader.get_single_data()
    except yaml.YAMLError as exc:
        raise LoadError(source, f"ongeldige YAML (invalid YAML): {_yaml_message(exc)}") from exc
    finally:
        loader.dispose()
    return _plain_text(data, source)


def check_characters(text: str, source: str) -> None:
    """Refuses a text that holds an :func:`~viewcalc.neutralise.odd_character` as typed,
    naming its line (YAML's reader would fail with a traceback of its own)."""
    odd = odd_character(text)
    if odd is not None:
        line = text.count("\n", 0, text.index(odd)) + 1
        raise LoadError(source, f"regel {line}: teken {visible(odd)} is niet toegestaan "
                                f"(line {line}: character not allowed)")


def _plain_text(data, source: str, where: str = ""):
    """``data`` unchanged when no key or text in it holds an
    :func:`~viewcalc.neutralise.odd_character`; else the field is named."""
    if isinstance(data, dict):
        for key, value in data.items():
            field = f"{where}.{key}" if where else str(key)
            _plain_text(key, source, field)
            _plain_text(value, source, field)
    elif isinstance(data, list):
        for i, value in enumerate(data):
            _plain_text(value, source, f"{where}[{i + 1}]")
    elif isinstance(data, str) and (odd := odd_character(data)) is not None:
        raise LoadError(source, f"veld '{visible(where)}': teken {visible(odd)} is niet "
                                f"toegestaan (character not allowed)")
    return data


def _yaml_message(exc: yaml.YAMLError) -> str:
    if isinstance(exc, yaml.MarkedYAMLError) and exc.problem == _LIBYAML_TOO_DEEP:
        return _TOO_DEEP
    if isinstance(exc, yaml.MarkedYAMLError) and exc.problem:
        line = exc.problem_mark.line + 1 if exc.problem_mark else "?"
        return f"regel (line) {line}: {exc.problem}"
    return str(exc)


def json_depth(text: str) -> int:
    """The deepest ``[``/``{`` nesting of JSON text, strings skipped (checked before parsing)."""
    depth = deepest = 0
    in_string = escaped = False
    for c in text:
        if in_string:
            if escaped:
                escaped = False
            elif c == "\\":
                escaped = True
            elif c == '"':
                in_string = False
        elif c == '"':
            in_string = True
        elif c in "[{":
            depth += 1
            deepest = max(deepest, depth)
        elif c in "]}":
            depth -= 1
    return deepest


def _no_constant(name):
    raise ValueError(f"{name} is geen getal (not a number)")


def load_json(text: str, source: str):
    """JSON with the same bounds: size, depth; numbers kept as text; NaN/Infinity refused."""
    if len(text) > MAX_BYTES:
        raise LoadError(source, f"tekst groter dan {MAX_BYTES // 1024} kB (text too large)")
    if json_depth(text) > MAX_DEPTH:
        raise LoadError(source, f"dieper genest dan {MAX_DEPTH} niveaus "
                                f"(nested deeper than {MAX_DEPTH} levels)")
    check_characters(text, source)
    try:
        data = json.loads(text, parse_int=str, parse_float=str, parse_constant=_no_constant,
                          object_pairs_hook=_unique_keys)
    except ValueError as exc:
        raise LoadError(source, f"ongeldige JSON (invalid JSON): {exc}") from exc
    return _plain_text(data, source)


def _unique_keys(pairs) -> dict:
    keys = [k for k, _ in pairs]
    twice = next((k for k in keys if keys.count(k) > 1), None)
    if twice is not None:
        raise ValueError(f"dubbele sleutel '{twice}' (duplicate key)")
    return dict(pairs)


def load_document(path: Path):
    """A ``.json`` file as JSON, anything else as YAML (JSON is YAML too, but slower)."""
    text = read_bounded(path)
    if path.suffix.lower() == ".json":
        return load_json(text, str(path))
    return load_yaml(text, str(path))
