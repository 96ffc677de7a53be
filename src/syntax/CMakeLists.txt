rc_library(syntax DEPS rc_common fmt::fmt nlohmann_json::nlohmann_json)
