"""The verified local library (:mod:`app.scene.verified`) in PostgreSQL, for the scaled deployment: every worker of
every node finds the images any of them verified. Selected with the scene store (``SKETCHBOT_STORE``); the
embedded default keeps :class:`app.scene.verified.SqliteVerifiedLibrary` in the data directory.

Same behaviour as the SQLite one: a save of a (label, key) already there replaces it, images of a label are listed
in the order they were saved; pictures are stored once by content (sha256). A lost database is
StorageUnavailableError (the generation fails with a 503), as for the scene store.
"""

from __future__ import annotations

import hashlib
import time
from typing import Any

import psycopg
from psycopg.types.json import Json

from app.scene.verified import VerifiedImage, candidate_to_dict, image_from_parts
from app.store.postgres import PostgresDatabase

_SELECT = (
    "SELECT i.label, i.candidate, d.data, i.media_type, l.data, i.line_media_type, i.box, i.stroke_units, i.verified"
    " FROM verified_images i JOIN verified_blobs d ON d.sha = i.data_sha"
    " LEFT JOIN verified_blobs l ON l.sha = i.line_sha"
)


class PostgresVerifiedLibrary(PostgresDatabase):
    """:class:`app.scene.verified.VerifiedLibrary` on a PostgreSQL database (the scene store's)."""

    def __init__(self, dsn: str, *, pool_size: int = 2, connect_timeout_s: float = 5.0) -> None:
        super().__init__(dsn, pool_size=pool_size, connect_timeout_s=connect_timeout_s)

    @staticmethod
    def _put(conn: psycopg.Connection[Any], data: bytes) -> str:
        sha = hashlib.sha256(data).hexdigest()
        conn.execute("INSERT INTO verified_blobs (sha, data) VALUES (%s, %s) ON CONFLICT (sha) DO NOTHING",
                     (sha, bytes(data)))
        return sha

    def save(self, image: VerifiedImage) -> None:
        f = image.fetched

        def write(conn: psycopg.Connection[Any]) -> None:
            data_sha = self._put(conn, f.data)
            line_sha = self._put(conn, f.line_data) if f.line_data is not None else None
            conn.execute(
                "INSERT INTO verified_images (label, key, candidate, media_type, data_sha, line_media_type, line_sha,"
                " box, stroke_units, verified, saved) VALUES (%s, %s, %s, %s, %s, %s, %s, %s, %s, %s, %s)"
                " ON CONFLICT (label, key) DO UPDATE SET candidate = EXCLUDED.candidate,"
                " media_type = EXCLUDED.media_type, data_sha = EXCLUDED.data_sha,"
                " line_media_type = EXCLUDED.line_media_type, line_sha = EXCLUDED.line_sha, box = EXCLUDED.box,"
                " stroke_units = EXCLUDED.stroke_units, verified = EXCLUDED.verified, saved = EXCLUDED.saved",
                (image.label, image.key, Json(candidate_to_dict(image.candidate)), f.media_type, data_sha,
                 f.line_media_type, line_sha, Json(list(f.box)) if f.box is not None else None, f.stroke_units,
                 image.verified, time.time()),
            )

        self._run(write, transaction=True)

    @staticmethod
    def _image(r: tuple[Any, ...]) -> VerifiedImage:
        label, cand, data, media, line_data, line_media, box, stroke, verified = r
        return image_from_parts(label, cand, bytes(data), media, bytes(line_data) if line_data is not None else None,
                                line_media, box, stroke, bool(verified))

    def find(self, label: str, key: str) -> VerifiedImage | None:
        rows = self._read(f"{_SELECT} WHERE i.label = %s AND i.key = %s", (label, key))
        return self._image(rows[0]) if rows else None

    def images(self, label: str) -> list[VerifiedImage]:
        return [self._image(r) for r in self._read(f"{_SELECT} WHERE i.label = %s ORDER BY i.saved, i.key", (label,))]

    def __len__(self) -> int:
        return int(self._read("SELECT COUNT(*) FROM verified_images")[0][0])
