# CMake generated Testfile for 
# Source directory: /work/main/tests
# Build directory: /work/main/build/tests
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
add_test(test_bitequal "/work/main/build/tests/test_bitequal")
set_tests_properties(test_bitequal PROPERTIES  SKIP_RETURN_CODE "77" TIMEOUT "1200" _BACKTRACE_TRIPLES "/work/main/tests/CMakeLists.txt;10;add_test;/work/main/tests/CMakeLists.txt;0;")
add_test(test_cli "/work/main/build/tests/test_cli")
set_tests_properties(test_cli PROPERTIES  SKIP_RETURN_CODE "77" TIMEOUT "1200" _BACKTRACE_TRIPLES "/work/main/tests/CMakeLists.txt;10;add_test;/work/main/tests/CMakeLists.txt;0;")
add_test(test_kernels "/work/main/build/tests/test_kernels")
set_tests_properties(test_kernels PROPERTIES  SKIP_RETURN_CODE "77" TIMEOUT "1200" _BACKTRACE_TRIPLES "/work/main/tests/CMakeLists.txt;10;add_test;/work/main/tests/CMakeLists.txt;0;")
add_test(test_output "/work/main/build/tests/test_output")
set_tests_properties(test_output PROPERTIES  SKIP_RETURN_CODE "77" TIMEOUT "1200" _BACKTRACE_TRIPLES "/work/main/tests/CMakeLists.txt;10;add_test;/work/main/tests/CMakeLists.txt;0;")
add_test(test_scene "/work/main/build/tests/test_scene")
set_tests_properties(test_scene PROPERTIES  SKIP_RETURN_CODE "77" TIMEOUT "1200" _BACKTRACE_TRIPLES "/work/main/tests/CMakeLists.txt;10;add_test;/work/main/tests/CMakeLists.txt;0;")
