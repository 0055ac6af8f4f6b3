"""Open-vocabulary matching of a query ("sofa", "the potted plant") to scene categories.

Two tables with different meanings:
- ALIASES: names for the *same* thing; a query matches a category when both resolve to the
  same canonical name.
- LOOKALIKES: *different* things a real detector confuses (an armchair is not a chair).
  They never match; the noisy profiles use them to produce plausible wrong detections.
Both live in vocabulary.json, which the generator reads too. So does COCO: the COCO-80
classes the NanoDet detector reports, each mapped to the name it is matched under;
coco_classes(query) says which of them answer a query.
"""

from __future__ import annotations

import json
import os
import re

# One data file for the Python detector and the Rust generator (engine/bench/catalog.rs).
VOCABULARY_FILE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "vocabulary.json")

with open(VOCABULARY_FILE, encoding="utf-8") as _f:
    _DATA = json.load(_f)

ALIASES = {k: list(v) for k, v in _DATA["aliases"].items()}
LOOKALIKES = {k: list(v) for k, v in _DATA["lookalikes"].items()}
# COCO class name (as NanoDet reports it) -> the category it is matched under.
COCO = dict(_DATA["coco"])

_ARTICLES = {"a", "an", "the", "some", "any", "my"}

_ALIAS_TO_CANON = {}
for _canon, _names in ALIASES.items():
    _ALIAS_TO_CANON[_canon] = _canon
    for _n in _names:
        _ALIAS_TO_CANON[_n] = _canon


def _normalise(text):
    words = re.sub(r"[_\-/]+", " ", str(text).lower())
    words = re.sub(r"[^a-z0-9 ]+", "", words).split()
    return [w for w in words if w not in _ARTICLES]


def _singular(word):
    if word in _ALIAS_TO_CANON or len(word) <= 2:
        return word
    if word.endswith("ies"):
        return word[:-3] + "y"
    if word.endswith(("ches", "shes", "sses", "xes", "zes")):
        return word[:-2]
    if word.endswith("s") and not word.endswith(("ss", "us", "is")):
        return word[:-1]
    return word


def canonical(text):
    """Canonical name of a category or query.

    The whole phrase is looked up first, so "arm chair" stays an armchair; then leading words
    are dropped (English noun phrases end in their head noun: "red chair" -> chair).
    """
    words = _normalise(text)
    if not words:
        return ""
    words[-1] = _singular(words[-1])
    for i in range(len(words)):
        phrase = " ".join(words[i:])
        if phrase in _ALIAS_TO_CANON:
            return _ALIAS_TO_CANON[phrase]
    return " ".join(words)


def matches(query, category):
    q = canonical(query)
    return bool(q) and q == canonical(category)


def is_lookalike(query, category):
    return canonical(category) in LOOKALIKES.get(canonical(query), [])


def coco_classes(query):
    """The COCO classes whose detections answer `query` (sorted): "sofa" and "couch" ->
    ["couch"], "potted plant" -> ["potted plant"]; [] when the query is outside COCO
    ("cabinet", "armchair"), so another detector must answer it."""
    q = canonical(query)
    if not q:
        return []
    return sorted(c for c, category in COCO.items() if canonical(category) == q)


def coco_answers(coco_label, query):
    """Whether a detection of COCO class `coco_label` answers `query`."""
    return coco_label in COCO and matches(query, COCO[coco_label])
