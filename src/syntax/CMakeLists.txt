rc_library(syntax DEPS fmt::fmt nlohmann_json::nlohmann_json)
