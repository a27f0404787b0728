"""Kept only as an import path: the one segment validator is the core's (``animeme.segments``).

``animeme_formats.text`` still imports ``make_segments`` from here; new code imports
``animeme.segments.segments_from_triples``.
"""

from animeme.segments import segments_from_triples as make_segments

__all__ = ["make_segments"]
