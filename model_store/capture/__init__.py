"""Capture -> corpus: video (``ingest-video``) and Live Link Face (``ingest-arkit``) takes.

``video.ingest_video`` runs ``discovery`` (the clips of a directory), ``tracking`` (stage 1
per clip: MediaPipe through ``extract``, gaps, the time grid, pocketsphinx ``align``) and
``assembly`` (stage 2: the neutral template, ``headalign`` into millimetres, plausibility,
filtering, the report); ``livelink`` reads ARKit CSV takes with their TextGrid or JSON phones.
"""
