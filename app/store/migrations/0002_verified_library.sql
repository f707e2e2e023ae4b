-- The verified local library (app/scene/verified.py): images that passed S1, shared by every node.
-- Pictures are content-addressed (sha256 of the bytes), so one picture saved under several labels is stored once.

CREATE TABLE verified_blobs (
    sha text PRIMARY KEY,
    data bytea NOT NULL
);

CREATE TABLE verified_images (
    label text NOT NULL,
    key text NOT NULL,
    candidate json NOT NULL,        -- the candidate: provenance, rank, claimed label, curated
    media_type text NOT NULL,
    data_sha text NOT NULL REFERENCES verified_blobs (sha),
    line_media_type text,
    line_sha text REFERENCES verified_blobs (sha),
    box json,
    stroke_units double precision,
    verified boolean NOT NULL,
    saved double precision NOT NULL,  -- time.time() of the save: images are listed oldest first
    PRIMARY KEY (label, key)
);
