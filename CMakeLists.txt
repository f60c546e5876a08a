cmake_minimum_required(VERSION 3.18)
project(holdfast LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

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

file(GLOB_RECURSE CORE_SOURCES CONFIGURE_DEPENDS src/*.cpp models/*.cpp)
list(FILTER CORE_SOURCES EXCLUDE REGEX "src/app/main.cpp$")
add_library(holdfast_core ${CORE_SOURCES})
target_include_directories(holdfast_core PUBLIC include ${CMAKE_SOURCE_DIR} ${METIS_INCLUDE_DIR})
target_include_directories(holdfast_core SYSTEM PUBLIC ${HDF5_MPI_INCLUDE_DIR})
target_compile_options(holdfast_core PUBLIC -Wall -Wextra)
target_link_libraries(holdfast_core PUBLIC PkgConfig::PETSC MPI::MPI_CXX MPI::MPI_C sacado_headers
                      ${METIS_LIBRARY} SUNDIALS::ida_shared SUNDIALS::nvecpetsc_shared
                      SUNDIALS::sunnonlinsolpetscsnes_shared ${HDF5_MPI_LIBRARY})

add_executable(holdfast src/app/main.cpp)
target_link_libraries(holdfast PRIVATE holdfast_core)

enable_testing()
add_subdirectory(tests)
