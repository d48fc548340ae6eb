# The CUDA backend: kernels/*.cl compiled by nvcc (through kernels/portable.h), once per precision.
# Bit-comparability with the C backend (DESIGN.md 2): no fused multiply-add, IEEE-rounded
# division and square root, denormals kept.
set(SL_CUDA_EXACT --fmad=false -prec-div=true -prec-sqrt=true -ftz=false)
# host code: the same warnings as the C code, as errors; nvcc's own warnings too
set(SL_CUDA_WARN -Werror=all-warnings "-Xcompiler=-Wall,-Wextra,-Wno-unused-parameter,-Werror")

foreach(prec f32 f64)
  add_library(sluice_cuda_${prec} OBJECT cuda_backend.cu)
  target_include_directories(sluice_cuda_${prec} PRIVATE ${CMAKE_SOURCE_DIR}/include
    ${CMAKE_SOURCE_DIR}/kernels ${CMAKE_SOURCE_DIR}/backends/common ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(sluice_cuda_${prec} PRIVATE ${SL_CUDA_EXACT} ${SL_CUDA_WARN})
  if(prec STREQUAL f64)
    target_compile_definitions(sluice_cuda_${prec} PRIVATE SL_DOUBLE SL_CNAME_SUFFIX=f64)
  else()
    target_compile_definitions(sluice_cuda_${prec} PRIVATE SL_CNAME_SUFFIX=f32)
  endif()
  set_target_properties(sluice_cuda_${prec} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endforeach()

add_library(sluice_cuda_devices OBJECT cuda_devices.cu)
target_include_directories(sluice_cuda_devices PRIVATE ${CMAKE_SOURCE_DIR}/include)
target_compile_options(sluice_cuda_devices PRIVATE ${SL_CUDA_EXACT} ${SL_CUDA_WARN})
set_target_properties(sluice_cuda_devices PROPERTIES POSITION_INDEPENDENT_CODE ON)

# PTX of the same translation unit, read by the test cuda_ptx_exact (tests/check_ptx.cmake): it
# proves without a GPU that the flags above reached the kernels (no fused multiply-add, no
# approximate division or square root, no flush to zero).
foreach(prec f32 f64)
  add_library(sluice_cuda_ptx_${prec} OBJECT cuda_backend.cu)
  set_target_properties(sluice_cuda_ptx_${prec} PROPERTIES CUDA_PTX_COMPILATION ON
                        CUDA_ARCHITECTURES 90-virtual)
  target_include_directories(sluice_cuda_ptx_${prec} PRIVATE ${CMAKE_SOURCE_DIR}/include
    ${CMAKE_SOURCE_DIR}/kernels ${CMAKE_SOURCE_DIR}/backends/common ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(sluice_cuda_ptx_${prec} PRIVATE ${SL_CUDA_EXACT})
  if(prec STREQUAL f64)
    target_compile_definitions(sluice_cuda_ptx_${prec} PRIVATE SL_DOUBLE SL_CNAME_SUFFIX=f64)
  else()
    target_compile_definitions(sluice_cuda_ptx_${prec} PRIVATE SL_CNAME_SUFFIX=f32)
  endif()
endforeach()
add_custom_target(sluice_cuda_ptx ALL DEPENDS sluice_cuda_ptx_f32 sluice_cuda_ptx_f64)
