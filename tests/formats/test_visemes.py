"""The phone -> viseme maps the model builder and the viseme parsers share."""

from __future__ import annotations

import pytest

from animeme.errors import InvalidInput
from animeme.phones import BILABIALS, PHONES
from animeme.visemes import (NEAREST, SCHEMES, inventory_name, labels, normalize_viseme,
                             phone_to_viseme, substitute)


@pytest.mark.parametrize("scheme", sorted(SCHEMES))
def test_every_phone_is_mapped(scheme):
    assert set(SCHEMES[scheme]) == set(PHONES)
    assert all(isinstance(v, str) and v for v in SCHEMES[scheme].values())


def test_vendor_label_sets():
    assert set(labels("azure")) == {str(i) for i in range(22)}
    assert set(labels("rhubarb")) == set("ABCDEFGHX")
    assert set(labels("polly")) == set("p t S T f k i r s u @ a e E o O l sil".split())


@pytest.mark.parametrize("scheme,closed,silence", [("polly", "p", "sil"), ("azure", "21", "0"),
                                                   ("rhubarb", "A", "X")])
def test_bilabials_close_and_silence_is_silence(scheme, closed, silence):
    assert {phone_to_viseme(p, scheme) for p in BILABIALS} == {closed}
    assert phone_to_viseme("SIL", scheme) == phone_to_viseme("SP", scheme) == silence


def test_normalize_viseme():
    assert normalize_viseme("S", "polly") == "S" and normalize_viseme("s", "polly") == "s"
    assert normalize_viseme("SIL", "polly") == "sil"
    assert normalize_viseme("x", "rhubarb") == "X"
    with pytest.raises(InvalidInput, match="line 3: `value` 'Q' is not a rhubarb viseme; allowed: "):
        normalize_viseme("Q", "rhubarb", field="value", where="line 3")
    with pytest.raises(InvalidInput, match="scheme 'disney' is unknown; allowed: polly, azure, rhubarb"):
        inventory_name("disney")
    assert inventory_name("azure") == "visemes:azure"


def test_nearest_covers_the_phone_set_with_real_phones():
    assert set(NEAREST) == set(PHONES)
    for phone, near in NEAREST.items():
        assert phone not in near and set(near) <= set(PHONES), phone


def test_substitute_for_a_grid_like_inventory():
    grid = set(PHONES) - {"ER", "HH", "NG", "OY", "SH", "UH", "ZH"}
    assert substitute("AH", grid) == "AH"
    assert [substitute(p, grid) for p in ("ER", "HH", "NG", "OY", "SH", "UH", "ZH")] == \
        ["R", "AH", "N", "AO", "CH", "UW", "JH"]
    assert substitute("B", {"P", "SIL"}) == "P"
    assert substitute("AA", {"SIL"}) is None
