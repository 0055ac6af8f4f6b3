"""Checks chat-completions request bodies against the official OpenAI Python SDK's
definition of them: `openai.types.chat.completion_create_params.
CompletionCreateParamsNonStreaming` (a TypedDict), validated with pydantic's TypeAdapter in
strict mode (no coercion: "5" is not an int, 1 is not a bool).

TypedDict validation ignores keys the definition does not name and returns Iterable fields
(messages, content parts, tools) as lazy iterators, so on its own it checks little. Here
every iterator is drained (each message and part is validated) and the validated value is
compared with the input: a key it dropped is one the definition does not know. The
definition types `response_format.json_schema.schema` and a tool's `parameters` as free
dicts, so those two are only checked for being objects.

Usage: python openai_request_check.py BODY.json...; prints one line per body, "ok PATH" or
"refused PATH: WHY", and exits 1 if any was refused.
"""

import json
import sys

import openai
from openai.types.chat.completion_create_params import CompletionCreateParamsNonStreaming
from pydantic import TypeAdapter, ValidationError

ADAPTER = TypeAdapter(CompletionCreateParamsNonStreaming)


def drained(value):
    """The validated value with every lazy iterator turned into a list (validating it)."""
    if isinstance(value, dict):
        return {k: drained(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)) or type(value).__name__ == "ValidatorIterator":
        return [drained(v) for v in value]
    return value


def unknown(sent, kept, path="$"):
    """Where `kept` (the validated body) differs from `sent`, or None."""
    if isinstance(sent, dict) and isinstance(kept, dict):
        for key, value in sent.items():
            if key not in kept:
                return f"{path}.{key} is not in the definition"
            why = unknown(value, kept[key], f"{path}.{key}")
            if why:
                return why
        return None
    if isinstance(sent, list) and isinstance(kept, list):
        if len(sent) != len(kept):
            return f"{path}: {len(sent)} items became {len(kept)}"
        for i, (a, b) in enumerate(zip(sent, kept)):
            why = unknown(a, b, f"{path}[{i}]")
            if why:
                return why
        return None
    if type(sent) is not type(kept) or sent != kept:
        return f"{path}: {sent!r} became {kept!r}"
    return None


def check(body):
    try:
        kept = drained(ADAPTER.validate_python(body, strict=True))
    except ValidationError as e:
        first = e.errors()[0]
        where = ".".join(str(p) for p in first["loc"])
        return f"{where}: {first['msg']} ({e.error_count()} errors)"
    return unknown(body, kept)


def main(paths):
    refused = 0
    print(f"openai {openai.__version__}")
    for path in paths:
        with open(path, encoding="utf-8") as f:
            why = check(json.load(f))
        if why:
            refused += 1
            print(f"refused {path}: {why}")
        else:
            print(f"ok {path}")
    return 1 if refused else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
