# LEMMM_SANITIZE: "" (none), "address,undefined" or "thread". Applied to every target of the project.
set(LEMMM_SANITIZE "" CACHE STRING "Sanitizers to enable (address,undefined | thread)")
if(LEMMM_SANITIZE)
  add_compile_options(-fsanitize=${LEMMM_SANITIZE} -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=${LEMMM_SANITIZE})
  if(LEMMM_SANITIZE MATCHES "undefined")
    add_compile_options(-fno-sanitize-recover=undefined)
  endif()
endif()
