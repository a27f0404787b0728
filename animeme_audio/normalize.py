"""Text normalisation for speech: numbers, abbreviations, symbols and punctuation pauses.

``normalize_text("Dr. Lee paid $5.50 at 10:30, twice!")`` gives tokens
``["doctor", "lee", "paid", "five", "dollars", "fifty", "cents", "at", "ten", "thirty",
PAUSE_SHORT, "twice", PAUSE_LONG]``. Both text paths (eSpeak NG and the dictionary fallback)
read the same tokens, so they agree on what is said.
"""

from __future__ import annotations

import re
import unicodedata

PAUSE_SHORT = ","  # clause pause (comma, semicolon, colon, dash): an SP
PAUSE_LONG = "."  # sentence pause (full stop, ?, !): a SIL

_ONES = ("zero one two three four five six seven eight nine ten eleven twelve thirteen "
         "fourteen fifteen sixteen seventeen eighteen nineteen").split()
_TENS = "_ _ twenty thirty forty fifty sixty seventy eighty ninety".split()
_SCALES = ((10**12, "trillion"), (10**9, "billion"), (10**6, "million"), (1000, "thousand"))
_ORDINAL_WORDS = {"one": "first", "two": "second", "three": "third", "five": "fifth",
                  "eight": "eighth", "nine": "ninth", "twelve": "twelfth"}

ABBREVIATIONS = {
    "dr": "doctor", "mr": "mister", "mrs": "missus", "ms": "miz", "prof": "professor",
    "st": "saint", "jr": "junior", "sr": "senior", "vs": "versus", "etc": "et cetera",
    "approx": "approximately", "dept": "department", "min": "minutes",
    "sec": "seconds", "hr": "hours", "km": "kilometres", "kg": "kilograms", "lb": "pounds",
    "ft": "feet", "mt": "mount", "ave": "avenue", "co": "company", "inc": "incorporated",
    "e.g": "for example", "i.e": "that is", "a.m": "a m", "p.m": "p m",
}
_SYMBOLS = {"&": "and", "%": "percent", "+": "plus", "=": "equals", "@": "at", "#": "number"}
_CURRENCY = {"$": ("dollar", "dollars", "cent", "cents"), "£": ("pound", "pounds", "penny", "pence"),
             "€": ("euro", "euros", "cent", "cents")}

_TOKEN = re.compile(
    r"(?P<money>[$£€](?:\d{1,3}(?:,\d{3})+|\d+)(?:\.\d+)?)"
    r"|(?P<time>\d{1,2}:\d{2})"
    r"|(?P<ordinal>\d+(?:st|nd|rd|th))\b"
    r"|(?P<number>(?:\d{1,3}(?:,\d{3})+|\d+)(?:\.\d+)?)"
    r"|(?P<numabbr>\b[Nn]o\.(?=\s*\d))"
    r"|(?P<abbr>(?:[A-Za-z]\.){2,}|[A-Za-z]+\.(?=\s|$))"
    r"|(?P<word>[A-Za-z]+(?:['’][A-Za-z]+)*)"
    r"|(?P<long>[.!?]+)"
    r"|(?P<short>[,;:()\u2013\u2014]|--|\s-\s)"
    r"|(?P<symbol>[&%+=@#])",
)


