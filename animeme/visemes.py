"""Phone -> viseme maps, one per viseme scheme a timing input can arrive in.

A viseme-only input (Amazon Polly viseme marks, Azure viseme events, Rhubarb mouth cues) names
mouth shapes, not phones. The model builder derives a viseme-level animeme table per scheme
(inventory ``"visemes:<scheme>"``) by relabelling every phone occurrence of the corpus through
``SCHEMES[scheme]``; the timing parsers emit segments whose labels are that scheme's viseme
labels, and synthesis picks the matching inventory.

Every map covers every phone of :data:`animeme.phones.PHONES` (ARPAbet without stress, plus
``SIL`` and ``SP``). Labels are case-sensitive strings exactly as the vendor writes them
(Polly has both ``"s"`` and ``"S"``); Azure's integer ids are kept as decimal strings.

Sources and the choices they leave open:

``polly``
    Amazon Polly's en-US phoneme/viseme table (docs.aws.amazon.com/polly, "English (US)").
    ARPAbet ``AH`` is both stressed /ʌ/ (Polly ``E``) and schwa /ə/ (Polly ``@``): mapped to
    ``@``, because unstressed AH dominates aligned English. ``ER`` (/ɝ/ ``E``, /ɚ/ ``@``) is
    mapped to ``E``. ``HH`` is ``k`` and ``Y`` is ``i`` as in the table. Silence is ``sil``.
``azure``
    Azure Speech viseme ids 0-21 for en-US (the "Map phonemes to visemes" table of the
    viseme how-to; the same grouping as SAPI's Disney-based SPVISEMES). Diphthongs that the
    table gives as two ids (e.g. /ju/ -> [6, 7]) do not arise: ARPAbet splits them already.
``rhubarb``
    Rhubarb Lip Sync's mouth shapes A-H and X as its README describes them: A closed lips
    (P B M), B slightly open with clenched teeth (most consonants, "EE"), C open (EH, AE),
    D wide open (AA), E slightly rounded (AO, ER), F puckered (UW, W), G upper teeth on
    lower lip (F V), H tongue raised (long L), X idle (silence). Diphthongs take the shape of
    their first, 60 % part in Rhubarb's rules (EY, AY -> C; AW -> D, its long form; OW, OY ->
    E); R is rounded (E, of its set B E F); HH and the dentals take the neutral consonant
    shape B. The map gives the allowed labels and :func:`substitute`'s fallback; a model's
    ``visemes:rhubarb`` inventory is learned from Rhubarb's own rules simulated on the corpus
    (``animeme.rhubarb``), which split diphthongs and close the lips before a plosive.
"""

from __future__ import annotations

from animeme.errors import InvalidInput
from animeme.phones import PHONES, REDUCED

POLLY: dict[str, str] = {
    "AA": "a", "AE": "a", "AH": "@", "AO": "O", "AW": "a", "AY": "a", "EH": "E", "ER": "E",
    "EY": "e", "IH": "i", "IY": "i", "OW": "o", "OY": "O", "UH": "u", "UW": "u",
    "B": "p", "M": "p", "P": "p", "D": "t", "N": "t", "T": "t", "CH": "S", "JH": "S",
    "SH": "S", "ZH": "S", "DH": "T", "TH": "T", "F": "f", "V": "f", "G": "k", "HH": "k",
    "K": "k", "NG": "k", "Y": "i", "L": "l", "R": "r", "S": "s", "Z": "s", "W": "u",
    "SIL": "sil", "SP": "sil",
}

AZURE: dict[str, str] = {
    "SIL": "0", "SP": "0",
    "AE": "1", "AH": "1", "AA": "2", "AO": "3", "EH": "4", "EY": "4", "UH": "4", "ER": "5",
    "IH": "6", "IY": "6", "Y": "6", "UW": "7", "W": "7", "OW": "8", "AW": "9", "OY": "10",
    "AY": "11", "HH": "12", "R": "13", "L": "14", "S": "15", "Z": "15", "CH": "16",
    "JH": "16", "SH": "16", "ZH": "16", "DH": "17", "TH": "17", "F": "18", "V": "18",
    "D": "19", "N": "19", "T": "19", "G": "20", "K": "20", "NG": "20", "B": "21", "M": "21",
    "P": "21",
}

