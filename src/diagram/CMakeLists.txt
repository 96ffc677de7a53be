# Diagrams of state machines, operations, controllers and modules: graph building from the
# model, layout with Graphviz's dot (in process: libgvc + libcgraph), and our own SVG writer.
find_package(PkgConfig REQUIRED)
pkg_check_modules(GVC REQUIRED IMPORTED_TARGET libgvc libcgraph)
rc_library(diagram DEPS rc_common rc_sema rc_syntax)
target_link_libraries(rc_diagram PRIVATE PkgConfig::GVC)
