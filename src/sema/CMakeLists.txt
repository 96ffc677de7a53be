rc_library(sema DEPS rc_syntax)
