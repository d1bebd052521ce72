# Warnings for the project's own targets (never for third-party headers, which are SYSTEM includes).
add_library(lemmm_warnings INTERFACE)
target_compile_options(lemmm_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
option(LEMMM_WERROR "Treat warnings as errors" ON)
if(LEMMM_WERROR)
  target_compile_options(lemmm_warnings INTERFACE -Werror)
endif()
