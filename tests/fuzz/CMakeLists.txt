# fuzz_scene: the libFuzzer target of the scene loader (configured with -DSLUICE_FUZZ=ON and
# CMAKE_C_COMPILER=clang; tools/fuzz.sh builds and runs it).
add_executable(fuzz_scene fuzz_scene.c)
target_link_libraries(fuzz_scene PRIVATE sluice_core)
target_include_directories(fuzz_scene PRIVATE ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR}/kernels)
target_compile_options(fuzz_scene PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_scene PRIVATE -fsanitize=fuzzer)