RHUBARB: dict[str, str] = {
    "B": "A", "M": "A", "P": "A",
    "CH": "B", "D": "B", "DH": "B", "G": "B", "HH": "B", "IH": "B", "IY": "B", "JH": "B",
    "K": "B", "N": "B", "NG": "B", "S": "B", "SH": "B", "T": "B", "TH": "B", "Y": "B",
    "Z": "B", "ZH": "B",
    "AE": "C", "AH": "C", "AY": "C", "EH": "C", "EY": "C",
    "AA": "D", "AW": "D",
    "AO": "E", "ER": "E", "OW": "E", "OY": "E", "R": "E",
    "UH": "F", "UW": "F", "W": "F",
    "F": "G", "V": "G",
    "L": "H",
    "SIL": "X", "SP": "X",
}

# the reduced vowels show as their full vowels do (Polly's schemes have the schwa: "@")
for _m in (POLLY, AZURE, RHUBARB):
    _m.update({r: _m[f] for r, f in REDUCED.items()})
POLLY.update({"AX": "@", "AXR": "@"})
SCHEMES: dict[str, dict[str, str]] = {"polly": POLLY, "azure": AZURE, "rhubarb": RHUBARB}

# Labels a vendor may write that are spellings of one of the scheme's visemes.
ALIASES: dict[str, dict[str, str]] = {
    "polly": {"SIL": "sil"},
    "azure": {},
    # Rhubarb's extended shapes G, H and X can be disabled; lower case is tolerated.
    "rhubarb": {c.lower(): c for c in "ABCDEFGHX"},
}

def inventory_name(scheme: str) -> str:
    """Return the model inventory that holds ``scheme``'s viseme tables: ``"visemes:<scheme>"``."""
    check_scheme(scheme)
    return f"visemes:{scheme}"


def check_scheme(scheme: str) -> str:
    """Return ``scheme`` if it is known; else raise InvalidInput listing the schemes."""
    if scheme not in SCHEMES:
        raise InvalidInput(f"viseme scheme {scheme!r} is unknown; allowed: {', '.join(SCHEMES)}")
    return scheme


def labels(scheme: str) -> list[str]:
    """The distinct viseme labels of ``scheme``, in first-seen order of the phone set."""
    return list(dict.fromkeys(SCHEMES[check_scheme(scheme)][p] for p in PHONES))


def phone_to_viseme(phone: str, scheme: str) -> str:
    """Map one canonical phone (``"AH"``, ``"SIL"``) to its viseme label in ``scheme``."""
    table = SCHEMES[check_scheme(scheme)]
    if phone not in table:
        raise InvalidInput(f"phone {phone!r} is not in the phone set: {' '.join(PHONES)}")
    return table[phone]


def normalize_viseme(label: str, scheme: str, *, field: str = "viseme", where: str = "") -> str:
    """Return the scheme's canonical spelling of ``label`` or raise InvalidInput naming ``field``.

    ``where`` (e.g. ``"polly speech marks line 3"``) prefixes the message.
    """
    at = f"{where}: " if where else ""
    allowed = labels(scheme)
    if not isinstance(label, str):
        raise InvalidInput(f"{at}`{field}` must be a string, got {type(label).__name__}")
    if label in allowed:
        return label
    alias = ALIASES[scheme].get(label.strip())
    if alias is not None:
        return alias
    raise InvalidInput(
        f"{at}`{field}` {label!r} is not a {scheme} viseme; allowed: {' '.join(allowed)}"
    )


# Visually nearest phones, best first: what to say instead of a phone a model has no data for
# (a corpus with a closed vocabulary - GRID has no ER HH NG OY SH UH ZH - meets free text).
# Chosen by lip shape first (rounding, closure, teeth on lip), then jaw opening, then place.
NEAREST: dict[str, tuple[str, ...]] = {
    "AA": ("AO", "AH", "AE", "AW", "AY"), "AE": ("EH", "AA", "AH", "EY", "AY"),
    "AH": ("AA", "AE", "EH", "ER"), "AO": ("AA", "OW", "AW", "OY"), "AW": ("AA", "AO", "OW"),
    "AY": ("AA", "AE", "EY"), "B": ("P", "M"), "CH": ("JH", "SH", "ZH", "T"),
    "D": ("T", "N", "L"), "DH": ("TH", "D", "Z"), "EH": ("AE", "EY", "IH", "AH"),
    "ER": ("R", "AH", "UH"), "EY": ("EH", "IY", "IH"), "F": ("V",), "G": ("K", "NG"),
    "HH": ("AH", "EH", "SP"), "IH": ("IY", "EH", "EY", "AH"), "IY": ("IH", "EY", "Y"),
    "JH": ("CH", "ZH", "SH", "D"), "K": ("G", "NG"), "L": ("D", "N", "T"), "M": ("B", "P"),
    "N": ("D", "T", "L", "NG"), "NG": ("N", "K", "G"), "OW": ("AO", "UW", "AW"),
    "OY": ("AO", "OW", "IY"), "P": ("B", "M"), "R": ("ER", "W"), "S": ("Z", "T"),
    "SH": ("ZH", "CH", "JH", "S"), "T": ("D", "N"), "TH": ("DH", "F", "T"),
    "UH": ("UW", "OW", "AH"), "UW": ("UH", "W", "OW"), "V": ("F",), "W": ("UW", "R"),
    "Y": ("IY", "IH"), "Z": ("S",), "ZH": ("SH", "JH", "CH", "Z"), "SIL": ("SP",), "SP": ("SIL",),
    "AX": ("AH", "IX", "EH"), "IX": ("IH", "AX", "IY"), "AXR": ("ER", "R", "AX"),
}


