"""The jinja2 environment of the LaTeX templates (``templates/latex/*.tex.j2``).

LaTeX-safe delimiters, so that a template stays valid-looking LaTeX and
braces never clash: ``\\VAR{x}`` for a value, ``\\BLOCK{if …}`` for a
statement, ``%# …`` for a template comment.  Autoescape is off because the
templates are LaTeX; every text from the table must go through the
``escape`` filter (:mod:`viewcalc.sheets.filters`), and StrictUndefined makes a
misspelt variable an error instead of an empty string.
"""
from __future__ import annotations

from functools import lru_cache

import jinja2

from . import filters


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
    )
    env.filters.update(filters.FILTERS)
    env.tests.update(filters.TESTS)
    return env


def render(template: str, context: dict) -> str:
    """``templates/latex/<template>`` filled in with ``context``."""
    return environment().get_template(template).render(**context)
