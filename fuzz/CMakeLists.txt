# Fuzz targets, one executable each. With RC_FUZZ (clang, scripts/fuzz.sh) they are libFuzzer
# programs; otherwise each is linked with standalone_main.cpp and run by ctest on the seeds and
# a fixed number of deterministic mutations (in the sanitizer build too), so CI runs every
# target for a short bounded time.
set(RC_FUZZ_SEEDS "${PROJECT_SOURCE_DIR}/../shared/corpus")
function(rc_fuzz_target name)
  cmake_parse_arguments(ARG "" "EXT;MUTATIONS" "DEPS;SEEDS" ${ARGN})
  if(RC_FUZZ)
    add_executable(fuzz_${name} ${name}_fuzz.cpp)
    target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_${name} PRIVATE ${ARG_DEPS})
  else()
    add_executable(fuzz_${name}_standalone ${name}_fuzz.cpp standalone_main.cpp)
    target_link_libraries(fuzz_${name}_standalone PRIVATE ${ARG_DEPS})
    add_test(NAME Fuzz.${name} COMMAND fuzz_${name}_standalone --mutations ${ARG_MUTATIONS} --ext ${ARG_EXT} ${ARG_SEEDS})
    set_tests_properties(Fuzz.${name} PROPERTIES LABELS quick TIMEOUT 900)
  endif()
endfunction()

rc_fuzz_target(frontend DEPS rc_sema EXT .rct,.assertions MUTATIONS 4000
               SEEDS ${PROJECT_SOURCE_DIR}/examples ${RC_FUZZ_SEEDS}/robochart-tests/test1)
rc_fuzz_target(csp DEPS rc_csp EXT .csp MUTATIONS 10000
               SEEDS ${PROJECT_SOURCE_DIR}/fuzz/seeds/csp ${RC_FUZZ_SEEDS}/navigation-case-study/RoboChart/csp-gen/instantiations.csp)
rc_fuzz_target(scenario DEPS rc_sim EXT .json MUTATIONS 20000 SEEDS ${PROJECT_SOURCE_DIR}/examples)
rc_fuzz_target(trace DEPS rc_semantics rc_sema EXT .txt MUTATIONS 10000 SEEDS ${PROJECT_SOURCE_DIR}/fuzz/seeds/trace)