def number_words(n: int) -> list[str]:
    """Cardinal ``n >= 0`` in words: ``1042 -> ["one", "thousand", "forty", "two"]``."""
    if n < 20:
        return [_ONES[n]]
    if n < 100:
        return [_TENS[n // 10]] + ([_ONES[n % 10]] if n % 10 else [])
    if n < 1000:
        return [_ONES[n // 100], "hundred"] + (number_words(n % 100) if n % 100 else [])
    for scale, name in _SCALES:
        if n >= scale:
            rest = number_words(n % scale) if n % scale else []
            return number_words(n // scale) + [name] + rest
    raise AssertionError("unreachable")


def ordinal_words(n: int) -> list[str]:
    """Ordinal ``n``: ``21 -> ["twenty", "first"]``."""
    words = number_words(n)
    last = words[-1]
    if last in _ORDINAL_WORDS:
        words[-1] = _ORDINAL_WORDS[last]
    elif last.endswith("y"):
        words[-1] = last[:-1] + "ieth"
    else:
        words[-1] = last + "th"
    return words


def year_words(n: int) -> list[str]:
    """A year read in pairs: ``1999 -> nineteen ninety nine``, ``1905 -> nineteen oh five``,
    ``1900 -> nineteen hundred``; 2000-2009 stay cardinals (``two thousand five``)."""
    hi, lo = divmod(n, 100)
    if 2000 <= n <= 2009:
        return number_words(n)
    if lo == 0:
        return number_words(hi) + ["hundred"]
    return number_words(hi) + (["oh"] if lo < 10 else []) + number_words(lo)


MAX_CARDINAL_DIGITS = 15   # up to hundreds of trillions read as a number; longer, digit by digit


def _int_words(digits: str) -> list[str]:
    """A run of digits as it is read: a cardinal, or its digits when it is longer than
    ``MAX_CARDINAL_DIGITS`` (a serial number; Python also refuses ``int()`` of 4,300 digits)."""
    if len(digits) > MAX_CARDINAL_DIGITS:
        return [_ONES[int(d)] for d in digits]
    return number_words(int(digits))


def _decimal_words(text: str) -> list[str]:
    if re.fullmatch(r"1[1-9]\d\d|20\d\d", text):
        return year_words(int(text))  # a bare 4-digit number in 1100-2099 is most often a year
    whole, _, frac = text.replace(",", "").partition(".")
    words = _int_words(whole)
    if frac:
        words += ["point"] + [_ONES[int(d)] for d in frac]
    return words


def _money_words(text: str) -> list[str]:
    one, many, sub_one, sub_many = _CURRENCY[text[0]]
    whole, _, frac = text[1:].replace(",", "").partition(".")
    units, sub = int(whole[-MAX_CARDINAL_DIGITS - 1:]), int((frac + "00")[:2]) if frac else 0
    words = _int_words(whole) + [one if units == 1 else many]
    if sub:
        words += number_words(sub) + [sub_one if sub == 1 else sub_many]
    return words


def _time_words(text: str) -> list[str]:
    h, m = (int(x) for x in text.split(":"))
    if m == 0:
        return number_words(h) + ["o'clock"]
    return number_words(h) + (["oh"] + number_words(m) if m < 10 else number_words(m))


def normalize_text(text: str) -> list[str]:
    """Lower-case word tokens plus PAUSE_SHORT / PAUSE_LONG markers for ``text``.

    Handles cardinals (with thousands separators and decimals), years (a bare 4-digit number
    in 1100-2099: ``1999`` -> nineteen ninety nine), ordinals (``21st``), money
    (``$5.50``), clock times (``10:30``), common abbreviations (``Dr.``, ``e.g.``), spelled
    initialisms (``U.S.``), symbols (``&``, ``%``) and punctuation pauses. Characters it does
    not know (emoji, other scripts) are dropped.
    """
    # fold accents and compatibility forms ("café" -> "cafe", "ﬁ" -> "fi"); typographic quotes
    text = unicodedata.normalize("NFKD", text.replace("’", "'").replace("‘", "'"))
    text = "".join(c for c in text if not unicodedata.combining(c))
    out: list[str] = []
    for m in _TOKEN.finditer(text):
        kind, tok = m.lastgroup, m.group()
        if kind == "money":
            out += _money_words(tok)
        elif kind == "time":
            out += _time_words(tok)
        elif kind == "ordinal":
            digits = tok[:-2]
            out += ordinal_words(int(digits)) if len(digits) <= MAX_CARDINAL_DIGITS else _int_words(digits)
        elif kind == "number":
            out += _decimal_words(tok)
        elif kind == "numabbr":
            out.append("number")
        elif kind == "abbr":
            out += _abbreviation_words(tok)
        elif kind == "word":
            out.append(tok.lower().replace("’", "'"))
        elif kind == "symbol":
            out.append(_SYMBOLS[tok])
        elif kind == "short":
            _add_pause(out, PAUSE_SHORT)
        else:
            _add_pause(out, PAUSE_LONG)
    return [w for t in out for w in (t.split() if t not in (PAUSE_SHORT, PAUSE_LONG) else [t])]


def _abbreviation_words(tok: str) -> list[str]:
    key = tok.lower().rstrip(".")
    if key in ABBREVIATIONS:
        return [ABBREVIATIONS[key]]
    if re.fullmatch(r"(?:[a-z]\.)+[a-z]?", tok.lower() + ("" if tok.endswith(".") else ".")):
        return [c for c in key if c != "."]  # an initialism: spell it
    return [key, PAUSE_LONG]  # a word at the end of a sentence


def _add_pause(out: list[str], pause: str) -> None:
    if out and out[-1] in (PAUSE_SHORT, PAUSE_LONG):
        if pause == PAUSE_LONG:
            out[-1] = PAUSE_LONG
        return
    if out:
        out.append(pause)


def spoken_words(text: str) -> list[str]:
    """The words ``text`` is read as, without the pauses: what an aligner is given
    (``"at 10:30"`` -> ``["at", "ten", "thirty"]``)."""
    return [t for t in normalize_text(text) if t not in (PAUSE_SHORT, PAUSE_LONG)]


def spoken_text(tokens: list[str]) -> str:
    """Tokens back to a plain string for a TTS engine (pauses as ``,`` and ``.``)."""
    text = ""
    for t in tokens:
        text += t if t in (PAUSE_SHORT, PAUSE_LONG) else (" " + t if text else t)
    return text
