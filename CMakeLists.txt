# MAGI-SPH: builds magiplugin.so, a LAMMPS plugin, against a LAMMPS source
# tree (the headers must match the LAMMPS library the plugin is loaded into).
#   cmake -S . -B build -D LAMMPS_SOURCE_DIR=/path/to/lammps
cmake_minimum_required(VERSION 3.16)
project(magisph VERSION 0.1 LANGUAGES CXX)

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_BINARY_DIR)
  message(FATAL_ERROR "In-source builds are not allowed; use a build directory")
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(LAMMPS_SOURCE_DIR "" CACHE PATH "LAMMPS source tree (the folder holding src/ and cmake/)")
if(NOT EXISTS "${LAMMPS_SOURCE_DIR}/src/lammps.h")
  message(FATAL_ERROR "Set LAMMPS_SOURCE_DIR to a LAMMPS source tree (no src/lammps.h in '${LAMMPS_SOURCE_DIR}')")
endif()
# LAMMPS's own plugin interface: header path, MPI, integer sizes, OpenMP.
set(LAMMPS_HEADER_DIR "${LAMMPS_SOURCE_DIR}/src")
list(APPEND CMAKE_MODULE_PATH "${LAMMPS_SOURCE_DIR}/examples/plugins")
include(CheckIncludeFileCXX)
include(LAMMPSInterfaceCXX)

# The plain physics units: no LAMMPS headers, unit-tested alone.
file(GLOB MAGI_PHYSICS_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/physics/*.cpp)
if(MAGI_PHYSICS_SOURCES)
  add_library(magiphysics STATIC ${MAGI_PHYSICS_SOURCES})
else()
  add_library(magiphysics INTERFACE)
endif()
target_include_directories(magiphysics INTERFACE ${PROJECT_SOURCE_DIR}/src)
set_target_properties(magiphysics PROPERTIES POSITION_INDEPENDENT_CODE ON)

file(GLOB MAGI_STYLE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.cpp
  ${PROJECT_SOURCE_DIR}/src/activity/*.cpp)
add_library(magiplugin MODULE ${MAGI_STYLE_SOURCES})
target_link_libraries(magiplugin PRIVATE lammps magiphysics)
target_include_directories(magiplugin PRIVATE ${PROJECT_SOURCE_DIR}/src)
# no errno from sqrt: lets the compiler use the sqrt instruction inline
# (results unchanged; nothing here reads errno). No semantic interposition:
# nothing outside replaces the plugin's functions, so calls between them
# need not go through the PLT and small ones inline (the pair loop's mirror
# test; about 3 % of an HVI step)
# No fused multiply-adds (-ffp-contract=off; GCC's C++ default is 'fast'
# even with -std=c++17): the block loops' AVX2 and AVX-512 copies
# (simd_level.h) and MAGISPH_NATIVE then give the plain x86-64 build's bits.
target_compile_options(magiplugin PRIVATE -Wall -Wextra -Wno-unused-parameter -fno-math-errno -funroll-loops
  -fno-semantic-interposition -ffp-contract=off)
# The pair loop's block form (src/pair_magi_block.h, physics/sph_pair_block.h;
# the summation density's, pair_magi_sum.cpp, with Kernel::w_block)
# selects between values computed both ways; without -fno-trapping-math GCC
# will not compute a floating-point operation a branch might skip, and the
# loops stay scalar. The values are the same (nothing here reads the
# floating-point exception flags); only these files need it.
set_source_files_properties(${PROJECT_SOURCE_DIR}/src/pair_magi_eval.cpp
  ${PROJECT_SOURCE_DIR}/src/pair_magi_eval_particle.cpp ${PROJECT_SOURCE_DIR}/src/pair_magi_eval_corrected.cpp
  ${PROJECT_SOURCE_DIR}/src/pair_magi_sum.cpp PROPERTIES COMPILE_OPTIONS "-fno-trapping-math")
# MAGISPH_NATIVE=ON: the plugin for this machine's instruction set
# (-march=native: wider vectors for the pair loop; the library then runs
# only on CPUs like this one). Off by default: the build runs on any x86-64.
option(MAGISPH_NATIVE "Build for the host CPU's instruction set (-march=native)" OFF)
if(MAGISPH_NATIVE)
  target_compile_options(magiplugin PRIVATE -march=native)
endif()
# MAGISPH_VEC_REPORT=ON: the compiler's vectorisation report of the pair
# loop's files (-fopt-info-vec), for docs/performance.md; the code is the same
option(MAGISPH_VEC_REPORT "Print GCC's vectorisation report for the pair loop" OFF)
if(MAGISPH_VEC_REPORT)
  set_property(SOURCE ${PROJECT_SOURCE_DIR}/src/pair_magi_eval.cpp APPEND PROPERTY COMPILE_OPTIONS
    "-fopt-info-vec-optimized")
endif()
# nodelete: LAMMPS unloads plugins on 'clear' before it deletes the atom style
# object, whose code lives here; the library must stay mapped.
set_target_properties(magiplugin PROPERTIES PREFIX "" SUFFIX ".so"
  LINK_FLAGS "-rdynamic -Wl,-z,nodelete")

include(GNUInstallDirs)
install(TARGETS magiplugin LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/magisph)

option(MAGI_BUILD_TESTS "Build the GoogleTest unit tests of src/physics" ON)
if(MAGI_BUILD_TESTS AND EXISTS ${PROJECT_SOURCE_DIR}/tests/cpp/CMakeLists.txt)
  enable_testing()
  add_subdirectory(tests/cpp)
endif()
