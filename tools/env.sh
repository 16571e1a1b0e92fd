# Sourced by the tools: where the pinned LAMMPS and the plugin build live.
_repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
export RIEMANN_SPH_REPO=$_repo
export RIEMANN_SPH_CACHE=${RIEMANN_SPH_CACHE:-$HOME/.cache/riemann-sph}
export LAMMPS_SOURCE_DIR=${LAMMPS_SOURCE_DIR:-$RIEMANN_SPH_CACHE/lammps-20250204+dfsg.1}
export LAMMPS_BINARY_DIR=${LAMMPS_BINARY_DIR:-$RIEMANN_SPH_CACHE/lammps-build}
export RIEMANN_SPH_BUILD=${RIEMANN_SPH_BUILD:-$_repo/build}
export LAMMPS_PLUGIN_PATH=$RIEMANN_SPH_BUILD
export LAMMPS_POTENTIALS=$_repo/potentials
export LD_LIBRARY_PATH=$LAMMPS_BINARY_DIR${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}
export PYTHONPATH=$LAMMPS_SOURCE_DIR/python${PYTHONPATH:+:$PYTHONPATH}
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-1}
unset _repo
