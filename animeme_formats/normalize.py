"""Text normalisation for speech: it lives in :mod:`animeme_audio.normalize` (capture's
transcripts need it too, below this floor); re-exported here for the text paths."""

from animeme_audio.normalize import (ABBREVIATIONS, MAX_CARDINAL_DIGITS,  # noqa: F401
                                     PAUSE_LONG, PAUSE_SHORT,
                                     normalize_text, number_words, ordinal_words, spoken_text,
                                     spoken_words,
                                     year_words)
