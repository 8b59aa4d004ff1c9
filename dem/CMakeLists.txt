# clamdem: the bonded-particle DEM engine of clamfoam (plain C++17, no OpenFOAM).
cmake_minimum_required(VERSION 3.18)
project(clamdem VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(OpenMP REQUIRED)

set(CLAMDEM_WARNINGS -Wall -Wextra -Wpedantic -Wshadow
)

# --- the library: every .cpp under src/ ------------------------------------
file(GLOB_RECURSE CLAMDEM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# The ABI stamp of the public headers (dem/core/abi.hpp): regenerated when a
# header changes, rewritten only when the stamp does.
file(GLOB_RECURSE CLAMDEM_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/*.hpp ${CMAKE_CURRENT_SOURCE_DIR}/include/*.h)
set(CLAMDEM_ABI_STAMP_HEADER ${CMAKE_BINARY_DIR}/include/dem/core/abi_stamp.hpp)
add_custom_command(OUTPUT ${CLAMDEM_ABI_STAMP_HEADER}
    COMMAND ${CMAKE_COMMAND} -DHEADER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/include -DOUT=${CLAMDEM_ABI_STAMP_HEADER}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/abi_stamp.cmake
    DEPENDS ${CLAMDEM_HEADERS} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/abi_stamp.cmake
    COMMENT "ABI stamp of dem/include")
add_library(clamdem SHARED ${CLAMDEM_SOURCES} ${CLAMDEM_ABI_STAMP_HEADER})
target_include_directories(clamdem PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_BINARY_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(clamdem PUBLIC Eigen3::Eigen yaml-cpp OpenMP::OpenMP_CXX)
target_compile_options(clamdem PRIVATE ${CLAMDEM_WARNINGS})
# Bit-reproducible physics: no fused multiply-add contraction differences
# between code paths, no fast-math.
set(CLAMDEM_FP_OPTIONS -ffp-contract=off)
target_compile_options(clamdem PUBLIC ${CLAMDEM_FP_OPTIONS})
# No errno from sqrt: it changes no value (IEEE results are the same), and a
# sqrt that may set errno is a branch, which keeps a loop scalar.
set(CLAMDEM_MATH_OPTIONS -fno-math-errno)
target_compile_options(clamdem PRIVATE ${CLAMDEM_MATH_OPTIONS})
# The vector passes of the bond kernel (src/bond/bond_block.cpp), of the
# contact kernel (src/contact/contact_block.cpp) and of the first half-step
# (src/sim/drift_block.cpp) use the widest vectors of the
# build machine. Only those files, which include no Eigen: with contraction
# off their vector code gives the same bits as a
# generic build; elsewhere -march=native would let Eigen's own packet code
# (3x3 products, the study's dense algebra) use FMA and change bits, and an
# inline function compiled both ways could be merged by the linker.
#
# Their loops are branch free in the source: every arm of a select is a value
# computed on every lane, with an operand that cannot raise (OpenFOAM traps
# invalid operations, division by zero and overflow: sigFpe). Three of GCC's
# passes undo that: partial redundancy elimination, code sinking and jump
# threading move operations into the arms of the selects, and a branch with
# a floating-point operation in it "could trap", so the loop stays scalar.
# AVX-512's masked operations hid this; on AVX2 the contact kernel, the bond
# history's rotation and the kicks ran scalar (session 11, Zen 3: (a) and (b)
# 1.75-1.8x slower than vectorised).
# Those passes are off in these files, so the loops vectorise on any vector
# width. They change no value (the same operations, -ftrapping-math kept);
# -fno-trapping-math would also vectorise them, but lets GCC compute
# operations that the source guards, and raise flags that OpenFOAM traps (the
# test "The force kernels raise no floating-point exception" fails with it).
# The rolling law's block form (constant_directional_torque.cpp) is written
# the same way and gets the same three options, but not -march=native: it
# includes Eigen.
set(CLAMDEM_KERNEL_FILES src/bond/bond_block.cpp src/contact/contact_block.cpp src/sim/drift_block.cpp)
set(CLAMDEM_SELECT_FILES src/contact/rolling/constant_directional_torque.cpp)
set(CLAMDEM_SELECT_OPTIONS "")
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    set(CLAMDEM_SELECT_OPTIONS -fno-tree-pre -fno-tree-sink -fno-thread-jumps)
endif()
set(CLAMDEM_KERNEL_OPTIONS ${CLAMDEM_SELECT_OPTIONS})
option(CLAMDEM_NATIVE "Compile the vector passes of the bond, contact and drift kernels for the build machine's CPU (-march=native)" ON)
if(CLAMDEM_NATIVE)
    list(APPEND CLAMDEM_KERNEL_OPTIONS -march=native)
endif()
set_source_files_properties(${CLAMDEM_KERNEL_FILES} PROPERTIES COMPILE_OPTIONS "${CLAMDEM_KERNEL_OPTIONS}")
set_source_files_properties(${CLAMDEM_SELECT_FILES} PROPERTIES COMPILE_OPTIONS "${CLAMDEM_SELECT_OPTIONS}")
# Eigen and yaml-cpp parsed once for the library's files (build time only:
# the kernels, with options of their own, go without).
target_precompile_headers(clamdem PRIVATE <Eigen/Dense> <yaml-cpp/yaml.h>)
set_source_files_properties(${CLAMDEM_KERNEL_FILES} ${CLAMDEM_SELECT_FILES} PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
# Calls inside the shared library bind locally (no PLT), so the force kernels
# inline across functions.
target_compile_options(clamdem PRIVATE -fno-semantic-interposition)

# --- the command-line tool -------------------------------------------------
file(GLOB CLAMDEM_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/apps/clamdem/*.cpp)
add_executable(clamdem_exe ${CLAMDEM_APP_SOURCES})
set_target_properties(clamdem_exe PROPERTIES OUTPUT_NAME clamdem)
target_link_libraries(clamdem_exe PRIVATE clamdem)
target_compile_options(clamdem_exe PRIVATE ${CLAMDEM_WARNINGS})

# --- tests -----------------------------------------------------------------
option(CLAMDEM_TESTS "Build the Catch2 unit tests" ON)
if(CLAMDEM_TESTS)
    find_package(Catch2 2 REQUIRED)
    include(CTest)
    include(Catch)
    file(GLOB_RECURSE CLAMDEM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*.cpp)
    add_executable(clamdem_tests ${CLAMDEM_TEST_SOURCES})
    target_link_libraries(clamdem_tests PRIVATE clamdem Catch2::Catch2)
    target_compile_options(clamdem_tests PRIVATE ${CLAMDEM_WARNINGS})
    # Catch2's single header compiled once for all the test files (main.cpp
    # defines CATCH_CONFIG_MAIN before it includes the header, so it goes without).
    target_precompile_headers(clamdem_tests PRIVATE <catch2/catch.hpp> <Eigen/Dense> <yaml-cpp/yaml.h>)
    set_source_files_properties(tests/main.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
    target_compile_definitions(clamdem_tests PRIVATE
        CLAMDEM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/tests/data"
        CLAMDEM_REFERENCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../tutorials/clamdem/calibration/tables"
        CLAMDEM_MEASUREMENTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../tutorials/clamdem/measurements"
        CLAMDEM_HIDDEN_DIR="${CMAKE_BINARY_DIR}/hidden_effects"
        CLAMDEM_EXE="$<TARGET_FILE:clamdem_exe>")
    # Some tests run the clamdem tool itself.
    add_dependencies(clamdem_tests clamdem_exe)
    # One CTest entry per Catch2 test case, so a failure names its test.
    catch_discover_tests(clamdem_tests TEST_PREFIX "dem." WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
    # The hidden-effect tests of compare/diagnose (tests/study/test_hidden_effects.cpp):
    # hidden Catch2 cases that run the simulator, sharing one run cache that
    # the fixture primes (75-120 s on 2 cores), then up to 2 min per case.
    set(CLAMDEM_HIDDEN_CASES measurement_chain orientation_scatter size_mass_scatter air_drag null omission confounding)
    add_test(NAME dem.hiddenEffects.fixture COMMAND clamdem_tests "hidden effects: fixture")
    # COST: the longest tests start first, so the short ones fill the other slots.
    set_tests_properties(dem.hiddenEffects.fixture PROPERTIES FIXTURES_SETUP hidden_effects TIMEOUT 1500 COST 1000)
    foreach(c ${CLAMDEM_HIDDEN_CASES})
        add_test(NAME dem.hiddenEffects.${c} COMMAND clamdem_tests "hidden effects: ${c}")
        set_tests_properties(dem.hiddenEffects.${c} PROPERTIES FIXTURES_REQUIRED hidden_effects TIMEOUT 1200 COST 500)
    endforeach()
    set_tests_properties(dem.hiddenEffects.orientation_scatter PROPERTIES COST 900 TIMEOUT 1200)
    # The ABI stamp's script (dem/core/abi.hpp).
    add_test(NAME dem.abiStamp COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/tests/check_abi_stamp.sh ${CMAKE_COMMAND}
                                       ${CMAKE_CURRENT_SOURCE_DIR}/cmake/abi_stamp.cmake)
    # The force kernels' and the rolling law's marked loops vectorise with the
    # flags they are built with (GCC's own report; see CLAMDEM_KERNEL_OPTIONS
    # and CLAMDEM_SELECT_OPTIONS above: the same variables as the library's). An optimised build only: at -O0 nothing
    # vectorises.
    string(TOUPPER "${CMAKE_BUILD_TYPE}" CLAMDEM_BT)
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CLAMDEM_BT MATCHES "^(RELEASE|RELWITHDEBINFO)$")
        string(JOIN " " CLAMDEM_BASE_FLAGS ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${CLAMDEM_BT}} -std=c++17 -fPIC
               ${CLAMDEM_FP_OPTIONS} ${CLAMDEM_MATH_OPTIONS} ${OpenMP_CXX_FLAGS}
               -I${CMAKE_CURRENT_SOURCE_DIR}/include -I${CMAKE_CURRENT_SOURCE_DIR})
        get_target_property(CLAMDEM_EIGEN_INC Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
        list(TRANSFORM CLAMDEM_EIGEN_INC PREPEND -isystem OUTPUT_VARIABLE CLAMDEM_EIGEN_FLAGS)
        string(JOIN " " CLAMDEM_KERNEL_FLAGS ${CLAMDEM_BASE_FLAGS} ${CLAMDEM_KERNEL_OPTIONS})
        string(JOIN " " CLAMDEM_SELECT_FLAGS ${CLAMDEM_BASE_FLAGS} ${CLAMDEM_EIGEN_FLAGS} ${CLAMDEM_SELECT_OPTIONS})
        list(TRANSFORM CLAMDEM_KERNEL_FILES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/ OUTPUT_VARIABLE CLAMDEM_KERNEL_PATHS)
        list(TRANSFORM CLAMDEM_SELECT_FILES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/ OUTPUT_VARIABLE CLAMDEM_SELECT_PATHS)
        add_test(NAME dem.kernelsVectorise
                 COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/tests/check_vectorised.sh ${CMAKE_CXX_COMPILER}
                         "${CLAMDEM_KERNEL_FLAGS}" ${CLAMDEM_KERNEL_PATHS}
                         --flags "${CLAMDEM_SELECT_FLAGS}" ${CLAMDEM_SELECT_PATHS})
    endif()
endif()
