find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary per folder under tests/ (syntax, sema, cli, corpus); sources are globbed.
# The corpus is reached through ../shared/corpus from the project root; tests skip when absent.
set(RC_CORPUS_DIR "${PROJECT_SOURCE_DIR}/../shared/corpus")
function(rc_test_binary dir)
  cmake_parse_arguments(ARG "" "LABEL" "DEPS" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT srcs)
    return()
  endif()
  add_executable(test_${dir} ${srcs})
  target_include_directories(test_${dir} PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(test_${dir} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(test_${dir} PRIVATE
    RC_CORPUS_DIR="${RC_CORPUS_DIR}"
    RC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    RC_ROBOCHART_BIN="$<TARGET_FILE:robochart>")
  add_dependencies(test_${dir} robochart)
  gtest_discover_tests(test_${dir} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${ARG_LABEL} TIMEOUT 1800)
endfunction()

rc_test_binary(syntax LABEL quick DEPS rc_syntax)
rc_test_binary(sema LABEL quick DEPS rc_sema)
rc_test_binary(cli LABEL quick DEPS rc_sema nlohmann_json::nlohmann_json)
rc_test_binary(corpus LABEL corpus DEPS rc_semantics rc_sema nlohmann_json::nlohmann_json)
rc_test_binary(check LABEL quick DEPS rc_check)
rc_test_binary(csp LABEL quick DEPS rc_csp)
rc_test_binary(semantics LABEL quick DEPS rc_semantics)
rc_test_binary(semantics_values LABEL quick DEPS rc_semantics)
rc_test_binary(codegen LABEL codegen DEPS rc_codegen rc_sema)
rc_test_binary(sim LABEL quick DEPS rc_sim)
rc_test_binary(diagram LABEL quick DEPS rc_diagram rc_sema)
rc_test_binary(verify LABEL quick DEPS rc_verify rc_sema)

# The generated-code corpus test builds all modules in one folder of the build tree (kept, so a
# rerun recompiles nothing). Its long suite is a ctest of its own with the label `long`, left out
# of `make test` and run by `make test-long`.
target_compile_definitions(test_codegen PRIVATE RC_TEST_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/codegen-work")
add_test(NAME codegen_corpus_long COMMAND test_codegen --gtest_filter=CodegenCorpusLong.*)
set_tests_properties(codegen_corpus_long PROPERTIES LABELS long ENVIRONMENT RC_CODEGEN_LONG=1 TIMEOUT 3600)

# The hostile-input suite (tests/hostile): its short slice is in the default run; the full sizes
# are a ctest of their own with the label `long` (HostileLong is instantiated only when
# RC_HOSTILE_LONG is set, as that ctest sets it).
rc_test_binary(hostile LABEL hostile DEPS rc_common nlohmann_json::nlohmann_json)
add_test(NAME hostile_long COMMAND test_hostile --gtest_filter=*/HostileLong.*)
set_tests_properties(hostile_long PROPERTIES LABELS long ENVIRONMENT RC_HOSTILE_LONG=1 TIMEOUT 7200)
