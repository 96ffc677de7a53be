rc_library(semantics DEPS rc_sema rc_csp rc_check fmt::fmt)
