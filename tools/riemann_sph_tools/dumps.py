"""Reading LAMMPS text dumps.

A snapshot is the usual

    ITEM: TIMESTEP / [ITEM: TIME] / ITEM: NUMBER OF ATOMS / ITEM: BOX BOUNDS ... (3 lines) /
    ITEM: ATOMS id x vx c_state[1] ...

and its columns are found by their names in the ITEM: ATOMS header. A truncated final
snapshot (a run that stopped while writing) is skipped.
"""

import numpy as np


def _snapshots(lines):
    """Yield (timestep, time or None, column names, data lines) for every
    complete snapshot; a truncated final snapshot is skipped."""
    timestep, time, natoms, i = None, None, None, 0
    while i < len(lines):
        item = lines[i].strip()
        if item.startswith("ITEM: TIMESTEP"):
            timestep, time, i = int(lines[i + 1].split()[0]), None, i + 2
        elif item.startswith("ITEM: TIME"):
            time, i = float(lines[i + 1].split()[0]), i + 2
        elif item.startswith("ITEM: NUMBER OF ATOMS"):
            natoms, i = int(lines[i + 1].split()[0]), i + 2
        elif item.startswith("ITEM: BOX BOUNDS"):
            i += 4
        elif item.startswith("ITEM: ATOMS"):
            rows = lines[i + 1:i + 1 + natoms]
            if len(rows) < natoms:
                return
            yield timestep, time, item.split()[2:], rows
            i += 1 + natoms
        else:
            i += 1


def _columns(path, names, rows):
    data = np.loadtxt(rows, dtype=float, ndmin=2)
    if data.shape[1] != len(names):
        raise ValueError("%s: %d columns in the ATOMS header but %d in the rows"
                         % (path, len(names), data.shape[1]))
    return {name: data[:, k] for k, name in enumerate(names)}


def read_snapshots(path):
    """Every complete snapshot of the dump: a list of (timestep, time, columns), columns
    mapping each ITEM: ATOMS column name to a float numpy array, time the value of an
    'ITEM: TIME' section or None."""
    with open(path) as fh:
        lines = fh.readlines()
    return [(timestep, time, _columns(path, names, rows))
            for timestep, time, names, rows in _snapshots(lines)]


def read_last_snapshot(path):
    """Return (timestep, time, columns) of the last complete snapshot.

    columns maps each ITEM: ATOMS column name to a float numpy array; time is
    the value of an 'ITEM: TIME' section or None if the dump has none."""
    with open(path) as fh:
        lines = fh.readlines()
    last = None
    for last in _snapshots(lines):
        pass
    if last is None:
        raise ValueError("no complete snapshot found in %s" % path)
    timestep, time, names, rows = last
    return timestep, time, _columns(path, names, rows)


def frames(path):
    """Every complete snapshot as (timestep, columns), in the order of the file."""
    return [(timestep, columns) for timestep, _, columns in read_snapshots(path)]


def pick_columns(columns, names):
    """Return {quantity: array} for names = {quantity: column name}."""
    missing = [col for col in names.values() if col not in columns]
    if missing:
        raise ValueError("column(s) %s not in dump; available: %s"
                         % (", ".join(missing), " ".join(columns)))
    return {q: columns[col] for q, col in names.items()}


def snapshot_parser(doc):
    """An argument parser for a report on one dump at one time: --dump, --t and --json,
    described by the first line of DOC (the report's docstring)."""
    import argparse
    ap = argparse.ArgumentParser(description=doc.splitlines()[0])
    ap.add_argument("--dump", required=True, help="LAMMPS text dump")
    ap.add_argument("--t", type=float, required=True, help="time of the dump")
    ap.add_argument("--json", help="write the results here")
    return ap
