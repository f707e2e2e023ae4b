# One API node, two worker nodes, PostgreSQL and Redis on one machine (docs/deploy.md says how it maps to several).
#   docker compose up --build        ->  http://127.0.0.1:8000/
x-sketchbot: &sketchbot
  build: .
  environment: &env
    SKETCHBOT_STORE: postgresql://sketchbot:sketchbot@postgres:5432/sketchbot
    SKETCHBOT_BROKER: redis://redis:6379/0
    SKETCHBOT_WORKERS: "2"
  depends_on:
    postgres: {condition: service_healthy}
    redis: {condition: service_healthy}
  restart: unless-stopped

services:
  api:
    <<: *sketchbot
    command: ["sketchbot", "serve", "--host", "0.0.0.0", "--port", "8000"]
    ports: ["127.0.0.1:8000:8000"]

  worker:
    <<: *sketchbot
    # one generation process per node; two nodes (scale with `--scale worker=N`)
    command: ["sketchbot", "worker", "--concurrency", "1"]
    deploy: {replicas: 2}
    stop_grace_period: 2m  # a warm shutdown lets the running generation finish

  postgres:
    image: postgres:15
    environment:
      POSTGRES_USER: sketchbot
      POSTGRES_PASSWORD: sketchbot
      POSTGRES_DB: sketchbot
    volumes: ["postgres:/var/lib/postgresql/data"]
    healthcheck:
      test: ["CMD-SHELL", "pg_isready -U sketchbot -d sketchbot"]
      interval: 2s
      retries: 30

  redis:
    image: redis:7
    command: ["redis-server", "--appendonly", "yes"]  # queued jobs survive a restart
    volumes: ["redis:/data"]
    healthcheck:
      test: ["CMD", "redis-cli", "ping"]
      interval: 2s
      retries: 30

volumes:
  postgres:
  redis:
