# The analysis library: front end -> IR -> analyses -> models -> cost -> rules -> findings
# -> reports, run by driver/ (the orchestration) for the thin CLI in cli/ and the language
# server in lsp/.
file(GLOB TIERLINT_LIB_SOURCES CONFIGURE_DEPENDS
  core/*.cpp frontend/*.cpp ir/*.cpp analyses/*.cpp models/*.cpp cost/*.cpp
  findings/*.cpp reports/*.cpp driver/*.cpp calibration/*.cpp lsp/*.cpp
  ${PROJECT_SOURCE_DIR}/rules/*.cpp)
file(GLOB_RECURSE TIERLINT_MODEL_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/gpu_models/*.json)
set(TIERLINT_EMBEDDED ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_models.cpp)
add_custom_command(OUTPUT ${TIERLINT_EMBEDDED}
  COMMAND ${CMAKE_COMMAND} -DINPUT_DIR=${PROJECT_SOURCE_DIR}/gpu_models -DOUTPUT=${TIERLINT_EMBEDDED}
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  DEPENDS ${TIERLINT_MODEL_FILES} ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
          ${PROJECT_SOURCE_DIR}/cmake/raw_string_literal.cmake
  COMMENT "Embedding gpu_models/")
# The HTML report's stylesheet and script, as reports/html/assets.h declares them.
set(TIERLINT_HTML_ASSETS reports/html/report.css reports/html/report.js)
list(TRANSFORM TIERLINT_HTML_ASSETS PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/
     OUTPUT_VARIABLE TIERLINT_HTML_ASSET_PATHS)
list(JOIN TIERLINT_HTML_ASSETS "," TIERLINT_HTML_ASSET_LIST)
set(TIERLINT_EMBEDDED_HTML ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_html_assets.cpp)
add_custom_command(OUTPUT ${TIERLINT_EMBEDDED_HTML}
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR} -DINPUTS=${TIERLINT_HTML_ASSET_LIST}
          -DSYMBOLS=kHtmlReportStyle,kHtmlReportScript -DHEADER=reports/html/assets.h
          -DOUTPUT=${TIERLINT_EMBEDDED_HTML} -P ${PROJECT_SOURCE_DIR}/cmake/embed_text_files.cmake
  DEPENDS ${TIERLINT_HTML_ASSET_PATHS} ${PROJECT_SOURCE_DIR}/cmake/embed_text_files.cmake
          ${PROJECT_SOURCE_DIR}/cmake/raw_string_literal.cmake
  COMMENT "Embedding reports/html/")
add_library(tierlint_lib STATIC ${TIERLINT_LIB_SOURCES} ${TIERLINT_EMBEDDED} ${TIERLINT_EMBEDDED_HTML})
target_include_directories(tierlint_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}
  ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_definitions(tierlint_lib PUBLIC TIERLINT_VERSION="${PROJECT_VERSION}")
if(TIERLINT_ALLOCATOR)
  set_property(SOURCE core/allocator.cpp APPEND PROPERTY COMPILE_DEFINITIONS TIERLINT_WITH_MIMALLOC)
endif()
# Only the SARIF writer links to the repository (a changed URL rebuilds one file).
set_property(SOURCE reports/sarif.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             "TIERLINT_HOMEPAGE_URL=\"${PROJECT_HOMEPAGE_URL}\"")
target_compile_options(tierlint_lib PRIVATE -Wall -Wextra -Wno-unused-parameter)
target_link_libraries(tierlint_lib PUBLIC
  glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits glslang::HLSL
  SPIRV-Tools-opt SPIRV-Tools-static nlohmann_json::nlohmann_json valijson xxhash
  ${TIERLINT_ALLOCATOR})

add_executable(tierlint cli/main.cpp cli/commands.cpp cli/usage_errors.cpp)
target_link_libraries(tierlint PRIVATE tierlint_lib CLI11::CLI11)
