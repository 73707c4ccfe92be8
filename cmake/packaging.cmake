# CPack .deb packaging of the chair's runtime and the controller library. Components:
# "runtime" (wheeltwin-controller and the example configuration) and "controllers" (the static
# library, headers and CMake package). The architecture follows the build: amd64 natively,
# arm64 in a tree configured with controllers/cmake/aarch64-toolchain.cmake.
# scripts/package_debs.sh [amd64|arm64|all] OUTDIR builds both (runtime-only configuration),
# checks the packages and smoke-runs the runtimes (arm64 under qemu-user).
set(CPACK_PACKAGE_NAME wheeltwin)
set(CPACK_PACKAGE_VENDOR "wheeltwin")
set(CPACK_PACKAGE_CONTACT "wheeltwin maintainers <wheeltwin@localhost>")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Power-wheelchair main controller runtime and control library")
set(CPACK_GENERATOR DEB)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL runtime controllers)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
if(CMAKE_CROSSCOMPILING AND CMAKE_SYSTEM_PROCESSOR MATCHES "aarch64|arm64")
  set(CPACK_DEBIAN_PACKAGE_ARCHITECTURE arm64)
elseif(NOT CPACK_DEBIAN_PACKAGE_ARCHITECTURE)
  set(CPACK_DEBIAN_PACKAGE_ARCHITECTURE amd64)
endif()
# the runtime's shared libraries (readelf -d NEEDED), Debian 12 package names, the same for
# both architectures; scripts/package_debs.sh checks every NEEDED library against this list
set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME wheeltwin-controller)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_DEPENDS
  "libc6 (>= 2.34), libgcc-s1 (>= 3.0), libstdc++6 (>= 12), libsodium23 (>= 1.0.18), libyaml-cpp0.7 (>= 0.7.0)")
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SECTION misc)
set(CPACK_DEBIAN_CONTROLLERS_PACKAGE_NAME libwheeltwin-controllers-dev)
set(CPACK_DEBIAN_CONTROLLERS_PACKAGE_DEPENDS "libeigen3-dev (>= 3.4)")
set(CPACK_DEBIAN_CONTROLLERS_PACKAGE_SECTION libdevel)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
include(CPack)
