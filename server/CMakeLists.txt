set(OPENAPI_SRC ${CMAKE_SOURCE_DIR}/api/openapi.yaml)
set(OPENAPI_CPP ${CMAKE_CURRENT_BINARY_DIR}/openapi_embedded.cpp)
add_custom_command(OUTPUT ${OPENAPI_CPP}
  COMMAND ${CMAKE_COMMAND} -DIN=${OPENAPI_SRC} -DOUT=${OPENAPI_CPP} -DNAME=kOpenApiYaml -P ${CMAKE_SOURCE_DIR}/cmake/EmbedFile.cmake
  DEPENDS ${OPENAPI_SRC} ${CMAKE_SOURCE_DIR}/cmake/EmbedFile.cmake
  COMMENT "Embedding api/openapi.yaml")

# lemmm_http: the server, HTTP only, over the service's Engine: the http_*.cpp files (the only code that
# includes cpp-httplib, behind http_context.hpp), the route table, content negotiation, metrics, the request
# log, the flags and the CPU quota.
add_library(lemmm_http
  src/http_server.cpp src/http_prerouting.cpp src/http_routes.cpp src/http_common.cpp src/http_linger.cpp
  src/routes.cpp src/negotiate.cpp src/metrics.cpp src/request_log.cpp src/server_flags.cpp src/cpu_quota.cpp)
target_include_directories(lemmm_http PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(lemmm_http PUBLIC lemmm_service PkgConfig::HTTPLIB PRIVATE lemmm_warnings)

# The clinic web app (issue 14): every file of the committed bundle web/dist (built by `npm run build` in
# web/; npm is not needed here) becomes the table kWebAssets (src/web_assets.hpp) that http_routes.cpp serves.
file(GLOB_RECURSE WEB_DIST_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/web/dist/*)
set(WEB_ASSETS_CPP ${CMAKE_CURRENT_BINARY_DIR}/web_assets_embedded.cpp)
add_custom_command(OUTPUT ${WEB_ASSETS_CPP}
  COMMAND ${CMAKE_COMMAND} -DDIST=${CMAKE_SOURCE_DIR}/web/dist -DOUT=${WEB_ASSETS_CPP} -P ${CMAKE_SOURCE_DIR}/cmake/EmbedWebAssets.cmake
  DEPENDS ${WEB_DIST_FILES} ${CMAKE_SOURCE_DIR}/cmake/EmbedWebAssets.cmake
  COMMENT "Embedding web/dist (the web app)")
target_sources(lemmm_http PRIVATE ${WEB_ASSETS_CPP})

add_executable(lemmm-server src/main.cpp ${OPENAPI_CPP})
target_link_libraries(lemmm-server PRIVATE lemmm_http lemmm_warnings)
install(TARGETS lemmm-server RUNTIME DESTINATION bin)
