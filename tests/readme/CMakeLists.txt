# The README's commands (ctest readme.commands): every command of its sh blocks runs, as tests/readme/
# readme_commands.py rewrites it for a test (domain 45, a short duration, kst2 to PNG).
if(TARGET helix-analyze AND TARGET helix-replay AND TARGET helix-attach-example)
  add_test(NAME readme.commands
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/readme_commands.py ${HELIX_SOURCE_DIR} ${CMAKE_BINARY_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/readme)
  set_tests_properties(readme.commands PROPERTIES TIMEOUT 600
    ENVIRONMENT "CYCLONEDDS_URI=file://${HELIX_SOURCE_DIR}/config/cyclonedds-local.xml")
endif()
