"""The sections of tools/bench (doc/performance.md), one module each: it runs its LAMMPS
cases, analyses and plots them and writes its part of the document.

    gasbox          1. the 3D gas box on 1 and 2 ranks
    sod             2. the quasi-1D Sod tube
    shock           3. LAMMPS's shock tube, sph/idealgas against sph/riemann
    pareto          4. error against cost on that shock tube
    boxes           5. the 3D solid and heat boxes
    specialisation  6. the full plugin against the gas-only build
    flop_count      7. flops per pair against the machine's peak
    bar             8. the elastic bar against smd/ulsph
    openmp          9. lj/cut on MPI ranks against lj/cut/omp on threads
    liquid         10. a sound wave in water against sph/taitwater
    common          what they share (inputs, targets, modes, the repeating runner, formats)
    document        the summary, setup, targets and command lines of the document

tools/bench.py is the entry point. The names below are what the tests check
(unittest/python/test_bench_parse.py, test_gas_only_build.py).
"""

from riemann_sph_tools.provenance import cmake_cache_value  # noqa: F401
from riemann_sph_tools.runner import parse_output  # noqa: F401
from benchmarks.bar import BAR_CL, BAR_L, bar_errors, bar_exact, kernel_neighbours  # noqa: F401
from benchmarks.specialisation import build_gas_only  # noqa: F401
