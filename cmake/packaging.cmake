# CPack .deb packaging of the chair's runtime and the controller library (amd64 by default).
# Components: "runtime" (wheeltwin-controller and the example configuration) and
# "controllers" (the static library, headers and CMake package).
#
# Cross packaging for arm64: configure a separate build with the aarch64 toolchain file,
#   cmake -S . -B build-arm64 -G Ninja -DWHEELTWIN_LAYERS=runtime -DWHEELTWIN_BUILD_TESTS=OFF \
#     -DWHEELTWIN_BUILD_BENCH=OFF -DCMAKE_TOOLCHAIN_FILE=controllers/cmake/aarch64-toolchain.cmake
#   cmake --build build-arm64 && (cd build-arm64 && cpack -G DEB)
# with the arm64 development packages of libsodium and yaml-cpp installed (dpkg
# --add-architecture arm64), then CPACK_DEBIAN_PACKAGE_ARCHITECTURE follows the toolchain.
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
set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME wheeltwin-controller)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_DEPENDS "libsodium23, libyaml-cpp0.7")
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SECTION misc)
set(CPACK_DEBIAN_CONTROLLERS_PACKAGE_NAME libwheeltwin-controllers-dev)
set(CPACK_DEBIAN_CONTROLLERS_PACKAGE_DEPENDS "libeigen3-dev")
set(CPACK_DEBIAN_CONTROLLERS_PACKAGE_SECTION libdevel)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
include(CPack)
