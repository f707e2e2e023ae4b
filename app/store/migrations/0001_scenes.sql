-- Scenes, revisions, their artefacts and the jobs that make them (the tables of app/store/scenes.py's SQLite
-- schema, with the artefact files in the database).
-- Times are ISO-8601 UTC text, as in SQLite, so that both back-ends hand out equal rows.

CREATE TABLE store_identity (
    -- one row: names this database in the per-process file cache of artefacts (two databases may hold the
    -- same scene id)
    token uuid PRIMARY KEY DEFAULT gen_random_uuid(),
    created_at timestamptz NOT NULL DEFAULT now()
);
INSERT INTO store_identity DEFAULT VALUES;

CREATE TABLE scenes (
    id text PRIMARY KEY,
    seq bigserial NOT NULL,         -- creation order (created_at ties within a millisecond)
    created_at text NOT NULL,
    text text NOT NULL,
    seed bigint NOT NULL,
    latest integer NOT NULL
);

CREATE TABLE revisions (
    scene_id text NOT NULL REFERENCES scenes (id),
    n integer NOT NULL,
    created_at text NOT NULL,
    action text NOT NULL CHECK (action IN ('create', 'edit', 'undo')),
    edit_text text,                 -- the words of this edit, if any
    edits json NOT NULL,            -- list of edit texts in effect
    record json NOT NULL,           -- the scene record served by the API (json, not jsonb: key order is kept)
    files_n integer NOT NULL,       -- the revision whose artefacts rows are this revision's files (undo: an earlier one)
    PRIMARY KEY (scene_id, n)
);

CREATE TABLE artefacts (
    scene_id text NOT NULL,
    n integer NOT NULL,             -- the revision that wrote the file
    name text NOT NULL,
    data bytea NOT NULL,
    PRIMARY KEY (scene_id, n, name),
    FOREIGN KEY (scene_id, n) REFERENCES revisions (scene_id, n)
);

CREATE TABLE jobs (
    id text PRIMARY KEY,
    seq bigserial NOT NULL,         -- acceptance order (created_at ties within a millisecond)
    scene_id text NOT NULL,
    kind text NOT NULL CHECK (kind IN ('create', 'edit', 'undo')),
    text text,                      -- the description (create) or the edit's words (edit)
    seed bigint,                    -- create only
    status text NOT NULL CHECK (status IN ('accepted', 'done', 'failed')),
    attempts integer NOT NULL DEFAULT 0,
    revision integer,               -- the revision the job made (done)
    problem json,                   -- problem details (failed)
    created_at text NOT NULL,
    updated_at text NOT NULL
);
CREATE INDEX jobs_by_scene ON jobs (scene_id, created_at, seq);
CREATE INDEX jobs_accepted ON jobs (created_at, seq) WHERE status = 'accepted';
