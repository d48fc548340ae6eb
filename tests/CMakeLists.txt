# Every tests/test_*.c is one cmocka executable and one ctest test, run from the build folder.
file(GLOB SL_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.c)
foreach(src ${SL_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE sluice_core PkgConfig::CMOCKA)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR}/kernels)
  target_compile_definitions(${name} PRIVATE
    SL_TEST_SOURCE_DIR="${CMAKE_SOURCE_DIR}" SL_TEST_BINARY="$<TARGET_FILE:sluice>")
  add_test(NAME ${name} COMMAND ${name})
  # passive OpenMP waits: spinning threads starve each other on a shared 2-core machine
  set_tests_properties(${name} PROPERTIES TIMEOUT 1800 SKIP_RETURN_CODE 77
                       ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")
endforeach()
# the OpenCL kernels of every flavour test_bitequal builds compile without a warning on PoCL
set_tests_properties(test_bitequal PROPERTIES
                     ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE;SLUICE_CL_OPTIONS=-Werror")

# the same comparisons against the CUDA backend: skipped (exit 77) without a CUDA device
if(SL_WITH_CUDA)
  add_test(NAME test_bitequal_cuda COMMAND test_bitequal cuda)
  set_tests_properties(test_bitequal_cuda PROPERTIES TIMEOUT 1800 SKIP_RETURN_CODE 77
                       ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")
endif()
if(SL_WITH_CUDA)
  add_test(NAME cuda_ptx_exact COMMAND ${CMAKE_COMMAND}
           "-DPTX=$<TARGET_OBJECTS:sluice_cuda_ptx_f32>;$<TARGET_OBJECTS:sluice_cuda_ptx_f64>"
           -P ${CMAKE_CURRENT_SOURCE_DIR}/check_ptx.cmake)
endif()
