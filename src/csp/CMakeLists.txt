rc_library(csp DEPS rc_syntax rc_check)
