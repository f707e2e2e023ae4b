"""The workcell's knowledge base (chapter 3): the primitive skills and the taught ones; rename, delete, export,
import. The same SQLite knowledge base the sessions' conversations learn into (:class:`app.store.SkillStore`)."""

from __future__ import annotations

import asyncio
import json
from typing import Annotated, Any
from urllib.parse import quote

from fastapi import APIRouter, Body, Depends, Path, Query, Request, Response
from pydantic import ValidationError

from app.api.schemas import Problem
from app.api.workcell_schemas import SkillList, SkillOut, SkillRename
from app.errors import SketchbotInputError
from app.store.skills import SkillRow, SkillStore
from app.workcell.primitives import PRIMITIVE_SKILLS
from app.workcell.skills import Skill, SkillRecord
from app.workcell.teaching import command_key

router = APIRouter(prefix="/api/workcell/skills", tags=["workcell"])

_PROBLEM = {"model": Problem, "content": {"application/problem+json": {}}}
_ERRORS: dict[int | str, dict[str, Any]] = {404: _PROBLEM, 409: _PROBLEM, 422: _PROBLEM}
SKILL_KEY = Path(min_length=1, max_length=200, description="The skill's key, as the listing gives it")
#: At most this many skills in one import.
MAX_IMPORT = 500


def get_skills(request: Request) -> SkillStore:
    return request.app.state.skills


Skills = Annotated[SkillStore, Depends(get_skills)]


def _out(skill: Skill, key: str, row: SkillRow | None = None) -> SkillOut:
    return SkillOut(
        key=key, name=skill.name, source=skill.source, describe=skill.describe(),  # type: ignore[arg-type]
        record=SkillRecord.of(skill) if row is None else SkillRecord.model_validate(row.record),
        created_at=row.created_at if row else None, updated_at=row.updated_at if row else None,
        version=row.version if row else None,
        links={"self": f"/api/workcell/skills/{quote(key)}"} if row else {},
    )  # fmt: skip


def _row_out(row: SkillRow) -> SkillOut:
    return _out(SkillRecord.model_validate(row.record).skill(), row.name, row)


@router.get("", response_model=SkillList, operation_id="list_workcell_skills")
async def list_skills(skills: Skills) -> SkillList:
    """Every skill: the pre-programmed primitives (with their cause and effect) and the taught ones."""
    rows = await asyncio.to_thread(skills.all)
    return SkillList(primitives=[_out(p, p.name) for p in PRIMITIVE_SKILLS], taught=[_row_out(r) for r in rows])


@router.get("/export", operation_id="export_workcell_skills", response_class=Response)
async def export_skills(skills: Skills) -> Response:
    """The taught skills as a JSON list of skill records, to import into another knowledge base."""
    rows = await asyncio.to_thread(skills.all)
    body = json.dumps([r.record for r in rows], indent=2, ensure_ascii=False).encode()
    return Response(
        body, media_type="application/json", headers={"Content-Disposition": 'attachment; filename="skills.json"'}
    )


@router.post("", status_code=201, response_model=list[SkillOut], operation_id="import_workcell_skills",
             responses=_ERRORS)  # fmt: skip
async def import_skills(
    skills: Skills,
    body: Annotated[list[dict[str, Any]], Body(description="Skill records, as the export writes them")],
    replace: bool = Query(False, description="Replace skills of the same key (else 409)"),
) -> list[SkillOut]:
    """Add skill records (an export of another knowledge base). All are checked first — every state Table 2.2
    over the skill's variables — and stored in one go, or none is."""
    if len(body) > MAX_IMPORT:
        raise SketchbotInputError(f"at most {MAX_IMPORT} skills in one import, not {len(body)}")
    try:
        records = [SkillRecord.model_validate({**r, "source": "imported"}) for r in body]
    except ValidationError as err:
        first = err.errors()[0]
        where = ".".join(str(x) for x in first["loc"])
        raise SketchbotInputError(f"not a skill record: {where}: {first['msg']}") from None
    for r in records:
        r.skill()  # SketchbotInputError: a state that is not Table 2.2, a name no variable of it
    keyed = [(command_key(r.name), r) for r in records]
    rows = await asyncio.to_thread(skills.put_many, [(k, r.model_dump()) for k, r in keyed], replace=replace)
    return [_row_out(r) for r in rows]


@router.get("/{key}", response_model=SkillOut, operation_id="get_workcell_skill", responses=_ERRORS)
async def get_skill(skills: Skills, key: str = SKILL_KEY) -> SkillOut:
    return _row_out(await asyncio.to_thread(skills.get, key))


@router.patch("/{key}", response_model=SkillOut, operation_id="rename_workcell_skill", responses=_ERRORS)
async def rename_skill(skills: Skills, body: SkillRename, key: str = SKILL_KEY) -> SkillOut:
    """Rename a taught skill: a command then asks for it by the new name's key (409 when that key is taken)."""
    new_key = command_key(body.name)
    return _row_out(await asyncio.to_thread(skills.rename, key, body.name.strip(), new_key=new_key))


@router.delete("/{key}", status_code=204, operation_id="delete_workcell_skill", responses=_ERRORS)
async def delete_skill(skills: Skills, key: str = SKILL_KEY) -> Response:
    """Forget a taught skill (a primitive cannot be forgotten: it is not in the knowledge base's store)."""
    await asyncio.to_thread(skills.delete, key)
    return Response(status_code=204)
