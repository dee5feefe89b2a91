"""Numbers as students write them, read safely: ``"0,5571"``, ``"5/34"``, ``"5√34/34"``,
``"1.2e-3"``.

A tiny recursive-descent parser over a fixed grammar; nothing is ever
evaluated as code (no ``eval``, no ``sympy.parse_expr``)::

    expr   := term (('+' | '-') term)*
    term   := unary (('*' | '·' | '×' | '/' | '÷') unary | <implicit> power)*
    unary  := ('-' | '+' | '−') unary | power
    power  := atom ('^' ['-'|'+'] digits)?
    atom   := number | 'sqrt' '(' expr ')' | '√' atom | '(' expr ')'
    number := digits [('.' | ',') digits] [('e' | 'E') ['-'|'+'] digits]

Implicit multiplication before ``√``, ``sqrt`` or ``(`` makes ``5√34`` and
``2 sqrt(29)`` work (never between two numbers: ``"2 3"`` is refused).  A decimal
comma is a decimal point: a cell's numbers are split by the caller (spaces,
semicolons) before this parser sees one.  Sizes are bounded: the text, a
literal's digits, exponents and nesting, and the result must be finite.
"""
from __future__ import annotations

import math
import re

MAX_TEXT = 80          # characters in one number
MAX_DIGITS = 20        # digits in one literal
MAX_EXPONENT = 30      # |e| in 1.2e-3, and |n| in x^n
MAX_DEPTH = 8          # nested parentheses / unary signs / √


class NumberError(ValueError):
    """Text that is not a number this parser accepts; the message says why (nl / en)."""


_TOKEN = re.compile(r"""
    (?P<num>\d+(?:[.,]\d+)?(?:[eE][-+]?\d+)?|[.,]\d+(?:[eE][-+]?\d+)?)
  | (?P<sqrt>sqrt|wortel|√)
  | (?P<op>[-+*/^()·×÷−⋅])
  | (?P<space>\s+)
""", re.VERBOSE)

#: A plain decimal, most of what a form holds: read without the grammar, to the same float
#: (``_literal``'s, signed as ``unary`` signs it)
_PLAIN = re.compile(r"([-+−]?)(\d{1,%d}(?:[.,]\d+)?)" % MAX_DIGITS)

_SYNONYMS = {"−": "-", "·": "*", "×": "*", "⋅": "*", "÷": "/"}


def _tokens(text: str) -> list[tuple[str, str]]:
    out, pos = [], 0
    while pos < len(text):
        m = _TOKEN.match(text, pos)
        if not m:
            raise NumberError(f"onverwacht teken '{text[pos]}' (unexpected character)")
        kind = m.lastgroup
        if kind == "sqrt":
            out.append(("sqrt", "√"))
        elif kind == "op":
            out.append(("op", _SYNONYMS.get(m.group(), m.group())))
        elif kind == "num":
            out.append(("num", m.group()))
        pos = m.end()
    return out


def _literal(token: str) -> float:
    mantissa, _, exponent = token.replace(",", ".").lower().partition("e")
    if sum(c.isdigit() for c in mantissa) > MAX_DIGITS:
        raise NumberError(f"'{token}': te veel cijfers (too many digits)")
    if exponent and abs(int(exponent)) > MAX_EXPONENT:
        raise NumberError(f"'{token}': exponent te groot (exponent too large)")
    return float(mantissa) * 10.0 ** int(exponent or 0)


