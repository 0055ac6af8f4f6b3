"""Catalog entry -> canonical vocabulary category, by the ordered rules in categories.json.
vocabulary.json stays the one source of category names: every rule's target must be a
canonical name there (see `canonical_names`)."""

from __future__ import annotations

import json
import os
import re
import sys

_HERE = os.path.dirname(os.path.abspath(__file__))
RULES_FILE = os.path.join(_HERE, "categories.json")
sys.path.insert(0, os.path.dirname(_HERE)) if os.path.dirname(_HERE) not in sys.path else None

import vocabulary  # noqa: E402


def load_rules(path=RULES_FILE):
    with open(path, encoding="utf-8") as f:
        rules = json.load(f)["rules"]
    return [
        (re.compile(r["name"], re.I), re.compile(r["catalog_category"], re.I) if r.get("catalog_category") else None, r["to"])
        for r in rules
    ]


def canonical_names():
    """Names vocabulary.json treats as categories: alias and look-alike keys, look-alike
    values and open-vocabulary targets, each its own canonical form."""
    names = set(vocabulary.ALIASES) | set(vocabulary.LOOKALIKES)
    for v in vocabulary.LOOKALIKES.values():
        names |= set(v)
    names |= {c for _, c in vocabulary._DATA.get("open_vocabulary", [])}
    return {n for n in names if vocabulary.canonical(n) == n}


_RULES = None


def map_category(name, catalog_category):
    """Our category for a catalog entry, or None."""
    global _RULES
    if _RULES is None:
        _RULES = load_rules()
    for name_re, cat_re, to in _RULES:
        if name_re.search(name or "") and (cat_re is None or cat_re.search(catalog_category or "")):
            return to
    return None
