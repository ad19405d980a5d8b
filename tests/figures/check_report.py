#!/usr/bin/env python3
"""Validates report folders against docs/report.schema.json and docs/report.md.

  check_report.py SCHEMA REPORT_MD FOLDER... [--expect-invalid]

For each folder: report.json validates against the schema (Draft 2020-12, python3-jsonschema),
with two stricter rules the schema states and JSON Schema alone cannot: an "integer" is written
as an integer (3, never 3.0), and a number of a key with "x-decimals": N is written with at most
N decimals (63.7, never 63.69999999999999). Every CSV of the folder has the columns docs/report.md
documents for it, and every top-level key of report.json has its row in docs/report.md.
--expect-invalid inverts the verdict (the negative controls: a check that cannot fail is none).
"""

import csv
import json
import os
import re
import sys

import jsonschema


class WrittenFloat(float):
    """A JSON number with a fraction or exponent, with the text it was written as."""

    def __new__(cls, text):
        value = super().__new__(cls, text)
        value.text = text
        return value


def decimals_rule(validator, decimals, instance, schema):
    if isinstance(instance, WrittenFloat):
        text = instance.text
        if "e" in text.lower():
            yield jsonschema.ValidationError(f"{text} is written with an exponent")
        elif len(text.split(".")[1]) > decimals:
            yield jsonschema.ValidationError(f"{text} has more than {decimals} decimals")


def is_strict_integer(checker, instance):
    return isinstance(instance, int) and not isinstance(instance, bool)


def validator_for(schema):
    checker = jsonschema.Draft202012Validator.TYPE_CHECKER.redefine("integer", is_strict_integer)
    strict = jsonschema.validators.extend(jsonschema.Draft202012Validator,
                                          validators={"x-decimals": decimals_rule},
                                          type_checker=checker)
    strict.check_schema(schema)
    return strict(schema)


def documented_columns(report_md):
    """{csv file name: [columns]} from the tables under each '### `name.csv`' heading."""
    columns, current = {}, None
    for line in open(report_md, encoding="utf-8"):
        heading = re.match(r"^###\s+`([a-z_]+\.csv)`", line)
        if heading:
            current = heading.group(1)
            columns[current] = []
        elif line.startswith("#"):
            current = None
        elif current and line.startswith("| `"):
            columns[current] += re.findall(r"`([^`]+)`", line.split("|")[1])
    return columns


def documented_keys(report_md):
    """Top-level keys named in the first column of the report.json table of docs/report.md."""
    keys, inside = set(), False
    for line in open(report_md, encoding="utf-8"):
        if line.startswith("## "):
            inside = line.strip() == "## `report.json`"
        elif inside and line.startswith("| `"):
            keys.update(re.findall(r"`([a-z_]+)`", line.split("|")[1]))
    return keys


def problems_of(folder, validator, columns, keys):
    found = []
    path = os.path.join(folder, "report.json")
    with open(path, encoding="utf-8") as f:
        report = json.load(f, parse_float=WrittenFloat)
    for error in validator.iter_errors(report):
        where = "/".join(str(p) for p in error.absolute_path) or "(top)"
        found.append(f"{path}: {where}: {error.message}")
    for key in report:
        if key not in keys:
            found.append(f"{path}: key {key} is not documented in docs/report.md")
    for name, documented in columns.items():
        csv_path = os.path.join(folder, name)
        if not os.path.exists(csv_path):
            found.append(f"{csv_path}: missing")
            continue
        with open(csv_path, encoding="utf-8") as f:
            header = next(csv.reader(f))
        if header != documented:
            found.append(f"{csv_path}: columns {header}, docs/report.md documents {documented}")
    return found


def main(argv):
    expect_invalid = "--expect-invalid" in argv
    args = [a for a in argv if a != "--expect-invalid"]
    if len(args) < 3:
        sys.exit(__doc__)
    schema_path, report_md, folders = args[0], args[1], args[2:]
    with open(schema_path, encoding="utf-8") as f:
        validator = validator_for(json.load(f))
    columns = documented_columns(report_md)
    if sorted(columns) != ["gaps.csv", "losses.csv", "trajectories.csv", "visits.csv"]:
        sys.exit(f"check_report: docs/report.md documents the columns of {sorted(columns)}")
    keys = documented_keys(report_md)
    status = 0
    for folder in folders:
        found = problems_of(folder, validator, columns, keys)
        if expect_invalid:
            if not found:
                print(f"{folder}: expected it to be refused, but it validates: the check is blind")
                status = 1
            else:
                print(f"{folder}: refused, as expected: {found[0]}")
        elif found:
            print("\n".join(found))
            status = 1
        else:
            print(f"{folder}: report.json valid, CSV columns as documented")
    return status


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
