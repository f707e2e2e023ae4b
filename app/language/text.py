"""Checks of raw input text shared by descriptions, edits and the HTTP API's request validation."""

from __future__ import annotations

import re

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
