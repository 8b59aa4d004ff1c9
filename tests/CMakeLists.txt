# clamfoam integration tests: OpenFOAM cases run with clamfoam's solvers.
# Configured by the top-level Allwmake into build/tests; by hand:
#     cmake -S tests -B build/tests && ctest --test-dir build/tests
# The scripts source etc/bashrc themselves; the solvers must be built.
cmake_minimum_required(VERSION 3.16)
project(clamfoam_integration LANGUAGES CXX)

enable_testing()

# The surface-load mapping of the coupling library, without OpenFOAM:
# conservation of force and moment, the nearest-particle locator against
# brute force, and known pressure loads (uniform, linear).
add_executable(test_surface_load_map
    coupling/test_surface_load_map.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/../src/demCoupling/bridge/surface_load_map.cpp)
target_include_directories(test_surface_load_map PRIVATE
    ${CMAKE_CURRENT_SOURCE_DIR}/../src/demCoupling/bridge)
set_target_properties(test_surface_load_map PROPERTIES
    CXX_STANDARD 11 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_compile_options(test_surface_load_map PRIVATE -Wall -Wextra)
add_test(NAME coupling.surfaceLoadMap COMMAND test_surface_load_map)
set_tests_properties(coupling.surfaceLoadMap PROPERTIES TIMEOUT 60)

# The DEM bridge's per-fluid-step calls make no heap allocation after the
# first step. It links the libclamdem that Allwmake built (build/dem).
set(CLAMDEM_BUILD_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../build/dem CACHE PATH "build folder of dem/ (libclamdem)")
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(OpenMP REQUIRED)
set(CLAMFOAM_BRIDGE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../src/demCoupling/bridge)
add_executable(test_bridge_allocation
    coupling/test_bridge_allocation.cpp
    ${CLAMFOAM_BRIDGE_DIR}/dem_bridge.cpp
    ${CLAMFOAM_BRIDGE_DIR}/surface_load_map.cpp)
target_include_directories(test_bridge_allocation PRIVATE
    ${CLAMFOAM_BRIDGE_DIR}
    ${CMAKE_CURRENT_SOURCE_DIR}/../dem/include
    ${CLAMDEM_BUILD_DIR}/include
    ${CMAKE_CURRENT_SOURCE_DIR}/../dem/tests)  # count_allocations.hpp
set_target_properties(test_bridge_allocation PROPERTIES
    CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_compile_options(test_bridge_allocation PRIVATE -Wall -Wextra -ffp-contract=off)
target_link_libraries(test_bridge_allocation PRIVATE
    ${CLAMDEM_BUILD_DIR}/lib/libclamdem.so Eigen3::Eigen yaml-cpp OpenMP::OpenMP_CXX)
add_test(NAME coupling.bridgeAllocation COMMAND test_bridge_allocation)
set_tests_properties(coupling.bridgeAllocation PROPERTIES TIMEOUT 120)

add_test(NAME openfoam.channelRKE
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/openfoam/run_channel.sh
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(openfoam.channelRKE PROPERTIES TIMEOUT 600)

# The Allrun scripts' command lines: unknown options, --help, missing values
# (nothing is run).
add_test(NAME tutorials.allrunOptions
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tutorials/allrun_options.sh
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(tutorials.allrunOptions PROPERTIES TIMEOUT 300)

add_test(NAME clamdem.dualLayerSlabDrop.quick
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/clamdem/slab_quick.sh
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(clamdem.dualLayerSlabDrop.quick PROPERTIES TIMEOUT 600)

# The jet tutorial in quick mode (11 coupled steps): mapping conservation,
# serial vs 2 ranks (clam load 1e-6, same broken bonds), DEM restart.
add_test(NAME openfoam.clamJet.quick
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/openfoam/run_clamJet.sh
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(openfoam.clamJet.quick PROPERTIES TIMEOUT 600)

# The unresolved (Model A) coupling: a settling sphere against each drag
# law's terminal velocity (Gidaspow against Schiller-Naumann), a fixed bed
# against Ergun, the fluid-particle momentum balance, serial vs 2 ranks.
add_test(NAME openfoam.unresolved
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/openfoam/run_unresolved.sh
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(openfoam.unresolved PROPERTIES TIMEOUT 300)

# The clam builder and the drop test from the command line (coarse clam,
# 130 cm): density and overlap targets, impulse and momentum balance.
add_test(NAME clamdem.clamDrop.quick
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/clamdem/clam_drop_quick.sh
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(clamdem.clamDrop.quick PROPERTIES TIMEOUT 600)

# clamdem drop-batch on the coarse clam (2 heights x 2 specimens): outputs,
# Table 3 column, measured below raw, and a second call fully cached.
add_test(NAME clamdem.clamDrop.batch
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/clamdem/drop_batch_quick.sh
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(clamdem.clamDrop.batch PROPERTIES TIMEOUT 600)

# The calibration chain on the DEM drop test (tutorials/clamdem/calibration/
# drop_chain.yaml): PB -> steepest -> BBD -> optimum -> verification within the
# target uncertainty; about 3-4 min on 2 cores.
add_test(NAME clamdem.calibration.dropChain
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/clamdem/calibration_drop_quick.sh
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
# COST: the longest test starts first (on a fresh clone CTest has no timings
# of its own and would start it last, leaving a core idle while it runs).
set_tests_properties(clamdem.calibration.dropChain PROPERTIES TIMEOUT 900 COST 2000)

# --- jet case tests ---
# Stagnation check: a 5 MPa round water jet on a rigid plate at 2 nozzle
# diameters (axisymmetric, demPimpleFoam without coupling): plate-centre
# pressure / inlet total pressure = 1.00 +- 0.03; about 1 min on 2 cores.
add_test(NAME openfoam.jetPlate.stagnation
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/openfoam/run_jetPlate.sh
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(openfoam.jetPlate.stagnation PROPERTIES TIMEOUT 300)
