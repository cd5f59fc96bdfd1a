# The Python package `helix` (docs/python.md): the pybind11 extension _helix over the model, the
# configuration reader and the analysis library, plus the pure-Python front (helix/__init__.py). Built into
# build/python/helix (import with PYTHONPATH=build/python); `cmake --install` puts it into
# <prefix>/${HELIX_PYTHON_INSTALL_DIR}/helix.
#
# Needs Debian's python3-dev and pybind11-dev (python3-pybind11); numpy at run time.
# Debian's interpreter, whose python3-numpy, -scipy, -matplotlib and -pytest scripts/bootstrap installs (an
# interpreter earlier on PATH, e.g. pyenv's, has none of them), unless -DPython3_EXECUTABLE chooses another.
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of the helix package and its tests")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND OR NOT TARGET helix_analysis OR NOT TARGET helix_aircraft_config)
  message(WARNING "helix Python module not built: needs python3-dev and python3-pybind11 (scripts/bootstrap installs them)")
  return()
endif()

# The imported targets the copied libraries link, found again here (imported targets are visible only in
# the directory that found them).
find_package(LibXml2 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(PkgConfig REQUIRED)
pkg_check_modules(HELIX_PLPLOT REQUIRED IMPORTED_TARGET plplot)

# A shared module needs position-independent code, the project's static libraries are built as PIE for the
# executables (and measured so, README). helix_pic_copy(T) makes T_pic: the same sources, options,
# definitions and include directories compiled with -fPIC, linked to the _pic copies of the project's
# static libraries T links; the executables keep their own build.
function(helix_pic_copy target)
  if(TARGET ${target}_pic)
    return()
  endif()
  get_target_property(sources ${target} SOURCES)
  get_target_property(source_dir ${target} SOURCE_DIR)
  set(absolute)
  foreach(s ${sources})
    if(IS_ABSOLUTE "${s}")
      list(APPEND absolute "${s}")
    else()
      list(APPEND absolute "${source_dir}/${s}")
    endif()
  endforeach()
  add_library(${target}_pic STATIC EXCLUDE_FROM_ALL ${absolute})
  set_target_properties(${target}_pic PROPERTIES POSITION_INDEPENDENT_CODE ON)
  foreach(p INCLUDE_DIRECTORIES COMPILE_DEFINITIONS COMPILE_OPTIONS COMPILE_FEATURES INTERFACE_INCLUDE_DIRECTORIES
            INTERFACE_COMPILE_DEFINITIONS INTERFACE_COMPILE_OPTIONS)
    get_target_property(v ${target} ${p})
    if(v)
      set_property(TARGET ${target}_pic PROPERTY ${p} "${v}")
    else()
      set_property(TARGET ${target}_pic PROPERTY ${p} "")
    endif()
  endforeach()
  get_target_property(libs ${target} LINK_LIBRARIES)
  set(copies)
  foreach(lib ${libs})
    set(mapped ${lib})
    if(TARGET ${lib})
      get_target_property(type ${lib} TYPE)
      get_target_property(imported ${lib} IMPORTED)
      if(type STREQUAL "STATIC_LIBRARY" AND NOT imported)
        helix_pic_copy(${lib})
        set(mapped ${lib}_pic)
      endif()
    elseif(lib MATCHES "::")
      message(FATAL_ERROR "${target} links ${lib}: find its package in python/CMakeLists.txt too")
    endif()
    list(APPEND copies ${mapped})
  endforeach()
  if(copies)
    target_link_libraries(${target}_pic PUBLIC ${copies})
  endif()
endfunction()

helix_pic_copy(helix_analysis)
helix_pic_copy(helix_aircraft_config)

set(HELIX_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/helix)
# NO_EXTRAS: no link-time optimization (the libraries are not LTO objects; it only adds build time).
pybind11_add_module(_helix NO_EXTRAS src/module.cpp)
target_link_libraries(_helix PRIVATE helix_analysis_pic helix_aircraft_config_pic)
set_target_properties(_helix PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${HELIX_PYTHON_DIR})

# The pure-Python part beside the extension, refreshed on every build.
set(helix_python_sources helix/__init__.py)
set(helix_python_outputs)
foreach(f ${helix_python_sources})
  add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/python/${f}
                     COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/${f} ${CMAKE_BINARY_DIR}/python/${f}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${f} COMMENT "python/${f}")
  list(APPEND helix_python_outputs ${CMAKE_BINARY_DIR}/python/${f})
endforeach()
add_custom_target(helix_python ALL DEPENDS ${helix_python_outputs} _helix)

# Installed: the package and the three schemas the reader validates against (the package points the reader
# at them when the source tree's config/ is not there).
set(HELIX_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "Install directory of the helix Python package, relative to CMAKE_INSTALL_PREFIX")
install(TARGETS _helix LIBRARY DESTINATION ${HELIX_PYTHON_INSTALL_DIR}/helix COMPONENT python)
install(FILES ${helix_python_sources} DESTINATION ${HELIX_PYTHON_INSTALL_DIR}/helix COMPONENT python)
install(FILES ${HELIX_SOURCE_DIR}/config/hfdm_config.xsd ${HELIX_SOURCE_DIR}/config/inflow_models.xsd
              ${HELIX_SOURCE_DIR}/config/ground_and_engines.xsd
        DESTINATION ${HELIX_PYTHON_INSTALL_DIR}/helix/schema COMPONENT python)
