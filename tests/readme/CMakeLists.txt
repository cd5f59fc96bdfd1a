# The README's commands (ctest readme.commands): every command of its sh blocks runs, as tests/readme/
# readme_commands.py rewrites it for a test (domain 45, a short duration, kst2 to PNG).
if(TARGET helix-analyze AND TARGET helix-replay AND TARGET helix-attach-example)
  add_test(NAME readme.commands
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/readme_commands.py ${HELIX_SOURCE_DIR} ${CMAKE_BINARY_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/readme)
  set(helix_readme_env "CYCLONEDDS_URI=file://${HELIX_SOURCE_DIR}/config/cyclonedds-local.xml")
  if(HELIX_SANITIZE)
    # The README's python3 commands load the ASan-built module (HELIX_SANITIZER_PRELOAD, top level).
    list(APPEND helix_readme_env "HELIX_PYTHON_PRELOAD=${HELIX_SANITIZER_PRELOAD}")
  endif()
  set_tests_properties(readme.commands PROPERTIES TIMEOUT 600 ENVIRONMENT "${helix_readme_env}")
endif()
