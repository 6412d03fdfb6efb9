"""The file formats' one definitions, as the tools read them (formats/README.md).

- `formats/sweep_manifest.schema.json`: the sweep manifest, a JSON Schema (draft 7) that
  dock-sweep applies too (sil/sweep/manifest_schema.cpp, valijson). `manifest_schema_problem`
  walks it in the order both readers share, so both give the same first reason.
- `formats/run_result_limits.json`: the field limits of a results log's events, with the LCM type
  (lcmtypes/run_result_t.lcm); logio.check_result_fields applies it, as sil::check_result_fields
  does (sil/sweep/result_limits.cpp).

The files are copied into the package at set-up (scripts/setup.sh, `_formats/`), as the LCM types
are generated into `_lcm/`; tests/python/test_formats.py checks the copy against formats/.
"""

from __future__ import annotations

import functools
import json
import re
from importlib import resources

from jsonschema import Draft7Validator, validators
from jsonschema.exceptions import ValidationError

MANIFEST_SCHEMA_FILE = "sweep_manifest.schema.json"
RESULT_LIMITS_FILE = "run_result_limits.json"


def read_definition(name) -> str:
    """The text of one definition file as the package holds it."""
    return resources.files(__package__).joinpath("_formats", name).read_text(encoding="utf-8")


@functools.cache
def manifest_schema() -> dict:
    return json.loads(read_definition(MANIFEST_SCHEMA_FILE))


@functools.cache
def result_limits() -> dict:
    return json.loads(read_definition(RESULT_LIMITS_FILE))


# --- the schema's dialect, as both readers apply it ----------------------------------------------
# An "integer" is a JSON number written without a fraction or exponent (nlohmann-json's
# is_number_integer, which valijson uses): 2, not 2.0. Draft 7 itself also counts 2.0 as an integer.
def _is_integer(checker, instance):
    return isinstance(instance, int) and not isinstance(instance, bool)


def _ecmascript(pattern):
    """The pattern with a final '$' meaning the end of the string, as in ECMAScript (valijson's
    std::regex); Python's '$' also matches before a final newline."""
    if pattern.endswith("$") and not pattern.endswith("\\$"):
        return pattern[:-1] + r"\Z"
    return pattern


def _pattern(validator, pattern, instance, schema):
    if validator.is_type(instance, "string") and re.search(_ecmascript(pattern), instance) is None:
        yield ValidationError(f"{instance!r} does not match {pattern!r}")


_Validator = validators.extend(
    Draft7Validator,
    validators={"pattern": _pattern},
    type_checker=Draft7Validator.TYPE_CHECKER.redefine("integer", _is_integer),
)


@functools.cache
def _compiled():
    schema = manifest_schema()
    props = [(key, f'"{key}" is not {sub["description"]}', _Validator(sub))
             for key, sub in schema["properties"].items()]
    rules = [(rule["description"], _Validator(rule)) for rule in schema.get("allOf", [])]
    return schema, props, rules, _Validator(schema)


def manifest_limits():
    """(max_bytes, max_depth) of a manifest, from the schema."""
    lim = manifest_schema()["x-libdock-limits"]
    return lim["max_bytes"], lim["max_depth"]


def manifest_schema_problem(doc) -> str:
    """'' when a parsed manifest conforms to the schema, else the first rule broken, in the order
    dock-sweep checks them (sil::manifest_schema_problem): required keys, unknown keys (sorted),
    each property in the schema's order, each allOf rule."""
    schema, props, rules, whole = _compiled()
    if not isinstance(doc, dict):
        return "not a JSON object"
    for key in schema["required"]:
        if key not in doc:
            return f'missing "{key}"'
    for key in sorted(doc):
        if key not in schema["properties"]:
            return f'unknown key "{key}"'
    for key, message, validator in props:
        if key in doc and not validator.is_valid(doc[key]):
            return message
    for message, validator in rules:
        if not validator.is_valid(doc):
            return message
    if not whole.is_valid(doc):
        return "does not conform to formats/sweep_manifest.schema.json"
    return ""


# --- JSON text as nlohmann-json reads it -----------------------------------------------------------
class _NotJson(ValueError):
    pass


def _constant(name):
    raise _NotJson(f"{name} is not a JSON value")


def _float(text):
    v = float(text)
    if v in (float("inf"), float("-inf")):
        raise _NotJson(f"number overflow parsing '{text}'")
    return v


def _int(text):
    v = int(text)
    if -(1 << 63) <= v < (1 << 64):
        return v
    return _float(text)  # beyond 64 bits nlohmann-json reads a number as a double


def _object(pairs):
    out = {}
    for k, v in pairs:
        if k in out:
            raise _NotJson(f'the key "{k}" twice in one object')
        out[k] = v
    return out


def parse_json(text):
    """json.loads with nlohmann-json's reading of numbers (no NaN / Infinity, an overflowing number
    refused, an integer beyond 64 bits read as a double), and a key twice in one object refused
    (as dock-sweep refuses it). Raises ValueError with the reason."""
    return json.loads(text, parse_constant=_constant, parse_float=_float, parse_int=_int, object_pairs_hook=_object)
