"""The ARKit test head (issue 24): its lips touch on every P/B/M of the committed grid-s1-arkit
model's curves from text, measured on the mesh, and part on open vowels."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pygltflib

sys.path.insert(0, str(Path(__file__).parent))
from arkit_head import JAW_M, MOUTH_TARGETS, arkit_head_glb, lip_gap  # noqa: E402

from animeme.drive import drive  # noqa: E402
from animeme.synthesis import synthesize  # noqa: E402
from animeme_formats import text_to_segments  # noqa: E402
from model_store.format import load_model  # noqa: E402
from tests.conftest import REPO  # noqa: E402


def test_the_head_carries_arkit_targets_and_meets_arkit_semantics() -> None:
    gltf = pygltflib.GLTF2.load_from_bytes(arkit_head_glb())
    names = {n for m in gltf.meshes for n in (m.extras or {}).get("targetNames", [])}
    assert set(MOUTH_TARGETS) | {"eyeBlinkLeft", "eyeBlinkRight", "viseme_PP", "viseme_aa"} <= names
    ch = ["jawOpen", "mouthClose"]
    gap = lip_gap(ch, np.array([[0.0, 0.0], [1.0, 0.0], [0.5, 0.5]]))
    assert np.allclose(gap, [0.0, JAW_M, 0.0])               # closed at rest; jawOpen 1 = 30 mm


def test_lips_touch_on_every_bilabial_and_part_on_open_vowels() -> None:
    grid = load_model(REPO / "model_store" / "models" / "grid-s1-arkit.h5")
    pbm, vowels = [], []
    for text in ("Bob bought a map.", "My mom made a map of Bombay."):
        syn = drive(synthesize(grid, text_to_segments(text, grid, engine="cmudict").segments, fps=60))
        gap = 1000 * lip_gap(list(syn.channels), np.asarray(syn.values))
        for s in syn.segments:
            a, z = np.searchsorted(syn.times, [s["start"], s["end"]])
            if s["phoneme"] in ("P", "B", "M"):
                pbm.append(gap[a:max(z, a + 1)].min())
            elif s["phoneme"] in ("AA", "AE", "AO"):
                vowels.append(gap[a:max(z, a + 1)].max())
    assert len(pbm) >= 8 and max(pbm) <= 1.0                 # mm: the lips touch
    assert np.median(vowels) >= 8.0                          # and open on the vowels
