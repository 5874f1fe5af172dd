"""PDDL text around the ``pddl`` parser: what it would only call a syntax error, said plainly.

An empty file, temporal PDDL, a missing ``)`` and where the unclosed ``(`` opened, the line of a
name an error quotes; and the root-type workaround of pddl 0.5.1. Plain text only: this module
imports neither ``pddl`` nor ``lark`` (:mod:`surmount.symbolic.pddl_raw` does).
"""

from __future__ import annotations

import re

from surmount.errors import PDDLError


class UnsupportedADLError(PDDLError):
    """Valid ADL (``or``, ``imply``, ``forall``, ``exists``, ``when``) that this reader, and so
    pyperplan, does not take; Fast Downward plans such files as they are."""


ADL = {"Or", "Imply", "ForallCondition", "ExistsCondition", "When", "Forall"}


_OBJECT_TAG = re.compile(r"(?<![\w-])-\s+object(?![\w-])", re.IGNORECASE)


ROOT_TYPE = "surmount-root-type"


def rename_root_type(text: str, which: int) -> str:
    """Work around pddl 0.5.1, which rejects an explicit ``- object`` tag on a term (plain PDDL:
    the root type). Outside ``(:types ...)`` the tag is renamed to a private top-level type that
    the reader maps back to ``object``; line numbers are kept.
    """
    start, end = _section(text, ":types")
    head, types, tail = text[:start], text[start:end], text[end:]
    if not (_OBJECT_TAG.search(head) or _OBJECT_TAG.search(tail)):
        return text
    head, tail = _OBJECT_TAG.sub(f"- {ROOT_TYPE}", head), _OBJECT_TAG.sub(f"- {ROOT_TYPE}", tail)
    if which == 0:
        if types:
            types = types.replace(types[: len("(:types")], f"(:types {ROOT_TYPE}", 1)
        else:
            tail = re.sub(
                r"\((:constants|:predicates)",
                rf"(:types {ROOT_TYPE}) (\1",
                tail,
                count=1,
                flags=re.IGNORECASE,
            )
    return head + types + tail


def _section(text: str, keyword: str) -> tuple[int, int]:
    """Span of the balanced ``(keyword ...)`` section, or an empty span at 0."""
    m = re.search(r"\(\s*" + re.escape(keyword) + r"(?![\w-])", text, re.IGNORECASE)
    if not m:
        return 0, 0
    depth = 0
    for i in range(m.start(), len(text)):
        if text[i] == "(":
            depth += 1
        elif text[i] == ")":
            depth -= 1
            if depth == 0:
                return m.start(), i + 1
    return m.start(), len(text)


def locate(e: PDDLError, text: str, source: str | None) -> PDDLError:
    """Fill in the file and line of an error raised without them (keeping its class)."""
    if e.path is not None and e.line is not None:
        return e
    return type(e)(e.reason, e.path or source, e.line if e.line is not None else line_of(text, e.reason))


def _code(text: str) -> str:
    """``text`` with its comments blanked out (same length, same line numbers)."""
    return re.sub(r";[^\n]*", lambda m: " " * len(m.group()), text)


def _line_at(text: str, offset: int) -> int:
    return text.count("\n", 0, offset) + 1


def precheck(text: str, source: str | None) -> None:
    """What the grammar would only call a syntax error: an empty file, temporal PDDL."""
    code = _code(text)
    if not code.strip():
        raise PDDLError("empty file (no PDDL in it)", source)
    m = re.search(r":durative-actions?(?![\w-])", code, re.IGNORECASE)
    if m:
        raise PDDLError(
            f"temporal PDDL ({m.group()}) is not supported: only classical planning (STRIPS; ADL with Fast Downward)",
            source,
            _line_at(text, m.start()),
        )


def _open_parens(code: str, end: int) -> tuple[list[int], int | None]:
    """Offsets of the ``(`` still open at ``end``, and the offset of the first unmatched ``)``."""
    stack: list[int] = []
    for i, ch in enumerate(code[:end]):
        if ch == "(":
            stack.append(i)
        elif ch == ")":
            if not stack:
                return stack, i
            stack.pop()
    return stack, None


def syntax_error(text: str, e, source: str | None) -> PDDLError:
    """A parser error as a :class:`PDDLError` that says what is missing, and where it opened."""
    code = _code(text)
    token = getattr(e, "token", None)
    at_end = token is None or getattr(token, "type", None) == "$END" or not str(token)
    line = getattr(e, "line", None)
    where = "at the end of the file" if at_end else f"near {str(token)!r}"
    stack, unmatched = _open_parens(code, len(code))
    if unmatched is not None:
        return PDDLError(
            "syntax error: unmatched ')' (no '(' open to close)", source, _line_at(text, unmatched)
        )
    if not stack:
        return PDDLError(f"syntax error {where}", source, None if at_end else line)
    if not at_end:  # the innermost '(' open where the parser stopped is the one not closed in time
        pos = getattr(e, "pos_in_stream", None)
        inner, _ = _open_parens(code, pos if pos is not None else len(code))
        opened = inner[-1] if inner else stack[-1]
        return PDDLError(
            f"syntax error {where}: a ')' is missing; {_snippet(text, opened)!r} opened at line "
            f"{_line_at(text, opened)} is not closed before it",
            source,
            line,
        )
    opened = _suspect(code, stack)
    return PDDLError(
        f"syntax error at the end of the file: a ')' is missing; {_snippet(text, opened)!r} opened at "
        f"line {_line_at(text, opened)} is never closed",
        source,
        _line_at(text, opened),
    )


def _suspect(code: str, stack: list[int]) -> int:
    """Of the ``(`` never closed, the likeliest culprit: a ``(`` that starts a line and is still
    open when a later line starts at its column or left of it (a sibling or a parent follows);
    else the innermost one."""
    match: dict[int, int] = {}
    opened: list[int] = []
    for i, ch in enumerate(code):
        if ch == "(":
            opened.append(i)
        elif ch == ")" and opened:
            match[opened.pop()] = i
    lines = [(m.start(1), len(m.group(0)) - 1) for m in re.finditer(r"^[ \t]*(\S)", code, re.M)]
    for k, (first, column) in enumerate(lines):
        if code[first] != "(":
            continue
        closed = match.get(first, len(code))
        if any(f < closed and c <= column and code[f] != ")" for f, c in lines[k + 1 :]):
            return first
    return stack[-1]


def _snippet(text: str, offset: int) -> str:
    m = re.match(r"\(\s*[^\s()]*", text[offset:])
    return m.group() if m else "("


def line_of(text: str, message: str) -> int | None:
    """Best-effort line of a quoted name of ``message`` in ``text`` (the last, most specific, first)."""
    for name in reversed(re.findall(r"'([^']+)'", message)):
        for i, line in enumerate(text.splitlines(), 1):
            if re.search(rf"(?<![\w?-]){re.escape(name)}(?![\w-])", line, re.IGNORECASE):
                return i
    return None
