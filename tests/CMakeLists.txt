include(GoogleTest)

file(GLOB TIERLINT_UNIT_TESTS CONFIGURE_DEPENDS unit/*_test.cpp)
add_executable(tierlint_tests ${TIERLINT_UNIT_TESTS})
target_link_libraries(tierlint_tests PRIVATE tierlint_lib GTest::gtest_main)
target_compile_definitions(tierlint_tests PRIVATE
  TIERLINT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TIERLINT_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
  TIERLINT_BINARY="$<TARGET_FILE:tierlint>")
add_dependencies(tierlint_tests tierlint)
gtest_discover_tests(tierlint_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# End-to-end checks of the CLI (exit codes, JSON schema, determinism), in Python
# with Debian's python3-jsonschema.
find_program(TIERLINT_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(TIERLINT_PYTHON)
  file(GLOB TIERLINT_CLI_TESTS CONFIGURE_DEPENDS cli/test_*.py)
  foreach(test_file ${TIERLINT_CLI_TESTS})
    get_filename_component(test_name ${test_file} NAME_WE)
    add_test(NAME cli.${test_name}
      COMMAND ${TIERLINT_PYTHON} ${test_file} $<TARGET_FILE:tierlint> ${PROJECT_SOURCE_DIR})
    set_tests_properties(cli.${test_name} PROPERTIES TIMEOUT 900 SKIP_RETURN_CODE 77)
  endforeach()
endif()

# The language server over its stdio (tests/lsp/lsp_client.py frames the
# messages), and with a real client: Neovim's, headless (skipped without nvim).
if(TIERLINT_PYTHON)
  file(GLOB TIERLINT_LSP_TESTS CONFIGURE_DEPENDS lsp/test_*.py)
  foreach(test_file ${TIERLINT_LSP_TESTS})
    get_filename_component(test_name ${test_file} NAME_WE)
    add_test(NAME lsp.${test_name}
      COMMAND ${TIERLINT_PYTHON} ${test_file} $<TARGET_FILE:tierlint> ${PROJECT_SOURCE_DIR})
    set_tests_properties(lsp.${test_name} PROPERTIES TIMEOUT 900 SKIP_RETURN_CODE 77)
  endforeach()
endif()
