# GoogleTest unit tests of the physics core, and the pytest suite that
# drives LAMMPS with the plugin loaded.
find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(test_core
  core/test_kernel.cpp
  core/test_eos.cpp
  core/test_riemann_acoustic.cpp
  core/test_riemann_exact.cpp
  core/test_heat_exchange.cpp
  core/test_strength.cpp
  core/test_gas_pair_terms.cpp
  core/test_material_file.cpp
  core/test_reconstruction.cpp
  core/test_riemann_two_shock.cpp
  core/test_gradient.cpp
  core/test_solid_gradient_terms.cpp
  core/test_solid_pair_terms.cpp
  core/test_neighbour_reach.cpp
  core/test_courant_limit.cpp
  core/test_artificial_stress.cpp
  core/test_wall_pressure.cpp
  core/test_volume_weights.cpp
  core/test_kernel_sampling.cpp
  core/test_correction_stiffness.cpp)
target_link_libraries(test_core PRIVATE riemann_sph_core GTest::gtest GTest::gtest_main)
gtest_discover_tests(test_core)

set(LAMMPS_BINARY_DIR "" CACHE PATH "Build folder of the host LAMMPS (lmp, liblammps.so)")
if(LAMMPS_SOURCE_DIR AND LAMMPS_BINARY_DIR)
  find_program(PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
  add_test(NAME pytest
    COMMAND ${PYTHON3} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(pytest PROPERTIES
    TIMEOUT 3000
    ENVIRONMENT "LAMMPS_PLUGIN_PATH=${CMAKE_BINARY_DIR};LAMMPS_BINARY_DIR=${LAMMPS_BINARY_DIR};LAMMPS_POTENTIALS=${PROJECT_SOURCE_DIR}/potentials;LD_LIBRARY_PATH=${LAMMPS_BINARY_DIR};PYTHONPATH=${LAMMPS_SOURCE_DIR}/../python;OMP_NUM_THREADS=1")
endif()
