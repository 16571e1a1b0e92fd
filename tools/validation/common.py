"""What the sections of tools/validate share: where the figures go, and running an example."""

from riemann_sph_tools import REPO, runner as lammps


FIGURES = REPO / "doc/figures"


def variant_label(name, extra):
    """The row label of a variant: its name (method, limiter) and its extra pair keywords."""
    return (name + " " + extra).strip()


def run_example(example, **variables):
    """Runs examples/EXAMPLE from the repository root with -var NAME VALUE for each keyword;
    returns its screen output, or raises with the output's tail if it fails."""
    return lammps.run_example(example, variables, timeout=1200).stdout


def run_loops(example, timeout=1200, **variables):
    """Runs examples/EXAMPLE with -var NAME VALUE for each keyword, without raising on a
    failure; returns (the completed process, the loop time and the steps summed over the
    input's runs)."""
    done = lammps.run_example(example, variables, check=False, timeout=timeout)
    loops = lammps.loops(done.stdout)
    return done, sum(l.time for l in loops), sum(l.steps for l in loops)


def save_figure(fig, name, dpi=100):
    """Lays out FIG, writes it to doc/figures/NAME and closes it; returns the path."""
    import matplotlib.pyplot as plt
    fig.tight_layout()
    path = FIGURES / name
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
    return path
