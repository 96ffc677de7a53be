# Small header-only helpers shared by several libraries (see xml_escape.h for why header-only).
add_library(rc_common INTERFACE)
target_include_directories(rc_common INTERFACE ${PROJECT_SOURCE_DIR}/src)
