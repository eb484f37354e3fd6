cmake_minimum_required(VERSION 3.18)
project(LIGGGHTS_ICE VERSION 0.1.0 LANGUAGES C CXX)

# LIGGGHTS-ICE: bonded-sphere sea ice for the LIGGGHTS 3.8 engine.
# Builds the engine (fetched, never committed here) with the package's styles compiled in.

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 11)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# ccache with paths taken relative to the build folder: a fresh clone or a second build folder
# reuses the cache (the engine's __FILE__ names would otherwise differ)
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CMAKE_COMMAND}" -E env "CCACHE_BASEDIR=${CMAKE_BINARY_DIR}" "${CCACHE_PROGRAM}")
endif()

set(_ice_hint "Run scripts/setup (installs the Debian packages this project needs) and configure again.")
find_package(MPI COMPONENTS C CXX)
if(NOT MPI_FOUND)
  message(FATAL_ERROR "MPI (Open MPI) not found. ${_ice_hint}")
endif()
find_package(VTK 9 COMPONENTS CommonCore CommonDataModel CommonExecutionModel FiltersCore
  IOLegacy IOXML IOParallelXML ParallelCore ParallelMPI QUIET)
if(NOT VTK_FOUND)
  message(FATAL_ERROR "VTK 9 not found (Debian package libvtk9-dev). ${_ice_hint}")
endif()
find_package(JPEG)
if(NOT JPEG_FOUND)
  message(FATAL_ERROR "libjpeg not found (Debian package libjpeg-dev). ${_ice_hint}")
endif()
find_package(Eigen3 3.3 NO_MODULE)
if(NOT Eigen3_FOUND)
  message(FATAL_ERROR "Eigen 3 not found (Debian package libeigen3-dev). ${_ice_hint}")
endif()

find_package(PkgConfig QUIET)
if(PKG_CONFIG_FOUND)
  pkg_check_modules(FFTW3 QUIET IMPORTED_TARGET fftw3)
endif()
if(NOT FFTW3_FOUND)
  message(FATAL_ERROR "FFTW 3 not found (Debian package libfftw3-dev, with pkg-config). ${_ice_hint}")
endif()

include(cmake/LiggghtsEngine.cmake)

file(GLOB ICE_PACKAGE_FILES CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/src/*.cpp" "${PROJECT_SOURCE_DIR}/src/*.h")
ice_stage_package_files(ICE_PACKAGE_SOURCES ${ICE_PACKAGE_FILES})
ice_generate_styles()

# The engine is third-party code: build it quietly; the package keeps its warnings.
set_source_files_properties(${ICE_ENGINE_SOURCES} ${ICE_MAIN_SOURCE} PROPERTIES COMPILE_OPTIONS "-w")
# -fno-math-errno: vector roots without the errno branch (the bond loop's SIMD batches);
# -ffp-contract=off: no fused multiply-adds, so the AVX2 build of the batches gives the same
# numbers, bit for bit, as the baseline one and the unit tests (fracture amplifies round-off);
# -fno-semantic-interposition: a file's own functions are called directly and may be inlined,
# not through the shared library's PLT (the engine's styles are not meant to be interposed)
set_source_files_properties(${ICE_PACKAGE_SOURCES} PROPERTIES COMPILE_OPTIONS
                            "-Wall;-Wextra;-Wno-unused-parameter;-Wno-psabi;-fno-math-errno;-ffp-contract=off;-fno-semantic-interposition")

add_library(liggghts_ice SHARED ${ICE_ENGINE_SOURCES} ${ICE_PACKAGE_SOURCES})
target_include_directories(liggghts_ice PUBLIC "${ICE_STAGE_DIR}")
target_compile_definitions(liggghts_ice PUBLIC LAMMPS_VTK LAMMPS_JPEG)
target_link_libraries(liggghts_ice PUBLIC MPI::MPI_CXX ${VTK_LIBRARIES} JPEG::JPEG Eigen3::Eigen PkgConfig::FFTW3)
vtk_module_autoinit(TARGETS liggghts_ice MODULES ${VTK_LIBRARIES})

add_executable(liggghts "${ICE_MAIN_SOURCE}")
target_link_libraries(liggghts PRIVATE liggghts_ice)
set_target_properties(liggghts PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")

# ice-wave: the seed's transmitted wave from the incident one (header-only solvers in src/)
add_executable(ice-wave tools/ice_wave.cpp)
target_include_directories(ice-wave PRIVATE "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(ice-wave PRIVATE Eigen3::Eigen)
set_target_properties(ice-wave PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin" CXX_STANDARD 11)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
