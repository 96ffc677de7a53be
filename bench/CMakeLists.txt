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

# Issue 6: the exploration robot's Movement as `robochart generate` writes it, by hand as an
# enum/switch, and with Boost.Statechart (bench/codegen/). The generated code is produced here
# at build time by this build's robochart, from the model, into the build folder.
find_package(Boost QUIET)
if(Boost_FOUND)
  # The model's constants: given to `generate --set` and to the two hand-written variants.
  set(rc_movement_turning_period 2)
  set(rc_movement_out_period 2)
  set(rc_movement_battery_life 300)
  set(rc_movement_stuck_dist 1)
  set(rc_movement_model ${PROJECT_SOURCE_DIR}/examples/exploration-robot)
  file(GLOB_RECURSE rc_movement_model_files CONFIGURE_DEPENDS
       ${rc_movement_model}/*.rct ${rc_movement_model}/*.assertions)
  set(rc_movement_out ${CMAKE_CURRENT_BINARY_DIR}/codegen-vcmodule)
  # A stamp, because generate leaves unchanged files untouched (their times would never pass the
  # robochart binary's and the command would run on every build). The copied runtime headers are
  # byproducts too: otherwise the build decides before generating that the variant's object is up
  # to date, and a changed runtime is measured one build late.
  set(rc_runtime_copies)
  foreach(header channels cycle data exact machine native script trace)
    list(APPEND rc_runtime_copies ${rc_movement_out}/runtime/robochart/${header}.h)
  endforeach()
  add_custom_command(
    OUTPUT ${rc_movement_out}/generate.stamp
    BYPRODUCTS ${rc_movement_out}/generated/module.h ${rc_movement_out}/generated/machines.h
               ${rc_movement_out}/generated/channels.h ${rc_movement_out}/generated/platform.h
               ${rc_movement_out}/generated/types.h ${rc_movement_out}/generated/functions.h
               ${rc_runtime_copies}
    COMMAND $<TARGET_FILE:robochart> generate ${rc_movement_model} --module VCModule --no-warnings --force -o ${rc_movement_out}
            --set turningPeriod=${rc_movement_turning_period} --set outPeriod=${rc_movement_out_period}
            --set batteryLife=${rc_movement_battery_life} --set stuckDist=${rc_movement_stuck_dist}
    COMMAND ${CMAKE_COMMAND} -E touch ${rc_movement_out}/generate.stamp
    DEPENDS robochart ${rc_movement_model_files}
    COMMENT "robochart generate: module VCModule of the exploration robot, for bench_codegen"
    VERBATIM)
  add_custom_target(rc_bench_movement_generate DEPENDS ${rc_movement_out}/generate.stamp)

  # One object library per variant, shared by the benchmark and the size programs (so each
  # variant's compile and object can be measured alone: scripts/bench-codegen.sh).
  # The counting platforms are in files of their own, linked with every variant: no variant's
  # compiler sees the platform's code (bench/codegen/movement_platform.h says why).
  add_library(rc_bench_movement_inputs OBJECT codegen/movement_inputs.cpp codegen/counting_platform.cpp)
  add_library(rc_bench_movement_generated OBJECT codegen/generated_movement.cpp)
  add_library(rc_bench_movement_generated_platform OBJECT codegen/generated_counting_platform.cpp)
  foreach(lib rc_bench_movement_generated rc_bench_movement_generated_platform)
    target_include_directories(${lib} PRIVATE ${rc_movement_out}/generated ${rc_movement_out}/runtime)
    add_dependencies(${lib} rc_bench_movement_generate)
  endforeach()
  add_library(rc_bench_movement_switch OBJECT codegen/switch_movement.cpp)
  add_library(rc_bench_movement_statechart OBJECT codegen/statechart_movement.cpp)
  add_library(rc_bench_movement_platform OBJECT codegen/platform_only_movement.cpp)
  target_link_libraries(rc_bench_movement_statechart PRIVATE Boost::headers)
  foreach(variant inputs generated switch statechart platform)
    target_compile_definitions(rc_bench_movement_${variant} PRIVATE
      RC_BENCH_TURNING_PERIOD=${rc_movement_turning_period} RC_BENCH_OUT_PERIOD=${rc_movement_out_period}
      RC_BENCH_BATTERY_LIFE=${rc_movement_battery_life} RC_BENCH_STUCK_DIST=${rc_movement_stuck_dist}.0)
  endforeach()

  add_executable(bench_codegen codegen/codegen_bench.cpp)
  target_link_libraries(bench_codegen PRIVATE rc_bench_movement_inputs rc_bench_movement_generated
    rc_bench_movement_generated_platform rc_bench_movement_switch rc_bench_movement_statechart rc_bench_movement_platform benchmark::benchmark)

  foreach(variant generated switch statechart platform)
    add_executable(bench_codegen_size_${variant} codegen/size_main.cpp)
    string(SUBSTRING ${variant} 0 1 first)
    string(TOUPPER ${first} first)
    string(SUBSTRING ${variant} 1 -1 rest)
    target_compile_definitions(bench_codegen_size_${variant} PRIVATE RC_BENCH_RUN=run${first}${rest})
    target_link_libraries(bench_codegen_size_${variant} PRIVATE rc_bench_movement_inputs rc_bench_movement_${variant})
  endforeach()
  target_link_libraries(bench_codegen_size_generated PRIVATE rc_bench_movement_generated_platform)
else()
  message(STATUS "Boost not found: bench_codegen (generated code vs switch vs Boost.Statechart) is not built")
endif()
