# The Python module `omnisteer` (docs/python.md): pybind11 bindings over the tooling libraries.
# Built into build/<preset>/python (importable with PYTHONPATH=build/<preset>/python), installed
# into OMNISTEER_PYTHON_INSTALL_DIR under the prefix. The static libraries it links are compiled
# as position-independent code (omnisteer_add_module), so they go into the shared module as
# they are; the module is compiled with the libraries' flags (omnisteer_target_options), the
# pybind11 and Python headers as system headers.
pybind11_add_module(omnisteer_python MODULE NO_EXTRAS omnisteer_module.cc)
set_target_properties(omnisteer_python PROPERTIES
  OUTPUT_NAME omnisteer
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  # a unity batch of one file gains nothing
  UNITY_BUILD OFF)
# yaml-cpp: where the program is linked statically (OMNISTEER_WITH_STATIC_PROGRAM), the
# `yaml-cpp` target names Debian's archive, which is not position-independent; the module links
# the shared library instead, named first, so the linker takes every yaml-cpp symbol from it and
# no member of the archive the libraries bring along
set(_omnisteer_python_yaml yaml-cpp)
if(OMNISTEER_WITH_STATIC_PROGRAM)
  find_library(OMNISTEER_YAML_CPP_SHARED NAMES libyaml-cpp.so yaml-cpp NAMES_PER_DIR)
  if(NOT OMNISTEER_YAML_CPP_SHARED OR OMNISTEER_YAML_CPP_SHARED MATCHES "[.]a$")
    message(FATAL_ERROR "the Python module needs the shared yaml-cpp (libyaml-cpp.so) next to the "
                        "static one the program links: configure with -DOMNISTEER_PYTHON=OFF or "
                        "-DOMNISTEER_STATIC_PROGRAM=OFF")
  endif()
  set(_omnisteer_python_yaml ${OMNISTEER_YAML_CPP_SHARED})
endif()
target_link_libraries(omnisteer_python PRIVATE ${_omnisteer_python_yaml} omnisteer::tooling
                      nlohmann_json::nlohmann_json)
target_compile_definitions(omnisteer_python PRIVATE OMNISTEER_VERSION="${PROJECT_VERSION}")
omnisteer_target_options(omnisteer_python)
# the module's own arithmetic as written (the times t_k + dt of the run loop: no fused
# multiply-add that would round them differently from the library's)
target_compile_options(omnisteer_python PRIVATE -ffp-contract=off)

set(OMNISTEER_PYTHON_INSTALL_DIR
    "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages" CACHE STRING
    "Where `cmake --install` puts the Python module, relative to the prefix (its site-packages)")
install(TARGETS omnisteer_python LIBRARY DESTINATION ${OMNISTEER_PYTHON_INSTALL_DIR})