# Phones that look alike (same place of articulation; they differ in voicing or nasality, which
# the face does not show). A stand-in from the same group animates a missing phone as it is; any
# other stand-in (a vowel for a vowel, IY for the glide Y, AH for HH) is only near, and cstv then
# lets the neighbours shape the phone (``Params.missing_var``).
LOOK_ALIKE: tuple[frozenset[str], ...] = tuple(frozenset(g.split()) for g in (
    "P B M", "F V", "TH DH", "T D N", "S Z", "CH JH SH ZH", "K G NG", "SIL SP",
    # a reduced vowel and its full vowel: a model built before the reduced vowels animates the
    # schwa as the AH it was told before (the same curves as then)
    "AH AX", "IH IX", "ER AXR"))


def looks_alike(phone: str, stand_in: str) -> bool:
    """Whether ``stand_in`` shows on the face as ``phone`` does (one group of LOOK_ALIKE)."""
    return phone == stand_in or any(phone in g and stand_in in g for g in LOOK_ALIKE)


def substitute(phone: str, available) -> str | None:
    """The phone to use for ``phone`` given the units a model has data for (``available``).

    ``phone`` itself if available; else the first available of :data:`NEAREST`; else a phone
    sharing its viseme in the azure, polly or rhubarb scheme (in that order, finest first);
    else None.
    """
    if phone in available:
        return phone
    for cand in NEAREST.get(phone, ()):
        if cand in available:
            return cand
    for scheme in ("azure", "polly", "rhubarb"):
        table = SCHEMES[scheme]
        for cand in PHONES:
            if cand in available and table[cand] == table.get(phone):
                return cand
    return None


# The 15 Oculus/Meta viseme targets (OVRLipSync; Ready Player Me, VRChat and TalkingHead
# avatars name their morph targets so) and each phone's class. An *output* channel set
# (``animeme.avatar``), not an input scheme: no model inventory is built for it. The classes
# follow Meta's viseme reference (PP: p b m; FF: f v; TH: th dh; DD: t d; kk: k g; CH: ch jh
# sh zh; SS: s z; nn: n l; RR: r; aa: car; E: bed; I: tip; O: toe; U: book). Choices it
# leaves open: NG and HH are kk (velar / Polly's k); ER is RR (r-coloured); Y is I and W is U
# (their vowels); AE, AH, AW, AY are aa (open), EY is E, IY is I, AO and OY are O, UW is U.
OCULUS_VISEMES: tuple[str, ...] = tuple(
    f"viseme_{v}" for v in "sil PP FF TH DD kk CH SS nn RR aa E I O U".split())
OCULUS: dict[str, str] = {
    "SIL": "sil", "SP": "sil",
    "P": "PP", "B": "PP", "M": "PP", "F": "FF", "V": "FF", "TH": "TH", "DH": "TH",
    "T": "DD", "D": "DD", "K": "kk", "G": "kk", "NG": "kk", "HH": "kk",
    "CH": "CH", "JH": "CH", "SH": "CH", "ZH": "CH", "S": "SS", "Z": "SS", "N": "nn", "L": "nn",
    "R": "RR", "ER": "RR", "AA": "aa", "AE": "aa", "AH": "aa", "AW": "aa", "AY": "aa",
    "EH": "E", "EY": "E", "IH": "I", "IY": "I", "Y": "I", "AO": "O", "OW": "O", "OY": "O",
    "UH": "U", "UW": "U", "W": "U", "AX": "aa", "IX": "I", "AXR": "RR",
}
