"""Checks of raw input text shared by descriptions, edits and the HTTP API's request validation.

:func:`text_problem` is the one check a description or an edit passes before it is parsed; the language stage
takes the length limit as a parameter (``max_chars``, by default :data:`MAX_TEXT_CHARS`) and reads no settings.
"""

from __future__ import annotations

import re
from enum import StrEnum

#: The longest description or edit read when the caller gives no limit of its own.
MAX_TEXT_CHARS = 2000

#: Control characters (Unicode category Cc: C0, DEL, C1) other than tab, line feed and carriage return. They
#: are never part of a description; the tokenizer would glue one to the word next to it ("dog\x00"), which then
#: names no object and silently drops out of the scene.
_CONTROL = re.compile(r"[\x00-\x08\x0b\x0c\x0e-\x1f\x7f-\x9f]")


def control_character(text: str) -> tuple[int, str] | None:
    """The position and the first control character of ``text`` that is not a tab or line break, or None."""
    m = _CONTROL.search(text)
    return None if m is None else (m.start(), m.group())


def control_character_problem(text: str, what: str) -> str | None:
    """What is wrong with ``text`` (a ``what``: "description", "edit") for the user, or None if nothing."""
    found = control_character(text)
    if found is None:
        return None
    pos, char = found
    return (f"the {what} contains a control character (U+{ord(char):04X}) at position {pos}: remove it "
            "(tabs and line breaks are fine)")


class TextFault(StrEnum):
    """Why a text is refused before any parsing, in the order :func:`text_problem` looks for them."""

    TOO_LONG = "too_long"
    CONTROL_CHARACTER = "control_character"
    BLANK = "blank"


def text_problem(text: str, what: str, *, max_chars: int) -> tuple[TextFault, str] | None:
    """The first fault of ``text`` (a ``what``: "description", "edit") that keeps it from being parsed, and what
    is wrong, for the user ("description is 2400 characters long; the limit is 2000"); None if there is none.

    The length comes first, so an over-long text is refused without being scanned. Callers add their own advice
    (and say it in their own words where they must), hence the fault."""
    if len(text) > max_chars:
        return TextFault.TOO_LONG, f"{what} is {len(text)} characters long; the limit is {max_chars}"
    problem = control_character_problem(text, what)
    if problem is not None:
        return TextFault.CONTROL_CHARACTER, problem
    if not text.strip():
        return TextFault.BLANK, f"{what} is empty"
    return None


#: A count in digits: any run of decimal digits (any script: int() reads them all), or thousands grouped with
#: commas ("1,000,000"). Not "1.5" or "²" (str.isdigit() accepts "²", which int() refuses).
_DIGITS = re.compile(r"\d+|\d{1,3}(?:,\d{3})+")


#: Longer runs of digits read as this number: far too many to draw all the same, and int() is never asked to
#: convert thousands of digits (it refuses more than 4300).
_MAX_READ = 10**18


def read_digits(word: str) -> int | None:
    """The number a word of digits writes, however long ("1000000" is a million, a 40-digit run at least
    10**18), or None for any other word."""
    if not _DIGITS.fullmatch(word):
        return None
    digits = word.replace(",", "")
    return int(digits) if len(digits) <= 18 else _MAX_READ
