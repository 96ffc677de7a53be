# Writes OUTPUT, a C++ file defining rc::cli::simulatorSources() with every .h and .cpp file of
# SIM_DIR (src/sim) as a raw string literal, so that `robochart simulate` can compile the
# simulator into a generated controller without the source tree. Run with cmake -P.
# Names are relative to src/ ("sim/arena.cpp"); src/common's headers travel too (the simulator
# includes common/xml_escape.h).
get_filename_component(SRC_DIR "${SIM_DIR}" DIRECTORY)
file(GLOB files RELATIVE "${SRC_DIR}" "${SIM_DIR}/*.h" "${SIM_DIR}/*.cpp" "${SRC_DIR}/common/*.h")
list(SORT files)
set(body "")
foreach(f IN LISTS files)
  file(READ "${SRC_DIR}/${f}" text)
  string(APPEND body "      {\"${f}\", R\"rcsimfile(${text})rcsimfile\"},\n")
endforeach()
file(WRITE "${OUTPUT}.tmp"
"// Generated from src/sim by src/cli/embed_sim.cmake; do not edit.
#include \"cli/simulator_sources.h\"

namespace rc::cli {

const std::vector<std::pair<std::string_view, std::string_view>>& simulatorSources() {
  static const std::vector<std::pair<std::string_view, std::string_view>> files = {
${body}  };
  return files;
}

}  // namespace rc::cli
")
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUTPUT}.tmp")
