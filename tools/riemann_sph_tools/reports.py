"""What the report scripts (tools/*_report.py) give back: one 'name value' line per measure
on stdout, for the user and the LAMMPS log, and the same as JSON for the tools."""

import json


def write_json(values, json_path=None, indent=2):
    """Writes VALUES to JSON_PATH (nothing when it is None)."""
    if json_path:
        with open(json_path, "w") as fh:
            json.dump(values, fh, indent=indent)


def emit(values, json_path=None):
    """Prints VALUES (a dict of numbers) one per line and writes them to JSON_PATH if given."""
    for key, value in values.items():
        print("%s %.6g" % (key, value))
    write_json(values, json_path)
