"""Open-vocabulary matching of a query ("sofa", "the potted plant") to scene categories.

Two tables with different meanings:
- ALIASES: names for the *same* thing; a query matches a category when both resolve to the
  same canonical name.
- LOOKALIKES: *different* things a real detector confuses (an armchair is not a chair).
  They never match; the noisy profile uses them to produce plausible wrong detections.
"""

from __future__ import annotations

import re

ALIASES = {
    "sofa": ["couch", "settee", "loveseat"],
    "tv": ["television", "tv monitor", "tv screen", "monitor", "telly"],
    "plant": ["potted plant", "house plant", "houseplant", "flower pot", "pot plant"],
    "picture": ["painting", "frame", "picture frame", "photo", "poster", "artwork"],
    "chair": ["dining chair", "kitchen chair", "office chair", "desk chair"],
    "armchair": ["arm chair", "easy chair", "recliner"],
    "table": ["dining table", "kitchen table", "coffee table"],
    "bed": ["double bed", "single bed"],
    "toilet": ["wc", "toilet bowl"],
    "sink": ["washbasin", "basin", "wash basin"],
    "refrigerator": ["fridge", "freezer"],
    "cabinet": ["cupboard", "wardrobe", "closet"],
    "shelf": ["bookshelf", "bookcase", "shelves"],
    "lamp": ["floor lamp", "table lamp", "light"],
    "counter": ["countertop", "kitchen counter", "kitchen island"],
    "door": ["doorway"],
    "stool": ["bar stool", "footstool"],
}

LOOKALIKES = {
    "chair": ["armchair", "stool", "sofa"],
    "armchair": ["chair", "sofa"],
    "sofa": ["armchair", "bed"],
    "stool": ["chair", "table"],
    "table": ["desk", "counter", "stool"],
    "desk": ["table", "counter"],
    "counter": ["table", "cabinet"],
    "tv": ["picture", "mirror", "window"],
    "picture": ["tv", "mirror", "window"],
    "mirror": ["picture", "window"],
    "bed": ["sofa"],
    "plant": ["vase", "lamp"],
    "cabinet": ["shelf", "refrigerator", "counter"],
    "shelf": ["cabinet"],
    "refrigerator": ["cabinet"],
    "toilet": ["sink", "bathtub"],
    "sink": ["toilet", "bathtub"],
    "lamp": ["plant"],
}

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
