cmake_minimum_required(VERSION 3.25)
project(flexwave VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FLEXWAVE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FLEXWAVE_BUILD_TESTS "Build the test suite" ON)
option(FLEXWAVE_BUILD_BENCH "Build the benchmarks" ON)

add_compile_options(-Wall -Wextra -Wpedantic)
if(FLEXWAVE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(spectra REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenMP REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
find_package(FlexwaveSuiteSparse REQUIRED)

# Eigen's own multithreading is off: parallel work is ours (OpenMP) or BLAS's.
add_compile_definitions(EIGEN_DONT_PARALLELIZE)

include(FlexwaveLibrary)

# One library per top folder; data flows core -> io -> linalg -> structure, fluid, transfer, ... ->
# pipeline -> cli.
flexwave_library(flexwave_core src/core DEPS Eigen3::Eigen)
# core/Version.hpp: the version from project(VERSION), for everything that prints or writes it.
configure_file(src/core/Version.hpp.in ${CMAKE_BINARY_DIR}/generated/core/Version.hpp @ONLY)
target_include_directories(flexwave_core PUBLIC ${CMAKE_BINARY_DIR}/generated)
find_package(nlohmann_json 3 REQUIRED)
find_package(assimp REQUIRED)  # STL/OBJ/PLY/OFF/glTF meshes (io/AssimpMeshReader.cpp)
pkg_check_modules(NETCDF REQUIRED IMPORTED_TARGET netcdf)  # Capytaine-layout .nc (io/NetcdfWriter.cpp)
flexwave_library(flexwave_io io DEPS flexwave_core PkgConfig::TOMLPP nlohmann_json::nlohmann_json
  assimp::assimp PkgConfig::NETCDF)
# The factorisations the kernels share: sparse Cholesky (CHOLMOD) and the dense complex LU (LAPACK).
find_package(LAPACK REQUIRED)
find_library(LAPACKE_LIBRARY lapacke REQUIRED)
flexwave_library(flexwave_linalg solver/linalg
  DEPS flexwave_core FlexwaveSuiteSparse::cholmod OpenMP::OpenMP_CXX ${LAPACKE_LIBRARY} LAPACK::LAPACK)
flexwave_library(flexwave_structure solver/structure
  DEPS flexwave_core flexwave_linalg Spectra::Spectra OpenMP::OpenMP_CXX)
flexwave_library(flexwave_fluid solver/fluid DEPS flexwave_core flexwave_linalg OpenMP::OpenMP_CXX)
flexwave_library(flexwave_hydrostatics hydrostatics DEPS flexwave_core flexwave_structure)
flexwave_library(flexwave_response solver/response DEPS flexwave_core flexwave_structure)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
flexwave_library(flexwave_transfer transfer DEPS flexwave_core flexwave_linalg flexwave_structure PkgConfig::IPOPT)
# Off-screen images (OSMesa: software OpenGL, no GPU or display) and plots (Cairo).
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
flexwave_library(flexwave_render render DEPS flexwave_core flexwave_io PkgConfig::OSMESA PkgConfig::CAIRO)
flexwave_library(flexwave_pipeline src/pipeline
  DEPS flexwave_io flexwave_structure flexwave_fluid flexwave_hydrostatics flexwave_response flexwave_transfer
       flexwave_render)
# The default case, embedded in the binary.
set(default_case_cpp ${CMAKE_BINARY_DIR}/generated/DefaultCase.cpp)
add_custom_command(OUTPUT ${default_case_cpp}
  COMMAND ${CMAKE_COMMAND} -DIN=${CMAKE_SOURCE_DIR}/cases/barge/case.toml -DOUT=${default_case_cpp}
          -DSYMBOL=default_case_toml -P ${CMAKE_SOURCE_DIR}/cmake/EmbedText.cmake
  DEPENDS ${CMAKE_SOURCE_DIR}/cases/barge/case.toml ${CMAKE_SOURCE_DIR}/cmake/EmbedText.cmake)
target_sources(flexwave_pipeline PRIVATE ${default_case_cpp})

# The commands (check, compare, render) on the stages, and the command line.
flexwave_library(flexwave_commands src/cli/commands DEPS flexwave_pipeline)
add_executable(flexwave src/cli/main.cpp)
target_link_libraries(flexwave PRIVATE flexwave_commands CLI11::CLI11)
install(TARGETS flexwave RUNTIME DESTINATION bin)

if(FLEXWAVE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FLEXWAVE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