class _Parser:
    def __init__(self, tokens):
        self.tokens, self.pos, self.depth = tokens, 0, 0

    def peek(self):
        return self.tokens[self.pos] if self.pos < len(self.tokens) else (None, None)

    def take(self):
        tok = self.peek()
        self.pos += 1
        return tok

    def expect(self, value):
        if self.take()[1] != value:
            raise NumberError(f"'{value}' verwacht (expected)")

    def nested(self, parse):
        self.depth += 1
        if self.depth > MAX_DEPTH:
            raise NumberError("te diep genest (nested too deeply)")
        try:
            return parse()
        finally:
            self.depth -= 1

    def expr(self):
        value = self.term()
        while self.peek()[1] in ("+", "-"):
            op = self.take()[1]
            rhs = self.term()
            value = value + rhs if op == "+" else value - rhs
        return value

    def term(self):
        value = self.unary()
        while True:
            kind, tok = self.peek()
            if tok in ("*", "/"):
                self.take()
                rhs = self.unary()
                if tok == "/":
                    if rhs == 0:
                        raise NumberError("deling door nul (division by zero)")
                    value = value / rhs
                else:
                    value = value * rhs
            elif kind == "sqrt" or tok == "(":
                value = value * self.power()  # implicit: 5√34, 2(3); never "2 3"
            else:
                return value

    def unary(self):
        if self.peek()[1] in ("-", "+"):
            sign = -1.0 if self.take()[1] == "-" else 1.0
            return sign * self.nested(self.unary)
        return self.power()

    def power(self):
        base = self.atom()
        if self.peek()[1] != "^":
            return base
        self.take()
        sign = 1
        if self.peek()[1] in ("-", "+"):
            sign = -1 if self.take()[1] == "-" else 1
        kind, tok = self.take()
        if kind != "num" or not tok.isdigit() or int(tok) > MAX_EXPONENT:
            raise NumberError(f"exponent na '^' moet een geheel getal ≤ {MAX_EXPONENT} zijn "
                              f"(exponent after '^' must be an integer ≤ {MAX_EXPONENT})")
        if base == 0 and sign < 0:
            raise NumberError("deling door nul (division by zero)")
        return base ** (sign * int(tok))

    def atom(self):
        kind, tok = self.take()
        if kind == "num":
            return _literal(tok)
        if kind == "sqrt":
            if self.peek()[1] == "(":
                self.take()
                arg = self.nested(self.expr)
                self.expect(")")
            else:
                arg = self.nested(self.atom)
            if arg < 0:
                raise NumberError("wortel uit een negatief getal "
                                  "(square root of a negative number)")
            return math.sqrt(arg)
        if tok == "(":
            value = self.nested(self.expr)
            self.expect(")")
            return value
        raise NumberError("getal verwacht (number expected)" if tok is None
                          else f"getal verwacht bij '{tok}' (number expected)")


def parse_number(value) -> float:
    """A finite float from a student's number: int/float as is, text through the grammar above.

    ``parse_number("0,5571") == 0.5571``, ``parse_number("5√34/34") == 5*sqrt(34)/34``,
    ``parse_number("-2*sqrt(29)/29")``, ``parse_number("1,2E-3") == 0.0012``.
    Raises :class:`NumberError` for anything else (``"1e999999"``, ``"abc"``, ``"2**9**9"``).
    """
    if isinstance(value, bool):
        raise NumberError(f"'{value}' is geen getal (not a number)")
    shown = _shown(value)
    if isinstance(value, (int, float)):
        number = float(value) if abs(value) < 1e300 else math.inf
    elif isinstance(value, str):
        text = value.strip()
        if not text:
            raise NumberError("leeg (empty)")
        if len(text) > MAX_TEXT:
            raise NumberError(f"te lang (too long): {len(text)} > {MAX_TEXT} tekens")
        plain = _PLAIN.fullmatch(text)
        if plain and sum(c.isdigit() for c in plain[2]) <= MAX_DIGITS:
            sign = -1.0 if plain[1] in ("-", "−") else 1.0
            return sign * float(plain[2].replace(",", "."))
        parser = _Parser(_tokens(text))
        try:
            number = parser.expr()
        except OverflowError:
            number = math.inf
        if parser.pos != len(parser.tokens):
            raise NumberError(f"'{text}' is geen getal (not a number)")
    else:
        raise NumberError(f"'{shown}' is geen getal (not a number)")
    if not math.isfinite(number):
        raise NumberError(f"'{shown}' is te groot (too large)")
    return number


def _shown(value) -> str:
    text = str(value) if not isinstance(value, int) or abs(value) < 10 ** 30 else "10^30+"
    return text if len(text) <= MAX_TEXT else text[:MAX_TEXT] + "…"


def split_numbers(text: str) -> list[str]:
    """A cell's numbers: split on ``;`` when there is one, else on ``", "`` or spaces.

    One pair of outer brackets is dropped: ``"(1, 0.5571, -4.0853, 1)"``.
    ``"0,5571; 0,1364"`` → ``["0,5571", "0,1364"]``; ``"1 0 0 -2"`` → four numbers.
    """
    text = text.strip()
    if len(text) >= 2 and (text[0], text[-1]) in (("(", ")"), ("[", "]")) and \
            _balanced(text[1:-1]):
        text = text[1:-1].strip()
    if ";" in text:
        parts = text.split(";")
    elif re.search(r",\s", text):
        parts = text.split(",")
    else:
        parts = text.split()
    return [p.strip() for p in parts if p.strip()]


def _balanced(text: str) -> bool:
    depth = 0
    for c in text:
        depth += {"(": 1, ")": -1}.get(c, 0)
        if depth < 0:
            return False
    return depth == 0
