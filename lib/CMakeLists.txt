# The libraries, one folder per layer (docs/ARCHITECTURE.md):
#   ctl/      the numerics: ctl::ctl, and ctl::optimize (the Ipopt-backed parts)
#   program/  program support: report, figures, command line, JSON codec, exercise driver
add_subdirectory(ctl)
if(CTL_BUILD_PROGRAMS OR CTL_BUILD_TESTS OR CTL_FUZZ)
  add_subdirectory(program)
endif()
