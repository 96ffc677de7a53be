# Writes OUTPUT, a C++ file defining rc::codegen::runtimeHeaders() with the contents of every
# header in RUNTIME_DIR as a raw string literal. Run with cmake -P at build time.
file(GLOB headers RELATIVE "${RUNTIME_DIR}" "${RUNTIME_DIR}/*.h")
list(SORT headers)
set(body "")
foreach(h IN LISTS headers)
  file(READ "${RUNTIME_DIR}/${h}" text)
  string(APPEND body "      {\"${h}\", R\"rcruntime(${text})rcruntime\"},\n")
endforeach()
file(WRITE "${OUTPUT}.tmp"
"// Generated from src/runtime/*.h by src/codegen/embed_runtime.cmake; do not edit.
#include \"codegen/runtime_files.h\"

namespace rc::codegen {

const std::vector<std::pair<std::string_view, std::string_view>>& runtimeHeaders() {
  static const std::vector<std::pair<std::string_view, std::string_view>> files = {
${body}  };
  return files;
}

}  // namespace rc::codegen
")
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUTPUT}.tmp")
