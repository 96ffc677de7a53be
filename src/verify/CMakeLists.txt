# The verification pipeline: assertions of a project → checks of src/check/ → results as plain
# data (result.h) that the command line's text, JSON and JUnit printers and the HTML report read.
rc_library(verify DEPS rc_semantics rc_check rc_csp rc_sema rc_syntax fmt::fmt)
