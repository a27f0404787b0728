"""The phone set (ARPAbet without stress, its three reduced vowels, SIL and SP) and its
normalisation.

Lexical stress enters as the reduced vowels of the original ARPAbet (and TIMIT): ``AX`` the
schwa (CMUdict's AH0, "a", "sofa"), ``IX`` the reduced i (IH0, "roses", "jacket") and ``AXR``
the r-coloured schwa (ER0, "butter"). An unstressed vowel is shorter and less open than its
stressed one (GRID s1's schwa in "again" and "seven" against the AH of "one"; CREMA-D's "a" of
"a jacket" hardly opens), so a model learns them as phones of their own where a corpus has
them and from the phonetic prior where it has not (``animeme.prior``). Inputs with stress
digits (AH0, ER0; CMUdict, TextGrids) name them; without digits ``AH`` stays ``AH``.
"""

from __future__ import annotations

import re

from animeme.errors import InvalidInput

ARPABET = (
    "AA AE AH AO AW AY B CH D DH EH ER EY F G HH IH IY JH K L M N NG OW OY P R S SH T TH "
    "UH UW V W Y Z ZH"
).split()
SIL = "SIL"
SP = "SP"
# reduced vowel -> its full vowel (the stand-in of a model built before them)
REDUCED: dict[str, str] = {"AX": "AH", "IX": "IH", "AXR": "ER"}
_UNSTRESSED = {full + "0": reduced for reduced, full in REDUCED.items()}    # AH0 -> AX
PHONES: tuple[str, ...] = tuple(ARPABET + list(REDUCED) + [SIL, SP])
PHONE_SET = frozenset(PHONES)
BILABIALS = frozenset({"P", "B", "M"})
VOWELS = frozenset(
    "AA AE AH AO AW AY EH ER EY IH IY OW OY UH UW AX IX AXR".split()
)

# Spellings of silence that aligners and TTS engines emit.
_ALIASES = {"SIL": SIL, "SILENCE": SIL, "PAU": SIL, "": SIL, "SP": SP, "SPN": SP, "H#": SIL}
_STRESS = re.compile(r"^([A-Z]+)[0-2]$")


def normalize_phone(phone: str, *, field: str = "phoneme") -> str:
    """Return the canonical phone for ``phone``: upper case, stress digits dropped but for the
    unstressed AH0, IH0 and ER0, which are the reduced vowels AX, IX and AXR.

    ``"ah1" -> "AH"``, ``"ah0" -> "AX"``, ``"sil" -> "SIL"``, ``"pau" -> "SIL"``. Raises InvalidInput naming
    ``field`` and listing the phone set for anything else.
    """
    if not isinstance(phone, str):
        raise InvalidInput(f"`{field}` must be a string, got {type(phone).__name__}")
    p = phone.strip().upper()
    if p in _ALIASES:
        return _ALIASES[p]
    if p in _UNSTRESSED:
        return _UNSTRESSED[p]
    m = _STRESS.match(p)
    if m:
        p = m.group(1)
    if p not in PHONE_SET:
        raise InvalidInput(
            f"`{field}` {phone!r} is not a known phone; allowed (ARPAbet, stress digits "
            f"optional, case-insensitive): {' '.join(PHONES)}"
        )
    return p


# Articulatory classes of the phones as the lips and jaw show them (place for consonants;
# front, open, rounded or r-coloured for vowels and glides). The context levels
# ``class-triphone`` and ``class-biphone`` (``animeme.animemes``) name a phone's neighbours by
# these classes, so a context the corpus never had can borrow the statistics of contexts whose
# neighbours look alike. Lower-case names never collide with a phone.
PHONE_CLASSES: dict[str, tuple[str, ...]] = {
    "sil": ("SIL", "SP"),
    "bilabial": ("P", "B", "M"),
    "labiodental": ("F", "V"),
    "dental": ("TH", "DH"),
    "alveolar": ("T", "D", "N", "L", "S", "Z"),
    "postalveolar": ("CH", "JH", "SH", "ZH"),
    "back": ("K", "G", "NG", "HH"),
    "front": ("IY", "IH", "EY", "EH", "AE", "Y", "IX"),
    "open": ("AA", "AH", "AY", "AW", "AX"),
    "rounded": ("UW", "UH", "OW", "AO", "OY", "W"),
    "rhotic": ("R", "ER", "AXR"),
}
PHONE_CLASS: dict[str, str] = {p: c for c, members in PHONE_CLASSES.items() for p in members}
assert set(PHONE_CLASS) == PHONE_SET, "every phone has exactly one class"


def phone_class(unit: str) -> str:
    """The articulatory class of a phone (``PHONE_CLASSES``); a unit outside the phone set
    (a viseme label) is its own class."""
    return PHONE_CLASS.get(unit, unit)
