add_executable(bench_frontend frontend_bench.cpp)
target_include_directories(bench_frontend PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(bench_frontend PRIVATE rc_sema benchmark::benchmark)
target_compile_definitions(bench_frontend PRIVATE RC_CORPUS_DIR="${PROJECT_SOURCE_DIR}/../shared/corpus"
  RC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(bench_check check_bench.cpp)
target_include_directories(bench_check PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(bench_check PRIVATE rc_check benchmark::benchmark)

add_executable(bench_semantics semantics_bench.cpp)
target_include_directories(bench_semantics PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(bench_semantics PRIVATE rc_semantics benchmark::benchmark)

add_executable(bench_refinement refinement_bench.cpp)
target_include_directories(bench_refinement PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(bench_refinement PRIVATE rc_check benchmark::benchmark)

add_executable(bench_sim sim_bench.cpp)
target_include_directories(bench_sim PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(bench_sim PRIVATE rc_sim benchmark::benchmark)
