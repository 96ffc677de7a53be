file(GLOB cli_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(robochart ${cli_srcs})
target_include_directories(robochart PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(robochart PRIVATE rc_verify rc_diagram rc_codegen rc_semantics rc_check rc_csp rc_sema rc_syntax nlohmann_json::nlohmann_json CLI11::CLI11 fmt::fmt)

# The simulator's sources travel inside the binary (`simulate` compiles them into the program).
file(GLOB rc_sim_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/sim/*.h ${PROJECT_SOURCE_DIR}/src/sim/*.cpp
     ${PROJECT_SOURCE_DIR}/src/common/*.h)
set(rc_sim_embedded ${CMAKE_CURRENT_BINARY_DIR}/simulator_sources.cpp)
add_custom_command(
  OUTPUT ${rc_sim_embedded}
  COMMAND ${CMAKE_COMMAND} -DSIM_DIR=${PROJECT_SOURCE_DIR}/src/sim -DOUTPUT=${rc_sim_embedded}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_sim.cmake
  DEPENDS ${rc_sim_sources} ${CMAKE_CURRENT_SOURCE_DIR}/embed_sim.cmake
  COMMENT "Embedding the simulator's sources")
target_sources(robochart PRIVATE ${rc_sim_embedded})
target_link_libraries(robochart PRIVATE rc_sim)
