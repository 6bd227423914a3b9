# Install rules and packaging: `cmake --install build --prefix P` lays out
#   P/bin/graspscope                      the CLI
#   P/lib/graspscope/*.so                 plugins (GSNet on LibTorch, PLY, PCD readers)
#   P/share/graspscope/models/            the shipped GSNet model
#   P/<GRASPSCOPE_PYTHON_INSTALL_DIR>/graspscope/   the Python package
# and the binaries find the rest relative to themselves (io/formats/install_layout.h), so the prefix
# can move. `cpack -G DEB` (run in build/) packs the same layout under /usr, its dependencies
# computed by dpkg-shlibdeps from the libraries the build linked.
include(GNUInstallDirs)
set(GRASPSCOPE_PLUGIN_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/graspscope)
# Debian's system Python reads /usr/lib/python3/dist-packages; a pip install uses its own.
set(GRASPSCOPE_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
    "Where the Python package goes, relative to the install prefix")
# Installed binaries carry no RPATH of the build tree: every library they link is a system one.
set(CMAKE_SKIP_INSTALL_RPATH ON)

function(graspscope_install_plugins)
  foreach(plugin graspscope_gsnet_net graspscope_ply graspscope_pcd)
    if(TARGET ${plugin})
      install(TARGETS ${plugin} LIBRARY DESTINATION ${GRASPSCOPE_PLUGIN_INSTALL_DIR}
              COMPONENT runtime)
    endif()
  endforeach()
endfunction()

set(CPACK_PACKAGE_NAME graspscope)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "graspscope developers <graspscope@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "Graspness research tool: GraspNet-1Billion labels, GSNet, AP and grasp NMS, seen in 3D")
set(CPACK_PACKAGE_INSTALL_DIRECTORY graspscope)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# The plugins are dlopened, so dpkg-shlibdeps sees them as libraries of the package too; the
# Python half needs numpy at run time, which no ELF file names.
# OpenBLAS (pthread) is what LibTorch and Open3D are fast with; the reference BLAS that would
# otherwise satisfy libblas.so.3 is about 15x slower (../shared/docs/toolchain.md).
set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3 (>= 3.11), python3-numpy, libopenblas0-pthread")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libgl1-mesa-dri, xvfb")
set(CPACK_GENERATOR DEB)
set(CPACK_COMPONENTS_ALL runtime)
set(CPACK_DEB_COMPONENT_INSTALL OFF)
