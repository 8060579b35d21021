# Installation: `cmake --install build --prefix P` puts
#   P/bin                              the programs (apps/ and the generator gaitgen)
#   P/lib, P/include/gaitgen           the runtime's static libraries and headers, the generated
#                                      kernels' headers, and (when built by install_deps.sh) CVODES
#   P/lib/cmake/gaitgen                the package: find_package(gaitgen) gives gaitgen::runtime
#   P/share/gaitgen                    params/, data/, models/ and the files the named gaits name
#   P/<Python's platlib>               the Python module (the platlib of the prefix's own
#                                      interpreter when P is a virtual environment)
# Nothing installed names a path of the build machine: the programs and the module find
# P/share/gaitgen from their own location (runtime/support/shared_files.hpp), so P may be moved.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# The programs.
get_property(gait_app_targets DIRECTORY ${CMAKE_SOURCE_DIR}/apps PROPERTY BUILDSYSTEM_TARGETS)
install(TARGETS ${gait_app_targets} gaitgen RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The runtime as a CMake package.
foreach(layer ${GAIT_RUNTIME_LAYERS})
  set_target_properties(gait_${layer} PROPERTIES EXPORT_NAME ${layer})
  list(APPEND gait_installed_libraries gait_${layer})
endforeach()
set_target_properties(gait_runtime PROPERTIES EXPORT_NAME runtime)
set_target_properties(gait_generated PROPERTIES EXPORT_NAME generated)
set_target_properties(gaitgen_core PROPERTIES EXPORT_NAME generator)  # the runtime's model loading runs it
install(TARGETS ${gait_installed_libraries} gait_runtime gait_generated gaitgen_core EXPORT gaitgenTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${CMAKE_SOURCE_DIR}/runtime DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/gaitgen FILES_MATCHING PATTERN "*.hpp")
install(DIRECTORY ${GAIT_GENERATED_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/gaitgen/generated FILES_MATCHING PATTERN "*.hpp")
if(GAIT_SUNDIALS_INSTALL_LIBS MATCHES "_IMPORT_PREFIX")  # the project's own CVODES goes with it
  install(FILES ${SUNDIALS_LIBS} DESTINATION ${CMAKE_INSTALL_LIBDIR}/gaitgen)
  install(DIRECTORY ${SUNDIALS_INCLUDE_DIR}/ DESTINATION ${GAIT_SUNDIALS_INSTALL_INCLUDE})
endif()
install(EXPORT gaitgenTargets NAMESPACE gaitgen:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gaitgen)
set(GAIT_WITH_MPI_PACKAGE ${MPI_CXX_FOUND})
configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/gaitgenConfig.cmake.in ${CMAKE_BINARY_DIR}/gaitgenConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gaitgen)
install(FILES ${CMAKE_BINARY_DIR}/gaitgenConfig.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gaitgen)

# The shared files, and for each named gait of params/gaits the folders and files it names
# (paths relative to the repository, as the runtime resolves them against P/share/gaitgen).
install(DIRECTORY ${CMAKE_SOURCE_DIR}/params ${CMAKE_SOURCE_DIR}/data ${CMAKE_SOURCE_DIR}/models
        DESTINATION ${CMAKE_INSTALL_DATADIR}/gaitgen)
file(GLOB gait_named_gaits ${CMAKE_SOURCE_DIR}/params/gaits/*.yaml)
foreach(gait_file ${gait_named_gaits})
  file(STRINGS ${gait_file} gait_entries REGEX "^(params|state|reference): *{text: *[^}]+}")
  foreach(entry ${gait_entries})
    string(REGEX REPLACE "^([a-z]+): *{text: *([^} ]+) *}.*" "\\1;\\2" key_value "${entry}")
    list(GET key_value 0 key)
    list(GET key_value 1 value)
    if(value MATCHES "^(params|data|models)(/|$)")
      continue()  # installed above
    endif()
    if(key STREQUAL "params")      # a parameter folder
      get_filename_component(parent ${value} DIRECTORY)
      install(DIRECTORY ${CMAKE_SOURCE_DIR}/${value} DESTINATION ${CMAKE_INSTALL_DATADIR}/gaitgen/${parent})
    elseif(key STREQUAL "state")   # a state file
      get_filename_component(parent ${value} DIRECTORY)
      install(FILES ${CMAKE_SOURCE_DIR}/${value} DESTINATION ${CMAKE_INSTALL_DATADIR}/gaitgen/${parent})
    else()                         # a record pair DIR/CODE: its folder of records
      get_filename_component(records ${value} DIRECTORY)
      get_filename_component(parent ${records} DIRECTORY)
      install(DIRECTORY ${CMAKE_SOURCE_DIR}/${records} DESTINATION ${CMAKE_INSTALL_DATADIR}/gaitgen/${parent})
    endif()
  endforeach()
endforeach()

# The Python module, into the platlib of the interpreter it was built for, under P; when P is a
# virtual environment (P/pyvenv.cfg), into that environment's own platlib, so that its python
# imports it without PYTHONPATH.
if(TARGET gaitgen_python)
  install(CODE "
    set(python \"${Python3_EXECUTABLE}\")
    if(EXISTS \"\${CMAKE_INSTALL_PREFIX}/pyvenv.cfg\" AND EXISTS \"\${CMAKE_INSTALL_PREFIX}/bin/python3\")
      set(python \"\${CMAKE_INSTALL_PREFIX}/bin/python3\")
    endif()
    execute_process(COMMAND \"\${python}\" -c
                    \"import os, sysconfig; print(os.path.relpath(sysconfig.get_path('platlib'), sysconfig.get_path('data')))\"
                    OUTPUT_VARIABLE platlib OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE status)
    if(NOT status EQUAL 0)
      message(FATAL_ERROR \"cannot ask \${python} for its platlib: the Python module is not installed\")
    endif()
    file(INSTALL DESTINATION \"\${CMAKE_INSTALL_PREFIX}/\${platlib}\" TYPE MODULE FILES \"$<TARGET_FILE:gaitgen_python>\")
  ")
endif()
