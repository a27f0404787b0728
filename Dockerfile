# animeme service image: `animeme serve` (API) or `animeme worker` (jobs), same image.
#   docker build -t animeme .
#   docker compose up -d --scale worker=4          (see docker-compose.yml, docs/service.md)
FROM python:3.11-slim-bookworm

ENV PYTHONDONTWRITEBYTECODE=1 \
    PYTHONUNBUFFERED=1 \
    PIP_NO_CACHE_DIR=1 \
    PIP_DISABLE_PIP_VERSION_CHECK=1 \
    OPENBLAS_NUM_THREADS=1 \
    OMP_NUM_THREADS=1 \
    MKL_NUM_THREADS=1

# espeak-ng: text input (phoneme timings from TTS events); nothing else is needed to serve.
RUN apt-get update \
    && apt-get install -y --no-install-recommends espeak-ng libespeak-ng1 \
    && rm -rf /var/lib/apt/lists/*

WORKDIR /app
COPY pyproject.toml ./
COPY animeme ./animeme
COPY animeme_audio ./animeme_audio
COPY model_store ./model_store
COPY animeme_formats ./animeme_formats
COPY worker ./worker
COPY service ./service
COPY animeme_cli ./animeme_cli
# The built-in models (model_store/models/*.h5) and the demo page (service/static) are
# package data and come with the install.
# the audio extra (PyAV, pocketsphinx; wheels, no system libraries): recorded voice lines in
RUN pip install ".[audio]" && python -c "import service.app, worker.tasks, model_store.registry, animeme_cli.main, av, pocketsphinx"

RUN useradd --create-home --uid 10001 animeme \
    && mkdir -p /data/models \
    && chown -R animeme:animeme /data
USER animeme
ENV ANIMEME_DATA_DIR=/data \
    ANIMEME_MODEL_DIR=/data/models
VOLUME ["/data"]
EXPOSE 8000

HEALTHCHECK --interval=15s --timeout=3s --start-period=20s \
    CMD python -c "import urllib.request; urllib.request.urlopen('http://127.0.0.1:8000/healthz', timeout=2)"

# Binding 0.0.0.0 needs ANIMEME_API_KEYS (an open server binds to localhost only).
CMD ["animeme", "serve", "--host", "0.0.0.0", "--port", "8000"]
