file(GLOB cli_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(robochart ${cli_srcs})
target_include_directories(robochart PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(robochart PRIVATE rc_codegen rc_semantics rc_check rc_csp rc_sema rc_syntax nlohmann_json::nlohmann_json CLI11::CLI11 fmt::fmt)
