"""The phone set (ARPAbet without stress, plus SIL and SP) and its normalisation."""

from __future__ import annotations

import re

from animeme.errors import InvalidInput

ARPABET = (
    "AA AE AH AO AW AY B CH D DH EH ER EY F G HH IH IY JH K L M N NG OW OY P R S SH T TH "
    "UH UW V W Y Z ZH"
).split()
SIL = "SIL"
SP = "SP"
PHONES: tuple[str, ...] = tuple(ARPABET + [SIL, SP])
PHONE_SET = frozenset(PHONES)
BILABIALS = frozenset({"P", "B", "M"})
VOWELS = frozenset(
    "AA AE AH AO AW AY EH ER EY IH IY OW OY UH UW".split()
)

# Spellings of silence that aligners and TTS engines emit.
_ALIASES = {"SIL": SIL, "SILENCE": SIL, "PAU": SIL, "": SIL, "SP": SP, "SPN": SP, "H#": SIL}
_STRESS = re.compile(r"^([A-Z]+)[0-2]$")


def normalize_phone(phone: str, *, field: str = "phoneme") -> str:
    """Return the canonical phone for ``phone``: upper case, stress digits dropped.

    ``"ah0" -> "AH"``, ``"sil" -> "SIL"``, ``"pau" -> "SIL"``. Raises InvalidInput naming
    ``field`` and listing the phone set for anything else.
    """
    if not isinstance(phone, str):
        raise InvalidInput(f"`{field}` must be a string, got {type(phone).__name__}")
    p = phone.strip().upper()
    if p in _ALIASES:
        return _ALIASES[p]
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
    "front": ("IY", "IH", "EY", "EH", "AE", "Y"),
    "open": ("AA", "AH", "AY", "AW"),
    "rounded": ("UW", "UH", "OW", "AO", "OY", "W"),
    "rhotic": ("R", "ER"),
}
PHONE_CLASS: dict[str, str] = {p: c for c, members in PHONE_CLASSES.items() for p in members}
assert set(PHONE_CLASS) == PHONE_SET, "every phone has exactly one class"


def phone_class(unit: str) -> str:
    """The articulatory class of a phone (``PHONE_CLASSES``); a unit outside the phone set
    (a viseme label) is its own class."""
    return PHONE_CLASS.get(unit, unit)
