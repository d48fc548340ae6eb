cmake_minimum_required(VERSION 3.18)
project(sluice VERSION 0.1.0 LANGUAGES C)

option(SLUICE_OPENCL "Build the OpenCL backend" ON)
option(SLUICE_CUDA "Build the CUDA backend (not implemented yet)" OFF)
option(SLUICE_MPI "Build with MPI (not implemented yet)" OFF)
option(SLUICE_TESTS "Build the test suite" ON)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
# Bit-comparability (DESIGN.md 2): no contraction, no fast math, SSE arithmetic.
add_compile_options(-ffp-contract=off -fno-fast-math -Wall -Wextra -Wno-unused-parameter)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|i686")
  add_compile_options(-mfpmath=sse -msse2)
endif()
add_compile_definitions(_POSIX_C_SOURCE=200809L _DEFAULT_SOURCE)

find_package(PkgConfig REQUIRED)
pkg_check_modules(YAML REQUIRED IMPORTED_TARGET yaml-0.1)
pkg_check_modules(CMOCKA IMPORTED_TARGET cmocka)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(OpenMP COMPONENTS C)
if(SLUICE_OPENCL)
  find_package(OpenCL REQUIRED)
endif()
if(SLUICE_CUDA OR SLUICE_MPI)
  message(FATAL_ERROR "SLUICE_CUDA and SLUICE_MPI are planned (issues 6 and later) and not implemented yet")
endif()

# The kernel source, embedded into the binary so that it runs from any folder.
file(GLOB SL_KERNEL_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/kernels/*.h ${CMAKE_SOURCE_DIR}/kernels/*.cl)
add_custom_command(
  OUTPUT ${CMAKE_BINARY_DIR}/kernel_sources.c
  COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_BINARY_DIR}/kernel_sources.c -DDIR=${CMAKE_SOURCE_DIR}/kernels
          -P ${CMAKE_SOURCE_DIR}/cmake/embed_kernels.cmake
  DEPENDS ${SL_KERNEL_FILES} ${CMAKE_SOURCE_DIR}/cmake/embed_kernels.cmake
  COMMENT "Embedding kernels/ into kernel_sources.c")

# The C backend runs the kernel bodies in float32 and in float64: one object each.
foreach(prec f32 f64)
  add_library(sluice_cbackend_${prec} OBJECT backends/c/c_backend.c)
  target_include_directories(sluice_cbackend_${prec} PRIVATE include kernels)
  if(prec STREQUAL f64)
    target_compile_definitions(sluice_cbackend_${prec} PRIVATE SL_DOUBLE SL_CNAME_SUFFIX=f64)
  else()
    target_compile_definitions(sluice_cbackend_${prec} PRIVATE SL_CNAME_SUFFIX=f32)
  endif()
  set_target_properties(sluice_cbackend_${prec} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  if(OpenMP_C_FOUND)
    target_link_libraries(sluice_cbackend_${prec} PRIVATE OpenMP::OpenMP_C)
  endif()
endforeach()

set(SL_CORE_SOURCES
  src/scene.c src/output.c src/particles.c src/setup.c src/sim.c src/log.c
  src/analytic.c src/analyze.c
  backends/c/c_select.c
  ${CMAKE_BINARY_DIR}/kernel_sources.c)
if(SLUICE_OPENCL)
  list(APPEND SL_CORE_SOURCES backends/opencl/cl_backend.c)
endif()
add_library(sluice_core STATIC ${SL_CORE_SOURCES}
  $<TARGET_OBJECTS:sluice_cbackend_f32> $<TARGET_OBJECTS:sluice_cbackend_f64>)
target_include_directories(sluice_core PUBLIC include PRIVATE kernels src)
target_compile_definitions(sluice_core PUBLIC SLUICE_VERSION="${PROJECT_VERSION}"
  SLUICE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(sluice_core PUBLIC PkgConfig::YAML ${HDF5_C_LIBRARIES} m)
target_include_directories(sluice_core PUBLIC ${HDF5_C_INCLUDE_DIRS})
if(OpenMP_C_FOUND)
  target_link_libraries(sluice_core PUBLIC OpenMP::OpenMP_C)
endif()
if(SLUICE_OPENCL)
  target_compile_definitions(sluice_core PUBLIC SLUICE_HAVE_OPENCL CL_TARGET_OPENCL_VERSION=120)
  target_link_libraries(sluice_core PUBLIC OpenCL::OpenCL)
endif()

add_executable(sluice src/main.c)
target_link_libraries(sluice PRIVATE sluice_core)
target_include_directories(sluice PRIVATE src kernels)

add_executable(sluice_bench bench/bench.c)
target_link_libraries(sluice_bench PRIVATE sluice_core)
target_include_directories(sluice_bench PRIVATE src kernels)

if(SLUICE_TESTS)
  if(NOT CMOCKA_FOUND)
    message(FATAL_ERROR "cmocka not found: run tools/install-deps.sh (or configure with -DSLUICE_TESTS=OFF)")
  endif()
  enable_testing()
  add_subdirectory(tests)
endif()
