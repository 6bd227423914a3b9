# Every dependency comes from Debian 12 packages (see ../shared/docs/toolchain.md).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(PNG REQUIRED)
find_package(Open3D REQUIRED)
find_package(PCL 1.13 REQUIRED COMPONENTS common io)
find_package(PkgConfig REQUIRED)
# find_package(libzip) is broken on Debian 12 (its config wants the zipcmp tools): use pkg-config.
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

set(OpenGL_GL_PREFERENCE GLVND)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(glfw3 3.3 REQUIRED)
find_package(Threads REQUIRED)
# Ray casting: Embree directly (Open3D's RaycastingScene never hits in Debian's build).
find_package(embree 3 REQUIRED)
find_package(nanoflann REQUIRED)


# graspscope serve: Debian's cpp-httplib, a compiled library: its header must be compiled with
# the library's own defines (OpenSSL, zlib and brotli support change its classes), which the
# pkg-config target carries.
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
