# One image for both roles of the distributed deployment (docs/deploy.md): `sketchbot serve` or `sketchbot worker`.
FROM python:3.11-slim-bookworm
# OpenCV's and matplotlib's shared libraries
RUN apt-get update && apt-get install -y --no-install-recommends libgl1 libglib2.0-0 && rm -rf /var/lib/apt/lists/*
WORKDIR /app
COPY pyproject.toml README.md ./
COPY app ./app
COPY data ./data
COPY static ./static
# editable: the settings find data/ and static/ beside the code (app/settings.py PROJECT_ROOT)
RUN pip install --no-cache-dir -e . && useradd --create-home sketchbot && mkdir /var/sketchbot \
    && chown sketchbot /var/sketchbot
USER sketchbot
ENV SKETCHBOT_DATA_DIR=/var/sketchbot
EXPOSE 8000
CMD ["sketchbot", "serve", "--host", "0.0.0.0", "--port", "8000"]
