# The README's commands (ctest readme.commands): every command of its sh blocks runs, as tests/readme/
# readme_commands.py rewrites it for a test (domain 45, a short duration, kst2 to PNG).
if(TARGET helix-analyze AND TARGET helix-replay AND TARGET helix-attach-example)
  add_test(NAME readme.commands
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/readme_commands.py ${HELIX_SOURCE_DIR} ${CMAKE_BINARY_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/readme)
  set(helix_readme_env "CYCLONEDDS_URI=file://${HELIX_SOURCE_DIR}/config/cyclonedds-local.xml")
  if(HELIX_SANITIZE)
    # The README's python3 commands load the ASan-built module: the runtime first (as tests/python does).
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE helix_libasan
                    OUTPUT_STRIP_TRAILING_WHITESPACE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so OUTPUT_VARIABLE helix_libstdcxx
                    OUTPUT_STRIP_TRAILING_WHITESPACE)
    list(APPEND helix_readme_env "HELIX_PYTHON_PRELOAD=${helix_libasan} ${helix_libstdcxx}")
  endif()
  set_tests_properties(readme.commands PROPERTIES TIMEOUT 600 ENVIRONMENT "${helix_readme_env}")
endif()
