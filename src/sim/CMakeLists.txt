# The embedded simulator (issue 7): a Box2D arena with e-puck-like robots, scenario files and
# the run outputs of decisions.md §9. See docs/sim-library.md.
find_package(box2d REQUIRED)
rc_library(sim DEPS rc_common box2d::box2d nlohmann_json::nlohmann_json fmt::fmt)
