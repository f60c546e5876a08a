cmake_minimum_required(VERSION 3.18)
project(holdfast LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
# The AD Jacobian's fixed-length derivative loops vectorise to the machine's widest registers: on this
# machine's AVX-512 a Jacobian costs 40-45 % less time than with the x86-64 baseline (docs/speed.md). The
# binary then runs only on processors with the build machine's instruction set: turn it off to build for
# another one. Multiplies and adds are not fused (the width is the gain, not FMA), so the results are the
# baseline's to the bit, as PETSc's own code computes them.
option(HOLDFAST_NATIVE "Compile for the instruction set of the build machine (-march=native)" ON)
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-march=native HOLDFAST_HAS_MARCH_NATIVE)
if(HOLDFAST_NATIVE AND HOLDFAST_HAS_MARCH_NATIVE)
  add_compile_options(-march=native -ffp-contract=off)
endif()

find_package(MPI REQUIRED COMPONENTS C CXX)
find_package(PkgConfig REQUIRED)
pkg_check_modules(PETSC REQUIRED IMPORTED_TARGET PETSc>=3.18)
find_package(Sacado CONFIG REQUIRED)
find_package(SUNDIALS CONFIG REQUIRED)
find_path(METIS_INCLUDE_DIR metis.h REQUIRED)
find_library(METIS_LIBRARY metis REQUIRED)
find_package(GTest REQUIRED)
# PETSc's HDF5 viewer header includes hdf5.h from Debian's MPI build of HDF5.
find_path(HDF5_MPI_INCLUDE_DIR hdf5.h PATHS /usr/include/hdf5/openmpi NO_DEFAULT_PATH REQUIRED)
find_library(HDF5_MPI_LIBRARY hdf5_openmpi REQUIRED)

# Sacado's forward-mode Fad types are headers; Teuchos' core library resolves their debug hooks.
add_library(sacado_headers INTERFACE)
target_include_directories(sacado_headers SYSTEM INTERFACE ${Sacado_INCLUDE_DIRS} ${Sacado_TPL_INCLUDE_DIRS})
target_link_libraries(sacado_headers INTERFACE trilinos_sacado trilinos_teuchoscore)

# Three libraries, so that the layering is the compiler's to enforce, not a convention:
#   holdfast_core   mesh, assembly, solvers, io: sees include/ only, never models/;
#   holdfast_models the physics (models/): sees the core's public headers, not its solvers or io;
#   holdfast_app    the composition root (src/app): the registry of models, the run, main.
file(GLOB_RECURSE CORE_SOURCES CONFIGURE_DEPENDS src/mesh/*.cpp src/assembly/*.cpp src/solvers/*.cpp
     src/io/*.cpp)
add_library(holdfast_core ${CORE_SOURCES})
target_include_directories(holdfast_core PUBLIC include PRIVATE ${METIS_INCLUDE_DIR})
target_include_directories(holdfast_core SYSTEM PUBLIC ${HDF5_MPI_INCLUDE_DIR})
target_compile_options(holdfast_core PUBLIC -Wall -Wextra)
target_link_libraries(holdfast_core PUBLIC PkgConfig::PETSC MPI::MPI_CXX MPI::MPI_C sacado_headers
                      PRIVATE ${METIS_LIBRARY} ${HDF5_MPI_LIBRARY})

file(GLOB_RECURSE MODEL_SOURCES CONFIGURE_DEPENDS models/*.cpp)
add_library(holdfast_models ${MODEL_SOURCES})
target_include_directories(holdfast_models PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(holdfast_models PUBLIC holdfast_core)

file(GLOB APP_SOURCES CONFIGURE_DEPENDS src/app/*.cpp)
list(FILTER APP_SOURCES EXCLUDE REGEX "src/app/main.cpp$")
add_library(holdfast_app ${APP_SOURCES})
target_link_libraries(holdfast_app PUBLIC holdfast_models holdfast_core SUNDIALS::ida_shared
                      SUNDIALS::nvecpetsc_shared SUNDIALS::sunnonlinsolpetscsnes_shared)

add_executable(holdfast src/app/main.cpp)
target_link_libraries(holdfast PRIVATE holdfast_app)

enable_testing()
add_subdirectory(tests)
