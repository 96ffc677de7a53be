rc_library(codegen DEPS rc_semantics rc_sema rc_syntax fmt::fmt)

# The runtime headers travel inside the binary (generated projects need no installation).
file(GLOB rc_runtime_headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/runtime/*.h)
set(rc_runtime_cpp ${CMAKE_CURRENT_BINARY_DIR}/runtime_files.cpp)
add_custom_command(
  OUTPUT ${rc_runtime_cpp}
  COMMAND ${CMAKE_COMMAND} -DRUNTIME_DIR=${PROJECT_SOURCE_DIR}/src/runtime -DOUTPUT=${rc_runtime_cpp}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_runtime.cmake
  DEPENDS ${rc_runtime_headers} ${CMAKE_CURRENT_SOURCE_DIR}/embed_runtime.cmake
  COMMENT "Embedding the runtime headers of generated code")
target_sources(rc_codegen PRIVATE ${rc_runtime_cpp})
