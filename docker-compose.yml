# Scale-out deployment: Redis (queue + job store), the API, and 2 job workers sharing one
# model volume.   ANIMEME_API_KEYS='KEY:synthesize+admin' docker compose up -d
# More workers:   docker compose up -d --scale worker=6    (any host that mounts the same
# model volume and reaches Redis can run `animeme worker` too)
x-animeme-env: &animeme-env
  ANIMEME_REDIS_URL: redis://redis:6379/0
  ANIMEME_DATA_DIR: /data
  ANIMEME_MODEL_DIR: /data/models
  OPENBLAS_NUM_THREADS: "1"

services:
  redis:
    image: redis:7-alpine
    command: ["redis-server", "--appendonly", "yes", "--appendfsync", "everysec"]
    volumes:
      - redis-data:/data
    healthcheck:
      test: ["CMD", "redis-cli", "ping"]
      interval: 5s
      timeout: 3s
      retries: 10
    restart: unless-stopped

  api:
    build: .
    image: animeme:latest
    # --workers 0: with Redis, jobs are consumed by the worker service below
    command: ["animeme", "serve", "--host", "0.0.0.0", "--port", "8000", "--workers", "0"]
    environment:
      <<: *animeme-env
      ANIMEME_API_KEYS: ${ANIMEME_API_KEYS:?set ANIMEME_API_KEYS, e.g. KEY:synthesize+admin}
    ports:
      - "8000:8000"
    volumes:
      - models:/data
    depends_on:
      redis:
        condition: service_healthy
    restart: unless-stopped

  worker:
    image: animeme:latest
    command: ["animeme", "worker", "--metrics-port", "9101"]
    environment:
      <<: *animeme-env
    volumes:
      - models:/data
    depends_on:
      redis:
        condition: service_healthy
      api:
        condition: service_started
    healthcheck:
      test: ["CMD", "python", "-c", "import urllib.request; urllib.request.urlopen('http://127.0.0.1:9101/metrics', timeout=2)"]
      interval: 15s
      timeout: 3s
    deploy:
      replicas: 2
    stop_signal: SIGINT   # huey: finish the running job, then exit
    stop_grace_period: 60s
    restart: unless-stopped

volumes:
  models:
  redis-data:
