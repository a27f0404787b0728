"""Storage: corpora and models on disk, and capture into corpora.

``corpus`` (corpus directories), ``format`` (HDF5 <-> ``Model``), ``registry`` (names,
versions, ``default``, ``load``), ``cache`` (loaded models per process, listing metadata),
``synthetic`` (the virtual speaker) and ``capture`` (video and Live Link Face ingest). The
build itself is the method's (``animeme.build``).
"""
