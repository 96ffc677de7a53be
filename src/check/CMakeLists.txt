rc_library(check DEPS fmt::fmt)
