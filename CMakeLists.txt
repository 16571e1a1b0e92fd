# Riemann SPH: a LAMMPS plugin for the contact-Riemann SPH of
# Parshikov & Medin, J. Comput. Phys. 180 (2002) 358-382.
#
#   cmake -S . -B build -D LAMMPS_SOURCE_DIR=/path/to/lammps/src
#   cmake --build build
#
# LAMMPS itself must be built with PKG_PLUGIN=on and shared libraries.
cmake_minimum_required(VERSION 3.16)
project(riemann_sph VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(LAMMPS_SOURCE_DIR "" CACHE PATH "The src/ folder of the LAMMPS source tree the plugin is loaded into")
set(LAMMPS_SIZES "smallbig" CACHE STRING "LAMMPS integer sizes of the host build: smallbig, bigbig or smallsmall")
option(RIEMANN_SPH_TESTS "Build the unit tests" ON)
# full: every pair-loop specialisation; gas: gas dynamics only, without the strength (ELASTIC)
# and heat-conduction specialisations of the pair loop (pair_style sph/riemann then stops
# with an error on a scene that needs them); tools/bench compares the two on gas scenes
set(RIEMANN_SPH_PHYSICS "full" CACHE STRING "Physics compiled into the pair loop: full or gas")
set_property(CACHE RIEMANN_SPH_PHYSICS PROPERTY STRINGS full gas)
if(NOT RIEMANN_SPH_PHYSICS MATCHES "^(full|gas)$")
  message(FATAL_ERROR "RIEMANN_SPH_PHYSICS must be full or gas, not '${RIEMANN_SPH_PHYSICS}'")
endif()

# ---- physics core: no LAMMPS dependency ------------------------------------
find_package(Eigen3 3.3 REQUIRED NO_MODULE)    # header-only: principal stresses (core/artificial_stress.h)
add_library(riemann_sph_core STATIC src/core/material_file.cpp)
target_include_directories(riemann_sph_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(riemann_sph_core PUBLIC Eigen3::Eigen)
target_compile_options(riemann_sph_core PRIVATE -Wall -Wextra)

# ---- the LAMMPS plugin -------------------------------------------------------
if(LAMMPS_SOURCE_DIR)
  if(NOT EXISTS ${LAMMPS_SOURCE_DIR}/lammpsplugin.h)
    message(FATAL_ERROR "LAMMPS_SOURCE_DIR=${LAMMPS_SOURCE_DIR} has no lammpsplugin.h: give the src/ folder of a LAMMPS source tree")
  endif()
  find_package(MPI REQUIRED COMPONENTS CXX)
  string(TOUPPER ${LAMMPS_SIZES} sizes)
  add_library(riemannsphplugin MODULE
    src/riemann_sph_plugin.cpp
    src/atom_vec_sph_riemann.cpp
    src/pair_sph_riemann.cpp
    src/pair_sph_riemann_comm.cpp
    src/pair_sph_riemann_settings.cpp
    src/pair_sph_riemann_density.cpp
    src/pair_sph_riemann_walls.cpp
    src/pair_sph_riemann_list.cpp
    src/pair_sph_riemann_eval.cpp
    src/pair_sph_riemann_gradients.cpp
    src/pair_sph_riemann_viscosity.cpp
    src/fix_sph_riemann.cpp
    src/fix_sph_riemann_checks.cpp
    src/fix_sph_riemann_storage.cpp
    src/fix_sph_riemann_timestep.cpp
    src/compute_sph_riemann_atom.cpp
    src/sph_riemann_keywords.cpp
    src/sph_riemann_particle_states.cpp)
  target_include_directories(riemannsphplugin PRIVATE ${LAMMPS_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_compile_definitions(riemannsphplugin PRIVATE LAMMPS_${sizes})
  if(RIEMANN_SPH_PHYSICS STREQUAL "gas")
    target_compile_definitions(riemannsphplugin PRIVATE RIEMANN_SPH_GAS_ONLY)
  endif()
  target_link_libraries(riemannsphplugin PRIVATE riemann_sph_core MPI::MPI_CXX)
  target_compile_options(riemannsphplugin PRIVATE -Wall -Wextra -Wno-unused-parameter)
  # The plugin is closed on 'clear' before the atom style is deleted: keep it mapped.
  target_link_options(riemannsphplugin PRIVATE -Wl,-z,nodelete)
  set_target_properties(riemannsphplugin PROPERTIES PREFIX "" SUFFIX ".so")
else()
  message(STATUS "LAMMPS_SOURCE_DIR not set: building only the physics core and its tests")
endif()

# ---- tests -------------------------------------------------------------------
if(RIEMANN_SPH_TESTS)
  enable_testing()
  add_subdirectory(unittest)
endif()
