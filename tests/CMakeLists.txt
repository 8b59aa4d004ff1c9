# clamfoam integration tests: OpenFOAM cases run with clamfoam's solvers.
# Configured by the top-level Allwmake into build/tests; by hand:
#     cmake -S tests -B build/tests && ctest --test-dir build/tests
# The scripts source etc/bashrc themselves; the solvers must be built.
cmake_minimum_required(VERSION 3.16)
project(clamfoam_integration NONE)

enable_testing()

add_test(NAME openfoam.channelRKE
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/openfoam/run_channel.sh
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(openfoam.channelRKE PROPERTIES TIMEOUT 600)

add_test(NAME clamdem.dualLayerSlabDrop.quick
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/clamdem/slab_quick.sh
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(clamdem.dualLayerSlabDrop.quick PROPERTIES TIMEOUT 600)
