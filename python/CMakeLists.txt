# python: the graspscope Python module. The compiled part (_graspscope, pybind11) links the same
# app/session composition as the CLI (never app/cli: no CLI11); it and the package's __init__.py land in build/python/graspscope/,
# so `PYTHONPATH=build/python /usr/bin/python3 -c 'import graspscope'` works from the build tree.
# No LTO: pybind11 adds it by default, and one link then takes minutes on the 2-core VMs.
set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)
pybind11_add_module(_graspscope
  module.cpp
  numpy_convert.cpp
  frame_bindings.cpp
  render_bindings.cpp
  grasp_bindings.cpp
  eval_bindings.cpp
  gsnet_bindings.cpp
)
target_include_directories(_graspscope PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(_graspscope PRIVATE graspscope_session)
target_compile_definitions(_graspscope PRIVATE GRASPSCOPE_VERSION="${PROJECT_VERSION}")
graspscope_warnings(_graspscope)
set(GRASPSCOPE_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/graspscope)
set_target_properties(_graspscope PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${GRASPSCOPE_PYTHON_DIR})
# The pure-Python half is copied at configure time (and again whenever it changes).
foreach(file __init__.py __init__.pyi py.typed)
  configure_file(graspscope/${file} ${GRASPSCOPE_PYTHON_DIR}/${file} COPYONLY)
endforeach()
# detect() dlopens the GSNet plugin and cloud readers; build them with the module.
foreach(plugin graspscope_gsnet_net graspscope_ply graspscope_pcd)
  if(TARGET ${plugin})
    add_dependencies(_graspscope ${plugin})
  endif()
endforeach()
install(TARGETS _graspscope LIBRARY DESTINATION ${GRASPSCOPE_PYTHON_INSTALL_DIR}/graspscope
        COMPONENT runtime)
install(FILES graspscope/__init__.py graspscope/__init__.pyi graspscope/py.typed
        DESTINATION ${GRASPSCOPE_PYTHON_INSTALL_DIR}/graspscope COMPONENT runtime)
