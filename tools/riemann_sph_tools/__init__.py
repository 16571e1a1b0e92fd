"""The shared library of the riemann-sph tools (tools/validate, tools/bench, the report
scripts the examples call, and the pytest suite).

- runner: the LAMMPS binary, one way to run it (from the repository root, under mpirun for
  several ranks), and the parser of LAMMPS's end-of-run output (`Loop time`, the timing
  breakdown, neighbour and memory statistics);
- dumps: the reader of LAMMPS text dumps (last snapshot or every snapshot);
- shock_tube: LAMMPS's own SPH shock tube (shock2d.lmp): its states, the exact density with
  the jump where the lattice puts it, the L1 density error, the plateaus;
- scenes: LAMMPS instances through the Python module, the gas box and the two-particle
  contact of the tests and of tools/validate;
- provenance: the machine, compiler and checkout the numbers come from;
- markdown: tables.

The physics modules with a command line of their own stay beside the entry points in
tools/ (exact_riemann.py, convergence.py, kernel_moments.py, flops.py, ...). Programs in
tools/ find this package next to them; the tests get tools/ on sys.path from conftest.py.
"""

import pathlib

REPO = pathlib.Path(__file__).resolve().parents[2]
