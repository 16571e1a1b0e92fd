"""What the sections of tools/validate share: where the figures go, and running an example."""

from riemann_sph_tools import REPO, runner as lammps


FIGURES = REPO / "doc/figures"


def run_example(example, **variables):
    """Runs examples/EXAMPLE from the repository root with -var NAME VALUE for each keyword;
    returns its screen output, or raises with the output's tail if it fails."""
    return lammps.run_example(example, variables, timeout=1200).stdout
