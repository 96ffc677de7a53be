# libFuzzer targets; configure with clang: CXX=clang++ cmake -DRC_FUZZ=ON (see scripts/fuzz.sh).
add_executable(fuzz_frontend frontend_fuzz.cpp)
target_include_directories(fuzz_frontend PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_options(fuzz_frontend PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_frontend PRIVATE -fsanitize=fuzzer)
target_link_libraries(fuzz_frontend PRIVATE rc_sema)
