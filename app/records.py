"""Records as JSON-ready dicts, from their one definition: the stage's own dataclass.

The API's OpenAPI schema names the same dataclasses (pydantic reads their fields), so a record's shape is
written once, where the stage defines it, and ``to_dict`` is this serialisation, not a hand copy of it.
"""

from __future__ import annotations

from functools import cache
from typing import Any

from pydantic import TypeAdapter


@cache
def _adapter(cls: type) -> TypeAdapter[Any]:
    return TypeAdapter(cls)


def record_of(obj: object) -> dict[str, Any]:
    """``obj`` (a dataclass instance) as JSON-ready data: tuples as lists, enums as their values."""
    return _adapter(type(obj)).dump_python(obj, mode="json")
