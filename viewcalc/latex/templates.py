"""The jinja2 environment of the LaTeX templates (``templates/latex/*.tex.j2``).

LaTeX-safe delimiters, so that a template stays valid-looking LaTeX and
braces never clash: ``\\VAR{x}`` for a value, ``\\BLOCK{if …}`` for a
statement, ``%# …`` for a template comment.  Autoescape is off because the
templates are LaTeX; every text from the table must go through the
``escape`` filter (:mod:`viewcalc.latex.filters`), and StrictUndefined makes a
misspelt variable an error instead of an empty string.

The compiled templates are kept in the user's cache (``$XDG_CACHE_HOME/viewcalc``,
by default ``~/.cache/viewcalc``), as Python keeps ``.pyc`` files: compiling
the templates costs some 0.05 s of every run, loading them a few ms.  jinja2 checks each
entry against the template's source and its own version; a cache that cannot be
made or written is simply not used, nor one that is not private
(:mod:`.cache`: another user's compiled template would run as this one).
"""
from __future__ import annotations

from functools import lru_cache
from pathlib import Path

import jinja2

from . import BABEL, cache, filters


class _TemplateCache(jinja2.FileSystemBytecodeCache):
    """jinja2's file cache, but only files this user owns are loaded
    (:func:`.cache.open_trusted`), and a failed write (disk full) is no error."""

    def load_bytecode(self, bucket: jinja2.bccache.Bucket) -> None:
        f = cache.open_trusted(Path(self._get_cache_filename(bucket)))
        if f is not None:
            with f:
                bucket.load_bytecode(f)

    def dump_bytecode(self, bucket: jinja2.bccache.Bucket) -> None:
        try:
            super().dump_bytecode(bucket)
        except OSError:
            pass


def _template_cache() -> _TemplateCache | None:
    try:
        return _TemplateCache(str(cache.private_dir(f"jinja2-{jinja2.__version__}")))
    except OSError:
        return None


@lru_cache(maxsize=1)
def environment() -> jinja2.Environment:
    env = jinja2.Environment(
        loader=jinja2.PackageLoader("viewcalc.templates", "latex"),
        block_start_string=r"\BLOCK{", block_end_string="}",
        variable_start_string=r"\VAR{", variable_end_string="}",
        comment_start_string=r"\#{", comment_end_string="}",
        line_comment_prefix="%#",
        trim_blocks=True, lstrip_blocks=True, keep_trailing_newline=True,
        autoescape=False, undefined=jinja2.StrictUndefined,
        bytecode_cache=_template_cache(),
    )
    env.filters.update(filters.FILTERS)
    env.tests.update(filters.TESTS)
    return env


def render(template: str, context: dict) -> str:
    """``templates/latex/<template>`` filled in with ``context``."""
    return environment().get_template(template).render(**context)


def preamble(lang: str) -> str:
    """The common preamble of every document in ``lang``, up to and past the format's marker
    (:mod:`.formats`): a document adds its own settings, then ``\\begin{document}``."""
    return render("preamble.tex.j2", {"babel": BABEL[lang]})
